//! The authenticated UDP datagram: the records of [`super::udp`] behind a sequence number and
//! a sender, closed by a message authentication code over all of them. Feature `std` (it is
//! what the UDP transport sends when the session has a key).
//!
//! | bytes             | field                                                             |
//! |-------------------|-------------------------------------------------------------------|
//! | 0..8              | sequence number, big-endian `u64`, strictly increasing per sender |
//! | 8                 | sender: 1 the FCC, 2 the aircraft                                 |
//! | 9..9 + 13·n       | n records (1 ≤ n ≤ 32), [`super::udp`]'s layout                   |
//! | last 16           | tag: HMAC-SHA-256 under the session key of bytes 0..9 + 13·n, its first 16 bytes |
//!
//! Why: a datagram crosses networks where anyone can send one with the peer's source address.
//! The tag makes a forged or altered datagram fail [`open`]; the sequence number, covered by
//! the tag, lets the receiver refuse a replayed or reordered one (its [`SequenceWindow`]); the
//! sender byte, covered too, keeps a datagram reflected back to its own sender from passing as
//! the peer's (both ends hold the same key). A truncated tag of 128 bits is what NIST SP
//! 800-107 allows for HMAC, and a forger gets one try a datagram.
//!
//! Nothing here does I/O; [`open`] compares tags in constant time and never panics on any
//! bytes.

use core::fmt;

use hmac::{Hmac, KeyInit, Mac};
use sha2::Sha256;

use super::udp::{MAX_FRAMES_PER_DATAGRAM, RECORD_LEN};

/// Bytes before the records: sequence number and sender.
pub const HEADER_LEN: usize = 9;
/// Bytes of the tag.
pub const TAG_LEN: usize = 16;
/// The largest sealed datagram.
pub const MAX_SEALED_LEN: usize = HEADER_LEN + RECORD_LEN * MAX_FRAMES_PER_DATAGRAM + TAG_LEN;
/// The shortest session key (bytes): 128 bits.
pub const MIN_KEY_LEN: usize = 16;
/// The longest session key (bytes): one SHA-256 block.
pub const MAX_KEY_LEN: usize = 64;

type HmacSha256 = Hmac<Sha256>;

/// Which end sent a datagram.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sender {
    /// The flight control computer (`fcc-hil`).
    Fcc,
    /// The simulated aircraft (`ftc hil`).
    Aircraft,
}

impl Sender {
    /// The byte on the wire.
    pub const fn code(self) -> u8 {
        match self {
            Sender::Fcc => 1,
            Sender::Aircraft => 2,
        }
    }

    /// The sender of wire byte `code`.
    pub const fn of_code(code: u8) -> Option<Sender> {
        match code {
            1 => Some(Sender::Fcc),
            2 => Some(Sender::Aircraft),
            _ => None,
        }
    }

    /// The other end.
    pub const fn peer(self) -> Sender {
        match self {
            Sender::Fcc => Sender::Aircraft,
            Sender::Aircraft => Sender::Fcc,
        }
    }
}

/// A session key both ends hold: 16 to 64 bytes.
#[derive(Clone, PartialEq, Eq)]
pub struct LinkKey(heapless::Vec<u8, MAX_KEY_LEN>);

impl fmt::Debug for LinkKey {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // A key never goes to a log.
        write!(f, "LinkKey({} bytes)", self.0.len())
    }
}

/// Why bytes are not a session key.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct KeyLengthError(pub usize);

impl fmt::Display for KeyLengthError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "a link key of {} bytes; it must have {MIN_KEY_LEN} to {MAX_KEY_LEN}",
            self.0
        )
    }
}

impl std::error::Error for KeyLengthError {}

impl LinkKey {
    /// The key of `bytes` (16 to 64 of them).
    pub fn new(bytes: &[u8]) -> Result<LinkKey, KeyLengthError> {
        if bytes.len() < MIN_KEY_LEN {
            return Err(KeyLengthError(bytes.len()));
        }
        heapless::Vec::from_slice(bytes)
            .map(LinkKey)
            .map_err(|_| KeyLengthError(bytes.len()))
    }

    pub(crate) fn mac(&self) -> HmacSha256 {
        // HMAC takes a key of any length; the length was checked when the key was made.
        <HmacSha256 as KeyInit>::new_from_slice(&self.0)
            .unwrap_or_else(|_| <HmacSha256 as KeyInit>::new(&Default::default()))
    }
}

