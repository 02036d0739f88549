//! Runs N FDD steps over the 20 surface channels, for instruction counting:
//! `valgrind --tool=callgrind target/release/examples/fdd_steps N MODE`, MODE one of `healthy`,
//! `faulty` (the inner left aileron sticks for 1.05 s of every 2 s, so that it is detected,
//! identified against a window that mixes stuck and free motion, and cleared, over and over:
//! the identifier's worst case) and `baseline`.
//! The instructions per step are the difference between two runs of different N, divided by
//! the difference in N, so start-up and construction cancel out; `baseline` runs the same loop
//! without the FDD, to subtract the cost of making the inputs.

// A measurement harness, not the control path: the core's no-panic lints do not apply.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]

use std::hint::black_box;

use fcc::fdd::residual::InputNonlinearity;
use fcc::fdd::{FddConfig, FddSystem};
use fcc::inputs::{Input, PerInput};
use fcc::time::Instant;

fn main() {
    let steps: u64 = std::env::args()
        .nth(1)
        .and_then(|n| n.parse().ok())
        .unwrap_or(10_000);
    let mut config = FddConfig::standard(0.01);
    config.channels.retain(|c| c.input.is_surface());
    let mode = std::env::args().nth(2).unwrap_or_else(|| "faulty".into());
    let baseline = mode == "baseline";
    let faulty = mode == "faulty";
    let mut fdd = FddSystem::new(&config).expect("the standard configuration is valid");
    let mut positions = PerInput::splat(0f32);
    // The simulated actuators obey the same limits as the FDD's models: healthy means healthy.
    let mut limits: Vec<InputNonlinearity> = Input::ALL
        .iter()
        .map(|i| InputNonlinearity::new(i.actuator(), 0.01))
        .collect();
    for k in 0..steps {
        let t = k as f32 * 0.01;
        let mut commands = PerInput::splat(0f32);
        for (n, c) in commands.iter_mut().enumerate() {
            let spec = Input::ALL[n].actuator();
            *c = 0.5 * (spec.min + spec.max)
                + 0.2 * (spec.max - spec.min) * (0.7 * t + n as f32).sin();
        }
        let mut measured = positions;
        // Stuck for 1.05 s of every 2 s: detected, identifying, cleared, again.
        if faulty && k % 200 < 105 {
            measured[Input::AileronInnerLeft] = 0.05;
        }
        if baseline {
            black_box((&measured, &commands));
        } else {
            black_box(fdd.observe(Instant::of_step(k, 10_000), black_box(&measured)));
            fdd.commit(black_box(&commands));
        }
        for (n, (p, command)) in positions.iter_mut().zip(commands).enumerate() {
            let a = (-0.01 / Input::ALL[n].actuator().tau_s).exp();
            *p = a * *p + (1.0 - a) * limits[n].apply(command);
        }
    }
    let excluded = fdd.status().iter().filter(|s| s.state.excluded()).count();
    println!("{steps} steps; {excluded} channel(s) excluded at the end");
}
