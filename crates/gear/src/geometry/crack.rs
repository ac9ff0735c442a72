//! A straight tooth-root crack as an option of the 2-D geometry.
//!
//! ```text
//!            tooth 0 (centre line +y)
//!          |        |
//!          |        |  drive flank (+x, loaded)
//!          |       /
//!          |   tip/   ← mouth on the drive fillet, where the fillet's tangent makes
//!          |     ⟍ ) `tangent_angle_deg` with the centre line (30°: ISO 6336-3's critical
//!           \      \_____  section); the crack runs into the tooth, towards the centre line
//!                          and the gear body, at υ = `angle_deg` to the centre line
//! ```
//!
//! The definition is the one of the cracked potential-energy model ([`crate::analytic::crack`]:
//! Tian 2004 §3.3, Chen & Shao 2011 §2.2, Mohammed et al. 2013): a straight crack of depth q from
//! the root of the loaded (tension) side, at the angle υ to the tooth centre line, so its tip
//! lies q sin υ nearer the centre line than the mouth; the crack front is straight across the
//! face width (a 2-D section). The mouth position along the root is the fillet point of a given
//! tangent inclination: 30° is the critical section of ISO 6336-3 (method B), where root cracks
//! start in bending fatigue; the PEM has no fillet and starts its crack at its own root section.
//!
//! In the mesh the crack is a straight curve embedded in the surface from the mouth (a point of
//! the drive fillet of tooth 0, which is split there) to the tip; after meshing gmsh's
//! `Plugin(Crack)` (dimension 1, the mouth as open boundary) duplicates the nodes on it, except
//! at the tip, so the two crack faces can separate. The depth is a gmsh parameter of the `.geo`
//! (`-setnumber crack_depth q`; 0 = no crack), so all depths share one source.

use super::error::{GeometryError, Result};
use super::profile::{polar_angle, ToothProfile};
use serde::Deserialize;
use std::f64::consts::FRAC_PI_2;

/// The `[crack]` table of the gear file: what every crack of the file looks like (the
/// depth is per mesh).
#[derive(Clone, Copy, Debug, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CrackSpec {
    /// Position of the mouth along the drive fillet of tooth 0: the point whose tangent makes
    /// this angle (deg) with the tooth centre line, in (0, 90). 30 = ISO 6336-3 critical section.
    pub tangent_angle_deg: f64,
    /// υ: angle of the crack to the tooth centre line (deg), in (0, 90]; the crack runs from the
    /// mouth towards the centre line and the gear body.
    pub angle_deg: f64,
    /// Element size along the crack (m, scaled by `refine`).
    pub size_m: f64,
    /// Element size at the crack tip (m, scaled by `refine`).
    pub tip_size_m: f64,
    /// Which pinion tooth is cracked in the mesh cycle (0 = the tooth entering the mesh at pinion
    /// angle 0).
    #[serde(default)]
    pub cycle_tooth: u32,
}

/// The crack located on a tooth profile (tooth 0, drive side, the tooth's centre line is +y).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RootCrackGeometry {
    /// The spec it was made from.
    pub spec: CrackSpec,
    /// Mouth on the drive fillet (m).
    pub mouth: [f64; 2],
    /// Fillet parameter t of the mouth (see [`super::profile::ProfilePoint::param`]).
    pub fillet_param: f64,
    /// Unit direction from the mouth to the tip: (−sin υ, −cos υ).
    pub direction: [f64; 2],
    /// Unit tangent of the fillet at the mouth, pointing up the fillet (towards the flank).
    pub tangent: [f64; 2],
}

