//! Axisymmetric solids under non-axisymmetric load: Fourier-harmonic finite elements on the
//! (r, z) half-section (as Abaqus CAXA, ANSYS SOLID272).
//!
//! Source: Zienkiewicz, Taylor & Zhu, *The Finite Element Method: Its Basis and Fundamentals*,
//! 7th ed., §9.3 ("Axisymmetric solids with nonsymmetric load"); Cook, Malkus, Plesha & Witt,
//! *Concepts and Applications of Finite Element Analysis*, 4th ed., §6.x (Fourier series in θ).
//!
//! Convention (cylindrical r, θ, z; θ measured from +x towards +y, z the axis). Harmonic n ≥ 1
//! is the family symmetric about the plane θ = 0:
//! `u_r = U(r,z) cos nθ`, `u_θ = V(r,z) sin nθ`, `u_z = W(r,z) cos nθ`;
//! harmonic 0 carries both families: `u_r = U`, `u_θ = V` (torsion), `u_z = W`. With σ = n the
//! strains are (the θ-factor of each in brackets)
//! ```text
//! ε_r  = U,r                          ε_z = W,z            ε_θ = (U + σV)/r   γ_rz = U,z + W,r   [cos nθ]
//! γ_rθ = −σU/r + V,r − V/r            γ_zθ = V,z − σW/r                                          [sin nθ]
//! ```
//! and the energy is integrated over θ exactly: ∫cos² nθ dθ = ∫sin² nθ dθ = π for n ≥ 1, and
//! 2π for both groups at n = 0 (where the V rows of the table are the torsion field u_θ = V).
//! The antisymmetric family of n ≥ 1 (cos ↔ sin, V → −V) has the same stiffness: a load along
//! y gives what the same load along x gives.
//!
//! Rigid-body modes of each harmonic (zero strain, tested): n = 0: W = 1 (axial translation),
//! V = r (rotation about z); n = 1: (U, V, W) = (1, −1, 0) (translation along x) and
//! (z, −z, −r) (rotation about y). Conditions on the axis r = 0 (single-valued, finite strain),
//! enforced on every node at r = 0: n = 0: U = V = 0; n = 1: W = 0 and V = −U (u_x = U there);
//! n ≥ 2: U = V = W = 0. Quadrature points lie inside the elements, never on the axis.
//!
//! The DOFs of a node are (U, V, W); full DOF index `3 node + component`.

pub mod element;
pub mod ring;
pub mod section;
pub mod system;

pub use ring::Ring;
pub use section::Section;
pub use system::{Functional, HarmonicSystem};

/// The radial component U.
pub const U: usize = 0;
/// The circumferential component V.
pub const V: usize = 1;
/// The axial component W.
pub const W: usize = 2;
