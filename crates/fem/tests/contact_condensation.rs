//! The contact condensation's two fast paths against the plain computations they replace.
//!
//! Goal: (1) the compliance `C = B K⁻¹ Bᵀ` from the interleaved, tree-skipping solve
//! (`contact/condensed.rs`) equals faer's multi-right-hand-side solve of the whole factor to
//! the last bit (the same arithmetic per column: `contact::CondensationSolve`); (2) the
//! candidate points found through the master segments' grid (`contact/node_to_segment.rs`)
//! are those of projecting every slave node on every master segment (an independent
//! brute-force search written out below), node for node, with the same gaps to 1e-12 m
//! relative round-off.
//! Meshes: (1) `meshes/bearings/NJ306_on.msh` (the bearing model: tri6, plane strain, a
//! simplicial factor, K with an elimination tree per ring and per roller, so the skipping is
//! exercised), rollers 0 and 1 against both raceways, several blocks of 16 columns and a
//! partial last one; (2) `meshes/bearings/hertz_cylinder_block.msh` (a cylinder over a block,
//! block bottom clamped, cylinder top held), search distances 0.3 mm (the Hertz test's) and
//! 5 mm (segments found across grid cells).

mod common;
use common::*;
use gearfe_fem::contact::{contact_compliance, CondensationSolve, ContactFormulation, ContactPair};
use gearfe_fem::{assemble, factorize, Analysis, Model};
use gearfe_msh::{ElementType, Mesh};

fn model(mesh: &Mesh) -> Model<'_> {
    let mut m = Model::new(mesh, Analysis::PlaneStrain, STEEL, 1.0).unwrap();
    m.fix_group("block_bottom", &[0, 1], None).unwrap();
    m.fix_group("cyl_top", &[0, 1], None).unwrap();
    m
}

fn pair(search: f64) -> ContactPair {
    ContactPair {
        slave: "cyl_arc".into(),
        master: "block_top".into(),
        search_distance: search,
    }
}

/// The NJ 306 model of `gearfe_components::bearing::fe` (on-roller mesh, 49,636 unknowns,
/// simplicial factor; K has a tree per ring and per roller), rings and rollers held as there:
/// housing fixed, bore fixed, each roller at its centre and rotation point.
fn bearing_model(mesh: &Mesh) -> (Model<'_>, usize) {
    let mut m = Model::new(mesh, Analysis::PlaneStrain, STEEL, 0.01).unwrap();
    m.fix_group("housing", &[0, 1], None).unwrap();
    m.fix_group("bore", &[0, 1], None).unwrap();
    let mut z = 0;
    while mesh.group(&format!("roller_{z}_centre")).is_some() {
        m.fix_group(&format!("roller_{z}_centre"), &[0, 1], None)
            .unwrap();
        m.fix_group(&format!("roller_{z}_rot"), &[1], None).unwrap();
        z += 1;
    }
    (m, z)
}

#[test]
fn interleaved_compliance_equals_faer_solve_bit_for_bit() {
    let mesh = mesh("bearings/NJ306_on.msh");
    let (m, z) = bearing_model(&mesh);
    assert!(z > 2);
    let sys = assemble(&m).unwrap();
    let f = factorize(&m, &sys).unwrap();
    assert!(
        f.is_simplicial(),
        "the bearing's 2-D factor is expected simplicial"
    );
    // Rollers 0 and 1 on both raceways (four trees reached, the others skipped).
    let pairs: Vec<ContactPair> = (0..2)
        .flat_map(|j| {
            ["inner_race", "outer_race"].map(|race| ContactPair {
                slave: format!("roller_{j}_edge"),
                master: race.into(),
                search_distance: 5e-5,
            })
        })
        .collect();
    let nts = ContactFormulation::NodeToSegment;
    let (pts, fast) =
        contact_compliance(&m, &sys, &f, &pairs, nts, CondensationSolve::Interleaved).unwrap();
    let (_, reference) =
        contact_compliance(&m, &sys, &f, &pairs, nts, CondensationSolve::Faer).unwrap();
    let n = pts.len();
    eprintln!("{n} candidates");
    assert!(
        n > 16 && n % 16 != 0,
        "several blocks, a partial last one: {n}"
    );
    let differing = fast
        .iter()
        .zip(reference.iter())
        .filter(|(a, b)| a != b)
        .count();
    assert_eq!(differing, 0, "{differing} of {} entries of C differ", n * n);
    // C is a compliance: positive diagonal, symmetric to round-off.
    let cmax = fast.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    for i in 0..n {
        assert!(fast[(i, i)] > 0.0);
        for j in 0..n {
            assert!((fast[(i, j)] - fast[(j, i)]).abs() <= 1e-12 * cmax);
        }
    }
}

