//! Bus frames over Linux SocketCAN (`vcan0`, `can0`) through the `socketcan` crate. std only,
//! feature `socketcan`.
//!
//! The socket is non-blocking: `receive` answers `WouldBlock` when nothing is queued, and
//! `transmit` answers `WouldBlock` when the interface's queue is full (`ENOBUFS`) instead of
//! spinning as the crate's blocking `transmit` does. [`SocketCanTransport::transmit_within`]
//! retries for at most a given time. Remote and 29-bit frames from other users of the bus are
//! counted and skipped.

use std::io;
use std::time::{Duration, Instant};

use embedded_can::nb::Can;
use socketcan::{CanFrame, CanSocket, ShouldRetry, Socket};

use crate::wire::sealed::LinkKey;
use crate::wire::Frame;

/// A transport error: the socket's I/O error kind.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SocketCanError(pub io::ErrorKind);

impl embedded_can::Error for SocketCanError {
    fn kind(&self) -> embedded_can::ErrorKind {
        embedded_can::ErrorKind::Other
    }
}

impl std::fmt::Display for SocketCanError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "SocketCAN: {}", self.0)
    }
}

impl std::error::Error for SocketCanError {}

/// A raw CAN socket on one interface.
#[derive(Debug)]
pub struct SocketCanTransport {
    socket: CanSocket,
    skipped: u32,
    cycle_key: Option<LinkKey>,
}

impl SocketCanTransport {
    /// Opens `interface` (for example `vcan0`) non-blocking.
    pub fn open(interface: &str) -> io::Result<SocketCanTransport> {
        let socket = CanSocket::open(interface)?;
        socket.set_nonblocking(true)?;
        Ok(SocketCanTransport {
            socket,
            skipped: 0,
            cycle_key: None,
        })
    }

    /// The transport whose sessions authenticate every cycle under `key`
    /// ([`crate::runtime::gate`]): CAN frames carry no MAC, so the tag covers the cycle.
    pub fn with_cycle_key(mut self, key: LinkKey) -> SocketCanTransport {
        self.cycle_key = Some(key);
        self
    }

    /// The session key cycles are authenticated under, if any.
    pub fn cycle_key(&self) -> Option<&LinkKey> {
        self.cycle_key.as_ref()
    }

    /// The socket, for options such as filters.
    pub fn socket(&self) -> &CanSocket {
        &self.socket
    }

    /// Remote, 29-bit and error frames skipped so far.
    pub const fn skipped(&self) -> u32 {
        self.skipped
    }

    /// Sends `frame`, retrying a full queue until `timeout` has passed.
    pub fn transmit_within(
        &mut self,
        frame: &Frame,
        timeout: Duration,
    ) -> Result<(), SocketCanError> {
        let deadline = Instant::now() + timeout;
        loop {
            match self.transmit(frame) {
                Ok(_) => return Ok(()),
                Err(nb::Error::Other(error)) => return Err(error),
                Err(nb::Error::WouldBlock) if Instant::now() >= deadline => {
                    return Err(SocketCanError(io::ErrorKind::TimedOut))
                }
                Err(nb::Error::WouldBlock) => std::thread::yield_now(),
            }
        }
    }

    /// Waits at most `timeout` for a frame, sleeping in `poll(2)` rather than spinning.
    pub fn receive_within(&mut self, timeout: Duration) -> Result<Option<Frame>, SocketCanError> {
        let deadline = Instant::now() + timeout;
        loop {
            match self.receive() {
                Ok(frame) => return Ok(Some(frame)),
                Err(nb::Error::Other(error)) => return Err(error),
                Err(nb::Error::WouldBlock) => {}
            }
            let remaining = deadline.saturating_duration_since(Instant::now());
            if remaining.is_zero() {
                return Ok(None);
            }
            match self.socket.read_frame_timeout(remaining) {
                Ok(can_frame) => match Frame::from_frame(&can_frame) {
                    Ok(frame) if matches!(can_frame, CanFrame::Data(_)) => return Ok(Some(frame)),
                    _ => self.skipped = self.skipped.saturating_add(1),
                },
                Err(error) if error.kind() == io::ErrorKind::TimedOut => return Ok(None),
                Err(error) if error.should_retry() => {}
                Err(error) => return Err(SocketCanError(error.kind())),
            }
        }
    }
}

impl Can for SocketCanTransport {
    type Frame = Frame;
    type Error = SocketCanError;

    fn transmit(&mut self, frame: &Frame) -> nb::Result<Option<Frame>, SocketCanError> {
        let Some(can_frame) = frame.to_frame::<CanFrame>() else {
            return Err(nb::Error::Other(SocketCanError(
                io::ErrorKind::InvalidInput,
            )));
        };
        match self.socket.write_frame(&can_frame) {
            Ok(()) => Ok(None),
            Err(error) if error.should_retry() || error.raw_os_error() == Some(ENOBUFS) => {
                Err(nb::Error::WouldBlock)
            }
            Err(error) => Err(nb::Error::Other(SocketCanError(error.kind()))),
        }
    }

    fn receive(&mut self) -> nb::Result<Frame, SocketCanError> {
        loop {
            match self.socket.read_frame() {
                Ok(can_frame) => match Frame::from_frame(&can_frame) {
                    Ok(frame) if matches!(can_frame, CanFrame::Data(_)) => return Ok(frame),
                    _ => self.skipped = self.skipped.saturating_add(1),
                },
                Err(error) if error.should_retry() => return Err(nb::Error::WouldBlock),
                Err(error) => return Err(nb::Error::Other(SocketCanError(error.kind()))),
            }
        }
    }
}

/// Linux's "no buffer space available", what a full CAN transmit queue answers.
const ENOBUFS: i32 = 105;
