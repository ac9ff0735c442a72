//! Writes the gmsh `.geo` of every shaft of a components file into a folder:
//! `cargo run -p gearfe-components --example write_shaft_geo -- COMPONENTS_FILE.toml OUT_DIR`.

use gearfe_components::components_file::ComponentsFile;
use gearfe_components::shaft::geo::shaft_geo;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.len() != 3 {
        eprintln!("usage: write_shaft_geo COMPONENTS_FILE.toml OUT_DIR");
        std::process::exit(2);
    }
    let c = match ComponentsFile::load(std::path::Path::new(&args[1])) {
        Ok(c) => c,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(1);
        }
    };
    for s in &c.shafts {
        let path = std::path::Path::new(&args[2]).join(format!("{}.geo", s.name));
        if let Err(e) = std::fs::write(&path, shaft_geo(s)) {
            eprintln!("{}: {e}", path.display());
            std::process::exit(1);
        }
        println!("wrote {}", path.display());
    }
}
