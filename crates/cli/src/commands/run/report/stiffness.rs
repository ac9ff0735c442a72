//! Section 1 of the report: every stiffness beside the paper's and an independent analytical
//! value, and the lookups of those values (also used by the ratio plot and the findings).

use super::{e4, opt, ratio, Report};
use crate::commands::run::plot::Group;
use crate::commands::run::rig::Rig;
use gearfe_gear::analytic::stage_comparison::{analytic_stages, stage_comparison, StageComparison};
use std::fmt::Write as _;

/// The analytical rows (PEM, ISO 6336) of the gear file's stages, by the stage's name.
pub(super) fn analytic_meshes(rig: &Rig) -> Vec<(String, Result<StageComparison, String>)> {
    match analytic_stages(&rig.gears) {
        Ok(stages) => stages
            .iter()
            .map(|s| {
                // The loop torque on each pinion (in the paper's rig both sit on the input shaft).
                let row = stage_comparison(s, rig.operating.torque_n_m).map_err(|e| e.to_string());
                (s.name.clone(), row)
            })
            .collect(),
        Err(e) => vec![("all".into(), Err(e.to_string()))],
    }
}

/// The FE value `k` of mesh `m` normal to the flank, comparable with the paper's Table 2 K_m
/// (`k_t / cosⁿβ` of a transverse FE value, n the LPM file's `helix_cos_power`).
fn normal(r: &Report, m: &gearfe_lpm::lpm_file::MeshSpec, k: f64) -> f64 {
    let direction = r
        .stiffness
        .content
        .mesh_directions
        .get(&m.name)
        .copied()
        .unwrap_or(gearfe_lpm::stiffness_file::Direction::NormalToFlank);
    gearfe_lpm::stiffness_file::normal_to_flank(
        k,
        direction,
        m.helix_angle_deg,
        r.modal.paper_lpm.options.helix_cos_power,
    )
}

/// The FE mean of mesh `m` normal to the flank (see [`normal`]), if the FE computed it.
pub(super) fn normal_mean(r: &Report, m: &gearfe_lpm::lpm_file::MeshSpec) -> Option<f64> {
    let fe = r.stiffness.content.gear_meshes.get(&m.name)?;
    Some(normal(r, m, fe.mean_n_per_m))
}

/// The FE mean on the transverse line of action: `fe.transverse_line_of_action` of a helical
/// entry (whose mean is the normal K_m the LPM expects), else the mean itself.
pub(super) fn transverse_mean(m: &gearfe_lpm::stiffness_file::MeshStiffness) -> f64 {
    m.fe.as_ref()
        .and_then(|f| f["transverse_line_of_action"]["mean_n_per_m"].as_f64())
        .unwrap_or(m.mean_n_per_m)
}

pub(super) fn shaft_beam(components: &serde_json::Value, name: &str) -> Option<f64> {
    components["shafts"]
        .as_array()?
        .iter()
        .find(|s| s["name"] == name)?["beam_n_m_per_rad"]
        .as_f64()
}

/// An analytical model's tangent (k_x, k_y) of a bearing entry, from its
/// `fe.analytical_tangent_n_per_m.<model>` (`palmgren`, `iso16281_straight`, …).
pub(super) fn bearing_analytic(
    b: Option<&gearfe_lpm::stiffness_file::BearingStiffness>,
    model: &str,
) -> Option<(f64, f64)> {
    let v = &b?.fe.as_ref()?["analytical_tangent_n_per_m"][model];
    Some((v[0].as_f64()?, v[1].as_f64()?))
}

