//! Isolation and identification of flight-sensor faults: the signal checks' verdicts latch
//! their own sensor; the relations' confirmed indications form a decision vector F, matched
//! against each sensor's signature.
//!
//! A signature is the set of relations a fault of the sensor must make indicate (R) and the
//! ones it may also (A, where it enters weakly: the flight path reads TAS only through
//! V_z/TAS); a sensor matches when R ⊆ F ⊆ R ∪ A. The table ([`SIGNATURES`]) follows from
//! [`super::relations::Relation::sensors`] and the sizes of each sensor's effect on each
//! relation; two sensors share a signature only where the equations cannot tell them apart.
//! F that matches exactly one sensor isolates it; F that matches none or several (a CAS bias
//! and an altitude bias both show in the pitot relation alone; two faults at once) is
//! *unexplained*: the defined action is to mark every sensor of the indicating relations
//! suspected, fly on the measurements, and say so in the status, never to guess.
//!
//! After isolation, the fault's offset o(t) is read from its relation (table in
//! [`offset`]) at isolation, half the identification time later and at its end: an offset
//! that still grows in the second half as fast as in the first (more than 60 %) is a drift,
//! sized by its second-half slope; otherwise a bias, sized by its last value.
//!
//! A sensor isolated by a signal check is identified at once (stuck at the frozen reading, a
//! noise factor, a loss of signal); a lost signal that comes back and stays good for
//! [`READMIT_S`] is re-admitted, since a bus gap is no sensor fault (its readings are flown
//! again from the first good one). Every other isolation latches.

use super::config::RelationConfig;
use super::relations::{cas_of_mach, Relation, Relations, RELATION_COUNT};
use super::signal::{SignalCheck, SignalVerdict};
use super::{
    FlightSensor as S, SensorFaultEstimate, SensorFaultType, SensorState, SensorStatus,
    SENSOR_COUNT,
};
use crate::control::effectiveness::isa;
use crate::time::Instant;

/// A lost signal good again for this long is re-admitted (s).
pub const READMIT_S: f32 = 2.0;
/// A reading missing this long is a loss of signal (s); before, it is only replaced.
pub const LOSS_S: f32 = 0.05;

// Evaluated only at compile time (it builds the `SIGNATURES` constant): it cannot panic at
// run time.
#[allow(clippy::indexing_slicing, clippy::arithmetic_side_effects)]
const fn bits(relations: &[Relation]) -> u8 {
    let mut b = 0;
    let mut i = 0;
    while i < relations.len() {
        b |= relations[i].bit();
        i += 1;
    }
    b
}

use Relation::{
    FlightPath as P, Height as H, KinematicPitch as KQ, KinematicRoll as KP, KinematicYaw as KR,
    Pitot as C, SpeedOfSound as T,
};

/// One sensor's signature: the relations its fault must (`required`) and may (`allowed`) make
/// indicate.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Signature {
    /// The sensor.
    pub sensor: S,
    /// R.
    pub required: u8,
    /// A.
    pub allowed: u8,
}

const fn signature(sensor: S, required: &[Relation], allowed: &[Relation]) -> Signature {
    Signature {
        sensor,
        required: bits(required),
        allowed: bits(allowed),
    }
}

/// The signature matrix. Roll, heading, the accelerometers and β have no relation that
/// isolates them: a roll or heading drift looks like a roll- or yaw-gyro bias to the
/// kinematics, and nothing else measured references them (no magnetometer, no satellite
/// navigation; the lateral balance is no relation, see [`super::relations`]); a bias of
/// theirs is taken for the gyro's. Their signal checks watch them.
pub const SIGNATURES: [Signature; 10] = [
    signature(S::RollRate, &[KP], &[]),
    signature(S::PitchRate, &[KQ], &[]),
    signature(S::YawRate, &[KR], &[]),
    signature(S::Pitch, &[KQ, P], &[]),
    signature(S::TrueAirspeed, &[T], &[P]),
    signature(S::CalibratedAirspeed, &[C], &[]),
    signature(S::Mach, &[C, T], &[]),
    signature(S::Altitude, &[C], &[H]),
    signature(S::VerticalSpeed, &[H], &[P]),
    signature(S::Alpha, &[P], &[]),
];

