//! The checks every file passes, on read and before write: each failure names the field path
//! and the value against what was expected.

use crate::error::StiffnessError;
use crate::v2::{Direction, LoadCase, MeshCurve, StiffnessFile, SCHEMA_VERSION};

/// Relative tolerance of "the same torque" and of "the tooth pairs' secants sum to the curve".
/// Why 1e-9: serde_json writes and reads f64 exactly, so in a file of ours the sum of the few
/// positive pair secants differs from the curve only by the summation round-off (~1e-15); the
/// margin admits files of other writers that print ten significant digits, and stays far below
/// any physical difference between two load cases or two stiffnesses.
pub const REL_TOL: f64 = 1e-9;

struct Checker<'a> {
    file: &'a str,
}

impl Checker<'_> {
    fn err(&self, at: &str, message: String) -> StiffnessError {
        StiffnessError::invalid(self.file, at, message)
    }

    fn positive(&self, at: &str, x: f64) -> Result<(), StiffnessError> {
        if x.is_finite() && x > 0.0 {
            Ok(())
        } else {
            Err(self.err(at, format!("expected a finite positive number, got {x}")))
        }
    }

    fn non_negative(&self, at: &str, x: f64) -> Result<(), StiffnessError> {
        if x.is_finite() && x >= 0.0 {
            Ok(())
        } else {
            Err(self.err(at, format!("expected a finite number ≥ 0, got {x}")))
        }
    }

    fn finite(&self, at: &str, x: f64) -> Result<(), StiffnessError> {
        if x.is_finite() {
            Ok(())
        } else {
            Err(self.err(at, format!("expected a finite number, got {x}")))
        }
    }

    fn direction(
        &self,
        at: &str,
        d: Direction,
        allowed: &[Direction],
    ) -> Result<(), StiffnessError> {
        if allowed.contains(&d) {
            Ok(())
        } else {
            let names: Vec<&str> = allowed.iter().map(|d| d.key()).collect();
            Err(self.err(
                at,
                format!(
                    "`{}` is not a direction of this part (expected {})",
                    d.key(),
                    names.join(" or ")
                ),
            ))
        }
    }

    /// At least one load case, and no two that state the same torque.
    fn cases<T: LoadCase>(&self, at: &str, cases: &[T]) -> Result<(), StiffnessError> {
        if cases.is_empty() {
            return Err(self.err(at, "expected at least one load case".into()));
        }
        for (i, a) in cases.iter().enumerate() {
            if let Some(t) = a.torque_n_m() {
                self.finite(&format!("{at}[{i}] torque"), t)?;
            }
            for (j, b) in cases.iter().enumerate().skip(i + 1) {
                if same_torque(a.torque_n_m(), b.torque_n_m()) {
                    return Err(self.err(
                        at,
                        format!("load cases {i} and {j} are at the same torque ({:?} N·m): one load case per torque", a.torque_n_m()),
                    ));
                }
            }
        }
        Ok(())
    }

    fn curve(&self, at: &str, c: &MeshCurve) -> Result<(), StiffnessError> {
        let n = c.pinion_angle_deg.len();
        if n == 0 || c.k_n_per_m.len() != n || c.pairs_in_contact.len() != n {
            return Err(self.err(
                at,
                format!(
                    "pinion_angle_deg, k_n_per_m and pairs_in_contact must be non-empty and of equal length (got {}, {}, {})",
                    n,
                    c.k_n_per_m.len(),
                    c.pairs_in_contact.len()
                ),
            ));
        }
        for (i, &a) in c.pinion_angle_deg.iter().enumerate() {
            self.finite(&format!("{at}.pinion_angle_deg[{i}]"), a)?;
        }
        if c.pinion_angle_deg.windows(2).any(|w| w[1] <= w[0]) {
            return Err(self.err(
                &format!("{at}.pinion_angle_deg"),
                "expected strictly increasing angles".into(),
            ));
        }
        // One pinion revolution, sampled all round: the LPM interpolates periodically, so a gap
        // (a curve over part of the revolution) would be read as a ramp across it.
        let (first, last) = (c.pinion_angle_deg[0], c.pinion_angle_deg[n - 1]);
        if n < 2 || first < 0.0 || last >= 360.0 {
            return Err(self.err(
                &format!("{at}.pinion_angle_deg"),
                format!(
                    "expected two or more samples of one revolution in [0, 360) deg, got {n} from {first} to {last}"
                ),
            ));
        }
        let step = c
            .pinion_angle_deg
            .windows(2)
            .map(|w| w[1] - w[0])
            .fold(0.0, f64::max);
        let wrap = 360.0 - (last - first);
        if wrap > 2.0 * step + 1e-9 {
            return Err(self.err(
                &format!("{at}.pinion_angle_deg"),
                format!(
                    "the samples cover {first}..{last} deg: the {wrap} deg from the last back to the first is more than twice the largest step ({step} deg); expected one whole pinion revolution"
                ),
            ));
        }
        for (i, &k) in c.k_n_per_m.iter().enumerate() {
            self.positive(&format!("{at}.k_n_per_m[{i}]"), k)?;
        }
        if c.tooth_pairs.is_empty() {
            return Ok(());
        }
        let mut sum = vec![0.0; n];
        for (p, tp) in c.tooth_pairs.iter().enumerate() {
            let w = format!("{at}.tooth_pairs[{p}]");
            let len = tp.secant_n_per_m.len();
            if len == 0 || tp.tangent_n_per_m.len() != len || tp.no_load_separation_m.len() != len {
                return Err(self.err(&w, format!("secant_n_per_m, tangent_n_per_m and no_load_separation_m must be non-empty and of equal length (got {len}, {}, {})", tp.tangent_n_per_m.len(), tp.no_load_separation_m.len())));
            }
            if tp.first_sample + len > n {
                return Err(self.err(
                    &format!("{w}.first_sample"),
                    format!(
                        "samples {}..{} run past the curve's {n}",
                        tp.first_sample,
                        tp.first_sample + len
                    ),
                ));
            }
            for (i, ((&s, &t), &g)) in tp
                .secant_n_per_m
                .iter()
                .zip(&tp.tangent_n_per_m)
                .zip(&tp.no_load_separation_m)
                .enumerate()
            {
                self.non_negative(&format!("{w}.secant_n_per_m[{i}]"), s)?;
                self.non_negative(&format!("{w}.tangent_n_per_m[{i}]"), t)?;
                self.finite(&format!("{w}.no_load_separation_m[{i}]"), g)?;
                sum[tp.first_sample + i] += s;
            }
        }
        for (i, (&s, &k)) in sum.iter().zip(&c.k_n_per_m).enumerate() {
            if (s - k).abs() > REL_TOL * k {
                return Err(self.err(
                    &format!("{at}.k_n_per_m[{i}]"),
                    format!("{k} is not the sum of the tooth pairs' secant_n_per_m ({s})"),
                ));
            }
        }
        Ok(())
    }
}

