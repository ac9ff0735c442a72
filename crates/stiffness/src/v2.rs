//! The types of schema version 2 (`docs/stiffness-schema.md` describes every field).
//!
//! Entries are keyed by the part names of the LPM file (`gear_meshes[].name`, `shafts[].name`,
//! `bearings[].name`). Each entry states the [`Direction`] its values act along and holds one
//! load case or more; each load case holds the values at one load. `fe` objects are free-form
//! detail for people and plots: the LPM never reads them.

use crate::provenance::Provenance;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The schema version of [`StiffnessFile`].
pub const SCHEMA_VERSION: u32 = 2;

/// The direction a stiffness acts along.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Direction {
    /// Normal to the tooth flank (the paper's Table 2 K_m): the LPM projects it into the
    /// transverse plane with its `cosⁿβ` (`helix_cos_power`).
    NormalToFlank,
    /// Along the transverse line of action: the LPM uses the value as it is.
    TransverseLineOfAction,
    /// Radial, in the bearing's x and y (`kx_n_per_m`, `ky_n_per_m`).
    Radial,
    /// Torsional, about the shaft axis.
    Torsional,
}

impl Direction {
    /// The key as written in the file (`normal_to_flank`, …).
    pub fn key(self) -> &'static str {
        match self {
            Direction::NormalToFlank => "normal_to_flank",
            Direction::TransverseLineOfAction => "transverse_line_of_action",
            Direction::Radial => "radial",
            Direction::Torsional => "torsional",
        }
    }
}

/// Top level of `stiffness.json`, schema version 2.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StiffnessFile {
    /// Always [`SCHEMA_VERSION`].
    pub schema_version: u32,
    /// Who wrote the entries, one record per writing command (a merged file keeps its parts').
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub provenance: Vec<Provenance>,
    #[serde(default)]
    pub gear_meshes: BTreeMap<String, GearMesh>,
    #[serde(default)]
    pub shafts: BTreeMap<String, Shaft>,
    #[serde(default)]
    pub bearings: BTreeMap<String, Bearing>,
}

impl Default for StiffnessFile {
    fn default() -> Self {
        StiffnessFile {
            schema_version: SCHEMA_VERSION,
            provenance: Vec::new(),
            gear_meshes: BTreeMap::new(),
            shafts: BTreeMap::new(),
            bearings: BTreeMap::new(),
        }
    }
}

/// One gear mesh (stage): `normal_to_flank` or `transverse_line_of_action`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GearMesh {
    pub direction: Direction,
    /// One per pinion torque.
    pub load_cases: Vec<MeshLoadCase>,
}

/// The mesh stiffness at one pinion torque (N/m along [`GearMesh::direction`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeshLoadCase {
    /// Pinion torque of this load case (N·m); the LPM picks the case at its operating torque.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pinion_torque_n_m: Option<f64>,
    /// Normal tooth load the values were computed at (N).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub load_n: Option<f64>,
    /// Mean over one pinion revolution: the value the modal analysis uses.
    pub mean_n_per_m: f64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_n_per_m: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub min_n_per_m: Option<f64>,
    /// The combined stiffness over one pinion revolution, with its tooth pairs.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub curve: Option<MeshCurve>,
    /// Contact compliance kept apart from the values (m/N): the LPM adds it in series,
    /// `k = 1 / (1/mean + c)`. Omitted when the values include contact.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub contact_compliance_m_per_n: Option<f64>,
    /// The same mesh with one cracked pinion tooth, one entry per crack depth.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub cracked: Vec<CrackedMesh>,
    /// Free-form FE detail, never read by the LPM.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fe: Option<serde_json::Value>,
}

/// The mesh with one cracked pinion tooth, on the healthy curve's angles.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CrackedMesh {
    /// Crack depth at the tooth root (m).
    pub crack_depth_m: f64,
    /// Index of the cracked pinion tooth (0 = the tooth in mesh at pinion angle 0).
    pub cracked_tooth: u32,
    /// Mean over the revolution.
    pub mean_n_per_m: f64,
    pub curve: MeshCurve,
    /// Free-form FE detail, never read by the LPM.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fe: Option<serde_json::Value>,
}

/// The mesh stiffness sampled over one pinion revolution. `pinion_angle_deg`, `k_n_per_m` and
/// `pairs_in_contact` have equal length; `k_n_per_m` is the combined stiffness of the tooth
/// pairs in contact (their secants summed, when `tooth_pairs` is given).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeshCurve {
    pub pinion_angle_deg: Vec<f64>,
    pub k_n_per_m: Vec<f64>,
    pub pairs_in_contact: Vec<u32>,
    /// Each tooth pair's own curve while it is in contact.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub tooth_pairs: Vec<ToothPair>,
}

/// One pinion tooth with one wheel tooth over the samples it is in contact: the samples
/// `first_sample .. first_sample + secant_n_per_m.len()` of the curve's angles.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ToothPair {
    /// Pinion tooth (0 = the tooth that enters the mesh at pinion angle 0).
    pub pinion_tooth: u32,
    /// Wheel tooth (0 = the one that meets pinion tooth 0).
    pub wheel_tooth: u32,
    /// Index of the curve sample where the arrays start.
    pub first_sample: usize,
    /// Load / deflection of the pair at the load case (N/m); 0 where out of contact.
    pub secant_n_per_m: Vec<f64>,
    /// d(load)/d(deflection) of the pair at the load case (N/m).
    pub tangent_n_per_m: Vec<f64>,
    /// Gap of the unloaded pair along the direction (m): profile deviations, tip relief.
    pub no_load_separation_m: Vec<f64>,
}

/// One shaft: `torsional`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Shaft {
    pub direction: Direction,
    /// One per torque.
    pub load_cases: Vec<ShaftLoadCase>,
}

/// The torsional stiffness at one torque.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShaftLoadCase {
    /// Torque of this load case (N·m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub torque_n_m: Option<f64>,
    pub torsional_n_m_per_rad: f64,
    /// Free-form FE detail, never read by the LPM.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fe: Option<serde_json::Value>,
}

/// One bearing (the count per gear lives in the LPM file): `radial`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Bearing {
    pub direction: Direction,
    /// One per load.
    pub load_cases: Vec<BearingLoadCase>,
}

/// The radial stiffness of one bearing at one load.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BearingLoadCase {
    /// The rig's operating torque whose reaction `load_n` is (N·m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub torque_n_m: Option<f64>,
    /// Radial load on the bearing (N).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub load_n: Option<f64>,
    pub kx_n_per_m: f64,
    pub ky_n_per_m: f64,
    /// Free-form FE detail, never read by the LPM.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fe: Option<serde_json::Value>,
}

/// What a load case is selected by: its torque, if it states one.
pub trait LoadCase {
    /// The torque the case states (pinion torque of a mesh, the shaft's, the rig's of a
    /// bearing).
    fn torque_n_m(&self) -> Option<f64>;
}

impl LoadCase for MeshLoadCase {
    fn torque_n_m(&self) -> Option<f64> {
        self.pinion_torque_n_m
    }
}

impl LoadCase for ShaftLoadCase {
    fn torque_n_m(&self) -> Option<f64> {
        self.torque_n_m
    }
}

impl LoadCase for BearingLoadCase {
    fn torque_n_m(&self) -> Option<f64> {
        self.torque_n_m
    }
}
