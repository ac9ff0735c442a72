//! Involute function and its inverse.
//!
//! inv α = tan α − α (e.g. ISO 21771:2007 §4.3; Litvin & Fuentes, *Gear Geometry and Applied
//! Theory*, 2nd ed., eq 10.3.7).

use super::{AnalyticError, Result};

/// inv α = tan α − α.
pub fn inv(alpha: f64) -> f64 {
    alpha.tan() - alpha
}

/// The angle α ∈ [0, π/2) with inv α = `value` (Newton on tan α − α, derivative tan² α).
pub fn inv_inverse(value: f64) -> Result<f64> {
    if !(value.is_finite() && value >= 0.0) {
        return Err(AnalyticError(format!(
            "inverse involute needs a finite value >= 0, got {value}"
        )));
    }
    if value == 0.0 {
        return Ok(0.0);
    }
    // Start from the series inv α ≈ α³/3 for small α, bounded for large values.
    let mut a = (3.0 * value).cbrt().min(1.4);
    for _ in 0..100 {
        let t = a.tan();
        let f = t - a - value;
        let step = f / (t * t);
        a -= step;
        a = a.clamp(1e-12, std::f64::consts::FRAC_PI_2 - 1e-9);
        if step.abs() < 1e-15 {
            return Ok(a);
        }
    }
    Err(AnalyticError(format!(
        "inverse involute of {value} did not converge"
    )))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inv_20_degrees_textbook_value() {
        // inv 20° = 0.014904 (tables, e.g. Dudley's Handbook of Practical Gear Design, Table 2.5).
        assert!((inv(20f64.to_radians()) - 0.014904).abs() < 5e-7);
    }

    #[test]
    fn inverse_round_trips() {
        for deg in [0.5, 10.0, 20.0, 26.0, 45.0, 80.0] {
            let a: f64 = f64::to_radians(deg);
            assert!((inv_inverse(inv(a)).unwrap() - a).abs() < 1e-12, "{deg}");
        }
        assert!(inv_inverse(-1.0).is_err());
    }
}
