//! Fracture-mechanics local flexibility of a cracked tooth section: the compliance a root crack
//! adds to a healthy tooth model, from the energy release rate (Castigliano).
//!
//! A crack of depth a growing by da through a face width b releases b·G·da of complementary
//! energy, G = (K_I² + K_II²)/E' (plane strain E' = E/(1 − ν²), plane stress E' = E; Irwin). Under
//! a load F the compliance along F therefore grows by (Paris' displacement formula; Dimarogonas &
//! Paipetis 1983, *Analytical Methods in Rotor Dynamics*, ch. 5; Dimarogonas 1996, *Eng. Fract.
//! Mech.* 55, 831–857, the cracked-beam "local flexibility")
//!
//! ΔC = (2b/E') ∫₀^a [(K_I/F)² + (K_II/F)²] da.
//!
//! The section is an edge-cracked strip of width W (the section thickness) under the section
//! forces of a unit tooth load F at load angle α₁ applied at (h_L, y_L) (the PEM's
//! [`super::pem::LoadPoint`]): moment about the section centre m = cos α₁ (y_L − y_s) − sin α₁ h_L
//! (positive puts the cracked, loaded side in tension), compression n = sin α₁, shear v = cos α₁.
//! With the stress-intensity factors of Tada, Paris & Irwin (*The Stress Analysis of Cracks
//! Handbook*, 3rd ed. 2000, single edge crack in a strip, s = a/W, both fits 0.5 % for any a/W)
//!
//! K_I  = √(πa) [6m/(bW²) F_M(s) − n/(bW) F_N(s)]
//! F_M(s) = √(tan(πs/2)/(πs/2)) [0.923 + 0.199 (1 − sin(πs/2))⁴] / cos(πs/2)   (pure bending)
//! F_N(s) = √(tan(πs/2)/(πs/2)) [0.752 + 2.02 s + 0.37 (1 − sin(πs/2))³] / cos(πs/2)   (tension)
//! K_II = √(πa) v/(bW) F_II(s),  F_II(s) = (1.122 − 0.561 s + 0.085 s² + 0.180 s³)/√(1 − s)
//!
//! (F_II: the edge-cracked strip in shear as the cracked-shaft and cracked-Timoshenko-beam
//! literature quotes it from Tada, e.g. Dimarogonas & Papadopoulos; no accuracy is stated with it,
//! and it is the only factor here not checked against a second source), substituting a = W s:
//!
//! ΔC_I  = (2π/(E' b)) ∫₀^s σ [6 (m/W) F_M(σ) − n F_N(σ)]² dσ
//! ΔC_II = (2π/(E' b)) v² ∫₀^s σ F_II(σ)² dσ.
//!
//! For pure bending ΔC_I = 72π m² ∫ σ F_M² dσ / (E' b W²), the cracked-beam rotational spring
//! whose closed form Tada gives separately as 24 V₂(s)/(E' b W²) (tested). K_I and K_II are linear
//! in F, so the crack is taken open at every load (the linear FE model has no crack-face contact
//! either); the sign of the combined K_I is kept in its square's cross term.
//!
//! Geometric idealisation of a gear-tooth root crack ([`CrackedSection::from_inclined_crack`]):
//! a straight crack from a mouth (x_m, y_m) on the loaded fillet at the angle υ to the tooth
//! centre line is projected onto the section normal to the centre line through the mouth, the
//! section of the tooth's beam the crack belongs to: a = q sin υ, W = 2 x_m (a symmetric tooth:
//! the section ends at the mirrored fillet point), y_s = y_m. The remaining ligament W − a is
//! the one the limiting line of [`super::crack`] leaves at that height. The strip formulas assume
//! the strip continues on both sides of the crack; at the root the material below the section is
//! the wider gear body, which the healthy model's fillet-foundation term already carries: the
//! crack term is added to it, not in place of it.

use super::pem::LoadPoint;
use super::quadrature::GaussLegendre;
use super::{require_finite, require_positive, AnalyticError, Result};
use std::f64::consts::{FRAC_PI_2, PI};

