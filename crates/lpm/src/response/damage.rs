//! The crack and the eigenfrequencies: for each crack depth, the modal analysis with the cracked
//! mesh at (a) the mean stiffness of the cracked curve over a revolution and (b) its stiffness at
//! the position where the cracked tooth carries the load alone, the shift of every mode against
//! the healthy mesh at the same condition, and which shifts a monitoring system could see.
//!
//! - Position (b): among the healthy curve's single-contact samples (`pairs_in_contact == 1`),
//!   the angle where the deepest requested crack lowers the stiffness most in relative terms
//!   (`argmax (k_h − k_c)/k_h`); the same angle for every depth, and the healthy reference is the
//!   healthy curve at that angle. With no crack depth > 0, the single-contact minimum of the
//!   healthy curve.
//! - Visible: a shift at least the frequency resolution `1/T_record` of the response record (a
//!   spectrum of that length cannot separate smaller shifts).
//! - Why some modes move and others not: to first order `Δf ≈ f · S · Δk/k` with `S = ∂ln f/∂ln k`
//!   of the cracked mesh ([`crate::sensitivity`]); only modes with a large strain-energy share in
//!   that mesh have a large S. The predicted shift is reported next to the computed one.

use super::{CaseRaw, DynamicModel};
use crate::energy::{energy_shares, mode_name};
use crate::error::LpmError;
use crate::modal::solve_model;
use crate::sensitivity::frequency_sensitivities;
use serde::Serialize;

/// One mode of the healthy model.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModeInfo {
    pub mode: usize,
    pub name: String,
    pub frequency_hz: f64,
    /// `∂ln f/∂ln k` of the cracked mesh.
    pub log_sensitivity: f64,
}

/// One crack depth.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DepthModal {
    pub crack_depth_m: f64,
    /// Mesh parameter (N/m, before cosⁿβ, series compliance included) at the mean and at the
    /// single-contact position.
    pub k_mean_n_per_m: f64,
    pub k_single_contact_n_per_m: f64,
    pub frequencies_mean_hz: Vec<f64>,
    pub frequencies_single_contact_hz: Vec<f64>,
    /// Against the healthy mesh at the same condition (Hz).
    pub shift_mean_hz: Vec<f64>,
    pub shift_single_contact_hz: Vec<f64>,
    /// First-order prediction `f · S · Δk/k` of `shift_mean_hz`.
    pub predicted_shift_mean_hz: Vec<f64>,
}

/// The damage–eigenfrequency analysis.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DamageModal {
    pub mesh: String,
    pub single_contact_angle_deg: f64,
    pub angle_rule: String,
    pub resolution_hz: f64,
    pub modes: Vec<ModeInfo>,
    pub depths: Vec<DepthModal>,
    /// Modes whose shift at the deepest crack reaches the resolution (1-based), at the mean and
    /// at the single-contact position.
    pub visible_modes_mean: Vec<usize>,
    pub visible_modes_single_contact: Vec<usize>,
}

