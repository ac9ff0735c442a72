//! A mesh generated from the components file is used only when it is made from the geometry the
//! file gives now (the 3-D shaft model, `model = "solid3d"`, and the bearings; the axisymmetric
//! model makes its half-section in memory) (`gearfe_components::meshes`, the contract of `gearfe_msh::fresh`).
//!
//! Goal: the committed shaft and bearing meshes are fresh for the committed components file (so
//! a run needs no gmsh); a changed shaft diameter (shaft1's body 40 → 30 mm) makes shaft1's mesh
//! stale, and without gmsh it is refused with a message naming the mesh, the components file and
//! the fix, leaving the committed files as they were; with gmsh (when installed) the mesh is
//! remade (here at a 7.5 mm element size) and the FE torsional stiffness is the 30 mm shaft's: within 10 % of its seat-to-seat
//! beam reference and below 0.7 × the 40 mm shaft's (J ∝ d⁴ gives the body 0.32 × its stiffness).

mod common;
use gearfe_components::components_file::ComponentsFile;
use gearfe_components::meshes::Meshing;
use gearfe_components::run::ensure_meshes;
use gearfe_components::shaft::beam::seat_to_seat_torsion_compliance;
use gearfe_components::shaft::fe::{shaft_fe, shaft_mesh};
use gearfe_msh::fresh::MeshState;
use std::path::{Path, PathBuf};

const NO_GMSH: &str = "/nonexistent/gmsh";

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!(
        "gearfe_components_fresh_{name}_{}",
        std::process::id()
    ));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(d.join("pipelines")).unwrap();
    std::fs::create_dir_all(d.join("meshes/shafts")).unwrap();
    d
}

/// The committed components file with shaft1's body at `body_m` and its element size at `h_m`,
/// written into `dir/pipelines` beside a copy of shaft1's committed mesh and `.geo`.
fn changed(dir: &Path, body_m: &str, h_m: &str) -> (PathBuf, ComponentsFile) {
    let text = std::fs::read_to_string(common::repo("pipelines/components.toml")).unwrap();
    let body = "{ name = \"body\", role = \"plain\", length_m = 0.200, diameter_m = 0.040 }";
    assert_eq!(
        text.matches(body).count(),
        1,
        "the test's edit must apply once"
    );
    let new_body = body.replace("0.040", body_m);
    // The first element size of the file is shaft1's.
    let h = "mesh_size_m = 0.005 ";
    assert!(text.contains(h), "the test's edit must apply");
    // The 3-D model is the one that reads a mesh file: shaft1 (the first `model`) is set to it.
    let model = "\nmodel = \"axisymmetric\"";
    assert!(text.contains(model), "the test's edit must apply");
    let text = text
        .replacen(body, &new_body, 1)
        .replacen(h, &format!("mesh_size_m = {h_m} "), 1)
        .replacen(model, "\nmodel = \"solid3d\"", 1);
    let file = dir.join("pipelines/components.toml");
    std::fs::write(&file, text).unwrap();
    for f in ["shaft1.msh", "shaft1.geo"] {
        std::fs::copy(
            common::repo("meshes/shafts").join(f),
            dir.join("meshes/shafts").join(f),
        )
        .unwrap();
    }
    (file.clone(), ComponentsFile::load(&file).unwrap())
}

#[test]
fn committed_shaft_and_bearing_meshes_are_fresh() {
    let file = common::repo("pipelines/components.toml");
    let mut c = common::pipeline();
    // The bearings whose FE meshes are committed (the tapered ones are made on demand).
    for b in &mut c.bearings {
        if !["NJ306", "NJ308"].contains(&b.name.as_str()) {
            b.fe = None;
        }
    }
    let meshing = Meshing::new(&file).gmsh(NO_GMSH);
    assert_eq!(ensure_meshes(&c, &meshing).unwrap(), Vec::new());
}

#[test]
fn a_changed_shaft_diameter_is_refused_without_gmsh() {
    let d = scratch("refused");
    let (file, c) = changed(&d, "0.030", "0.005");
    let s = &c.shafts[0];
    let before = std::fs::read(d.join("meshes/shafts/shaft1.msh")).unwrap();
    let err = shaft_mesh(&c, s, &Meshing::new(&file).gmsh(NO_GMSH))
        .unwrap_err()
        .to_string();
    for needle in [
        file.display().to_string().as_str(),
        "shaft1.msh is stale: the geometry of the components file changed",
        "shaft1.geo differs",
        "/nonexistent/gmsh not found on PATH",
        "apt-get install gmsh",
        "revert the components file to the committed geometry",
    ] {
        assert!(err.contains(needle), "`{err}` should contain `{needle}`");
    }
    // Nothing changed: the old mesh stays stale, no temporary file is left.
    assert_eq!(
        std::fs::read(d.join("meshes/shafts/shaft1.msh")).unwrap(),
        before
    );
    assert_eq!(
        std::fs::read_to_string(d.join("meshes/shafts/shaft1.geo")).unwrap(),
        std::fs::read_to_string(common::repo("meshes/shafts/shaft1.geo")).unwrap()
    );
    assert_eq!(
        std::fs::read_dir(d.join("meshes/shafts")).unwrap().count(),
        2
    );
    // The whole run refuses it too (the shafts come first).
    let err = gearfe_components::run::run_with(&c, &Meshing::new(&file).gmsh(NO_GMSH))
        .err()
        .expect("a stale shaft mesh is refused")
        .to_string();
    assert!(err.contains("shaft1.msh is stale"), "{err}");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn a_changed_shaft_diameter_is_remeshed_with_gmsh() {
    if std::process::Command::new("gmsh")
        .arg("--version")
        .output()
        .is_err()
    {
        eprintln!("gmsh is not installed: the regeneration is not checked");
        return;
    }
    let d = scratch("remeshed");
    // A 7.5 mm element size keeps the test cheap (7 s against 60 s at the committed 5 mm; at
    // 10 mm gmsh's curved tet10 invert on the 30 mm body).
    let (file, c) = changed(&d, "0.030", "0.0075");
    let s = &c.shafts[0];
    let meshing = Meshing::new(&file);
    let made = ensure_meshes(
        &ComponentsFile {
            bearings: Vec::new(),
            shafts: vec![s.clone()],
            ..c.clone()
        },
        &meshing,
    )
    .unwrap();
    assert_eq!(
        made,
        [(
            d.join("pipelines/../meshes/shafts/shaft1.msh"),
            MeshState::Stale
        )]
    );
    let mesh = shaft_mesh(&c, s, &Meshing::new(&file).gmsh(NO_GMSH)).unwrap();
    let k = shaft_fe(s, &mesh, &c.material)
        .unwrap()
        .torsion
        .mean_n_m_per_rad;
    let beam = |c: &ComponentsFile| {
        1.0 / seat_to_seat_torsion_compliance(&c.shafts[0], &c.material).unwrap()
    };
    let (k30, k40) = (beam(&c), beam(&common::pipeline()));
    assert!((k / k30 - 1.0).abs() < 0.1, "FE {k} vs beam {k30} N m/rad");
    assert!(
        k < 0.7 * k40,
        "FE {k} vs the 40 mm shaft's beam {k40} N m/rad"
    );
    let _ = std::fs::remove_dir_all(&d);
}
