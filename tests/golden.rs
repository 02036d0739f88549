//! Behaviour pinned: the `state_hash` of three scenarios against the values stored in
//! `tests/golden/state_hashes.txt`.
//!
//! The determinism test in `closed_loop.rs` flies a scenario twice and compares the runs with
//! each other, so a change of behaviour passes it unnoticed. These hashes catch it: every
//! final plant state and the last commands, to the bit. A commit that changes behaviour on
//! purpose updates the stored line and says why; the failure prints the new value.
//!
//! The three flights cover the demo (a stuck aileron in a turn, cruise), low speed with flaps
//! in moderate turbulence (a runaway elevator, a biased pitch-rate gyro, pilot inputs) and
//! cruise in severe turbulence (a discrete gust, an oscillating spoiler, an engine flame-out,
//! a position sensor gone silent).

use std::path::{Path, PathBuf};

use ftc_host::sim::{run_scenario, RunOptions};
use ftc_scenario::scenario;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// The stored (scenario, hash) lines.
fn stored() -> Vec<(String, u64)> {
    let text = std::fs::read_to_string(root().join("tests/golden/state_hashes.txt")).unwrap();
    text.lines()
        .filter(|line| !line.trim_start().starts_with('#') && !line.trim().is_empty())
        .map(|line| {
            let (path, hash) = line.split_once(' ').unwrap();
            (
                path.to_string(),
                u64::from_str_radix(hash.trim(), 16).unwrap(),
            )
        })
        .collect()
}

fn check(file: &str) {
    let (_, expected) = stored()
        .into_iter()
        .find(|(path, _)| path == file)
        .unwrap_or_else(|| panic!("{file} has no stored hash"));
    let loaded = scenario::load(&root().join(file)).unwrap();
    let summary = run_scenario(&loaded, &RunOptions::default())
        .unwrap()
        .summary;
    assert_eq!(
        summary.state_hash,
        format!("{expected:016x}"),
        "{file}: the behaviour changed; if on purpose, store `{file} {}` in \
         tests/golden/state_hashes.txt and say why in the commit",
        summary.state_hash
    );
}

#[test]
fn the_demo_flies_to_its_stored_state_hash() {
    check("scenarios/fig7-stuck-aileron.toml");
}

#[test]
fn the_approach_with_a_runaway_and_a_biased_gyro_flies_to_its_stored_state_hash() {
    check("tests/golden/approach-runaway-biased-gyro.toml");
}

#[test]
fn the_cruise_with_an_oscillation_a_flame_out_and_a_gust_flies_to_its_stored_state_hash() {
    check("tests/golden/cruise-oscillation-flameout-gust.toml");
}

#[test]
fn every_stored_line_names_a_scenario_that_exists() {
    let lines = stored();
    assert_eq!(lines.len(), 3);
    for (path, _) in lines {
        assert!(root().join(&path).is_file(), "{path}");
    }
}
