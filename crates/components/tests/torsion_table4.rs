//! Why the FE shafts are much softer than the paper's Table 4 — the shaft layout of
//! `pipelines/components.toml` is an assumption, so this checks what no layout can change.
//!
//! Saint-Venant (k = G J / L, G = 76.9 GPa, J = π d⁴/32) on the pieces the torque cannot avoid:
//! 1. Each gear sits between two bearings (paper Fig. 1, section 2.2.4: every gear has its own
//!    bearings), so the torque from one gear to the other crosses one bearing seat of the first
//!    gear, whose diameter is the catalogue bore: NJ 306 d = 30 mm (B = 19 mm) on shaft 1,
//!    NJ 308 d = 40 mm (B = 23 mm) on shaft 2. Table 4 is checked to be stiffer than that one
//!    segment alone.
//! 2. Even with the gears touching each other and no bearing between them, the torque enters
//!    and leaves through the two gear seats (a third of each seat's length counts, the
//!    distributing-coupling reading of `shaft::beam`); and the gap between the seats that
//!    Table 4's value would leave, on the bearing seat's diameter, is computed.
//! 3. The shaft with a rigid body: what the seats alone allow.
//!
//! The values, the share of each segment in the FE shafts' compliance and what they say are in
//! `docs/results/shaft_torsion.md`.

mod common;
use gearfe_components::shaft::beam::{polar_moment, torque_path};

const TABLE4: [(&str, f64); 2] = [("shaft1", 2_493_959.718), ("shaft2", 1_253_852.805)];

#[test]
fn table4_is_stiffer_than_any_layout_with_these_seats() {
    let c = common::pipeline();
    let g = c.material.shear_modulus_pa();
    for (name, t4) in TABLE4 {
        let s = c.shafts.iter().find(|s| s.name == name).unwrap();
        let path = torque_path(s, &c.material).unwrap();
        let total: f64 = path.iter().map(|p| p.compliance_rad_per_n_m).sum();
        eprintln!(
            "{name}: beam seat-to-seat {:.4e} N·m/rad, Table 4 {:.4e} ({:.1}×)",
            1.0 / total,
            t4,
            t4 * total
        );
        for p in &path {
            eprintln!(
                "    {:<12} d {:>4.0} mm, {:>6.1} mm counted: {:>5.1} % of the compliance",
                p.segment,
                p.diameter_m * 1e3,
                p.length_counted_m * 1e3,
                100.0 * p.share
            );
        }
        // 1. The bearing seat between the gears (the first bearing segment after the load seat).
        let il = s
            .segments
            .iter()
            .position(|x| x.name == s.load_seat)
            .unwrap();
        let seat = &s.segments[il + 1];
        assert_eq!(
            seat.role,
            gearfe_components::components_file::SegmentRole::Bearing
        );
        let k_seat = g * polar_moment(seat.diameter_m) / seat.length_m;
        // 2. The two gear seats alone (thirds).
        let thirds: f64 = [&s.load_seat, &s.react_seat]
            .iter()
            .map(|n| {
                let x = s.segments.iter().find(|x| &&x.name == n).unwrap();
                x.length_m / 3.0 / (g * polar_moment(x.diameter_m))
            })
            .sum();
        eprintln!(
            "    bearing seat '{}' alone {:.3e} N·m/rad (Table 4 {:.2}× it); gear seats alone {:.3e}",
            seat.name,
            k_seat,
            t4 / k_seat,
            1.0 / thirds
        );
        assert!(t4 > k_seat, "{name}: Table 4 above the bearing seat alone");
        // 3. The gap Table 4 would leave between the two gear seats on the bearing seat's
        // diameter, and the shaft with a rigid body.
        let body = path.iter().find(|p| p.segment == "body").unwrap();
        let gap = (1.0 / t4 - thirds) * g * polar_moment(seat.diameter_m);
        let rigid_body = 1.0 / (total - body.compliance_rad_per_n_m);
        eprintln!(
            "    gap at Table 4 {:.1} mm of d {:.0} mm; rigid body {:.3e}",
            gap * 1e3,
            seat.diameter_m * 1e3,
            rigid_body
        );
        // Shares: the body, the bearing seat after the load seat, the bearing seat before the
        // react seat, the load and the react seat.
        let ir = s
            .segments
            .iter()
            .position(|x| x.name == s.react_seat)
            .unwrap();
        let shares = [
            "body",
            &seat.name,
            &s.segments[ir - 1].name,
            &s.load_seat,
            &s.react_seat,
        ]
        .map(|seg| 100.0 * path.iter().find(|p| p.segment == seg).unwrap().share);
        let doc = "shaft_torsion";
        let [shares_key, seat_key, ratio_key] = match name {
            "shaft1" => {
                gearfe_quoted::number(doc, "shaft1_gear_seats_kt", 1.0 / thirds);
                gearfe_quoted::number(doc, "shaft1_rigid_body_kt", rigid_body);
                ["shaft1_shares_pct", "nj306_seat_kt", "nj306_seat_t4_ratio"]
            }
            "shaft2" => {
                gearfe_quoted::number(doc, "shaft2_table4_gap_mm", gap * 1e3);
                ["shaft2_shares_pct", "nj308_seat_kt", "nj308_seat_t4_ratio"]
            }
            other => panic!("docs/results/shaft_torsion.md quotes no shaft `{other}`"),
        };
        gearfe_quoted::numbers(doc, shares_key, &shares);
        gearfe_quoted::number(doc, seat_key, k_seat);
        gearfe_quoted::number(doc, ratio_key, t4 / k_seat);
    }
    // By hand: G J / L of NJ 306's seat = 76.923e9 · π 0.03⁴/32 / 0.019 = 3.219e5.
    let k = 76.923e9 * std::f64::consts::PI * 0.03f64.powi(4) / 32.0 / 0.019;
    assert!((k / 3.219e5 - 1.0).abs() < 1e-3);
}
