//! How an `[[actuator_fault]]` or `[[sensor_fault]]` table is read: every key it may hold, and
//! no other.
//!
//! The faults' own types keep their kind as a flattened, internally tagged enum, which is how
//! they serialise; but serde's `flatten` defeats `deny_unknown_fields`, so a typo such as
//! `t_of_s` would be dropped and the fault would never end. The tables are therefore read
//! through the flat structs here, which refuse any key outside their list, and then through
//! [`TryFrom`], which refuses a parameter that does not belong to the table's `kind` and names
//! one that is missing. Every table that read before reads to the same fault.

use fcc::inputs::Input;
use serde::Deserialize;

use crate::faults::{
    input_by_name, ActuatorFault, ActuatorFaultKind, OscillationMode, SensorChannel, SensorFault,
    SensorFaultKind,
};

/// The `kind` of an actuator fault table.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
enum ActuatorKindName {
    StuckCurrent,
    StuckAt,
    Runaway,
    LossOfEfficiency,
    Oscillatory,
    Disconnected,
    FlameOut,
    ThrottleStuck,
}

impl ActuatorKindName {
    fn name(self) -> &'static str {
        match self {
            Self::StuckCurrent => "stuck_current",
            Self::StuckAt => "stuck_at",
            Self::Runaway => "runaway",
            Self::LossOfEfficiency => "loss_of_efficiency",
            Self::Oscillatory => "oscillatory",
            Self::Disconnected => "disconnected",
            Self::FlameOut => "flame_out",
            Self::ThrottleStuck => "throttle_stuck",
        }
    }
}

/// An `[[actuator_fault]]` table as written: the union of every kind's keys.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct ActuatorFaultTable {
    #[serde(with = "input_by_name")]
    input: Input,
    kind: ActuatorKindName,
    position: Option<f64>,
    rate: Option<f64>,
    factor: Option<f64>,
    mode: Option<OscillationMode>,
    amplitude: Option<f64>,
    frequency_hz: Option<f64>,
    t_on_s: f64,
    #[serde(default)]
    t_off_s: Option<f64>,
}

/// A parameter key of a fault table, present or not.
type Parameter = (&'static str, bool);

/// Refuses a parameter the kind does not take; `takes` lists the ones it does.
fn only(kind: &str, present: &[Parameter], takes: &[&str]) -> Result<(), String> {
    match present
        .iter()
        .find(|(key, given)| *given && !takes.contains(key))
    {
        Some((key, _)) if takes.is_empty() => Err(format!(
            "`{key}` is not a parameter of a {kind} fault (it takes none)"
        )),
        Some((key, _)) => Err(format!(
            "`{key}` is not a parameter of a {kind} fault (it takes {})",
            takes.join(", ")
        )),
        None => Ok(()),
    }
}

/// The parameter `key` a kind needs.
fn needs<T>(value: Option<T>, key: &str) -> Result<T, String> {
    value.ok_or_else(|| format!("missing field `{key}`"))
}

impl TryFrom<ActuatorFaultTable> for ActuatorFault {
    type Error = String;

    fn try_from(table: ActuatorFaultTable) -> Result<Self, String> {
        use ActuatorKindName as K;
        let present = [
            ("position", table.position.is_some()),
            ("rate", table.rate.is_some()),
            ("factor", table.factor.is_some()),
            ("mode", table.mode.is_some()),
            ("amplitude", table.amplitude.is_some()),
            ("frequency_hz", table.frequency_hz.is_some()),
        ];
        let takes: &[&str] = match table.kind {
            K::StuckAt => &["position"],
            K::Runaway => &["rate"],
            K::LossOfEfficiency => &["factor"],
            K::Oscillatory => &["mode", "amplitude", "frequency_hz"],
            K::StuckCurrent | K::Disconnected | K::FlameOut | K::ThrottleStuck => &[],
        };
        only(table.kind.name(), &present, takes)?;
        let kind = match table.kind {
            K::StuckCurrent => ActuatorFaultKind::StuckCurrent,
            K::StuckAt => ActuatorFaultKind::StuckAt {
                position: needs(table.position, "position")?,
            },
            K::Runaway => ActuatorFaultKind::Runaway {
                rate: needs(table.rate, "rate")?,
            },
            K::LossOfEfficiency => ActuatorFaultKind::LossOfEfficiency {
                factor: needs(table.factor, "factor")?,
            },
            K::Oscillatory => ActuatorFaultKind::Oscillatory {
                mode: needs(table.mode, "mode")?,
                amplitude: needs(table.amplitude, "amplitude")?,
                frequency_hz: needs(table.frequency_hz, "frequency_hz")?,
            },
            K::Disconnected => ActuatorFaultKind::Disconnected,
            K::FlameOut => ActuatorFaultKind::FlameOut,
            K::ThrottleStuck => ActuatorFaultKind::ThrottleStuck,
        };
        Ok(ActuatorFault {
            input: table.input,
            kind,
            t_on_s: table.t_on_s,
            t_off_s: table.t_off_s,
        })
    }
}

/// The `kind` of a sensor fault table.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
enum SensorKindName {
    Bias,
    Drift,
    Stuck,
    NoiseIncrease,
    LossOfSignal,
}

impl SensorKindName {
    fn name(self) -> &'static str {
        match self {
            Self::Bias => "bias",
            Self::Drift => "drift",
            Self::Stuck => "stuck",
            Self::NoiseIncrease => "noise_increase",
            Self::LossOfSignal => "loss_of_signal",
        }
    }
}

