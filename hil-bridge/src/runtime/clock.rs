//! The clock of the HIL loops: `CLOCK_MONOTONIC` in integer nanoseconds, and sleeping to an
//! absolute deadline with `clock_nanosleep(TIMER_ABSTIME)`.
//!
//! A fixed-rate loop computes its k-th release as `start + k·period` ([`Schedule`]) and sleeps
//! until that instant. A late wake-up therefore delays one cycle and never shifts the next, and
//! integer nanoseconds keep the releases exact for any number of cycles (no drift, no rounding
//! that accumulates).
//!
//! A real-time session also locks the process's memory first ([`lock_memory`]): a page of the
//! binary touched for the first time in the loop would otherwise be read from its file then
//! (measured in the vcan guest, where the binaries come over 9p: two such reads in the second
//! cycle of every session, docs/hil.md).

use std::eprintln;

use nix::errno::Errno;
use nix::sys::mman::{mlockall, MlockAllFlags};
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

/// Locks every page of the process in RAM, those mapped now and those mapped later
/// (`mlockall(MCL_CURRENT | MCL_FUTURE)`), so that no page fault of the loop waits for a file
/// read or for reclaim. Mapping the binary in whole costs the start (in the vcan guest, reading
/// the mapped parts of the binary over 9p), not the cycles; later allocations are faulted in
/// when they are made, thread stacks included.
///
/// # Errors
/// The kernel's refusal: `EPERM` or `ENOMEM` for a process without `CAP_IPC_LOCK` whose
/// `RLIMIT_MEMLOCK` is smaller than its memory. The process is then as it was.
pub fn lock_memory() -> Result<(), Errno> {
    mlockall(MlockAllFlags::MCL_CURRENT | MlockAllFlags::MCL_FUTURE)
}

/// [`lock_memory`] for a real-time session of `program`: a refusal is reported on stderr and
/// the session goes on unlocked (its page faults then show in its timing report).
pub fn lock_memory_for_realtime(program: &str) {
    if let Err(errno) = lock_memory() {
        eprintln!(
            "{program}: cannot lock memory ({errno}); running unlocked (raise RLIMIT_MEMLOCK or grant CAP_IPC_LOCK)"
        );
    }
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
    fn locked_memory_shows_in_the_process_status_or_the_refusal_is_a_limit() {
        match lock_memory() {
            Ok(()) => {
                let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
                let locked_kb = status
                    .lines()
                    .find_map(|line| line.strip_prefix("VmLck:"))
                    .and_then(|v| v.trim().trim_end_matches("kB").trim().parse::<u64>().ok());
                // Unlocked again: the other tests of this binary share the process.
                nix::sys::mman::munlockall().expect("munlockall");
                assert!(locked_kb.is_some_and(|kb| kb > 0), "VmLck: {locked_kb:?}");
            }
            Err(errno) => assert!(matches!(errno, Errno::EPERM | Errno::ENOMEM), "{errno}"),
        }
    }

    #[test]
    fn sleeping_to_a_past_deadline_returns() {
        let before = now_ns();
        sleep_until_ns(before.saturating_sub(1_000_000));
        assert!(now_ns() >= before);
    }
}
