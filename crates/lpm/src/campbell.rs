//! Interference (Campbell) diagram: excitation frequencies against the natural frequencies over a
//! speed range, and the speeds where they cross.
//!
//! The planar LPM has no speed-dependent terms (no gyroscopic coupling, constant mean mesh
//! stiffness), so natural frequencies are horizontal lines. Excitations: each gear's rotation
//! (1× its speed) and each mesh's gear-mesh frequency `z_gear · n_gear / 60` with harmonics. Gear
//! speeds follow the kinematics: equal across a shaft, `n_mate = n_gear · z_gear / z_mate` across a
//! mesh (pitch diameters if the tooth count is missing).

use crate::lpm_file::{CampbellSpec, LpmFile};
use crate::modal::Modes;
use serde::Serialize;

/// One excitation line `f = hz_per_rpm · n_ref`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Excitation {
    pub name: String,
    pub hz_per_rpm: f64,
}

/// One crossing of an excitation with a natural frequency.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Crossing {
    pub excitation: String,
    pub mode: usize,
    pub frequency_hz: f64,
    pub speed_rpm: f64,
}

/// Diagram data.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Campbell {
    pub reference_gear: String,
    pub speed_rpm: Vec<f64>,
    pub natural_frequencies_hz: Vec<f64>,
    pub excitations: Vec<Excitation>,
    pub crossings: Vec<Crossing>,
}

/// Speed of every gear per unit speed of the reference gear (`None` if not kinematically linked).
pub fn speed_ratios(p: &LpmFile, reference: &str) -> Vec<Option<f64>> {
    let mut s: Vec<Option<f64>> = p
        .gears
        .iter()
        .map(|g| (g.name == reference).then_some(1.0))
        .collect();
    let idx = |n: &str| p.gears.iter().position(|g| g.name == n);
    let size = |i: usize| {
        p.gears[i]
            .teeth
            .map(|z| z as f64)
            .unwrap_or(p.gears[i].pitch_diameter_m)
    };
    for _ in 0..p.gears.len() {
        for m in &p.meshes {
            if let (Some(a), Some(b)) = (idx(&m.gear), idx(&m.mate)) {
                match (s[a], s[b]) {
                    (Some(x), None) => s[b] = Some(x * size(a) / size(b)),
                    (None, Some(y)) => s[a] = Some(y * size(b) / size(a)),
                    _ => {}
                }
            }
        }
        for sh in &p.shafts {
            if let (Some(a), Some(b)) = (idx(&sh.gear_a), idx(&sh.gear_b)) {
                match (s[a], s[b]) {
                    (Some(x), None) => s[b] = Some(x),
                    (None, Some(y)) => s[a] = Some(y),
                    _ => {}
                }
            }
        }
    }
    s
}

/// Build the diagram for `spec` from the modal solution.
pub fn campbell(p: &LpmFile, modes: &Modes, spec: &CampbellSpec) -> Campbell {
    let ratios = speed_ratios(p, &spec.reference_gear);
    let mut excitations = Vec::new();
    for (g, r) in p.gears.iter().zip(&ratios) {
        if let Some(r) = r {
            excitations.push(Excitation {
                name: format!("{} 1x", g.name),
                hz_per_rpm: r / 60.0,
            });
        }
    }
    for m in &p.meshes {
        let gi = p.gears.iter().position(|g| g.name == m.gear);
        if let Some(gi) = gi {
            if let (Some(r), Some(z)) = (ratios[gi], p.gears[gi].teeth) {
                for h in 1..=spec.mesh_harmonics {
                    excitations.push(Excitation {
                        name: format!("{} mesh {h}x", m.name),
                        hz_per_rpm: h as f64 * z as f64 * r / 60.0,
                    });
                }
            }
        }
    }
    let speed_rpm: Vec<f64> = (0..spec.steps)
        .map(|i| {
            spec.speed_min_rpm
                + (spec.speed_max_rpm - spec.speed_min_rpm) * i as f64 / (spec.steps - 1) as f64
        })
        .collect();
    let mut crossings = Vec::new();
    for e in &excitations {
        for (i, &f) in modes.frequencies_hz.iter().enumerate() {
            if f <= 0.0 || e.hz_per_rpm <= 0.0 {
                continue;
            }
            let n = f / e.hz_per_rpm;
            if (spec.speed_min_rpm..=spec.speed_max_rpm).contains(&n) {
                crossings.push(Crossing {
                    excitation: e.name.clone(),
                    mode: i + 1,
                    frequency_hz: f,
                    speed_rpm: n,
                });
            }
        }
    }
    crossings.sort_by(|a, b| a.speed_rpm.total_cmp(&b.speed_rpm));
    Campbell {
        reference_gear: spec.reference_gear.clone(),
        speed_rpm,
        natural_frequencies_hz: modes.frequencies_hz.clone(),
        excitations,
        crossings,
    }
}
