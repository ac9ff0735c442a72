//! Potential-energy method (PEM) for one spur tooth: bending, shear and axial compression of a
//! non-uniform cantilever plus the fillet-foundation term.
//!
//! The tooth stores the energies (Yang & Lin 1987; Tian 2004, §3.2; Chen & Shao
//! 2011, §2.1)
//!
//! U_b = F²/(2k_b) = ∫ M²/(2 E I_y) dy,   M = F_b (y_L − y) − F_a h_L
//! U_s = F²/(2k_s) = ∫ 1.2 F_b²/(2 G A_y) dy
//! U_a = F²/(2k_a) = ∫ F_a²/(2 E A_y) dy
//!
//! with F_b = F cos α₁, F_a = F sin α₁ (α₁ the load angle, see [`super::tooth`]), A_y = 2 h b,
//! I_y = (2h)³ b / 12, the integral running along the centre line from the root section to the
//! load height y_L. Substituting the involute parametrisation y(α), h(α) gives exactly Tian's
//! closed integrands in α, e.g.
//! 1/k_b = ∫_{−α₁}^{α₂} 3{1 + cos α₁[(α₂ − α) sin α − cos α]}² (α₂ − α) cos α
//!         / (2 E b [sin α + (α₂ − α) cos α]³) dα;
//! here the integrals are evaluated in (y, h) form so that the same code serves the straight root
//! segment, the cracked section and the closed-form test cases. The quadrature is composite
//! Gauss–Legendre; [`Quadrature::default`] is converged to better than 1e-10 relative (tested).
//! The fillet-foundation term is [`super::fillet`] (Sainsot et al. 2004) with
//! u_f = y_L − h_L tan α₁ − r_f and S_f = 2 h_root.

use super::fillet::fillet_foundation_compliance;
use super::quadrature::GaussLegendre;
use super::tooth::{SpurToothInput, ToothGeometry};
use super::{AnalyticError, Result};

/// Shear correction factor of a rectangular section used by Yang & Lin / Tian (1.2).
pub const SHEAR_FACTOR: f64 = 1.2;

/// Compliances of one tooth along the line of action, in m/N. Their sum is the tooth compliance
/// without the contact term (that is [`super::hertz`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Compliances {
    /// 1/k_b
    pub bending: f64,
    /// 1/k_s
    pub shear: f64,
    /// 1/k_a
    pub axial: f64,
    /// 1/k_f (0 when no bore radius is given)
    pub fillet_foundation: f64,
}

impl Compliances {
    /// Sum of the four terms (m/N).
    pub fn total(&self) -> f64 {
        self.bending + self.shear + self.axial + self.fillet_foundation
    }

    /// 1 / total (N/m).
    pub fn stiffness(&self) -> f64 {
        1.0 / self.total()
    }
}

/// Composite Gauss–Legendre settings for the beam integrals.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Quadrature {
    /// Points per panel.
    pub order: usize,
    /// Panels per segment.
    pub panels: usize,
}

impl Default for Quadrature {
    fn default() -> Self {
        Self {
            order: 10,
            panels: 16,
        }
    }
}

/// One piece of the cantilever, from the root upwards.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Segment {
    /// Constant half thickness `half_thickness` from height `y0` to `y1` (y0 < y1).
    Straight {
        /// lower height
        y0: f64,
        /// upper height
        y1: f64,
        /// half thickness
        half_thickness: f64,
    },
    /// Half thickness linear in the height, `h0` at `y0` to `h1` at `y1` (y0 < y1): a piece of
    /// a tabulated profile ([`super::profile_pem`]).
    Linear {
        /// lower height
        y0: f64,
        /// upper height
        y1: f64,
        /// half thickness at y0
        h0: f64,
        /// half thickness at y1
        h1: f64,
    },
    /// Involute of the base circle between parameters `alpha_lo` (upper, nearer the tip) and
    /// `alpha_hi` (lower, nearer the root); see [`super::tooth`] for the parametrisation.
    Involute {
        /// base radius
        base_radius: f64,
        /// α₂
        alpha2: f64,
        /// parameter at the upper end
        alpha_lo: f64,
        /// parameter at the lower end
        alpha_hi: f64,
    },
}

