//! ISO/TS 16281:2008 (*Rolling bearings — Methods for calculating the modified reference rating
//! life for universally loaded bearings*) as a second analytical stiffness model: each roller
//! is cut into n_s laminae (slices) along its effective length L_we; a lamina at axial position
//! x_k carries `q_k = (c_L / n_s) ⟨δ − 2 p(x_k)⟩^(10/9)` with the roller's (both contacts')
//! stiffness for steel
//!
//! `c_L = 35948 · L_we^(8/9)` (N, mm: N/mm^(10/9)),
//!
//! and p the roller profile (crowning) drop at the lamina, taken twice (it relieves both the
//! inner and the outer contact). The standard's default profile is logarithmic,
//! `p(x) = k_p D_we ln(1 / (1 − (2x/L_we)²))` with k_p = 0.00035 for cylindrical rollers with
//! L_we ≤ 2.5 D_we and 0.00045 for tapered rollers (ISO/TS 16281 clause 6, as implemented e.g.
//! in github.com/minzhun/ISO16281 `RollerBearing.py` and described in the MESYS manual,
//! "Standard profile according ISO/TS 16281"). The load distribution over the discrete rollers
//! is the same kinematics as [`super::distribution`] (the ring displacement projected on each
//! roller, the contact angle, the clearance), solved for the force vector.
//!
//! Two variants are reported: *straight* rollers (no profile: the geometry the FE and Palmgren
//! models have — the like-for-like check), and *profiled* with the default logarithmic crown,
//! which at the rig's light load concentrates each roller's load on a short central patch.
//! c_L differs from Palmgren's (3.84e-5 Q^0.9 / l^0.8 per contact, two contacts: 37 350
//! L^(8/9)) by 4 %, so the straight variant differs from Palmgren by ~1 %; the independent part
//! of this model is the laminae with the profile.

use super::distribution::RollerSet;
use crate::components_file::{BearingKind, BearingSpec};

/// ISO/TS 16281's roller stiffness for steel, N/mm^(10/9) per mm^(8/9) of L_we.
pub const C_L_MM: f64 = 35948.0;

/// Number of laminae (ISO/TS 16281 leaves it to the user; 30 as in common implementations).
pub const LAMINAE: usize = 30;

/// `c_L` in SI (N/m^(10/9)) for an effective roller length `l_m`.
pub fn roller_stiffness_si(l_m: f64) -> f64 {
    C_L_MM * (1e3 * l_m).powf(8.0 / 9.0) * 1e3f64.powf(10.0 / 9.0)
}

/// Profile drop 2 p(x_k) of every lamina (m), the standard's logarithmic default.
pub fn default_profile_drops(b: &BearingSpec, laminae: usize) -> Vec<f64> {
    let kp = match b.kind {
        BearingKind::Cylindrical => 0.00035,
        BearingKind::Tapered => 0.00045,
    };
    let l = b.roller_effective_length_m;
    (0..laminae)
        .map(|k| {
            let x = (k as f64 + 0.5 - laminae as f64 / 2.0) * l / laminae as f64;
            let r = 2.0 * x / l;
            2.0 * kp * b.roller_diameter_m * (1.0 / (1.0 - r * r)).ln()
        })
        .collect()
}

/// The ISO/TS 16281:2008 roller set of `b`; `profiled` adds the default logarithmic crown.
pub fn iso_roller_set(b: &BearingSpec, profiled: bool) -> RollerSet {
    let mut set = super::roller_set(b);
    set.k_n = roller_stiffness_si(b.roller_effective_length_m);
    set.exponent = 10.0 / 9.0;
    set.slice_drop_m = if profiled {
        default_profile_drops(b, LAMINAE)
    } else {
        vec![0.0; LAMINAE]
    };
    // The preload's approach with this set's laminae (after the profile is set): the straight
    // roller's approach gave the crowned rollers a fraction of the asked preload.
    set.axial_approach_m = set.preload_approach(b.axial_preload_n);
    set
}
