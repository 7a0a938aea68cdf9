"""Every function of the package gives what the CLI gives on the same inputs.

Both are the same library; the package builds its dicts from the same serde
serialisation (evaluate, plan, compare, report) or the same rows (windows),
so agreement is exact: `==` on floats is the claim, not a tolerance.
Floats reach the CLI as `repr(x)`, which reads back to the same double.
"""

import csv
import io
import math
import os
import shutil

import numpy as np
import pandas
import pytest

import landing
from conftest import PAPER, PROBLEMS


def omega0_grid(problem):
    lo, hi = problem.omega0_range
    return [lo, lo + 0.37 * (hi - lo), hi]


# Leans across the band, outside it on both sides, and far outside (a
# fall with theta_f = null).
THETA0 = [-1.0, -0.3, -0.12, -0.09, -0.05, 0.0, 0.5]


@pytest.mark.parametrize("name", PAPER)
@pytest.mark.parametrize("rule", ["capture", "paper"])
def test_evaluate_equals_cli_json(cli, name, rule):
    p = landing.Problem.builtin(name)
    seen_null = False
    for omega0 in omega0_grid(p):
        for theta0 in THETA0:
            want = cli.json("evaluate", name, "--theta0", repr(theta0),
                            "--omega0", repr(omega0), "--rule", rule)
            got = p.evaluate(theta0, omega0, rule=rule)
            assert got == want, (theta0, omega0)
            seen_null |= got["theta_f_rad"] is None
    # The grid reaches a state where the body never comes to rest.
    assert seen_null


def test_evaluate_default_rule_is_the_problems(cli):
    p = landing.Problem.builtin("paper-double")
    want = cli.json("evaluate", "paper-double", "--theta0", "-0.09", "--omega0", "10")
    assert p.evaluate(-0.09, 10.0) == want
    assert want["rule"] == "capture"


def cli_window_columns(text):
    """The CLI's window CSV as the package's typed columns."""
    rows = list(csv.DictReader(io.StringIO(text)))
    cols = {}
    for key in rows[0]:
        values = [r[key] for r in rows]
        if key == "interval":
            cols[key] = [int(v) if v else -1 for v in values]
        elif key == "cut":
            cols[key] = values
        else:
            cols[key] = [float(v) if v else math.nan for v in values]
    return list(csv.reader(io.StringIO(text)))[0], cols


def assert_columns_equal(got, want):
    for key, values in want.items():
        g = got[key].tolist()
        assert len(g) == len(values), key
        for a, b in zip(g, values):
            assert a == b or (isinstance(a, float) and math.isnan(a) and math.isnan(b)), key


@pytest.mark.parametrize("name", PAPER)
@pytest.mark.parametrize(
    "args, kwargs",
    [
        ([], {}),
        (["--rule", "paper"], {"rule": "paper"}),
        (["--omega-steps", "7"], {"steps": 7}),
    ],
)
def test_windows_equal_cli_csv(cli, name, args, kwargs):
    p = landing.Problem.builtin(name)
    header, want = cli_window_columns(cli.run("window", name, "--format", "csv", *args).stdout)
    got = p.windows(**kwargs)
    assert list(got) == header
    assert_columns_equal(got, want)
    # `pandas.DataFrame(problem.windows())` is the table, columns in order.
    assert list(pandas.DataFrame(got).columns) == header


def test_windows_at_one_omega0_and_with_no_window(cli, tmp_path):
    p = landing.Problem.builtin("paper-single")
    omega0 = omega0_grid(p)[1]
    _, want = cli_window_columns(
        cli.run("window", "paper-single", "--omega0", repr(omega0), "--format", "csv").stdout)
    assert_columns_equal(p.windows(omega0=omega0), want)
    # Travelling backward at 10 m/s and falling slowly leaves no
    # balanceable lean at the fast end of the range (the constructed case of
    # tests/all/cli.rs, no_window_is_a_row_not_an_error, inside the
    # dismount limits |vx0| <= 10 m/s).
    text = (PROBLEMS / "paper-double.toml").read_text()
    assert "vx0_m_s = 2.44" in text
    path = tmp_path / "backward.toml"
    assert "vy0_m_s = -6.51" in text
    path.write_text(text.replace("vx0_m_s = 2.44", "vx0_m_s = -10.0")
                    .replace("vy0_m_s = -6.51", "vy0_m_s = -1.0"))
    _, want = cli_window_columns(cli.run("window", path, "--omega-steps", "5", "--format", "csv").stdout)
    got = landing.Problem.from_file(path).windows(steps=5)
    assert_columns_equal(got, want)
    assert (got["interval"] == -1).any(), "expected an ω0 with no window"


