//! Running gmsh on a written `.geo`: the one place the workspace starts it (gear sectors and
//! cracked gears in `gearfe-gear`, bearing sections in `gearfe-components`, the benchmark
//! meshes of `gearfe bench`). gmsh is needed only where a mesh is made: the committed meshes
//! make everything else independent of it.
//!
//! A run is `PROGRAM GEO <mode> -format msh41 -v <verbosity> <args> [-bin] -o MSH`, where the
//! mode is `-<dim> -order <order>` ([`Mode::Mesh`]) or `-save` ([`Mode::Script`], for a `.geo`
//! that meshes itself). It fails when gmsh cannot be started (not installed: the message says
//! how to install it, then the caller's [`Gmsh::hint`]), exits with an error, prints an
//! `Error` line (gmsh 4 exits with 0 after some errors) or writes no `.msh`; the message then
//! holds the `.geo` path and gmsh's output (standard output and error; its first 30 and last 10
//! lines when longer).
//!
//! ```no_run
//! use gearfe_msh::gmsh::{Encoding, Gmsh, Mode};
//! use std::path::Path;
//! Gmsh::new(Mode::Mesh { dim: 2, order: 2 })
//!     .encoding(Encoding::Binary)
//!     .args(&["-setnumber", "refine", "0.5"])
//!     .hint(", or use the committed meshes")
//!     .run(Path::new("gear.geo"), Path::new("gear.msh"))?;
//! # Ok::<(), gearfe_msh::gmsh::GmshError>(())
//! ```

use std::path::{Path, PathBuf};
use std::process::Command;

/// Files larger than this are written in binary MSH 4.1 by [`Encoding::AsciiUpTo`]'s default,
/// smaller ones in ASCII (readable in a diff).
pub const ASCII_LIMIT_BYTES: u64 = 1 << 20;

/// What gmsh does with the `.geo`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// `-<dim> -order <order>`: mesh the model in `dim` (1, 2 or 3) with elements of `order`
    /// (1 or 2).
    Mesh {
        /// Mesh dimension.
        dim: u8,
        /// Element order.
        order: u8,
    },
    /// `-save`: the script meshes itself (`Mesh 2;` and e.g. a plugin) and gmsh saves the
    /// result; a `-2` would mesh the model a second time after the script.
    Script,
}

/// How the `.msh` (MSH 4.1) is encoded.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Encoding {
    /// Binary (`-bin`).
    Binary,
    /// ASCII when the result is at most this many bytes, else binary (gmsh runs a second time).
    AsciiUpTo(u64),
}

/// One way of running gmsh (see the module doc); [`Gmsh::run`] runs it on a `.geo`.
#[derive(Clone, Debug)]
pub struct Gmsh {
    program: String,
    mode: Mode,
    encoding: Encoding,
    verbosity: u8,
    args: Vec<String>,
    hint: String,
}

/// Why gmsh did not make the mesh.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum GmshError {
    /// A mode gmsh does not have.
    #[error("{0}")]
    Mode(String),
    /// The `.geo` is not there.
    #[error("{}: no such .geo file", .geo.display())]
    NoGeo {
        /// The `.geo` path.
        geo: PathBuf,
    },
    /// The program is not installed (not on PATH).
    #[error("{program} not found on PATH: install it with `apt-get install gmsh` (or from https://gmsh.info){hint}")]
    NotFound {
        /// The program run.
        program: String,
        /// The caller's alternative (e.g. the committed meshes).
        hint: String,
    },
    /// The program could not be started for another reason.
    #[error("could not run {program}: {message}")]
    Spawn {
        /// The program run.
        program: String,
        /// The system's message.
        message: String,
    },
    /// gmsh ran and failed.
    #[error("{program} failed on {} ({status}):\n{log}", .geo.display())]
    Failed {
        /// The program run.
        program: String,
        /// The `.geo` it ran on.
        geo: PathBuf,
        /// Its exit status, or what was wrong with a zero exit.
        status: String,
        /// Its standard output and error.
        log: String,
    },
}

impl Gmsh {
    /// `gmsh` on PATH in `mode`, ASCII up to [`ASCII_LIMIT_BYTES`], verbosity 2 (errors and
    /// warnings), no extra arguments, no hint.
    pub fn new(mode: Mode) -> Gmsh {
        Gmsh {
            program: "gmsh".into(),
            mode,
            encoding: Encoding::AsciiUpTo(ASCII_LIMIT_BYTES),
            verbosity: 2,
            args: Vec::new(),
            hint: String::new(),
        }
    }

    /// Another gmsh executable (a path, or a name on PATH).
    pub fn program(mut self, program: &str) -> Gmsh {
        self.program = program.into();
        self
    }

    /// The encoding of the `.msh`.
    pub fn encoding(mut self, encoding: Encoding) -> Gmsh {
        self.encoding = encoding;
        self
    }

    /// gmsh's `-v` level (0 silent … 5 everything; 1 errors, 2 warnings too).
    pub fn verbosity(mut self, verbosity: u8) -> Gmsh {
        self.verbosity = verbosity;
        self
    }

    /// Extra arguments (e.g. `-setnumber refine 0.5`).
    pub fn args(mut self, args: &[&str]) -> Gmsh {
        self.args.extend(args.iter().map(|a| a.to_string()));
        self
    }

