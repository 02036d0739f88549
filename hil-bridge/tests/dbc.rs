//! The checked-in DBC file against the Rust message table: regenerated text must match, and
//! the file, parsed here on its own, must decode frames exactly as the Rust codec does.
//!
//! `UPDATE_DBC=1 cargo test -p hil-bridge --features std --test dbc` rewrites the file.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use std::collections::HashMap;
use std::path::PathBuf;

use hil_bridge::inject::Rng;
use hil_bridge::wire::{Frame, SignalKind, MESSAGES};

fn dbc_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("ftc-bus.dbc")
}

#[test]
fn checked_in_dbc_is_the_generated_one() {
    let generated = hil_bridge::dbc::generate();
    if std::env::var_os("UPDATE_DBC").is_some() {
        std::fs::write(dbc_path(), &generated).unwrap();
    }
    let on_disk =
        std::fs::read_to_string(dbc_path()).expect("ftc-bus.dbc (UPDATE_DBC=1 writes it)");
    assert!(
        on_disk == generated,
        "ftc-bus.dbc is out of date: run with UPDATE_DBC=1"
    );
}

#[derive(Debug)]
struct DbcSignal {
    start: u32,
    len: u32,
    big_endian: bool,
    signed: bool,
    factor: f64,
    offset: f64,
    unit: String,
}

#[derive(Debug)]
struct DbcMessage {
    name: String,
    dlc: usize,
    transmitter: String,
    signals: Vec<(String, DbcSignal)>,
}

/// A small DBC reader: `BO_`, `SG_` and `SIG_VALTYPE_` lines, which is all this file uses.
fn parse(text: &str) -> (HashMap<u32, DbcMessage>, Vec<(u32, String)>) {
    let mut messages = HashMap::new();
    let mut floats = Vec::new();
    let mut current = None;
    for line in text.lines() {
        let line = line.trim();
        if let Some(rest) = line.strip_prefix("BO_ ") {
            // BO_ 300 ACT_CMD_0: 8 FCC
            let mut parts = rest.split_whitespace();
            let id: u32 = parts.next().unwrap().parse().unwrap();
            let name = parts.next().unwrap().trim_end_matches(':').to_string();
            let dlc = parts.next().unwrap().parse().unwrap();
            let transmitter = parts.next().unwrap().to_string();
            messages.insert(
                id,
                DbcMessage {
                    name,
                    dlc,
                    transmitter,
                    signals: Vec::new(),
                },
            );
            current = Some(id);
        } else if let Some(rest) = line.strip_prefix("SG_ ") {
            // SG_ name : 23|16@0- (3e-5,0) [min|max] "rad" ACE1
            let (name, rest) = rest.split_once(" : ").unwrap();
            let (layout, rest) = rest.split_once(' ').unwrap();
            let (start, rest_layout) = layout.split_once('|').unwrap();
            let (len, order) = rest_layout.split_once('@').unwrap();
            let scaling = rest.split_once('(').unwrap().1.split_once(')').unwrap().0;
            let (factor, offset) = scaling.split_once(',').unwrap();
            let unit = rest.split('"').nth(1).unwrap().to_string();
            let signal = DbcSignal {
                start: start.parse().unwrap(),
                len: len.parse().unwrap(),
                big_endian: order.starts_with('0'),
                signed: order.ends_with('-'),
                factor: factor.parse().unwrap(),
                offset: offset.parse().unwrap(),
                unit,
            };
            messages
                .get_mut(&current.unwrap())
                .unwrap()
                .signals
                .push((name.trim().to_string(), signal));
        } else if let Some(rest) = line.strip_prefix("SIG_VALTYPE_ ") {
            let mut parts = rest.split_whitespace();
            let id = parts.next().unwrap().parse().unwrap();
            floats.push((id, parts.next().unwrap().to_string()));
        }
    }
    (messages, floats)
}

/// Reads a Motorola (big-endian) signal the way DBC tools do: from the start bit (the MSB),
/// walking down each byte and on to bit 7 of the next.
fn motorola_raw(data: &[u8; 8], start: u32, len: u32) -> u64 {
    let mut position = start;
    let mut value = 0u64;
    for _ in 0..len {
        let bit = (data[(position / 8) as usize] >> (position % 8)) & 1;
        value = (value << 1) | u64::from(bit);
        position = if position % 8 == 0 {
            position + 15
        } else {
            position - 1
        };
    }
    value
}

#[test]
fn dbc_frames_and_signals_equal_the_rust_table() {
    let text = std::fs::read_to_string(dbc_path()).unwrap();
    let (messages, floats) = parse(&text);
    assert_eq!(messages.len(), MESSAGES.len());
    for spec in &MESSAGES {
        let dbc = &messages[&u32::from(spec.id)];
        assert_eq!(dbc.name, spec.name);
        assert_eq!(dbc.dlc, 8);
        assert_eq!(dbc.transmitter, spec.producer.name());
        assert_eq!(dbc.signals.len(), spec.signals.len(), "{}", spec.name);
        for (signal, (name, dbc_signal)) in spec.signals.iter().zip(&dbc.signals) {
            let at = format!("{}.{}", spec.name, signal.name);
            assert_eq!(name, signal.name, "{at}");
            assert!(dbc_signal.big_endian, "{at}");
            assert_eq!(dbc_signal.len, u32::from(signal.bits), "{at}");
            assert_eq!(dbc_signal.signed, signal.kind == SignalKind::Signed, "{at}");
            // The DBC's decimal text must give back the Rust f32 constants exactly.
            assert_eq!(dbc_signal.factor as f32, signal.factor, "{at}");
            assert_eq!(dbc_signal.offset as f32, signal.offset, "{at}");
            assert_eq!(dbc_signal.unit, signal.unit, "{at}");
            let is_float = floats.contains(&(u32::from(spec.id), signal.name.to_string()));
            assert_eq!(is_float, signal.kind == SignalKind::Float, "{at}");
        }
    }
}

#[test]
fn dbc_decodes_random_frames_as_the_rust_codec_does() {
    let text = std::fs::read_to_string(dbc_path()).unwrap();
    let (messages, _) = parse(&text);
    let mut rng = Rng::new(2024);
    for _ in 0..2000 {
        let spec = &MESSAGES[rng.below(MESSAGES.len() as u32) as usize];
        let mut data = [0u8; 8];
        for byte in &mut data {
            *byte = rng.next_u32() as u8;
        }
        let frame = Frame::new(spec.id, &data).unwrap();
        let dbc = &messages[&u32::from(spec.id)];
        for (signal, (_, dbc_signal)) in spec.signals.iter().zip(&dbc.signals) {
            let rust_raw = signal.extract(frame.raw_data()).unwrap();
            let dbc_raw = motorola_raw(&data, dbc_signal.start, dbc_signal.len);
            assert_eq!(dbc_raw, rust_raw, "{}.{}", spec.name, signal.name);
            if signal.kind == SignalKind::Signed {
                // Physical values agree too (0x8000 is the codec's "no value", DBC tools show
                // it as the range's low end).
                let raw = rust_raw as u16 as i16;
                if raw != i16::MIN {
                    let rust = signal.scaling().decode(raw) as f64;
                    let dbc_value = f64::from(raw) * dbc_signal.factor + dbc_signal.offset;
                    assert!((rust - dbc_value).abs() <= 1e-6 * dbc_value.abs().max(1.0));
                }
            }
        }
    }
}
