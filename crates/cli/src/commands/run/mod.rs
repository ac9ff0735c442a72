//! `gearfe run [RIG_FILE.toml] [--out DIR] [--level coarse|default|fine] [--force]`: the whole
//! chain on the rig file (default `pipelines/back_to_back.toml`, into `results/`), in five steps:
//!
//! ```text
//! Rig::load → ensure_meshes → stiffness (cached) → modal_three_ways → healthy_and_cracked
//!           → write_report
//! ```
//!
//! 1. [`rig::Rig::load`]: the rig file and its parts (gears, shafts and bearings, LPM), checked
//!    against each other;
//! 2. [`meshes::ensure_meshes`]: every gear model mesh at the level is fresh (made from the
//!    geometry the gear file describes now), else regenerated with gmsh, else an error;
//! 3. [`stiffness::stiffness`]: the FE mesh stiffness of each stage and the shafts and bearings,
//!    merged into `DIR/stiffness.json` — reused when [`cache`] finds nothing changed;
//! 4. [`modal::modal_three_ways`]: the LPM with the paper's stiffnesses and with this run's FE
//!    stiffnesses (read back from `stiffness.json`, the only thing the LPM side reads), beside
//!    the measured column of Table 6;
//! 5. [`vibration::healthy_and_cracked`]: the time response and spectra of the FE-stiffness
//!    LPM at the operating point, healthy and with the rig file's crack, and their condition
//!    indicators (`DIR/spectrum/`);
//! 6. [`report::write_report`]: `DIR/report.md`, every stiffness and frequency side by side.

pub mod bearing_plot;
pub mod cache;
pub mod meshes;
pub mod modal;
pub mod plot;
pub mod report;
pub mod rig;
pub mod stiffness;
pub mod vibration;

use std::path::PathBuf;
use std::time::Instant;

/// Arguments of `gearfe run`.
#[derive(clap::Args)]
pub struct Args {
    /// The rig file.
    #[arg(default_value = "pipelines/back_to_back.toml")]
    pub rig_file: PathBuf,
    /// Output folder.
    #[arg(long, default_value = "results")]
    pub out: PathBuf,
    /// Mesh level of the gear FE models (overrides the rig file's `fe.level`).
    #[arg(long, value_parser = ["coarse", "default", "fine"])]
    pub level: Option<String>,
    /// Recompute the stiffnesses even when the cache says nothing changed.
    #[arg(long)]
    pub force: bool,
}

impl Default for Args {
    /// `gearfe run pipelines/back_to_back.toml --out results`: what `gearfe` does without a
    /// subcommand.
    fn default() -> Args {
        Args {
            rig_file: PathBuf::from("pipelines/back_to_back.toml"),
            out: PathBuf::from("results"),
            level: None,
            force: false,
        }
    }
}

/// Wall time of each step, for the summary.
pub struct Timings(pub Vec<(String, f64)>);

impl Timings {
    fn time<T>(&mut self, what: &str, f: impl FnOnce() -> Result<T, String>) -> Result<T, String> {
        let t = Instant::now();
        let r = f()?;
        self.0.push((what.to_string(), t.elapsed().as_secs_f64()));
        Ok(r)
    }
}

/// Runs the chain.
pub fn run(args: Args) -> Result<(), String> {
    let out = args.out.clone();
    std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    let mut t = Timings(Vec::new());
    let rig = t.time("read the rig", || {
        rig::Rig::load(&args.rig_file, args.level.as_deref())
    })?;
    eprintln!(
        "{}: {} (level {})",
        args.rig_file.display(),
        rig.name,
        rig.level
    );
    let made = t.time("meshes", || meshes::ensure_meshes(&rig))?;
    let st = t.time("stiffness", || stiffness::stiffness(&rig, &out, args.force))?;
    let modal = t.time("modal analysis", || {
        modal::modal_three_ways(&rig, &st.file, &out)
    })?;
    let vib = t.time("vibration", || {
        vibration::healthy_and_cracked(&rig, &st.file, &out)
    })?;
    let total: f64 = t.0.iter().map(|(_, s)| s).sum();
    let report = report::Report {
        rig: &rig,
        meshes_made: &made,
        stiffness: &st,
        modal: &modal,
        vibration: &vib,
        timings: &t,
        total_s: total,
    };
    let path = report::write_report(&report, &out)?;
    print!("{}", report::summary(&report));
    println!("report: {}", path.display());
    Ok(())
}
