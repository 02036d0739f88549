//! The FDD replay from a bus log (`ftc fdd replay --candump FILE`): a candump `-l` log of a run
//! or a HIL session (either side) read back into the commands and measured positions of each
//! FCC cycle, decoded by the bus's own assemblers (`hil_bridge::CommandAssembler`, the
//! actuators' view of the commands, and `hil_bridge::MeasurementAssembler`, the FCC's view of
//! the positions), then fed through the same [`ReplaySink`] as a CSV recording.
//!
//! A cycle is the run of command and position frames that carry one rolling counter (the
//! CANaerospace message code, the cycle number mod 256), so a real-time log, whose frames are
//! stamped as they were received, groups as a lockstep one does. A counter that skips cycles
//! (frames lost on the bus) replays the missing cycles with no measured position, which is
//! what the FCC saw then; every other frame (sensors, cockpit, status, heartbeats) is passed
//! over. A row's time is its cycle's first frame's (a missing cycle's: one period after the
//! cycle before it).
//!
//! Guarantees: for the same flight, the positions are those the CSV log records, to the bit
//! (the log holds the FCC's decode of the same raw values); the commands are the FCC's rounded
//! to their signal's step (3·10⁻⁵ rad, 5·10⁻⁵ for a throttle), which is what the wire carries.

use std::io::{BufRead, Write};

use fcc::fdd::{ChannelSample, FddConfig};
use ftc_scenario::error::InputError;
use hil_bridge::candump::read_log;
use hil_bridge::cycle::inputs_of;
use hil_bridge::{CommandAssembler, MeasurementAssembler, Repr, STALE_AFTER_CYCLES};

use super::{ReplayError, ReplayOutcome, ReplaySink};

/// The commands and positions of the cycle being collected.
struct CycleCollector {
    commands: CommandAssembler,
    positions: MeasurementAssembler,
    counter: Option<u8>,
    /// The time of the cycle's first frame (µs).
    t_us: u64,
}

impl CycleCollector {
    /// Closes the cycle: each configured channel's command and measured position.
    fn finish(&mut self, config: &FddConfig, samples: &mut [ChannelSample]) {
        let commands = self.commands.finish_cycle().commands;
        let positions = self
            .positions
            .finish_cycle()
            .measurements
            .actuator_positions;
        for (sample, channel) in samples.iter_mut().zip(&config.channels) {
            sample.command = commands
                .get(channel.input.index())
                .copied()
                .unwrap_or(f32::NAN);
            sample.measured = positions[channel.input];
        }
    }
}

/// Replays the bus log `input` through the FDD system of `config`, writing the same output CSV
/// as [`super::replay`] to `output`.
pub fn replay_candump(
    config: &FddConfig,
    input: impl BufRead,
    output: impl Write,
    origin: &str,
) -> Result<ReplayOutcome, ReplayError> {
    let mut sink = ReplaySink::new(config, output, origin)?;
    let period_us = (f64::from(config.ts_s) * 1e6).round() as u64;
    // Divided, not multiplied by 1e-6: the nearest f64 to the logged microseconds.
    let seconds = |t_us: u64| t_us as f64 / 1e6;
    let mut samples = vec![ChannelSample::default(); config.channels.len()];
    let mut cycle = CycleCollector {
        commands: CommandAssembler::new(STALE_AFTER_CYCLES),
        positions: MeasurementAssembler::new(STALE_AFTER_CYCLES),
        counter: None,
        t_us: 0,
    };
    for (index, line) in read_log(input).enumerate() {
        let at = |what: String| InputError::new(format!("{origin}: line {}: {what}", index + 1));
        let record = line
            .map_err(|e| at(format!("cannot read: {e}")))?
            .map_err(|e| at(e.to_string()))?;
        // Frames of other messages, or no message of this bus, are not the FDD's.
        let Ok(repr) = Repr::parse(&record.frame) else {
            continue;
        };
        if inputs_of(repr.message).is_none() {
            continue;
        }
        match cycle.counter {
            Some(counter) if counter == repr.counter => {}
            Some(counter) => {
                cycle.finish(config, &mut samples);
                sink.push(seconds(cycle.t_us), &samples)?;
                // Cycles whose frames never came: no position, the commands held as the
                // actuators hold them until they go stale.
                let skipped = repr.counter.wrapping_sub(counter).wrapping_sub(1);
                for k in 1..=u64::from(skipped) {
                    cycle.finish(config, &mut samples);
                    let t_us = cycle.t_us.saturating_add(k.saturating_mul(period_us));
                    sink.push(seconds(t_us), &samples)?;
                }
                cycle.counter = Some(repr.counter);
                cycle.t_us = record.timestamp_us;
            }
            None => {
                cycle.counter = Some(repr.counter);
                cycle.t_us = record.timestamp_us;
            }
        }
        // Each assembler takes its own frames and counts the other's as not its own.
        let _ = cycle.commands.accept(&record.frame);
        let _ = cycle.positions.accept(&record.frame);
    }
    if cycle.counter.is_some() {
        cycle.finish(config, &mut samples);
        sink.push(seconds(cycle.t_us), &samples)?;
    }
    if sink.count() == 0 {
        return Err(InputError::new(format!(
            "{origin}: no command or position frame (ids 300-307, 310-317) in the log"
        ))
        .into());
    }
    sink.finish()
}

