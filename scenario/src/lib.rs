//! The files a user writes, and what both sides of a session need from them.
//!
//! A scenario file names the FCC's rate, its FDD bank, the duration, the flight and the faults
//! to inject; both the aircraft's process (`ftc run`, `ftc hil`) and the flight computer's
//! (`fcc-hil`) read it. This crate owns what they share, and nothing of the simulated aircraft,
//! so the flight computer's process links no plant:
//!
//! - [`scenario`]: the scenario file, its loading and checking, the session overrides and the
//!   cycle clock both sides count in;
//! - [`architecture`]: the `[fcc]` table, which allocation and inner loop fly;
//! - [`fdd_file`]: the FDD configuration file and its translation into the firmware's
//!   [`fcc::fdd::FddConfig`];
//! - [`faults`], [`environment`], [`uncertainty`]: the vocabulary the scenario names (actuator
//!   and sensor faults, turbulence and gusts, parametric uncertainty); the host's plant owns how
//!   each is applied;
//! - [`assessment`]: what the FCC's outputs say about the scheduled faults (detection,
//!   isolation, identification, clearing, re-admission, false alarms), the `faults` and
//!   `false_alarms` of `summary.json`;
//! - [`limits`]: the ranges of a scenario's values and the bounds on its duration and lists;
//! - [`output`]: output directories and files, checked before a command's work starts;
//! - [`error`]: the error for bad input and its exit code.
//!
//! Guarantees: a loaded scenario has passed every check a run makes of its values; an error
//! names the file, and where in it, and what is wrong.

pub mod architecture;
pub mod assessment;
pub mod environment;
pub mod error;
mod fault_entry;
pub mod faults;
pub mod fdd_file;
pub mod limits;
pub mod output;
pub mod scenario;
pub mod sensor_assessment;
pub mod uncertainty;

pub use architecture::FccArchitecture;
pub use assessment::{FalseAlarm, FaultAssessment, FaultFindings, FaultSummary, IdentifiedSummary};
pub use environment::{DiscreteGust, Environment, TurbulenceSeverity};
pub use error::{InputError, EXIT_BAD_INPUT};
pub use faults::{
    ActuatorFault, ActuatorFaultKind, FaultError, OscillationMode, SensorChannel, SensorFault,
    SensorFaultKind,
};
pub use scenario::{
    cycle_time_s, cycles_of, default_plant_rate_hz, from_text, load, names_key, session_scenario,
    Initial, LoadedScenario, MissionStep, PilotSegment, Scenario, DEFAULT_WEIGHT_KG,
    LEAST_DEFAULT_PLANT_RATE_HZ,
};
pub use uncertainty::{AeroScale, Uncertainty};