impl RootCrackGeometry {
    /// Locates the crack of `spec` on the drive fillet of `profile`.
    pub fn locate(profile: &ToothProfile, spec: &CrackSpec) -> Result<Self> {
        let a = spec.tangent_angle_deg;
        if !(a > 0.0 && a < 90.0) {
            return Err(GeometryError::input(
                "crack.tangent_angle_deg",
                a,
                "must be in (0, 90): the fillet runs from 90° at the root towards the flank",
            ));
        }
        let u = spec.angle_deg;
        if !(u > 0.0 && u <= 90.0) {
            return Err(GeometryError::input(
                "crack.angle_deg",
                u,
                "must be in (0, 90] (the angle to the tooth centre line)",
            ));
        }
        for (n, v) in [
            ("crack.size_m", spec.size_m),
            ("crack.tip_size_m", spec.tip_size_m),
        ] {
            super::error::positive(n, v)?;
        }
        let target = a.to_radians();
        let incl = |t: f64| -> Result<f64> {
            let d = tangent(profile, t)?;
            Ok(d[0].abs().atan2(d[1].abs()))
        };
        let (t0, t1) = (-FRAC_PI_2 + 1e-9, profile.fillet_end);
        let (f0, f1) = (incl(t0)? - target, incl(t1)? - target);
        if f0 * f1 > 0.0 {
            return Err(GeometryError::Infeasible(format!(
                "no point of the fillet has its tangent at {a}° to the centre line (the fillet spans {:.2}° … {:.2}°)",
                incl(t0)?.to_degrees(),
                incl(t1)?.to_degrees()
            )));
        }
        let (mut lo, mut hi) = (t0, t1);
        for _ in 0..200 {
            let m = 0.5 * (lo + hi);
            if (incl(m)? - target) * f0 > 0.0 {
                lo = m;
            } else {
                hi = m;
            }
            if (hi - lo).abs() < 1e-15 {
                break;
            }
        }
        let t = 0.5 * (lo + hi);
        let mouth = profile.fillet_point(t)?;
        let mut tg = tangent(profile, t)?;
        if tg[1] < 0.0 {
            tg = [-tg[0], -tg[1]];
        }
        let ur = u.to_radians();
        Ok(RootCrackGeometry {
            spec: *spec,
            mouth,
            fillet_param: t,
            direction: [-ur.sin(), -ur.cos()],
            tangent: tg,
        })
    }

    /// The crack tip at depth q (m).
    pub fn tip(&self, depth_m: f64) -> [f64; 2] {
        [
            self.mouth[0] + depth_m * self.direction[0],
            self.mouth[1] + depth_m * self.direction[1],
        ]
    }

    /// Distance of the mouth from the tooth centre line (m): the half thickness of the tooth at
    /// the mouth measured perpendicular to the centre line.
    pub fn mouth_half_thickness(&self) -> f64 {
        self.mouth[0]
    }

    /// The depth whose tip reaches the tooth centre line (m): "half the tooth thickness".
    pub fn depth_to_centre_line(&self) -> f64 {
        self.mouth[0] / -self.direction[0]
    }

    /// The distance from the mouth along the crack line to where the line leaves the circle of
    /// radius `radius_m` about the gear centre for the last time (the far crossing), `None`
    /// when the line misses the circle. With the root radius: the chord of the gear body the
    /// crack line runs through, the width of the body along the crack.
    pub fn chord_to_circle(&self, radius_m: f64) -> Option<f64> {
        let (m, d) = (self.mouth, self.direction);
        let b = m[0] * d[0] + m[1] * d[1];
        let c = m[0] * m[0] + m[1] * m[1] - radius_m * radius_m;
        let disc = b * b - c;
        (disc >= 0.0 && radius_m > 0.0).then(|| -b + disc.sqrt())
    }

    /// Polar angle of the mouth from the centre line (rad).
    pub fn mouth_polar_angle(&self) -> f64 {
        polar_angle(self.mouth)
    }

    /// Checks a depth: positive, and the tip inside the tooth (short of the far side).
    pub fn check_depth(&self, depth_m: f64) -> Result<()> {
        if !(depth_m.is_finite() && depth_m > 0.0) {
            return Err(GeometryError::input(
                "crack_depth_m",
                depth_m,
                "must be > 0 (leave it out for a healthy mesh)",
            ));
        }
        if depth_m >= 1.5 * self.depth_to_centre_line() {
            return Err(GeometryError::input(
                "crack_depth_m",
                depth_m,
                format!(
                    "the crack would leave the tooth: its tip reaches the centre line at {:e} m and this model allows 1.5 times that",
                    self.depth_to_centre_line()
                ),
            ));
        }
        Ok(())
    }
}

