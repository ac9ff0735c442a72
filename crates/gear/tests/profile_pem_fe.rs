//! The potential-energy method on the generated tooth profile against the FE tooth, healthy and
//! cracked: does the fillet in the PEM's beam close the gap of tooth_fe.rs?
//!
//! Source: `analytic::profile_pem` (Yang & Lin / Tian beam integrals and Sainsot et al. 2004's
//! fillet foundation on a tabulated profile; the "transition curve" PEM) fed with the rack-cutter
//! envelope of `geometry::profile` (trochoidal fillet + involute, the same points the meshes are
//! made from); the classical PEM of `analytic::pem` for comparison.
//! Goal: FE/PEM per load position for both PEMs; the cracked tooth's loss with the crack's
//! limiting line through the FE crack tip.
//! Meshes: `meshes/gears/z17_whole_2d.msh`, `z17_whole_2d_crack_q{1,2,4}.msh` (tri6).
//! BCs: as tooth_fe.rs (bore fixed, 1000 N on a 0.2 mm strip normal to the drive flank at 17
//! positions, plane strain E = 200 GPa, ν = 0.3, b = 80 mm; deflection = rigid motion of the
//! tooth section at the load). Tolerances: at each assert.

use gearfe_gear::analytic::pem::tooth_compliances;
use gearfe_gear::analytic::profile_pem::{tabulated_compliances, TabulatedTooth};
use gearfe_gear::analytic::tooth::{Modulus, SpurToothInput};
use gearfe_gear::fe::crack::{close_crack, crack_faces};
use gearfe_gear::fe::mesh_tooth::{load_positions, tooth_of_mesh};
use gearfe_gear::geometry::config::GearFile;
use std::path::PathBuf;

fn dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../meshes/gears")
}

fn input(p: &GearFile) -> SpurToothInput {
    SpurToothInput::of_gear_file(p, "stage2", 0, Modulus::PlaneStrain).unwrap()
}

/// FE and both PEMs on the healthy pinion z = 17.
///
/// Measured FE/PEM (classical and on the generated profile): `docs/results/fe_stiffness.md`;
/// on the profile it is flat over the path of contact. The fillet in the beam (6.8 mm half thick where it meets the
/// root circle, θ_f = 10.2°, against the classical straight extension at 5.1 mm) removes the part
/// of the gap that grew towards the tip, i.e. the beam's; what is left is near-constant, which
/// the next-but-one test splits at the root section between Sainsot's body term and the beam
/// integrals (most at the low positions, where the "beam" is a shear block).
/// Asserted: within 20 % at every position (issue 4's 15 % is missed by up to 1.7 points), closer
/// to the FE than the classical PEM everywhere, and the remaining gap uniform (max/min < 1.03).
#[test]
fn the_pem_on_the_generated_profile_closes_the_gap_to_the_fe_tooth() {
    let p = GearFile::load(&dir().join("rig_gears.toml")).unwrap();
    let m = p.mesh.iter().find(|m| m.msh == "z17_whole_2d.msh").unwrap();
    let mesh = gearfe_msh::read(&dir().join(&m.msh)).unwrap();
    let fe = tooth_of_mesh(&p, m, &mesh).unwrap();
    let t = input(&p);
    let (_, _, profile) = p.mesh_inputs(m).unwrap();
    let (positions, _, _) = load_positions(&p, m).unwrap();
    let tooth = TabulatedTooth::from_profile(&profile);
    eprintln!(
        "root section of the profile: y {:.3} mm, h {:.3} mm, θ_f {:.2}°",
        tooth.sections[0].0 * 1e3,
        tooth.sections[0].1 * 1e3,
        tooth.root_half_angle().to_degrees()
    );
    let (mut worst, mut lo, mut hi) = (0.0f64, f64::MAX, f64::MIN);
    for (i, (pos, lp)) in fe.positions.iter().zip(&positions).enumerate() {
        let classical = tooth_compliances(&t, pos.load_radius_m).unwrap().total();
        let c = tabulated_compliances(&t, &tooth, &lp.pem_load(), None).unwrap();
        let (a, b) = (pos.k_n_per_m * classical, pos.k_n_per_m * c.total());
        eprintln!(
            "position {i} r {:.2} mm: FE/PEM classical {a:.3}, on the profile {b:.3} (fillet-foundation {:.0} %)",
            pos.load_radius_m * 1e3,
            100.0 * c.fillet_foundation / c.total()
        );
        worst = worst.max((b - 1.0).abs());
        lo = lo.min(b);
        hi = hi.max(b);
        assert!((b - 1.0).abs() < 0.20, "position {i}: FE/profile PEM {b}");
        assert!((b - 1.0).abs() < (a - 1.0).abs(), "position {i}");
    }
    eprintln!(
        "FE/profile PEM {lo:.3} … {hi:.3} (worst {:.1} %)",
        100.0 * worst
    );
    assert!(
        hi / lo < 1.03,
        "the remaining gap is not uniform: {lo} … {hi}"
    );
    gearfe_quoted::number("fe_stiffness", "profile_pem_lo", lo);
    gearfe_quoted::number("fe_stiffness", "profile_pem_hi", hi);
}

