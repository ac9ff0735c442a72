//! Couplings of a group of nodes to a reference point, and DOFs in a cylindrical frame.
//!
//! - Rigid (CalculiX `*RIGID BODY`): every node moves with the reference point,
//!   `u_i = u_ref + θ_ref × (x_i − x_ref)`.
//! - Distributing (CalculiX `*DISTRIBUTING COUPLING`, Abaqus "continuum distributing"): the
//!   reference point follows the weighted least-squares rigid motion of the nodes, with the
//!   consistent area weights `w_i = ∫ N_i dA` of the group's facets:
//!   `θ_ref = A⁻¹ Σ w_i (r_i × u_i)`, `A = Σ w_i (|r_i|² I − r_i r_iᵀ)`, `r_i = x_i − x_c`,
//!   `u_ref = Σ w_i u_i / W + θ_ref × (x_ref − x_c)`, with `x_c` the weighted centroid.
//!   A force on the reference point then reaches the nodes as `w_i`-weighted forces, and a
//!   torque as the linear shear flow `τ ∝ (A⁻¹ M) × r` — the surface itself stays free to warp.

use crate::constraints::Constraint;
use crate::error::FemError;
use crate::geometry::{cross, dot, norm, sub};
use crate::loads::facet_weights;
use crate::model::{Model, RefPoint};
use serde::{Deserialize, Serialize};

/// Kind of coupling.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CouplingKind {
    /// The group moves rigidly with the reference point.
    Rigid,
    /// The reference point follows the group's weighted mean motion.
    Distributing,
}

/// Components of a cylindrical frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CylindricalComponent {
    /// Away from the axis.
    Radial,
    /// Around the axis (axis × radial).
    Tangential,
    /// Along the axis.
    Axial,
}

