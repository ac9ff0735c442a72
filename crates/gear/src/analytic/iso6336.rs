//! ISO 6336-1 Method B tooth stiffness: single stiffness c′ and mesh stiffness c_γα, c_γβ.
//!
//! ISO 6336-1:2019 §9 (same formulas in ISO 6336-1:2006 §9 and DIN 3990-1):
//! - virtual numbers of teeth z_n = z / (cos² β_b cos β);
//! - q′ = C1 + C2/z_n1 + C3/z_n2 + C4 x1 + C5 x1/z_n1 + C6 x2 + C7 x2/z_n2 + C8 x1² + C9 x2²
//!   (mm·µm/N) with C1..C9 = 0.04723, 0.15551, 0.25791, −0.00635, −0.11654, −0.00193, −0.24188,
//!   0.00529, 0.00182 (ISO 6336-1 Table 9); c′_th = 1/q′;
//! - c′ = c′_th C_M C_R C_B cos β, with C_M = 0.8, the gear blank factor
//!   C_R = 1 + ln(b_s/b) / (5 e^{s_R/(5 m_n)}) (1 for solid blanks; b_s/b clamped to [0.2, 1.2],
//!   s_R/m_n to ≥ 1 as the standard prescribes), and the basic rack factor
//!   C_B = [1 + 0.5(1.2 − h_fP/m_n)] [1 − 0.02(20° − α_Pn)], averaged over pinion and wheel when
//!   their racks differ;
//! - below F_t K_A / b = 100 N/mm, c′ is multiplied by ((F_t K_A / b)/100)^0.25;
//! - c_γα = c′ (0.75 ε_α + 0.25) (the standard states it for ε_α ≥ 1.2; it allows up to 10 %
//!   less below) and c_γβ = 0.85 c_γα.
//!
//! Units: ISO's N/(mm·µm) in [`IsoStiffness`] (so that its printed values can be compared);
//! [`IsoStiffness::mesh_stiffness_n_per_m`] converts to N/m. Method B as written is for
//! steel/steel pairs; it is reproduced against the worked example of ISO/TR 6336-30 in the tests.

use super::involute::inv;
use super::{require_finite, require_positive, AnalyticError, Result};

/// C1..C9 of ISO 6336-1 Table 9 (q′ polynomial).
pub const Q_PRIME_C: [f64; 9] = [
    0.04723, 0.15551, 0.25791, -0.00635, -0.11654, -0.00193, -0.24188, 0.00529, 0.00182,
];

/// Gear blank for C_R.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum GearBlank {
    /// Solid disc: C_R = 1.
    Solid,
    /// Rim and web: rim thickness s_R and web thickness b_s.
    Webbed {
        /// s_R / m_n
        rim_over_module: f64,
        /// b_s / b
        web_over_face: f64,
    },
}

/// Input of Method B. Lengths in mm (as in the standard), angles in radians.
#[derive(Debug, Clone, PartialEq)]
pub struct IsoInput {
    /// Normal module m_n.
    pub normal_module_mm: f64,
    /// Teeth of pinion and wheel (external gears).
    pub teeth: (u32, u32),
    /// Reference helix angle β.
    pub helix_angle_rad: f64,
    /// Normal pressure angle α_n.
    pub normal_pressure_angle_rad: f64,
    /// Profile shift coefficients x1, x2.
    pub profile_shift: (f64, f64),
    /// Operating centre distance a_w.
    pub center_distance_mm: f64,
    /// Face width b.
    pub face_width_mm: f64,
    /// Tip diameters; `None`: d + 2 m_n (1 + x) (no tip shortening).
    pub tip_diameters_mm: Option<(f64, f64)>,
    /// Dedendum of the basic rack h_fP / m_n for pinion and wheel.
    pub rack_dedendum_over_module: (f64, f64),
    /// Pressure angle of the basic rack α_Pn (normally α_n).
    pub rack_pressure_angle_rad: f64,
    /// Gear blank (C_R).
    pub blank: GearBlank,
    /// Line load F_t K_A / b in N/mm; `None` means ≥ 100 N/mm (no low-load reduction).
    pub line_load_n_per_mm: Option<f64>,
}

