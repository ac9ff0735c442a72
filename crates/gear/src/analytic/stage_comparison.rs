//! The gear file's stages side by side: PEM mean mesh stiffness, ISO 6336-1 c_γα·b and, for the
//! paper's two stages, its Tables 2–3 (in the test: the report of `gearfe run` takes the paper's
//! values from the LPM file).
//!
//! Data (paper Table 1; NOTES.md): stage 2 spur z 17/18, m 5 mm; stage 1 helical z 34/36,
//! m_n 2.5 mm, β 12°; α_n 20°; operating centre distance 91.5 mm for both (the FZG rig). The
//! profile shift sum follows from inv α_wt = inv α_t + 2 tan α_n (x1 + x2)/(z1 + z2)
//! ([`super::iso6336::profile_shift_sum`]) and is split as the gear file says. Every
//! assumption (face width, bore, rack, split, E, ν) comes from the gear file
//! (`meshes/gears/rig_gears.toml`), the same one the FE meshes are made from, and so do the
//! pressure angle and the rack; solid blanks, tips shortened as the geometry does. The pinion
//! torque is the caller's (the rig file's operating torque): the paper's 1 N·m gives
//! F_t/b ≈ 1 N/mm, far below ISO's 100 N/mm, so the ISO value at that load (low-load factor) is
//! listed too.

use super::iso6336::{iso6336_method_b, profile_shift_sum, GearBlank, IsoInput, IsoStiffness};
use super::mesh::{helical_mesh_stiffness_cycle, mesh_stiffness_cycle, MeshCycle};
use super::tooth::{Modulus, SpurToothInput};
use super::Result;

/// One stage of the gear file.
#[derive(Debug, Clone, PartialEq)]
pub struct AnalyticStage {
    /// The stage's name in the gear file (`stage1`).
    pub name: String,
    /// Teeth.
    pub teeth: (u32, u32),
    /// Normal module (m).
    pub normal_module_m: f64,
    /// Helix angle (rad).
    pub helix_angle_rad: f64,
    /// Normal pressure angle (rad), of the gears and of the generating rack.
    pub normal_pressure_angle_rad: f64,
    /// Dedendum coefficient of the basic rack h_fP* (the gear file's `[rack]`).
    pub rack_dedendum: f64,
    /// Operating centre distance (m).
    pub centre_distance_m: f64,
    /// Face width (m).
    pub face_width_m: f64,
    /// Bore radius of the pinion (m), for the PEM's body term.
    pub bore_radius_m: f64,
    /// Profile shifts of pinion and wheel (from the gear file's split).
    pub profile_shift: (f64, f64),
    /// Young's modulus (Pa) and Poisson's ratio.
    pub material: (f64, f64),
    /// Tip radii of pinion and wheel (m), shortened for tip clearance by the geometry.
    pub tip_radius_m: (f64, f64),
}

/// Every stage of the gear file, in its order.
pub fn analytic_stages(p: &crate::geometry::config::GearFile) -> Result<Vec<AnalyticStage>> {
    let fe =
        p.fe.as_ref()
            .ok_or_else(|| super::AnalyticError("the gear file has no [fe] table".into()))?;
    let mut out = Vec::new();
    for st in &p.stage {
        let pair = p
            .pair(st)
            .map_err(|e| super::AnalyticError(e.to_string()))?;
        out.push(AnalyticStage {
            name: st.name.clone(),
            teeth: (st.teeth[0], st.teeth[1]),
            normal_module_m: st.normal_module_m,
            helix_angle_rad: st.helix_angle_deg.to_radians(),
            normal_pressure_angle_rad: st.normal_pressure_angle_deg.to_radians(),
            rack_dedendum: p.rack.dedendum,
            centre_distance_m: st.centre_distance_m,
            face_width_m: st.face_width_m,
            bore_radius_m: st.bore_radius_m[0],
            profile_shift: (
                pair.gears[0].spec.profile_shift,
                pair.gears[1].spec.profile_shift,
            ),
            material: (fe.youngs_modulus, fe.poisson_ratio),
            tip_radius_m: (pair.gears[0].tip_radius, pair.gears[1].tip_radius),
        });
    }
    Ok(out)
}