/// The sensors whose signature F matches (bit k: sensor k).
pub fn matches(f: u8) -> u16 {
    let mut out = 0_u16;
    for s in SIGNATURES {
        if f & s.required == s.required && f & !(s.required | s.allowed) == 0 && f != 0 {
            out |= 1_u16 << s.sensor.index();
        }
    }
    out
}

/// The sensors whose signature F could still grow into (F ⊆ R ∪ A), bit k: sensor k.
pub fn potential(f: u8) -> u16 {
    let mut out = 0_u16;
    for s in SIGNATURES {
        if f & !(s.required | s.allowed) == 0 && f != 0 {
            out |= 1_u16 << s.sensor.index();
        }
    }
    out
}

/// The offset of `sensor`'s reading from what the relations say, in the sensor's units.
pub fn offset(sensor: S, relations: &Relations, raw: &[f32; SENSOR_COUNT]) -> f32 {
    let get = |s: S| raw.get(s.index()).copied().unwrap_or(f32::NAN);
    let [bp, bq, br] = relations.gyro_bias();
    let mach = get(S::Mach);
    let h = get(S::Altitude);
    let sound = libm::sqrtf(1.4 * 287.053 * isa(h).1);
    match sensor {
        S::RollRate => bp,
        S::PitchRate => bq,
        S::YawRate => br,
        S::Pitch => relations.residual(P),
        S::Alpha => -relations.residual(P),
        S::TrueAirspeed => relations.residual(T) * mach * sound,
        S::Mach => -relations.residual(T) * mach,
        S::CalibratedAirspeed => relations.residual(C),
        S::Altitude => {
            // The pitot relation's sensitivity to altitude, by a 10 m difference.
            let slope = (cas_of_mach(mach, isa(h + 10.0).0) - cas_of_mach(mach, isa(h).0)) / 10.0;
            if slope.abs() > 1e-6 {
                -relations.residual(C) / slope
            } else {
                0.0
            }
        }
        S::VerticalSpeed => relations.vertical_speed_bias(),
        _ => 0.0,
    }
}

/// What isolated a sensor.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Cause {
    Signal,
    Relations,
}

#[derive(Clone, Copy, Debug, Default)]
struct Track {
    state: SensorState,
    cause: Option<Cause>,
    fault: Option<SensorFaultEstimate>,
    t_detected: Option<Instant>,
    t_isolated: Option<Instant>,
    t_identified: Option<Instant>,
    missing_cycles: u32,
    noisy_cycles: u32,
    good_cycles: u32,
    since_isolation: u32,
    offsets: [f32; 3],
}

/// The isolation state of every sensor.
#[derive(Clone, Debug)]
pub struct Isolation {
    ts_s: f32,
    confirm_cycles: u32,
    identification_cycles: u32,
    loss_cycles: u32,
    readmit_cycles: u32,
    tracks: [Track; SENSOR_COUNT],
    indicating: [u32; RELATION_COUNT],
    first_exceeded: [Option<Instant>; RELATION_COUNT],
    confirmed: u8,
    /// The decision vector and for how many cycles it has stood.
    pending: (u8, u32),
    dwell_cycles: u32,
    unexplained: bool,
}

fn cycles(seconds: f32, ts_s: f32) -> u32 {
    (seconds / ts_s.max(1e-6)) as u32
}

impl Isolation {
    /// Nothing isolated.
    pub fn new(config: &RelationConfig, ts_s: f32) -> Isolation {
        Isolation {
            ts_s,
            confirm_cycles: cycles(config.confirmation_s, ts_s).max(1),
            identification_cycles: cycles(config.identification_s, ts_s).max(2),
            loss_cycles: cycles(LOSS_S, ts_s).max(1),
            readmit_cycles: cycles(READMIT_S, ts_s),
            tracks: [Track::default(); SENSOR_COUNT],
            indicating: [0; RELATION_COUNT],
            first_exceeded: [None; RELATION_COUNT],
            confirmed: 0,
            pending: (0, 0),
            dwell_cycles: cycles(config.isolation_dwell_s, ts_s),
            unexplained: false,
        }
    }

    /// True while sensor `i` is isolated.
    pub fn isolated(&self, i: usize) -> bool {
        self.tracks
            .get(i)
            .is_some_and(|t| t.state == SensorState::Isolated)
    }

