//! Campaigns that compare FCC architectures: a campaign file whose `compare` list names two or
//! more (`[[compare]]` tables, each an `[fcc]` table) flies every draw with each.
//!
//! Each architecture is the same campaign with its `fcc` set and no `compare`, flown into its
//! own subdirectory (`DIR/<label>/`, a whole campaign directory: resumable, replayable run by
//! run). A run's draw (faults, conditions, uncertainty, seed) depends only on the campaign's
//! seed and the run's index, never on the architecture, so run i is the same flight in every
//! subdirectory. When all are complete, `DIR/comparison.md` and `DIR/comparison.json` put the
//! metrics side by side, and the paired differences against the first architecture run by run
//! (mean and a 95 % interval from the normal approximation, the runs being independent draws).

use std::path::{Path, PathBuf};

use ftc_scenario::error::InputError;
use ftc_scenario::FccArchitecture;
use serde::Serialize;

use super::draw::Campaign;
use super::metrics::Metrics;
use super::record::RunRecord;
use super::{run, write_atomically, Outcome, Plan};

/// Most architectures one campaign compares.
pub const MAX_ARCHITECTURES: usize = 8;

/// Checks a `compare` list: empty, or 2..=[`MAX_ARCHITECTURES`] distinct architectures.
pub fn check(compare: &[FccArchitecture], origin: &str) -> Result<(), InputError> {
    let bad = |what: String| Err(InputError::new(format!("{origin}: compare: {what}")));
    if compare.len() == 1 || compare.len() > MAX_ARCHITECTURES {
        return bad(format!(
            "{} architectures; name 2 to {MAX_ARCHITECTURES}",
            compare.len()
        ));
    }
    for (k, a) in compare.iter().enumerate() {
        if compare.iter().take(k).any(|b| b == a) {
            return bad(format!("{} is named twice", a.label()));
        }
    }
    Ok(())
}

/// The campaign of each architecture, with its directory under `dir`.
pub fn variants(campaign: &Campaign, dir: &Path) -> Vec<(FccArchitecture, Campaign, PathBuf)> {
    campaign
        .file
        .compare
        .iter()
        .map(|architecture| {
            let mut variant = campaign.clone();
            variant.file.fcc = *architecture;
            variant.file.compare = Vec::new();
            (*architecture, variant, dir.join(architecture.label()))
        })
        .collect()
}

/// One architecture's outcome.
pub struct Flown {
    /// The architecture.
    pub architecture: FccArchitecture,
    /// Its directory.
    pub dir: PathBuf,
    /// What its campaign did.
    pub outcome: Outcome,
}

/// Flies every architecture's campaign (each resumable as any campaign); when every one is
/// complete, writes the comparison. Returns each architecture's outcome.
pub fn fly(campaign: &Campaign, dir: &Path, plan: &Plan) -> anyhow::Result<Vec<Flown>> {
    ftc_scenario::output::prepare_dir(dir, "--out")?;
    let mut flown = Vec::new();
    for (architecture, variant, sub) in variants(campaign, dir) {
        let outcome = run(&variant, &sub, plan)?;
        flown.push(Flown {
            architecture,
            dir: sub,
            outcome,
        });
    }
    let complete: Option<Vec<(String, &Metrics, &[RunRecord])>> = flown
        .iter()
        .map(|f| {
            let metrics = f.outcome.metrics.as_ref()?;
            let records = f.outcome.records.as_deref()?;
            Some((f.architecture.label(), metrics, records))
        })
        .collect();
    if let Some(complete) = complete {
        let comparison = Comparison::of(&campaign.file.name, &complete);
        write_atomically(
            &dir.join("comparison.json"),
            serde_json::to_string_pretty(&comparison)?.as_bytes(),
        )?;
        write_atomically(&dir.join("comparison.md"), comparison.markdown().as_bytes())?;
    }
    Ok(flown)
}

/// A mean with its 95 % interval's half-width.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Estimate {
    /// Mean of the paired differences.
    pub mean: f64,
    /// 1.96 standard errors.
    pub ci95: f64,
}

