//! The recorded input sequence that the Cortex-M build (`firmware/mps2`) replays, and the
//! host side of the bit-for-bit comparison.
//!
//! The recording is 4 s of closed-loop inputs at 100 Hz: the FCC flies the on-board
//! rotational model with first-order rate-limited actuators (eq. 7–8), the pilot rolls right
//! and pulls, and the left inner aileron sticks at t = 1.2 s. `REGENERATE_RECORDING=1 cargo
//! test -p fcc --test replay` rewrites `mps2/recording.bin` and `mps2/expected-digest.txt`.

// A test: a failed step is meant to stop it, and indexing a fixed recording is plain.
#![allow(
    clippy::panic,
    clippy::indexing_slicing,
    clippy::arithmetic_side_effects
)]

use fcc::control::autopilot::{ModeSelection, PilotInputs};
use fcc::control::effectiveness::{aero_moments_nm, Effectiveness, FlightCondition, INERTIA_747};
use fcc::control::reconfiguration::Stage;
use fcc::inputs::{Input, PerInput, ACTUATORS};
use fcc::io::Measurements;
use fcc::replay::{OutputDigest, Record, RECORD_BYTES};
use fcc::time::Instant;
use fcc::{FccConfig, FccInputs, FlightControlComputer};
use std::path::PathBuf;

const RATE_HZ: u32 = 100;
const CYCLES: u64 = 400;
const STUCK: Input = Input::AileronInnerLeft;
const STUCK_AT_S: f32 = 1.2;

fn mps2_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("mps2")
}

fn fcc() -> FlightControlComputer {
    match FlightControlComputer::new(&FccConfig::standard(RATE_HZ)) {
        Ok(fcc) => fcc,
        Err(e) => panic!("standard configuration refused: {e:?}"),
    }
}

fn pilot_at(t: f32) -> PilotInputs {
    PilotInputs {
        stick_roll: if (0.5..1.5).contains(&t) { 0.5 } else { 0.0 },
        stick_pitch: if (2.2..2.8).contains(&t) { 0.4 } else { 0.0 },
        pedals: 0.0,
        throttle_levers: [0.6, 0.6],
        speed_brake_lever: 0.0,
    }
}

/// Flies the FCC in closed loop and returns the recording.
fn closed_loop_recording() -> Vec<u8> {
    let mut fcc = fcc();
    let (mach, altitude, tas, cas, alpha) = (0.65_f32, 6_096.0_f32, 205.0_f32, 150.0_f32, 0.04_f32);
    let condition =
        FlightCondition::from_air_data(mach, altitude, tas).unwrap_or_else(|e| panic!("{e:?}"));
    let b = Effectiveness::at(&condition);
    let mut w = [0.0_f32; 3];
    let mut att = [0.0_f32, alpha, 1.0];
    let mut beta = 0.0_f32;
    let mut h = altitude;
    let mut x = PerInput::splat(0.0_f32);
    for input in [
        Input::Throttle1,
        Input::Throttle2,
        Input::Throttle3,
        Input::Throttle4,
    ] {
        x[input] = 0.6;
    }
    let mut out = Vec::with_capacity(CYCLES as usize * RECORD_BYTES);
    let sub = 10;
    let ts = 1.0 / RATE_HZ as f32;
    let dt = ts / sub as f32;
    for k in 0..CYCLES {
        let t = k as f32 * ts;
        let vs = tas * libm::sinf(att[1] - alpha);
        let inputs = FccInputs {
            measurements: Measurements {
                body_rates_rad_s: w,
                specific_force_mps2: [0.0, 0.0, -9.81],
                attitude_rad: att,
                true_airspeed_mps: tas,
                calibrated_airspeed_mps: cas,
                mach,
                altitude_m: h,
                vertical_speed_mps: vs,
                alpha_rad: alpha,
                beta_rad: beta,
                actuator_positions: x,
            },
            pilot: pilot_at(t),
            modes: ModeSelection::default(),
        };
        let mut bytes = [0_u8; RECORD_BYTES];
        assert!(Record { inputs }.encode(&mut bytes));
        out.extend_from_slice(&bytes);
        let commands = fcc.step(Instant::of_step(k, 10_000), &inputs).commands;
        for _ in 0..sub {
            for (i, (xi, (u, spec))) in x
                .iter_mut()
                .zip(commands.iter().zip(ACTUATORS.iter()))
                .enumerate()
            {
                if i == STUCK.index() && t >= STUCK_AT_S {
                    continue;
                }
                let u = u.clamp(spec.min, spec.max);
                let rate = ((u - *xi) / spec.tau_s).clamp(-spec.rate_max, spec.rate_max);
                *xi += rate * dt;
            }
            let control = b.to_physical(b.apply(&x));
            let aero = aero_moments_nm(&condition, alpha, beta, w);
            let m = [
                aero[0] + control[0],
                aero[1] + control[1],
                aero[2] + control[2],
            ];
            let w_dot = INERTIA_747.acceleration(w, m);
            let [p, q, r] = w;
            let (phi, theta) = (att[0], att[1]);
            let phi_dot = p + (q * libm::sinf(phi) + r * libm::cosf(phi)) * libm::tanf(theta);
            let theta_dot = q * libm::cosf(phi) - r * libm::sinf(phi);
            let psi_dot = (q * libm::sinf(phi) + r * libm::cosf(phi)) / libm::cosf(theta);
            let beta_dot = p * libm::sinf(alpha) - r * libm::cosf(alpha)
                + 9.81 * libm::sinf(phi) * libm::cosf(theta) / tas;
            for (wi, d) in w.iter_mut().zip(w_dot) {
                *wi += d * dt;
            }
            att = [
                phi + phi_dot * dt,
                theta + theta_dot * dt,
                att[2] + psi_dot * dt,
            ];
            beta += beta_dot * dt;
            h += vs * dt;
        }
    }
    out
}