/// Why a datagram did not open.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SealError {
    /// The datagram's length is not 25 + 13·n bytes with 1 ≤ n ≤ 32.
    Length(usize),
    /// The tag does not match (forged, altered, or sealed under another key).
    Tag,
    /// The tag matches but the sender byte is not the peer's (a datagram sent back to its
    /// own sender).
    Sender(u8),
    /// The output buffer is too small, or the records are not 1 to 32 whole records.
    BufferTooSmall,
}

impl fmt::Display for SealError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SealError::Length(len) => write!(
                f,
                "sealed datagram of {len} bytes is not {HEADER_LEN} + 13·n + {TAG_LEN} with n in 1..=32"
            ),
            SealError::Tag => f.write_str("datagram tag does not match the session key"),
            SealError::Sender(code) => write!(f, "datagram from sender {code}, not the peer"),
            SealError::BufferTooSmall => f.write_str("sealed datagram buffer too small"),
        }
    }
}

impl std::error::Error for SealError {}

fn records_fit(len: usize) -> bool {
    len > 0 && len % RECORD_LEN == 0 && len <= RECORD_LEN * MAX_FRAMES_PER_DATAGRAM
}

/// Writes `records` (whole encoded records) sealed by `sender` with `sequence` under `key`
/// into `out`; returns the datagram's length.
pub fn seal(
    key: &LinkKey,
    sender: Sender,
    sequence: u64,
    records: &[u8],
    out: &mut [u8],
) -> Result<usize, SealError> {
    if !records_fit(records.len()) {
        return Err(SealError::BufferTooSmall);
    }
    let body_len = HEADER_LEN + records.len();
    let len = body_len + TAG_LEN;
    let datagram = out.get_mut(..len).ok_or(SealError::BufferTooSmall)?;
    let (body, tag) = datagram.split_at_mut(body_len);
    let (header, payload) = body.split_at_mut(HEADER_LEN);
    let (number, who) = header.split_at_mut(8);
    number.copy_from_slice(&sequence.to_be_bytes());
    who.fill(sender.code());
    payload.copy_from_slice(records);
    let mut mac = key.mac();
    mac.update(body);
    let full = mac.finalize().into_bytes();
    tag.copy_from_slice(full.get(..TAG_LEN).ok_or(SealError::BufferTooSmall)?);
    Ok(len)
}

/// An opened datagram: its tag matched and its sender is the peer's.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Opened<'a> {
    /// The sender's sequence number.
    pub sequence: u64,
    /// The records, for [`super::udp::decode_datagram`].
    pub records: &'a [u8],
}

/// Checks `datagram`'s length, tag (constant time) and sender (`expected`), in that order.
pub fn open<'a>(
    key: &LinkKey,
    expected: Sender,
    datagram: &'a [u8],
) -> Result<Opened<'a>, SealError> {
    let len = datagram.len();
    let records_len = len.saturating_sub(HEADER_LEN + TAG_LEN);
    if !records_fit(records_len) || len < HEADER_LEN + TAG_LEN {
        return Err(SealError::Length(len));
    }
    let (body, tag) = datagram.split_at(len - TAG_LEN);
    let mut mac = key.mac();
    mac.update(body);
    mac.verify_truncated_left(tag).map_err(|_| SealError::Tag)?;
    let (header, records) = body.split_at(HEADER_LEN);
    let Some((number, who)) = header.split_first_chunk::<8>() else {
        return Err(SealError::Length(len));
    };
    let code = who.first().copied().unwrap_or(0);
    if Sender::of_code(code) != Some(expected) {
        return Err(SealError::Sender(code));
    }
    Ok(Opened {
        sequence: u64::from_be_bytes(*number),
        records,
    })
}

/// The receiver's check of the peer's sequence numbers: a datagram is taken only if its number
/// is above every one taken before, so a replayed, repeated or reordered datagram is refused
/// (reordering on a path costs the later-sent datagram, never the order of what is taken).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SequenceWindow {
    last: Option<u64>,
}

impl SequenceWindow {
    /// True (and `sequence` now the last) if `sequence` is above the last taken.
    pub fn take(&mut self, sequence: u64) -> bool {
        if self.last.is_some_and(|last| sequence <= last) {
            return false;
        }
        self.last = Some(sequence);
        true
    }

