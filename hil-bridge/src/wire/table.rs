//! The message table of the bus: every message's identifier, producer, class, data type and
//! signals, the one definition both ends, the bus-load budget and the DBC file use.
//!
//! Identifiers (11-bit, lower wins arbitration), all from CANaerospace 1.7's ranges:
//!
//! | id        | message                     | producer | class     | layout              |
//! |-----------|-----------------------------|----------|-----------|---------------------|
//! | 300–307   | actuator commands, 3 inputs each | FCC | command   | packed SHORT3       |
//! | 310–317   | actuator positions u_ac, 3 each  | ACE1–4 | feedback | packed SHORT3     |
//! | 320       | body rates p, q, r          | ADIRU    | sensor    | packed SHORT3       |
//! | 321       | specific force x, y, z      | ADIRU    | sensor    | packed SHORT3       |
//! | 322       | roll, pitch, true heading   | ADIRU    | sensor    | packed SHORT3       |
//! | 323       | TAS, CAS, Mach              | ADIRU    | sensor    | packed SHORT3       |
//! | 324       | α, β, vertical speed        | ADIRU    | sensor    | packed SHORT3       |
//! | 325       | pressure altitude           | ADIRU    | sensor    | standard FLOAT      |
//! | 326       | sidestick roll, pitch, pedals | cockpit | cockpit  | packed SHORT3       |
//! | 327       | throttle levers, speed brake lever | cockpit | cockpit | packed SHORT3    |
//! | 328       | autopilot targets (heading, altitude, airspeed) | cockpit | cockpit | packed SHORT3 |
//! | 330       | per-channel fault states    | FCC      | status    | packed 24 × 2 bits  |
//! | 331       | reconfiguration stage, cycle counter | FCC | status | standard, user type 102 |
//! | 332       | one input's evaluation: state, stage, θ, J_th | FCC | monitor | packed, user type 103 |
//! | 333       | one input's identified fault: type, value, frequency | FCC | monitor | packed, user type 104 |
//! | 334       | one flight sensor's monitoring: state, synthetic, identified fault and value | FCC | monitor | packed, user type 105 |
//! | 2000–2006 | heartbeats FCC, ACE1–4, ADIRU, cockpit | each node | heartbeat | standard UCHAR4 |
//!
//! Commands, positions, sensors and the cockpit are normal-operation data (300–1799), commands
//! first so they win arbitration, the FCC's monitoring for the displays last of them; the
//! heartbeats are low-priority node service (2000–2031) so that they never delay control data. The numbers inside the ranges are this project's assignment: they are
//! not CANaerospace's predefined identifier list, and a tool that assumes that list will
//! misname them (the DBC file names them right).
//!
//! Actuator inputs go three to a frame in [`fcc::inputs::Input::ALL`] order (frame k carries
//! inputs 3k, 3k+1, 3k+2). Actuator control electronics node ACE*n* (n = 1..4) drives the
//! inputs of command frames 2(n−1) and 2(n−1)+1 and reports their positions.
//!
//! The cockpit (sidestick, pedals, levers, the flight control panel's autopilot) is a node of
//! its own: the FCC's pilot inputs and modes reach it only in the three cockpit frames. An
//! autopilot target that is "no value" (raw −32768) selects the manual mode of its axis.
//!
//! The FCC's fault monitoring table (per input: state, θ against J_th, identified fault,
//! reconfiguration stage) is too large for every cycle, so it goes round robin: the two
//! monitor frames of cycle k carry input k mod 24 ([`Body::Evaluation`](super::Body::Evaluation),
//! [`Body::Identification`](super::Body::Identification)), the whole table every 24 cycles. Each identifier is still sent
//! once a cycle, so the rolling counter and the bus load work as for every other message.

use fcc::inputs::{Input, INPUT_COUNT};

use super::canas::DataType;
use super::frame::MAX_DLC;
use super::node::Node;
use super::scaling::{self, Scaling};

