//! Writing: check (every number finite, every value in range), then write atomically — a
//! temporary file beside the target, renamed over it — so a reader never sees half a file.

use crate::check::check;
use crate::error::StiffnessError;
use crate::v2::StiffnessFile;
use std::path::Path;

/// The checked, pretty-printed JSON text of `s` (ends with a newline).
pub fn to_string(s: &StiffnessFile, file: &str) -> Result<String, StiffnessError> {
    check(s, file)?;
    let text = serde_json::to_string_pretty(s)
        .map_err(|e| StiffnessError::invalid(file, "serialization", e.to_string()))?;
    Ok(text + "\n")
}

/// Checks `s` and writes it to `path` atomically, creating the folder if needed.
pub fn write(path: &Path, s: &StiffnessFile) -> Result<(), StiffnessError> {
    let text = to_string(s, &path.display().to_string())?;
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| StiffnessError::io(dir, e))?;
    }
    write_atomic(path, text.as_bytes()).map_err(|e| StiffnessError::io(path, e))
}

/// Writes `bytes` to `path` atomically: into a temporary file beside it (`.NAME.PID.tmp`, same
/// folder, so the rename does not cross file systems), then renamed over it. A reader sees the
/// old file or the whole new one, never half of one; on an error the temporary file is removed
/// and the old file is left as it was. Every result file of the chain is written through this.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = path.with_file_name(format!(".{name}.{}.tmp", std::process::id()));
    let r = std::fs::write(&tmp, bytes).and_then(|()| std::fs::rename(&tmp, path));
    if r.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    r
}
