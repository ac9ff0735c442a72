//! Gear condition indicators, computed as their sources define them.
//!
//! Statistics of a record `x` of N samples (mean x̄ removed first, as an AC-coupled channel):
//! - **RMS** `√(Σ(x−x̄)²/N)`.
//! - **Crest factor** `max|x−x̄| / RMS`.
//! - **Kurtosis** (normalized fourth moment, not the excess) `N Σ(x−x̄)⁴ / (Σ(x−x̄)²)²`: 1.5 for
//!   a sinusoid, 3 for Gaussian noise.
//!
//! On the **time-synchronous average** (TSA) of one gear (the record resampled on that gear's
//! angle and averaged over complete revolutions; orders = multiples of its rotation rate):
//! - **FM0** (Stewart 1977): `PP_TSA / Σ_h A(h·z)`, the peak-to-peak of the TSA over the sum of
//!   the amplitudes of the mesh orders `h·z` of every mesh synchronous with the gear, all
//!   harmonics up to the TSA's Nyquist order.
//! - **FM4** (Stewart 1977): the kurtosis of the **difference signal** — the TSA without its
//!   regular meshing components (after Lebold et al. 2000: shaft orders 1 and 2, the mesh orders
//!   and their harmonics, and their first-order sidebands `h·z ± 1`).
//! - **NA4** (Zakrajsek, Townsend & Decker 1993): on the **residual signal** — the TSA without
//!   shaft orders 1 and 2 and the mesh orders with their harmonics, sidebands kept —
//!   `NA4 = N Σ_i (r_i − r̄)⁴ / [ (1/M) Σ_{j=1}^{M} Σ_i (r_ij − r̄_j)² ]²`, the fourth moment of the
//!   current record over the square of the variance averaged over the run's records 1…M up to
//!   and including the current one. For M = 1 it is the residual's kurtosis.
//! - **SER**, sideband energy ratio (Hanna et al. 2011): the sum of the amplitudes of the first
//!   six sideband pairs `f_mesh ± i·f_shaft` (i = 1…6) over the amplitude at `f_mesh`, read from
//!   the amplitude spectrum of the record.
//!
//! Orders are removed in the order domain: the TSA's DFT bins of the listed orders and their
//! mirror bins are set to zero and the signal transformed back.

use crate::spectrum::AmplitudeSpectrum;
use rustfft::{num_complex::Complex, FftPlanner};

fn mean(x: &[f64]) -> f64 {
    x.iter().sum::<f64>() / x.len().max(1) as f64
}

/// Sum of squared deviations from the mean, `Σ(x−x̄)²`.
pub fn sum_sq_dev(x: &[f64]) -> f64 {
    let m = mean(x);
    x.iter().map(|v| (v - m) * (v - m)).sum()
}

/// `√(Σ(x−x̄)²/N)`.
pub fn rms(x: &[f64]) -> f64 {
    (sum_sq_dev(x) / x.len().max(1) as f64).sqrt()
}

/// `max|x−x̄| / RMS`; `None` if the RMS is 0.
pub fn crest_factor(x: &[f64]) -> Option<f64> {
    let m = mean(x);
    let r = rms(x);
    let pk = x.iter().map(|v| (v - m).abs()).fold(0.0_f64, f64::max);
    (r > 0.0).then(|| pk / r)
}

/// `N Σ(x−x̄)⁴ / (Σ(x−x̄)²)²`; `None` for a constant record.
pub fn kurtosis(x: &[f64]) -> Option<f64> {
    let m = mean(x);
    let s2: f64 = x.iter().map(|v| (v - m).powi(2)).sum();
    let s4: f64 = x.iter().map(|v| (v - m).powi(4)).sum();
    (s2 > 0.0).then(|| x.len() as f64 * s4 / (s2 * s2))
}

/// Time-synchronous average of `x` over complete revolutions of a gear that turns once every
/// `samples_per_rev` samples (not necessarily an integer), on `n_out` points per revolution
/// (angle `j/n_out` of a turn, the first turn starting at sample `start`, which may be
/// fractional). Samples between grid points are linearly
/// interpolated; when `samples_per_rev == n_out` the grid is the samples themselves. Returns the
/// average and the number of revolutions averaged (0 and zeros if the record is shorter than one
/// revolution).
pub fn tsa(x: &[f64], samples_per_rev: f64, n_out: usize, start: f64) -> (Vec<f64>, usize) {
    let mut out = vec![0.0; n_out];
    if x.is_empty()
        || samples_per_rev <= 0.0
        || n_out == 0
        || start < 0.0
        || start > (x.len() - 1) as f64
    {
        return (out, 0);
    }
    // The last grid point of a revolution is (n_out−1)/n_out of a turn, so `revs` turns need
    // samples up to start + (revs − 1/n_out)·spr ≤ len − 1.
    let revs = (((x.len() - 1) as f64 - start) / samples_per_rev + 1.0 / n_out as f64 + 1e-9)
        .floor() as usize;
    let at = |s: f64| {
        let i = s.floor() as usize;
        let f = s - i as f64;
        if f < 1e-12 || i + 1 >= x.len() {
            x[i.min(x.len() - 1)]
        } else {
            x[i] * (1.0 - f) + x[i + 1] * f
        }
    };
    for r in 0..revs {
        for (j, o) in out.iter_mut().enumerate() {
            *o += at(start + (r as f64 + j as f64 / n_out as f64) * samples_per_rev);
        }
    }
    if revs > 0 {
        out.iter_mut().for_each(|o| *o /= revs as f64);
    }
    (out, revs)
}

