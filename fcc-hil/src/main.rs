//! `fcc-hil`: the FCC core as a Linux target runtime on a CAN or UDP bus, the other end of
//! `ftc hil`.
//!
//! ```text
//! fcc-hil --scenario S.toml --can vcan0 --mode lockstep [--rate-hz N] [--fdd F.toml] [--report R.json]
//!         [--allocation redistributed|wls] [--inner-loop ndi|indi|direct]
//! fcc-hil --scenario S.toml --udp 127.0.0.1:47002 127.0.0.1:47001 --mode realtime
//! ```
//!
//! The scenario gives the rate, the FDD bank, the architecture (`[fcc]`), the duration and the
//! faults the report assesses; the aircraft, with its cockpit (the pilot's inputs and the modes), is on the bus. At the end
//! it prints its timing and writes its report (JSON) to `--report`. Exit codes: 0, 1 failure
//! (no aircraft on the bus, I/O), 2 bad input, 3 timing budget exceeded, 130 or 143 stopped by
//! SIGINT or SIGTERM: the session ends at its cycle, the frame log is closed whole and the
//! report is written for the cycles run, marked `interrupted` (a second signal ends the process
//! at once).

use std::path::PathBuf;
use std::process::ExitCode;

use clap::Parser;
use fcc_hil::cli::{
    budget_of, ns, with_bus, write_atomically, BudgetArgs, BusArgs, ModeArg, EXIT_BUDGET_EXCEEDED,
};
use fcc_hil::{FccSession, FccSessionConfig};
use ftc_scenario::error::{InputError, EXIT_BAD_INPUT};
use ftc_scenario::scenario::{self, session_scenario};
use hil_bridge::runtime::clock::lock_memory_for_realtime;
use hil_bridge::runtime::interrupt::{Interrupt, Interruption};
use hil_bridge::runtime::session::SessionError;
use hil_bridge::runtime::Mode;
use hil_bridge::wire::sealed::Sender;

/// The FCC on the bus.
#[derive(Debug, Parser)]
#[command(name = "fcc-hil", version, about, long_about = None)]
struct Args {
    /// The scenario file (the rate, the FDD bank, the duration, the faults to assess).
    #[arg(long)]
    scenario: PathBuf,
    /// The bus.
    #[command(flatten)]
    bus: BusArgs,
    /// Lockstep or real time.
    #[arg(long, value_enum, default_value_t = ModeArg::Lockstep)]
    mode: ModeArg,
    /// FCC rate (Hz); default: the scenario's.
    #[arg(long)]
    rate_hz: Option<u32>,
    /// Simulated duration (s); default: the scenario's.
    #[arg(long)]
    duration_s: Option<f64>,
    /// An FDD configuration file (default: the scenario's, or the standard bank).
    #[arg(long)]
    fdd: Option<PathBuf>,
    /// The control allocation, `redistributed` or `wls` (default: the scenario's `[fcc]`).
    #[arg(long, value_parser = ftc_scenario::architecture::parse_allocation)]
    allocation: Option<fcc::control::distribution::Allocator>,
    /// The inner loop, `ndi`, `indi` or `direct` (default: the scenario's `[fcc]`).
    #[arg(long, value_parser = ftc_scenario::architecture::parse_inner_loop)]
    inner_loop: Option<fcc::InnerLoop>,
    /// Where to write the report (JSON).
    #[arg(long)]
    report: Option<PathBuf>,
    /// Also write every bus frame of the session, both directions, in candump `-l` format
    /// (lockstep: at the cycle's simulated time; real time: at the monotonic send or receive
    /// time).
    #[arg(long, value_name = "FILE")]
    candump: Option<PathBuf>,
    /// Seconds to wait for the aircraft's first frame.
    #[arg(long, default_value_t = 30.0)]
    start_timeout_s: f64,
    /// Lockstep: milliseconds to wait for a complete measurement cycle before running on
    /// what arrived.
    #[arg(long, default_value_t = 1000.0)]
    cycle_timeout_ms: f64,
    /// Real time: release j is this many microseconds after the first frame's arrival plus
    /// j periods (default: a quarter period).
    #[arg(long)]
    phase_us: Option<f64>,
    /// End the session when nothing has arrived for this many seconds.
    #[arg(long, default_value_t = 3.0)]
    idle_timeout_s: f64,
    /// A TOML file whose `[timing]` table sets the budget.
    #[arg(long)]
    budget: Option<PathBuf>,
    /// Budget limits (override the file's).
    #[command(flatten)]
    limits: BudgetArgs,
}

