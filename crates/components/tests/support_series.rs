//! The LPM's bearing spring is the bearing in series with the shaft's bending and the housing
//! (`gearfe_components::support`): `k = 1/(1/k_b + 1/k_h + n/k_s)` per bearing, n bearings
//! under the gear.
//!
//! 1. The formula by hand.
//! 2. Against an independent computation that makes no assumption on how the load is shared:
//!    the stepped Timoshenko beam of each rig shaft (`shaft::beam`, Przemieniecki §5.6) on
//!    *elastic* bearing seats — every bearing seat an elastic pin (a radial spring at its centre,
//!    the bearing's tilt stiffness being negligible, see `shaft::torsion`), the gear's two
//!    adjacent seats carrying n/2 bearings each, the other gear's seats bearings of the same
//!    stiffness — loaded at the gear seat; its deflection gives the support stiffness K_beam
//!    directly, with the load shared among all four seats as statics and the shaft's bending
//!    decide. The series formula is fed with the same beam on rigid pins (k_s) and the same
//!    k_b. Swept over k_b from 0.1 to 10 times k_s/n (so the shaft's share runs from 9 % to
//!    90 % of the compliance: the formula is really exercised, not hidden behind a dominant
//!    term). The difference is what the formula neglects: the far seats' share of the load and
//!    the seat tilt an elastic seat allows. Goal 3 %; measured: `docs/results/table5.md`.

mod common;
use gearfe_components::components_file::SegmentRole;
use gearfe_components::shaft::beam::{stepped_beam_bending_at, SeatSupport};
use gearfe_components::support::series_per_bearing;

#[test]
fn formula_by_hand() {
    let k = series_per_bearing([1e8, 2e8], [1e9, 4e9], None, 2);
    assert!((k[0] / (1.0 / (1e-8 + 2e-9)) - 1.0).abs() < 1e-14);
    assert!((k[1] / (1.0 / (5e-9 + 5e-10)) - 1.0).abs() < 1e-14);
    let k = series_per_bearing([1e8, 1e8], [1e9, 1e9], Some(5e8), 4);
    assert!((k[0] / (1.0 / (1e-8 + 2e-9 + 4e-9)) - 1.0).abs() < 1e-14);
    // Rigid shaft and housing: the bearing alone.
    let k = series_per_bearing([3e8, 4e8], [f64::INFINITY; 2], None, 2);
    assert_eq!(k, [3e8, 4e8]);
}

#[test]
fn series_formula_against_beam_on_elastic_seats() {
    let c = common::pipeline();
    let mut worst = 0.0f64;
    for b in &c.bearings {
        let sp = b.support.as_ref().expect("every rig bearing has a support");
        let s = c.shafts.iter().find(|s| s.name == sp.shaft).unwrap();
        let n = sp.bearings_per_gear as f64;
        let ig = s
            .segments
            .iter()
            .position(|g| g.name == sp.gear_seat)
            .unwrap();
        // The gear's own bearing seats: the bearing segments next to its seat.
        let own: Vec<&str> = [ig.wrapping_sub(1), ig + 1]
            .iter()
            .filter_map(|&i| s.segments.get(i))
            .filter(|g| g.role == SegmentRole::Bearing)
            .map(|g| g.name.as_str())
            .collect();
        assert_eq!(
            own.len(),
            2,
            "{}: two bearing seats beside {}",
            b.name,
            sp.gear_seat
        );
        let f = s.bending_force_n;
        let rigid =
            stepped_beam_bending_at(s, &c.material, 16, &sp.gear_seat, &|_| SeatSupport::Centre)
                .unwrap();
        let ks = f / rigid.timoshenko_m;
        for ratio in [0.1, 1.0, 10.0] {
            let kb = ratio * ks / n;
            // Every seat elastic: the gear's own two with n/2 bearings each, the other gear's
            // seats with bearings of the same stiffness.
            let elastic = stepped_beam_bending_at(s, &c.material, 16, &sp.gear_seat, &|_| {
                SeatSupport::Spring(0.5 * n * kb)
            })
            .unwrap();
            let k_beam = f / elastic.timoshenko_m;
            let k_series = n * series_per_bearing([kb; 2], [ks; 2], None, sp.bearings_per_gear)[0];
            let e = k_series / k_beam - 1.0;
            worst = worst.max(e.abs());
            eprintln!(
                "{} ({} at {}): k_s {:.4e} N/m, n k_b {:.4e}: beam on elastic seats {:.4e}, series {:.4e} ({:+.3} %)",
                b.name,
                s.name,
                sp.gear_seat,
                ks,
                n * kb,
                k_beam,
                k_series,
                100.0 * e
            );
            assert!(e.abs() < 0.03, "{}: {:+.2} %", b.name, 100.0 * e);
        }
    }
    eprintln!("largest difference {:.3} %", 100.0 * worst);
    gearfe_quoted::number("table5", "support_series_worst_pct", 100.0 * worst);
}
