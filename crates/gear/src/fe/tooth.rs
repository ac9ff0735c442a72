//! Tooth stiffness across contact positions (paper eqs 25–26) with one factorization.
//!
//! Every load position is its own physical group (a narrow strip of the flank, across the face
//! width in 3-D), all embedded in the one mesh: the model is assembled and factored once and
//! the N positions are N right-hand sides. For load position i, a force F normal to the flank
//! is spread uniformly over strip i; the deflection is measured not under the strip (where a
//! local indentation grows without bound as the strip narrows, and would count the contact
//! compliance a second time) but as the least-squares rigid motion of the tooth's section
//! through the load point (a band of nodes along the chord perpendicular to the tooth's centre
//! line, excluding the nodes near the contact), evaluated at the load point and projected on
//! the load direction (eq 26): δ = u_fit(P)·n, k = F/δ (eq 25).
//!
//! The same solves give the influence coefficients on the neighbouring teeth (the section
//! through the rotated load point of tooth ±1), which the load-sharing model of the mesh uses.

use gearfe_fem::solver::FactorStats;
use gearfe_fem::{
    assemble, factorize, post, solve, Analysis, FemError, LoadCase, LoadKind, Material, Model,
};
use gearfe_msh::Mesh;
use serde::Serialize;
use std::time::Instant;

/// One load position on the drive flank of tooth 0.
#[derive(Clone, Debug)]
pub struct LoadPosition {
    /// Physical group of the strip.
    pub group: String,
    /// The contact point (m; mid-face in 3-D).
    pub point: [f64; 3],
    /// Unit load direction: the flank normal, pointing into the tooth.
    pub direction: [f64; 3],
    /// Roll angle of the involute at the point (rad): tan of the pressure angle there.
    pub roll_angle_rad: f64,
    /// Radius of the point (m).
    pub radius_m: f64,
}

impl LoadPosition {
    /// This load as the potential-energy model's: height and half thickness of the contact
    /// point in the tooth frame and the load angle α₁ (the load direction into the tooth is
    /// (−cos α₁, −sin α₁)).
    pub fn pem_load(&self) -> crate::analytic::pem::LoadPoint {
        crate::analytic::pem::LoadPoint {
            load_angle: (-self.direction[1]).atan2(-self.direction[0]),
            y: self.point[1],
            h: self.point[0],
        }
    }
}

/// Where the teeth are: the gear's centre and axis (z), the angle of tooth 0's centre line and
/// the angular pitch 2π/z.
#[derive(Clone, Copy, Debug)]
pub struct ToothFrame {
    /// Gear centre (m).
    pub centre: [f64; 3],
    /// Angle of tooth 0's centre line from the x axis (rad).
    pub tooth_angle_rad: f64,
    /// 2π/z (rad).
    pub pitch_angle_rad: f64,
}

/// How the section is chosen.
#[derive(Clone, Copy, Debug)]
pub struct SectionSpec {
    /// Half-width of the band of nodes along the chord (m).
    pub band_m: f64,
    /// Nodes closer than this to the load point are left out (m).
    pub exclusion_m: f64,
}

/// Result at one load position.
#[derive(Clone, Debug, Serialize)]
pub struct PositionStiffness {
    /// Roll angle of the load point.
    pub roll_angle_deg: f64,
    /// Radius of the load point.
    pub load_radius_m: f64,
    /// Tooth stiffness F/δ from the section's rigid motion (bending, shear, compression and
    /// the gear body; no contact term).
    pub k_n_per_m: f64,
    /// Deflection of the section at the load point along the load direction, per newton.
    pub compliance_m_per_n: f64,
    /// The displacement under the strip (work-conjugate: applied work / F) per newton: holds
    /// the local indentation, for comparison only.
    pub strip_compliance_m_per_n: f64,
}

