//! Assessment at scale: Monte Carlo campaigns over faults, flight conditions, parametric
//! uncertainty and seeds; FDD tuning on recorded flights; worst-case clearance.
//!
//! - [`spec`]: the campaign file and the scenario of each run (drawn from the run's own stream).
//! - [`record`], [`table`]: one run's result as a row; rows as Parquet.
//! - [`metrics`], [`report`]: the figures and the report (Markdown table, PNG and SVG plots).
//! - [`tune`]: multi-objective tuning of each FDD channel by replaying recorded flights.
//! - [`clear`]: worst-case search over the uncertainty box for each fault.
//! - [`compare`]: one campaign flown with several FCC architectures, side by side.
//!
//! A campaign directory holds `campaign.toml` (the campaign as run), `fdd.toml` (its FDD file,
//! if it names one), `runs/NNNNN.toml` (every run's scenario, replayable with `ftc run`),
//! `results/NNNNN.json` (every finished run: what a resumed campaign keeps), and per shard
//! `shard-I-of-N.parquet`; a whole campaign (one shard, or shards merged) adds
//! `results.parquet`, `metrics.json`, `report.md` and the plots. Which runs a shard flies,
//! and every run's scenario, depend only on the campaign file: the metrics are the same on any
//! number of threads or shards.

pub mod clear;
pub mod compare;
pub mod draw;
pub mod metrics;
pub mod record;
pub mod report;
pub mod spec;
pub mod table;
pub mod tune;

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

use ftc_scenario::error::InputError;
use ftc_scenario::ActuatorFaultKind;
use ftc_scenario::{LoadedScenario, Scenario};
use rayon::prelude::*;

use crate::assessment::fnv1a;
use crate::campaign::draw::{Campaign, RunCase};
use crate::campaign::metrics::Metrics;
use crate::campaign::record::RunRecord;
use crate::campaign::spec::DrawnKind;
use crate::sim::RunOptions;

/// One of N deterministic partitions of a campaign: run i belongs to shard i mod N.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    /// This shard, 0-based.
    pub index: usize,
    /// Shards in all.
    pub count: usize,
}

impl Shard {
    /// The whole campaign.
    pub const WHOLE: Shard = Shard { index: 0, count: 1 };

    /// Parses `I/N`, or `N` alone with I from `SLURM_ARRAY_TASK_ID` or `JOB_COMPLETION_INDEX`
    /// (`env` gives the variables).
    pub fn parse(text: &str, env: impl Fn(&str) -> Option<String>) -> Result<Shard, InputError> {
        let bad = |what: &str| InputError::new(format!("--shard {text}: {what}"));
        let (index, count) = match text.split_once('/') {
            Some((i, n)) => (i.trim().to_string(), n.trim()),
            None => {
                let i = env("SLURM_ARRAY_TASK_ID")
                    .or_else(|| env("JOB_COMPLETION_INDEX"))
                    .ok_or_else(|| {
                        bad("give I/N, or N with SLURM_ARRAY_TASK_ID or JOB_COMPLETION_INDEX set")
                    })?;
                (i, text.trim())
            }
        };
        let index: usize = index.parse().map_err(|_| bad("I is not a whole number"))?;
        let count: usize = count.parse().map_err(|_| bad("N is not a whole number"))?;
        if count == 0 || index >= count {
            return Err(bad("needs 0 <= I < N"));
        }
        Ok(Shard { index, count })
    }

    /// The runs of this shard.
    pub fn runs(self, total: usize) -> impl Iterator<Item = usize> {
        (self.index..total).step_by(self.count)
    }

    /// The shard's results file name.
    pub fn file_name(self) -> String {
        format!("shard-{}-of-{}.parquet", self.index, self.count)
    }
}

/// How a campaign is flown.
#[derive(Clone, Debug)]
pub struct Plan {
    /// Worker threads (0: one per core).
    pub threads: usize,
    /// Which part of the campaign.
    pub shard: Shard,
    /// Fly at most this many runs not yet finished, then stop (resumable).
    pub max_runs: Option<usize>,
    /// Draw a progress bar with the ETA (only on a terminal).
    pub progress: bool,
}

