//! Issue 16 item 2: oscillations were found only by the energy evaluator, so one too small for
//! its threshold went unseen whatever its frequency, and a liquid oscillatory failure kept
//! shaking the aircraft after exclusion since nothing passivated the actuator. The
//! oscillatory-failure monitor counts the residual's oscillations: one below the energy
//! evaluator's threshold is detected within 3 periods from 0.5 to 15 Hz in closed loop, and an
//! oscillating surface is passivated once identified: its actuator goes to its damping mode
//! and the surface stops shaking.

use std::path::Path;

use fcc::inputs::Input;
use ftc_host::sim::{run_scenario, RunOptions};
use ftc_scenario::from_text;
use ftc_tests::FLIGHT_CONDITIONS as CONDITIONS;

const T_ON_S: f64 = 4.0;

fn scenario(
    name: &str,
    initial: &str,
    input: Input,
    amplitude: f64,
    hz: f64,
    seconds: f64,
) -> String {
    at_rate(name, 100, initial, input, amplitude, hz, seconds)
}

/// As [`scenario`], with the FCC at `rate_hz`.
fn at_rate(
    name: &str,
    rate_hz: u32,
    initial: &str,
    input: Input,
    amplitude: f64,
    hz: f64,
    seconds: f64,
) -> String {
    format!(
        "name = \"{name}\"\nseed = 11\nduration_s = {seconds}\nfcc_rate_hz = {rate_hz}\n\
         [initial]\n{initial}\n\
         [environment]\nturbulence = \"light\"\n\
         [[mission]]\nt_s = 0.0\nheading_deg = 0.0\n[[mission]]\nt_s = 2.0\nheading_deg = 10.0\n\
         [[actuator_fault]]\ninput = \"{}\"\nkind = \"oscillatory\"\nmode = \"liquid\"\n\
         amplitude = {amplitude}\nfrequency_hz = {hz}\nt_on_s = {T_ON_S}\n",
        input.name()
    )
}

/// 0.003 rad (0.17°): its mean square over the energy evaluator's 0.5 s window, 2.3·10⁻⁶ rad²·s,
/// is below the 4·10⁻⁶ threshold, so the counter alone can find it; the samples nearest its
/// crests (within cos(π·15/100) = 0.89 at 15 Hz) clear the monitor's 0.1° by three σ of noise.
/// At 0.5, 2, 8 and 15 Hz, at three flight conditions.
#[test]
fn an_oscillation_below_the_energy_threshold_is_detected_within_three_periods() {
    fly_in_two_threads(&at_every_condition(
        Input::AileronOuterLeft,
        0.003,
        &[0.5, 2.0, 8.0, 15.0],
    ));
}

/// A spoiler retracted against its stop oscillates only above it: half-waves, max(0, a·sin).
/// The left spoilers stay retracted in the right turn the flights make. 0.0055 rad (0.32°):
/// the half-wave's mean square over the energy evaluator's 0.5 s window, a²/4·0.5 s =
/// 3.8·10⁻⁶ rad²·s, is below the 4·10⁻⁶ threshold; about the envelope's midline its lobes are
/// ±a/2, whose samples nearest the crests clear the monitor's 0.1° by three σ up to 15 Hz.
#[test]
fn a_spoiler_oscillating_against_its_stop_is_detected_within_three_periods() {
    fly_in_two_threads(&at_every_condition(
        Input::SpoilerLeft3,
        0.0055,
        &[0.7, 2.0, 8.0, 15.0],
    ));
}

/// The small aileron oscillation at FCC rates of 50 and 200 Hz (the monitor's band is 0.5 Hz
/// to 15 Hz or 0.45 of the rate), at cruise. The position sensors sample at 100 Hz whatever
/// the FCC's rate (`ftc_host::plant::sensors`), so the samples nearest a crest are within
/// cos(π f / f_s) of it for f_s the lower of the two rates: the amplitude is 0.003 rad
/// scaled by that, as the monitor's threshold must be reached by samples.
#[test]
fn the_monitor_detects_within_three_periods_at_other_fcc_rates() {
    let (condition, initial) = CONDITIONS[0];
    let cases: Vec<Case> = [
        (50, 0.5),
        (50, 8.0),
        (50, 15.0),
        (200, 0.5),
        (200, 8.0),
        (200, 15.0),
    ]
    .into_iter()
    .map(|(rate_hz, hz)| {
        let sampled_hz = f64::from(rate_hz).min(100.0);
        Case {
            rate_hz,
            input: Input::AileronOuterLeft,
            amplitude: 0.003 / (std::f64::consts::PI * hz / sampled_hz).cos(),
            hz,
            condition,
            initial,
        }
    })
    .collect();
    fly_in_two_threads(&cases);
}

/// One flight of a small oscillation.
#[derive(Clone, Copy)]
struct Case {
    rate_hz: u32,
    input: Input,
    amplitude: f64,
    hz: f64,
    condition: &'static str,
    initial: &'static str,
}

/// `input` oscillating by `amplitude` at each of `frequencies`, at every flight condition,
/// with the FCC at 100 Hz.
fn at_every_condition(input: Input, amplitude: f64, frequencies: &[f64]) -> Vec<Case> {
    frequencies
        .iter()
        .flat_map(|&hz| {
            CONDITIONS.iter().map(move |&(condition, initial)| Case {
                rate_hz: 100,
                input,
                amplitude,
                hz,
                condition,
                initial,
            })
        })
        .collect()
}

