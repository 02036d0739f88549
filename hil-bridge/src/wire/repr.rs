//! Each message's meaning, [`Repr`]: [`Repr::parse`] validates a frame against the message
//! table and [`Repr::emit`] writes one, the two side by side over the layouts of
//! [`super::canas`] (and, for the monitor frames, the flag bits of `mod flag`), so that
//! `emit(parse(frame))` gives the frame back for every valid frame.
//!
//! `parse` takes any frame and answers with a value or a [`ParseError`]; it never panics.

use core::fmt;

use fcc::control::reconfiguration::Stage;
use fcc::fdd::sensors::{FlightSensor, SensorFaultType, SensorState};
use fcc::health::{FaultType, HealthState as MonitoringState};
use fcc::inputs::{Input, INPUT_COUNT};

use super::canas::{DataType, Packet};
use super::codes::{
    fault_type_code, fault_type_of, monitoring_code, monitoring_of, sensor_fault_code,
    sensor_fault_of, sensor_state_code, sensor_state_of, stage_code, stage_of, ChannelIndication,
};
use super::frame::{Frame, MAX_DLC};
use super::node::NodeState;
use super::scaling;
use super::table::Message;

/// The flags byte (byte 3) of the monitor frames: the shift of each field, read by `parse` and
/// written by `emit`. The message table's signals (`monitoring_state` at bit 24, ...) state the
/// same positions for the DBC file; a test holds the two together.
mod flag {
    /// `FDD_EVALUATION`: monitoring state, bits 7..5.
    pub const STATE: u32 = 5;
    /// `FDD_EVALUATION`: reconfiguration stage, bits 4..2.
    pub const STAGE: u32 = 2;
    /// `FDD_EVALUATION`: at a position or rate limit, bit 1.
    pub const SATURATED: u32 = 1;
    /// `FDD_EVALUATION`: the decision i_k, bit 0.
    pub const DECISION: u32 = 0;
    /// `FDD_IDENTIFICATION`: fault type, bits 7..5.
    pub const FAULT_TYPE: u32 = 5;
    /// `FDD_IDENTIFICATION`: the identification is confident, bit 4 (bits 3..0 reserved).
    pub const CONFIDENT: u32 = 4;
    /// `FDD_SENSOR_MONITOR`: sensor state, bits 7..6.
    pub const SENSOR_STATE: u32 = 6;
    /// `FDD_SENSOR_MONITOR`: flown on the analytical estimate, bit 5.
    pub const SYNTHETIC: u32 = 5;
    /// `FDD_SENSOR_MONITOR`: fault type, bits 4..2.
    pub const SENSOR_FAULT_TYPE: u32 = 2;
    /// `FDD_SENSOR_MONITOR`: the decision matches no single sensor, bit 1 (bit 0 reserved).
    pub const UNEXPLAINED: u32 = 1;
}

/// One flight sensor's monitoring as the FCC reports it (`FDD_SENSOR_MONITOR`), sensor k on
/// cycles k mod 16.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SensorReport {
    /// The sensor.
    pub sensor: FlightSensor,
    /// Its supervised state.
    pub state: SensorState,
    /// The FCC flies its analytical estimate in its place.
    pub synthetic: bool,
    /// The identified type; `None` while nothing is identified.
    pub fault_type: Option<SensorFaultType>,
    /// The flight-sensor decision matches no single sensor (the whole monitor's flag, sent
    /// with every sensor).
    pub unexplained: bool,
    /// The size in the type's unit (bias, drift rate, stuck reading, noise factor).
    pub value: f32,
}

/// One input's fault evaluation as the FCC reports it (`FDD_EVALUATION`). θ and J_th stay raw
/// ([`scaling::LOG10`]) so that a parsed frame emits the same bytes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Evaluation {
    /// The input.
    pub input: Input,
    /// The channel's monitoring state; `None` for an input without a channel.
    pub state: Option<MonitoringState>,
    /// The input's reconfiguration stage.
    pub stage: Stage,
    /// The input is at a position or rate limit.
    pub saturated: bool,
    /// The decision i_k of eq. (5) this cycle.
    pub decision: bool,
    /// θ as a raw [`scaling::LOG10`] value.
    pub theta_log10: i16,
    /// J_th as a raw [`scaling::LOG10`] value.
    pub threshold_log10: i16,
}

impl Evaluation {
    /// θ (to 0.12 %; `NAN` without a channel).
    pub fn theta(&self) -> f32 {
        scaling::decode_log10(self.theta_log10)
    }

    /// J_th (to 0.12 %; `NAN` without a channel).
    pub fn threshold(&self) -> f32 {
        scaling::decode_log10(self.threshold_log10)
    }
}

