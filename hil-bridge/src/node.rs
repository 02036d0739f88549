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
//! 1. [`FccNode::receive`] each frame the aircraft sent (positions, sensors, cockpit) for
//!    cycle k: a frame whose message code is not k's is refused ([`CycleWindow`]), so a
//!    replayed, delayed or early frame never reaches the FDD as this cycle's data;
//! 2. [`FccNode::step`]: the FCC's cycle on what arrived, and its [`FCC_FRAMES`] frames:
//!    8 commands, 2 status, cycle k's 2 monitor frames and its heartbeat.
//!
//! A burst of refused frames ([`LINK_FAULT_REFUSED`] or more in one cycle: replayed,
//! reordered, malformed, flooded) is a link fault, one for the whole bus: the node's heartbeat
//! says `Degraded` until the [`LINK_FAULT_HOLD_CYCLES`]th cycle in a row without one, and the
//! cycles are counted ([`FccNode::link_fault_cycles`]). The refused frames themselves change
//! nothing the core reads: the FDD runs on exactly the frames of the cycle that did arrive,
//! so bus traffic alone never isolates an actuator. (An actuator whose own frames the bus
//! stops bringing is the FDD's to judge by its signal timeout; all of them at once are one
//! common cause, which the FDD blames on no actuator.)

use fcc::inputs::PerInput;
use fcc::time::Instant;
use fcc::{FccConfig, FccConfigError, FccOutputs, FlightControlComputer};

use crate::cycle::{
    encode_heartbeat, encode_monitor, encode_orders, encode_status, AcceptError, CycleWindow,
    MeasurementAssembler, MeasurementCycle, RejectCounters, StatusReport,
};
use crate::sequence::SequenceCounters;
use crate::wire::{Frame, Message, Node, NodeState, COMMAND_FRAMES, MONITOR_FRAMES, STATUS_FRAMES};

/// Cycles without a fresh frame before its values count as stale (20 ms at 100 Hz), for the
/// assemblers of both ends.
pub const STALE_AFTER_CYCLES: u8 = 2;

/// Frames the FCC sends a cycle: commands, status, monitor, its heartbeat.
pub const FCC_FRAMES: usize = COMMAND_FRAMES + STATUS_FRAMES + MONITOR_FRAMES + 1;

/// Refused frames in one cycle that make a link fault: half a cycle of the aircraft's 17. A
/// clean session refuses none in lockstep and at most a late straggler or two in real time.
pub const LINK_FAULT_REFUSED: u32 = 8;

/// Cycles without a burst before a link fault clears (0.1 s at 100 Hz).
pub const LINK_FAULT_HOLD_CYCLES: u32 = 10;

/// The bus seen as one link: a burst of refused frames is a fault of it, held a while.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
struct LinkMonitor {
    refused_before: u32,
    quiet_cycles: Option<u32>,
    fault_cycles: u64,
    faults: u32,
}

impl LinkMonitor {
    /// Closes a cycle whose assembler has refused `refused` frames so far; true while the
    /// link is in a fault.
    fn end_cycle(&mut self, refused: u32) -> bool {
        let burst = refused.saturating_sub(self.refused_before) >= LINK_FAULT_REFUSED;
        self.refused_before = refused;
        self.quiet_cycles = match (burst, self.quiet_cycles) {
            (true, None) => {
                self.faults = self.faults.saturating_add(1);
                Some(0)
            }
            (true, Some(_)) => Some(0),
            (false, Some(quiet)) if quiet + 1 >= LINK_FAULT_HOLD_CYCLES => None,
            (false, Some(quiet)) => Some(quiet + 1),
            (false, None) => None,
        };
        let faulted = self.quiet_cycles.is_some();
        if faulted {
            self.fault_cycles = self.fault_cycles.saturating_add(1);
        }
        faulted
    }
}

