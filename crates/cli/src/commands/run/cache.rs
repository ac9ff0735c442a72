//! The stiffness cache of `gearfe run`: the FE results of a part (one gear stage, or the shafts
//! and bearings) are reused only when nothing they depend on changed. The key is the SHA-256 of
//! everything that could change them: the program itself (so a rebuilt solver never serves old
//! numbers), the run's settings, the part's input file and its meshes — for a gear stage the
//! meshes its FE reads at the run's level (whole 2-D gears and cracked pinions, `.msh` and
//! `.geo`), for the shafts and bearings each
//! shaft mesh and, when the bearing FE runs, each bearing's phase meshes and `.geo` (taken from
//! the parsed part file, not by scanning its text). Hashing more than is needed can only cost
//! a recomputation, never a stale result. The key and the per-file hashes (the provenance
//! of the stiffnesses) are written to `cache.json` in the part's folder, last, so an
//! interrupted run leaves no valid key. With them go the SHA-256 of each output the part wrote
//! (its `stiffness.json`, …): a cached part is reused only when every output is still the file
//! it wrote ([`check_outputs`]), so a deleted, truncated or hand-edited result is recomputed,
//! never served.

use sha2::{Digest, Sha256};
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// One hashed input.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Input {
    pub file: String,
    pub sha256: String,
}

/// The key of a run and what went into it.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct CacheKey {
    pub key_sha256: String,
    /// The settings hashed besides the files (level, stages, program version).
    pub settings: String,
    pub inputs: Vec<Input>,
}

/// SHA-256 of a file's bytes, lower-case hex (also the mesh provenance of `gearfe stiffness`).
pub(crate) fn sha256_file(path: &Path) -> Result<String, String> {
    let bytes = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(format!("{:x}", Sha256::digest(&bytes)))
}

/// Every regular file directly in `dir`, sorted (sub-folders are not searched).
fn files_in(dir: &Path) -> Result<Vec<PathBuf>, String> {
    let mut v = Vec::new();
    for e in std::fs::read_dir(dir).map_err(|e| format!("{}: {e}", dir.display()))? {
        let p = e.map_err(|e| format!("{}: {e}", dir.display()))?.path();
        if p.is_file() {
            v.push(p);
        }
    }
    v.sort();
    Ok(v)
}

/// SHA-256 of the running executable, computed once per process.
fn executable_sha256() -> Result<String, String> {
    static EXE: std::sync::OnceLock<Result<String, String>> = std::sync::OnceLock::new();
    EXE.get_or_init(|| {
        let exe = std::env::current_exe().map_err(|e| format!("the gearfe executable: {e}"))?;
        sha256_file(&exe)
    })
    .clone()
}

/// The key of `files` plus every file in each of `dirs`, with `settings` (any text that
/// changes the results). The running executable is always included.
pub fn cache_key(files: &[PathBuf], dirs: &[PathBuf], settings: &str) -> Result<CacheKey, String> {
    let mut all: BTreeSet<PathBuf> = files.iter().cloned().collect();
    for d in dirs {
        all.extend(files_in(d)?);
    }
    let mut inputs = vec![Input {
        file: "<gearfe executable>".into(),
        sha256: executable_sha256()?,
    }];
    for f in &all {
        inputs.push(Input {
            file: f.display().to_string(),
            sha256: sha256_file(f)?,
        });
    }
    let mut h = Sha256::new();
    h.update(settings.as_bytes());
    for i in &inputs {
        // Names are hashed too: a file renamed or moved is another input.
        h.update([0u8]);
        h.update(i.file.as_bytes());
        h.update([0u8]);
        h.update(i.sha256.as_bytes());
    }
    Ok(CacheKey {
        key_sha256: format!("{:x}", h.finalize()),
        settings: settings.to_string(),
        inputs,
    })
}

/// What `cache.json` holds: the key and the outputs the part wrote with it.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Stored {
    #[serde(flatten)]
    pub key: CacheKey,
    /// Each output file (its name in the part's folder) and its SHA-256 as written.
    pub outputs: Vec<Input>,
}

/// What `dir/cache.json` holds, if it is there and complete (a file without `outputs` is not a
/// valid record: the part is recomputed).
pub fn stored(dir: &Path) -> Option<Stored> {
    let text = std::fs::read_to_string(dir.join("cache.json")).ok()?;
    serde_json::from_str(&text).ok()
}

/// Writes `dir/cache.json` with `key` and the SHA-256 of each of `outputs` (files in `dir`),
/// after every result of the run is written.
pub fn store_key(dir: &Path, key: &CacheKey, outputs: &[&str]) -> Result<(), String> {
    let outputs = outputs
        .iter()
        .map(|f| {
            Ok(Input {
                file: f.to_string(),
                sha256: sha256_file(&dir.join(f))?,
            })
        })
        .collect::<Result<Vec<_>, String>>()?;
    let record = Stored {
        key: key.clone(),
        outputs,
    };
    let path = dir.join("cache.json");
    let text = serde_json::to_string_pretty(&record).map_err(|e| e.to_string())?;
    gearfe_stiffness::write_atomic(&path, text.as_bytes())
        .map_err(|e| format!("{}: {e}", path.display()))
}