#[cfg(test)]
mod tests {
    use super::*;
    use fcc::inputs::INPUT_COUNT;
    use hil_bridge::candump::CandumpWriter;
    use hil_bridge::{encode_commands, encode_positions, Frame};

    use crate::replay::tests::config;

    /// The frames of cycle k: every surface held at 0.05 rad, where it is commanded.
    fn cycle_frames(k: u64) -> Vec<Frame> {
        let held = [0.05; INPUT_COUNT];
        let counter = (k % 256) as u8;
        let mut frames = encode_positions(&held, counter).to_vec();
        frames.extend(encode_commands(&held, counter));
        frames
    }

    fn log_of(cycles: impl Iterator<Item = u64>) -> Vec<u8> {
        let mut writer = CandumpWriter::new(Vec::new(), "vcan0");
        for k in cycles {
            for frame in cycle_frames(k) {
                writer.write(k * 10_000, &frame).unwrap();
            }
            // A heartbeat between cycles is passed over.
            writer
                .write(
                    k * 10_000 + 5,
                    &Frame::new(0x7D0, &[1, 0, 0, 0, 0, 1, 0, 0]).unwrap(),
                )
                .unwrap();
        }
        writer.finish().unwrap()
    }

    fn rows(out: &[u8]) -> Vec<Vec<String>> {
        String::from_utf8(out.to_vec())
            .unwrap()
            .lines()
            .skip(1)
            .map(|l| l.split(',').map(str::to_string).collect())
            .collect()
    }

    #[test]
    fn a_cycle_is_its_counters_frames_and_a_gap_is_replayed_without_positions() {
        let mut whole = Vec::new();
        let outcome =
            replay_candump(&config(), log_of(0..300).as_slice(), &mut whole, "x").unwrap();
        // 300 cycles across the counter's wrap at 256.
        assert_eq!(outcome.samples, 300);
        let whole = rows(&whole);
        assert_eq!(whole[299][0], "2.99");
        assert_eq!(outcome.channels[0].state, fcc::health::HealthState::Healthy);

        // Cycles 100..=102 lost: three rows still, at the period's times.
        let mut gappy = Vec::new();
        let outcome = replay_candump(
            &config(),
            log_of((0..100).chain(103..300)).as_slice(),
            &mut gappy,
            "x",
        )
        .unwrap();
        assert_eq!(outcome.samples, 300);
        let gappy = rows(&gappy);
        assert_eq!(gappy[101][0], "1.01");
        assert_eq!(gappy[..100], whole[..100]);
    }

    #[test]
    fn a_log_without_actuator_frames_or_with_a_bad_line_is_refused() {
        let heartbeat = b"(0.000000) vcan0 7D0#0100000000010000\n";
        let err = replay_candump(&config(), &heartbeat[..], Vec::new(), "x.log")
            .unwrap_err()
            .to_string();
        assert!(err.contains("no command or position frame"), "{err}");
        let err = replay_candump(&config(), &b"(0.0) vcan0 12C#00\n"[..], Vec::new(), "x.log")
            .unwrap_err()
            .to_string();
        assert!(err.contains("line 1") && err.contains("timestamp"), "{err}");
    }
}
