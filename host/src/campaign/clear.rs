//! `ftc clear`: worst-case search over the uncertainty box (and the flight envelope) for each
//! fault: the largest detection delay, and the largest deviation after reconfiguration.
//!
//! The box is the campaign's: its flight ranges and `[uncertainty]` ranges, as the unit cube of
//! [`crate::campaign::spec::BOX_DIMENSIONS`] coordinates; the turbulence is the most severe the
//! campaign lists, the seed the campaign's. For each case and each of the two criteria the
//! search is **random restarts with a coordinate pattern search**: from the box centre and from
//! seeded random points, try ± a step on each coordinate in turn, move on any improvement,
//! halve the step when none, restart when the step is below 1/64 of the box; it stops at the
//! evaluation budget. It is deterministic (one seeded stream per case) and bounded (exactly the
//! budget's closed-loop runs per criterion). A local method, it finds a worst case, not the
//! worst: the report says how many evaluations found it.
//!
//! Criteria: detection delay = first indication − onset (a missed fault counts as the run's
//! remaining time plus one second, so any miss is worse than any detection); deviation = the
//! largest bank plus the largest pitch deviation from the fault-free twin (deg), plus 1000 if
//! control is lost.

use std::fmt::Write as _;
use std::path::Path;

use ftc_scenario::TurbulenceSeverity;
use rayon::prelude::*;
use serde::Serialize;

use crate::campaign::draw::{Campaign, DrawnFault, BOX_DIMENSIONS};
use crate::campaign::spec::ClearanceCase;
use crate::plant::rng::Rng;
use crate::sim::RunOptions;

/// The worst case found for one criterion.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct WorstCase {
    /// The criterion's value.
    pub value: f64,
    /// Detection delay there (s; `None`: missed).
    pub delay_s: Option<f64>,
    /// Bank and pitch deviations there (deg).
    pub deviation_deg: [f64; 2],
    /// Loss of control there.
    pub loss_of_control: bool,
    /// The evaluation that found it (1-based).
    pub found_at: usize,
    /// The scenario file that reproduces it.
    pub scenario: String,
}

/// One case's result.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CaseResult {
    /// The case.
    pub case: ClearanceCase,
    /// Largest detection delay found.
    pub worst_delay: WorstCase,
    /// Largest deviation found.
    pub worst_deviation: WorstCase,
}

/// The cases: the campaign's `[[clearance.case]]`, or each (input, kind) of `[fault]` at the
/// top of its size range with the onset in the middle of its range.
pub fn cases(campaign: &Campaign) -> Vec<ClearanceCase> {
    if !campaign.file.clearance.case.is_empty() {
        return campaign.file.clearance.case.clone();
    }
    let onset = campaign.file.fault.onset_s;
    crate::campaign::fault_pairs(campaign)
        .into_iter()
        .map(|(input, kind)| ClearanceCase {
            input,
            kind,
            size: campaign.sizes_for(input).of(kind).map_or(0.0, |r| r[1]),
            onset_s: 0.5 * (onset[0] + onset[1]),
        })
        .collect()
}

struct Evaluation {
    delay_s: Option<f64>,
    deviation_deg: [f64; 2],
    loss_of_control: bool,
    text: String,
}

fn evaluate(
    campaign: &Campaign,
    case: &ClearanceCase,
    u: &[f64; BOX_DIMENSIONS],
) -> anyhow::Result<Evaluation> {
    let turbulence = campaign
        .file
        .flight
        .turbulence
        .iter()
        .copied()
        .max_by_key(|t| match t {
            TurbulenceSeverity::None => 0,
            TurbulenceSeverity::Light => 1,
            TurbulenceSeverity::Moderate => 2,
            TurbulenceSeverity::Severe => 3,
        })
        .unwrap_or_default();
    let hz = campaign.sizes_for(case.input).oscillation_hz;
    let fault = DrawnFault {
        input: case.input,
        kind: case.kind,
        size: case.size,
        onset_s: case.onset_s,
        sign: 1.0,
        frequency_hz: 0.5 * (hz[0] + hz[1]),
    };
    let mut run = campaign.case_at(0, campaign.file.seed >> 1, u, turbulence, Some(fault));
    let (text, loaded) = crate::campaign::run_scenario_text(campaign, &mut run)?;
    let summary = crate::sim::run_scenario(&loaded, &RunOptions::default())?.summary;
    let d = summary.max_deviation;
    Ok(Evaluation {
        delay_s: summary
            .faults
            .first()
            .and_then(|f| f.t_detect)
            .map(|t| t - case.onset_s),
        deviation_deg: [d.bank_deg, d.pitch_deg],
        loss_of_control: summary.loss_of_control,
        text,
    })
}

