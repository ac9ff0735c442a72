//! The axisymmetric harmonic shaft model (`gearfe_components::shaft::axisym`) against beam
//! theory, under refinement, and against the 3-D tet10 model.
//!
//! Sources: Timoshenko & Goodier, *Theory of Elasticity*, §104 (θ = Σ T L_i / (G J_i));
//! Przemieniecki, *Theory of Matrix Structural Analysis* (1968) §5.6 (stepped Timoshenko beam);
//! Maxwell–Betti reciprocity (the seat's lateral flexibility is symmetric).
//! Mesh: the structured quad8 half-section made from the segments, element size from the
//! components file (2 mm for the rig shafts, 1 mm for the validation shafts) or the refinement
//! sequence below. BCs: as the 3-D model (`shaft::torsion`, `shaft::bending`): ring couplings
//! on the seats, react seat held in rz and z, bearing seats radial pins.
//! Goals: torsion converged to < 0.1 % at the committed size; the validation shafts as the 3-D
//! tests require (2 % of Σ T L/(G J) and not stiffer; 0–6 % softer than the pinned Timoshenko
//! beam); the rig shafts' k_t within 1 % of the 3-D model; reciprocity to 1e-9.
//! Measured: `docs/results/shaft_torsion.md` (axisymmetric model).

mod common;
use gearfe_components::components_file::{ComponentsFile, ShaftSpec};
use gearfe_components::shaft::axisym::{shaft_axisym, twist, AxisymFe};
use gearfe_components::shaft::beam::{
    end_to_end_torsion_compliance, stepped_beam_bending, SeatSupport,
};
use std::sync::OnceLock;

const DOC: &str = "shaft_torsion";

fn h(s: &ShaftSpec) -> f64 {
    s.axisymmetric.as_ref().unwrap().element_size_m
}

/// The rig's shafts at their committed element size, shared by the tests of this binary.
fn rig() -> &'static (ComponentsFile, Vec<AxisymFe>) {
    static RIG: OnceLock<(ComponentsFile, Vec<AxisymFe>)> = OnceLock::new();
    RIG.get_or_init(|| {
        let c = common::pipeline();
        let r = c
            .shafts
            .iter()
            .map(|s| shaft_axisym(s, &c.material, h(s)).unwrap())
            .collect();
        (c, r)
    })
}

/// Rig shaft 1 (four steps on the torque path): the seat-to-seat twist at h = 4, 2, 1, 0.5 mm.
/// The change from the committed 2 mm to 1 mm is below 0.1 %, and the changes shrink.
#[test]
fn stepped_shaft_torsion_converges_under_refinement() {
    let c = common::pipeline();
    let s = &c.shafts[0];
    assert_eq!(h(s), 2e-3, "the committed size this study justifies");
    let hs = [4e-3, 2e-3, 1e-3, 0.5e-3];
    let k: Vec<f64> = hs
        .iter()
        .map(|&h| s.torque_n_m / twist(s, &c.material, h, false).unwrap().0)
        .collect();
    for (h, k) in hs.iter().zip(&k) {
        eprintln!("shaft1 h = {:.1} mm: k_t = {k:.7e} N·m/rad", h * 1e3);
    }
    let d: Vec<f64> = k.windows(2).map(|w| (w[0] / w[1] - 1.0).abs()).collect();
    eprintln!("relative changes {d:?}");
    assert!(
        d[2] < 1e-3,
        "1 mm → 0.5 mm changes k_t by {:.3} %",
        100.0 * d[2]
    );
    assert!(d[0] > d[1] && d[1] > d[2], "not converging: {d:?}");
    assert!(
        k.windows(2).all(|w| w[0] > w[1]),
        "stiffness decreases with h"
    );
    for (i, key) in ["conv_kt_4mm", "conv_kt_2mm", "conv_kt_1mm", "conv_kt_05mm"]
        .iter()
        .enumerate()
    {
        gearfe_quoted::number(DOC, key, k[i]);
    }
    gearfe_quoted::number(DOC, "conv_change_2mm_pct", 100.0 * d[1]);
}

