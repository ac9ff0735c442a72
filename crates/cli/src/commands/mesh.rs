//! `gearfe mesh [GEAR_FILE.toml] [--out DIR] [--geo-only]`: writes the gmsh `.geo` source of
//! every mesh the gear file lists (the project is the author of the geometry: the profile is
//! the rack cutter's envelope) and, unless `--geo-only`, meshes them with gmsh. Without gmsh the
//! `.geo` files are still written and the message says how to install it.

use std::path::PathBuf;

/// Arguments of `gearfe mesh`.
#[derive(clap::Args)]
pub struct Args {
    /// The gear file.
    #[arg(default_value = "meshes/gears/rig_gears.toml")]
    pub gear_file: PathBuf,
    /// Output folder (default: the gear file's folder, i.e. regenerate the committed meshes).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Write the `.geo` sources only, without running gmsh.
    #[arg(long)]
    pub geo_only: bool,
}

/// Runs the command.
pub fn run(args: Args) -> Result<(), String> {
    let out = args.out.clone().unwrap_or_else(|| {
        args.gear_file
            .parent()
            .map(|p| p.to_path_buf())
            .unwrap_or_default()
    });
    std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    let run_gmsh = !args.geo_only;
    if run_gmsh {
        eprintln!(
            "meshing with gmsh into {} (this takes about a minute) …",
            out.display()
        );
    }
    let files = gearfe_gear::geometry::generate(&args.gear_file, &out, run_gmsh)
        .map_err(|e| e.to_string())?;
    for f in &files {
        eprintln!("wrote {}", f.display());
    }
    Ok(())
}
