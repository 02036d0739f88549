//! The sensors: what the FCC measures, with dynamics, noise, bias, quantisation, sample rate and
//! faults.
//!
//! Owns 16 flight channels (body rates and specific force at the sensor station with the elastic
//! contributions, attitude, air data) and one position sensor per actuator. Each channel is a
//! first-order lag (τ = 0: none) on the true value, then, at its own sample rate, bias, seeded
//! Gaussian noise and quantisation; between samples the last sample is held. Faults (bias,
//! drift, stuck, noise increase, loss of signal) act from t_on to t_off on the sampled value.
//! Guarantees: deterministic for a seed (stream 2 of the run's seed); a lost signal reads NaN,
//! which `fcc::io::Measurements` treats as missing.

use super::rng::Rng;
use fcc::inputs::INPUT_COUNT;
use ftc_scenario::faults::{is_active, SensorChannel, SensorFault, SensorFaultKind, CHANNEL_COUNT};
use serde::{Deserialize, Serialize};

/// The model of one channel.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ChannelSpec {
    /// First-order lag time constant (s); 0 for none.
    pub tau_s: f64,
    /// Noise standard deviation (channel units).
    pub noise_std: f64,
    /// Constant bias (channel units).
    pub bias: f64,
    /// Quantisation step (channel units); 0 for none.
    pub quantum: f64,
    /// Sample rate (Hz).
    pub rate_hz: f64,
}

const fn spec(tau_s: f64, noise_std: f64, quantum: f64, rate_hz: f64) -> ChannelSpec {
    ChannelSpec {
        tau_s,
        noise_std,
        bias: 0.0,
        quantum,
        rate_hz,
    }
}

/// All channels' models, indexed like [`SensorChannel::index`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SensorConfig {
    /// The 16 flight channels then the 24 position sensors.
    pub channels: Vec<ChannelSpec>,
}

impl Default for SensorConfig {
    /// Typical values for a transport's sensors [E]: a navigation-grade inertial unit (rates
    /// 0.0005 rad/s, specific force 0.01 m/s² noise, 200 Hz), attitude 0.0005 rad, air data
    /// through pneumatic lags (0.1–0.2 s) at 50 Hz, α and β vanes with 0.05 s lag, LVDT position
    /// sensors 0.0005 rad (0.002 for N1 fraction) at 100 Hz, without lag.
    fn default() -> Self {
        let rate = spec(0.0, 5e-4, 1e-5, 200.0);
        let accel = spec(0.0, 0.01, 1e-3, 200.0);
        let attitude = spec(0.0, 5e-4, 1e-5, 100.0);
        let mut channels = vec![
            rate,
            rate,
            rate,
            accel,
            accel,
            accel,
            attitude,
            attitude,
            attitude,
            spec(0.1, 0.3, 0.01, 50.0),     // true airspeed (m/s)
            spec(0.1, 0.3, 0.01, 50.0),     // calibrated airspeed (m/s)
            spec(0.1, 0.001, 1e-4, 50.0),   // Mach
            spec(0.2, 1.0, 0.1, 50.0),      // pressure altitude (m)
            spec(0.2, 0.1, 0.01, 50.0),     // vertical speed (m/s)
            spec(0.05, 0.002, 1e-4, 100.0), // α vane (rad)
            spec(0.05, 0.002, 1e-4, 100.0), // β vane (rad)
        ];
        for i in 0..INPUT_COUNT {
            let noise = if i >= fcc::inputs::SURFACE_COUNT {
                0.002
            } else {
                5e-4
            };
            channels.push(spec(0.0, noise, 1e-5, 100.0));
        }
        Self { channels }
    }
}

impl SensorConfig {
    /// Perfect sensors: no lag, noise, bias or quantisation, sampled at `rate_hz`.
    pub fn ideal(rate_hz: f64) -> Self {
        Self {
            channels: vec![spec(0.0, 0.0, 0.0, rate_hz); CHANNEL_COUNT],
        }
    }

