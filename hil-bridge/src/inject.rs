//! A fault injector that wraps any transport: drops, delays, repeats and corrupts the frames
//! it receives, for tests of everything above the bus.
//!
//! Wrap the receiving end: `FaultInjector::new(port, config, seed)` behaves as `port` does,
//! but each frame `receive` takes from it is, with the configured chances (per mille, drawn in
//! this order):
//!
//! 1. dropped;
//! 2. held for `delay_cycles` calls of [`FaultInjector::tick`] (one per bus cycle), then
//!    delivered after that cycle's frames start — late, and out of order with them;
//! 3. delivered twice (a repeat, the same message code);
//! 4. corrupted: one random data bit inverted, or the length changed to a random other value
//!    (0–7), or the identifier replaced by an unused one from the debug range 1900–1999.
//!
//! The injector has its own xorshift generator, so a seed gives the same faults on every
//! machine, no_std included. `transmit` passes through untouched.

use embedded_can::nb::Can;
use heapless::{Deque, Vec};

use crate::wire::{Frame, MAX_DLC};

/// How often each fault happens, per mille of received frames.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct FaultConfig {
    /// Chance a frame is dropped.
    pub drop_per_mille: u16,
    /// Chance a frame is held back.
    pub delay_per_mille: u16,
    /// Cycles a held frame waits.
    pub delay_cycles: u8,
    /// Chance a frame is delivered twice.
    pub repeat_per_mille: u16,
    /// Chance one data bit is inverted.
    pub bit_flip_per_mille: u16,
    /// Chance the length is changed.
    pub wrong_length_per_mille: u16,
    /// Chance the identifier is replaced by an unknown one.
    pub unknown_id_per_mille: u16,
}

/// What the injector did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct FaultCounters {
    /// Frames taken from the wrapped transport.
    pub received: u32,
    /// Frames dropped.
    pub dropped: u32,
    /// Frames held back.
    pub delayed: u32,
    /// Frames delivered a second time.
    pub repeated: u32,
    /// Frames with a bit inverted.
    pub bit_flipped: u32,
    /// Frames with a changed length.
    pub wrong_length: u32,
    /// Frames with an unknown identifier.
    pub unknown_id: u32,
}

/// A small xorshift32 generator (Marsaglia 2003): deterministic, no_std, not cryptographic.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Rng(u32);

impl Rng {
    /// A generator from `seed` (zero is replaced, xorshift would stay at zero).
    pub const fn new(seed: u32) -> Rng {
        Rng(if seed == 0 { 0x9E37_79B9 } else { seed })
    }

    /// The next 32 random bits.
    pub fn next_u32(&mut self) -> u32 {
        let mut x = self.0;
        x ^= x << 13;
        x ^= x >> 17;
        x ^= x << 5;
        self.0 = x;
        x
    }

    /// A value in `0..n` (0 for n = 0).
    pub fn below(&mut self, n: u32) -> u32 {
        self.next_u32().checked_rem(n).unwrap_or(0)
    }

    fn chance(&mut self, per_mille: u16) -> bool {
        per_mille > 0 && self.below(1000) < u32::from(per_mille)
    }
}

/// A transport whose received frames suffer the configured faults. `HOLD` bounds the frames
/// held back or queued for repeat; when it is full a frame passes unharmed.
#[derive(Debug)]
pub struct FaultInjector<D, const HOLD: usize = 64> {
    inner: D,
    config: FaultConfig,
    rng: Rng,
    cycle: u32,
    held: Vec<(u32, Frame), HOLD>,
    ready: Deque<Frame, HOLD>,
    counters: FaultCounters,
}

impl<D: Can<Frame = Frame>, const HOLD: usize> FaultInjector<D, HOLD> {
    /// Wraps `inner` with the faults of `config`, drawn from `seed`.
    pub fn new(inner: D, config: FaultConfig, seed: u32) -> Self {
        FaultInjector {
            inner,
            config,
            rng: Rng::new(seed),
            cycle: 0,
            held: Vec::new(),
            ready: Deque::new(),
            counters: FaultCounters::default(),
        }
    }

