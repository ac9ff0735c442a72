//! Compares our bearing stiffnesses with the paper's Table 5 (`components.json`
//! `table5_comparison`, read by the report).
//!
//! For every bearing of the components file that gives `paper_table5_n_per_m` (the paper's k_x,
//! k_y of that bearing type), it sets side by side:
//! - ours, from the bearing's LPM model ([`crate::run::BearingRun::lpm_model`]: the FE contact
//!   model when it ran, else Palmgren / Harris), mean of the two roller phases at the operating
//!   reaction: the tangent k_xx, k_yy of the bearing alone; the support spring the LPM gets (in
//!   series with the shaft's bending and the housing); the paper's own definitions on the same
//!   load case, the secant of Paper eqs 31–32 and F_x/δ_x, F_y/δ_y of Paper eqs 33–34
//!   ([`crate::bearing::phase_curve`]); the analytical models' tangents;
//! - the paper's Table 5 k_x, k_y, its k_y/k_x, and the ratios of ours to it;
//! - per bearing type (NJ 306 / NJ 308, 33208 / 33210), whether the larger bearing is the stiffer,
//!   in ours and in Table 5.
//!
//! Nothing is asserted here: the facts about Table 5 (k_y/k_x = 1.0502 for all four, the larger
//! bearing the softer) are computed and reported (`docs/results/table5.md`).

use crate::run::ComponentsRun;
use serde_json::{json, Value};

/// The comparison of the module doc, as JSON (`what`, `bearings`, `size_order`).
pub fn comparison(r: &ComponentsRun) -> Value {
    let mut rows = Vec::new();
    for b in &r.bearings {
        let Some(t5) = b.spec.paper_table5_n_per_m else {
            continue;
        };
        let m = b.lpm_model();
        let alone = b.bearing_n_per_m();
        let lpm = b.lpm_n_per_m();
        let mean = |f: &dyn Fn(&crate::bearing::PhaseCurve) -> f64| {
            m.phases.iter().map(f).sum::<f64>() / m.phases.len() as f64
        };
        let secant = mean(&|p| p.operating.secant_n_per_m);
        // null for an axis the operating force has no component on (undefined in eqs 33–34).
        let axis_secant = [0, 1].map(|i| {
            m.phases
                .iter()
                .map(|p| p.operating.axis_secant_n_per_m[i])
                .sum::<Option<f64>>()
                .map(|s| s / m.phases.len() as f64)
        });
        rows.push(json!({
            "name": b.spec.name,
            "operating_force_n": b.spec.operating_force_n,
            "model": m.model,
            "table5_n_per_m": t5,
            "table5_ky_over_kx": t5[1] / t5[0],
            "tangent_alone_n_per_m": alone,
            "tangent_alone_over_table5": [alone[0] / t5[0], alone[1] / t5[1]],
            "lpm_series_n_per_m": lpm,
            "lpm_series_over_table5": [lpm[0] / t5[0], lpm[1] / t5[1]],
            "secant_n_per_m": secant,
            "axis_secant_n_per_m": axis_secant,
            "tangent_by_phase_n_per_m": m.phases.iter().map(|p| json!({
                "phase": p.phase,
                "xx": p.operating.tangent_n_per_m[0][0],
                "yy": p.operating.tangent_n_per_m[1][1],
                "xy": p.operating.tangent_n_per_m[0][1],
            })).collect::<Vec<_>>(),
            "analytical_tangent_n_per_m": b.analytical.iter().map(|a| (a.model.clone(), json!(a.lpm_tangent()))).collect::<serde_json::Map<_, _>>(),
        }));
    }
    let find = |n: &str| {
        r.bearings
            .iter()
            .find(|b| b.spec.name == n)
            .map(|b| (b.bearing_n_per_m(), b.spec.paper_table5_n_per_m))
    };
    let mut pairs = Vec::new();
    for (small, large) in [("NJ306", "NJ308"), ("33208", "33210")] {
        if let (Some((a, Some(ta))), Some((c, Some(tc)))) = (find(small), find(large)) {
            pairs.push(json!({
                "smaller": small, "larger": large,
                "ours_larger_is_stiffer": c[0] + c[1] > a[0] + a[1],
                "table5_larger_is_stiffer": tc[0] + tc[1] > ta[0] + ta[1],
            }));
        }
    }
    json!({
        "what": "the bearing alone = FE tangent k_xx, k_yy at the operating reaction (mean of the two roller phases); lpm_series = what stiffness.json gets (in series with the shaft's bending and the housing); secant (eqs 31–32) / axis_secant (eqs 33–34) = the paper's secant definitions on the same FE case",
        "bearings": rows,
        "size_order": pairs,
    })
}
