//! The FCC's report to the cockpit's displays: the two status frames (the fault indication of
//! every channel, the reconfiguration stage and cycle; ids 330, 331) and the three monitor
//! frames that go round robin (one input's evaluation and identified fault a cycle, ids 332,
//! 333; one flight sensor's state and identified fault, id 334), with every node's heartbeat
//! (ids 2000–2006), and the [`MonitorAssembler`] with which the aircraft side reads them back
//! into a [`MonitorTable`].

use fcc::control::reconfiguration::Stage;
use fcc::fdd::sensors::{FlightSensor, SENSOR_COUNT};
use fcc::inputs::{Input, PerInput, INPUT_COUNT};

use super::slots::{AcceptError, CycleWindow, MessageMask, RejectCounters, Slots};
use crate::sequence::SequenceCounters;
use crate::wire::{
    scaling, stage_code, stage_of, Body, ChannelIndication, Evaluation, Frame, Identification,
    Message, Node, NodeState, Repr, SensorReport, MONITOR_FRAMES, STATUS_FRAMES,
};

/// Rows a [`MonitorAssembler`] collects: the fault states, the status, the two monitor frames
/// and the FCC's heartbeat (rows 25..30).
const MONITOR_ROWS: usize = STATUS_FRAMES + MONITOR_FRAMES + 1;

/// The FCC's status and health as its two status frames carry them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StatusReport {
    /// Fault state of each input channel, indexed like [`fcc::inputs::Input::ALL`].
    pub channel_states: [ChannelIndication; INPUT_COUNT],
    /// Reconfiguration stage (0 = nominal control law).
    pub reconfiguration_stage: u8,
    /// FCC cycles since start.
    pub cycle: u32,
}

impl StatusReport {
    /// The status frames' view of the FCC's status at cycle `cycle`: a channel excluded from
    /// the distribution is failed, one detected but not confirmed suspected, an input without
    /// a channel unmonitored.
    pub fn of(status: &fcc::FccStatus, cycle: u32) -> StatusReport {
        use fcc::health::HealthState as Monitoring;
        StatusReport {
            channel_states: status
                .channels
                .map(|channel| match channel {
                    None => ChannelIndication::Unmonitored,
                    Some(c) if c.state.excluded() => ChannelIndication::Failed,
                    Some(c) if c.state == Monitoring::Detected => ChannelIndication::Suspected,
                    Some(_) => ChannelIndication::Healthy,
                })
                .into_array(),
            reconfiguration_stage: stage_code(status.stage),
            cycle,
        }
    }
}

/// The two status frames of one cycle (ids 330, 331).
pub fn encode_status(status: &StatusReport, counter: u8) -> [Frame; STATUS_FRAMES] {
    [
        Repr {
            message: Message::FAULT_STATES,
            counter,
            body: Body::ChannelStates(status.channel_states),
        }
        .emit(),
        Repr {
            message: Message::FCC_STATUS,
            counter,
            body: Body::FccStatus {
                reconfiguration_stage: status.reconfiguration_stage,
                cycle: status.cycle,
            },
        }
        .emit(),
    ]
}

/// The flight sensor whose identification the frames of cycle `cycle` carry: k mod 16.
pub fn monitored_sensor(cycle: u64) -> FlightSensor {
    let index = (cycle % SENSOR_COUNT as u64) as usize;
    FlightSensor::from_index(index).unwrap_or(FlightSensor::RollRate)
}

/// The input whose monitoring the frames of cycle `cycle` carry: k mod 24, so the whole table
/// goes every 24 cycles.
pub fn monitored_input(cycle: u64) -> Input {
    let index = (cycle % INPUT_COUNT as u64) as usize;
    Input::from_index(index).unwrap_or(Input::AileronOuterLeft)
}