/// Flies `cases` on two threads; fails with every case that failed.
fn fly_in_two_threads(cases: &[Case]) {
    let failures: Vec<String> = std::thread::scope(|scope| {
        let handles: Vec<_> = cases
            .chunks(cases.len().div_ceil(2))
            .map(|chunk| scope.spawn(move || chunk.iter().flat_map(small).collect::<Vec<_>>()))
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().unwrap())
            .collect()
    });
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// One flight of `case`: what failed, if anything.
fn small(case: &Case) -> Vec<String> {
    let Case {
        rate_hz,
        input,
        amplitude,
        hz,
        condition,
        initial,
    } = *case;
    let seconds = T_ON_S + 3.0 / hz + 2.0;
    let text = at_rate("ofc-small", rate_hz, initial, input, amplitude, hz, seconds);
    let loaded = from_text(&text, "ofc-small").unwrap();
    let options = RunOptions {
        skip_reference: true,
        ..RunOptions::default()
    };
    let s = run_scenario(&loaded, &options).unwrap().summary;
    let f = &s.faults[0];
    let periods = f.t_detect.map(|t| (t - f.t_on) * hz);
    let case = format!("{} at {condition}, {hz} Hz, FCC {rate_hz} Hz", input.name());
    println!("{case}: detected after {periods:?} periods");
    let mut failures = Vec::new();
    if periods.is_none_or(|p| p > 3.0) {
        failures.push(format!("{case}: detected after {periods:?} periods"));
    }
    if f.t_isolate.is_none() {
        failures.push(format!("{case}: not isolated"));
    }
    if !s.false_alarms.is_empty() {
        failures.push(format!("{case}: {:?}", s.false_alarms));
    }
    failures
}

/// The log's columns `names`, as numbers, with the time.
fn columns(log: &Path, names: &[&str]) -> Vec<Vec<f64>> {
    let text = std::fs::read_to_string(log).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let at: Vec<usize> = std::iter::once("t")
        .chain(names.iter().copied())
        .map(|n| header.iter().position(|h| *h == n).unwrap())
        .collect();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    at.iter()
        .map(|&k| rows.iter().map(|r| r[k].parse().unwrap()).collect())
        .collect()
}

/// The RMS of `values` about their moving mean over one period of the 2 Hz fault (50 samples
/// at 100 Hz): the shaking, without the slow motion of the flight.
fn shaking(values: impl Iterator<Item = f64>) -> f64 {
    let v: Vec<f64> = values.collect();
    let period = 50;
    let deviations: Vec<f64> = v
        .windows(period + 1)
        .map(|w| w[period / 2] - w.iter().sum::<f64>() / w.len() as f64)
        .collect();
    (deviations.iter().map(|d| d * d).sum::<f64>() / deviations.len() as f64).sqrt()
}

/// A liquid 2° oscillation of an elevator at 2 Hz: identified, then passivated; from a second
/// after identification the surface no longer shakes (its RMS about its moving mean a
/// twentieth of what it was: what is left is its float angle following α in the turbulence)
/// and neither does the pitch rate (a tenth of what it was).
#[test]
fn a_passivated_elevator_stops_shaking_the_aircraft() {
    let initial = "altitude_m = 3000.0\nairspeed_mps = 150.0";
    let text = scenario(
        "ofc-passivation",
        initial,
        Input::ElevatorLeft,
        0.035,
        2.0,
        14.0,
    );
    let loaded = from_text(&text, "ofc-passivation").unwrap();
    let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join("issue-16-ofc-passivation");
    let options = RunOptions {
        skip_reference: true,
        out: Some(out.clone()),
        ..RunOptions::default()
    };
    let s = run_scenario(&loaded, &options).unwrap().summary;
    let f = &s.faults[0];
    let identified = f.t_identify.expect("identified");
    assert_eq!(f.identified.as_ref().unwrap().fault_type, "oscillatory");
    assert!(f.t_cleared.is_none(), "a passivated surface stays excluded");
    let c = columns(&out.join("log.csv"), &["elevator_left.u_ac", "q_deg_s"]);
    let window = |from: f64, to: f64, column: usize| {
        c[0].iter()
            .zip(&c[column])
            .filter(move |(t, _)| (from..to).contains(*t))
            .map(|(_, v)| *v)
    };
    let before = shaking(window(T_ON_S + 0.5, identified, 1)).to_degrees();
    let after = shaking(window(identified + 1.0, 14.0, 1)).to_degrees();
    assert!(before > 1.0, "{before} deg while it shook");
    assert!(
        after < before / 20.0,
        "{after} deg after passivation, {before} before"
    );
    println!("elevator shaking {before:.3} deg, then {after:.4} deg");
    let q_shaking = shaking(window(T_ON_S + 0.5, identified, 2));
    let q_after = shaking(window(identified + 2.0, 14.0, 2));
    println!("pitch rate shaking {q_shaking:.4} deg/s, then {q_after:.4} deg/s");
    assert!(
        q_after < 0.1 * q_shaking,
        "pitch rate spread {q_after} deg/s after, {q_shaking} before"
    );
}
