//! One full FCC step (FDD, identification, reconfiguration, loops, NDI, distribution) on the
//! recorded closed-loop flight of `mps2/recording.bin`, whose left inner aileron sticks at
//! 1.2 s, so the steps measured include the isolation and reconfiguration.
//!
//! `cargo bench -p fcc --bench fcc_step` gives criterion's median; the same run prints the
//! worst single step over the recording. With `FCC_STEPS=N` it only runs N steps of the
//! recording and exits, for `valgrind --tool=callgrind` (instructions per step).

#![allow(
    clippy::indexing_slicing,
    clippy::arithmetic_side_effects,
    clippy::panic
)]

use criterion::{criterion_group, Criterion};
use fcc::replay::{Record, RECORD_BYTES};
use fcc::time::Instant;
use fcc::{FccConfig, FccInputs, FlightControlComputer};
use std::hint::black_box;

static RECORDING: &[u8] = include_bytes!("../mps2/recording.bin");

fn records() -> Vec<FccInputs> {
    RECORDING
        .chunks_exact(RECORD_BYTES)
        .map(|c| {
            Record::decode(c)
                .unwrap_or_else(|| panic!("bad record"))
                .inputs
        })
        .collect()
}

fn computer() -> FlightControlComputer {
    FlightControlComputer::new(&FccConfig::standard(100)).unwrap_or_else(|e| panic!("{e:?}"))
}

fn fcc_step(c: &mut Criterion) {
    let inputs = records();
    // Worst case: every step of the recording timed on its own over 20 runs. The largest
    // raw time includes the OS preempting the process on a shared machine; the largest of
    // each cycle's fastest time over the runs is the cost of the costliest step itself.
    let mut fastest = vec![std::time::Duration::MAX; inputs.len()];
    let mut raw_worst = std::time::Duration::ZERO;
    for _ in 0..20 {
        let mut fcc = computer();
        for (k, input) in inputs.iter().enumerate() {
            let start = std::time::Instant::now();
            black_box(fcc.step(Instant::of_step(k as u64, 10_000), black_box(input)));
            let took = start.elapsed();
            fastest[k] = fastest[k].min(took);
            raw_worst = raw_worst.max(took);
        }
    }
    let (worst_at, worst) = fastest
        .iter()
        .enumerate()
        .max_by_key(|(_, d)| **d)
        .map(|(k, d)| (k, *d))
        .unwrap_or_default();
    let mut fcc = computer();
    for (k, input) in inputs.iter().enumerate() {
        fcc.step(Instant::of_step(k as u64, 10_000), input);
    }
    let channel = fcc.outputs().status.reconfiguration[fcc::inputs::Input::AileronInnerLeft];
    println!(
        "reconfiguration: excluded at {:?}, compensated at {:?}",
        channel.excluded_at.map(|t| t.as_secs_f64()),
        channel.compensated_at.map(|t| t.as_secs_f64())
    );
    println!("fcc_step worst step: {worst:?} at cycle {worst_at} (raw worst incl. preemption {raw_worst:?})");

    c.bench_function("fcc_step", |b| {
        let mut fcc = computer();
        let mut k = 0_usize;
        b.iter(|| {
            let input = &inputs[k % inputs.len()];
            black_box(fcc.step(Instant::of_step(k as u64, 10_000), black_box(input)));
            k += 1;
            if k % inputs.len() == 0 {
                fcc = computer();
            }
        });
    });
}

criterion_group!(benches, fcc_step);

fn main() {
    if let Some(steps) = std::env::var("FCC_STEPS")
        .ok()
        .and_then(|s| s.parse::<usize>().ok())
    {
        let inputs = records();
        let mut fcc = computer();
        for k in 0..steps {
            black_box(fcc.step(
                Instant::of_step(k as u64, 10_000),
                &inputs[k % inputs.len()],
            ));
        }
        return;
    }
    benches();
    Criterion::default().configure_from_args().final_summary();
}
