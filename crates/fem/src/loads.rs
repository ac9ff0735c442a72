//! Loads on groups, as consistent nodal forces `f_a = ∫ N_a t dA` of a traction `t`.
//!
//! - `force`: total force F spread as the uniform traction `t = F / A` over the group;
//! - `torque`: torque T about the axis through `point` along T, as the shear traction
//!   `t = T × ρ / J_p` (ρ the distance vector from the axis, `J_p = ∫ |ρ|² dA`), so that
//!   `∫ ρ × t dA = T` exactly;
//! - `pressure`: `t = −p n`, n the outward normal (away from the adjacent solid element);
//! - point force at the node nearest a point.
//!
//! In 2-D the facets are lines; the force and torque are totals for the given thickness, and
//! the pressure acts on `length × thickness`.

use crate::element::RefElement;
use crate::error::FemError;
use crate::geometry::{cross, dot, facet_measure, norm, position, sub, tabulate};
use crate::model::Model;
use gearfe_msh::PhysicalGroup;

/// What a load does.
#[derive(Clone, Debug, PartialEq)]
pub enum LoadKind {
    /// Total force (N) as uniform traction.
    Force([f64; 3]),
    /// Torque vector (N·m) about the axis through `point` along the torque.
    Torque { torque: [f64; 3], point: [f64; 3] },
    /// Pressure (Pa), positive pushing on the solid.
    Pressure(f64),
    /// A force (N) at the node nearest `point`.
    PointForce { force: [f64; 3], point: [f64; 3] },
    /// A force and moment on a coupling's reference point.
    RefLoad {
        coupling: usize,
        force: [f64; 3],
        moment: [f64; 3],
    },
}

/// One applied load and the nodal forces it became.
#[derive(Clone, Debug)]
pub struct AppliedLoad {
    /// The group (or coupling) it acts on.
    pub target: String,
    /// What it is.
    pub kind: LoadKind,
    /// (DOF, nodal force) pairs.
    pub nodal: Vec<(usize, f64)>,
    /// |F| or |T| (for the work-conjugate displacement or twist).
    pub magnitude: f64,
}

/// A load case: the full load vector and the loads it is made of.
#[derive(Clone, Debug, Default)]
pub struct LoadCase {
    /// Nodal forces on every DOF.
    pub f: Vec<f64>,
    /// The loads, in the order added.
    pub applied: Vec<AppliedLoad>,
}

/// Integrates `∫ N_a φ(x, n) dA` over the facets of a group: calls `f(node, weight·N_a, x, n)`
/// at every quadrature point for every facet node.
fn integrate_facets(
    model: &Model,
    g: &PhysicalGroup,
    mut f: impl FnMut(usize, f64, [f64; 3], [f64; 3]),
) -> Result<(), FemError> {
    let fd = model.dim() - 1;
    let scale = if model.dim() == 2 {
        model.thickness
    } else {
        1.0
    };
    for &ei in &g.elements {
        let e = &model.mesh.elements[ei];
        let re = RefElement::of(e.kind)
            .filter(|r| r.dim == fd)
            .ok_or_else(|| FemError::UnsupportedElement {
                tag: e.tag,
                kind: e.kind.name(),
                analysis: format!("surface load in {}-D", model.dim()),
                supported: if fd == 1 {
                    "line2, line3".into()
                } else {
                    "tri3, tri6, quad4, quad8".into()
                },
            })?;
        let x: Vec<[f64; 3]> = e.nodes.iter().map(|&n| model.mesh.nodes[n]).collect();
        for (xi, w) in re.load_rule {
            let t = tabulate(&re, *xi);
            let (da, n) = facet_measure(fd, &x, &t);
            let p = position(&x, &t);
            for (a, &node) in e.nodes.iter().enumerate() {
                f(node, w * da * scale * t.n[a], p, n);
            }
        }
    }
    Ok(())
}

/// Consistent nodal weights `w_i = ∫ N_i dA` (per unit thickness in 2-D) of group `g`, aligned
/// with `nodes` (the group's sorted distinct nodes).
pub fn facet_weights(
    model: &Model,
    g: &PhysicalGroup,
    nodes: &[usize],
) -> Result<Vec<f64>, FemError> {
    let mut w = vec![0.0; nodes.len()];
    let t = if model.dim() == 2 {
        model.thickness
    } else {
        1.0
    };
    integrate_facets(model, g, |node, wn, _, _| {
        if let Ok(i) = nodes.binary_search(&node) {
            w[i] += wn / t;
        }
    })?;
    Ok(w)
}

