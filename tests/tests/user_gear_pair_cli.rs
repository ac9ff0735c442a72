//! `gearfe stiffness` on a gear pair that is not the rig's, from its gear data alone: the gear
//! file crates/gear/tests/data/user_gears.toml (a z 21/37, m 3 mm spur pair and a helical pair)
//! has no [[mesh]] entries and of [fe] only the material; its meshes default from the module
//! (crates/gear/src/geometry/defaults.toml) and are made by `gearfe stiffness` with gmsh, in a
//! scratch folder (never in git).
//!
//! Goal: with gmsh on PATH, the spur stage's mean FE mesh stiffness within 25 % of ISO 6336-1
//! Method B's theoretical c_γα,th·b = c_γα·b / C_M, the reference and band of the rig's spur
//! stage in crates/gear/tests/mesh_fe.rs (ISO's C_M = 0.8 is the step to measured, imperfect
//! gears, which the ideal FE model does not have). Without gmsh (PATH without it, always
//! checked): an error naming the gear file, the missing mesh and how to get gmsh.

use gearfe_e2e::{gearfe, root, scratch};
use gearfe_gear::analytic::iso6336::iso6336_method_b;
use gearfe_gear::geometry::config::GearFile;
use gearfe_gear::geometry::freshness::{mesh_state, MeshState};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The user's gear file copied into a scratch folder (its meshes are made beside it).
fn user_file(name: &str) -> PathBuf {
    let dir = scratch(name);
    let file = dir.join("user_gears.toml");
    std::fs::copy(root().join("crates/gear/tests/data/user_gears.toml"), &file).unwrap();
    file
}

fn stiffness(file: &Path, out: &Path) -> Command {
    let mut c = gearfe();
    c.arg("stiffness")
        .arg("--gears")
        .arg(file)
        .args(["--stage", "spur", "--components", "none", "--out"])
        .arg(out);
    c
}

#[test]
fn without_gmsh_the_error_names_the_file_the_mesh_and_how_to_get_gmsh() {
    let file = user_file("user_pair_no_gmsh");
    let o = stiffness(&file, &file.with_file_name("out"))
        .env("PATH", "/nonexistent")
        .output()
        .unwrap();
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    for needle in [
        "user_gears.toml",
        "z21_whole_2d.msh does not exist",
        "apt-get install gmsh",
        "gearfe mesh",
    ] {
        assert!(err.contains(needle), "`{err}` lacks `{needle}`");
    }
}

#[test]
fn with_gmsh_the_meshes_are_made_and_the_stiffness_is_iso_6336s() {
    let gmsh = Command::new("gmsh").arg("--version").output();
    if !gmsh.is_ok_and(|o| o.status.success()) {
        eprintln!("gmsh is not on PATH: the FE path is not run (apt-get install gmsh)");
        return;
    }
    let file = user_file("user_pair_gmsh");
    let out = file.with_file_name("out");
    let o = stiffness(&file, &out).output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    for msh in ["z21_whole_2d.msh", "z37_whole_2d.msh"] {
        assert!(err.contains(&format!("made {msh} with gmsh")), "{err}");
    }
    // the meshes are the ones the gear file describes now
    let p = GearFile::load(&file).unwrap();
    for m in p
        .mesh
        .iter()
        .filter(|m| m.stage == "spur" && m.refine == 1.0)
    {
        assert_eq!(
            mesh_state(&p, file.parent().unwrap(), m).unwrap(),
            MeshState::Fresh,
            "{}",
            m.msh
        );
    }
    let doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("stiffness.json")).unwrap())
            .unwrap();
    let mean = doc["gear_meshes"]["spur"]["load_cases"][0]["mean_n_per_m"]
        .as_f64()
        .unwrap();
    let st = p.stage("spur").unwrap();
    let iso = iso6336_method_b(&p.iso_input(st).unwrap()).unwrap();
    let iso_th = iso.mesh_stiffness_n_per_m(st.face_width_m * 1e3) / iso.c_m;
    eprintln!(
        "z 21/37, m 3 mm: FE mean {mean:.4e} N/m, ISO c_γα,th·b {iso_th:.4e} N/m: FE/ISO_th {:.3}",
        mean / iso_th
    );
    assert!((mean / iso_th - 1.0).abs() < 0.25, "{mean} vs {iso_th}");
}
