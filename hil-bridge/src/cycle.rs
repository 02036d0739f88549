//! One cycle's frames: the encoders each side calls once a cycle, and the assemblers that
//! collect the frames a cycle brought back into values.
//!
//! Every frame of a cycle carries the same message code, the cycle number mod 256, so a
//! receiver's [`SequenceTracker`]s see each message advance by one a cycle.
//!
//! - The FCC sends [`encode_commands`], [`encode_status`] and its heartbeat, and collects
//!   actuator positions and sensors with a [`MeasurementAssembler`] into
//!   [`fcc::io::Measurements`]; a value whose frame did not arrive this cycle is `NAN`, as the
//!   core expects.
//! - The aircraft side sends [`encode_measurements`] and the ACE and ADIRU heartbeats, and
//!   collects commands with a [`CommandAssembler`]; a command whose frame is missing holds its
//!   last value (as an actuator's electronics would) until the frame goes stale, then reads
//!   `NAN`.
//!
//! Each assembler tells which messages were missing this cycle and which are stale, counts
//! every frame it rejected and why, and never fails on any frame.

use core::fmt;

use fcc::inputs::INPUT_COUNT;
use fcc::io::Measurements;

use crate::sequence::{SequenceCounters, SequenceError, SequenceTracker};
use crate::wire::{
    scaling::RAW_MISSING, Body, ChannelState, Frame, Message, Node, NodeState, ParseError, Repr,
    COMMAND_FRAMES, FEEDBACK_FRAMES, SENSOR_FRAMES, STATUS_FRAMES, VALUES_PER_FRAME,
};

/// Frames the aircraft side sends a cycle besides its heartbeats: positions and sensors.
pub const MEASUREMENT_FRAMES: usize = FEEDBACK_FRAMES + SENSOR_FRAMES;

fn short3(message: Message, counter: u8, values: [f32; 3]) -> Frame {
    let signals = message.spec().signals;
    let mut raw = [RAW_MISSING; 3];
    for (index, (slot, value)) in raw.iter_mut().zip(values).enumerate() {
        if let Some(signal) = signals.get(2 + index) {
            *slot = signal.scaling().encode(value);
        }
    }
    Repr {
        message,
        counter,
        body: Body::Short3(raw),
    }
    .emit()
}

fn group_values(values: &[f32; INPUT_COUNT], group: usize) -> [f32; 3] {
    let mut out = [f32::NAN; 3];
    let base = group.saturating_mul(VALUES_PER_FRAME);
    for (index, slot) in out.iter_mut().enumerate() {
        if let Some(value) = values.get(base.saturating_add(index)) {
            *slot = *value;
        }
    }
    out
}

fn encode_groups(
    values: &[f32; INPUT_COUNT],
    counter: u8,
    message: fn(usize) -> Option<Message>,
) -> [Frame; COMMAND_FRAMES] {
    let mut frames = [Frame::full(0, [0; 8]); COMMAND_FRAMES];
    for (group, frame) in frames.iter_mut().enumerate() {
        if let Some(message) = message(group) {
            *frame = short3(message, counter, group_values(values, group));
        }
    }
    frames
}

/// The command frames of one cycle (ids 300–307), `NAN` sent as "no value".
pub fn encode_commands(commands: &[f32; INPUT_COUNT], counter: u8) -> [Frame; COMMAND_FRAMES] {
    encode_groups(commands, counter, Message::command)
}

/// The actuator position frames of one cycle (ids 310–317).
pub fn encode_positions(positions: &[f32; INPUT_COUNT], counter: u8) -> [Frame; FEEDBACK_FRAMES] {
    encode_groups(positions, counter, Message::feedback)
}

/// The sensor frames of one cycle (ids 320–325).
pub fn encode_sensors(m: &Measurements, counter: u8) -> [Frame; SENSOR_FRAMES] {
    let packed = [
        m.body_rates_rad_s,
        m.specific_force_m_s2,
        m.attitude_rad,
        [m.true_airspeed_m_s, m.calibrated_airspeed_m_s, m.mach],
        [m.alpha_rad, m.beta_rad, m.vertical_speed_m_s],
    ];
    let mut frames = [Frame::full(0, [0; 8]); SENSOR_FRAMES];
    for (index, frame) in frames.iter_mut().enumerate() {
        if let Some(message) = Message::sensor(index) {
            *frame = match packed.get(index) {
                Some(values) => short3(message, counter, *values),
                None => Repr {
                    message,
                    counter,
                    body: Body::Float(m.altitude_m),
                }
                .emit(),
            };
        }
    }
    frames
}

