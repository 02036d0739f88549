//! The session loop of both ends of a HIL session, written once and parameterised by the side
//! ([`SessionSide`]): the FCC (`fcc-hil`) and the aircraft (`ftc hil`) differ in what they
//! wait for, how they step, what they send and how they meet ([`Role`], the trait's methods),
//! not in how a cycle is paced, waited for, timed and reported.
//!
//! Cycle k (release j of the session, k = first cycle + j):
//! 1. **release**: lockstep: now (the FCC: once the partner's frames of cycle k are in, or
//!    the wait timed out); real time: `start + j·T` on the absolute schedule, slept to with
//!    `clock_nanosleep(TIMER_ABSTIME)`;
//! 2. the aircraft sends cycle k's frames and waits for the answer (lockstep: until it is in
//!    or the wait times out; real time: until the window closes); the FCC takes what arrived;
//! 3. a cycle without all the partner's messages is counted incomplete; a side with an idle
//!    timeout ends the session when nothing has arrived for that long;
//! 4. real time: the side may move its schedule after the partner's first arrival of cycle k
//!    ([`SessionSide::follow`], the FCC's anchor);
//! 5. the side steps and sends what the step produced; the cycle's times go to the deadline
//!    monitor and the latency samples.
//!
//! A frame claiming cycle k + 1 that is already queued before this side's own frames that
//! cycle answers went out cannot be the partner's (in lockstep the partner sends cycle k + 1
//! only after it has them; in real time it sends it a period after cycle k's): the FCC drops
//! those queued just before its commands of cycle k go out, the aircraft those queued when it
//! releases cycle k + 1, each through [`SessionSide::refuse_early`]. Not in lockstep after a
//! wait that timed out: the partner may have timed out too and moved on, and refusing what it
//! sent would keep the two a cycle apart for good. A recording replayed
//! 255 cycles late carries cycle k + 1's code and arrives right after cycle k's frames: it is
//! refused here, where the message code alone would take it.
//!
//! Before each cycle the loop asks the side whether to stop ([`SessionSide::stop_requested`],
//! a signal's [`super::interrupt::Interrupt`]): a session stops only between cycles, so what
//! it reports covers whole cycles.
//!
//! Guarantees: a frame is handed to the side once, in arrival order, with the cycle it is
//! taken for; no wait outlasts its deadline by more than one drain of the link; the report
//! counts only the session's own cycles (a warm-up is the caller's, given as a number).

use core::fmt;
use std::io;
use std::string::String;
use std::vec::Vec;

use super::clock::{now_ns, sleep_until_ns, Schedule};
use super::gate::{is_authenticator, sender_of, CycleGate, Decision};
use super::link::{BusPort, Link};
use super::report::{Budget, TimingReport};
use super::timing::{BusLoadMeter, DeadlineMonitor, FrameCounters, Samples};
use super::Mode;
use crate::cycle::MessageMask;
use crate::wire::{Frame, Message, Repr};

/// Untimed warm-up cycles a real-time session runs before its first release (0.5 s of
/// simulated flight at 100 Hz), on throwaway nodes and never on the bus: the cold first cycles
/// of a traced guest run all fell in its first ten, and the aircraft took 3–5 cycles to catch
/// up after them.
pub const WARMUP_CYCLES: u64 = 50;

/// What a warm-up ran.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct WarmUp {
    /// Cycles run.
    pub cycles: u64,
    /// Cycles whose frames the receiving node took whole: they went through the encoders and
    /// the assemblers.
    pub complete: u64,
}

/// Which end of the bus a side is: where its wait for the partner sits in its cycle, and what
/// follows from that.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    /// The flight control computer: it receives, steps, sends.
    /// - Lockstep: cycle k starts once the partner's frames of cycle k are in (or the wait
    ///   timed out); its latency runs from then to its frames sent.
    /// - Real time: at its release it takes what has arrived. A release it wakes too late for
    ///   is skipped and counted: it would run on the newest frames anyway.
    /// - An incomplete cycle is a missed deadline in lockstep only: in real time running on
    ///   what arrived is the design.
    Fcc,
    /// The aircraft: it sends, waits for the answer, steps.
    /// - At its release it sends cycle k's frames and waits for the answer (lockstep: until it
    ///   is in or the wait times out; real time: until the window closes); its latency runs
    ///   from its frames sent to the answer complete.
    /// - A late release runs at once, never skipped: the plant cannot skip time.
    /// - An incomplete cycle is a missed deadline.
    Aircraft,
}

impl Role {
    /// The side's name in its timing report.
    pub const fn name(self) -> &'static str {
        match self {
            Role::Fcc => "fcc",
            Role::Aircraft => "host",
        }
    }
}

