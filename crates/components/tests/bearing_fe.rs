//! The 2-D FE bearings with real unilateral contact against the two analytical models of the
//! same bearing at the same loads: Palmgren / Harris (`bearing::distribution`) and ISO/TS 16281
//! with straight rollers (`bearing::iso16281`; the FE rollers are straight too).
//!
//! Meshes `meshes/bearings/{NAME}_{on,straddle}.msh` (tri6, plane strain, thickness = the
//! effective roller length; roller on / straddling the operating load's line; graded from every
//! contact, h_c ≈ a/2 at the operating load). Tapered bearings: the section normal to the
//! rollers at the mean diameter (Tredgold radii r/cos α), forces and displacements mapped by
//! cos α (`bearing::geo`).
//! Compared, per bearing and phase, along the operating direction: the tangent e·K·e at the
//! operating reaction and at every load of the table, and the secant. Goal 25 % (the issue's):
//! the models differ in kind — the FE has elastic rings and the 2-D (logarithmic) contact
//! compliance of Hertz's line contact, Palmgren and ISO are empirical 3-D laws (δ ∝ Q^0.9),
//! so their ratio drifts slowly with load. Measured: `docs/results/bearing_fe.md`. The cylindrical bearings run in
//! the suite on their committed meshes; the tapered ones where gmsh is on PATH, for theirs.
//!
//! Where the FE and Palmgren differ, which law it is: each FE roller's bore-to-housing approach
//! against the 2-D line-contact law of the same radii, walls and load per length
//! (`hertz::roller_stack`), and the bearing's FE-over-Palmgren tangent against that law's ratio
//! to Palmgren at the most loaded roller.

mod common;
use gearfe_components::bearing::fe::{fe_bearing, FeBearing};
use gearfe_components::bearing::geo::section;
use gearfe_components::bearing::palmgren::contact_approach_m;
use gearfe_components::bearing::{analytical_models_at, ModelCurves};
use gearfe_components::components_file::{BearingKind, BearingSpec, ComponentsFile};

/// The FE's contact law against the 2-D line-contact law of the same radii, walls and load per
/// length (`hertz::roller_stack`: Johnson's cylinder between two Hertz pressures, each ring wall a
/// half-space with its datum at the wall's depth), for the most loaded roller of every load set
/// whose inner half-width a_i is at least the contact element size h_c (a lighter contact spans
/// less than one element: printed, not bounded). The most loaded roller only, since its
/// neighbours, loaded less, disturb its ring walls least (a roller next to a heavier one is not a
/// single roller between two rings: NJ 306's second roller, at 4 N beside 27 N, is 5 % off).
/// Returns the largest relative difference of the approach and of the roller's own compression.
fn roller_law(c: &ComponentsFile, b: &BearingSpec, fe: &FeBearing) -> [f64; 2] {
    let sec = section(b);
    let (e, nu) = (c.material.youngs_modulus_pa, c.material.poisson_ratio);
    let hc = b.fe.as_ref().unwrap().h_contact_m;
    let mut worst = [0.0f64; 2];
    for (k, sets) in fe.rollers.iter().enumerate() {
        for (i, set) in sets.iter().enumerate() {
            let Some(q) = set
                .iter()
                .max_by(|x, y| x.q_inner_n.total_cmp(&y.q_inner_n))
            else {
                continue;
            };
            let law = sec
                .roller_stack(q.q_inner_n, b.roller_effective_length_m, e, nu)
                .expect("a loaded roller");
            let ea = q.approach_m / law.total_m() - 1.0;
            let er = q.roller_m / law.roller_m - 1.0;
            let resolved = law.half_widths_m[0] >= hc;
            // Printed: the base sets (each also has two probes, bounded alike).
            if i % 3 == 0 {
                eprintln!(
                "  {} {} set {i:>2}: most loaded roller {:>2}, Q {:9.4} N, a_i/h_c {:5.2}: FE approach {:.4e} m, vs 2-D law {:+.2} % (roller {:+.2} %){}",
                b.name,
                fe.curves.phases[k].phase,
                q.roller,
                q.q_inner_n,
                law.half_widths_m[0] / hc,
                q.approach_m,
                100.0 * ea,
                100.0 * er,
                if resolved { "" } else { " (a < h_c: not bounded)" }
            );
            }
            if resolved {
                worst = [worst[0].max(ea.abs()), worst[1].max(er.abs())];
                assert!(
                    ea.abs() < ROLLER_LAW_TOL[0] && er.abs() < ROLLER_LAW_TOL[1],
                    "{} roller {} at Q = {} N: FE approach {:+.2} %, roller compression {:+.2} % against the 2-D line-contact law",
                    b.name,
                    q.roller,
                    q.q_inner_n,
                    100.0 * ea,
                    100.0 * er
                );
            }
        }
    }
    worst
}

