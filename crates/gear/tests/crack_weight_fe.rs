#![allow(clippy::needless_range_loop)]
//! FE of the cracked stage-2 pinion (z = 17) against the weight-function crack model (issue 4,
//! "cracked stiffness within 15 % of a cracked-tooth energy model up to half the tooth
//! thickness").
//!
//! Source: `analytic::crack_field` — K_I, K_II from the UNCRACKED stress on the crack line by an
//! edge-crack weight function (Bueckner 1970; Rice 1972; Glinka & Shen 1991, M₂ = 3, half-plane
//! references Y₀ = 1.1215, Y₁ = 0.439 of Tada, Paris & Irwin 2000; mode II with the mode-I weight
//! function) and ΔC = (2b/E')∫₀^q [(K_I/F)² + (K_II/F)²] da (Castigliano / Paris). The uncracked
//! stress is the FE's own: the closed-crack model of each cracked mesh (`fe::crack::close_crack`)
//! solved for the 17 load positions (`fe::crack_stress`). So this is LEFM applied to the healthy
//! FE field, a check of the cracked FE (duplicated crack nodes, no crack-tip elements) against
//! the energy the crack must release, not an analytical model independent of the FE.
//! Goal: the crack's compliance by two routes that share only the uncracked field.
//! Meshes: `z17_whole_2d_crack_q{0.5,1,2,4,6}.msh` (default level; the crack of `[crack]`: mouth
//! at the 30° tangent point of the drive fillet, υ = 45°). BCs: bore fixed; 1000 N normal to the
//! drive flank on a 0.2 mm strip at each of the 17 positions; plane strain, E = 200 GPa, ν = 0.3,
//! b = 80 mm (`[fe]`). Tolerances: at each assert.

mod common;

use gearfe_fem::Analysis;
use gearfe_gear::analytic::crack_field::{field_crack_compliance, CrackBody};
use gearfe_gear::analytic::crack_lefm::CrackCompliance;
use gearfe_gear::fe::crack::{close_crack, crack_faces};
use gearfe_gear::fe::crack_stress::{closed_crack_line_stress, CrackLineStress};
use gearfe_gear::fe::cracked::crack_meshes;
use gearfe_gear::fe::mesh_tooth::tooth_of_mesh;
use gearfe_gear::fe::tooth::ToothStiffness;
use gearfe_gear::geometry::config::GearFile;
use std::path::PathBuf;
use std::sync::OnceLock;

fn dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../meshes/gears")
}

fn pipeline() -> &'static GearFile {
    static P: OnceLock<GearFile> = OnceLock::new();
    P.get_or_init(|| GearFile::load(&dir().join("rig_gears.toml")).unwrap())
}

/// One cracked mesh: the FE cracked and closed teeth, the closed model's crack-line stress, and
/// the crack's geometry.
struct Depth {
    q: f64,
    cracked: ToothStiffness,
    closed: ToothStiffness,
    stress: CrackLineStress,
    /// Chord of the root circle along the crack line from the mouth (m).
    body_chord_m: f64,
    /// Depth at which the crack reaches the tooth centre line (m).
    to_centre_line_m: f64,
}

/// Samples along the crack: every 10 µm (the finest crack-tip elements are 20 µm), ≥ 100.
const SAMPLE_STEP_M: f64 = 1e-5;

fn runs() -> &'static Vec<Depth> {
    static R: OnceLock<Vec<Depth>> = OnceLock::new();
    R.get_or_init(|| {
        let p = pipeline();
        let meshes = crack_meshes(p, "stage2", 0, 1.0);
        std::thread::scope(|s| {
            let h: Vec<_> = meshes
                .iter()
                .map(|m| {
                    s.spawn(move || {
                        let q = m.crack_depth_m.unwrap();
                        let mesh = gearfe_msh::read(&dir().join(&m.msh)).unwrap();
                        let faces = crack_faces(&mesh).unwrap();
                        let closed_mesh = close_crack(&mesh, &faces);
                        let samples = ((q / SAMPLE_STEP_M).ceil() as usize).max(100);
                        let (pair, _, profile) = p.mesh_inputs(m).unwrap();
                        let c = p.crack_of(m, &profile).unwrap().unwrap();
                        Depth {
                            q,
                            cracked: tooth_of_mesh(p, m, &mesh).unwrap(),
                            closed: tooth_of_mesh(p, m, &closed_mesh).unwrap(),
                            stress: closed_crack_line_stress(p, m, &closed_mesh, samples).unwrap(),
                            body_chord_m: c.chord_to_circle(pair.gears[0].root_radius).unwrap(),
                            to_centre_line_m: c.depth_to_centre_line(),
                        }
                    })
                })
                .collect();
            h.into_iter().map(|h| h.join().unwrap()).collect()
        })
    })
}

