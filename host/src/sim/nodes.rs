//! The FCC's end of the actuator bus, [`FccNode`]: the measurement assembler, the FCC's step
//! and the encoding of its command, status, monitor and heartbeat frames. It meets the
//! aircraft's end ([`crate::aircraft::AircraftNode`]) only through bus frames, so the same two
//! nodes close the loop in one process over the in-memory bus (`ftc run`) and in two processes
//! over SocketCAN or UDP (`ftc hil` and `fcc-hil`), with the same results in lockstep.
//!
//! One FCC cycle k, at t_k = k·Ts:
//! 1. [`AircraftNode::transmit`]: the sensors and actuator positions at t_k, the cockpit's
//!    controls and modes, and the aircraft nodes' heartbeats, as frames;
//! 2. [`FccNode::receive`] each frame, then [`FccNode::step`]: the FCC's cycle on what arrived
//!    (its pilot inputs and modes too come from the bus), and its command, status, monitor and
//!    heartbeat frames;
//! 3. [`AircraftNode::receive`] each of them, then [`AircraftNode::advance`]: the actuator
//!    nodes apply the commands, the plant integrates over [t_k, t_{k+1}], and the cockpit's
//!    displays hold the FCC's monitoring as the bus brought it.
//!
//! [`AircraftNode::transmit`]: crate::aircraft::AircraftNode::transmit
//! [`AircraftNode::receive`]: crate::aircraft::AircraftNode::receive
//! [`AircraftNode::advance`]: crate::aircraft::AircraftNode::advance

use fcc::time::Instant;
use fcc::{FccConfig, FccConfigError, FccOutputs, FlightControlComputer};
use hil_bridge::wire::{Node, NodeState, COMMAND_FRAMES, MONITOR_FRAMES, STATUS_FRAMES};
use hil_bridge::{
    encode_commands, encode_heartbeat, encode_monitor, encode_status, AcceptError, Frame,
    MeasurementAssembler, MeasurementCycle, Message, RejectCounters, SequenceCounters,
    StatusReport,
};

use crate::aircraft::STALE_AFTER_CYCLES;

/// Frames the FCC sends a cycle: commands, status, monitor, its heartbeat.
pub const FCC_FRAMES: usize = COMMAND_FRAMES + STATUS_FRAMES + MONITOR_FRAMES + 1;

/// The FCC's side of the bus.
#[derive(Debug)]
pub struct FccNode {
    fcc: FlightControlComputer,
    assembler: MeasurementAssembler,
    period_us: u64,
    last_measurements: Option<MeasurementCycle>,
}

impl FccNode {
    /// The FCC configured by `config`.
    pub fn new(config: &FccConfig) -> Result<Self, FccConfigError> {
        let fcc = FlightControlComputer::new(config)?;
        Ok(Self {
            fcc,
            assembler: MeasurementAssembler::new(STALE_AFTER_CYCLES),
            period_us: 1_000_000 / u64::from(config.rate_hz.max(1)),
            last_measurements: None,
        })
    }

    /// Step 2 of a cycle: one frame from the aircraft.
    pub fn receive(&mut self, frame: &Frame) -> Result<Message, AcceptError> {
        self.assembler.accept(frame)
    }

    /// Step 2 of a cycle, last: the FCC runs cycle `k` (at k·T) on what arrived; returns its
    /// outputs and the frames to send: commands, status, cycle k's monitor frames, heartbeat.
    pub fn step(&mut self, k: u64) -> (&FccOutputs, [Frame; FCC_FRAMES]) {
        let measured = self.last_measurements.insert(self.assembler.finish_cycle());
        let now = Instant::of_step(k, self.period_us);
        let outputs = self.fcc.step(now, &measured.inputs());
        let counter = k as u8;
        let health = if outputs.status.degraded {
            NodeState::Degraded
        } else {
            NodeState::Operational
        };
        let mut frames = [Frame::PLACEHOLDER; FCC_FRAMES];
        let parts = encode_commands(outputs.commands.as_array(), counter)
            .into_iter()
            .chain(encode_status(
                &StatusReport::of(&outputs.status, k as u32),
                counter,
            ))
            .chain(encode_monitor(&outputs.status, k, counter))
            .chain([encode_heartbeat(Node::Fcc, health, counter)]);
        for (slot, frame) in frames.iter_mut().zip(parts) {
            *slot = frame;
        }
        (outputs, frames)
    }

    /// What the last step ran on, as assembled from the bus.
    pub fn last_measurements(&self) -> Option<&MeasurementCycle> {
        self.last_measurements.as_ref()
    }

    /// The last outputs.
    pub fn outputs(&self) -> &FccOutputs {
        self.fcc.outputs()
    }

    /// The sequence counters of a position, sensor or cockpit message; `None` for another.
    pub fn counters(&self, message: Message) -> Option<SequenceCounters> {
        self.assembler.counters(message)
    }

    /// Frames rejected so far.
    pub fn rejected(&self) -> RejectCounters {
        self.assembler.rejected()
    }
}
