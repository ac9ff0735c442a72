#![allow(clippy::needless_range_loop)]
//! FE of the cracked stage-2 pinion (z = 17) against the cracked-tooth potential-energy model,
//! and the cracked mesh stiffness over one pinion revolution (issue 4, "healthy and cracked").
//!
//! Source: the crack of `[crack]` in `meshes/gears/rig_gears.toml` (straight root crack of depth q
//! at υ = 45° to the tooth centre line, mouth at the 30° tangent point of the drive fillet,
//! straight front across the face width: `crates/gear/src/geometry/crack.rs`); the cracked PEM of
//! `analytic::crack` (Tian 2004 §3.3, Chen & Shao 2011 §2.2: straight limiting line through the
//! crack tip, parallel to the centre line); the fracture-mechanics section flexibility of
//! `analytic::crack_lefm` (Tada–Paris–Irwin edge-crack factors, Dimarogonas' cracked-beam local
//! flexibility) on the PEM of the generated profile; linear elastic fracture mechanics for the
//! field at the tip (crack opening ∝ √r).
//! Goal: the crack faces separate (open at the mouth, closed at the tip, as √r near it); closing
//! the crack gives back the healthy model; the stiffness falls monotonically with depth and tends
//! to the healthy one as q → 0; FE against the cracked PEM and against the LEFM section model; the
//! mesh cycle with the cracked tooth.
//! Meshes: `z17_whole_2d_crack_q{0.5,1,2,4,6}.msh` (whole gear, tri6, default level, the nodes on
//! the crack faces duplicated by gmsh's Plugin(Crack)), `z17_whole_2d_crack_q4_coarse.msh`
//! (refine 2), the healthy `z17_whole_2d.msh` and `z18_whole_2d.msh`.
//! BCs: bore fixed; 1000 N normal to the drive flank of tooth 0 on a 0.2 mm strip at each of the 17
//! positions; plane strain, E = 200 GPa, ν = 0.3, b = 80 mm (`[fe]`). Tooth deflection: rigid
//! motion of the tooth section at the load (as the healthy runs). Tolerances: at each assert.

mod common;

use gearfe_fem::{assemble, factorize, solve, LoadCase, LoadKind, Model};
use gearfe_gear::analytic::crack::{
    compliances_with_crack_tip, cracked_tooth_compliances, RootCrack,
};
use gearfe_gear::analytic::crack_lefm::{crack_compliance, CrackedSection};
use gearfe_gear::analytic::pem::tooth_compliances;
use gearfe_gear::analytic::profile_pem::{tabulated_compliances, TabulatedTooth};
use gearfe_gear::analytic::tooth::{Modulus, SpurToothInput};
use gearfe_gear::fe::crack::{close_crack, crack_faces, opening};
use gearfe_gear::fe::cracked::{
    crack_meshes, cracked_stage, cracked_tooth, with_added_compliance, CrackedMeshStiffness,
};
use gearfe_gear::fe::mesh_tooth::{load_positions, tooth_of_mesh};
use gearfe_gear::fe::stage::{stage_stiffness, CurveStats, CycleCurve, StageStiffness};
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

/// The healthy stage (both whole gears) and every cracked depth with its mesh cycle, once.
fn runs() -> &'static (StageStiffness, Vec<CrackedMeshStiffness>) {
    static R: OnceLock<(StageStiffness, Vec<CrackedMeshStiffness>)> = OnceLock::new();
    R.get_or_init(|| {
        let p = pipeline();
        let s = stage_stiffness(p, &dir(), "stage2").unwrap();
        let c = cracked_stage(p, &dir(), "stage2", 1.0, &s.teeth).unwrap();
        (s, c)
    })
}

fn pem_input() -> SpurToothInput {
    SpurToothInput::of_gear_file(pipeline(), "stage2", 0, Modulus::PlaneStrain).unwrap()
}

