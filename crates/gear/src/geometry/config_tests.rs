//! The committed gear file, the generator, and the committed meshes (read with gearfe-msh;
//! gmsh is needed only by the ignored regeneration test).

use super::*;
use crate::geometry::involute::roll_angle_at;
use crate::geometry::profile::{norm, polar_angle};
use std::collections::HashMap;
use std::path::PathBuf;

pub(crate) fn gears_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../meshes/gears")
}

fn rig_gears() -> GearFile {
    GearFile::load(&gears_dir().join("rig_gears.toml")).unwrap()
}

#[test]
#[ignore = "needs gmsh; rewrites meshes/gears"]
fn regenerate_rig_meshes() {
    let dir = gears_dir();
    let files = generate(&dir.join("rig_gears.toml"), &dir, true).unwrap();
    for f in files {
        let bytes = std::fs::metadata(&f).unwrap().len();
        if f.extension().is_some_and(|e| e == "msh") {
            let m = gearfe_msh::read(&f).unwrap();
            let d = m.dim();
            let n = m.elements.iter().filter(|e| e.kind.dim() == d).count();
            println!(
                "{} {bytes} bytes, {} nodes, {n} elements of dim {d}",
                f.display(),
                m.nodes.len()
            );
        } else {
            println!("{} {bytes} bytes", f.display());
        }
    }
}

/// `Point(id) = {x, y, z};` and curve definitions of a .geo text.
fn parse_geo(text: &str) -> (HashMap<usize, [f64; 2]>, HashMap<usize, Vec<usize>>) {
    let mut pts = HashMap::new();
    let mut curves = HashMap::new();
    for line in text.lines() {
        let Some((head, body)) = line.split_once(" = {") else {
            continue;
        };
        let Some(open) = head.find('(') else { continue };
        let kind = &head[..open];
        let Ok(id) = head[open + 1..head.len() - 1].parse::<usize>() else {
            continue;
        };
        let nums: Vec<&str> = body.trim_end_matches("};").split(", ").collect();
        match kind {
            "Point" => {
                pts.insert(id, [nums[0].parse().unwrap(), nums[1].parse().unwrap()]);
            }
            "Spline" | "Line" | "Circle" => {
                curves.insert(id, nums.iter().map(|n| n.parse().unwrap()).collect());
            }
            _ => {}
        }
    }
    (pts, curves)
}

fn physical(text: &str, name: &str) -> Option<Vec<String>> {
    let key = format!("(\"{name}\") = {{");
    let line = text
        .lines()
        .find(|l| l.starts_with("Physical") && l.contains(&key))?;
    let body = line.split_once(" = {")?.1.trim_end_matches("};");
    Some(body.split(", ").map(|n| n.to_string()).collect())
}

#[test]
fn committed_geo_files_match_the_generator() {
    let p = rig_gears();
    for m in &p.mesh {
        let text = p.geo(m).unwrap();
        let path = gears_dir().join(format!("{}.geo", m.geo));
        let committed = std::fs::read_to_string(&path).unwrap();
        assert!(
            committed == text,
            "{} is stale: regenerate (README.md)",
            path.display()
        );
    }
}