/// The FCC's side of the bus.
#[derive(Debug)]
pub struct FccNode {
    fcc: FlightControlComputer,
    assembler: MeasurementAssembler,
    period_us: u64,
    last_measurements: Option<MeasurementCycle>,
    link: LinkMonitor,
    // Frames refused before the assembler saw them (a keyed session's cycle authentication).
    refused_unseen: u32,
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
            link: LinkMonitor::default(),
            refused_unseen: 0,
        })
    }

    /// A frame that claimed the next cycle's code before this node's commands of the current
    /// one went out, so before the aircraft could have sent it: refused unseen and counted.
    pub fn refuse_early(&mut self, frame: &Frame) {
        self.assembler.refuse_early(frame);
    }

    /// Frames of the aircraft's refused before they reached this node (by a keyed session's
    /// cycle authentication): they count towards a link fault as the assembler's refusals do.
    pub fn refused_unseen(&mut self, frames: u32) {
        self.refused_unseen = self.refused_unseen.saturating_add(frames);
    }

    /// Step 1 of cycle `k`: one frame from the aircraft, taken only if it is of cycle `k`.
    pub fn receive(&mut self, frame: &Frame, k: u64) -> Result<Message, AcceptError> {
        self.assembler.accept_in(frame, CycleWindow::of(k, 0))
    }

    /// Step 2 of a cycle: the FCC runs cycle `k` (at k·T) on what arrived; returns its
    /// outputs and the frames to send: commands, status, cycle k's monitor frames, heartbeat.
    pub fn step(&mut self, k: u64) -> (&FccOutputs, [Frame; FCC_FRAMES]) {
        let measured = self.last_measurements.insert(self.assembler.finish_cycle());
        let now = Instant::of_step(k, self.period_us);
        let outputs = self.fcc.step(now, &measured.inputs());
        let counter = k as u8;
        let refused = self
            .assembler
            .rejected()
            .refused()
            .saturating_add(self.refused_unseen);
        let link_fault = self.link.end_cycle(refused);
        let health = if outputs.status.degraded || link_fault {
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

    /// True while the link is in a fault (the last step's heartbeat said `Degraded`).
    pub const fn link_fault(&self) -> bool {
        self.link.quiet_cycles.is_some()
    }

    /// Cycles run in a link fault so far.
    pub const fn link_fault_cycles(&self) -> u64 {
        self.link.fault_cycles
    }

    /// Link faults so far (bursts after a quiet spell).
    pub const fn link_faults(&self) -> u32 {
        self.link.faults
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
            assert!(node.receive(&frame, 7).is_ok());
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

    fn cycle_frames(k: u8) -> impl Iterator<Item = Frame> {
        encode_measurements(&Measurements::MISSING, k)
            .into_iter()
            .chain(encode_cockpit(
                &PilotInputs::default(),
                &ModeSelection::default(),
                k,
            ))
    }

    #[test]
    fn frames_of_another_cycle_are_refused_and_a_burst_is_one_link_fault() {
        let mut node = FccNode::new(&FccConfig::standard(100)).unwrap();
        // Cycle 0 clean; cycle 1 also gets cycle 2's frames: what a recording replayed 255
        // cycles late carries. They are refused and cycle 2's genuine frames still count.
        for frame in cycle_frames(0) {
            node.receive(&frame, 0).unwrap();
        }
        let _ = node.step(0);
        for frame in cycle_frames(2).chain(cycle_frames(1)) {
            let _ = node.receive(&frame, 1);
        }
        let _ = node.step(1);
        assert_eq!(node.rejected().wrong_cycle, 17);
        assert!(node.last_measurements().unwrap().missing.is_empty());
        assert!(node.link_fault());
        for frame in cycle_frames(2) {
            node.receive(&frame, 2).unwrap();
        }
        let _ = node.step(2);
        assert!(node.last_measurements().unwrap().missing.is_empty());
        // Cleared on the tenth cycle in a row without a burst (cycle 11): one fault, ten cycles.
        for k in 3..20u64 {
            for frame in cycle_frames(k as u8) {
                node.receive(&frame, k).unwrap();
            }
            let _ = node.step(k);
            assert_eq!(node.link_fault(), k < 11, "cycle {k}");
        }
        assert_eq!(node.link_faults(), 1);
        assert_eq!(node.link_fault_cycles(), 10);
        assert_eq!(node.rejected().refused(), 17);
    }
}