/// Tada et al. 2000 F_M(s): edge crack in a strip under pure bending, s = a/W in [0, 1).
pub fn tada_bending(s: f64) -> f64 {
    let t = FRAC_PI_2 * s;
    tan_ratio(t) * (0.923 + 0.199 * (1.0 - t.sin()).powi(4)) / t.cos()
}

/// Tada's F_N(s): edge crack in a strip under tension (load at the centre of the uncracked
/// section), s = a/W in [0, 1).
pub fn tada_tension(s: f64) -> f64 {
    let t = FRAC_PI_2 * s;
    tan_ratio(t) * (0.752 + 2.02 * s + 0.37 * (1.0 - t.sin()).powi(3)) / t.cos()
}

/// F_II(s): edge crack in a strip under in-plane shear, s = a/W in [0, 1).
pub fn tada_shear(s: f64) -> f64 {
    (1.122 - 0.561 * s + 0.085 * s * s + 0.180 * s.powi(3)) / (1.0 - s).sqrt()
}

/// Tada's V₂(s): the rotation a crack adds to a strip in pure bending, θ = 24 M V₂(s)/(E' b W²)
/// (1 % for any a/W). Not used by the model; the independent check of its bending integral.
pub fn tada_bending_rotation(s: f64) -> f64 {
    (s / (1.0 - s)).powi(2)
        * (5.93 - 19.69 * s + 37.14 * s * s - 35.84 * s.powi(3) + 13.12 * s.powi(4))
}

/// √(tan t / t), 1 at t = 0.
fn tan_ratio(t: f64) -> f64 {
    if t.abs() < 1e-8 {
        1.0
    } else {
        (t.tan() / t).sqrt()
    }
}

/// The cracked section of the tooth's beam: an edge-cracked strip normal to the centre line.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CrackedSection {
    /// y_s: height of the section along the centre line from the gear centre (m).
    pub height_m: f64,
    /// W: section thickness, centred on the centre line (m).
    pub thickness_m: f64,
    /// a: crack depth in the section, from the loaded side (m), 0 ≤ a < W.
    pub crack_depth_m: f64,
}

impl CrackedSection {
    /// The straight crack of depth q at the angle υ (rad) to the centre line from the mouth
    /// (x_m, y_m) on the loaded fillet, projected onto the section through the mouth (module
    /// doc): a = q sin υ, W = 2 x_m, y_s = y_m. Errors when the projection reaches the opposite
    /// side or an input is not finite and positive.
    pub fn from_inclined_crack(mouth_m: [f64; 2], depth_m: f64, angle_rad: f64) -> Result<Self> {
        require_positive("crack mouth distance from the centre line", mouth_m[0])?;
        require_finite("crack mouth height", mouth_m[1])?;
        if !(depth_m.is_finite() && depth_m >= 0.0) {
            return Err(AnalyticError(format!(
                "crack depth must be finite and >= 0, got {depth_m} m"
            )));
        }
        if !(angle_rad > 0.0 && angle_rad <= FRAC_PI_2) {
            return Err(AnalyticError(format!(
                "crack angle must be in (0, 90°], got {angle_rad} rad"
            )));
        }
        let s = CrackedSection {
            height_m: mouth_m[1],
            thickness_m: 2.0 * mouth_m[0],
            crack_depth_m: depth_m * angle_rad.sin(),
        };
        s.check()?;
        Ok(s)
    }

    fn check(&self) -> Result<()> {
        require_finite("cracked section height", self.height_m)?;
        require_positive("cracked section thickness", self.thickness_m)?;
        if !(self.crack_depth_m >= 0.0 && self.crack_depth_m < self.thickness_m) {
            return Err(AnalyticError(format!(
                "crack depth {} m in the section must be in [0, {} m) (the section thickness)",
                self.crack_depth_m, self.thickness_m
            )));
        }
        Ok(())
    }

    /// s = a/W.
    pub fn relative_depth(&self) -> f64 {
        self.crack_depth_m / self.thickness_m
    }
}

/// The compliance the crack adds along the load (m/N), by mode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CrackCompliance {
    /// ΔC_I: opening (bending and compression).
    pub opening: f64,
    /// ΔC_II: sliding (shear).
    pub sliding: f64,
}

impl CrackCompliance {
    /// ΔC_I + ΔC_II (m/N).
    pub fn total(&self) -> f64 {
        self.opening + self.sliding
    }
}

