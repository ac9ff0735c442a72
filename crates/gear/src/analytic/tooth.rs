//! Spur tooth input and the derived geometry the potential-energy method needs.
//!
//! The tooth is the cantilever of Yang & Lin (1987) and Tian (2004): its flank is the involute of
//! the base circle, its centre line the y axis, the gear centre the origin. A point on the
//! involute is labelled by the angle α between the tooth centre line and the radius to the point
//! where its generating line touches the base circle (Tian 2004, Fig. 3.2; Chen & Shao 2011,
//! Fig. 2):
//!
//! - half thickness  h(α) = r_b [sin α + (α₂ − α) cos α]
//! - height          y(α) = r_b [cos α − (α₂ − α) sin α],  dy/dα = −r_b (α₂ − α) cos α
//! - α₂ = π/(2z) + 2x tan α₀ / z + inv α₀, the half angle of the tooth on the base circle
//!   (ISO 21771:2007 eq. for the reference tooth thickness s = m(π/2 + 2x tan α₀), carried to the
//!   base circle with inv α₀).
//!
//! The generating line is the line of action, so a load at parameter α = −α₁ acts at the angle α₁
//! to the perpendicular of the centre line: α₁ is the *load angle* of Tian's formulas, and
//! α₁ = tan α_r − α₂ where α_r = arccos(r_b / r) is the pressure angle at the load radius r.
//!
//! Below the base circle the involute does not exist. When the root circle is below the base
//! circle (z < 42 for x = 0, h_f* = 1.25, α₀ = 20°) the flank between root and base circle is taken
//! as a straight line parallel to the centre line at the base half thickness h_b = r_b sin α₂
//! (Chen & Shao 2011, §2.1 and Fig. 2; the same approximation as Wan et al. 2014); when it is
//! above (z > 42), the cantilever starts at the involute point on the root circle. The true
//! trochoidal fillet is not modelled: that is the FE side's job.

use super::involute::inv;
use super::{require_finite, require_positive, AnalyticError, Result};

/// Which modulus the beam terms use (bending, axial, fillet foundation). Shear always uses
/// G = E / (2(1 + ν)).
///
/// A face width small against the tooth height is in plane stress (use E); a face width large
/// against it is in plane strain (use E / (1 − ν²)). Cornell (1981, *J. Mech. Des.* 103, 447–459)
/// and Chaari et al. (2009, *Eur. J. Mech. A* 28, 461–468) use this "narrow / wide" rule; the
/// project's 20 mm face width is about 1.8 tooth heights for stage 2 (m = 5) and 3.6 for stage 1
/// (m_n = 2.5): neither limit, so both values are reported and the FE side states which its 2-D
/// model is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Modulus {
    /// E: narrow face (plane stress).
    PlaneStress,
    /// E / (1 − ν²): wide face (plane strain).
    PlaneStrain,
}

/// One spur tooth (or one transverse section of a helical tooth). Lengths in metres, angles in
/// radians, moduli in pascals.
#[derive(Debug, Clone, PartialEq)]
pub struct SpurToothInput {
    /// Module m (transverse module for a transverse section of a helical gear).
    pub module_m: f64,
    /// Number of teeth z.
    pub teeth: u32,
    /// Pressure angle α₀ of the basic rack (transverse α_t for a helical section).
    pub pressure_angle_rad: f64,
    /// Profile shift coefficient x (the shift is x·m).
    pub profile_shift: f64,
    /// Addendum coefficient h_a* (tip radius m(z/2 + h_a* + x) unless `tip_radius_m` is given).
    pub addendum_coef: f64,
    /// Dedendum coefficient h_f* (root radius m(z/2 − h_f* + x)).
    pub dedendum_coef: f64,
    /// Face width b.
    pub face_width_m: f64,
    /// Young's modulus E.
    pub youngs_pa: f64,
    /// Poisson's ratio ν.
    pub poisson: f64,
    /// Radius of the bore (r_int of Sainsot et al. 2004). `None`: the gear body is rigid and the
    /// fillet-foundation compliance is reported as 0 — about half the tooth compliance is then
    /// missing for small tooth counts, so give a bore whenever the comparison is with FE.
    pub bore_radius_m: Option<f64>,
    /// Tip radius, when it differs from m(z/2 + h_a* + x) (tip shortening).
    pub tip_radius_m: Option<f64>,
    /// Plane stress or plane strain for the beam terms.
    pub modulus: Modulus,
}