/// A `[[sensor_fault]]` table as written: the union of every kind's keys.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct SensorFaultTable {
    sensor: SensorChannel,
    kind: SensorKindName,
    bias: Option<f64>,
    rate: Option<f64>,
    factor: Option<f64>,
    t_on_s: f64,
    #[serde(default)]
    t_off_s: Option<f64>,
}

impl TryFrom<SensorFaultTable> for SensorFault {
    type Error = String;

    fn try_from(table: SensorFaultTable) -> Result<Self, String> {
        use SensorKindName as K;
        let present = [
            ("bias", table.bias.is_some()),
            ("rate", table.rate.is_some()),
            ("factor", table.factor.is_some()),
        ];
        let takes: &[&str] = match table.kind {
            K::Bias => &["bias"],
            K::Drift => &["rate"],
            K::NoiseIncrease => &["factor"],
            K::Stuck | K::LossOfSignal => &[],
        };
        only(table.kind.name(), &present, takes)?;
        let kind = match table.kind {
            K::Bias => SensorFaultKind::Bias {
                bias: needs(table.bias, "bias")?,
            },
            K::Drift => SensorFaultKind::Drift {
                rate: needs(table.rate, "rate")?,
            },
            K::Stuck => SensorFaultKind::Stuck,
            K::NoiseIncrease => SensorFaultKind::NoiseIncrease {
                factor: needs(table.factor, "factor")?,
            },
            K::LossOfSignal => SensorFaultKind::LossOfSignal,
        };
        Ok(SensorFault {
            sensor: table.sensor,
            kind,
            t_on_s: table.t_on_s,
            t_off_s: table.t_off_s,
        })
    }
}

#[cfg(test)]
mod tests {
    use crate::faults::{ActuatorFault, SensorFault};
    use serde::Deserialize;

    // Its fields are never read: the tests want its refusals.
    #[allow(dead_code)]
    #[derive(Deserialize)]
    struct Schedule {
        #[serde(default)]
        actuator_fault: Vec<ActuatorFault>,
        #[serde(default)]
        sensor_fault: Vec<SensorFault>,
    }

    fn refusal(text: &str) -> String {
        match toml::from_str::<Schedule>(text) {
            Ok(_) => panic!("accepted: {text}"),
            Err(error) => error.to_string(),
        }
    }

    #[test]
    fn a_typo_inside_an_actuator_fault_table_is_refused() {
        let text = "[[actuator_fault]]\ninput = \"rudder\"\nkind = \"stuck_current\"\n\
                    t_on_s = 1.0\nt_of_s = 2.0\n";
        let error = refusal(text);
        assert!(error.contains("unknown field `t_of_s`"), "{error}");
        assert!(error.contains("line 5"), "{error}");
    }

    #[test]
    fn a_typo_inside_a_sensor_fault_table_is_refused() {
        let text = "[[sensor_fault]]\nsensor = \"pitch_rate\"\nkind = \"bias\"\nbias = 0.1\n\
                    t_on_s = 1.0\nbais = 0.2\n";
        let error = refusal(text);
        assert!(error.contains("unknown field `bais`"), "{error}");
    }

    #[test]
    fn a_parameter_of_another_fault_kind_is_refused() {
        let text = "[[actuator_fault]]\ninput = \"rudder\"\nkind = \"stuck_at\"\n\
                    position = 0.1\nrate = 0.2\nt_on_s = 1.0\n";
        let error = refusal(text);
        assert!(
            error.contains("`rate` is not a parameter of a stuck_at fault (it takes position)"),
            "{error}"
        );
        let text = "[[sensor_fault]]\nsensor = \"roll\"\nkind = \"stuck\"\nbias = 0.1\n\
                    t_on_s = 1.0\n";
        let error = refusal(text);
        assert!(
            error.contains("`bias` is not a parameter of a stuck fault"),
            "{error}"
        );
    }

    #[test]
    fn a_missing_fault_parameter_is_named() {
        let text = "[[actuator_fault]]\ninput = \"rudder\"\nkind = \"oscillatory\"\n\
                    mode = \"solid\"\namplitude = 0.1\nt_on_s = 1.0\n";
        let error = refusal(text);
        assert!(error.contains("missing field `frequency_hz`"), "{error}");
    }
}