/// One input's identified fault as the FCC reports it (`FDD_IDENTIFICATION`), values raw.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Identification {
    /// The input.
    pub input: Input,
    /// The identified type; `None` while nothing is identified.
    pub fault_type: Option<FaultType>,
    /// The identification passed its confidence test.
    pub confident: bool,
    /// The size as a raw [`scaling::IDENTIFIED_VALUE`]: stuck position or oscillation
    /// amplitude (rad; throttles a fraction), runaway rate (rad/s), remaining efficiency.
    pub value: i16,
    /// The oscillation frequency as a raw [`scaling::FREQUENCY`] (0 for other types).
    pub frequency: i16,
}

impl Identification {
    /// The size in its SI unit.
    pub fn value(&self) -> f32 {
        scaling::IDENTIFIED_VALUE.decode(self.value)
    }

    /// The oscillation frequency (Hz).
    pub fn frequency_hz(&self) -> f32 {
        scaling::FREQUENCY.decode(self.frequency)
    }
}

/// The meaning of a message's payload.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Body {
    /// Three raw 16-bit values (scale them with the message's signals).
    Short3([i16; 3]),
    /// One IEEE 754 value.
    Float(f32),
    /// The fault state of every input channel.
    ChannelStates([ChannelIndication; INPUT_COUNT]),
    /// The FCC's reconfiguration stage and its cycle counter.
    FccStatus {
        /// Reconfiguration stage (0 = nominal control law).
        reconfiguration_stage: u8,
        /// FCC cycles since start, wrapping at 2³².
        cycle: u32,
    },
    /// A node's heartbeat.
    Heartbeat(NodeState),
    /// One input's fault evaluation.
    Evaluation(Evaluation),
    /// One input's identified fault.
    Identification(Identification),
    /// One flight sensor's monitoring.
    SensorMonitor(SensorReport),
}

/// A validated message: which it is, its rolling counter and its payload.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Repr {
    /// The message (and so the identifier and producer).
    pub message: Message,
    /// The rolling counter (CANaerospace message code).
    pub counter: u8,
    /// The payload.
    pub body: Body,
}

/// Why a frame is not a valid message of this bus.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ParseError {
    /// The identifier is not in the message table.
    UnknownId(u16),
    /// The frame is not eight bytes long.
    Length {
        /// Identifier of the frame.
        id: u16,
        /// Its data length.
        len: usize,
    },
    /// Byte 1 is not the message's data type.
    DataType {
        /// Identifier of the frame.
        id: u16,
        /// The data type code found.
        found: u8,
    },
    /// Byte 0 of a standard-layout frame is not the producer's node ID.
    Node {
        /// Identifier of the frame.
        id: u16,
        /// The node ID found.
        found: u8,
    },
    /// An enumerated field holds a value with no meaning.
    Value {
        /// Identifier of the frame.
        id: u16,
    },
}

impl fmt::Display for ParseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ParseError::UnknownId(id) => write!(f, "identifier {id} is not in the message table"),
            ParseError::Length { id, len } => write!(f, "frame {id} has {len} data bytes, not 8"),
            ParseError::DataType { id, found } => write!(f, "frame {id} has data type {found}"),
            ParseError::Node { id, found } => write!(f, "frame {id} comes from node {found}"),
            ParseError::Value { id } => write!(f, "frame {id} holds an undefined value"),
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for ParseError {}

impl Repr {
    /// The message `frame` carries, validated against the table.
    #[inline]
    pub fn parse(frame: &Frame) -> Result<Repr, ParseError> {
        let id = frame.id();
        let message = Message::from_id(id).ok_or(ParseError::UnknownId(id))?;
        let spec = message.spec();
        if frame.len() != MAX_DLC {
            return Err(ParseError::Length {
                id,
                len: frame.len(),
            });
        }
        // Eight bytes: the whole data field as one big-endian word, every field of both
        // layouts (`canas::field`) a shift of it, none a bounds check.
        let word = u64::from_be_bytes(*frame.raw_data());
        let data_type = byte(word, 1);
        if data_type != spec.data_type.code() {
            return Err(ParseError::DataType {
                id,
                found: data_type,
            });
        }
        // Two frames in three are SHORT3: their `Repr` is written on its own path, not
        // through `parse_body`, whose merged result costs a whole `Body` of moves.
        if let DataType::Short3 = spec.data_type {
            return Ok(Repr {
                message,
                counter: byte(word, 0),
                body: Body::Short3(shorts(word)),
            });
        }
        let packed = spec.data_type.is_packed();
        if !packed && byte(word, 0) != spec.producer.id() {
            return Err(ParseError::Node {
                id,
                found: byte(word, 0),
            });
        }
        let body = parse_body(spec.data_type, word).ok_or(ParseError::Value { id })?;
        Ok(Repr {
            message,
            // The message code: byte 0 of the packed layout, byte 3 of the standard one.
            counter: if packed { byte(word, 0) } else { byte(word, 3) },
            body,
        })
    }