/// The largest tangent difference over the load table; `operating_tol` also bounds the
/// diagonal k_xx, k_yy of the tangent at the operating reaction (what the LPM's springs get).
fn compare(
    name: &str,
    fe: &ModelCurves,
    an: &ModelCurves,
    tol: f64,
    operating_tol: Option<f64>,
) -> f64 {
    let mut worst = 0.0f64;
    for (p, q) in fe.phases.iter().zip(&an.phases) {
        let kf = p.operating.tangent_n_per_m;
        let ka = q.operating.tangent_n_per_m;
        if let Some(t) = operating_tol {
            for d in 0..2 {
                let e = kf[d][d] / ka[d][d] - 1.0;
                assert!(
                    e.abs() < t,
                    "{name} {} operating k[{d}][{d}]: {:+.1} % vs {}",
                    p.phase,
                    100.0 * e,
                    an.model
                );
            }
        }
        eprintln!(
            "{name} {:>10} vs {:<17} operating: FE k_xx {:.3e} k_yy {:.3e} k_xy {:.2e} | {} {:.3e} {:.3e} {:.2e}",
            p.phase, an.model, kf[0][0], kf[1][1], kf[0][1], an.model, ka[0][0], ka[1][1], ka[0][1]
        );
        for (a, b) in p.curve.iter().zip(&q.curve) {
            let et = a.tangent_n_per_m / b.tangent_n_per_m - 1.0;
            let es = a.secant_n_per_m / b.secant_n_per_m - 1.0;
            eprintln!(
                "    F {:>7.1} N: FE δ {:>8.4} µm, secant {:.3e}, tangent {:.3e} | {:.3e} ({:+.1} %), {:.3e} ({:+.1} %)",
                a.force_n, a.deflection_m * 1e6, a.secant_n_per_m, a.tangent_n_per_m,
                b.secant_n_per_m, 100.0 * es, b.tangent_n_per_m, 100.0 * et
            );
            worst = worst.max(et.abs());
            assert!(
                et.abs() < tol,
                "{name} {} {} N: tangent {:+.1} % vs {}",
                p.phase,
                a.force_n,
                100.0 * et,
                an.model
            );
        }
    }
    worst
}

/// The 2-D line-contact law's tangent stiffness over Palmgren's (two contacts) for one roller
/// of `b` at the normal load `q` (N): central differences of the two approaches (±0.1 %).
fn law_over_palmgren(c: &ComponentsFile, b: &BearingSpec, q: f64) -> f64 {
    let sec = section(b);
    let l = b.roller_effective_length_m;
    let law = |q: f64| {
        sec.roller_stack(q, l, c.material.youngs_modulus_pa, c.material.poisson_ratio)
            .expect("a loaded roller")
            .total_m()
    };
    let pal = |q: f64| 2.0 * contact_approach_m(q, l);
    let h = 1e-3 * q;
    (pal(q + h) - pal(q - h)) / (law(q + h) - law(q - h))
}

/// e·K·e: the tangent along the unit vector e (as `compare` reads the operating point).
fn along(k: [[f64; 2]; 2], e: [f64; 2]) -> f64 {
    e[0] * (k[0][0] * e[0] + k[0][1] * e[1]) + e[1] * (k[1][0] * e[0] + k[1][1] * e[1])
}

