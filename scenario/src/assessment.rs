//! What the FCC made of a scenario's faults, read from its outputs alone: the `faults` and
//! `false_alarms` of `summary.json`, which `ftc run` and `fcc-hil` report alike.
//!
//! - **Fault events** are read from the FCC's status each cycle as transitions of the faulty
//!   input's monitoring state and reconfiguration stage (the `.state` and `.stage` columns of
//!   `log.csv`): the first detection, isolation and identification at or after the fault's
//!   activation, and the clearing and t_norm (re-admission) of the last isolation, if it
//!   cleared.
//! - **False alarms**: an input isolated at a time when no scheduled fault on it (actuator, or
//!   its position sensor) has begun.
//! - **Flight-sensor faults** ([`crate::sensor_assessment`]) follow the actuator faults in
//!   `faults`, under the key `sensor`; a flight sensor isolated without a fault is a false
//!   alarm too.
//!
//! What needs the aircraft (the deviations from the fault-free flight, loss of control, the
//! state hash) is the host's (`ftc_host::assessment`), around this.

use fcc::control::reconfiguration::Stage;
use fcc::fdd::{ChannelStatus, IdentifiedFault};
use fcc::health::{FaultType, HealthState};
use fcc::inputs::{Input, PerInput, INPUT_COUNT};
use fcc::FccOutputs;
use serde::{Deserialize, Serialize};

use crate::faults::{ActuatorFault, SensorChannel};
use crate::scenario::Scenario;
use crate::sensor_assessment::SensorAssessment;

/// The identified fault as the summary reports it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct IdentifiedSummary {
    /// `stuck`, `runaway`, `runaway_then_stuck`, `loss_of_efficiency`, `oscillatory`,
    /// `disconnected` or `engine_failure` ([`fcc::health::FaultType::name`]).
    #[serde(rename = "type")]
    pub fault_type: String,
    /// Stuck position (rad), runaway rate (rad/s, also of a runaway then stuck), efficiency
    /// factor, amplitude (rad) or a floating surface's position (rad); for a throttle a
    /// fraction: the N1 a stuck lever holds, or the thrust fraction a failed engine keeps
    /// (`fcc::fdd::identification::engine`).
    pub value: f64,
    /// Oscillation frequency (Hz), for oscillatory failures.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub frequency_hz: Option<f64>,
    /// Where a runaway then stuck came to rest (rad).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stop_position: Option<f64>,
    /// An oscillation clipped against a stop (a half-wave).
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub clipped: bool,
    /// How well the class's model fits, 0 to 1 (actuator faults; the flight-sensor
    /// identification has none).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub confidence: Option<f64>,
}

impl IdentifiedSummary {
    /// The summary of an identification.
    pub fn of(f: &IdentifiedFault) -> IdentifiedSummary {
        IdentifiedSummary {
            fault_type: f.fault_type.name().to_string(),
            value: f64::from(f.value),
            frequency_hz: (f.frequency_hz > 0.0).then_some(f64::from(f.frequency_hz)),
            stop_position: (f.fault_type == FaultType::RunawayThenStuck)
                .then_some(f64::from(f.stop_position)),
            clipped: f.clipped,
            confidence: Some(f64::from(f.confidence)),
        }
    }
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
    /// What identification last found while the fault was identified (a runaway that came
    /// to rest is then a runaway then stuck).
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

/// One input's monitoring state and reconfiguration stage at a cycle: the `.state` and
/// `.stage` columns of `log.csv`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
struct Seen {
    state: HealthState,
    stage: Stage,
}

/// The event times as transitions of the state and stage the FCC reports each cycle, the same
/// values `log.csv` writes, from `before` (the previous cycle) to `now` (the cycle at `t_s`):
/// detection the first step out of healthy or cleared, isolation the first into isolated,
/// identification the first into identified; clearing a step into cleared, and re-admission
/// (t_norm) a step into the readmitting stage after it. A fault isolated again after it was
/// cleared had not gone: its clearing and re-admission are withdrawn until it clears again.
fn record_transitions(
    fault: &mut FaultSummary,
    before: Seen,
    now: Seen,
    t_s: f64,
    channel: &ChannelStatus,
) {
    let quiet = |s: HealthState| matches!(s, HealthState::Healthy | HealthState::Cleared);
    if fault.t_detect.is_none() && quiet(before.state) && !quiet(now.state) {
        fault.t_detect = Some(t_s);
    }
    if fault.t_detect.is_none() {
        return;
    }
    if now.state.excluded() && !before.state.excluded() {
        fault.t_isolate.get_or_insert(t_s);
        fault.t_cleared = None;
        fault.t_reintegrated = None;
    }
    if fault.t_identify.is_none()
        && now.state == HealthState::Identified
        && before.state != HealthState::Identified
    {
        fault.t_identify = Some(t_s);
    }
    if fault.t_identify.is_some() && now.state == HealthState::Identified {
        if let Some(f) = &channel.identified {
            fault.identified = Some(IdentifiedSummary::of(f));
        }
    }
    if fault.t_isolate.is_some()
        && now.state == HealthState::Cleared
        && before.state != HealthState::Cleared
    {
        fault.t_cleared = Some(t_s);
        fault.t_reintegrated = None;
    }
    if fault.t_cleared.is_some()
        && fault.t_reintegrated.is_none()
        && now.stage == Stage::Readmitting
        && before.stage != Stage::Readmitting
    {
        fault.t_reintegrated = Some(t_s);
    }
}

/// A fault kind's `kind` tag and its other fields, as the scenario writes them.
fn kind_and_params(kind: impl Serialize) -> (String, serde_json::Value) {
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

impl FaultSummary {
    /// A scheduled fault of `kind` (its serde form) from `t_on` to `t_off` on an actuator or
    /// (`actuator` empty) a flight sensor, before the FCC has said anything.
    pub(crate) fn unobserved(
        actuator: String,
        sensor: Option<String>,
        kind: impl Serialize,
        t_on: f64,
        t_off: Option<f64>,
    ) -> FaultSummary {
        let (fault_type, params) = kind_and_params(kind);
        FaultSummary {
            actuator,
            sensor,
            fault_type,
            params,
            t_on,
            t_off,
            t_detect: None,
            t_isolate: None,
            t_identify: None,
            identified: None,
            t_cleared: None,
            t_reintegrated: None,
        }
    }
}

fn unobserved(fault: &ActuatorFault) -> FaultSummary {
    let name = fault.input.name().to_string();
    FaultSummary::unobserved(name, None, fault.kind, fault.t_on_s, fault.t_off_s)
}

/// The assessment of a scenario's faults from the FCC's outputs, fed one cycle at a time.
#[derive(Clone, Debug)]
pub struct FaultAssessment {
    scenario: Scenario,
    faults: Vec<FaultSummary>,
    false_alarms: Vec<FalseAlarm>,
    was_isolated: [bool; INPUT_COUNT],
    sensors: SensorAssessment,
    /// Every input's state and stage at the last cycle.
    seen: PerInput<Seen>,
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
            seen: PerInput::splat(Seen::default()),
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
        let before = self.seen;
        for input in Input::ALL {
            self.seen[input] = Seen {
                state: status.channels[input].map_or(HealthState::Healthy, |c| c.state),
                stage: status.reconfiguration[input].stage,
            };
        }
        for (fault, scheduled) in self.faults.iter_mut().zip(&self.scenario.actuator_fault) {
            let input = scheduled.input;
            let Some(channel) = status.channels[input] else {
                continue;
            };
            if t_s >= scheduled.t_on_s - 1e-9 {
                record_transitions(fault, before[input], self.seen[input], t_s, &channel);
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
