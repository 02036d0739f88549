//! Closed-loop speed: simulated seconds per wall-clock second on one core, for the whole loop
//! (plant at the scenario's rate, sensors, the bus frames both ways, the FCC at 100 Hz with
//! FDD, identification, NDI and distribution).
//!
//! `cargo run --release -p ftc-host --example closed_loop_speed [-- SECONDS] [--plant-rate-hz N]
//! [--jsbsim ROUNDS]` (default 600 s of cruise in light turbulence, a heading change every
//! 120 s, the scenario's default plant rate; no log, no reference flight). With `--jsbsim`,
//! each of ROUNDS rounds runs JSBSim's B747 for the same simulated time and then the closed
//! loop, and the medians of the closed loop's speed and of its ratio to JSBSim's are printed,
//! with that ratio at JSBSim's speed on a quiet machine of this kind (`jsbsim::REFERENCE_REAL_TIME`):
//! the machine's hour cancels out of the ratio, not out of either speed.

#[path = "common/jsbsim.rs"]
mod jsbsim;

use std::time::Instant;

use ftc_host::sim::Simulation;
use ftc_scenario::{from_text, LoadedScenario};

/// One closed-loop run: (wall time s, cycles, frames a cycle, final altitude m).
fn fly(loaded: &LoadedScenario) -> anyhow::Result<(f64, u64, u64, f64)> {
    let mut sim = Simulation::new(loaded)?;
    let started = Instant::now();
    while !sim.finished() {
        sim.step();
    }
    let wall = started.elapsed().as_secs_f64();
    let altitude = sim.record().map(|r| r.plant.altitude_m).unwrap_or(f64::NAN);
    let cycles = sim.cycle().max(1);
    Ok((wall, cycles, sim.frames_exchanged() / cycles, altitude))
}

fn median(values: &mut [f64]) -> f64 {
    values.sort_by(f64::total_cmp);
    let n = values.len();
    if n == 0 {
        return f64::NAN;
    }
    0.5 * (values[(n - 1) / 2] + values[n / 2])
}

fn main() -> anyhow::Result<()> {
    let mut seconds = 600.0;
    let mut plant_rate: Option<f64> = None;
    let mut rounds: Option<usize> = None;
    let mut args = std::env::args().skip(1);
    while let Some(arg) = args.next() {
        let mut value = |name: &str| {
            args.next()
                .ok_or_else(|| anyhow::anyhow!("{name} needs a value"))
        };
        match arg.as_str() {
            "--plant-rate-hz" => plant_rate = Some(value("--plant-rate-hz")?.parse()?),
            "--jsbsim" => rounds = Some(value("--jsbsim")?.parse()?),
            _ => {
                seconds = arg.parse().map_err(|_| {
                    anyhow::anyhow!("{arg}: expected SECONDS, --plant-rate-hz N or --jsbsim ROUNDS")
                })?
            }
        }
    }
    let rate_line = plant_rate
        .map(|r| format!("plant_rate_hz = {r}\n"))
        .unwrap_or_default();
    let mut text = format!(
        "name = \"speed\"\nseed = 5\nduration_s = {seconds}\n{rate_line}\
         [initial]\naltitude_m = 10000.0\nairspeed_mps = 240.0\n\
         [environment]\nturbulence = \"light\"\n"
    );
    let mut t = 0.0;
    let mut heading = 0.0;
    while t < seconds {
        text.push_str(&format!(
            "[[mission]]\nt_s = {t}\nheading_deg = {heading}\n"
        ));
        t += 120.0;
        heading = if heading == 0.0 { 30.0 } else { 0.0 };
    }
    let loaded = from_text(&text, "speed")?;
    let steps = loaded.scenario.plant_rate_hz / f64::from(loaded.scenario.fcc_rate_hz);
    let report = |wall: f64, cycles: u64, frames: u64, altitude: f64| {
        println!(
            "{seconds:.0} s simulated in {wall:.3} s: {:.0}x real time, {:.2} us per FCC cycle \
             ({steps:.0} plant steps at {:.0} Hz, {frames} bus frames, one FCC step); final \
             altitude {altitude:.1} m",
            seconds / wall,
            wall * 1e6 / cycles as f64,
            loaded.scenario.plant_rate_hz,
        );
    };
    let Some(rounds) = rounds else {
        let (wall, cycles, frames, altitude) = fly(&loaded)?;
        report(wall, cycles, frames, altitude);
        return Ok(());
    };
    let mut speeds = Vec::new();
    let mut ratios = Vec::new();
    for _ in 0..rounds.max(1) {
        let jsb_wall = jsbsim::wall_s(seconds)?;
        let (wall, cycles, frames, altitude) = fly(&loaded)?;
        report(wall, cycles, frames, altitude);
        speeds.push(seconds / wall);
        ratios.push(jsb_wall / wall);
    }
    let ratio = median(&mut ratios);
    println!(
        "median of {} rounds: {:.0}x real time, {ratio:.3}x JSBSim's B747 in the same minutes; \
         at JSBSim's {:.0}x on a quiet machine of this kind: {:.0}x",
        speeds.len(),
        median(&mut speeds),
        jsbsim::REFERENCE_REAL_TIME,
        ratio * jsbsim::REFERENCE_REAL_TIME
    );
    Ok(())
}
