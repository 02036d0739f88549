//! The declaration of a whole FDD system: one value describes the bank of residual generators,
//! evaluators, decisions, supervision and identification for any set of channels, and
//! [`crate::fdd::FddSystem::new`] builds the bank from it (the counterpart of the source
//! document's functions that generate the whole FDD model from a description).
//!
//! On a target the configuration arrives as an *image*: a fixed header, the configuration
//! encoded with `postcard`, and a CRC-32, as it would be flashed next to the firmware. Reading
//! an image checks the header, the length and the checksum, decodes, and validates, so that a
//! [`FddConfig`] that reaches the core is always one it can run.
//!
//! Image layout (all integers little-endian):
//!
//! | bytes | field |
//! |---|---|
//! | 0..4 | magic `FDD1` |
//! | 4..6 | format version (2: the oscillatory-failure monitor's section added) |
//! | 6..8 | reserved, zero |
//! | 8..12 | payload length L |
//! | 12..12+L | postcard encoding of [`FddConfig`] |
//! | 12+L..16+L | CRC-32 (ISO-HDLC) of bytes 0..12+L |

use serde::{Deserialize, Serialize};

use crate::fdd::damage::{DamageConfig, DamageConfigError};
use crate::fdd::decision::{DecisionVector, SignatureError, SignatureMatrix, MAX_SIGNATURES};
use crate::fdd::evaluation::{EvaluatorError, NarendraEvaluator, SlidingWindowEvaluator};
use crate::fdd::identification::ID_CAPACITY;
use crate::fdd::oscillation::{OscillationConfig, OscillationConfigError};
use crate::fdd::sensors::{SensorConfigError, SensorMonitorConfig};
use crate::fdd::MAX_CHANNELS;
use crate::inputs::{ActuatorSpec, Input, InputKind};

/// The evaluator of one channel and its free parameters (source document eq. 1 and 3).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EvaluatorConfig {
    /// θ = α r² + β ∫_{t−T}^{t} r² dτ.
    SlidingWindow {
        /// Weight α ≥ 0 of the instantaneous value.
        alpha: f32,
        /// Weight β ≥ 0 of the window integral.
        beta: f32,
        /// Window width T (s).
        window_s: f32,
    },
    /// θ = α r² + β ∫_0^t e^{−γ(t−τ)} r² dτ.
    Narendra {
        /// Weight α ≥ 0 of the instantaneous value.
        alpha: f32,
        /// Weight β ≥ 0 of the forgetting integral.
        beta: f32,
        /// Forgetting factor γ ≥ 0 (1/s).
        gamma: f32,
    },
}

/// One monitored channel: an actuator, its model and its evaluation, decision and supervision.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ChannelConfig {
    /// The monitored input.
    pub input: Input,
    /// The actuator model's limits and time constant (eq. 7–8).
    pub actuator: ActuatorModelConfig,
    /// The residual evaluator.
    pub evaluator: EvaluatorConfig,
    /// The decision threshold J_th.
    pub threshold: f32,
    /// How long the indication must persist before the fault is declared (s).
    pub confirmation_s: f32,
    /// How long the indication must be absent before the fault is reported cleared (s).
    pub clear_dwell_s: f32,
    /// The identification window (s).
    pub identification_window_s: f32,
    /// The position sensor's noise standard deviation, for identification tolerances.
    pub noise_sigma: f32,
}

/// The actuator model of a channel: [`ActuatorSpec`]'s fields, serialisable.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ActuatorModelConfig {
    /// Lower position limit u_min.
    pub min: f32,
    /// Upper position limit u_max.
    pub max: f32,
    /// Rate limit u̇_max (per second).
    pub rate_max: f32,
    /// Time constant τ (s).
    pub tau_s: f32,
    /// How far the real actuator's τ may be from the model's, relative (0.25: ±25 %); the
    /// residual this explains is not evaluated ([`crate::fdd::residual`]).
    pub tau_uncertainty: f32,
}

/// The standard relative uncertainty of an actuator's time constant: the campaigns' box
/// spans 0.85–1.25 of nominal.
pub const TAU_UNCERTAINTY: f32 = 0.25;

