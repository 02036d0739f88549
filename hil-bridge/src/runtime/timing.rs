//! The timing checks of a HIL session: the deadline monitor, latency statistics, bus load by
//! message class as measured from the frames that crossed, and the frame counters of the
//! assemblers and the link (lost, stale, rejected, overflowed).
//!
//! Everything here takes timestamps as arguments (nanoseconds on one monotonic clock) and reads
//! no clock itself, so the checks are tested on synthetic time.
//!
//! Definitions (one cycle k, released at r_k = start + k·T):
//! - **wake lateness**: s_k − r_k, how late the loop started after its release;
//! - **jitter**: |s_k − s_{k−1} − T|, the deviation of each cycle-to-cycle interval from the
//!   period;
//! - **execution**: e_k − s_k, the cycle's work;
//! - **missed deadline**: a cycle that ended after r_k + T (the implicit deadline, the next
//!   release), or a release skipped altogether because the loop woke after it had passed;
//! - **overrun**: a cycle whose work alone took longer than T.
//! - **sensor-to-command latency** (host side): from sending cycle k's measurement frames to
//!   holding all eight command frames of cycle k.

use core::ops::Range;
use std::string::{String, ToString};
use std::vec::Vec;

use serde::{Deserialize, Serialize};

use crate::cycle::RejectCounters;
use crate::sequence::SequenceCounters;
use crate::wire::{bus_load, worst_case_frame_bits, Frame, Message, MessageClass, CLASS_COUNT};

/// Bit rate the bus load is compared against (bit/s).
pub const BUS_BITRATE: u32 = 1_000_000;

/// Percentiles of a set of durations, in microseconds.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Percentiles {
    /// Samples.
    pub samples: u64,
    /// Median (µs).
    pub p50_us: f64,
    /// 99th percentile (µs).
    pub p99_us: f64,
    /// Largest (µs).
    pub max_us: f64,
    /// Mean (µs).
    pub mean_us: f64,
}

/// A growing set of durations (ns).
#[derive(Clone, Debug, Default)]
pub struct Samples(Vec<u64>);

impl Samples {
    /// Adds one duration.
    pub fn push(&mut self, ns: u64) {
        self.0.push(ns);
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.0.len()
    }

    /// True without samples.
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }

    /// Nearest-rank percentiles (the p-th percentile is the smallest sample with at least p %
    /// of the samples at or below it).
    pub fn percentiles(&self) -> Percentiles {
        let mut sorted = self.0.clone();
        sorted.sort_unstable();
        let n = sorted.len();
        if n == 0 {
            return Percentiles::default();
        }
        let rank = |p: f64| {
            let r = (p / 100.0 * n as f64).ceil() as usize;
            sorted.get(r.clamp(1, n) - 1).copied().unwrap_or_default()
        };
        let us = |ns: u64| ns as f64 / 1_000.0;
        let sum: u128 = sorted.iter().map(|&v| u128::from(v)).sum();
        Percentiles {
            samples: n as u64,
            p50_us: us(rank(50.0)),
            p99_us: us(rank(99.0)),
            max_us: us(sorted.last().copied().unwrap_or_default()),
            mean_us: sum as f64 / n as f64 / 1_000.0,
        }
    }
}

/// The releases at a session's start that [`DeadlineReport::missed_at_start`] counts.
pub const START_RELEASES: u64 = 10;

/// What the deadline monitor reports.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct DeadlineReport {
    /// Cycles run.
    pub cycles: u64,
    /// Start after release (µs).
    pub wake_lateness_us: Percentiles,
    /// Cycle-to-cycle interval minus the period, absolute (µs).
    pub jitter_us: Percentiles,
    /// Work per cycle (µs).
    pub execution_us: Percentiles,
    /// Cycles that ended after their deadline, plus releases skipped.
    pub missed_deadlines: u64,
    /// Releases skipped because the loop woke after them.
    pub skipped_releases: u64,
    /// Of `missed_deadlines`, those of the first [`START_RELEASES`] releases, where code run
    /// for the first time shows (what a real-time session's warm-up is for).
    #[serde(default)]
    pub missed_at_start: u64,
    /// Cycles whose work took longer than the period.
    pub overruns: u64,
    /// The first [`START_RELEASES`] releases one by one, to tell what made a start miss.
    #[serde(default)]
    pub start: [StartRelease; START_RELEASES as usize],
}