#[test]
fn geo_has_every_group_and_the_strips_where_the_geometry_says() {
    let p = rig_gears();
    let m = p
        .mesh
        .iter()
        .find(|m| m.msh == "z17_sector3_2d.msh")
        .unwrap();
    let text = p.geo(m).unwrap();
    let (_, strips, profile) = p.mesh_inputs(m).unwrap();
    let mut names: Vec<String> = ["body", "bore", "cut_left", "cut_right"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    for t in ["m1", "0", "1"] {
        for side in ["drive", "coast"] {
            for kind in ["root", "fillet", "flank"] {
                names.push(format!("{kind}_{t}_{side}"));
            }
        }
        names.push(format!("tip_{t}"));
        names.push(format!("tooth_root_{t}"));
    }
    for k in 0..17 {
        names.push(format!("load_{k}"));
    }
    for n in &names {
        assert!(physical(&text, n).is_some(), "group {n} missing");
    }
    assert!(physical(&text, "load_17").is_none());
    for key in [
        "Mesh.ElementOrder = 2",
        "Mesh.SecondOrderLinear = 0",
        "Field[2] = Threshold",
    ] {
        assert!(text.contains(key), "{key}");
    }
    let (pts, curves) = parse_geo(&text);
    let rb = profile.gear.base_radius;
    for s in &strips[0] {
        // Three curves in order along the flank; the middle one is also `half_load_k`.
        let ids = physical(&text, &format!("load_{}", s.index)).unwrap();
        assert_eq!(ids.len(), 3);
        let half = physical(&text, &format!("half_load_{}", s.index)).unwrap();
        assert_eq!(half, vec![ids[1].clone()]);
        let first = &curves[&ids[0].parse::<usize>().unwrap()];
        let last = &curves[&ids[2].parse::<usize>().unwrap()];
        let (a, b) = (pts[&first[0]], pts[&last[last.len() - 1]]);
        let c: Vec<usize> = ids
            .iter()
            .flat_map(|i| curves[&i.parse::<usize>().unwrap()].clone())
            .collect();
        let c = &c;
        assert!(
            (norm(a) - s.radii[0]).abs() < 1e-12,
            "strip {} start",
            s.index
        );
        assert!(
            (norm(b) - s.radii[1]).abs() < 1e-12,
            "strip {} end",
            s.index
        );
        // every spline point is on the involute, within the strip
        for id in c {
            let q = pts[id];
            let th = profile.gear.involute_angle_at(norm(q)).unwrap();
            assert!((polar_angle(q) - th).abs() * norm(q) < 1e-12);
            let roll = roll_angle_at(rb, norm(q)).unwrap();
            assert!(
                roll >= s.roll - 1e-3 && roll <= s.roll + 1e-3 || (norm(q) - s.radius).abs() < 2e-4
            );
        }
    }
}

/// Node indices of a physical group.
fn group_nodes(mesh: &gearfe_msh::Mesh, name: &str) -> Vec<usize> {
    let g = mesh
        .group(name)
        .unwrap_or_else(|| panic!("no group {name}: {:?}", mesh.group_names()));
    let mut n: Vec<usize> = g
        .elements
        .iter()
        .flat_map(|&e| mesh.elements[e].nodes.iter().copied())
        .collect();
    n.sort_unstable();
    n.dedup();
    n
}

#[test]
fn committed_2d_meshes_have_strips_at_the_radii_and_nodes_on_the_profile() {
    let p = rig_gears();
    let mut counts = Vec::new();
    for name in [
        "z17_sector3_2d_coarse.msh",
        "z17_sector3_2d.msh",
        "z17_sector3_2d_fine.msh",
        "z18_sector3_2d.msh",
        "z34_sector3_2d.msh",
        "z36_sector3_2d.msh",
        "z17_whole_2d.msh",
    ] {
        let m = p.mesh.iter().find(|m| m.msh == name).unwrap();
        let (_, strips, profile) = p.mesh_inputs(m).unwrap();
        let mesh = gearfe_msh::read(&gears_dir().join(name)).unwrap();
        assert_eq!(mesh.dim(), 2, "{name}");
        assert!(mesh
            .elements
            .iter()
            .all(|e| e.kind.dim() < 2 || e.kind.num_nodes() == 6));
        let g = &profile.gear;
        let stage = p.stage(&m.stage).unwrap();
        let w = stage.strip_width_m;
        for s in &strips[m.gear] {
            let nodes = group_nodes(&mesh, &format!("load_{}", s.index));
            assert!(nodes.len() >= 3, "{name}: load_{}", s.index);
            let mut rmin = f64::INFINITY;
            let mut rmax = 0.0f64;
            for &n in &nodes {
                let r = mesh.nodes[n][0].hypot(mesh.nodes[n][1]);
                rmin = rmin.min(r);
                rmax = rmax.max(r);
            }
            assert!(
                (rmin - s.radii[0]).abs() < 1e-9 && (rmax - s.radii[1]).abs() < 1e-9,
                "{name}: load_{} radii {rmin} … {rmax} vs {:?}",
                s.index,
                s.radii
            );
            assert!((0.5 * (rmin + rmax) - s.radius).abs() < w);
        }
        // every node of the loaded flank (vertices and mid-edge nodes) on the generated involute
        let mut worst = 0.0f64;
        for n in group_nodes(&mesh, "flank_0_drive") {
            let q = [mesh.nodes[n][0], mesh.nodes[n][1]];
            let r = norm(q);
            let th = g.involute_angle_at(r).unwrap();
            worst = worst.max((polar_angle(q) - th).abs() * r);
        }
        assert!(
            worst < 1e-6,
            "{name}: flank node {worst} m off the involute"
        );
        // and the fillet nodes on the generated fillet
        let mut worst = 0.0f64;
        for n in group_nodes(&mesh, "fillet_0_drive") {
            let q = [mesh.nodes[n][0], mesh.nodes[n][1]];
            let on = profile
                .point_on_flank(norm(q).min(profile.form_radius))
                .unwrap();
            worst = worst.max(crate::geometry::profile::dist(q, on));
        }
        assert!(worst < 1e-6, "{name}: fillet node {worst} m off the fillet");
        // bore nodes on the bore circle
        for n in group_nodes(&mesh, "bore") {
            let r = mesh.nodes[n][0].hypot(mesh.nodes[n][1]);
            assert!((r - stage.bore_radius_m[m.gear]).abs() < 1e-9);
        }
        let whole = matches!(m.teeth, crate::geometry::geo::Teeth::Whole);
        assert_eq!(mesh.group("cut_left").is_some(), !whole, "{name}");
        assert!(mesh.group("tooth_root_0").is_some() && mesh.group("body").is_some());
        counts.push(mesh.elements.len());
    }
    // the three refinement levels of the z = 17 sector
    assert!(counts[0] < counts[1] && counts[1] < counts[2], "{counts:?}");
}

#[test]
fn gear_file_errors_name_the_field() {
    let text = std::fs::read_to_string(gears_dir().join("rig_gears.toml")).unwrap();
    let bad = text.replacen("normal_module_m", "normal_modul_m", 1);
    let e = GearFile::from_toml(&bad, "rig.toml")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("rig.toml") && e.contains("normal_modul_m"),
        "{e}"
    );
    let p = rig_gears();
    let e = p.stage("stage9").unwrap_err().to_string();
    assert!(e.contains("stage9") && e.contains("stage1"), "{e}");
    let mut m = p.mesh[0].clone();
    m.teeth = crate::geometry::geo::Teeth::Sector(2);
    let e = p.geo(&m).unwrap_err().to_string();
    assert!(e.contains("teeth"), "{e}");
    let mut m = p.mesh[0].clone();
    m.dim = 4;
    assert!(p.geo(&m).unwrap_err().to_string().contains("mesh.dim"));
    // Two stages of one name (issue 17 item 6).
    let twice = text.replacen("name = \"stage2\"", "name = \"stage1\"", 1);
    let e = GearFile::from_toml(&twice, "rig.toml")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("rig.toml") && e.contains("`stage1` is used twice"),
        "{e}"
    );
}

