//! Issue 22: the FDD replay read only CSV columns, so a recorded bus could not be re-analysed
//! after a flight. `ftc fdd replay --candump` decodes the commands and positions from the bus
//! log with the bus's own assemblers; here it replays the bus log of the Fig. 7 flight (16 s,
//! the aileron stuck at 12.5 s) and is held against the CSV replay of the same flight's
//! log.csv, and against the flight's own FDD columns.
//!
//! The wire carries the positions whole (the log holds the FCC's decode of the same raw
//! value) and the commands rounded to the signal's step q (3·10⁻⁵ rad), so:
//! - the positions, and so every row where the command does not matter, agree to the bit: the
//!   first cycle's residuals (ŷ_0 = u_ac,0, no command yet applied);
//! - a residual r = u_ac − ŷ differs by at most the prediction's difference, which a first
//!   order lag of unit gain fed commands at most q/2 apart keeps within q/2;
//! - the states, decisions, fault flags and event times are the same, row by row (θ could
//!   fall on the other side of J_th by the rounding; this flight's margins keep it clear), and
//!   so are the states and, within q/2, the residuals the FCC itself logged in flight.
//!
//! θ itself is held only through the decisions it makes: its relative difference is large
//! where θ is near zero.

use std::io::BufReader;
use std::path::Path;
use std::process::Command;
use std::time::Duration;

use ftc_host::replay::{replay, replay_candump, ReplayOutcome};
use ftc_host::sim::{run_scenario, RunOptions};
use ftc_tests::{binary, output_within};

const SCENARIO: &str = include_str!("../scenarios/fig7-stuck-aileron.toml");
/// Half a step of the surfaces' command signal (rad).
const HALF_STEP_RAD: f64 = 1.5e-5;

fn rows(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let mut reader = csv_rows(path);
    let header = reader.remove(0);
    (header, reader)
}