impl Estimate {
    fn of(values: &[f64]) -> Option<Estimate> {
        let n = values.len();
        if n < 2 {
            return None;
        }
        let mean = values.iter().sum::<f64>() / n as f64;
        let var = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
        Some(Estimate {
            mean,
            ci95: 1.96 * (var / n as f64).sqrt(),
        })
    }

    fn text(e: Option<Estimate>) -> String {
        e.map_or("-".into(), |e| format!("{:+.3} ± {:.3}", e.mean, e.ci95))
    }
}

/// The names of the five deviations, in [`RunRecord::deviation`]'s order.
const DEVIATIONS: [&str; 5] = [
    "bank (deg)",
    "pitch (deg)",
    "heading (deg)",
    "altitude (m)",
    "airspeed (m/s)",
];

/// One architecture against the first, run by run.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Paired {
    /// The architecture.
    pub label: String,
    /// The one it is compared with.
    pub against: String,
    /// Runs flown by both.
    pub runs: usize,
    /// Its largest deviation minus the other's, per run, in [`DEVIATIONS`]' order.
    pub deviation: [Option<Estimate>; 5],
    /// Runs only it lost control in.
    pub only_it_lost: usize,
    /// Runs only the other lost control in.
    pub only_other_lost: usize,
    /// Faulty runs only it detected.
    pub only_it_detected: usize,
    /// Faulty runs only the other detected.
    pub only_other_detected: usize,
}

fn paired(label: &str, against: &str, it: &[RunRecord], other: &[RunRecord]) -> Paired {
    let both: Vec<(&RunRecord, &RunRecord)> = it
        .iter()
        .filter(|r| r.error.is_empty())
        .filter_map(|r| {
            other
                .iter()
                .find(|o| o.run == r.run && o.error.is_empty())
                .map(|o| (r, o))
        })
        .collect();
    let deviation = core::array::from_fn(|k| {
        let d: Vec<f64> = both
            .iter()
            .map(|(a, b)| a.deviation[k] - b.deviation[k])
            .filter(|v| v.is_finite())
            .collect();
        Estimate::of(&d)
    });
    let count =
        |f: &dyn Fn(&RunRecord, &RunRecord) -> bool| both.iter().filter(|(a, b)| f(a, b)).count();
    let faulty = |r: &RunRecord| r.case.fault.is_some();
    Paired {
        label: label.to_string(),
        against: against.to_string(),
        runs: both.len(),
        deviation,
        only_it_lost: count(&|a, b| a.loss_of_control && !b.loss_of_control),
        only_other_lost: count(&|a, b| b.loss_of_control && !a.loss_of_control),
        only_it_detected: count(&|a, b| faulty(a) && a.t_detect.is_some() && b.t_detect.is_none()),
        only_other_detected: count(&|a, b| {
            faulty(a) && b.t_detect.is_some() && a.t_detect.is_none()
        }),
    }
}

/// One architecture's figures.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Side {
    /// Its label.
    pub label: String,
    /// Its campaign's metrics (as in its own `metrics.json`).
    pub metrics: Metrics,
}

/// `comparison.json`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Comparison {
    /// The campaign.
    pub campaign: String,
    /// Each architecture, in the file's order.
    pub architectures: Vec<Side>,
    /// Each architecture after the first against the first.
    pub paired: Vec<Paired>,
}

impl Comparison {
    /// The comparison of complete campaigns (label, metrics, records), the first the baseline.
    pub fn of(campaign: &str, sides: &[(String, &Metrics, &[RunRecord])]) -> Comparison {
        let paired = match sides.split_first() {
            Some(((base, _, base_records), rest)) => rest
                .iter()
                .map(|(label, _, records)| paired(label, base, records, base_records))
                .collect(),
            None => Vec::new(),
        };
        Comparison {
            campaign: campaign.to_string(),
            architectures: sides
                .iter()
                .map(|(label, metrics, _)| Side {
                    label: label.clone(),
                    metrics: (*metrics).clone(),
                })
                .collect(),
            paired,
        }
    }