/// Everything the aircraft side sends a cycle but heartbeats: positions, then sensors.
pub fn encode_measurements(m: &Measurements, counter: u8) -> [Frame; MEASUREMENT_FRAMES] {
    let mut frames = [Frame::full(0, [0; 8]); MEASUREMENT_FRAMES];
    let parts = encode_positions(&m.actuator_positions, counter)
        .into_iter()
        .chain(encode_sensors(m, counter));
    for (slot, frame) in frames.iter_mut().zip(parts) {
        *slot = frame;
    }
    frames
}

/// The FCC's status and health as its two status frames carry them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FccStatus {
    /// Fault state of each input channel, indexed like [`fcc::inputs::Input::ALL`].
    pub channel_states: [ChannelState; INPUT_COUNT],
    /// Reconfiguration stage (0 = nominal control law).
    pub reconfiguration_stage: u8,
    /// FCC cycles since start.
    pub cycle: u32,
}

/// The two status frames of one cycle (ids 330, 331).
pub fn encode_status(status: &FccStatus, counter: u8) -> [Frame; STATUS_FRAMES] {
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

/// The heartbeat of `node` (ids 2000–2005).
pub fn encode_heartbeat(node: Node, state: NodeState, counter: u8) -> Frame {
    Repr {
        message: Message::heartbeat(node),
        counter,
        body: Body::Heartbeat(state),
    }
    .emit()
}

/// A set of messages, one bit per row of [`crate::wire::MESSAGES`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct MessageMask(u32);

impl MessageMask {
    /// No message.
    pub const EMPTY: MessageMask = MessageMask(0);

    /// The mask with `message` added.
    pub const fn with(self, message: Message) -> MessageMask {
        MessageMask(self.0 | (1 << message.index()))
    }

    /// True if `message` is in the set.
    pub const fn contains(self, message: Message) -> bool {
        self.0 & (1 << message.index()) != 0
    }

    /// True for the empty set.
    pub const fn is_empty(self) -> bool {
        self.0 == 0
    }

    /// Messages in the set.
    pub const fn count(self) -> u32 {
        self.0.count_ones()
    }

    /// The raw bits (bit i = row i).
    pub const fn bits(self) -> u32 {
        self.0
    }
}

/// Why an assembler did not use a frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AcceptError {
    /// The frame is not a valid message of the bus.
    Parse(ParseError),
    /// A valid message this assembler does not collect (another node's business).
    NotCollected(u16),
    /// The message's sequence check rejected it.
    Sequence {
        /// Identifier of the frame.
        id: u16,
        /// Repeat or out of order.
        error: SequenceError,
    },
}

impl fmt::Display for AcceptError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AcceptError::Parse(error) => write!(f, "{error}"),
            AcceptError::NotCollected(id) => write!(f, "frame {id} is not collected here"),
            AcceptError::Sequence { id, error } => write!(f, "frame {id}: {error}"),
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for AcceptError {}

/// Frames an assembler rejected, by reason.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RejectCounters {
    /// Unknown identifiers.
    pub unknown_id: u32,
    /// Wrong data length.
    pub length: u32,
    /// Wrong data type byte.
    pub data_type: u32,
    /// Wrong node ID byte.
    pub node: u32,
    /// Undefined enumerated values.
    pub value: u32,
    /// Valid messages this assembler does not collect.
    pub not_collected: u32,
    /// Repeats (also in the message's [`SequenceCounters`]).
    pub repeated: u32,
    /// Out-of-order frames (also in the message's [`SequenceCounters`]).
    pub out_of_order: u32,
}

