//! `gearfe run` end to end (issue 6), at the coarse level, on a scratch copy of the rig's files
//! (`pipelines/*.toml`, the gear, shaft and bearing meshes) so the test can change them.
//!
//! Goal: the chain holds together. The LPM read the stiffnesses the FE wrote: a 0.1 % change of
//! one entry of `stiffness.json` moves each frequency by the sensitivity `modes.json` predicts
//! (to 1 % of the change: the second-order term of f ∝ √k is ε/4 = 2.5e-4 of it); frequencies
//! finite and sorted with the rigid mode at 0 Hz; the report written; the cache hits on the
//! second run (same bytes) and misses for the part whose mesh changed (only that part) or whose
//! own `stiffness.json` was truncated (its SHA-256 is in `cache.json`); a gear geometry or a
//! shaft diameter changed without gmsh is refused with the reason. gmsh is not needed.

use gearfe_e2e::{gearfe, root, run_ok, scratch};
use std::path::{Path, PathBuf};

fn json(p: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap()
}

fn copy_dir(from: &Path, to: &Path, keep: impl Fn(&str) -> bool) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let p = e.unwrap().path();
        let name = p.file_name().unwrap().to_str().unwrap().to_string();
        if p.is_file() && keep(&name) {
            std::fs::copy(&p, to.join(&name)).unwrap();
        }
    }
}

/// The rig's files in `dir` with the repository's layout; returns the rig file.
fn copy_rig(dir: &Path) -> PathBuf {
    let r = root();
    copy_dir(&r.join("pipelines"), &dir.join("pipelines"), |n| {
        n.ends_with(".toml")
    });
    copy_dir(&r.join("meshes/gears"), &dir.join("meshes/gears"), |n| {
        n.ends_with(".toml") || n.ends_with(".geo") || n.ends_with("_coarse.msh")
    });
    for d in ["shafts", "bearings"] {
        copy_dir(
            &r.join("meshes").join(d),
            &dir.join("meshes").join(d),
            |_| true,
        );
    }
    dir.join("pipelines/back_to_back.toml")
}

