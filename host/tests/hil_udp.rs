//! HIL sessions over real UDP sockets on 127.0.0.1: the FCC side (`fcc-hil`'s runtime) and the
//! aircraft side (`ftc hil`'s) as two threads, or as the two binaries.
//!
//! - lockstep is bit-identical to the in-process `Simulation` (plant state, every cycle's FCC
//!   outputs, `ftc run`'s state hash and fault times);
//! - a silent actuator node (every frame of one feedback group dropped by a
//!   `hil_bridge::inject::FaultInjector`) has its inputs isolated by the FCC, as seen on the bus;
//! - a session over its budget exits with code 3 from both binaries.
//!
//! Nothing here asserts wall-clock speed.

use std::net::UdpSocket;
use std::os::fd::OwnedFd;
use std::process::Command;
use std::sync::atomic::{AtomicU32, Ordering};
use std::sync::Arc;

use embedded_can::nb::Can;
use fcc::fcc::replay::OutputDigest;
use ftc_host::hil::fcc_side::{self, FccReport, FccSessionConfig};
use ftc_host::hil::host_side::{self, HilSummary, HostSessionConfig};
use ftc_host::hil::port::{BusPort, UdpPort};
use ftc_host::hil::timing::Budget;
use ftc_host::hil::{Mode, EXIT_BUDGET_EXCEEDED};
use ftc_host::sim::run::Simulation;
use ftc_host::sim::scenario::{self, LoadedScenario};
use ftc_host::sim::summary::{fnv1a, Assessment, FaultSummary};
use hil_bridge::inject::{FaultConfig, FaultInjector};
use hil_bridge::transport::{MemoryBus, MemoryPort};
use hil_bridge::Frame;

const SCENARIO: &str = include_str!("../../scenarios/fig7-stuck-aileron.toml");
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
fn udp_pair() -> (UdpPort, UdpPort) {
    let mut last_error = None;
    for _ in 0..20 {
        let (a, b) = free_addresses();
        match (
            UdpPort::bind(a.as_str(), b.as_str()),
            UdpPort::bind(b.as_str(), a.as_str()),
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
    }
}

fn lockstep_host() -> HostSessionConfig {
    HostSessionConfig {
        mode: Mode::Lockstep,
        start_timeout_ns: 20 * SECOND,
        command_timeout_ns: 5 * SECOND,
        command_window_ns: 0,
        budget: Budget::default(),
    }
}

fn session<P: BusPort>(
    loaded: &LoadedScenario,
    fcc_port: P,
    host_port: UdpPort,
) -> (HilSummary, FccReport) {
    // Each side gets a main thread's stack, as in its own process.
    let stack = 16 << 20;
    std::thread::scope(|scope| {
        let fcc = std::thread::Builder::new()
            .stack_size(stack)
            .spawn_scoped(scope, || {
                fcc_side::run(fcc_port, loaded, &lockstep_fcc(), "udp".into()).unwrap()
            })
            .unwrap();
        let host = std::thread::Builder::new()
            .stack_size(stack)
            .spawn_scoped(scope, || {
                host_side::run(host_port, loaded, &lockstep_host(), "udp".into()).unwrap()
            })
            .unwrap();
        (host.join().unwrap(), fcc.join().unwrap())
    })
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
        assessment.observe(&record, None);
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
    assert_eq!(Some(failed.t_s), fault.t_isolate);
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

/// The FCC's port with one actuator node silent: every frame of one feedback message goes
/// through a `FaultInjector` that drops all it receives.
struct SilentFeedback {
    port: UdpPort,
    id: u16,
    loop_in: MemoryPort<'static, 64>,
    injector: FaultInjector<MemoryPort<'static, 64>>,
    dropped: Arc<AtomicU32>,
}

impl SilentFeedback {
    fn new(port: UdpPort, id: u16, dropped: Arc<AtomicU32>) -> Self {
        let bus: &'static MemoryBus<64> = Box::leak(Box::new(MemoryBus::new()));
        let (loop_in, loop_out) = bus.split();
        let config = FaultConfig {
            drop_per_mille: 1000,
            ..FaultConfig::default()
        };
        SilentFeedback {
            port,
            id,
            loop_in,
            injector: FaultInjector::new(loop_out, config, 11),
            dropped,
        }
    }
}

impl Can for SilentFeedback {
    type Frame = Frame;
    type Error = ftc_host::hil::port::UdpPortError;

    fn transmit(&mut self, frame: &Frame) -> nb::Result<Option<Frame>, Self::Error> {
        self.port.transmit(frame)
    }

    fn receive(&mut self) -> nb::Result<Frame, Self::Error> {
        loop {
            let frame = self.port.receive()?;
            if frame.id() != self.id {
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
    let silent = SilentFeedback::new(fcc_port, 311, Arc::clone(&dropped));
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

#[test]
fn a_session_over_its_budget_exits_with_code_3_from_both_binaries() {
    let _turn = ports_in_turn();
    let (fcc_address, host_address) = free_addresses();
    let scenario = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../scenarios/fig7-stuck-aileron.toml"
    );
    let dir = std::env::temp_dir().join(format!("hil-budget-{}", std::process::id()));
    let report = dir.join("fcc.json");
    std::fs::create_dir_all(&dir).unwrap();
    let mut fcc = Command::new(env!("CARGO_BIN_EXE_fcc-hil"))
        .args([
            "--scenario",
            scenario,
            "--mode",
            "lockstep",
            "--duration-s",
            "0.5",
        ])
        .args(["--udp", &fcc_address, &host_address])
        .args(["--budget-latency-max-us", "0.001"])
        .arg("--report")
        .arg(&report)
        .spawn()
        .unwrap();
    let host = Command::new(env!("CARGO_BIN_EXE_ftc"))
        .args(["hil", scenario, "--mode", "lockstep", "--duration-s", "0.5"])
        .args(["--udp", &host_address, &fcc_address])
        .args(["--budget-latency-p99-us", "0.001"])
        .arg("--fcc-report")
        .arg(&report)
        .arg("--out")
        .arg(&dir)
        .output()
        .unwrap();
    let fcc_status = fcc.wait().unwrap();
    let stdout = String::from_utf8_lossy(&host.stdout);
    assert_eq!(
        host.status.code(),
        Some(i32::from(EXIT_BUDGET_EXCEEDED)),
        "{stdout}\n{}",
        String::from_utf8_lossy(&host.stderr)
    );
    assert!(stdout.contains("budget exceeded: latency p99"), "{stdout}");
    assert_eq!(fcc_status.code(), Some(i32::from(EXIT_BUDGET_EXCEEDED)));
    // Both wrote their reports before exiting, with the verdict in them.
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["timing"]["cycles"], 50);
    assert!(summary["state_hash"].is_string(), "{summary}");
    assert!(!summary["timing"]["budget"]["exceeded"]
        .as_array()
        .unwrap()
        .is_empty());
    let fcc_report: FccReport =
        serde_json::from_str(&std::fs::read_to_string(&report).unwrap()).unwrap();
    assert_eq!(fcc_report.timing.cycles, 50);
    let _ = std::fs::remove_dir_all(&dir);
}
