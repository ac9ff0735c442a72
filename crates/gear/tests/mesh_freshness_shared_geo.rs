//! One `.geo` serves several meshes of the gear file (the refinement levels of a whole gear, the
//! crack depths of a cracked one). When the geometry changes, every existing mesh made from that
//! `.geo` is stale, not only the one a run asks for: remaking one and writing the new `.geo`
//! beside the others would make them look fresh (`gearfe_msh::fresh`).
//!
//! Goal: after a bore change, [`ensure_mesh`] of the coarse stage-2 wheel remakes the default
//! level's mesh too (both then hold the new source), leaves the missing fine one missing, and
//! a failed run leaves the old `.geo`, so both stay stale. gmsh is not needed: the "gmsh" here is
//! a script that copies the `.geo` into the `.msh`.

use gearfe_gear::geometry::config::GearFile;
use gearfe_gear::geometry::freshness::{ensure_mesh, mesh_state, Ensured, MeshState};
use std::os::unix::fs::PermissionsExt;
use std::path::{Path, PathBuf};

fn gears_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../meshes/gears")
}

/// A stand-in for gmsh: `fake GEO … -o MSH` copies GEO to MSH.
fn fake_gmsh(dir: &Path) -> String {
    let p = dir.join("fake-gmsh");
    std::fs::write(
        &p,
        "#!/bin/sh\ngeo=$1\nwhile [ $# -gt 0 ]; do [ \"$1\" = -o ] && out=$2; shift; done\ncp \"$geo\" \"$out\"\n",
    )
    .unwrap();
    std::fs::set_permissions(&p, std::fs::Permissions::from_mode(0o755)).unwrap();
    p.display().to_string()
}

#[test]
fn a_stale_shared_geo_remakes_every_mesh_made_from_it() {
    let src = gears_dir();
    let d = std::env::temp_dir().join(format!("gearfe_shared_geo_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    for f in [
        "z18_whole_2d.geo",
        "z18_whole_2d.msh",
        "z18_whole_2d_coarse.msh",
    ] {
        std::fs::copy(src.join(f), d.join(f)).unwrap();
    }
    let text = std::fs::read_to_string(src.join("rig_gears.toml")).unwrap();
    let changed = text.replacen(
        "bore_radius_m = [0.020, 0.020]\n",
        "bore_radius_m = [0.0225, 0.0225]\n",
        1,
    );
    assert_ne!(changed, text, "the test's edit must apply");
    let q = GearFile::from_toml(&changed, "rig_gears.toml").unwrap();
    let mesh = |name: &str| q.mesh.iter().find(|m| m.msh == name).unwrap();
    let (coarse, default, fine) = (
        mesh("z18_whole_2d_coarse.msh"),
        mesh("z18_whole_2d.msh"),
        mesh("z18_whole_2d_fine.msh"),
    );
    let old_geo = std::fs::read_to_string(d.join("z18_whole_2d.geo")).unwrap();
    let both_are = |state: MeshState| {
        for m in [coarse, default] {
            assert_eq!(mesh_state(&q, &d, m).unwrap(), state, "{}", m.msh);
        }
    };

    // A gmsh that fails: nothing changes, both meshes stay stale.
    assert!(ensure_mesh(&q, &d, coarse, "false").is_err());
    assert_eq!(
        std::fs::read_to_string(d.join("z18_whole_2d.geo")).unwrap(),
        old_geo
    );
    both_are(MeshState::Stale);

    let gmsh = fake_gmsh(&d);
    assert_eq!(
        ensure_mesh(&q, &d, coarse, &gmsh).unwrap(),
        Ensured::Regenerated(MeshState::Stale)
    );
    let new_geo = q.geo(coarse).unwrap();
    assert_ne!(new_geo, old_geo);
    both_are(MeshState::Fresh);
    for m in [coarse, default] {
        assert_eq!(
            std::fs::read_to_string(d.join(&m.msh)).unwrap(),
            new_geo,
            "{} is remade from the new .geo",
            m.msh
        );
    }
    assert_eq!(mesh_state(&q, &d, fine).unwrap(), MeshState::Missing);
    assert_eq!(
        ensure_mesh(&q, &d, default, &gmsh).unwrap(),
        Ensured::Reused
    );
    let _ = std::fs::remove_dir_all(&d);
}