@pytest.mark.parametrize("name", PAPER)
def test_plan_equals_cli_json(cli, name):
    p = landing.Problem.builtin(name)
    want = cli.json("plan", name, "--format", "json", "--samples", "20000", "--seed", "7")
    assert p.plan(samples=20000, seed=7) == want


def test_plan_other_objective_and_rule_equal_cli_json(cli):
    p = landing.Problem.builtin("paper-double")
    want = cli.json("plan", "paper-double", "--format", "json", "--samples", "5000",
                    "--seed", "3", "--objective", "margin", "--rule", "paper")
    assert p.plan(samples=5000, seed=3, objective="margin", rule="paper") == want


def test_plan_with_no_target_equals_cli_json(cli, tmp_path):
    # Travelling backward at 5 m/s, falling slowly and spinning fast (H =
    # 260): no balanceable landing at all (tests/all/plan.rs,
    # no_balanceable_landing_gives_no_target, inside the dismount limits),
    # so no targets and baseline None (JSON null).
    text = (PROBLEMS / "paper-double.toml").read_text()
    path = tmp_path / "backward.toml"
    assert "angular_momentum_kg_m2_s = 123.67" in text
    path.write_text(text.replace("vx0_m_s = 2.44", "vx0_m_s = -5.0")
                    .replace("vy0_m_s = -6.51", "vy0_m_s = -1.0")
                    .replace("angular_momentum_kg_m2_s = 123.67", "angular_momentum_kg_m2_s = 260.0"))
    want = cli.json("plan", path, "--format", "json", "--samples", "1000")
    got = landing.Problem.from_file(path).plan(samples=1000)
    assert got == want
    assert got["targets"] == [] and got["baseline"] is None


def test_plan_defaults_are_the_clis(cli):
    want = cli.json("plan", "paper-double", "--format", "json")
    got = landing.Problem.builtin("paper-double").plan()
    assert got == want
    assert (got["samples"], got["seed"], got["objective"]) == (100000, 1, "stick_probability")


def seed_stale_temporaries(folder):
    """What killed runs leave in an output folder: our temporary files (the
    fixed `.NAME.landing-tmp` and the `.NAME.tmp-PID` of earlier versions),
    beside a file of the user's that must survive."""
    folder.mkdir()
    for name in [".compare.csv.landing-tmp", ".index.html.landing-tmp", ".summary.csv.tmp-4242"]:
        (folder / name).write_text("half-written")
    (folder / "notes.txt").write_text("mine")


def test_compare_equals_cli_json_and_files(cli, tmp_path):
    """Issue 10: compare's dict (with the status and error columns) and
    files are the CLI's, and its output folder is swept of a killed run's
    temporary files as the CLI sweeps it (landing::files, shared)."""
    cli_out, py_out = tmp_path / "cli", tmp_path / "py"
    seed_stale_temporaries(cli_out)
    seed_stale_temporaries(py_out)
    want = cli.json("compare", "paper-single", "paper-double", "--samples", "3000",
                    "--seed", "2", "--format", "json", "--out", cli_out)
    # Names and Problem objects are both accepted.
    got = landing.compare(["paper-single", landing.Problem.builtin("paper-double")],
                          samples=3000, seed=2, out=py_out)
    assert got == want
    assert [(s["status"], s["error"]) for s in got["strategies"]] == [("ok", None)] * 2
    names = sorted(f.name for f in cli_out.iterdir())
    assert names == ["compare-bands.svg", "compare-postures.svg", "compare-stick.svg",
                     "compare.csv", "compare.json", "notes.txt"]
    assert sorted(f.name for f in py_out.iterdir()) == names
    for n in names:
        assert (py_out / n).read_bytes() == (cli_out / n).read_bytes(), n


