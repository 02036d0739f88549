//! The campaign's figures, computed from its records in run order (so they are the same
//! whatever the threads, shards or order the runs were flown in).
//!
//! - **False alarm rate** per flight hour: isolations of an input without a fault on it, in
//!   the fault-free exposure (whole fault-free runs, faulty runs before their onset), over that
//!   exposure.
//! - **Missed detection rate**: faulty runs whose fault was not indicated by the run's end.
//! - **Detection delay**: first indication − onset; **isolation delay**: confirmation − onset.
//! - **Isolation correctness**: of the detected faults, those isolated on their own input with
//!   no other input isolated after onset.
//! - **Identification**: the share identified with the right type, and the error of the
//!   identified value against the true one.
//! - **Minimum detectable fault** per input and kind: the smallest sampled size above which
//!   every sampled fault was detected (`None` when the largest one was missed).
//! - **Control**: the largest deviations from the fault-free twins and the loss-of-control count.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::campaign::record::RunRecord;
use crate::campaign::spec::DrawnKind;

/// Order statistics of a sample (nearest rank).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Distribution {
    /// Sample size.
    pub count: usize,
    /// Mean.
    pub mean: Option<f64>,
    /// Minimum.
    pub min: Option<f64>,
    /// Median.
    pub p50: Option<f64>,
    /// 90th percentile.
    pub p90: Option<f64>,
    /// 99th percentile.
    pub p99: Option<f64>,
    /// Maximum.
    pub max: Option<f64>,
}

impl Distribution {
    /// The distribution of `values` (in any order).
    pub fn of(mut values: Vec<f64>) -> Self {
        values.sort_by(f64::total_cmp);
        let n = values.len();
        if n == 0 {
            return Self::default();
        }
        let rank = |p: f64| values[((p * n as f64).ceil() as usize).clamp(1, n) - 1];
        Self {
            count: n,
            mean: Some(values.iter().sum::<f64>() / n as f64),
            min: values.first().copied(),
            p50: Some(rank(0.5)),
            p90: Some(rank(0.9)),
            p99: Some(rank(0.99)),
            max: values.last().copied(),
        }
    }
}

/// One (input, kind) cell of the fault matrix.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FaultCell {
    /// The input.
    pub input: String,
    /// The fault kind.
    pub kind: String,
    /// Runs with this fault.
    pub runs: usize,
    /// Detected.
    pub detected: usize,
    /// Isolated correctly.
    pub isolated_correctly: usize,
    /// Mean detection delay of the detected (s).
    pub mean_delay_s: Option<f64>,
    /// Smallest size above which every sampled fault was detected.
    pub min_detectable_size: Option<f64>,
    /// Largest missed size.
    pub largest_missed_size: Option<f64>,
}

/// Identification figures of one fault kind.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct IdentificationStats {
    /// Detected faults of the kind.
    pub detected: usize,
    /// Identified with the right type.
    pub right_type: usize,
    /// |identified − true| of those (units of the kind's parameter).
    pub abs_error: Distribution,
    /// |identified − true| / |true| of those with a true value off zero.
    pub relative_error: Distribution,
}

/// Largest deviations and loss of control.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ControlStats {
    /// Bank, pitch, heading (deg), altitude (m), airspeed (m/s): the largest over all runs.
    pub max_deviation: [f64; 5],
    /// The run of the largest bank deviation.
    pub worst_bank_run: Option<u64>,
    /// Runs that left the envelope.
    pub loss_of_control: usize,
    /// Their run numbers (the first 20).
    pub loss_of_control_runs: Vec<u64>,
}

/// Everything `metrics.json` holds.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Metrics {
    /// Runs in the records.
    pub runs: usize,
    /// Runs that could not be flown.
    pub failed_runs: usize,
    /// Runs with a fault.
    pub fault_runs: usize,
    /// Fault-free exposure (flight hours).
    pub exposure_h: f64,
    /// False alarms in that exposure.
    pub false_alarms: usize,
    /// False alarms per flight hour.
    pub false_alarm_rate_per_h: f64,
    /// Faulty runs not detected.
    pub missed_detections: usize,
    /// Their share of the faulty runs.
    pub missed_detection_rate: f64,
    /// Detection delays (s).
    pub detection_delay_s: Distribution,
    /// Isolation delays (s).
    pub isolation_delay_s: Distribution,
    /// Correctly isolated share of the detected faults.
    pub isolation_correct_rate: f64,
    /// Identification per fault kind.
    pub identification: BTreeMap<String, IdentificationStats>,
    /// The identification confusion matrix: per true kind, the faulty runs by what
    /// identification found (its type; `none` detected but not identified, `missed` not
    /// detected).
    pub confusion: BTreeMap<String, BTreeMap<String, usize>>,
    /// The fault matrix, by input then kind.
    pub faults: Vec<FaultCell>,
    /// Control performance.
    pub control: ControlStats,
}

