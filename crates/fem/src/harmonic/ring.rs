//! A distributing coupling of a surface of revolution in harmonic form.
//!
//! The 3-D coupling of [`crate::coupling`] is the area-weighted least-squares rigid motion of the
//! surface: `θ_ref = A⁻¹ ∫ r × u dA`, `A = ∫ (|r|² I − r rᵀ) dA`,
//! `u_ref = ∫ u dA / ∫ dA + θ_ref × (x_ref − x_c)`, `r = x − x_c`, whose sums over nodes with
//! `w_i = ∫ N_i dA` are a nodal quadrature of these integrals. Here the integrals are taken
//! exactly, over θ analytically and along the half-section's edges with Gauss points, of the
//! interpolated harmonic field ([`super`]'s convention). With `ds` along the edges,
//! `x_c = (0, 0, z_c)`, `z_c = ∫ z r ds / ∫ r ds`, `ζ = z − z_c`:
//! - n = 0: axial translation `u_z = ∫ W r ds / ∫ r ds`; rotation about z
//!   `θ_z = ∫ V r² ds / ∫ r³ ds`;
//! - n = 1: rotation about y `θ_y = ∫ [ζ (U − V) − r W] r ds / ∫ (r² + 2 ζ²) r ds`; translation
//!   along x of the reference point at z_ref: `u_x = ∫ (U − V) r ds / (2 ∫ r ds) + θ_y (z_ref − z_c)`
//!
//! (for n = 1, ∫u_x dθ = π (U − V), ∫(r × u)_y dθ = π [ζ (U − V) − r W],
//! A_yy = ∫ (π r² + 2π ζ²) r ds; A's off-diagonal terms vanish on a surface of revolution).
//! A load on the reference point is the functional's gradient times the load (work-conjugate:
//! for θ_z the consistent nodal load of the linear shear flow τ ∝ r), a held component is the
//! functional set to zero.

use super::system::Functional;
use super::{Section, U, V, W};
use crate::error::FemError;
use crate::quadrature::gauss_line;
use std::collections::BTreeMap;

/// Edge integrals of a surface of revolution.
#[derive(Clone, Debug)]
pub struct Ring {
    /// Per node: (∫ N r ds, ∫ N r² ds, ∫ N ζ r ds), in ascending node order.
    pub nodes: Vec<(usize, [f64; 3])>,
    /// ∫ r ds (m²).
    pub area: f64,
    /// ∫ r³ ds (m⁴).
    pub polar: f64,
    /// ∫ (r² + 2ζ²) r ds (m⁴).
    pub tilt_inertia: f64,
    /// z of the centroid (m).
    pub z_c: f64,
}

/// Shape values and derivatives of a line2 / line3 edge (`[end, end, middle]`) at t ∈ [−1, 1].
fn edge_shape(k: usize, t: f64) -> Option<(Vec<f64>, Vec<f64>)> {
    match k {
        3 => Some((
            vec![0.5 * t * (t - 1.0), 0.5 * t * (t + 1.0), 1.0 - t * t],
            vec![t - 0.5, t + 0.5, -2.0 * t],
        )),
        2 => Some((vec![0.5 * (1.0 - t), 0.5 * (1.0 + t)], vec![-0.5, 0.5])),
        _ => None,
    }
}

impl Ring {
    /// The surface revolved from `edges` (Distributing coupling, ring form: the module doc's
    /// integrals) (each `[end, end, middle]` for line3, or `[a, b]`),
    /// `what` naming it in errors.
    pub fn new(section: &Section, edges: &[Vec<usize>], what: &str) -> Result<Ring, FemError> {
        // Gauss points: (edge nodes, shape values, r, z, weight·ds).
        let mut pts = Vec::new();
        for e in edges {
            if e.iter().any(|&n| n >= section.nodes.len()) {
                return Err(FemError::Input(format!(
                    "{what}: edge {e:?} names a node beyond the {} of the section",
                    section.nodes.len()
                )));
            }
            for &(xi, w) in gauss_line(3) {
                let (n, dn) = edge_shape(e.len(), xi[0]).ok_or_else(|| {
                    FemError::Input(format!(
                        "{what}: an edge of {} nodes (expected 2 or 3)",
                        e.len()
                    ))
                })?;
                let (mut r, mut z, mut dr, mut dz) = (0.0, 0.0, 0.0, 0.0);
                for a in 0..e.len() {
                    let x = section.nodes[e[a]];
                    r += n[a] * x[0];
                    z += n[a] * x[1];
                    dr += dn[a] * x[0];
                    dz += dn[a] * x[1];
                }
                pts.push((e.clone(), n, r, z, w * dr.hypot(dz)));
            }
        }
        let area: f64 = pts.iter().map(|p| p.2 * p.4).sum();
        if !(area > 0.0 && area.is_finite()) {
            return Err(FemError::Input(format!(
                "{what}: the surface has no area (no edge off the axis)"
            )));
        }
        let z_c = pts.iter().map(|p| p.3 * p.2 * p.4).sum::<f64>() / area;
        let mut acc = BTreeMap::<usize, [f64; 3]>::new();
        let (mut polar, mut tilt_inertia) = (0.0, 0.0);
        for (e, n, r, z, ds) in &pts {
            let zeta = z - z_c;
            polar += r.powi(3) * ds;
            tilt_inertia += (r * r + 2.0 * zeta * zeta) * r * ds;
            for a in 0..e.len() {
                let v = acc.entry(e[a]).or_default();
                v[0] += n[a] * r * ds;
                v[1] += n[a] * r * r * ds;
                v[2] += n[a] * zeta * r * ds;
            }
        }
        Ok(Ring {
            nodes: acc.into_iter().collect(),
            area,
            polar,
            tilt_inertia,
            z_c,
        })
    }

    /// n = 0: the mean axial translation u_z.
    pub fn axial(&self) -> Functional {
        Functional::new(
            self.nodes
                .iter()
                .map(|&(n, c)| (3 * n + W, c[0] / self.area))
                .collect(),
        )
    }

    /// n = 0: the rotation θ_z about the axis.
    pub fn twist(&self) -> Functional {
        Functional::new(
            self.nodes
                .iter()
                .map(|&(n, c)| (3 * n + V, c[1] / self.polar))
                .collect(),
        )
    }

    /// n = 1: the rotation θ_y (the tilt that comes with loads along x).
    pub fn tilt(&self) -> Functional {
        let a = self.tilt_inertia;
        let mut t = Vec::with_capacity(3 * self.nodes.len());
        for &(n, c) in &self.nodes {
            t.push((3 * n + U, c[2] / a));
            t.push((3 * n + V, -c[2] / a));
            t.push((3 * n + W, -c[1] / a));
        }
        Functional::new(t)
    }

    /// n = 1: the translation u_x of the reference point at height `z_ref` (m).
    pub fn lateral(&self, z_ref: f64) -> Functional {
        let mut t = Vec::with_capacity(5 * self.nodes.len());
        for &(n, c) in &self.nodes {
            t.push((3 * n + U, c[0] / (2.0 * self.area)));
            t.push((3 * n + V, -c[0] / (2.0 * self.area)));
        }
        let arm = z_ref - self.z_c;
        t.extend(self.tilt().terms.iter().map(|&(d, c)| (d, c * arm)));
        Functional::new(t)
    }
}
