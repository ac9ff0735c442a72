//! Entry points of the reader: format detection from `$MeshFormat`, then the sections in
//! order, skipping those the mesh does not need.

use std::path::Path;

use crate::builder::Builder;
use crate::cursor::{show, Cursor};
use crate::error::{MshError, Result};
use crate::mesh::Mesh;
use crate::{v22, v41};

/// The formats the reader supports.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Format {
    V22,
    V41,
}

const SUPPORTED: &str = "supported: 2.2 (ASCII) and 4.1 (ASCII or binary)";

/// Reads a gmsh mesh file (MSH 4.1 ASCII or binary, MSH 2.2 ASCII; detected from its header).
///
/// Errors name the file as given in `path`.
pub fn read(path: &Path) -> Result<Mesh> {
    let label = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|source| MshError::Io {
        file: label.clone(),
        source,
    })?;
    parse(&bytes, &label)
}

/// Parses the contents of a gmsh mesh file; `file_label` names it in error messages.
///
/// Sections other than `$MeshFormat`, `$PhysicalNames`, `$Entities`, `$Nodes` and
/// `$Elements` are skipped. Never panics, whatever the bytes.
pub fn parse(bytes: &[u8], file_label: &str) -> Result<Mesh> {
    let mut c = Cursor::new(bytes, file_label);
    let format = mesh_format(&mut c)?;
    let mut b = Builder::default();
    let (mut names, mut entities, mut nodes, mut elements) = (false, false, false, false);
    while let Some((at, tok)) = c.token() {
        let seen = match tok {
            b"$PhysicalNames" => &mut names,
            b"$Entities" if format == Format::V41 => &mut entities,
            b"$Nodes" => &mut nodes,
            b"$Elements" => &mut elements,
            _ => {
                skip_section(&mut c, at, tok)?;
                continue;
            }
        };
        if *seen {
            return Err(c.error_at(at, format!("second `{}` section", show(tok))));
        }
        *seen = true;
        if c.binary && tok != b"$PhysicalNames" {
            line_break(&mut c, tok)?;
        }
        match (tok, format) {
            (b"$PhysicalNames", _) => b.physical_names(&mut c)?,
            (b"$Entities", _) => v41::entities(&mut c, &mut b)?,
            (b"$Nodes", Format::V41) => v41::nodes(&mut c, &mut b)?,
            (b"$Nodes", Format::V22) => v22::nodes(&mut c, &mut b)?,
            (_, _) if !nodes => {
                return Err(c.error_at(
                    at,
                    "`$Elements` comes before `$Nodes`; expected `$Nodes` first",
                ))
            }
            (_, Format::V41) => v41::elements(&mut c, &mut b)?,
            (_, Format::V22) => v22::elements(&mut c, &mut b)?,
        }
    }
    for (present, name) in [(nodes, "$Nodes"), (elements, "$Elements")] {
        if !present {
            return Err(c.error_at(
                bytes.len(),
                format!("expected a `{name}` section, found end of file without one"),
            ));
        }
    }
    b.finish(&c)
}

/// Reads `$MeshFormat … $EndMeshFormat`, leaving the cursor in the right encoding. A file that
/// does not start with it is not a mesh, and its content is not quoted: a mesh path may point at
/// any file of the machine.
fn mesh_format(c: &mut Cursor) -> Result<Format> {
    match c.token() {
        Some((_, b"$MeshFormat")) => {}
        other => {
            let at = other.map_or(0, |(p, _)| p);
            return Err(c.error_at(
                at,
                "not a gmsh mesh file: expected `$MeshFormat` at the start".to_string(),
            ));
        }
    }
    let (at, version) = match c.token() {
        Some(t) => t,
        None => return Err(c.error("expected the MSH version (e.g. 4.1), found end of file")),
    };
    let format = match version {
        b"4.1" => Format::V41,
        b"2.2" | b"2.1" | b"2" | b"2.0" => Format::V22,
        v => {
            return Err(c.error_at(
                at,
                format!("unsupported MSH version {} ({SUPPORTED})", show(v)),
            ))
        }
    };
    let at = c.pos();
    let file_type = c.ascii_i32("file type (0 for ASCII, 1 for binary)")?;
    let binary = match file_type {
        0 => false,
        1 => true,
        t => {
            return Err(c.error_at(
                at,
                format!("expected file type 0 (ASCII) or 1 (binary), found {t}"),
            ))
        }
    };
    c.offsets = binary;
    if binary && format == Format::V22 {
        return Err(c.error_at(
            at,
            format!("MSH 2.2 binary files are not supported ({SUPPORTED})"),
        ));
    }
    let at = c.pos();
    let data_size = c.ascii_u64("data size")?;
    if binary {
        if data_size != 8 {
            return Err(c.error_at(
                at,
                format!(
                    "binary data-size {data_size} is not supported: expected 8 (64-bit size_t)"
                ),
            ));
        }
        endianness(c)?;
    }
    c.expect_word("$EndMeshFormat", "after the mesh format")?;
    c.binary = binary;
    Ok(format)
}

/// In a binary file, moves past the line break that ends the text line `after`; binary data
/// starts right after it.
fn line_break(c: &mut Cursor, after: &[u8]) -> Result<()> {
    c.skip_blanks();
    if c.peek_byte() == Some(b'\r') {
        c.seek(c.pos() + 1);
    }
    if c.peek_byte() != Some(b'\n') {
        return Err(c.error(format!(
            "expected a line break after `{}`, found {}",
            show(after),
            Cursor::found(c.peek_byte().map(|b| vec![b]).as_deref())
        )));
    }
    c.seek(c.pos() + 1);
    Ok(())
}

/// Checks the binary `int` 1 that follows the header line of a binary file.
fn endianness(c: &mut Cursor) -> Result<()> {
    line_break(c, b"4.1 1 8")?;
    let at = c.pos();
    let one = c.bin_i32("the binary integer 1 (endianness check)")?;
    match one {
        1 => Ok(()),
        0x0100_0000 => Err(c.error_at(
            at,
            "the file is big-endian (the integer 1 reads as 16777216): only little-endian \
             binary files are supported",
        )),
        v => Err(c.error_at(
            at,
            format!("expected the binary integer 1 (endianness check), found {v}"),
        )),
    }
}

/// Skips an unknown section `$Name` (keyword at `at`) to just past its `$EndName`.
fn skip_section(c: &mut Cursor, at: usize, tok: &[u8]) -> Result<()> {
    let Some(name) = tok.strip_prefix(b"$") else {
        return Err(c.error_at(
            at,
            format!(
                "expected a section keyword such as `$Nodes`, found `{}`",
                show(tok)
            ),
        ));
    };
    if name.starts_with(b"End") {
        return Err(c.error_at(at, format!("`{}` without a section to end", show(tok))));
    }
    let end = [&b"$End"[..], name].concat();
    if c.skip_past_line_starting(&end) {
        Ok(())
    } else {
        Err(c.error_at(
            at,
            format!(
                "section `{}` is not closed: expected `{}`, found end of file",
                show(tok),
                show(&end)
            ),
        ))
    }
}
