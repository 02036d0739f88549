//! The FDD configuration file (TOML): how users declare an FDD system, and its translation
//! into the firmware's validated [`FddConfig`].
//!
//! Every channel key is optional except `input`: a channel takes its values from the file's
//! `[defaults]` table, then from the standard channel of its input
//! ([`fcc::fdd::ChannelConfig::standard`]: the actuator table's limits and τ, the documented
//! evaluator and threshold). A file therefore says only what differs:
//!
//! ```toml
//! ts_s = 0.01
//!
//! [defaults]
//! evaluator = { kind = "sliding_window", alpha = 0.0, beta = 1.0, window_s = 0.5 }
//! threshold = 4e-6
//!
//! [[channel]]
//! input = "aileron_inner_left"
//!
//! [[channel]]
//! input = "rudder"
//! evaluator = { kind = "narendra", alpha = 0.0, beta = 1.0, gamma = 2.0 }
//! threshold = 1e-5
//! ```
//!
//! Syntax errors and unknown keys or input names are reported with their line and column;
//! values that parse but cannot run (a negative threshold, a window longer than the firmware
//! holds) are reported with the channel they belong to.

use std::path::Path;

use fcc::fdd::config::{ActuatorModelConfig, IsolationConfig, SignatureFault};
use fcc::fdd::damage::DamageConfig;
use fcc::fdd::oscillation::OscillationConfig;
use fcc::fdd::sensors::{FlightSensor, RelationConfig, SensorMonitorConfig};
use fcc::fdd::{ChannelConfig, EvaluatorConfig, FddConfig};
use fcc::inputs::Input;
use serde::{Deserialize, Serialize};

use crate::error::InputError;

/// An evaluator as the file writes it.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum EvaluatorFile {
    /// Eq. (1–2).
    SlidingWindow {
        /// α.
        alpha: f32,
        /// β.
        beta: f32,
        /// T (s).
        window_s: f32,
    },
    /// Eq. (3–4).
    Narendra {
        /// α.
        alpha: f32,
        /// β.
        beta: f32,
        /// γ (1/s).
        gamma: f32,
    },
}

impl From<EvaluatorFile> for EvaluatorConfig {
    fn from(file: EvaluatorFile) -> Self {
        match file {
            EvaluatorFile::SlidingWindow {
                alpha,
                beta,
                window_s,
            } => EvaluatorConfig::SlidingWindow {
                alpha,
                beta,
                window_s,
            },
            EvaluatorFile::Narendra { alpha, beta, gamma } => {
                EvaluatorConfig::Narendra { alpha, beta, gamma }
            }
        }
    }
}

impl From<EvaluatorConfig> for EvaluatorFile {
    fn from(config: EvaluatorConfig) -> Self {
        match config {
            EvaluatorConfig::SlidingWindow {
                alpha,
                beta,
                window_s,
            } => EvaluatorFile::SlidingWindow {
                alpha,
                beta,
                window_s,
            },
            EvaluatorConfig::Narendra { alpha, beta, gamma } => {
                EvaluatorFile::Narendra { alpha, beta, gamma }
            }
        }
    }
}

/// A `[[channel]]` entry, or the `[defaults]` table (which names no input).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ChannelValues {
    /// The monitored input, by name (required in `[[channel]]`, refused in `[defaults]`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub input: Option<Input>,
    /// Actuator time constant τ (s).
    pub tau_s: Option<f32>,
    /// How far the real τ may be from it, relative (0.25: ±25 %).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tau_uncertainty: Option<f32>,
    /// Lower position limit (rad, or throttle fraction).
    pub min: Option<f32>,
    /// Upper position limit (rad, or throttle fraction).
    pub max: Option<f32>,
    /// Rate limit (per second).
    pub rate_max: Option<f32>,
    /// The evaluator.
    pub evaluator: Option<EvaluatorFile>,
    /// J_th.
    pub threshold: Option<f32>,
    /// Confirmation time (s).
    pub confirmation_s: Option<f32>,
    /// Clear dwell (s).
    pub clear_dwell_s: Option<f32>,
    /// Identification window (s).
    pub identification_window_s: Option<f32>,
    /// Position sensor noise σ.
    pub noise_sigma: Option<f32>,
}

