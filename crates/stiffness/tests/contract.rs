//! The contract: v2 round trip, v1 → v2 on the committed fixtures, checks naming their field,
//! non-finite values refused on write and read, merge keeping other parts, load-case choice.

use gearfe_stiffness::*;
use std::path::{Path, PathBuf};

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../lpm/tests/data")
        .join(name)
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("gearfe_stiffness_{}_{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d.join("stiffness.json")
}

fn mesh(mean: f64, torque: Option<f64>) -> MeshLoadCase {
    MeshLoadCase {
        pinion_torque_n_m: torque,
        load_n: Some(100.0),
        mean_n_per_m: mean,
        max_n_per_m: Some(4e8),
        min_n_per_m: Some(2e8),
        curve: Some(MeshCurve {
            pinion_angle_deg: vec![0.0, 180.0],
            k_n_per_m: vec![4e8, 2e8],
            pairs_in_contact: vec![2, 1],
            tooth_pairs: vec![
                ToothPair {
                    pinion_tooth: 0,
                    wheel_tooth: 0,
                    first_sample: 0,
                    secant_n_per_m: vec![2e8, 2e8],
                    tangent_n_per_m: vec![2e8, 2e8],
                    no_load_separation_m: vec![0.0, 0.0],
                },
                ToothPair {
                    pinion_tooth: 1,
                    wheel_tooth: 1,
                    first_sample: 0,
                    secant_n_per_m: vec![2e8],
                    tangent_n_per_m: vec![2e8],
                    no_load_separation_m: vec![0.0],
                },
            ],
        }),
        contact_compliance_m_per_n: None,
        cracked: Vec::new(),
        fe: Some(serde_json::json!({"method": "test"})),
    }
}

fn sample() -> StiffnessFile {
    let mut s = StiffnessFile {
        provenance: vec![Provenance::new(
            "gearfe",
            "0.1.0",
            "test",
            vec![InputFile {
                file: "a.toml".into(),
                sha256: "ab".repeat(32),
            }],
        )],
        ..Default::default()
    };
    s.gear_meshes.insert(
        "stage2".into(),
        GearMesh {
            direction: Direction::TransverseLineOfAction,
            load_cases: vec![mesh(3e8, Some(10.0)), mesh(3.1e8, Some(20.0))],
        },
    );
    s.shafts.insert(
        "shaft1".into(),
        Shaft {
            direction: Direction::Torsional,
            load_cases: vec![ShaftLoadCase {
                torque_n_m: Some(10.0),
                torsional_n_m_per_rad: 1.5e6,
                fe: None,
            }],
        },
    );
    s.bearings.insert(
        "NJ308".into(),
        Bearing {
            direction: Direction::Radial,
            load_cases: vec![BearingLoadCase {
                torque_n_m: None,
                load_n: Some(30.0),
                kx_n_per_m: 3e8,
                ky_n_per_m: 3.5e8,
                fe: None,
            }],
        },
    );
    s
}

#[test]
fn v2_round_trip_through_the_atomic_writer() {
    let s = sample();
    let path = tmp("round_trip");
    write(&path, &s).unwrap();
    assert_eq!(load(&path).unwrap(), s);
    // No temporary file left beside it.
    let left: Vec<_> = std::fs::read_dir(path.parent().unwrap())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(left, vec![std::ffi::OsString::from("stiffness.json")]);
}

