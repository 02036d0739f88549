//! `ftc fault inject` and `ftc fault clear`: inject or clear an actuator fault in a running
//! `ftc run --viz` (or `ftc hil --viz`) from a script or another machine, through the
//! visualisation server's `POST /api/request` (see `crate::viz::request`).
//!
//! Values are given in degrees (and degrees per second) as a supervisor reads them off the
//! panel, and sent in the scenario files' SI units. The server's refusal (bad input, bad
//! token, bad origin) is printed and ends the command with exit code 2.

use clap::{Args, Subcommand, ValueEnum};
use fcc::inputs::Input;
use serde_json::json;

use ftc_scenario::error::InputError;

/// The fault subcommands.
#[derive(Debug, Subcommand)]
pub enum FaultCommand {
    /// Make an actuator fault act now.
    Inject(InjectArgs),
    /// End the faults acting on an input.
    Clear(ClearArgs),
}

/// Where the server is, and its token.
#[derive(Debug, Args)]
pub struct Target {
    /// The visualisation server, HOST:PORT.
    #[arg(long)]
    pub target: String,
    /// The server's token, if it has one. On the command line it is visible to every user in
    /// `ps`: prefer --token-file or the environment variable FTC_VIZ_TOKEN.
    #[arg(long, conflicts_with = "token_file")]
    pub token: Option<String>,
    /// A file whose first line is the server's token.
    #[arg(long, value_name = "PATH")]
    pub token_file: Option<std::path::PathBuf>,
}

impl Target {
    /// The token: --token, else --token-file's first line, else `env`'s FTC_VIZ_TOKEN (the
    /// variable `ftc run --viz` reads too); empty is none.
    fn token(&self, env: impl Fn(&str) -> Option<String>) -> Result<Option<String>, InputError> {
        let token = match (&self.token, &self.token_file) {
            (Some(token), _) => Some(token.clone()),
            (None, Some(path)) => {
                let text = std::fs::read_to_string(path).map_err(|e| {
                    InputError::new(format!("--token-file {}: {e}", path.display()))
                })?;
                Some(text.lines().next().unwrap_or("").trim().to_string())
            }
            (None, None) => env(super::run::VIZ_TOKEN_VARIABLE),
        };
        Ok(token.filter(|t| !t.is_empty()))
    }
}

/// The fault types offered on the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
#[value(rename_all = "snake_case")]
pub enum InjectedKind {
    /// Jammed at --position-deg, or where it is if none is given.
    Stuck,
    /// Moving at --rate-deg-s until a stop.
    Runaway,
    /// Oscillating with --amplitude-deg at --frequency-hz, added to the position.
    Oscillatory,
    /// Effectiveness scaled by --factor.
    LossOfEfficiency,
    /// Floating at its zero hinge moment angle.
    Disconnected,
    /// Engine flame-out (throttles only).
    FlameOut,
}

/// Arguments of `ftc fault inject`.
#[derive(Debug, Args)]
pub struct InjectArgs {
    /// The server.
    #[command(flatten)]
    pub target: Target,
    /// The input (`aileron_inner_left`, `rudder`, `throttle_2`, ...).
    #[arg(long)]
    pub input: String,
    /// What goes wrong.
    #[arg(long = "type", value_enum)]
    pub fault_type: InjectedKind,
    /// Stuck position (deg).
    #[arg(long)]
    pub position_deg: Option<f64>,
    /// Runaway rate (deg/s, signed).
    #[arg(long)]
    pub rate_deg_s: Option<f64>,
    /// Oscillation amplitude (deg).
    #[arg(long)]
    pub amplitude_deg: Option<f64>,
    /// Oscillation frequency (Hz).
    #[arg(long)]
    pub frequency_hz: Option<f64>,
    /// Remaining effectiveness, 0 to 1.
    #[arg(long)]
    pub factor: Option<f64>,
}

/// Arguments of `ftc fault clear`.
#[derive(Debug, Args)]
pub struct ClearArgs {
    /// The server.
    #[command(flatten)]
    pub target: Target,
    /// The input.
    #[arg(long)]
    pub input: String,
}

fn input_named(name: &str) -> Result<Input, InputError> {
    Input::from_name(name).ok_or_else(|| {
        let names: Vec<&str> = Input::ALL.iter().map(|i| i.name()).collect();
        InputError::new(format!(
            "unknown input {name:?}; inputs: {}",
            names.join(", ")
        ))
    })
}

fn needed(value: Option<f64>, flag: &str, fault: &str) -> Result<f64, InputError> {
    value.ok_or_else(|| InputError::new(format!("--type {fault} needs {flag}")))
}