fn frequencies(modes: &serde_json::Value) -> Vec<f64> {
    modes["frequencies_hz"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect()
}

fn run(rig: &Path, out: &Path) -> String {
    run_with_progress(rig, out).0
}

/// Standard output and the progress output (standard error) of a coarse run.
fn run_with_progress(rig: &Path, out: &Path) -> (String, String) {
    let o = run_ok(
        gearfe()
            .arg("run")
            .arg(rig)
            .args(["--level", "coarse", "--out"])
            .arg(out),
    );
    (
        String::from_utf8_lossy(&o.stdout).to_string(),
        String::from_utf8_lossy(&o.stderr).to_string(),
    )
}

/// The error output of a coarse run that must fail.
fn run_fails(rig: &Path, out: &Path) -> String {
    let o = gearfe()
        .arg("run")
        .arg(rig)
        .args(["--level", "coarse", "--out"])
        .arg(out)
        .output()
        .unwrap();
    assert!(!o.status.success());
    String::from_utf8_lossy(&o.stderr).to_string()
}

#[test]
fn run_chain_cache_and_sensitivity() {
    let dir = scratch("run_chain");
    let rig = copy_rig(&dir);
    let out = dir.join("out");

    // First run: everything computed.
    let s1 = run(&rig, &out);
    assert!(s1.contains("stiffness of stage1: computed"), "{s1}");
    assert!(s1.contains("stiffness of stage2: computed"), "{s1}");
    assert!(
        s1.contains("stiffness of shafts and bearings: computed"),
        "{s1}"
    );
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    for needle in [
        "## 1. Stiffnesses",
        "## 2. Eigenfrequencies",
        "## 3. Vibration: healthy and cracked",
        "## 4. What changed and why",
        "| stage1 |",
        "| stage2 |",
        "| shaft1 |",
        "| NJ306 |",
    ] {
        assert!(report.contains(needle), "report.md lacks `{needle}`");
    }
    // Modes paired by shape (MAC): the rigid rotation does not depend on the stiffnesses, so
    // it pairs with itself at MAC 1; every pairing shown is above ½ (unique) and no FE mode
    // is used twice.
    let rows: Vec<Vec<&str>> = report
        .lines()
        .skip_while(|l| !l.starts_with("| mode | paper stiffnesses"))
        .skip(2)
        .take_while(|l| l.starts_with('|'))
        .map(|l| l.split('|').map(str::trim).collect())
        .collect();
    assert_eq!(rows.len(), 12, "one row per paper-model mode");
    assert_eq!(rows[0][6], "1 (1.000)", "{:?}", rows[0]);
    let mut used = Vec::new();
    for r in &rows {
        if let Some((mode, mac)) = r[6].strip_suffix(')').and_then(|x| x.split_once(" (")) {
            let mac: f64 = mac.parse().unwrap();
            assert!(mac > 0.5 && mac <= 1.0, "{r:?}");
            assert!(!used.contains(&mode), "FE mode {mode} paired twice");
            used.push(mode);
        } else {
            assert_eq!(r[6], "none above ½", "{r:?}");
        }
    }
    let modes = json(&out.join("modes_fe/modes.json"));
    let f = frequencies(&modes);
    assert_eq!(f.len(), 12);
    assert!(f.iter().all(|x| x.is_finite()), "{f:?}");
    assert!(f.windows(2).all(|w| w[0] <= w[1]), "sorted: {f:?}");
    assert!(f[0].abs() < 1e-6 * f[11], "rigid mode at 0 Hz: {}", f[0]);
    assert!(f[1] > 1.0, "one rigid mode only: {f:?}");
    // The vibration step: the healthy case and the rig file's crack, from this run's curves.
    let resp = json(&out.join("spectrum/response.json"));
    let depths: Vec<f64> = resp["cases"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["crack_depth_m"].as_f64().unwrap())
        .collect();
    assert_eq!(depths, [0.0, 0.004]);
    assert_eq!(
        resp["stiffness_file"].as_str().unwrap(),
        out.join("stiffness.json").display().to_string()
    );
    let first = std::fs::read(out.join("stiffness.json")).unwrap();

    // The LPM read what the FE wrote: perturb stage2 by 0.1 % and compare with the sensitivity.
    let mut sj = json(&out.join("stiffness.json"));
    let k = sj["gear_meshes"]["stage2"]["load_cases"][0]["mean_n_per_m"]
        .as_f64()
        .unwrap();
    let dk = 1e-3 * k;
    sj["gear_meshes"]["stage2"]["load_cases"][0]["mean_n_per_m"] = serde_json::json!(k + dk);
    let edited = dir.join("edited.json");
    std::fs::write(&edited, serde_json::to_string(&sj).unwrap()).unwrap();
    let m2 = dir.join("modal_edited");
    run_ok(
        gearfe()
            .arg("modal")
            .arg(dir.join("pipelines/paper_table6.toml"))
            .arg("--stiffness")
            .arg(&edited)
            .arg("--out")
            .arg(&m2),
    );
    let f2 = frequencies(&json(&m2.join("modes.json")));
    let params = modes["sensitivities"]["parameters"].as_array().unwrap();
    let j = params.iter().position(|p| p == "stage2").unwrap();
    let mut checked = 0;
    for i in 1..12 {
        let s = modes["sensitivities"]["hz_per_unit"][i][j]
            .as_f64()
            .unwrap();
        let predicted = s * dk;
        let actual = f2[i] - f[i];
        if predicted.abs() > 1e-6 * f[i] {
            checked += 1;
            assert!(
                (actual - predicted).abs() < 1e-2 * predicted.abs(),
                "mode {}: moved {actual} Hz, sensitivity predicts {predicted} Hz",
                i + 1
            );
        }
    }
    assert!(checked >= 1, "stage2 moves at least one mode");

    // Second run: both parts from the cache, the same bytes.
    let s2 = run(&rig, &out);
    assert!(s2.contains("stiffness of stage1: cached"), "{s2}");
    assert!(s2.contains("stiffness of stage2: cached"), "{s2}");
    assert!(
        s2.contains("stiffness of shafts and bearings: cached"),
        "{s2}"
    );
    assert_eq!(std::fs::read(out.join("stiffness.json")).unwrap(), first);

    // A mesh of the stage-2 wheel changed (here: a comment section gmsh's readers skip): only
    // stage 2 is recomputed.
    let msh = dir.join("meshes/gears/z18_whole_2d_coarse.msh");
    let mut text = std::fs::read(&msh).unwrap();
    text.extend_from_slice(b"$Comments\nchanged by the test\n$EndComments\n");
    std::fs::write(&msh, text).unwrap();
    let s3 = run(&rig, &out);
    assert!(s3.contains("stiffness of stage1: cached"), "{s3}");
    assert!(s3.contains("stiffness of stage2: computed"), "{s3}");
    assert!(
        s3.contains("stiffness of shafts and bearings: cached"),
        "{s3}"
    );
    let k3 = json(&out.join("stiffness.json"))["gear_meshes"]["stage2"]["load_cases"][0]
        ["mean_n_per_m"]
        .as_f64()
        .unwrap();
    assert_eq!(k3, k, "the same mesh content gives the same stiffness");

    // A part's own output truncated behind the cache's back (inputs unchanged): its SHA-256 in
    // cache.json no longer matches, so that part is recomputed, saying why, to the same
    // stiffness curve (the file differs only in its timings).
    let part = out.join("stiffness/stage1/stiffness.json");
    let written = std::fs::read(&part).unwrap();
    let curve = |v: serde_json::Value| {
        let c = &v["gear_meshes"]["stage1"]["load_cases"][0];
        [
            "load_n",
            "mean_n_per_m",
            "max_n_per_m",
            "min_n_per_m",
            "curve",
        ]
        .map(|k| c[k].clone())
    };
    let before = curve(json(&part));
    assert!(before[1].as_f64().unwrap() > 0.0);
    std::fs::write(&part, &written[..written.len() / 2]).unwrap();
    let (s4, e4) = run_with_progress(&rig, &out);
    assert!(s4.contains("stiffness of stage1: computed"), "{s4}");
    assert!(s4.contains("stiffness of stage2: cached"), "{s4}");
    assert!(
        s4.contains("stiffness of shafts and bearings: cached"),
        "{s4}"
    );
    assert!(
        e4.contains("stage1: inputs unchanged but ")
            && e4.contains("stiffness/stage1/stiffness.json changed since it was written")
            && e4.contains("recomputing"),
        "{e4}"
    );
    assert_eq!(curve(json(&part)), before);

    // The gear geometry changed, gmsh absent: refused, with the reason and the fix.
    let gears = dir.join("meshes/gears/rig_gears.toml");
    let g = std::fs::read_to_string(&gears).unwrap();
    let g2 = g.replacen(
        "bore_radius_m = [0.020, 0.020]\n",
        "bore_radius_m = [0.0225, 0.0225]\n",
        1,
    );
    assert_ne!(g, g2);
    std::fs::write(&gears, g2).unwrap();
    let rig_text = std::fs::read_to_string(&rig).unwrap();
    let no_gmsh = dir.join("pipelines/no_gmsh.toml");
    std::fs::write(
        &no_gmsh,
        rig_text.replace("gmsh = \"gmsh\"", "gmsh = \"/nonexistent/gmsh\""),
    )
    .unwrap();
    let err = run_fails(&no_gmsh, &out);
    for needle in ["z17_whole_2d_coarse.msh is stale", "apt-get install gmsh"] {
        assert!(err.contains(needle), "`{err}` lacks `{needle}`");
    }

    // The gear file back, shaft1's body 40 → 30 mm in the components file, gmsh absent. The
    // rig's shafts are the harmonic model, whose half-section is the file's geometry: the run
    // needs no mesh and shaft1's k_t drops (issue 14: a changed diameter changes the result).
    // The same shaft on its 3-D model: the mesh is stale and refused before any FE, naming the
    // mesh, the file and the fix.
    std::fs::write(&gears, g).unwrap();
    let k_t = |out: &Path| {
        json(&out.join("stiffness.json"))["shafts"]["shaft1"]["load_cases"][0]
            ["torsional_n_m_per_rad"]
            .as_f64()
            .unwrap()
    };
    let k_40 = k_t(&out);
    let components = dir.join("pipelines/components.toml");
    let c = std::fs::read_to_string(&components).unwrap();
    let body = "name = \"body\", role = \"plain\", length_m = 0.200, diameter_m = 0.040";
    assert_eq!(
        c.matches(body).count(),
        1,
        "the test's edit must apply once"
    );
    let c30 = c.replacen(body, &body.replace("0.040", "0.030"), 1);
    std::fs::write(&components, &c30).unwrap();
    run(&no_gmsh, &out);
    let k_30 = k_t(&out);
    assert!(
        k_30 < 0.8 * k_40,
        "k_t {k_40:e} → {k_30:e} for a 30 mm body"
    );
    let solid = "\nmodel = \"axisymmetric\"";
    assert!(c30.contains(solid), "shaft1 chooses its model in the file");
    std::fs::write(&components, c30.replacen(solid, "\nmodel = \"solid3d\"", 1)).unwrap();
    let err = run_fails(&no_gmsh, &out);
    for needle in [
        components.display().to_string().as_str(),
        "shaft1.msh is stale: the geometry of the components file changed",
        "revert the components file to the committed geometry",
    ] {
        assert!(err.contains(needle), "`{err}` lacks `{needle}`");
    }
}

#[test]
fn rig_file_errors_name_the_field() {
    let dir = scratch("run_errors");
    let rig = copy_rig(&dir);
    let text = std::fs::read_to_string(&rig).unwrap();
    let cases = [
        (
            text.replace("torque_n_m = 1.0", "torque_n_m = 2.0"),
            "is loaded with 1 N·m, the operating torque is 2 N·m",
        ),
        (
            text.replace("input_gear = \"g1\"", "input_gear = \"g9\""),
            "operating.input_gear `g9`",
        ),
        (
            text.replace("stages = [\"stage1\", \"stage2\"]", "stages = [\"stage7\"]"),
            "fe.stages: `stage7`",
        ),
        (
            text.replace("level = \"default\"", "level = \"medium\""),
            "fe.level",
        ),
        (
            text.replace("[operating]", "[operating]\nspeed = 1"),
            "unknown field",
        ),
        (
            text.replace("crack_depth_m = 0.004", "crack_depth_m = -0.004"),
            "damage.crack_depth_m must be finite and > 0",
        ),
        (
            text.replace(
                "fine = [\"NJ306\", \"NJ308\", \"33208\", \"33210\"]",
                "fine = [\"NJ307\"]",
            ),
            "fe.bearing_fe.fine: no bearing `NJ307`",
        ),
        (
            text.replace("coarse = []", "medium = []"),
            "fe.bearing_fe.medium",
        ),
        // Found before any solve (issue 17 items 6 and 10), the depth not in 309 digits.
        (
            text.replace("crack_depth_m = 0.004", "crack_depth_m = 0.009"),
            "damage.crack_depth_m = 0.009 m is beyond the deepest cracked mesh",
        ),
        (
            text.replace("crack_depth_m = 0.004", "crack_depth_m = -1e308"),
            "got -1e308",
        ),
        (
            text.replace(
                "stages = [\"stage1\", \"stage2\"]",
                "stages = [\"stage1\", \"stage1\"]",
            ),
            "fe.stages: `stage1` is named twice",
        ),
        // Found by the rig file's mutation harness (tests/tests/input_mutations.rs).
        (
            text.replace(
                "default = [\"NJ306\", \"NJ308\"]",
                "default = [\"NJ306\", \"NJ308\", \"NJ306\"]",
            ),
            "fe.bearing_fe.default: `NJ306` is named twice",
        ),
        (
            text.replace("gmsh = \"gmsh\"", "gmsh = \"\""),
            "fe.gmsh is empty",
        ),
    ];
    for (i, (t, needle)) in cases.iter().enumerate() {
        let f = dir.join(format!("pipelines/bad_{i}.toml"));
        std::fs::write(&f, t).unwrap();
        let o = gearfe()
            .arg("run")
            .arg(&f)
            .arg("--out")
            .arg(dir.join("out"))
            .output()
            .unwrap();
        assert!(!o.status.success(), "case {i} should fail");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(
            err.contains(&format!("bad_{i}.toml")) && err.contains(needle),
            "case {i}: `{err}` lacks `{needle}`"
        );
        // `--check` finds the same, and so before any work.
        let o = gearfe().args(["run", "--check"]).arg(&f).output().unwrap();
        let check = String::from_utf8_lossy(&o.stderr);
        assert!(
            !o.status.success() && check.contains(needle),
            "case {i}: --check: `{check}`"
        );
    }
    // The committed rig passes the check, which writes nothing (not even the out folder).
    let out = dir.join("check_out");
    let o = gearfe()
        .args(["run", "--check"])
        .arg(&rig)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stdout).contains("consistent"));
    assert!(!out.exists());
}