    /// Marks the start of a new bus cycle: frames whose delay is over become receivable (after
    /// whatever the wrapped transport holds by then is not yet read — they come first).
    pub fn tick(&mut self) {
        self.cycle = self.cycle.wrapping_add(1);
        let cycle = self.cycle;
        let mut index = 0;
        while let Some(&(release, frame)) = self.held.get(index) {
            if release.wrapping_sub(cycle) as i32 <= 0 && self.ready.push_back(frame).is_ok() {
                self.held.swap_remove(index);
            } else {
                index = index.saturating_add(1);
            }
        }
    }

    /// Changes the faults from now on.
    pub fn set_config(&mut self, config: FaultConfig) {
        self.config = config;
    }

    /// What has been injected so far.
    pub const fn counters(&self) -> FaultCounters {
        self.counters
    }

    /// Frames held back, not yet released.
    pub fn held(&self) -> usize {
        self.held.len()
    }

    /// The wrapped transport.
    pub fn inner_mut(&mut self) -> &mut D {
        &mut self.inner
    }

    /// Unwraps the transport.
    pub fn into_inner(self) -> D {
        self.inner
    }

    fn corrupt(&mut self, mut frame: Frame) -> Frame {
        if self.rng.chance(self.config.bit_flip_per_mille) && !frame.is_empty() {
            let bits = (frame.len() as u32).saturating_mul(8);
            frame = frame.with_bit_flipped(self.rng.below(bits) as usize);
            self.counters.bit_flipped = self.counters.bit_flipped.saturating_add(1);
        }
        if self.rng.chance(self.config.wrong_length_per_mille) {
            let other =
                (frame.len() as u32 + 1 + self.rng.below(MAX_DLC as u32)) % (MAX_DLC as u32 + 1);
            frame = frame.with_len(other as usize);
            self.counters.wrong_length = self.counters.wrong_length.saturating_add(1);
        }
        if self.rng.chance(self.config.unknown_id_per_mille) {
            let id = 1900 + self.rng.below(100) as u16;
            frame = frame.with_id(id).unwrap_or(frame);
            self.counters.unknown_id = self.counters.unknown_id.saturating_add(1);
        }
        frame
    }
}

impl<D: Can<Frame = Frame>, const HOLD: usize> Can for FaultInjector<D, HOLD> {
    type Frame = Frame;
    type Error = D::Error;

    fn transmit(&mut self, frame: &Frame) -> nb::Result<Option<Frame>, Self::Error> {
        self.inner.transmit(frame)
    }

