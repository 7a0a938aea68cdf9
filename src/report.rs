//! Batch runs over many problems: `landing report` (a browsable HTML report
//! over problem files) and `landing compare` (strategies planned alike and
//! ranked), shared by the command line and the Python package so both find
//! the same files, name the same pages and write the same bytes.
//!
//! - [`discover`] finds the problem files of the inputs; [`page_names`]
//!   gives each its page.
//! - [`out_dir`] makes an output folder ready (refusing anything that is
//!   not one, removing what a killed run left: [`crate::files::sweep`]).
//! - [`write_report`] computes every problem in parallel (rayon; problems
//!   are independent and the planner inside each shares the same pool) and
//!   writes each page whole as soon as it is drawn, then `summary.csv`,
//!   `summary.json` and `index.html` last (an index never links to a
//!   missing page). Rows keep the input order whatever order the problems
//!   finish in.
//! - [`compare`] plans every strategy in parallel; [`write_compare`] writes
//!   `compare.csv`, `compare.json` and the SVGs.
//!
//! One problem that fails in any way (an unreadable or invalid file, a
//! panic, a non-finite figure, a page that cannot be drawn) never stops the
//! others: [`crate::isolate`] turns it into that problem's error row and
//! error page. Errors that stop the whole run are [`BatchError`]s.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

use rayon::prelude::*;
use thiserror::Error;

use crate::compare::{self as strategies, StrategyPlan, StrategyResult};
use crate::files;
use crate::html::{self, Entry, ProblemReport, SummaryRow};
use crate::isolate::{finite_plan, finite_windows, isolated};
use crate::plan::PlanSettings;
use crate::Problem;

/// The planner settings of one problem: the front end's flags or arguments
/// applied to it (the balance rule may default to the problem's own).
pub type Settings<'a> = &'a (dyn Fn(&Problem) -> PlanSettings + Sync);

/// Told after each problem's page is written (from the worker threads, in
/// completion order): how a front end shows progress.
pub type ProgressFn<'a> = &'a (dyn Fn(Progress<'_>) + Sync);

/// One finished problem of [`write_report`].
#[derive(Debug, Clone, Copy)]
pub struct Progress<'a> {
    /// Problems finished so far, this one included (1 ..= `total`).
    pub done: usize,
    /// Problems in the run.
    pub total: usize,
    /// This problem's input path.
    pub input: &'a str,
    /// Whether it was computed (`false`: an error row and page).
    pub ok: bool,
}

/// What is wrong with an output folder or file ([`BatchError::Out`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OutKind {
    /// Bad input: it exists and is not a folder, or it is `-` (standard
    /// output, not a folder).
    Refused,
    /// The file system said no: the folder cannot be created or swept, or
    /// a file cannot be written.
    Io,
}

/// Why a batch run stopped before writing all of its files.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum BatchError {
    /// Bad inputs: a missing input, one that is neither a regular file nor
    /// a folder, a folder that cannot be listed, or no `*.toml` at all. The
    /// message names the input.
    #[error("{0}")]
    Input(String),
    /// The output folder or one of its files (`out = PATH: WHAT`;
    /// [`BatchError::message`] names it as a front end does).
    #[error("out = {}: {what}", path.display())]
    Out {
        /// The folder or file.
        path: PathBuf,
        /// What is wrong with it.
        what: String,
        /// Bad input or an I/O failure.
        kind: OutKind,
    },
    /// A figure of the comparison cannot be drawn.
    #[error("{0}")]
    Draw(String),
}

impl BatchError {
    /// The message, with an output error naming the output as `out_name`
    /// (the command line's `flag --out`, Python's `out`).
    pub fn message(&self, out_name: &str) -> String {
        match self {
            BatchError::Out { path, what, .. } => {
                format!("{out_name} = {}: {what}", path.display())
            }
            other => other.to_string(),
        }
    }

    /// Is this bad input (a missing input, an unusable output folder)
    /// rather than a failure of the file system or of drawing?
    pub fn is_input(&self) -> bool {
        matches!(
            self,
            BatchError::Input(_)
                | BatchError::Out {
                    kind: OutKind::Refused,
                    ..
                }
        )
    }
}

