//! `ftc fdd replay` as a user runs it: exit codes and messages for good and bad input.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn ftc(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ftc"))
        .args(args)
        .output()
        .expect("the ftc binary runs")
}

fn example(name: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../examples/fdd")
        .join(name)
        .display()
        .to_string()
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("ftc-cli-fdd-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

#[test]
fn replay_of_the_example_succeeds_and_reports_the_stuck_aileron() {
    let out = scratch("ok.csv");
    let run = ftc(&[
        "fdd",
        "replay",
        "--config",
        &example("two_channels.toml"),
        "--input",
        &example("stuck_aileron.csv"),
        "--output",
        out.to_str().unwrap(),
    ]);
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert!(
        run.status.success(),
        "{stdout} {}",
        String::from_utf8_lossy(&run.stderr)
    );
    assert!(
        stdout.contains("aileron_inner_left") && stdout.contains("stuck at 3.0"),
        "{stdout}"
    );
    assert!(
        !stdout.contains("rudder "),
        "the healthy rudder is not reported: {stdout}"
    );
    let written = std::fs::read_to_string(out).unwrap();
    assert_eq!(written.lines().count(), 601);
}

#[test]
fn malformed_toml_exits_2_naming_the_line() {
    let config = scratch("bad.toml");
    std::fs::write(
        &config,
        "ts_s = 0.01\n[[channel]]\ninput = \"aileron_middle\"\n",
    )
    .unwrap();
    let out = scratch("unused.csv");
    let run = ftc(&[
        "fdd",
        "replay",
        "--config",
        config.to_str().unwrap(),
        "--input",
        &example("stuck_aileron.csv"),
        "--output",
        out.to_str().unwrap(),
    ]);
    assert_eq!(run.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(
        stderr.contains("line 3") && stderr.contains("aileron_middle"),
        "{stderr}"
    );
}

#[test]
fn malformed_csv_exits_2_naming_the_line_and_keeps_the_rows_before() {
    let recording = std::fs::read_to_string(example("stuck_aileron.csv")).unwrap();
    let mut lines: Vec<&str> = recording.lines().collect();
    lines[101] = "1.00,0.1,not-a-number,0,0";
    let input = scratch("bad.csv");
    std::fs::write(&input, lines.join("\n")).unwrap();
    let out = scratch("partial.csv");
    let run = ftc(&[
        "fdd",
        "replay",
        "--config",
        &example("two_channels.toml"),
        "--input",
        input.to_str().unwrap(),
        "--output",
        out.to_str().unwrap(),
    ]);
    assert_eq!(run.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(
        stderr.contains("line 102") && stderr.contains("not-a-number"),
        "{stderr}"
    );
    // The header and the 100 rows before the bad one are in the output.
    assert_eq!(std::fs::read_to_string(out).unwrap().lines().count(), 101);
}

#[test]
fn missing_file_and_bad_arguments_exit_2() {
    let run = ftc(&[
        "fdd",
        "replay",
        "--config",
        "/nonexistent.toml",
        "--input",
        "x",
        "--output",
        "y",
    ]);
    assert_eq!(run.status.code(), Some(2));
    let run = ftc(&["fdd", "replay", "--config"]);
    assert_eq!(run.status.code(), Some(2));
    let run = ftc(&["fdd", "standard", "--rate-hz", "1000"]);
    assert_eq!(run.status.code(), Some(2));
}
