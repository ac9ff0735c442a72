//! `gearfe bench [--size N] [--cases K] [--ordering auto|amd|nd|metis] [--ccx [--repeat R]]`: times the solver on a
//! tet10 cantilever block (`--mode block`, the default; `--mode tooth3d|convergence3d` are the
//! 3-D gear tooth jobs of `bench_tooth.rs`, which reuse the ccx runner here; the CalculiX deck
//! writer and reader are [`gearfe_fem::calculix`]):
//! a block of 0.4 × 0.2 × 0.2 m steel, clamped at x = 0, a 10 kN force on the face x = 0.4 m,
//! meshed by gmsh into `results/bench/`, and optionally the same job in
//! CalculiX with the same nodal loads.
//!
//! Measured (wall clock): mesh read, assembly, ordering + symbolic analysis, numeric
//! factorization, solve of 1 case and of K cases with the one factor; the factorization rate
//! (flops Σ c_j² of [`gearfe_fem::solver::FactorStats`] / numeric time), nnz(L), and the peak
//! resident memory of this process (`VmHWM`). CalculiX: its whole run for 1 step, and for K
//! steps in one run (one input read; ccx factors again in every step), and the largest nodal
//! displacement difference relative to the largest displacement. `--repeat R` runs gearfe's
//! one-case job and ccx's one-step run alternately R times and prints each pair and the medians
//! (the issue-14 single-case comparison); it skips the K-step ccx run.

use gearfe_fem::calculix::{read_dat, write_deck};
use gearfe_fem::{assemble, factorize_with, solve, Analysis, LoadCase, LoadKind, Material};
use gearfe_fem::{Model, Ordering};
use gearfe_msh::gmsh::{Encoding, Gmsh, Mode};
use gearfe_msh::Mesh;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

/// Arguments of `gearfe bench`.
#[derive(clap::Args)]
pub struct Args {
    /// The job: `block` (the cantilever block), `tooth3d` (the load positions of one 3-D tet10
    /// tooth model: one factorization against independent ones, and CalculiX with `--ccx`) or
    /// `convergence3d` (tooth stiffness of the 3-D model at the refinement levels `--levels`).
    #[arg(long, default_value = "block")]
    pub mode: String,
    /// tooth3d, convergence3d: the gear file whose 3-D mesh (`dim = 3`) is the model.
    #[arg(long, default_value = "meshes/gears/rig_gears.toml")]
    pub gears: PathBuf,
    /// tooth3d, convergence3d: load positions along the path of contact (strips across the face).
    #[arg(long, default_value_t = 17)]
    pub positions: usize,
    /// tooth3d: the mesh level (gmsh's `refine`: element sizes × refine).
    #[arg(long, default_value_t = 1.0)]
    pub refine: f64,
    /// convergence3d: the refinement levels, coarse to fine.
    #[arg(long, value_delimiter = ',', default_value = "2,1.4,1")]
    pub levels: Vec<f64>,
    /// Target number of unknowns (the mesh size h is chosen for it).
    #[arg(long, default_value_t = 300_000)]
    pub size: usize,
    /// Number of load cases solved with the one factor.
    #[arg(long, default_value_t = 17)]
    pub cases: usize,
    /// Fill-reducing ordering: auto (the cheaper of AMD and nd, as `gearfe static` does), amd,
    /// nd (our nested dissection) or metis (METIS's, in a build with the cargo feature
    /// `gearfe-fem/metis`).
    #[arg(long, default_value = "auto")]
    pub ordering: String,
    /// With `--ccx`: gearfe's one-case job and ccx's one-step run, alternated this many times
    /// (the medians and their ratio are printed; the K-step ccx run, and in tooth3d the
    /// independent runs, are skipped when > 1).
    #[arg(long, default_value_t = 1)]
    pub repeat: usize,
    /// Only the symbolic analysis: nnz(L), flops and the time of every ordering on the job's
    /// matrix (block, tooth3d), no numeric factorization.
    #[arg(long)]
    pub fill_only: bool,
    /// Also run CalculiX (`ccx`) on the same job and compare.
    #[arg(long)]
    pub ccx: bool,
    /// Working directory for the mesh and the CalculiX files.
    #[arg(long, default_value = "results/bench")]
    pub out: PathBuf,
}

