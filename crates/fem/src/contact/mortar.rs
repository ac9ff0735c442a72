//! Segment-to-segment (mortar) weak gap in 2-D, the opt-in [`super::ContactFormulation::Mortar`].
//!
//! Formulation (Puso & Laursen 2004, CMAME 193, 601–629; Yang, Laursen & Meng 2005, IJNME 62;
//! Wriggers, *Computational Contact Mechanics*, 2006, ch. 8), small displacements, undeformed
//! geometry: the contact pressure is interpolated on the slave surface by its own shape
//! functions, p_h = Σ p_j N_j, and the constraint of slave node j is the weighted gap
//! `g̃_j = ∫_Γs N_j(ξ) [(x_s(ξ) + u_s(ξ) − x_m(ξ̄) − u_m(ξ̄))·n] ds ≥ 0`, with ξ̄ the closest-point
//! projection of the slave point on the master and n the master's outward normal there. The
//! contact work `t ∫ p_h g ds = Σ_j λ_j g̃_j / A_j` (A_j = ∫ N_j ds over the whole slave group,
//! t the thickness) makes λ_j = p_j A_j t the nodal force conjugate to the row `g̃_j / A_j` (a
//! weighted mean gap, in m): so a [`super::ContactPoint`] keeps its meaning (gap in m, force in
//! N, pressure λ_j / (A_j t)). The row has entries `∫ N_j N_k n ds / A_j` on the slave nodes k of
//! the segments around j and `−∫ N_j N̂_a(ξ̄) n ds / A_j` on the master nodes a: the contact
//! forces Bᵀλ are the consistent nodal forces of p_h on both faces, which is why it passes the
//! patch test (a uniform p_h and the linear field satisfy every row and both faces' equilibrium
//! exactly) to the accuracy of the integration — unlike single-pass node-to-segment, whose
//! slave forces reach the master as point loads.
//!
//! Integration: each slave segment is cut at the closest-point projections of the master
//! segments' end nodes (Puso & Laursen's mortar segments, in 2-D intervals), so that every
//! sub-interval sees one master segment; on each, 3-point Gauss–Legendre (exact to degree 5: the
//! integrands of straight line2/line3 faces are of degree ≤ 4), each Gauss point projected on
//! its closest master segment within the search distance (points projecting on none, off the
//! master's end, contribute nothing). A flat interface is thus integrated exactly, to round-off:
//! the patch test of tests/contact_patch.rs (tri6, non-matching) gives the uniform pressure to
//! 1.5e-13 and the total force to 2e-16. The cut matters: the same 3 Gauss points per whole
//! slave segment, each projected, leave the kinks of the master shape functions inside the
//! segment and gave 3.5 % rms, 9.9 % worst — no better than node-to-segment (4.05 %, 12.7 %).
//!
//! Limits: with line3 faces the vertex weights `N_j` change sign along the segment, so g̃_j ≥ 0
//! does not imply a pointwise non-negative gap or pressure (the modified or dual bases of Puso,
//! Laursen & Solberg 2008, CMAME 197, and Popp et al. 2010, IJNME 83, fix this); curved faces
//! are integrated to quadrature accuracy only. The search visits every master segment for each
//! Gauss point (fine for test-sized faces, not tuned for the bearings' thousands of segments).
//! Floating bodies are supported: their G is the sum of the row's coefficients on the body's
//! nodes ([`super::solve_contact_floating`]; tests/contact_floating.rs, non-matching faces).

use super::node_to_segment::{line_shape, master_segments, project, require_line, Segment};
use super::{ContactPair, ContactPoint};
use crate::error::FemError;
use crate::model::Model;
use std::collections::BTreeMap;

/// The integrals of one slave node's row before the division by A_j.
#[derive(Default)]
struct Accum {
    gap0: f64,
    normal: [f64; 2],
    slave: BTreeMap<usize, [f64; 2]>,
    master: BTreeMap<usize, [f64; 2]>,
}

/// Position and tangent of a segment at ξ, with its shape values.
fn eval(model: &Model, s: &Segment, xi: f64) -> Option<([f64; 2], [f64; 2], Vec<f64>)> {
    let (n, dn) = line_shape(s.kind, xi)?;
    let (mut x, mut t) = ([0.0; 2], [0.0; 2]);
    for (a, &k) in s.nodes.iter().enumerate() {
        let p = model.mesh.nodes[k];
        for c in 0..2 {
            x[c] += n[a] * p[c];
            t[c] += dn[a] * p[c];
        }
    }
    Some((x, t, n))
}

/// A slave point's projection on a master segment.
struct Projection {
    /// Index of the master segment.
    seg: usize,
    /// Its shape values at ξ̄.
    shape: Vec<f64>,
    /// Its outward normal there.
    normal: [f64; 2],
    /// (p − x(ξ̄))·n (m).
    gap: f64,
}

