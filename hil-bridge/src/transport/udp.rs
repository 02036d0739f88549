//! Bus frames over UDP, for machines whose kernel has no CAN (the layout is
//! [`crate::wire::udp`]'s, sealed as [`crate::wire::sealed`] lays out when the session has a
//! key). std only.
//!
//! The socket is non-blocking and connected to its peer, so the kernel drops datagrams from
//! any other source address; that stops no one who can send with the peer's address (root on
//! the machine, any host on a shared LAN). With a session key ([`UdpTransport::with_key`])
//! every datagram carries a sequence number and a tag over it and its records: a forged,
//! altered, reflected, replayed or reordered datagram is refused and counted by reason
//! ([`UdpCounters`]) before any of its frames reaches a node. Without a key the link is
//! unauthenticated, as its counters say. One datagram may carry a whole cycle ([`UdpTransport::send_frames`], as a CAN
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
use crate::wire::sealed::{open, seal, LinkKey, SealError, Sender, SequenceWindow, MAX_SEALED_LEN};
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

/// What the transport has seen (in both sides' timing reports).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "runtime", derive(serde::Serialize, serde::Deserialize))]
pub struct UdpCounters {
    /// Datagrams sent.
    pub datagrams_sent: u32,
    /// Datagrams received.
    pub datagrams_received: u32,
    /// Datagrams refused whole for their length (not a whole number of records, or not a
    /// sealed datagram's length when the session has a key).
    pub bad_datagrams: u32,
    /// Records refused (flags, identifier, length code).
    pub bad_records: u32,
    /// Datagrams the socket would not send (their frames count as failed).
    pub send_errors: u32,
    /// True if the datagrams are sealed under a session key; false: unauthenticated.
    pub authenticated: bool,
    /// Sealed datagrams refused: the tag did not match (forged, altered, another key).
    pub bad_tags: u32,
    /// Sealed datagrams refused: the sender byte was this side's own (reflected).
    pub wrong_sender: u32,
    /// Sealed datagrams refused: the sequence number was not above the last taken (replayed,
    /// repeated or reordered).
    pub stale_sequence: u32,
}

impl UdpCounters {
    /// Every datagram refused whole, for whatever reason.
    pub const fn rejected_datagrams(&self) -> u32 {
        self.bad_datagrams
            .saturating_add(self.bad_tags)
            .saturating_add(self.wrong_sender)
            .saturating_add(self.stale_sequence)
    }
}

/// The session key, the sender this side seals as, its next sequence number and the peer's
/// window.
#[derive(Debug)]
struct Authentication {
    key: LinkKey,
    sender: Sender,
    next_sequence: u64,
    window: SequenceWindow,
}

impl Authentication {
    /// Seals `records` with the next sequence number into `out`.
    fn seal(&mut self, records: &[u8], out: &mut [u8]) -> Option<usize> {
        let len = seal(&self.key, self.sender, self.next_sequence, records, out).ok()?;
        self.next_sequence = self.next_sequence.saturating_add(1);
        Some(len)
    }
}

/// The first sequence number of a session: the wall clock in nanoseconds, so that a later
/// session under the same key starts above everything an earlier one sent (a recording of it
/// replayed into the new one is refused once the new one's first datagram is in).
fn first_sequence() -> u64 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(1, |d| u64::try_from(d.as_nanos()).unwrap_or(u64::MAX))
        .max(1)
}