/// E' of the pipeline's analysis and the face width.
fn modulus_and_width() -> (f64, f64) {
    let p = pipeline();
    let fe = p.fe.as_ref().unwrap();
    let e = match fe.analysis {
        Analysis::PlaneStrain => fe.youngs_modulus / (1.0 - fe.poisson_ratio.powi(2)),
        _ => fe.youngs_modulus,
    };
    (e, p.stage("stage2").unwrap().face_width_m)
}

/// ΔC of the model at position `i` of depth `d` in the body `body`.
fn model(d: &Depth, i: usize, body: &CrackBody) -> CrackCompliance {
    let (e, b) = modulus_and_width();
    field_crack_compliance(
        body,
        d.q,
        |x| d.stress.normal(i, x),
        |x| d.stress.shear(i, x),
        e,
        b,
    )
    .unwrap()
}

/// The uncracked field the model reads does not depend on which closed mesh it comes from: on
/// the first 4 mm of the crack line the q = 6 mm and q = 4 mm closed meshes (different meshes:
/// each is refined along its own crack and at its own tip) give σ_nn within 2 % of the mouth
/// value at every sample and position (measured 0.16 %), and the model's ΔC of a 4 mm crack
/// within 1 % from either field (measured 0.05 %). At the mouth, on the free fillet, σ_nn is
/// tensile at every position (the drive fillet is the tension side).
#[test]
fn the_uncracked_field_on_the_crack_line_is_mesh_independent() {
    let r = runs();
    let (q4, q6) = (
        r.iter().find(|d| d.q == 0.004).unwrap(),
        r.iter().find(|d| d.q == 0.006).unwrap(),
    );
    let mut worst: f64 = 0.0;
    let mut worst_dc: f64 = 0.0;
    for i in 0..q4.closed.positions.len() {
        let mouth = q4.stress.normal(i, 0.0);
        assert!(mouth > 0.0, "position {i}: σ_nn at the mouth {mouth}");
        for &x in &q4.stress.distance_m {
            let dv = (q4.stress.normal(i, x) - q6.stress.normal(i, x)).abs() / mouth;
            worst = worst.max(dv);
        }
        let (e, b) = modulus_and_width();
        let from6 = field_crack_compliance(
            &CrackBody::HalfPlane,
            0.004,
            |x| q6.stress.normal(i, x),
            |x| q6.stress.shear(i, x),
            e,
            b,
        )
        .unwrap();
        let from4 = model(q4, i, &CrackBody::HalfPlane);
        worst_dc = worst_dc.max((from6.total() / from4.total() - 1.0).abs());
    }
    eprintln!(
        "σ_nn, q = 4 vs 6 mm meshes: worst {:.2} % of the mouth value; ΔC(4 mm) {:.2} %",
        100.0 * worst,
        100.0 * worst_dc
    );
    assert!(worst < 0.02, "{worst}");
    assert!(worst_dc < 0.01, "{worst_dc}");
}

