//! FE tooth stiffness of a gear of the gear file on its committed mesh: the load positions
//! (strips `load_k` of the drive flank of tooth 0, from the pair's path of contact), the tooth
//! frame (tooth 0 along +y, drive flank on +x, tooth T turned T·2π/z counter-clockwise), and
//! the run with one factorization.

use super::tooth::{tooth_stiffness, LoadPosition, SectionSpec, ToothFrame, ToothStiffness};
use crate::geometry::config::{GearFile, MeshConfig};
use crate::geometry::profile::ToothProfile;
use gearfe_msh::Mesh;

/// Load positions and tooth frame of mesh `m` of the gear file.
pub fn load_positions(
    p: &GearFile,
    m: &MeshConfig,
) -> Result<(Vec<LoadPosition>, ToothFrame, f64), String> {
    let (pair, strips, profile): (_, _, ToothProfile) =
        p.mesh_inputs(m).map_err(|e| e.to_string())?;
    let g = m.gear;
    let z = pair.gears[g].spec.teeth as f64;
    let width = m
        .strip_width_m
        .unwrap_or(p.stage(&m.stage).map_err(|e| e.to_string())?.strip_width_m);
    let mut out = Vec::new();
    for s in &strips[g] {
        let a = profile.flank_point_at_roll(s.roll);
        let h = 1e-6;
        let (b, c) = (
            profile.flank_point_at_roll(s.roll + h),
            profile.flank_point_at_roll(s.roll - h),
        );
        let t = [b[0] - c[0], b[1] - c[1]];
        let tn = (t[0] * t[0] + t[1] * t[1]).sqrt();
        // The normal of the +x (drive) flank that points into the tooth has a negative x part.
        let mut n = [t[1] / tn, -t[0] / tn];
        if n[0] > 0.0 {
            n = [-n[0], -n[1]];
        }
        out.push(LoadPosition {
            group: format!("load_{}", s.index),
            point: [a[0], a[1], 0.0],
            direction: [n[0], n[1], 0.0],
            roll_angle_rad: s.roll,
            radius_m: s.radius,
        });
    }
    out.sort_by(|a, b| a.roll_angle_rad.total_cmp(&b.roll_angle_rad));
    let frame = ToothFrame {
        centre: [0.0; 3],
        tooth_angle_rad: std::f64::consts::FRAC_PI_2,
        pitch_angle_rad: 2.0 * std::f64::consts::PI / z,
    };
    Ok((out, frame, width))
}

/// Runs the tooth stiffness of mesh `m` (already read as `mesh`) with the gear file's `[fe]`.
pub fn tooth_of_mesh(p: &GearFile, m: &MeshConfig, mesh: &Mesh) -> Result<ToothStiffness, String> {
    tooth_of_mesh_with(p, m, mesh, false)
}

/// [`tooth_of_mesh`], loading either the whole strips (`load_k`) or their middle halves
/// (`half_load_k`: the same positions with half the width, on the same mesh).
pub fn tooth_of_mesh_with(
    p: &GearFile,
    m: &MeshConfig,
    mesh: &Mesh,
    half_strips: bool,
) -> Result<ToothStiffness, String> {
    let fe = p.fe.as_ref().ok_or("the gear file has no [fe] table")?;
    let stage = p.stage(&m.stage).map_err(|e| e.to_string())?;
    let (mut positions, frame, _width) = load_positions(p, m)?;
    if half_strips {
        for pos in &mut positions {
            pos.group = format!("half_{}", pos.group);
        }
    }
    let spec = SectionSpec {
        band_m: fe.section_band_m,
        exclusion_m: stage.section_exclusion_m.unwrap_or(fe.section_exclusion_m),
    };
    let thickness = m.face_width_m.unwrap_or(stage.face_width_m);
    tooth_stiffness(
        mesh,
        fe.analysis,
        fe.material(),
        thickness,
        "bore",
        &positions,
        &frame,
        &spec,
        fe.force_n,
    )
    .map_err(|e| format!("{}: {e}", m.msh))
}
