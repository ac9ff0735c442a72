//! The stress a root crack's line carries in the UNCRACKED tooth, for the weight-function model
//! of the crack (`analytic::crack_field`): the closed-crack model of the cracked mesh
//! ([`super::crack::close_crack`], the healthy tooth on the very elements of the cracked one)
//! solved for every load position with one factorization (as [`super::tooth::tooth_stiffness`]),
//! and σ_nn, τ_nt (normal and shear with respect to the crack line, n = (−d_y, d_x) for the crack
//! direction d) sampled at equally spaced points from the mouth to the tip
//! (`gearfe_fem::probe`: the element stress at the point, averaged over the elements that share
//! it: the crack line is a line of element edges in these meshes).

use super::mesh_tooth::load_positions;
use super::tooth::{solve_positions, LoadPosition};
use crate::geometry::config::{GearFile, MeshConfig};
use gearfe_fem::probe::{stress_at, PointLocator};
use gearfe_fem::{Analysis, FemError, Material};
use gearfe_msh::Mesh;

/// σ_nn and τ_nt on the crack line per newton of tooth load, at each load position.
#[derive(Clone, Debug)]
pub struct CrackLineStress {
    /// Distances of the samples from the mouth along the crack (m), equally spaced, from 0 to
    /// the crack length.
    pub distance_m: Vec<f64>,
    /// σ_nn (Pa/N), `[position][sample]`.
    pub normal_pa_per_n: Vec<Vec<f64>>,
    /// τ_nt (Pa/N), `[position][sample]`.
    pub shear_pa_per_n: Vec<Vec<f64>>,
}

impl CrackLineStress {
    fn interpolate(&self, v: &[f64], x: f64) -> f64 {
        let n = self.distance_m.len() - 1;
        let h = self.distance_m[n] / n as f64;
        let f = (x / h).clamp(0.0, n as f64);
        let i = (f.floor() as usize).min(n - 1);
        let w = f - i as f64;
        v[i] * (1.0 - w) + v[i + 1] * w
    }

    /// σ_nn (Pa/N) at distance `x` (m) from the mouth under load position `position`, linear
    /// between the samples.
    pub fn normal(&self, position: usize, x: f64) -> f64 {
        self.interpolate(&self.normal_pa_per_n[position], x)
    }

    /// τ_nt (Pa/N), as [`Self::normal`].
    pub fn shear(&self, position: usize, x: f64) -> f64 {
        self.interpolate(&self.shear_pa_per_n[position], x)
    }
}

/// The straight line the stress is sampled on.
#[derive(Clone, Copy, Debug)]
pub struct CrackLine {
    /// The mouth (m).
    pub mouth: [f64; 2],
    /// Unit direction from the mouth to the tip.
    pub direction: [f64; 2],
    /// Length sampled (m).
    pub length_m: f64,
}

/// Solves `mesh` (bore group `fixed` held, `force_n` along each position's direction on its
/// strip) and samples σ_nn, τ_nt per newton at `samples + 1` points of `line`. Errors when a
/// sample point is outside the mesh or `samples < 2`.
#[allow(clippy::too_many_arguments)]
pub fn crack_line_stress(
    mesh: &Mesh,
    analysis: Analysis,
    material: Material,
    thickness_m: f64,
    fixed: &str,
    positions: &[LoadPosition],
    force_n: f64,
    line: &CrackLine,
    samples: usize,
) -> Result<CrackLineStress, FemError> {
    if samples < 2 || !(line.length_m.is_finite() && line.length_m > 0.0) || positions.is_empty() {
        return Err(FemError::Input(format!(
            "crack line stress: {samples} samples on {} m for {} load positions; expected ≥ 2 samples on a positive length and ≥ 1 position",
            line.length_m,
            positions.len()
        )));
    }
    let solved = solve_positions(
        mesh,
        analysis,
        material,
        thickness_m,
        fixed,
        positions,
        force_n,
    )?;
    let (model, us) = (&solved.model, &solved.displacements);
    let loc = PointLocator::new(model)?;
    let d = line.direction;
    let n = [-d[1], d[0]];
    let distance_m: Vec<f64> = (0..=samples)
        .map(|k| line.length_m * k as f64 / samples as f64)
        .collect();
    let mut normal = vec![Vec::with_capacity(samples + 1); positions.len()];
    let mut shear = normal.clone();
    for &x in &distance_m {
        let p = [line.mouth[0] + x * d[0], line.mouth[1] + x * d[1], 0.0];
        let hits = loc.locate(model, p);
        if hits.is_empty() {
            return Err(FemError::Input(format!(
                "crack line stress: the point {:.4} mm from the mouth, ({:.5}, {:.5}) mm, is outside the mesh",
                x * 1e3,
                p[0] * 1e3,
                p[1] * 1e3
            )));
        }
        for (i, u) in us.iter().enumerate() {
            let s = stress_at(model, &hits, u).ok_or_else(|| {
                FemError::Input("crack line stress: no stress at a located point".into())
            })?;
            let sn = [
                s[0][0] * n[0] + s[0][1] * n[1],
                s[1][0] * n[0] + s[1][1] * n[1],
            ];
            normal[i].push((sn[0] * n[0] + sn[1] * n[1]) / force_n);
            shear[i].push((sn[0] * d[0] + sn[1] * d[1]) / force_n);
        }
    }
    Ok(CrackLineStress {
        distance_m,
        normal_pa_per_n: normal,
        shear_pa_per_n: shear,
    })
}

/// [`crack_line_stress`] of the cracked mesh `m` of the gear file, given its closed (uncracked)
/// mesh `closed`: the gear file's `[fe]`, load positions and crack line (mouth, direction, depth).
pub fn closed_crack_line_stress(
    p: &GearFile,
    m: &MeshConfig,
    closed: &Mesh,
    samples: usize,
) -> Result<CrackLineStress, String> {
    let fe = p.fe.as_ref().ok_or("the gear file has no [fe] table")?;
    let q = m
        .crack_depth_m
        .ok_or_else(|| format!("{} has no crack_depth_m", m.msh))?;
    let (positions, _, _) = load_positions(p, m)?;
    let (_, _, profile) = p.mesh_inputs(m).map_err(|e| e.to_string())?;
    let c = p
        .crack_of(m, &profile)
        .map_err(|e| e.to_string())?
        .ok_or_else(|| format!("{}: the gear file has no [crack]", m.msh))?;
    let stage = p.stage(&m.stage).map_err(|e| e.to_string())?;
    let line = CrackLine {
        mouth: c.mouth,
        direction: c.direction,
        length_m: q,
    };
    crack_line_stress(
        closed,
        fe.analysis,
        fe.material(),
        m.face_width_m.unwrap_or(stage.face_width_m),
        "bore",
        &positions,
        fe.force_n,
        &line,
        samples,
    )
    .map_err(|e| format!("{}: {e}", m.msh))
}