/// Stiffness of one tooth across its load positions, and the influence coefficients.
#[derive(Clone, Debug, Serialize)]
pub struct ToothStiffness {
    /// One entry per load position.
    pub positions: Vec<PositionStiffness>,
    /// `influence_m_per_n[o][i][j]`: deflection of tooth `o − 1` (o = 0, 1, 2 for teeth −1, 0,
    /// +1) at position j, along its load direction, per newton at position i of tooth 0.
    pub influence_m_per_n: Vec<Vec<Vec<f64>>>,
    /// Nodes and equations of the model, and the solver times (s).
    pub nodes: usize,
    /// Equations solved.
    pub dofs: usize,
    /// Assembly time.
    pub assemble_s: f64,
    /// Factorization time.
    pub factor_s: f64,
    /// Time of all N solves with the one factor.
    pub solve_s: f64,
}

fn rotate(p: [f64; 3], c: [f64; 3], a: f64) -> [f64; 3] {
    let (s, co) = a.sin_cos();
    let (x, y) = (p[0] - c[0], p[1] - c[1]);
    [c[0] + co * x - s * y, c[1] + s * x + co * y, p[2]]
}

/// Nodes of the section through `p` of the tooth whose centre line has angle `phi`.
fn section_nodes(
    model: &Model,
    frame: &ToothFrame,
    phi: f64,
    p: [f64; 3],
    spec: &SectionSpec,
) -> Vec<usize> {
    let ec = [phi.cos(), phi.sin()];
    let half = 0.5 * frame.pitch_angle_rad;
    (0..model.mesh.nodes.len())
        .filter(|&n| {
            if !model.active_nodes[n] {
                return false;
            }
            let x = model.mesh.nodes[n];
            let (dx, dy) = (x[0] - p[0], x[1] - p[1]);
            let along = dx * ec[0] + dy * ec[1];
            if along.abs() > spec.band_m || (dx * dx + dy * dy).sqrt() < spec.exclusion_m {
                return false;
            }
            let ang = (x[1] - frame.centre[1]).atan2(x[0] - frame.centre[0]);
            let mut da = ang - phi;
            while da > std::f64::consts::PI {
                da -= 2.0 * std::f64::consts::PI;
            }
            while da < -std::f64::consts::PI {
                da += 2.0 * std::f64::consts::PI;
            }
            da.abs() < half
        })
        .collect()
}

/// The model of a tooth mesh with its bore held and one load case per position, solved with one
/// factorization: the shared first half of [`tooth_stiffness`] and of the crack-line stress of
/// [`super::crack_stress`].
pub struct PositionSolves<'a> {
    /// The model (its `active_nodes` and DOF map).
    pub model: Model<'a>,
    /// One load case per position, in the order of the positions.
    pub cases: Vec<LoadCase>,
    /// Displacements of each case.
    pub displacements: Vec<Vec<f64>>,
    /// Equations solved.
    pub dofs: usize,
    /// Times (s): assembly with the model set-up, factorization, all solves.
    pub assemble_s: f64,
    /// See `assemble_s`.
    pub factor_s: f64,
    /// See `assemble_s`.
    pub solve_s: f64,
    /// Sizes and times of the factorization (nnz(L), flops).
    pub factor_stats: FactorStats,
}

/// Builds the model of `mesh` (group `fixed` held in every direction), puts `force_n` along
/// each position's direction on its strip, and solves all positions on one factorization.
#[allow(clippy::too_many_arguments)]
pub fn solve_positions<'a>(
    mesh: &'a Mesh,
    analysis: Analysis,
    material: Material,
    thickness_m: f64,
    fixed: &str,
    positions: &[LoadPosition],
    force_n: f64,
) -> Result<PositionSolves<'a>, FemError> {
    let t0 = Instant::now();
    let mut model = Model::new(mesh, analysis, material, thickness_m)?;
    model.fix_group(fixed, &(0..analysis.dim()).collect::<Vec<_>>(), None)?;
    let mut cases = Vec::with_capacity(positions.len());
    for p in positions {
        let mut c = LoadCase::new(&model);
        c.add(
            &model,
            &p.group,
            LoadKind::Force(p.direction.map(|d| d * force_n)),
        )?;
        cases.push(c);
    }
    let sys = assemble(&model)?;
    let assemble_s = t0.elapsed().as_secs_f64();
    let t1 = Instant::now();
    let factor = factorize(&model, &sys)?;
    let factor_s = t1.elapsed().as_secs_f64();
    let t2 = Instant::now();
    let displacements = solve(&sys, &factor, &cases);
    Ok(PositionSolves {
        model,
        cases,
        displacements,
        dofs: sys.n,
        assemble_s,
        factor_s,
        solve_s: t2.elapsed().as_secs_f64(),
        factor_stats: factor.stats.clone(),
    })
}

