//! Recorded input sequences and the digest of the outputs they produce, so that the same
//! recording replayed on a target and on the host can be compared bit for bit.
//!
//! A recording is a sequence of fixed-size little-endian records of [`RECORD_WORDS`] `u32`
//! words (f32 bits, mode tags as integers), one per FCC cycle, layout in [`Record::decode`].

use crate::control::autopilot::{
    LateralMode, LongitudinalMode, ModeSelection, PilotInputs, ThrustMode,
};
use crate::inputs::{PerInput, INPUT_COUNT};
use crate::io::{FccInputs, FccOutputs, Measurements};

/// Words in one record: 3 rates, 3 specific forces, 3 attitudes, 7 air data values, 24
/// positions, 6 pilot inputs, 3 mode tags and 3 mode targets.
pub const RECORD_WORDS: usize = 3 + 3 + 3 + 7 + INPUT_COUNT + 6 + 6;
/// Bytes in one record.
pub const RECORD_BYTES: usize = RECORD_WORDS * 4;

/// One cycle's recorded inputs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Record {
    /// The FCC inputs.
    pub inputs: FccInputs,
}

fn words<const N: usize>(it: &mut impl Iterator<Item = u32>) -> [f32; N] {
    core::array::from_fn(|_| f32::from_bits(it.next().unwrap_or(0)))
}

impl Record {
    /// Encodes the record into `out` (which must hold [`RECORD_BYTES`]); returns false if
    /// it is too short.
    pub fn encode(&self, out: &mut [u8]) -> bool {
        let m = &self.inputs.measurements;
        let p = &self.inputs.pilot;
        let (lat_tag, lat) = match self.inputs.modes.lateral {
            LateralMode::RateCommandBankHold => (0, 0.0),
            LateralMode::HeadingHold { heading_rad } => (1, heading_rad),
        };
        let (lon_tag, lon) = match self.inputs.modes.longitudinal {
            LongitudinalMode::RateCommandAttitudeHold => (0, 0.0),
            LongitudinalMode::AltitudeHold { altitude_m } => (1, altitude_m),
        };
        let (thr_tag, thr) = match self.inputs.modes.thrust {
            ThrustMode::Manual => (0, 0.0),
            ThrustMode::AirspeedHold { airspeed_mps } => (1, airspeed_mps),
        };
        let air = [
            m.true_airspeed_mps,
            m.calibrated_airspeed_mps,
            m.mach,
            m.altitude_m,
            m.vertical_speed_mps,
            m.alpha_rad,
            m.beta_rad,
        ];
        let pilot = [
            p.stick_roll,
            p.stick_pitch,
            p.pedals,
            p.throttle_levers[0],
            p.throttle_levers[1],
            p.speed_brake_lever,
        ];
        let floats = m
            .body_rates_rad_s
            .iter()
            .chain(&m.specific_force_mps2)
            .chain(&m.attitude_rad)
            .chain(&air)
            .chain(&m.actuator_positions)
            .chain(&pilot)
            .map(|v| v.to_bits())
            .chain([lat_tag, lon_tag, thr_tag])
            .chain([lat.to_bits(), lon.to_bits(), thr.to_bits()]);
        if out.len() < RECORD_BYTES {
            return false;
        }
        for (chunk, word) in out.chunks_exact_mut(4).zip(floats) {
            chunk.copy_from_slice(&word.to_le_bytes());
        }
        true
    }

    /// Decodes one record from the first [`RECORD_BYTES`] of `bytes`, or `None` if there
    /// are fewer.
    pub fn decode(bytes: &[u8]) -> Option<Record> {
        let bytes = bytes.get(..RECORD_BYTES)?;
        let mut it = bytes.chunks_exact(4).map(|c| {
            let mut w = [0_u8; 4];
            w.copy_from_slice(c);
            u32::from_le_bytes(w)
        });
        let rates = words::<3>(&mut it);
        let force = words::<3>(&mut it);
        let attitude = words::<3>(&mut it);
        let [tas, cas, mach, altitude, vs, alpha, beta] = words::<7>(&mut it);
        let positions = words::<INPUT_COUNT>(&mut it);
        let [roll, pitch, pedals, left, right, brake] = words::<6>(&mut it);
        let tags: [u32; 3] = core::array::from_fn(|_| it.next().unwrap_or(0));
        let [lat, lon, thr] = words::<3>(&mut it);
        let [lat_tag, lon_tag, thr_tag] = tags;
        let modes = ModeSelection {
            lateral: match lat_tag {
                1 => LateralMode::HeadingHold { heading_rad: lat },
                _ => LateralMode::RateCommandBankHold,
            },
            longitudinal: match lon_tag {
                1 => LongitudinalMode::AltitudeHold { altitude_m: lon },
                _ => LongitudinalMode::RateCommandAttitudeHold,
            },
            thrust: match thr_tag {
                1 => ThrustMode::AirspeedHold { airspeed_mps: thr },
                _ => ThrustMode::Manual,
            },
        };
        Some(Record {
            inputs: FccInputs {
                measurements: Measurements {
                    body_rates_rad_s: rates,
                    specific_force_mps2: force,
                    attitude_rad: attitude,
                    true_airspeed_mps: tas,
                    calibrated_airspeed_mps: cas,
                    mach,
                    altitude_m: altitude,
                    vertical_speed_mps: vs,
                    alpha_rad: alpha,
                    beta_rad: beta,
                    actuator_positions: PerInput::new(positions),
                },
                pilot: PilotInputs {
                    stick_roll: roll,
                    stick_pitch: pitch,
                    pedals,
                    throttle_levers: [left, right],
                    speed_brake_lever: brake,
                },
                modes,
            },
        })
    }
}

/// A 64-bit FNV-1a digest over the raw bits of outputs: identical digests mean identical
/// bits.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct OutputDigest {
    state: u64,
}

impl Default for OutputDigest {
    fn default() -> Self {
        OutputDigest {
            state: 0xcbf2_9ce4_8422_2325,
        }
    }
}

impl OutputDigest {
    fn word(&mut self, word: u32) {
        for byte in word.to_le_bytes() {
            self.state = (self.state ^ u64::from(byte)).wrapping_mul(0x0100_0000_01b3);
        }
    }

    /// Adds one cycle: the 24 commands, the demand, the unmet demand, each channel's
    /// θ and state, and the reconfiguration stage.
    pub fn add(&mut self, out: &FccOutputs) {
        let s = &out.status;
        for v in out
            .commands
            .iter()
            .chain(&s.demand.to_array())
            .chain(&s.unmet.to_array())
        {
            self.word(v.to_bits());
        }
        for channel in s.channels.iter().flatten() {
            self.word(channel.theta.to_bits());
            self.word(channel.state as u32);
        }
        self.word(s.stage as u32);
        self.word(u32::from(s.degraded));
    }

    /// The digest so far.
    pub fn value(&self) -> u64 {
        self.state
    }
}