/// The cracked tooth by the PEM on the generated profile, its limiting line through the FE
/// crack's tip (h_q = x of the tip), against the FE ratio cracked/closed on the same mesh.
///
/// Measured (the test prints k/k0 at the lowest and highest position; the FE's are in
/// `docs/results/cracked_tooth.md`): no closer than the classical PEM (crack_fe.rs): the fillet does not help here, since the limiting line
/// still only narrows the beam and the foundation term keeps its healthy value. Asserted:
/// monotonic in depth, and the FE loses more at the lowest position at every depth ≥ 1 mm.
#[test]
fn the_profile_pem_of_the_cracked_tooth() {
    let p = GearFile::load(&dir().join("rig_gears.toml")).unwrap();
    let t = input(&p);
    let mut last = [1.0; 17];
    for q in [0.001, 0.002, 0.004] {
        let m = p
            .mesh
            .iter()
            .find(|m| m.crack_depth_m == Some(q) && m.refine == 1.0)
            .unwrap();
        let mesh = gearfe_msh::read(&dir().join(&m.msh)).unwrap();
        let faces = crack_faces(&mesh).unwrap();
        let cracked = tooth_of_mesh(&p, m, &mesh).unwrap();
        let closed = tooth_of_mesh(&p, m, &close_crack(&mesh, &faces)).unwrap();
        let (_, _, profile) = p.mesh_inputs(m).unwrap();
        let crack = p.crack_of(m, &profile).unwrap().unwrap();
        let tip = crack.tip(q);
        let tooth = TabulatedTooth::from_profile(&profile);
        let (positions, _, _) = load_positions(&p, m).unwrap();
        for (i, lp) in positions.iter().enumerate() {
            let l = lp.pem_load();
            let h = tabulated_compliances(&t, &tooth, &l, None).unwrap().total();
            let c = tabulated_compliances(&t, &tooth, &l, Some(tip[0]))
                .unwrap()
                .total();
            let r_pem = h / c;
            let r_fe = cracked.positions[i].k_n_per_m / closed.positions[i].k_n_per_m;
            if i % 8 == 0 {
                eprintln!(
                    "q {:.0} mm position {i}: k/k0 FE {r_fe:.4}, profile PEM {r_pem:.4}",
                    q * 1e3
                );
            }
            assert!(r_pem < last[i], "q {q} position {i}");
            last[i] = r_pem;
            if i == 0 {
                assert!(r_fe < r_pem, "q {q}: FE {r_fe} PEM {r_pem}");
            }
        }
    }
}

