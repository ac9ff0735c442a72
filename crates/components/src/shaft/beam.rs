//! Beam-theory references for a stepped shaft: Saint-Venant torsion `Σ T L_i / (G J_i)` and a
//! stepped Timoshenko beam in bending.
//!
//! Torsion between two gear seats loaded through distributing couplings: the torque enters (and
//! leaves) each seat as a uniform shear flow along its length s, so the torque carried at depth
//! x into the seat is `T (1 − x/s)`; the coupling reports the seat's *mean* rotation, which is
//! `T s / (3 G J)` beyond the seat's inner edge. Hence the reference compliance is
//! `Σ_between L_i/(G J_i) + Σ_seats s/(3 G J_seat)`.
//!
//! Bending: two-node Timoshenko elements with the interdependent (exact for uniform segments)
//! interpolation, Przemieniecki, *Theory of Matrix Structural Analysis* (1968), §5.6:
//! `Φ = 12 E I / (κ G A L²)`, shear coefficient of a solid circle κ = 6 (1 + ν)/(7 + 6 ν)
//! (Cowper, J. Appl. Mech. 33 (1966) 335). Setting Φ = 0 gives Euler–Bernoulli.

use crate::components_file::{MaterialSpec, SegmentRole, ShaftSpec};
use crate::error::ComponentsError;
use std::f64::consts::PI;

/// Polar second moment of a solid circle, π d⁴ / 32 (m⁴).
pub fn polar_moment(d: f64) -> f64 {
    PI * d.powi(4) / 32.0
}

/// Saint-Venant torsional rigidity G·J (N·m²) of the shaft's body, its first plain segment
/// (solid circle, J = π d⁴ / 32, [`polar_moment`]; G = E / (2 (1 + ν))), with that diameter
/// (m); `None` when the shaft has no plain segment.
pub fn body_torsional_rigidity(shaft: &ShaftSpec, m: &MaterialSpec) -> Option<(f64, f64)> {
    let d = shaft
        .segments
        .iter()
        .find(|s| s.role == SegmentRole::Plain)?
        .diameter_m;
    Some((m.shear_modulus_pa() * polar_moment(d), d))
}

/// `Σ L_i / (G J_i)` over all segments (rad per N·m): end face to end face.
pub fn end_to_end_torsion_compliance(shaft: &ShaftSpec, m: &MaterialSpec) -> f64 {
    let g = m.shear_modulus_pa();
    shaft
        .segments
        .iter()
        .map(|s| s.length_m / (g * polar_moment(s.diameter_m)))
        .sum()
}

/// Compliance between the load and react seats (rad per N·m): the segments strictly between
/// them plus a third of each seat (Timoshenko & Goodier §104, `Σ T L_i / (G J_i)`; module doc).
pub fn seat_to_seat_torsion_compliance(shaft: &ShaftSpec, m: &MaterialSpec) -> Option<f64> {
    let g = m.shear_modulus_pa();
    let ia = shaft
        .segments
        .iter()
        .position(|s| s.name == shaft.load_seat)?;
    let ib = shaft
        .segments
        .iter()
        .position(|s| s.name == shaft.react_seat)?;
    let (lo, hi) = (ia.min(ib), ia.max(ib));
    let c = |i: usize| {
        let s = &shaft.segments[i];
        s.length_m / (g * polar_moment(s.diameter_m))
    };
    Some((lo + 1..hi).map(c).sum::<f64>() + (c(lo) + c(hi)) / 3.0)
}

/// One segment of the torque path between the two gear seats and its share of the beam
/// compliance (the seats count with a third of their length, see the module doc).
#[derive(Clone, Debug, Default, serde::Serialize)]
pub struct PathSegment {
    pub segment: String,
    pub diameter_m: f64,
    /// Length counted (m): the whole segment between the seats, a third of a seat.
    pub length_counted_m: f64,
    /// L / (G J) (rad per N·m).
    pub compliance_rad_per_n_m: f64,
    /// Its share of the seat-to-seat compliance.
    pub share: f64,
}

