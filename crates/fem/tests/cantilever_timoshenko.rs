//! Cantilever with an end shear load against Timoshenko beam theory.
//!
//! Source: S. P. Timoshenko & J. M. Gere, *Mechanics of Materials*: tip deflection of a
//! cantilever with shear deformation, δ = P L³ / (3 E I) + P L / (κ G A), with Cowper's (1966)
//! shear coefficient for a rectangle κ = 10(1+ν)/(12+11ν).
//! Goal: tet10 within 1 % of δ on the finest committed mesh, monotone convergence over three
//! meshes, and tet4 on the same vertices visibly too stiff (shear locking), by a documented
//! amount.
//! Mesh: `meshes/verification/cantilever_tet10_h{05,033,025}.msh` (gmsh, L = 1 m, section
//! 0.1 × 0.1 m, element size h = 0.05, 0.033, 0.025 m).
//! BCs: face x = 0 fully clamped; total force P = 1000 N in −y spread uniformly on x = L.
//! Measured: the area-weighted mean y-displacement of the loaded face.
//!
//! The fully clamped face also stops the Poisson contraction at the root, which beam theory
//! ignores; at L/h = 10 that stiffens the 3-D answer by a few tenths of a percent, which is why
//! the tolerance is 1 % and not tighter. The measured errors are quoted in
//! `docs/results/verification.md`, checked here.

mod common;
use common::*;
use gearfe_fem::{post, Analysis, LoadCase, LoadKind, Model};
use gearfe_msh::{ElementType, Mesh};

const P: f64 = 1000.0;

fn timoshenko() -> f64 {
    let (l, b, h): (f64, f64, f64) = (1.0, 0.1, 0.1);
    let (e, nu) = (STEEL.youngs_modulus, STEEL.poisson_ratio);
    let i = b * h * h * h / 12.0;
    let kappa = 10.0 * (1.0 + nu) / (12.0 + 11.0 * nu);
    P * l.powi(3) / (3.0 * e * i) + P * l / (kappa * STEEL.shear_modulus() * b * h)
}

fn tip_deflection(mesh: &Mesh) -> f64 {
    let mut m = Model::new(mesh, Analysis::Solid3d, STEEL, 1.0).unwrap();
    m.fix_group("clamp", &[0, 1, 2], None).unwrap();
    let mut case = LoadCase::new(&m);
    case.add(&m, "tip", LoadKind::Force([0.0, -P, 0.0]))
        .unwrap();
    let u = solve_one(&m, &case);
    -post::group_mean_displacement(&m, "tip", &u).unwrap().0[1]
}

/// The same vertices as linear elements: tet10 → tet4, tri6 → tri3 (mid-edge nodes unused).
fn linearised(mesh: &Mesh) -> Mesh {
    let mut m = mesh.clone();
    for e in &mut m.elements {
        let (kind, n) = match e.kind {
            ElementType::Tet10 => (ElementType::Tet4, 4),
            ElementType::Tri6 => (ElementType::Tri3, 3),
            ElementType::Line3 => (ElementType::Line2, 2),
            k => (k, k.num_nodes()),
        };
        e.kind = kind;
        e.nodes.truncate(n);
    }
    m
}

#[test]
fn cantilever_tet10_converges_to_timoshenko_and_tet4_locks() {
    let exact = timoshenko();
    let levels = ["h05", "h033", "h025"];
    let d: Vec<f64> = levels
        .iter()
        .map(|l| tip_deflection(&mesh(&format!("verification/cantilever_tet10_{l}.msh"))))
        .collect();
    for (l, v) in levels.iter().zip(&d) {
        eprintln!(
            "tet10 {l}: δ = {v:.6e} m, {:+.3} % of Timoshenko {exact:.6e}",
            100.0 * (v / exact - 1.0)
        );
    }
    // Displacement-based elements converge from below (the FE model is too stiff): monotone
    // increase, with shrinking increments. The limit sits a little under beam theory, the
    // clamped root's restraint of the Poisson contraction.
    assert!(d[0] < d[1] && d[1] < d[2], "not monotone: {d:?}");
    assert!(d[2] - d[1] < d[1] - d[0], "increments do not shrink: {d:?}");
    let err = (d[2] / exact - 1.0).abs();
    assert!(
        err < 0.01,
        "finest tet10 {:.6e} vs Timoshenko {exact:.6e}: {:.3} %",
        d[2],
        100.0 * err
    );

    let coarse = mesh("verification/cantilever_tet10_h05.msh");
    let t4 = tip_deflection(&linearised(&coarse));
    eprintln!(
        "tet4 on the h05 vertices: δ = {t4:.6e} m = {:.1} % of Timoshenko",
        100.0 * t4 / exact
    );
    // Linear tetrahedra lock in bending: with 2 elements through the depth they deliver less
    // than 70 % of the deflection, the tet10 on the same mesh over 97 %.
    assert!(t4 < 0.7 * exact, "tet4 unexpectedly flexible: {t4:.6e}");
    assert!(d[0] > 0.97 * exact);
    let errs: Vec<f64> = d.iter().map(|v| 100.0 * (v / exact - 1.0)).collect();
    gearfe_quoted::numbers("verification", "cantilever_tet10_pct", &errs);
    gearfe_quoted::number("verification", "cantilever_tet4_pct", 100.0 * t4 / exact);
}
