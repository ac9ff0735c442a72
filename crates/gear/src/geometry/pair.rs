//! A gear pair at an operating centre distance: profile shift, tip clearance, path of contact
//! and contact ratios.
//!
//! ```text
//!   a = (z1 + z2) m_t / 2                               reference centre distance
//!   inv α_wt = inv α_t + 2 tan α_n (x1 + x2)/(z1 + z2)   zero backlash   (ISO 21771 eq 63)
//!   a_w = a cos α_t / cos α_wt                                           (ISO 21771 eq 60)
//!
//!        T1                A            C          E               T2     line of action
//!        o-----------------|============+==========|----------------o     T1T2 = a_w sin α_wt
//!        |<---- ρ_A1 ----->|<--------- g_α ------->|
//!        |<------------- ρ_E1 = √(r_a1² − r_b1²) ->|
//!                          |<---------------- ρ_A2 = √(r_a2² − r_b2²) ->|
//!
//!   g_α = ρ_E1 + ρ_A2 − T1T2,  ε_α = g_α / p_bt,  ε_β = b sin β / (π m_n),  ε_γ = ε_α + ε_β
//!   start of active profile: r_SAP1 = √(r_b1² + ρ_A1²),  r_SAP2 = √(r_b2² + (T1T2 − ρ_E1)²)
//! ```
//! (ISO 21771 §5.4, Niemann/Winter Bd. II §21.2.)
//!
//! The split of x1 + x2 between pinion and wheel is an input ([`ShiftSplit`]). The rig uses
//! [`ShiftSplit::BalancedSliding`]: the specific sliding at the two roots (points A and E) is made
//! equal, the classic criterion behind the DIN 3992 recommendations (Niemann/Winter Bd. II
//! §21.4). For the rig's ratios (u = 1.06) it lands close to an equal split.
//!
//! Tip clearance: `c = a_w − r_a,i − r_f,j` must be at least `c* m_n` (ISO 21771 eq 72,
//! c* = 0.25 for ISO 53 A); with positive shift the nominal tips violate it, and the tip of gear
//! i is reduced to `a_w − r_f,j − c* m_n` (tip shortening, reported in [`GearPair::tip_reduction`]).

use super::error::{finite, positive, GeometryError, Result};
use super::gear::{Gear, GearSpec};
use super::involute::{inv, inv_inverse};
use super::profile::ToothProfile;
use super::rack::BasicRack;
use std::f64::consts::PI;

/// How the profile-shift sum is split between pinion (gear 1) and wheel (gear 2).
#[derive(Clone, Copy, Debug, PartialEq, serde::Deserialize, serde::Serialize)]
#[serde(rename_all = "snake_case", tag = "rule", content = "x1")]
pub enum ShiftSplit {
    /// x1 = x2 = (x1 + x2)/2.
    Equal,
    /// The pinion's x1 is given, x2 = sum − x1.
    Pinion(f64),
    /// Equal specific sliding at the pinion's and the wheel's start of active profile.
    BalancedSliding,
}

/// The data of a pair to design: both gears share module, pressure angle, |β| and rack.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PairSpec {
    /// z1 (pinion), z2 (wheel).
    pub teeth: [u32; 2],
    /// Normal module (m).
    pub normal_module: f64,
    /// Normal pressure angle (rad).
    pub normal_pressure_angle: f64,
    /// Helix angle of the pinion (rad); the wheel has the opposite hand.
    pub helix_angle: f64,
    /// Basic rack of both gears.
    pub rack: BasicRack,
    /// Operating centre distance a_w (m).
    pub centre_distance: f64,
    /// Common face width b (m).
    pub face_width: f64,
    /// Split rule of x1 + x2.
    pub split: ShiftSplit,
    /// Minimum tip clearance coefficient c* (clearance ≥ c*·m_n).
    pub min_tip_clearance: f64,
}

