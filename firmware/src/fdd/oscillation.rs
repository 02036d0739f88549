//! The oscillatory-failure (OFC) monitor, in the style of Airbus's in-service monitoring
//! (Goupil, "Oscillatory failure case detection in the A380 electrical flight control system
//! by analytical redundancy", Control Engineering Practice 18, 2010/2011): beside the energy
//! evaluator, each surface channel counts the residual's oscillations and indicates a fault
//! once it has seen enough of them, whatever their frequency.
//!
//! The residual r_k of eq. (9) is first washed out by a first-order high-pass at a fifth of
//! the lowest monitored frequency, r̃_k = a·(r̃_{k−1} + r_k − r_{k−1}), a = τ/(τ + Ts),
//! τ = 1/(2π f_c): a solid oscillation about a position away from the command, or a stuck
//! surface's offset, leaves a mean the counter must not need to cross (the offset decays with
//! τ ≈ 1.6 s at f_c = 0.1 Hz; the energy evaluator sees such a fault at once anyway), while
//! the washout passes 0.5 Hz at 98 % of its amplitude.
//!
//! A *lobe* is a stretch of r̃ of one sign, with hysteresis: the sign changes only when r̃
//! passes ∓A/2 (half the amplitude threshold A), so noise about a zero crossing never splits
//! a lobe. A lobe *counts* when |r̃| reaches A within it, and when it is neither longer than
//! the half period of the lowest frequency (with a quarter of margin) nor shorter than half
//! the half period of the highest. Counted lobes alternate in sign by construction; a lobe
//! that does not count, or a lobe that lasts too long, sets the count back to zero. The
//! channel is *oscillating* while the count is at least N ([`OscillationConfig::half_periods`]).
//!
//! Why N = 5 detects within 3 periods: the fault's first lobe counts once it reaches A, a
//! quarter period at most after onset for an oscillation of amplitude A; each further lobe a
//! half period later; the fifth at most 2.25 periods after onset. A lobe that began before the
//! fault (noise never reaches A/2, so only after a lobe has expired) is dropped at expiry, so
//! the fault's first lobe starts fresh. An oscillation stops being indicated one lobe length
//! after it ends.

use serde::{Deserialize, Serialize};

/// The OFC monitor of the whole FDD system: one value for every surface channel.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct OscillationConfig {
    /// False: no channel counts oscillations (the energy evaluator alone decides).
    pub enabled: bool,
    /// The amplitude threshold A (rad) a lobe of the washed-out residual must reach.
    pub amplitude_rad: f32,
    /// The lowest monitored frequency (Hz): it bounds a lobe's length.
    pub min_frequency_hz: f32,
    /// The highest monitored frequency (Hz): at most 0.45 of the FCC rate.
    pub max_frequency_hz: f32,
    /// N: counted half periods that make an oscillation (2 to 5, so within 3 periods).
    pub half_periods: u8,
}

/// Why an OFC monitor declaration was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OscillationConfigError {
    /// The amplitude threshold is not positive and finite.
    Amplitude,
    /// The band is not 0 < min < max ≤ 0.45 × the FCC rate.
    Band,
    /// N is outside 2..=5.
    HalfPeriods,
}

impl core::fmt::Display for OscillationConfigError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(match self {
            OscillationConfigError::Amplitude => {
                "oscillation: amplitude_rad must be positive and finite"
            }
            OscillationConfigError::Band => {
                "oscillation: the band needs 0 < min_frequency_hz < max_frequency_hz <= 0.45 \
                 of the FCC rate"
            }
            OscillationConfigError::HalfPeriods => "oscillation: half_periods must be 2 to 5",
        })
    }
}

impl OscillationConfig {
    /// The standard monitor at sample time `ts_s`: A = 0.1° (six times the position sensor's
    /// noise at the hysteresis, and below the 0.23° amplitude the energy evaluator needs), a
    /// band of 0.5 to 15 Hz (to 0.45 of the FCC rate where that is lower), N = 5.
    pub fn standard(ts_s: f32) -> Self {
        Self {
            enabled: true,
            amplitude_rad: 0.1f32.to_radians(),
            min_frequency_hz: 0.5,
            max_frequency_hz: 15.0f32.min(0.45 / ts_s),
            half_periods: 5,
        }
    }

    /// Checks the declaration against the FCC's sample time `ts_s`.
    pub fn validate(&self, ts_s: f32) -> Result<(), OscillationConfigError> {
        if !(self.amplitude_rad.is_finite() && self.amplitude_rad > 0.0) {
            return Err(OscillationConfigError::Amplitude);
        }
        let nyquist_margin = 0.45 / ts_s;
        if !(self.min_frequency_hz.is_finite()
            && self.min_frequency_hz > 0.0
            && self.min_frequency_hz < self.max_frequency_hz
            && self.max_frequency_hz <= nyquist_margin * (1.0 + 1e-6))
        {
            return Err(OscillationConfigError::Band);
        }
        if !(2..=5).contains(&self.half_periods) {
            return Err(OscillationConfigError::HalfPeriods);
        }
        Ok(())
    }
}