/// The committed cracked meshes are what the geometry says: both faces of a straight crack of
/// the configured depth from the mouth on the drive fillet, the tip node shared.
#[test]
fn committed_cracked_meshes_hold_the_configured_crack() {
    let p = pipeline();
    let mut depths = Vec::new();
    for m in p.mesh.iter().filter(|m| m.crack_depth_m.is_some()) {
        let q = m.crack_depth_m.unwrap();
        let mesh = gearfe_msh::read(&dir().join(&m.msh)).unwrap();
        let f = crack_faces(&mesh).unwrap_or_else(|e| panic!("{}: {e}", m.msh));
        let (_, _, profile) = p.mesh_inputs(m).unwrap();
        let c = p.crack_of(m, &profile).unwrap().unwrap();
        let tip = c.tip(q);
        assert!(
            (f.length_m - q).abs() < 1e-9,
            "{}: length {}",
            m.msh,
            f.length_m
        );
        assert!(
            (f.tip[0] - tip[0]).hypot(f.tip[1] - tip[1]) < 1e-12,
            "{}",
            m.msh
        );
        assert_eq!(f.shared.len(), 1, "{}: only the tip is shared", m.msh);
        // every crack node on the straight line mouth → tip, twins at the same place
        let mut reach: f64 = 0.0;
        for &(a, b, d) in &f.pairs {
            let x = mesh.nodes[a];
            assert_eq!(x, mesh.nodes[b]);
            let (dx, dy) = (x[0] - c.mouth[0], x[1] - c.mouth[1]);
            let off = dx * c.direction[1] - dy * c.direction[0];
            assert!(
                off.abs() < 1e-9,
                "{}: node {} m off the crack line",
                m.msh,
                off
            );
            reach = reach.max(d);
        }
        // the mouth itself is duplicated (the plugin's open boundary)
        assert!((reach - q).abs() < 1e-9, "{}", m.msh);
        depths.push(q);
    }
    assert!(depths.len() >= 5, "{depths:?}");
}

/// Under each of the 17 load positions the crack opens: the faces separate at the mouth, never
/// interpenetrate (so the linear model without contact on the crack faces is valid for these
/// loads), close towards the tip and are closed at it, and near the tip the opening grows like
/// √r (LEFM). Tolerances: no interpenetration beyond 1e-6 of the mouth opening (round-off); the
/// pair nearest the tip (≈ 0.02 mm, the tip element size) below 15 % of the mouth opening; the
/// log-log slope of the opening over the inner quarter of the crack between 0.3 and 0.7
/// (exact 0.5 for a straight crack; tri6 without quarter-point elements resolve it only
/// approximately, and the crack is 45° to the load's principal stress, a mixed mode).
#[test]
fn crack_faces_open_at_the_mouth_and_close_at_the_tip() {
    let p = pipeline();
    let fe = p.fe.clone().unwrap();
    for name in ["z17_whole_2d_crack_q2.msh", "z17_whole_2d_crack_q6.msh"] {
        let m = p.mesh.iter().find(|m| m.msh == name).unwrap();
        let mesh = gearfe_msh::read(&dir().join(name)).unwrap();
        let faces = crack_faces(&mesh).unwrap();
        let (positions, _, _) = load_positions(p, m).unwrap();
        let mut model = Model::new(&mesh, fe.analysis, fe.material(), 0.08).unwrap();
        model.fix_group("bore", &[0, 1], None).unwrap();
        let cases: Vec<LoadCase> = positions
            .iter()
            .map(|pos| {
                let mut c = LoadCase::new(&model);
                let f = pos.direction.map(|d| d * fe.force_n);
                c.add(&model, &pos.group, LoadKind::Force(f)).unwrap();
                c
            })
            .collect();
        let sys = assemble(&model).unwrap();
        let factor = factorize(&model, &sys).unwrap();
        let us = solve(&sys, &factor, &cases);
        let (_, _, profile) = p.mesh_inputs(m).unwrap();
        let c = p.crack_of(m, &profile).unwrap().unwrap();
        let n = [-c.direction[1], c.direction[0]]; // normal to the crack line
        let q = m.crack_depth_m.unwrap();
        for (k, u) in us.iter().enumerate() {
            let op: Vec<(f64, f64)> = opening(&faces, &model, u)
                .into_iter()
                .map(|(d, v)| {
                    (
                        d,
                        (v[0] * n[0] + v[1] * n[1])
                            .abs()
                            .copysign(v[0] * n[0] + v[1] * n[1]),
                    )
                })
                .collect();
            // orientation of the faces: make the mouth opening positive, then check the rest
            let s = op[0].1.signum();
            let op: Vec<(f64, f64)> = op.iter().map(|&(d, w)| (d, s * w)).collect();
            let mouth = op[0].1;
            assert!(mouth > 0.0, "{name} position {k}: mouth opening {mouth}");
            let least = op.iter().map(|x| x.1).fold(f64::MAX, f64::min);
            assert!(
                least > -1e-6 * mouth,
                "{name} position {k}: faces interpenetrate ({least})"
            );
            let near_tip = op.last().unwrap();
            assert!(
                near_tip.1 < 0.15 * mouth,
                "{name} position {k}: {:.3e} m at {:.3} mm from the tip vs {mouth:.3e} at the mouth",
                near_tip.1,
                near_tip.0 * 1e3
            );
            // √r: least-squares slope of ln w against ln r over the inner quarter
            let inner: Vec<(f64, f64)> = op
                .iter()
                .filter(|x| x.0 < 0.25 * q && x.0 > 0.0)
                .map(|x| (x.0.ln(), x.1.ln()))
                .collect();
            let nn = inner.len() as f64;
            let (mx, my) = (
                inner.iter().map(|x| x.0).sum::<f64>() / nn,
                inner.iter().map(|x| x.1).sum::<f64>() / nn,
            );
            let slope = inner.iter().map(|x| (x.0 - mx) * (x.1 - my)).sum::<f64>()
                / inner.iter().map(|x| (x.0 - mx).powi(2)).sum::<f64>();
            if k % 8 == 0 {
                eprintln!(
                    "{name} position {k}: mouth opening {mouth:.3e} m per {} N, near-tip slope {slope:.3} ({} pairs)",
                    fe.force_n,
                    inner.len()
                );
            }
            assert!(
                slope > 0.3 && slope < 0.7,
                "{name} position {k}: opening ∝ r^{slope:.3} near the tip"
            );
        }
    }
}