/// Whether every file of `outputs` in `dir` is still what the part wrote (`record`): `Err`
/// says which is not and why (missing, not recorded, or its SHA-256 differs: truncated or
/// edited since).
pub fn check_outputs(dir: &Path, record: &Stored, outputs: &[&str]) -> Result<(), String> {
    for f in outputs {
        let path = dir.join(f);
        if !path.is_file() {
            return Err(format!("{} is missing", path.display()));
        }
        let Some(want) = record.outputs.iter().find(|o| o.file == *f) else {
            return Err(format!("{} has no SHA-256 in cache.json", path.display()));
        };
        let got = sha256_file(&path)?;
        if got != want.sha256 {
            return Err(format!(
                "{} changed since it was written (SHA-256 {}… instead of {}… in cache.json: truncated or edited)",
                path.display(),
                &got[..12],
                &want.sha256[..want.sha256.len().min(12)]
            ));
        }
    }
    Ok(())
}

/// Removes `dir/cache.json` before a recomputation, so a run that fails half-way is not
/// mistaken for a complete one next time.
pub fn invalidate(dir: &Path) -> Result<(), String> {
    let path = dir.join("cache.json");
    match std::fs::remove_file(&path) {
        Ok(()) => Ok(()),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(()),
        Err(e) => Err(format!("{}: {e}", path.display())),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("gearfe_cache_{name}_{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn sha256_of_abc_is_the_fips_180_2_example() {
        // FIPS 180-2, appendix B.1.
        let d = scratch("abc");
        std::fs::write(d.join("abc"), "abc").unwrap();
        assert_eq!(
            sha256_file(&d.join("abc")).unwrap(),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
        );
    }

    #[test]
    fn key_changes_with_any_input_and_only_then() {
        let d = scratch("key");
        let meshes = d.join("meshes");
        std::fs::create_dir_all(&meshes).unwrap();
        std::fs::write(d.join("a.toml"), "x = 1").unwrap();
        std::fs::write(meshes.join("m.msh"), "mesh").unwrap();
        let key = || {
            cache_key(
                &[d.join("a.toml")],
                std::slice::from_ref(&meshes),
                "level=default",
            )
            .unwrap()
        };
        let k0 = key();
        assert_eq!(key(), k0, "same inputs, same key");
        std::fs::write(meshes.join("m.msh"), "mesh!").unwrap();
        let k1 = key();
        assert_ne!(k1.key_sha256, k0.key_sha256, "a mesh changed");
        std::fs::write(meshes.join("n.msh"), "new").unwrap();
        let k2 = key();
        assert_ne!(k2.key_sha256, k1.key_sha256, "a mesh added");
        std::fs::write(d.join("a.toml"), "x = 2").unwrap();
        assert_ne!(key().key_sha256, k2.key_sha256, "a setting file changed");
        let k3 = key();
        let other = cache_key(
            &[d.join("a.toml")],
            std::slice::from_ref(&meshes),
            "level=fine",
        )
        .unwrap();
        assert_ne!(other.key_sha256, k3.key_sha256, "another level");
        store_key(&d, &k3, &[]).unwrap();
        assert_eq!(stored(&d).map(|s| s.key), Some(k3));
        invalidate(&d).unwrap();
        assert_eq!(stored(&d), None);
        invalidate(&d).unwrap();
    }

    #[test]
    fn an_output_changed_after_it_was_stored_is_found() {
        let d = scratch("outputs");
        std::fs::write(d.join("a.toml"), "x = 1").unwrap();
        let key = cache_key(&[d.join("a.toml")], &[], "s").unwrap();
        std::fs::write(d.join("stiffness.json"), "{\"k\": 1.0}").unwrap();
        store_key(&d, &key, &["stiffness.json"]).unwrap();
        let rec = stored(&d).unwrap();
        assert_eq!(rec.key, key);
        assert_eq!(check_outputs(&d, &rec, &["stiffness.json"]), Ok(()));
        let other = check_outputs(&d, &rec, &["components.json"]).unwrap_err();
        assert!(other.ends_with("components.json is missing"), "{other}");
        std::fs::write(d.join("components.json"), "{}").unwrap();
        let other = check_outputs(&d, &rec, &["components.json"]).unwrap_err();
        assert!(other.contains("has no SHA-256 in cache.json"), "{other}");
        for (what, text) in [("truncated", "{\"k\": 1"), ("edited", "{\"k\": 2.0}")] {
            std::fs::write(d.join("stiffness.json"), text).unwrap();
            let e = check_outputs(&d, &rec, &["stiffness.json"]).unwrap_err();
            assert!(
                e.contains("stiffness.json changed since it was written"),
                "{what}: {e}"
            );
        }
        std::fs::remove_file(d.join("stiffness.json")).unwrap();
        let e = check_outputs(&d, &rec, &["stiffness.json"]).unwrap_err();
        assert!(e.ends_with("stiffness.json is missing"), "{e}");
        // A record without outputs (or none at all) is no record.
        std::fs::write(d.join("cache.json"), serde_json::to_string(&key).unwrap()).unwrap();
        assert_eq!(stored(&d), None);
    }
}