/// What a message is for; the bus-load budget is kept per class.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MessageClass {
    /// Actuator commands, FCC to actuators.
    Command,
    /// Measured actuator positions u_ac, actuators to FCC.
    Feedback,
    /// Inertial and air data, sensor node to FCC.
    Sensor,
    /// The pilot's controls and the autopilot's modes, cockpit to FCC.
    Cockpit,
    /// FCC status and health.
    Status,
    /// The FCC's fault monitoring table, round robin, FCC to the cockpit's displays.
    Monitor,
    /// Node heartbeats.
    Heartbeat,
}

impl MessageClass {
    /// Every class, in the order the bus-load report lists them.
    pub const ALL: [MessageClass; CLASS_COUNT] = [
        MessageClass::Command,
        MessageClass::Feedback,
        MessageClass::Sensor,
        MessageClass::Cockpit,
        MessageClass::Status,
        MessageClass::Monitor,
        MessageClass::Heartbeat,
    ];

    /// Lower-case name for reports.
    pub const fn name(self) -> &'static str {
        match self {
            MessageClass::Command => "command",
            MessageClass::Feedback => "feedback",
            MessageClass::Sensor => "sensor",
            MessageClass::Cockpit => "cockpit",
            MessageClass::Status => "status",
            MessageClass::Monitor => "monitor",
            MessageClass::Heartbeat => "heartbeat",
        }
    }
}

/// How a signal's bits are read.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SignalKind {
    /// Unsigned integer.
    Unsigned,
    /// Two's-complement integer.
    Signed,
    /// IEEE 754 single precision (32 bits).
    Float,
}

/// One signal of a message: its place in the data bytes and its scaling.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Signal {
    /// Name, unique within its message (the DBC signal name).
    pub name: &'static str,
    /// Position of the signal's most significant bit, counted from bit 7 of byte 0 as 0
    /// (big-endian bit order: bit 8 is bit 7 of byte 1).
    pub msb: u8,
    /// Width in bits.
    pub bits: u8,
    /// Integer or float.
    pub kind: SignalKind,
    /// Physical value per raw step.
    pub factor: f32,
    /// Physical value of raw 0.
    pub offset: f32,
    /// Unit (DBC).
    pub unit: &'static str,
}

impl Signal {
    const fn raw(name: &'static str, msb: u8, bits: u8) -> Signal {
        Signal {
            name,
            msb,
            bits,
            kind: SignalKind::Unsigned,
            factor: 1.0,
            offset: 0.0,
            unit: "",
        }
    }

    const fn scaled(name: &'static str, msb: u8, scaling: Scaling) -> Signal {
        Signal {
            name,
            msb,
            bits: 16,
            kind: SignalKind::Signed,
            factor: scaling.factor,
            offset: scaling.offset,
            unit: scaling.unit,
        }
    }

    /// The scaling of a 16-bit signal.
    pub const fn scaling(&self) -> Scaling {
        Scaling::new(self.factor, self.offset, self.unit)
    }

    /// The signal's raw bits in `data` (big-endian), or `None` if they lie past the data.
    pub fn extract(&self, data: &[u8; MAX_DLC]) -> Option<u64> {
        let end = usize::from(self.msb).checked_add(usize::from(self.bits))?;
        if end > 64 || self.bits == 0 {
            return None;
        }
        let word = u64::from_be_bytes(*data);
        let shift = 64usize.checked_sub(end)?;
        let mask = u64::MAX
            .checked_shr(64u32.checked_sub(u32::from(self.bits))?)
            .unwrap_or(0);
        Some((word >> shift) & mask)
    }
}

/// One row of the message table.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MessageSpec {
    /// The 11-bit identifier.
    pub id: u16,
    /// Name (the DBC message name).
    pub name: &'static str,
    /// Class for the bus-load budget.
    pub class: MessageClass,
    /// The one node that sends it.
    pub producer: Node,
    /// The data type in byte 1.
    pub data_type: DataType,
    /// Every signal, header bytes included, in bit order.
    pub signals: &'static [Signal],
}