impl From<&ActuatorSpec> for ActuatorModelConfig {
    fn from(spec: &ActuatorSpec) -> Self {
        Self {
            min: spec.min,
            max: spec.max,
            rate_max: spec.rate_max,
            tau_s: spec.tau_s,
            tau_uncertainty: TAU_UNCERTAINTY,
        }
    }
}

impl From<&ActuatorModelConfig> for ActuatorSpec {
    fn from(model: &ActuatorModelConfig) -> Self {
        Self {
            min: model.min,
            max: model.max,
            rate_max: model.rate_max,
            tau_s: model.tau_s,
        }
    }
}

/// One fault coded in a weak-isolation signature matrix.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct SignatureFault {
    /// The device this fault belongs to: the one excluded when the signature matches.
    pub input: Input,
    /// The signature column: bit k set where channel k (in configuration order) responds.
    pub signature: u32,
}

/// How decision vectors are read (section 2.2).
// The weak variant holds its fixed-capacity signature list inline: there is no heap to box it.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum IsolationConfig {
    /// Each channel's decision names its own device.
    Strong,
    /// The decision vector is matched against these signature columns.
    Weak {
        /// The coded faults, one column each.
        faults: heapless::Vec<SignatureFault, MAX_SIGNATURES>,
    },
}

/// The whole FDD system.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FddConfig {
    /// The FCC sample time Ts (s).
    pub ts_s: f32,
    /// The monitored channels.
    pub channels: heapless::Vec<ChannelConfig, MAX_CHANNELS>,
    /// The isolation scheme.
    pub isolation: IsolationConfig,
    /// How long a channel's position may be missing before it counts as a fault indication
    /// (a silent actuator node is a failed actuator) (s).
    pub signal_timeout_s: f32,
    /// The system-wide monitoring of the flight sensors.
    pub sensors: SensorMonitorConfig,
    /// The surface channels' oscillatory-failure monitor.
    pub oscillation: OscillationConfig,
    /// The system-wide monitoring of the surfaces' effectiveness.
    pub damage: DamageConfig,
}

/// Why a configuration was refused. Variants that concern one channel carry its input.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ConfigError {
    /// Ts is not positive and finite, or outside 1/400 .. 1/50 s.
    SampleTime,
    /// No channel is configured.
    NoChannels,
    /// The same input is configured twice.
    DuplicateChannel(Input),
    /// The actuator limits are not ordered and finite, or τ or the rate limit is not positive.
    ActuatorModel(Input),
    /// The evaluator's parameters are invalid.
    Evaluator(Input, EvaluatorError),
    /// The threshold is not positive and finite.
    Threshold(Input),
    /// A supervision or identification time is negative or not finite, or the identification
    /// window is longer than the identifier holds.
    Timing(Input),
    /// The noise standard deviation is negative or not finite.
    Noise(Input),
    /// The signature matrix is malformed.
    Signature(SignatureError),
    /// A signature fault names an input that has no channel.
    SignatureInput(Input),
    /// The signal timeout is negative or not finite.
    SignalTimeout,
    /// The flight-sensor monitoring's declaration is invalid.
    Sensors(SensorConfigError),
    /// The oscillatory-failure monitor's declaration is invalid.
    Oscillation(OscillationConfigError),
    /// The surface-damage monitoring's declaration is invalid.
    Damage(DamageConfigError),
}

impl core::fmt::Display for ConfigError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            ConfigError::SampleTime => {
                f.write_str("ts_s must be a sample time between 1/400 s and 1/50 s")
            }
            ConfigError::NoChannels => f.write_str("no channel is configured"),
            ConfigError::DuplicateChannel(i) => write!(f, "channel {} appears twice", i.name()),
            ConfigError::ActuatorModel(i) => write!(
                f,
                "channel {}: the actuator needs min < max, positive rate_max and tau_s, and \
                 tau_uncertainty from 0 to 1",
                i.name()
            ),
            ConfigError::Evaluator(i, e) => write!(f, "channel {}: {e}", i.name()),
            ConfigError::Threshold(i) => {
                write!(f, "channel {}: the threshold must be positive", i.name())
            }
            ConfigError::Timing(i) => write!(
                f,
                "channel {}: confirmation, clear dwell and identification times must be \
                 non-negative, and the identification window at most 256 samples",
                i.name()
            ),
            ConfigError::Noise(i) => {
                write!(f, "channel {}: noise_sigma must be non-negative", i.name())
            }
            ConfigError::Signature(e) => write!(f, "isolation: {e}"),
            ConfigError::SignatureInput(i) => {
                write!(f, "isolation: fault {} has no monitored channel", i.name())
            }
            ConfigError::SignalTimeout => {
                f.write_str("signal_timeout_s must be non-negative and finite")
            }
            ConfigError::Sensors(e) => write!(f, "{e}"),
            ConfigError::Oscillation(e) => write!(f, "{e}"),
            ConfigError::Damage(e) => write!(f, "{e}"),
        }
    }
}

