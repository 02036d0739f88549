//! Shared helpers of the end-to-end tests.

use std::path::PathBuf;

/// The path of the workspace's binary `name` (`ftc`, `fcc-hil`), built in this test's profile
/// into this test's target directory.
///
/// The two HIL binaries live in two packages, so no test has both as `CARGO_BIN_EXE_*`; a
/// test of a session between them finds them beside its own executable
/// (`target/<profile>/deps/..`). `cargo test --workspace` builds both before any test runs
/// (each package has integration tests, for which cargo builds its binaries); a test run
/// alone needs `cargo build --bins` of the same profile first, and says so.
pub fn binary(name: &str) -> PathBuf {
    let exe = std::env::current_exe().expect("the test's own path");
    let profile_dir = exe
        .parent()
        .and_then(|deps| deps.parent())
        .expect("a test runs from target/<profile>/deps");
    let path = profile_dir.join(name);
    assert!(
        path.is_file(),
        "{} is not built: run `cargo test --workspace` (or `cargo build --bins` in this \
         profile) first",
        path.display()
    );
    path
}

/// Three flight conditions as a scenario's `[initial]` lines: cruise, low altitude and speed
/// with flaps (an approach), high altitude.
pub const FLIGHT_CONDITIONS: [(&str, &str); 3] = [
    ("cruise", "altitude_m = 10000.0\nairspeed_mps = 240.0"),
    (
        "approach",
        "altitude_m = 1500.0\nairspeed_mps = 130.0\nflaps_deg = 20.0",
    ),
    ("high", "altitude_m = 12000.0\nairspeed_mps = 250.0"),
];
