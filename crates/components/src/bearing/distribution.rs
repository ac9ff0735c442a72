//! Load distribution over the discrete rolling elements of a radially loaded bearing with
//! clearance (Stribeck 1901; Harris & Kotzalas, *Essential Concepts of Bearing Technology*, 5th
//! ed., ch. 7 "Distribution of internal loading"):
//!
//! roller j at azimuth `ψ_j = 2πj/Z + φ` (φ = 0: a roller on the load line; φ = π/Z: straddling),
//! inner ring displaced by (δ_x, δ_y) relative to the outer ring, axial position δ_a (tapered):
//! `δ_j = (δ_x cos ψ_j + δ_y sin ψ_j − P_d/2) cos α + δ_a sin α`,
//! `Q_j = K_n ⟨δ_j⟩ⁿ`, and equilibrium `F = Σ Q_j cos α (cos ψ_j, sin ψ_j)`, `F_a = Σ Q_j sin α`.
//! For a load along the direction ψ = 0 we solve `F_r(δ_r) = F` by a safeguarded Newton method
//! (F_r is monotone in δ_r), and report the secant F/δ and the 2×2 tangent stiffness
//! `K_t = Σ n K_n δ_j^(n−1) cos²α e_j e_jᵀ`, e_j = (cos ψ_j, sin ψ_j): k along the load and k
//! across it (eqs 33–34 need both).
//!
//! Tapered bearings are taken as one of an adjusted pair: the mating bearing holds δ_a at the
//! value the axial preload gives at zero radial load (a rigid axial adjustment), so the induced
//! thrust is reacted there. α is the (outer) contact angle and the roller is the mean section.

use crate::error::ComponentsError;
use serde::Serialize;
use std::f64::consts::PI;

/// The rolling-element set.
#[derive(Clone, Debug)]
pub struct RollerSet {
    /// Number of rollers Z.
    pub count: usize,
    /// `K_n` of one roller (N/mⁿ).
    pub k_n: f64,
    /// Load–deflection exponent n (10/9 line, 3/2 point contact).
    pub exponent: f64,
    /// Contact angle α (rad).
    pub contact_angle_rad: f64,
    /// Diametral clearance P_d (m).
    pub diametral_clearance_m: f64,
    /// Axial approach δ_a held by the mating bearing (m).
    pub axial_approach_m: f64,
    /// ISO/TS 16281 laminae: the drop of each of the roller's n_s slices below the straight
    /// generator, summed over its two contacts (m); the slice law is
    /// `q_k = (K_n / n_s) ⟨δ − drop_k⟩ⁿ`, `Q = Σ_k q_k`. Empty: one straight roller,
    /// `Q = K_n δⁿ`.
    pub slice_drop_m: Vec<f64>,
}

/// One solved load of the 2-D model: inner-ring force and displacement, tangent matrix.
#[derive(Clone, Debug, Serialize)]
pub struct VecPoint {
    /// Force on the inner ring (N), x and y.
    pub force_n: [f64; 2],
    /// Displacement of the inner ring relative to the outer ring (m).
    pub displacement_m: [f64; 2],
    /// Tangent stiffness dF/du (N/m), [[xx, xy], [yx, yy]].
    pub tangent_n_per_m: [[f64; 2]; 2],
    /// Largest roller load (N).
    pub q_max_n: f64,
    /// Rollers carrying load.
    pub loaded_rollers: usize,
}

/// One point of the load–deflection curve.
#[derive(Clone, Debug, Serialize)]
pub struct RadialPoint {
    pub force_n: f64,
    pub deflection_m: f64,
    /// F / δ (N/m).
    pub secant_n_per_m: f64,
    /// dF/dδ along the load (N/m).
    pub tangent_n_per_m: f64,
    /// Tangent stiffness across the load (N/m).
    pub tangent_across_n_per_m: f64,
    /// Largest roller load (N).
    pub q_max_n: f64,
    /// Rollers carrying load.
    pub loaded_rollers: usize,
}

