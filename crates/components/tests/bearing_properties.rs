//! Properties of the analytical bearing models (`bearing::distribution`, `palmgren`,
//! `iso16281`, the `BearingSpec` → `RollerSet` path of `bearing/mod.rs`, `support`).
//!
//! Source: the models' own defining equations (Harris & Kotzalas, *Essential Concepts of Bearing
//! Technology*, 5th ed., ch. 7; ISO/TS 16281:2008 laminae), re-implemented here independently of
//! the crate: roller j at ψ_j = 2πj/Z + φ from −y, direction e_j = (sin ψ_j, −cos ψ_j),
//! approach δ_j = (u·e_j − P_d/2) cos α + δ_a sin α, Q_j = K_n ⟨δ_j⟩ⁿ (straight) or
//! Σ_k (K_n/n_s) ⟨δ_j − drop_k⟩ⁿ (laminae), F = Σ Q_j cos α e_j.
//!
//! Goal: every result the crate returns satisfies those equations — for the four pipeline
//! bearings (loaded with the crate's own loader, with their clearance replaced by −20 … 100 µm and,
//! tapered, an axial preload 0 … 5 kN) in the Palmgren, ISO-straight and ISO-profiled models, and
//! for synthetic sets (3 … 40 rollers, line and point contact), at radial loads 1e-3 … 1e6 N in
//! several directions and roller phases:
//! - equilibrium: the force of the returned displacement is the asked one within
//!   1e-9 |F| + 1e-14 (Σ Q_j + ‖K‖ ℓ), ℓ = |u| + |P_d|/2 + |δ_a sin α| (the second term is the
//!   force's own resolution, 45 ulps: F is a sum of Z roller forces whose approaches are
//!   differences of lengths ℓ; with an interference or a preload the rollers carry up to 1e7 × a
//!   1 mN load, and with 100 µm of clearance δ_j is u·e − 50 µm, so no displacement meets such a
//!   force to 1e-9 of itself);
//! - the returned tangent is the roller law's (1e-9) and the central finite difference of F(u)
//!   within 1e-5 ‖K‖ + the force's resolution over h (h = min(1e-6 |u|, 1e-3 × the distance to
//!   the nearest roller or lamina contact edge): a stencil across an edge, where the tangent
//!   jumps, says nothing; points where that resolution exceeds 1e-6 ‖K‖ are not differenced);
//! - q_max and the loaded-roller count are those of the roller law at the returned displacement;
//! - the tangent is finite, symmetric and positive semi-definite; the load–deflection along a
//!   fixed direction is strictly monotone; the secant is F/δ; the axial preload's thrust at zero
//!   radial load is the asked preload in every model;
//! - impossible inputs (NaN or infinite force, non-positive radial force, zero rollers, NaN or
//!   non-positive K_n or exponent, NaN clearance, …) are errors that name the bearing.
//!
//! Each case a past version got wrong is kept below (`CHANGELOG.md`).

mod common;
use gearfe_components::bearing::distribution::{preload_axial_approach, RollerSet, VecPoint};
use gearfe_components::bearing::{iso16281, phases, roller_set as palmgren_set};
use gearfe_components::components_file::{BearingKind, BearingSpec};
use std::f64::consts::PI;

/// Independent force, tangent and roller loads of `s` at displacement `u`, phase `phase`.
struct Eval {
    f: [f64; 2],
    k: [[f64; 2]; 2],
    q: Vec<f64>,
    /// Distance of the nearest contact edge (roller or lamina) in approach units (m).
    edge: f64,
    sum_q: f64,
    /// Laminae (or straight rollers) in contact.
    active: usize,
}

fn eval(s: &RollerSet, u: [f64; 2], phase: f64) -> Eval {
    let (sa, ca) = s.contact_angle_rad.sin_cos();
    let n = s.exponent;
    let drops: Vec<f64> = if s.slice_drop_m.is_empty() {
        vec![0.0]
    } else {
        s.slice_drop_m.clone()
    };
    let ks = s.k_n / drops.len() as f64;
    let mut out = Eval {
        f: [0.0; 2],
        k: [[0.0; 2]; 2],
        q: Vec::new(),
        edge: f64::INFINITY,
        sum_q: 0.0,
        active: 0,
    };
    for j in 0..s.count {
        let psi = 2.0 * PI * j as f64 / s.count as f64 + phase;
        let e = [psi.sin(), -psi.cos()];
        let d = (u[0] * e[0] + u[1] * e[1] - 0.5 * s.diametral_clearance_m) * ca
            + s.axial_approach_m * sa;
        let (mut q, mut dq) = (0.0, 0.0);
        for &dr in &drops {
            let x = d - dr;
            out.edge = out.edge.min(x.abs());
            if x > 0.0 {
                out.active += 1;
                q += ks * x.powf(n);
                dq += n * ks * x.powf(n - 1.0);
            }
        }
        out.q.push(q);
        out.sum_q += q;
        for a in 0..2 {
            out.f[a] += q * ca * e[a];
            for b in 0..2 {
                out.k[a][b] += dq * ca * ca * e[a] * e[b];
            }
        }
    }
    out
}

