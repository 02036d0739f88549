//! HIL sessions over real UDP sockets on 127.0.0.1: the FCC side (`fcc-hil`'s runtime) and the
//! aircraft side (`ftc hil`'s) as two threads, or as the two binaries.
//!
//! - lockstep is bit-identical to the in-process `Simulation` (plant state, every cycle's FCC
//!   outputs, `ftc run`'s state hash and fault times);
//! - a silent actuator node (every frame of one feedback group dropped by a
//!   `hil_bridge::inject::FaultInjector`) has its inputs isolated by the FCC, as seen on the bus;
//! - a session over its budget exits with code 3 from both binaries;
//! - a real-time session warms up untimed, and only in real time.
//!
//! Nothing here asserts wall-clock speed.

use std::net::UdpSocket;
use std::os::fd::OwnedFd;
use std::process::Command;
use std::sync::atomic::{AtomicU32, Ordering};
use std::sync::Arc;

use embedded_can::nb::Can;
use fcc::replay::OutputDigest;
use fcc_hil::cli::EXIT_BUDGET_EXCEEDED;
use fcc_hil::{FccReport, FccSessionConfig};
use ftc_host::assessment::{fnv1a, Assessment};
use ftc_host::hil::host_side::{HilSummary, HostSessionConfig};
use ftc_host::sim::Simulation;
use ftc_scenario::scenario::{self, LoadedScenario};
use ftc_scenario::FaultSummary;
use ftc_tests::binary;
use hil_bridge::inject::{FaultConfig, FaultInjector};
use hil_bridge::runtime::link::BusPort;
use hil_bridge::runtime::report::Budget;
use hil_bridge::runtime::session::WARMUP_CYCLES;
use hil_bridge::runtime::Mode;
use hil_bridge::transport::udp::{UdpError, UdpTransport};
use hil_bridge::transport::{MemoryBus, MemoryPort};
use hil_bridge::Frame;

const SCENARIO: &str = include_str!("../scenarios/fig7-stuck-aileron.toml");
const SECOND: u64 = 1_000_000_000;

fn fig7(duration_s: f64, faults: bool) -> LoadedScenario {
    let mut loaded = scenario::from_text(SCENARIO, "fig7").unwrap();
    loaded.scenario.duration_s = duration_s;
    if !faults {
        loaded.scenario.actuator_fault.clear();
    }
    loaded
}

/// The tests of this file take turns: each finds free ports by binding and releasing them, and
/// two tests doing that at once could hand each other the same port.
static PORTS: std::sync::Mutex<()> = std::sync::Mutex::new(());

fn ports_in_turn() -> std::sync::MutexGuard<'static, ()> {
    PORTS
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner())
}

fn free_addresses() -> (String, String) {
    let a = UdpSocket::bind("127.0.0.1:0").unwrap();
    let b = UdpSocket::bind("127.0.0.1:0").unwrap();
    (
        a.local_addr().unwrap().to_string(),
        b.local_addr().unwrap().to_string(),
    )
}

/// Two ports bound to each other. The free addresses are found by binding and releasing, so a
/// test running in parallel can take one in between: try again with fresh ones when it does.
fn udp_pair() -> (UdpTransport, UdpTransport) {
    let mut last_error = None;
    for _ in 0..20 {
        let (a, b) = free_addresses();
        match (
            UdpTransport::bind(a.as_str(), b.as_str()),
            UdpTransport::bind(b.as_str(), a.as_str()),
        ) {
            (Ok(one), Ok(other)) => return (one, other),
            (Err(e), _) | (_, Err(e)) => last_error = Some(e),
        }
    }
    panic!("no free pair of UDP ports on 127.0.0.1: {last_error:?}");
}

fn lockstep_fcc() -> FccSessionConfig {
    FccSessionConfig {
        mode: Mode::Lockstep,
        start_timeout_ns: 20 * SECOND,
        cycle_timeout_ns: SECOND / 4,
        phase_ns: 0,
        idle_timeout_ns: 10 * SECOND,
        budget: Budget::default(),
        interrupt: None,
    }
}

fn lockstep_host() -> HostSessionConfig {
    HostSessionConfig {
        mode: Mode::Lockstep,
        start_timeout_ns: 20 * SECOND,
        command_timeout_ns: 5 * SECOND,
        command_window_ns: 0,
        budget: Budget::default(),
        viz: None,
        interrupt: None,
    }
}