/// The potential of [`RollerSet::solve_force`] at one displacement.
struct Pot {
    pi: f64,
    g: [f64; 2],
    h: [[f64; 2]; 2],
    qmax: f64,
    loaded: usize,
    /// Round-off floor of |g| (N).
    floor: f64,
    /// Σ |terms| of Π: its round-off is a few ulps of this.
    pi_scale: f64,
}

impl RollerSet {
    /// Roller load Q(δ), dQ/dδ and the stored energy W(δ) = ∫ Q dδ of one roller at normal
    /// approach δ.
    pub fn roller_law(&self, d: f64) -> (f64, f64, f64) {
        let n = self.exponent;
        let one = |k: f64, x: f64| {
            if x > 0.0 {
                let p = x.powf(n - 1.0);
                (k * p * x, n * k * p, k * p * x * x / (n + 1.0))
            } else {
                (0.0, 0.0, 0.0)
            }
        };
        if self.slice_drop_m.is_empty() {
            return one(self.k_n, d);
        }
        let ks = self.k_n / self.slice_drop_m.len() as f64;
        self.slice_drop_m.iter().fold((0.0, 0.0, 0.0), |a, &dr| {
            let b = one(ks, d - dr);
            (a.0 + b.0, a.1 + b.1, a.2 + b.2)
        })
    }

    /// Directions e_j = (sin ψ_j, −cos ψ_j) of the rollers, ψ_j = 2πj/Z + φ from −y.
    fn directions(&self, phase: f64) -> Vec<[f64; 2]> {
        let z = self.count as f64;
        (0..self.count)
            .map(|j| {
                let p = 2.0 * PI * j as f64 / z + phase;
                [p.sin(), -p.cos()]
            })
            .collect()
    }

    /// Potential Π(u) = Σ W(δ_j) − F·u, its gradient and Hessian (the tangent matrix),
    /// (q_max, loaded rollers), and the round-off floor of the gradient at u.
    fn potential(&self, u: [f64; 2], f: [f64; 2], dirs: &[[f64; 2]]) -> Pot {
        let (s, c) = self.contact_angle_rad.sin_cos();
        let mut p = Pot {
            pi: -(f[0] * u[0] + f[1] * u[1]),
            g: [-f[0], -f[1]],
            h: [[0.0; 2]; 2],
            qmax: 0.0,
            loaded: 0,
            floor: 0.0,
            pi_scale: (f[0] * u[0] + f[1] * u[1]).abs(),
        };
        let mut sum_q = 0.0;
        for e in dirs {
            let d = (u[0] * e[0] + u[1] * e[1] - 0.5 * self.diametral_clearance_m) * c
                + self.axial_approach_m * s;
            let (q, dq, w) = self.roller_law(d);
            if q > 0.0 {
                p.loaded += 1;
                p.qmax = p.qmax.max(q);
            }
            sum_q += q;
            p.pi += w;
            p.pi_scale += w;
            for a in 0..2 {
                p.g[a] += q * c * e[a];
                for b in 0..2 {
                    p.h[a][b] += dq * c * c * e[a] * e[b];
                }
            }
        }
        // The force at u is known no better than the round-off of its Z terms and of the
        // approaches (a few ulps of |u| and P_d/2, times the stiffness): below that floor no
        // displacement has a smaller residual, and a solver demanding it cannot converge.
        let ulen = (u[0] * u[0] + u[1] * u[1]).sqrt()
            + 0.5 * self.diametral_clearance_m.abs()
            + (self.axial_approach_m * s).abs();
        p.floor = 16.0 * f64::EPSILON * (sum_q + (p.h[0][0] + p.h[1][1]) * ulen);
        // Π inherits the approaches' round-off times the roller forces.
        p.pi_scale += sum_q * c * ulen;
        p
    }

