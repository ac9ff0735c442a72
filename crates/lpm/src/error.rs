//! Errors of the LPM crate. Every input error names the file, the field and (for TOML input) the
//! line, so a user can fix the file without reading the code.

use thiserror::Error;

/// Anything that can go wrong while reading a model or solving it. Never a panic.
#[derive(Debug, Error)]
pub enum LpmError {
    /// The TOML text does not parse or does not match the schema (missing / unknown / mistyped
    /// field). `line` is 1-based.
    #[error("{file}:{line}: {message}")]
    Parse {
        file: String,
        line: usize,
        message: String,
    },
    /// A field parses but its value is not acceptable (non-positive mass, unknown gear name, ...).
    #[error("{file}:{line}: field `{field}`: {message}")]
    Field {
        file: String,
        line: usize,
        field: String,
        message: String,
    },
    /// The stiffness JSON file is malformed or refers to unknown names.
    #[error("{file}: {message}")]
    Stiffness { file: String, message: String },
    /// A value the caller gives directly (a command-line flag, a library request) is not
    /// acceptable; the message names it.
    #[error("{0}")]
    Request(String),
    /// A numerical step failed (e.g. the mass matrix is not positive definite).
    #[error("numerical error: {0}")]
    Numeric(String),
    /// Reading or writing a file failed.
    #[error("{path}: {message}")]
    Io { path: String, message: String },
}

/// 1-based line of byte offset `offset` in `text`.
pub fn line_of(text: &str, offset: usize) -> usize {
    let end = offset.min(text.len());
    text.as_bytes()[..end]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
        + 1
}
