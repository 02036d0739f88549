//! The analytical redundancy relations among the flight sensors: residuals that are zero when
//! the sensors they read are healthy, and the analytical estimates that replace a sensor.
//!
//! | relation | residual | sensors |
//! |---|---|---|
//! | `K_p`, `K_q`, `K_r` | the body-axis gyro bias b̂ of an attitude observer: ê̇ = E(φ̂,θ̂)(ω_m − b̂) + k₁ν, b̂̇ = −k₂E⁻¹ν, ν = attitude − ê (rad/s) | the gyro of its axis, attitude |
//! | `P` | θ − θ_path, where θ_path solves sinγ = cosα cosβ sinθ − (sinφ sinβ + cosφ sinα cosβ) cosθ with sinγ = V_z/TAS, less its learned offset (rad); threshold adapted to the turbulence | θ, φ, α, β, V_z, TAS |
//! | `H` | the vertical-speed bias b̂ of an altitude observer ĥ̇ = V_z − b̂ + k₁ν, b̂̇ = −k₂ν (m/s) | altitude, V_z |
//! | `C` | CAS − CAS(Mach, p_ISA(h)), the pitot relation (m/s) | CAS, Mach, altitude |
//! | `T` | TAS / (Mach · a_ISA(h)) − 1 less the day's learned temperature ratio | TAS, Mach, altitude |
//!
//! **Robustness.** The relations are the aircraft's kinematics and the air-data equations, not
//! its aerodynamic model, so the model's uncertainty does not enter them: what remains is
//! sensor noise (filtered by the observers' 1 rad/s and a 1 s low pass), sample-time mismatch
//! between the gyros and the attitude (a threshold that grows with the filtered angular
//! acceleration), the pressure to geometric altitude ratio of a non-standard day (a threshold
//! that grows with |V_z|), the turbulence, which makes the air-mass flight path (vanes and air
//! data) depart from the inertial attitude (a threshold that grows with the spread of `P`'s
//! departures from its 2 s mean, clipped and learned over 30 s while it does not indicate, over
//! 2 s while the monitor settles), and
//! the constants of a day or an airframe (the temperature, vane offsets), which `P` and `T`
//! learn with a 60 s time constant while they do not indicate. A fault present before the monitor
//! settles is learned as such a constant for those two; `C`, `H` and `K` have none to learn.
//!
//! A lateral balance (f_y against g sinφ cosθ, r u and p w) is not a relation here: its
//! air-relative terms (the vane's V β̇) see every lateral gust as a fault, and without them
//! every sideslipping manoeuvre is one. It only propagates the kinematic sideslip that
//! replaces a lost β vane.

use super::config::RelationConfig;
use super::isolation::Isolation;
use super::{FlightSensor as S, SENSOR_COUNT};
use crate::control::effectiveness::isa;

/// Gravity (m/s²).
const G_MPS2: f32 = 9.806_65;
/// ISA sea-level pressure (Pa) and speed of sound (m/s).
const P0_PA: f32 = 101_325.0;
const A0_MPS: f32 = 340.294;
/// Air's gas constant (J/(kg·K)) and ratio of specific heats.
const R_AIR: f32 = 287.053;
const GAMMA_AIR: f32 = 1.4;

/// The relations, in decision-vector bit order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Relation {
    /// Roll axis of the attitude–gyro observer.
    KinematicRoll,
    /// Pitch axis.
    KinematicPitch,
    /// Yaw axis.
    KinematicYaw,
    /// Pitch against the air-mass flight path.
    FlightPath,
    /// Altitude against vertical speed.
    Height,
    /// The pitot relation.
    Pitot,
    /// True airspeed against Mach.
    SpeedOfSound,
}

/// Number of relations.
pub const RELATION_COUNT: usize = 7;

impl Relation {
    /// Every relation, in bit order.
    pub const ALL: [Relation; RELATION_COUNT] = [
        Relation::KinematicRoll,
        Relation::KinematicPitch,
        Relation::KinematicYaw,
        Relation::FlightPath,
        Relation::Height,
        Relation::Pitot,
        Relation::SpeedOfSound,
    ];

    /// The relation's bit in a decision vector.
    pub const fn bit(self) -> u8 {
        1 << (self as u8)
    }

