//! The involute function, its inverse, and the involute of a circle in polar form.
//!
//! ```text
//!   inv α = tan α − α                    (ISO 21771 §4.3, Niemann/Winter Bd. II eq 21.4)
//!
//!   point of an involute of base radius r_b at radius r_y (r_y ≥ r_b):
//!     cos α_y = r_b / r_y,   polar angle  θ(r_y) = θ_b − inv α_y   (θ_b: angle of the cusp)
//!     roll angle ξ_y = tan α_y,   arc length from the base circle  s = r_b ξ_y² / 2
//! ```

use super::error::{GeometryError, Result};

/// `inv α = tan α − α` (α in rad, 0 ≤ α < π/2).
pub fn inv(alpha: f64) -> f64 {
    alpha.tan() - alpha
}

/// The inverse of the involute function: the α in [0, π/2) with `inv α = value`.
///
/// Newton's method on `f(α) = tan α − α − value`, `f′ = tan² α`, started from the series
/// inversion `α ≈ (3v)^{1/3} − 2v/5` (inv α = α³/3 + 2α⁵/15 + …). Converges to machine precision
/// in a handful of steps for every value the gears here need (0 … 10).
pub fn inv_inverse(value: f64) -> Result<f64> {
    if !value.is_finite() || value < 0.0 {
        return Err(GeometryError::input(
            "involute function value",
            value,
            "must be finite and ≥ 0",
        ));
    }
    if value == 0.0 {
        return Ok(0.0);
    }
    let cube = (3.0 * value).cbrt();
    let mut a = if value < 0.5 {
        cube - 0.4 * value
    } else {
        // far from the origin tan α ≈ value + α: start close to π/2 from below
        (value + 1.0).atan().max(cube.min(1.5))
    };
    for _ in 0..100 {
        let t = a.tan();
        let f = t - a - value;
        let step = f / (t * t);
        let mut next = a - step;
        if next <= 0.0 {
            next = 0.5 * a;
        }
        if next >= std::f64::consts::FRAC_PI_2 {
            next = 0.5 * (a + std::f64::consts::FRAC_PI_2);
        }
        if (next - a).abs() <= 1e-16 * a.max(1.0) {
            return Ok(next);
        }
        a = next;
    }
    if (inv(a) - value).abs() <= 1e-13 * value.max(1.0) {
        Ok(a)
    } else {
        Err(GeometryError::Infeasible(format!(
            "inverse involute of {value} did not converge"
        )))
    }
}

/// Pressure angle α_y of an involute at radius `r` (`cos α_y = r_b / r`); `None` inside the
/// base circle.
pub fn pressure_angle_at(r_b: f64, r: f64) -> Option<f64> {
    if r < r_b || r_b <= 0.0 {
        return None;
    }
    Some((r_b / r).min(1.0).acos())
}

/// Roll angle ξ = tan α_y of the involute point at radius `r` (0 on the base circle).
pub fn roll_angle_at(r_b: f64, r: f64) -> Option<f64> {
    if r < r_b || r_b <= 0.0 {
        return None;
    }
    Some(((r * r - r_b * r_b).max(0.0)).sqrt() / r_b)
}

/// Arc length of the involute from the base circle to the point of roll angle ξ: `r_b ξ²/2`.
pub fn arc_length(r_b: f64, roll: f64) -> f64 {
    0.5 * r_b * roll * roll
}

/// Roll angle of the point at arc length `s` from the base circle (inverse of [`arc_length`]).
pub fn roll_from_arc_length(r_b: f64, s: f64) -> f64 {
    (2.0 * s.max(0.0) / r_b).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inv_20_deg_textbook_value() {
        // inv 20° = 0.014904383867336446 (tables, e.g. Niemann/Winter Bd. II Tab. 21.1/1)
        assert!((inv(20f64.to_radians()) - 0.014904383867336446).abs() < 1e-17);
        // inv 14.5° = 0.0055448 and inv 25° = 0.0299753 (four-figure tables)
        assert!((inv(14.5f64.to_radians()) - 0.0055448).abs() < 5e-8);
        assert!((inv(25f64.to_radians()) - 0.0299753).abs() < 5e-8);
    }

    #[test]
    fn inverse_round_trips() {
        for deg in [
            0.1, 1.0, 5.0, 14.5, 20.0, 22.3, 30.0, 45.0, 60.0, 75.0, 85.0,
        ] {
            let a = f64::to_radians(deg);
            let back = inv_inverse(inv(a)).unwrap();
            assert!((back - a).abs() < 1e-12, "{deg}° → {}", back.to_degrees());
        }
        assert_eq!(inv_inverse(0.0).unwrap(), 0.0);
        assert!(inv_inverse(-1e-3).is_err());
        assert!(inv_inverse(f64::NAN).is_err());
    }

    #[test]
    fn roll_and_arc_length() {
        let rb = 0.04;
        let r = rb / 20f64.to_radians().cos();
        let xi = roll_angle_at(rb, r).unwrap();
        assert!((xi - 20f64.to_radians().tan()).abs() < 1e-14);
        let s = arc_length(rb, xi);
        assert!((roll_from_arc_length(rb, s) - xi).abs() < 1e-14);
        assert!(roll_angle_at(rb, 0.9 * rb).is_none());
    }
}