    /// Solves the inner ring's displacement under `force` (N, x and y) with the rollers at
    /// phase φ from −y: the minimum of the convex potential Π (damped Newton with a
    /// Levenberg term where the Hessian is singular — no roller or one roller in contact — and
    /// a backtracking line search). `what` names the bearing. The roller kinematics and
    /// equilibrium are Harris & Kotzalas 2007's (module doc).
    pub fn solve_force(
        &self,
        force: [f64; 2],
        phase: f64,
        what: &str,
    ) -> Result<VecPoint, ComponentsError> {
        let fmag = (force[0] * force[0] + force[1] * force[1]).sqrt();
        if !(fmag.is_finite() && fmag > 0.0) {
            return Err(ComponentsError::input(
                what,
                format!("force must be finite and non-zero, got {force:?} N"),
            ));
        }
        self.check(what)?;
        if !phase.is_finite() {
            return Err(ComponentsError::input(
                what,
                format!("roller phase must be finite, got {phase} rad"),
            ));
        }
        let dirs = self.directions(phase);
        let c = self.contact_angle_rad.cos();
        // Start: along the force, just past the clearance still open (P_d/2 less what the
        // axial approach has taken up: a preloaded tapered set has none left), by the
        // single-roller estimate.
        let q1 = fmag / (self.count as f64 * c) * 4.0;
        let d1 = (q1 / self.k_n).powf(1.0 / self.exponent) / c.max(1e-3);
        let gap =
            0.5 * self.diametral_clearance_m - self.axial_approach_m * self.contact_angle_rad.tan();
        let mut r = gap.max(0.0) + d1;
        let e = [force[0] / fmag, force[1] / fmag];
        let mut u = [r * e[0], r * e[1]];
        // Scale of stiffness for the Levenberg term.
        let kref = fmag / d1.max(1e-15);
        let mut res = f64::MAX;
        let mut p = self.potential(u, force, &dirs);
        for _ in 0..500 {
            let Pot { pi, g, h, .. } = p;
            res = (g[0] * g[0] + g[1] * g[1]).sqrt();
            // Converged: the residual at 1e-10 of the force (tests/bearing_properties.rs asks
            // ≤ 1e-9), or at the force's own round-off floor where the rollers carry far more
            // than |F| (an interference, a preload).
            if res <= 1e-10 * fmag + p.floor {
                return Ok(VecPoint {
                    force_n: force,
                    displacement_m: u,
                    tangent_n_per_m: h,
                    q_max_n: p.qmax,
                    loaded_rollers: p.loaded,
                });
            }
            // Levenberg term: 1e-9 of the stiffness. (It was 1e-6: where one roller carries the
            // ring and the force is a hair off its line, the ring must slide microns along the
            // clearance to the next roller, and 1e-6 of one roller's stiffness made that 1000
            // steps of nanometres: no convergence on a valid input.)
            let mu = 1e-9 * (kref + h[0][0] + h[1][1]);
            let (a, b, d) = (h[0][0] + mu, h[0][1], h[1][1] + mu);
            let det = a * d - b * b;
            let step = if det > 0.0 {
                [-(d * g[0] - b * g[1]) / det, -(a * g[1] - b * g[0]) / det]
            } else {
                [-g[0] / kref, -g[1] / kref]
            };
            let mut t = 1.0;
            let mut ok = false;
            let gs = g[0] * step[0] + g[1] * step[1];
            for _ in 0..60 {
                let v = [u[0] + t * step[0], u[1] + t * step[1]];
                let pv = self.potential(v, force, &dirs);
                // Armijo on Π; where Π's change is below its round-off (near the minimum Π
                // decreases by res²/k, which is far below the ulps of Π long before res is
                // small: the old line search stalled there and returned residuals up to 1e-6
                // |F|, or failed), a step that lowers the residual is taken instead.
                let flat = (pv.pi - pi).abs() <= 64.0 * f64::EPSILON * p.pi_scale.max(pv.pi_scale);
                let rv = (pv.g[0] * pv.g[0] + pv.g[1] * pv.g[1]).sqrt();
                if pv.pi <= pi + 1e-4 * t * gs || (flat && rv < res) {
                    u = v;
                    p = pv;
                    ok = true;
                    break;
                }
                t *= 0.5;
            }
            if !ok {
                // No descent: restart farther out along the force.
                r *= 2.0;
                u = [r * e[0], r * e[1]];
                p = self.potential(u, force, &dirs);
            }
        }
        Err(ComponentsError::NoConvergence {
            what: format!("{what}: displacement under {force:?} N"),
            iterations: 500,
            residual: res,
        })
    }

