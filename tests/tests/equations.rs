//! The equation map (`docs/equations.md`) stays true.
//!
//! Every row of its tables names an equation (its tag: `Paper eq 4`, `Paper eqs 5–16`,
//! `ISO 6336-1:2019 §9`, …), the function that implements it (`crate::module::function` or
//! `crate::module::Type::method`) and the tests that check it (`path/to/file.rs::name`). This test
//! checks, row by row, that
//! - the function resolves to a `fn` in the right source file (crate names from
//!   `crates/*/Cargo.toml`, modules as `<path>.rs` or `<path>/mod.rs`, a method inside an
//!   `impl` of its type),
//! - that function's doc comment carries the row's tag, spelled exactly so,
//! - every named test is a `fn` in the named file,
//! - each of the paper's eqs 1–34 has exactly one row (one owner), and no tag has two rows.
//!
//! A failure names the row.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use gearfe_e2e::source::{declared_fn, test_exists};

/// The repository's root folder (this test's own, not `gearfe_e2e::root`'s, so that it is the
/// checkout being tested even where the library was built in another one).
fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("tests/ sits in the repository")
        .to_path_buf()
}

/// One row of the map's tables.
struct Row {
    line: usize,
    text: String,
    tag: String,
    function: String,
    tests: Vec<String>,
}

/// The text between each pair of backticks of `cell`.
fn code_spans(cell: &str) -> Vec<String> {
    cell.split('`')
        .skip(1)
        .step_by(2)
        .map(|s| s.trim().to_string())
        .filter(|s| !s.is_empty())
        .collect()
}

/// The rows of every 4-column table (equation | formula | function | tests) of the map.
fn rows(map: &str) -> Vec<Row> {
    let mut out = Vec::new();
    for (i, l) in map.lines().enumerate() {
        let l = l.trim();
        if !l.starts_with('|') || l.starts_with("|---") || l.starts_with("| ---") {
            continue;
        }
        let cells: Vec<&str> = l.trim_matches('|').split('|').map(str::trim).collect();
        if cells.len() != 4 || cells[0] == "equation" {
            continue;
        }
        let function = code_spans(cells[2]);
        out.push(Row {
            line: i + 1,
            text: l.to_string(),
            tag: cells[0].to_string(),
            function: function.first().cloned().unwrap_or_default(),
            tests: code_spans(cells[3]),
        });
    }
    out
}

/// Crate name (as Rust spells it: `gearfe_lpm`) → its `src` folder, from `crates/*/Cargo.toml`.
fn crates() -> BTreeMap<String, PathBuf> {
    let mut map = BTreeMap::new();
    for entry in std::fs::read_dir(root().join("crates")).expect("crates/") {
        let dir = entry.expect("crates/ entry").path();
        let Ok(toml) = std::fs::read_to_string(dir.join("Cargo.toml")) else {
            continue;
        };
        let name = toml
            .lines()
            .find_map(|l| {
                let l = l.trim();
                l.strip_prefix("name")
                    .map(|r| r.trim_start())
                    .and_then(|r| r.strip_prefix('='))
                    .map(|r| r.trim().trim_matches('"').to_string())
            })
            .expect("a package name");
        map.insert(name.replace('-', "_"), dir.join("src"));
    }
    map
}

/// The source file of module `path` (segments after the crate) under `src`, if there is one.
fn module_file(src: &Path, path: &[&str]) -> Option<PathBuf> {
    if path.is_empty() {
        return ["lib.rs", "main.rs"]
            .iter()
            .map(|f| src.join(f))
            .find(|p| p.is_file());
    }
    let base = path.iter().fold(src.to_path_buf(), |p, s| p.join(s));
    [base.with_extension("rs"), base.join("mod.rs")]
        .into_iter()
        .find(|p| p.is_file())
}

/// The type an `impl` line (at column 0) implements for: `impl<T> Trait for Type<T> {` → Type.
fn impl_type(line: &str) -> Option<&str> {
    let rest = line.strip_prefix("impl")?;
    let rest = rest.split('{').next()?;
    let rest = rest.rsplit(" for ").next()?;
    let mut rest = rest.trim();
    if rest.starts_with('<') {
        // the impl's own generics
        let mut depth = 0;
        let mut cut = 0;
        for (i, c) in rest.char_indices() {
            match c {
                '<' => depth += 1,
                '>' => depth -= 1,
                _ => {}
            }
            if depth == 0 {
                cut = i + 1;
                break;
            }
        }
        rest = rest[cut..].trim();
    }
    let name = rest.split('<').next()?.trim();
    name.rsplit("::").next()
}

/// The doc comment (`///` lines, attributes skipped) just above line `at`, joined by spaces.
fn doc_above(lines: &[&str], at: usize) -> String {
    let mut doc = Vec::new();
    for l in lines[..at].iter().rev() {
        let t = l.trim();
        if let Some(d) = t.strip_prefix("///") {
            doc.push(d.trim());
        } else if t.starts_with("#[") || t.starts_with(')') || t.starts_with(']') {
            continue;
        } else {
            break;
        }
    }
    doc.reverse();
    doc.join(" ")
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
}

/// Whether `text` holds `tag` as a whole: not followed by a digit (`Paper eq 3` is not in
/// `Paper eq 31`) and not preceded by a letter or digit.
fn holds_tag(text: &str, tag: &str) -> bool {
    text.match_indices(tag).any(|(i, _)| {
        let before = text[..i].chars().next_back();
        let after = text[i + tag.len()..].chars().next();
        !before.is_some_and(char::is_alphanumeric) && !after.is_some_and(|c| c.is_ascii_digit())
    })
}

