//! `gearfe bench --mode tooth3d|convergence3d`: the 3-D tet10 tooth model of the gear file
//! (its `dim = 3` mesh, the stage-2 pinion's 3-tooth sector slice, bore fixed) with
//! `--positions` load strips across the face width (issue 4's benchmark: 17, the paper's
//! number), meshed by gmsh on demand into `OUT/tooth3d/` (git-ignored: 17 strips make a finer
//! mesh than the committed 9-strip sample, several MB).
//!
//! `tooth3d`: the N positions with one factorization
//! ([`gearfe_gear::fe::tooth::solve_positions`]: model, assembly, one sparse Cholesky, N solves)
//! against N independent runs (assembly, factorization and one solve each — what N separate
//! static jobs would do after reading the mesh), the largest difference between the two sets
//! of displacements, and with `--ccx` CalculiX on the same mesh, fixed nodes and nodal loads:
//! 1 step, and N `*STATIC` steps in one run (as the block benchmark of `bench.rs` does; the
//! deck and the `.dat` reader are [`gearfe_fem::calculix`]).
//!
//! The mesh: the gear file's `.geo` of that model with two gmsh options appended — straight-sided
//! tet10 (`Mesh.SecondOrderLinear = 1`, no high-order optimization). Curved tet10 (the writer's
//! own, gmsh's high-order optimizer) are untangled at refine 1 and 1.4 but keep one inverted
//! element at refine 2 (gmsh: "Optimization failed"), so the levels would not share an element
//! geometry; curved differs from straight by ≤ 0.55 % in k at refine 1 (`bench/README.md`). The
//! vertices lie on the flank; the chord of a 0.4 mm edge on the flank (radius of curvature
//! ≳ 10 mm) is off it by h²/(8R) ≈ 2 µm.
//!
//! With `--ccx --repeat R` (R > 1) tooth3d runs instead R alternated pairs of gearfe's one-case
//! job (assembly, factorization with `--ordering`, one solve) and ccx's one-step run.
//!
//! `convergence3d`: the tooth stiffness (eqs 25–26, the rigid motion of the tooth section,
//! `gearfe_gear::fe::tooth`) at every position on each of `--levels` (gmsh `refine`), and its
//! relative change from each level to the next: the 3-D convergence study that issue 4 puts in
//! the benchmark command, not in the test suite.

