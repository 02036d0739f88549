//! Fault identification for an isolated input (source document section 2.3, issue 16 item 1):
//! the fault's type, its size and a confidence, from the measured position u_ac and the model
//! prediction ŷ over the samples taken since detection.
//!
//! An [`Identifier`] keeps two windows per channel, both fixed-capacity: the configured
//! identification window at the FCC rate (at most [`ID_CAPACITY`] samples) and a long window
//! of block means, [`LONG_CAPACITY`] blocks of about [`LONG_RATE_HZ`] each (ten seconds), for
//! the faults one second cannot tell: slow runaways and slow oscillations. The classes are a
//! surface's ([`surface`]: stuck, runaway, runaway then stuck, oscillatory with its clipping,
//! loss of efficiency, disconnected) or a throttle's ([`engine`]: stuck lever, engine failure),
//! each with its size in the input's unit (rad, rad/s, Hz; a fraction for throttles).
//!
//! A result is *confident* once two evaluations [`REEVALUATE_SAMPLES`] apart agree on type and
//! size (and frequency). A confident runaway is still watched: when it comes to rest it
//! becomes a runaway then stuck, with the rate it ran at and where it stopped. The cost is
//! O(window) every [`REEVALUATE_SAMPLES`] samples (O(window × bins) for the spectral search),
//! and only while a channel is excluded.

use crate::health::FaultType;
use crate::time::Instant;

pub mod engine;
pub mod spectral;
pub mod stats;
pub mod surface;

pub use stats::mean_and_std;

/// Largest identification window, in samples.
pub const ID_CAPACITY: usize = 256;

/// Blocks the long window holds.
pub const LONG_CAPACITY: usize = 256;

/// The long window's block rate (Hz), as near as a whole number of FCC samples allows.
pub const LONG_RATE_HZ: f32 = 25.0;

/// Samples between two evaluations of a full window.
pub const REEVALUATE_SAMPLES: u32 = 8;

/// The residual drift, in noise tolerances over the clearing dwell, below which a device is
/// at rest ([`Identifier::at_rest`]). The slope of a line fitted to n samples of white noise
/// σ has a standard deviation of σ·√(12/n)/span, so over 100 samples a drift of 0.75
/// tolerances (2.25σ of the configured noise, 1.35σ of a 0.5 mrad sensor) is four to seven
/// standard deviations of the fit's own noise, while a 0.05°/s runaway drifts 0.97 tolerances
/// over a 1 s dwell.
pub const REST_DRIFT_TOLERANCES: f32 = 0.75;

/// An identified fault.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IdentifiedFault {
    /// The fault's type.
    pub fault_type: FaultType,
    /// Its size: stuck position (rad; N1 fraction for a throttle), runaway rate (rad/s, also
    /// for a runaway then stuck), efficiency factor, oscillation amplitude (rad), a floating
    /// surface's mean position (rad), or an engine's remaining thrust fraction.
    pub value: f32,
    /// The oscillation frequency (Hz) for an oscillatory failure, else zero.
    pub frequency_hz: f32,
    /// Where a runaway then stuck came to rest (rad), else zero.
    pub stop_position: f32,
    /// An oscillation clipped against a stop (a half-wave).
    pub clipped: bool,
    /// How well the class's model fits, in [0, 1] ([`surface`]).
    pub confidence: f32,
    /// True once two evaluations agree.
    pub confident: bool,
    /// When this result was reached.
    pub at: Instant,
}

/// One evaluation's class and size, before the agreement of two makes it confident.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Finding {
    pub fault_type: FaultType,
    pub value: f32,
    pub frequency_hz: f32,
    pub stop_position: f32,
    pub clipped: bool,
    pub confidence: f32,
}

/// One sample (or block mean) of the measured position and the model's prediction.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Sample {
    pub measured: f32,
    pub predicted: f32,
}

/// Which classes a channel's faults are tested for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Classes {
    /// A control surface ([`surface`]).
    Surface,
    /// An engine, monitored at its N1 ([`engine`]).
    Engine,
}

/// The block mean being accumulated for the long window.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Block {
    measured: f32,
    predicted: f32,
    count: u32,
}

