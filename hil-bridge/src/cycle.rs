//! One cycle's frames: the encoders each side calls once a cycle, and the assemblers that
//! collect the frames a cycle brought back into values.
//!
//! Every frame of a cycle carries the same message code, the cycle number mod 256, so a
//! receiver's [`SequenceTracker`]s see each message advance by one a cycle.
//!
//! - The FCC sends [`encode_commands`], [`encode_status`], [`encode_monitor`] and its
//!   heartbeat, and collects actuator positions, sensors and the cockpit with a
//!   [`MeasurementAssembler`] into [`fcc::FccInputs`]; a measurement whose frame did not
//!   arrive this cycle is `NAN`, as the core expects; a cockpit frame holds until it goes
//!   stale, then its pilot inputs read `NAN` and its modes [`NO_SELECTION`] (the core keeps
//!   the modes it has).
//! - The aircraft side sends [`encode_measurements`], [`encode_cockpit`] and the ACE, ADIRU
//!   and cockpit heartbeats, collects commands with a [`CommandAssembler`] (a command whose
//!   frame is missing holds its last value, as an actuator's electronics would, until the
//!   frame goes stale, then reads `NAN`), and the FCC's status, monitor frames and heartbeat
//!   with a [`MonitorAssembler`] into a [`MonitorTable`] for the cockpit's displays.
//!
//! Each assembler tells which messages were missing this cycle and which are stale, counts
//! every frame it rejected and why, and never fails on any frame.

use core::fmt;

use fcc::control::autopilot::{
    LateralMode, LongitudinalMode, ModeSelection, PilotInputs, ThrustMode,
};
use fcc::control::reconfiguration::Stage;
use fcc::inputs::{Input, PerInput, INPUT_COUNT};
use fcc::io::Measurements;

use crate::sequence::{SequenceCounters, SequenceError, SequenceTracker};
use crate::wire::{
    scaling::{self, RAW_MISSING},
    stage_code, stage_of, Body, ChannelState, Evaluation, Frame, Identification, Message, Node,
    NodeState, ParseError, Repr, COCKPIT_FRAMES, COMMAND_FRAMES, FEEDBACK_FRAMES, MONITOR_FRAMES,
    SENSOR_FRAMES, STATUS_FRAMES, VALUES_PER_FRAME,
};

/// Position and sensor frames a cycle (the aircraft side's measurements).
pub const MEASUREMENT_FRAMES: usize = FEEDBACK_FRAMES + SENSOR_FRAMES;

/// Frames the FCC collects a cycle: positions, sensors and the cockpit (rows 8..25 of the
/// message table).
pub const FCC_INPUT_FRAMES: usize = MEASUREMENT_FRAMES + COCKPIT_FRAMES;

/// Rows a [`MonitorAssembler`] collects: the fault states, the status, the two monitor frames
/// and the FCC's heartbeat (rows 25..30).
const MONITOR_ROWS: usize = STATUS_FRAMES + MONITOR_FRAMES + 1;

/// The modes a stale or never-received `FCP_MODES` frame gives the FCC: every axis with a
/// target that is no number, which the core refuses, so it keeps the modes it has.
pub const NO_SELECTION: ModeSelection = ModeSelection {
    lateral: LateralMode::HeadingHold {
        heading_rad: f32::NAN,
    },
    longitudinal: LongitudinalMode::AltitudeHold {
        altitude_m: f32::NAN,
    },
    thrust: ThrustMode::AirspeedHold {
        airspeed_mps: f32::NAN,
    },
};

/// The pilot inputs of a stale or never-received cockpit frame: no value.
pub const NO_PILOT: PilotInputs = PilotInputs {
    stick_roll: f32::NAN,
    stick_pitch: f32::NAN,
    pedals: f32::NAN,
    throttle_levers: [f32::NAN; 2],
    speed_brake_lever: f32::NAN,
};

fn short3(message: Message, counter: u8, values: [f32; 3]) -> Frame {
    let spec = message.spec();
    let mut raw = [RAW_MISSING; 3];
    if let Some(signals) = spec.signals.get(2..5) {
        for ((slot, value), signal) in raw.iter_mut().zip(values).zip(signals) {
            *slot = signal.scaling().encode(value);
        }
    }
    Repr::emit_short3(spec.id, counter, raw)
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
        m.specific_force_mps2,
        m.attitude_rad,
        [m.true_airspeed_mps, m.calibrated_airspeed_mps, m.mach],
        [m.alpha_rad, m.beta_rad, m.vertical_speed_mps],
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
    let parts = encode_positions(m.actuator_positions.as_array(), counter)
        .into_iter()
        .chain(encode_sensors(m, counter));
    for (slot, frame) in frames.iter_mut().zip(parts) {
        *slot = frame;
    }
    frames
}

