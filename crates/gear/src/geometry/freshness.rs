//! Is a mesh still made from the geometry the gear file describes now?
//!
//! The `.geo` source is a pure function of the gear file ([`GearFile::geo`]), and every `.msh`
//! is meshed from the `.geo` beside it. So a mesh is *fresh* when its `.msh` exists and the
//! `.geo` on disk equals what the code writes now; otherwise the geometry (or the code that
//! writes it) changed since the mesh was made, and using the mesh would give a silently wrong
//! answer. [`ensure_mesh`] regenerates such a mesh with gmsh where gmsh is installed and says
//! exactly what to do where it is not; [`ensure_stage_meshes`] does it for every mesh the FE
//! stiffness of a stage reads (so a new gear file needs no committed meshes).

use super::config::{mesh_with_gmsh, GearFile, MeshConfig};
use crate::fe::cracked::crack_meshes_for_level;
use crate::fe::stage::model_mesh;
use std::path::Path;

/// State of one mesh of the gear file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum MeshState {
    /// The `.msh` exists and its `.geo` equals the generator's output.
    Fresh,
    /// The `.msh` file does not exist.
    Missing,
    /// The `.geo` beside the `.msh` is missing or differs from the generator's output.
    Stale,
}

/// What [`ensure_mesh`] did.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Ensured {
    /// The existing mesh is used as it is.
    Reused,
    /// The mesh was (re)made with gmsh; the state it was in before.
    Regenerated(MeshState),
}

/// The state of mesh `m` of `p`, whose files live in `dir`.
pub fn mesh_state(p: &GearFile, dir: &Path, m: &MeshConfig) -> Result<MeshState, String> {
    if !dir.join(&m.msh).is_file() {
        return Ok(MeshState::Missing);
    }
    let want = p.geo(m).map_err(|e| format!("{}: {e}", m.geo))?;
    let geo = dir.join(format!("{}.geo", m.geo));
    match std::fs::read_to_string(&geo) {
        Ok(text) if text == want => Ok(MeshState::Fresh),
        _ => Ok(MeshState::Stale),
    }
}

/// Makes sure mesh `m` is fresh: a fresh mesh is reused; a missing or stale one is (re)made by
/// running `gmsh` (the program name or path) on a newly written `.geo`. Without gmsh the error
/// names the mesh, why it cannot be used, and how to fix it.
pub fn ensure_mesh(
    p: &GearFile,
    dir: &Path,
    m: &MeshConfig,
    gmsh: &str,
) -> Result<Ensured, String> {
    let state = mesh_state(p, dir, m)?;
    if state == MeshState::Fresh {
        return Ok(Ensured::Reused);
    }
    let msh = dir.join(&m.msh);
    let why = match state {
        MeshState::Missing => format!("{} does not exist", msh.display()),
        _ => format!(
            "{} is stale: the geometry of the gear file changed since it was made ({}.geo differs from what the gear file gives now)",
            msh.display(),
            m.geo
        ),
    };
    let geo = dir.join(format!("{}.geo", m.geo));
    let text = p.geo(m).map_err(|e| format!("{}: {e}", m.geo))?;
    std::fs::write(&geo, text).map_err(|e| format!("{}: {e}", geo.display()))?;
    let fix = match state {
        MeshState::Missing => "install gmsh with `apt-get install gmsh` and run again, or make the meshes where gmsh is installed with `gearfe mesh GEAR_FILE` and copy them beside the gear file",
        _ => "install gmsh with `apt-get install gmsh`, or revert the gear file to the committed geometry",
    };
    mesh_with_gmsh(gmsh, &geo, &msh, m)
        .map_err(|e| format!("{why}, and it could not be made: {e}\n({fix})"))?;
    Ok(Ensured::Regenerated(state))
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