/// The validation stepped shaft (d 30 × 100 then d 40 × 100 mm, end faces on ring couplings):
/// the twist within 2 % of Σ T L/(G J) and not below it, as the 3-D test requires.
#[test]
fn validation_stepped_shaft_twist_matches_sum_of_tl_over_gj() {
    let c = common::validation();
    let s = &c.shafts[0];
    let (th, _) = twist(s, &c.material, h(s), true).unwrap();
    let beam = s.torque_n_m * end_to_end_torsion_compliance(s, &c.material);
    let err = th / beam - 1.0;
    eprintln!(
        "validation: twist {th:.6e} rad, Σ TL/GJ {beam:.6e} ({:+.3} %)",
        100.0 * err
    );
    assert!(err.abs() < 0.02 && err > -0.002, "{:.3} %", 100.0 * err);
    gearfe_quoted::number(DOC, "axi_stepped_twist_pct", 100.0 * err);
}

/// The bending validation shaft (span/d = 5): softer than the pinned Timoshenko beam by less
/// than 6 %, and softer than the beam with held seats, as the 3-D test requires.
#[test]
fn validation_shaft_bending_matches_stepped_timoshenko_beam() {
    let c = common::validation();
    let s = &c.shafts[1];
    assert_eq!(s.name, "bending_validation");
    let r = shaft_axisym(s, &c.material, h(s)).unwrap();
    let fe = r.fe.bending.seat(&s.load_seat).unwrap();
    let beam = stepped_beam_bending(s, &c.material, 16, SeatSupport::Centre).unwrap();
    let held = stepped_beam_bending(s, &c.material, 16, SeatSupport::Length).unwrap();
    let e = fe.deflection_m[0] / beam.timoshenko_m - 1.0;
    eprintln!(
        "validation: δ {:.5e} m, Timoshenko {:.5e} m ({:+.2} %)",
        fe.deflection_m[0],
        beam.timoshenko_m,
        100.0 * e
    );
    assert!(fe.deflection_m[0] > held.timoshenko_m);
    assert!(e > 0.0 && e < 0.06, "{:.2} %", 100.0 * e);
    gearfe_quoted::number(DOC, "axi_bend_validation_pct", 100.0 * e);
}

/// The rig shafts against the 3-D tet10 model of the same set-up (h = 5 mm, `shaft::fe`, run
/// once outside the suite: its numbers are those quoted in docs/results/shaft_torsion.md
/// before this model). k_t within 1 %; the harmonic model is the softer (the coarse tet10 mesh
/// is stiff), and so is its bending (by 1–2 %, the tet10 mesh's error: see the results doc).
#[test]
fn rig_shafts_agree_with_the_3d_model() {
    let (c, r) = rig();
    let solid3d = [("shaft1", 6.0707e4), ("shaft2", 1.508e5)];
    for (s, r) in c.shafts.iter().zip(r) {
        let k3 = solid3d.iter().find(|x| x.0 == s.name).unwrap().1;
        let e = r.fe.torsion.mean_n_m_per_rad / k3 - 1.0;
        eprintln!(
            "{}: k_t {:.6e} (3-D {k3:.4e}, {:+.2} %), {} elements, {} unknowns",
            s.name,
            r.fe.torsion.mean_n_m_per_rad,
            100.0 * e,
            r.elements,
            r.fe.torsion.unknowns
        );
        assert!(e.abs() < 0.01 && e < 0.0, "{}: {:+.2} %", s.name, 100.0 * e);
        assert_eq!(r.fe.torsion.spread_rel, 0.0, "harmonic 1 does not twist");
        let key = match s.name.as_str() {
            "shaft1" => "shaft1_axi_vs_3d_pct",
            "shaft2" => "shaft2_axi_vs_3d_pct",
            other => panic!("docs/results/shaft_torsion.md quotes no shaft `{other}`"),
        };
        gearfe_quoted::number(DOC, key, 100.0 * e);
    }
}

