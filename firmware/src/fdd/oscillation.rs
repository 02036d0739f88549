//! The oscillatory-failure (OFC) monitor, in the style of Airbus's in-service monitoring
//! (Goupil, "Oscillatory failure case detection in the A380 electrical flight control system
//! by analytical redundancy", Control Engineering Practice 18, 2010/2011): beside the energy
//! evaluator, each surface channel counts the residual's oscillations and indicates a fault
//! once it has seen enough of them, whatever their frequency.
//!
//! The residual r_k of eq. (9) is first centred on the midline of its envelope,
//! r̃_k = r_k − (h_k + l_k)/2, where the upper envelope h follows every new high at once and
//! otherwise sinks by A·f_min·Ts a sample (the amplitude threshold A over one period of the
//! lowest monitored frequency), and the lower envelope l mirrors it. Why a midline and not a
//! mean: a surface oscillating against its stop (a spoiler at rest retracted) shows only the
//! half-waves on the free side; their mean is a/π and settles through any mean filter slowly,
//! while the midline is a/2 after the first crest, so both half-waves' lobes reach ±a/2. A
//! solid oscillation about a position away from the command is centred as fast; a stuck
//! surface's offset is one lobe (the lower envelope rises to it at the sinking rate, and the
//! residual never falls A below the midline again).
//!
//! A *lobe* is a stretch of r̃ of one sign, with hysteresis: the sign changes only when r̃
//! passes ∓A/2 (half the amplitude threshold A), so noise about a zero crossing never splits
//! a lobe. A lobe *counts* when |r̃| reaches A within it, and when it is neither longer than
//! the half period of the lowest frequency (with a quarter of margin) nor shorter than half
//! the half period of the highest. Counted lobes alternate in sign by construction; a lobe
//! that does not count, or a lobe that lasts too long, sets the count back to zero. The
//! channel is *oscillating* while the count is at least N ([`OscillationConfig::half_periods`]).
//!
//! Why N = 5 detects within 3 periods: a lobe counts once it reaches A, a quarter period at
//! most after it begins; each further lobe a half period later. The fault's first lobe is
//! centred against the envelope of the noise before it (the midline moves up with the crest),
//! so it counts only for an amplitude of 2A or more; below that the count starts with the
//! second lobe, and the fifth counts at most 2.75 periods after onset. A lobe that began before
//! the fault (noise never reaches A/2, so only after a lobe has expired) is dropped at expiry,
//! so the fault's first lobe starts fresh. An oscillation stops being indicated one lobe length
//! after it ends. A half-wave oscillation of amplitude a counts once a/2 ≥ A.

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
    sink: f32,
    longest_lobe: u32,
    shortest_lobe: u32,
    needed: u8,
    // The envelope (upper, lower), from the first finite residual on.
    envelope: Option<(f32, f32)>,
    sign: i8,
    lobe_samples: u32,
    lobe_reached: bool,
    count: u8,
}

impl OscillationMonitor {
    /// The counter `config` declares at sample time `ts_s` (validated by the caller).
    pub fn new(config: &OscillationConfig, ts_s: f32) -> Self {
        let half_period = |hz: f32| 0.5 / (hz * ts_s);
        Self {
            threshold: config.amplitude_rad,
            hysteresis: 0.5 * config.amplitude_rad,
            sink: config.amplitude_rad * config.min_frequency_hz * ts_s,
            // Both in range: the band is validated against the sample time.
            longest_lobe: libm::ceilf(1.25 * half_period(config.min_frequency_hz)) as u32,
            shortest_lobe: libm::floorf(0.5 * half_period(config.max_frequency_hz)) as u32,
            needed: config.half_periods,
            envelope: None,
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
        let (high, low) = match self.envelope {
            None => (residual, residual),
            Some((high, low)) => (
                residual.max(high - self.sink),
                residual.min(low + self.sink),
            ),
        };
        self.envelope = Some((high, low));
        let r = residual - 0.5 * (high + low);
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
                        // Solid about an offset too: the midline follows the first crest.
                        let bound = 3.0;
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
        // 100 Hz, a square wave of ±2A with half period 10 samples (5 Hz). The envelope starts
        // at the first sample (+2A), so the first half period is centred on itself and is no
        // lobe; from sample 10 the midline is the square's centre (the upper envelope has sunk
        // by 10·A·0.5 Hz·Ts = 0.05 A) and every half period counts on its first sample: the
        // fifth at sample 50, nine by sample 99.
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
        assert_eq!(first, Some(50));
        assert_eq!(monitor.count(), 9);
    }

    #[test]
    fn a_half_wave_against_a_stop_is_counted_from_twice_the_threshold() {
        // A spoiler retracted against its stop shows only the half-waves above it:
        // max(0, a·sin 2π f t). Its lobes about the midline are ±a/2.
        let ts = 0.01;
        let config = OscillationConfig::standard(ts);
        let a = config.amplitude_rad;
        for hz in [0.7f32, 2.0, 8.0, 15.0] {
            for (amplitude, counts) in [(2.2 * a, true), (1.6 * a, false)] {
                let mut monitor = OscillationMonitor::new(&config, ts);
                let mut noise = Noise(3);
                for _ in 0..300 {
                    assert!(!monitor.update(noise.next(SIGMA)));
                }
                let detected = (0..(10.0 / ts) as u32).find(|&k| {
                    let t = k as f32 * ts;
                    let wave = amplitude * libm::sinf(2.0 * core::f32::consts::PI * hz * t);
                    monitor.update(wave.max(0.0) + noise.next(SIGMA))
                });
                match (counts, detected) {
                    (true, Some(k)) => {
                        let periods = k as f32 * ts * hz;
                        assert!(periods <= 3.0, "{hz} Hz, {amplitude}: {periods} periods");
                    }
                    (false, None) => {}
                    _ => panic!("{hz} Hz, {amplitude}: detected at {detected:?}"),
                }
            }
        }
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
