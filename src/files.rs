//! Writing whole files, removing what a killed run left, and reading only
//! regular files: the file handling the `landing` command line and the
//! Python package share, so both write the same files the same way.
//!
//! - Every file is written to `.NAME.landing-tmp` beside it, then renamed
//!   over `NAME` ([`write_atomic`]). The temporary name is fixed, so a run
//!   killed mid-write leaves a file the next run finds and replaces.
//! - An output folder is swept of those files (and of the `.NAME.tmp-PID`
//!   files earlier versions left) before anything is written into it
//!   ([`sweep`]); a single output file has its own earlier-version
//!   leftovers removed by [`sweep_for`].
//! - [`read_regular`] reads a problem file only if it is a regular file
//!   (checked before opening, so a FIFO never blocks).
//! - [`same_file`] tells whether two names are one existing file, for the
//!   checks that no output replaces an input; [`unwritable`] what would
//!   make writing a file fail that can be seen before any work.
//! - Several files are written all or none ([`write_all_atomic`]): every
//!   temporary file first, then the renames.
//!
//! Standard library only; errors are [`std::io::Error`] or, for
//! [`read_regular`], the message the command line prints.

use std::ffi::OsStr;
use std::fs;
use std::io::{self, Write as _};
use std::path::Path;

/// Suffix of a temporary file, `.NAME.landing-tmp`.
pub const TMP_SUFFIX: &str = ".landing-tmp";

/// The temporary file [`write_atomic`] writes `path` through:
/// `.NAME.landing-tmp` in the same folder (`.` for a bare file name).
/// `None` if `path` has no file name (`/`, `..`).
pub fn temp_path(path: &Path) -> Option<std::path::PathBuf> {
    let name = path.file_name()?;
    Some(folder_of(path).join(format!(".{}{TMP_SUFFIX}", name.to_string_lossy())))
}

/// Whether `path`'s extension is `ext`, in any case (`X.JSON` is JSON,
/// `P.Toml` a problem file).
pub fn has_extension(path: &Path, ext: &str) -> bool {
    path.extension()
        .and_then(OsStr::to_str)
        .is_some_and(|e| e.eq_ignore_ascii_case(ext))
}

/// The folder `path` is in: its parent, or `.` for a bare file name.
pub fn folder_of(path: &Path) -> &Path {
    match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    }
}

/// Is `name` a temporary file of ours: `.NAME.landing-tmp`, or the
/// `.NAME.tmp-PID` of earlier versions?
pub fn is_temp_name(name: &OsStr) -> bool {
    let Some(name) = name.to_str() else {
        return false;
    };
    if !name.starts_with('.') {
        return false;
    }
    if name.ends_with(TMP_SUFFIX) {
        return true;
    }
    name.rsplit_once(".tmp-").is_some_and(|(stem, pid)| {
        stem.len() > 1 && !pid.is_empty() && pid.bytes().all(|b| b.is_ascii_digit())
    })
}

/// Remove our temporary files (those [`is_temp_name`] recognises; regular
/// files only, never a link or folder of that name) directly in `dir`, not
/// below it. Returns how many were removed.
pub fn sweep(dir: &Path) -> io::Result<usize> {
    let mut removed = 0;
    for entry in fs::read_dir(dir)? {
        let entry = entry?;
        if is_temp_name(&entry.file_name()) && entry.file_type()?.is_file() {
            fs::remove_file(entry.path())?;
            removed += 1;
        }
    }
    Ok(removed)
}

/// Remove the `.NAME.tmp-PID` files earlier versions left beside `path`
/// when killed (best effort: what cannot be removed is left). Its
/// `.NAME.landing-tmp` is replaced by [`write_atomic`] itself.
pub fn sweep_for(path: &Path) {
    let Some(name) = path.file_name() else {
        return;
    };
    let prefix = format!(".{}.tmp-", name.to_string_lossy());
    let Ok(entries) = fs::read_dir(folder_of(path)) else {
        return;
    };
    for entry in entries.flatten() {
        let n = entry.file_name();
        let ours = n.to_str().is_some_and(|n| {
            n.strip_prefix(&prefix)
                .is_some_and(|pid| !pid.is_empty() && pid.bytes().all(|b| b.is_ascii_digit()))
        });
        if ours && entry.file_type().is_ok_and(|t| t.is_file()) {
            let _ = fs::remove_file(entry.path());
        }
    }
}

