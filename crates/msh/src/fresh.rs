//! Is a mesh still made from the geometry its part file describes now?
//!
//! The contract every mesh generated from a part file (gear file, components file) follows: the
//! `.geo` source is a pure function of the part file, and every `.msh` is meshed from the `.geo`
//! beside it (one `.geo` may serve several meshes, e.g. refinement levels or crack depths). A
//! mesh is *fresh* when its `.msh` exists and the `.geo` on disk equals what the part file gives
//! now; otherwise the geometry (or the code that writes it) changed since the mesh was made, and
//! using the mesh would give a silently wrong answer.
//!
//! [`ensure`] reuses a fresh mesh and remakes a missing or stale one with the caller's gmsh run
//! (one [`crate::gmsh::Gmsh`]); when that fails (gmsh not installed, or gmsh's error) the error
//! names the mesh, the part file, why the mesh cannot be used and the fix. A stale `.geo` is
//! replaced only after every existing mesh made from it has been remade (each into a temporary
//! file renamed into place), so an interrupted or failed regeneration never leaves a new `.geo`
//! beside an old mesh: such a mesh would look fresh.

use std::path::{Path, PathBuf};

/// State of one mesh.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MeshState {
    /// The `.msh` exists and its `.geo` equals the part file's.
    Fresh,
    /// The `.msh` file does not exist.
    Missing,
    /// The `.geo` beside the `.msh` is missing or differs from the part file's.
    Stale,
}

/// What [`ensure`] did.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ensured {
    /// The existing mesh is used as it is.
    Reused,
    /// The mesh was (re)made; the state it was in before.
    Regenerated(MeshState),
}

/// A `.geo` source and what the part file gives for it now.
#[derive(Debug, Clone, Copy)]
pub struct Source<'a> {
    /// The `.geo` beside the meshes.
    pub geo: &'a Path,
    /// Its text as the part file gives it now.
    pub text: &'a str,
    /// The part file, for messages (e.g. `the gear file meshes/gears/rig_gears.toml`).
    pub part: &'a str,
    /// What to do when a mesh is missing and cannot be made.
    pub fix_missing: &'a str,
    /// What to do when a mesh is stale and cannot be remade.
    pub fix_stale: &'a str,
}

/// The state of mesh `msh` made from `src`.
pub fn state(src: &Source, msh: &Path) -> MeshState {
    if !msh.is_file() {
        return MeshState::Missing;
    }
    match std::fs::read_to_string(src.geo) {
        Ok(text) if text == src.text => MeshState::Fresh,
        _ => MeshState::Stale,
    }
}

/// `dir/.NAME.new.EXT` for `dir/NAME.EXT`: the temporary file a regeneration writes (gmsh reads
/// a `.geo` by its extension, so it is kept).
fn temporary(path: &Path) -> PathBuf {
    let stem = path.file_stem().unwrap_or_default().to_string_lossy();
    let ext = path
        .extension()
        .map_or(String::new(), |e| format!(".{}", e.to_string_lossy()));
    path.with_file_name(format!(".{stem}.new{ext}"))
}

