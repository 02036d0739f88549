//! The actuator frames: commands (FCC to the ACEs, ids 300–307) and positions u_ac (the ACEs
//! to the FCC, ids 310–317), both three inputs a frame in [`fcc::inputs::Input::ALL`] order,
//! and the [`CommandAssembler`] with which the actuator side collects the commands.
//!
//! A command slot carries a position, "no value" (hold), or the order to the actuator's
//! damping mode ([`RAW_DAMPED`], for a passivated actuator): a reserved raw value, so the
//! frames of every cycle without a passivated actuator are what they always were.
//!
//! [`group_inputs`] is the one statement of which input sits in which frame: the encoders read
//! through it, the assemblers write through it and [`inputs_of`] answers with it.

use core::ops::Range;

use fcc::inputs::INPUT_COUNT;

use super::scaled::{decode_scaled, encode_scaled, raw_scaled};
use super::slots::{AcceptError, CycleWindow, MessageMask, RejectCounters, Slots};
use crate::sequence::SequenceCounters;
use crate::wire::scaling::RAW_DAMPED;
use crate::wire::{Body, Frame, Message, Repr, COMMAND_FRAMES, FEEDBACK_FRAMES, VALUES_PER_FRAME};

/// The inputs actuator frame `group` carries, as indices into [`fcc::inputs::Input::ALL`]:
/// frame k carries inputs 3k, 3k+1 and 3k+2.
const fn group_inputs(group: usize) -> Range<usize> {
    let start = group.saturating_mul(VALUES_PER_FRAME);
    start..start.saturating_add(VALUES_PER_FRAME)
}

/// The position of `message`'s values in [`fcc::inputs::Input::ALL`] (command and position
/// frames only).
pub fn inputs_of(message: Message) -> Option<Range<usize>> {
    let index = message.index();
    let group = if index < COMMAND_FRAMES {
        index
    } else {
        index
            .checked_sub(COMMAND_FRAMES)
            .filter(|g| *g < FEEDBACK_FRAMES)?
    };
    Some(group_inputs(group))
}

fn encode_groups(
    values: &[f32; INPUT_COUNT],
    counter: u8,
    message: fn(usize) -> Option<Message>,
) -> [Frame; COMMAND_FRAMES] {
    let mut frames = [Frame::full(0, [0; 8]); COMMAND_FRAMES];
    for (group, frame) in frames.iter_mut().enumerate() {
        if let Some(message) = message(group) {
            let mut carried = [f32::NAN; VALUES_PER_FRAME];
            if let Some(inputs) = values.get(group_inputs(group)) {
                for (value, input) in carried.iter_mut().zip(inputs) {
                    *value = *input;
                }
            }
            *frame = encode_scaled(message, counter, carried);
        }
    }
    frames
}

/// Writes the values of actuator frame `group` (`message`, its `body`) to their inputs.
pub(super) fn decode_group(
    target: &mut [f32; INPUT_COUNT],
    group: usize,
    message: Message,
    body: &Body,
) {
    if let Some(inputs) = target.get_mut(group_inputs(group)) {
        for (input, value) in inputs.iter_mut().zip(decode_scaled(message, body)) {
            *input = value;
        }
    }
}

/// The command frames of one cycle (ids 300–307), `NAN` sent as "no value".
pub fn encode_commands(commands: &[f32; INPUT_COUNT], counter: u8) -> [Frame; COMMAND_FRAMES] {
    encode_orders(commands, &[false; INPUT_COUNT], counter)
}

/// The command frames of one cycle with the inputs of `damped` ordered into their damping
/// mode (their command is not sent); a command that would encode as [`RAW_DAMPED`] (a
/// position past the range, which no limit allows) saturates one step above it.
pub fn encode_orders(
    commands: &[f32; INPUT_COUNT],
    damped: &[bool; INPUT_COUNT],
    counter: u8,
) -> [Frame; COMMAND_FRAMES] {
    let mut frames = [Frame::full(0, [0; 8]); COMMAND_FRAMES];
    for (group, frame) in frames.iter_mut().enumerate() {
        let Some(message) = Message::command(group) else {
            continue;
        };
        let mut carried = [f32::NAN; VALUES_PER_FRAME];
        let mut orders = [false; VALUES_PER_FRAME];
        if let (Some(values), Some(damps)) = (
            commands.get(group_inputs(group)),
            damped.get(group_inputs(group)),
        ) {
            carried.copy_from_slice(values);
            orders.copy_from_slice(damps);
        }
        let mut raw = raw_scaled(message, carried);
        for (slot, damp) in raw.iter_mut().zip(orders) {
            if damp {
                *slot = RAW_DAMPED;
            } else if *slot == RAW_DAMPED {
                *slot = RAW_DAMPED.saturating_add(1);
            }
        }
        *frame = Repr::emit_short3(message.spec().id, counter, raw);
    }
    frames
}