impl SpurToothInput {
    /// Gear `gear` (0 pinion, 1 wheel) of a spur stage of the gear file, as its FE models
    /// have it: module, teeth, pressure angle, the derived profile shift and tip radius, the
    /// rack, face width, bore and the `[fe]` material, with the `modulus` asked for.
    pub fn of_gear_file(
        p: &crate::geometry::config::GearFile,
        stage: &str,
        gear: usize,
        modulus: Modulus,
    ) -> Result<Self> {
        let err = |e: String| AnalyticError(format!("stage `{stage}`: {e}"));
        let st = p.stage(stage).map_err(|e| err(e.to_string()))?;
        if st.helix_angle_deg != 0.0 {
            return Err(err(format!(
                "helical (β = {}°): take the transverse section (analytic::mesh::transverse_section)",
                st.helix_angle_deg
            )));
        }
        let pair = p.pair(st).map_err(|e| err(e.to_string()))?;
        let g = pair
            .gears
            .get(gear)
            .ok_or_else(|| err(format!("gear {gear}: a stage has gears 0 and 1")))?;
        let fe =
            p.fe.as_ref()
                .ok_or_else(|| err("the gear file has no [fe] table (material)".into()))?;
        Ok(Self {
            module_m: st.normal_module_m,
            teeth: st.teeth[gear],
            pressure_angle_rad: st.normal_pressure_angle_deg.to_radians(),
            profile_shift: g.spec.profile_shift,
            addendum_coef: p.rack.addendum,
            dedendum_coef: p.rack.dedendum,
            face_width_m: st.face_width_m,
            youngs_pa: fe.youngs_modulus,
            poisson: fe.poisson_ratio,
            bore_radius_m: Some(st.bore_radius_m[gear]),
            tip_radius_m: Some(g.tip_radius),
            modulus,
        })
    }

    /// A standard steel tooth (h_a* = 1, h_f* = 1.25, E = 200 GPa, ν = 0.3, plane stress, no bore).
    pub fn steel(module_m: f64, teeth: u32, pressure_angle_rad: f64, profile_shift: f64) -> Self {
        Self {
            module_m,
            teeth,
            pressure_angle_rad,
            profile_shift,
            addendum_coef: 1.0,
            dedendum_coef: 1.25,
            face_width_m: 0.02,
            youngs_pa: 200e9,
            poisson: 0.3,
            bore_radius_m: None,
            tip_radius_m: None,
            modulus: Modulus::PlaneStress,
        }
    }
}

/// Geometry derived from a [`SpurToothInput`], validated.
#[derive(Debug, Clone, PartialEq)]
pub struct ToothGeometry {
    /// Reference (pitch) radius m z / 2.
    pub pitch_radius: f64,
    /// Base radius r_b.
    pub base_radius: f64,
    /// Tip radius r_a.
    pub tip_radius: f64,
    /// Root radius r_f.
    pub root_radius: f64,
    /// α₂, half angle of the tooth on the base circle.
    pub alpha2: f64,
    /// Height y where the cantilever starts (the root section).
    pub root_y: f64,
    /// Half thickness of the root section.
    pub root_half_thickness: f64,
    /// Half angle θ_f subtended by the root section at the gear centre (Sainsot et al. 2004).
    pub root_half_angle: f64,
    /// Whether the root circle is below the base circle (straight segment below the involute).
    pub root_below_base: bool,
    /// Involute parameter α at the lower end of the involute part (α₂ at the base circle, or the
    /// root circle point when the root is above the base circle).
    pub alpha_root: f64,
    /// Modulus used by the beam terms (E or E/(1−ν²)).
    pub e_beam: f64,
    /// Shear modulus G = E / (2(1 + ν)).
    pub shear_modulus: f64,
}