fn session<P: BusPort>(
    loaded: &LoadedScenario,
    fcc_port: P,
    host_port: UdpTransport,
) -> (HilSummary, FccReport) {
    ftc_tests::both_ends(
        loaded,
        fcc_port,
        &lockstep_fcc(),
        host_port,
        &lockstep_host(),
    )
}

struct InProcess {
    plant_state_hash: String,
    state_hash: String,
    outputs_digest: String,
    faults: Vec<FaultSummary>,
}

fn in_process(loaded: &LoadedScenario) -> InProcess {
    let loaded = loaded.clone();
    std::thread::Builder::new()
        .stack_size(16 << 20)
        .spawn(move || fly_in_process(&loaded))
        .unwrap()
        .join()
        .unwrap()
}

fn fly_in_process(loaded: &LoadedScenario) -> InProcess {
    let mut sim = Simulation::new(loaded).unwrap();
    let mut digest = OutputDigest::default();
    let mut assessment = Assessment::new(&loaded.scenario);
    while !sim.finished() {
        let record = *sim.step();
        digest.add(&record.fcc);
        assessment.observe(record.t_s, &record.fcc, &record.plant, None);
    }
    InProcess {
        plant_state_hash: format!("{:016x}", fnv1a(sim.plant().state_bits())),
        state_hash: format!("{:016x}", ftc_host::sim::state_hash(&sim)),
        outputs_digest: format!("{:016x}", digest.value()),
        faults: assessment.finish(0).faults,
    }
}

#[test]
fn lockstep_over_udp_is_bit_identical_to_the_in_process_run() {
    let _turn = ports_in_turn();
    let loaded = fig7(20.0, true);
    let (fcc_port, host_port) = udp_pair();
    let (mut host, fcc) = session(&loaded, fcc_port, host_port);
    let reference = in_process(&loaded);
    assert_eq!(host.cycles, 2_000);
    assert_eq!(fcc.timing.cycles, 2_000);
    assert_eq!(host.timing.incomplete_cycles, 0);
    assert_eq!(fcc.timing.incomplete_cycles, 0);
    assert_eq!(host.plant_state_hash, reference.plant_state_hash);
    assert_eq!(fcc.outputs_digest, reference.outputs_digest);
    host.complete_with(&fcc);
    assert_eq!(
        host.state_hash.as_deref(),
        Some(reference.state_hash.as_str())
    );
    assert_eq!(fcc.faults, reference.faults);
    let fault = &fcc.faults[0];
    assert!(fault.t_isolate.is_some(), "{fault:?}");
    // The FCC's isolation reached the bus in the status frames of the same cycle.
    let failed = host
        .bus_fault_states
        .iter()
        .find(|e| e.input == "aileron_inner_left" && e.state == "failed")
        .expect("isolation on the bus");
    // The same cycle (the bus's time is the cycle times the period, the summary's rounded).
    let cycle = |t: f64| (t * 100.0).round() as i64;
    assert_eq!(Some(cycle(failed.t_s)), fault.t_isolate.map(cycle));
    // Every frame was in order and accepted; the whole table crossed once a cycle.
    for t in [&host.timing, &fcc.timing] {
        assert_eq!(
            (t.frames.lost, t.frames.repeated, t.frames.out_of_order),
            (0, 0, 0)
        );
        assert_eq!((t.frames.unknown_id, t.frames.malformed), (0, 0));
        assert_eq!(t.frames.queue_overflows, 0);
    }
    let load = &host.timing.bus_load;
    for class in &load.classes {
        assert_eq!(
            class.frames_per_cycle, class.expected_frames_per_cycle,
            "{class:?}"
        );
    }
    assert!((load.fraction - load.expected_fraction).abs() < 1e-12);
}

/// The FCC's port with actuator nodes silent: every frame of the feedback messages `ids` goes
/// through a `FaultInjector` that drops all it receives.
struct SilentFeedback {
    port: UdpTransport,
    ids: std::ops::RangeInclusive<u16>,
    loop_in: MemoryPort<'static, 64>,
    injector: FaultInjector<MemoryPort<'static, 64>>,
    dropped: Arc<AtomicU32>,
}