pub(super) fn stiffness_section(r: &Report, s: &mut String) {
    let rig = r.rig;
    let st = &r.stiffness.content;
    let paper = &r.modal.paper_lpm;
    let _ = writeln!(s, "## 1. Stiffnesses\n");
    let _ = writeln!(
        s,
        "FE: this run (`stiffness.json`). Paper: Tables 2–5 as `{}` reads them. Analytical: an \
         independent model of the same part (ISO 6336-1 Method B c_γα·b and the potential-energy \
         method for the meshes; Σ G·J/L of the segments between the gear seats for the shafts; \
         Palmgren line contact with the discrete-roller load distribution (Harris), and \
         ISO/TS 16281's roller slices, for the bearings). A dash: no value of that kind.\n",
        rig.lpm_file.display()
    );
    let _ = writeln!(
        s,
        "![FE / paper and FE / analytical](stiffness_ratios.svg)\n"
    );
    let _ = writeln!(s, "### Gear meshes (N/m, along the line of action)\n");
    let _ = writeln!(
        s,
        "The FE computes the transverse line-of-action stiffness k_t (FE_t), which the LPM uses \
         as it is and which is comparable with ISO and the PEM; beside the paper's Table 2 K_m \
         (normal to the flank) it is shown as K_m = k_t / cos²β. ISO's c_γα includes its factor C_M (ISO 6336-1: 0.8) for real gears' \
         deviations; an ideal FE model is compared with c_γα / C_M (ISO's theoretical value).\n"
    );
    let _ = writeln!(
        s,
        "| mesh | FE mean K_m (normal) | FE min / max (normal) | FE on the transverse line of action | paper | ISO c_γα·b | ISO c_γα·b / C_M | PEM mean (plane strain) | FE/paper | FE_t/(ISO/C_M) | FE_t/PEM |\n|---|---|---|---|---|---|---|---|---|---|---|"
    );
    let analytic = analytic_meshes(rig);
    for m in &paper.meshes {
        let fe = st.gear_meshes.get(&m.name);
        let row = analytic
            .iter()
            .find(|(k, _)| k == &m.name)
            .and_then(|(_, r)| r.as_ref().ok());
        let iso = row.map(|r| r.iso_n_per_m());
        let iso_th = row.map(|r| r.iso_n_per_m() / r.iso.c_m);
        let pem = row.map(|r| r.pem_plane_strain.mean);
        let fe_mean = normal_mean(r, m);
        let fe_t = fe.map(transverse_mean);
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {}{} | {} | {} | {} | {} | {} | {} |",
            m.name,
            fe_mean
                .map(e4)
                .unwrap_or_else(|| "not computed (paper value kept)".into()),
            fe.and_then(|f| Some(format!(
                "{} / {}",
                e4(normal(r, m, f.min_n_per_m?)),
                e4(normal(r, m, f.max_n_per_m?))
            )))
            .unwrap_or_else(|| "—".into()),
            opt(fe_t),
            e4(m.k_n_per_m),
            if m.fitted_from_mode.is_some() {
                " (fitted)"
            } else {
                ""
            },
            opt(iso),
            opt(iso_th),
            opt(pem),
            ratio(fe_mean, Some(m.k_n_per_m)),
            ratio(fe_t, iso_th),
            ratio(fe_t, pem),
        );
    }
    for stage in &rig.stages {
        let _ = writeln!(
            s,
            "\n![{stage} mesh stiffness over a pinion revolution](stiffness/{stage}/mesh_stiffness.svg)"
        );
    }
    for (k, r) in &analytic {
        if let Err(e) = r {
            let _ = writeln!(s, "\nAnalytical mesh stiffness of {k} not available: {e}");
        }
    }
    let _ = writeln!(
        s,
        "\n### Shafts (N·m/rad, torsion between the two gear seats)\n"
    );
    let _ = writeln!(
        s,
        "| shaft | FE | paper (Table 4) | Σ G·J/L | FE/paper | FE/(G·J/L) |\n|---|---|---|---|---|---|"
    );
    for sh in &paper.shafts {
        let fe = st.shafts.get(&sh.name).map(|x| x.torsional_n_m_per_rad);
        let beam = shaft_beam(&r.stiffness.components, &sh.name);
        let _ = writeln!(
            s,
            "| {} | {} | {}{} | {} | {} | {} |",
            sh.name,
            opt(fe),
            e4(sh.k_n_m_per_rad),
            sh.fitted_from_mode
                .map(|m| format!(" (fitted to mode {m})"))
                .unwrap_or_default(),
            opt(beam),
            ratio(fe, Some(sh.k_n_m_per_rad)),
            ratio(fe, beam),
        );
    }
    let model = if r.rig.bearing_fe.is_empty() {
        format!(
            "Palmgren / Harris for every bearing at the `{}` level (`fe.bearing_fe` of the rig \
             file names the bearings whose FE contact models run at each level)",
            r.rig.level
        )
    } else {
        let others = if r.rig.bearing_fe.len() < r.rig.components.bearings.len() {
            ", Palmgren / Harris for the others"
        } else {
            ""
        };
        format!(
            "the 2-D FE contact model for {} (`fe.bearing_fe.{}` of the rig file){others}",
            r.rig.bearing_fe.join(", "),
            r.rig.level
        )
    };
    let _ = writeln!(
        s,
        "\n### Bearings (N/m, one bearing, tangent at the operating load)\n\nBearing model of this run: {model}.\n"
    );
    let _ = writeln!(
        s,
        "The LPM's bearing spring is the support: the bearing in series with the shaft's bending \
         at the gear seat and the housing (`fe.support` of each entry says how).\n"
    );
    let _ = writeln!(
        s,
        "![bearing load–deflection: tangent and secant stiffness per model](bearing_curves.svg)\n"
    );
    if let Some(svg) = &r.stiffness.bearing_deformed_svg {
        let _ = writeln!(
            s,
            "![the FE bearings at their operating reaction, undeformed (grey) and deformed (exaggerated), contact forces as arrows]({})\n",
            svg.display()
        );
    }
    let _ = writeln!(
        s,
        "| bearing | model | load (N) | support k_x | support k_y | bearing alone k_x | bearing alone k_y | shaft bending k | paper k_x | paper k_y | Palmgren k_x | Palmgren k_y | ISO/TS 16281 k_x | ISO/TS 16281 k_y | support/paper x | support/paper y |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
    );
    for b in &paper.bearings {
        let fe = st.bearings.get(&b.name);
        let an = bearing_analytic(fe, "palmgren");
        let iso = bearing_analytic(fe, "iso16281_straight");
        let model = fe
            .and_then(|f| f.fe.as_ref()?["bearing_model"].as_str())
            .map(|m| {
                if m.starts_with("analytical") {
                    "Palmgren"
                } else {
                    "FE"
                }
            })
            .unwrap_or("—");
        let alone = fe.and_then(bearing_alone);
        let bend = fe.and_then(|f| f.fe.as_ref()?["support"]["shaft_bending_n_per_m"][0].as_f64());
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            b.name,
            model,
            fe.and_then(|f| f.load_n)
                .map(|x| format!("{x:.1}"))
                .unwrap_or_else(|| "—".into()),
            opt(fe.map(|f| f.kx_n_per_m)),
            opt(fe.map(|f| f.ky_n_per_m)),
            opt(alone.map(|a| a.0)),
            opt(alone.map(|a| a.1)),
            opt(bend),
            e4(b.kx_n_per_m),
            e4(b.ky_n_per_m),
            opt(an.map(|a| a.0)),
            opt(an.map(|a| a.1)),
            opt(iso.map(|a| a.0)),
            opt(iso.map(|a| a.1)),
            ratio(fe.map(|f| f.kx_n_per_m), Some(b.kx_n_per_m)),
            ratio(fe.map(|f| f.ky_n_per_m), Some(b.ky_n_per_m)),
        );
    }
}