/// Closing the crack (merging the twins back) is the healthy model on the same elements: the
/// active nodes drop by the number of pairs, and k equals the healthy mesh's within 2.5 % — the
/// difference is the section measure's mesh noise between two different meshes (1–2 %, the size
/// of the default-vs-fine difference of tooth_fe.rs), not the crack. The twin nodes are unused.
#[test]
fn closing_the_crack_gives_back_the_healthy_model() {
    let (s, cracked) = runs();
    for c in cracked {
        let t = &c.tooth;
        assert_eq!(
            t.cracked.nodes - t.closed.nodes,
            t.crack_node_pairs,
            "{}",
            t.mesh
        );
        let mut worst: f64 = 0.0;
        for (a, h) in t.closed.positions.iter().zip(&s.teeth[0].positions) {
            worst = worst.max((a.k_n_per_m / h.k_n_per_m - 1.0).abs());
        }
        eprintln!(
            "{}: closed vs healthy mesh, worst {:.2} %",
            t.mesh,
            100.0 * worst
        );
        assert!(worst < 0.025, "{}: {:.2} %", t.mesh, 100.0 * worst);
    }
    // the tooth of the cycle: no added compliance gives the healthy table exactly
    let h = &s.teeth[0];
    let same =
        with_added_compliance(h, &cracked[0].tooth.closed, &cracked[0].tooth.closed).unwrap();
    for (a, b) in same.positions.iter().zip(&h.positions) {
        assert_eq!(a.k_n_per_m, b.k_n_per_m);
    }
}

/// k_cracked / k_closed (same mesh) falls strictly with depth at every position and tends to 1 as
/// q → 0: the loss 1 − k/k_0 follows A·q^p between the two smallest depths with 1 < p < 2.5
/// (LEFM gives p = 2 for a crack in a uniform stress; the fillet's stress gradient lowers it),
/// so it vanishes with q; at 0.5 mm it is below 3 %.
#[test]
fn stiffness_falls_with_depth_and_tends_to_the_healthy_one() {
    let (_, cracked) = runs();
    let depths: Vec<f64> = cracked.iter().map(|c| c.tooth.crack_depth_m).collect();
    assert!(depths.windows(2).all(|w| w[1] > w[0]), "{depths:?}");
    let ratios: Vec<Vec<f64>> = cracked.iter().map(|c| c.tooth.stiffness_ratio()).collect();
    for i in 0..ratios[0].len() {
        let col: Vec<f64> = ratios.iter().map(|r| r[i]).collect();
        eprintln!(
            "position {i}: k/k_closed = {}",
            col.iter()
                .map(|v| format!("{v:.4}"))
                .collect::<Vec<_>>()
                .join(" ")
        );
        let mut last = 1.0;
        for (d, r) in depths.iter().zip(&col) {
            assert!(*r < last, "position {i}, q = {d}: {r} !< {last}");
            last = *r;
        }
        let (l0, l1) = (1.0 - col[0], 1.0 - col[1]);
        assert!(l0 < 0.03, "position {i}: loss {l0} at q = {}", depths[0]);
        let pw = (l1 / l0).ln() / (depths[1] / depths[0]).ln();
        assert!(pw > 1.0 && pw < 2.5, "position {i}: loss ∝ q^{pw:.2}");
    }
    // the tooth's loss per depth, the mean over the load positions, in percent
    let loss: Vec<f64> = ratios
        .iter()
        .map(|r| 100.0 * (1.0 - r.iter().sum::<f64>() / r.len() as f64))
        .collect();
    gearfe_quoted::numbers("fe_stiffness", "crack_tooth_loss_pct", &loss);
}

