//! The fixed-step flight control computer: one [`FlightControlComputer::step`] per cycle runs
//! the whole chain of the source document's Fig. 1 and section 3.1.2:
//!
//! 1. input validation: every measurement group (rates, attitude, air data, actuator
//!    positions) is checked for NaN and range; a bad group holds its last good value, and
//!    after [`FccConfig::max_stale_cycles`] the computer degrades (holds its commands) and
//!    says so in [`FccStatus`];
//! 2. fault monitoring ([`crate::fdd::FddSystem::observe`]) on the measured positions, with
//!    the rudder's stops where the ratio changer has them at the measured airspeed;
//! 3. reconfiguration ([`crate::control::reconfiguration`]) from the channels' verdicts;
//! 4. the outer loops and the NDI rate controller: the six commands;
//! 5. the control distribution over the 24 inputs, inside their travel (the rudder's
//!    narrowed with airspeed: [`crate::inputs::rudder_travel_limit`]);
//! 6. the commands committed to the fault monitoring's actuator models.
//!
//! The rate is configurable from 50 to 400 Hz; the work per step is bounded and allocation
//! free, and no input can make it panic.

use crate::control::autopilot::{
    AircraftState, FlightLoops, ModeSelection, PilotInputs, StabilizerTrim,
};
use crate::control::distribution::{
    ControlDistribution, DistributionConfig, DistributionConfigError,
};
use crate::control::effectiveness::{Derivatives, Effectiveness, FlightCondition};
use crate::control::ndi::{NdiConfig, NdiConfigError, RateController};
use crate::control::reconfiguration::{
    ChannelHealth, ChannelReconfiguration, FaultEstimate, Reconfiguration, ReconfigurationConfig,
    ReconfigurationConfigError, Stage,
};
use crate::control::VirtualCommands;
use crate::fdd::{self, FddConfig, FddSystem};
use crate::inputs::{mean_over, Input, PerInput, ACTUATORS};
use crate::io::Measurements;
use crate::time::Instant;

/// Lowest FCC rate (Hz).
pub const MIN_RATE_HZ: u32 = 50;
/// Highest FCC rate (Hz).
pub const MAX_RATE_HZ: u32 = 400;
/// The FCC keeps the rudder inside the ratio changer's travel at a calibrated airspeed this
/// much above the measured one (m/s), so that an air-data error up to it never drives a
/// healthy rudder into its stop, where the actuator would not follow the command and the
/// residual would grow. It costs 4 % of the travel at cruise (8.8° of 9.2°).
pub const TRAVEL_CAS_MARGIN_M_S: f32 = 3.0;

/// Everything the FCC reads in one cycle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FccInputs {
    /// The sensors and actuator position feedback.
    pub measurements: Measurements,
    /// Sidestick, pedals, throttle levers, speed brake lever.
    pub pilot: PilotInputs,
    /// Modes selected on the flight control panel.
    pub modes: ModeSelection,
}

/// Why an FCC configuration was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FccConfigError {
    /// The rate is outside [`MIN_RATE_HZ`]..=[`MAX_RATE_HZ`].
    Rate(u32),
    /// The FDD configuration's sample time is not 1 / rate.
    FddSampleTime,
    /// The FDD configuration was refused.
    Fdd(fdd::ConfigError),
    /// The NDI design was refused.
    Ndi(NdiConfigError),
    /// The distribution tuning was refused.
    Distribution(DistributionConfigError),
    /// The re-admission timing was refused.
    Reconfiguration(ReconfigurationConfigError),
}

/// The whole FCC configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct FccConfig {
    /// Cycle rate (Hz), 50..=400.
    pub rate_hz: u32,
    /// Cycles a measurement group may be bad before the computer degrades.
    pub max_stale_cycles: u32,
    /// The fault monitoring bank (its `ts_s` must be 1 / `rate_hz`).
    pub fdd: FddConfig,
    /// The inner loop.
    pub ndi: NdiConfig,
    /// The distribution's weights and passes (its sample time is set from `rate_hz`).
    pub distribution: DistributionConfig,
    /// Re-admission timing.
    pub reconfiguration: ReconfigurationConfig,
}

