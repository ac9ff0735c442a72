//! Acceptance test: the paper preset reproduces Table 6's simulated column.
//!
//! Tolerance 0.1 % per mode (the criterion; Table 6 prints 5 significant digits, i.e.
//! ≤ 0.01 % rounding, so the model must actually agree, not just round alike). The mode that
//! `shaft1` was fitted to (`fitted_from_mode = 12`) is reported but not counted. The per-mode
//! frequencies and errors are quoted in `docs/results/table6.md`, checked here.

use gearfe_lpm::{solve_model, LpmFile};

/// The keys of modes 2–12 in `docs/results/table6.md`: frequency, and error in % (counted modes).
const KEYS: [(&str, &str); 11] = [
    ("m2_hz", "m2_err_pct"),
    ("m3_hz", "m3_err_pct"),
    ("m4_hz", "m4_err_pct"),
    ("m5_hz", "m5_err_pct"),
    ("m6_hz", "m6_err_pct"),
    ("m7_hz", "m7_err_pct"),
    ("m8_hz", "m8_err_pct"),
    ("m9_hz", "m9_err_pct"),
    ("m10_hz", "m10_err_pct"),
    ("m11_hz", "m11_err_pct"),
    ("m12_hz", ""),
];

#[test]
fn paper_preset_reproduces_table6_simulated() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../pipelines/paper_table6.toml"
    );
    let p = LpmFile::load(std::path::Path::new(path)).unwrap();
    let modes = solve_model(&p.build().unwrap()).unwrap();
    let f = &modes.frequencies_hz;
    let target = &p.references["simulated"].frequencies_hz;
    assert_eq!(f.len(), 12);
    assert_eq!(
        f[0], 0.0,
        "mode 1 must be exactly the rigid loop rotation at 0 Hz"
    );
    assert!(f[1] > 100.0, "only one rigid mode");
    let fitted = p.fitted_modes();
    assert_eq!(fitted, vec![12], "exactly one value is fitted, to mode 12");
    for i in 1..12 {
        let rel = (f[i] - target[i]) / target[i];
        println!(
            "mode {:2}: {:9.2} Hz vs {:9.2} Hz  {:+.4} %",
            i + 1,
            f[i],
            target[i],
            rel * 100.0
        );
        if !fitted.contains(&(i + 1)) {
            assert!(
                rel.abs() < 1e-3,
                "mode {}: {} Hz vs Table 6 {} Hz",
                i + 1,
                f[i],
                target[i]
            );
        }
    }
    for (i, (hz, err)) in (1..12).zip(KEYS) {
        gearfe_quoted::number("table6", hz, f[i]);
        if !fitted.contains(&(i + 1)) {
            gearfe_quoted::number("table6", err, 100.0 * (f[i] - target[i]) / target[i]);
        }
    }
}
