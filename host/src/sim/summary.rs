//! What a run reports: the fault events the FDD and the reconfiguration produced for each
//! scheduled fault, false alarms, the largest deviations the faults caused, loss of control,
//! and a hash of the final state (`summary.json`).
//!
//! - **Fault events** are read from the FCC's status each cycle: the first detection,
//!   isolation, identification and clearing of the faulty input at or after the fault's
//!   activation, and the reconfiguration's t_norm (re-admission) after that.
//! - **False alarms**: an input isolated at a time when no scheduled fault on it (actuator, or
//!   its position sensor) has begun.
//! - **Largest deviations**: the run is flown twice, with and without its faults (same seed,
//!   same mission, same turbulence); the deviation is the largest difference between the two
//!   trajectories. A run without faults has zero deviation by construction.
//! - **Loss of control**: the faulty trajectory leaves the envelope (bank beyond 60°, pitch
//!   outside −20°..+30°, angle of attack above 14°, calibrated airspeed below 60 m/s, Mach above
//!   0.97) or a state is not finite.
//! - **State hash**: 64-bit FNV-1a over the raw bits of every plant state and the last
//!   commands, in hex; the same scenario and seed give the same hash.

use fcc::health::HealthState;
use fcc::inputs::{Input, INPUT_COUNT};
use fcc::time::Instant;
use serde::{Deserialize, Serialize};

use crate::plant::{ActuatorFault, SensorChannel};
use crate::sim::run::CycleRecord;
use crate::sim::scenario::Scenario;

/// The identified fault as the summary reports it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct IdentifiedSummary {
    /// `stuck`, `runaway`, `loss_of_efficiency` or `oscillatory`.
    #[serde(rename = "type")]
    pub fault_type: String,
    /// Stuck position (rad), runaway rate (rad/s), efficiency factor, or amplitude (rad).
    pub value: f64,
    /// Oscillation frequency (Hz), for oscillatory failures.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub frequency_hz: Option<f64>,
}

/// One scheduled fault and what the FCC made of it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FaultSummary {
    /// The input name.
    pub actuator: String,
    /// The fault kind, as in the scenario.
    #[serde(rename = "type")]
    pub fault_type: String,
    /// The fault's parameters, as in the scenario.
    pub params: serde_json::Value,
    /// Activation (s).
    pub t_on: f64,
    /// Deactivation (s).
    pub t_off: Option<f64>,
    /// First detection at or after t_on (s).
    pub t_detect: Option<f64>,
    /// Isolation (s).
    pub t_isolate: Option<f64>,
    /// Identification (s).
    pub t_identify: Option<f64>,
    /// What identification found.
    pub identified: Option<IdentifiedSummary>,
    /// Reported cleared (s).
    pub t_cleared: Option<f64>,
    /// t_norm: re-admitted to the distribution (s).
    pub t_reintegrated: Option<f64>,
}

/// A confirmed fault on an input with no fault.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FalseAlarm {
    /// The input name.
    pub actuator: String,
    /// When it was isolated (s).
    pub t: f64,
}

/// Largest deviations of the faulty flight from the fault-free one.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct MaxDeviation {
    /// Bank (deg).
    pub bank_deg: f64,
    /// Pitch (deg).
    pub pitch_deg: f64,
    /// Heading (deg).
    pub heading_deg: f64,
    /// Altitude (m).
    pub altitude_m: f64,
    /// Calibrated airspeed (m/s).
    pub airspeed_mps: f64,
}

/// `summary.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    /// Scenario name.
    pub scenario: String,
    /// Seed.
    pub seed: u64,
    /// Simulated duration (s).
    pub duration_s: f64,
    /// FCC rate (Hz).
    pub fcc_rate_hz: u32,
    /// Every scheduled actuator fault.
    pub faults: Vec<FaultSummary>,
    /// Confirmed faults without a cause.
    pub false_alarms: Vec<FalseAlarm>,
    /// Largest deviations caused by the faults.
    pub max_deviation: MaxDeviation,
    /// The faulty flight left the envelope.
    pub loss_of_control: bool,
    /// Hash of the final state (hex).
    pub state_hash: String,
}

fn seconds(t: Option<Instant>) -> Option<f64> {
    t.map(Instant::as_secs_f64)
}

/// The assessment of a run, fed one cycle at a time.
#[derive(Clone, Debug)]
pub struct Assessment {
    scenario: Scenario,
    faults: Vec<FaultSummary>,
    false_alarms: Vec<FalseAlarm>,
    deviation: MaxDeviation,
    loss_of_control: bool,
    was_isolated: [bool; INPUT_COUNT],
}

