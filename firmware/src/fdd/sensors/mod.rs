//! System-wide monitoring of the 16 flight sensors (body rates, specific force, attitude, air
//! data) by analytical redundancy, and their accommodation: the fault monitoring the source
//! document's section 2.1 says component-level monitoring cannot do.
//!
//! Each FCC step, [`FlightSensorMonitor::update`] runs, in order:
//! 1. the **signal checks** of each sensor ([`signal`]): a missing or out-of-range reading
//!    (loss of signal), a reading frozen to the bit (stuck), a noise level several times the
//!    nominal (noise increase): each points at its own sensor;
//! 2. the **relations** ([`relations`]), the aircraft's kinematics and the air-data equations
//!    evaluated from the measurements, each a residual that is zero for healthy sensors up to
//!    their noise, the turbulence and a constant of the day it learns;
//! 3. **isolation** ([`isolation`]): the set of relations that indicate, matched against each
//!    sensor's signature (the relations it enters, as a structural analysis of the equations
//!    gives them), then **identification** of a bias or a drift and its size;
//! 4. **accommodation**: a lost, stuck, noisy or isolated sensor is replaced by its analytical
//!    estimate from the others ([`SensorReadings::synthetic`] says which); a quantity with no
//!    healthy source left is held, and only that makes the computer hold its commands.
//!
//! Guarantees: allocation free, bounded work, no panic whatever the readings; with healthy
//! sensors the readings the FCC flies are the measurements, bit for bit.

pub mod config;
pub mod isolation;
pub mod relations;
pub mod signal;

use crate::io::Measurements;
use crate::time::Instant;
pub use config::{RelationConfig, SensorConfigError, SensorMonitorConfig, SignalCheckConfig};
use isolation::Isolation;
use relations::Relations;
use signal::SignalCheck;

/// Number of flight sensors.
pub const SENSOR_COUNT: usize = 16;

/// One flight sensor, in the order of the scenario's sensor channels.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum FlightSensor {
    /// Roll-rate gyro p (rad/s).
    RollRate,
    /// Pitch-rate gyro q (rad/s).
    PitchRate,
    /// Yaw-rate gyro r (rad/s).
    YawRate,
    /// Accelerometer, body x (m/s²).
    SpecificForceX,
    /// Accelerometer, body y (m/s²).
    SpecificForceY,
    /// Accelerometer, body z (m/s²).
    SpecificForceZ,
    /// Roll angle φ (rad).
    Roll,
    /// Pitch angle θ (rad).
    Pitch,
    /// True heading ψ (rad).
    Heading,
    /// True airspeed (m/s).
    TrueAirspeed,
    /// Calibrated airspeed (m/s).
    CalibratedAirspeed,
    /// Mach number.
    Mach,
    /// Pressure altitude (m).
    Altitude,
    /// Vertical speed (m/s).
    VerticalSpeed,
    /// Angle-of-attack vane α (rad).
    Alpha,
    /// Sideslip vane β (rad).
    Beta,
}

impl FlightSensor {
    /// Every sensor, in index order.
    pub const ALL: [FlightSensor; SENSOR_COUNT] = [
        FlightSensor::RollRate,
        FlightSensor::PitchRate,
        FlightSensor::YawRate,
        FlightSensor::SpecificForceX,
        FlightSensor::SpecificForceY,
        FlightSensor::SpecificForceZ,
        FlightSensor::Roll,
        FlightSensor::Pitch,
        FlightSensor::Heading,
        FlightSensor::TrueAirspeed,
        FlightSensor::CalibratedAirspeed,
        FlightSensor::Mach,
        FlightSensor::Altitude,
        FlightSensor::VerticalSpeed,
        FlightSensor::Alpha,
        FlightSensor::Beta,
    ];

    /// The sensor's index in [`FlightSensor::ALL`].
    pub const fn index(self) -> usize {
        self as usize
    }

    /// The sensor at `index`, if there is one.
    pub fn from_index(index: usize) -> Option<FlightSensor> {
        FlightSensor::ALL.get(index).copied()
    }