fn csv_rows(path: &Path) -> Vec<Vec<String>> {
    std::fs::read_to_string(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .lines()
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect()
}

fn replayed(config: &fcc::fdd::FddConfig, from: &Path, to: &Path, bus: bool) -> ReplayOutcome {
    let input = BufReader::new(std::fs::File::open(from).unwrap());
    let output = std::io::BufWriter::new(std::fs::File::create(to).unwrap());
    let origin = from.display().to_string();
    if bus {
        replay_candump(config, input, output, &origin).unwrap()
    } else {
        replay(config, input, output, &origin).unwrap()
    }
}

#[test]
fn the_bus_logs_fdd_replay_is_the_csv_replay_and_the_flights_fdd() {
    let dir = std::env::temp_dir().join(format!("issue22-replay-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let text = SCENARIO.replace("duration_s = 70.0", "duration_s = 16.0");
    let loaded = ftc_scenario::from_text(&text, "fig7-16s").unwrap();
    let candump = dir.join("bus.log");
    let out = dir.join("out");
    run_scenario(
        &loaded,
        &RunOptions {
            out: Some(out.clone()),
            candump: Some(candump.clone()),
            skip_reference: true,
            ..RunOptions::default()
        },
    )
    .unwrap();

    // The standard bank the flight flew (its scenario names no FDD file), as `ftc fdd
    // standard` writes it for the command line.
    let config_file = dir.join("fdd.toml");
    let standard = output_within(
        Command::new(binary("ftc")).args(["fdd", "standard", "--rate-hz", "100"]),
        Duration::from_secs(30),
    );
    assert!(standard.status.success());
    std::fs::write(&config_file, &standard.stdout).unwrap();
    let config = ftc_scenario::fdd_file::load(&config_file).unwrap();
    assert_eq!(config, loaded.fcc_config().fdd);
    let from_csv = replayed(&config, &out.join("log.csv"), &dir.join("csv.out"), false);
    let from_bus = replayed(&config, &candump, &dir.join("bus.out"), true);
    assert_eq!(from_bus.samples, 1600);
    assert_eq!(from_bus.samples, from_csv.samples);
    assert!((from_bus.t_start - from_csv.t_start).abs() <= 0.5e-6);
    for (bus, csv) in from_bus.channels.iter().zip(&from_csv.channels) {
        assert_eq!(bus.input, csv.input);
        assert_eq!(bus.state, csv.state, "{}", bus.input.name());
        assert_eq!(bus.t_detected, csv.t_detected, "{}", bus.input.name());
        assert_eq!(bus.t_isolated, csv.t_isolated, "{}", bus.input.name());
        assert_eq!(bus.t_identified, csv.t_identified, "{}", bus.input.name());
        assert_eq!(
            bus.identified.map(|f| f.fault_type),
            csv.identified.map(|f| f.fault_type),
            "{}",
            bus.input.name()
        );
    }
    assert_eq!(from_bus.ever_excluded, from_csv.ever_excluded);
    let stuck = from_bus
        .channels
        .iter()
        .find(|c| c.input == fcc::inputs::Input::AileronInnerLeft)
        .unwrap();
    assert!(stuck.t_identified.is_some(), "{stuck:?}");

    let (header, bus_rows) = rows(&dir.join("bus.out"));
    let (csv_header, csv_rows) = rows(&dir.join("csv.out"));
    assert_eq!(header, csv_header);
    assert_eq!(bus_rows.len(), csv_rows.len());
    let mut largest_r = 0.0f64;
    for (k, (bus, csv)) in bus_rows.iter().zip(&csv_rows).enumerate() {
        // The bus log's clock counts microseconds.
        let (tb, tc): (f64, f64) = (bus[0].parse().unwrap(), csv[0].parse().unwrap());
        assert!((tb - tc).abs() <= 0.5e-6, "row {k}: t {tb} against {tc}");
        for (column, name) in header.iter().enumerate().skip(1) {
            let (b, c) = (&bus[column], &csv[column]);
            if name.ends_with(".r") {
                let (b, c): (f64, f64) = (b.parse().unwrap(), c.parse().unwrap());
                if k == 0 {
                    assert_eq!(b.to_bits(), c.to_bits(), "row 0 {name}: positions alone");
                }
                largest_r = largest_r.max((b - c).abs());
                assert!((b - c).abs() <= HALF_STEP_RAD, "row {k} {name}: {b} vs {c}");
            } else if name.ends_with(".theta") {
                // θ (a windowed energy of r) is judged by the decisions and states it makes.
                continue;
            } else {
                assert_eq!(b, c, "row {k} {name}");
            }
        }
    }
    eprintln!("largest residual difference, bus against CSV: {largest_r:e} rad");

    // The flight's own FDD columns: the states the FCC reported and its residuals, cycle by
    // cycle (the FCC had the commands whole).
    let (log_header, log_rows) = rows(&out.join("log.csv"));
    let mut largest_flight_r = 0.0f64;
    for channel in &config.channels {
        let name = channel.input.name();
        for field in ["state", "r"] {
            let column = format!("{name}.{field}");
            let logged = log_header.iter().position(|h| *h == column);
            let replayed = header.iter().position(|h| *h == column);
            let (Some(logged), Some(replayed)) = (logged, replayed) else {
                panic!("no column {column}");
            };
            for (k, (log, bus)) in log_rows.iter().zip(&bus_rows).enumerate() {
                let (l, b) = (&log[logged], &bus[replayed]);
                if field == "state" {
                    assert_eq!(l, b, "row {k} {column}");
                    continue;
                }
                let (l, b): (f64, f64) = (l.parse().unwrap(), b.parse().unwrap());
                largest_flight_r = largest_flight_r.max((l - b).abs());
                assert!(
                    (l - b).abs() <= HALF_STEP_RAD,
                    "row {k} {column}: {l} vs {b}"
                );
            }
        }
    }
    eprintln!("largest residual difference, bus against the flight: {largest_flight_r:e} rad");

    // The command line gives the same output.
    let cli_out = dir.join("cli.out");
    let cli = output_within(
        Command::new(binary("ftc"))
            .args(["fdd", "replay", "--config"])
            .arg(&config_file)
            .arg("--candump")
            .arg(&candump)
            .arg("--output")
            .arg(&cli_out),
        Duration::from_secs(60),
    );
    assert!(
        cli.status.success(),
        "{}",
        String::from_utf8_lossy(&cli.stderr)
    );
    assert_eq!(csv_rows_of(&cli_out), csv_rows_of(&dir.join("bus.out")));
    let _ = std::fs::remove_dir_all(&dir);
}

fn csv_rows_of(path: &Path) -> Vec<Vec<String>> {
    csv_rows(path)
}
