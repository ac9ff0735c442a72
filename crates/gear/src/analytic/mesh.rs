//! Mesh stiffness over a mesh cycle from the PEM tooth compliances: each pair is the series
//! combination of the two teeth and the contact term, the pairs in contact act in parallel
//! (the analytical counterpart of the FE cycle [`crate::fe::mesh_cycle::mesh_cycle`], which owns
//! the paper's eqs 23–24 and 27–28; Tian 2004 for k_t; Chen & Shao 2011).
//!
//! Spur kinematics (ISO 21771:2007 §5; Litvin & Fuentes 2004 ch. 10): with T₁, T₂ the points of
//! tangency of the line of action on the base circles, a contact point at distance s from T₁
//! loads the pinion at radius √(r_b1² + s²) and the wheel at √(r_b2² + (T₁T₂ − s)²),
//! T₁T₂ = a_w sin α_w, cos α_w = (r_b1 + r_b2)/a_w. Contact runs from s_A = T₁T₂ − √(r_a2² − r_b2²)
//! to s_E = √(r_a1² − r_b1²); neighbouring pairs are one base pitch p_b apart; ε_α = (s_E − s_A)/p_b.
//! Pinion rotation = (distance rolled along the line of action) / r_b1.
//!
//! Helical pairs use the slicing method (e.g. Wan, Cao et al. 2014, *Mech. Syst. Signal
//! Process.*; Feng, Ma et al. 2019): the face width is cut into thin transverse slices, each a
//! spur pair of the transverse section, staggered along the line of action by z tan β_b; slice
//! stiffnesses add. The result is the stiffness along the transverse line of action.

use super::crack::RootCrack;
use super::hertz::hertz_stiffness;
use super::pem::{compliances_at, Compliances, Quadrature};
use super::tooth::{SpurToothInput, ToothGeometry};
use super::{require_positive, AnalyticError, Result};

/// Line of action of a spur pair (or of a transverse section), in metres.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LineOfAction {
    /// Operating (transverse) pressure angle α_w.
    pub operating_pressure_angle: f64,
    /// T₁T₂ = a_w sin α_w.
    pub length_t1t2: f64,
    /// Start of contact s_A (from T₁).
    pub start: f64,
    /// End of contact s_E (from T₁).
    pub end: f64,
    /// Base pitch p_b.
    pub base_pitch: f64,
    /// ε_α
    pub contact_ratio: f64,
    /// Base radii.
    pub base_radii: (f64, f64),
}

/// Builds the line of action of `pinion` and `wheel` at `center_distance_m`.
pub fn line_of_action(
    pinion: &SpurToothInput,
    wheel: &SpurToothInput,
    center_distance_m: f64,
) -> Result<LineOfAction> {
    require_positive("center distance", center_distance_m)?;
    let g1 = ToothGeometry::new(pinion)?;
    let g2 = ToothGeometry::new(wheel)?;
    let pb1 = 2.0 * std::f64::consts::PI * g1.base_radius / f64::from(pinion.teeth);
    let pb2 = 2.0 * std::f64::consts::PI * g2.base_radius / f64::from(wheel.teeth);
    if (pb1 / pb2 - 1.0).abs() > 1e-9 {
        return Err(AnalyticError(format!(
            "base pitches differ ({pb1} m vs {pb2} m): the gears do not mesh"
        )));
    }
    let c = (g1.base_radius + g2.base_radius) / center_distance_m;
    if !(c > 0.0 && c < 1.0) {
        return Err(AnalyticError(format!(
            "centre distance {center_distance_m} m is below the sum of base radii"
        )));
    }
    let aw = c.acos();
    let t1t2 = center_distance_m * aw.sin();
    let end = (g1.tip_radius.powi(2) - g1.base_radius.powi(2)).sqrt();
    let start = t1t2 - (g2.tip_radius.powi(2) - g2.base_radius.powi(2)).sqrt();
    if start < 0.0 || end > t1t2 {
        return Err(AnalyticError(
            "contact reaches beyond a tangency point: tip interference".into(),
        ));
    }
    let contact_ratio = (end - start) / pb1;
    if contact_ratio < 1.0 {
        return Err(AnalyticError(format!(
            "contact ratio {contact_ratio} < 1: the mesh loses contact"
        )));
    }
    Ok(LineOfAction {
        operating_pressure_angle: aw,
        length_t1t2: t1t2,
        start,
        end,
        base_pitch: pb1,
        contact_ratio,
        base_radii: (g1.base_radius, g2.base_radius),
    })
}