/// The identification of one channel.
#[derive(Clone, Debug)]
pub struct Identifier {
    classes: Classes,
    ts_s: f32,
    window: usize,
    tolerance: f32,
    min: f32,
    max: f32,
    samples: heapless::Deque<Sample, ID_CAPACITY>,
    block_samples: u32,
    block: Block,
    long: heapless::Deque<Sample, LONG_CAPACITY>,
    since_evaluation: u32,
    result: Option<IdentifiedFault>,
}

impl Identifier {
    /// Moves the stops to `min..=max` (an actuator whose travel is scheduled, as the rudder's
    /// with airspeed); a pair that is not finite or is inverted is ignored.
    pub fn set_travel(&mut self, min: f32, max: f32) {
        if min.is_finite() && max.is_finite() && min <= max {
            (self.min, self.max) = (min, max);
        }
    }

    /// An identifier over `window` samples (at most [`ID_CAPACITY`]) at sample time `ts_s`, for a
    /// position sensor of noise standard deviation `noise_sigma`, on an actuator with travel
    /// `min..=max`.
    pub fn new(window: usize, ts_s: f32, noise_sigma: f32, min: f32, max: f32) -> Self {
        let per_block = libm::roundf(1.0 / (ts_s * LONG_RATE_HZ));
        Self {
            classes: Classes::Surface,
            ts_s,
            window: window.clamp(8, ID_CAPACITY),
            // Three standard deviations of noise, and never below f32 rounding of an angle.
            tolerance: (3.0 * noise_sigma).max(1e-5),
            min,
            max,
            samples: heapless::Deque::new(),
            block_samples: if (1.0..1e3).contains(&per_block) {
                per_block as u32
            } else {
                1
            },
            block: Block::default(),
            long: heapless::Deque::new(),
            since_evaluation: 0,
            result: None,
        }
    }

    /// An identifier for an engine's throttle channel (N1 fraction, lever travel 0..=1), with
    /// the engine classes of [`engine`]; otherwise as [`Identifier::new`].
    pub fn engine(window: usize, ts_s: f32, noise_sigma: f32) -> Self {
        Self {
            classes: Classes::Engine,
            ..Self::new(window, ts_s, noise_sigma, 0.0, 1.0)
        }
    }

    /// Forgets everything: called when a new fault is detected.
    pub fn reset(&mut self) {
        self.samples.clear();
        self.long.clear();
        self.block = Block::default();
        self.since_evaluation = 0;
        self.result = None;
    }

    /// The latest result, if any.
    pub fn result(&self) -> Option<IdentifiedFault> {
        self.result
    }

    /// True unless the last `samples` residuals (at most a window's) drift along a line by
    /// more than [`REST_DRIFT_TOLERANCES`] noise tolerances over their span: the device is at
    /// rest against its model, as the clearing of a fault needs
    /// ([`crate::fdd::supervision`]). A throttle is always at rest here: its model is only
    /// approximate in spool transients and it has no runaway to tell from them.
    pub fn at_rest(&self, samples: usize) -> bool {
        if self.classes == Classes::Engine {
            return true;
        }
        let n = samples.min(self.samples.len());
        let skip = self.samples.len().saturating_sub(n);
        let residuals = self.all().skip(skip).map(|s| s.measured - s.predicted);
        match stats::fit_line(residuals, self.ts_s) {
            Some(fit) => {
                let span_s = n.saturating_sub(1) as f32 * self.ts_s;
                libm::fabsf(fit.slope) * span_s <= REST_DRIFT_TOLERANCES * self.tolerance
            }
            None => true,
        }
    }

    /// Adds the sample of step `now`; returns the result when it changes.
    pub fn push(&mut self, now: Instant, measured: f32, predicted: f32) -> Option<IdentifiedFault> {
        if !(measured.is_finite() && predicted.is_finite()) {
            return None;
        }
        self.record(Sample {
            measured,
            predicted,
        });
        if self.samples.len() < self.window {
            return None;
        }
        // The first evaluation at the sample that fills the window, then every
        // REEVALUATE_SAMPLES, whether or not the last one found a class.
        if self.since_evaluation > 0 {
            self.since_evaluation = self.since_evaluation.saturating_add(1);
            if self.since_evaluation <= REEVALUATE_SAMPLES {
                return None;
            }
        }
        self.since_evaluation = 1;
        match self.result {
            Some(previous) if previous.confident => self.watch(previous, now),
            previous => {
                let found = self.classify()?;
                let confident = previous.is_some_and(|p| self.agrees(&p, &found));
                let result = identified(found, confident, now);
                self.result = Some(result);
                Some(result)
            }
        }
    }