/// The resolution of the force at u: 45 ulps (1e-14) of the Z roller forces and of the
/// approaches' lengths times the stiffness. With an interference or a preload the rollers carry
/// far more than a light asked force, and no displacement meets that force better than this.
fn floor(s: &RollerSet, ev: &Eval, um: f64) -> f64 {
    let len = um
        + 0.5 * s.diametral_clearance_m.abs()
        + (s.axial_approach_m * s.contact_angle_rad.sin()).abs();
    1e-14 * (ev.sum_q + knorm(&ev.k) * len)
}

fn norm(v: [f64; 2]) -> f64 {
    v[0].hypot(v[1])
}

fn knorm(k: &[[f64; 2]; 2]) -> f64 {
    (k[0][0].powi(2) + k[0][1].powi(2) + k[1][0].powi(2) + k[1][1].powi(2)).sqrt()
}

/// The checks of one solved vector point; returns a description of each violation.
fn check_vec(s: &RollerSet, p: &VecPoint, f: [f64; 2], phase: f64, label: &str) -> Vec<String> {
    let mut bad = Vec::new();
    let u = p.displacement_m;
    let ev = eval(s, u, phase);
    let fm = norm(f);
    if !(u[0].is_finite() && u[1].is_finite()) {
        bad.push(format!("{label}: displacement {u:?} not finite"));
        return bad;
    }
    let res = norm([ev.f[0] - f[0], ev.f[1] - f[1]]);
    let tol = 1e-9 * fm + floor(s, &ev, norm(u));
    if res > tol {
        bad.push(format!(
            "{label}: equilibrium residual {res:.3e} N (rel {:.3e}) > {tol:.3e} N; Σ Q = {:.3e} N",
            res / fm,
            ev.sum_q
        ));
    }
    if p.force_n != f {
        bad.push(format!("{label}: reports force {:?} for {f:?}", p.force_n));
    }
    // Tangent: finite, symmetric, PSD, equal to the model's and to the FD.
    let k = p.tangent_n_per_m;
    let kn = knorm(&ev.k).max(knorm(&k));
    if !k.iter().flatten().all(|x| x.is_finite()) {
        bad.push(format!("{label}: tangent {k:?} not finite"));
    }
    let sym = (k[0][1] - k[1][0]).abs();
    let tr = k[0][0] + k[1][1];
    let det = k[0][0] * k[1][1] - k[0][1] * k[1][0];
    if sym > 1e-12 * kn || k[0][0] < 0.0 || k[1][1] < 0.0 || det < -1e-12 * kn * kn || tr <= 0.0 {
        bad.push(format!(
            "{label}: tangent {k:?} not symmetric positive semi-definite"
        ));
    }
    for (a, (row, law)) in k.iter().zip(&ev.k).enumerate() {
        for (b, (x, y)) in row.iter().zip(law).enumerate() {
            if (x - y).abs() > 1e-9 * kn {
                bad.push(format!(
                    "{label}: tangent[{a}][{b}] {x:.6e}, the roller law gives {y:.6e}"
                ));
            }
        }
    }
    let um = norm(u);
    let c = s.contact_angle_rad.cos();
    // h: 1e-3 of the distance to the nearest contact edge (a central difference of x^(10/9)
    // at h = 0.4 x is 0.3 % off; at 1e-3 x, 2e-8), and at most 1e-6 |u|.
    let h = (1e-6 * um).min(1e-3 * ev.edge / c.max(1e-3));
    let noise = floor(s, &ev, um) / h;
    if h > 0.0 && noise < 1e-6 * kn {
        for b in 0..2 {
            let mut up = u;
            let mut dn = u;
            up[b] += h;
            dn[b] -= h;
            let (fp, fd) = (eval(s, up, phase).f, eval(s, dn, phase).f);
            for a in 0..2 {
                let fdk = (fp[a] - fd[a]) / (2.0 * h);
                if (fdk - k[a][b]).abs() > 1e-5 * kn + noise {
                    bad.push(format!(
                        "{label}: tangent[{a}][{b}] {:.6e} vs central FD {fdk:.6e} (h {h:.1e} m)",
                        k[a][b]
                    ));
                }
            }
        }
    }
    let loaded = ev.q.iter().filter(|&&q| q > 0.0).count();
    let qmax = ev.q.iter().cloned().fold(0.0, f64::max);
    if loaded != p.loaded_rollers {
        bad.push(format!(
            "{label}: {} loaded rollers reported, the roller law gives {loaded}",
            p.loaded_rollers
        ));
    }
    if (p.q_max_n - qmax).abs() > 1e-9 * qmax {
        bad.push(format!(
            "{label}: q_max {:.6e} N reported, the roller law gives {qmax:.6e} N",
            p.q_max_n
        ));
    }
    // The work of the force is positive (the potential is convex with its minimum at 0 for F=0).
    if u[0] * f[0] + u[1] * f[1] <= 0.0 {
        bad.push(format!(
            "{label}: F·u = {:e} ≤ 0",
            u[0] * f[0] + u[1] * f[1]
        ));
    }
    bad
}

