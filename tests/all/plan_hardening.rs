//! The planner under hostile inputs and on random problems (issue 7:
//! defects 1–4 and 8, planner side; the Monte Carlo cache's identity).

use crate::common::paper;
use landing::plan::{
    compare_targets, outcomes_at, outcomes_at_leans, plan, significantly_better, Objective,
    PlanSettings, Radius, Samples,
};
use landing::problem::Uncertainty;
use landing::stats::Rng;
use landing::window::WindowSettings;
use landing::{BalanceRule, Problem};

fn settings(samples: usize) -> PlanSettings {
    let mut s = PlanSettings::new(BalanceRule::Capture);
    s.samples = samples;
    s
}

fn count(v: &[bool]) -> usize {
    v.iter().filter(|&&x| x).count()
}

fn with_sigma(p: &Problem, j: usize, value: f64) -> Problem {
    let mut p = p.clone();
    let u = &mut p.uncertainty;
    match j {
        0 => u.touchdown_timing_s = value,
        1 => u.icm_kg_m2 = value,
        2 => u.angular_momentum_rel = value,
        3 => u.vx0_m_s = value,
        _ => u.vy0_m_s = value,
    }
    p
}

/// Issue 7, defect 1: `touchdown_timing_s = 1e200` panicked (index out of
/// bounds in `Gymnast::radius_m`, a NaN `Icm` from the search). Every one of
/// the five standard deviations at 1e200, +∞ and NaN through the library:
/// no panic, every number of every target finite, every radius a stated
/// outcome, and where a standard deviation is infinite or NaN no sample
/// sticks (every perturbed input is then non-finite: outside the model).
#[test]
fn absurd_standard_deviations_do_not_panic() {
    let base = paper("paper-double");
    for j in 0..5 {
        for value in [1e200, f64::INFINITY, f64::NAN] {
            let p = with_sigma(&base, j, value);
            let planned = plan(&p, &settings(500));
            for t in planned.targets.iter().chain(&planned.baseline) {
                for x in [
                    t.theta0_rad,
                    t.icm_kg_m2,
                    t.omega0_rad_s,
                    t.margin_rad,
                    t.stick_probability,
                ] {
                    assert!(x.is_finite(), "σ[{j}] = {value}: {t:?}");
                }
                for r in [&t.robust_radius, &t.robust_radius_sampled] {
                    if let Radius::Finite { sigma } = r {
                        assert!(
                            sigma.is_finite() && *sigma >= 0.0,
                            "σ[{j}] = {value}: {r:?}"
                        );
                    }
                }
                // The Icm deviation is clamped to the body's range, so an
                // infinite one still gives a finite body: only the others
                // make every sample non-finite.
                if !value.is_finite() && j != 1 {
                    assert_eq!(t.stick_probability, 0.0, "σ[{j}] = {value}");
                }
            }
        }
    }
}

