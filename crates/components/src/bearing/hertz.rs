//! Hertz line contact of two parallel cylinders (plane strain), Johnson, *Contact Mechanics*
//! (Cambridge 1985), §4.3:
//! - eq (4.43): contact half-width `a = √(4 P R / (π E*))`, peak pressure
//!   `p0 = 2 P / (π a) = √(P E* / (π R))`, P the load per unit length (N/m),
//!   `1/R = 1/R1 + 1/R2` (a concave surface has a negative radius), `1/E* = (1−ν1²)/E1 + (1−ν2²)/E2`;
//!   pressure `p(x) = p0 √(1 − x²/a²)`.
//! - approach (2-D is only defined relative to a datum): the implemented forms are
//!   - half-space, datum at depth d below the contact centre:
//!     `δ = P (1−ν²)/(π E) · (2 ln(2d/a) − ν/(1−ν))`;
//!   - solid cylinder of radius R, datum its centre (loaded by the contact and reacted at its
//!     centre by the opposite contact of a roller between two raceways):
//!     `δ = P (1−ν²)/(π E) · (2 ln(4R/a) − 1)`.

use std::f64::consts::PI;

/// One elastic body.
#[derive(Clone, Copy, Debug)]
pub struct Body {
    /// Radius of curvature at the contact (m); negative for concave, infinite for a plane.
    pub radius_m: f64,
    pub youngs_modulus_pa: f64,
    pub poisson_ratio: f64,
}

/// The Hertz solution of a line contact.
#[derive(Clone, Copy, Debug)]
pub struct LineContact {
    /// Effective radius R (m).
    pub radius_m: f64,
    /// Contact modulus E* (Pa).
    pub modulus_pa: f64,
    /// Half-width a (m).
    pub half_width_m: f64,
    /// Peak pressure p0 (Pa).
    pub peak_pressure_pa: f64,
}

/// Hertz line contact (Johnson 1985 eq 4.43) of `a` and `b` under `load_n_per_m` per unit
/// length; `None` when the curvatures do not make a contact (1/R ≤ 0) or the load is not
/// positive.
pub fn line_contact(a: Body, b: Body, load_n_per_m: f64) -> Option<LineContact> {
    let curv = 1.0 / a.radius_m + 1.0 / b.radius_m;
    if !(curv > 0.0 && load_n_per_m > 0.0) {
        return None;
    }
    let r = 1.0 / curv;
    let es = 1.0
        / ((1.0 - a.poisson_ratio.powi(2)) / a.youngs_modulus_pa
            + (1.0 - b.poisson_ratio.powi(2)) / b.youngs_modulus_pa);
    let half = (4.0 * load_n_per_m * r / (PI * es)).sqrt();
    Some(LineContact {
        radius_m: r,
        modulus_pa: es,
        half_width_m: half,
        peak_pressure_pa: 2.0 * load_n_per_m / (PI * half),
    })
}

/// Approach (m) of the surface at the contact centre relative to a point at depth `depth_m`
/// below it, for a half-space of (E, ν) under the Hertz pressure of half-width `half_width_m`.
pub fn half_space_approach(
    load_n_per_m: f64,
    half_width_m: f64,
    depth_m: f64,
    e: f64,
    nu: f64,
) -> f64 {
    load_n_per_m * (1.0 - nu * nu) / (PI * e)
        * (2.0 * (2.0 * depth_m / half_width_m).ln() - nu / (1.0 - nu))
}

/// Approach (m) of the contact surface of a solid cylinder of radius `radius_m` relative to its
/// centre, under the Hertz pressure of half-width `half_width_m`.
pub fn cylinder_approach(
    load_n_per_m: f64,
    half_width_m: f64,
    radius_m: f64,
    e: f64,
    nu: f64,
) -> f64 {
    load_n_per_m * (1.0 - nu * nu) / (PI * e) * (2.0 * (4.0 * radius_m / half_width_m).ln() - 1.0)
}

/// The plane-strain normal approach of one roller pressed between two ring walls, in parts (m).
#[derive(Clone, Copy, Debug)]
pub struct RollerStack {
    /// Inner ring wall: raceway at the contact centre relative to the bore.
    pub inner_ring_m: f64,
    /// Roller: the distance between its two contact centres.
    pub roller_m: f64,
    /// Outer ring wall: raceway at the contact centre relative to the housing.
    pub outer_ring_m: f64,
    /// Hertz half-widths at the inner and outer raceway (m).
    pub half_widths_m: [f64; 2],
}

impl RollerStack {
    /// The bore-to-housing approach the roller takes.
    pub fn total_m(&self) -> f64 {
        self.inner_ring_m + self.roller_m + self.outer_ring_m
    }
}

/// The 2-D line-contact law of a roller of radius `roller_radius_m` between an inner raceway
/// (convex, `inner_race_m`) and an outer one (concave, radius `outer_race_m` given positive),
/// loaded by `q_n` (N) over `length_m`; the rings are walls of thickness `inner_wall_m` (raceway
/// to the bore) and `outer_wall_m` (raceway to the housing). Same steel throughout. Each contact's
/// half-width from [`line_contact`]; the roller from [`cylinder_approach`] at each contact (its
/// centre the datum between them); each ring wall from [`half_space_approach`] with the datum at
/// the wall's depth — an approximation for a wall held on a rigid bore or housing (the layer's
/// constant differs by O(1) from the half-space's against brackets of ~17 per term, a few % of the
/// total). `None` for a non-positive load. Approaches: Johnson 1985 §4.3 (module doc).
#[allow(clippy::too_many_arguments)]
pub fn roller_stack(
    q_n: f64,
    length_m: f64,
    roller_radius_m: f64,
    inner_race_m: f64,
    outer_race_m: f64,
    inner_wall_m: f64,
    outer_wall_m: f64,
    e: f64,
    nu: f64,
) -> Option<RollerStack> {
    let body = |r| Body {
        radius_m: r,
        youngs_modulus_pa: e,
        poisson_ratio: nu,
    };
    let p = q_n / length_m;
    let ai = line_contact(body(roller_radius_m), body(inner_race_m), p)?.half_width_m;
    let ao = line_contact(body(roller_radius_m), body(-outer_race_m), p)?.half_width_m;
    Some(RollerStack {
        inner_ring_m: half_space_approach(p, ai, inner_wall_m, e, nu),
        roller_m: cylinder_approach(p, ai, roller_radius_m, e, nu)
            + cylinder_approach(p, ao, roller_radius_m, e, nu),
        outer_ring_m: half_space_approach(p, ao, outer_wall_m, e, nu),
        half_widths_m: [ai, ao],
    })
}