/// FE k_cracked/k_closed against the weight-function model's C₀/(C₀ + ΔC) at all 17 positions
/// and the five depths, C₀ the closed model's compliance (each model against the same healthy
/// tooth). Body: the half-plane, fixed before the comparison: the crack line runs from the
/// mouth through the tooth root into the gear body (it never meets the opposite fillet) and
/// leaves the root circle 61.8 mm from the mouth (`chord_to_circle`), so a/W ≤ 0.1 along it.
///
/// Asserted: worst |FE/model − 1| < 15 % at every depth and < 6 % up to q = 4 mm; the model
/// strictly falling with depth at every position; its loss highest/lowest within ±25 % of 1; the
/// work-conjugate ΔC_FE/ΔC_model in [0.8, 1.6] everywhere and rising with depth from q = 1 mm
/// at every position.
///
/// Measured values and what they say: `docs/results/cracked_tooth.md`.
#[test]
fn cracked_fe_against_the_weight_function_crack_model() {
    let r = runs();
    let n = r[0].closed.positions.len();
    let mut last = vec![1.0; n];
    let mut last_work = vec![0.0; n];
    // per depth, for docs/results/cracked_tooth.md
    let (mut model_row, mut fe_model_row) = (Vec::new(), Vec::new());
    let (mut work_row, mut sec_row) = (Vec::new(), Vec::new());
    let (mut worst_row, mut tooth_row, mut body_row) = (Vec::new(), Vec::new(), Vec::new());
    let (mut spread_model, mut spread_fe) = (Vec::new(), Vec::new());
    let (mut short_work, mut deep_work, mut deep_strip) = (Vec::new(), Vec::new(), Vec::new());
    for d in r {
        assert!(d.q < d.to_centre_line_m, "q {}: beyond half the tooth", d.q);
        let strip_tooth = CrackBody::Strip {
            width_m: 2.0 * d.to_centre_line_m,
        };
        let strip_body = CrackBody::Strip {
            width_m: d.body_chord_m,
        };
        let (mut worst, mut ratio) = (0.0f64, Vec::new());
        let (mut sec, mut work) = (Vec::new(), Vec::new());
        let (mut worst_tooth, mut worst_body) = (0.0f64, 0.0f64);
        let mut strip_tooth_ratio = Vec::new();
        for i in 0..n {
            let (cr, cl) = (&d.cracked.positions[i], &d.closed.positions[i]);
            let c0 = cl.compliance_m_per_n;
            let dc_fe = cr.compliance_m_per_n - c0;
            let dc_work = cr.strip_compliance_m_per_n - cl.strip_compliance_m_per_n;
            let m = model(d, i, &CrackBody::HalfPlane);
            let r_fe = cl.k_n_per_m.recip() / cr.k_n_per_m.recip();
            let r_m = c0 / (c0 + m.total());
            let rt = c0 / (c0 + model(d, i, &strip_tooth).total());
            let rb = c0 / (c0 + model(d, i, &strip_body).total());
            strip_tooth_ratio.push(rt);
            worst = worst.max((r_fe / r_m - 1.0).abs());
            worst_tooth = worst_tooth.max((r_fe / rt - 1.0).abs());
            worst_body = worst_body.max((r_fe / rb - 1.0).abs());
            if i % 8 == 0 {
                eprintln!(
                    "q {:.1} mm, r {:.2} mm: k/k0 FE {r_fe:.4} model {r_m:.4} (strip W {:.1} mm {rt:.4}, W {:.1} mm {rb:.4}); ΔC FE/model section {:.3} work {:.3}; mode II {:.1} %",
                    d.q * 1e3,
                    cl.load_radius_m * 1e3,
                    2e3 * d.to_centre_line_m,
                    1e3 * d.body_chord_m,
                    dc_fe / m.total(),
                    dc_work / m.total(),
                    100.0 * m.sliding / m.total()
                );
            }
            assert!(r_m < last[i], "q {}, position {i}: not monotonic", d.q);
            last[i] = r_m;
            ratio.push((r_fe, r_m));
            sec.push(dc_fe / m.total());
            let w = dc_work / m.total();
            assert!(
                (0.8..1.6).contains(&w),
                "q {}, position {i}: ΔC ratio {w}",
                d.q
            );
            if d.q > 0.001 + 1e-12 {
                assert!(
                    w > last_work[i],
                    "q {}, position {i}: {w} !> {}",
                    d.q,
                    last_work[i]
                );
            }
            last_work[i] = w;
            work.push(w);
        }
        let loss = |v: f64| 1.0 - v;
        eprintln!(
            "q {:.1} mm: worst |FE/model − 1| {:.1} % (strip W = {:.1} mm: {:.1} %, W = {:.1} mm: {:.1} %); lowest/highest FE {:.3}/{:.3} model {:.3}/{:.3}; loss highest/lowest FE {:.2} model {:.2}; ΔC FE/model section {:.2}…{:.2}, work {:.2}…{:.2}",
            d.q * 1e3,
            100.0 * worst,
            2e3 * d.to_centre_line_m,
            100.0 * worst_tooth,
            1e3 * d.body_chord_m,
            100.0 * worst_body,
            ratio[0].0,
            ratio[n - 1].0,
            ratio[0].1,
            ratio[n - 1].1,
            loss(ratio[n - 1].0) / loss(ratio[0].0),
            loss(ratio[n - 1].1) / loss(ratio[0].1),
            sec.iter().cloned().fold(f64::MAX, f64::min),
            sec.iter().cloned().fold(f64::MIN, f64::max),
            work.iter().cloned().fold(f64::MAX, f64::min),
            work.iter().cloned().fold(f64::MIN, f64::max),
        );
        eprintln!(
            "q {:.1} mm: FE/model lowest {:.3} highest {:.3}",
            d.q * 1e3,
            ratio[0].0 / ratio[0].1,
            ratio[n - 1].0 / ratio[n - 1].1
        );
        assert!(worst < 0.15, "q {}: {:.1} %", d.q, 100.0 * worst);
        if d.q <= 0.004 + 1e-12 {
            assert!(worst < 0.06, "q {}: {:.1} %", d.q, 100.0 * worst);
        }
        let spread = loss(ratio[n - 1].1) / loss(ratio[0].1);
        assert!(
            (spread - 1.0).abs() < 0.25,
            "q {}: model loss spread {spread}",
            d.q
        );
        let (fe_lo, fe_hi) = (ratio[0].0, ratio[n - 1].0);
        let (m_lo, m_hi) = (ratio[0].1, ratio[n - 1].1);
        model_row.push(vec![m_lo, m_hi]);
        fe_model_row.push(vec![fe_lo / m_lo, fe_hi / m_hi]);
        let (w_lo, w_hi) = common::range(&work);
        work_row.push(vec![w_lo, w_hi]);
        let (s_lo, s_hi) = common::range(&sec);
        sec_row.push(vec![s_lo, s_hi]);
        worst_row.push(100.0 * worst);
        tooth_row.push(100.0 * worst_tooth);
        body_row.push(100.0 * worst_body);
        spread_model.push(spread);
        spread_fe.push(loss(fe_hi) / loss(fe_lo));
        if d.q <= 0.002 + 1e-12 {
            short_work.extend_from_slice(&work);
        }
        deep_work = work;
        deep_strip = strip_tooth_ratio;
    }
    let doc = "cracked_tooth";
    let keys = ["wf_q0_5", "wf_q1", "wf_q2", "wf_q4", "wf_q6"];
    common::row(doc, &keys, &model_row);
    let keys = [
        "wf_fe_model_q0_5",
        "wf_fe_model_q1",
        "wf_fe_model_q2",
        "wf_fe_model_q4",
        "wf_fe_model_q6",
    ];
    common::row(doc, &keys, &fe_model_row);
    let keys = [
        "wf_work_q0_5",
        "wf_work_q1",
        "wf_work_q2",
        "wf_work_q4",
        "wf_work_q6",
    ];
    common::row(doc, &keys, &work_row);
    let keys = [
        "wf_sec_q0_5",
        "wf_sec_q1",
        "wf_sec_q2",
        "wf_sec_q4",
        "wf_sec_q6",
    ];
    common::row(doc, &keys, &sec_row);
    gearfe_quoted::numbers(doc, "wf_worst_pct", &worst_row);
    gearfe_quoted::numbers(doc, "wf_worst_tooth_pct", &tooth_row);
    gearfe_quoted::numbers(doc, "wf_worst_body_pct", &body_row);
    let (first, deepest) = (&r[0], &r[r.len() - 1]);
    gearfe_quoted::number(doc, "wf_strip_tooth_mm", 2e3 * first.to_centre_line_m);
    gearfe_quoted::number(doc, "wf_strip_body_mm", 1e3 * first.body_chord_m);
    let reach = deepest.q / deepest.to_centre_line_m;
    gearfe_quoted::number(doc, "wf_deepest_to_centre_line", reach);
    let (lo, hi) = common::range(&spread_model);
    gearfe_quoted::number(doc, "wf_spread_model_lo", lo);
    gearfe_quoted::number(doc, "wf_spread_model_hi", hi);
    let (lo, hi) = common::range(&spread_fe);
    gearfe_quoted::number(doc, "wf_spread_fe_lo", lo);
    gearfe_quoted::number(doc, "wf_spread_fe_hi", hi);
    // how much less energy the FE releases than the model for the cracks up to 2 mm, in percent
    let (lo, hi) = common::range(&short_work);
    gearfe_quoted::number(doc, "wf_short_deficit_lo_pct", 100.0 * (1.0 - hi));
    gearfe_quoted::number(doc, "wf_short_deficit_hi_pct", 100.0 * (1.0 - lo));
    gearfe_quoted::number(doc, "wf_deep_excess", common::range(&deep_work).1);
    let (lo, hi) = common::range(&deep_strip);
    gearfe_quoted::number(doc, "wf_strip_tooth_q6_lo", lo);
    gearfe_quoted::number(doc, "wf_strip_tooth_q6_hi", hi);
}
