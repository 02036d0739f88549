//! The flight control computer's node on the bus: the FCC core behind a
//! [`MeasurementAssembler`], and the encoders of what it sends back.
//!
//! This is what a target firmware runs around `fcc::fcc::FlightControlComputer`, and what the
//! in-process closed loop (`ftc run`) and the Linux runtime (`fcc-hil`) run: frames in, one
//! step at k·T, frames out. It takes its time as the cycle number and reads no clock, so the
//! same frames in the same order give the same outputs to the bit wherever it runs. no_std, no
//! allocation, no panic on any frame (the assembler counts what it rejects).
//!
//! One cycle k:
//! 1. [`FccNode::receive`] each frame the aircraft sent (positions, sensors, cockpit);
//! 2. [`FccNode::step`]: the FCC's cycle on what arrived, and its [`FCC_FRAMES`] frames:
//!    8 commands, 2 status, cycle k's 2 monitor frames and its heartbeat.

use fcc::inputs::PerInput;
use fcc::time::Instant;
use fcc::{FccConfig, FccConfigError, FccOutputs, FlightControlComputer};

use crate::cycle::{
    encode_heartbeat, encode_monitor, encode_orders, encode_status, AcceptError,
    MeasurementAssembler, MeasurementCycle, RejectCounters, StatusReport,
};
use crate::sequence::SequenceCounters;
use crate::wire::{Frame, Message, Node, NodeState, COMMAND_FRAMES, MONITOR_FRAMES, STATUS_FRAMES};

/// Cycles without a fresh frame before its values count as stale (20 ms at 100 Hz), for the
/// assemblers of both ends.
pub const STALE_AFTER_CYCLES: u8 = 2;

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

    /// Step 1 of a cycle: one frame from the aircraft.
    pub fn receive(&mut self, frame: &Frame) -> Result<Message, AcceptError> {
        self.assembler.accept(frame)
    }

    /// Step 2 of a cycle: the FCC runs cycle `k` (at k·T) on what arrived; returns its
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
        // A passivated actuator is ordered into its damping mode instead of a position.
        let damped = PerInput::from_fn(|input| {
            outputs.status.channels[input].is_some_and(|channel| channel.passivated)
        });
        let parts = encode_orders(outputs.commands.as_array(), damped.as_array(), counter)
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

    /// The computer itself, for a look inside what the bus does not carry (tests, tools).
    pub fn computer(&self) -> &FlightControlComputer {
        &self.fcc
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cycle::{encode_cockpit, encode_measurements, CommandAssembler};
    use fcc::control::autopilot::{ModeSelection, PilotInputs};
    use fcc::io::Measurements;

    #[test]
    fn a_cycle_of_measurements_gives_a_cycle_of_commands_with_its_counter() {
        let mut node = FccNode::new(&FccConfig::standard(100)).unwrap();
        let frames = encode_measurements(&Measurements::MISSING, 7)
            .into_iter()
            .chain(encode_cockpit(
                &PilotInputs::default(),
                &ModeSelection::default(),
                7,
            ));
        for frame in frames {
            assert!(node.receive(&frame).is_ok());
        }
        let (_, sent) = node.step(7);
        let mut commands = CommandAssembler::new(STALE_AFTER_CYCLES);
        for frame in &sent {
            let _ = commands.accept(frame);
        }
        assert!(commands.finish_cycle().missing.is_empty());
        assert!(node.last_measurements().is_some());
        assert_eq!(node.rejected(), RejectCounters::default());
    }
}
