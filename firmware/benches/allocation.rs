//! One control allocation, by the redistributed pseudo-inverse and by WLS (active set), over
//! the 24 inputs at the cruise condition: nominal, and after the left inner aileron stuck at
//! 0.2 rad (its moment compensated). Each cycle's demand follows a slow manoeuvre (roll, pitch
//! and yaw sinusoids of different periods, at times beyond what the rate boxes allow), so the
//! working set changes as in flight and WLS warm-starts from the last cycle's.
//!
//! `cargo bench -p fcc --bench allocation` prints, per case, the median and the worst of each
//! cycle's fastest time over 20 runs of the sequence (the worst without the OS's preemption),
//! and the most iterations WLS took; criterion then gives its own medians.

#![allow(
    clippy::indexing_slicing,
    clippy::arithmetic_side_effects,
    clippy::panic
)]

use criterion::{criterion_group, Criterion};
use fcc::control::distribution::{Allocator, ControlDistribution, DistributionConfig, InputRole};
use fcc::control::effectiveness::{Effectiveness, FlightCondition, PITCH, ROLL, YAW};
use fcc::control::VirtualCommands;
use fcc::inputs::{Input, PerInput};
use std::hint::black_box;
use std::time::{Duration, Instant};

const TS: f32 = 0.01;
const CYCLES: usize = 1_000;

fn effectiveness() -> Effectiveness {
    let condition =
        FlightCondition::from_air_data(0.65, 6_096.0, 205.0).unwrap_or_else(|e| panic!("{e:?}"));
    Effectiveness::at(&condition)
}

fn roles(faulty: bool) -> PerInput<InputRole> {
    let mut roles = PerInput::splat(InputRole::NOMINAL);
    roles[Input::Stabilizer] = InputRole::Fixed {
        command: 0.0,
        position: Some(0.0),
    };
    if faulty {
        roles[Input::AileronInnerLeft] = InputRole::Fixed {
            command: 0.0,
            position: Some(0.2),
        };
    }
    roles
}

fn demands(b: &Effectiveness) -> Vec<VirtualCommands> {
    (0..CYCLES)
        .map(|k| {
            let t = k as f32 * TS;
            VirtualCommands {
                roll_nm: 0.015 * libm::sinf(0.9 * t) * b.row_unit[ROLL],
                pitch_nm: 0.05 * libm::sinf(0.5 * t + 1.0) * b.row_unit[PITCH],
                yaw_nm: 0.006 * libm::sinf(0.3 * t + 2.0) * b.row_unit[YAW],
                throttle_left: 0.6,
                throttle_right: 0.6,
                speed_brake_rad: 0.05,
            }
        })
        .collect()
}

fn distribution(allocator: Allocator) -> ControlDistribution {
    let mut start = PerInput::splat(0.0);
    for input in [
        Input::Throttle1,
        Input::Throttle2,
        Input::Throttle3,
        Input::Throttle4,
    ] {
        start[input] = 0.6;
    }
    ControlDistribution::new(DistributionConfig::default_for(TS), &start)
        .unwrap_or_else(|e| panic!("{e:?}"))
        .with_allocator(allocator)
}

/// Median, worst (with its cycle), worst after the first 10 cycles, most iterations.
fn timed(allocator: Allocator, faulty: bool) -> (Duration, (Duration, usize), Duration, u8) {
    let b = effectiveness();
    let roles = roles(faulty);
    let demands = demands(&b);
    let mut fastest = vec![Duration::MAX; CYCLES];
    let mut most = 0_u8;
    for _ in 0..20 {
        let mut dist = distribution(allocator);
        for (k, d) in demands.iter().enumerate() {
            let start = Instant::now();
            let out = black_box(dist.allocate(black_box(d), &b, &roles));
            fastest[k] = fastest[k].min(start.elapsed());
            most = most.max(out.passes);
        }
    }
    let worst = fastest
        .iter()
        .enumerate()
        .max_by_key(|(_, d)| **d)
        .map(|(k, d)| (*d, k))
        .unwrap_or_default();
    let settled = fastest[10..].iter().max().copied().unwrap_or_default();
    fastest.sort();
    (fastest[CYCLES / 2], worst, settled, most)
}

fn allocation(c: &mut Criterion) {
    let b = effectiveness();
    let demands = demands(&b);
    for (name, allocator) in [
        ("redistributed", Allocator::Redistributed),
        ("wls", Allocator::Wls),
    ] {
        for (case, faulty) in [("cruise", false), ("fault", true)] {
            let (median, (worst, at), settled, most) = timed(allocator, faulty);
            println!(
                "{name} {case}: median {median:?}, worst {worst:?} at cycle {at}, \
                 worst after cycle 10 {settled:?}, most passes/iterations {most}"
            );
            let roles = roles(faulty);
            c.bench_function(&format!("allocation_{name}_{case}"), |bench| {
                let mut dist = distribution(allocator);
                let mut k = 0_usize;
                bench.iter(|| {
                    black_box(dist.allocate(black_box(&demands[k % CYCLES]), &b, &roles));
                    k += 1;
                });
            });
        }
    }
}

criterion_group!(benches, allocation);

fn main() {
    benches();
    Criterion::default().configure_from_args().final_summary();
}