/// Results for one stage.
#[derive(Debug, Clone, PartialEq)]
pub struct StageComparison {
    /// The stage.
    pub stage: AnalyticStage,
    /// Profile shift coefficients (equal split).
    pub profile_shift: (f64, f64),
    /// PEM mesh cycle, plane stress (E).
    pub pem_plane_stress: MeshCycle,
    /// PEM mesh cycle, plane strain (E/(1−ν²)).
    pub pem_plane_strain: MeshCycle,
    /// ISO Method B at F_t/b ≥ 100 N/mm.
    pub iso: IsoStiffness,
    /// ISO Method B at the pinion torque of [`stage_comparison`].
    pub iso_paper_load: IsoStiffness,
}

impl StageComparison {
    /// ISO c_γα · b in N/m at its valid load.
    pub fn iso_n_per_m(&self) -> f64 {
        self.iso
            .mesh_stiffness_n_per_m(self.stage.face_width_m * 1e3)
    }
}

fn iso_input(s: &AnalyticStage, shift: (f64, f64), line_load: Option<f64>) -> IsoInput {
    IsoInput {
        normal_module_mm: s.normal_module_m * 1e3,
        teeth: s.teeth,
        helix_angle_rad: s.helix_angle_rad,
        normal_pressure_angle_rad: s.normal_pressure_angle_rad,
        profile_shift: shift,
        center_distance_mm: s.centre_distance_m * 1e3,
        face_width_mm: s.face_width_m * 1e3,
        tip_diameters_mm: Some((2e3 * s.tip_radius_m.0, 2e3 * s.tip_radius_m.1)),
        rack_dedendum_over_module: (s.rack_dedendum, s.rack_dedendum),
        rack_pressure_angle_rad: s.normal_pressure_angle_rad,
        blank: GearBlank::Solid,
        line_load_n_per_mm: line_load,
    }
}

fn tooth(s: &AnalyticStage, z: u32, x: f64, modulus: Modulus) -> SpurToothInput {
    let mut t = SpurToothInput::steel(s.normal_module_m, z, s.normal_pressure_angle_rad, x);
    t.face_width_m = s.face_width_m;
    t.bore_radius_m = Some(s.bore_radius_m);
    t.tip_radius_m = Some(if z == s.teeth.0 {
        s.tip_radius_m.0
    } else {
        s.tip_radius_m.1
    });
    (t.youngs_pa, t.poisson) = s.material;
    t.modulus = modulus;
    t
}

/// Computes one stage: 100 steps per mesh cycle, 200 slices for the helical stage;
/// `pinion_torque_n_m` loads the low-load ISO value.
pub fn stage_comparison(s: &AnalyticStage, pinion_torque_n_m: f64) -> Result<StageComparison> {
    if !(pinion_torque_n_m.is_finite() && pinion_torque_n_m > 0.0) {
        return Err(super::AnalyticError(format!(
            "{}: pinion torque must be > 0 N·m, got {pinion_torque_n_m}",
            s.name
        )));
    }
    let sum = profile_shift_sum(&iso_input(s, (0.0, 0.0), None))?;
    if (sum - s.profile_shift.0 - s.profile_shift.1).abs() > 1e-6 {
        return Err(super::AnalyticError(format!(
            "{}: ISO's shift sum {sum} differs from the geometry's {}",
            s.name,
            s.profile_shift.0 + s.profile_shift.1
        )));
    }
    let shift = s.profile_shift;
    let cycle = |modulus| {
        let p = tooth(s, s.teeth.0, shift.0, modulus);
        let w = tooth(s, s.teeth.1, shift.1, modulus);
        if s.helix_angle_rad == 0.0 {
            mesh_stiffness_cycle(&p, &w, s.centre_distance_m, 100)
        } else {
            helical_mesh_stiffness_cycle(&p, &w, s.helix_angle_rad, s.centre_distance_m, 100, 200)
        }
    };
    let iso = iso6336_method_b(&iso_input(s, shift, None))?;
    // F_t = 2T/d1 on the reference diameter (ISO 6336-1 §5).
    let d1_mm = f64::from(s.teeth.0) * s.normal_module_m * 1e3 / s.helix_angle_rad.cos();
    let ft = 2.0 * pinion_torque_n_m * 1e3 / d1_mm;
    let iso_paper_load = iso6336_method_b(&iso_input(s, shift, Some(ft / (s.face_width_m * 1e3))))?;
    Ok(StageComparison {
        stage: s.clone(),
        profile_shift: shift,
        pem_plane_stress: cycle(Modulus::PlaneStress)?,
        pem_plane_strain: cycle(Modulus::PlaneStrain)?,
        iso,
        iso_paper_load,
    })
}