impl SilentFeedback {
    fn new(
        port: UdpTransport,
        ids: std::ops::RangeInclusive<u16>,
        dropped: Arc<AtomicU32>,
    ) -> Self {
        let bus: &'static MemoryBus<64> = Box::leak(Box::new(MemoryBus::new()));
        let (loop_in, loop_out) = bus.split();
        let config = FaultConfig {
            drop_per_mille: 1000,
            ..FaultConfig::default()
        };
        SilentFeedback {
            port,
            ids,
            loop_in,
            injector: FaultInjector::new(loop_out, config, 11),
            dropped,
        }
    }
}

impl Can for SilentFeedback {
    type Frame = Frame;
    type Error = UdpError;

    fn transmit(&mut self, frame: &Frame) -> nb::Result<Option<Frame>, Self::Error> {
        self.port.transmit(frame)
    }

    fn receive(&mut self) -> nb::Result<Frame, Self::Error> {
        loop {
            let frame = self.port.receive()?;
            if !self.ids.contains(&frame.id()) {
                return Ok(frame);
            }
            let _ = self.loop_in.transmit(&frame);
            if let Ok(frame) = self.injector.receive() {
                return Ok(frame);
            }
            self.dropped
                .store(self.injector.counters().dropped, Ordering::Relaxed);
        }
    }
}

impl BusPort for SilentFeedback {
    fn wait_handle(&self) -> std::io::Result<OwnedFd> {
        self.port.wait_handle()
    }

    fn send_frames(&mut self, frames: &[Frame]) -> hil_bridge::transport::SendReport {
        self.port.send_frames(frames)
    }
}

#[test]
fn a_silent_feedback_node_is_isolated_by_the_fcc_over_the_bus() {
    let _turn = ports_in_turn();
    // No scheduled fault: whatever the FCC isolates, the bus made it do.
    let loaded = fig7(6.0, false);
    let (fcc_port, host_port) = udp_pair();
    let dropped = Arc::new(AtomicU32::new(0));
    // ACT_POS_1 (id 311): the positions of inputs 3, 4 and 5.
    let silent = SilentFeedback::new(fcc_port, 311..=311, Arc::clone(&dropped));
    let (host, fcc) = session(&loaded, silent, host_port);
    assert_eq!(dropped.load(Ordering::Relaxed), 600);
    let silenced: Vec<&str> = fcc::inputs::Input::ALL[3..6]
        .iter()
        .map(|i| i.name())
        .collect();
    let failed: Vec<&str> = host
        .bus_fault_states
        .iter()
        .filter(|e| e.state == "failed")
        .map(|e| e.input.as_str())
        .collect();
    for input in &silenced {
        assert!(failed.contains(input), "{input} not isolated: {failed:?}");
    }
    assert!(
        failed.iter().all(|i| silenced.contains(i)),
        "only the silent node's inputs are isolated: {failed:?}"
    );
    // The FCC's own account says the same: isolations without a scheduled fault.
    let alarms: Vec<&str> = fcc
        .false_alarms
        .iter()
        .map(|a| a.actuator.as_str())
        .collect();
    assert_eq!(alarms.len(), 3, "{alarms:?}");
    // Every cycle lacked the message and still ran: only the first waited for it.
    assert_eq!(fcc.timing.incomplete_cycles, 600);
}

/// Every position frame silent (ACT_POS_0..7): one common cause, the feedback path, not 24
/// failed actuators. The FCC isolates none and flies every cycle.
#[test]
fn all_feedback_silent_is_a_common_cause_and_isolates_no_actuator() {
    let _turn = ports_in_turn();
    let loaded = fig7(6.0, false);
    let (fcc_port, host_port) = udp_pair();
    let dropped = Arc::new(AtomicU32::new(0));
    let silent = SilentFeedback::new(fcc_port, 310..=317, Arc::clone(&dropped));
    let (host, fcc) = session(&loaded, silent, host_port);
    assert_eq!(dropped.load(Ordering::Relaxed), 8 * 600);
    let failed: Vec<&str> = host
        .bus_fault_states
        .iter()
        .filter(|e| e.state != "healthy")
        .map(|e| e.input.as_str())
        .collect();
    assert!(failed.is_empty(), "{failed:?}");
    assert!(fcc.false_alarms.is_empty(), "{:?}", fcc.false_alarms);
    assert_eq!(fcc.timing.cycles, 600);
    assert!(!fcc.ended_early);
}

