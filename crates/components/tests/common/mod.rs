//! Shared helpers of the component tests.
#![allow(dead_code)]

use gearfe_components::components_file::ComponentsFile;
use std::path::PathBuf;

/// Path under the repository root.
pub fn repo(rel: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .join(rel)
}

/// The project's components pipeline.
pub fn pipeline() -> ComponentsFile {
    ComponentsFile::load(&repo("pipelines/components.toml")).unwrap_or_else(|e| panic!("{e}"))
}

/// The validation shaft file.
pub fn validation() -> ComponentsFile {
    ComponentsFile::load(
        &PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data/stepped_validation.toml"),
    )
    .unwrap_or_else(|e| panic!("{e}"))
}