    /// The relation's name in logs (`K_p` ... `T`).
    pub const fn name(self) -> &'static str {
        match self {
            Relation::KinematicRoll => "K_p",
            Relation::KinematicPitch => "K_q",
            Relation::KinematicYaw => "K_r",
            Relation::FlightPath => "P",
            Relation::Height => "H",
            Relation::Pitot => "C",
            Relation::SpeedOfSound => "T",
        }
    }

    /// The sensors the relation reads: it is evaluated only while every one is usable.
    pub const fn sensors(self) -> &'static [S] {
        match self {
            Relation::KinematicRoll => &[S::RollRate, S::Roll, S::Pitch, S::Heading],
            Relation::KinematicPitch => &[S::PitchRate, S::Roll, S::Pitch, S::Heading],
            Relation::KinematicYaw => &[S::YawRate, S::Roll, S::Pitch, S::Heading],
            Relation::FlightPath => &[
                S::Pitch,
                S::Roll,
                S::Alpha,
                S::Beta,
                S::VerticalSpeed,
                S::TrueAirspeed,
            ],
            Relation::Height => &[S::Altitude, S::VerticalSpeed],
            Relation::Pitot => &[S::CalibratedAirspeed, S::Mach, S::Altitude],
            Relation::SpeedOfSound => &[S::TrueAirspeed, S::Mach, S::Altitude],
        }
    }
}

/// An angle wrapped to [−π, π].
pub(crate) fn wrap_pi(angle: f32) -> f32 {
    let wrapped = libm::remainderf(angle, 2.0 * core::f32::consts::PI);
    if wrapped.is_finite() {
        wrapped
    } else {
        0.0
    }
}

/// Calibrated airspeed (m/s) of `mach` at static pressure `p_pa` (the subsonic pitot relation).
pub fn cas_of_mach(mach: f32, p_pa: f32) -> f32 {
    // x^3.5 as x³·√x: one `pow` fewer.
    let x = 1.0 + 0.2 * mach * mach;
    let qc = p_pa * (x * x * x * libm::sqrtf(x) - 1.0);
    A0_MPS * libm::sqrtf((5.0 * (libm::powf(qc / P0_PA + 1.0, 2.0 / 7.0) - 1.0)).max(0.0))
}

/// Mach of calibrated airspeed `cas_mps` at static pressure `p_pa` ([`cas_of_mach`] reversed).
pub fn mach_of_cas(cas_mps: f32, p_pa: f32) -> f32 {
    let c = cas_mps / A0_MPS;
    let x = 1.0 + 0.2 * c * c;
    let qc = P0_PA * (x * x * x * libm::sqrtf(x) - 1.0);
    libm::sqrtf((5.0 * (libm::powf(qc / p_pa + 1.0, 2.0 / 7.0) - 1.0)).max(0.0))
}

/// The ISA speed of sound (m/s) at pressure altitude `h_m`.
fn speed_of_sound_mps(h_m: f32) -> f32 {
    let (_, t) = isa(h_m);
    libm::sqrtf(GAMMA_AIR * R_AIR * t)
}

/// E(φ, θ): body rates to Euler-angle rates.
fn euler_rates(phi: f32, theta: f32, w: [f32; 3]) -> [f32; 3] {
    let (s, c) = (libm::sinf(phi), libm::cosf(phi));
    let ct = clamp_cos(libm::cosf(theta));
    let tt = libm::sinf(theta) / ct;
    let [p, q, r] = w;
    [
        p + (q * s + r * c) * tt,
        q * c - r * s,
        (q * s + r * c) / ct,
    ]
}

/// E⁻¹(φ, θ): Euler-angle rates to body rates.
fn body_rates(phi: f32, theta: f32, e: [f32; 3]) -> [f32; 3] {
    let (s, c) = (libm::sinf(phi), libm::cosf(phi));
    let (st, ct) = (libm::sinf(theta), libm::cosf(theta));
    let [dphi, dtheta, dpsi] = e;
    [
        dphi - dpsi * st,
        dtheta * c + dpsi * ct * s,
        -dtheta * s + dpsi * ct * c,
    ]
}

/// cos θ kept away from zero: the Euler kinematics hold nowhere near θ = ±90°.
fn clamp_cos(c: f32) -> f32 {
    if c.abs() < 0.1 {
        0.1_f32.copysign(c)
    } else {
        c
    }
}

/// The pitch angle θ at which the air-mass flight path angle is asin(`sin_gamma`), at roll φ,
/// angle of attack α and sideslip β.
pub fn pitch_of_flight_path(sin_gamma: f32, phi: f32, alpha: f32, beta: f32) -> f32 {
    let a = libm::cosf(alpha) * libm::cosf(beta);
    let b =
        libm::sinf(phi) * libm::sinf(beta) + libm::cosf(phi) * libm::sinf(alpha) * libm::cosf(beta);
    let r = libm::sqrtf(a * a + b * b).max(1e-3);
    libm::atan2f(b, a) + libm::asinf((sin_gamma / r).clamp(-1.0, 1.0))
}

