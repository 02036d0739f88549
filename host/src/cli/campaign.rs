//! `ftc campaign`: Monte Carlo campaigns (run, resume, shard, merge, bench); `ftc tune`; `ftc clear`.

use std::path::PathBuf;

use clap::{Args, Subcommand};

use crate::campaign::{self, draw::Campaign, Plan, Shard};

/// `ftc campaign CAMPAIGN.toml --out DIR`, or one of its subcommands.
#[derive(Debug, Args)]
#[command(args_conflicts_with_subcommands = true)]
pub struct CampaignArgs {
    /// A subcommand; without one, flies the campaign.
    #[command(subcommand)]
    pub command: Option<CampaignCommand>,
    /// Flying a campaign.
    #[command(flatten)]
    pub run: CampaignRunArgs,
}

/// Flying a campaign.
#[derive(Debug, Args)]
pub struct CampaignRunArgs {
    /// The campaign file.
    pub campaign: Option<PathBuf>,
    /// The campaign directory (finished runs in it are kept: a second call resumes).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Worker threads (default: one per core).
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
    /// Fly only shard I of N (`I/N`; `N` alone takes I from SLURM_ARRAY_TASK_ID or
    /// JOB_COMPLETION_INDEX).
    #[arg(long)]
    pub shard: Option<String>,
    /// Fly at most this many unfinished runs, then stop (run again to resume).
    #[arg(long)]
    pub max_runs: Option<usize>,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

/// The campaign subcommands.
#[derive(Debug, Subcommand)]
pub enum CampaignCommand {
    /// Merges shard results (files, or directories holding shard-*.parquet) into one report.
    Merge {
        /// Shard files or directories.
        #[arg(required = true)]
        inputs: Vec<PathBuf>,
        /// Where the merged results, metrics and report go.
        #[arg(long)]
        out: PathBuf,
    },
    /// Measures runs per second on 1, 2, ... threads (nothing is written).
    Bench {
        /// The campaign file.
        campaign: PathBuf,
        /// Runs flown per measurement.
        #[arg(long, default_value_t = 200)]
        runs: usize,
        /// Thread counts to measure, comma separated.
        #[arg(long, default_value = "1,2", value_delimiter = ',')]
        threads: Vec<usize>,
    },
}

fn print_metrics(metrics: &campaign::metrics::Metrics) {
    println!(
        "{} runs ({} failed), {} with a fault: false alarms {} ({:.2}/h over {:.3} h), missed \
         {:.1} %, detection delay median {} s, isolation correct {:.1} %, loss of control {}",
        metrics.runs,
        metrics.failed_runs,
        metrics.fault_runs,
        metrics.false_alarms,
        metrics.false_alarm_rate_per_h,
        metrics.exposure_h,
        100.0 * metrics.missed_detection_rate,
        metrics
            .detection_delay_s
            .p50
            .map_or("-".into(), |v| format!("{v:.3}")),
        100.0 * metrics.isolation_correct_rate,
        metrics.control.loss_of_control
    );
}

/// Runs `ftc campaign`.
pub fn run(args: CampaignArgs) -> anyhow::Result<()> {
    match args.command {
        Some(CampaignCommand::Merge { inputs, out }) => {
            let metrics = campaign::merge(&inputs, &out)?;
            print_metrics(&metrics);
            println!("merged into {}", out.display());
            Ok(())
        }
        Some(CampaignCommand::Bench {
            campaign: path,
            runs,
            threads,
        }) => {
            let campaign = Campaign::load(&path)?;
            let mut base = None;
            println!("threads  runs/s  speed-up");
            for t in threads {
                let rate = campaign::bench(&campaign, runs, t)?;
                let first = *base.get_or_insert(rate);
                println!("{t:>7}  {rate:>6.1}  {:>7.2}", rate / first);
            }
            Ok(())
        }
        None => fly(&args.run),
    }
}

fn fly(args: &CampaignRunArgs) -> anyhow::Result<()> {
    let missing =
        |what: &str| ftc_scenario::error::InputError::new(format!("ftc campaign: {what}"));
    let path = args
        .campaign
        .as_ref()
        .ok_or_else(|| missing("give the campaign file"))?;
    let out = args
        .out
        .as_ref()
        .ok_or_else(|| missing("give the campaign directory with --out DIR"))?;
    let campaign = Campaign::load(path)?;
    let shard = match &args.shard {
        Some(text) => Shard::parse(text, |k| std::env::var(k).ok())?,
        None => Shard::WHOLE,
    };
    let plan = Plan {
        threads: args.threads,
        shard,
        max_runs: args.max_runs,
        progress: !args.quiet,
    };
    if !campaign.file.compare.is_empty() {
        return compare(&campaign, out, &plan);
    }
    let outcome = campaign::run(&campaign, out, &plan)?;
    let finished = outcome.kept + outcome.flown;
    println!(
        "shard {}/{}: {} runs, {} kept, {} flown in {:.1} s ({:.1} runs/s)",
        shard.index,
        shard.count,
        outcome.shard_runs,
        outcome.kept,
        outcome.flown,
        outcome.wall_s,
        outcome.flown as f64 / outcome.wall_s.max(1e-9)
    );
    match (&outcome.metrics, &outcome.records) {
        (Some(metrics), _) => {
            print_metrics(metrics);
            println!("report: {}", out.join("report.md").display());
            every_run_failed(metrics.failed_runs, metrics.runs)?;
        }
        (None, Some(records)) => {
            println!(
                "shard complete: {}; merge the shards with `ftc campaign merge`",
                out.join(shard.file_name()).display()
            );
            let failed = records.iter().filter(|r| !r.error.is_empty()).count();
            every_run_failed(failed, records.len())?;
        }
        (None, None) => println!(
            "{finished} of {} runs finished; run the same command again to resume",
            outcome.shard_runs
        ),
    }
    Ok(())
}

/// A campaign that compares architectures: each flown into its directory, then compared.
fn compare(campaign: &Campaign, out: &std::path::Path, plan: &Plan) -> anyhow::Result<()> {
    let flown = campaign::compare::fly(campaign, out, plan)?;
    let mut complete = true;
    for f in &flown {
        print!("{}: ", f.architecture.label());
        match &f.outcome.metrics {
            Some(metrics) => print_metrics(metrics),
            None => {
                complete = false;
                println!("unfinished in {}", f.dir.display());
            }
        }
    }
    if complete {
        println!("comparison: {}", out.join("comparison.md").display());
    } else {
        println!("run the same command again to resume");
    }
    Ok(())
}

/// A campaign none of whose runs flew measured nothing: it ends with an error (exit code 1),
/// its results written, so that a script or a job array sees it failed.
fn every_run_failed(failed: usize, runs: usize) -> anyhow::Result<()> {
    if runs > 0 && failed == runs {
        anyhow::bail!("every one of the {runs} runs failed (their errors are in the results)");
    }
    Ok(())
}

/// `ftc tune CAMPAIGN.toml --out DIR`.
#[derive(Debug, Args)]
pub struct TuneArgs {
    /// The campaign whose flights are recorded (its FDD file, or the standard bank, is the
    /// starting point; the channels of its fault inputs are tuned).
    pub campaign: PathBuf,
    /// Where the tuned FDD file, its image, the fronts and the plot go.
    #[arg(long)]
    pub out: PathBuf,
    /// Record only the first N runs of the campaign.
    #[arg(long)]
    pub runs: Option<usize>,
    /// NSGA-II population (even).
    #[arg(long, default_value_t = 24)]
    pub population: usize,
    /// NSGA-II generations.
    #[arg(long, default_value_t = 15)]
    pub generations: usize,
    /// Seed of the search.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Worker threads (default: one per core).
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
}

/// Runs `ftc tune`.
pub fn tune(args: &TuneArgs) -> anyhow::Result<()> {
    let campaign = Campaign::load(&args.campaign)?;
    let search = campaign::tune::Search {
        population: args.population,
        generations: args.generations,
        seed: args.seed,
    };
    let outcome = campaign::tune::tune(&campaign, &args.out, args.runs, args.threads, &search)?;
    println!(
        "{} flights recorded in {:.1} s; {} channels tuned in {:.1} s",
        outcome.flights,
        outcome.record_s,
        outcome.fronts.len(),
        outcome.search_s
    );
    println!(
        "{:<22} {:>6} {:>22} {:>22}",
        "channel", "front", "base delay/FA/MDF", "chosen delay/FA/MDF"
    );
    for f in &outcome.fronts {
        let show = |o: &campaign::tune::Objectives| {
            format!(
                "{:.3}/{:.1}/{:.3}",
                o.delay_s, o.false_alarms_per_h, o.min_detectable
            )
        };
        println!(
            "{:<22} {:>6} {:>22} {:>22}",
            f.base.input.name(),
            f.front.len(),
            show(&f.base_objectives),
            f.front.get(f.chosen).map_or("-".into(), |p| show(&p.1))
        );
    }
    println!(
        "tuned FDD file: {} (image: {})",
        args.out.join("fdd-tuned.toml").display(),
        args.out.join("fdd-tuned.img").display()
    );
    Ok(())
}

/// `ftc clear CAMPAIGN.toml --out DIR`.
#[derive(Debug, Args)]
pub struct ClearArgs {
    /// The campaign: its box (flight and uncertainty ranges) and its cases
    /// (`[[clearance.case]]`, or each input and fault kind at the top of its size range).
    pub campaign: PathBuf,
    /// Where the clearance report and the worst cases' scenario files go.
    #[arg(long)]
    pub out: PathBuf,
    /// Closed-loop runs per case and criterion.
    #[arg(long, default_value_t = 40)]
    pub budget: usize,
    /// Worker threads (default: one per core).
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
}

/// Runs `ftc clear`.
pub fn clear(args: &ClearArgs) -> anyhow::Result<()> {
    let campaign = Campaign::load(&args.campaign)?;
    let results = campaign::clear::clear(&campaign, &args.out, args.budget, args.threads)?;
    for r in &results {
        println!(
            "{} {} {}: worst delay {} ({}), worst deviation {:.2} deg ({})",
            r.case.input.name(),
            r.case.kind.name(),
            r.case.size,
            r.worst_delay
                .delay_s
                .map_or("missed".into(), |d| format!("{d:.3} s")),
            args.out.join(&r.worst_delay.scenario).display(),
            r.worst_deviation.deviation_deg[0] + r.worst_deviation.deviation_deg[1],
            args.out.join(&r.worst_deviation.scenario).display()
        );
    }
    println!("report: {}", args.out.join("clearance.md").display());
    Ok(())
}
