//! Shared by the gear crate's tests that quote the paper's printed mesh stiffness.

use std::path::PathBuf;

/// The paper's printed mesh stiffness K_m of `stage` (Table 2 for stage 1, Table 3 for
/// stage 2, normal to the flank) as the LPM file `pipelines/paper_table6.toml` holds it: an
/// input, to state the FE value as a multiple of it in `docs/results/fe_stiffness.md`.
#[allow(dead_code)]
pub fn paper_mesh_stiffness_n_per_m(stage: &str) -> f64 {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../pipelines/paper_table6.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let v: toml::Value = toml::from_str(&text).unwrap();
    v["gear_meshes"]
        .as_array()
        .unwrap()
        .iter()
        .find(|m| m["name"].as_str() == Some(stage))
        .and_then(|m| m["k_n_per_m"].as_float())
        .unwrap_or_else(|| panic!("{stage} not in {}", path.display()))
}

/// Quotes one table row of `docs/results/<doc>.md`: cell `keys[j]` holds the list `values[j]`.
#[allow(dead_code)]
pub fn row(doc: &str, keys: &[&str], values: &[Vec<f64>]) {
    assert_eq!(keys.len(), values.len(), "{keys:?}");
    for (k, v) in keys.iter().zip(values) {
        gearfe_quoted::numbers(doc, k, v);
    }
}

/// The smallest and the largest of `v`.
#[allow(dead_code)]
pub fn range(v: &[f64]) -> (f64, f64) {
    let lo = v.iter().copied().fold(f64::MAX, f64::min);
    let hi = v.iter().copied().fold(f64::MIN, f64::max);
    (lo, hi)
}
