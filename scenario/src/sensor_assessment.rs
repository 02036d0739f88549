//! What the FCC made of a scenario's flight-sensor faults, from its status alone: each
//! scheduled fault on one of the 16 flight sensors becomes a `faults` entry of `summary.json`
//! with the key `sensor` (the scenario's name of the sensor) in place of `actuator`, its
//! detection, isolation and identification times from the system-wide monitoring's verdict
//! ([`fcc::fdd::sensors::SensorStatus`]), and what identification found, typed as the
//! scenario's sensor fault kinds (`bias`, `drift`, `stuck`, `noise_increase`,
//! `loss_of_signal`) with its value (the bias or drift rate in the sensor's units, the
//! stuck reading, the noise factor). A flight sensor isolated while no fault on it has begun
//! is a false alarm.
//!
//! Faults of actuator position sensors stay with their actuator's channel
//! ([`crate::assessment`]).

use fcc::fdd::sensors::{FlightSensor, SensorState, SENSOR_COUNT};
use fcc::time::Instant;
use fcc::FccOutputs;

use crate::assessment::{FalseAlarm, FaultSummary, IdentifiedSummary};
use crate::faults::{SensorChannel, SensorFault};

/// The flight sensor a scenario's sensor channel names, if it is one.
pub fn flight_sensor_of(channel: SensorChannel) -> Option<FlightSensor> {
    match channel {
        SensorChannel::ActuatorPosition(_) => None,
        other => FlightSensor::from_index(other.index()),
    }
}

/// The summary entry of a scheduled flight-sensor fault before the FCC has said anything.
pub fn unobserved(fault: &SensorFault, sensor: FlightSensor) -> FaultSummary {
    let name = Some(sensor.name().to_string());
    FaultSummary::unobserved(String::new(), name, fault.kind, fault.t_on_s, fault.t_off_s)
}

/// The flight-sensor part of a fault assessment.
#[derive(Clone, Debug)]
pub struct SensorAssessment {
    /// Per summary entry: the scheduled fault and its sensor.
    scheduled: Vec<(SensorFault, FlightSensor)>,
    faults: Vec<FaultSummary>,
    was_isolated: [bool; SENSOR_COUNT],
}

fn seconds(t: Option<Instant>) -> Option<f64> {
    t.map(Instant::as_secs_f64)
}

impl SensorAssessment {
    /// The assessment of `faults`' flight-sensor faults.
    pub fn new(faults: &[SensorFault]) -> SensorAssessment {
        let scheduled: Vec<_> = faults
            .iter()
            .filter_map(|f| flight_sensor_of(f.sensor).map(|s| (*f, s)))
            .collect();
        SensorAssessment {
            faults: scheduled.iter().map(|(f, s)| unobserved(f, *s)).collect(),
            scheduled,
            was_isolated: [false; SENSOR_COUNT],
        }
    }

    fn has_begun_fault(&self, sensor: FlightSensor, t_s: f64) -> bool {
        self.scheduled
            .iter()
            .any(|(f, s)| *s == sensor && f.t_on_s <= t_s + 1e-9)
    }

    /// The FCC's outputs of the cycle at `t_s`; a false alarm goes to `false_alarms`.
    pub fn observe(&mut self, t_s: f64, fcc: &FccOutputs, false_alarms: &mut Vec<FalseAlarm>) {
        let statuses = &fcc.status.sensors;
        for (fault, (scheduled, sensor)) in self.faults.iter_mut().zip(&self.scheduled) {
            let Some(status) = statuses.get(sensor.index()) else {
                continue;
            };
            let after = |t: Option<Instant>| seconds(t).filter(|&t| t >= scheduled.t_on_s - 1e-9);
            if fault.t_detect.is_none() {
                fault.t_detect = after(status.t_detected);
            }
            if fault.t_isolate.is_none() && status.state == SensorState::Isolated {
                fault.t_isolate = after(status.t_isolated);
            }
            if fault.t_isolate.is_some() && fault.t_identify.is_none() {
                if let Some(found) = status.identified {
                    fault.t_identify = after(status.t_identified);
                    fault.identified = Some(IdentifiedSummary {
                        fault_type: found.fault_type.name().to_string(),
                        value: f64::from(found.value),
                        frequency_hz: None,
                        stop_position: None,
                        clipped: false,
                        confidence: None,
                    });
                }
            }
            // A lost signal that came back is re-admitted: its loss is cleared.
            if fault.t_isolate.is_some()
                && fault.t_cleared.is_none()
                && status.state == SensorState::Healthy
            {
                fault.t_cleared = Some(t_s);
            }
        }
        for (k, status) in statuses.iter().enumerate() {
            let isolated = status.state == SensorState::Isolated;
            let Some(sensor) = FlightSensor::from_index(k) else {
                continue;
            };
            let was = self.was_isolated.get(k).copied().unwrap_or(false);
            if isolated && !was && !self.has_begun_fault(sensor, t_s) {
                false_alarms.push(FalseAlarm {
                    actuator: String::new(),
                    sensor: Some(sensor.name().to_string()),
                    t: t_s,
                });
            }
            if let Some(slot) = self.was_isolated.get_mut(k) {
                *slot = isolated;
            }
        }
    }

