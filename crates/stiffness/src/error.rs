//! The one error type of the contract: which file, where in it (line or field path), what was
//! wrong and what was expected.

/// An error reading, checking, merging or writing a stiffness file.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StiffnessError {
    /// The text is not a valid stiffness file: `at` is `line L column C` for a parse error or
    /// the field path (`gear_meshes.stage2.load_cases[0].mean_n_per_m`) for a failed check.
    #[error("{file}: {at}: {message}")]
    Invalid {
        file: String,
        at: String,
        message: String,
    },
    /// Reading or writing the file failed.
    #[error("{file}: {message}")]
    Io { file: String, message: String },
}

impl StiffnessError {
    pub(crate) fn invalid(file: &str, at: impl Into<String>, message: impl Into<String>) -> Self {
        StiffnessError::Invalid {
            file: file.to_string(),
            at: at.into(),
            message: message.into(),
        }
    }

    pub(crate) fn io(file: &std::path::Path, e: std::io::Error) -> Self {
        StiffnessError::Io {
            file: file.display().to_string(),
            message: e.to_string(),
        }
    }
}
