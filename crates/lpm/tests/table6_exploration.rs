//! Systematic exploration of the readings of Tables 1–5 that NOTES.md lists as suspects, scored by
//! the maximum relative error against Table 6's simulated column (modes 2–12; a mode a value was
//! fitted to is excluded). Run with `--nocapture` to see the table; `docs/results/table6.md`
//! quotes the result, checked here through `gearfe_quoted`.

use gearfe_lpm::lpm_file::{InertiaRule, LeverRadius, LpmFile};
use gearfe_lpm::solve_model;

fn load() -> LpmFile {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../pipelines/paper_table6.toml"
    );
    LpmFile::load(std::path::Path::new(path)).expect("paper preset parses")
}

fn freqs(p: &LpmFile) -> Vec<f64> {
    let m = p.build().unwrap();
    solve_model(&m).unwrap().frequencies_hz
}

/// Max relative error over modes 2..=12 except `skip` (1-based), and the per-mode errors.
fn score(f: &[f64], target: &[f64], skip: Option<usize>) -> (f64, Vec<f64>) {
    let errs: Vec<f64> = (0..12)
        .map(|i| {
            if target[i] > 0.0 {
                (f[i] - target[i]) / target[i]
            } else {
                f[i]
            }
        })
        .collect();
    let max = (1..12)
        .filter(|&i| Some(i + 1) != skip)
        .map(|i| errs[i].abs())
        .fold(0.0, f64::max);
    (max, errs)
}

/// Solve shaft1's stiffness so that mode 12 matches (bisection in log k; f12 is monotone in it).
fn fit_shaft1(p: &mut LpmFile, target: f64) -> f64 {
    let (mut lo, mut hi) = (1e4_f64.ln(), 1e9_f64.ln());
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        p.shafts[0].k_n_m_per_rad = mid.exp();
        if freqs(p)[11] > target {
            hi = mid
        } else {
            lo = mid
        }
    }
    p.shafts[0].k_n_m_per_rad
}