const STEEL: Material = Material {
    youngs_modulus: 200e9,
    poisson_ratio: 0.3,
};
const BOX: [f64; 3] = [0.4, 0.2, 0.2];
/// Tet10 nodes per m³ at h = 1 m, measured with gmsh 4.8 on this box (nodes ≈ 7.65 V / h³).
const NODES_PER_VOLUME: f64 = 7.65;

/// Load case `j` of `k`: 10 kN on the tip face turning from −z (j = 0) towards −y and +x.
fn case_force(j: usize, k: usize) -> [f64; 3] {
    let t = std::f64::consts::PI * j as f64 / k.max(1) as f64;
    [1e3 * t.sin(), -1e4 * t.sin(), -1e4 * t.cos()]
}

/// `--ordering` as a [`Ordering`].
pub(super) fn parse_ordering(s: &str) -> Result<Ordering, String> {
    match s {
        "amd" => Ok(Ordering::Amd),
        "nd" => Ok(Ordering::NestedDissection),
        "metis" => Ok(Ordering::Metis),
        "auto" => Ok(Ordering::Auto),
        o => Err(format!("--ordering {o}: expected auto, amd, nd or metis")),
    }
}

/// The ordering's name as `--ordering` spells it.
pub(super) fn ordering_name(o: Ordering) -> &'static str {
    match o {
        Ordering::Amd => "amd",
        Ordering::NestedDissection => "nd",
        Ordering::Metis => "metis",
        Ordering::Auto => "auto",
        Ordering::Identity => "identity",
    }
}

/// The machine's load average over 1, 5 and 15 minutes (`/proc/loadavg`).
pub(super) fn load_average() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|_| "unknown".into())
}

/// The threads the factorization runs on (rayon's pool; `RAYON_NUM_THREADS` sets it).
pub(super) fn threads() -> usize {
    rayon::current_num_threads()
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    let m = v.len() / 2;
    if v.len() % 2 == 1 {
        v[m]
    } else {
        0.5 * (v[m - 1] + v[m])
    }
}

/// `repeat` paired runs, gearfe first in odd-numbered pairs and ccx first in even-numbered
/// ones (so that a load change on the machine hits both alike); `ours` returns (its wall time,
/// factorization GFLOP/s), `ccx` its wall time. Prints every pair and the medians; returns the
/// medians (gearfe, ccx).
pub(super) fn paired(
    repeat: usize,
    mut ours: impl FnMut() -> Result<(f64, f64), String>,
    mut ccx: impl FnMut() -> Result<f64, String>,
) -> Result<(f64, f64), String> {
    println!(
        "\n{repeat} paired one-case runs, {} threads, load average {} at the start:",
        threads(),
        load_average()
    );
    let (mut a, mut b) = (Vec::new(), Vec::new());
    for r in 0..repeat {
        let ((x, rate), y) = if r % 2 == 0 {
            let x = ours()?;
            (x, ccx()?)
        } else {
            let y = ccx()?;
            (ours()?, y)
        };
        println!(
            "  pair {}: gearfe {x:.2} s (factorization {rate:.1} GFLOP/s), ccx {y:.2} s, ccx/gearfe {:.2}",
            r + 1,
            y / x
        );
        a.push(x);
        b.push(y);
    }
    let (ma, mb) = (median(&mut a), median(&mut b));
    println!(
        "  median of {repeat}: gearfe {ma:.2} s, ccx {mb:.2} s, ccx/gearfe {:.2} (load average {} at the end)",
        mb / ma,
        load_average()
    );
    Ok((ma, mb))
}

/// Prints nnz(L), flops Σ c_j² and the ordering + symbolic time of AMD, our nested
/// dissection and METIS (where the build has it) on the assembled `sys`.
pub(super) fn print_fills(sys: &gearfe_fem::System) -> Result<(), String> {
    println!(
        "  {:<8} {:>12} {:>12} {:>14}",
        "ordering", "nnz(L)", "flops", "symbolic (s)"
    );
    for o in [Ordering::Amd, Ordering::NestedDissection, Ordering::Metis] {
        let t = Instant::now();
        match gearfe_fem::solver::fill(sys.n, &sys.col_ptr, &sys.row_idx, o) {
            Ok((l, f)) => println!(
                "  {:<8} {:>12.3e} {:>12.3e} {:>14.2}",
                ordering_name(o),
                l as f64,
                f,
                t.elapsed().as_secs_f64()
            ),
            Err(e) if o == Ordering::Metis => println!("  metis    ({e:?})"),
            Err(e) => return Err(format!("{e:?}")),
        }
    }
    Ok(())
}

