//! The cockpit's frames (ids 326–328): the sidestick and pedals, the levers, and the flight
//! control panel's autopilot targets.
//!
//! [`pilot_slots`] is the one statement of which pilot input sits in which frame and slot,
//! and [`targets_of`] and [`modes_of`] are the autopilot frame's two directions side by side:
//! an axis with a target holds it, an axis whose target is "no value" is manual.

use fcc::control::autopilot::{
    LateralMode, LongitudinalMode, ModeSelection, PilotInputs, ThrustMode,
};

use super::scaled::{decode_scaled, encode_scaled};
use crate::wire::{Body, Frame, Message, COCKPIT_FRAMES};

/// The modes a stale or never-received `FCP_MODES` frame gives the FCC: every axis with a
/// target that is no number, which the core refuses, so it keeps the modes it has.
pub const NO_SELECTION: ModeSelection = ModeSelection {
    lateral: LateralMode::HeadingHold {
        heading_rad: f32::NAN,
    },
    longitudinal: LongitudinalMode::AltitudeHold {
        altitude_m: f32::NAN,
    },
    thrust: ThrustMode::AirspeedHold {
        airspeed_m_s: f32::NAN,
    },
};

/// The pilot inputs of a stale or never-received cockpit frame: no value.
pub const NO_PILOT: PilotInputs = PilotInputs {
    stick_roll: f32::NAN,
    stick_pitch: f32::NAN,
    pedals: f32::NAN,
    throttle_levers: [f32::NAN; 2],
    speed_brake_lever: f32::NAN,
};

/// The pilot inputs cockpit frame `index` carries, in slot order; `None` for the autopilot's
/// frame (and past it).
fn pilot_slots(pilot: &mut PilotInputs, index: usize) -> Option<[&mut f32; 3]> {
    match index {
        0 => Some([
            &mut pilot.stick_roll,
            &mut pilot.stick_pitch,
            &mut pilot.pedals,
        ]),
        1 => {
            let [left, right] = &mut pilot.throttle_levers;
            Some([left, right, &mut pilot.speed_brake_lever])
        }
        _ => None,
    }
}

/// The targets `FCP_MODES` carries for `modes`: heading (as its angle in [0, 2π)), altitude
/// and airspeed, `NAN` ("no value") for a manual axis.
fn targets_of(modes: &ModeSelection) -> [f32; 3] {
    let heading = match modes.lateral {
        LateralMode::HeadingHold { heading_rad } => {
            let wrapped = libm::fmodf(heading_rad, core::f32::consts::TAU);
            if wrapped < 0.0 {
                wrapped + core::f32::consts::TAU
            } else {
                wrapped
            }
        }
        LateralMode::RateCommandBankHold => f32::NAN,
    };
    let altitude = match modes.longitudinal {
        LongitudinalMode::AltitudeHold { altitude_m } => altitude_m,
        LongitudinalMode::RateCommandAttitudeHold => f32::NAN,
    };
    let airspeed = match modes.thrust {
        ThrustMode::AirspeedHold { airspeed_m_s } => airspeed_m_s,
        ThrustMode::Manual => f32::NAN,
    };
    [heading, altitude, airspeed]
}

/// The modes an `FCP_MODES` frame selects: each axis holds its target, or is manual when the
/// target is "no value".
fn modes_of(targets: [f32; 3]) -> ModeSelection {
    let [heading, altitude, airspeed] = targets;
    ModeSelection {
        lateral: if heading.is_nan() {
            LateralMode::RateCommandBankHold
        } else {
            LateralMode::HeadingHold {
                heading_rad: heading,
            }
        },
        longitudinal: if altitude.is_nan() {
            LongitudinalMode::RateCommandAttitudeHold
        } else {
            LongitudinalMode::AltitudeHold {
                altitude_m: altitude,
            }
        },
        thrust: if airspeed.is_nan() {
            ThrustMode::Manual
        } else {
            ThrustMode::AirspeedHold {
                airspeed_m_s: airspeed,
            }
        },
    }
}

