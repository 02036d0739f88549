//! `ftc run SCENARIO` and `ftc demo`: the closed loop in one process.
//!
//! SIGINT or SIGTERM stops the flight at the end of its cycle; the log is closed whole, the
//! summary (marked `interrupted`), the plots and the frame log are written for the cycles
//! flown, and the command exits with the signal's code (130, 143). A second signal ends the
//! process at once.

use std::io::IsTerminal;
use std::path::PathBuf;

use clap::Args;
use fcc::inputs::{Input, InputKind};
use ftc_scenario::error::InputError;
use ftc_scenario::scenario::{self, LoadedScenario};

use hil_bridge::runtime::interrupt::Interrupt;

use crate::assessment::Summary;
use crate::sim::{run_scenario, LogFormat, RunOptions};

/// The demo scenario: the source document's Fig. 7 stuck aileron.
pub const DEMO_SCENARIO: &str = include_str!("../../../scenarios/fig7-stuck-aileron.toml");

/// Arguments of `ftc run`.
#[derive(Debug, Args)]
pub struct RunArgs {
    /// The scenario file (TOML).
    pub scenario: PathBuf,
    /// Where to write the log, summary.json and the plots.
    #[arg(long, default_value = "out/run")]
    pub out: PathBuf,
    /// The time-series log's format (parquet for long runs).
    #[arg(long, value_enum, default_value = "csv")]
    pub log: LogFormat,
    /// Also write every bus frame of the run, both directions, in candump `-l` format
    /// (interface `ftc0`, simulated time), for canplayer, SavvyCAN or cantools.
    #[arg(long, value_name = "FILE")]
    pub candump: Option<PathBuf>,
    /// The live view and controls.
    #[command(flatten)]
    pub live: LiveArgs,
}

/// Flags of a live run: visualisation, fault control panel, FlightGear, pacing.
#[derive(Debug, Args, Clone)]
pub struct LiveArgs {
    /// Serve the 3-D view, cockpit displays and fault control panel while the run goes.
    #[arg(long)]
    pub viz: bool,
    /// Address the visualisation listens on (off loopback it needs --viz-token).
    #[arg(long, default_value = "127.0.0.1:8080")]
    pub viz_bind: std::net::SocketAddr,
    /// Token clients must present (required for a non-loopback --viz-bind). Visible to
    /// every user in `ps`: prefer --viz-token-file or the environment variable FTC_VIZ_TOKEN.
    #[arg(long, conflicts_with = "viz_token_file")]
    pub viz_token: Option<String>,
    /// A file whose first line is the token.
    #[arg(long, value_name = "PATH")]
    pub viz_token_file: Option<PathBuf>,
    /// Origins allowed besides the server's own (for a panel served elsewhere).
    #[arg(long)]
    pub viz_origin: Vec<String>,
    /// Stream FlightGear's native FDM (version 24) over UDP to HOST:PORT.
    #[arg(long, value_name = "HOST:PORT")]
    pub fgfs: Option<std::net::SocketAddr>,
    /// Pace the run to the wall clock (with --viz: pause and resume from the panel).
    #[arg(long)]
    pub realtime: bool,
}

/// The environment variable a token can be given in, out of sight of `ps`.
pub const VIZ_TOKEN_VARIABLE: &str = "FTC_VIZ_TOKEN";

impl LiveArgs {
    /// The visualisation configuration, if a live view was asked for, with its token from
    /// `--viz-token`, `--viz-token-file` or [`VIZ_TOKEN_VARIABLE`] (in that order); off
    /// loopback, a token is required.
    pub fn viz_config(&self) -> Result<Option<crate::viz::VizConfig>, InputError> {
        if !(self.viz || self.fgfs.is_some()) {
            return Ok(None);
        }
        let token = self.viz_token(|name| std::env::var(name).ok())?;
        if !self.viz_bind.ip().is_loopback() && token.is_none() {
            return Err(InputError::new(format!(
                "--viz-bind {} is not a loopback address: give --viz-token-file, \
                 {VIZ_TOKEN_VARIABLE} or --viz-token",
                self.viz_bind
            )));
        }
        Ok(Some(crate::viz::VizConfig {
            bind: self.viz_bind,
            token,
            allowed_origins: self.viz_origin.clone(),
            fgfs: self.fgfs,
        }))
    }