/// Peak resident memory of this process (MiB), from `VmHWM` in /proc/self/status.
pub(super) fn peak_mib() -> Option<f64> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = s.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb / 1024.0)
}

fn run_tool(cmd: &mut Command, what: &str, hint: &str) -> Result<std::process::Output, String> {
    let out = cmd.output().map_err(|e| {
        if e.kind() == std::io::ErrorKind::NotFound {
            format!("{what} not found on PATH: {hint}")
        } else {
            format!("{what}: {e}")
        }
    })?;
    if !out.status.success() {
        let err = String::from_utf8_lossy(&out.stderr);
        let log = String::from_utf8_lossy(&out.stdout);
        let tail: Vec<&str> = log.lines().rev().take(10).collect();
        return Err(format!(
            "{what} failed ({}): {err}\n{}",
            out.status,
            tail.into_iter().rev().collect::<Vec<_>>().join("\n")
        ));
    }
    Ok(out)
}

/// Meshes the box with gmsh (tet10) for about `size` unknowns; returns the .msh path.
fn make_mesh(dir: &Path, size: usize) -> Result<PathBuf, String> {
    let v = BOX.iter().product::<f64>();
    let h = (NODES_PER_VOLUME * 3.0 * v / size as f64).cbrt();
    let geo = dir.join("box.geo");
    let text = format!(
        "// Cantilever block for `gearfe bench`: clamp at x = 0, tip at x = {}.\n\
         SetFactory(\"OpenCASCADE\");\nBox(1) = {{0, 0, 0, {}, {}, {}}};\n\
         Mesh.CharacteristicLengthMin = {h};\nMesh.CharacteristicLengthMax = {h};\n\
         Physical Volume(\"solid\") = {{1}};\nPhysical Surface(\"clamp\") = {{1}};\n\
         Physical Surface(\"tip\") = {{2}};\n",
        BOX[0], BOX[0], BOX[1], BOX[2]
    );
    std::fs::write(&geo, text).map_err(|e| format!("{}: {e}", geo.display()))?;
    let msh = dir.join(format!("box_{size}.msh"));
    let t = Instant::now();
    Gmsh::new(Mode::Mesh { dim: 3, order: 2 })
        .encoding(Encoding::Binary)
        .hint("; the bench meshes its block with it")
        .run(&geo, &msh)
        .map_err(|e| e.to_string())?;
    eprintln!(
        "gmsh: h = {:.2} mm, {:.1} s",
        h * 1e3,
        t.elapsed().as_secs_f64()
    );
    Ok(msh)
}

/// Our timings and results.
struct Ours {
    n: usize,
    ordering: Ordering,
    flops: f64,
    times: Vec<(&'static str, f64)>,
    nnz_l: usize,
    gflops: f64,
    peak_mib: Option<f64>,
    u: Vec<Vec<f64>>,
    solve1: f64,
    solve_k: f64,
}

/// Builds, factors and solves the job on `mesh`; returns our numbers, the load cases and the
/// clamped nodes.
fn run_ours(
    mesh: &Mesh,
    read_s: f64,
    cases: usize,
    ordering: Ordering,
) -> Result<(Ours, Vec<LoadCase>, Vec<usize>), String> {
    let e = |e: gearfe_fem::FemError| e.to_string();
    let t = Instant::now();
    let mut m = Model::new(mesh, Analysis::Solid3d, STEEL, 1.0).map_err(e)?;
    m.fix_group("clamp", &[0, 1, 2], None).map_err(e)?;
    let clamp = m
        .group_nodes(m.group("clamp", &[2], "the clamp").map_err(e)?)
        .map_err(e)?;
    let mut lc = Vec::new();
    for j in 0..cases {
        let mut c = LoadCase::new(&m);
        c.add(&m, "tip", LoadKind::Force(case_force(j, cases)))
            .map_err(e)?;
        lc.push(c);
    }
    let model_s = t.elapsed().as_secs_f64();
    let t = Instant::now();
    let sys = assemble(&m).map_err(e)?;
    let asm = t.elapsed().as_secs_f64();
    let f = factorize_with(&m, &sys, ordering).map_err(e)?;
    let t = Instant::now();
    let u1 = solve(&sys, &f, &lc[..1]);
    let solve1 = t.elapsed().as_secs_f64();
    let t = Instant::now();
    let u = solve(&sys, &f, &lc);
    let solve_k = t.elapsed().as_secs_f64();
    if max_rel_diff(&u1[0], &u[0]) > 1e-12 {
        return Err("the 1-case and the K-case solves differ".into());
    }
    let s = &f.stats;
    let ours = Ours {
        n: sys.n,
        ordering: s.ordering,
        flops: s.flops,
        times: vec![
            ("read mesh", read_s),
            ("model + loads", model_s),
            ("assembly", asm),
            ("ordering + symbolic", s.symbolic_s),
            ("numeric factorization", s.numeric_s),
        ],
        nnz_l: s.nnz_l,
        gflops: s.flops / s.numeric_s.max(1e-9) / 1e9,
        peak_mib: peak_mib(),
        u,
        solve1,
        solve_k,
    };
    Ok((ours, lc, clamp))
}

/// max_i |a_i − b_i| / max_i |a_i| over whole vectors.
pub(super) fn max_rel_diff(a: &[f64], b: &[f64]) -> f64 {
    let d = a
        .iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max);
    d / a.iter().map(|v| v.abs()).fold(f64::MIN_POSITIVE, f64::max)
}

