//! Every input file, mutated one field at a time, ends in a result or an error: never a panic,
//! a hang or a non-finite number (issue 17, "how to keep it closed").
//!
//! Generator: the committed part files (the LPM file `pipelines/paper_table6.toml`, the gear
//! file `meshes/gears/rig_gears.toml`, the components file `pipelines/components.toml`). Each
//! numeric leaf is replaced in turn by every poison value (0, −1, NaN, ±∞, 1e308, 1e-300, huge
//! counts, a string), and each array of tables gets its first entry twice (duplicate names).
//! The mutations are exhaustive and fixed, so the run is deterministic and bounded (a few
//! thousand cases, seconds). What is checked for each mutant:
//! - the reader returns `Ok` or `Err`, and does not panic;
//! - LPM file: an `Ok` builds, solves its modes, energy shares and Campbell diagram, all finite
//!   (or a solver `Err`);
//! - gear file: an `Ok` generates every stage's gear pair (or an `Err`);
//! - components file: the reader's checks only (its FE runs take seconds each).
//!
//! A failure lists the field paths and values that broke it.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::Path;
use toml::Value;

fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/.."))
}

/// The poison values for a float leaf and for an integer leaf.
fn poisons(v: &Value) -> Vec<Value> {
    let mut p: Vec<Value> = match v {
        Value::Float(_) => [
            0.0,
            -1.0,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            1e308,
            1e-300,
        ]
        .map(Value::Float)
        .to_vec(),
        Value::Integer(_) => [0, -1, 100_000_000, 4_000_000_000, i64::MAX]
            .map(Value::Integer)
            .to_vec(),
        _ => return Vec::new(),
    };
    p.push(Value::String("x".into()));
    p
}

/// Every mutant of `doc`: (what was changed, the mutated document).
fn mutants(doc: &Value) -> Vec<(String, Value)> {
    let mut out = Vec::new();
    walk(doc, &mut Vec::new(), &mut |path, v| {
        for p in poisons(v) {
            let mut m = doc.clone();
            *at(&mut m, path) = p.clone();
            out.push((format!("{} = {p}", path.join(".")), m));
        }
        if let Value::Array(a) = v {
            if a.first().is_some_and(Value::is_table) {
                let mut m = doc.clone();
                if let Value::Array(a) = at(&mut m, path) {
                    let first = a[0].clone();
                    a.push(first);
                }
                out.push((format!("{}: first entry twice", path.join(".")), m));
            }
        }
    });
    out
}

fn walk(v: &Value, path: &mut Vec<String>, f: &mut dyn FnMut(&[String], &Value)) {
    f(path, v);
    match v {
        Value::Table(t) => {
            for (k, x) in t {
                path.push(k.clone());
                walk(x, path, f);
                path.pop();
            }
        }
        Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                path.push(i.to_string());
                walk(x, path, f);
                path.pop();
            }
        }
        _ => {}
    }
}

fn at<'a>(v: &'a mut Value, path: &[String]) -> &'a mut Value {
    path.iter().fold(v, |v, k| match v {
        Value::Table(t) => t.get_mut(k).expect("a path from walk"),
        Value::Array(a) => &mut a[k.parse::<usize>().expect("an index")],
        _ => unreachable!("walk descends into tables and arrays only"),
    })
}

/// Runs `check` on every mutant of `file`; returns the mutants that panicked or gave a
/// non-finite result, with why.
fn run(file: &str, check: impl Fn(&str) -> Result<(), String>) -> (usize, Vec<String>) {
    let text = std::fs::read_to_string(root().join(file)).expect("committed part file");
    let doc: Value = toml::from_str(&text).expect("the committed file parses");
    let all = mutants(&doc);
    let mut bad = Vec::new();
    for (what, m) in &all {
        let t = toml::to_string(m).expect("a mutant serializes");
        match catch_unwind(AssertUnwindSafe(|| check(&t))) {
            Ok(Ok(())) => {}
            Ok(Err(e)) => bad.push(format!("{file}: {what}: {e}")),
            Err(_) => bad.push(format!("{file}: {what}: panicked")),
        }
    }
    (all.len(), bad)
}

/// At least `min` mutants ran (the generator still reaches the file's fields) and none broke.
fn assert_none_broke((n, bad): (usize, Vec<String>), min: usize) {
    assert!(n > min, "only {n} mutants");
    assert!(
        bad.is_empty(),
        "{} of {n} mutants:\n{}",
        bad.len(),
        bad.join("\n")
    );
}

fn finite(what: &str, xs: impl IntoIterator<Item = f64>) -> Result<(), String> {
    match xs.into_iter().find(|x| !x.is_finite()) {
        Some(x) => Err(format!("{what} is {x}")),
        None => Ok(()),
    }
}

#[test]
fn lpm_file_mutants_end_in_a_result_or_an_error() {
    let outcome = run("pipelines/paper_table6.toml", |t| {
        let Ok(p) = gearfe_lpm::LpmFile::parse(t, "m.toml") else {
            return Ok(());
        };
        let Ok(model) = p.build() else {
            return Ok(());
        };
        let Ok(modes) = gearfe_lpm::solve_model(&model) else {
            return Ok(());
        };
        finite("a frequency", modes.frequencies_hz.iter().copied())?;
        finite("a mode shape", modes.shapes.iter().flatten().copied())?;
        for e in gearfe_lpm::energy::energy_shares(&model, &modes) {
            finite(
                "an energy share",
                e.kinetic.iter().chain(&e.strain).copied(),
            )?;
        }
        if let Some(spec) = &p.campbell {
            let c = gearfe_lpm::campbell::campbell(&p, &modes, spec);
            finite("a Campbell speed", c.speed_rpm.iter().copied())?;
            finite(
                "a Campbell frequency",
                c.crossings.iter().map(|x| x.frequency_hz),
            )?;
        }
        Ok(())
    });
    assert_none_broke(outcome, 500);
}

#[test]
fn gear_file_mutants_end_in_a_result_or_an_error() {
    let outcome = run("meshes/gears/rig_gears.toml", |t| {
        if let Ok(g) = gearfe_gear::geometry::config::GearFile::from_toml(t, "m.toml") {
            for st in &g.stage {
                let _ = g.pair(st);
            }
        }
        Ok(())
    });
    assert_none_broke(outcome, 500);
}

#[test]
fn components_file_mutants_end_in_a_result_or_an_error() {
    let outcome = run("pipelines/components.toml", |t| {
        let _ = gearfe_components::components_file::ComponentsFile::parse(t, "m.toml");
        Ok(())
    });
    assert_none_broke(outcome, 300);
}