impl RejectCounters {
    fn count(&mut self, error: &AcceptError) {
        let slot = match error {
            AcceptError::Parse(ParseError::UnknownId(_)) => &mut self.unknown_id,
            AcceptError::Parse(ParseError::Length { .. }) => &mut self.length,
            AcceptError::Parse(ParseError::DataType { .. }) => &mut self.data_type,
            AcceptError::Parse(ParseError::Node { .. }) => &mut self.node,
            AcceptError::Parse(ParseError::Value { .. }) => &mut self.value,
            AcceptError::NotCollected(_) => &mut self.not_collected,
            AcceptError::Sequence {
                error: SequenceError::Repeated,
                ..
            } => &mut self.repeated,
            AcceptError::Sequence {
                error: SequenceError::OutOfOrder,
                ..
            } => &mut self.out_of_order,
        };
        *slot = slot.saturating_add(1);
    }

    /// Every rejected frame that was malformed (not a valid message at all).
    pub const fn malformed(&self) -> u32 {
        self.unknown_id
            .saturating_add(self.length)
            .saturating_add(self.data_type)
            .saturating_add(self.node)
            .saturating_add(self.value)
    }
}

/// The messages `FIRST..FIRST + N` of the table with their trackers and latest payloads.
#[derive(Clone, Copy, Debug)]
struct Slots<const FIRST: usize, const N: usize> {
    trackers: [SequenceTracker; N],
    latest: [Body; N],
    rejected: RejectCounters,
}

impl<const FIRST: usize, const N: usize> Slots<FIRST, N> {
    const fn new(stale_after: u8) -> Self {
        Slots {
            trackers: [SequenceTracker::new(stale_after); N],
            latest: [Body::Short3([RAW_MISSING; 3]); N],
            rejected: RejectCounters {
                unknown_id: 0,
                length: 0,
                data_type: 0,
                node: 0,
                value: 0,
                not_collected: 0,
                repeated: 0,
                out_of_order: 0,
            },
        }
    }

    fn accept(&mut self, frame: &Frame) -> Result<Message, AcceptError> {
        let result = self.try_accept(frame);
        if let Err(error) = &result {
            self.rejected.count(error);
        }
        result
    }

    fn try_accept(&mut self, frame: &Frame) -> Result<Message, AcceptError> {
        let repr = Repr::parse(frame).map_err(AcceptError::Parse)?;
        let slot = repr.message.index().wrapping_sub(FIRST);
        let (Some(tracker), Some(latest)) =
            (self.trackers.get_mut(slot), self.latest.get_mut(slot))
        else {
            return Err(AcceptError::NotCollected(frame.id()));
        };
        tracker
            .observe(repr.counter)
            .map_err(|error| AcceptError::Sequence {
                id: frame.id(),
                error,
            })?;
        *latest = repr.body;
        Ok(repr.message)
    }

    /// Ends the cycle of every tracker; returns (missing this cycle, stale) and, per slot,
    /// whether it was fresh.
    fn finish(&mut self) -> (MessageMask, MessageMask, [bool; N]) {
        let mut missing = MessageMask::EMPTY;
        let mut stale = MessageMask::EMPTY;
        let mut fresh = [false; N];
        for (index, (tracker, fresh)) in self.trackers.iter_mut().zip(fresh.iter_mut()).enumerate()
        {
            *fresh = tracker.is_fresh();
            let message = Message::from_index(FIRST.saturating_add(index));
            if let Some(message) = message {
                if !*fresh {
                    missing = missing.with(message);
                }
                if tracker.end_cycle() {
                    stale = stale.with(message);
                }
            }
        }
        (missing, stale, fresh)
    }

    fn counters(&self, message: Message) -> Option<SequenceCounters> {
        self.trackers
            .get(message.index().wrapping_sub(FIRST))
            .map(SequenceTracker::counters)
    }
}

fn decode_short3(message: Message, body: &Body) -> [f32; 3] {
    let mut out = [f32::NAN; 3];
    if let Body::Short3(raw) = body {
        let signals = message.spec().signals;
        for (index, (slot, raw)) in out.iter_mut().zip(raw).enumerate() {
            if let Some(signal) = signals.get(2 + index) {
                *slot = signal.scaling().decode(*raw);
            }
        }
    }
    out
}

fn scatter(target: &mut [f32; INPUT_COUNT], group: usize, values: [f32; 3]) {
    let base = group.saturating_mul(VALUES_PER_FRAME);
    for (index, value) in values.into_iter().enumerate() {
        if let Some(slot) = target.get_mut(base.saturating_add(index)) {
            *slot = value;
        }
    }
}