/// How a session's loop runs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SessionConfig {
    /// Lockstep or real time.
    pub mode: Mode,
    /// Cycle rate (Hz).
    pub rate_hz: u32,
    /// The cycles of the scenario: the session runs cycles first..`cycles`.
    pub cycles: u64,
    /// Lockstep: how long a cycle waits for the partner's frames (ns).
    pub wait_timeout_ns: u64,
    /// Real time, aircraft: the answer counts for cycle k if it is in by release k plus this
    /// (ns).
    pub window_ns: u64,
    /// The session ends when nothing has arrived for this long (ns); `None`: it never does.
    pub idle_timeout_ns: Option<u64>,
    /// The untimed warm-up cycles the side ran before the session, for its report.
    pub warmup_cycles: u64,
    /// The limits the session is held to.
    pub budget: Budget,
}

/// Where a session starts, as the side's handshake found it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Start {
    /// Release 0 of the schedule (ns on `CLOCK_MONOTONIC`).
    pub release0_ns: u64,
    /// The cycle release 0 runs (lockstep 0; real time, the FCC: the partner's cycle then).
    pub first_cycle: u64,
    /// What the session's wall time is measured from (ns).
    pub origin_ns: u64,
    /// Messages of the first cycle the handshake already took.
    pub have: MessageMask,
    /// When the handshake took its last frame (ns).
    pub last_frame_ns: u64,
}

/// Why a session could not run.
#[derive(Debug)]
pub enum SessionError {
    /// The receive thread did not start, or the port gave no handle to wait on.
    Link(io::Error),
    /// Nothing came from the partner within the start timeout.
    Silent {
        /// What the side waited for (`measurement frame`, `frame`).
        awaited: &'static str,
        /// Who should have sent it (`aircraft`, `FCC`).
        partner: &'static str,
        /// How long it waited (ns).
        timeout_ns: u64,
    },
    /// The side asked to stop ([`SessionSide::stop_requested`]) before the first cycle.
    Interrupted,
}

impl fmt::Display for SessionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SessionError::Link(error) => write!(f, "cannot start the receive thread: {error}"),
            SessionError::Silent {
                awaited,
                partner,
                timeout_ns,
            } => write!(
                f,
                "no {awaited} from the {partner} within {} s",
                timeout_ns / 1_000_000_000
            ),
            SessionError::Interrupted => f.write_str("interrupted before the first cycle"),
        }
    }
}

impl std::error::Error for SessionError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            SessionError::Link(error) => Some(error),
            SessionError::Silent { .. } | SessionError::Interrupted => None,
        }
    }
}

/// One end of the bus as the session loop drives it.
///
/// Implementations MUST ensure that:
/// - [`SessionSide::receive`] takes any frame without panicking and names a message only if
///   the frame belongs to cycle `k` (the rest it counts, or ignores);
/// - [`SessionSide::awaited`] is a subset of [`SessionSide::required`];
/// - every frame received and sent is counted in [`SessionSide::meter`].
pub trait SessionSide {
    /// Which end this is.
    const ROLE: Role;

    /// The handshake: announce, wait for the partner, and say where the schedule starts.
    fn start<P: BusPort>(&mut self, link: &mut Link<P>, mode: Mode) -> Result<Start, SessionError>;

    /// The frames sent at the release, before the wait (the aircraft's measurements and
    /// cockpit); none for the FCC.
    fn transmit(&mut self) -> Vec<Frame> {
        Vec::new()
    }

    /// One frame from the partner, taken for cycle `k`: the message it completed of that
    /// cycle, if any.
    fn receive(&mut self, frame: &Frame, k: u64) -> Option<Message>;

    /// A frame refused unseen: it claimed the next cycle before the partner could have sent
    /// it. Count it (and in the meter); nothing else.
    fn refuse_early(&mut self, frame: &Frame);

    /// The messages the wait of cycle k ends with.
    fn awaited(&self) -> MessageMask;

    /// The messages a complete cycle holds (a cycle without one is incomplete).
    fn required(&self) -> MessageMask {
        self.awaited()
    }

    /// The cycle's step, after the wait: the frames to send (the FCC's commands, status,
    /// monitor frames and heartbeat; none for the aircraft).
    fn step(&mut self, k: u64) -> Vec<Frame>;

    /// Real time: the partner's first frame of the cycle of release `j` arrived at
    /// `arrival_ns`; the side may move `schedule` to follow the partner's.
    fn follow(&mut self, _schedule: &mut Schedule, _j: u64, _arrival_ns: u64) {}