/// The path of contact along the line of action (distances from T1, the pinion's tangent point).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PathOfContact {
    /// T1T2 = a_w sin α_wt.
    pub line_of_action: f64,
    /// T1A: start of contact (pinion root, wheel tip).
    pub start: f64,
    /// T1E: end of contact (pinion tip, wheel root).
    pub end: f64,
    /// g_α = T1E − T1A.
    pub length: f64,
    /// Start of active profile (SAP) radius of pinion and wheel.
    pub sap_radius: [f64; 2],
    /// End of active profile (the tip radius) of pinion and wheel.
    pub eap_radius: [f64; 2],
}

/// A designed or checked pair.
#[derive(Clone, Debug)]
pub struct GearPair {
    /// Pinion and wheel (tips after the clearance rule).
    pub gears: [Gear; 2],
    /// Reference centre distance a (m).
    pub reference_centre_distance: f64,
    /// Operating centre distance a_w (m).
    pub centre_distance: f64,
    /// Operating transverse pressure angle α_wt (rad).
    pub alpha_wt: f64,
    /// x1 + x2.
    pub shift_sum: f64,
    /// Tip radius reduction of each gear by the clearance rule (m, ≥ 0).
    pub tip_reduction: [f64; 2],
    /// Tip clearance of each gear's tip against the mate's root (m).
    pub tip_clearance: [f64; 2],
    /// Form circle radius of each gear (where its involute starts).
    pub form_radius: [f64; 2],
    /// The path of contact.
    pub path: PathOfContact,
    /// Transverse base pitch p_bt (m).
    pub base_pitch: f64,
    /// Face width (m).
    pub face_width: f64,
    /// Transverse contact ratio ε_α.
    pub eps_alpha: f64,
    /// Overlap ratio ε_β.
    pub eps_beta: f64,
    /// Total contact ratio ε_γ.
    pub eps_gamma: f64,
    /// Specific sliding of the pinion at A and of the wheel at E (negative at the roots).
    pub root_specific_sliding: [f64; 2],
}

/// `x1 + x2` that makes a backlash-free pair run at centre distance `a_w`:
/// `cos α_wt = a cos α_t / a_w`, `x1 + x2 = (z1 + z2)(inv α_wt − inv α_t)/(2 tan α_n)`.
pub fn shift_sum_for_centre_distance(
    teeth: [u32; 2],
    m_n: f64,
    alpha_n: f64,
    beta: f64,
    a_w: f64,
) -> Result<f64> {
    positive("centre_distance", a_w)?;
    let (a, alpha_t) = reference_centre_distance(teeth, m_n, alpha_n, beta)?;
    let c = a * alpha_t.cos() / a_w;
    if c >= 1.0 {
        return Err(GeometryError::input(
            "centre_distance",
            a_w,
            format!("must exceed a·cos α_t = {:e} m", a * alpha_t.cos()),
        ));
    }
    let alpha_wt = c.acos();
    let zs = (teeth[0] + teeth[1]) as f64;
    Ok(zs * (inv(alpha_wt) - inv(alpha_t)) / (2.0 * alpha_n.tan()))
}

/// The operating transverse pressure angle and centre distance of a backlash-free pair with
/// shift sum `x_sum`: `α_wt = inv⁻¹(inv α_t + 2 tan α_n x_sum/(z1+z2))` (Newton on the
/// involute function, [`inv_inverse`]), `a_w = a cos α_t / cos α_wt`.
pub fn centre_distance_for_shift_sum(
    teeth: [u32; 2],
    m_n: f64,
    alpha_n: f64,
    beta: f64,
    x_sum: f64,
) -> Result<(f64, f64)> {
    finite("shift_sum", x_sum)?;
    let (a, alpha_t) = reference_centre_distance(teeth, m_n, alpha_n, beta)?;
    let zs = (teeth[0] + teeth[1]) as f64;
    let alpha_wt = inv_inverse(inv(alpha_t) + 2.0 * alpha_n.tan() * x_sum / zs)?;
    Ok((alpha_wt, a * alpha_t.cos() / alpha_wt.cos()))
}

