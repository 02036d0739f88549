//! What the FCC core reads each cycle and what it writes.
//!
//! These are the values the bus carries between the FCC and the aircraft (the frames of
//! `hil-bridge` encode exactly these fields). Units are SI with angles in radians; every value
//! is `f32`, as a flight computer's single-precision FPU computes it.

use crate::inputs::PerInput;

/// The aircraft measurements of one FCC cycle, as the sensors deliver them.
///
/// A value the FCC did not receive this cycle (a lost or stale frame) is `NAN`; the core treats
/// it as missing, never as a number.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Measurements {
    /// Body roll, pitch and yaw rates p, q, r (rad/s) at the sensor station.
    pub body_rates_rad_s: [f32; 3],
    /// Specific force along the body x, y, z axes (m/s²) at the sensor station.
    pub specific_force_m_s2: [f32; 3],
    /// Euler angles roll φ, pitch θ, yaw ψ (rad), ψ as true heading in [0, 2π).
    pub attitude_rad: [f32; 3],
    /// True airspeed (m/s).
    pub true_airspeed_m_s: f32,
    /// Calibrated airspeed (m/s).
    pub calibrated_airspeed_m_s: f32,
    /// Mach number.
    pub mach: f32,
    /// Pressure altitude (m).
    pub altitude_m: f32,
    /// Vertical speed, positive up (m/s).
    pub vertical_speed_m_s: f32,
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
        specific_force_m_s2: [f32::NAN; 3],
        attitude_rad: [f32::NAN; 3],
        true_airspeed_m_s: f32::NAN,
        calibrated_airspeed_m_s: f32::NAN,
        mach: f32::NAN,
        altitude_m: f32::NAN,
        vertical_speed_m_s: f32::NAN,
        alpha_rad: f32::NAN,
        beta_rad: f32::NAN,
        actuator_positions: PerInput::splat(f32::NAN),
    };
}