/// Unit tangent dP/dt of the drive fillet at parameter t (central difference).
fn tangent(profile: &ToothProfile, t: f64) -> Result<[f64; 2]> {
    let h = 1e-7;
    let a = profile.fillet_point(t + h)?;
    let b = profile.fillet_point(t - h)?;
    let d = [a[0] - b[0], a[1] - b[1]];
    let n = d[0].hypot(d[1]);
    if !(n.is_finite() && n > 0.0) {
        return Err(GeometryError::input(
            "fillet parameter",
            t,
            "the fillet has no tangent there",
        ));
    }
    Ok([d[0] / n, d[1] / n])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::gear::{Gear, GearSpec};
    use crate::geometry::profile::norm;

    fn spec() -> CrackSpec {
        CrackSpec {
            tangent_angle_deg: 30.0,
            angle_deg: 45.0,
            size_m: 1e-4,
            tip_size_m: 2e-5,
            cycle_tooth: 0,
        }
    }

    fn profile(z: u32, x: f64) -> ToothProfile {
        let g = Gear::new(GearSpec::new(z, 0.005, 20f64.to_radians(), 0.0, x)).unwrap();
        ToothProfile::generate(&g, 5e-5).unwrap()
    }

    /// The mouth is on the fillet, between root and form circle, and the fillet's tangent there
    /// makes 30° with the centre line (checked on the sampled profile, independently of the
    /// bisection); the crack direction is at υ to the centre line, into the tooth and down.
    #[test]
    fn mouth_is_the_thirty_degree_tangent_point() {
        for (z, x) in [(17, 0.4661), (25, 0.0), (30, 0.2)] {
            let p = profile(z, x);
            let c = RootCrackGeometry::locate(&p, &spec()).unwrap();
            let r = norm(c.mouth);
            assert!(r > p.gear.root_radius && r < p.form_radius, "z {z}: r {r}");
            // neighbours on the sampled fillet around the mouth
            let f = p.segment(crate::geometry::profile::Segment::Fillet);
            let k = (1..f.len())
                .min_by(|&i, &j| {
                    let d = |i: usize| {
                        crate::geometry::profile::dist(f[i - 1].xy, c.mouth)
                            + crate::geometry::profile::dist(f[i].xy, c.mouth)
                    };
                    d(i).total_cmp(&d(j))
                })
                .unwrap();
            let (a, b) = (f[k - 1].xy, f[k].xy);
            let slope = (a[0] - b[0]).abs().atan2((a[1] - b[1]).abs()).to_degrees();
            assert!((slope - 30.0).abs() < 0.5, "z {z}: {slope}°");
            let d = c.direction;
            assert!((d[0].hypot(d[1]) - 1.0).abs() < 1e-15);
            assert!(d[0] < 0.0 && d[1] < 0.0);
            assert!((d[0].abs().atan2(d[1].abs()).to_degrees() - 45.0).abs() < 1e-12);
            let q = c.depth_to_centre_line();
            assert!(c.tip(q)[0].abs() < 1e-15);
            // the far crossing of the root circle lies on it, beyond the centre line
            let w = c.chord_to_circle(p.gear.root_radius).unwrap();
            let e = c.tip(w);
            assert!((e[0].hypot(e[1]) / p.gear.root_radius - 1.0).abs() < 1e-12 && w > q);
            assert!(c.chord_to_circle(1e-4).is_none());
            assert!(c.check_depth(0.5 * q).is_ok());
            assert!(c.check_depth(0.0).is_err() && c.check_depth(2.0 * q).is_err());
        }
    }

    #[test]
    fn bad_specs_name_the_field() {
        let p = profile(17, 0.4661);
        for (f, s) in [
            (
                "tangent_angle_deg",
                CrackSpec {
                    tangent_angle_deg: 95.0,
                    ..spec()
                },
            ),
            (
                "angle_deg",
                CrackSpec {
                    angle_deg: 0.0,
                    ..spec()
                },
            ),
            (
                "tip_size_m",
                CrackSpec {
                    tip_size_m: -1.0,
                    ..spec()
                },
            ),
        ] {
            let e = RootCrackGeometry::locate(&p, &s).unwrap_err().to_string();
            assert!(e.contains(f), "{e}");
        }
    }
}