/// The torque path of [`seat_to_seat_torsion_compliance`], segment by segment.
pub fn torque_path(shaft: &ShaftSpec, m: &MaterialSpec) -> Option<Vec<PathSegment>> {
    let g = m.shear_modulus_pa();
    let ia = shaft
        .segments
        .iter()
        .position(|s| s.name == shaft.load_seat)?;
    let ib = shaft
        .segments
        .iter()
        .position(|s| s.name == shaft.react_seat)?;
    let (lo, hi) = (ia.min(ib), ia.max(ib));
    let total = seat_to_seat_torsion_compliance(shaft, m)?;
    Some(
        (lo..=hi)
            .map(|i| {
                let s = &shaft.segments[i];
                let l = if i == lo || i == hi {
                    s.length_m / 3.0
                } else {
                    s.length_m
                };
                let c = l / (g * polar_moment(s.diameter_m));
                PathSegment {
                    segment: s.name.clone(),
                    diameter_m: s.diameter_m,
                    length_counted_m: l,
                    compliance_rad_per_n_m: c,
                    share: c / total,
                }
            })
            .collect(),
    )
}

/// Result of the stepped-beam bending reference.
#[derive(Clone, Debug)]
pub struct BeamBending {
    /// Mean deflection over the load seat (m), Timoshenko.
    pub timoshenko_m: f64,
    /// The same, Euler–Bernoulli.
    pub euler_bernoulli_m: f64,
}

/// How a bearing seat holds the beam.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SeatSupport {
    /// v = 0 at the seat's centre only (a pin): a narrow seat.
    Centre,
    /// v = 0 at every node of the seat (rotation restrained only through shear in Timoshenko,
    /// fully in Euler–Bernoulli): a long seat.
    Length,
    /// An elastic pin: a radial spring of stiffness `k` (N/m) at the seat's centre (a bearing of
    /// radial stiffness k and no tilt stiffness).
    Spring(f64),
}

/// Deflection of the stepped beam under `bending_force_n` spread uniformly over the load seat,
/// bearing seats held as `support` says.
pub fn stepped_beam_bending(
    shaft: &ShaftSpec,
    m: &MaterialSpec,
    subdivisions: usize,
    support: SeatSupport,
) -> Result<BeamBending, ComponentsError> {
    stepped_beam_bending_at(shaft, m, subdivisions, &shaft.load_seat, &|_| support)
}

