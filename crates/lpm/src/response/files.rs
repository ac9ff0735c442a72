//! The output layer of a response sweep: `response.json`, `spectrum_<case>.csv`,
//! `time_<case>.csv`, `mesh_stiffness.csv` and the SVG plots ([`super::plot`]) of a
//! [`ResponseReport`] (schema in `crates/lpm/README.md`).

use super::report::{mesh_model_order, ResponseReport};
use crate::error::LpmError;
use std::path::Path;

/// Writes one result file atomically ([`gearfe_stiffness::write_atomic`]).
fn write(path: &Path, text: &str) -> Result<(), LpmError> {
    gearfe_stiffness::write_atomic(path, text.as_bytes()).map_err(|e| LpmError::Io {
        path: path.display().to_string(),
        message: e.to_string(),
    })
}

/// Write `response.json`, `spectrum_<case>.csv`, `time_<case>.csv`, `mesh_stiffness.csv` and the
/// SVG plots into `dir` (created). Returns the file names written.
pub fn write_outputs(r: &ResponseReport, dir: &Path) -> Result<Vec<String>, LpmError> {
    std::fs::create_dir_all(dir).map_err(|e| LpmError::Io {
        path: dir.display().to_string(),
        message: e.to_string(),
    })?;
    let mut files = Vec::new();
    let json = serde_json::to_string_pretty(r).map_err(|e| LpmError::Numeric(e.to_string()))?;
    write(&dir.join("response.json"), &(json + "\n"))?;
    files.push("response.json".to_string());
    let header: Vec<String> = r
        .signals
        .iter()
        .map(|(n, u)| format!("{n} [{u}]"))
        .collect();
    for c in &r.data {
        let mut t = format!("frequency [Hz],{}\n", header.join(","));
        let nb = c.spectra.first().map_or(0, |v| v.len());
        for k in 0..nb {
            t.push_str(&format!("{}", k as f64 * r.df_hz));
            for s in &c.spectra {
                t.push_str(&format!(",{:e}", s[k]));
            }
            t.push('\n');
        }
        let name = format!("spectrum_{}.csv", c.file_tag);
        write(&dir.join(&name), &t)?;
        files.push(name);
        let mut t = format!(
            "time [s],{} angle [deg],{}\n",
            r.spectrum.tsa_gear,
            header.join(",")
        );
        let nt = c.time_rev.first().map_or(0, |v| v.len());
        for i in 0..nt {
            t.push_str(&format!(
                "{:e},{}",
                i as f64 * r.dt_s,
                360.0 * i as f64 / nt as f64
            ));
            for s in &c.time_rev {
                t.push_str(&format!(",{:e}", s[i]));
            }
            t.push('\n');
        }
        let name = format!("time_{}.csv", c.file_tag);
        write(&dir.join(&name), &t)?;
        files.push(name);
    }
    // Mesh stiffness over one input revolution, every case and mesh.
    let mut t = format!("{} angle [deg]", r.settings.input_gear);
    for c in &r.cases {
        for m in mesh_model_order(r) {
            t.push_str(&format!(",{} {} k [N/m]", c.name, m));
        }
    }
    t.push('\n');
    let n = r.data[0].stiffness_over_rev.first().map_or(0, |v| v.len());
    for i in 0..n {
        t.push_str(&format!("{}", 360.0 * i as f64 / n as f64));
        for cd in &r.data {
            for k in &cd.stiffness_over_rev {
                t.push_str(&format!(",{:e}", k[i]));
            }
        }
        t.push('\n');
    }
    write(&dir.join("mesh_stiffness.csv"), &t)?;
    files.push("mesh_stiffness.csv".into());
    files.extend(super::plot::write_all(r, dir)?);
    Ok(files)
}
