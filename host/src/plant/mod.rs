//! The host simulator plant: a flexible 747-class transport with its actuators, engines,
//! sensors and environment (source document section 3.1, Fig. 1: actuators block, aircraft
//! block, sensors block).
//!
//! Owns the whole simulated aircraft between the FCC's commands u and its measurements y:
//! - [`actuators`]: eq. (7)–(8) with the fault inputs f of the schedule (the scenario's
//!   fault vocabulary: `ftc_scenario::faults`); [`uncertainty`]: the aircraft data under a
//!   scenario's parametric uncertainty;
//! - [`dynamics`]: rigid body in six degrees of freedom with four elastic modes in mean axes,
//!   and RK4, over the state of [`state`]; [`kinematics`]: quaternion attitude, latitude,
//!   longitude and altitude over a spherical earth; [`aero`]: the coefficient tables, surface
//!   loads, forces and moments; [`engines`]: thrust;
//! - [`aircraft`]: the data file with every number's source; [`atmosphere`]: ISA;
//!   [`turbulence`]: wind, Dryden turbulence, 1−cosine gusts; [`gusts`]: when the aircraft
//!   enters each gust; [`sensors`]; [`trim`]; [`modes`].
//!
//! Guarantees:
//! - Time advances only through [`Plant::step`] / [`Plant::advance`], by a fixed step
//!   (1 kHz by default): the plant reads no clock.
//! - Commands are sampled every command period (the FCC's, 10 ms by default) and held: a
//!   healthy actuator reproduces the FCC's discrete actuator model exactly.
//! - Deterministic to the bit for a configuration and seed: [`Plant::state_bits`] lists the raw
//!   bits of every state for hashing.

pub mod actuators;
pub mod aero;
pub mod aircraft;
pub mod atmosphere;
pub mod dynamics;
pub mod engines;
pub mod gusts;
pub mod kinematics;
pub mod modes;
pub mod rng;
pub mod sensors;
pub mod state;
pub mod trim;
pub mod turbulence;
pub mod uncertainty;

pub use aircraft::{AircraftData, AircraftError};
pub use sensors::{SensorConfig, SensorOutputs};
pub use trim::{Trim, TrimConditions, TrimError};
pub use turbulence::EnvironmentConfig;

use actuators::ActuatorBank;
use aero::{Loads, SurfaceLoads};
use atmosphere::{calibrated_airspeed_mps, geopotential_m, Atmosphere};
use dynamics::{Aux, Frozen, Model};
use fcc::inputs::{Input, INPUT_COUNT, SURFACE_COUNT};
use ftc_scenario::faults::{self, ActuatorFault, FaultError, SensorFault, CHANNEL_COUNT};
use gusts::DiscreteGusts;
use kinematics::euler_from_quaternion;
use sensors::Sensors;
use serde::{Deserialize, Serialize};
use state::{ix, StateVector, MODE_COUNT};
use turbulence::Turbulence;

/// Everything a run of the plant is built from.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlantConfig {
    /// The aircraft.
    pub aircraft: AircraftData,
    /// The trimmed starting point (state, inputs, weight, flaps).
    pub initial: Trim,
    /// Air, wind, turbulence, gusts, seed.
    pub environment: EnvironmentConfig,
    /// Scheduled actuator faults.
    #[serde(default)]
    pub actuator_faults: Vec<ActuatorFault>,
    /// Scheduled sensor faults.
    #[serde(default)]
    pub sensor_faults: Vec<SensorFault>,
    /// Sensor models.
    #[serde(default)]
    pub sensors: SensorConfig,
    /// Plant integration rate (Hz).
    pub plant_rate_hz: f64,
    /// The FCC's command period Ts (s): commands are sampled and held at this period.
    pub command_period_s: f64,
    /// Scale of each surface actuator's time constant τ against `fcc::inputs::ACTUATORS`
    /// (parametric uncertainty: the FCC's actuator models keep the nominal τ); default 1.
    #[serde(default = "nominal_tau_scale")]
    pub surface_tau_scale: [f64; SURFACE_COUNT],
}

fn nominal_tau_scale() -> [f64; SURFACE_COUNT] {
    [1.0; SURFACE_COUNT]
}

/// Default plant rate (Hz).
pub const DEFAULT_PLANT_RATE_HZ: f64 = 1000.0;
/// Default command period: the FCC at 100 Hz (s).
pub const DEFAULT_COMMAND_PERIOD_S: f64 = 0.01;

impl PlantConfig {
    /// The embedded 747 trimmed at `conditions`, calm air seeded `seed`, no faults, default
    /// sensors and rates.
    pub fn trimmed(conditions: &TrimConditions, seed: u64) -> Result<PlantConfig, PlantError> {
        let aircraft = AircraftData::b747()?;
        let initial = Trim::solve(&aircraft, conditions)?;
        Ok(PlantConfig {
            aircraft,
            initial,
            environment: EnvironmentConfig {
                seed,
                temperature_offset_k: conditions.temperature_offset_k,
                ..EnvironmentConfig::default()
            },
            actuator_faults: Vec::new(),
            sensor_faults: Vec::new(),
            sensors: SensorConfig::default(),
            plant_rate_hz: DEFAULT_PLANT_RATE_HZ,
            command_period_s: DEFAULT_COMMAND_PERIOD_S,
            surface_tau_scale: nominal_tau_scale(),
        })
    }
}

