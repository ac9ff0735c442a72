//! Amplitude spectra of sampled signals (rustfft), with labelled lines and peaks.
//!
//! Scaling is **amplitude-correct**: a sinusoid `A cos(2π f t + φ)` whose frequency falls on a
//! bin shows as `A` in that bin, for every window. With the window `w` and `X_k = Σ w_n x_n
//! e^{-2πi kn/N}`, `A_k = 2|X_k| / Σ w_n` for `0 < k < N/2` and `A_k = |X_k| / Σ w_n` for the DC
//! and Nyquist bins. The windows are the periodic (DFT-even) forms, whose transforms are non-zero
//! on a few bins only (Hann: k = 0, ±1; flat-top: 0…±4), so an on-bin tone is exact to rounding.
//! Off-bin tones lose amplitude (scalloping): up to 36 % (rectangular), 15 % (Hann, −1.42 dB) or
//! 0.11 % (flat-top, 0.01 dB, which pays with a 3.8-bin wide main lobe). The response records an integer
//! number of revolutions so that the mesh harmonics and their shaft-rate sidebands fall on bins;
//! Hann is the default.
//!
//! Resolution `Δf = f_s / N = 1 / T_record`; the band reported is `[0, band_max]`, at most the
//! Nyquist frequency `f_s / 2`.

use rustfft::{num_complex::Complex, FftPlanner};
use serde::Serialize;

/// Window applied before the FFT.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Window {
    Rectangular,
    /// `w_n = ½ − ½ cos(2πn/N)`.
    Hann,
    /// Five-term flat-top (coefficients of MATLAB's `flattopwin` / ISO 18431-2 style), for
    /// amplitudes of off-bin tones.
    FlatTop,
}

impl Window {
    /// Parse `"rectangular"`, `"hann"` or `"flattop"`.
    pub fn parse(s: &str) -> Option<Window> {
        match s {
            "rectangular" => Some(Window::Rectangular),
            "hann" => Some(Window::Hann),
            "flattop" => Some(Window::FlatTop),
            _ => None,
        }
    }

    /// Name as written in the LPM file.
    pub fn name(self) -> &'static str {
        match self {
            Window::Rectangular => "rectangular",
            Window::Hann => "hann",
            Window::FlatTop => "flattop",
        }
    }

    /// The `n` periodic window coefficients: Hann `½ − ½ cos(2πn/N)`, the five-term flat-top of
    /// ISO 18431-2 (MATLAB's `flattopwin`).
    pub fn coefficients(self, n: usize) -> Vec<f64> {
        let a: &[f64] = match self {
            Window::Rectangular => &[1.0],
            Window::Hann => &[0.5, 0.5],
            Window::FlatTop => &[
                0.215_578_95,
                0.416_631_58,
                0.277_263_158,
                0.083_578_947,
                0.006_947_368,
            ],
        };
        (0..n)
            .map(|i| {
                let x = 2.0 * std::f64::consts::PI * i as f64 / n as f64;
                a.iter()
                    .enumerate()
                    .map(|(k, &c)| {
                        let s = if k % 2 == 0 { 1.0 } else { -1.0 };
                        s * c * (k as f64 * x).cos()
                    })
                    .sum()
            })
            .collect()
    }
}

/// One-sided amplitude spectrum, bins `0..=N/2`.
#[derive(Debug, Clone, PartialEq)]
pub struct AmplitudeSpectrum {
    pub fs_hz: f64,
    /// Number of samples transformed.
    pub n: usize,
    pub window: Window,
    /// Amplitude (signal unit) per bin; bin k is at `k · df_hz`.
    pub amplitude: Vec<f64>,
}

impl AmplitudeSpectrum {
    /// Bin spacing `f_s / N` (Hz).
    pub fn df_hz(&self) -> f64 {
        self.fs_hz / self.n as f64
    }

