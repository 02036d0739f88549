//! The loops around the NDI rate controller that pilots and the autopilot use, and the
//! stabilizer trim.
//!
//! Each axis has a manual mode and an autopilot mode, chosen by [`ModeSelection`]:
//!
//! - lateral: rate command with bank hold (sidestick roll commands roll rate; released, the
//!   bank at release is held, limited to ±[`BANK_LIMIT_RAD`]) or heading hold (heading error
//!   to bank command, bank error to roll rate);
//! - longitudinal: rate command with attitude hold (sidestick pitch commands pitch rate;
//!   released, the pitch attitude is held with integral action) or altitude hold (altitude
//!   error to vertical speed command, its flight-path error with integral action to a pitch
//!   attitude command, attitude error to pitch rate);
//! - thrust: the throttle levers, or airspeed hold (autothrottle, PI on calibrated airspeed);
//! - yaw in every mode: turn coordination from the bank angle, pedals to yaw rate, sideslip
//!   feedback.
//!
//! The Euler-angle rate commands become body rate commands through the kinematic relation
//! p = φ̇ − ψ̇ sin θ, q = θ̇ cos φ + ψ̇ sin φ cos θ, r = −θ̇ sin φ + ψ̇ cos φ cos θ. The
//! NDI's rate integrators absorb the on-board model's moment errors; the integrators here
//! absorb what the aircraft needs in attitude (more α in a turn, at a lower speed). A mode
//! change resets the holds and integrators to the present state, so it is bumpless.
//!
//! # Why altitude hold closes an attitude loop inside the flight-path loop
//!
//! The flight path γ follows the pitch attitude with the lag T_θ2 = m V / (q̄ S CL_α), about
//! 2 s in cruise and 1.6 s on approach. Commanding pitch rate from the flight-path error
//! (q_c = K_γ (γ_c − γ) + ∫) puts two integrators (θ from q, and the PI's) and two lags (the
//! rate loop's 1/K, T_θ2) in the loop: at its 0.63 rad/s crossover the phase margin was 4°,
//! the 10 s pitch oscillation (1.5–3.5°, ±15 m) the first flights with the plant showed. With
//! the attitude loop inside (q_c = K_θ (θ_c − θ), K_θ = 0.8 with the NDI's K = 2: ωn 1.3
//! rad/s, ζ 0.8) and θ_c = θ₀ + K_γ e_γ + K_Iγ ∫e_γ, the flight-path loop sees one lag
//! instead of an integrator: crossover ≈ 0.5 rad/s, phase margin ≈ 70° in cruise.

use core::f32::consts::PI;

const G: f32 = 9.806_65;

/// Largest bank angle the loops hold or command (rad, 33°).
pub const BANK_LIMIT_RAD: f32 = 0.576;
const STICK_DEADBAND: f32 = 0.05;
const MAX_ROLL_RATE: f32 = 0.26; // 15°/s at full stick
const MAX_PITCH_RATE: f32 = 0.087; // 5°/s at full stick
const MAX_PEDAL_YAW_RATE: f32 = 0.05;
const K_BANK: f32 = 0.8; // bank error to roll rate (1/s)
const K_HEADING: f32 = 1.5; // heading error to bank (rad/rad): ψ time constant V/(g K) 16 s in cruise
const HEADING_BANK_LIMIT: f32 = 0.436; // 25°
/// Roll rate the heading hold commands at most (rad/s, 5°/s): a transport autopilot rolls
/// into and out of a turn gently, so the bank loop's gain on a 25° bank change does not ask
/// for 20°/s (which saturated the ailerons and spoilers and let the sideslip build to 1.3°).
const HEADING_ROLL_RATE: f32 = 0.087;
const K_PITCH: f32 = 0.8;
const KI_PITCH: f32 = 0.2;
const K_ALTITUDE: f32 = 0.1; // altitude error to vertical speed (1/s)
const MAX_VERTICAL_SPEED: f32 = 10.0;
const K_FLIGHT_PATH: f32 = 1.5; // flight-path error to pitch attitude (rad/rad)
const KI_FLIGHT_PATH: f32 = 0.3; // its integral (1/s)
const MAX_FLIGHT_PATH_PITCH: f32 = 0.1; // attitude the flight-path integral may add (rad)
/// Time constant of the stabilizer's auto-trim (s): slow against the pitch loops, so the
/// elevators keep the manoeuvres, quick enough to follow speed and weight changes.
const TRIM_TIME_CONSTANT_S: f32 = 5.0;
const K_SIDESLIP: f32 = 0.8;
const K_SPEED: f32 = 0.04; // throttle per m/s
const KI_SPEED: f32 = 0.01;
/// Symmetric spoiler deflection of the speed brake lever's flight detent (rad, 40°).
pub const SPEED_BRAKE_FULL_RAD: f32 = 0.7;
const MAX_PITCH_INTEGRAL: f32 = 0.05;

