//! The cracked pinion of a spur stage: the tooth stiffness of the cracked tooth at the load
//! positions and the mesh stiffness over one pinion revolution with that tooth in the mesh once.
//!
//! Per crack depth (each a cracked mesh of `rig_gears.toml`, the crack of `[crack]`), the FE model
//! is solved twice with one factorization each: cracked, and with the crack closed (the same mesh
//! with the crack faces' twin nodes merged back, [`super::crack::close_crack`]). Their difference
//! is the compliance the crack adds, free of mesh differences: ΔC = C_cracked − C_closed for every
//! influence coefficient (the tooth's own and its neighbours'). The tooth that enters the mesh
//! cycle is the healthy model's (the one of the healthy curve) plus ΔC, so the cracked curve
//! differs from the healthy curve only while the cracked tooth is in contact, and tends to it as
//! the depth goes to 0. (The cracked mesh's own tooth table differs from the healthy mesh's by
//! the 1–2 % noise of the section measure between meshes even where the crack changes nothing:
//! see `crates/gear/tests/crack_fe.rs`.)

use super::crack::{close_crack, crack_faces};
use super::mesh_cycle::{cycle_mean, mesh_cycle, CyclePoint, GearTeeth, PairGeometry, Slice};
use super::mesh_tooth::tooth_of_mesh;
use super::tooth::ToothStiffness;
use crate::geometry::config::{GearFile, MeshConfig};
use crate::geometry::crack::RootCrackGeometry;
use crate::geometry::geo::Teeth;
use serde::Serialize;
use std::path::Path;
use std::time::Instant;

/// The cracked tooth of one crack depth.
#[derive(Clone, Debug, Serialize)]
pub struct CrackedTooth {
    /// The cracked mesh (path as read).
    pub mesh: String,
    /// Crack depth q (m).
    pub crack_depth_m: f64,
    /// Crack angle υ to the tooth centre line (deg).
    pub crack_angle_deg: f64,
    /// The crack mouth on the drive fillet of tooth 0 (m) and its radius (m).
    pub mouth_m: [f64; 2],
    /// Radius of the mouth (m).
    pub mouth_radius_m: f64,
    /// Depth at which the crack tip reaches the tooth centre line (m).
    pub depth_to_centre_line_m: f64,
    /// Node pairs on the crack faces (duplicated by gmsh's Plugin(Crack)).
    pub crack_node_pairs: usize,
    /// The cracked model.
    pub cracked: ToothStiffness,
    /// The same mesh with the crack closed.
    pub closed: ToothStiffness,
    /// The healthy model's tooth plus the compliance the crack adds: the tooth of the cycle.
    pub applied: ToothStiffness,
}

impl CrackedTooth {
    /// k_cracked / k_closed at each load position (same mesh).
    pub fn stiffness_ratio(&self) -> Vec<f64> {
        self.cracked
            .positions
            .iter()
            .zip(&self.closed.positions)
            .map(|(c, h)| c.k_n_per_m / h.k_n_per_m)
            .collect()
    }
}

/// The mesh stiffness of the stage with one cracked pinion tooth.
#[derive(Clone, Debug, Serialize)]
pub struct CrackedMeshStiffness {
    /// The cracked tooth.
    pub tooth: CrackedTooth,
    /// Which pinion tooth is cracked (0 = the tooth entering the mesh at pinion angle 0).
    pub cycle_tooth: u32,
    /// The cycle over one pinion revolution, on the angles of the healthy cycle.
    pub cycle: Vec<CyclePoint>,
    /// The mean of the independent-pairs curve over the revolution, integrated between the
    /// jumps ([`super::mesh_cycle::cycle_mean`]), not the sample mean of `cycle`.
    pub mean_n_per_m: f64,
    /// Wall time of this depth (read, two factorizations, cycle), s.
    pub elapsed_s: f64,
}

impl CrackedMeshStiffness {
    /// Mean of the independent-pairs curve over the revolution (integrated).
    pub fn mean(&self) -> f64 {
        self.mean_n_per_m
    }
}

