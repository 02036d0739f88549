//! The aircraft on the bus (`ftc hil`): the plant with its actuator nodes (ACE1–4), sensor
//! node (ADIRU) and cockpit, which is the in-process run's own `AircraftNode`, exchanging
//! frames with `fcc-hil` over SocketCAN or UDP.
//!
//! Cycle k:
//! 1. send the 14 measurement frames and the 3 cockpit frames of cycle k (the scenario's
//!    script, or the pilot at the web page) and the heartbeats of ACE1–4, the ADIRU and the
//!    cockpit;
//! 2. take every frame that arrives until all eight command frames of counter k are in
//!    (lockstep: or the command timeout passes; real time: or the command window closes),
//!    handing each to the actuator nodes' assembler, which keeps or rejects it;
//! 3. the actuator nodes apply the commands and the plant advances one period.
//!
//! The loop is `hil_bridge::runtime::session`'s, as the aircraft's role ([`Role::Aircraft`]);
//! this side adds its node's bookkeeping, the web page and its handshake (the FCC's
//! announcement). In lockstep the loop runs as fast as the two processes exchange frames and
//! the result is the in-process run's to the bit. In real time release k is `start + k·T` and
//! a late cycle is run at once (the plant cannot skip time), so the schedule never drifts.
//!
//! The session watches the FCC's status frames: the fault state of each input as the bus
//! carries it (`FCC_FAULT_STATES`), with the cycle each change arrived for. With `--viz` it
//! serves the same web page as `ftc run --viz`, from the plant and the FCC's status and monitor
//! frames; the panel's faults act on this side's plant, the pilot's inputs go to the FCC in
//! the cockpit frames. Pause is refused: the FCC keeps its own time.
//!
//! With an interrupt ([`HostSessionConfig::interrupt`]) a signal stops the session at the end
//! of its cycle: the frame log is closed whole, and the summary covers the cycles run, with
//! the panel's faults, marked `interrupted`.

use fcc::inputs::{Input, INPUT_COUNT};
use fcc::time::Instant;
use fcc_hil::cli::SessionOnBus;
use fcc_hil::FccReport;
use ftc_scenario::error::InputError;
use ftc_scenario::{cycles_of, LoadedScenario};
use hil_bridge::runtime::clock::{lock_memory_for_realtime, now_ns, Schedule};
use hil_bridge::runtime::interrupt::{Interrupt, Interruption};
use hil_bridge::runtime::link::{BusPort, Link};
use hil_bridge::runtime::recorded::{FrameLog, LogTarget, Recorded};
use hil_bridge::runtime::report::{Budget, TimingReport};
use hil_bridge::runtime::session::{
    self, Role, SessionConfig, SessionError, SessionSide, Start, WarmUp, WARMUP_CYCLES,
};
use hil_bridge::runtime::timing::{BusLoadMeter, FrameCounters};
use hil_bridge::runtime::Mode;
use hil_bridge::wire::{Body, ChannelIndication, Node, NodeState, COMMAND_FRAMES};
use hil_bridge::{FccNode, Frame, Message, MessageMask, Repr};
use serde::{Deserialize, Serialize};

use crate::aircraft::Aircraft;
use crate::assessment::fnv1a;
use crate::live::Live;

/// All eight command messages (rows 0..8 of the message table).
const ALL_COMMANDS: MessageMask = MessageMask::rows(0, COMMAND_FRAMES);

/// A fault injected from the fault control panel during the session.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PanelFault {
    /// The input.
    pub actuator: String,
    /// The fault's kind as scenario files name it (`stuck_at`, `runaway`, ...).
    #[serde(rename = "type")]
    pub fault_type: String,
    /// When it began to act (s).
    pub t_on: f64,
}

/// A change of an input's fault state as the FCC's status frames carried it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BusFaultEvent {
    /// The input.
    pub input: String,
    /// `healthy`, `suspected`, `failed` or `unmonitored`.
    pub state: String,
    /// The FCC cycle the frame belongs to.
    pub cycle: u64,
    /// Its time, k·T (s).
    pub t_s: f64,
}