/// Why an image was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ImageError {
    /// Shorter than its header and checksum, or than the length it declares.
    Truncated,
    /// The magic bytes are not `FDD1`.
    Magic,
    /// The format version is not one this firmware reads.
    Version(u16),
    /// The checksum does not match: the image is corrupt.
    Checksum,
    /// The payload does not decode as a configuration.
    Decode,
    /// The buffer given to [`FddConfig::write_image`] is too small.
    BufferTooSmall,
    /// The payload decodes but the configuration is invalid.
    Invalid(ConfigError),
}

impl core::fmt::Display for ImageError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            ImageError::Truncated => f.write_str("the FDD image is truncated"),
            ImageError::Magic => f.write_str("not an FDD image (bad magic)"),
            ImageError::Version(v) => write!(f, "FDD image format version {v} is not supported"),
            ImageError::Checksum => f.write_str("the FDD image checksum does not match"),
            ImageError::Decode => f.write_str("the FDD image payload does not decode"),
            ImageError::BufferTooSmall => f.write_str("the buffer is too small for the image"),
            ImageError::Invalid(e) => {
                write!(f, "the FDD image holds an invalid configuration: {e}")
            }
        }
    }
}

const MAGIC: [u8; 4] = *b"FDD1";
const VERSION: u16 = 2;
const HEADER: usize = 12;
const CRC: crc::Crc<u32> = crc::Crc::<u32>::new(&crc::CRC_32_ISO_HDLC);

/// Upper bound of an image's size: the largest configuration this firmware can hold.
pub const MAX_IMAGE_BYTES: usize = 4096;

fn finite_non_negative(value: f32) -> bool {
    value.is_finite() && value >= 0.0
}

impl ChannelConfig {
    /// The default channel for `input` at sample time `ts_s`: the actuator table's model, a
    /// sliding-window evaluator for surfaces and a Narendra evaluator for engines.
    ///
    /// Surfaces: θ = ∫_{t−0.5 s}^{t} r² (α 0, β 1, T 0.5 s) against J_th = 4·10⁻⁶ rad²·s, so a
    /// persistent position error above √(J_th/T) ≈ 0.16° is detected, while sensor noise of
    /// 0.01° and the bus's 16-bit quantisation stay three orders of magnitude below it.
    /// Engines: Narendra with γ = 1/s against J_th = 10⁻³ (N1 fraction² s): the first-order spool
    /// model is only approximate in transients, so the engine threshold sits above the largest
    /// θ a healthy engine produces in a full throttle step (about 2·10⁻⁴).
    ///
    /// The identification window is 1 s, long enough for two periods of a 2 Hz oscillation,
    /// shortened at high FCC rates to what the identifier holds.
    pub fn standard(input: Input, ts_s: f32) -> Self {
        let engine = input.kind() == InputKind::Throttle;
        let longest_window_s = ID_CAPACITY as f32 * ts_s;
        Self {
            input,
            actuator: ActuatorModelConfig::from(input.actuator()),
            evaluator: if engine {
                EvaluatorConfig::Narendra {
                    alpha: 0.0,
                    beta: 1.0,
                    gamma: 1.0,
                }
            } else {
                EvaluatorConfig::SlidingWindow {
                    alpha: 0.0,
                    beta: 1.0,
                    window_s: 0.5,
                }
            },
            threshold: if engine { 1e-3 } else { 4e-6 },
            confirmation_s: if engine { 0.5 } else { 0.05 },
            clear_dwell_s: if engine { 3.0 } else { 1.0 },
            identification_window_s: 1.0f32.min(longest_window_s),
            noise_sigma: if engine { 2e-3 } else { 3e-4 },
        }
    }

