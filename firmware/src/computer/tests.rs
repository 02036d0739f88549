//! The computer's tests: the rate's validation, stale and garbage inputs, the architectures.
use super::*;
use crate::control::autopilot::{ModeSelection, PilotInputs};
use crate::inputs::ACTUATORS;
use crate::io::Measurements;

fn cruise_inputs() -> FccInputs {
    // The throttles at 0.6, every surface at zero.
    let positions = crate::control::distribution::tests::trimmed_start();
    FccInputs {
        measurements: Measurements {
            body_rates_rad_s: [0.0; 3],
            specific_force_mps2: [0.0, 0.0, -9.81],
            attitude_rad: [0.0, 0.04, 1.0],
            true_airspeed_mps: 205.0,
            calibrated_airspeed_mps: 150.0,
            mach: 0.65,
            altitude_m: 6_096.0,
            vertical_speed_mps: 0.0,
            alpha_rad: 0.04,
            beta_rad: 0.0,
            actuator_positions: positions,
        },
        pilot: PilotInputs {
            throttle_levers: [0.6, 0.6],
            ..PilotInputs::default()
        },
        modes: ModeSelection::default(),
    }
}

#[test]
fn the_rate_is_validated_from_50_to_400_hz() {
    for rate in [50, 100, 400] {
        assert!(
            FlightControlComputer::new(&FccConfig::standard(rate)).is_ok(),
            "{rate}"
        );
    }
    for rate in [0, 49, 401] {
        let result = FlightControlComputer::new(&FccConfig::standard(rate)).map(|_| ());
        assert!(result.is_err(), "{rate}");
    }
    let mut config = FccConfig::standard(100);
    config.rate_hz = 200;
    assert_eq!(
        FlightControlComputer::new(&config).map(|_| ()),
        Err(FccConfigError::FddSampleTime)
    );
}

#[test]
fn stale_data_is_held_then_degrades_and_garbage_never_panics() {
    let Ok(mut fcc) = FlightControlComputer::new(&FccConfig::default()) else {
        return;
    };
    let good = cruise_inputs();
    let mut k = 0_u64;
    let mut step = |fcc: &mut FlightControlComputer, inputs: &FccInputs| {
        k += 1;
        *fcc.step(Instant::of_step(k, 10_000), inputs)
    };
    for _ in 0..50 {
        assert!(!step(&mut fcc, &good).status.degraded);
    }
    // Rates lost: flown on their estimate from the attitude, never degraded.
    let mut lost = good;
    lost.measurements.body_rates_rad_s = [f32::NAN; 3];
    for _ in 1..=25_u32 {
        let out = step(&mut fcc, &lost);
        assert_eq!(out.status.quality.rates.stale_cycles, 0);
        assert_eq!(out.status.quality.synthetic, 0b111);
        assert!(!out.status.degraded);
    }
    assert!(!step(&mut fcc, &good).status.degraded);
    // Rates and attitude lost: no source of either is left; held for max_stale_cycles (20
    // at 100 Hz), then degraded.
    lost.measurements.attitude_rad = [f32::NAN; 3];
    for n in 1..=25_u32 {
        let out = step(&mut fcc, &lost);
        assert_eq!(out.status.quality.rates.stale_cycles, n);
        assert_eq!(out.status.degraded, n > 20, "{n}");
        assert!(out.commands.iter().all(|u| u.is_finite()));
    }
    assert!(!step(&mut fcc, &good).status.degraded);
    // Random bit patterns in every field, a xorshift so the test is reproducible.
    let mut seed = 0x9e37_79b9_u32;
    let mut random = || {
        seed ^= seed << 13;
        seed ^= seed >> 17;
        seed ^= seed << 5;
        f32::from_bits(seed)
    };
    for _ in 0..2_000 {
        let mut garbage = good;
        let m = &mut garbage.measurements;
        for v in m
            .body_rates_rad_s
            .iter_mut()
            .chain(m.attitude_rad.iter_mut())
        {
            *v = random();
        }
        for v in m.actuator_positions.iter_mut() {
            *v = random();
        }
        m.mach = random();
        m.true_airspeed_mps = random();
        garbage.pilot.stick_roll = random();
        garbage.pilot.throttle_levers = [random(), random()];
        let out = step(&mut fcc, &garbage);
        for (u, spec) in out.commands.iter().zip(ACTUATORS.iter()) {
            assert!(u.is_finite() && *u >= spec.min && *u <= spec.max);
        }
    }
}

