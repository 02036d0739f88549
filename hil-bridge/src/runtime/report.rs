//! What one side of a HIL session reports of its timing ([`TimingReport`], also as the text
//! both binaries print), and the limits it is held to ([`Budget`]: what a budget file's
//! `[timing]` table holds and the `--budget-*` flags set). An absent limit is not checked; each
//! limit exceeded is named in a line of the [`BudgetVerdict`].

use core::fmt;
use std::format;
use std::string::String;
use std::vec::Vec;

use serde::{Deserialize, Serialize};

use super::timing::{BusLoadReport, DeadlineReport, FrameCounters, Percentiles};
use super::Mode;
use crate::transport::udp::UdpCounters;

/// The timing report of one side of a session.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TimingReport {
    /// `host` (the aircraft, `ftc hil`) or `fcc` (`fcc-hil`).
    pub side: String,
    /// Lockstep or real time.
    pub mode: Mode,
    /// Cycle rate (Hz).
    pub rate_hz: u32,
    /// Cycles run (the session's own; warm-up cycles are not among them).
    pub cycles: u64,
    /// Untimed warm-up cycles run before the session on throwaway nodes (real time only): in
    /// no figure of this report.
    #[serde(default)]
    pub warmup_cycles: u64,
    /// Wall-clock duration (s).
    pub wall_time_s: f64,
    /// Sensor-to-command latency (host side; on the FCC side: from the cycle's last
    /// measurement frame, or its release, to the commands sent).
    pub latency_us: Percentiles,
    /// The loop against its deadlines (real time; in lockstep the loop has none and only the
    /// execution figures mean anything).
    pub deadlines: DeadlineReport,
    /// Cycles whose partner's frames did not all arrive in time (host: commands by the end of
    /// the command window or the lockstep timeout; FCC: measurements by the lockstep timeout).
    pub incomplete_cycles: u64,
    /// Missed deadlines: the loop's own plus incomplete cycles.
    pub missed_deadlines: u64,
    /// Frames lost, stale, out of order, repeated, rejected.
    pub frames: FrameCounters,
    /// Bus load by message class.
    pub bus_load: BusLoadReport,
    /// Over UDP: the datagrams, whether they were sealed under a session key, and those
    /// refused by reason; absent on CAN.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub udp: Option<UdpCounters>,
    /// The budget and what exceeded it.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub budget: Option<BudgetVerdict>,
}

/// The figures as a few lines of text (what both binaries print at the end of a session).
impl fmt::Display for TimingReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let d = &self.deadlines;
        writeln!(
            f,
            "{} side, {:?}, {} Hz: {} cycles in {:.2} s",
            self.side, self.mode, self.rate_hz, self.cycles, self.wall_time_s
        )?;
        let line = |f: &mut fmt::Formatter<'_>, name: &str, p: &Percentiles| {
            writeln!(
                f,
                "  {name:<14} p50 {:9.1}  p99 {:9.1}  max {:9.1}",
                p.p50_us, p.p99_us, p.max_us
            )
        };
        line(f, "latency (us)", &self.latency_us)?;
        line(f, "jitter (us)", &d.jitter_us)?;
        line(f, "wake late (us)", &d.wake_lateness_us)?;
        line(f, "execution (us)", &d.execution_us)?;
        writeln!(
            f,
            "  missed deadlines {} (incomplete cycles {}, skipped {}, overruns {})",
            self.missed_deadlines, self.incomplete_cycles, d.skipped_releases, d.overruns
        )?;
        let c = &self.frames;
        writeln!(
            f,
            "  frames: lost {} stale {} out-of-order {} repeated {} unknown-id {} malformed {} queue-overflows {}",
            c.lost, c.stale, c.out_of_order, c.repeated, c.unknown_id, c.malformed, c.queue_overflows
        )?;
        if c.wrong_cycle > 0 || c.early > 0 || c.filtered > 0 || c.link_fault_cycles > 0 {
            writeln!(
                f,
                "  frames of another cycle refused {}, too early {}, dropped before the queue {}, cycles in a link fault {}",
                c.wrong_cycle, c.early, c.filtered, c.link_fault_cycles
            )?;
        }
        if let Some(u) = &self.udp {
            writeln!(
                f,
                "  udp {}: datagrams sent {} received {}, refused: length {} tag {} sender {} sequence {}, bad records {}",
                if u.authenticated { "authenticated" } else { "UNAUTHENTICATED (no link key)" },
                u.datagrams_sent, u.datagrams_received, u.bad_datagrams, u.bad_tags,
                u.wrong_sender, u.stale_sequence, u.bad_records
            )?;
        }
        writeln!(
            f,
            "  bus load {:.1} % of 1 Mbit/s measured, {:.1} % by the message table",
            100.0 * self.bus_load.fraction,
            100.0 * self.bus_load.expected_fraction
        )?;
        if let Some(verdict) = &self.budget {
            if verdict.exceeded.is_empty() {
                writeln!(f, "  budget: met")?;
            }
            for line in &verdict.exceeded {
                writeln!(f, "  budget exceeded: {line}")?;
            }
        }
        Ok(())
    }
}