    /// Checks the set's data: `what` names the bearing. A NaN or a non-positive stiffness
    /// otherwise ran the solvers to their iteration limit or returned NaN results.
    pub fn check(&self, what: &str) -> Result<(), ComponentsError> {
        if self.count < 3 {
            return Err(ComponentsError::input(
                what,
                format!(
                    "roller count {} : at least 3 rollers are needed to hold the ring in every radial direction",
                    self.count
                ),
            ));
        }
        let a = self.contact_angle_rad;
        for (name, v, ok) in [
            ("roller stiffness K_n (N/m^n)", self.k_n, self.k_n > 0.0),
            (
                "load-deflection exponent n",
                self.exponent,
                self.exponent >= 1.0,
            ),
            (
                "contact angle (rad)",
                a,
                (0.0..0.5 * PI * (1.0 - 1e-6)).contains(&a),
            ),
            ("diametral clearance (m)", self.diametral_clearance_m, true),
            ("axial approach (m)", self.axial_approach_m, true),
        ] {
            if !(v.is_finite() && ok) {
                return Err(ComponentsError::input(
                    what,
                    format!(
                        "{name} = {v}: expected finite{}",
                        match name.chars().next() {
                            Some('r') => " and positive",
                            Some('l') => " and >= 1",
                            Some('c') => ", in [0, pi/2)",
                            _ => "",
                        }
                    ),
                ));
            }
        }
        if let Some(k) = self.slice_drop_m.iter().position(|d| !d.is_finite()) {
            return Err(ComponentsError::input(
                what,
                format!(
                    "lamina {k}'s profile drop is {}: expected finite",
                    self.slice_drop_m[k]
                ),
            ));
        }
        Ok(())
    }