impl Default for Plan {
    fn default() -> Self {
        Self {
            threads: 0,
            shard: Shard::WHOLE,
            max_runs: None,
            progress: false,
        }
    }
}

/// What flying a campaign (or a shard of it) did.
#[derive(Clone, Debug)]
pub struct Outcome {
    /// Runs of the shard.
    pub shard_runs: usize,
    /// Runs found finished and kept.
    pub kept: usize,
    /// Runs flown now.
    pub flown: usize,
    /// The shard's records, if it is complete.
    pub records: Option<Vec<RunRecord>>,
    /// The metrics, when the whole campaign is complete in this directory's one shard.
    pub metrics: Option<Metrics>,
    /// Wall time of the runs flown (s).
    pub wall_s: f64,
}

/// The campaign's fingerprint: its file as run and its FDD file.
pub fn fingerprint(campaign: &Campaign) -> String {
    let text = toml::to_string(&campaign.file).unwrap_or_default();
    let words = text
        .bytes()
        .chain(campaign.fdd_text.iter().flat_map(|t| t.bytes()))
        .map(u64::from);
    format!("{:016x}:{}", fnv1a(words), campaign.file.runs)
}

fn text_hash(text: &str) -> u64 {
    fnv1a(text.bytes().map(u64::from))
}

fn write_atomically(path: &Path, contents: &[u8]) -> anyhow::Result<()> {
    let tmp = path.with_extension("tmp");
    std::fs::write(&tmp, contents).map_err(|e| anyhow::anyhow!("{}: {e}", tmp.display()))?;
    std::fs::rename(&tmp, path).map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
    Ok(())
}

/// Creates the campaign directory, or checks that it holds the same campaign.
pub fn prepare(campaign: &Campaign, dir: &Path) -> anyhow::Result<()> {
    for sub in ["runs", "results"] {
        ftc_scenario::output::prepare_dir(&dir.join(sub), "--out")?;
    }
    let text = toml::to_string(&campaign.file)?;
    let path = dir.join("campaign.toml");
    match std::fs::read_to_string(&path) {
        Ok(existing) if existing != text => {
            let stored = Campaign::parse(&existing, &path.display().to_string(), dir)
                .map(|c| c.file.name)
                .unwrap_or_default();
            return Err(InputError::new(format!(
                "{}: holds a different campaign ({stored:?}); resume only the same campaign, or \
                 choose another --out",
                dir.display()
            ))
            .into());
        }
        Ok(_) => {}
        Err(_) => write_atomically(&path, text.as_bytes())?,
    }
    if let Some(fdd) = &campaign.fdd_text {
        write_atomically(&dir.join("fdd.toml"), fdd.as_bytes())?;
    }
    Ok(())
}

/// The file name of run `index`'s scenario.
pub fn run_file(dir: &Path, index: usize) -> PathBuf {
    dir.join("runs").join(format!("{index:05}.toml"))
}

fn result_file(dir: &Path, index: usize) -> PathBuf {
    dir.join("results").join(format!("{index:05}.json"))
}

/// The fault's parameter in the units identification reports it in.
fn true_value(scenario: &Scenario) -> Option<f64> {
    scenario.actuator_fault.first().map(|f| match f.kind {
        ActuatorFaultKind::StuckAt { position } => position,
        ActuatorFaultKind::Runaway { rate } => rate,
        ActuatorFaultKind::LossOfEfficiency { factor } => factor,
        ActuatorFaultKind::Oscillatory { amplitude, .. } => amplitude,
        _ => f64::NAN,
    })
}