impl ChannelValues {
    fn or(&self, fallback: &ChannelValues) -> ChannelValues {
        ChannelValues {
            input: self.input,
            tau_s: self.tau_s.or(fallback.tau_s),
            tau_uncertainty: self.tau_uncertainty.or(fallback.tau_uncertainty),
            min: self.min.or(fallback.min),
            max: self.max.or(fallback.max),
            rate_max: self.rate_max.or(fallback.rate_max),
            evaluator: self.evaluator.or(fallback.evaluator),
            threshold: self.threshold.or(fallback.threshold),
            confirmation_s: self.confirmation_s.or(fallback.confirmation_s),
            clear_dwell_s: self.clear_dwell_s.or(fallback.clear_dwell_s),
            identification_window_s: self
                .identification_window_s
                .or(fallback.identification_window_s),
            noise_sigma: self.noise_sigma.or(fallback.noise_sigma),
        }
    }

    fn resolve(&self, input: Input, ts_s: f32) -> ChannelConfig {
        let standard = ChannelConfig::standard(input, ts_s);
        ChannelConfig {
            input,
            actuator: ActuatorModelConfig {
                min: self.min.unwrap_or(standard.actuator.min),
                max: self.max.unwrap_or(standard.actuator.max),
                rate_max: self.rate_max.unwrap_or(standard.actuator.rate_max),
                tau_s: self.tau_s.unwrap_or(standard.actuator.tau_s),
                tau_uncertainty: self
                    .tau_uncertainty
                    .unwrap_or(standard.actuator.tau_uncertainty),
            },
            evaluator: self
                .evaluator
                .map(EvaluatorConfig::from)
                .unwrap_or(standard.evaluator),
            threshold: self.threshold.unwrap_or(standard.threshold),
            confirmation_s: self.confirmation_s.unwrap_or(standard.confirmation_s),
            clear_dwell_s: self.clear_dwell_s.unwrap_or(standard.clear_dwell_s),
            identification_window_s: self
                .identification_window_s
                .unwrap_or(standard.identification_window_s),
            noise_sigma: self.noise_sigma.unwrap_or(standard.noise_sigma),
        }
    }
}

/// One fault of a weak-isolation signature matrix.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SignatureFile {
    /// The device excluded when this signature matches.
    pub input: Input,
    /// The channels whose residual responds to the fault.
    pub responds: Vec<Input>,
}

/// The `[isolation]` table.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum IsolationFile {
    /// Each channel names its own device.
    #[default]
    Strong,
    /// Match the decision vector against the signatures.
    Weak {
        /// The coded faults.
        fault: Vec<SignatureFile>,
    },
}

/// The longest duration an FDD file may name (s): time constants, windows, confirmation and
/// dwell times, timeouts. Ten minutes is far past any monitoring's use, and a typo'd `1e9`
/// (a window of 10^11 samples, a fault never confirmed) is refused with its field.
pub const MAX_FDD_DURATION_S: f32 = 600.0;

/// The whole file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FddFile {
    /// FCC sample time (s).
    pub ts_s: f32,
    /// How long a missing position counts as no information before it is a fault (s).
    #[serde(default = "default_signal_timeout")]
    pub signal_timeout_s: f32,
    /// Values every channel starts from.
    #[serde(default)]
    pub defaults: ChannelValues,
    /// The monitored channels.
    #[serde(default)]
    pub channel: Vec<ChannelValues>,
    /// The isolation scheme.
    #[serde(default)]
    pub isolation: IsolationFile,
    /// The system-wide monitoring of the flight sensors (absent: the standard one).
    #[serde(default)]
    pub flight_sensors: Option<FlightSensorsFile>,
    /// The surfaces' oscillatory-failure monitor (absent: the standard one).
    #[serde(default)]
    pub oscillation: Option<OscillationFile>,
    /// The system-wide monitoring of the surfaces' effectiveness (absent: the standard one),
    /// each key optional over [`DamageConfig::standard`]:
    ///
    /// ```toml
    /// [surface_damage]
    /// factor_threshold = 0.6
    /// window_s = 5.0
    /// ```
    #[serde(default)]
    pub surface_damage: Option<DamageConfig>,
}