#[test]
fn v1_fixtures_convert_to_v2() {
    let s = load(&fixture("stiffness_example.json")).unwrap();
    assert_eq!(s.schema_version, 2);
    let m = &s.gear_meshes["stage1"];
    assert_eq!(m.direction, Direction::NormalToFlank);
    assert_eq!(m.load_cases.len(), 1);
    let c = &m.load_cases[0];
    assert_eq!(c.mean_n_per_m, 3283349.66);
    assert_eq!(c.pinion_torque_n_m, Some(1.0));
    assert_eq!(c.curve.as_ref().unwrap().pairs_in_contact, [5, 4, 4, 5]);
    let st2 = &s.gear_meshes["stage2"].load_cases[0];
    assert_eq!(
        (st2.load_n, st2.contact_compliance_m_per_n),
        (Some(22.5), Some(0.0))
    );
    let sh = &s.shafts["shaft2"];
    assert_eq!(sh.direction, Direction::Torsional);
    assert_eq!(sh.load_cases[0].torsional_n_m_per_rad, 1253852.805);
    assert_eq!(sh.load_cases[0].torque_n_m, Some(1.0));
    let b = &s.bearings["33208"];
    assert_eq!(b.direction, Direction::Radial);
    assert_eq!(b.load_cases[0].kx_n_per_m, 787759199.076);
    assert_eq!(b.load_cases[0].load_n, Some(30.0));
    assert_eq!(
        s.provenance[0].command,
        "hand-written example for pipelines/paper_table6.toml (values of Tables 2-5)"
    );

    let c = load(&fixture("stiffness_synthetic_cracked_v1.json")).unwrap();
    let m = &c.gear_meshes["stage2"].load_cases[0];
    assert_eq!(c.gear_meshes["stage2"].direction, Direction::NormalToFlank);
    assert!(!m.cracked.is_empty());
    assert_eq!(
        m.cracked[0].curve.pinion_angle_deg,
        m.curve.as_ref().unwrap().pinion_angle_deg
    );
    // The same synthetic file written as version 2 (by crates/lpm/tests/common) holds the
    // same entries.
    let v2 = load(&fixture("stiffness_synthetic_cracked.json")).unwrap();
    assert!(
        std::fs::read_to_string(fixture("stiffness_synthetic_cracked.json"))
            .unwrap()
            .contains("\"schema_version\":2")
    );
    assert_eq!(v2.gear_meshes, c.gear_meshes);
    // The converted file writes and reads back as version 2.
    let path = tmp("v1");
    write(&path, &c).unwrap();
    assert_eq!(load(&path).unwrap(), c);
}

/// Each broken file's error names the field (or the line of a parse error).
#[test]
fn every_check_error_names_its_field() {
    let good = serde_json::to_value(sample()).unwrap();
    let cases: Vec<(&str, serde_json::Value, &str)> = vec![
        ("/schema_version", 3.into(), "schema_version"),
        (
            "/gear_meshes/stage2/direction",
            "radial".into(),
            "gear_meshes.stage2.direction",
        ),
        (
            "/shafts/shaft1/direction",
            "normal_to_flank".into(),
            "shafts.shaft1.direction",
        ),
        (
            "/bearings/NJ308/direction",
            "torsional".into(),
            "bearings.NJ308.direction",
        ),
        (
            "/gear_meshes/stage2/load_cases/0/mean_n_per_m",
            (-1.0).into(),
            "gear_meshes.stage2.load_cases[0].mean_n_per_m",
        ),
        (
            "/gear_meshes/stage2/load_cases/0/max_n_per_m",
            0.0.into(),
            "gear_meshes.stage2.load_cases[0].max_n_per_m",
        ),
        (
            "/gear_meshes/stage2/load_cases/0/contact_compliance_m_per_n",
            (-1e-9).into(),
            "gear_meshes.stage2.load_cases[0].contact_compliance_m_per_n",
        ),
        (
            "/gear_meshes/stage2/load_cases/1/pinion_torque_n_m",
            10.0.into(),
            "gear_meshes.stage2.load_cases",
        ),
        (
            "/gear_meshes/stage2/load_cases",
            serde_json::json!([]),
            "gear_meshes.stage2.load_cases",
        ),
        (
            "/gear_meshes/stage2/load_cases/0/curve/k_n_per_m",
            serde_json::json!([4e8]),
            "gear_meshes.stage2.load_cases[0].curve",
        ),
        (
            "/gear_meshes/stage2/load_cases/0/curve/pinion_angle_deg",
            serde_json::json!([0.0, 0.0]),
            "gear_meshes.stage2.load_cases[0].curve.pinion_angle_deg",
        ),
        (
            "/gear_meshes/stage2/load_cases/0/curve/k_n_per_m",
            serde_json::json!([4e8, 2.5e8]),
            "gear_meshes.stage2.load_cases[0].curve.k_n_per_m[1]",
        ),
        (
            "/gear_meshes/stage2/load_cases/0/curve/tooth_pairs/1/first_sample",
            2.into(),
            "gear_meshes.stage2.load_cases[0].curve.tooth_pairs[1].first_sample",
        ),
        (
            "/gear_meshes/stage2/load_cases/0/curve/tooth_pairs/1/tangent_n_per_m",
            serde_json::json!([]),
            "gear_meshes.stage2.load_cases[0].curve.tooth_pairs[1]",
        ),
        (
            "/gear_meshes/stage2/load_cases/0/curve/tooth_pairs/0/tangent_n_per_m",
            serde_json::json!([2e8, -1.0]),
            "gear_meshes.stage2.load_cases[0].curve.tooth_pairs[0].tangent_n_per_m[1]",
        ),
        (
            "/shafts/shaft1/load_cases/0/torsional_n_m_per_rad",
            0.0.into(),
            "shafts.shaft1.load_cases[0].torsional_n_m_per_rad",
        ),
        (
            "/bearings/NJ308/load_cases/0/ky_n_per_m",
            (-2.0).into(),
            "bearings.NJ308.load_cases[0].ky_n_per_m",
        ),
        (
            "/provenance/0/inputs/0/sha256",
            "xyz".into(),
            "provenance[0].inputs[0].sha256",
        ),
    ];
    for (ptr, value, field) in cases {
        let mut v = good.clone();
        let (parent, key) = ptr.rsplit_once('/').unwrap();
        match v.pointer_mut(parent).unwrap_or_else(|| panic!("{ptr}")) {
            serde_json::Value::Array(a) => a[key.parse::<usize>().unwrap()] = value,
            o => o[key] = value,
        }
        let e = parse(&serde_json::to_string_pretty(&v).unwrap(), "s.json").unwrap_err();
        let msg = e.to_string();
        assert!(msg.starts_with("s.json: "), "{msg}");
        assert!(msg.contains(field), "{ptr}: `{msg}` does not name {field}");
    }
    // Unknown and missing fields: serde names the field, with the line.
    let mut v = good.clone();
    v["bearings"]["NJ308"]["load_cases"][0]["kz_n_per_m"] = 1.0.into();
    let msg = parse(&serde_json::to_string_pretty(&v).unwrap(), "s.json")
        .unwrap_err()
        .to_string();
    assert!(msg.contains("kz_n_per_m") && msg.contains("line "), "{msg}");
    let mut v = good;
    v["shafts"]["shaft1"]
        .as_object_mut()
        .unwrap()
        .remove("direction");
    let msg = parse(&serde_json::to_string_pretty(&v).unwrap(), "s.json")
        .unwrap_err()
        .to_string();
    assert!(msg.contains("direction") && msg.contains("line "), "{msg}");
}

