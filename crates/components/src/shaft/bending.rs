//! Bending stiffness of a shaft at its gear seats, by FE: the radial spring between a gear and
//! the bearing seats (in series with the bearings' own stiffness in the LPM's support spring,
//! [`crate::support`]).
//!
//! Same supports as the torsion case ([`super::torsion::supported_model`]): every bearing seat a
//! rigid radial pin (its mean radial translation held, free to tilt: the bearing's own radial
//! compliance is the bearing model's), the react seat's reference point held in rz and z only
//! (which do not resist bending). A radial force on a gear seat's distributing coupling; the deflection is the
//! translation of its reference point (the seat's area-weighted mean displacement, the point the
//! gear's lumped mass stands for). The cases share the torsion model's factorization
//! ([`super::fe::shaft_fe`]).

use crate::components_file::{MaterialSpec, ShaftSpec};
use crate::error::ComponentsError;
use gearfe_msh::Mesh;
use serde::Serialize;

/// Radial deflection and stiffness at one gear seat.
#[derive(Clone, Debug, Serialize)]
pub struct SeatBending {
    /// The gear seat (segment name).
    pub seat: String,
    /// Radial force (N).
    pub force_n: f64,
    /// Deflection along x under the force along x, along y under the force along y (m).
    pub deflection_m: [f64; 2],
    /// F / δ along x and along y (N/m).
    pub k_n_per_m: [f64; 2],
    /// The stepped Timoshenko beam pinned at the bearing seats' centres (N/m): a reference, not
    /// valid for a seat a fraction of a diameter from its bearings (see the crate README).
    pub beam_timoshenko_n_per_m: f64,
}

/// Bending at every gear seat of a shaft.
#[derive(Clone, Debug, Serialize)]
pub struct ShaftBending {
    /// Shaft name.
    pub name: String,
    /// One entry per gear seat, in the order of the segments.
    pub seats: Vec<SeatBending>,
}

impl ShaftBending {
    /// The result at gear seat `seat`.
    pub fn seat(&self, seat: &str) -> Option<&SeatBending> {
        self.seats.iter().find(|s| s.seat == seat)
    }
}

/// FE bending at every gear seat (its own factorization; [`super::fe::shaft_fe`] shares the
/// torsion model's).
pub fn shaft_bending(
    shaft: &ShaftSpec,
    mesh: &Mesh,
    material: &MaterialSpec,
) -> Result<ShaftBending, ComponentsError> {
    Ok(super::fe::shaft_fe(shaft, mesh, material)?.bending)
}