/// The cracked meshes of gear `g` of `stage` at level `refine`, by increasing depth.
pub fn crack_meshes<'a>(
    p: &'a GearFile,
    stage: &str,
    g: usize,
    refine: f64,
) -> Vec<&'a MeshConfig> {
    let mut v: Vec<&MeshConfig> = p
        .mesh
        .iter()
        .filter(|m| {
            m.stage == stage
                && m.gear == g
                && m.dim == 2
                && m.teeth == Teeth::Whole
                && m.refine == refine
                && m.crack_depth_m.is_some()
        })
        .collect();
    v.sort_by(|a, b| {
        a.crack_depth_m
            .unwrap_or(0.0)
            .total_cmp(&b.crack_depth_m.unwrap_or(0.0))
    });
    v
}

/// `healthy` with the compliance `cracked − closed` added to every influence coefficient
/// (the tables must have the same load positions).
pub fn with_added_compliance(
    healthy: &ToothStiffness,
    cracked: &ToothStiffness,
    closed: &ToothStiffness,
) -> Result<ToothStiffness, String> {
    let n = healthy.positions.len();
    if cracked.positions.len() != n || closed.positions.len() != n {
        return Err(format!(
            "the cracked model has {} load positions, the healthy one {n}",
            cracked.positions.len()
        ));
    }
    let mut out = healthy.clone();
    for o in 0..out.influence_m_per_n.len() {
        for i in 0..n {
            for j in 0..n {
                out.influence_m_per_n[o][i][j] +=
                    cracked.influence_m_per_n[o][i][j] - closed.influence_m_per_n[o][i][j];
            }
        }
    }
    for (i, pos) in out.positions.iter_mut().enumerate() {
        let c = out.influence_m_per_n[1][i][i];
        if !(c.is_finite() && c > 0.0) {
            return Err(format!("cracked compliance at position {i} is {c} m/N"));
        }
        pos.compliance_m_per_n = c;
        pos.k_n_per_m = 1.0 / c;
        pos.strip_compliance_m_per_n += cracked.positions[i].strip_compliance_m_per_n
            - closed.positions[i].strip_compliance_m_per_n;
    }
    Ok(out)
}

/// The cracked tooth of mesh `m` (a cracked mesh), against the healthy model's tooth `healthy`.
pub fn cracked_tooth(
    p: &GearFile,
    dir: &Path,
    m: &MeshConfig,
    healthy: &ToothStiffness,
) -> Result<CrackedTooth, String> {
    let q = m
        .crack_depth_m
        .ok_or_else(|| format!("{} has no crack_depth_m", m.msh))?;
    let path = dir.join(&m.msh);
    let mesh = gearfe_msh::read(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let faces = crack_faces(&mesh).map_err(|e| format!("{}: {e}", path.display()))?;
    let (crack_length, pairs) = (faces.length_m, faces.pairs.len());
    if (crack_length - q).abs() > 1e-6 * q.max(1e-3) {
        return Err(format!(
            "{}: the crack in the mesh is {crack_length} m long, rig_gears.toml says {q} m: regenerate the mesh",
            path.display()
        ));
    }
    let closed_mesh = close_crack(&mesh, &faces);
    let cracked = tooth_of_mesh(p, m, &mesh)?;
    let closed = tooth_of_mesh(p, m, &closed_mesh)?;
    let applied = with_added_compliance(healthy, &cracked, &closed)?;
    let (_, _, profile) = p.mesh_inputs(m).map_err(|e| e.to_string())?;
    let geom: RootCrackGeometry = p
        .crack_of(m, &profile)
        .map_err(|e| e.to_string())?
        .ok_or("no crack")?;
    Ok(CrackedTooth {
        mesh: path.display().to_string(),
        crack_depth_m: q,
        crack_angle_deg: geom.spec.angle_deg,
        mouth_m: geom.mouth,
        mouth_radius_m: geom.mouth[0].hypot(geom.mouth[1]),
        depth_to_centre_line_m: geom.depth_to_centre_line(),
        crack_node_pairs: pairs,
        cracked,
        closed,
        applied,
    })
}

/// The transverse geometry of a spur stage's pair and its contact compliance (Yang & Lin, as in
/// [`super::stage`]).
fn pair_geometry(p: &GearFile, stage: &str) -> Result<(PairGeometry, f64), String> {
    let st = p.stage(stage).map_err(|e| e.to_string())?;
    if st.helix_angle_deg != 0.0 {
        return Err(format!(
            "{stage} is helical: the cracked tooth is a 2-D spur model only"
        ));
    }
    let fe = p.fe.as_ref().ok_or("the gear file has no [fe] table")?;
    let pair = p.pair(st).map_err(|e| e.to_string())?;
    let kh = crate::analytic::hertz::hertz_stiffness(
        fe.youngs_modulus,
        fe.poisson_ratio,
        fe.youngs_modulus,
        fe.poisson_ratio,
        st.face_width_m,
    )
    .map_err(|e| e.to_string())?;
    Ok((
        PairGeometry {
            base_radius_m: [pair.gears[0].base_radius, pair.gears[1].base_radius],
            tip_radius_m: [pair.gears[0].tip_radius, pair.gears[1].tip_radius],
            teeth: st.teeth,
            centre_distance_m: pair.centre_distance,
        },
        1.0 / kh,
    ))
}

/// The cracked meshes a run at level `refine` uses: those of that level, or, when that level
/// has none (the fine level is not committed with cracks), those of the level nearest to it
/// (by |ln(refine_mesh / refine)|; the larger refine on a tie, the cheaper). The crack enters
/// the cycle as the compliance it adds to the healthy tooth, C_cracked − C_closed on one mesh
/// (see the module doc), which changes by < 0.5 % between levels (`crates/gear/tests/crack_fe.rs`),
/// so the healthy teeth of one level and the crack of another combine.
pub fn crack_meshes_for_level<'a>(
    p: &'a GearFile,
    stage: &str,
    g: usize,
    refine: f64,
) -> Vec<&'a MeshConfig> {
    let here = crack_meshes(p, stage, g, refine);
    if !here.is_empty() {
        return here;
    }
    let distance = |r: f64| (r / refine).ln().abs();
    let nearest = p
        .mesh
        .iter()
        .filter(|m| m.stage == stage && m.gear == g && m.crack_depth_m.is_some() && m.refine > 0.0)
        .map(|m| m.refine)
        .min_by(|a, b| distance(*a).total_cmp(&distance(*b)).then(b.total_cmp(a)));
    match nearest {
        Some(r) => crack_meshes(p, stage, g, r),
        None => Vec::new(),
    }
}