/// The JSON message for `inject`.
pub fn inject_message(args: &InjectArgs) -> Result<serde_json::Value, InputError> {
    let input = input_named(&args.input)?;
    let fault = match args.fault_type {
        InjectedKind::Stuck => match args.position_deg {
            Some(p) => json!({"kind": "stuck_at", "position": p.to_radians()}),
            None => json!({"kind": "stuck_current"}),
        },
        InjectedKind::Runaway => {
            let rate = needed(args.rate_deg_s, "--rate-deg-s", "runaway")?;
            json!({"kind": "runaway", "rate": rate.to_radians()})
        }
        InjectedKind::Oscillatory => {
            let a = needed(args.amplitude_deg, "--amplitude-deg", "oscillatory")?;
            let f = needed(args.frequency_hz, "--frequency-hz", "oscillatory")?;
            json!({"kind": "oscillatory", "mode": "liquid", "amplitude": a.to_radians(), "frequency_hz": f})
        }
        InjectedKind::LossOfEfficiency => {
            let factor = needed(args.factor, "--factor", "loss_of_efficiency")?;
            json!({"kind": "loss_of_efficiency", "factor": factor})
        }
        InjectedKind::Disconnected => json!({"kind": "disconnected"}),
        InjectedKind::FlameOut => json!({"kind": "flame_out"}),
    };
    Ok(json!({"type": "inject_fault", "input": input.name(), "fault": fault}))
}

/// POSTs one message to the server; an error carries the server's reason.
fn send(target: &Target, message: &serde_json::Value) -> anyhow::Result<()> {
    let agent: ureq::Agent = ureq::Agent::config_builder()
        .http_status_as_error(false)
        .timeout_global(Some(std::time::Duration::from_secs(10)))
        .build()
        .into();
    let mut request = agent
        .post(format!("http://{}/api/request", target.target))
        .content_type("application/json");
    if let Some(token) = target.token(|name| std::env::var(name).ok())? {
        request = request.header("Authorization", format!("Bearer {token}"));
    }
    let mut response = request
        .send(message.to_string())
        .map_err(|e| anyhow::anyhow!("cannot reach {}: {e}", target.target))?;
    let status = response.status();
    let text = response.body_mut().read_to_string().unwrap_or_default();
    let reply: serde_json::Value = serde_json::from_str(&text).unwrap_or(serde_json::Value::Null);
    if status.is_success() && reply["ok"] == true {
        return Ok(());
    }
    let reason = reply["error"].as_str().unwrap_or(text.as_str());
    Err(InputError::new(format!("server refused ({status}): {reason}")).into())
}

/// Runs a fault subcommand.
pub fn run(command: FaultCommand) -> anyhow::Result<()> {
    match command {
        FaultCommand::Inject(args) => {
            let message = inject_message(&args)?;
            send(&args.target, &message)?;
            println!("injected on {}", args.input);
        }
        FaultCommand::Clear(args) => {
            let input = input_named(&args.input)?;
            send(
                &args.target,
                &json!({"type": "clear_fault", "input": input.name()}),
            )?;
            println!("cleared {}", args.input);
        }
    }
    Ok(())
}

#[cfg(test)]
mod token_tests {
    use super::*;

    fn target(token: Option<&str>, file: Option<std::path::PathBuf>) -> Target {
        Target {
            target: "127.0.0.1:1".into(),
            token: token.map(String::from),
            token_file: file,
        }
    }

    #[test]
    fn ftc_fault_inject_takes_its_token_from_argv_a_file_or_the_environment() {
        let env = |name: &str| (name == "FTC_VIZ_TOKEN").then(|| "from-env".to_string());
        let none = |_: &str| None;
        assert_eq!(
            target(Some("argv"), None).token(env).unwrap().as_deref(),
            Some("argv")
        );
        let dir = std::env::temp_dir().join(format!("ftc-fault-token-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let file = dir.join("token");
        std::fs::write(&file, "  from-file \nsecond line\n").unwrap();
        assert_eq!(
            target(None, Some(file.clone()))
                .token(env)
                .unwrap()
                .as_deref(),
            Some("from-file")
        );
        assert_eq!(
            target(None, None).token(env).unwrap().as_deref(),
            Some("from-env")
        );
        assert_eq!(target(None, None).token(none).unwrap(), None);
        let missing = dir.join("absent");
        let error = target(None, Some(missing.clone())).token(env).unwrap_err();
        assert!(
            error.to_string().contains(&missing.display().to_string()),
            "{error}"
        );
        std::fs::write(&file, "\n").unwrap();
        assert_eq!(
            target(None, Some(file)).token(env).unwrap(),
            None,
            "empty is none"
        );
        let _ = std::fs::remove_dir_all(&dir);
    }
}
