//! Errors a user can act on: each names the group, element or node and what was expected.

use thiserror::Error;

/// Everything that can go wrong between a mesh and a solution.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum FemError {
    /// A physical group name that the mesh does not have.
    #[error("no physical group named '{name}' in the mesh; known groups: {}", known.join(", "))]
    UnknownGroup { name: String, known: Vec<String> },
    /// A group of the wrong dimension for what it is used for.
    #[error(
        "group '{name}' has dimension {found}, but {purpose} needs a group of dimension {expected}"
    )]
    GroupDimension {
        name: String,
        found: u8,
        expected: String,
        purpose: String,
    },
    /// An element type the analysis cannot use.
    #[error(
        "element {tag} is a {kind}, which a {analysis} analysis cannot use (it takes {supported})"
    )]
    UnsupportedElement {
        tag: u64,
        kind: String,
        analysis: String,
        supported: String,
    },
    /// No solid element at all.
    #[error("the mesh has no {expected} elements: nothing to analyse")]
    NoSolidElements { expected: String },
    /// An inverted, degenerate or non-finite element; `why` names which, with the
    /// determinant and the natural point.
    #[error("element {tag} ({kind}) {why}")]
    BadJacobian {
        tag: u64,
        kind: String,
        det: f64,
        xi: [f64; 3],
        why: String,
    },
    /// A material parameter out of range.
    #[error("material: {0}")]
    Material(String),
    /// A non-physical input value.
    #[error("{0}")]
    Input(String),
    /// Constraints that contradict each other.
    #[error("{origin} contradicts the constraints before it (residual {residual:.3e}): a DOF is prescribed twice with different values")]
    ConflictingConstraints { origin: String, residual: f64 },
    /// Rigid-body freedom left in a connected part.
    #[error("the model can still move as a rigid body, so the stiffness matrix is singular:\n{}", parts.join("\n"))]
    RigidBodyMotion { parts: Vec<String> },
    /// A non-positive pivot in the Cholesky factorization.
    #[error("the stiffness matrix is not positive definite: non-positive pivot at {dof} (reduced equation {equation}); look for a mechanism or a part held at one node")]
    NotPositiveDefinite { dof: String, equation: usize },
    /// A result that is not a finite number (an input beyond what `f64` can carry).
    #[error("{0}: the result is not a finite number; check that the loads, the material and the mesh's coordinates are in a physical range")]
    NonFinite(String),
    /// Out of memory or another failure inside the sparse solver.
    #[error("sparse solver: {0}")]
    Solver(String),
}