    /// True while sensor `i`'s readings must not be flown: isolated for anything but a loss
    /// of signal (a reading that comes back was never wrong, only absent: it is flown at once,
    /// and the loss is reported until it has stayed back for [`READMIT_S`]).
    pub fn excludes(&self, i: usize) -> bool {
        self.tracks.get(i).is_some_and(|t| {
            t.state == SensorState::Isolated
                && !t
                    .fault
                    .is_some_and(|f| f.fault_type == SensorFaultType::LossOfSignal)
        })
    }

    /// True while sensor `i` is isolated for an offset its relation keeps estimating (a gyro
    /// or the vertical speed): it is flown corrected by that estimate.
    pub fn correctable(&self, i: usize) -> bool {
        let offset_sensor = [S::RollRate, S::PitchRate, S::YawRate, S::VerticalSpeed]
            .iter()
            .any(|s| s.index() == i);
        offset_sensor
            && self.tracks.get(i).is_some_and(|t| {
                t.state == SensorState::Isolated && t.cause == Some(Cause::Relations)
            })
    }

    /// The confirmed relations (bits), the decision vector F.
    pub fn decision(&self) -> u8 {
        self.confirmed
    }

    /// True while F matches no sensor or several.
    pub fn unexplained(&self) -> bool {
        self.unexplained
    }

    /// Sensor `i`'s status (without its `synthetic` flag, which accommodation sets).
    pub fn status(&self, i: usize) -> SensorStatus {
        let t = self.tracks.get(i).copied().unwrap_or_default();
        SensorStatus {
            state: t.state,
            identified: t.fault,
            synthetic: false,
            t_detected: t.t_detected,
            t_isolated: t.t_isolated,
            t_identified: t.t_identified,
        }
    }

    /// One step.
    pub fn update(
        &mut self,
        now: Instant,
        verdicts: &[SignalVerdict; SENSOR_COUNT],
        relations: &Relations,
        raw: &[f32; SENSOR_COUNT],
        checks: &[SignalCheck; SENSOR_COUNT],
    ) {
        for (i, (verdict, check)) in verdicts.iter().zip(checks.iter()).enumerate() {
            self.signal(now, i, *verdict, check);
        }
        self.relations(now, relations);
        for (i, sensor) in S::ALL.iter().enumerate() {
            self.identify(now, i, *sensor, relations, raw);
        }
    }

    fn isolate(
        &mut self,
        now: Instant,
        i: usize,
        cause: Cause,
        fault: Option<SensorFaultEstimate>,
    ) {
        if let Some(t) = self.tracks.get_mut(i) {
            t.state = SensorState::Isolated;
            t.cause = Some(cause);
            t.t_detected.get_or_insert(now);
            t.t_isolated = Some(now);
            t.fault = fault;
            t.t_identified = fault.map(|_| now);
            t.since_isolation = 0;
        }
    }

    /// The signal checks of sensor `i`.
    fn signal(&mut self, now: Instant, i: usize, verdict: SignalVerdict, check: &SignalCheck) {
        let (loss, noisy_confirm, readmit) =
            (self.loss_cycles, self.confirm_cycles, self.readmit_cycles);
        let Some(t) = self.tracks.get_mut(i) else {
            return;
        };
        let isolated = t.state == SensorState::Isolated;
        let lost = isolated
            && t.fault
                .is_some_and(|f| f.fault_type == SensorFaultType::LossOfSignal);
        t.missing_cycles = if verdict == SignalVerdict::Missing {
            t.missing_cycles.saturating_add(1)
        } else {
            0
        };
        t.noisy_cycles = if verdict == SignalVerdict::Noisy {
            t.noisy_cycles.saturating_add(1)
        } else {
            0
        };
        t.good_cycles = if verdict == SignalVerdict::Good {
            t.good_cycles.saturating_add(1)
        } else {
            0
        };
        if lost && t.good_cycles >= readmit {
            t.state = SensorState::Healthy;
            t.cause = None;
            return;
        }
        if isolated && t.cause == Some(Cause::Signal) {
            return;
        }
        let fault = |fault_type, value| Some(SensorFaultEstimate { fault_type, value });
        let found = match verdict {
            SignalVerdict::Missing => {
                t.t_detected.get_or_insert(now);
                if t.state == SensorState::Healthy {
                    t.state = SensorState::Suspected;
                }
                (t.missing_cycles >= loss).then(|| fault(SensorFaultType::LossOfSignal, 0.0))
            }
            SignalVerdict::Frozen => {
                let value = check.frozen_value().unwrap_or(0.0);
                Some(fault(SensorFaultType::Stuck, value))
            }
            SignalVerdict::Noisy => {
                t.t_detected.get_or_insert(now);
                (t.noisy_cycles >= noisy_confirm)
                    .then(|| fault(SensorFaultType::NoiseIncrease, check.noise_factor()))
            }
            SignalVerdict::Good => None,
        };
        if let Some(f) = found {
            self.isolate(now, i, Cause::Signal, f);
        }
    }

