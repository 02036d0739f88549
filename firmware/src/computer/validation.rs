//! Input validation, the first step of every cycle: each measurement group (rates, attitude,
//! air data, actuator positions) is checked for NaN and range, and the pilot's inputs and
//! modes for NaN. A bad group holds its last good value and counts how long it has been bad
//! ([`Freshness`]), so that the computer can degrade once one is stale past its limit; a bad
//! mode selection keeps the last good one. Nothing here can fail or panic: whatever bits
//! arrive, the values the rest of the cycle reads are finite or the documented initial NaN of
//! air data never received.

use crate::control::autopilot::{LateralMode, LongitudinalMode, ModeSelection, ThrustMode};
use crate::control::effectiveness::FlightCondition;
use crate::inputs::{PerInput, ACTUATORS};
use crate::io::{FccInputs, Freshness, InputQuality, Measurements};

/// The last good value of each measurement group.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct GoodValues {
    /// Body rates p, q, r (rad/s).
    pub(super) rates: [f32; 3],
    /// Attitude φ, θ, ψ (rad).
    pub(super) attitude: [f32; 3],
    /// The air data.
    pub(super) air: AirData,
    /// Actuator positions (rad, throttles as N1 fraction).
    pub(super) positions: PerInput<f32>,
}

/// The air data group, validated together.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct AirData {
    /// True airspeed (m/s).
    pub(super) tas: f32,
    /// Calibrated airspeed (m/s).
    pub(super) cas: f32,
    /// Mach number.
    pub(super) mach: f32,
    /// Pressure altitude (m).
    pub(super) altitude: f32,
    /// Vertical speed (m/s).
    pub(super) vertical_speed: f32,
    /// Angle of attack (rad).
    pub(super) alpha: f32,
    /// Angle of sideslip (rad).
    pub(super) beta: f32,
}

/// The validated inputs the cycle reads, and how fresh they are.
#[derive(Clone, Debug)]
pub(super) struct InputValidation {
    /// The last good value of each group.
    pub(super) good: GoodValues,
    /// How fresh each group is, for the status.
    pub(super) quality: InputQuality,
    /// The last mode selection that was a number throughout.
    pub(super) modes: ModeSelection,
}

impl Freshness {
    fn update(&mut self, good: bool) {
        if good {
            self.stale_cycles = 0;
            self.ever_valid = true;
        } else {
            self.stale_cycles = self.stale_cycles.saturating_add(1);
        }
    }

    /// True if the group never had a good value, or has had none for over `limit` cycles.
    pub(super) fn stale(self, limit: u32) -> bool {
        !self.ever_valid || self.stale_cycles > limit
    }
}

fn all_finite(values: &[f32]) -> bool {
    values.iter().all(|v| v.is_finite())
}

impl InputValidation {
    /// Nothing received yet: rates and attitude zero, air data unknown (NaN), the actuators
    /// at `positions`.
    pub(super) fn new(positions: PerInput<f32>) -> InputValidation {
        InputValidation {
            good: GoodValues {
                rates: [0.0; 3],
                attitude: [0.0; 3],
                air: AirData {
                    tas: f32::NAN,
                    cas: f32::NAN,
                    mach: f32::NAN,
                    altitude: f32::NAN,
                    vertical_speed: 0.0,
                    alpha: 0.0,
                    beta: 0.0,
                },
                positions,
            },
            quality: InputQuality::default(),
            modes: ModeSelection::default(),
        }
    }

    /// Validates one cycle's inputs.
    pub(super) fn update(&mut self, inputs: &FccInputs) {
        self.measurements(&inputs.measurements);
        let mut pilot_rejected = false;
        if modes_finite(&inputs.modes) {
            self.modes = inputs.modes;
        } else {
            pilot_rejected = true;
        }
        let pilot_values = [
            inputs.pilot.stick_roll,
            inputs.pilot.stick_pitch,
            inputs.pilot.pedals,
            inputs.pilot.throttle_levers[0],
            inputs.pilot.throttle_levers[1],
            inputs.pilot.speed_brake_lever,
        ];
        pilot_rejected |= !all_finite(&pilot_values);
        self.quality.pilot_rejected = pilot_rejected;
    }

    /// True if rates, attitude or air data are stale past `limit` cycles.
    pub(super) fn stale(&self, limit: u32) -> bool {
        let q = &self.quality;
        q.rates.stale(limit) || q.attitude.stale(limit) || q.air_data.stale(limit)
    }

    /// Checks each measurement group, keeping the good ones.
    fn measurements(&mut self, m: &Measurements) {
        let rates_ok =
            all_finite(&m.body_rates_rad_s) && m.body_rates_rad_s.iter().all(|r| r.abs() < 3.0);
        if rates_ok {
            self.good.rates = m.body_rates_rad_s;
        }
        self.quality.rates.update(rates_ok);

        let [phi, theta, psi] = m.attitude_rad;
        let attitude_ok = all_finite(&m.attitude_rad)
            && phi.abs() <= core::f32::consts::PI
            && theta.abs() <= core::f32::consts::FRAC_PI_2
            && psi.abs() <= 2.0 * core::f32::consts::PI;
        if attitude_ok {
            self.good.attitude = m.attitude_rad;
        }
        self.quality.attitude.update(attitude_ok);

        let air = AirData {
            tas: m.true_airspeed_mps,
            cas: m.calibrated_airspeed_mps,
            mach: m.mach,
            altitude: m.altitude_m,
            vertical_speed: m.vertical_speed_mps,
            alpha: m.alpha_rad,
            beta: m.beta_rad,
        };
        let air_ok = all_finite(&[
            air.tas,
            air.cas,
            air.mach,
            air.altitude,
            air.vertical_speed,
            air.alpha,
            air.beta,
        ]) && air.alpha.abs() < 0.6
            && air.beta.abs() < 0.6
            && air.vertical_speed.abs() < 200.0
            && (0.0..400.0).contains(&air.cas)
            && FlightCondition::from_air_data(air.mach, air.altitude, air.tas).is_ok();
        if air_ok {
            self.good.air = air;
        }
        self.quality.air_data.update(air_ok);

        let mut missing = 0_u8;
        let lanes = self
            .good
            .positions
            .iter_mut()
            .zip(m.actuator_positions.iter().zip(ACTUATORS.iter()));
        for (good, (measured, spec)) in lanes {
            // A little beyond the limits is sensor noise; far beyond is a bad reading.
            let span = spec.max - spec.min;
            if measured.is_finite() && *measured >= spec.min - span && *measured <= spec.max + span
            {
                *good = *measured;
            } else {
                missing = missing.saturating_add(1);
            }
        }
        self.quality.positions_missing = missing;
    }
}

/// True if every target the modes hold is a number.
fn modes_finite(modes: &ModeSelection) -> bool {
    let lateral = match modes.lateral {
        LateralMode::RateCommandBankHold => true,
        LateralMode::HeadingHold { heading_rad } => heading_rad.is_finite(),
    };
    let longitudinal = match modes.longitudinal {
        LongitudinalMode::RateCommandAttitudeHold => true,
        LongitudinalMode::AltitudeHold { altitude_m } => altitude_m.is_finite(),
    };
    let thrust = match modes.thrust {
        ThrustMode::Manual => true,
        ThrustMode::AirspeedHold { airspeed_mps } => airspeed_mps.is_finite(),
    };
    lateral && longitudinal && thrust
}