    fn validate(&self, ts_s: f32) -> Result<(), ConfigError> {
        let input = self.input;
        let a = &self.actuator;
        if !(a.min.is_finite()
            && a.max.is_finite()
            && a.min < a.max
            && a.rate_max.is_finite()
            && a.rate_max > 0.0
            && a.tau_s.is_finite()
            && a.tau_s > 0.0
            && (0.0..=1.0).contains(&a.tau_uncertainty))
        {
            return Err(ConfigError::ActuatorModel(input));
        }
        self.build_evaluator_check(ts_s)
            .map_err(|e| ConfigError::Evaluator(input, e))?;
        if !(self.threshold.is_finite() && self.threshold > 0.0) {
            return Err(ConfigError::Threshold(input));
        }
        let id_samples = libm::roundf(self.identification_window_s / ts_s);
        if !(finite_non_negative(self.confirmation_s)
            && finite_non_negative(self.clear_dwell_s)
            && finite_non_negative(self.identification_window_s)
            && id_samples <= ID_CAPACITY as f32)
        {
            return Err(ConfigError::Timing(input));
        }
        if !finite_non_negative(self.noise_sigma) {
            return Err(ConfigError::Noise(input));
        }
        Ok(())
    }

    fn build_evaluator_check(&self, ts_s: f32) -> Result<(), EvaluatorError> {
        match self.evaluator {
            EvaluatorConfig::SlidingWindow {
                alpha,
                beta,
                window_s,
            } => SlidingWindowEvaluator::new(alpha, beta, window_s, ts_s).map(|_| ()),
            EvaluatorConfig::Narendra { alpha, beta, gamma } => {
                NarendraEvaluator::new(alpha, beta, gamma, ts_s).map(|_| ())
            }
        }
    }
}

impl FddConfig {
    /// The standard system at sample time `ts_s`: every one of the 24 inputs monitored with
    /// [`ChannelConfig::standard`], strong isolation, and a 0.1 s signal timeout.
    pub fn standard(ts_s: f32) -> Self {
        let mut channels = heapless::Vec::new();
        for input in Input::ALL {
            // Cannot fail: the capacity is the number of inputs.
            let _ = channels.push(ChannelConfig::standard(input, ts_s));
        }
        Self {
            ts_s,
            channels,
            isolation: IsolationConfig::Strong,
            signal_timeout_s: 0.1,
            sensors: SensorMonitorConfig::standard(),
            oscillation: OscillationConfig::standard(ts_s),
            damage: DamageConfig::standard(),
        }
    }

    /// Checks every parameter; the FDD system runs any configuration that passes.
    pub fn validate(&self) -> Result<(), ConfigError> {
        let ts = self.ts_s;
        if !(ts.is_finite() && (1.0 / 400.0 - 1e-7..=1.0 / 50.0 + 1e-7).contains(&ts)) {
            return Err(ConfigError::SampleTime);
        }
        if self.channels.is_empty() {
            return Err(ConfigError::NoChannels);
        }
        for (k, channel) in self.channels.iter().enumerate() {
            if self
                .channels
                .iter()
                .take(k)
                .any(|other| other.input == channel.input)
            {
                return Err(ConfigError::DuplicateChannel(channel.input));
            }
            channel.validate(ts)?;
        }
        if !finite_non_negative(self.signal_timeout_s) {
            return Err(ConfigError::SignalTimeout);
        }
        self.sensors.validate().map_err(ConfigError::Sensors)?;
        self.oscillation
            .validate(ts)
            .map_err(ConfigError::Oscillation)?;
        self.damage.validate(ts).map_err(ConfigError::Damage)?;
        self.signature_matrix().map(|_| ())
    }