/// What the two binaries left of a session over UDP on 127.0.0.1.
struct BinarySession {
    dir: std::path::PathBuf,
    host: std::process::Output,
    fcc: std::process::ExitStatus,
    summary: serde_json::Value,
    fcc_report: FccReport,
}

/// `fcc-hil` and `ftc hil` on the Fig. 7 scenario, both given `args`, each its own extra
/// arguments; the aircraft completes its summary with the FCC's report. Each has written its
/// report whatever its exit code.
fn binaries(name: &str, args: &[&str], fcc_args: &[&str], host_args: &[&str]) -> BinarySession {
    let (fcc_address, host_address) = free_addresses();
    let scenario = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../scenarios/fig7-stuck-aileron.toml"
    );
    let dir = std::env::temp_dir().join(format!("hil-{name}-{}", std::process::id()));
    let report = dir.join("fcc.json");
    std::fs::create_dir_all(&dir).unwrap();
    let mut fcc = Command::new(binary("fcc-hil"))
        .args(["--scenario", scenario])
        .args(args)
        .args(fcc_args)
        .args(["--udp", &fcc_address, &host_address])
        .arg("--report")
        .arg(&report)
        .spawn()
        .unwrap();
    let host = Command::new(binary("ftc"))
        .args(["hil", scenario])
        .args(args)
        .args(host_args)
        .args(["--udp", &host_address, &fcc_address])
        .arg("--fcc-report")
        .arg(&report)
        .arg("--out")
        .arg(&dir)
        .output()
        .unwrap();
    let fcc = fcc.wait().unwrap();
    let read = |path: std::path::PathBuf| {
        std::fs::read_to_string(&path).unwrap_or_else(|e| {
            panic!(
                "{}: {e}\n{}",
                path.display(),
                String::from_utf8_lossy(&host.stderr)
            )
        })
    };
    let summary = serde_json::from_str(&read(dir.join("summary.json"))).unwrap();
    let fcc_report = serde_json::from_str(&read(report)).unwrap();
    BinarySession {
        dir,
        host,
        fcc,
        summary,
        fcc_report,
    }
}

#[test]
fn a_session_over_its_budget_exits_with_code_3_from_both_binaries() {
    let _turn = ports_in_turn();
    let session = binaries(
        "budget",
        &["--mode", "lockstep", "--duration-s", "0.5"],
        &["--budget-latency-max-us", "0.001"],
        &["--budget-latency-p99-us", "0.001"],
    );
    let stdout = String::from_utf8_lossy(&session.host.stdout);
    assert_eq!(
        session.host.status.code(),
        Some(i32::from(EXIT_BUDGET_EXCEEDED)),
        "{stdout}\n{}",
        String::from_utf8_lossy(&session.host.stderr)
    );
    assert!(stdout.contains("budget exceeded: latency p99"), "{stdout}");
    assert_eq!(session.fcc.code(), Some(i32::from(EXIT_BUDGET_EXCEEDED)));
    // Both wrote their reports before exiting, with the verdict in them.
    assert_eq!(session.summary["timing"]["cycles"], 50);
    assert!(
        session.summary["state_hash"].is_string(),
        "{}",
        session.summary
    );
    assert!(!session.summary["timing"]["budget"]["exceeded"]
        .as_array()
        .unwrap()
        .is_empty());
    assert_eq!(session.fcc_report.timing.cycles, 50);
    // Lockstep needs no warm-up.
    assert_eq!(session.summary["timing"]["warmup_cycles"], 0);
    assert_eq!(session.fcc_report.timing.warmup_cycles, 0);
    let _ = std::fs::remove_dir_all(&session.dir);
}