    /// The sensor's name in scenario files, logs and summaries.
    pub const fn name(self) -> &'static str {
        match self {
            FlightSensor::RollRate => "roll_rate",
            FlightSensor::PitchRate => "pitch_rate",
            FlightSensor::YawRate => "yaw_rate",
            FlightSensor::SpecificForceX => "specific_force_x",
            FlightSensor::SpecificForceY => "specific_force_y",
            FlightSensor::SpecificForceZ => "specific_force_z",
            FlightSensor::Roll => "roll",
            FlightSensor::Pitch => "pitch",
            FlightSensor::Heading => "heading",
            FlightSensor::TrueAirspeed => "true_airspeed",
            FlightSensor::CalibratedAirspeed => "calibrated_airspeed",
            FlightSensor::Mach => "mach",
            FlightSensor::Altitude => "altitude",
            FlightSensor::VerticalSpeed => "vertical_speed",
            FlightSensor::Alpha => "alpha",
            FlightSensor::Beta => "beta",
        }
    }

    /// The readings in [`FlightSensor::ALL`] order.
    pub fn values_of(m: &Measurements) -> [f32; SENSOR_COUNT] {
        let [p, q, r] = m.body_rates_rad_s;
        let [fx, fy, fz] = m.specific_force_mps2;
        let [phi, theta, psi] = m.attitude_rad;
        [
            p,
            q,
            r,
            fx,
            fy,
            fz,
            phi,
            theta,
            psi,
            m.true_airspeed_mps,
            m.calibrated_airspeed_mps,
            m.mach,
            m.altitude_m,
            m.vertical_speed_mps,
            m.alpha_rad,
            m.beta_rad,
        ]
    }

    /// A reading outside this range is no reading at all (a broken sensor or a bad frame).
    pub const fn valid_range(self) -> (f32, f32) {
        const PI: f32 = core::f32::consts::PI;
        match self {
            FlightSensor::RollRate | FlightSensor::PitchRate | FlightSensor::YawRate => (-3.0, 3.0),
            FlightSensor::SpecificForceX
            | FlightSensor::SpecificForceY
            | FlightSensor::SpecificForceZ => (-100.0, 100.0),
            FlightSensor::Roll => (-PI, PI),
            FlightSensor::Pitch => (-core::f32::consts::FRAC_PI_2, core::f32::consts::FRAC_PI_2),
            // A heading just below 2π can round to just above it on the bus (1e-4 rad steps).
            FlightSensor::Heading => (-2.0 * PI - 0.01, 2.0 * PI + 0.01),
            // TAS, Mach and altitude: the flight envelope the FCC's model covers
            // (`FlightCondition::from_air_data`).
            FlightSensor::TrueAirspeed => (15.0, 350.0),
            FlightSensor::CalibratedAirspeed => (0.0, 400.0),
            FlightSensor::Mach => (0.05, 1.0),
            FlightSensor::Altitude => (-600.0, 16_000.0),
            FlightSensor::VerticalSpeed => (-200.0, 200.0),
            FlightSensor::Alpha | FlightSensor::Beta => (-0.6, 0.6),
        }
    }
}

/// A flight sensor's supervised state.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum SensorState {
    /// Its checks and relations agree with it.
    #[default]
    Healthy,
    /// A relation it enters indicates, but isolation does not single it out (yet, or the
    /// indicating relations match several sensors): it is still flown, and displayed.
    Suspected,
    /// Its fault is confirmed: its reading is replaced by the analytical estimate.
    Isolated,
}

impl SensorState {
    /// The state's name in logs and displays.
    pub const fn name(self) -> &'static str {
        match self {
            SensorState::Healthy => "healthy",
            SensorState::Suspected => "suspected",
            SensorState::Isolated => "isolated",
        }
    }
}

/// The kind of an identified sensor fault, named as the scenario's sensor fault kinds.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SensorFaultType {
    /// A constant offset (value: the bias, sensor units).
    Bias,
    /// An offset growing linearly (value: its rate, sensor units per second).
    Drift,
    /// The reading is frozen (value: the frozen reading).
    Stuck,
    /// The noise grew (value: the factor over the nominal noise).
    NoiseIncrease,
    /// No reading (value: 0).
    LossOfSignal,
}

