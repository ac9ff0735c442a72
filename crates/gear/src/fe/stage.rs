//! Mesh stiffness of one stage from the FE teeth of both gears (whole-gear 2-D models of
//! `rig_gears.toml`), over one revolution of the pinion: the paper's independent pairs
//! ([`super::mesh_cycle`]) and the load sharing through the rims, with the contact term
//! of Yang & Lin (`k_h = π E b / (4 (1 − ν²))`, the one the potential-energy papers use) added
//! once. A helical stage is the slice model on its whole transverse sections
//! ([`super::mesh_cycle::mesh_cycle_sliced`]): values along the transverse line of action.

use super::mesh_cycle::{
    cycle_mean, face_slices, mesh_cycle_sliced, CyclePoint, GearTeeth, PairGeometry, Slice,
};
use super::mesh_tooth::tooth_of_mesh;
use super::tooth::ToothStiffness;
use crate::geometry::config::{GearFile, MeshConfig};
use serde::Serialize;
use std::path::Path;

/// The FE result of one stage.
#[derive(Debug, Serialize)]
pub struct StageStiffness {
    /// Stage name (the key in `stiffness.json`).
    pub stage: String,
    /// Mesh files of pinion and wheel.
    pub meshes: [String; 2],
    /// Tooth stiffness tables of pinion and wheel.
    pub teeth: [ToothStiffness; 2],
    /// Contact compliance added once per pair (m/N).
    pub contact_compliance_m_per_n: f64,
    /// Transverse contact ratio of the geometry.
    pub contact_ratio: f64,
    /// Overlap ratio ε_β (0 for spur).
    pub overlap_ratio: f64,
    /// Base helix angle β_b (deg; 0 for spur).
    pub base_helix_angle_deg: f64,
    /// Transverse slices of the face width (1 for spur).
    pub face_slices: usize,
    /// The transverse geometry of the pair.
    #[serde(skip)]
    pub geometry: PairGeometry,
    /// The mesh cycle over one pinion revolution.
    pub cycle: Vec<CyclePoint>,
    /// Means over the revolution of the independent-pairs and load-sharing curves,
    /// integrated between the jumps ([`super::mesh_cycle::cycle_mean`]), not sampled.
    pub cycle_mean_n_per_m: [f64; 2],
}

impl StageStiffness {
    /// The mesh cycle of the same teeth with other slices or steps (convergence studies):
    /// pinion and wheel as in [`stage_stiffness_at`], healthy.
    pub fn cycle_with(
        &self,
        slices: &[Slice],
        steps_per_pitch: usize,
    ) -> Result<Vec<CyclePoint>, String> {
        let pin = GearTeeth {
            healthy: &self.teeth[0],
            cracked: None,
            ahead: -1,
        };
        let whl = GearTeeth {
            healthy: &self.teeth[1],
            cracked: None,
            ahead: 1,
        };
        mesh_cycle_sliced(
            &self.geometry,
            &pin,
            &whl,
            self.contact_compliance_m_per_n,
            steps_per_pitch,
            slices,
        )
    }

    /// Mean, max and min of the independent-pairs curve ([`super::mesh_cycle`]) or of the
    /// load-sharing one: the integrated mean, and max and min of the samples.
    pub fn stats(&self, curve: CycleCurve) -> CurveStats {
        let v: Vec<f64> = self
            .cycle
            .iter()
            .map(|p| match curve {
                CycleCurve::LoadSharing => p.k_shared_n_per_m,
                CycleCurve::IndependentPairs => p.k_n_per_m,
            })
            .collect();
        let index = match curve {
            CycleCurve::IndependentPairs => 0,
            CycleCurve::LoadSharing => 1,
        };
        CurveStats {
            mean_n_per_m: self.cycle_mean_n_per_m[index],
            max_n_per_m: v.iter().copied().fold(f64::MIN, f64::max),
            min_n_per_m: v.iter().copied().fold(f64::MAX, f64::min),
        }
    }

    /// Each tooth pair's curve over the revolution ([`pair_curves`] of the cycle).
    pub fn pair_curves(&self) -> Vec<PairCurve> {
        pair_curves(&self.cycle, self.geometry.teeth)
    }
}

/// The two curves of a mesh cycle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CycleCurve {
    /// Independent pairs in parallel (eqs 23–24; 27–28 for helical).
    IndependentPairs,
    /// With load sharing through the rims.
    LoadSharing,
}

/// Mean (integrated between the jumps), max and min (of the samples) of one curve, N/m.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurveStats {
    pub mean_n_per_m: f64,
    pub max_n_per_m: f64,
    pub min_n_per_m: f64,
}

/// One tooth pair over the samples of a mesh cycle where it is in contact: samples
/// `first_sample .. first_sample + k_n_per_m.len()`, its stiffness as an independent pair
/// (0 at a sample inside that range where it is not in contact).
#[derive(Clone, Debug, PartialEq)]
pub struct PairCurve {
    /// Pinion tooth (0 = the tooth entering the mesh at pinion angle 0).
    pub pinion_tooth: u32,
    /// Wheel tooth (0 = the tooth meeting pinion tooth 0).
    pub wheel_tooth: u32,
    pub first_sample: usize,
    pub k_n_per_m: Vec<f64>,
}

