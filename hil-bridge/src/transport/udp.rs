//! Bus frames over UDP, for machines whose kernel has no CAN (the layout is
//! [`crate::wire::udp`]'s). std only.
//!
//! The socket is non-blocking and connected to its peer, so the kernel drops datagrams from
//! anyone else. One datagram may carry a whole cycle ([`UdpTransport::send_frames`], as a CAN
//! controller's mailbox burst); `embedded_can::nb::Can::transmit` sends one frame a datagram.
//! A receive thread sleeps in `poll(2)` on [`UdpTransport::socket`] rather than spinning.
//!
//! Guarantees: nothing blocks; a malformed datagram or record is counted
//! ([`UdpCounters`]) and skipped, never an error; a peer not yet listening (Linux reports
//! `ECONNREFUSED` once, on the next call after the ICMP) reads as a busy transport, not a
//! failure.

use std::io;
use std::net::{SocketAddr, ToSocketAddrs, UdpSocket};

use embedded_can::nb::Can;
use heapless::Deque;

use crate::transport::SendReport;
use crate::wire::udp::{
    decode_datagram, encode_datagram, encode_record, MAX_DATAGRAM_LEN, MAX_FRAMES_PER_DATAGRAM,
};
use crate::wire::Frame;

/// A transport error: the socket's I/O error kind.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct UdpError(pub io::ErrorKind);

impl embedded_can::Error for UdpError {
    fn kind(&self) -> embedded_can::ErrorKind {
        embedded_can::ErrorKind::Other
    }
}

impl std::fmt::Display for UdpError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "UDP transport: {}", self.0)
    }
}

impl std::error::Error for UdpError {}

/// What the transport has seen.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct UdpCounters {
    /// Datagrams sent.
    pub datagrams_sent: u32,
    /// Datagrams received.
    pub datagrams_received: u32,
    /// Datagrams refused whole (length not a whole number of records).
    pub bad_datagrams: u32,
    /// Records refused (flags, identifier, length code).
    pub bad_records: u32,
    /// Datagrams the socket would not send (their frames count as failed).
    pub send_errors: u32,
}

/// Bus frames over a connected, non-blocking UDP socket.
#[derive(Debug)]
pub struct UdpTransport {
    socket: UdpSocket,
    pending: Deque<Frame, MAX_FRAMES_PER_DATAGRAM>,
    counters: UdpCounters,
}

/// An error that means "try again": a full or interrupted socket, or the one
/// `ECONNREFUSED` Linux reports after a datagram reached a port nobody had bound yet.
fn transient(error: &io::Error) -> bool {
    matches!(
        error.kind(),
        io::ErrorKind::WouldBlock | io::ErrorKind::Interrupted | io::ErrorKind::ConnectionRefused
    )
}

impl UdpTransport {
    /// Binds `local` and talks to `peer` only.
    pub fn bind(local: impl ToSocketAddrs, peer: impl ToSocketAddrs) -> io::Result<UdpTransport> {
        let socket = UdpSocket::bind(local)?;
        socket.connect(peer)?;
        socket.set_nonblocking(true)?;
        Ok(UdpTransport {
            socket,
            pending: Deque::new(),
            counters: UdpCounters::default(),
        })
    }

    /// The local address (to tell the peer, when bound to port 0).
    pub fn local_addr(&self) -> io::Result<SocketAddr> {
        self.socket.local_addr()
    }

    /// The socket, to wait on it (`poll(2)`) for received datagrams.
    pub fn socket(&self) -> &UdpSocket {
        &self.socket
    }

    /// Sends `frames` in as few datagrams as the layout allows (32 frames each). A datagram
    /// the socket refuses counts its frames as failed, and the rest still go.
    pub fn send_frames(&mut self, frames: &[Frame]) -> SendReport {
        let mut report = SendReport::default();
        let mut buffer = [0u8; MAX_DATAGRAM_LEN];
        for chunk in frames.chunks(MAX_FRAMES_PER_DATAGRAM) {
            let count = u32::try_from(chunk.len()).unwrap_or(u32::MAX);
            let sent = encode_datagram(chunk, &mut buffer)
                .ok()
                .and_then(|len| buffer.get(..len))
                .is_some_and(|datagram| self.socket.send(datagram).is_ok());
            if sent {
                report.sent = report.sent.saturating_add(count);
                self.counters.datagrams_sent = self.counters.datagrams_sent.saturating_add(1);
            } else {
                report.failed = report.failed.saturating_add(count);
                self.counters.send_errors = self.counters.send_errors.saturating_add(1);
            }
        }
        report
    }

    /// What the transport has counted.
    pub const fn counters(&self) -> UdpCounters {
        self.counters
    }

