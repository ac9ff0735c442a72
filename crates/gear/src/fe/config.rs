//! The `[fe]` table of the gear file: material and the settings of the tooth
//! stiffness runs (every physical number in the file, none in code).

use gearfe_fem::{Analysis, Material};
use serde::Deserialize;

/// `[fe]` of `rig_gears.toml`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FeConfig {
    /// Young's modulus (Pa).
    pub youngs_modulus: f64,
    /// Poisson's ratio.
    pub poisson_ratio: f64,
    /// `plane_strain` or `plane_stress` for the 2-D sections.
    pub analysis: Analysis,
    /// Force per load position (N), for the whole face width.
    pub force_n: f64,
    /// Half-width of the band of nodes along the tooth section's chord (m).
    pub section_band_m: f64,
    /// Nodes closer than this to the contact point are left out of the section (m).
    pub section_exclusion_m: f64,
    /// Samples of the mesh cycle per tooth pitch.
    pub steps_per_pitch: usize,
}

impl FeConfig {
    /// The material.
    pub fn material(&self) -> Material {
        Material {
            youngs_modulus: self.youngs_modulus,
            poisson_ratio: self.poisson_ratio,
        }
    }
}