/// First identifier of the actuator command frames.
pub const COMMAND_BASE_ID: u16 = 300;
/// First identifier of the actuator position frames.
pub const FEEDBACK_BASE_ID: u16 = 310;
/// First identifier of the sensor frames.
pub const SENSOR_BASE_ID: u16 = 320;
/// First identifier of the cockpit frames.
pub const COCKPIT_BASE_ID: u16 = 326;
/// Identifier of the per-channel fault state frame.
pub const FAULT_STATES_ID: u16 = 330;
/// Identifier of the FCC status frame.
pub const FCC_STATUS_ID: u16 = 331;
/// Identifier of the monitor frame with one input's evaluation.
pub const EVALUATION_ID: u16 = 332;
/// Identifier of the monitor frame with one input's identified fault.
pub const IDENTIFICATION_ID: u16 = 333;
/// Identifier of the monitor frame with one flight sensor's monitoring.
pub const SENSOR_MONITOR_ID: u16 = 334;
/// First heartbeat identifier (FCC); node n's is this plus its index in [`Node::ALL`].
pub const HEARTBEAT_BASE_ID: u16 = 2000;

/// Actuator inputs per packed frame.
pub const VALUES_PER_FRAME: usize = 3;
/// Command frames a cycle (24 inputs, three a frame).
pub const COMMAND_FRAMES: usize = INPUT_COUNT / VALUES_PER_FRAME;
/// Actuator position frames a cycle.
pub const FEEDBACK_FRAMES: usize = COMMAND_FRAMES;
/// Sensor frames a cycle.
pub const SENSOR_FRAMES: usize = 6;
/// Cockpit frames a cycle.
pub const COCKPIT_FRAMES: usize = 3;
/// Status frames a cycle (the channels' fault states, the FCC's status).
pub const STATUS_FRAMES: usize = 2;
/// Monitor frames a cycle (one input's evaluation and identification, one flight sensor's
/// monitoring).
pub const MONITOR_FRAMES: usize = 3;
/// Heartbeat frames a cycle (one per node).
pub const HEARTBEAT_FRAMES: usize = Node::ALL.len();
/// Rows of the message table.
pub const MESSAGE_COUNT: usize = COMMAND_FRAMES
    + FEEDBACK_FRAMES
    + SENSOR_FRAMES
    + COCKPIT_FRAMES
    + STATUS_FRAMES
    + MONITOR_FRAMES
    + HEARTBEAT_FRAMES;
/// Message classes.
pub const CLASS_COUNT: usize = 7;

const COUNTER: Signal = Signal::raw("message_code", 0, 8);
const DATA_TYPE: Signal = Signal::raw("data_type", 8, 8);
const NODE_ID: Signal = Signal::raw("node_id", 0, 8);
const SERVICE_CODE: Signal = Signal::raw("service_code", 16, 8);
const STANDARD_COUNTER: Signal = Signal::raw("message_code", 24, 8);

// Evaluated only at compile time (it builds a `static`): an index out of range fails the
// build, it cannot panic at run time.
#[allow(clippy::indexing_slicing)]
const fn actuator_group(group: usize) -> [Signal; 5] {
    let base = group * VALUES_PER_FRAME;
    let a = Input::ALL[base];
    let b = Input::ALL[base + 1];
    let c = Input::ALL[base + 2];
    [
        COUNTER,
        DATA_TYPE,
        Signal::scaled(a.name(), 16, scaling::actuator(a)),
        Signal::scaled(b.name(), 32, scaling::actuator(b)),
        Signal::scaled(c.name(), 48, scaling::actuator(c)),
    ]
}

// Evaluated only at compile time (it builds a `static`): an index out of range fails the
// build, it cannot panic at run time.
#[allow(clippy::indexing_slicing)]
const fn actuator_groups() -> [[Signal; 5]; COMMAND_FRAMES] {
    let mut groups = [[COUNTER; 5]; COMMAND_FRAMES];
    let mut group = 0;
    while group < COMMAND_FRAMES {
        groups[group] = actuator_group(group);
        group += 1;
    }
    groups
}

