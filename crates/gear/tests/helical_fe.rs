#![allow(clippy::needless_range_loop)]
//! FE mesh stiffness of the rig's helical stage 1 (z 34/36, m_n = 2.5 mm, α_n = 20°, β = 12°,
//! a_w = 91.5 mm, b = 100 mm; `meshes/gears/rig_gears.toml`) by the slice model.
//!
//! Model: 2-D plane-strain FE of the whole transverse section of each gear (`z34_whole_2d.msh`,
//! `z36_whole_2d.msh`: tri6, curved; coarse level `*_coarse.msh`), bore fixed, a force normal
//! to the transverse profile spread on a 0.1 mm strip at each of the paper's 16 positions along
//! the path of contact, one factorization per gear; tooth deflection = rigid motion of the
//! tooth section through the load point (0.4 mm band; 1 mm exclusion = 0.4 m_n, stage 2's
//! measure scaled with the module). Mesh stiffness (eqs 27–28): the face width in `face_slices` = 200
//! transverse slices whose contact lags by z tan β_b along the line of action; each pair of each
//! slice = series(pinion tooth, wheel tooth, Yang & Lin contact) per unit width × slice width;
//! slices and pairs in parallel; 50 steps per transverse pitch over one pinion revolution.
//! Values are along the transverse line of action.
//!
//! What the slice model neglects: the slices are independent springs, so a load on one slice
//! does not deflect its neighbours across the face width (the tooth is really a plate,
//! cantilevered from the rim along an inclined contact line). Neglecting that coupling makes
//! the ends of each contact line (where it enters and leaves the flank) as stiff as the middle;
//! the known consequence is an overestimate of the mesh-stiffness fluctuation of helical gears
//! and a small error of the mean (the coupled plate distributes the load over the line; see
//! e.g. Feng, Ma et al. 2019 and Wan, Cao et al. 2014, cited in `analytic/mesh.rs`, whose
//! "slicing method with coupling" corrects exactly this). The 3-D check below measures the
//! per-unit-width premise on a spur slice.

mod common;

use gearfe_gear::analytic::iso6336::iso6336_method_b;
use gearfe_gear::fe::mesh_cycle::{face_slices, CyclePoint, Slice};
use gearfe_gear::fe::mesh_tooth::{tooth_of_mesh, tooth_of_mesh_with};
use gearfe_gear::fe::stage::{stage_stiffness, CurveStats, CycleCurve, StageStiffness};
use gearfe_gear::fe::tooth::ToothStiffness;
use gearfe_gear::geometry::config::GearFile;
use std::path::PathBuf;

fn dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../meshes/gears")
}

fn pipeline() -> GearFile {
    GearFile::load(&dir().join("rig_gears.toml")).unwrap()
}

fn stats(c: &[CyclePoint], shared: bool) -> (f64, f64, f64) {
    let v: Vec<f64> = c
        .iter()
        .map(|p| {
            if shared {
                p.k_shared_n_per_m
            } else {
                p.k_n_per_m
            }
        })
        .collect();
    (
        v.iter().sum::<f64>() / v.len() as f64,
        v.iter().copied().fold(f64::MIN, f64::max),
        v.iter().copied().fold(f64::MAX, f64::min),
    )
}

fn stage1() -> StageStiffness {
    stage_stiffness(&pipeline(), &dir(), "stage1").unwrap_or_else(|e| panic!("{e}"))
}

