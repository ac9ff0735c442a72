//! The results docs (`docs/results/*.md`) cannot rot.
//!
//! Each number a test computes is marked in its doc (`<!--q:key-->6.071e4`) and checked by that
//! test through `gearfe_quoted`, which also rewrites them under `GEARFE_BLESS=1`. This test
//! checks, without running any model, that
//! - every marker has a number after it and a key unique in its doc,
//! - every marker's key is named by a test source that also names the doc, so none is orphaned,
//! - every test a results doc names (`path/file.rs::name`) is a `fn` of that file,
//! - every results doc but the index (whose example marker is not read) and `speed.md`
//!   (timings: machine-dependent) quotes at least one checked number.
//!
//! A failure names the file and line.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use gearfe_e2e::source::test_exists;

/// The repository's root folder (this test's own: the checkout being tested).
fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("tests/ sits in the repository")
        .to_path_buf()
}

/// Every `.rs` file under `dir`, recursively.
fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        let p = e.path();
        if p.is_dir() && !p.ends_with("target") {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The text of every Rust source of the workspace's crates and e2e tests.
fn sources() -> Vec<(PathBuf, String)> {
    let mut files = Vec::new();
    rust_files(&root().join("crates"), &mut files);
    rust_files(&root().join("tests"), &mut files);
    files
        .into_iter()
        .filter_map(|p| std::fs::read_to_string(&p).ok().map(|t| (p, t)))
        .collect()
}

/// The results docs: name (without `.md`) → text.
fn docs() -> BTreeMap<String, String> {
    let dir = root().join("docs/results");
    let mut out = BTreeMap::new();
    for e in std::fs::read_dir(&dir).expect("docs/results").flatten() {
        let p = e.path();
        if p.extension().is_some_and(|x| x == "md") {
            let name = p
                .file_stem()
                .expect("a name")
                .to_string_lossy()
                .into_owned();
            out.insert(name, std::fs::read_to_string(&p).expect("readable doc"));
        }
    }
    out
}

/// The test paths (`path/file.rs::name`) a doc names in backticks.
fn named_tests(text: &str) -> Vec<(usize, String)> {
    let mut out = Vec::new();
    for (i, l) in text.lines().enumerate() {
        for span in l.split('`').skip(1).step_by(2) {
            if span.contains(".rs::") && !span.contains(' ') {
                out.push((i + 1, span.to_string()));
            }
        }
    }
    out
}

#[test]
fn every_quoted_number_has_a_test_and_every_named_test_exists() {
    let sources = sources();
    let mut errors = Vec::new();
    for (doc, text) in docs() {
        let name = format!("docs/results/{doc}.md");
        // The index explains the marker with an example, which is not a quoted number.
        let markers = if doc == "README" {
            Vec::new()
        } else {
            gearfe_quoted::markers(&text)
        };
        if markers.is_empty() && doc != "README" && doc != "speed" {
            errors.push(format!("{name}: quotes no checked number (`<!--q:key-->`)"));
        }
        let mut seen: BTreeMap<&str, usize> = BTreeMap::new();
        for (line, key, numbers) in &markers {
            if numbers.is_none() {
                errors.push(format!("{name}:{line}: no number after the marker `{key}`"));
            }
            if let Some(first) = seen.insert(key, *line) {
                errors.push(format!(
                    "{name}:{line}: `{key}` is marked on line {first} too"
                ));
            }
            let doc_lit = format!("\"{doc}\"");
            let key_lit = format!("\"{key}\"");
            let named = sources
                .iter()
                .any(|(_, t)| t.contains(&doc_lit) && t.contains(&key_lit));
            if !named {
                errors.push(format!(
                    "{name}:{line}: no test source names `{key}` with `{doc}` \
                     (gearfe_quoted::number(\"{doc}\", \"{key}\", …))"
                ));
            }
        }
        for (line, test) in named_tests(&text) {
            if let Err(e) = test_exists(&root(), &test) {
                errors.push(format!("{name}:{line}: {e}"));
            }
        }
    }
    assert!(errors.is_empty(), "\n{}", errors.join("\n"));
}