/// `[oscillation]`: the oscillatory-failure monitor, each key optional over
/// [`OscillationConfig::standard`] at the file's `ts_s`.
///
/// ```toml
/// [oscillation]
/// amplitude_rad = 0.002
/// min_frequency_hz = 0.5
/// max_frequency_hz = 15.0
/// half_periods = 5
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OscillationFile {
    /// False: the energy evaluator alone decides.
    #[serde(default)]
    pub enabled: Option<bool>,
    /// The amplitude threshold (rad).
    #[serde(default)]
    pub amplitude_rad: Option<f32>,
    /// The lowest monitored frequency (Hz).
    #[serde(default)]
    pub min_frequency_hz: Option<f32>,
    /// The highest monitored frequency (Hz).
    #[serde(default)]
    pub max_frequency_hz: Option<f32>,
    /// Counted half periods that make an oscillation.
    #[serde(default)]
    pub half_periods: Option<u8>,
}

impl OscillationFile {
    fn resolve(&self, ts_s: f32) -> OscillationConfig {
        let standard = OscillationConfig::standard(ts_s);
        OscillationConfig {
            enabled: self.enabled.unwrap_or(standard.enabled),
            amplitude_rad: self.amplitude_rad.unwrap_or(standard.amplitude_rad),
            min_frequency_hz: self.min_frequency_hz.unwrap_or(standard.min_frequency_hz),
            max_frequency_hz: self.max_frequency_hz.unwrap_or(standard.max_frequency_hz),
            half_periods: self.half_periods.unwrap_or(standard.half_periods),
        }
    }

    /// The section that declares `config` in full.
    fn of(config: &OscillationConfig) -> OscillationFile {
        OscillationFile {
            enabled: Some(config.enabled),
            amplitude_rad: Some(config.amplitude_rad),
            min_frequency_hz: Some(config.min_frequency_hz),
            max_frequency_hz: Some(config.max_frequency_hz),
            half_periods: Some(config.half_periods),
        }
    }
}

/// `[flight_sensors]`: the flight-sensor monitoring, each key optional over
/// [`SensorMonitorConfig::standard`].
///
/// ```toml
/// [flight_sensors]
/// enabled = true
/// relations = { gyro_bias_rad_s = 0.002, flight_path_rad = 0.06 }
///
/// [[flight_sensors.sensor]]
/// name = "alpha"
/// noise_sigma = 0.003
/// ```
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FlightSensorsFile {
    /// False: readings are flown as they come, nothing isolated or replaced.
    #[serde(default = "enabled_by_default")]
    pub enabled: bool,
    /// The relations' thresholds and filters.
    #[serde(default)]
    pub relations: RelationConfig,
    /// Per-sensor signal checks that differ from the standard.
    #[serde(default)]
    pub sensor: Vec<SensorSignalFile>,
}

fn enabled_by_default() -> bool {
    true
}

/// `[[flight_sensors.sensor]]`: one sensor's signal checks.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SensorSignalFile {
    /// The sensor, by its scenario name (`pitch_rate`, `alpha`, ...).
    pub name: String,
    /// Its nominal noise standard deviation (0 disables the frozen and noise checks).
    #[serde(default)]
    pub noise_sigma: Option<f32>,
    /// How long an unchanged reading takes to be stuck (s).
    #[serde(default)]
    pub frozen_s: Option<f32>,
    /// The noise factor that is a noise increase.
    #[serde(default)]
    pub noise_factor: Option<f32>,
}

impl FlightSensorsFile {
    fn resolve(&self) -> Result<SensorMonitorConfig, String> {
        let mut config = SensorMonitorConfig::standard();
        config.enabled = self.enabled;
        config.relations = self.relations;
        for entry in &self.sensor {
            let sensor = FlightSensor::ALL
                .into_iter()
                .find(|s| s.name() == entry.name)
                .ok_or_else(|| {
                    let names: Vec<&str> = FlightSensor::ALL.iter().map(|s| s.name()).collect();
                    format!(
                        "flight_sensors: unknown sensor `{}` (one of {})",
                        entry.name,
                        names.join(", ")
                    )
                })?;
            let signal = &mut config.signals[sensor.index()];
            signal.noise_sigma = entry.noise_sigma.unwrap_or(signal.noise_sigma);
            signal.frozen_s = entry.frozen_s.unwrap_or(signal.frozen_s);
            signal.noise_factor = entry.noise_factor.unwrap_or(signal.noise_factor);
        }
        Ok(config)
    }