/// The commands of one cycle as the actuator side received them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CommandCycle {
    /// Commands, indexed like [`fcc::inputs::Input::ALL`]: the last accepted value of each
    /// frame, `NAN` once the frame is stale (or was never received).
    pub commands: [f32; INPUT_COUNT],
    /// Command frames that did not arrive this cycle.
    pub missing: MessageMask,
    /// Command frames that are stale.
    pub stale: MessageMask,
}

/// Collects the command frames (300–307) of each cycle.
#[derive(Clone, Copy, Debug)]
pub struct CommandAssembler {
    slots: Slots<0, COMMAND_FRAMES>,
}

impl CommandAssembler {
    /// An assembler that holds a missing command for fewer than `stale_after` cycles.
    pub const fn new(stale_after: u8) -> CommandAssembler {
        CommandAssembler {
            slots: Slots::new(stale_after),
        }
    }

    /// Takes one received frame; a rejected frame is counted and changes nothing else.
    pub fn accept(&mut self, frame: &Frame) -> Result<Message, AcceptError> {
        self.slots.accept(frame)
    }

    /// Closes the cycle and returns the commands to apply.
    pub fn finish_cycle(&mut self) -> CommandCycle {
        let (missing, stale, _) = self.slots.finish();
        let mut commands = [f32::NAN; INPUT_COUNT];
        for group in 0..COMMAND_FRAMES {
            if let (Some(message), Some(body)) =
                (Message::command(group), self.slots.latest.get(group))
            {
                if !stale.contains(message) {
                    scatter(&mut commands, group, decode_short3(message, body));
                }
            }
        }
        CommandCycle {
            commands,
            missing,
            stale,
        }
    }

    /// The sequence counters of command frame `message`, `None` for another message.
    pub fn counters(&self, message: Message) -> Option<SequenceCounters> {
        self.slots.counters(message)
    }

    /// Frames rejected so far, by reason.
    pub const fn rejected(&self) -> RejectCounters {
        self.slots.rejected
    }
}

/// The measurements of one cycle as the FCC received them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeasurementCycle {
    /// Values from frames accepted this cycle; every other value is `NAN`.
    pub measurements: Measurements,
    /// Position and sensor frames that did not arrive this cycle.
    pub missing: MessageMask,
    /// Position and sensor frames that are stale.
    pub stale: MessageMask,
}

/// Collects the actuator position (310–317) and sensor (320–325) frames of each cycle.
#[derive(Clone, Copy, Debug)]
pub struct MeasurementAssembler {
    slots: Slots<COMMAND_FRAMES, MEASUREMENT_FRAMES>,
}

impl MeasurementAssembler {
    /// An assembler that declares a frame stale after `stale_after` cycles without it.
    pub const fn new(stale_after: u8) -> MeasurementAssembler {
        MeasurementAssembler {
            slots: Slots::new(stale_after),
        }
    }

    /// Takes one received frame; a rejected frame is counted and changes nothing else.
    pub fn accept(&mut self, frame: &Frame) -> Result<Message, AcceptError> {
        self.slots.accept(frame)
    }

    /// Closes the cycle and returns what it brought.
    pub fn finish_cycle(&mut self) -> MeasurementCycle {
        let (missing, stale, fresh) = self.slots.finish();
        let mut m = Measurements::MISSING;
        for (index, (body, fresh)) in self.slots.latest.iter().zip(fresh).enumerate() {
            if !fresh {
                continue;
            }
            if index < FEEDBACK_FRAMES {
                if let Some(message) = Message::feedback(index) {
                    scatter(
                        &mut m.actuator_positions,
                        index,
                        decode_short3(message, body),
                    );
                }
                continue;
            }
            let sensor = index.saturating_sub(FEEDBACK_FRAMES);
            let Some(message) = Message::sensor(sensor) else {
                continue;
            };
            let [a, b, c] = decode_short3(message, body);
            match sensor {
                0 => m.body_rates_rad_s = [a, b, c],
                1 => m.specific_force_m_s2 = [a, b, c],
                2 => m.attitude_rad = [a, b, c],
                3 => {
                    m.true_airspeed_m_s = a;
                    m.calibrated_airspeed_m_s = b;
                    m.mach = c;
                }
                4 => {
                    m.alpha_rad = a;
                    m.beta_rad = b;
                    m.vertical_speed_m_s = c;
                }
                _ => {
                    if let Body::Float(altitude) = body {
                        m.altitude_m = *altitude;
                    }
                }
            }
        }
        MeasurementCycle {
            measurements: m,
            missing,
            stale,
        }
    }

