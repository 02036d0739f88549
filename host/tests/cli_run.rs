//! `ftc run` with bad scenario files: each gets an error that names the problem, and exit 2.

use std::path::PathBuf;
use std::process::Command;

const GOOD: &str = "name = \"x\"\nseed = 1\nduration_s = 2.0\n\
[initial]\naltitude_m = 10000.0\nairspeed_mps = 240.0\n\
[[actuator_fault]]\ninput = \"rudder\"\nkind = \"stuck_current\"\nt_on_s = 1.0\nt_off_s = 1.5\n";

fn scratch(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("ftc-cli-run-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

fn run(name: &str, text: &str) -> (Option<i32>, String) {
    let path = scratch(name, text);
    let out = path.with_extension("out");
    let output = Command::new(env!("CARGO_BIN_EXE_ftc"))
        .args([
            "run",
            path.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    (
        output.status.code(),
        String::from_utf8_lossy(&output.stderr).into_owned(),
    )
}

#[test]
fn a_good_scenario_runs() {
    let (code, stderr) = run("good.toml", GOOD);
    assert_eq!(code, Some(0), "{stderr}");
}

#[test]
fn unknown_input_name_is_named_with_its_line() {
    let (code, stderr) = run("unknown.toml", &GOOD.replace("\"rudder\"", "\"ruder\""));
    assert_eq!(code, Some(2));
    assert!(
        stderr.contains("ruder") && stderr.contains("line 8"),
        "{stderr}"
    );
}

#[test]
fn negative_and_inverted_times_are_named() {
    let (code, stderr) = run(
        "negative.toml",
        &GOOD.replace("t_on_s = 1.0", "t_on_s = -1.0"),
    );
    assert_eq!(code, Some(2));
    assert!(
        stderr.contains("actuator_fault 1") && stderr.contains("rudder"),
        "{stderr}"
    );
    let (code, stderr) = run(
        "inverted.toml",
        &GOOD.replace("t_off_s = 1.5", "t_off_s = 0.5"),
    );
    assert_eq!(code, Some(2));
    assert!(stderr.contains("actuator_fault 1"), "{stderr}");
    let (code, stderr) = run(
        "duration.toml",
        &GOOD.replace("duration_s = 2.0", "duration_s = -2.0"),
    );
    assert_eq!(code, Some(2));
    assert!(stderr.contains("duration_s"), "{stderr}");
}

#[test]
fn missing_field_is_named() {
    let (code, stderr) = run("missing.toml", &GOOD.replace("seed = 1\n", ""));
    assert_eq!(code, Some(2));
    assert!(stderr.contains("seed"), "{stderr}");
    let (code, stderr) = run(
        "no-initial.toml",
        &GOOD.replace("airspeed_mps = 240.0\n", ""),
    );
    assert_eq!(code, Some(2));
    assert!(stderr.contains("airspeed_mps"), "{stderr}");
}

#[test]
fn an_untrimmable_initial_condition_exits_2() {
    let (code, stderr) = run(
        "slow.toml",
        &GOOD.replace("airspeed_mps = 240.0", "airspeed_mps = 40.0"),
    );
    assert_eq!(code, Some(2));
    assert!(stderr.contains("initial condition"), "{stderr}");
}
