//! The 1000-ω0 landing band of `paper-double` (README.md, "Speed").
use criterion::{criterion_group, criterion_main, Criterion};
use landing::window::{band, WindowSettings};
use landing::{BalanceRule, Problem};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let problem = Problem::builtin("paper-double").expect("built in");
    let settings = WindowSettings::default();
    let mut group = c.benchmark_group("band");
    group.sample_size(20);
    for rule in [BalanceRule::Capture, BalanceRule::Paper] {
        group.bench_function(format!("paper-double/1000/{}", rule.as_str()), |b| {
            b.iter(|| band(black_box(&problem), rule, 1000, &settings))
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
