//! Issue 16: identification outside the fault matrix's cases was often wrong. A 0.7 Hz
//! elevator oscillation was "stuck at 0.000°", a spoiler oscillating against its stop was 11 %
//! off in frequency with no word of the clipping, a slow stabilizer runaway was "stuck" 15 s
//! after onset, and a disconnected aileron was a runaway. Each class is now flown in closed
//! loop at three flight conditions, through `ftc run`'s path, and must be identified with its
//! type and its size: runaway rates within 5 %, oscillation amplitudes within 10 % and
//! frequencies within 5 %.

use fcc::inputs::Input;
use ftc_host::sim::{run_scenario, RunOptions};
use ftc_scenario::{from_text, FaultSummary};

use ftc_tests::FLIGHT_CONDITIONS as CONDITIONS;

const T_ON_S: f64 = 4.0;

/// One fault flown at one condition in a turn with light turbulence; its summary.
fn fly(condition: &str, initial: &str, input: Input, fault: &str, seconds: f64) -> FaultSummary {
    let text = format!(
        "name = \"issue-16-{condition}\"\nseed = 5\nduration_s = {seconds}\n[initial]\n{initial}\n\
         [environment]\nturbulence = \"light\"\n\
         [[mission]]\nt_s = 0.0\nheading_deg = 0.0\n[[mission]]\nt_s = 2.0\nheading_deg = 15.0\n\
         [[actuator_fault]]\ninput = \"{}\"\n{fault}\nt_on_s = {T_ON_S}\n",
        input.name()
    );
    let loaded = from_text(&text, "issue-16").unwrap();
    let options = RunOptions {
        skip_reference: true,
        ..RunOptions::default()
    };
    let s = run_scenario(&loaded, &options).unwrap().summary;
    assert!(
        s.false_alarms.is_empty(),
        "{condition}: {:?}",
        s.false_alarms
    );
    s.faults[0].clone()
}

fn relative(value: f64, truth: f64) -> f64 {
    ((value - truth) / truth).abs()
}

