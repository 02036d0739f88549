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
        let steps = libm::roundf((physical - self.offset) / self.factor);
        // `as` saturates (and the clamp keeps RAW_MISSING reserved).
        steps.clamp(-32_767.0, 32_767.0) as i16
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
            let spec = ACTUATORS[input.index()];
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
}