    /// The sequence counters of position or sensor frame `message`, `None` for another.
    pub fn counters(&self, message: Message) -> Option<SequenceCounters> {
        self.slots.counters(message)
    }

    /// Frames rejected so far, by reason.
    pub const fn rejected(&self) -> RejectCounters {
        self.slots.rejected
    }
}

/// The position of `message`'s values in [`fcc::inputs::Input::ALL`] (command and position
/// frames only).
pub fn inputs_of(message: Message) -> Option<core::ops::Range<usize>> {
    let index = message.index();
    let group = if index < COMMAND_FRAMES {
        index
    } else {
        index
            .checked_sub(COMMAND_FRAMES)
            .filter(|g| *g < FEEDBACK_FRAMES)?
    };
    let start = group.saturating_mul(VALUES_PER_FRAME);
    Some(start..start.saturating_add(VALUES_PER_FRAME))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wire::scaling::{self, SURFACE, THROTTLE};
    use fcc::inputs::{Input, ACTUATORS};

    fn sample_measurements() -> Measurements {
        let mut positions = [0.0f32; INPUT_COUNT];
        for (index, p) in positions.iter_mut().enumerate() {
            *p = ACTUATORS[index].min + 0.3 * (ACTUATORS[index].max - ACTUATORS[index].min);
        }
        Measurements {
            body_rates_rad_s: [0.05, -0.02, 0.001],
            specific_force_m_s2: [1.2, -0.3, -9.81],
            attitude_rad: [0.1, 0.04, 6.2],
            true_airspeed_m_s: 240.0,
            calibrated_airspeed_m_s: 150.0,
            mach: 0.8,
            altitude_m: 10_668.0,
            vertical_speed_m_s: -2.5,
            alpha_rad: 0.042,
            beta_rad: -0.001,
            actuator_positions: positions,
        }
    }

    #[test]
    fn commands_round_trip_within_half_a_step_at_every_limit() {
        let mut commands = [0.0f32; INPUT_COUNT];
        for (index, command) in commands.iter_mut().enumerate() {
            // Alternate the two limits, off the grid by just under half a step.
            let spec = ACTUATORS[index];
            let step = scaling::actuator(Input::ALL[index]).factor;
            *command = if index % 2 == 0 {
                spec.min - 0.49 * step
            } else {
                spec.max + 0.49 * step
            };
        }
        let frames = encode_commands(&commands, 255);
        let ids: [u16; COMMAND_FRAMES] = frames.map(|f| f.id());
        assert_eq!(ids, [300, 301, 302, 303, 304, 305, 306, 307]);
        let mut assembler = CommandAssembler::new(3);
        for frame in &frames {
            assert_eq!(frame.len(), 8);
            assembler.accept(frame).unwrap();
        }
        let cycle = assembler.finish_cycle();
        assert!(cycle.missing.is_empty() && cycle.stale.is_empty());
        for (index, (sent, got)) in commands.iter().zip(cycle.commands).enumerate() {
            let step = scaling::actuator(Input::ALL[index]).factor;
            assert!(
                (sent - got).abs() <= 0.5 * step + 1e-6,
                "{index}: {sent} {got}"
            );
        }
        // A runaway to 50° and a throttle at 1.5 still read as what they are.
        let mut runaway = [0.0f32; INPUT_COUNT];
        runaway[Input::Rudder.index()] = 50.0f32.to_radians();
        runaway[Input::Throttle1.index()] = 1.5;
        let frames = encode_commands(&runaway, 0);
        assembler.accept(&frames[6]).unwrap();
        let got = assembler.finish_cycle().commands;
        assert!((got[Input::Rudder.index()] - 50.0f32.to_radians()).abs() <= SURFACE.factor);
        assert!((got[Input::Throttle1.index()] - 1.5).abs() <= THROTTLE.factor);
    }

    #[test]
    fn static_command_frame_of_a_known_cycle() {
        let mut commands = [0.0f32; INPUT_COUNT];
        commands[0] = -0.25;
        commands[2] = f32::NAN;
        let frames = encode_commands(&commands, 7);
        assert_eq!(
            frames[0].data(),
            &[0x07, 0x64, 0xDF, 0x73, 0x00, 0x00, 0x80, 0x00]
        );
        assert_eq!(frames[7].data(), &[0x07, 0x64, 0, 0, 0, 0, 0, 0]);
    }

    #[test]
    fn measurements_round_trip() {
        let m = sample_measurements();
        let mut assembler = MeasurementAssembler::new(3);
        for frame in encode_measurements(&m, 9) {
            assembler.accept(&frame).unwrap();
        }
        let cycle = assembler.finish_cycle();
        assert!(cycle.missing.is_empty());
        let got = cycle.measurements;
        let close = |a: f32, b: f32, step: f32| (a - b).abs() <= 0.5 * step + 1e-5;
        for k in 0..3 {
            assert!(close(got.body_rates_rad_s[k], m.body_rates_rad_s[k], 1e-4));
            assert!(close(
                got.specific_force_m_s2[k],
                m.specific_force_m_s2[k],
                1e-3
            ));
            assert!(close(got.attitude_rad[k], m.attitude_rad[k], 1e-4));
        }
        assert!(close(got.true_airspeed_m_s, 240.0, 0.02));
        assert!(close(got.mach, 0.8, 5e-5));
        assert!(close(got.vertical_speed_m_s, -2.5, 0.005));
        assert!(close(got.alpha_rad, 0.042, 5e-5));
        assert_eq!(got.altitude_m, 10_668.0);
        for (sent, back) in m.actuator_positions.iter().zip(got.actuator_positions) {
            assert!(close(back, *sent, SURFACE.factor));
        }
    }

    #[test]
    fn a_missing_frame_is_nan_for_the_fcc_and_held_for_the_actuators() {
        let m = sample_measurements();
        let mut measurements = MeasurementAssembler::new(2);
        let mut commands = CommandAssembler::new(2);
        let command_frames = encode_commands(&[0.2; INPUT_COUNT], 0);
        for frame in encode_measurements(&m, 0) {
            measurements.accept(&frame).unwrap();
        }
        for frame in &command_frames {
            commands.accept(frame).unwrap();
        }
        measurements.finish_cycle();
        commands.finish_cycle();
        // Next cycle: everything but ACT_POS_1, BODY_RATES and ACT_CMD_1.
        for frame in encode_measurements(&m, 1) {
            if frame.id() != 311 && frame.id() != 320 {
                measurements.accept(&frame).unwrap();
            }
        }
        for frame in encode_commands(&[0.3; INPUT_COUNT], 1) {
            if frame.id() != 301 {
                commands.accept(&frame).unwrap();
            }
        }
        let cycle = measurements.finish_cycle();
        let pos1 = Message::feedback(1).unwrap();
        let rates = Message::sensor(0).unwrap();
        assert_eq!(cycle.missing, MessageMask::EMPTY.with(pos1).with(rates));
        assert!(cycle.stale.is_empty());
        assert!(cycle.measurements.actuator_positions[3..6]
            .iter()
            .all(|v| v.is_nan()));
        assert!(!cycle.measurements.actuator_positions[6].is_nan());
        assert!(cycle
            .measurements
            .body_rates_rad_s
            .iter()
            .all(|v| v.is_nan()));
        let cycle = commands.finish_cycle();
        assert_eq!(cycle.missing.count(), 1);
        assert!((cycle.commands[3] - 0.2).abs() < 1e-4, "held");
        assert!((cycle.commands[0] - 0.3).abs() < 1e-4);
        // A second cycle without ACT_CMD_1: stale, so NAN.
        let cycle = commands.finish_cycle();
        let cmd1 = Message::command(1).unwrap();
        assert!(cycle.stale.contains(cmd1));
        assert!(cycle.commands[3..6].iter().all(|v| v.is_nan()));
        assert_eq!(inputs_of(cmd1), Some(3..6));
        assert_eq!(inputs_of(pos1), Some(3..6));
        assert_eq!(inputs_of(rates), None);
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
            &FccStatus {
                channel_states: [ChannelState::Healthy; INPUT_COUNT],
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
