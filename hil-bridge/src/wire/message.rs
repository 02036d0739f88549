//! The message table of the bus, and each message's [`Repr`]: the one definition both ends
//! (and the DBC file) use.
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
//! monitor frames of cycle k carry input k mod 24 ([`Body::Evaluation`],
//! [`Body::Identification`]), the whole table every 24 cycles. Each identifier is still sent
//! once a cycle, so the rolling counter and the bus load work as for every other message.

use core::fmt;

use fcc::control::reconfiguration::Stage;
use fcc::health::{FaultType, HealthState as MonitoringState};
use fcc::inputs::{Input, INPUT_COUNT};

use super::canas::{DataType, Packet};
use super::frame::{Frame, MAX_DLC};
use super::scaling::{self, Scaling};

/// A node of the bus, with its CANaerospace node ID.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum Node {
    /// The flight control computer.
    Fcc = 1,
    /// Actuator control electronics 1 (inputs 0–5).
    Ace1 = 2,
    /// Actuator control electronics 2 (inputs 6–11).
    Ace2 = 3,
    /// Actuator control electronics 3 (inputs 12–17).
    Ace3 = 4,
    /// Actuator control electronics 4 (inputs 18–23).
    Ace4 = 5,
    /// Air data and inertial reference unit (every sensor frame).
    Adiru = 6,
    /// The cockpit's controls and displays: sidestick, pedals, levers and the flight control
    /// panel send the cockpit frames; the fault monitoring display reads the monitor frames.
    Cockpit = 7,
}

impl Node {
    /// Every node, in node-ID order.
    pub const ALL: [Node; 7] = [
        Node::Fcc,
        Node::Ace1,
        Node::Ace2,
        Node::Ace3,
        Node::Ace4,
        Node::Adiru,
        Node::Cockpit,
    ];

    /// The CANaerospace node ID.
    pub const fn id(self) -> u8 {
        self as u8
    }

    /// The node's name as the DBC file writes it.
    pub const fn name(self) -> &'static str {
        match self {
            Node::Fcc => "FCC",
            Node::Ace1 => "ACE1",
            Node::Ace2 => "ACE2",
            Node::Ace3 => "ACE3",
            Node::Ace4 => "ACE4",
            Node::Adiru => "ADIRU",
            Node::Cockpit => "COCKPIT",
        }
    }

    /// The actuator node that drives command frame `group` (0..8).
    pub const fn ace_of_group(group: usize) -> Node {
        match group / 2 {
            0 => Node::Ace1,
            1 => Node::Ace2,
            2 => Node::Ace3,
            _ => Node::Ace4,
        }
    }

    const fn index(self) -> usize {
        (self as usize).saturating_sub(1)
    }
}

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
/// Status frames a cycle.
pub const STATUS_FRAMES: usize = 2;
/// Monitor frames a cycle (one input's evaluation and identification).
pub const MONITOR_FRAMES: usize = 2;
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

