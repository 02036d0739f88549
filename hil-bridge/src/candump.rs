//! can-utils' `candump -l` log format, which `canplayer` replays and most CAN tools read.
//! std only.
//!
//! One frame a line: `(seconds.micros) interface id#data`, for example
//! `(1700000000.000000) vcan0 12C#0764DF730000800` — the identifier in three upper-case hex
//! digits (eight for 29-bit ones, which this bus does not use), the data as hex byte pairs.
//! The reader also takes lower case and the `.`-separated data some tools write, and refuses
//! remote (`R`), CAN FD (`##`) and 29-bit frames with their reason.

use std::fmt;
use std::io::{self, BufRead, Write};
use std::string::String;

use crate::wire::{Frame, MAX_DLC};

/// One line of a log.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LogRecord {
    /// Receive time, microseconds since the Unix epoch (or since any origin the writer chose).
    pub timestamp_us: u64,
    /// Interface name (`vcan0`).
    pub interface: String,
    /// The frame.
    pub frame: Frame,
}

/// Why a log line was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CandumpError {
    /// The line is not `(time) interface frame`.
    Syntax,
    /// The timestamp is not `seconds.micros`.
    Timestamp,
    /// The identifier is not hex or not 11-bit.
    Id,
    /// The data is not hex byte pairs, or more than 8 bytes.
    Data,
    /// A remote, CAN FD or 29-bit frame, which this bus does not use.
    Unsupported,
}

impl fmt::Display for CandumpError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            CandumpError::Syntax => "not a candump -l line",
            CandumpError::Timestamp => "bad timestamp",
            CandumpError::Id => "bad 11-bit identifier",
            CandumpError::Data => "bad data bytes",
            CandumpError::Unsupported => "remote, CAN FD or 29-bit frame",
        })
    }
}

impl std::error::Error for CandumpError {}

/// Writes one frame as a `candump -l` line (with its newline).
pub fn write_record(
    out: &mut impl Write,
    timestamp_us: u64,
    interface: &str,
    frame: &Frame,
) -> io::Result<()> {
    write!(
        out,
        "({}.{:06}) {} {:03X}#",
        timestamp_us / 1_000_000,
        timestamp_us % 1_000_000,
        interface,
        frame.id()
    )?;
    for byte in frame.data() {
        write!(out, "{byte:02X}")?;
    }
    writeln!(out)
}

fn hex_byte(pair: &[u8]) -> Option<u8> {
    let text = std::str::from_utf8(pair).ok()?;
    u8::from_str_radix(text, 16).ok()
}

/// Reads one `candump -l` line (trailing newline allowed).
pub fn parse_record(line: &str) -> Result<LogRecord, CandumpError> {
    let line = line.trim_end_matches(['\n', '\r']);
    let rest = line.strip_prefix('(').ok_or(CandumpError::Syntax)?;
    let (time, rest) = rest.split_once(')').ok_or(CandumpError::Syntax)?;
    let mut parts = rest.split_ascii_whitespace();
    let (Some(interface), Some(frame), None) = (parts.next(), parts.next(), parts.next()) else {
        return Err(CandumpError::Syntax);
    };
    let (seconds, micros) = time.split_once('.').ok_or(CandumpError::Timestamp)?;
    if micros.len() != 6
        || seconds.is_empty()
        || !seconds.bytes().all(|b| b.is_ascii_digit())
        || !micros.bytes().all(|b| b.is_ascii_digit())
    {
        return Err(CandumpError::Timestamp);
    }
    let seconds: u64 = seconds.parse().map_err(|_| CandumpError::Timestamp)?;
    let micros: u64 = micros.parse().map_err(|_| CandumpError::Timestamp)?;
    let timestamp_us = seconds
        .checked_mul(1_000_000)
        .and_then(|t| t.checked_add(micros))
        .ok_or(CandumpError::Timestamp)?;

    let (id, data) = frame.split_once('#').ok_or(CandumpError::Syntax)?;
    if data.starts_with('#') || data.starts_with(['R', 'r']) || id.len() == 8 {
        return Err(CandumpError::Unsupported);
    }
    if id.len() != 3 || !id.bytes().all(|b| b.is_ascii_hexdigit()) {
        return Err(CandumpError::Id);
    }
    let id = u16::from_str_radix(id, 16).map_err(|_| CandumpError::Id)?;
    let digits: std::vec::Vec<u8> = data.bytes().filter(|b| *b != b'.').collect();
    if digits.len() % 2 != 0 || digits.len() > 2 * MAX_DLC {
        return Err(CandumpError::Data);
    }
    let mut bytes = [0u8; MAX_DLC];
    for (slot, pair) in bytes.iter_mut().zip(digits.chunks_exact(2)) {
        *slot = hex_byte(pair).ok_or(CandumpError::Data)?;
    }
    let frame = Frame::new(id, bytes.get(..digits.len() / 2).unwrap_or(&[]))
        .map_err(|_| CandumpError::Id)?;
    Ok(LogRecord {
        timestamp_us,
        interface: interface.into(),
        frame,
    })
}

