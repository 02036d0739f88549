//! The actuator bus between the FCC core and the simulated aircraft.
//!
//! The FCC core and the plant meet only through this crate's frames, whether both run in one
//! process (an in-memory bus) or in two processes over SocketCAN or UDP.
//!
//! - [`wire`]: the frame format (CANaerospace 1.7 with one documented deviation), the message
//!   table, scaling and bus load. no_std, no I/O, no panics.
//! - [`sequence`]: the rolling-counter checks (lost, repeated, out-of-order, stale).
//! - [`cycle`]: a whole cycle's encoders and the assemblers that collect a cycle's frames.
//! - [`transport`]: the receive queue, the in-memory bus, bounded-time sending over any
//!   `embedded_can::nb::Can`, and (std) UDP and SocketCAN.
//! - [`node`]: the FCC's node on the bus (the core behind its assembler and encoders), as a
//!   target firmware, `ftc run` and `fcc-hil` run it.
//! - [`inject`]: a fault injector around any transport, for tests.
//! - [`runtime`] (feature `runtime`, std, Linux): the HIL session runtime both processes run:
//!   clock, receive thread, timing checks, the one session loop.
//! - [`candump`] (std): can-utils' `candump -l` log format.
//! - [`dbc`] (std): the DBC file generated from the message table.
#![no_std]
#![forbid(unsafe_code)]
#![deny(missing_docs)]

#[cfg(any(feature = "std", test))]
extern crate std;

#[cfg(feature = "std")]
pub mod candump;
pub mod cycle;
#[cfg(feature = "std")]
pub mod dbc;
pub mod inject;
pub mod node;
#[cfg(feature = "runtime")]
pub mod runtime;
pub mod sequence;
pub mod transport;
pub mod wire;

pub use cycle::{
    encode_cockpit, encode_commands, encode_heartbeat, encode_measurements, encode_monitor,
    encode_orders, encode_positions, encode_sensors, encode_status, monitored_input, AcceptError,
    ChannelMonitor, CommandAssembler, CommandCycle, MeasurementAssembler, MeasurementCycle,
    MessageMask, MonitorAssembler, MonitorCycle, MonitorTable, RejectCounters, StatusReport,
};
pub use node::{FccNode, FCC_FRAMES, STALE_AFTER_CYCLES};
pub use sequence::{Continuity, SequenceCounters, SequenceError, SequenceTracker};
pub use wire::{bus_load, BusLoad, Frame, Message, Repr};