/// The three monitor frames of cycle `cycle` (ids 332, 333, 334): the evaluation and the
/// identified fault of [`monitored_input`]`(cycle)` and the monitoring of
/// [`monitored_sensor`]`(cycle)`, from the FCC's status.
pub fn encode_monitor(status: &fcc::FccStatus, cycle: u64, counter: u8) -> [Frame; MONITOR_FRAMES] {
    let input = monitored_input(cycle);
    let channel = status.channels[input];
    let evaluation = Evaluation {
        input,
        state: channel.map(|c| c.state),
        stage: status.reconfiguration[input].stage,
        saturated: status.saturated[input],
        decision: channel.is_some_and(|c| c.decision),
        theta_log10: scaling::encode_log10(channel.map_or(f32::NAN, |c| c.theta)),
        threshold_log10: scaling::encode_log10(channel.map_or(f32::NAN, |c| c.threshold)),
    };
    let identified = channel.and_then(|c| c.identified);
    let identification = Identification {
        input,
        fault_type: identified.map(|f| f.fault_type),
        confident: identified.is_some_and(|f| f.confident),
        value: identified.map_or(0, |f| scaling::IDENTIFIED_VALUE.encode(f.value)),
        frequency: identified.map_or(0, |f| scaling::FREQUENCY.encode(f.frequency_hz)),
    };
    [
        Repr {
            message: Message::EVALUATION,
            counter,
            body: Body::Evaluation(evaluation),
        }
        .emit(),
        Repr {
            message: Message::IDENTIFICATION,
            counter,
            body: Body::Identification(identification),
        }
        .emit(),
        Repr {
            message: Message::SENSOR_MONITOR,
            counter,
            body: Body::SensorMonitor(sensor_report(status, cycle)),
        }
        .emit(),
    ]
}

fn sensor_report(status: &fcc::FccStatus, cycle: u64) -> SensorReport {
    let sensor = monitored_sensor(cycle);
    let row = status
        .sensors
        .get(sensor.index())
        .copied()
        .unwrap_or_default();
    SensorReport {
        sensor,
        state: row.state,
        synthetic: status.quality.synthetic & (1 << sensor.index()) != 0,
        fault_type: row.identified.map(|f| f.fault_type),
        unexplained: status.sensor_unexplained,
        value: row.identified.map_or(0.0, |f| f.value),
    }
}

/// The heartbeat of `node` (ids 2000–2006).
pub fn encode_heartbeat(node: Node, state: NodeState, counter: u8) -> Frame {
    Repr {
        message: Message::heartbeat(node),
        counter,
        body: Body::Heartbeat(state),
    }
    .emit()
}

/// One input's row of the fault monitoring display as the FCC's monitor frames carry it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ChannelMonitor {
    /// The last evaluation received for the input, if any.
    pub evaluation: Option<Evaluation>,
    /// The last identification received for the input, if any.
    pub identification: Option<Identification>,
}

/// One flight sensor's row of the fault monitoring display: its last `FDD_SENSOR_MONITOR`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SensorMonitor {
    /// The last report received for it, if any (up to 16 cycles old).
    pub report: Option<SensorReport>,
}

/// The FCC's fault monitoring as the aircraft side (the cockpit's displays) has it from the
/// bus: every input's last monitor frames, the fault states and stage of the last status
/// frames, the FCC's node state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MonitorTable {
    /// Per input.
    pub channels: PerInput<ChannelMonitor>,
    /// The fault states of the last `FCC_FAULT_STATES` (all healthy before the first).
    pub channel_states: [ChannelIndication; INPUT_COUNT],
    /// The most severe reconfiguration stage of the last `FCC_STATUS`.
    pub stage: Stage,
    /// The FCC's cycle counter of the last `FCC_STATUS`.
    pub fcc_cycle: Option<u32>,
    /// The FCC's state from its last heartbeat.
    pub fcc_state: Option<NodeState>,
    /// Per flight sensor, in [`FlightSensor::ALL`] order.
    pub sensors: [SensorMonitor; SENSOR_COUNT],
    /// The last sensor report said the flight-sensor decision is unexplained.
    pub sensor_unexplained: bool,
}

impl Default for MonitorTable {
    fn default() -> Self {
        MonitorTable {
            channels: PerInput::splat(ChannelMonitor::default()),
            channel_states: [ChannelIndication::Healthy; INPUT_COUNT],
            stage: Stage::Nominal,
            fcc_cycle: None,
            fcc_state: None,
            sensors: [SensorMonitor::default(); SENSOR_COUNT],
            sensor_unexplained: false,
        }
    }
}

