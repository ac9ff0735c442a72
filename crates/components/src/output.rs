//! The shaft and bearing entries of the stiffness file (`stiffness.json`, schema version 2 of
//! `gearfe_stiffness`, `docs/stiffness-schema.md`): shafts `torsional`, bearings `radial`, one
//! load case each. Everything beyond the schema's values (the per-position table, the
//! load–deflection table, the parts of the support spring, the meshes) goes into each load
//! case's informational `fe` object, which the LPM never reads. The full results are also in
//! the separate components report ([`crate::run::ComponentsRun::report`]).

use crate::error::ComponentsError;
use crate::shaft::torsion::ShaftTorsion;
use gearfe_stiffness::{
    Bearing, BearingLoadCase, Direction, Provenance, Shaft, ShaftLoadCase, StiffnessError,
    StiffnessFile,
};
use std::collections::BTreeMap;
use std::path::Path;

/// The entries of one run: one load case per shaft and bearing.
#[derive(Clone, Debug, Default)]
pub struct Entries {
    pub shafts: BTreeMap<String, ShaftLoadCase>,
    pub bearings: BTreeMap<String, BearingLoadCase>,
}

/// The load case of an FE torsion result, with its per-position table (and `extra`) under `fe`.
pub fn shaft_entry(s: &ShaftTorsion, extra: serde_json::Value) -> ShaftLoadCase {
    let mut fe = serde_json::json!({
        "method": "FE of the shaft (its model: `model`): torque on one gear seat's distributing coupling, reacted at the other's; bearing seats held radially; twist = the load seat's work-conjugate rotation (not eq 30)",
        "position_deg": s.position_deg,
        "k_n_m_per_rad": s.k_n_m_per_rad,
        "spread_rel": s.spread_rel,
        "pure_torque_n_m_per_rad": s.pure_torque_n_m_per_rad,
        "beam_n_m_per_rad": s.beam_n_m_per_rad,
        "torque_path": s.path,
        "unknowns": s.unknowns,
    });
    if let (Some(a), serde_json::Value::Object(b)) = (fe.as_object_mut(), extra) {
        a.extend(b);
    }
    ShaftLoadCase {
        torque_n_m: Some(s.torque_n_m),
        torsional_n_m_per_rad: s.mean_n_m_per_rad,
        fe: Some(fe),
    }
}

fn components_error(e: StiffnessError) -> ComponentsError {
    match e {
        StiffnessError::Invalid { file, at, message } => {
            ComponentsError::input(format!("{file}: {at}"), message)
        }
        StiffnessError::Io { file, message } => ComponentsError::Io {
            path: file,
            message,
        },
    }
}

impl Entries {
    /// The entries as a stiffness file written by `provenance`.
    pub fn to_file(&self, provenance: Provenance) -> StiffnessFile {
        let mut f = StiffnessFile {
            provenance: vec![provenance],
            ..Default::default()
        };
        for (n, s) in &self.shafts {
            let shaft = Shaft {
                direction: Direction::Torsional,
                load_cases: vec![s.clone()],
            };
            f.shafts.insert(n.clone(), shaft);
        }
        for (n, b) in &self.bearings {
            let bearing = Bearing {
                direction: Direction::Radial,
                load_cases: vec![b.clone()],
            };
            f.bearings.insert(n.clone(), bearing);
        }
        f
    }

    /// Writes (or updates) `path`: its gear meshes and other shafts and bearings are kept, an
    /// entry of the same name is replaced.
    pub fn write(&self, path: &Path, provenance: Provenance) -> Result<(), ComponentsError> {
        gearfe_stiffness::update_file(path, self.to_file(provenance)).map_err(components_error)
    }
}
