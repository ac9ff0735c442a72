//! Calibration (model updating) and interference-diagram checks.

use gearfe_lpm::calibrate::{calibrate, Pairing};
use gearfe_lpm::campbell::{campbell, speed_ratios};
use gearfe_lpm::{solve_model, LpmFile};

fn paper() -> LpmFile {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../pipelines/paper_table6.toml"
    );
    LpmFile::load(std::path::Path::new(path)).unwrap()
}

/// Synthetic data from known parameter changes must be recovered: an independent check of the
/// Jacobian, the LM loop and the pairing. Noise-free data, 11 frequencies, 5 unknowns, so the
/// fit is exact up to the solver's convergence (tolerance 1e-6 relative on the parameters).
#[test]
fn recovers_known_parameter_changes() {
    let p = paper();
    let model = p.build().unwrap();
    let params: Vec<String> = ["stage2", "shaft1", "shaft2", "NJ306.kx", "33210.ky"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    // Chosen so that no two modes change order (data without shapes are paired by order).
    let factors = [1.3, 0.8, 1.1, 0.9, 1.05];
    let mut truth = model.clone();
    for (n, f) in params.iter().zip(factors) {
        truth.set_param(n, model.param(n).unwrap() * f);
    }
    let measured = solve_model(&truth).unwrap().frequencies_hz;
    for pairing in [Pairing::Order, Pairing::Mac] {
        let c = calibrate(&model, &params, &measured, pairing, 1e-3).unwrap();
        for (q, f) in c.params.iter().zip(factors) {
            assert!(
                (q.ratio - f).abs() < 1e-6 * f,
                "{pairing:?} {}: {} vs {f}",
                q.name,
                q.ratio
            );
        }
        assert!(c.rms_rel_fitted < 1e-9);
    }
}

/// The Table 6 "tested" column: the fit must reduce the residual and give finite uncertainties.
/// `docs/results/table6.md` quotes the initial misfit, the 5- and 7-parameter fits (checked here).
#[test]
fn table6_tested_fit_improves() {
    let p = paper();
    let model = p.build().unwrap();
    // The named parameters fitted to the tested column, MAC pairing.
    let fit_tested = |names: &[&str]| {
        let params: Vec<String> = names.iter().map(|s| s.to_string()).collect();
        calibrate(
            &model,
            &params,
            &p.references["tested"].frequencies_hz,
            Pairing::Mac,
            1e-3,
        )
        .unwrap()
    };
    let c = fit_tested(&["stage2", "shaft1", "shaft2", "NJ306.kx", "33208.kx"]);
    println!("{c:#?}");
    assert!(c.rms_rel_fitted < 0.5 * c.rms_rel_initial);
    assert!(c
        .params
        .iter()
        .all(|q| q.rel_std.is_finite() && q.rel_std > 0.0));
    let pct = |x: f64| 100.0 * x;
    gearfe_quoted::number("table6", "rms_initial_pct", pct(c.rms_rel_initial));
    gearfe_quoted::number("table6", "fit5_rms_pct", pct(c.rms_rel_fitted));
    let initial_rel = |mode: usize| {
        let r = c
            .residuals
            .iter()
            .find(|r| r.measured_mode == mode)
            .unwrap();
        (r.initial_hz - r.measured_hz) / r.measured_hz
    };
    let x_modes: Vec<f64> = [3, 5, 7, 10].map(|m| pct(initial_rel(m))).to_vec();
    gearfe_quoted::numbers("table6", "initial_x_pct", &x_modes);
    let y_max = [4, 6, 8, 11]
        .map(|m| initial_rel(m).abs())
        .into_iter()
        .fold(0.0, f64::max);
    gearfe_quoted::number("table6", "initial_y_max_pct", pct(y_max));
    let sigma5 = c.params.iter().map(|q| q.rel_std).fold(0.0, f64::max);
    gearfe_quoted::number("table6", "fit5_sigma_max_pct", pct(sigma5));

    // The 7-parameter set of the doc: the loop's mesh, both shafts, the four bearings' k_x.
    let c7 = fit_tested(&[
        "stage2", "shaft1", "shaft2", "33208.kx", "33210.kx", "NJ306.kx", "NJ308.kx",
    ]);
    assert!(c7.rms_rel_fitted < c.rms_rel_fitted);
    gearfe_quoted::number("table6", "fit7_rms_pct", pct(c7.rms_rel_fitted));
    for q in &c7.params {
        let (ratio, sigma) = match q.name.as_str() {
            "stage2" => ("fit7_stage2_ratio", "fit7_stage2_sigma_pct"),
            "shaft1" => ("fit7_shaft1_ratio", "fit7_shaft1_sigma_pct"),
            "shaft2" => ("fit7_shaft2_ratio", "fit7_shaft2_sigma_pct"),
            "33208.kx" => ("fit7_33208_ratio", "fit7_33208_sigma_pct"),
            "33210.kx" => ("fit7_33210_ratio", "fit7_33210_sigma_pct"),
            "NJ306.kx" => ("fit7_nj306_ratio", "fit7_nj306_sigma_pct"),
            "NJ308.kx" => ("fit7_nj308_ratio", "fit7_nj308_sigma_pct"),
            other => panic!("unexpected parameter {other}"),
        };
        gearfe_quoted::number("table6", ratio, q.ratio);
        gearfe_quoted::number("table6", sigma, pct(q.rel_std));
    }
    // Underdetermined: both meshes + all stiffnesses (12 > 11 data) → some are unidentifiable.
    let all = model.param_names();
    let c = calibrate(
        &model,
        &all,
        &p.references["tested"].frequencies_hz,
        Pairing::Order,
        1e-3,
    )
    .unwrap();
    assert!(c.params.iter().any(|q| !q.rel_std.is_finite()));
    assert!(calibrate(
        &model,
        &["nope".to_string()],
        &[0.0, 1.0],
        Pairing::Order,
        1e-3
    )
    .is_err());
}

/// Campbell data: at 3000 r/min of gear 1 the stage-1 mesh frequency is 34 · 50 Hz = 1700 Hz and
/// the stage-2 one 17 · 50 Hz = 850 Hz (gear 3 shares shaft 1); gear 2 turns at 34/36; each
/// crossing lies on its excitation line and inside the speed range.
#[test]
fn campbell_lines_and_crossings() {
    let p = paper();
    let modes = solve_model(&p.build().unwrap()).unwrap();
    let spec = p.campbell.clone().unwrap();
    let r = speed_ratios(&p, "g1");
    assert!((r[1].unwrap() - 34.0 / 36.0).abs() < 1e-12);
    assert_eq!(r[2], Some(1.0));
    let c = campbell(&p, &modes, &spec);
    let mesh1 = c
        .excitations
        .iter()
        .find(|e| e.name == "stage1 mesh 1x")
        .unwrap();
    assert!((mesh1.hz_per_rpm * 3000.0 - 1700.0).abs() < 1e-9);
    let mesh2 = c
        .excitations
        .iter()
        .find(|e| e.name == "stage2 mesh 1x")
        .unwrap();
    assert!((mesh2.hz_per_rpm * 3000.0 - 850.0).abs() < 1e-9);
    for x in &c.crossings {
        let e = c
            .excitations
            .iter()
            .find(|e| e.name == x.excitation)
            .unwrap();
        assert!((e.hz_per_rpm * x.speed_rpm - x.frequency_hz).abs() < 1e-9 * x.frequency_hz);
        assert!(x.speed_rpm >= spec.speed_min_rpm && x.speed_rpm <= spec.speed_max_rpm);
    }
    assert!(!c.crossings.is_empty());
}

/// Pairing by order with an unsorted list fitted stiffnesses 13 orders of magnitude off with
/// exit 0 (issue 17 item 6); a NaN measurement was silently ignored.
#[test]
fn measured_lists_that_cannot_be_paired_are_refused() {
    let p = paper();
    let model = p.build().unwrap();
    let mut f = p.references["tested"].frequencies_hz.clone();
    f.swap(3, 4);
    let params = vec!["stage2".to_string()];
    let e = calibrate(&model, &params, &f, Pairing::Order, 1e-3)
        .unwrap_err()
        .to_string();
    assert!(e.contains("not ascending") && e.contains("entry 4"), "{e}");
    // MAC pairing does not need the order.
    assert!(calibrate(&model, &params, &f, Pairing::Mac, 1e-3).is_ok());
    f[5] = f64::NAN;
    let e = calibrate(&model, &params, &f, Pairing::Mac, 1e-3)
        .unwrap_err()
        .to_string();
    assert!(e.contains("measured frequency 5 is NaN Hz"), "{e}");
}