fn ratio(a: usize, b: usize) -> f64 {
    if b == 0 {
        0.0
    } else {
        a as f64 / b as f64
    }
}

/// The figures of `records` (sorted by run first, so they do not depend on the order given).
pub fn compute(records: &[RunRecord]) -> Metrics {
    let mut sorted: Vec<&RunRecord> = records.iter().collect();
    sorted.sort_by_key(|r| r.run);
    let flown: Vec<&RunRecord> = sorted
        .iter()
        .copied()
        .filter(|r| r.error.is_empty())
        .collect();
    let faulty: Vec<&RunRecord> = flown
        .iter()
        .copied()
        .filter(|r| r.case.fault.is_some())
        .collect();
    let exposure_s: f64 = flown.iter().map(|r| r.exposure_s).sum();
    let false_alarms: usize = flown.iter().map(|r| r.false_alarms as usize).sum();
    let onset = |r: &RunRecord| r.case.fault.map_or(0.0, |f| f.onset_s);
    let detected: Vec<&RunRecord> = faulty
        .iter()
        .copied()
        .filter(|r| r.t_detect.is_some())
        .collect();
    let correct = |r: &RunRecord| r.t_isolate.is_some() && !r.wrong_isolation;
    let identification = identification_of(&detected);
    let confusion = confusion_of(&faulty);
    let mut cells: BTreeMap<(usize, String), Vec<&RunRecord>> = BTreeMap::new();
    for r in &faulty {
        if let Some(f) = r.case.fault {
            cells
                .entry((f.input.index(), f.kind.name().to_string()))
                .or_default()
                .push(r);
        }
    }
    let faults = cells
        .into_iter()
        .map(|((input, kind), runs)| {
            let hit: Vec<&&RunRecord> = runs.iter().filter(|r| r.t_detect.is_some()).collect();
            let size = |r: &RunRecord| r.case.fault.map_or(0.0, |f| f.size);
            let largest_missed = runs
                .iter()
                .filter(|r| r.t_detect.is_none())
                .map(|r| size(r))
                .max_by(f64::total_cmp);
            let min_detectable = hit
                .iter()
                .map(|r| size(r))
                .filter(|&s| largest_missed.is_none_or(|m| s > m))
                .min_by(f64::total_cmp);
            let delays: Vec<f64> = hit
                .iter()
                .filter_map(|r| r.t_detect.map(|t| t - onset(r)))
                .collect();
            FaultCell {
                input: fcc::inputs::Input::from_index(input)
                    .map_or("?", |i| i.name())
                    .to_string(),
                kind,
                runs: runs.len(),
                detected: hit.len(),
                isolated_correctly: runs.iter().filter(|r| correct(r)).count(),
                mean_delay_s: Distribution::of(delays).mean,
                min_detectable_size: min_detectable,
                largest_missed_size: largest_missed,
            }
        })
        .collect();
    let mut control = ControlStats::default();
    for r in &flown {
        for (m, d) in control.max_deviation.iter_mut().zip(r.deviation) {
            if d > *m {
                *m = d;
            }
        }
        if r.loss_of_control {
            control.loss_of_control += 1;
            if control.loss_of_control_runs.len() < 20 {
                control.loss_of_control_runs.push(r.run);
            }
        }
    }
    control.worst_bank_run = flown
        .iter()
        .filter(|r| r.deviation[0] > 0.0)
        .max_by(|a, b| {
            a.deviation[0]
                .total_cmp(&b.deviation[0])
                .then(b.run.cmp(&a.run))
        })
        .map(|r| r.run);
    let exposure_h = exposure_s / 3600.0;
    Metrics {
        runs: sorted.len(),
        failed_runs: sorted.len() - flown.len(),
        fault_runs: faulty.len(),
        exposure_h,
        false_alarms,
        false_alarm_rate_per_h: if exposure_h > 0.0 {
            false_alarms as f64 / exposure_h
        } else {
            0.0
        },
        missed_detections: faulty.len() - detected.len(),
        missed_detection_rate: ratio(faulty.len() - detected.len(), faulty.len()),
        detection_delay_s: Distribution::of(
            detected
                .iter()
                .filter_map(|r| r.t_detect.map(|t| t - onset(r)))
                .collect(),
        ),
        isolation_delay_s: Distribution::of(
            faulty
                .iter()
                .filter_map(|r| r.t_isolate.map(|t| t - onset(r)))
                .collect(),
        ),
        isolation_correct_rate: ratio(
            detected.iter().filter(|r| correct(r)).count(),
            detected.len(),
        ),
        identification,
        confusion,
        faults,
        control,
    }
}