/// The pilot's controls, each normalised.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PilotInputs {
    /// Sidestick roll, −1 (left) to 1 (right).
    pub stick_roll: f32,
    /// Sidestick pitch, −1 (push) to 1 (pull, nose up).
    pub stick_pitch: f32,
    /// Pedals, −1 (left) to 1 (right).
    pub pedals: f32,
    /// Throttle levers of the left and right engine pairs, 0 (idle) to 1.
    pub throttle_levers: [f32; 2],
    /// Speed brake lever, 0 (stowed) to 1 (flight detent).
    pub speed_brake_lever: f32,
}

/// Lateral mode.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum LateralMode {
    /// Sidestick roll rate command, bank hold when released.
    #[default]
    RateCommandBankHold,
    /// Hold a true heading (rad).
    HeadingHold {
        /// Heading to hold (rad).
        heading_rad: f32,
    },
}

/// Longitudinal mode.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum LongitudinalMode {
    /// Sidestick pitch rate command, attitude hold when released.
    #[default]
    RateCommandAttitudeHold,
    /// Hold a pressure altitude (m).
    AltitudeHold {
        /// Altitude to hold (m).
        altitude_m: f32,
    },
}

/// Thrust mode.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum ThrustMode {
    /// Throttles follow the levers.
    #[default]
    Manual,
    /// Autothrottle holds a calibrated airspeed (m/s).
    AirspeedHold {
        /// Calibrated airspeed to hold (m/s).
        airspeed_mps: f32,
    },
}

/// The modes selected on the flight control panel.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ModeSelection {
    /// Lateral.
    pub lateral: LateralMode,
    /// Longitudinal.
    pub longitudinal: LongitudinalMode,
    /// Thrust.
    pub thrust: ThrustMode,
}

/// The validated aircraft state the loops read.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AircraftState {
    /// φ, θ, ψ (rad).
    pub attitude_rad: [f32; 3],
    /// Calibrated airspeed (m/s).
    pub calibrated_airspeed_mps: f32,
    /// True airspeed (m/s).
    pub true_airspeed_mps: f32,
    /// Pressure altitude (m).
    pub altitude_m: f32,
    /// Vertical speed (m/s, up).
    pub vertical_speed_mps: f32,
    /// Sideslip (rad).
    pub beta_rad: f32,
}

/// What the loops hand to the NDI and the distribution.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct LoopCommands {
    /// Body rate command p, q, r (rad/s).
    pub rate_command_rad_s: [f32; 3],
    /// Throttle of the left and right engine pairs.
    pub throttle: [f32; 2],
    /// Speed brake (rad of symmetric spoiler).
    pub speed_brake_rad: f32,
}

/// The outer loops' state: holds and integrators.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct FlightLoops {
    modes: ModeSelection,
    bank_hold_rad: f32,
    pitch_hold_rad: f32,
    pitch_integral: f32,
    speed_integral: f32,
    engaged: bool,
}

fn wrap_pi(angle: f32) -> f32 {
    let wrapped = libm::remainderf(angle, 2.0 * PI);
    if wrapped.is_finite() {
        wrapped
    } else {
        0.0
    }
}

fn clean(value: f32, lo: f32, hi: f32) -> f32 {
    if value.is_finite() {
        value.clamp(lo, hi)
    } else {
        0.0_f32.clamp(lo, hi)
    }
}

impl FlightLoops {
    /// The modes in force.
    pub fn modes(&self) -> ModeSelection {
        self.modes
    }