    /// True when there is one valid spec per channel.
    pub fn is_valid(&self) -> bool {
        self.channels.len() == CHANNEL_COUNT
            && self.channels.iter().all(|c| {
                c.tau_s >= 0.0
                    && c.noise_std >= 0.0
                    && c.quantum >= 0.0
                    && c.bias.is_finite()
                    && c.rate_hz > 0.0
                    && c.rate_hz.is_finite()
            })
    }
}

/// One reading of every sensor, at `time_s`. Units as in `fcc::io::Measurements`, in f64.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SensorOutputs {
    /// Time of the reading (s).
    pub time_s: f64,
    /// p, q, r at the sensor station (rad/s).
    pub body_rates_rad_s: [f64; 3],
    /// Specific force along body x, y, z at the sensor station (m/s²).
    pub specific_force_mps2: [f64; 3],
    /// Roll, pitch, heading (rad), heading in [0, 2π).
    pub attitude_rad: [f64; 3],
    /// True airspeed (m/s).
    pub true_airspeed_mps: f64,
    /// Calibrated airspeed (m/s).
    pub calibrated_airspeed_mps: f64,
    /// Mach number.
    pub mach: f64,
    /// Pressure altitude (m).
    pub altitude_m: f64,
    /// Vertical speed, up positive (m/s).
    pub vertical_speed_mps: f64,
    /// Angle of attack (rad).
    pub alpha_rad: f64,
    /// Sideslip (rad).
    pub beta_rad: f64,
    /// Measured actuator positions (rad; throttles N1 fraction).
    pub actuator_positions: [f64; INPUT_COUNT],
}

impl From<&SensorOutputs> for fcc::io::Measurements {
    fn from(s: &SensorOutputs) -> Self {
        let f = |x: f64| x as f32;
        fcc::io::Measurements {
            body_rates_rad_s: s.body_rates_rad_s.map(f),
            specific_force_m_s2: s.specific_force_mps2.map(f),
            attitude_rad: s.attitude_rad.map(f),
            true_airspeed_m_s: f(s.true_airspeed_mps),
            calibrated_airspeed_m_s: f(s.calibrated_airspeed_mps),
            mach: f(s.mach),
            altitude_m: f(s.altitude_m),
            vertical_speed_m_s: f(s.vertical_speed_mps),
            alpha_rad: f(s.alpha_rad),
            beta_rad: f(s.beta_rad),
            actuator_positions: s.actuator_positions.map(f),
        }
    }
}

impl SensorOutputs {
    /// The FCC's view of this reading (f32, NaN where a signal is lost).
    pub fn to_measurements(&self) -> fcc::io::Measurements {
        self.into()
    }

    fn from_channels(time_s: f64, c: &[f64; CHANNEL_COUNT]) -> Self {
        let mut actuator_positions = [0.0; INPUT_COUNT];
        actuator_positions.copy_from_slice(&c[16..]);
        Self {
            time_s,
            body_rates_rad_s: [c[0], c[1], c[2]],
            specific_force_mps2: [c[3], c[4], c[5]],
            attitude_rad: [c[6], c[7], c[8]],
            true_airspeed_mps: c[9],
            calibrated_airspeed_mps: c[10],
            mach: c[11],
            altitude_m: c[12],
            vertical_speed_mps: c[13],
            alpha_rad: c[14],
            beta_rad: c[15],
            actuator_positions,
        }
    }
}

/// The sensors' running state.
#[derive(Clone, Debug, PartialEq)]
pub struct Sensors {
    config: SensorConfig,
    faults: Vec<SensorFault>,
    stuck_value: Vec<Option<f64>>,
    lagged: [f64; CHANNEL_COUNT],
    held: [f64; CHANNEL_COUNT],
    next_sample_s: [f64; CHANNEL_COUNT],
    rng: Rng,
    /// Each lag's gain 1 − e^(−h/τ) over a step h (the plant always advances the lags by one
    /// command period), and that h.
    lag_gain: [f64; CHANNEL_COUNT],
    lag_gain_step_s: Option<f64>,
}

