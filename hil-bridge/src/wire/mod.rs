//! The wire format of the bus, defined once for both ends: frames, the CANaerospace data
//! field, scaling, the nodes, the message table, the codes its frames carry, each message's
//! meaning ([`Repr`]) and the table's bus load; the UDP datagram ([`udp`]) and, with a session
//! key, its authenticated form ([`sealed`], feature `std`).
//!
//! Nothing here does I/O or reads a clock, and nothing panics on any input: every parser takes
//! arbitrary bytes and answers with a value or a small error enum.

pub mod canas;
mod codes;
mod frame;
pub mod load;
mod node;
mod repr;
pub mod scaling;
#[cfg(feature = "std")]
pub mod sealed;
mod table;
pub mod udp;

pub use canas::{DataType, Packet, PacketError};
pub use codes::{stage_code, stage_of, ChannelIndication};
pub use frame::{Frame, FrameError, MAX_DLC, MAX_STANDARD_ID};
pub use load::{bus_load, worst_case_frame_bits, BusLoad, ClassLoad};
pub use node::{Node, NodeState};
pub use repr::{Body, Evaluation, Identification, ParseError, Repr, SensorReport};
pub use table::{
    Message, MessageClass, MessageSpec, Signal, SignalKind, CLASS_COUNT, COCKPIT_BASE_ID,
    COCKPIT_FRAMES, COMMAND_BASE_ID, COMMAND_FRAMES, EVALUATION_ID, FAULT_STATES_ID, FCC_STATUS_ID,
    FEEDBACK_BASE_ID, FEEDBACK_FRAMES, HEARTBEAT_BASE_ID, HEARTBEAT_FRAMES, IDENTIFICATION_ID,
    MESSAGES, MESSAGE_COUNT, MONITOR_FRAMES, SENSOR_BASE_ID, SENSOR_FRAMES, SENSOR_MONITOR_ID,
    STATUS_FRAMES, VALUES_PER_FRAME,
};
