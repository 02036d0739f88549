//! Issue 22: a run's bus log could be written, but nothing showed that a decoder other than the
//! project's own reads it as the run meant it. Here `ftc run --candump` flies the Fig. 7
//! scenario (its aileron stuck, a pitch-rate gyro biased) and `tests/python/candump_vs_log.py`
//! decodes the log with python's cantools and `hil-bridge/ftc-bus.dbc` (which hil-bridge's
//! `tests/dbc.rs` holds equal to the message table), and finds every value log.csv also records
//! within the signal's resolution (the script's doc says which, and how closely).
//!
//! A lockstep HIL session's logs hold the same lines as the in-process run's
//! (`hil_udp::lockstep_candump_logs_of_both_binaries_hold_the_in_process_runs_frames_and_times`),
//! so what holds here holds for theirs.

use std::path::Path;
use std::process::Command;
use std::time::Duration;

use ftc_tests::{binary, fig7_16s_with_gyro_bias, output_within, python_module_or_skip};

const CYCLES: u64 = 1600;

#[test]
fn cantools_decodes_the_bus_log_to_the_values_of_log_csv() {
    if !python_module_or_skip("cantools", "issue_22_candump_cantools") {
        return;
    }
    let dir = std::env::temp_dir().join(format!("issue22-cantools-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let scenario = dir.join("scenario.toml");
    std::fs::write(&scenario, fig7_16s_with_gyro_bias()).unwrap();
    let candump = dir.join("bus.log");
    let run = output_within(
        Command::new(binary("ftc"))
            .arg("run")
            .arg(&scenario)
            .arg("--out")
            .arg(dir.join("out"))
            .arg("--candump")
            .arg(&candump),
        Duration::from_secs(120),
    );
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );

    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let decoded = output_within(
        Command::new("python3")
            .arg(root.join("tests/python/candump_vs_log.py"))
            .arg(root.join("hil-bridge/ftc-bus.dbc"))
            .arg(&candump)
            .arg(dir.join("out/log.csv")),
        Duration::from_secs(120),
    );
    assert!(
        decoded.status.success(),
        "cantools' decode differs from log.csv:\n{}",
        String::from_utf8_lossy(&decoded.stderr)
    );
    let report: serde_json::Value = serde_json::from_slice(&decoded.stdout).unwrap();
    let checked = &report["checked"];
    let count = |what: &str| checked[what].as_u64().unwrap_or(0);
    assert_eq!(report["rows"], CYCLES, "{report}");
    // Every cycle's 24 commands and 24 positions, one evaluation and one sensor report.
    for (what, expected) in [
        ("ACT_CMD.u", 24 * CYCLES),
        ("ACT_POS.u_ac", 24 * CYCLES),
        ("FCC_FAULT_STATES", 24 * CYCLES),
        ("FCC_STATUS.cycle_counter", CYCLES),
        ("FDD_EVALUATION.state", CYCLES),
        ("FDD_EVALUATION.theta", CYCLES),
        ("FDD_EVALUATION.j_th", CYCLES),
        ("FDD_SENSOR_MONITOR.state", CYCLES),
        ("FDD_SENSOR_MONITOR.fault", CYCLES),
    ] {
        assert_eq!(count(what), expected, "{what}: {report}");
    }
    // The flight went through the states the comparison is about.
    let seen = &report["seen"];
    let has = |what: &str, name: &str| {
        seen[what]
            .as_array()
            .is_some_and(|names| names.iter().any(|n| n == name))
    };
    assert!(has("fault_states", "failed"), "{report}");
    assert!(has("monitoring_states", "identified"), "{report}");
    assert!(has("sensor_faults", "bias"), "{report}");
    assert!(count("FDD_SENSOR_MONITOR.value") > 0, "{report}");
    let _ = std::fs::remove_dir_all(&dir);
}
