//! Fault identification for an isolated actuator (source document section 2.3): the fault's type
//! and size from statistics of the measured position u_ac, the model prediction ŷ and the
//! residual r over a window of samples taken after detection.
//!
//! The classes are tested in this order on each full window:
//! 1. **stuck**: u_ac does not move: its standard deviation is within the sensor noise
//!    tolerance σ_tol. Size: the stuck position, the window mean of u_ac.
//! 2. **runaway**: the residual grows along a straight line (least-squares fit within σ_tol)
//!    by more than 5·σ_tol over the window: the device moves at a constant rate its model does
//!    not. Size: the slope (rad/s). A runaway that reaches its stop inside the window is fitted
//!    on the samples before the stop.
//! 3. **oscillatory failure**: the residual, detrended, crosses zero (with σ_tol hysteresis) at
//!    least four times at regular half periods. Size: amplitude √2·std, and frequency from the
//!    crossing count over the time they span.
//! 4. **loss of efficiency** (where position data shows it: a surface that reaches only part of
//!    its commanded travel): u_ac ≈ k·ŷ by least squares with k < 0.9 and a fit within σ_tol.
//!    Size: the factor k. A loss of aerodynamic efficiency with a healthy actuator is invisible
//!    at component level, as the source document's section 2.1 says.
//!
//! Throttle channels measure the engine's N1, not a surface, and have their own classes
//! ([`engine`]): a lever stuck (N1 holds while the command moves; size: the N1 fraction held)
//! and an engine failure (N1 runs down whatever the lever says; size: the remaining thrust
//! fraction). A throttle is never a runaway, an oscillation or a loss of efficiency here.
//!
//! A result is *confident* once two evaluations on windows [`REEVALUATE_SAMPLES`] apart agree on
//! type and size. The cost is O(window) every [`REEVALUATE_SAMPLES`] samples, and only while a
//! channel is being identified.

use crate::health::FaultType;
use crate::time::Instant;

pub mod engine;

/// Largest identification window, in samples.
pub const ID_CAPACITY: usize = 256;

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
    /// Its size: stuck position (rad; N1 fraction for a throttle), runaway rate (rad/s),
    /// efficiency factor, oscillation amplitude (rad), or an engine's remaining thrust fraction.
    pub value: f32,
    /// The oscillation frequency (Hz) for an oscillatory failure, else zero.
    pub frequency_hz: f32,
    /// True once two evaluations agree.
    pub confident: bool,
    /// When this result was reached.
    pub at: Instant,
}

#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Sample {
    measured: f32,
    predicted: f32,
}

/// Which classes a channel's faults are tested for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Classes {
    /// A control surface: stuck, runaway, oscillatory, loss of efficiency.
    Surface,
    /// An engine, monitored at its N1: stuck lever, engine failure.
    Engine,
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
    since_evaluation: u32,
    result: Option<IdentifiedFault>,
}

struct LineFit {
    slope: f32,
    residual_std: f32,
}

fn mean_and_std(values: impl Iterator<Item = f32> + Clone) -> (f32, f32) {
    let mut count = 0.0f32;
    let mut sum = 0.0f32;
    for v in values.clone() {
        sum += v;
        count += 1.0;
    }
    if count < 1.0 {
        return (0.0, 0.0);
    }
    let mean = sum / count;
    let var = values.map(|v| (v - mean) * (v - mean)).sum::<f32>() / count;
    (mean, libm::sqrtf(var))
}