#[test]
fn a_realtime_session_warms_up_on_throwaway_nodes_outside_its_timing() {
    let _turn = ports_in_turn();
    let session = binaries(
        "warmup",
        &["--mode", "realtime", "--duration-s", "0.3"],
        &[],
        &[],
    );
    assert!(session.host.status.success(), "{:?}", session.host);
    assert!(session.fcc.success(), "{:?}", session.fcc);
    // Each side warmed up, and its report counts only the session's 30 cycles: the aircraft
    // runs every one, the FCC runs or skips each release from the aircraft's first cycle on.
    assert_eq!(session.summary["timing"]["warmup_cycles"], WARMUP_CYCLES);
    assert_eq!(session.summary["timing"]["cycles"], 30);
    assert_eq!(session.summary["timing"]["deadlines"]["cycles"], 30);
    assert_eq!(session.fcc_report.timing.warmup_cycles, WARMUP_CYCLES);
    let fcc_deadlines = &session.fcc_report.timing.deadlines;
    assert_eq!(fcc_deadlines.cycles + fcc_deadlines.skipped_releases, 30);
    // Nothing of the warm-up reached the bus: neither side saw a counter repeated or out of
    // order, nor a frame it did not expect.
    let host_frames = &session.summary["timing"]["frames"];
    for field in ["repeated", "out_of_order", "unknown_id", "malformed"] {
        assert_eq!(host_frames[field], 0, "{field}: {host_frames}");
    }
    let frames = &session.fcc_report.timing.frames;
    assert_eq!(
        (
            frames.repeated,
            frames.out_of_order,
            frames.unknown_id,
            frames.malformed
        ),
        (0, 0, 0, 0),
        "{frames:?}"
    );
    let _ = std::fs::remove_dir_all(&session.dir);
}

/// Both binaries of a session, ended (by their ids) when the test ends, however it ends.
struct Session {
    children: Vec<std::process::Child>,
}

impl Drop for Session {
    fn drop(&mut self) {
        for child in &mut self.children {
            let _ = child.kill();
            let _ = child.wait();
        }
    }
}

type Ws = tungstenite::WebSocket<std::net::TcpStream>;

/// The next `state` frame on the WebSocket, or `None` by `deadline`.
fn next_state(ws: &mut Ws, deadline: std::time::Instant) -> Option<serde_json::Value> {
    while std::time::Instant::now() < deadline {
        match ws.read() {
            Ok(tungstenite::Message::Text(t)) => {
                let v: serde_json::Value = serde_json::from_str(t.as_str()).unwrap();
                if v["type"] == "state" {
                    return Some(v);
                }
            }
            Ok(_) => {}
            Err(tungstenite::Error::Io(e))
                if matches!(
                    e.kind(),
                    std::io::ErrorKind::WouldBlock | std::io::ErrorKind::TimedOut
                ) => {}
            Err(e) => panic!("{e}"),
        }
    }
    None
}

/// Reads states until `done` holds for one (and returns it), for up to a minute of wall time:
/// the session runs as fast as lockstep goes, so this bounds a hang, not the speed.
fn wait_for(
    ws: &mut Ws,
    what: &str,
    mut done: impl FnMut(&serde_json::Value) -> bool,
) -> serde_json::Value {
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(60);
    let mut last = None;
    while let Some(state) = next_state(ws, deadline) {
        if done(&state) {
            return state;
        }
        last = Some(state);
    }
    panic!("{what}: not seen; last state {last:?}");
}

fn post(addr: &str, body: &str) -> (u16, serde_json::Value) {
    let agent: ureq::Agent = ureq::Agent::config_builder()
        .http_status_as_error(false)
        .timeout_global(Some(std::time::Duration::from_secs(10)))
        .build()
        .into();
    let mut response = agent
        .post(format!("http://{addr}/api/request"))
        .content_type("application/json")
        .send(body)
        .unwrap();
    let status = response.status().as_u16();
    let text = response.body_mut().read_to_string().unwrap();
    (status, serde_json::from_str(&text).unwrap())
}

fn f(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap_or(f64::NAN)
}

