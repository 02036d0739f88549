//! Scheduled actuator and sensor faults: what they are and when they act.
//!
//! Owns the fault descriptions a scenario file names (serde, snake_case tags) and their checks.
//! Every fault acts from `t_on_s` (inclusive) to `t_off_s` (exclusive, `None` = to the end); after
//! `t_off_s` the device works normally again. The actuator faults are the "additional inputs f"
//! of eq. (7) in the source document (section 3.1.1). Their effect is modelled by the host's
//! plant (`plant::actuators`, `plant::sensors`); the sensor channels' order here
//! ([`SensorChannel::index`]) is the order of the plant's sensor arrays.

use fcc::inputs::{Input, InputKind};
use serde::{Deserialize, Serialize};

/// Whether an oscillatory failure adds to the position or replaces it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum OscillationMode {
    /// Added to the healthy position (a fault in the command path).
    Liquid,
    /// Replaces the position (the surface oscillates about neutral).
    Solid,
}

/// What goes wrong with an actuator.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum ActuatorFaultKind {
    /// Jammed at its position at `t_on_s`.
    StuckCurrent,
    /// Jammed at `position` (rad, or N1 fraction), reached at once.
    StuckAt {
        /// The jammed position.
        position: f64,
    },
    /// Moves at `rate` (rad/s, signed) until it reaches a stop.
    Runaway {
        /// Runaway rate, signed (rad/s, or fraction/s).
        rate: f64,
    },
    /// The surface's aerodynamic effect (or the engine's thrust) is scaled by `factor`; its
    /// position, and the sensor reading it, are unchanged.
    LossOfEfficiency {
        /// Remaining effectiveness, 0 (none) to 1 (healthy).
        factor: f64,
    },
    /// Oscillatory failure case of `amplitude` (rad) at `frequency_hz`.
    Oscillatory {
        /// Liquid (added) or solid (replacing).
        mode: OscillationMode,
        /// Amplitude (rad, or N1 fraction).
        amplitude: f64,
        /// Frequency (Hz).
        frequency_hz: f64,
    },
    /// Disconnected from its actuator: the surface floats to its zero hinge moment angle.
    Disconnected,
    /// The engine flames out: N1 spools down to windmill, thrust is lost (throttles only).
    FlameOut,
    /// The throttle lever is stuck where it was at `t_on_s` (throttles only).
    ThrottleStuck,
}

/// One scheduled actuator fault. Read through a flat table that refuses unknown keys
/// (`fault_entry`), since `flatten` would let them through.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "crate::fault_entry::ActuatorFaultTable")]
pub struct ActuatorFault {
    /// The input whose actuator fails, by its project-wide name in files.
    #[serde(with = "input_by_name")]
    pub input: Input,
    /// What happens.
    #[serde(flatten)]
    pub kind: ActuatorFaultKind,
    /// Activation time (s).
    pub t_on_s: f64,
    /// Deactivation time (s); `None`: never.
    #[serde(default)]
    pub t_off_s: Option<f64>,
}

/// The measured signals a sensor fault can hit.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
#[allow(missing_docs)]
pub enum SensorChannel {
    RollRate,
    PitchRate,
    YawRate,
    SpecificForceX,
    SpecificForceY,
    SpecificForceZ,
    Roll,
    Pitch,
    Heading,
    TrueAirspeed,
    CalibratedAirspeed,
    Mach,
    Altitude,
    VerticalSpeed,
    Alpha,
    Beta,
    /// The position sensor of one actuator (`{ actuator_position = "rudder" }` in TOML).
    ActuatorPosition(#[serde(with = "input_by_name")] Input),
}

/// Number of sensor channels: 16 flight sensors and one position sensor per input.
pub const CHANNEL_COUNT: usize = 16 + fcc::inputs::INPUT_COUNT;

impl ActuatorFaultKind {
    /// The kind's `kind` key in a scenario file (`stuck_at`, `runaway`, ...), as serde writes it.
    pub const fn name(&self) -> &'static str {
        match self {
            ActuatorFaultKind::StuckCurrent => "stuck_current",
            ActuatorFaultKind::StuckAt { .. } => "stuck_at",
            ActuatorFaultKind::Runaway { .. } => "runaway",
            ActuatorFaultKind::LossOfEfficiency { .. } => "loss_of_efficiency",
            ActuatorFaultKind::Oscillatory { .. } => "oscillatory",
            ActuatorFaultKind::Disconnected => "disconnected",
            ActuatorFaultKind::FlameOut => "flame_out",
            ActuatorFaultKind::ThrottleStuck => "throttle_stuck",
        }
    }
}

