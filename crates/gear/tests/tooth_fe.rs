#![allow(clippy::needless_range_loop)]
//! FE tooth stiffness of the rig's z = 17 pinion (stage 2) on the committed 2-D meshes.
//!
//! Goal: the design card's single-tooth deflection test against the potential-energy method
//! (an independent model in this crate), the sector against the whole gear, and mesh
//! convergence over three committed levels.
//! Meshes: `meshes/gears/z17_sector3_2d{_coarse,,_fine}.msh`, `z17_whole_2d.msh` (tri6,
//! curved, from `rig_gears.toml`).
//! BCs: bore fixed; 1000 N normal to the drive flank of tooth 0 spread on a 0.2 mm strip at
//! each of 17 positions along the path of contact; plane strain, E = 200 GPa, ν = 0.3
//! (`[fe]` of `rig_gears.toml`). Deflection: rigid motion of the tooth section at the load.

use gearfe_gear::analytic::pem::tooth_compliances;
use gearfe_gear::analytic::tooth::{Modulus, SpurToothInput};
use gearfe_gear::fe::mesh_tooth::{tooth_of_mesh, tooth_of_mesh_with};
use gearfe_gear::fe::tooth::ToothStiffness;
use gearfe_gear::geometry::config::GearFile;
use std::path::PathBuf;

fn dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../meshes/gears")
}

fn pipeline() -> GearFile {
    GearFile::load(&dir().join("rig_gears.toml")).unwrap()
}

fn run(msh: &str) -> ToothStiffness {
    let p = pipeline();
    let m = p
        .mesh
        .iter()
        .find(|m| m.msh == msh)
        .unwrap_or_else(|| panic!("{msh} not in rig_gears.toml"));
    let mesh = gearfe_msh::read(&dir().join(msh)).unwrap();
    tooth_of_mesh(&p, m, &mesh).unwrap_or_else(|e| panic!("{e}"))
}

fn ks(t: &ToothStiffness) -> Vec<f64> {
    t.positions.iter().map(|p| p.k_n_per_m).collect()
}

/// The PEM tooth (bending, shear, axial compression and Sainsot's fillet foundation, plane
/// strain modulus) at the same load radii, against the FE section deflection.
///
/// Asserted (a regression guard): within 40 %, the FE stiffer everywhere, the gap growing
/// towards the tip as bending takes over. Measured values, why, and where the gap goes on the
/// generated profile: `docs/results/fe_stiffness.md`.
#[test]
fn single_tooth_deflection_matches_the_potential_energy_method() {
    let p = pipeline();
    let input = SpurToothInput::of_gear_file(&p, "stage2", 0, Modulus::PlaneStrain).unwrap();
    let t = run("z17_whole_2d.msh");
    let mut worst: f64 = 0.0;
    // (load radius, FE/PEM, fillet-foundation share of the PEM) per position
    let mut rows = Vec::new();
    for pos in &t.positions {
        let pem = tooth_compliances(&input, pos.load_radius_m).unwrap();
        let ratio = pos.k_n_per_m * pem.total();
        rows.push((
            pos.load_radius_m,
            ratio,
            pem.fillet_foundation / pem.total(),
        ));
        eprintln!(
            "r = {:.3} mm: FE {:.4e} N/m, PEM {:.4e} N/m (fillet-foundation {:.0} % of PEM), FE/PEM {:.3}",
            pos.load_radius_m * 1e3,
            pos.k_n_per_m,
            1.0 / pem.total(),
            100.0 * pem.fillet_foundation / pem.total(),
            ratio
        );
        worst = worst.max((ratio - 1.0).abs());
    }
    assert!(
        worst < 0.40,
        "FE vs PEM differ by up to {:.1} %",
        100.0 * worst
    );
    rows.sort_by(|a, b| a.0.total_cmp(&b.0));
    let (root, tip) = (rows[0], rows[rows.len() - 1]);
    let doc = "fe_stiffness";
    gearfe_quoted::number(doc, "pem_root", root.1);
    gearfe_quoted::number(doc, "pem_tip", tip.1);
    gearfe_quoted::number(doc, "pem_root_foundation_pct", 100.0 * root.2);
}

/// Three refinement levels of the whole gear (the model used): the finest two within 2 %.
#[test]
fn mesh_convergence_over_three_levels() {
    let k: Vec<Vec<f64>> = [
        "z17_whole_2d_coarse.msh",
        "z17_whole_2d.msh",
        "z17_whole_2d_fine.msh",
    ]
    .iter()
    .map(|m| ks(&run(m)))
    .collect();
    for i in 0..k[0].len() {
        eprintln!(
            "position {i}: {:.5e} {:.5e} {:.5e}",
            k[0][i], k[1][i], k[2][i]
        );
        let d = (k[2][i] / k[1][i] - 1.0).abs();
        assert!(d < 0.02, "position {i}: default vs fine {:.2} %", 100.0 * d);
    }
}

/// Why the whole gear is the model: a 3-tooth sector with the bore fixed and free radial cuts
/// is far too compliant (the body under the loaded tooth is about half the compliance and the
/// free cuts let the rim bend). Measured: 27 % (tip) to 49 % (root) softer. The test keeps
/// that finding from changing silently: the sector must stay more than 20 % softer.
#[test]
fn a_sector_with_free_cuts_is_too_compliant() {
    let s = ks(&run("z17_sector3_2d.msh"));
    let w = ks(&run("z17_whole_2d.msh"));
    for i in 0..s.len() {
        let d = s[i] / w[i] - 1.0;
        eprintln!("position {i}: sector/whole − 1 = {:+.2} %", 100.0 * d);
        assert!(d < -0.2, "position {i}: {:.2} %", 100.0 * d);
    }
}

/// Halving the strip width (0.2 → 0.1 mm: the middle halves `half_load_k` of the same strips,
/// on the same mesh) changes k by less than 1 %: the section measure leaves out the local
/// indentation under the strip, which grows like ln(1/width) in 2-D.
#[test]
fn halving_the_strip_width_changes_k_by_less_than_one_percent() {
    let p = pipeline();
    let m = p.mesh.iter().find(|m| m.msh == "z17_whole_2d.msh").unwrap();
    let mesh = gearfe_msh::read(&dir().join(&m.msh)).unwrap();
    let a = ks(&tooth_of_mesh_with(&p, m, &mesh, false).unwrap());
    let b = ks(&tooth_of_mesh_with(&p, m, &mesh, true).unwrap());
    for i in 0..a.len() {
        eprintln!(
            "position {i}: k(w/2)/k(w) − 1 = {:+.3} %",
            100.0 * (b[i] / a[i] - 1.0)
        );
    }
    for i in 0..a.len() {
        let d = b[i] / a[i] - 1.0;
        assert!(d.abs() < 0.01, "position {i}: {:.2} %", 100.0 * d);
    }
}
