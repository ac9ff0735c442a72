//! Modes exact at any stiffness ratio, rigid-body modes from the topology (issue 17 item 4).
//!
//! Source: the two-mass chain's characteristic equation
//! `m₁ m₂ λ² − (m₁ k₂ + m₂ (k₁ + k₂)) λ + k₁ k₂ = 0` (e.g. Rao, *Mechanical Vibrations*, 5th ed.,
//! §5.3), solved without cancellation; and the rig with near-rigid bearings against an
//! independently assembled and solved torsional model (the θ DOFs only, the dense path
//! `gearfe_lpm::solve`).
//! Goal: ω² to 1e-12 relative at stiffness ratios 1e-12 … 1e12 (a relative-accuracy solver is
//! limited by rounding only); the torsional modes of the rig with 1e20 N/m bearings (1e11 × the
//! mesh) to 1e-9 (the bearings' own perturbation is O(k_mesh/k_bearing) = 1e-11); exactly as many
//! 0 Hz modes as the springs' topology leaves free.
//! Models: built in the test (chain) and from `pipelines/paper_table6.toml` (the paper preset).

use gearfe_lpm::model::{Gear, Spring, SpringKind, DOFS_PER_GEAR, DOF_THETA, DOF_X};
use gearfe_lpm::{solve, solve_model, LpmFile, Model};
use std::f64::consts::PI;