/// Gauss–Legendre points per panel and panels over [0, s] for the crack integrals: converged to
/// 1e-10 relative for s ≤ 0.9 (tested against 4× the panels).
const ORDER: usize = 10;
const PANELS: usize = 8;

/// ΔC of [`CrackedSection`] under the unit tooth load `load` (module doc), with the modulus
/// `e_prime_pa` (E' of the caller's plane stress / strain choice) and face width `face_width_m`:
/// Paris' displacement formula on Tada's factors.
pub fn crack_compliance(
    section: &CrackedSection,
    load: &LoadPoint,
    e_prime_pa: f64,
    face_width_m: f64,
) -> Result<CrackCompliance> {
    crack_compliance_with(section, load, e_prime_pa, face_width_m, PANELS)
}

fn crack_compliance_with(
    section: &CrackedSection,
    load: &LoadPoint,
    e_prime_pa: f64,
    face_width_m: f64,
    panels: usize,
) -> Result<CrackCompliance> {
    section.check()?;
    require_positive("modulus E'", e_prime_pa)?;
    require_positive("face width", face_width_m)?;
    for (name, v) in [
        ("load angle", load.load_angle),
        ("load height", load.y),
        ("load half thickness", load.h),
    ] {
        require_finite(name, v)?;
    }
    let s = section.relative_depth();
    if s == 0.0 {
        return Ok(CrackCompliance {
            opening: 0.0,
            sliding: 0.0,
        });
    }
    let (ca, sa) = (load.load_angle.cos(), load.load_angle.sin());
    let m = ca * (load.y - section.height_m) - sa * load.h;
    let (n, v) = (sa, ca);
    let mw = 6.0 * m / section.thickness_m;
    let rule = GaussLegendre::new(ORDER)?;
    let i_open = rule.integrate(0.0, s, panels, |x| {
        let k = mw * tada_bending(x) - n * tada_tension(x);
        x * k * k
    });
    let i_slide = rule.integrate(0.0, s, panels, |x| x * tada_shear(x).powi(2));
    let c = 2.0 * PI / (e_prime_pa * face_width_m);
    let out = CrackCompliance {
        opening: c * i_open,
        sliding: c * v * v * i_slide,
    };
    if !(out.opening.is_finite() && out.sliding.is_finite()) {
        return Err(AnalyticError(format!(
            "crack compliance not finite at a/W = {s} (section {section:?})"
        )));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    const E: f64 = 2.2e11;
    const B: f64 = 0.08;

    /// A load perpendicular to the centre line at height `arm` above the section, on the centre
    /// line: pure bending m = arm plus shear v = 1.
    fn lateral(arm: f64, y_s: f64) -> LoadPoint {
        LoadPoint {
            load_angle: 0.0,
            y: y_s + arm,
            h: 0.0,
        }
    }

    #[test]
    fn factors_start_at_the_free_edge_value() {
        // All three tend to the edge-crack factor 1.122 of a half-plane as a/W → 0.
        for f in [tada_bending, tada_tension, tada_shear] {
            assert!((f(0.0) - 1.122).abs() < 1e-12);
            assert!((f(1e-6) - 1.122).abs() < 1e-5);
        }
    }

    /// The bending part integrated from F_M equals Tada's separately fitted rotation V₂:
    /// 3π ∫₀^s σ F_M² dσ = V₂(s). Tolerance 4 %: the stated accuracies (F_M 0.5 %, so 1 % in F_M²;
    /// V₂ 1 %) would allow 2 %; measured 0.3 % up to s = 0.1, 2.2 % at s = 0.3 (the rig's deepest
    /// crack has s = 0.39), 3.3 % at s = 0.6–0.7, so one of the two fits is less accurate there
    /// than stated. A wrong factor (6 vs 12, π, a W² for a W) would miss by far more.
    #[test]
    fn bending_flexibility_is_tadas_rotation() {
        let (w, arm) = (0.01, 0.02);
        for s in [0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8] {
            let sec = CrackedSection {
                height_m: 0.04,
                thickness_m: w,
                crack_depth_m: s * w,
            };
            let c = crack_compliance(&sec, &lateral(arm, 0.04), E, B).unwrap();
            // δ_bending = θ · arm, θ = 24 M V₂ / (E b W²), M = arm per unit load
            let tada = 24.0 * arm * arm * tada_bending_rotation(s) / (E * B * w * w);
            assert!(
                (c.opening / tada - 1.0).abs() < 0.04,
                "s {s}: {} vs {tada}",
                c.opening
            );
        }
    }

    /// Small cracks: F ≈ 1.122 on [0, s], so ΔC_I ≈ (2π/(E'b)) (6m/W − n)² 1.122² s²/2 and
    /// ΔC_II ≈ (2π/(E'b)) v² 1.122² s²/2, to O(s) (0.2 % at s = 1e-3).
    #[test]
    fn small_crack_limit() {
        let sec = CrackedSection {
            height_m: 0.04,
            thickness_m: 0.01,
            crack_depth_m: 1e-5,
        };
        let load = LoadPoint {
            load_angle: 0.4,
            y: 0.05,
            h: 0.003,
        };
        let c = crack_compliance(&sec, &load, E, B).unwrap();
        let (ca, sa) = (0.4f64.cos(), 0.4f64.sin());
        let m = ca * 0.01 - sa * 0.003;
        let f2 = 1.122f64.powi(2) * 1e-6 / 2.0 * 2.0 * PI / (E * B);
        let open = (6.0 * m / 0.01 - sa).powi(2) * f2;
        assert!(
            (c.opening / open - 1.0).abs() < 2e-3,
            "{}",
            c.opening / open
        );
        assert!((c.sliding / (ca * ca * f2) - 1.0).abs() < 2e-3);
    }

    #[test]
    fn integrals_are_converged() {
        let sec = CrackedSection {
            height_m: 0.04,
            thickness_m: 0.01,
            crack_depth_m: 0.009,
        };
        let load = LoadPoint {
            load_angle: 0.3,
            y: 0.048,
            h: 0.002,
        };
        let a = crack_compliance(&sec, &load, E, B).unwrap();
        let b = crack_compliance_with(&sec, &load, E, B, 4 * PANELS).unwrap();
        assert!((a.opening / b.opening - 1.0).abs() < 1e-10);
        assert!((a.sliding / b.sliding - 1.0).abs() < 1e-10);
    }

    /// Monotonic in depth, zero without a crack, and a higher load (longer arm) sees more.
    #[test]
    fn grows_with_depth_and_arm() {
        let mut last = -1.0;
        for i in 0..=8 {
            let sec = CrackedSection {
                height_m: 0.04,
                thickness_m: 0.01,
                crack_depth_m: 0.001 * i as f64,
            };
            let c = crack_compliance(&sec, &lateral(0.008, 0.04), E, B)
                .unwrap()
                .total();
            if i == 0 {
                assert_eq!(c, 0.0);
            }
            assert!(c > last, "a = {} mm", i);
            last = c;
            let far = crack_compliance(&sec, &lateral(0.012, 0.04), E, B)
                .unwrap()
                .total();
            assert!(i == 0 || far > c);
        }
    }

    #[test]
    fn inclined_crack_projects_onto_the_mouth_section() {
        let s = CrackedSection::from_inclined_crack([0.0054, 0.039], 0.006, 45f64.to_radians())
            .unwrap();
        assert!((s.crack_depth_m - 0.006 * 0.5f64.sqrt()).abs() < 1e-15);
        assert_eq!((s.thickness_m, s.height_m), (0.0108, 0.039));
        for (mouth, q, u) in [
            ([0.005, 0.04], 0.013, 1.0),
            ([-0.005, 0.04], 0.001, 1.0),
            ([0.005, 0.04], -0.001, 1.0),
            ([0.005, 0.04], 0.001, 0.0),
            ([0.005, f64::NAN], 0.001, 1.0),
        ] {
            assert!(
                CrackedSection::from_inclined_crack(mouth, q, u).is_err(),
                "{mouth:?} {q} {u}"
            );
        }
        let sec = CrackedSection {
            height_m: 0.04,
            thickness_m: 0.01,
            crack_depth_m: 0.002,
        };
        assert!(crack_compliance(&sec, &lateral(0.01, 0.04), -1.0, B).is_err());
    }
}
