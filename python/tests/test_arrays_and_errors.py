"""Vectorised evaluate, bad input, and the GIL."""

import math
import threading
import time

import numpy as np
import pytest

import landing
from conftest import PROBLEMS

DOUBLE = landing.Problem.builtin("paper-double")
LO, HI = DOUBLE.omega0_range
KEYS = ["rule", "theta0_rad", "omega0_rad_s", "icm_kg_m2", "r_m", "omega_i_rad_s",
        "theta_i_rad", "impulse_x_n_s", "impulse_y_n_s", "theta_f_min_rad",
        "theta_f_max_rad", "balanced", "margin_j", "theta_f_rad"]


def same(a, b):
    """Identical values: the same code computed both (None is NaN in arrays)."""
    if b is None:
        return math.isnan(a)
    return a == b


@pytest.mark.parametrize("rule", ["capture", "paper"])
def test_vectorised_evaluate_equals_scalar_calls(rule):
    theta0 = np.linspace(-0.5, 0.3, 9).reshape(9, 1)
    omega0 = np.linspace(LO, HI, 4).reshape(1, 4)
    got = DOUBLE.evaluate(theta0, omega0, rule=rule)
    assert list(got) == KEYS  # the evaluate JSON's keys, in its order
    assert got["rule"] == rule
    for key in KEYS[1:]:
        assert got[key].shape == (9, 4), key
    assert got["balanced"].dtype == bool
    falls = 0
    for i in range(9):
        for j in range(4):
            one = DOUBLE.evaluate(float(theta0[i, 0]), float(omega0[0, j]), rule=rule)
            for key in KEYS[1:]:
                assert same(got[key][i, j].item(), one[key]), (key, i, j)
            falls += one["theta_f_rad"] is None
    assert 0 < got["balanced"].sum() < 36 and falls > 0  # both outcomes are covered


def test_scalar_broadcast_lists_and_empty():
    theta0 = [-0.12, -0.09, -0.06]
    got = DOUBLE.evaluate(theta0, 10.0)
    assert got["omega0_rad_s"].tolist() == [10.0] * 3
    for k, t in enumerate(theta0):
        assert got["margin_j"][k] == DOUBLE.evaluate(t, 10.0)["margin_j"]
    # 0-d arrays are scalars: a dict of floats.
    assert DOUBLE.evaluate(np.float64(-0.09), np.array(10.0)) == DOUBLE.evaluate(-0.09, 10.0)
    empty = DOUBLE.evaluate(np.empty((0, 3)), 10.0)
    assert empty["margin_j"].shape == (0, 3)


def test_omega0_just_outside_the_range_is_clamped_as_the_cli_does(cli):
    # The CLI accepts ω0 up to 1e-12·(H/Imin) outside the range (the ends
    # as printed to 12 significant figures) and clamps it to the end.
    for w, end in ((LO - 1e-13 * HI, LO), (HI + 1e-13 * HI, HI)):
        assert w != end
        got = DOUBLE.evaluate(-0.1, w)
        assert got["omega0_rad_s"] == end
        assert got == cli.json("evaluate", "--theta0", "-0.1", "--omega0", repr(w))
        assert DOUBLE.evaluate([-0.1], w)["omega0_rad_s"][0] == end


def test_a_forward_somersaults_range_ends_are_accepted_as_the_cli_does(cli):
    # H < 0: both ends of the ω0 range are negative. The check is the
    # library's, shared with the CLI (Problem::check_omega0); Python's own
    # copy had a negative slack (1e-12·hi) and refused both ends.
    path = str(PROBLEMS / "flight" / "floor-front-tuck.toml")
    front = landing.Problem.from_file(path)
    lo, hi = front.omega0_range
    assert lo < hi < 0
    for w, end in ((lo, lo), (hi, hi), (lo - 1e-13 * abs(lo), lo), (hi + 1e-13 * abs(hi), hi)):
        got = front.evaluate(-0.1, w)
        assert got["omega0_rad_s"] == end
        assert got == cli.json("evaluate", path, "--theta0", "-0.1", "--omega0", repr(w))
    with pytest.raises(landing.ProblemError) as e:
        front.evaluate(-0.1, lo * (1 + 1e-9))
    assert "[H/Imin, H/Imax]" in str(e.value)


def message(excinfo):
    return str(excinfo.value)


def test_problem_error_is_a_value_error():
    assert issubclass(landing.ProblemError, ValueError)