/// Writes frames to a log as they pass.
#[derive(Debug)]
pub struct CandumpWriter<W: Write> {
    out: W,
    interface: String,
}

impl<W: Write> CandumpWriter<W> {
    /// A writer that names `interface` on every line.
    pub fn new(out: W, interface: &str) -> Self {
        CandumpWriter {
            out,
            interface: interface.into(),
        }
    }

    /// Logs `frame` at `timestamp_us`.
    pub fn write(&mut self, timestamp_us: u64, frame: &Frame) -> io::Result<()> {
        write_record(&mut self.out, timestamp_us, &self.interface, frame)
    }

    /// Flushes and returns the output.
    pub fn finish(mut self) -> io::Result<W> {
        self.out.flush()?;
        Ok(self.out)
    }
}

/// Reads a log line by line: each item is a record or the line's error (blank lines skipped).
pub fn read_log<R: BufRead>(
    input: R,
) -> impl Iterator<Item = io::Result<Result<LogRecord, CandumpError>>> {
    input.lines().filter_map(|line| match line {
        Ok(line) if line.trim().is_empty() => None,
        Ok(line) => Some(Ok(parse_record(&line))),
        Err(error) => Some(Err(error)),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cycle::encode_commands;
    use std::vec::Vec;

    #[test]
    fn writes_the_candump_line_format() {
        let mut out = Vec::new();
        let frame = Frame::new(0x123, &[0xDE, 0xAD, 0xBE, 0xEF]).unwrap();
        write_record(&mut out, 1_700_000_000_000_000, "vcan0", &frame).unwrap();
        write_record(&mut out, 1_500_042, "vcan0", &Frame::new(0x7, &[]).unwrap()).unwrap();
        assert_eq!(
            std::str::from_utf8(&out).unwrap(),
            "(1700000000.000000) vcan0 123#DEADBEEF\n(1.500042) vcan0 007#\n"
        );
    }

    #[test]
    fn a_cycle_survives_a_round_trip_through_a_log() {
        let frames = encode_commands(&[0.123; 24], 200);
        let mut writer = CandumpWriter::new(Vec::new(), "vcan0");
        for (index, frame) in frames.iter().enumerate() {
            writer
                .write(1_700_000_000_000_000 + index as u64 * 10_000, frame)
                .unwrap();
        }
        let log = writer.finish().unwrap();
        let records: Vec<LogRecord> = read_log(log.as_slice())
            .map(|r| r.unwrap().unwrap())
            .collect();
        assert_eq!(records.len(), 8);
        for (index, (record, frame)) in records.iter().zip(&frames).enumerate() {
            assert_eq!(&record.frame, frame);
            assert_eq!(record.interface, "vcan0");
            assert_eq!(
                record.timestamp_us,
                1_700_000_000_000_000 + index as u64 * 10_000
            );
        }
    }

    #[test]
    fn reads_what_candump_writes_and_refuses_the_rest() {
        let record = parse_record("(1700000000.123456) can0 12c#07.64.df.73\n").unwrap();
        assert_eq!(
            record.frame,
            Frame::new(0x12C, &[0x07, 0x64, 0xDF, 0x73]).unwrap()
        );
        assert_eq!(record.timestamp_us, 1_700_000_000_123_456);
        assert_eq!(
            parse_record("(1.000000) vcan0 123#R"),
            Err(CandumpError::Unsupported)
        );
        assert_eq!(
            parse_record("(1.000000) vcan0 123##1AA"),
            Err(CandumpError::Unsupported)
        );
        assert_eq!(
            parse_record("(1.000000) vcan0 12345678#00"),
            Err(CandumpError::Unsupported)
        );
        assert_eq!(
            parse_record("(1.000000) vcan0 823#00"),
            Err(CandumpError::Id)
        );
        assert_eq!(
            parse_record("(1.000000) vcan0 123#0"),
            Err(CandumpError::Data)
        );
        assert_eq!(
            parse_record("(1.000000) vcan0 123#000000000000000000"),
            Err(CandumpError::Data)
        );
        assert_eq!(
            parse_record("(1.00000) vcan0 123#00"),
            Err(CandumpError::Timestamp)
        );
        assert_eq!(
            parse_record("1.000000 vcan0 123#00"),
            Err(CandumpError::Syntax)
        );
        assert_eq!(parse_record("(1.000000) vcan0"), Err(CandumpError::Syntax));
        assert_eq!(
            parse_record("(1.000000) vcan0 123#zz"),
            Err(CandumpError::Data)
        );
    }
}
