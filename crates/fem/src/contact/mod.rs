//! Frictionless unilateral contact in 2-D (plane strain / stress), node-to-segment, solved ON
//! the FE model by condensation to the contact DOFs and an active-set method.
//!
//! Kinematics (small displacements, geometry of the undeformed state): every node s of the
//! *slave* group (lines) is projected on the closest segment of the *master* group (line2 or
//! line3, possibly of another body and another mesh density: the faces need not match), at
//! parameter ξ with shape values N_a(ξ), outward master normal n (away from the master's solid)
//! and initial gap g0 = (x_s − x(ξ))·n. The linearised gap is
//! `g = g0 + (u_s − Σ_a N_a u_a)·n = g0 + B u`, and the contact force λ ≥ 0 (N, over the
//! thickness) acts as `f_c = Bᵀ λ` (λ n on the slave node, −λ N_a n on the master nodes).
//!
//! Solve (factor once): with the model's factor, `u = u0 + X λ` where u0 solves the external
//! load and `X = K⁻¹ Bᵀ` is computed by one multi-right-hand-side solve (one column per slave
//! node). The compliance `C = B X` (n_c × n_c, SPD when every body is supported) turns the
//! problem into the small LCP `g = g_f + C λ ≥ 0, λ ≥ 0, λ·g = 0`, g_f = g0 + B u0, solved by
//! an active-set iteration (remove the contacts with λ < 0, else add the penetrating ones; each
//! step a dense Cholesky of C_AA, `active_set`). The full field is then `u0 + X λ`.
//! Every body must be held without the contact (e.g. displacement control of a pressed body):
//! a floating body makes K singular and [`crate::factorize`] reports it.
//!
//! Floating bodies ([`solve_contact_floating`]): a body held only by contacts (a roller between
//! two raceways, a ring loaded by a force) is held in the FE model at one point (by the caller:
//! a fixed node or a fixed coupling reference, plus whatever stops its rotation), and its rigid
//! translation t_b (2 unknowns) is added to the contact problem with the body's equilibrium:
//! `g = g_f + C λ + G t ≥ 0`, `Gᵀ λ + F = 0`, with `G[i, b] = +n_i` when the slave node of
//! contact i is on body b, `−n_i` when its master segment is, and F_b the external force on b
//! (whose FE load path then ends at the held point and does not enter u0). Each active set
//! is solved through the Schur complement of C_AA, t = 0 in the directions no active contact
//! fixes (a roller with no or one active contact, whose tangential position a cage would keep)
//! and a load with a component there moving the bodies until a contact closes
//! (`active_set`).
//! The held point's reaction is then zero up to round-off: the rigid motion is exact for the
//! frictionless, radially acting contacts of round bodies.
//!
//! Formulation ([`ContactSettings::formulation`]): node-to-segment above is the default (the
//! bearings and the Hertz test use it). Single-pass node-to-segment does not pass the patch
//! test: on two blocks pressed through a flat non-matching interface (tests/contact_patch.rs)
//! the nodal pressures scatter by 4.05 % rms, 12.7 % worst, and the total force is 1.1e-4 off.
//! [`ContactFormulation::Mortar`] replaces each row by the slave node's weighted gap
//! (segment-to-segment, `mortar`; Puso & Laursen 2004, Wriggers 2006 ch. 8): the same blocks
//! then carry the uniform pressure to round-off (1.5e-13 worst, total force 2e-16). Every row
//! is a list of (node, coefficient) pairs, so the condensation, the active set and the
//! floating bodies' G (the rigid translation's effect on the row: the sum of its coefficients
//! on the body's nodes) are shared by both formulations; node-to-segment's rows, G and forces
//! are computed exactly as before the option existed (bit-identical results).

mod active_set;
mod mortar;

use crate::assembly::System;
use crate::error::FemError;
use crate::loads::LoadCase;
use crate::model::Model;
use crate::solver::Factor;
use gearfe_msh::ElementType;
use std::collections::HashMap;

/// A slave group pressed against a master group.
#[derive(Clone, Debug)]
pub struct ContactPair {
    /// Line group whose nodes may not penetrate (the finer side, ideally).
    pub slave: String,
    /// Line group of segments they press on.
    pub master: String,
    /// Largest initial gap (m) for which a slave node is kept as a potential contact.
    pub search_distance: f64,
}

