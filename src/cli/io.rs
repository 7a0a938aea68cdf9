//! Files on the command line's side: checking `--out` before any work,
//! writing whole files, removing what a killed run left, and reading only
//! regular files.
//!
//! - A file `--out` must be missing or a regular file (never a symbolic
//!   link, device, FIFO, socket or folder: writing by rename would replace
//!   it), or `-` for standard output; it must not be one of the inputs.
//! - A folder `--out` must be missing (it is created) or a folder (a link to
//!   a folder is followed: writing inside it replaces nothing but our files).
//! - Every file is written to `.NAME.landing-tmp` beside it, then renamed
//!   over `NAME`. The name is fixed, so a run killed mid-write leaves a file
//!   the next run finds: a folder `--out` is swept of them (and of the
//!   `.NAME.tmp-PID` files earlier versions left) before writing. The
//!   writing, sweeping and reading are [`landing::files`]'s; this module
//!   adds the `--out` checks and the messages naming the flag.

use std::fs;
use std::io;
use std::path::{Path, PathBuf};

use anyhow::{anyhow, Context};

// Writing, sweeping and reading are the library's (`landing::files`),
// shared with the Python package so both write files the same way.
use landing::files::{folder_of, same_file, sweep, sweep_for, write_atomic};
use landing::report;

use super::failure::{runtime, usage, Failure};

/// Check the files a folder command will write into `dir` (their `names`)
/// before any work ([`report::check_out_names`]: none a folder or an
/// input), the message naming the flag.
pub fn out_names(dir: &Path, names: &[String], inputs: &[String]) -> Result<(), Failure> {
    let inputs: Vec<PathBuf> = inputs.iter().map(PathBuf::from).collect();
    report::check_out_names(dir, names, &inputs)
        .map_err(|e| usage(anyhow!(e.message("flag --out"))))
}

/// Write a command's text to standard output. A reader that has gone away
/// (a broken pipe: `landing window … | head -1`) ends the output quietly,
/// as it asked; any other failure (`> /dev/full`) is an error, exit 1.
pub fn to_stdout(text: &str) -> Result<(), Failure> {
    use std::io::Write;
    let mut out = io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Err(e) if e.kind() != io::ErrorKind::BrokenPipe => Err(runtime(
            anyhow!(e).context("cannot write to standard output"),
        )),
        _ => Ok(()),
    }
}

/// Write a message to standard error, its control characters escaped but
/// its line breaks (a file name may hold any: [`one_line`] escapes those
/// too), ignoring a failure: a message that cannot be shown must not end
/// the command.
pub fn to_stderr(message: &str) {
    use std::io::Write;
    let _ = writeln!(io::stderr().lock(), "{}", escaped(message, true));
}

/// `name` with every control character escaped (`\u{1b}`), line breaks
/// too: for a file name inside a one-line message.
pub fn one_line(name: &str) -> String {
    escaped(name, false)
}

fn escaped(text: &str, keep_line_breaks: bool) -> String {
    let mut shown = String::with_capacity(text.len());
    for c in text.chars() {
        if (keep_line_breaks && c == '\n') || !c.is_control() {
            shown.push(c);
        } else {
            shown.extend(c.escape_unicode());
        }
    }
    shown
}

/// Where a command with a file `--out` writes.
#[derive(Debug, PartialEq)]
pub enum Sink {
    /// Standard output (no `--out`, or `--out -`).
    Stdout,
    /// This file, written whole.
    File(PathBuf),
}

impl Sink {
    /// Write the command's whole output.
    pub fn emit(&self, text: &str) -> Result<(), Failure> {
        self.emit_named("--out", text)
    }

    /// [`Sink::emit`] for the file flag `flag`, named in its messages.
    pub fn emit_named(&self, flag: &str, text: &str) -> Result<(), Failure> {
        match self {
            Sink::Stdout => to_stdout(text),
            Sink::File(path) => {
                sweep_for(path);
                write_file_named(flag, path, text)
            }
        }
    }
}

/// The longest file name most file systems take (bytes).
const NAME_MAX_BYTES: usize = 255;

