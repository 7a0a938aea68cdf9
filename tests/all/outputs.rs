//! Issue 23, item 2: a command that exits 2 writes no output file. Every
//! output path and its temporary twin (`.NAME.landing-tmp`) is checked
//! before any work, and a command with two output files writes both or
//! neither.

use std::fs;
use std::path::Path;

use crate::common::{landing, stderr_with};

const FLIGHT: &str = "floor-double-back-tuck";

/// The names in `dir`, sorted (hidden ones too).
fn listing(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = fs::read_dir(dir)
        .expect("list")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

/// `flight --csv o/t.csv --svg o/s.svg` with `o/.s.svg.landing-tmp` a
/// folder: exit 2 naming the folder, and no `t.csv` (it was written before
/// the SVG failed).
#[test]
fn flight_writes_no_csv_when_the_svg_twin_is_a_folder() {
    let dir = tempfile::tempdir().expect("tempdir");
    let o = dir.path();
    fs::create_dir(o.join(".s.svg.landing-tmp")).expect("mkdir");
    let err = stderr_with(
        landing()
            .args(["flight", FLIGHT, "--csv"])
            .arg(o.join("t.csv"))
            .arg("--svg")
            .arg(o.join("s.svg")),
        2,
    );
    assert!(err.contains("flag --svg"), "{err}");
    assert!(err.contains(".s.svg.landing-tmp is a folder"), "{err}");
    assert_eq!(listing(o), [".s.svg.landing-tmp"]);
}

/// `--svg o/new/` (a name ending in /) is refused before any work: no
/// `t.csv`; the same for `body --svg` and `plan --out`.
#[test]
fn a_file_flag_ending_in_a_slash_is_refused_before_any_work() {
    let dir = tempfile::tempdir().expect("tempdir");
    let o = dir.path();
    let new = format!("{}/new/", o.display());
    let err = stderr_with(
        landing()
            .args(["flight", FLIGHT, "--csv"])
            .arg(o.join("t.csv"))
            .args(["--svg", &new]),
        2,
    );
    assert!(
        err.contains("flag --svg") && err.contains("names a folder"),
        "{err}"
    );
    let err = stderr_with(landing().args(["body", "--svg", &new]), 2);
    assert!(
        err.contains("flag --svg") && err.contains("names a folder"),
        "{err}"
    );
    let err = stderr_with(
        landing().args(["plan", FLIGHT, "--samples", "100", "--out", &new]),
        2,
    );
    assert!(
        err.contains("flag --out") && err.contains("names a folder"),
        "{err}"
    );
    assert!(listing(o).is_empty(), "{:?}", listing(o));
}

/// `plan --out o/a.json --svg o/s.svg` with `o/.a.json.landing-tmp` a
/// folder: exit 2, and no `s.svg`.
#[test]
fn plan_writes_no_svg_when_the_out_twin_is_a_folder() {
    let dir = tempfile::tempdir().expect("tempdir");
    let o = dir.path();
    fs::create_dir(o.join(".a.json.landing-tmp")).expect("mkdir");
    let err = stderr_with(
        landing()
            .args(["plan", "paper-double", "--samples", "100", "--out"])
            .arg(o.join("a.json"))
            .arg("--svg")
            .arg(o.join("s.svg")),
        2,
    );
    assert!(err.contains("flag --out"), "{err}");
    assert!(err.contains(".a.json.landing-tmp is a folder"), "{err}");
    assert_eq!(listing(o), [".a.json.landing-tmp"]);
}

/// A folder command (report, compare, reproduce) whose output file's twin is
/// a folder is refused before any work: nothing written into the folder.
#[test]
fn folder_commands_refuse_a_twin_that_is_a_folder() {
    let dir = tempfile::tempdir().expect("tempdir");
    let problem = dir.path().join("p.toml");
    fs::write(&problem, include_str!("../../problems/paper-double.toml")).expect("write");
    let cases: [(&str, Vec<&str>); 3] = [
        ("index.html", vec!["report", "--samples", "100"]),
        ("compare.csv", vec!["compare", "--samples", "100"]),
        ("REPORT.md", vec!["reproduce"]),
    ];
    for (name, args) in cases {
        let out = dir.path().join(format!("out-{}", args[0]));
        let twin = format!(".{name}.landing-tmp");
        fs::create_dir_all(out.join(&twin)).expect("mkdir");
        let mut cmd = landing();
        cmd.args(&args);
        if args[0] != "reproduce" {
            cmd.arg(&problem);
        }
        let err = stderr_with(cmd.arg("--out").arg(&out), 2);
        assert!(err.contains(&format!("{twin} is a folder")), "{err}");
        assert_eq!(listing(&out), [twin], "{}", args[0]);
    }
}
