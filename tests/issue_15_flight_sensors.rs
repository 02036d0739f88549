//! Issue 15: a 0.01 rad/s bias on the pitch-rate gyro was never detected and the aircraft left
//! its altitude; a rate gyro that went silent made the FCC hold all 24 commands after 0.2 s,
//! flown by nothing. The flight sensors are now monitored system-wide: each case here flies
//! `ftc run`'s path (the FCC behind the bus, the fault-free twin for the deviations) at three
//! flight conditions and checks the aims: a lost sensor isolated and replaced by its
//! analytical estimate within 0.1 s with no loss of control, a rate-gyro bias of 0.005 rad/s
//! isolated within 5 s and sized, air-data biases isolated, no false alarm.

use ftc_host::sim::{run_scenario, RunOptions};
use ftc_scenario::{from_text, FaultSummary, LoadedScenario};

/// Cruise, low altitude and speed with flaps, high altitude.
const CONDITIONS: [(&str, &str); 3] = [
    ("cruise", "altitude_m = 10000.0\nairspeed_mps = 240.0"),
    (
        "low",
        "altitude_m = 1500.0\nairspeed_mps = 130.0\nflaps_deg = 20.0",
    ),
    ("high", "altitude_m = 12000.0\nairspeed_mps = 250.0"),
];

/// The faults begin after the monitor has settled (5 s) and the aircraft has turned.
const T_ON_S: f64 = 10.0;

/// A bank to the right and back, so that every axis moves.
const MISSION: &str = "[[pilot]]\nt_s = 2.0\nt_end_s = 4.0\nstick_roll = 0.3\n\
                       [[pilot]]\nt_s = 6.0\nt_end_s = 8.0\nstick_roll = -0.3\n";

fn scenario(name: &str, initial: &str, fault: &str, duration_s: f64) -> LoadedScenario {
    let text = format!(
        "name = \"{name}\"\nseed = 7\nduration_s = {duration_s}\n[initial]\n{initial}\n\
         [environment]\nturbulence = \"light\"\n{MISSION}{fault}"
    );
    from_text(&text, name).unwrap()
}

fn sensor_fault(sensor: &str, kind: &str) -> String {
    format!("[[sensor_fault]]\nsensor = \"{sensor}\"\n{kind}\nt_on_s = {T_ON_S}\n")
}

/// Flies one flight-sensor fault; the summary's entry for it, or why the flight failed.
fn fly(
    condition: &str,
    initial: &str,
    sensor: &str,
    kind: &str,
    duration_s: f64,
) -> Result<(FaultSummary, String), String> {
    let case = format!("{sensor} {} at {condition}", kind.replace('\n', " "));
    let loaded = scenario(
        &format!("sensor-{sensor}-{condition}"),
        initial,
        &sensor_fault(sensor, kind),
        duration_s,
    );
    let s = run_scenario(&loaded, &RunOptions::default())
        .map_err(|e| format!("{case}: {e}"))?
        .summary;
    let d = s.max_deviation;
    let problems = [
        (
            !s.false_alarms.is_empty(),
            format!("false alarms {:?}", s.false_alarms),
        ),
        (s.loss_of_control, "loss of control".into()),
        // Until isolation the FCC flies the faulty reading (an α bias enters the NDI's
        // pitching-moment model): a few degrees, never a loss of control.
        (
            d.bank_deg > 6.0,
            format!("bank off by {:.2} deg", d.bank_deg),
        ),
        (
            d.pitch_deg > 5.0,
            format!("pitch off by {:.2} deg", d.pitch_deg),
        ),
        (
            d.altitude_m > 40.0,
            format!("altitude off by {:.1} m", d.altitude_m),
        ),
    ];
    let failed: Vec<_> = problems
        .into_iter()
        .filter(|(bad, _)| *bad)
        .map(|(_, w)| w)
        .collect();
    if !failed.is_empty() {
        return Err(format!("{case}: {}", failed.join(", ")));
    }
    let fault = s
        .faults
        .iter()
        .find(|f| f.sensor.as_deref() == Some(sensor))
        .ok_or(format!("{case}: no summary entry"))?;
    let deviation = format!(
        "bank {:.2} deg, pitch {:.2} deg, altitude {:.1} m off",
        d.bank_deg, d.pitch_deg, d.altitude_m
    );
    Ok((fault.clone(), deviation))
}

fn after_onset(t: Option<f64>) -> f64 {
    t.map_or(f64::INFINITY, |t| t - T_ON_S)
}