    /// The section that declares `config` in full.
    fn of(config: &SensorMonitorConfig) -> FlightSensorsFile {
        FlightSensorsFile {
            enabled: config.enabled,
            relations: config.relations,
            sensor: FlightSensor::ALL
                .iter()
                .zip(config.signals.iter())
                .map(|(s, c)| SensorSignalFile {
                    name: s.name().to_owned(),
                    noise_sigma: Some(c.noise_sigma),
                    frozen_s: Some(c.frozen_s),
                    noise_factor: Some(c.noise_factor),
                })
                .collect(),
        }
    }
}

fn default_signal_timeout() -> f32 {
    0.1
}

impl FddFile {
    /// Parses the text of a file; `origin` names it in errors.
    pub fn parse(text: &str, origin: &str) -> Result<FddFile, InputError> {
        toml::from_str(text).map_err(|e| InputError::new(format!("{origin}: {e}")))
    }

    /// Every duration the file names, by field, for the bound check.
    fn durations(&self) -> Vec<(String, f32)> {
        let mut durations = vec![
            ("ts_s".to_string(), self.ts_s),
            ("signal_timeout_s".to_string(), self.signal_timeout_s),
        ];
        let tables = std::iter::once(("[defaults]".to_string(), &self.defaults)).chain(
            self.channel
                .iter()
                .enumerate()
                .map(|(k, c)| (format!("[[channel]] number {}", k + 1), c)),
        );
        for (table, values) in tables {
            let window_s = match values.evaluator {
                Some(EvaluatorFile::SlidingWindow { window_s, .. }) => Some(window_s),
                _ => None,
            };
            for (field, value) in [
                ("tau_s", values.tau_s),
                ("confirmation_s", values.confirmation_s),
                ("clear_dwell_s", values.clear_dwell_s),
                ("identification_window_s", values.identification_window_s),
                ("evaluator.window_s", window_s),
            ] {
                if let Some(value) = value {
                    durations.push((format!("{table} {field}"), value));
                }
            }
        }
        for sensor in self.flight_sensors.iter().flat_map(|f| &f.sensor) {
            if let Some(frozen_s) = sensor.frozen_s {
                durations.push((
                    format!("flight_sensors.sensor {} frozen_s", sensor.name),
                    frozen_s,
                ));
            }
        }
        durations
    }

    /// The validated firmware configuration this file declares.
    pub fn to_config(&self, origin: &str) -> Result<FddConfig, InputError> {
        let invalid = |what: String| InputError::new(format!("{origin}: {what}"));
        for (field, value) in self.durations() {
            if !(value.is_finite() && value <= MAX_FDD_DURATION_S) {
                return Err(invalid(format!(
                    "{field} = {value} must be a finite duration of at most {MAX_FDD_DURATION_S} s"
                )));
            }
        }
        if self.channel.len() > fcc::fdd::MAX_CHANNELS {
            return Err(invalid(format!(
                "{} channels declared; at most {} can be monitored",
                self.channel.len(),
                fcc::fdd::MAX_CHANNELS
            )));
        }
        if self.defaults.input.is_some() {
            return Err(invalid("[defaults] must not name an input".into()));
        }
        let mut channels = heapless::Vec::new();
        for (k, channel) in self.channel.iter().enumerate() {
            let input = channel
                .input
                .ok_or_else(|| invalid(format!("[[channel]] number {} has no input", k + 1)))?;
            let _ = channels.push(channel.or(&self.defaults).resolve(input, self.ts_s));
        }
        let isolation = match &self.isolation {
            IsolationFile::Strong => IsolationConfig::Strong,
            IsolationFile::Weak { fault } => {
                let mut faults = heapless::Vec::new();
                for f in fault {
                    let mut signature = 0u32;
                    for responding in &f.responds {
                        let k = self
                            .channel
                            .iter()
                            .position(|c| c.input == Some(*responding))
                            .ok_or_else(|| {
                                invalid(format!(
                                    "isolation fault {}: {} is not a monitored channel",
                                    f.input.name(),
                                    responding.name()
                                ))
                            })?;
                        signature |= 1 << k;
                    }
                    faults
                        .push(SignatureFault {
                            input: f.input,
                            signature,
                        })
                        .map_err(|_| invalid("more than 32 isolation faults".into()))?;
                }
                IsolationConfig::Weak { faults }
            }
        };
        let sensors = match &self.flight_sensors {
            Some(section) => section.resolve().map_err(invalid)?,
            None => SensorMonitorConfig::standard(),
        };
        let oscillation = self.oscillation.unwrap_or_default().resolve(self.ts_s);
        let config = FddConfig {
            ts_s: self.ts_s,
            channels,
            isolation,
            signal_timeout_s: self.signal_timeout_s,
            sensors,
            oscillation,
            damage: self.surface_damage.unwrap_or_default(),
        };
        config.validate().map_err(|e| invalid(e.to_string()))?;
        Ok(config)
    }

