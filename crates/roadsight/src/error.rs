//! One error type for the whole library.

use std::path::PathBuf;

/// Everything that can go wrong in roadsight. Every variant names what was wrong (a file, a line,
/// a field) and, where it can, what to do about it.
#[non_exhaustive]
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A file could not be opened, read or written. A missing file reads `FILE: no such file`
    /// whichever reader looked for it.
    #[error("{path}: {}", describe_io(source))]
    Io {
        /// The file.
        path: PathBuf,
        /// The operating system's error.
        #[source]
        source: std::io::Error,
    },
    /// An output could not be written where it was asked for (a full disk, no permission, a
    /// folder such as `/proc`): the target, never a temporary name.
    #[error("{path}: cannot write it: {}", describe_io(source))]
    Write {
        /// The file or folder asked for.
        path: PathBuf,
        /// The operating system's error.
        #[source]
        source: std::io::Error,
    },
    /// A file was read but its content is malformed.
    #[error("{path}{}: {message}", line.map(|l| format!(", line {l}")).unwrap_or_default())]
    Parse {
        /// The file.
        path: PathBuf,
        /// The 1-based line, for text formats, where known.
        line: Option<usize>,
        /// What is wrong and what to do.
        message: String,
    },
    /// The file's format is not one roadsight reads.
    #[error("{path}: {message}")]
    UnsupportedFormat {
        /// The file.
        path: PathBuf,
        /// What was found and which formats are read.
        message: String,
    },
    /// A configuration value (scenario key, CLI flag, sensor field) is invalid.
    #[error("{field}: {message}")]
    InvalidField {
        /// The dotted name of the field, e.g. `space.voxel_m` or `sensors[2].pose`.
        field: String,
        /// What is wrong and what to do.
        message: String,
    },
    /// A map holds no usable point, or none inside the space.
    #[error("{path}: {message}")]
    EmptyMap {
        /// The file.
        path: PathBuf,
        /// What was found and what to do.
        message: String,
    },
    /// An allocation would exceed the memory limit.
    #[error(
        "{what} would need about {} MiB, above the limit of {} MiB; {suggestion}",
        estimate_bytes.div_ceil(1 << 20),
        limit_bytes / (1 << 20)
    )]
    MemoryLimit {
        /// What was about to be allocated.
        what: String,
        /// The estimated size in bytes.
        estimate_bytes: u64,
        /// The limit in bytes.
        limit_bytes: u64,
        /// What would fit (e.g. a coarser voxel) or how to raise the limit.
        suggestion: String,
    },
    /// Input that is wrong as a whole rather than in one field: options that contradict each
    /// other, a file to resume that does not belong to the run. The message says what to do.
    #[error("{0}")]
    Input(String),
    /// A result could not be turned into JSON.
    #[error("JSON: {0}")]
    Json(#[from] serde_json::Error),
    /// What was being done when `source` happened (writing a checkpoint, reading a scenario).
    #[error("{context}: {source}")]
    Context {
        /// What was being done.
        context: String,
        /// What went wrong.
        #[source]
        source: Box<Error>,
    },
}

/// The operating system's error in one wording per kind: `no such file`, `permission denied`,
/// else its own text without the `(os error N)` suffix.
fn describe_io(e: &std::io::Error) -> String {
    use std::io::ErrorKind as K;
    match e.kind() {
        K::NotFound => "no such file".into(),
        K::PermissionDenied => "permission denied".into(),
        _ => {
            let text = e.to_string();
            match text.find(" (os error") {
                Some(i) => text[..i].to_string(),
                None => text,
            }
        }
    }
}

impl Error {
    /// The error inside what was being done: `writing the checkpoint into out: ...`.
    pub fn context(self, context: impl Into<String>) -> Self {
        Error::Context {
            context: context.into(),
            source: Box::new(self),
        }
    }

    /// The exit code of a command that ends with this error: 2 for bad input (a malformed or
    /// missing file, a key, an argument, an impossible constraint), 1 for a failure to read or
    /// write a path that is valid as given (permissions, a full disk, `/proc`).
    pub fn exit_code(&self) -> u8 {
        use std::io::ErrorKind as K;
        match self {
            Error::Write { .. } | Error::Json(_) => 1,
            Error::Io { source, .. } => match source.kind() {
                K::NotFound
                | K::InvalidInput
                | K::InvalidData
                | K::UnexpectedEof
                | K::IsADirectory
                | K::NotADirectory => 2,
                _ => 1,
            },
            Error::Context { source, .. } => source.exit_code(),
            _ => 2,
        }
    }

    /// An [`Error::Write`] for `path`.
    pub fn write(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Error::Write {
            path: path.into(),
            source,
        }
    }

    /// An [`Error::Io`] for `path`.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Error::Io {
            path: path.into(),
            source,
        }
    }

    /// The error with the file it concerns: an [`Error::InvalidField`] gets `path` before its
    /// field (`scenario.toml: space.min`); the others name their file already.
    pub fn in_file(self, path: &std::path::Path) -> Self {
        match self {
            Error::InvalidField { field, message } => Error::InvalidField {
                field: format!("{}: {field}", path.display()),
                message,
            },
            other => other,
        }
    }

    /// An [`Error::Parse`] for `path` at an optional line.
    pub fn parse(
        path: impl Into<PathBuf>,
        line: Option<usize>,
        message: impl Into<String>,
    ) -> Self {
        Error::Parse {
            path: path.into(),
            line,
            message: message.into(),
        }
    }

    /// An [`Error::InvalidField`].
    pub fn field(field: impl Into<String>, message: impl Into<String>) -> Self {
        Error::InvalidField {
            field: field.into(),
            message: message.into(),
        }
    }
}

/// The library's result type.
pub type Result<T, E = Error> = std::result::Result<T, E>;
