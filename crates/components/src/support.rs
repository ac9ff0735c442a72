//! What the LPM's bearing spring stands for: the support of a gear, i.e. its bearings in series
//! with the bending of the shaft between the gear seat and the bearing seats and with the
//! housing.
//!
//! The LPM (paper eqs 5–16) holds gear i to the ground by `n` bearing springs in parallel, each
//! of stiffness k (`stiffness.json` `bearings.NAME.kx_n_per_m`, the count n in the LPM file).
//! The physical path from the gear's centre to the ground is
//!
//! gear seat → (shaft bending, k_s: FE, bearing seats rigid) → n bearings in parallel, each the
//! bearing itself (k_b) in series with its housing seat (k_h) → ground,
//!
//! so the gear sees `K = 1 / (1/k_s + 1/(n k_b'))` with `1/k_b' = 1/k_b + 1/k_h`, and the
//! per-bearing value to write, such that `n k = K`, is
//!
//! `k = 1 / (1/k_b + 1/k_h + n/k_s)`,
//!
//! per direction (x and y). This is exact when the shaft's load goes to the gear's own bearings
//! in fixed shares (two bearings symmetric about the seat, the far seats of the shaft's other gear
//! carrying ~nothing); the test `tests/support_series.rs` checks it against a stepped beam on
//! elastic bearing seats, which shares the load among all the seats by itself. The housing is an
//! input (`support.housing_stiffness_n_per_m`), rigid when absent — the paper gives no housing.

use crate::error::ComponentsError;
use serde::Serialize;

/// The LPM support spring of one bearing position and its parts (N/m, x and y).
#[derive(Clone, Debug, Serialize)]
pub struct Support {
    /// The value for `stiffness.json`: per bearing, the series combination.
    pub series_per_bearing_n_per_m: [f64; 2],
    /// What the gear sees: n × the per-bearing value.
    pub series_gear_n_per_m: [f64; 2],
    /// n, the bearings of this type under the gear (must equal the LPM file's count).
    pub bearings_per_gear: usize,
    /// The bearing alone (tangent at the operating reaction).
    pub bearing_n_per_m: [f64; 2],
    /// Which model gave the bearing's value.
    pub bearing_model: String,
    /// The shaft and its gear seat.
    pub shaft: String,
    pub gear_seat: String,
    /// Shaft bending between the gear seat and rigid bearing seats (FE).
    pub shaft_bending_n_per_m: [f64; 2],
    /// Housing seat of one bearing; `None` = rigid.
    pub housing_n_per_m: Option<f64>,
    /// Where the housing value comes from.
    pub housing: String,
    /// The formula.
    pub formula: String,
}

/// `k = 1 / (1/k_b + 1/k_h + n/k_s)` per direction; `housing = None` is rigid.
pub fn series_per_bearing(
    bearing: [f64; 2],
    shaft: [f64; 2],
    housing: Option<f64>,
    n: usize,
) -> [f64; 2] {
    let ch = housing.map_or(0.0, |k| 1.0 / k);
    [0, 1].map(|i| 1.0 / (1.0 / bearing[i] + ch + n as f64 / shaft[i]))
}

/// The support of a bearing position; `what` names it in errors.
#[allow(clippy::too_many_arguments)]
pub fn support(
    what: &str,
    bearing: [f64; 2],
    bearing_model: &str,
    shaft: &str,
    gear_seat: &str,
    shaft_bending: [f64; 2],
    housing: Option<f64>,
    n: usize,
) -> Result<Support, ComponentsError> {
    for (name, v) in [
        ("bearing k_x", bearing[0]),
        ("bearing k_y", bearing[1]),
        ("shaft bending k_x", shaft_bending[0]),
        ("shaft bending k_y", shaft_bending[1]),
        ("housing", housing.unwrap_or(1.0)),
    ] {
        if !(v.is_finite() && v > 0.0) {
            return Err(ComponentsError::input(
                what,
                format!("{name} must be finite and positive, got {v}"),
            ));
        }
    }
    if n == 0 {
        return Err(ComponentsError::input(
            what,
            "bearings_per_gear must be ≥ 1",
        ));
    }
    let k = series_per_bearing(bearing, shaft_bending, housing, n);
    Ok(Support {
        series_per_bearing_n_per_m: k,
        series_gear_n_per_m: k.map(|x| x * n as f64),
        bearings_per_gear: n,
        bearing_n_per_m: bearing,
        bearing_model: bearing_model.to_string(),
        shaft: shaft.to_string(),
        gear_seat: gear_seat.to_string(),
        shaft_bending_n_per_m: shaft_bending,
        housing_n_per_m: housing,
        housing: match housing {
            Some(_) => "support.housing_stiffness_n_per_m of components.toml".into(),
            None => "rigid: no support.housing_stiffness_n_per_m in components.toml (the paper gives no housing)".into(),
        },
        formula: "k = 1/(1/k_bearing + 1/k_housing + n/k_shaft_bending), per bearing; the gear sees n k".into(),
    })
}
