#![allow(clippy::needless_range_loop)]
//! The helical stage-1 pinion (z = 34, β = 12°) as a 3-D tet10 sector with its inclined contact
//! line (`meshes/gears/z34_sector3_3d_coarse.msh`: 3 teeth, bore fixed, cuts and faces free, 4 slices of
//! one strip step each, 13.8 mm of the 100 mm face; `gearfe_gear::fe::helical3d`), against the
//! slice model on the same sector (`z34_sector3_2d.msh`, the transverse section, tri6).

use gearfe_fem::Analysis;
use gearfe_gear::fe::helical3d::{helical_tooth_3d, HelicalTooth3d, LineLoad};
use gearfe_gear::fe::mesh_tooth::load_positions;
use gearfe_gear::fe::tooth::{tooth_stiffness, SectionSpec};
use gearfe_gear::geometry::config::GearFile;
use std::path::PathBuf;
use std::sync::OnceLock;

fn dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../meshes/gears")
}

fn pipeline() -> GearFile {
    GearFile::load(&dir().join("rig_gears.toml")).unwrap()
}

const MSH: &str = "z34_sector3_3d_coarse.msh";

/// Source: the geometry of helical gears (ISO 21771 §4: the contact line lies in the plane of
/// action; every transverse section is the front section turned by z tan β / r). Goal: the
/// strips the generator embeds and the FE loads at one instant are the contact line: the contact
/// points of its slices, turned to their sections, lie on one transverse line of action (the
/// same line in every section), one strip step Δl apart along it, and the slices are
/// Δl / tan β_b thick. A wrong sign of the step would put them 2Δl apart; a wrong slice width
/// would break the equal steps. Tolerance 1e-9 m (the profile is exact to ~1e-12 m).
#[test]
fn helical_strips_of_one_instant_lie_on_the_line_of_action() {
    let p = pipeline();
    let m = p.mesh.iter().find(|m| m.msh == MSH).unwrap();
    let sl = p.helical_slicing(m).unwrap();
    let (pair, strips, profile) = p.mesh_inputs(m).unwrap();
    let g = &pair.gears[0];
    assert_eq!(sl.strips, 16);
    assert_eq!(sl.slices, 4);
    let tan_bb = g.base_helix_angle.tan();
    assert!((sl.slice_width_m * tan_bb - sl.strip_step_m).abs() < 1e-15);
    let dth = g.spec.helix_angle.tan() / g.reference_radius;
    let mut full = 0;
    for i in 0..sl.instants() {
        let line = sl.line(i);
        assert!(!line.is_empty());
        full += (line.len() == sl.slices) as usize;
        let pts: Vec<[f64; 2]> = line
            .iter()
            .map(|&(j, k)| {
                let q = profile.flank_point_at_roll(strips[0][k].roll);
                let (s, c) = (dth * sl.slice_mid_m(j)).sin_cos();
                [c * q[0] - s * q[1], s * q[0] + c * q[1]]
            })
            .collect();
        for w in pts.windows(2) {
            let d = ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt();
            assert!((d - sl.strip_step_m).abs() < 1e-9, "instant {i}: {d}");
        }
        if pts.len() > 2 {
            let (a, b) = (pts[0], pts[pts.len() - 1]);
            let l = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt();
            for q in &pts {
                let off = ((b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0])) / l;
                assert!(off.abs() < 1e-9, "instant {i}: {off} m off the line");
            }
            // the line of action is tangent to the base circle
            let dist = (a[0] * (b[1] - a[1]) - a[1] * (b[0] - a[0])).abs() / l;
            assert!((dist - g.base_radius).abs() < 1e-9, "{dist}");
        }
    }
    assert_eq!(sl.instants(), 19);
    assert_eq!(full, 13);
}

struct Slice2d {
    rolls: Vec<f64>,
    strain: Vec<f64>,
    stress: Vec<f64>,
}

impl Slice2d {
    fn at(&self, k: &[f64], x: f64) -> f64 {
        let r = &self.rolls;
        let i = r.partition_point(|v| *v <= x).clamp(1, r.len() - 1) - 1;
        let f = (x - r[i]) / (r[i + 1] - r[i]);
        k[i] * (1.0 - f) + k[i + 1] * f
    }
}