impl Model<'_> {
    /// Couples group `group` to a new reference point at `point`; returns its index.
    pub fn couple(
        &mut self,
        name: &str,
        group: &str,
        kind: CouplingKind,
        point: [f64; 3],
    ) -> Result<usize, FemError> {
        let d = self.dim();
        let dims: Vec<u8> = match kind {
            CouplingKind::Rigid => (0..d as u8).collect(),
            CouplingKind::Distributing => vec![d as u8 - 1],
        };
        if !point.iter().all(|x| x.is_finite()) {
            return Err(FemError::Input(format!(
                "coupling '{name}': the reference point {point:?} m is not made of finite numbers"
            )));
        }
        let g = self.group(group, &dims, "a coupling")?;
        let nodes = self.group_nodes(g)?;
        let k = self.refs.len();
        self.refs.push(RefPoint {
            name: name.into(),
            point,
            kind,
            nodes: nodes.clone(),
            constraint_range: 0..0,
        });
        let start = self.coupling_constraints.len();
        let origin = format!("coupling '{name}'");
        let base = self.ref_dof(k, 0);
        let r = move |c: usize| base + c;
        let rot = move |c: usize| if d == 3 { base + 3 + c } else { base + 2 };
        match kind {
            CouplingKind::Rigid => {
                for &n in &nodes {
                    let x = sub(self.mesh.nodes[n], point);
                    for c in 0..d {
                        // u_ic − u_rc − (θ × x)_c = 0
                        let mut terms = vec![(self.node_dof(n, c), 1.0), (r(c), -1.0)];
                        if d == 3 {
                            let (a, b) = ((c + 1) % 3, (c + 2) % 3);
                            terms.push((rot(a), -x[b]));
                            terms.push((rot(b), x[a]));
                        } else {
                            terms.push((rot(0), if c == 0 { x[1] } else { -x[0] }));
                        }
                        self.coupling_constraints.push(Constraint {
                            terms,
                            rhs: 0.0,
                            prefer: Some(self.node_dof(n, c)),
                            origin: origin.clone(),
                        });
                    }
                }
            }
            CouplingKind::Distributing => {
                let w = facet_weights(self, g, &nodes)?;
                let wsum: f64 = w.iter().sum();
                let mut xc = [0.0; 3];
                for (i, &n) in nodes.iter().enumerate() {
                    for c in 0..3 {
                        xc[c] += w[i] * self.mesh.nodes[n][c] / wsum;
                    }
                }
                let rs: Vec<[f64; 3]> =
                    nodes.iter().map(|&n| sub(self.mesh.nodes[n], xc)).collect();
                let ainv = inertia_inverse(d, &w, &rs).ok_or_else(|| {
                    FemError::Input(format!(
                        "coupling '{name}': the nodes of group '{group}' lie on a line, so their rotation is undefined"
                    ))
                })?;
                // Rotation rows: θ_c − Σ_i w_i (A⁻¹ [r_i]×)_{c k} u_ik = 0.
                let nrot = if d == 3 { 3 } else { 1 };
                for c in 0..nrot {
                    let mut terms = vec![(rot(c), 1.0)];
                    for (i, &n) in nodes.iter().enumerate() {
                        let ri = rs[i];
                        if d == 3 {
                            // [r]× = [[0, −r_z, r_y], [r_z, 0, −r_x], [−r_y, r_x, 0]]
                            let rx = [
                                [0.0, -ri[2], ri[1]],
                                [ri[2], 0.0, -ri[0]],
                                [-ri[1], ri[0], 0.0],
                            ];
                            for kk in 0..3 {
                                let coef: f64 = (0..3).map(|m| ainv[c][m] * rx[m][kk]).sum();
                                terms.push((self.node_dof(n, kk), -w[i] * coef));
                            }
                        } else {
                            terms.push((self.node_dof(n, 0), w[i] * ri[1] * ainv[0][0]));
                            terms.push((self.node_dof(n, 1), -w[i] * ri[0] * ainv[0][0]));
                        }
                    }
                    self.coupling_constraints.push(Constraint {
                        terms,
                        rhs: 0.0,
                        prefer: Some(rot(c)),
                        origin: origin.clone(),
                    });
                }
                // Translation rows: u_rc − Σ w_i u_ic / W − (θ × (x_ref − x_c))_c = 0.
                let arm = sub(point, xc);
                for c in 0..d {
                    let mut terms = vec![(r(c), 1.0)];
                    for (i, &n) in nodes.iter().enumerate() {
                        terms.push((self.node_dof(n, c), -w[i] / wsum));
                    }
                    if d == 3 {
                        let (a, b) = ((c + 1) % 3, (c + 2) % 3);
                        terms.push((rot(a), -arm[b]));
                        terms.push((rot(b), arm[a]));
                    } else {
                        terms.push((rot(0), if c == 0 { arm[1] } else { -arm[0] }));
                    }
                    self.coupling_constraints.push(Constraint {
                        terms,
                        rhs: 0.0,
                        prefer: Some(r(c)),
                        origin: origin.clone(),
                    });
                }
            }
        }
        self.refs[k].constraint_range = start..self.coupling_constraints.len();
        Ok(k)
    }

    /// Fixes components `comps` (indices into [`Model::ref_components`]) of reference point `k`.
    pub fn fix_ref(&mut self, k: usize, comps: &[usize]) -> Result<(), FemError> {
        for &c in comps {
            if c >= self.ref_dofs() {
                return Err(FemError::Input(format!(
                    "reference point component {c} does not exist"
                )));
            }
            let dof = self.ref_dof(k, c);
            self.ref_constraints.push(Constraint {
                terms: vec![(dof, 1.0)],
                rhs: 0.0,
                prefer: Some(dof),
                origin: format!("fix of coupling '{}'", self.refs[k].name),
            });
        }
        Ok(())
    }

    /// Fixes components of every node of group `name` in the cylindrical frame of the axis
    /// through `point` along `axis` (3-D only): a bearing seat held radially is
    /// `&[CylindricalComponent::Radial]`.
    pub fn fix_cylindrical(
        &mut self,
        name: &str,
        point: [f64; 3],
        axis: [f64; 3],
        comps: &[CylindricalComponent],
    ) -> Result<(), FemError> {
        if self.dim() != 3 {
            return Err(FemError::Input(format!(
                "fix '{name}': cylindrical frames need a 3-D analysis"
            )));
        }
        if !axis.iter().chain(&point).all(|x| x.is_finite()) {
            return Err(FemError::Input(format!(
                "fix '{name}': the axis {axis:?} through {point:?} m is not made of finite numbers"
            )));
        }
        let la = norm(axis);
        if la == 0.0 {
            return Err(FemError::Input(format!(
                "fix '{name}': the axis {axis:?} has zero length"
            )));
        }
        let a = [axis[0] / la, axis[1] / la, axis[2] / la];
        let g = self.group(name, &[0, 1, 2], "a cylindrical support")?;
        let nodes = self.group_nodes(g)?;
        let mut dofs = Vec::new();
        for n in nodes {
            let x = sub(self.mesh.nodes[n], point);
            let along = dot(x, a);
            let radial = [
                x[0] - along * a[0],
                x[1] - along * a[1],
                x[2] - along * a[2],
            ];
            let rr = norm(radial);
            if rr < 1e-9 * norm(x).max(1e-12) {
                return Err(FemError::Input(format!(
                    "fix '{name}': node {} lies on the axis, where the radial direction is undefined",
                    self.mesh.node_tags[n]
                )));
            }
            let er = [radial[0] / rr, radial[1] / rr, radial[2] / rr];
            let et = cross(a, er);
            for comp in comps {
                let e = match comp {
                    CylindricalComponent::Radial => er,
                    CylindricalComponent::Tangential => et,
                    CylindricalComponent::Axial => a,
                };
                let terms: Vec<(usize, f64)> =
                    (0..3).map(|c| (self.node_dof(n, c), e[c])).collect();
                dofs.extend((0..3).map(|c| self.node_dof(n, c)));
                self.node_constraints.push(Constraint {
                    terms,
                    rhs: 0.0,
                    prefer: None,
                    origin: format!("fix '{name}'"),
                });
            }
        }
        dofs.sort_unstable();
        dofs.dedup();
        self.fixed_groups.push((name.to_string(), dofs));
        Ok(())
    }
}

