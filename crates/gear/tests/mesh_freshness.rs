//! A mesh is used only when it is made from the geometry the gear pipeline describes now.
//!
//! Goal: the committed meshes are fresh; a mesh whose `.msh` is missing, or whose `.geo` differs
//! from what the pipeline gives after a geometry change (here: a larger bore), is found out, and
//! without gmsh [`ensure_mesh`] refuses it with a message naming the file, the reason and the fix
//! (no silently wrong stiffness from an old mesh). gmsh is not needed: the "no gmsh" case uses
//! a program that does not exist.

use gearfe_gear::geometry::config::GearFile;
use gearfe_gear::geometry::freshness::{ensure_mesh, mesh_state, Ensured, MeshState};
use std::path::PathBuf;

fn gears_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../meshes/gears")
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("gearfe_freshness_{name}_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn committed_whole_gear_meshes_are_fresh() {
    let dir = gears_dir();
    let p = GearFile::load(&dir.join("rig_gears.toml")).unwrap();
    for m in p.mesh.iter().filter(|m| dir.join(&m.msh).is_file()) {
        assert_eq!(
            mesh_state(&p, &dir, m).unwrap(),
            MeshState::Fresh,
            "{}",
            m.msh
        );
        assert_eq!(
            ensure_mesh(&p, &dir, m, "/nonexistent/gmsh").unwrap(),
            Ensured::Reused
        );
    }
}

#[test]
fn changed_geometry_makes_the_mesh_stale_and_is_refused_without_gmsh() {
    let src = gears_dir();
    let d = scratch("stale");
    let text = std::fs::read_to_string(src.join("rig_gears.toml")).unwrap();
    for f in ["z18_whole_2d.geo", "z18_whole_2d_coarse.msh"] {
        std::fs::copy(src.join(f), d.join(f)).unwrap();
    }
    let p = GearFile::from_toml(&text, "rig_gears.toml").unwrap();
    let m = p
        .mesh
        .iter()
        .find(|m| m.msh == "z18_whole_2d_coarse.msh")
        .unwrap();
    assert_eq!(mesh_state(&p, &d, m).unwrap(), MeshState::Fresh);

    // A 45 mm bore instead of 40 mm on stage 2 changes the .geo the pipeline writes.
    let changed = text.replacen(
        "bore_radius_m = [0.020, 0.020]\n",
        "bore_radius_m = [0.0225, 0.0225]\n",
        1,
    );
    assert_ne!(changed, text, "the test's edit must apply");
    let q = GearFile::from_toml(&changed, "rig_gears.toml").unwrap();
    let m = q
        .mesh
        .iter()
        .find(|m| m.msh == "z18_whole_2d_coarse.msh")
        .unwrap();
    assert_eq!(mesh_state(&q, &d, m).unwrap(), MeshState::Stale);
    let err = ensure_mesh(&q, &d, m, "/nonexistent/gmsh").unwrap_err();
    for needle in [
        "z18_whole_2d_coarse.msh is stale",
        "not found",
        "apt-get install gmsh",
    ] {
        assert!(err.contains(needle), "`{err}` should contain `{needle}`");
    }

    let fine = q
        .mesh
        .iter()
        .find(|m| m.msh == "z18_whole_2d_fine.msh")
        .unwrap();
    assert_eq!(mesh_state(&q, &d, fine).unwrap(), MeshState::Missing);
    let err = ensure_mesh(&q, &d, fine, "/nonexistent/gmsh").unwrap_err();
    assert!(err.contains("does not exist"), "{err}");
    let _ = std::fs::remove_dir_all(&d);
}