    /// A confident runaway that has come to rest becomes a runaway then stuck, and one at
    /// rest follows its stop where the stop is scheduled and creeps (the rudder's, with
    /// airspeed); every other confident result stands.
    fn watch(&mut self, previous: IdentifiedFault, now: Instant) -> Option<IdentifiedFault> {
        if previous.fault_type == FaultType::RunawayThenStuck {
            let (position, std) = mean_and_std(self.all().map(|s| s.measured));
            if std > self.tolerance
                || libm::fabsf(position - previous.stop_position) <= self.tolerance
            {
                return None;
            }
            let result = IdentifiedFault {
                stop_position: position,
                at: now,
                ..previous
            };
            self.result = Some(result);
            return Some(result);
        }
        if previous.fault_type != FaultType::Runaway {
            return None;
        }
        let found = self.classify()?;
        if found.fault_type != FaultType::RunawayThenStuck {
            return None;
        }
        let result = identified(found, true, now);
        self.result = Some(result);
        Some(result)
    }

    fn record(&mut self, sample: Sample) {
        if self.samples.len() >= self.window {
            let _ = self.samples.pop_front();
        }
        // Cannot fail: after the pop above the deque holds fewer than `window` <= capacity.
        let _ = self.samples.push_back(sample);
        self.block.measured += sample.measured;
        self.block.predicted += sample.predicted;
        self.block.count = self.block.count.saturating_add(1);
        if self.block.count >= self.block_samples {
            let n = self.block.count as f32;
            if self.long.is_full() {
                let _ = self.long.pop_front();
            }
            let _ = self.long.push_back(Sample {
                measured: self.block.measured / n,
                predicted: self.block.predicted / n,
            });
            self.block = Block::default();
        }
    }

    fn agrees(&self, previous: &IdentifiedFault, found: &Finding) -> bool {
        let close = |a: f32, b: f32, fraction: f32| {
            libm::fabsf(a - b) <= fraction * libm::fabsf(a).max(libm::fabsf(b))
        };
        if previous.fault_type != found.fault_type {
            return false;
        }
        let difference = libm::fabsf(previous.value - found.value);
        match found.fault_type {
            FaultType::Stuck | FaultType::Disconnected => difference <= self.tolerance,
            FaultType::EngineFailure => difference <= engine::FRACTION_AGREEMENT,
            FaultType::Oscillatory => {
                close(previous.value, found.value, 0.1)
                    && close(previous.frequency_hz, found.frequency_hz, 0.05)
            }
            _ => close(previous.value, found.value, 0.1),
        }
    }

    fn all(&self) -> impl Iterator<Item = &Sample> + Clone + '_ {
        let (front, back) = self.samples.as_slices();
        front.iter().chain(back)
    }

    fn classify(&self) -> Option<Finding> {
        if self.classes == Classes::Engine {
            let samples = self.all().map(|s| (s.measured, s.predicted));
            return engine::classify(samples, self.ts_s, self.tolerance, self.min).map(
                |(fault_type, value)| Finding {
                    fault_type,
                    value,
                    frequency_hz: 0.0,
                    stop_position: 0.0,
                    clipped: false,
                    confidence: 1.0,
                },
            );
        }
        let (front, back) = self.samples.as_slices();
        let (long_front, long_back) = self.long.as_slices();
        let raw = spectral::Sampling {
            dt_s: self.ts_s,
            block: 1,
            ts_s: self.ts_s,
        };
        surface::Surface {
            short: surface::Window {
                front,
                back,
                sampling: raw,
            },
            long: surface::Window {
                front: long_front,
                back: long_back,
                sampling: spectral::Sampling {
                    dt_s: self.ts_s * self.block_samples as f32,
                    block: self.block_samples,
                    ts_s: self.ts_s,
                },
            },
            tolerance: self.tolerance,
            min: self.min,
            max: self.max,
        }
        .classify()
    }
}

