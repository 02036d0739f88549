//! The clock of the HIL loops: `CLOCK_MONOTONIC` in integer nanoseconds, and sleeping to an
//! absolute deadline with `clock_nanosleep(TIMER_ABSTIME)`.
//!
//! A fixed-rate loop computes its k-th release as `start + k·period` ([`Schedule`]) and sleeps
//! until that instant. A late wake-up therefore delays one cycle and never shifts the next, and
//! integer nanoseconds keep the releases exact for any number of cycles (no drift, no rounding
//! that accumulates).

use nix::sys::time::TimeSpec;
use nix::time::{clock_gettime, clock_nanosleep, ClockId, ClockNanosleepFlags};

const NANOS_PER_SECOND: u64 = 1_000_000_000;

/// Nanoseconds on `CLOCK_MONOTONIC` (the clock `std::time::Instant` reads on Linux).
pub fn now_ns() -> u64 {
    clock_gettime(ClockId::CLOCK_MONOTONIC)
        .map(|t| {
            u64::try_from(t.tv_sec())
                .unwrap_or(0)
                .saturating_mul(NANOS_PER_SECOND)
                .saturating_add(u64::try_from(t.tv_nsec()).unwrap_or(0))
        })
        .unwrap_or(0)
}

/// Sleeps until `CLOCK_MONOTONIC` reads `deadline_ns` (returns at once if it has passed).
pub fn sleep_until_ns(deadline_ns: u64) {
    let request = TimeSpec::new(
        (deadline_ns / NANOS_PER_SECOND) as _,
        (deadline_ns % NANOS_PER_SECOND) as _,
    );
    // An absolute sleep interrupted by a signal is simply resumed with the same target.
    while let Err(nix::errno::Errno::EINTR) = clock_nanosleep(
        ClockId::CLOCK_MONOTONIC,
        ClockNanosleepFlags::TIMER_ABSTIME,
        &request,
    ) {}
}

/// The releases of a fixed-rate loop: release k is `start + k·period`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Schedule {
    /// Release 0 (ns).
    pub start_ns: u64,
    /// Period (ns).
    pub period_ns: u64,
}

impl Schedule {
    /// A schedule of `period_ns` from `start_ns`.
    pub const fn new(start_ns: u64, period_ns: u64) -> Schedule {
        Schedule {
            start_ns,
            period_ns,
        }
    }

    /// The period of a loop at `rate_hz` (ns).
    pub const fn period_ns_at(rate_hz: u32) -> u64 {
        NANOS_PER_SECOND / if rate_hz == 0 { 1 } else { rate_hz as u64 }
    }

    /// Release `k`.
    pub const fn release_ns(&self, k: u64) -> u64 {
        self.start_ns
            .saturating_add(k.saturating_mul(self.period_ns))
    }

    /// The last release at or before `t_ns` (0 before the start).
    pub const fn index_at(&self, t_ns: u64) -> u64 {
        if self.period_ns == 0 {
            return 0;
        }
        t_ns.saturating_sub(self.start_ns) / self.period_ns
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn releases_are_exact_after_a_day_at_400_hz() {
        let schedule = Schedule::new(123, Schedule::period_ns_at(400));
        let k = 400 * 86_400;
        assert_eq!(schedule.release_ns(k), 123 + 86_400 * NANOS_PER_SECOND);
        assert_eq!(schedule.index_at(schedule.release_ns(k)), k);
        assert_eq!(schedule.index_at(schedule.release_ns(k) - 1), k - 1);
        assert_eq!(schedule.index_at(0), 0);
    }

    #[test]
    fn sleeping_to_a_past_deadline_returns() {
        let before = now_ns();
        sleep_until_ns(before.saturating_sub(1_000_000));
        assert!(now_ns() >= before);
    }
}