    /// The frame of a [`Body::Short3`] message with identifier `id` (one of the table's),
    /// written straight into its eight bytes: the packed header, then the three values.
    pub(crate) fn emit_short3(id: u16, counter: u8, values: [i16; 3]) -> Frame {
        let [a, b, c] = values;
        let [a0, a1] = a.to_be_bytes();
        let [b0, b1] = b.to_be_bytes();
        let [c0, c1] = c.to_be_bytes();
        Frame::full(
            id,
            [counter, DataType::Short3.code(), a0, a1, b0, b1, c0, c1],
        )
    }

    /// The frame of this message. A body of another layout than the message's (a caller's
    /// mistake) is written as its own layout, and the receiver will reject it.
    pub fn emit(&self) -> Frame {
        let spec = self.message.spec();
        let mut data = [0u8; MAX_DLC];
        if let Ok(mut packet) = Packet::new_checked(&mut data[..]) {
            let node = spec.producer.id();
            let counter = self.counter;
            match self.body {
                Body::Short3(values) => return Repr::emit_short3(spec.id, counter, values),
                Body::Float(value) => {
                    packet.set_standard_header(node, DataType::Float, 0, counter);
                    packet.set_payload_u32(value.to_bits());
                }
                Body::ChannelStates(states) => {
                    packet.set_packed_header(DataType::ChannelStates, counter);
                    packet.set_packed_u48(channel_states_word(&states));
                }
                Body::FccStatus {
                    reconfiguration_stage,
                    cycle,
                } => {
                    let data_type = DataType::FccStatus;
                    packet.set_standard_header(node, data_type, reconfiguration_stage, counter);
                    packet.set_payload_u32(cycle);
                }
                Body::Heartbeat(state) => {
                    packet.set_standard_header(node, DataType::Uchar4, 0, counter);
                    packet.set_payload_u32(u32::from_be_bytes([state.code(), 0, 0, 0]));
                }
                Body::Evaluation(e) => {
                    packet.set_packed_header(DataType::Evaluation, counter);
                    packet.set_packed_u48(e.payload());
                }
                Body::Identification(i) => {
                    packet.set_packed_header(DataType::Identification, counter);
                    packet.set_packed_u48(i.payload());
                }
                Body::SensorMonitor(report) => {
                    packet.set_packed_header(DataType::SensorMonitor, counter);
                    packet.set_packed_u48(report.payload());
                }
            }
        }
        Frame::full(spec.id, data)
    }
}

/// Byte `index` (0..8) of a data field read as one big-endian word.
const fn byte(word: u64, index: u32) -> u8 {
    (word >> (56 - 8 * index)) as u8
}

/// The big-endian `i16` at bytes 2 + 2·`index` (`index` 0..3) of a data field read as one
/// big-endian word.
const fn short(word: u64, index: u32) -> i16 {
    (word >> (32 - 16 * index)) as u16 as i16
}

/// The three `i16` of the packed payload (bytes 2..8).
const fn shorts(word: u64) -> [i16; 3] {
    [short(word, 0), short(word, 1), short(word, 2)]
}

/// The body of a frame of `data_type` read from its data field `word`; `None` when an
/// enumerated field holds an undefined value.
fn parse_body(data_type: DataType, word: u64) -> Option<Body> {
    // Bytes 4..8 (standard layout), bytes 2..8 (packed layout).
    let payload_u32 = word as u32;
    let packed_u48 = word & 0xFFFF_FFFF_FFFF;
    Some(match data_type {
        DataType::Short3 => Body::Short3(shorts(word)),
        DataType::Float => Body::Float(f32::from_bits(payload_u32)),
        DataType::ChannelStates => Body::ChannelStates(channel_states_of(packed_u48)),
        DataType::FccStatus => Body::FccStatus {
            reconfiguration_stage: byte(word, 2),
            cycle: payload_u32,
        },
        DataType::Uchar4 => Body::Heartbeat(NodeState::from_code(byte(word, 4))?),
        DataType::Evaluation => Body::Evaluation(Evaluation::of_payload(word)?),
        DataType::Identification => Body::Identification(Identification::of_payload(word)?),
        DataType::SensorMonitor => Body::SensorMonitor(SensorReport::of_payload(word)?),
    })
}