impl FccConfig {
    /// The standard configuration at `rate_hz` (the FDD's standard bank, default tuning,
    /// 0.2 s of tolerated stale data).
    pub fn standard(rate_hz: u32) -> FccConfig {
        let ts_s = 1.0 / rate_hz.max(1) as f32;
        FccConfig {
            rate_hz,
            max_stale_cycles: (rate_hz / 5).max(1),
            fdd: FddConfig::standard(ts_s),
            ndi: NdiConfig::default(),
            distribution: DistributionConfig::default_for(ts_s),
            reconfiguration: ReconfigurationConfig::default(),
        }
    }
}

impl Default for FccConfig {
    /// 100 Hz.
    fn default() -> FccConfig {
        FccConfig::standard(100)
    }
}

/// How fresh one measurement group is.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Freshness {
    /// Consecutive cycles the group was missing or out of range (0 = fresh).
    pub stale_cycles: u32,
    /// True once a good value was ever received.
    pub ever_valid: bool,
}

impl Freshness {
    fn update(&mut self, good: bool) {
        if good {
            self.stale_cycles = 0;
            self.ever_valid = true;
        } else {
            self.stale_cycles = self.stale_cycles.saturating_add(1);
        }
    }
}

/// Data quality of the cycle's inputs, for the status display.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct InputQuality {
    /// Body rates.
    pub rates: Freshness,
    /// Attitude.
    pub attitude: Freshness,
    /// Airspeeds, Mach, altitude, vertical speed, α, β.
    pub air_data: Freshness,
    /// Actuator positions missing this cycle (the FDD judges each channel's loss itself).
    pub positions_missing: u8,
    /// Pilot inputs or modes were not finite and were read as neutral / kept.
    pub pilot_rejected: bool,
}

/// What the FCC is doing, for the cockpit's fault monitoring display.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FccStatus {
    /// The cycle's time.
    pub now: Instant,
    /// Cycles run.
    pub cycle: u64,
    /// Per channel: the FDD's signals (state, residual, θ, J_th, i, identified fault, times),
    /// indexed like [`Input::ALL`].
    pub channels: PerInput<Option<fdd::ChannelStatus>>,
    /// Per channel: the reconfiguration stage and its times.
    pub reconfiguration: PerInput<ChannelReconfiguration>,
    /// The most severe stage over all channels.
    pub stage: Stage,
    /// The six commands demanded this cycle.
    pub demand: VirtualCommands,
    /// The part of them the inputs cannot produce.
    pub unmet: VirtualCommands,
    /// Distribution passes used.
    pub passes: u8,
    /// Inputs at a position or rate limit.
    pub saturated: PerInput<bool>,
    /// Input data quality.
    pub quality: InputQuality,
    /// True when commands are held: data stale past the limit, no valid data yet, or a
    /// failed solve.
    pub degraded: bool,
}

/// One cycle's result.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FccOutputs {
    /// The 24 commands, indexed like [`Input::ALL`].
    pub commands: PerInput<f32>,
    /// The status.
    pub status: FccStatus,
}

#[derive(Clone, Copy, Debug, PartialEq)]
struct GoodValues {
    rates: [f32; 3],
    attitude: [f32; 3],
    air: AirData,
    positions: PerInput<f32>,
}

#[derive(Clone, Copy, Debug, PartialEq)]
struct AirData {
    tas: f32,
    cas: f32,
    mach: f32,
    altitude: f32,
    vertical_speed: f32,
    alpha: f32,
    beta: f32,
}

/// The flight control computer.
#[derive(Clone, Debug)]
pub struct FlightControlComputer {
    ts_s: f32,
    max_stale_cycles: u32,
    fdd: FddSystem,
    ndi: RateController,
    distribution: ControlDistribution,
    reconfiguration: Reconfiguration,
    loops: FlightLoops,
    trim: StabilizerTrim,
    good: GoodValues,
    quality: InputQuality,
    modes: ModeSelection,
    output: FccOutputs,
    /// True once a cycle has run the loops: the first takes over from the positions measured.
    engaged: bool,
}

fn all_finite(values: &[f32]) -> bool {
    values.iter().all(|v| v.is_finite())
}

