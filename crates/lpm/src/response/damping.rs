//! The damping matrix of the dynamic model, row-major dense:
//! - modal: `C = M Φ diag(2ζωᵢ) Φᵀ M` over the elastic modes of the mean-stiffness model (Φ
//!   mass-normalized, rigid modes undamped), so that each elastic mode has the damping ratio ζ;
//! - Rayleigh: `C = α M + β K_mean`.

use super::system;
use crate::lpm_file::response_settings::Damping;
use crate::modal::Modes;
use crate::model::Model;

/// C for `damping`, with `mass` the dense mass matrix of `model` and `modes` its modes.
pub(super) fn damping_matrix(
    damping: &Damping,
    model: &Model,
    mass: &[f64],
    modes: &Modes,
) -> Vec<f64> {
    let n = model.ndof();
    match *damping {
        Damping::Modal { ratio } => {
            let mut c = vec![0.0; n * n];
            for (w2, phi) in modes.omega2.iter().zip(&modes.shapes) {
                if *w2 == 0.0 {
                    continue;
                }
                let mut mp = vec![0.0; n];
                system::matvec(mass, phi, &mut mp);
                let d = 2.0 * ratio * w2.sqrt();
                for i in 0..n {
                    for j in 0..n {
                        c[i * n + j] += d * mp[i] * mp[j];
                    }
                }
            }
            c
        }
        Damping::Rayleigh {
            alpha_per_s,
            beta_s,
        } => {
            let k_mean = model.stiffness_matrix();
            (0..n * n)
                .map(|i| alpha_per_s * mass[i] + beta_s * k_mean[(i / n, i % n)])
                .collect()
        }
    }
}
