//! Palmgren's empirical load–deflection law of a steel roller on a steel raceway (line contact):
//! `δ = 3.84·10⁻⁵ Q^0.9 / l^0.8` (δ mm, Q N, l mm) for ONE roller–raceway contact, independent of
//! the radii. Source: Palmgren, *Ball and Roller Bearing Engineering* (3rd ed., 1959); as quoted by
//! Harris & Kotzalas, *Rolling Bearing Analysis — Essential Concepts of Bearing Technology*
//! (5th ed., 2007), ch. 6 ("Contact stress and deformation") and ch. 7 (load–deflection
//! relationships, `Q = K_n δⁿ`, n = 10/9 for line contact).
//!
//! A roller between two raceways has two such contacts in series, so the roller's normal
//! approach is `2 δ` and `Q = K_n δ_roller^(10/9)` with `K_n = (l^0.8 / (2 · 3.84·10⁻⁵))^(1/0.9)`
//! in N/mm^(10/9), converted here to SI (N/m^(10/9)).

/// Palmgren's coefficient (mm, N): δ = C Q^0.9 / l^0.8.
pub const PALMGREN_C_MM_N: f64 = 3.84e-5;

/// The exponent n of `Q = K δⁿ` for line contact.
pub const LINE_EXPONENT: f64 = 10.0 / 9.0;

/// Approach (m) of one roller–raceway contact under `q_n` (N), effective length `l_m` (m).
pub fn contact_approach_m(q_n: f64, l_m: f64) -> f64 {
    1e-3 * PALMGREN_C_MM_N * q_n.max(0.0).powf(0.9) / (1e3 * l_m).powf(0.8)
}

/// `K_n` (N/m^(10/9)) of a roller with two identical contacts: `Q = K_n δ^(10/9)`, δ (m) the
/// roller's total normal approach (Palmgren 1959, two contacts in series).
pub fn roller_stiffness_coefficient(l_m: f64) -> f64 {
    let k_mm = ((1e3 * l_m).powf(0.8) / (2.0 * PALMGREN_C_MM_N)).powf(1.0 / 0.9); // N/mm^n
    k_mm * 1e3f64.powf(LINE_EXPONENT)
}
