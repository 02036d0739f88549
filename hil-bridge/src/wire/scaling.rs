//! Physical value ↔ 16-bit raw value, for every 16-bit signal of the bus.
//!
//! `physical = offset + factor · raw`, with `raw` a signed 16-bit integer. The raw value
//! `-32768` (0x8000) is reserved for "no value" and decodes to `NAN` (the FCC core's missing
//! value); a `NAN` encodes to it. Values beyond the range saturate at ±32767 rather than wrap,
//! so a surface that runs away past its limit reads as being at the end of the range, never
//! at the other end.
//!
//! Actuator scaling, chosen against [`fcc::inputs::ACTUATORS`]:
//!
//! | inputs   | factor (step)               | range             | margin beyond the limits |
//! |----------|-----------------------------|-------------------|--------------------------|
//! | surfaces | 3e-5 rad (0.00172°)         | ±0.98301 rad (±56.3°) | ≥ 11.3° (spoiler at 45°) |
//! | throttles| 5e-5 (fraction of thrust)   | ±1.63835          | ≥ 0.638                  |
//!
//! A zero offset keeps the neutral position at raw 0 and the sign of the deflection in the sign
//! of the raw value, and lets one factor serve every surface; the step stays under 0.002°. The
//! margin covers a runaway to the mechanical stop (a few degrees past each limit) with room to
//! spare. The test `every_actuator_limit_has_ten_degrees_of_margin` holds this table to
//! `ACTUATORS`.

use fcc::inputs::{Input, InputKind};

/// The raw value that means "no value" (decodes to `NAN`).
pub const RAW_MISSING: i16 = i16::MIN;

/// The raw value that, in an actuator *command* slot, orders the actuator into its damping
/// (bypass) mode instead of a position: −32767, the bottom of the range, which no command
/// reaches (every limit is at least ten degrees inside the range; the command encoder
/// saturates one step above it).
pub const RAW_DAMPED: i16 = i16::MIN + 1;

/// The linear map between a physical value and a signed 16-bit raw value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scaling {
    /// Physical units per raw step (the quantisation step).
    pub factor: f32,
    /// Physical value of raw 0.
    pub offset: f32,
    /// Unit of the physical value, as written in the DBC file.
    pub unit: &'static str,
}

impl Scaling {
    /// A scaling of `factor` units per step around `offset`.
    pub const fn new(factor: f32, offset: f32, unit: &'static str) -> Scaling {
        Scaling {
            factor,
            offset,
            unit,
        }
    }

    /// The raw value of `physical`: rounded to the nearest step, saturated at ±32767, `NAN`
    /// as [`RAW_MISSING`].
    pub fn encode(&self, physical: f32) -> i16 {
        if physical.is_nan() {
            return RAW_MISSING;
        }
        round_to_raw((physical - self.offset) / self.factor)
    }

    /// The physical value of `raw`; [`RAW_MISSING`] decodes to `NAN`.
    pub fn decode(&self, raw: i16) -> f32 {
        if raw == RAW_MISSING {
            return f32::NAN;
        }
        f32::from(raw) * self.factor + self.offset
    }

    /// The smallest value the scaling represents.
    pub fn min(&self) -> f32 {
        self.decode(-32_767)
    }

    /// The largest value the scaling represents.
    pub fn max(&self) -> f32 {
        self.decode(32_767)
    }
}

/// `steps` rounded to the nearest integer, halves away from zero, and saturated at ±32767:
/// `libm::roundf(steps).clamp(-32_767.0, 32_767.0) as i16` to the bit (an infinity saturates,
/// a `NAN` gives 0), without the call, which was a third of a frame's encoding.
fn round_to_raw(steps: f32) -> i16 {
    // Below 2²³ a float less its integer part is exact, so the half-way test is exact too; the
    // bound is past the saturation, and a `NAN` stays one.
    let bounded = steps.clamp(-40_000.0, 40_000.0);
    // Truncates toward zero (`NAN` to 0).
    let whole = bounded as i32;
    let fraction = bounded - whole as f32;
    // Without branches: for a measured value the half-way test is a coin toss, and a
    // mispredicted branch costs more than the rest of the encoding.
    let rounded = whole + i32::from(fraction >= 0.5) - i32::from(fraction <= -0.5);
    rounded.clamp(-32_767, 32_767) as i16
}