impl Sensors {
    /// Sensors reading `truth` at start, noise from stream 2 of `seed`. The configuration and
    /// faults must have been checked.
    pub fn new(
        config: SensorConfig,
        faults: Vec<SensorFault>,
        seed: u64,
        truth: &[f64; CHANNEL_COUNT],
    ) -> Self {
        let stuck_value = vec![None; faults.len()];
        Self {
            config,
            faults,
            stuck_value,
            lagged: *truth,
            held: *truth,
            next_sample_s: [0.0; CHANNEL_COUNT],
            rng: Rng::new(seed, 2),
            lag_gain: [0.0; CHANNEL_COUNT],
            lag_gain_step_s: None,
        }
    }

    /// Advance the lags by `step_s` toward the true values `truth`.
    pub fn advance(&mut self, step_s: f64, truth: &[f64; CHANNEL_COUNT]) {
        if self.lag_gain_step_s != Some(step_s) {
            self.lag_gain_step_s = Some(step_s);
            for (gain, spec) in self.lag_gain.iter_mut().zip(self.config.channels.iter()) {
                *gain = if spec.tau_s > 0.0 {
                    1.0 - libm::exp(-step_s / spec.tau_s)
                } else {
                    1.0
                };
            }
        }
        for ((lagged, t), (spec, gain)) in self
            .lagged
            .iter_mut()
            .zip(truth.iter())
            .zip(self.config.channels.iter().zip(self.lag_gain.iter()))
        {
            if spec.tau_s > 0.0 {
                *lagged += gain * (t - *lagged);
            } else {
                *lagged = *t;
            }
        }
    }

    /// The reading at `time_s`: channels whose sample is due take a new sample.
    pub fn read(&mut self, time_s: f64) -> SensorOutputs {
        for i in 0..CHANNEL_COUNT {
            let Some(spec) = self.config.channels.get(i).copied() else {
                continue;
            };
            if time_s + 1e-9 < self.next_sample_s[i] {
                continue;
            }
            let period = 1.0 / spec.rate_hz;
            while self.next_sample_s[i] <= time_s + 1e-9 {
                self.next_sample_s[i] += period;
            }
            let mut noise_factor = 1.0;
            let mut offset = spec.bias;
            let mut lost = false;
            let mut stuck = None;
            for (k, fault) in self.faults.iter().enumerate() {
                if fault.sensor.index() != i {
                    continue;
                }
                let active = is_active(time_s, fault.t_on_s, fault.t_off_s);
                let Some(slot) = self.stuck_value.get_mut(k) else {
                    continue;
                };
                if !active {
                    *slot = None;
                    continue;
                }
                match fault.kind {
                    SensorFaultKind::Bias { bias } => offset += bias,
                    SensorFaultKind::Drift { rate } => offset += rate * (time_s - fault.t_on_s),
                    SensorFaultKind::NoiseIncrease { factor } => noise_factor *= factor,
                    SensorFaultKind::LossOfSignal => lost = true,
                    SensorFaultKind::Stuck => {
                        let value = *slot.get_or_insert(self.held[i]);
                        stuck = Some(value);
                    }
                }
            }
            let noise = if spec.noise_std > 0.0 {
                spec.noise_std * noise_factor * self.rng.normal()
            } else {
                0.0
            };
            let mut value = self.lagged[i] + offset + noise;
            if i == SensorChannel::Heading.index() {
                value = value.rem_euclid(2.0 * core::f64::consts::PI);
            }
            if spec.quantum > 0.0 {
                value = libm::round(value / spec.quantum) * spec.quantum;
            }
            self.held[i] = if lost {
                f64::NAN
            } else if let Some(s) = stuck {
                s
            } else {
                value
            };
        }
        SensorOutputs::from_channels(time_s, &self.held)
    }