/// Every cracked pinion mesh of `stage` at level `refine` (or the nearest level that has them,
/// [`crack_meshes_for_level`]), in parallel over the depths: the
/// cracked tooth and the mesh cycle with it, on the healthy teeth `[pinion, wheel]` of the
/// stage's healthy run (same steps per pitch, so the same angles as its curve).
pub fn cracked_stage(
    p: &GearFile,
    dir: &Path,
    stage: &str,
    refine: f64,
    healthy: &[ToothStiffness; 2],
) -> Result<Vec<CrackedMeshStiffness>, String> {
    let fe = p.fe.as_ref().ok_or("the gear file has no [fe] table")?;
    let spec = p.crack.as_ref();
    let meshes = crack_meshes_for_level(p, stage, 0, refine);
    if meshes.is_empty() {
        return Ok(Vec::new());
    }
    let cycle_tooth = spec.map(|s| s.cycle_tooth).unwrap_or(0);
    let (geom, c_h) = pair_geometry(p, stage)?;
    let one = |m: &MeshConfig| -> Result<CrackedMeshStiffness, String> {
        let t0 = Instant::now();
        let tooth = cracked_tooth(p, dir, m, &healthy[0])?;
        let pin = GearTeeth {
            healthy: &healthy[0],
            cracked: Some((&tooth.applied, cycle_tooth)),
            ahead: -1,
        };
        let whl = GearTeeth {
            healthy: &healthy[1],
            cracked: None,
            ahead: 1,
        };
        let cycle = mesh_cycle(&geom, &pin, &whl, c_h, fe.steps_per_pitch)?;
        let [mean_n_per_m, _] = cycle_mean(&geom, &pin, &whl, c_h, &[Slice::SPUR])?;
        Ok(CrackedMeshStiffness {
            tooth,
            cycle_tooth,
            cycle,
            mean_n_per_m,
            elapsed_s: t0.elapsed().as_secs_f64(),
        })
    };
    std::thread::scope(|s| {
        let handles: Vec<_> = meshes.iter().map(|m| s.spawn(|| one(m))).collect();
        handles
            .into_iter()
            .map(|h| {
                h.join()
                    .map_err(|_| "a cracked-tooth run panicked".to_string())?
            })
            .collect()
    })
}