/// Least-squares line through (k·ts, v_k).
fn fit_line(values: impl Iterator<Item = f32> + Clone, ts_s: f32) -> Option<LineFit> {
    let mut n = 0.0f32;
    let (mut st, mut sv, mut stt, mut stv) = (0.0f32, 0.0f32, 0.0f32, 0.0f32);
    for v in values.clone() {
        let t = n * ts_s;
        st += t;
        sv += v;
        stt += t * t;
        stv += t * v;
        n += 1.0;
    }
    let denominator = n * stt - st * st;
    if n < 3.0 || denominator <= 0.0 {
        return None;
    }
    let slope = (n * stv - st * sv) / denominator;
    let intercept = (sv - slope * st) / n;
    let mut k = 0.0f32;
    let mut squares = 0.0f32;
    for v in values {
        let e = v - (intercept + slope * k * ts_s);
        squares += e * e;
        k += 1.0;
    }
    Some(LineFit {
        slope,
        residual_std: libm::sqrtf(squares / n),
    })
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
        Self {
            classes: Classes::Surface,
            ts_s,
            window: window.clamp(8, ID_CAPACITY),
            // Three standard deviations of noise, and never below f32 rounding of an angle.
            tolerance: (3.0 * noise_sigma).max(1e-5),
            min,
            max,
            samples: heapless::Deque::new(),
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
        match fit_line(residuals, self.ts_s) {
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
        if self.samples.len() >= self.window {
            let _ = self.samples.pop_front();
        }
        // Cannot fail: after the pop above the deque holds fewer than `window` <= capacity.
        let _ = self.samples.push_back(Sample {
            measured,
            predicted,
        });
        if self.samples.len() < self.window || self.result.is_some_and(|r| r.confident) {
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
        let (fault_type, value, frequency_hz) = self.classify()?;
        let confident = self.result.is_some_and(|previous| {
            previous.fault_type == fault_type && self.agrees(fault_type, previous.value, value)
        });
        let result = IdentifiedFault {
            fault_type,
            value,
            frequency_hz,
            confident,
            at: now,
        };
        self.result = Some(result);
        Some(result)
    }

    fn agrees(&self, fault_type: FaultType, a: f32, b: f32) -> bool {
        let difference = libm::fabsf(a - b);
        match fault_type {
            FaultType::Stuck => difference <= self.tolerance,
            FaultType::EngineFailure => difference <= engine::FRACTION_AGREEMENT,
            _ => difference <= 0.1 * libm::fabsf(a).max(libm::fabsf(b)),
        }
    }

    fn all(&self) -> impl Iterator<Item = &Sample> + Clone + '_ {
        let (front, back) = self.samples.as_slices();
        front.iter().chain(back)
    }

    fn measured(&self) -> impl Iterator<Item = f32> + Clone + '_ {
        self.all().map(|s| s.measured)
    }

    fn classify(&self) -> Option<(FaultType, f32, f32)> {
        if self.classes == Classes::Engine {
            let samples = self.all().map(|s| (s.measured, s.predicted));
            return engine::classify(samples, self.ts_s, self.tolerance, self.min)
                .map(|(fault_type, value)| (fault_type, value, 0.0));
        }
        let tol = self.tolerance;
        let (mean, std) = mean_and_std(self.measured());
        if std <= tol {
            return Some((FaultType::Stuck, mean, 0.0));
        }
        if let Some(rate) = self.runaway_rate() {
            return Some((FaultType::Runaway, rate, 0.0));
        }
        if let Some((amplitude, frequency)) = self.oscillation() {
            return Some((FaultType::Oscillatory, amplitude, frequency));
        }
        self.efficiency()
            .map(|factor| (FaultType::LossOfEfficiency, factor, 0.0))
    }

    fn at_stop(&self, v: f32) -> bool {
        v <= self.min + self.tolerance || v >= self.max - self.tolerance
    }

    fn runaway_rate(&self) -> Option<f32> {
        let tol = self.tolerance;
        // The moving part: up to the first sample at a stop, if the window starts away from it.
        let moving = self
            .measured()
            .position(|v| self.at_stop(v))
            .unwrap_or(self.samples.len());
        // A runaway that has reached its stop stays there; a signal that leaves the stop again
        // is something else. And a short stretch of anything is nearly straight: fit at least
        // a quarter of a window.
        let stays = self.measured().skip(moving).all(|v| self.at_stop(v));
        if !stays || moving < 8 || moving < self.window / 4 {
            return None;
        }
        // The residual, not the position: a healthy device commanded along a ramp moves in a
        // straight line too, but its model follows it.
        let residuals = self.all().take(moving).map(|s| s.measured - s.predicted);
        let fit = fit_line(residuals, self.ts_s)?;
        let span_s = moving as f32 * self.ts_s;
        if fit.residual_std <= 1.5 * tol && libm::fabsf(fit.slope) * span_s >= 5.0 * tol {
            Some(fit.slope)
        } else {
            None
        }
    }

    fn oscillation(&self) -> Option<(f32, f32)> {
        let tol = self.tolerance;
        let residuals = self.all().map(|s| s.measured - s.predicted);
        let fit = fit_line(residuals.clone(), self.ts_s)?;
        let (mean, _) = mean_and_std(residuals.clone());
        let centre_t = 0.5 * (self.samples.len() as f32 - 1.0) * self.ts_s;
        let detrended = residuals
            .enumerate()
            .map(move |(k, r)| r - mean - fit.slope * (k as f32 * self.ts_s - centre_t));
        let (_, std) = mean_and_std(detrended.clone());
        let amplitude = core::f32::consts::SQRT_2 * std;
        if amplitude < 3.0 * tol {
            return None;
        }
        // Zero crossings with hysteresis: a crossing counts once the signal is past ±tol.
        let mut sign = 0i8;
        let mut crossings = 0u32;
        let (mut first, mut last) = (0usize, 0usize);
        let (mut shortest, mut longest) = (usize::MAX, 0usize);
        for (k, v) in detrended.enumerate() {
            let now = if v > tol {
                1
            } else if v < -tol {
                -1
            } else {
                continue;
            };
            if sign != 0 && now != sign {
                if crossings == 0 {
                    first = k;
                } else {
                    let half_period = k.saturating_sub(last);
                    shortest = shortest.min(half_period);
                    longest = longest.max(half_period);
                }
                crossings = crossings.saturating_add(1);
                last = k;
            }
            sign = now;
        }
        if crossings < 4 || longest > 2usize.saturating_mul(shortest).saturating_add(2) {
            return None;
        }
        let span_s = last.saturating_sub(first) as f32 * self.ts_s;
        if span_s <= 0.0 {
            return None;
        }
        let frequency = crossings.saturating_sub(1) as f32 / (2.0 * span_s);
        Some((amplitude, frequency))
    }

    fn efficiency(&self) -> Option<f32> {
        let tol = self.tolerance;
        let (mut sxy, mut syy, mut n) = (0.0f32, 0.0f32, 0.0f32);
        for s in self.all() {
            sxy += s.measured * s.predicted;
            syy += s.predicted * s.predicted;
            n += 1.0;
        }
        if n < 1.0 || libm::sqrtf(syy / n) < 10.0 * tol {
            return None;
        }
        let factor = sxy / syy;
        let misfit = self
            .all()
            .map(|s| {
                let e = s.measured - factor * s.predicted;
                e * e
            })
            .sum::<f32>()
            / n;
        if (0.0..0.9).contains(&factor) && libm::sqrtf(misfit) <= 1.5 * tol {
            Some(factor)
        } else {
            None
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TS: f32 = 0.01;
    const SIGMA: f32 = 0.0003;

    use crate::fdd::test_noise::Noise;

    fn identify(signal: impl FnMut(f32) -> (f32, f32)) -> Option<IdentifiedFault> {
        identify_with(Identifier::new(100, TS, SIGMA, -0.35, 0.35), signal)
    }

    fn identify_with(
        mut id: Identifier,
        mut signal: impl FnMut(f32) -> (f32, f32),
    ) -> Option<IdentifiedFault> {
        let mut noise = Noise(0x9e37_79b9_7f4a_7c15);
        let mut result = None;
        for k in 0..400u64 {
            let t = k as f32 * TS;
            let (measured, predicted) = signal(t);
            if let Some(r) = id.push(
                Instant::of_step(k, 10_000),
                measured + noise.next(SIGMA),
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

    #[test]
    fn stuck_position_within_a_tenth_of_a_degree() {
        let stuck = 0.087; // 5 degrees
        let r = identify(|t| (stuck, 0.05 * libm::sinf(2.0 * t))).unwrap();
        assert_eq!(r.fault_type, FaultType::Stuck);
        assert!(r.confident);
        assert!((r.value - stuck).abs() < 0.1f32.to_radians(), "{}", r.value);
        // First result at the full window (100 samples), confirmed 8 samples later.
        assert_eq!(r.at, Instant::of_step(99 + 8, 10_000));
    }

    #[test]
    fn runaway_rate_and_runaway_into_the_stop() {
        let rate = 0.05; // rad/s
        let r = identify(|t| (-0.1 + rate * t, 0.0)).unwrap();
        assert_eq!(r.fault_type, FaultType::Runaway);
        assert!((r.value - rate).abs() < 0.05 * rate, "{}", r.value);
        // Reaches the +0.35 stop after 0.5 s, inside the first window.
        let fast = 0.5;
        let r = identify(|t| ((0.1 + fast * t).min(0.35), 0.0)).unwrap();
        assert_eq!(r.fault_type, FaultType::Runaway);
        assert!((r.value - fast).abs() < 0.05 * fast, "{}", r.value);
    }

    #[test]
    fn a_runaway_into_a_narrowed_stop_is_a_runaway_not_a_stuck_surface() {
        // At the 0.16 stop after 0.37 s, more than a quarter of the window in.
        let fast = 0.3;
        let signal = |t: f32| ((0.05 + fast * t).min(0.16), 0.0);
        let mut narrowed = Identifier::new(100, TS, SIGMA, -0.35, 0.35);
        narrowed.set_travel(-0.16, 0.16);
        narrowed.set_travel(f32::NAN, 0.1);
        narrowed.set_travel(0.2, -0.2);
        let r = identify_with(narrowed, signal).unwrap();
        assert_eq!(r.fault_type, FaultType::Runaway);
        assert!((r.value - fast).abs() < 0.05 * fast, "{}", r.value);
        // Against the full travel the same signal ends as a surface stuck at 0.16.
        let r = identify(signal).unwrap();
        assert_eq!(r.fault_type, FaultType::Stuck, "{r:?}");
    }

    #[test]
    fn oscillation_amplitude_and_frequency() {
        let (amplitude, frequency) = (0.02f32, 3.0f32);
        let omega = 2.0 * core::f32::consts::PI * frequency;
        // Liquid failure: the oscillation adds to the commanded motion.
        let r = identify(|t| {
            let commanded = 0.03 * libm::sinf(0.5 * t);
            (commanded + amplitude * libm::sinf(omega * t), commanded)
        })
        .unwrap();
        assert_eq!(r.fault_type, FaultType::Oscillatory);
        assert!(
            (r.frequency_hz - frequency).abs() < 0.15 * frequency,
            "{}",
            r.frequency_hz
        );
        assert!((r.value - amplitude).abs() < 0.1 * amplitude, "{}", r.value);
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
        for k in 0..300u64 {
            let predicted = 0.1 * libm::sinf(3.0 * k as f32 * TS);
            // Healthy: the position follows the model up to noise; no class fits.
            let r = id.push(Instant::ZERO, predicted + noise.next(SIGMA), predicted);
            assert!(r.is_none(), "{r:?}");
        }
        assert!(id.push(Instant::ZERO, f32::NAN, 0.0).is_none());
        assert!(id.push(Instant::ZERO, f32::INFINITY, 0.0).is_none());
    }
}