/// Control surfaces: 3e-5 rad a step.
pub const SURFACE: Scaling = Scaling::new(3e-5, 0.0, "rad");
/// Throttles: 5e-5 of full thrust a step.
pub const THROTTLE: Scaling = Scaling::new(5e-5, 0.0, "1");
/// Body rates p, q, r: 1e-4 rad/s a step, ±3.28 rad/s.
pub const BODY_RATE: Scaling = Scaling::new(1e-4, 0.0, "rad/s");
/// Specific force: 1e-3 m/s² a step, ±32.8 m/s² (±3.3 g).
pub const SPECIFIC_FORCE: Scaling = Scaling::new(1e-3, 0.0, "m/s^2");
/// Roll and pitch angle: 1e-4 rad a step, ±3.28 rad (covers ±π).
pub const EULER_ANGLE: Scaling = Scaling::new(1e-4, 0.0, "rad");
/// True heading: 1e-4 rad a step around π, so [0, 2π) fits without a wrap.
pub const HEADING: Scaling = Scaling::new(1e-4, core::f32::consts::PI, "rad");
/// True and calibrated airspeed: 0.02 m/s a step, up to 655 m/s.
pub const AIRSPEED: Scaling = Scaling::new(0.02, 0.0, "m/s");
/// Mach number: 5e-5 a step, up to 1.64.
pub const MACH: Scaling = Scaling::new(5e-5, 0.0, "1");
/// Angle of attack and sideslip: 5e-5 rad (0.0029°) a step, ±1.64 rad.
pub const FLOW_ANGLE: Scaling = Scaling::new(5e-5, 0.0, "rad");
/// Vertical speed: 0.005 m/s a step, ±164 m/s.
pub const VERTICAL_SPEED: Scaling = Scaling::new(0.005, 0.0, "m/s");
/// Sidestick, pedals and levers: 1e-4 of full travel a step, ±3.28 (their travel is −1..1 or
/// 0..1, so full deflection and the common fractions decode exactly).
pub const PILOT: Scaling = Scaling::new(1e-4, 0.0, "1");
/// Altitude hold target (pressure altitude): 0.25 m a step around 7,000 m, −1,192..15,192 m.
pub const ALTITUDE_TARGET: Scaling = Scaling::new(0.25, 7_000.0, "m");
/// A monitor value of wide dynamic range (θ, J_th) as its decimal logarithm: 0.001 decade
/// (0.23 %) a step, 10^±32.8. See [`encode_log10`].
pub const LOG10: Scaling = Scaling::new(1e-3, 0.0, "log10");
/// An identified fault's size: stuck position or oscillation amplitude (rad, throttles a
/// fraction), runaway rate (rad/s) or remaining efficiency (fraction); 1e-4 a step, ±3.28.
pub const IDENTIFIED_VALUE: Scaling = Scaling::new(1e-4, 0.0, "SI");
/// An identified oscillation's frequency: 0.01 Hz a step, up to 327 Hz.
pub const FREQUENCY: Scaling = Scaling::new(0.01, 0.0, "Hz");

/// The raw value of a [`LOG10`] signal that stands for zero (and anything positive below
/// 10^−32.766, which the bus cannot tell from it).
pub const RAW_LOG10_ZERO: i16 = -32_767;

