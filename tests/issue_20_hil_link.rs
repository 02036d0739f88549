//! Issue 20: one second of the aircraft's UDP datagrams replayed 2.55 s later (255 cycles, so
//! the 8-bit message codes read as in order) made the FCC isolate 11 healthy surfaces. Here a
//! man in the middle on 127.0.0.1 (what a spoofed source address gives an attacker) forwards
//! a lockstep session both ways and adds, each way: a replay of cycles 100..200 at 355..455
//! (each just ahead of the cycle's own datagram), a reordered datagram (the previous cycle's
//! after the current one), and a flood (40 old datagrams a cycle for five cycles, and garbage).
//! A replay sent on a link without a key in the instant between the cycle's own frames and the
//! FCC's commands is refused as early only if it is in by then (docs/bus.md): that timing is
//! not what this test pins.
//!
//! - Without a session key the datagrams reach the nodes: the FCC refuses every frame of
//!   another cycle, counts a link fault, and computes what the clean in-process run computes
//!   (state hash, outputs digest, the one real fault isolated at its time, no false alarm).
//! - With a session key every injected datagram is refused by the transport (sequence number
//!   or tag), counted by reason in both timing reports, and nothing reaches the nodes.

use std::net::UdpSocket;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Duration;

use embedded_can::nb::Can;
use fcc::replay::OutputDigest;
use fcc_hil::{FccReport, FccSessionConfig};
use ftc_host::assessment::Assessment;
use ftc_host::hil::host_side::{HilSummary, HostSessionConfig};
use ftc_host::sim::Simulation;
use ftc_scenario::scenario::{self, LoadedScenario};
use ftc_scenario::FaultSummary;
use hil_bridge::runtime::link::BusPort;
use hil_bridge::runtime::report::Budget;
use hil_bridge::runtime::Mode;
use hil_bridge::transport::udp::UdpTransport;
use hil_bridge::wire::sealed::{LinkKey, Sender};
use hil_bridge::Frame;
use std::os::fd::OwnedFd;

const SCENARIO: &str = include_str!("../scenarios/fig7-stuck-aileron.toml");
const SECOND: u64 = 1_000_000_000;

/// Fig. 7's stuck aileron at 6 s, nine seconds of flight.
fn scenario() -> LoadedScenario {
    let mut loaded = scenario::from_text(SCENARIO, "fig7").unwrap();
    loaded.scenario.duration_s = 9.0;
    loaded.scenario.actuator_fault[0].t_on_s = 6.0;
    loaded
}

fn bound() -> UdpSocket {
    UdpSocket::bind("127.0.0.1:0").unwrap()
}

/// What the man in the middle did, each way.
#[derive(Debug, Default, Clone, Copy)]
struct Injected {
    forwarded: u64,
    injected: u64,
}

/// What the man in the middle adds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Attack {
    /// A replay 255 cycles late, a reordered datagram and a flood.
    Mixed,
    /// Cycles 100..200 replayed exactly 256 cycles late, each just ahead of the genuine
    /// datagram of the cycle whose code it carries: what CAN frames alone cannot refuse.
    Aligned,
}

/// One direction: datagram n forwarded, then what the attack adds after it.
struct Direction {
    from: UdpSocket,
    to: UdpSocket,
    recorded: Vec<Vec<u8>>,
    previous: Vec<u8>,
    counts: Injected,
    attack: Attack,
}