/// The angle of attack at which pitch θ gives the air-mass flight path angle asin(`sin_gamma`)
/// ([`pitch_of_flight_path`] solved for α, the root near θ − γ).
pub fn alpha_of_flight_path(sin_gamma: f32, phi: f32, theta: f32, beta: f32) -> f32 {
    // cosα·A − sinα·B = C with A = cosβ sinθ, B = cosβ cosφ cosθ, C = sinγ + sinφ sinβ cosθ.
    let (st, ct) = (libm::sinf(theta), libm::cosf(theta));
    let cb = libm::cosf(beta);
    let a = cb * st;
    let b = cb * libm::cosf(phi) * ct;
    let c = sin_gamma + libm::sinf(phi) * libm::sinf(beta) * ct;
    let r = libm::sqrtf(a * a + b * b).max(1e-3);
    libm::acosf((c / r).clamp(-1.0, 1.0)) - libm::atan2f(b, a)
}

/// A first-order low pass.
#[derive(Clone, Copy, Debug, Default)]
struct LowPass {
    value: f32,
    started: bool,
}

impl LowPass {
    fn update(&mut self, x: f32, weight: f32) -> f32 {
        if self.started {
            self.value += weight * (x - self.value);
        } else {
            self.value = x;
            self.started = true;
        }
        self.value
    }
}

/// A residual that holds up to a constant it learns: `value` is the filtered residual less
/// the learned offset.
#[derive(Clone, Copy, Debug, Default)]
struct LearnedOffset {
    filtered: LowPass,
    offset: LowPass,
}

impl LearnedOffset {
    /// Filters `x` and learns its offset at `learn` (a weight per step), except while the
    /// residual stands beyond `hold` of it.
    fn update(&mut self, x: f32, filter: f32, learn: f32, hold: f32) -> f32 {
        let f = self.filtered.update(x, filter);
        let value = f - self.offset.value;
        if !self.offset.started || value.abs() < hold {
            self.offset.update(f, learn);
        }
        f - self.offset.value
    }

    #[cfg(test)]
    fn value(&self) -> f32 {
        self.filtered.value - self.offset.value
    }
}

/// A second-order tracker of a measured quantity and its rate (an α–β filter).
#[derive(Clone, Copy, Debug, Default)]
struct RateTracker {
    x: f32,
    v: f32,
    started: bool,
}

impl RateTracker {
    fn update(&mut self, measured: f32, ts_s: f32, bandwidth_rad_s: f32, angle: bool) {
        if !self.started {
            self.x = measured;
            self.v = 0.0;
            self.started = true;
            return;
        }
        self.x += ts_s * self.v;
        let mut nu = measured - self.x;
        if angle {
            nu = wrap_pi(nu);
        }
        self.x += 1.4 * bandwidth_rad_s * ts_s * nu;
        self.v += bandwidth_rad_s * bandwidth_rad_s * ts_s * nu;
        if angle {
            self.x = wrap_pi(self.x);
        }
    }
}

/// The attitude–gyro observer of `K_p`, `K_q`, `K_r`.
#[derive(Clone, Copy, Debug, Default)]
struct AttitudeObserver {
    attitude: [f32; 3],
    bias: [f32; 3],
    started: bool,
}

/// Everything the relations keep between steps.
#[derive(Clone, Debug)]
pub struct Relations {
    config: RelationConfig,
    ts_s: f32,
    filter: f32,
    learn: f32,
    settle_cycles: u32,
    cycles: u32,
    observer: AttitudeObserver,
    euler: [RateTracker; 3],
    height: (f32, f32, bool),
    height_rate: RateTracker,
    sideslip: (f32, bool),
    /// The inertial v̇, filtered, for the kinematic sideslip.
    lateral_balance: LowPass,
    flight_path: LearnedOffset,
    flight_path_slow: LowPass,
    /// θ, φ, α, β lagged to the air data's lag for the flight-path relation.
    path_lags: [LowPass; 4],
    flight_path_turbulence: LowPass,
    pitot: LowPass,
    speed_of_sound: LearnedOffset,
    /// The angular acceleration's magnitude filtered, the rates filtered at
    /// [`RATE_FILTER_S`], and their derivative (rad/s²).
    angular_acceleration: (LowPass, [f32; 3], [f32; 3]),

    residuals: [f32; RELATION_COUNT],
    thresholds: [f32; RELATION_COUNT],
    evaluated: u8,
    /// This step's usable sensors: a relation counts only if it reads none that is not.
    usable: [bool; SENSOR_COUNT],
}

/// Bandwidth of the trackers that give a lost gyro's rate from the attitude (rad/s).
const ATTITUDE_TRACKER_RAD_S: f32 = 8.0;
/// Bandwidth of the tracker that gives a lost vertical speed from the altitude (rad/s).
const ALTITUDE_TRACKER_RAD_S: f32 = 1.5;
/// The flight-path relation's turbulent spread before it has learned one (rad).
const FLIGHT_PATH_PRIOR_SPREAD_RAD: f32 = 0.01;
/// Time constant of the rates differenced for the angular acceleration (s).
const RATE_FILTER_S: f32 = 0.2;
/// Gain with which the kinematic sideslip estimate follows the vane (1/s).
const SIDESLIP_GAIN_PER_S: f32 = 0.5;