/// Deflection of the stepped beam under `bending_force_n` spread uniformly over segment `seat`
/// (its mean deflection), every bearing segment held as `support(segment name)` says. Elements:
/// Przemieniecki 1968 §5.6 (module doc).
pub fn stepped_beam_bending_at(
    shaft: &ShaftSpec,
    m: &MaterialSpec,
    subdivisions: usize,
    seat: &str,
    support: &dyn Fn(&str) -> SeatSupport,
) -> Result<BeamBending, ComponentsError> {
    let what = format!("shaft '{}': beam bending at '{seat}'", shaft.name);
    let (za, zb) = shaft
        .span(seat)
        .ok_or_else(|| ComponentsError::input(what.clone(), "no such segment"))?;
    let solve = |timoshenko: bool| -> Result<f64, ComponentsError> {
        // Nodes.
        let nsub = 2 * subdivisions.div_ceil(2).max(1); // even: a node at each seat centre
        let mut z = vec![0.0];
        let mut elem = Vec::new(); // (segment index, length)
        for (i, s) in shaft.segments.iter().enumerate() {
            let z0 = *z.last().unwrap_or(&0.0);
            for k in 1..=nsub {
                z.push(z0 + s.length_m * k as f64 / nsub as f64);
                elem.push((i, s.length_m / nsub as f64));
            }
        }
        let nn = z.len();
        let nd = 2 * nn;
        let mut k = nalgebra::DMatrix::<f64>::zeros(nd, nd);
        let mut f = nalgebra::DVector::<f64>::zeros(nd);
        let (e, g, nu) = (m.youngs_modulus_pa, m.shear_modulus_pa(), m.poisson_ratio);
        let kappa = 6.0 * (1.0 + nu) / (7.0 + 6.0 * nu);
        for (j, &(i, l)) in elem.iter().enumerate() {
            let s = &shaft.segments[i];
            let d = s.diameter_m;
            let (ii, a) = (PI * d.powi(4) / 64.0, PI * d * d / 4.0);
            let phi = if timoshenko {
                12.0 * e * ii / (kappa * g * a * l * l)
            } else {
                0.0
            };
            let c = e * ii / ((1.0 + phi) * l.powi(3));
            let ke = [
                [12.0, 6.0 * l, -12.0, 6.0 * l],
                [6.0 * l, (4.0 + phi) * l * l, -6.0 * l, (2.0 - phi) * l * l],
                [-12.0, -6.0 * l, 12.0, -6.0 * l],
                [6.0 * l, (2.0 - phi) * l * l, -6.0 * l, (4.0 + phi) * l * l],
            ];
            let dofs = [2 * j, 2 * j + 1, 2 * j + 2, 2 * j + 3];
            for a in 0..4 {
                for b in 0..4 {
                    k[(dofs[a], dofs[b])] += c * ke[a][b];
                }
            }
            if s.name == seat {
                let q = shaft.bending_force_n / s.length_m;
                let fe = [
                    q * l / 2.0,
                    q * l * l / 12.0,
                    q * l / 2.0,
                    -q * l * l / 12.0,
                ];
                for a in 0..4 {
                    f[dofs[a]] += fe[a];
                }
            }
        }
        // Supports: held nodes inside (or on the edge of) a rigid bearing seat, springs on the
        // nodes of an elastic one.
        let mut held = vec![false; nd];
        let mut z0 = 0.0;
        for s in &shaft.segments {
            let z1 = z0 + s.length_m;
            if s.role == SegmentRole::Bearing {
                let zc = 0.5 * (z0 + z1);
                let inside: Vec<usize> = (0..nn)
                    .filter(|&n| z[n] >= z0 - 1e-12 && z[n] <= z1 + 1e-12)
                    .collect();
                match support(&s.name) {
                    SeatSupport::Length => inside.iter().for_each(|&n| held[2 * n] = true),
                    SeatSupport::Centre => {
                        for &n in &inside {
                            if (z[n] - zc).abs() <= 1e-9 * z1.max(1e-3) {
                                held[2 * n] = true;
                            }
                        }
                    }
                    SeatSupport::Spring(ks) => {
                        for &n in &inside {
                            if (z[n] - zc).abs() <= 1e-9 * z1.max(1e-3) {
                                k[(2 * n, 2 * n)] += ks;
                            }
                        }
                    }
                }
            }
            z0 = z1;
        }
        let free: Vec<usize> = (0..nd).filter(|&i| !held[i]).collect();
        let kr = nalgebra::DMatrix::from_fn(free.len(), free.len(), |a, b| k[(free[a], free[b])]);
        let fr = nalgebra::DVector::from_fn(free.len(), |a, _| f[free[a]]);
        let chol = kr.cholesky().ok_or_else(|| {
            ComponentsError::input(
                what.clone(),
                "the beam is not supported: it needs at least two bearing seats, or one with the load between",
            )
        })?;
        let ur = chol.solve(&fr);
        let mut u = vec![0.0; nd];
        for (a, &i) in free.iter().enumerate() {
            u[i] = ur[a];
        }
        // Mean deflection over the loaded seat (trapezoid over its nodes).
        let mut acc = 0.0;
        for w in 0..nn - 1 {
            if z[w] >= za - 1e-12 && z[w + 1] <= zb + 1e-12 {
                acc += 0.5 * (u[2 * w] + u[2 * w + 2]) * (z[w + 1] - z[w]);
            }
        }
        Ok(acc / (zb - za))
    };
    Ok(BeamBending {
        timoshenko_m: solve(true)?,
        euler_bernoulli_m: solve(false)?,
    })
}