use super::bench::{
    largest_difference, ordering_name, paired, parse_ordering, peak_mib, print_fills, run_ccx,
    threads, Args,
};
use gearfe_fem::calculix::{read_dat, write_deck};
use gearfe_fem::{assemble, factorize, factorize_with, solve, Analysis, FemError};
use gearfe_gear::fe::mesh_tooth::load_positions;
use gearfe_gear::fe::tooth::{
    solve_positions, tooth_stiffness, LoadPosition, SectionSpec, ToothStiffness,
};
use gearfe_gear::geometry::config::{GearFile, MeshConfig};
use gearfe_msh::gmsh::{Encoding, Gmsh, Mode};
use gearfe_msh::Mesh;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The 3-D model: the gear file, the mesh entry (the gear file's 3-D mesh with `positions`
/// strips, its files in `dir`) and the mesh read.
struct Tooth3d {
    p: GearFile,
    m: MeshConfig,
    mesh: Mesh,
    file: PathBuf,
    positions: Vec<LoadPosition>,
    face_width_m: f64,
}

/// The gear file's 3-D mesh with `--positions` strips at level `refine`, made with gmsh in `dir`
/// unless one made from the same `.geo` is there.
fn model(args: &Args, refine: f64, dir: &std::path::Path) -> Result<Tooth3d, String> {
    let p = GearFile::load(&args.gears).map_err(|e| e.to_string())?;
    let n = args.positions;
    if n < 2 {
        return Err(format!("--positions {n}: at least 2"));
    }
    if refine.is_nan() || refine <= 0.0 {
        return Err(format!("refine {refine}: must be positive"));
    }
    let base = p
        .mesh
        .iter()
        .find(|m| m.dim == 3)
        .ok_or_else(|| format!("{}: no [[mesh]] with dim = 3", args.gears.display()))?;
    let mut m = base.clone();
    // The strips keep the base's ratio of width to spacing (9 strips: 0.5 mm on 0.6 mm): the
    // width scales with (base positions − 1) / (positions − 1), never wider than the base's.
    let base_n = base.positions.unwrap_or(17).max(2) as f64;
    let base_w = base.strip_width_m.ok_or_else(|| {
        format!(
            "{}: the 3-D mesh {} sets no strip_width_m",
            args.gears.display(),
            base.msh
        )
    })?;
    m.positions = Some(n);
    m.strip_width_m = Some((base_w * (base_n - 1.0) / (n as f64 - 1.0)).min(base_w));
    m.refine = refine;
    m.geo = format!("{}_p{n}", base.geo);
    m.msh = format!("{}_p{n}_r{refine}.msh", base.geo);
    let file = make_mesh(&p, &m, dir)?;
    let mesh = gearfe_msh::read(&file).map_err(|e| e.to_string())?;
    let (mut positions, _, _) = load_positions(&p, &m)?;
    let face_width_m = m
        .face_width_m
        .or_else(|| p.stage(&m.stage).ok().map(|s| s.face_width_m))
        .ok_or("no face width")?;
    for q in &mut positions {
        q.point[2] = 0.5 * face_width_m;
    }
    Ok(Tooth3d {
        p,
        m,
        mesh,
        file,
        positions,
        face_width_m,
    })
}

/// Options appended to the gear file's `.geo` (see the module doc).
const STRAIGHT_TET10: &str =
    "\n// gearfe bench: straight-sided tet10\nMesh.HighOrderOptimize = 0;\nMesh.SecondOrderLinear = 1;\n";

/// Meshes `m` with gmsh into `dir` unless a mesh made from the same `.geo` text is there;
/// returns the `.msh` path.
fn make_mesh(p: &GearFile, m: &MeshConfig, dir: &Path) -> Result<PathBuf, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let text = p.geo(m).map_err(|e| format!("{}: {e}", m.geo))? + STRAIGHT_TET10;
    let geo = dir.join(format!("{}.geo", m.geo));
    let msh = dir.join(&m.msh);
    let same = std::fs::read_to_string(&geo).is_ok_and(|t| t == text);
    if same && msh.is_file() {
        return Ok(msh);
    }
    std::fs::write(&geo, &text).map_err(|e| format!("{}: {e}", geo.display()))?;
    let _ = std::fs::remove_file(&msh);
    let t = Instant::now();
    Gmsh::new(Mode::Mesh { dim: 3, order: 2 })
        .encoding(Encoding::Binary)
        .args(&["-setnumber", "refine", &m.refine.to_string()])
        .hint("; the 3-D tooth mesh is made with it")
        .run(&geo, &msh)
        .map_err(|e| e.to_string())?;
    eprintln!(
        "gmsh: {} ({} strips of {:.3} mm, refine {}) in {:.1} s",
        msh.display(),
        m.positions.unwrap_or(0),
        m.strip_width_m.unwrap_or(0.0) * 1e3,
        m.refine,
        t.elapsed().as_secs_f64()
    );
    Ok(msh)
}