const LOADS: [f64; 10] = [1e-3, 1e-2, 1e-1, 1.0, 10.0, 1e2, 1e3, 1e4, 1e5, 1e6];

/// Vector solves of `s` over LOADS in the directions `dirs` (rad from −y) and the phases `phs`;
/// checks each point and the monotonicity along each direction.
fn sweep_vec(s: &RollerSet, name: &str, dirs: &[f64], phs: &[f64], bad: &mut Vec<String>) -> usize {
    let mut n = 0;
    for &phi in phs {
        for &beta in dirs {
            let e = [beta.sin(), -beta.cos()];
            let mut prev: Option<(f64, [f64; 2], [f64; 2])> = None;
            for &m in &LOADS {
                let f = [m * e[0], m * e[1]];
                let label = format!("{name} φ {phi:.4} dir {beta:.4} |F| {m:e} N");
                match s.solve_force(f, phi, name) {
                    Ok(p) => {
                        n += 1;
                        bad.extend(check_vec(s, &p, f, phi, &label));
                        let along = p.displacement_m[0] * e[0] + p.displacement_m[1] * e[1];
                        if let Some((m0, u0, f0)) = prev {
                            let du = [p.displacement_m[0] - u0[0], p.displacement_m[1] - u0[1]];
                            let w = du[0] * (f[0] - f0[0]) + du[1] * (f[1] - f0[1]);
                            let a0 = u0[0] * e[0] + u0[1] * e[1];
                            if along <= a0 || w <= 0.0 {
                                bad.push(format!(
                                    "{label}: not monotone: δ·e {along:e} m at {m:e} N, {a0:e} m at {m0:e} N"
                                ));
                            }
                        }
                        prev = Some((m, p.displacement_m, f));
                    }
                    Err(err) => bad.push(format!("{label}: error on a valid input: {err}")),
                }
            }
        }
    }
    n
}

/// The pipeline bearings with their clearance and preload replaced.
fn variants() -> Vec<BearingSpec> {
    let c = common::pipeline();
    let mut out = Vec::new();
    for b in &c.bearings {
        let preloads: &[f64] = match b.kind {
            BearingKind::Cylindrical => &[0.0],
            BearingKind::Tapered => &[0.0, 10.0, 500.0, 5000.0],
        };
        for pd in [b.diametral_clearance_m, -20e-6, 0.0, 1e-6, 100e-6] {
            for &fa in preloads {
                let mut v = b.clone();
                v.diametral_clearance_m = pd;
                v.axial_preload_n = fa;
                v.check(&format!("bearing '{}'", v.name)).unwrap();
                out.push(v);
            }
        }
    }
    out
}

fn models(b: &BearingSpec) -> Vec<(&'static str, RollerSet)> {
    vec![
        ("palmgren", palmgren_set(b)),
        ("iso_straight", iso16281::iso_roller_set(b, false)),
        ("iso_profiled", iso16281::iso_roller_set(b, true)),
    ]
}

fn report(bad: &[String], what: &str, n: usize) {
    for b in bad.iter().take(40) {
        eprintln!("{b}");
    }
    assert!(
        bad.is_empty(),
        "{what}: {} violations in {n} solves (first 40 above)",
        bad.len()
    );
}

#[test]
fn pipeline_bearings_vector_solve_satisfies_its_equations() {
    let mut bad = Vec::new();
    let mut n = 0;
    for b in variants() {
        let [(_, on), (_, straddle)] = phases(&b);
        let z = b.roller_count as f64;
        let beta = super_load_angle(&b);
        let dirs = [beta, 0.0, 0.7];
        let phs = [on, straddle, 0.3 * 2.0 * PI / z];
        for (model, s) in models(&b) {
            let name = format!(
                "bearing '{}' ({model}, P_d {:.1} µm, F_a {} N)",
                b.name,
                b.diametral_clearance_m * 1e6,
                b.axial_preload_n
            );
            n += sweep_vec(&s, &name, &dirs, &phs, &mut bad);
        }
    }
    eprintln!("{n} vector solves");
    report(&bad, "pipeline bearings", n);
}

fn super_load_angle(b: &BearingSpec) -> f64 {
    gearfe_components::bearing::load_angle(b)
}

