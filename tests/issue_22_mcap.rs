//! Issue 22: a run wrote CSV or Parquet only, which Foxglove, the tool flight-test and robotics
//! engineers open a run in, does not read. `ftc run --log mcap` writes `log.mcap`; here the
//! Fig. 7 flight (16 s, the aileron stuck, a gyro biased) is written as MCAP, with its bus log,
//! and as CSV, and `tests/python/mcap_summary.py` reads the MCAP file with the `mcap` package's
//! reader (Foxglove's, not this project's): the channels and their schemas, every message
//! against its schema, the message counts against the run's cycles and the bus log's lines,
//! the last cycle's values against log.csv's last row, and the fault events against the
//! scenario and log.csv's state changes.

use std::path::Path;
use std::process::Command;
use std::time::Duration;

use serde_json::Value;

use ftc_tests::{binary, fig7_16s_with_gyro_bias, output_within, python_module_or_skip};

const CYCLES: u64 = 1600;

fn fly(dir: &Path, scenario: &Path, out: &str, extra: &[&str]) {
    let run = output_within(
        Command::new(binary("ftc"))
            .arg("run")
            .arg(scenario)
            .arg("--out")
            .arg(dir.join(out))
            .args(extra),
        Duration::from_secs(120),
    );
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
}

/// log.csv as a header and rows of text.
fn csv(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text
        .lines()
        .map(|l| l.split(',').map(str::to_string).collect());
    let header = lines.next().unwrap();
    (header, lines.collect())
}

/// A CSV cell as the MCAP message holds it: a number, a name, or null for an empty cell.
fn as_json(cell: &str) -> Value {
    if cell.is_empty() || cell == "NaN" {
        return Value::Null;
    }
    match cell.parse::<f64>() {
        Ok(v) => serde_json::json!(v),
        Err(_) => serde_json::json!(cell),
    }
}

#[test]
fn the_mcap_reader_finds_the_runs_channels_schemas_counts_and_values() {
    if !python_module_or_skip("mcap", "issue_22_mcap") {
        return;
    }
    let dir = std::env::temp_dir().join(format!("issue22-mcap-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let scenario = dir.join("scenario.toml");
    std::fs::write(&scenario, fig7_16s_with_gyro_bias()).unwrap();
    let candump = dir.join("bus.log");
    let candump_arg = candump.to_str().unwrap();
    fly(
        &dir,
        &scenario,
        "mcap",
        &["--log", "mcap", "--candump", candump_arg],
    );
    fly(&dir, &scenario, "csv", &[]);

    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let read = output_within(
        Command::new("python3")
            .arg(root.join("tests/python/mcap_summary.py"))
            .arg(dir.join("mcap/log.mcap")),
        Duration::from_secs(120),
    );
    assert!(
        read.status.success(),
        "{}",
        String::from_utf8_lossy(&read.stderr)
    );
    let summary: Value = serde_json::from_slice(&read.stdout).unwrap();

    // The channels, each with its JSON Schema.
    for (topic, schema) in [
        ("/aircraft/state", "ftc.AircraftState"),
        ("/fcc/inputs", "ftc.Inputs"),
        ("/fcc/sensors", "ftc.SensorMonitoring"),
        ("/cockpit", "ftc.Cockpit"),
        ("/timing", "ftc.Timing"),
        ("/faults", "ftc.FaultEvent"),
        ("/can", "ftc.CanFrame"),
    ] {
        let channel = &summary["channels"][topic];
        assert_eq!(channel["schema"], schema, "{topic}: {channel}");
        assert_eq!(channel["schema_encoding"], "jsonschema", "{topic}");
        assert_eq!(channel["message_encoding"], "json", "{topic}");
    }
    assert_eq!(summary["channels"].as_object().unwrap().len(), 7);
    assert_eq!(
        summary["violations"]["count"], 0,
        "messages off their schema: {}",
        summary["violations"]
    );

    // The counts: a message per cycle, a message per frame, and the file's own statistics.
    let counts = &summary["counts"];
    for topic in [
        "/aircraft/state",
        "/fcc/inputs",
        "/fcc/sensors",
        "/cockpit",
        "/timing",
    ] {
        assert_eq!(counts[topic], CYCLES, "{topic}");
    }
    let lines = std::fs::read_to_string(&candump).unwrap().lines().count() as u64;
    assert_eq!(lines, CYCLES * 37);
    assert_eq!(counts["/can"], lines, "a message per frame of the bus log");
    assert_eq!(summary["statistics"], *counts, "the summary's statistics");
    assert_eq!(summary["last"]["/timing"]["cycle"], CYCLES - 1);

    // The last cycle's values are log.csv's last row.
    let (header, rows) = csv(&dir.join("csv/log.csv"));
    let last_row = rows.last().unwrap();
    let last = &summary["last"];
    let mut compared = 0;
    for (column, cell) in header.iter().zip(last_row) {
        let expected = as_json(cell);
        let found = match column.split_once('.') {
            None if column == "t" => &last["/fcc/inputs"]["t"],
            None => &last["/aircraft/state"][column],
            Some((input, field)) if fcc::inputs::Input::from_name(input).is_some() => {
                &last["/fcc/inputs"][input][field]
            }
            Some(_) => continue,
        };
        assert_eq!(*found, expected, "{column}");
        compared += 1;
    }
    assert_eq!(
        compared,
        1 + 24 * 9 + 25,
        "t, the inputs' 9 fields, the aircraft"
    );

    // The fault events: the schedule, and every state change of the stuck aileron as log.csv
    // has it.
    let faults = summary["faults"].as_array().unwrap();
    let has = |target: &str, event: &str, t: f64| {
        faults
            .iter()
            .any(|f| f["target"] == target && f["event"] == event && f["t"] == t)
    };
    assert!(has("aileron_inner_left", "fault_on", 12.5), "{faults:?}");
    assert!(has("pitch_rate", "fault_on", 3.0), "{faults:?}");
    let state = header
        .iter()
        .position(|h| h == "aileron_inner_left.state")
        .unwrap();
    let mut changes = Vec::new();
    for pair in rows.windows(2) {
        if pair[0][state] != pair[1][state] {
            changes.push((as_json(&pair[1][0]), pair[1][state].clone()));
        }
    }
    let logged: Vec<(Value, String)> = faults
        .iter()
        .filter(|f| f["target"] == "aileron_inner_left" && f["event"] == "state")
        .map(|f| (f["t"].clone(), f["state"].as_str().unwrap().to_string()))
        .collect();
    assert!(changes.len() >= 3, "{changes:?}");
    assert_eq!(logged, changes);
    let _ = std::fs::remove_dir_all(&dir);
}