    /// The signature matrix of weak isolation (None for strong isolation).
    pub fn signature_matrix(&self) -> Result<Option<SignatureMatrix>, ConfigError> {
        match &self.isolation {
            IsolationConfig::Strong => Ok(None),
            IsolationConfig::Weak { faults } => {
                for fault in faults {
                    if !self.channels.iter().any(|c| c.input == fault.input) {
                        return Err(ConfigError::SignatureInput(fault.input));
                    }
                }
                let mut columns: heapless::Vec<DecisionVector, MAX_SIGNATURES> =
                    heapless::Vec::new();
                for fault in faults {
                    // Cannot fail: `faults` has the same capacity.
                    let _ = columns.push(DecisionVector::from_bits(fault.signature));
                }
                SignatureMatrix::new(self.channels.len(), &columns)
                    .map(Some)
                    .map_err(ConfigError::Signature)
            }
        }
    }

    /// The channel of `input`, if it is monitored.
    pub fn channel(&self, input: Input) -> Option<&ChannelConfig> {
        self.channels.iter().find(|c| c.input == input)
    }

    /// Writes the image of this configuration into `buffer`; returns its length.
    pub fn write_image(&self, buffer: &mut [u8]) -> Result<usize, ImageError> {
        self.validate().map_err(ImageError::Invalid)?;
        let (header, rest) = buffer
            .split_at_mut_checked(HEADER)
            .ok_or(ImageError::BufferTooSmall)?;
        let payload_len = postcard::to_slice(self, rest)
            .map_err(|_| ImageError::BufferTooSmall)?
            .len();
        header.copy_from_slice(&[0; HEADER]);
        let length = u32::try_from(payload_len).map_err(|_| ImageError::BufferTooSmall)?;
        for (slot, byte) in header.iter_mut().zip(
            MAGIC
                .iter()
                .chain(VERSION.to_le_bytes().iter())
                .chain([0u8, 0].iter())
                .chain(length.to_le_bytes().iter()),
        ) {
            *slot = *byte;
        }
        let body_len = HEADER
            .checked_add(payload_len)
            .ok_or(ImageError::BufferTooSmall)?;
        let total = body_len.checked_add(4).ok_or(ImageError::BufferTooSmall)?;
        let body = buffer.get(..body_len).ok_or(ImageError::BufferTooSmall)?;
        let checksum = CRC.checksum(body);
        buffer
            .get_mut(body_len..total)
            .ok_or(ImageError::BufferTooSmall)?
            .copy_from_slice(&checksum.to_le_bytes());
        Ok(total)
    }

