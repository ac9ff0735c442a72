//! Is a mesh still made from the geometry the gear file describes now?
//!
//! The gear file's meshes follow the contract of [`gearfe_msh::fresh`]: the `.geo` source is a
//! pure function of the gear file ([`GearFile::geo`]; one `.geo` serves the refinement levels
//! and crack depths of a gear), and every `.msh` is meshed from the `.geo` beside it, so a mesh
//! is *fresh* when its `.msh` exists and the `.geo` on disk equals what the code writes now.
//! [`ensure_mesh`] regenerates a missing or stale mesh with gmsh where gmsh is installed and
//! says exactly what to do where it is not; [`ensure_stage_meshes`] does it for every mesh the FE
//! stiffness of a stage reads (so a new gear file needs no committed meshes).

use super::config::{mesh_with_gmsh, GearFile, MeshConfig};
use crate::fe::cracked::crack_meshes_for_level;
use crate::fe::stage::model_mesh;
use gearfe_msh::fresh::{ensure, state, Source};
pub use gearfe_msh::fresh::{Ensured, MeshState};
use std::path::{Path, PathBuf};

const FIX_MISSING: &str = "install gmsh with `apt-get install gmsh` and run again, or make the meshes where gmsh is installed with `gearfe mesh GEAR_FILE` and copy them beside the gear file";
const FIX_STALE: &str =
    "install gmsh with `apt-get install gmsh`, or revert the gear file to the committed geometry";

fn source<'a>(geo: &'a Path, text: &'a str) -> Source<'a> {
    Source {
        geo,
        text,
        part: "the gear file",
        fix_missing: FIX_MISSING,
        fix_stale: FIX_STALE,
    }
}

/// The state of mesh `m` of `p`, whose files live in `dir` ([`gearfe_msh::fresh::state`]).
pub fn mesh_state(p: &GearFile, dir: &Path, m: &MeshConfig) -> Result<MeshState, String> {
    if !dir.join(&m.msh).is_file() {
        return Ok(MeshState::Missing);
    }
    let want = p.geo(m).map_err(|e| format!("{}: {e}", m.geo))?;
    let geo = dir.join(format!("{}.geo", m.geo));
    Ok(state(&source(&geo, &want), &dir.join(&m.msh)))
}

/// Makes sure mesh `m` is fresh ([`gearfe_msh::fresh::ensure`]): a fresh mesh is reused; a
/// missing or stale one is (re)made by running `gmsh` (the program name or path) on the `.geo`
/// the gear file gives now, together with every other existing mesh of the gear file made from
/// the same `.geo` when it is stale. Without gmsh the error names the mesh, why it cannot be
/// used, and how to fix it.
pub fn ensure_mesh(
    p: &GearFile,
    dir: &Path,
    m: &MeshConfig,
    gmsh: &str,
) -> Result<Ensured, String> {
    let text = p.geo(m).map_err(|e| format!("{}: {e}", m.geo))?;
    let geo = dir.join(format!("{}.geo", m.geo));
    let made_from_geo: Vec<&MeshConfig> = p.mesh.iter().filter(|o| o.geo == m.geo).collect();
    let siblings: Vec<PathBuf> = made_from_geo.iter().map(|o| dir.join(&o.msh)).collect();
    let mut make = |msh: &Path, geo: &Path, out: &Path| {
        let cfg = made_from_geo
            .iter()
            .copied()
            .find(|o| dir.join(&o.msh) == msh)
            .unwrap_or(m);
        mesh_with_gmsh(gmsh, geo, out, cfg)
    };
    ensure(
        &source(&geo, &text),
        &dir.join(&m.msh),
        &siblings,
        &mut make,
    )
}

/// Makes sure every mesh the FE stiffness of `stage` reads at level `refine` is fresh
/// ([`ensure_mesh`] with `gmsh`): the whole-gear model of both gears and the stage's cracked
/// pinions of that level. `file` is the gear file (the meshes live beside it; errors name it).
/// Returns the meshes made, each with the state it was in.
pub fn ensure_stage_meshes(
    p: &GearFile,
    file: &Path,
    stage: &str,
    refine: f64,
    gmsh: &str,
) -> Result<Vec<(String, MeshState)>, String> {
    let dir = file.parent().unwrap_or(Path::new(""));
    let in_file = |e: String| format!("{}: {e}", file.display());
    p.stage(stage).map_err(|e| in_file(e.to_string()))?;
    let mut made = Vec::new();
    for g in 0..2 {
        let m = model_mesh(p, stage, g, refine).map_err(in_file)?;
        let cracked = crack_meshes_for_level(p, stage, g, refine);
        for m in std::iter::once(m).chain(cracked) {
            if let Ensured::Regenerated(state) = ensure_mesh(p, dir, m, gmsh).map_err(in_file)? {
                made.push((m.msh.clone(), state));
            }
        }
    }
    Ok(made)
}
