//! The damage monitor on a synthetic aircraft whose moments are exactly the on-board model's:
//! ω̇ = I⁻¹(Σ_j k_j·s_j·δ_j·q·S·l + M_bare(α, β, ω) − ω × I·ω), so every estimate has a true
//! value to be checked against.

#![allow(clippy::indexing_slicing, clippy::arithmetic_side_effects)]

use super::*;
use crate::control::effectiveness::FlightCondition;
use crate::fdd::test_noise::Noise;

const TS: f32 = 0.01;

struct Flight {
    condition: FlightCondition,
    b: Effectiveness,
    rates: [f32; 3],
    /// Each input's effectiveness factor in the synthetic aircraft.
    factor: PerInput<f32>,
    noise: Noise,
}

impl Flight {
    fn cruise(factor: PerInput<f32>) -> Flight {
        let Ok(condition) = FlightCondition::from_air_data(0.65, 6_096.0, 205.0) else {
            panic!("cruise is in the envelope");
        };
        Flight {
            condition,
            b: Effectiveness::at(&condition),
            rates: [0.0; 3],
            factor,
            noise: Noise(0x5eed),
        }
    }

    /// The surfaces at `t`: ailerons against each other at 0.4 Hz, elevators together at
    /// 0.25 Hz, the rudder at 0.3 Hz, each about a fifth of its travel; spoilers flat. With
    /// `apart`, the inboard ailerons move at 0.7 Hz instead, as a distribution moves them
    /// once the outboard ones saturate.
    fn positions(t: f32, apart: bool) -> PerInput<f32> {
        let tau = 2.0 * core::f32::consts::PI;
        let roll = 0.08 * libm::sinf(tau * 0.4 * t);
        let inner = if apart {
            0.08 * libm::sinf(tau * 0.7 * t)
        } else {
            roll
        };
        let pitch = 0.07 * libm::sinf(tau * 0.25 * t);
        let yaw = 0.06 * libm::sinf(tau * 0.3 * t + 1.0);
        PerInput::from_fn(|input| match input {
            Input::AileronOuterLeft => roll,
            Input::AileronOuterRight => -roll,
            Input::AileronInnerLeft => inner,
            Input::AileronInnerRight => -inner,
            Input::ElevatorLeft | Input::ElevatorRight => pitch,
            Input::Rudder => yaw,
            _ => 0.0,
        })
    }

    /// One step of the synthetic aircraft at the positions, by Euler; returns the measured
    /// rates (gyro noise 2e-4 rad/s).
    fn step(&mut self, positions: &PerInput<f32>) -> [f32; 3] {
        let cn_da = Derivatives::at_mach(self.condition.mach).cn_da;
        let unit = signature::coefficient_unit_nm(self.condition.dynamic_pressure_pa);
        let mut moment = aero_moments_nm(&self.condition, 0.0, 0.0, self.rates);
        for input in Input::ALL {
            let s = signature::signature(&self.b, cn_da, input);
            for a in 0..3 {
                moment[a] += self.factor[input] * s[a] * positions[input] * unit[a];
            }
        }
        let w_dot = INERTIA_747.acceleration(self.rates, moment);
        for (w, d) in self.rates.iter_mut().zip(w_dot) {
            *w += d * TS;
        }
        let mut measured = self.rates;
        for w in measured.iter_mut() {
            *w += self.noise.next(2e-4);
        }
        measured
    }
}

fn fly(factor: PerInput<f32>, seconds: f32, apart: bool) -> DamageMonitor {
    let Ok(mut monitor) = DamageMonitor::new(&DamageConfig::standard(), TS) else {
        panic!("the standard monitor is valid");
    };
    let mut flight = Flight::cruise(factor);
    let travel = PerInput::from_fn(|input| {
        let spec = input.actuator();
        (spec.min, spec.max)
    });
    let faulty = PerInput::splat(false);
    for k in 0..(seconds / TS) as u64 {
        let t = k as f32 * TS;
        let positions = Flight::positions(t, apart);
        let rates = flight.step(&positions);
        monitor.update(
            Instant::of_step(k, 10_000),
            &DamageInputs {
                condition: &flight.condition,
                effectiveness: &flight.b,
                alpha_rad: 0.0,
                beta_rad: 0.0,
                rates_rad_s: rates,
                positions: &positions,
                faulty: &faulty,
                travel: &travel,
            },
        );
    }
    monitor
}

fn group(monitor: &DamageMonitor, g: SurfaceGroup) -> GroupStatus {
    monitor.groups()[g.index()]
}