/// Why a plant could not be built.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PlantError {
    /// The aircraft data are invalid.
    #[error(transparent)]
    Aircraft(#[from] AircraftError),
    /// The initial trim failed.
    #[error(transparent)]
    Trim(#[from] TrimError),
    /// A scheduled fault is invalid.
    #[error(transparent)]
    Fault(#[from] FaultError),
    /// The plant rate is not positive, or the command period is not a whole number of plant
    /// steps.
    #[error("plant rate {plant_rate_hz} Hz and command period {command_period_s} s must be positive, the period a whole number of plant steps")]
    Rates {
        /// The rate given.
        plant_rate_hz: f64,
        /// The period given.
        command_period_s: f64,
    },
    /// The sensor configuration does not have one valid spec per channel.
    #[error("sensor configuration needs {CHANNEL_COUNT} channels with non-negative values and positive rates")]
    Sensors,
    /// The initial state is not finite.
    #[error("initial state is not finite")]
    InitialState,
}

/// A report of the plant's state, in physical units.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlantState {
    /// Simulated time (s).
    pub time_s: f64,
    /// Latitude (rad).
    pub latitude_rad: f64,
    /// Longitude (rad).
    pub longitude_rad: f64,
    /// Geometric altitude (m).
    pub altitude_m: f64,
    /// Body velocity over the earth u, v, w (m/s).
    pub velocity_body_mps: [f64; 3],
    /// Velocity over the earth, north, east, down (m/s).
    pub velocity_ned_mps: [f64; 3],
    /// Attitude quaternion, body relative to NED, scalar first.
    pub quaternion: [f64; 4],
    /// Roll, pitch, yaw (rad).
    pub euler_rad: [f64; 3],
    /// Body rates p, q, r at the centre of gravity (rad/s).
    pub body_rates_rad_s: [f64; 3],
    /// Angle of attack (rad).
    pub alpha_rad: f64,
    /// Sideslip (rad).
    pub beta_rad: f64,
    /// True airspeed (m/s).
    pub true_airspeed_mps: f64,
    /// Calibrated airspeed (m/s).
    pub calibrated_airspeed_mps: f64,
    /// Mach number.
    pub mach: f64,
    /// Elastic mode coordinates η.
    pub eta: [f64; MODE_COUNT],
    /// Elastic mode rates η̇.
    pub eta_dot: [f64; MODE_COUNT],
    /// True actuator positions (rad; throttles N1 fraction).
    pub actuator_positions: [f64; INPUT_COUNT],
    /// Aerodynamically effective positions (after loss of efficiency).
    pub actuator_effective: [f64; INPUT_COUNT],
    /// Engine N1 (% of rated).
    pub n1_pct: [f64; 4],
    /// Engine thrust (N).
    pub thrust_n: [f64; 4],
}

/// The simulated aircraft.
#[derive(Clone, Debug)]
pub struct Plant {
    model: Model,
    atmosphere: Atmosphere,
    /// The steady wind, north, east, down (m/s).
    wind_ned_mps: [f64; 3],
    gusts: DiscreteGusts,
    turbulence: Turbulence,
    actuators: ActuatorBank,
    sensors: Sensors,
    x: StateVector,
    aux: Aux,
    /// What the current step holds constant, rebuilt in place at each step's start.
    frozen: Frozen,
    thrust_n: [f64; 4],
    step_s: f64,
    plant_rate_hz: f64,
    steps_per_command: u64,
    /// Steps left until the next command sample (0: sample at this step).
    steps_to_sample: u64,
    command_period_s: f64,
    step_index: u64,
    /// Attitude and air data at the last command period's end.
    period_end: PeriodEnd,
    /// The surface loads at the last step's end, the next one's start loads while the
    /// deflections stay.
    end_loads: SurfaceLoads,
}

/// The attitude and air data of the state at a command period's end, which the sensors, the
/// next period's rudder ratio changer and the state report all use: computed once there.
#[derive(Clone, Copy, Debug, Default)]
struct PeriodEnd {
    /// The step count it belongs to.
    step_index: u64,
    /// The derivative's quantities at this state (the air held as over the step just ended).
    aux: Aux,
    euler_rad: [f64; 3],
    geopotential_m: f64,
    calibrated_airspeed_mps: f64,
}

impl Plant {
    /// Build a plant at its trimmed initial state.
    pub fn new(config: PlantConfig) -> Result<Plant, PlantError> {
        config.aircraft.check()?;
        let rate_ok = config.plant_rate_hz.is_finite() && config.plant_rate_hz > 0.0;
        let steps = config.command_period_s * config.plant_rate_hz;
        let steps_per_command = libm::round(steps);
        if !(rate_ok && steps_per_command >= 1.0 && (steps - steps_per_command).abs() < 1e-9) {
            return Err(PlantError::Rates {
                plant_rate_hz: config.plant_rate_hz,
                command_period_s: config.command_period_s,
            });
        }
        for (i, f) in config.actuator_faults.iter().enumerate() {
            f.check(i, config.plant_rate_hz)?;
        }
        for (i, f) in config.sensor_faults.iter().enumerate() {
            f.check(i)?;
        }
        if !config.sensors.is_valid() {
            return Err(PlantError::Sensors);
        }
        let x = config.initial.state_vector();
        if x.iter().any(|v| !v.is_finite()) {
            return Err(PlantError::InitialState);
        }
        let step_s = 1.0 / config.plant_rate_hz;
        let model = Model::new(
            &config.aircraft,
            config.initial.conditions.weight_kg,
            config.initial.conditions.flaps_deg,
        );
        let atmosphere = Atmosphere {
            temperature_offset_k: config.environment.temperature_offset_k,
        };
        let mut actuators = ActuatorBank::new(
            &config.aircraft,
            &config.initial.inputs,
            config.actuator_faults.clone(),
            step_s,
        );
        actuators.scale_surface_tau(&config.surface_tau_scale, step_s);
        let turbulence = Turbulence::new(config.environment.turbulence, config.environment.seed);
        let mut plant = Plant {
            model,
            atmosphere,
            wind_ned_mps: config.environment.wind_ned_mps,
            gusts: DiscreteGusts::new(&config.environment.gusts),
            turbulence,
            actuators,
            sensors: Sensors::new(
                config.sensors.clone(),
                config.sensor_faults.clone(),
                config.environment.seed,
                &[0.0; CHANNEL_COUNT],
            ),
            x,
            aux: Aux::default(),
            frozen: Frozen::default(),
            thrust_n: [0.0; 4],
            step_s,
            plant_rate_hz: config.plant_rate_hz,
            steps_per_command: steps_per_command as u64,
            steps_to_sample: 0,
            command_period_s: config.command_period_s,
            step_index: 0,
            period_end: PeriodEnd::default(),
            end_loads: SurfaceLoads::default(),
        };
        let loads = plant.freeze(plant.with_turbulence(plant.gusts.at(0.0)));
        let (_, aux) = plant.model.derivative(&plant.frozen, &loads, &plant.x);
        plant.aux = aux;
        plant.thrust_n = plant.frozen.thrust.per_engine_n;
        plant.period_end = plant.attitude_and_air_data(aux);
        let truth = plant.truth();
        plant.sensors = Sensors::new(
            config.sensors,
            config.sensor_faults,
            config.environment.seed,
            &truth,
        );
        Ok(plant)
    }

    /// Trim the embedded 747 at `conditions`.
    pub fn trim(conditions: &TrimConditions) -> Result<Trim, TrimError> {
        let aircraft = AircraftData::b747().map_err(|_| TrimError::AircraftData)?;
        Trim::solve(&aircraft, conditions)
    }

    /// Simulated time (s).
    pub fn time_s(&self) -> f64 {
        self.step_index as f64 * self.step_s
    }

    /// Plant step (s).
    pub fn step_s(&self) -> f64 {
        self.step_s
    }

    /// The flight mechanics model.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The turbulence now plus the discrete gusts `discrete` (body axes, m/s).
    fn with_turbulence(&self, discrete: [f64; 3]) -> [f64; 3] {
        let turbulence = self.turbulence.velocity_mps();
        core::array::from_fn(|k| turbulence[k] + discrete[k])
    }

    /// Rebuild `self.frozen` for a step from the current state and the gust `gust` at its
    /// start; the surface loads now.
    fn freeze(&mut self, gust: [f64; 3]) -> Loads {
        self.model.freeze_mut(
            &mut self.frozen,
            &self.atmosphere,
            &self.x,
            self.wind_ned_mps,
            gust,
            self.actuators.positions(),
            self.actuators.efficiency(),
            self.actuators.flamed_out(),
        );
        let effective = self.actuators.effective();
        self.model
            .loads_reusing(&self.frozen, effective, &self.end_loads)
    }

    /// Advance one plant step with the FCC's commands `commands` (held: they are sampled only
    /// at the start of each command period).
    pub fn step(&mut self, commands: &[f64; INPUT_COUNT]) {
        let sample = self.steps_to_sample == 0;
        if sample {
            // The rudder ratio changer follows the calibrated airspeed once a command period.
            let cas_mps = self.current_attitude_and_air_data().calibrated_airspeed_mps;
            self.actuators.set_rudder_travel(cas_mps);
            self.actuators
                .latch_commands(commands, self.command_period_s);
            self.steps_to_sample = self.steps_per_command;
        }
        self.steps_to_sample -= 1;
        let h = self.step_s;
        let t_end = (self.step_index + 1) as f64 * h;
        // The turbulence filters' output before and after this step's draw: the air the step
        // starts and ends in.
        let t_start = self.time_s();
        let gusts = self
            .gusts
            .over_step(t_start, t_start + 0.5 * h, t_end, self.aux.airspeed_mps);
        let start = self.freeze(self.with_turbulence(gusts.start_mps));
        self.turbulence
            .advance(h, self.aux.airspeed_mps, self.x[ix::ALT]);
        self.frozen
            .set_gust_at_end(self.with_turbulence(gusts.end_mps));
        if let Some(departure) = gusts.midpoint_departure_mps {
            self.frozen.set_gust_midpoint_departure(departure);
        }
        self.actuators
            .advance(h, t_end, self.aux.alpha_rad, self.aux.beta_rad);
        self.model.surface_loads_into(
            &self.frozen,
            self.actuators.effective(),
            &mut self.end_loads,
        );
        let end = self.end_loads.at(self.frozen.mach_fraction());
        self.aux = self
            .model
            .rk4_mut(&self.frozen, &start, &end, &mut self.x, h);
        self.thrust_n = self.frozen.thrust.per_engine_n;
        self.step_index += 1;
        // The sensor lags see the truth once per command period (held between): the air data
        // lags are 50 ms and slower, so this costs nothing in accuracy and saves the air-data
        // computations on nine steps in ten. The truth is that of the state now, whatever the
        // plant rate: one more derivative a command period.
        if self.steps_to_sample == 0 {
            let (_, aux) = self
                .model
                .derivative_in_step(&self.frozen, &end, &self.x, 1.0);
            self.period_end = self.attitude_and_air_data(aux);
            let truth = self.truth();
            self.sensors.advance(self.command_period_s, &truth);
        }
    }

    /// Attitude, geopotential altitude and calibrated airspeed of the state now, with `aux`
    /// the derivative's quantities there.
    fn attitude_and_air_data(&self, aux: Aux) -> PeriodEnd {
        let altitude = geopotential_m(self.x[ix::ALT]);
        let air = self.frozen.air_at(&self.atmosphere, self.x[ix::ALT]);
        PeriodEnd {
            step_index: self.step_index,
            aux,
            euler_rad: euler_from_quaternion(self.quaternion()),
            geopotential_m: altitude,
            calibrated_airspeed_mps: calibrated_airspeed_mps(aux.mach, air.pressure_pa),
        }
    }

    /// [`attitude_and_air_data`](Self::attitude_and_air_data) at a command period's end, or
    /// with the last step's start quantities between.
    fn current_attitude_and_air_data(&self) -> PeriodEnd {
        if self.period_end.step_index == self.step_index {
            self.period_end
        } else {
            self.attitude_and_air_data(self.aux)
        }
    }

    /// Orders the surface actuators of `damped` into their damping mode, the others out of it
    /// ([`ActuatorBank::set_damped`]).
    pub fn set_damped(&mut self, damped: &[bool; INPUT_COUNT]) {
        self.actuators.set_damped(damped);
    }

    /// Which actuators are in their damping mode.
    pub fn damped(&self) -> &[bool; INPUT_COUNT] {
        self.actuators.damped()
    }

    /// Advance by `dt_total_s` (rounded to whole plant steps) with `commands` held.
    pub fn advance(&mut self, dt_total_s: f64, commands: &[f64; INPUT_COUNT]) {
        let steps = libm::round(dt_total_s / self.step_s).max(0.0) as u64;
        for _ in 0..steps {
            self.step(commands);
        }
    }

    /// True values of every sensor channel at a command period's end (`self.period_end`
    /// current).
    fn truth(&self) -> [f64; CHANNEL_COUNT] {
        let end = &self.period_end;
        let aux = &end.aux;
        let r = self.model.sensor_station;
        let r = [r.x_m, r.y_m, r.z_m];
        let omega = [self.x[ix::P], self.x[ix::Q], self.x[ix::R]];
        let wd = aux.omega_dot_rad_s2;
        let mut rates = omega;
        let mut accel = aux.specific_force_mps2;
        // Lever arm: ω̇ × r + ω × (ω × r).
        let wxr = [
            omega[1] * r[2] - omega[2] * r[1],
            omega[2] * r[0] - omega[0] * r[2],
            omega[0] * r[1] - omega[1] * r[0],
        ];
        let lever = [
            wd[1] * r[2] - wd[2] * r[1] + omega[1] * wxr[2] - omega[2] * wxr[1],
            wd[2] * r[0] - wd[0] * r[2] + omega[2] * wxr[0] - omega[0] * wxr[2],
            wd[0] * r[1] - wd[1] * r[0] + omega[0] * wxr[1] - omega[1] * wxr[0],
        ];
        for k in 0..3 {
            accel[k] += lever[k];
        }
        for (k, shape) in self.model.sensor_shapes.iter().enumerate() {
            let eta_dot = self.x[ix::ETA_DOT + k];
            accel[2] += shape[0] * aux.eta_ddot[k];
            rates[1] += shape[1] * eta_dot;
            rates[0] += shape[2] * eta_dot;
        }
        let euler = end.euler_rad;
        SensorOutputs {
            time_s: self.time_s(),
            body_rates_rad_s: rates,
            specific_force_mps2: accel,
            attitude_rad: [
                euler[0],
                euler[1],
                euler[2].rem_euclid(2.0 * core::f64::consts::PI),
            ],
            true_airspeed_mps: aux.airspeed_mps,
            calibrated_airspeed_mps: end.calibrated_airspeed_mps,
            mach: aux.mach,
            altitude_m: Atmosphere::pressure_altitude_of_geopotential_m(end.geopotential_m),
            vertical_speed_mps: -aux.velocity_ned_mps[2],
            alpha_rad: aux.alpha_rad,
            beta_rad: aux.beta_rad,
            actuator_positions: *self.actuators.positions(),
        }
        .to_channels()
    }

    /// Activates `fault` now (its t_on_s is replaced by the current time; t_off_s kept if
    /// later, else None).
    ///
    /// The fault joins the end of the schedule: if a fault scheduled before it already governs
    /// the input's motion, that one keeps doing so until it ends (loss of efficiency combines
    /// with any other fault). A stuck fault captures the position the surface has now. The
    /// fault is refused, with the reason, on the checks of a scheduled one ([`FaultError`],
    /// its index the fault's position in the schedule of faults not yet ended), or if its
    /// t_off_s is not a number.
    pub fn inject_fault(&mut self, fault: ActuatorFault) -> Result<(), FaultError> {
        let now = self.time_s();
        self.actuators.drop_ended_faults(now);
        let index = self.actuators.faults().len();
        if fault.t_off_s.is_some_and(f64::is_nan) {
            return Err(FaultError::Times { index });
        }
        let fault = ActuatorFault {
            t_on_s: now,
            t_off_s: fault.t_off_s.filter(|off| *off > now),
            ..fault
        };
        fault.check(index, self.plant_rate_hz)?;
        self.actuators.schedule_fault(fault);
        Ok(())
    }

    /// Ends every active fault on `input` now (as if its t_off_s were now). Faults scheduled
    /// to start later stay scheduled. From the next step the actuator follows its command
    /// again from where the fault left it.
    pub fn clear_fault(&mut self, input: Input) {
        let now = self.time_s();
        self.actuators.end_faults(input, now);
        self.actuators.drop_ended_faults(now);
    }

    /// The actuator faults active now, in schedule order, with their activation and
    /// deactivation times.
    pub fn active_faults(&self) -> Vec<ActuatorFault> {
        let now = self.time_s();
        self.actuators
            .faults()
            .iter()
            .filter(|f| faults::is_active(now, f.t_on_s, f.t_off_s))
            .copied()
            .collect()
    }

    /// The sensors' reading at the current time.
    pub fn sensors(&mut self) -> SensorOutputs {
        let t = self.time_s();
        self.sensors.read(t)
    }

    fn quaternion(&self) -> [f64; 4] {
        [
            self.x[ix::Q0],
            self.x[ix::Q1],
            self.x[ix::Q2],
            self.x[ix::Q3],
        ]
    }

    /// The state now, in physical units. At a command period's end (where the closed loop
    /// reads it) air data and velocity over the earth are those of the state now; between, those
    /// of the last step's start. Thrust is the last step's (held over a step).
    pub fn state(&self) -> PlantState {
        let air_data = self.current_attitude_and_air_data();
        let aux = &air_data.aux;
        let e = &self.model.aircraft().engines;
        let positions = *self.actuators.positions();
        PlantState {
            time_s: self.time_s(),
            latitude_rad: self.x[ix::LAT],
            longitude_rad: self.x[ix::LON],
            altitude_m: self.x[ix::ALT],
            velocity_body_mps: [self.x[ix::U], self.x[ix::V], self.x[ix::W]],
            velocity_ned_mps: aux.velocity_ned_mps,
            quaternion: self.quaternion(),
            euler_rad: air_data.euler_rad,
            body_rates_rad_s: [self.x[ix::P], self.x[ix::Q], self.x[ix::R]],
            alpha_rad: aux.alpha_rad,
            beta_rad: aux.beta_rad,
            true_airspeed_mps: aux.airspeed_mps,
            calibrated_airspeed_mps: air_data.calibrated_airspeed_mps,
            mach: aux.mach,
            eta: core::array::from_fn(|k| self.x[ix::ETA + k]),
            eta_dot: core::array::from_fn(|k| self.x[ix::ETA_DOT + k]),
            actuator_positions: positions,
            actuator_effective: *self.actuators.effective(),
            n1_pct: core::array::from_fn(|k| {
                e.n1_idle_pct
                    + positions[fcc::inputs::SURFACE_COUNT + k] * (e.n1_max_pct - e.n1_idle_pct)
            }),
            thrust_n: self.thrust_n,
        }
    }

    /// The raw bits of every state of the plant (integrator, actuators, turbulence filters,
    /// sensor filters and holds), for hashing determinism.
    pub fn state_bits(&self) -> Vec<u64> {
        let mut out = Vec::with_capacity(256);
        out.push(self.step_index);
        out.extend(self.x.iter().map(|v| v.to_bits()));
        self.actuators.push_bits(&mut out);
        self.turbulence.push_bits(&mut out);
        self.sensors.push_bits(&mut out);
        self.gusts.push_bits(&mut out);
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ftc_scenario::{ActuatorFaultKind, DiscreteGust, OscillationMode, TurbulenceSeverity};

    fn cruise(seed: u64, turbulence: TurbulenceSeverity) -> (PlantConfig, [f64; INPUT_COUNT]) {
        let mut config =
            PlantConfig::trimmed(&TrimConditions::new(5_000.0, 200.0), seed).expect("trims");
        config.environment.turbulence = turbulence;
        let commands = config.initial.inputs;
        (config, commands)
    }

    #[test]
    fn same_seed_same_bits_different_seed_different_bits() {
        let run = |seed| {
            let (config, mut commands) = cruise(seed, TurbulenceSeverity::Moderate);
            let mut plant = Plant::new(config).expect("plant");
            commands[Input::AileronInnerLeft.index()] = 0.05;
            let mut readings = Vec::new();
            for _ in 0..200 {
                plant.advance(0.01, &commands);
                readings.push(plant.sensors().body_rates_rad_s[0].to_bits());
            }
            (plant.state_bits(), readings)
        };
        let (a, ra) = run(7);
        let (b, rb) = run(7);
        let (c, rc) = run(8);
        assert_eq!(a, b);
        assert_eq!(ra, rb);
        assert_ne!(a, c);
        assert_ne!(ra, rc);
    }

    #[test]
    fn a_200_hz_plant_reads_as_the_1_khz_one_within_a_tenth_of_the_sensor_noise() {
        // Nothing in the step depends on its length but RK4's own error: the actuators are
        // solved exactly, the surface deflections vary linearly over a step, the discrete
        // gusts take their exact value at its midpoint, and the sensors sample the state at
        // the command period's end. So the shortest gust of the comparison (a 15 m 1−cosine
        // gust on all three axes, 0.15 s) and aileron, elevator and rudder doublets at 200 Hz
        // read, every 10 ms, as at 1 kHz to under a tenth of the noise of each sensor (the
        // vertical accelerometer, the worst, at 0.083σ). Before the gusts were entered at a
        // latched airspeed and read at the midpoint the same flight was 1.24σ off.
        let run = |rate_hz: f64| {
            let (mut config, trim) = cruise(1, TurbulenceSeverity::None);
            config.plant_rate_hz = rate_hz;
            config.sensors = SensorConfig::ideal(100.0);
            config.environment.gusts = vec![DiscreteGust {
                t_start_s: 1.0,
                half_length_m: 15.0,
                amplitude_mps: [2.0, 3.0, -5.0],
            }];
            let mut plant = Plant::new(config).expect("plant");
            let mut readings = Vec::new();
            for k in 0..600 {
                let t = k as f64 * 0.01;
                let d = if (3.0..3.5).contains(&t) {
                    0.05
                } else if (3.5..4.0).contains(&t) {
                    -0.05
                } else {
                    0.0
                };
                let mut u = trim;
                for (input, sign) in [
                    (Input::AileronInnerLeft, 1.0),
                    (Input::AileronInnerRight, -1.0),
                    (Input::ElevatorLeft, 1.0),
                    (Input::ElevatorRight, 1.0),
                    (Input::Rudder, 1.0),
                ] {
                    u[input.index()] += sign * d;
                }
                plant.advance(0.01, &u);
                let s = plant.sensors();
                let mut flight = [0.0; 16];
                flight[0..3].copy_from_slice(&s.body_rates_rad_s);
                flight[3..6].copy_from_slice(&s.specific_force_mps2);
                flight[6..9].copy_from_slice(&s.attitude_rad);
                flight[9..].copy_from_slice(&[
                    s.true_airspeed_mps,
                    s.calibrated_airspeed_mps,
                    s.mach,
                    s.altitude_m,
                    s.vertical_speed_mps,
                    s.alpha_rad,
                    s.beta_rad,
                ]);
                readings.push(flight);
            }
            readings
        };
        let fast = run(1000.0);
        let noise = SensorConfig::default();
        for rate_hz in [500.0, 200.0] {
            let slow = run(rate_hz);
            for (k, (a, b)) in fast.iter().zip(slow.iter()).enumerate() {
                for (channel, ((x, y), spec)) in
                    a.iter().zip(b.iter()).zip(&noise.channels).enumerate()
                {
                    // Heading is read in [0, 2π).
                    let d = (x - y).abs();
                    let d = d.min(2.0 * core::f64::consts::PI - d);
                    assert!(
                        d < 0.1 * spec.noise_std,
                        "channel {channel} at {:.2} s: {x} at 1 kHz, {y} at {rate_hz} Hz",
                        (k + 1) as f64 * 0.01
                    );
                }
            }
        }
    }

    #[test]
    fn a_gust_is_entered_at_the_airspeed_of_its_entry_and_peaks_half_its_length_later() {
        // The gust's shape is fixed in time when the aircraft enters it: its peak comes d/V
        // after its start, V the airspeed at entry, at every plant rate.
        for rate_hz in [200.0, 1000.0] {
            let (mut config, trim) = cruise(1, TurbulenceSeverity::None);
            config.plant_rate_hz = rate_hz;
            let gust = DiscreteGust {
                t_start_s: 0.5,
                half_length_m: 40.0,
                amplitude_mps: [1.0, -2.0, 6.0],
            };
            config.environment.gusts = vec![gust];
            let mut plant = Plant::new(config).expect("plant");
            plant.advance(0.5, &trim);
            assert_eq!(plant.gusts.entry_speeds_mps(), [None]);
            plant.advance(0.01, &trim);
            let speed = plant.gusts.entry_speeds_mps()[0].expect("entered");
            // In trim at 200 m/s the airspeed before entry is the trimmed one.
            assert!((speed - 200.0).abs() < 1e-3, "{speed}");
            let peak = plant.gusts.at(0.5 + 40.0 / speed);
            for (p, a) in peak.iter().zip(gust.amplitude_mps) {
                assert!((p - a).abs() < 1e-12, "{peak:?}");
            }
            // A quarter of the way in, (1 − cos(π/2))/2 = 1/2 of the peak; gone after 2d.
            let quarter = plant.gusts.at(0.5 + 20.0 / speed);
            assert!((quarter[2] - 3.0).abs() < 1e-12, "{quarter:?}");
            assert_eq!(plant.gusts.at(0.5 + 80.0 / speed + 1e-6), [0.0; 3]);
            assert_eq!(plant.gusts.at(0.499), [0.0; 3]);
        }
    }

    #[test]
    fn loss_of_efficiency_scales_the_rudders_yaw_but_not_its_sensor() {
        let yaw = |factor: Option<f64>| {
            let (mut config, mut commands) = cruise(1, TurbulenceSeverity::None);
            config.sensors = SensorConfig::ideal(100.0);
            if let Some(factor) = factor {
                config.actuator_faults.push(ActuatorFault {
                    input: Input::Rudder,
                    kind: ActuatorFaultKind::LossOfEfficiency { factor },
                    t_on_s: 0.0,
                    t_off_s: None,
                });
            }
            let mut plant = Plant::new(config).expect("plant");
            commands[Input::Rudder.index()] = 0.05;
            plant.advance(0.3, &commands);
            let measured = plant.sensors().actuator_positions[Input::Rudder.index()];
            (plant.state().body_rates_rad_s[2], measured)
        };
        let (r_healthy, pos_healthy) = yaw(None);
        let (r_faulty, pos_faulty) = yaw(Some(0.5));
        assert_eq!(
            pos_healthy, pos_faulty,
            "the position sensor sees no loss of efficiency"
        );
        // Within 0.3 s the yaw rate response is linear in the rudder's effect.
        assert!(
            (r_faulty / r_healthy - 0.5).abs() < 0.02,
            "{r_faulty} vs {r_healthy}"
        );
    }

    #[test]
    fn engine_flame_out_yaws_toward_the_dead_engine() {
        let (mut config, commands) = cruise(1, TurbulenceSeverity::None);
        config.actuator_faults.push(ActuatorFault {
            input: Input::Throttle1,
            kind: ActuatorFaultKind::FlameOut,
            t_on_s: 0.5,
            t_off_s: None,
        });
        let mut plant = Plant::new(config).expect("plant");
        plant.advance(0.5, &commands);
        let n1_start = plant.state().n1_pct[0];
        plant.advance(4.5, &commands);
        let s = plant.state();
        assert!(s.thrust_n[0] < 0.0, "windmill drag only: {}", s.thrust_n[0]);
        // Spool-down to the 8 % windmill N1 with τ = 3 s (data file): 8 + (N1₀ − 8)·e^(−4.5/3).
        let expected = 8.0 + (n1_start - 8.0) * libm::exp(-4.5 / 3.0);
        assert!(
            (s.n1_pct[0] - expected).abs() < 0.05,
            "N1 {} vs {expected}",
            s.n1_pct[0]
        );
        // Engine 1 is the left outboard one: the aircraft yaws left (r < 0).
        assert!(
            s.body_rates_rad_s[2] < -1e-3,
            "yaw rate {}",
            s.body_rates_rad_s[2]
        );
    }

    #[test]
    fn bad_rates_and_faults_are_refused() {
        let (mut config, _) = cruise(1, TurbulenceSeverity::None);
        config.command_period_s = 0.0105;
        assert!(matches!(
            Plant::new(config.clone()),
            Err(PlantError::Rates { .. })
        ));
        config.command_period_s = 0.01;
        config.actuator_faults.push(ActuatorFault {
            input: Input::Rudder,
            kind: ActuatorFaultKind::FlameOut,
            t_on_s: 0.0,
            t_off_s: None,
        });
        assert!(matches!(Plant::new(config), Err(PlantError::Fault(_))));
    }

    #[test]
    fn a_stuck_fault_injected_at_run_time_holds_the_surface_until_cleared() {
        let (config, mut commands) = cruise(1, TurbulenceSeverity::None);
        let i = Input::AileronInnerLeft.index();
        let mut plant = Plant::new(config).expect("plant");
        commands[i] = 0.05;
        plant.advance(0.5, &commands);
        let now = plant.time_s();
        let fault = ActuatorFault {
            input: Input::AileronInnerLeft,
            kind: ActuatorFaultKind::StuckCurrent,
            t_on_s: 123.0,
            t_off_s: Some(0.1),
        };
        assert_eq!(plant.inject_fault(fault), Ok(()));
        let active = plant.active_faults();
        assert_eq!(
            active,
            vec![ActuatorFault {
                t_on_s: now,
                t_off_s: None,
                ..fault
            }],
            "t_on is now, a t_off already past is dropped"
        );
        let held = plant.state().actuator_positions[i];
        assert!((held - 0.05).abs() < 1e-3, "the surface had reached {held}");
        commands[i] = 0.1;
        plant.advance(0.5, &commands);
        assert_eq!(
            plant.state().actuator_positions[i],
            held,
            "stuck surface moved"
        );

        plant.clear_fault(Input::AileronInnerLeft);
        assert!(plant.active_faults().is_empty());
        plant.step(&commands);
        let first = plant.state().actuator_positions[i];
        assert!(
            first > held && first - held < 0.01,
            "it leaves from where it was held: {held} → {first}"
        );
        plant.advance(1.0, &commands);
        // τ = 60 ms (fcc::inputs::ACTUATORS): 1 s is 17 time constants.
        let after = plant.state().actuator_positions[i];
        assert!(
            (after - 0.1).abs() < 1e-6,
            "follows its command again: {after}"
        );
    }

    #[test]
    fn an_injected_fault_keeps_a_later_t_off_and_ends_there() {
        let (config, commands) = cruise(1, TurbulenceSeverity::None);
        let mut plant = Plant::new(config).expect("plant");
        plant.advance(0.2, &commands);
        let off = plant.time_s() + 0.1;
        let fault = ActuatorFault {
            input: Input::Rudder,
            kind: ActuatorFaultKind::Runaway { rate: 0.1 },
            t_on_s: 0.0,
            t_off_s: Some(off),
        };
        plant.inject_fault(fault).expect("valid");
        assert_eq!(plant.active_faults()[0].t_off_s, Some(off));
        let r = Input::Rudder.index();
        let start = plant.state().actuator_positions[r];
        plant.advance(0.05, &commands);
        let moved = plant.state().actuator_positions[r] - start;
        assert!((moved - 0.005).abs() < 1e-9, "0.1 rad/s for 50 ms: {moved}");
        plant.advance(0.1, &commands);
        assert!(plant.active_faults().is_empty(), "ended at its t_off");
    }

    #[test]
    fn invalid_injected_faults_are_refused() {
        let (config, commands) = cruise(1, TurbulenceSeverity::None);
        let mut plant = Plant::new(config).expect("plant");
        plant.advance(0.1, &commands);
        let fault = |input, kind, t_off_s| ActuatorFault {
            input,
            kind,
            t_on_s: 0.0,
            t_off_s,
        };
        let refused = [
            fault(Input::Rudder, ActuatorFaultKind::FlameOut, None),
            fault(Input::Throttle2, ActuatorFaultKind::Disconnected, None),
            fault(
                Input::ElevatorLeft,
                ActuatorFaultKind::LossOfEfficiency { factor: 1.5 },
                None,
            ),
            fault(
                Input::ElevatorLeft,
                ActuatorFaultKind::Oscillatory {
                    mode: OscillationMode::Liquid,
                    amplitude: 0.01,
                    frequency_hz: 600.0,
                },
                None,
            ),
            fault(
                Input::ElevatorLeft,
                ActuatorFaultKind::StuckAt {
                    position: f64::INFINITY,
                },
                None,
            ),
            fault(
                Input::ElevatorLeft,
                ActuatorFaultKind::StuckCurrent,
                Some(f64::NAN),
            ),
        ];
        for f in refused {
            assert!(plant.inject_fault(f).is_err(), "{f:?} accepted");
        }
        assert_eq!(
            plant.inject_fault(fault(Input::Rudder, ActuatorFaultKind::FlameOut, None)),
            Err(FaultError::WrongDevice {
                index: 0,
                input: "rudder"
            })
        );
        assert!(plant.active_faults().is_empty());
    }

    #[test]
    fn injection_at_the_same_time_gives_the_same_bits_as_scheduling_it() {
        let fault = ActuatorFault {
            input: Input::ElevatorRight,
            kind: ActuatorFaultKind::Oscillatory {
                mode: OscillationMode::Liquid,
                amplitude: 0.01,
                frequency_hz: 2.0,
            },
            t_on_s: 0.0,
            t_off_s: None,
        };
        let run = |inject_at_step: Option<u64>, scheduled_at_step: Option<u64>| {
            let (mut config, commands) = cruise(7, TurbulenceSeverity::Moderate);
            let step_s = 1.0 / config.plant_rate_hz;
            if let Some(n) = scheduled_at_step {
                config.actuator_faults.push(ActuatorFault {
                    t_on_s: n as f64 * step_s,
                    ..fault
                });
            }
            let mut plant = Plant::new(config).expect("plant");
            for n in 0..2000 {
                if inject_at_step == Some(n) {
                    plant.inject_fault(fault).expect("valid");
                }
                plant.step(&commands);
            }
            plant.state_bits()
        };
        let injected = run(Some(1000), None);
        assert_eq!(injected, run(Some(1000), None), "same injection, same bits");
        assert_eq!(
            injected,
            run(None, Some(1000)),
            "injected now acts as if scheduled for now"
        );
        assert_ne!(injected, run(Some(1001), None));
    }
}
