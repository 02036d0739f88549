//! The ranges a scenario's values must lie in before a run starts: every number finite, in
//! its unit's physical range, and durations and counts bounded.
//!
//! A value out of range is refused with the file, the field and the range, so that a NaN wind
//! or a typo'd `1e9` duration ends at once with exit code 2 instead of flying a non-finite
//! aircraft or writing gigabytes. The ranges are wide: they refuse what no aircraft flies, and
//! leave what the trim cannot fly to the trim's own error. The duration bound is the one a user
//! may need past; the file raises it with `max_duration_s`.

use crate::environment::Environment;
use crate::scenario::{Initial, MissionStep, Scenario};

/// Longest `duration_s` a file may ask for unless it sets `max_duration_s` (s): ten hours.
pub const MAX_DURATION_S: f64 = 36_000.0;
/// Most entries of each list of a scenario (mission steps, pilot segments, gusts, faults).
pub const MAX_ENTRIES: usize = 10_000;
/// Altitudes of the initial condition and the mission (m).
pub const ALTITUDE_RANGE_M: (f64, f64) = (-500.0, 20_000.0);
/// Highest true or calibrated airspeed a file may name (m/s), above any transport's dive speed.
pub const MAX_AIRSPEED_MPS: f64 = 350.0;
/// Highest steady wind speed (m/s, the vector's magnitude).
pub const MAX_WIND_MPS: f64 = 100.0;
/// Largest ISA temperature offset either way (K): beyond it there is no atmosphere to trim in.
pub const MAX_TEMPERATURE_OFFSET_K: f64 = 100.0;
/// Largest gust amplitude along each axis (m/s).
pub const MAX_GUST_MPS: f64 = 50.0;
/// Longest gust half-length (m).
pub const MAX_GUST_HALF_LENGTH_M: f64 = 10_000.0;

/// A refusal naming the field and the problem (the caller puts the file in front).
type Refusal = Result<(), String>;

fn within(field: &str, value: f64, low: f64, high: f64, unit: &str) -> Refusal {
    if value.is_finite() && (low..=high).contains(&value) {
        Ok(())
    } else {
        Err(format!(
            "{field} = {value} must be within {low}..{high} {unit}"
        ))
    }
}

fn finite(field: &str, value: f64) -> Refusal {
    if value.is_finite() {
        Ok(())
    } else {
        Err(format!("{field} = {value} must be a finite number"))
    }
}

/// The duration and list lengths of `scenario`.
pub fn check_sizes(scenario: &Scenario) -> Refusal {
    let limit = match scenario.max_duration_s {
        Some(limit) => {
            if !(limit.is_finite() && limit > 0.0) {
                return Err(format!("max_duration_s = {limit} must be positive"));
            }
            limit
        }
        None => MAX_DURATION_S,
    };
    if scenario.duration_s > limit {
        return Err(format!(
            "duration_s = {} is above the limit of {limit} s (set max_duration_s to fly longer)",
            scenario.duration_s
        ));
    }
    for (field, len) in [
        ("mission", scenario.mission.len()),
        ("pilot", scenario.pilot.len()),
        ("environment.gusts", scenario.environment.gusts.len()),
        ("actuator_fault", scenario.actuator_fault.len()),
        ("sensor_fault", scenario.sensor_fault.len()),
    ] {
        if len > MAX_ENTRIES {
            return Err(format!(
                "{field} has {len} entries, more than the {MAX_ENTRIES} a scenario may hold"
            ));
        }
    }
    Ok(())
}

/// The initial condition's values.
pub fn check_initial(initial: &Initial) -> Refusal {
    let (low, high) = ALTITUDE_RANGE_M;
    within("initial.altitude_m", initial.altitude_m, low, high, "m")?;
    if !(initial.airspeed_mps.is_finite()
        && initial.airspeed_mps > 0.0
        && initial.airspeed_mps <= MAX_AIRSPEED_MPS)
    {
        return Err(format!(
            "initial.airspeed_mps = {} must be above 0 and at most {MAX_AIRSPEED_MPS} m/s",
            initial.airspeed_mps
        ));
    }
    finite("initial.heading_deg", initial.heading_deg)?;
    if !(initial.weight_kg.is_finite() && initial.weight_kg > 0.0) {
        return Err(format!(
            "initial.weight_kg = {} must be positive",
            initial.weight_kg
        ));
    }
    finite("initial.flaps_deg", initial.flaps_deg)
}

/// The environment's values.
pub fn check_environment(environment: &Environment) -> Refusal {
    let wind = environment.wind_ned_mps;
    let speed = wind.iter().map(|v| v * v).sum::<f64>().sqrt();
    if !(speed.is_finite() && speed <= MAX_WIND_MPS) {
        return Err(format!(
            "environment.wind_ned_mps = {wind:?} must be finite, at most {MAX_WIND_MPS} m/s"
        ));
    }
    let offset = MAX_TEMPERATURE_OFFSET_K;
    within(
        "environment.temperature_offset_k",
        environment.temperature_offset_k,
        -offset,
        offset,
        "K",
    )?;
    for (k, gust) in environment.gusts.iter().enumerate() {
        let at = |field: &str| format!("environment.gusts {}: {field}", k + 1);
        if !(gust.t_start_s.is_finite() && gust.t_start_s >= 0.0) {
            return Err(format!(
                "{} = {} must be non-negative",
                at("t_start_s"),
                gust.t_start_s
            ));
        }
        if !(gust.half_length_m.is_finite()
            && gust.half_length_m > 0.0
            && gust.half_length_m <= MAX_GUST_HALF_LENGTH_M)
        {
            return Err(format!(
                "{} = {} must be above 0 and at most {MAX_GUST_HALF_LENGTH_M} m",
                at("half_length_m"),
                gust.half_length_m
            ));
        }
        if !gust
            .amplitude_mps
            .iter()
            .all(|v| v.is_finite() && v.abs() <= MAX_GUST_MPS)
        {
            return Err(format!(
                "{} = {:?} must be finite, each at most {MAX_GUST_MPS} m/s",
                at("amplitude_mps"),
                gust.amplitude_mps
            ));
        }
    }
    Ok(())
}

