//! The FCC core as a Linux target runtime (`fcc-hil`): the in-process run's own
//! `hil_bridge::FccNode` (the unchanged `fcc::FlightControlComputer` behind a
//! `hil_bridge::MeasurementAssembler`), fed by a receive thread through a fixed-capacity queue,
//! and sending its commands, status, monitor frames and heartbeat each cycle. The loop is
//! `hil_bridge::runtime::session`'s, as the FCC's role ([`Role::Fcc`]); this side adds its
//! node's bookkeeping, its handshake (announcing itself until the aircraft's first frame) and
//! its [`Anchor`].
//!
//! - **Lockstep**: cycle k runs once all 17 frames of counter k (positions, sensors, cockpit)
//!   have arrived, or when the cycle timeout passes (then on what it has, as a real FCC
//!   would); a message gone stale is not waited for until it is heard again. Its time is
//!   `Instant::of_step(k, T)`, so it computes what the in-process `FccNode` computes.
//! - **Real time**: release j is `anchor + phase + j·T` and runs cycle `k0 + j` (k0: the
//!   first measurement frame's cycle) on whatever arrived. The anchor follows the aircraft's
//!   schedule ([`Anchor`]) from `arrival(k) − (k − k0)·T`, where arrival(k) is when the receive
//!   thread queued the first frame of cycle k: at once to an earlier one (by less than a
//!   period), and once a window of [`ANCHOR_WINDOW_CYCLES`] cycles agrees, later (by a quarter
//!   period at most a window) or earlier by more, so that neither one late cycle of the
//!   aircraft's nor a cold or delayed start shifts the FCC's phase for the whole session. A
//!   release the loop wakes too late for is skipped and counted; the FCC's time stays the
//!   release's, k·T. Before the session it warms up ([`warm_up`]) on the recorded flight the
//!   Cortex-M4F build replays, without a plant.
//!
//! The cockpit (sidestick, pedals, levers, flight control panel) is a node on the bus: its
//! inputs arrive in the cockpit frames from the aircraft side, which flies the scenario's script
//! or a pilot at the web page. The scenario gives this side only its rate, FDD bank, duration
//! and the faults its report assesses. No frame can make this side panic: every frame goes
//! through the assembler, which counts what it rejects.
//!
//! With an interrupt ([`FccSessionConfig::interrupt`]) a signal stops the session at the end
//! of its cycle: the frame log is closed whole and the report covers the cycles run, marked
//! `interrupted`.

use fcc::replay::{OutputDigest, Record, RECORD_BYTES};
use fcc::FccOutputs;
use ftc_scenario::error::InputError;
use ftc_scenario::{cycle_time_s, cycles_of, FalseAlarm, FaultAssessment, FaultSummary};
use ftc_scenario::{LoadedScenario, Scenario};
use hil_bridge::cycle::FCC_INPUT_FRAMES;
use hil_bridge::runtime::clock::{now_ns, Schedule};
use hil_bridge::runtime::gate::is_authenticator;
use hil_bridge::runtime::interrupt::{Interrupt, Interruption};
use hil_bridge::runtime::link::{BusPort, Link};
use hil_bridge::runtime::recorded::{FrameLog, LogTarget, Recorded};
use hil_bridge::runtime::report::{Budget, TimingReport};
use hil_bridge::runtime::session::{
    self, Role, SessionConfig, SessionError, SessionSide, Start, WarmUp, WARMUP_CYCLES,
};
use hil_bridge::runtime::timing::{BusLoadMeter, FrameCounters};
use hil_bridge::runtime::Mode;
use hil_bridge::wire::{Node, NodeState, COMMAND_FRAMES};
use hil_bridge::{
    encode_cockpit, encode_heartbeat, encode_measurements, FccNode, Frame, Message, MessageMask,
    Repr,
};
use serde::{Deserialize, Serialize};

use crate::anchor::Anchor;
use crate::cli::SessionOnBus;

/// All 17 messages the FCC reads: positions, sensors, cockpit (rows 8..25 of the table).
const FCC_INPUTS: MessageMask = MessageMask::rows(COMMAND_FRAMES, FCC_INPUT_FRAMES);

/// How often the FCC announces itself while it waits for the aircraft (ns).
const ANNOUNCE_PERIOD_NS: u64 = 100_000_000;

/// The FCC node with its bus bookkeeping: the outputs digest, the assessment of the
/// scenario's faults, the bus-load meter.
#[derive(Debug)]
pub struct FccSide {
    node: FccNode,
    scenario: Scenario,
    assessment: FaultAssessment,
    digest: OutputDigest,
    meter: BusLoadMeter,
    cycles: u64,
    stale: MessageMask,
}