fn state_name(state: ChannelIndication) -> &'static str {
    match state {
        ChannelIndication::Healthy => "healthy",
        ChannelIndication::Suspected => "suspected",
        ChannelIndication::Failed => "failed",
        ChannelIndication::Unmonitored => "unmonitored",
    }
}

/// What `ftc hil` writes as `summary.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct HilSummary {
    /// Scenario name.
    pub scenario: String,
    /// Seed.
    pub seed: u64,
    /// Simulated duration (s).
    pub duration_s: f64,
    /// FCC rate (Hz).
    pub fcc_rate_hz: u32,
    /// Lockstep or real time.
    pub mode: Mode,
    /// The bus.
    pub bus: String,
    /// Cycles run.
    pub cycles: u64,
    /// The session was stopped by a signal before its end: which, after how many cycles, at
    /// what simulated time; absent for a session run to its end.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub interrupted: Option<Interruption>,
    /// `ftc run`'s hash of the final state (plant state bits and the FCC's last commands),
    /// hex; present when the FCC's report was given (`--fcc-report`), as only the FCC holds
    /// its commands unquantised.
    pub state_hash: Option<String>,
    /// FNV-1a of the plant's state bits alone, hex.
    pub plant_state_hash: String,
    /// The FCC's fault summary, from its report (`--fcc-report`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub faults: Option<Vec<ftc_scenario::FaultSummary>>,
    /// Fault states as the FCC reported them on the bus.
    pub bus_fault_states: Vec<BusFaultEvent>,
    /// Faults injected from the web page's fault control panel (`--viz`); the FCC's report
    /// cannot know them, its `faults` are the scenario's.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub panel_faults: Vec<PanelFault>,
    /// Timing.
    pub timing: TimingReport,
    /// The plant's final raw state bits (not written).
    #[serde(skip)]
    pub plant_bits: Vec<u64>,
}

/// How a host session runs.
#[derive(Clone, Debug)]
pub struct HostSessionConfig {
    /// Lockstep or real time.
    pub mode: Mode,
    /// How long to wait for the FCC to announce itself (ns).
    pub start_timeout_ns: u64,
    /// Lockstep: how long to wait for a cycle's commands (ns).
    pub command_timeout_ns: u64,
    /// Real time: commands count for cycle k if they arrive by release k plus this (ns).
    pub command_window_ns: u64,
    /// The limits the session is held to.
    pub budget: Budget,
    /// Serve the web page (3-D view, cockpit displays, fault control panel, manual flying).
    pub viz: Option<crate::viz::VizConfig>,
    /// Polled before each cycle (and while waiting for the FCC): once raised, the session
    /// stops there.
    pub interrupt: Option<Interrupt>,
}

/// The aircraft with its bus bookkeeping.
#[derive(Debug)]
pub struct HostSide {
    aircraft: Aircraft,
    meter: BusLoadMeter,
    period_us: u64,
    fault_states: [ChannelIndication; INPUT_COUNT],
    events: Vec<BusFaultEvent>,
    cycle: u64,
}

impl HostSide {
    /// The aircraft of `loaded`.
    pub fn new(loaded: &LoadedScenario) -> Result<HostSide, InputError> {
        let aircraft = Aircraft::new(&loaded.scenario)?;
        // The FCC's configuration is refused here as `ftc run` refuses it, before the session
        // waits for an FCC that would refuse it too.
        fcc::FlightControlComputer::new(&loaded.fcc_config()).map_err(|e| loaded.fcc_refused(e))?;
        Ok(HostSide {
            aircraft,
            meter: BusLoadMeter::default(),
            period_us: 1_000_000 / u64::from(loaded.scenario.fcc_rate_hz.max(1)),
            fault_states: [ChannelIndication::Healthy; INPUT_COUNT],
            events: Vec::new(),
            cycle: 0,
        })
    }

