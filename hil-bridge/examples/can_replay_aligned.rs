//! The replay CAN frames alone cannot refuse, sent as an attacker on the bus would send it,
//! for the vcan guest check of `scripts/hil-vcan.sh`.
//!
//! It listens on a SocketCAN interface during a lockstep HIL session and keeps, per end and
//! message code, the last burst that end sent. After START seconds, for COUNT cycles each
//! way, it answers each end's cycle with the other end's burst of the same code from 256
//! cycles before, in the instant when only the partner's genuine frames are expected:
//! - on the FCC's first command frame of cycle c (id 300), the aircraft's frames of cycle c + 1;
//! - on the aircraft's first position frame of cycle c (id 310), the FCC's frames of cycle c.
//!
//! Every replayed frame carries exactly the code its receiver waits for. Without a session key
//! the first of two such frames is taken for the cycle's data; with one, only the frames the
//! cycle's authenticator verifies are (docs/bus.md, "Cycle authentication on CAN").
//!
//! `cargo run --release -p hil-bridge --features socketcan,runtime --example can_replay_aligned --
//! IFACE START_S COUNT TIMEOUT_S`; prints what it replayed, exits 0, or 2 on bad arguments.

use std::collections::HashMap;
use std::time::{Duration, Instant};

use embedded_can::nb::Can;
use hil_bridge::runtime::gate::{AUTH_ID_AIRCRAFT, AUTH_ID_FCC};
use hil_bridge::transport::socketcan::SocketCanTransport;
use hil_bridge::wire::{Frame, Message, Node, Repr};

const FIRST_COMMAND: u16 = 300;
const FIRST_POSITION: u16 = 310;
const LAP: u64 = 256;

#[derive(Clone, Copy, PartialEq, Eq, Hash)]
enum End {
    Fcc,
    Aircraft,
}

/// The sender and message code of a frame of the session, if it is one.
fn origin(frame: &Frame) -> Option<(End, u8)> {
    match frame.id() {
        AUTH_ID_FCC => return Some((End::Fcc, frame.raw_data()[0])),
        AUTH_ID_AIRCRAFT => return Some((End::Aircraft, frame.raw_data()[0])),
        _ => {}
    }
    let repr = Repr::parse(frame).ok()?;
    let end = match Message::from_id(frame.id())?.spec().producer {
        Node::Fcc => End::Fcc,
        _ => End::Aircraft,
    };
    Some((end, repr.counter))
}

struct Burst {
    cycle: u64,
    frames: Vec<Frame>,
}

fn main() -> std::process::ExitCode {
    let args: Vec<String> = std::env::args().collect();
    let parsed = match args.as_slice() {
        [_, iface, start, count, timeout] => start
            .parse::<f64>()
            .ok()
            .zip(count.parse::<u64>().ok())
            .zip(timeout.parse::<f64>().ok())
            .map(|((start, count), timeout)| (iface.clone(), start, count, timeout)),
        _ => None,
    };
    let Some((iface, start_s, count, timeout_s)) = parsed else {
        eprintln!("usage: can_replay_aligned IFACE START_S COUNT TIMEOUT_S");
        return std::process::ExitCode::from(2);
    };
    let mut bus = match SocketCanTransport::open(&iface) {
        Ok(bus) => bus,
        Err(e) => {
            eprintln!("can_replay_aligned: cannot open {iface}: {e}");
            return std::process::ExitCode::from(2);
        }
    };
    let began = Instant::now();
    let mut bursts: HashMap<(End, u8), Burst> = HashMap::new();
    let mut cycle = 0u64;
    let (mut attacks, mut replayed) = (0u64, 0u64);
    while began.elapsed() < Duration::from_secs_f64(timeout_s) && attacks < 2 * count {
        let Ok(Some(frame)) = bus.receive_within(Duration::from_millis(200)) else {
            continue;
        };
        let Some((end, code)) = origin(&frame) else {
            continue;
        };
        if frame.id() == FIRST_COMMAND {
            cycle += 1;
        }
        let burst = bursts.entry((end, code)).or_insert(Burst {
            cycle,
            frames: Vec::new(),
        });
        if burst.cycle != cycle && matches!(frame.id(), FIRST_COMMAND | FIRST_POSITION) {
            *burst = Burst {
                cycle,
                frames: Vec::new(),
            };
        }
        burst.frames.push(frame);
        if began.elapsed() < Duration::from_secs_f64(start_s) {
            continue;
        }
        let (victim, wanted) = match frame.id() {
            FIRST_COMMAND => (End::Aircraft, code.wrapping_add(1)),
            FIRST_POSITION => (End::Fcc, code),
            _ => continue,
        };
        let Some(old) = bursts.get(&(victim, wanted)) else {
            continue;
        };
        if cycle.saturating_sub(old.cycle) < LAP - 1 {
            continue;
        }
        for frame in &old.frames {
            let _ = bus.transmit(frame);
        }
        replayed += old.frames.len() as u64;
        attacks += 1;
    }
    println!("replayed {replayed} frames in {attacks} bursts aligned on the message code");
    std::process::ExitCode::SUCCESS
}