/// Result of Method B (N/(mm·µm) unless stated).
#[derive(Debug, Clone, PartialEq)]
pub struct IsoStiffness {
    /// Virtual numbers of teeth.
    pub z_n: (f64, f64),
    /// q′ in mm·µm/N.
    pub q_prime: f64,
    /// c′_th = 1/q′.
    pub c_th_prime: f64,
    /// C_M
    pub c_m: f64,
    /// C_R
    pub c_r: f64,
    /// C_B
    pub c_b: f64,
    /// ((F_t K_A/b)/100)^0.25, or 1.
    pub low_load_factor: f64,
    /// Single stiffness c′.
    pub c_prime: f64,
    /// Transverse contact ratio ε_α (from the tip diameters).
    pub epsilon_alpha: f64,
    /// Mesh stiffness c_γα.
    pub c_gamma_alpha: f64,
    /// Mesh stiffness c_γβ.
    pub c_gamma_beta: f64,
    /// Where the input is outside the standard's stated range (not an error).
    pub notes: Vec<String>,
}

impl IsoStiffness {
    /// c_γα · b in N/m (1 N/(mm·µm) · 1 mm = 10⁶ N/m).
    pub fn mesh_stiffness_n_per_m(&self, face_width_mm: f64) -> f64 {
        self.c_gamma_alpha * face_width_mm * 1e6
    }
}

/// Transverse geometry of a pair at its operating centre distance (mm, rad).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PairGeometry {
    /// Transverse pressure angle α_t.
    pub alpha_t: f64,
    /// Base helix angle β_b.
    pub beta_b: f64,
    /// Operating transverse pressure angle α_wt.
    pub alpha_wt: f64,
    /// Reference diameters.
    pub d: (f64, f64),
    /// Base diameters.
    pub d_b: (f64, f64),
}

/// α_t = atan(tan α_n / cos β), β_b = atan(tan β cos α_t), cos α_wt = a cos α_t / a_w
/// (ISO 21771:2007 §4 and §5).
pub fn pair_geometry(inp: &IsoInput) -> Result<PairGeometry> {
    let (z1, z2) = (f64::from(inp.teeth.0), f64::from(inp.teeth.1));
    let mt = inp.normal_module_mm / inp.helix_angle_rad.cos();
    let alpha_t = (inp.normal_pressure_angle_rad.tan() / inp.helix_angle_rad.cos()).atan();
    let beta_b = (inp.helix_angle_rad.tan() * alpha_t.cos()).atan();
    let d = (z1 * mt, z2 * mt);
    let a = 0.5 * (d.0 + d.1);
    let c = a * alpha_t.cos() / inp.center_distance_mm;
    if !(c > 0.0 && c < 1.0) {
        return Err(AnalyticError(format!(
            "centre distance {} mm is not feasible (a cos α_t / a_w = {c})",
            inp.center_distance_mm
        )));
    }
    Ok(PairGeometry {
        alpha_t,
        beta_b,
        alpha_wt: c.acos(),
        d,
        d_b: (d.0 * alpha_t.cos(), d.1 * alpha_t.cos()),
    })
}

/// Sum of profile shift coefficients for an operating centre distance:
/// inv α_wt = inv α_t + 2 tan α_n (x1 + x2)/(z1 + z2) (ISO 21771:2007 §5, working transverse
/// pressure angle; also Niemann & Winter, *Maschinenelemente* II).
pub fn profile_shift_sum(inp: &IsoInput) -> Result<f64> {
    let g = pair_geometry(inp)?;
    let zs = f64::from(inp.teeth.0 + inp.teeth.1);
    Ok((inv(g.alpha_wt) - inv(g.alpha_t)) * zs / (2.0 * inp.normal_pressure_angle_rad.tan()))
}

/// Transverse contact ratio ε_α = [½√(d_a1² − d_b1²) + ½√(d_a2² − d_b2²) − a_w sin α_wt] /
/// (π m_t cos α_t) (ISO 21771:2007 eq. for ε_α).
pub fn transverse_contact_ratio(inp: &IsoInput) -> Result<f64> {
    let g = pair_geometry(inp)?;
    let (da1, da2) = tip_diameters(inp, &g);
    if da1 <= g.d_b.0 || da2 <= g.d_b.1 {
        return Err(AnalyticError("tip diameter below base diameter".into()));
    }
    let mt = inp.normal_module_mm / inp.helix_angle_rad.cos();
    let ga = 0.5 * (da1 * da1 - g.d_b.0 * g.d_b.0).sqrt()
        + 0.5 * (da2 * da2 - g.d_b.1 * g.d_b.1).sqrt()
        - inp.center_distance_mm * g.alpha_wt.sin();
    Ok(ga / (std::f64::consts::PI * mt * g.alpha_t.cos()))
}