    /// Step 1 of cycle k: the frames to send.
    pub fn transmit(&mut self) -> Vec<Frame> {
        let frames = self.aircraft.transmit().to_vec();
        for frame in &frames {
            self.meter.count(frame);
        }
        frames
    }

    /// Step 2: one received frame; returns the command message it completed for this cycle.
    pub fn receive(&mut self, frame: &Frame) -> Option<Message> {
        self.meter.count(frame);
        let parsed = Repr::parse(frame);
        if let Ok(Repr {
            body: Body::Heartbeat(NodeState::Initialising),
            message,
            ..
        }) = parsed
        {
            // The FCC's announcements before its first cycle (counter 0, which its first
            // cycle's heartbeat repeats): its presence, not data of a cycle.
            if message == Message::heartbeat(Node::Fcc) {
                return None;
            }
        }
        // Rejected frames are counted by the assemblers and change nothing.
        let accepted = self.aircraft.node_mut().receive(frame).ok();
        let repr = parsed.ok()?;
        accepted?;
        if let Body::ChannelStates(states) = repr.body {
            let behind = (self.cycle as u8).wrapping_sub(repr.counter);
            let cycle = self.cycle.saturating_sub(u64::from(behind));
            for (k, (&now, was)) in states.iter().zip(self.fault_states.iter_mut()).enumerate() {
                if now != *was {
                    *was = now;
                    self.events.push(BusFaultEvent {
                        input: Input::from_index(k).map_or("?", Input::name).to_string(),
                        state: state_name(now).to_string(),
                        cycle,
                        t_s: Instant::of_step(cycle, self.period_us).as_secs_f64(),
                    });
                }
            }
        }
        (repr.message.index() < COMMAND_FRAMES && repr.counter == self.cycle as u8)
            .then_some(repr.message)
    }

    /// Step 3: the actuators apply the commands, the plant advances.
    pub fn advance(&mut self) {
        self.aircraft.node_mut().advance();
        self.cycle += 1;
    }

    /// The aircraft this drives (its plant, the applied commands, its cockpit).
    pub fn aircraft(&mut self) -> &mut Aircraft {
        &mut self.aircraft
    }

    /// The hash of the plant's state bits.
    pub fn plant_state_hash(&self) -> String {
        format!("{:016x}", fnv1a(self.aircraft.plant().state_bits()))
    }

    /// Frame counters of the aircraft side: every message it receives from the FCC.
    pub fn frame_counters(&self) -> FrameCounters {
        let aircraft = self.aircraft.node();
        FrameCounters::of_node(
            0..hil_bridge::wire::MESSAGE_COUNT,
            |m| aircraft.counters(m),
            &aircraft.rejected(),
        )
    }

    /// Fault-state changes seen on the bus.
    pub fn events(&self) -> &[BusFaultEvent] {
        &self.events
    }
}

/// A host session of `loaded` on a port.
#[derive(Debug)]
pub struct HostSession<'a> {
    /// The scenario.
    pub loaded: &'a LoadedScenario,
    /// How it runs.
    pub config: HostSessionConfig,
    /// The bus, for the summary.
    pub bus: String,
    /// Where every frame of the session goes in candump `-l` format, if anywhere.
    pub candump: Option<LogTarget>,
}

impl SessionOnBus for HostSession<'_> {
    type Output = HilSummary;

    fn run<P: BusPort>(self, port: P) -> anyhow::Result<HilSummary> {
        run(
            port,
            self.loaded,
            &self.config,
            self.bus,
            self.candump.as_ref(),
        )
    }
}

/// The serde `kind` of a fault, as scenario files name it.
fn kind_name(fault: &ftc_scenario::ActuatorFault) -> String {
    fault.kind.name().to_string()
}

impl HilSummary {
    /// Completes the summary with the FCC's report of the same session: `ftc run`'s state
    /// hash (the plant state here, the FCC's last commands there) and the fault summary.
    pub fn complete_with(&mut self, fcc: &FccReport) {
        let commands = fcc.last_commands_bits.iter().map(|&bits| u64::from(bits));
        let hash = fnv1a(self.plant_bits.iter().copied().chain(commands));
        self.state_hash = Some(format!("{hash:016x}"));
        self.faults = Some(fcc.faults.clone());
    }
}