/// Replays a recording through a fresh FCC and digests every cycle's outputs.
fn replay(recording: &[u8]) -> (u64, FlightControlComputer) {
    let mut fcc = fcc();
    let mut digest = OutputDigest::default();
    for (k, chunk) in recording.chunks_exact(RECORD_BYTES).enumerate() {
        let record = Record::decode(chunk).unwrap_or_else(|| panic!("record {k}"));
        digest.add(fcc.step(Instant::of_step(k as u64, 10_000), &record.inputs));
    }
    (digest.value(), fcc)
}

#[test]
fn recording_is_the_closed_loop_flight_and_replays_to_the_stored_digest() {
    let recording = closed_loop_recording();
    let (digest, fcc) = replay(&recording);
    let text = format!("{digest:#018x}\n");
    if std::env::var_os("REGENERATE_RECORDING").is_some() {
        std::fs::write(mps2_dir().join("recording.bin"), &recording)
            .unwrap_or_else(|e| panic!("{e}"));
        std::fs::write(mps2_dir().join("expected-digest.txt"), &text)
            .unwrap_or_else(|e| panic!("{e}"));
    }
    let stored = std::fs::read(mps2_dir().join("recording.bin")).unwrap_or_default();
    assert!(
        stored == recording,
        "mps2/recording.bin is not what the generator produces"
    );
    let expected =
        std::fs::read_to_string(mps2_dir().join("expected-digest.txt")).unwrap_or_default();
    println!("fcc replay digest: {digest:#018x}");
    assert_eq!(
        expected, text,
        "host digest differs from mps2/expected-digest.txt"
    );

    // The fault was isolated and the aileron reconfigured, with its times recorded.
    let status = fcc.outputs().status;
    let channel = status.reconfiguration[STUCK];
    assert!(
        matches!(channel.stage, Stage::Excluded | Stage::Compensated),
        "{channel:?}"
    );
    let excluded = channel
        .excluded_at
        .map(|t| t.as_secs_f64())
        .unwrap_or(f64::NAN);
    assert!(
        excluded > f64::from(STUCK_AT_S) && excluded < 3.0,
        "{excluded}"
    );
    assert_eq!(fcc.outputs().commands[STUCK], 0.0);
    assert!(!status.degraded);
}