/// Write `contents` to `path` whole or not at all: into `.NAME.landing-tmp`
/// in the same folder ([`temp_path`]; a stale one is removed first, never
/// written through), then renamed over `path`. On failure the temporary
/// file is removed and `path` is left as it was.
pub fn write_atomic(path: &Path, contents: &[u8]) -> io::Result<()> {
    write_all_atomic(&[(path, contents)]).map_err(|(_, e)| e)
}

/// Write several files all or none, as far as the file system allows:
/// every file's `.NAME.landing-tmp` is written first (as [`write_atomic`]
/// does), and only when all are written are they renamed over their
/// names. A failure while writing removes the temporary files and leaves
/// every `path` as it was; the error carries the index of the file that
/// failed. (A rename that fails after others succeeded, which needs the
/// folder to change under the run, leaves the earlier files written.)
pub fn write_all_atomic(files: &[(&Path, &[u8])]) -> Result<(), (usize, io::Error)> {
    let mut temps = Vec::with_capacity(files.len());
    let remove_all = |temps: &[std::path::PathBuf]| {
        for t in temps {
            let _ = fs::remove_file(t);
        }
    };
    for (k, (path, contents)) in files.iter().enumerate() {
        let written = temp_path(path)
            .ok_or_else(|| io::Error::new(io::ErrorKind::InvalidInput, "not a file name"))
            .and_then(|tmp| {
                match fs::remove_file(&tmp) {
                    Ok(()) => {}
                    Err(e) if e.kind() == io::ErrorKind::NotFound => {}
                    Err(e) => return Err(e),
                }
                let created = fs::OpenOptions::new()
                    .write(true)
                    .create_new(true)
                    .open(&tmp);
                // Created (even if the write then fails): removed on failure.
                let result = created.and_then(|mut f| {
                    temps.push(tmp.clone());
                    f.write_all(contents)
                });
                result.map(|()| tmp)
            });
        if let Err(e) = written {
            remove_all(&temps);
            return Err((k, e));
        }
    }
    for (k, ((path, _), tmp)) in files.iter().zip(&temps).enumerate() {
        if let Err(e) = fs::rename(tmp, path) {
            remove_all(&temps[k..]);
            return Err((k, e));
        }
    }
    Ok(())
}

/// Why [`write_atomic`] could not write `path`, as far as can be told
/// before any work, or `None`: a name ending in `/` (or `/.`) names a
/// folder, and a `.NAME.landing-tmp` that is a folder cannot be replaced
/// by the temporary file. (What `path` itself is, and whether its folder
/// exists, the callers check with their own messages.)
pub fn unwritable(path: &Path) -> Option<String> {
    let text = path.as_os_str().as_encoded_bytes();
    if text.ends_with(b"/") || text.ends_with(b"/.") {
        return Some("ends in / and so names a folder".to_string());
    }
    let twin = temp_path(path)?;
    match fs::symlink_metadata(&twin) {
        Ok(m) if m.is_dir() => Some(format!(
            "its temporary file {} is a folder, which writing cannot replace (remove it)",
            twin.display()
        )),
        _ => None,
    }
}

/// The text of a problem file, only if it is a regular file (checked before
/// opening, so a FIFO never blocks), as [`crate::problem::read_text`] reads
/// it (its size bound, the byte offset of invalid UTF-8); the message names
/// the file: `FILE: not a regular file but …` or `FILE: cannot read the
/// file: REASON`.
pub fn read_regular(path: &Path) -> Result<String, String> {
    crate::problem::read_text(path).map_err(|e| e.to_string())
}