#[test]
fn non_finite_values_are_refused_on_write_and_read() {
    for poison in [f64::NAN, f64::INFINITY] {
        let mut s = sample();
        s.shafts.get_mut("shaft1").unwrap().load_cases[0].torsional_n_m_per_rad = poison;
        let path = tmp("nan");
        let e = write(&path, &s).unwrap_err().to_string();
        assert!(
            e.contains("shafts.shaft1.load_cases[0].torsional_n_m_per_rad"),
            "{e}"
        );
        let mut s = sample();
        s.gear_meshes.get_mut("stage2").unwrap().load_cases[0]
            .curve
            .as_mut()
            .unwrap()
            .tooth_pairs[0]
            .no_load_separation_m[0] = poison;
        assert!(write(&path, &s)
            .unwrap_err()
            .to_string()
            .contains("no_load_separation_m[0]"));
    }
    // JSON has no NaN; a number beyond f64 is refused by the parser with its line.
    let text = serde_json::to_string_pretty(&sample())
        .unwrap()
        .replace("1500000.0", "1e400");
    let e = parse(&text, "s.json").unwrap_err().to_string();
    assert!(e.contains("line "), "{e}");
    let text = serde_json::to_string(&sample())
        .unwrap()
        .replace("1500000.0", "NaN");
    assert!(parse(&text, "s.json").is_err());
}

