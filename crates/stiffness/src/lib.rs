//! The stiffness file, `stiffness.json`: the one contract between the FE side (gear meshes,
//! shafts, bearings) and the lumped-parameter model (LPM). This crate owns it; every writer
//! and the reader go through its typed API, and it depends on none of gearfe's crates.
//!
//! The contract (schema version 2, `docs/stiffness-schema.md` field by field):
//! - Entries are keyed by the part names of the LPM file: `gear_meshes`, `shafts`,
//!   `bearings`. Every entry states the [`Direction`] its values act along —
//!   `normal_to_flank` or `transverse_line_of_action` for a gear mesh, `torsional` for a
//!   shaft, `radial` (x and y) for a bearing — so no reader guesses a convention.
//! - Every entry holds one load case or more: gear meshes per pinion torque, shafts per
//!   torque, bearings per load. A model uses one ([`select::load_case`]): the only one, or
//!   the one at its operating torque.
//! - A gear-mesh load case has its mean, and over one pinion revolution the combined curve
//!   with, per tooth pair, its secant and tangent stiffness and its no-load separation; and
//!   the cracked variants of the mesh on the same angles.
//! - [`Provenance`]: program, version, command and every input file with its SHA-256.
//! - `fe` objects are free-form detail for people and plots; the LPM never reads them.
//! - Every number is finite and in range ([`check::check`], on read and before write); every
//!   error names the file and the line or field.
//! - Version 1 files are still read: converted on load ([`v1`]).
//!
//! Files: [`v2`] the types, [`v1`] the legacy types and their conversion, [`mod@read`] parse and
//! check, [`check`] the checks, [`mod@write`] the atomic writer, [`merge`] parts into one file,
//! [`select`] the load case a model uses, [`provenance`].

pub mod check;
pub mod error;
pub mod merge;
pub mod provenance;
pub mod read;
pub mod select;
pub mod v1;
pub mod v2;
pub mod write;

pub use error::StiffnessError;
pub use merge::{update_file, OnConflict};
pub use provenance::{InputFile, Provenance};
pub use read::{load, parse};
pub use v2::{
    Bearing, BearingLoadCase, CrackedMesh, Direction, GearMesh, LoadCase, MeshCurve, MeshLoadCase,
    Shaft, ShaftLoadCase, StiffnessFile, ToothPair, SCHEMA_VERSION,
};
pub use write::{write, write_atomic};
