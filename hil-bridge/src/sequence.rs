//! Rolling-counter checks: lost, repeated, out-of-order and stale frames of one message.
//!
//! Every message carries a message code that its producer increments by one (mod 256) each
//! time it sends it. A [`SequenceTracker`] per message compares each received code with the
//! last accepted one, `d = code − last (mod 256)`:
//!
//! - `d = 1`: the next frame, accepted;
//! - `2 ≤ d ≤ 128`: `d − 1` frames were lost, the frame is accepted;
//! - `d = 0`: a repeat of the last frame (a retransmission or a stuck producer), rejected;
//! - `129 ≤ d ≤ 255`: an older frame arriving late (out of order), rejected.
//!
//! Half the counter space each way is the largest window in which "newer" and "older" can be
//! told apart. A message is stale once `stale_after` cycles in a row have passed without an
//! accepted frame ([`SequenceTracker::end_cycle`]); a repeat does not refresh it, so a producer
//! stuck on one counter value goes stale. After a stale spell the counter gap means nothing
//! (it may have wrapped), so the next frame resynchronises without being counted as a gap.
//!
//! A frame counted lost that turns up later is counted out of order as well: it was missing
//! when the cycle needed it.

/// What a tracker has seen since it was made.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SequenceCounters {
    /// Frames offered to the tracker.
    pub received: u32,
    /// Frames accepted (in order, after a gap, or resynchronising).
    pub accepted: u32,
    /// Frames missing from the counter sequence between two accepted ones.
    pub lost: u32,
    /// Frames rejected as repeats of the last accepted one.
    pub repeated: u32,
    /// Frames rejected as older than the last accepted one.
    pub out_of_order: u32,
    /// Times the message went stale.
    pub stale: u32,
    /// Frames accepted as a new start after a stale spell (the first frame ever included).
    pub resyncs: u32,
}

/// How an accepted frame continued the sequence.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Continuity {
    /// The counter followed the last one.
    InOrder,
    /// The counter skipped `lost` values.
    Gap {
        /// Frames missing in between.
        lost: u8,
    },
    /// First frame, or first after a stale spell: no continuity to check.
    Resync,
}

/// Why a frame was rejected by its sequence check.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SequenceError {
    /// Same counter as the last accepted frame.
    Repeated,
    /// Counter older than the last accepted frame.
    OutOfOrder,
}

impl core::fmt::Display for SequenceError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(match self {
            SequenceError::Repeated => "repeated message code",
            SequenceError::OutOfOrder => "message code older than the last accepted one",
        })
    }
}

/// The sequence check of one message.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SequenceTracker {
    last: Option<u8>,
    stale_after: u8,
    missed_cycles: u8,
    fresh_this_cycle: bool,
    stale: bool,
    counters: SequenceCounters,
}

impl SequenceTracker {
    /// A tracker that declares the message stale after `stale_after` cycles (at least 1) in a
    /// row without an accepted frame. It starts stale: nothing has been received yet.
    pub const fn new(stale_after: u8) -> SequenceTracker {
        SequenceTracker {
            last: None,
            stale_after: if stale_after == 0 { 1 } else { stale_after },
            missed_cycles: 0,
            fresh_this_cycle: false,
            stale: true,
            counters: SequenceCounters {
                received: 0,
                accepted: 0,
                lost: 0,
                repeated: 0,
                out_of_order: 0,
                stale: 0,
                resyncs: 0,
            },
        }
    }

    /// Checks the message code of a received frame; `Ok` means use the frame.
    pub fn observe(&mut self, code: u8) -> Result<Continuity, SequenceError> {
        self.counters.received = self.counters.received.saturating_add(1);
        let continuity = match self.last {
            Some(last) if !self.stale => match code.wrapping_sub(last) {
                0 => {
                    self.counters.repeated = self.counters.repeated.saturating_add(1);
                    return Err(SequenceError::Repeated);
                }
                1 => Continuity::InOrder,
                d @ 2..=128 => {
                    let lost = d.saturating_sub(1);
                    self.counters.lost = self.counters.lost.saturating_add(u32::from(lost));
                    Continuity::Gap { lost }
                }
                _ => {
                    self.counters.out_of_order = self.counters.out_of_order.saturating_add(1);
                    return Err(SequenceError::OutOfOrder);
                }
            },
            _ => {
                self.counters.resyncs = self.counters.resyncs.saturating_add(1);
                Continuity::Resync
            }
        };
        self.counters.accepted = self.counters.accepted.saturating_add(1);
        self.last = Some(code);
        self.fresh_this_cycle = true;
        self.missed_cycles = 0;
        self.stale = false;
        Ok(continuity)
    }

    /// Closes a cycle: counts it as missed if no frame was accepted in it, and returns whether
    /// the message is now stale.
    pub fn end_cycle(&mut self) -> bool {
        if self.fresh_this_cycle {
            self.fresh_this_cycle = false;
        } else {
            self.missed_cycles = self.missed_cycles.saturating_add(1);
            if !self.stale && self.missed_cycles >= self.stale_after {
                self.stale = true;
                self.counters.stale = self.counters.stale.saturating_add(1);
            }
        }
        self.stale
    }