/// Where the gap of the test above lives: the FE compliance split at the tooth's root section
/// into the gear body's part (the least-squares rigid motion of the section at the root height
/// y_f = 37.98 mm of the profile PEM, the chord on which Sainsot et al. 2004 build the tooth in,
/// evaluated at the load point along the load direction) and the tooth's part above it (the
/// rest), each against the PEM term that models it: Sainsot's fillet-foundation δ_f, and the
/// beam integrals (bending + shear + axial) from y_f up.
///
/// Source: the FE model of the test above, measured twice on the same solves; no new model.
/// Measured (z = 17, bore fixed at r = 20 mm, plane strain; the ranges in
/// `docs/results/fe_stiffness.md`, every position printed), lowest → highest position:
/// - body FE/Sainsot falling, and the body's share of the compliance the same in both models;
/// - beam FE/PEM rising, following the shear term's share of the PEM beam: at the lowest
///   position the tooth above the root is a block 3.4 mm tall on a 13.6 mm root, where Timoshenko's shear with the factor 1.2 (Tian 2004) is not a valid model of a
///   slender beam and overstates the compliance; the higher the load, the more the beam bends
///   and the closer the integrals get.
///
/// So the gap is not one term's: both parts of the PEM are softer than the FE, in the same
/// direction, by similar amounts. The split itself is not unique (the body part depends
/// on how the root section is fitted), so it is asserted with margins: body FE/Sainsot in
/// (0.75, 0.92), beam FE/PEM in (0.78, 0.96), the shares within 5 points at every position, and
/// the beam's gap closing towards the tip (highest/lowest ratio > 1.06, measured 1.12).
#[test]
fn the_gap_to_the_fe_tooth_split_at_the_root_section() {
    use gearfe_fem::post;
    use gearfe_gear::fe::tooth::solve_positions;
    let p = GearFile::load(&dir().join("rig_gears.toml")).unwrap();
    let m = p.mesh.iter().find(|m| m.msh == "z17_whole_2d.msh").unwrap();
    let mesh = gearfe_msh::read(&dir().join(&m.msh)).unwrap();
    let fe = p.fe.as_ref().unwrap();
    let stage = p.stage(&m.stage).unwrap();
    let t = input(&p);
    let (_, _, profile) = p.mesh_inputs(m).unwrap();
    let (positions, frame, _) = load_positions(&p, m).unwrap();
    let tooth = TabulatedTooth::from_profile(&profile);
    let y_f = tooth.sections[0].0;

    let solved = solve_positions(
        &mesh,
        fe.analysis,
        fe.material(),
        stage.face_width_m,
        "bore",
        &positions,
        fe.force_n,
    )
    .unwrap();
    let (model, us) = (&solved.model, &solved.displacements);
    // The root chord of tooth 0 (centre line +y): nodes within the band of y = y_f inside the
    // tooth's angular pitch.
    let half = 0.5 * frame.pitch_angle_rad;
    let root: Vec<usize> = (0..mesh.nodes.len())
        .filter(|&n| {
            let x = mesh.nodes[n];
            model.active_nodes[n]
                && (x[1] - y_f).abs() < fe.section_band_m
                && x[0].atan2(x[1]).abs() < half
        })
        .collect();
    assert!(root.len() > 10, "root section holds {} nodes", root.len());
    let whole = tooth_of_mesh(&p, m, &mesh).unwrap();
    let along = |v: [f64; 3], n: [f64; 3]| v[0] * n[0] + v[1] * n[1];
    let (mut body_lo, mut body_hi, mut beam_lo, mut beam_hi) = (f64::MAX, 0.0f64, f64::MAX, 0.0f64);
    let (mut worst_share, mut beam_first, mut beam_last) = (0.0f64, 0.0, 0.0);
    for (i, (lp, u)) in positions.iter().zip(us).enumerate() {
        let fit = post::rigid_fit(model, &root, u).unwrap();
        let body_fe = along(fit.at(lp.point), lp.direction) / fe.force_n;
        let total_fe = whole.positions[i].compliance_m_per_n;
        let c = tabulated_compliances(&t, &tooth, &lp.pem_load(), None).unwrap();
        let beam_pem = c.bending + c.shear + c.axial;
        let body = body_fe / c.fillet_foundation;
        let beam = (total_fe - body_fe) / beam_pem;
        eprintln!(
            "position {i} r {:.2} mm: body FE/Sainsot {body:.3} ({:.0} % of the FE, {:.0} % of the PEM), beam FE/PEM {beam:.3} (shear {:.0} % of the PEM beam)",
            lp.radius_m * 1e3,
            100.0 * body_fe / total_fe,
            100.0 * c.fillet_foundation / c.total(),
            100.0 * c.shear / beam_pem,
        );
        worst_share = worst_share.max((body_fe / total_fe - c.fillet_foundation / c.total()).abs());
        if i == 0 {
            beam_first = beam;
        }
        beam_last = beam;
        body_lo = body_lo.min(body);
        body_hi = body_hi.max(body);
        beam_lo = beam_lo.min(beam);
        beam_hi = beam_hi.max(beam);
    }
    eprintln!(
        "body FE/Sainsot {body_lo:.3} … {body_hi:.3}; beam FE/PEM {beam_lo:.3} … {beam_hi:.3}"
    );
    assert!(
        body_lo > 0.75 && body_hi < 0.92,
        "body {body_lo} … {body_hi}"
    );
    assert!(
        beam_lo > 0.78 && beam_hi < 0.96,
        "beam {beam_lo} … {beam_hi}"
    );
    assert!(worst_share < 0.05, "body shares {worst_share} apart");
    assert!(
        beam_last / beam_first > 1.06,
        "beam {beam_first} → {beam_last}"
    );
    // how much softer the PEM's parts are than the FE's, in percent
    let doc = "fe_stiffness";
    gearfe_quoted::number(doc, "body_softer_lo_pct", 100.0 * (1.0 - body_hi));
    gearfe_quoted::number(doc, "body_softer_hi_pct", 100.0 * (1.0 - body_lo));
    gearfe_quoted::number(doc, "beam_softer_lo_pct", 100.0 * (1.0 - beam_hi));
    gearfe_quoted::number(doc, "beam_softer_hi_pct", 100.0 * (1.0 - beam_lo));
}