fn out_error(path: &Path, what: String, kind: OutKind) -> BatchError {
    BatchError::Out {
        path: path.to_path_buf(),
        what,
        kind,
    }
}

/// Make an output folder ready before any work: refuse `-` (standard
/// output is not a folder) and anything existing that is not a folder (a
/// link to a folder is followed: writing inside it replaces nothing but our
/// files), create it and its parents if missing, and remove the temporary
/// files a killed run left in it ([`files::sweep`]).
pub fn out_dir(dir: &Path) -> Result<(), BatchError> {
    if dir.as_os_str() == "-" {
        return Err(out_error(
            dir,
            "this command writes a folder, not standard output".to_string(),
            OutKind::Refused,
        ));
    }
    match std::fs::metadata(dir) {
        Ok(m) if m.is_dir() => {}
        Ok(_) => {
            return Err(out_error(
                dir,
                "exists and is not a folder; expected a folder (it is created if missing)"
                    .to_string(),
                OutKind::Refused,
            ))
        }
        Err(_) => std::fs::create_dir_all(dir)
            .map_err(|e| out_error(dir, format!("cannot create the folder: {e}"), OutKind::Io))?,
    }
    files::sweep(dir).map_err(|e| {
        out_error(
            dir,
            format!("cannot remove stale temporary files: {e}"),
            OutKind::Io,
        )
    })?;
    Ok(())
}

/// Check the files a folder command will write into `dir` (their `names`)
/// before any work: none may be a folder (it could not be replaced) or one
/// of the `inputs` (writing would destroy it, under any name: a hard link
/// too, [`files::same_file`]); and no input may lie in `dir` under a
/// temporary file's name ([`files::is_temp_name`]), since [`out_dir`]
/// sweeps those away. The command line and the Python package both call
/// it, with the inputs of [`input_files`] or [`report_inputs`].
pub fn check_out_names(dir: &Path, names: &[String], inputs: &[PathBuf]) -> Result<(), BatchError> {
    for name in names {
        let path = dir.join(name);
        let refuse = |what: String| {
            out_error(
                dir,
                format!("{name} {what}; expected a folder whose output files can be replaced"),
                OutKind::Refused,
            )
        };
        if std::fs::symlink_metadata(&path).is_ok_and(|m| m.is_dir()) {
            return Err(refuse("is a folder".to_string()));
        }
        // Its temporary twin a folder would stop the write midway.
        if let Some(why) = files::unwritable(&path) {
            return Err(refuse(format!("cannot be written: {why}")));
        }
        if let Some(input) = inputs.iter().find(|i| files::same_file(&path, i)) {
            return Err(refuse(format!(
                "is the input file {} (writing the output would destroy it)",
                input.display()
            )));
        }
    }
    let swept = inputs.iter().find(|i| {
        i.file_name().is_some_and(files::is_temp_name) && files::same_file(files::folder_of(i), dir)
    });
    if let Some(input) = swept {
        return Err(out_error(
            dir,
            format!(
                "holds the input file {}, whose name is a temporary file's (the folder is swept \
                 of those before writing); expected a folder without input files named so",
                input.display()
            ),
            OutKind::Refused,
        ));
    }
    Ok(())
}

/// The files `problem` was read from: its source and, for a Yeadon body,
/// its measurement file (named relative to the problem file). A built-in's
/// name is kept too (it names no file, so it matches none).
pub fn input_files(problem: &Problem) -> Vec<PathBuf> {
    let source = Path::new(&problem.source);
    let mut files = vec![source.to_path_buf()];
    if let Some(crate::problem::BodyModel::Yeadon { measurements, .. }) =
        problem.body.as_ref().map(|b| &b.model)
    {
        files.push(crate::problem::measurements_path(source, measurements));
    }
    files
}