/// One channel's oscillation counter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OscillationMonitor {
    threshold: f32,
    hysteresis: f32,
    washout: f32,
    longest_lobe: u32,
    shortest_lobe: u32,
    needed: u8,
    last_residual: f32,
    filtered: f32,
    sign: i8,
    lobe_samples: u32,
    lobe_reached: bool,
    count: u8,
}

impl OscillationMonitor {
    /// The counter `config` declares at sample time `ts_s` (validated by the caller).
    pub fn new(config: &OscillationConfig, ts_s: f32) -> Self {
        let cutoff_hz = config.min_frequency_hz / 5.0;
        let tau = 1.0 / (2.0 * core::f32::consts::PI * cutoff_hz);
        let half_period = |hz: f32| 0.5 / (hz * ts_s);
        Self {
            threshold: config.amplitude_rad,
            hysteresis: 0.5 * config.amplitude_rad,
            washout: tau / (tau + ts_s),
            // Both in range: the band is validated against the sample time.
            longest_lobe: libm::ceilf(1.25 * half_period(config.min_frequency_hz)) as u32,
            shortest_lobe: libm::floorf(0.5 * half_period(config.max_frequency_hz)) as u32,
            needed: config.half_periods,
            last_residual: 0.0,
            filtered: 0.0,
            sign: 0,
            lobe_samples: 0,
            lobe_reached: false,
            count: 0,
        }
    }

    /// Counts the residual r_k; true while the channel is oscillating. A residual that is not
    /// a number holds the count.
    pub fn update(&mut self, residual: f32) -> bool {
        if !residual.is_finite() {
            return self.oscillating();
        }
        self.filtered = self.washout * (self.filtered + residual - self.last_residual);
        self.last_residual = residual;
        let r = self.filtered;
        let switched =
            (r > self.hysteresis && self.sign <= 0) || (r < -self.hysteresis && self.sign >= 0);
        if switched {
            let too_short = self.lobe_samples < self.shortest_lobe;
            if self.sign != 0 && (!self.lobe_reached || too_short) {
                self.count = 0;
            }
            self.sign = if r > 0.0 { 1 } else { -1 };
            self.lobe_samples = 0;
            self.lobe_reached = false;
        }
        if self.sign != 0 {
            self.lobe_samples = self.lobe_samples.saturating_add(1);
            if self.lobe_samples > self.longest_lobe {
                // Too slow for the band: the lobe expires and the next excursion starts fresh.
                self.sign = 0;
                self.count = 0;
            } else if !self.lobe_reached && libm::fabsf(r) >= self.threshold {
                self.lobe_reached = true;
                self.count = self.count.saturating_add(1);
            }
        }
        self.oscillating()
    }

    /// True while at least N alternating lobes have counted in a row.
    pub fn oscillating(&self) -> bool {
        self.count >= self.needed
    }