/// The load: angle α₁ to the perpendicular of the centre line, application point (h_L, y_L).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoadPoint {
    /// α₁
    pub load_angle: f64,
    /// y_L
    pub y: f64,
    /// h_L
    pub h: f64,
}

/// Bending, shear and axial compliance (m/N) of a cantilever made of `segments`, loaded at
/// `load`, per unit force. `loaded_side_limit` caps the half thickness on the loaded side (the
/// crack model of [`super::crack`]); `None` for a healthy tooth. Tian 2004's energies (module doc).
pub fn beam_compliances(
    segments: &[Segment],
    load: &LoadPoint,
    e: f64,
    g: f64,
    b: f64,
    quad: Quadrature,
    loaded_side_limit: Option<f64>,
) -> Result<(f64, f64, f64)> {
    let rule = GaussLegendre::new(quad.order)?;
    let (ca, sa) = (load.load_angle.cos(), load.load_angle.sin());
    let mut bad = None;
    let mut acc = (0.0, 0.0, 0.0);
    let mut section = |y: f64, h: f64, w: f64| -> (f64, f64, f64) {
        let loaded = loaded_side_limit.map_or(h, |l| h.min(l));
        let width = h + loaded;
        if width <= 0.0 || !width.is_finite() {
            bad = Some(y);
            return (0.0, 0.0, 0.0);
        }
        let area = width * b;
        let inertia = width.powi(3) * b / 12.0;
        let moment = ca * (load.y - y) - sa * load.h;
        (
            w * moment * moment / (e * inertia),
            w * SHEAR_FACTOR * ca * ca / (g * area),
            w * sa * sa / (e * area),
        )
    };
    for s in segments {
        let mut add = |v: (f64, f64, f64)| {
            acc.0 += v.0;
            acc.1 += v.1;
            acc.2 += v.2;
        };
        match *s {
            Segment::Straight {
                y0,
                y1,
                half_thickness,
            } => {
                let mut parts = (0.0, 0.0, 0.0);
                parts.0 =
                    rule.integrate(y0, y1, quad.panels, |y| section(y, half_thickness, 1.0).0);
                parts.1 =
                    rule.integrate(y0, y1, quad.panels, |y| section(y, half_thickness, 1.0).1);
                parts.2 =
                    rule.integrate(y0, y1, quad.panels, |y| section(y, half_thickness, 1.0).2);
                add(parts);
            }
            Segment::Linear { y0, y1, h0, h1 } => {
                let h = |y: f64| h0 + (h1 - h0) * (y - y0) / (y1 - y0);
                let mut parts = (0.0, 0.0, 0.0);
                parts.0 = rule.integrate(y0, y1, 1, |y| section(y, h(y), 1.0).0);
                parts.1 = rule.integrate(y0, y1, 1, |y| section(y, h(y), 1.0).1);
                parts.2 = rule.integrate(y0, y1, 1, |y| section(y, h(y), 1.0).2);
                add(parts);
            }
            Segment::Involute {
                base_radius: rb,
                alpha2,
                alpha_lo,
                alpha_hi,
            } => {
                let mut eval = |a: f64| {
                    let h = rb * (a.sin() + (alpha2 - a) * a.cos());
                    let y = rb * (a.cos() - (alpha2 - a) * a.sin());
                    let dy = rb * (alpha2 - a) * a.cos(); // |dy/dα|
                    section(y, h, dy)
                };
                let mut parts = (0.0, 0.0, 0.0);
                parts.0 = rule.integrate(alpha_lo, alpha_hi, quad.panels, |a| eval(a).0);
                parts.1 = rule.integrate(alpha_lo, alpha_hi, quad.panels, |a| eval(a).1);
                parts.2 = rule.integrate(alpha_lo, alpha_hi, quad.panels, |a| eval(a).2);
                add(parts);
            }
        }
    }
    if let Some(y) = bad {
        return Err(AnalyticError(format!(
            "the loaded section has no material left at height {y} m (crack too deep)"
        )));
    }
    Ok(acc)
}