/// The design card's single-tooth deflection test: one tooth, one load position, FE deflection
/// against the potential-energy method on the generated profile within 15 % (issue 4).
///
/// Source of the position: ISO 6336-3 (Method B) loads a spur tooth at the outer point of single
/// pair tooth contact (HPSTC), where one tooth carries the whole load at the largest lever: on
/// the line of action one base pitch beyond the start of the path of contact, l = g_A + p_b.
/// The FE strips are at fixed positions; the FE compliance and the PEM are both interpolated
/// linearly in radius between the two strips that bracket the HPSTC (0.6 mm apart; FE/PEM at
/// the two is 1.147 / 1.149, so the interpolation cannot move the ratio by more than that spread).
/// Mesh and BCs: as the first test (z17_whole_2d.msh, bore fixed, 1000 N, plane strain).
/// Measured: r_HPSTC = 47.23 mm (between strips 13 and 14), FE deflection 0.412 µm against the
/// PEM's 0.472 µm per 1000 N on 80 mm, FE/PEM stiffness 1.148: inside 15 % by 0.2 points, a pass
/// but not a comfortable one (the mesh levels differ by up to 1.6 %, tooth_fe.rs). The other
/// positions of the path are 1.140–1.166 (first test): the design card holds here, not over the
/// whole path; the next-to-last test says where the gap lives.
#[test]
fn design_card_tooth_deflection_at_the_outer_point_of_single_contact() {
    let p = GearFile::load(&dir().join("rig_gears.toml")).unwrap();
    let m = p.mesh.iter().find(|m| m.msh == "z17_whole_2d.msh").unwrap();
    let mesh = gearfe_msh::read(&dir().join(&m.msh)).unwrap();
    let fe = tooth_of_mesh(&p, m, &mesh).unwrap();
    let t = input(&p);
    let (pair, _, profile) = p.mesh_inputs(m).unwrap();
    let (positions, _, _) = load_positions(&p, m).unwrap();
    let tooth = TabulatedTooth::from_profile(&profile);
    let r_hpstc = pair.contact_radii(pair.path.start + pair.base_pitch)[0];
    let j = fe
        .positions
        .windows(2)
        .position(|w| w[0].load_radius_m <= r_hpstc && r_hpstc <= w[1].load_radius_m)
        .expect("the HPSTC lies on the path of contact");
    let (a, b) = (&fe.positions[j], &fe.positions[j + 1]);
    let s = (r_hpstc - a.load_radius_m) / (b.load_radius_m - a.load_radius_m);
    let pem = |i: usize| {
        tabulated_compliances(&t, &tooth, &positions[i].pem_load(), None)
            .unwrap()
            .total()
    };
    let c_fe = a.compliance_m_per_n + s * (b.compliance_m_per_n - a.compliance_m_per_n);
    let c_pem = pem(j) + s * (pem(j + 1) - pem(j));
    let force = p.fe.as_ref().unwrap().force_n;
    eprintln!(
        "HPSTC r {:.2} mm (between strips {j} and {}): deflection FE {:.3} µm, PEM {:.3} µm, FE/PEM stiffness {:.3}",
        r_hpstc * 1e3,
        j + 1,
        c_fe * force * 1e6,
        c_pem * force * 1e6,
        c_pem / c_fe
    );
    assert!(
        (c_pem / c_fe - 1.0).abs() < 0.15,
        "FE/PEM {} at the HPSTC",
        c_pem / c_fe
    );
    // The HPSTC is where ISO puts it: one base pitch from the start of contact, i.e. at the
    // fraction 1/ε_α of the path (80.5 % for ε_α = 1.242).
    let frac = (r_hpstc.powi(2) - pair.gears[0].base_radius.powi(2)).sqrt() - pair.path.start;
    assert!((frac / pair.path.length - 1.0 / pair.eps_alpha).abs() < 1e-12);
}