#[test]
fn ftc_hil_viz_streams_the_fccs_monitoring_and_takes_faults_and_the_pilot() {
    use std::io::BufRead;
    let _turn = ports_in_turn();
    let (fcc_address, host_address) = free_addresses();
    let scenario = concat!(env!("CARGO_MANIFEST_DIR"), "/../scenarios/viz-cruise.toml");
    let mut session = Session {
        children: Vec::new(),
    };
    session.children.push(
        Command::new(binary("fcc-hil"))
            .args(["--scenario", scenario, "--mode", "lockstep"])
            .args(["--udp", &fcc_address, &host_address])
            .stdout(std::process::Stdio::null())
            .spawn()
            .unwrap(),
    );
    let mut host = Command::new(binary("ftc"))
        .args(["hil", scenario, "--mode", "lockstep"])
        .args(["--udp", &host_address, &fcc_address])
        .args(["--viz", "--viz-bind", "127.0.0.1:0"])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let stderr = host.stderr.take().unwrap();
    session.children.push(host);
    // The server's address, from its announcement; the rest of stderr is drained.
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        for line in std::io::BufReader::new(stderr)
            .lines()
            .map_while(Result::ok)
        {
            if let Some(addr) = line.strip_prefix("visualisation on http://") {
                let _ = tx.send(addr.to_string());
            }
        }
    });
    let addr = rx
        .recv_timeout(std::time::Duration::from_secs(60))
        .expect("ftc hil --viz announces its address");
    let stream = std::net::TcpStream::connect(&addr).unwrap();
    stream
        .set_read_timeout(Some(std::time::Duration::from_millis(200)))
        .unwrap();
    let (mut ws, _) = tungstenite::client(format!("ws://{addr}/ws"), stream).unwrap();

    // The state streams: simulated time advances from frame to frame, and the round robin of
    // the FCC's monitor frames has filled every surface's row (θ and J_th come only in them).
    let first = wait_for(&mut ws, "a first state", |_| true);
    let filled = wait_for(&mut ws, "every surface's J_th", |s| {
        s["inputs"].as_array().unwrap()[..20]
            .iter()
            .all(|v| f(&v["threshold"]) > 0.0)
    });
    assert!(f(&filled["t_s"]) > f(&first["t_s"]), "{first} {filled}");
    assert_eq!(filled["inputs"][2]["fdd"], "healthy");
    assert_eq!(filled["inputs"][2]["stage"], "nominal");
    assert_eq!(filled["pilot"]["stick_roll"], 0.0);
    // The scenario holds heading, altitude and speed.
    assert!(filled["modes"]["heading_hold_deg"].is_number(), "{filled}");

    // A HIL session cannot pause: the FCC keeps its own time.
    let (status, reply) = post(&addr, r#"{"type":"pause"}"#);
    assert_eq!(status, 400, "{reply}");
    assert!(
        reply["error"].as_str().unwrap().contains("cannot pause"),
        "{reply}"
    );

    // The pilot takes over: manual modes, full right stick. It reaches the FCC only in the
    // cockpit frames; the FCC's answer comes back as its aileron commands and the bank.
    let (status, reply) = post(
        &addr,
        r#"{"type":"modes","heading_deg":null,"altitude_m":null,"airspeed_kt":null}"#,
    );
    assert_eq!(status, 200, "{reply}");
    let level = wait_for(&mut ws, "manual modes", |s| {
        s["modes"]["heading_hold_deg"].is_null()
    });
    let differential = |s: &serde_json::Value| {
        let command = |k: usize| f(&s["inputs"][k]["command"]);
        // Outer and inner ailerons, left minus right (trailing edge down positive).
        (command(0) + command(2)) - (command(1) + command(3))
    };
    let bank0 = f(&level["attitude_deg"][0]);
    let (status, reply) = post(
        &addr,
        r#"{"type":"pilot","stick_roll":1,"stick_pitch":0,"pedals":0,"throttle_levers":[0.7,0.7],"speed_brake_lever":0}"#,
    );
    assert_eq!(status, 200, "{reply}");
    let rolling = wait_for(&mut ws, "the FCC answering the stick", |s| {
        s["pilot"]["stick_roll"] == 1.0 && differential(s).abs() > 1.0
    });
    let banked = wait_for(&mut ws, "a bank to the right", |s| {
        f(&s["attitude_deg"][0]) > bank0 + 10.0
    });
    eprintln!(
        "aileron differential {:.2} deg -> {:.2} deg; bank {bank0:.1} -> {:.1} deg",
        differential(&level),
        differential(&rolling),
        f(&banked["attitude_deg"][0])
    );
    let (status, _) = post(
        &addr,
        r#"{"type":"pilot","stick_roll":0,"stick_pitch":0,"pedals":0,"throttle_levers":[0.7,0.7],"speed_brake_lever":0}"#,
    );
    assert_eq!(status, 200);

    // A fault from the panel acts on this side's plant; the FCC detects and isolates it, and
    // its monitor frames bring θ over J_th and the stage back to the display.
    let (status, reply) = post(
        &addr,
        r#"{"type":"inject_fault","input":"aileron_inner_left","fault":{"kind":"stuck_at","position":0.15},"id":1}"#,
    );
    assert_eq!(
        (status, &reply["id"]),
        (200, &serde_json::json!(1)),
        "{reply}"
    );
    let isolated = wait_for(&mut ws, "the stuck aileron isolated and excluded", |s| {
        let v = &s["inputs"][2];
        matches!(v["fdd"].as_str(), Some("isolated" | "identified"))
            && matches!(v["stage"].as_str(), Some("excluded" | "compensated"))
            && f(&v["theta"]) > f(&v["threshold"])
    });
    let v = &isolated["inputs"][2];
    assert_eq!(v["injected"], "stuck_at", "{v}");
    // Only the faulty input.
    for (k, other) in isolated["inputs"].as_array().unwrap().iter().enumerate() {
        if k != 2 {
            assert!(
                matches!(other["fdd"].as_str(), Some("healthy" | "unmonitored")),
                "{k}: {other}"
            );
        }
    }
    let identified = wait_for(&mut ws, "the stuck position identified", |s| {
        s["inputs"][2]["identified"]["kind"] == "stuck"
    });
    let value = f(&identified["inputs"][2]["identified"]["value"]);
    assert!((value - 0.15f64.to_degrees()).abs() < 0.2, "{value}");
}

