//! Issue 7, §1, the second hostile sweep (2026-12-17, about 450 cases over
//! every command): each defect it found, with the behaviour it must have
//! now. Each test fails on 1b40271, the commit before the fixes.

use std::fs;
use std::io::{BufRead, BufReader};
use std::path::Path;
use std::process::{Command, Stdio};

use crate::common::{edited, landing, no_landing_double, stderr_with, stdout_ok};

const DOUBLE: &str = include_str!("../../problems/paper-double.toml");

/// The binary, for runs whose standard streams are not assert_cmd's pipes.
fn binary() -> Command {
    Command::new(assert_cmd::cargo::cargo_bin("landing"))
}

/// Output that cannot be written is an error (exit 1), not a panic (101).
#[test]
fn a_full_standard_output_is_an_error_not_a_panic() {
    for args in [
        &["plan", "paper-single", "--samples", "200"][..],
        &["window", "paper-single", "--omega-steps", "3"][..],
        &[
            "evaluate",
            "paper-double",
            "--theta0",
            "0",
            "--omega0",
            "10",
        ][..],
    ] {
        let full = fs::OpenOptions::new()
            .write(true)
            .open("/dev/full")
            .expect("/dev/full");
        let out = binary()
            .args(args)
            .stdout(full)
            .stderr(Stdio::piped())
            .output()
            .expect("run");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args:?}: {err}");
        assert!(
            err.contains("cannot write to standard output"),
            "{args:?}: {err}"
        );
    }
}