/// Issue 7, defect 2: the stick probability rose with huge noise (paper
/// double, σ_timing 0.1 s → 4 %, 5 s → 77 %, 1e6 s → 100 %). Each of the
/// five standard deviations alone (the others 0) is swept over six decades
/// on the same samples at the paper-double baseline target.
///
/// Non-increasing does not hold exactly sample by sample: along one
/// sample's ray the perturbed lean can leave the window and re-enter it (or
/// another interval of the perturbed window), and for `Icm` the clamp to the
/// body's range stops the perturbation at `Imin`/`Imax`. So the check is the
/// paired one the planner itself uses: no larger σ sticks significantly
/// more often (McNemar, 3 standard errors) than any smaller one. The old
/// code fails it by tens of standard errors. At the top of each sweep the
/// limit is checked too: for timing, `H`, `vx0`, `vy0`, ≥ 10⁴ times the
/// window's sensitivity, under 1 % sticks; for `Icm` every draw is clamped
/// to an end of the body's range, half to `Imax` (the target's own shape,
/// where it sticks) and half to `Imin`, so the probability is ½ (1 + stick
/// at `Imin`) to 4 binomial standard errors.
#[test]
fn stick_probability_does_not_rise_with_noise() {
    let zero = Uncertainty {
        touchdown_timing_s: 0.0,
        icm_kg_m2: 0.0,
        angular_momentum_rel: 0.0,
        vx0_m_s: 0.0,
        vy0_m_s: 0.0,
    };
    let mut base = paper("paper-double");
    base.uncertainty = zero;
    let s = settings(20_000);
    let samples = Samples::new(s.seed, s.samples);
    let planned = plan(&paper("paper-double"), &s);
    let t = planned.baseline.expect("baseline");
    let h = t.angular_momentum_kg_m2_s;
    // Lowest σ of each sweep: timing 1 ms, Icm 0.01 kg m², H 0.1 %, vx0
    // 1 cm/s, vy0 10 cm/s (the window is about ten times less sensitive to
    // vy0 than to vx0, so its sweep starts a decade higher to end as far
    // beyond the window's reach as the others).
    let lowest = [1e-3, 1e-2, 1e-3, 1e-2, 1e-1];
    for (j, lo) in lowest.into_iter().enumerate() {
        let sweep: Vec<Vec<bool>> = (0..=6)
            .map(|k| {
                let p = with_sigma(&base, j, lo * 10f64.powi(k));
                outcomes_at(&p, &s, &samples, t.theta0_rad, t.icm_kg_m2, h)
            })
            .collect();
        let probs: Vec<f64> = sweep
            .iter()
            .map(|o| count(o) as f64 / s.samples as f64)
            .collect();
        eprintln!("σ[{j}] from {lo} over six decades: {probs:?}");
        for a in 0..sweep.len() {
            for b in a + 1..sweep.len() {
                assert!(
                    !significantly_better(&sweep[b], &sweep[a]),
                    "σ[{j}]: {} × 10^{b} sticks significantly more than × 10^{a}: {probs:?}",
                    lo
                );
            }
        }
        let top = probs[6];
        if j == 1 {
            let g = &base.gymnast;
            let td = landing::model::Touchdown::new(
                &base,
                s.rule,
                g.inertia_min_kg_m2,
                h / g.inertia_min_kg_m2,
            );
            let at_min = td.margin(t.theta0_rad, None).margin_j > 0.0;
            let expect = 0.5 * (1.0 + if at_min { 1.0 } else { 0.0 });
            let se = (0.25 / s.samples as f64).sqrt();
            assert!(
                (top - expect).abs() < 4.0 * se,
                "Icm limit {top} vs {expect}"
            );
        } else {
            assert!(top < 0.01, "σ[{j}] at the top of the sweep sticks {top}");
        }
    }
}

/// Random problems around the paper data: the gymnast and dismount scaled
/// by seeded factors, random uncertainty levels; a quarter each with fixed
/// `H`, free `H` (`angular_momentum_range_kg_m2_s`), and each of those with
/// a `[strategy] touchdown_icm_range_kg_m2`.
fn random_problems(n: usize, seed: u64) -> Vec<Problem> {
    let mut rng = Rng::new(seed);
    (0..n)
        .map(|k| {
            let mut p = paper(if k % 2 == 0 {
                "paper-single"
            } else {
                "paper-double"
            });
            let mut f = |lo: f64, hi: f64| lo + (hi - lo) * rng.uniform();
            p.name = format!("random-{k}");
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
            if (k / 2) % 2 == 1 {
                let h = p.dismount.angular_momentum_kg_m2_s;
                let (lo, hi) = (h * f(0.85, 0.98), h * f(1.02, 1.15));
                p.dismount.angular_momentum_range_kg_m2_s = Some([lo, hi]);
                p.dismount.angular_momentum_kg_m2_s = 0.5 * (lo + hi);
            }
            if (k / 4) % 2 == 1 {
                let (imin, imax) = (p.gymnast.inertia_min_kg_m2, p.gymnast.inertia_max_kg_m2);
                let a = imin + (imax - imin) * f(0.0, 0.6);
                let b = a + (imax - a) * f(0.3, 1.0);
                p.strategy.touchdown_icm_range_kg_m2 = Some([a, b]);
            }
            p
        })
        .collect()
}

