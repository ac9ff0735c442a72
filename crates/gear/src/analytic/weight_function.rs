//! Weight function of an edge crack: the stress-intensity factor of a crack of depth a under any
//! crack-line stress σ(x) of the UNCRACKED body (Bueckner 1970, *Z. angew. Math. Mech.* 50; Rice
//! 1972, *Int. J. Solids Struct.* 8: the K of the cracked body under remote loads equals the K of
//! the crack faces loaded by the uncracked stress on the crack line),
//!
//! K = ∫₀^a σ(x) m(x, a) dx,
//! m(x, a) = 2/√(2π(a − x)) [1 + M₁ (1 − x/a)^½ + M₂ (1 − x/a) + M₃ (1 − x/a)^{3/2}],
//!
//! x from the mouth (the free surface) towards the tip: the universal form of Glinka & Shen
//! (1991, "Universal features of weight functions for cracks in mode I", *Eng. Fract. Mech.* 40,
//! 1135–1146). Its three coefficients follow from two reference solutions, Y₀ for a uniform
//! stress σ₀ (K = σ₀√(πa) Y₀) and Y₁ for the linearly decreasing σ₀(1 − x/a) (K = σ₀√(πa) Y₁), and
//! Glinka & Shen's third condition for an edge crack, a crack face of zero curvature at the mouth
//! (∂²m/∂x² = 0 at x = 0, i.e. M₂ = 3). With t = 1 − x/a, ∫₀^a t^k m dx = 2√a/√(2π) ∫₀¹ t^k
//! [t^{−½} + M₁ + M₂ t^½ + M₃ t] dt, so the two references are linear in (M₁, M₃):
//!
//! M₁ = (π/√2)(4Y₀ − 6Y₁) − 24/5,  M₂ = 3,  M₃ = (6π/√2)(2Y₁ − Y₀) + 8/5.
//!
//! Two bodies ([`EdgeCrackWeightFunction::half_plane`], [`EdgeCrackWeightFunction::strip`]):
//! - the edge crack in a half-plane: Y₀ = 1.1215 (Koiter; Tada, Paris & Irwin, *The Stress
//!   Analysis of Cracks Handbook*, 3rd ed. 2000, the edge crack in a half-plane), Y₁ = 0.439
//!   (Tada, ibid., the same crack under a linearly decreasing crack-face stress; Glinka & Shen's
//!   own half-plane coefficients give 1.1260 and 0.4403);
//! - the edge-cracked strip of width W at s = a/W: Y₀ = F_N(s) (tension, the uncracked stress is
//!   uniform), and Y₁ from pure bending, whose uncracked stress σ_b(1 − 2x/W) = σ_b[(1 − 2s) +
//!   2s(1 − x/a)] gives F_M = (1 − 2s) F_N + 2s Y₁, so Y₁ = [F_M − (1 − 2s) F_N]/(2s)
//!   ([`super::crack_lefm::tada_tension`], [`super::crack_lefm::tada_bending`]). F_N and F_M are
//!   fits (0.5 %), and Y₁ comes from their difference divided by 2s: for short cracks it inherits
//!   an error up to ≈ 0.01/(2s) (at s → 0 it tends to 0.359 instead of the half-plane's 0.439, the
//!   fits' O(s) terms not being those of the exact solutions: tested). The strip form is
//!   therefore meant for s ≳ 0.2; a short crack in a large body is the half-plane.

use super::crack_lefm::{tada_bending, tada_tension};
use super::quadrature::GaussLegendre;
use super::{require_finite, require_positive, AnalyticError, Result};
use std::f64::consts::{PI, SQRT_2};

/// Y₀ of the edge crack in a half-plane (uniform crack-face stress).
pub const HALF_PLANE_UNIFORM: f64 = 1.1215;
/// Y₁ of the edge crack in a half-plane (crack-face stress σ₀(1 − x/a)).
pub const HALF_PLANE_LINEAR: f64 = 0.439;

/// Glinka–Shen coefficients M₁, M₂, M₃ of an edge-crack weight function (module doc).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EdgeCrackWeightFunction {
    /// M₁, M₂, M₃.
    pub m: [f64; 3],
}

/// Gauss–Legendre points per panel and panels in u = √(1 − x/a) for [`EdgeCrackWeightFunction::
/// stress_intensity`]: 1e-10 relative on the smooth fields of the tests (against 4× the panels).
const ORDER: usize = 8;
const PANELS: usize = 8;