/// One tooth pair at one contact point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PairStiffness {
    /// Pinion tooth compliances.
    pub pinion: Compliances,
    /// Wheel tooth compliances.
    pub wheel: Compliances,
    /// Contact stiffness (Yang & Lin), N/m.
    pub hertz: f64,
    /// 1 / (1/k_h + Σ compliances), N/m.
    pub stiffness: f64,
}

/// The pair at distance `s` from T₁ along the line of action; optional crack on the pinion tooth.
pub fn pair_stiffness(
    pinion: &SpurToothInput,
    wheel: &SpurToothInput,
    loa: &LineOfAction,
    s: f64,
    pinion_crack: Option<&RootCrack>,
) -> Result<PairStiffness> {
    let g1 = ToothGeometry::new(pinion)?;
    let g2 = ToothGeometry::new(wheel)?;
    let r1 = (loa.base_radii.0.powi(2) + s * s).sqrt();
    let r2 = (loa.base_radii.1.powi(2) + (loa.length_t1t2 - s).powi(2)).sqrt();
    let limit = match pinion_crack {
        Some(c) => c.loaded_side_limit(&g1)?,
        None => None,
    };
    let q = Quadrature::default();
    let c1 = compliances_at(pinion, &g1, g1.alpha_at_radius(r1)?, limit, q)?;
    let c2 = compliances_at(wheel, &g2, g2.alpha_at_radius(r2)?, None, q)?;
    let b = pinion.face_width_m.min(wheel.face_width_m);
    let hertz = hertz_stiffness(
        pinion.youngs_pa,
        pinion.poisson,
        wheel.youngs_pa,
        wheel.poisson,
        b,
    )?;
    let stiffness = 1.0 / (1.0 / hertz + c1.total() + c2.total());
    Ok(PairStiffness {
        pinion: c1,
        wheel: c2,
        hertz,
        stiffness,
    })
}

/// One sample of the mesh stiffness curve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshPoint {
    /// Pinion rotation from the reference position (rad).
    pub pinion_angle_rad: f64,
    /// Mesh stiffness along the line of action (N/m).
    pub stiffness_n_per_m: f64,
    /// Tooth pairs in contact (for helical pairs: pairs with any part of their face in contact).
    pub pairs_in_contact: usize,
}

/// A mesh stiffness curve with its statistics.
#[derive(Debug, Clone, PartialEq)]
pub struct MeshCycle {
    /// Samples at the midpoints of equal steps.
    pub points: Vec<MeshPoint>,
    /// Transverse contact ratio ε_α.
    pub contact_ratio: f64,
    /// Overlap ratio ε_β (0 for spur).
    pub overlap_ratio: f64,
    /// Mean over the samples (N/m).
    pub mean: f64,
    /// Max (N/m).
    pub max: f64,
    /// Min (N/m).
    pub min: f64,
}

fn cycle(points: Vec<MeshPoint>, contact_ratio: f64, overlap_ratio: f64) -> MeshCycle {
    let n = points.len().max(1) as f64;
    let mean = points.iter().map(|p| p.stiffness_n_per_m).sum::<f64>() / n;
    let max = points
        .iter()
        .map(|p| p.stiffness_n_per_m)
        .fold(f64::MIN, f64::max);
    let min = points
        .iter()
        .map(|p| p.stiffness_n_per_m)
        .fold(f64::MAX, f64::min);
    MeshCycle {
        points,
        contact_ratio,
        overlap_ratio,
        mean,
        max,
        min,
    }
}