/// Issue 7, defects 3 and 4: on 13 of 60 random problems the conic and
/// sampled radius disagreed (2.566 vs 0.176), on some free-H problems with
/// a strategy the radius was "∞", and the `robust_radius` optimum scored
/// 0.024 against the stick target's 1.047. On 56 random problems (a
/// quarter of each kind): every radius finite, conic within 1 % of sampled
/// (the tolerance the issue sets; the sampled radius is an upper bound
/// from 256 rays, the conic one a local minimum, so agreement says the
/// design point is the nearest boundary point those rays find), and the
/// robust-radius target's radius at least every other target's.
#[test]
fn random_problems_conic_and_sampled_radius_agree() {
    let mut worst: f64 = 0.0;
    let mut checked = 0;
    for p in random_problems(56, 2027) {
        let planned = plan(&p, &settings(400));
        assert!(!planned.targets.is_empty(), "{}: no target", p.name);
        for t in planned.targets.iter().chain(&planned.baseline) {
            let (c, s) = match (&t.robust_radius, &t.robust_radius_sampled) {
                (Radius::Finite { sigma: c }, Radius::Finite { sigma: s }) => (*c, *s),
                other => panic!("{}: radius not finite: {other:?} at {t:?}", p.name),
            };
            assert!(
                (c - s).abs() <= 0.01 * c,
                "{}: conic {c} vs sampled {s} at {t:?}",
                p.name
            );
            worst = worst.max((c - s).abs() / c);
            checked += 1;
        }
        let robust = planned
            .targets
            .iter()
            .find(|t| t.optimises == Some(Objective::RobustRadius))
            .expect("a robust-radius target");
        for t in &planned.targets {
            assert!(
                robust.robust_radius.score() >= t.robust_radius.score(),
                "{}: robust-radius optimum {:?} below {:?} of {:?}",
                p.name,
                robust.robust_radius,
                t.robust_radius,
                t.optimises
            );
            // And the one ranking rule agrees.
            assert_ne!(
                compare_targets(Objective::RobustRadius, t, robust),
                std::cmp::Ordering::Less,
                "{}",
                p.name
            );
        }
    }
    eprintln!("{checked} radii, largest relative gap conic vs sampled: {worst:.2e}");
}

/// The planner's Monte Carlo caches the perturbed bodies per `(Icm, H)`;
/// its counts must be those of evaluating every sample from scratch on the
/// nonlinear model. On both paper problems (10⁵ samples, the default) and
/// four random ones: every reported target's and the baseline's stick
/// probability equals the brute-force count exactly, and the cached path
/// gives the same outcome vector as brute force at several leans, spread
/// over the window and within 1e-9…5e-4 rad of each other (where most
/// samples are judged from a neighbouring lean's solve, docs/model.md §6.7).
#[test]
fn cached_monte_carlo_counts_equal_brute_force() {
    let mut problems = vec![paper("paper-single"), paper("paper-double")];
    problems.extend(random_problems(8, 99).into_iter().skip(2).step_by(2));
    for (k, p) in problems.iter().enumerate() {
        let s = settings(if k < 2 { 100_000 } else { 5_000 });
        let samples = Samples::new(s.seed, s.samples);
        let planned = plan(p, &s);
        for t in planned.targets.iter().chain(&planned.baseline) {
            let brute = outcomes_at(
                p,
                &s,
                &samples,
                t.theta0_rad,
                t.icm_kg_m2,
                t.angular_momentum_kg_m2_s,
            );
            assert_eq!(
                count(&brute) as f64 / s.samples as f64,
                t.stick_probability,
                "{}: {t:?}",
                p.name
            );
            // Spread over the window, and close together (within
            // `outcome_near`'s reach, where a lean is judged from its
            // neighbour's solve).
            let mut leans: Vec<f64> = (-2..=2)
                .map(|j| t.theta0_rad + 0.3 * j as f64 * t.margin_rad)
                .collect();
            leans.extend([1e-9, -1e-6, 1e-5, -1e-4, 5e-4].map(|d| t.theta0_rad + d));
            let cached = outcomes_at_leans(
                p,
                &s,
                &samples,
                &leans,
                t.icm_kg_m2,
                t.angular_momentum_kg_m2_s,
            );
            for (theta0, out) in leans.iter().zip(&cached) {
                let brute = outcomes_at(
                    p,
                    &s,
                    &samples,
                    *theta0,
                    t.icm_kg_m2,
                    t.angular_momentum_kg_m2_s,
                );
                assert!(brute == *out, "{}: θ0 {theta0}", p.name);
            }
        }
    }
}

/// Issue 7, defect 8 (planner side): a window interval cut by the `θ0`
/// search bound is never recommended, nor the baseline or on the Pareto
/// front. With the search started at −0.08 rad the paper double's windows
/// (−7.7°…−3.1° at `Imax`, moving to −18°…−12.8° at `Imin`) are all cut
/// there or lie wholly below it, so there is no target at all; the old
/// planner recommended the cut interval.
#[test]
fn cut_windows_give_no_target() {
    let p = paper("paper-double");
    let mut s = settings(1_000);
    s.window = WindowSettings {
        theta0_lo_rad: -0.08,
        ..WindowSettings::default()
    };
    let w = landing::window::window(
        &landing::model::Touchdown::new(
            &p,
            s.rule,
            p.gymnast.inertia_max_kg_m2,
            p.dismount.angular_momentum_kg_m2_s / p.gymnast.inertia_max_kg_m2,
        ),
        &s.window,
    );
    assert!(w.intervals.iter().any(|iv| iv.is_cut()), "{w:?}");
    let planned = plan(&p, &s);
    assert!(planned.targets.is_empty(), "{:?}", planned.targets);
    assert!(planned.baseline.is_none());
    assert!(planned.pareto.is_empty());
}