impl EdgeCrackWeightFunction {
    /// The weight function (Glinka & Shen 1991) that reproduces Y₀ (uniform) and Y₁ (σ₀(1 − x/a))
    /// with M₂ = 3.
    pub fn from_references(y0: f64, y1: f64) -> Result<Self> {
        require_positive("Y0 (uniform-stress factor)", y0)?;
        require_positive("Y1 (linear-stress factor)", y1)?;
        if y1 >= y0 {
            return Err(AnalyticError(format!(
                "Y1 = {y1} must be below Y0 = {y0}: σ₀(1 − x/a) ≤ σ₀ on the crack"
            )));
        }
        let c = PI / SQRT_2;
        Ok(EdgeCrackWeightFunction {
            m: [
                c * (4.0 * y0 - 6.0 * y1) - 24.0 / 5.0,
                3.0,
                6.0 * c * (2.0 * y1 - y0) + 8.0 / 5.0,
            ],
        })
    }

    /// The edge crack in a half-plane (module doc).
    pub fn half_plane() -> Self {
        Self::from_references(HALF_PLANE_UNIFORM, HALF_PLANE_LINEAR).expect("constants")
    }

    /// The edge-cracked strip at s = a/W in (0, 0.9] from Tada's F_N and F_M (module doc).
    pub fn strip(s: f64) -> Result<Self> {
        if !(s > 0.0 && s <= 0.9) {
            return Err(AnalyticError(format!(
                "relative crack depth a/W = {s} must be in (0, 0.9] for the strip weight function"
            )));
        }
        let (fn_, fm) = (tada_tension(s), tada_bending(s));
        Self::from_references(fn_, (fm - (1.0 - 2.0 * s) * fn_) / (2.0 * s))
    }

    /// m(x, a) (1/√m), 0 ≤ x < a.
    pub fn at(&self, x: f64, a: f64) -> f64 {
        let t = 1.0 - x / a;
        let r = t.sqrt();
        2.0 / (2.0 * PI * (a - x)).sqrt()
            * (1.0 + self.m[0] * r + self.m[1] * t + self.m[2] * t * r)
    }

    /// K = ∫₀^a σ(x) m(x, a) dx (Pa√m for σ in Pa) for a crack of depth `a` (m), x from the
    /// mouth. Substituting x = a(1 − u²) removes the tip singularity: K = 2√(2a/π) ∫₀¹ σ(a(1 − u²))
    /// [1 + M₁u + M₂u² + M₃u³] du, integrated by composite Gauss–Legendre.
    pub fn stress_intensity<F: FnMut(f64) -> f64>(&self, a: f64, sigma: F) -> Result<f64> {
        self.stress_intensity_with(a, sigma, PANELS)
    }

