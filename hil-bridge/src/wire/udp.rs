//! The UDP datagram that carries bus frames between machines whose kernel has no CAN.
//!
//! A datagram holds 1 to [`MAX_FRAMES_PER_DATAGRAM`] records of [`RECORD_LEN`] bytes, nothing
//! else:
//!
//! | bytes  | field                                                                  |
//! |--------|------------------------------------------------------------------------|
//! | 0..4   | CAN identifier, big-endian `u32`, SocketCAN's `can_id` bit layout: bits 0–10 the 11-bit identifier, bit 31 the 29-bit flag, bit 30 remote, bit 29 error; the three flags must be clear |
//! | 4      | data length code, 0–8                                                  |
//! | 5..13  | eight data bytes, zero past the length                                 |
//!
//! A receiver takes a datagram only if its length is a whole number of records, and then
//! each record on its own: a bad record is reported and the others still count. The same
//! frames therefore cross UDP as cross a CAN bus, byte for byte.

use core::fmt;

use super::frame::{Frame, MAX_DLC, MAX_STANDARD_ID};

/// Bytes of one record.
pub const RECORD_LEN: usize = 13;
/// Records a datagram may hold (one full cycle of the bus fits in one datagram).
pub const MAX_FRAMES_PER_DATAGRAM: usize = 32;
/// The largest datagram.
pub const MAX_DATAGRAM_LEN: usize = RECORD_LEN * MAX_FRAMES_PER_DATAGRAM;

const FLAGS: u32 = 0xE000_0000;

/// Why a datagram or record was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DatagramError {
    /// The datagram is empty, too long or not a whole number of records.
    Length(usize),
    /// The record's identifier has the 29-bit, remote or error flag set.
    Flags(u32),
    /// The identifier is over 11 bits with no flag set.
    IdOutOfRange(u32),
    /// The length code is over 8.
    Dlc(u8),
    /// The output buffer cannot hold the records (or more than 32 were given).
    BufferTooSmall,
}

impl fmt::Display for DatagramError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DatagramError::Length(len) => {
                write!(f, "datagram of {len} bytes is not 1 to 32 records of 13")
            }
            DatagramError::Flags(id) => {
                write!(f, "identifier {id:#010x} is 29-bit, remote or error")
            }
            DatagramError::IdOutOfRange(id) => write!(f, "identifier {id:#x} over 11 bits"),
            DatagramError::Dlc(dlc) => write!(f, "data length code {dlc} over 8"),
            DatagramError::BufferTooSmall => f.write_str("datagram buffer too small"),
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for DatagramError {}

/// Writes `frame` as one record.
pub fn encode_record(frame: &Frame) -> [u8; RECORD_LEN] {
    let mut record = [0u8; RECORD_LEN];
    let (id, rest) = record.split_at_mut(4);
    id.copy_from_slice(&u32::from(frame.id()).to_be_bytes());
    if let Some((dlc, data)) = rest.split_first_mut() {
        *dlc = frame.len() as u8;
        data.copy_from_slice(frame.raw_data());
    }
    record
}

/// Reads one record (exactly [`RECORD_LEN`] bytes).
pub fn decode_record(record: &[u8]) -> Result<Frame, DatagramError> {
    let Some((head, data)) = record.split_first_chunk::<5>() else {
        return Err(DatagramError::Length(record.len()));
    };
    if data.len() != MAX_DLC {
        return Err(DatagramError::Length(record.len()));
    }
    let [a, b, c, d, dlc] = *head;
    let id = u32::from_be_bytes([a, b, c, d]);
    if id & FLAGS != 0 {
        return Err(DatagramError::Flags(id));
    }
    if id > u32::from(MAX_STANDARD_ID) {
        return Err(DatagramError::IdOutOfRange(id));
    }
    let bytes = data
        .get(..usize::from(dlc))
        .ok_or(DatagramError::Dlc(dlc))?;
    Frame::new(id as u16, bytes).map_err(|_| DatagramError::IdOutOfRange(id))
}

