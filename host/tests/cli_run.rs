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
    run_with(name, text, &[])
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

fn run_with(name: &str, text: &str, extra: &[&str]) -> (Option<i32>, String) {
    let path = scratch(name, text);
    let out = path.with_extension("out");
    let output = Command::new(env!("CARGO_BIN_EXE_ftc"))
        .args([
            "run",
            path.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ])
        .args(extra)
        .output()
        .unwrap();
    (
        output.status.code(),
        String::from_utf8_lossy(&output.stderr).into_owned(),
    )
}

#[test]
fn a_typo_inside_an_actuator_fault_table_is_refused() {
    let (code, stderr) = run("typo.toml", &GOOD.replace("t_off_s", "t_of_s"));
    assert_eq!(code, Some(2), "{stderr}");
    assert!(
        stderr.contains("typo.toml") && stderr.contains("t_of_s") && stderr.contains("line 11"),
        "{stderr}"
    );
}

#[test]
fn a_nan_wind_is_refused_naming_the_file_and_the_field() {
    let (code, stderr) = run(
        "nan-wind.toml",
        &GOOD.replace(
            "[[actuator_fault]]",
            "[environment]\nwind_ned_mps = [nan, 0.0, 0.0]\n[[actuator_fault]]",
        ),
    );
    assert_eq!(code, Some(2), "{stderr}");
    assert!(
        stderr.contains("nan-wind.toml") && stderr.contains("environment.wind_ned_mps"),
        "{stderr}"
    );
}

#[test]
fn an_initial_condition_error_names_the_file_not_the_scenario_name() {
    let (code, stderr) = run(
        "too-slow.toml",
        &GOOD.replace("airspeed_mps = 240.0", "airspeed_mps = 40.0"),
    );
    assert_eq!(code, Some(2), "{stderr}");
    assert!(
        stderr.contains("too-slow.toml: initial condition"),
        "{stderr}"
    );
}

#[test]
fn an_unwritable_out_is_refused_with_its_path() {
    let file = scratch("plain-file", "x");
    let out = file.join("out");
    let path = scratch("unwritable.toml", GOOD);
    let output = Command::new(env!("CARGO_BIN_EXE_ftc"))
        .args([
            "run",
            path.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("--out") && stderr.contains(&out.display().to_string()),
        "{stderr}"
    );
}

#[test]
fn a_bad_viz_origin_exits_2() {
    let (code, stderr) = run_with(
        "origin.toml",
        GOOD,
        &["--viz", "--viz-bind", "127.0.0.1:0", "--viz-origin", "evil"],
    );
    assert_eq!(code, Some(2), "{stderr}");
    assert!(stderr.contains("evil"), "{stderr}");
}

#[test]
fn a_viz_token_file_that_cannot_be_read_exits_2_naming_it() {
    let (code, stderr) = run_with(
        "token.toml",
        GOOD,
        &[
            "--viz",
            "--viz-bind",
            "127.0.0.1:0",
            "--viz-token-file",
            "/nonexistent/token",
        ],
    );
    assert_eq!(code, Some(2), "{stderr}");
    assert!(
        stderr.contains("--viz-token-file /nonexistent/token"),
        "{stderr}"
    );
}

/// The commands of log.csv, a row a cycle: the cycle's time and its 24 `.u` columns.
fn logged_commands(log: &std::path::Path) -> Vec<(f64, Vec<f64>)> {
    let mut reader = csv::Reader::from_path(log).unwrap();
    let header = reader.headers().unwrap().clone();
    let columns: Vec<usize> = fcc::inputs::Input::ALL
        .iter()
        .map(|input| {
            let name = format!("{}.u", input.name());
            header.iter().position(|h| h == name).unwrap()
        })
        .collect();
    reader
        .records()
        .map(|row| {
            let row = row.unwrap();
            let value = |i: usize| row[i].parse::<f64>().unwrap_or(f64::NAN);
            (value(0), columns.iter().map(|&i| value(i)).collect())
        })
        .collect()
}

#[test]
fn candump_holds_every_frame_at_its_cycle_time_and_the_logged_commands() {
    use hil_bridge::candump::{read_log, LogRecord};
    let path = scratch("candump.toml", GOOD);
    let out = path.with_extension("out");
    let dump = out.join("bus.log");
    let (code, stderr) = run_with("candump.toml", GOOD, &["--candump", dump.to_str().unwrap()]);
    assert_eq!(code, Some(0), "{stderr}");
    let rows = logged_commands(&out.join("log.csv"));
    let text = std::fs::File::open(&dump).unwrap();
    let records: Vec<LogRecord> = read_log(std::io::BufReader::new(text))
        .map(|r| r.unwrap().unwrap())
        .collect();
    let per_cycle = ftc_host::aircraft::AIRCRAFT_FRAMES + hil_bridge::FCC_FRAMES;
    assert_eq!(rows.len(), 200, "2 s at the default 100 Hz");
    assert_eq!(records.len(), per_cycle * rows.len());
    assert!(records
        .iter()
        .all(|r| r.interface == ftc_host::sim::IN_PROCESS_INTERFACE));
    assert!(records
        .windows(2)
        .all(|w| w[0].timestamp_us <= w[1].timestamp_us));
    for (cycle, ((t, commands), frames)) in rows.iter().zip(records.chunks(per_cycle)).enumerate() {
        let t_us = (t * 1e6).round() as u64;
        assert!(
            frames.iter().all(|r| r.timestamp_us == t_us),
            "cycle {cycle}"
        );
        let mut assembler = hil_bridge::CommandAssembler::new(hil_bridge::STALE_AFTER_CYCLES);
        for record in frames {
            let _ = assembler.accept(&record.frame);
        }
        let decoded = assembler.finish_cycle();
        assert!(decoded.missing.is_empty(), "cycle {cycle}");
        for (input, (wire, logged)) in decoded.commands.iter().zip(commands).enumerate() {
            // Half the coarsest step of the wire's scaling (throttles, 5e-5).
            let close = (f64::from(*wire) - logged).abs() <= 2.6e-5;
            assert!(
                close || (wire.is_nan() && logged.is_nan()),
                "cycle {cycle} input {input}: {wire} vs {logged}"
            );
        }
    }
}

#[test]
fn an_unwritable_candump_is_refused_before_the_run() {
    let file = scratch("plain-file-candump", "x");
    let dump = file.join("bus.log");
    let (code, stderr) = run_with(
        "candump-bad.toml",
        GOOD,
        &["--candump", dump.to_str().unwrap()],
    );
    assert_eq!(code, Some(2), "{stderr}");
    assert!(
        stderr.contains("--candump") && stderr.contains(&file.display().to_string()),
        "{stderr}"
    );
}