/// One of the first releases of a session: how late its cycle started and how long it ran.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct StartRelease {
    /// Start after release (µs); 0 for a release skipped or not reached.
    pub lateness_us: f64,
    /// Work (µs).
    pub execution_us: f64,
    /// The cycle ended after its deadline, or the release was skipped.
    pub missed: bool,
    /// The loop woke after it and skipped it.
    pub skipped: bool,
}

/// Watches a fixed-rate loop against its absolute deadlines.
#[derive(Clone, Debug)]
pub struct DeadlineMonitor {
    period_ns: u64,
    last_start_ns: Option<u64>,
    lateness: Samples,
    jitter: Samples,
    execution: Samples,
    cycles: u64,
    missed: u64,
    skipped: u64,
    missed_at_start: u64,
    overruns: u64,
    start: [StartRelease; START_RELEASES as usize],
}

impl DeadlineMonitor {
    /// A monitor for a loop of period `period_ns`.
    pub fn new(period_ns: u64) -> Self {
        DeadlineMonitor {
            period_ns,
            last_start_ns: None,
            lateness: Samples::default(),
            jitter: Samples::default(),
            execution: Samples::default(),
            cycles: 0,
            missed: 0,
            skipped: 0,
            missed_at_start: 0,
            overruns: 0,
            start: [StartRelease::default(); START_RELEASES as usize],
        }
    }

    /// One cycle released at `release_ns` that started at `start_ns` and ended at `end_ns`.
    pub fn record(&mut self, release_ns: u64, start_ns: u64, end_ns: u64) {
        let index = self.cycles + self.skipped;
        self.cycles += 1;
        self.lateness.push(start_ns.saturating_sub(release_ns));
        if let Some(last) = self.last_start_ns {
            let interval = start_ns.saturating_sub(last);
            self.jitter.push(interval.abs_diff(self.period_ns));
        }
        self.last_start_ns = Some(start_ns);
        let work = end_ns.saturating_sub(start_ns);
        self.execution.push(work);
        let missed = end_ns > release_ns.saturating_add(self.period_ns);
        if missed {
            self.missed += 1;
            if index < START_RELEASES {
                self.missed_at_start += 1;
            }
        }
        if work > self.period_ns {
            self.overruns += 1;
        }
        if let Some(slot) = self.start_slot(index) {
            *slot = StartRelease {
                lateness_us: start_ns.saturating_sub(release_ns) as f64 / 1e3,
                execution_us: work as f64 / 1e3,
                missed,
                skipped: false,
            };
        }
    }

    /// The record of release `index` if it is one of the first [`START_RELEASES`].
    fn start_slot(&mut self, index: u64) -> Option<&mut StartRelease> {
        usize::try_from(index)
            .ok()
            .and_then(|i| self.start.get_mut(i))
    }

    /// One cycle of a loop without releases (lockstep): only its work is recorded.
    pub fn record_unpaced(&mut self, start_ns: u64, end_ns: u64) {
        self.cycles += 1;
        let work = end_ns.saturating_sub(start_ns);
        self.execution.push(work);
        if work > self.period_ns {
            self.overruns += 1;
        }
    }

    /// `count` releases passed without a cycle (the loop woke too late for them).
    pub fn skip(&mut self, count: u64) {
        let first = self.cycles + self.skipped;
        self.missed_at_start += START_RELEASES.saturating_sub(first).min(count);
        for index in first..first.saturating_add(count).min(START_RELEASES) {
            if let Some(slot) = self.start_slot(index) {
                *slot = StartRelease {
                    missed: true,
                    skipped: true,
                    ..StartRelease::default()
                };
            }
        }
        self.skipped += count;
        self.missed += count;
        // The interval across a skip is not a jitter sample.
        self.last_start_ns = None;
    }