    /// Raw states for hashing.
    pub fn push_bits(&self, out: &mut Vec<u64>) {
        out.extend(self.lagged.iter().map(|x| x.to_bits()));
        out.extend(self.held.iter().map(|x| x.to_bits()));
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fcc::inputs::Input;

    fn truth(value: f64) -> [f64; CHANNEL_COUNT] {
        [value; CHANNEL_COUNT]
    }

    #[test]
    fn faults_bias_drift_stick_and_lose_the_signal_then_end_at_t_off() {
        let faults = vec![
            SensorFault {
                sensor: SensorChannel::PitchRate,
                kind: SensorFaultKind::Bias { bias: 0.1 },
                t_on_s: 1.0,
                t_off_s: Some(2.0),
            },
            SensorFault {
                sensor: SensorChannel::Altitude,
                kind: SensorFaultKind::Drift { rate: 2.0 },
                t_on_s: 1.0,
                t_off_s: None,
            },
            SensorFault {
                sensor: SensorChannel::ActuatorPosition(Input::Rudder),
                kind: SensorFaultKind::Stuck,
                t_on_s: 1.0,
                t_off_s: None,
            },
            SensorFault {
                sensor: SensorChannel::Alpha,
                kind: SensorFaultKind::LossOfSignal,
                t_on_s: 1.0,
                t_off_s: Some(1.5),
            },
        ];
        let mut s = Sensors::new(SensorConfig::ideal(100.0), faults, 3, &truth(0.5));
        let before = s.read(0.99);
        assert_eq!(before.body_rates_rad_s[1], 0.5);
        s.advance(0.01, &truth(0.7));
        let during = s.read(1.5 - 0.01);
        assert!((during.body_rates_rad_s[1] - 0.8).abs() < 1e-12);
        assert!((during.altitude_m - (0.7 + 2.0 * 0.49)).abs() < 1e-9);
        assert_eq!(
            during.actuator_positions[Input::Rudder.index()],
            0.5,
            "stuck at its t_on value"
        );
        assert!(during.alpha_rad.is_nan());
        let m = during.to_measurements();
        assert!(m.alpha_rad.is_nan());
        let after = s.read(2.0);
        assert_eq!(after.body_rates_rad_s[1], 0.7, "bias ends at t_off");
        assert_eq!(after.alpha_rad, 0.7, "signal back");
    }

    #[test]
    fn noise_has_its_standard_deviation_and_increase_scales_it() {
        let mut config = SensorConfig::ideal(1000.0);
        config.channels[0].noise_std = 0.01;
        let faults = vec![SensorFault {
            sensor: SensorChannel::RollRate,
            kind: SensorFaultKind::NoiseIncrease { factor: 3.0 },
            t_on_s: 10.0,
            t_off_s: None,
        }];
        let mut s = Sensors::new(config, faults, 9, &truth(0.0));
        let var = |s: &mut Sensors, t0: f64| {
            let n = 10_000;
            let sum2: f64 = (0..n)
                .map(|k| {
                    let x = s.read(t0 + k as f64 * 1e-3).body_rates_rad_s[0];
                    x * x
                })
                .sum();
            libm::sqrt(sum2 / n as f64)
        };
        let quiet = var(&mut s, 0.0);
        let noisy = var(&mut s, 10.0);
        assert!((quiet / 0.01 - 1.0).abs() < 0.03, "{quiet}");
        assert!((noisy / 0.03 - 1.0).abs() < 0.03, "{noisy}");
    }

    #[test]
    fn lag_and_sample_hold_and_quantisation() {
        let mut config = SensorConfig::ideal(10.0);
        config.channels[9].tau_s = 0.1;
        config.channels[9].quantum = 0.5;
        let mut s = Sensors::new(config, vec![], 1, &truth(0.0));
        let _ = s.read(0.0);
        for _ in 0..100 {
            s.advance(0.001, &truth(10.0));
        }
        // Held until the next 10 Hz sample at 0.1 s.
        assert_eq!(s.read(0.05).true_airspeed_mps, 0.0);
        // 10·(1 − e^−1) = 6.32, quantised to 6.5.
        assert_eq!(s.read(0.1).true_airspeed_mps, 6.5);
    }
}