/// Source: ISO 6336-1:2019 §9 Method B (`analytic::iso6336`, which reproduces ISO/TR 6336-30).
/// Goal: the slice model's mean transverse mesh stiffness within 25 % of ISO's theoretical
/// c_γα·b / C_M for this helical pair (issue 4's band; ISO's values hold from F_t/b ≥ 100 N/mm,
/// the FE model is linear so its k holds at any load). ISO's c_γα enters its dynamic factor K_v
/// with the reduced mass of the transverse plane, i.e. it acts along the transverse line of
/// action per unit face width, the direction of the slice model's values; its c′ carries ISO's
/// own cos β = 0.978 for helical teeth. Why C_M is divided out: see `mesh_fe.rs` (ideal geometry).
/// Expectation: the helical stage lands nearer ISO than the spur stage 2 (`mesh_fe.rs`).
/// Measured values (mean, fluctuation, load sharing, FE/ISO_th, the normal k_t / cos²β and its
/// multiple of Table 2, ε_γ): `docs/results/fe_stiffness.md`.
/// Also: load sharing through the rim below the independent pairs; 4 or 5 pairs in contact at
/// every instant (the paper's eqs 27–28) with the time average ε_γ = ε_α + ε_β.
#[test]
fn helical_stage_mesh_stiffness_against_iso_6336() {
    let p = pipeline();
    let s = stage1();
    let st = p.stage("stage1").unwrap();
    let iso = iso6336_method_b(&p.iso_input(st).unwrap()).unwrap();
    let k_iso = iso.mesh_stiffness_n_per_m(st.face_width_m * 1e3);
    let k_iso_th = k_iso / iso.c_m;
    let CurveStats {
        mean_n_per_m: mean,
        max_n_per_m: max,
        min_n_per_m: min,
    } = s.stats(CycleCurve::IndependentPairs);
    let CurveStats {
        mean_n_per_m: shared,
        max_n_per_m: smax,
        min_n_per_m: smin,
    } = s.stats(CycleCurve::LoadSharing);
    let cos2 = st.helix_angle_deg.to_radians().cos().powi(2);
    eprintln!(
        "stage 1 slice model (transverse): mean {mean:.4e} N/m (min {min:.4e}, max {max:.4e}, fluctuation {:.2} %), load sharing {shared:.4e} ({smin:.4e} … {smax:.4e}); ISO c_γα·b {k_iso:.4e} (C_M = {}), theoretical {k_iso_th:.4e}: FE/ISO_th {:.3}, shared/ISO_th {:.3}, FE/ISO {:.3}; normal K_m = k/cos²β = {:.4e} (/ISO_th {:.3})",
        100.0 * (max - min) / mean,
        iso.c_m,
        mean / k_iso_th,
        shared / k_iso_th,
        mean / k_iso,
        mean / cos2,
        mean / cos2 / k_iso_th
    );
    assert!((mean / k_iso_th - 1.0).abs() < 0.25);
    assert!(shared < mean && shared > 0.8 * mean);
    assert!(min < mean && mean < max);
    // ε_γ = 1.437 + 2.647 = 4.084: 4 or 5 pairs, on average ε_γ (the slices' midpoint rule
    // shortens the overlap by half a slice at each face; the sampling adds up to 1/50).
    let eps = s.contact_ratio + s.overlap_ratio;
    assert!(s
        .cycle
        .iter()
        .all(|c| (4..=5).contains(&c.pairs_in_contact)));
    let pairs = s
        .cycle
        .iter()
        .map(|c| c.pairs_in_contact as f64)
        .sum::<f64>()
        / s.cycle.len() as f64;
    eprintln!("pairs in contact: mean {pairs:.4}, ε_γ = {eps:.4}");
    assert!((pairs - eps).abs() < 2.0 / 50.0, "{pairs} vs {eps}");
    assert_eq!(s.cycle.len(), 34 * 50);
    assert_eq!(s.face_slices, 200);
    let doc = "fe_stiffness";
    gearfe_quoted::number(doc, "stage1_mean", mean);
    gearfe_quoted::number(doc, "stage1_fluctuation_pct", 100.0 * (max - min) / mean);
    gearfe_quoted::number(doc, "stage1_shared", shared);
    gearfe_quoted::number(doc, "stage1_vs_iso_th", mean / k_iso_th);
    gearfe_quoted::number(doc, "stage1_normal", mean / cos2);
    let table2 = common::paper_mesh_stiffness_n_per_m("stage1");
    gearfe_quoted::number(doc, "stage1_vs_table2", mean / cos2 / table2);
    gearfe_quoted::number(doc, "stage1_eps_gamma", eps);
}