impl SensorReport {
    /// The payload: the sensor in byte 2, the flags in byte 3, the value's IEEE 754 bits in
    /// bytes 4..8.
    fn payload(&self) -> u64 {
        let flags = ((sensor_state_code(self.state) as u8) << flag::SENSOR_STATE)
            | (u8::from(self.synthetic) << flag::SYNTHETIC)
            | (sensor_fault_code(self.fault_type) << flag::SENSOR_FAULT_TYPE)
            | (u8::from(self.unexplained) << flag::UNEXPLAINED);
        let [v0, v1, v2, v3] = self.value.to_bits().to_be_bytes();
        u64::from_be_bytes([0, 0, self.sensor.index() as u8, flags, v0, v1, v2, v3])
    }

    /// The report a data field `word` carries, `None` for an undefined sensor, state or type.
    /// Bit 0 of the flags byte is reserved: sent as zero, not read.
    fn of_payload(word: u64) -> Option<SensorReport> {
        let flags = byte(word, 3);
        Some(SensorReport {
            sensor: FlightSensor::from_index(usize::from(byte(word, 2)))?,
            state: sensor_state_of(u64::from(flags >> flag::SENSOR_STATE))?,
            synthetic: (flags >> flag::SYNTHETIC) & 1 != 0,
            fault_type: sensor_fault_of((flags >> flag::SENSOR_FAULT_TYPE) & 0b111)?,
            unexplained: (flags >> flag::UNEXPLAINED) & 1 != 0,
            value: f32::from_bits(word as u32),
        })
    }
}

/// The 48-bit payload of `FCC_FAULT_STATES`: two bits an input, input 0 in the two most
/// significant bits.
fn channel_states_word(states: &[ChannelIndication; INPUT_COUNT]) -> u64 {
    states
        .iter()
        .fold(0u64, |word, state| (word << 2) | state.bits())
}

/// The indications of a 48-bit `FCC_FAULT_STATES` payload ([`channel_states_word`] reversed).
fn channel_states_of(packed_u48: u64) -> [ChannelIndication; INPUT_COUNT] {
    let mut states = [ChannelIndication::Healthy; INPUT_COUNT];
    for (index, state) in states.iter_mut().enumerate() {
        // Input 0 sits in the two most significant bits of the 48.
        let shift = 46usize.saturating_sub(index.saturating_mul(2));
        *state = ChannelIndication::from_bits(packed_u48 >> shift);
    }
    states
}

/// The payload both monitor frames share: the input in byte 2, a flags byte in byte 3 and two
/// raw values in bytes 4..8; read back with [`byte`] and [`short`].
fn monitor_payload(input: Input, flags: u8, values: [i16; 2]) -> u64 {
    let [a, b] = values;
    let [a0, a1] = a.to_be_bytes();
    let [b0, b1] = b.to_be_bytes();
    u64::from_be_bytes([0, 0, input.index() as u8, flags, a0, a1, b0, b1])
}

impl Evaluation {
    /// The `FDD_EVALUATION` payload of this evaluation.
    fn payload(&self) -> u64 {
        let flags = (monitoring_code(self.state) << flag::STATE)
            | (stage_code(self.stage) << flag::STAGE)
            | (u8::from(self.saturated) << flag::SATURATED)
            | (u8::from(self.decision) << flag::DECISION);
        monitor_payload(self.input, flags, [self.theta_log10, self.threshold_log10])
    }

    /// The evaluation an `FDD_EVALUATION` data field `word` carries, `None` for an undefined
    /// input, state or stage.
    fn of_payload(word: u64) -> Option<Evaluation> {
        let flags = byte(word, 3);
        Some(Evaluation {
            input: Input::from_index(usize::from(byte(word, 2)))?,
            state: monitoring_of(flags >> flag::STATE)?,
            stage: stage_of((flags >> flag::STAGE) & 0b111)?,
            saturated: (flags >> flag::SATURATED) & 1 != 0,
            decision: (flags >> flag::DECISION) & 1 != 0,
            theta_log10: short(word, 1),
            threshold_log10: short(word, 2),
        })
    }
}

impl Identification {
    /// The `FDD_IDENTIFICATION` payload of this identification.
    fn payload(&self) -> u64 {
        let flags = (fault_type_code(self.fault_type) << flag::FAULT_TYPE)
            | (u8::from(self.confident) << flag::CONFIDENT);
        monitor_payload(self.input, flags, [self.value, self.frequency])
    }