fn synthetic(z: usize, n: f64, alpha_deg: f64, pd: f64, fa: f64, profiled: bool) -> RollerSet {
    let k_n = 3e9;
    let alpha = alpha_deg.to_radians();
    let mut s = RollerSet {
        count: z,
        k_n,
        exponent: n,
        contact_angle_rad: alpha,
        diametral_clearance_m: pd,
        axial_approach_m: preload_axial_approach(z, k_n, n, alpha, pd, fa),
        slice_drop_m: if profiled {
            (0..10)
                .map(|k| 1e-6 * (k as f64 - 4.5).powi(2) / 20.0)
                .collect()
        } else {
            Vec::new()
        },
    };
    // The set's own law (the straight closed form above is the same for straight rollers).
    let own = s.preload_approach(fa);
    if !profiled {
        assert!((own - s.axial_approach_m).abs() <= 1e-12 * own.abs().max(1e-30));
    }
    s.axial_approach_m = own;
    if fa > 0.0 {
        // (Without a preload an interference P_d < 0 makes its own thrust.)
        let ev = eval(&s, [0.0, 0.0], 0.0);
        assert!((ev.sum_q * alpha.sin() - fa).abs() <= 1e-9 * fa);
    }
    s
}

#[test]
fn synthetic_sets_vector_solve_satisfies_its_equations() {
    let mut bad = Vec::new();
    let mut n = 0;
    for z in [3, 4, 7, 40] {
        for exp in [10.0 / 9.0, 1.5] {
            for (alpha, fa) in [(0.0, 0.0), (20.0, 0.0), (20.0, 2000.0)] {
                for pd in [-5e-6, 0.0, 50e-6] {
                    for profiled in [false, true] {
                        let s = synthetic(z, exp, alpha, pd, fa, profiled);
                        let name = format!(
                            "synthetic Z {z} n {exp:.3} α {alpha} P_d {pd:e} F_a {fa} profiled {profiled}"
                        );
                        let zf = z as f64;
                        n += sweep_vec(&s, &name, &[0.0, 1.1], &[0.0, PI / zf, 0.37], &mut bad);
                    }
                }
            }
        }
    }
    eprintln!("{n} vector solves");
    report(&bad, "synthetic sets", n);
}

/// The 1-D radial solve (`solve`, `point`, `radial_force`) at the symmetric phases.
#[test]
fn radial_solve_satisfies_its_equations() {
    let mut bad = Vec::new();
    let mut n = 0;
    let mut sets: Vec<(String, RollerSet)> = Vec::new();
    for b in variants() {
        for (model, s) in models(&b) {
            sets.push((
                format!(
                    "bearing '{}' ({model}, P_d {:.1} µm, F_a {} N)",
                    b.name,
                    b.diametral_clearance_m * 1e6,
                    b.axial_preload_n
                ),
                s,
            ));
        }
    }
    for z in [3, 4, 7, 40] {
        for pd in [-5e-6, 0.0, 50e-6] {
            sets.push((
                format!("synthetic Z {z} P_d {pd:e}"),
                synthetic(z, 10.0 / 9.0, 15.0, pd, 300.0, false),
            ));
        }
    }
    for (name, s) in &sets {
        for phi in [0.0, PI / s.count as f64] {
            let mut prev: Option<(f64, f64)> = None;
            for &m in &LOADS {
                let label = format!("{name} φ {phi:.4} F {m:e} N");
                let p = match s.solve(m, phi, name) {
                    Ok(p) => p,
                    Err(e) => {
                        bad.push(format!("{label}: error on a valid input: {e}"));
                        continue;
                    }
                };
                n += 1;
                // The 1-D solve is along −y rotated by... ψ = 0 is the load line: u = δ_r (sin 0, −cos 0).
                let u = [0.0, -p.deflection_m];
                let ev = eval(s, u, phi);
                let fr = -ev.f[1];
                let tol = 1e-9 * m + floor(s, &ev, p.deflection_m);
                if (fr - m).abs() > tol || ev.f[0].abs() > tol {
                    bad.push(format!(
                        "{label}: force {:?} at δ_r {:e} m (want [0, {}])",
                        ev.f, p.deflection_m, -m
                    ));
                }
                if (p.force_n - m).abs() > tol {
                    bad.push(format!("{label}: reports {} N", p.force_n));
                }
                if (p.secant_n_per_m - p.force_n / p.deflection_m).abs()
                    > 1e-12 * p.secant_n_per_m.abs()
                    || !p.secant_n_per_m.is_finite()
                {
                    bad.push(format!(
                        "{label}: secant {} ≠ F/δ {}",
                        p.secant_n_per_m,
                        p.force_n / p.deflection_m
                    ));
                }
                let kn = knorm(&ev.k);
                if (p.tangent_n_per_m - ev.k[1][1]).abs() > 1e-9 * kn
                    || (p.tangent_across_n_per_m - ev.k[0][0]).abs() > 1e-9 * kn
                {
                    bad.push(format!(
                        "{label}: tangent {:e} / across {:e}, the roller law gives {:e} / {:e}",
                        p.tangent_n_per_m, p.tangent_across_n_per_m, ev.k[1][1], ev.k[0][0]
                    ));
                }
                if !(p.tangent_n_per_m.is_finite() && p.tangent_n_per_m > 0.0) {
                    bad.push(format!("{label}: tangent {}", p.tangent_n_per_m));
                }
                let loaded = ev.q.iter().filter(|&&q| q > 0.0).count();
                let qmax = ev.q.iter().cloned().fold(0.0, f64::max);
                if loaded != p.loaded_rollers || (p.q_max_n - qmax).abs() > 1e-9 * qmax {
                    bad.push(format!(
                        "{label}: {} rollers, q_max {:e}; the law gives {loaded}, {qmax:e}",
                        p.loaded_rollers, p.q_max_n
                    ));
                }
                // Tangent = FD of radial_force.
                let c = s.contact_angle_rad.cos();
                let h = (1e-6 * p.deflection_m).min(1e-3 * ev.edge / c.max(1e-3));
                let noise = floor(s, &ev, p.deflection_m) / h;
                if h > 0.0 && noise < 1e-6 * p.tangent_n_per_m {
                    let fd = (s.radial_force(p.deflection_m + h, phi).0
                        - s.radial_force(p.deflection_m - h, phi).0)
                        / (2.0 * h);
                    if (fd - p.tangent_n_per_m).abs() > 1e-5 * p.tangent_n_per_m + noise {
                        bad.push(format!(
                            "{label}: tangent {:e} vs FD {fd:e}",
                            p.tangent_n_per_m
                        ));
                    }
                }
                if let Some((m0, d0)) = prev {
                    if p.deflection_m <= d0 {
                        bad.push(format!(
                            "{label}: not monotone: δ {:e} m, {d0:e} m at {m0:e} N",
                            p.deflection_m
                        ));
                    }
                }
                prev = Some((m, p.deflection_m));
            }
        }
    }
    eprintln!("{n} radial solves");
    report(&bad, "radial solve", n);
}

