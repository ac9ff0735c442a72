//! The one error type of the geometry module: every message names the input that is wrong.

use thiserror::Error;

/// An input that cannot describe a gear, a pair or a mesh, or a geometry that does not exist
/// (pointed tooth, interference, overlapping load strips…).
#[derive(Debug, Clone, PartialEq, Error)]
pub enum GeometryError {
    /// An input value outside its domain; `name` is the field as the caller spells it.
    #[error("invalid input `{name}` = {value}: {reason}")]
    Input {
        /// Field name (e.g. `profile_shift`).
        name: String,
        /// The offending value.
        value: f64,
        /// Why it is rejected.
        reason: String,
    },
    /// The inputs are each valid but together give no usable geometry.
    #[error("{0}")]
    Infeasible(String),
    /// A part file (TOML) that cannot be read or parsed.
    #[error("{path}: {reason}")]
    PartFile {
        /// File path.
        path: String,
        /// Parser or I/O message.
        reason: String,
    },
}

impl GeometryError {
    /// Shorthand for [`GeometryError::Input`].
    pub fn input(name: &str, value: f64, reason: impl Into<String>) -> Self {
        GeometryError::Input {
            name: name.to_string(),
            value,
            reason: reason.into(),
        }
    }
}

/// Result alias of the geometry module.
pub type Result<T> = std::result::Result<T, GeometryError>;

/// Rejects a value that is not finite and strictly positive.
pub(crate) fn positive(name: &str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(GeometryError::input(name, value, "must be finite and > 0"))
    }
}

/// Rejects a value that is not finite.
pub(crate) fn finite(name: &str, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(GeometryError::input(name, value, "must be finite"))
    }
}
