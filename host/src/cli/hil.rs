//! `ftc hil SCENARIO --can IFACE | --udp LOCAL PEER --mode lockstep|realtime`: the aircraft
//! side of a hardware-in-the-loop session with `fcc-hil` on the other end of the bus.
//!
//! Writes `summary.json` in `--out` (the scenario, the final state's hash, the fault states
//! the FCC reported on the bus, and the timing report) and prints the timing figures. Exit
//! codes: 0 within budget, 1 failure (no FCC on the bus, I/O), 2 bad input, 3 the session
//! exceeded its timing budget (`--budget FILE` with a `[timing]` table, or `--budget-*`
//! flags, which take precedence), 130 or 143 stopped by SIGINT or SIGTERM: the session ends
//! at its cycle, the frame log is closed whole and `summary.json` is written for the cycles
//! run, marked `interrupted` (a second signal ends the process at once).
//!
//! `--viz` (with `--viz-bind`, `--viz-token`, `--viz-origin`, `--fgfs`) serves the web page of
//! `ftc run --viz` for the session: the plant, and the FCC as its status and monitor frames
//! show it; faults from the panel act on this side's plant, the pilot's inputs reach the FCC in
//! the cockpit frames.

use std::path::PathBuf;

use clap::Args;
use ftc_scenario::error::InputError;
use ftc_scenario::scenario::{self, session_scenario};

use fcc_hil::cli::{budget_of, ns, with_bus, BudgetArgs, BusArgs, ModeArg, EXIT_BUDGET_EXCEEDED};
use fcc_hil::FccReport;
use hil_bridge::runtime::interrupt::{Interrupt, Interruption};
use hil_bridge::runtime::session::SessionError;
use hil_bridge::wire::sealed::Sender;

use crate::hil::host_side::{HilSummary, HostSession, HostSessionConfig};

/// Arguments of `ftc hil`.
#[derive(Debug, Args)]
pub struct HilArgs {
    /// The scenario file.
    pub scenario: PathBuf,
    /// The bus.
    #[command(flatten)]
    pub bus: BusArgs,
    /// Lockstep (bit-identical to the in-process run) or real time.
    #[arg(long, value_enum, default_value_t = ModeArg::Lockstep)]
    pub mode: ModeArg,
    /// FCC rate (Hz); default: the scenario's. fcc-hil must be given the same.
    #[arg(long)]
    pub rate_hz: Option<u32>,
    /// Simulated duration (s); default: the scenario's. fcc-hil must be given the same.
    #[arg(long)]
    pub duration_s: Option<f64>,
    /// Directory for summary.json.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Also write every bus frame of the session, both directions, in candump `-l` format
    /// (lockstep: at the cycle's simulated time, as `ftc run --candump`; real time: at the
    /// monotonic send or receive time).
    #[arg(long, value_name = "FILE")]
    pub candump: Option<PathBuf>,
    /// Seconds to wait for the FCC's first frame.
    #[arg(long, default_value_t = 30.0)]
    pub start_timeout_s: f64,
    /// Lockstep: milliseconds to wait for a cycle's commands before counting it missed.
    #[arg(long, default_value_t = 1000.0)]
    pub command_timeout_ms: f64,
    /// Real time: commands count for their cycle if they arrive within this fraction of the
    /// period after its release; the rest of the period is the plant's.
    #[arg(long, default_value_t = 0.75)]
    pub command_window: f64,
    /// fcc-hil's report of the same session (`fcc-hil --report`), read once it appears (for
    /// up to `--fcc-report-wait-s`): it completes the summary with `ftc run`'s state hash and
    /// the FCC's fault times.
    #[arg(long)]
    pub fcc_report: Option<PathBuf>,
    /// Seconds to wait for `--fcc-report` to appear after the session.
    #[arg(long, default_value_t = 10.0)]
    pub fcc_report_wait_s: f64,
    /// A TOML file whose `[timing]` table sets the budget.
    #[arg(long)]
    pub budget: Option<PathBuf>,
    /// Budget limits (override the file's).
    #[command(flatten)]
    pub limits: BudgetArgs,
    /// The web page (`--viz`); `--realtime` is `ftc run`'s: here the pace is `--mode`'s.
    #[command(flatten)]
    pub live: Box<crate::cli::run::LiveArgs>,
}