/// The aircraft side as the session loop drives it: its node, the web page, its handshake.
struct OnBus<'a> {
    side: &'a mut HostSide,
    live: Live,
    panel_faults: Vec<PanelFault>,
    start_timeout_ns: u64,
    period_ns: u64,
    interrupt: Option<Interrupt>,
}

/// How long a wait for the partner sleeps at most before it looks at the interrupt.
const INTERRUPT_POLL_NS: u64 = 100_000_000;

impl SessionSide for OnBus<'_> {
    const ROLE: Role = Role::Aircraft;

    /// Waits for the FCC's announcement (its heartbeat before its first cycle), drops what
    /// came with it, and releases cycle 0 a period later.
    fn start<P: BusPort>(&mut self, link: &mut Link<P>, _: Mode) -> Result<Start, SessionError> {
        let until = now_ns().saturating_add(self.start_timeout_ns);
        while link.pop().is_none() {
            if self.stop_requested() {
                return Err(SessionError::Interrupted);
            }
            let slice = now_ns().saturating_add(INTERRUPT_POLL_NS).min(until);
            if !link.wait_until(slice) && now_ns() >= until && link.pop().is_none() {
                return Err(SessionError::Silent {
                    awaited: "frame",
                    partner: "FCC",
                    timeout_ns: self.start_timeout_ns,
                });
            }
        }
        while link.pop().is_some() {}
        let start_ns = now_ns().saturating_add(self.period_ns);
        Ok(Start {
            release0_ns: start_ns,
            first_cycle: 0,
            origin_ns: start_ns,
            have: MessageMask::EMPTY,
            last_frame_ns: start_ns,
        })
    }

    /// The panel's requests, then the cycle's measurement, cockpit and heartbeat frames.
    fn transmit(&mut self) -> Vec<Frame> {
        for fault in self.live.handle_requests(self.side.aircraft()) {
            self.panel_faults.push(PanelFault {
                actuator: fault.input.name().to_string(),
                fault_type: kind_name(&fault),
                t_on: fault.t_on_s,
            });
        }
        self.side.transmit()
    }

    fn receive(&mut self, frame: &Frame, _: u64) -> Option<Message> {
        self.side.receive(frame)
    }

    fn refuse_early(&mut self, frame: &Frame) {
        self.side.meter.count(frame);
        let announcement = Repr::parse(frame).is_ok_and(|r| {
            r.message == Message::heartbeat(Node::Fcc)
                && r.body == Body::Heartbeat(NodeState::Initialising)
        });
        // The FCC's announcements before its first cycle are its presence, not a cycle's data.
        if !announcement {
            self.side.aircraft.node_mut().refuse_early(frame);
        }
    }

    fn awaited(&self) -> MessageMask {
        ALL_COMMANDS
    }

    fn step(&mut self, _: u64) -> Vec<Frame> {
        self.side.advance();
        self.live.publish(&self.side.aircraft);
        Vec::new()
    }

    fn stop_requested(&self) -> bool {
        self.interrupt
            .as_ref()
            .is_some_and(|i| i.received().is_some())
    }

    fn frame_counters(&self) -> FrameCounters {
        self.side.frame_counters()
    }

    fn meter(&self) -> &BusLoadMeter {
        &self.side.meter
    }
}