/// Bus frames over a connected, non-blocking UDP socket.
#[derive(Debug)]
pub struct UdpTransport {
    socket: UdpSocket,
    pending: Deque<Frame, MAX_FRAMES_PER_DATAGRAM>,
    counters: UdpCounters,
    auth: Option<Authentication>,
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
            auth: None,
        })
    }

    /// Seals every datagram this side sends as `sender` under `key`, and takes only datagrams
    /// sealed by the peer under it, each with a sequence number above the last taken.
    #[must_use]
    pub fn with_key(mut self, key: LinkKey, sender: Sender) -> UdpTransport {
        self.auth = Some(Authentication {
            key,
            sender,
            next_sequence: first_sequence(),
            window: SequenceWindow::default(),
        });
        self.counters.authenticated = true;
        self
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
                .is_some_and(|records| self.send_datagram(records).is_ok());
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

    /// Sends encoded `records` as one datagram, sealed if the session has a key.
    fn send_datagram(&mut self, records: &[u8]) -> io::Result<usize> {
        let Some(auth) = self.auth.as_mut() else {
            return self.socket.send(records);
        };
        let mut sealed = [0u8; MAX_SEALED_LEN];
        let datagram = auth
            .seal(records, &mut sealed)
            .and_then(|len| sealed.get(..len))
            .ok_or_else(|| io::Error::from(io::ErrorKind::InvalidInput))?;
        self.socket.send(datagram)
    }

    /// The records of a received datagram, or `None` (counted) if a sealed one is refused.
    fn unseal<'a>(
        auth: Option<&mut Authentication>,
        counters: &mut UdpCounters,
        datagram: &'a [u8],
    ) -> Option<&'a [u8]> {
        let Some(auth) = auth else {
            return Some(datagram);
        };
        let slot = match open(&auth.key, auth.sender.peer(), datagram) {
            Ok(opened) if auth.window.take(opened.sequence) => return Some(opened.records),
            Ok(_) => &mut counters.stale_sequence,
            Err(SealError::Tag) => &mut counters.bad_tags,
            Err(SealError::Sender(_)) => &mut counters.wrong_sender,
            Err(SealError::Length(_) | SealError::BufferTooSmall) => &mut counters.bad_datagrams,
        };
        *slot = slot.saturating_add(1);
        None
    }

    fn fill(&mut self) -> Result<(), nb::Error<UdpError>> {
        let mut buffer = [0u8; MAX_SEALED_LEN + 1];
        loop {
            let len = match self.socket.recv(&mut buffer) {
                Ok(len) => len,
                Err(error) if transient(&error) => return Err(nb::Error::WouldBlock),
                Err(error) => return Err(nb::Error::Other(UdpError(error.kind()))),
            };
            self.counters.datagrams_received = self.counters.datagrams_received.saturating_add(1);
            let datagram = buffer.get(..len).unwrap_or(&[]);
            let Some(records) = Self::unseal(self.auth.as_mut(), &mut self.counters, datagram)
            else {
                continue;
            };
            match decode_datagram(records) {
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
        match self.send_datagram(&encode_record(frame)) {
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

    #[test]
    fn with_a_key_forged_reflected_replayed_and_reordered_datagrams_are_refused_by_reason() {
        let key = LinkKey::new(&[0x5a; 32]).unwrap();
        let (fcc, aircraft) = pair();
        let mut fcc = fcc.with_key(key.clone(), Sender::Fcc);
        let mut aircraft = aircraft.with_key(key.clone(), Sender::Aircraft);
        let frames = encode_commands(&[0.01; 24], 42);
        assert_eq!(fcc.send_frames(&frames).sent, 8);
        assert_eq!(receive_within(&mut aircraft, 8).as_slice(), &frames);

        // Datagrams as the FCC's address sends them, sealed by hand: the attacker's view.
        let record = encode_record(&Frame::new(2, &[9]).unwrap());
        let sealed = |sender: Sender, sequence: u64| {
            let mut out = [0u8; MAX_SEALED_LEN];
            let len = seal(&key, sender, sequence, &record, &mut out).unwrap();
            out[..len].to_vec()
        };
        let next = fcc.auth.as_ref().unwrap().next_sequence;
        let fresh = sealed(Sender::Fcc, next + 10);
        fcc.socket.send(&fresh).unwrap();
        fcc.socket.send(&fresh).unwrap(); // replayed
        fcc.socket.send(&sealed(Sender::Fcc, next + 5)).unwrap(); // reordered
        fcc.socket
            .send(&sealed(Sender::Aircraft, next + 20))
            .unwrap(); // reflected
        let mut forged = sealed(Sender::Fcc, next + 30);
        forged[10] ^= 0x40;
        fcc.socket.send(&forged).unwrap();
        let other = LinkKey::new(&[0x5b; 32]).unwrap();
        let mut foreign = [0u8; MAX_SEALED_LEN];
        let len = seal(&other, Sender::Fcc, next + 40, &record, &mut foreign).unwrap();
        fcc.socket.send(&foreign[..len]).unwrap();
        fcc.socket.send(&record).unwrap(); // unsealed
        fcc.socket.send(&sealed(Sender::Fcc, next + 50)).unwrap();

        let got = receive_within(&mut aircraft, 2);
        assert_eq!(got, [Frame::new(2, &[9]).unwrap(); 2]);
        std::thread::sleep(Duration::from_millis(20));
        assert_eq!(aircraft.receive(), Err(nb::Error::WouldBlock));
        let c = aircraft.counters();
        assert!(c.authenticated);
        assert_eq!(c.datagrams_received, 9);
        assert_eq!((c.stale_sequence, c.wrong_sender), (2, 1));
        assert_eq!((c.bad_tags, c.bad_datagrams), (2, 1));
        assert_eq!(c.rejected_datagrams(), 6);
        // The genuine FCC's next datagram is below next + 50 now: refused as well, which is
        // why a receiver never takes a number it did not see sealed.
        assert_eq!(fcc.send_frames(&frames).sent, 8);
        std::thread::sleep(Duration::from_millis(20));
        assert_eq!(aircraft.receive(), Err(nb::Error::WouldBlock));
        assert_eq!(aircraft.counters().stale_sequence, 3);
    }

    #[test]
    fn a_keyed_side_refuses_an_unkeyed_peer_and_the_other_way_round() {
        let key = LinkKey::new(&[1; 16]).unwrap();
        let (mut fcc, aircraft) = pair();
        let mut aircraft = aircraft.with_key(key, Sender::Aircraft);
        let frames = encode_commands(&[0.01; 24], 1);
        fcc.send_frames(&frames);
        assert!(receive_within(&mut aircraft, 1).is_empty());
        assert_eq!(
            aircraft.counters().bad_datagrams + aircraft.counters().bad_tags,
            1
        );
        aircraft.send_frames(&frames);
        assert!(receive_within(&mut fcc, 1).is_empty());
        assert!(!fcc.counters().authenticated);
        assert_eq!(fcc.counters().bad_datagrams, 1);
    }
}