    fn angles(&self, phase: f64) -> impl Iterator<Item = f64> + '_ {
        let z = self.count as f64;
        (0..self.count).map(move |j| 2.0 * PI * j as f64 / z + phase)
    }

    /// Normal approach of the roller at ψ for a radial displacement δ_r along ψ = 0.
    fn approach(&self, dr: f64, psi: f64) -> f64 {
        let (s, c) = self.contact_angle_rad.sin_cos();
        (dr * psi.cos() - 0.5 * self.diametral_clearance_m) * c + self.axial_approach_m * s
    }

    /// Radial force F_r(δ_r) along ψ = 0 and its derivative.
    pub fn radial_force(&self, dr: f64, phase: f64) -> (f64, f64) {
        let c = self.contact_angle_rad.cos();
        let (mut f, mut df) = (0.0, 0.0);
        for psi in self.angles(phase) {
            let (q, dq, _) = self.roller_law(self.approach(dr, psi));
            f += q * c * psi.cos();
            df += dq * c * c * psi.cos().powi(2);
        }
        (f, df)
    }

    /// Solves `F_r(δ_r) = force_n` and returns the curve point; `what` names the bearing.
    pub fn solve(
        &self,
        force_n: f64,
        phase: f64,
        what: &str,
    ) -> Result<RadialPoint, ComponentsError> {
        if !(force_n.is_finite() && force_n > 0.0) {
            return Err(ComponentsError::input(
                what,
                format!("radial force must be positive, got {force_n} N"),
            ));
        }
        self.check(what)?;
        if !phase.is_finite() {
            return Err(ComponentsError::input(
                what,
                format!("roller phase must be finite, got {phase} rad"),
            ));
        }
        // Bracket: lo has F < target (the clearance edge; or no deflection at all where an axial
        // preload has already taken the clearance up: F_r(0) = 0, every roller equally loaded),
        // hi has F > target.
        let c = self.contact_angle_rad.cos();
        let mut lo = 0.5 * self.diametral_clearance_m.max(0.0);
        if self.radial_force(lo, phase).0 >= force_n {
            lo = 0.0;
        }
        let qmax = 5.0 * force_n / (self.count as f64 * c); // generous Stribeck bound
        let mut hi = lo + (qmax / self.k_n).powf(1.0 / self.exponent) / c.max(1e-3) * 2.0 + 1e-12;
        let mut grow = 0;
        while self.radial_force(hi, phase).0 < force_n {
            hi *= 2.0;
            grow += 1;
            if grow > 200 {
                return Err(ComponentsError::NoConvergence {
                    what: format!("{what}: bracketing the radial deflection"),
                    iterations: grow,
                    residual: force_n,
                });
            }
        }
        let mut x = hi;
        let mut res = f64::MAX;
        let mut iterations = 0;
        for it in 0..200 {
            iterations = it + 1;
            let (f, df) = self.radial_force(x, phase);
            res = f - force_n;
            // The force's round-off floor at x (the rollers' forces and their approaches'
            // ulps): with an interference or a preload the rollers carry far more than a light
            // asked force, which could then never be met to 1e-12 of itself (no convergence on
            // a valid input).
            let floor = self.radial_floor(x, phase, df);
            if res.abs() <= 1e-12 * force_n + floor {
                return self.symmetric_point(x, phase, force_n, floor, what);
            }
            if res > 0.0 {
                hi = x;
            } else {
                lo = x;
            }
            let newton = if df > 0.0 { x - res / df } else { f64::NAN };
            x = if newton > lo && newton < hi {
                newton
            } else {
                0.5 * (lo + hi)
            };
            if (hi - lo) <= 1e-15 * hi && it > 5 {
                // The bracket has closed: a root only if the force is met there too (a bracket
                // that never held the root closes on its end with the wrong force).
                if res.abs() <= 1e-10 * force_n + floor {
                    return self.symmetric_point(x, phase, force_n, floor, what);
                }
                break;
            }
        }
        Err(ComponentsError::NoConvergence {
            what: format!("{what}: radial deflection at {force_n} N"),
            iterations,
            residual: res,
        })
    }

    /// 16 ulps of the terms of F_r at `dr`: Σ Q_j and the stiffness times the approaches' size.
    fn radial_floor(&self, dr: f64, phase: f64, df: f64) -> f64 {
        let sum_q: f64 = self
            .angles(phase)
            .map(|psi| self.roller_law(self.approach(dr, psi)).0)
            .sum();
        let len = dr.abs()
            + 0.5 * self.diametral_clearance_m.abs()
            + (self.axial_approach_m * self.contact_angle_rad.sin()).abs();
        16.0 * f64::EPSILON * (sum_q + df * len)
    }

    /// The point at the root `dr` of F_r, if the ring is in equilibrium across the load too.
    /// The 1-D solve moves the ring along ψ = 0 only; that is the free ring's answer only where
    /// the rollers are symmetric about the load line (φ = kπ/Z). At any other phase the rollers
    /// push the ring across the load and the returned point was silently a guided ring's.
    fn symmetric_point(
        &self,
        dr: f64,
        phase: f64,
        force_n: f64,
        floor: f64,
        what: &str,
    ) -> Result<RadialPoint, ComponentsError> {
        let c = self.contact_angle_rad.cos();
        let across: f64 = self
            .angles(phase)
            .map(|psi| self.roller_law(self.approach(dr, psi)).0 * c * psi.sin())
            .sum();
        if across.abs() > 1e-9 * force_n + floor {
            return Err(ComponentsError::input(
                what,
                format!(
                    "roller phase {phase} rad is not symmetric about the load line (expected k·π/Z, Z = {}): at {force_n} N the rollers push the ring across the load by {across:.3e} N, which the radial solve does not balance; use solve_force",
                    self.count
                ),
            ));
        }
        Ok(self.point(dr, phase))
    }

    /// The curve point at radial deflection `dr`.
    pub fn point(&self, dr: f64, phase: f64) -> RadialPoint {
        let c = self.contact_angle_rad.cos();
        let (f, df) = self.radial_force(dr, phase);
        let (mut across, mut qmax, mut loaded) = (0.0, 0.0f64, 0);
        for psi in self.angles(phase) {
            let (q, dq, _) = self.roller_law(self.approach(dr, psi));
            if q > 0.0 {
                qmax = qmax.max(q);
                loaded += 1;
                across += dq * c * c * psi.sin().powi(2);
            }
        }
        RadialPoint {
            force_n: f,
            deflection_m: dr,
            secant_n_per_m: f / dr,
            tangent_n_per_m: df,
            tangent_across_n_per_m: across,
            q_max_n: qmax,
            loaded_rollers: loaded,
        }
    }
}

