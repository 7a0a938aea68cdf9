//! The robust landing planner (src/plan/).

use crate::common::paper;
use landing::flight::RotationError;
use landing::plan::{
    failure_split_at, outcomes_at, plan, significantly_better, PlanSettings, Samples,
};
use landing::problem::Uncertainty;
use landing::stats::normal_cdf;
use landing::window::{linspace, window, WindowSettings};
use landing::{model::Touchdown, BalanceRule, Problem};

fn settings(samples: usize) -> PlanSettings {
    let mut s = PlanSettings::new(BalanceRule::Capture);
    s.samples = samples;
    s
}

fn count(v: &[bool]) -> usize {
    v.iter().filter(|&&x| x).count()
}

/// On the paper data the planned target sticks at least as often as the
/// baseline, and no point of a dense (θ0, Icm) grid evaluated on the same
/// samples does significantly better (paired difference > 3 standard errors:
/// with common random numbers that is the Monte Carlo resolution of "at
/// least"; the largest grid count is printed beside the plan's).
#[test]
fn planned_target_beats_baseline_and_a_dense_grid() {
    let s = settings(20_000);
    let samples = Samples::new(s.seed, s.samples);
    for name in ["paper-single", "paper-double"] {
        let p = paper(name);
        let h = p.dismount.angular_momentum_kg_m2_s;
        let planned = plan(&p, &s);
        let best = &planned.targets[0];
        let base = planned.baseline.as_ref().expect("baseline");
        assert!(
            best.stick_probability >= base.stick_probability,
            "{name}: plan below baseline"
        );
        let best_out = outcomes_at(&p, &s, &samples, best.theta0_rad, best.icm_kg_m2, h);
        assert_eq!(
            count(&best_out) as f64 / s.samples as f64,
            best.stick_probability
        );
        let (ilo, ihi) = p.touchdown_icm_range();
        let mut grid_max = 0;
        for icm in linspace(ilo, ihi, 21) {
            let td = Touchdown::new(&p, s.rule, icm, h / icm);
            let w = window(&td, &WindowSettings::default());
            let iv = w.widest().expect("a window at every Icm");
            // 31 lean values over the window and 10 % beyond each edge.
            let pad = 0.1 * iv.width_rad();
            for theta0 in linspace(iv.theta0_min_rad - pad, iv.theta0_max_rad + pad, 31) {
                let out = outcomes_at(&p, &s, &samples, theta0, icm, h);
                grid_max = grid_max.max(count(&out));
                assert!(
                    !significantly_better(&out, &best_out),
                    "{name}: grid point θ0 {theta0}, Icm {icm} sticks {} of {} against the plan's {}",
                    count(&out), s.samples, count(&best_out)
                );
            }
        }
        eprintln!(
            "{name}: plan {} of {}, best grid point {}",
            count(&best_out),
            s.samples,
            grid_max
        );
    }
}

/// With only touchdown-timing uncertainty the stick probability at lean θ0
/// is Φ((θmax−θ0)/(ω0σ)) − Φ((θmin−θ0)/(ω0σ)): largest at the window
/// centre, where it is 2Φ(w/(2ω0σ)) − 1, and over Icm largest where w/ω0
/// (the time in window) is, at Imax (Fig. 9). Monte Carlo accuracy: 4
/// binomial standard errors.
#[test]
fn timing_only_optimum_is_the_window_centre_with_the_closed_form_probability() {
    for name in ["paper-single", "paper-double"] {
        let mut p = paper(name);
        p.uncertainty = Uncertainty {
            touchdown_timing_s: 0.005,
            icm_kg_m2: 0.0,
            angular_momentum_rel: 0.0,
            vx0_m_s: 0.0,
            vy0_m_s: 0.0,
        };
        let s = settings(100_000);
        let planned = plan(&p, &s);
        let t = &planned.targets[0];
        let centre = 0.5 * (t.window_min_rad + t.window_max_rad);
        // The linear model is exact here and the polish moves only on a
        // significant improvement, so the optimum stays on the centre (to
        // the window edges' 1e-12 rad).
        approx::assert_abs_diff_eq!(t.theta0_rad, centre, epsilon = 1e-9);
        approx::assert_abs_diff_eq!(t.icm_kg_m2, p.gymnast.inertia_max_kg_m2, epsilon = 1e-12);
        let w = t.window_max_rad - t.window_min_rad;
        let closed = 2.0 * normal_cdf(w / (2.0 * t.omega0_rad_s * 0.005)) - 1.0;
        let se = (closed * (1.0 - closed) / s.samples as f64).sqrt();
        assert!(
            (t.stick_probability - closed).abs() < 4.0 * se,
            "{name}: Monte Carlo {} vs closed form {closed} (se {se})",
            t.stick_probability
        );
        // And the robust radius is the margin in timing standard deviations.
        let k = t.margin_rad / (t.omega0_rad_s * 0.005);
        approx::assert_relative_eq!(
            t.robust_radius.sigma().expect("finite"),
            k,
            max_relative = 1e-6
        );
    }
}