#[test]
fn the_default_architecture_is_the_pseudo_inverse_and_ndi_and_wls_flies_the_same_cruise() {
    use crate::control::distribution::Allocator;
    let standard = FccConfig::default();
    assert_eq!(standard.allocation, Allocator::Redistributed);
    assert_eq!(standard.inner_loop, InnerLoop::Ndi);
    let wls = FccConfig {
        allocation: Allocator::Wls,
        ..FccConfig::default()
    };
    let (Ok(mut a), Ok(mut b)) = (
        FlightControlComputer::new(&standard),
        FlightControlComputer::new(&wls),
    ) else {
        panic!("refused");
    };
    let inputs = cruise_inputs();
    for k in 1..=100_u64 {
        let now = Instant::of_step(k, 10_000);
        let (x, y) = (*a.step(now, &inputs), *b.step(now, &inputs));
        assert!(!y.status.degraded && y.status.passes >= 1);
        // The open-loop inputs drive the pitch demand past the elevators (the integrator
        // grows while the rate never follows): both leave the same roll and pitch unmet to
        // 1e-3 of the demand, or WLS less (in the first cycles it takes some pitch from the
        // engines below the centre of gravity while the elevators are at their rate limit).
        let scale = y.status.demand.pitch_nm.abs().max(1e5);
        for (wls, pseudo) in [
            (y.status.unmet.roll_nm, x.status.unmet.roll_nm),
            (y.status.unmet.pitch_nm, x.status.unmet.pitch_nm),
        ] {
            assert!(
                wls.abs() <= pseudo.abs() + 1e-3 * scale,
                "cycle {k}: {wls} vs {pseudo}"
            );
        }
        assert!(x.commands.iter().all(|u| u.is_finite()));
    }
}

#[test]
fn the_direct_law_sends_the_stick_to_the_surfaces_and_the_levers_to_the_engines() {
    let config = FccConfig {
        inner_loop: InnerLoop::Direct,
        ..FccConfig::default()
    };
    let Ok(mut fcc) = FlightControlComputer::new(&config) else {
        panic!("refused");
    };
    let mut inputs = cruise_inputs();
    inputs.measurements.actuator_positions[Input::ElevatorLeft] = -0.03;
    inputs.measurements.actuator_positions[Input::ElevatorRight] = -0.03;
    // The autopilot asks for an airspeed: the direct law has no autothrottle.
    inputs.modes.thrust = ThrustMode::AirspeedHold {
        airspeed_mps: 170.0,
    };
    inputs.pilot.throttle_levers = [0.55, 0.65];
    inputs.pilot.stick_roll = 1.0;
    // The measured positions stay where they were (an open-loop test): within a few cycles the
    // monitoring finds the ailerons not following; until then each takes the stick's
    // deflection, and after, an excluded one is left at neutral.
    let mut out = *fcc.outputs();
    for k in 1..=60_u64 {
        out = *fcc.step(Instant::of_step(k, 10_000), &inputs);
        assert!(!out.status.degraded);
        if k <= 1 {
            assert_eq!(out.commands[Input::AileronInnerLeft], 15.0_f32.to_radians());
            assert_eq!(
                out.commands[Input::AileronInnerRight],
                -15.0_f32.to_radians()
            );
        }
        // Trimmed where the elevators were at engagement, whatever the rates say.
        assert_eq!(out.commands[Input::ElevatorLeft], -0.03);
        assert_eq!(out.commands[Input::Throttle1], 0.55);
        assert_eq!(out.commands[Input::Throttle4], 0.65);
        assert_eq!(out.status.demand, VirtualCommands::default());
    }
    let mut excluded = 0;
    for input in [Input::AileronInnerLeft, Input::AileronInnerRight] {
        if out.status.reconfiguration[input].stage
            == crate::control::reconfiguration::Stage::Excluded
        {
            assert_eq!(out.commands[input], 0.0, "{}", input.name());
            excluded += 1;
        }
    }
    assert!(excluded > 0);
}

#[test]
fn with_the_autothrottle_switched_off_the_normal_law_follows_the_levers() {
    let run = |autothrottle: bool| {
        let config = FccConfig {
            autothrottle,
            ..FccConfig::default()
        };
        let Ok(mut fcc) = FlightControlComputer::new(&config) else {
            panic!("refused");
        };
        let mut inputs = cruise_inputs();
        // 20 m/s below the target: the autothrottle would open the throttles.
        inputs.modes.thrust = ThrustMode::AirspeedHold {
            airspeed_mps: 170.0,
        };
        let mut last = *fcc.outputs();
        for k in 1..=100_u64 {
            last = *fcc.step(Instant::of_step(k, 10_000), &inputs);
        }
        last.status.demand.throttle_left
    };
    assert_eq!(run(false), 0.6);
    assert!(run(true) > 0.65, "{}", run(true));
}
