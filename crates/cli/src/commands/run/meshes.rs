//! Step 2 of `gearfe run`, and the first step of `gearfe stiffness`: the gear model meshes of
//! every FE stage at the run's level (the healthy whole gears and the cracked pinions) are fresh
//! (made from the geometry the gear file describes now); a missing or stale one is made with
//! gmsh where it is installed, and is an error naming the file, the reason and the fix where it
//! is not (`gearfe_gear::geometry::freshness`).

use super::rig::Rig;
use gearfe_gear::geometry::config::GearFile;
use gearfe_gear::geometry::freshness::ensure_stage_meshes;
use std::path::Path;

/// Checks (and where needed makes) the meshes; returns the names of the meshes made.
pub fn ensure_meshes(rig: &Rig) -> Result<Vec<String>, String> {
    let refine = super::super::stiffness::level_refine(&rig.level)?;
    let stages: Vec<&str> = rig.stages.iter().map(String::as_str).collect();
    ensure_gear_meshes(&rig.gears, &rig.gears_file, &stages, refine, &rig.gmsh)
}

/// The meshes of `gearfe stiffness --gears FILE --stage STAGE|all --level LEVEL`, with the gmsh
/// on PATH.
pub fn ensure_for_stiffness(file: &Path, stage: &str, level: &str) -> Result<(), String> {
    let p = GearFile::load(file).map_err(|e| e.to_string())?;
    let stages: Vec<&str> = if stage == "all" {
        p.stage.iter().map(|s| s.name.as_str()).collect()
    } else {
        vec![stage]
    };
    let refine = super::super::stiffness::level_refine(level)?;
    ensure_gear_meshes(&p, file, &stages, refine, "gmsh").map(|_| ())
}

fn ensure_gear_meshes(
    p: &GearFile,
    file: &Path,
    stages: &[&str],
    refine: f64,
    gmsh: &str,
) -> Result<Vec<String>, String> {
    let mut made = Vec::new();
    for stage in stages {
        for (msh, state) in ensure_stage_meshes(p, file, stage, refine, gmsh)? {
            eprintln!("made {msh} with gmsh (it was {state:?})");
            made.push(msh);
        }
    }
    Ok(made)
}