impl SensorFaultType {
    /// The type's name in logs and summaries.
    pub const fn name(self) -> &'static str {
        match self {
            SensorFaultType::Bias => "bias",
            SensorFaultType::Drift => "drift",
            SensorFaultType::Stuck => "stuck",
            SensorFaultType::NoiseIncrease => "noise_increase",
            SensorFaultType::LossOfSignal => "loss_of_signal",
        }
    }

    /// The type of wire code `code` ([`SensorFaultType::code`] reversed).
    pub fn of_code(code: u8) -> Option<SensorFaultType> {
        Some(match code {
            1 => SensorFaultType::Bias,
            2 => SensorFaultType::Drift,
            3 => SensorFaultType::Stuck,
            4 => SensorFaultType::NoiseIncrease,
            5 => SensorFaultType::LossOfSignal,
            _ => return None,
        })
    }

    /// The type's code on the bus (0 is "none").
    pub const fn code(self) -> u8 {
        match self {
            SensorFaultType::Bias => 1,
            SensorFaultType::Drift => 2,
            SensorFaultType::Stuck => 3,
            SensorFaultType::NoiseIncrease => 4,
            SensorFaultType::LossOfSignal => 5,
        }
    }
}

/// An identified sensor fault.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SensorFaultEstimate {
    /// What it is.
    pub fault_type: SensorFaultType,
    /// Its size, in the unit [`SensorFaultType`] gives.
    pub value: f32,
}

/// One sensor's verdict, for the status and the displays.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SensorStatus {
    /// The supervised state.
    pub state: SensorState,
    /// The identified fault, once known.
    pub identified: Option<SensorFaultEstimate>,
    /// The FCC flies an analytical estimate in place of the reading.
    pub synthetic: bool,
    /// When the current or last fault was first indicated.
    pub t_detected: Option<Instant>,
    /// When it was isolated.
    pub t_isolated: Option<Instant>,
    /// When it was identified.
    pub t_identified: Option<Instant>,
}

/// What the FCC flies this cycle: per sensor the measurement, the analytical estimate, or,
/// where neither is good, the last value with how long it has been held.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SensorReadings {
    /// The values, in [`FlightSensor::ALL`] order.
    pub values: [f32; SENSOR_COUNT],
    /// Bit k set: sensor k's value is an analytical estimate.
    pub synthetic: u16,
    /// Per sensor, cycles since it last had a good source (0: fresh).
    pub held_cycles: [u32; SENSOR_COUNT],
    /// Per sensor, true once it ever had a good source.
    pub ever_valid: [bool; SENSOR_COUNT],
}

impl SensorReadings {
    /// The value of `sensor`.
    pub fn get(&self, sensor: FlightSensor) -> f32 {
        self.values.get(sensor.index()).copied().unwrap_or(f32::NAN)
    }

    /// True if `sensor` never had a source, or has had none for over `limit` cycles.
    pub fn stale(&self, sensor: FlightSensor, limit: u32) -> bool {
        let i = sensor.index();
        let held = self.held_cycles.get(i).copied().unwrap_or(u32::MAX);
        let ever = self.ever_valid.get(i).copied().unwrap_or(false);
        !ever || held > limit
    }
}

/// The values before any reading: rates, forces, attitude, vertical speed and flow angles
/// zero, the airspeeds, Mach and altitude unknown (the computer flies nothing without them).
pub const INITIAL_VALUES: [f32; SENSOR_COUNT] = [
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    0.0,
    f32::NAN,
    f32::NAN,
    f32::NAN,
    f32::NAN,
    0.0,
    0.0,
    0.0,
];

/// The flight-sensor monitor.
#[derive(Clone, Debug)]
pub struct FlightSensorMonitor {
    config: SensorMonitorConfig,
    ts_s: f32,
    checks: [SignalCheck; SENSOR_COUNT],
    relations: Relations,
    isolation: Isolation,
    readings: SensorReadings,
    statuses: [SensorStatus; SENSOR_COUNT],
}

impl FlightSensorMonitor {
    /// A monitor at sample time `ts_s` from a validated declaration.
    pub fn new(
        config: &SensorMonitorConfig,
        ts_s: f32,
    ) -> Result<FlightSensorMonitor, SensorConfigError> {
        config.validate()?;
        let checks = core::array::from_fn(|i| {
            let sensor = FlightSensor::from_index(i).unwrap_or(FlightSensor::RollRate);
            SignalCheck::new(sensor, config.signal(sensor), ts_s)
        });
        Ok(FlightSensorMonitor {
            config: *config,
            ts_s,
            checks,
            relations: Relations::new(&config.relations, ts_s),
            isolation: Isolation::new(&config.relations, ts_s),
            readings: SensorReadings {
                values: INITIAL_VALUES,
                synthetic: 0,
                held_cycles: [0; SENSOR_COUNT],
                ever_valid: [false; SENSOR_COUNT],
            },
            statuses: [SensorStatus::default(); SENSOR_COUNT],
        })
    }