/// Whether two load cases are at the same torque (both absent counts as the same).
pub fn same_torque(a: Option<f64>, b: Option<f64>) -> bool {
    match (a, b) {
        (None, None) => true,
        (Some(a), Some(b)) => (a - b).abs() <= REL_TOL * a.abs().max(b.abs()),
        _ => false,
    }
}

/// Checks a version 2 file; `file` names it in errors.
pub fn check(s: &StiffnessFile, file: &str) -> Result<(), StiffnessError> {
    let c = Checker { file };
    if s.schema_version != SCHEMA_VERSION {
        return Err(c.err(
            "schema_version",
            format!("expected {SCHEMA_VERSION}, got {}", s.schema_version),
        ));
    }
    for (i, p) in s.provenance.iter().enumerate() {
        for (j, f) in p.inputs.iter().enumerate() {
            if !f.digest_is_well_formed() {
                return Err(c.err(
                    &format!("provenance[{i}].inputs[{j}].sha256"),
                    format!("expected 64 hex digits, got `{}`", f.sha256),
                ));
            }
        }
    }
    for (n, m) in &s.gear_meshes {
        let at = format!("gear_meshes.{n}");
        c.direction(
            &format!("{at}.direction"),
            m.direction,
            &[Direction::NormalToFlank, Direction::TransverseLineOfAction],
        )?;
        c.cases(&format!("{at}.load_cases"), &m.load_cases)?;
        for (i, l) in m.load_cases.iter().enumerate() {
            let at = format!("{at}.load_cases[{i}]");
            c.positive(&format!("{at}.mean_n_per_m"), l.mean_n_per_m)?;
            for (f, v) in [
                ("max_n_per_m", l.max_n_per_m),
                ("min_n_per_m", l.min_n_per_m),
                ("load_n", l.load_n),
            ] {
                if let Some(v) = v {
                    c.positive(&format!("{at}.{f}"), v)?;
                }
            }
            if let Some(v) = l.contact_compliance_m_per_n {
                c.non_negative(&format!("{at}.contact_compliance_m_per_n"), v)?;
            }
            if let Some(h) = &l.curve {
                c.curve(&format!("{at}.curve"), h)?;
            }
            for (j, cr) in l.cracked.iter().enumerate() {
                let w = format!("{at}.cracked[{j}]");
                c.non_negative(&format!("{w}.crack_depth_m"), cr.crack_depth_m)?;
                if let Some(i) = l.cracked[..j]
                    .iter()
                    .position(|o| o.crack_depth_m == cr.crack_depth_m)
                {
                    return Err(c.err(
                        &format!("{w}.crack_depth_m"),
                        format!(
                            "{} m is the depth of {at}.cracked[{i}] too: one entry per depth",
                            cr.crack_depth_m
                        ),
                    ));
                }
                c.positive(&format!("{w}.mean_n_per_m"), cr.mean_n_per_m)?;
                c.curve(&format!("{w}.curve"), &cr.curve)?;
                if let Some(h) = &l.curve {
                    if h.pinion_angle_deg != cr.curve.pinion_angle_deg {
                        return Err(c.err(
                            &format!("{w}.curve.pinion_angle_deg"),
                            format!(
                                "expected the healthy curve's angles ({at}.curve.pinion_angle_deg)"
                            ),
                        ));
                    }
                }
            }
        }
    }
    for (n, sh) in &s.shafts {
        let at = format!("shafts.{n}");
        c.direction(
            &format!("{at}.direction"),
            sh.direction,
            &[Direction::Torsional],
        )?;
        c.cases(&format!("{at}.load_cases"), &sh.load_cases)?;
        for (i, l) in sh.load_cases.iter().enumerate() {
            c.positive(
                &format!("{at}.load_cases[{i}].torsional_n_m_per_rad"),
                l.torsional_n_m_per_rad,
            )?;
        }
    }
    for (n, b) in &s.bearings {
        let at = format!("bearings.{n}");
        c.direction(
            &format!("{at}.direction"),
            b.direction,
            &[Direction::Radial],
        )?;
        c.cases(&format!("{at}.load_cases"), &b.load_cases)?;
        for (i, l) in b.load_cases.iter().enumerate() {
            let at = format!("{at}.load_cases[{i}]");
            c.positive(&format!("{at}.kx_n_per_m"), l.kx_n_per_m)?;
            c.positive(&format!("{at}.ky_n_per_m"), l.ky_n_per_m)?;
            if let Some(v) = l.load_n {
                c.non_negative(&format!("{at}.load_n"), v)?;
            }
        }
    }
    Ok(())
}
