//! Shared helpers.

use assert_cmd::Command;
use landing::Problem;

/// The `landing` binary under test.
pub fn landing() -> Command {
    Command::cargo_bin("landing").expect("binary built")
}

/// Run `cmd`, require success, return its standard output.
pub fn stdout_ok(cmd: &mut Command) -> Vec<u8> {
    cmd.assert().success().get_output().stdout.clone()
}

/// Run `cmd`, require exit status `code`, return its standard error.
pub fn stderr_with(cmd: &mut Command, code: i32) -> String {
    let assert = cmd.assert().code(code);
    String::from_utf8_lossy(&assert.get_output().stderr).into_owned()
}

/// The built-in problems, Tables 1–2 of the paper (docs/model.md §7).
pub fn paper(name: &str) -> Problem {
    Problem::builtin(name).expect("built-in problem")
}

/// Fixed-step RK4 integration of `Ia θ'' = m g (r sin θ + p)` (eqs. 4–5 with
/// a CoP at `p`, docs/model.md signs) from `(θ, ω)` until `ω` changes sign or
/// `|θ|` passes `limit`. Returns the angle where `ω = 0` (located within the
/// last step by the cubic Hermite interpolant), or `None` if it never stops.
/// Independent of the closed forms: no energy integral is used.
pub fn integrate_to_rest(
    k_per_s2: f64,
    r: f64,
    p: f64,
    mut theta: f64,
    mut omega: f64,
    limit: f64,
) -> Option<f64> {
    let acc = |t: f64| k_per_s2 * (r * t.sin() + p);
    let h = 2e-5;
    for _ in 0..2_000_000 {
        if theta.abs() > limit {
            return None;
        }
        let (t0, w0) = (theta, omega);
        let k1t = w0;
        let k1w = acc(t0);
        let k2t = w0 + 0.5 * h * k1w;
        let k2w = acc(t0 + 0.5 * h * k1t);
        let k3t = w0 + 0.5 * h * k2w;
        let k3w = acc(t0 + 0.5 * h * k2t);
        let k4t = w0 + h * k3w;
        let k4w = acc(t0 + h * k3t);
        theta = t0 + h / 6.0 * (k1t + 2.0 * k2t + 2.0 * k3t + k4t);
        omega = w0 + h / 6.0 * (k1w + 2.0 * k2w + 2.0 * k3w + k4w);
        if omega == 0.0 || omega.signum() != w0.signum() {
            // ω is locally linear in time: the stop lies at fraction s of
            // the step with ω(s) ≈ w0 + s (omega − w0); θ by Hermite.
            let s = w0 / (w0 - omega);
            let (a0, a1) = (acc(t0), acc(theta));
            let hs = h * s;
            // θ(t) ≈ t0 + w0 t + a0 t²/2 + (a1 − a0) t³ / (6 h)
            return Some(t0 + w0 * hs + 0.5 * a0 * hs * hs + (a1 - a0) * hs * hs * hs / (6.0 * h));
        }
    }
    None
}

/// Make a FIFO at `path` (with the system's `mkfifo`).
pub fn mkfifo(path: &std::path::Path) {
    let status = std::process::Command::new("mkfifo")
        .arg(path)
        .status()
        .expect("mkfifo runs");
    assert!(status.success(), "mkfifo {}", path.display());
}

/// A character device to aim `--out` at: a copy of `/dev/null`'s device
/// (1, 3) made in `dir` when we may (as root, so that a defect could only
/// replace this copy, never the machine's `/dev/null`), else `/dev/null`
/// itself (which a non-root process cannot replace).
pub fn device(dir: &std::path::Path) -> std::path::PathBuf {
    let path = dir.join("null-device");
    let made = std::process::Command::new("mknod")
        .arg(&path)
        .args(["c", "1", "3"])
        .stderr(std::process::Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    if made {
        path
    } else {
        std::path::PathBuf::from("/dev/null")
    }
}

/// The paper double with a touchdown-timing deviation of 1e200 s: before
/// issue 7 the problem reader accepted it and the planner panicked on it
/// (index out of bounds in `Gymnast::radius_m`, issue 7 defect 1).
pub fn panicking_double() -> String {
    include_str!("../../problems/paper-double.toml").to_string()
        + "\n[uncertainty]\ntouchdown_timing_s = 1e200\n"
}

/// The paper's double with no balanceable landing anywhere (travelling
/// backward fast, barely falling, spinning hard): `plan` says "no target".
pub fn no_landing_double() -> String {
    include_str!("../../problems/paper-double.toml")
        .replace("vx0_m_s = 2.44", "vx0_m_s = -5.0")
        .replace("vy0_m_s = -6.51", "vy0_m_s = -1.0")
        .replace(
            "angular_momentum_kg_m2_s = 123.67",
            "angular_momentum_kg_m2_s = 260.0",
        )
}

/// `text` with each `(from, to)` applied once, in order; each `from` must
/// be there (a test that edits a committed file fails loudly when the file
/// changes instead of testing the unedited file).
pub fn edited(text: &str, edits: &[(&str, &str)]) -> String {
    let mut out = text.to_string();
    for (from, to) in edits {
        assert!(out.contains(from), "{from:?} not in the text to edit");
        out = out.replacen(from, to, 1);
    }
    out
}

/// `text` with the one line starting `key =` (a key of a problem file)
/// replaced by `line`; the line must be there once (a test that edits a
/// committed file fails loudly when the file changes).
pub fn with_line(text: &str, key: &str, line: &str) -> String {
    let prefix = format!("{key} =");
    assert_eq!(
        text.lines().filter(|l| l.starts_with(&prefix)).count(),
        1,
        "{key}"
    );
    text.lines()
        .map(|l| if l.starts_with(&prefix) { line } else { l })
        .collect::<Vec<_>>()
        .join("\n")
}