fn health_of(status: &fdd::ChannelStatus) -> ChannelHealth {
    ChannelHealth {
        state: status.state,
        fault: status.identified.map(|f| FaultEstimate {
            fault_type: f.fault_type,
            value: f.value,
        }),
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
        let ndi = RateController::new(config.ndi, ts_s).map_err(FccConfigError::Ndi)?;
        let neutral = PerInput::from_fn(crate::control::reconfiguration::neutral);
        let distribution = ControlDistribution::new(
            DistributionConfig {
                sample_time_s: ts_s,
                ..config.distribution
            },
            &neutral,
        )
        .map_err(FccConfigError::Distribution)?;
        let reconfiguration = Reconfiguration::new(config.reconfiguration)
            .map_err(FccConfigError::Reconfiguration)?;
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
            degraded: true,
        };
        Ok(FlightControlComputer {
            ts_s,
            max_stale_cycles: config.max_stale_cycles,
            fdd,
            ndi,
            distribution,
            reconfiguration,
            loops: FlightLoops::default(),
            trim: StabilizerTrim::default(),
            good: GoodValues {
                rates: [0.0; 3],
                attitude: [0.0; 3],
                air: AirData {
                    tas: f32::NAN,
                    cas: f32::NAN,
                    mach: f32::NAN,
                    altitude: f32::NAN,
                    vertical_speed: 0.0,
                    alpha: 0.0,
                    beta: 0.0,
                },
                positions: neutral,
            },
            quality: InputQuality::default(),
            modes: ModeSelection::default(),
            output: FccOutputs {
                commands: neutral,
                status,
            },
            engaged: false,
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

    /// Runs one cycle at `now`.
    pub fn step(&mut self, now: Instant, inputs: &FccInputs) -> &FccOutputs {
        let m = &inputs.measurements;
        self.validate(m);
        let mut pilot_rejected = false;
        if modes_finite(&inputs.modes) {
            self.modes = inputs.modes;
        } else {
            pilot_rejected = true;
        }
        let pilot_values = [
            inputs.pilot.stick_roll,
            inputs.pilot.stick_pitch,
            inputs.pilot.pedals,
            inputs.pilot.throttle_levers[0],
            inputs.pilot.throttle_levers[1],
            inputs.pilot.speed_brake_lever,
        ];
        pilot_rejected |= !all_finite(&pilot_values);
        self.quality.pilot_rejected = pilot_rejected;

        // The rudder ratio changer narrows the rudder's travel with airspeed: the identifiers
        // learn where its stops are now, and the distribution keeps the commands inside them
        // with a margin for the air data's error.
        let cas = self.good.air.cas;
        let stops = PerInput::from_fn(|input| input.travel_limits(cas));
        self.fdd.set_travel_limits(&stops);
        let travel = PerInput::from_fn(|input| input.travel_limits(cas + TRAVEL_CAS_MARGIN_M_S));
        self.distribution.set_travel_limits(&travel);

        // Fault monitoring, phase 1, on the raw positions: a missing one is the FDD's to judge.
        let statuses = self.fdd.observe(now, &m.actuator_positions);
        let mut health = PerInput::splat(ChannelHealth::default());
        // The outputs are written where they live: built whole and moved, they cost three
        // copies of several kilobytes a step.
        let channels = &mut self.output.status.channels;
        *channels = PerInput::splat(None);
        for status in statuses {
            health[status.input] = health_of(status);
            channels[status.input] = Some(*status);
        }
        self.reconfiguration.update(now, &health);

        let limit = self.max_stale_cycles;
        let q = self.quality;
        let stale = |f: Freshness| !f.ever_valid || f.stale_cycles > limit;
        let condition = FlightCondition::from_air_data(
            self.good.air.mach,
            self.good.air.altitude,
            self.good.air.tas,
        );
        let mut degraded = stale(q.rates) || stale(q.attitude) || stale(q.air_data);
        let mut demand = self.output.status.demand;
        let mut unmet = self.output.status.unmet;
        let mut passes = 0;
        let mut saturated = PerInput::splat(false);
        let mut commands = self.output.commands;
        match condition {
            Ok(condition) if !degraded => {
                let state = AircraftState {
                    attitude_rad: self.good.attitude,
                    calibrated_airspeed_m_s: self.good.air.cas,
                    true_airspeed_m_s: self.good.air.tas,
                    altitude_m: self.good.air.altitude,
                    vertical_speed_m_s: self.good.air.vertical_speed,
                    beta_rad: self.good.air.beta,
                };
                if !self.engaged {
                    // Bumpless engagement on a flying aircraft: the rate limits and the
                    // autothrottle start from the measured positions (N1 for the engines).
                    self.distribution.start_from(&self.good.positions);
                    self.engaged = true;
                }
                let previous = *self.distribution.previous();
                let throttle_now = [
                    mean_over(&previous, &[Input::Throttle1, Input::Throttle2]),
                    mean_over(&previous, &[Input::Throttle3, Input::Throttle4]),
                ];
                let loops =
                    self.loops
                        .step(self.ts_s, &state, &inputs.pilot, &self.modes, throttle_now);
                let last_unmet = self.output.status.unmet;
                let moments = self.ndi.moments(
                    &condition,
                    self.good.air.alpha,
                    self.good.air.beta,
                    self.good.rates,
                    loops.rate_command_rad_s,
                    [last_unmet.roll_nm, last_unmet.pitch_nm, last_unmet.yaw_nm],
                );
                let [roll_nm, pitch_nm, yaw_nm] = moments;
                let [throttle_left, throttle_right] = loops.throttle;
                demand = VirtualCommands {
                    roll_nm,
                    pitch_nm,
                    yaw_nm,
                    throttle_left,
                    throttle_right,
                    speed_brake_rad: loops.speed_brake_rad,
                };
                let stabilizer_nominal = matches!(
                    self.reconfiguration.channels()[Input::Stabilizer].stage,
                    Stage::Nominal | Stage::Readmitting
                );
                let trim = if stabilizer_nominal {
                    if !self.trim.engaged() {
                        // The trim takes over the stabilizer where it is.
                        self.trim.reset(self.good.positions[Input::Stabilizer]);
                    }
                    let d = Derivatives::at_mach(condition.mach);
                    let elevator =
                        mean_over(&previous, &[Input::ElevatorLeft, Input::ElevatorRight]);
                    self.trim.step(self.ts_s, elevator, d.cm_de / d.cm_ih)
                } else {
                    self.trim
                        .reset(crate::control::reconfiguration::neutral(Input::Stabilizer));
                    self.trim.command()
                };
                let b = Effectiveness::at(&condition);
                let roles = self.reconfiguration.roles(now, &self.good.positions, trim);
                let allocation = self.distribution.allocate(&demand, &b, &roles);
                commands = allocation.commands;
                unmet = allocation.unmet;
                passes = allocation.passes;
                saturated = allocation.saturated;
                degraded |= !allocation.solved;
            }
            _ => degraded = true,
        }
        // Whatever happened above, the commands sent are finite and within the limits.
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
        // Every field by name (the channels were written above): a new one cannot be missed.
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
        *quality = self.quality;
        *status_degraded = degraded;
        &self.output
    }

    fn validate(&mut self, m: &Measurements) {
        let rates_ok =
            all_finite(&m.body_rates_rad_s) && m.body_rates_rad_s.iter().all(|r| r.abs() < 3.0);
        if rates_ok {
            self.good.rates = m.body_rates_rad_s;
        }
        self.quality.rates.update(rates_ok);

        let [phi, theta, psi] = m.attitude_rad;
        let attitude_ok = all_finite(&m.attitude_rad)
            && phi.abs() <= core::f32::consts::PI
            && theta.abs() <= core::f32::consts::FRAC_PI_2
            && psi.abs() <= 2.0 * core::f32::consts::PI;
        if attitude_ok {
            self.good.attitude = m.attitude_rad;
        }
        self.quality.attitude.update(attitude_ok);

        let air = AirData {
            tas: m.true_airspeed_m_s,
            cas: m.calibrated_airspeed_m_s,
            mach: m.mach,
            altitude: m.altitude_m,
            vertical_speed: m.vertical_speed_m_s,
            alpha: m.alpha_rad,
            beta: m.beta_rad,
        };
        let air_ok = all_finite(&[
            air.tas,
            air.cas,
            air.mach,
            air.altitude,
            air.vertical_speed,
            air.alpha,
            air.beta,
        ]) && air.alpha.abs() < 0.6
            && air.beta.abs() < 0.6
            && air.vertical_speed.abs() < 200.0
            && (0.0..400.0).contains(&air.cas)
            && FlightCondition::from_air_data(air.mach, air.altitude, air.tas).is_ok();
        if air_ok {
            self.good.air = air;
        }
        self.quality.air_data.update(air_ok);

        let mut missing = 0_u8;
        let lanes = self
            .good
            .positions
            .iter_mut()
            .zip(m.actuator_positions.iter().zip(ACTUATORS.iter()));
        for (good, (measured, spec)) in lanes {
            // A little beyond the limits is sensor noise; far beyond is a bad reading.
            let span = spec.max - spec.min;
            if measured.is_finite() && *measured >= spec.min - span && *measured <= spec.max + span
            {
                *good = *measured;
            } else {
                missing = missing.saturating_add(1);
            }
        }
        self.quality.positions_missing = missing;
    }
}

fn modes_finite(modes: &ModeSelection) -> bool {
    use crate::control::autopilot::{LateralMode, LongitudinalMode, ThrustMode};
    let lateral = match modes.lateral {
        LateralMode::RateCommandBankHold => true,
        LateralMode::HeadingHold { heading_rad } => heading_rad.is_finite(),
    };
    let longitudinal = match modes.longitudinal {
        LongitudinalMode::RateCommandAttitudeHold => true,
        LongitudinalMode::AltitudeHold { altitude_m } => altitude_m.is_finite(),
    };
    let thrust = match modes.thrust {
        ThrustMode::Manual => true,
        ThrustMode::AirspeedHold { airspeed_m_s } => airspeed_m_s.is_finite(),
    };
    lateral && longitudinal && thrust
}

/// Recorded input sequences and the digest of the outputs they produce, so that the same
/// recording replayed on a target and on the host can be compared bit for bit.
///
/// A recording is a sequence of fixed-size little-endian records of [`RECORD_WORDS`] `u32`
/// words (f32 bits, mode tags as integers), one per FCC cycle, layout in [`Record::decode`].
pub mod replay {
    use super::{FccInputs, FccOutputs};
    use crate::control::autopilot::{
        LateralMode, LongitudinalMode, ModeSelection, PilotInputs, ThrustMode,
    };
    use crate::inputs::{PerInput, INPUT_COUNT};
    use crate::io::Measurements;

    /// Words in one record: 3 rates, 3 specific forces, 3 attitudes, 7 air data values, 24
    /// positions, 6 pilot inputs, 3 mode tags and 3 mode targets.
    pub const RECORD_WORDS: usize = 3 + 3 + 3 + 7 + INPUT_COUNT + 6 + 6;
    /// Bytes in one record.
    pub const RECORD_BYTES: usize = RECORD_WORDS * 4;

    /// One cycle's recorded inputs.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Record {
        /// The FCC inputs.
        pub inputs: FccInputs,
    }

    fn words<const N: usize>(it: &mut impl Iterator<Item = u32>) -> [f32; N] {
        core::array::from_fn(|_| f32::from_bits(it.next().unwrap_or(0)))
    }

    impl Record {
        /// Encodes the record into `out` (which must hold [`RECORD_BYTES`]); returns false if
        /// it is too short.
        pub fn encode(&self, out: &mut [u8]) -> bool {
            let m = &self.inputs.measurements;
            let p = &self.inputs.pilot;
            let (lat_tag, lat) = match self.inputs.modes.lateral {
                LateralMode::RateCommandBankHold => (0, 0.0),
                LateralMode::HeadingHold { heading_rad } => (1, heading_rad),
            };
            let (lon_tag, lon) = match self.inputs.modes.longitudinal {
                LongitudinalMode::RateCommandAttitudeHold => (0, 0.0),
                LongitudinalMode::AltitudeHold { altitude_m } => (1, altitude_m),
            };
            let (thr_tag, thr) = match self.inputs.modes.thrust {
                ThrustMode::Manual => (0, 0.0),
                ThrustMode::AirspeedHold { airspeed_m_s } => (1, airspeed_m_s),
            };
            let air = [
                m.true_airspeed_m_s,
                m.calibrated_airspeed_m_s,
                m.mach,
                m.altitude_m,
                m.vertical_speed_m_s,
                m.alpha_rad,
                m.beta_rad,
            ];
            let pilot = [
                p.stick_roll,
                p.stick_pitch,
                p.pedals,
                p.throttle_levers[0],
                p.throttle_levers[1],
                p.speed_brake_lever,
            ];
            let floats = m
                .body_rates_rad_s
                .iter()
                .chain(&m.specific_force_m_s2)
                .chain(&m.attitude_rad)
                .chain(&air)
                .chain(&m.actuator_positions)
                .chain(&pilot)
                .map(|v| v.to_bits())
                .chain([lat_tag, lon_tag, thr_tag])
                .chain([lat.to_bits(), lon.to_bits(), thr.to_bits()]);
            if out.len() < RECORD_BYTES {
                return false;
            }
            for (chunk, word) in out.chunks_exact_mut(4).zip(floats) {
                chunk.copy_from_slice(&word.to_le_bytes());
            }
            true
        }

        /// Decodes one record from the first [`RECORD_BYTES`] of `bytes`, or `None` if there
        /// are fewer.
        pub fn decode(bytes: &[u8]) -> Option<Record> {
            let bytes = bytes.get(..RECORD_BYTES)?;
            let mut it = bytes.chunks_exact(4).map(|c| {
                let mut w = [0_u8; 4];
                w.copy_from_slice(c);
                u32::from_le_bytes(w)
            });
            let rates = words::<3>(&mut it);
            let force = words::<3>(&mut it);
            let attitude = words::<3>(&mut it);
            let [tas, cas, mach, altitude, vs, alpha, beta] = words::<7>(&mut it);
            let positions = words::<INPUT_COUNT>(&mut it);
            let [roll, pitch, pedals, left, right, brake] = words::<6>(&mut it);
            let tags: [u32; 3] = core::array::from_fn(|_| it.next().unwrap_or(0));
            let [lat, lon, thr] = words::<3>(&mut it);
            let [lat_tag, lon_tag, thr_tag] = tags;
            let modes = ModeSelection {
                lateral: match lat_tag {
                    1 => LateralMode::HeadingHold { heading_rad: lat },
                    _ => LateralMode::RateCommandBankHold,
                },
                longitudinal: match lon_tag {
                    1 => LongitudinalMode::AltitudeHold { altitude_m: lon },
                    _ => LongitudinalMode::RateCommandAttitudeHold,
                },
                thrust: match thr_tag {
                    1 => ThrustMode::AirspeedHold { airspeed_m_s: thr },
                    _ => ThrustMode::Manual,
                },
            };
            Some(Record {
                inputs: FccInputs {
                    measurements: Measurements {
                        body_rates_rad_s: rates,
                        specific_force_m_s2: force,
                        attitude_rad: attitude,
                        true_airspeed_m_s: tas,
                        calibrated_airspeed_m_s: cas,
                        mach,
                        altitude_m: altitude,
                        vertical_speed_m_s: vs,
                        alpha_rad: alpha,
                        beta_rad: beta,
                        actuator_positions: PerInput::new(positions),
                    },
                    pilot: PilotInputs {
                        stick_roll: roll,
                        stick_pitch: pitch,
                        pedals,
                        throttle_levers: [left, right],
                        speed_brake_lever: brake,
                    },
                    modes,
                },
            })
        }
    }

    /// A 64-bit FNV-1a digest over the raw bits of outputs: identical digests mean identical
    /// bits.
    #[derive(Clone, Copy, Debug, PartialEq, Eq)]
    pub struct OutputDigest {
        state: u64,
    }

    impl Default for OutputDigest {
        fn default() -> Self {
            OutputDigest {
                state: 0xcbf2_9ce4_8422_2325,
            }
        }
    }

    impl OutputDigest {
        fn word(&mut self, word: u32) {
            for byte in word.to_le_bytes() {
                self.state = (self.state ^ u64::from(byte)).wrapping_mul(0x0100_0000_01b3);
            }
        }

        /// Adds one cycle: the 24 commands, the demand, the unmet demand, each channel's
        /// θ and state, and the reconfiguration stage.
        pub fn add(&mut self, out: &FccOutputs) {
            let s = &out.status;
            for v in out
                .commands
                .iter()
                .chain(&s.demand.to_array())
                .chain(&s.unmet.to_array())
            {
                self.word(v.to_bits());
            }
            for channel in s.channels.iter().flatten() {
                self.word(channel.theta.to_bits());
                self.word(channel.state as u32);
            }
            self.word(s.stage as u32);
            self.word(u32::from(s.degraded));
        }

        /// The digest so far.
        pub fn value(&self) -> u64 {
            self.state
        }
    }
}

#[cfg(test)]
#[allow(clippy::indexing_slicing, clippy::arithmetic_side_effects)] // tests may index
mod tests {
    use super::*;

    fn cruise_inputs() -> FccInputs {
        let mut positions = PerInput::splat(0.0);
        for input in [
            Input::Throttle1,
            Input::Throttle2,
            Input::Throttle3,
            Input::Throttle4,
        ] {
            positions[input] = 0.6;
        }
        FccInputs {
            measurements: Measurements {
                body_rates_rad_s: [0.0; 3],
                specific_force_m_s2: [0.0, 0.0, -9.81],
                attitude_rad: [0.0, 0.04, 1.0],
                true_airspeed_m_s: 205.0,
                calibrated_airspeed_m_s: 150.0,
                mach: 0.65,
                altitude_m: 6_096.0,
                vertical_speed_m_s: 0.0,
                alpha_rad: 0.04,
                beta_rad: 0.0,
                actuator_positions: positions,
            },
            pilot: PilotInputs {
                throttle_levers: [0.6, 0.6],
                ..PilotInputs::default()
            },
            modes: ModeSelection::default(),
        }
    }

    #[test]
    fn the_rate_is_validated_from_50_to_400_hz() {
        for rate in [50, 100, 400] {
            assert!(
                FlightControlComputer::new(&FccConfig::standard(rate)).is_ok(),
                "{rate}"
            );
        }
        for rate in [0, 49, 401] {
            let result = FlightControlComputer::new(&FccConfig::standard(rate)).map(|_| ());
            assert!(result.is_err(), "{rate}");
        }
        let mut config = FccConfig::standard(100);
        config.rate_hz = 200;
        assert_eq!(
            FlightControlComputer::new(&config).map(|_| ()),
            Err(FccConfigError::FddSampleTime)
        );
    }

    #[test]
    fn stale_data_is_held_then_degrades_and_garbage_never_panics() {
        let Ok(mut fcc) = FlightControlComputer::new(&FccConfig::default()) else {
            return;
        };
        let good = cruise_inputs();
        let mut k = 0_u64;
        let mut step = |fcc: &mut FlightControlComputer, inputs: &FccInputs| {
            k += 1;
            *fcc.step(Instant::of_step(k, 10_000), inputs)
        };
        for _ in 0..50 {
            assert!(!step(&mut fcc, &good).status.degraded);
        }
        // Rates lost: held for max_stale_cycles (20 at 100 Hz), then degraded.
        let mut lost = good;
        lost.measurements.body_rates_rad_s = [f32::NAN; 3];
        for n in 1..=25_u32 {
            let out = step(&mut fcc, &lost);
            assert_eq!(out.status.quality.rates.stale_cycles, n);
            assert_eq!(out.status.degraded, n > 20, "{n}");
            assert!(out.commands.iter().all(|u| u.is_finite()));
        }
        assert!(!step(&mut fcc, &good).status.degraded);
        // Random bit patterns in every field, a xorshift so the test is reproducible.
        let mut seed = 0x9e37_79b9_u32;
        let mut random = || {
            seed ^= seed << 13;
            seed ^= seed >> 17;
            seed ^= seed << 5;
            f32::from_bits(seed)
        };
        for _ in 0..2_000 {
            let mut garbage = good;
            let m = &mut garbage.measurements;
            for v in m
                .body_rates_rad_s
                .iter_mut()
                .chain(m.attitude_rad.iter_mut())
            {
                *v = random();
            }
            for v in m.actuator_positions.iter_mut() {
                *v = random();
            }
            m.mach = random();
            m.true_airspeed_m_s = random();
            garbage.pilot.stick_roll = random();
            garbage.pilot.throttle_levers = [random(), random()];
            let out = step(&mut fcc, &garbage);
            for (u, spec) in out.commands.iter().zip(ACTUATORS.iter()) {
                assert!(u.is_finite() && *u >= spec.min && *u <= spec.max);
            }
        }
    }
}