/// A candump log's records with their lines, without the FCC's start announcements: one may
/// cross the aircraft's start and be taken in cycle 0, and neither the FCC's log (they belong
/// to no cycle) nor an in-process run holds them.
fn logged_lines(path: &std::path::Path) -> Vec<String> {
    use hil_bridge::wire::{Node, NodeState};
    let announcement = hil_bridge::encode_heartbeat(Node::Fcc, NodeState::Initialising, 0);
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines: Vec<String> = text
        .lines()
        .filter(|line| {
            let record = hil_bridge::candump::parse_record(line).unwrap();
            record.frame != announcement
        })
        .map(|line| line.to_string())
        .collect();
    lines.sort();
    lines
}

#[test]
fn lockstep_candump_logs_of_both_binaries_hold_the_in_process_runs_frames_and_times() {
    let _turn = ports_in_turn();
    let dir = std::env::temp_dir().join(format!("hil-candump-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let scenario = dir.join("short.toml");
    std::fs::write(
        &scenario,
        SCENARIO.replace("duration_s = 70.0", "duration_s = 1.0"),
    )
    .unwrap();
    let (host_log, fcc_log, run_log) = (
        dir.join("host.log"),
        dir.join("fcc.log"),
        dir.join("run.log"),
    );
    let run = Command::new(binary("ftc"))
        .arg("run")
        .arg(&scenario)
        .arg("--out")
        .arg(dir.join("run"))
        .arg("--candump")
        .arg(&run_log)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let session = binaries(
        "candump",
        &["--mode", "lockstep", "--duration-s", "1"],
        &["--candump", fcc_log.to_str().unwrap()],
        &["--candump", host_log.to_str().unwrap()],
    );
    assert!(
        session.host.status.success(),
        "{}",
        String::from_utf8_lossy(&session.host.stderr)
    );
    assert!(session.fcc.success());
    let (host, fcc, run) = (
        logged_lines(&host_log),
        logged_lines(&fcc_log),
        logged_lines(&run_log),
    );
    let per_cycle = ftc_host::aircraft::AIRCRAFT_FRAMES + hil_bridge::FCC_FRAMES;
    assert_eq!(run.len(), 100 * per_cycle, "1 s at 100 Hz");
    // Every line names its cycle's time and the interface: the same text is the same frame,
    // both directions, at the same time.
    assert_eq!(host, run, "the aircraft's log is the in-process run's");
    assert_eq!(
        fcc, host,
        "the FCC received what the aircraft sent, and the reverse"
    );
    let _ = std::fs::remove_dir_all(&dir);
    let _ = std::fs::remove_dir_all(&session.dir);
}