static ACTUATOR_SIGNALS: [[Signal; 5]; COMMAND_FRAMES] = actuator_groups();

const fn short3(names: [&'static str; 3], scalings: [Scaling; 3]) -> [Signal; 5] {
    [
        COUNTER,
        DATA_TYPE,
        Signal::scaled(names[0], 16, scalings[0]),
        Signal::scaled(names[1], 32, scalings[1]),
        Signal::scaled(names[2], 48, scalings[2]),
    ]
}

static BODY_RATES: [Signal; 5] = short3(["p", "q", "r"], [scaling::BODY_RATE; 3]);
static SPECIFIC_FORCE: [Signal; 5] = short3(["fx", "fy", "fz"], [scaling::SPECIFIC_FORCE; 3]);
static ATTITUDE: [Signal; 5] = short3(
    ["roll", "pitch", "heading"],
    [scaling::EULER_ANGLE, scaling::EULER_ANGLE, scaling::HEADING],
);
static AIR_SPEEDS: [Signal; 5] = short3(
    ["true_airspeed", "calibrated_airspeed", "mach"],
    [scaling::AIRSPEED, scaling::AIRSPEED, scaling::MACH],
);
static AIR_FLOW: [Signal; 5] = short3(
    ["alpha", "beta", "vertical_speed"],
    [
        scaling::FLOW_ANGLE,
        scaling::FLOW_ANGLE,
        scaling::VERTICAL_SPEED,
    ],
);
static ALTITUDE: [Signal; 5] = [
    NODE_ID,
    DATA_TYPE,
    SERVICE_CODE,
    STANDARD_COUNTER,
    Signal {
        name: "altitude",
        msb: 32,
        bits: 32,
        kind: SignalKind::Float,
        factor: 1.0,
        offset: 0.0,
        unit: "m",
    },
];

// Evaluated only at compile time (it builds a `static`): an index out of range fails the
// build, it cannot panic at run time.
#[allow(clippy::indexing_slicing)]
const fn fault_state_signals() -> [Signal; 2 + INPUT_COUNT] {
    let mut signals = [COUNTER; 2 + INPUT_COUNT];
    signals[1] = DATA_TYPE;
    let mut index = 0;
    while index < INPUT_COUNT {
        signals[2 + index] = Signal::raw(Input::ALL[index].name(), 16 + 2 * index as u8, 2);
        index += 1;
    }
    signals
}

static PILOT_STICK: [Signal; 5] =
    short3(["stick_roll", "stick_pitch", "pedals"], [scaling::PILOT; 3]);
static PILOT_LEVERS: [Signal; 5] = short3(
    [
        "throttle_lever_left",
        "throttle_lever_right",
        "speed_brake_lever",
    ],
    [scaling::PILOT; 3],
);
static FCP_MODES: [Signal; 5] = short3(
    ["heading_hold", "altitude_hold", "airspeed_hold"],
    [
        scaling::HEADING,
        scaling::ALTITUDE_TARGET,
        scaling::AIRSPEED,
    ],
);

const MONITOR_INPUT: Signal = Signal::raw("input", 16, 8);
static EVALUATION: [Signal; 9] = [
    COUNTER,
    DATA_TYPE,
    MONITOR_INPUT,
    Signal::raw("monitoring_state", 24, 3),
    Signal::raw("reconfiguration_stage", 27, 3),
    Signal::raw("saturated", 30, 1),
    Signal::raw("decision", 31, 1),
    Signal::scaled("theta_log10", 32, scaling::LOG10),
    Signal::scaled("threshold_log10", 48, scaling::LOG10),
];
static IDENTIFICATION: [Signal; 7] = [
    COUNTER,
    DATA_TYPE,
    MONITOR_INPUT,
    Signal::raw("fault_type", 24, 3),
    Signal::raw("confident", 27, 1),
    Signal::scaled("value", 32, scaling::IDENTIFIED_VALUE),
    Signal::scaled("frequency", 48, scaling::FREQUENCY),
];

static FAULT_STATES: [Signal; 2 + INPUT_COUNT] = fault_state_signals();
static SENSOR_MONITOR: [Signal; 8] = [
    COUNTER,
    DATA_TYPE,
    Signal::raw("sensor", 16, 8),
    Signal::raw("sensor_state", 24, 2),
    Signal::raw("synthetic", 26, 1),
    Signal::raw("fault_type", 27, 3),
    Signal::raw("unexplained", 30, 1),
    Signal {
        name: "value",
        msb: 32,
        bits: 32,
        kind: SignalKind::Float,
        factor: 1.0,
        offset: 0.0,
        unit: "SI",
    },
];
static FCC_STATUS: [Signal; 5] = [
    NODE_ID,
    DATA_TYPE,
    Signal::raw("reconfiguration_stage", 16, 8),
    STANDARD_COUNTER,
    Signal::raw("cycle_counter", 32, 32),
];
static HEARTBEAT: [Signal; 5] = [
    NODE_ID,
    DATA_TYPE,
    SERVICE_CODE,
    STANDARD_COUNTER,
    Signal::raw("node_state", 32, 8),
];

const fn packed(
    id: u16,
    name: &'static str,
    class: MessageClass,
    producer: Node,
    signals: &'static [Signal],
) -> MessageSpec {
    MessageSpec {
        id,
        name,
        class,
        producer,
        data_type: DataType::Short3,
        signals,
    }
}

const fn heartbeat(node: Node, name: &'static str) -> MessageSpec {
    MessageSpec {
        id: HEARTBEAT_BASE_ID + node.index() as u16,
        name,
        class: MessageClass::Heartbeat,
        producer: node,
        data_type: DataType::Uchar4,
        signals: &HEARTBEAT,
    }
}

// Evaluated only at compile time (it builds a `static`): a group out of range fails the
// build, it cannot panic at run time.
#[allow(clippy::indexing_slicing)]
const fn command(group: usize, name: &'static str) -> MessageSpec {
    packed(
        COMMAND_BASE_ID + group as u16,
        name,
        MessageClass::Command,
        Node::Fcc,
        &ACTUATOR_SIGNALS[group],
    )
}

// Evaluated only at compile time, as `command`.
#[allow(clippy::indexing_slicing)]
const fn feedback(group: usize, name: &'static str) -> MessageSpec {
    packed(
        FEEDBACK_BASE_ID + group as u16,
        name,
        MessageClass::Feedback,
        Node::ace_of_group(group),
        &ACTUATOR_SIGNALS[group],
    )
}

const SNS: MessageClass = MessageClass::Sensor;
const CKP: MessageClass = MessageClass::Cockpit;

const fn monitor(
    id: u16,
    name: &'static str,
    data_type: DataType,
    signals: &'static [Signal],
) -> MessageSpec {
    MessageSpec {
        id,
        name,
        class: MessageClass::Monitor,
        producer: Node::Fcc,
        data_type,
        signals,
    }
}

/// The message table: every frame the bus carries, in identifier order.
pub static MESSAGES: [MessageSpec; MESSAGE_COUNT] = [
    command(0, "ACT_CMD_0"),
    command(1, "ACT_CMD_1"),
    command(2, "ACT_CMD_2"),
    command(3, "ACT_CMD_3"),
    command(4, "ACT_CMD_4"),
    command(5, "ACT_CMD_5"),
    command(6, "ACT_CMD_6"),
    command(7, "ACT_CMD_7"),
    feedback(0, "ACT_POS_0"),
    feedback(1, "ACT_POS_1"),
    feedback(2, "ACT_POS_2"),
    feedback(3, "ACT_POS_3"),
    feedback(4, "ACT_POS_4"),
    feedback(5, "ACT_POS_5"),
    feedback(6, "ACT_POS_6"),
    feedback(7, "ACT_POS_7"),
    packed(320, "BODY_RATES", SNS, Node::Adiru, &BODY_RATES),
    packed(321, "SPECIFIC_FORCE", SNS, Node::Adiru, &SPECIFIC_FORCE),
    packed(322, "ATTITUDE", SNS, Node::Adiru, &ATTITUDE),
    packed(323, "AIR_SPEEDS", SNS, Node::Adiru, &AIR_SPEEDS),
    packed(324, "AIR_FLOW", SNS, Node::Adiru, &AIR_FLOW),
    MessageSpec {
        id: 325,
        name: "ALTITUDE",
        class: SNS,
        producer: Node::Adiru,
        data_type: DataType::Float,
        signals: &ALTITUDE,
    },
    packed(326, "PILOT_STICK", CKP, Node::Cockpit, &PILOT_STICK),
    packed(327, "PILOT_LEVERS", CKP, Node::Cockpit, &PILOT_LEVERS),
    packed(328, "FCP_MODES", CKP, Node::Cockpit, &FCP_MODES),
    MessageSpec {
        id: FAULT_STATES_ID,
        name: "FCC_FAULT_STATES",
        class: MessageClass::Status,
        producer: Node::Fcc,
        data_type: DataType::ChannelStates,
        signals: &FAULT_STATES,
    },
    MessageSpec {
        id: FCC_STATUS_ID,
        name: "FCC_STATUS",
        class: MessageClass::Status,
        producer: Node::Fcc,
        data_type: DataType::FccStatus,
        signals: &FCC_STATUS,
    },
    monitor(
        EVALUATION_ID,
        "FDD_EVALUATION",
        DataType::Evaluation,
        &EVALUATION,
    ),
    monitor(
        IDENTIFICATION_ID,
        "FDD_IDENTIFICATION",
        DataType::Identification,
        &IDENTIFICATION,
    ),
    monitor(
        SENSOR_MONITOR_ID,
        "FDD_SENSOR_MONITOR",
        DataType::SensorMonitor,
        &SENSOR_MONITOR,
    ),
    heartbeat(Node::Fcc, "HEARTBEAT_FCC"),
    heartbeat(Node::Ace1, "HEARTBEAT_ACE1"),
    heartbeat(Node::Ace2, "HEARTBEAT_ACE2"),
    heartbeat(Node::Ace3, "HEARTBEAT_ACE3"),
    heartbeat(Node::Ace4, "HEARTBEAT_ACE4"),
    heartbeat(Node::Adiru, "HEARTBEAT_ADIRU"),
    heartbeat(Node::Cockpit, "HEARTBEAT_COCKPIT"),
];

/// A row of [`MESSAGES`], by position: a cheap, always-valid handle.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Message(u8);

impl Message {
    /// Actuator command frame `group` (0..8).
    pub const fn command(group: usize) -> Option<Message> {
        if group < COMMAND_FRAMES {
            Some(Message(group as u8))
        } else {
            None
        }
    }

    /// Actuator position frame `group` (0..8).
    pub const fn feedback(group: usize) -> Option<Message> {
        if group < FEEDBACK_FRAMES {
            Some(Message((COMMAND_FRAMES + group) as u8))
        } else {
            None
        }
    }

    /// Sensor frame `index` (0..6: rates, specific force, attitude, speeds, flow, altitude).
    pub const fn sensor(index: usize) -> Option<Message> {
        if index < SENSOR_FRAMES {
            Some(Message((COMMAND_FRAMES + FEEDBACK_FRAMES + index) as u8))
        } else {
            None
        }
    }

    /// Cockpit frame `index` (0..3: sidestick and pedals, levers, autopilot modes).
    pub const fn cockpit(index: usize) -> Option<Message> {
        if index < COCKPIT_FRAMES {
            Some(Message(
                (COMMAND_FRAMES + FEEDBACK_FRAMES + SENSOR_FRAMES + index) as u8,
            ))
        } else {
            None
        }
    }

    /// The per-channel fault state frame.
    pub const FAULT_STATES: Message = Message(25);
    /// The FCC status frame.
    pub const FCC_STATUS: Message = Message(26);
    /// The monitor frame with one input's evaluation.
    pub const EVALUATION: Message = Message(27);
    /// The monitor frame with one input's identified fault.
    pub const IDENTIFICATION: Message = Message(28);
    /// The monitor frame with one flight sensor's monitoring.
    pub const SENSOR_MONITOR: Message = Message(29);

    /// The heartbeat of `node`.
    pub const fn heartbeat(node: Node) -> Message {
        Message(30 + node.index() as u8)
    }

    /// The message with identifier `id`, if the table has one.
    pub const fn from_id(id: u16) -> Option<Message> {
        let index = match id {
            300..=307 => id - 300,
            310..=317 => id - 310 + 8,
            320..=328 => id - 320 + 16,
            330..=334 => id - 330 + 25,
            2000..=2006 => id - 2000 + 30,
            _ => return None,
        };
        Some(Message(index as u8))
    }

    /// The row at `index` of [`MESSAGES`].
    pub const fn from_index(index: usize) -> Option<Message> {
        if index < MESSAGE_COUNT {
            Some(Message(index as u8))
        } else {
            None
        }
    }

    /// Position in [`MESSAGES`].
    pub const fn index(self) -> usize {
        self.0 as usize
    }

    /// The table row.
    pub fn spec(self) -> &'static MessageSpec {
        // Every `Message` is built from an index below MESSAGE_COUNT.
        MESSAGES.get(self.index()).unwrap_or(&MESSAGES[0])
    }

    /// The identifier.
    pub fn id(self) -> u16 {
        self.spec().id
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_is_consistent() {
        for (index, spec) in MESSAGES.iter().enumerate() {
            let message = Message::from_id(spec.id).unwrap();
            assert_eq!(message.index(), index, "{}", spec.name);
            assert!(spec.id <= 0x7FF);
            let mut end = 0u8;
            for signal in spec.signals {
                assert!(signal.msb >= end, "{}.{} overlaps", spec.name, signal.name);
                end = signal.msb + signal.bits;
                assert!(end <= 64, "{}.{}", spec.name, signal.name);
            }
            let in_range = match spec.class {
                MessageClass::Heartbeat => (2000..=2031).contains(&spec.id),
                _ => (300..=1799).contains(&spec.id),
            };
            assert!(in_range, "{}", spec.name);
        }
        for id in 0..=0x7FFu16 {
            if let Some(message) = Message::from_id(id) {
                assert_eq!(message.id(), id);
            }
        }
        assert_eq!(Message::heartbeat(Node::Adiru).id(), 2005);
        assert_eq!(Message::heartbeat(Node::Cockpit).id(), 2006);
        assert_eq!(Message::cockpit(0).unwrap().id(), COCKPIT_BASE_ID);
        assert_eq!(Message::cockpit(2).unwrap().spec().name, "FCP_MODES");
        assert_eq!(Message::cockpit(3), None);
        assert_eq!(Message::EVALUATION.id(), EVALUATION_ID);
        assert_eq!(Message::IDENTIFICATION.id(), IDENTIFICATION_ID);
        assert_eq!(Message::SENSOR_MONITOR.id(), SENSOR_MONITOR_ID);
        for class in MessageClass::ALL {
            assert!(
                MESSAGES.iter().any(|m| m.class == class),
                "{}",
                class.name()
            );
        }
        assert_eq!(Message::FAULT_STATES.id(), FAULT_STATES_ID);
        assert_eq!(Message::FCC_STATUS.id(), FCC_STATUS_ID);
        assert_eq!(Message::sensor(5).unwrap().spec().name, "ALTITUDE");
    }
}
