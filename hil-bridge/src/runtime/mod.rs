//! The runtime of a hardware-in-the-loop session on Linux (feature `runtime`): what both ends
//! of the bus run around their node when they are two processes (`fcc-hil`, the FCC, and
//! `ftc hil`, the aircraft) that meet only through frames over SocketCAN or UDP.
//!
//! - [`clock`]: `CLOCK_MONOTONIC` in integer nanoseconds, absolute-deadline sleeping, the
//!   release schedule, locking memory for real time.
//! - [`link`]: a [`link::BusPort`] (a transport that can say when frames may be waiting) and
//!   the receive thread that fills a fixed-capacity [`crate::transport::RxQueue`] under
//!   `critical-section`, as a CAN receive interrupt fills a target's queue.
//! - [`timing`]: the deadline monitor, latency, bus load and frame counters, on timestamps
//!   given as arguments.
//! - [`report`]: the timing report each side writes and prints, and the budget it is held to.
//! - [`session`]: the one session loop, parameterised by the side
//!   ([`session::SessionSide`]): pacing (lockstep or real time), the wait for the partner's
//!   frames, the deadline checks and the report.
//! - [`recorded`]: a session side with a candump frame log of everything it sends and takes.
//! - [`gate`]: with a session key on a bus whose frames carry no MAC (CAN), each cycle closed by
//!   an authenticator frame, and the partner's frames held until it verifies them.
//! - [`interrupt`]: SIGINT and SIGTERM as a flag a run polls once a cycle, so that it stops
//!   at a cycle's end and closes what it recorded whole.
//!
//! Dependencies run one way: [`Mode`] here, below [`clock`] and [`timing`], below [`link`] and
//! [`report`], below [`session`], below [`recorded`]; [`interrupt`] stands apart (a session's
//! side polls it).

use serde::{Deserialize, Serialize};

pub mod clock;
pub mod gate;
pub mod interrupt;
pub mod link;
pub mod recorded;
pub mod report;
pub mod session;
pub mod timing;

/// How the two processes keep time.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Mode {
    /// Simulated time advances when every participant has reported the cycle: a session is
    /// bit-identical to the in-process run.
    Lockstep,
    /// Paced by the wall clock at absolute releases; each cycle runs on what has arrived.
    Realtime,
}