/// Per fault kind of the `detected` runs: how many were identified with the right type, and
/// the absolute and relative errors of their size.
fn identification_of(detected: &[&RunRecord]) -> BTreeMap<String, IdentificationStats> {
    let mut by_kind: BTreeMap<String, (usize, usize, Vec<f64>, Vec<f64>)> = BTreeMap::new();
    for r in detected {
        let Some(kind) = r.kind() else { continue };
        let entry = by_kind.entry(kind.name().to_string()).or_default();
        entry.0 += 1;
        // A runaway that reached its stop is one too, with the rate it ran at.
        let right = r.identified_type == RunRecord::expected_identification(kind)
            || (kind == DrawnKind::Runaway && r.identified_type == "runaway_then_stuck");
        if right {
            entry.1 += 1;
            if let (Some(found), Some(truth)) = (r.identified_value, r.true_value) {
                entry.2.push((found - truth).abs());
                if truth.abs() > 1e-12 {
                    entry.3.push(((found - truth) / truth).abs());
                }
            }
        }
    }
    by_kind
        .into_iter()
        .map(|(k, (detected, right_type, errors, relative))| {
            (
                k,
                IdentificationStats {
                    detected,
                    right_type,
                    abs_error: Distribution::of(errors),
                    relative_error: Distribution::of(relative),
                },
            )
        })
        .collect()
}

/// The confusion matrix of the `faulty` runs: true kind × what identification found.
fn confusion_of(faulty: &[&RunRecord]) -> BTreeMap<String, BTreeMap<String, usize>> {
    let mut matrix: BTreeMap<String, BTreeMap<String, usize>> = BTreeMap::new();
    for r in faulty {
        let Some(kind) = r.kind() else { continue };
        let found = if r.t_detect.is_none() {
            "missed"
        } else if r.identified_type.is_empty() {
            "none"
        } else {
            r.identified_type.as_str()
        };
        *matrix
            .entry(kind.name().to_string())
            .or_default()
            .entry(found.to_string())
            .or_default() += 1;
    }
    matrix
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_rank_percentiles_of_one_to_ten() {
        let d = Distribution::of((1..=10).rev().map(f64::from).collect());
        assert_eq!(d.count, 10);
        assert_eq!(d.min, Some(1.0));
        assert_eq!(d.p50, Some(5.0));
        assert_eq!(d.p90, Some(9.0));
        assert_eq!(d.p99, Some(10.0));
        assert_eq!(d.mean, Some(5.5));
        assert_eq!(Distribution::of(Vec::new()).mean, None);
    }

    #[test]
    fn the_confusion_matrix_counts_each_faulty_run_once_by_what_was_found() {
        let text = include_str!("../../../campaigns/smoke.toml");
        let campaign =
            crate::campaign::draw::Campaign::parse(text, "smoke", std::path::Path::new("."))
                .unwrap();
        // Three faulty cases of one kind: identified right (10 % off), wrong, missed.
        let faulty: Vec<_> = (0..200)
            .map(|k| campaign.case(k))
            .filter(|c| c.fault.is_some_and(|f| f.kind == DrawnKind::StuckAt))
            .take(3)
            .collect();
        assert_eq!(faulty.len(), 3);
        let record = |case: &crate::campaign::draw::RunCase, found: &str, t_detect| {
            let mut r = RunRecord::failed(case.clone(), 0, String::new());
            r.t_detect = t_detect;
            r.identified_type = found.to_string();
            r.identified_value = Some(0.011);
            r.true_value = Some(0.01);
            r
        };
        let records = [
            record(&faulty[0], "stuck", Some(1.0)),
            record(&faulty[1], "runaway", Some(1.0)),
            record(&faulty[2], "", None),
        ];
        let m = compute(&records);
        let row = &m.confusion["stuck_at"];
        assert_eq!(row["stuck"], 1);
        assert_eq!(row["runaway"], 1);
        assert_eq!(row["missed"], 1);
        assert_eq!(row.values().sum::<usize>(), 3);
        let id = &m.identification["stuck_at"];
        assert_eq!((id.detected, id.right_type), (2, 1));
        assert!((id.abs_error.max.unwrap() - 0.001).abs() < 1e-12);
        assert!((id.relative_error.max.unwrap() - 0.1).abs() < 1e-9);
    }
}
