//! The rig's four bearings by the Palmgren / Harris model (inputs: `pipelines/components.toml`),
//! beside the paper's Table 5, and the stiffness.json entries.
//!
//! Checks: the model's internal consistency (the solved force equals the demanded one; tangent
//! ≥ secant; the larger bearing of each type is the stiffer — more, longer rollers), and that
//! the written JSON has exactly the schema's fields (the LPM reader denies unknown ones).
//! Table 5 is printed for the report, not asserted against: it is internally inconsistent
//! (the larger bearing of each type is the *softer*, and k_y/k_x = 1.0502 for all four).
//! The analytical columns of `docs/results/table5.md` are quoted from here.

mod common;
use gearfe_components::bearing::analytical_models;
use gearfe_components::output::Entries;

const TABLE5: [(&str, f64, f64); 4] = [
    ("33208", 787_759_199.076, 827_287_972.741),
    ("33210", 531_759_186.147, 558_442_198.594),
    ("NJ306", 773_557_239.628, 812_373_376.689),
    ("NJ308", 332_779_262.285, 349_477_710.433),
];

#[test]
fn four_bearings_against_table5() {
    let c = common::pipeline();
    let mut along = Vec::new();
    for b in &c.bearings {
        let models = analytical_models(b).unwrap();
        let t5 = TABLE5.iter().find(|t| t.0 == b.name).unwrap();
        for m in &models {
            for p in &m.phases {
                let o = &p.operating;
                // The solved force is the demanded one.
                assert!((o.force_n[0] - b.operating_force_n[0]).abs() < 1e-9 * 30.0);
                eprintln!(
                    "{} {:<18} {:>10}: F {:?} N, δ [{:.3e}, {:.3e}] m; tangent xx {:.3e} yy {:.3e} xy {:.3e}; eq31 {:.3e}; Table 5 {:.3e} / {:.3e}",
                    b.name, m.model, p.phase, o.force_n, o.displacement_m[0], o.displacement_m[1],
                    o.tangent_n_per_m[0][0], o.tangent_n_per_m[1][1], o.tangent_n_per_m[0][1],
                    o.secant_n_per_m, t5.1, t5.2
                );
                for q in &p.curve {
                    assert!(
                        q.tangent_n_per_m >= q.secant_n_per_m * 0.999,
                        "{} {}: tangent below secant",
                        b.name,
                        m.model
                    );
                }
            }
        }
        // Along the load, Palmgren, mean of the phases: the larger bearing of each type is the
        // stiffer at the same load (more, longer rollers).
        let p = &models[0];
        let at200 = |ph: usize| {
            p.phases[ph]
                .curve
                .iter()
                .find(|q| (q.force_n - 200.0).abs() < 1e-6)
                .unwrap()
                .tangent_n_per_m
        };
        along.push((b.name.clone(), 0.5 * (at200(0) + at200(1))));
    }
    let k = |n: &str| along.iter().find(|x| x.0 == n).unwrap().1;
    for (small, large) in [("NJ306", "NJ308"), ("33208", "33210")] {
        assert!(k(large) > k(small), "{large} vs {small}");
    }
    for t in TABLE5 {
        assert!((t.2 / t.1 - 1.0502).abs() < 5e-5, "Table 5 ratio {}", t.0);
    }
    // Quoted in docs/results/table5.md: the facts about Table 5, and per bearing at its
    // operating reaction (mean of the phases) the analytical columns of the table.
    let doc = "table5";
    for t in TABLE5 {
        gearfe_quoted::number(doc, "table5_ky_over_kx", t.2 / t.1);
    }
    let t5 = |n: &str| TABLE5.iter().find(|t| t.0 == n).unwrap().1;
    gearfe_quoted::numbers(
        doc,
        "table5_larger_over_smaller",
        &[t5("NJ308") / t5("NJ306"), t5("33210") / t5("33208")],
    );
    let mut crown = Vec::new();
    for b in &c.bearings {
        let models = analytical_models(b).unwrap();
        let [pal, straight, profiled] = [0, 1, 2].map(|i| &models[i]);
        assert_eq!(
            [&pal.model, &straight.model, &profiled.model],
            ["palmgren", "iso16281_straight", "iso16281_profiled"]
        );
        let secant = pal
            .phases
            .iter()
            .map(|p| p.operating.secant_n_per_m)
            .sum::<f64>()
            / pal.phases.len() as f64;
        let iso = [straight.lpm_tangent()[1], profiled.lpm_tangent()[1]];
        crown.push(iso[0] / iso[1]);
        match b.name.as_str() {
            "NJ306" => gearfe_quoted::numbers(doc, "nj306_iso_kyy", &iso),
            "NJ308" => gearfe_quoted::numbers(doc, "nj308_iso_kyy", &iso),
            "33208" => {
                gearfe_quoted::numbers(doc, "t33208_palmgren", &pal.lpm_tangent());
                gearfe_quoted::number(doc, "t33208_secant", secant);
                gearfe_quoted::numbers(doc, "t33208_iso_kyy", &iso);
            }
            "33210" => {
                gearfe_quoted::numbers(doc, "t33210_palmgren", &pal.lpm_tangent());
                gearfe_quoted::number(doc, "t33210_secant", secant);
                gearfe_quoted::numbers(doc, "t33210_iso_kyy", &iso);
            }
            other => panic!("docs/results/table5.md quotes no bearing `{other}`"),
        }
    }
    let lo = crown.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = crown.iter().copied().fold(0.0, f64::max);
    gearfe_quoted::numbers(doc, "iso_crown_softer", &[lo, hi]);
}

#[test]
fn merge_keeps_gear_entries_and_rejects_other_schemas() {
    let e = Entries::default();
    let dir = std::env::temp_dir().join(format!("gearfe-merge-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("stiffness.json");
    let who = || gearfe_stiffness::Provenance::new("gearfe", "test", "components", Vec::new());
    std::fs::write(
        &path,
        r#"{"schema_version": 1, "gear_meshes": {"stage1": {"mean_n_per_m": 1e8}}}"#,
    )
    .unwrap();
    e.write(&path, who()).unwrap();
    let doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    assert_eq!(
        doc["gear_meshes"]["stage1"]["load_cases"][0]["mean_n_per_m"],
        1e8
    );
    std::fs::write(&path, r#"{"schema_version": 3}"#).unwrap();
    let err = e.write(&path, who()).unwrap_err();
    assert!(err.to_string().contains("schema_version"));
    std::fs::remove_dir_all(&dir).ok();
}
