//! Closed-loop speed: simulated seconds per wall-clock second on one core, for the whole loop
//! (plant at 1 kHz, sensors, the bus frames both ways, the FCC at 100 Hz with FDD,
//! identification, NDI and distribution).
//!
//! `cargo run --release -p ftc-host --example closed_loop_speed [-- SECONDS]` (default 600 s
//! of cruise in light turbulence, a heading change every 120 s; no log, no reference flight).

use std::time::Instant;

use ftc_host::sim::run::Simulation;
use ftc_host::sim::scenario::from_text;

fn main() -> anyhow::Result<()> {
    let seconds: f64 = std::env::args()
        .nth(1)
        .map(|s| s.parse())
        .transpose()?
        .unwrap_or(600.0);
    let mut text = format!(
        "name = \"speed\"\nseed = 5\nduration_s = {seconds}\n\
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
    let mut sim = Simulation::new(&loaded)?;
    let started = Instant::now();
    while !sim.finished() {
        sim.step();
    }
    let wall = started.elapsed().as_secs_f64();
    let altitude = sim.record().map(|r| r.plant.altitude_m).unwrap_or(f64::NAN);
    println!(
        "{seconds:.0} s simulated in {wall:.3} s: {:.0}x real time, {:.2} us per FCC cycle \
         (10 plant steps, 22 bus frames, one FCC step); final altitude {altitude:.1} m",
        seconds / wall,
        wall * 1e6 / sim.cycle() as f64
    );
    Ok(())
}
