//! Stiffnesses of the rig's shafts and bearings for the lumped-parameter model (paper eqs 29–34).
//!
//! - [`components_file`]: the physical inputs (`pipelines/components.toml`): material, stepped shafts,
//!   bearing catalogue and internal geometry. Code holds no physical numbers.
//! - [`shaft`]: `.geo` generation of a stepped shaft, FE torsional stiffness between the two gear
//!   seats (eqs 29–30, with the work-conjugate twist), FE bending at a gear seat, and the
//!   beam-theory references (Σ T L/(G J), a stepped Timoshenko beam).
//! - [`bearing`]: Hertz line contact (Johnson) and the Palmgren / Harris load distribution over
//!   discrete rollers with clearance (secant and tangent radial stiffness).
//! - [`meshes`]: every mesh generated from the components file is fresh (made from the `.geo`
//!   the file gives now), made with gmsh or refused with the fix.
//! - [`output`]: the shaft and bearing entries of `stiffness.json` (schema_version 1).
//! - [`run`]: one call running all of it for a components file (for the CLI).

pub mod bearing;
pub mod components_file;
pub mod error;
pub mod meshes;
pub mod output;
pub mod run;
pub mod shaft;
pub mod support;
pub mod table5;

pub use error::ComponentsError;