/// The analysis for `depths` (the healthy case `healthy` gives the record length). `None` if
/// the cracked mesh has no stiffness curve.
pub fn damage_modal(
    dm: &DynamicModel,
    depths: &[f64],
    healthy: &CaseRaw,
) -> Result<Option<DamageModal>, LpmError> {
    let j = dm.cracked;
    let name = dm.mesh_names()[j].clone();
    let ex0 = dm.excitations(0.0)?;
    let Some(kh) = ex0[j].k.clone() else {
        return Ok(None);
    };
    let comp = ex0[j].compliance;
    let series = |k: f64| 1.0 / (1.0 / k + comp);
    let deepest = depths.iter().copied().fold(0.0, f64::max);
    let Some(pairs) = healthy_pairs_in_contact(dm, j) else {
        return Ok(None);
    };
    let single: Vec<usize> = (0..pairs.len()).filter(|&i| pairs[i] == 1).collect();
    let candidates: Vec<usize> = if single.is_empty() {
        (0..pairs.len()).collect()
    } else {
        single
    };
    let (idx, rule) = if deepest > 0.0 {
        let kc = dm.excitations(deepest)?[j]
            .k
            .clone()
            .expect("cracked curve");
        let i = *candidates
            .iter()
            .max_by(|&&a, &&b| {
                let ra = (kh.values[a] - kc.values[a]) / kh.values[a];
                let rb = (kh.values[b] - kc.values[b]) / kh.values[b];
                ra.total_cmp(&rb).then(b.cmp(&a))
            })
            .expect("samples");
        (i, format!("single-contact sample where the {deepest} m crack lowers the stiffness most (relative)"))
    } else {
        let i = *candidates
            .iter()
            .min_by(|&&a, &&b| kh.values[a].total_cmp(&kh.values[b]).then(a.cmp(&b)))
            .expect("samples");
        (
            i,
            "single-contact minimum of the healthy curve (no crack depth > 0 requested)".into(),
        )
    };
    let theta = kh.angles_deg[idx];
    let modal_at = |k_param: f64| -> Result<Vec<f64>, LpmError> {
        let mut m = dm.model.clone();
        m.set_param(&name, k_param);
        Ok(solve_model(&m)?.frequencies_hz)
    };
    // Healthy references.
    let entry_mean = |d: f64| -> Result<(f64, f64), LpmError> {
        let e = dm.excitations(d)?;
        let c = e[j].k.as_ref().expect("curve");
        let mean = mean_of(dm, j, d)?;
        Ok((series(mean), series(c.values[idx])))
    };
    let (h_mean, h_single) = entry_mean(0.0)?;
    let f_h_mean = modal_at(h_mean)?;
    let f_h_single = modal_at(h_single)?;
    // Sensitivities of the healthy mean model.
    let mut mh = dm.model.clone();
    mh.set_param(&name, h_mean);
    let modes_h = solve_model(&mh)?;
    let sens = frequency_sensitivities(&mh, &modes_h);
    let pi = mh
        .param_names()
        .iter()
        .position(|p| p == &name)
        .expect("mesh param");
    let energy = energy_shares(&mh, &modes_h);
    let modes: Vec<ModeInfo> = modes_h
        .frequencies_hz
        .iter()
        .enumerate()
        .map(|(i, &f)| ModeInfo {
            mode: i + 1,
            name: mode_name(&mh, &energy[i]),
            frequency_hz: f,
            log_sensitivity: if f > 0.0 {
                sens[i][pi] * h_mean / f
            } else {
                0.0
            },
        })
        .collect();
    let mut out = Vec::new();
    for &d in depths {
        let (km, ks) = entry_mean(d)?;
        let fm = modal_at(km)?;
        let fs = modal_at(ks)?;
        out.push(DepthModal {
            crack_depth_m: d,
            k_mean_n_per_m: km,
            k_single_contact_n_per_m: ks,
            shift_mean_hz: fm.iter().zip(&f_h_mean).map(|(a, b)| a - b).collect(),
            shift_single_contact_hz: fs.iter().zip(&f_h_single).map(|(a, b)| a - b).collect(),
            predicted_shift_mean_hz: modes
                .iter()
                .map(|m| m.frequency_hz * m.log_sensitivity * (km - h_mean) / h_mean)
                .collect(),
            frequencies_mean_hz: fm,
            frequencies_single_contact_hz: fs,
        });
    }
    let resolution = healthy.speed_rpm / 60.0 / dm.settings.record_revolutions as f64;
    let last = out.last().expect("depth 0 at least");
    let vis = |v: &[f64]| -> Vec<usize> {
        v.iter()
            .enumerate()
            .filter(|(_, s)| s.abs() >= resolution)
            .map(|(i, _)| i + 1)
            .collect()
    };
    Ok(Some(DamageModal {
        mesh: name,
        single_contact_angle_deg: theta,
        angle_rule: rule,
        resolution_hz: resolution,
        visible_modes_mean: vis(&last.shift_mean_hz),
        visible_modes_single_contact: vis(&last.shift_single_contact_hz),
        modes,
        depths: out,
    }))
}

fn healthy_pairs_in_contact(dm: &DynamicModel, j: usize) -> Option<Vec<u32>> {
    dm.meshes[j]
        .entry
        .as_ref()
        .and_then(|e| e.curve.as_ref())
        .map(|c| c.pairs_in_contact.clone())
}

/// The file's mean of the (possibly interpolated) curve at depth d.
fn mean_of(dm: &DynamicModel, j: usize, d: f64) -> Result<f64, LpmError> {
    let m = &dm.meshes[j];
    let e = m.entry.as_ref().expect("entry with curve");
    let file = dm.stiffness_file.clone().unwrap_or_default();
    Ok(
        super::mesh_excitation::curve_for_depth(&m.name, e, d, &file)?
            .expect("curve")
            .mean_n_per_m,
    )
}
