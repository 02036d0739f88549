//! The direct law ([`crate::InnerLoop::Direct`]): the bare aircraft, as fly-by-wire transports
//! degrade to when their computers lose the data the normal laws need.
//!
//! Stick and pedals go to the surfaces through fixed gains, with no feedback, no autopilot and
//! no autothrottle:
//!
//! ```text
//! δa,left = +K_a·stick_roll     δa,right = −K_a·stick_roll        (all four ailerons)
//! δe = δe,trim − K_e·stick_pitch                                  (both elevators)
//! δr = −K_r·pedals                                                (right pedal: nose right)
//! spoilers = speed brake lever · full speed brake,  throttles = levers,  stabilizer held
//! ```
//!
//! The signs are [`crate::inputs`]': a positive aileron is trailing edge down (left down rolls
//! right), a positive elevator trailing edge down (nose down), a positive rudder trailing edge
//! left (nose left). The elevators' and the stabilizer's trim are the positions measured when
//! the law engages, so it takes over a trimmed aircraft without a pitch transient; a stick
//! released flies the aircraft's own trim. An input the reconfiguration has excluded stays at
//! its fixed command (a passivated surface keeps still); the fault monitoring runs as in the
//! other laws and reports as ever, but nothing compensates a fault.

use crate::control::autopilot::{PilotInputs, SPEED_BRAKE_FULL_RAD};
use crate::control::distribution::InputRole;
use crate::inputs::{Input, InputKind, PerInput, Side};

/// The direct law's gains: surface deflection at full stick or pedal (rad).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DirectGains {
    /// Every aileron at full roll stick (rad).
    pub aileron_rad: f32,
    /// Both elevators at full pitch stick (rad).
    pub elevator_rad: f32,
    /// The rudder at full pedal (rad), before the travel the airspeed allows.
    pub rudder_rad: f32,
}

impl Default for DirectGains {
    /// 15° of aileron (the outer ailerons' down travel), 15° of elevator (inside the 17° down
    /// travel), 30° of rudder (all of it at low speed; at speed the travel limit takes over).
    fn default() -> DirectGains {
        DirectGains {
            aileron_rad: 15.0_f32.to_radians(),
            elevator_rad: 15.0_f32.to_radians(),
            rudder_rad: 30.0_f32.to_radians(),
        }
    }
}

impl DirectGains {
    /// True if every gain is finite and in (0, 1] rad.
    pub fn is_valid(&self) -> bool {
        [self.aileron_rad, self.elevator_rad, self.rudder_rad]
            .iter()
            .all(|g| g.is_finite() && *g > 0.0 && *g <= 1.0)
    }
}

/// What the law holds from its engagement.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Trim {
    elevator_rad: [f32; 2],
    stabilizer_rad: f32,
}

/// The direct law, with the trim it took at engagement.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DirectLaw {
    gains: DirectGains,
    trim: Option<Trim>,
}

fn finite_or(value: f32, fallback: f32) -> f32 {
    if value.is_finite() {
        value
    } else {
        fallback
    }
}

impl DirectLaw {
    /// A law with `gains`, not yet engaged.
    pub fn new(gains: DirectGains) -> DirectLaw {
        DirectLaw { gains, trim: None }
    }

    /// The stabilizer position it holds: the one measured in `positions` at the first call.
    pub fn stabilizer_trim(&mut self, positions: &PerInput<f32>) -> f32 {
        self.engage(positions).stabilizer_rad
    }

    fn engage(&mut self, positions: &PerInput<f32>) -> Trim {
        *self.trim.get_or_insert_with(|| Trim {
            elevator_rad: [
                finite_or(positions[Input::ElevatorLeft], 0.0),
                finite_or(positions[Input::ElevatorRight], 0.0),
            ],
            stabilizer_rad: finite_or(positions[Input::Stabilizer], 0.0),
        })
    }

    /// The 24 commands for `pilot` (its values clamped to their ranges; a value that is not
    /// finite counts as neutral), an excluded input at its role's command. `positions` are
    /// the measured ones, whose elevators and stabilizer are the trim at the first call.
    pub fn commands(
        &mut self,
        pilot: &PilotInputs,
        positions: &PerInput<f32>,
        roles: &PerInput<InputRole>,
    ) -> PerInput<f32> {
        let trim = self.engage(positions);
        let unit = |v: f32| finite_or(v, 0.0).clamp(-1.0, 1.0);
        let lever = |v: f32| finite_or(v, 0.0).clamp(0.0, 1.0);
        let (roll, pitch, pedals) = (
            unit(pilot.stick_roll),
            unit(pilot.stick_pitch),
            unit(pilot.pedals),
        );
        let [left_lever, right_lever] = pilot.throttle_levers.map(lever);
        let g = self.gains;
        PerInput::from_fn(|input| {
            if let InputRole::Fixed { command, .. } = roles[input] {
                return command;
            }
            match (input.kind(), input.side()) {
                (InputKind::Aileron, Side::Left) => g.aileron_rad * roll,
                (InputKind::Aileron, _) => -g.aileron_rad * roll,
                (InputKind::Spoiler, _) => lever(pilot.speed_brake_lever) * SPEED_BRAKE_FULL_RAD,
                (InputKind::Elevator, Side::Left) => trim.elevator_rad[0] - g.elevator_rad * pitch,
                (InputKind::Elevator, _) => trim.elevator_rad[1] - g.elevator_rad * pitch,
                (InputKind::Stabilizer, _) => trim.stabilizer_rad,
                (InputKind::Rudder, _) => -g.rudder_rad * pedals,
                (InputKind::Throttle, _) => match input {
                    Input::Throttle1 | Input::Throttle2 => left_lever,
                    _ => right_lever,
                },
            }
        })
    }
}

