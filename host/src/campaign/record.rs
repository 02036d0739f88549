//! One run's result as a flat row: the drawn case, what the FDD made of the fault, false
//! alarms, deviations. The same row is a JSON file per finished run (what a resumed campaign
//! keeps) and a row of a shard's Parquet file.

use serde::{Deserialize, Serialize};

use crate::assessment::Summary;
use crate::campaign::draw::RunCase;
use crate::campaign::spec::DrawnKind;

/// One run's result.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunRecord {
    /// The run's index.
    pub run: u64,
    /// FNV-1a of the scenario file's text: a result is kept on resume only for the same text.
    pub scenario_hash: u64,
    /// Why the run could not be flown ("" when it was).
    pub error: String,
    /// The drawn case.
    pub case: RunCase,
    /// Simulated time (s).
    pub duration_s: f64,
    /// First indication after onset (s).
    pub t_detect: Option<f64>,
    /// Isolation (confirmation) after onset (s).
    pub t_isolate: Option<f64>,
    /// Identification (s).
    pub t_identify: Option<f64>,
    /// Identified type ("" when none).
    pub identified_type: String,
    /// Identified value (stuck position, rate, factor or amplitude).
    pub identified_value: Option<f64>,
    /// The fault's true parameter in the identified value's units.
    pub true_value: Option<f64>,
    /// Another input was isolated after the fault's onset.
    pub wrong_isolation: bool,
    /// False alarms before the fault's onset (or in the whole run without a fault).
    pub false_alarms: u32,
    /// Fault-free exposure (s): the whole run without a fault, the time before onset with one.
    pub exposure_s: f64,
    /// Largest deviations from the fault-free twin: bank, pitch, heading (deg), altitude (m),
    /// calibrated airspeed (m/s).
    pub deviation: [f64; 5],
    /// The flight left the envelope.
    pub loss_of_control: bool,
    /// Hash of the final state (hex).
    pub state_hash: String,
}

impl RunRecord {
    /// The record of a run that could not be flown.
    pub fn failed(case: RunCase, scenario_hash: u64, error: String) -> Self {
        Self {
            run: case.index as u64,
            scenario_hash,
            error,
            case,
            duration_s: 0.0,
            t_detect: None,
            t_isolate: None,
            t_identify: None,
            identified_type: String::new(),
            identified_value: None,
            true_value: None,
            wrong_isolation: false,
            false_alarms: 0,
            exposure_s: 0.0,
            deviation: [0.0; 5],
            loss_of_control: false,
            state_hash: String::new(),
        }
    }

    /// The record of a flown run; `true_value` is the fault's parameter as identification
    /// reports it (the jam position, the signed rate, the factor, the amplitude).
    pub fn flown(
        case: RunCase,
        scenario_hash: u64,
        summary: &Summary,
        true_value: Option<f64>,
    ) -> Self {
        let fault = summary.faults.first();
        let onset = case.fault.map(|f| f.onset_s);
        let before = |t: f64| onset.is_none_or(|onset| t < onset);
        let false_alarms = summary.false_alarms.iter().filter(|a| before(a.t)).count() as u32;
        let wrong_isolation = onset.is_some() && summary.false_alarms.iter().any(|a| !before(a.t));
        let d = summary.max_deviation;
        Self {
            run: case.index as u64,
            scenario_hash,
            error: String::new(),
            duration_s: summary.duration_s,
            t_detect: fault.and_then(|f| f.t_detect),
            t_isolate: fault.and_then(|f| f.t_isolate),
            t_identify: fault.and_then(|f| f.t_identify),
            identified_type: fault
                .and_then(|f| f.identified.as_ref())
                .map(|i| i.fault_type.clone())
                .unwrap_or_default(),
            identified_value: fault.and_then(|f| f.identified.as_ref()).map(|i| i.value),
            true_value,
            wrong_isolation,
            false_alarms,
            exposure_s: onset.unwrap_or(summary.duration_s).min(summary.duration_s),
            deviation: [
                d.bank_deg,
                d.pitch_deg,
                d.heading_deg,
                d.altitude_m,
                d.airspeed_mps,
            ],
            loss_of_control: summary.loss_of_control,
            state_hash: summary.state_hash.clone(),
            case,
        }
    }

    /// The fault kind, if the run has a fault.
    pub fn kind(&self) -> Option<DrawnKind> {
        self.case.fault.map(|f| f.kind)
    }

    /// The identification type that is right for the fault kind.
    pub fn expected_identification(kind: DrawnKind) -> &'static str {
        match kind {
            DrawnKind::StuckAt => "stuck",
            DrawnKind::Runaway => "runaway",
            DrawnKind::Oscillatory => "oscillatory",
            DrawnKind::LossOfEfficiency => "loss_of_efficiency",
        }
    }
}