    /// One cycle of length `ts_s`: pilot inputs and modes to rate, throttle and speed brake
    /// commands. `throttle_now` is last cycle's pair command, where the autothrottle starts.
    pub fn step(
        &mut self,
        ts_s: f32,
        state: &AircraftState,
        pilot: &PilotInputs,
        modes: &ModeSelection,
        throttle_now: [f32; 2],
    ) -> LoopCommands {
        if !self.engaged || *modes != self.modes {
            self.engage(state, modes, throttle_now);
        }
        let phi_dot = self.roll_rate(state, modes, clean(pilot.stick_roll, -1.0, 1.0));
        let theta_dot = self
            .pitch_rate(ts_s, state, modes, clean(pilot.stick_pitch, -1.0, 1.0))
            .clamp(-MAX_PITCH_RATE, MAX_PITCH_RATE);
        let pedals = clean(pilot.pedals, -1.0, 1.0);
        let commands = LoopCommands {
            rate_command_rad_s: body_rates(state, phi_dot, theta_dot, pedals),
            throttle: self.throttle(ts_s, state, pilot, modes),
            speed_brake_rad: clean(pilot.speed_brake_lever, 0.0, 1.0) * SPEED_BRAKE_FULL_RAD,
        };
        if commands.rate_command_rad_s.iter().all(|v| v.is_finite()) {
            commands
        } else {
            LoopCommands {
                rate_command_rad_s: [0.0; 3],
                ..commands
            }
        }
    }

    /// Bumpless engagement of `modes`: holds and integrators start from the present state.
    fn engage(&mut self, state: &AircraftState, modes: &ModeSelection, throttle_now: [f32; 2]) {
        let [phi, theta, _] = state.attitude_rad;
        self.bank_hold_rad = phi.clamp(-BANK_LIMIT_RAD, BANK_LIMIT_RAD);
        self.pitch_hold_rad = match modes.longitudinal {
            // The attitude command starts at the present attitude.
            LongitudinalMode::AltitudeHold { altitude_m } => {
                let error = clean(flight_path_error(state, altitude_m), -0.2, 0.2);
                theta - K_FLIGHT_PATH * error
            }
            LongitudinalMode::RateCommandAttitudeHold => theta,
        };
        self.pitch_integral = 0.0;
        let [left, right] = throttle_now;
        self.speed_integral = 0.5 * (left + right);
        self.modes = *modes;
        self.engaged = true;
    }

    /// The roll rate φ̇ the lateral mode commands (`stick_roll` in [-1, 1]).
    fn roll_rate(&mut self, state: &AircraftState, modes: &ModeSelection, stick_roll: f32) -> f32 {
        let [phi, _, psi] = state.attitude_rad;
        match modes.lateral {
            LateralMode::RateCommandBankHold if stick_roll.abs() > STICK_DEADBAND => {
                self.bank_hold_rad = phi.clamp(-BANK_LIMIT_RAD, BANK_LIMIT_RAD);
                let commanded = stick_roll * MAX_ROLL_RATE;
                // Past the bank limit the stick only brings the wing back.
                let beyond = (phi >= BANK_LIMIT_RAD && commanded > 0.0)
                    || (phi <= -BANK_LIMIT_RAD && commanded < 0.0);
                if beyond {
                    K_BANK * (self.bank_hold_rad - phi)
                } else {
                    commanded
                }
            }
            LateralMode::RateCommandBankHold => K_BANK * (self.bank_hold_rad - phi),
            LateralMode::HeadingHold { heading_rad } => {
                let bank = (K_HEADING * wrap_pi(heading_rad - psi))
                    .clamp(-HEADING_BANK_LIMIT, HEADING_BANK_LIMIT);
                (K_BANK * (bank - phi)).clamp(-HEADING_ROLL_RATE, HEADING_ROLL_RATE)
            }
        }
    }