impl ToothGeometry {
    /// Validates the input and derives the geometry.
    pub fn new(t: &SpurToothInput) -> Result<Self> {
        require_positive("module_m", t.module_m)?;
        require_positive("face_width_m", t.face_width_m)?;
        require_positive("youngs_pa", t.youngs_pa)?;
        require_finite("profile_shift", t.profile_shift)?;
        require_positive("addendum_coef", t.addendum_coef)?;
        require_positive("dedendum_coef", t.dedendum_coef)?;
        if t.teeth < 5 {
            return Err(AnalyticError(format!(
                "teeth must be >= 5, got {}",
                t.teeth
            )));
        }
        let a0 = t.pressure_angle_rad;
        if !(a0.is_finite() && a0 > 0.0 && a0 < std::f64::consts::FRAC_PI_4) {
            return Err(AnalyticError(format!(
                "pressure angle must be in (0, 45°), got {a0} rad"
            )));
        }
        if !(t.poisson.is_finite() && t.poisson > -1.0 && t.poisson < 0.5) {
            return Err(AnalyticError(format!(
                "poisson must be in (-1, 0.5), got {}",
                t.poisson
            )));
        }
        let z = f64::from(t.teeth);
        let m = t.module_m;
        let x = t.profile_shift;
        let pitch_radius = m * z / 2.0;
        let base_radius = pitch_radius * a0.cos();
        let tip_radius = match t.tip_radius_m {
            Some(r) => {
                require_positive("tip_radius_m", r)?;
                r
            }
            None => m * (z / 2.0 + t.addendum_coef + x),
        };
        let root_radius = m * (z / 2.0 - t.dedendum_coef + x);
        require_positive("root radius m(z/2 - h_f* + x)", root_radius)?;
        if tip_radius <= base_radius.max(root_radius) {
            return Err(AnalyticError(format!(
                "tip radius {tip_radius} m must exceed base {base_radius} m and root {root_radius} m"
            )));
        }
        let alpha2 = std::f64::consts::PI / (2.0 * z) + 2.0 * x * a0.tan() / z + inv(a0);
        let root_below_base = root_radius < base_radius;
        let (root_y, root_half_thickness, alpha_root) = if root_below_base {
            let hb = base_radius * alpha2.sin();
            if hb >= root_radius {
                return Err(AnalyticError(
                    "base half thickness exceeds the root radius".into(),
                ));
            }
            ((root_radius * root_radius - hb * hb).sqrt(), hb, alpha2)
        } else {
            let roll = ((root_radius / base_radius).powi(2) - 1.0).sqrt();
            let a = alpha2 - roll;
            (
                involute_y(base_radius, alpha2, a),
                involute_h(base_radius, alpha2, a),
                a,
            )
        };
        let root_half_angle = (root_half_thickness / root_radius).asin();
        let g = Self {
            pitch_radius,
            base_radius,
            tip_radius,
            root_radius,
            alpha2,
            root_y,
            root_half_thickness,
            root_half_angle,
            root_below_base,
            alpha_root,
            e_beam: match t.modulus {
                Modulus::PlaneStress => t.youngs_pa,
                Modulus::PlaneStrain => t.youngs_pa / (1.0 - t.poisson * t.poisson),
            },
            shear_modulus: t.youngs_pa / (2.0 * (1.0 + t.poisson)),
        };
        let tip_alpha = g.alpha_at_radius(tip_radius)?;
        if g.half_thickness(tip_alpha) <= 0.0 {
            return Err(AnalyticError(format!(
                "the tooth is pointed below the tip radius {tip_radius} m"
            )));
        }
        if let Some(rb) = t.bore_radius_m {
            require_positive("bore_radius_m", rb)?;
            if rb >= root_radius {
                return Err(AnalyticError(format!(
                    "bore radius {rb} m must be below the root radius {root_radius} m"
                )));
            }
        }
        Ok(g)
    }

    /// Involute parameter α of the flank point at radius `r` (r_b ≤ r ≤ r_a).
    pub fn alpha_at_radius(&self, r: f64) -> Result<f64> {
        let tol = 1e-12 * self.tip_radius;
        if !(r.is_finite() && r >= self.base_radius - tol && r <= self.tip_radius + tol) {
            return Err(AnalyticError(format!(
                "load radius {r} m is outside the involute [{}, {}] m",
                self.base_radius, self.tip_radius
            )));
        }
        let roll = ((r / self.base_radius).powi(2) - 1.0).max(0.0).sqrt();
        Ok(self.alpha2 - roll)
    }