/// Goal: the slice model with β = 0 is the spur machinery, on the same code path
/// (`mesh_cycle_sliced`, which `stage_stiffness` uses for spur and helical stages alike).
/// Data: the spur stage 2 (z17/z18 whole gears). One slice of lag 0 and weight 1 is what the
/// spur stage runs: bit-for-bit the same cycle; 20 slices of lag 0 (β_b = 0) sum twenty
/// twentieths of it: within 1e-12.
#[test]
fn slice_model_with_zero_helix_is_the_spur_machinery() {
    let s = stage_stiffness(&pipeline(), &dir(), "stage2").unwrap();
    assert_eq!(s.face_slices, 1);
    let one = s
        .cycle_with(
            &[Slice {
                lag_m: 0.0,
                weight: 1.0,
            }],
            50,
        )
        .unwrap();
    let twenty = s
        .cycle_with(&face_slices(0.08, 0.0, 20).unwrap(), 50)
        .unwrap();
    assert_eq!(one.len(), s.cycle.len());
    for ((a, b), c) in s.cycle.iter().zip(&one).zip(&twenty) {
        assert_eq!(a.k_n_per_m.to_bits(), b.k_n_per_m.to_bits());
        assert_eq!(a.k_shared_n_per_m.to_bits(), b.k_shared_n_per_m.to_bits());
        assert_eq!(a.pairs_in_contact, b.pairs_in_contact);
        assert!((c.k_n_per_m / a.k_n_per_m - 1.0).abs() < 1e-12);
        assert!((c.k_shared_n_per_m / a.k_shared_n_per_m - 1.0).abs() < 1e-12);
        assert_eq!(c.pairs_in_contact, a.pairs_in_contact);
    }
}

/// Goal: the number of slices is converged. Mean, max and min of the stage-1 curve for 25 … 400
/// slices; 200 (the pipeline's) against 400 within 0.2 % on max and min and 0.05 % on the mean.
/// The mean barely depends on the slicing (each slice is a time-shifted copy of the same
/// transverse cycle); max and min converge like 1/n (the slices' contact ends are steps).
/// Also 100 instead of 50 steps per pitch changes the mean by < 0.1 %.
#[test]
fn the_number_of_slices_is_converged() {
    let s = stage1();
    let (b, beta_b) = (0.1, s.base_helix_angle_deg.to_radians());
    let mut rows = Vec::new();
    for n in [25, 50, 100, 200, 400] {
        let c = s
            .cycle_with(&face_slices(b, beta_b, n).unwrap(), 50)
            .unwrap();
        let (m, mx, mn) = stats(&c, false);
        eprintln!(
            "{n:4} slices: mean {m:.6e}, max {mx:.6e}, min {mn:.6e}, fluctuation {:.3} %",
            100.0 * (mx - mn) / m
        );
        rows.push((n, m, mx, mn));
    }
    let (_, m2, x2, n2) = rows[3];
    let (_, m4, x4, n4) = rows[4];
    assert!((m2 / m4 - 1.0).abs() < 5e-4, "mean {m2} vs {m4}");
    assert!((x2 / x4 - 1.0).abs() < 2e-3, "max {x2} vs {x4}");
    assert!((n2 / n4 - 1.0).abs() < 2e-3, "min {n2} vs {n4}");
    // The stage's mean is integrated between the jumps (fe::mesh_cycle::cycle_mean); the
    // 200 slices at 50 steps per pitch sample it to within their smoothing (measured 1.0e-4).
    let CurveStats {
        mean_n_per_m: m, ..
    } = s.stats(CycleCurve::IndependentPairs);
    assert!(
        (m / m2 - 1.0).abs() < 5e-4,
        "the pipeline's 200 slices: {m} vs {m2}"
    );
    let fine = s
        .cycle_with(&face_slices(b, beta_b, 200).unwrap(), 100)
        .unwrap();
    let (mf, _, _) = stats(&fine, false);
    assert!((mf / m - 1.0).abs() < 1e-3, "{mf} vs {m}");
}

/// Goal: what the slicing does, on the FE teeth. The transverse section alone (one slice: a
/// spur mesh of the transverse profiles, ε_α = 1.44) fluctuates by tens of percent between one
/// and two pairs; spreading the same section over ε_β = 2.65 pitches of overlap leaves a few
/// percent, and keeps the mean (a time average of time-shifted copies of one periodic curve),
/// within 0.2 %. The section's mean is taken at 1000 steps per pitch: at 50 its jumps between
/// one and two pairs are sampled with an error of up to 1/50 of a pitch (+0.7 % here), which the
/// 200 slices of the helical curve average out.
#[test]
fn slicing_smooths_the_transverse_section_and_keeps_its_mean() {
    let s = stage1();
    let one = [Slice {
        lag_m: 0.0,
        weight: 1.0,
    }];
    let (ms, _, _) = stats(&s.cycle_with(&one, 1000).unwrap(), false);
    let (_, xs, ns) = stats(&s.cycle_with(&one, 50).unwrap(), false);
    let CurveStats {
        mean_n_per_m: mh,
        max_n_per_m: xh,
        min_n_per_m: nh,
    } = s.stats(CycleCurve::IndependentPairs);
    let (fs, fh) = ((xs - ns) / ms, (xh - nh) / mh);
    eprintln!(
        "transverse section alone: mean {ms:.4e}, fluctuation {:.1} %; sliced: mean {mh:.4e}, fluctuation {:.2} %",
        100.0 * fs,
        100.0 * fh
    );
    assert!(fh < 0.25 * fs);
    assert!((mh / ms - 1.0).abs() < 2e-3, "{mh} vs {ms}");
}