fn identified(found: Finding, confident: bool, at: Instant) -> IdentifiedFault {
    IdentifiedFault {
        fault_type: found.fault_type,
        value: found.value,
        frequency_hz: found.frequency_hz,
        stop_position: found.stop_position,
        clipped: found.clipped,
        confidence: found.confidence,
        confident,
        at,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TS: f32 = 0.01;
    /// The configured noise (the tolerance is three of it) and the sensor's, which is larger
    /// (the plant's LVDTs, `host/src/plant/sensors.rs`).
    const SIGMA: f32 = 0.0003;
    const SENSOR_SIGMA: f32 = 0.0005;
    const PI2: f32 = 2.0 * core::f32::consts::PI;

    use crate::fdd::test_noise::Noise;

    fn identify(signal: impl FnMut(f32) -> (f32, f32)) -> Option<IdentifiedFault> {
        identify_with(Identifier::new(100, TS, SIGMA, -0.35, 0.35), 400, signal)
    }

    /// Feeds `steps` samples of `signal(t)` = (measured, predicted) with sensor noise; the
    /// first confident result, or the last one.
    fn identify_with(
        mut id: Identifier,
        steps: u64,
        mut signal: impl FnMut(f32) -> (f32, f32),
    ) -> Option<IdentifiedFault> {
        let mut noise = Noise(0x9e37_79b9_7f4a_7c15);
        let mut result = None;
        for k in 0..steps {
            let t = k as f32 * TS;
            let (measured, predicted) = signal(t);
            if let Some(r) = id.push(
                Instant::of_step(k, 10_000),
                measured + noise.next(SENSOR_SIGMA),
                predicted,
            ) {
                result = Some(r);
                if r.confident {
                    break;
                }
            }
        }
        result
    }

    fn within(value: f32, truth: f32, fraction: f32) -> bool {
        (value - truth).abs() <= fraction * truth.abs()
    }

    #[test]
    fn stuck_position_within_a_tenth_of_a_degree() {
        let stuck = 0.087; // 5 degrees
        let r = identify(|t| (stuck, 0.05 * libm::sinf(2.0 * t))).unwrap();
        assert_eq!(r.fault_type, FaultType::Stuck);
        assert!(r.confident && r.confidence > 0.0);
        assert!((r.value - stuck).abs() < 0.1f32.to_radians(), "{}", r.value);
        // First result at the full window (100 samples), confirmed 8 samples later.
        assert_eq!(r.at, Instant::of_step(99 + 8, 10_000));
    }

    #[test]
    fn runaway_rate_signed_while_it_moves() {
        for rate in [0.05f32, -0.05, 0.0873] {
            let r = identify(|t| (-0.1f32.copysign(rate) + rate * t, 0.0)).unwrap();
            assert_eq!(r.fault_type, FaultType::Runaway);
            assert!(r.confident && r.confidence > 0.99, "{r:?}");
            assert!(within(r.value, rate, 0.05), "{rate}: {}", r.value);
        }
    }

    #[test]
    fn slow_runaway_down_to_five_hundredths_of_a_degree_a_second_is_a_runaway() {
        // 0.05°/s moves 0.9 mrad in a second, under two sensor standard deviations: the rate
        // is found on the long window, while it still moves, within 5 %.
        for rate_deg_s in [0.05f32, -0.05, 0.2] {
            let rate = rate_deg_s.to_radians();
            let r = identify_with(Identifier::new(100, TS, SIGMA, -0.35, 0.35), 1500, |t| {
                (0.02 + rate * t, 0.0)
            })
            .unwrap();
            assert_eq!(r.fault_type, FaultType::Runaway, "{rate_deg_s}: {r:?}");
            assert!(r.confident);
            assert!(
                within(r.value, rate, 0.05),
                "{rate_deg_s}: {}",
                r.value.to_degrees()
            );
            // Identified before 12 s: it has moved less than 0.6 degrees by then.
            assert!(r.at.as_secs_f64() < 12.0, "{r:?}");
        }
    }

    #[test]
    fn runaway_into_a_stop_is_runaway_then_stuck_with_both_values() {
        // 0.5 rad/s from 0.1: at the +0.35 stop after 0.5 s.
        let fast = 0.5;
        let r = identify(|t| ((0.1 + fast * t).min(0.35), 0.0)).unwrap();
        assert_eq!(r.fault_type, FaultType::RunawayThenStuck, "{r:?}");
        assert!(within(r.value, fast, 0.05), "{}", r.value);
        assert!(
            (r.stop_position - 0.35).abs() < 0.1f32.to_radians(),
            "{r:?}"
        );
        // At a narrowed stop (0.16) and jammed mid-travel alike: where it came to rest.
        let signal = |t: f32| ((0.05 + 0.3 * t).min(0.16), 0.0);
        let mut narrowed = Identifier::new(100, TS, SIGMA, -0.35, 0.35);
        narrowed.set_travel(-0.16, 0.16);
        narrowed.set_travel(f32::NAN, 0.1);
        narrowed.set_travel(0.2, -0.2);
        for id in [narrowed, Identifier::new(100, TS, SIGMA, -0.35, 0.35)] {
            let r = identify_with(id, 400, signal).unwrap();
            assert_eq!(r.fault_type, FaultType::RunawayThenStuck, "{r:?}");
            assert!(within(r.value, 0.3, 0.05), "{}", r.value);
            assert!(
                (r.stop_position - 0.16).abs() < 0.1f32.to_radians(),
                "{r:?}"
            );
        }
    }

    #[test]
    fn a_confident_runaway_that_reaches_its_stop_becomes_runaway_then_stuck() {
        // 0.1 rad/s from 0: a runaway at 1.08 s, at the 0.35 stop at 3.5 s.
        let mut id = Identifier::new(100, TS, SIGMA, -0.35, 0.35);
        let mut noise = Noise(5);
        let mut types = heapless::Vec::<FaultType, 8>::new();
        for k in 0..600u64 {
            let t = k as f32 * TS;
            let measured = (0.1 * t).min(0.35) + noise.next(SENSOR_SIGMA);
            if let Some(r) = id.push(Instant::of_step(k, 10_000), measured, 0.0) {
                if r.confident && types.last() != Some(&r.fault_type) {
                    let _ = types.push(r.fault_type);
                }
            }
        }
        assert_eq!(types, [FaultType::Runaway, FaultType::RunawayThenStuck]);
        let r = id.result().unwrap();
        assert!(within(r.value, 0.1, 0.05) && (r.stop_position - 0.35).abs() < 1e-3);
    }

    /// An oscillation of amplitude `a` at `hz`, liquid (on a commanded motion the model
    /// follows) or solid (alone, the model at neutral), for `seconds`.
    fn oscillation(a: f32, hz: f32, liquid: bool, seconds: f32) -> IdentifiedFault {
        let steps = (seconds / TS) as u64;
        identify_with(Identifier::new(100, TS, SIGMA, -0.35, 0.35), steps, |t| {
            let commanded = if liquid {
                0.03 * libm::sinf(0.5 * t)
            } else {
                0.0
            };
            (commanded + a * libm::sinf(PI2 * hz * t), commanded)
        })
        .unwrap()
    }

    #[test]
    fn oscillation_amplitude_and_frequency_from_a_third_of_a_hertz_to_point_four_of_the_rate() {
        // (amplitude rad, frequency Hz): 0.3 Hz needs 5 s for 1.5 periods; 39 Hz is 0.39 of
        // the 100 Hz rate. Amplitude within 10 %, frequency within 5 %.
        let cases = [
            (0.02f32, 0.3f32),
            (0.035, 0.7),
            (0.035, 2.0),
            (0.01, 5.0),
            (0.005, 15.0),
            (0.005, 39.0),
        ];
        for (a, hz) in cases {
            for liquid in [true, false] {
                let r = oscillation(a, hz, liquid, 12.0);
                assert_eq!(r.fault_type, FaultType::Oscillatory, "{hz} Hz: {r:?}");
                assert!(r.confident && !r.clipped, "{r:?}");
                assert!(within(r.frequency_hz, hz, 0.05), "{hz} Hz: {r:?}");
                assert!(within(r.value, a, 0.1), "{hz} Hz: {r:?}");
                // Identified within 2 s or 2.5 periods of the long window, whichever is later.
                let by = (2.0f32).max(2.5 / hz) as f64 + 0.2;
                assert!(r.at.as_secs_f64() <= by, "{hz} Hz at {:?}", r.at);
            }
        }
    }

    #[test]
    fn half_wave_against_a_stop_is_flagged_clipped_with_the_sine_it_was_cut_from() {
        // A spoiler (travel 0..0.7) at neutral oscillating 0.03 rad at 0.7 Hz and 2 Hz: only
        // the upper half-wave passes the stop.
        for hz in [0.7f32, 2.0] {
            let id = Identifier::new(100, TS, SIGMA, 0.0, 0.7);
            let r = identify_with(id, 1200, |t| {
                ((0.03 * libm::sinf(PI2 * hz * t)).max(0.0), 0.0)
            })
            .unwrap();
            assert_eq!(r.fault_type, FaultType::Oscillatory, "{r:?}");
            assert!(r.clipped, "{r:?}");
            assert!(within(r.frequency_hz, hz, 0.05), "{r:?}");
            assert!(within(r.value, 0.03, 0.1), "{r:?}");
        }
    }

    #[test]
    fn floating_surface_is_disconnected_not_a_runaway_or_stuck() {
        // Disconnected: it settles (τ 0.3 s) at −1.7° from +1°, then wanders with the angle
        // of attack (0.2° at 0.06 Hz), its command a manoeuvre it ignores.
        let float = -0.03f32;
        let r = identify_with(Identifier::new(100, TS, SIGMA, -0.35, 0.35), 1200, |t| {
            let settle = float + (0.0175 - float) * libm::expf(-t / 0.3);
            let wander = 0.0035 * libm::sinf(0.4 * t);
            (settle + wander, 0.05 * libm::sinf(1.5 * t))
        })
        .unwrap();
        assert_eq!(r.fault_type, FaultType::Disconnected, "{r:?}");
        assert!(r.confident && r.confidence > 0.5, "{r:?}");
        // Where it floats over the last second: −0.03 and the wander, under 0.0035.
        assert!((r.value - float).abs() < 0.0035, "{r:?}");
        // Not before the observation a 0.3 Hz oscillation needs.
        assert!(r.at.as_secs_f64() >= surface::FLOAT_OBSERVATION_S as f64);
    }

    #[test]
    fn loss_of_efficiency_factor() {
        let factor = 0.5;
        let r = identify(|t| {
            let predicted = 0.1 * libm::sinf(3.0 * t);
            (factor * predicted, predicted)
        })
        .unwrap();
        assert_eq!(r.fault_type, FaultType::LossOfEfficiency);
        assert!((r.value - factor).abs() < 0.03, "{}", r.value);
    }

    #[test]
    fn noise_alone_is_not_identified_and_bad_samples_are_ignored() {
        let mut id = Identifier::new(100, TS, SIGMA, -0.35, 0.35);
        let mut noise = Noise(7);
        for k in 0..1200u64 {
            let predicted = 0.1 * libm::sinf(3.0 * k as f32 * TS);
            // Healthy: the position follows the model up to noise; no class fits.
            let r = id.push(
                Instant::ZERO,
                predicted + noise.next(SENSOR_SIGMA),
                predicted,
            );
            assert!(r.is_none(), "{r:?}");
        }
        assert!(id.push(Instant::ZERO, f32::NAN, 0.0).is_none());
        assert!(id.push(Instant::ZERO, f32::INFINITY, 0.0).is_none());
    }

    #[test]
    fn a_drifting_residual_is_not_at_rest() {
        let mut id = Identifier::new(100, TS, SIGMA, -0.35, 0.35);
        let mut noise = Noise(3);
        for _ in 0..100u64 {
            let _ = id.push(Instant::ZERO, noise.next(SENSOR_SIGMA), 0.0);
        }
        assert!(id.at_rest(100));
        // 0.05°/s: 0.87 mrad over the second, above 0.75 of the 0.9 mrad tolerance.
        for k in 0..100u64 {
            let t = k as f32 * TS;
            let _ = id.push(
                Instant::ZERO,
                0.05f32.to_radians() * t + noise.next(SENSOR_SIGMA),
                0.0,
            );
        }
        assert!(!id.at_rest(100));
    }
}