    /// The last sequence number taken.
    pub const fn last(&self) -> Option<u64> {
        self.last
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // RFC 4231 test case 2 key, "Jefe": too short for a session key.
    #[test]
    fn keys_of_16_to_64_bytes_only() {
        assert_eq!(LinkKey::new(b"Jefe"), Err(KeyLengthError(4)));
        assert!(LinkKey::new(&[7; 16]).is_ok());
        assert!(LinkKey::new(&[7; 64]).is_ok());
        assert_eq!(LinkKey::new(&[7; 65]), Err(KeyLengthError(65)));
        assert_eq!(
            std::format!("{:?}", LinkKey::new(&[7; 20]).unwrap()),
            "LinkKey(20 bytes)"
        );
    }

    // RFC 4231 test case 1 (key 0x0b × 20, data "Hi There"): the primitive whose first 16
    // bytes are the tag.
    #[test]
    fn the_tag_is_hmac_sha256_truncated_to_16_bytes() {
        let key = LinkKey::new(&[0x0b; 20]).unwrap();
        let mut mac = key.mac();
        mac.update(b"Hi There");
        let full = mac.finalize().into_bytes();
        assert_eq!(
            full[..16],
            [
                0xb0, 0x34, 0x4c, 0x61, 0xd8, 0xdb, 0x38, 0x53, 0x5c, 0xa8, 0xaf, 0xce, 0xaf, 0x0b,
                0xf1, 0x2b
            ]
        );
    }

    fn sealed(sequence: u64, sender: Sender) -> ([u8; MAX_SEALED_LEN], usize) {
        let key = LinkKey::new(&[0x42; 32]).unwrap();
        let record = [0, 0, 0x01, 0x2C, 2, 0x07, 0x64, 0, 0, 0, 0, 0, 0];
        let mut out = [0u8; MAX_SEALED_LEN];
        let len = seal(&key, sender, sequence, &record, &mut out).unwrap();
        (out, len)
    }

    #[test]
    fn seal_lays_out_sequence_sender_records_tag_and_open_takes_it_back() {
        let (out, len) = sealed(0x0102_0304_0506_0708, Sender::Aircraft);
        assert_eq!(len, 9 + 13 + 16);
        assert_eq!(out[..9], [1, 2, 3, 4, 5, 6, 7, 8, 2]);
        assert_eq!(out[9..13], [0, 0, 0x01, 0x2C]);
        let key = LinkKey::new(&[0x42; 32]).unwrap();
        let opened = open(&key, Sender::Aircraft, &out[..len]).unwrap();
        assert_eq!(opened.sequence, 0x0102_0304_0506_0708);
        assert_eq!(opened.records, &out[9..22]);
    }

    #[test]
    fn a_changed_bit_a_wrong_key_a_wrong_length_or_sender_does_not_open() {
        let key = LinkKey::new(&[0x42; 32]).unwrap();
        let (out, len) = sealed(5, Sender::Fcc);
        for byte in 0..len {
            let mut bad = out;
            bad[byte] ^= 0x01;
            assert_eq!(open(&key, Sender::Fcc, &bad[..len]), Err(SealError::Tag));
        }
        let other = LinkKey::new(&[0x43; 32]).unwrap();
        assert_eq!(open(&other, Sender::Fcc, &out[..len]), Err(SealError::Tag));
        assert_eq!(
            open(&key, Sender::Fcc, &out[..len - 1]),
            Err(SealError::Length(len - 1))
        );
        assert_eq!(open(&key, Sender::Fcc, &[]), Err(SealError::Length(0)));
        assert_eq!(
            open(&key, Sender::Fcc, &out[..25]),
            Err(SealError::Length(25))
        );
        // Reflected back to the FCC that sealed it.
        assert_eq!(
            open(&key, Sender::Aircraft, &out[..len]),
            Err(SealError::Sender(1))
        );
    }

    #[test]
    fn the_window_takes_only_numbers_above_the_last() {
        let mut window = SequenceWindow::default();
        assert!(window.take(10));
        assert!(!window.take(10), "repeat");
        assert!(!window.take(9), "older");
        assert!(window.take(12), "a gap is a loss, not an attack");
        assert!(!window.take(11), "reordered: later than 12 on the wire");
        assert!(window.take(u64::MAX));
        assert!(!window.take(0));
        assert_eq!(window.last(), Some(u64::MAX));
    }
}