/// Measure of a group's facets (m² in 3-D, m in 2-D).
pub fn facet_measure_of(model: &Model, g: &PhysicalGroup) -> Result<f64, FemError> {
    let t = if model.dim() == 2 {
        model.thickness
    } else {
        1.0
    };
    let mut a = 0.0;
    integrate_facets(model, g, |_, wn, _, _| a += wn / t)?;
    Ok(a)
}

impl LoadCase {
    /// An empty load case for `model`.
    pub fn new(model: &Model) -> Self {
        LoadCase {
            f: vec![0.0; model.n_dofs()],
            applied: Vec::new(),
        }
    }

    /// Adds a load on group (or coupling) `target`.
    pub fn add(&mut self, model: &Model, target: &str, kind: LoadKind) -> Result<(), FemError> {
        let d = model.dim();
        let mut nodal: Vec<(usize, f64)> = Vec::new();
        let check = |v: &[f64; 3], what: &str| -> Result<(), FemError> {
            if v.iter().all(|x| x.is_finite()) {
                Ok(())
            } else {
                Err(FemError::Input(format!(
                    "load on '{target}': {what} {v:?} is not finite"
                )))
            }
        };
        let magnitude = match &kind {
            LoadKind::Force(force) => {
                check(force, "force")?;
                let g = model.group(target, &[d as u8 - 1], "a force load")?;
                let area = facet_measure_of(model, g)?;
                let per_t = if d == 2 { model.thickness } else { 1.0 };
                integrate_facets(model, g, |node, wn, _, _| {
                    for c in 0..d {
                        nodal.push((model.node_dof(node, c), wn / per_t * force[c] / area));
                    }
                })?;
                norm(*force)
            }
            LoadKind::Torque { torque, point } => {
                check(torque, "torque")?;
                check(point, "axis point")?;
                let g = model.group(target, &[d as u8 - 1], "a torque load")?;
                let tn = norm(*torque);
                if !(tn > 0.0) {
                    return Err(FemError::Input(format!("torque on '{target}' is zero")));
                }
                if d == 2 && (torque[0] != 0.0 || torque[1] != 0.0) {
                    return Err(FemError::Input(format!(
                        "torque on '{target}': a plane analysis takes a torque about z only"
                    )));
                }
                let axis = [torque[0] / tn, torque[1] / tn, torque[2] / tn];
                let rho = |x: [f64; 3]| {
                    let r = sub(x, *point);
                    let along = dot(r, axis);
                    [
                        r[0] - along * axis[0],
                        r[1] - along * axis[1],
                        r[2] - along * axis[2],
                    ]
                };
                let per_t = if d == 2 { model.thickness } else { 1.0 };
                let mut jp = 0.0;
                integrate_facets(model, g, |_, wn, x, _| {
                    let r = rho(x);
                    jp += wn / per_t * dot(r, r); // Σ_a N_a = 1: summed over nodes, ∫|ρ|² dA
                })?;
                integrate_facets(model, g, |node, wn, x, _| {
                    let tr = cross(*torque, rho(x));
                    for c in 0..d {
                        nodal.push((model.node_dof(node, c), wn / per_t * tr[c] / jp));
                    }
                })?;
                tn
            }
            LoadKind::Pressure(p) => {
                if !p.is_finite() {
                    return Err(FemError::Input(format!(
                        "pressure on '{target}' is not finite"
                    )));
                }
                let g = model.group(target, &[d as u8 - 1], "a pressure load")?;
                let outward = outward_signs(model, g)?;
                let mut total = [0.0; 3];
                for (fi, &ei) in g.elements.iter().enumerate() {
                    let single = PhysicalGroup {
                        dim: g.dim,
                        tag: g.tag,
                        name: g.name.clone(),
                        elements: vec![ei],
                    };
                    integrate_facets(model, &single, |node, wn, _, n| {
                        for c in 0..d {
                            let v = -p * wn * n[c] * outward[fi];
                            nodal.push((model.node_dof(node, c), v));
                            total[c] += v;
                        }
                    })?;
                }
                norm(total)
            }
            LoadKind::PointForce { force, point } => {
                check(force, "force")?;
                check(point, "point")?;
                let n = (0..model.mesh.nodes.len())
                    .filter(|&n| model.active_nodes[n])
                    .min_by(|&a, &b| {
                        let da = norm(sub(model.mesh.nodes[a], *point));
                        let db = norm(sub(model.mesh.nodes[b], *point));
                        da.total_cmp(&db)
                    })
                    .ok_or_else(|| FemError::Input("point force: the model has no nodes".into()))?;
                for c in 0..d {
                    nodal.push((model.node_dof(n, c), force[c]));
                }
                norm(*force)
            }
            LoadKind::RefLoad {
                coupling,
                force,
                moment,
            } => {
                check(force, "force")?;
                check(moment, "moment")?;
                if *coupling >= model.refs.len() {
                    return Err(FemError::Input(format!(
                        "load on '{target}': no such coupling"
                    )));
                }
                for c in 0..d {
                    nodal.push((model.ref_dof(*coupling, c), force[c]));
                }
                if d == 3 {
                    for c in 0..3 {
                        nodal.push((model.ref_dof(*coupling, 3 + c), moment[c]));
                    }
                } else {
                    nodal.push((model.ref_dof(*coupling, 2), moment[2]));
                }
                norm(*force) + norm(*moment)
            }
        };
        for &(dof, v) in &nodal {
            self.f[dof] += v;
        }
        self.applied.push(AppliedLoad {
            target: target.into(),
            kind,
            nodal,
            magnitude,
        });
        Ok(())
    }
}