    /// The file that declares `config` in full (every value written out).
    pub fn from_config(config: &FddConfig) -> FddFile {
        let channel = config
            .channels
            .iter()
            .map(|c| ChannelValues {
                input: Some(c.input),
                tau_s: Some(c.actuator.tau_s),
                tau_uncertainty: Some(c.actuator.tau_uncertainty),
                min: Some(c.actuator.min),
                max: Some(c.actuator.max),
                rate_max: Some(c.actuator.rate_max),
                evaluator: Some(c.evaluator.into()),
                threshold: Some(c.threshold),
                confirmation_s: Some(c.confirmation_s),
                clear_dwell_s: Some(c.clear_dwell_s),
                identification_window_s: Some(c.identification_window_s),
                noise_sigma: Some(c.noise_sigma),
            })
            .collect();
        let isolation = match &config.isolation {
            IsolationConfig::Strong => IsolationFile::Strong,
            IsolationConfig::Weak { faults } => IsolationFile::Weak {
                fault: faults
                    .iter()
                    .map(|f| SignatureFile {
                        input: f.input,
                        responds: config
                            .channels
                            .iter()
                            .enumerate()
                            .filter(|(k, _)| f.signature & (1 << k) != 0)
                            .map(|(_, c)| c.input)
                            .collect(),
                    })
                    .collect(),
            },
        };
        FddFile {
            ts_s: config.ts_s,
            signal_timeout_s: config.signal_timeout_s,
            defaults: ChannelValues::default(),
            channel,
            isolation,
            flight_sensors: Some(FlightSensorsFile::of(&config.sensors)),
            oscillation: Some(OscillationFile::of(&config.oscillation)),
            surface_damage: Some(config.damage),
        }
    }
}

