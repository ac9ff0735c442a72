//! The step-size rule of a case (module docs of [`super`], step 3): `N` steps per input
//! revolution, the smallest multiple of the mesh orders' l.c.m. with
//! `h ≤ 1/(steps_per_period · f_max)` (f_max with every curve mesh at its stiffest) and at least
//! one step per curve sample; and the excitation period in input revolutions.

use super::mesh_excitation::MeshExcitation;
use super::DynamicModel;
use crate::error::LpmError;
use crate::modal::solve_model;

/// Greatest common divisor of positive integers.
fn gcd(a: u64, b: u64) -> u64 {
    if b == 0 {
        a
    } else {
        gcd(b, a % b)
    }
}

impl DynamicModel {
    /// Highest natural frequency with every mesh at its stiffest over the revolution (Hz).
    pub fn f_max_hz(&self, ex: &[MeshExcitation]) -> Result<f64, LpmError> {
        let mut m = self.model.clone();
        for e in ex {
            m.springs[e.spring].value = e.k_max() / e.factor;
        }
        let modes = solve_model(&m)?;
        Ok(modes.frequencies_hz.iter().copied().fold(0.0, f64::max))
    }

    /// Steps per input revolution for input speed `speed_rpm` (module docs, step 3).
    pub fn steps_per_revolution(
        &self,
        ex: &[MeshExcitation],
        speed_rpm: f64,
    ) -> Result<(usize, f64), LpmError> {
        let f_max = self.f_max_hz(ex)?;
        let f_ref = speed_rpm / 60.0;
        let mut l: u64 = 1;
        for j in 0..self.meshes.len() {
            let o = self.mesh_order(j);
            if (o - o.round()).abs() < 1e-9 && o.round() >= 1.0 {
                let o = o.round() as u64;
                l = l / gcd(l, o) * o;
            }
        }
        let mut need = (self.settings.steps_per_period * f_max / f_ref)
            .ceil()
            .max(1.0);
        for e in ex {
            if let Some(c) = &e.k {
                need = need.max((c.values.len() as f64 * e.ratio).ceil());
            }
        }
        let n = ((need / l as f64).ceil() as u64).max(1) * l;
        Ok((n as usize, f_max))
    }

    /// Input revolutions after which every time-varying excitation repeats.
    pub(super) fn excitation_period_revs(&self, ex: &[MeshExcitation]) -> Result<usize, LpmError> {
        let varying: Vec<f64> = ex
            .iter()
            .filter(|e| e.k.is_some() || e.has_gaps())
            .map(|e| e.ratio)
            .collect();
        for p in 1..=1000usize {
            if varying
                .iter()
                .all(|r| ((p as f64 * r) - (p as f64 * r).round()).abs() < 1e-9)
            {
                return Ok(p);
            }
        }
        Err(LpmError::Numeric(
            "the mesh excitations do not repeat within 1000 input revolutions: set response.discard_revolutions".into(),
        ))
    }
}
