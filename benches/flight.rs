//! Cost of one flight to touchdown (one opening) and of a flight plus its
//! landing, on the floor double back tuck example of `problems/flight/`
//! (paper gymnast, de Leva female 1.71 m, 72.5227 kg); and of setting up a
//! `Flight` (the two transition quadratures) and one opening window; and a
//! full flight-coupled plan with 100000 samples, every sample flown, on
//! each example of `problems/flight/` (both cores, as `landing plan`).
use criterion::{criterion_group, criterion_main, Criterion};
use landing::body::{Body, Sex, Shape};
use landing::flight::{Flight, LandingSettings, OpeningSearch, Takeoff, Technique};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let body = Body::de_leva(Sex::Female, 72.5227, 1.71).expect("paper gymnast");
    let technique = Technique {
        takeoff_shape: Shape::new(0.0, 0.0, 3.1),
        flight_shape: Shape::new(2.4, 2.4, 0.4),
        tuck_duration_s: 0.15,
        landing_shape: Shape::STRAIGHT,
        opening_duration_s: 0.15,
    };
    let takeoff = Takeoff {
        cm_height_m: 1.05,
        vx_m_s: 0.6,
        vy_m_s: 4.6,
        angular_momentum_kg_m2_s: 73.3,
        trunk_angle_rad: 0.345,
        somersaults: 2,
    };
    let flight = Flight::new(&body, &technique, 9.81).expect("valid");
    eprintln!(
        "quadrature panels (tuck, opening): {:?}",
        flight.quadrature_panels()
    );
    let settings = LandingSettings::PAPER;
    c.bench_function("flight/setup", |b| {
        b.iter(|| Flight::new(black_box(&body), &technique, 9.81))
    });
    c.bench_function("flight/fly", |b| {
        b.iter(|| flight.fly_unchecked(black_box(&takeoff), black_box(0.62)))
    });
    // Monte Carlo-like: a different take-off every call.
    let mut k = 0u32;
    c.bench_function("flight/fly_and_land/varied", |b| {
        b.iter(|| {
            k = k.wrapping_add(1);
            let u = f64::from(k % 97) / 97.0 - 0.5;
            let t = Takeoff {
                angular_momentum_kg_m2_s: 73.3 * (1.0 + 0.04 * u),
                vy_m_s: 4.6 + 0.1 * u,
                ..takeoff
            };
            flight.fly_and_land_unchecked(black_box(&t), 0.62 + 0.01 * u, &settings)
        })
    });
    let mut group = c.benchmark_group("flight/opening_window");
    group.sample_size(20);
    group.bench_function("floor-double-back-tuck/0.15-1.12", |b| {
        b.iter(|| flight.opening_window(&takeoff, &settings, &OpeningSearch::new(0.15, 1.12)))
    });
    group.finish();

    let mut group = c.benchmark_group("flight_plan");
    group.sample_size(10);
    let settings = landing::plan::PlanSettings::new(landing::BalanceRule::Capture);
    for name in [
        "floor-double-back-tuck",
        "bar-double-layout",
        "beam-back-tuck",
        "floor-front-tuck",
    ] {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("problems/flight")
            .join(format!("{name}.toml"));
        let problem = landing::Problem::from_file(&path).expect("example problem");
        let plan = landing::plan::flight::plan_flight(&problem, &settings).expect("flight plan");
        eprintln!("{name}: {} flights per plan", plan.flights);
        group.bench_function(format!("{name}/100000"), |b| {
            b.iter(|| landing::plan::flight::plan_flight(black_box(&problem), &settings))
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