/// The cantilever segments of a tooth loaded at involute parameter `alpha_load` (= −α₁).
pub fn tooth_segments(g: &ToothGeometry, alpha_load: f64) -> Vec<Segment> {
    let mut v = Vec::with_capacity(2);
    if g.root_below_base {
        v.push(Segment::Straight {
            y0: g.root_y,
            y1: g.base_radius * g.alpha2.cos(),
            half_thickness: g.root_half_thickness,
        });
    }
    v.push(Segment::Involute {
        base_radius: g.base_radius,
        alpha2: g.alpha2,
        alpha_lo: alpha_load,
        alpha_hi: g.alpha_root,
    });
    v
}

/// Compliances of the tooth of `input` loaded on the flank at radius `load_radius_m` (between the
/// base/root circle and the tip circle), normal force along the line of action.
pub fn tooth_compliances(input: &SpurToothInput, load_radius_m: f64) -> Result<Compliances> {
    let g = ToothGeometry::new(input)?;
    let alpha = g.alpha_at_radius(load_radius_m)?;
    compliances_at(input, &g, alpha, None, Quadrature::default())
}

/// Same as [`tooth_compliances`], the load given by its load angle α₁ (rad).
pub fn tooth_compliances_at_load_angle(
    input: &SpurToothInput,
    load_angle_rad: f64,
) -> Result<Compliances> {
    let g = ToothGeometry::new(input)?;
    let r = load_radius_from_angle(&g, load_angle_rad)?;
    let alpha = g.alpha_at_radius(r)?;
    compliances_at(input, &g, alpha, None, Quadrature::default())
}

/// The load radius of load angle α₁: r = r_b √(1 + (α₁ + α₂)²).
pub fn load_radius_from_angle(g: &ToothGeometry, load_angle_rad: f64) -> Result<f64> {
    let roll = load_angle_rad + g.alpha2;
    if !(roll.is_finite() && roll >= 0.0) {
        return Err(AnalyticError(format!(
            "load angle {load_angle_rad} rad is below the base circle"
        )));
    }
    Ok(g.base_radius * (1.0 + roll * roll).sqrt())
}