const CMD: MessageClass = MessageClass::Command;
const FBK: MessageClass = MessageClass::Feedback;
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
    packed(300, "ACT_CMD_0", CMD, Node::Fcc, &ACTUATOR_SIGNALS[0]),
    packed(301, "ACT_CMD_1", CMD, Node::Fcc, &ACTUATOR_SIGNALS[1]),
    packed(302, "ACT_CMD_2", CMD, Node::Fcc, &ACTUATOR_SIGNALS[2]),
    packed(303, "ACT_CMD_3", CMD, Node::Fcc, &ACTUATOR_SIGNALS[3]),
    packed(304, "ACT_CMD_4", CMD, Node::Fcc, &ACTUATOR_SIGNALS[4]),
    packed(305, "ACT_CMD_5", CMD, Node::Fcc, &ACTUATOR_SIGNALS[5]),
    packed(306, "ACT_CMD_6", CMD, Node::Fcc, &ACTUATOR_SIGNALS[6]),
    packed(307, "ACT_CMD_7", CMD, Node::Fcc, &ACTUATOR_SIGNALS[7]),
    packed(
        310,
        "ACT_POS_0",
        FBK,
        Node::ace_of_group(0),
        &ACTUATOR_SIGNALS[0],
    ),
    packed(
        311,
        "ACT_POS_1",
        FBK,
        Node::ace_of_group(1),
        &ACTUATOR_SIGNALS[1],
    ),
    packed(
        312,
        "ACT_POS_2",
        FBK,
        Node::ace_of_group(2),
        &ACTUATOR_SIGNALS[2],
    ),
    packed(
        313,
        "ACT_POS_3",
        FBK,
        Node::ace_of_group(3),
        &ACTUATOR_SIGNALS[3],
    ),
    packed(
        314,
        "ACT_POS_4",
        FBK,
        Node::ace_of_group(4),
        &ACTUATOR_SIGNALS[4],
    ),
    packed(
        315,
        "ACT_POS_5",
        FBK,
        Node::ace_of_group(5),
        &ACTUATOR_SIGNALS[5],
    ),
    packed(
        316,
        "ACT_POS_6",
        FBK,
        Node::ace_of_group(6),
        &ACTUATOR_SIGNALS[6],
    ),
    packed(
        317,
        "ACT_POS_7",
        FBK,
        Node::ace_of_group(7),
        &ACTUATOR_SIGNALS[7],
    ),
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

    /// The heartbeat of `node`.
    pub const fn heartbeat(node: Node) -> Message {
        Message(29 + node.index() as u8)
    }

    /// The message with identifier `id`, if the table has one.
    pub const fn from_id(id: u16) -> Option<Message> {
        let index = match id {
            300..=307 => id - 300,
            310..=317 => id - 310 + 8,
            320..=328 => id - 320 + 16,
            330..=333 => id - 330 + 25,
            2000..=2006 => id - 2000 + 29,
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

/// State of one input's channel in the FCC's fault monitoring (two bits on the bus).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
#[repr(u8)]
pub enum ChannelState {
    /// No fault indicated.
    #[default]
    Healthy = 0,
    /// A fault is detected but not yet confirmed.
    Suspected = 1,
    /// The fault is confirmed and the input is out of the control distribution.
    Failed = 2,
    /// The channel is not monitored (its feedback is missing or stale).
    Unmonitored = 3,
}

impl ChannelState {
    const fn from_bits(bits: u64) -> ChannelState {
        match bits & 0b11 {
            0 => ChannelState::Healthy,
            1 => ChannelState::Suspected,
            2 => ChannelState::Failed,
            _ => ChannelState::Unmonitored,
        }
    }
}

/// A node's own state, as its heartbeat reports it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[repr(u8)]
pub enum NodeState {
    /// Starting up; its data is not yet valid.
    Initialising = 0,
    /// Running normally.
    Operational = 1,
    /// Running with a fault of its own.
    Degraded = 2,
    /// Failed; its data must not be used.
    Failed = 3,
}

impl NodeState {
    const fn from_code(code: u8) -> Option<NodeState> {
        match code {
            0 => Some(NodeState::Initialising),
            1 => Some(NodeState::Operational),
            2 => Some(NodeState::Degraded),
            3 => Some(NodeState::Failed),
            _ => None,
        }
    }
}

const UNMONITORED_CODE: u8 = 7;

const fn monitoring_code(state: Option<MonitoringState>) -> u8 {
    match state {
        Some(MonitoringState::Healthy) => 0,
        Some(MonitoringState::Detected) => 1,
        Some(MonitoringState::Isolated) => 2,
        Some(MonitoringState::Identified) => 3,
        Some(MonitoringState::Cleared) => 4,
        None => UNMONITORED_CODE,
    }
}

const fn monitoring_of(code: u8) -> Option<Option<MonitoringState>> {
    Some(match code {
        0 => Some(MonitoringState::Healthy),
        1 => Some(MonitoringState::Detected),
        2 => Some(MonitoringState::Isolated),
        3 => Some(MonitoringState::Identified),
        4 => Some(MonitoringState::Cleared),
        UNMONITORED_CODE => None,
        _ => return None,
    })
}

/// The code of a reconfiguration stage on the bus (`FCC_STATUS` and `FDD_EVALUATION`): 0
/// nominal, 1 readmitting, 2 awaiting t_norm, 3 compensated, 4 excluded.
pub const fn stage_code(stage: Stage) -> u8 {
    match stage {
        Stage::Nominal => 0,
        Stage::Readmitting => 1,
        Stage::AwaitingNormal => 2,
        Stage::Compensated => 3,
        Stage::Excluded => 4,
    }
}

/// The stage with bus code `code`, if it is one.
pub const fn stage_of(code: u8) -> Option<Stage> {
    match code {
        0 => Some(Stage::Nominal),
        1 => Some(Stage::Readmitting),
        2 => Some(Stage::AwaitingNormal),
        3 => Some(Stage::Compensated),
        4 => Some(Stage::Excluded),
        _ => None,
    }
}

const fn fault_type_code(fault: Option<FaultType>) -> u8 {
    match fault {
        None => 0,
        Some(FaultType::Stuck) => 1,
        Some(FaultType::Runaway) => 2,
        Some(FaultType::LossOfEfficiency) => 3,
        Some(FaultType::Oscillatory) => 4,
    }
}

const fn fault_type_of(code: u8) -> Option<Option<FaultType>> {
    Some(match code {
        0 => None,
        1 => Some(FaultType::Stuck),
        2 => Some(FaultType::Runaway),
        3 => Some(FaultType::LossOfEfficiency),
        4 => Some(FaultType::Oscillatory),
        _ => return None,
    })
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
    ChannelStates([ChannelState; INPUT_COUNT]),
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
        let byte = |index: u32| (word >> (56 - 8 * index)) as u8;
        // The big-endian i16 at bytes 2, 4 and 6.
        let short = |index: u32| (word >> (32 - 16 * index)) as u16 as i16;
        let data_type = byte(1);
        if data_type != spec.data_type.code() {
            return Err(ParseError::DataType {
                id,
                found: data_type,
            });
        }
        // Two frames in three are SHORT3: their `Repr` is written on its own path, not
        // through the match below, whose merged result costs a whole `Body` of moves.
        if let DataType::Short3 = spec.data_type {
            return Ok(Repr {
                message,
                counter: byte(0),
                body: Body::Short3([short(0), short(1), short(2)]),
            });
        }
        let packed = spec.data_type.is_packed();
        if !packed && byte(0) != spec.producer.id() {
            return Err(ParseError::Node { id, found: byte(0) });
        }
        // Bytes 4..8 (standard layout), bytes 2..8 (packed layout).
        let payload_u32 = word as u32;
        let packed_u48 = word & 0xFFFF_FFFF_FFFF;
        let body = match spec.data_type {
            DataType::Short3 => Body::Short3([short(0), short(1), short(2)]),
            DataType::Float => Body::Float(f32::from_bits(payload_u32)),
            DataType::ChannelStates => {
                let mut states = [ChannelState::Healthy; INPUT_COUNT];
                for (index, state) in states.iter_mut().enumerate() {
                    // Input 0 sits in the two most significant bits of the 48.
                    let shift = 46usize.saturating_sub(index.saturating_mul(2));
                    *state = ChannelState::from_bits(packed_u48 >> shift);
                }
                Body::ChannelStates(states)
            }
            DataType::FccStatus => Body::FccStatus {
                reconfiguration_stage: byte(2),
                cycle: payload_u32,
            },
            DataType::Uchar4 => {
                Body::Heartbeat(NodeState::from_code(byte(4)).ok_or(ParseError::Value { id })?)
            }
            DataType::Evaluation => {
                let (input, flags) = (byte(2), byte(3));
                let bad = ParseError::Value { id };
                Body::Evaluation(Evaluation {
                    input: Input::from_index(usize::from(input)).ok_or(bad)?,
                    state: monitoring_of(flags >> 5).ok_or(bad)?,
                    stage: stage_of((flags >> 2) & 0b111).ok_or(bad)?,
                    saturated: flags & 0b10 != 0,
                    decision: flags & 0b1 != 0,
                    theta_log10: short(1),
                    threshold_log10: short(2),
                })
            }
            DataType::Identification => {
                let (input, flags) = (byte(2), byte(3));
                let bad = ParseError::Value { id };
                // Bits 3..0 of the flags byte are reserved: sent as zero, not read.
                Body::Identification(Identification {
                    input: Input::from_index(usize::from(input)).ok_or(bad)?,
                    fault_type: fault_type_of(flags >> 5).ok_or(bad)?,
                    confident: flags & 0b1_0000 != 0,
                    value: short(1),
                    frequency: short(2),
                })
            }
        };
        Ok(Repr {
            message,
            // The message code: byte 0 of the packed layout, byte 3 of the standard one.
            counter: if packed { byte(0) } else { byte(3) },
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
            match self.body {
                Body::Short3(values) => return Repr::emit_short3(spec.id, self.counter, values),
                Body::Float(value) => {
                    packet.set_standard_header(node, DataType::Float, 0, self.counter);
                    packet.set_payload_u32(value.to_bits());
                }
                Body::ChannelStates(states) => {
                    let mut word = 0u64;
                    for state in states {
                        word = (word << 2) | u64::from(state as u8);
                    }
                    packet.set_packed_header(DataType::ChannelStates, self.counter);
                    packet.set_packed_u48(word);
                }
                Body::FccStatus {
                    reconfiguration_stage,
                    cycle,
                } => {
                    packet.set_standard_header(
                        node,
                        DataType::FccStatus,
                        reconfiguration_stage,
                        self.counter,
                    );
                    packet.set_payload_u32(cycle);
                }
                Body::Heartbeat(state) => {
                    packet.set_standard_header(node, DataType::Uchar4, 0, self.counter);
                    packet.set_payload_u32(u32::from_be_bytes([state as u8, 0, 0, 0]));
                }
                Body::Evaluation(e) => {
                    let flags = (monitoring_code(e.state) << 5)
                        | (stage_code(e.stage) << 2)
                        | (u8::from(e.saturated) << 1)
                        | u8::from(e.decision);
                    let [t0, t1] = e.theta_log10.to_be_bytes();
                    let [j0, j1] = e.threshold_log10.to_be_bytes();
                    packet.set_packed_header(DataType::Evaluation, self.counter);
                    packet.set_packed_u48(u64::from_be_bytes([
                        0,
                        0,
                        e.input.index() as u8,
                        flags,
                        t0,
                        t1,
                        j0,
                        j1,
                    ]));
                }
                Body::Identification(i) => {
                    let flags = (fault_type_code(i.fault_type) << 5) | (u8::from(i.confident) << 4);
                    let [v0, v1] = i.value.to_be_bytes();
                    let [f0, f1] = i.frequency.to_be_bytes();
                    packet.set_packed_header(DataType::Identification, self.counter);
                    packet.set_packed_u48(u64::from_be_bytes([
                        0,
                        0,
                        i.input.index() as u8,
                        flags,
                        v0,
                        v1,
                        f0,
                        f1,
                    ]));
                }
            }
        }
        Frame::full(spec.id, data)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frame(id: u16, data: [u8; 8]) -> Frame {
        Frame::new(id, &data).unwrap()
    }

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

    // ACT_CMD_0 (id 300 = 0x12C), counter 7: aileron_outer_left = -0.25 rad (raw -8333 =
    // 0xDF73), aileron_outer_right = 0 (raw 0), aileron_inner_left = missing (0x8000).
    static COMMAND: [u8; 8] = [0x07, 0x64, 0xDF, 0x73, 0x00, 0x00, 0x80, 0x00];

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
        let mut states = [ChannelState::Healthy; INPUT_COUNT];
        states[0] = ChannelState::Failed;
        states[1] = ChannelState::Suspected;
        states[23] = ChannelState::Unmonitored;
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
        let mut bad = IDENTIFICATION_FRAME;
        bad[3] = 0xE0; // fault type 7
        assert_eq!(
            Repr::parse(&frame(333, bad)),
            Err(ParseError::Value { id: 333 })
        );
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
}
