//! `modes.json` / `modes.csv` / SVG output of the paper preset (what `gearfe modal` writes).

use gearfe_lpm::{campbell, plot, report, solve_model, LpmFile};

#[test]
fn report_has_the_contract_keys_and_units() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../pipelines/paper_table6.toml"
    );
    let p = LpmFile::load(std::path::Path::new(path)).unwrap();
    let model = p.build().unwrap();
    let modes = solve_model(&model).unwrap();
    let c = campbell::campbell(&p, &modes, p.campbell.as_ref().unwrap());
    let r = report::modal_report(&p.options.name, &model, &modes, Some(c));
    let v: serde_json::Value = serde_json::from_str(&serde_json::to_string(&r).unwrap()).unwrap();
    assert_eq!(v["frequencies_hz"].as_array().unwrap().len(), 12);
    let m = &v["modes"][2];
    assert_eq!(m["name"], "g4 bearing, x");
    assert_eq!(m["shape"].as_array().unwrap().len(), 12);
    let strain: f64 = m["energy_share"]["strain"]
        .as_object()
        .unwrap()
        .values()
        .map(|x| x.as_f64().unwrap())
        .sum();
    assert!((strain - 1.0).abs() < 1e-12);
    assert_eq!(
        v["sensitivities"]["parameters"].as_array().unwrap().len(),
        12
    );
    assert_eq!(
        v["sensitivities"]["hz_per_unit"].as_array().unwrap().len(),
        12
    );
    assert!(!v["campbell"]["crossings"].as_array().unwrap().is_empty());
    let csv = report::modes_csv(&r);
    let header = csv.lines().next().unwrap();
    assert!(
        header.starts_with("mode,frequency_hz,name,g1 x [m/sqrt(kg)]")
            && header.contains("g1 θ [rad/sqrt(kg*m^2)]")
    );
    assert_eq!(csv.lines().count(), 13);
    let dir = std::env::temp_dir().join(format!("gearfe_lpm_report_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    assert_eq!(plot::write_all(&r, &dir).unwrap(), 3);
    for f in ["mode_shapes.svg", "energy.svg", "campbell.svg"] {
        assert!(std::fs::read_to_string(dir.join(f))
            .unwrap()
            .starts_with("<svg"));
    }
    std::fs::remove_dir_all(&dir).ok();
}