impl RollerSet {
    /// δ_a for an axial preload `fa` at zero radial load with this set's own roller law (every
    /// roller equally loaded, `Q(δ₀) = F_a / (Z sin α)`, δ_a = (δ₀ + (P_d/2) cos α) / sin α).
    /// For straight rollers this is [`preload_axial_approach`]; profiled (laminae) rollers carry
    /// less at the same approach, and the straight roller's approach gave them a fraction of the
    /// asked preload (ISO-profiled 33208: 75 N of 500 N, 0 of 1 N).
    pub fn preload_approach(&self, fa: f64) -> f64 {
        let (s, c) = self.contact_angle_rad.sin_cos();
        // No preload: no axial adjustment, the clearance as given (see preload_axial_approach).
        if s <= 0.0 || self.count == 0 || fa.is_nan() || fa <= 0.0 {
            return 0.0;
        }
        let q0 = fa.max(0.0) / (self.count as f64 * s);
        // Q is monotone in δ; Σ_k (K/n_s) ⟨δ − drop_k⟩ⁿ ≥ K (δ − max drop)ⁿ brackets the root.
        let top = self.slice_drop_m.iter().cloned().fold(0.0, f64::max);
        let (mut lo, mut hi) = (0.0, top + (q0 / self.k_n).powf(1.0 / self.exponent));
        if q0 > 0.0 {
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if mid <= lo || mid >= hi {
                    break;
                }
                if self.roller_law(mid).0 < q0 {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
        }
        (hi + 0.5 * self.diametral_clearance_m * c) / s
    }
}

/// δ_a for an axial preload `fa` at zero radial load (every roller equally loaded).
pub fn preload_axial_approach(
    count: usize,
    k_n: f64,
    exponent: f64,
    contact_angle_rad: f64,
    diametral_clearance_m: f64,
    fa: f64,
) -> f64 {
    let (s, c) = contact_angle_rad.sin_cos();
    // No preload: the pair is not adjusted and keeps the clearance P_d as given (end play for
    // P_d > 0, an interference fit for P_d < 0). This returned (P_d/2) cos α / sin α, the
    // approach that closes the clearance exactly, so a tapered set's P_d had no effect at all
    // without a preload (30 µm of clearance solved as zero end play, silently). A preload
    // F_a > 0 takes the clearance up first, whatever it is, then loads every roller.
    if s <= 0.0 || fa.is_nan() || fa <= 0.0 {
        return 0.0;
    }
    let q = fa / (count as f64 * s);
    ((q / k_n).powf(1.0 / exponent) + 0.5 * diametral_clearance_m * c) / s
}
