//! Issue 20, item 4: SIGINT during `ftc run` left a Parquet log with no footer (unreadable), a
//! CSV with a torn last row, no summary.json and no plots, and the faults injected from the
//! panel were lost. Now a signal stops the flight at the end of its cycle and everything is
//! written whole; each test here starts the real binaries, sends them a real signal while they
//! fly, and reads back what they left; a HIL side still waiting for its partner ends at once
//! with the signal's exit code.
//!
//! Runs are paced to the wall clock (`--realtime`, or a HIL session long enough to outlast the
//! signal), so the signal always falls inside the flight; every process is killed by the test
//! if it outlives its bound.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, ExitStatus};
use std::time::{Duration, Instant};

use ftc_tests::binary;
use nix::sys::signal::{kill, Signal};
use nix::unistd::Pid;
use parquet::file::reader::{FileReader, SerializedFileReader};
use parquet::record::RowAccessor;

const SCENARIO: &str = include_str!("../scenarios/fig7-stuck-aileron.toml");
/// The scenario's FCC period (100 Hz).
const PERIOD_S: f64 = 0.01;

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("issue20-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The Fig. 7 scenario flown for `duration_s`.
fn scenario_file(dir: &Path, duration_s: f64) -> PathBuf {
    let path = dir.join("scenario.toml");
    let text = SCENARIO.replace(
        "duration_s = 70.0",
        &format!("duration_s = {duration_s:.1}"),
    );
    std::fs::write(&path, text).unwrap();
    path
}

fn free_port() -> u16 {
    std::net::TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port()
}

fn free_udp_addresses() -> (String, String) {
    let a = std::net::UdpSocket::bind("127.0.0.1:0").unwrap();
    let b = std::net::UdpSocket::bind("127.0.0.1:0").unwrap();
    (
        a.local_addr().unwrap().to_string(),
        b.local_addr().unwrap().to_string(),
    )
}

/// Waits until `condition` holds, at most `limit`.
fn wait_for(limit: Duration, mut condition: impl FnMut() -> bool) -> bool {
    let until = Instant::now() + limit;
    while Instant::now() < until {
        if condition() {
            return true;
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    condition()
}

fn signal(child: &Child, signal: Signal) {
    kill(Pid::from_raw(child.id() as i32), signal).unwrap();
}

/// The child's exit status within `limit`; killed (and the test failed) past it.
fn exit_within(child: &mut Child, limit: Duration, what: &str) -> ExitStatus {
    let mut status = None;
    wait_for(limit, || {
        status = child.try_wait().unwrap();
        status.is_some()
    });
    match status {
        Some(status) => status,
        None => {
            let _ = child.kill();
            let _ = child.wait();
            panic!("{what} did not stop within {limit:?} of the signal");
        }
    }
}

fn read_json(path: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}\n{text}", path.display()))
}

/// Every line of a candump log parses, and the file ends with a whole line: its count.
fn candump_lines(path: &Path) -> usize {
    let text = std::fs::read_to_string(path).unwrap();
    assert!(text.ends_with('\n'), "{}: a torn last line", path.display());
    for line in text.lines() {
        hil_bridge::candump::parse_record(line)
            .unwrap_or_else(|e| panic!("{}: {line:?}: {e:?}", path.display()));
    }
    text.lines().count()
}

/// `ftc run` of 60 s paced to the wall clock, with the web panel, stopped by `sig` once it
/// flies and after a fault came from the panel; checks everything it left.
fn interrupt_a_run(name: &str, sig: Signal, log: &str) {
    let dir = scratch(name);
    let scenario = scenario_file(&dir, 60.0);
    let out = dir.join("out");
    let candump = dir.join("bus.log");
    let viz = format!("127.0.0.1:{}", free_port());
    let mut run = Command::new(binary("ftc"))
        .arg("run")
        .arg(&scenario)
        .arg("--out")
        .arg(&out)
        .args(["--log", log, "--realtime", "--viz", "--viz-bind", &viz])
        .arg("--candump")
        .arg(&candump)
        .stdout(std::process::Stdio::null())
        .spawn()
        .unwrap();
    // A fault from the panel, through the server's API as `ftc fault` sends it.
    let injected = wait_for(Duration::from_secs(20), || {
        Command::new(binary("ftc"))
            .args(["fault", "inject", "--target", &viz])
            .args([
                "--input",
                "rudder",
                "--type",
                "stuck",
                "--position-deg",
                "1",
            ])
            .output()
            .is_ok_and(|o| o.status.success())
    });
    if !injected {
        let _ = run.kill();
        panic!("the panel's fault was not taken");
    }
    std::thread::sleep(Duration::from_millis(1500));
    signal(&run, sig);
    let status = exit_within(&mut run, Duration::from_secs(20), "ftc run");
    let expected_code = match sig {
        Signal::SIGINT => 130,
        _ => 143,
    };
    assert_eq!(status.code(), Some(expected_code), "{status:?}");

    let summary = read_json(&out.join("summary.json"));
    let interrupted = &summary["interrupted"];
    assert_eq!(interrupted["signal"], sig.as_str(), "{summary}");
    let cycles = interrupted["cycles"].as_u64().unwrap();
    let t_s = interrupted["t_s"].as_f64().unwrap();
    // Paced at 100 Hz: at least the 1.5 s slept after the fault, well short of the 60 s.
    assert!((100..6000).contains(&cycles), "{cycles}");
    assert!(
        (t_s - cycles as f64 * PERIOD_S).abs() < 1e-9,
        "{t_s} {cycles}"
    );
    let faults = summary["faults"].as_array().unwrap();
    assert!(
        faults
            .iter()
            .any(|f| f["actuator"] == "rudder" && f["t_on"].as_f64().unwrap() < t_s),
        "the panel's fault is in the summary: {summary}"
    );

    match log {
        "csv" => {
            let text = std::fs::read_to_string(out.join("log.csv")).unwrap();
            assert!(text.ends_with('\n'), "a torn last row");
            let mut lines = text.lines();
            let columns = lines.next().unwrap().split(',').count();
            let rows: Vec<&str> = lines.collect();
            assert_eq!(rows.len() as u64, cycles, "a row per cycle flown");
            for row in &rows {
                assert_eq!(row.split(',').count(), columns, "{row}");
            }
            let last = rows.last().unwrap();
            let t_last: f64 = last.split(',').next().unwrap().parse().unwrap();
            assert!(
                (t_last - (cycles - 1) as f64 * PERIOD_S).abs() < 1e-9,
                "{last}"
            );
        }
        _ => {
            let file = std::fs::File::open(out.join("log.parquet")).unwrap();
            let reader = SerializedFileReader::new(file).expect("a Parquet footer");
            assert_eq!(
                reader.metadata().file_metadata().num_rows() as u64,
                cycles,
                "a row per cycle flown"
            );
            let last = reader.get_row_iter(None).unwrap().last().unwrap().unwrap();
            let t_last = last.get_double(0).unwrap();
            assert!((t_last - (cycles - 1) as f64 * PERIOD_S).abs() < 1e-9);
        }
    }
    for plot in ["flight.png", "flight.svg", "fdd_aileron_inner_left.png"] {
        let size = std::fs::metadata(out.join(plot)).map_or(0, |m| m.len());
        assert!(size > 1000, "{plot}: {size} bytes");
    }
    let per_cycle = ftc_host::aircraft::AIRCRAFT_FRAMES + hil_bridge::FCC_FRAMES;
    assert_eq!(candump_lines(&candump), cycles as usize * per_cycle);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn sigint_during_ftc_run_keeps_a_whole_csv_the_summary_the_plots_and_the_bus_log() {
    interrupt_a_run("run-sigint", Signal::SIGINT, "csv");
}

#[test]
fn sigterm_during_ftc_run_keeps_a_readable_parquet_log() {
    interrupt_a_run("run-sigterm", Signal::SIGTERM, "parquet");
}

#[test]
fn sigint_during_a_lockstep_hil_session_keeps_both_sides_reports_and_bus_logs() {
    let dir = scratch("hil");
    let scenario = scenario_file(&dir, 60.0);
    let (fcc_address, host_address) = free_udp_addresses();
    let (report, fcc_log, host_log, out) = (
        dir.join("fcc.json"),
        dir.join("fcc.log"),
        dir.join("host.log"),
        dir.join("out"),
    );
    // Ten minutes of flight in lockstep: far longer than the 1.5 s it runs.
    let duration = ["--mode", "lockstep", "--duration-s", "600"];
    let mut fcc = Command::new(binary("fcc-hil"))
        .arg("--scenario")
        .arg(&scenario)
        .args(duration)
        .args(["--udp", &fcc_address, &host_address])
        .arg("--report")
        .arg(&report)
        .arg("--candump")
        .arg(&fcc_log)
        .stdout(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let mut host = Command::new(binary("ftc"))
        .arg("hil")
        .arg(&scenario)
        .args(duration)
        .args(["--udp", &host_address, &fcc_address])
        .arg("--out")
        .arg(&out)
        .arg("--candump")
        .arg(&host_log)
        .stdout(std::process::Stdio::null())
        .spawn()
        .unwrap();
    // Once frames cross, both are in the session's cycles.
    let flying = wait_for(Duration::from_secs(20), || {
        std::fs::metadata(&host_log).is_ok_and(|m| m.len() > 0)
    });
    std::thread::sleep(Duration::from_millis(1500));
    // As Ctrl-C at a terminal reaches both processes.
    signal(&host, Signal::SIGINT);
    signal(&fcc, Signal::SIGINT);
    let host_status = exit_within(&mut host, Duration::from_secs(20), "ftc hil");
    let fcc_status = exit_within(&mut fcc, Duration::from_secs(20), "fcc-hil");
    assert!(flying, "no frame crossed the bus");
    assert_eq!(host_status.code(), Some(130), "{host_status:?}");
    assert_eq!(fcc_status.code(), Some(130), "{fcc_status:?}");

    let summary = read_json(&out.join("summary.json"));
    let interrupted = &summary["interrupted"];
    assert_eq!(interrupted["signal"], "SIGINT", "{summary}");
    let cycles = interrupted["cycles"].as_u64().unwrap();
    assert!((1..60_000).contains(&cycles), "{cycles}");
    assert_eq!(summary["cycles"].as_u64(), Some(cycles));
    assert_eq!(summary["timing"]["cycles"].as_u64(), Some(cycles));
    let t_s = interrupted["t_s"].as_f64().unwrap();
    assert!(
        (t_s - cycles as f64 * PERIOD_S).abs() < 1e-9,
        "{t_s} {cycles}"
    );

    let report = read_json(&report);
    let fcc_interrupted = &report["interrupted"];
    assert_eq!(fcc_interrupted["signal"], "SIGINT", "{report}");
    let fcc_cycles = fcc_interrupted["cycles"].as_u64().unwrap();
    assert_eq!(report["timing"]["cycles"].as_u64(), Some(fcc_cycles));
    // In lockstep the FCC's cycle k follows the aircraft's frames of cycle k: the two stopped
    // within a cycle of each other.
    assert!(fcc_cycles.abs_diff(cycles) <= 1, "{fcc_cycles} {cycles}");
    assert!(candump_lines(&host_log) > 0);
    assert!(candump_lines(&fcc_log) > 0);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_signal_ends_either_hil_side_still_waiting_for_its_partner_at_once() {
    let dir = scratch("handshake");
    let scenario = scenario_file(&dir, 60.0);
    let (fcc_address, host_address) = free_udp_addresses();
    // Each alone on the bus, waiting up to a minute for a partner that never comes.
    let mut fcc = Command::new(binary("fcc-hil"))
        .arg("--scenario")
        .arg(&scenario)
        .args(["--start-timeout-s", "60"])
        .args(["--udp", &fcc_address, &host_address])
        .stdout(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let mut host = Command::new(binary("ftc"))
        .arg("hil")
        .arg(&scenario)
        .args(["--start-timeout-s", "60"])
        .args(["--udp", &host_address, "127.0.0.1:9"])
        .stdout(std::process::Stdio::null())
        .spawn()
        .unwrap();
    std::thread::sleep(Duration::from_millis(1000));
    signal(&fcc, Signal::SIGTERM);
    signal(&host, Signal::SIGINT);
    let fcc_status = exit_within(&mut fcc, Duration::from_secs(5), "fcc-hil");
    let host_status = exit_within(&mut host, Duration::from_secs(5), "ftc hil");
    assert_eq!(fcc_status.code(), Some(143), "{fcc_status:?}");
    assert_eq!(host_status.code(), Some(130), "{host_status:?}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// `ftc campaign` stopped by SIGINT while it flies: every run it finished is a whole result
/// file (written to a temporary and renamed), none torn, and a second call keeps exactly those
/// and flies the rest to the same report as a campaign never interrupted.
#[test]
fn sigint_during_ftc_campaign_keeps_every_finished_run_whole_and_it_resumes() {
    let dir = scratch("campaign");
    let campaign = dir.join("c.toml");
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../campaigns/smoke.toml"
    ))
    .unwrap()
    .replace("runs = 1000", "runs = 400");
    std::fs::write(&campaign, text).unwrap();
    let out = dir.join("out");
    let results = out.join("results");
    let mut child = Command::new(binary("ftc"))
        .args(["campaign", "--threads", "1", "--quiet", "--out"])
        .arg(&out)
        .arg(&campaign)
        .spawn()
        .unwrap();
    let count = |dir: &Path| {
        std::fs::read_dir(dir)
            .map(|entries| {
                entries
                    .filter_map(Result::ok)
                    .filter(|e| e.path().extension().is_some_and(|x| x == "json"))
                    .count()
            })
            .unwrap_or(0)
    };
    assert!(
        wait_for(Duration::from_secs(60), || count(&results) >= 5),
        "no run finished"
    );
    signal(&child, Signal::SIGINT);
    let status = exit_within(&mut child, Duration::from_secs(20), "ftc campaign");
    assert!(!status.success(), "{status:?}");
    let kept = count(&results);
    assert!(
        (5..400).contains(&kept),
        "{kept} runs finished before the signal"
    );
    let mut before = Vec::new();
    for entry in std::fs::read_dir(&results).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|x| x == "json") {
            read_json(&path);
            before.push((path.clone(), std::fs::read(&path).unwrap()));
        }
    }
    assert!(
        !out.join("metrics.json").exists(),
        "no report for an unfinished campaign"
    );
    let resumed = Command::new(binary("ftc"))
        .args(["campaign", "--threads", "2", "--quiet", "--out"])
        .arg(&out)
        .arg(&campaign)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&resumed.stdout);
    assert!(resumed.status.success(), "{stdout}");
    assert!(
        stdout.contains(&format!("400 runs, {kept} kept, {} flown", 400 - kept)),
        "{stdout}"
    );
    for (path, bytes) in &before {
        assert_eq!(&std::fs::read(path).unwrap(), bytes, "{}", path.display());
    }
    assert_eq!(count(&results), 400);
    read_json(&out.join("metrics.json"));
    let _ = std::fs::remove_dir_all(&dir);
}