/// `gearfe bench --mode tooth3d`.
pub fn run_tooth(args: &Args) -> Result<(), String> {
    let dir = args.out.join("tooth3d");
    let t = model(args, args.refine, &dir)?;
    let n = t.positions.len();
    let fe = t.p.fe.as_ref().ok_or("the gear file has no [fe] table")?;
    let e = |e: FemError| format!("{}: {e}", t.file.display());
    if args.fill_only {
        let mut m =
            gearfe_fem::Model::new(&t.mesh, Analysis::Solid3d, fe.material(), 1.0).map_err(e)?;
        m.fix_group("bore", &[0, 1, 2], None).map_err(e)?;
        let sys = assemble(&m).map_err(e)?;
        println!(
            "gearfe bench --mode tooth3d: {} ({} unknowns), symbolic analysis only",
            t.file.display(),
            sys.n
        );
        return print_fills(&sys);
    }
    // One factorization, N solves: the bore fixed, the gear file's force normal to the flank on
    // each strip.
    let solved = solve_positions(
        &t.mesh,
        Analysis::Solid3d,
        fe.material(),
        1.0,
        "bore",
        &t.positions,
        fe.force_n,
    )
    .map_err(e)?;
    let (model, cases, u) = (&solved.model, &solved.cases, &solved.displacements);
    let bore = model
        .group_nodes(model.group("bore", &[2], "the fixed bore").map_err(e)?)
        .map_err(e)?;
    let (asm, fac, sol) = (solved.assemble_s, solved.factor_s, solved.solve_s);
    let (nnz_l, flops) = (solved.factor_stats.nnz_l, solved.factor_stats.flops);
    let dofs = solved.dofs;
    let one = asm + fac + sol;
    if args.ccx && args.repeat > 1 {
        return paired_tooth(args, &t, &dir, &solved, &bore);
    }
    // N independent runs.
    let (mut ia, mut ifs) = (0.0, 0.0);
    let mut ui = Vec::with_capacity(n);
    for c in cases {
        let t0 = Instant::now();
        let s = assemble(model).map_err(e)?;
        let a = t0.elapsed().as_secs_f64();
        let t1 = Instant::now();
        let fj = factorize(model, &s).map_err(e)?;
        let mut uj = solve(&s, &fj, std::slice::from_ref(c));
        ifs += t1.elapsed().as_secs_f64();
        ia += a;
        ui.push(uj.pop().ok_or("no solution")?);
    }
    let (d_ind, _) = largest_difference(u, &ui);
    println!(
        "gearfe bench --mode tooth3d: {} ({} tet10 elements, {} nodes, {} unknowns, face {} mm), {n} positions, {} threads",
        t.file.display(),
        t.mesh.elements.iter().filter(|e| e.kind.dim() == 3).count(),
        model.active_nodes.iter().filter(|a| **a).count(),
        dofs,
        t.face_width_m * 1e3,
        std::thread::available_parallelism().map_or(1, |n| n.get())
    );
    println!(
        "  ordering {}, nnz(L) {:.3e}, flops Σc² {:.3e} ({:.1} GFLOP/s), peak memory {:.0} MiB",
        ordering_name(solved.factor_stats.ordering),
        nnz_l as f64,
        flops,
        flops / solved.factor_stats.numeric_s.max(1e-9) / 1e9,
        peak_mib().unwrap_or(f64::NAN)
    );
    println!("  one factorization: model and assembly {asm:.2} s, factorization {fac:.2} s, {n} solves {sol:.2} s, total {one:.2} s");
    println!(
        "  {n} independent runs: assembly {ia:.2} s, factorization + solve {ifs:.2} s, total {:.2} s",
        ia + ifs
    );
    println!(
        "  independent / one factorization: {:.1} (factorization + solve only: {:.1})",
        (ia + ifs) / one,
        ifs / (fac + sol)
    );
    println!("  max |u_independent − u_one| / max |u_one| over {n} cases: {d_ind:.2e}");
    if !args.ccx {
        return Ok(());
    }
    let title = format!("gearfe bench tooth3d: {} with {n} load strips", t.m.msh);
    let material = fe.material();
    write_deck(
        &dir.join("tooth1.inp"),
        &title,
        &t.mesh,
        material,
        &bore,
        &cases[..1],
    )
    .map_err(e)?;
    write_deck(
        &dir.join("toothk.inp"),
        &title,
        &t.mesh,
        material,
        &bore,
        cases,
    )
    .map_err(e)?;
    let (c1, solver) = run_ccx(&dir, "tooth1")?;
    let (ck, _) = run_ccx(&dir, "toothk")?;
    let steps = read_dat(&dir.join("toothk.dat"), t.mesh.nodes.len()).map_err(e)?;
    if steps.len() != n {
        return Err(format!(
            "toothk.dat holds {} displacement blocks, expected {n}",
            steps.len()
        ));
    }
    let (diff, (j, i)) = largest_difference(u, &steps);
    println!("\nCalculiX ({solver}), {n} cases as {n} *STATIC steps in one run:");
    println!(
        "  {:<6} {:>16} {:>10} {:>10}",
        "cases", "gearfe (s)", "ccx (s)", "ccx/ours"
    );
    let ours1 = asm + fac + sol / n as f64;
    println!(
        "  {:<6} {:>16.2} {:>10.2} {:>10.1}",
        1,
        ours1,
        c1,
        c1 / ours1
    );
    println!("  {:<6} {:>16.2} {:>10.2} {:>10.1}", n, one, ck, ck / one);
    println!("  (gearfe: assembly, factorization and solves, without reading the mesh; ccx: its whole run)");
    println!("  max |u_ccx − u_gearfe| / max |u_gearfe| over {n} cases: {diff:.2e} (case {j}, node {}, u{})",
        i / 3 + 1, ["x", "y", "z"][i % 3]);
    Ok(())
}