/// The crack's effect does not depend on the mesh: k_cracked/k_closed of q = 4 mm at refine 2
/// (0.2 mm along the crack, 0.04 mm at the tip) and refine 1 agree within 0.5 % (measured at
/// q = 3 mm: 0.1 % between refine 2, 1 and 0.5), while the absolute k of the two meshes differ by
/// up to 1–2 %: hence the cycle adds the crack's compliance to the healthy model (fe::cracked).
#[test]
fn crack_effect_is_mesh_independent() {
    let p = pipeline();
    let (s, cracked) = runs();
    let fine = cracked
        .iter()
        .find(|c| c.tooth.crack_depth_m == 0.004)
        .unwrap();
    let m = crack_meshes(p, "stage2", 0, 2.0);
    assert_eq!(m.len(), 1);
    let coarse = cracked_tooth(p, &dir(), m[0], &s.teeth[0]).unwrap();
    for (i, (a, b)) in coarse
        .stiffness_ratio()
        .iter()
        .zip(fine.tooth.stiffness_ratio())
        .enumerate()
    {
        eprintln!("position {i}: ratio coarse {a:.4} default {b:.4}");
        assert!((a / b - 1.0).abs() < 0.005, "position {i}");
    }
}

/// FE against the cracked PEM (same q and υ, each measured from its own model's root surface).
///
/// Measured values: `docs/results/cracked_tooth.md`.
///
/// Asserted:
/// - monotonic in depth at every position, FE and PEM;
/// - the ratio cracked/healthy of FE and PEM within 15 % up to q = 2 mm (the tip 26 % of the way
///   to the centre line). The healthy FE is stiffer than the healthy PEMs (tooth_fe.rs,
///   profile_pem_fe.rs), so issue 4's absolute 15 % cannot hold before that gap is closed; the
///   ratio is what the two models say about the crack. Beyond 2 mm they part, in a pattern that
///   is asserted: the FE loss is nearly the same at all positions (highest/lowest within ±25 %),
///   the PEM's grows towards the tip (more than 1.5× the lowest position's) and at the lowest
///   position the FE loses more than the PEM from q = 1 mm on. Why (the limiting line keeps the
///   healthy fillet foundation): `docs/results/cracked_tooth.md`, section 1. The
///   fracture-mechanics section flexibility (next test) does not close this either; the weight
///   function on the uncracked FE field does, to 6 mm (crack_weight_fe.rs).
/// - absolute FE/PEM of the cracked tooth within 60 %, a regression guard only (measured 29–34 %
///   up to 4 mm, the healthy gap; 55 % at 6 mm at the highest position, where the PEM's beam cut
///   to h + h_q in bending loses more than the FE tooth); printed;
///   also printed: the PEM with its limiting line through the FE crack's tip (the FE mouth is
///   0.33 mm further from the centre line than the PEM's root section), an even smaller loss.
#[test]
fn cracked_fe_against_the_cracked_potential_energy_model() {
    let (s, cracked) = runs();
    let input = pem_input();
    let p = pipeline();
    let upsilon = p.crack.unwrap().angle_deg.to_radians();
    let n = s.teeth[0].positions.len();
    let mut last_fe = vec![1.0; n];
    let mut last_pem = last_fe.clone();
    // per depth: FE and PEM k/k0 at the lowest and highest position, the worst ratio (%)
    let (mut fe_row, mut pem_row, mut worst_row) = (Vec::new(), Vec::new(), Vec::new());
    let mut foundation = Vec::new();
    for c in cracked {
        let t = &c.tooth;
        let q = t.crack_depth_m;
        let crack = RootCrack {
            depth_m: q,
            angle_rad: upsilon,
        };
        let tip_x = t.mouth_m[0] - q * upsilon.sin();
        let ratio_fe = t.stiffness_ratio();
        let mut ratio_pem = Vec::new();
        let mut worst_ratio: f64 = 0.0;
        let mut worst_abs: f64 = 0.0;
        for (i, pos) in t.cracked.positions.iter().enumerate() {
            let r = pos.load_radius_m;
            let h = tooth_compliances(&input, r).unwrap().total();
            let cp = cracked_tooth_compliances(&input, r, &crack)
                .unwrap()
                .total();
            let ct = compliances_with_crack_tip(&input, r, tip_x)
                .unwrap()
                .total();
            ratio_pem.push(h / cp);
            let healthy = tooth_compliances(&input, r).unwrap();
            foundation.push(healthy.fillet_foundation / healthy.total());
            worst_ratio = worst_ratio.max((ratio_fe[i] / ratio_pem[i] - 1.0).abs());
            if i % 8 == 0 {
                eprintln!(
                    "q {:.1} mm, r {:.2} mm: k/k0 FE {:.4} PEM {:.4} (tip-matched {:.4}); FE/PEM cracked {:.3}",
                    q * 1e3,
                    r * 1e3,
                    ratio_fe[i],
                    ratio_pem[i],
                    h / ct,
                    pos.k_n_per_m * cp
                );
            }
            assert!(
                ratio_fe[i] < last_fe[i] && ratio_pem[i] < last_pem[i],
                "q {q}, position {i}: not monotonic"
            );
            last_fe[i] = ratio_fe[i];
            last_pem[i] = ratio_pem[i];
            let abs = pos.k_n_per_m * cp - 1.0;
            worst_abs = worst_abs.max(abs.abs());
            assert!(abs.abs() < 0.60, "q {q}, position {i}: FE/PEM − 1 = {abs}");
        }
        let loss = |v: &[f64], i: usize| 1.0 - v[i];
        let (fe_spread, pem_spread) = (
            loss(&ratio_fe, n - 1) / loss(&ratio_fe, 0),
            loss(&ratio_pem, n - 1) / loss(&ratio_pem, 0),
        );
        eprintln!(
            "q {:.1} mm: worst |ratio FE / ratio PEM − 1| = {:.1} %, |FE/PEM − 1| = {:.1} %; loss highest/lowest position FE {fe_spread:.2}, PEM {pem_spread:.2}, last position FE {:.4} PEM {:.4}",
            q * 1e3,
            100.0 * worst_ratio,
            100.0 * worst_abs,
            ratio_fe[n - 1],
            ratio_pem[n - 1]
        );
        if q <= 0.002 + 1e-12 {
            assert!(worst_ratio < 0.15, "q {q}: {:.1} %", 100.0 * worst_ratio);
        }
        assert!(
            (fe_spread - 1.0).abs() < 0.25,
            "q {q}: FE loss spread {fe_spread}"
        );
        assert!(pem_spread > 1.5, "q {q}: PEM loss spread {pem_spread}");
        if q >= 0.001 - 1e-12 {
            assert!(
                ratio_fe[0] < ratio_pem[0],
                "q {q}: FE loses less than the PEM at the root"
            );
        }
        fe_row.push(vec![ratio_fe[0], ratio_fe[n - 1]]);
        pem_row.push(vec![ratio_pem[0], ratio_pem[n - 1]]);
        worst_row.push(100.0 * worst_ratio);
    }
    let doc = "cracked_tooth";
    let pos = &cracked[0].tooth.cracked.positions;
    let radii = [pos[0].load_radius_m, pos[n - 1].load_radius_m];
    gearfe_quoted::numbers(doc, "r_lowest_highest_mm", &radii.map(|r| 1e3 * r));
    let fe_keys = ["fe_q0_5", "fe_q1", "fe_q2", "fe_q4", "fe_q6"];
    common::row(doc, &fe_keys, &fe_row);
    let pem_keys = ["pem_q0_5", "pem_q1", "pem_q2", "pem_q4", "pem_q6"];
    common::row(doc, &pem_keys, &pem_row);
    gearfe_quoted::numbers(doc, "pem_worst_pct", &worst_row);
    let (lo, hi) = common::range(&foundation);
    gearfe_quoted::number(doc, "pem_foundation_lo_pct", 100.0 * lo);
    gearfe_quoted::number(doc, "pem_foundation_hi_pct", 100.0 * hi);
}

