//! Contact (Hertzian) stiffness of a tooth pair.
//!
//! # The formula the project uses
//! The contact term that issue 4 adds "once, by a stated formula" is **Yang & Lin (1987)**:
//!
//! k_h = π E b / (4 (1 − ν²))   (equal materials), i.e. k_h = π b E* / 2 with
//! 1/E* = (1 − ν₁²)/E₁ + (1 − ν₂²)/E₂
//!
//! (D. C. H. Yang, J. Y. Lin, "Hertzian damping, tooth friction and bending elasticity in gear
//! impact dynamics", *J. Mech. Trans. Autom. Des.* 109 (1987) 189–196; used unchanged by Tian
//! (2004, MSc thesis, Univ. of Alberta) and Chen & Shao (2011, *Eng. Fail. Anal.* 18, 2149–2164)).
//! Why this one:
//! - it is linear (independent of load), as the linear FE model and the LPM are;
//! - it is the contact term of every potential-energy paper the PEM here reproduces, so the
//!   FE-vs-PEM comparison isolates the structural terms;
//! - a 2-D line contact has no approach without a reference depth (the half-space solution grows
//!   like ln(1/width)); the Hertz-based formulas (Weber 1949, Palmgren) fix that depth
//!   implicitly, so adding them to an FE deflection measured at some depth counts part of the
//!   body twice or not at all. Yang & Lin's constant is the conventional choice and is kept apart
//!   in the output so that anyone can swap it.
//!
//! [`palmgren_line_contact`] gives the empirical, load-dependent alternative for steel
//! (Palmgren, *Ball and Roller Bearing Engineering*, 3rd ed., 1959; Harris & Kotzalas, *Rolling
//! Bearing Analysis*, 5th ed., eq. for roller–raceway line contact):
//! δ (mm) = 3.84·10⁻⁵ F^0.9 / l^0.8 with F in N and l in mm — used for the torque sweep, where
//! the paper's 1 N·m makes the contact much softer than Yang & Lin's constant.

use super::{require_positive, Result};

/// Effective modulus E* with 1/E* = (1 − ν₁²)/E₁ + (1 − ν₂²)/E₂ (Johnson 1985 eq 4.22,
/// *Contact Mechanics*).
pub fn effective_modulus(e1: f64, nu1: f64, e2: f64, nu2: f64) -> Result<f64> {
    require_positive("youngs modulus 1", e1)?;
    require_positive("youngs modulus 2", e2)?;
    Ok(1.0 / ((1.0 - nu1 * nu1) / e1 + (1.0 - nu2 * nu2) / e2))
}

/// Yang & Lin 1987 contact stiffness k_h = π b E* / 2 in N/m (= π E b / (4(1 − ν²)) for equal
/// materials).
pub fn hertz_stiffness(e1: f64, nu1: f64, e2: f64, nu2: f64, face_width_m: f64) -> Result<f64> {
    require_positive("face width", face_width_m)?;
    Ok(std::f64::consts::PI * face_width_m * effective_modulus(e1, nu1, e2, nu2)? / 2.0)
}

/// Palmgren 1959 line contact of steel on steel at normal force `force_n` on contact length
/// `length_m`: returns (approach δ in m, secant stiffness F/δ, tangent stiffness dF/dδ = F/(0.9 δ))
/// in SI.
pub fn palmgren_line_contact(force_n: f64, length_m: f64) -> Result<(f64, f64, f64)> {
    require_positive("force", force_n)?;
    require_positive("contact length", length_m)?;
    let delta_mm = 3.84e-5 * force_n.powf(0.9) / (length_m * 1e3).powf(0.8);
    let delta = delta_mm * 1e-3;
    Ok((delta, force_n / delta, force_n / (0.9 * delta)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn yang_lin_equal_materials_closed_form() {
        let k = hertz_stiffness(200e9, 0.3, 200e9, 0.3, 0.02).unwrap();
        let closed = std::f64::consts::PI * 200e9 * 0.02 / (4.0 * (1.0 - 0.09));
        assert!((k / closed - 1.0).abs() < 1e-14);
    }

    #[test]
    fn palmgren_hand_value_and_tangent_is_stiffer() {
        // 1000 N on 10 mm: δ = 3.84e-5 · 1000^0.9 / 10^0.8 mm = 3.00e-3 mm.
        let (d, ks, kt) = palmgren_line_contact(1000.0, 0.01).unwrap();
        let hand = 3.84e-5 * 1000f64.powf(0.9) / 10f64.powf(0.8) * 1e-3;
        assert!((d / hand - 1.0).abs() < 1e-14);
        assert!(kt > ks);
        assert!(palmgren_line_contact(-1.0, 0.01).is_err());
    }
}