/// The conic (linearised, sequential SOCP) robust radius against the
/// radius sampled on the nonlinear model, within 1 % on the paper data and
/// on random problems. The sampled radius is the first fall along 256
/// random directions and the two design-point directions: agreement from
/// below says the conic design point really lies on the nonlinear boundary,
/// from above that no sampled direction falls inside the conic radius.
#[test]
fn conic_and_sampled_robust_radius_agree() {
    let mut problems = vec![paper("paper-single"), paper("paper-double")];
    // Random problems: the paper gymnast and dismounts scaled by seeded
    // factors, with random uncertainty levels.
    let mut rng = landing::stats::Rng::new(2024);
    for k in 0..6 {
        let mut p = paper(if k % 2 == 0 {
            "paper-single"
        } else {
            "paper-double"
        });
        let mut f = |lo: f64, hi: f64| lo + (hi - lo) * rng.uniform();
        p.gymnast.mass_kg *= f(0.8, 1.2);
        p.gymnast.toe_m *= f(0.85, 1.15);
        p.gymnast.heel_m *= f(0.8, 1.2);
        p.dismount.vx0_m_s *= f(0.7, 1.3);
        p.dismount.vy0_m_s *= f(0.85, 1.15);
        p.dismount.angular_momentum_kg_m2_s *= f(0.9, 1.1);
        p.uncertainty = Uncertainty {
            touchdown_timing_s: f(0.001, 0.01),
            icm_kg_m2: f(0.0, 0.6),
            angular_momentum_rel: f(0.0, 0.05),
            vx0_m_s: f(0.0, 0.2),
            vy0_m_s: f(0.0, 0.2),
        };
        problems.push(p);
    }
    let mut worst: f64 = 0.0;
    for p in &problems {
        let planned = plan(p, &settings(2_000));
        assert!(!planned.targets.is_empty());
        for t in &planned.targets {
            let (c, s) = (
                t.robust_radius.sigma().expect("conic radius"),
                t.robust_radius_sampled.sigma().expect("sampled radius"),
            );
            assert!(
                (c - s).abs() <= 0.01 * c,
                "{}: conic {c} vs sampled {s} at {t:?}",
                p.name
            );
            worst = worst.max((c - s).abs() / c);
        }
    }
    eprintln!("largest relative gap, conic vs sampled robust radius: {worst:.2e}");
}

/// When the gymnast may choose her angular momentum, ω0 is a free variable
/// with H = Icm ω0 inside the range.
#[test]
fn angular_momentum_range_is_searched() {
    let text = include_str!("../../problems/paper-double.toml").replace(
        "angular_momentum_kg_m2_s = 123.67   # Table 2",
        "angular_momentum_range_kg_m2_s = [110.0, 130.0]",
    );
    let p = Problem::from_toml_str(&text, "range.toml").expect("valid");
    let planned = plan(&p, &settings(5_000));
    for t in planned.targets.iter().chain(&planned.baseline) {
        let h = t.icm_kg_m2 * t.omega0_rad_s;
        approx::assert_relative_eq!(h, t.angular_momentum_kg_m2_s, max_relative = 1e-12);
        assert!((110.0..=130.0).contains(&t.angular_momentum_kg_m2_s));
    }
    // Less rotation is easier to stick (paper, Discussion): the plan takes
    // the smallest H and beats or equals the fixed-H double.
    let best = &planned.targets[0];
    assert!(
        best.angular_momentum_kg_m2_s < 112.0,
        "H = {}",
        best.angular_momentum_kg_m2_s
    );
    let fixed = plan(&paper("paper-double"), &settings(5_000));
    assert!(best.stick_probability > fixed.targets[0].stick_probability);
}

/// No balanceable landing at all is a result with no target. (A constructed
/// case: travelling backward at 60 m/s leaves no balanceable lean in
/// [−1.5, 1.5] rad at any of 201 ω0 values, checked with `landing window`
/// before problem files were limited to ±10 m/s; the problem is built in
/// code, past the file validation, since the planner must still give a
/// value, not a panic, for any problem it is handed.)
#[test]
fn no_balanceable_landing_gives_no_target() {
    let mut p = paper("paper-double");
    p.dismount.vx0_m_s = -60.0;
    let planned = plan(&p, &settings(1_000));
    assert!(planned.targets.is_empty());
    assert!(planned.baseline.is_none());
}