/// FE against the fracture-mechanics crack model (`analytic::crack_lefm`): the healthy PEM on
/// the generated profile (`analytic::profile_pem`, the tooth on its Sainsot foundation) plus the
/// local flexibility of the cracked section, ΔC = (2b/E')∫(K_I² + K_II²)/F² da with the
/// Tada–Paris–Irwin edge-crack factors (Dimarogonas' cracked-beam flexibility). Idealisation,
/// fixed before the comparison: the crack projected onto the section normal to the centre line
/// through the FE crack's mouth (a = q sin υ, W = 2 x_mouth = 10.80 mm, y_s = y_mouth = 38.97 mm:
/// the chord through the 30° tangent points, ISO 6336-3's critical section s_Fn; the mouth is
/// geometry of the generated fillet, not an FE result). a/W = 0.033 … 0.393.
///
/// Asserted: within 15 % up to 2 mm; the model's ratio strictly falling with depth at every
/// position; and the gap's pattern: ΔC_FE/ΔC_model > 1 everywhere, falling with depth at every
/// position and lower at the highest position than at the lowest, the model's loss
/// highest/lowest > 1.5 (the FE's is within ±25 % of 1, previous test).
///
/// Measured values and what they say: `docs/results/cracked_tooth.md`.
#[test]
fn cracked_fe_against_the_fracture_mechanics_crack_model() {
    let (_, cracked) = runs();
    let p = pipeline();
    let input = pem_input();
    let e_prime = input.youngs_pa / (1.0 - input.poisson * input.poisson);
    let upsilon = p.crack.unwrap().angle_deg.to_radians();
    let meshes = crack_meshes(p, "stage2", 0, 1.0);
    assert_eq!(meshes.len(), cracked.len());
    let n = cracked[0].tooth.cracked.positions.len();
    let mut last = vec![1.0; n];
    let mut last_excess = vec![f64::INFINITY; n];
    // per depth: the model's k/k0 and ΔC_FE/ΔC_model at the lowest and highest position, the
    // worst ratio (%), mode II's share at the lowest position, the model's loss spread
    let (mut model_row, mut dc_row, mut worst_row) = (Vec::new(), Vec::new(), Vec::new());
    let (mut mode2, mut spreads, mut foundation) = (Vec::new(), Vec::new(), Vec::new());
    for (c, m) in cracked.iter().zip(meshes) {
        let t = &c.tooth;
        let q = t.crack_depth_m;
        assert_eq!(m.crack_depth_m, Some(q));
        assert!(q < t.depth_to_centre_line_m, "q {q}: beyond half the tooth");
        let (positions, _, _) = load_positions(p, m).unwrap();
        let (_, _, profile) = p.mesh_inputs(m).unwrap();
        let tooth = TabulatedTooth::from_profile(&profile);
        let section = CrackedSection::from_inclined_crack(t.mouth_m, q, upsilon).unwrap();
        let ratio_fe = t.stiffness_ratio();
        let (mut ratio, mut excess) = (Vec::new(), Vec::new());
        let mut worst: f64 = 0.0;
        for (i, lp) in positions.iter().enumerate() {
            let load = lp.pem_load();
            let healthy = tabulated_compliances(&input, &tooth, &load, None).unwrap();
            foundation.push(healthy.fillet_foundation / healthy.total());
            let healthy = healthy.total();
            let dc = crack_compliance(&section, &load, e_prime, input.face_width_m).unwrap();
            if i == 0 {
                mode2.push(dc.sliding / dc.total());
            }
            let r = healthy / (healthy + dc.total());
            let dc_fe =
                1.0 / t.cracked.positions[i].k_n_per_m - 1.0 / t.closed.positions[i].k_n_per_m;
            if i % 8 == 0 {
                eprintln!(
                    "q {:.1} mm (a/W {:.3}), r {:.2} mm: k/k0 FE {:.4} model {r:.4}; ΔC FE/model {:.3}, mode II {:.1} %",
                    q * 1e3,
                    section.relative_depth(),
                    lp.radius_m * 1e3,
                    ratio_fe[i],
                    dc_fe / dc.total(),
                    100.0 * dc.sliding / dc.total()
                );
            }
            assert!(r < last[i], "q {q}, position {i}: {r} !< {}", last[i]);
            last[i] = r;
            let e = dc_fe / dc.total();
            assert!(e > 1.0, "q {q}, position {i}: the FE adds less ({e})");
            assert!(
                e < last_excess[i],
                "q {q}, position {i}: ΔC_FE/ΔC_model {e} grew with depth"
            );
            last_excess[i] = e;
            worst = worst.max((ratio_fe[i] / r - 1.0).abs());
            ratio.push(r);
            excess.push(e);
        }
        let spread = (1.0 - ratio[n - 1]) / (1.0 - ratio[0]);
        eprintln!(
            "q {:.1} mm: worst |ratio FE / ratio model − 1| = {:.1} %, model loss highest/lowest {spread:.2}",
            q * 1e3,
            100.0 * worst
        );
        if q <= 0.002 + 1e-12 {
            assert!(worst < 0.15, "q {q}: {:.1} %", 100.0 * worst);
        }
        assert!(spread > 1.5, "q {q}: model loss spread {spread}");
        assert!(excess[n - 1] < excess[0], "q {q}: {excess:?}");
        model_row.push(vec![ratio[0], ratio[n - 1]]);
        dc_row.push(vec![excess[0], excess[n - 1]]);
        worst_row.push(100.0 * worst);
        spreads.push(spread);
    }
    let doc = "cracked_tooth";
    let keys = ["lefm_q0_5", "lefm_q1", "lefm_q2", "lefm_q4", "lefm_q6"];
    common::row(doc, &keys, &model_row);
    let keys = [
        "lefm_dc_q0_5",
        "lefm_dc_q1",
        "lefm_dc_q2",
        "lefm_dc_q4",
        "lefm_dc_q6",
    ];
    common::row(doc, &keys, &dc_row);
    gearfe_quoted::numbers(doc, "lefm_worst_pct", &worst_row);
    let to_centre = cracked[0].tooth.depth_to_centre_line_m;
    gearfe_quoted::number(doc, "depth_to_centre_line_mm", 1e3 * to_centre);
    let (lo, hi) = common::range(&mode2);
    gearfe_quoted::number(doc, "lefm_mode2_lo_pct", 100.0 * lo);
    gearfe_quoted::number(doc, "lefm_mode2_hi_pct", 100.0 * hi);
    let (lo, hi) = common::range(&spreads);
    gearfe_quoted::number(doc, "lefm_spread_lo", lo);
    gearfe_quoted::number(doc, "lefm_spread_hi", hi);
    let (lo, hi) = common::range(&foundation);
    gearfe_quoted::number(doc, "profile_foundation_lo_pct", 100.0 * lo);
    gearfe_quoted::number(doc, "profile_foundation_hi_pct", 100.0 * hi);
}

