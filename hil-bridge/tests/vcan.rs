//! The bus over a real SocketCAN interface (`vcan0`): a full command cycle sent and received
//! bit-exactly on a second socket, frames injected with can-utils' `cansend` counted and
//! rejected, and the round-trip latency of 2,000 frames.
//!
//! These tests need a kernel with CAN_RAW and VCAN, so they are ignored by default. Run them
//! through `hil-bridge/vcan-vm/vcan-tests.sh`, which boots a QEMU guest with Debian's kernel
//! when this machine's kernel has no CAN (or runs them directly when it has `vcan0`), and
//! passes `--ignored`. `FTC_VCAN` names the interface (default `vcan0`).
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::indexing_slicing,
    clippy::panic
)]

use std::process::Command;
use std::time::{Duration, Instant};

use hil_bridge::transport::socketcan::SocketCanTransport;
use hil_bridge::wire::{Body, Repr};
use hil_bridge::{encode_commands, CommandAssembler, Frame};

fn interface() -> String {
    std::env::var("FTC_VCAN").unwrap_or_else(|_| "vcan0".into())
}

fn open_pair() -> (SocketCanTransport, SocketCanTransport) {
    let name = interface();
    let tx = SocketCanTransport::open(&name).unwrap_or_else(|e| panic!("open {name}: {e}"));
    let rx = SocketCanTransport::open(&name).unwrap();
    (tx, rx)
}

fn receive(rx: &mut SocketCanTransport, count: usize) -> Vec<Frame> {
    let mut frames = Vec::new();
    while frames.len() < count {
        match rx.receive_within(Duration::from_secs(2)).unwrap() {
            Some(frame) => frames.push(frame),
            None => break,
        }
    }
    frames
}

#[test]
#[ignore = "needs vcan0: run hil-bridge/vcan-vm/vcan-tests.sh"]
fn a_command_cycle_crosses_vcan_bit_exactly() {
    let (mut tx, mut rx) = open_pair();
    let mut commands = [0.0f32; 24];
    for (index, command) in commands.iter_mut().enumerate() {
        *command = (index as f32 - 12.0) * 0.031_7;
    }
    commands[5] = f32::NAN;
    let frames = encode_commands(&commands, 0xFF);
    for frame in &frames {
        tx.transmit_within(frame, Duration::from_millis(100))
            .unwrap();
    }
    let got = receive(&mut rx, frames.len());
    assert_eq!(got.as_slice(), &frames, "frames differ after vcan");
    let mut assembler = CommandAssembler::new(3);
    for frame in &got {
        assembler.accept(frame).unwrap();
    }
    let cycle = assembler.finish_cycle();
    assert!(cycle.missing.is_empty());
    // Bit-exact: the received values are the decoded values of the frames that were sent.
    for (frame, received) in frames.iter().zip(&got) {
        let (Body::Short3(a), Body::Short3(b)) = (
            Repr::parse(frame).unwrap().body,
            Repr::parse(received).unwrap().body,
        ) else {
            panic!("not a command frame");
        };
        assert_eq!(a, b);
    }
    assert!(cycle.commands[5].is_nan());
    assert_eq!(
        cycle.commands[0].to_bits(),
        hil_bridge::wire::scaling::SURFACE
            .decode(hil_bridge::wire::scaling::SURFACE.encode(commands[0]))
            .to_bits()
    );
    println!(
        "vcan: 8 command frames sent and received bit-exactly on {}",
        interface()
    );
}

#[test]
#[ignore = "needs vcan0 and can-utils: run hil-bridge/vcan-vm/vcan-tests.sh"]
fn frames_injected_with_cansend_are_counted_and_rejected() {
    if Command::new("cansend").arg("--help").output().is_err() {
        println!("vcan: cansend not installed (apt-get install can-utils); injection test skipped");
        return;
    }
    let (_tx, mut rx) = open_pair();
    let valid = encode_commands(&[0.1; 24], 1)[0];
    let hex = |frame: &Frame| {
        frame
            .data()
            .iter()
            .map(|b| format!("{b:02X}"))
            .collect::<String>()
    };
    let injected = [
        format!("{:03X}#{}", valid.id(), hex(&valid)),
        // The same frame again: repeated message code.
        format!("{:03X}#{}", valid.id(), hex(&valid)),
        // Malformed length: five bytes.
        format!("{:03X}#{}", valid.id(), &hex(&valid)[..10]),
        // Unknown identifier.
        format!("7FF#{}", hex(&valid)),
    ];
    for line in &injected {
        let status = Command::new("cansend")
            .arg(interface())
            .arg(line)
            .status()
            .unwrap();
        assert!(status.success(), "cansend {line}");
    }
    let got = receive(&mut rx, injected.len());
    assert_eq!(got.len(), injected.len());
    let mut assembler = CommandAssembler::new(3);
    let results: Vec<_> = got.iter().map(|frame| assembler.accept(frame)).collect();
    assert!(results[0].is_ok());
    let rejected = assembler.rejected();
    assert_eq!(
        (rejected.repeated, rejected.length, rejected.unknown_id),
        (1, 1, 1),
        "{rejected:?}"
    );
    println!("vcan: cansend injected {injected:?}; rejected {rejected:?}");
}

#[test]
#[ignore = "needs vcan0: run hil-bridge/vcan-vm/vcan-tests.sh"]
fn round_trip_latency_of_2000_frames() {
    let (mut fcc, mut aircraft) = open_pair();
    const FRAMES: usize = 2000;
    let echo = std::thread::spawn(move || {
        let mut echoed = 0;
        while echoed < FRAMES {
            match aircraft.receive_within(Duration::from_secs(2)).unwrap() {
                Some(frame) => {
                    let reply = frame.with_id(frame.id() + 10).unwrap();
                    aircraft
                        .transmit_within(&reply, Duration::from_millis(100))
                        .unwrap();
                    echoed += 1;
                }
                None => break,
            }
        }
        echoed
    });
    let mut round_trips = Vec::with_capacity(FRAMES);
    let start = Instant::now();
    for index in 0..FRAMES {
        let frame = encode_commands(&[0.0; 24], index as u8)[index % 8];
        let sent = Instant::now();
        fcc.transmit_within(&frame, Duration::from_millis(100))
            .unwrap();
        let reply = fcc
            .receive_within(Duration::from_secs(2))
            .unwrap()
            .expect("echo");
        round_trips.push(sent.elapsed());
        assert_eq!(reply.id(), frame.id() + 10);
        assert_eq!(reply.data(), frame.data());
    }
    let total = start.elapsed();
    assert_eq!(echo.join().unwrap(), FRAMES);
    round_trips.sort();
    let p = |q: f64| round_trips[((FRAMES as f64 - 1.0) * q).round() as usize];
    println!(
        "vcan: {FRAMES} round trips in {:.1} ms: p50 {:.1} µs, p99 {:.1} µs, max {:.1} µs",
        total.as_secs_f64() * 1e3,
        p(0.5).as_secs_f64() * 1e6,
        p(0.99).as_secs_f64() * 1e6,
        round_trips[FRAMES - 1].as_secs_f64() * 1e6
    );
}
