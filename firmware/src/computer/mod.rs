//! The fixed-step flight control computer: one [`FlightControlComputer::step`] per cycle runs
//! the whole chain of the source document's Fig. 1 and section 3.1.2:
//!
//! 1. the flight-sensor monitoring ([`crate::fdd::sensors`]) and input validation
//!    (`validation.rs`): each flight sensor is checked, by its own signal and by analytical
//!    redundancy, and a lost or isolated one replaced by its estimate; a quantity with no
//!    source left is held, and after [`FccConfig::max_stale_cycles`] the computer degrades
//!    (holds its commands) and says so in [`crate::io::FccStatus`];
//! 2. fault monitoring ([`crate::fdd::FddSystem::observe`]) on the measured positions, with
//!    the rudder's stops where the ratio changer has them at the measured airspeed;
//! 3. reconfiguration ([`crate::control::reconfiguration`]) from the channels' verdicts;
//! 4. the outer loops and the NDI rate controller: the six commands;
//! 5. the control distribution over the 24 inputs, inside their travel (the rudder's
//!    narrowed with airspeed: [`crate::inputs::rudder_travel_limit`]);
//! 6. the commands committed to the fault monitoring's actuator models.
//!
//! The rate is configurable from 50 to 400 Hz ([`config`]); the work per step is bounded and
//! allocation free, and no input can make it panic. [`FlightControlComputer::step`] runs the
//! steps above as one named method each, in that order.

pub mod config;
mod validation;

use crate::control::autopilot::{
    AircraftState, FlightLoops, PilotInputs, StabilizerTrim, ThrustMode,
};
use crate::control::direct::DirectLaw;
use crate::control::distribution::{
    Allocation, ControlDistribution, DistributionConfig, InputRole,
};
use crate::control::effectiveness::{Derivatives, Effectiveness, FlightCondition};
use crate::control::indi::IncrementalController;
use crate::control::ndi::RateController;
use crate::control::reconfiguration::{self, ChannelHealth, FaultEstimate, Reconfiguration, Stage};
use crate::control::VirtualCommands;
use crate::fdd::damage::{self, DamageInputs, DamageMonitor, SurfaceGroup};
use crate::fdd::sensors::FlightSensorMonitor;
use crate::fdd::{self, FddSystem};
use crate::health::{FaultType, HealthState};
use crate::inputs::{mean_over, Input, PerInput};
use crate::io::{FccInputs, FccOutputs, FccStatus, InputQuality};
use crate::time::Instant;
pub use config::{FccConfig, FccConfigError, InnerLoop, MAX_RATE_HZ, MIN_RATE_HZ};
use validation::InputValidation;

/// The FCC keeps the rudder inside the ratio changer's travel at a calibrated airspeed this
/// much above the measured one (m/s), so that an air-data error up to it never drives a
/// healthy rudder into its stop, where the actuator would not follow the command and the
/// residual would grow. It costs 4 % of the travel at cruise (8.8° of 9.2°).
pub const TRAVEL_CAS_MARGIN_MPS: f32 = 3.0;

/// The bits of [`InputQuality::synthetic`] of the three rate gyros.
const RATE_SENSORS: u16 = 0b111;

/// The flight control computer.
#[derive(Clone, Debug)]
pub struct FlightControlComputer {
    ts_s: f32,
    max_stale_cycles: u32,
    fdd: FddSystem,
    sensors: FlightSensorMonitor,
    damage: DamageMonitor,
    ndi: RateController,
    indi: IncrementalController,
    distribution: ControlDistribution,
    reconfiguration: Reconfiguration,
    loops: FlightLoops,
    inner_loop: InnerLoop,
    direct: DirectLaw,
    autothrottle: bool,
    trim: StabilizerTrim,
    inputs: InputValidation,
    output: FccOutputs,
    /// True once a cycle has run the loops: the first takes over from the positions measured.
    engaged: bool,
    /// The NDI's integral at the last cycle with every channel healthy and nominal: what it
    /// held before a fault, for the hand-over to the feed-forward.
    fault_free_integral: [f32; 3],
}

/// What the control steps of one cycle decided, before it is committed.
struct Control {
    commands: PerInput<f32>,
    demand: VirtualCommands,
    unmet: VirtualCommands,
    passes: u8,
    saturated: PerInput<bool>,
    degraded: bool,
}