def test_report_writes_the_clis_files(cli, tmp_path, monkeypatch):
    """landing.report and `landing report` both call the library's
    landing::report (discovery, page names, isolation, write order): every
    file must be the CLI's, byte for byte. Issue 10: that includes
    the discovery rules (a linked folder is not entered, a FIFO named
    *.toml is skipped with a warning) and the sweep of the output folder."""
    monkeypatch.chdir(tmp_path)
    inputs = tmp_path / "inputs"
    (inputs / "more").mkdir(parents=True)
    shutil.copy(PROBLEMS / "paper-single.toml", inputs)
    shutil.copy(PROBLEMS / "paper-double.toml", inputs / "more")
    bad = (PROBLEMS / "paper-double.toml").read_text().replace("mass_kg = 72.5227", "mass_kg = -1")
    (inputs / "bad.toml").write_text(bad)
    # A folder reached only through a link: followed, it would add a page.
    (tmp_path / "outside").mkdir()
    shutil.copy(PROBLEMS / "paper-single.toml", tmp_path / "outside" / "extra.toml")
    (inputs / "linked").symlink_to(tmp_path / "outside", target_is_directory=True)
    os.mkfifo(inputs / "pipe.toml")
    seed_stale_temporaries(tmp_path / "cli")
    seed_stale_temporaries(tmp_path / "py")
    # Exit 1: one problem failed (as the README says); its row says why.
    done = cli.run("report", "inputs", "--out", "cli", "--samples", "1000", ok=(1,))
    with pytest.warns(UserWarning) as caught:
        rows = landing.report("inputs", "py", samples=1000)
    cli_warnings = sorted(line.removeprefix("report: warning: ")
                          for line in done.stderr.splitlines() if "warning" in line)
    py_warnings = sorted(str(w.message).removeprefix("report: ") for w in caught)
    assert py_warnings == cli_warnings
    assert len(py_warnings) == 2, py_warnings
    assert any("inputs/linked: a link to a folder" in w for w in py_warnings)
    assert any("inputs/pipe.toml: not a regular file" in w for w in py_warnings)
    names = sorted(f.name for f in (tmp_path / "cli").iterdir())
    assert sorted(f.name for f in (tmp_path / "py").iterdir()) == names
    assert len(names) == 7  # 3 pages, index.html, summary.csv, summary.json, notes.txt
    for n in names:
        assert (tmp_path / "py" / n).read_bytes() == (tmp_path / "cli" / n).read_bytes(), n
    import json
    assert rows == json.loads((tmp_path / "cli" / "summary.json").read_text())
    assert [r["status"] for r in rows] == ["error", "ok", "ok"]
    assert "gymnast.mass_kg" in rows[0]["error"]


def test_report_progress_is_told_once_per_problem(tmp_path):
    """Issue 7 §4 / 10: the library's progress callback reaches Python:
    one call per problem, done counting 1..total, with each input and
    whether its page is an error page; an exception in the callback is
    raised after the report is written."""
    inputs = tmp_path / "inputs"
    inputs.mkdir()
    shutil.copy(PROBLEMS / "paper-single.toml", inputs)
    shutil.copy(PROBLEMS / "paper-double.toml", inputs)
    (inputs / "bad.toml").write_text("name = 3")
    calls = []
    rows = landing.report(inputs, tmp_path / "out", samples=500,
                          progress=lambda *a: calls.append(a))
    assert sorted(c[0] for c in calls) == [1, 2, 3]
    assert {c[1] for c in calls} == {3}
    assert sorted((c[2], c[3]) for c in calls) == sorted(
        (r["input"], r["status"] == "ok") for r in rows)
    assert [r["status"] for r in rows] == ["error", "ok", "ok"]

    def fails(*_):
        raise KeyError("stop")

    with pytest.raises(KeyError):
        landing.report(inputs, tmp_path / "out2", samples=500, progress=fails)
    assert (tmp_path / "out2" / "index.html").is_file()


BODIES = ["paper-gymnast", *sorted(str(p) for p in (PROBLEMS / "bodies").glob("*.toml"))]


@pytest.mark.parametrize("spec", BODIES)
def test_body_equals_cli_json(cli, spec):
    """Issue 10: Problem.body() is the document of `landing body --format
    json` (both are landing::body::summary), on the built-in de Leva body
    and the example de Leva and Yeadon bodies."""
    got = landing.Problem.load(spec).body()
    assert got == cli.json("body", spec, "--format", "json")
    assert len(got["shapes"]) >= 2 and got["segments"]


def test_body_of_a_problem_without_one_raises_the_clis_message(cli):
    with pytest.raises(landing.ProblemError) as e:
        landing.Problem.builtin("paper-double").body()
    assert str(e.value) == cli.error("body", "paper-double")
    assert "no [body] section" in str(e.value)


FLIGHTS = sorted(str(p) for p in (PROBLEMS / "flight").glob("*.toml"))