/// The largest of [`max_rel_diff`] over the cases of `ours` against `other`, and where it is
/// (case, DOF).
pub(super) fn largest_difference(ours: &[Vec<f64>], other: &[Vec<f64>]) -> (f64, (usize, usize)) {
    let (mut diff, mut at) = (0.0, (0, 0));
    for (j, (o, c)) in ours.iter().zip(other).enumerate() {
        let d = max_rel_diff(o, c);
        if d > diff {
            let i =
                (0..o.len()).max_by(|&a, &b| (o[a] - c[a]).abs().total_cmp(&(o[b] - c[b]).abs()));
            (diff, at) = (d, (j, i.unwrap_or(0)));
        }
    }
    (diff, at)
}

/// Runs ccx on `stem`.inp in `dir`; returns (wall time s, solver named in its output).
pub(super) fn run_ccx(dir: &Path, stem: &str) -> Result<(f64, String), String> {
    let t = Instant::now();
    let out = run_tool(
        Command::new("ccx")
            .arg("-i")
            .arg(stem)
            .current_dir(dir)
            .env("OMP_NUM_THREADS", "2")
            .env("CCX_NPROC_EQUATION_SOLVER", "2"),
        "ccx",
        "install CalculiX with bench/install_ccx.sh (Debian package calculix-ccx)",
    )?;
    let wall = t.elapsed().as_secs_f64();
    let log = String::from_utf8_lossy(&out.stdout).to_lowercase();
    let _ = std::fs::write(dir.join(format!("{stem}.log")), log.as_bytes());
    let solver = ["pardiso", "pastix", "spooles", "iterative"]
        .into_iter()
        .find(|s| log.contains(s))
        .unwrap_or("unknown");
    Ok((wall, solver.to_string()))
}