/// Marks the inputs of command frame `group` whose slot in `body` is the damping order.
fn decode_damped(target: &mut [bool; INPUT_COUNT], group: usize, body: &Body) {
    if let (Some(inputs), Body::Short3(raw)) = (target.get_mut(group_inputs(group)), body) {
        for (input, &value) in inputs.iter_mut().zip(raw) {
            *input = value == RAW_DAMPED;
        }
    }
}

/// The actuator position frames of one cycle (ids 310–317).
pub fn encode_positions(positions: &[f32; INPUT_COUNT], counter: u8) -> [Frame; FEEDBACK_FRAMES] {
    encode_groups(positions, counter, Message::feedback)
}

/// The commands of one cycle as the actuator side received them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CommandCycle {
    /// Commands, indexed like [`fcc::inputs::Input::ALL`]: the last accepted value of each
    /// frame, `NAN` once the frame is stale (or was never received).
    pub commands: [f32; INPUT_COUNT],
    /// Inputs ordered into their actuator's damping mode (their command is `NAN`), by the
    /// last frame received, stale or not.
    pub damped: [bool; INPUT_COUNT],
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
        self.slots.accept(frame, None)
    }

    /// Takes one received frame only if its message code is of `window` (the cycle collected,
    /// or one of the few before it whose commands may still come late); any other is refused
    /// and counted as [`AcceptError::WrongCycle`].
    pub fn accept_in(
        &mut self,
        frame: &Frame,
        window: CycleWindow,
    ) -> Result<Message, AcceptError> {
        self.slots.accept(frame, Some(window))
    }

    /// Counts a frame refused unseen because it arrived before its cycle could have begun.
    pub fn refuse_early(&mut self, frame: &Frame) {
        self.slots.refuse_early(frame);
    }

    /// Closes the cycle and returns the commands to apply.
    pub fn finish_cycle(&mut self) -> CommandCycle {
        let (missing, stale, _) = self.slots.finish();
        let mut commands = [f32::NAN; INPUT_COUNT];
        let mut damped = [false; INPUT_COUNT];
        for (group, body) in self.slots.latest.iter().enumerate() {
            if let Some(message) = Message::command(group) {
                // A missing command holds its last value, as an actuator's electronics would,
                // until its frame goes stale.
                if !stale.contains(message) {
                    decode_group(&mut commands, group, message, body);
                }
                // The damping mode is a latch in the actuator's electronics: a passivated
                // actuator stays passivated while its frame is missing or stale.
                decode_damped(&mut damped, group, body);
            }
        }
        for (command, &damp) in commands.iter_mut().zip(&damped) {
            if damp {
                *command = f32::NAN;
            }
        }
        CommandCycle {
            commands,
            damped,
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wire::scaling::{self, SURFACE, THROTTLE};
    use fcc::inputs::{Input, ACTUATORS};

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
    fn the_damping_order_travels_in_its_slot_and_other_frames_are_unchanged() {
        let mut commands = [0.01f32; INPUT_COUNT];
        let mut damped = [false; INPUT_COUNT];
        damped[Input::AileronInnerRight.index()] = true;
        commands[Input::Rudder.index()] = -2.0; // past the range: saturates above the order
        let frames = encode_orders(&commands, &damped, 9);
        let plain = encode_commands(&commands, 9);
        // Input 3 is slot 0 of frame 1: raw 0x8001 there, every other frame as before.
        assert_eq!(&frames[1].data()[2..4], &[0x80, 0x01]);
        assert_eq!(frames[1].data()[4..], plain[1].data()[4..]);
        let rudder = Input::Rudder.index();
        let (frame, slot) = (rudder / 3, 2 + 2 * (rudder % 3));
        for k in (0..COMMAND_FRAMES).filter(|&k| k != 1) {
            assert_eq!(frames[k], plain[k], "frame {k}");
        }
        // The rudder past the range: −32766, not the order.
        assert_eq!(
            &frames[frame].data()[slot..slot + 2],
            &(-32_766i16).to_be_bytes()
        );
        let mut assembler = CommandAssembler::new(3);
        for frame in &frames {
            assembler.accept(frame).unwrap();
        }
        let cycle = assembler.finish_cycle();
        assert_eq!(cycle.damped, damped);
        assert!(cycle.commands[Input::AileronInnerRight.index()].is_nan());
        assert!((cycle.commands[0] - 0.01).abs() < 3e-5);
        // The order latches while its frame is missing, then stale.
        for _ in 0..5 {
            assert_eq!(assembler.finish_cycle().damped, damped);
        }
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
}