    /// Frequency of bin `k`.
    pub fn frequency(&self, k: usize) -> f64 {
        k as f64 * self.df_hz()
    }

    /// Nearest bin to `f` (clamped to the spectrum) and its amplitude.
    pub fn at(&self, f: f64) -> (usize, f64) {
        let k = ((f / self.df_hz()).round().max(0.0) as usize).min(self.amplitude.len() - 1);
        (k, self.amplitude[k])
    }
}

/// Amplitude spectrum of `x` sampled at `fs_hz` with window `w` (scaling in the module docs).
pub fn amplitude_spectrum(x: &[f64], fs_hz: f64, w: Window) -> AmplitudeSpectrum {
    let n = x.len();
    if n == 0 {
        return AmplitudeSpectrum {
            fs_hz,
            n: 0,
            window: w,
            amplitude: vec![0.0],
        };
    }
    let wc = w.coefficients(n);
    let sw: f64 = wc.iter().sum();
    let mut buf: Vec<Complex<f64>> = x
        .iter()
        .zip(&wc)
        .map(|(&v, &c)| Complex::new(v * c, 0.0))
        .collect();
    FftPlanner::new().plan_fft_forward(n).process(&mut buf);
    let amplitude = (0..=n / 2)
        .map(|k| {
            let edge = k == 0 || (n & 1 == 0 && k == n / 2);
            buf[k].norm() * if edge { 1.0 } else { 2.0 } / sw
        })
        .collect();
    AmplitudeSpectrum {
        fs_hz,
        n,
        window: w,
        amplitude,
    }
}

/// A known excitation frequency and its name (`"stage2 GMF×1"`, `"stage2 GMF×1 −2×g3"`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Line {
    pub frequency_hz: f64,
    pub label: String,
}

/// A spectral peak (local maximum) with the line it matches, if any.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Peak {
    pub frequency_hz: f64,
    pub amplitude: f64,
    /// Labels of the known lines within half a bin, joined with " = " when they coincide;
    /// `None` if the peak matches no known line.
    pub label: Option<String>,
}

/// Labels of the lines within half a bin of `f` (coinciding lines joined with " = ").
pub fn label_of(f: f64, df: f64, lines: &[Line]) -> Option<String> {
    let hits: Vec<&str> = lines
        .iter()
        .filter(|l| (l.frequency_hz - f).abs() <= 0.5 * df + 1e-9 * f.abs())
        .map(|l| l.label.as_str())
        .collect();
    (!hits.is_empty()).then(|| hits.join(" = "))
}

/// The `count` largest local maxima of `s` in `(0, band_max_hz]` (DC excluded), largest first
/// (ties by frequency), each labelled from `lines`. A local maximum is a bin strictly larger than
/// its left neighbour and not smaller than its right one; amplitudes below `1e-12` of the largest
/// in the band are ignored (rounding noise of a tone-free spectrum).
pub fn top_peaks(
    s: &AmplitudeSpectrum,
    band_max_hz: f64,
    count: usize,
    lines: &[Line],
) -> Vec<Peak> {
    let df = s.df_hz();
    let kmax = ((band_max_hz / df).floor() as usize).min(s.amplitude.len() - 1);
    let a = &s.amplitude;
    let amax = (1..=kmax).map(|k| a[k]).fold(0.0_f64, f64::max);
    let mut cand: Vec<usize> = (1..=kmax)
        .filter(|&k| {
            let left = a[k - 1];
            let right = if k + 1 < a.len() { a[k + 1] } else { 0.0 };
            a[k] > left && a[k] >= right && a[k] > 1e-12 * amax
        })
        .collect();
    cand.sort_by(|&i, &j| a[j].total_cmp(&a[i]).then(i.cmp(&j)));
    cand.truncate(count);
    cand.into_iter()
        .map(|k| Peak {
            frequency_hz: s.frequency(k),
            amplitude: a[k],
            label: label_of(s.frequency(k), df, lines),
        })
        .collect()
}