/// Random restarts and coordinate pattern search maximising `score` within `budget` runs.
fn search(
    campaign: &Campaign,
    case: &ClearanceCase,
    budget: usize,
    rng: &mut Rng,
    score: impl Fn(&Evaluation) -> f64,
) -> anyhow::Result<(f64, Evaluation, usize)> {
    let mut used = 0usize;
    let mut best: Option<(f64, Evaluation, usize)> = None;
    let mut start = [0.5; BOX_DIMENSIONS];
    while used < budget {
        let mut here = start;
        let first = evaluate(campaign, case, &here)?;
        used += 1;
        let mut here_score = score(&first);
        if best.as_ref().is_none_or(|b| here_score > b.0) {
            best = Some((here_score, first, used));
        }
        let mut step = 0.25;
        while used < budget && step >= 1.0 / 64.0 {
            let mut moved = false;
            for d in 0..BOX_DIMENSIONS {
                for sign in [1.0, -1.0] {
                    if used >= budget {
                        break;
                    }
                    let mut trial = here;
                    trial[d] = (trial[d] + sign * step).clamp(0.0, 1.0);
                    if trial[d] == here[d] {
                        continue;
                    }
                    let e = evaluate(campaign, case, &trial)?;
                    used += 1;
                    let s = score(&e);
                    if s > here_score {
                        here = trial;
                        here_score = s;
                        moved = true;
                        if best.as_ref().is_none_or(|b| s > b.0) {
                            best = Some((s, e, used));
                        }
                        break;
                    }
                }
            }
            if !moved {
                step *= 0.5;
            }
        }
        for v in &mut start {
            *v = rng.uniform_open();
        }
    }
    best.ok_or_else(|| anyhow::anyhow!("clearance: a budget of at least one run is needed"))
}

/// Searches each case's worst detection delay and worst deviation with `budget` runs each,
/// writing `clearance.md`, `clearance.json` and the worst cases' scenario files to `out`.
pub fn clear(
    campaign: &Campaign,
    out: &Path,
    budget: usize,
    threads: usize,
) -> anyhow::Result<Vec<CaseResult>> {
    crate::campaign::prepare(campaign, out)?;
    let worst_dir = out.join("worst");
    ftc_scenario::output::prepare_dir(&worst_dir, "--out")?;
    let remaining = campaign.file.duration_s;
    let cases = cases(campaign);
    let results: Vec<anyhow::Result<CaseResult>> = crate::campaign::pool(threads)?.install(|| {
        cases
            .par_iter()
            .enumerate()
            .map(|(k, case)| {
                let mut rng = Rng::new(campaign.file.seed, 0x434c_4541_5200 ^ k as u64);
                let delay = |e: &Evaluation| e.delay_s.unwrap_or(remaining - case.onset_s + 1.0);
                let deviation = |e: &Evaluation| {
                    e.deviation_deg[0]
                        + e.deviation_deg[1]
                        + if e.loss_of_control { 1000.0 } else { 0.0 }
                };
                let stem = format!("{}-{}", case.input.name(), case.kind.name());
                let mut worst = |criterion: &str,
                                 score: &dyn Fn(&Evaluation) -> f64|
                 -> anyhow::Result<WorstCase> {
                    let (value, e, found_at) = search(campaign, case, budget, &mut rng, score)?;
                    // The run files live one folder down, as the fdd path expects.
                    let name = format!("{stem}-{criterion}.toml");
                    let path = worst_dir.join(&name);
                    ftc_scenario::output::write(&path, &e.text)?;
                    Ok(WorstCase {
                        value,
                        delay_s: e.delay_s,
                        deviation_deg: e.deviation_deg,
                        loss_of_control: e.loss_of_control,
                        found_at,
                        scenario: format!("worst/{name}"),
                    })
                };
                Ok(CaseResult {
                    case: case.clone(),
                    worst_delay: worst("delay", &delay)?,
                    worst_deviation: worst("deviation", &deviation)?,
                })
            })
            .collect()
    });
    let results: Vec<CaseResult> = results.into_iter().collect::<anyhow::Result<_>>()?;
    ftc_scenario::output::write(
        &out.join("clearance.json"),
        serde_json::to_string_pretty(&results)?,
    )?;
    let mut md = format!(
        "# Clearance: worst cases over the uncertainty box ({budget} runs per criterion)\n\n\
         | input | fault | size | worst delay (s) | found at | scenario | worst bank + pitch \
         deviation (deg) | found at | scenario |\n|---|---|---|---|---|---|---|---|---|\n"
    );
    for r in &results {
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {} | {:.2}{} | {} | {} |",
            r.case.input.name(),
            r.case.kind.name(),
            r.case.size,
            r.worst_delay
                .delay_s
                .map_or("missed".into(), |d| format!("{d:.3}")),
            r.worst_delay.found_at,
            r.worst_delay.scenario,
            r.worst_deviation.deviation_deg[0] + r.worst_deviation.deviation_deg[1],
            if r.worst_deviation.loss_of_control {
                " (loss of control)"
            } else {
                ""
            },
            r.worst_deviation.found_at,
            r.worst_deviation.scenario,
        );
    }
    ftc_scenario::output::write(&out.join("clearance.md"), md)?;
    Ok(results)
}