fn get(values: &[f32; SENSOR_COUNT], sensor: S) -> f32 {
    values.get(sensor.index()).copied().unwrap_or(f32::NAN)
}

fn ok(mask: &[bool; SENSOR_COUNT], sensor: S) -> bool {
    mask.get(sensor.index()).copied().unwrap_or(false)
}

fn all_ok(mask: &[bool; SENSOR_COUNT], sensors: &[S]) -> bool {
    sensors.iter().all(|s| ok(mask, *s))
}

impl Relations {
    /// The relations at sample time `ts_s`.
    pub fn new(config: &RelationConfig, ts_s: f32) -> Relations {
        Relations {
            config: *config,
            ts_s,
            filter: (ts_s / config.filter_s).min(1.0),
            learn: (ts_s / config.baseline_s).min(1.0),
            settle_cycles: (config.settle_s / ts_s.max(1e-6)) as u32,
            cycles: 0,
            observer: AttitudeObserver::default(),
            euler: [RateTracker::default(); 3],
            height: (0.0, 0.0, false),
            height_rate: RateTracker::default(),
            sideslip: (0.0, false),
            lateral_balance: LowPass::default(),
            flight_path: LearnedOffset::default(),
            flight_path_slow: LowPass::default(),
            path_lags: [LowPass::default(); 4],
            // A prior spread of moderate turbulence at approach speeds, learned down in calm
            // air: the monitor starts cautious rather than alarmed.
            flight_path_turbulence: LowPass {
                value: FLIGHT_PATH_PRIOR_SPREAD_RAD * FLIGHT_PATH_PRIOR_SPREAD_RAD,
                started: true,
            },
            pitot: LowPass::default(),
            speed_of_sound: LearnedOffset::default(),
            angular_acceleration: (LowPass::default(), [0.0; 3], [0.0; 3]),

            residuals: [0.0; RELATION_COUNT],
            thresholds: [f32::INFINITY; RELATION_COUNT],
            evaluated: 0,
            usable: [false; SENSOR_COUNT],
        }
    }

    /// True once the filters have settled and relations may indicate.
    pub fn settled(&self) -> bool {
        self.cycles >= self.settle_cycles
    }

    /// The relations evaluated this step (bits of [`Relation::bit`]).
    pub fn evaluated(&self) -> u8 {
        self.evaluated
    }

    /// The residual of `relation` (its unit in the module table).
    pub fn residual(&self, relation: Relation) -> f32 {
        self.residuals
            .get(relation as usize)
            .copied()
            .unwrap_or(0.0)
    }

    /// The threshold of `relation` this step.
    pub fn threshold(&self, relation: Relation) -> f32 {
        self.thresholds
            .get(relation as usize)
            .copied()
            .unwrap_or(f32::INFINITY)
    }

    /// The residuals beyond their thresholds (bits), among the evaluated ones.
    pub fn exceeded(&self) -> u8 {
        let mut bits = 0;
        for relation in Relation::ALL {
            if self.evaluated & relation.bit() != 0
                && self.residual(relation).abs() > self.threshold(relation)
            {
                bits |= relation.bit();
            }
        }
        bits
    }

    /// The gyro bias estimate of each axis (rad/s).
    pub fn gyro_bias(&self) -> [f32; 3] {
        self.observer.bias
    }

    /// The altitude observer's vertical-speed bias estimate (m/s).
    pub fn vertical_speed_bias(&self) -> f32 {
        self.height.1
    }

    /// One step on the raw readings, `good` marking the ones the signal checks pass and
    /// `usable` the ones also not isolated. A relation is computed from good readings (so
    /// that an isolated sensor's fault can still be sized) but counts in the decision only
    /// when every sensor it reads is usable.
    pub fn update(
        &mut self,
        raw: &[f32; SENSOR_COUNT],
        good: &[bool; SENSOR_COUNT],
        usable: &[bool; SENSOR_COUNT],
    ) {
        self.cycles = self.cycles.saturating_add(1);
        self.evaluated = 0;
        self.usable = *usable;
        self.kinematics(raw, good, usable);
        self.vertical(raw, good, usable);
        self.air_data(raw, good);
        self.lateral_and_path(raw, good, usable);
        if !self.settled() {
            self.evaluated = 0;
        }
    }