/// Spur mesh stiffness over one mesh cycle (one base pitch of roll), `steps` samples (≥ 2).
/// Angle 0 is the entry of a pair at s_A.
pub fn mesh_stiffness_cycle(
    pinion: &SpurToothInput,
    wheel: &SpurToothInput,
    center_distance_m: f64,
    steps: usize,
) -> Result<MeshCycle> {
    mesh_stiffness_revolution(pinion, wheel, center_distance_m, steps, None).map(|mut c| {
        c.points.truncate(steps);
        c
    })
}

/// Spur mesh stiffness over one pinion revolution, `steps_per_pitch` samples per base pitch.
/// With `pinion_crack`, pinion tooth 0 (the one entering at angle 0) is cracked.
pub fn mesh_stiffness_revolution(
    pinion: &SpurToothInput,
    wheel: &SpurToothInput,
    center_distance_m: f64,
    steps_per_pitch: usize,
    pinion_crack: Option<&RootCrack>,
) -> Result<MeshCycle> {
    if steps_per_pitch < 2 {
        return Err(AnalyticError("at least 2 steps per pitch".into()));
    }
    let loa = line_of_action(pinion, wheel, center_distance_m)?;
    let z1 = pinion.teeth as usize;
    let n = steps_per_pitch * if pinion_crack.is_some() { z1 } else { 1 };
    let period = loa.base_pitch * z1 as f64;
    let mut points = Vec::with_capacity(n);
    for i in 0..n {
        let t = (i as f64 + 0.5) * loa.base_pitch / steps_per_pitch as f64;
        let mut k = 0.0;
        let mut pairs = 0;
        for j in 0..z1 {
            // Tooth j entered j pitches after tooth 0 (mod one revolution).
            let s = loa.start + (t - j as f64 * loa.base_pitch).rem_euclid(period);
            if s <= loa.end {
                let crack = if j == 0 { pinion_crack } else { None };
                k += pair_stiffness(pinion, wheel, &loa, s, crack)?.stiffness;
                pairs += 1;
            }
        }
        points.push(MeshPoint {
            pinion_angle_rad: t / loa.base_radii.0,
            stiffness_n_per_m: k,
            pairs_in_contact: pairs,
        });
    }
    Ok(cycle(points, loa.contact_ratio, 0.0))
}

/// The transverse section of a helical tooth given in the normal plane: m_t = m_n / cos β,
/// tan α_t = tan α_n / cos β, and the normal-plane lengths x m_n, h_a* m_n, h_f* m_n kept
/// (ISO 21771:2007 §4).
pub fn transverse_section(normal: &SpurToothInput, helix_angle_rad: f64) -> SpurToothInput {
    let cb = helix_angle_rad.cos();
    SpurToothInput {
        module_m: normal.module_m / cb,
        pressure_angle_rad: (normal.pressure_angle_rad.tan() / cb).atan(),
        profile_shift: normal.profile_shift * cb,
        addendum_coef: normal.addendum_coef * cb,
        dedendum_coef: normal.dedendum_coef * cb,
        ..normal.clone()
    }
}