fn health_of(status: &fdd::ChannelStatus) -> ChannelHealth {
    let oscillation_identified = status
        .identified
        .is_some_and(|f| f.fault_type == crate::health::FaultType::Oscillatory);
    ChannelHealth {
        state: status.state,
        fault: status.identified.map(|f| FaultEstimate {
            fault_type: f.fault_type,
            value: f.value,
        }),
        shaking: !status.passivated && (status.oscillating || oscillation_identified),
    }
}

impl FlightControlComputer {
    /// A computer with a validated configuration, its commands at neutral.
    pub fn new(config: &FccConfig) -> Result<FlightControlComputer, FccConfigError> {
        if !(MIN_RATE_HZ..=MAX_RATE_HZ).contains(&config.rate_hz) {
            return Err(FccConfigError::Rate(config.rate_hz));
        }
        let ts_s = 1.0 / config.rate_hz as f32;
        if (config.fdd.ts_s - ts_s).abs() > 1e-6 * ts_s.max(1e-3) {
            return Err(FccConfigError::FddSampleTime);
        }
        let fdd = FddSystem::new(&config.fdd).map_err(FccConfigError::Fdd)?;
        let sensors = FlightSensorMonitor::new(&config.fdd.sensors, ts_s)
            .map_err(|e| FccConfigError::Fdd(fdd::ConfigError::Sensors(e)))?;
        let damage = DamageMonitor::new(&config.fdd.damage, ts_s)
            .map_err(|e| FccConfigError::Fdd(fdd::ConfigError::Damage(e)))?;
        let ndi = RateController::new(config.ndi, ts_s).map_err(FccConfigError::Ndi)?;
        let indi = IncrementalController::new(config.indi, ts_s).map_err(FccConfigError::Indi)?;
        let neutral = PerInput::from_fn(reconfiguration::neutral);
        let distribution = ControlDistribution::new(
            DistributionConfig {
                sample_time_s: ts_s,
                ..config.distribution
            },
            &neutral,
        )
        .map_err(FccConfigError::Distribution)?
        .with_allocator(config.allocation);
        let reconfiguration = Reconfiguration::new(config.reconfiguration)
            .map_err(FccConfigError::Reconfiguration)?;
        if !config.direct.is_valid() {
            return Err(FccConfigError::DirectGains);
        }
        let status = FccStatus {
            now: Instant::ZERO,
            cycle: 0,
            channels: PerInput::splat(None),
            reconfiguration: *reconfiguration.channels(),
            stage: Stage::Nominal,
            demand: VirtualCommands::default(),
            unmet: VirtualCommands::default(),
            passes: 0,
            saturated: PerInput::splat(false),
            quality: InputQuality::default(),
            sensors: *sensors.statuses(),
            sensor_decision: 0,
            sensor_unexplained: false,
            sensor_relations: sensors.relations(),
            degraded: true,
        };
        Ok(FlightControlComputer {
            ts_s,
            max_stale_cycles: config.max_stale_cycles,
            fdd,
            sensors,
            damage,
            ndi,
            indi,
            distribution,
            reconfiguration,
            loops: FlightLoops::default(),
            inner_loop: config.inner_loop,
            direct: DirectLaw::new(config.direct),
            autothrottle: config.autothrottle,
            trim: StabilizerTrim::default(),
            inputs: InputValidation::new(neutral),
            output: FccOutputs {
                commands: neutral,
                status,
            },
            engaged: false,
            fault_free_integral: [0.0; 3],
        })
    }

    /// The sample time (s).
    pub fn sample_time_s(&self) -> f32 {
        self.ts_s
    }

    /// The last cycle's outputs.
    pub fn outputs(&self) -> &FccOutputs {
        &self.output
    }

    /// The surface-damage monitor: its estimates per group, beyond the verdicts the channels
    /// carry.
    pub fn damage(&self) -> &DamageMonitor {
        &self.damage
    }

    /// Runs one cycle at `now`.
    pub fn step(&mut self, now: Instant, inputs: &FccInputs) -> &FccOutputs {
        let readings = *self.sensors.update(now, &inputs.measurements);
        self.inputs.update(inputs, &readings);
        self.narrow_travel();
        let air = self.inputs.good.air;
        let model = FlightCondition::from_air_data(air.mach, air.altitude, air.tas)
            .ok()
            .map(|condition| (condition, Effectiveness::at(&condition)));
        self.monitor(now, &inputs.measurements.actuator_positions, model.as_ref());
        let control = self.control(now, model.as_ref(), &inputs.pilot);
        self.commit(now, control)
    }