    /// The token, if one is given (`env` reads an environment variable); empty is none.
    fn viz_token(
        &self,
        env: impl Fn(&str) -> Option<String>,
    ) -> Result<Option<String>, InputError> {
        let token = match (&self.viz_token, &self.viz_token_file) {
            (Some(token), _) => Some(token.clone()),
            (None, Some(path)) => {
                let text = std::fs::read_to_string(path).map_err(|e| {
                    InputError::new(format!("--viz-token-file {}: {e}", path.display()))
                })?;
                Some(text.lines().next().unwrap_or("").trim().to_string())
            }
            (None, None) => env(VIZ_TOKEN_VARIABLE),
        };
        Ok(token.filter(|t| !t.is_empty()))
    }
}

/// Arguments of `ftc demo`.
#[derive(Debug, Args)]
pub struct DemoArgs {
    /// Where to write log.csv, summary.json and the plots.
    #[arg(long, default_value = "out/demo")]
    pub out: PathBuf,
}

fn fly(
    loaded: &LoadedScenario,
    out: PathBuf,
    log_format: LogFormat,
    candump: Option<PathBuf>,
    live: Option<&LiveArgs>,
) -> anyhow::Result<Summary> {
    let interrupt = Interrupt::install()
        .map_err(|e| anyhow::anyhow!("cannot install the SIGINT and SIGTERM handlers: {e}"))?;
    let started = std::time::Instant::now();
    let realtime = live.is_some_and(|l| l.realtime);
    let viz = match live {
        Some(live) => live.viz_config()?,
        None => None,
    };
    let outcome = run_scenario(
        loaded,
        &RunOptions {
            out: Some(out.clone()),
            progress: std::io::stderr().is_terminal() && !realtime,
            skip_reference: false,
            viz,
            realtime,
            log_format,
            candump,
            interrupt: Some(interrupt),
        },
    )?;
    let wall = started.elapsed().as_secs_f64();
    let simulated_s = outcome.cycles as f64 * loaded.scenario.fcc_period_s();
    println!(
        "{}: {:.0} s simulated in {:.2} s ({:.0}x real time, reference flight included), {} bus frames; wrote {}",
        loaded.scenario.name,
        simulated_s,
        wall,
        simulated_s / wall,
        outcome.frames,
        out.display()
    );
    Ok(outcome.summary)
}

fn time(t: Option<f64>) -> String {
    t.map(|t| format!("{t:.2} s")).unwrap_or_else(|| "-".into())
}