/// Line2/line3 shape values at ξ (gmsh order: end, end, middle) and derivatives.
fn shape(kind: ElementType, xi: f64) -> (Vec<f64>, Vec<f64>) {
    match kind {
        ElementType::Line2 => (vec![0.5 * (1.0 - xi), 0.5 * (1.0 + xi)], vec![-0.5, 0.5]),
        ElementType::Line3 => (
            vec![0.5 * xi * (xi - 1.0), 0.5 * xi * (xi + 1.0), 1.0 - xi * xi],
            vec![xi - 0.5, xi + 0.5, -2.0 * xi],
        ),
        k => panic!("not a line: {k:?}"),
    }
}

/// Brute force: every slave node against every master segment; the nearest accepted
/// projection (|ξ| ≤ 1 + 1e-9, distance ≤ search) per node: (node, distance).
fn brute_force(mesh: &Mesh, search: f64) -> Vec<(usize, f64)> {
    let seg_elems = &mesh.group("block_top").unwrap().elements;
    let mut slaves: Vec<usize> = mesh
        .group("cyl_arc")
        .unwrap()
        .elements
        .iter()
        .flat_map(|&e| mesh.elements[e].nodes.iter().copied())
        .collect();
    slaves.sort_unstable();
    slaves.dedup();
    let mut out = Vec::new();
    for &s in &slaves {
        let p = mesh.nodes[s];
        let mut best: Option<f64> = None;
        for &e in seg_elems {
            let el = &mesh.elements[e];
            if el.nodes.contains(&s) {
                continue;
            }
            let at = |xi: f64| {
                let (n, dn) = shape(el.kind, xi);
                let (mut x, mut t) = ([0.0; 2], [0.0; 2]);
                for (a, &k) in el.nodes.iter().enumerate() {
                    for c in 0..2 {
                        x[c] += n[a] * mesh.nodes[k][c];
                        t[c] += dn[a] * mesh.nodes[k][c];
                    }
                }
                (x, t)
            };
            let mut xi = 0.0f64;
            for _ in 0..30 {
                let (x, t) = at(xi);
                let step =
                    ((x[0] - p[0]) * t[0] + (x[1] - p[1]) * t[1]) / (t[0] * t[0] + t[1] * t[1]);
                xi = (xi - step).clamp(-1.5, 1.5);
                if step.abs() < 1e-13 {
                    break;
                }
            }
            if xi.abs() > 1.0 + 1e-9 {
                continue;
            }
            let (x, _) = at(xi);
            let d = (p[0] - x[0]).hypot(p[1] - x[1]);
            if d <= search && best.is_none_or(|b| d < b) {
                best = Some(d);
            }
        }
        if let Some(d) = best {
            out.push((s, d));
        }
    }
    out
}

#[test]
fn grid_search_finds_the_brute_force_candidates() {
    let mesh = mesh("bearings/hertz_cylinder_block.msh");
    let m = model(&mesh);
    let sys = assemble(&m).unwrap();
    let f = factorize(&m, &sys).unwrap();
    for search in [3e-4, 5e-3] {
        let (pts, _) = contact_compliance(
            &m,
            &sys,
            &f,
            &[pair(search)],
            ContactFormulation::NodeToSegment,
            CondensationSolve::Interleaved,
        )
        .unwrap();
        let mut got: Vec<(usize, f64)> = pts.iter().map(|p| (p.node, p.gap0.abs())).collect();
        got.sort_by_key(|g| g.0);
        let want = brute_force(&mesh, search);
        assert_eq!(
            got.iter().map(|g| g.0).collect::<Vec<_>>(),
            want.iter().map(|w| w.0).collect::<Vec<_>>(),
            "search {search:e} m: candidate nodes"
        );
        for (g, w) in got.iter().zip(&want) {
            assert!(
                (g.1 - w.1).abs() <= 1e-12 * search,
                "node {}: gap {:e} m, brute force {:e} m",
                g.0,
                g.1,
                w.1
            );
        }
        eprintln!(
            "search {search:e} m: {} candidates as brute force",
            got.len()
        );
    }
}