/// The mesh stiffness with one cracked pinion tooth: on exactly the healthy curve's angles;
/// identical to it while the cracked tooth is out of contact and lower while it is in (over
/// ε_α pitches of the revolution, ±2 samples); the mean falls with depth; the added run time is
/// small (all depths in parallel).
#[test]
fn cracked_mesh_stiffness_over_one_revolution() {
    let (s, cracked) = runs();
    let steps = pipeline().fe.clone().unwrap().steps_per_pitch;
    let CurveStats {
        mean_n_per_m: mean_h,
        ..
    } = s.stats(CycleCurve::IndependentPairs);
    let mut last = mean_h;
    let mut loss = Vec::new();
    for c in cracked {
        assert_eq!(c.cycle.len(), s.cycle.len());
        let mut lower = 0;
        for (a, h) in c.cycle.iter().zip(&s.cycle) {
            assert_eq!(a.pinion_angle_deg, h.pinion_angle_deg);
            assert_eq!(a.pairs_in_contact, h.pairs_in_contact);
            if a.k_n_per_m == h.k_n_per_m {
                continue;
            }
            assert!(a.k_n_per_m < h.k_n_per_m);
            lower += 1;
        }
        let expect = s.contact_ratio * steps as f64;
        let mean = c.mean();
        eprintln!(
            "q {:.1} mm: mean {mean:.4e} N/m ({:+.2} % vs healthy), min {:.4e}, {lower} samples lowered (ε_α·steps = {expect:.1}), {:.2} s",
            c.tooth.crack_depth_m * 1e3,
            100.0 * (mean / mean_h - 1.0),
            c.cycle.iter().map(|x| x.k_n_per_m).fold(f64::MAX, f64::min),
            c.elapsed_s
        );
        assert!((lower as f64 - expect).abs() <= 2.0, "{lower} vs {expect}");
        assert!(mean < last);
        last = mean;
        loss.push(100.0 * (1.0 - mean / mean_h));
    }
    gearfe_quoted::numbers("fe_stiffness", "crack_mesh_loss_pct", &loss);
}