#[test]
fn a_healthy_aircraft_shows_every_moved_group_whole_and_nothing_damaged() {
    let monitor = fly(PerInput::splat(1.0), 20.0, true);
    for g in [
        SurfaceGroup::AileronOuterLeft,
        SurfaceGroup::AileronInnerRight,
        SurfaceGroup::ElevatorLeft,
        SurfaceGroup::Rudder,
    ] {
        let status = group(&monitor, g);
        assert!(
            (status.factor - 1.0).abs() < 0.05,
            "{}: {status:?}",
            g.name()
        );
        assert!(status.excitation > 0.03, "{}: {status:?}", g.name());
    }
    // The spoilers never moved: no estimate, no excitation, no verdict.
    let spoilers = group(&monitor, SurfaceGroup::SpoilersLeft);
    assert!(spoilers.excitation == 0.0 && spoilers.identified.is_none());
    assert!(monitor
        .groups()
        .iter()
        .all(|g| g.state == HealthState::Healthy));
    assert!(!monitor.unexplained() && monitor.decision() == 0);
}

#[test]
fn each_damaged_group_is_isolated_with_its_factor_and_no_other_is_declared() {
    for (input, g, k) in [
        (Input::AileronOuterLeft, SurfaceGroup::AileronOuterLeft, 0.2),
        (Input::ElevatorRight, SurfaceGroup::ElevatorRight, 0.4),
        (Input::Rudder, SurfaceGroup::Rudder, 0.5),
    ] {
        let mut factor = PerInput::splat(1.0);
        factor[input] = k;
        // Settling (5 s) and two periods of the slowest motion.
        let monitor = fly(factor, 14.0, true);
        let status = group(&monitor, g);

        assert_eq!(
            status.state,
            HealthState::Identified,
            "{}: {status:?}",
            g.name()
        );
        let identified = status.identified.unwrap_or(f32::NAN);
        assert!(
            (identified - k).abs() < 0.05,
            "{}: {identified} for {k}",
            g.name()
        );
        for other in monitor.groups().iter().filter(|o| o.group != g) {
            assert!(
                other.identified.is_none(),
                "{}: {other:?}",
                other.group.name()
            );
        }
    }
}

#[test]
fn surfaces_that_move_alike_are_reported_unexplained_not_guessed() {
    // The outboard and inboard ailerons of a side moved as one: their signatures differ only
    // in the pitch their lift makes per roll (cos 0.98 apart), and the fit cannot tell which
    // lost its effect. Both are detected, none is declared, and after 2 s the monitor says
    // the indication is unexplained.
    let mut factor = PerInput::splat(1.0);
    factor[Input::AileronOuterLeft] = 0.2;
    let monitor = fly(factor, 14.0, false);
    let outer = group(&monitor, SurfaceGroup::AileronOuterLeft);
    let inner = group(&monitor, SurfaceGroup::AileronInnerLeft);
    assert_eq!(
        (outer.state, inner.state),
        (HealthState::Detected, HealthState::Detected)
    );
    // The outboard aileron's own fit has its factor, though it cannot be told apart.
    assert!((outer.factor - 0.2).abs() < 0.05, "{outer:?}");
    assert!(monitor.groups().iter().all(|g| g.identified.is_none()));
    assert!(monitor.unexplained());
}

#[test]
fn a_loss_both_sides_share_is_the_models_error_and_not_damage() {
    // Every aileron at 0.6: the on-board model's roll effectiveness is 40 % high, which no
    // single surface explains against its mirror.
    let mut factor = PerInput::splat(1.0);
    for input in [
        Input::AileronOuterLeft,
        Input::AileronOuterRight,
        Input::AileronInnerLeft,
        Input::AileronInnerRight,
    ] {
        factor[input] = 0.6;
    }
    let monitor = fly(factor, 20.0, true);
    assert!(monitor.groups().iter().all(|g| g.identified.is_none()));
}

#[test]
fn garbage_holds_the_monitor_and_never_panics() {
    let Ok(mut monitor) = DamageMonitor::new(&DamageConfig::standard(), TS) else {
        panic!("the standard monitor is valid");
    };
    let flight = Flight::cruise(PerInput::splat(1.0));
    let travel = PerInput::splat((-0.3, 0.3));
    let faulty = PerInput::splat(false);
    let mut noise = Noise(7);
    for k in 0..2_000_u64 {
        let bits = || f32::from_bits((k as u32).wrapping_mul(2_654_435_761));
        let positions = PerInput::from_fn(|_| bits());
        monitor.update(
            Instant::of_step(k, 10_000),
            &DamageInputs {
                condition: &flight.condition,
                effectiveness: &flight.b,
                alpha_rad: noise.next(1.0),
                beta_rad: bits(),
                rates_rad_s: [bits(), noise.next(1e3), f32::NAN],
                positions: &positions,
                faulty: &faulty,
                travel: &travel,
            },
        );
        for g in monitor.groups() {
            assert!(g.identified.is_none_or(|f| (0.0..=1.0).contains(&f)));
        }
    }
    // Bad configurations are refused, not run.
    for bad in [
        DamageConfig {
            low_pass_hz: 30.0,
            ..DamageConfig::standard()
        },
        DamageConfig {
            factor_threshold: 1.2,
            ..DamageConfig::standard()
        },
        DamageConfig {
            window_s: f32::NAN,
            ..DamageConfig::standard()
        },
    ] {
        assert!(DamageMonitor::new(&bad, TS).is_err());
    }
}