/// Every file under `dir` whose name ends with `.tmp`.
fn temporaries(dir: &Path) -> Vec<PathBuf> {
    let mut found = Vec::new();
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            found.extend(temporaries(&p));
        } else if p.to_string_lossy().ends_with(".tmp") {
            found.push(p);
        }
    }
    found
}

/// Issue 17 item 2: a run that fails after the modal step (here the vibration step cannot make
/// `spectrum/`: a file has that name) leaves no folder that shows two runs. The previous run's
/// marker, report, modal folders and a temporary file a killed run left are gone; what is there
/// is this run's; the error says the folder is incomplete. The next run completes it and writes
/// the marker.
#[test]
fn a_failed_run_leaves_no_mixed_results() {
    let dir = scratch("run_incomplete");
    let rig = copy_rig(&dir);
    let out = dir.join("out");
    // A previous run's results, as far as this test cares.
    std::fs::create_dir_all(out.join("modes_fe")).unwrap();
    std::fs::write(out.join("modes_fe/old.csv"), "old").unwrap();
    std::fs::write(out.join("report.md"), "# an old report\n").unwrap();
    std::fs::write(out.join("run.json"), "{\"complete\": true}\n").unwrap();
    std::fs::write(out.join(".report.md.1.tmp"), "half").unwrap();
    std::fs::write(out.join("spectrum"), "not a folder").unwrap();

    let (rig_s, out_s) = (rig.to_str().unwrap(), out.to_str().unwrap());
    let args = ["run", rig_s, "--level", "coarse", "--out", out_s];
    let o = gearfe().args(args).output().unwrap();
    assert!(!o.status.success(), "the vibration step cannot write");
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("spectrum") && err.contains("incomplete (no run.json)"),
        "{err}"
    );
    for gone in [
        "run.json",
        "report.md",
        "modes_fe/old.csv",
        ".report.md.1.tmp",
    ] {
        assert!(
            !out.join(gone).exists(),
            "{gone} left from the previous run"
        );
    }
    assert!(
        out.join("modes_fe/modes.json").is_file(),
        "this run's modes"
    );
    assert!(out.join("stiffness.json").is_file(), "this run's stiffness");
    assert_eq!(temporaries(&out), Vec::<PathBuf>::new());

    // The obstacle removed, the next run (stiffnesses from the cache) completes the folder.
    std::fs::remove_file(out.join("spectrum")).unwrap();
    let s = run(&rig, &out);
    assert!(s.contains("stiffness of stage1: cached"), "{s}");
    let marker = json(&out.join("run.json"));
    assert_eq!(marker["complete"], true, "{marker}");
    assert_eq!(marker["level"], "coarse", "{marker}");
    assert!(out.join("report.md").is_file() && out.join("spectrum/response.json").is_file());
    assert_eq!(temporaries(&out), Vec::<PathBuf>::new());
}

