//! Analytical stiffness models: potential-energy method, cracked tooth, ISO 6336-1, Hertz.
//!
//! They are independent of the FE side (`crate::fe`), so that the FE results can be validated
//! against them. The models themselves ([`pem`], [`fillet`], [`hertz`], [`iso6336`], [`mesh`],
//! [`crack`], [`crack_lefm`], [`crack_field`], [`weight_function`]) take plain numbers (module,
//! teeth, pressure angle, profile shift, radii, face width, E, ν) and do not use
//! `crate::geometry`. Three entry points do read it: [`tooth::SpurToothInput::of_gear_file`] and
//! [`stage_comparison::analytic_stages`] take their numbers from the gear file (`geometry::config::GearFile`),
//! and [`profile_pem::TabulatedTooth::from_profile`] tabulates the generated tooth profile
//! (`geometry::profile`), the one model that is not on the classical involute. SI units throughout (m, N, N/m, Pa);
//! N/(mm·µm) only in [`iso6336`], where ISO's printed values are compared. See `README.md` in this
//! folder for the rig table and the assumptions behind it.

pub mod crack;
pub mod crack_field;
pub mod crack_lefm;
pub mod fillet;
pub mod hertz;
pub mod involute;
pub mod iso6336;
pub mod mesh;
pub mod pem;
pub mod profile_pem;
pub mod quadrature;
pub mod stage_comparison;
pub mod tooth;
pub mod weight_function;

/// Error of an analytical model: the input is outside the model's domain. The message says which
/// input and why.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct AnalyticError(pub String);

/// Shorthand for results of this module.
pub type Result<T> = std::result::Result<T, AnalyticError>;

/// Returns an [`AnalyticError`] unless `value` is finite and strictly positive.
pub(crate) fn require_positive(name: &str, value: f64) -> Result<()> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(AnalyticError(format!(
            "{name} must be finite and > 0, got {value}"
        )))
    }
}

/// Returns an [`AnalyticError`] unless `value` is finite.
pub(crate) fn require_finite(name: &str, value: f64) -> Result<()> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(AnalyticError(format!("{name} must be finite, got {value}")))
    }
}