/// The files a report over the problem files `files` ([`discover`]) reads:
/// each of them and, where one's TOML names a Yeadon measurement file
/// (`[body] measurements`), that file too. The name is read from the TOML
/// alone, without validating the problem, so that the files of a problem
/// that will fail (an error page) are protected as well. For
/// [`check_out_names`], before any work.
pub fn report_inputs(files: &[PathBuf]) -> Vec<PathBuf> {
    files
        .par_iter()
        .flat_map_iter(|file| {
            let named = files::read_regular(file)
                .ok()
                .and_then(|text| text.parse::<toml::Table>().ok())
                .and_then(|t| {
                    let given = t.get("body")?.get("measurements")?.as_str()?;
                    Some(crate::problem::measurements_path(file, given))
                });
            std::iter::once(file.clone()).chain(named)
        })
        .collect()
}

/// Write one output file whole ([`files::write_atomic`]).
fn write(path: &Path, body: &str) -> Result<(), BatchError> {
    files::write_atomic(path, body.as_bytes())
        .map_err(|e| out_error(path, format!("cannot write the file: {e}"), OutKind::Io))
}

/// The problem files of a report's inputs ([`discover`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Discovery {
    /// Every problem file, sorted, each once.
    pub files: Vec<PathBuf>,
    /// Entries skipped while walking the folders, one message each (naming
    /// the entry): links to folders, and `*.toml` entries that are not
    /// regular files. The command line prints them as warnings.
    pub skipped: Vec<String>,
}

/// Every input file, and every `*.toml` below every input folder, sorted
/// and without repeats (by canonical path: a file reached twice, through a
/// link, is one problem, under its smallest spelling). Entries are typed
/// without following links: a linked folder is not entered (no loops), a
/// link to a regular file is read, anything else named `*.toml` is skipped
/// ([`Discovery::skipped`]). A missing input, or one that is neither a
/// regular file nor a folder, is bad input, as is finding no file at all.
pub fn discover(inputs: &[PathBuf]) -> Result<Discovery, BatchError> {
    let mut found = BTreeMap::new();
    let mut skipped = Vec::new();
    for input in inputs {
        let meta = std::fs::metadata(input).map_err(|e| {
            BatchError::Input(format!(
                "input {}: no such file or folder (expected problem files or folders of them): {e}",
                input.display()
            ))
        })?;
        if meta.is_dir() {
            walk(input, &mut found, &mut skipped).map_err(|e| {
                BatchError::Input(format!(
                    "input {}: cannot list the folder: {e}",
                    input.display()
                ))
            })?;
        } else if meta.is_file() {
            add(input, &mut found);
        } else {
            return Err(BatchError::Input(format!(
                "input {}: not a regular file or folder (a device, FIFO or socket); expected problem files or folders of them",
                input.display()
            )));
        }
    }
    if found.is_empty() {
        return Err(BatchError::Input(
            "no *.toml problem files found in the inputs".to_string(),
        ));
    }
    let mut files: Vec<PathBuf> = found.into_values().collect();
    files.sort();
    Ok(Discovery { files, skipped })
}

/// Record `path` under its canonical path, keeping the smallest spelling.
fn add(path: &Path, found: &mut BTreeMap<PathBuf, PathBuf>) {
    let key = std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf());
    found
        .entry(key)
        .and_modify(|p| {
            if path < p.as_path() {
                *p = path.to_path_buf();
            }
        })
        .or_insert_with(|| path.to_path_buf());
}

/// `*.toml` regular files below `dir` (see [`discover`]).
fn walk(
    dir: &Path,
    found: &mut BTreeMap<PathBuf, PathBuf>,
    skipped: &mut Vec<String>,
) -> std::io::Result<()> {
    for entry in std::fs::read_dir(dir)? {
        let entry = entry?;
        let path = entry.path();
        let kind = entry.file_type()?;
        let toml = files::has_extension(&path, "toml");
        let shown = path.display();
        if kind.is_dir() {
            walk(&path, found, skipped)?;
        } else if kind.is_file() {
            if toml {
                add(&path, found);
            }
        } else if kind.is_symlink() {
            match std::fs::metadata(&path) {
                Ok(m) if m.is_file() && toml => add(&path, found),
                Ok(m) if m.is_dir() => {
                    skipped.push(format!("{shown}: a link to a folder; not followed"))
                }
                Ok(m) if !m.is_file() && toml => skipped.push(format!(
                    "{shown}: links to something that is not a regular file; skipped"
                )),
                Err(e) if toml => skipped.push(format!("{shown}: a broken link ({e}); skipped")),
                _ => {}
            }
        } else if toml {
            skipped.push(format!(
                "{shown}: not a regular file (a device, FIFO or socket); skipped"
            ));
        }
    }
    Ok(())
}

