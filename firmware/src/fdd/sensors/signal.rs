//! The signal checks of one flight sensor, on its own readings alone: loss of signal, a frozen
//! reading, a noise increase. Each points at its sensor without any relation.
//!
//! - **Loss**: a reading that is not finite or outside [`super::FlightSensor::valid_range`].
//! - **Frozen**: a healthy sensor's reading carries noise of σ ≥ several quantisation steps
//!   (sensor and bus), so two new samples alike to the bit are rare and a run of them over
//!   `frozen_s` (25–200 samples) does not happen; a stuck sensor repeats its last sample. The
//!   check needs σ > 0 in the declaration and a measured noise of at least a quarter of it
//!   before the freeze, so that noiseless data is never judged stuck.
//! - **Noise**: the second difference Δ²x_n = x_n − 2x_{n−1} + x_{n−2} of the *new* samples (a
//!   sensor slower than the FCC repeats each sample; a repeat is not a sample) removes the
//!   signal up to its curvature, which at sensor rates is far below the noise, and leaves
//!   white noise of variance 6σ². Its exponentially weighted mean over
//!   [`NOISE_SAMPLES`] samples against 6(kσ)² (k the declared factor) decides a noise
//!   increase; its square root over √6·σ is the identified factor.

use super::config::SignalCheckConfig;
use super::FlightSensor;

/// The weight of the noise variance average, in samples.
pub const NOISE_SAMPLES: f32 = 64.0;

/// The frozen check needs the reading to have shown at least this fraction of its nominal
/// noise before it froze.
pub const MIN_NOISE_FOR_FROZEN: f32 = 0.25;

/// What the checks say about this cycle's reading.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SignalVerdict {
    /// Nothing wrong with it.
    Good,
    /// No reading.
    Missing,
    /// Frozen past `frozen_s`.
    Frozen,
    /// Its noise grew past the declared factor.
    Noisy,
}

/// The state of one sensor's checks.
#[derive(Clone, Copy, Debug)]
pub struct SignalCheck {
    sensor: FlightSensor,
    config: SignalCheckConfig,
    frozen_cycles: u32,
    /// The last reading, to the bit.
    last_bits: Option<u32>,
    unchanged_cycles: u32,
    /// The last two new samples.
    history: [f32; 2],
    samples: u32,
    variance: f32,
}

impl SignalCheck {
    /// The checks of `sensor` at sample time `ts_s`.
    pub fn new(sensor: FlightSensor, config: &SignalCheckConfig, ts_s: f32) -> SignalCheck {
        let frozen_cycles = (config.frozen_s / ts_s.max(1e-6)) as u32;
        SignalCheck {
            sensor,
            config: *config,
            frozen_cycles,
            last_bits: None,
            unchanged_cycles: 0,
            history: [0.0; 2],
            samples: 0,
            variance: 0.0,
        }
    }

    /// The noise factor over nominal the checks measure (0 before enough samples or for a
    /// sensor declared noiseless).
    pub fn noise_factor(&self) -> f32 {
        let nominal = self.config.noise_sigma;
        if nominal <= 0.0 || (self.samples as f32) < NOISE_SAMPLES {
            return 0.0;
        }
        libm::sqrtf(self.variance / 6.0) / nominal
    }

    /// The reading that froze, when frozen.
    pub fn frozen_value(&self) -> Option<f32> {
        self.last_bits.map(f32::from_bits)
    }

    /// Checks one reading.
    pub fn update(&mut self, value: f32) -> SignalVerdict {
        let (min, max) = self.sensor.valid_range();
        if !(value.is_finite() && value >= min && value <= max) {
            // A gap is no sample: the frozen and noise state wait for the next reading.
            return SignalVerdict::Missing;
        }
        let bits = value.to_bits();
        if self.last_bits == Some(bits) {
            self.unchanged_cycles = self.unchanged_cycles.saturating_add(1);
        } else {
            self.unchanged_cycles = 0;
            self.new_sample(value);
        }
        self.last_bits = Some(bits);
        let checked = self.config.noise_sigma > 0.0;
        // Only a reading that has shown its noise can be judged frozen: noiseless data (an
        // ideal sensor model, an external simulator) repeats to the bit while healthy.
        let noisy_before = self.noise_factor() >= MIN_NOISE_FOR_FROZEN;
        if checked
            && noisy_before
            && self.frozen_cycles > 0
            && self.unchanged_cycles >= self.frozen_cycles
        {
            SignalVerdict::Frozen
        } else if checked && self.noise_factor() > self.config.noise_factor {
            SignalVerdict::Noisy
        } else {
            SignalVerdict::Good
        }
    }

