//! The declaration of the flight-sensor monitoring: each flight sensor's signal checks and the
//! thresholds and filters of the analytical redundancy relations, one value carried in the
//! FDD image next to the actuator channels ([`crate::fdd::FddConfig::sensors`]).

use serde::{Deserialize, Serialize};

use super::{FlightSensor, SENSOR_COUNT};

/// The signal checks of one flight sensor.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SignalCheckConfig {
    /// The sensor's nominal noise standard deviation (its units); 0 disables the frozen-value
    /// and noise checks, which need noise to judge against.
    pub noise_sigma: f32,
    /// A reading unchanged to the bit for this long is stuck (s).
    pub frozen_s: f32,
    /// A noise level this many times the nominal is a noise increase.
    pub noise_factor: f32,
}

/// The analytical redundancy relations' thresholds and filters (see the module doc of
/// [`super::relations`] for each relation's equation). A file that names some fields takes
/// the others from [`SensorMonitorConfig::standard`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RelationConfig {
    /// Natural frequency of the attitude–gyro observer and of the altitude–vertical speed
    /// observer (rad/s); damping 0.7.
    pub observer_frequency_rad_s: f32,
    /// Gyro bias threshold of the attitude–gyro relation, per axis (rad/s).
    pub gyro_bias_rad_s: f32,
    /// Its growth with the filtered angular acceleration (s): a sample-time mismatch between
    /// gyros and attitude shows as a bias proportional to it.
    pub gyro_bias_per_rad_s2_s: f32,
    /// The inertial unit's station from the centre of gravity, body x, y, z (m): the
    /// accelerometers' lever arm, for the kinematic sideslip.
    pub imu_station_m: [f32; 3],
    /// Flight-path pitch relation threshold in still air (rad) ...
    pub flight_path_rad: f32,
    /// ... and how many spreads of its turbulent departures it adds.
    pub turbulence_factor: f32,
    /// The air data's pneumatic lag (vertical speed, airspeeds) (s) ...
    pub air_data_lag_s: f32,
    /// ... and the vanes' (s): the flight-path relation lags attitude and vanes to match.
    pub vane_lag_s: f32,
    /// Vertical-speed bias threshold of the altitude relation (m/s) ...
    pub vertical_speed_mps: f32,
    /// ... and its growth with the measured vertical speed (the pressure/geometric altitude
    /// ratio of a non-standard day).
    pub vertical_speed_per_mps: f32,
    /// Calibrated airspeed against Mach and pressure altitude (m/s).
    pub cas_mps: f32,
    /// True airspeed against Mach times the standard speed of sound, relative.
    pub tas_ratio: f32,
    /// Time constant of the residuals' low-pass filter (s).
    pub filter_s: f32,
    /// Time constant with which the relations that hold up to a constant of the day (the
    /// temperature in the true airspeed relation, vane and trim offsets) learn it (s).
    pub baseline_s: f32,
    /// A relation's indication must persist this long before it counts (s).
    pub confirmation_s: f32,
    /// A decision vector that matches one sensor but could still grow into another's
    /// signature must hold this long before it isolates (s): the relations do not answer
    /// a fault at the same speed.
    pub isolation_dwell_s: f32,
    /// No relation indicates for this long after the monitor starts (its filters settle) (s).
    pub settle_s: f32,
    /// How long after isolation a bias/drift verdict is formed (s).
    pub identification_s: f32,
}

/// The whole flight-sensor monitor.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SensorMonitorConfig {
    /// False: every reading is taken as it comes (the checks and relations still run for the
    /// display, but nothing is isolated or replaced).
    pub enabled: bool,
    /// Per sensor, indexed like [`FlightSensor::ALL`].
    pub signals: [SignalCheckConfig; SENSOR_COUNT],
    /// The relations.
    pub relations: RelationConfig,
}

/// Why a sensor monitor declaration was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SensorConfigError {
    /// A sensor's noise, frozen time or noise factor is negative, not finite, or the factor is
    /// not above 1.
    Signal(FlightSensor),
    /// A relation threshold or time is not finite and positive.
    Relation(&'static str),
}

impl core::fmt::Display for SensorConfigError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            SensorConfigError::Signal(sensor) => write!(
                f,
                "flight sensor {}: noise_sigma and frozen_s must be finite and >= 0, noise_factor > 1",
                sensor.name()
            ),
            SensorConfigError::Relation(field) => {
                write!(f, "flight sensor relations: {field} must be finite and > 0")
            }
        }
    }
}

impl SignalCheckConfig {
    const fn new(noise_sigma: f32, frozen_s: f32) -> Self {
        SignalCheckConfig {
            noise_sigma,
            frozen_s,
            noise_factor: 4.0,
        }
    }
}

