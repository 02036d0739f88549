//! `ftc trim`: trim the simulated 747 for steady level flight and print the result.
//!
//! A condition that cannot be trimmed (too slow, above the ceiling, beyond the engines) is the
//! user's input to fix: it ends with an [`InputError`] naming why (exit code 2).

use clap::Args;
use ftc_scenario::error::InputError;
use ftc_scenario::DEFAULT_WEIGHT_KG;

use crate::plant::{Plant, Trim, TrimConditions};
use fcc::inputs::Input;

/// Arguments of `ftc trim`.
#[derive(Debug, Args)]
pub struct TrimArgs {
    /// Geometric altitude (m).
    #[arg(long)]
    pub altitude_m: f64,
    /// True airspeed (m/s).
    #[arg(long)]
    pub airspeed_mps: f64,
    /// Mass (kg).
    #[arg(long, default_value_t = DEFAULT_WEIGHT_KG)]
    pub weight_kg: f64,
    /// Flap angle (deg), 0 (clean) to 30 (landing).
    #[arg(long, default_value_t = 0.0)]
    pub flaps_deg: f64,
    /// ISA temperature offset (K).
    #[arg(long, default_value_t = 0.0)]
    pub temperature_offset_k: f64,
    /// Print JSON instead of text.
    #[arg(long)]
    pub json: bool,
}

/// Trim and print.
pub fn run(args: &TrimArgs) -> anyhow::Result<()> {
    let mut conditions = TrimConditions::new(args.altitude_m, args.airspeed_mps);
    conditions.weight_kg = args.weight_kg;
    conditions.flaps_deg = args.flaps_deg;
    conditions.temperature_offset_k = args.temperature_offset_k;
    let trim =
        Plant::trim(&conditions).map_err(|e| InputError::new(format!("cannot trim: {e}")))?;
    if args.json {
        println!("{}", serde_json::to_string_pretty(&trim)?);
    } else {
        print!("{}", text(&trim));
    }
    Ok(())
}

fn text(t: &Trim) -> String {
    let c = &t.conditions;
    let mut out = format!(
        "trim at {:.0} m, {:.1} m/s true ({:.1} m/s calibrated, Mach {:.3}), {:.0} kg, flaps {:.0}°\n",
        c.altitude_m, c.airspeed_mps, t.calibrated_airspeed_mps, t.mach, c.weight_kg, c.flaps_deg
    );
    out += &format!("  alpha = pitch    {:8.3}°\n", t.alpha_rad.to_degrees());
    out += &format!("  lift coefficient {:8.4}\n", t.lift_coefficient);
    out += &format!(
        "  stabilizer       {:8.3}°\n",
        t.stabilizer_rad.to_degrees()
    );
    out += &format!("  elevators        {:8.3}°\n", t.elevator_rad.to_degrees());
    out += &format!("  throttle (N1 fraction) {:.4}\n", t.throttle);
    out += &format!(
        "  thrust per engine {:.1} kN\n",
        t.thrust_n.first().copied().unwrap_or(0.0) / 1000.0
    );
    out += &format!(
        "  elastic deflections eta {:?}\n",
        t.eta.map(|e| (e * 1e4).round() / 1e4)
    );
    out += &format!(
        "  Newton iterations {}, residual {:.1e}\n",
        t.iterations, t.residual
    );
    out += "  inputs:\n";
    for input in Input::ALL {
        let value = t.inputs[input.index()];
        if input.is_surface() {
            out += &format!("    {:<20} {:8.3}°\n", input.name(), value.to_degrees());
        } else {
            out += &format!("    {:<20} {:8.4}\n", input.name(), value);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_names_every_input_and_the_trim_values() {
        let trim = Plant::trim(&TrimConditions::new(10_000.0, 240.0)).expect("trims");
        let s = text(&trim);
        assert!(s.contains("stabilizer") && s.contains("throttle_4") && s.contains("alpha"));
        assert_eq!(s.lines().count(), 10 + 24);
    }

    #[test]
    fn untrimmable_condition_is_an_input_error() {
        let args = TrimArgs {
            altitude_m: 3_000.0,
            airspeed_mps: 50.0,
            weight_kg: DEFAULT_WEIGHT_KG,
            flaps_deg: 0.0,
            temperature_offset_k: 0.0,
            json: false,
        };
        let error = run(&args).expect_err("refused");
        assert!(error.downcast_ref::<InputError>().is_some());
        assert!(error.to_string().contains("too slow"), "{error}");
    }
}