    fn set(&mut self, relation: Relation, residual: f32, threshold: f32) {
        if let Some(r) = self.residuals.get_mut(relation as usize) {
            *r = residual;
        }
        if let Some(t) = self.thresholds.get_mut(relation as usize) {
            *t = threshold;
        }
        if residual.is_finite() && all_ok(&self.usable, relation.sensors()) {
            self.evaluated |= relation.bit();
        }
    }

    /// The attitude observer and the attitude trackers.
    fn kinematics(
        &mut self,
        raw: &[f32; SENSOR_COUNT],
        good: &[bool; SENSOR_COUNT],
        usable: &[bool; SENSOR_COUNT],
    ) {
        let ts = self.ts_s;
        let attitude_sensors = [S::Roll, S::Pitch, S::Heading];
        for (tracker, sensor) in self.euler.iter_mut().zip(attitude_sensors) {
            if ok(usable, sensor) {
                tracker.update(get(raw, sensor), ts, ATTITUDE_TRACKER_RAD_S, true);
            } else if tracker.started {
                tracker.x = wrap_pi(tracker.x + ts * tracker.v);
            }
        }
        let tracked = self.tracked_body_rates();
        let gyros = [S::RollRate, S::PitchRate, S::YawRate];
        let o = &mut self.observer;
        if !o.started {
            if all_ok(usable, &attitude_sensors) {
                o.attitude = attitude_sensors.map(|s| get(raw, s));
                o.started = true;
            }
            return;
        }
        // A gyro whose signal is good flies corrected by its bias estimate (even isolated for a
        // bias: that is its accommodation); one that is not, by the attitude trackers.
        let mut w = [0.0; 3];
        for ((w, gyro), (bias, tracked)) in w
            .iter_mut()
            .zip(gyros)
            .zip(o.bias.iter().zip(tracked.unwrap_or([0.0; 3])))
        {
            *w = if ok(good, gyro) {
                get(raw, gyro) - *bias
            } else {
                tracked
            };
        }
        let [phi, theta, psi] = o.attitude;
        let e = euler_rates(phi, theta, w);
        o.attitude = [phi + ts * e[0], theta + ts * e[1], wrap_pi(psi + ts * e[2])];
        let wn = self.config.observer_frequency_rad_s;
        let mut nu = [0.0; 3];
        for ((nu, att), sensor) in nu
            .iter_mut()
            .zip(o.attitude.iter_mut())
            .zip(attitude_sensors)
        {
            if ok(usable, sensor) {
                *nu = wrap_pi(get(raw, sensor) - *att);
                *att += 1.4 * wn * ts * *nu;
            }
        }
        let all_attitude = all_ok(usable, &attitude_sensors);
        if all_attitude {
            let [phi, theta, _] = o.attitude;
            let db = body_rates(phi, theta, nu);
            for ((bias, db), gyro) in o.bias.iter_mut().zip(db).zip(gyros) {
                if ok(good, gyro) {
                    *bias -= wn * wn * ts * db;
                }
            }
        }
        // The threshold grows with the angular acceleration, differenced from rates filtered
        // at 0.2 s so that the gyros' noise does not raise it.
        let (lp, filtered, derivative) = &mut self.angular_acceleration;
        let mut accel = 0.0_f32;
        let weight = (ts / RATE_FILTER_S).min(1.0);
        for ((filtered, derivative), gyro) in filtered.iter_mut().zip(derivative).zip(gyros) {
            let v = get(raw, gyro);
            if v.is_finite() {
                let step = weight * (v - *filtered);
                *filtered += step;
                *derivative = step / ts;
                accel = accel.max(derivative.abs());
            }
        }
        let accel = lp.update(accel.min(10.0), self.filter);
        let threshold = self.config.gyro_bias_rad_s + self.config.gyro_bias_per_rad_s2_s * accel;
        let bias = self.observer.bias;
        let relations = [
            Relation::KinematicRoll,
            Relation::KinematicPitch,
            Relation::KinematicYaw,
        ];
        for (relation, b) in relations.into_iter().zip(bias) {
            if all_ok(good, relation.sensors()) {
                self.set(relation, b, threshold);
            }
        }
    }

    /// Body rates from the attitude trackers, once they run.
    fn tracked_body_rates(&self) -> Option<[f32; 3]> {
        let [phi, theta, psi] = self.euler;
        (phi.started && theta.started && psi.started)
            .then(|| body_rates(phi.x, theta.x, [phi.v, theta.v, psi.v]))
    }

