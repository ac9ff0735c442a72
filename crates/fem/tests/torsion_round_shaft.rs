//! Straight round shaft in torsion against Saint-Venant / Coulomb theory.
//!
//! Source: Timoshenko & Goodier, *Theory of Elasticity*, §104: a circular shaft twists
//! without warping, θ = T L / (G J) with J = π R⁴ / 2.
//! Goal: twist within 0.5 % (the curved tet10 faces approximate the circle; the remaining error
//! is discretisation).
//! Mesh: `meshes/verification/shaft_tet10.msh` (gmsh, R = 0.02 m, L = 0.2 m, h = 8 mm).
//! BCs: face z = 0 fully clamped (exact: no warping, no axial motion in pure torsion);
//! torque T = 100 N·m about z as the shear traction τ = T r / J on z = L.
//! Measured: `twist = applied work / T` (the work-conjugate rotation), and the same twist
//! through a rigid coupling and through a distributing coupling at the shaft's end. The
//! measured errors are quoted in `docs/results/verification.md`, checked here.

mod common;
use common::*;
use gearfe_fem::post;
use gearfe_fem::{Analysis, CouplingKind, LoadCase, LoadKind, Model};

const T: f64 = 100.0;
const R: f64 = 0.02;
const L: f64 = 0.2;

fn exact_twist() -> f64 {
    T * L / (STEEL.shear_modulus() * std::f64::consts::PI * R.powi(4) / 2.0)
}

#[test]
fn round_shaft_twist_matches_tl_over_gj() {
    let mesh = mesh("verification/shaft_tet10.msh");
    let mut m = Model::new(&mesh, Analysis::Solid3d, STEEL, 1.0).unwrap();
    m.fix_group("fixed", &[0, 1, 2], None).unwrap();
    let mut case = LoadCase::new(&m);
    case.add(
        &m,
        "drive",
        LoadKind::Torque {
            torque: [0.0, 0.0, T],
            point: [0.0; 3],
        },
    )
    .unwrap();
    let u = solve_one(&m, &case);
    let work: f64 = case.applied[0].nodal.iter().map(|(d, f)| f * u[*d]).sum();
    let twist = work / T;
    let exact = exact_twist();
    eprintln!(
        "twist {twist:.6e} rad, T L / (G J) = {exact:.6e} rad ({:+.3} %)",
        100.0 * (twist / exact - 1.0)
    );
    assert!((twist / exact - 1.0).abs() < 0.005);

    // Reactions balance the load: no net force, a torque −T about z.
    let ku = post::internal_forces(&m, &u);
    let (_, r) = &post::reactions(&m, &ku, &case)[0];
    for c in 0..3 {
        assert!(r[c].abs() < 1e-9 * T / R, "reaction force {r:?}");
    }
    gearfe_quoted::number(
        "verification",
        "shaft_traction_pct",
        100.0 * (twist / exact - 1.0),
    );
}

/// Both couplings carry the torque to the end face; the rotation of the reference point equals
/// T L / (G J) too. The rigid coupling also stops the end face from warping — which a round
/// shaft does not do anyway, so both agree with theory (and the rigid one is the stiffer).
#[test]
fn coupled_torque_gives_the_same_twist() {
    let mesh = mesh("verification/shaft_tet10.msh");
    let exact = exact_twist();
    let mut twists = Vec::new();
    for kind in [CouplingKind::Rigid, CouplingKind::Distributing] {
        let mut m = Model::new(&mesh, Analysis::Solid3d, STEEL, 1.0).unwrap();
        m.fix_group("fixed", &[0, 1, 2], None).unwrap();
        let k = m.couple("end", "drive", kind, [0.0, 0.0, L]).unwrap();
        let mut case = LoadCase::new(&m);
        case.add(
            &m,
            "end",
            LoadKind::RefLoad {
                coupling: k,
                force: [0.0; 3],
                moment: [0.0, 0.0, T],
            },
        )
        .unwrap();
        let u = solve_one(&m, &case);
        let rz = u[m.ref_dof(k, 5)];
        eprintln!(
            "{kind:?}: θz = {rz:.6e} rad ({:+.3} %)",
            100.0 * (rz / exact - 1.0)
        );
        assert!((rz / exact - 1.0).abs() < 0.005, "{kind:?}");
        // No other motion of the reference point, beyond what the unstructured mesh's lack of
        // exact axial symmetry couples in (measured ~1e-6 of the twist).
        for c in 0..5 {
            let scale = if c < 3 { rz * R } else { rz };
            assert!(
                u[m.ref_dof(k, c)].abs() < 1e-5 * scale,
                "{kind:?} component {c}: {}",
                u[m.ref_dof(k, c)]
            );
        }
        let key = match kind {
            CouplingKind::Rigid => "shaft_rigid_pct",
            _ => "shaft_distributing_pct",
        };
        gearfe_quoted::number("verification", key, 100.0 * (rz / exact - 1.0));
        twists.push(rz);
    }
    assert!(
        twists[0] <= twists[1] * (1.0 + 1e-9),
        "rigid coupling should not be more flexible"
    );
}

/// A torque reacted through a fixed coupling instead of the clamped face gives the same twist
/// between the two ends, and the coupling's reaction moment balances the applied torque.
#[test]
fn torque_reacted_by_a_fixed_coupling() {
    let mesh = mesh("verification/shaft_tet10.msh");
    let mut m = Model::new(&mesh, Analysis::Solid3d, STEEL, 1.0).unwrap();
    let a = m
        .couple("seat_a", "fixed", CouplingKind::Distributing, [0.0; 3])
        .unwrap();
    m.fix_ref(a, &[0, 1, 2, 3, 4, 5]).unwrap();
    let b = m
        .couple("seat_b", "drive", CouplingKind::Distributing, [0.0, 0.0, L])
        .unwrap();
    let mut case = LoadCase::new(&m);
    case.add(
        &m,
        "seat_b",
        LoadKind::RefLoad {
            coupling: b,
            force: [0.0; 3],
            moment: [0.0, 0.0, T],
        },
    )
    .unwrap();
    let u = solve_one(&m, &case);
    let twist = u[m.ref_dof(b, 5)] - u[m.ref_dof(a, 5)];
    let exact = exact_twist();
    eprintln!(
        "twist between couplings {twist:.6e} ({:+.3} %)",
        100.0 * (twist / exact - 1.0)
    );
    assert!((twist / exact - 1.0).abs() < 0.005);
    let ku = post::internal_forces(&m, &u);
    let (f, mo) = post::coupling_reaction(&m, a, &ku, &case);
    assert!((mo[2] + T).abs() < 1e-6 * T, "reaction moment {mo:?}");
    assert!(
        f.iter().all(|v| v.abs() < 1e-6 * T / R),
        "reaction force {f:?}"
    );
    gearfe_quoted::number(
        "verification",
        "shaft_fixed_pct",
        100.0 * (twist / exact - 1.0),
    );
}