/// What a file `--out` names, checked before any work: missing or a
/// regular file in an existing folder, and not one of `inputs` (problem
/// paths or built-in names).
pub fn out_file(out: Option<&Path>, inputs: &[String]) -> Result<Sink, Failure> {
    out_file_named("--out", out, inputs)
}

/// [`out_file`] for the file flag `flag` (`--out`, `--svg`), named in its
/// messages.
pub fn out_file_named(flag: &str, out: Option<&Path>, inputs: &[String]) -> Result<Sink, Failure> {
    let Some(path) = out else {
        return Ok(Sink::Stdout);
    };
    if path.as_os_str() == "-" {
        return Ok(Sink::Stdout);
    }
    checked_file(flag, path, inputs, " (or - for standard output)").map(Sink::File)
}

/// The checks of [`out_file_named`] on a file `path` (not `-`); `dash`
/// is the refusals' hint at `-` (empty for a flag that refuses it).
fn checked_file(
    flag: &str,
    path: &Path,
    inputs: &[String],
    dash: &str,
) -> Result<PathBuf, Failure> {
    let refuse = |what: &str| {
        usage(anyhow!(
            "flag {flag} = {}: {what}; expected a regular file{dash}",
            path.display()
        ))
    };
    match fs::symlink_metadata(path) {
        Ok(m) if m.file_type().is_symlink() => {
            return Err(refuse(
                "is a symbolic link (writing would replace the link)",
            ))
        }
        Ok(m) if m.is_dir() => return Err(refuse("is a folder")),
        Ok(m) if !m.is_file() => return Err(refuse("is a device, FIFO or socket")),
        Ok(_) => {
            if let Some(input) = inputs.iter().find(|i| same_file(path, Path::new(i))) {
                return Err(refuse(&format!("is the input file {input}")));
            }
        }
        Err(e) if e.kind() == io::ErrorKind::NotFound => {}
        Err(e) => return Err(refuse(&format!("cannot be examined: {e}"))),
    }
    // Writing removes a stale `.NAME.landing-tmp` first: it must not be an
    // input.
    if let Some(twin) = landing::files::temp_path(path) {
        if let Some(input) = inputs.iter().find(|i| same_file(&twin, Path::new(i))) {
            return Err(refuse(&format!(
                "has the input file {input} as its temporary file (which writing removes)"
            )));
        }
    }
    // The temporary twin `.NAME.landing-tmp` must fit a file name's 255
    // bytes too: checked now, not after the work.
    let name_len = path.file_name().map_or(0, |n| n.as_encoded_bytes().len());
    let longest = NAME_MAX_BYTES - 1 - landing::files::TMP_SUFFIX.len();
    if name_len > longest {
        return Err(refuse(&format!(
            "its file name is {name_len} bytes long, and with its temporary twin's \".\" and \"{}\" it \
             would pass a file system's {NAME_MAX_BYTES}: at most {longest} bytes",
            landing::files::TMP_SUFFIX
        )));
    }
    if let Some(why) = landing::files::unwritable(path) {
        return Err(refuse(&why));
    }
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        if !dir.is_dir() {
            return Err(usage(anyhow!(
                "flag {flag} = {}: folder {} does not exist",
                path.display(),
                dir.display()
            )));
        }
    }
    Ok(path.to_path_buf())
}

/// Make a folder `--out` ready: refuse anything existing that is not a
/// folder, create it (and parents), and remove the temporary files a killed
/// run left there.
pub fn out_dir(dir: &Path) -> Result<(), Failure> {
    if dir.as_os_str() == "-" {
        return Err(usage(anyhow!(
            "flag --out = -: this command writes a folder, not standard output"
        )));
    }
    match fs::metadata(dir) {
        Ok(m) if m.is_dir() => {}
        Ok(_) => {
            return Err(usage(anyhow!(
                "flag --out = {}: exists and is not a folder; expected a folder (it is created if missing)",
                dir.display()
            )))
        }
        Err(_) => {
            fs::create_dir_all(dir)
                .with_context(|| {
                    format!("flag --out = {}: cannot create the folder", dir.display())
                })
                .map_err(usage)?;
        }
    }
    sweep(dir)
        .with_context(|| {
            format!(
                "flag --out = {}: cannot remove stale temporary files",
                dir.display()
            )
        })
        .map_err(usage)?;
    Ok(())
}