impl Direction {
    fn pump(&mut self) -> bool {
        let mut buffer = [0u8; 2048];
        let Ok(len) = self.from.recv(&mut buffer) else {
            return false;
        };
        let datagram = buffer[..len].to_vec();
        let n = self.counts.forwarded;
        // The replay goes just ahead of the cycle's own datagram: on a link without a key
        // nothing tells the two apart once both are in, so the defence is the cycle number
        // (the replay claims the next cycle while this one is collected).
        let replay_from = match self.attack {
            Attack::Mixed => 355,
            Attack::Aligned => 356,
        };
        if (replay_from..replay_from + 100).contains(&n) {
            let _ = self.to.send(&self.recorded[(n - replay_from) as usize]);
            self.counts.injected += 1;
        }
        let _ = self.to.send(&datagram);
        self.counts.forwarded += 1;
        if (100..200).contains(&n) {
            self.recorded.push(datagram.clone());
        }
        if self.attack == Attack::Aligned {
            return true;
        }
        let mut extra: Vec<Vec<u8>> = Vec::new();
        if n == 500 {
            extra.push(self.previous.clone());
        }
        if (600..605).contains(&n) {
            extra.extend((0..40).map(|i| self.recorded[(i * 7 + n as usize) % 100].clone()));
            extra.push(vec![0xA5; 40]);
            extra.push(vec![0x00; 7]);
        }
        for datagram in &extra {
            let _ = self.to.send(datagram);
        }
        self.counts.injected += extra.len() as u64;
        self.previous = datagram;
        true
    }
}

/// The man in the middle: the FCC and the aircraft each talk to one of its two sockets.
struct Relay {
    fcc_facing: String,
    host_facing: String,
    stop: Arc<AtomicBool>,
    thread: std::thread::JoinHandle<(Injected, Injected)>,
}

fn relay(fcc: &str, host: &str, attack: Attack) -> Relay {
    let (to_fcc, to_host) = (bound(), bound());
    to_fcc.connect(fcc).unwrap();
    to_host.connect(host).unwrap();
    for s in [&to_fcc, &to_host] {
        s.set_read_timeout(Some(Duration::from_micros(200)))
            .unwrap();
    }
    let fcc_facing = to_fcc.local_addr().unwrap().to_string();
    let host_facing = to_host.local_addr().unwrap().to_string();
    let stop = Arc::new(AtomicBool::new(false));
    let flag = Arc::clone(&stop);
    let thread = std::thread::spawn(move || {
        let mut up = Direction {
            from: to_host.try_clone().unwrap(),
            to: to_fcc.try_clone().unwrap(),
            recorded: Vec::new(),
            previous: Vec::new(),
            counts: Injected::default(),
            attack,
        };
        let mut down = Direction {
            from: to_fcc,
            to: to_host,
            recorded: Vec::new(),
            previous: Vec::new(),
            counts: Injected::default(),
            attack,
        };
        while !flag.load(Ordering::Relaxed) {
            while up.pump() {}
            while down.pump() {}
        }
        (up.counts, down.counts)
    });
    Relay {
        fcc_facing,
        host_facing,
        stop,
        thread,
    }
}