/// Every condition's flight of `fault` on `input`: the identifications, or why not.
fn at_every_condition(
    input: Input,
    fault: &str,
    seconds: f64,
    check: impl Fn(&FaultSummary) -> Result<(), String> + Sync,
) {
    let failures: Vec<String> = std::thread::scope(|scope| {
        let handles: Vec<_> = CONDITIONS
            .iter()
            .map(|&(condition, initial)| {
                let check = &check;
                scope.spawn(move || {
                    let f = fly(condition, initial, input, fault, seconds);
                    println!("{condition}: {:?} at {:?} s", f.identified, f.t_identify);
                    check(&f)
                        .err()
                        .map(|e| format!("{condition}: {e} ({:?})", f.identified))
                })
            })
            .collect();
        handles
            .into_iter()
            .filter_map(|h| h.join().unwrap())
            .collect()
    });
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

fn oscillation(f: &FaultSummary, amplitude: f64, hz: f64, clipped: bool) -> Result<(), String> {
    let id = f.identified.as_ref().ok_or("not identified")?;
    if id.fault_type != "oscillatory" {
        return Err(format!("identified {}", id.fault_type));
    }
    let frequency = id.frequency_hz.unwrap_or(0.0);
    if relative(id.value, amplitude) > 0.1 || relative(frequency, hz) > 0.05 {
        return Err(format!("{:.4} rad at {frequency:.3} Hz", id.value));
    }
    if id.clipped != clipped {
        return Err(format!("clipped {}", id.clipped));
    }
    Ok(())
}

/// A runaway still moving at the end of the flight: identified as one with its rate, within
/// `seconds_after_isolation` of its isolation, and never cleared.
fn runaway(f: &FaultSummary, rate: f64, seconds_after_isolation: f64) -> Result<(), String> {
    let id = f.identified.as_ref().ok_or("not identified")?;
    if id.fault_type != "runaway" {
        return Err(format!("identified {}", id.fault_type));
    }
    if relative(id.value, rate) > 0.05 {
        return Err(format!("rate {:.4} deg/s", id.value.to_degrees()));
    }
    let t = f.t_identify.ok_or("no t_identify")? - f.t_isolate.ok_or("not isolated")?;
    if t > seconds_after_isolation {
        return Err(format!("identified {t:.2} s after isolation"));
    }
    if f.t_cleared.is_some() {
        return Err("reported cleared".into());
    }
    Ok(())
}

/// The elevator at 0.7 Hz: amplitude and frequency, not "stuck".
#[test]
fn slow_liquid_elevator_oscillation_has_its_amplitude_and_frequency() {
    let fault = "kind = \"oscillatory\"\nmode = \"liquid\"\namplitude = 0.035\nfrequency_hz = 0.7";
    at_every_condition(Input::ElevatorLeft, fault, 16.0, |f| {
        oscillation(f, 0.035, 0.7, false)
    });
}

/// The bottom of the identification's band, 0.3 Hz, in closed loop: the Goertzel bank names
/// amplitude and frequency about two of its 3.3 s periods after onset (22 s of flight leave it
/// 18 s, five periods).
#[test]
fn elevator_oscillation_at_three_tenths_of_a_hertz_has_its_amplitude_and_frequency() {
    let fault = "kind = \"oscillatory\"\nmode = \"liquid\"\namplitude = 0.02\nfrequency_hz = 0.3";
    at_every_condition(Input::ElevatorLeft, fault, 22.0, |f| {
        oscillation(f, 0.02, 0.3, false)
    });
}

/// A solid oscillation at 5 Hz on an aileron: the surface shakes about neutral whatever its
/// command.
#[test]
fn solid_aileron_oscillation_has_its_amplitude_and_frequency() {
    let fault = "kind = \"oscillatory\"\nmode = \"solid\"\namplitude = 0.02\nfrequency_hz = 5.0";
    at_every_condition(Input::AileronOuterLeft, fault, 12.0, |f| {
        oscillation(f, 0.02, 5.0, false)
    });
}

/// A spoiler oscillating at 1.5 Hz: excluded, it is commanded flat, at its lower stop, so
/// only the upper half-wave shows; its sine is found and the clipping said.
#[test]
fn spoiler_half_wave_against_its_stop_is_clipped_with_its_sine() {
    let fault = "kind = \"oscillatory\"\nmode = \"liquid\"\namplitude = 0.03\nfrequency_hz = 1.5";
    at_every_condition(Input::SpoilerLeft3, fault, 14.0, |f| {
        oscillation(f, 0.03, 1.5, true)
    });
}

/// The stabilizer at 0.2°/s: a runaway with its rate while it moves (it reaches its
/// stop after about 17 s), within 8 s of isolation (at most 5.8 s measured: the 2 s line, the
/// rate's precision, and the screw-jack model's ramp to neutral in the residual).
#[test]
fn slow_stabilizer_runaway_is_a_runaway_with_its_rate() {
    let rate = 0.2f64.to_radians();
    let fault = format!("kind = \"runaway\"\nrate = {rate}");
    at_every_condition(Input::Stabilizer, &fault, 16.0, |f| runaway(f, rate, 8.0));
}

/// An aileron running away at 0.05°/s, the slowest rate the issue asks for: its rate is
/// known to 1.5 % after about 6 s of block means (5.5 to 6 s measured).
#[test]
fn aileron_runaway_at_five_hundredths_of_a_degree_a_second_is_a_runaway() {
    let rate = 0.05f64.to_radians();
    let fault = format!("kind = \"runaway\"\nrate = {rate}");
    at_every_condition(Input::AileronInnerRight, &fault, 24.0, |f| {
        runaway(f, rate, 8.0)
    });
}

/// A disconnected aileron floats near zero deflection whatever it is commanded: disconnected,
/// not a runaway.
#[test]
fn disconnected_aileron_is_disconnected_not_a_runaway() {
    at_every_condition(
        Input::AileronInnerLeft,
        "kind = \"disconnected\"",
        16.0,
        |f| {
            let id = f.identified.as_ref().ok_or("not identified")?;
            if id.fault_type != "disconnected" {
                return Err(format!("identified {}", id.fault_type));
            }
            if id.value.abs() > 0.15 {
                return Err(format!("floating at {:.2} deg", id.value.to_degrees()));
            }
            Ok(())
        },
    );
}