/// The bearing-level FE-over-Palmgren ratio of the tangent along the load, at the operating
/// reaction and at every load of the table, against what the contact laws alone predict: the
/// 2-D line-contact law's tangent over Palmgren's at the FE's most loaded roller
/// ([`law_over_palmgren`]). Bounded by [`RATIO_TOL`]; returns the largest difference.
fn ratio_from_the_law(
    c: &ComponentsFile,
    b: &BearingSpec,
    fe: &FeBearing,
    pal: &ModelCurves,
) -> f64 {
    let f = b.operating_force_n;
    let m = f[0].hypot(f[1]);
    let e = [f[0] / m, f[1] / m];
    let mut worst = 0.0f64;
    for (k, (p, q)) in fe.curves.phases.iter().zip(&pal.phases).enumerate() {
        let mut cases = vec![(
            m,
            along(p.operating.tangent_n_per_m, e) / along(q.operating.tangent_n_per_m, e),
            0,
        )];
        for (j, (a, bb)) in p.curve.iter().zip(&q.curve).enumerate() {
            cases.push((
                a.force_n,
                a.tangent_n_per_m / bb.tangent_n_per_m,
                3 * (j + 1),
            ));
        }
        for (force, ratio, set) in cases {
            let qmax = fe.rollers[k][set]
                .iter()
                .map(|r| r.q_inner_n)
                .fold(0.0, f64::max);
            let r = law_over_palmgren(c, b, qmax);
            let d = ratio / r - 1.0;
            eprintln!(
                "  {} {} {force:7.1} N: FE / Palmgren {ratio:.3}, 2-D law / Palmgren at the most loaded roller (Q {qmax:.2} N) {r:.3}: {:+.2} %",
                b.name,
                p.phase,
                100.0 * d
            );
            worst = worst.max(d.abs());
            assert!(
                d.abs() < RATIO_TOL,
                "{} {} {force} N: FE / Palmgren {ratio:.3} against {r:.3} from the contact laws ({:+.2} %)",
                b.name,
                p.phase,
                100.0 * d
            );
        }
    }
    worst
}

/// Bound of [`ratio_from_the_law`]: the FE's approach is within [`ROLLER_LAW_TOL`] of the 2-D
/// law roller by roller, and the bearing's tangent mixes rollers loaded less than the most
/// loaded one, whose law-over-Palmgren ratio is a little larger (it grows as Q^-0.04): 4 %
/// (measured: `docs/results/bearing_fe.md`).
const RATIO_TOL: f64 = 0.04;

/// Bounds of [`roller_law`] on the approach and on the roller's compression. The roller's part
/// is Johnson's exact 2-D result (a ≪ r): 2 % for the discretization. The approach adds the
/// ring walls, whose half-space datum at the wall's depth stands for a wall held on a rigid bore
/// or housing: an O(1) error in brackets of ~17 per wall out of ~70, so 3 %. Measured:
/// `docs/results/bearing_fe.md`.
const ROLLER_LAW_TOL: [f64; 2] = [0.03, 0.02];