fn paper() -> LpmFile {
    let path = format!(
        "{}/../../pipelines/paper_table6.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    LpmFile::load(std::path::Path::new(&path)).unwrap()
}

fn gear(name: &str, mass_kg: f64) -> Gear {
    Gear {
        name: name.into(),
        mass_kg,
        inertia_kg_m2: 1.0,
    }
}

fn x_spring(name: &str, k: f64, direction: Vec<(usize, f64)>) -> Spring {
    Spring {
        param: name.into(),
        value: k,
        factor: 1.0,
        direction,
        kind: SpringKind::Bearing {
            gear: 0,
            axis: DOF_X,
            count: 1,
        },
    }
}

/// Ground –k₁– m₁ –k₂– m₂ along x; y and θ of both gears free.
fn chain(m: (f64, f64), k: (f64, f64)) -> Model {
    let (x1, x2) = (DOF_X, DOFS_PER_GEAR + DOF_X);
    Model {
        gears: vec![gear("g1", m.0), gear("g2", m.1)],
        springs: vec![
            x_spring("k1", k.0, vec![(x1, 1.0)]),
            x_spring("k2", k.1, vec![(x1, -1.0), (x2, 1.0)]),
        ],
    }
}

/// The chain's ω² (small, large) from its characteristic equation, without cancellation.
fn chain_closed_form(m: (f64, f64), k: (f64, f64)) -> (f64, f64) {
    let a = m.0 * m.1;
    let b = m.0 * k.1 + m.1 * (k.0 + k.1);
    let c = k.0 * k.1;
    let root = b + (b * b - 4.0 * a * c).sqrt();
    (2.0 * c / root, root / (2.0 * a))
}

#[test]
fn two_mass_chain_closed_form_at_stiffness_ratios_up_to_1e12() {
    for m in [(1.0, 1.0), (2.5, 0.01), (0.01, 40.0)] {
        for e in -12..=12 {
            let k = (1e4, 1e4 * 10f64.powi(e));
            let modes = solve_model(&chain(m, k)).unwrap();
            let w2 = &modes.omega2;
            assert_eq!(w2[..4], [0.0; 4], "y and θ of both gears are free: {w2:?}");
            let (lo, hi) = chain_closed_form(m, k);
            for (got, want) in [(w2[4], lo), (w2[5], hi)] {
                assert!(
                    (got / want - 1.0).abs() < 1e-12,
                    "m {m:?}, k {k:?}: ω² {got:e}, closed form {want:e}"
                );
            }
        }
    }
}

/// The rig's θ DOFs alone: the springs' θ components (x and y held by rigid bearings), on the
/// dense eigensolver path.
fn torsional_reference(model: &Model) -> Vec<f64> {
    let n = model.gears.len();
    let theta = |dof: usize| (dof % DOFS_PER_GEAR == DOF_THETA).then_some(dof / DOFS_PER_GEAR);
    let mut k = faer::Mat::<f64>::zeros(n, n);
    for s in &model.springs {
        let v: Vec<(usize, f64)> = s
            .direction
            .iter()
            .filter_map(|&(d, c)| theta(d).map(|g| (g, c)))
            .collect();
        for &(i, a) in &v {
            for &(j, b) in &v {
                k[(i, j)] += s.k() * a * b;
            }
        }
    }
    let m = faer::Mat::<f64>::from_fn(n, n, |i, j| {
        if i == j {
            model.gears[i].inertia_kg_m2
        } else {
            0.0
        }
    });
    solve(&m, &k, 1e-9).unwrap().frequencies_hz
}

#[test]
fn rig_with_near_rigid_bearings_keeps_its_torsional_modes() {
    let mut p = paper();
    for b in &mut p.bearings {
        b.kx_n_per_m = 1e20;
        b.ky_n_per_m = 1e20;
    }
    let model = p.build().unwrap();
    let f = solve_model(&model).unwrap().frequencies_hz;
    let reference = torsional_reference(&model);
    assert_eq!(reference[0], 0.0, "the loop's free rotation");
    assert!(reference[1] > 100.0, "{reference:?}");
    assert_eq!(f[0], 0.0);
    assert!(
        f[1] > 0.0,
        "a genuine torsional mode must not be 0 Hz: {f:?}"
    );
    // The torsional modes are the lowest; the bearing modes are above 1e5 Hz.
    for (i, want) in reference.iter().enumerate().skip(1) {
        assert!(
            (f[i] / want - 1.0).abs() < 1e-9,
            "torsional mode {i}: {} Hz, reduced model {want} Hz",
            f[i]
        );
    }
    assert!(f[reference.len()] > 1e5, "{f:?}");
}

#[test]
fn rigid_mode_count_follows_the_topology() {
    let mut p = paper();
    let f = solve_model(&p.build().unwrap()).unwrap().frequencies_hz;
    assert_eq!(f.iter().filter(|&&x| x == 0.0).count(), 1, "{f:?}");
    assert!(f[1] > 1.0);
    // Without the shafts the two stages turn freely: two rotations.
    for s in &mut p.shafts {
        s.k_n_m_per_rad = 0.0;
    }
    let f = solve_model(&p.build().unwrap()).unwrap().frequencies_hz;
    assert_eq!(f[..2], [0.0, 0.0], "{f:?}");
    assert!(f[2] > 1.0, "{f:?}");
    // Soft shafts (1e-6 N·m/rad, 1e15 below the meshes) are elastic, not rigid.
    for s in &mut p.shafts {
        s.k_n_m_per_rad = 1e-6;
    }
    let f = solve_model(&p.build().unwrap()).unwrap().frequencies_hz;
    assert_eq!(f[0], 0.0);
    assert!(f[1] > 0.0 && f[1] < 1.0, "{f:?}");
}

#[test]
fn a_bad_spring_or_mass_is_an_error_naming_it() {
    let e = solve_model(&chain((1.0, 1.0), (1e4, f64::NAN)))
        .unwrap_err()
        .to_string();
    assert!(e.contains("spring `k2`"), "{e}");
    let e = solve_model(&chain((1.0, 1.0), (-1.0, 1.0)))
        .unwrap_err()
        .to_string();
    assert!(e.contains("spring `k1`") && e.contains("≥ 0"), "{e}");
    let e = solve_model(&chain((0.0, 1.0), (1.0, 1.0)))
        .unwrap_err()
        .to_string();
    assert!(e.contains("g1 x"), "{e}");
    // ω² beyond f64: an error, never an infinite or NaN frequency.
    let e = solve_model(&chain((1e-300, 1.0), (1e300, 1.0)))
        .unwrap_err()
        .to_string();
    assert!(e.contains("overflow") || e.contains("non-finite"), "{e}");
}

#[test]
fn the_old_relative_zero_tolerance_is_refused_with_the_reason() {
    let text = std::fs::read_to_string(format!(
        "{}/../../pipelines/paper_table6.toml",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap()
    .replacen("[model]\n", "[model]\nzero_tol_rel = 1e-9\n", 1);
    let e = LpmFile::parse(&text, "t.toml").unwrap_err().to_string();
    assert!(
        e.contains("t.toml") && e.contains("model.zero_tol_rel") && e.contains("remove the line"),
        "{e}"
    );
}

#[test]
fn a_missing_coupling_spring_frees_the_second_mass() {
    let modes = solve_model(&chain((1.0, 1.0), (4.0 * PI * PI, 0.0))).unwrap();
    // k₂ = 0 leaves g2 free in x too: five rigid modes and f = 1 Hz.
    assert_eq!(modes.frequencies_hz[..5], [0.0; 5]);
    assert!((modes.frequencies_hz[5] - 1.0).abs() < 1e-14);
}
