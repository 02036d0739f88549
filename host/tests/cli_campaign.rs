//! `ftc campaign` as a user runs it: a campaign that measured nothing does not end as a
//! success, and a thread count that would exhaust the machine is refused.

use std::path::PathBuf;
use std::process::Command;

/// Every run of it is too slow to trim, so every run fails.
const UNTRIMMABLE: &str = "name = \"untrimmable\"\nseed = 1\nruns = 2\nduration_s = 0.5\n\
[flight]\naltitude_m = [3000.0, 3000.0]\nairspeed_mps = [40.0, 40.0]\n\
weight_kg = [262000.0, 262000.0]\nheading_deg = [0.0, 0.0]\nturbulence = [\"none\"]\n\
[fault]\nkinds = [\"stuck_at\"]\nonset_s = [0.1, 0.2]\n\
[fault.size]\nstuck_at = [0.01, 0.02]\n";

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("ftc-cli-campaign-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn a_campaign_whose_every_run_fails_exits_non_zero() {
    let dir = scratch("all-fail");
    let file = dir.join("campaign.toml");
    std::fs::write(&file, UNTRIMMABLE).unwrap();
    let out = dir.join("out");
    let output = Command::new(env!("CARGO_BIN_EXE_ftc"))
        .args([
            "campaign",
            file.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ])
        .args(["--quiet", "--threads", "1"])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("every one of the 2 runs failed"),
        "{stderr}"
    );
    assert!(
        out.join("report.md").exists(),
        "the results are still written"
    );
}

#[test]
fn eight_thousand_threads_are_refused_as_bad_input() {
    let dir = scratch("threads");
    let file = dir.join("campaign.toml");
    std::fs::write(&file, UNTRIMMABLE).unwrap();
    let output = Command::new(env!("CARGO_BIN_EXE_ftc"))
        .args(["campaign", file.to_str().unwrap()])
        .args(["--out", dir.join("out").to_str().unwrap(), "--quiet"])
        .args(["--threads", "8000"])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("--threads 8000"), "{stderr}");
}

#[test]
fn a_flight_range_whose_high_end_no_scenario_accepts_is_refused() {
    let dir = scratch("high-end");
    let file = dir.join("campaign.toml");
    let text = UNTRIMMABLE.replace(
        "altitude_m = [3000.0, 3000.0]",
        "altitude_m = [3000.0, 1e6]",
    );
    std::fs::write(&file, text).unwrap();
    let output = Command::new(env!("CARGO_BIN_EXE_ftc"))
        .args(["campaign", file.to_str().unwrap()])
        .args(["--out", dir.join("out").to_str().unwrap(), "--quiet"])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("[flight] at its high end") && stderr.contains("altitude_m"),
        "{stderr}"
    );
}