@pytest.mark.parametrize("path", FLIGHTS)
def test_flight_equals_cli_json(cli, path):
    """Issue 10: Problem.flight() is the document of `landing flight
    --format json` (both are landing::flight::summary::summarise), at the
    nominal opening and at another opening time given as open_s."""
    problem = landing.Problem.from_file(path)
    got = problem.flight()
    assert got == cli.json("flight", path, "--format", "json")
    assert got["verdict"] in ("stuck", "falls_forward", "falls_backward", "no_landing")
    later = got["open_s"] + 0.02
    moved = problem.flight(open_s=later)
    assert moved == cli.json("flight", path, "--open-s", repr(later), "--format", "json")
    assert moved["open_s"] == later


def test_flight_errors_are_the_clis_naming_the_argument(cli):
    path = FLIGHTS[0]
    want = cli.error("flight", path, "--open-s", "0")
    assert "flag --open-s = 0" in want
    with pytest.raises(landing.ProblemError) as e:
        landing.Problem.from_file(path).flight(open_s=0.0)
    assert str(e.value) == want.replace("flag --open-s", "open_s")
    with pytest.raises(landing.ProblemError) as e:
        landing.Problem.builtin("paper-double").flight()
    assert str(e.value) == cli.error("flight", "paper-double")
    assert "no flight" in str(e.value)


def test_stick_curve_is_seeded_and_no_point_beats_the_plan():
    """The curve is the library's plan::stick_curve (compare-stick.svg): the
    same seed gives the same curve, and on the same samples no point of it
    sticks more often than the plan's recommended target (the planner's
    target is polished on those samples; README, "Search")."""
    p = landing.Problem.builtin("paper-double")
    a = p.stick_curve(points=9, samples=5000, seed=4)
    b = p.stick_curve(points=9, samples=5000, seed=4)
    for k in a:
        assert np.array_equal(a[k], b[k]), k
    lo, hi = p.to_dict()["gymnast"]["inertia_min_kg_m2"], p.to_dict()["gymnast"]["inertia_max_kg_m2"]
    assert a["icm_kg_m2"][0] == lo and a["icm_kg_m2"][-1] == hi
    best = p.plan(samples=5000, seed=4)["targets"][0]["stick_probability"]
    assert a["stick_probability"].max() <= best


def test_windows_at_several_omega0_are_the_single_windows():
    p = landing.Problem.builtin("paper-double")
    ws = omega0_grid(p)
    both = p.windows(omega0=np.array(ws))
    for key in both:
        one = np.concatenate([p.windows(omega0=w)[key] for w in ws])
        if key == "cut":
            assert both[key].tolist() == one.tolist()
        else:
            assert np.array_equal(both[key], one, equal_nan=(key != "interval")), key


def test_problem_attributes(tmp_path):
    p = landing.Problem.builtin("paper-double")
    assert p.source == "paper-double"
    assert p.name == "Double backward somersault dismount (Sheets & Hubbard 2007)"
    d = p.to_dict()
    # Table 1 and 2 values as written in problems/paper-double.toml.
    assert d["gymnast"]["mass_kg"] == 72.5227
    assert d["dismount"]["angular_momentum_kg_m2_s"] == 123.67
    assert p.omega0_range == (123.67 / 13.05, 123.67 / 6.63)
    path = tmp_path / "copy.toml"
    path.write_text((PROBLEMS / "paper-double.toml").read_text())
    q = landing.Problem.load(str(path))
    assert q.source == str(path) and q.to_dict()["gymnast"] == d["gymnast"]
    assert landing.Problem.load("paper-single").source == "paper-single"
    assert "paper-double" in repr(p)


@pytest.mark.parametrize("name", ["floor-double-back-tuck", "floor-front-tuck"])
def test_flight_plan_equals_cli_json(cli, name):
    """Issue 9/10: plan() on a problem with [takeoff] is the flight plan of
    `landing plan NAME --format json` (same seed, identical), and objective
    "robust" raises the CLI's message."""
    p = landing.Problem.builtin(name)
    want = cli.json("plan", name, "--format", "json", "--samples", "5000", "--seed", "4")
    got = p.plan(samples=5000, seed=4)
    assert got == want
    assert got["kind"] == "flight"
    best = got["targets"][0]
    window = best["opening_interval"]
    assert window["open_min_s"] <= best["open_s"] <= window["open_max_s"]
    err = cli.error("plan", name, "--objective", "robust", "--samples", "100")
    with pytest.raises(landing.ProblemError) as e:
        p.plan(samples=100, objective="robust")
    assert str(e.value) in err