    /// The counted lobes in a row.
    pub fn count(&self) -> u8 {
        self.count
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fdd::test_noise::Noise;

    /// The surface position sensor's noise (rad).
    const SIGMA: f32 = 1.7e-4;

    /// Samples from onset to the first oscillating sample of `amplitude` sin(2π f t) plus noise
    /// of `sigma`, after `lead_s` of noise alone; None if never within `seconds`.
    fn detection_samples(
        rate_hz: f32,
        hz: f32,
        amplitude: f32,
        offset: f32,
        sigma: f32,
        seed: u64,
    ) -> Option<u32> {
        let ts = 1.0 / rate_hz;
        let mut monitor = OscillationMonitor::new(&OscillationConfig::standard(ts), ts);
        let mut noise = Noise(seed);
        let lead = (3.0 / ts) as u32;
        for k in 0..lead {
            assert!(!monitor.update(noise.next(sigma)), "false alarm at {k}");
        }
        for k in 0..(10.0 / ts) as u32 {
            let t = k as f32 * ts;
            let r = offset + amplitude * libm::sinf(2.0 * core::f32::consts::PI * hz * t);
            if monitor.update(r + noise.next(sigma)) {
                return Some(k);
            }
        }
        None
    }

    #[test]
    fn detected_within_three_periods_from_half_a_hertz_to_fifteen_at_every_fcc_rate() {
        let a = OscillationConfig::standard(0.01).amplitude_rad;
        for rate in [50.0f32, 100.0, 200.0, 400.0] {
            for hz in [0.5f32, 2.0, 8.0, 15.0] {
                // Just above what the samples must reach: the threshold and three noise σ
                // (the slowest case: a quarter period to reach it; the sample nearest a crest
                // is at most half a sample period off it, cos(π f/fs) of the amplitude), and
                // at four times that; liquid (about the command) and solid (about an offset).
                let sampled = (a + 3.0 * SIGMA) / libm::cosf(core::f32::consts::PI * hz / rate);
                for (amplitude, offset) in
                    [(sampled, 0.0), (4.0 * sampled, 0.0), (4.0 * sampled, 0.01)]
                {
                    for seed in 1..4 {
                        let k = detection_samples(rate, hz, amplitude, offset, SIGMA, seed)
                            .unwrap_or(u32::MAX);
                        let periods = k as f32 / rate * hz;
                        // An offset decays through the washout (τ = 1/(2π·0.1 Hz)) until the
                        // lobes on its far side reach −A with the sampled amplitude, by the same
                        // three σ: τ·ln(offset / (amplitude·cos(π f/fs) − A − 3σ)).
                        let tau = 1.0 / (2.0 * core::f32::consts::PI * 0.1);
                        let reach = amplitude * libm::cosf(core::f32::consts::PI * hz / rate);
                        let decay_s = if offset == 0.0 {
                            0.0
                        } else {
                            tau * libm::logf(offset / (reach - a - 3.0 * SIGMA))
                        };
                        let bound = 3.0 + decay_s * hz;
                        assert!(
                            periods <= bound,
                            "{rate} Hz FCC, {hz} Hz, {amplitude} rad about {offset}: \
                             {periods} periods"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn counting_by_hand_five_lobes_of_a_square_wave() {
        // 100 Hz, a square wave of ±2A with half period 10 samples (5 Hz): lobes count on
        // their first sample, so the fifth counts at sample 40.
        let ts = 0.01;
        let config = OscillationConfig::standard(ts);
        let mut monitor = OscillationMonitor::new(&config, ts);
        let a = config.amplitude_rad;
        let mut first = None;
        for k in 0..100u32 {
            let r = if (k / 10) % 2 == 0 { 2.0 * a } else { -2.0 * a };
            if monitor.update(r) && first.is_none() {
                first = Some(k);
            }
        }
        // The washout lets a square wave's lobes sag by 1 - e^(-10 Ts / τ) ≈ 6 %: still above A.
        assert_eq!(first, Some(40));
        assert_eq!(monitor.count(), 10);
    }

    #[test]
    fn a_step_a_ramp_and_too_slow_an_oscillation_never_count() {
        let ts = 0.01;
        let config = OscillationConfig::standard(ts);
        let a = config.amplitude_rad;
        // A stuck surface's offset, and a runaway's ramp at 5°/s: one lobe each.
        let signals: [&dyn Fn(f32) -> f32; 2] = [&|_| 20.0 * a, &|t| 0.0873 * t];
        for signal in signals {
            let mut monitor = OscillationMonitor::new(&config, ts);
            for k in 0..2000 {
                assert!(!monitor.update(signal(k as f32 * ts)));
                assert!(monitor.count() <= 1);
            }
        }
        // 0.2 Hz: each half period is 2.5 s, longer than the 1.25 s a lobe may last.
        let mut monitor = OscillationMonitor::new(&config, ts);
        for k in 0..5000 {
            let t = k as f32 * ts;
            let r = 10.0 * a * libm::sinf(2.0 * core::f32::consts::PI * 0.2 * t);
            assert!(!monitor.update(r), "at {t} s");
        }
    }

    #[test]
    fn turbulence_like_residuals_give_no_alarm_in_an_hour() {
        // Coloured noise: white noise through first-order low-passes at 1 and 5 Hz, with an
        // RMS of a fifth of the threshold (the model mismatch of an actuator whose τ is off,
        // driven by the FCC's turbulence response), plus the sensor's white noise.
        let ts = 0.01;
        let config = OscillationConfig::standard(ts);
        let a = config.amplitude_rad;
        for corner_hz in [1.0f32, 5.0] {
            let mut monitor = OscillationMonitor::new(&config, ts);
            let mut noise = Noise(17);
            let pole = libm::expf(-2.0 * core::f32::consts::PI * corner_hz * ts);
            // The steady RMS of x ← p x + w (w of σ 1) is 1/√(1 − p²).
            let gain = 0.2 * a * libm::sqrtf(1.0 - pole * pole);
            let mut x = 0.0f32;
            let mut worst = 0u8;
            for _ in 0..360_000 {
                x = pole * x + gain * noise.next(1.0);
                assert!(!monitor.update(x + noise.next(1.7e-4)));
                worst = worst.max(monitor.count());
            }
            assert!(worst < 4, "{corner_hz} Hz: {worst} lobes in a row");
        }
    }

    #[test]
    fn bad_declarations_are_refused() {
        let good = OscillationConfig::standard(0.02);
        assert_eq!(good.max_frequency_hz, 15.0);
        good.validate(0.02).unwrap();
        let band = OscillationConfig {
            max_frequency_hz: 30.0,
            ..good
        };
        assert_eq!(band.validate(0.02), Err(OscillationConfigError::Band));
        let n = OscillationConfig {
            half_periods: 7,
            ..good
        };
        assert_eq!(n.validate(0.02), Err(OscillationConfigError::HalfPeriods));
        let amplitude = OscillationConfig {
            amplitude_rad: f32::NAN,
            ..good
        };
        assert_eq!(
            amplitude.validate(0.02),
            Err(OscillationConfigError::Amplitude)
        );
    }
}