/// The 2-D transverse section of the same sector, transverse k per unit width (N/m per m).
fn slice_model(p: &GearFile) -> Slice2d {
    let fe = p.fe.clone().unwrap();
    let st = p.stage("stage1").unwrap();
    let spec = SectionSpec {
        band_m: fe.section_band_m,
        exclusion_m: st.section_exclusion_m.unwrap(),
    };
    let m = p
        .mesh
        .iter()
        .find(|m| m.msh == "z34_sector3_2d.msh")
        .unwrap();
    let mesh = gearfe_msh::read(&dir().join(&m.msh)).unwrap();
    let (pos, frame, _) = load_positions(p, m).unwrap();
    let run = |a: Analysis| {
        tooth_stiffness(
            &mesh,
            a,
            fe.material(),
            1.0,
            "bore",
            &pos,
            &frame,
            &spec,
            fe.force_n,
        )
        .unwrap()
    };
    let (pe, ps) = (run(Analysis::PlaneStrain), run(Analysis::PlaneStress));
    Slice2d {
        rolls: pe.positions.iter().map(|q| q.roll_angle_deg).collect(),
        strain: pe.positions.iter().map(|q| q.k_n_per_m).collect(),
        stress: ps.positions.iter().map(|q| q.k_n_per_m).collect(),
    }
}

fn three_d_on(p: &GearFile, msh: &str, load: LineLoad, half: bool) -> HelicalTooth3d {
    let m = p.mesh.iter().find(|m| m.msh == msh).unwrap();
    let mesh = gearfe_msh::read(&dir().join(msh)).unwrap();
    helical_tooth_3d(p, m, &mesh, load, half).unwrap_or_else(|e| panic!("{e}"))
}

/// The committed 3-D sector under `load` on whole strips, solved once per test binary for
/// both directions (three tests read each).
fn three_d(p: &GearFile, load: LineLoad) -> &'static HelicalTooth3d {
    static NORMAL: OnceLock<HelicalTooth3d> = OnceLock::new();
    static TRANSVERSE: OnceLock<HelicalTooth3d> = OnceLock::new();
    let cell = match load {
        LineLoad::FlankNormal => &NORMAL,
        LineLoad::Transverse => &TRANSVERSE,
    };
    cell.get_or_init(|| three_d_on(p, MSH, load, false))
}

/// Issue 4: the measure leaves out the local indentation under the strip, so halving the
/// strips' width (their middle halves, `half_load_k_s{j}`, on the same mesh) changes k by
/// less than 1 % on every instant (as the 2-D teeth, `tooth_fe.rs`, `helical_fe.rs`).
/// Measured: ≤ 0.003 %.
#[test]
fn helical_3d_half_strips_change_k_by_less_than_one_percent() {
    let p = pipeline();
    let (a, b) = (
        three_d(&p, LineLoad::FlankNormal),
        three_d_on(&p, MSH, LineLoad::FlankNormal, true),
    );
    for (x, y) in a.lines.iter().zip(&b.lines) {
        let d = y.k_n_per_m / x.k_n_per_m - 1.0;
        eprintln!("instant {:2}: half strips {:+.3} %", x.instant, 100.0 * d);
        assert!(d.abs() < 0.01, "instant {}: {d}", x.instant);
    }
}