/// A run's scenario, as the text of its file and that text parsed and loaded (what is flown).
pub fn run_scenario_text(
    campaign: &Campaign,
    case: &mut RunCase,
) -> Result<(String, LoadedScenario), InputError> {
    let fdd_name = campaign.fdd_text.as_ref().map(|_| Path::new("../fdd.toml"));
    let scenario = campaign.scenario(case, fdd_name)?;
    let text = toml::to_string(&scenario)
        .map_err(|e| InputError::new(format!("{}: cannot write: {e}", scenario.name)))?;
    let parsed = Scenario::parse(&text, &scenario.name)?;
    let fdd = match &campaign.fdd_text {
        Some(fdd) => {
            ftc_scenario::fdd_file::FddFile::parse(fdd, "fdd.toml")?.to_config("fdd.toml")?
        }
        None => fcc::fdd::FddConfig::standard(parsed.fcc_period_s() as f32),
    };
    Ok((
        text,
        LoadedScenario {
            scenario: parsed,
            fdd,
        },
    ))
}

/// Flies run `index`; writes its scenario file under `dir` when given.
pub fn fly(campaign: &Campaign, index: usize, dir: Option<&Path>) -> anyhow::Result<RunRecord> {
    let mut case = campaign.case(index);
    let (text, loaded) = match run_scenario_text(campaign, &mut case) {
        Ok(v) => v,
        Err(e) => return Ok(RunRecord::failed(case, 0, e.to_string())),
    };
    let hash = text_hash(&text);
    if let Some(dir) = dir {
        write_atomically(&run_file(dir, index), text.as_bytes())?;
    }
    let options = RunOptions {
        skip_reference: !campaign.file.reference,
        ..RunOptions::default()
    };
    Ok(match crate::sim::run_scenario(&loaded, &options) {
        Ok(outcome) => RunRecord::flown(case, hash, &outcome.summary, true_value(&loaded.scenario)),
        Err(e) => RunRecord::failed(case, hash, format!("{e:#}")),
    })
}

fn finished(dir: &Path, index: usize) -> Option<RunRecord> {
    let text = std::fs::read_to_string(result_file(dir, index)).ok()?;
    table::from_json(&text)
        .ok()
        .filter(|r| r.run == index as u64)
}

/// Most worker threads a campaign, tuning or clearance asks for: far above any machine's
/// cores, far below what exhausts the process's memory for stacks.
pub const MAX_THREADS: usize = 1024;

/// A rayon pool of `threads` workers (0: one per core; at most [`MAX_THREADS`]).
pub fn pool(threads: usize) -> anyhow::Result<rayon::ThreadPool> {
    if threads > MAX_THREADS {
        return Err(InputError::new(format!(
            "--threads {threads}: at most {MAX_THREADS} worker threads"
        ))
        .into());
    }
    Ok(rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()?)
}

