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

#[test]
fn a_bad_udp_address_is_bad_input_naming_the_flag() {
    for (local, peer) in [
        ("127.0.0.1:0", "not-an-address"),
        ("999.1.1.1:5", "127.0.0.1:9"),
    ] {
        let out = fcc_hil()
            .args(["--scenario", SCENARIO, "--udp", local, peer])
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{stderr}");
        assert!(stderr.contains("--udp"), "{stderr}");
    }
}

#[test]
fn an_unwritable_report_is_refused_before_the_session_with_its_path() {
    let dir = std::env::temp_dir().join(format!("fcc-hil-report-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("plain");
    std::fs::write(&file, b"x").unwrap();
    let report = file.join("report.json");
    let started = std::time::Instant::now();
    // A start timeout of a minute: were the report checked only after the session, this
    // would wait for it.
    let out = fcc_hil()
        .args(["--scenario", SCENARIO, "--start-timeout-s", "60"])
        .args(["--udp", "127.0.0.1:0", "127.0.0.1:9"])
        .args(["--report", report.to_str().unwrap()])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("--report") && stderr.contains(&file.display().to_string()),
        "{stderr}"
    );
    assert!(
        started.elapsed().as_secs() < 30,
        "checked before the session"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