    /// The figures so far.
    pub fn report(&self) -> DeadlineReport {
        DeadlineReport {
            cycles: self.cycles,
            wake_lateness_us: self.lateness.percentiles(),
            jitter_us: self.jitter.percentiles(),
            execution_us: self.execution.percentiles(),
            missed_deadlines: self.missed,
            skipped_releases: self.skipped,
            missed_at_start: self.missed_at_start,
            overruns: self.overruns,
            start: self.start,
        }
    }
}

/// Bus load of one message class, measured and expected.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ClassLoadReport {
    /// Class name (`command`, `feedback`, `sensor`, `cockpit`, `status`, `monitor`, `heartbeat`,
    /// `other`).
    pub class: String,
    /// Frames that crossed.
    pub frames: u64,
    /// Frames per cycle, measured.
    pub frames_per_cycle: f64,
    /// Frames per cycle in `hil_bridge::bus_load` (0 for `other`).
    pub expected_frames_per_cycle: f64,
    /// Worst-case bit/s at the cycle rate, measured.
    pub bits_per_second: f64,
    /// Worst-case bit/s in `hil_bridge::bus_load`.
    pub expected_bits_per_second: f64,
}

/// Bus load of a session.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct BusLoadReport {
    /// Bit rate compared against (bit/s).
    pub bitrate: u32,
    /// Per class, then frames outside the table (`other`).
    pub classes: Vec<ClassLoadReport>,
    /// Fraction of the bit rate, measured (0.5 = 50 %).
    pub fraction: f64,
    /// Fraction in `hil_bridge::bus_load`.
    pub expected_fraction: f64,
}

/// Counts the frames that crossed the bus by class, with their worst-case lengths.
#[derive(Clone, Copy, Debug, Default)]
pub struct BusLoadMeter {
    frames: [u64; CLASS_COUNT + 1],
    bits: [u64; CLASS_COUNT + 1],
}

impl BusLoadMeter {
    /// One frame that crossed the bus (sent or received).
    pub fn count(&mut self, frame: &Frame) {
        let slot = Message::from_id(frame.id())
            .and_then(|m| MessageClass::ALL.iter().position(|c| *c == m.spec().class))
            .unwrap_or(MessageClass::ALL.len());
        if let (Some(frames), Some(bits)) = (self.frames.get_mut(slot), self.bits.get_mut(slot)) {
            *frames += 1;
            *bits += u64::from(worst_case_frame_bits(frame.len()));
        }
    }

    /// Adds what `other` counted.
    pub fn add(&mut self, other: &BusLoadMeter) {
        for (mine, theirs) in self.frames.iter_mut().zip(other.frames) {
            *mine += theirs;
        }
        for (mine, theirs) in self.bits.iter_mut().zip(other.bits) {
            *mine += theirs;
        }
    }

    /// The load over `cycles` cycles at `rate_hz`, against `hil_bridge::bus_load`.
    pub fn report(&self, cycles: u64, rate_hz: u32) -> BusLoadReport {
        let expected = bus_load(rate_hz, BUS_BITRATE);
        let per_cycle = |v: u64| {
            if cycles == 0 {
                0.0
            } else {
                v as f64 / cycles as f64
            }
        };
        let mut classes = Vec::new();
        let mut total_bits_per_second = 0.0;
        for (slot, (&frames, &bits)) in self.frames.iter().zip(&self.bits).enumerate() {
            let bits_per_second = per_cycle(bits) * f64::from(rate_hz);
            total_bits_per_second += bits_per_second;
            let (name, expected_frames, expected_bits) = match expected.classes.get(slot) {
                Some(c) => (
                    c.class.name(),
                    f64::from(c.frames_per_cycle),
                    c.bits_per_second as f64,
                ),
                None => ("other", 0.0, 0.0),
            };
            classes.push(ClassLoadReport {
                class: name.to_string(),
                frames,
                frames_per_cycle: per_cycle(frames),
                expected_frames_per_cycle: expected_frames,
                bits_per_second,
                expected_bits_per_second: expected_bits,
            });
        }
        BusLoadReport {
            bitrate: BUS_BITRATE,
            classes,
            fraction: total_bits_per_second / f64::from(BUS_BITRATE),
            expected_fraction: expected.fraction,
        }
    }
}

