//! The FCC core as a Linux target runtime (`fcc-hil`): the in-process run's own `FccNode` (the
//! unchanged `fcc::fcc::FlightControlComputer` behind a `hil_bridge::MeasurementAssembler`),
//! fed by a receive thread through a fixed-capacity queue, and sending its commands, status,
//! monitor frames and heartbeat each cycle.
//!
//! - **Lockstep**: cycle k runs once all 17 frames of counter k (positions, sensors, cockpit)
//!   have arrived, or
//!   when the cycle timeout passes (then on what it has, as a real FCC would); a message gone
//!   stale is not waited for until it is heard again. Its time is
//!   `Instant::of_step(k, T)`, so it computes what the in-process `FccNode` computes.
//! - **Real time**: release j is `anchor + phase + j·T` and runs cycle `k0 + j` (k0: the
//!   first measurement frame's cycle) on whatever arrived. The anchor follows the aircraft's
//!   schedule: it is the earliest `arrival(k) − (k − k0)·T` seen so far, where arrival(k) is
//!   when the receive thread queued the first frame of cycle k, so one late cycle of the
//!   aircraft's does not shift the FCC's phase for good. A release the loop wakes too late for
//!   is skipped and counted; the FCC's time stays the release's, k·T.
//!
//! The cockpit (sidestick, pedals, levers, flight control panel) is a node on the bus: its
//! inputs arrive in the cockpit frames from the aircraft side, which flies the scenario's script
//! or a pilot at the web page. The scenario gives this side only its rate, FDD bank, duration
//! and the faults its report assesses. No frame can make this side panic: every frame goes
//! through the assembler, which counts what it rejects.

use fcc::fcc::replay::OutputDigest;
use fcc::fcc::{FccConfig, FccOutputs};
use hil_bridge::cycle::FCC_INPUT_FRAMES;
use hil_bridge::wire::{Node, NodeState, COMMAND_FRAMES};
use hil_bridge::{encode_heartbeat, Frame, Message, MessageMask, Repr};
use serde::{Deserialize, Serialize};

use super::clock::{now_ns, sleep_until_ns, Schedule};
use super::port::{BusPort, Link};
use super::timing::{Budget, BusLoadMeter, DeadlineMonitor, FrameCounters, Samples, TimingReport};
use super::{cycles_of, Mode, SessionOnBus};
use crate::error::InputError;
use crate::sim::nodes::FccNode;
pub use crate::sim::nodes::FCC_FRAMES;
use crate::sim::run::cycle_time_s;
use crate::sim::scenario::{LoadedScenario, Scenario};
use crate::sim::summary::{Assessment, FalseAlarm, FaultSummary};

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
    assessment: Assessment,
    digest: OutputDigest,
    meter: BusLoadMeter,
    cycles: u64,
    stale: MessageMask,
}

impl FccSide {
    /// The FCC of `loaded` (its rate and FDD bank).
    pub fn new(loaded: &LoadedScenario) -> Result<FccSide, InputError> {
        let scenario = &loaded.scenario;
        let mut config = FccConfig::standard(scenario.fcc_rate_hz);
        config.fdd = loaded.fdd.clone();
        let node = FccNode::new(&config)
            .map_err(|e| InputError::new(format!("FCC configuration: {e:?}")))?;
        Ok(FccSide {
            node,
            scenario: scenario.clone(),
            assessment: Assessment::new(scenario),
            digest: OutputDigest::default(),
            meter: BusLoadMeter::default(),
            cycles: 0,
            stale: MessageMask::EMPTY,
        })
    }

    /// One received frame; `Some((message, counter))` if the assembler took it.
    pub fn accept(&mut self, frame: &Frame) -> Option<(Message, u8)> {
        self.meter.count(frame);
        let message = self.node.receive(frame).ok()?;
        let counter = Repr::parse(frame).ok()?.counter;
        Some((message, counter))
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

    /// The assembler's counters over every message the FCC reads.
    pub fn frame_counters(&self) -> FrameCounters {
        let mut counters = FrameCounters::default();
        for index in COMMAND_FRAMES..COMMAND_FRAMES + FCC_INPUT_FRAMES {
            if let Some(c) = Message::from_index(index).and_then(|m| self.node.counters(m)) {
                counters.add_sequence(&c);
            }
        }
        counters.add_rejects(&self.node.rejected());
        counters
    }
}

/// How an FCC session runs.
#[derive(Clone, Copy, Debug)]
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
}

/// What `fcc-hil` writes at the end of a session.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FccReport {
    /// Scenario name.
    pub scenario: String,
    /// The bus.
    pub bus: String,
    /// FNV-1a digest of every cycle's outputs (`fcc::fcc::replay::OutputDigest`), in hex.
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
}

impl SessionOnBus for FccSession<'_> {
    type Output = FccReport;

    fn run<P: BusPort>(self, port: P) -> anyhow::Result<FccReport> {
        run(port, self.loaded, &self.config, self.bus)
    }
}

struct Progress {
    last_frame_ns: u64,
    have: MessageMask,
}

fn take_frames<P: BusPort>(link: &Link<P>, side: &mut FccSide, counter: u8, p: &mut Progress) {
    while let Some(frame) = link.pop() {
        p.last_frame_ns = now_ns();
        if let Some((message, c)) = side.accept(&frame) {
            if c == counter {
                p.have = p.have.with(message);
            }
        }
    }
}