impl FccSide {
    /// The FCC of `loaded` (its rate and FDD bank).
    pub fn new(loaded: &LoadedScenario) -> Result<FccSide, InputError> {
        let scenario = &loaded.scenario;
        let node = FccNode::new(&loaded.fcc_config())
            .map_err(|e| InputError::new(format!("FCC configuration: {e:?}")))?;
        Ok(FccSide {
            node,
            scenario: scenario.clone(),
            assessment: FaultAssessment::new(scenario),
            digest: OutputDigest::default(),
            meter: BusLoadMeter::default(),
            cycles: 0,
            stale: MessageMask::EMPTY,
        })
    }

    /// One received frame for cycle `k`: the message if the assembler took it (a frame of
    /// any other cycle it refuses and counts).
    pub fn accept(&mut self, frame: &Frame, k: u64) -> Option<Message> {
        self.meter.count(frame);
        self.node.receive(frame, k).ok()
    }

    /// Cycle k: the FCC runs on what arrived; returns the frames to send.
    pub fn step(&mut self, k: u64) -> Vec<Frame> {
        let (outputs, frames) = self.node.step(k);
        let outputs = *outputs;
        self.stale = self
            .node
            .last_measurements()
            .map_or(MessageMask::EMPTY, |m| m.stale);
        self.digest.add(&outputs);
        self.assessment
            .observe_fcc(cycle_time_s(&self.scenario, k), &outputs);
        self.cycles += 1;
        for frame in &frames {
            self.meter.count(frame);
        }
        frames.to_vec()
    }

    /// The messages a lockstep cycle waits for: all 17 but those gone stale (a silent node is
    /// not waited for until it is heard again, or every cycle would time out).
    pub fn awaited(&self) -> MessageMask {
        FCC_INPUTS.without(self.stale)
    }

    /// The last outputs.
    pub fn outputs(&self) -> &FccOutputs {
        self.node.outputs()
    }

    /// The assembler's counters over every message the FCC reads, and its link faults.
    pub fn frame_counters(&self) -> FrameCounters {
        let mut counters = FrameCounters::of_node(
            COMMAND_FRAMES..COMMAND_FRAMES + FCC_INPUT_FRAMES,
            |m| self.node.counters(m),
            &self.node.rejected(),
        );
        counters.link_fault_cycles = self.node.link_fault_cycles();
        counters
    }
}

/// How an FCC session runs.
#[derive(Clone, Debug)]
pub struct FccSessionConfig {
    /// Lockstep or real time.
    pub mode: Mode,
    /// How long to wait for the aircraft's first frame (ns).
    pub start_timeout_ns: u64,
    /// Lockstep: how long to wait for a complete measurement cycle (ns).
    pub cycle_timeout_ns: u64,
    /// Real time: release j is this long after the first frame's arrival plus j·T (ns).
    pub phase_ns: u64,
    /// The session ends when nothing has arrived for this long (ns).
    pub idle_timeout_ns: u64,
    /// The limits the session is held to.
    pub budget: Budget,
    /// Polled before each cycle (and while waiting for the aircraft): once raised, the
    /// session stops there.
    pub interrupt: Option<Interrupt>,
}

/// What `fcc-hil` writes at the end of a session.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FccReport {
    /// Scenario name.
    pub scenario: String,
    /// The bus.
    pub bus: String,
    /// FNV-1a digest of every cycle's outputs (`fcc::replay::OutputDigest`), in hex.
    pub outputs_digest: String,
    /// The raw bits of the last cycle's 24 commands (they complete `ftc run`'s state hash,
    /// which the aircraft side cannot compute from the quantised commands on the bus).
    pub last_commands_bits: Vec<u32>,
    /// The scenario's faults and what the FCC made of them (as `summary.json` reports them).
    pub faults: Vec<FaultSummary>,
    /// Inputs isolated without a fault.
    pub false_alarms: Vec<FalseAlarm>,
    /// The session ended early: the aircraft went silent.
    pub ended_early: bool,
    /// The session was stopped by a signal before its end: which, after how many cycles, at
    /// what simulated time (cycles run × T); absent for a session run to its end.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub interrupted: Option<Interruption>,
    /// Timing.
    pub timing: TimingReport,
}

/// An FCC session of `loaded` on a port.
#[derive(Debug)]
pub struct FccSession<'a> {
    /// The scenario (rate, FDD bank, duration, the faults to assess).
    pub loaded: &'a LoadedScenario,
    /// How it runs.
    pub config: FccSessionConfig,
    /// The bus, for the report.
    pub bus: String,
    /// Where every frame of the session goes in candump `-l` format, if anywhere.
    pub candump: Option<LogTarget>,
}

