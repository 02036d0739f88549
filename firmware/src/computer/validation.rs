//! Input validation, the first step of every cycle: the flight sensors' values come from the
//! flight-sensor monitor ([`crate::fdd::sensors`]), which checks each sensor for NaN and range
//! and replaces a lost or isolated one by its analytical estimate, or holds it where no source
//! is left; each group (rates, attitude, air data) counts how long its stalest sensor has been
//! held ([`Freshness`]), so that the computer degrades only once a group has had no source
//! past its limit. The actuator positions are checked for NaN and range here, the pilot's
//! inputs and modes for NaN; a bad mode selection keeps the last good one. Nothing here can
//! fail or panic: whatever bits arrive, the values the rest of the cycle reads are finite or
//! the documented initial NaN of air data never received.

use crate::control::autopilot::{LateralMode, LongitudinalMode, ModeSelection, ThrustMode};
use crate::fdd::sensors::{FlightSensor, FlightSensor as S, SensorReadings};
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

    /// Validates one cycle's inputs, the flight sensors as the monitor gives them.
    pub(super) fn update(&mut self, inputs: &FccInputs, readings: &SensorReadings) {
        self.measurements(&inputs.measurements, readings);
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

    /// Takes each flight sensor's value from the monitor's readings (the measurement, its
    /// analytical estimate, or held), and checks the actuator positions.
    fn measurements(&mut self, m: &Measurements, readings: &SensorReadings) {
        let v = |s: FlightSensor| readings.get(s);
        self.good.rates = [v(S::RollRate), v(S::PitchRate), v(S::YawRate)];
        self.good.attitude = [v(S::Roll), v(S::Pitch), v(S::Heading)];
        self.good.air = AirData {
            tas: v(S::TrueAirspeed),
            cas: v(S::CalibratedAirspeed),
            mach: v(S::Mach),
            altitude: v(S::Altitude),
            vertical_speed: v(S::VerticalSpeed),
            alpha: v(S::Alpha),
            beta: v(S::Beta),
        };
        self.quality.rates = group(readings, &[S::RollRate, S::PitchRate, S::YawRate]);
        self.quality.attitude = group(readings, &[S::Roll, S::Pitch, S::Heading]);
        self.quality.air_data = group(
            readings,
            &[
                S::TrueAirspeed,
                S::CalibratedAirspeed,
                S::Mach,
                S::Altitude,
                S::VerticalSpeed,
                S::Alpha,
                S::Beta,
            ],
        );
        self.quality.synthetic = readings.synthetic;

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

/// A group is as fresh as its stalest sensor.
fn group(readings: &SensorReadings, sensors: &[FlightSensor]) -> Freshness {
    let mut freshness = Freshness {
        stale_cycles: 0,
        ever_valid: true,
    };
    for s in sensors {
        let i = s.index();
        let held = readings.held_cycles.get(i).copied().unwrap_or(u32::MAX);
        freshness.stale_cycles = freshness.stale_cycles.max(held);
        freshness.ever_valid &= readings.ever_valid.get(i).copied().unwrap_or(false);
    }
    freshness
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