/// Runs the benchmark.
pub fn run(args: Args) -> Result<(), String> {
    match args.mode.as_str() {
        "block" => {}
        "tooth3d" => return super::bench_tooth::run_tooth(&args),
        "convergence3d" => return super::bench_tooth::run_convergence(&args),
        m => {
            return Err(format!(
                "--mode {m}: expected block, tooth3d or convergence3d"
            ))
        }
    }
    let ordering = parse_ordering(&args.ordering)?;
    if args.size < 1000 || args.cases == 0 || args.repeat == 0 {
        return Err("--size must be ≥ 1000 unknowns, --cases and --repeat ≥ 1".into());
    }
    std::fs::create_dir_all(&args.out).map_err(|e| format!("{}: {e}", args.out.display()))?;
    let msh = make_mesh(&args.out, args.size)?;
    let t = Instant::now();
    let mesh = gearfe_msh::read(&msh).map_err(|e| e.to_string())?;
    let read_s = t.elapsed().as_secs_f64();
    if args.fill_only {
        let e = |e: gearfe_fem::FemError| e.to_string();
        let mut m = Model::new(&mesh, Analysis::Solid3d, STEEL, 1.0).map_err(e)?;
        m.fix_group("clamp", &[0, 1, 2], None).map_err(e)?;
        let sys = assemble(&m).map_err(e)?;
        println!(
            "gearfe bench: tet10 block, {} nodes, {} unknowns, symbolic analysis only",
            mesh.nodes.len(),
            sys.n
        );
        return print_fills(&sys);
    }
    let (ours, cases, clamp) = run_ours(&mesh, read_s, args.cases, ordering)?;
    let k = args.cases;
    println!(
        "gearfe bench: tet10 block, {} nodes, {} unknowns, ordering {} (asked: {})",
        mesh.nodes.len(),
        ours.n,
        ordering_name(ours.ordering),
        args.ordering
    );
    println!("threads: {}, load average {}", threads(), load_average());
    for (what, s) in &ours.times {
        println!("  {what:<28} {s:9.3} s");
    }
    println!("  {:<28} {:9.3} s", "solve, 1 case", ours.solve1);
    println!(
        "  {:<28} {:9.3} s",
        format!("solve, {k} cases"),
        ours.solve_k
    );
    println!("  {:<28} {:9.3e}", "nnz(L)", ours.nnz_l as f64);
    println!("  {:<28} {:9.3e}", "flops (Σ c_j²)", ours.flops);
    println!("  {:<28} {:9.2} GFLOP/s", "factorization rate", ours.gflops);
    if let Some(p) = ours.peak_mib {
        println!("  {:<28} {:9.0} MiB", "peak memory (VmHWM)", p);
    }
    let total = |solve: f64| ours.times.iter().map(|t| t.1).sum::<f64>() + solve;
    let (t1, tk) = (total(ours.solve1), total(ours.solve_k));
    println!(
        "  {:<28} {:9.3} s (1 case), {:.3} s ({k} cases)",
        "total", t1, tk
    );
    if !args.ccx {
        return Ok(());
    }
    let dir = &args.out;
    let title = "gearfe bench cantilever block";
    let e = |e: gearfe_fem::FemError| e.to_string();
    write_deck(
        &dir.join("bench1.inp"),
        title,
        &mesh,
        STEEL,
        &clamp,
        &cases[..1],
    )
    .map_err(e)?;
    if args.repeat > 1 {
        let (_, solver) = run_ccx(dir, "bench1")?;
        println!("CalculiX equation solver: {solver}");
        let ours1 = || {
            let t = Instant::now();
            let mesh = gearfe_msh::read(&msh).map_err(|e| e.to_string())?;
            let read_s = t.elapsed().as_secs_f64();
            let (o, _, _) = run_ours(&mesh, read_s, 1, ordering)?;
            Ok((
                o.times.iter().map(|t| t.1).sum::<f64>() + o.solve1,
                o.gflops,
            ))
        };
        paired(args.repeat, ours1, || run_ccx(dir, "bench1").map(|r| r.0))?;
        let steps = read_dat(&dir.join("bench1.dat"), mesh.nodes.len()).map_err(e)?;
        let (diff, _) = largest_difference(&ours.u[..1], &steps);
        println!("  max |u_ccx − u_gearfe| / max |u_gearfe|, case 0: {diff:.2e}");
        return Ok(());
    }
    write_deck(&dir.join("benchk.inp"), title, &mesh, STEEL, &clamp, &cases).map_err(e)?;
    let (c1, solver) = run_ccx(dir, "bench1")?;
    let (ck, _) = run_ccx(dir, "benchk")?;
    let steps = read_dat(&dir.join("benchk.dat"), mesh.nodes.len()).map_err(e)?;
    if steps.len() != k {
        return Err(format!(
            "benchk.dat holds {} displacement blocks, expected {k}",
            steps.len()
        ));
    }
    let (diff, at) = largest_difference(&ours.u, &steps);
    println!("\nCalculiX ({solver}), {k} cases as {k} *STATIC steps in one run:");
    println!(
        "  {:<10} {:>12} {:>12} {:>8}",
        "cases", "gearfe (s)", "ccx (s)", "ccx/ours"
    );
    println!("  {:<10} {:>12.2} {:>12.2} {:>8.2}", 1, t1, c1, c1 / t1);
    println!("  {:<10} {:>12.2} {:>12.2} {:>8.2}", k, tk, ck, ck / tk);
    println!("  max |u_ccx − u_gearfe| / max |u_gearfe| over {k} cases: {diff:.2e}");
    let (j, i) = at;
    if diff > 0.0 {
        let x = mesh.nodes[i / 3];
        println!(
            "  largest in case {j}, node {} at ({:.4}, {:.4}, {:.4}) m, u{}: gearfe {:.6e} m, ccx {:.6e} m",
            i / 3 + 1, x[0], x[1], x[2], ["x", "y", "z"][i % 3], ours.u[j][i], steps[j][i]
        );
    }
    Ok(())
}