/// Runs a host session on `port`.
pub fn run<P: BusPort>(
    port: P,
    loaded: &LoadedScenario,
    config: &HostSessionConfig,
    bus: String,
    candump: Option<&LogTarget>,
) -> anyhow::Result<HilSummary> {
    if config.mode == Mode::Realtime {
        lock_memory_for_realtime("ftc hil");
    }
    let scenario = &loaded.scenario;
    let rate_hz = scenario.fcc_rate_hz;
    let cycles = cycles_of(loaded);
    let mut side = HostSide::new(loaded)?;
    let warmup_cycles = match config.mode {
        Mode::Lockstep => 0,
        Mode::Realtime => warm_up(loaded, WARMUP_CYCLES)?.cycles,
    };
    let live = Live::start(config.viz.as_ref(), false, scenario.fcc_period_s())?;
    live.refuse_pause();
    let session = SessionConfig {
        mode: config.mode,
        rate_hz,
        cycles,
        wait_timeout_ns: config.command_timeout_ns,
        window_ns: config.command_window_ns,
        idle_timeout_ns: None,
        warmup_cycles,
        budget: config.budget,
    };
    let mut on_bus = OnBus {
        side: &mut side,
        live,
        panel_faults: Vec::new(),
        start_timeout_ns: config.start_timeout_ns,
        period_ns: Schedule::period_ns_at(rate_hz),
        interrupt: config.interrupt.clone(),
    };
    let log = candump
        .map(|target| {
            FrameLog::create(target, config.mode, rate_hz).map_err(|e| {
                anyhow::anyhow!("--candump {}: cannot create: {e}", target.path.display())
            })
        })
        .transpose()?;
    let mut recorded = Recorded::new(&mut on_bus, log);
    let outcome = session::run(&mut recorded, port, &session);
    let logged = recorded.finish();
    let outcome = outcome?;
    logged.map_err(|e| anyhow::anyhow!("--candump: cannot write: {e}"))?;
    let panel_faults = std::mem::take(&mut on_bus.panel_faults);
    drop(on_bus);
    let interrupted = outcome
        .interrupted
        .then(|| config.interrupt.as_ref().and_then(Interrupt::received))
        .flatten()
        .map(|signal| Interruption {
            signal,
            cycles: side.cycle,
            t_s: side.aircraft.plant().time_s(),
        });
    Ok(HilSummary {
        scenario: scenario.name.clone(),
        seed: scenario.seed,
        duration_s: scenario.duration_s,
        fcc_rate_hz: rate_hz,
        mode: config.mode,
        bus,
        cycles: side.cycle,
        interrupted,
        state_hash: None,
        plant_state_hash: side.plant_state_hash(),
        faults: None,
        bus_fault_states: side.events().to_vec(),
        panel_faults,
        timing: outcome.timing,
        plant_bits: side.aircraft.plant().state_bits(),
    })
}

/// Runs `cycles` untimed cycles of the aircraft side's code on a throwaway [`HostSide`] of
/// `loaded` and a bare FCC node: the aircraft's transmit (plant sensors,
/// frame encoding), the FCC's assembler and step, the aircraft's assembler, actuators and plant
/// step and the bus-load meter. Frames pass in memory, never through the port, because any
/// frame on the bus would reach the FCC's assemblers and counters; the port's receive path is
/// already exercised by the announcement the handshake waits for. Nothing of the session's own
/// nodes is touched, so the session computes what it would without it.
pub fn warm_up(loaded: &LoadedScenario, cycles: u64) -> Result<WarmUp, InputError> {
    let mut aircraft = HostSide::new(loaded)?;
    let mut fcc = FccNode::new(&loaded.fcc_config()).map_err(|e| loaded.fcc_refused(e))?;
    let mut complete = 0;
    for k in 0..cycles {
        for frame in aircraft.transmit() {
            let _ = fcc.receive(&frame, k);
        }
        let (_, frames) = fcc.step(k);
        let mut have = MessageMask::EMPTY;
        for frame in &frames {
            if let Some(message) = aircraft.receive(frame) {
                have = have.with(message);
            }
        }
        if have.covers(ALL_COMMANDS) {
            complete += 1;
        }
        aircraft.advance();
    }
    Ok(WarmUp { cycles, complete })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_warm_up_runs_both_nodes_through_their_frames_every_cycle() {
        let loaded = ftc_scenario::load(std::path::Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../scenarios/fig7-stuck-aileron.toml"
        )))
        .expect("scenario");
        let warm = warm_up(&loaded, 5).expect("warm-up");
        assert_eq!(
            warm,
            WarmUp {
                cycles: 5,
                complete: 5
            }
        );
    }
}