/// A body held only by contacts: its nodes (a surface group) and how it may translate (its
/// external forces are given per load set to [`solve_contact_floating`]).
#[derive(Clone, Debug)]
pub struct FloatingBody {
    /// Surface group of the body (its nodes move with its rigid translation).
    pub group: String,
    /// `None`: the body translates in x and y. `Some(d)`: only along the unit vector d, the
    /// other direction held by a guide whose reaction balances the force component across d
    /// (a roller in its cage moves radially; its contact forces, normal to the raceways at
    /// the nodes around the contact line, have a tangential resultant of relative order a/R
    /// that only the cage can take in a frictionless model).
    pub guide: Option<[f64; 2]>,
}

/// How the gap of a contact is measured (see the module doc).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ContactFormulation {
    /// Each slave node projected on the master: its gap (single pass, the default).
    #[default]
    NodeToSegment,
    /// Each slave node's weighted (mortar) gap over its segments (`contact/mortar.rs`): passes the
    /// patch test.
    Mortar,
}

/// Settings of the contact solve.
#[derive(Clone, Copy, Debug)]
pub struct ContactSettings {
    /// Maximum active-set iterations.
    pub max_iterations: usize,
    /// Penetration tolerated, relative to the largest |free gap| (and absolute floor 1e-15 m).
    pub gap_tolerance: f64,
    /// The gap's formulation, for every pair.
    pub formulation: ContactFormulation,
}

impl Default for ContactSettings {
    fn default() -> Self {
        ContactSettings {
            max_iterations: 200,
            gap_tolerance: 1e-9,
            formulation: ContactFormulation::NodeToSegment,
        }
    }
}

/// One potential contact: a slave node and its master projection (node-to-segment), or its
/// weighted gap over its slave segments (mortar: gap, normal and force are then the weighted
/// means of `mortar`).
#[derive(Clone, Debug)]
pub struct ContactPoint {
    /// Slave node index.
    pub node: usize,
    /// Its position (m).
    pub x: [f64; 3],
    /// Master outward normal (mortar: the unit N_i-weighted mean over the node's segments).
    pub normal: [f64; 2],
    /// Initial gap (m).
    pub gap0: f64,
    /// Final gap (m), ≥ 0 up to the tolerance.
    pub gap: f64,
    /// Contact force (N, over the thickness), ≥ 0.
    pub force: f64,
    /// In the final active set (gap closed; its force may be zero).
    pub active: bool,
    /// Contact pressure (Pa): force over the node's consistent slave area `∫ N_i ds · t`.
    pub pressure: f64,
    /// The row of B: `gap = gap0 + Σ c · u_k` over (node k, c), slave nodes first.
    row: Vec<(usize, [f64; 2])>,
    /// The force on the slave side per unit force λ (the sum of the row's slave entries).
    resultant: [f64; 2],
    /// A mortar row (G from the row's coefficients) or node-to-segment (row[0] the slave node).
    mortar: bool,
}

/// The contact solution.
#[derive(Clone, Debug)]
pub struct ContactSolution {
    /// Full displacement vector.
    pub u: Vec<f64>,
    /// Every potential contact.
    pub points: Vec<ContactPoint>,
    /// Active-set iterations used.
    pub iterations: usize,
    /// Number of active contacts.
    pub active: usize,
    /// Sum of contact forces on the slave side (N).
    pub total_force: [f64; 2],
    /// Rigid translation of each floating body (m).
    pub translations: Vec<[f64; 2]>,
}

/// Shape functions of a line2/line3 at ξ ∈ [−1, 1] (gmsh order: end, end, middle) and their
/// derivatives.
fn line_shape(kind: ElementType, xi: f64) -> Option<(Vec<f64>, Vec<f64>)> {
    match kind {
        ElementType::Line2 => Some((vec![0.5 * (1.0 - xi), 0.5 * (1.0 + xi)], vec![-0.5, 0.5])),
        ElementType::Line3 => Some((
            vec![0.5 * xi * (xi - 1.0), 0.5 * xi * (xi + 1.0), 1.0 - xi * xi],
            vec![xi - 0.5, xi + 0.5, -2.0 * xi],
        )),
        _ => None,
    }
}

