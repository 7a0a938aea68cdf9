//! Windows of the gymnast's own controls (docs/model.md §11.8): the opening
//! window in `open_s` and the take-off trunk-angle window are searched by
//! the landing window's full scan (`landing::window::intervals`), so that an
//! interval narrower than the grid step that lies between two grid points is
//! found by maximising the margin beside each sampled local maximum.

use landing::flight::summary::FlightRun;
use landing::flight::{OpeningSearch, TrunkAngleSearch};
use landing::Problem;

use crate::common::edited;

/// `floor-double-back-tuck` on a 2 mm toe and a 2 mm heel (issue 23, item
/// 1): the θ0 window at touchdown is about 1.6 mrad wide, so the opening
/// window is about 0.2 ms, a fifth of the 1 ms opening grid. Its text, with
/// the `open_s` line replaced by `open_s`.
fn narrow_foot_text(open_s: &str) -> String {
    let text = std::fs::read_to_string("problems/flight/floor-double-back-tuck.toml")
        .expect("committed example");
    edited(
        &text,
        &[
            ("toe_m = 0.19 ", "toe_m = 0.002 "),
            ("heel_m = 0.05 ", "heel_m = 0.002 "),
            ("open_s = [0.57, 0.67]", open_s),
        ],
    )
}

/// The narrow foot's nominal flight ([`narrow_foot_text`]).
fn narrow_foot(open_s: &str) -> FlightRun {
    let problem =
        Problem::from_toml_str(&narrow_foot_text(open_s), "narrow-foot.toml").expect("loads");
    FlightRun::new(&problem, None).expect("a flight problem")
}

/// The opening window of the narrow foot is found on the problem's own
/// 1 ms grid over [0.57, 0.67] s, where before it fell between two grid
/// points and nothing was said to stick; the grid shifted by 0.7 ms (where
/// a grid point falls inside it) finds the same interval. Edges: 1e-6 s
/// inside sticks, 1e-6 s outside does not (the promise of README "Flight"),
/// and the two grids agree to 2e-9 s (each edge is refined to 1e-9 s).
#[test]
fn a_narrow_opening_window_between_grid_points_is_found() {
    let run = narrow_foot("open_s = [0.57, 0.67]");
    let (f, to, set) = (&run.flight, &run.takeoff, &run.settings);
    let window = |lo: f64, hi: f64| {
        f.opening_window(to, set, &OpeningSearch::new(lo, hi))
            .expect("valid search")
            .intervals
    };
    let on_grid = window(0.57, 0.67);
    let shifted = window(0.5707, 0.6707);
    assert_eq!(on_grid.len(), 1, "{on_grid:?}");
    assert_eq!(shifted.len(), 1, "{shifted:?}");
    let (a, b) = (on_grid[0], shifted[0]);
    assert!(
        a.width_ms() < 1.0 && a.width_ms() > 0.05,
        "narrower than the 1 ms grid step: {} ms",
        a.width_ms()
    );
    assert!(!a.cut_below && !a.cut_above);
    assert!((a.open_min_s - b.open_min_s).abs() < 2e-9, "{a:?} {b:?}");
    assert!((a.open_max_s - b.open_max_s).abs() < 2e-9, "{a:?} {b:?}");
    let sticks = |o: f64| f.fly_and_land(to, o, set).expect("valid").stuck();
    assert!(sticks(a.open_min_s + 1e-6) && sticks(a.open_max_s - 1e-6));
    assert!(!sticks(a.open_min_s - 1e-6) && !sticks(a.open_max_s + 1e-6));
}

/// The same through the command line: `landing flight` lists the interval
/// and `landing plan` plans inside it (it said "no target" before).
#[test]
fn flight_and_plan_find_a_narrow_opening_window() {
    let dir = tempfile::tempdir().expect("temp dir");
    let file = dir.path().join("narrow.toml");
    std::fs::write(&file, narrow_foot_text("open_s = [0.57, 0.67]")).expect("written");
    let out = crate::common::stdout_ok(crate::common::landing().arg("flight").arg(&file));
    let out = String::from_utf8(out).expect("UTF-8");
    assert!(
        !out.contains("no opening time in the range sticks"),
        "{out}"
    );
    assert!(out.contains("0.6236"), "{out}");
    let json = crate::common::stdout_ok(
        crate::common::landing()
            .args(["plan", "--samples", "2000", "--format", "json"])
            .arg(&file),
    );
    let v: serde_json::Value = serde_json::from_slice(&json).expect("JSON");
    let targets = v["targets"].as_array().expect("targets");
    assert!(!targets.is_empty(), "{v}");
    let open = targets[0]["open_s"].as_f64().expect("open_s");
    assert!((0.6236..0.6239).contains(&open), "{open}");
}

/// The take-off trunk-angle window of the narrow foot (about 1.6 mrad
/// wide) on a 5 mrad grid placed so that its centre lies half a step from
/// the nearest grid point (no grid point inside it) equals the one found on
/// a 0.1 mrad grid to 1e-9 rad (edges refined to 1e-12 rad).
#[test]
fn a_narrow_trunk_angle_window_between_grid_points_is_found() {
    let run = narrow_foot("open_s = 0.6237");
    let (f, to, set) = (&run.flight, &run.takeoff, &run.settings);
    let window = |lo: f64, hi: f64, step: f64| {
        let search = TrunkAngleSearch {
            step_rad: step,
            ..TrunkAngleSearch::new(lo, hi)
        };
        f.trunk_angle_window(to, run.open_s, set, &search)
            .expect("valid search")
    };
    let phi = to.trunk_angle_rad;
    let fine = window(phi - 0.05, phi + 0.05, 1e-4);
    assert_eq!(fine.len(), 1, "{fine:?}");
    let width = fine[0][1] - fine[0][0];
    assert!(width < 2.5e-3 && width > 1e-4, "{width} rad");
    let (step, centre) = (5e-3, 0.5 * (fine[0][0] + fine[0][1]));
    let lo = centre - 10.5 * step;
    let coarse = window(lo, lo + 21.0 * step, step);
    assert_eq!(coarse.len(), 1, "{coarse:?}");
    for k in 0..2 {
        assert!(
            (coarse[0][k] - fine[0][k]).abs() < 1e-9,
            "{coarse:?} {fine:?}"
        );
    }
}