/// The longest stem of a page name (characters, all ASCII): with its
/// number, `.html` and the temporary twin's `.NAME.landing-tmp` it stays far
/// inside a file system's 255 bytes, whatever the input file's name.
const PAGE_STEM_MAX: usize = 100;

/// A page file name per input: its stem with anything but ASCII letters,
/// digits, `-` and `_` replaced by `_`, cut to `PAGE_STEM_MAX`
/// characters, prefixed with `problem-` when empty or `index` or `summary`
/// in any case (the report's own files), and made unique in input order
/// (`NAME-2.html`, `NAME-3.html`…) ignoring case, as a case-insensitive
/// file system would.
pub fn page_names(files: &[PathBuf]) -> Vec<String> {
    let mut used = BTreeSet::new();
    files
        .iter()
        .map(|f| {
            let stem: String = f
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default()
                .chars()
                .map(|c| {
                    if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                        c
                    } else {
                        '_'
                    }
                })
                .take(PAGE_STEM_MAX)
                .collect();
            // Compared in any case: `INDEX.html` and `index.html`, `P.html`
            // and `p.html` are one file on a case-insensitive file system.
            let reserved = ["index", "summary"]
                .iter()
                .any(|r| stem.eq_ignore_ascii_case(r));
            let stem = if stem.is_empty() || reserved {
                format!("problem-{stem}")
            } else {
                stem
            };
            let mut name = format!("{stem}.html");
            let mut k = 2;
            while !used.insert(name.to_ascii_lowercase()) {
                name = format!("{stem}-{k}.html");
                k += 1;
            }
            name
        })
        .collect()
}

/// One problem's entry and page: read, validated, planned, its band
/// computed and its page drawn, each step isolated. Any failure is the
/// entry's error (naming `input`) and the page its error page.
pub fn problem_page(
    path: &Path,
    input: &str,
    page: &str,
    settings: Settings<'_>,
) -> (Entry, String) {
    let outcome = isolated(input, || {
        let text = files::read_regular(path)?;
        let problem = Problem::from_toml_str(&text, input).map_err(|e| e.to_string())?;
        let settings = settings(&problem);
        let report = ProblemReport::compute(problem, text, &settings)?;
        finite_plan(&report.plan)
            .and_then(|()| finite_windows(&report.windows))
            .map_err(|e| format!("{input}: {e}"))?;
        Ok(Box::new(report))
    });
    let mut entry = Entry {
        input: input.to_string(),
        page: page.to_string(),
        outcome,
    };
    let drawn = isolated(input, || {
        html::page(&entry).map_err(|e| format!("{input}: cannot draw the page: {e}"))
    });
    match drawn {
        Ok(body) => (entry, body),
        Err(e) => {
            let body = html::error_page(&entry.input, &e);
            entry.outcome = Err(e);
            (entry, body)
        }
    }
}

