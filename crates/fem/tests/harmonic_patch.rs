//! Fourier-harmonic axisymmetric elements (`gearfe_fem::harmonic`): rigid-body modes, patch
//! tests with elements touching the axis, and exact solutions of a uniform shaft.
//!
//! Sources: Zienkiewicz, Taylor & Zhu, *The Finite Element Method: Its Basis and Fundamentals*,
//! 7th ed., §9.3 (harmonic expansion, strains) and §10 (patch test, form A: the exact
//! constant-strain field satisfies every equation of the interior nodes); Timoshenko & Goodier,
//! *Theory of Elasticity*, §104 (θ = T L / (G J) of a round shaft, u_θ = θ(z) r exactly).
//! Goal: round-off (1e-10 relative), because each field below lies in the quad8 / tri6 space and
//! its integrands are polynomials the element's rules integrate exactly.
//! Mesh: a 2 × 2 patch r, z ∈ [0, 2] m with the middle corner moved to (1.1, 0.9) (distorted
//! straight-sided quad8, one quad split into two tri6), three corner nodes on the axis; and a
//! structured quad8 shaft R = 20 mm, L = 100 mm, 4 × 10 elements.
//! BCs: none for the patch tests (residuals of the free equations); the shaft's end faces are
//! ring couplings (`harmonic::Ring`), the one at z = 0 held.

use gearfe_fem::harmonic::system::apply_stiffness;
use gearfe_fem::harmonic::{HarmonicSystem, Ring, Section, U, V, W};
use gearfe_fem::{FemError, Material};
use gearfe_msh::ElementType;

const STEEL: Material = Material {
    youngs_modulus: 200e9,
    poisson_ratio: 0.3,
};

/// The 2 × 2 patch (its middle corner moved when `distorted`) and which of its nodes lie on the
/// solid's outer boundary.
fn patch(distorted: bool) -> (Section, Vec<bool>) {
    // Corner grid (i along r, j along z).
    let corner = |i: usize, j: usize| -> [f64; 2] {
        if distorted && (i, j) == (1, 1) {
            [1.1, 0.9]
        } else {
            [i as f64, j as f64]
        }
    };
    let mut nodes: Vec<[f64; 2]> = Vec::new();
    let mut id = std::collections::HashMap::new();
    let mut node = |key: (usize, usize, usize, usize), x: [f64; 2]| -> usize {
        let k = if (key.0, key.1) <= (key.2, key.3) {
            key
        } else {
            (key.2, key.3, key.0, key.1)
        };
        *id.entry(k).or_insert_with(|| {
            nodes.push(x);
            nodes.len() - 1
        })
    };
    let mut elements = Vec::new();
    for j in 0..2 {
        for i in 0..2 {
            let c = [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)];
            let cx: Vec<[f64; 2]> = c.iter().map(|&(a, b)| corner(a, b)).collect();
            let cn: Vec<usize> = c
                .iter()
                .zip(&cx)
                .map(|(&(a, b), &x)| node((a, b, a, b), x))
                .collect();
            let mid = |p: usize, q: usize, node: &mut dyn FnMut(_, _) -> usize| {
                let x = [0.5 * (cx[p][0] + cx[q][0]), 0.5 * (cx[p][1] + cx[q][1])];
                node((c[p].0, c[p].1, c[q].0, c[q].1), x)
            };
            if (i, j) == (1, 1) {
                // Two tri6: (0, 1, 2) and (0, 2, 3).
                let m01 = mid(0, 1, &mut node);
                let m12 = mid(1, 2, &mut node);
                let m02 = mid(0, 2, &mut node);
                let m23 = mid(2, 3, &mut node);
                let m30 = mid(3, 0, &mut node);
                elements.push((ElementType::Tri6, vec![cn[0], cn[1], cn[2], m01, m12, m02]));
                elements.push((ElementType::Tri6, vec![cn[0], cn[2], cn[3], m02, m23, m30]));
            } else {
                let m: Vec<usize> = [(0, 1), (1, 2), (2, 3), (3, 0)]
                    .iter()
                    .map(|&(p, q)| mid(p, q, &mut node))
                    .collect();
                elements.push((
                    ElementType::Quad8,
                    vec![cn[0], cn[1], cn[2], cn[3], m[0], m[1], m[2], m[3]],
                ));
            }
        }
    }
    let outer: Vec<bool> = nodes
        .iter()
        .map(|x| x[1] < 1e-12 || x[1] > 2.0 - 1e-12 || x[0] > 2.0 - 1e-12)
        .collect();
    (Section::new(nodes, elements, "patch").unwrap(), outer)
}

