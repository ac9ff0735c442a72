//! `gearfe spectrum` end to end on the paper pipeline with the SYNTHETIC cracked stiffness file
//! of crates/lpm/tests/data (hand-made curves, not FE): the files, their units, the mesh
//! frequencies, an interpolated depth, the crack sweep, and errors that name what to fix.

use gearfe_e2e::{gearfe, run_ok, scratch};
use serde_json::Value;

const SYNTH: &str = "crates/lpm/tests/data/stiffness_synthetic_cracked.json";

fn json(path: &std::path::Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

#[test]
fn spectrum_writes_response_csv_and_plots() {
    let dir = scratch("spectrum");
    let out = run_ok(
        gearfe()
            .args([
                "spectrum",
                "pipelines/paper_table6.toml",
                "--stiffness",
                SYNTH,
                "--out",
            ])
            .arg(&dir)
            .args(["--crack-depth-m", "0.001", "0.0025", "0.004"]),
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("stage2: GMF 850.0 Hz"), "{stdout}");
    assert!(stdout.contains("stage1: GMF 1700.0 Hz"), "{stdout}");
    let r = json(&dir.join("response.json"));
    assert_eq!(r["schema_version"], 1);
    assert_eq!(
        r["kinematics"]["meshes"]["stage1"]["mesh_frequency_hz"],
        1700.0
    );
    assert_eq!(
        r["kinematics"]["meshes"]["stage2"]["mesh_frequency_hz"],
        850.0
    );
    let depths: Vec<f64> = r["crack_sweep"]["crack_depth_m"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(depths, vec![0.0, 0.001, 0.0025, 0.004]);
    let cases = r["cases"].as_array().unwrap();
    assert_eq!(cases[0]["name"], "healthy");
    assert!(cases[2]["meshes"]["stage2"]["source"]
        .as_str()
        .unwrap()
        .contains("linear interpolation"));
    assert!(cases[0]["meshes"]["stage1"]["source"]
        .as_str()
        .unwrap()
        .starts_with("constant"));
    let s = &cases[3]["signals"]["g3.ay"];
    assert_eq!(s["unit"], "m/s^2");
    for k in [
        "rms",
        "crest_factor",
        "kurtosis",
        "fm0",
        "fm4",
        "na4",
        "ser",
    ] {
        assert!(s["indicators"][k].is_number(), "{k}");
    }
    assert!(s["peaks"][0]["label"].as_str().unwrap().contains("GMF"));
    assert!(r["damage_modal"]["modes"].is_array());
    for f in [
        "spectrum_healthy.csv",
        "spectrum_crack_4.000mm.csv",
        "time_crack_2.500mm.csv",
        "mesh_stiffness.csv",
        "spectrum_g3.ay.svg",
        "time_g3.ay.svg",
        "indicators_g3.ay.svg",
        "mesh_stiffness.svg",
    ] {
        assert!(dir.join(f).exists(), "{f}");
    }
    let csv = std::fs::read_to_string(dir.join("spectrum_healthy.csv")).unwrap();
    assert!(csv.starts_with("frequency [Hz],g1.ax [m/s^2],"));
    assert!(csv.lines().next().unwrap().contains("stage2.dte [m]"));
    let t = std::fs::read_to_string(dir.join("time_healthy.csv")).unwrap();
    assert!(t.starts_with("time [s],g3 angle [deg],"));
    // Quoted in docs/results/response.md.
    let resolution = r["spectrum"]["resolution_hz"].as_f64().unwrap();
    gearfe_quoted::number("response", "resolution_hz", resolution);
    let steps = r["step"]["steps_per_revolution"].as_f64().unwrap();
    gearfe_quoted::number("response", "steps_per_rev", steps);
}

#[test]
fn spectrum_errors_name_the_problem() {
    let dir = scratch("spectrum_err");
    // `gearfe spectrum LPM_FILE [--stiffness SYNTH] --out dir FLAGS…`: exit code and stderr.
    let fails = |lpm: &str, stiffness: bool, flags: &[&str]| {
        let mut cmd = gearfe();
        cmd.args(["spectrum", lpm]);
        if stiffness {
            cmd.args(["--stiffness", SYNTH]);
        }
        let out = cmd.arg("--out").arg(&dir).args(flags).output().unwrap();
        let e = String::from_utf8_lossy(&out.stderr).into_owned();
        assert_eq!(out.status.code(), Some(1), "{flags:?}: {e}");
        assert!(!e.contains("panicked"), "{flags:?}: {e}");
        e
    };
    let e = fails(
        "pipelines/paper_table6.toml",
        true,
        &["--crack-depth-m", "0.009"],
    );
    assert!(e.contains("beyond the deepest") && e.contains(SYNTH), "{e}");
    let e = fails("pipelines/single_stage.toml", false, &[]);
    assert!(e.contains("[response]"), "{e}");
    // Flags go through the same checks as the LPM file (they panicked, issue 17 item 7).
    for (flags, says) in [
        (&["--crack-depth-m", "nan"][..], "crack depth NaN m"),
        (&["--crack-depth-m=-0.001"][..], "crack depth -0.001 m"),
        (
            &["--crack-depth-m", "0.001", "--crack-depth-m", "0.001"][..],
            "given twice",
        ),
        (
            &["--bench", "--bench-seconds", "1e308"][..],
            "--bench-seconds",
        ),
    ] {
        let e = fails("pipelines/paper_table6.toml", true, flags);
        assert!(e.contains(says), "{flags:?}: {e}");
    }
}

#[test]
fn spectrum_bench_runs() {
    let out = run_ok(gearfe().args([
        "spectrum",
        "pipelines/paper_table6.toml",
        "--stiffness",
        SYNTH,
        "--bench",
        "--bench-seconds",
        "0.02",
        "--crack-depth-m",
        "0.004",
    ]));
    let s = String::from_utf8_lossy(&out.stdout);
    assert!(
        s.contains("ratio peer / reduced") && s.contains("response.json identical: true"),
        "{s}"
    );
}
