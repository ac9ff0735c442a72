//! Mesh stiffness over the mesh cycle (Paper eqs 23–24 in [`mesh_cycle`], 27–28 in
//! [`mesh_cycle_sliced`]) and, beyond the paper, with the load sharing solved from the influence
//! coefficients.
//!
//! Contact points lie on the line of action T1T2 (length `a sin α_wt`), measured by `s` from
//! T1, the tangent point on the pinion's base circle. The path of contact runs from
//! A (`s_A = T1T2 − √(r_a2² − r_b2²)`, the wheel's tip) to E (`s_E = √(r_a1² − r_b1²)`, the
//! pinion's tip). At pinion angle φ the pairs sit at `s_A + r_b1 φ − m p_b` (m integer) inside
//! [s_A, s_E]; a pair at `s` loads the pinion at roll angle `s/r_b1` and the wheel at
//! `(T1T2 − s)/r_b2`.
//!
//! - Independent pairs: each pair is pinion tooth, wheel tooth and contact
//!   in series, `1/k_p = c_1(ξ_1) + c_2(ξ_2) + c_H`, the pairs in parallel, `K = Σ k_p`.
//! - Load sharing: a load on one tooth also deflects its neighbours through the rim. With the
//!   pair compliance matrix `C_pq = C¹_pq + C²_pq + δ_pq c_H` (influence coefficients of both
//!   gears between the contact points of pairs p and q), compatibility of the mesh deflection
//!   `C f = δ 1`, `Σ f = F` gives `K = 1ᵀ C⁻¹ 1`.
//! - Helical pairs by the slice model: the face width is cut into transverse
//!   slices, each a spur mesh of the transverse section whose contact points lag the front
//!   face's by `z tan β_b` along the line of action (the contact line is inclined by the base
//!   helix angle β_b in the plane of action); the slices add in parallel ([`mesh_cycle_sliced`]).
//!   Values are along the transverse line of action.

use super::tooth::ToothStiffness;

mod mean;
pub use mean::cycle_mean;
use serde::Serialize;

/// The transverse geometry of a pair in mesh.
#[derive(Clone, Copy, Debug)]
pub struct PairGeometry {
    /// Base radii (m), pinion then wheel.
    pub base_radius_m: [f64; 2],
    /// Tip radii (m).
    pub tip_radius_m: [f64; 2],
    /// Numbers of teeth.
    pub teeth: [u32; 2],
    /// Operating centre distance (m).
    pub centre_distance_m: f64,
}

impl PairGeometry {
    /// Operating transverse pressure angle: cos α_wt = (r_b1 + r_b2) / a.
    pub fn operating_pressure_angle(&self) -> f64 {
        ((self.base_radius_m[0] + self.base_radius_m[1]) / self.centre_distance_m).acos()
    }
    /// Length T1T2 of the line of action between the base tangent points.
    pub fn t1t2(&self) -> f64 {
        self.centre_distance_m * self.operating_pressure_angle().sin()
    }
    /// (s_A, s_E): start and end of the path of contact from T1.
    pub fn path_of_contact(&self) -> (f64, f64) {
        let [rb1, rb2] = self.base_radius_m;
        let [ra1, ra2] = self.tip_radius_m;
        (
            self.t1t2() - (ra2 * ra2 - rb2 * rb2).sqrt(),
            (ra1 * ra1 - rb1 * rb1).sqrt(),
        )
    }
    /// Base pitch p_b = 2π r_b1 / z1.
    pub fn base_pitch(&self) -> f64 {
        2.0 * std::f64::consts::PI * self.base_radius_m[0] / self.teeth[0] as f64
    }
    /// Transverse contact ratio ε_α = (s_E − s_A) / p_b.
    pub fn contact_ratio(&self) -> f64 {
        let (a, e) = self.path_of_contact();
        (e - a) / self.base_pitch()
    }
}

/// One gear's tooth data for the cycle: its FE result (healthy), optionally a cracked tooth,
/// and which neighbour is "ahead" along the path of contact (+1 or −1 in the FE model's
/// angular tooth numbering).
pub struct GearTeeth<'a> {
    /// Healthy tooth.
    pub healthy: &'a ToothStiffness,
    /// A cracked tooth and its index (0 = the tooth in contact at φ = 0).
    pub cracked: Option<(&'a ToothStiffness, u32)>,
    /// Offset of the tooth that carries the next pair further along the path.
    pub ahead: i32,
}

