//! `fcc-hil` as a user runs it: what it refuses, and how it ends when no aircraft answers.
//!
//! Sessions with the aircraft on the other end are in the workspace's `tests/hil_udp.rs`,
//! which finds this binary in the target directory (cargo builds it for these tests).

use std::net::UdpSocket;
use std::process::Command;

const SCENARIO: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../scenarios/fig7-stuck-aileron.toml"
);

fn fcc_hil() -> Command {
    Command::new(env!("CARGO_BIN_EXE_fcc-hil"))
}

#[test]
fn a_missing_scenario_or_a_half_given_bus_is_bad_input() {
    let missing = fcc_hil()
        .args(["--scenario", "/nonexistent/scenario.toml"])
        .args(["--udp", "127.0.0.1:0", "127.0.0.1:9"])
        .output()
        .unwrap();
    assert_eq!(missing.status.code(), Some(2), "{missing:?}");
    let half_bus = fcc_hil()
        .args(["--scenario", SCENARIO, "--udp", "127.0.0.1:0"])
        .output()
        .unwrap();
    assert_eq!(half_bus.status.code(), Some(2), "{half_bus:?}");
}

#[test]
fn with_no_aircraft_on_the_bus_it_gives_up_after_the_start_timeout() {
    // A peer address nobody listens on: the FCC's announcements go nowhere.
    let silent = UdpSocket::bind("127.0.0.1:0").unwrap();
    let peer = silent.local_addr().unwrap().to_string();
    drop(silent);
    let out = fcc_hil()
        .args(["--scenario", SCENARIO, "--start-timeout-s", "0.3"])
        .args(["--udp", "127.0.0.1:0", &peer])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("no measurement frame from the aircraft within 0 s"),
        "{stderr}"
    );
}