/// `--mode tooth3d --ccx --repeat R`: R alternated pairs of gearfe's one-case job on the model
/// of `solved` (assembly, factorization with `--ordering`, one solve; the mesh read and the
/// model built once) and ccx's one-step run of the same case.
fn paired_tooth(
    args: &Args,
    t: &Tooth3d,
    dir: &Path,
    solved: &gearfe_gear::fe::tooth::PositionSolves<'_>,
    bore: &[usize],
) -> Result<(), String> {
    let ordering = parse_ordering(&args.ordering)?;
    let fe = t.p.fe.as_ref().ok_or("the gear file has no [fe] table")?;
    let e = |e: FemError| format!("{}: {e}", t.file.display());
    let (model, cases) = (&solved.model, &solved.cases);
    let title = format!("gearfe bench tooth3d: {} (one case)", t.m.msh);
    write_deck(
        &dir.join("tooth1.inp"),
        &title,
        &t.mesh,
        fe.material(),
        bore,
        &cases[..1],
    )
    .map_err(e)?;
    let (_, solver) = run_ccx(dir, "tooth1")?;
    let last = std::cell::RefCell::new(None);
    let ours = || {
        let t0 = Instant::now();
        let s = assemble(model).map_err(e)?;
        let f = factorize_with(model, &s, ordering).map_err(e)?;
        let u = solve(&s, &f, &cases[..1]);
        let wall = t0.elapsed().as_secs_f64();
        let st = &f.stats;
        let rate = st.flops / st.numeric_s.max(1e-9) / 1e9;
        *last.borrow_mut() = Some((st.clone(), u));
        Ok((wall, rate))
    };
    let first = ours()?;
    let st = last.borrow().as_ref().ok_or("no run")?.0.clone();
    println!(
        "gearfe bench --mode tooth3d: {} ({} unknowns), {} threads; ordering {} (asked: {}), nnz(L) {:.3e}, flops Σc² {:.3e}, ordering + symbolic {:.2} s; CalculiX: {solver}",
        t.file.display(),
        st.n,
        threads(),
        ordering_name(st.ordering),
        args.ordering,
        st.nnz_l as f64,
        st.flops,
        st.symbolic_s
    );
    println!("  warm-up run: {:.2} s ({:.1} GFLOP/s)", first.0, first.1);
    paired(args.repeat, ours, || run_ccx(dir, "tooth1").map(|r| r.0))?;
    let steps = read_dat(&dir.join("tooth1.dat"), t.mesh.nodes.len()).map_err(e)?;
    let (_, u) = last.into_inner().ok_or("no run")?;
    let (diff, _) = largest_difference(&u, &steps);
    println!("  max |u_ccx − u_gearfe| / max |u_gearfe|, case 0: {diff:.2e}");
    Ok(())
}

/// `gearfe bench --mode convergence3d`.
pub fn run_convergence(args: &Args) -> Result<(), String> {
    if args.levels.is_empty() {
        return Err("--levels: at least one refine value".into());
    }
    let dir = args.out.join("tooth3d");
    let mut rows: Vec<(f64, usize, ToothStiffness)> = Vec::new();
    for &r in &args.levels {
        let t = model(args, r, &dir)?;
        let fe = t.p.fe.as_ref().ok_or("the gear file has no [fe] table")?;
        let stage = t.p.stage(&t.m.stage).map_err(|e| e.to_string())?;
        let spec = SectionSpec {
            band_m: fe.section_band_m,
            exclusion_m: stage.section_exclusion_m.unwrap_or(fe.section_exclusion_m),
        };
        let (_, frame, _) = load_positions(&t.p, &t.m)?;
        let t0 = Instant::now();
        let k = tooth_stiffness(
            &t.mesh,
            Analysis::Solid3d,
            fe.material(),
            t.face_width_m,
            "bore",
            &t.positions,
            &frame,
            &spec,
            fe.force_n,
        )
        .map_err(|e| format!("{}: {e}", t.file.display()))?;
        eprintln!(
            "refine {r}: {} nodes, {} unknowns, factorization {:.1} s, whole level {:.1} s",
            k.nodes,
            k.dofs,
            k.factor_s,
            t0.elapsed().as_secs_f64()
        );
        let elements = t.mesh.elements.iter().filter(|e| e.kind.dim() == 3).count();
        rows.push((r, elements, k));
    }
    println!(
        "gearfe bench --mode convergence3d: {} positions, tooth stiffness k (N/m, no contact term)",
        args.positions
    );
    print!("  {:>9}", "roll (°)");
    for (r, el, k) in &rows {
        print!(
            " {:>22}",
            format!("refine {r} ({el} tet10, {} DOF)", k.dofs)
        );
    }
    println!();
    let n = rows[0].2.positions.len();
    let (mut worst, mut mean) = (vec![0.0f64; rows.len()], vec![0.0f64; rows.len()]);
    for i in 0..n {
        print!("  {:>9.3}", rows[0].2.positions[i].roll_angle_deg);
        for (l, (_, _, k)) in rows.iter().enumerate() {
            let v = k.positions[i].k_n_per_m;
            if l == 0 {
                print!(" {v:>22.5e}");
            } else {
                let d = v / rows[l - 1].2.positions[i].k_n_per_m - 1.0;
                worst[l] = worst[l].max(d.abs());
                mean[l] += d / n as f64;
                print!(" {:>22}", format!("{v:.5e} ({:+.2} %)", 100.0 * d));
            }
        }
        println!();
    }
    for l in 1..rows.len() {
        println!(
            "  refine {} → {}: largest |relative change| {:.2} %, mean change {:+.2} %",
            rows[l - 1].0,
            rows[l].0,
            100.0 * worst[l],
            100.0 * mean[l]
        );
    }
    Ok(())
}
