//! `gearfe stiffness --stage stage2`: the cracked-pinion curves in stiffness.json.
//!
//! Source: the cracked meshes of meshes/gears/rig_gears.toml (`crack_depth_m`, `[crack]`) and the
//! schema of crates/lpm/src/stiffness_file.rs (`CrackedMesh`).
//! Goal: `gear_meshes.stage2.cracked[]` holds one entry per cracked pinion mesh of the default
//! level (q = 0.5, 1, 2, 4, 6 mm), each on exactly the healthy curve's angles, with the healthy
//! curve's pairs in contact, below the healthy curve only while the cracked tooth is in mesh,
//! the mean falling with depth; the mesh file's SHA-256 in `fe`; `cracked_mesh_stiffness.svg`
//! written; `gearfe modal` still reads the file. The physics is tested in
//! crates/gear/tests/crack_fe.rs. Tolerance: exact (same angles, same values away from the crack).

use gearfe_e2e::{gearfe, run_ok, scratch};
use serde_json::Value;

#[test]
fn stiffness_json_holds_the_cracked_pinion_curves() {
    let dir = scratch("stiffness_cracked");
    let t0 = std::time::Instant::now();
    let out = run_ok(
        gearfe()
            .args([
                "stiffness",
                "--stage",
                "stage2",
                "--components",
                "none",
                "--out",
            ])
            .arg(&dir),
    );
    let log = String::from_utf8_lossy(&out.stderr);
    eprintln!("{log}(whole command {:.1} s)", t0.elapsed().as_secs_f64());
    let s: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("stiffness.json")).unwrap())
            .unwrap();
    let e = &s["gear_meshes"]["stage2"]["load_cases"][0];
    let angles = e["curve"]["pinion_angle_deg"].as_array().unwrap();
    let healthy = e["curve"]["k_n_per_m"].as_array().unwrap();
    let pairs = &e["curve"]["pairs_in_contact"];
    let cracked = e["cracked"].as_array().unwrap();
    let depths: Vec<f64> = cracked
        .iter()
        .map(|c| c["crack_depth_m"].as_f64().unwrap())
        .collect();
    assert_eq!(depths, vec![0.0005, 0.001, 0.002, 0.004, 0.006]);
    let mut last = e["mean_n_per_m"].as_f64().unwrap();
    for c in cracked {
        assert_eq!(c["cracked_tooth"], 0);
        assert_eq!(c["curve"]["pinion_angle_deg"].as_array().unwrap(), angles);
        assert_eq!(&c["curve"]["pairs_in_contact"], pairs);
        let k = c["curve"]["k_n_per_m"].as_array().unwrap();
        let lower = k
            .iter()
            .zip(healthy)
            .filter(|(a, h)| a.as_f64().unwrap() != h.as_f64().unwrap())
            .count();
        assert!(k
            .iter()
            .zip(healthy)
            .all(|(a, h)| a.as_f64().unwrap() <= h.as_f64().unwrap()));
        assert!(lower > 50 && lower < 80, "{lower} samples differ");
        let mean = c["mean_n_per_m"].as_f64().unwrap();
        assert!(mean < last);
        last = mean;
        let sha = c["fe"]["mesh"]["sha256"].as_str().unwrap();
        assert_eq!(sha.len(), 64);
        assert_eq!(c["fe"]["tooth"]["positions"].as_array().unwrap().len(), 17);
    }
    let svg = std::fs::read_to_string(dir.join("cracked_mesh_stiffness.svg")).unwrap();
    assert!(svg.contains("</svg>"));
    let modal = dir.join("modal");
    run_ok(
        gearfe()
            .args(["modal", "pipelines/paper_table6.toml", "--stiffness"])
            .arg(dir.join("stiffness.json"))
            .arg("--out")
            .arg(&modal),
    );
}