/// The mesh stiffness at one pinion angle.
#[derive(Clone, Debug, Serialize)]
pub struct CyclePoint {
    /// Pinion angle.
    pub pinion_angle_deg: f64,
    /// Independent pairs in parallel ([`mesh_cycle`], [`mesh_cycle_sliced`]).
    pub k_n_per_m: f64,
    /// With load sharing through the rim.
    pub k_shared_n_per_m: f64,
    /// Pairs in contact.
    pub pairs_in_contact: u32,
    /// The tooth pairs in contact, by the pitch they entered at; their stiffnesses sum to
    /// `k_n_per_m`.
    #[serde(skip)]
    pub pairs: Vec<PairPoint>,
}

/// One tooth pair of a [`CyclePoint`]: the pair that entered the mesh at pitch `entered`
/// (0 = the pair entering at pinion angle 0; pinion tooth `entered mod z₁`, wheel tooth
/// `entered mod z₂`) and its stiffness as an independent pair (pinion tooth, wheel tooth and
/// contact in series, eq 23; summed over the slices of a helical stage, eq 27).
#[derive(Clone, Debug, PartialEq)]
pub struct PairPoint {
    pub entered: i64,
    pub k_n_per_m: f64,
}

/// The tooth (healthy or cracked) that enters the mesh at pitch `m` on a gear of `zg` teeth.
fn tooth_of<'a>(g: &GearTeeth<'a>, m: i64, zg: i64) -> &'a ToothStiffness {
    match g.cracked {
        Some((t, idx)) if m.rem_euclid(zg) == idx as i64 => t,
        _ => g.healthy,
    }
}

/// Linear interpolation of the tooth's compliance at roll angle ξ (rad), and of an influence
/// coefficient between two roll angles (bilinear). Clamped at the ends of the table.
fn locate(rolls: &[f64], x: f64) -> (usize, f64) {
    let n = rolls.len();
    if n == 1 || x <= rolls[0] {
        return (0, 0.0);
    }
    if x >= rolls[n - 1] {
        return (n - 2, 1.0);
    }
    let i = rolls.partition_point(|r| *r <= x).clamp(1, n - 1) - 1;
    (i, (x - rolls[i]) / (rolls[i + 1] - rolls[i]))
}

fn influence(t: &ToothStiffness, o: usize, xi_load: f64, xi_meas: f64) -> f64 {
    let rolls: Vec<f64> = t
        .positions
        .iter()
        .map(|p| p.roll_angle_deg.to_radians())
        .collect();
    let m = &t.influence_m_per_n[o];
    if rolls.len() == 1 {
        return m[0][0];
    }
    let (i, a) = locate(&rolls, xi_load);
    let (j, b) = locate(&rolls, xi_meas);
    let v = |ii: usize, jj: usize| m[ii][jj];
    (1.0 - a) * ((1.0 - b) * v(i, j) + b * v(i, j + 1))
        + a * ((1.0 - b) * v(i + 1, j) + b * v(i + 1, j + 1))
}

/// One transverse slice of the face width (helical slice model): its contact points lag the
/// front face's by `lag_m` along the transverse line of action, and it carries `weight` =
/// slice width / face width of the (full-width) 2-D section stiffness.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Slice {
    /// Lag along the line of action: z tan β_b at the slice's mid-width z (m).
    pub lag_m: f64,
    /// Slice width / face width.
    pub weight: f64,
}

impl Slice {
    /// The one slice of a spur pair.
    pub const SPUR: Slice = Slice {
        lag_m: 0.0,
        weight: 1.0,
    };
}

/// `n` equal slices of face width `b` (midpoint rule) for base helix angle `beta_b` (rad): the
/// contact line crosses the face width inclined by β_b in the plane of action, so the slice at
/// depth z meets it `z tan β_b` further back along the line of action. β_b = 0 or n = 1 gives
/// the one spur slice (lag 0, weight 1).
pub fn face_slices(b: f64, beta_b: f64, n: usize) -> Result<Vec<Slice>, String> {
    if n == 0 || !(b > 0.0 && b.is_finite()) || !beta_b.is_finite() {
        return Err(format!(
            "face slices: need n ≥ 1 and b > 0 (n = {n}, b = {b} m, β_b = {beta_b} rad)"
        ));
    }
    let dz = b / n as f64;
    Ok((0..n)
        .map(|j| Slice {
            lag_m: (j as f64 + 0.5) * dz * beta_b.abs().tan(),
            weight: 1.0 / n as f64,
        })
        .collect())
}

