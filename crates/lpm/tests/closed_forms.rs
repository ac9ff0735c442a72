//! Physics checks against independent answers: closed forms, eigen-residuals, finite differences.

use gearfe_lpm::energy::{energy_shares, mode_name};
use gearfe_lpm::sensitivity::frequency_sensitivities;
use gearfe_lpm::{solve, solve_model, LpmFile};
use std::f64::consts::PI;

fn pipeline(name: &str) -> LpmFile {
    let path = format!("{}/../../pipelines/{name}", env!("CARGO_MANIFEST_DIR"));
    LpmFile::load(std::path::Path::new(&path)).unwrap()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

const ONE_GEAR: &str = r#"
[model]
name = "one gear"
helix_cos_power = 2
lever_radius = "pitch"
inertia = "given"
[[gears]]
name = "g"
mass_kg = 2.5
inertia_kg_m2 = 0.01
pitch_diameter_m = 0.1
[[bearings]]
name = "b"
gear = "g"
count = 3
kx_n_per_m = 2.0e8
ky_n_per_m = 5.0e8
"#;

/// One gear on n bearings: f = sqrt(n k / m) / 2π in x and y, θ free (0 Hz). Only rounding
/// separates the two, so 1e-12 relative.
#[test]
fn single_gear_on_bearings() {
    let p = LpmFile::parse(ONE_GEAR, "inline").unwrap();
    let model = p.build().unwrap();
    let modes = solve_model(&model).unwrap();
    let f = &modes.frequencies_hz;
    assert_eq!(f[0], 0.0);
    assert!(rel(f[1], (3.0 * 2.0e8 / 2.5_f64).sqrt() / (2.0 * PI)) < 1e-12);
    assert!(rel(f[2], (3.0 * 5.0e8 / 2.5_f64).sqrt() / (2.0 * PI)) < 1e-12);
    let e = energy_shares(&model, &modes);
    assert_eq!(mode_name(&model, &e[1]), "g bearing, x");
    assert_eq!(mode_name(&model, &e[2]), "g bearing, y");
    assert_eq!(mode_name(&model, &e[0]), "rigid-body rotation");
}

/// Single pair with (nearly) rigid bearings: ω² = k (r1²/J1 + r2²/J2) for the mesh mode. The
/// bearings are set 1e8 × stiffer than the mesh, which perturbs ω² by O(k_mesh/k_bearing) ≈ 1e-8;
/// tolerance 1e-6.
#[test]
fn single_pair_rigid_bearings_matches_torsional_closed_form() {
    let mut p = pipeline("single_stage.toml");
    for b in &mut p.bearings {
        b.kx_n_per_m = 4.0e16;
        b.ky_n_per_m = 4.0e16;
    }
    let model = p.build().unwrap();
    let modes = solve_model(&model).unwrap();
    let (g1, g2) = (&p.gears[0], &p.gears[1]);
    let (r1, r2) = (p.lever_arm(g1, &p.meshes[0]), p.lever_arm(g2, &p.meshes[0]));
    let (j1, j2) = (p.inertia_of(g1).unwrap(), p.inertia_of(g2).unwrap());
    let k = p.meshes[0].k_n_per_m;
    let f_closed = (k * (r1 * r1 / j1 + r2 * r2 / j2)).sqrt() / (2.0 * PI);
    assert_eq!(modes.frequencies_hz[0], 0.0);
    assert!(
        rel(modes.frequencies_hz[1], f_closed) < 1e-6,
        "{} vs {f_closed}",
        modes.frequencies_hz[1]
    );
    let e = energy_shares(&model, &modes);
    assert_eq!(mode_name(&model, &e[1]), "stage1 mesh / torsional");
}

/// Three-stage chain, rigid bearings, stages 2 and 3 and both shafts 1e6 × stiffer than stage 1:
/// everything behind g2 rotates as one body, so the lowest elastic mode is a two-inertia mesh
/// mode with the downstream inertia reflected to g2,
/// `J_eq = J2 + J3 + (r3/r4)²(J4 + J5) + (r3/r4)²(r5/r6)² J6`, `ω² = k1 (r1²/J1 + r2²/J_eq)`.
/// Residual coupling is O(1e-6); tolerance 1e-4.
#[test]
fn three_stage_reflected_inertia() {
    let mut p = pipeline("three_stage.toml");
    for b in &mut p.bearings {
        b.kx_n_per_m = 1e18;
        b.ky_n_per_m = 1e18;
    }
    p.meshes[1].k_n_per_m = 1e14;
    p.meshes[2].k_n_per_m = 1e14;
    for s in &mut p.shafts {
        s.k_n_m_per_rad = 1e11;
    }
    let model = p.build().unwrap();
    let modes = solve_model(&model).unwrap();
    let r = |g: usize, m: usize| p.lever_arm(&p.gears[g], &p.meshes[m]);
    let j: Vec<f64> = p.gears.iter().map(|g| p.inertia_of(g).unwrap()).collect();
    let a = r(2, 1) / r(3, 1);
    let b = r(4, 2) / r(5, 2);
    let j_eq = j[1] + j[2] + a * a * (j[3] + j[4]) + a * a * b * b * j[5];
    let k1 = p.meshes[0].k_n_per_m * (15.0_f64.to_radians().cos().powi(2));
    let f_closed = (k1 * (r(0, 0).powi(2) / j[0] + r(1, 0).powi(2) / j_eq)).sqrt() / (2.0 * PI);
    assert_eq!(modes.frequencies_hz[0], 0.0);
    assert!(
        rel(modes.frequencies_hz[1], f_closed) < 1e-4,
        "{} vs {f_closed}",
        modes.frequencies_hz[1]
    );
}

/// The real three-stage file: exactly one rigid mode, whose shape follows the kinematics of eq 21
/// (θ_mate = θ_gear · r_gear / r_mate, shafts rigid-body): a check independent of the solver.
#[test]
fn three_stage_rigid_mode_is_kinematic() {
    let p = pipeline("three_stage.toml");
    let model = p.build().unwrap();
    let modes = solve_model(&model).unwrap();
    assert_eq!(modes.frequencies_hz[0], 0.0);
    assert!(modes.frequencies_hz[1] > 1.0);
    let q = &modes.shapes[0];
    let th = |g: usize| q[3 * g + 2];
    let r = |g: usize, m: usize| p.lever_arm(&p.gears[g], &p.meshes[m]);
    assert!(rel(th(1), th(0) * r(0, 0) / r(1, 0)) < 1e-8);
    assert!(rel(th(2), th(1)) < 1e-8);
    assert!(rel(th(3), th(2) * r(2, 1) / r(3, 1)) < 1e-8);
    assert!(rel(th(5), th(4) * r(4, 2) / r(5, 2)) < 1e-8);
    for g in 0..6 {
        assert!(q[3 * g].abs() < 1e-9 && q[3 * g + 1].abs() < 1e-9);
    }
}

/// A full (non-diagonal) SPD mass matrix: residual ‖Kq − ω²Mq‖ and QᵀMQ = I to 1e-9 (relative to
/// ‖K‖ and 1), which checks the Cholesky reduction independently of any closed form.
#[test]
fn generalized_problem_with_full_mass_matrix() {
    let n = 5;
    let m = faer::Mat::from_fn(n, n, |i, j| {
        if i == j {
            2.0 + i as f64
        } else {
            0.3 / (1.0 + (i + j) as f64)
        }
    });
    let k = faer::Mat::from_fn(n, n, |i, j| {
        let d = if i == j {
            4.0
        } else if i.abs_diff(j) == 1 {
            -2.0
        } else {
            0.0
        };
        d * 1e6 * if i == 0 && j == 0 { 0.5 } else { 1.0 }
    });
    let modes = solve(&m, &k, 1e-9).unwrap();
    for (a, qa) in modes.shapes.iter().enumerate() {
        for i in 0..n {
            let kq: f64 = (0..n).map(|j| k[(i, j)] * qa[j]).sum();
            let mq: f64 = (0..n).map(|j| m[(i, j)] * qa[j]).sum();
            assert!((kq - modes.omega2[a] * mq).abs() < 1e-9 * 4e6);
        }
        for (b, qb) in modes.shapes.iter().enumerate() {
            let qmq: f64 = (0..n)
                .map(|i| (0..n).map(|j| qa[i] * m[(i, j)] * qb[j]).sum::<f64>())
                .sum();
            assert!((qmq - if a == b { 1.0 } else { 0.0 }).abs() < 1e-9);
        }
    }
    assert!(modes.frequencies_hz.windows(2).all(|w| w[0] <= w[1]));
}

/// Energy shares sum to 1 per mode (kinetic always, strain for elastic modes), paper preset names.
#[test]
fn energy_shares_sum_to_one_and_name_paper_modes() {
    let p = pipeline("paper_table6.toml");
    let model = p.build().unwrap();
    let modes = solve_model(&model).unwrap();
    let e = energy_shares(&model, &modes);
    for (i, m) in e.iter().enumerate() {
        assert!((m.kinetic.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        if i > 0 {
            assert!((m.strain.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        }
    }
    let names: Vec<String> = e.iter().map(|m| mode_name(&model, m)).collect();
    println!("{names:#?}");
    assert_eq!(names[0], "rigid-body rotation");
    assert!(
        names[1].starts_with("stage2 mesh / torsional")
            || names[1].starts_with("stage1 mesh / torsional")
    );
    assert_eq!(names[2], "g4 bearing, x");
    assert!(names[11].starts_with("shaft1 shaft / torsional"));
}

/// ∂f/∂p from mode shapes vs central differences, h = 1e-4 p. Compared as log-sensitivities
/// ∂ln f/∂ln p (dimensionless, ≤ 0.5): truncation O(h²) ≈ 1e-8, rounding ≈ ε·λmax/λ/h ≈ 1e-9 for
/// mode 2; tolerance 1e-6 absolute. Modes 2–12 are simple (closest pair 1 % apart).
#[test]
fn sensitivities_match_central_differences() {
    let p = pipeline("paper_table6.toml");
    let model = p.build().unwrap();
    let modes = solve_model(&model).unwrap();
    let sens = frequency_sensitivities(&model, &modes);
    for (j, name) in model.param_names().iter().enumerate() {
        let p0 = model.param(name).unwrap();
        let h = 1e-4 * p0;
        let f_at = |v: f64| {
            let mut m = model.clone();
            m.set_param(name, v);
            solve_model(&m).unwrap().frequencies_hz
        };
        let (fp, fm) = (f_at(p0 + h), f_at(p0 - h));
        for i in 1..12 {
            let fd = (fp[i] - fm[i]) / (2.0 * h);
            let f = modes.frequencies_hz[i];
            let (a, b) = (sens[i][j] * p0 / f, fd * p0 / f);
            assert!(
                (a - b).abs() < 1e-6,
                "mode {} param {name}: analytic {a} fd {b}",
                i + 1
            );
        }
    }
    // Shares: Σ_j p_j ∂f/∂p_j = f/2 (f² is homogeneous of degree 1 in the stiffnesses).
    #[allow(clippy::needless_range_loop)]
    for i in 1..12 {
        let s: f64 = model
            .param_names()
            .iter()
            .enumerate()
            .map(|(j, n)| sens[i][j] * model.param(n).unwrap())
            .sum();
        assert!(rel(s, modes.frequencies_hz[i] / 2.0) < 1e-10);
    }
}
