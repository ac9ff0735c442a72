//! The CalculiX deck (`calculix::deck`) holds what ccx needs to solve our discrete problem —
//! every node, every tet10 as C3D10 in Abaqus order, the material, the held nodes, one step per
//! load case with our nodal loads — and the `.dat` reader takes the displacement blocks of a
//! committed excerpt (`tests/data/ccx_two_steps.dat`, in the layout ccx writes for
//! `*NODE PRINT` of `U` and `RF`).

mod common;

use common::{mesh, STEEL};
use gearfe_fem::calculix::{deck, parse_dat, read_dat};
use gearfe_fem::element::tet10::GMSH_TO_ABAQUS;
use gearfe_fem::{Analysis, LoadCase, LoadKind, Model};
use gearfe_msh::ElementType;

/// The lines of `deck` after the keyword line `keyword` up to the next keyword.
fn block<'a>(deck: &'a str, keyword: &str) -> Vec<&'a str> {
    deck.lines()
        .skip_while(|l| !l.starts_with(keyword))
        .skip(1)
        .take_while(|l| !l.starts_with('*'))
        .collect()
}

fn numbers(line: &str) -> Vec<f64> {
    line.split(',').map(|v| v.trim().parse().unwrap()).collect()
}

#[test]
fn a_deck_has_nodes_elements_boundary_and_loads() {
    let m = mesh("verification/cantilever_tet10_h05.msh");
    let mut model = Model::new(&m, Analysis::Solid3d, STEEL, 1.0).unwrap();
    model.fix_group("clamp", &[0, 1, 2], None).unwrap();
    let clamp = model
        .group_nodes(model.group("clamp", &[2], "the clamp").unwrap())
        .unwrap();
    let forces = [[0.0, 0.0, -1e4], [1e3, -1e4, 0.0]];
    let cases: Vec<LoadCase> = forces
        .iter()
        .map(|&f| {
            let mut c = LoadCase::new(&model);
            c.add(&model, "tip", LoadKind::Force(f)).unwrap();
            c
        })
        .collect();
    let text = deck("cantilever", &m, STEEL, &clamp, &cases).unwrap();
    assert!(text.starts_with("*HEADING\ncantilever\n"));

    // Every node, numbered from 1, at its coordinates.
    let nodes = block(&text, "*NODE, NSET=NALL");
    assert_eq!(nodes.len(), m.nodes.len());
    for (i, l) in nodes.iter().enumerate() {
        let v = numbers(l);
        assert_eq!(v[0] as usize, i + 1);
        for c in 0..3 {
            assert!((v[1 + c] - m.nodes[i][c]).abs() <= 1e-12 * m.nodes[i][c].abs().max(1.0));
        }
    }

    // Every tet10 as a C3D10 with the Abaqus node order.
    let tets: Vec<_> = m
        .elements
        .iter()
        .filter(|e| e.kind == ElementType::Tet10)
        .collect();
    let elements = block(&text, "*ELEMENT, TYPE=C3D10, ELSET=EALL");
    assert_eq!(elements.len(), tets.len());
    for (k, (l, e)) in elements.iter().zip(&tets).enumerate() {
        let v: Vec<usize> = numbers(l).iter().map(|&x| x as usize).collect();
        assert_eq!(v[0], k + 1);
        let want: Vec<usize> = GMSH_TO_ABAQUS.iter().map(|&g| e.nodes[g] + 1).collect();
        assert_eq!(&v[1..], &want[..]);
    }

    // The material and its section.
    let elastic = numbers(block(&text, "*ELASTIC")[0]);
    assert_eq!(elastic, vec![STEEL.youngs_modulus, STEEL.poisson_ratio]);
    assert!(text.contains("*SOLID SECTION, ELSET=EALL, MATERIAL=STEEL\n"));

    // The clamp's nodes held in x, y and z.
    let held = block(&text, "*BOUNDARY");
    assert_eq!(held.len(), clamp.len());
    for (l, &n) in held.iter().zip(&clamp) {
        assert_eq!(*l, format!("{}, 1, 3", n + 1));
    }

    // One static step per case; its loads are the case's nodal forces (13 digits) and sum to
    // the applied force; every step prints U on every node.
    assert_eq!(text.matches("*STEP\n*STATIC\n*CLOAD, OP=NEW\n").count(), 2);
    assert_eq!(
        text.matches("*NODE PRINT, NSET=NALL\nU\n*END STEP\n")
            .count(),
        2
    );
    let steps: Vec<&str> = text.split("*CLOAD, OP=NEW\n").skip(1).collect();
    for ((s, c), f) in steps.iter().zip(&cases).zip(&forces) {
        let mut total = [0.0; 3];
        for l in s.lines().take_while(|l| !l.starts_with('*')) {
            let v = numbers(l);
            let dof = 3 * (v[0] as usize - 1) + v[1] as usize - 1;
            assert!((v[2] - c.f[dof]).abs() <= 1e-12 * c.f[dof].abs());
            total[v[1] as usize - 1] += v[2];
        }
        for d in 0..3 {
            assert!((total[d] - f[d]).abs() < 1e-8, "{total:?} vs {f:?}");
        }
    }
}

#[test]
fn a_deck_takes_tet10_only() {
    let m = mesh("verification/patch_tet4.msh");
    let e = deck("tet4", &m, STEEL, &[], &[]).unwrap_err().to_string();
    assert!(e.contains("tet10 (C3D10) only"), "{e}");
}

#[test]
fn the_dat_reader_takes_every_displacement_block() {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/ccx_two_steps.dat");
    let steps = read_dat(&path, 3).unwrap();
    assert_eq!(
        steps.len(),
        2,
        "one block per step; the forces blocks are not displacements"
    );
    assert_eq!(
        steps[0],
        vec![0.0, 0.0, 0.0, 1.25e-6, -2.5e-7, 3e-8, -4.5e-6, 0.0, 1e-9]
    );
    assert_eq!(
        steps[1],
        vec![0.0, 0.0, 0.0, 2e-6, 1e-7, -3e-8, 5.5e-6, -6.25e-7, 0.0]
    );
    // A model with fewer nodes than the file names: the error names the file and line.
    let e = read_dat(&path, 2).unwrap_err().to_string();
    assert!(
        e.contains("ccx_two_steps.dat:12: node 3 out of range"),
        "{e}"
    );
    let e = parse_dat(
        " displacements (vx,vy,vz) for set NALL and time  0.1000000E+01\n\n 1 0.0 x 0.0\n",
        1,
        "bad.dat",
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("bad.dat:3: bad number 'x'"), "{e}");
}