/// Write `text` to `path` whole (see [`write_atomic`]); a failure names
/// the file flag `flag`.
pub fn write_file_named(flag: &str, path: &Path, text: &str) -> Result<(), Failure> {
    write_atomic(path, text.as_bytes())
        .with_context(|| format!("flag {flag} = {}: cannot write the file", path.display()))
        .map_err(usage)
}

/// Write every `(flag, path, text)` whole, all or none
/// ([`landing::files::write_all_atomic`]: all temporary files first, then
/// the renames), after removing what earlier versions left beside each
/// ([`sweep_for`]). A failure names the file's flag and says that no file
/// was written.
pub fn write_files(files: &[(&str, &Path, &str)]) -> Result<(), Failure> {
    for (_, path, _) in files {
        sweep_for(path);
    }
    let contents: Vec<(&Path, &[u8])> = files.iter().map(|(_, p, t)| (*p, t.as_bytes())).collect();
    landing::files::write_all_atomic(&contents).map_err(|(k, e)| {
        let (flag, path, _) = files[k];
        let none = if files.len() > 1 {
            " (no output file written)"
        } else {
            ""
        };
        usage(anyhow!(
            "flag {flag} = {}: cannot write the file: {e}{none}",
            path.display()
        ))
    })
}

/// A file flag checked as `--out` is ([`out_file_named`]): missing or a regular
/// file in an existing folder, not a link or an input; `-` is refused
/// (standard output carries the table or JSON).
pub fn file_flag(
    flag: &str,
    path: Option<&Path>,
    inputs: &[String],
) -> Result<Option<PathBuf>, Failure> {
    let Some(path) = path else {
        return Ok(None);
    };
    if path.as_os_str() == "-" {
        return Err(usage(anyhow!(
            "flag {flag} = -: expected a file (standard output carries the table or JSON)"
        )));
    }
    checked_file(flag, path, inputs, "").map(Some)
}

/// The input files of a loaded problem
/// ([`report::input_files`]: the file itself and, for a Yeadon body, its
/// measurement file), as the `--out` checks take them.
pub fn input_files(problem: &landing::Problem) -> Vec<String> {
    report::input_files(problem)
        .iter()
        .map(|f| f.to_string_lossy().into_owned())
        .collect()
}

/// Whether `a` and `b` name one file, existing or not: [`same_file`], or
/// the same name in the same folder however spelt (`./p.json`, `p.json`).
pub fn same_target(a: &Path, b: &Path) -> bool {
    a == b
        || same_file(a, b)
        || (a.file_name() == b.file_name() && same_file(folder_of(a), folder_of(b)))
}

#[cfg(test)]
mod tests {
    use super::*;
    use landing::files::is_temp_name;
    use std::ffi::OsStr;

    /// Issue 7, defect 7: the names a sweep removes, and the ones it keeps.
    #[test]
    fn temp_names() {
        for n in [".index.html.landing-tmp", ".a.html.tmp-1234", ".x.tmp-1"] {
            assert!(is_temp_name(OsStr::new(n)), "{n}");
        }
        for n in [
            "index.html",
            "a.tmp-12",
            ".tmp-12",
            ".a.tmp-",
            ".a.tmp-12x",
            ".hidden",
        ] {
            assert!(!is_temp_name(OsStr::new(n)), "{n}");
        }
    }

    /// A stale temporary file that is a symbolic link is removed, not
    /// written through.
    #[test]
    fn stale_temp_link_is_not_followed() {
        let dir = tempfile::tempdir().expect("tempdir");
        let victim = dir.path().join("victim");
        fs::write(&victim, "keep").expect("write");
        std::os::unix::fs::symlink(&victim, dir.path().join(".out.txt.landing-tmp"))
            .expect("symlink");
        write_atomic(&dir.path().join("out.txt"), b"new").expect("write");
        assert_eq!(fs::read_to_string(&victim).expect("read"), "keep");
        assert_eq!(
            fs::read_to_string(dir.path().join("out.txt")).expect("read"),
            "new"
        );
    }
}
