//! Simulated seconds per wall-clock second of the host plant: one hour of cruise at the default
//! 1 kHz plant rate with moderate turbulence, commands held at trim and sampled at 100 Hz like
//! the FCC's, sensors read every 10 ms. With `--jsbsim`, also runs JSBSim's B747 for the same
//! simulated time (`python3 host/benches/jsbsim_speed.py`, needs `pip install jsbsim`) and
//! prints the ratio.
//!
//! `cargo run --release -p ftc-host --example plant_speed [-- --seconds 3600 --jsbsim]`
//!
//! The same flight, or a manoeuvre, can be written as a trace to compare two builds or two plant
//! rates (`python3 host/benches/plant_compare.py A.csv B.csv`):
//!
//! - `--rate-hz N`: the plant rate (default 1000; a whole multiple of the 100 Hz commands);
//! - `--turbulence none|light|moderate|severe` (default moderate), `--seed N` (default 1: another
//!   seed is another realisation of the turbulence, the spread two rates' statistics are held to);
//! - `--flight cruise|manoeuvre|gusts`: commands held at trim (default); aileron, elevator,
//!   rudder and throttle doublets every 20 s; or 1−cosine gusts of 15 to 250 m half-length,
//!   vertical and lateral, every 10 s (the short ones at the elastic modes' frequencies);
//! - `--trace FILE`: the true state every 10 ms as CSV, with the sensors' reading of the body
//!   rates and specific force (`--ideal-sensors`: without lag, noise or quantisation, so the
//!   reading is the truth at the sensor station).

#[path = "common/jsbsim.rs"]
mod jsbsim;

use std::io::Write;
use std::time::Instant;

use fcc::inputs::Input;
use ftc_host::plant::{Plant, PlantConfig, SensorConfig, SensorOutputs, TrimConditions};
use ftc_scenario::{DiscreteGust, TurbulenceSeverity};

/// What the commands and the air do during the run.
#[derive(Clone, Copy, PartialEq)]
enum Flight {
    Cruise,
    Manoeuvre,
    Gusts,
}

fn option<'a>(args: &'a [String], name: &str) -> Option<&'a str> {
    args.iter()
        .position(|a| a == name)
        .and_then(|i| args.get(i + 1))
        .map(String::as_str)
}

/// The manoeuvre's commands at `t_s`: doublets about trim, repeated every 20 s.
fn manoeuvre(trim: &[f64; 24], t_s: f64) -> [f64; 24] {
    let mut u = *trim;
    let phase = t_s % 20.0;
    let doublet = |start: f64, half: f64| {
        if (start..start + half).contains(&phase) {
            1.0
        } else if (start + half..start + 2.0 * half).contains(&phase) {
            -1.0
        } else {
            0.0
        }
    };
    let roll = 0.05 * doublet(2.0, 2.0);
    for (input, sign) in [
        (Input::AileronOuterLeft, 1.0),
        (Input::AileronInnerLeft, 1.0),
        (Input::AileronOuterRight, -1.0),
        (Input::AileronInnerRight, -1.0),
    ] {
        u[input.index()] += sign * roll;
    }
    let pitch = 0.03 * doublet(8.0, 1.0);
    u[Input::ElevatorLeft.index()] += pitch;
    u[Input::ElevatorRight.index()] += pitch;
    u[Input::Rudder.index()] += 0.05 * doublet(12.0, 1.0);
    let throttle = 0.1 * doublet(15.0, 2.0);
    for input in [
        Input::Throttle1,
        Input::Throttle2,
        Input::Throttle3,
        Input::Throttle4,
    ] {
        u[input.index()] = (u[input.index()] + throttle).clamp(0.0, 1.0);
    }
    u
}

fn gusts(seconds: f64) -> Vec<DiscreteGust> {
    let mut out = Vec::new();
    let mut t = 5.0;
    for (k, half_length_m) in [15.0, 30.0, 60.0, 120.0, 250.0].iter().cycle().enumerate() {
        if t >= seconds {
            break;
        }
        let lateral = if k % 2 == 0 { 0.0 } else { 3.0 };
        out.push(DiscreteGust {
            t_start_s: t,
            half_length_m: *half_length_m,
            amplitude_mps: [0.0, lateral, -5.0],
        });
        t += 10.0;
    }
    out
}

const TRACE_HEADER: &str = "t,lat,lon,alt,u,v,w,roll,pitch,yaw,p,q,r,alpha,beta,tas,cas,mach,\
eta1,eta2,eta3,eta4,eta_dot1,eta_dot2,eta_dot3,eta_dot4,aileron_il,elevator_l,rudder,n1_1,thrust_1,\
sensed_p,sensed_q,sensed_r,sensed_ax,sensed_ay,sensed_az";

