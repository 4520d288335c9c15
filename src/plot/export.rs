//! Writing figures to files: the format from the name (or given), the
//! bytes from `render`, and an atomic write (a temporary file in the same
//! folder, then a rename), so that a reader never sees half a figure.
//!
//! Owns: file names and file writing. It must not draw.

use std::io::Write;
use std::path::{Path, PathBuf};

use super::figure::Figure;
use super::{render, PlotError};

/// A file format odelab writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// Scalable vector graphics.
    Svg,
    /// Portable network graphics.
    Png,
}

impl Format {
    /// The format a name such as `png`, `-dpng`, `svg` or `-dsvg` asks for.
    pub fn from_name(name: &str) -> Option<Format> {
        let name = name.trim_start_matches("-d").to_ascii_lowercase();
        match name.as_str() {
            "svg" => Some(Format::Svg),
            "png" => Some(Format::Png),
            _ => None,
        }
    }

    /// The extension of files in this format.
    pub fn extension(self) -> &'static str {
        match self {
            Format::Svg => "svg",
            Format::Png => "png",
        }
    }
}

/// Save `fig` at `path`. Without `format`, the extension decides; a name
/// without an extension gets the format's (`print('-dpng', 'fig')` writes
/// `fig.png`). Returns the path written.
pub fn save(fig: &Figure, path: &Path, format: Option<Format>) -> Result<PathBuf, PlotError> {
    let ext = path.extension().and_then(|e| e.to_str());
    let (format, path) = match (format, ext.and_then(Format::from_name)) {
        (Some(f), Some(g)) if f == g => (f, path.to_path_buf()),
        (Some(f), _) => (f, with_extension(path, f)),
        (None, Some(g)) => (g, path.to_path_buf()),
        (None, None) => {
            return Err(PlotError::Format(path.display().to_string()));
        }
    };
    let bytes = match format {
        Format::Svg => render::svg(fig)?.into_bytes(),
        Format::Png => render::png(fig)?,
    };
    write_atomically(&path, &bytes)?;
    Ok(path)
}

fn with_extension(path: &Path, format: Format) -> PathBuf {
    let mut name = path.as_os_str().to_owned();
    name.push(".");
    name.push(format.extension());
    PathBuf::from(name)
}

/// Write to a hidden `.NAME.tmp-<pid>` beside it, then rename over `path`:
/// readers see the old file or the new one, never a part (no fsync: a
/// figure is not worth a disk flush).
pub(crate) fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), PlotError> {
    let failed = |e: std::io::Error| PlotError::Write {
        path: path.display().to_string(),
        message: crate::os::describe(&e),
    };
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "figure".into());
    let tmp = dir.join(format!(".{name}.tmp-{}", std::process::id()));
    let result = std::fs::File::create(&tmp)
        .and_then(|mut f| f.write_all(bytes))
        .and_then(|()| std::fs::rename(&tmp, path));
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result.map_err(failed)
}