fn tip_diameters(inp: &IsoInput, g: &PairGeometry) -> (f64, f64) {
    inp.tip_diameters_mm.unwrap_or((
        g.d.0 + 2.0 * inp.normal_module_mm * (1.0 + inp.profile_shift.0),
        g.d.1 + 2.0 * inp.normal_module_mm * (1.0 + inp.profile_shift.1),
    ))
}

/// ISO 6336-1:2019 §9, Method B (see the module documentation for every formula).
pub fn iso6336_method_b(inp: &IsoInput) -> Result<IsoStiffness> {
    require_positive("normal_module_mm", inp.normal_module_mm)?;
    require_positive("face_width_mm", inp.face_width_mm)?;
    require_positive("center_distance_mm", inp.center_distance_mm)?;
    require_finite("x1", inp.profile_shift.0)?;
    require_finite("x2", inp.profile_shift.1)?;
    require_positive("h_fP1/m_n", inp.rack_dedendum_over_module.0)?;
    require_positive("h_fP2/m_n", inp.rack_dedendum_over_module.1)?;
    if inp.teeth.0 < 5 || inp.teeth.1 < 5 {
        return Err(AnalyticError(format!(
            "teeth must be >= 5, got {:?}",
            inp.teeth
        )));
    }
    let beta = inp.helix_angle_rad;
    if !(beta.is_finite() && beta.abs() < 45f64.to_radians()) {
        return Err(AnalyticError(format!(
            "helix angle {beta} rad out of range"
        )));
    }
    let an = inp.normal_pressure_angle_rad;
    if !(an.is_finite() && an > 0.0 && an < 45f64.to_radians()) {
        return Err(AnalyticError(format!(
            "pressure angle {an} rad out of range"
        )));
    }
    let mut notes = Vec::new();
    let g = pair_geometry(inp)?;
    let k = g.beta_b.cos().powi(2) * beta.cos();
    let z_n = (f64::from(inp.teeth.0) / k, f64::from(inp.teeth.1) / k);
    let (x1, x2) = inp.profile_shift;
    if !(-0.5..=2.0).contains(&(x1 + x2)) {
        notes.push(format!("x1 + x2 = {} outside ISO's -0.5..2.0", x1 + x2));
    }
    let c = Q_PRIME_C;
    let q_prime = c[0]
        + c[1] / z_n.0
        + c[2] / z_n.1
        + c[3] * x1
        + c[4] * x1 / z_n.0
        + c[5] * x2
        + c[6] * x2 / z_n.1
        + c[7] * x1 * x1
        + c[8] * x2 * x2;
    if q_prime <= 0.0 {
        return Err(AnalyticError(format!("q' = {q_prime} is not positive")));
    }
    let c_th_prime = 1.0 / q_prime;
    let c_m = 0.8;
    let c_r = match inp.blank {
        GearBlank::Solid => 1.0,
        GearBlank::Webbed {
            rim_over_module,
            web_over_face,
        } => {
            require_positive("b_s/b", web_over_face)?;
            require_finite("s_R/m_n", rim_over_module)?;
            let bs = web_over_face.clamp(0.2, 1.2);
            let sr = rim_over_module.max(1.0);
            1.0 + bs.ln() / (5.0 * (sr / 5.0).exp())
        }
    };
    let c_b_one = |hfp: f64| {
        (1.0 + 0.5 * (1.2 - hfp)) * (1.0 - 0.02 * (20.0 - inp.rack_pressure_angle_rad.to_degrees()))
    };
    let c_b =
        0.5 * (c_b_one(inp.rack_dedendum_over_module.0) + c_b_one(inp.rack_dedendum_over_module.1));
    let low_load_factor = match inp.line_load_n_per_mm {
        Some(w) => {
            require_positive("line load", w)?;
            if w < 100.0 {
                (w / 100.0).powf(0.25)
            } else {
                1.0
            }
        }
        None => 1.0,
    };
    let c_prime = c_th_prime * c_m * c_r * c_b * beta.cos() * low_load_factor;
    let epsilon_alpha = transverse_contact_ratio(inp)?;
    if epsilon_alpha < 1.2 {
        notes.push(format!(
            "eps_alpha = {epsilon_alpha:.4} < 1.2: ISO allows c_gamma_alpha up to 10 % lower"
        ));
    }
    let c_gamma_alpha = c_prime * (0.75 * epsilon_alpha + 0.25);
    Ok(IsoStiffness {
        z_n,
        q_prime,
        c_th_prime,
        c_m,
        c_r,
        c_b,
        low_load_factor,
        c_prime,
        epsilon_alpha,
        c_gamma_alpha,
        c_gamma_beta: 0.85 * c_gamma_alpha,
        notes,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ISO/TR 6336-30 worked example (m_n 8, z 17/103, β 15.8°, x 0.145/0, a_w 500, b 100,
    /// h_fP = 1.4 m_n, solid blanks, α_n = 20°, F_t = 127 352 N, so F_t/b ≫ 100 N/mm).
    fn tr_example(tips: Option<(f64, f64)>) -> IsoInput {
        IsoInput {
            normal_module_mm: 8.0,
            teeth: (17, 103),
            helix_angle_rad: 15.8f64.to_radians(),
            normal_pressure_angle_rad: 20f64.to_radians(),
            profile_shift: (0.145, 0.0),
            center_distance_mm: 500.0,
            face_width_mm: 100.0,
            tip_diameters_mm: tips,
            rack_dedendum_over_module: (1.4, 1.4),
            rack_pressure_angle_rad: 20f64.to_radians(),
            blank: GearBlank::Solid,
            line_load_n_per_mm: Some(127_352.0 / 100.0),
        }
    }

    #[test]
    fn reproduces_iso_tr_6336_30_example() {
        // Printed: c'_th = 17.85584, c' = 12.37047, c_γα = 17.46485, c_γβ = 14.84512 N/(mm·µm);
        // z_n = 18.905 / 114.543. The tip diameters are those of the example rounded to 0.01 mm
        // (d_a1 = 159.66, d_a2 = 872.35 mm; d + 2 m_n (1 + x) = 159.6601 / 872.3548 mm): with the
        // unrounded values ε_α is 1.54934 instead of 1.54909 and c_γα = 17.4672 (1.3e-4 high),
        // which locates the only difference in the tip diameters.
        let r = iso6336_method_b(&tr_example(Some((159.66, 872.35)))).unwrap();
        let close = |a: f64, b: f64, digits: f64| (a - b).abs() <= 0.5 * 10f64.powf(-digits);
        assert!(
            close(r.z_n.0, 18.905, 3.0) && close(r.z_n.1, 114.543, 3.0),
            "{:?}",
            r.z_n
        );
        assert!(close(r.c_th_prime, 17.85584, 5.0), "{}", r.c_th_prime);
        assert!(close(r.c_prime, 12.37047, 5.0), "{}", r.c_prime);
        assert!(close(r.c_gamma_alpha, 17.46485, 5.0), "{}", r.c_gamma_alpha);
        assert!(close(r.c_gamma_beta, 14.84512, 5.0), "{}", r.c_gamma_beta);
        assert_eq!((r.c_m, r.c_r), (0.8, 1.0));
        assert!((r.c_b - 0.9).abs() < 1e-15);
        assert!(r.notes.is_empty());
        let unrounded = iso6336_method_b(&tr_example(None)).unwrap();
        assert!((unrounded.epsilon_alpha - 1.54934).abs() < 1e-5);
        assert!((unrounded.c_gamma_alpha / r.c_gamma_alpha - 1.0 - 1.3e-4).abs() < 2e-5);
    }

    #[test]
    fn shift_sum_from_centre_distance() {
        // The example: a = 498.847 mm, a_w = 500 mm ⇒ x1 + x2 = 0.1452 (printed x sum 0.145).
        let s = profile_shift_sum(&tr_example(None)).unwrap();
        assert!((s - 0.145).abs() < 5e-4, "{s}");
    }

    #[test]
    fn factors_behave_as_written() {
        let mut inp = tr_example(None);
        inp.line_load_n_per_mm = Some(1.0);
        let r = iso6336_method_b(&inp).unwrap();
        assert!((r.low_load_factor - 0.01f64.powf(0.25)).abs() < 1e-15);
        inp.blank = GearBlank::Webbed {
            rim_over_module: 3.0,
            web_over_face: 0.5,
        };
        let r = iso6336_method_b(&inp).unwrap();
        assert!((r.c_r - (1.0 + 0.5f64.ln() / (5.0 * 0.6f64.exp()))).abs() < 1e-15);
        inp.rack_dedendum_over_module = (1.25, 1.25);
        inp.rack_pressure_angle_rad = 20f64.to_radians();
        let r = iso6336_method_b(&inp).unwrap();
        assert!((r.c_b - 0.975).abs() < 1e-12);
        inp.center_distance_mm = 100.0;
        assert!(iso6336_method_b(&inp).is_err());
    }
}
