//! `gearfe calibrate LPM_FILE.toml --reference NAME --params a,b,c`: model updating of chosen
//! stiffnesses to a reference frequency list of the LPM file (Levenberg–Marquardt, crate
//! `gearfe-lpm`). Prints the fitted values, residuals and uncertainties; `--out` writes JSON.

use gearfe_lpm::calibrate::{calibrate, Pairing};
use gearfe_lpm::stiffness_file::StiffnessFile;
use gearfe_lpm::LpmFile;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// LpmFile TOML with a `[references.NAME]` frequency list.
    pub lpm_file: PathBuf,
    /// Name of the reference list to fit (e.g. `tested`).
    #[arg(long)]
    pub reference: String,
    /// Comma-separated parameter names (mesh / shaft names, `bearing.kx`, `bearing.ky`).
    #[arg(long, value_delimiter = ',')]
    pub params: Vec<String>,
    /// Mode pairing: `mac` (track the initial model's shapes) or `order`.
    #[arg(long, default_value = "mac")]
    pub pairing: String,
    /// Relative frequency uncertainty used when there are no spare residuals.
    #[arg(long, default_value_t = 1e-3)]
    pub sigma_rel: f64,
    /// Optional stiffness.json applied before fitting.
    #[arg(long)]
    pub stiffness: Option<PathBuf>,
    /// Optional output directory for `calibration.json`.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

pub fn run(args: Args) -> Result<(), String> {
    let mut p = LpmFile::load(&args.lpm_file).map_err(|e| e.to_string())?;
    if let Some(s) = &args.stiffness {
        let f = StiffnessFile::load(s).map_err(|e| e.to_string())?;
        f.apply(&mut p, &s.display().to_string())
            .map_err(|e| e.to_string())?;
    }
    let reference = p.references.get(&args.reference).ok_or_else(|| {
        format!(
            "{}: no [references.{}] (have: {})",
            args.lpm_file.display(),
            args.reference,
            p.references.keys().cloned().collect::<Vec<_>>().join(", ")
        )
    })?;
    let pairing = match args.pairing.as_str() {
        "mac" => Pairing::Mac,
        "order" => Pairing::Order,
        o => return Err(format!("--pairing must be `mac` or `order`, got `{o}`")),
    };
    if !(args.sigma_rel.is_finite() && args.sigma_rel > 0.0) {
        return Err(format!(
            "--sigma-rel must be positive, got {}",
            args.sigma_rel
        ));
    }
    let model = p.build().map_err(|e| e.to_string())?;
    let c = calibrate(
        &model,
        &args.params,
        &reference.frequencies_hz,
        pairing,
        args.sigma_rel,
    )
    .map_err(|e| e.to_string())?;
    println!(
        "fit to `{}` ({}), {} iterations",
        args.reference, reference.source, c.iterations
    );
    println!(
        "{:<14} {:>16} {:>16} {:>8} {:>10}",
        "parameter", "initial", "fitted", "ratio", "rel. std"
    );
    for q in &c.params {
        let std = if q.rel_std.is_finite() {
            format!("{:.3}%", q.rel_std * 100.0)
        } else {
            "unidentifiable".into()
        };
        println!(
            "{:<14} {:>16.6e} {:>16.6e} {:>8.4} {:>10}",
            q.name, q.initial, q.fitted, q.ratio, std
        );
    }
    println!(
        "{:>5} {:>5} {:>11} {:>11} {:>11} {:>9}",
        "meas", "model", "measured", "initial", "fitted", "resid"
    );
    for r in &c.residuals {
        println!(
            "{:>5} {:>5} {:>11.2} {:>11.2} {:>11.2} {:>8.4}%",
            r.measured_mode,
            r.model_mode,
            r.measured_hz,
            r.initial_hz,
            r.fitted_hz,
            r.residual_rel * 100.0
        );
    }
    println!(
        "rms relative residual: {:.4} % -> {:.4} %",
        c.rms_rel_initial * 100.0,
        c.rms_rel_fitted * 100.0
    );
    if let Some(dir) = &args.out {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        let path = dir.join("calibration.json");
        gearfe_stiffness::write_atomic(
            &path,
            serde_json::to_string_pretty(&c)
                .map_err(|e| e.to_string())?
                .as_bytes(),
        )
        .map_err(|e| format!("{}: {e}", path.display()))?;
    }
    Ok(())
}