    fn new_sample(&mut self, value: f32) {
        let [older, old] = self.history;
        if self.samples >= 2 {
            let mut d2 = (value - old) - (old - older);
            if self.sensor == FlightSensor::Heading {
                d2 = super::relations::wrap_pi(d2);
            }
            let w = 1.0 / NOISE_SAMPLES;
            self.variance += w * (d2 * d2 - self.variance);
        }
        self.history = [old, value];
        self.samples = self.samples.saturating_add(1);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fdd::test_noise::Noise;

    fn check(sensor: FlightSensor, sigma: f32) -> SignalCheck {
        let config = SignalCheckConfig {
            noise_sigma: sigma,
            frozen_s: 0.5,
            noise_factor: 4.0,
        };
        SignalCheck::new(sensor, &config, 0.01)
    }

    #[test]
    fn white_noise_measures_its_own_factor_and_a_ramp_does_not_count() {
        // A ramp of 0.05 rad/s at 100 Hz plus σ = 5e-4: the second difference removes the ramp.
        let mut c = check(FlightSensor::PitchRate, 5e-4);
        let mut noise = Noise(7);
        for k in 0..2_000 {
            let v = 0.0005 * k as f32 * 0.01 + noise.next(5e-4);
            assert_eq!(c.update(v), SignalVerdict::Good, "{k}");
        }
        let f = c.noise_factor();
        assert!((f - 1.0).abs() < 0.3, "{f}");
        // Five times the noise: found within two averaging lengths, factor within 30 %.
        let mut found = None;
        for k in 0..200 {
            if c.update(noise.next(2.5e-3)) == SignalVerdict::Noisy {
                found = Some(k);
                break;
            }
        }
        assert!(
            found.is_some_and(|k| k < 2 * NOISE_SAMPLES as usize),
            "{found:?}"
        );
        for _ in 0..400 {
            c.update(noise.next(2.5e-3));
        }
        assert!((c.noise_factor() - 5.0).abs() < 1.5, "{}", c.noise_factor());
    }

    #[test]
    fn repeats_of_a_slow_sensor_are_not_samples_but_a_frozen_reading_is_stuck() {
        // A 50 Hz sensor read at 100 Hz repeats every sample once: neither frozen nor quiet.
        let mut c = check(FlightSensor::TrueAirspeed, 0.3);
        let mut noise = Noise(3);
        let mut v = 200.0;
        for k in 0..1_000 {
            if k % 2 == 0 {
                v = 200.0 + noise.next(0.3);
            }
            assert_eq!(c.update(v), SignalVerdict::Good, "{k}");
        }
        assert!((c.noise_factor() - 1.0).abs() < 0.3);
        // Frozen: stuck once the reading has stood for 0.5 s (50 cycles); the loop above ended
        // on a repeat, so the 49th more is the 50th unchanged cycle. The frozen value is kept.
        for k in 1..=60 {
            let verdict = c.update(v);
            assert_eq!(verdict == SignalVerdict::Frozen, k >= 49, "{k}");
        }
        assert_eq!(c.frozen_value(), Some(v));
        // A sensor declared noiseless, or one whose data has no noise, is never judged frozen.
        let mut quiet = check(FlightSensor::Beta, 0.0);
        let mut perfect = check(FlightSensor::Beta, 0.002);
        for _ in 0..500 {
            assert_eq!(quiet.update(0.0), SignalVerdict::Good);
            assert_eq!(perfect.update(0.0), SignalVerdict::Good);
        }
    }

    #[test]
    fn missing_and_out_of_range_readings_are_missing_and_leave_the_state() {
        let mut c = check(FlightSensor::Alpha, 0.002);
        for bad in [f32::NAN, f32::INFINITY, 0.7, -0.61] {
            assert_eq!(c.update(bad), SignalVerdict::Missing);
        }
        assert_eq!(c.samples, 0);
        assert_eq!(c.update(0.05), SignalVerdict::Good);
        // A heading crossing north is no noise.
        let mut h = check(FlightSensor::Heading, 5e-4);
        let mut noise = Noise(11);
        for k in 0..400 {
            let psi = (6.2 + 0.002 * k as f32 + noise.next(5e-4)) % core::f32::consts::TAU;
            h.update(psi);
        }
        assert!(h.noise_factor() < 1.5, "{}", h.noise_factor());
    }
}