/// Helical mesh stiffness over one transverse base pitch by slicing: `pinion` and `wheel` are
/// given in the normal plane (module m_n, α_n), `slices` transverse slices over the face width.
pub fn helical_mesh_stiffness_cycle(
    pinion: &SpurToothInput,
    wheel: &SpurToothInput,
    helix_angle_rad: f64,
    center_distance_m: f64,
    steps: usize,
    slices: usize,
) -> Result<MeshCycle> {
    if !(helix_angle_rad.is_finite() && helix_angle_rad.abs() < 45f64.to_radians()) {
        return Err(AnalyticError(format!(
            "helix angle {helix_angle_rad} rad out of range"
        )));
    }
    if steps < 2 || slices < 1 {
        return Err(AnalyticError("need >= 2 steps and >= 1 slice".into()));
    }
    let p = transverse_section(pinion, helix_angle_rad);
    let w = transverse_section(wheel, helix_angle_rad);
    let loa = line_of_action(&p, &w, center_distance_m)?;
    let b = p.face_width_m.min(w.face_width_m);
    let alpha_t = p.pressure_angle_rad;
    let tan_bb = helix_angle_rad.abs().tan() * alpha_t.cos();
    let overlap = b * tan_bb / loa.base_pitch;
    // Tabulate the full-width pair stiffness along the line of action; slices scale with width
    // (every PEM term and k_h is proportional to b).
    let n_tab = 400;
    let ds = (loa.end - loa.start) / n_tab as f64;
    let table = (0..=n_tab)
        .map(|i| pair_stiffness(&p, &w, &loa, loa.start + ds * i as f64, None).map(|x| x.stiffness))
        .collect::<Result<Vec<f64>>>()?;
    let interp = |s: f64| {
        let u = ((s - loa.start) / ds).clamp(0.0, n_tab as f64);
        let i = (u.floor() as usize).min(n_tab - 1);
        let f = u - i as f64;
        table[i] * (1.0 - f) + table[i + 1] * f
    };
    let db = b / slices as f64;
    let kmax = (loa.contact_ratio + overlap).ceil() as i64 + 1;
    let mut points = Vec::with_capacity(steps);
    for i in 0..steps {
        let t = (i as f64 + 0.5) * loa.base_pitch / steps as f64;
        let mut k = 0.0;
        let mut pairs = 0;
        for j in -1..=kmax {
            let mut touched = false;
            for sl in 0..slices {
                let zc = (sl as f64 + 0.5) * db;
                let s = loa.start + t + j as f64 * loa.base_pitch - zc * tan_bb;
                if s >= loa.start && s <= loa.end {
                    k += interp(s) * db / b;
                    touched = true;
                }
            }
            pairs += usize::from(touched);
        }
        points.push(MeshPoint {
            pinion_angle_rad: t / loa.base_radii.0,
            stiffness_n_per_m: k,
            pairs_in_contact: pairs,
        });
    }
    Ok(cycle(points, loa.contact_ratio, overlap))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pair() -> (SpurToothInput, SpurToothInput, f64) {
        let mut p = SpurToothInput::steel(3.2e-3, 19, 20f64.to_radians(), 0.0);
        p.bore_radius_m = Some(0.01);
        let mut w = SpurToothInput::steel(3.2e-3, 48, 20f64.to_radians(), 0.0);
        w.bore_radius_m = Some(0.025);
        (p, w, 3.2e-3 * 67.0 / 2.0)
    }

    #[test]
    fn standard_pair_contact_ratio_textbook() {
        // z 19/48, x = 0, α 20°, h_a* = 1 at the reference centre distance:
        // ε_α = [√(r_a1² − r_b1²) + √(r_a2² − r_b2²) − a sin α]/(π m cos α) = 1.6456 (hand).
        let (p, w, a) = pair();
        let loa = line_of_action(&p, &w, a).unwrap();
        let m = 3.2e-3;
        let (rb1, rb2) = (
            m * 9.5 * 20f64.to_radians().cos(),
            m * 24.0 * 20f64.to_radians().cos(),
        );
        let hand = ((m * 10.5f64).powi(2) - rb1 * rb1).sqrt()
            + ((m * 25.0f64).powi(2) - rb2 * rb2).sqrt()
            - a * 20f64.to_radians().sin();
        let hand = hand / (std::f64::consts::PI * m * 20f64.to_radians().cos());
        assert!((loa.contact_ratio - hand).abs() < 1e-12);
        assert!(
            (loa.contact_ratio - 1.6456).abs() < 1e-3,
            "{}",
            loa.contact_ratio
        );
    }

    #[test]
    fn single_and_double_contact_zones_follow_the_contact_ratio() {
        let (p, w, a) = pair();
        let c = mesh_stiffness_cycle(&p, &w, a, 200).unwrap();
        let doubles = c.points.iter().filter(|x| x.pairs_in_contact == 2).count();
        let frac = doubles as f64 / 200.0;
        assert!(
            (frac - (c.contact_ratio - 1.0)).abs() < 0.01,
            "{frac} {}",
            c.contact_ratio
        );
        assert!(c
            .points
            .iter()
            .all(|x| (1..=2).contains(&x.pairs_in_contact)));
        // Double contact is stiffer than any single-contact point.
        let max_single = c
            .points
            .iter()
            .filter(|x| x.pairs_in_contact == 1)
            .map(|x| x.stiffness_n_per_m)
            .fold(0.0, f64::max);
        let min_double = c
            .points
            .iter()
            .filter(|x| x.pairs_in_contact == 2)
            .map(|x| x.stiffness_n_per_m)
            .fold(f64::MAX, f64::min);
        assert!(min_double > max_single);
    }

    #[test]
    fn pair_is_series_of_teeth_and_contact() {
        let (p, w, a) = pair();
        let loa = line_of_action(&p, &w, a).unwrap();
        let s = 0.5 * (loa.start + loa.end);
        let ps = pair_stiffness(&p, &w, &loa, s, None).unwrap();
        let series = 1.0 / (1.0 / ps.hertz + ps.pinion.total() + ps.wheel.total());
        assert_eq!(ps.stiffness, series);
    }

    #[test]
    fn revolution_without_crack_repeats_the_cycle() {
        let (p, w, a) = pair();
        let c = mesh_stiffness_cycle(&p, &w, a, 50).unwrap();
        let crack = RootCrack {
            depth_m: 0.0,
            angle_rad: 0.7,
        };
        let r = mesh_stiffness_revolution(&p, &w, a, 50, Some(&crack)).unwrap();
        assert_eq!(r.points.len(), 50 * 19);
        for (i, x) in r.points.iter().enumerate() {
            let y = c.points[i % 50].stiffness_n_per_m;
            assert!((x.stiffness_n_per_m / y - 1.0).abs() < 1e-9);
        }
    }

    #[test]
    fn helical_with_zero_helix_is_the_spur_mesh() {
        let (p, w, a) = pair();
        let spur = mesh_stiffness_cycle(&p, &w, a, 100).unwrap();
        let hel = helical_mesh_stiffness_cycle(&p, &w, 0.0, a, 100, 4).unwrap();
        assert!(
            (hel.mean / spur.mean - 1.0).abs() < 1e-4,
            "{} {}",
            hel.mean,
            spur.mean
        );
        assert_eq!(hel.overlap_ratio, 0.0);
    }

    #[test]
    fn helical_mesh_is_smoother_than_spur() {
        // With an overlap ratio ε_β = 1 the total contact line length is constant (ISO 21771;
        // Niemann & Winter): the remaining ripple comes only from the stiffness varying along the
        // contact lines, so it is far below the spur pair's single/double-contact jump.
        let (mut p, mut w, _) = pair();
        let beta = 15f64.to_radians();
        let (pt, wt) = (transverse_section(&p, beta), transverse_section(&w, beta));
        let a = 0.5 * (pt.module_m * 19.0 + wt.module_m * 48.0);
        let loa = line_of_action(&pt, &wt, a).unwrap();
        let b = loa.base_pitch / (beta.tan() * pt.pressure_angle_rad.cos());
        p.face_width_m = b;
        w.face_width_m = b;
        let hel = helical_mesh_stiffness_cycle(&p, &w, beta, a, 100, 400).unwrap();
        let (pt, wt) = (transverse_section(&p, beta), transverse_section(&w, beta));
        let spur = mesh_stiffness_cycle(&pt, &wt, a, 100).unwrap();
        assert!((hel.overlap_ratio - 1.0).abs() < 1e-12);
        assert!((hel.max - hel.min) / hel.mean < 0.25 * (spur.max - spur.min) / spur.mean);
        // Slicing conserves the mean: the helical mean equals the spur mean of the section.
        assert!(
            (hel.mean / spur.mean - 1.0).abs() < 2e-3,
            "{} {}",
            hel.mean,
            spur.mean
        );
    }

    #[test]
    fn infeasible_pairs_are_errors() {
        let (p, w, a) = pair();
        assert!(line_of_action(&p, &w, 0.5 * a).is_err());
        assert!(
            line_of_action(&p, &w, 1.2 * a).is_err(),
            "contact ratio < 1"
        );
        let mut w2 = w.clone();
        w2.module_m = 3.0e-3;
        assert!(line_of_action(&p, &w2, a).is_err());
    }
}