/// The draws are generated with the parallel Box–Muller transform of the
/// generator's bits in order: they must be bit for bit those of calling
/// `Rng::normal_pair` three times per draw (the fifth coordinate the first
/// of the third pair), as the sequential generator did, or every committed
/// stick probability would move. And `Samples::shared` hands out the same
/// draws as `Samples::new`, for another seed or size too. 150 000 draws
/// span three of `Samples::new`'s blocks of 65 536 (the last one partial).
/// Past `STORED_DRAWS` the draws are not held but regenerated a block at a
/// time from the generator's state at the block's start: 1 048 576 + 70 000
/// draws (18 blocks, the last partial) read back whole, and in ranges that
/// start and end inside blocks, are the same bits.
#[test]
fn samples_are_the_sequential_normal_pairs() {
    let big = landing::plan::STORED_DRAWS + 70_000;
    for (seed, n) in [(1u64, 5_000usize), (7, 3), (2, 150_000), (3, big)] {
        let mut rng = landing::stats::Rng::new(seed);
        let expected: Vec<[f64; 5]> = (0..n)
            .map(|_| {
                let (a, b) = rng.normal_pair();
                let (c, d) = rng.normal_pair();
                let (e, _) = rng.normal_pair();
                [a, b, c, d, e]
            })
            .collect();
        let bits =
            |v: &[[f64; 5]]| -> Vec<u64> { v.iter().flatten().map(|x| x.to_bits()).collect() };
        let samples = Samples::new(seed, n);
        assert_eq!(samples.len(), n);
        assert_eq!(bits(&samples.draws(0..n)), bits(&expected));
        assert_eq!(bits(&Samples::shared(seed, n).draws(0..n)), bits(&expected));
        for (a, b) in [
            (0, 1),
            (65_535, 65_537),
            (n / 3, n / 3 + 200_001),
            (n.saturating_sub(7), n),
        ] {
            let (a, b) = (a.min(n), b.min(n));
            assert_eq!(
                bits(&samples.draws(a..b)),
                bits(&expected[a..b]),
                "{a}..{b}"
            );
        }
        // Runs come in order and cover the range exactly.
        let mut next = 1;
        samples.for_each_run(1..n, |first, run| {
            assert_eq!(first, next);
            next += run.len();
        });
        assert_eq!(next, n.max(1));
    }
}

/// The failure split of every target and the baseline: its counts add up
/// to the samples exactly, its `stuck` is the stick count, and a split
/// recomputed sample by sample from scratch (`failure_split_at`) is the
/// plan's.
#[test]
fn failure_split_counts_add_up() {
    let s = settings(20_000);
    let samples = Samples::new(s.seed, s.samples);
    for name in ["paper-single", "paper-double"] {
        let p = paper(name);
        let planned = plan(&p, &s);
        for t in planned.targets.iter().chain(planned.baseline.as_ref()) {
            let f = &t.failure_split;
            let n = s.samples as u64;
            assert_eq!(f.samples, n);
            assert_eq!(
                f.stuck + f.falls_forward + f.falls_backward + f.no_landing + f.unclassified,
                n,
                "{name}: {f:?}"
            );
            assert_eq!(
                f.stuck + f.under_rotated + f.over_rotated + f.rotation_unknown,
                n
            );
            assert_eq!(f.no_landing, 0, "no flight, no no-landing");
            assert_eq!(f.stuck as f64 / n as f64, t.stick_probability);
            assert_eq!(f.forward_fall_is, RotationError::UnderRotated);
            // Backward somersault: forward falls are the under-rotations.
            assert_eq!(f.under_rotated, f.falls_forward);
            assert_eq!(f.over_rotated, f.falls_backward);
            let again = failure_split_at(
                &p,
                &s,
                &samples,
                t.theta0_rad,
                t.icm_kg_m2,
                t.angular_momentum_kg_m2_s,
            );
            assert_eq!(&again, f, "{name}");
        }
    }
}

/// Moving the target toward under-rotation (θ0 lower: touchdown leaning
/// further forward, in a backward somersault) makes forward falls
/// dominate, toward over-rotation backward falls. Half the window width
/// (2.2–2.3°, results/plan/paper.txt) off the optimum puts the mean lean at
/// the window edge, so one side takes most of the failures (checked by
/// more than 3 to 1; at the optimum neither side has 3 times the other).
#[test]
fn failure_split_follows_the_rotation_error() {
    let s = settings(20_000);
    let samples = Samples::new(s.seed, s.samples);
    for name in ["paper-single", "paper-double"] {
        let p = paper(name);
        let planned = plan(&p, &s);
        let t = &planned.targets[0];
        let half = 0.5 * (t.window_max_rad - t.window_min_rad);
        let at = |theta0: f64| {
            failure_split_at(
                &p,
                &s,
                &samples,
                theta0,
                t.icm_kg_m2,
                t.angular_momentum_kg_m2_s,
            )
        };
        let (under, over) = (at(t.theta0_rad - half), at(t.theta0_rad + half));
        assert!(
            under.falls_forward > 3 * under.falls_backward,
            "{name}: {under:?}"
        );
        assert!(under.under_rotated > 3 * under.over_rotated);
        assert!(
            over.falls_backward > 3 * over.falls_forward,
            "{name}: {over:?}"
        );
        let f = &t.failure_split;
        assert!(f.falls_forward < 3 * f.falls_backward && f.falls_backward < 3 * f.falls_forward);
    }
}