/// Reads and validates the FDD configuration file at `path`.
pub fn load(path: &Path) -> Result<FddConfig, InputError> {
    let origin = path.display().to_string();
    let text = std::fs::read_to_string(path)
        .map_err(|e| InputError::new(format!("{origin}: cannot read: {e}")))?;
    FddFile::parse(&text, &origin)?.to_config(&origin)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn minimal_file_takes_standard_values_and_defaults() {
        let file = FddFile::parse(
            "ts_s = 0.01\n[defaults]\nthreshold = 2e-6\n\n[[channel]]\ninput = \"aileron_inner_left\"\n\n[[channel]]\ninput = \"rudder\"\nthreshold = 1e-5\nevaluator = { kind = \"narendra\", alpha = 0.0, beta = 1.0, gamma = 2.0 }\n",
            "test.toml",
        )
        .unwrap();
        let config = file.to_config("test.toml").unwrap();
        let aileron = config.channel(Input::AileronInnerLeft).unwrap();
        assert_eq!(aileron.threshold, 2e-6);
        assert_eq!(
            aileron.actuator.tau_s,
            Input::AileronInnerLeft.actuator().tau_s
        );
        let rudder = config.channel(Input::Rudder).unwrap();
        assert_eq!(rudder.threshold, 1e-5);
        assert_eq!(
            rudder.evaluator,
            EvaluatorConfig::Narendra {
                alpha: 0.0,
                beta: 1.0,
                gamma: 2.0
            }
        );
    }

    #[test]
    fn a_full_file_round_trips() {
        let config = FddConfig::standard(0.005);
        let text = toml::to_string(&FddFile::from_config(&config)).unwrap();
        let back = FddFile::parse(&text, "x").unwrap().to_config("x").unwrap();
        assert_eq!(back, config);
    }

    #[test]
    fn errors_name_the_line_or_the_channel() {
        let unknown = FddFile::parse(
            "ts_s = 0.01\n\n[[channel]]\ninput = \"aileron_middle\"\n",
            "f.toml",
        )
        .unwrap_err()
        .to_string();
        assert!(
            unknown.contains("line 4") && unknown.contains("aileron_middle"),
            "{unknown}"
        );
        let typo = FddFile::parse(
            "ts_s = 0.01\n[[channel]]\ninput = \"rudder\"\nthreshhold = 1\n",
            "f.toml",
        )
        .unwrap_err()
        .to_string();
        assert!(
            typo.contains("line 4") && typo.contains("threshhold"),
            "{typo}"
        );
        let negative = FddFile::parse(
            "ts_s = 0.01\n[[channel]]\ninput = \"rudder\"\nthreshold = -1.0\n",
            "f.toml",
        )
        .unwrap()
        .to_config("f.toml")
        .unwrap_err()
        .to_string();
        assert!(
            negative.contains("rudder") && negative.contains("threshold"),
            "{negative}"
        );
        let none = FddFile::parse("ts_s = 0.01\n", "f.toml")
            .unwrap()
            .to_config("f.toml");
        assert!(none.unwrap_err().to_string().contains("no channel"));
    }

    #[test]
    fn fdd_file_durations_have_an_upper_bound_named_by_field() {
        let cases = [
            ("ts_s = 0.01\nsignal_timeout_s = 1e9\n", "signal_timeout_s = 1000000000"),
            (
                "ts_s = 0.01\n[[channel]]\ninput = \"rudder\"\nconfirmation_s = 601\n",
                "[[channel]] number 1 confirmation_s = 601",
            ),
            (
                "ts_s = 0.01\n[defaults]\nevaluator = { kind = \"sliding_window\", alpha = 0.0, beta = 1.0, window_s = inf }\n",
                "[defaults] evaluator.window_s = inf",
            ),
            (
                "ts_s = 0.01\n[flight_sensors]\n[[flight_sensors.sensor]]\nname = \"alpha\"\nfrozen_s = 1e5\n",
                "flight_sensors.sensor alpha frozen_s = 100000",
            ),
        ];
        for (text, field) in cases {
            let error = FddFile::parse(text, "f.toml")
                .unwrap()
                .to_config("f.toml")
                .unwrap_err()
                .to_string();
            assert!(
                error.starts_with(&format!("f.toml: {field} must be")),
                "{error}"
            );
        }
        let at_the_bound = "ts_s = 0.01\n[[channel]]\ninput = \"rudder\"\nclear_dwell_s = 600\n";
        assert!(FddFile::parse(at_the_bound, "f.toml")
            .unwrap()
            .to_config("f.toml")
            .is_ok());
    }

    #[test]
    fn weak_isolation_signatures_by_channel_name() {
        let file = FddFile::parse(
            "ts_s = 0.01\n[[channel]]\ninput = \"rudder\"\n[[channel]]\ninput = \"stabilizer\"\n[isolation]\nkind = \"weak\"\n[[isolation.fault]]\ninput = \"rudder\"\nresponds = [\"rudder\", \"stabilizer\"]\n",
            "w.toml",
        )
        .unwrap();
        let config = file.to_config("w.toml").unwrap();
        let matrix = config.signature_matrix().unwrap().unwrap();
        assert_eq!(matrix.columns()[0].bits(), 0b11);
    }
}