    /// The summary entries.
    pub fn finish(self) -> Vec<FaultSummary> {
        self.faults
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::faults::SensorFaultKind;
    use fcc::fdd::sensors::{SensorFaultEstimate, SensorFaultType, SensorStatus};

    fn outputs() -> FccOutputs {
        let fcc = fcc::FlightControlComputer::new(&fcc::FccConfig::standard(100)).unwrap();
        *fcc.outputs()
    }

    #[test]
    fn the_scenario_s_flight_channels_are_the_fcc_s_sensors_by_name() {
        for sensor in FlightSensor::ALL {
            let channel: SensorChannel =
                serde_json::from_value(serde_json::json!(sensor.name())).unwrap();
            assert_eq!(flight_sensor_of(channel), Some(sensor));
            assert_eq!(channel.index(), sensor.index());
        }
    }

    #[test]
    fn a_gyro_bias_is_reported_under_its_sensor_with_the_fcc_s_times_and_size() {
        let fault = SensorFault {
            sensor: SensorChannel::PitchRate,
            kind: SensorFaultKind::Bias { bias: 0.01 },
            t_on_s: 6.0,
            t_off_s: None,
        };
        let mut assessment = SensorAssessment::new(&[fault]);
        let mut alarms = Vec::new();
        let mut out = outputs();
        assessment.observe(5.0, &out, &mut alarms);
        let q = FlightSensor::PitchRate.index();
        out.status.sensors[q] = SensorStatus {
            state: SensorState::Isolated,
            identified: Some(SensorFaultEstimate {
                fault_type: SensorFaultType::Bias,
                value: 0.0103,
            }),
            synthetic: true,
            t_detected: Some(Instant::from_micros(6_900_000)),
            t_isolated: Some(Instant::from_micros(9_390_000)),
            t_identified: Some(Instant::from_micros(11_390_000)),
        };
        assessment.observe(11.4, &out, &mut alarms);
        // A healthy roll gyro isolated: a false alarm.
        out.status.sensors[FlightSensor::RollRate.index()].state = SensorState::Isolated;
        assessment.observe(11.5, &out, &mut alarms);
        let faults = assessment.finish();
        assert_eq!(faults.len(), 1);
        let f = &faults[0];
        assert_eq!(f.sensor.as_deref(), Some("pitch_rate"));
        assert_eq!((f.fault_type.as_str(), f.t_on), ("bias", 6.0));
        assert_eq!(f.params, serde_json::json!({ "bias": 0.01 }));
        let at = |us: u64| Some(Instant::from_micros(us).as_secs_f64());
        assert_eq!(
            (f.t_detect, f.t_isolate, f.t_identify),
            (at(6_900_000), at(9_390_000), at(11_390_000))
        );
        let id = f.identified.as_ref().unwrap();
        assert_eq!(id.fault_type, "bias");
        assert!((id.value - 0.0103).abs() < 1e-6);
        assert_eq!(alarms.len(), 1);
        assert_eq!(alarms[0].sensor.as_deref(), Some("roll_rate"));
        // In JSON the entry names its sensor and no actuator.
        let json = serde_json::to_value(f).unwrap();
        assert_eq!(json["sensor"], "pitch_rate");
        assert!(json.get("actuator").is_none());
    }
}