    /// The rudder ratio changer narrows the rudder's travel with airspeed: the identifiers
    /// learn where its stops are now, and the distribution keeps the commands inside them
    /// with a margin for the air data's error.
    fn narrow_travel(&mut self) {
        let cas = self.inputs.good.air.cas;
        let stops = PerInput::from_fn(|input| input.travel_limits(cas));
        self.fdd.set_travel_limits(&stops);
        let travel = PerInput::from_fn(|input| input.travel_limits(cas + TRAVEL_CAS_MARGIN_MPS));
        self.distribution.set_travel_limits(&travel);
    }

    /// Fault monitoring, phase 1, on the raw positions (a missing one is the FDD's to judge),
    /// the surface-damage monitoring at the flight condition, and the reconfiguration from
    /// their verdicts.
    fn monitor(
        &mut self,
        now: Instant,
        positions: &PerInput<f32>,
        model: Option<&(FlightCondition, Effectiveness)>,
    ) {
        let statuses = self.fdd.observe(now, positions);
        let mut health = PerInput::splat(ChannelHealth::default());
        // The outputs are written where they live: built whole and moved, they cost three
        // copies of several kilobytes a step.
        let channels = &mut self.output.status.channels;
        *channels = PerInput::splat(None);
        for status in statuses {
            health[status.input] = health_of(status);
            channels[status.input] = Some(*status);
        }
        self.watch_damage(now, model, &mut health);
        self.reconfiguration.update(now, &health);
    }

    /// The surface-damage monitor on the validated rates, vanes and positions. A group it
    /// finds damaged speaks through its inputs' channels (state, identified loss of efficiency
    /// and event times), where the component-level channel has found nothing: one verdict
    /// per input, on the bus and in every display. It holds while the rates are estimates.
    fn watch_damage(
        &mut self,
        now: Instant,
        model: Option<&(FlightCondition, Effectiveness)>,
        health: &mut PerInput<ChannelHealth>,
    ) {
        let rates_measured = self.inputs.quality.synthetic & RATE_SENSORS == 0;
        let Some((condition, effectiveness)) = model.filter(|_| rates_measured) else {
            self.damage.hold();
            return;
        };
        let faulty = PerInput::from_fn(|input| health[input].state != HealthState::Healthy);
        let good = &self.inputs.good;
        self.damage.update(
            now,
            &DamageInputs {
                condition,
                effectiveness,
                alpha_rad: good.air.alpha,
                beta_rad: good.air.beta,
                rates_rad_s: good.rates,
                positions: &good.positions,
                faulty: &faulty,
                travel: self.distribution.travel_limits(),
            },
        );
        let channels = &mut self.output.status.channels;
        for input in Input::ALL {
            if faulty[input] {
                continue;
            }
            let Some(group) =
                SurfaceGroup::of(input).and_then(|g| self.damage.groups().get(g.index()))
            else {
                continue;
            };
            if let Some(status) = channels[input].as_mut() {
                damage::speak_through(status, group);
            }
            if let Some(factor) = group.identified {
                health[input] = ChannelHealth {
                    state: HealthState::Identified,
                    fault: Some(FaultEstimate {
                        fault_type: FaultType::LossOfEfficiency,
                        value: factor,
                    }),
                    shaking: false,
                };
            }
        }
    }

    /// The cycle's commands: flown from the validated inputs, or last cycle's held when data
    /// is stale or the flight condition cannot be computed.
    fn control(
        &mut self,
        now: Instant,
        model: Option<&(FlightCondition, Effectiveness)>,
        pilot: &PilotInputs,
    ) -> Control {
        match model {
            Some((condition, b)) if !self.inputs.stale(self.max_stale_cycles) => {
                self.fly(now, condition, b, pilot)
            }
            _ => Control {
                commands: self.output.commands,
                demand: self.output.status.demand,
                unmet: self.output.status.unmet,
                passes: 0,
                saturated: PerInput::splat(false),
                degraded: true,
            },
        }
    }