/// Whether `a` and `b` are one existing file, under any names: the same
/// device and inode on Unix (a hard link too), the same canonical path
/// elsewhere.
pub fn same_file(a: &Path, b: &Path) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        match (fs::metadata(a), fs::metadata(b)) {
            (Ok(x), Ok(y)) => x.dev() == y.dev() && x.ino() == y.ino(),
            _ => false,
        }
    }
    #[cfg(not(unix))]
    {
        match (fs::canonicalize(a), fs::canonicalize(b)) {
            (Ok(x), Ok(y)) => x == y,
            _ => false,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Issue 10: the sweep the command line and the Python package share
    /// removes our temporary files (both spellings) directly in the folder
    /// and keeps everything else: other files, a folder or a link named like
    /// a temporary file (and the link's target), and files one level down.
    #[test]
    fn sweep_removes_only_our_temporary_files() {
        let dir = tempfile::tempdir().expect("tempdir");
        let d = dir.path();
        for n in [
            ".a.html.landing-tmp",
            ".b.csv.tmp-42",
            "keep.html",
            ".hidden",
        ] {
            fs::write(d.join(n), "x").expect("write");
        }
        fs::create_dir(d.join(".dir.landing-tmp")).expect("mkdir");
        fs::create_dir(d.join("sub")).expect("mkdir");
        fs::write(d.join("sub/.c.landing-tmp"), "x").expect("write");
        fs::write(d.join("target"), "keep").expect("write");
        std::os::unix::fs::symlink(d.join("target"), d.join(".l.landing-tmp")).expect("symlink");

        assert_eq!(sweep(d).expect("sweep"), 2);
        let mut left: Vec<String> = fs::read_dir(d)
            .expect("list")
            .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
            .collect();
        left.sort();
        assert_eq!(
            left,
            [
                ".dir.landing-tmp",
                ".hidden",
                ".l.landing-tmp",
                "keep.html",
                "sub",
                "target"
            ]
        );
        assert!(d.join("sub/.c.landing-tmp").exists());
        assert_eq!(sweep(d).expect("second sweep"), 0);
    }

    /// Issue 10: the temporary name is the fixed `.NAME.landing-tmp` beside
    /// the file (what the Python package's tests look for), and a written
    /// file leaves none behind.
    #[test]
    fn temp_path_is_fixed_and_cleared() {
        assert_eq!(
            temp_path(Path::new("out/index.html")),
            Some(Path::new("out/.index.html.landing-tmp").to_path_buf())
        );
        assert_eq!(
            temp_path(Path::new("a.csv")),
            Some(Path::new("./.a.csv.landing-tmp").to_path_buf())
        );
        assert_eq!(temp_path(Path::new("/")), None);
        let dir = tempfile::tempdir().expect("tempdir");
        let out = dir.path().join("x.txt");
        write_atomic(&out, b"one").expect("write");
        write_atomic(&out, b"two").expect("rewrite");
        assert_eq!(fs::read_to_string(&out).expect("read"), "two");
        assert!(!temp_path(&out).expect("name").exists());
    }

    /// Issue 23, item 2: two files are written both or neither. The second
    /// one's folder is gone (what no check before the work can see if it
    /// goes during the work): the first file is not written either, and no
    /// temporary file is left.
    #[test]
    fn several_files_are_written_all_or_none() {
        let dir = tempfile::tempdir().expect("tempdir");
        let d = dir.path();
        let first = d.join("t.csv");
        let second = d.join("gone/s.svg");
        let err = write_all_atomic(&[(&first, b"csv"), (&second, b"svg")]).expect_err("fails");
        assert_eq!(err.0, 1);
        assert!(fs::read_dir(d).expect("list").next().is_none());
        // With both folders there, both are written.
        fs::create_dir(d.join("gone")).expect("mkdir");
        write_all_atomic(&[(&first, b"csv"), (&second, b"svg")]).expect("writes");
        assert_eq!(fs::read_to_string(&first).expect("read"), "csv");
        assert_eq!(fs::read_to_string(&second).expect("read"), "svg");
        assert!(!temp_path(&first).expect("name").exists());
    }
}
