//! Supervision of one channel's decision: what turns the raw i_k of eq. (5) into the event
//! times of the source document's Fig. 7.
//!
//! - **Detection** (t_f,det): the first sample with the fault indicated.
//! - **Confirmation**: the indication must persist for the confirmation time before the fault
//!   is declared and the channel isolated (t_isolate); an indication that drops sooner was
//!   transient and the channel returns to where it was. A confirmation time of zero isolates at
//!   the detecting sample.
//! - **Latch**: once isolated, the channel stays isolated whatever the residual does, until
//! - **Clearing** (t_norm): the indication has been absent for the dwell time without a break,
//!   and the device is at rest against its model (the caller's `at_rest`: the residual does
//!   not drift). The channel is then reported cleared, the controller may re-admit it, and a
//!   new indication starts the cycle again. The second condition is what keeps a slow runaway
//!   isolated: while its position passes through the model's prediction the residual is small
//!   for longer than the dwell, but it keeps moving, so the fault has not gone. A device not
//!   yet at rest when the dwell is over is cleared at the first sample it is.
//!
//! Durations are counted in samples (rounded up from seconds at the configured Ts), so the logic
//! is exact and cannot drift with time.

use crate::health::HealthState;
use crate::time::Instant;

/// What changed at one supervision step.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Transitions {
    /// A fault was first indicated at this sample.
    pub detected: bool,
    /// An unconfirmed indication dropped at this sample.
    pub transient: bool,
    /// The fault was confirmed and isolated at this sample.
    pub isolated: bool,
    /// The fault was reported cleared at this sample.
    pub cleared: bool,
}

/// The supervision of one channel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Supervisor {
    confirm_samples: u32,
    clear_samples: u32,
    state: HealthState,
    before_detection: HealthState,
    run: u32,
    t_detected: Option<Instant>,
    t_isolated: Option<Instant>,
    t_cleared: Option<Instant>,
}

/// Samples in `seconds` at sample time `ts_s`, rounded up; at most `u32::MAX`.
pub fn samples_in(seconds: f32, ts_s: f32) -> u32 {
    let samples = libm::ceilf(seconds / ts_s - 1e-4);
    if samples.is_nan() || samples <= 0.0 {
        0
    } else if samples >= u32::MAX as f32 {
        u32::MAX
    } else {
        samples as u32
    }
}

impl Supervisor {
    /// A healthy channel confirming over `confirm_samples` samples of indication (0: at once)
    /// and clearing after `clear_samples` samples without (at least 1).
    pub fn new(confirm_samples: u32, clear_samples: u32) -> Self {
        Self {
            confirm_samples,
            clear_samples: clear_samples.max(1),
            state: HealthState::Healthy,
            before_detection: HealthState::Healthy,
            run: 0,
            t_detected: None,
            t_isolated: None,
            t_cleared: None,
        }
    }

    /// The current state.
    pub fn state(&self) -> HealthState {
        self.state
    }

    /// When the current or last fault was first indicated.
    pub fn t_detected(&self) -> Option<Instant> {
        self.t_detected
    }

    /// When the current or last fault was isolated.
    pub fn t_isolated(&self) -> Option<Instant> {
        self.t_isolated
    }

    /// When the last fault was reported cleared (None while a fault is active).
    pub fn t_cleared(&self) -> Option<Instant> {
        self.t_cleared
    }

    /// Marks an isolated channel as identified; no effect in any other state.
    pub fn identified(&mut self) {
        if self.state == HealthState::Isolated {
            self.state = HealthState::Identified;
        }
    }

    /// One sample with the fault indicated or not; `at_rest` says the device is not drifting
    /// from its model, which clearing needs besides the dwell without indication.
    pub fn update(&mut self, now: Instant, indicated: bool, at_rest: bool) -> Transitions {
        let mut changes = Transitions::default();
        match self.state {
            HealthState::Healthy | HealthState::Cleared => {
                if indicated {
                    self.before_detection = self.state;
                    self.state = HealthState::Detected;
                    self.t_detected = Some(now);
                    self.t_isolated = None;
                    self.t_cleared = None;
                    self.run = 1;
                    changes.detected = true;
                    self.confirm(now, &mut changes);
                }
            }
            HealthState::Detected => {
                if indicated {
                    self.run = self.run.saturating_add(1);
                    self.confirm(now, &mut changes);
                } else {
                    self.state = self.before_detection;
                    self.run = 0;
                    changes.transient = true;
                }
            }
            HealthState::Isolated | HealthState::Identified => {
                if indicated {
                    self.run = 0;
                } else {
                    self.run = self.run.saturating_add(1);
                    if self.run >= self.clear_samples && at_rest {
                        self.state = HealthState::Cleared;
                        self.t_cleared = Some(now);
                        self.run = 0;
                        changes.cleared = true;
                    }
                }
            }
        }
        changes
    }

