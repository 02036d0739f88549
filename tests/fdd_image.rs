//! The FDD configuration travels from the user's TOML file to the no_std core as a flashed
//! image would: parse on the host, encode, decode and validate on the "target", and the system
//! built from the decoded image behaves exactly like the one built from the file.

use fcc::fdd::{FddConfig, FddSystem};
use fcc::inputs::INPUT_COUNT;
use fcc::time::Instant;
use ftc_scenario::fdd_file::FddFile;

const FILE: &str = include_str!("../examples/fdd/two_channels.toml");
const RECORDING: &str = include_str!("../examples/fdd/stuck_aileron.csv");

#[test]
fn toml_to_image_to_core_is_lossless_and_runs_identically() {
    let from_file = FddFile::parse(FILE, "two_channels.toml")
        .unwrap()
        .to_config("two_channels.toml")
        .unwrap();
    let mut image = [0u8; fcc::fdd::config::MAX_IMAGE_BYTES];
    let length = from_file.write_image(&mut image).unwrap();
    let flashed = FddConfig::read_image(&image[..length]).unwrap();
    assert_eq!(flashed, from_file);

    let mut host = FddSystem::new(&from_file).unwrap();
    let mut target = FddSystem::new(&flashed).unwrap();
    for (k, line) in RECORDING.lines().skip(1).enumerate() {
        let values: Vec<f32> = line.split(',').map(|v| v.parse().unwrap()).collect();
        let mut positions = [0f32; INPUT_COUNT];
        let mut commands = [0f32; INPUT_COUNT];
        for (n, channel) in from_file.channels.iter().enumerate() {
            commands[channel.input.index()] = values[1 + 2 * n];
            positions[channel.input.index()] = values[2 + 2 * n];
        }
        let now = Instant::of_step(k as u64, 10_000);
        let a = host.observe(now, &positions).to_vec();
        let b = target.observe(now, &positions).to_vec();
        assert_eq!(a, b, "sample {k}");
        host.commit(&commands);
        target.commit(&commands);
    }
    let aileron = host.status()[0];
    assert!(aileron.t_detected.is_some() && aileron.identified.is_some());
}

#[test]
fn a_corrupted_image_never_reaches_the_core() {
    let config = FddConfig::standard(0.01);
    let mut image = [0u8; fcc::fdd::config::MAX_IMAGE_BYTES];
    let length = config.write_image(&mut image).unwrap();
    // Every single-bit flip anywhere in the image is caught by the checksum or the header.
    for byte in 0..length {
        for bit in 0..8 {
            let mut corrupt = image[..length].to_vec();
            corrupt[byte] ^= 1 << bit;
            assert!(
                FddConfig::read_image(&corrupt).is_err(),
                "flip {byte}:{bit} accepted"
            );
        }
    }
}