/// Reads fcc-hil's report, waiting up to `wait_s` for it to appear (it is written by rename,
/// so a file that exists is whole).
pub fn read_fcc_report(path: &std::path::Path, wait_s: f64) -> anyhow::Result<FccReport> {
    let until = std::time::Instant::now() + std::time::Duration::from_secs_f64(wait_s.max(0.0));
    loop {
        match std::fs::read_to_string(path) {
            Ok(text) => {
                return serde_json::from_str(&text)
                    .map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))
            }
            Err(_) if std::time::Instant::now() < until => {
                std::thread::sleep(std::time::Duration::from_millis(50))
            }
            Err(e) => anyhow::bail!("{}: fcc-hil's report did not appear: {e}", path.display()),
        }
    }
}

/// A session a signal stopped in its handshake, as the interruption it is (no cycle run);
/// any other error as it is.
fn interrupted_before_start(error: anyhow::Error, interrupt: &Interrupt) -> anyhow::Error {
    match (error.downcast_ref::<SessionError>(), interrupt.received()) {
        (Some(SessionError::Interrupted), Some(signal)) => Interruption {
            signal,
            cycles: 0,
            t_s: 0.0,
        }
        .into(),
        _ => error,
    }
}

/// Runs the session.
pub fn run(args: &HilArgs) -> anyhow::Result<()> {
    let loaded = scenario::load(&args.scenario)?;
    let loaded = session_scenario(&loaded, args.rate_hz, args.duration_s, None)?;
    if args.live.realtime {
        return Err(InputError::new(
            "--realtime is ftc run's: a HIL session is paced by --mode realtime",
        )
        .into());
    }
    if let Some(dir) = &args.out {
        ftc_scenario::output::prepare_dir(dir, "--out")?;
    }
    if let Some(path) = &args.candump {
        ftc_scenario::output::prepare_file(path, "--candump")?;
    }
    let viz = args.live.viz_config()?;
    let interrupt = Interrupt::install()
        .map_err(|e| anyhow::anyhow!("cannot install the SIGINT and SIGTERM handlers: {e}"))?;
    let config = HostSessionConfig {
        mode: args.mode.into(),
        start_timeout_ns: ns(args.start_timeout_s),
        command_timeout_ns: ns(args.command_timeout_ms / 1e3),
        command_window_ns: ns(
            args.command_window.clamp(0.0, 1.0) / f64::from(loaded.scenario.fcc_rate_hz)
        ),
        budget: budget_of(args.budget.as_ref(), &args.limits)?,
        viz,
        interrupt: Some(interrupt.clone()),
    };
    let mut summary: HilSummary = with_bus(
        &args.bus,
        Sender::Aircraft,
        HostSession {
            loaded: &loaded,
            config,
            bus: args.bus.describe(),
            candump: args
                .candump
                .as_deref()
                .map(|path| args.bus.log_target(path)),
        },
    )
    .map_err(|e| interrupted_before_start(e, &interrupt))?;
    // An interrupted session's FCC may have run other cycles than this side: no common state
    // to hash, so its report is not waited for.
    if let (Some(path), None) = (&args.fcc_report, summary.interrupted) {
        summary.complete_with(&read_fcc_report(path, args.fcc_report_wait_s)?);
    }
    if let Some(dir) = &args.out {
        let path = dir.join("summary.json");
        std::fs::write(&path, serde_json::to_string_pretty(&summary)? + "\n")
            .map_err(|e| anyhow::anyhow!("{}: cannot write: {e}", path.display()))?;
    }
    match &summary.state_hash {
        Some(hash) => println!("state_hash {hash}"),
        None => println!("plant_state_hash {}", summary.plant_state_hash),
    }
    print!("{}", summary.timing);
    if let Some(interruption) = summary.interrupted {
        return Err(interruption.into());
    }
    if summary
        .timing
        .budget
        .as_ref()
        .is_some_and(|v| !v.exceeded.is_empty())
    {
        std::process::exit(i32::from(EXIT_BUDGET_EXCEEDED));
    }
    Ok(())
}
