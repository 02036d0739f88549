//! Simulated seconds per wall-clock second of the host plant: one hour of cruise at the default
//! 1 kHz plant rate with moderate turbulence, commands held at trim and sampled at 100 Hz like
//! the FCC's, sensors read every 10 ms. With `--jsbsim`, also runs JSBSim's B747 for the same
//! simulated time (`python3 host/benches/jsbsim_speed.py`, needs `pip install jsbsim`) and
//! prints the ratio.
//!
//! `cargo run --release -p ftc-host --example plant_speed [-- --seconds 3600 --jsbsim]`

use std::process::Command;
use std::time::Instant;

use ftc_host::plant::{Plant, PlantConfig, TrimConditions, TurbulenceSeverity};

fn main() -> anyhow::Result<()> {
    let args: Vec<String> = std::env::args().collect();
    let seconds: f64 = args
        .iter()
        .position(|a| a == "--seconds")
        .and_then(|i| args.get(i + 1))
        .map(|s| s.parse())
        .transpose()?
        .unwrap_or(3600.0);
    let jsbsim = args.iter().any(|a| a == "--jsbsim");

    let mut config = PlantConfig::trimmed(&TrimConditions::new(10_000.0, 240.0), 1)?;
    config.environment.turbulence = TurbulenceSeverity::Moderate;
    let commands = config.initial.inputs;
    let mut plant = Plant::new(config)?;
    let periods = (seconds * 100.0).round() as u64;
    let start = Instant::now();
    let mut checksum = 0.0;
    for _ in 0..periods {
        plant.advance(0.01, &commands);
        checksum += plant.sensors().body_rates_rad_s[1];
    }
    let wall = start.elapsed().as_secs_f64();
    let steps = plant.time_s() / plant.step_s();
    println!(
        "plant: {:.0} s simulated at {:.0} Hz in {wall:.3} s wall: {:.0} simulated s per wall s, {:.3} µs a step (checksum {checksum:.6e}, altitude {:.1} m)",
        plant.time_s(),
        1.0 / plant.step_s(),
        plant.time_s() / wall,
        wall / steps * 1e6,
        plant.state().altitude_m,
    );
    if jsbsim {
        let output = Command::new("python3")
            .arg(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/benches/jsbsim_speed.py"
            ))
            .arg(format!("{seconds}"))
            .output()?;
        let text = String::from_utf8_lossy(&output.stdout);
        print!("{text}");
        if !output.status.success() {
            eprint!("{}", String::from_utf8_lossy(&output.stderr));
            anyhow::bail!("jsbsim_speed.py failed (is `pip install jsbsim` done?)");
        }
        let jsb_wall: Option<f64> = text
            .lines()
            .find_map(|l| l.strip_prefix("jsbsim_wall_s="))
            .and_then(|v| v.trim().parse().ok());
        if let Some(jsb_wall) = jsb_wall {
            println!(
                "ratio: the plant at 1 kHz runs {:.2}x the speed of JSBSim's B747 at 120 Hz for the same simulated time",
                jsb_wall / wall
            );
        }
    }
    Ok(())
}