    /// True if a frame was accepted since the last [`end_cycle`](Self::end_cycle).
    pub const fn is_fresh(&self) -> bool {
        self.fresh_this_cycle
    }

    /// True while the message is stale (or was never received).
    pub const fn is_stale(&self) -> bool {
        self.stale
    }

    /// Cycles in a row that ended without an accepted frame.
    pub const fn missed_cycles(&self) -> u8 {
        self.missed_cycles
    }

    /// The last accepted message code.
    pub const fn last_code(&self) -> Option<u8> {
        self.last
    }

    /// What the tracker has counted.
    pub const fn counters(&self) -> SequenceCounters {
        self.counters
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(tracker: &mut SequenceTracker, codes: &[u8]) -> [Result<Continuity, SequenceError>; 8] {
        let mut out = [Ok(Continuity::InOrder); 8];
        for (slot, &code) in out.iter_mut().zip(codes) {
            *slot = tracker.observe(code);
        }
        out
    }

    #[test]
    fn in_order_across_the_wrap_from_255_to_0() {
        let mut tracker = SequenceTracker::new(3);
        let verdicts = run(&mut tracker, &[253, 254, 255, 0, 1]);
        assert_eq!(verdicts[0], Ok(Continuity::Resync));
        assert!(verdicts[1..5].iter().all(|v| *v == Ok(Continuity::InOrder)));
        let c = tracker.counters();
        assert_eq!((c.received, c.accepted, c.lost, c.resyncs), (5, 5, 0, 1));
    }

    #[test]
    fn gaps_count_the_lost_frames_also_across_the_wrap() {
        let mut tracker = SequenceTracker::new(3);
        let verdicts = run(&mut tracker, &[10, 13, 254, 2]);
        assert_eq!(verdicts[1], Ok(Continuity::Gap { lost: 2 }));
        // 13 → 254 is d = 241: older, not a gap.
        assert_eq!(verdicts[2], Err(SequenceError::OutOfOrder));
        // 13 → 2 is d = 245: older as well.
        assert_eq!(verdicts[3], Err(SequenceError::OutOfOrder));
        assert_eq!(tracker.observe(14), Ok(Continuity::InOrder));
        let mut wrap = SequenceTracker::new(3);
        let _ = run(&mut wrap, &[254, 1]);
        // 254 → 1 skips 255 and 0.
        assert_eq!(wrap.counters().lost, 2);
        // A jump of exactly 128 is the largest gap; 129 reads as old.
        let mut half = SequenceTracker::new(3);
        assert_eq!(
            run(&mut half, &[0, 128])[1],
            Ok(Continuity::Gap { lost: 127 })
        );
        // 128 → 1 is d = 129.
        assert_eq!(half.observe(1), Err(SequenceError::OutOfOrder));
        let c = tracker.counters();
        assert_eq!((c.lost, c.out_of_order, c.accepted), (2, 2, 3));
    }

    #[test]
    fn repeats_are_rejected_and_do_not_refresh() {
        let mut tracker = SequenceTracker::new(2);
        assert_eq!(tracker.observe(5), Ok(Continuity::Resync));
        assert!(!tracker.end_cycle());
        assert_eq!(tracker.observe(5), Err(SequenceError::Repeated));
        assert!(!tracker.end_cycle());
        assert_eq!(tracker.observe(5), Err(SequenceError::Repeated));
        // Two cycles without an accepted frame: stale although frames kept coming.
        assert!(tracker.end_cycle());
        assert_eq!(tracker.counters().repeated, 2);
        assert_eq!(tracker.counters().stale, 1);
    }

    #[test]
    fn stale_after_n_silent_cycles_then_resync() {
        let mut tracker = SequenceTracker::new(3);
        assert!(tracker.is_stale(), "nothing received yet");
        assert!(tracker.end_cycle());
        assert_eq!(
            tracker.counters().stale,
            0,
            "never-received is not a stale event"
        );
        tracker.observe(1).unwrap();
        assert!(!tracker.end_cycle());
        assert!(!tracker.end_cycle());
        assert!(!tracker.end_cycle());
        assert!(tracker.end_cycle(), "third silent cycle");
        assert!(tracker.end_cycle());
        assert_eq!(tracker.counters().stale, 1);
        // After the stale spell the counter has moved on by an unknown amount.
        assert_eq!(tracker.observe(200), Ok(Continuity::Resync));
        assert!(!tracker.end_cycle());
        let c = tracker.counters();
        assert_eq!((c.lost, c.out_of_order, c.resyncs, c.stale), (0, 0, 2, 1));
    }

    #[test]
    fn zero_stale_after_means_one() {
        let mut tracker = SequenceTracker::new(0);
        tracker.observe(0).unwrap();
        assert!(!tracker.end_cycle());
        assert!(tracker.end_cycle());
    }
}
