//! Cost of one plant step (1 kHz, RK4, four elastic modes, moderate turbulence) and of one
//! FCC period (ten steps and a sensor reading; two at 200 Hz, the scenarios' default).
//!
//! `cargo bench -p ftc-host --bench plant`

use criterion::{criterion_group, criterion_main, Criterion};
use ftc_host::plant::{Plant, PlantConfig, TrimConditions};
use ftc_scenario::TurbulenceSeverity;
use std::hint::black_box;

fn plant(rate_hz: f64) -> (Plant, [f64; 24]) {
    let conditions = TrimConditions::new(10_000.0, 240.0);
    let Ok(mut config) = PlantConfig::trimmed(&conditions, 1) else {
        panic!("the benchmark condition trims");
    };
    config.environment.turbulence = TurbulenceSeverity::Moderate;
    config.plant_rate_hz = rate_hz;
    let commands = config.initial.inputs;
    let Ok(plant) = Plant::new(config) else {
        panic!("the benchmark plant builds");
    };
    (plant, commands)
}

fn bench(c: &mut Criterion) {
    let (mut p, commands) = plant(1000.0);
    c.bench_function("plant_step_1khz", |b| {
        b.iter(|| p.step(black_box(&commands)))
    });
    let (mut p, commands) = plant(1000.0);
    c.bench_function("fcc_period_10_steps_and_sensors", |b| {
        b.iter(|| {
            p.advance(0.01, black_box(&commands));
            black_box(p.sensors())
        })
    });
    let (mut p, commands) = plant(500.0);
    c.bench_function("fcc_period_500hz_5_steps_and_sensors", |b| {
        b.iter(|| {
            p.advance(0.01, black_box(&commands));
            black_box(p.sensors())
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