/// Axial and tilt stiffness at the gear seats: positive, and the seat's lateral flexibility
/// symmetric (θ_y per unit force = u_x per unit moment, Maxwell–Betti) to 1e-9.
#[test]
fn seat_axial_and_tilt_stiffness_are_reciprocal() {
    let (c, r) = rig();
    for (s, r) in c.shafts.iter().zip(r) {
        for a in &r.axial_tilt {
            let [x, y] = a.cross_rad_per_n;
            eprintln!(
                "{} {}: axial {:?} N/m, tilt {:.4e} N·m/rad, cross {x:.6e} / {y:.6e}",
                s.name, a.seat, a.axial_n_per_m, a.tilt_n_m_per_rad
            );
            assert!((x - y).abs() <= 1e-9 * x.abs().max(y.abs()), "{x} vs {y}");
            assert!(a.tilt_n_m_per_rad > 0.0);
            assert_eq!(a.axial_n_per_m.is_none(), a.seat == s.react_seat);
        }
    }
}

/// The half-section is made from the components file each time: a thicker body raises k_t (by
/// about what the beam reference says), with no mesh file involved.
#[test]
fn a_changed_diameter_changes_the_result() {
    let (c, r) = rig();
    let mut s = c.shafts[0].clone();
    let body = s.segments.iter_mut().find(|g| g.name == "body").unwrap();
    body.diameter_m *= 1.05;
    let k = s.torque_n_m / twist(&s, &c.material, h(&s), false).unwrap().0;
    let k0 = r[0].fe.torsion.mean_n_m_per_rad;
    eprintln!("body d × 1.05: k_t {k0:.5e} → {k:.5e}");
    assert!(k > 1.05 * k0, "{k0} → {k}");
}

/// Bad input: errors that name the file and the field.
#[test]
fn bad_axisymmetric_settings_are_errors_naming_file_and_field() {
    let text = std::fs::read_to_string(common::repo("pipelines/components.toml")).unwrap();
    let one = |from: &str, to: &str| {
        assert!(text.contains(from), "the test's edit must apply: {from}");
        text.replacen(from, to, 1)
    };
    let file = "components.toml";
    let cases = [
        (
            one(
                "\nmodel = \"axisymmetric\"",
                "\nmodel = \"axisymmetric\"\nnon_axisymmetric = [\"keyway in gear3_seat\"]",
            ),
            "shafts.shaft1.model",
            "keyway",
        ),
        (
            one("element_size_m = 0.002", "element_size_m = 0.0"),
            "shafts.shaft1.axisymmetric.element_size_m",
            "positive",
        ),
        (
            one("element_size_m = 0.002", "element_size_m = 1e-6"),
            "shafts.shaft1.axisymmetric.element_size_m",
            "quad8 elements",
        ),
        (
            one("axisymmetric = { element_size_m = 0.002 }", ""),
            "shafts.shaft1.axisymmetric",
            "missing",
        ),
        (
            one("load_seat = \"gear3_seat\"", "load_seat = \"gear9_seat\""),
            "shafts.shaft1.load_seat",
            "no segment named 'gear9_seat'",
        ),
    ];
    for (t, field, why) in cases {
        let e = ComponentsFile::parse(&t, file).unwrap_err().to_string();
        assert!(
            e.contains(file) && e.contains(field) && e.contains(why),
            "expected {field} / {why}: {e}"
        );
    }
    // A declared feature is fine for the 3-D model.
    let t = one(
        "\nmodel = \"axisymmetric\"",
        "\nmodel = \"solid3d\"\nnon_axisymmetric = [\"keyway in gear3_seat\"]",
    );
    ComponentsFile::parse(&t, file).unwrap();
}