/// Issue 7, defect 3, as the user sees it: a radius that is not a number
/// is said in words in the table, the JSON and the CSV, never as `∞`,
/// `inf` or `null`. With nothing uncertain (every σ 0) no perturbation
/// exists, so every radius is `unbounded`; with a standard deviation that
/// is not finite (refused in problem files, possible through the library)
/// every radius is `failed` with its reason.
#[test]
fn unbounded_and_failed_radii_are_said_in_words() {
    use landing::output::{json, plan_csv, plan_table};
    let base = paper("paper-double");
    let imax = base.gymnast.inertia_max_kg_m2;
    let mut certain = base.clone();
    certain.uncertainty = Uncertainty {
        touchdown_timing_s: 0.0,
        icm_kg_m2: 0.0,
        angular_momentum_rel: 0.0,
        vx0_m_s: 0.0,
        vy0_m_s: 0.0,
    };
    let failing = with_sigma(&base, 3, f64::NAN);
    for (problem, word) in [(certain, "unbounded"), (failing, "failed")] {
        let p = plan(&problem, &settings(500));
        assert!(!p.targets.is_empty(), "{word}: a target");
        for t in p.targets.iter().chain(&p.baseline) {
            assert_eq!(t.robust_radius.label(), word);
            assert_eq!(t.robust_radius_sampled.label(), word);
        }
        let table = plan_table(&p, imax);
        assert!(
            table.contains(word) && !table.contains('∞') && !table.contains("inf "),
            "{table}"
        );
        let j: serde_json::Value = serde_json::from_str(&json(&p)).expect("json");
        let r = &j["targets"][0]["robust_radius"];
        assert_eq!(r["status"], word, "{r}");
        assert!(r.get("sigma").is_none_or(|s| !s.is_null()), "{r}");
        if word == "failed" {
            assert!(
                r["reason"]
                    .as_str()
                    .is_some_and(|s| s.contains("not finite")),
                "{r}"
            );
        }
        let csv = plan_csv(std::slice::from_ref(&p));
        assert!(csv.contains(word) && !csv.contains("inf"), "{csv}");
    }
}

/// Failed radii (conic or sampled) and targets (with the baseline) of the
/// plans of `problems` at 400 samples, each failure printed with its
/// reason; every pair of finite radii also agrees to 0.5 % (the planner's
/// own restart threshold, docs/model.md §6.5).
fn failed_radii(problems: &[Problem]) -> (usize, usize) {
    let (mut failed, mut targets) = (0, 0);
    for p in problems {
        let planned = plan(p, &settings(400));
        for t in planned.targets.iter().chain(&planned.baseline) {
            targets += 1;
            for r in [&t.robust_radius, &t.robust_radius_sampled] {
                if let Radius::Failed { reason } = r {
                    failed += 1;
                    eprintln!("{}: {reason} at {t:?}", p.name);
                }
            }
            if let (Some(c), Some(s)) = (t.robust_radius.sigma(), t.robust_radius_sampled.sigma()) {
                assert!(
                    (c - s).abs() <= 0.005 * c,
                    "{}: conic {c} vs sampled {s}",
                    p.name
                );
            }
        }
    }
    (failed, targets)
}

/// Issue 23, item 13: on random problems the design-point loop failed to
/// converge for some targets at an end of the inertia range, where the
/// clamp of `Icm'` puts a kink in the boundary (at `Icm = Imax` the face
/// `u₁ = 0`: beyond it the perturbed body is the same), and the conic
/// radius was `Failed`. On the 300 problems of seed 2 (1,500 targets and
/// baselines) the old code failed 2 radii (one choice, the stick and the
/// time target: "stopped at 1.439 σ, beyond a sampled ray's first fall at
/// 1.396 σ"), above the 1 per 1,000 targets this asserts; now none fails.
#[test]
fn random_problems_fail_at_most_one_radius_per_thousand_targets() {
    let (failed, targets) = failed_radii(&random_problems(300, 2));
    eprintln!("{failed} failed radii in {targets} targets");
    assert!(targets >= 1_000, "only {targets} targets");
    assert!(
        failed * 1_000 <= targets,
        "{failed} failed radii in {targets} targets"
    );
}