    /// `comparison.md`: the figures side by side, then the paired differences.
    pub fn markdown(&self) -> String {
        let mut out = format!(
            "# {}: {} FCC architectures on the same draws\n\n",
            self.campaign,
            self.architectures.len()
        );
        let header: Vec<&str> = self
            .architectures
            .iter()
            .map(|s| s.label.as_str())
            .collect();
        out += &format!(
            "| | {} |\n|---|{}\n",
            header.join(" | "),
            "---|".repeat(header.len())
        );
        let row = |name: &str, f: &dyn Fn(&Metrics) -> String| {
            let cells: Vec<String> = self.architectures.iter().map(|s| f(&s.metrics)).collect();
            format!("| {name} | {} |\n", cells.join(" | "))
        };
        out += &row("runs (failed)", &|m| {
            format!("{} ({})", m.runs, m.failed_runs)
        });
        out += &row("loss of control", &|m| {
            m.control.loss_of_control.to_string()
        });
        for (k, name) in DEVIATIONS.iter().enumerate() {
            out += &row(&format!("largest deviation, {name}"), &|m| {
                format!("{:.3}", m.control.max_deviation[k])
            });
        }
        out += &row("missed detections", &|m| {
            format!(
                "{} ({:.1} %)",
                m.missed_detections,
                100.0 * m.missed_detection_rate
            )
        });
        out += &row("false alarms (per h)", &|m| {
            format!("{} ({:.2})", m.false_alarms, m.false_alarm_rate_per_h)
        });
        out += &row("isolated correctly", &|m| {
            format!("{:.1} %", 100.0 * m.isolation_correct_rate)
        });
        out += &row("detection delay, median (s)", &|m| {
            m.detection_delay_s
                .p50
                .map_or("-".into(), |v| format!("{v:.3}"))
        });
        for p in &self.paired {
            out += &format!(
                "\n## {} against {} ({} runs flown by both)\n\nPer run, its largest deviation \
                 minus the other's: mean ± 95 % interval.\n\n| | difference |\n|---|---|\n",
                p.label, p.against, p.runs
            );
            for (name, e) in DEVIATIONS.iter().zip(p.deviation) {
                out += &format!("| {name} | {} |\n", Estimate::text(e));
            }
            out += &format!(
                "| loss of control: only {} / only {} | {} / {} |\n",
                p.label, p.against, p.only_it_lost, p.only_other_lost
            );
            out += &format!(
                "| faults detected: only {} / only {} | {} / {} |\n",
                p.label, p.against, p.only_it_detected, p.only_other_detected
            );
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_interval_is_the_normal_approximation_of_the_mean() {
        // Mean 2, sample variance 2.5 over 5 values: 1.96·√(2.5/5).
        let Some(e) = Estimate::of(&[0.0, 1.0, 2.0, 3.0, 4.0]) else {
            panic!("no estimate");
        };
        assert_eq!(e.mean, 2.0);
        assert!((e.ci95 - 1.96 * (0.5_f64).sqrt()).abs() < 1e-12);
        assert_eq!(Estimate::of(&[1.0]), None);
    }

    #[test]
    fn a_compare_list_names_two_or_more_distinct_architectures() {
        let wls = FccArchitecture {
            allocation: fcc::control::distribution::Allocator::Wls,
            ..FccArchitecture::default()
        };
        assert!(check(&[], "c.toml").is_ok());
        assert!(check(&[FccArchitecture::default(), wls], "c.toml").is_ok());
        let one = check(&[wls], "c.toml").map_err(|e| e.to_string());
        assert!(one.is_err_and(|e| e.contains("name 2 to 8")));
        let twice = check(&[wls, wls], "c.toml").map_err(|e| e.to_string());
        assert!(twice.is_err_and(|e| e.contains("wls+ndi is named twice")));
    }
}
