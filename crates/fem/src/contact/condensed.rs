//! The contact problem condensed to the contact DOFs (see [`super`]): the compliance
//! `C = B K⁻¹ Bᵀ`, the free gaps, the floating bodies' G, and the full field `u0 + K⁻¹ Bᵀ λ`
//! (plus the rigid translations) from the active-set solution.

use super::{
    active_set, mortar, node_to_segment, ContactFormulation, ContactPair, ContactPoint,
    ContactSettings, ContactSolution, FloatingBody,
};
use crate::assembly::System;
use crate::error::FemError;
use crate::loads::LoadCase;
use crate::model::Model;
use crate::solver::Factor;

/// B row of a contact point as (full DOF, coefficient).
fn b_row(model: &Model, c: &ContactPoint) -> Vec<(usize, f64)> {
    c.row
        .iter()
        .flat_map(|&(k, v)| [(model.node_dof(k, 0), v[0]), (model.node_dof(k, 1), v[1])])
        .collect()
}

/// Effect on contact `c`'s gap of a unit translation `d` of the body with the sorted nodes `ns`.
fn rigid_coefficient(c: &ContactPoint, ns: &[usize], d: [f64; 2]) -> f64 {
    if c.mortar {
        // Exact for any row: u_k = d on the body's nodes.
        return c
            .row
            .iter()
            .filter(|(k, _)| ns.binary_search(k).is_ok())
            .map(|(_, v)| v[0] * d[0] + v[1] * d[1])
            .sum();
    }
    // Node-to-segment: +n for the slave node, −Σ N_a n = −n (taken exactly) for a master
    // segment on the body.
    let mut w = 0.0;
    if ns.binary_search(&c.node).is_ok() {
        w += 1.0;
    }
    if c.row[1..].iter().all(|(m, _)| ns.binary_search(m).is_ok()) {
        w -= 1.0;
    }
    w * (c.normal[0] * d[0] + c.normal[1] * d[1])
}

/// The contact problem condensed to the contact DOFs (and the floating bodies' translations).
pub(super) struct Condensed<'a> {
    system: &'a System,
    factor: &'a Factor,
    rows: Vec<Vec<(usize, f64)>>,
    points: Vec<ContactPoint>,
    /// Compliance C.
    cm: nalgebra::DMatrix<f64>,
    /// G (n_c × 2 n_b).
    gm: nalgebra::DMatrix<f64>,
    /// Free gaps.
    gf: Vec<f64>,
    /// Displacements under the external load alone.
    u0: Vec<f64>,
    /// Node sets of the floating bodies.
    body_nodes: Vec<Vec<usize>>,
    /// The translation unknowns: (body, direction) per column of G.
    columns: Vec<(usize, [f64; 2])>,
    /// Body name of each column (messages).
    column_names: Vec<String>,
    dim: usize,
}

