//! Reading a file's text: only a regular file (or a symlink to one) of at
//! most [`limits::FILE_MAX_BYTES`], as UTF-8; and where a problem's Yeadon
//! measurement file lies (docs/model.md §5.1).

use std::path::Path;

use super::{limits, ProblemError};

/// Where a Yeadon measurement file named `given` in the problem file
/// `problem_file` lies: relative to the problem file's folder (as read, and
/// as the output checks protect it).
pub fn measurements_path(problem_file: &Path, given: &str) -> std::path::PathBuf {
    problem_file.parent().unwrap_or(Path::new("")).join(given)
}

/// The text of a problem file, read only if `path` is a regular file (or
/// a symlink to one) of at most [`limits::FILE_MAX_BYTES`]: a directory,
/// FIFO, device or socket is [`ProblemError::NotAFile`] and is never opened
/// (opening a FIFO blocks until a writer appears; `/dev/zero` never ends).
/// The file type is checked again on the opened file. For callers that need
/// the text as well as the problem (`report` shows it).
pub fn read_text(path: &Path) -> Result<String, ProblemError> {
    read_text_of(path, &path.display().to_string(), "a problem file (TOML)")
}

/// [`read_text`] of a file that should be `expected` (named in the
/// refusal of a non-regular file, e.g. "a Yeadon measurement file").
/// `shown` names the file in its errors (a path from a problem's text is
/// shown cut, [`crate::fmt::echo`]).
pub(crate) fn read_text_of(
    path: &Path,
    shown: &str,
    expected: &'static str,
) -> Result<String, ProblemError> {
    use std::io::Read;
    let file = shown.to_string();
    let read_err = |e: std::io::Error| ProblemError::Read {
        file: file.clone(),
        reason: e.to_string(),
    };
    let not_a_file = |t: std::fs::FileType| ProblemError::NotAFile {
        file: file.clone(),
        kind: file_kind(t).to_string(),
        expected,
    };
    let meta = std::fs::metadata(path).map_err(read_err)?;
    if !meta.is_file() {
        return Err(not_a_file(meta.file_type()));
    }
    let f = std::fs::File::open(path).map_err(read_err)?;
    let meta = f.metadata().map_err(read_err)?;
    if !meta.is_file() {
        return Err(not_a_file(meta.file_type()));
    }
    let mut bytes = Vec::new();
    f.take(limits::FILE_MAX_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(read_err)?;
    if bytes.len() as u64 > limits::FILE_MAX_BYTES {
        return Err(ProblemError::Read {
            file: file.clone(),
            reason: format!(
                "larger than {} bytes, too large for {expected}",
                limits::FILE_MAX_BYTES
            ),
        });
    }
    String::from_utf8(bytes).map_err(|e| ProblemError::Read {
        file: file.clone(),
        reason: format!(
            "not UTF-8 text (invalid byte at offset {})",
            e.utf8_error().valid_up_to()
        ),
    })
}

/// What a non-regular file is, for [`ProblemError::NotAFile`].
fn file_kind(t: std::fs::FileType) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_fifo() {
            return "a FIFO (named pipe)";
        }
        if t.is_char_device() {
            return "a character device";
        }
        if t.is_block_device() {
            return "a block device";
        }
        if t.is_socket() {
            return "a socket";
        }
    }
    if t.is_dir() {
        "a directory"
    } else if t.is_symlink() {
        "a symbolic link"
    } else {
        "a special file"
    }
}
