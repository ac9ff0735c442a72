//! Contact-resolution study of one FE bearing: its meshes regenerated (by `bearing::geo` and
//! gmsh) with the components file's `fe.h_contact_m` times each factor, into a scratch folder (never
//! `meshes/`), and the FE tangent along the operating load at the operating reaction and at every
//! load of `fe.loads_n` compared with Palmgren / Harris and ISO/TS 16281 (straight rollers):
//!
//! `cargo run --release -p gearfe-components --example bearing_fe_resolution -- COMPONENTS_FILE.toml NAME SCRATCH_DIR FACTOR...`
//!
//! e.g. `... pipelines/components.toml 33208 /tmp/bearing_study 1 0.5 0.25`. Needs gmsh the
//! first time (a mesh whose `.geo` is unchanged is reused). Optional `GRADING=g` replaces the
//! components file's grading, `ALGORITHM=n` its gmsh `mesh_algorithm`. Prints one table row per level,
//! phase and load (markdown), then, per level and phase, at the operating reaction and at the
//! table's first load, every loaded roller's FE approach in parts against the 2-D line-contact
//! law ([`gearfe_components::bearing::hertz::roller_stack`]) and Palmgren's two contacts.

use gearfe_components::bearing::analytical_models_at;
use gearfe_components::bearing::fe::fe_bearing;
use gearfe_components::bearing::geo::section;
use gearfe_components::bearing::palmgren::contact_approach_m;
use gearfe_components::components_file::ComponentsFile;

/// Tangent along the unit vector e with the ring free across: 1 / (e·K⁻¹·e).
fn along(k: [[f64; 2]; 2], e: [f64; 2]) -> f64 {
    let det = k[0][0] * k[1][1] - k[0][1] * k[1][0];
    let c = [
        [k[1][1] / det, -k[0][1] / det],
        [-k[1][0] / det, k[0][0] / det],
    ];
    1.0 / (e[0] * (c[0][0] * e[0] + c[0][1] * e[1]) + e[1] * (c[1][0] * e[0] + c[1][1] * e[1]))
}

fn main() {
    let a: Vec<String> = std::env::args().collect();
    if a.len() < 5 {
        eprintln!("usage: bearing_fe_resolution COMPONENTS_FILE NAME SCRATCH_DIR FACTOR...");
        std::process::exit(2);
    }
    let c0 = ComponentsFile::load(std::path::Path::new(&a[1])).unwrap_or_else(|e| {
        eprintln!("{e}");
        std::process::exit(1)
    });
    let Some(idx) = c0.bearings.iter().position(|b| b.name == a[2]) else {
        eprintln!("no bearing '{}' in {}", a[2], a[1]);
        std::process::exit(1)
    };
    let scratch = std::path::absolute(&a[3]).expect("scratch path");
    std::fs::create_dir_all(&scratch).expect("scratch dir");
    let factors: Vec<f64> = a[4..].iter().map(|s| s.parse().expect("factor")).collect();
    let grading: Option<f64> = std::env::var("GRADING").ok().map(|g| g.parse().unwrap());
    let algorithm: Option<u32> = std::env::var("ALGORITHM").ok().map(|g| g.parse().unwrap());
    let b0 = &c0.bearings[idx];
    let fe0 = b0.fe.clone().expect("bearing has no fe entry");
    let an = analytical_models_at(b0, &fe0.loads_n).unwrap();
    let f = b0.operating_force_n;
    let fm = f[0].hypot(f[1]);
    let e = [f[0] / fm, f[1] / fm];
    println!(
        "| h_c (µm) | grading | phase | nodes | contact candidates | time (s) | F (N) | FE tangent along F (N/m) | vs Palmgren | vs ISO straight |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|");
    for &fac in &factors {
        let mut c = c0.clone();
        let b = &mut c.bearings[idx];
        let fe = b.fe.as_mut().unwrap();
        fe.h_contact_m *= fac;
        if let Some(g) = grading {
            fe.grading = g;
        }
        if algorithm.is_some() {
            fe.mesh_algorithm = algorithm;
        }
        let tag = format!(
            "{}_hc{:.3}um_g{}_a{}",
            b.name,
            fe.h_contact_m * 1e6,
            fe.grading,
            fe.mesh_algorithm.unwrap_or(0)
        );
        fe.mesh = scratch.join(&tag).display().to_string();
        let (hc, gr) = (fe.h_contact_m, fe.grading);
        let b = c.bearings[idx].clone();
        let t0 = std::time::Instant::now();
        let r = fe_bearing(&c, &b).unwrap_or_else(|e| {
            eprintln!("{tag}: {e}");
            std::process::exit(1)
        });
        let r = r.expect("fe entry");
        eprintln!("{tag}: {:.1} s", t0.elapsed().as_secs_f64());
        let sec = section(&b);
        let (em, nu) = (c.material.youngs_modulus_pa, c.material.poisson_ratio);
        for (k, sets) in r.rollers.iter().enumerate() {
            for (s, what) in [(0, "operating"), (3, "first table load")] {
                eprintln!(
                    "  {tag} {} {what}: roller, Q_i, Q_o (N) | FE ring_i, roller, ring_o, approach (nm) | 2-D law ring_i, roller, ring_o, total (nm) | FE/2-D (approach) | FE/Palmgren",
                    r.curves.phases[k].phase
                );
                for q in &sets[s] {
                    let Some(law) =
                        sec.roller_stack(q.q_inner_n, b.roller_effective_length_m, em, nu)
                    else {
                        continue;
                    };
                    let pal = 2.0 * contact_approach_m(q.q_inner_n, b.roller_effective_length_m);
                    eprintln!(
                        "    {:>2} {:8.4} {:8.4} | {:7.3} {:7.3} {:7.3} {:7.3} | {:7.3} {:7.3} {:7.3} {:7.3} | {:.4} | {:.4}",
                        q.roller,
                        q.q_inner_n,
                        q.q_outer_n,
                        q.inner_ring_m * 1e9,
                        q.roller_m * 1e9,
                        q.outer_ring_m * 1e9,
                        q.approach_m * 1e9,
                        law.inner_ring_m * 1e9,
                        law.roller_m * 1e9,
                        law.outer_ring_m * 1e9,
                        law.total_m() * 1e9,
                        q.approach_m / law.total_m(),
                        q.approach_m / pal
                    );
                }
            }
        }
        for (k, p) in r.curves.phases.iter().enumerate() {
            let info = &r.meshes[k];
            let kf = along(p.operating.tangent_n_per_m, e);
            let kp = along(an[0].phases[k].operating.tangent_n_per_m, e);
            let ki = along(an[1].phases[k].operating.tangent_n_per_m, e);
            let row = |force: f64, kf: f64, kp: f64, ki: f64| {
                println!(
                    "| {:.3} | {gr} | {} | {} | {} | {:.1} | {force:.1} | {kf:.4e} | {:+.1} % | {:+.1} % |",
                    hc * 1e6,
                    p.phase,
                    info.nodes,
                    info.contact_candidates,
                    info.seconds,
                    100.0 * (kf / kp - 1.0),
                    100.0 * (kf / ki - 1.0)
                );
            };
            row(fm, kf, kp, ki);
            for (j, q) in p.curve.iter().enumerate() {
                row(
                    q.force_n,
                    q.tangent_n_per_m,
                    an[0].phases[k].curve[j].tangent_n_per_m,
                    an[1].phases[k].curve[j].tangent_n_per_m,
                );
            }
        }
    }
}
