//! The start of the FCC's real-time schedule, kept on the aircraft's ([`Anchor`]): from the
//! arrivals of the aircraft's frames, so that neither one late cycle of the aircraft's nor a
//! cold or delayed start shifts the FCC's phase for the whole session. Pure arithmetic on
//! nanoseconds given as arguments, tested on virtual arrivals.

use hil_bridge::runtime::clock::Schedule;

/// Cycles of arrivals the [`Anchor`] weighs before it moves later, or earlier by a period or
/// more (0.32 s at 100 Hz): longer than the machine's stalls (cyclictest here: up to 6.8 ms)
/// and the cold first cycles, short against a session.
pub const ANCHOR_WINDOW_CYCLES: u32 = 32;

/// The start of the FCC's real-time schedule, kept on the aircraft's.
///
/// The aircraft releases cycle k at `start + k·T` and never drifts, so the first frame of its
/// cycle k arrives at that instant plus a delay that is never negative (its wake-up, its work,
/// the bus). Each arrival names a candidate start for the FCC, `arrival − j·T + phase`, and
/// the earliest candidates are the aircraft's schedule; later ones are only delays. Rules:
///
/// 1. A candidate earlier than the start by less than a period becomes the start at once (one
///    on-time frame is proof enough; a frame a period or more early is a stray, not the
///    schedule).
/// 2. At the end of each window of [`ANCHOR_WINDOW_CYCLES`] candidates, if even the earliest
///    of the window is later than the start (the FCC's releases come too early for every
///    cycle: its anchor was taken from a frame earlier than the aircraft's schedule), the
///    start moves later by that difference, by a quarter period at most: a stall longer than
///    the window costs at most that much slack until rule 1 takes it back at the first
///    on-time frame.
/// 3. If even the latest candidate of the window is earlier than the start (every frame a
///    period or more early: the FCC runs behind the aircraft, as after a start whose first
///    arrivals were delayed), the start moves to that latest candidate. The releases it
///    passes are then skipped and counted as missed, and the FCC runs the aircraft's cycles
///    again.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Anchor {
    period_ns: u64,
    phase_ns: u64,
    window_min_ns: u64,
    window_max_ns: u64,
    seen: u32,
}

impl Anchor {
    /// An anchor for a loop of `period_ns` that runs `phase_ns` after the aircraft's releases.
    pub const fn new(period_ns: u64, phase_ns: u64) -> Anchor {
        Anchor {
            period_ns,
            phase_ns,
            window_min_ns: u64::MAX,
            window_max_ns: 0,
            seen: 0,
        }
    }