/// Compute every file (from [`discover`]) in parallel and write the report
/// into `out` (made ready with [`out_dir`] first): each page whole as soon
/// as it is drawn, then `summary.csv`, `summary.json` and `index.html`.
/// `progress` is told after each page. Returns the summary rows, in the
/// order of `files`; a problem that failed is an `"error"` row, not an
/// `Err` (that is for an output file that cannot be written).
pub fn write_report(
    files: &[PathBuf],
    out: &Path,
    settings: Settings<'_>,
    progress: ProgressFn<'_>,
) -> Result<Vec<SummaryRow>, BatchError> {
    let pages = page_names(files);
    let done = AtomicUsize::new(0);
    // Problems run in parallel, and the planner inside each also uses the
    // pool (rayon shares the threads). `collect` on an indexed iterator
    // keeps the input order. Pages are not held in memory.
    let entries: Vec<Entry> = files
        .par_iter()
        .zip(pages.par_iter())
        .map(|(path, page)| {
            let input = path.display().to_string();
            let (entry, body) = problem_page(path, &input, page, settings);
            write(&out.join(&entry.page), &body)?;
            progress(Progress {
                done: done.fetch_add(1, Ordering::SeqCst) + 1,
                total: files.len(),
                input: &input,
                ok: entry.outcome.is_ok(),
            });
            Ok(entry)
        })
        .collect::<Result<_, BatchError>>()?;
    let rows = html::summary(&entries);
    let [csv, json, index] = REPORT_FILES;
    write(&out.join(csv), &html::summary_csv(&rows))?;
    write(&out.join(json), &html::summary_json(&rows))?;
    write(&out.join(index), &html::index(&rows))?;
    Ok(rows)
}

/// The files a report writes beside its pages ([`page_names`]), last.
pub const REPORT_FILES: [&str; 3] = ["summary.csv", "summary.json", "index.html"];

/// Every file a comparison may write ([`write_compare`]): the tables, then
/// the SVGs of [`crate::compare::svgs`].
pub const COMPARE_FILES: [&str; 6] = [
    "compare.csv",
    "compare.json",
    strategies::SVG_FILES[0],
    strategies::SVG_FILES[1],
    strategies::SVG_FILES[2],
    strategies::SVG_FILES[3],
];

/// Plan every strategy (one problem each) in parallel, each isolated: a
/// panic or a non-finite figure is that strategy's error row. In the order
/// of `problems`.
pub fn compare(problems: &[Problem], settings: Settings<'_>) -> Vec<StrategyResult> {
    problems
        .par_iter()
        .map(|p| {
            let settings = settings(p);
            let outcome = isolated(&p.source, || {
                let s = StrategyPlan::compute(p, &settings)?;
                finite_plan(&s.plan)
                    .and_then(|()| finite_windows(&s.windows))
                    .map_err(|e| format!("{}: {e}", p.source))?;
                Ok(Box::new(s))
            });
            StrategyResult {
                source: p.source.clone(),
                name: p.name.clone(),
                outcome,
            }
        })
        .collect()
}