    fn fill(&mut self) -> Result<(), nb::Error<UdpError>> {
        let mut buffer = [0u8; MAX_DATAGRAM_LEN + 1];
        loop {
            let len = match self.socket.recv(&mut buffer) {
                Ok(len) => len,
                Err(error) if transient(&error) => return Err(nb::Error::WouldBlock),
                Err(error) => return Err(nb::Error::Other(UdpError(error.kind()))),
            };
            self.counters.datagrams_received = self.counters.datagrams_received.saturating_add(1);
            match decode_datagram(buffer.get(..len).unwrap_or(&[])) {
                Ok(records) => {
                    for record in records {
                        match record {
                            // The queue holds a full datagram and is empty here.
                            Ok(frame) => {
                                let _ = self.pending.push_back(frame);
                            }
                            Err(_) => {
                                self.counters.bad_records =
                                    self.counters.bad_records.saturating_add(1)
                            }
                        }
                    }
                    if !self.pending.is_empty() {
                        return Ok(());
                    }
                }
                Err(_) => {
                    self.counters.bad_datagrams = self.counters.bad_datagrams.saturating_add(1)
                }
            }
        }
    }
}

impl Can for UdpTransport {
    type Frame = Frame;
    type Error = UdpError;

    fn transmit(&mut self, frame: &Frame) -> nb::Result<Option<Frame>, UdpError> {
        match self.socket.send(&encode_record(frame)) {
            Ok(_) => {
                self.counters.datagrams_sent = self.counters.datagrams_sent.saturating_add(1);
                Ok(None)
            }
            Err(error) if transient(&error) => Err(nb::Error::WouldBlock),
            Err(error) => Err(nb::Error::Other(UdpError(error.kind()))),
        }
    }

    fn receive(&mut self) -> nb::Result<Frame, UdpError> {
        if self.pending.is_empty() {
            self.fill()?;
        }
        self.pending.pop_front().ok_or(nb::Error::WouldBlock)
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::cycle::{encode_commands, CommandAssembler};
    use crate::transport::poll_frames;
    use std::time::{Duration, Instant};
    use std::vec::Vec;

    /// Two transports on 127.0.0.1 bound to each other.
    pub(crate) fn pair() -> (UdpTransport, UdpTransport) {
        let a = UdpSocket::bind("127.0.0.1:0").unwrap();
        let b = UdpSocket::bind("127.0.0.1:0").unwrap();
        let (a_addr, b_addr) = (a.local_addr().unwrap(), b.local_addr().unwrap());
        drop((a, b));
        (
            UdpTransport::bind(a_addr, b_addr).unwrap(),
            UdpTransport::bind(b_addr, a_addr).unwrap(),
        )
    }

    fn receive_within(transport: &mut UdpTransport, count: usize) -> Vec<Frame> {
        let deadline = Instant::now() + Duration::from_secs(2);
        let mut frames = Vec::new();
        while frames.len() < count && Instant::now() < deadline {
            poll_frames(transport, 64, |frame| frames.push(frame));
            std::thread::sleep(Duration::from_micros(100));
        }
        frames
    }

    #[test]
    fn loopback_carries_a_cycle_in_one_datagram_and_single_frames() {
        let (mut fcc, mut aircraft) = pair();
        let frames = encode_commands(&[0.01; 24], 42);
        assert_eq!(fcc.send_frames(&frames), SendReport { sent: 8, failed: 0 });
        assert_eq!(fcc.counters().datagrams_sent, 1);
        let got = receive_within(&mut aircraft, 8);
        assert_eq!(got.as_slice(), &frames);
        let mut assembler = CommandAssembler::new(3);
        for frame in &got {
            assembler.accept(frame).unwrap();
        }
        assert!(assembler.finish_cycle().missing.is_empty());

        let reply = Frame::new(0x7D0, &[1, 16, 0, 0, 1, 0, 0, 0]).unwrap();
        nb::block!(aircraft.transmit(&reply)).unwrap();
        assert_eq!(receive_within(&mut fcc, 1), [reply]);
        assert_eq!(fcc.receive(), Err(nb::Error::WouldBlock));
    }

    #[test]
    fn malformed_datagrams_are_counted_and_skipped() {
        let (fcc, mut aircraft) = pair();
        fcc.socket.send(&[0u8; 12]).unwrap();
        let mut bad_id = encode_record(&Frame::new(1, &[]).unwrap());
        bad_id[0] = 0x80;
        let good = encode_record(&Frame::new(2, &[9]).unwrap());
        fcc.socket.send(&[bad_id, good].concat()).unwrap();
        let got = receive_within(&mut aircraft, 1);
        assert_eq!(got, [Frame::new(2, &[9]).unwrap()]);
        let counters = aircraft.counters();
        assert_eq!((counters.bad_datagrams, counters.bad_records), (1, 1));
    }
}