/// The 1-D radial solve moves the ring along the load line only: it is the free ring's answer
/// where the rollers are symmetric about that line (φ = kπ/Z). At another phase the rollers push
/// the ring across the load; the solve used to return that guided ring's point as if it were
/// the bearing's, silently. Now an error naming the bearing and the transverse force.
#[test]
fn radial_solve_refuses_a_phase_not_symmetric_about_the_load() {
    let c = common::pipeline();
    for b in &c.bearings {
        let s = palmgren_set(b);
        let z = s.count as f64;
        let what = format!("bearing '{}'", b.name);
        for k in 0..4 {
            let ok = s.solve(100.0, k as f64 * PI / z, &what);
            assert!(ok.is_ok(), "{what} φ = {k}π/Z: {ok:?}");
        }
        let e = s.solve(100.0, 0.3 * PI / z, &what).unwrap_err().to_string();
        assert!(e.contains(&what) && e.contains("not symmetric"), "{e}");
    }
}

/// Impossible inputs are errors naming the bearing (never a panic, a NaN result, or an
/// iteration limit that says nothing about the cause).
#[test]
fn impossible_inputs_are_errors_naming_the_bearing() {
    let c = common::pipeline();
    let b = &c.bearings[2];
    let good = palmgren_set(b);
    let what = "bearing '33208' (test)";
    let nan = f64::NAN;
    for f in [
        [nan, 1.0],
        [1.0, nan],
        [f64::INFINITY, 0.0],
        [0.0, 0.0],
        [1e300, 1e300],
    ] {
        let e = good.solve_force(f, 0.0, what).unwrap_err().to_string();
        assert!(e.contains(what), "{f:?}: {e}");
    }
    for f in [nan, -1.0, 0.0, f64::INFINITY, -0.0] {
        let e = good.solve(f, 0.0, what).unwrap_err().to_string();
        assert!(e.contains(what), "{f}: {e}");
    }
    for phase in [nan, f64::INFINITY] {
        assert!(good.solve_force([0.0, -10.0], phase, what).is_err());
        assert!(good.solve(10.0, phase, what).is_err());
    }
    type Edit = fn(&mut RollerSet);
    let edits: [(&str, Edit); 12] = [
        ("roller count", |s| s.count = 0),
        ("roller count", |s| s.count = 2),
        ("K_n", |s| s.k_n = 0.0),
        ("K_n", |s| s.k_n = -1e9),
        ("K_n", |s| s.k_n = f64::NAN),
        ("exponent", |s| s.exponent = f64::NAN),
        ("exponent", |s| s.exponent = 0.5),
        ("contact angle", |s| s.contact_angle_rad = f64::NAN),
        ("contact angle", |s| s.contact_angle_rad = 0.5 * PI),
        ("clearance", |s| s.diametral_clearance_m = f64::NAN),
        ("axial approach", |s| s.axial_approach_m = f64::INFINITY),
        ("profile drop", |s| s.slice_drop_m = vec![0.0, f64::NAN]),
    ];
    for (field, edit) in edits {
        let mut s = good.clone();
        edit(&mut s);
        for e in [
            s.solve_force([0.0, -10.0], 0.0, what).map(|_| ()),
            s.solve(10.0, 0.0, what).map(|_| ()),
        ] {
            let e = e.unwrap_err().to_string();
            assert!(e.contains(what) && e.contains(field), "{field}: {e}");
        }
    }
}

