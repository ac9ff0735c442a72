//! Section 4 of the report: what changed and why, in plain words, each finding computed from
//! the inputs and results.

use super::stiffness::{analytic_meshes, normal_mean, transverse_mean};
use super::Report;
use gearfe_components::shaft::beam::body_torsional_rigidity;
use std::fmt::Write as _;

/// Plain-words findings, each computed from the inputs and results.
pub(super) fn findings_section(r: &Report, s: &mut String) {
    let paper = &r.modal.paper_lpm;
    let st = &r.stiffness.content;
    let _ = writeln!(s, "## 4. What changed and why\n");
    let analytic = analytic_meshes(r.rig);
    for m in &paper.meshes {
        if let Some(fe) = st.gear_meshes.get(&m.name) {
            let _ = writeln!(
                s,
                "- **{}**: the FE mesh stiffness is {:.0}× the paper's{}.",
                m.name,
                normal_mean(r, m).unwrap_or(fe.mean_n_per_m) / m.k_n_per_m,
                analytic
                    .iter()
                    .find(|(k, _)| k == &m.name)
                    .and_then(|(_, r)| r.as_ref().ok())
                    .map(|row| {
                        let iso_th = row.iso_n_per_m() / row.iso.c_m;
                        let pem = row.pem_plane_strain.mean;
                        format!(
                            "; on the transverse line of action {:.2}× ISO 6336's theoretical \
                             c_γα·b / C_M and {:.2}× the potential-energy method's. The paper's \
                             value is not a stiffness of steel teeth of this size: the two \
                             independent models give {:.0}× and {:.0}× it. Where the FE is \
                             stiffer than the PEM, the classical PEM's beam is softer than the \
                             tooth's thick fillet (crates/gear/tests/tooth_fe.rs, \
                             profile_pem_fe.rs)",
                            transverse_mean(fe) / iso_th,
                            transverse_mean(fe) / pem,
                            iso_th / m.k_n_per_m,
                            pem / m.k_n_per_m,
                        )
                    })
                    .unwrap_or_default()
            );
        } else {
            let _ = writeln!(
                s,
                "- **{}**: no FE value in this run (not in `fe.stages` of the rig file); the LPM \
                 keeps the paper's {:.4e} N/m.",
                m.name, m.k_n_per_m
            );
        }
    }
    let mat = &r.rig.components.material;
    let g = mat.shear_modulus_pa();
    for sh in &paper.shafts {
        // G·J of the shaft's body (its plain segment) in the components file.
        let Some((gj, d)) = r
            .rig
            .components
            .shafts
            .iter()
            .find(|c| c.name == sh.name)
            .and_then(|c| body_torsional_rigidity(c, mat))
        else {
            continue;
        };
        let fe = st.shafts.get(&sh.name).map(|x| x.torsional_n_m_per_rad);
        let _ = writeln!(
            s,
            "- **{}**: the paper's {:.4e} N·m/rad is the torsional stiffness of a {} mm steel \
             shaft (the body diameter of the assumed layout) only {:.1} mm long (G·J/k with G = {:.3e} Pa){}{}.",
            sh.name,
            sh.k_n_m_per_rad,
            d * 1e3,
            gj / sh.k_n_m_per_rad * 1e3,
            g,
            fe.map(|f| format!(
                "; the FE of the assumed shaft layout gives {:.4e} ({:.3}× the paper's)",
                f,
                f / sh.k_n_m_per_rad
            ))
            .unwrap_or_default(),
            sh.fitted_from_mode
                .map(|m| format!(
                    "; the preset's value is itself fitted to Table 6 mode {m} (Table 4's value fails that mode)"
                ))
                .unwrap_or_default()
        );
    }
    // Bearings: the printed k_y/k_x and the size ordering.
    let ratios: Vec<String> = paper
        .bearings
        .iter()
        .map(|b| format!("{} {:.4}", b.name, b.ky_n_per_m / b.kx_n_per_m))
        .collect();
    let _ = writeln!(
        s,
        "- **Bearings**: the paper's k_y/k_x is {} — one ratio for four different bearings of two \
         types, which no bearing model gives (ours depends on the load direction, clearance and \
         roller phase).",
        ratios.join(", ")
    );
    let comps = &r.rig.components.bearings;
    let bore = |n: &str| comps.iter().find(|b| b.name == n).map(|b| b.bore_m);
    let mut pairs = Vec::new();
    for a in &paper.bearings {
        for b in &paper.bearings {
            let same_kind = comps.iter().find(|c| c.name == a.name).map(|c| &c.kind)
                == comps.iter().find(|c| c.name == b.name).map(|c| &c.kind);
            if let (Some(da), Some(db)) = (bore(&a.name), bore(&b.name)) {
                if same_kind && da > db && a.kx_n_per_m < b.kx_n_per_m {
                    pairs.push(format!(
                        "{} (bore {:.0} mm) is {:.0} % softer than {} (bore {:.0} mm)",
                        a.name,
                        da * 1e3,
                        100.0 * (1.0 - a.kx_n_per_m / b.kx_n_per_m),
                        b.name,
                        db * 1e3
                    ));
                }
            }
        }
    }
    if !pairs.is_empty() {
        let _ = writeln!(
            s,
            "  In the paper the larger bearing of a type is the softer: {}; a larger bearing of \
             the same series has longer, larger rollers and is stiffer.",
            pairs.join("; ")
        );
    }
    let _ = writeln!(
        s,
        "  At the paper's 1 N·m the bearings carry little more than the gears' weight, so \
         clearance and contact nonlinearity dominate: the LPM gets the tangent stiffness at that \
         reaction (`stiffness/components/components.json` has the load–deflection tables)."
    );
    // Frequencies: the mode that moved most, FE and paper modes paired by shape (MAC).
    let pairs: Vec<_> = r
        .modal
        .fe_to_paper
        .iter()
        .enumerate()
        .filter_map(|(j, x)| x.map(|(i, mac)| (&r.modal.fe.modes[j], &r.modal.paper.modes[i], mac)))
        .filter(|(_, p, _)| p.frequency_hz > 0.0)
        .collect();
    let unpaired = r.modal.fe_to_paper.iter().filter(|x| x.is_none()).count();
    let moved = pairs.iter().max_by(|a, b| {
        (a.0.frequency_hz / a.1.frequency_hz)
            .ln()
            .abs()
            .total_cmp(&(b.0.frequency_hz / b.1.frequency_hz).ln().abs())
    });
    if let Some((fe, p, mac)) = moved {
        let _ = writeln!(
            s,
            "- **Frequencies**: {} of {} FE-model modes have the shape of a paper-model mode \
             (MAC > ½); of those, the largest change is paper mode {} ({:.1} Hz) → FE mode {} \
             ({:.1} Hz, MAC {mac:.3}, {}). The paper's LPM matches its measured column with \
             stiffnesses that are not those of the parts (above); the FE stiffnesses are those \
             of the assumed geometry (shaft layout, bearing internals, clearances, face widths: \
             see the part files), so the measured column tests those assumptions more than the \
             solver.",
            r.modal.fe_to_paper.len() - unpaired,
            r.modal.fe_to_paper.len(),
            p.mode,
            p.frequency_hz,
            fe.mode,
            fe.frequency_hz,
            fe.name
        );
    }
}