impl SensorMonitorConfig {
    /// The standard monitor for the project's sensors (host `plant::sensors` defaults): the
    /// nominal noise of each sensor, a reading frozen for 0.5 s (air data, sampled at 50 Hz
    /// under pneumatic lag, 1 s) is stuck, four times the nominal noise is a noise increase;
    /// relation thresholds from the healthy flights of the false-alarm campaign in moderate
    /// turbulence (docs/sensor-monitoring.md gives the numbers behind each).
    pub const fn standard() -> SensorMonitorConfig {
        let rate = SignalCheckConfig::new(5e-4, 0.5);
        // The accelerometers see the turbulence's and the elastic modes' accelerations well
        // above their own noise: only a gross noise increase is one.
        let force = SignalCheckConfig {
            noise_factor: 40.0,
            ..SignalCheckConfig::new(0.01, 0.5)
        };
        let attitude = SignalCheckConfig::new(5e-4, 0.5);
        SensorMonitorConfig {
            enabled: true,
            signals: [
                rate,
                rate,
                rate,
                force,
                force,
                force,
                attitude,
                attitude,
                attitude,
                SignalCheckConfig::new(0.3, 1.0),
                SignalCheckConfig::new(0.3, 1.0),
                SignalCheckConfig::new(0.001, 1.0),
                SignalCheckConfig::new(1.0, 1.0),
                SignalCheckConfig::new(0.1, 1.0),
                SignalCheckConfig::new(0.002, 0.5),
                SignalCheckConfig::new(0.002, 0.5),
            ],
            relations: RelationConfig {
                observer_frequency_rad_s: 1.0,
                gyro_bias_rad_s: 0.0025,
                gyro_bias_per_rad_s2_s: 0.02,
                imu_station_m: [6.0, 0.0, 1.0],
                flight_path_rad: 0.03,
                turbulence_factor: 4.0,
                air_data_lag_s: 0.2,
                vane_lag_s: 0.05,
                vertical_speed_mps: 0.8,
                vertical_speed_per_mps: 0.1,
                cas_mps: 2.0,
                tas_ratio: 0.015,
                filter_s: 1.0,
                baseline_s: 60.0,
                confirmation_s: 0.5,
                isolation_dwell_s: 2.0,
                settle_s: 5.0,
                identification_s: 2.0,
            },
        }
    }

    /// The signal checks of `sensor`.
    pub fn signal(&self, sensor: FlightSensor) -> &SignalCheckConfig {
        // The array has one entry per sensor: the index is always in range.
        self.signals.get(sensor.index()).unwrap_or(&self.signals[0])
    }

    /// Checks every value.
    pub fn validate(&self) -> Result<(), SensorConfigError> {
        for (sensor, s) in FlightSensor::ALL.iter().zip(self.signals.iter()) {
            let ok = s.noise_sigma.is_finite()
                && s.noise_sigma >= 0.0
                && s.frozen_s.is_finite()
                && s.frozen_s >= 0.0
                && s.noise_factor.is_finite()
                && s.noise_factor > 1.0;
            if !ok {
                return Err(SensorConfigError::Signal(*sensor));
            }
        }
        let r = &self.relations;
        let fields = [
            ("observer_frequency_rad_s", r.observer_frequency_rad_s),
            ("gyro_bias_rad_s", r.gyro_bias_rad_s),
            ("flight_path_rad", r.flight_path_rad),
            ("vertical_speed_mps", r.vertical_speed_mps),
            ("cas_mps", r.cas_mps),
            ("tas_ratio", r.tas_ratio),
            ("filter_s", r.filter_s),
            ("baseline_s", r.baseline_s),
            ("confirmation_s", r.confirmation_s),
            ("isolation_dwell_s", r.isolation_dwell_s),
            ("settle_s", r.settle_s),
            ("identification_s", r.identification_s),
        ];
        for (name, value) in fields {
            if !(value.is_finite() && value > 0.0) {
                return Err(SensorConfigError::Relation(name));
            }
        }
        if !self
            .relations
            .imu_station_m
            .iter()
            .all(|x| x.is_finite() && x.abs() < 100.0)
        {
            return Err(SensorConfigError::Relation("imu_station_m"));
        }
        let lags_ok = [r.air_data_lag_s, r.vane_lag_s]
            .iter()
            .all(|x| x.is_finite() && (0.0..=2.0).contains(x))
            && r.vane_lag_s <= r.air_data_lag_s;
        if !lags_ok {
            return Err(SensorConfigError::Relation("air_data_lag_s, vane_lag_s"));
        }
        let growth = [
            ("gyro_bias_per_rad_s2_s", r.gyro_bias_per_rad_s2_s),
            ("vertical_speed_per_mps", r.vertical_speed_per_mps),
            ("turbulence_factor", r.turbulence_factor),
        ];
        for (name, value) in growth {
            if !(value.is_finite() && value >= 0.0) {
                return Err(SensorConfigError::Relation(name));
            }
        }
        Ok(())
    }
}

impl Default for RelationConfig {
    fn default() -> Self {
        SensorMonitorConfig::standard().relations
    }
}

impl Default for SensorMonitorConfig {
    fn default() -> Self {
        SensorMonitorConfig::standard()
    }
}