/// The axial preload of a tapered pair: at zero radial load the set carries the asked thrust,
/// Σ Q_j sin α = F_a, in every model — the ISO-profiled rollers too, whose crowned laminae carry
/// less than a straight roller at the same approach (the approach used to be the straight
/// roller's, so the profiled set carried a fraction of the asked preload, silently).
#[test]
fn axial_preload_is_the_asked_thrust_in_every_model() {
    let c = common::pipeline();
    for b in c.bearings.iter().filter(|b| b.kind == BearingKind::Tapered) {
        for fa in [1.0, 500.0, 5000.0] {
            for pd in [0.0, 30e-6, -20e-6] {
                let mut v = b.clone();
                v.axial_preload_n = fa;
                v.diametral_clearance_m = pd;
                for (model, s) in models(&v) {
                    let ev = eval(&s, [0.0, 0.0], 0.0);
                    let thrust = ev.sum_q * s.contact_angle_rad.sin();
                    assert!(
                        (thrust / fa - 1.0).abs() < 1e-9,
                        "bearing '{}' ({model}, P_d {pd:e} m): thrust {thrust} N at zero radial load for a preload of {fa} N",
                        b.name
                    );
                    assert!(norm(ev.f) <= 1e-12 * ev.sum_q);
                }
            }
        }
    }
}

/// A cylindrical bearing has no contact angle to carry an axial preload: the models would
/// ignore it, so a non-zero `axial_preload_n` is an error naming the bearing and the field.
#[test]
fn axial_preload_of_a_cylindrical_bearing_is_an_error() {
    let c = common::pipeline();
    let b = c
        .bearings
        .iter()
        .find(|b| b.kind == BearingKind::Cylindrical)
        .unwrap();
    let mut v = b.clone();
    v.axial_preload_n = 100.0;
    let e = v.check("f.toml: bearings.NJ306").unwrap_err().to_string();
    assert!(e.contains("bearings.NJ306.axial_preload_n"), "{e}");
}