/// The keys of `docs/results/bearing_fe.md` that [`quote`] fills for one bearing.
struct Keys {
    /// Per phase (on roller, straddling): the FE tangent at the loads of the table, its
    /// difference from Palmgren and from ISO straight, the secant's difference from Palmgren.
    rows: [[&'static str; 4]; 2],
    /// The largest FE difference from the 2-D law roller by roller (approach, roller).
    roller_law: &'static str,
    /// The largest difference of FE / Palmgren from the law's ratio.
    ratio_law: &'static str,
}

fn keys(name: &str) -> Keys {
    match name {
        "NJ306" => Keys {
            rows: [
                [
                    "nj306_on_tangent",
                    "nj306_on_vs_palmgren_pct",
                    "nj306_on_vs_iso_pct",
                    "nj306_on_secant_pct",
                ],
                [
                    "nj306_straddle_tangent",
                    "nj306_straddle_vs_palmgren_pct",
                    "nj306_straddle_vs_iso_pct",
                    "nj306_straddle_secant_pct",
                ],
            ],
            roller_law: "nj306_roller_law_pct",
            ratio_law: "nj306_ratio_law_pct",
        },
        "NJ308" => Keys {
            rows: [
                [
                    "nj308_on_tangent",
                    "nj308_on_vs_palmgren_pct",
                    "nj308_on_vs_iso_pct",
                    "nj308_on_secant_pct",
                ],
                [
                    "nj308_straddle_tangent",
                    "nj308_straddle_vs_palmgren_pct",
                    "nj308_straddle_vs_iso_pct",
                    "nj308_straddle_secant_pct",
                ],
            ],
            roller_law: "nj308_roller_law_pct",
            ratio_law: "nj308_ratio_law_pct",
        },
        "33208" => Keys {
            rows: [
                [
                    "t33208_on_tangent",
                    "t33208_on_vs_palmgren_pct",
                    "t33208_on_vs_iso_pct",
                    "t33208_on_secant_pct",
                ],
                [
                    "t33208_straddle_tangent",
                    "t33208_straddle_vs_palmgren_pct",
                    "t33208_straddle_vs_iso_pct",
                    "t33208_straddle_secant_pct",
                ],
            ],
            roller_law: "t33208_roller_law_pct",
            ratio_law: "t33208_ratio_law_pct",
        },
        "33210" => Keys {
            rows: [
                [
                    "t33210_on_tangent",
                    "t33210_on_vs_palmgren_pct",
                    "t33210_on_vs_iso_pct",
                    "t33210_on_secant_pct",
                ],
                [
                    "t33210_straddle_tangent",
                    "t33210_straddle_vs_palmgren_pct",
                    "t33210_straddle_vs_iso_pct",
                    "t33210_straddle_secant_pct",
                ],
            ],
            roller_law: "t33210_roller_law_pct",
            ratio_law: "t33210_ratio_law_pct",
        },
        other => panic!("docs/results/bearing_fe.md quotes no bearing `{other}`"),
    }
}

/// Quotes what `check` computed for `b` in `docs/results/bearing_fe.md` (no solve: the FE and
/// analytical curves, `roller_law`'s and `ratio_from_the_law`'s largest differences).
fn quote(
    c: &ComponentsFile,
    b: &BearingSpec,
    fe: &FeBearing,
    an: &[ModelCurves],
    roller_law: [f64; 2],
    ratio_law: f64,
) {
    let doc = "bearing_fe";
    let k = keys(&b.name);
    let pct = |x: f64, y: f64| 100.0 * (x / y - 1.0);
    for (ph, row) in k.rows.iter().enumerate() {
        let (f, p, i) = (&fe.curves.phases[ph], &an[0].phases[ph], &an[1].phases[ph]);
        let t: Vec<f64> = f.curve.iter().map(|q| q.tangent_n_per_m).collect();
        let vs = |a: &gearfe_components::bearing::PhaseCurve, secant: bool| -> Vec<f64> {
            f.curve
                .iter()
                .zip(&a.curve)
                .map(|(x, y)| {
                    if secant {
                        pct(x.secant_n_per_m, y.secant_n_per_m)
                    } else {
                        pct(x.tangent_n_per_m, y.tangent_n_per_m)
                    }
                })
                .collect()
        };
        gearfe_quoted::numbers(doc, row[0], &t);
        gearfe_quoted::numbers(doc, row[1], &vs(p, false));
        gearfe_quoted::numbers(doc, row[2], &vs(i, false));
        gearfe_quoted::numbers(doc, row[3], &vs(p, true));
    }
    gearfe_quoted::numbers(doc, k.roller_law, &roller_law.map(|x| 100.0 * x));
    gearfe_quoted::number(doc, k.ratio_law, 100.0 * ratio_law);
    // At the operating reaction: the tangent matrices against Palmgren's.
    let op = |m: &ModelCurves, ph: usize| m.phases[ph].operating.tangent_n_per_m;
    let f = b.operating_force_n;
    let e = [f[0] / f[0].hypot(f[1]), f[1] / f[0].hypot(f[1])];
    let along_pct: Vec<f64> = (0..2)
        .map(|ph| pct(along(op(&fe.curves, ph), e), along(op(&an[0], ph), e)))
        .collect();
    let component_pct: Vec<f64> = (0..2)
        .flat_map(|ph| {
            let (x, y) = (op(&fe.curves, ph), op(&an[0], ph));
            [
                pct(x[0][0], y[0][0]),
                pct(x[1][1], y[1][1]),
                pct(x[0][1], y[0][1]),
            ]
        })
        .collect();
    let range = [
        component_pct.iter().copied().fold(f64::INFINITY, f64::min),
        component_pct
            .iter()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max),
    ];
    let (x, y) = (op(&fe.curves, 0), op(&an[0], 0));
    match b.name.as_str() {
        "NJ306" => {
            gearfe_quoted::numbers(doc, "nj306_operating_range_pct", &range);
            gearfe_quoted::numbers(doc, "nj306_on_operating_fe", &[x[0][0], x[1][1], x[0][1]]);
            gearfe_quoted::numbers(
                doc,
                "nj306_on_operating_palmgren",
                &[y[0][0], y[1][1], y[0][1]],
            );
        }
        "NJ308" => gearfe_quoted::numbers(doc, "nj308_operating_range_pct", &range),
        "33208" => {
            gearfe_quoted::numbers(doc, "t33208_operating_along_pct", &along_pct);
            gearfe_quoted::numbers(doc, "t33208_on_operating_fe", &[x[0][0], x[1][1]]);
            gearfe_quoted::numbers(doc, "t33208_on_operating_palmgren", &[y[0][0], y[1][1]]);
            // The 2-D law over Palmgren at the most loaded roller, on roller: at the operating
            // reaction and at the loads of the table (load sets 0, 3, 6, 9), and that roller's Q.
            let q: Vec<f64> = [0, 3, 6, 9]
                .iter()
                .map(|&set| {
                    fe.rollers[0][set]
                        .iter()
                        .map(|r| r.q_inner_n)
                        .fold(0.0, f64::max)
                })
                .collect();
            let law: Vec<f64> = q.iter().map(|&q| law_over_palmgren(c, b, q)).collect();
            gearfe_quoted::numbers(doc, "t33208_law_q", &q);
            gearfe_quoted::numbers(doc, "t33208_law_over_palmgren", &law);
        }
        "33210" => {
            gearfe_quoted::numbers(doc, "t33210_operating_along_pct", &along_pct);
            gearfe_quoted::numbers(doc, "t33210_on_operating_fe", &[x[0][0], x[1][1]]);
            gearfe_quoted::numbers(doc, "t33210_on_operating_palmgren", &[y[0][0], y[1][1]]);
        }
        other => panic!("docs/results/bearing_fe.md quotes no bearing `{other}`"),
    }
}

/// FE against Palmgren and ISO/TS 16281 for the rig's bearings of one kind (`BEARINGS=NAME,…`
/// narrows it), at the tolerance of each.
fn check(kind: BearingKind) {
    let c = common::pipeline();
    let only = std::env::var("BEARINGS").unwrap_or_default();
    let mut ran = 0;
    for b in c
        .bearings
        .iter()
        .filter(|b| (only.is_empty() || only.split(',').any(|n| n == b.name)) && b.kind == kind)
    {
        let t0 = std::time::Instant::now();
        let Some(fe) = fe_bearing(&c, b).unwrap() else {
            eprintln!("{}: no FE model in components.toml", b.name);
            continue;
        };
        ran += 1;
        eprintln!(
            "{}: FE {:.1} s, meshes {:?}",
            b.name,
            t0.elapsed().as_secs_f64(),
            fe.meshes
        );
        let an = analytical_models_at(b, &b.fe.as_ref().unwrap().loads_n).unwrap();
        // The 25 %, except for the tapered bearings: their FE is the 2-D line-contact
        // law (`roller_law`; the contact-resolution study of docs/results/bearing_fe.md moves
        // it by < 1 %), and that law is well above Palmgren's tangent at their rollers' light
        // loads (long rollers, l_we = 2.3 D_w; `ratio_from_the_law` bounds the FE at 4 % of that
        // prediction everywhere, the operating reaction included). So 35 % on the load table
        // and no 25 % bound at their operating reactions, where the law alone is above 25 %
        // (measured: docs/results/bearing_fe.md).
        let (tol, operating_tol) = if b.contact_angle_deg > 0.0 {
            (0.35, None)
        } else {
            (0.25, Some(0.25))
        };
        let w1 = compare(&b.name, &fe.curves, &an[0], tol, operating_tol);
        let w2 = compare(&b.name, &fe.curves, &an[1], tol, operating_tol);
        eprintln!(
            "{}: largest tangent difference: Palmgren {:.1} %, ISO/TS 16281 straight {:.1} %",
            b.name,
            100.0 * w1,
            100.0 * w2
        );
        let w3 = roller_law(&c, b, &fe);
        eprintln!(
            "{}: FE roller by roller against the 2-D line-contact law (a ≥ h_c): approach {:.2} %, roller {:.2} %",
            b.name,
            100.0 * w3[0],
            100.0 * w3[1]
        );
        let w4 = ratio_from_the_law(&c, b, &fe, &an[0]);
        eprintln!(
            "{}: FE / Palmgren against the contact laws' ratio at the most loaded roller: {:.2} %",
            b.name,
            100.0 * w4
        );
        quote(&c, b, &fe, &an, w3, w4);
    }
    assert!(
        ran > 0 || !only.is_empty(),
        "no {kind:?} bearing has an FE model in components.toml"
    );
}

/// NJ 306 ECJ and NJ 308 ECJ on their committed meshes (both phases, 12 load sets each; ~15 s
/// on the shared 2-core machine, ~5 s of CPU for the two FE models).
#[test]
fn cylindrical_fe_bearings_against_palmgren_and_iso16281() {
    check(BearingKind::Cylindrical);
}

/// 33208 and 33210: their meshes are made by gmsh on demand (2.7–3.1 MB per phase, not
/// committed), so this runs where gmsh is on PATH (CI installs it, `.ci/run`) and says so
/// where it is not.
#[test]
fn tapered_fe_bearings_against_palmgren_and_iso16281() {
    let gmsh = std::process::Command::new("gmsh").arg("--version").output();
    if !gmsh.is_ok_and(|o| o.status.success()) {
        eprintln!(
            "gmsh is not on PATH: the tapered bearings' FE check is not run (apt-get install gmsh)"
        );
        return;
    }
    check(BearingKind::Tapered);
}