/// Mesh convergence of the helical 3-D tooth: the committed coarse level (refine 2) against
/// refine 1 (`z34_sector3_3d.msh`, 7.7 MB, not committed: made with gmsh here if missing), on
/// every instant and both load directions, within 3 % (the 2-D stage-1 teeth's coarse-level
/// criterion, `helical_fe.rs`). Measured: −0.74 … +0.97 % (232,659 DOF, factorization 18 s;
/// the largest at the one-slice lines). Ignored: needs gmsh and a 230k-DOF factorization
/// (≈ 1 min in all).
#[test]
#[ignore = "needs gmsh for z34_sector3_3d.msh (not committed) and a 230k-DOF solve"]
fn helical_3d_coarse_against_default_level() {
    let p = pipeline();
    let m = p
        .mesh
        .iter()
        .find(|m| m.msh == "z34_sector3_3d.msh")
        .unwrap();
    gearfe_gear::geometry::freshness::ensure_mesh(&p, &dir(), m, "gmsh").unwrap();
    for load in [LineLoad::Transverse, LineLoad::FlankNormal] {
        let c = three_d(&p, load);
        let d = three_d_on(&p, &m.msh, load, false);
        eprintln!(
            "{load:?}: default level {} DOF, factorization {:.1} s",
            d.dofs, d.factor_s
        );
        for (x, y) in c.lines.iter().zip(&d.lines) {
            let e = x.k_n_per_m / y.k_n_per_m - 1.0;
            eprintln!(
                "{load:?} instant {:2} ({} slices): default {:.4e} N/m, coarse {:+.2} %",
                y.instant,
                y.strips.len(),
                y.k_n_per_m,
                100.0 * e
            );
            assert!(e.abs() < 0.03, "{load:?} instant {}: {e}", y.instant);
        }
    }
}

/// Source: the slice model (eqs 27–28 as `fe::mesh_cycle` builds them: independent transverse
/// slices in plane strain) integrated along the same inclined line, with plane stress and full
/// coupling as bounds. The 3-D tooth carries a uniform load F along the line (F/n on each of its
/// n slice strips), δ = the mean of the slices' deflections. Independent slices give
/// δ = mean(F/n / (k′_j dz)), i.e. k = n² dz / Σ 1/k′_j, k′_j per unit width at the slice's strip.
///
/// Load along the transverse part of the flank normal (the slice model's direction; it has no
/// axial degree of freedom). Expected direction and size of the difference, two effects: (1)
/// the free faces of the slab let the section expand across the face (ε_zz ≠ 0): softer than
/// plane strain, stiffer than plane stress (the spur 3-D slab of 1.8 tooth heights: 0.3–3.7 %
/// below plane strain, `helical_fe.rs`); (2) coupling across the face: on a line that loads
/// every slice the stiffer slices take load from the softer ones, moving k from the harmonic
/// towards the arithmetic sum Σ k′_j dz (equal deflection; here within 0.2 % of each other: the
/// line spans 4 strips only); on a line that crosses part of the face, the unloaded slices
/// beside it carry load too (plate action), which the slice model leaves out: there the 3-D
/// tooth is the stiffer, the more so the shorter the line. Bounds, not fitted: every line ≥ the
/// plane-stress slice model along it (−1 % slack for the coarse tet10 mesh and the
/// interpolation between the 2-D positions); a line loading every slice ≤ the plane-strain
/// Σ k′_j dz (+1 %); a line entering or leaving the face is stiffer than the slice model, and
/// 3-D/slice grows as fewer slices are loaded.
/// Measured (the full lines' mean ratio, the partial lines' range):
/// `docs/results/fe_stiffness.md`; the test prints every line.
#[test]
fn helical_3d_tooth_against_the_slice_model_along_the_line() {
    let p = pipeline();
    let s2 = slice_model(&p);
    let t0 = std::time::Instant::now();
    let t = three_d(&p, LineLoad::Transverse);
    let sl = t.slicing;
    eprintln!(
        "3-D helical sector: {} DOF, assembly {:.1} s, factorization {:.1} s, {} solves {:.1} s, whole {:.1} s",
        t.dofs,
        t.assemble_s,
        t.factor_s,
        t.lines.len(),
        t.solve_s,
        t0.elapsed().as_secs_f64()
    );
    assert_eq!(t.lines.len(), 19);
    let dz = sl.slice_width_m;
    let mut ratio = Vec::new();
    for l in &t.lines {
        let n = l.strips.len() as f64;
        let at = |k: &[f64]| -> Vec<f64> {
            l.strips
                .iter()
                .map(|s| s2.at(k, s.roll_angle_deg))
                .collect()
        };
        let (pe, ps) = (at(&s2.strain), at(&s2.stress));
        let k_pe = n * n * dz / pe.iter().map(|k| 1.0 / k).sum::<f64>();
        let k_ps = n * n * dz / ps.iter().map(|k| 1.0 / k).sum::<f64>();
        let k_up = dz * pe.iter().sum::<f64>();
        let r = l.k_n_per_m / k_pe;
        eprintln!(
            "instant {:2}: strips {:?}, 3-D k {:.4e} N/m; slice model {:.4e}: 3-D/slice {:.3}; plane stress {:.4e} ({:.3}), coupled {:.4e} ({:.3})",
            l.instant,
            l.strips.iter().map(|s| s.strip).collect::<Vec<_>>(),
            l.k_n_per_m,
            k_pe,
            r,
            k_ps,
            l.k_n_per_m / k_ps,
            k_up,
            l.k_n_per_m / k_up
        );
        assert!(l.k_n_per_m > 0.99 * k_ps, "instant {}", l.instant);
        if l.strips.len() == sl.slices {
            assert!(l.k_n_per_m < 1.01 * k_up, "instant {}", l.instant);
        } else {
            assert!(r > 1.0, "instant {}: a partial line", l.instant);
        }
        ratio.push(r);
    }
    // entering (instants 0, 1, 2: 1, 2, 3 slices) and leaving (18, 17, 16): fewer slices, stiffer
    for w in [[0, 1, 2, 3], [18, 17, 16, 15]] {
        assert!(
            w.windows(2).all(|p| ratio[p[0]] > ratio[p[1]]),
            "{:?}",
            w.map(|i| ratio[i])
        );
    }
    let (full, partial): (Vec<_>, Vec<_>) = t
        .lines
        .iter()
        .zip(&ratio)
        .partition(|(l, _)| l.strips.len() == sl.slices);
    let full: Vec<f64> = full.iter().map(|(_, r)| **r).collect();
    let partial: Vec<f64> = partial.iter().map(|(_, r)| **r).collect();
    let doc = "fe_stiffness";
    let mean_full = full.iter().sum::<f64>() / full.len() as f64;
    gearfe_quoted::number(doc, "helical3d_full_line", mean_full);
    let lo = partial.iter().copied().fold(f64::MAX, f64::min);
    let hi = partial.iter().copied().fold(f64::MIN, f64::max);
    gearfe_quoted::number(doc, "helical3d_partial_lo", lo);
    gearfe_quoted::number(doc, "helical3d_partial_hi", hi);
}