impl MonitorTable {
    fn apply(&mut self, body: &Body) {
        match body {
            Body::ChannelStates(states) => self.channel_states = *states,
            Body::FccStatus {
                reconfiguration_stage,
                cycle,
            } => {
                // An undefined stage code (the status frame does not validate it) keeps the last.
                if let Some(stage) = stage_of(*reconfiguration_stage) {
                    self.stage = stage;
                }
                self.fcc_cycle = Some(*cycle);
            }
            Body::Evaluation(e) => self.channels[e.input].evaluation = Some(*e),
            Body::Identification(i) => self.channels[i.input].identification = Some(*i),
            Body::Heartbeat(state) => self.fcc_state = Some(*state),
            Body::SensorMonitor(report) => {
                if let Some(row) = self.sensors.get_mut(report.sensor.index()) {
                    row.report = Some(*report);
                }
                self.sensor_unexplained = report.unexplained;
            }
            Body::Short3(_) | Body::Float(_) => {}
        }
    }
}

/// What the monitor frames of one cycle brought.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct MonitorCycle {
    /// Status, monitor and FCC heartbeat frames that did not arrive this cycle.
    pub missing: MessageMask,
    /// Those that are stale.
    pub stale: MessageMask,
}

/// Collects the FCC's status (330, 331), monitor (332, 333, 334) and heartbeat (2000) frames
/// into a
/// [`MonitorTable`]: the aircraft side's (the cockpit displays') view of the FCC.
#[derive(Clone, Copy, Debug)]
pub struct MonitorAssembler {
    slots: Slots<{ Message::FAULT_STATES.index() }, MONITOR_ROWS>,
    table: MonitorTable,
}

// The rows the assembler collects are contiguous in the table.
const _: () = assert!(
    Message::FAULT_STATES.index() + MONITOR_ROWS == Message::heartbeat(Node::Fcc).index() + 1
);

impl MonitorAssembler {
    /// An assembler that declares a message stale after `stale_after` cycles without it.
    pub fn new(stale_after: u8) -> MonitorAssembler {
        MonitorAssembler {
            slots: Slots::new(stale_after),
            table: MonitorTable::default(),
        }
    }

    /// Takes one received frame into the table; a rejected frame is counted and changes
    /// nothing else.
    pub fn accept(&mut self, frame: &Frame) -> Result<Message, AcceptError> {
        self.accept_within(frame, None)
    }

    /// Takes one received frame into the table only if its message code is of `window`; any
    /// other is refused and counted as [`AcceptError::WrongCycle`].
    pub fn accept_in(
        &mut self,
        frame: &Frame,
        window: CycleWindow,
    ) -> Result<Message, AcceptError> {
        self.accept_within(frame, Some(window))
    }

    fn accept_within(
        &mut self,
        frame: &Frame,
        window: Option<CycleWindow>,
    ) -> Result<Message, AcceptError> {
        let message = self.slots.accept(frame, window)?;
        let slot = message.index().wrapping_sub(Message::FAULT_STATES.index());
        if let Some(body) = self.slots.latest.get(slot) {
            self.table.apply(body);
        }
        Ok(message)
    }

    /// Closes the cycle.
    pub fn finish_cycle(&mut self) -> MonitorCycle {
        let (missing, stale, _) = self.slots.finish();
        MonitorCycle { missing, stale }
    }

    /// The FCC's monitoring as received so far.
    pub const fn table(&self) -> &MonitorTable {
        &self.table
    }

    /// The sequence counters of `message`, `None` for one this assembler does not collect.
    pub fn counters(&self, message: Message) -> Option<SequenceCounters> {
        self.slots.counters(message)
    }