/// Issue 17: paths may point at any file of the machine; a file that is not what it should be
/// is named, with the line, and its content is not printed. The rig file itself, each part of
/// it, and a static case's mesh.
#[test]
fn a_foreign_file_is_named_not_quoted() {
    let dir = scratch("foreign_file");
    let foreign = dir.join("passwd");
    std::fs::write(&foreign, "root:x:0:0:secret-token:/root:/bin/bash\n").unwrap();
    let rig_text =
        std::fs::read_to_string(gearfe_e2e::root().join("pipelines/back_to_back.toml")).unwrap();
    let pipelines = gearfe_e2e::root().join("pipelines");
    let mut runs: Vec<Vec<std::ffi::OsString>> =
        vec![vec!["run".into(), "--check".into(), foreign.clone().into()]];
    for part in ["gears", "components", "lpm"] {
        let mut doc: toml::Value = toml::from_str(&rig_text).unwrap();
        for (k, v) in doc["parts"].as_table_mut().unwrap().iter_mut() {
            let p = if k == part {
                foreign.clone()
            } else {
                pipelines.join(v.as_str().unwrap())
            };
            *v = toml::Value::String(p.display().to_string());
        }
        let f = dir.join(format!("rig_{part}.toml"));
        std::fs::write(&f, toml::to_string(&doc).unwrap()).unwrap();
        runs.push(vec!["run".into(), "--check".into(), f.into()]);
    }
    let case = dir.join("case.toml");
    std::fs::write(
        &case,
        "mesh = \"passwd\"\nanalysis = \"3d\"\n[material]\nyoungs_modulus = 200e9\n\
         poisson_ratio = 0.3\n[[fix]]\ngroup = \"a\"\n",
    )
    .unwrap();
    runs.push(vec!["static".into(), case.into()]);
    for args in runs {
        let o = gearfe().args(&args).output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success(), "{args:?}");
        assert!(
            err.contains(&*foreign.display().to_string()),
            "{args:?}: {err}"
        );
        assert!(
            !err.contains("secret-token") && !err.contains("root:x"),
            "{args:?}: {err}"
        );
    }
}