/// Markdown table of the stages (N/m unless stated).
pub fn comparison_markdown(rows: &[StageComparison]) -> String {
    let mut s = String::from(
        "| stage | x1 = x2 | ε_α | ε_β | PEM mean, plane stress | PEM mean, plane strain | \
         PEM min / max (plane stress) | ISO c_γα | ISO c_γα·b | ISO c_γα·b at the torque | \
         PEM/ISO |\n|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for r in rows {
        let pem = r.pem_plane_stress.mean;
        let iso = r.iso_n_per_m();
        s.push_str(&format!(
            "| {} | {:.4} | {:.4} | {:.4} | {:.4e} | {:.4e} | {:.3e} / {:.3e} | {:.3} N/(mm·µm) | \
             {:.4e} | {:.4e} | {:.3} |\n",
            r.stage.name,
            r.profile_shift.0,
            r.pem_plane_stress.contact_ratio,
            r.pem_plane_stress.overlap_ratio,
            pem,
            r.pem_plane_strain.mean,
            r.pem_plane_stress.min,
            r.pem_plane_stress.max,
            r.iso.c_gamma_alpha,
            iso,
            r.iso_paper_load
                .mesh_stiffness_n_per_m(r.stage.face_width_m * 1e3),
            pem / iso,
        ));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The paper's torque (N·m, section 2.2), on the pinion of each stage (both on shaft 1).
    const PAPER_TORQUE_NM: f64 = 1.0;

    /// The paper's mean mesh stiffness (N/m): Table 2's K_m1 (stage 1, helical) and Table 3's
    /// K_m2 (stage 2, spur; "1,1456,269.020" read as 11,456,269.020, NOTES.md).
    fn paper(r: &StageComparison) -> f64 {
        if r.stage.helix_angle_rad > 0.0 {
            3_283_349.660
        } else {
            11_456_269.020
        }
    }

    /// Checks the row of `r` in `docs/results/analytic_models.md` (`fillet_share_pct`: the
    /// fillet-foundation share of the pinion tooth's compliance at the reference radius).
    fn quote(r: &StageComparison, fillet_share_pct: f64) {
        let keys: [&str; 14] = match r.stage.name.as_str() {
            "stage1" => [
                "stage1_shift",
                "stage1_eps_alpha",
                "stage1_eps_beta",
                "stage1_pem_stress",
                "stage1_pem_strain",
                "stage1_pem_min_max",
                "stage1_iso_c_gamma_alpha",
                "stage1_iso",
                "stage1_iso_1nm",
                "stage1_pem_over_iso",
                "stage1_iso_over_paper",
                "stage1_pem_over_paper",
                "stage1_fillet_share_pct",
                "stage1_strain_over_stress_pct",
            ],
            "stage2" => [
                "stage2_shift",
                "stage2_eps_alpha",
                "stage2_eps_beta",
                "stage2_pem_stress",
                "stage2_pem_strain",
                "stage2_pem_min_max",
                "stage2_iso_c_gamma_alpha",
                "stage2_iso",
                "stage2_iso_1nm",
                "stage2_pem_over_iso",
                "stage2_iso_over_paper",
                "stage2_pem_over_paper",
                "stage2_fillet_share_pct",
                "stage2_strain_over_stress_pct",
            ],
            other => panic!("docs/results/analytic_models.md has no row for `{other}`"),
        };
        let (pem, iso) = (r.pem_plane_stress.mean, r.iso_n_per_m());
        let iso_1nm = r
            .iso_paper_load
            .mesh_stiffness_n_per_m(r.stage.face_width_m * 1e3);
        let doc = "analytic_models";
        let q = |k: &str, v: &[f64]| gearfe_quoted::numbers(doc, k, v);
        q(keys[0], &[r.profile_shift.0, r.profile_shift.1]);
        q(keys[1], &[r.pem_plane_stress.contact_ratio]);
        q(keys[2], &[r.pem_plane_stress.overlap_ratio]);
        q(keys[3], &[pem]);
        q(keys[4], &[r.pem_plane_strain.mean]);
        q(keys[5], &[r.pem_plane_stress.min, r.pem_plane_stress.max]);
        q(keys[6], &[r.iso.c_gamma_alpha]);
        q(keys[7], &[iso]);
        q(keys[8], &[iso_1nm]);
        q(keys[9], &[pem / iso]);
        q(keys[10], &[iso / paper(r)]);
        q(keys[11], &[pem / paper(r)]);
        q(keys[12], &[fillet_share_pct]);
        q(keys[13], &[100.0 * (r.pem_plane_strain.mean / pem - 1.0)]);
    }

    #[test]
    fn rig_table() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../meshes/gears/rig_gears.toml");
        let p = crate::geometry::config::GearFile::load(&dir).unwrap();
        let rows: Vec<StageComparison> = analytic_stages(&p)
            .unwrap()
            .iter()
            .map(|s| stage_comparison(s, PAPER_TORQUE_NM).unwrap())
            .collect();
        println!("{}", comparison_markdown(&rows));
        for r in &rows {
            println!("{}: ISO {:?}", r.stage.name, r.iso);
            let t = tooth(
                &r.stage,
                r.stage.teeth.0,
                r.profile_shift.0,
                Modulus::PlaneStress,
            );
            let t = super::super::mesh::transverse_section(&t, r.stage.helix_angle_rad);
            let rp = 0.5 * t.module_m * f64::from(t.teeth);
            let c = super::super::pem::tooth_compliances(&t, rp).unwrap();
            println!(
                "pinion at reference radius: {c:?}, fillet share {:.3}",
                c.fillet_foundation / c.total()
            );
            quote(r, 100.0 * c.fillet_foundation / c.total());
        }
        // NOTES.md: both stages carry a profile shift sum of about 0.9.
        for r in &rows {
            let sum = r.profile_shift.0 + r.profile_shift.1;
            assert!(
                (0.8..1.0).contains(&sum),
                "{} shift sum {sum}",
                r.stage.name
            );
            // ε_α by two independent routes: ISO's diameter formula and the PEM's line of action.
            let e_pem = r.pem_plane_stress.contact_ratio;
            assert!((r.iso.epsilon_alpha - e_pem).abs() < 1e-9, "{e_pem}");
            // PEM (with Sainsot's body term) against ISO at its valid load: issue 4 accepts FE
            // within 25 % of ISO; the independent PEM must sit inside the same band, or the band
            // would not discriminate.
            let ratio = r.pem_plane_stress.mean / r.iso_n_per_m();
            assert!(
                (0.75..1.25).contains(&ratio),
                "{} PEM/ISO {ratio}",
                r.stage.name
            );
            // The paper's Tables 2-3 are 30-125x below both (NOTES.md): documented, not matched.
            assert!(r.iso_n_per_m() / paper(r) > 20.0);
            let pairs = r.pem_plane_stress.points.iter().map(|p| p.pairs_in_contact);
            let (lo, hi) = (pairs.clone().min().unwrap(), pairs.max().unwrap());
            let total = r.pem_plane_stress.contact_ratio + r.pem_plane_stress.overlap_ratio;
            assert_eq!((lo, hi), (total.floor() as usize, total.ceil() as usize));
        }
    }
}