#[test]
fn explore_table6_interpretations() {
    let mut base = load();
    // Start from the printed Table 4 value, whatever the preset holds.
    base.shafts[0].k_n_m_per_rad = 2_493_959.718;
    let target = base.references["simulated"].frequencies_hz.clone();
    let mut rows = Vec::new();
    for cos_pow in 0..=3u32 {
        for lever in [LeverRadius::Pitch, LeverRadius::Base] {
            for inertia in [
                InertiaRule::Given,
                InertiaRule::GivenQuartered,
                InertiaRule::SolidDisc,
            ] {
                for counts in [[4u32, 4, 2, 2], [1, 1, 1, 1], [2, 2, 1, 1]] {
                    for swap_shafts in [false, true] {
                        for km2_typo in [false, true] {
                            for t5b_literal in [false, true] {
                                for fit in [false, true] {
                                    let mut p = base.clone();
                                    if t5b_literal {
                                        // Table 5(b) read as printed: both rows "x", so ky = kx.
                                        for b in p.bearings.iter_mut().skip(2) {
                                            b.ky_n_per_m = b.kx_n_per_m;
                                        }
                                    }
                                    p.options.helix_cos_power = cos_pow;
                                    p.options.lever_radius = lever;
                                    p.options.inertia = inertia;
                                    for (b, c) in p.bearings.iter_mut().zip(counts) {
                                        b.count = c;
                                    }
                                    if swap_shafts {
                                        let k0 = p.shafts[0].k_n_m_per_rad;
                                        p.shafts[0].k_n_m_per_rad = p.shafts[1].k_n_m_per_rad;
                                        p.shafts[1].k_n_m_per_rad = k0;
                                    }
                                    if km2_typo {
                                        // "1,1456,269.020" read as 1,145,626.902 instead of 11,456,269.020.
                                        p.meshes[1].k_n_per_m = 1_145_626.902;
                                    }
                                    let fitted = if fit {
                                        Some(fit_shaft1(&mut p, target[11]))
                                    } else {
                                        None
                                    };
                                    let (max, errs) = score(&freqs(&p), &target, fit.then_some(12));
                                    rows.push((max, format!("cos^{cos_pow} {lever:?} {inertia:?} counts {counts:?} swap={swap_shafts} km2_typo={km2_typo} t5b_as_x={t5b_literal} shaft1_fit={fitted:?}"), errs, fitted));
                                }
                            }
                        }
                    }
                }
            }
        }
    }
    rows.sort_by(|a, b| a.0.total_cmp(&b.0));
    println!(
        "{} combinations; best 25 (max |rel. error| over counted modes):",
        rows.len()
    );
    for (max, label, errs, _) in rows.iter().take(12) {
        let e: Vec<String> = errs[1..]
            .iter()
            .map(|e| format!("{:+.4}", e * 100.0))
            .collect();
        println!(
            "{:8.4} %  {label}\n            modes 2-12 [%]: {}",
            max * 100.0,
            e.join(" ")
        );
    }
    let unfitted = rows.iter().find(|r| r.1.ends_with("shaft1_fit=None"));
    if let Some((max, label, errs, _)) = unfitted {
        let e: Vec<String> = errs[1..]
            .iter()
            .map(|e| format!("{:+.4}", e * 100.0))
            .collect();
        println!(
            "best without any fitted value: {:.4} %  {label}\n            modes 2-12 [%]: {}",
            max * 100.0,
            e.join(" ")
        );
    }
    // Best combination when one suspect is read the other way (all else free, shaft1 fitted).
    // The key each is quoted under in docs/results/table6.md.
    for (what, pat, key) in [
        ("cos^0", "cos^0 ", "cos0_max_pct"),
        ("cos^1", "cos^1 ", "cos1_max_pct"),
        ("cos^3 (eqs 17-19 literal)", "cos^3 ", "cos3_max_pct"),
        ("base radius", " Base ", "base_max_pct"),
        ("J as printed", " Given ", "given_max_pct"),
        ("J as printed / 4", " GivenQuartered ", "quartered_max_pct"),
        ("counts 1/1/1/1", "[1, 1, 1, 1]", "counts1111_max_pct"),
        ("counts 2/2/1/1", "[2, 2, 1, 1]", "counts2211_max_pct"),
        ("shafts swapped", "swap=true", "swapped_max_pct"),
        (
            "Table 3 as 1,145,626.902",
            "km2_typo=true",
            "km2_typo_max_pct",
        ),
        ("Table 5(b) row 2 as x", "t5b_as_x=true", "t5b_x_max_pct"),
    ] {
        let r = rows
            .iter()
            .find(|r| r.1.contains(pat) && !r.1.ends_with("None"))
            .expect("every suspect has a combination with shaft 1 fitted");
        println!("best with {what:<28}: {:8.4} %", r.0 * 100.0);
        gearfe_quoted::number("table6", key, r.0 * 100.0);
    }
    let mut lit = base.clone();
    lit.options.inertia = InertiaRule::Given;
    let literal = score(&freqs(&lit), &target, None).0;
    println!(
        "printed tables literally (J as given, cos^2, pitch): max {:.3} %",
        literal * 100.0
    );
    assert!(rows[0].0.is_finite());
    let best_kt13 = rows[0].3.expect("the best reading fits shaft 1");
    gearfe_quoted::number("table6", "combinations", rows.len() as f64);
    gearfe_quoted::number("table6", "best_max_pct", rows[0].0 * 100.0);
    gearfe_quoted::number("table6", "literal_max_pct", literal * 100.0);
    gearfe_quoted::number("table6", "unfitted_max_pct", unfitted.unwrap().0 * 100.0);
    gearfe_quoted::number("table6", "kt13_fitted", best_kt13);
    gearfe_quoted::number(
        "table6",
        "kt13_over_kt24",
        best_kt13 / base.shafts[1].k_n_m_per_rad,
    );
}
