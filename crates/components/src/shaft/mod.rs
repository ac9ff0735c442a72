//! Stepped shafts: the axisymmetric harmonic model, gmsh source, 3-D FE torsion and bending, and the beam-theory references.

pub mod axisym;
pub mod beam;
pub mod bending;
pub mod fe;
pub mod geo;
pub mod torsion;
