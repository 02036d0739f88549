//! A session side with a frame log ([`Recorded`]): every frame the side sends and every frame
//! it takes from the partner, written in candump `-l` format as the session goes, through a
//! buffer, and flushed and closed by [`Recorded::finish`] however the session ended.
//!
//! Guarantees:
//! - the log holds the frames of the session's cycles in the order the side handled them:
//!   its sent frames (the aircraft's at the release, the FCC's after its step) and the
//!   partner's frames it took, including those of the first cycle the start handshake took
//!   ([`SessionSide::handshake_frames`]); the handshake's own announcements, and partner
//!   frames a handshake drained without handing them to its node, are not logged: they belong
//!   to no cycle, and an in-process run has none;
//! - lockstep: a frame is stamped with its cycle's simulated time k·T, so both sides' logs of
//!   a session, and `ftc run --candump`'s of the same scenario, hold the same frames at the
//!   same times; real time: with the `CLOCK_MONOTONIC` time the side sent or took it;
//! - a write error does not stop the session: the first one is kept and returned by
//!   [`Recorded::finish`]; without a log the side runs exactly as it would unwrapped.

use std::fs::File;
use std::io::{self, BufWriter};
use std::path::PathBuf;
use std::string::String;
use std::vec::Vec;

use super::clock::{now_ns, Schedule};
use super::link::{BusPort, Link};
use super::session::{Role, SessionError, SessionSide, Start};
use super::timing::{BusLoadMeter, FrameCounters};
use super::Mode;
use crate::candump::CandumpWriter;
use crate::cycle::MessageMask;
use crate::wire::{Frame, Message};

/// The interface name a log gives a session over UDP, as an in-process run names its bus: no
/// CAN interface is involved.
pub const UDP_INTERFACE: &str = "ftc0";

/// Where a session's frame log goes: the file, and the interface name on every line (the
/// `--can` interface, or [`UDP_INTERFACE`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LogTarget {
    /// The log file, created or truncated.
    pub path: PathBuf,
    /// The interface name.
    pub interface: String,
}

/// A candump log file and how its frames are stamped.
#[derive(Debug)]
pub struct FrameLog {
    writer: CandumpWriter<BufWriter<File>>,
    /// Lockstep: the cycle rate the simulated time is k·T of; real time: `None`.
    simulated_rate_hz: Option<u32>,
    error: Option<io::Error>,
}

impl FrameLog {
    /// Creates (or truncates) the target's file for a session in `mode` at `rate_hz`.
    pub fn create(target: &LogTarget, mode: Mode, rate_hz: u32) -> io::Result<FrameLog> {
        let file = File::create(&target.path)?;
        Ok(FrameLog {
            writer: CandumpWriter::new(BufWriter::new(file), &target.interface),
            simulated_rate_hz: match mode {
                Mode::Lockstep => Some(rate_hz),
                Mode::Realtime => None,
            },
            error: None,
        })
    }

    /// The log time of a frame of cycle `k` handled now (µs).
    fn timestamp_us(&self, k: u64) -> u64 {
        match self.simulated_rate_hz {
            // As the in-process run stamps it: its plant time k·T, rounded to the microsecond.
            Some(rate_hz) => (k as f64 * 1e6 / f64::from(rate_hz.max(1))).round() as u64,
            None => now_ns() / 1_000,
        }
    }

    fn write(&mut self, k: u64, frames: &[Frame]) {
        let timestamp_us = self.timestamp_us(k);
        for frame in frames {
            if self.error.is_none() {
                self.error = self.writer.write(timestamp_us, frame).err();
            }
        }
    }

    /// Flushes and closes the file: the first error writing it, if any.
    pub fn finish(self) -> io::Result<()> {
        match self.error {
            Some(error) => Err(error),
            None => self.writer.finish().map(drop),
        }
    }
}

/// `side` with an optional frame log: every [`SessionSide`] call passes through, and the
/// frames it sends and takes are logged.
#[derive(Debug)]
pub struct Recorded<'a, S> {
    side: &'a mut S,
    log: Option<FrameLog>,
    /// The cycle the next release's sent frames belong to.
    next_cycle: u64,
}

impl<'a, S: SessionSide> Recorded<'a, S> {
    /// `side`, logging to `log` if there is one.
    pub fn new(side: &'a mut S, log: Option<FrameLog>) -> Self {
        Recorded {
            side,
            log,
            next_cycle: 0,
        }
    }

    /// Flushes and closes the log, if there is one: the first error writing it, if any.
    pub fn finish(self) -> io::Result<()> {
        self.log.map_or(Ok(()), FrameLog::finish)
    }

    fn log(&mut self, k: u64, frames: &[Frame]) {
        if let Some(log) = self.log.as_mut() {
            log.write(k, frames);
        }
    }
}

impl<S: SessionSide> SessionSide for Recorded<'_, S> {
    const ROLE: Role = S::ROLE;

    fn start<P: BusPort>(&mut self, link: &mut Link<P>, mode: Mode) -> Result<Start, SessionError> {
        let start = self.side.start(link, mode)?;
        self.next_cycle = start.first_cycle;
        let taken = self.side.handshake_frames();
        self.log(start.first_cycle, &taken);
        Ok(start)
    }

    fn transmit(&mut self) -> Vec<Frame> {
        let frames = self.side.transmit();
        self.log(self.next_cycle, &frames);
        frames
    }

    fn receive(&mut self, frame: &Frame, k: u64) -> Option<Message> {
        self.log(k, core::slice::from_ref(frame));
        self.side.receive(frame, k)
    }

    fn refuse_early(&mut self, frame: &Frame) {
        self.log(self.next_cycle, core::slice::from_ref(frame));
        self.side.refuse_early(frame);
    }

    fn awaited(&self) -> MessageMask {
        self.side.awaited()
    }

    fn required(&self) -> MessageMask {
        self.side.required()
    }

    fn step(&mut self, k: u64) -> Vec<Frame> {
        let frames = self.side.step(k);
        self.log(k, &frames);
        self.next_cycle = k.saturating_add(1);
        frames
    }

    fn follow(&mut self, schedule: &mut Schedule, j: u64, arrival_ns: u64) {
        self.side.follow(schedule, j, arrival_ns);
    }

    fn handshake_frames(&mut self) -> Vec<Frame> {
        self.side.handshake_frames()
    }

    fn stop_requested(&self) -> bool {
        self.side.stop_requested()
    }

    fn refused_unseen(&mut self, frames: u32) {
        self.side.refused_unseen(frames);
    }

    fn frame_counters(&self) -> FrameCounters {
        self.side.frame_counters()
    }

    fn meter(&self) -> &BusLoadMeter {
        self.side.meter()
    }
}