/// The bearing alone (k_x, k_y) of a support entry (`fe.bearing_alone_n_per_m`), else the
/// entry's own values.
pub(super) fn bearing_alone(
    b: &gearfe_lpm::stiffness_file::BearingStiffness,
) -> Option<(f64, f64)> {
    match b.fe.as_ref().map(|f| &f["bearing_alone_n_per_m"]) {
        Some(v) if v.is_array() => Some((v[0].as_f64()?, v[1].as_f64()?)),
        _ => Some((b.kx_n_per_m, b.ky_n_per_m)),
    }
}

/// FE/paper and FE/analytical of every stiffness (meshes: against ISO's theoretical c_γα·b/C_M
/// on the transverse line of action; bearings: k_x and k_y).
pub(super) fn ratio_groups(r: &Report) -> Vec<Group> {
    let st = &r.stiffness.content;
    let paper = &r.modal.paper_lpm;
    let analytic = analytic_meshes(r.rig);
    let q = |a: Option<f64>, b: Option<f64>| Some(a? / b?);
    let mut g = Vec::new();
    for m in &paper.meshes {
        let entry = st.gear_meshes.get(&m.name);
        let iso_th = analytic
            .iter()
            .find(|(k, _)| k == &m.name)
            .and_then(|(_, x)| x.as_ref().ok())
            .map(|x| x.iso_n_per_m() / x.iso.c_m);
        g.push(Group {
            label: m.name.clone(),
            values: vec![
                q(normal_mean(r, m), Some(m.k_n_per_m)),
                q(entry.map(transverse_mean), iso_th),
            ],
        });
    }
    for sh in &paper.shafts {
        let fe = st.shafts.get(&sh.name).map(|x| x.torsional_n_m_per_rad);
        let beam = shaft_beam(&r.stiffness.components, &sh.name);
        g.push(Group {
            label: sh.name.clone(),
            values: vec![q(fe, Some(sh.k_n_m_per_rad)), q(fe, beam)],
        });
    }
    for b in &paper.bearings {
        let fe = st.bearings.get(&b.name);
        let an = bearing_analytic(fe, "palmgren");
        let alone = fe.and_then(bearing_alone);
        for (axis, k_fe, k_alone, k_paper, k_an) in [
            (
                "x",
                fe.map(|f| f.kx_n_per_m),
                alone.map(|a| a.0),
                b.kx_n_per_m,
                an.map(|a| a.0),
            ),
            (
                "y",
                fe.map(|f| f.ky_n_per_m),
                alone.map(|a| a.1),
                b.ky_n_per_m,
                an.map(|a| a.1),
            ),
        ] {
            // The support against the paper's spring; the bearing alone against Palmgren
            // (1 where the bearing model is Palmgren itself).
            g.push(Group {
                label: format!("{}.k{axis}", b.name),
                values: vec![q(k_fe, Some(k_paper)), q(k_alone, k_an)],
            });
        }
    }
    g
}