    /// The altitude observer (`H`) and the altitude tracker.
    fn vertical(
        &mut self,
        raw: &[f32; SENSOR_COUNT],
        good: &[bool; SENSOR_COUNT],
        usable: &[bool; SENSOR_COUNT],
    ) {
        let ts = self.ts_s;
        let h_ok = ok(usable, S::Altitude);
        // A vertical speed with a good signal flies corrected by its bias estimate.
        let vs_ok = ok(good, S::VerticalSpeed);
        let h = get(raw, S::Altitude);
        if h_ok {
            self.height_rate
                .update(h, ts, ALTITUDE_TRACKER_RAD_S, false);
        }
        let (estimate, bias, started) = &mut self.height;
        if !*started {
            if h_ok {
                *estimate = h;
                *started = true;
            }
            return;
        }
        let vs = if vs_ok {
            get(raw, S::VerticalSpeed) - *bias
        } else {
            self.height_rate.v
        };
        *estimate += ts * vs;
        if h_ok {
            let wn = self.config.observer_frequency_rad_s;
            let nu = h - *estimate;
            *estimate += 1.4 * wn * ts * nu;
            if vs_ok {
                *bias -= wn * wn * ts * nu;
            }
        }
        if h_ok && vs_ok {
            let b = *bias;
            let vz = get(raw, S::VerticalSpeed).abs();
            let threshold =
                self.config.vertical_speed_mps + self.config.vertical_speed_per_mps * vz;
            self.set(Relation::Height, b, threshold);
        }
    }

    /// The pitot (`C`) and speed-of-sound (`T`) relations.
    fn air_data(&mut self, raw: &[f32; SENSOR_COUNT], good: &[bool; SENSOR_COUNT]) {
        let (mach, h) = (get(raw, S::Mach), get(raw, S::Altitude));
        let (p, t) = isa(h);
        if all_ok(good, Relation::Pitot.sensors()) {
            let r = get(raw, S::CalibratedAirspeed) - cas_of_mach(mach, p);
            let r = self.pitot.update(r, self.filter);
            self.set(Relation::Pitot, r, self.config.cas_mps);
        }
        if all_ok(good, Relation::SpeedOfSound.sensors()) && mach > 0.05 {
            let sound = libm::sqrtf(GAMMA_AIR * R_AIR * t);
            let ratio = get(raw, S::TrueAirspeed) / (mach * sound) - 1.0;
            let threshold = self.config.tas_ratio;
            let r = self
                .speed_of_sound
                .update(ratio, self.filter, self.learn, threshold / 2.0);
            self.set(Relation::SpeedOfSound, r, threshold);
        }
    }

    /// The flight-path relation (`P`) and the kinematic sideslip.
    fn lateral_and_path(
        &mut self,
        raw: &[f32; SENSOR_COUNT],
        good: &[bool; SENSOR_COUNT],
        usable: &[bool; SENSOR_COUNT],
    ) {
        let tas = get(raw, S::TrueAirspeed);
        let (phi, theta) = (get(raw, S::Roll), get(raw, S::Pitch));
        let (alpha, beta) = (get(raw, S::Alpha), get(raw, S::Beta));
        let lateral = [
            S::SpecificForceY,
            S::RollRate,
            S::PitchRate,
            S::YawRate,
            S::Roll,
            S::Pitch,
            S::TrueAirspeed,
            S::Alpha,
            S::Beta,
        ];
        let lateral_ok = all_ok(good, &lateral) && tas > 20.0;
        if lateral_ok {
            let u = tas * libm::cosf(alpha) * libm::cosf(beta);
            let w = tas * libm::sinf(alpha) * libm::cosf(beta);
            let (p, q, r) = (
                get(raw, S::RollRate),
                get(raw, S::PitchRate),
                get(raw, S::YawRate),
            );
            // The accelerometer's lever arm from the centre of gravity: (ω̇ × x + ω × (ω × x))_y.
            let [x, y, z] = self.config.imu_station_m;
            let [dp, _, dr] = self.angular_acceleration.2;
            let lever = dr * x - dp * z + r * (q * z - r * y) - p * (p * y - q * x);
            let vdot = get(raw, S::SpecificForceY) - lever
                + G_MPS2 * libm::cosf(theta) * libm::sinf(phi)
                - r * u
                + p * w;
            self.lateral_balance.update(vdot, self.filter);
        }
        // The kinematic sideslip: β̇ = v̇ / V, drawn to the vane while it is usable.
        let beta_rate = self.lateral_balance.value / tas;
        let (estimate, started) = &mut self.sideslip;
        if ok(usable, S::Beta) {
            if *started {
                if lateral_ok {
                    *estimate += self.ts_s * beta_rate;
                }
                *estimate += SIDESLIP_GAIN_PER_S * self.ts_s * (beta - *estimate);
            } else {
                *estimate = beta;
                *started = true;
            }
        } else if *started && lateral_ok {
            *estimate += self.ts_s * beta_rate;
        }
        if all_ok(good, Relation::FlightPath.sensors()) && tas > 20.0 {
            // The attitude and the vanes lagged to the air data's pneumatic lag, so that a
            // manoeuvre does not look like a fault: the same filtering on every path.
            let lag = |extra_s: f32| (self.ts_s / extra_s.max(self.ts_s)).min(1.0);
            let vane_extra_s = self.config.air_data_lag_s - self.config.vane_lag_s;
            let theta_lagged = self.path_lags[0].update(theta, lag(self.config.air_data_lag_s));
            let phi_lagged = self.path_lags[1].update(phi, lag(self.config.air_data_lag_s));
            let alpha_lagged = self.path_lags[2].update(alpha, lag(vane_extra_s));
            let beta_lagged = self.path_lags[3].update(beta, lag(vane_extra_s));
            let sin_gamma = (get(raw, S::VerticalSpeed) / tas).clamp(-1.0, 1.0);
            let r = theta_lagged
                - pitch_of_flight_path(sin_gamma, phi_lagged, alpha_lagged, beta_lagged);
            let threshold = self.flight_path_threshold();
            let r = self
                .flight_path
                .update(r, self.filter, self.learn, threshold / 2.0);
            // The turbulence: the residual's departures from its 2 s mean (a bias is a step,
            // which leaves them at once), their mean square over 30 s, each clipped at half the
            // threshold (about two spreads: most of the turbulence's, little of a fault's
            // onset), learned while the residual stands inside its threshold.
            // While the monitor settles it learns the turbulence it flies in at 2 s.
            let slow = self.flight_path_slow.update(r, (self.ts_s / 2.0).min(1.0));
            if r.abs() < threshold {
                let d = (r - slow).abs().min(threshold / 2.0);
                let learn_s = if self.settled() { 30.0 } else { 2.0 };
                self.flight_path_turbulence
                    .update(d * d, (self.ts_s / learn_s).min(1.0));
            }
            self.set(Relation::FlightPath, r, threshold);
        }
    }