    fn stress_intensity_with<F: FnMut(f64) -> f64>(
        &self,
        a: f64,
        mut sigma: F,
        panels: usize,
    ) -> Result<f64> {
        require_positive("crack depth", a)?;
        let rule = GaussLegendre::new(ORDER)?;
        let [m1, m2, m3] = self.m;
        let i = rule.integrate(0.0, 1.0, panels, |u| {
            sigma(a * (1.0 - u * u)) * (1.0 + u * (m1 + u * (m2 + u * m3)))
        });
        let k = 2.0 * (2.0 * a / PI).sqrt() * i;
        require_finite("stress-intensity factor", k)?;
        Ok(k)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Y = K/(σ₀√(πa)) of the crack-face stress σ₀ f(x/a).
    fn factor(w: &EdgeCrackWeightFunction, f: impl Fn(f64) -> f64) -> f64 {
        let a = 0.003;
        w.stress_intensity(a, |x| f(x / a)).unwrap() / (PI * a).sqrt()
    }

    /// By construction: any (Y₀, Y₁) pair is reproduced (to the quadrature's 1e-12), and the
    /// strip's weight function gives back Tada's F_N (tension) and F_M (bending, uncracked
    /// stress 1 − 2x/W) for s = 0.05 … 0.8. M₂ = 3 is the zero curvature at the mouth: a central
    /// difference of m'' at x = 0 is 0 to the difference's error.
    #[test]
    fn reproduces_its_two_references() {
        for (y0, y1) in [(1.1215, 0.439), (1.4, 0.6), (2.5, 1.7)] {
            let w = EdgeCrackWeightFunction::from_references(y0, y1).unwrap();
            assert!((factor(&w, |_| 1.0) / y0 - 1.0).abs() < 1e-12);
            assert!((factor(&w, |r| 1.0 - r) / y1 - 1.0).abs() < 1e-12);
            let (a, h) = (1.0, 1e-3);
            let d2 = (w.at(2.0 * h, a) - 2.0 * w.at(h, a) + w.at(0.0, a)) / (h * h);
            assert!(d2.abs() < 1e-2 * w.at(0.0, a), "{d2}");
        }
        for s in [0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8] {
            let w = EdgeCrackWeightFunction::strip(s).unwrap();
            assert!((factor(&w, |_| 1.0) / tada_tension(s) - 1.0).abs() < 1e-12);
            let bend = factor(&w, |r| 1.0 - 2.0 * s * r);
            assert!((bend / tada_bending(s) - 1.0).abs() < 1e-12, "s {s}");
        }
    }

    /// Independent checks. (i) The half-plane weight function (from Y₀ and Y₁ only) against
    /// Glinka & Shen's own half-plane weight function, M = (0.0719768, 0.246984, 0.529659), fitted
    /// by them to the exact solution, on fields neither was built from: quadratic (1 − x/a)²,
    /// cubic, and a notch-like decay e^{−5x/a}; measured 1.6 %, 2.7 %, 3.3 % below: tolerance 4 % (the
    /// two forms share only Y₀ and Y₁, each ≈ 0.5 % apart: 1.1260 and 0.4403 for theirs).
    /// (ii) Tada's strip factors at small s cannot give the gradient: the strip's Y₁ tends to
    /// 0.359 as s → 0, 18 % below the half-plane's 0.439 (asserted between 15 and 20 %), and
    /// approaches it by s = 0.1 (4 %, asserted < 6 %): the strip form is for deep cracks.
    #[test]
    fn against_an_independent_half_plane_weight_function() {
        let hp = EdgeCrackWeightFunction::half_plane();
        let gs = EdgeCrackWeightFunction {
            m: [0.0719768, 0.246984, 0.529659],
        };
        type Field = (&'static str, fn(f64) -> f64);
        let fields: [Field; 3] = [
            ("quadratic", |r| (1.0 - r).powi(2)),
            ("cubic", |r| (1.0 - r).powi(3)),
            ("notch-like", |r| (-5.0 * r).exp()),
        ];
        for (name, f) in fields {
            let (a, b) = (factor(&hp, f), factor(&gs, f));
            eprintln!("{name}: M2 = 3 form {a:.4}, Glinka–Shen half-plane {b:.4}");
            assert!((a / b - 1.0).abs() < 0.04, "{name}: {a} vs {b}");
        }
        let lin = |s: f64| factor(&EdgeCrackWeightFunction::strip(s).unwrap(), |r| 1.0 - r);
        let small = lin(1e-4) / HALF_PLANE_LINEAR - 1.0;
        eprintln!(
            "strip Y1 at s = 1e-4: {:.4} ({:+.1} %)",
            lin(1e-4),
            100.0 * small
        );
        assert!(small < -0.15 && small > -0.20, "{small}");
        assert!((lin(0.1) / HALF_PLANE_LINEAR - 1.0).abs() < 0.06);
    }

    #[test]
    fn converged_and_errors() {
        let w = EdgeCrackWeightFunction::half_plane();
        let f = |x: f64| (-x / 0.001).exp() + 0.3;
        let a = w.stress_intensity(0.004, f).unwrap();
        let b = w.stress_intensity_with(0.004, f, 4 * PANELS).unwrap();
        assert!((a / b - 1.0).abs() < 1e-10, "{a} {b}");
        assert!(EdgeCrackWeightFunction::from_references(1.0, 1.2).is_err());
        assert!(EdgeCrackWeightFunction::from_references(f64::NAN, 0.4).is_err());
        assert!(EdgeCrackWeightFunction::strip(0.0).is_err());
        assert!(EdgeCrackWeightFunction::strip(0.95).is_err());
        assert!(w.stress_intensity(0.0, |_| 1.0).is_err());
        assert!(w.stress_intensity(0.001, |_| f64::NAN).is_err());
    }
}