impl SessionOnBus for FccSession<'_> {
    type Output = FccReport;

    fn run<P: BusPort>(self, port: P) -> anyhow::Result<FccReport> {
        run(
            port,
            self.loaded,
            &self.config,
            self.bus,
            self.candump.as_ref(),
        )
    }
}

/// The FCC side as the session loop drives it: its node, its start handshake, its anchor.
struct OnBus<'a> {
    side: &'a mut FccSide,
    anchor: Anchor,
    start_timeout_ns: u64,
    phase_ns: u64,
    /// The frames the handshake handed to the node, for a frame log.
    handshake: Vec<Frame>,
    interrupt: Option<Interrupt>,
}

impl SessionSide for OnBus<'_> {
    const ROLE: Role = Role::Fcc;

    /// Announces the FCC with its heartbeat every [`ANNOUNCE_PERIOD_NS`] until the aircraft's
    /// first measurement frame; release 0 follows that frame's arrival by the phase.
    fn start<P: BusPort>(&mut self, link: &mut Link<P>, mode: Mode) -> Result<Start, SessionError> {
        let started_ns = now_ns();
        let give_up_ns = started_ns.saturating_add(self.start_timeout_ns);
        let mut have = MessageMask::EMPTY;
        let mut first: Option<u8> = None;
        let mut next_announce = started_ns;
        while first.is_none() {
            if self.stop_requested() {
                return Err(SessionError::Interrupted);
            }
            let now = now_ns();
            if now >= give_up_ns {
                return Err(SessionError::Silent {
                    awaited: "measurement frame",
                    partner: "aircraft",
                    timeout_ns: self.start_timeout_ns,
                });
            }
            if now >= next_announce {
                link.send(&[encode_heartbeat(Node::Fcc, NodeState::Initialising, 0)]);
                next_announce = now.saturating_add(ANNOUNCE_PERIOD_NS);
            }
            link.wait_until(next_announce.min(give_up_ns));
            while let Some(frame) = link.pop() {
                if is_authenticator(&frame) {
                    // The first cycle is not authenticated (`hil_bridge::runtime::gate`).
                    self.side.meter.count(&frame);
                    self.handshake.push(frame);
                    continue;
                }
                // The first measurement frame names the first cycle; the rest of the handshake
                // is taken for it.
                let code = Repr::parse(&frame)
                    .ok()
                    .filter(|r| FCC_INPUTS.contains(r.message))
                    .map(|r| r.counter);
                if let Some(cycle) = first.or(code) {
                    if let Some(message) = self.side.accept(&frame, u64::from(cycle)) {
                        first = Some(cycle);
                        have = have.with(message);
                    }
                } else {
                    self.side.meter.count(&frame);
                }
                self.handshake.push(frame);
            }
        }
        let popped_ns = now_ns();
        // The schedule starts from the first frame's arrival as the receive thread stamped it:
        // its pop time, after this thread's wake-up, was later by that wake-up, and the first
        // two releases (before the anchor's rule 1 sees an arrival) ran that much late. In the
        // guest the aircraft then waited 6.6-7.1 ms for those cycles' commands against 4 ms
        // after.
        let anchor_ns = first
            .and_then(|counter| link.take_first_arrival(counter))
            .filter(|&arrival| arrival <= popped_ns)
            .unwrap_or(popped_ns);
        Ok(Start {
            release0_ns: anchor_ns.saturating_add(self.phase_ns),
            first_cycle: match mode {
                Mode::Lockstep => 0,
                Mode::Realtime => u64::from(first.unwrap_or(0)),
            },
            origin_ns: anchor_ns,
            have,
            last_frame_ns: popped_ns,
        })
    }

    fn receive(&mut self, frame: &Frame, k: u64) -> Option<Message> {
        self.side.accept(frame, k)
    }

    fn refuse_early(&mut self, frame: &Frame) {
        self.side.meter.count(frame);
        self.side.node.refuse_early(frame);
    }

    fn awaited(&self) -> MessageMask {
        self.side.awaited()
    }

    fn required(&self) -> MessageMask {
        FCC_INPUTS
    }

    fn step(&mut self, k: u64) -> Vec<Frame> {
        self.side.step(k)
    }

    fn follow(&mut self, schedule: &mut Schedule, j: u64, arrival_ns: u64) {
        self.anchor.observe(schedule, j, arrival_ns);
    }

    fn handshake_frames(&mut self) -> Vec<Frame> {
        std::mem::take(&mut self.handshake)
    }

    fn stop_requested(&self) -> bool {
        self.interrupt
            .as_ref()
            .is_some_and(|i| i.received().is_some())
    }

    fn refused_unseen(&mut self, frames: u32) {
        self.side.node.refused_unseen(frames);
    }

    fn frame_counters(&self) -> FrameCounters {
        self.side.frame_counters()
    }

    fn meter(&self) -> &BusLoadMeter {
        &self.side.meter
    }
}