    /// Half thickness h(α) on the involute.
    pub fn half_thickness(&self, alpha: f64) -> f64 {
        involute_h(self.base_radius, self.alpha2, alpha)
    }

    /// Height y(α) on the involute.
    pub fn height(&self, alpha: f64) -> f64 {
        involute_y(self.base_radius, self.alpha2, alpha)
    }
}

fn involute_h(rb: f64, alpha2: f64, a: f64) -> f64 {
    rb * (a.sin() + (alpha2 - a) * a.cos())
}

fn involute_y(rb: f64, alpha2: f64, a: f64) -> f64 {
    rb * (a.cos() - (alpha2 - a) * a.sin())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The rig's stage-2 pinion from its gear file; a helical stage and a third gear are errors.
    #[test]
    fn of_gear_file_reads_the_rig_and_refuses_what_it_cannot_give() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../meshes/gears/rig_gears.toml");
        let p = crate::geometry::config::GearFile::load(&path).unwrap();
        let t = SpurToothInput::of_gear_file(&p, "stage2", 0, Modulus::PlaneStrain).unwrap();
        assert_eq!((t.teeth, t.module_m), (17, 0.005));
        assert!(t.profile_shift > 0.0 && t.tip_radius_m.is_some());
        let w = SpurToothInput::of_gear_file(&p, "stage2", 1, Modulus::PlaneStress).unwrap();
        assert_eq!(w.teeth, 18);
        let e = SpurToothInput::of_gear_file(&p, "stage1", 0, Modulus::PlaneStrain).unwrap_err();
        assert!(e.0.contains("helical"), "{e:?}");
        let e = SpurToothInput::of_gear_file(&p, "stage2", 2, Modulus::PlaneStrain).unwrap_err();
        assert!(e.0.contains("gear 2"), "{e:?}");
    }

    #[test]
    fn involute_point_is_on_the_right_radius_and_has_the_textbook_thickness() {
        let t = SpurToothInput::steel(0.005, 17, 20f64.to_radians(), 0.3);
        let g = ToothGeometry::new(&t).unwrap();
        // At the reference radius the tooth thickness is s = m(π/2 + 2x tan α₀) (ISO 21771).
        let a = g.alpha_at_radius(g.pitch_radius).unwrap();
        let (h, y) = (g.half_thickness(a), g.height(a));
        assert!(((h * h + y * y).sqrt() - g.pitch_radius).abs() < 1e-13);
        let s = 0.005 * (std::f64::consts::PI / 2.0 + 0.6 * 20f64.to_radians().tan());
        let half_angle = (h / y).atan();
        assert!((2.0 * g.pitch_radius * half_angle - s).abs() < 1e-12);
    }

    #[test]
    fn root_below_base_switches_near_42_teeth() {
        // r_f = r_b ⇔ z (1 − cos α₀) = 2 h_f*: z = 41.45 for α₀ = 20°, h_f* = 1.25, x = 0.
        let g41 = ToothGeometry::new(&SpurToothInput::steel(1e-3, 41, 20f64.to_radians(), 0.0));
        let g42 = ToothGeometry::new(&SpurToothInput::steel(1e-3, 42, 20f64.to_radians(), 0.0));
        assert!(g41.unwrap().root_below_base);
        assert!(!g42.unwrap().root_below_base);
    }

    #[test]
    fn bad_inputs_are_errors_not_panics() {
        let mut t = SpurToothInput::steel(0.005, 17, 20f64.to_radians(), 0.0);
        t.face_width_m = -1.0;
        assert!(ToothGeometry::new(&t).is_err());
        let mut t = SpurToothInput::steel(0.005, 17, 20f64.to_radians(), 0.0);
        t.bore_radius_m = Some(1.0);
        assert!(ToothGeometry::new(&t).is_err());
        let t = SpurToothInput::steel(0.005, 17, 20f64.to_radians(), 3.0);
        assert!(ToothGeometry::new(&t).is_err(), "pointed tooth");
        let g = ToothGeometry::new(&SpurToothInput::steel(0.005, 17, 0.35, 0.0)).unwrap();
        assert!(g.alpha_at_radius(0.0).is_err());
    }
}