/// The closest master segment of `p` within `search` (excluding those sharing a node with the
/// slave segment).
fn closest(
    model: &Model,
    segs: &[Segment],
    slave: &Segment,
    p: [f64; 2],
    search: f64,
) -> Option<Projection> {
    let mut best: Option<(f64, Projection)> = None;
    for (i, seg) in segs.iter().enumerate() {
        if seg.nodes.iter().any(|n| slave.nodes.contains(n)) {
            continue;
        }
        let Some((xi, x, t)) = project(model, seg, [p[0], p[1], 0.0]) else {
            continue;
        };
        if xi.abs() > 1.0 + 1e-9 {
            continue;
        }
        let dist = (p[0] - x[0]).hypot(p[1] - x[1]);
        if dist > search || best.as_ref().is_some_and(|b| dist >= b.0) {
            continue;
        }
        let lt = t[0].hypot(t[1]);
        let n = [seg.sign * t[1] / lt, -seg.sign * t[0] / lt];
        let g = (p[0] - x[0]) * n[0] + (p[1] - x[1]) * n[1];
        let (shape, _) = line_shape(seg.kind, xi)?;
        best = Some((
            dist,
            Projection {
                seg: i,
                shape,
                normal: n,
                gap: g,
            },
        ));
    }
    best.map(|b| b.1)
}

/// The mortar rows of one pair, one [`ContactPoint`] per slave node whose segments project on
/// the master somewhere.
pub(super) fn pair_points(
    model: &Model,
    pair: &ContactPair,
) -> Result<Vec<ContactPoint>, FemError> {
    let segs = master_segments(model, &pair.master)?;
    let g = model.group(&pair.slave, &[1], "a contact slave surface")?;
    let nodes = model.group_nodes(g)?;
    let area = crate::loads::facet_weights(model, g, &nodes)?;
    let mut acc: BTreeMap<usize, Accum> = BTreeMap::new();
    for &e in &g.elements {
        let el = &model.mesh.elements[e];
        require_line(el, "2-D mortar contact (slave)")?;
        let slave = Segment {
            nodes: el.nodes.clone(),
            kind: el.kind,
            sign: 1.0,
        };
        // Mortar segments: cut at the projections of the master end nodes within reach.
        let mut cuts = vec![-1.0, 1.0];
        for m in &segs {
            for &v in &m.nodes[..2] {
                let pv = model.mesh.nodes[v];
                if let Some((xi, x, _)) = project(model, &slave, pv) {
                    let dist = (pv[0] - x[0]).hypot(pv[1] - x[1]);
                    if xi.abs() < 1.0 - 1e-12 && dist <= pair.search_distance {
                        cuts.push(xi);
                    }
                }
            }
        }
        cuts.sort_by(f64::total_cmp);
        cuts.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
        for w in cuts.windows(2) {
            let (h, c) = (0.5 * (w[1] - w[0]), 0.5 * (w[1] + w[0]));
            for &(q, wq) in crate::quadrature::gauss_line(3) {
                let xi = c + h * q[0];
                let (x, t, ns) = eval(model, &slave, xi).expect("checked kind");
                let ds = wq * h * t[0].hypot(t[1]);
                let Some(pr) = closest(model, &segs, &slave, x, pair.search_distance) else {
                    continue;
                };
                let (n, gap) = (pr.normal, pr.gap);
                for (a, &j) in el.nodes.iter().enumerate() {
                    let wj = ns[a] * ds;
                    let r = acc.entry(j).or_default();
                    r.gap0 += wj * gap;
                    r.normal[0] += wj * n[0];
                    r.normal[1] += wj * n[1];
                    for (b, &k) in el.nodes.iter().enumerate() {
                        let s = r.slave.entry(k).or_insert([0.0; 2]);
                        s[0] += wj * ns[b] * n[0];
                        s[1] += wj * ns[b] * n[1];
                    }
                    for (b, &k) in segs[pr.seg].nodes.iter().enumerate() {
                        let s = r.master.entry(k).or_insert([0.0; 2]);
                        s[0] -= wj * pr.shape[b] * n[0];
                        s[1] -= wj * pr.shape[b] * n[1];
                    }
                }
            }
        }
    }
    let mut pts = Vec::with_capacity(acc.len());
    for (j, r) in acc {
        let i = nodes.binary_search(&j).map_err(|_| {
            FemError::Input(format!(
                "mortar contact '{}': node {} of a slave segment is not in the group's nodes",
                pair.slave, model.mesh.node_tags[j]
            ))
        })?;
        let a = area[i];
        let ln = r.normal[0].hypot(r.normal[1]);
        if !(a > 0.0 && ln > 0.0) {
            // Nothing integrated for this node (N_j = 0 at its only projected Gauss points):
            // no constraint.
            continue;
        }
        let scale = |v: [f64; 2]| [v[0] / a, v[1] / a];
        let row: Vec<(usize, [f64; 2])> = r
            .slave
            .iter()
            .chain(r.master.iter())
            .map(|(&k, &v)| (k, scale(v)))
            .collect();
        pts.push(ContactPoint {
            node: j,
            x: model.mesh.nodes[j],
            normal: [r.normal[0] / ln, r.normal[1] / ln],
            gap0: r.gap0 / a,
            gap: r.gap0 / a,
            force: 0.0,
            active: false,
            pressure: a * model.thickness, // area, replaced by p after the solve
            row,
            resultant: scale(r.normal),
            mortar: true,
        });
    }
    Ok(pts)
}
