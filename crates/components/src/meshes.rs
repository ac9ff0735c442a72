//! The meshes generated from the components file (each shaft's 3-D mesh, each FE bearing's two
//! phase sections) follow the contract of [`gearfe_msh::fresh`]: the `.geo` is a pure function
//! of the components file ([`crate::shaft::geo::shaft_geo`], [`crate::bearing::geo::bearing_geo`])
//! and each `.msh` sits beside the `.geo` it was made from. A mesh is used only when that `.geo`
//! equals what the components file gives now; a missing or stale one is made with gmsh where it
//! is installed, and is an error naming the components file, the mesh, the reason and the fix
//! where it is not (so a changed shaft diameter is never computed on the old shaft's mesh).

use crate::error::ComponentsError;
use gearfe_msh::fresh::{ensure, Ensured, Source};
use gearfe_msh::gmsh::{Encoding, Gmsh, Mode};
use std::path::{Path, PathBuf};

/// How missing or stale meshes are made, and what errors name.
#[derive(Clone, Debug)]
pub struct Meshing {
    /// The gmsh program (a name on PATH or a path).
    pub gmsh: String,
    /// The components file, as errors show it.
    pub file: String,
}

impl Meshing {
    /// `gmsh` on PATH, for the components file `file`.
    pub fn new(file: &Path) -> Meshing {
        Meshing {
            gmsh: "gmsh".into(),
            file: file.display().to_string(),
        }
    }

    /// `gmsh` on PATH, for a components file known only by its folder `dir`
    /// ([`crate::components_file::ComponentsFile::dir`]).
    pub fn in_dir(dir: &Path) -> Meshing {
        Meshing {
            gmsh: "gmsh".into(),
            file: format!("the components file in {}", dir.display()),
        }
    }

    /// Another gmsh program.
    pub fn gmsh(mut self, gmsh: &str) -> Meshing {
        self.gmsh = gmsh.into();
        self
    }
}

const FIX_MISSING: &str = "install gmsh with `apt-get install gmsh` and run again, or make the mesh where gmsh is installed (see the README beside it) and copy it there";
const FIX_STALE: &str = "install gmsh with `apt-get install gmsh`, or revert the components file to the committed geometry";

/// The `.geo` a mesh is made from: the `.msh` path with the extension `.geo`.
pub fn geo_of(msh: &Path) -> PathBuf {
    msh.with_extension("geo")
}

/// Makes sure `msh` is fresh for the `.geo` text `text` (the components file's now): reused, or
/// made from `geo` by gmsh in `dim` dimensions with second-order elements (binary MSH 4.1, the
/// commands of `meshes/shafts/README.md` and `meshes/bearings/README.md`).
pub fn ensure_mesh(
    meshing: &Meshing,
    msh: &Path,
    geo: &Path,
    text: &str,
    dim: u8,
) -> Result<Ensured, ComponentsError> {
    let src = Source {
        geo,
        text,
        part: "the components file",
        fix_missing: FIX_MISSING,
        fix_stale: FIX_STALE,
    };
    let gmsh = Gmsh::new(Mode::Mesh { dim, order: 2 })
        .program(&meshing.gmsh)
        .encoding(Encoding::Binary)
        .verbosity(1);
    let mut make = |_: &Path, geo: &Path, out: &Path| gmsh.run(geo, out).map_err(|e| e.to_string());
    ensure(&src, msh, &[], &mut make).map_err(|message| ComponentsError::Input {
        what: meshing.file.clone(),
        message,
    })
}
