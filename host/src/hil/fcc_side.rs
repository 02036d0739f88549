//! The FCC core as a Linux target runtime (`fcc-hil`): the unchanged
//! `fcc::fcc::FlightControlComputer` behind a `hil_bridge::MeasurementAssembler`, fed by a
//! receive thread through a fixed-capacity queue, and sending its commands, status and
//! heartbeat each cycle.
//!
//! - **Lockstep**: cycle k runs once all 14 measurement frames of counter k have arrived, or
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
//! The cockpit (sidestick, throttle levers, flight control panel) is wired to the FCC, not to
//! the bus: its inputs are the scenario's script, the same function of k·T the in-process run
//! uses. No frame can make this side panic: every frame goes through the assembler, which
//! counts what it rejects.

use fcc::fcc::replay::OutputDigest;
use fcc::fcc::{FccConfig, FccInputs, FccOutputs, FlightControlComputer};
use fcc::inputs::INPUT_COUNT;
use fcc::time::Instant;
use hil_bridge::cycle::MEASUREMENT_FRAMES;
use hil_bridge::wire::{ChannelState, Node, NodeState, COMMAND_FRAMES, STATUS_FRAMES};
use hil_bridge::{
    encode_commands, encode_heartbeat, encode_status, FccStatus, Frame, MeasurementAssembler,
    Message, MessageMask, Repr,
};
use serde::{Deserialize, Serialize};

use super::clock::{now_ns, sleep_until_ns, Schedule};
use super::port::{BusPort, Link};
use super::timing::{Budget, BusLoadMeter, DeadlineMonitor, FrameCounters, Samples, TimingReport};
use super::{cycles_of, Mode, SessionOnBus};
use crate::error::InputError;
use crate::plant::PlantState;
use crate::sim::nodes::{CockpitInputs, STALE_AFTER_CYCLES};
use crate::sim::run::{CycleRecord, Simulation};
use crate::sim::scenario::LoadedScenario;
use crate::sim::summary::{Assessment, FalseAlarm, FaultSummary};

/// Frames the FCC sends a cycle: commands, status, heartbeat.
pub const FCC_FRAMES: usize = COMMAND_FRAMES + STATUS_FRAMES + 1;

/// All 14 measurement messages (rows 8..22 of the message table).
const ALL_MEASUREMENTS: u32 = ((1u32 << MEASUREMENT_FRAMES) - 1) << COMMAND_FRAMES;

/// How often the FCC announces itself while it waits for the aircraft (ns).
const ANNOUNCE_PERIOD_NS: u64 = 100_000_000;

/// The scenario's cockpit script as a function of the cycle.
#[derive(Debug)]
pub struct CockpitScript {
    // The in-process run's own construction, so the initial modes and levers are its values to
    // the bit; its plant is never stepped.
    simulation: Simulation,
    steps_per_cycle: u64,
    step_s: f64,
}

impl CockpitScript {
    /// The script of `loaded` (trims the aircraft once for the initial modes and levers).
    pub fn new(loaded: &LoadedScenario) -> Result<CockpitScript, InputError> {
        let simulation = Simulation::new(loaded)?;
        let step_s = simulation.plant().step_s();
        let steps_per_cycle = (loaded.scenario.fcc_period_s() / step_s).round().max(0.0) as u64;
        Ok(CockpitScript {
            simulation,
            steps_per_cycle,
            step_s,
        })
    }

    /// The time of cycle k as the plant counts it (whole plant steps times the step).
    pub fn t_s(&self, k: u64) -> f64 {
        k.saturating_mul(self.steps_per_cycle) as f64 * self.step_s
    }

    /// The pilot inputs and modes of cycle k.
    pub fn at(&self, k: u64) -> CockpitInputs {
        self.simulation.scripted_cockpit(self.t_s(k))
    }

    /// The trimmed initial state (for the assessment's records, which need one).
    pub fn initial_state(&self) -> PlantState {
        self.simulation.plant().state()
    }
}

/// The wire's 2-bit channel state of each input.
pub fn channel_states(outputs: &FccOutputs) -> [ChannelState; INPUT_COUNT] {
    outputs.status.channels.map(|channel| match channel {
        None => ChannelState::Unmonitored,
        Some(c) if c.state.excluded() => ChannelState::Failed,
        Some(c) if c.state == fcc::fdd::ChannelState::Detected => ChannelState::Suspected,
        Some(_) => ChannelState::Healthy,
    })
}