fn kind_and_params(fault: &ActuatorFault) -> (String, serde_json::Value) {
    let mut value = serde_json::to_value(fault.kind).unwrap_or(serde_json::Value::Null);
    let kind = value
        .get("kind")
        .and_then(|k| k.as_str())
        .unwrap_or("unknown")
        .to_string();
    if let Some(map) = value.as_object_mut() {
        map.remove("kind");
    }
    (kind, value)
}

fn position_sensor_of(channel: SensorChannel) -> Option<Input> {
    match channel {
        SensorChannel::ActuatorPosition(input) => Some(input),
        _ => None,
    }
}

fn angle_difference_deg(a_rad: f64, b_rad: f64) -> f64 {
    let d = (a_rad - b_rad).rem_euclid(std::f64::consts::TAU);
    d.min(std::f64::consts::TAU - d).to_degrees()
}

impl Assessment {
    /// The assessment of `scenario`'s run.
    pub fn new(scenario: &Scenario) -> Self {
        let faults = scenario
            .actuator_fault
            .iter()
            .map(|f| {
                let (fault_type, params) = kind_and_params(f);
                FaultSummary {
                    actuator: f.input.name().to_string(),
                    fault_type,
                    params,
                    t_on: f.t_on_s,
                    t_off: f.t_off_s,
                    t_detect: None,
                    t_isolate: None,
                    t_identify: None,
                    identified: None,
                    t_cleared: None,
                    t_reintegrated: None,
                }
            })
            .collect();
        Self {
            scenario: scenario.clone(),
            faults,
            false_alarms: Vec::new(),
            deviation: MaxDeviation::default(),
            loss_of_control: false,
            was_isolated: [false; INPUT_COUNT],
        }
    }

    fn input_has_begun_fault(&self, input: Input, t_s: f64) -> bool {
        self.scenario
            .actuator_fault
            .iter()
            .any(|f| f.input == input && f.t_on_s <= t_s)
            || self
                .scenario
                .sensor_fault
                .iter()
                .any(|f| position_sensor_of(f.sensor) == Some(input) && f.t_on_s <= t_s)
    }

    /// A fault injected while the run goes (from the fault control panel): it is reported like
    /// a scheduled one, and the reference flight does not have it.
    pub fn add_fault(&mut self, fault: &ActuatorFault) {
        let (fault_type, params) = kind_and_params(fault);
        self.scenario.actuator_fault.push(*fault);
        self.faults.push(FaultSummary {
            actuator: fault.input.name().to_string(),
            fault_type,
            params,
            t_on: fault.t_on_s,
            t_off: fault.t_off_s,
            t_detect: None,
            t_isolate: None,
            t_identify: None,
            identified: None,
            t_cleared: None,
            t_reintegrated: None,
        });
    }

    /// One cycle of the faulty run, and the same cycle of the fault-free reference (None when
    /// the scenario has no faults).
    pub fn observe(&mut self, record: &CycleRecord, reference: Option<&CycleRecord>) {
        self.observe_fcc(record.t_s, &record.fcc);
        self.observe_flight(record, reference);
    }

    /// The FCC's side of one cycle at `t_s`: detection, isolation, identification, clearing,
    /// re-admission and false alarms (all an FCC without the plant can report).
    pub fn observe_fcc(&mut self, t_s: f64, fcc: &fcc::FccOutputs) {
        let status = &fcc.status;
        for (fault, scheduled) in self.faults.iter_mut().zip(&self.scenario.actuator_fault) {
            let Some(channel) = status.channels[scheduled.input] else {
                continue;
            };
            let after = |t: Option<Instant>| seconds(t).filter(|&t| t >= scheduled.t_on_s - 1e-9);
            if fault.t_detect.is_none() {
                fault.t_detect = after(channel.t_detected);
            }
            if fault.t_isolate.is_none() {
                fault.t_isolate = after(channel.t_isolated);
            }
            if fault.t_identify.is_none() && channel.state == HealthState::Identified {
                fault.t_identify = after(channel.t_identified);
                fault.identified = channel.identified.map(|f| IdentifiedSummary {
                    fault_type: f.fault_type.name().to_string(),
                    value: f64::from(f.value),
                    frequency_hz: (f.frequency_hz > 0.0).then_some(f64::from(f.frequency_hz)),
                });
            }
            if let Some(isolated) = fault.t_isolate {
                if fault.t_cleared.is_none() {
                    fault.t_cleared = seconds(channel.t_cleared).filter(|&t| t > isolated);
                }
            }
            if let Some(cleared) = fault.t_cleared {
                if fault.t_reintegrated.is_none() {
                    let stage = status.reconfiguration[scheduled.input];
                    fault.t_reintegrated =
                        seconds(stage.readmitted_at).filter(|&t| t >= cleared - 1e-9);
                }
            }
        }
        for (k, channel) in status.channels.iter().enumerate() {
            let excluded = channel.is_some_and(|c| c.state.excluded());
            let Some(input) = Input::from_index(k) else {
                continue;
            };
            if excluded && !self.was_isolated[k] && !self.input_has_begun_fault(input, t_s) {
                self.false_alarms.push(FalseAlarm {
                    actuator: input.name().to_string(),
                    t: t_s,
                });
            }
            self.was_isolated[k] = excluded;
        }
    }

