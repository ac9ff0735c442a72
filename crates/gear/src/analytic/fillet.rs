//! Fillet-foundation (gear body) compliance of Sainsot, Velex & Duverger (2004).
//!
//! P. Sainsot, P. Velex, O. Duverger, "Contribution of gear body to tooth deflections — a new
//! bidimensional analytical formula", *J. Mech. Des.* 126 (2004) 748–752, eq. (13) and Table 1:
//!
//! δ_f = (F cos² α_m / (E b)) · [L*(u_f/S_f)² + M*(u_f/S_f) + P*(1 + Q* tan² α_m)]
//!
//! with X*_i(h_fi, θ_f) = A_i/θ_f² + B_i h_fi² + C_i h_fi/θ_f + D_i/θ_f + E_i h_fi + F_i for
//! X* ∈ {L*, M*, P*, Q*}, h_fi = r_f / r_int, θ_f the half angle of the tooth root at the gear
//! centre (radians), S_f the root thickness (chord at the root circle), u_f the distance from the
//! root circle to the point where the load line crosses the tooth centre line, α_m the load angle.
//! The same table appears in Chaari, Fakhfakh & Haddar (2009, *Eur. J. Mech. A* 28, 461–468,
//! Table 1) and, digit for digit, in several independent public mesh-stiffness codes (Python and
//! MATLAB) found by searching for the coefficients. The formula is a fit to 2-D FE results; the
//! paper's fitting ranges are not checked here.

/// Sainsot et al. (2004) Table 1: rows L*, M*, P*, Q*; columns A, B, C, D, E, F.
pub const SAINSOT_TABLE: [[f64; 6]; 4] = [
    [-5.574e-5, -1.9986e-3, -2.3015e-4, 4.7702e-3, 0.0271, 6.8045],
    [60.111e-5, 28.100e-3, -83.431e-4, -9.9256e-3, 0.1624, 0.9086],
    [-50.952e-5, 185.50e-3, 0.0538e-4, 53.300e-3, 0.2895, 0.9236],
    [
        -6.2042e-5, 9.0889e-3, -4.0964e-4, 7.8297e-3, -0.1472, 0.6904,
    ],
];

/// The four polynomial coefficients L*, M*, P*, Q* of Sainsot et al. (2004).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SainsotCoefficients {
    /// L*
    pub l: f64,
    /// M*
    pub m: f64,
    /// P*
    pub p: f64,
    /// Q*
    pub q: f64,
}

/// X*_i(h_fi, θ_f) for the four rows of [`SAINSOT_TABLE`].
pub fn sainsot_coefficients(h_fi: f64, theta_f: f64) -> SainsotCoefficients {
    let x = |r: &[f64; 6]| {
        r[0] / (theta_f * theta_f)
            + r[1] * h_fi * h_fi
            + r[2] * h_fi / theta_f
            + r[3] / theta_f
            + r[4] * h_fi
            + r[5]
    };
    SainsotCoefficients {
        l: x(&SAINSOT_TABLE[0]),
        m: x(&SAINSOT_TABLE[1]),
        p: x(&SAINSOT_TABLE[2]),
        q: x(&SAINSOT_TABLE[3]),
    }
}

/// δ_f / F in m/N (Sainsot et al. 2004 eq 13). `e` is the modulus the caller chose (see
/// [`super::tooth::Modulus`]).
pub fn fillet_foundation_compliance(
    u_f: f64,
    s_f: f64,
    alpha_m: f64,
    h_fi: f64,
    theta_f: f64,
    e: f64,
    b: f64,
) -> f64 {
    let c = sainsot_coefficients(h_fi, theta_f);
    let r = u_f / s_f;
    let t = alpha_m.tan();
    alpha_m.cos().powi(2) / (e * b) * (c.l * r * r + c.m * r + c.p * (1.0 + c.q * t * t))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn polynomial_is_the_tabulated_one() {
        // Hand evaluation of the L* row at h_fi = 2, θ_f = 0.1 from Table 1.
        let c = sainsot_coefficients(2.0, 0.1);
        let l = -5.574e-5 / 0.01 - 1.9986e-3 * 4.0 - 2.3015e-4 * 20.0
            + 4.7702e-3 * 10.0
            + 0.0271 * 2.0
            + 6.8045;
        assert!((c.l - l).abs() < 1e-14);
        // All four stay positive over the range gears actually have (h_fi 1.5..4, θ_f 0.05..0.2).
        for h in [1.5, 2.5, 4.0] {
            for th in [0.05, 0.1, 0.2] {
                let c = sainsot_coefficients(h, th);
                assert!(
                    c.l > 0.0 && c.m > 0.0 && c.p > 0.0 && c.q > 0.0,
                    "{h} {th} {c:?}"
                );
            }
        }
    }

    #[test]
    fn compliance_scales_with_one_over_e_b() {
        let a = fillet_foundation_compliance(0.01, 0.008, 0.3, 2.0, 0.12, 2e11, 0.02);
        let b = fillet_foundation_compliance(0.01, 0.008, 0.3, 2.0, 0.12, 4e11, 0.01);
        assert!((a - b).abs() < 1e-15 * a.abs().max(1e-30) + 1e-25);
        assert!(a > 0.0);
    }
}
