//! FE mesh stiffness of the rig's spur stage (z 17/18, m = 5 mm, a_w = 91.5 mm, b = 80 mm)
//! against ISO 6336-1 Method B.
//!
//! Source: ISO 6336-1:2019 §9 Method B (implemented in `analytic::iso6336`, which reproduces
//! the worked example of ISO/TR 6336-30 to the printed digits).
//! Goal: the mean FE mesh stiffness (eqs 23–24, whole-gear 2-D plane-strain models, Yang & Lin
//! contact) within 25 % of ISO's theoretical mesh stiffness c_γα,th·b = c_γα·b / C_M at ISO's
//! valid load (F_t/b ≥ 100 N/mm; the FE model is linear, so its k holds at any load), and the
//! load-sharing model below the independent-pairs sum (the rim couples neighbouring teeth).
//! Also: the mean number of pairs is ε_α.
//!
//! Why c_γα/C_M: ISO's C_M = 0.8 is the empirical step from the theoretical (ideal-geometry)
//! stiffness to measured gears (manufacturing deviations, run-in), which an ideal FE model
//! does not have. Against c_γα itself and ISO's single stiffness c′ the test prints the ratios.
//! The means are integrated over the cycle (`fe::mesh_cycle::cycle_mean`), not averaged from
//! its samples. Measured values (mean, load sharing, FE/ISO_th, FE/Table 3):
//! `docs/results/fe_stiffness.md`.

mod common;

use gearfe_gear::analytic::iso6336::iso6336_method_b;
use gearfe_gear::fe::stage::{stage_stiffness, CurveStats, CycleCurve};
use gearfe_gear::geometry::config::GearFile;
use std::path::PathBuf;

#[test]
fn spur_stage_mesh_stiffness_against_iso_6336() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../meshes/gears");
    let p = GearFile::load(&dir.join("rig_gears.toml")).unwrap();
    let s = stage_stiffness(&p, &dir, "stage2").unwrap();
    let st = p.stage("stage2").unwrap();
    let iso = iso6336_method_b(&p.iso_input(st).unwrap()).unwrap();
    let k_iso = iso.mesh_stiffness_n_per_m(st.face_width_m * 1e3);
    let k_iso_th = k_iso / iso.c_m;
    let CurveStats {
        mean_n_per_m: mean,
        max_n_per_m: max,
        min_n_per_m: min,
    } = s.stats(CycleCurve::IndependentPairs);
    let CurveStats {
        mean_n_per_m: shared,
        ..
    } = s.stats(CycleCurve::LoadSharing);
    eprintln!(
        "FE mean {mean:.4e} N/m (min {min:.4e}, max {max:.4e}), load sharing {shared:.4e}; ISO c_γα·b {k_iso:.4e} (C_M = {}), theoretical {k_iso_th:.4e}: FE/ISO_th {:.3}, shared/ISO_th {:.3}, FE/ISO {:.3}",
        iso.c_m,
        mean / k_iso_th,
        shared / k_iso_th,
        mean / k_iso
    );
    assert!((mean / k_iso_th - 1.0).abs() < 0.25);
    // ISO's single stiffness c′ (the largest stiffness of one tooth pair, ISO 6336-1 §9.1) is
    // the FE curve's largest value where one pair carries the load; compared, as c_γα, on the
    // theoretical value c′_th·C_R·C_B (C_M, manufacturing deviations, left out; solid blanks
    // C_R = 1). Same 25 % band.
    let single = s
        .cycle
        .iter()
        .filter(|c| c.pairs_in_contact == 1)
        .map(|c| c.k_n_per_m)
        .fold(f64::MIN, f64::max);
    let c_single_th = iso.c_th_prime * iso.c_r * iso.c_b * st.face_width_m * 1e3 * 1e6;
    eprintln!(
        "single pair: FE max {single:.4e} N/m, ISO c′_th·C_R·C_B·b {c_single_th:.4e}: FE/ISO {:.3}; against c′·b {:.3}",
        single / c_single_th,
        single / (iso.c_prime * st.face_width_m * 1e9)
    );
    assert!((single / c_single_th - 1.0).abs() < 0.25);
    assert!(shared < mean && shared > 0.8 * mean);
    assert!(min < mean && mean < max);
    let pairs = s
        .cycle
        .iter()
        .map(|c| c.pairs_in_contact as f64)
        .sum::<f64>()
        / s.cycle.len() as f64;
    assert!(
        (pairs - s.contact_ratio).abs() < 2.0 / 50.0,
        "{pairs} vs {}",
        s.contact_ratio
    );
    assert_eq!(s.cycle.len(), 17 * 50);
    let doc = "fe_stiffness";
    gearfe_quoted::number(doc, "stage2_mean", mean);
    gearfe_quoted::number(doc, "stage2_shared", shared);
    gearfe_quoted::number(doc, "stage2_vs_iso_th", mean / k_iso_th);
    let table3 = common::paper_mesh_stiffness_n_per_m("stage2");
    gearfe_quoted::number(doc, "stage2_vs_table3", mean / table3);
}