fn trace_row(plant: &Plant, reading: &SensorOutputs) -> String {
    let s = plant.state();
    let mut values = vec![s.time_s, s.latitude_rad, s.longitude_rad, s.altitude_m];
    values.extend(s.velocity_body_mps);
    values.extend(s.euler_rad);
    values.extend(s.body_rates_rad_s);
    values.extend([
        s.alpha_rad,
        s.beta_rad,
        s.true_airspeed_mps,
        s.calibrated_airspeed_mps,
        s.mach,
    ]);
    values.extend(s.eta);
    values.extend(s.eta_dot);
    values.extend([
        s.actuator_positions[Input::AileronInnerLeft.index()],
        s.actuator_positions[Input::ElevatorLeft.index()],
        s.actuator_positions[Input::Rudder.index()],
        s.n1_pct[0],
        s.thrust_n[0],
    ]);
    values.extend(reading.body_rates_rad_s);
    values.extend(reading.specific_force_mps2);
    let cells: Vec<String> = values.iter().map(|v| format!("{v:.17e}")).collect();
    cells.join(",")
}

fn main() -> anyhow::Result<()> {
    let args: Vec<String> = std::env::args().collect();
    let seconds: f64 = option(&args, "--seconds")
        .map(str::parse)
        .transpose()?
        .unwrap_or(3600.0);
    let jsbsim = args.iter().any(|a| a == "--jsbsim");
    let rate_hz: Option<f64> = option(&args, "--rate-hz").map(str::parse).transpose()?;
    let turbulence = match option(&args, "--turbulence").unwrap_or("moderate") {
        "none" => TurbulenceSeverity::None,
        "light" => TurbulenceSeverity::Light,
        "moderate" => TurbulenceSeverity::Moderate,
        "severe" => TurbulenceSeverity::Severe,
        other => anyhow::bail!("--turbulence {other}: none, light, moderate or severe"),
    };
    let flight = match option(&args, "--flight").unwrap_or("cruise") {
        "cruise" => Flight::Cruise,
        "manoeuvre" => Flight::Manoeuvre,
        "gusts" => Flight::Gusts,
        other => anyhow::bail!("--flight {other}: cruise, manoeuvre or gusts"),
    };
    let mut trace = option(&args, "--trace")
        .map(|path| -> anyhow::Result<_> {
            let mut w = std::io::BufWriter::new(std::fs::File::create(path)?);
            writeln!(w, "{TRACE_HEADER}")?;
            Ok(w)
        })
        .transpose()?;

    let seed: u64 = option(&args, "--seed")
        .map(str::parse)
        .transpose()?
        .unwrap_or(1);
    let mut config = PlantConfig::trimmed(&TrimConditions::new(10_000.0, 240.0), seed)?;
    config.environment.turbulence = turbulence;
    if args.iter().any(|a| a == "--ideal-sensors") {
        config.sensors = SensorConfig::ideal(100.0);
    }
    if let Some(rate) = rate_hz {
        config.plant_rate_hz = rate;
    }
    if flight == Flight::Gusts {
        config.environment.gusts = gusts(seconds);
    }
    let trim = config.initial.inputs;
    let mut commands = trim;
    let mut plant = Plant::new(config)?;
    if let Some(w) = trace.as_mut() {
        let reading = plant.sensors();
        writeln!(w, "{}", trace_row(&plant, &reading))?;
    }
    let periods = (seconds * 100.0).round() as u64;
    let start = Instant::now();
    let mut checksum = 0.0;
    for _ in 0..periods {
        if flight == Flight::Manoeuvre {
            commands = manoeuvre(&trim, plant.time_s());
        }
        plant.advance(0.01, &commands);
        let reading = plant.sensors();
        checksum += reading.body_rates_rad_s[1];
        if let Some(w) = trace.as_mut() {
            writeln!(w, "{}", trace_row(&plant, &reading))?;
        }
    }
    let wall = start.elapsed().as_secs_f64();
    if let Some(mut w) = trace {
        w.flush()?;
    }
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
        let jsb_wall = jsbsim::wall_s(seconds)?;
        println!(
            "ratio: the plant at {:.0} Hz runs {:.2}x the speed of JSBSim's B747 at 120 Hz for the same simulated time \
             ({:.0}x real time at JSBSim's {:.0}x on a quiet machine of this kind)",
            1.0 / plant.step_s(),
            jsb_wall / wall,
            jsb_wall / wall * jsbsim::REFERENCE_REAL_TIME,
            jsbsim::REFERENCE_REAL_TIME
        );
    }
    Ok(())
}