    /// The pitch rate θ̇ the longitudinal mode commands (`stick_pitch` in [-1, 1]), before
    /// its limit.
    fn pitch_rate(
        &mut self,
        ts_s: f32,
        state: &AircraftState,
        modes: &ModeSelection,
        stick_pitch: f32,
    ) -> f32 {
        let [_, theta, _] = state.attitude_rad;
        match modes.longitudinal {
            LongitudinalMode::RateCommandAttitudeHold if stick_pitch.abs() > STICK_DEADBAND => {
                self.pitch_hold_rad = theta;
                self.pitch_integral = 0.0;
                stick_pitch * MAX_PITCH_RATE
            }
            LongitudinalMode::RateCommandAttitudeHold => {
                let error = self.pitch_hold_rad - theta;
                self.pitch_integral = (self.pitch_integral + KI_PITCH * error * ts_s)
                    .clamp(-MAX_PITCH_INTEGRAL, MAX_PITCH_INTEGRAL);
                K_PITCH * error + self.pitch_integral
            }
            LongitudinalMode::AltitudeHold { altitude_m } => {
                let error = clean(flight_path_error(state, altitude_m), -0.2, 0.2);
                self.pitch_integral = (self.pitch_integral + KI_FLIGHT_PATH * error * ts_s)
                    .clamp(-MAX_FLIGHT_PATH_PITCH, MAX_FLIGHT_PATH_PITCH);
                let theta_command =
                    self.pitch_hold_rad + K_FLIGHT_PATH * error + self.pitch_integral;
                K_PITCH * (theta_command - theta)
            }
        }
    }

    /// The two throttle commands: the levers, or the autothrottle holding its airspeed.
    fn throttle(
        &mut self,
        ts_s: f32,
        state: &AircraftState,
        pilot: &PilotInputs,
        modes: &ModeSelection,
    ) -> [f32; 2] {
        match modes.thrust {
            ThrustMode::Manual => pilot.throttle_levers.map(|lever| clean(lever, 0.0, 1.0)),
            ThrustMode::AirspeedHold { airspeed_mps } => {
                let error = airspeed_mps - state.calibrated_airspeed_mps;
                let proportional = K_SPEED * error;
                // Anti-windup: the integrator stops where the sum would leave [0, 1].
                let integral = (self.speed_integral + KI_SPEED * error * ts_s)
                    .clamp(-proportional, 1.0 - proportional);
                self.speed_integral = clean(integral, 0.0, 1.0);
                let command = clean(self.speed_integral + proportional, 0.0, 1.0);
                [command, command]
            }
        }
    }
}

/// The airspeed the turn and flight-path laws divide by (m/s), never below 30.
fn loop_speed(state: &AircraftState) -> f32 {
    state.true_airspeed_mps.max(30.0)
}

/// The flight-path error (rad) towards `altitude_m`: the vertical speed the altitude error
/// commands, within its limit, less the present one, over the speed.
fn flight_path_error(state: &AircraftState, altitude_m: f32) -> f32 {
    let vs_command = (K_ALTITUDE * (altitude_m - state.altitude_m))
        .clamp(-MAX_VERTICAL_SPEED, MAX_VERTICAL_SPEED);
    (vs_command - state.vertical_speed_mps) / loop_speed(state)
}

/// The body rates p, q, r that give the Euler rates φ̇, θ̇ in a coordinated turn
/// (ψ̇ = g tan φ / V), with the pedals' yaw rate and the sideslip damping added to r.
fn body_rates(state: &AircraftState, phi_dot: f32, theta_dot: f32, pedals: f32) -> [f32; 3] {
    let [phi, theta, _] = state.attitude_rad;
    let psi_dot = G * libm::tanf(phi.clamp(-1.0, 1.0)) / loop_speed(state);
    let (s_phi, c_phi) = (libm::sinf(phi), libm::cosf(phi));
    let (s_theta, c_theta) = (libm::sinf(theta), libm::cosf(theta));
    let p = phi_dot - psi_dot * s_theta;
    let q = theta_dot * c_phi + psi_dot * s_phi * c_theta;
    let r = -theta_dot * s_phi
        + psi_dot * c_phi * c_theta
        + pedals * MAX_PEDAL_YAW_RATE
        + K_SIDESLIP * clean(state.beta_rad, -0.3, 0.3);
    [p, q, r]
}

/// Automatic stabilizer trim: moves the stabilizer at its own slow rate towards the position
/// that would carry the elevators' mean pitching moment, so the elevators come back to
/// neutral and keep their authority for manoeuvres and for reconfiguration.
///
/// The trim moves at ratio·δe / `TRIM_TIME_CONSTANT_S`, within the screw jack's 0.5°/s:
/// a first-order follower of the elevators' offset. (It used to move a fixed half of the
/// offset every cycle, 50/s at 100 Hz, so any elevator offset above 0.02° drove it at its
/// rate limit, back and forth with the elevators' every move: a relay in the pitch loop.)
/// It starts from where the stabilizer is, not from zero.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StabilizerTrim {
    command_rad: f32,
    engaged: bool,
}

