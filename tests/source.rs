//! Reading the repository's own sources: what the doc-keeping tests (`equations.rs`,
//! `results_docs.rs`) need to check that a named function or test exists.

use std::path::Path;

/// The name a line declares as a function (`pub(crate) const fn name<…>(`), if it does.
pub fn declared_fn(line: &str) -> Option<&str> {
    let mut s = line.trim_start();
    for prefix in [
        "pub(crate) ",
        "pub(super) ",
        "pub ",
        "const ",
        "async ",
        "unsafe ",
    ] {
        s = s.strip_prefix(prefix).unwrap_or(s);
    }
    let rest = s.strip_prefix("fn ")?;
    let end = rest.find(|c: char| !(c.is_alphanumeric() || c == '_'))?;
    Some(&rest[..end])
}

/// Whether `test` (`path/file.rs::[mod::]name`, relative to `root`) is a `fn` of that file.
pub fn test_exists(root: &Path, test: &str) -> Result<(), String> {
    let (file, path) = test
        .split_once(".rs::")
        .ok_or_else(|| format!("`{test}` is not `path/file.rs::name`"))?;
    let file = root.join(format!("{file}.rs"));
    let name = path.rsplit("::").next().expect("a name");
    let text = std::fs::read_to_string(&file).map_err(|e| format!("{}: {e}", file.display()))?;
    if text.lines().any(|l| declared_fn(l) == Some(name)) {
        Ok(())
    } else {
        Err(format!("no `fn {name}` in {}", file.display()))
    }
}