/// Runs an FCC session on `port`.
pub fn run<P: BusPort>(
    port: P,
    loaded: &LoadedScenario,
    config: &FccSessionConfig,
    bus: String,
) -> anyhow::Result<FccReport> {
    let rate_hz = loaded.scenario.fcc_rate_hz;
    let period_ns = Schedule::period_ns_at(rate_hz);
    let cycles = cycles_of(loaded);
    let mut side = FccSide::new(loaded)?;
    let warmup_cycles = match config.mode {
        Mode::Lockstep => 0,
        Mode::Realtime => super::warm_up(loaded, super::WARMUP_CYCLES)?.cycles,
    };
    let mut link = Link::start(port)?;
    let mut monitor = DeadlineMonitor::new(period_ns);
    let mut latency = Samples::default();
    let mut incomplete = 0u64;
    let mut transmit_failed = 0u64;

    // Announce, and wait for the aircraft's first measurement frame.
    let started_ns = now_ns();
    let mut progress = Progress {
        last_frame_ns: started_ns,
        have: MessageMask::EMPTY,
    };
    let mut first: Option<u8> = None;
    let mut next_announce = started_ns;
    while first.is_none() {
        let now = now_ns();
        if now >= started_ns.saturating_add(config.start_timeout_ns) {
            anyhow::bail!(
                "no measurement frame from the aircraft within {} s",
                config.start_timeout_ns / 1_000_000_000
            );
        }
        if now >= next_announce {
            link.send(&[encode_heartbeat(Node::Fcc, NodeState::Initialising, 0)]);
            next_announce = now.saturating_add(ANNOUNCE_PERIOD_NS);
        }
        link.wait_until(next_announce.min(started_ns.saturating_add(config.start_timeout_ns)));
        while let Some(frame) = link.pop() {
            if let Some((message, counter)) = side.accept(&frame) {
                first.get_or_insert(counter);
                if Some(counter) == first {
                    progress.have = progress.have.with(message);
                }
            }
        }
    }
    let anchor_ns = now_ns();
    progress.last_frame_ns = anchor_ns;
    let k0 = match config.mode {
        Mode::Lockstep => 0,
        Mode::Realtime => u64::from(first.unwrap_or(0)),
    };
    let mut schedule = Schedule::new(anchor_ns.saturating_add(config.phase_ns), period_ns);
    if let Some(first) = first {
        // The first cycle's arrival was taken by the wait above; the anchor is its pop time.
        let _ = link.take_first_arrival(first);
    }
    let mut ended_early = false;
    let mut j = 0u64;
    while k0 + j < cycles {
        let k = k0 + j;
        let counter = k as u8;
        let (release, start) = match config.mode {
            Mode::Lockstep => {
                let until = now_ns().saturating_add(config.cycle_timeout_ns);
                loop {
                    take_frames(&link, &mut side, counter, &mut progress);
                    if progress.have.covers(side.awaited()) {
                        break;
                    }
                    if !link.wait_until(until) {
                        take_frames(&link, &mut side, counter, &mut progress);
                        break;
                    }
                }
                let now = now_ns();
                (now, now)
            }
            Mode::Realtime => {
                let release = schedule.release_ns(j);
                sleep_until_ns(release);
                let start = now_ns();
                let due = schedule.index_at(start);
                if due > j {
                    monitor.skip(due - j);
                    j = due;
                    continue;
                }
                take_frames(&link, &mut side, counter, &mut progress);
                (release, start)
            }
        };
        if !progress.have.covers(FCC_INPUTS) {
            incomplete += 1;
        }
        if start.saturating_sub(progress.last_frame_ns) > config.idle_timeout_ns {
            ended_early = true;
            break;
        }
        if config.mode == Mode::Realtime {
            // Half the counter space away from this cycle: no arrival older than that is kept.
            let _ = link.take_first_arrival(counter.wrapping_add(128));
            if let Some(arrival) = link.take_first_arrival(counter) {
                let anchor = arrival
                    .saturating_sub(j.saturating_mul(period_ns))
                    .saturating_add(config.phase_ns);
                // Earlier by less than a period: the aircraft's schedule, not a stray frame.
                if anchor < schedule.start_ns && schedule.start_ns - anchor < period_ns {
                    schedule.start_ns = anchor;
                }
            }
        }
        let frames = side.step(k);
        let report = link.send(&frames);
        transmit_failed += u64::from(report.failed);
        let end = now_ns();
        match config.mode {
            Mode::Lockstep => monitor.record_unpaced(start, end),
            Mode::Realtime => monitor.record(release, start, end),
        }
        latency.push(end.saturating_sub(release));
        progress.have = MessageMask::EMPTY;
        j += 1;
    }
    let wall_ns = now_ns().saturating_sub(anchor_ns);
    let mut frames = side.frame_counters();
    frames.queue_overflows = u64::from(link.overflows());
    frames.receive_errors = u64::from(link.receive_errors());
    frames.transmit_failed = transmit_failed;
    let deadlines = monitor.report();
    let mut timing = TimingReport {
        side: "fcc".into(),
        mode: config.mode,
        rate_hz,
        cycles: side.cycles,
        warmup_cycles,
        wall_time_s: wall_ns as f64 / 1e9,
        latency_us: latency.percentiles(),
        missed_deadlines: match config.mode {
            Mode::Lockstep => incomplete,
            Mode::Realtime => deadlines.missed_deadlines,
        },
        deadlines,
        incomplete_cycles: incomplete,
        frames,
        bus_load: side.meter.report(side.cycles, rate_hz),
        budget: None,
    };
    if !config.budget.is_empty() {
        timing.budget = Some(config.budget.check(&timing));
    }
    let summary = side.assessment.clone().finish(0);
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
        ended_early,
        timing,
    })
}