/// Writes `frames` into `buffer` as one datagram; returns its length.
pub fn encode_datagram(frames: &[Frame], buffer: &mut [u8]) -> Result<usize, DatagramError> {
    let len = frames
        .len()
        .checked_mul(RECORD_LEN)
        .ok_or(DatagramError::BufferTooSmall)?;
    if frames.is_empty() || frames.len() > MAX_FRAMES_PER_DATAGRAM {
        return Err(DatagramError::BufferTooSmall);
    }
    let out = buffer.get_mut(..len).ok_or(DatagramError::BufferTooSmall)?;
    for (chunk, frame) in out.chunks_exact_mut(RECORD_LEN).zip(frames) {
        chunk.copy_from_slice(&encode_record(frame));
    }
    Ok(len)
}

/// The records of a datagram, each decoded on its own, or an error if the datagram's length
/// is not a whole number of records (1 to 32).
pub fn decode_datagram(datagram: &[u8]) -> Result<Records<'_>, DatagramError> {
    let len = datagram.len();
    if len == 0 || len % RECORD_LEN != 0 || len > MAX_DATAGRAM_LEN {
        return Err(DatagramError::Length(len));
    }
    Ok(Records {
        chunks: datagram.chunks_exact(RECORD_LEN),
    })
}

/// Iterator over the records of a datagram.
#[derive(Clone, Debug)]
pub struct Records<'a> {
    chunks: core::slice::ChunksExact<'a, u8>,
}

impl Iterator for Records<'_> {
    type Item = Result<Frame, DatagramError>;

    fn next(&mut self) -> Option<Self::Item> {
        self.chunks.next().map(decode_record)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    // Frame 0x12C#0764 as a record: id 0x0000012C, dlc 2, data 07 64 and six zeros.
    static RECORD: [u8; RECORD_LEN] = [0, 0, 0x01, 0x2C, 2, 0x07, 0x64, 0, 0, 0, 0, 0, 0];

    #[test]
    fn record_construct_and_parse() {
        let frame = Frame::new(0x12C, &[0x07, 0x64]).unwrap();
        assert_eq!(encode_record(&frame), RECORD);
        assert_eq!(decode_record(&RECORD), Ok(frame));
    }

    #[test]
    fn datagram_round_trip_and_bad_records() {
        let frames = [
            Frame::new(1, &[1]).unwrap(),
            Frame::new(0x7FF, &[0; 8]).unwrap(),
        ];
        let mut buffer = [0u8; MAX_DATAGRAM_LEN];
        let len = encode_datagram(&frames, &mut buffer).unwrap();
        assert_eq!(len, 26);
        let back: heapless::Vec<_, 4> = decode_datagram(&buffer[..len]).unwrap().collect();
        assert_eq!(back.as_slice(), &[Ok(frames[0]), Ok(frames[1])]);

        assert_eq!(
            decode_datagram(&buffer[..25]).err(),
            Some(DatagramError::Length(25))
        );
        assert_eq!(decode_datagram(&[]).err(), Some(DatagramError::Length(0)));
        let mut bad = RECORD;
        bad[0] = 0x80;
        assert_eq!(decode_record(&bad), Err(DatagramError::Flags(0x8000_012C)));
        bad[0] = 0;
        bad[2] = 0x08;
        assert_eq!(decode_record(&bad), Err(DatagramError::IdOutOfRange(0x82C)));
        let mut bad = RECORD;
        bad[4] = 9;
        assert_eq!(decode_record(&bad), Err(DatagramError::Dlc(9)));
        assert_eq!(
            encode_datagram(&frames, &mut buffer[..20]),
            Err(DatagramError::BufferTooSmall)
        );
        assert_eq!(
            encode_datagram(&[], &mut buffer),
            Err(DatagramError::BufferTooSmall)
        );
    }
}