    /// The flight-path relation's threshold: its floor and the turbulence's spread.
    fn flight_path_threshold(&self) -> f32 {
        let spread = libm::sqrtf(self.flight_path_turbulence.value.max(0.0));
        self.config.flight_path_rad + self.config.turbulence_factor * spread
    }

    /// The analytical estimate of each sensor from the others (`None` where no source is
    /// left), for the ones the isolation or the signal checks have taken out.
    pub fn estimates(
        &self,
        raw: &[f32; SENSOR_COUNT],
        usable: &[bool; SENSOR_COUNT],
        isolation: &Isolation,
    ) -> [Option<f32>; SENSOR_COUNT] {
        let mut out = [None; SENSOR_COUNT];
        let mut put = |sensor: S, value: Option<f32>| {
            if let Some(slot) = out.get_mut(sensor.index()) {
                *slot = value.filter(|v| v.is_finite());
            }
        };
        let attitude = [S::Roll, S::Pitch, S::Heading];
        let gyros = [S::RollRate, S::PitchRate, S::YawRate];
        let tracked = self
            .tracked_body_rates()
            .filter(|_| all_ok(usable, &attitude));
        for (k, gyro) in gyros.into_iter().enumerate() {
            let bias = self.observer.bias.get(k).copied().unwrap_or(0.0);
            let corrected = isolation
                .correctable(gyro.index())
                .then(|| get(raw, gyro) - bias)
                .filter(|v| v.is_finite());
            put(gyro, corrected.or(tracked.and_then(|t| t.get(k).copied())));
        }
        let gyros_flown = gyros
            .iter()
            .all(|g| ok(usable, *g) || isolation.correctable(g.index()));
        for (k, sensor) in attitude.into_iter().enumerate() {
            let value = self.observer.attitude.get(k).copied();
            put(
                sensor,
                value.filter(|_| self.observer.started && gyros_flown),
            );
        }
        let h = ok(usable, S::Altitude).then(|| get(raw, S::Altitude));
        let (tas, cas, mach) = (
            ok(usable, S::TrueAirspeed).then(|| get(raw, S::TrueAirspeed)),
            ok(usable, S::CalibratedAirspeed).then(|| get(raw, S::CalibratedAirspeed)),
            ok(usable, S::Mach).then(|| get(raw, S::Mach)),
        );
        let temperature_ratio = 1.0 + self.speed_of_sound.offset.value;
        let sound = |h: f32| speed_of_sound_mps(h) * temperature_ratio;
        let mach_of = |h: f32| {
            tas.map(|v| v / sound(h))
                .or_else(|| cas.map(|c| mach_of_cas(c, isa(h).0)))
        };
        put(
            S::TrueAirspeed,
            h.and_then(|h| {
                mach.or_else(|| cas.map(|c| mach_of_cas(c, isa(h).0)))
                    .map(|m| m * sound(h))
            }),
        );
        put(S::Mach, h.and_then(mach_of));
        put(
            S::CalibratedAirspeed,
            h.and_then(|h| {
                mach.or_else(|| tas.map(|v| v / sound(h)))
                    .map(|m| cas_of_mach(m, isa(h).0))
            }),
        );
        let (estimate, vs_bias, started) = self.height;
        let vs_correctable = isolation.correctable(S::VerticalSpeed.index());
        put(
            S::Altitude,
            (started && (ok(usable, S::VerticalSpeed) || vs_correctable)).then_some(estimate),
        );
        let vs_corrected = vs_correctable
            .then(|| get(raw, S::VerticalSpeed) - vs_bias)
            .filter(|v| v.is_finite());
        let vs_tracked = (self.height_rate.started && h.is_some()).then_some(self.height_rate.v);
        put(S::VerticalSpeed, vs_corrected.or(vs_tracked));
        let path_ok = [
            S::Pitch,
            S::Roll,
            S::Beta,
            S::VerticalSpeed,
            S::TrueAirspeed,
        ]
        .iter()
        .all(|s| ok(usable, *s));
        put(
            S::Alpha,
            tas.filter(|v| path_ok && *v > 20.0).map(|v| {
                let sin_gamma = (get(raw, S::VerticalSpeed) / v).clamp(-1.0, 1.0);
                let theta = get(raw, S::Pitch) - self.flight_path.offset.value;
                alpha_of_flight_path(sin_gamma, get(raw, S::Roll), theta, get(raw, S::Beta))
            }),
        );
        put(S::Beta, self.sideslip.1.then_some(self.sideslip.0));
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn euler_kinematics_invert_and_match_hand_values() {
        // φ = 30°, θ = 10°: E⁻¹·E is the identity; a pure yaw rate r gives ψ̇ = r cosφ / cosθ.
        let (phi, theta) = (core::f32::consts::FRAC_PI_6, 10.0_f32.to_radians());
        let w = [0.01, -0.02, 0.05];
        let back = body_rates(phi, theta, euler_rates(phi, theta, w));
        for (a, b) in back.iter().zip(w) {
            assert!((a - b).abs() < 1e-6);
        }
        let e = euler_rates(phi, theta, [0.0, 0.0, 0.05]);
        assert!((e[2] - 0.05 * 0.866_03 / 0.984_81).abs() < 1e-5, "{e:?}");
        assert!((e[1] + 0.05 * 0.5).abs() < 1e-6);
    }

    #[test]
    fn pitot_relation_and_its_inverse_match_the_standard_values() {
        // Sea level: CAS = TAS = M·a0 at low Mach; 10 km (26,436 Pa) Mach 0.8: CAS 146.985 m/s
        // (285.7 kt, the compressible pitot formula evaluated in double precision).
        let cas = cas_of_mach(0.3, P0_PA);
        assert!((cas - 0.3 * A0_MPS).abs() < 0.05, "{cas}");
        let (p, t) = isa(10_000.0);
        assert!((p - 26_436.0).abs() < 30.0 && (t - 223.15).abs() < 0.01);
        let cas = cas_of_mach(0.8, p);
        assert!((cas - 146.985).abs() < 0.02, "{cas}");
        assert!((mach_of_cas(cas, p) - 0.8).abs() < 1e-4);
        assert!((speed_of_sound_mps(0.0) - A0_MPS).abs() < 0.05);
    }

    #[test]
    fn the_flight_path_pitch_and_alpha_solutions_are_each_others_inverse() {
        // Wings level, no sideslip: θ = α + γ exactly.
        let theta = pitch_of_flight_path(libm::sinf(0.05), 0.0, 0.04, 0.0);
        assert!((theta - 0.09).abs() < 1e-5, "{theta}");
        for (sg, phi, alpha, beta) in [(0.03, 0.4, 0.05, 0.01), (-0.05, -0.3, 0.1, -0.02)] {
            let theta = pitch_of_flight_path(sg, phi, alpha, beta);
            let back = alpha_of_flight_path(sg, phi, theta, beta);
            assert!((back - alpha).abs() < 1e-4, "{back} vs {alpha}");
        }
    }

    #[test]
    fn learned_offsets_absorb_a_constant_but_not_a_step_beyond_the_hold() {
        let mut r = LearnedOffset::default();
        for _ in 0..10_000 {
            r.update(0.3, 0.01, 0.001, 0.05);
        }
        assert!(r.value().abs() < 1e-3, "{}", r.value());
        // A step of 0.2 (beyond the hold of 0.05) stands: the offset does not follow.
        for _ in 0..2_000 {
            r.update(0.5, 0.01, 0.001, 0.05);
        }
        assert!((r.value() - 0.2).abs() < 0.02, "{}", r.value());
    }
}