    /// The loops, the NDI, the stabilizer trim and the distribution at `condition`.
    fn fly(
        &mut self,
        now: Instant,
        condition: &FlightCondition,
        b: &Effectiveness,
        pilot: &PilotInputs,
    ) -> Control {
        if !self.engaged {
            // Bumpless engagement on a flying aircraft: the rate limits and the autothrottle
            // start from the measured positions (N1 for the engines).
            self.distribution.start_from(&self.inputs.good.positions);
            self.engaged = true;
        }
        if self.inner_loop == InnerLoop::Direct {
            return self.fly_direct(now, pilot);
        }
        let previous = *self.distribution.previous();
        let trim = self.stabilizer_trim(condition, &previous);
        let roles = self
            .reconfiguration
            .roles(now, &self.inputs.good.positions, trim);
        self.hand_over_integral(now, b, &roles, &previous);
        let demand = self.demand(condition, b, &roles, pilot, &previous);
        let Allocation {
            commands,
            unmet,
            saturated,
            passes,
            solved,
        } = self.distribution.allocate(&demand, b, &roles);
        Control {
            commands,
            demand,
            unmet,
            passes,
            saturated,
            degraded: !solved,
        }
    }

    /// The direct law: the pilot's inputs through its gains, the excluded inputs fixed; no
    /// demand is made, so none is unmet.
    fn fly_direct(&mut self, now: Instant, pilot: &PilotInputs) -> Control {
        let positions = self.inputs.good.positions;
        let stabilizer = self.direct.stabilizer_trim(&positions);
        let roles = self.reconfiguration.roles(now, &positions, stabilizer);
        let commands = self.direct.commands(pilot, &positions, &roles);
        // The distribution is not run; its memory follows, for the rate box if the law changes.
        self.distribution.start_from(&commands);
        Control {
            commands,
            demand: VirtualCommands::default(),
            unmet: VirtualCommands::default(),
            passes: 0,
            saturated: PerInput::splat(false),
            degraded: false,
        }
    }

    /// The NDI's integral hands over to the feed-forward what it absorbed of the moment of a
    /// surface excluded this cycle, whose measured position the distribution now compensates
    /// (the moment between where it is and the `previous` command the distribution had
    /// counted on), so the two do not count it twice ([`RateController::hand_over`]).
    fn hand_over_integral(
        &mut self,
        now: Instant,
        b: &Effectiveness,
        roles: &PerInput<InputRole>,
        previous: &PerInput<f32>,
    ) {
        let fault_free = self.reconfiguration.overall() == Stage::Nominal
            && self.output.status.channels.iter().flatten().all(|c| {
                matches!(
                    c.state,
                    crate::health::HealthState::Healthy | crate::health::HealthState::Cleared
                )
            });
        if fault_free {
            self.fault_free_integral = self.ndi.integral_rad_s2();
            return;
        }
        let mut unexpected = PerInput::splat(0.0_f32);
        let mut any = false;
        let lanes = unexpected
            .iter_mut()
            .zip(self.reconfiguration.channels().iter().zip(roles.iter()))
            .zip(previous.iter());
        for ((delta, (channel, role)), &counted) in lanes {
            if let (
                Some(at),
                InputRole::Fixed {
                    position: Some(p), ..
                },
            ) = (channel.excluded_at, role)
            {
                if at == now && channel.stage == Stage::Excluded && counted.is_finite() {
                    *delta = p - counted;
                    any = true;
                }
            }
        }
        if any {
            let [roll, pitch, yaw, _] = b.to_physical(b.apply(&unexpected));
            self.ndi
                .hand_over(self.fault_free_integral, [roll, pitch, yaw]);
        }
    }

    /// The six commands: the outer loops' rate commands, throttles and speed brake, and the
    /// moments the NDI demands for them (less last cycle's unmet moments).
    fn demand(
        &mut self,
        condition: &FlightCondition,
        b: &Effectiveness,
        roles: &PerInput<InputRole>,
        pilot: &PilotInputs,
        previous: &PerInput<f32>,
    ) -> VirtualCommands {
        let good = &self.inputs.good;
        let state = AircraftState {
            attitude_rad: good.attitude,
            calibrated_airspeed_mps: good.air.cas,
            true_airspeed_mps: good.air.tas,
            altitude_m: good.air.altitude,
            vertical_speed_mps: good.air.vertical_speed,
            beta_rad: good.air.beta,
        };
        let throttle_now = [
            mean_over(previous, &[Input::Throttle1, Input::Throttle2]),
            mean_over(previous, &[Input::Throttle3, Input::Throttle4]),
        ];
        let mut modes = self.inputs.modes;
        if !self.autothrottle {
            modes.thrust = ThrustMode::Manual;
        }
        let loops = self
            .loops
            .step(self.ts_s, &state, pilot, &modes, throttle_now);
        let [roll_nm, pitch_nm, yaw_nm] =
            self.moment_demand(condition, b, roles, loops.rate_command_rad_s);
        let [throttle_left, throttle_right] = loops.throttle;
        VirtualCommands {
            roll_nm,
            pitch_nm,
            yaw_nm,
            throttle_left,
            throttle_right,
            speed_brake_rad: loops.speed_brake_rad,
        }
    }