/// Solves all load positions with one factorization. `fixed` is the bore group (all DOFs
/// fixed), `force_n` the total force per position (N). `k = F/δ` with δ the section's rigid
/// motion through the load point along the load (Paper eqs 25–26; module doc).
#[allow(clippy::too_many_arguments)]
pub fn tooth_stiffness(
    mesh: &Mesh,
    analysis: Analysis,
    material: Material,
    thickness_m: f64,
    fixed: &str,
    positions: &[LoadPosition],
    frame: &ToothFrame,
    spec: &SectionSpec,
    force_n: f64,
) -> Result<ToothStiffness, FemError> {
    if positions.is_empty() {
        return Err(FemError::Input("tooth stiffness: no load positions".into()));
    }
    let PositionSolves {
        model,
        cases,
        displacements: us,
        dofs,
        assemble_s,
        factor_s,
        solve_s,
        ..
    } = solve_positions(
        mesh,
        analysis,
        material,
        thickness_m,
        fixed,
        positions,
        force_n,
    )?;

    // Sections of every position on teeth −1, 0, +1 (rotated copies of tooth 0's).
    let mut sections = Vec::new();
    for o in -1i32..=1 {
        let a = o as f64 * frame.pitch_angle_rad;
        let mut per_pos = Vec::new();
        for (j, p) in positions.iter().enumerate() {
            let pj = rotate(p.point, frame.centre, a);
            let nj = rotate(
                [
                    p.direction[0] + frame.centre[0],
                    p.direction[1] + frame.centre[1],
                    p.direction[2],
                ],
                frame.centre,
                a,
            );
            let nj = [
                nj[0] - frame.centre[0],
                nj[1] - frame.centre[1],
                p.direction[2],
            ];
            let nodes = section_nodes(&model, frame, frame.tooth_angle_rad + a, pj, spec);
            if nodes.len() < 3 {
                return Err(FemError::Input(format!(
                    "tooth stiffness: the section through load position {j} of tooth {o} holds {} nodes; widen `band_m` ({} m) or refine the mesh",
                    nodes.len(),
                    spec.band_m
                )));
            }
            per_pos.push((pj, nj, nodes));
        }
        sections.push(per_pos);
    }
    let mut influence = vec![vec![vec![0.0; positions.len()]; positions.len()]; 3];
    for (i, u) in us.iter().enumerate() {
        for (o, per_pos) in sections.iter().enumerate() {
            for (j, (pj, nj, nodes)) in per_pos.iter().enumerate() {
                let fit = post::rigid_fit(&model, nodes, u).ok_or_else(|| {
                    FemError::Input(format!(
                        "tooth stiffness: degenerate section at position {j}"
                    ))
                })?;
                let v = fit.at(*pj);
                influence[o][i][j] = (v[0] * nj[0] + v[1] * nj[1] + v[2] * nj[2]) / force_n;
            }
        }
    }
    let out = positions
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let c = influence[1][i][i];
            let work: f64 = cases[i].applied[0]
                .nodal
                .iter()
                .map(|(d, f)| f * us[i][*d])
                .sum();
            PositionStiffness {
                roll_angle_deg: p.roll_angle_rad.to_degrees(),
                load_radius_m: p.radius_m,
                k_n_per_m: 1.0 / c,
                compliance_m_per_n: c,
                strip_compliance_m_per_n: work / (force_n * force_n),
            }
        })
        .collect::<Vec<_>>();
    if let Some((i, p)) = out
        .iter()
        .enumerate()
        .find(|(_, p)| !(p.k_n_per_m.is_finite() && p.k_n_per_m > 0.0))
    {
        return Err(FemError::Input(format!(
            "tooth stiffness at position {i} is {} N/m: the load direction does not point into the tooth",
            p.k_n_per_m
        )));
    }
    Ok(ToothStiffness {
        positions: out,
        influence_m_per_n: influence,
        nodes: model.active_nodes.iter().filter(|a| **a).count(),
        dofs,
        assemble_s,
        factor_s,
        solve_s,
    })
}
