//! Bus load of one cycle of the message table, with worst-case bit stuffing.
//!
//! A classic CAN data frame with an 11-bit identifier and `s` data bytes is, in the worst case,
//!
//! ```text
//! bits(s) = 8s + 47 + floor((34 + 8s − 1) / 4)
//! ```
//!
//! (Davis, Burns, Bril, Lukkien, "Controller Area Network (CAN) schedulability analysis:
//! Refuted, revisited and revised", Real-Time Systems 35, 2007, eq. 1 with g = 34). The 34 + 8s
//! bits from the start-of-frame to the end of the CRC are subject to stuffing, one stuff bit
//! after every four bits at worst after the first; 13 bits are not (CRC delimiter, ACK slot and
//! delimiter, 7-bit end-of-frame, and the 3-bit intermission before the next frame may start).
//! Formulas that leave the intermission out give 44 + 8s + ...; it occupies the bus all the
//! same, so it is counted here. For s = 8: 135 bits.
//!
//! Every message of [`MESSAGES`] is sent once a cycle, heartbeats and the round-robin monitor
//! frames included, so the figure is the load of every cycle, not an average.

use super::frame::MAX_DLC;
use super::table::{MessageClass, CLASS_COUNT, MESSAGES};

/// Worst-case length in bits of a data frame with an 11-bit identifier and `dlc` data bytes,
/// intermission included.
pub const fn worst_case_frame_bits(dlc: usize) -> u32 {
    let dlc = if dlc > MAX_DLC { MAX_DLC } else { dlc } as u32;
    8 * dlc + 47 + (34 + 8 * dlc - 1) / 4
}

/// Bus load of one message class.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClassLoad {
    /// The class.
    pub class: MessageClass,
    /// Frames of the class per cycle.
    pub frames_per_cycle: u32,
    /// Worst-case bits of the class per cycle.
    pub bits_per_cycle: u32,
    /// Worst-case bits per second at the cycle rate.
    pub bits_per_second: u64,
    /// Fraction of the bit rate (0.5 = 50 %).
    pub fraction: f64,
}

/// Bus load of a whole cycle, per class and in total.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BusLoad {
    /// Cycle rate (Hz).
    pub rate_hz: u32,
    /// Bit rate (bit/s).
    pub bitrate: u32,
    /// Per class, in [`MessageClass::ALL`] order.
    pub classes: [ClassLoad; CLASS_COUNT],
    /// Frames per cycle.
    pub frames_per_cycle: u32,
    /// Worst-case bits per second.
    pub bits_per_second: u64,
    /// Fraction of the bit rate.
    pub fraction: f64,
}

/// Worst-case load of the message table sent once per cycle at `rate_hz` on a bus of
/// `bitrate` bit/s. A zero bit rate gives an infinite fraction.
pub fn bus_load(rate_hz: u32, bitrate: u32) -> BusLoad {
    let fraction_of = |bits: u64| {
        if bitrate == 0 {
            f64::INFINITY
        } else {
            bits as f64 / f64::from(bitrate)
        }
    };
    let classes = MessageClass::ALL.map(|class| {
        let (frames, bits) = MESSAGES.iter().filter(|spec| spec.class == class).fold(
            (0u32, 0u32),
            |(frames, bits), _| {
                (
                    frames.saturating_add(1),
                    bits.saturating_add(worst_case_frame_bits(MAX_DLC)),
                )
            },
        );
        let bits_per_second = u64::from(bits).saturating_mul(u64::from(rate_hz));
        ClassLoad {
            class,
            frames_per_cycle: frames,
            bits_per_cycle: bits,
            bits_per_second,
            fraction: fraction_of(bits_per_second),
        }
    });
    let frames_per_cycle = classes.iter().map(|c| c.frames_per_cycle).sum();
    let bits_per_second = classes.iter().map(|c| c.bits_per_second).sum();
    BusLoad {
        rate_hz,
        bitrate,
        classes,
        frames_per_cycle,
        bits_per_second,
        fraction: fraction_of(bits_per_second),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_lengths_by_hand() {
        // s = 8: 64 + 47 + floor(97 / 4) = 111 + 24 = 135.
        assert_eq!(worst_case_frame_bits(8), 135);
        // s = 0: 47 + floor(33 / 4) = 55.
        assert_eq!(worst_case_frame_bits(0), 55);
        // s = 4: 32 + 47 + floor(65 / 4) = 95.
        assert_eq!(worst_case_frame_bits(4), 95);
        assert_eq!(worst_case_frame_bits(9), 135);
    }

    #[test]
    fn the_whole_bus_stays_under_half_of_1_mbit_at_100_hz() {
        let load = bus_load(100, 1_000_000);
        let frames: [u32; CLASS_COUNT] = load.classes.map(|c| c.frames_per_cycle);
        // commands, feedback, sensors, cockpit, status, monitor, heartbeats
        assert_eq!(frames, [8, 8, 6, 3, 2, 3, 7]);
        assert_eq!(load.frames_per_cycle, 37);
        // 37 frames × 135 bits × 100 Hz = 499 500 bit/s.
        assert_eq!(load.bits_per_second, 499_500);
        assert!((load.fraction - 0.4995).abs() < 1e-12);
        assert!(load.fraction <= 0.5);
        assert!((load.classes[0].fraction - 0.108).abs() < 1e-12);
        // The budget is spent: one more frame a cycle would not fit (38 × 135 × 100 = 513 000).
        assert!(f64::from(38 * worst_case_frame_bits(8) * 100) / 1e6 > 0.5);
    }

    #[test]
    fn canaerospace_short2_packing_would_not_fit() {
        let bits = |frames: u64| u64::from(worst_case_frame_bits(8)) * frames * 100;
        // SHORT2 throughout: 12 command + 12 position + 8 sensor (16 values, two a frame)
        // + 2 status + 6 heartbeat frames = 40 frames, 54 %.
        assert_eq!(bits(12 + 12 + 8 + 2 + 6), 540_000);
        // SHORT2 for the actuators only, sensors packed as now: 38 frames, 51.3 %.
        assert_eq!(bits(12 + 12 + 6 + 2 + 6), 513_000);
        assert!(bits(38) as f64 / 1e6 > 0.5);
    }
}