/// The tooth the cycle uses is the healthy tooth plus the compliance the crack adds on its own
/// mesh: at each position 1/k_applied − 1/k_healthy = 1/k_cracked − 1/k_closed (to round-off).
#[test]
fn the_cycle_tooth_carries_the_added_compliance() {
    let (s, cracked) = runs();
    for c in cracked {
        let t = &c.tooth;
        for i in 0..t.applied.positions.len() {
            let lhs =
                1.0 / t.applied.positions[i].k_n_per_m - 1.0 / s.teeth[0].positions[i].k_n_per_m;
            let rhs =
                1.0 / t.cracked.positions[i].k_n_per_m - 1.0 / t.closed.positions[i].k_n_per_m;
            assert!(
                (lhs - rhs).abs() < 1e-9 * rhs.abs(),
                "{}: position {i}",
                t.mesh
            );
        }
    }
    // and a cracked mesh read directly is the cracked table
    let p = pipeline();
    let m = crack_meshes(p, "stage2", 0, 1.0)[0];
    let mesh = gearfe_msh::read(&dir().join(&m.msh)).unwrap();
    let direct = tooth_of_mesh(p, m, &mesh).unwrap();
    assert_eq!(
        direct.positions[0].k_n_per_m,
        cracked[0].tooth.cracked.positions[0].k_n_per_m
    );
    let faces = crack_faces(&mesh).unwrap();
    let closed = tooth_of_mesh(p, m, &close_crack(&mesh, &faces)).unwrap();
    assert_eq!(
        closed.positions[0].k_n_per_m,
        cracked[0].tooth.closed.positions[0].k_n_per_m
    );
}

