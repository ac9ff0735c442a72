//! Every plot's SVG carries every label it should: each category of a category axis, each mode
//! as `mode N · f Hz (name)`, the colour bar of the heat map and the name of every line.

mod common;

use gearfe_lpm::response::{files, run_sweep, SweepRequest};
use gearfe_lpm::{campbell, plot, report, solve_model};
use std::path::{Path, PathBuf};

/// The text elements of an SVG written by plotters (one `<text …>` element per label, its
/// content on a line of its own), XML entities decoded.
fn texts(path: &Path) -> Vec<String> {
    let svg = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    svg.split("<text")
        .skip(1)
        .filter_map(|t| {
            let body = &t[t.find('>')? + 1..t.find("</text>")?];
            Some(
                body.trim()
                    .replace("&lt;", "<")
                    .replace("&gt;", ">")
                    .replace("&quot;", "\"")
                    .replace("&apos;", "'")
                    .replace("&amp;", "&"),
            )
        })
        .collect()
}

/// Asserts that every label of `want` is a text of the SVG at `path`, at least `times` times.
fn assert_labels(path: &Path, want: &[String], times: usize) {
    let have = texts(path);
    for w in want {
        let n = have.iter().filter(|t| *t == w).count();
        assert!(
            n >= times,
            "{}: label {w:?} drawn {n} times, expected at least {times} (texts: {have:?})",
            path.display()
        );
    }
}

fn temp_dir(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("gearfe_lpm_plots_{tag}_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn modal_plots_label_every_dof_spring_mode_and_line() {
    let p = common::paper();
    let model = p.build().unwrap();
    let modes = solve_model(&model).unwrap();
    let c = campbell::campbell(&p, &modes, p.campbell.as_ref().unwrap());
    let r = report::modal_report(&p.options.name, &model, &modes, Some(c));
    let dir = temp_dir("modal");
    assert_eq!(plot::write_all(&r, &dir).unwrap(), 3);
    let mode_labels: Vec<String> = r.modes.iter().map(|m| m.label()).collect();
    assert_eq!(
        mode_labels[10],
        format!(
            "mode 11 · {:.0} Hz ({})",
            r.modes[10].frequency_hz, r.modes[10].name
        )
    );

    // Mode shapes: every DOF under every mode's bars, every mode in its caption.
    let dofs: Vec<String> = r.dofs.iter().map(|d| d.label.clone()).collect();
    assert_eq!(dofs.len(), 12);
    assert_labels(&dir.join("mode_shapes.svg"), &dofs, r.modes.len());
    assert_labels(&dir.join("mode_shapes.svg"), &mode_labels, 1);

    // Energy map: every spring, every mode, the colour bar's title and its ends.
    let springs: Vec<String> = r.modes[0].energy_share.strain.keys().cloned().collect();
    assert!(springs.len() >= 10, "{springs:?}");
    let energy = dir.join("energy.svg");
    assert_labels(&energy, &springs, 1);
    assert_labels(&energy, &mode_labels, 1);
    assert_labels(
        &energy,
        &["strain-energy share".into(), "0.0".into(), "1.0".into()],
        1,
    );

    // Campbell diagram: every elastic mode's line and every excitation line named.
    let cb = r.campbell.as_ref().unwrap();
    let elastic: Vec<String> = r
        .modes
        .iter()
        .zip(&cb.natural_frequencies_hz)
        .filter(|(_, f)| **f > 0.0)
        .map(|(m, _)| m.label())
        .collect();
    assert!(elastic.len() >= 10);
    let excitations: Vec<String> = cb.excitations.iter().map(|e| e.name.clone()).collect();
    assert_labels(&dir.join("campbell.svg"), &elastic, 1);
    assert_labels(&dir.join("campbell.svg"), &excitations, 1);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn response_plots_name_every_case_mesh_and_indicator() {
    let p = common::paper();
    let k2 = p
        .meshes
        .iter()
        .find(|m| m.name == "stage2")
        .unwrap()
        .k_n_per_m;
    let sf = common::synthetic_file(k2, &[0.002]);
    let req = SweepRequest {
        crack_depths_m: vec![0.002],
        ..Default::default()
    };
    let r = run_sweep(&p, Some((&sf, "synthetic")), &req).unwrap();
    let dir = temp_dir("response");
    let written = files::write_outputs(&r, &dir).unwrap();
    let cases: Vec<String> = r.cases.iter().map(|c| c.name.clone()).collect();
    assert_eq!(cases, ["healthy", "crack 2.000 mm"]);
    let meshes: Vec<String> = r.kinematics.meshes.keys().cloned().collect();
    for sig in &r.settings.monitor_signals {
        let f = format!("spectrum_{sig}.svg");
        assert!(written.contains(&f), "{f} in {written:?}");
        assert_labels(&dir.join(&f), &cases, 1);
        let harmonics: Vec<String> = r
            .kinematics
            .meshes
            .iter()
            .map(|(n, m)| {
                format!(
                    "{n} mesh frequency {:.0} Hz and harmonics",
                    m.mesh_frequency_hz
                )
            })
            .collect();
        assert_labels(&dir.join(&f), &harmonics, 1);
        assert_labels(&dir.join(format!("time_{sig}.svg")), &cases, 1);
        let indicators: Vec<String> = r.crack_sweep.indicators[sig].keys().cloned().collect();
        assert_eq!(indicators.len(), 7);
        assert_labels(&dir.join(format!("indicators_{sig}.svg")), &indicators, 1);
    }
    let stiffness = dir.join("mesh_stiffness.svg");
    assert_labels(&stiffness, &cases, meshes.len());
    let have = texts(&stiffness);
    for m in &meshes {
        assert!(
            have.iter()
                .any(|t| t.starts_with(&format!("{m} mesh stiffness"))),
            "{m} in {have:?}"
        );
    }
    std::fs::remove_dir_all(&dir).ok();
}