fn reference_centre_distance(
    teeth: [u32; 2],
    m_n: f64,
    alpha_n: f64,
    beta: f64,
) -> Result<(f64, f64)> {
    positive("normal_module", m_n)?;
    positive("normal_pressure_angle", alpha_n)?;
    finite("helix_angle", beta)?;
    let m_t = m_n / beta.cos();
    let alpha_t = (alpha_n.tan() / beta.cos()).atan();
    Ok((0.5 * (teeth[0] + teeth[1]) as f64 * m_t, alpha_t))
}

impl GearPair {
    /// Designs the pair: shift sum from the centre distance, split by `spec.split`, tips by the
    /// clearance rule, then checks the path of contact (no interference: SAP ≥ form circle).
    pub fn design(spec: &PairSpec) -> Result<GearPair> {
        positive("face_width", spec.face_width)?;
        finite("min_tip_clearance", spec.min_tip_clearance)?;
        let x_sum = shift_sum_for_centre_distance(
            spec.teeth,
            spec.normal_module,
            spec.normal_pressure_angle,
            spec.helix_angle,
            spec.centre_distance,
        )?;
        let x1 = match spec.split {
            ShiftSplit::Equal => 0.5 * x_sum,
            ShiftSplit::Pinion(x1) => finite("split.x1", x1)?,
            ShiftSplit::BalancedSliding => balanced_sliding_x1(spec, x_sum)?,
        };
        let pair = Self::build(spec, [x1, x_sum - x1], true)?;
        Ok(pair)
    }

    /// The pair with given shifts (a_w from the zero-backlash condition must equal
    /// `spec.centre_distance`).
    pub fn with_shifts(spec: &PairSpec, x: [f64; 2]) -> Result<GearPair> {
        Self::build(spec, x, true)
    }

    fn build(spec: &PairSpec, x: [f64; 2], check: bool) -> Result<GearPair> {
        let mk = |i: usize| {
            Gear::new(GearSpec {
                teeth: spec.teeth[i],
                normal_module: spec.normal_module,
                normal_pressure_angle: spec.normal_pressure_angle,
                helix_angle: if i == 0 {
                    spec.helix_angle
                } else {
                    -spec.helix_angle
                },
                profile_shift: x[i],
                rack: spec.rack,
                tip_shortening: 0.0,
            })
        };
        let (g1, g2) = (mk(0)?, mk(1)?);
        let (alpha_wt, a_w) = centre_distance_for_shift_sum(
            spec.teeth,
            spec.normal_module,
            spec.normal_pressure_angle,
            spec.helix_angle,
            x[0] + x[1],
        )?;
        if (a_w - spec.centre_distance).abs() > 1e-9 * spec.centre_distance {
            return Err(GeometryError::input(
                "profile_shift",
                x[0] + x[1],
                format!(
                    "x1 + x2 gives the backlash-free centre distance {a_w:e} m, not {:e} m",
                    spec.centre_distance
                ),
            ));
        }
        // tip clearance rule
        let c_min = spec.min_tip_clearance * spec.normal_module;
        let mut gears = [g1, g2];
        let mut reduction = [0.0; 2];
        let mut clearance = [0.0; 2];
        for i in 0..2 {
            let j = 1 - i;
            let limit = a_w - gears[j].root_radius - c_min;
            let nominal = gears[i].tip_radius;
            if nominal > limit + 1e-15 {
                gears[i] = gears[i].with_tip_radius(limit)?;
                reduction[i] = nominal - limit;
            }
            clearance[i] = a_w - gears[i].tip_radius - gears[j].root_radius;
        }
        let [g1, g2] = gears;
        let t1t2 = a_w * alpha_wt.sin();
        let rho_e1 = (g1.tip_radius.powi(2) - g1.base_radius.powi(2)).sqrt();
        let rho_a2 = (g2.tip_radius.powi(2) - g2.base_radius.powi(2)).sqrt();
        let start = t1t2 - rho_a2;
        let end = rho_e1;
        let length = end - start;
        if start <= 0.0 || end >= t1t2 {
            return Err(GeometryError::Infeasible(format!(
                "interference: the path of contact [{start:e}, {end:e}] m leaves the line of action [0, {t1t2:e}] m"
            )));
        }
        let base_pitch = g1.base_pitch;
        let sap = [
            g1.base_radius.hypot(start),
            g2.base_radius.hypot(t1t2 - end),
        ];
        let mut form = [0.0; 2];
        if check {
            for i in 0..2 {
                form[i] = ToothProfile::generate(&gears[i], 1e-3 * spec.normal_module)?.form_radius;
                if sap[i] < form[i] - 1e-12 {
                    return Err(GeometryError::Infeasible(format!(
                        "interference: the start of active profile of gear {} (z = {}) at r = {:e} m is below its form circle r_F = {:e} m",
                        i + 1,
                        spec.teeth[i],
                        sap[i],
                        form[i]
                    )));
                }
            }
        }
        let u = g2.z() / g1.z();
        let zeta1_a = 1.0 - (t1t2 - start) / (u * start);
        let zeta2_e = 1.0 - u * end / (t1t2 - end);
        let eps_alpha = length / base_pitch;
        let eps_beta = spec.face_width * spec.helix_angle.abs().sin() / (PI * spec.normal_module);
        Ok(GearPair {
            gears,
            reference_centre_distance: a_w * alpha_wt.cos() / g1.alpha_t.cos(),
            centre_distance: a_w,
            alpha_wt,
            shift_sum: x[0] + x[1],
            tip_reduction: reduction,
            tip_clearance: clearance,
            form_radius: form,
            path: PathOfContact {
                line_of_action: t1t2,
                start,
                end,
                length,
                sap_radius: sap,
                eap_radius: [g1.tip_radius, g2.tip_radius],
            },
            base_pitch,
            face_width: spec.face_width,
            eps_alpha,
            eps_beta,
            eps_gamma: eps_alpha + eps_beta,
            root_specific_sliding: [zeta1_a, zeta2_e],
        })
    }

