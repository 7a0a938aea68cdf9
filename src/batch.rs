//! `landing report`: find the problem files, compute them in parallel with a
//! progress display, and write the report folder. One bad problem never
//! stops the others; every file is written atomically.

use std::collections::BTreeSet;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};

use anyhow::anyhow;
use indicatif::{ProgressBar, ProgressStyle};
use rayon::prelude::*;

use landing::html::{self, Entry, ProblemReport};
use landing::Problem;

use crate::cli::{ensure_dir, usage, write_file, Failure, PlannerFlags};

pub fn run(inputs: &[PathBuf], planner: &PlannerFlags, out: &Path) -> Result<(), Failure> {
    planner.check()?;
    let files = discover(inputs)?;
    ensure_dir(out)?;
    let pages = page_names(&files);

    let bar = if std::io::stderr().is_terminal() {
        let bar = ProgressBar::new(files.len() as u64);
        if let Ok(style) =
            ProgressStyle::with_template("{bar:40} {pos}/{len} problems  {elapsed} {msg}")
        {
            bar.set_style(style);
        }
        Some(bar)
    } else {
        None
    };
    let done = std::sync::atomic::AtomicUsize::new(0);
    let entries: Vec<Entry> = files
        .par_iter()
        .zip(pages.par_iter())
        .map(|(path, page)| {
            let input = path.display().to_string();
            let outcome = compute(path, planner);
            let k = done.fetch_add(1, std::sync::atomic::Ordering::SeqCst) + 1;
            let status = if outcome.is_ok() { "ok" } else { "error" };
            match &bar {
                Some(b) => b.inc(1),
                None => eprintln!("report: [{k}/{}] {input}: {status}", files.len()),
            }
            Entry {
                input,
                page: page.clone(),
                outcome,
            }
        })
        .collect();
    if let Some(b) = &bar {
        b.finish_and_clear();
    }

    // Pages first, the index last: an index never links to a missing page.
    for e in &entries {
        let body = html::page(e).map_err(|err| Failure::Runtime(err.into()))?;
        write_file(&out.join(&e.page), &body)?;
    }
    let rows = html::summary(&entries);
    write_file(&out.join("summary.csv"), &html::summary_csv(&rows))?;
    write_file(&out.join("summary.json"), &html::summary_json(&rows))?;
    write_file(&out.join("index.html"), &html::index(&rows))?;

    let failed = rows.iter().filter(|r| r.status == "error").count();
    eprintln!(
        "report: {} problems, {failed} failed; open {}",
        rows.len(),
        out.join("index.html").display()
    );
    if failed > 0 {
        return Err(Failure::Runtime(anyhow!(
            "{failed} of {} problems failed: see {}",
            rows.len(),
            out.join("summary.csv").display()
        )));
    }
    Ok(())
}

fn compute(path: &Path, planner: &PlannerFlags) -> Result<Box<ProblemReport>, String> {
    let file = path.display().to_string();
    let text =
        std::fs::read_to_string(path).map_err(|e| format!("{file}: cannot read the file: {e}"))?;
    let problem = Problem::from_toml_str(&text, &file).map_err(|e| e.to_string())?;
    let settings = planner.settings(&problem);
    Ok(Box::new(ProblemReport::compute(problem, text, &settings)))
}

/// Every input file, and every `*.toml` below every input folder, sorted
/// and without repeats. A missing input is bad usage.
fn discover(inputs: &[PathBuf]) -> Result<Vec<PathBuf>, Failure> {
    let mut found = BTreeSet::new();
    for input in inputs {
        if input.is_dir() {
            walk(input, &mut found).map_err(|e| {
                usage(anyhow!(
                    "input {}: cannot list the folder: {e}",
                    input.display()
                ))
            })?;
        } else if input.is_file() {
            found.insert(input.clone());
        } else {
            return Err(usage(anyhow!(
                "input {}: no such file or folder (expected problem files or folders of them)",
                input.display()
            )));
        }
    }
    if found.is_empty() {
        return Err(usage(anyhow!(
            "no *.toml problem files found in the inputs"
        )));
    }
    Ok(found.into_iter().collect())
}

fn walk(dir: &Path, found: &mut BTreeSet<PathBuf>) -> std::io::Result<()> {
    for entry in std::fs::read_dir(dir)? {
        let path = entry?.path();
        if path.is_dir() {
            walk(&path, found)?;
        } else if path.extension().is_some_and(|e| e == "toml") {
            found.insert(path);
        }
    }
    Ok(())
}

/// A page file name per input: its stem with anything but letters, digits,
/// `-` and `_` replaced, made unique in input order.
fn page_names(files: &[PathBuf]) -> Vec<String> {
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
                .collect();
            let stem = if stem.is_empty() || stem == "index" || stem == "summary" {
                format!("problem-{stem}")
            } else {
                stem
            };
            let mut name = format!("{stem}.html");
            let mut k = 2;
            while !used.insert(name.clone()) {
                name = format!("{stem}-{k}.html");
                k += 1;
            }
            name
        })
        .collect()
}