def test_bad_files_raise_with_the_clis_message(cli, tmp_path):
    text = (PROBLEMS / "paper-double.toml").read_text()
    cases = {
        "negative-mass.toml": ("gymnast.mass_kg", text.replace("mass_kg = 72.5227", "mass_kg = -1")),
        "unknown-key.toml": ("gymnast.foo", text.replace("toe_m = 0.19", "toe_m = 0.19\nfoo = 1")),
        "missing-key.toml": ("dismount.vx0_m_s", text.replace("vx0_m_s", "# vx0_m_s")),
        "syntax.toml": ("line", text + "\n[[[\n"),
    }
    for file, (key, body) in cases.items():
        path = tmp_path / file
        path.write_text(body)
        want = cli.error("plan", path)
        with pytest.raises(landing.ProblemError) as e:
            landing.Problem.from_file(path)
        assert message(e) == want
        assert key in message(e)
        with pytest.raises(landing.ProblemError) as e:
            landing.Problem.from_toml(body, source=str(path))
        assert message(e) == want
    # A missing PROBLEM: the CLI's message is Problem.load's (a path or a
    # built-in name); from_file, given a path, says it cannot read it.
    missing = tmp_path / "nowhere.toml"
    with pytest.raises(landing.ProblemError) as e:
        landing.Problem.load(str(missing))
    assert message(e) == cli.error("plan", missing)
    with pytest.raises(landing.ProblemError) as e:
        landing.Problem.from_file(missing)
    assert message(e).startswith(f"{missing}: cannot read the file"), message(e)


def test_bad_arguments_raise_with_the_clis_message_naming_the_argument(cli):
    """The CLI names flags (`flag --omega0`), the package its arguments."""
    with pytest.raises(landing.ProblemError) as e:
        DOUBLE.evaluate(0.1, 30.0)
    assert message(e) == cli.error(
        "evaluate", "--theta0", "0.1", "--omega0", "30").replace("flag --omega0", "omega0")
    with pytest.raises(landing.ProblemError) as e:
        DOUBLE.evaluate(2.0, 10.0)
    assert message(e) == cli.error(
        "evaluate", "--theta0", "2", "--omega0", "10").replace("flag --theta0", "theta0")
    with pytest.raises(landing.ProblemError) as e:
        DOUBLE.plan(samples=0)
    assert message(e) == cli.error("plan", "--samples", "0").replace("flag --samples", "samples")
    with pytest.raises(landing.ProblemError) as e:
        DOUBLE.windows(steps=0)
    assert message(e) == cli.error("window", "--omega-steps", "0").replace("flag --omega-steps", "steps")
    with pytest.raises(landing.ProblemError) as e:
        DOUBLE.windows(omega0=1.0)
    assert message(e) == cli.error("window", "--omega0", "1").replace("flag --omega0", "omega0")


@pytest.mark.parametrize(
    "call, key",
    [
        (lambda: DOUBLE.evaluate(-0.1, 10.0, rule="lax"), "rule"),
        (lambda: DOUBLE.plan(samples=10, objective="fame"), "objective"),
        (lambda: DOUBLE.plan(samples=-5), "samples"),
        (lambda: DOUBLE.plan(samples=10, seed=-1), "seed"),
        (lambda: DOUBLE.plan(samples=2.5), "samples"),
        (lambda: DOUBLE.windows(omega0=[10.0, 99.0]), "omega0[1]"),
        (lambda: DOUBLE.evaluate([-0.1, math.nan], 10.0), "theta0[1]"),
        (lambda: DOUBLE.evaluate([-0.1, -0.1], [10.0, math.inf]), "omega0[1]"),
        (lambda: DOUBLE.evaluate(np.zeros(3), np.full(4, 10.0)), "theta0 (shape (3,)) and omega0 (shape (4,))"),
        (lambda: landing.Problem.builtin("paper-triple"), "paper-triple"),
        (lambda: landing.compare([]), "problems"),
        (lambda: landing.compare("paper-double"), "problems"),
        (lambda: landing.compare(["paper-double", "/no/such.toml"], samples=10), "/no/such.toml"),
        (lambda: landing.report("/no/such/folder", "/tmp/unused-out"), "/no/such/folder"),
    ],
)
def test_bad_arguments_raise_problem_error_naming_the_key(call, key):
    with pytest.raises(landing.ProblemError) as e:
        call()
    assert key in message(e)


def test_report_with_no_problem_files(tmp_path):
    (tmp_path / "empty").mkdir()
    with pytest.raises(landing.ProblemError) as e:
        landing.report(tmp_path / "empty", tmp_path / "out")
    assert "no *.toml" in message(e)


def test_an_out_that_is_not_a_folder_raises(tmp_path):
    """Issue 10: as the CLI's `--out` check, an existing out that is not a
    folder is bad input, refused before any work (nothing replaced)."""
    out = tmp_path / "file"
    out.write_text("mine")
    problem = tmp_path / "p.toml"
    problem.write_text((PROBLEMS / "paper-single.toml").read_text())
    with pytest.raises(landing.ProblemError) as e:
        landing.compare(["paper-single"], samples=100, out=out)
    assert "is not a folder" in message(e) and str(out) in message(e)
    with pytest.raises(landing.ProblemError) as e:
        landing.report(problem, out, samples=100)
    assert "is not a folder" in message(e)
    assert out.read_text() == "mine"