/// A contact face element must be a line2 or line3 (the error names the element and `what`).
pub(super) fn require_line(el: &gearfe_msh::Element, what: &str) -> Result<(), FemError> {
    if line_shape(el.kind, 0.0).is_none() {
        return Err(FemError::UnsupportedElement {
            tag: el.tag,
            kind: el.kind.name(),
            analysis: what.into(),
            supported: "line2, line3".into(),
        });
    }
    Ok(())
}

struct Segment {
    nodes: Vec<usize>,
    kind: ElementType,
    /// +1 when (t_y, −t_x) points out of the master solid, else −1.
    sign: f64,
}

/// Projects `p` on a segment: (ξ, point, tangent) by Newton on (x(ξ) − p)·x'(ξ) = 0.
fn project(model: &Model, s: &Segment, p: [f64; 3]) -> Option<(f64, [f64; 2], [f64; 2])> {
    let xs: Vec<[f64; 3]> = s.nodes.iter().map(|&n| model.mesh.nodes[n]).collect();
    let eval = |xi: f64| {
        let (n, dn) = line_shape(s.kind, xi)?;
        let (mut x, mut t) = ([0.0; 2], [0.0; 2]);
        for a in 0..xs.len() {
            for c in 0..2 {
                x[c] += n[a] * xs[a][c];
                t[c] += dn[a] * xs[a][c];
            }
        }
        Some((x, t))
    };
    let mut xi = 0.0;
    for _ in 0..30 {
        let (x, t) = eval(xi)?;
        let r = (x[0] - p[0]) * t[0] + (x[1] - p[1]) * t[1];
        let tt = t[0] * t[0] + t[1] * t[1];
        if tt <= 0.0 {
            return None;
        }
        let step = r / tt; // Gauss–Newton (exact for straight segments)
        xi -= step;
        xi = xi.clamp(-1.5, 1.5);
        if step.abs() < 1e-13 {
            break;
        }
    }
    let (x, t) = eval(xi)?;
    Some((xi, x, t))
}

/// Master segments of group `name`, each with its outward orientation.
fn master_segments(model: &Model, name: &str) -> Result<Vec<Segment>, FemError> {
    let g = model.group(name, &[1], "a contact master surface")?;
    let mut by_node: HashMap<usize, Vec<usize>> = HashMap::new();
    for (i, &s) in model.solids.iter().enumerate() {
        for &n in &model.mesh.elements[s].nodes {
            by_node.entry(n).or_default().push(i);
        }
    }
    let mut out = Vec::new();
    for &e in &g.elements {
        let el = &model.mesh.elements[e];
        require_line(el, "2-D contact")?;
        let (a, b) = (el.nodes[0], el.nodes[1]);
        let solid = by_node
            .get(&a)
            .and_then(|ea| {
                ea.iter()
                    .find(|i| by_node.get(&b).is_some_and(|eb| eb.contains(i)))
            })
            .ok_or_else(|| {
                FemError::Input(format!(
                    "contact master '{name}': segment {} borders no solid element",
                    el.tag
                ))
            })?;
        let sn = &model.mesh.elements[model.solids[*solid]].nodes;
        let mut c = [0.0; 2];
        for &n in sn {
            c[0] += model.mesh.nodes[n][0] / sn.len() as f64;
            c[1] += model.mesh.nodes[n][1] / sn.len() as f64;
        }
        let (pa, pb) = (model.mesh.nodes[a], model.mesh.nodes[b]);
        let t = [pb[0] - pa[0], pb[1] - pa[1]];
        let m = [0.5 * (pa[0] + pb[0]) - c[0], 0.5 * (pa[1] + pb[1]) - c[1]];
        let sign = if t[1] * m[0] - t[0] * m[1] >= 0.0 {
            1.0
        } else {
            -1.0
        };
        out.push(Segment {
            nodes: el.nodes.clone(),
            kind: el.kind,
            sign,
        });
    }
    Ok(out)
}