fn tooth(msh: &str, half: bool) -> ToothStiffness {
    let p = pipeline();
    let m = p.mesh.iter().find(|m| m.msh == msh).unwrap();
    let mesh = gearfe_msh::read(&dir().join(msh)).unwrap();
    if half {
        tooth_of_mesh_with(&p, m, &mesh, true).unwrap()
    } else {
        tooth_of_mesh(&p, m, &mesh).unwrap()
    }
}

fn ks(t: &ToothStiffness) -> Vec<f64> {
    t.positions.iter().map(|p| p.k_n_per_m).collect()
}

/// The stage-1 teeth on their meshes (z34 and z36 whole, 16 strips of 0.1 mm).
/// Goal 1: halving the strip width (the strips' middle halves, same mesh) changes k by < 1 %
/// (the section measure leaves out the local indentation; issue 4).
/// Goal 2: the coarse level (refine 2) within 3 % of the default at every position (measured
/// ≤ 2.5 %, z36 near the root; the default against refine 0.5 is within 0.93 %: the ignored
/// test below, which needs gmsh to make the fine meshes).
#[test]
fn stage1_teeth_strip_width_and_coarse_level() {
    for z in [34, 36] {
        let d = tooth(&format!("z{z}_whole_2d.msh"), false);
        let h = tooth(&format!("z{z}_whole_2d.msh"), true);
        let c = tooth(&format!("z{z}_whole_2d_coarse.msh"), false);
        let (kd, kh, kc) = (ks(&d), ks(&h), ks(&c));
        for i in 0..kd.len() {
            eprintln!(
                "z{z} position {i}: k {:.4e} N/m; half strip {:+.3} %, coarse {:+.2} %",
                kd[i],
                100.0 * (kh[i] / kd[i] - 1.0),
                100.0 * (kc[i] / kd[i] - 1.0)
            );
            assert!((kh[i] / kd[i] - 1.0).abs() < 0.01);
            assert!((kc[i] / kd[i] - 1.0).abs() < 0.03);
        }
        assert_eq!(kd.len(), 16);
    }
}

/// Goal: mesh convergence of the stage-1 teeth, default against fine (refine 0.5), within 2 %
/// at every position (issue 4's criterion for the finest two levels; measured −0.93 … +0.92 %,
/// both signs: mesh noise of the section measure). Ignored: the fine meshes
/// (4.3 / 4.7 MB) are not committed; this test makes them with gmsh (≈ 10 s each) if missing.
#[test]
#[ignore = "needs gmsh to make z34/z36_whole_2d_fine.msh (not committed)"]
fn stage1_teeth_default_against_fine() {
    let p = pipeline();
    for z in [34, 36] {
        let m = p
            .mesh
            .iter()
            .find(|m| m.msh == format!("z{z}_whole_2d_fine.msh"))
            .unwrap();
        gearfe_gear::geometry::freshness::ensure_mesh(&p, &dir(), m, "gmsh").unwrap();
        let kd = ks(&tooth(&format!("z{z}_whole_2d.msh"), false));
        let kf = ks(&tooth(&m.msh, false));
        for i in 0..kd.len() {
            let d = kd[i] / kf[i] - 1.0;
            eprintln!("z{z} position {i}: default/fine − 1 = {:+.2} %", 100.0 * d);
            assert!(d.abs() < 0.02);
        }
    }
}