/// The mesh stiffness over one revolution of the pinion, `steps_per_pitch` samples per pitch,
/// of a spur pair (one slice): the pairs in contact in parallel, each pinion tooth, wheel tooth
/// and contact in series (Paper eqs 23–24), and with load sharing (module doc).
pub fn mesh_cycle(
    geom: &PairGeometry,
    pinion: &GearTeeth,
    wheel: &GearTeeth,
    contact_compliance_m_per_n: f64,
    steps_per_pitch: usize,
) -> Result<Vec<CyclePoint>, String> {
    mesh_cycle_sliced(
        geom,
        pinion,
        wheel,
        contact_compliance_m_per_n,
        steps_per_pitch,
        &[Slice {
            lag_m: 0.0,
            weight: 1.0,
        }],
    )
}

/// The mesh stiffness over one revolution of the pinion summed over transverse `slices` (the slice
/// model of helical gears, Paper eqs 27–28; a spur pair is one slice of lag 0 and weight 1, and
/// then every value is bit-for-bit that of the spur cycle). Each slice is the transverse section's
/// spur mesh at its own lag, with the full-width compliances of the 2-D models (the section's
/// stiffness per unit width times the slice width = weight × full-width stiffness); the slices are
/// independent springs in parallel (no coupling across the face width). Load sharing is solved
/// within each slice. `pairs_in_contact` counts the tooth pairs with any slice in contact.
pub fn mesh_cycle_sliced(
    geom: &PairGeometry,
    pinion: &GearTeeth,
    wheel: &GearTeeth,
    contact_compliance_m_per_n: f64,
    steps_per_pitch: usize,
    slices: &[Slice],
) -> Result<Vec<CyclePoint>, String> {
    if slices.is_empty() {
        return Err("mesh cycle: no slices".into());
    }
    let (sa, se) = geom.path_of_contact();
    if se.partial_cmp(&sa) != Some(std::cmp::Ordering::Greater) {
        return Err(format!(
            "no path of contact: s_A = {sa:.6} m, s_E = {se:.6} m"
        ));
    }
    let [rb1, rb2] = geom.base_radius_m;
    let t1t2 = geom.t1t2();
    for (name, g, lo, hi) in [
        ("pinion", pinion, sa / rb1, se / rb1),
        ("wheel", wheel, (t1t2 - se) / rb2, (t1t2 - sa) / rb2),
    ] {
        let r: Vec<f64> = g
            .healthy
            .positions
            .iter()
            .map(|p| p.roll_angle_deg.to_radians())
            .collect();
        if r.windows(2).any(|w| w[1] <= w[0]) {
            return Err(format!(
                "{name}: load positions must be sorted by roll angle"
            ));
        }
        // The strips are inset from the ends of the path so that they fit on the active
        // profile; within one position spacing of the ends the end values are held.
        let tol = (hi - lo) / (r.len().max(2) - 1) as f64;
        if r[0] > lo + tol || r[r.len() - 1] < hi - tol {
            return Err(format!(
                "{name}: load positions cover roll angles {:.3}°..{:.3}° but the contact runs over {:.3}°..{:.3}°",
                r[0].to_degrees(),
                r[r.len() - 1].to_degrees(),
                lo.to_degrees(),
                hi.to_degrees()
            ));
        }
    }
    let z1 = geom.teeth[0] as usize;
    let n = z1 * steps_per_pitch.max(1);
    let mut out = Vec::with_capacity(n);
    for step in 0..n {
        let phi = step as f64 * 2.0 * std::f64::consts::PI / n as f64;
        let (mut k_indep, mut k_shared) = (0.0, 0.0);
        let mut pairs: Vec<PairPoint> = Vec::new();
        for sl in slices {
            let x = instant(
                geom,
                pinion,
                wheel,
                contact_compliance_m_per_n,
                rb1 * phi - sl.lag_m,
            );
            k_indep += sl.weight * x.k_indep;
            k_shared += sl.weight * x.k_shared;
            for (entered, k) in x.pairs {
                match pairs.iter_mut().find(|p| p.entered == entered) {
                    Some(p) => p.k_n_per_m += sl.weight * k,
                    None => pairs.push(PairPoint {
                        entered,
                        k_n_per_m: sl.weight * k,
                    }),
                }
            }
        }
        pairs.sort_by_key(|p| p.entered);
        out.push(CyclePoint {
            pinion_angle_deg: phi.to_degrees(),
            k_n_per_m: k_indep,
            k_shared_n_per_m: k_shared,
            pairs_in_contact: pairs.len() as u32,
            pairs,
        });
    }
    Ok(out)
}