fn fcc_config() -> FccSessionConfig {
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

fn host_config() -> HostSessionConfig {
    HostSessionConfig {
        mode: Mode::Lockstep,
        start_timeout_ns: 20 * SECOND,
        command_timeout_ns: SECOND / 2,
        command_window_ns: 0,
        budget: Budget::default(),
        viz: None,
        interrupt: None,
    }
}

/// How both ends use the session key.
#[derive(Clone, Copy)]
enum Keying<'a> {
    None,
    /// The transport seals every datagram.
    Sealed(&'a LinkKey),
    /// Datagrams go unsealed and the session authenticates each cycle, as over CAN.
    PerCycle(&'a LinkKey),
}

/// A UDP port that takes the part of a keyed CAN port: no MAC of its own, cycles authenticated
/// by the session.
struct CycleKeyed {
    port: UdpTransport,
    key: LinkKey,
}

impl Can for CycleKeyed {
    type Frame = Frame;
    type Error = <UdpTransport as Can>::Error;

    fn transmit(&mut self, frame: &Frame) -> nb::Result<Option<Frame>, Self::Error> {
        self.port.transmit(frame)
    }

    fn receive(&mut self) -> nb::Result<Frame, Self::Error> {
        self.port.receive()
    }
}

impl BusPort for CycleKeyed {
    fn wait_handle(&self) -> std::io::Result<OwnedFd> {
        self.port.wait_handle()
    }

    fn send_frames(&mut self, frames: &[Frame]) -> hil_bridge::transport::SendReport {
        BusPort::send_frames(&mut self.port, frames)
    }

    fn cycle_key(&self) -> Option<&LinkKey> {
        Some(&self.key)
    }
}

/// A lockstep session through the relay, the ends keyed as `keying` says.
fn attacked_session(
    loaded: &LoadedScenario,
    keying: Keying,
    attack: Attack,
) -> (HilSummary, FccReport, Injected, Injected) {
    let (fcc_socket, host_socket) = (bound(), bound());
    let fcc_addr = fcc_socket.local_addr().unwrap().to_string();
    let host_addr = host_socket.local_addr().unwrap().to_string();
    drop((fcc_socket, host_socket));
    let relay = relay(&fcc_addr, &host_addr, attack);
    let fcc_port = UdpTransport::bind(fcc_addr.as_str(), relay.fcc_facing.as_str()).unwrap();
    let host_port = UdpTransport::bind(host_addr.as_str(), relay.host_facing.as_str()).unwrap();
    let (host, fcc) = match keying {
        Keying::None => run_ends(loaded, fcc_port, host_port),
        Keying::Sealed(key) => run_ends(
            loaded,
            fcc_port.with_key(key.clone(), Sender::Fcc),
            host_port.with_key(key.clone(), Sender::Aircraft),
        ),
        Keying::PerCycle(key) => run_ends(
            loaded,
            CycleKeyed {
                port: fcc_port,
                key: key.clone(),
            },
            CycleKeyed {
                port: host_port,
                key: key.clone(),
            },
        ),
    };
    relay.stop.store(true, Ordering::Relaxed);
    let (up, down) = relay.thread.join().unwrap();
    (host, fcc, up, down)
}

/// Both ends of a lockstep session, each on its own thread.
fn run_ends<F: BusPort, H: BusPort>(
    loaded: &LoadedScenario,
    fcc_port: F,
    host_port: H,
) -> (HilSummary, FccReport) {
    ftc_tests::both_ends(loaded, fcc_port, &fcc_config(), host_port, &host_config())
}

struct Reference {
    state_hash: String,
    outputs_digest: String,
    faults: Vec<FaultSummary>,
}

fn reference(loaded: &LoadedScenario) -> Reference {
    let loaded = loaded.clone();
    std::thread::Builder::new()
        .stack_size(16 << 20)
        .spawn(move || {
            let mut sim = Simulation::new(&loaded).unwrap();
            let mut digest = OutputDigest::default();
            let mut assessment = Assessment::new(&loaded.scenario);
            while !sim.finished() {
                let record = *sim.step();
                digest.add(&record.fcc);
                assessment.observe(record.t_s, &record.fcc, &record.plant, None);
            }
            Reference {
                state_hash: format!("{:016x}", ftc_host::sim::state_hash(&sim)),
                outputs_digest: format!("{:016x}", digest.value()),
                faults: assessment.finish(0).faults,
            }
        })
        .unwrap()
        .join()
        .unwrap()
}

/// The attacked session computed what the clean one computes, and isolated only the real
/// fault.
fn assert_undisturbed(host: &mut HilSummary, fcc: &FccReport, clean: &Reference) {
    assert_eq!(fcc.timing.cycles, 900);
    assert_eq!(fcc.outputs_digest, clean.outputs_digest);
    host.complete_with(fcc);
    assert_eq!(host.state_hash.as_deref(), Some(clean.state_hash.as_str()));
    assert_eq!(fcc.faults, clean.faults);
    assert!(fcc.false_alarms.is_empty(), "{:?}", fcc.false_alarms);
    assert!(fcc.faults[0].t_isolate.is_some(), "{:?}", fcc.faults);
    assert_eq!(fcc.timing.incomplete_cycles, 0);
}

#[test]
fn replayed_reordered_and_flooded_datagrams_without_a_key_are_refused_by_cycle() {
    let loaded = scenario();
    let clean = reference(&loaded);
    let (mut host, fcc, up, down) = attacked_session(&loaded, Keying::None, Attack::Mixed);
    // 100 replayed, 1 reordered, 5 × 42 flood datagrams each way.
    assert_eq!((up.injected, down.injected), (311, 311));
    eprintln!("fcc: {}\nhost: {}", fcc.timing, host.timing);
    assert_undisturbed(&mut host, &fcc, &clean);
    let frames = &fcc.timing.frames;
    // Every replayed measurement and cockpit frame: 100 cycles × 17, refused as of the next
    // cycle's code; the reordered one's as of the cycle before.
    assert!(frames.wrong_cycle >= 100 * 17, "{frames:?}");
    assert!(frames.filtered > 0, "the flood's old frames: {frames:?}");
    assert_eq!(frames.queue_overflows, 0);
    assert!(frames.link_fault_cycles >= 100, "{frames:?}");
    let udp = fcc.timing.udp.expect("udp counters");
    assert!(!udp.authenticated);
    assert!(udp.bad_datagrams >= 5, "{udp:?}");
    eprintln!("unauthenticated, FCC side: {frames:?}\n{udp:?}");
    eprintln!("host side: {:?}", host.timing.frames);
}

#[test]
fn with_a_session_key_every_injected_datagram_is_refused_by_the_transport() {
    let loaded = scenario();
    let clean = reference(&loaded);
    let key = LinkKey::new(&[0x3c; 32]).unwrap();
    let (mut host, fcc, up, down) = attacked_session(&loaded, Keying::Sealed(&key), Attack::Mixed);
    assert_eq!((up.injected, down.injected), (311, 311));
    assert_undisturbed(&mut host, &fcc, &clean);
    for (side, timing, injected) in [("fcc", &fcc.timing, up), ("host", &host.timing, down)] {
        let udp = timing.udp.expect("udp counters");
        assert!(udp.authenticated, "{side}");
        // Replays, the reordered one and the flood's copies: sequence numbers already taken;
        // the garbage: length.
        assert_eq!(udp.stale_sequence, 100 + 1 + 5 * 40, "{side}: {udp:?}");
        assert_eq!(udp.bad_datagrams + udp.bad_tags, 5 * 2, "{side}: {udp:?}");
        assert_eq!(
            u64::from(udp.rejected_datagrams()),
            injected.injected,
            "{side}"
        );
        assert_eq!(
            timing.frames.wrong_cycle, 0,
            "{side}: nothing reached the node"
        );
        assert_eq!(timing.frames.link_fault_cycles, 0, "{side}");
        eprintln!("authenticated, {side} side: {udp:?}");
    }
}

/// The replay CAN frames alone cannot refuse: cycles 100..200 again at 356..456, each with
/// the code of the cycle it lands in and just ahead of that cycle's own frames. Without a key
/// the ends take it for the cycle's data (this is what the next test's key is for: the test can
/// fail); with the key the session authenticates each cycle and computes the clean run's
/// results while refusing every replayed frame.
#[test]
fn a_replay_aligned_on_the_message_code_is_taken_without_a_key_and_refused_by_cycle_authentication()
{
    let loaded = scenario();
    let clean = reference(&loaded);
    let (_, fcc, up, down) = attacked_session(&loaded, Keying::None, Attack::Aligned);
    assert_eq!((up.injected, down.injected), (100, 100));
    assert_ne!(
        fcc.outputs_digest, clean.outputs_digest,
        "without a key the aligned replay reached the FCC as the cycles' own data"
    );
    let key = LinkKey::new(&[0x5e; 32]).unwrap();
    let (mut host, fcc, up, down) =
        attacked_session(&loaded, Keying::PerCycle(&key), Attack::Aligned);
    assert_eq!((up.injected, down.injected), (100, 100));
    eprintln!(
        "cycle-authenticated: fcc {:?}\nhost {:?}",
        fcc.timing.frames, host.timing.frames
    );
    assert_undisturbed(&mut host, &fcc, &clean);
    for (side, frames) in [("fcc", &fcc.timing.frames), ("host", &host.timing.frames)] {
        // Every replayed frame that differs from the genuine one, and each replayed
        // authenticator; no cycle lost.
        assert!(frames.unauthenticated >= 100 * 10, "{side}: {frames:?}");
        assert_eq!(frames.unverified_cycles, 0, "{side}: {frames:?}");
    }
    // One authenticator a cycle each way, in the bus load.
    let other = |t: &hil_bridge::runtime::report::TimingReport| {
        t.bus_load
            .classes
            .iter()
            .find(|c| c.class == "other")
            .map_or(0.0, |c| c.frames_per_cycle)
    };
    assert!(other(&fcc.timing) >= 2.0, "{:?}", fcc.timing.bus_load);
}

/// The two binaries, the FCC reading the key from `--link-key-file` and the aircraft from
/// `FTC_LINK_KEY`: an authenticated session, said so in both reports; a key on one side only
/// is refused by the other (nothing crosses, the FCC gives up at its start timeout).
#[test]
fn both_binaries_take_the_key_from_a_file_or_the_environment_never_argv() {
    use std::process::Command;
    let scenario = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../scenarios/fig7-stuck-aileron.toml"
    );
    let dir = std::env::temp_dir().join(format!("issue20-key-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let key = "8f0c2a5e91d34b7aa6c1e0f2d3b4a5968f0c2a5e91d34b7aa6c1e0f2d3b4a596";
    let key_file = dir.join("link.key");
    std::fs::write(&key_file, format!("{key}\n")).unwrap();
    let run = |fcc_key: bool, host_key: bool, name: &str| {
        let (a, b) = (bound(), bound());
        let fcc_addr = a.local_addr().unwrap().to_string();
        let host_addr = b.local_addr().unwrap().to_string();
        drop((a, b));
        let report = dir.join(format!("{name}-fcc.json"));
        let mut fcc = Command::new(ftc_tests::binary("fcc-hil"));
        fcc.args([
            "--scenario",
            scenario,
            "--duration-s",
            "2",
            "--start-timeout-s",
            "5",
        ])
        .args(["--udp", &fcc_addr, &host_addr])
        .arg("--report")
        .arg(&report)
        .env_remove("FTC_LINK_KEY");
        if fcc_key {
            fcc.arg("--link-key-file").arg(&key_file);
        }
        let mut fcc = fcc.spawn().unwrap();
        let mut host = Command::new(ftc_tests::binary("ftc"));
        host.args([
            "hil",
            scenario,
            "--duration-s",
            "2",
            "--start-timeout-s",
            "5",
        ])
        .args(["--udp", &host_addr, &fcc_addr])
        .arg("--out")
        .arg(dir.join(name))
        .env_remove("FTC_LINK_KEY");
        if host_key {
            host.env("FTC_LINK_KEY", key);
        }
        let host = host.output().unwrap();
        let fcc = fcc.wait().unwrap();
        (host, fcc, report)
    };
    let (host, fcc, report) = run(true, true, "keyed");
    assert!(host.status.success() && fcc.success(), "{host:?}");
    let fcc_report: FccReport =
        serde_json::from_str(&std::fs::read_to_string(&report).unwrap()).unwrap();
    let udp = fcc_report.timing.udp.expect("udp counters");
    assert!(
        udp.authenticated && udp.rejected_datagrams() == 0,
        "{udp:?}"
    );
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("keyed/summary.json")).unwrap())
            .unwrap();
    assert_eq!(summary["timing"]["udp"]["authenticated"], true, "{summary}");
    assert_eq!(summary["timing"]["cycles"], 200);
    assert!(!String::from_utf8_lossy(&host.stderr).contains("unauthenticated"));

    let (host, fcc, _) = run(true, false, "half");
    assert!(!host.status.success() && !fcc.success());
    assert!(
        String::from_utf8_lossy(&host.stderr).contains("is unauthenticated"),
        "{}",
        String::from_utf8_lossy(&host.stderr)
    );
    let _ = std::fs::remove_dir_all(&dir);
}