    /// The aircraft's side of one cycle: loss of control, and the deviations from the reference.
    fn observe_flight(&mut self, record: &CycleRecord, reference: Option<&CycleRecord>) {
        let p = &record.plant;
        let finite = p
            .euler_rad
            .iter()
            .chain(&p.body_rates_rad_s)
            .all(|v| v.is_finite())
            && p.altitude_m.is_finite()
            && p.calibrated_airspeed_mps.is_finite();
        let bank = p.euler_rad[0].to_degrees();
        let pitch = p.euler_rad[1].to_degrees();
        if !finite
            || bank.abs() > 60.0
            || !(-20.0..=30.0).contains(&pitch)
            || p.alpha_rad.to_degrees() > 14.0
            || p.calibrated_airspeed_mps < 60.0
            || p.mach > 0.97
        {
            self.loss_of_control = true;
        }
        if let Some(reference) = reference {
            let r = &reference.plant;
            let d = &mut self.deviation;
            d.bank_deg = d
                .bank_deg
                .max(angle_difference_deg(p.euler_rad[0], r.euler_rad[0]));
            d.pitch_deg = d
                .pitch_deg
                .max(angle_difference_deg(p.euler_rad[1], r.euler_rad[1]));
            d.heading_deg = d
                .heading_deg
                .max(angle_difference_deg(p.euler_rad[2], r.euler_rad[2]));
            d.altitude_m = d.altitude_m.max((p.altitude_m - r.altitude_m).abs());
            d.airspeed_mps = d
                .airspeed_mps
                .max((p.calibrated_airspeed_mps - r.calibrated_airspeed_mps).abs());
            if !finite {
                d.bank_deg = f64::INFINITY;
            }
        }
    }

    /// The summary, with the hash of the final state.
    pub fn finish(self, state_hash: u64) -> Summary {
        Summary {
            scenario: self.scenario.name.clone(),
            seed: self.scenario.seed,
            duration_s: self.scenario.duration_s,
            fcc_rate_hz: self.scenario.fcc_rate_hz,
            faults: self.faults,
            false_alarms: self.false_alarms,
            max_deviation: self.deviation,
            loss_of_control: self.loss_of_control,
            state_hash: format!("{state_hash:016x}"),
        }
    }
}

/// 64-bit FNV-1a over a sequence of words, byte by byte (little-endian).
pub fn fnv1a(words: impl IntoIterator<Item = u64>) -> u64 {
    let mut hash = 0xcbf2_9ce4_8422_2325u64;
    for word in words {
        for byte in word.to_le_bytes() {
            hash ^= u64::from(byte);
            hash = hash.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    hash
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fnv1a_of_known_input() {
        // FNV-1a of the empty input is the offset basis; of one zero byte it is
        // (basis ^ 0) * prime mod 2^64 = 0xaf63bd4c8601b7df.
        assert_eq!(fnv1a([]), 0xcbf2_9ce4_8422_2325);
        let mut h = 0xcbf2_9ce4_8422_2325u64;
        for _ in 0..8 {
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
        assert_eq!(fnv1a([0u64]), h);
        assert_ne!(fnv1a([1u64]), fnv1a([1u64 << 8]));
    }

    #[test]
    fn heading_difference_wraps() {
        assert!((angle_difference_deg(359f64.to_radians(), 1f64.to_radians()) - 2.0).abs() < 1e-9);
        assert!((angle_difference_deg(0.0, std::f64::consts::PI) - 180.0).abs() < 1e-9);
    }
}