/// The pairs of one transverse section in contact after rolling `travelled` along the line of
/// action, their stiffness as independent pairs and with load sharing, and which pinion teeth
/// (counted from the one entering at φ = 0) carry them, each with its own stiffness.
struct Instant {
    k_indep: f64,
    k_shared: f64,
    pairs: Vec<(i64, f64)>,
}

fn instant(
    geom: &PairGeometry,
    pinion: &GearTeeth,
    wheel: &GearTeeth,
    contact_compliance_m_per_n: f64,
    travelled: f64,
) -> Instant {
    let (sa, se) = geom.path_of_contact();
    let pb = geom.base_pitch();
    let [rb1, rb2] = geom.base_radius_m;
    let t1t2 = geom.t1t2();
    let z1 = geom.teeth[0] as usize;
    let z2 = geom.teeth[1] as i64;
    // Pairs: s = s_A + r_b1 φ − m p_b within [s_A, s_E]; m is the pitch at which the pair
    // entered, i.e. the pinion tooth's index counted from the one entering at φ = 0.
    let mut pairs: Vec<(f64, i64)> = Vec::new();
    let m_lo = ((travelled - (se - sa)) / pb).ceil() as i64;
    let m_hi = (travelled / pb).floor() as i64;
    for m in m_lo..=m_hi {
        let s = sa + travelled - m as f64 * pb;
        if s >= sa - 1e-12 && s <= se + 1e-12 {
            pairs.push((s, m));
        }
    }
    pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
    let np = pairs.len();
    let mut c = vec![vec![0.0; np]; np];
    for (p, &(sp, mp)) in pairs.iter().enumerate() {
        for (q, &(sq, _)) in pairs.iter().enumerate() {
            // Pair q is (q − p) pairs further along: tooth offset (q − p)·ahead on each gear.
            let mut v = 0.0;
            for (g, xi_p, xi_q, zg) in [
                (pinion, sp / rb1, sq / rb1, z1 as i64),
                (wheel, (t1t2 - sp) / rb2, (t1t2 - sq) / rb2, z2),
            ] {
                let off = (q as i32 - p as i32) * g.ahead;
                if off.abs() <= 1 {
                    v += influence(tooth_of(g, mp, zg), (off + 1) as usize, xi_p, xi_q);
                }
            }
            if p == q {
                v += contact_compliance_m_per_n;
            }
            c[p][q] = v;
        }
    }
    let k_indep: f64 = (0..np).map(|p| 1.0 / c[p][p]).sum();
    let k_shared = if np == 0 {
        0.0
    } else {
        // Symmetrize (the section measure is reciprocal only approximately) and solve.
        let m = nalgebra::DMatrix::from_fn(np, np, |i, j| 0.5 * (c[i][j] + c[j][i]));
        let ones = nalgebra::DVector::from_element(np, 1.0);
        match m.lu().solve(&ones) {
            Some(x) => x.sum(),
            None => k_indep,
        }
    };
    Instant {
        k_indep,
        k_shared,
        pairs: pairs
            .iter()
            .enumerate()
            .map(|(p, &(_, m))| (m, 1.0 / c[p][p]))
            .collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fe::tooth::PositionStiffness;

    /// A tooth of constant compliance `c` over roll angles 0..60°, with cross influence `x`
    /// on both neighbours.
    pub(super) fn flat_tooth(c: f64, x: f64) -> ToothStiffness {
        let rolls = [0.0, 30.0, 60.0];
        let positions = rolls
            .iter()
            .map(|r| PositionStiffness {
                roll_angle_deg: *r,
                load_radius_m: 0.0,
                k_n_per_m: 1.0 / c,
                compliance_m_per_n: c,
                strip_compliance_m_per_n: c,
            })
            .collect();
        let m = |v: f64| vec![vec![v; 3]; 3];
        ToothStiffness {
            positions,
            influence_m_per_n: vec![m(x), m(c), m(x)],
            nodes: 0,
            dofs: 0,
            assemble_s: 0.0,
            factor_s: 0.0,
            solve_s: 0.0,
        }
    }

    /// z 17/18 at module 5, α = 20°, standard centre distance and tips.
    pub(super) fn pair() -> PairGeometry {
        let (m, a) = (0.005, 20f64.to_radians());
        PairGeometry {
            base_radius_m: [17.0 * m / 2.0 * a.cos(), 18.0 * m / 2.0 * a.cos()],
            tip_radius_m: [17.0 * m / 2.0 + m, 18.0 * m / 2.0 + m],
            teeth: [17, 18],
            centre_distance_m: 35.0 * m / 2.0,
        }
    }

    /// The time average of the number of pairs in contact is the contact ratio; with constant
    /// tooth compliance and no cross influence the mesh stiffness is pairs × 1/(2c + c_H), and
    /// load sharing changes nothing.
    #[test]
    fn constant_teeth_give_the_contact_ratio_and_the_series_formula() {
        let g = pair();
        let t = flat_tooth(1e-9, 0.0);
        let gt = GearTeeth {
            healthy: &t,
            cracked: None,
            ahead: 1,
        };
        let steps = 200;
        let cyc = mesh_cycle(&g, &gt, &gt, 2e-10, steps).unwrap();
        assert_eq!(cyc.len(), 17 * steps);
        let mean_pairs =
            cyc.iter().map(|p| p.pairs_in_contact as f64).sum::<f64>() / cyc.len() as f64;
        assert!(
            (mean_pairs - g.contact_ratio()).abs() < 2.0 / steps as f64,
            "{mean_pairs} vs ε = {}",
            g.contact_ratio()
        );
        for p in &cyc {
            let expect = p.pairs_in_contact as f64 / (2e-9 + 2e-10);
            assert!((p.k_n_per_m / expect - 1.0).abs() < 1e-12);
            assert!((p.k_shared_n_per_m / p.k_n_per_m - 1.0).abs() < 1e-12);
        }
    }

    /// A neighbour that deflects with the loaded tooth makes the double-contact zone softer
    /// than the sum of independent pairs (2/(c + x) instead of 2/c with c + x on … ).
    #[test]
    fn cross_influence_softens_double_contact() {
        let g = pair();
        let (c, x) = (1e-9, 2e-10);
        let t = flat_tooth(c, x);
        let gt = GearTeeth {
            healthy: &t,
            cracked: None,
            ahead: 1,
        };
        let cyc = mesh_cycle(&g, &gt, &gt, 0.0, 100).unwrap();
        let two = cyc.iter().find(|p| p.pairs_in_contact == 2).unwrap();
        // C = [[2c, 2x], [2x, 2c]] → K = 1ᵀC⁻¹1 = 2 / (2c + 2x).
        assert!(
            (two.k_shared_n_per_m - 2.0 / (2.0 * c + 2.0 * x)).abs() < 1e-6 * two.k_shared_n_per_m
        );
        assert!((two.k_n_per_m - 2.0 / (2.0 * c)).abs() < 1e-6 * two.k_n_per_m);
    }

    /// A cracked (softer) pinion tooth lowers the stiffness only while it is in contact: once
    /// per revolution, over about ε_α pitches.
    #[test]
    fn a_cracked_tooth_shows_once_per_revolution() {
        let g = pair();
        let (h, cr) = (flat_tooth(1e-9, 0.0), flat_tooth(2e-9, 0.0));
        let p = GearTeeth {
            healthy: &h,
            cracked: Some((&cr, 5)),
            ahead: 1,
        };
        let w = GearTeeth {
            healthy: &h,
            cracked: None,
            ahead: 1,
        };
        let steps = 100;
        let healthy = mesh_cycle(&g, &w, &w, 0.0, steps).unwrap();
        let cracked = mesh_cycle(&g, &p, &w, 0.0, steps).unwrap();
        let lower = healthy
            .iter()
            .zip(&cracked)
            .filter(|(a, b)| b.k_n_per_m < a.k_n_per_m * (1.0 - 1e-9))
            .count();
        let expect = g.contact_ratio() * steps as f64;
        assert!(
            (lower as f64 - expect).abs() <= 2.0,
            "{lower} samples affected, expected ≈ {expect}"
        );
    }
}
