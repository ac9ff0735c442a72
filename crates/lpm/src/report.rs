//! `modes.json` / `modes.csv`: the modal results in files, SI units in every key and header.

use crate::campbell::Campbell;
use crate::energy::{energy_shares, mode_name, spring_label};
use crate::modal::Modes;
use crate::model::Model;
use crate::sensitivity::frequency_sensitivities;
use serde::Serialize;
use std::collections::BTreeMap;

/// One DOF of the shape vectors.
#[derive(Debug, Clone, Serialize)]
pub struct DofInfo {
    pub label: String,
    pub unit: String,
}

/// Energy shares of one mode, keyed by DOF label and spring label.
#[derive(Debug, Clone, Serialize)]
pub struct EnergyShareOut {
    pub kinetic: BTreeMap<String, f64>,
    pub strain: BTreeMap<String, f64>,
}

/// One mode in `modes.json`.
#[derive(Debug, Clone, Serialize)]
pub struct ModeOut {
    pub mode: usize,
    pub frequency_hz: f64,
    pub name: String,
    pub energy_share: EnergyShareOut,
    /// Mass-normalized shape (`φᵀMφ = 1`) in `dofs` order; units m/√kg for x, y and rad/√(kg·m²) for θ.
    pub shape: Vec<f64>,
}

impl ModeOut {
    /// The mode as plots and tables name it: `mode 11 · 9294 Hz (stage2 mesh / torsional)`.
    pub fn label(&self) -> String {
        format!(
            "mode {} · {:.0} Hz ({})",
            self.mode, self.frequency_hz, self.name
        )
    }
}

/// `∂f_i/∂p_j` (Hz per parameter unit) and the dimensionless `∂ln f/∂ln p`.
#[derive(Debug, Clone, Serialize)]
pub struct SensitivitiesOut {
    pub parameters: Vec<String>,
    pub parameter_units: Vec<String>,
    pub parameter_values: Vec<f64>,
    pub hz_per_unit: Vec<Vec<f64>>,
    pub log_normalized: Vec<Vec<f64>>,
}

/// The content of `modes.json`.
#[derive(Debug, Clone, Serialize)]
pub struct ModalReport {
    pub schema_version: u32,
    pub model: String,
    pub dofs: Vec<DofInfo>,
    pub frequencies_hz: Vec<f64>,
    pub modes: Vec<ModeOut>,
    pub sensitivities: SensitivitiesOut,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub campbell: Option<Campbell>,
}

/// Unit of a parameter from its spring kind.
fn param_unit(model: &Model, name: &str) -> &'static str {
    match model
        .springs
        .iter()
        .find(|s| s.param == name)
        .map(|s| &s.kind)
    {
        Some(crate::model::SpringKind::Shaft { .. }) => "n_m_per_rad",
        _ => "n_per_m",
    }
}

/// Assemble the report.
pub fn modal_report(
    name: &str,
    model: &Model,
    modes: &Modes,
    campbell: Option<Campbell>,
) -> ModalReport {
    let n = model.ndof();
    let dofs = (0..n)
        .map(|d| DofInfo {
            label: model.dof_label(d),
            unit: Model::dof_unit(d).into(),
        })
        .collect();
    let energy = energy_shares(model, modes);
    let sens = frequency_sensitivities(model, modes);
    let params = model.param_names();
    let values: Vec<f64> = params
        .iter()
        .map(|p| model.param(p).unwrap_or(0.0))
        .collect();
    let log_normalized = sens
        .iter()
        .zip(&modes.frequencies_hz)
        .map(|(row, &f)| {
            row.iter()
                .zip(&values)
                .map(|(s, v)| if f > 0.0 { s * v / f } else { 0.0 })
                .collect()
        })
        .collect();
    let modes_out = energy
        .iter()
        .enumerate()
        .map(|(i, e)| {
            let mut strain = BTreeMap::new();
            for (s, &x) in e.strain.iter().enumerate() {
                *strain.entry(spring_label(model, s)).or_insert(0.0) += x;
            }
            ModeOut {
                mode: i + 1,
                frequency_hz: modes.frequencies_hz[i],
                name: mode_name(model, e),
                energy_share: EnergyShareOut {
                    kinetic: (0..n).map(|d| (model.dof_label(d), e.kinetic[d])).collect(),
                    strain,
                },
                shape: modes.shapes[i].clone(),
            }
        })
        .collect();
    ModalReport {
        schema_version: 1,
        model: name.into(),
        dofs,
        frequencies_hz: modes.frequencies_hz.clone(),
        modes: modes_out,
        sensitivities: SensitivitiesOut {
            parameter_units: params.iter().map(|p| param_unit(model, p).into()).collect(),
            parameters: params,
            parameter_values: values,
            hz_per_unit: sens,
            log_normalized,
        },
        campbell,
    }
}

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// `modes.csv`: one row per mode, frequency, name, then the mass-normalized shape per DOF.
pub fn modes_csv(r: &ModalReport) -> String {
    let mut out = String::from("mode,frequency_hz,name");
    for d in &r.dofs {
        out.push_str(&format!(
            ",{}",
            csv_field(&format!(
                "{} [{}]",
                d.label,
                if d.unit == "rad" {
                    "rad/sqrt(kg*m^2)"
                } else {
                    "m/sqrt(kg)"
                }
            ))
        ));
    }
    out.push('\n');
    for m in &r.modes {
        out.push_str(&format!(
            "{},{:.6},{}",
            m.mode,
            m.frequency_hz,
            csv_field(&m.name)
        ));
        for x in &m.shape {
            out.push_str(&format!(",{x:.9e}"));
        }
        out.push('\n');
    }
    out
}