    /// The sample time (s).
    pub fn sample_time_s(&self) -> f32 {
        self.ts_s
    }

    /// The verdicts, in [`FlightSensor::ALL`] order.
    pub fn statuses(&self) -> &[SensorStatus; SENSOR_COUNT] {
        &self.statuses
    }

    /// The values flown this cycle.
    pub fn readings(&self) -> &SensorReadings {
        &self.readings
    }

    /// The confirmed relations, the decision vector F.
    pub fn decision(&self) -> u8 {
        self.isolation.decision()
    }

    /// Each relation's residual and threshold, in [`relations::Relation::ALL`] order.
    pub fn relations(&self) -> [(f32, f32); relations::RELATION_COUNT] {
        relations::Relation::ALL.map(|r| (self.relations.residual(r), self.relations.threshold(r)))
    }

    /// True while F matches no sensor's signature or several.
    pub fn unexplained(&self) -> bool {
        self.isolation.unexplained()
    }

    /// Runs one step on the raw readings `m` at `now`.
    pub fn update(&mut self, now: Instant, m: &Measurements) -> &SensorReadings {
        let raw = FlightSensor::values_of(m);
        let mut verdicts = [signal::SignalVerdict::Good; SENSOR_COUNT];
        for ((check, verdict), value) in self.checks.iter_mut().zip(verdicts.iter_mut()).zip(raw) {
            *verdict = check.update(value);
        }
        let good: [bool; SENSOR_COUNT] = core::array::from_fn(|i| {
            verdicts
                .get(i)
                .is_some_and(|v| *v == signal::SignalVerdict::Good)
        });
        let usable = core::array::from_fn(|i| {
            let good = good.get(i).copied().unwrap_or(false);
            good && (!self.config.enabled || !self.isolation.excludes(i))
        });
        self.relations.update(&raw, &good, &usable);
        if self.config.enabled {
            self.isolation
                .update(now, &verdicts, &self.relations, &raw, &self.checks);
        }
        self.accommodate(&raw, &usable);
        self.write_statuses();
        &self.readings
    }

    /// Each sensor's value: the reading while it is usable, else its estimate, else held.
    fn accommodate(&mut self, raw: &[f32; SENSOR_COUNT], usable: &[bool; SENSOR_COUNT]) {
        // The estimates cost a dozen transcendental functions: only a cycle that needs one
        // computes them.
        let estimates = if usable.iter().all(|u| *u) {
            [None; SENSOR_COUNT]
        } else {
            self.relations.estimates(raw, usable, &self.isolation)
        };
        let lanes = self
            .readings
            .values
            .iter_mut()
            .zip(self.readings.held_cycles.iter_mut())
            .zip(self.readings.ever_valid.iter_mut());
        let mut synthetic = 0_u16;
        for (i, ((value, held), ever)) in lanes.enumerate() {
            let reading = raw.get(i).copied().unwrap_or(f32::NAN);
            let source = if usable.get(i).copied().unwrap_or(false) {
                Some(reading)
            } else if !self.config.enabled {
                None
            } else {
                let estimate = estimates.get(i).copied().flatten();
                if estimate.is_some() {
                    synthetic |= 1_u16.checked_shl(i as u32).unwrap_or(0);
                }
                estimate
            };
            match source {
                Some(v) if v.is_finite() => {
                    *value = v;
                    *held = 0;
                    *ever = true;
                }
                _ => *held = held.saturating_add(1),
            }
        }
        self.readings.synthetic = synthetic;
    }

    fn write_statuses(&mut self) {
        for (i, status) in self.statuses.iter_mut().enumerate() {
            let synthetic = self.readings.synthetic & 1_u16.checked_shl(i as u32).unwrap_or(0);
            *status = self.isolation.status(i);
            status.synthetic = synthetic != 0;
        }
    }
}

#[cfg(test)]
mod tests;
