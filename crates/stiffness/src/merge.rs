//! Merging part files into one: the entries of a part are added by name, its provenance
//! appended; the other entries are kept.

use crate::error::StiffnessError;
use crate::v2::StiffnessFile;
use std::collections::BTreeMap;

/// What to do with an entry of the part whose name the file already has.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OnConflict {
    /// The part's entry replaces the file's (updating a file with a newer result).
    Replace,
    /// An error naming the entry (parts of one run must not overlap).
    Refuse,
}

fn add<T>(
    into: &mut BTreeMap<String, T>,
    from: BTreeMap<String, T>,
    section: &str,
    part: &str,
    on_conflict: OnConflict,
) -> Result<(), StiffnessError> {
    for (name, entry) in from {
        if on_conflict == OnConflict::Refuse && into.contains_key(&name) {
            return Err(StiffnessError::invalid(
                part,
                format!("{section}.{name}"),
                "also written by another part (expected each entry from one part)",
            ));
        }
        into.insert(name, entry);
    }
    Ok(())
}

impl StiffnessFile {
    /// Adds the entries of `part` (named `part_name` in errors) and its provenance records not
    /// already present.
    pub fn merge(
        &mut self,
        part: StiffnessFile,
        part_name: &str,
        on_conflict: OnConflict,
    ) -> Result<(), StiffnessError> {
        add(
            &mut self.gear_meshes,
            part.gear_meshes,
            "gear_meshes",
            part_name,
            on_conflict,
        )?;
        add(
            &mut self.shafts,
            part.shafts,
            "shafts",
            part_name,
            on_conflict,
        )?;
        add(
            &mut self.bearings,
            part.bearings,
            "bearings",
            part_name,
            on_conflict,
        )?;
        for p in part.provenance {
            if !self.provenance.contains(&p) {
                self.provenance.push(p);
            }
        }
        Ok(())
    }
}

/// Merges `part` into the file at `path` (or starts it when absent) with
/// [`OnConflict::Replace`], and writes it back atomically.
pub fn update_file(path: &std::path::Path, part: StiffnessFile) -> Result<(), StiffnessError> {
    let mut file = if path.exists() {
        crate::read::load(path)?
    } else {
        StiffnessFile::default()
    };
    file.merge(part, &path.display().to_string(), OnConflict::Replace)?;
    crate::write::write(path, &file)
}