/// Compliances at involute parameter `alpha` with an optional loaded-side limit (crack).
pub(crate) fn compliances_at(
    input: &SpurToothInput,
    g: &ToothGeometry,
    alpha: f64,
    loaded_side_limit: Option<f64>,
    quad: Quadrature,
) -> Result<Compliances> {
    let load = LoadPoint {
        load_angle: -alpha,
        y: g.height(alpha),
        h: g.half_thickness(alpha),
    };
    if load.y < g.root_y {
        return Err(AnalyticError(format!(
            "load point at height {} m is below the root section at {} m",
            load.y, g.root_y
        )));
    }
    let segments = tooth_segments(g, alpha);
    let (bending, shear, axial) = beam_compliances(
        &segments,
        &load,
        g.e_beam,
        g.shear_modulus,
        input.face_width_m,
        quad,
        loaded_side_limit,
    )?;
    let fillet_foundation = match input.bore_radius_m {
        None => 0.0,
        Some(r_int) => {
            let u_f = load.y - load.h * load.load_angle.tan() - g.root_radius;
            fillet_foundation_compliance(
                u_f,
                2.0 * g.root_half_thickness,
                load.load_angle,
                g.root_radius / r_int,
                g.root_half_angle,
                g.e_beam,
                input.face_width_m,
            )
        }
    };
    Ok(Compliances {
        bending,
        shear,
        axial,
        fillet_foundation,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const E: f64 = 200e9;
    const G: f64 = 200e9 / 2.6;

    /// A rectangular cantilever of half thickness `h`, length `l`, width `b`.
    fn rect(l: f64, h: f64) -> [Segment; 1] {
        [Segment::Straight {
            y0: 0.0,
            y1: l,
            half_thickness: h,
        }]
    }

    #[test]
    fn uniform_cantilever_recovers_l3_over_3ei() {
        // Transverse tip load (α₁ = 0): δ/F = L³/(3EI) + 1.2 L/(GA) (Timoshenko & Gere, *Mechanics
        // of Materials*, cantilever with end load; shear term with the 1.2 factor of Yang & Lin).
        let (l, h, b) = (0.01, 0.003, 0.02);
        let load = LoadPoint {
            load_angle: 0.0,
            y: l,
            h,
        };
        let (kb, ks, ka) =
            beam_compliances(&rect(l, h), &load, E, G, b, Quadrature::default(), None).unwrap();
        let i = (2.0 * h).powi(3) * b / 12.0;
        let a = 2.0 * h * b;
        assert!((kb / (l.powi(3) / (3.0 * E * i)) - 1.0).abs() < 1e-13);
        assert!((ks / (1.2 * l / (G * a)) - 1.0).abs() < 1e-13);
        assert!(ka.abs() < 1e-30);
    }

    #[test]
    fn inclined_load_on_uniform_cantilever_closed_form() {
        // M(y) = F(cos α₁ (L − y) − sin α₁ h): ∫M²/EI = (c²L³/3 − c s h L² + s²h²L)/(EI).
        let (l, h, b, a1) = (0.012, 0.004, 0.015, 0.4f64);
        let load = LoadPoint {
            load_angle: a1,
            y: l,
            h,
        };
        let (kb, ks, ka) =
            beam_compliances(&rect(l, h), &load, E, G, b, Quadrature::default(), None).unwrap();
        let (c, s) = (a1.cos(), a1.sin());
        let i = (2.0 * h).powi(3) * b / 12.0;
        let area = 2.0 * h * b;
        let kb_exact = (c * c * l.powi(3) / 3.0 - c * s * h * l * l + s * s * h * h * l) / (E * i);
        assert!((kb / kb_exact - 1.0).abs() < 1e-13);
        assert!((ks / (1.2 * c * c * l / (G * area)) - 1.0).abs() < 1e-13);
        assert!((ka / (s * s * l / (E * area)) - 1.0).abs() < 1e-13);
    }

    fn z19() -> SpurToothInput {
        // Tian (2004) / Chen & Shao (2011) example gear: z = 19, m = 3.2 mm, α₀ = 20°, b = 16 mm.
        let mut t = SpurToothInput::steel(3.2e-3, 19, 20f64.to_radians(), 0.0);
        t.face_width_m = 0.016;
        t.youngs_pa = 2.068e11;
        t
    }

    #[test]
    fn quadrature_is_converged() {
        let t = z19();
        let g = ToothGeometry::new(&t).unwrap();
        for r in [g.base_radius * 1.01, g.pitch_radius, g.tip_radius] {
            let a = g.alpha_at_radius(r).unwrap();
            let c0 = compliances_at(&t, &g, a, None, Quadrature::default()).unwrap();
            let q = Quadrature {
                order: 20,
                panels: 64,
            };
            let c1 = compliances_at(&t, &g, a, None, q).unwrap();
            for (x, y) in [
                (c0.bending, c1.bending),
                (c0.shear, c1.shear),
                (c0.axial, c1.axial),
            ] {
                assert!((x / y - 1.0).abs() < 1e-10, "{x} {y}");
            }
        }
    }

    #[test]
    fn involute_integrand_matches_tians_closed_alpha_form() {
        // Tian's (2004) bending integral written directly in α (root on the base circle), by an
        // independent simple-minded midpoint rule with 200 000 points.
        let mut t = z19();
        t.dedendum_coef = 0.5 * 19.0 * (1.0 - 20f64.to_radians().cos()); // r_f = r_b exactly
        let g = ToothGeometry::new(&t).unwrap();
        let a = g.alpha_at_radius(g.pitch_radius).unwrap();
        let a1 = -a;
        let a2 = g.alpha2;
        let c = compliances_at(&t, &g, a, None, Quadrature::default()).unwrap();
        let n = 200_000;
        let (mut kb, mut ks, mut ka) = (0.0, 0.0, 0.0);
        let e = t.youngs_pa;
        let gm = e / 2.6;
        let l = t.face_width_m;
        for i in 0..n {
            let al = -a1 + (a2 + a1) * (i as f64 + 0.5) / n as f64;
            let d = al.sin() + (a2 - al) * al.cos();
            let w = (a2 + a1) / n as f64;
            let num = 1.0 + a1.cos() * ((a2 - al) * al.sin() - al.cos());
            kb += w * 3.0 * num * num * (a2 - al) * al.cos() / (2.0 * e * l * d.powi(3));
            ks += w * 1.2 * (1.0 + 0.3) * (a2 - al) * al.cos() * a1.cos().powi(2) / (e * l * d);
            ka += w * (a2 - al) * al.cos() * a1.sin().powi(2) / (2.0 * e * l * d);
        }
        assert!((c.bending / kb - 1.0).abs() < 1e-8, "{} {kb}", c.bending);
        assert!((c.shear / ks - 1.0).abs() < 1e-8);
        assert!((c.axial / ka - 1.0).abs() < 1e-8);
        let _ = gm;
    }

    #[test]
    fn stiffness_decreases_towards_the_tip_and_fillet_term_is_large_for_small_z() {
        let mut t = z19();
        t.bore_radius_m = Some(0.01);
        let g = ToothGeometry::new(&t).unwrap();
        let mut last = f64::INFINITY;
        for i in 0..=10 {
            let r = g.base_radius + (g.tip_radius - g.base_radius) * (0.05 + 0.095 * i as f64);
            let c = tooth_compliances(&t, r).unwrap();
            assert!(c.stiffness() < last);
            last = c.stiffness();
        }
        let c = tooth_compliances(&t, g.pitch_radius).unwrap();
        let share = c.fillet_foundation / c.total();
        // The issue expects "about half" for small tooth counts; Sainsot et al. (2004, Fig. 6)
        // show the body term as a large fraction of the tooth deflection. Bracket loosely.
        assert!(share > 0.2 && share < 0.7, "fillet share {share}");
    }

    #[test]
    fn load_angle_and_radius_entries_agree() {
        let t = z19();
        let g = ToothGeometry::new(&t).unwrap();
        let a = g.alpha_at_radius(g.pitch_radius).unwrap();
        let c1 = tooth_compliances(&t, g.pitch_radius).unwrap();
        let c2 = tooth_compliances_at_load_angle(&t, -a).unwrap();
        assert!((c1.total() / c2.total() - 1.0).abs() < 1e-12);
        assert!(tooth_compliances(&t, g.tip_radius * 1.1).is_err());
    }

    #[test]
    fn high_tooth_count_root_above_base_is_handled() {
        let mut t = SpurToothInput::steel(3.2e-3, 60, 20f64.to_radians(), 0.0);
        t.bore_radius_m = Some(0.03);
        let g = ToothGeometry::new(&t).unwrap();
        assert!(!g.root_below_base);
        let c = tooth_compliances(&t, g.pitch_radius).unwrap();
        assert!(c.total().is_finite() && c.total() > 0.0);
        // Continuity across the switch: 41 vs 42 teeth differ smoothly (< 5 %).
        let k = |z| {
            let t = SpurToothInput::steel(3.2e-3, z, 20f64.to_radians(), 0.0);
            let g = ToothGeometry::new(&t).unwrap();
            tooth_compliances(&t, g.pitch_radius).unwrap().total()
        };
        assert!((k(41) / k(42) - 1.0).abs() < 0.05);
    }
}
