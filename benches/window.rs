//! The 1000-ω0 landing band of `paper-double` (README.md, "Speed"), and of
//! `paper-gymnast`, whose r(Icm) is its body's touchdown line (issue 23,
//! item 3), beside the same band on that line's linearly interpolated table.
use criterion::{criterion_group, criterion_main, Criterion};
use landing::model::Touchdown;
use landing::window::{band, WindowSettings};
use landing::{BalanceRule, Problem};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let problem = Problem::builtin("paper-double").expect("built in");
    let settings = WindowSettings::default();
    // What bounds the cost: margin evaluations per window (README.md, "Speed").
    for rule in [BalanceRule::Capture, BalanceRule::Paper] {
        let windows = band(&problem, rule, 1000, &settings);
        let evals: u32 = windows.iter().map(|w| w.evaluations).sum();
        eprintln!(
            "paper-double, {} rule: {:.1} margin evaluations per window",
            rule.as_str(),
            f64::from(evals) / windows.len() as f64
        );
    }
    let mut group = c.benchmark_group("band");
    group.sample_size(20);
    for rule in [BalanceRule::Capture, BalanceRule::Paper] {
        group.bench_function(format!("paper-double/1000/{}", rule.as_str()), |b| {
            b.iter(|| band(black_box(&problem), rule, 1000, &settings))
        });
    }
    // A body problem: r(Icm) from the touchdown line (src/problem/line.rs),
    // and from its nodes interpolated linearly (the table before issue 23).
    let gymnast = Problem::builtin("paper-gymnast").expect("built in");
    let mut linear = gymnast.clone();
    linear.gymnast.line = None;
    for (name, p) in [
        ("paper-gymnast", &gymnast),
        ("paper-gymnast-linear-table", &linear),
    ] {
        group.bench_function(format!("{name}/1000/capture"), |b| {
            b.iter(|| band(black_box(p), BalanceRule::Capture, 1000, &settings))
        });
    }
    group.finish();

    // Cost per evaluation: one impact solve (cold, from the rigid-body
    // estimate) and the closed-form margin.
    let td = Touchdown::from_omega0(&problem, BalanceRule::Capture, 14.0);
    c.bench_function("margin/paper-double/cold", |b| {
        b.iter(|| td.margin(black_box(-0.2), None))
    });
    // Only the verdict, as the plan's Monte Carlo asks for it: the same
    // answer as `margin(θ0, None) > 0`, the cold solve cut short once the
    // margin's sign is certain.
    c.bench_function("margin/paper-double/cold-verdict", |b| {
        b.iter(|| td.balances(black_box(-0.2)))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