    /// The inner loop's roll, pitch and yaw moments for `rate_command`: NDI's from the model
    /// (less last cycle's unmet moments for its integrators), or INDI's from the moment of the
    /// inputs where they are: measured for an allocated one, else where the reconfiguration
    /// puts it (its known position, or its fixed command).
    fn moment_demand(
        &mut self,
        condition: &FlightCondition,
        b: &Effectiveness,
        roles: &PerInput<InputRole>,
        rate_command: [f32; 3],
    ) -> [f32; 3] {
        let good = &self.inputs.good;
        if self.inner_loop == InnerLoop::Indi {
            let where_they_are = PerInput::from_fn(|input| match roles[input] {
                InputRole::Allocated { .. } => good.positions[input],
                InputRole::Fixed {
                    position: Some(p), ..
                } => p,
                InputRole::Fixed { command, .. } => command,
            });
            let [roll, pitch, yaw, _] = b.to_physical(b.apply(&where_they_are));
            return self
                .indi
                .moments(good.rates, rate_command, [roll, pitch, yaw]);
        }
        let last_unmet = self.output.status.unmet;
        self.ndi.moments(
            condition,
            good.air.alpha,
            good.air.beta,
            good.rates,
            rate_command,
            [last_unmet.roll_nm, last_unmet.pitch_nm, last_unmet.yaw_nm],
        )
    }

    /// The stabilizer's command: the slow trim off the elevators while the stabilizer is in
    /// use (taking over where it is), neutral while it is excluded.
    fn stabilizer_trim(&mut self, condition: &FlightCondition, previous: &PerInput<f32>) -> f32 {
        let stabilizer_nominal = matches!(
            self.reconfiguration.channels()[Input::Stabilizer].stage,
            Stage::Nominal | Stage::Readmitting
        );
        if stabilizer_nominal {
            if !self.trim.engaged() {
                self.trim
                    .reset(self.inputs.good.positions[Input::Stabilizer]);
            }
            let d = Derivatives::at_mach(condition.mach);
            let elevator = mean_over(previous, &[Input::ElevatorLeft, Input::ElevatorRight]);
            self.trim.step(self.ts_s, elevator, d.cm_de / d.cm_ih)
        } else {
            self.trim.reset(reconfiguration::neutral(Input::Stabilizer));
            self.trim.command()
        }
    }

    /// Sends the commands (finite and within the limits whatever happened before), commits
    /// them to the fault monitoring's actuator models, and writes the status.
    fn commit(&mut self, now: Instant, control: Control) -> &FccOutputs {
        let Control {
            mut commands,
            demand,
            unmet,
            passes,
            saturated,
            degraded,
        } = control;
        let limits = self.distribution.travel_limits();
        for (u, &(min, max)) in commands.iter_mut().zip(limits.iter()) {
            *u = if u.is_finite() {
                u.clamp(min, max)
            } else {
                0.0_f32.clamp(min, max)
            };
        }
        self.fdd.commit(&commands);
        self.output.commands = commands;
        // Every field by name (the channels were written by `monitor`): a new one cannot be
        // missed.
        let FccStatus {
            now: status_now,
            cycle,
            channels: _,
            reconfiguration,
            stage,
            demand: status_demand,
            unmet: status_unmet,
            passes: status_passes,
            saturated: status_saturated,
            quality,
            sensors,
            sensor_decision,
            sensor_unexplained,
            sensor_relations,
            degraded: status_degraded,
        } = &mut self.output.status;
        *status_now = now;
        *cycle = cycle.saturating_add(1);
        *reconfiguration = *self.reconfiguration.channels();
        *stage = self.reconfiguration.overall();
        *status_demand = demand;
        *status_unmet = unmet;
        *status_passes = passes;
        *status_saturated = saturated;
        *quality = self.inputs.quality;
        *sensors = *self.sensors.statuses();
        *sensor_decision = self.sensors.decision();
        *sensor_unexplained = self.sensors.unexplained();
        *sensor_relations = self.sensors.relations();
        *status_degraded = degraded;
        &self.output
    }
}

#[cfg(test)]
#[allow(clippy::indexing_slicing, clippy::arithmetic_side_effects)] // tests may index
mod tests;