    /// The partner's frames the start handshake handed to the side's node (the first cycle's,
    /// which the loop never sees), taken once, for a frame log; none by default.
    fn handshake_frames(&mut self) -> Vec<Frame> {
        Vec::new()
    }

    /// True when the session should stop before its next cycle (a signal asked for it); a
    /// handshake that waits should give up on it too, with [`SessionError::Interrupted`].
    /// Never, by default.
    fn stop_requested(&self) -> bool {
        false
    }

    /// Frames the cycle authentication refused before the side saw them ([`super::gate`]),
    /// `frames` more since the last call: for the side's link monitoring. Nothing, by default.
    fn refused_unseen(&mut self, _frames: u32) {}

    /// The assemblers' frame counters.
    fn frame_counters(&self) -> FrameCounters;

    /// The frames that crossed, by class.
    fn meter(&self) -> &BusLoadMeter;
}

/// What a session leaves.
#[derive(Clone, Debug, PartialEq)]
pub struct Outcome {
    /// The side's timing report.
    pub timing: TimingReport,
    /// The session ended early: the partner went silent for the idle timeout.
    pub ended_early: bool,
    /// The session stopped early because the side asked it to ([`SessionSide::stop_requested`]).
    pub interrupted: bool,
}

/// Runs a session of `side` on `port`.
pub fn run<S: SessionSide, P: BusPort>(
    side: &mut S,
    port: P,
    config: &SessionConfig,
) -> Result<Outcome, SessionError> {
    let period_ns = Schedule::period_ns_at(config.rate_hz);
    let cycle_key = port.cycle_key().cloned();
    let mut link = Link::start(port).map_err(SessionError::Link)?;
    let start = side.start(&mut link, config.mode)?;
    let mut schedule = Schedule::new(start.release0_ns, period_ns);
    let mut progress = Progress {
        have: start.have,
        last_frame_ns: start.last_frame_ns,
        gate: cycle_key.map(|key| CycleGate::new(key, sender_of(S::ROLE), start.first_cycle)),
    };
    let mut figures = Figures::new(period_ns);
    let mut ended_early = false;
    let mut interrupted = false;
    let mut j = 0u64;
    // Lockstep: whether the last cycle's wait ended with the partner's frames in. After a
    // wait that timed out the partner may have timed out too and moved on, so what it sent
    // meanwhile is not early: refusing it would leave the two a cycle apart for good, each
    // waiting out its timeout every cycle.
    let mut in_step = true;
    while start.first_cycle.saturating_add(j) < config.cycles {
        if side.stop_requested() {
            interrupted = true;
            break;
        }
        let k = start.first_cycle + j;
        let (release_ns, start_ns) =
            match release(&mut link, side, config, &schedule, j, k, &mut progress) {
                Release::Run {
                    release_ns,
                    start_ns,
                } => (release_ns, start_ns),
                Release::Skip { due } => {
                    figures.monitor.skip(due - j);
                    j = due;
                    continue;
                }
            };
        if S::ROLE == Role::Aircraft && (in_step || config.mode == Mode::Realtime) {
            refuse_early(&link, side, k, &mut progress);
        }
        let frames = side.transmit();
        let sent_ns = now_ns();
        figures.send(&link, &mut progress, k, frames);
        let answered_ns = match S::ROLE {
            Role::Fcc => None,
            Role::Aircraft => {
                let until = match config.mode {
                    Mode::Lockstep => sent_ns.saturating_add(config.wait_timeout_ns),
                    Mode::Realtime => release_ns.saturating_add(config.window_ns),
                };
                collect(&mut link, side, k, &mut progress, until)
            }
        };
        in_step = progress.have.covers(side.awaited());
        if !progress.have.covers(side.required()) {
            figures.incomplete += 1;
        }
        let idle_ns = start_ns.saturating_sub(progress.last_frame_ns);
        if config.idle_timeout_ns.is_some_and(|limit| idle_ns > limit) {
            ended_early = true;
            break;
        }
        if config.mode == Mode::Realtime {
            follow_partner(&link, side, &mut schedule, j, k);
        }
        let frames = side.step(k);
        if S::ROLE == Role::Fcc && (in_step || config.mode == Mode::Realtime) {
            // Before the commands go out: nothing queued now can answer them.
            refuse_early(&link, side, k + 1, &mut progress);
        }
        figures.send(&link, &mut progress, k, frames);
        let times = CycleTimes {
            release_ns,
            start_ns,
            sent_ns,
            answered_ns,
            end_ns: now_ns(),
        };
        figures.record(config.mode, S::ROLE, &times);
        progress.have = MessageMask::EMPTY;
        j += 1;
    }
    let timing = figures.report(side, &link, config, start.origin_ns, progress.gate.as_ref());
    Ok(Outcome {
        timing,
        ended_early,
        interrupted,
    })
}

