//! Files written so that a reader never sees half of one: a temporary file beside the target,
//! then a rename.

use std::path::{Path, PathBuf};

use crate::{Error, Result};

/// Runs `write` on a temporary file next to `path` (`<path>.tmp-<pid>`), then renames it onto
/// `path`; the temporary file is removed when anything fails, and an I/O error on either is an
/// [`Error::Write`] naming `path`.
pub fn write_atomically(path: &Path, write: impl FnOnce(&Path) -> Result<()>) -> Result<()> {
    let mut name = path
        .file_name()
        .ok_or_else(|| {
            Error::Input(format!(
                "{}: not a file name to write; give a file path",
                path.display()
            ))
        })?
        .to_os_string();
    name.push(format!(".tmp-{}", std::process::id()));
    let tmp: PathBuf = path.with_file_name(name);
    let result =
        write(&tmp).and_then(|()| std::fs::rename(&tmp, path).map_err(|e| Error::io(path, e)));
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    // A writer's I/O error on the temporary file or the target is a failure to write the
    // target: named so, never by the temporary name.
    result.map_err(|e| match e {
        Error::Io { path: p, source } if p == tmp || p == path => Error::write(path, source),
        other => other,
    })
}

/// Writes `bytes` to `path` atomically (see [`write_atomically`]).
///
/// # Errors
/// [`Error::Io`] naming `path` when the file cannot be written or renamed.
pub fn write_file(path: &Path, bytes: &[u8]) -> Result<()> {
    write_atomically(path, |tmp| {
        std::fs::write(tmp, bytes).map_err(|e| Error::io(path, e))
    })
}