#[test]
fn committed_3d_spur_sector_has_strips_across_the_face_width() {
    let p = rig_gears();
    let m = p
        .mesh
        .iter()
        .find(|m| m.msh == "z17_sector3_3d.msh")
        .unwrap();
    let (_, strips, profile) = p.mesh_inputs(m).unwrap();
    let mesh = gearfe_msh::read(&gears_dir().join(&m.msh)).unwrap();
    assert_eq!(mesh.dim(), 3);
    assert!(mesh
        .elements
        .iter()
        .all(|e| e.kind.dim() < 3 || e.kind.num_nodes() == 10));
    let b = m.face_width_m.unwrap();
    for s in &strips[0] {
        let nodes = group_nodes(&mesh, &format!("load_{}", s.index));
        let (mut rmin, mut rmax, mut zmin, mut zmax) =
            (f64::INFINITY, 0.0f64, f64::INFINITY, 0.0f64);
        for &n in &nodes {
            let [x, y, z] = mesh.nodes[n];
            rmin = rmin.min(x.hypot(y));
            rmax = rmax.max(x.hypot(y));
            zmin = zmin.min(z);
            zmax = zmax.max(z);
        }
        assert!(
            (rmin - s.radii[0]).abs() < 1e-9 && (rmax - s.radii[1]).abs() < 1e-9,
            "load_{}",
            s.index
        );
        assert!(zmin.abs() < 1e-12 && (zmax - b).abs() < 1e-12);
    }
    let mut worst = 0.0f64;
    for n in group_nodes(&mesh, "flank_0_drive") {
        let q = [mesh.nodes[n][0], mesh.nodes[n][1]];
        let th = profile.gear.involute_angle_at(norm(q)).unwrap();
        worst = worst.max((polar_angle(q) - th).abs() * norm(q));
    }
    assert!(worst < 1e-6, "flank node {worst} m off the involute");
    for g in [
        "bore",
        "cut_left",
        "cut_right",
        "face_front",
        "face_back",
        "body",
        "fillet_0_drive",
    ] {
        assert!(mesh.group(g).is_some(), "{g}");
    }
}

#[test]
fn helical_3d_geo_has_per_slice_strips_and_the_lead() {
    let p = rig_gears();
    let mut m = p
        .mesh
        .iter()
        .find(|m| m.msh == "z34_sector3_3d_coarse.msh")
        .unwrap()
        .clone();
    let text = p.geo(&m).unwrap();
    let sl = p.helical_slicing(&m).unwrap();
    assert_eq!(sl.slices, 4);
    let (pair, _, _) = p.mesh_inputs(&m).unwrap();
    let g = &pair.gears[0];
    // the lead of the reference helix over one slice of the contact-line slicing
    let dth = sl.slice_width_m * g.spec.helix_angle.tan() / g.reference_radius;
    assert!(
        text.contains(&format!("{{0, 0, 1}}, {{0, 0, 0}}, {dth}}}")),
        "twist per slice"
    );
    for k in 0..16 {
        for j in 0..4 {
            for g in [format!("load_{k}_s{j}"), format!("half_load_{k}_s{j}")] {
                assert!(physical(&text, &g).is_some(), "{g}");
            }
        }
        assert!(physical(&text, &format!("load_{k}")).is_none());
    }
    assert!(physical(&text, "flank_0_drive").unwrap().len() >= 4 * 33);
    assert!(text.contains("Physical Volume(\"body\") = {ex0[1], ex1[1], ex2[1], ex3[1]};"));
    // a `slices` that is not the contact-line slicing is refused, naming the field and the value
    m.slices = 5;
    let e = p.geo(&m).unwrap_err().to_string();
    assert!(e.contains("mesh.slices") && e.contains("4 slices"), "{e}");
}