/// Makes sure mesh `msh` made from `src` is fresh (see the module doc). `siblings` are the other
/// meshes made from the same `.geo` (those that exist are remade with it when it is stale);
/// `make(msh, geo, out)` meshes `geo` into `out` for the mesh whose final path is `msh`
/// (a [`crate::gmsh::Gmsh`] run, with the mesh's own arguments).
pub fn ensure(
    src: &Source,
    msh: &Path,
    siblings: &[PathBuf],
    make: &mut dyn FnMut(&Path, &Path, &Path) -> Result<(), String>,
) -> Result<Ensured, String> {
    let before = state(src, msh);
    if before == MeshState::Fresh {
        return Ok(Ensured::Reused);
    }
    let geo_fresh = std::fs::read_to_string(src.geo).is_ok_and(|t| t == src.text);
    let mut targets = vec![msh.to_path_buf()];
    if !geo_fresh {
        targets.extend(
            siblings
                .iter()
                .filter(|s| s.as_path() != msh && s.is_file())
                .cloned(),
        );
    }
    let (why, fix) = match before {
        MeshState::Missing => (
            format!("{} does not exist", msh.display()),
            src.fix_missing,
        ),
        _ => (
            format!(
                "{} is stale: the geometry of {} changed since it was made ({} differs from what {} gives now)",
                msh.display(),
                src.part,
                src.geo.file_name().unwrap_or_default().to_string_lossy(),
                src.part
            ),
            src.fix_stale,
        ),
    };
    let tmp_geo = temporary(src.geo);
    let io = |p: &Path, e: std::io::Error| format!("{}: {e}", p.display());
    std::fs::write(&tmp_geo, src.text).map_err(|e| io(&tmp_geo, e))?;
    let mut made = Vec::new();
    for t in &targets {
        let out = temporary(t);
        let r = make(t, &tmp_geo, &out).and_then(|()| {
            if out.is_file() {
                Ok(())
            } else {
                Err(format!("no {} was written", out.display()))
            }
        });
        if let Err(e) = r {
            for o in made.iter().map(|(o, _)| o).chain([&out]) {
                let _ = std::fs::remove_file(o);
            }
            let _ = std::fs::remove_file(&tmp_geo);
            return Err(format!("{why}, and it could not be made: {e}\n({fix})"));
        }
        made.push((out, t.clone()));
    }
    // Meshes first, the `.geo` last: a mesh beside the old `.geo` is stale, never fresh.
    for (out, t) in &made {
        std::fs::rename(out, t).map_err(|e| io(t, e))?;
    }
    std::fs::rename(&tmp_geo, src.geo).map_err(|e| io(src.geo, e))?;
    Ok(Ensured::Regenerated(before))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let d =
            std::env::temp_dir().join(format!("gearfe_msh_fresh_{name}_{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    fn source<'a>(geo: &'a Path, text: &'a str) -> Source<'a> {
        Source {
            geo,
            text,
            part: "the part file p.toml",
            fix_missing: "make it",
            fix_stale: "revert p.toml",
        }
    }

    /// A "mesher" that copies the `.geo` into the mesh, so a mesh records its source.
    fn copy(_: &Path, geo: &Path, out: &Path) -> Result<(), String> {
        std::fs::copy(geo, out)
            .map(|_| ())
            .map_err(|e| e.to_string())
    }

    #[test]
    fn a_stale_geo_is_replaced_after_all_its_meshes() {
        let d = scratch("siblings");
        let (geo, a, b) = (d.join("g.geo"), d.join("a.msh"), d.join("b.msh"));
        for f in [&geo, &a, &b] {
            std::fs::write(f, "old").unwrap();
        }
        let src = source(&geo, "new");
        assert_eq!(state(&src, &a), MeshState::Stale);
        let sib = [a.clone(), b.clone(), d.join("c.msh")];
        // Without a mesher: refused, nothing changed, the temporaries gone.
        let err = ensure(&src, &a, &sib, &mut |_, _, _| Err("gmsh not found".into())).unwrap_err();
        for needle in [
            "a.msh is stale",
            "the part file p.toml",
            "g.geo differs",
            "gmsh not found",
            "(revert p.toml)",
        ] {
            assert!(err.contains(needle), "`{err}` should contain `{needle}`");
        }
        assert_eq!(std::fs::read_to_string(&geo).unwrap(), "old");
        assert_eq!(std::fs::read_dir(&d).unwrap().count(), 3);
        // A mesher that fails on the second mesh: the `.geo` stays old, so `b` stays stale.
        let mut n = 0;
        let mut second_fails = |m: &Path, g: &Path, o: &Path| {
            n += 1;
            if n == 2 {
                Err("boom".into())
            } else {
                copy(m, g, o)
            }
        };
        assert!(ensure(&src, &a, &sib, &mut second_fails).is_err());
        assert_eq!(state(&src, &b), MeshState::Stale);
        assert_eq!(std::fs::read_dir(&d).unwrap().count(), 3);
        // With a mesher: both existing meshes remade, the missing sibling left missing.
        assert_eq!(
            ensure(&src, &a, &sib, &mut copy).unwrap(),
            Ensured::Regenerated(MeshState::Stale)
        );
        for m in [&a, &b] {
            assert_eq!(std::fs::read_to_string(m).unwrap(), "new");
            assert_eq!(state(&src, m), MeshState::Fresh);
        }
        assert_eq!(state(&src, &d.join("c.msh")), MeshState::Missing);
        assert_eq!(ensure(&src, &b, &sib, &mut copy).unwrap(), Ensured::Reused);
        // A missing mesh of a fresh `.geo`: only that mesh is made.
        let err = ensure(&src, &sib[2], &sib, &mut |_, _, _| Err("no".into())).unwrap_err();
        assert!(
            err.contains("c.msh does not exist") && err.ends_with("(make it)"),
            "{err}"
        );
        assert_eq!(
            ensure(&src, &sib[2], &sib, &mut copy).unwrap(),
            Ensured::Regenerated(MeshState::Missing)
        );
        let _ = std::fs::remove_dir_all(&d);
    }
}