impl SensorChannel {
    /// The channel's index into the plant's sensor arrays.
    #[inline]
    pub const fn index(self) -> usize {
        match self {
            SensorChannel::RollRate => 0,
            SensorChannel::PitchRate => 1,
            SensorChannel::YawRate => 2,
            SensorChannel::SpecificForceX => 3,
            SensorChannel::SpecificForceY => 4,
            SensorChannel::SpecificForceZ => 5,
            SensorChannel::Roll => 6,
            SensorChannel::Pitch => 7,
            SensorChannel::Heading => 8,
            SensorChannel::TrueAirspeed => 9,
            SensorChannel::CalibratedAirspeed => 10,
            SensorChannel::Mach => 11,
            SensorChannel::Altitude => 12,
            SensorChannel::VerticalSpeed => 13,
            SensorChannel::Alpha => 14,
            SensorChannel::Beta => 15,
            SensorChannel::ActuatorPosition(input) => 16 + input.index(),
        }
    }
}

/// What goes wrong with a sensor.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum SensorFaultKind {
    /// A constant `bias` added (channel units).
    Bias {
        /// The bias.
        bias: f64,
    },
    /// A bias growing at `rate` per second from `t_on_s`.
    Drift {
        /// Drift rate (channel units per second).
        rate: f64,
    },
    /// The reading freezes at its value at `t_on_s`.
    Stuck,
    /// The noise standard deviation is multiplied by `factor`.
    NoiseIncrease {
        /// Noise multiplier (≥ 0).
        factor: f64,
    },
    /// No signal: the reading is NaN.
    LossOfSignal,
}

/// One scheduled sensor fault, read as [`ActuatorFault`] is.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(try_from = "crate::fault_entry::SensorFaultTable")]
pub struct SensorFault {
    /// The channel that fails.
    pub sensor: SensorChannel,
    /// What happens.
    #[serde(flatten)]
    pub kind: SensorFaultKind,
    /// Activation time (s).
    pub t_on_s: f64,
    /// Deactivation time (s); `None`: never.
    #[serde(default)]
    pub t_off_s: Option<f64>,
}

/// Why a fault schedule was refused.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum FaultError {
    /// `t_on_s` is not finite and non-negative, or `t_off_s` is not after it.
    #[error("fault {index}: activation and deactivation times must satisfy 0 <= t_on_s < t_off_s")]
    Times {
        /// Position in the schedule.
        index: usize,
    },
    /// An engine-only fault on a surface, or a surface-only fault on a throttle.
    #[error("fault {index}: this kind of fault does not apply to input {input}")]
    WrongDevice {
        /// Position in the schedule.
        index: usize,
        /// The input named.
        input: &'static str,
    },
    /// A parameter is out of its range (non-finite, negative amplitude or factor, frequency
    /// at or above half the plant rate).
    #[error("fault {index}: {field} out of range")]
    Parameter {
        /// Position in the schedule.
        index: usize,
        /// The parameter's key.
        field: &'static str,
    },
}

fn times_ok(t_on_s: f64, t_off_s: Option<f64>) -> bool {
    t_on_s.is_finite() && t_on_s >= 0.0 && t_off_s.is_none_or(|off| off > t_on_s)
}

/// True while a fault active from `t_on_s` to `t_off_s` acts at time `t_s`.
pub fn is_active(t_s: f64, t_on_s: f64, t_off_s: Option<f64>) -> bool {
    t_s >= t_on_s && t_off_s.is_none_or(|off| t_s < off)
}

impl ActuatorFault {
    /// Check one fault (`index` names it in the error) for a plant running at `plant_rate_hz`.
    pub fn check(&self, index: usize, plant_rate_hz: f64) -> Result<(), FaultError> {
        if !times_ok(self.t_on_s, self.t_off_s) {
            return Err(FaultError::Times { index });
        }
        let throttle = self.input.kind() == InputKind::Throttle;
        let engine_only = matches!(
            self.kind,
            ActuatorFaultKind::FlameOut | ActuatorFaultKind::ThrottleStuck
        );
        if engine_only != throttle && (engine_only || self.kind == ActuatorFaultKind::Disconnected)
        {
            return Err(FaultError::WrongDevice {
                index,
                input: self.input.name(),
            });
        }
        let refused = |field| Err(FaultError::Parameter { index, field });
        match self.kind {
            ActuatorFaultKind::StuckAt { position } if !position.is_finite() => refused("position"),
            ActuatorFaultKind::Runaway { rate } if !(rate.is_finite() && rate != 0.0) => {
                refused("rate")
            }
            ActuatorFaultKind::LossOfEfficiency { factor }
                if !(factor.is_finite() && (0.0..=1.0).contains(&factor)) =>
            {
                refused("factor")
            }
            ActuatorFaultKind::Oscillatory { amplitude, .. }
                if !(amplitude.is_finite() && amplitude >= 0.0) =>
            {
                refused("amplitude")
            }
            ActuatorFaultKind::Oscillatory { frequency_hz, .. }
                if !(frequency_hz.is_finite()
                    && frequency_hz > 0.0
                    && frequency_hz < 0.5 * plant_rate_hz) =>
            {
                refused("frequency_hz")
            }
            _ => Ok(()),
        }
    }
}