#[cfg(test)]
#[allow(clippy::indexing_slicing, clippy::arithmetic_side_effects)] // tests may index
mod tests {
    use super::*;
    use crate::control::effectiveness::{Effectiveness, PITCH, ROLL, YAW};

    fn trimmed() -> PerInput<f32> {
        let mut p = PerInput::splat(0.0);
        p[Input::ElevatorLeft] = -0.02;
        p[Input::ElevatorRight] = -0.03;
        p[Input::Stabilizer] = -0.04;
        p
    }

    #[test]
    fn stick_and_pedals_move_the_surfaces_by_the_gains_with_the_signs_of_the_axes() {
        let mut law = DirectLaw::new(DirectGains::default());
        let roles = PerInput::splat(InputRole::NOMINAL);
        let pilot = PilotInputs {
            stick_roll: 0.5,
            stick_pitch: 1.0,
            pedals: -0.5,
            throttle_levers: [0.3, 0.7],
            speed_brake_lever: 0.5,
        };
        let u = law.commands(&pilot, &trimmed(), &roles);
        let k = 15.0_f32.to_radians();
        assert_eq!(u[Input::AileronOuterLeft], 0.5 * k);
        assert_eq!(u[Input::AileronInnerRight], -0.5 * k);
        assert_eq!(u[Input::ElevatorLeft], -0.02 - k);
        assert_eq!(u[Input::ElevatorRight], -0.03 - k);
        assert_eq!(u[Input::Stabilizer], -0.04);
        assert_eq!(u[Input::Rudder], 0.5 * 30.0_f32.to_radians());
        assert_eq!(u[Input::SpoilerLeft3], 0.35);
        assert_eq!((u[Input::Throttle2], u[Input::Throttle3]), (0.3, 0.7));
        // Right roll stick rolls right, pull pitches up, left pedal yaws left, by the model.
        let b = Effectiveness::at(&crate::control::distribution::tests::cruise());
        let mut delta = u;
        for input in [Input::ElevatorLeft, Input::ElevatorRight] {
            delta[input] -= trimmed()[input];
        }
        delta[Input::Stabilizer] = 0.0;
        for input in Input::ALL.iter().filter(|i| i.kind() == InputKind::Spoiler) {
            delta[*input] = 0.0;
        }
        for input in Input::ALL
            .iter()
            .filter(|i| i.kind() == InputKind::Throttle)
        {
            delta[*input] = 0.0;
        }
        let m = b.apply(&delta);
        assert!(m[ROLL] > 0.0 && m[PITCH] > 0.0 && m[YAW] < 0.0, "{m:?}");
    }

    #[test]
    fn the_trim_is_taken_once_excluded_inputs_stay_fixed_and_garbage_is_neutral() {
        let mut law = DirectLaw::new(DirectGains::default());
        let mut roles = PerInput::splat(InputRole::NOMINAL);
        roles[Input::AileronInnerLeft] = InputRole::Fixed {
            command: 0.0,
            position: None,
        };
        let garbage = PilotInputs {
            stick_roll: f32::NAN,
            stick_pitch: f32::INFINITY,
            pedals: 7.0,
            throttle_levers: [f32::NAN, -1.0],
            speed_brake_lever: f32::NAN,
        };
        let first = law.commands(&PilotInputs::default(), &trimmed(), &roles);
        assert_eq!(first[Input::ElevatorLeft], -0.02);
        let later = law.commands(&garbage, &PerInput::splat(0.3), &roles);
        assert_eq!(later[Input::AileronInnerLeft], 0.0);
        assert_eq!(later[Input::AileronOuterLeft], 0.0);
        // Infinite stick counts as neutral; 7 of pedal is full pedal.
        assert_eq!(later[Input::ElevatorLeft], -0.02);
        assert_eq!(later[Input::Rudder], -30.0_f32.to_radians());
        assert_eq!(later[Input::Throttle1], 0.0);
        assert!(later.iter().all(|u| u.is_finite()));
        assert!(DirectGains::default().is_valid());
        let bad = DirectGains {
            rudder_rad: f32::NAN,
            ..DirectGains::default()
        };
        assert!(!bad.is_valid());
    }
}