/// The TSA with the listed orders (and DC if `remove_dc`) set to zero in its DFT.
pub fn remove_orders(tsa: &[f64], orders: &[usize], remove_dc: bool) -> Vec<f64> {
    let n = tsa.len();
    if n == 0 {
        return Vec::new();
    }
    let mut buf: Vec<Complex<f64>> = tsa.iter().map(|&v| Complex::new(v, 0.0)).collect();
    let mut planner = FftPlanner::new();
    planner.plan_fft_forward(n).process(&mut buf);
    if remove_dc {
        buf[0] = Complex::new(0.0, 0.0);
    }
    for &o in orders {
        if o == 0 || o > n / 2 {
            continue;
        }
        buf[o] = Complex::new(0.0, 0.0);
        buf[n - o] = Complex::new(0.0, 0.0);
    }
    planner.plan_fft_inverse(n).process(&mut buf);
    buf.iter().map(|c| c.re / n as f64).collect()
}

/// Amplitude of order `o` in the TSA (`2|X_o|/N`, `|X_o|/N` at DC and Nyquist).
pub fn order_amplitudes(tsa: &[f64]) -> Vec<f64> {
    let n = tsa.len();
    let mut buf: Vec<Complex<f64>> = tsa.iter().map(|&v| Complex::new(v, 0.0)).collect();
    FftPlanner::new().plan_fft_forward(n).process(&mut buf);
    (0..=n / 2)
        .map(|k| {
            let edge = k == 0 || (n & 1 == 0 && k == n / 2);
            buf[k].norm() * if edge { 1.0 } else { 2.0 } / n as f64
        })
        .collect()
}

/// The orders a TSA of `n` points per revolution holds for meshes with the given mesh orders
/// (teeth per revolution of the averaged gear): `(mesh harmonics, first-order sidebands)`, each
/// sorted and without duplicates, up to the Nyquist order `n/2`.
pub fn mesh_orders(n: usize, mesh_orders: &[usize]) -> (Vec<usize>, Vec<usize>) {
    let nyq = n / 2;
    let mut h = Vec::new();
    for &z in mesh_orders.iter().filter(|&&z| z > 0) {
        let mut o = z;
        while o <= nyq {
            h.push(o);
            o += z;
        }
    }
    h.sort_unstable();
    h.dedup();
    let mut sb: Vec<usize> = h
        .iter()
        .flat_map(|&o| [o - 1, o + 1])
        .filter(|&o| o >= 1 && o <= nyq && !h.contains(&o))
        .collect();
    sb.sort_unstable();
    sb.dedup();
    (h, sb)
}

/// Shaft orders removed with the regular components: the rotation rate and its second harmonic
/// (Lebold et al. 2000).
pub const SHAFT_ORDERS: [usize; 2] = [1, 2];

/// Difference signal (the input of Stewart 1977 FM4, its kurtosis): TSA without shaft orders 1, 2,
/// the mesh harmonics and their first-order sidebands, and DC.
pub fn difference_signal(tsa: &[f64], mesh: &[usize]) -> Vec<f64> {
    let (h, sb) = mesh_orders(tsa.len(), mesh);
    let mut all: Vec<usize> = SHAFT_ORDERS.to_vec();
    all.extend(h);
    all.extend(sb);
    remove_orders(tsa, &all, true)
}

/// Residual signal (NA4's input): TSA without shaft orders 1, 2, the mesh harmonics, and DC;
/// sidebands kept.
pub fn residual_signal(tsa: &[f64], mesh: &[usize]) -> Vec<f64> {
    let (h, _) = mesh_orders(tsa.len(), mesh);
    let mut all: Vec<usize> = SHAFT_ORDERS.to_vec();
    all.extend(h);
    remove_orders(tsa, &all, true)
}

/// Stewart 1977 FM0 = peak-to-peak of the TSA / Σ amplitudes of the mesh harmonics; `None` if they
/// are 0.
pub fn fm0(tsa: &[f64], mesh: &[usize]) -> Option<f64> {
    let (h, _) = mesh_orders(tsa.len(), mesh);
    let amp = order_amplitudes(tsa);
    let sum: f64 = h.iter().map(|&o| amp[o]).sum();
    let max = tsa.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let min = tsa.iter().copied().fold(f64::INFINITY, f64::min);
    (sum > 0.0).then(|| (max - min) / sum)
}

/// NA4 (Zakrajsek et al. 1993) of `current` (a residual signal) given the `Σ(r−r̄)²` of the run's
/// earlier records (`history`, all of the same length N; the current record is added to the average
/// here). `None` if the averaged variance is 0.
pub fn na4(current: &[f64], history: &[f64]) -> Option<f64> {
    let n = current.len() as f64;
    let m = mean(current);
    let s4: f64 = current.iter().map(|v| (v - m).powi(4)).sum();
    let s2 = sum_sq_dev(current);
    let avg = (history.iter().sum::<f64>() + s2) / (history.len() + 1) as f64;
    (avg > 0.0).then(|| n * s4 / (avg * avg))
}

/// Sideband energy ratio at `f_mesh` with sidebands `± i·f_shaft`, i = 1…`count` (6 in Hanna et
/// al. 2011), read at the nearest bins; `None` if the mesh line is 0.
pub fn ser(s: &AmplitudeSpectrum, f_mesh: f64, f_shaft: f64, count: u32) -> Option<f64> {
    let (_, centre) = s.at(f_mesh);
    let side: f64 = (1..=count)
        .map(|i| {
            let d = i as f64 * f_shaft;
            let lo = if f_mesh - d > 0.0 {
                s.at(f_mesh - d).1
            } else {
                0.0
            };
            lo + s.at(f_mesh + d).1
        })
        .sum();
    (centre > 0.0).then(|| side / centre)
}
