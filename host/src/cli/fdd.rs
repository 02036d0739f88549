//! `ftc fdd`: offline tools of the fault monitoring chain.

use std::fs::File;
use std::io::{BufReader, BufWriter};
use std::path::PathBuf;

use clap::{Args, Subcommand};
use ftc_scenario::error::InputError;

use crate::replay::{replay, replay_candump, report, ReplayError};

/// `ftc fdd` subcommands.
#[derive(Debug, Subcommand)]
pub enum FddCommand {
    /// Replays recorded commands and actuator positions through an FDD configuration, from a
    /// CSV recording (`--input`) or a candump bus log (`--candump`).
    Replay(ReplayArgs),
    /// Writes the standard FDD configuration (all 24 inputs) as a TOML file to start from.
    Standard(StandardArgs),
}

/// Arguments of `ftc fdd replay`.
#[derive(Debug, Args)]
pub struct ReplayArgs {
    /// The FDD configuration (TOML).
    #[arg(long)]
    pub config: PathBuf,
    /// The recording (CSV: `t`, then `<name>.u` and `<name>.u_ac` per channel).
    #[arg(long, required_unless_present = "candump", conflicts_with = "candump")]
    pub input: Option<PathBuf>,
    /// A candump `-l` bus log (of `ftc run`, `ftc hil` or `fcc-hil` `--candump`): the commands
    /// and positions decoded from its frames, one cycle per rolling counter.
    #[arg(long)]
    pub candump: Option<PathBuf>,
    /// Where to write the residuals, evaluations and decisions (CSV).
    #[arg(long)]
    pub output: PathBuf,
}

/// Arguments of `ftc fdd standard`.
#[derive(Debug, Args)]
pub struct StandardArgs {
    /// FCC rate (Hz), 50 to 400.
    #[arg(long, default_value_t = 100.0)]
    pub rate_hz: f32,
}

/// Runs an `ftc fdd` subcommand.
pub fn run(command: FddCommand) -> anyhow::Result<()> {
    match command {
        FddCommand::Replay(args) => {
            let config = ftc_scenario::fdd_file::load(&args.config)?;
            let (path, from_bus) = match (&args.input, &args.candump) {
                (_, Some(candump)) => (candump, true),
                (Some(input), None) => (input, false),
                (None, None) => anyhow::bail!("--input or --candump is needed"),
            };
            let origin = path.display().to_string();
            let input = BufReader::new(
                File::open(path)
                    .map_err(|e| InputError::new(format!("{origin}: cannot open: {e}")))?,
            );
            let output =
                BufWriter::new(File::create(&args.output).map_err(|e| {
                    anyhow::anyhow!("{}: cannot create: {e}", args.output.display())
                })?);
            let replayed = if from_bus {
                replay_candump(&config, input, output, &origin)
            } else {
                replay(&config, input, output, &origin)
            };
            let outcome = replayed.map_err(|e| match e {
                ReplayError::Input(e) => anyhow::Error::new(e),
                other => anyhow::Error::new(other),
            })?;
            println!(
                "replayed {} samples of {} channels into {}",
                outcome.samples,
                config.channels.len(),
                args.output.display()
            );
            print!("{}", report(&outcome, outcome.t_start));
            Ok(())
        }
        FddCommand::Standard(args) => {
            let config = fcc::fdd::FddConfig::standard(1.0 / args.rate_hz);
            config
                .validate()
                .map_err(|e| InputError::new(format!("--rate-hz {}: {e}", args.rate_hz)))?;
            let file = ftc_scenario::fdd_file::FddFile::from_config(&config);
            print!("{}", toml::to_string(&file)?);
            Ok(())
        }
    }
}
