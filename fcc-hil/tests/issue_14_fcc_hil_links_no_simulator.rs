//! Issue 14: `fcc-hil`, the flight computer's process, linked the plant, the web server,
//! Parquet and the plots, because the FCC's bus node and what it reads of a scenario lived in
//! the simulator's crate. The node is `hil_bridge::FccNode` now and the scenario `ftc-scenario`;
//! this test holds the package's normal dependency tree to that.

use std::process::Command;

/// Crates of the simulator and the user's tools that the flight computer has no use for.
const SIMULATOR_CRATES: [&str; 8] = [
    "ftc-host",
    "axum",
    "tokio",
    "parquet",
    "plotters",
    "rayon",
    "indicatif",
    "ureq",
];

#[test]
fn fcc_hil_links_no_plant_web_server_parquet_or_plots() {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let output = Command::new(cargo)
        .args([
            "tree",
            "--offline",
            "-p",
            "fcc-hil",
            "-e",
            "normal",
            "--prefix",
            "none",
        ])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("cargo tree runs");
    assert!(
        output.status.success(),
        "cargo tree failed: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    let tree = String::from_utf8(output.stdout).expect("UTF-8");
    let crates: Vec<&str> = tree
        .lines()
        .filter_map(|line| line.split_whitespace().next())
        .collect();
    assert!(crates.contains(&"fcc") && crates.contains(&"hil-bridge"));
    for name in SIMULATOR_CRATES {
        assert!(!crates.contains(&name), "fcc-hil links {name}:\n{tree}");
    }
}