    /// Reads and validates an image written by [`FddConfig::write_image`].
    pub fn read_image(image: &[u8]) -> Result<FddConfig, ImageError> {
        let header = image.get(..HEADER).ok_or(ImageError::Truncated)?;
        if header.get(..4) != Some(&MAGIC[..]) {
            return Err(ImageError::Magic);
        }
        let field = |range: core::ops::Range<usize>| header.get(range).ok_or(ImageError::Truncated);
        let version =
            u16::from_le_bytes(field(4..6)?.try_into().map_err(|_| ImageError::Truncated)?);
        if version != VERSION {
            return Err(ImageError::Version(version));
        }
        let length = u32::from_le_bytes(
            field(8..12)?
                .try_into()
                .map_err(|_| ImageError::Truncated)?,
        );
        let payload_len = usize::try_from(length).map_err(|_| ImageError::Truncated)?;
        let body_len = HEADER
            .checked_add(payload_len)
            .ok_or(ImageError::Truncated)?;
        let total = body_len.checked_add(4).ok_or(ImageError::Truncated)?;
        let body = image.get(..body_len).ok_or(ImageError::Truncated)?;
        let stored: [u8; 4] = image
            .get(body_len..total)
            .ok_or(ImageError::Truncated)?
            .try_into()
            .map_err(|_| ImageError::Truncated)?;
        if CRC.checksum(body) != u32::from_le_bytes(stored) {
            return Err(ImageError::Checksum);
        }
        let payload = body.get(HEADER..).ok_or(ImageError::Truncated)?;
        let config: FddConfig = postcard::from_bytes(payload).map_err(|_| ImageError::Decode)?;
        config.validate().map_err(ImageError::Invalid)?;
        Ok(config)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn standard_configuration_is_valid_at_every_fcc_rate() {
        for rate in [50.0f32, 100.0, 200.0, 400.0] {
            FddConfig::standard(1.0 / rate).validate().unwrap();
        }
        assert_eq!(
            FddConfig::standard(1.0 / 1000.0).validate(),
            Err(ConfigError::SampleTime)
        );
    }

    #[test]
    fn image_round_trips_and_rejects_corruption() {
        let config = FddConfig::standard(0.01);
        let mut buffer = [0u8; MAX_IMAGE_BYTES];
        let n = config.write_image(&mut buffer).unwrap();
        assert_eq!(&buffer[..4], b"FDD1");
        let image = &buffer[..n];
        assert_eq!(FddConfig::read_image(image).unwrap(), config);

        for k in 0..n {
            let mut corrupt = image.to_vec();
            corrupt[k] ^= 0x10;
            assert!(
                FddConfig::read_image(&corrupt).is_err(),
                "byte {k} flip accepted"
            );
        }
        assert_eq!(
            FddConfig::read_image(&image[..n - 1]),
            Err(ImageError::Truncated)
        );
        assert_eq!(FddConfig::read_image(&[]), Err(ImageError::Truncated));
        let mut versioned = image.to_vec();
        versioned[4] = 1;
        assert_eq!(
            FddConfig::read_image(&versioned),
            Err(ImageError::Version(1))
        );
        assert_eq!(
            config.write_image(&mut [0u8; 40]),
            Err(ImageError::BufferTooSmall)
        );
    }

    #[test]
    fn an_image_of_an_invalid_configuration_is_refused() {
        // Write a valid image, then a payload that decodes but does not validate.
        let mut config = FddConfig::standard(0.01);
        config.channels[0].threshold = -1.0;
        assert_eq!(
            config.write_image(&mut [0u8; MAX_IMAGE_BYTES]),
            Err(ImageError::Invalid(ConfigError::Threshold(
                Input::AileronOuterLeft
            )))
        );
        let mut payload = [0u8; MAX_IMAGE_BYTES];
        let len = postcard::to_slice(&config, &mut payload).unwrap().len();
        let mut image = std::vec::Vec::new();
        image.extend_from_slice(b"FDD1");
        image.extend_from_slice(&VERSION.to_le_bytes());
        image.extend_from_slice(&[0, 0]);
        image.extend_from_slice(&(len as u32).to_le_bytes());
        image.extend_from_slice(&payload[..len]);
        let crc = CRC.checksum(&image);
        image.extend_from_slice(&crc.to_le_bytes());
        assert_eq!(
            FddConfig::read_image(&image),
            Err(ImageError::Invalid(ConfigError::Threshold(
                Input::AileronOuterLeft
            )))
        );
    }

    #[test]
    fn validation_names_the_problem() {
        let mut config = FddConfig::standard(0.01);
        config.channels[3].input = Input::AileronOuterLeft;
        assert_eq!(
            config.validate(),
            Err(ConfigError::DuplicateChannel(Input::AileronOuterLeft))
        );
        let mut config = FddConfig::standard(0.01);
        config.channels[5].evaluator = EvaluatorConfig::SlidingWindow {
            alpha: 0.0,
            beta: 1.0,
            window_s: 9.0,
        };
        assert_eq!(
            config.validate(),
            Err(ConfigError::Evaluator(
                Input::SpoilerLeft2,
                EvaluatorError::WindowTooLong
            ))
        );
        let mut config = FddConfig::standard(0.01);
        config.channels[1].actuator.max = config.channels[1].actuator.min;
        assert_eq!(
            config.validate(),
            Err(ConfigError::ActuatorModel(Input::AileronOuterRight))
        );
        let mut config = FddConfig::standard(0.01);
        config.isolation = IsolationConfig::Weak {
            faults: heapless::Vec::from_slice(&[SignatureFault {
                input: Input::Rudder,
                signature: 0,
            }])
            .unwrap(),
        };
        assert_eq!(
            config.validate(),
            Err(ConfigError::Signature(SignatureError::ZeroColumn))
        );
        config.channels.clear();
        assert_eq!(config.validate(), Err(ConfigError::NoChannels));
    }

    extern crate std;
}
