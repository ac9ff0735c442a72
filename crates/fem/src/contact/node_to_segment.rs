//! Node-to-segment kinematics (the default [`super::ContactFormulation::NodeToSegment`]): the
//! master segments with their outward normals, the projection of a slave node on them, and the
//! potential contact points of a pair with their B rows (see [`super`]).

use super::{ContactPair, ContactPoint};
use crate::error::FemError;
use crate::model::Model;
use gearfe_msh::ElementType;
use std::collections::HashMap;

/// Shape functions of a line2/line3 at ξ ∈ [−1, 1] (gmsh order: end, end, middle) and their
/// derivatives.
pub(super) fn line_shape(kind: ElementType, xi: f64) -> Option<(Vec<f64>, Vec<f64>)> {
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

pub(super) struct Segment {
    pub(super) nodes: Vec<usize>,
    pub(super) kind: ElementType,
    /// +1 when (t_y, −t_x) points out of the master solid, else −1.
    pub(super) sign: f64,
}

/// Projects `p` on a segment: (ξ, point, tangent) by Newton on (x(ξ) − p)·x'(ξ) = 0.
pub(super) fn project(
    model: &Model,
    s: &Segment,
    p: [f64; 3],
) -> Option<(f64, [f64; 2], [f64; 2])> {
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
pub(super) fn master_segments(model: &Model, name: &str) -> Result<Vec<Segment>, FemError> {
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

/// The master segments of a pair binned on a uniform grid: [`SegmentGrid::near`] lists, in
/// increasing index, every segment whose projection of a point can lie within the search
/// distance (a superset: the others are never accepted), so that a slave node is projected on
/// its neighbourhood only and not on the whole master (whose graded raceway has thousands of
/// segments).
///
/// Bound: a segment lies in the disc of centre c (its nodes' mean) and radius 1.5 r (r its
/// nodes' largest distance from c), since `x(ξ) − c = Σ N_a(ξ) (x_a − c)` and Σ|N_a(ξ)| ≤ 1.25
/// for |ξ| ≤ 1 + 1e-9 (line3; 1 for line2). A point farther than `search + 1.5 r` from c is
/// farther than `search` from every point of the segment.
struct SegmentGrid {
    cell: f64,
    bins: HashMap<(i64, i64), Vec<usize>>,
}

impl SegmentGrid {
    fn new(model: &Model, segs: &[Segment], search: f64) -> SegmentGrid {
        let reach: Vec<([f64; 2], f64)> = segs
            .iter()
            .map(|s| {
                let xs: Vec<[f64; 3]> = s.nodes.iter().map(|&n| model.mesh.nodes[n]).collect();
                let k = xs.len() as f64;
                let c = [
                    xs.iter().map(|x| x[0]).sum::<f64>() / k,
                    xs.iter().map(|x| x[1]).sum::<f64>() / k,
                ];
                let r = xs
                    .iter()
                    .map(|x| (x[0] - c[0]).hypot(x[1] - c[1]))
                    .fold(0.0, f64::max);
                // Relative and absolute margins for the round-off of the distance tests.
                (c, (search.max(0.0) + 1.5 * r) * (1.0 + 1e-9) + 1e-15)
            })
            .collect();
        // Cell: twice the mean reach (a segment then spans a few cells).
        let mean = reach.iter().map(|r| r.1).sum::<f64>() / reach.len().max(1) as f64;
        let cell = if mean.is_finite() && mean > 0.0 {
            2.0 * mean
        } else {
            1.0
        };
        let mut bins: HashMap<(i64, i64), Vec<usize>> = HashMap::new();
        for (k, (c, r)) in reach.iter().enumerate() {
            let lo = [((c[0] - r) / cell).floor(), ((c[1] - r) / cell).floor()];
            let hi = [((c[0] + r) / cell).floor(), ((c[1] + r) / cell).floor()];
            if !(lo.iter().chain(&hi).all(|v| v.is_finite())) {
                continue;
            }
            for ix in lo[0] as i64..=hi[0] as i64 {
                for iy in lo[1] as i64..=hi[1] as i64 {
                    bins.entry((ix, iy)).or_default().push(k);
                }
            }
        }
        SegmentGrid { cell, bins }
    }

    /// The segments that may hold a projection of `p` within the search distance (increasing
    /// index).
    fn near(&self, p: [f64; 3]) -> &[usize] {
        let key = (
            (p[0] / self.cell).floor() as i64,
            (p[1] / self.cell).floor() as i64,
        );
        self.bins.get(&key).map_or(&[], Vec::as_slice)
    }
}

/// The potential contact points of one pair.
///
/// `masters`: the segments of the master groups met so far (a bearing's raceway is the master
/// of every roller), filled on first use.
pub(super) fn pair_points(
    model: &Model,
    pair: &ContactPair,
    masters: &mut HashMap<String, Vec<Segment>>,
) -> Result<Vec<ContactPoint>, FemError> {
    if !masters.contains_key(&pair.master) {
        let segs = master_segments(model, &pair.master)?;
        masters.insert(pair.master.clone(), segs);
    }
    let segs = &masters[&pair.master];
    let g = model.group(&pair.slave, &[1], "a contact slave surface")?;
    let nodes = model.group_nodes(g)?;
    let w = crate::loads::facet_weights(model, g, &nodes)?;
    let grid = SegmentGrid::new(model, segs, pair.search_distance);
    let mut pts = Vec::new();
    for (i, &s) in nodes.iter().enumerate() {
        let p = model.mesh.nodes[s];
        let mut best: Option<(f64, ContactPoint)> = None;
        for seg in grid.near(p).iter().map(|&k| &segs[k]) {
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