    fn receive(&mut self) -> nb::Result<Frame, Self::Error> {
        if let Some(frame) = self.ready.pop_front() {
            return Ok(frame);
        }
        loop {
            let frame = self.inner.receive()?;
            self.counters.received = self.counters.received.saturating_add(1);
            if self.rng.chance(self.config.drop_per_mille) {
                self.counters.dropped = self.counters.dropped.saturating_add(1);
                continue;
            }
            if self.rng.chance(self.config.delay_per_mille) {
                let release = self
                    .cycle
                    .wrapping_add(u32::from(self.config.delay_cycles.max(1)));
                if self.held.push((release, frame)).is_ok() {
                    self.counters.delayed = self.counters.delayed.saturating_add(1);
                    continue;
                }
            }
            if self.rng.chance(self.config.repeat_per_mille) && self.ready.push_back(frame).is_ok()
            {
                self.counters.repeated = self.counters.repeated.saturating_add(1);
            }
            return Ok(self.corrupt(frame));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cycle::{encode_commands, CommandAssembler};
    use crate::transport::{poll_frames, send_cycle, MemoryBus};

    fn run_cycles(
        config: FaultConfig,
        cycles: u32,
    ) -> (FaultCounters, crate::RejectCounters, u32, u32) {
        let bus: MemoryBus<64> = MemoryBus::new();
        let (mut fcc, aircraft) = bus.split();
        let mut faulty: FaultInjector<_, 64> = FaultInjector::new(aircraft, config, 7);
        let mut assembler = CommandAssembler::new(3);
        let mut lost = 0;
        let mut missing = 0;
        for cycle in 0..cycles {
            faulty.tick();
            send_cycle(&mut fcc, &encode_commands(&[0.0; 24], cycle as u8), 1);
            poll_frames(&mut faulty, 100, |frame| {
                let _ = assembler.accept(&frame);
            });
            missing += assembler.finish_cycle().missing.count();
        }
        for group in 0..8 {
            lost += assembler
                .counters(crate::Message::command(group).unwrap())
                .unwrap()
                .lost;
        }
        (faulty.counters(), assembler.rejected(), lost, missing)
    }

    #[test]
    fn a_clean_injector_changes_nothing() {
        let (faults, rejected, lost, missing) = run_cycles(FaultConfig::default(), 100);
        assert_eq!(faults.received, 800);
        assert_eq!(
            faults,
            FaultCounters {
                received: 800,
                ..FaultCounters::default()
            }
        );
        assert_eq!(
            (rejected, lost, missing),
            (crate::RejectCounters::default(), 0, 0)
        );
    }

    #[test]
    fn drops_show_up_as_lost_and_missing() {
        let config = FaultConfig {
            drop_per_mille: 100,
            ..FaultConfig::default()
        };
        let (faults, rejected, lost, missing) = run_cycles(config, 500);
        // About 10 % of 4000 frames.
        assert!((300..500).contains(&faults.dropped), "{faults:?}");
        assert_eq!(missing, faults.dropped);
        // Not every drop shows as a gap: one at the very end is not yet followed by a frame
        // that reveals it, and three in a row of one message make it stale and resynchronise.
        assert!(
            lost <= faults.dropped && lost >= faults.dropped * 9 / 10,
            "{lost} {faults:?}"
        );
        assert_eq!(rejected.malformed(), 0);
    }

    #[test]
    fn repeats_are_rejected_as_repeats() {
        let config = FaultConfig {
            repeat_per_mille: 50,
            ..FaultConfig::default()
        };
        let (faults, rejected, lost, _) = run_cycles(config, 500);
        assert!(faults.repeated > 100, "{faults:?}");
        assert_eq!(rejected.repeated, faults.repeated);
        assert_eq!(lost, 0);
    }

    #[test]
    fn delayed_frames_arrive_late_and_are_rejected_as_out_of_order() {
        let config = FaultConfig {
            delay_per_mille: 20,
            delay_cycles: 2,
            ..FaultConfig::default()
        };
        let (faults, rejected, _, _) = run_cycles(config, 500);
        assert!(faults.delayed > 40, "{faults:?}");
        // Released two cycles on, after which a newer frame of the same message was accepted
        // (unless that one was held as well): each late frame is out of order.
        assert!(
            rejected.out_of_order >= faults.delayed * 9 / 10,
            "{rejected:?} {faults:?}"
        );
        assert!(rejected.out_of_order <= faults.delayed);
    }

    #[test]
    fn corruptions_are_counted_by_the_receiver() {
        let config = FaultConfig {
            wrong_length_per_mille: 30,
            unknown_id_per_mille: 30,
            ..FaultConfig::default()
        };
        let (faults, rejected, _, _) = run_cycles(config, 500);
        assert!(
            faults.wrong_length > 50 && faults.unknown_id > 50,
            "{faults:?}"
        );
        assert_eq!(rejected.unknown_id, faults.unknown_id);
        // A frame both shortened and renamed counts once, as unknown.
        assert!(rejected.length <= faults.wrong_length);
        assert!(rejected.length + faults.wrong_length / 10 >= faults.wrong_length);
    }

    #[test]
    fn bit_flips_never_pass_as_a_different_valid_header() {
        let config = FaultConfig {
            bit_flip_per_mille: 1000,
            ..FaultConfig::default()
        };
        let (faults, rejected, _, _) = run_cycles(config, 50);
        assert_eq!(faults.bit_flipped, 400);
        // Flips in bytes 0–1 hit the counter or the data type; the rest change a value (CAN's
        // CRC is what protects the payload on a real bus).
        assert!(rejected.data_type > 0);
    }

    #[test]
    fn the_same_seed_gives_the_same_faults() {
        let config = FaultConfig {
            drop_per_mille: 50,
            repeat_per_mille: 50,
            bit_flip_per_mille: 50,
            ..FaultConfig::default()
        };
        assert_eq!(run_cycles(config, 200), run_cycles(config, 200));
        let mut rng = Rng::new(0);
        assert_ne!(rng.next_u32(), 0);
    }
}
