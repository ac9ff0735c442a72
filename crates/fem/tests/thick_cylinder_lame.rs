//! Thick-walled cylinder under internal pressure, plane strain, against Lamé.
//!
//! Source: Timoshenko & Goodier, *Theory of Elasticity*, §28 (Lamé 1852): plane strain,
//! u_r(r) = (1+ν) p a² / (E (b²−a²)) · [(1−2ν) r + b²/r].
//! Goal: tri6 radial displacement within 0.1 % at every node of the bore and the outer surface.
//! Mesh: `meshes/verification/thick_cylinder_tri6.msh`, a quarter annulus a = 0.05 m,
//! b = 0.1 m, h = 10 mm (gmsh; second-order nodes on the arcs).
//! BCs: symmetry (u_y = 0 on y = 0, u_x = 0 on x = 0), pressure p = 100 MPa on the bore.
//! The measured errors are quoted in `docs/results/verification.md`, checked here.

mod common;
use common::*;
use gearfe_fem::{post, Analysis, LoadCase, LoadKind, Model};

const A: f64 = 0.05;
const B: f64 = 0.1;
const P: f64 = 100e6;

fn lame_ur(r: f64) -> f64 {
    let (e, nu) = (STEEL.youngs_modulus, STEEL.poisson_ratio);
    (1.0 + nu) * P * A * A / (e * (B * B - A * A)) * ((1.0 - 2.0 * nu) * r + B * B / r)
}

fn run(file: &str, thickness: f64) -> (f64, f64) {
    let mesh = mesh(file);
    let mut m = Model::new(&mesh, Analysis::PlaneStrain, STEEL, thickness).unwrap();
    m.fix_group("sym_x", &[1], None).unwrap();
    m.fix_group("sym_y", &[0], None).unwrap();
    let mut case = LoadCase::new(&m);
    case.add(&m, "bore", LoadKind::Pressure(P)).unwrap();
    let u = solve_one(&m, &case);
    let mut worst: f64 = 0.0;
    for g in ["bore", "outer"] {
        let grp = m.group(g, &[1], "check").unwrap();
        for n in m.group_nodes(grp).unwrap() {
            let x = mesh.nodes[n];
            let r = x[0].hypot(x[1]);
            let ur = (u[m.node_dof(n, 0)] * x[0] + u[m.node_dof(n, 1)] * x[1]) / r;
            worst = worst.max((ur / lame_ur(r) - 1.0).abs());
        }
    }
    // Equilibrium: the symmetry reactions balance the pressure's resultant p·a·t per direction.
    let ku = post::internal_forces(&m, &u);
    let reac = post::reactions(&m, &ku, &case);
    let fy: f64 = reac.iter().map(|(_, r)| r[1]).sum();
    let total_y: f64 = case.f.iter().skip(1).step_by(2).sum();
    assert!(
        (fy + total_y).abs() < 1e-9 * P * A * thickness,
        "y equilibrium: {fy} vs {total_y}"
    );
    assert!(
        (total_y - P * A * thickness).abs() < 1e-3 * P * A * thickness,
        "pressure resultant {total_y}"
    );
    (worst, u.iter().fold(0.0, |a: f64, b| a.max(b.abs())))
}

#[test]
fn thick_cylinder_plane_strain_matches_lame() {
    let (coarse, _) = run("verification/thick_cylinder_tri6.msh", 1.0);
    let (fine, _) = run("verification/thick_cylinder_tri6_fine.msh", 1.0);
    eprintln!(
        "max relative error of u_r: h = 10 mm {:.2e}, h = 5 mm {:.2e}",
        coarse, fine
    );
    assert!(coarse < 1e-3, "coarse: {coarse:.3e}");
    assert!(fine < coarse, "no convergence: {coarse:.3e} -> {fine:.3e}");
    gearfe_quoted::numbers("verification", "lame_ur_err", &[coarse, fine]);
}

/// Plane strain displacements do not depend on the thickness (loads and stiffness scale alike).
#[test]
fn plane_strain_is_thickness_independent() {
    let (_, u1) = run("verification/thick_cylinder_tri6.msh", 1.0);
    let (_, u2) = run("verification/thick_cylinder_tri6.msh", 0.02);
    assert!((u1 / u2 - 1.0).abs() < 1e-10);
}