/// Frames the receiving assemblers and the link counted.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct FrameCounters {
    /// Frames missing from the counter sequences (gaps).
    pub lost: u64,
    /// Times a message went stale.
    pub stale: u64,
    /// Frames older than the last accepted one, rejected.
    pub out_of_order: u64,
    /// Repeats of the last accepted frame, rejected.
    pub repeated: u64,
    /// Unknown identifiers, rejected.
    pub unknown_id: u64,
    /// Frames with a wrong length, data type, node ID or value, rejected.
    pub malformed: u64,
    /// Valid messages for another node, not used here.
    pub not_collected: u64,
    /// Measurement frames refused because their message code was not the cycle's (replayed,
    /// delayed or early: stale data the FDD must not read as fresh).
    #[serde(default)]
    pub wrong_cycle: u64,
    /// Frames that claimed the next cycle before the partner could have sent them (queued
    /// before this side's own frames of that cycle went out): replayed or injected, refused.
    #[serde(default)]
    pub early: u64,
    /// Cycles the FCC ran in a link fault (a burst of refused frames), its fault monitoring
    /// held rather than blaming the actuators whose frames the bus did not bring.
    #[serde(default)]
    pub link_fault_cycles: u64,
    /// Frames and authenticators the cycle authentication of a keyed CAN session refused
    /// (`hil_bridge::runtime::gate`): replayed, forged, or of a cycle that did not verify.
    #[serde(default)]
    pub unauthenticated: u64,
    /// Cycles of a keyed CAN session whose frames no authenticator verified (lost whole).
    #[serde(default)]
    pub unverified_cycles: u64,
    /// Frames dropped because the receive queue was full.
    pub queue_overflows: u64,
    /// Frames the receive thread dropped before the queue: message codes far from the running
    /// cycle (a flood of old frames), or unreadable while the queue was half full.
    #[serde(default)]
    pub filtered: u64,
    /// Frames the transport would not take.
    pub transmit_failed: u64,
    /// Receive errors the transport reported.
    pub receive_errors: u64,
}

impl FrameCounters {
    /// The counters of a receiving node: the sequences of the messages in `rows` (rows of the
    /// message table) as `sequence` gives them (`None` for one it does not receive), and its
    /// assemblers' rejects.
    pub fn of_node(
        rows: Range<usize>,
        sequence: impl Fn(Message) -> Option<SequenceCounters>,
        rejected: &RejectCounters,
    ) -> FrameCounters {
        let mut counters = FrameCounters::default();
        for c in rows.filter_map(Message::from_index).filter_map(sequence) {
            counters.add_sequence(&c);
        }
        counters.add_rejects(rejected);
        counters
    }

    /// Adds the sequence counters of one message.
    pub fn add_sequence(&mut self, c: &SequenceCounters) {
        self.lost += u64::from(c.lost);
        self.stale += u64::from(c.stale);
    }