    /// The identification an `FDD_IDENTIFICATION` data field `word` carries, `None` for an
    /// undefined input or fault type. Bits 3..0 of the flags byte are reserved: sent as zero,
    /// not read.
    fn of_payload(word: u64) -> Option<Identification> {
        let flags = byte(word, 3);
        Some(Identification {
            input: Input::from_index(usize::from(byte(word, 2)))?,
            fault_type: fault_type_of(flags >> flag::FAULT_TYPE)?,
            confident: (flags >> flag::CONFIDENT) & 1 != 0,
            value: short(word, 1),
            frequency: short(word, 2),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wire::{Node, MESSAGES};

    fn frame(id: u16, data: [u8; 8]) -> Frame {
        Frame::new(id, &data).unwrap()
    }

    // ACT_CMD_0 (id 300 = 0x12C), counter 7: aileron_outer_left = -0.25 rad (raw -8333 =
    // 0xDF73), aileron_outer_right = 0 (raw 0), aileron_inner_left = missing (0x8000).
    static COMMAND: [u8; 8] = [0x07, 0x64, 0xDF, 0x73, 0x00, 0x00, 0x80, 0x00];

    // FDD_SENSOR_MONITOR (id 334), counter 5: sensor 1 (pitch_rate), flags 0xA4 = state
    // isolated (10), synthetic (1), fault type bias (001), not unexplained (0), reserved 0;
    // value 0.01 as IEEE 754 (0x3C23D70A).
    static SENSOR_MONITOR: [u8; 8] = [0x05, 0x69, 0x01, 0xA4, 0x3C, 0x23, 0xD7, 0x0A];

    #[test]
    fn sensor_monitor_frame_parse_and_emit() {
        let repr = Repr::parse(&frame(334, SENSOR_MONITOR)).unwrap();
        assert_eq!(repr.message, Message::SENSOR_MONITOR);
        assert_eq!(repr.counter, 5);
        let report = SensorReport {
            sensor: FlightSensor::PitchRate,
            state: SensorState::Isolated,
            synthetic: true,
            fault_type: Some(SensorFaultType::Bias),
            unexplained: false,
            value: 0.01,
        };
        assert_eq!(repr.body, Body::SensorMonitor(report));
        assert_eq!(repr.emit().data(), &SENSOR_MONITOR[..]);
        // State code 3, a fault type code 6 and sensor 16 mean nothing: rejected.
        for (byte, value) in [(3, 0xE4), (3, 0xB8), (2, 16)] {
            let mut bad = SENSOR_MONITOR;
            bad[byte] = value;
            assert_eq!(
                Repr::parse(&frame(334, bad)),
                Err(ParseError::Value { id: 334 }),
                "byte {byte} = {value:#x}"
            );
        }
    }

    #[test]
    fn command_frame_parse_and_emit() {
        let repr = Repr::parse(&frame(300, COMMAND)).unwrap();
        assert_eq!(repr.message, Message::command(0).unwrap());
        assert_eq!(repr.counter, 7);
        assert_eq!(repr.body, Body::Short3([-8333, 0, i16::MIN]));
        assert_eq!(repr.emit(), frame(300, COMMAND));
        let signals = repr.message.spec().signals;
        assert_eq!(signals[2].name, "aileron_outer_left");
        assert!((signals[2].scaling().decode(-8333) + 0.25).abs() < 1.5e-5);
    }

    // ACT_POS_7 (id 317, ACE4): throttle_2, 3, 4 = 1.0, 0.5, 0.0 (raw 20000, 10000, 0).
    static FEEDBACK: [u8; 8] = [0x00, 0x64, 0x4E, 0x20, 0x27, 0x10, 0x00, 0x00];

    #[test]
    fn feedback_frame_parse_and_emit() {
        let repr = Repr::parse(&frame(317, FEEDBACK)).unwrap();
        assert_eq!(repr.body, Body::Short3([20_000, 10_000, 0]));
        assert_eq!(repr.message.spec().producer, Node::Ace4);
        assert_eq!(repr.message.spec().signals[2].name, "throttle_2");
        assert_eq!(repr.emit(), frame(317, FEEDBACK));
    }

    // ALTITUDE (325) from ADIRU (node 6), counter 0xFE: 10 000 m = 0x461C4000.
    static ALTITUDE_FRAME: [u8; 8] = [0x06, 0x02, 0x00, 0xFE, 0x46, 0x1C, 0x40, 0x00];

    #[test]
    fn altitude_frame_parse_and_emit() {
        let repr = Repr::parse(&frame(325, ALTITUDE_FRAME)).unwrap();
        assert_eq!(repr.counter, 0xFE);
        assert_eq!(repr.body, Body::Float(10_000.0));
        assert_eq!(repr.emit(), frame(325, ALTITUDE_FRAME));
        let mut wrong_node = ALTITUDE_FRAME;
        wrong_node[0] = 1;
        assert_eq!(
            Repr::parse(&frame(325, wrong_node)),
            Err(ParseError::Node { id: 325, found: 1 })
        );
    }

    // FCC_FAULT_STATES (330), counter 1: input 0 Failed (10), input 1 Suspected (01), input 23
    // Unmonitored (11): bits 10 01 00.. 11 = 0x90 0x00 0x00 0x00 0x00 0x03.
    static FAULT_FRAME: [u8; 8] = [0x01, 0x65, 0x90, 0x00, 0x00, 0x00, 0x00, 0x03];

    #[test]
    fn fault_state_frame_parse_and_emit() {
        let repr = Repr::parse(&frame(330, FAULT_FRAME)).unwrap();
        let mut states = [ChannelIndication::Healthy; INPUT_COUNT];
        states[0] = ChannelIndication::Failed;
        states[1] = ChannelIndication::Suspected;
        states[23] = ChannelIndication::Unmonitored;
        assert_eq!(repr.body, Body::ChannelStates(states));
        assert_eq!(repr.emit(), frame(330, FAULT_FRAME));
    }

    // FCC_STATUS (331), node 1, type 102, stage 2, counter 0x10, cycle 0x00012345.
    static STATUS_FRAME: [u8; 8] = [0x01, 0x66, 0x02, 0x10, 0x00, 0x01, 0x23, 0x45];

    #[test]
    fn fcc_status_frame_parse_and_emit() {
        let repr = Repr::parse(&frame(331, STATUS_FRAME)).unwrap();
        assert_eq!(repr.counter, 0x10);
        assert_eq!(
            repr.body,
            Body::FccStatus {
                reconfiguration_stage: 2,
                cycle: 0x12345
            }
        );
        assert_eq!(repr.emit(), frame(331, STATUS_FRAME));
    }

    // HEARTBEAT_ACE2 (2002), node 3, UCHAR4, counter 0x80, state Degraded.
    static HEARTBEAT_FRAME: [u8; 8] = [0x03, 0x10, 0x00, 0x80, 0x02, 0x00, 0x00, 0x00];

    #[test]
    fn heartbeat_frame_parse_and_emit() {
        let repr = Repr::parse(&frame(2002, HEARTBEAT_FRAME)).unwrap();
        assert_eq!(repr.message, Message::heartbeat(Node::Ace2));
        assert_eq!(repr.body, Body::Heartbeat(NodeState::Degraded));
        assert_eq!(repr.emit(), frame(2002, HEARTBEAT_FRAME));
        let mut bad = HEARTBEAT_FRAME;
        bad[4] = 9;
        assert_eq!(
            Repr::parse(&frame(2002, bad)),
            Err(ParseError::Value { id: 2002 })
        );
    }

    // PILOT_STICK (326), counter 5: stick_roll 1.0 (raw 10000 = 0x2710), stick_pitch -0.5
    // (raw -5000 = 0xEC78), pedals 0.
    static STICK_FRAME: [u8; 8] = [0x05, 0x64, 0x27, 0x10, 0xEC, 0x78, 0x00, 0x00];

    #[test]
    fn pilot_stick_frame_parse_and_emit() {
        let repr = Repr::parse(&frame(326, STICK_FRAME)).unwrap();
        assert_eq!(repr.message, Message::cockpit(0).unwrap());
        assert_eq!(repr.message.spec().producer, Node::Cockpit);
        assert_eq!(repr.body, Body::Short3([10_000, -5_000, 0]));
        let signals = repr.message.spec().signals;
        assert_eq!(signals[2].scaling().decode(10_000), 1.0);
        assert_eq!(signals[3].scaling().decode(-5_000), -0.5);
        assert_eq!(repr.emit(), frame(326, STICK_FRAME));
    }

    // FCP_MODES (328), counter 9: heading hold π/2 (raw (π/2 − π)/1e-4 = -15708 = 0xC2A4),
    // altitude no value (manual pitch), airspeed hold 150 m/s (raw 7500 = 0x1D4C).
    static MODES_FRAME: [u8; 8] = [0x09, 0x64, 0xC2, 0xA4, 0x80, 0x00, 0x1D, 0x4C];

    #[test]
    fn fcp_modes_frame_parse_and_emit() {
        let repr = Repr::parse(&frame(328, MODES_FRAME)).unwrap();
        assert_eq!(repr.body, Body::Short3([-15_708, i16::MIN, 7_500]));
        let signals = repr.message.spec().signals;
        assert_eq!(signals[2].name, "heading_hold");
        let heading = signals[2].scaling().decode(-15_708);
        assert!((heading - core::f32::consts::FRAC_PI_2).abs() < 1e-4);
        assert!(signals[3].scaling().decode(i16::MIN).is_nan());
        assert_eq!(signals[4].scaling().decode(7_500), 150.0);
        assert_eq!(repr.emit(), frame(328, MODES_FRAME));
    }

    // FDD_EVALUATION (332, data type 103), counter 0x2A: input 2 (aileron_inner_left),
    // isolated (2 << 5), excluded (4 << 2), not saturated, decision 1: flags 0x51;
    // θ = 1e-3 (log10 -3 = raw -3000 = 0xF448), J_th = 4e-6 (log10 -5.398 = raw 0xEAEA).
    static EVALUATION_FRAME: [u8; 8] = [0x2A, 0x67, 0x02, 0x51, 0xF4, 0x48, 0xEA, 0xEA];

    #[test]
    fn evaluation_frame_parse_and_emit() {
        let repr = Repr::parse(&frame(332, EVALUATION_FRAME)).unwrap();
        assert_eq!(repr.counter, 0x2A);
        let Body::Evaluation(e) = repr.body else {
            panic!("{repr:?}")
        };
        assert_eq!(
            e,
            Evaluation {
                input: Input::AileronInnerLeft,
                state: Some(MonitoringState::Isolated),
                stage: Stage::Excluded,
                saturated: false,
                decision: true,
                theta_log10: -3000,
                threshold_log10: -5398,
            }
        );
        assert!((e.theta() - 1e-3).abs() < 1e-9);
        assert!((e.threshold() / 4e-6 - 1.0).abs() < 1.2e-3);
        assert_eq!(repr.emit(), frame(332, EVALUATION_FRAME));
        // An input without a channel: state 7, θ and J_th "no value".
        let mut bare = [0x00, 0x67, 0x17, 0xE0, 0x80, 0x00, 0x80, 0x00];
        let Body::Evaluation(e) = Repr::parse(&frame(332, bare)).unwrap().body else {
            panic!()
        };
        assert_eq!((e.input, e.state), (Input::Throttle4, None));
        assert!(e.theta().is_nan() && e.threshold().is_nan());
        // Undefined codes: input 24, state 5, stage 5.
        for (byte, value) in [(2, 24u8), (3, 0xA0), (3, 0x14)] {
            bare[byte] = value;
            assert_eq!(
                Repr::parse(&frame(332, bare)),
                Err(ParseError::Value { id: 332 }),
                "byte {byte} = {value:#x}"
            );
            bare = [0x00, 0x67, 0x17, 0xE0, 0x80, 0x00, 0x80, 0x00];
        }
    }

    // FDD_IDENTIFICATION (333, data type 104), counter 0x2A: input 2, stuck (1 << 5),
    // confident (1 << 4): flags 0x30; value 0.1173 rad (raw 1173 = 0x0495), frequency 0.
    static IDENTIFICATION_FRAME: [u8; 8] = [0x2A, 0x68, 0x02, 0x30, 0x04, 0x95, 0x00, 0x00];

    #[test]
    fn identification_frame_parse_and_emit() {
        let repr = Repr::parse(&frame(333, IDENTIFICATION_FRAME)).unwrap();
        let Body::Identification(i) = repr.body else {
            panic!("{repr:?}")
        };
        assert_eq!(i.input, Input::AileronInnerLeft);
        assert_eq!(i.fault_type, Some(FaultType::Stuck));
        assert!(i.confident);
        assert!((i.value() - 0.1173).abs() < 1e-6);
        assert_eq!(i.frequency_hz(), 0.0);
        assert_eq!(repr.emit(), frame(333, IDENTIFICATION_FRAME));
        // The four reserved bits are not read, and are sent as zero.
        let mut reserved = IDENTIFICATION_FRAME;
        reserved[3] |= 0x0F;
        let repr = Repr::parse(&frame(333, reserved)).unwrap();
        assert_eq!(repr.emit(), frame(333, IDENTIFICATION_FRAME));
        // Every three-bit type code is defined since issue 16: 6 runaway then stuck, 7
        // disconnected.
        let mut last = IDENTIFICATION_FRAME;
        last[3] = 0xF0; // fault type 7, confident
        let repr = Repr::parse(&frame(333, last)).unwrap();
        let Body::Identification(i) = repr.body else {
            panic!("{repr:?}")
        };
        assert_eq!(i.fault_type, Some(FaultType::Disconnected));
        // A monitor frame of the wrong data type or length is rejected like any other.
        assert_eq!(
            Repr::parse(&frame(333, EVALUATION_FRAME)),
            Err(ParseError::DataType {
                id: 333,
                found: 103
            })
        );
        assert_eq!(
            Repr::parse(&Frame::new(332, &EVALUATION_FRAME[..6]).unwrap()),
            Err(ParseError::Length { id: 332, len: 6 })
        );
    }

    // HEARTBEAT_COCKPIT (2006), node 7, UCHAR4, counter 1, operational.
    static COCKPIT_HEARTBEAT: [u8; 8] = [0x07, 0x10, 0x00, 0x01, 0x01, 0x00, 0x00, 0x00];

    #[test]
    fn cockpit_heartbeat_parse_and_emit() {
        let repr = Repr::parse(&frame(2006, COCKPIT_HEARTBEAT)).unwrap();
        assert_eq!(repr.message, Message::heartbeat(Node::Cockpit));
        assert_eq!(repr.body, Body::Heartbeat(NodeState::Operational));
        assert_eq!(repr.emit(), frame(2006, COCKPIT_HEARTBEAT));
    }

    #[test]
    fn malformed_frames_are_rejected_with_their_reason() {
        assert_eq!(
            Repr::parse(&frame(0x7FF, COMMAND)),
            Err(ParseError::UnknownId(0x7FF))
        );
        let short = Frame::new(300, &COMMAND[..7]).unwrap();
        assert_eq!(
            Repr::parse(&short),
            Err(ParseError::Length { id: 300, len: 7 })
        );
        assert_eq!(
            Repr::parse(&frame(300, ALTITUDE_FRAME)),
            Err(ParseError::DataType { id: 300, found: 2 })
        );
    }

    #[test]
    fn signal_extraction_follows_the_byte_layout() {
        let data = COMMAND;
        let signals = MESSAGES[0].signals;
        assert_eq!(signals[0].extract(&data), Some(7));
        assert_eq!(signals[1].extract(&data), Some(100));
        assert_eq!(signals[2].extract(&data), Some(0xDF73));
        assert_eq!(signals[4].extract(&data), Some(0x8000));
        let faults = Message::FAULT_STATES.spec().signals;
        assert_eq!(faults[2].extract(&FAULT_FRAME), Some(2));
        assert_eq!(faults[3].extract(&FAULT_FRAME), Some(1));
        assert_eq!(faults[25].extract(&FAULT_FRAME), Some(3));
    }

    /// The value of signal `name` of `message` in `data`, as a DBC reader extracts it.
    fn signal(message: Message, name: &str, data: &[u8; 8]) -> u64 {
        let signal = message.spec().signals.iter().find(|s| s.name == name);
        signal.unwrap().extract(data).unwrap()
    }

    #[test]
    fn the_tables_monitor_signals_read_the_fields_parse_reads() {
        let data = &EVALUATION_FRAME;
        let Body::Evaluation(e) = Repr::parse(&frame(332, *data)).unwrap().body else {
            panic!()
        };
        let m = Message::EVALUATION;
        assert_eq!(signal(m, "input", data), e.input.index() as u64);
        let state = signal(m, "monitoring_state", data);
        assert_eq!(state, u64::from(monitoring_code(e.state)));
        let stage = signal(m, "reconfiguration_stage", data);
        assert_eq!(stage, u64::from(stage_code(e.stage)));
        assert_eq!(signal(m, "saturated", data), u64::from(e.saturated));
        assert_eq!(signal(m, "decision", data), u64::from(e.decision));
        assert_eq!(
            signal(m, "theta_log10", data),
            u64::from(e.theta_log10 as u16)
        );
        let threshold = signal(m, "threshold_log10", data);
        assert_eq!(threshold, u64::from(e.threshold_log10 as u16));

        let data = &IDENTIFICATION_FRAME;
        let Body::Identification(i) = Repr::parse(&frame(333, *data)).unwrap().body else {
            panic!()
        };
        let m = Message::IDENTIFICATION;
        assert_eq!(signal(m, "input", data), i.input.index() as u64);
        let fault_type = signal(m, "fault_type", data);
        assert_eq!(fault_type, u64::from(fault_type_code(i.fault_type)));
        assert_eq!(signal(m, "confident", data), u64::from(i.confident));
        assert_eq!(signal(m, "value", data), u64::from(i.value as u16));
        assert_eq!(signal(m, "frequency", data), u64::from(i.frequency as u16));
    }
}
