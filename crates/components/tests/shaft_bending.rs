//! Shaft bending at a gear seat by FE against a stepped Timoshenko beam.
//!
//! Source: Przemieniecki, *Theory of Matrix Structural Analysis* (1968) §5.6 (Timoshenko beam
//! element, exact for uniform segments), Cowper's κ = 6(1+ν)/(7+6ν) for a solid circle.
//! FE: every bearing seat a rigid radial pin (a distributing coupling whose reference point on
//! the axis is held in x and y: the seat's mean radial translation is zero, it is free to tilt
//! and ovalize — a rolling bearing's tilt stiffness is ~100× below the shaft's), the radial
//! force (100 N) on the gear seat's distributing coupling; deflection = the coupling's
//! translation (the seat's mean deflection). Beam: the same segments, pinned (v = 0) at each
//! bearing seat's centre, the force spread uniformly over the gear seat, mean deflection over
//! the seat.
//!
//! 1. Validation shaft `bending_validation` (tests/data, mesh `meshes/shafts/bending_validation.msh`,
//!    tet10, h = 6 mm): d 30 mm, 2 × 150 mm spans (span/d = 5), 2 mm wide seats. The FE is
//!    softer than the pinned Timoshenko beam (the load enters the 20 mm seat as a traction, and
//!    the steps at the seat add local flexibility a beam does not have). Goal 6 %, FE ≥ beam.
//! 2. The rig shafts, by the model `pipelines/components.toml` chooses (axisymmetric), at both
//!    gear seats (one factorization per harmonic with the torsion cases): the gear
//!    seat (20 mm) sits directly between two bearing seats, spans of about one diameter. Shear
//!    dominates there — the Euler–Bernoulli deflection is a third of the Timoshenko one — and
//!    the pinned Timoshenko beam matches the FE within a few %. Bound 8 %. (With every seat node
//!    held radially instead, the seats are clamped against tilt and the FE is much stiffer:
//!    that is a clamp, which a bearing is not.)
//!
//! Measured: `docs/results/shaft_torsion.md` (bending at the gear seats).

mod common;
use gearfe_components::meshes::Meshing;
use gearfe_components::shaft::beam::{stepped_beam_bending, stepped_beam_bending_at, SeatSupport};
use gearfe_components::shaft::bending::shaft_bending;
use gearfe_components::shaft::fe::shaft_run;
use gearfe_components::shaft::torsion::read_mesh;

#[test]
fn slender_shaft_deflection_matches_stepped_timoshenko_beam() {
    let c = common::validation();
    let s = c
        .shafts
        .iter()
        .find(|s| s.name == "bending_validation")
        .unwrap();
    let mesh = read_mesh(&c.path(&s.mesh)).unwrap();
    let all = shaft_bending(s, &mesh, &c.material).unwrap();
    let fe = all.seat(&s.load_seat).unwrap();
    let beam = stepped_beam_bending(s, &c.material, 16, SeatSupport::Centre).unwrap();
    let held = stepped_beam_bending(s, &c.material, 16, SeatSupport::Length).unwrap();
    let e = fe.deflection_m[0] / beam.timoshenko_m - 1.0;
    eprintln!(
        "validation: FE δx {:.5e} m, δy {:.5e} m; Timoshenko {:.5e} m ({:+.2} %), Euler–Bernoulli {:.5e} m",
        fe.deflection_m[0], fe.deflection_m[1], beam.timoshenko_m, 100.0 * e, beam.euler_bernoulli_m
    );
    assert!((fe.deflection_m[1] / fe.deflection_m[0] - 1.0).abs() < 1e-2);
    eprintln!("held-seat Timoshenko beam {:.5e} m", held.timoshenko_m);
    assert!(fe.deflection_m[0] > held.timoshenko_m);
    assert!(e > 0.0 && e < 0.06, "{:.2} %", 100.0 * e);
    let doc = "shaft_torsion";
    gearfe_quoted::number(doc, "bend_validation_pct", 100.0 * e);
    gearfe_quoted::number(
        doc,
        "bend_validation_eb",
        beam.euler_bernoulli_m / beam.timoshenko_m,
    );
}

#[test]
fn rig_shafts_gear_seat_bending_stiffness() {
    let c = common::pipeline();
    for s in &c.shafts {
        let all = shaft_run(&c, s, &Meshing::in_dir(&c.dir))
            .unwrap()
            .fe
            .bending;
        assert_eq!(all.seats.len(), 2, "both gear seats");
        for fe in &all.seats {
            let beam =
                stepped_beam_bending_at(s, &c.material, 16, &fe.seat, &|_| SeatSupport::Centre)
                    .unwrap();
            eprintln!(
                "{} at {}: FE δx {:.4e} m, δy {:.4e} m (k = {:.4e} N/m); Timoshenko {:.4e} m, Euler–Bernoulli {:.4e} m",
                s.name,
                fe.seat,
                fe.deflection_m[0],
                fe.deflection_m[1],
                fe.k_n_per_m[0],
                beam.timoshenko_m,
                beam.euler_bernoulli_m
            );
            assert!((fe.deflection_m[1] / fe.deflection_m[0] - 1.0).abs() < 1e-2);
            let e = fe.deflection_m[0] / beam.timoshenko_m - 1.0;
            eprintln!("    FE vs pinned Timoshenko {:+.2} %", 100.0 * e);
            assert!(
                e.abs() < 0.08,
                "{} at {}: {:+.2} %",
                s.name,
                fe.seat,
                100.0 * e
            );
            assert!(
                (fe.beam_timoshenko_n_per_m * beam.timoshenko_m / fe.force_n - 1.0).abs() < 1e-12
            );
            let [k, k_beam, pct, eb] = match fe.seat.as_str() {
                "gear3_seat" => ["bend_g3_k", "bend_g3_beam", "bend_g3_pct", "bend_g3_eb"],
                "gear1_seat" => ["bend_g1_k", "bend_g1_beam", "bend_g1_pct", "bend_g1_eb"],
                "gear4_seat" => ["bend_g4_k", "bend_g4_beam", "bend_g4_pct", "bend_g4_eb"],
                "gear2_seat" => ["bend_g2_k", "bend_g2_beam", "bend_g2_pct", "bend_g2_eb"],
                other => panic!("docs/results/shaft_torsion.md quotes no gear seat `{other}`"),
            };
            let doc = "shaft_torsion";
            gearfe_quoted::number(doc, k, fe.k_n_per_m[0]);
            gearfe_quoted::number(doc, k_beam, fe.beam_timoshenko_n_per_m);
            gearfe_quoted::number(doc, pct, 100.0 * e);
            gearfe_quoted::number(doc, eb, beam.euler_bernoulli_m / beam.timoshenko_m);
        }
    }
}