/// Inverse of the weighted inertia tensor `A = Σ w_i (|r_i|² I − r_i r_iᵀ)` (3-D) or
/// `Σ w_i |r_i|²` (2-D, in `[0][0]`); `None` when singular.
fn inertia_inverse(d: usize, w: &[f64], rs: &[[f64; 3]]) -> Option<[[f64; 3]; 3]> {
    if d == 2 {
        let a: f64 = w
            .iter()
            .zip(rs)
            .map(|(w, r)| w * (r[0] * r[0] + r[1] * r[1]))
            .sum();
        return (a > 0.0).then(|| [[1.0 / a, 0.0, 0.0], [0.0; 3], [0.0; 3]]);
    }
    let mut a = nalgebra::Matrix3::<f64>::zeros();
    for (wi, r) in w.iter().zip(rs) {
        let rr = dot(*r, *r);
        for i in 0..3 {
            for j in 0..3 {
                a[(i, j)] += wi * ((if i == j { rr } else { 0.0 }) - r[i] * r[j]);
            }
        }
    }
    let scale = a.trace().abs();
    let eig = a.symmetric_eigenvalues();
    if eig.min() <= 1e-10 * scale {
        return None;
    }
    let inv = a.try_inverse()?;
    Some([
        [inv[(0, 0)], inv[(0, 1)], inv[(0, 2)]],
        [inv[(1, 0)], inv[(1, 1)], inv[(1, 2)]],
        [inv[(2, 0)], inv[(2, 1)], inv[(2, 2)]],
    ])
}
