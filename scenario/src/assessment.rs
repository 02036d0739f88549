//! What the FCC made of a scenario's faults, read from its outputs alone: the `faults` and
//! `false_alarms` of `summary.json`, which `ftc run` and `fcc-hil` report alike.
//!
//! - **Fault events** are read from the FCC's status each cycle: the first detection,
//!   isolation, identification and clearing of the faulty input at or after the fault's
//!   activation, and the reconfiguration's t_norm (re-admission) after that.
//! - **False alarms**: an input isolated at a time when no scheduled fault on it (actuator, or
//!   its position sensor) has begun.
//! - **Flight-sensor faults** ([`crate::sensor_assessment`]) follow the actuator faults in
//!   `faults`, under the key `sensor`; a flight sensor isolated without a fault is a false
//!   alarm too.
//!
//! What needs the aircraft (the deviations from the fault-free flight, loss of control, the
//! state hash) is the host's (`ftc_host::assessment`), around this.

use fcc::health::HealthState;
use fcc::inputs::{Input, INPUT_COUNT};
use fcc::time::Instant;
use fcc::FccOutputs;
use serde::{Deserialize, Serialize};

use crate::faults::{ActuatorFault, SensorChannel};
use crate::scenario::Scenario;
use crate::sensor_assessment::SensorAssessment;

/// The identified fault as the summary reports it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct IdentifiedSummary {
    /// `stuck`, `runaway`, `loss_of_efficiency`, `oscillatory` or `engine_failure`.
    #[serde(rename = "type")]
    pub fault_type: String,
    /// Stuck position (rad), runaway rate (rad/s), efficiency factor, or amplitude (rad); for a
    /// throttle a fraction: the N1 a stuck lever holds, or the thrust fraction a failed engine
    /// keeps (`fcc::fdd::identification::engine`).
    pub value: f64,
    /// Oscillation frequency (Hz), for oscillatory failures.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub frequency_hz: Option<f64>,
}

/// One scheduled fault and what the FCC made of it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FaultSummary {
    /// The input name (empty, and not written, for a flight-sensor fault).
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub actuator: String,
    /// The flight sensor's name, for a flight-sensor fault ([`crate::sensor_assessment`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sensor: Option<String>,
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

/// A confirmed fault on an input or a flight sensor with no fault.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FalseAlarm {
    /// The input name (empty, and not written, for a flight sensor).
    #[serde(default, skip_serializing_if = "String::is_empty")]
    pub actuator: String,
    /// The flight sensor's name, for a flight sensor isolated without a fault.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sensor: Option<String>,
    /// When it was isolated (s).
    pub t: f64,
}

/// What [`FaultAssessment::finish`] found.
#[derive(Clone, Debug, PartialEq)]
pub struct FaultFindings {
    /// Every scheduled (and injected) actuator fault.
    pub faults: Vec<FaultSummary>,
    /// Confirmed faults without a cause.
    pub false_alarms: Vec<FalseAlarm>,
}

fn seconds(t: Option<Instant>) -> Option<f64> {
    t.map(Instant::as_secs_f64)
}

/// A fault kind's `kind` tag and its other fields, as the scenario writes them.
pub(crate) fn kind_and_params(kind: impl Serialize) -> (String, serde_json::Value) {
    let mut value = serde_json::to_value(kind).unwrap_or(serde_json::Value::Null);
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

fn unobserved(fault: &ActuatorFault) -> FaultSummary {
    let (fault_type, params) = kind_and_params(fault.kind);
    FaultSummary {
        actuator: fault.input.name().to_string(),
        sensor: None,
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
    }
}

/// The assessment of a scenario's faults from the FCC's outputs, fed one cycle at a time.
#[derive(Clone, Debug)]
pub struct FaultAssessment {
    scenario: Scenario,
    faults: Vec<FaultSummary>,
    false_alarms: Vec<FalseAlarm>,
    was_isolated: [bool; INPUT_COUNT],
    sensors: SensorAssessment,
}

impl FaultAssessment {
    /// The assessment of `scenario`'s faults.
    pub fn new(scenario: &Scenario) -> Self {
        Self {
            scenario: scenario.clone(),
            faults: scenario.actuator_fault.iter().map(unobserved).collect(),
            false_alarms: Vec::new(),
            was_isolated: [false; INPUT_COUNT],
            sensors: SensorAssessment::new(&scenario.sensor_fault),
        }
    }

    /// The scenario assessed, with the faults added since.
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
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
    /// a scheduled one.
    pub fn add_fault(&mut self, fault: &ActuatorFault) {
        self.scenario.actuator_fault.push(*fault);
        self.faults.push(unobserved(fault));
    }

    /// The FCC's outputs of the cycle at `t_s`: detection, isolation, identification, clearing,
    /// re-admission and false alarms.
    pub fn observe_fcc(&mut self, t_s: f64, fcc: &FccOutputs) {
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
                    sensor: None,
                    t: t_s,
                });
            }
            self.was_isolated[k] = excluded;
        }
        self.sensors.observe(t_s, fcc, &mut self.false_alarms);
    }

    /// What the FCC made of the faults.
    pub fn finish(self) -> FaultFindings {
        let mut faults = self.faults;
        faults.extend(self.sensors.finish());
        FaultFindings {
            faults,
            false_alarms: self.false_alarms,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::faults::ActuatorFaultKind;

    #[test]
    fn a_fault_reports_its_kind_and_parameters_as_the_scenario_names_them() {
        let fault = ActuatorFault {
            input: Input::Rudder,
            kind: ActuatorFaultKind::Runaway { rate: 0.5 },
            t_on_s: 3.0,
            t_off_s: Some(4.0),
        };
        let summary = unobserved(&fault);
        assert_eq!(summary.actuator, "rudder");
        assert_eq!(summary.fault_type, "runaway");
        assert_eq!(summary.params, serde_json::json!({ "rate": 0.5 }));
        assert_eq!((summary.t_on, summary.t_off), (3.0, Some(4.0)));
        assert_eq!(summary.t_detect, None);
    }
}
