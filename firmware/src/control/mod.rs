//! The fault tolerant controller of the source document's section 3.1.2.
//!
//! - [`effectiveness`]: the on-board model (inertia, airframe moments, control effectiveness B);
//! - [`direct`]: the direct law, stick and pedals to surfaces through gains (the bare aircraft);
//! - [`ndi`]: nonlinear dynamic inversion of the rotational dynamics, rate commands in, moment
//!   demands out;
//! - [`indi`]: incremental NDI, the moment increment from the measured angular acceleration and
//!   actuator positions;
//! - [`structural_filter`]: the notch that keeps the fuselage bending mode out of the rate
//!   feedback;
//! - [`autopilot`]: the loops around it that pilots and the autopilot use, and the paper's six
//!   controller outputs;
//! - [`distribution`]: the six commands to the 24 inputs within position and rate limits;
//! - [`reconfiguration`]: the two-stage reconfiguration (exclude, then compensate) and the
//!   re-admission after a fault clears.
//!
//! All of it is fixed-size and allocation-free, with bounded loops.

pub mod autopilot;
pub mod direct;
pub mod distribution;
pub mod effectiveness;
pub mod indi;
mod linalg;
pub mod ndi;
pub mod reconfiguration;
pub mod structural_filter;

pub use effectiveness::{Effectiveness, FlightCondition, AXES};

/// The controller's six outputs (section 3.1.2): roll, pitch and yaw commands as the moments
/// (N·m, body axes) that dynamic inversion demands, the left and right engine pairs' throttle
/// commands (fraction of full thrust) and the speed brake command (symmetric spoiler
/// deflection, rad). The same type carries the unmet part of a demand.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct VirtualCommands {
    /// Roll moment L (N·m), positive right wing down.
    pub roll_nm: f32,
    /// Pitch moment M (N·m), positive nose up.
    pub pitch_nm: f32,
    /// Yaw moment N (N·m), positive nose right.
    pub yaw_nm: f32,
    /// Throttle of engines 1 and 2.
    pub throttle_left: f32,
    /// Throttle of engines 3 and 4.
    pub throttle_right: f32,
    /// Speed brake: symmetric spoiler deflection (rad).
    pub speed_brake_rad: f32,
}

impl VirtualCommands {
    /// The six values in order (roll, pitch, yaw, left, right, speed brake).
    pub fn to_array(&self) -> [f32; 6] {
        [
            self.roll_nm,
            self.pitch_nm,
            self.yaw_nm,
            self.throttle_left,
            self.throttle_right,
            self.speed_brake_rad,
        ]
    }

    /// True if no value is NaN or infinite.
    pub fn is_finite(&self) -> bool {
        self.to_array().iter().all(|v| v.is_finite())
    }
}