    /// Appended to the not-installed message: what else the user can do (start it with ", ").
    pub fn hint(mut self, hint: &str) -> Gmsh {
        self.hint = hint.into();
        self
    }

    /// Meshes `geo` into `msh` (see the module doc).
    pub fn run(&self, geo: &Path, msh: &Path) -> Result<(), GmshError> {
        let mode: Vec<String> = match self.mode {
            Mode::Mesh { dim, order } => {
                if !(1..=3).contains(&dim) {
                    return Err(GmshError::Mode(format!(
                        "gmsh dimension must be 1, 2 or 3, got {dim}"
                    )));
                }
                if !(1..=2).contains(&order) {
                    return Err(GmshError::Mode(format!(
                        "element order must be 1 or 2, got {order}"
                    )));
                }
                vec![format!("-{dim}"), "-order".into(), order.to_string()]
            }
            Mode::Script => vec!["-save".into()],
        };
        if !geo.is_file() {
            return Err(GmshError::NoGeo { geo: geo.into() });
        }
        match self.encoding {
            Encoding::Binary => self.once(geo, msh, &mode, true),
            Encoding::AsciiUpTo(limit) => {
                self.once(geo, msh, &mode, false)?;
                let size = std::fs::metadata(msh).map_or(0, |m| m.len());
                if size > limit {
                    self.once(geo, msh, &mode, true)?;
                }
                Ok(())
            }
        }
    }

    fn once(&self, geo: &Path, msh: &Path, mode: &[String], binary: bool) -> Result<(), GmshError> {
        let mut cmd = Command::new(&self.program);
        cmd.arg(geo)
            .args(mode)
            .args(["-format", "msh41", "-v", &self.verbosity.to_string()])
            .args(&self.args);
        if binary {
            cmd.arg("-bin");
        }
        cmd.arg("-o").arg(msh);
        let out = cmd.output().map_err(|e| {
            if e.kind() == std::io::ErrorKind::NotFound {
                GmshError::NotFound {
                    program: self.program.clone(),
                    hint: self.hint.clone(),
                }
            } else {
                GmshError::Spawn {
                    program: self.program.clone(),
                    message: e.to_string(),
                }
            }
        })?;
        let log = String::from_utf8_lossy(&out.stdout).to_string()
            + &String::from_utf8_lossy(&out.stderr);
        let status = if !out.status.success() {
            Some(out.status.to_string())
        } else if log.contains("Error") {
            Some("it printed an error".to_string())
        } else if !msh.is_file() {
            Some(format!("it wrote no {}", msh.display()))
        } else {
            None
        };
        match status {
            None => Ok(()),
            Some(status) => Err(GmshError::Failed {
                program: self.program.clone(),
                geo: geo.into(),
                status,
                log: shorten(log.trim()),
            }),
        }
    }
}

/// The log's first 30 and last 10 lines when it is longer (a broken `.geo` can make gmsh
/// print the same error thousands of times).
fn shorten(log: &str) -> String {
    const HEAD: usize = 30;
    const TAIL: usize = 10;
    let lines: Vec<&str> = log.lines().collect();
    if lines.len() <= HEAD + TAIL {
        return log.to_string();
    }
    format!(
        "{}\n… ({} lines left out) …\n{}",
        lines[..HEAD].join("\n"),
        lines.len() - HEAD - TAIL,
        lines[lines.len() - TAIL..].join("\n")
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errors_say_what_to_do() {
        let dir = std::env::temp_dir();
        let geo = dir.join("gearfe_msh_missing_gmsh_test.geo");
        std::fs::write(&geo, "Point(1) = {0, 0, 0};\n").unwrap();
        let msh = dir.join("gearfe_msh_missing_gmsh_test.msh");
        let e = Gmsh::new(Mode::Mesh { dim: 2, order: 2 })
            .program("gmsh-definitely-not-installed")
            .hint(", or use the committed meshes")
            .run(&geo, &msh)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("gmsh-definitely-not-installed not found on PATH")
                && e.contains("apt-get install gmsh")
                && e.ends_with(", or use the committed meshes"),
            "{e}"
        );
        let e = Gmsh::new(Mode::Mesh { dim: 4, order: 2 }).run(&geo, &msh);
        assert!(e.unwrap_err().to_string().contains("dimension"));
        let e = Gmsh::new(Mode::Mesh { dim: 2, order: 3 }).run(&geo, &msh);
        assert!(e.unwrap_err().to_string().contains("order"));
        let none = dir.join("gearfe_msh_no_such.geo");
        let e = Gmsh::new(Mode::Script).run(&none, &msh).unwrap_err();
        assert!(e
            .to_string()
            .ends_with("gearfe_msh_no_such.geo: no such .geo file"));
        // A program that fails: its output and the .geo are in the message.
        let e = Gmsh::new(Mode::Script)
            .program("false")
            .run(&geo, &msh)
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("false failed on ") && e.contains("gearfe_msh_missing_gmsh_test.geo"),
            "{e}"
        );
        let _ = std::fs::remove_file(&geo);
        let long: Vec<String> = (0..100).map(|i| format!("Error   : line {i}")).collect();
        let s = shorten(&long.join("\n"));
        assert!(
            s.contains("line 29\n… (60 lines left out) …\nError   : line 90"),
            "{s}"
        );
        assert!(s.ends_with("line 99"));
    }
}
