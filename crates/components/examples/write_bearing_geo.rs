//! Writes the 2-D bearing `.geo` of one bearing of a components file at both roller phases,
//! with the meshing of its `fe` entry, next to its meshes:
//! `cargo run -p gearfe-components --example write_bearing_geo -- COMPONENTS_FILE.toml NAME`.
//! (`gearfe stiffness` does the same and runs gmsh by itself when a `.geo` is stale.)

use gearfe_components::bearing::fe::{mesh_paths, meshing};
use gearfe_components::bearing::geo::bearing_geo;
use gearfe_components::bearing::phases;
use gearfe_components::components_file::ComponentsFile;

fn main() {
    let a: Vec<String> = std::env::args().collect();
    if a.len() != 3 {
        eprintln!("usage: write_bearing_geo COMPONENTS_FILE NAME");
        std::process::exit(2);
    }
    let c = ComponentsFile::load(std::path::Path::new(&a[1])).unwrap_or_else(|e| {
        eprintln!("{e}");
        std::process::exit(1)
    });
    let Some(b) = c.bearings.iter().find(|b| b.name == a[2]) else {
        eprintln!("no bearing '{}' in {}", a[2], a[1]);
        std::process::exit(1)
    };
    for (name, phi) in phases(b) {
        let (Some(m), Some((_, geo))) = (meshing(b, phi), mesh_paths(&c, b, name)) else {
            eprintln!("bearing '{}' has no fe entry", b.name);
            std::process::exit(1)
        };
        std::fs::write(&geo, bearing_geo(b, &m)).unwrap_or_else(|e| {
            eprintln!("{}: {e}", geo.display());
            std::process::exit(1)
        });
        println!("wrote {}", geo.display());
    }
}