    /// Radii on pinion and wheel of the contact point at distance `l` from T1 on the line of
    /// action.
    pub fn contact_radii(&self, l: f64) -> [f64; 2] {
        [
            self.gears[0].base_radius.hypot(l),
            self.gears[1]
                .base_radius
                .hypot(self.path.line_of_action - l),
        ]
    }

    /// Roll angles on pinion and wheel of the contact point at distance `l` from T1.
    pub fn contact_rolls(&self, l: f64) -> [f64; 2] {
        [
            l / self.gears[0].base_radius,
            (self.path.line_of_action - l) / self.gears[1].base_radius,
        ]
    }
}

/// Bisection on x1 for ζ1(A) = ζ2(E) at fixed x1 + x2.
fn balanced_sliding_x1(spec: &PairSpec, x_sum: f64) -> Result<f64> {
    let f = |x1: f64| -> Result<f64> {
        let p = GearPair::build(spec, [x1, x_sum - x1], false)?;
        Ok(p.root_specific_sliding[0] - p.root_specific_sliding[1])
    };
    let mid = 0.5 * x_sum;
    let mut half = 0.5;
    let (mut a, mut b);
    loop {
        a = mid - half;
        b = mid + half;
        if let (Ok(fa), Ok(fb)) = (f(a), f(b)) {
            if fa * fb <= 0.0 {
                break;
            }
        }
        half *= 0.5;
        if half < 1e-3 {
            return Err(GeometryError::Infeasible(format!(
                "balanced specific sliding: no split of x1 + x2 = {x_sum} found near x1 = {mid}"
            )));
        }
    }
    let fa = f(a)?;
    for _ in 0..100 {
        let m = 0.5 * (a + b);
        let fm = f(m)?;
        if fa * fm <= 0.0 {
            b = m;
        } else {
            a = m;
        }
        if b - a < 1e-13 {
            break;
        }
    }
    Ok(0.5 * (a + b))
}

#[cfg(test)]
#[path = "pair_tests.rs"]
mod tests;