fn progress_bar(len: usize, show: bool, what: &str) -> indicatif::ProgressBar {
    if !show {
        return indicatif::ProgressBar::hidden();
    }
    let bar = indicatif::ProgressBar::new(len as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{msg} [{bar:40}] {pos}/{len} runs, {per_sec}, eta {eta}",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    bar.set_message(what.to_string());
    bar
}

/// Flies the shard's unfinished runs in parallel, keeping the finished ones; when the shard is
/// complete writes its Parquet file, and for a whole campaign the metrics and the report.
pub fn run(campaign: &Campaign, dir: &Path, plan: &Plan) -> anyhow::Result<Outcome> {
    prepare(campaign, dir)?;
    let total = campaign.file.runs;
    let mine: Vec<usize> = plan.shard.runs(total).collect();
    let mut records: Vec<Option<RunRecord>> = mine.iter().map(|&i| finished(dir, i)).collect();
    let kept = records.iter().filter(|r| r.is_some()).count();
    let pending: Vec<usize> = mine
        .iter()
        .zip(&records)
        .filter(|(_, r)| r.is_none())
        .map(|(&i, _)| i)
        .take(plan.max_runs.unwrap_or(usize::MAX))
        .collect();
    let bar = progress_bar(pending.len(), plan.progress, &campaign.file.name);
    let start = std::time::Instant::now();
    let done = AtomicUsize::new(0);
    let flown: Vec<anyhow::Result<RunRecord>> = pool(plan.threads)?.install(|| {
        pending
            .par_iter()
            .map(|&i| {
                let record = fly(campaign, i, Some(dir))?;
                write_atomically(&result_file(dir, i), table::to_json(&record).as_bytes())?;
                done.fetch_add(1, Ordering::Relaxed);
                bar.inc(1);
                Ok(record)
            })
            .collect()
    });
    bar.finish_and_clear();
    let wall_s = start.elapsed().as_secs_f64();
    let flown_count = flown.len();
    for record in flown {
        let record = record?;
        let slot = mine
            .iter()
            .position(|&i| i as u64 == record.run)
            .ok_or_else(|| anyhow::anyhow!("run {} is not in this shard", record.run))?;
        records[slot] = Some(record);
    }
    let complete: Option<Vec<RunRecord>> = records.into_iter().collect();
    let mut metrics = None;
    if let Some(records) = &complete {
        let fingerprint = fingerprint(campaign);
        table::write(&dir.join(plan.shard.file_name()), records, &fingerprint)?;
        if plan.shard == Shard::WHOLE {
            metrics = Some(finish(dir, records, &fingerprint)?);
            plot_worst(campaign, dir, records)?;
        }
    }
    Ok(Outcome {
        shard_runs: mine.len(),
        kept,
        flown: flown_count,
        records: complete,
        metrics,
        wall_s,
    })
}

/// Runs whose plots a whole campaign's report links.
pub const WORST_PLOTTED: usize = 3;

/// The [`WORST_PLOTTED`] flown runs of the largest bank deviation from their fault-free twin
/// (ties to the lower run), worst first.
pub fn worst_runs(records: &[RunRecord]) -> Vec<u64> {
    let mut flown: Vec<&RunRecord> = records
        .iter()
        .filter(|r| r.error.is_empty() && r.deviation[0] > 0.0)
        .collect();
    flown.sort_by(|a, b| {
        b.deviation[0]
            .total_cmp(&a.deviation[0])
            .then(a.run.cmp(&b.run))
    });
    flown.iter().take(WORST_PLOTTED).map(|r| r.run).collect()
}

/// Flies the worst runs again with their plots and fault-free twins (`worst/run-N/`: its
/// summary, `flight.png/svg`, `fdd_<input>.png/svg`) and links them at the end of
/// `report.md`. A run flies as it did in the campaign (its record's state hash is the
/// summary's), so the plots are of the run the table counts.
fn plot_worst(campaign: &Campaign, dir: &Path, records: &[RunRecord]) -> anyhow::Result<()> {
    use std::fmt::Write as _;
    let worst = worst_runs(records);
    if worst.is_empty() {
        return Ok(());
    }
    let mut section = String::from(
        "\n## The worst runs' plots\n\nBy bank deviation from the fault-free twin, worst first: \
         each run's flight over its twin with the fault events, and its faulty inputs' Fig. 7 \
         plots.\n\n| run | bank deviation (deg) | plots |\n|---|---|---|\n",
    );
    for run in worst {
        let index = usize::try_from(run)?;
        let mut case = campaign.case(index);
        let (_, loaded) = run_scenario_text(campaign, &mut case)?;
        let name = format!("worst/run-{run}");
        let out = dir.join(&name);
        let options = RunOptions {
            out: Some(out.clone()),
            ..RunOptions::default()
        };
        let summary = crate::sim::run_scenario(&loaded, &options)?.summary;
        let mut links = vec![format!("[flight]({name}/flight.png)")];
        for fault in &summary.faults {
            let plot = format!("fdd_{}.png", fault.actuator);
            if out.join(&plot).exists() && !links.iter().any(|l| l.contains(&plot)) {
                links.push(format!("[{}]({name}/{plot})", fault.actuator));
            }
        }
        let _ = writeln!(
            section,
            "| {run} | {:.2} | {} |",
            summary.max_deviation.bank_deg,
            links.join(", ")
        );
    }
    let report = dir.join("report.md");
    let mut text = std::fs::read_to_string(&report)?;
    text.push_str(&section);
    ftc_scenario::output::write(&report, text)?;
    Ok(())
}

/// Writes `results.parquet`, `metrics.json`, `report.md` and the plots of a whole campaign.
fn finish(dir: &Path, records: &[RunRecord], fingerprint: &str) -> anyhow::Result<Metrics> {
    let mut sorted = records.to_vec();
    sorted.sort_by_key(|r| r.run);
    table::write(&dir.join("results.parquet"), &sorted, fingerprint)?;
    let metrics = metrics::compute(&sorted);
    write_atomically(
        &dir.join("metrics.json"),
        serde_json::to_string_pretty(&metrics)?.as_bytes(),
    )?;
    report::write(dir, &metrics, &sorted)?;
    Ok(metrics)
}

/// Merges shard files (or directories holding `shard-*.parquet`) into `out`: checks that they
/// come from one campaign, that no run is twice and none is missing.
pub fn merge(inputs: &[PathBuf], out: &Path) -> anyhow::Result<Metrics> {
    let mut files = Vec::new();
    for input in inputs {
        if input.is_dir() {
            let mut found: Vec<PathBuf> = std::fs::read_dir(input)
                .map_err(|e| InputError::new(format!("{}: {e}", input.display())))?
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| {
                    p.file_name()
                        .and_then(|n| n.to_str())
                        .is_some_and(|n| n.starts_with("shard-") && n.ends_with(".parquet"))
                })
                .collect();
            found.sort();
            files.extend(found);
        } else {
            files.push(input.clone());
        }
    }
    if files.is_empty() {
        return Err(InputError::new("merge: no shard files given or found").into());
    }
    let mut all = Vec::new();
    let mut campaign_print: Option<String> = None;
    for file in &files {
        let (records, print) = table::read(file)?;
        match &campaign_print {
            Some(p) if *p != print => {
                return Err(InputError::new(format!(
                    "{}: from another campaign than {}",
                    file.display(),
                    files[0].display()
                ))
                .into())
            }
            _ => campaign_print = Some(print),
        }
        all.extend(records);
    }
    let print = campaign_print.unwrap_or_default();
    let total: usize = print
        .rsplit(':')
        .next()
        .and_then(|n| n.parse().ok())
        .unwrap_or(0);
    all.sort_by_key(|r| r.run);
    if let Some(w) = all.windows(2).find(|w| w[0].run == w[1].run) {
        return Err(InputError::new(format!("merge: run {} appears twice", w[0].run)).into());
    }
    if all.len() != total {
        let present: std::collections::BTreeSet<u64> = all.iter().map(|r| r.run).collect();
        let missing: Vec<String> = (0..total as u64)
            .filter(|i| !present.contains(i))
            .take(10)
            .map(|i| i.to_string())
            .collect();
        return Err(InputError::new(format!(
            "merge: {} of {total} runs present; missing runs include {}",
            all.len(),
            missing.join(", ")
        ))
        .into());
    }
    std::fs::create_dir_all(out)
        .map_err(|e| anyhow::anyhow!("{}: cannot create: {e}", out.display()))?;
    finish(out, &all, &print)
}

/// Runs per second flying `runs` runs of `campaign` on `threads` workers (no files written).
pub fn bench(campaign: &Campaign, runs: usize, threads: usize) -> anyhow::Result<f64> {
    let runs = runs.min(campaign.file.runs);
    let start = std::time::Instant::now();
    let results: Vec<anyhow::Result<RunRecord>> = pool(threads)?.install(|| {
        (0..runs)
            .into_par_iter()
            .map(|i| fly(campaign, i, None))
            .collect()
    });
    for r in results {
        r?;
    }
    Ok(runs as f64 / start.elapsed().as_secs_f64())
}

/// The (input, kind) pairs a campaign draws.
pub fn fault_pairs(campaign: &Campaign) -> Vec<(fcc::inputs::Input, DrawnKind)> {
    let f = &campaign.file.fault;
    f.inputs
        .iter()
        .flat_map(|&i| f.kinds.iter().map(move |&k| (i, k)))
        .collect()
}