impl SensorFault {
    /// Check one fault (`index` names it in the error).
    pub fn check(&self, index: usize) -> Result<(), FaultError> {
        if !times_ok(self.t_on_s, self.t_off_s) {
            return Err(FaultError::Times { index });
        }
        let refused = |field| Err(FaultError::Parameter { index, field });
        match self.kind {
            SensorFaultKind::Bias { bias } if !bias.is_finite() => refused("bias"),
            SensorFaultKind::Drift { rate } if !rate.is_finite() => refused("rate"),
            SensorFaultKind::NoiseIncrease { factor } if !(factor.is_finite() && factor >= 0.0) => {
                refused("factor")
            }
            _ => Ok(()),
        }
    }
}

/// Serialise an [`Input`] by its project-wide name (`aileron_inner_left`, `throttle_3`).
pub mod input_by_name {
    use fcc::inputs::Input;
    use serde::{Deserialize, Deserializer, Serializer};

    /// Write the input's name.
    pub fn serialize<S: Serializer>(input: &Input, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_str(input.name())
    }

    /// Read an input by name; an unknown name is an error naming it.
    pub fn deserialize<'de, D: Deserializer<'de>>(deserializer: D) -> Result<Input, D::Error> {
        let name = String::deserialize(deserializer)?;
        Input::from_name(&name)
            .ok_or_else(|| serde::de::Error::custom(format!("unknown input {name:?}")))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_kind_names_itself_as_serde_tags_it() {
        let kinds = [
            ActuatorFaultKind::StuckCurrent,
            ActuatorFaultKind::StuckAt { position: 0.1 },
            ActuatorFaultKind::Runaway { rate: 0.01 },
            ActuatorFaultKind::LossOfEfficiency { factor: 0.5 },
            ActuatorFaultKind::Oscillatory {
                mode: OscillationMode::Liquid,
                amplitude: 0.01,
                frequency_hz: 1.0,
            },
            ActuatorFaultKind::Disconnected,
            ActuatorFaultKind::FlameOut,
            ActuatorFaultKind::ThrottleStuck,
        ];
        for kind in kinds {
            let written = toml::to_string(&kind).expect("serialises");
            assert!(
                written.starts_with(&format!("kind = \"{}\"", kind.name())),
                "{written}"
            );
        }
    }

    #[derive(Deserialize, Serialize)]
    struct Schedule {
        actuator: Vec<ActuatorFault>,
        sensor: Vec<SensorFault>,
    }

    #[test]
    fn faults_read_from_scenario_toml_with_snake_case_tags() {
        let text = r#"
            [[actuator]]
            input = "aileron_inner_left"
            kind = "oscillatory"
            mode = "liquid"
            amplitude = 0.02
            frequency_hz = 3.0
            t_on_s = 10.0
            t_off_s = 20.0
            [[actuator]]
            input = "throttle_1"
            kind = "flame_out"
            t_on_s = 5.0
            [[sensor]]
            sensor = { actuator_position = "rudder" }
            kind = "bias"
            bias = 0.01
            t_on_s = 1.0
            [[sensor]]
            sensor = "pitch_rate"
            kind = "loss_of_signal"
            t_on_s = 2.0
        "#;
        let schedule: Schedule = toml::from_str(text).expect("scenario parses");
        assert_eq!(schedule.actuator[0].input, Input::AileronInnerLeft);
        assert_eq!(
            schedule.actuator[0].kind,
            ActuatorFaultKind::Oscillatory {
                mode: OscillationMode::Liquid,
                amplitude: 0.02,
                frequency_hz: 3.0
            }
        );
        assert_eq!(schedule.actuator[1].t_off_s, None);
        assert_eq!(
            schedule.sensor[0].sensor,
            SensorChannel::ActuatorPosition(Input::Rudder)
        );
        assert_eq!(schedule.sensor[1].sensor.index(), 1);
        let back = toml::to_string(&schedule).expect("serialises");
        let again: Schedule = toml::from_str(&back).expect("round trip");
        assert_eq!(again.actuator, schedule.actuator);
        assert!(toml::from_str::<Schedule>(&text.replace("throttle_1", "throttle_9")).is_err());
    }

    #[test]
    fn checks_refuse_engine_faults_on_surfaces_and_bad_times() {
        let fault = |input, kind, t_on_s, t_off_s| ActuatorFault {
            input,
            kind,
            t_on_s,
            t_off_s,
        };
        let flame_out_rudder = fault(Input::Rudder, ActuatorFaultKind::FlameOut, 1.0, None);
        assert!(matches!(
            flame_out_rudder.check(0, 1000.0),
            Err(FaultError::WrongDevice { .. })
        ));
        let backwards = fault(
            Input::Rudder,
            ActuatorFaultKind::StuckCurrent,
            5.0,
            Some(4.0),
        );
        assert_eq!(
            backwards.check(3, 1000.0),
            Err(FaultError::Times { index: 3 })
        );
        let ok = fault(
            Input::Throttle2,
            ActuatorFaultKind::ThrottleStuck,
            0.0,
            Some(1.0),
        );
        assert_eq!(ok.check(0, 1000.0), Ok(()));
        assert!(is_active(0.5, 0.0, Some(1.0)) && !is_active(1.0, 0.0, Some(1.0)));
    }
}
