//! A small real-time closed loop for the visualisation: the real plant and the real FCC at
//! 100 Hz on the wall clock, publishing a frame each cycle to a `VizServer` and applying the
//! requests it receives (faults, pilot inputs, modes, pause and resume). The browser test
//! starts it; `ftc run SCENARIO --viz` is the full closed loop.
//!
//! `cargo run --release -p ftc-host --example viz_harness -- [--bind 127.0.0.1:8080]
//! [--token T] [--fgfs HOST:PORT] [--seconds N]`. It prints `listening on http://ADDR` once
//! the server is up.

use std::net::SocketAddr;
use std::time::{Duration, Instant as WallClock};

use fcc::control::autopilot::{ModeSelection, PilotInputs};
use fcc::fcc::{FccConfig, FccInputs, FlightControlComputer};
use fcc::inputs::{Input, INPUT_COUNT};
use fcc::time::Instant;
use ftc_host::plant::{Plant, PlantConfig, TrimConditions};
use ftc_host::viz::{Request, Snapshot, VizConfig, VizServer};

const STEP_S: f64 = 0.01;

fn value<T: std::str::FromStr>(args: &[String], flag: &str) -> anyhow::Result<Option<T>>
where
    T::Err: std::fmt::Display,
{
    match args.iter().position(|a| a == flag) {
        None => Ok(None),
        Some(i) => {
            let text = args
                .get(i + 1)
                .ok_or_else(|| anyhow::anyhow!("{flag} needs a value"))?;
            text.parse()
                .map(Some)
                .map_err(|e| anyhow::anyhow!("{flag} {text}: {e}"))
        }
    }
}

fn main() -> anyhow::Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let bind: SocketAddr = value(&args, "--bind")?.unwrap_or(([127, 0, 0, 1], 8080).into());
    let seconds: Option<f64> = value(&args, "--seconds")?;
    let server = VizServer::start(VizConfig {
        bind,
        token: value(&args, "--token")?,
        fgfs: value(&args, "--fgfs")?,
        ..VizConfig::default()
    })?;
    println!("listening on http://{}", server.local_addr());

    let config = PlantConfig::trimmed(&TrimConditions::new(10000.0, 240.0), 7)?;
    let trim_inputs = config.initial.inputs;
    let mut plant = Plant::new(config)?;
    let mut fcc = FlightControlComputer::new(&FccConfig::standard(100))
        .map_err(|e| anyhow::anyhow!("FCC configuration refused: {e:?}"))?;
    let lever =
        |a: Input, b: Input| (0.5 * (trim_inputs[a.index()] + trim_inputs[b.index()])) as f32;
    let mut pilot = PilotInputs {
        throttle_levers: [
            lever(Input::Throttle1, Input::Throttle2),
            lever(Input::Throttle3, Input::Throttle4),
        ],
        ..PilotInputs::default()
    };
    let mut modes = ModeSelection::default();
    let mut paused = false;
    let mut t_s = 0.0_f64;
    let start = WallClock::now();
    let mut cycle: u64 = 0;
    loop {
        for request in server.drain_requests() {
            match request {
                Request::InjectFault(fault) => {
                    if let Err(e) = plant.inject_fault(fault) {
                        eprintln!("fault on {} refused: {e}", fault.input.name());
                    }
                }
                Request::ClearFault(input) => plant.clear_fault(input),
                Request::Pilot(p) => pilot = p,
                Request::Modes(m) => modes = m,
                Request::Pause => paused = true,
                Request::Resume => paused = false,
            }
        }
        if !paused {
            let measurements = plant.sensors().to_measurements();
            let now = Instant::from_micros((t_s * 1e6).round() as u64);
            let inputs = FccInputs {
                measurements,
                pilot,
                modes,
            };
            let commands = fcc.step(now, &inputs).commands;
            let commands: [f64; INPUT_COUNT] = commands.map(f64::from);
            plant.advance(STEP_S, &commands);
            t_s += STEP_S;
        }
        let snapshot = Snapshot::new(t_s, &plant.state(), fcc.outputs(), &pilot, &modes, paused)
            .with_faults(&plant.active_faults());
        server.publish(&snapshot);
        if seconds.is_some_and(|s| start.elapsed().as_secs_f64() >= s) {
            return Ok(());
        }
        cycle += 1;
        // Paced to the wall clock: sleep to the next cycle's start, so a slow cycle does not
        // accumulate lag.
        let due = start + Duration::from_secs_f64(cycle as f64 * STEP_S);
        if let Some(wait) = due.checked_duration_since(WallClock::now()) {
            std::thread::sleep(wait);
        }
    }
}