    /// Frames rejected so far, by reason.
    pub const fn rejected(&self) -> RejectCounters {
        self.slots.rejected
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cycle::CommandAssembler;
    use crate::wire::ParseError;

    fn sample_status(k: usize) -> fcc::FccStatus {
        use fcc::fdd::{ChannelStatus, IdentifiedFault};
        use fcc::health::FaultType;
        use fcc::time::Instant;
        let fcc = fcc::FlightControlComputer::new(&fcc::FccConfig::standard(100)).unwrap();
        let mut status = fcc.outputs().status;
        let input = Input::ALL[k];
        status.channels[input] = Some(ChannelStatus {
            input,
            state: fcc::health::HealthState::Identified,
            applied: 0.0,
            predicted: 0.0,
            residual: 0.01,
            theta: 2.5e-3,
            threshold: 4e-6,
            decision: true,
            indicated: true,
            signal_lost: false,
            oscillating: false,
            passivated: false,
            identified: Some(IdentifiedFault {
                fault_type: FaultType::Oscillatory,
                value: 0.035,
                frequency_hz: 1.25,
                stop_position: 0.0,
                clipped: false,
                confidence: 0.9,
                confident: true,
                at: Instant::ZERO,
            }),
            t_detected: None,
            t_isolated: None,
            t_identified: None,
            t_cleared: None,
        });
        status.reconfiguration[input].stage = Stage::Compensated;
        status.stage = Stage::Compensated;
        status.saturated[input] = true;
        status
    }

    #[test]
    fn the_monitor_goes_round_robin_and_fills_the_table() {
        let k = Input::Rudder.index();
        let status = sample_status(k);
        let mut monitor = MonitorAssembler::new(2);
        let mut commands = CommandAssembler::new(2);
        for cycle in 0..INPUT_COUNT as u64 {
            assert_eq!(monitored_input(cycle).index(), cycle as usize);
            let counter = cycle as u8;
            let frames = encode_monitor(&status, cycle, counter)
                .into_iter()
                .chain(encode_status(
                    &StatusReport::of(&status, cycle as u32),
                    counter,
                ))
                .chain([encode_heartbeat(Node::Fcc, NodeState::Degraded, counter)]);
            for frame in frames {
                monitor.accept(&frame).unwrap();
                // Not the actuators' business.
                assert!(matches!(
                    commands.accept(&frame),
                    Err(AcceptError::NotCollected(_))
                ));
            }
            assert_eq!(monitor.finish_cycle().missing, MessageMask::EMPTY);
        }
        let table = monitor.table();
        assert_eq!(table.stage, Stage::Compensated);
        assert_eq!(table.fcc_cycle, Some(23));
        assert_eq!(table.fcc_state, Some(NodeState::Degraded));
        assert_eq!(table.channel_states[k], ChannelIndication::Failed);
        let row = table.channels[Input::ALL[k]];
        let e = row.evaluation.unwrap();
        assert_eq!(e.state, Some(fcc::health::HealthState::Identified));
        assert_eq!(
            (e.stage, e.saturated, e.decision),
            (Stage::Compensated, true, true)
        );
        assert!((e.theta() / 2.5e-3 - 1.0).abs() < 1.2e-3);
        assert!((e.threshold() / 4e-6 - 1.0).abs() < 1.2e-3);
        let i = row.identification.unwrap();
        assert_eq!(i.fault_type, Some(fcc::health::FaultType::Oscillatory));
        assert!((i.value() - 0.035).abs() <= 0.5e-4 && (i.frequency_hz() - 1.25).abs() < 1e-6);
        // Every other input is reported too: none has a channel in the FCC's first status.
        let other = table.channels[Input::ALL[0]].evaluation.unwrap();
        assert_eq!(other.input, Input::ALL[0]);
        assert!(other.state.is_none() && other.theta().is_nan());
        assert_eq!(
            table.channels[Input::ALL[0]]
                .identification
                .unwrap()
                .fault_type,
            None
        );
    }

    #[test]
    fn frames_for_someone_else_are_counted_not_used() {
        let mut commands = CommandAssembler::new(3);
        let heartbeat = encode_heartbeat(Node::Fcc, NodeState::Operational, 0);
        assert_eq!(
            commands.accept(&heartbeat),
            Err(AcceptError::NotCollected(2000))
        );
        let status = encode_status(
            &StatusReport {
                channel_states: [ChannelIndication::Healthy; INPUT_COUNT],
                reconfiguration_stage: 1,
                cycle: 77,
            },
            3,
        );
        let repr = Repr::parse(&status[1]).unwrap();
        assert_eq!(
            repr.body,
            Body::FccStatus {
                reconfiguration_stage: 1,
                cycle: 77
            }
        );
        assert_eq!(
            commands.accept(&status[0]),
            Err(AcceptError::NotCollected(330))
        );
        assert_eq!(commands.rejected().not_collected, 2);
        let bad = Frame::new(300, &[0; 3]).unwrap();
        assert!(matches!(
            commands.accept(&bad),
            Err(AcceptError::Parse(ParseError::Length { .. }))
        ));
        assert_eq!(commands.rejected().malformed(), 1);
    }
}