    fn confirm(&mut self, now: Instant, changes: &mut Transitions) {
        // `run` counts the indicated samples including the first, so a confirmation time of
        // n samples isolates at the (n+1)-th: the indication has then lasted n sample periods.
        if self.run > self.confirm_samples {
            self.state = HealthState::Isolated;
            self.t_isolated = Some(now);
            self.run = 0;
            changes.isolated = true;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(k: u64) -> Instant {
        Instant::of_step(k, 10_000)
    }

    #[test]
    fn samples_round_up_and_saturate() {
        assert_eq!(samples_in(0.05, 0.01), 5);
        assert_eq!(samples_in(0.051, 0.01), 6);
        assert_eq!(samples_in(0.0, 0.01), 0);
        assert_eq!(samples_in(-1.0, 0.01), 0);
        assert_eq!(samples_in(f32::NAN, 0.01), 0);
        assert_eq!(samples_in(1e30, 0.01), u32::MAX);
    }

    #[test]
    fn fig7_sequence_detect_confirm_latch_clear() {
        // Confirm over 3 samples (30 ms), clear after 5 samples (50 ms) without indication.
        let mut s = Supervisor::new(3, 5);
        let mut k = 0;
        let mut step = |s: &mut Supervisor, i: bool| {
            let t = s.update(at(k), i, true);
            k += 1;
            t
        };
        for _ in 0..10 {
            assert_eq!(step(&mut s, false), Transitions::default());
        }
        // k = 10: detection.
        assert!(step(&mut s, true).detected);
        assert_eq!(s.state(), HealthState::Detected);
        assert_eq!(s.t_detected(), Some(at(10)));
        assert!(!step(&mut s, true).isolated);
        assert!(!step(&mut s, true).isolated);
        // k = 13: the indication has lasted 3 periods.
        assert!(step(&mut s, true).isolated);
        assert_eq!(s.state(), HealthState::Isolated);
        assert_eq!(s.t_isolated(), Some(at(13)));
        s.identified();
        assert_eq!(s.state(), HealthState::Identified);
        // Latched: short drops do not clear.
        for _ in 0..4 {
            step(&mut s, false);
        }
        step(&mut s, true);
        assert_eq!(s.state(), HealthState::Identified);
        // Five clean samples: k = 19..23, cleared at k = 23.
        for _ in 0..4 {
            assert!(!step(&mut s, false).cleared);
        }
        assert!(step(&mut s, false).cleared);
        assert_eq!(s.state(), HealthState::Cleared);
        assert_eq!(s.t_cleared(), Some(at(23)));
        assert!(!s.state().excluded());
    }

    #[test]
    fn a_device_still_drifting_is_not_cleared_until_it_rests() {
        // Regression (issue 16): a slow runaway passing through its model's prediction gave
        // no indication for longer than the dwell and was reported cleared while it moved on.
        let mut s = Supervisor::new(0, 5);
        assert!(s.update(at(0), true, true).isolated);
        for k in 1..=20 {
            assert!(!s.update(at(k), false, false).cleared);
        }
        assert_eq!(s.state(), HealthState::Isolated);
        // At rest at k = 21, long after the dwell: cleared at once.
        assert!(s.update(at(21), false, true).cleared);
        assert_eq!(s.t_cleared(), Some(at(21)));
    }

    #[test]
    fn transient_indication_is_not_a_fault() {
        let mut s = Supervisor::new(3, 5);
        assert!(s.update(at(0), true, true).detected);
        assert!(s.update(at(1), true, true) == Transitions::default());
        let t = s.update(at(2), false, true);
        assert!(t.transient);
        assert_eq!(s.state(), HealthState::Healthy);
        assert_eq!(s.t_isolated(), None);
    }

    #[test]
    fn zero_confirmation_isolates_at_detection() {
        let mut s = Supervisor::new(0, 1);
        let t = s.update(at(7), true, true);
        assert!(t.detected && t.isolated);
        assert_eq!(s.t_isolated(), Some(at(7)));
        assert!(s.update(at(8), false, true).cleared);
        // A new fault after clearing starts again from Cleared.
        assert!(s.update(at(9), true, true).detected);
        assert_eq!(s.t_cleared(), None);
    }
}
