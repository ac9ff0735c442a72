//! Test helpers: the paper pipeline and SYNTHETIC stiffness files (hand-made curves, not FE
//! results — for the checks of the response only).
#![allow(dead_code)]

use gearfe_lpm::stiffness_file::{CrackedMesh, Direction, MeshCurve, MeshStiffness, StiffnessFile};
use gearfe_lpm::LpmFile;
use std::path::Path;

pub fn paper() -> LpmFile {
    LpmFile::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("../../pipelines/paper_table6.toml"))
        .unwrap()
}

/// Teeth of the stage-2 pinion (g3), samples per mesh period, contact ratio.
pub const Z: usize = 17;
pub const PER: usize = 50;
pub const EPS: f64 = 1.24;

/// Stiffness of one tooth pair `x` mesh periods after its entry (0 ≤ x < ε), N/m: a smooth arch
/// (softer at the ends of the path of contact).
pub fn pair_k(x: f64, k0: f64) -> f64 {
    k0 * (0.75 + 0.25 * (std::f64::consts::PI * x / EPS).sin())
}

/// A synthetic stage-2 curve over one pinion revolution: each tooth j is in contact from mesh
/// period j for ε periods; the combined stiffness is the sum over the pairs in contact. Tooth 0
/// (the one in mesh at angle 0) keeps the fraction `1 − loss` of its stiffness.
pub fn synthetic_curve(k0: f64, loss: f64) -> MeshCurve {
    let n = Z * PER;
    let mut a = Vec::new();
    let mut k = Vec::new();
    let mut pairs = Vec::new();
    // Integer sample arithmetic keeps the curve exactly periodic over the mesh period.
    let window = (EPS * PER as f64).round() as usize;
    for i in 0..n {
        let mut kk = 0.0;
        let mut np = 0;
        for j in 0..Z {
            // Samples since pair j entered, periodic over the revolution.
            let xs = (i + n - j * PER) % n;
            if xs < window {
                let x = xs as f64 / PER as f64;
                let f = if j == 0 { 1.0 - loss } else { 1.0 };
                kk += f * pair_k(x, k0);
                np += 1;
            }
        }
        a.push(360.0 * i as f64 / n as f64);
        k.push(kk);
        pairs.push(np);
    }
    MeshCurve {
        pinion_angle_deg: a,
        k_n_per_m: k,
        pairs_in_contact: pairs,
        tooth_pairs: Vec::new(),
    }
}

fn mean(c: &MeshCurve) -> f64 {
    c.k_n_per_m.iter().sum::<f64>() / c.k_n_per_m.len() as f64
}

/// Crack "depth" → stiffness loss of the cracked tooth in the synthetic files (0.1 per mm, so
/// 4 mm takes 40 %). Made up for the tests.
pub fn loss_of_depth(d: f64) -> f64 {
    100.0 * d
}

/// A synthetic stiffness file for the paper rig: stage 2 with the curve of mean `mean_k` and
/// cracked entries at `depths` (m); stage 1 without curve (constant).
pub fn synthetic_file(mean_k: f64, depths: &[f64]) -> StiffnessFile {
    // Scale k0 so that the healthy mean is `mean_k`.
    let c1 = synthetic_curve(1.0, 0.0);
    let k0 = mean_k / mean(&c1);
    let healthy = synthetic_curve(k0, 0.0);
    let cracked = depths
        .iter()
        .map(|&d| {
            let c = synthetic_curve(k0, loss_of_depth(d));
            CrackedMesh {
                crack_depth_m: d,
                cracked_tooth: 0,
                mean_n_per_m: mean(&c),
                curve: c,
                fe: None,
            }
        })
        .collect();
    let mut doc = gearfe_stiffness::StiffnessFile {
        provenance: vec![gearfe_stiffness::Provenance::new(
            "gearfe tests",
            env!("CARGO_PKG_VERSION"),
            "SYNTHETIC test curves (crates/lpm/tests/common), not FE results",
            Vec::new(),
        )],
        ..Default::default()
    };
    doc.gear_meshes.insert(
        "stage2".to_string(),
        gearfe_stiffness::GearMesh {
            direction: Direction::NormalToFlank,
            load_cases: vec![MeshStiffness {
                mean_n_per_m: mean(&healthy),
                max_n_per_m: None,
                min_n_per_m: None,
                curve: Some(healthy),
                load_n: None,
                pinion_torque_n_m: None,
                contact_compliance_m_per_n: None,
                cracked,
                fe: None,
            }],
        },
    );
    StiffnessFile::from_document(doc, "synthetic", None).unwrap()
}