/// The partner's messages of the cycle so far, when a frame was last taken, and the cycle
/// authentication of a session with a key.
struct Progress {
    have: MessageMask,
    last_frame_ns: u64,
    gate: Option<CycleGate>,
}

impl Progress {
    /// Hands `frame` to the side for cycle `k`, through the gate if there is one.
    fn deliver<S: SessionSide>(&mut self, side: &mut S, frame: &Frame, k: u64) {
        let Some(gate) = self.gate.as_mut() else {
            self.note(side.receive(frame, k));
            return;
        };
        let refused_before = gate.counters().refused_frames;
        let decision = gate.offer(frame, k);
        let refused = gate.counters().refused_frames - refused_before;
        if refused > 0 {
            side.refused_unseen(u32::try_from(refused).unwrap_or(u32::MAX));
        }
        match decision {
            Decision::Pass => self.note(side.receive(frame, k)),
            Decision::Held => {}
            Decision::Release(frames) => {
                for frame in &frames {
                    self.note(side.receive(frame, k));
                }
            }
        }
    }

    fn note(&mut self, message: Option<Message>) {
        if let Some(message) = message {
            self.have = self.have.with(message);
        }
    }
}

enum Release {
    /// Run the cycle released at `release_ns`, started at `start_ns`.
    Run { release_ns: u64, start_ns: u64 },
    /// The loop woke after release `due` had come: skip to it.
    Skip { due: u64 },
}

/// Step 1: waits for release `j` (cycle `k`) as the mode and the role say.
fn release<S: SessionSide, P: BusPort>(
    link: &mut Link<P>,
    side: &mut S,
    config: &SessionConfig,
    schedule: &Schedule,
    j: u64,
    k: u64,
    progress: &mut Progress,
) -> Release {
    match config.mode {
        Mode::Lockstep => {
            if S::ROLE == Role::Fcc {
                let until = now_ns().saturating_add(config.wait_timeout_ns);
                let _ = collect(link, side, k, progress, until);
            }
            let now = now_ns();
            Release::Run {
                release_ns: now,
                start_ns: now,
            }
        }
        Mode::Realtime => {
            let release_ns = schedule.release_ns(j);
            sleep_until_ns(release_ns);
            let start_ns = now_ns();
            if S::ROLE == Role::Fcc {
                let due = schedule.index_at(start_ns);
                if due > j {
                    return Release::Skip { due };
                }
                take(link, side, k, progress);
            }
            Release::Run {
                release_ns,
                start_ns,
            }
        }
    }
}

/// Hands every queued frame to the side for cycle `k`.
fn take<S: SessionSide, P: BusPort>(link: &Link<P>, side: &mut S, k: u64, progress: &mut Progress) {
    link.expect_cycle(k);
    let mut any = false;
    while let Some(frame) = link.pop() {
        any = true;
        progress.deliver(side, &frame, k);
    }
    if any {
        progress.last_frame_ns = now_ns();
    }
}

/// The queue before this side's frames that cycle `next` answers go out (the aircraft's
/// measurements of `next`, the FCC's commands of the cycle before): a frame with `next`'s
/// code is refused early, the rest taken for `next` as usual (none of them can complete one
/// of `next`'s messages: only a frame with its code can).
fn refuse_early<S: SessionSide, P: BusPort>(
    link: &Link<P>,
    side: &mut S,
    next: u64,
    progress: &mut Progress,
) {
    link.expect_cycle(next);
    // What the kernel holds now counts as queued now, whether or not the receive thread has
    // run since it came.
    link.drain_now();
    while let Some(frame) = link.pop() {
        let claims_next = if is_authenticator(&frame) {
            frame.raw_data()[0] == next as u8
        } else {
            Repr::parse(&frame).is_ok_and(|repr| repr.counter == next as u8)
        };
        if claims_next {
            side.refuse_early(&frame);
        } else {
            // Nothing but a frame with `next`'s code can complete one of its messages.
            let have = progress.have;
            progress.deliver(side, &frame, next);
            progress.have = have;
        }
    }
}

/// Takes frames until the awaited messages of cycle `k` are in or `until_ns` passes; returns
/// when they were all in.
fn collect<S: SessionSide, P: BusPort>(
    link: &mut Link<P>,
    side: &mut S,
    k: u64,
    progress: &mut Progress,
    until_ns: u64,
) -> Option<u64> {
    loop {
        take(link, side, k, progress);
        if progress.have.covers(side.awaited()) {
            return Some(now_ns());
        }
        if !link.wait_until(until_ns) {
            take(link, side, k, progress);
            return progress.have.covers(side.awaited()).then(now_ns);
        }
    }
}