/// The potential contact points of one pair.
fn pair_points(model: &Model, pair: &ContactPair) -> Result<Vec<ContactPoint>, FemError> {
    let segs = master_segments(model, &pair.master)?;
    let g = model.group(&pair.slave, &[1], "a contact slave surface")?;
    let nodes = model.group_nodes(g)?;
    let w = crate::loads::facet_weights(model, g, &nodes)?;
    let mut pts = Vec::new();
    for (i, &s) in nodes.iter().enumerate() {
        let p = model.mesh.nodes[s];
        let mut best: Option<(f64, ContactPoint)> = None;
        for seg in &segs {
            if seg.nodes.contains(&s) {
                continue;
            }
            let Some((xi, x, t)) = project(model, seg, p) else {
                continue;
            };
            if xi.abs() > 1.0 + 1e-9 {
                continue;
            }
            let lt = (t[0] * t[0] + t[1] * t[1]).sqrt();
            let n = [seg.sign * t[1] / lt, -seg.sign * t[0] / lt];
            let g0 = (p[0] - x[0]) * n[0] + (p[1] - x[1]) * n[1];
            let dist = ((p[0] - x[0]).powi(2) + (p[1] - x[1]).powi(2)).sqrt();
            if dist > pair.search_distance {
                continue;
            }
            if best.as_ref().is_none_or(|b| dist < b.0) {
                let (shape, _) = line_shape(seg.kind, xi).expect("checked");
                best = Some((
                    dist,
                    ContactPoint {
                        node: s,
                        x: p,
                        normal: n,
                        gap0: g0,
                        gap: g0,
                        force: 0.0,
                        active: false,
                        pressure: w[i] * model.thickness, // area, replaced by p after the solve
                        row: std::iter::once((s, n))
                            .chain(
                                seg.nodes
                                    .iter()
                                    .zip(shape)
                                    .map(|(&m, nm)| (m, [-nm * n[0], -nm * n[1]])),
                            )
                            .collect(),
                        resultant: n,
                        mortar: false,
                    },
                ));
            }
        }
        if let Some((_, c)) = best {
            pts.push(c);
        }
    }
    Ok(pts)
}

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

/// Solves the load case with frictionless contact on `pairs` (see the module doc).
pub fn solve_contact(
    model: &Model,
    system: &System,
    factor: &Factor,
    case: &LoadCase,
    pairs: &[ContactPair],
    settings: ContactSettings,
) -> Result<ContactSolution, FemError> {
    let c = Condensed::new(
        model,
        system,
        factor,
        case,
        pairs,
        &[],
        settings.formulation,
    )?;
    c.solve(&[], settings, None)
}

/// [`solve_contact`] with floating bodies (see the module doc), for several sets of external
/// forces on them (one solution per set) from one condensation.
// The FE system (model, system, factor, case), the contact definition (pairs, bodies), the load
// sets and the settings are all distinct inputs; bundling them would only hide that.
#[allow(clippy::too_many_arguments)]
pub fn solve_contact_floating(
    model: &Model,
    system: &System,
    factor: &Factor,
    case: &LoadCase,
    pairs: &[ContactPair],
    bodies: &[FloatingBody],
    forces: &[Vec<[f64; 2]>],
    settings: ContactSettings,
) -> Result<Vec<ContactSolution>, FemError> {
    let c = Condensed::new(
        model,
        system,
        factor,
        case,
        pairs,
        bodies,
        settings.formulation,
    )?;
    // Each set starts from the previous one's active set (the sets of a load table are close).
    let mut out: Vec<ContactSolution> = Vec::with_capacity(forces.len());
    for f in forces {
        if f.len() != bodies.len() {
            return Err(FemError::Input(format!(
                "contact: {} forces given for {} floating bodies",
                f.len(),
                bodies.len()
            )));
        }
        let start: Option<Vec<bool>> = out
            .last()
            .map(|s| s.points.iter().map(|p| p.active).collect());
        out.push(c.solve(f, settings, start.as_deref())?);
    }
    Ok(out)
}

/// The contact problem condensed to the contact DOFs (and the floating bodies' translations).
struct Condensed<'a> {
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
    fn new(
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
                ContactFormulation::NodeToSegment => pair_points(model, p)?,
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

    fn solve(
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
