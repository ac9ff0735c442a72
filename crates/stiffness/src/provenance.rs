//! Who wrote a stiffness file's entries: program, version, the command line and each input file
//! with its SHA-256, so a result can be traced to the bytes it came from.

use serde::{Deserialize, Serialize};

/// One writing command.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Provenance {
    /// `gearfe`, or another program's name.
    pub program: String,
    /// The program's version; absent for a converted version 1 file.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub version: Option<String>,
    /// The command (or, of a version 1 file, its `source` text).
    pub command: String,
    /// Every file the entries were computed from.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub inputs: Vec<InputFile>,
}

/// One input file and the SHA-256 of its bytes (64 lower-case hex digits).
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InputFile {
    pub file: String,
    pub sha256: String,
}

impl Provenance {
    /// A record of `program` at `version` running `command` on `inputs`.
    pub fn new(program: &str, version: &str, command: &str, inputs: Vec<InputFile>) -> Self {
        Provenance {
            program: program.to_string(),
            version: Some(version.to_string()),
            command: command.to_string(),
            inputs,
        }
    }
}

impl InputFile {
    /// Whether `sha256` has the form of a SHA-256 digest.
    pub fn digest_is_well_formed(&self) -> bool {
        self.sha256.len() == 64 && self.sha256.bytes().all(|b| b.is_ascii_hexdigit())
    }
}
