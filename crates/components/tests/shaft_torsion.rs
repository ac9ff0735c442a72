//! Shaft torsion by FE against Saint-Venant torsion of a stepped round shaft.
//!
//! Source: Timoshenko & Goodier, *Theory of Elasticity*, §104: θ = Σ T L_i / (G J_i),
//! J = π d⁴/32, for a shaft whose sections stay plane (true for round sections away from a
//! step).
//! Validation shaft (`tests/data/stepped_validation.toml`, mesh `meshes/shafts/stepped_validation.msh`,
//! tet10, h = 5 mm): d 30 mm × 100 mm then d 40 mm × 100 mm; end face z = 0 on a distributing
//! coupling held in all six components, torque 100 N·m about z on the other end face's
//! distributing coupling (the linear shear flow of Saint-Venant, so no end disturbance).
//! Goal 2 %. The step is where beam theory is wrong: near the shoulder the torque flows from the
//! small section into the large one over a transition length of the order of the small radius,
//! and the large section's outer corner next to the shoulder is nearly unstressed (the shear
//! stress concentrates at the small section's fillet instead). So the large section is
//! effectively *shorter* than its length — equivalently the small section effectively longer —
//! and the real shaft is *more flexible* than Σ T L/(G J): the classical "effective length"
//! correction of stepped and crank shafts (a sharp step here, D/d = 1.33). Within 2 %, and the
//! sign (FE twist ≥ beam twist) is checked. Beam theory is therefore a slight *over*-estimate of
//! k_t for a stepped shaft, never an under-estimate. The measured excess and effective length
//! are quoted in `docs/results/shaft_torsion.md`.
mod common;
use gearfe_components::meshes::Meshing;
use gearfe_components::shaft::beam::{end_to_end_torsion_compliance, polar_moment};
use gearfe_components::shaft::fe::shaft_run;
use gearfe_components::shaft::torsion::read_mesh;
use gearfe_fem::{assemble, factorize, solve, Analysis, CouplingKind, LoadCase, LoadKind, Model};

#[test]
fn stepped_shaft_twist_matches_sum_of_tl_over_gj() {
    let c = common::validation();
    let s = &c.shafts[0];
    let mesh = read_mesh(&c.path(&s.mesh)).unwrap();
    let mut m = Model::new(&mesh, Analysis::Solid3d, c.material.fem(), 1.0).unwrap();
    let a = m
        .couple("a", "end_0", CouplingKind::Distributing, [0.0; 3])
        .unwrap();
    m.fix_ref(a, &[0, 1, 2, 3, 4, 5]).unwrap();
    let b = m
        .couple(
            "b",
            "end_1",
            CouplingKind::Distributing,
            [0.0, 0.0, s.length_m()],
        )
        .unwrap();
    let mut case = LoadCase::new(&m);
    case.add(
        &m,
        "b",
        LoadKind::RefLoad {
            coupling: b,
            force: [0.0; 3],
            moment: [0.0, 0.0, s.torque_n_m],
        },
    )
    .unwrap();
    let sys = assemble(&m).unwrap();
    let f = factorize(&m, &sys).unwrap();
    let u = solve(&sys, &f, &[case]).remove(0);
    let twist = u[m.ref_dof(b, 5)];
    let beam = s.torque_n_m * end_to_end_torsion_compliance(s, &c.material);
    // By hand: G = 200e9 / 2.6 = 76.923 GPa; J_30 = π 0.03⁴/32 = 7.9522e-8 m⁴,
    // J_40 = 2.5133e-7 m⁴; θ = 100 (0.1/(G J_30) + 0.1/(G J_40)) = 1.6348e-3 + 5.1725e-4.
    let hand = 100.0 * (0.1 / (76.923e9 * 7.9522e-8) + 0.1 / (76.923e9 * 2.5133e-7));
    assert!(
        (beam / hand - 1.0).abs() < 1e-4,
        "beam {beam} vs hand {hand}"
    );
    let err = twist / beam - 1.0;
    let dl = err * beam / s.torque_n_m * c.material.shear_modulus_pa() * polar_moment(0.03);
    eprintln!(
        "stepped shaft: FE twist {twist:.6e} rad, Σ TL/GJ {beam:.6e} rad ({:+.3} %), \
         effective extra length of the small section {:.2} mm = {:.3} d",
        100.0 * err,
        dl * 1e3,
        dl / 0.03
    );
    assert!(err.abs() < 0.02, "twist error {:.3} %", 100.0 * err);
    assert!(
        err > -0.002,
        "a step cannot make the shaft stiffer than beam theory"
    );
    gearfe_quoted::number("shaft_torsion", "stepped_twist_pct", 100.0 * err);
    gearfe_quoted::number("shaft_torsion", "stepped_dl_per_d", dl / 0.03);
    // The one 3-D shaft comparison in the suite (issue 14): the harmonic model of the same
    // shaft and end rings agrees with this tet10 model within 0.5 % — the two discretization
    // errors, +1.2 % and +1.37 % over Σ T L/(G J), of the same sign — and is the softer: the
    // coarse tet10 mesh converges from the stiff side.
    let h = s.axisymmetric.as_ref().unwrap().element_size_m;
    let (axi, _) = gearfe_components::shaft::axisym::twist(s, &c.material, h, true).unwrap();
    let d = axi / twist - 1.0;
    eprintln!(
        "harmonic model: twist {axi:.6e} rad ({:+.3} % of the 3-D)",
        100.0 * d
    );
    assert!(
        d > 0.0 && d < 0.005,
        "harmonic vs 3-D twist {:+.3} %",
        100.0 * d
    );
}