fn field(s: &Section, f: impl Fn(f64, f64) -> [f64; 3]) -> Vec<f64> {
    s.nodes
        .iter()
        .flat_map(|&[r, z]| f(r, z))
        .collect::<Vec<f64>>()
}

fn norm(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |a, x| a.max(x.abs()))
}

/// The residuals of the free equations of interior and axis nodes for harmonic `n`: on the axis
/// n = 0 leaves W free, n = 1 the combination U − V (V = −U there).
fn interior_residual(s: &Section, outer: &[bool], n: u32, r: &[f64]) -> f64 {
    let mut worst: f64 = 0.0;
    for i in 0..s.nodes.len() {
        if outer[i] {
            continue;
        }
        let g = &r[3 * i..3 * i + 3];
        let free: Vec<f64> = match (s.on_axis(i), n) {
            (false, _) => g.to_vec(),
            (true, 0) => vec![g[W]],
            (true, 1) => vec![g[U] - g[V]],
            _ => vec![],
        };
        worst = free.iter().fold(worst, |a, x| a.max(x.abs()));
    }
    worst
}

/// Rigid-body modes of harmonics 0 and 1 ([`gearfe_fem::harmonic`]) strain nothing: K R = 0 to
/// round-off relative to K applied to a strain field of the same size.
#[test]
fn rigid_body_modes_of_each_harmonic_have_zero_energy() {
    let (s, _) = patch(true);
    let scale =
        |n: u32| norm(&apply_stiffness(&s, &STEEL, n, &field(&s, |r, z| [r, z, r * z])).unwrap());
    for (n, name, q) in [
        (0, "axial translation", field(&s, |_, _| [0.0, 0.0, 1.0])),
        (0, "rotation about z", field(&s, |r, _| [0.0, r, 0.0])),
        (1, "translation along x", field(&s, |_, _| [1.0, -1.0, 0.0])),
        (1, "rotation about y", field(&s, |r, z| [z, -z, -r])),
    ] {
        let kq = norm(&apply_stiffness(&s, &STEEL, n, &q).unwrap());
        let rel = kq / scale(n);
        eprintln!("harmonic {n}, {name}: |K R| / |K S| = {rel:.2e}");
        assert!(rel < 1e-13, "harmonic {n}, {name}: {rel:e}");
    }
}

/// Patch test form A: the exact fields of constant stress satisfy every interior and axis
/// equation of the distorted patch; Saint-Venant torsion u_θ = c r z (linear stress, a
/// quadratic field: in the quad8 space of affine elements only) that of the undistorted one.
#[test]
fn constant_strain_fields_pass_the_patch_test_with_elements_on_the_axis() {
    let (a, b, c, g) = (1e-3, -2e-3, 3e-3, 4e-3);
    let f = |s: &Section, n: u32| -> Vec<(u32, &str, Vec<f64>)> {
        let all = vec![
            (
                0,
                "ε_r = ε_θ = a, ε_z = b",
                field(s, |r, z| [a * r, 0.0, b * z]),
            ),
            (1, "u_z = g x", field(s, |r, _| [0.0, 0.0, g * r])),
            (1, "u_x = g z", field(s, |_, z| [g * z, -g * z, 0.0])),
            (
                0,
                "torsion u_θ = c r z",
                field(s, |r, z| [0.0, c * r * z, 0.0]),
            ),
        ];
        all.into_iter().take(n as usize).collect()
    };
    for distorted in [true, false] {
        let (s, outer) = patch(distorted);
        let cases = f(&s, if distorted { 3 } else { 4 });
        for (n, name, q) in cases {
            let k = apply_stiffness(&s, &STEEL, n, &q).unwrap();
            let rel = interior_residual(&s, &outer, n, &k) / norm(&k);
            eprintln!(
                "harmonic {n}, {name} (distorted {distorted}): interior residual / |K q| = {rel:.2e}"
            );
            assert!(rel < 1e-12, "harmonic {n}, {name}: {rel:e}");
        }
    }
}