impl StabilizerTrim {
    /// The trim command (rad).
    pub fn command(&self) -> f32 {
        self.command_rad
    }

    /// True once the trim has a starting position.
    pub fn engaged(&self) -> bool {
        self.engaged
    }

    /// Holds the stabilizer at `position` (while it is excluded, or at start-up).
    pub fn reset(&mut self, position: f32) {
        let spec = crate::inputs::Input::Stabilizer.actuator();
        self.command_rad = clean(position, spec.min, spec.max);
        self.engaged = true;
    }

    /// One cycle: `mean_elevator_rad` the elevators' mean command, `ratio` = Cmδe/Cm_ih (the
    /// stabilizer travel that makes one radian of elevator's moment), within the stabilizer's
    /// limits and rate.
    pub fn step(&mut self, ts_s: f32, mean_elevator_rad: f32, ratio: f32) -> f32 {
        let spec = crate::inputs::Input::Stabilizer.actuator();
        let step = spec.rate_max * ts_s;
        let wanted = clean(ratio * mean_elevator_rad, -1.0, 1.0) * (ts_s / TRIM_TIME_CONSTANT_S);
        let moved = self.command_rad + clean(wanted, -step, step);
        self.command_rad = clean(moved, spec.min, spec.max);
        self.engaged = true;
        self.command_rad
    }
}

#[cfg(test)]
#[allow(clippy::indexing_slicing, clippy::arithmetic_side_effects)] // tests may index
mod tests {
    use super::*;

    fn level(phi: f32) -> AircraftState {
        AircraftState {
            attitude_rad: [phi, 0.03, 1.0],
            calibrated_airspeed_mps: 150.0,
            true_airspeed_mps: 205.0,
            altitude_m: 6_096.0,
            vertical_speed_mps: 0.0,
            beta_rad: 0.0,
        }
    }

    #[test]
    fn released_stick_holds_bank_and_a_coordinated_turn_asks_for_yaw_rate() {
        let mut loops = FlightLoops::default();
        let modes = ModeSelection::default();
        let pilot = PilotInputs::default();
        let out = loops.step(0.01, &level(0.3), &pilot, &modes, [0.6; 2]);
        // Bank held: no roll rate error; yaw rate g·tan φ·cos φ / V at θ ≈ 0.
        let psi_dot = G * libm::tanf(0.3) / 205.0;
        assert!(out.rate_command_rad_s[0].abs() < 0.01 * psi_dot + 1e-3);
        assert!(
            (out.rate_command_rad_s[2] - psi_dot * libm::cosf(0.3) * libm::cosf(0.03)).abs() < 1e-3
        );
        let full_right = PilotInputs {
            stick_roll: 1.0,
            ..pilot
        };
        let out = loops.step(0.01, &level(0.3), &full_right, &modes, [0.6; 2]);
        assert!(
            (out.rate_command_rad_s[0] - (MAX_ROLL_RATE - psi_dot * libm::sinf(0.03))).abs() < 1e-4
        );
    }

    #[test]
    fn heading_hold_turns_the_short_way_and_autothrottle_adds_thrust_when_slow() {
        let mut loops = FlightLoops::default();
        let modes = ModeSelection {
            lateral: LateralMode::HeadingHold {
                heading_rad: 1.0 - 0.2,
            },
            longitudinal: LongitudinalMode::AltitudeHold {
                altitude_m: 6_200.0,
            },
            thrust: ThrustMode::AirspeedHold {
                airspeed_mps: 160.0,
            },
        };
        let out = loops.step(0.01, &level(0.0), &PilotInputs::default(), &modes, [0.6; 2]);
        assert!(out.rate_command_rad_s[0] < 0.0, "left turn to lose heading");
        assert!(
            out.rate_command_rad_s[1] > 0.0,
            "climb to the selected altitude"
        );
        assert!(out.throttle[0] > 0.6 && out.throttle[0] == out.throttle[1]);
        // NaN pilot inputs are read as neutral.
        let nan = PilotInputs {
            stick_roll: f32::NAN,
            pedals: f32::NAN,
            ..PilotInputs::default()
        };
        let out = loops.step(0.01, &level(0.0), &nan, &ModeSelection::default(), [0.6; 2]);
        assert!(out.rate_command_rad_s.iter().all(|v| v.is_finite()));
    }
}
