//! A full plan with 100000 Monte Carlo samples on each paper dismount
//! (README.md, "Speed"). Uses all cores (rayon), as `landing plan` does.
use criterion::{criterion_group, criterion_main, Criterion};
use landing::plan::{plan, PlanSettings};
use landing::{BalanceRule, Problem};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let settings = PlanSettings::new(BalanceRule::Capture);
    let mut group = c.benchmark_group("plan");
    group.sample_size(10);
    for name in ["paper-single", "paper-double"] {
        let problem = Problem::builtin(name).expect("built in");
        group.bench_function(format!("{name}/100000"), |b| {
            b.iter(|| plan(black_box(&problem), &settings))
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
