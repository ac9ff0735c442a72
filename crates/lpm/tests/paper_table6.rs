//! Acceptance test: the paper preset reproduces Table 6's simulated column.
//!
//! Tolerance 0.1 % per mode (the criterion; Table 6 prints 5 significant digits, i.e.
//! ≤ 0.01 % rounding, so the model must actually agree, not just round alike). The mode that
//! `shaft1` was fitted to (`fitted_from_mode = 12`) is reported but not counted.

use gearfe_lpm::{solve_model, LpmFile};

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
}