/// A reader that stops reading (`| head -1`) ends the output quietly.
#[test]
fn a_closed_pipe_ends_the_output_quietly() {
    let mut child = binary()
        .args([
            "window",
            "paper-double",
            "--omega-steps",
            "20000",
            "--format",
            "csv",
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn");
    let stdout = child.stdout.take().expect("stdout");
    let mut first = String::new();
    BufReader::new(stdout)
        .read_line(&mut first)
        .expect("one line");
    // The reader is dropped here: the rest of the output meets a closed pipe.
    let out = child.wait_with_output().expect("wait");
    assert!(first.starts_with("omega0_rad_s,"), "{first}");
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// A message that cannot be shown does not end the command in a panic.
#[test]
fn a_full_standard_error_does_not_panic() {
    let full = fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .expect("/dev/full");
    let status = binary()
        .args(["window", "no-such-problem-file.toml"])
        .stderr(full)
        .status()
        .expect("run");
    assert_eq!(status.code(), Some(2));
}

/// Control characters in a file name reach the terminal escaped.
#[test]
fn control_characters_in_names_are_escaped_on_standard_error() {
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("bad\u{1b}[1m\u{7}.toml");
    fs::write(&path, "x = 1\n").expect("write");
    let err = stderr_with(landing().arg("window").arg(&path), 2);
    assert!(!err.contains('\u{1b}') && !err.contains('\u{7}'), "{err:?}");
    assert!(err.contains("bad\\u{1b}[1m\\u{7}.toml"), "{err}");
}

/// `|H|` has a floor, 1 rad/s at the loosest inertia (docs/model.md §7):
/// below it the time in the window reads in centuries.
#[test]
fn an_angular_momentum_below_the_slowest_somersault_is_refused() {
    let dir = tempfile::tempdir().expect("tempdir");
    for (key, text) in [
        (
            "dismount.angular_momentum_kg_m2_s",
            DOUBLE.replace(
                "angular_momentum_kg_m2_s = 123.67",
                "angular_momentum_kg_m2_s = 1e-300",
            ),
        ),
        (
            "dismount.angular_momentum_range_kg_m2_s",
            DOUBLE.replace(
                "angular_momentum_kg_m2_s = 123.67",
                "angular_momentum_range_kg_m2_s = [1e-9, 265.2]",
            ),
        ),
    ] {
        let path = dir.path().join("slow.toml");
        fs::write(&path, text).expect("write");
        let err = stderr_with(landing().args(["plan", "--samples", "100"]).arg(&path), 2);
        // 13.05 = 1 rad/s × inertia_max of the paper's gymnast (Table 1).
        assert!(err.contains(key) && err.contains("[13.05, 265.2]"), "{err}");
    }
}

/// `compare` and `report` refuse to write over an input in their folder,
/// and over a folder standing where an output goes; before any work, so
/// nothing is written.
#[test]
fn folder_commands_never_write_over_an_input_or_a_folder() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("out");
    fs::create_dir(&out).expect("mkdir");
    for (command, name) in [("compare", "compare.json"), ("report", "index.html")] {
        let input = out.join(name);
        fs::write(&input, DOUBLE).expect("write");
        let err = stderr_with(
            landing()
                .args([command, "--samples", "100", "--out"])
                .arg(&out)
                .arg(&input),
            2,
        );
        assert!(err.contains("is the input file"), "{command}: {err}");
        assert_eq!(fs::read_to_string(&input).expect("read"), DOUBLE);
        fs::remove_file(&input).expect("rm");
    }
    let blocked = dir.path().join("blocked");
    fs::create_dir_all(blocked.join("compare.csv")).expect("mkdir");
    let err = stderr_with(
        landing()
            .args(["compare", "paper-single", "--samples", "100", "--out"])
            .arg(&blocked),
        2,
    );
    assert!(err.contains("compare.csv is a folder"), "{err}");
    assert_eq!(fs::read_dir(&blocked).expect("ls").count(), 1);
}

/// `reproduce` checks its folder before the work too: a folder where its
/// last file (`REPORT.md`) goes used to be found only after every figure
/// had been computed and the ten files before it written (exit 2 then, as
/// now, but with those files left behind).
#[test]
fn reproduce_refuses_a_folder_in_the_way_before_any_work() {
    let dir = tempfile::tempdir().expect("tempdir");
    fs::create_dir(dir.path().join("REPORT.md")).expect("mkdir");
    let err = stderr_with(landing().args(["reproduce", "--out"]).arg(dir.path()), 2);
    assert!(err.contains("REPORT.md is a folder"), "{err}");
    assert_eq!(fs::read_dir(dir.path()).expect("ls").count(), 1);
}

/// A hard link to the input is the input.
#[test]
fn out_as_a_hard_link_of_the_input_is_refused() {
    let dir = tempfile::tempdir().expect("tempdir");
    let input = dir.path().join("in.toml");
    let link = dir.path().join("link.toml");
    fs::write(&input, DOUBLE).expect("write");
    fs::hard_link(&input, &link).expect("ln");
    let err = stderr_with(
        landing()
            .args(["window", "--omega-steps", "3"])
            .arg(&link)
            .arg("--out")
            .arg(&input),
        2,
    );
    assert!(err.contains("is the input file"), "{err}");
    assert_eq!(fs::read_to_string(&input).expect("read"), DOUBLE);
}

/// `plan --svg`: its messages name `--svg`, it may not be `--out`'s file,
/// and a plan with no target draws a picture that says so (exit 0: no
/// target is a result).
#[test]
fn plan_svg_is_its_own_file_and_no_target_is_drawn_as_such() {
    let dir = tempfile::tempdir().expect("tempdir");
    let err = stderr_with(
        landing()
            .args(["plan", "paper-single", "--samples", "100", "--svg"])
            .arg(dir.path()),
        2,
    );
    assert!(
        err.contains("flag --svg") && err.contains("is a folder"),
        "{err}"
    );
    let same = dir.path().join("p.json");
    let err = stderr_with(
        landing()
            .args(["plan", "paper-single", "--samples", "100", "--out"])
            .arg(&same)
            .arg("--svg")
            .arg(&same),
        2,
    );
    assert!(err.contains("expected two different files"), "{err}");
    assert!(!same.exists());
    // The no-landing problem of `plan_without_a_landing_says_no_target_and_exits_0`.
    let problem = dir.path().join("backward.toml");
    fs::write(&problem, no_landing_double()).expect("write");
    let svg = dir.path().join("posture.svg");
    let out = stdout_ok(
        landing()
            .args(["plan", "--samples", "200"])
            .arg(&problem)
            .arg("--svg")
            .arg(&svg),
    );
    assert!(String::from_utf8_lossy(&out).contains("no target"));
    let drawn = fs::read_to_string(&svg).expect("svg written");
    assert!(
        drawn.starts_with("<svg") && drawn.contains("no target"),
        "{drawn}"
    );
}

/// A window that is empty has width 0, not −0.
#[test]
fn an_empty_window_has_width_zero_not_minus_zero() {
    let dir = tempfile::tempdir().expect("tempdir");
    let problem = dir.path().join("backward.toml");
    fs::write(&problem, no_landing_double()).expect("write");
    let out = stdout_ok(
        landing()
            .args(["window", "--omega-steps", "5", "--format", "json"])
            .arg(&problem),
    );
    let text = String::from_utf8_lossy(&out);
    assert!(text.contains("\"width_rad\": 0.0"), "{text}");
    // A −0 alone (`-0.0,`), not a value such as −0.05.
    assert!(
        !text.contains(": -0.0,") && !text.contains(": -0.0\n"),
        "{text}"
    );
}

/// Numbers in a Yeadon measurement file's messages are in short form.
#[test]
fn yeadon_messages_print_numbers_short() {
    let dir = tempfile::tempdir().expect("tempdir");
    let bodies = Path::new(env!("CARGO_MANIFEST_DIR")).join("problems/bodies");
    let problem = fs::read_to_string(bodies.join("yeadon-gymnast-f160.toml")).expect("read");
    let measured = fs::read_to_string(bodies.join("gymnast-f160.txt")).expect("read");
    fs::write(dir.path().join("yeadon-gymnast-f160.toml"), problem).expect("write");
    fs::write(
        dir.path().join("gymnast-f160.txt"),
        edited(&measured, &[("Ls1L: 12.0", "Ls1L: 1e308")]),
    )
    .expect("write");
    let err = stderr_with(
        landing()
            .arg("body")
            .arg(dir.path().join("yeadon-gymnast-f160.toml")),
        2,
    );
    assert!(err.contains("Ls1L"), "{err}");
    assert!(!err.contains("0000000000"), "{err}");
}

/// `somersaults = 1.0` is refused for being a float, and the message says so.
#[test]
fn a_float_count_of_somersaults_is_named_as_such() {
    let dir = tempfile::tempdir().expect("tempdir");
    let flights = Path::new(env!("CARGO_MANIFEST_DIR")).join("problems/flight");
    let text = fs::read_to_string(flights.join("beam-back-tuck.toml")).expect("read");
    let path = dir.path().join("float.toml");
    fs::write(
        &path,
        edited(&text, &[("somersaults = 1\n", "somersaults = 1.0\n")]),
    )
    .expect("write");
    let err = stderr_with(landing().arg("flight").arg(&path), 2);
    assert!(
        err.contains("takeoff.somersaults") && err.contains("written as an integer (1, not 1.0)"),
        "{err}"
    );
}

/// Long file names: a report page's name is cut so that it (and its
/// temporary twin) can be written, and a file `--out` whose temporary twin
/// would not fit is refused before any work.
#[test]
fn long_file_names_are_cut_or_refused_up_front() {
    let dir = tempfile::tempdir().expect("tempdir");
    let inputs = dir.path().join("in");
    fs::create_dir(&inputs).expect("mkdir");
    // 250 + ".toml": a legal name, near the 255-byte limit.
    let long = "b".repeat(250);
    fs::write(inputs.join(format!("{long}.toml")), DOUBLE).expect("write");
    let out = dir.path().join("out");
    landing()
        .args(["report", "--samples", "200", "--out"])
        .arg(&out)
        .arg(&inputs)
        .assert()
        .code(0);
    let page = format!("{}.html", "b".repeat(100));
    assert!(out.join(&page).is_file(), "no {page}");
    assert!(out.join("index.html").is_file());

    let file = dir.path().join(format!("{}.csv", "a".repeat(245)));
    let err = stderr_with(
        landing()
            .args(["window", "paper-single", "--omega-steps", "3", "--out"])
            .arg(&file),
        2,
    );
    assert!(err.contains("at most 242 bytes"), "{err}");
    assert!(!file.exists());
}

/// A second review's holes: every command counts a Yeadon body's
/// measurement file as an input; two spellings of one new file clash; a
/// failed `--svg` write names `--svg`; an input named as `--out`'s
/// temporary twin is refused; an inertia range no angular momentum fits is
/// named at its inertia; `plan --svg -` still prints the picture.
#[test]
fn inputs_and_file_flags_after_review() {
    let dir = tempfile::tempdir().expect("tempdir");
    let bodies = Path::new(env!("CARGO_MANIFEST_DIR")).join("problems/bodies");
    let problem = dir.path().join("yeadon-gymnast-f160.toml");
    let measured = dir.path().join("gymnast-f160.txt");
    fs::copy(bodies.join("yeadon-gymnast-f160.toml"), &problem).expect("copy");
    fs::copy(bodies.join("gymnast-f160.txt"), &measured).expect("copy");
    let before = fs::read_to_string(&measured).expect("read");
    let err = stderr_with(
        landing()
            .args(["window", "--omega-steps", "3"])
            .arg(&problem)
            .arg("--out")
            .arg(&measured),
        2,
    );
    assert!(err.contains("is the input file"), "{err}");
    assert_eq!(fs::read_to_string(&measured).expect("read"), before);

    let err = stderr_with(
        landing()
            .current_dir(dir.path())
            .args(["plan", "paper-single", "--samples", "100"])
            .args(["--out", "p.json", "--svg", "./p.json"]),
        2,
    );
    assert!(err.contains("expected two different files"), "{err}");

    let err = stderr_with(
        landing()
            .args(["plan", "paper-single", "--samples", "100"])
            .args(["--svg", "/proc/landing-test.svg"]),
        2,
    );
    assert!(
        err.contains("flag --svg") && !err.contains("flag --out"),
        "{err}"
    );

    let twin = dir.path().join(".x.csv.landing-tmp");
    fs::write(&twin, DOUBLE).expect("write");
    let err = stderr_with(
        landing()
            .args(["window", "--omega-steps", "3"])
            .arg(&twin)
            .arg("--out")
            .arg(dir.path().join("x.csv")),
        2,
    );
    assert!(err.contains("temporary file"), "{err}");
    assert_eq!(fs::read_to_string(&twin).expect("read"), DOUBLE);

    let wide = dir.path().join("wide.toml");
    fs::write(
        &wide,
        // 13.05 > 40 × 0.3 (k = 0.064 m: an allowed inertia alone).
        DOUBLE.replace("inertia_min_kg_m2 = 6.63", "inertia_min_kg_m2 = 0.3"),
    )
    .expect("write");
    let err = stderr_with(landing().arg("window").arg(&wide), 2);
    assert!(
        err.contains("gymnast.inertia_max_kg_m2") && err.contains("at most 40 ×"),
        "{err}"
    );

    let table = dir.path().join("plan.txt");
    let out = stdout_ok(
        landing()
            .args([
                "plan",
                "paper-single",
                "--samples",
                "100",
                "--svg",
                "-",
                "--out",
            ])
            .arg(&table),
    );
    let out = String::from_utf8_lossy(&out);
    assert!(
        out.starts_with("<svg") && out.trim_end().ends_with("</svg>"),
        "{out}"
    );
    let alone = stdout_ok(landing().args(["plan", "paper-single", "--samples", "100"]));
    assert_eq!(fs::read(&table).expect("read"), alone);
}

/// The sweep of 2026-12-18: `--svg -` beside a table or JSON on standard
/// output printed the picture and then the text, a stream neither an SVG
/// reader nor a JSON parser takes. `body --svg -` is refused as `flight`'s
/// is, and `plan --svg -` unless `--out` takes the plan to a file (exit 2,
/// nothing printed).
#[test]
fn a_picture_and_a_table_never_share_standard_output() {
    for args in [
        &["body", "--svg", "-", "--format", "json"][..],
        &["body", "--svg", "-"][..],
        &["plan", "paper-single", "--samples", "100", "--svg", "-"][..],
    ] {
        let run = landing().args(args).assert().code(2).stdout("");
        let err = String::from_utf8_lossy(&run.get_output().stderr).into_owned();
        assert!(
            err.contains("flag --svg = -: ") && err.contains("standard output carries"),
            "{args:?}: {err}"
        );
    }
}

/// An output's extension picks its format in any case (`X.JSON` was
/// written as CSV by `plan` and `window`), and a folder's `P.TOML` is a
/// problem file to `report` (it was skipped, leaving "no *.toml found").
#[test]
fn extensions_are_read_in_any_case() {
    let dir = tempfile::tempdir().expect("tempdir");
    for (command, file) in [("plan", "P.JSON"), ("window", "W.Json")] {
        let out = dir.path().join(file);
        let mut cmd = landing();
        cmd.arg(command).arg("paper-single");
        if command == "plan" {
            cmd.args(["--samples", "100"]);
        }
        stdout_ok(cmd.arg("--out").arg(&out));
        let text = fs::read_to_string(&out).expect("read");
        assert!(
            serde_json::from_str::<serde_json::Value>(&text).is_ok(),
            "{command} --out {file} is not JSON: {}",
            &text[..text.len().min(80)]
        );
    }
    let problems = dir.path().join("problems");
    fs::create_dir(&problems).expect("mkdir");
    fs::write(problems.join("P.TOML"), DOUBLE).expect("write");
    let report = dir.path().join("report");
    stdout_ok(
        landing()
            .args(["report", "--samples", "100", "--out"])
            .arg(&report)
            .arg(&problems),
    );
    let summary = fs::read_to_string(report.join("summary.csv")).expect("summary");
    assert_eq!(summary.lines().count(), 2, "{summary}");
}

/// A comparison written into a folder an earlier comparison used shows
/// only its own figures: the flight strips of a comparison with a flight
/// (`compare-flights.svg`) used to stay beside the next comparison's, which
/// has none.
#[test]
fn compare_removes_an_earlier_runs_figure_it_has_nothing_for() {
    let dir = tempfile::tempdir().expect("tempdir");
    let flights = dir.path().join("compare-flights.svg");
    let technique = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("problems/techniques/floor-double-back-tuck.toml");
    stdout_ok(
        landing()
            .args(["compare", "--samples", "100", "--out"])
            .arg(dir.path())
            .arg(&technique),
    );
    assert!(flights.is_file(), "a flight comparison draws its strips");
    stdout_ok(
        landing()
            .args(["compare", "paper-single", "--samples", "100", "--out"])
            .arg(dir.path()),
    );
    assert!(
        !flights.exists(),
        "the earlier run's flight strips are gone"
    );
    assert!(dir.path().join("compare-bands.svg").is_file());
}

/// `flight --open-s` takes what a problem file's `technique.open_s` may
/// say, [0, 5] s (it took up to 10 s, accepting openings the file refuses).
#[test]
fn the_opening_flag_and_key_allow_the_same_times() {
    let problem =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("problems/flight/floor-front-tuck.toml");
    let err = stderr_with(
        landing()
            .arg("flight")
            .arg(&problem)
            .args(["--open-s", "7"]),
        2,
    );
    assert!(
        err.contains("flag --open-s = 7") && err.contains(", 5] s"),
        "{err}"
    );
    stdout_ok(
        landing()
            .arg("flight")
            .arg(&problem)
            .args(["--open-s", "0.6"]),
    );
}

/// The flight planner searched openings up to 10 s while the flight's own
/// check stops at 5 s (`technique.open_s`'s range): on a slow flight (g = 1
/// m/s², 6 s in the air) its search range passed 5 s, every opening window
/// came back empty, and `plan` reported "no target" where `flight` finds
/// the window 3.1877–3.2239 s. Now the plan's target lies in `flight`'s
/// window. (Found by the review of 2026-12-18.)
#[test]
fn a_slow_flight_is_planned_inside_its_opening_window() {
    let text = edited(
        include_str!("../../problems/flight/floor-double-back-tuck.toml"),
        &[
            ("gravity_m_s2 = 9.81", "gravity_m_s2 = 1.0"),
            ("vy_m_s = 4.6", "vy_m_s = 3.0"),
            (
                "angular_momentum_kg_m2_s = 73.3",
                "angular_momentum_kg_m2_s = 14.0",
            ),
            ("trunk_angle_rad = 0.345", "trunk_angle_rad = -1.0"),
            ("open_s = [0.57, 0.67]", "open_s = [3.1, 3.3]"),
        ],
    );
    let dir = tempfile::tempdir().expect("tempdir");
    let file = dir.path().join("slow.toml");
    fs::write(&file, text).expect("write");
    let json = |out: Vec<u8>| -> serde_json::Value { serde_json::from_slice(&out).expect("json") };
    let flown = json(stdout_ok(
        landing()
            .arg("flight")
            .arg(&file)
            .args(["--format", "json"]),
    ));
    let window = &flown["opening_window"][0];
    let (lo, hi) = (
        window["open_min_s"].as_f64().expect("lo"),
        window["open_max_s"].as_f64().expect("hi"),
    );
    assert!(lo > 3.1 && hi < 3.3, "{window}");
    let plan = json(stdout_ok(landing().arg("plan").arg(&file).args([
        "--samples",
        "200",
        "--format",
        "json",
    ])));
    let open = plan["targets"][0]["open_s"].as_f64().expect("a target");
    assert!(lo <= open && open <= hi, "target {open} outside {lo}..{hi}");
}

/// A hostile sweep's find (2026-12-18): `report` did not count a Yeadon
/// body's measurement file as an input, so one kept in the output folder
/// under a name the report writes (`summary.csv`, the problem's own page)
/// was overwritten, and one under a temporary file's name was swept away.
/// Each is now refused before any work (exit 2, as `compare` does), the
/// measurement file unchanged and nothing else written.
#[test]
fn report_does_not_replace_or_sweep_a_measurement_file_in_its_folder() {
    let bodies = Path::new(env!("CARGO_MANIFEST_DIR")).join("problems/bodies");
    let problem_text = fs::read_to_string(bodies.join("yeadon-gymnast-f160.toml")).expect("read");
    let measured_text = fs::read_to_string(bodies.join("gymnast-f160.txt")).expect("read");
    for (name, refusal) in [
        ("summary.csv", "summary.csv is the input file"),
        ("yb.html", "yb.html is the input file"),
        (".m.landing-tmp", "whose name is a temporary file's"),
    ] {
        let dir = tempfile::tempdir().expect("tempdir");
        let problem = dir.path().join("yb.toml");
        let text = edited(
            &problem_text,
            &[(
                "measurements = \"gymnast-f160.txt\"",
                &format!("measurements = \"{name}\""),
            )],
        );
        fs::write(&problem, text).expect("write");
        let measured = dir.path().join(name);
        fs::write(&measured, &measured_text).expect("write");
        let err = stderr_with(
            landing()
                .args(["report", "--samples", "100"])
                .arg(&problem)
                .arg("--out")
                .arg(dir.path()),
            2,
        );
        assert!(err.contains(refusal), "{name}: {err}");
        assert_eq!(
            fs::read_to_string(&measured).expect("read"),
            measured_text,
            "{name}"
        );
        assert_eq!(fs::read_dir(dir.path()).expect("ls").count(), 2, "{name}");
    }
}

/// Messages from the sweep of 2026-12-18: a forward somersault's `--omega0`
/// range was labelled `[H/Imax, H/Imin]`, the wrong way round for `H < 0`;
/// a mixed plan CSV asked for by `--out X.csv` blamed `--format`, which was
/// not given; one problem was "1 problems".
#[test]
fn messages_name_what_was_given() {
    let dir = tempfile::tempdir().expect("tempdir");
    let forward = dir.path().join("forward.toml");
    fs::write(
        &forward,
        edited(
            DOUBLE,
            &[(
                "angular_momentum_kg_m2_s = 123.67",
                "angular_momentum_kg_m2_s = -123.67",
            )],
        ),
    )
    .expect("write");
    let err = stderr_with(
        landing()
            .arg("evaluate")
            .arg(&forward)
            .args(["--theta0", "0", "--omega0", "-1"]),
        2,
    );
    assert!(
        err.contains("expected a value in [H/Imin, H/Imax] = [-"),
        "{err}"
    );
    let err = stderr_with(
        landing().args(["evaluate", "paper-double", "--theta0", "0", "--omega0", "1"]),
        2,
    );
    assert!(
        err.contains("expected a value in [H/Imax, H/Imin] = [9."),
        "{err}"
    );

    let csv = dir.path().join("mixed.csv");
    let err = stderr_with(
        landing()
            .args([
                "plan",
                "paper-single",
                "problems/flight/beam-back-tuck.toml",
            ])
            .args(["--samples", "100", "--out"])
            .arg(&csv),
        2,
    );
    assert!(
        err.contains("flag --out = ") && err.contains("(written as CSV)"),
        "{err}"
    );
    assert!(!err.contains("--format"), "{err}");
    assert!(!csv.exists());

    let out = dir.path().join("report");
    let done = landing()
        .args([
            "report",
            "problems/paper-single.toml",
            "--samples",
            "100",
            "--out",
        ])
        .arg(&out)
        .assert()
        .success();
    let said = String::from_utf8_lossy(&done.get_output().stderr).into_owned();
    assert!(said.contains("report: 1 problem, 0 failed"), "{said}");
    let index = fs::read_to_string(out.join("index.html")).expect("index");
    assert!(index.contains("<p>1 problem, 0 failed."), "{index}");
}

/// The review of 2026-12-18: a file flag that refuses `-` (`body --svg`,
/// `flight --csv`, `flight --svg`) no longer offers it in its refusals; one
/// that takes it (`window --out`) still does.
#[test]
fn a_flag_that_refuses_dash_does_not_offer_it() {
    let dir = tempfile::tempdir().expect("tempdir");
    let folder = dir.path();
    for (args, flag) in [
        (&["body", "--svg"][..], "--svg"),
        (
            &["flight", "problems/flight/beam-back-tuck.toml", "--csv"][..],
            "--csv",
        ),
        (
            &["flight", "problems/flight/beam-back-tuck.toml", "--svg"][..],
            "--svg",
        ),
    ] {
        let err = stderr_with(landing().args(args).arg(folder), 2);
        assert!(
            err.contains(&format!("flag {flag} = "))
                && err.contains("is a folder; expected a regular file"),
            "{args:?}: {err}"
        );
        assert!(!err.contains("or - for standard output"), "{args:?}: {err}");
    }
    let err = stderr_with(
        landing()
            .args(["window", "paper-single", "--omega-steps", "3", "--out"])
            .arg(folder),
        2,
    );
    assert!(
        err.contains("expected a regular file (or - for standard output)"),
        "{err}"
    );
}

/// A Yeadon problem in a temporary folder whose measurement file is
/// `measured` (the committed gymnast-f160 file edited), for `landing body`.
fn yeadon_with(measured: impl FnOnce(&str) -> String) -> (tempfile::TempDir, std::path::PathBuf) {
    let dir = tempfile::tempdir().expect("tempdir");
    let bodies = Path::new(env!("CARGO_MANIFEST_DIR")).join("problems/bodies");
    let problem = fs::read_to_string(bodies.join("yeadon-gymnast-f160.toml")).expect("read");
    let text = fs::read_to_string(bodies.join("gymnast-f160.txt")).expect("read");
    let path = dir.path().join("yeadon-gymnast-f160.toml");
    fs::write(&path, problem).expect("write");
    fs::write(dir.path().join("gymnast-f160.txt"), measured(&text)).expect("write");
    (dir, path)
}

/// Issue 7 §1 (9), the sweep's leftovers of 2026-12-18: a huge measurement
/// is refused at its own key (it made `Ls1L` 1e298 m and blamed `Ls2L` for
/// not lying beyond it), and a conversion factor of 1e-300 is refused at
/// its key (it made a body of "NaN kg").
#[test]
fn yeadon_values_out_of_any_body_are_refused_at_their_key() {
    let (_dir, path) = yeadon_with(|t| edited(t, &[("Ls1L: 12.0", "Ls1L: 1e300")]));
    let err = stderr_with(landing().arg("body").arg(&path), 2);
    assert!(
        err.contains("`Ls1L` = 1e300: expected a length of at most 3 m") && !err.contains("Ls2L"),
        "{err}"
    );
    let (_dir, path) = yeadon_with(|t| {
        edited(
            t,
            &[(
                "measurementconversionfactor: 0.01",
                "measurementconversionfactor: 1e-300",
            )],
        )
    });
    let err = stderr_with(landing().arg("body").arg(&path), 2);
    assert!(
        err.contains("`measurementconversionfactor` = 1e-300: expected metres per unit of the file, in [0.0001, 1]")
            && !err.contains("NaN"),
        "{err}"
    );
}

/// A measurement file that is a folder or a FIFO is refused as a
/// measurement file, not as a "problem file (TOML)".
#[test]
fn a_measurement_path_that_is_not_a_file_is_called_a_measurement_file() {
    let (dir, path) = yeadon_with(|t| t.to_string());
    let measured = dir.path().join("gymnast-f160.txt");
    fs::remove_file(&measured).expect("remove");
    fs::create_dir(&measured).expect("mkdir");
    let err = stderr_with(landing().arg("body").arg(&path), 2);
    assert!(
        err.contains("not a regular file but a directory: expected a Yeadon measurement file")
            && !err.contains("problem file (TOML)"),
        "{err}"
    );
}

/// TOML syntax errors quote their line, which names the key the parser's
/// message does not: a table given twice, an integer too large for TOML.
#[test]
fn toml_syntax_errors_quote_the_line() {
    let dir = tempfile::tempdir().expect("tempdir");
    let twice = dir.path().join("twice.toml");
    fs::write(&twice, format!("{DOUBLE}\n[dismount]\nvx0_m_s = 1\n")).expect("write");
    let err = stderr_with(
        landing()
            .arg("evaluate")
            .arg(&twice)
            .args(["--theta0", "0", "--omega0", "10"]),
        2,
    );
    assert!(
        err.contains("duplicate key") && err.contains(": `[dismount]`)"),
        "{err}"
    );
    let flights = Path::new(env!("CARGO_MANIFEST_DIR")).join("problems/flight");
    let text = fs::read_to_string(flights.join("floor-double-back-tuck.toml")).expect("read");
    let huge = dir.path().join("huge.toml");
    fs::write(
        &huge,
        edited(
            &text,
            &[("somersaults = 2", "somersaults = 99999999999999999999")],
        ),
    )
    .expect("write");
    let err = stderr_with(landing().arg("flight").arg(&huge), 2);
    assert!(
        err.contains("`somersaults = 99999999999999999999`"),
        "{err}"
    );
    // A line longer than the quote is quoted around the column: the `@` the
    // parser stops at, 6 000 characters in, is shown.
    let long = dir.path().join("long.toml");
    let ones = vec!["1"; 2000].join(", ");
    fs::write(
        &long,
        edited(
            DOUBLE,
            &[("vx0_m_s = 2.44", &format!("vx0_m_s = [{ones}, @]"))],
        ),
    )
    .expect("write");
    let err = stderr_with(
        landing()
            .arg("evaluate")
            .arg(&long)
            .args(["--theta0", "0", "--omega0", "10"]),
        2,
    );
    assert!(err.contains(": `…, 1, 1,") && err.contains(", @]"), "{err}");
}

/// A number flag that reads as ±∞ or NaN is refused as typed: `--open-s
/// 1e400` was echoed as `inf`.
#[test]
fn a_number_flag_that_is_not_finite_is_refused_as_typed() {
    for (args, flag, typed) in [
        (&["flight", "--open-s", "1e400"][..], "--open-s", "1e400"),
        (
            &["evaluate", "--theta0", "1e400", "--omega0", "10"][..],
            "--theta0",
            "1e400",
        ),
        (
            &["evaluate", "--theta0", "0", "--omega0", "nan"][..],
            "--omega0",
            "nan",
        ),
        (&["window", "--omega0", "-inf"][..], "--omega0", "-inf"),
    ] {
        let err = stderr_with(landing().args(args), 2);
        assert!(
            err.contains(&format!("for '{flag} "))
                && err.contains(&format!("expected a finite number, found `{typed}`"))
                && !err.contains("= inf"),
            "{args:?}: {err}"
        );
    }
}

/// A report input that is not UTF-8 says where (its error row gave no byte
/// offset, though `plan` did).
#[test]
fn report_names_the_offset_of_invalid_utf8() {
    let dir = tempfile::tempdir().expect("tempdir");
    let input = dir.path().join("in");
    fs::create_dir(&input).expect("mkdir");
    fs::write(input.join("x.toml"), b"name = \"\xff\"\n").expect("write");
    let out = dir.path().join("out");
    landing()
        .arg("report")
        .arg(&input)
        .arg("--out")
        .arg(&out)
        .args(["--samples", "100"])
        .assert()
        .code(1);
    let summary = fs::read_to_string(out.join("summary.csv")).expect("summary");
    assert!(
        summary.contains("not UTF-8 text (invalid byte at offset 8)"),
        "{summary}"
    );
}