/// The three cockpit frames of one cycle (ids 326–328): sidestick and pedals, levers, and the
/// autopilot's targets, a manual axis as "no value". A heading target goes as its angle in
/// [0, 2π).
pub fn encode_cockpit(
    pilot: &PilotInputs,
    modes: &ModeSelection,
    counter: u8,
) -> [Frame; COCKPIT_FRAMES] {
    // The slots lend the fields mutably, for the assembler's sake; the encoder reads them
    // from its own copy.
    let mut pilot = *pilot;
    let mut frames = [Frame::full(0, [0; 8]); COCKPIT_FRAMES];
    for (index, frame) in frames.iter_mut().enumerate() {
        if let Some(message) = Message::cockpit(index) {
            let values = match pilot_slots(&mut pilot, index) {
                Some(slots) => slots.map(|v| *v),
                None => targets_of(modes),
            };
            *frame = encode_scaled(message, counter, values);
        }
    }
    frames
}

/// Writes cockpit frame `index`'s `body` to the pilot inputs or the modes it carries.
pub(super) fn decode_cockpit(
    pilot: &mut PilotInputs,
    modes: &mut ModeSelection,
    index: usize,
    body: &Body,
) {
    let Some(message) = Message::cockpit(index) else {
        return;
    };
    let values = decode_scaled(message, body);
    match pilot_slots(pilot, index) {
        Some(slots) => {
            for (slot, value) in slots.into_iter().zip(values) {
                *slot = value;
            }
        }
        None => *modes = modes_of(values),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cycle::fixtures::sample_cockpit;
    use crate::cycle::MeasurementAssembler;

    #[test]
    fn the_cockpit_reaches_the_fcc_and_holds_until_stale() {
        let (pilot, modes) = sample_cockpit();
        let mut fcc = MeasurementAssembler::new(2);
        let frames = encode_cockpit(&pilot, &modes, 4);
        let ids: [u16; COCKPIT_FRAMES] = frames.map(|f| f.id());
        assert_eq!(ids, [326, 327, 328]);
        // Heading 0.7 rad (raw (0.7 − π)/1e-4 = −24416), manual pitch, 150 m/s (raw 7500).
        assert_eq!(
            frames[2].data(),
            &[0x04, 0x64, 0xA0, 0xA0, 0x80, 0x00, 0x1D, 0x4C]
        );
        for frame in &frames {
            fcc.accept(frame).unwrap();
        }
        let cycle = fcc.finish_cycle();
        assert_eq!(cycle.pilot.stick_roll, 1.0);
        assert_eq!(cycle.pilot.stick_pitch, -0.5);
        assert_eq!(cycle.pilot.pedals, 0.25);
        assert!((cycle.pilot.throttle_levers[1] - 0.61).abs() <= 0.5e-4);
        let LateralMode::HeadingHold { heading_rad } = cycle.modes.lateral else {
            panic!("{:?}", cycle.modes)
        };
        assert!((heading_rad - 0.7).abs() <= 0.5e-4);
        assert_eq!(
            cycle.modes.longitudinal,
            LongitudinalMode::RateCommandAttitudeHold
        );
        assert_eq!(
            cycle.modes.thrust,
            ThrustMode::AirspeedHold {
                airspeed_m_s: 150.0
            }
        );
        assert_eq!(cycle.inputs().pilot, cycle.pilot);
        // One cycle without cockpit frames: held.
        let held = fcc.finish_cycle();
        assert_eq!(held.pilot, cycle.pilot);
        assert_eq!(held.modes, cycle.modes);
        assert!(held.missing.contains(Message::cockpit(0).unwrap()));
        // Stale: no pilot value, and no mode selection the FCC would take.
        let stale = fcc.finish_cycle();
        assert!(stale.pilot.stick_roll.is_nan() && stale.pilot.throttle_levers[0].is_nan());
        let LateralMode::HeadingHold { heading_rad } = stale.modes.lateral else {
            panic!("{:?}", stale.modes)
        };
        assert!(heading_rad.is_nan());
        // A heading past a turn or below zero goes as its angle in [0, 2π).
        let turned = ModeSelection {
            lateral: LateralMode::HeadingHold {
                heading_rad: -core::f32::consts::FRAC_PI_2,
            },
            ..ModeSelection::default()
        };
        for frame in encode_cockpit(&pilot, &turned, 5) {
            fcc.accept(&frame).unwrap();
        }
        let LateralMode::HeadingHold { heading_rad } = fcc.finish_cycle().modes.lateral else {
            panic!()
        };
        assert!((heading_rad - 1.5 * core::f32::consts::PI).abs() <= 1e-4);
    }
}