/// Limits a session is held to; an absent limit is not checked.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Budget {
    /// Largest allowed 99th-percentile sensor-to-command latency (µs).
    pub max_latency_p99_us: Option<f64>,
    /// Largest allowed sensor-to-command latency (µs).
    pub max_latency_us: Option<f64>,
    /// Largest allowed 99th-percentile jitter (µs).
    pub max_jitter_p99_us: Option<f64>,
    /// Largest allowed number of missed deadlines.
    pub max_missed_deadlines: Option<u64>,
    /// Largest allowed number of lost frames.
    pub max_lost_frames: Option<u64>,
    /// Largest allowed number of stale events.
    pub max_stale: Option<u64>,
    /// Largest allowed bus load fraction, measured (0.5 = 50 %).
    pub max_bus_load: Option<f64>,
}

/// A budget file: its `[timing]` table.
#[derive(Clone, Copy, Debug, Default, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BudgetFile {
    /// The limits.
    #[serde(default)]
    pub timing: Budget,
}

/// A budget and the limits a report exceeded.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BudgetVerdict {
    /// The limits.
    pub limits: Budget,
    /// One line per exceeded limit.
    pub exceeded: Vec<String>,
}

impl Budget {
    /// True if no limit is set.
    pub fn is_empty(&self) -> bool {
        *self == Budget::default()
    }

    /// `self` with every limit `other` sets replacing this one's.
    pub fn overridden_by(self, other: &Budget) -> Budget {
        Budget {
            max_latency_p99_us: other.max_latency_p99_us.or(self.max_latency_p99_us),
            max_latency_us: other.max_latency_us.or(self.max_latency_us),
            max_jitter_p99_us: other.max_jitter_p99_us.or(self.max_jitter_p99_us),
            max_missed_deadlines: other.max_missed_deadlines.or(self.max_missed_deadlines),
            max_lost_frames: other.max_lost_frames.or(self.max_lost_frames),
            max_stale: other.max_stale.or(self.max_stale),
            max_bus_load: other.max_bus_load.or(self.max_bus_load),
        }
    }