/// The doc comment of `function` (`crate::module::fn` or `crate::module::Type::fn`), or why it
/// does not resolve.
fn function_doc(crates: &BTreeMap<String, PathBuf>, function: &str) -> Result<String, String> {
    let segs: Vec<&str> = function.split("::").collect();
    let src = crates
        .get(segs[0])
        .ok_or_else(|| format!("no crate `{}` (known: {:?})", segs[0], crates.keys()))?;
    if segs.len() < 2 {
        return Err("no function after the crate".into());
    }
    let (name, rest) = segs[1..].split_last().expect("two or more segments");
    // the longest module path that is a file; what is left is at most a type
    let (file, ty) = (0..=rest.len())
        .rev()
        .find_map(|n| module_file(src, &rest[..n]).map(|f| (f, &rest[n..])))
        .ok_or_else(|| format!("no source file for `{function}` under {}", src.display()))?;
    if ty.len() > 1 {
        return Err(format!(
            "`{}` is not a module under {} (nor one type)",
            ty.join("::"),
            src.display()
        ));
    }
    let text = std::fs::read_to_string(&file).expect("readable source");
    let lines: Vec<&str> = text.lines().collect();
    let mut current_impl: Option<&str> = None;
    for (i, l) in lines.iter().enumerate() {
        if l.starts_with("impl") {
            current_impl = impl_type(l);
        } else if l.starts_with('}') {
            current_impl = None;
        }
        if declared_fn(l) != Some(*name) {
            continue;
        }
        let in_place = match ty.first() {
            Some(t) => current_impl == Some(*t) && l.starts_with("    "),
            None => !l.starts_with(' '),
        };
        if in_place {
            return Ok(doc_above(&lines, i));
        }
    }
    Err(format!(
        "no `fn {name}`{} in {}",
        ty.first()
            .map(|t| format!(" in an `impl {t}`"))
            .unwrap_or_else(|| " at the top level".into()),
        file.display()
    ))
}

/// The paper equations a tag names: `Paper eq 4` → [4], `Paper eqs 5–16` → 5..=16.
fn paper_equations(tag: &str) -> Option<Vec<u32>> {
    let rest = tag
        .strip_prefix("Paper eqs ")
        .or_else(|| tag.strip_prefix("Paper eq "))?;
    let mut ends = rest.split('–').map(|n| n.trim().parse::<u32>().ok());
    let a = ends.next()??;
    let b = match ends.next() {
        Some(b) => b?,
        None => a,
    };
    Some((a..=b).collect())
}

#[test]
fn every_row_of_the_equation_map_resolves() {
    let path = root().join("docs/equations.md");
    let map = std::fs::read_to_string(&path).expect("docs/equations.md");
    let rows = rows(&map);
    assert!(
        rows.len() > 30,
        "only {} rows in {}",
        rows.len(),
        path.display()
    );
    let crates = crates();
    let mut errors = Vec::new();
    let mut owner: BTreeMap<u32, usize> = BTreeMap::new();
    let mut tags: BTreeMap<&str, usize> = BTreeMap::new();
    for r in &rows {
        let mut fail = |why: String| {
            errors.push(format!(
                "docs/equations.md:{}: {}\n    {}",
                r.line, why, r.text
            ))
        };
        if let Some(first) = tags.insert(&r.tag, r.line) {
            fail(format!("tag `{}` has a row already (line {first})", r.tag));
        }
        if r.tag.starts_with("Paper") {
            match paper_equations(&r.tag) {
                Some(eqs) => {
                    for e in eqs {
                        if let Some(first) = owner.insert(e, r.line) {
                            fail(format!("paper eq {e} is owned by line {first} already"));
                        }
                    }
                }
                None => fail(format!(
                    "tag `{}` is not `Paper eq N` or `Paper eqs N–M`",
                    r.tag
                )),
            }
        }
        match function_doc(&crates, &r.function) {
            Ok(doc) if holds_tag(&doc, &r.tag) => {}
            Ok(doc) => fail(format!(
                "the doc comment of `{}` does not carry `{}`: \"{doc}\"",
                r.function, r.tag
            )),
            Err(e) => fail(e),
        }
        if r.tests.is_empty() {
            fail("no test named".into());
        }
        for t in &r.tests {
            if let Err(e) = test_exists(&root(), t) {
                fail(e);
            }
        }
    }
    let missing: Vec<u32> = (1..=34).filter(|e| !owner.contains_key(e)).collect();
    if !missing.is_empty() {
        errors.push(format!("paper eqs without a row: {missing:?}"));
    }
    assert!(errors.is_empty(), "\n{}", errors.join("\n"));
}

#[test]
fn the_checker_reads_what_it_should() {
    assert!(holds_tag("k (Paper eq 31).", "Paper eq 31"));
    assert!(!holds_tag("Paper eq 31", "Paper eq 3"));
    assert!(!holds_tag("Paper eqs 5–16", "Paper eq 5"));
    assert_eq!(paper_equations("Paper eqs 5–16"), Some((5..=16).collect()));
    assert_eq!(paper_equations("Paper eq 4"), Some(vec![4]));
    assert_eq!(impl_type("impl<'a> Foo<'a> {"), Some("Foo"));
    assert_eq!(impl_type("impl std::fmt::Display for Bar {"), Some("Bar"));
    assert_eq!(
        declared_fn("    pub(crate) fn from_twists("),
        Some("from_twists")
    );
    assert_eq!(
        code_spans("`a.rs::x`, `b.rs::y`"),
        vec!["a.rs::x".to_string(), "b.rs::y".to_string()]
    );
}