/// States outside the model's domain are falls by their lean: a lean of
/// nearly π/2 forward (θ0 = −1.5 rad) falls forward, outside the domain
/// for the samples that pass −π/2.
#[test]
fn failure_split_outside_the_domain_goes_by_the_lean() {
    let s = settings(2000);
    let samples = Samples::new(s.seed, s.samples);
    let p = paper("paper-double");
    let h = p.dismount.angular_momentum_kg_m2_s;
    let f = failure_split_at(&p, &s, &samples, -1.5, 13.05, h);
    assert_eq!(f.stuck, 0);
    assert_eq!(f.falls_forward, 2000, "{f:?}");
    assert!(f.outside_domain > 0);
    let b = failure_split_at(&p, &s, &samples, 1.5, 13.05, h);
    assert_eq!(b.falls_backward, 2000, "{b:?}");
}

/// `plan --format csv` on landing plans: one row per target and the
/// baseline (`rank` = `base`), the numbers of the JSON (same seed and
/// samples: the planner is deterministic), with the failure split.
#[test]
fn plan_csv_rows_are_the_json_targets() {
    let args = ["plan", "paper-single", "--samples", "3000", "--seed", "5"];
    let json: serde_json::Value = serde_json::from_slice(&crate::common::stdout_ok(
        crate::common::landing()
            .args(args)
            .args(["--format", "json"]),
    ))
    .expect("JSON");
    let csv = crate::common::stdout_ok(
        crate::common::landing()
            .args(args)
            .args(["--format", "csv"]),
    );
    let mut reader = csv::Reader::from_reader(csv.as_slice());
    let headers = reader.headers().expect("header").clone();
    let col = |name: &str| headers.iter().position(|h| h == name).expect(name);
    let records: Vec<csv::StringRecord> = reader.records().map(|r| r.expect("row")).collect();
    let targets = json["targets"].as_array().expect("targets");
    assert_eq!(records.len(), targets.len() + 1, "targets and the baseline");
    assert_eq!(&records[targets.len()][col("rank")], "base");
    for (r, t) in records.iter().zip(targets) {
        let p: f64 = r[col("stick_probability")].parse().expect("number");
        assert_eq!(p, t["stick_probability"].as_f64().expect("p"));
        let theta: f64 = r[col("theta0_rad")].parse().expect("number");
        assert_eq!(theta, t["theta0_rad"].as_f64().expect("θ0"));
    }
}

/// A plan that runs longer than the progress delay shows its progress on
/// standard error ("plan [1/2] NAME: X million sample evaluations, T s"),
/// one line per plan and 5 s when standard error is not a terminal; the
/// delay (2 s by default) is set to 0 here through
/// `LANDING_PROGRESS_DELAY_S`. A plan shorter than the default delay
/// writes nothing there. Standard output is the plan either way.
#[test]
fn a_long_plan_shows_its_progress_on_standard_error() {
    let run = |delay: Option<&str>| {
        let mut cmd = crate::common::landing();
        cmd.args(["plan", "paper-single", "paper-double", "--samples", "2000"]);
        match delay {
            Some(d) => cmd.env("LANDING_PROGRESS_DELAY_S", d),
            None => cmd.env_remove("LANDING_PROGRESS_DELAY_S"),
        };
        let out = cmd.output().expect("runs");
        assert!(out.status.success());
        (
            String::from_utf8(out.stdout).expect("UTF-8"),
            String::from_utf8(out.stderr).expect("UTF-8"),
        )
    };
    let (shown_out, shown) = run(Some("0"));
    for k in ["plan [1/2] paper-single: ", "plan [2/2] paper-double: "] {
        let line = shown
            .lines()
            .find(|l| l.starts_with(k))
            .unwrap_or_else(|| panic!("{shown}"));
        assert!(line.contains(" million sample evaluations, "), "{line}");
    }
    let (quiet_out, quiet) = run(None);
    assert_eq!(quiet, "", "a short plan is quiet");
    assert_eq!(shown_out, quiet_out);
}
