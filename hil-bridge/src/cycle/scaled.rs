//! The SHORT3 frames in physical units: three values scaled by the message table's signals
//! (bytes 2..8), encoded and decoded through the same [`crate::wire::Signal`]s so that both
//! ends read one scaling.
//!
//! `NAN` goes as "no value" (raw −32768) and comes back as `NAN`.

use crate::wire::{scaling::RAW_MISSING, Body, Frame, Message, Repr};

/// Row `message`'s value signals: rows with a SHORT3 layout have them at 2..5, after the
/// message code and data type.
const VALUES: core::ops::Range<usize> = 2..5;

/// The SHORT3 frame of `message` carrying `values` in physical units.
pub(super) fn encode_scaled(message: Message, counter: u8, values: [f32; 3]) -> Frame {
    Repr::emit_short3(message.spec().id, counter, raw_scaled(message, values))
}

/// The raw values `message`'s SHORT3 frame carries for `values` in physical units.
pub(super) fn raw_scaled(message: Message, values: [f32; 3]) -> [i16; 3] {
    let mut raw = [RAW_MISSING; 3];
    if let Some(signals) = message.spec().signals.get(VALUES) {
        for ((slot, value), signal) in raw.iter_mut().zip(values).zip(signals) {
            *slot = signal.scaling().encode(value);
        }
    }
    raw
}

/// The physical values of `message`'s SHORT3 `body`; `NAN` for "no value" and for a body of
/// another layout.
pub(super) fn decode_scaled(message: Message, body: &Body) -> [f32; 3] {
    let mut out = [f32::NAN; 3];
    if let (Body::Short3(raw), Some(signals)) = (body, message.spec().signals.get(VALUES)) {
        for ((slot, raw), signal) in out.iter_mut().zip(raw).zip(signals) {
            *slot = signal.scaling().decode(*raw);
        }
    }
    out
}