    /// The limits `report` exceeds.
    pub fn check(&self, report: &TimingReport) -> BudgetVerdict {
        let mut exceeded = Vec::new();
        let mut over = |name: &str, value: f64, limit: Option<f64>| {
            if let Some(limit) = limit {
                if value > limit {
                    exceeded.push(format!("{name} {value} > {limit}"));
                }
            }
        };
        over(
            "latency p99 (us)",
            report.latency_us.p99_us,
            self.max_latency_p99_us,
        );
        over(
            "latency max (us)",
            report.latency_us.max_us,
            self.max_latency_us,
        );
        over(
            "jitter p99 (us)",
            report.deadlines.jitter_us.p99_us,
            self.max_jitter_p99_us,
        );
        let count = |v: Option<u64>| v.map(|v| v as f64);
        over(
            "missed deadlines",
            report.missed_deadlines as f64,
            count(self.max_missed_deadlines),
        );
        over(
            "lost frames",
            report.frames.lost as f64,
            count(self.max_lost_frames),
        );
        over(
            "stale events",
            report.frames.stale as f64,
            count(self.max_stale),
        );
        over("bus load", report.bus_load.fraction, self.max_bus_load);
        BudgetVerdict {
            limits: *self,
            exceeded,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::runtime::timing::{DeadlineMonitor, Samples};

    const MS: u64 = 1_000_000;

    /// One cycle 1 ms late in work, 900 µs latency, three frames lost.
    fn late_cycle() -> TimingReport {
        let mut monitor = DeadlineMonitor::new(10 * MS);
        monitor.record(0, 0, 11 * MS);
        let mut latency = Samples::default();
        latency.push(900_000);
        TimingReport {
            side: "host".into(),
            mode: Mode::Realtime,
            rate_hz: 100,
            cycles: 1,
            warmup_cycles: 0,
            wall_time_s: 0.01,
            latency_us: latency.percentiles(),
            deadlines: monitor.report(),
            incomplete_cycles: 0,
            missed_deadlines: 1,
            frames: FrameCounters {
                lost: 3,
                ..FrameCounters::default()
            },
            bus_load: BusLoadReport::default(),
            udp: None,
            budget: None,
        }
    }

    fn late_cycle_budget() -> Budget {
        Budget {
            max_latency_p99_us: Some(500.0),
            max_missed_deadlines: Some(0),
            max_lost_frames: Some(3),
            ..Budget::default()
        }
    }

    #[test]
    fn budget_names_what_it_exceeds() {
        let report = late_cycle();
        let verdict = late_cycle_budget().check(&report);
        assert_eq!(verdict.exceeded.len(), 2, "{:?}", verdict.exceeded);
        assert!(verdict.exceeded[0].starts_with("latency p99"));
        assert!(verdict.exceeded[1].starts_with("missed deadlines"));
        let file: BudgetFile =
            toml::from_str("[timing]\nmax_missed_deadlines = 5\nmax_latency_us = 1e4\n").unwrap();
        let merged = file.timing.overridden_by(&Budget {
            max_missed_deadlines: Some(0),
            ..Budget::default()
        });
        assert_eq!(merged.max_missed_deadlines, Some(0));
        assert_eq!(merged.max_latency_us, Some(1e4));
        assert!(toml::from_str::<BudgetFile>("[timing]\nmax_lateness = 1\n").is_err());
    }

    #[test]
    fn the_text_both_binaries_print_keeps_its_columns() {
        let mut report = late_cycle();
        report.budget = Some(late_cycle_budget().check(&report));
        let expected = "\
host side, Realtime, 100 Hz: 1 cycles in 0.01 s
  latency (us)   p50     900.0  p99     900.0  max     900.0
  jitter (us)    p50       0.0  p99       0.0  max       0.0
  wake late (us) p50       0.0  p99       0.0  max       0.0
  execution (us) p50   11000.0  p99   11000.0  max   11000.0
  missed deadlines 1 (incomplete cycles 0, skipped 0, overruns 1)
  frames: lost 3 stale 0 out-of-order 0 repeated 0 unknown-id 0 malformed 0 queue-overflows 0
  bus load 0.0 % of 1 Mbit/s measured, 0.0 % by the message table
  budget exceeded: latency p99 (us) 900 > 500
  budget exceeded: missed deadlines 1 > 0
";
        assert_eq!(std::format!("{report}"), expected);
        report.budget = Some(Budget::default().check(&report));
        assert!(std::format!("{report}").ends_with("  budget: met\n"));
    }
}