/// The tooth pairs of `cycle` (a stage of `teeth` = [z₁, z₂]), in the order they enter: the
/// per-pair values of the cycle's points ([`super::mesh_cycle::PairPoint`]), which sum to its
/// `k_n_per_m` at every sample.
pub fn pair_curves(cycle: &[CyclePoint], teeth: [u32; 2]) -> Vec<PairCurve> {
    let mut span: std::collections::BTreeMap<i64, (usize, usize)> = Default::default();
    for (i, c) in cycle.iter().enumerate() {
        for p in &c.pairs {
            span.entry(p.entered)
                .and_modify(|s| s.1 = i)
                .or_insert((i, i));
        }
    }
    span.into_iter()
        .map(|(entered, (first, last))| PairCurve {
            pinion_tooth: entered.rem_euclid(i64::from(teeth[0])) as u32,
            wheel_tooth: entered.rem_euclid(i64::from(teeth[1])) as u32,
            first_sample: first,
            k_n_per_m: cycle[first..=last]
                .iter()
                .map(|c| {
                    c.pairs
                        .iter()
                        .find(|p| p.entered == entered)
                        .map_or(0.0, |p| p.k_n_per_m)
                })
                .collect(),
        })
        .collect()
}

/// The whole-gear 2-D mesh of gear `g` of `stage` at mesh level `refine` (the model used for
/// stiffness; `rig_gears.toml` has coarse 2, default 1, fine 0.5).
pub fn model_mesh<'a>(
    p: &'a GearFile,
    stage: &str,
    g: usize,
    refine: f64,
) -> Result<&'a MeshConfig, String> {
    p.mesh
        .iter()
        .find(|m| m.is_model_of(stage, g, refine))
        .ok_or_else(|| {
            format!(
                "rig_gears.toml has no whole-gear 2-D mesh (refine = {refine}) for gear {g} of {stage}"
            )
        })
}

/// Runs both gears of a spur stage and the mesh cycle on the default meshes (`refine = 1`).
/// `dir` is the folder of the gear file (mesh paths are relative to it).
pub fn stage_stiffness(p: &GearFile, dir: &Path, stage: &str) -> Result<StageStiffness, String> {
    stage_stiffness_at(p, dir, stage, 1.0)
}

/// [`stage_stiffness`] on the meshes of level `refine` (coarse 2, default 1, fine 0.5).
pub fn stage_stiffness_at(
    p: &GearFile,
    dir: &Path,
    stage: &str,
    refine: f64,
) -> Result<StageStiffness, String> {
    let st = p.stage(stage).map_err(|e| e.to_string())?;
    let fe = p.fe.as_ref().ok_or("the gear file has no [fe] table")?;
    let pair = p.pair(st).map_err(|e| e.to_string())?;
    let mut teeth = Vec::new();
    let mut names = Vec::new();
    for g in 0..2 {
        let m = model_mesh(p, stage, g, refine)?;
        let path = dir.join(&m.msh);
        let mesh = gearfe_msh::read(&path).map_err(|e| e.to_string())?;
        teeth.push(tooth_of_mesh(p, m, &mesh)?);
        names.push(path.display().to_string());
    }
    let kh = crate::analytic::hertz::hertz_stiffness(
        fe.youngs_modulus,
        fe.poisson_ratio,
        fe.youngs_modulus,
        fe.poisson_ratio,
        st.face_width_m,
    )
    .map_err(|e| e.to_string())?;
    let geom = PairGeometry {
        base_radius_m: [pair.gears[0].base_radius, pair.gears[1].base_radius],
        tip_radius_m: [pair.gears[0].tip_radius, pair.gears[1].tip_radius],
        teeth: st.teeth,
        centre_distance_m: pair.centre_distance,
    };
    // Both models carry the load on the +x flank of the tooth along +y, which the load turns
    // counter-clockwise: the driven wheel turns that way (its next pair is on tooth +1), the
    // driving pinion the other way (tooth −1).
    let pin = GearTeeth {
        healthy: &teeth[0],
        cracked: None,
        ahead: -1,
    };
    let whl = GearTeeth {
        healthy: &teeth[1],
        cracked: None,
        ahead: 1,
    };
    // Helical stages: the slice model on the transverse sections (one slice for spur).
    let beta_b = pair.gears[0].base_helix_angle;
    let slices = if beta_b == 0.0 {
        vec![Slice {
            lag_m: 0.0,
            weight: 1.0,
        }]
    } else {
        let n = st.face_slices.ok_or_else(|| {
            format!("{stage} is helical: set `face_slices` (transverse slices of the face width) in its [[stage]]")
        })?;
        face_slices(st.face_width_m, beta_b, n)?
    };
    let cycle = mesh_cycle_sliced(&geom, &pin, &whl, 1.0 / kh, fe.steps_per_pitch, &slices)?;
    let cycle_mean_n_per_m = cycle_mean(&geom, &pin, &whl, 1.0 / kh, &slices)?;
    let [t0, t1]: [ToothStiffness; 2] = teeth
        .try_into()
        .map_err(|_| "two gears expected".to_string())?;
    Ok(StageStiffness {
        stage: stage.to_string(),
        meshes: [names[0].clone(), names[1].clone()],
        teeth: [t0, t1],
        contact_compliance_m_per_n: 1.0 / kh,
        contact_ratio: geom.contact_ratio(),
        overlap_ratio: pair.eps_beta,
        base_helix_angle_deg: beta_b.to_degrees(),
        face_slices: slices.len(),
        geometry: geom,
        cycle,
        cycle_mean_n_per_m,
    })
}