fn report(results: Vec<Result<String, String>>) {
    let mut failures = Vec::new();
    for r in results {
        match r {
            Ok(line) => println!("{line}"),
            Err(why) => failures.push(why),
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn a_lost_flight_sensor_is_replaced_within_0_1_s_and_the_aircraft_flies_on() {
    let every = [
        "roll_rate",
        "pitch_rate",
        "yaw_rate",
        "roll",
        "pitch",
        "heading",
        "true_airspeed",
        "calibrated_airspeed",
        "mach",
        "altitude",
        "vertical_speed",
        "alpha",
        "beta",
        "specific_force_y",
    ];
    let mut results = Vec::new();
    for (condition, initial) in CONDITIONS {
        // Every sensor at cruise; the rate gyros and the vanes at the other two.
        let sensors: &[&str] = if condition == "cruise" {
            &every
        } else {
            &["roll_rate", "pitch_rate", "yaw_rate", "alpha", "altitude"]
        };
        for sensor in sensors {
            results.push(
                fly(condition, initial, sensor, "kind = \"loss_of_signal\"", 25.0).and_then(|(f, deviation)| {
                    let isolated = after_onset(f.t_isolate);
                    let kind = f.identified.as_ref().map(|i| i.fault_type.clone());
                    if isolated > 0.1 || kind.as_deref() != Some("loss_of_signal") {
                        return Err(format!(
                            "{sensor} lost at {condition}: isolated {isolated:.3} s after, as {kind:?}"
                        ));
                    }
                    Ok(format!(
                        "{sensor} lost at {condition}: isolated {isolated:.3} s after; {deviation}"
                    ))
                }),
            );
        }
    }
    report(results);
}

#[test]
fn a_rate_gyro_bias_of_0_005_rad_s_is_isolated_within_5_s_and_sized() {
    let mut results = Vec::new();
    for (condition, initial) in CONDITIONS {
        for (sensor, bias) in [
            ("roll_rate", -0.005),
            ("pitch_rate", 0.005),
            ("yaw_rate", 0.005),
        ] {
            let kind = format!("kind = \"bias\"\nbias = {bias}");
            results.push(fly(condition, initial, sensor, &kind, 25.0).and_then(|(f, deviation)| {
                let isolated = after_onset(f.t_isolate);
                let id = f.identified.as_ref().ok_or(format!("{sensor} at {condition}: not identified"))?;
                let error = (id.value - bias).abs() / bias.abs();
                if isolated > 5.0 || id.fault_type != "bias" || error > 0.2 {
                    return Err(format!(
                        "{sensor} bias at {condition}: isolated {isolated:.2} s after, {} {:.5} ({:.0} % off)",
                        id.fault_type, id.value, error * 100.0
                    ));
                }
                Ok(format!(
                    "{sensor} bias {bias} at {condition}: detected {:.2} s, isolated {isolated:.2} s after, identified {:.5} ({:.1} % off); {deviation}",
                    after_onset(f.t_detect), id.value, error * 100.0
                ))
            }));
        }
    }
    report(results);
}

#[test]
fn drifts_air_data_biases_stuck_and_noisy_sensors_are_told_apart() {
    let (condition, initial) = CONDITIONS[0];
    // (sensor, kind, expected type, expected value, relative tolerance, isolation deadline s)
    let cases = [
        (
            "pitch_rate",
            "kind = \"drift\"\nrate = 0.001",
            "drift",
            0.001,
            0.3,
            8.0,
        ),
        (
            "alpha",
            "kind = \"bias\"\nbias = 0.1",
            "bias",
            0.1,
            0.25,
            5.0,
        ),
        (
            "mach",
            "kind = \"bias\"\nbias = 0.03",
            "bias",
            0.03,
            0.25,
            5.0,
        ),
        (
            "vertical_speed",
            "kind = \"bias\"\nbias = 3.0",
            "bias",
            3.0,
            0.25,
            6.0,
        ),
        (
            "true_airspeed",
            "kind = \"bias\"\nbias = 10.0",
            "bias",
            10.0,
            0.25,
            5.0,
        ),
        ("pitch", "kind = \"stuck\"", "stuck", f64::NAN, 0.0, 1.0),
        (
            "alpha",
            "kind = \"noise_increase\"\nfactor = 8.0",
            "noise_increase",
            8.0,
            0.4,
            2.0,
        ),
    ];
    let mut results = Vec::new();
    for (sensor, kind, want, value, tolerance, deadline) in cases {
        results.push(fly(condition, initial, sensor, kind, 30.0).and_then(|(f, deviation)| {
            let isolated = after_onset(f.t_isolate);
            let id = f.identified.as_ref().ok_or(format!("{sensor} {want}: not identified"))?;
            let off = (id.value - value).abs() / value.abs();
            let sized = value.is_nan() || off <= tolerance;
            if isolated > deadline || id.fault_type != want || !sized {
                return Err(format!(
                    "{sensor} {want}: isolated {isolated:.2} s after, identified {} {:.5}",
                    id.fault_type, id.value
                ));
            }
            Ok(format!(
                "{sensor} {want} at {condition}: isolated {isolated:.2} s after, identified {} {:.5}; {deviation}",
                id.fault_type, id.value
            ))
        }));
    }
    report(results);
}

#[test]
fn fault_free_flights_in_moderate_turbulence_isolate_no_sensor() {
    for (condition, initial) in CONDITIONS {
        let text = format!(
            "name = \"quiet-{condition}\"\nseed = 13\nduration_s = 180.0\n[initial]\n{initial}\n\
             [environment]\nturbulence = \"moderate\"\nwind_ned_mps = [6.0, -3.0, 0.0]\n{MISSION}"
        );
        let loaded = from_text(&text, condition).unwrap();
        let s = run_scenario(&loaded, &RunOptions::default())
            .unwrap()
            .summary;
        assert!(
            s.false_alarms.is_empty(),
            "{condition}: {:?}",
            s.false_alarms
        );
        assert!(!s.loss_of_control, "{condition}");
    }
}
