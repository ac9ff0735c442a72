//! The (r, z) half-section: nodes, quad8 / tri6 elements (gmsh node order), checked.

use crate::element::RefElement;
use crate::error::FemError;
use gearfe_msh::ElementType;

/// A half-section mesh in the (r, z) plane, r ≥ 0.
#[derive(Clone, Debug)]
pub struct Section {
    /// Node coordinates (r, z) (m).
    pub nodes: Vec<[f64; 2]>,
    /// Elements: their type and nodes.
    pub elements: Vec<(ElementType, Vec<usize>)>,
    /// Whether each node lies on the axis (r ≤ 1e-12 r_max).
    axis: Vec<bool>,
}

impl Section {
    /// Checks the mesh: finite coordinates, no node at r < 0 (a half-section that crosses the
    /// axis), element types quad8, quad4, tri6 or tri3 with the right node count and indices
    /// in range. `what` names the mesh in the error.
    pub fn new(
        nodes: Vec<[f64; 2]>,
        elements: Vec<(ElementType, Vec<usize>)>,
        what: &str,
    ) -> Result<Section, FemError> {
        if elements.is_empty() {
            return Err(FemError::Input(format!("{what}: no elements")));
        }
        let rmax = nodes.iter().map(|x| x[0].abs()).fold(0.0, f64::max);
        for (i, x) in nodes.iter().enumerate() {
            if !(x[0].is_finite() && x[1].is_finite()) {
                return Err(FemError::Input(format!(
                    "{what}: node {i} at {x:?} m is not finite"
                )));
            }
            if x[0] < -1e-12 * rmax {
                return Err(FemError::Input(format!(
                    "{what}: node {i} at r = {:e} m < 0: the half-section crosses the axis (expected r ≥ 0)",
                    x[0]
                )));
            }
        }
        for (e, (kind, nn)) in elements.iter().enumerate() {
            let ok = matches!(
                kind,
                ElementType::Quad8 | ElementType::Quad4 | ElementType::Tri6 | ElementType::Tri3
            );
            let re = RefElement::of(*kind).filter(|_| ok).ok_or_else(|| {
                FemError::Input(format!(
                    "{what}: element {e} is a {kind:?}; a half-section takes quad8, quad4, tri6 or tri3"
                ))
            })?;
            if nn.len() != re.num_nodes() || nn.iter().any(|&n| n >= nodes.len()) {
                return Err(FemError::Input(format!(
                    "{what}: element {e} ({kind:?}) has nodes {nn:?}: expected {} indices below {}",
                    re.num_nodes(),
                    nodes.len()
                )));
            }
        }
        let axis = nodes.iter().map(|x| x[0] <= 1e-12 * rmax).collect();
        Ok(Section {
            nodes,
            elements,
            axis,
        })
    }

    /// Largest radius (m).
    pub fn r_max(&self) -> f64 {
        self.nodes.iter().map(|x| x[0]).fold(0.0, f64::max)
    }

    /// Whether node `i` lies on the axis (r ≤ 1e-12 r_max).
    pub fn on_axis(&self, i: usize) -> bool {
        self.axis[i]
    }
}
