//! The ADIRU's sensor frames (ids 320–325): five SHORT3 frames of three measurements each and
//! the altitude as a standard FLOAT.
//!
//! [`sensor_slots`] is the one statement of which measurement sits in which frame and slot:
//! [`encode_sensors`] reads through it and the FCC's assembler writes through it
//! ([`decode_sensor`]), so the two ends cannot disagree.

use fcc::io::Measurements;

use super::scaled::{decode_scaled, encode_scaled};
use crate::wire::{Body, Frame, Message, Repr, SENSOR_FRAMES};

/// The fields of [`Measurements`] that sensor frame `index` carries.
pub(super) enum SensorSlots<'a> {
    /// A SHORT3 frame's three values, in slot order.
    Short3([&'a mut f32; 3]),
    /// A FLOAT frame's value.
    Float(&'a mut f32),
}

/// The measurements sensor frame `index` carries, in the order of its signals (see
/// [`crate::wire::MESSAGES`]); `None` past the last sensor frame.
pub(super) fn sensor_slots(m: &mut Measurements, index: usize) -> Option<SensorSlots<'_>> {
    Some(match index {
        0 => SensorSlots::Short3(m.body_rates_rad_s.each_mut()),
        1 => SensorSlots::Short3(m.specific_force_m_s2.each_mut()),
        2 => SensorSlots::Short3(m.attitude_rad.each_mut()),
        3 => SensorSlots::Short3([
            &mut m.true_airspeed_m_s,
            &mut m.calibrated_airspeed_m_s,
            &mut m.mach,
        ]),
        4 => SensorSlots::Short3([&mut m.alpha_rad, &mut m.beta_rad, &mut m.vertical_speed_m_s]),
        5 => SensorSlots::Float(&mut m.altitude_m),
        _ => return None,
    })
}

/// The sensor frames of one cycle (ids 320–325).
pub fn encode_sensors(m: &Measurements, counter: u8) -> [Frame; SENSOR_FRAMES] {
    // The slots lend the fields mutably, for the assembler's sake; the encoder reads them
    // from its own copy.
    let mut m = *m;
    let mut frames = [Frame::full(0, [0; 8]); SENSOR_FRAMES];
    for (index, frame) in frames.iter_mut().enumerate() {
        let (Some(message), Some(slots)) = (Message::sensor(index), sensor_slots(&mut m, index))
        else {
            continue;
        };
        *frame = match slots {
            SensorSlots::Short3(values) => encode_scaled(message, counter, values.map(|v| *v)),
            SensorSlots::Float(value) => Repr {
                message,
                counter,
                body: Body::Float(*value),
            }
            .emit(),
        };
    }
    frames
}

/// Writes sensor frame `index`'s `body` to the measurements it carries.
pub(super) fn decode_sensor(m: &mut Measurements, index: usize, body: &Body) {
    let (Some(message), Some(slots)) = (Message::sensor(index), sensor_slots(m, index)) else {
        return;
    };
    match (slots, body) {
        (SensorSlots::Short3(slots), _) => {
            for (slot, value) in slots.into_iter().zip(decode_scaled(message, body)) {
                *slot = value;
            }
        }
        (SensorSlots::Float(slot), Body::Float(value)) => *slot = *value,
        // A body of another layout is not this frame's: the value stays missing.
        (SensorSlots::Float(_), _) => {}
    }
}
