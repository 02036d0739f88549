//! Time as the FCC core sees it: passed in by the caller, never read from a clock.
//!
//! An [`Instant`] counts microseconds since the start of a run. Integer microseconds keep event
//! times exact over flights of any length (an `f32` second count loses milliseconds after a few
//! hours) and are what a target's timer and the bus's timestamps give.

/// A point in time, in microseconds since the start of the run.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Instant {
    micros: u64,
}

impl Instant {
    /// The start of the run.
    pub const ZERO: Instant = Instant { micros: 0 };

    /// The instant `micros` microseconds after the start.
    pub const fn from_micros(micros: u64) -> Self {
        Self { micros }
    }

    /// Microseconds since the start.
    pub const fn as_micros(self) -> u64 {
        self.micros
    }

    /// Seconds since the start, for logs and displays.
    pub fn as_secs_f64(self) -> f64 {
        self.micros as f64 * 1e-6
    }

    /// The instant of FCC step `step` at a period of `period_us` microseconds, saturating at the
    /// end of time rather than wrapping.
    pub const fn of_step(step: u64, period_us: u64) -> Self {
        Self {
            micros: step.saturating_mul(period_us),
        }
    }

    /// Microseconds from `earlier` to `self`, zero if `earlier` is later.
    pub const fn micros_since(self, earlier: Instant) -> u64 {
        self.micros.saturating_sub(earlier.micros)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_map_to_exact_microseconds_and_never_wrap() {
        assert_eq!(Instant::of_step(360_000, 10_000).as_micros(), 3_600_000_000);
        assert_eq!(Instant::of_step(u64::MAX, 10_000).as_micros(), u64::MAX);
        let t = Instant::from_micros(2_500_000);
        assert_eq!(t.as_secs_f64(), 2.5);
        assert_eq!(t.micros_since(Instant::from_micros(3_000_000)), 0);
        assert_eq!(t.micros_since(Instant::from_micros(500_000)), 2_000_000);
    }
}