    /// The first frame of the cycle of release `j` arrived at `arrival_ns`; moves
    /// `schedule.start_ns` by the rules above.
    pub fn observe(&mut self, schedule: &mut Schedule, j: u64, arrival_ns: u64) {
        let period = self.period_ns;
        let candidate = arrival_ns
            .saturating_sub(j.saturating_mul(period))
            .saturating_add(self.phase_ns);
        if candidate < schedule.start_ns && schedule.start_ns - candidate < period {
            schedule.start_ns = candidate;
        }
        self.window_min_ns = self.window_min_ns.min(candidate);
        self.window_max_ns = self.window_max_ns.max(candidate);
        self.seen += 1;
        if self.seen < ANCHOR_WINDOW_CYCLES {
            return;
        }
        let start = schedule.start_ns;
        if self.window_min_ns > start {
            schedule.start_ns = start.saturating_add((self.window_min_ns - start).min(period / 4));
        } else if self.window_max_ns < start {
            schedule.start_ns = self.window_max_ns;
        }
        *self = Anchor::new(period, self.phase_ns);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const T: u64 = 10_000_000;
    const PHASE: u64 = T / 4;
    // The aircraft's release 0, on virtual time.
    const AIRCRAFT: u64 = 5_000_000_000;

    /// Feeds `cycles` arrivals from release `from` on: the aircraft's cycle of release j
    /// arrives `delay(j)` after the aircraft's release j.
    fn fly(
        anchor: &mut Anchor,
        schedule: &mut Schedule,
        from: u64,
        cycles: u64,
        delay: impl Fn(u64) -> u64,
    ) {
        for j in from..from + cycles {
            anchor.observe(schedule, j, AIRCRAFT + j * T + delay(j));
        }
    }

    #[test]
    fn an_anchor_taken_from_a_cold_late_first_frame_moves_earlier_at_once() {
        let mut schedule = Schedule::new(AIRCRAFT + 6_000_000 + PHASE, T);
        let mut anchor = Anchor::new(T, PHASE);
        fly(&mut anchor, &mut schedule, 1, 1, |_| 300_000);
        assert_eq!(schedule.start_ns, AIRCRAFT + 300_000 + PHASE);
    }

    #[test]
    fn an_anchor_too_early_moves_later_by_a_quarter_period_a_window() {
        // The first frame came 4 ms before the aircraft's schedule, then every cycle on it.
        let mut schedule = Schedule::new(AIRCRAFT - 4_000_000 + PHASE, T);
        let mut anchor = Anchor::new(T, PHASE);
        let window = u64::from(ANCHOR_WINDOW_CYCLES);
        fly(&mut anchor, &mut schedule, 0, window - 1, |j| {
            100_000 * (j % 3)
        });
        assert_eq!(schedule.start_ns, AIRCRAFT - 4_000_000 + PHASE);
        fly(&mut anchor, &mut schedule, window - 1, 1, |_| 0);
        assert_eq!(schedule.start_ns, AIRCRAFT - 4_000_000 + T / 4 + PHASE);
        fly(&mut anchor, &mut schedule, window, window, |j| {
            100_000 * (j % 3)
        });
        assert_eq!(schedule.start_ns, AIRCRAFT + PHASE);
        // On the aircraft's schedule it stays there.
        fly(&mut anchor, &mut schedule, 2 * window, 3 * window, |j| {
            100_000 * (j % 3)
        });
        assert_eq!(schedule.start_ns, AIRCRAFT + PHASE);
    }

    #[test]
    fn a_stall_shorter_than_a_window_or_a_stray_early_frame_does_not_move_it() {
        let mut schedule = Schedule::new(AIRCRAFT + PHASE, T);
        let mut anchor = Anchor::new(T, PHASE);
        let window = u64::from(ANCHOR_WINDOW_CYCLES);
        // 20 cycles 7 ms late, the rest of the window on time.
        fly(&mut anchor, &mut schedule, 0, window, |j| {
            if (5..25).contains(&j) {
                7_000_000
            } else {
                0
            }
        });
        assert_eq!(schedule.start_ns, AIRCRAFT + PHASE);
        // One frame two periods early (a replay of a later counter, say).
        anchor.observe(&mut schedule, window, AIRCRAFT + (window - 2) * T);
        fly(&mut anchor, &mut schedule, window + 1, window, |_| 0);
        assert_eq!(schedule.start_ns, AIRCRAFT + PHASE);
    }

    #[test]
    fn an_fcc_six_cycles_behind_the_aircraft_catches_up_after_a_window() {
        // The anchor came from a first arrival delayed by six periods: at release j the FCC
        // takes the aircraft's cycle of six releases before.
        let mut schedule = Schedule::new(AIRCRAFT + 6 * T + PHASE, T);
        let mut anchor = Anchor::new(T, PHASE);
        let window = u64::from(ANCHOR_WINDOW_CYCLES);
        fly(&mut anchor, &mut schedule, 0, window - 1, |j| {
            200_000 + 10_000 * (j % 5)
        });
        assert_eq!(schedule.start_ns, AIRCRAFT + 6 * T + PHASE);
        fly(&mut anchor, &mut schedule, window - 1, 1, |_| 200_000);
        // The latest of the window: within a period of the aircraft's, rule 1 does the rest.
        assert_eq!(schedule.start_ns, AIRCRAFT + 240_000 + PHASE);
        fly(&mut anchor, &mut schedule, window, 1, |_| 200_000);
        assert_eq!(schedule.start_ns, AIRCRAFT + 200_000 + PHASE);
    }
}