/// A 3-D check of the 2-D section per unit width, the premise of the slice model: the committed
/// 3-D spur slice `z17_sector3_3d.msh` (stage-2 pinion, 3-tooth sector, 20 mm of the face,
/// tet10, faces free, bore fixed, 9 strips of 0.5 mm across the face width, 1000 N normal to the
/// flank) against the 2-D sector `z17_sector3_2d.msh` (same sector and BCs, tri6) in plane
/// stress and plane strain, interpolated at the 3-D positions' roll angles. Same deflection
/// measure (rigid fit of the tooth section, through the whole face width in 3-D, evaluated at
/// mid-face). A slab of 1.8 tooth heights is neither limit: its k per unit width must lie
/// between them (1 % slack for the interpolation and the coarser 3-D mesh). Measured on the
/// committed refine-2.1 mesh: 0.3–2.4 % below plane strain, 2.8–4.6 % above plane stress (on
/// the earlier refine-1 mesh: 2.4–3.7 % and 1.4–3.3 %). For the 100 mm face of stage 1 (18
/// tooth heights) the free ends are a small part of the width, which is why the slices are
/// plane strain. Runs in ≈ 2 s (41k DOF, one factorization, 9 solves; 138k DOF and 17–22 s at
/// refine 1). The helical 3-D sector: `helical3d_fe.rs`.
#[test]
fn three_d_slice_per_unit_width_lies_between_plane_stress_and_plane_strain() {
    use gearfe_fem::Analysis;
    use gearfe_gear::fe::mesh_tooth::load_positions;
    use gearfe_gear::fe::tooth::{tooth_stiffness, SectionSpec};
    let p = pipeline();
    let fe = p.fe.clone().unwrap();
    let spec = SectionSpec {
        band_m: fe.section_band_m,
        exclusion_m: fe.section_exclusion_m,
    };
    let run = |msh: &str, a: Analysis| {
        let m = p.mesh.iter().find(|m| m.msh == msh).unwrap();
        let mesh = gearfe_msh::read(&dir().join(msh)).unwrap();
        let (mut pos, frame, _) = load_positions(&p, m).unwrap();
        let b = if a == Analysis::Solid3d {
            m.face_width_m.unwrap()
        } else {
            1.0
        };
        for q in &mut pos {
            q.point[2] = if a == Analysis::Solid3d { 0.5 * b } else { 0.0 };
        }
        let t = tooth_stiffness(
            &mesh,
            a,
            fe.material(),
            b,
            "bore",
            &pos,
            &frame,
            &spec,
            fe.force_n,
        )
        .unwrap_or_else(|e| panic!("{msh}: {e}"));
        let rolls: Vec<f64> = t.positions.iter().map(|q| q.roll_angle_deg).collect();
        let k: Vec<f64> = t.positions.iter().map(|q| q.k_n_per_m / b).collect();
        (rolls, k, t.dofs, t.factor_s)
    };
    let t0 = std::time::Instant::now();
    let (r3, k3, dofs, factor_s) = run("z17_sector3_3d.msh", Analysis::Solid3d);
    let elapsed = t0.elapsed().as_secs_f64();
    let (r2, pe, _, _) = run("z17_sector3_2d.msh", Analysis::PlaneStrain);
    let (_, ps, _, _) = run("z17_sector3_2d.msh", Analysis::PlaneStress);
    let interp = |k: &[f64], x: f64| {
        let i = r2.partition_point(|r| *r <= x).clamp(1, r2.len() - 1) - 1;
        let f = (x - r2[i]) / (r2[i + 1] - r2[i]);
        k[i] * (1.0 - f) + k[i + 1] * f
    };
    eprintln!("3-D: {dofs} DOF, factor {factor_s:.1} s, whole run {elapsed:.1} s");
    assert_eq!(r3.len(), 9);
    for i in 0..r3.len() {
        assert!(r3[i] > r2[0] && r3[i] < r2[r2.len() - 1]);
        let (kpe, kps) = (interp(&pe, r3[i]), interp(&ps, r3[i]));
        eprintln!(
            "roll {:.2}°: 3-D {:.4e} N/m per m; plane strain {:.4e} ({:+.2} %), plane stress {:.4e} ({:+.2} %)",
            r3[i],
            k3[i],
            kpe,
            100.0 * (k3[i] / kpe - 1.0),
            kps,
            100.0 * (k3[i] / kps - 1.0)
        );
        assert!(k3[i] < 1.01 * kpe && k3[i] > 0.99 * kps);
    }
}
