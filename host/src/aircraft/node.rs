//! The aircraft's end of the actuator bus: the plant with its sensor node (ADIRU), actuator
//! nodes (ACE1–4) and cockpit, exchanging nothing but `hil-bridge` frames with the FCC. The
//! same node closes the loop in one process over the in-memory bus (`ftc run`) and across
//! processes over SocketCAN or UDP (`ftc hil`), with the same results in lockstep.
//!
//! One FCC cycle k, at t_k = k·Ts, on this side:
//! 1. [`AircraftNode::transmit`]: the sensors and actuator positions at t_k, the cockpit's
//!    controls and modes, and the aircraft nodes' heartbeats, as frames;
//! 2. (the FCC's node, `hil_bridge::FccNode`, receives them, steps, and sends its command,
//!    status, monitor and heartbeat frames);
//! 3. [`AircraftNode::receive`] each of them, then [`AircraftNode::advance`]: the actuator
//!    nodes apply the commands, the plant integrates over [t_k, t_{k+1}], and the cockpit's
//!    displays hold the FCC's monitoring as the bus brought it ([`AircraftNode::monitor`]).

use fcc::control::autopilot::{ModeSelection, PilotInputs};
use fcc::inputs::INPUT_COUNT;
use hil_bridge::cycle::{CycleWindow, FCC_INPUT_FRAMES, MEASUREMENT_FRAMES};
use hil_bridge::wire::{Node, NodeState, COCKPIT_FRAMES};
use hil_bridge::{
    encode_cockpit, encode_heartbeat, encode_measurements, AcceptError, CommandAssembler,
    CommandCycle, Frame, Message, MonitorAssembler, MonitorTable, RejectCounters, SequenceCounters,
    STALE_AFTER_CYCLES,
};

use crate::plant::{Plant, SensorOutputs};

/// Frames the aircraft side sends a cycle: positions, sensors, cockpit, and the heartbeats of
/// every node but the FCC.
pub const AIRCRAFT_FRAMES: usize = FCC_INPUT_FRAMES + Node::ALL.len() - 1;

/// What the pilot and the flight control panel give the FCC this cycle.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CockpitInputs {
    /// Sidestick, pedals, levers.
    pub pilot: PilotInputs,
    /// Selected modes.
    pub modes: ModeSelection,
}

/// The aircraft's side of the bus.
#[derive(Debug)]
pub struct AircraftNode {
    plant: Plant,
    commands: CommandAssembler,
    monitor: MonitorAssembler,
    period_s: f64,
    counter: u8,
    applied: [f64; INPUT_COUNT],
    last_sensors: Option<SensorOutputs>,
}

impl AircraftNode {
    /// The aircraft side around `plant`, exchanging a cycle every `period_s` seconds; until the
    /// first commands arrive, the actuators hold the trim inputs `initial_commands`.
    pub fn new(plant: Plant, period_s: f64, initial_commands: [f64; INPUT_COUNT]) -> Self {
        Self {
            plant,
            commands: CommandAssembler::new(STALE_AFTER_CYCLES),
            monitor: MonitorAssembler::new(STALE_AFTER_CYCLES),
            period_s,
            counter: 0,
            applied: initial_commands,
            last_sensors: None,
        }
    }

    /// The plant.
    pub fn plant(&self) -> &Plant {
        &self.plant
    }

    /// The plant, to inject faults at run time.
    pub fn plant_mut(&mut self) -> &mut Plant {
        &mut self.plant
    }

    /// The sensor reading sent in the last [`AircraftNode::transmit`].
    pub fn last_sensors(&self) -> Option<&SensorOutputs> {
        self.last_sensors.as_ref()
    }

    /// The commands the actuators applied over the last period (a command that went missing
    /// is the last one received).
    pub fn applied(&self) -> &[f64; INPUT_COUNT] {
        &self.applied
    }