#[test]
fn merge_keeps_other_parts_and_refuses_overlap() {
    let mut a = sample();
    let mut b = StiffnessFile::default();
    b.shafts.insert(
        "shaft2".into(),
        Shaft {
            direction: Direction::Torsional,
            load_cases: vec![ShaftLoadCase {
                torque_n_m: None,
                torsional_n_m_per_rad: 2e6,
                fe: None,
            }],
        },
    );
    b.provenance
        .push(Provenance::new("gearfe", "0.1.0", "part b", Vec::new()));
    a.merge(b.clone(), "b.json", OnConflict::Refuse).unwrap();
    assert_eq!(a.shafts.len(), 2);
    assert!(a.gear_meshes.contains_key("stage2") && a.bearings.contains_key("NJ308"));
    assert_eq!(a.provenance.len(), 2);
    let e = a
        .clone()
        .merge(b.clone(), "b.json", OnConflict::Refuse)
        .unwrap_err();
    assert!(e.to_string().contains("shafts.shaft2"), "{e}");
    // Replace: the newer entry wins, the others stay, the provenance is not repeated.
    b.shafts.get_mut("shaft2").unwrap().load_cases[0].torsional_n_m_per_rad = 3e6;
    a.merge(b, "b.json", OnConflict::Replace).unwrap();
    assert_eq!(a.shafts["shaft2"].load_cases[0].torsional_n_m_per_rad, 3e6);
    assert_eq!(a.provenance.len(), 2);
    // update_file on disk: a v1 file keeps its entries and comes back as v2.
    let path = tmp("update");
    std::fs::copy(fixture("stiffness_example.json"), &path).unwrap();
    let part = StiffnessFile {
        bearings: sample().bearings,
        ..Default::default()
    };
    update_file(&path, part).unwrap();
    let s = load(&path).unwrap();
    assert_eq!(s.gear_meshes.len(), 2);
    assert_eq!(s.bearings.len(), 2);
    assert_eq!(s.bearings["NJ308"].load_cases[0].kx_n_per_m, 3e8);
    assert_eq!(s.bearings["33208"].load_cases[0].kx_n_per_m, 787759199.076);
    assert!(std::fs::read_to_string(&path)
        .unwrap()
        .contains("\"schema_version\": 2"));
}

#[test]
fn the_load_case_is_the_only_one_or_the_one_at_the_torque() {
    let s = sample();
    let cases = &s.gear_meshes["stage2"].load_cases;
    assert_eq!(
        select::load_case(cases, Some(20.0)).unwrap().mean_n_per_m,
        3.1e8
    );
    let e = select::load_case(cases, Some(15.0)).unwrap_err();
    assert!(
        e.contains("15") && e.contains("10 N·m") && e.contains("20 N·m"),
        "{e}"
    );
    let e = select::load_case(cases, None).unwrap_err();
    assert!(e.contains("10 N·m, 20 N·m"), "{e}");
    let one = &s.shafts["shaft1"].load_cases;
    assert_eq!(
        select::load_case(one, Some(99.0))
            .unwrap()
            .torsional_n_m_per_rad,
        1.5e6
    );
}

/// A curve is one whole pinion revolution and a crack depth has one entry (issue 17 item 6: a
/// curve over 36° was interpolated as a ramp across the other 324°, a one-point curve and a
/// repeated depth were accepted).
#[test]
fn a_curve_is_one_whole_revolution_and_a_depth_one_entry() {
    let curve = |angles: Vec<f64>| {
        let n = angles.len();
        MeshCurve {
            pinion_angle_deg: angles,
            k_n_per_m: vec![3e8; n],
            pairs_in_contact: vec![1; n],
            tooth_pairs: Vec::new(),
        }
    };
    let with = |c: MeshCurve| {
        let mut s = sample();
        s.gear_meshes.get_mut("stage2").unwrap().load_cases[0].curve = Some(c);
        s
    };
    let path = tmp("coverage");
    let whole: Vec<f64> = (0..36).map(|i| 10.0 * f64::from(i)).collect();
    write(&path, &with(curve(whole))).unwrap();
    for (angles, says) in [
        (
            (0..10).map(|i| 4.0 * f64::from(i)).collect(),
            "the samples cover 0..36 deg",
        ),
        (vec![0.0], "two or more samples"),
        (vec![-5.0, 180.0], "in [0, 360)"),
        (vec![0.0, 360.0], "in [0, 360)"),
    ] {
        let e = write(&path, &with(curve(angles))).unwrap_err().to_string();
        assert!(
            e.contains("gear_meshes.stage2.load_cases[0].curve.pinion_angle_deg")
                && e.contains(says),
            "{e}"
        );
    }
    let mut s = with(curve(vec![0.0, 180.0]));
    let cracked = CrackedMesh {
        crack_depth_m: 0.001,
        cracked_tooth: 0,
        mean_n_per_m: 2.9e8,
        curve: curve(vec![0.0, 180.0]),
        fe: None,
    };
    s.gear_meshes.get_mut("stage2").unwrap().load_cases[0].cracked = vec![cracked.clone(), cracked];
    let e = write(&path, &s).unwrap_err().to_string();
    assert!(
        e.contains("cracked[1].crack_depth_m") && e.contains("cracked[0] too"),
        "{e}"
    );
}