/// The same on 20,000 targets: seeds 1–5 of the generator (400 problems
/// each), as generated and with wider spreads (σ_Icm up to 2 kg m², the
/// others 0.5–3 times the generator's). The old code failed 14 radii (4 as
/// generated, 10 wide: "did not converge in 40 steps" or "stopped at … σ,
/// beyond a sampled ray's first fall"), under this bound but not under the
/// 1,500-target test's above; now none.
#[test]
#[ignore = "about 4 minutes in release on one core: cargo test --release -- --ignored"]
fn random_problems_fail_at_most_one_radius_per_thousand_targets_many() {
    let (mut failed, mut targets) = (0, 0);
    for seed in 1..=5 {
        for wide in [false, true] {
            let mut rng = Rng::new(seed ^ 77);
            let mut problems = random_problems(400, seed);
            if wide {
                for p in &mut problems {
                    let mut f = |lo: f64, hi: f64| lo + (hi - lo) * rng.uniform();
                    let u = &mut p.uncertainty;
                    u.touchdown_timing_s *= f(0.5, 3.0);
                    u.icm_kg_m2 = f(0.0, 2.0);
                    u.angular_momentum_rel *= f(0.5, 3.0);
                    u.vx0_m_s *= f(0.5, 3.0);
                    u.vy0_m_s *= f(0.5, 3.0);
                }
            }
            let (f, t) = failed_radii(&problems);
            eprintln!("seed {seed}, wide {wide}: {f} failed radii in {t} targets");
            failed += f;
            targets += t;
        }
    }
    assert!(
        failed * 1_000 <= targets,
        "{failed} failed radii in {targets} targets"
    );
}

/// Issue 23, item 13, the case itself: problem 282 of seed 2 of the
/// generator (a paper single, free `H`, no strategy), whose stick and
/// time targets touch down at `Imax`. The old loop did not converge from
/// any start towards the lower boundary, whose design point lies on the
/// clamp's face `u₁ = 0`, and the conic radius failed ("stopped at 1.439 σ,
/// beyond a sampled ray's first fall at 1.396 σ"). Now every radius is
/// finite, each conic radius agrees with its sampled one to 0.5 % (the
/// restart threshold), and at the stick target it is below that fall (the
/// fall proves the true radius at most 1.396 σ; the design point found is
/// at 1.271 σ, on the face).
#[test]
fn a_design_point_on_the_inertia_clamp_converges() {
    let mut p = paper("paper-single");
    p.name = "issue 23 item 13".to_string();
    p.gymnast.mass_kg = 58.43424106461721;
    p.gymnast.toe_m = 0.17921640614431514;
    p.gymnast.heel_m = 0.04234678243591647;
    p.dismount.angular_momentum_kg_m2_s = 62.26292641008331;
    p.dismount.angular_momentum_range_kg_m2_s = Some([57.49880238397588, 67.02705043619075]);
    p.dismount.vx0_m_s = 1.5179028101538314;
    p.dismount.vy0_m_s = -6.870672420718971;
    p.uncertainty = Uncertainty {
        touchdown_timing_s: 0.0055092780295054634,
        icm_kg_m2: 0.1632772224852589,
        angular_momentum_rel: 0.002095998588166484,
        vx0_m_s: 0.11660675980836387,
        vy0_m_s: 0.14277131325614462,
    };
    let planned = plan(&p, &settings(400));
    let imax = p.gymnast.inertia_max_kg_m2;
    let stick = planned
        .targets
        .iter()
        .find(|t| t.optimises == Some(Objective::StickProbability))
        .expect("a stick target");
    // At the range's end exactly (the search's bound), where the face is.
    assert!((stick.icm_kg_m2 - imax).abs() <= 1e-12 * imax, "{stick:?}");
    for t in planned.targets.iter().chain(&planned.baseline) {
        let (c, s) = match (&t.robust_radius, &t.robust_radius_sampled) {
            (Radius::Finite { sigma: c }, Radius::Finite { sigma: s }) => (*c, *s),
            other => panic!("radius not finite: {other:?} at {t:?}"),
        };
        assert!(
            (c - s).abs() <= 0.005 * c,
            "conic {c} vs sampled {s} at {t:?}"
        );
    }
    let c = stick.robust_radius.sigma().expect("finite");
    assert!(c < 1.396, "conic radius {c} beyond the old sampled fall");
}
