//! Running gmsh on a written `.geo` through [`gearfe_msh::gmsh`], with the gear crate's hint
//! (only where gmsh is installed: the committed meshes under `meshes/gears` make everything
//! else independent of it).

use gearfe_msh::gmsh::{Gmsh, Mode};
use std::path::Path;

pub use gearfe_msh::gmsh::ASCII_LIMIT_BYTES;

/// What to do without gmsh, appended to the not-installed message.
const HINT: &str = ", or use the committed meshes under meshes/gears";

/// Meshes `geo` into `msh` (MSH 4.1; ASCII when the result is under 1 MiB, else binary) with
/// `gmsh -<dim> -order <order>`. gmsh must be on PATH.
pub fn run_gmsh(geo: &Path, msh: &Path, dim: u8, order: u8) -> Result<(), String> {
    run_gmsh_with("gmsh", geo, msh, dim, order, &[])
}

/// [`run_gmsh`] with another gmsh executable and extra arguments (e.g. `-setnumber refine 0.5`).
pub fn run_gmsh_with(
    program: &str,
    geo: &Path,
    msh: &Path,
    dim: u8,
    order: u8,
    extra: &[&str],
) -> Result<(), String> {
    Gmsh::new(Mode::Mesh { dim, order })
        .program(program)
        .args(extra)
        .hint(HINT)
        .run(geo, msh)
        .map_err(|e| e.to_string())
}

/// Runs a `.geo` that meshes itself (`Mesh 2;` and a plugin in the script, e.g. the cracked
/// gear of [`super::crack`]) and saves the result ([`Mode::Script`]), ASCII or binary as
/// [`run_gmsh`].
pub fn run_gmsh_script(
    program: &str,
    geo: &Path,
    msh: &Path,
    extra: &[&str],
) -> Result<(), String> {
    Gmsh::new(Mode::Script)
        .program(program)
        .args(extra)
        .hint(HINT)
        .run(geo, msh)
        .map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn missing_gmsh_is_a_clear_error() {
        let dir = std::env::temp_dir();
        let geo = dir.join("gearfe_gear_missing_gmsh_test.geo");
        std::fs::write(&geo, "Point(1) = {0, 0, 0};\n").unwrap();
        let e = run_gmsh_with(
            "gmsh-definitely-not-installed",
            &geo,
            &dir.join("x.msh"),
            2,
            2,
            &[],
        )
        .unwrap_err();
        assert!(
            e.contains("not found on PATH") && e.contains("apt-get install gmsh"),
            "{e}"
        );
        assert!(e.contains("meshes/gears"));
        let e = run_gmsh(&geo, &dir.join("x.msh"), 4, 2).unwrap_err();
        assert!(e.contains("dimension"));
        let _ = std::fs::remove_file(&geo);
    }
}