/// The `BearingSpec` → curves path (`analytical_models_at`, `phase_curve`): every number of the
/// table is what its name says. Operating point: the force is the asked one, eq 31 = |F|/|δ|,
/// eqs 33–34 = F_x/δ_x, F_y/δ_y, finite; curve: force = the load, secant = F/δ, the tangent
/// along the load = e·K·e = the finite difference of two solves at F (1 ± 1e-4) (the ring free
/// across: the phases are symmetric about the load line, so the two agree), monotone.
#[test]
fn curves_of_the_pipeline_path_are_what_they_say() {
    use gearfe_components::bearing::analytical_models_at;
    let c = common::pipeline();
    let loads = [1e-3, 0.1, 10.0, 1e3, 1e5];
    let mut cases = Vec::new();
    for b in &c.bearings {
        for pd in [b.diametral_clearance_m, -10e-6, 60e-6] {
            let mut v = b.clone();
            v.diametral_clearance_m = pd;
            cases.push(v.clone());
            if v.kind == BearingKind::Tapered {
                v.axial_preload_n = 2000.0;
                cases.push(v.clone());
            }
        }
        // An operating force on an axis (a purely vertical or horizontal reaction).
        for f in [[0.0, -10.0], [10.0, 0.0]] {
            let mut v = b.clone();
            v.operating_force_n = f;
            cases.push(v);
        }
    }
    let (mut checked, mut skipped) = (0, 0);
    for b in &cases {
        let models = analytical_models_at(b, &loads).unwrap_or_else(|e| panic!("{e}"));
        let f = b.operating_force_n;
        let e = [f[0] / norm(f), f[1] / norm(f)];
        for (m, (_, set)) in models.iter().zip(models_of(b)) {
            for p in &m.phases {
                let label = format!(
                    "bearing '{}' ({}, {}, P_d {:e}, F_a {}, F_op {:?})",
                    b.name, m.model, p.phase, b.diametral_clearance_m, b.axial_preload_n, f
                );
                let o = &p.operating;
                // |F| e rebuilds F to an ulp.
                assert!(norm([o.force_n[0] - f[0], o.force_n[1] - f[1]]) <= 1e-15 * norm(f));
                let d = o.displacement_m;
                assert!(
                    (o.secant_n_per_m - norm(f) / norm(d)).abs() <= 1e-12 * o.secant_n_per_m,
                    "{label}"
                );
                for i in 0..2 {
                    // Defined (and F_i/δ_i) where the force has a component, else None.
                    let k = o.axis_secant_n_per_m[i];
                    match k {
                        Some(k) => assert!(
                            k.is_finite() && (k - f[i] / d[i]).abs() <= 1e-12 * k.abs(),
                            "{label}: eq 33–34 k[{i}] = {k}, F/δ = {} / {:e}",
                            f[i],
                            d[i]
                        ),
                        None => assert_eq!(f[i], 0.0, "{label}: eq 33–34 k[{i}] missing"),
                    }
                }
                let mut prev = 0.0;
                for (q, &load) in p.curve.iter().zip(&loads) {
                    assert!((q.force_n / load - 1.0).abs() < 1e-12, "{label}");
                    assert!(
                        (q.secant_n_per_m - q.force_n / q.deflection_m).abs()
                            <= 1e-12 * q.secant_n_per_m,
                        "{label}"
                    );
                    assert!(q.deflection_m > prev, "{label}: not monotone at {load} N");
                    prev = q.deflection_m;
                    assert!(q.tangent_n_per_m.is_finite() && q.tangent_n_per_m > 0.0);
                    // δ·e of a solve and its resolution: the force's round-off floor over
                    // the stiffness (with an interference the rollers carry 1e6 × a 1 mN load).
                    let along = |x: f64| {
                        let u = set
                            .solve_force([x * e[0], x * e[1]], p.phase_rad, &label)
                            .unwrap()
                            .displacement_m;
                        let ev = eval(&set, u, p.phase_rad);
                        let n = floor(&set, &ev, norm(u)) / knorm(&ev.k);
                        (u[0] * e[0] + u[1] * e[1], n, ev.active)
                    };
                    let hf = 1e-4 * load;
                    let ((up, np, ap), (dn, nd, ad)) = (along(load + hf), along(load - hf));
                    if ap != ad {
                        // A lamina's or roller's contact edge lies between the two solves:
                        // the tangent jumps there and the difference says nothing.
                        skipped += 1;
                        continue;
                    }
                    checked += 1;
                    let fd = 2.0 * hf / (up - dn);
                    let noise = 2.0 * (np + nd + 1e-10 * load / q.tangent_n_per_m) / (up - dn);
                    assert!(
                        (fd / q.tangent_n_per_m - 1.0).abs() < 1e-5 + noise,
                        "{label} at {load} N: tangent along {:e}, FD of the solves {fd:e}",
                        q.tangent_n_per_m
                    );
                }
            }
        }
    }
    eprintln!("tangent along = FD of the solves: {checked} points, {skipped} with an edge between");
    assert!(
        skipped * 10 < checked,
        "{skipped} of {} points not differenced",
        checked + skipped
    );
}

fn models_of(b: &BearingSpec) -> Vec<(&'static str, RollerSet)> {
    models(b)
}

/// The support (bearing in series with the shaft's bending and the housing): 1/k = 1/k_b +
/// 1/k_h + n/k_s per direction (to 1e-14), never above any of its parts, and a zero, negative,
/// NaN or infinite part (other than the rigid housing `None`) or n = 0 is an error naming it.
#[test]
fn support_is_the_series_of_its_parts_and_refuses_impossible_parts() {
    use gearfe_components::support::{series_per_bearing, support};
    for kb in [1e5, 7e8, 3e10] {
        for ks in [1e6, 2e8, 5e10] {
            for kh in [None, Some(1e7), Some(1e11)] {
                for n in [1, 2, 4] {
                    let k = series_per_bearing([kb, 0.5 * kb], [ks, 2.0 * ks], kh, n);
                    for (i, (b, s)) in [(kb, ks), (0.5 * kb, 2.0 * ks)].into_iter().enumerate() {
                        let c = 1.0 / b + kh.map_or(0.0, |h| 1.0 / h) + n as f64 / s;
                        assert!((k[i] * c - 1.0).abs() < 1e-14);
                        assert!(k[i] <= b && k[i] <= s / n as f64);
                        assert!(kh.is_none_or(|h| k[i] <= h));
                    }
                }
            }
        }
    }
    let what = "bearing 'NJ306': support";
    let ok = |b: [f64; 2], s: [f64; 2], h: Option<f64>, n: usize| {
        support(what, b, "palmgren", "shaft1", "gear3_seat", s, h, n)
    };
    assert!(ok([1e8; 2], [1e9; 2], None, 2).is_ok());
    for (b, s, h, n, field) in [
        ([0.0, 1e8], [1e9; 2], None, 2, "bearing k_x"),
        ([1e8, f64::NAN], [1e9; 2], None, 2, "bearing k_y"),
        ([1e8; 2], [-1e9, 1e9], None, 2, "shaft bending k_x"),
        ([1e8; 2], [1e9, f64::INFINITY], None, 2, "shaft bending k_y"),
        ([1e8; 2], [1e9; 2], Some(0.0), 2, "housing"),
        ([1e8; 2], [1e9; 2], Some(f64::NAN), 2, "housing"),
        ([1e8; 2], [1e9; 2], None, 0, "bearings_per_gear"),
    ] {
        let e = ok(b, s, h, n).unwrap_err().to_string();
        assert!(e.contains(what) && e.contains(field), "{field}: {e}");
    }
}

