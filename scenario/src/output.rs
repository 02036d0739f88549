//! Where a command's results go, checked before the work starts.
//!
//! A HIL session or a campaign can run for minutes; an output directory that cannot be
//! created or a report whose folder is read-only must end the command before it starts, not
//! after, when the results would be lost. [`prepare_dir`] and [`prepare_file`] create what is
//! missing and write (then remove) a probe file where the results will go; their errors name
//! the flag and the path. Both are the user's input to fix: an [`InputError`], exit code 2.

use std::path::{Path, PathBuf};

use crate::error::InputError;

/// The probe written into a folder to learn that the results can be written there.
fn probe(dir: &Path, flag: &str) -> Result<(), InputError> {
    let probe = dir.join(format!(".ftc-write-probe-{}", std::process::id()));
    std::fs::write(&probe, b"")
        .and_then(|()| std::fs::remove_file(&probe))
        .map_err(|e| InputError::new(format!("{flag} {}: cannot write here: {e}", dir.display())))
}

/// Creates the directory `dir` (given with `flag`) if it is missing, and checks that files
/// can be written in it.
pub fn prepare_dir(dir: &Path, flag: &str) -> Result<(), InputError> {
    std::fs::create_dir_all(dir)
        .map_err(|e| InputError::new(format!("{flag} {}: cannot create: {e}", dir.display())))?;
    probe(dir, flag)
}

/// Checks that the file `path` (given with `flag`) can be written: its folder is created if
/// missing and must be writable, and the path must not be a directory.
pub fn prepare_file(path: &Path, flag: &str) -> Result<(), InputError> {
    if path.is_dir() {
        return Err(InputError::new(format!(
            "{flag} {}: is a directory, not a file",
            path.display()
        )));
    }
    let parent = match path.parent() {
        Some(parent) if !parent.as_os_str().is_empty() => parent.to_path_buf(),
        _ => PathBuf::from("."),
    };
    prepare_dir(&parent, flag)
}

/// A result that could not be written, with its path.
#[derive(Debug, thiserror::Error)]
#[error("{}: cannot write: {source}", path.display())]
pub struct WriteError {
    /// The file.
    pub path: PathBuf,
    /// Why.
    #[source]
    pub source: std::io::Error,
}

impl From<WriteError> for std::io::Error {
    /// For writers that speak `io::Result`: the same kind, the message with the path.
    fn from(error: WriteError) -> Self {
        std::io::Error::new(error.source.kind(), error.to_string())
    }
}

/// Writes `contents` to `path`; the error names the path.
pub fn write(path: &Path, contents: impl AsRef<[u8]>) -> Result<(), WriteError> {
    std::fs::write(path, contents).map_err(|source| WriteError {
        path: path.to_path_buf(),
        source,
    })
}

/// Creates `path` for writing; the error names the path.
pub fn create(path: &Path) -> Result<std::fs::File, WriteError> {
    std::fs::File::create(path).map_err(|source| WriteError {
        path: path.to_path_buf(),
        source,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("ftc-output-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        dir
    }

    #[test]
    fn an_output_directory_under_a_file_is_refused_with_its_path() {
        let base = scratch("under-file");
        std::fs::create_dir_all(&base).expect("scratch");
        let file = base.join("plain");
        std::fs::write(&file, b"x").expect("scratch file");
        let out = file.join("out");
        let error = prepare_dir(&out, "--out").expect_err("cannot create under a file");
        let message = error.to_string();
        assert!(message.starts_with("--out "), "{message}");
        assert!(message.contains(&out.display().to_string()), "{message}");
        let report = out.join("report.json");
        let error = prepare_file(&report, "--report").expect_err("nor a report there");
        assert!(error.to_string().contains("--report"), "{error}");
        let _ = std::fs::remove_dir_all(&base);
    }

    #[test]
    fn a_writable_output_is_created_and_left_empty() {
        let base = scratch("fresh");
        let out = base.join("a/b");
        prepare_dir(&out, "--out").expect("creatable");
        assert_eq!(std::fs::read_dir(&out).expect("exists").count(), 0);
        prepare_file(&base.join("c/report.json"), "--report").expect("creatable");
        let error = prepare_file(&out, "--report").expect_err("a directory");
        assert!(error.to_string().contains("is a directory"), "{error}");
        let _ = std::fs::remove_dir_all(&base);
    }
}
