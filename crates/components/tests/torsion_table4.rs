//! Why the FE shafts are 8–41× softer than the paper's Table 4 — the shaft layout of
//! `pipelines/components.toml` is an assumption, so this checks what no layout can change.
//!
//! Saint-Venant (k = G J / L, G = 76.9 GPa, J = π d⁴/32) on the pieces the torque cannot avoid:
//! 1. Each gear sits between two bearings (paper Fig. 1, section 2.2.4: every gear has its own
//!    bearings), so the torque from one gear to the other crosses one bearing seat of the first
//!    gear, whose diameter is the catalogue bore: NJ 306 d = 30 mm (B = 19 mm) on shaft 1,
//!    NJ 308 d = 40 mm (B = 23 mm) on shaft 2. That seat alone is a torsion spring of
//!    3.2e5 N·m/rad (shaft 1) and 8.4e5 N·m/rad (shaft 2): Table 4's 2.49e6 and 1.25e6 are
//!    7.7× and 1.5× stiffer than this one segment.
//! 2. Even with the gears touching each other and no bearing between them, the torque enters
//!    and leaves through the two gear seats (a third of each seat's length counts, the
//!    distributing-coupling reading of `shaft::beam`): 1.24e6 N·m/rad for shaft 1 (seats d 35 and
//!    45 × 20 mm) — half of Table 4's K_t13. Shaft 2's 1.25e6 would need its two gears, which
//!    sit in two different gearboxes joined by the hydraulic torque actuator, within ~15 mm of
//!    each other on a 40 mm shaft.
//!
//! So Table 4 is not the torsion of any steel shaft that carries these gears and bearings; the
//! factor between it and the FE is not a property of the assumed layout (its 200 mm body is, if
//! anything, short and thick for a back-to-back rig, whose loop shafts are long torsion bars).
//! The share of each segment in the FE shafts' compliance is printed.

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
    }
    // By hand: G J / L of NJ 306's seat = 76.923e9 · π 0.03⁴/32 / 0.019 = 3.219e5.
    let k = 76.923e9 * std::f64::consts::PI * 0.03f64.powi(4) / 32.0 / 0.019;
    assert!((k / 3.219e5 - 1.0).abs() < 1e-3);
}