/// One mission step's targets (`number` counts from 1).
pub fn check_mission_step(number: usize, step: &MissionStep) -> Refusal {
    let at = |field: &str| format!("mission {number}: {field}");
    if let Some(heading) = step.heading_deg {
        finite(&at("heading_deg"), heading)?;
    }
    if let Some(altitude) = step.altitude_m {
        let (low, high) = ALTITUDE_RANGE_M;
        within(&at("altitude_m"), altitude, low, high, "m")?;
    }
    if let Some(airspeed) = step.airspeed_mps {
        if !(airspeed.is_finite() && airspeed > 0.0 && airspeed <= MAX_AIRSPEED_MPS) {
            return Err(format!(
                "{} = {airspeed} must be above 0 and at most {MAX_AIRSPEED_MPS} m/s",
                at("airspeed_mps")
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use crate::scenario::Scenario;

    const BASE: &str = "name = \"limits\"\nseed = 1\nduration_s = 10.0\n\
                        [initial]\naltitude_m = 3000.0\nairspeed_mps = 150.0\n";

    fn refusal(extra: &str) -> String {
        let text = format!("{BASE}{extra}");
        Scenario::parse(&text, "limits.toml")
            .expect_err("refused")
            .to_string()
    }

    fn assert_names(error: &str, field: &str) {
        assert!(error.starts_with("limits.toml: "), "{error}");
        assert!(error.contains(field), "{error}");
    }

    #[test]
    fn a_non_finite_or_absurd_wind_is_refused() {
        for wind in ["[nan, 0.0, 0.0]", "[inf, 0.0, 0.0]", "[1e6, 0.0, 0.0]"] {
            let error = refusal(&format!("[environment]\nwind_ned_mps = {wind}\n"));
            assert_names(&error, "environment.wind_ned_mps");
        }
    }

    #[test]
    fn a_nan_gust_amplitude_or_a_gust_without_length_is_refused() {
        let gust = |half: &str, amplitude: &str| {
            format!(
                "[[environment.gusts]]\nt_start_s = 1.0\nhalf_length_m = {half}\n\
                 amplitude_mps = {amplitude}\n"
            )
        };
        assert_names(
            &refusal(&gust("60.0", "[nan, 0.0, 0.0]")),
            "environment.gusts 1: amplitude_mps",
        );
        for half in ["0.0", "-5.0", "nan"] {
            assert_names(
                &refusal(&gust(half, "[0.0, 0.0, 1.0]")),
                "environment.gusts 1: half_length_m",
            );
        }
        assert_names(
            &refusal("[[environment.gusts]]\nt_start_s = 1.0\nhalf_length_m = 1.0\namplitude_mps = [0.0, 0.0, 1.0]\nlength = 3\n"),
            "unknown field `length`",
        );
    }

    #[test]
    fn a_nan_mission_target_or_a_negative_airspeed_is_refused() {
        assert_names(
            &refusal("[[mission]]\nt_s = 1.0\nheading_deg = nan\n"),
            "mission 1: heading_deg",
        );
        assert_names(
            &refusal("[[mission]]\nt_s = 1.0\nairspeed_mps = -10.0\n"),
            "mission 1: airspeed_mps",
        );
        assert_names(
            &refusal("[[mission]]\nt_s = 1.0\naltitude_m = inf\n"),
            "mission 1: altitude_m",
        );
    }

    #[test]
    fn a_duration_above_the_limit_is_refused_unless_the_file_raises_it() {
        let long = BASE.replace("duration_s = 10.0", "duration_s = 1e9");
        let error = Scenario::parse(&long, "limits.toml")
            .expect_err("refused")
            .to_string();
        assert_names(&error, "duration_s = 1000000000 is above the limit");
        assert!(error.contains("max_duration_s"), "{error}");
        let raised = long.replace("seed = 1", "seed = 1\nmax_duration_s = 2e9");
        let scenario = Scenario::parse(&raised, "limits.toml").expect("raised deliberately");
        assert_eq!(scenario.duration_s, 1e9);
    }

    #[test]
    fn a_non_finite_initial_condition_is_refused() {
        for (key, value) in [
            ("altitude_m", "nan"),
            ("airspeed_mps", "-1.0"),
            ("airspeed_mps", "inf"),
        ] {
            let text = BASE.replace(
                &format!(
                    "{key} = {}",
                    if key == "altitude_m" {
                        "3000.0"
                    } else {
                        "150.0"
                    }
                ),
                &format!("{key} = {value}"),
            );
            let error = Scenario::parse(&text, "limits.toml")
                .expect_err("refused")
                .to_string();
            assert_names(&error, &format!("initial.{key}"));
        }
        assert_names(
            &refusal("[environment]\ntemperature_offset_k = -273.15\n"),
            "environment.temperature_offset_k",
        );
    }
}
