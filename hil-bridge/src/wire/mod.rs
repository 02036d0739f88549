//! The wire format of the bus, defined once for both ends: frames, the CANaerospace data
//! field, scaling, the message table and its bus load.
//!
//! Nothing here does I/O or reads a clock, and nothing panics on any input: every parser takes
//! arbitrary bytes and answers with a value or a small error enum.

pub mod canas;
mod frame;
pub mod load;
mod message;
pub mod scaling;
pub mod udp;

pub use canas::{DataType, Packet, PacketError};
pub use frame::{Frame, FrameError, MAX_DLC, MAX_STANDARD_ID};
pub use load::{bus_load, worst_case_frame_bits, BusLoad, ClassLoad};
pub use message::{
    Body, ChannelState, Message, MessageClass, MessageSpec, Node, NodeState, ParseError, Repr,
    Signal, SignalKind, COMMAND_BASE_ID, COMMAND_FRAMES, FAULT_STATES_ID, FCC_STATUS_ID,
    FEEDBACK_BASE_ID, FEEDBACK_FRAMES, HEARTBEAT_BASE_ID, HEARTBEAT_FRAMES, MESSAGES,
    MESSAGE_COUNT, SENSOR_BASE_ID, SENSOR_FRAMES, STATUS_FRAMES, VALUES_PER_FRAME,
};