/// For every facet of `g`, +1 when its node-order normal points out of the adjacent solid
/// element, −1 when it points in.
fn outward_signs(model: &Model, g: &PhysicalGroup) -> Result<Vec<f64>, FemError> {
    let mesh = model.mesh;
    // Solids around each node (only the nodes of this group matter).
    let mut around: std::collections::HashMap<usize, Vec<usize>> = std::collections::HashMap::new();
    let mut wanted = std::collections::HashSet::new();
    for &ei in &g.elements {
        wanted.extend(mesh.elements[ei].nodes.iter().copied());
    }
    for &s in &model.solids {
        for &n in &mesh.elements[s].nodes {
            if wanted.contains(&n) {
                around.entry(n).or_default().push(s);
            }
        }
    }
    let centroid = |nodes: &[usize]| {
        let mut c = [0.0; 3];
        for &n in nodes {
            for k in 0..3 {
                c[k] += mesh.nodes[n][k] / nodes.len() as f64;
            }
        }
        c
    };
    let fd = model.dim() - 1;
    g.elements
        .iter()
        .map(|&ei| {
            let e = &mesh.elements[ei];
            let re = RefElement::of(e.kind)
                .filter(|r| r.dim == fd)
                .ok_or_else(|| FemError::UnsupportedElement {
                    tag: e.tag,
                    kind: e.kind.name(),
                    analysis: "pressure".into(),
                    supported: "facets".into(),
                })?;
            let corners = &e.nodes[..re.corners];
            let solid = around
                .get(&corners[0])
                .and_then(|cands| {
                    cands
                        .iter()
                        .find(|&&s| corners.iter().all(|c| mesh.elements[s].nodes.contains(c)))
                })
                .ok_or_else(|| {
                    FemError::Input(format!(
                        "pressure: facet element {} bounds no solid element",
                        e.tag
                    ))
                })?;
            let x: Vec<[f64; 3]> = e.nodes.iter().map(|&n| mesh.nodes[n]).collect();
            let xi_c = if re.corners == 3 {
                [1.0 / 3.0, 1.0 / 3.0, 0.0]
            } else {
                [0.0; 3]
            };
            let t = tabulate(&re, xi_c);
            let (_, n) = facet_measure(fd, &x, &t);
            let out = sub(position(&x, &t), centroid(&mesh.elements[*solid].nodes));
            Ok(if dot(out, n) >= 0.0 { 1.0 } else { -1.0 })
        })
        .collect()
}