/// A structured quad8 mesh of r ∈ [0, R], z ∈ [0, L], `nr × nz` elements, with the line3 edges
/// of the end faces (z = 0, z = L).
fn cylinder(rr: f64, l: f64, nr: usize, nz: usize) -> (Section, Vec<Vec<usize>>, Vec<Vec<usize>>) {
    let (cr, cz) = (2 * nr + 1, 2 * nz + 1);
    let mut idx = vec![usize::MAX; cr * cz];
    let mut nodes = Vec::new();
    for j in 0..cz {
        for i in 0..cr {
            if i % 2 == 1 && j % 2 == 1 {
                continue;
            }
            idx[j * cr + i] = nodes.len();
            nodes.push([
                rr * i as f64 / (cr - 1) as f64,
                l * j as f64 / (cz - 1) as f64,
            ]);
        }
    }
    let at = |i: usize, j: usize| idx[j * cr + i];
    let mut el = Vec::new();
    for j in 0..nz {
        for i in 0..nr {
            let (i0, j0) = (2 * i, 2 * j);
            el.push((
                ElementType::Quad8,
                vec![
                    at(i0, j0),
                    at(i0 + 2, j0),
                    at(i0 + 2, j0 + 2),
                    at(i0, j0 + 2),
                    at(i0 + 1, j0),
                    at(i0 + 2, j0 + 1),
                    at(i0 + 1, j0 + 2),
                    at(i0, j0 + 1),
                ],
            ));
        }
    }
    let face = |j: usize| -> Vec<Vec<usize>> {
        (0..nr)
            .map(|i| vec![at(2 * i, j), at(2 * i + 2, j), at(2 * i + 1, j)])
            .collect()
    };
    let (f0, f1) = (face(0), face(cz - 1));
    (Section::new(nodes, el, "cylinder").unwrap(), f0, f1)
}

/// Uniform round shaft, end faces on ring couplings: twist T L / (G J) and axial shortening
/// F L / (E A) to round-off (u_θ = θ z r / L and the uniaxial field lie in the element space,
/// and the couplings' loads are the consistent loads of the exact tractions).
#[test]
fn uniform_shaft_twist_is_tl_over_gj_to_round_off() {
    let (rr, l) = (0.02, 0.1);
    let (s, f0, f1) = cylinder(rr, l, 4, 10);
    let (a, b) = (
        Ring::new(&s, &f0, "end_0").unwrap(),
        Ring::new(&s, &f1, "end_1").unwrap(),
    );
    let (t, f) = (100.0, 1000.0);
    let tors = HarmonicSystem::new(&s, &STEEL, 0, &[V]).unwrap();
    let q = tors
        .solve(&[b.twist().load(t, tors.n_full())], &[a.twist()])
        .unwrap()
        .remove(0);
    let j = std::f64::consts::PI * rr.powi(4) / 2.0;
    let exact = t * l / (STEEL.shear_modulus() * j);
    let th = b.twist().apply(&q) - a.twist().apply(&q);
    let e = th / exact - 1.0;
    eprintln!("uniform shaft: twist {th:.12e} rad, T L/(G J) {exact:.12e} ({e:+.1e})");
    assert!(e.abs() < 1e-10, "{e:e}");
    let ax = HarmonicSystem::new(&s, &STEEL, 0, &[U, W]).unwrap();
    let q = ax
        .solve(&[b.axial().load(f, ax.n_full())], &[a.axial()])
        .unwrap()
        .remove(0);
    let exact = f * l / (STEEL.youngs_modulus * std::f64::consts::PI * rr * rr);
    let d = b.axial().apply(&q) - a.axial().apply(&q);
    let e = d / exact - 1.0;
    eprintln!("uniform shaft: elongation {d:.12e} m, F L/(E A) {exact:.12e} ({e:+.1e})");
    assert!(e.abs() < 1e-10, "{e:e}");
}

/// Bad input: a half-section crossing the axis, held components that leave a rigid-body mode
/// free, harmonic 1 on a subset of the components.
#[test]
fn bad_sections_and_supports_are_errors_that_say_why() {
    let e = Section::new(
        vec![[-0.01, 0.0], [0.01, 0.0], [0.01, 0.01], [-0.01, 0.01]],
        vec![(ElementType::Quad4, vec![0, 1, 2, 3])],
        "shaft 'x'",
    )
    .unwrap_err();
    let msg = e.to_string();
    assert!(
        msg.contains("shaft 'x'") && msg.contains("crosses the axis"),
        "{msg}"
    );
    let (s, f0, _) = cylinder(0.02, 0.1, 2, 4);
    let a = Ring::new(&s, &f0, "end_0").unwrap();
    let sys = HarmonicSystem::new(&s, &STEEL, 1, &[U, V, W]).unwrap();
    let err = sys
        .solve(&[a.lateral(0.0).load(1.0, sys.n_full())], &[a.lateral(0.0)])
        .unwrap_err();
    assert!(err.to_string().contains("rigid-body mode free"), "{err}");
    let err = HarmonicSystem::new(&s, &STEEL, 1, &[V]).err().unwrap();
    assert!(matches!(err, FemError::Input(_)), "{err}");
}