/// Step 4: the partner's first arrival of cycle `k`, to the side.
fn follow_partner<S: SessionSide, P: BusPort>(
    link: &Link<P>,
    side: &mut S,
    schedule: &mut Schedule,
    j: u64,
    k: u64,
) {
    let counter = k as u8;
    // Half the counter space away from this cycle: no arrival older than that is kept.
    let _ = link.take_first_arrival(counter.wrapping_add(128));
    if let Some(arrival_ns) = link.take_first_arrival(counter) {
        side.follow(schedule, j, arrival_ns);
    }
}

/// One cycle's times (ns).
struct CycleTimes {
    release_ns: u64,
    start_ns: u64,
    sent_ns: u64,
    answered_ns: Option<u64>,
    end_ns: u64,
}

/// What the loop measures.
struct Figures {
    monitor: DeadlineMonitor,
    latency: Samples,
    cycles: u64,
    incomplete: u64,
    transmit_failed: u64,
}

impl Figures {
    fn new(period_ns: u64) -> Figures {
        Figures {
            monitor: DeadlineMonitor::new(period_ns),
            latency: Samples::default(),
            cycles: 0,
            incomplete: 0,
            transmit_failed: 0,
        }
    }

    /// Sends this side's burst of cycle `k`, closed by its authenticator in a session with a
    /// key.
    fn send<P: BusPort>(
        &mut self,
        link: &Link<P>,
        progress: &mut Progress,
        k: u64,
        mut frames: Vec<Frame>,
    ) {
        if frames.is_empty() {
            return;
        }
        if let Some(gate) = progress.gate.as_mut() {
            // In identifier order, as the receiving gate expects (and a CAN controller sends
            // what is pending).
            frames.sort_by_key(Frame::id);
            let authenticator = gate.seal(k, &frames);
            frames.push(authenticator);
        }
        self.transmit_failed += u64::from(link.send(&frames).failed);
    }

    fn record(&mut self, mode: Mode, role: Role, t: &CycleTimes) {
        match mode {
            Mode::Lockstep => self.monitor.record_unpaced(t.start_ns, t.end_ns),
            Mode::Realtime => self.monitor.record(t.release_ns, t.start_ns, t.end_ns),
        }
        match role {
            Role::Fcc => self.latency.push(t.end_ns.saturating_sub(t.release_ns)),
            Role::Aircraft => {
                if let Some(answered) = t.answered_ns {
                    self.latency.push(answered.saturating_sub(t.sent_ns));
                }
            }
        }
        self.cycles += 1;
    }

    fn report<S: SessionSide, P: BusPort>(
        &self,
        side: &S,
        link: &Link<P>,
        config: &SessionConfig,
        origin_ns: u64,
        gate: Option<&CycleGate>,
    ) -> TimingReport {
        let wall_ns = now_ns().saturating_sub(origin_ns);
        let mut frames = side.frame_counters();
        let mut meter = *side.meter();
        if let Some(gate) = gate {
            let counters = gate.counters();
            frames.unauthenticated = counters.refused_frames + counters.refused_authenticators;
            frames.unverified_cycles = counters.unverified_cycles;
            meter.add(gate.meter());
        }
        frames.queue_overflows = u64::from(link.overflows());
        frames.receive_errors = u64::from(link.receive_errors());
        frames.filtered = u64::from(link.filtered());
        frames.transmit_failed = self.transmit_failed;
        let deadlines = self.monitor.report();
        let incomplete_missed = match (S::ROLE, config.mode) {
            (Role::Fcc, Mode::Realtime) => 0,
            _ => self.incomplete,
        };
        let loop_missed = match config.mode {
            Mode::Lockstep => 0,
            Mode::Realtime => deadlines.missed_deadlines,
        };
        let mut timing = TimingReport {
            side: String::from(S::ROLE.name()),
            mode: config.mode,
            rate_hz: config.rate_hz,
            cycles: self.cycles,
            warmup_cycles: config.warmup_cycles,
            wall_time_s: wall_ns as f64 / 1e9,
            latency_us: self.latency.percentiles(),
            missed_deadlines: incomplete_missed + loop_missed,
            deadlines,
            incomplete_cycles: self.incomplete,
            frames,
            bus_load: meter.report(self.cycles, config.rate_hz),
            udp: link.with_port(BusPort::udp_counters),
            budget: None,
        };
        if !config.budget.is_empty() {
            timing.budget = Some(config.budget.check(&timing));
        }
        timing
    }
}
