//! What the FCC reads each cycle: the actuator positions, the sensors and the cockpit, sent by
//! the aircraft side with [`encode_measurements`] and [`super::encode_cockpit`] and collected
//! by the FCC's [`MeasurementAssembler`] through each group's layout (`actuators`, `sensors`,
//! `cockpit`).
//!
//! A position or sensor value whose frame did not arrive this cycle is `NAN`, as the core
//! expects; a cockpit frame holds until it goes stale, then its pilot inputs read `NAN` and
//! its modes [`super::NO_SELECTION`] (the core keeps the modes it has).

use fcc::control::autopilot::{ModeSelection, PilotInputs};
use fcc::io::Measurements;

use super::actuators::{decode_group, encode_positions};
use super::cockpit::{decode_cockpit, NO_PILOT, NO_SELECTION};
use super::sensors::{decode_sensor, encode_sensors};
use super::slots::{AcceptError, CycleWindow, MessageMask, RejectCounters, Slots};
use crate::sequence::SequenceCounters;
use crate::wire::{Frame, Message, COCKPIT_FRAMES, COMMAND_FRAMES, FEEDBACK_FRAMES, SENSOR_FRAMES};

/// Position and sensor frames a cycle (the aircraft side's measurements).
pub const MEASUREMENT_FRAMES: usize = FEEDBACK_FRAMES + SENSOR_FRAMES;

/// Frames the FCC collects a cycle: positions, sensors and the cockpit (rows 8..25 of the
/// message table).
pub const FCC_INPUT_FRAMES: usize = MEASUREMENT_FRAMES + COCKPIT_FRAMES;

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

/// Collects the actuator position (310–317), sensor (320–325) and cockpit (326–328) frames of
/// each cycle: everything the FCC reads.
#[derive(Clone, Copy, Debug)]
pub struct MeasurementAssembler {
    /// Rows 8..25: positions at slots 0..8, sensors at 8..14, the cockpit at 14..17.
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
        self.slots.accept(frame, None)
    }

    /// Takes one received frame only if its message code is of `window` (the cycle the FCC is
    /// about to run): a frame of any other cycle is refused and counted as
    /// [`AcceptError::WrongCycle`], so stale data never enters a cycle as fresh.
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

    /// Closes the cycle and returns what it brought.
    pub fn finish_cycle(&mut self) -> MeasurementCycle {
        let (missing, stale, fresh) = self.slots.finish();
        let mut measurements = Measurements::MISSING;
        let mut pilot = NO_PILOT;
        let mut modes = NO_SELECTION;
        for (index, (body, fresh)) in self.slots.latest.iter().zip(fresh).enumerate() {
            if let Some(cockpit) = index.checked_sub(MEASUREMENT_FRAMES) {
                // Cockpit frames hold until they are stale.
                if Message::cockpit(cockpit).is_some_and(|message| !stale.contains(message)) {
                    decode_cockpit(&mut pilot, &mut modes, cockpit, body);
                }
            } else if !fresh {
                // A measurement counts only in the cycle its frame arrived.
            } else if let Some(sensor) = index.checked_sub(FEEDBACK_FRAMES) {
                decode_sensor(&mut measurements, sensor, body);
            } else if let Some(message) = Message::feedback(index) {
                decode_group(
                    measurements.actuator_positions.as_mut_array(),
                    index,
                    message,
                    body,
                );
            }
        }
        MeasurementCycle {
            measurements,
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cycle::fixtures::{sample_cockpit, sample_measurements};
    use crate::cycle::{encode_cockpit, encode_commands, inputs_of, CommandAssembler};
    use crate::wire::scaling::SURFACE;
    use fcc::inputs::INPUT_COUNT;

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
    fn frames_of_another_cycle_and_early_frames_are_refused_and_counted_apart() {
        let m = sample_measurements();
        let mut assembler = MeasurementAssembler::new(3);
        let window = CycleWindow::of(300, 0);
        // Cycle 300's code is 44; a frame of 45 (a recording 255 cycles old) is refused.
        let next = encode_measurements(&m, 45);
        assert_eq!(
            assembler.accept_in(&next[0], window),
            Err(AcceptError::WrongCycle {
                id: next[0].id(),
                code: 45,
                expected: 44
            })
        );
        assembler.refuse_early(&next[1]);
        // Not this node's message at all: counted as such, not as early.
        assembler.refuse_early(&encode_commands(&[0.0; INPUT_COUNT], 45)[0]);
        for frame in encode_measurements(&m, 44) {
            assembler.accept_in(&frame, window).unwrap();
        }
        let rejected = assembler.rejected();
        assert_eq!(
            (rejected.wrong_cycle, rejected.early, rejected.not_collected),
            (1, 1, 1)
        );
        assert_eq!(rejected.refused(), 2);
        let cockpit = MessageMask::rows(COMMAND_FRAMES + MEASUREMENT_FRAMES, COCKPIT_FRAMES);
        assert_eq!(
            assembler.finish_cycle().missing,
            cockpit,
            "only the cockpit was not sent"
        );
        // A window that takes a frame one cycle late (the aircraft's commands).
        assert!(CycleWindow::of(300, 1).admits(43));
        assert!(!CycleWindow::of(300, 1).admits(42));
        assert!(!CycleWindow::of(300, 1).admits(45));
        assert!(CycleWindow::of(256, 0).admits(0), "the code wraps");
    }
}
