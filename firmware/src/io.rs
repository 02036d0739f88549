//! What the FCC core reads each cycle and what it writes.
//!
//! These are the values the bus carries between the FCC and the aircraft (the frames of
//! `hil-bridge` encode exactly these fields): the [`Measurements`] and pilot inputs in
//! ([`FccInputs`]), the commands and the [`FccStatus`] of the fault monitoring display out
//! ([`FccOutputs`]). Units are SI with angles in radians; every value is `f32`, as a flight
//! computer's single-precision FPU computes it.

use crate::control::autopilot::{ModeSelection, PilotInputs};
use crate::control::reconfiguration::{ChannelReconfiguration, Stage};
use crate::control::VirtualCommands;
use crate::fdd;
use crate::fdd::sensors::relations::RELATION_COUNT;
use crate::fdd::sensors::{SensorStatus, SENSOR_COUNT};
use crate::inputs::PerInput;
use crate::time::Instant;

/// The aircraft measurements of one FCC cycle, as the sensors deliver them.
///
/// A value the FCC did not receive this cycle (a lost or stale frame) is `NAN`; the core treats
/// it as missing, never as a number.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measurements {
    /// Body roll, pitch and yaw rates p, q, r (rad/s) at the sensor station.
    pub body_rates_rad_s: [f32; 3],
    /// Specific force along the body x, y, z axes (m/s²) at the sensor station.
    pub specific_force_mps2: [f32; 3],
    /// Euler angles roll φ, pitch θ, yaw ψ (rad), ψ as true heading in [0, 2π).
    pub attitude_rad: [f32; 3],
    /// True airspeed (m/s).
    pub true_airspeed_mps: f32,
    /// Calibrated airspeed (m/s).
    pub calibrated_airspeed_mps: f32,
    /// Mach number.
    pub mach: f32,
    /// Pressure altitude (m).
    pub altitude_m: f32,
    /// Vertical speed, positive up (m/s).
    pub vertical_speed_mps: f32,
    /// Angle of attack α (rad).
    pub alpha_rad: f32,
    /// Angle of sideslip β (rad).
    pub beta_rad: f32,
    /// Measured actuator positions u_ac (rad; throttles as N1 fraction), indexed like
    /// [`crate::inputs::Input::ALL`].
    pub actuator_positions: PerInput<f32>,
}

impl Measurements {
    /// A cycle in which nothing was received.
    pub const MISSING: Measurements = Measurements {
        body_rates_rad_s: [f32::NAN; 3],
        specific_force_mps2: [f32::NAN; 3],
        attitude_rad: [f32::NAN; 3],
        true_airspeed_mps: f32::NAN,
        calibrated_airspeed_mps: f32::NAN,
        mach: f32::NAN,
        altitude_m: f32::NAN,
        vertical_speed_mps: f32::NAN,
        alpha_rad: f32::NAN,
        beta_rad: f32::NAN,
        actuator_positions: PerInput::splat(f32::NAN),
    };
}

/// Everything the FCC reads in one cycle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FccInputs {
    /// The sensors and actuator position feedback.
    pub measurements: Measurements,
    /// Sidestick, pedals, throttle levers, speed brake lever.
    pub pilot: PilotInputs,
    /// Modes selected on the flight control panel.
    pub modes: ModeSelection,
}

/// How fresh one measurement group is.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Freshness {
    /// Consecutive cycles the group was missing or out of range (0 = fresh).
    pub stale_cycles: u32,
    /// True once a good value was ever received.
    pub ever_valid: bool,
}

/// Data quality of the cycle's inputs, for the status display.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct InputQuality {
    /// Body rates.
    pub rates: Freshness,
    /// Attitude.
    pub attitude: Freshness,
    /// Airspeeds, Mach, altitude, vertical speed, α, β.
    pub air_data: Freshness,
    /// Actuator positions missing this cycle (the FDD judges each channel's loss itself).
    pub positions_missing: u8,
    /// Pilot inputs or modes were not finite and were read as neutral / kept.
    pub pilot_rejected: bool,
    /// Bit k set: flight sensor k ([`crate::fdd::sensors::FlightSensor::ALL`]) is flown on
    /// its analytical estimate this cycle.
    pub synthetic: u16,
}

/// What the FCC is doing, for the cockpit's fault monitoring display.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FccStatus {
    /// The cycle's time.
    pub now: Instant,
    /// Cycles run.
    pub cycle: u64,
    /// Per input: the FDD's signals (state, residual, θ, J_th, i, identified fault, times), or
    /// `None` for an input it does not monitor.
    pub channels: PerInput<Option<fdd::ChannelStatus>>,
    /// Per input: the reconfiguration stage and its times.
    pub reconfiguration: PerInput<ChannelReconfiguration>,
    /// The most severe stage over all channels.
    pub stage: Stage,
    /// The six commands demanded this cycle.
    pub demand: VirtualCommands,
    /// The part of them the inputs cannot produce.
    pub unmet: VirtualCommands,
    /// Distribution passes used.
    pub passes: u8,
    /// Inputs at a position or rate limit.
    pub saturated: PerInput<bool>,
    /// Input data quality.
    pub quality: InputQuality,
    /// Per flight sensor, in [`crate::fdd::sensors::FlightSensor::ALL`] order: the
    /// system-wide monitoring's verdict.
    pub sensors: [SensorStatus; SENSOR_COUNT],
    /// The flight-sensor relations that indicate, confirmed (bits of
    /// [`crate::fdd::sensors::relations::Relation::bit`]).
    pub sensor_decision: u8,
    /// The indicating relations match no sensor's signature or several: every sensor they
    /// read is suspected and flown as measured.
    pub sensor_unexplained: bool,
    /// Each flight-sensor relation's residual and threshold this cycle, in
    /// [`crate::fdd::sensors::relations::Relation::ALL`] order (units in that module's table).
    pub sensor_relations: [(f32, f32); RELATION_COUNT],
    /// True when commands are held: data stale past the limit, no valid data yet, or a
    /// failed solve.
    pub degraded: bool,
}

/// One cycle's result.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FccOutputs {
    /// The 24 commands.
    pub commands: PerInput<f32>,
    /// The status.
    pub status: FccStatus,
}