/// The three cockpit frames of one cycle (ids 326–328): sidestick and pedals, levers, and the
/// autopilot's targets, a manual axis as "no value". A heading target goes as its angle in
/// [0, 2π).
pub fn encode_cockpit(
    pilot: &PilotInputs,
    modes: &ModeSelection,
    counter: u8,
) -> [Frame; COCKPIT_FRAMES] {
    let heading = match modes.lateral {
        LateralMode::HeadingHold { heading_rad } => {
            let wrapped = libm::fmodf(heading_rad, core::f32::consts::TAU);
            if wrapped < 0.0 {
                wrapped + core::f32::consts::TAU
            } else {
                wrapped
            }
        }
        LateralMode::RateCommandBankHold => f32::NAN,
    };
    let altitude = match modes.longitudinal {
        LongitudinalMode::AltitudeHold { altitude_m } => altitude_m,
        LongitudinalMode::RateCommandAttitudeHold => f32::NAN,
    };
    let airspeed = match modes.thrust {
        ThrustMode::AirspeedHold { airspeed_mps } => airspeed_mps,
        ThrustMode::Manual => f32::NAN,
    };
    let values = [
        [pilot.stick_roll, pilot.stick_pitch, pilot.pedals],
        [
            pilot.throttle_levers[0],
            pilot.throttle_levers[1],
            pilot.speed_brake_lever,
        ],
        [heading, altitude, airspeed],
    ];
    let mut frames = [Frame::full(0, [0; 8]); COCKPIT_FRAMES];
    for (index, (frame, values)) in frames.iter_mut().zip(values).enumerate() {
        if let Some(message) = Message::cockpit(index) {
            *frame = short3(message, counter, values);
        }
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

impl FccStatus {
    /// The status frames' view of the FCC's status at cycle `cycle`: a channel excluded from
    /// the distribution is failed, one detected but not confirmed suspected, an input without
    /// a channel unmonitored.
    pub fn of(status: &fcc::FccStatus, cycle: u32) -> FccStatus {
        use fcc::health::HealthState as Monitoring;
        FccStatus {
            channel_states: status
                .channels
                .map(|channel| match channel {
                    None => ChannelState::Unmonitored,
                    Some(c) if c.state.excluded() => ChannelState::Failed,
                    Some(c) if c.state == Monitoring::Detected => ChannelState::Suspected,
                    Some(_) => ChannelState::Healthy,
                })
                .into_array(),
            reconfiguration_stage: stage_code(status.stage),
            cycle,
        }
    }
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

/// The input whose monitoring the frames of cycle `cycle` carry: k mod 24, so the whole table
/// goes every 24 cycles.
pub fn monitored_input(cycle: u64) -> Input {
    let index = (cycle % INPUT_COUNT as u64) as usize;
    Input::from_index(index).unwrap_or(Input::AileronOuterLeft)
}

/// The two monitor frames of cycle `cycle` (ids 332, 333): the evaluation and the identified
/// fault of [`monitored_input`]`(cycle)`, from the FCC's status.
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
    ]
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

/// A set of messages, one bit per row of [`crate::wire::MESSAGES`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct MessageMask(u64);

// Every row has its bit.
const _: () = assert!(crate::wire::MESSAGE_COUNT <= 64);

impl MessageMask {
    /// No message.
    pub const EMPTY: MessageMask = MessageMask(0);

    /// The rows `first..first + count` of the table.
    pub const fn rows(first: usize, count: usize) -> MessageMask {
        let ones = if count >= 64 {
            u64::MAX
        } else {
            (1u64 << count) - 1
        };
        MessageMask(if first >= 64 { 0 } else { ones << first })
    }

    /// The mask with `message` added.
    pub const fn with(self, message: Message) -> MessageMask {
        MessageMask(self.0 | (1 << message.index()))
    }

    /// True if `message` is in the set.
    pub const fn contains(self, message: Message) -> bool {
        self.0 & (1 << message.index()) != 0
    }

    /// The messages in both sets.
    pub const fn and(self, other: MessageMask) -> MessageMask {
        MessageMask(self.0 & other.0)
    }

    /// The messages of this set not in `other`.
    pub const fn without(self, other: MessageMask) -> MessageMask {
        MessageMask(self.0 & !other.0)
    }

    /// True if every message of `other` is in this set.
    pub const fn covers(self, other: MessageMask) -> bool {
        self.0 & other.0 == other.0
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
    pub const fn bits(self) -> u64 {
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

    /// The sum of two assemblers' counts.
    #[must_use]
    pub const fn merged(&self, other: &RejectCounters) -> RejectCounters {
        RejectCounters {
            unknown_id: self.unknown_id.saturating_add(other.unknown_id),
            length: self.length.saturating_add(other.length),
            data_type: self.data_type.saturating_add(other.data_type),
            node: self.node.saturating_add(other.node),
            value: self.value.saturating_add(other.value),
            not_collected: self.not_collected.saturating_add(other.not_collected),
            repeated: self.repeated.saturating_add(other.repeated),
            out_of_order: self.out_of_order.saturating_add(other.out_of_order),
        }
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

/// What the FCC received in one cycle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeasurementCycle {
    /// Values from frames accepted this cycle; every other value is `NAN`.
    pub measurements: Measurements,
    /// The sidestick, pedals and levers: the last accepted cockpit frames, [`NO_PILOT`] for a
    /// frame gone stale.
    pub pilot: PilotInputs,
    /// The selected modes: the last accepted `FCP_MODES`, [`NO_SELECTION`] once stale.
    pub modes: ModeSelection,
    /// Position, sensor and cockpit frames that did not arrive this cycle.
    pub missing: MessageMask,
    /// Position, sensor and cockpit frames that are stale.
    pub stale: MessageMask,
}

impl MeasurementCycle {
    /// The FCC core's inputs of this cycle.
    pub const fn inputs(&self) -> fcc::FccInputs {
        fcc::FccInputs {
            measurements: self.measurements,
            pilot: self.pilot,
            modes: self.modes,
        }
    }
}

/// The modes an `FCP_MODES` frame selects: each axis holds its target, or is manual when the
/// target is "no value".
fn modes_of(targets: [f32; 3]) -> ModeSelection {
    let [heading, altitude, airspeed] = targets;
    ModeSelection {
        lateral: if heading.is_nan() {
            LateralMode::RateCommandBankHold
        } else {
            LateralMode::HeadingHold {
                heading_rad: heading,
            }
        },
        longitudinal: if altitude.is_nan() {
            LongitudinalMode::RateCommandAttitudeHold
        } else {
            LongitudinalMode::AltitudeHold {
                altitude_m: altitude,
            }
        },
        thrust: if airspeed.is_nan() {
            ThrustMode::Manual
        } else {
            ThrustMode::AirspeedHold {
                airspeed_mps: airspeed,
            }
        },
    }
}

/// Collects the actuator position (310–317), sensor (320–325) and cockpit (326–328) frames of
/// each cycle: everything the FCC reads.
#[derive(Clone, Copy, Debug)]
pub struct MeasurementAssembler {
    slots: Slots<COMMAND_FRAMES, FCC_INPUT_FRAMES>,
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
        let mut pilot = NO_PILOT;
        let mut modes = NO_SELECTION;
        for (index, (body, fresh)) in self.slots.latest.iter().zip(fresh).enumerate() {
            if index >= MEASUREMENT_FRAMES {
                // Cockpit frames hold until they are stale.
                let cockpit = index.saturating_sub(MEASUREMENT_FRAMES);
                let Some(message) = Message::cockpit(cockpit) else {
                    continue;
                };
                if stale.contains(message) {
                    continue;
                }
                let [a, b, c] = decode_short3(message, body);
                match cockpit {
                    0 => {
                        pilot.stick_roll = a;
                        pilot.stick_pitch = b;
                        pilot.pedals = c;
                    }
                    1 => {
                        pilot.throttle_levers = [a, b];
                        pilot.speed_brake_lever = c;
                    }
                    _ => modes = modes_of([a, b, c]),
                }
                continue;
            }
            if !fresh {
                continue;
            }
            if index < FEEDBACK_FRAMES {
                if let Some(message) = Message::feedback(index) {
                    scatter(
                        m.actuator_positions.as_mut_array(),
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
                1 => m.specific_force_mps2 = [a, b, c],
                2 => m.attitude_rad = [a, b, c],
                3 => {
                    m.true_airspeed_mps = a;
                    m.calibrated_airspeed_mps = b;
                    m.mach = c;
                }
                4 => {
                    m.alpha_rad = a;
                    m.beta_rad = b;
                    m.vertical_speed_mps = c;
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
            pilot,
            modes,
            missing,
            stale,
        }
    }

    /// The sequence counters of position, sensor or cockpit frame `message`, `None` for
    /// another.
    pub fn counters(&self, message: Message) -> Option<SequenceCounters> {
        self.slots.counters(message)
    }

    /// Frames rejected so far, by reason.
    pub const fn rejected(&self) -> RejectCounters {
        self.slots.rejected
    }
}

/// One input's row of the fault monitoring display as the FCC's monitor frames carry it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ChannelMonitor {
    /// The last evaluation received for the input, if any.
    pub evaluation: Option<Evaluation>,
    /// The last identification received for the input, if any.
    pub identification: Option<Identification>,
}

/// The FCC's fault monitoring as the aircraft side (the cockpit's displays) has it from the
/// bus: every input's last monitor frames, the fault states and stage of the last status
/// frames, the FCC's node state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MonitorTable {
    /// Per input.
    pub channels: PerInput<ChannelMonitor>,
    /// The fault states of the last `FCC_FAULT_STATES` (all healthy before the first).
    pub channel_states: [ChannelState; INPUT_COUNT],
    /// The most severe reconfiguration stage of the last `FCC_STATUS`.
    pub stage: Stage,
    /// The FCC's cycle counter of the last `FCC_STATUS`.
    pub fcc_cycle: Option<u32>,
    /// The FCC's state from its last heartbeat.
    pub fcc_state: Option<NodeState>,
}

impl Default for MonitorTable {
    fn default() -> Self {
        MonitorTable {
            channels: PerInput::splat(ChannelMonitor::default()),
            channel_states: [ChannelState::Healthy; INPUT_COUNT],
            stage: Stage::Nominal,
            fcc_cycle: None,
            fcc_state: None,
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

/// Collects the FCC's status (330, 331), monitor (332, 333) and heartbeat (2000) frames into a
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
        let message = self.slots.accept(frame)?;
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
    use fcc::inputs::{Input, PerInput, ACTUATORS};

    fn sample_measurements() -> Measurements {
        let mut positions = PerInput::splat(0.0f32);
        for (p, spec) in positions.iter_mut().zip(ACTUATORS.iter()) {
            *p = spec.min + 0.3 * (spec.max - spec.min);
        }
        Measurements {
            body_rates_rad_s: [0.05, -0.02, 0.001],
            specific_force_mps2: [1.2, -0.3, -9.81],
            attitude_rad: [0.1, 0.04, 6.2],
            true_airspeed_mps: 240.0,
            calibrated_airspeed_mps: 150.0,
            mach: 0.8,
            altitude_m: 10_668.0,
            vertical_speed_mps: -2.5,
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
            let input = Input::ALL[index];
            let spec = ACTUATORS[input];
            let step = scaling::actuator(input).factor;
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

    fn sample_cockpit() -> (PilotInputs, ModeSelection) {
        (
            PilotInputs {
                stick_roll: 1.0,
                stick_pitch: -0.5,
                pedals: 0.25,
                throttle_levers: [0.6, 0.61],
                speed_brake_lever: 0.0,
            },
            ModeSelection {
                lateral: LateralMode::HeadingHold { heading_rad: 0.7 },
                longitudinal: LongitudinalMode::RateCommandAttitudeHold,
                thrust: ThrustMode::AirspeedHold {
                    airspeed_mps: 150.0,
                },
            },
        )
    }

    #[test]
    fn measurements_round_trip() {
        let m = sample_measurements();
        let (pilot, modes) = sample_cockpit();
        let mut assembler = MeasurementAssembler::new(3);
        for frame in encode_measurements(&m, 9)
            .into_iter()
            .chain(encode_cockpit(&pilot, &modes, 9))
        {
            assembler.accept(&frame).unwrap();
        }
        let cycle = assembler.finish_cycle();
        assert!(cycle.missing.is_empty());
        let got = cycle.measurements;
        let close = |a: f32, b: f32, step: f32| (a - b).abs() <= 0.5 * step + 1e-5;
        for k in 0..3 {
            assert!(close(got.body_rates_rad_s[k], m.body_rates_rad_s[k], 1e-4));
            assert!(close(
                got.specific_force_mps2[k],
                m.specific_force_mps2[k],
                1e-3
            ));
            assert!(close(got.attitude_rad[k], m.attitude_rad[k], 1e-4));
        }
        assert!(close(got.true_airspeed_mps, 240.0, 0.02));
        assert!(close(got.mach, 0.8, 5e-5));
        assert!(close(got.vertical_speed_mps, -2.5, 0.005));
        assert!(close(got.alpha_rad, 0.042, 5e-5));
        assert_eq!(got.altitude_m, 10_668.0);
        for (sent, back) in m.actuator_positions.iter().zip(got.actuator_positions) {
            assert!(close(back, *sent, SURFACE.factor));
        }
    }

    #[test]
    fn a_missing_frame_is_nan_for_the_fcc_and_held_for_the_actuators() {
        let m = sample_measurements();
        let (pilot, modes) = sample_cockpit();
        let mut measurements = MeasurementAssembler::new(2);
        let mut commands = CommandAssembler::new(2);
        let command_frames = encode_commands(&[0.2; INPUT_COUNT], 0);
        for frame in encode_measurements(&m, 0)
            .into_iter()
            .chain(encode_cockpit(&pilot, &modes, 0))
        {
            measurements.accept(&frame).unwrap();
        }
        for frame in &command_frames {
            commands.accept(frame).unwrap();
        }
        measurements.finish_cycle();
        commands.finish_cycle();
        // Next cycle: everything but ACT_POS_1, BODY_RATES and ACT_CMD_1.
        for frame in encode_measurements(&m, 1)
            .into_iter()
            .chain(encode_cockpit(&pilot, &modes, 1))
        {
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
        assert!(cycle.measurements.actuator_positions.as_array()[3..6]
            .iter()
            .all(|v| v.is_nan()));
        assert!(!cycle.measurements.actuator_positions.as_array()[6].is_nan());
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
    fn the_cockpit_reaches_the_fcc_and_holds_until_stale() {
        let (pilot, modes) = sample_cockpit();
        let mut fcc = MeasurementAssembler::new(2);
        let frames = encode_cockpit(&pilot, &modes, 4);
        let ids: [u16; COCKPIT_FRAMES] = frames.map(|f| f.id());
        assert_eq!(ids, [326, 327, 328]);
        // Heading 0.7 rad (raw (0.7 − π)/1e-4 = −24416), manual pitch, 150 m/s (raw 7500).
        assert_eq!(
            frames[2].data(),
            &[0x04, 0x64, 0xA0, 0xA0, 0x80, 0x00, 0x1D, 0x4C]
        );
        for frame in &frames {
            fcc.accept(frame).unwrap();
        }
        let cycle = fcc.finish_cycle();
        assert_eq!(cycle.pilot.stick_roll, 1.0);
        assert_eq!(cycle.pilot.stick_pitch, -0.5);
        assert_eq!(cycle.pilot.pedals, 0.25);
        assert!((cycle.pilot.throttle_levers[1] - 0.61).abs() <= 0.5e-4);
        let LateralMode::HeadingHold { heading_rad } = cycle.modes.lateral else {
            panic!("{:?}", cycle.modes)
        };
        assert!((heading_rad - 0.7).abs() <= 0.5e-4);
        assert_eq!(
            cycle.modes.longitudinal,
            LongitudinalMode::RateCommandAttitudeHold
        );
        assert_eq!(
            cycle.modes.thrust,
            ThrustMode::AirspeedHold {
                airspeed_mps: 150.0
            }
        );
        assert_eq!(cycle.inputs().pilot, cycle.pilot);
        // One cycle without cockpit frames: held.
        let held = fcc.finish_cycle();
        assert_eq!(held.pilot, cycle.pilot);
        assert_eq!(held.modes, cycle.modes);
        assert!(held.missing.contains(Message::cockpit(0).unwrap()));
        // Stale: no pilot value, and no mode selection the FCC would take.
        let stale = fcc.finish_cycle();
        assert!(stale.pilot.stick_roll.is_nan() && stale.pilot.throttle_levers[0].is_nan());
        let LateralMode::HeadingHold { heading_rad } = stale.modes.lateral else {
            panic!("{:?}", stale.modes)
        };
        assert!(heading_rad.is_nan());
        // A heading past a turn or below zero goes as its angle in [0, 2π).
        let turned = ModeSelection {
            lateral: LateralMode::HeadingHold {
                heading_rad: -core::f32::consts::FRAC_PI_2,
            },
            ..ModeSelection::default()
        };
        for frame in encode_cockpit(&pilot, &turned, 5) {
            fcc.accept(&frame).unwrap();
        }
        let LateralMode::HeadingHold { heading_rad } = fcc.finish_cycle().modes.lateral else {
            panic!()
        };
        assert!((heading_rad - 1.5 * core::f32::consts::PI).abs() <= 1e-4);
    }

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
            identified: Some(IdentifiedFault {
                fault_type: FaultType::Oscillatory,
                value: 0.035,
                frequency_hz: 1.25,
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
                    &FccStatus::of(&status, cycle as u32),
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
        assert_eq!(table.channel_states[k], ChannelState::Failed);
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