/// The rig's shafts, by the model `pipelines/components.toml` chooses (axisymmetric): k_t
/// between the gear seats at 17 load positions. The shafts are bodies of revolution, so the
/// rotating mesh force cannot change the twist: the spread is the mesh's deviation from
/// axisymmetry only (tested < 1e-3; 0 for the harmonic model). k_t against the
/// seat-to-seat beam reference within 5 %: the steps (seat shoulders, 30→35→30→40 mm) add
/// effective length (more flexible), the seats' own third-lengths are in the reference.
#[test]
fn rig_shafts_torsional_stiffness_at_17_positions() {
    let c = common::pipeline();
    for s in &c.shafts {
        let r = shaft_run(&c, s, &Meshing::in_dir(&c.dir))
            .unwrap()
            .fe
            .torsion;
        eprintln!(
            "{}: k_t mean {:.6e} N·m/rad (pure torque {:.6e}), spread {:.2e}, beam {:.6e} ({:+.2} %), {} unknowns",
            s.name,
            r.mean_n_m_per_rad,
            r.pure_torque_n_m_per_rad,
            r.spread_rel,
            r.beam_n_m_per_rad,
            100.0 * (r.mean_n_m_per_rad / r.beam_n_m_per_rad - 1.0),
            r.unknowns
        );
        assert_eq!(r.k_n_m_per_rad.len(), 17);
        assert!(r.spread_rel < 1e-3, "{}: spread {}", s.name, r.spread_rel);
        assert!(
            (r.mean_n_m_per_rad / r.pure_torque_n_m_per_rad - 1.0).abs() < 1e-3,
            "the mesh force must not change the twist"
        );
        let e = r.mean_n_m_per_rad / r.beam_n_m_per_rad - 1.0;
        assert!(
            e.abs() < 0.05,
            "{}: {:.2} % off the beam reference",
            s.name,
            100.0 * e
        );
        // Paper Table 4 (K_t13, K_t24), printed: how many times the FE it is.
        let ([kt, spread, beam, fe_vs_beam, t4_ratio], t4) = match s.name.as_str() {
            "shaft1" => (
                [
                    "shaft1_kt",
                    "shaft1_spread",
                    "shaft1_beam",
                    "shaft1_fe_vs_beam_pct",
                    "shaft1_table4_ratio",
                ],
                2_493_959.718,
            ),
            "shaft2" => (
                [
                    "shaft2_kt",
                    "shaft2_spread",
                    "shaft2_beam",
                    "shaft2_fe_vs_beam_pct",
                    "shaft2_table4_ratio",
                ],
                1_253_852.805,
            ),
            other => panic!("docs/results/shaft_torsion.md quotes no shaft `{other}`"),
        };
        let doc = "shaft_torsion";
        gearfe_quoted::number(doc, kt, r.mean_n_m_per_rad);
        gearfe_quoted::number(doc, spread, r.spread_rel);
        gearfe_quoted::number(doc, beam, r.beam_n_m_per_rad);
        gearfe_quoted::number(doc, fe_vs_beam, 100.0 * e);
        gearfe_quoted::number(doc, t4_ratio, t4 / r.mean_n_m_per_rad);
    }
}
