//! The `ftc` command line: one module per subcommand, each with its arguments and its `run`.

pub mod campaign;
pub mod fault;
pub mod fdd;
pub mod hil;
pub mod run;
pub mod trim;

use clap::{Parser, Subcommand};

/// Fault tolerant flight control: FCC core, simulator and HIL tools for a large transport
/// aircraft.
#[derive(Debug, Parser)]
#[command(name = "ftc", version, about, long_about = None)]
pub struct Cli {
    /// The subcommand.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Monte Carlo campaigns: `ftc campaign CAMPAIGN.toml --out DIR`, resumable, shardable;
    /// `merge` combines shards, `bench` measures runs per second.
    Campaign(campaign::CampaignArgs),
    /// Worst-case search over a campaign's uncertainty box for each fault: the largest
    /// detection delay and the largest deviation, each with its scenario file.
    Clear(campaign::ClearArgs),
    /// Runs the source document's Fig. 7 scenario: a stuck aileron, detected, isolated,
    /// identified, compensated and re-admitted.
    Demo(run::DemoArgs),
    /// Flies a scenario in closed loop: plant, sensors and FCC over the in-memory bus.
    Run(run::RunArgs),
    /// Injects or clears an actuator fault in a running `--viz` simulation, over the network.
    #[command(subcommand)]
    Fault(fault::FaultCommand),
    /// Fault detection and diagnosis tools.
    #[command(subcommand)]
    Fdd(fdd::FddCommand),
    /// The aircraft side of a hardware-in-the-loop session with `fcc-hil` over CAN or UDP.
    Hil(hil::HilArgs),
    /// Tunes each FDD channel's free parameters on a campaign's recorded flights (NSGA-II over
    /// delay, false alarm rate and minimum detectable fault) and writes the chosen FDD file.
    Tune(campaign::TuneArgs),
    /// Trims the simulated aircraft for steady level flight and prints the state and inputs.
    Trim(trim::TrimArgs),
}

/// Runs the parsed command line.
pub fn run(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        Command::Campaign(args) => campaign::run(args),
        Command::Clear(args) => campaign::clear(&args),
        Command::Demo(args) => run::demo(&args),
        Command::Run(args) => run::run(&args),
        Command::Fault(command) => fault::run(command),
        Command::Fdd(command) => fdd::run(command),
        Command::Hil(args) => hil::run(&args),
        Command::Trim(args) => trim::run(&args),
        Command::Tune(args) => campaign::tune(&args),
    }
}