def test_an_out_of_dash_raises_as_the_cli(cli, tmp_path, monkeypatch):
    """`-` is standard output to the CLI, never a folder: the library's
    check (landing::report::out_dir) refuses it for both, before any work
    and without creating a folder named "-"."""
    monkeypatch.chdir(tmp_path)
    want = cli.error("report", PROBLEMS / "paper-single.toml", "--out", "-")
    assert want == "flag --out = -: this command writes a folder, not standard output"
    with pytest.raises(landing.ProblemError) as e:
        landing.report(PROBLEMS / "paper-single.toml", "-", samples=100)
    assert message(e) == want.removeprefix("flag --")
    with pytest.raises(landing.ProblemError) as e:
        landing.compare(["paper-single"], samples=100, out="-")
    assert message(e) == want.removeprefix("flag --")
    assert not (tmp_path / "-").exists()


def test_an_out_whose_files_would_replace_an_input_or_a_folder_raises(cli, tmp_path):
    """As the CLI's `--out` check (landing::report::check_out_names, which
    both call): before any work, an output file that is one of the inputs
    (a problem file named as compare's table) or a folder (a page name of
    the report) is refused with the CLI's message, and nothing is written
    or replaced. Before, compare overwrote the problem file, and report
    planned every problem and then failed writing."""
    text = (PROBLEMS / "paper-single.toml").read_text()
    out = tmp_path / "out"
    out.mkdir()
    named = out / "compare.csv"
    named.write_text(text)
    want = cli.error("compare", named, "--samples", "100", "--out", out)
    assert "compare.csv is the input file" in want
    with pytest.raises(landing.ProblemError) as e:
        landing.compare([str(named)], samples=100, out=out)
    assert message(e) == want.removeprefix("flag --")
    assert named.read_text() == text
    assert sorted(p.name for p in out.iterdir()) == ["compare.csv"]

    problem = tmp_path / "p.toml"
    problem.write_text(text)
    reports = tmp_path / "report"
    (reports / "summary.csv").mkdir(parents=True)
    want = cli.error("report", problem, "--samples", "100", "--out", reports)
    assert "summary.csv is a folder" in want
    with pytest.raises(landing.ProblemError) as e:
        landing.report(problem, reports, samples=100)
    assert message(e) == want.removeprefix("flag --")
    assert sorted(p.name for p in reports.iterdir()) == ["summary.csv"]


def test_compare_refuses_robust_with_a_flight_problem_before_any_work(cli):
    """As `landing compare` (exit 2, the same message): the robust radius is
    not defined for a flight problem, and the objective is checked for every
    problem before any strategy is planned (it was a failed strategy row)."""
    flight = PROBLEMS / "flight" / "beam-back-tuck.toml"
    want = cli.error("compare", "paper-double", flight, "--objective", "robust", "--samples", "100")
    with pytest.raises(landing.ProblemError) as e:
        landing.compare(["paper-double", str(flight)], objective="robust", samples=100)
    assert message(e) == want


def longest_stall(call):
    """Run `call` in a thread while this thread spins in Python; return the
    longest time this thread could not run (s) and how long `call` took."""
    done = threading.Event()

    def work():
        call()
        done.set()

    t = threading.Thread(target=work)
    t0 = last = time.perf_counter()
    t.start()
    stall = 0.0
    while not done.is_set():
        now = time.perf_counter()
        stall = max(stall, now - last)
        last = now
    t.join()
    return stall, time.perf_counter() - t0


def sized_to_last(make, seconds=0.5):
    """`make(k)` is a call whose work grows with `k`. Return the call at the
    smallest power of two `k` whose run, timed alone, takes at least
    `seconds` / 2 (at most k = 16: `windows` takes at most 10⁶ steps), so
    that it lasts long enough to tell a released GIL from a held one however
    fast the machine (a fixed 200 000-step band fell to 0.19 s on a fast one)."""
    k = 1
    while True:
        call = make(k)
        t0 = time.perf_counter()
        call()
        if time.perf_counter() - t0 >= 0.5 * seconds or k >= 16:
            return call
        k *= 2


@pytest.mark.parametrize(
    "make",
    [
        lambda k: lambda: DOUBLE.evaluate(np.linspace(-0.3, 0.1, 500_000 * k), 10.0),
        lambda k: lambda: DOUBLE.plan(samples=100_000 * k),
        lambda k: lambda: DOUBLE.windows(steps=50_000 * k),
    ],
    ids=["evaluate", "plan", "windows"],
)
def test_long_calls_release_the_gil(make):
    # Holding the GIL, the call would stall this thread for (nearly) all of
    # its duration: Python switches threads only between bytecodes. With the
    # GIL released this thread runs throughout; its longest stall is then a
    # scheduler delay, well under half the call even on a loaded machine.
    stall, seconds = longest_stall(sized_to_last(make))
    assert seconds > 0.2, "the call was too short to tell"
    assert stall < 0.5 * seconds, (stall, seconds)


def test_the_stall_measure_sees_a_held_gil():
    # sum over a range runs in C holding the GIL: the measure must catch it.
    stall, seconds = longest_stall(lambda: sum(range(2 * 10**7)))
    assert stall > 0.5 * seconds, (stall, seconds)