/// Write a comparison into `dir` (made ready with [`out_dir`] first):
/// `compare.csv`, `compare.json` and the SVGs of
/// [`crate::compare::svgs`], each whole. An SVG of [`COMPARE_FILES`] that
/// this comparison has nothing for (postures without a target, flight
/// strips without a flight) is removed if an earlier run left one, so that
/// the folder never shows a figure of another comparison.
pub fn write_compare(dir: &Path, results: &[StrategyResult]) -> Result<(), BatchError> {
    let [csv, json, ..] = COMPARE_FILES;
    let mut files = vec![
        (csv.to_string(), strategies::csv(results)),
        (json.to_string(), strategies::json(results)),
    ];
    files.extend(strategies::svgs(results).map_err(|e| BatchError::Draw(e.to_string()))?);
    // All or none: every temporary file first, then the renames.
    let paths: Vec<PathBuf> = files.iter().map(|(name, _)| dir.join(name)).collect();
    let contents: Vec<(&Path, &[u8])> = paths
        .iter()
        .zip(&files)
        .map(|(p, (_, body))| (p.as_path(), body.as_bytes()))
        .collect();
    files::write_all_atomic(&contents).map_err(|(k, e)| {
        out_error(
            &paths[k],
            format!("cannot write the file: {e} (no output file written)"),
            OutKind::Io,
        )
    })?;
    for name in strategies::SVG_FILES {
        let stale = dir.join(name);
        let ours = std::fs::symlink_metadata(&stale).is_ok_and(|m| m.is_file());
        if ours && !files.iter().any(|(n, _)| n == name) {
            match std::fs::remove_file(&stale) {
                // Gone meanwhile: nothing stale is left either.
                Err(e) if e.kind() != std::io::ErrorKind::NotFound => {
                    return Err(out_error(
                        &stale,
                        format!("cannot remove this earlier run's figure: {e}"),
                        OutKind::Io,
                    ));
                }
                _ => {}
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Page names: unsafe characters replaced, the report's own names
    /// avoided, repeats numbered in input order.
    #[test]
    fn page_names_are_safe_and_unique() {
        let files: Vec<PathBuf> = [
            "a/x.toml",
            "b/x.toml",
            "c/x.toml",
            "index.toml",
            "summary.toml",
            "a b/é?.toml",
            ".toml",
        ]
        .iter()
        .map(PathBuf::from)
        .collect();
        assert_eq!(
            page_names(&files),
            [
                "x.html",
                "x-2.html",
                "x-3.html",
                "problem-index.html",
                "problem-summary.html",
                "__.html",
                "_toml.html"
            ]
        );
        // Names that differ only in case are one file on a case-insensitive
        // file system (macOS, Windows): numbered apart, and `INDEX` is the
        // report's index there.
        let files: Vec<PathBuf> = ["a/P.toml", "b/p.TOML", "INDEX.toml", "Summary.toml"]
            .iter()
            .map(PathBuf::from)
            .collect();
        assert_eq!(
            page_names(&files),
            [
                "P.html",
                "p-2.html",
                "problem-INDEX.html",
                "problem-Summary.html"
            ]
        );
    }

    /// The output checks: `-` and a file are refused as bad input naming
    /// the output as the front end does; a missing folder is created.
    #[test]
    fn out_dir_refuses_what_is_not_a_folder() {
        let dir = tempfile::tempdir().expect("tempdir");
        let e = out_dir(Path::new("-")).expect_err("stdout");
        assert!(e.is_input());
        assert_eq!(
            e.message("flag --out"),
            "flag --out = -: this command writes a folder, not standard output"
        );
        let file = dir.path().join("f");
        std::fs::write(&file, "mine").expect("write");
        let e = out_dir(&file).expect_err("a file");
        assert!(e.is_input() && e.to_string().contains("exists and is not a folder"));
        assert_eq!(std::fs::read_to_string(&file).expect("read"), "mine");
        let new = dir.path().join("new/deeper");
        out_dir(&new).expect("created");
        assert!(new.is_dir());
    }

    /// A report over a good and a bad file: rows in input order, the bad
    /// one an error row with its own page, progress told once per problem.
    #[test]
    fn one_bad_problem_is_an_error_row_and_the_others_are_written() {
        let dir = tempfile::tempdir().expect("tempdir");
        let inputs = dir.path().join("in");
        std::fs::create_dir(&inputs).expect("mkdir");
        let single = crate::problem::BUILTIN[0].1;
        std::fs::write(inputs.join("a.toml"), "name = 3").expect("write");
        std::fs::write(inputs.join("b.toml"), single).expect("write");
        let found = discover(&[inputs]).expect("two files");
        assert_eq!(found.files.len(), 2);
        let out = dir.path().join("out");
        out_dir(&out).expect("ready");
        let told = std::sync::Mutex::new(Vec::new());
        let settings = |p: &Problem| {
            let mut s = PlanSettings::new(p.model.balance_rule);
            s.samples = 200;
            s
        };
        let rows = write_report(&found.files, &out, &settings, &|p: Progress<'_>| {
            told.lock().expect("lock").push((p.done, p.total, p.ok));
        })
        .expect("written");
        let status: Vec<&str> = rows.iter().map(|r| r.status.as_str()).collect();
        assert_eq!(status, ["error", "ok"]);
        let mut told = told.into_inner().expect("lock");
        told.sort();
        assert_eq!(
            told.iter().map(|t| (t.0, t.1)).collect::<Vec<_>>(),
            [(1, 2), (2, 2)]
        );
        assert_eq!(told.iter().filter(|t| t.2).count(), 1);
        for f in [
            "a.html",
            "b.html",
            "index.html",
            "summary.csv",
            "summary.json",
        ] {
            assert!(out.join(f).is_file(), "{f}");
        }
    }
}