impl<'a> Condensed<'a> {
    pub(super) fn new(
        model: &Model,
        system: &'a System,
        factor: &'a Factor,
        case: &LoadCase,
        pairs: &[ContactPair],
        bodies: &[FloatingBody],
        formulation: ContactFormulation,
    ) -> Result<Condensed<'a>, FemError> {
        if model.dim() != 2 {
            return Err(FemError::Input(
                "contact: only plane (2-D) analyses are supported".into(),
            ));
        }
        let mut points = Vec::new();
        for p in pairs {
            points.extend(match formulation {
                ContactFormulation::NodeToSegment => node_to_segment::pair_points(model, p)?,
                ContactFormulation::Mortar => mortar::pair_points(model, p)?,
            });
        }
        if points.is_empty() {
            return Err(FemError::Input(format!(
                "contact: no slave node of {:?} projects on its master within the search distance",
                pairs.iter().map(|p| &p.slave).collect::<Vec<_>>()
            )));
        }
        let par = crate::parallelism();
        let u0 = crate::solve(system, factor, std::slice::from_ref(case)).remove(0);
        let rows: Vec<Vec<(usize, f64)>> = points.iter().map(|c| b_row(model, c)).collect();
        let nc = points.len();
        // C = B K⁻¹ Bᵀ, by blocks of right-hand sides (X = K⁻¹ Bᵀ is never stored whole).
        let mut cm = nalgebra::DMatrix::<f64>::zeros(nc, nc);
        const BLOCK: usize = 64;
        for j0 in (0..nc).step_by(BLOCK) {
            let nb = BLOCK.min(nc - j0);
            let mut x = faer::Mat::<f64>::zeros(system.n, nb);
            for jj in 0..nb {
                for &(d, b) in &rows[j0 + jj] {
                    for &(q, c) in system.map.terms(d) {
                        x[(q, jj)] += c * b;
                    }
                }
            }
            factor.solve_in_place(&mut x, par);
            for (i, row) in rows.iter().enumerate() {
                for jj in 0..nb {
                    cm[(i, j0 + jj)] = row
                        .iter()
                        .map(|&(d, b)| {
                            b * system
                                .map
                                .terms(d)
                                .iter()
                                .map(|&(q, c)| c * x[(q, jj)])
                                .sum::<f64>()
                        })
                        .sum();
                }
            }
        }
        let cm = (&cm + cm.transpose()) * 0.5;
        let gf: Vec<f64> = points
            .iter()
            .zip(&rows)
            .map(|(c, row)| c.gap0 + row.iter().map(|&(d, b)| b * u0[d]).sum::<f64>())
            .collect();
        let mut body_nodes = Vec::new();
        let mut columns = Vec::new();
        for (k, b) in bodies.iter().enumerate() {
            let g = model.group(&b.group, &[2], "a floating body")?;
            let mut ns: Vec<usize> = g
                .elements
                .iter()
                .flat_map(|&e| model.mesh.elements[e].nodes.iter().copied())
                .collect();
            ns.sort_unstable();
            ns.dedup();
            body_nodes.push(ns);
            match b.guide {
                None => columns.extend([(k, [1.0, 0.0]), (k, [0.0, 1.0])]),
                Some(d) => {
                    let l = d[0].hypot(d[1]);
                    if !(l.is_finite() && l > 0.0) {
                        return Err(FemError::Input(format!(
                            "contact: floating body '{}': guide direction {d:?} is not a direction",
                            b.group
                        )));
                    }
                    columns.push((k, [d[0] / l, d[1] / l]));
                }
            }
        }
        let mut gm = nalgebra::DMatrix::<f64>::zeros(nc, columns.len());
        for (i, c) in points.iter().enumerate() {
            for (col, &(b, d)) in columns.iter().enumerate() {
                gm[(i, col)] = rigid_coefficient(c, &body_nodes[b], d);
            }
        }
        Ok(Condensed {
            system,
            factor,
            rows,
            points,
            cm,
            gm,
            gf,
            u0,
            body_nodes,
            column_names: columns
                .iter()
                .map(|&(b, _)| bodies[b].group.clone())
                .collect(),
            columns,
            dim: model.dim(),
        })
    }

    pub(super) fn solve(
        &self,
        forces: &[[f64; 2]],
        settings: ContactSettings,
        start: Option<&[bool]>,
    ) -> Result<ContactSolution, FemError> {
        let f: Vec<f64> = self
            .columns
            .iter()
            .map(|&(b, d)| forces[b][0] * d[0] + forces[b][1] * d[1])
            .collect();
        let sol = active_set::Lcp {
            cm: &self.cm,
            gm: &self.gm,
            gf: &self.gf,
            columns: &self.column_names,
        }
        .solve(&f, settings.max_iterations, settings.gap_tolerance, start)?;
        let (lambda, t, gap, active, iterations) =
            (sol.lambda, sol.t, sol.gap, sol.active, sol.iterations);
        // u = u0 + K⁻¹ Bᵀ λ: one more solve with the contact forces.
        let mut u = self.u0.clone();
        let mut fc = faer::Mat::<f64>::zeros(self.system.n, 1);
        for (row, &l) in self.rows.iter().zip(&lambda) {
            if l != 0.0 {
                for &(d, b) in row {
                    for &(q, c) in self.system.map.terms(d) {
                        fc[(q, 0)] += c * b * l;
                    }
                }
            }
        }
        self.factor.solve_in_place(&mut fc, crate::parallelism());
        for (d, ud) in u.iter_mut().enumerate() {
            *ud += self
                .system
                .map
                .terms(d)
                .iter()
                .map(|&(q, c)| c * fc[(q, 0)])
                .sum::<f64>();
        }
        let mut translations = vec![[0.0; 2]; self.body_nodes.len()];
        for (&(b, d), tc) in self.columns.iter().zip(&t) {
            translations[b][0] += tc * d[0];
            translations[b][1] += tc * d[1];
        }
        for (ns, tb) in self.body_nodes.iter().zip(&translations) {
            for &n in ns {
                u[n * self.dim] += tb[0];
                u[n * self.dim + 1] += tb[1];
            }
        }
        let mut points = self.points.clone();
        let mut total = [0.0; 2];
        for (i, c) in points.iter_mut().enumerate() {
            let area = c.pressure;
            c.force = lambda[i];
            c.active = active[i];
            c.gap = gap[i];
            c.pressure = if area > 0.0 { lambda[i] / area } else { 0.0 };
            total[0] += lambda[i] * c.resultant[0];
            total[1] += lambda[i] * c.resultant[1];
        }
        Ok(ContactSolution {
            u,
            points,
            iterations,
            active: active.iter().filter(|a| **a).count(),
            total_force: total,
            translations,
        })
    }
}