    /// The decision vector and its isolation.
    fn relations(&mut self, now: Instant, relations: &Relations) {
        let exceeded = relations.exceeded();
        let mut confirmed = 0_u8;
        for (k, relation) in Relation::ALL.iter().enumerate() {
            let on = exceeded & relation.bit() != 0;
            if let (Some(n), Some(first)) =
                (self.indicating.get_mut(k), self.first_exceeded.get_mut(k))
            {
                *n = if on { n.saturating_add(1) } else { 0 };
                if on {
                    first.get_or_insert(now);
                } else {
                    *first = None;
                }
                if *n >= self.confirm_cycles {
                    confirmed |= relation.bit();
                }
            }
        }
        self.confirmed = confirmed;
        // Every sensor an indicating relation reads is suspected while it indicates.
        let mut suspects = 0_u16;
        for (k, relation) in Relation::ALL.iter().enumerate() {
            if exceeded & relation.bit() != 0 {
                let first = self.first_exceeded.get(k).copied().flatten();
                for sensor in relation.sensors() {
                    suspects |= 1 << sensor.index();
                    if let Some(t) = self.tracks.get_mut(sensor.index()) {
                        if t.state == SensorState::Healthy {
                            t.state = SensorState::Suspected;
                            t.t_detected = first.or(Some(now));
                        }
                    }
                }
            }
        }
        for (i, t) in self.tracks.iter_mut().enumerate() {
            let relation_suspect =
                t.state == SensorState::Suspected && t.missing_cycles == 0 && t.noisy_cycles == 0;
            if relation_suspect && suspects & (1 << i) == 0 {
                t.state = SensorState::Healthy;
                t.t_detected = None;
            }
        }
        if confirmed == 0 {
            self.unexplained = false;
            return;
        }
        let candidates = matches(confirmed);
        if confirmed == self.pending.0 {
            self.pending.1 = self.pending.1.saturating_add(1);
        } else {
            self.pending = (confirmed, 0);
        }
        let settled =
            potential(confirmed) & !candidates == 0 || self.pending.1 >= self.dwell_cycles;
        if candidates.count_ones() == 1 {
            let i = candidates.trailing_zeros() as usize;
            if !self.isolated(i) && settled {
                self.isolate(now, i, Cause::Relations, None);
            }
            self.unexplained = false;
        } else {
            self.unexplained = settled;
        }
    }

    /// A relation-isolated sensor's bias or drift, over the identification time.
    fn identify(
        &mut self,
        now: Instant,
        i: usize,
        sensor: S,
        relations: &Relations,
        raw: &[f32; SENSOR_COUNT],
    ) {
        let (window, ts_s) = (self.identification_cycles, self.ts_s);
        let Some(t) = self.tracks.get_mut(i) else {
            return;
        };
        if t.state != SensorState::Isolated || t.cause != Some(Cause::Relations) {
            return;
        }
        let o = offset(sensor, relations, raw);
        let half = window / 2;
        if t.since_isolation == 0 {
            t.offsets = [o, o, o];
            t.fault = None;
        } else if t.since_isolation == half {
            t.offsets[1] = o;
        }
        if t.since_isolation == window {
            t.offsets[2] = o;
            let [o0, o1, o2] = t.offsets;
            let half_s = (half as f32).max(1.0) * ts_s;
            let (first, second) = (o1 - o0, o2 - o1);
            let drifting = second.abs() > 0.6 * first.abs() && second.abs() > 0.1 * o2.abs();
            t.fault = Some(if drifting && first * second > 0.0 {
                SensorFaultEstimate {
                    fault_type: SensorFaultType::Drift,
                    value: second / half_s,
                }
            } else {
                SensorFaultEstimate {
                    fault_type: SensorFaultType::Bias,
                    value: o2,
                }
            });
            t.t_identified = Some(now);
        }
        t.since_isolation = t.since_isolation.saturating_add(1);
    }
}