/// The table `ftc demo` and `ftc run` print.
pub fn table(summary: &Summary) -> String {
    let mut text = String::new();
    for fault in &summary.faults {
        // A throttle's values are fractions: the N1 a lever holds, the thrust an engine keeps.
        let throttle = Input::from_name(&fault.actuator)
            .is_some_and(|input| input.kind() == InputKind::Throttle);
        let identified = fault
            .identified
            .as_ref()
            .map(|i| match i.fault_type.as_str() {
                "stuck" if throttle => format!("stuck at N1 {:.3}", i.value),
                "stuck" => format!("stuck at {:.3} deg", i.value.to_degrees()),
                "engine_failure" => format!("engine failure, thrust fraction {:.3} left", i.value),
                "runaway" => format!("runaway at {:.3} deg/s", i.value.to_degrees()),
                "oscillatory" => format!(
                    "oscillatory {:.3} deg at {:.2} Hz",
                    i.value.to_degrees(),
                    i.frequency_hz.unwrap_or(0.0)
                ),
                other => format!("{other} {:.3}", i.value),
            })
            .unwrap_or_else(|| "-".into());
        let device = match &fault.sensor {
            Some(sensor) => format!("sensor {sensor}"),
            None => fault.actuator.clone(),
        };
        text.push_str(&format!(
            "{} {}\n  t_f,act  {}\n  t_f,det  {}\n  t_isol   {}\n  t_f,id   {}  ({identified})\n  t_f,dea  {}\n  t_clear  {}\n  t_norm   {}\n",
            device,
            fault.fault_type,
            time(Some(fault.t_on)),
            time(fault.t_detect),
            time(fault.t_isolate),
            time(fault.t_identify),
            time(fault.t_off),
            time(fault.t_cleared),
            time(fault.t_reintegrated),
        ));
    }
    let d = &summary.max_deviation;
    text.push_str(&format!(
        "largest deviations from the fault-free flight: bank {:.2} deg, pitch {:.2} deg, heading {:.2} deg, altitude {:.1} m, airspeed {:.2} m/s\n",
        d.bank_deg, d.pitch_deg, d.heading_deg, d.altitude_m, d.airspeed_mps
    ));
    text.push_str(&format!(
        "false alarms: {}; loss of control: {}; state hash {}\n",
        summary.false_alarms.len(),
        if summary.loss_of_control { "YES" } else { "no" },
        summary.state_hash
    ));
    text
}

/// Runs `ftc run`.
pub fn run(args: &RunArgs) -> anyhow::Result<()> {
    let loaded = scenario::load(&args.scenario)?;
    let summary = fly(
        &loaded,
        args.out.clone(),
        args.log,
        args.candump.clone(),
        Some(&args.live),
    )?;
    print!("{}", table(&summary));
    interrupted(&summary)
}

/// The run's end: an error carrying the signal (whose exit code `main` returns) if one
/// stopped it, once everything is written.
fn interrupted(summary: &Summary) -> anyhow::Result<()> {
    match summary.interrupted {
        Some(interruption) => Err(interruption.into()),
        None => Ok(()),
    }
}

/// Runs `ftc demo`.
pub fn demo(args: &DemoArgs) -> anyhow::Result<()> {
    let loaded = scenario::from_text(DEMO_SCENARIO, "fig7-stuck-aileron (built in)")?;
    let summary = fly(&loaded, args.out.clone(), LogFormat::Csv, None, None)?;
    print!("{}", table(&summary));
    println!(
        "plot: {}",
        args.out.join("fdd_aileron_inner_left.png").display()
    );
    interrupted(&summary)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn live(token: Option<&str>, file: Option<PathBuf>) -> LiveArgs {
        LiveArgs {
            viz: true,
            viz_bind: "0.0.0.0:8080".parse().expect("address"),
            viz_token: token.map(String::from),
            viz_token_file: file,
            viz_origin: Vec::new(),
            fgfs: None,
            realtime: false,
        }
    }

    #[test]
    fn a_viz_token_can_come_from_a_file_or_the_environment() {
        let path = std::env::temp_dir().join(format!("ftc-token-{}", std::process::id()));
        std::fs::write(&path, "from-file\nignored\n").expect("token file");
        let from_file = live(None, Some(path.clone())).viz_token(|_| Some("env".into()));
        assert_eq!(from_file, Ok(Some("from-file".into())));
        let from_env = live(None, None)
            .viz_token(|name| (name == VIZ_TOKEN_VARIABLE).then(|| "from-env".to_string()));
        assert_eq!(from_env, Ok(Some("from-env".into())));
        let from_argv = live(Some("argv"), None).viz_token(|_| Some("env".into()));
        assert_eq!(from_argv, Ok(Some("argv".into())));
        let empty = live(None, None).viz_token(|_| Some(String::new()));
        assert_eq!(empty, Ok(None));
        let _ = std::fs::remove_file(&path);
    }
}
