//! Schema version 1 (read only) and its conversion to version 2.
//!
//! Version 1 had one load case per entry and no directions: a gear-mesh value was the
//! normal-direction K_m the LPM projects with its `cosⁿβ` (so it converts to
//! [`Direction::NormalToFlank`]), shafts were torsional and bearings radial. Its free-text
//! `source` becomes the `command` of one provenance record.

use crate::provenance::Provenance;
use crate::v2::{self, Direction};
use serde::Deserialize;
use std::collections::BTreeMap;

/// Top level of a version 1 file.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StiffnessFileV1 {
    pub schema_version: u32,
    #[serde(default)]
    pub source: Option<String>,
    #[serde(default)]
    pub gear_meshes: BTreeMap<String, MeshV1>,
    #[serde(default)]
    pub shafts: BTreeMap<String, ShaftV1>,
    #[serde(default)]
    pub bearings: BTreeMap<String, BearingV1>,
}

/// `gear_meshes.NAME` of version 1.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MeshV1 {
    pub mean_n_per_m: f64,
    #[serde(default)]
    pub max_n_per_m: Option<f64>,
    #[serde(default)]
    pub min_n_per_m: Option<f64>,
    #[serde(default)]
    pub curve: Option<CurveV1>,
    #[serde(default)]
    pub load_n: Option<f64>,
    #[serde(default)]
    pub torque_n_m: Option<f64>,
    #[serde(default)]
    pub contact_compliance_m_per_n: Option<f64>,
    #[serde(default)]
    pub cracked: Vec<CrackedV1>,
    #[serde(default)]
    pub fe: Option<serde_json::Value>,
}

/// `gear_meshes.NAME.cracked[]` of version 1.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CrackedV1 {
    pub crack_depth_m: f64,
    pub cracked_tooth: u32,
    pub mean_n_per_m: f64,
    pub curve: CurveV1,
    #[serde(default)]
    pub fe: Option<serde_json::Value>,
}

/// A version 1 curve (no tooth pairs).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CurveV1 {
    pub pinion_angle_deg: Vec<f64>,
    pub k_n_per_m: Vec<f64>,
    pub pairs_in_contact: Vec<u32>,
}

/// `shafts.NAME` of version 1.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShaftV1 {
    pub torsional_n_m_per_rad: f64,
    #[serde(default)]
    pub torque_n_m: Option<f64>,
    #[serde(default)]
    pub fe: Option<serde_json::Value>,
}

/// `bearings.NAME` of version 1.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BearingV1 {
    pub kx_n_per_m: f64,
    pub ky_n_per_m: f64,
    #[serde(default)]
    pub load_n: Option<f64>,
    #[serde(default)]
    pub fe: Option<serde_json::Value>,
}

impl From<CurveV1> for v2::MeshCurve {
    fn from(c: CurveV1) -> Self {
        v2::MeshCurve {
            pinion_angle_deg: c.pinion_angle_deg,
            k_n_per_m: c.k_n_per_m,
            pairs_in_contact: c.pairs_in_contact,
            tooth_pairs: Vec::new(),
        }
    }
}

impl StiffnessFileV1 {
    /// The same entries in version 2: one load case each, directions as the module doc says.
    pub fn into_v2(self) -> v2::StiffnessFile {
        let gear_meshes = self
            .gear_meshes
            .into_iter()
            .map(|(name, m)| {
                let case = v2::MeshLoadCase {
                    pinion_torque_n_m: m.torque_n_m,
                    load_n: m.load_n,
                    mean_n_per_m: m.mean_n_per_m,
                    max_n_per_m: m.max_n_per_m,
                    min_n_per_m: m.min_n_per_m,
                    curve: m.curve.map(Into::into),
                    contact_compliance_m_per_n: m.contact_compliance_m_per_n,
                    cracked: m
                        .cracked
                        .into_iter()
                        .map(|c| v2::CrackedMesh {
                            crack_depth_m: c.crack_depth_m,
                            cracked_tooth: c.cracked_tooth,
                            mean_n_per_m: c.mean_n_per_m,
                            curve: c.curve.into(),
                            fe: c.fe,
                        })
                        .collect(),
                    fe: m.fe,
                };
                let mesh = v2::GearMesh {
                    direction: Direction::NormalToFlank,
                    load_cases: vec![case],
                };
                (name, mesh)
            })
            .collect();
        let shafts = self
            .shafts
            .into_iter()
            .map(|(name, s)| {
                let case = v2::ShaftLoadCase {
                    torque_n_m: s.torque_n_m,
                    torsional_n_m_per_rad: s.torsional_n_m_per_rad,
                    fe: s.fe,
                };
                let shaft = v2::Shaft {
                    direction: Direction::Torsional,
                    load_cases: vec![case],
                };
                (name, shaft)
            })
            .collect();
        let bearings = self
            .bearings
            .into_iter()
            .map(|(name, b)| {
                let case = v2::BearingLoadCase {
                    torque_n_m: None,
                    load_n: b.load_n,
                    kx_n_per_m: b.kx_n_per_m,
                    ky_n_per_m: b.ky_n_per_m,
                    fe: b.fe,
                };
                let bearing = v2::Bearing {
                    direction: Direction::Radial,
                    load_cases: vec![case],
                };
                (name, bearing)
            })
            .collect();
        let provenance = self
            .source
            .map(|s| Provenance {
                program: "unknown (schema_version 1 file)".into(),
                version: None,
                command: s,
                inputs: Vec::new(),
            })
            .into_iter()
            .collect();
        v2::StiffnessFile {
            schema_version: v2::SCHEMA_VERSION,
            provenance,
            gear_meshes,
            shafts,
            bearings,
        }
    }
}