/// The cracked meshes share one source whose header lists every depth: a changed depth in
/// rig_gears.toml changes the source, so the freshness check sees the committed mesh as stale
/// (the depth is a gmsh parameter, not geometry in the file) and `gearfe run` will not use it.
#[test]
fn a_changed_crack_depth_makes_the_mesh_stale() {
    use gearfe_gear::geometry::freshness::{mesh_state, MeshState};
    let mut p = pipeline().clone();
    let i = p
        .mesh
        .iter()
        .position(|m| m.crack_depth_m == Some(0.002))
        .unwrap();
    assert_eq!(
        mesh_state(&p, &dir(), &p.mesh[i]).unwrap(),
        MeshState::Fresh
    );
    p.mesh[i].crack_depth_m = Some(0.0025);
    assert_eq!(
        mesh_state(&p, &dir(), &p.mesh[i]).unwrap(),
        MeshState::Stale
    );
    // and a crack needs the [crack] table
    p.crack = None;
    let e = p.geo(&p.mesh[i]).unwrap_err().to_string();
    assert!(e.contains("[crack]"), "{e}");
}

/// The fine level has no cracked meshes committed: a run at it takes the default level's
/// cracks (the nearest level), the coarse level its own q = 4 mm mesh, the default level its
/// five. No cracked mesh for the wheel at any level.
#[test]
fn a_level_without_cracks_takes_the_nearest_level_s() {
    use gearfe_gear::fe::cracked::crack_meshes_for_level;
    let p = pipeline();
    let depths = |refine: f64| -> Vec<(f64, f64)> {
        crack_meshes_for_level(p, "stage2", 0, refine)
            .iter()
            .map(|m| (m.crack_depth_m.unwrap(), m.refine))
            .collect()
    };
    let default: Vec<(f64, f64)> = [0.0005, 0.001, 0.002, 0.004, 0.006]
        .iter()
        .map(|&q| (q, 1.0))
        .collect();
    assert_eq!(depths(1.0), default);
    assert_eq!(depths(0.5), default);
    assert_eq!(depths(2.0), [(0.004, 2.0)]);
    assert!(crack_meshes_for_level(p, "stage2", 1, 0.5).is_empty());
}
