//! Reading: parse either schema version, convert version 1 to 2, check.

use crate::check::check;
use crate::error::StiffnessError;
use crate::v1::StiffnessFileV1;
use crate::v2::StiffnessFile;
use serde::Deserialize;
use std::path::Path;

/// Only the version, to choose the parser.
#[derive(Deserialize)]
struct Version {
    schema_version: Option<u32>,
}

fn parse_error(file: &str, e: serde_json::Error) -> StiffnessError {
    StiffnessError::invalid(
        file,
        format!("line {} column {}", e.line(), e.column()),
        e.to_string(),
    )
}

/// Parses and checks the text of a stiffness file of schema version 1 or 2 (a version 1 file
/// is converted); `file` names it in errors.
pub fn parse(text: &str, file: &str) -> Result<StiffnessFile, StiffnessError> {
    let v: Version = serde_json::from_str(text).map_err(|e| parse_error(file, e))?;
    let s = match v.schema_version {
        Some(1) => serde_json::from_str::<StiffnessFileV1>(text)
            .map_err(|e| parse_error(file, e))?
            .into_v2(),
        Some(2) => serde_json::from_str::<StiffnessFile>(text).map_err(|e| parse_error(file, e))?,
        Some(n) => {
            return Err(StiffnessError::invalid(
                file,
                "schema_version",
                format!("expected 1 or 2, got {n}"),
            ))
        }
        None => {
            return Err(StiffnessError::invalid(
                file,
                "schema_version",
                "missing (expected 1 or 2)",
            ))
        }
    };
    check(&s, file)?;
    Ok(s)
}

/// Reads, converts and checks a stiffness file.
pub fn load(path: &Path) -> Result<StiffnessFile, StiffnessError> {
    let text = std::fs::read_to_string(path).map_err(|e| StiffnessError::io(path, e))?;
    parse(&text, &path.display().to_string())
}