/// How a session ended, for the exit code.
enum Ended {
    /// Within its budget (or none).
    WithinBudget,
    /// Its budget exceeded.
    OverBudget,
    /// Stopped by a signal.
    Interrupted(Interruption),
}

fn run(args: &Args) -> anyhow::Result<Ended> {
    let mode = Mode::from(args.mode);
    if mode == Mode::Realtime {
        lock_memory_for_realtime("fcc-hil");
    }
    let loaded = scenario::load(&args.scenario)?;
    let mut loaded = session_scenario(&loaded, args.rate_hz, args.duration_s, args.fdd.as_ref())?;
    let architecture = &mut loaded.scenario.fcc;
    architecture.allocation = args.allocation.unwrap_or(architecture.allocation);
    architecture.inner_loop = args.inner_loop.unwrap_or(architecture.inner_loop);
    if let Some(path) = &args.report {
        ftc_scenario::output::prepare_file(path, "--report")?;
    }
    if let Some(path) = &args.candump {
        ftc_scenario::output::prepare_file(path, "--candump")?;
    }
    let period_s = loaded.scenario.fcc_period_s();
    let interrupt = Interrupt::install()
        .map_err(|e| anyhow::anyhow!("cannot install the SIGINT and SIGTERM handlers: {e}"))?;
    let config = FccSessionConfig {
        mode,
        start_timeout_ns: ns(args.start_timeout_s),
        cycle_timeout_ns: ns(args.cycle_timeout_ms / 1e3),
        phase_ns: ns(args.phase_us.map_or(period_s / 4.0, |us| us / 1e6)),
        idle_timeout_ns: ns(args.idle_timeout_s),
        budget: budget_of(args.budget.as_ref(), &args.limits)?,
        interrupt: Some(interrupt.clone()),
    };
    let report = with_bus(
        &args.bus,
        Sender::Fcc,
        FccSession {
            loaded: &loaded,
            config,
            bus: args.bus.describe(),
            candump: args
                .candump
                .as_deref()
                .map(|path| args.bus.log_target(path)),
        },
    );
    let report = match (report, interrupt.received()) {
        (Err(e), Some(signal))
            if matches!(
                e.downcast_ref::<SessionError>(),
                Some(SessionError::Interrupted)
            ) =>
        {
            return Ok(Ended::Interrupted(Interruption {
                signal,
                cycles: 0,
                t_s: 0.0,
            }));
        }
        (report, _) => report?,
    };
    if let Some(path) = &args.report {
        write_atomically(path, &(serde_json::to_string_pretty(&report)? + "\n"))
            .map_err(|e| anyhow::anyhow!("--report {}: cannot write: {e}", path.display()))?;
    }
    println!("outputs_digest {}", report.outputs_digest);
    print!("{}", report.timing);
    if report.ended_early {
        eprintln!("fcc-hil: the aircraft went silent; the session ended early");
    }
    if let Some(interruption) = report.interrupted {
        return Ok(Ended::Interrupted(interruption));
    }
    let within = report
        .timing
        .budget
        .as_ref()
        .is_none_or(|v| v.exceeded.is_empty());
    Ok(if within {
        Ended::WithinBudget
    } else {
        Ended::OverBudget
    })
}

fn main() -> ExitCode {
    let args = Args::parse();
    match run(&args) {
        Ok(Ended::WithinBudget) => ExitCode::SUCCESS,
        Ok(Ended::OverBudget) => ExitCode::from(EXIT_BUDGET_EXCEEDED),
        Ok(Ended::Interrupted(interruption)) => {
            eprintln!("fcc-hil: {interruption}");
            ExitCode::from(interruption.signal.exit_code())
        }
        Err(error) => {
            eprintln!("fcc-hil: error: {error:#}");
            if error.downcast_ref::<InputError>().is_some() {
                ExitCode::from(EXIT_BAD_INPUT)
            } else {
                ExitCode::FAILURE
            }
        }
    }
}