/// `value` as the raw [`LOG10`] value of its decimal logarithm: zero and negative values (which
/// θ and J_th never are) as [`RAW_LOG10_ZERO`], `NAN` as [`RAW_MISSING`], beyond the range
/// saturated.
pub fn encode_log10(value: f32) -> i16 {
    if value.is_nan() {
        return RAW_MISSING;
    }
    if value <= 0.0 {
        return RAW_LOG10_ZERO;
    }
    LOG10.encode(libm::log10f(value))
}

/// The value of a raw [`LOG10`] signal: [`RAW_LOG10_ZERO`] is 0, [`RAW_MISSING`] `NAN`.
pub fn decode_log10(raw: i16) -> f32 {
    match raw {
        RAW_MISSING => f32::NAN,
        RAW_LOG10_ZERO => 0.0,
        _ => libm::exp10f(LOG10.decode(raw)),
    }
}

/// The scaling of input `input`'s command and measured position.
pub const fn actuator(input: Input) -> Scaling {
    match input.kind() {
        InputKind::Throttle => THROTTLE,
        _ => SURFACE,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fcc::inputs::ACTUATORS;

    #[test]
    fn every_actuator_limit_has_ten_degrees_of_margin() {
        let margin_surface = 10.0f32.to_radians();
        for input in Input::ALL {
            let spec = ACTUATORS[input];
            let scaling = actuator(input);
            let margin = if input.is_surface() {
                margin_surface
            } else {
                0.5
            };
            assert!(scaling.min() <= spec.min - margin, "{}", input.name());
            assert!(scaling.max() >= spec.max + margin, "{}", input.name());
        }
        // The quantisation step of every surface is under 0.002°.
        assert!(SURFACE.factor.to_degrees() < 0.002);
    }

    #[test]
    fn rounds_to_the_nearest_step_and_saturates() {
        assert_eq!(SURFACE.encode(0.0), 0);
        assert_eq!(SURFACE.encode(3e-5), 1);
        assert_eq!(SURFACE.encode(-4.4e-5), -1);
        assert_eq!(SURFACE.encode(4.6e-5), 2);
        assert_eq!(SURFACE.encode(10.0), 32_767);
        assert_eq!(SURFACE.encode(-10.0), -32_767);
        assert_eq!(SURFACE.encode(f32::INFINITY), 32_767);
        assert_eq!(SURFACE.encode(f32::NEG_INFINITY), -32_767);
        assert_eq!(SURFACE.encode(f32::NAN), RAW_MISSING);
        assert!(SURFACE.decode(RAW_MISSING).is_nan());
    }

    fn libm_rounding(steps: f32) -> i16 {
        libm::roundf(steps).clamp(-32_767.0, 32_767.0) as i16
    }

    #[test]
    fn rounding_is_libms_at_halves_negatives_saturation_and_nan() {
        let mut specials = std::vec![
            0.0f32,
            -0.0,
            0.5,
            -0.5,
            0.49999997,
            -0.49999997,
            0.50000006,
            1.5,
            -1.5,
            2.5,
            -2.5,
            32_766.5,
            -32_766.5,
            32_767.0,
            32_767.5,
            -32_767.5,
            32_768.0,
            -32_768.0,
            39_999.5,
            40_000.0,
            40_000.5,
            -40_000.5,
            8_388_607.5,
            8_388_608.0,
            16_777_217.0,
            f32::MAX,
            f32::MIN,
            f32::MIN_POSITIVE,
            -f32::MIN_POSITIVE,
            1e-45,
            -1e-45,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::NAN,
            -f32::NAN,
            f32::from_bits(0x7FC0_0001),
        ];
        // Every half-integer of the raw range and past it, and its neighbours a few steps away.
        for k in -33_000i32..=33_000 {
            let half = k as f32 + 0.5;
            let bits = half.to_bits();
            for d in 0..=3u32 {
                specials.push(f32::from_bits(bits.wrapping_add(d)));
                specials.push(f32::from_bits(bits.wrapping_sub(d)));
            }
            specials.push(k as f32);
        }
        for steps in specials {
            assert_eq!(round_to_raw(steps), libm_rounding(steps), "{steps:e}");
        }
        // A spread over every exponent and sign.
        for bits in (0..=u32::MAX).step_by(4_099) {
            let steps = f32::from_bits(bits);
            assert_eq!(round_to_raw(steps), libm_rounding(steps), "{bits:#x}");
        }
    }

    /// Every one of the 2³² floats (about a minute in release:
    /// `cargo test -p hil-bridge --release -- --ignored every_float`).
    #[test]
    #[ignore]
    fn rounding_is_libms_for_every_float() {
        for bits in 0..=u32::MAX {
            let steps = f32::from_bits(bits);
            assert_eq!(round_to_raw(steps), libm_rounding(steps), "{bits:#x}");
        }
    }

    #[test]
    fn every_raw_value_survives_a_round_trip() {
        for scaling in [
            SURFACE,
            THROTTLE,
            BODY_RATE,
            SPECIFIC_FORCE,
            EULER_ANGLE,
            HEADING,
            AIRSPEED,
            MACH,
            FLOW_ANGLE,
            VERTICAL_SPEED,
            PILOT,
            ALTITUDE_TARGET,
            LOG10,
            IDENTIFIED_VALUE,
            FREQUENCY,
        ] {
            for raw in -32_767..=32_767i16 {
                assert_eq!(
                    scaling.encode(scaling.decode(raw)),
                    raw,
                    "{scaling:?} {raw}"
                );
            }
        }
    }

    #[test]
    fn error_stays_within_half_a_step() {
        // Heading across [0, 2π) without a wrap, at half-step offsets (the quantisation bound).
        let mut heading = 0.0f32;
        while heading < core::f32::consts::TAU {
            let back = HEADING.decode(HEADING.encode(heading));
            assert!(
                (back - heading).abs() <= 0.5 * HEADING.factor + 1e-6,
                "{heading}"
            );
            heading += 0.013;
        }
        let x = 0.25 + 1.5 * SURFACE.factor;
        assert!((SURFACE.decode(SURFACE.encode(x)) - x).abs() <= 0.5 * SURFACE.factor + 1e-7);
    }

    #[test]
    fn pilot_travel_ends_and_halves_decode_exactly() {
        for v in [-1.0f32, -0.5, 0.0, 0.25, 0.5, 1.0] {
            assert_eq!(PILOT.decode(PILOT.encode(v)), v, "{v}");
        }
        // Altitude targets over the request range, within an eighth of a metre.
        for altitude in [-500.0f32, 0.0, 3048.0, 10_000.3, 15_000.0] {
            let back = ALTITUDE_TARGET.decode(ALTITUDE_TARGET.encode(altitude));
            assert!((back - altitude).abs() <= 0.125 + 1e-3, "{altitude} {back}");
        }
    }

    #[test]
    fn log10_keeps_three_digits_over_forty_decades() {
        assert_eq!(encode_log10(1.0), 0);
        assert_eq!(encode_log10(1e-3), -3000);
        assert_eq!(encode_log10(4e-6), -5398); // log10(4e-6) = -5.39794
        assert_eq!(encode_log10(0.0), RAW_LOG10_ZERO);
        assert_eq!(encode_log10(-1.0), RAW_LOG10_ZERO);
        assert_eq!(encode_log10(f32::NAN), RAW_MISSING);
        assert_eq!(encode_log10(f32::INFINITY), 32_767);
        assert_eq!(decode_log10(RAW_LOG10_ZERO), 0.0);
        assert!(decode_log10(RAW_MISSING).is_nan());
        let mut value = 1e-20f32;
        while value < 1e20 {
            let back = decode_log10(encode_log10(value));
            // Half a step of 0.001 decade: 10^0.0005 − 1 = 0.115 %.
            assert!((back / value - 1.0).abs() < 1.2e-3, "{value} {back}");
            value *= 1.37;
        }
    }
}