/// The real tooth load, normal to the helical flank (β_b = 11.27° off the transverse plane),
/// against the same 3-D model loaded transversely. Without an axial compliance the normal
/// stiffness would be k_t / cos² β_b (F_t = F_n cos β_b, δ_n = δ_t cos β_b); the axial part
/// F_n sin β_b adds the slab's axial compliance (the thin disc bends out of its plane about the
/// fixed bore, ∝ 1/thickness³: a property of this 13.8 mm sample, not of the 100 mm gear) and
/// the coupling of the axial and transverse deflections. No bound is asserted on its size (no
/// independent model of it here); reported, and checked to be a stiffness (finite, > 0) on
/// every line. Measured: k_n = 0.916–0.928 × k_t / cos² β_b on the full lines, 0.88–0.98 on the
/// partial ones.
#[test]
fn helical_3d_tooth_under_the_flank_normal_load() {
    let p = pipeline();
    let (n, t) = (
        three_d(&p, LineLoad::FlankNormal),
        three_d(&p, LineLoad::Transverse),
    );
    let cos2 = n.slicing.base_helix_angle_rad.cos().powi(2);
    for (a, b) in n.lines.iter().zip(&t.lines) {
        assert!(a.k_n_per_m.is_finite() && a.k_n_per_m > 0.0);
        eprintln!(
            "instant {:2} ({} slices): normal k {:.4e} N/m, transverse {:.4e}: normal / (transverse / cos² β_b) = {:.3}",
            a.instant,
            a.strips.len(),
            a.k_n_per_m,
            b.k_n_per_m,
            a.k_n_per_m * cos2 / b.k_n_per_m
        );
    }
}
