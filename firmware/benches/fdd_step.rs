//! One FDD cycle (observe + commit) over the 20 surface channels, with identification running.
//!
//! `cargo bench -p fcc --bench fdd_step`. Two cases: a healthy bank, and a bank in which one
//! surface is stuck, so that its identifier collects and evaluates its window. Inputs are
//! precomputed and system construction is not timed; criterion reports the time per step.

// A measurement harness, not the control path: the core's no-panic lints do not apply.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, BatchSize, Criterion};
use fcc::fdd::residual::InputNonlinearity;
use fcc::fdd::{FddConfig, FddSystem};
use fcc::inputs::{Input, PerInput};
use fcc::time::Instant;

/// Steps per timed run: the stuck channel is confident after one 1 s window and one
/// re-evaluation (108 steps), so 105 steps keep it identifying throughout.
const RUN: usize = 105;

fn surfaces_only() -> FddConfig {
    let mut config = FddConfig::standard(0.01);
    config.channels.retain(|c| c.input.is_surface());
    config
}

/// Commands and measured positions of healthy first-order actuators, and of one stuck one.
fn recording(stuck: Option<Input>) -> Vec<(PerInput<f32>, PerInput<f32>)> {
    let mut positions = PerInput::splat(0f32);
    // The simulated actuators obey the same limits as the FDD's models: healthy means healthy.
    let mut limits: Vec<InputNonlinearity> = Input::ALL
        .iter()
        .map(|i| InputNonlinearity::new(i.actuator(), 0.01))
        .collect();
    let mut out = Vec::with_capacity(RUN);
    for k in 0..RUN {
        let t = k as f32 * 0.01;
        let mut commands = PerInput::splat(0f32);
        for (n, c) in commands.iter_mut().enumerate() {
            let spec = Input::ALL[n].actuator();
            *c = 0.5 * (spec.min + spec.max)
                + 0.2 * (spec.max - spec.min) * (0.7 * t + n as f32).sin();
        }
        let mut measured = positions;
        if let Some(input) = stuck {
            measured[input] = 0.05;
        }
        out.push((commands, measured));
        for (n, (p, command)) in positions.iter_mut().zip(commands).enumerate() {
            let a = (-0.01 / Input::ALL[n].actuator().tau_s).exp();
            *p = a * *p + (1.0 - a) * limits[n].apply(command);
        }
    }
    out
}

fn bench(c: &mut Criterion) {
    let config = surfaces_only();
    let mut group = c.benchmark_group("fdd");
    // One element = one FCC step, so criterion reports time per step.
    group.throughput(criterion::Throughput::Elements(RUN as u64));
    for (name, stuck) in [
        ("step_20_surfaces_healthy", None),
        (
            "step_20_surfaces_one_identifying",
            Some(Input::AileronInnerLeft),
        ),
    ] {
        let data = recording(stuck);
        group.bench_function(name, |b| {
            // A fresh system each batch (not timed), then RUN steps: the stuck channel is
            // detected at the first step and identifying for all of them.
            b.iter_batched_ref(
                || FddSystem::new(&config).unwrap(),
                |fdd| {
                    for (k, (commands, measured)) in data.iter().enumerate() {
                        let now = Instant::of_step(k as u64, 10_000);
                        black_box(fdd.observe(now, black_box(measured)));
                        fdd.commit(black_box(commands));
                    }
                },
                BatchSize::LargeInput,
            )
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
