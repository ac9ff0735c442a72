//! Spectra and condition indicators on signals whose values are known by hand.

use gearfe_lpm::indicators::*;
use gearfe_lpm::spectrum::{amplitude_spectrum, label_of, top_peaks, Line, Window};
use std::f64::consts::PI;

fn sine(n: usize, cycles: f64, amp: f64, phase: f64) -> Vec<f64> {
    (0..n)
        .map(|i| amp * (2.0 * PI * cycles * i as f64 / n as f64 + phase).cos())
        .collect()
}

/// Deterministic standard normal samples (splitmix64 + Box–Muller).
fn gauss(n: usize, mut s: u64) -> Vec<f64> {
    let mut u = || {
        s = s.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = s;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        (((z ^ (z >> 31)) >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    };
    (0..n)
        .map(|_| {
            let (a, b) = (u(), u());
            (-2.0 * a.ln()).sqrt() * (2.0 * PI * b).cos()
        })
        .collect()
}

/// An on-bin sinusoid reads its amplitude exactly (1e-12) with every window: the periodic
/// windows' transforms vanish beyond ±4 bins, so the tone and its mirror image do not mix.
#[test]
fn on_bin_sinusoid_amplitude_is_exact() {
    let (n, fs) = (4096, 8192.0);
    let x: Vec<f64> = sine(n, 100.0, 1.7, 0.3)
        .iter()
        .zip(sine(n, 700.0, 0.2, 1.0))
        .map(|(a, b)| a + b + 0.5)
        .collect();
    for w in [Window::Rectangular, Window::Hann, Window::FlatTop] {
        let s = amplitude_spectrum(&x, fs, w);
        assert!((s.df_hz() - 2.0).abs() < 1e-15);
        let (k, a) = s.at(200.0);
        assert_eq!(k, 100);
        assert!((a - 1.7).abs() < 1e-12, "{w:?}: {a}");
        assert!((s.at(1400.0).1 - 0.2).abs() < 1e-12, "{w:?}");
        assert!((s.amplitude[0] - 0.5).abs() < 1e-12, "{w:?} DC");
    }
}

/// Off-bin, the flat-top window keeps the amplitude within 0.12 % (its 0.01 dB scalloping;
/// worst case over an eighth-bin grid); Hann loses 15 % at half a bin, as its theory says
/// (measured: `docs/results/response.md`).
#[test]
fn off_bin_amplitudes_flat_top_and_hann_scalloping() {
    let (n, fs) = (4096, 4096.0);
    let mut worst_ft = 0.0_f64;
    for q in 0..=8 {
        let f = 300.0 + q as f64 / 8.0;
        let x = sine(n, f, 1.0, 0.7);
        let s = amplitude_spectrum(&x, fs, Window::FlatTop);
        let a = s.amplitude.iter().copied().fold(0.0, f64::max);
        worst_ft = worst_ft.max((a - 1.0).abs());
    }
    assert!(worst_ft < 1.2e-3, "flat-top worst error {worst_ft}");
    let x = sine(n, 300.5, 1.0, 0.0);
    let s = amplitude_spectrum(&x, fs, Window::Hann);
    let a = s.amplitude.iter().copied().fold(0.0, f64::max);
    // Hann at half a bin: (2/π)/(1 − ¼)·½ = 0.8488 (−1.42 dB).
    assert!((a - 0.848_826).abs() < 2e-3, "hann half-bin {a}");
    gearfe_quoted::number("response", "flattop_worst_pct", 100.0 * worst_ft);
    gearfe_quoted::number("response", "hann_half_bin_db", 20.0 * a.log10());
}

#[test]
fn peaks_are_labelled_from_the_lines() {
    let (n, fs) = (8000, 8000.0);
    let x: Vec<f64> = sine(n, 850.0, 1.0, 0.0)
        .iter()
        .zip(sine(n, 900.0, 0.3, 0.0))
        .zip(sine(n, 123.0, 0.1, 0.0))
        .map(|((a, b), c)| a + b + c)
        .collect();
    let s = amplitude_spectrum(&x, fs, Window::Hann);
    let lines = vec![
        Line {
            frequency_hz: 850.0,
            label: "stage2 GMF×1".into(),
        },
        Line {
            frequency_hz: 900.0,
            label: "stage2 GMF×1 +1×shaft1".into(),
        },
        Line {
            frequency_hz: 900.0,
            label: "other".into(),
        },
    ];
    let p = top_peaks(&s, 4000.0, 3, &lines);
    assert_eq!(p.len(), 3);
    assert_eq!(p[0].frequency_hz, 850.0);
    assert_eq!(p[0].label.as_deref(), Some("stage2 GMF×1"));
    assert_eq!(
        p[1].label.as_deref(),
        Some("stage2 GMF×1 +1×shaft1 = other")
    );
    assert_eq!(p[2].frequency_hz, 123.0);
    assert_eq!(p[2].label, None);
    assert_eq!(
        label_of(850.4, 1.0, &lines).as_deref(),
        Some("stage2 GMF×1")
    );
}

/// Kurtosis of a sinusoid is 3/2 exactly (over whole periods), of Gaussian noise 3
/// (10⁶ samples: standard error √(24/N) = 0.005, tolerance 0.02); crest factor of a sinusoid √2.
#[test]
fn kurtosis_and_crest_factor_known_values() {
    let x = sine(1000, 7.0, 2.5, 0.4);
    assert!((kurtosis(&x).unwrap() - 1.5).abs() < 1e-12);
    let c = crest_factor(&sine(1000, 10.0, 1.0, 0.0)).unwrap();
    assert!((c - 2f64.sqrt()).abs() < 1e-12);
    assert!((rms(&x) - 2.5 / 2f64.sqrt()).abs() < 1e-12);
    let g = gauss(1_000_000, 7);
    let k = kurtosis(&g).unwrap();
    assert!((k - 3.0).abs() < 0.02, "gaussian kurtosis {k}");
    assert_eq!(kurtosis(&[2.0; 10]), None);
}

/// TSA: with an integer number of samples per revolution it is the average of the revolutions
/// (exact); non-synchronous noise falls as 1/√revolutions; a fractional samples-per-revolution is
/// resampled linearly (a slow synchronous tone survives to 1e-4).
#[test]
fn tsa_averages_revolutions() {
    let spr = 200;
    let revs = 64;
    let n = spr * revs;
    let sync: Vec<f64> = (0..n)
        .map(|i| (2.0 * PI * 3.0 * i as f64 / spr as f64).sin())
        .collect();
    let noise = gauss(n, 3);
    let x: Vec<f64> = sync.iter().zip(&noise).map(|(a, b)| a + b).collect();
    let (t, r) = tsa(&x, spr as f64, spr, 0.0);
    assert_eq!(r, revs);
    let err: Vec<f64> = (0..spr).map(|j| t[j] - sync[j]).collect();
    let e = rms(&err);
    assert!(
        (e - 1.0 / (revs as f64).sqrt()).abs() < 0.03,
        "residual noise {e}"
    );
    let (t2, r2) = tsa(&sync, spr as f64, spr, 0.0);
    assert_eq!(r2, revs);
    assert!(t2.iter().zip(&sync).all(|(a, b)| (a - b).abs() < 1e-12));
    // 190.5 samples per revolution, resampled on 191 points.
    let spr_f = 190.5;
    let y: Vec<f64> = (0..20000)
        .map(|i| (2.0 * PI * i as f64 / spr_f).sin())
        .collect();
    let (t3, r3) = tsa(&y, spr_f, 191, 10.25);
    assert_eq!(
        r3,
        ((20000.0 - 1.0 - 10.25) / spr_f + 1.0 / 191.0_f64).floor() as usize
    );
    for (j, v) in t3.iter().enumerate() {
        let phase = 2.0 * PI * (10.25 / spr_f + j as f64 / 191.0);
        assert!((v - phase.sin()).abs() < 1e-4);
    }
}

/// FM0 by hand: x = cos u + ½ cos 2u (u = 17θ, one mesh order 17 and its second harmonic) has
/// max 1.5 (u = 0), min −0.75 (cos u = −½), so PP = 2.25 over Σ amplitudes 1.5: FM0 = 1.5.
/// With only the fundamental, FM0 = 2.
#[test]
fn fm0_hand_computed() {
    let n = 51 * 20; // multiple of 3·17 so that cos u = −½ is sampled
    let u = |i: usize| 2.0 * PI * 17.0 * i as f64 / n as f64;
    let x: Vec<f64> = (0..n)
        .map(|i| u(i).cos() + 0.5 * (2.0 * u(i)).cos())
        .collect();
    assert!((fm0(&x, &[17]).unwrap() - 1.5).abs() < 1e-12);
    let y: Vec<f64> = (0..n).map(|i| u(i).cos()).collect();
    assert!((fm0(&y, &[17]).unwrap() - 2.0).abs() < 1e-12);
}

/// FM4 and NA4 by hand. TSA = cos 17θ + ½ cos 16θ + cos 5θ:
/// - difference signal (mesh orders, first-order sidebands 16/18, shaft orders 1, 2 removed)
///   = cos 5θ → FM4 = 1.5;
/// - residual signal (sidebands kept) = ½ cos 16θ + cos 5θ → kurtosis of a + b with amplitudes 1
///   and ½: E[x⁴] = ⅜(a⁴ + b⁴) + (3/2)a²b² = 0.7734375, var = (a² + b²)/2 = 0.625, so
///   NA4 (M = 1) = 0.7734375 / 0.390625 = 1.98.
/// - NA4 with a history whose Σ(r−r̄)² is a quarter of the current one: the averaged variance
///   is (¼ + 1)/2 of the current, so NA4 = 1.98 / (5/8)² = 5.0688.
/// - cos 5θ + cos 7θ: E[x⁴] = ¾ + 3/2 = 9/4, var 1 → kurtosis 2.25.
#[test]
fn fm4_na4_hand_computed() {
    let n = 1024;
    let c = |o: f64, i: usize| (2.0 * PI * o * i as f64 / n as f64).cos();
    let t: Vec<f64> = (0..n)
        .map(|i| c(17.0, i) + 0.5 * c(16.0, i) + c(5.0, i) + c(1.0, i) + 3.0)
        .collect();
    let d = difference_signal(&t, &[17]);
    for (i, v) in d.iter().enumerate() {
        assert!((v - c(5.0, i)).abs() < 1e-12);
    }
    assert!((kurtosis(&d).unwrap() - 1.5).abs() < 1e-12);
    let r = residual_signal(&t, &[17]);
    assert!((na4(&r, &[]).unwrap() - 1.98).abs() < 1e-12);
    let s2 = sum_sq_dev(&r);
    assert!((na4(&r, &[0.25 * s2]).unwrap() - 1.98 / (0.625f64 * 0.625)).abs() < 1e-10);
    let two: Vec<f64> = (0..n).map(|i| c(5.0, i) + c(7.0, i)).collect();
    assert!((kurtosis(&two).unwrap() - 2.25).abs() < 1e-12);
    let (h, sb) = mesh_orders(64, &[17]);
    assert_eq!(h, vec![17]);
    assert_eq!(sb, vec![16, 18]);
    let (h, _) = mesh_orders(4096, &[34, 17]);
    assert_eq!(h.len(), 2048 / 17);
}

/// SER (Hanna et al. 2011): Σ of the six sideband pairs over the mesh line. With a mesh tone 2.0
/// and sidebands 0.1·i on the left and 0.05 on the right, SER = (2.1 + 0.3)/2 = 1.2.
#[test]
fn ser_hand_computed() {
    let (n, fs) = (20000, 20000.0);
    let mut x = sine(n, 850.0, 2.0, 0.0);
    for i in 1..=6 {
        let l = sine(n, 850.0 - 50.0 * i as f64, 0.1 * i as f64, 0.3);
        let r = sine(n, 850.0 + 50.0 * i as f64, 0.05, 1.1);
        for k in 0..n {
            x[k] += l[k] + r[k];
        }
    }
    let s = amplitude_spectrum(&x, fs, Window::Hann);
    assert!((ser(&s, 850.0, 50.0, 6).unwrap() - 1.2).abs() < 1e-12);
}