    /// Step 1 of a cycle: the measurement frames at the current time, the cockpit's frames and
    /// the heartbeats of every aircraft node.
    pub fn transmit(&mut self, cockpit: &CockpitInputs) -> [Frame; AIRCRAFT_FRAMES] {
        let sensors = self.plant.sensors();
        let counter = self.counter;
        let mut frames = [Frame::PLACEHOLDER; AIRCRAFT_FRAMES];
        let parts = encode_measurements(&sensors.to_measurements(), counter)
            .into_iter()
            .chain(encode_cockpit(&cockpit.pilot, &cockpit.modes, counter))
            .chain(
                Node::ALL
                    .iter()
                    .filter(|&&node| node != Node::Fcc)
                    .map(|&node| encode_heartbeat(node, NodeState::Operational, counter)),
            );
        for (slot, frame) in frames.iter_mut().zip(parts) {
            *slot = frame;
        }
        self.last_sensors = Some(sensors);
        frames
    }

    /// Step 3 of a cycle: one frame from the FCC. Commands go to the actuator nodes, taken if
    /// they are of this cycle or the one before (a command may come a cycle late in real
    /// time; one of any other cycle, such as a recording replayed 255 cycles later, is refused
    /// as of the wrong cycle); the FCC's status, monitor frames and heartbeat to the cockpit's
    /// displays; anything else is counted and rejected by the actuator nodes.
    pub fn receive(&mut self, frame: &Frame) -> Result<Message, AcceptError> {
        let for_displays = Message::from_id(frame.id()).is_some_and(|m| {
            (Message::FAULT_STATES.index()..=Message::heartbeat(Node::Fcc).index())
                .contains(&m.index())
        });
        if for_displays {
            // The FCC's monitoring may reach the displays a few cycles late in real time.
            self.monitor.accept_in(
                frame,
                CycleWindow::of(u64::from(self.counter), DISPLAY_LAG_CYCLES),
            )
        } else {
            self.commands
                .accept_in(frame, CycleWindow::of(u64::from(self.counter), 1))
        }
    }

    /// A frame that claimed this cycle's code before the aircraft sent this cycle's
    /// measurements, so before the FCC could have answered them: refused unseen and counted.
    pub fn refuse_early(&mut self, frame: &Frame) {
        self.commands.refuse_early(frame);
    }

    /// Step 3 of a cycle, last: the actuator nodes apply the assembled commands (a command
    /// that is missing or stale holds the last one, as an actuator's own electronics would)
    /// and the plant advances one period.
    pub fn advance(&mut self) -> CommandCycle {
        let cycle = self.commands.finish_cycle();
        self.monitor.finish_cycle();
        for (applied, &command) in self.applied.iter_mut().zip(&cycle.commands) {
            if command.is_finite() {
                *applied = f64::from(command);
            }
        }
        self.plant.set_damped(&cycle.damped);
        self.plant.advance(self.period_s, &self.applied);
        self.counter = self.counter.wrapping_add(1);
        cycle
    }

    /// The FCC's fault monitoring as its status and monitor frames brought it.
    pub fn monitor(&self) -> &MonitorTable {
        self.monitor.table()
    }

    /// The sequence counters of a message the aircraft receives (commands, the FCC's status,
    /// monitor frames and heartbeat); `None` for another.
    pub fn counters(&self, message: Message) -> Option<SequenceCounters> {
        self.commands
            .counters(message)
            .or_else(|| self.monitor.counters(message))
    }

    /// Frames rejected so far (malformed, unknown identifier, repeated counter, ...).
    pub fn rejected(&self) -> RejectCounters {
        self.commands.rejected().merged(&self.monitor.rejected())
    }
}

/// How many cycles late the FCC's status, monitor frames and heartbeat may reach the cockpit's
/// displays and still be shown (the receive thread queues no frame older than that anyway).
const DISPLAY_LAG_CYCLES: u8 = hil_bridge::runtime::link::CYCLE_SLACK;

// The aircraft's frames of a cycle are the FCC's inputs: measurements and cockpit.
const _: () = assert!(MEASUREMENT_FRAMES + COCKPIT_FRAMES == FCC_INPUT_FRAMES);