/// The FCC with its bus assembler, cockpit script and bookkeeping.
#[derive(Debug)]
pub struct FccSide {
    fcc: FlightControlComputer,
    assembler: MeasurementAssembler,
    period_us: u64,
    script: CockpitScript,
    assessment: Assessment,
    record_plant: PlantState,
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
        let fcc = FlightControlComputer::new(&config)
            .map_err(|e| InputError::new(format!("FCC configuration: {e:?}")))?;
        let script = CockpitScript::new(loaded)?;
        Ok(FccSide {
            fcc,
            assembler: MeasurementAssembler::new(STALE_AFTER_CYCLES),
            period_us: 1_000_000 / u64::from(scenario.fcc_rate_hz.max(1)),
            record_plant: script.initial_state(),
            script,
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
        let message = self.assembler.accept(frame).ok()?;
        let counter = Repr::parse(frame).ok()?.counter;
        Some((message, counter))
    }

    /// Cycle k: the FCC runs on what arrived; returns the frames to send.
    pub fn step(&mut self, k: u64) -> Vec<Frame> {
        let measured = self.assembler.finish_cycle();
        self.stale = measured.stale;
        let cockpit = self.script.at(k);
        let inputs = FccInputs {
            measurements: measured.measurements,
            pilot: cockpit.pilot,
            modes: cockpit.modes,
        };
        let outputs = *self.fcc.step(Instant::of_step(k, self.period_us), &inputs);
        self.digest.add(&outputs);
        self.assessment.observe(
            &CycleRecord {
                t_s: self.script.t_s(k),
                plant: self.record_plant,
                fcc: outputs,
                measured_positions: measured.measurements.actuator_positions,
                cockpit,
            },
            None,
        );
        self.cycles += 1;
        let counter = k as u8;
        let status = encode_status(
            &FccStatus {
                channel_states: channel_states(&outputs),
                reconfiguration_stage: outputs.status.stage as u8,
                cycle: k as u32,
            },
            counter,
        );
        let health = if outputs.status.degraded {
            NodeState::Degraded
        } else {
            NodeState::Operational
        };
        let mut frames = Vec::with_capacity(FCC_FRAMES);
        frames.extend(encode_commands(&outputs.commands, counter));
        frames.extend(status);
        frames.push(encode_heartbeat(Node::Fcc, health, counter));
        for frame in &frames {
            self.meter.count(frame);
        }
        frames
    }

    /// The measurement messages a lockstep cycle waits for: all 14 but those gone stale (a
    /// silent node is not waited for until it is heard again, or every cycle would time out).
    pub fn awaited(&self) -> u32 {
        ALL_MEASUREMENTS & !self.stale.bits()
    }

    /// The last outputs.
    pub fn outputs(&self) -> &FccOutputs {
        self.fcc.outputs()
    }

    /// The assembler's counters over every measurement message.
    pub fn frame_counters(&self) -> FrameCounters {
        let mut counters = FrameCounters::default();
        for index in COMMAND_FRAMES..COMMAND_FRAMES + MEASUREMENT_FRAMES {
            if let Some(c) = Message::from_index(index).and_then(|m| self.assembler.counters(m)) {
                counters.add_sequence(&c);
            }
        }
        counters.add_rejects(&self.assembler.rejected());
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
    /// Scenario name (of the cockpit script).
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
    /// The scenario (rate, FDD bank, duration, cockpit script).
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
    have: u32,
}

fn take_frames<P: BusPort>(link: &Link<P>, side: &mut FccSide, counter: u8, p: &mut Progress) {
    while let Some(frame) = link.pop() {
        p.last_frame_ns = now_ns();
        if let Some((message, c)) = side.accept(&frame) {
            if c == counter {
                p.have |= 1 << message.index();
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
    let mut link = Link::start(port)?;
    let mut monitor = DeadlineMonitor::new(period_ns);
    let mut latency = Samples::default();
    let mut incomplete = 0u64;
    let mut transmit_failed = 0u64;

    // Announce, and wait for the aircraft's first measurement frame.
    let started_ns = now_ns();
    let mut progress = Progress {
        last_frame_ns: started_ns,
        have: 0,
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
                    progress.have |= 1 << message.index();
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
                    let awaited = side.awaited();
                    if progress.have & awaited == awaited {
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
        if progress.have & ALL_MEASUREMENTS != ALL_MEASUREMENTS {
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
        progress.have = 0;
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