/// A tapered set without preload keeps its clearance as given: with P_d = 30 µm a 1 N load moves
/// the ring across the clearance (|δ| > P_d/2) and one or two rollers carry it; with an
/// interference (P_d = −20 µm) every roller carries K_n (|P_d|/2 cos α)ⁿ at zero load. The
/// approach used to close any clearance exactly (zero end play), so P_d had no effect.
#[test]
fn tapered_clearance_without_preload_is_the_clearance_given() {
    let c = common::pipeline();
    for b in c.bearings.iter().filter(|b| b.kind == BearingKind::Tapered) {
        let mut v = b.clone();
        v.axial_preload_n = 0.0;
        v.diametral_clearance_m = 30e-6;
        for (model, s) in models(&v) {
            let p = s.solve_force([0.0, -1.0], 0.0, &v.name).unwrap();
            assert!(
                norm(p.displacement_m) > 15e-6 && p.loaded_rollers <= 2,
                "bearing '{}' ({model}): δ {:?} m with {} rollers for 30 µm clearance at 1 N",
                v.name,
                p.displacement_m,
                p.loaded_rollers
            );
        }
        v.diametral_clearance_m = -20e-6;
        let s = palmgren_set(&v);
        let ev = eval(&s, [0.0, 0.0], 0.0);
        let q0 = s.k_n * (10e-6 * s.contact_angle_rad.cos()).powf(s.exponent);
        for q in &ev.q {
            assert!((q / q0 - 1.0).abs() < 1e-12, "{} N, expected {q0} N", q);
        }
    }
}

/// The roller laws: dQ/dδ and the energy W (dW/dδ = Q) of `roller_law` against central
/// differences (1e-7 relative, h = 1e-6 δ on a smooth stretch: truncation ~1e-12, round-off
/// ~1e-10), Palmgren's K_n reproduces twice its contact approach at every load and length, the
/// ISO straight set is c_L δ^(10/9) exactly, and the ISO profile only removes load (Q_profiled ≤
/// Q_straight, → Q_straight at heavy load; drops ≥ 0, symmetric).
#[test]
fn roller_laws_are_consistent() {
    use gearfe_components::bearing::palmgren;
    let c = common::pipeline();
    for b in &c.bearings {
        let l = b.roller_effective_length_m;
        let k = palmgren::roller_stiffness_coefficient(l);
        for q in [1e-3, 1.0, 1e3, 1e6] {
            let d = 2.0 * palmgren::contact_approach_m(q, l);
            let back = k * d.powf(palmgren::LINE_EXPONENT);
            assert!(
                (back / q - 1.0).abs() < 1e-12,
                "{}: {back} for {q} N",
                b.name
            );
        }
        let straight = iso16281::iso_roller_set(b, false);
        let profiled = iso16281::iso_roller_set(b, true);
        let drops = &profiled.slice_drop_m;
        let nd = drops.len();
        for i in 0..nd {
            assert!(drops[i] >= 0.0 && (drops[i] - drops[nd - 1 - i]).abs() <= 1e-15);
        }
        for d in [1e-9, 1e-7, 3e-6, 1e-4] {
            let (q, _, _) = straight.roller_law(d);
            let cl = iso16281::roller_stiffness_si(l) * d.powf(10.0 / 9.0);
            assert!((q / cl - 1.0).abs() < 1e-12);
            for s in [&straight, &profiled, &palmgren_set(b)] {
                let (q, dq, _) = s.roller_law(d);
                let h = 1e-6 * d;
                let edge = s
                    .slice_drop_m
                    .iter()
                    .map(|x| (d - x).abs())
                    .fold(f64::INFINITY, f64::min);
                if edge < 10.0 * h {
                    continue;
                }
                let (qp, _, wp) = s.roller_law(d + h);
                let (qm, _, wm) = s.roller_law(d - h);
                assert!(
                    ((qp - qm) / (2.0 * h) - dq).abs() <= 1e-7 * dq,
                    "{}: dQ",
                    b.name
                );
                assert!(
                    ((wp - wm) / (2.0 * h) - q).abs() <= 1e-7 * q,
                    "{}: dW",
                    b.name
                );
            }
            assert!(profiled.roller_law(d).0 <= straight.roller_law(d).0);
        }
        let heavy = profiled.roller_law(1e-2).0 / straight.roller_law(1e-2).0;
        assert!(heavy > 0.99 && heavy <= 1.0, "{}: {heavy}", b.name);
    }
}