    /// Adds an assembler's reject counters (repeats and out-of-order frames are counted here,
    /// once, not from the sequence counters).
    pub fn add_rejects(&mut self, r: &RejectCounters) {
        self.repeated += u64::from(r.repeated);
        self.out_of_order += u64::from(r.out_of_order);
        self.unknown_id += u64::from(r.unknown_id);
        self.malformed += u64::from(r.malformed().saturating_sub(r.unknown_id));
        self.not_collected += u64::from(r.not_collected);
        self.wrong_cycle += u64::from(r.wrong_cycle);
        self.early += u64::from(r.early);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cycle::{
        encode_cockpit, encode_commands, encode_heartbeat, encode_measurements, encode_monitor,
        encode_status, StatusReport,
    };
    use crate::wire::{Node, NodeState};

    const MS: u64 = 1_000_000;

    #[test]
    fn percentiles_by_nearest_rank() {
        let mut samples = Samples::default();
        for v in 1..=100u64 {
            samples.push(v * 1_000);
        }
        let p = samples.percentiles();
        assert_eq!((p.p50_us, p.p99_us, p.max_us), (50.0, 99.0, 100.0));
        assert_eq!(p.mean_us, 50.5);
        assert_eq!(Samples::default().percentiles(), Percentiles::default());
    }

    #[test]
    fn deadline_monitor_on_synthetic_time() {
        // 10 ms period. Cycle 0 on time, 1 wakes 2 ms late, 2 works 11 ms (overrun and a
        // missed deadline), release 3 is skipped, cycle 4 on time.
        let mut monitor = DeadlineMonitor::new(10 * MS);
        monitor.record(0, 0, MS);
        monitor.record(10 * MS, 12 * MS, 13 * MS);
        monitor.record(20 * MS, 20 * MS, 31 * MS);
        monitor.skip(1);
        monitor.record(40 * MS, 40 * MS, 41 * MS);
        let r = monitor.report();
        assert_eq!(r.cycles, 4);
        assert_eq!(r.overruns, 1);
        assert_eq!(r.missed_deadlines, 2);
        assert_eq!(r.skipped_releases, 1);
        assert_eq!(r.missed_at_start, 2);
        assert_eq!(r.wake_lateness_us.max_us, 2_000.0);
        // Intervals 12 and 8 ms: 2 ms off each; none across the skip.
        assert_eq!(r.jitter_us.samples, 2);
        assert_eq!(r.jitter_us.max_us, 2_000.0);
        assert_eq!(r.execution_us.max_us, 11_000.0);
        // Release by release: lateness and work of the first ones, the skip marked.
        let start = r.start;
        assert_eq!(
            (start[0].lateness_us, start[0].execution_us),
            (0.0, 1_000.0)
        );
        assert_eq!(
            (start[1].lateness_us, start[1].execution_us),
            (2_000.0, 1_000.0)
        );
        assert!(!start[0].missed && !start[1].missed);
        assert!(start[2].missed && !start[2].skipped && start[2].execution_us == 11_000.0);
        assert!(start[3].missed && start[3].skipped);
        assert!(!start[4].missed && start[4].execution_us == 1_000.0);
        // Releases 5..13 skipped: five of them among the first ten; later misses are not.
        monitor.skip(8);
        monitor.record(130 * MS, 130 * MS, 141 * MS);
        let r = monitor.report();
        assert_eq!(r.missed_deadlines, 11);
        assert_eq!(r.missed_at_start, 7);
        assert!(r.start[5..].iter().all(|s| s.missed && s.skipped));
    }

    #[test]
    fn a_full_cycle_of_frames_measures_what_bus_load_says() {
        let status = fcc::FlightControlComputer::new(&fcc::FccConfig::standard(100))
            .unwrap()
            .outputs()
            .status;
        let cockpit = fcc::control::autopilot::PilotInputs::default();
        let modes = fcc::control::autopilot::ModeSelection::default();
        let mut meter = BusLoadMeter::default();
        for k in 0..10u8 {
            for frame in encode_commands(&[0.0; 24], k)
                .iter()
                .chain(&encode_measurements(&fcc::io::Measurements::MISSING, k))
                .chain(&encode_cockpit(&cockpit, &modes, k))
                .chain(&encode_status(&StatusReport::of(&status, 0), k))
                .chain(&encode_monitor(&status, u64::from(k), k))
            {
                meter.count(frame);
            }
            for node in Node::ALL {
                meter.count(&encode_heartbeat(node, NodeState::Operational, k));
            }
        }
        meter.count(&Frame::new(0x7FF, &[1, 2]).unwrap());
        let report = meter.report(10, 100);
        assert_eq!(report.classes.len(), CLASS_COUNT + 1);
        for class in &report.classes[..CLASS_COUNT] {
            assert_eq!(class.frames_per_cycle, class.expected_frames_per_cycle);
            assert_eq!(class.bits_per_second, class.expected_bits_per_second);
        }
        assert_eq!(report.classes[CLASS_COUNT].frames, 1);
        assert_eq!(report.classes[CLASS_COUNT].class, "other");
        // The one stray frame adds its bits spread over the ten cycles.
        let stray = f64::from(worst_case_frame_bits(2)) * 10.0 / 1e6;
        assert!((report.fraction - report.expected_fraction - stray).abs() < 1e-12);
    }
}
