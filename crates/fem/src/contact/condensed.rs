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
use nalgebra::DMatrix;

/// B row of a contact point as (full DOF, coefficient).
pub(super) fn b_row(model: &Model, c: &ContactPoint) -> Vec<(usize, f64)> {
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

/// Right-hand sides per block of the interleaved solve of [`compliance`] (a block of n × 16
/// values, 6.4 MB at 50k unknowns, stays in cache while L streams past it twice).
const BLOCK: usize = 16;

/// The compliance `C = B K⁻¹ Bᵀ` of the contact rows (not yet symmetrised), by blocks of
/// right-hand sides (X = K⁻¹ Bᵀ is never stored whole). With a simplicial factor the blocks
/// are solved interleaved ([`solve_interleaved`]: one pass over L per block and direction,
/// against one per 4 columns in faer's column-major solve), on the rayon pool; each column's
/// arithmetic is faer's, so C is the same to the last bit either way.
pub(super) fn compliance(
    system: &System,
    factor: &Factor,
    rows: &[Vec<(usize, f64)>],
    how: super::CondensationSolve,
) -> DMatrix<f64> {
    let nc = rows.len();
    let n = system.n;
    // The right-hand sides Bᵀ e_j of one block (its columns `js`), in the reduced unknowns:
    // rhs(q, jj).
    let load = |js: &[usize], put: &mut dyn FnMut(usize, usize, f64)| {
        for (jj, &j) in js.iter().enumerate() {
            for &(d, b) in &rows[j] {
                for &(q, c) in system.map.terms(d) {
                    put(q, jj, c * b);
                }
            }
        }
    };
    // Column js[jj] of C from the block's solution x(q, jj).
    let columns = |nb: usize, x: &dyn Fn(usize, usize) -> f64| -> Vec<f64> {
        let mut out = vec![0.0; nc * nb];
        for (i, row) in rows.iter().enumerate() {
            for jj in 0..nb {
                out[jj * nc + i] = row
                    .iter()
                    .map(|&(d, b)| {
                        b * system
                            .map
                            .terms(d)
                            .iter()
                            .map(|&(q, c)| c * x(q, jj))
                            .sum::<f64>()
                    })
                    .sum();
            }
        }
        out
    };
    let simplicial = match how {
        super::CondensationSolve::Interleaved => factor.simplicial(),
        super::CondensationSolve::Faer => None,
    };
    let (blocks, solved): (Vec<Vec<usize>>, Vec<Vec<f64>>) = match simplicial {
        Some(l) => {
            use rayon::prelude::*;
            let mut trees = Trees::new(&l);
            trees.read_at(
                rows.iter()
                    .flatten()
                    .flat_map(|&(d, _)| system.map.terms(d).iter().map(|&(q, _)| q)),
            );
            // Blocks of columns whose largest reached tree is the same (a bearing's contacts
            // on one raceway): a block then reaches one ring, not two.
            let key: Vec<usize> = rows
                .iter()
                .map(|row| {
                    let qs: Vec<usize> = row
                        .iter()
                        .flat_map(|&(d, _)| system.map.terms(d).iter().map(|&(q, _)| q))
                        .collect();
                    trees.largest(&qs)
                })
                .collect();
            let mut order: Vec<usize> = (0..nc).collect();
            order.sort_by_key(|&j| (key[j], j));
            let mut blocks: Vec<Vec<usize>> = Vec::new();
            for &j in &order {
                match blocks.last_mut() {
                    Some(b) if b.len() < BLOCK && key[b[0]] == key[j] => b.push(j),
                    _ => blocks.push(vec![j]),
                }
            }
            let solved = blocks
                .par_iter()
                .map(|js| {
                    let mut x = vec![0.0; n * BLOCK];
                    let mut touched = Vec::new();
                    load(js, &mut |q, jj, v| {
                        x[q * BLOCK + jj] += v;
                        touched.push(q);
                    });
                    let keep = trees.reached(&touched);
                    let back = trees.reached_needed(&keep);
                    solve_interleaved(&l, &mut x, &keep, &back);
                    columns(js.len(), &|q, jj| x[q * BLOCK + jj])
                })
                .collect();
            (blocks, solved)
        }
        None => {
            let blocks: Vec<Vec<usize>> = (0..nc)
                .step_by(BLOCK)
                .map(|j0| (j0..nc.min(j0 + BLOCK)).collect())
                .collect();
            let solved = blocks
                .iter()
                .map(|js| {
                    let mut x = faer::Mat::<f64>::zeros(n, js.len());
                    load(js, &mut |q, jj, v| x[(q, jj)] += v);
                    factor.solve_in_place(&mut x, crate::parallelism());
                    columns(js.len(), &|q, jj| x[(q, jj)])
                })
                .collect();
            (blocks, solved)
        }
    };
    let mut cm = DMatrix::<f64>::zeros(nc, nc);
    for (js, b) in blocks.iter().zip(&solved) {
        for (&j, col) in js.iter().zip(b.chunks(nc)) {
            cm.column_mut(j).copy_from_slice(col);
        }
    }
    cm
}

/// The elimination forest of a simplicial L (parent of column j: the smallest row below the
/// diagonal in column j), as the root of each column's tree: K's disconnected parts (a
/// bearing's rings and each roller) are separate trees, and a right-hand side on some of them
/// leaves x zero on the others.
struct Trees {
    /// Position in the ordering of each original unknown.
    pos: Vec<usize>,
    /// Root of the tree of each column of L.
    root: Vec<usize>,
    /// Parent of each column of L.
    parent: Vec<Option<usize>>,
    /// Columns in the tree of each root (0 for a non-root).
    size: Vec<usize>,
    /// The columns on the path of a read unknown to its root ([`Trees::read_at`]): the
    /// backward solve gives x there from x there alone (column j's pattern is among j's
    /// ancestors), so it may skip every other column.
    needed: Vec<bool>,
}

impl Trees {
    fn new(l: &crate::solver::Simplicial) -> Trees {
        let n = l.col_ptr.len() - 1;
        let parent: Vec<Option<usize>> = (0..n)
            .map(|j| {
                l.row_idx[l.col_ptr[j] + 1..l.col_ptr[j + 1]]
                    .iter()
                    .copied()
                    .min()
            })
            .collect();
        let mut root: Vec<usize> = (0..n).collect();
        for j in (0..n).rev() {
            if let Some(p) = parent[j] {
                root[j] = root[p];
            }
        }
        let mut pos: Vec<usize> = (0..n).collect();
        if let Some(fwd) = l.fwd {
            for (i, &f) in fwd.iter().enumerate() {
                pos[f] = i;
            }
        }
        let mut size = vec![0; n];
        for &r in &root {
            size[r] += 1;
        }
        Trees {
            pos,
            root,
            parent,
            size,
            needed: vec![true; n],
        }
    }

    /// Only the original unknowns `qs` of the solution will be read.
    fn read_at(&mut self, qs: impl Iterator<Item = usize>) {
        self.needed.fill(false);
        for q in qs {
            let mut j = Some(self.pos[q]);
            while let Some(k) = j.filter(|&k| !self.needed[k]) {
                self.needed[k] = true;
                j = self.parent[k];
            }
        }
    }

    /// The root of the largest tree (most columns) holding one of the original unknowns `qs`
    /// (the smallest root among equals; `usize::MAX` for none).
    fn largest(&self, qs: &[usize]) -> usize {
        qs.iter()
            .map(|&q| self.root[self.pos[q]])
            .max_by_key(|&r| (self.size[r], std::cmp::Reverse(r)))
            .unwrap_or(usize::MAX)
    }

    /// Which columns of L belong to a tree holding one of the original unknowns `qs`.
    fn reached(&self, qs: &[usize]) -> Vec<bool> {
        let mut roots: Vec<usize> = qs.iter().map(|&q| self.root[self.pos[q]]).collect();
        roots.sort_unstable();
        roots.dedup();
        self.root
            .iter()
            .map(|r| roots.binary_search(r).is_ok())
            .collect()
    }

    /// [`Trees::reached`] for the backward solve: those columns that are also needed.
    fn reached_needed(&self, reached: &[bool]) -> Vec<bool> {
        reached
            .iter()
            .zip(&self.needed)
            .map(|(a, b)| *a && *b)
            .collect()
    }
}

/// Solves `K x = b` for the [`BLOCK`] right-hand sides interleaved in `x` (x[q · BLOCK + k]:
/// unknown q of column k) with the simplicial factor `P K Pᵀ = L Lᵀ`, in the operation order
/// of faer's simplicial solve (per column: x_j ← x_j · (1/L_jj), then x_i ← x_i − L_ij x_j
/// down column j; backwards x_j ← (x_j − Σ L_ij x_i) · (1/L_jj), the sum from the column's
/// last entry up), so each column's result is faer's to the last bit. Skipped, as they change
/// nothing but the sign of a zero: the columns of L outside `keep` (trees [`Trees::reached`]
/// by no right-hand side, where x stays 0) and, going forward, every column j with x_j = 0 in
/// all the block's right-hand sides (the reach of a few contact rows is a small part of L).
///
/// `back`: the columns the backward solve computes (a subset of `keep` closed under the
/// parent: [`Trees::read_at`]); x is then right only there (and where it is zero).
fn solve_interleaved(l: &crate::solver::Simplicial, x: &mut [f64], keep: &[bool], back: &[bool]) {
    const K: usize = BLOCK;
    let n = l.col_ptr.len() - 1;
    let mut y = vec![0.0; n * K];
    match l.fwd {
        Some(fwd) => {
            for (i, &f) in fwd.iter().enumerate() {
                y[i * K..(i + 1) * K].copy_from_slice(&x[f * K..(f + 1) * K]);
            }
        }
        None => y.copy_from_slice(x),
    }
    for j in 0..n {
        if !keep[j] {
            continue;
        }
        let (a, b) = (l.col_ptr[j], l.col_ptr[j + 1]);
        let d = l.values[a].recip();
        let mut xj = [0.0; K];
        for (k, v) in xj.iter_mut().enumerate() {
            *v = y[j * K + k] * d;
        }
        y[j * K..(j + 1) * K].copy_from_slice(&xj);
        if xj.iter().all(|v| *v == 0.0) {
            continue;
        }
        for p in a + 1..b {
            let (i, lij) = (l.row_idx[p], l.values[p]);
            let yi = &mut y[i * K..(i + 1) * K];
            for k in 0..K {
                yi[k] -= lij * xj[k];
            }
        }
    }
    for j in (0..n).rev() {
        if !back[j] {
            continue;
        }
        let (a, b) = (l.col_ptr[j], l.col_ptr[j + 1]);
        let mut acc = [0.0; K];
        for p in (a + 1..b).rev() {
            let (i, lij) = (l.row_idx[p], l.values[p]);
            let yi = &y[i * K..(i + 1) * K];
            for k in 0..K {
                acc[k] += lij * yi[k];
            }
        }
        let d = l.values[a].recip();
        for k in 0..K {
            y[j * K + k] = (y[j * K + k] - acc[k]) * d;
        }
    }
    match l.fwd {
        Some(fwd) => {
            for (i, &f) in fwd.iter().enumerate() {
                x[f * K..(f + 1) * K].copy_from_slice(&y[i * K..(i + 1) * K]);
            }
        }
        None => x.copy_from_slice(&y),
    }
}

/// The candidate contact points of every pair (a 2-D model; at least one point).
pub(super) fn contact_points(
    model: &Model,
    pairs: &[ContactPair],
    formulation: ContactFormulation,
) -> Result<Vec<ContactPoint>, FemError> {
    if model.dim() != 2 {
        return Err(FemError::Input(
            "contact: only plane (2-D) analyses are supported".into(),
        ));
    }
    let mut points = Vec::new();
    let mut masters = std::collections::HashMap::new();
    for p in pairs {
        points.extend(match formulation {
            ContactFormulation::NodeToSegment => {
                node_to_segment::pair_points(model, p, &mut masters)?
            }
            ContactFormulation::Mortar => mortar::pair_points(model, p)?,
        });
    }
    if points.is_empty() {
        return Err(FemError::Input(format!(
            "contact: no slave node of {:?} projects on its master within the search distance",
            pairs.iter().map(|p| &p.slave).collect::<Vec<_>>()
        )));
    }
    Ok(points)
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
        let points = contact_points(model, pairs, formulation)?;
        let u0 = crate::solve(system, factor, std::slice::from_ref(case)).remove(0);
        let rows: Vec<Vec<(usize, f64)>> = points.iter().map(|c| b_row(model, c)).collect();
        let nc = points.len();
        let cm = compliance(system, factor, &rows, super::CondensationSolve::Interleaved);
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