/// Runs an FCC session on `port`.
pub fn run<P: BusPort>(
    port: P,
    loaded: &LoadedScenario,
    config: &FccSessionConfig,
    bus: String,
    candump: Option<&LogTarget>,
) -> anyhow::Result<FccReport> {
    let rate_hz = loaded.scenario.fcc_rate_hz;
    let mut side = FccSide::new(loaded)?;
    let warmup_cycles = match config.mode {
        Mode::Lockstep => 0,
        Mode::Realtime => warm_up(loaded, WARMUP_CYCLES)?.cycles,
    };
    let session = SessionConfig {
        mode: config.mode,
        rate_hz,
        cycles: cycles_of(loaded),
        wait_timeout_ns: config.cycle_timeout_ns,
        window_ns: 0,
        idle_timeout_ns: Some(config.idle_timeout_ns),
        warmup_cycles,
        budget: config.budget,
    };
    let mut on_bus = OnBus {
        side: &mut side,
        anchor: Anchor::new(Schedule::period_ns_at(rate_hz), config.phase_ns),
        start_timeout_ns: config.start_timeout_ns,
        phase_ns: config.phase_ns,
        handshake: Vec::new(),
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
    let summary = side.assessment.clone().finish();
    let interrupted = outcome
        .interrupted
        .then(|| config.interrupt.as_ref().and_then(Interrupt::received))
        .flatten()
        .map(|signal| Interruption {
            signal,
            cycles: side.cycles,
            t_s: side.cycles as f64 * loaded.scenario.fcc_period_s(),
        });
    Ok(FccReport {
        scenario: loaded.scenario.name.clone(),
        bus,
        outputs_digest: format!("{:016x}", side.digest.value()),
        last_commands_bits: side
            .outputs()
            .commands
            .iter()
            .map(|c| c.to_bits())
            .collect(),
        faults: summary.faults,
        false_alarms: summary.false_alarms,
        ended_early: outcome.ended_early,
        interrupted,
        timing: outcome.timing,
    })
}

/// The recorded flight the FCC warms up on: the 4 s of closed-loop inputs at 100 Hz that the
/// Cortex-M4F build replays (firmware/tests/replay.rs made it).
const RECORDING: &[u8] = include_bytes!("../../firmware/mps2/recording.bin");

/// Runs `cycles` untimed cycles of the FCC side's code on a throwaway [`FccSide`] of `loaded`:
/// each cycle one record of the recorded flight (from its start, again from there if `cycles`
/// outlasts it) goes through the aircraft's encoders as the cycle's measurement and cockpit
/// frames, then the FCC's assembler, step, encoders, digest, assessment and bus-load meter.
/// Frames pass in memory, never through the port, because any frame on the bus would reach
/// the aircraft's assemblers and counters; the port's receive path is already exercised by the
/// frames the handshake waits for. No plant is needed, and nothing of the session's own node
/// is touched, so the session computes what it would without it.
pub fn warm_up(loaded: &LoadedScenario, cycles: u64) -> Result<WarmUp, InputError> {
    let mut fcc = FccSide::new(loaded)?;
    let records = RECORDING
        .chunks_exact(RECORD_BYTES)
        .filter_map(Record::decode);
    let mut complete = 0;
    for (k, record) in (0..cycles).zip(records.cycle()) {
        let counter = k as u8;
        let inputs = &record.inputs;
        let mut have = MessageMask::EMPTY;
        let frames = encode_measurements(&inputs.measurements, counter)
            .into_iter()
            .chain(encode_cockpit(&inputs.pilot, &inputs.modes, counter));
        for frame in frames {
            if let Some(message) = fcc.accept(&frame, k) {
                have = have.with(message);
            }
        }
        if have.covers(FCC_INPUTS) {
            complete += 1;
        }
        let _ = fcc.step(k);
    }
    Ok(WarmUp { cycles, complete })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_warm_up_runs_the_recorded_flight_through_the_fccs_frames_every_cycle() {
        let loaded = ftc_scenario::load(std::path::Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../scenarios/fig7-stuck-aileron.toml"
        )))
        .expect("scenario");
        assert_eq!(RECORDING.len() % RECORD_BYTES, 0);
        // Past the recording's 400 cycles it starts again.
        let warm = warm_up(&loaded, 450).expect("warm-up");
        assert_eq!(
            warm,
            WarmUp {
                cycles: 450,
                complete: 450
            }
        );
    }
}
