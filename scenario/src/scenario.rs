//! Scenario files (TOML): everything a closed-loop run is made of.
//!
//! ```toml
//! name = "cruise-stuck-aileron"
//! seed = 7
//! duration_s = 60.0
//! fcc_rate_hz = 100              # 50..400, default 100
//! # plant_rate_hz = 1000         # a whole multiple of the FCC rate; default the least one
//!                                # at or above 200 Hz (200 at 100 Hz)
//! # fdd = "fdd.toml"             # an FDD file, relative to this one; default: the standard bank
//!
//! # [fcc]                        # the FCC architecture (crate::architecture); default:
//! # allocation = "wls"           # redistributed | wls
//! # inner_loop = "ndi"           # ndi | indi | direct
//! # autothrottle = true          # false: the throttles follow the levers
//!
//! [initial]
//! altitude_m = 10000.0
//! airspeed_mps = 240.0           # true airspeed
//! heading_deg = 0.0
//! weight_kg = 288773.0           # default: the heavier tabulated weight
//! flaps_deg = 0.0
//!
//! [environment]
//! turbulence = "moderate"        # none | light | moderate | severe
//! wind_ned_mps = [0.0, 5.0, 0.0]
//! temperature_offset_k = 0.0
//! # [[environment.gusts]] t_start_s = 20.0, half_length_m = 60.0, amplitude_mps = [0, 0, 8]
//!
//! [[mission]]                    # autopilot targets from t_s on (all optional)
//! t_s = 0.0
//! heading_deg = 0.0
//! altitude_m = 10000.0
//! airspeed_mps = 150.0           # calibrated airspeed for the autothrottle
//!
//! [[mission]]
//! t_s = 20.0
//! heading_deg = 30.0
//!
//! [[pilot]]                      # scripted pilot input over [t_s, t_end_s)
//! t_s = 5.0
//! t_end_s = 8.0
//! stick_roll = 0.5               # sidestick roll -1..1 (flies in manual lateral mode)
//!
//! [uncertainty]                  # the simulated aircraft only; the FCC's models stay nominal
//! mass_scale = 1.03              # true mass = weight_kg × mass_scale
//! cg_shift_m = -0.4              # centre of gravity, forward positive (body x)
//! inertia_scale = [1.1, 0.95, 1.0]  # Ixx, Iyy, Izz (Ixz by the root of Ixx's and Izz's)
//! actuator_tau_scale = 1.2       # every surface actuator's τ
//! aero_scale = { cm_alpha = 0.9, cl_p = 1.1, cn_beta = 0.85, control_effectiveness = 0.95 }
//!
//! [[actuator_fault]]
//! input = "aileron_inner_left"
//! kind = "stuck_at"              # stuck_current | stuck_at | runaway | loss_of_efficiency |
//! position = 0.07                # oscillatory | disconnected | flame_out | throttle_stuck
//! t_on_s = 30.0
//! t_off_s = 45.0
//! ```
//!
//! Angles in the actuator and sensor faults are radians (as the plant and the FCC use them);
//! the initial condition and mission use degrees where the key says `_deg`. Unknown keys,
//! unknown input names, missing keys, and negative or inverted times are errors that name what
//! is wrong and where.
//!
//! A session may run a scenario at another rate or for another duration
//! ([`session_scenario`]); both sides count its cycles ([`cycles_of`]) and their times
//! ([`cycle_time_s`]) the same way.

use std::path::{Path, PathBuf};

use fcc::control::autopilot::{
    LateralMode, LongitudinalMode, ModeSelection, PilotInputs, ThrustMode,
};
use fcc::fdd::FddConfig;
use fcc::{FccConfig, FccConfigError};
use serde::{Deserialize, Serialize};

use crate::architecture::FccArchitecture;
use crate::environment::Environment;
use crate::error::InputError;
use crate::faults::{ActuatorFault, SensorFault};
use crate::limits;
use crate::uncertainty::Uncertainty;

/// The initial, trimmed flight condition.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Initial {
    /// Altitude (m).
    pub altitude_m: f64,
    /// True airspeed (m/s).
    pub airspeed_mps: f64,
    /// True heading (deg).
    #[serde(default)]
    pub heading_deg: f64,
    /// Mass (kg).
    #[serde(default = "default_weight")]
    pub weight_kg: f64,
    /// Flap angle (deg).
    #[serde(default)]
    pub flaps_deg: f64,
}

/// The mass a file that names none flies at: the heavier tabulated weight of the aircraft data
/// (kg, 636,636 lbf; `host/data/b747.toml`, whose heaviest mass point a test of the host's
/// plant holds this to).
pub const DEFAULT_WEIGHT_KG: f64 = 288_773.0;

fn default_weight() -> f64 {
    DEFAULT_WEIGHT_KG
}

/// Autopilot targets from `t_s` on; an absent target leaves that axis as it was.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MissionStep {
    /// When the targets take effect (s).
    pub t_s: f64,
    /// Heading hold target (deg); absent: unchanged.
    pub heading_deg: Option<f64>,
    /// Altitude hold target (m).
    pub altitude_m: Option<f64>,
    /// Autothrottle calibrated airspeed target (m/s).
    pub airspeed_mps: Option<f64>,
    /// Lateral axis to manual (rate command, bank hold) from `t_s`.
    #[serde(default)]
    pub manual_lateral: bool,
    /// Longitudinal axis to manual (rate command, attitude hold) from `t_s`.
    #[serde(default)]
    pub manual_longitudinal: bool,
}

/// A scripted pilot input held over `[t_s, t_end_s)`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PilotSegment {
    /// Start (s).
    pub t_s: f64,
    /// End (s).
    pub t_end_s: f64,
    /// Sidestick roll, −1..1.
    #[serde(default)]
    pub stick_roll: f64,
    /// Sidestick pitch, −1..1.
    #[serde(default)]
    pub stick_pitch: f64,
    /// Pedals, −1..1.
    #[serde(default)]
    pub pedals: f64,
}

/// A scenario file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// A name for logs and summaries.
    pub name: String,
    /// Seed of every random process.
    pub seed: u64,
    /// Simulated time (s), at most [`limits::MAX_DURATION_S`] unless `max_duration_s` raises it.
    pub duration_s: f64,
    /// The longest `duration_s` this file accepts (s); absent: [`limits::MAX_DURATION_S`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_duration_s: Option<f64>,
    /// FCC rate (Hz).
    #[serde(default = "default_fcc_rate")]
    pub fcc_rate_hz: u32,
    /// Plant integration rate (Hz).
    #[serde(default = "default_plant_rate")]
    pub plant_rate_hz: f64,
    /// FDD configuration file, relative to the scenario file.
    #[serde(default)]
    pub fdd: Option<PathBuf>,
    /// The FCC architecture; absent: the redistributed pseudo-inverse and NDI.
    #[serde(default, skip_serializing_if = "FccArchitecture::is_default")]
    pub fcc: FccArchitecture,
    /// Initial condition.
    pub initial: Initial,
    /// Environment.
    #[serde(default)]
    pub environment: Environment,
    /// Autopilot targets.
    #[serde(default)]
    pub mission: Vec<MissionStep>,
    /// Scripted pilot inputs.
    #[serde(default)]
    pub pilot: Vec<PilotSegment>,
    /// Actuator faults.
    #[serde(default)]
    pub actuator_fault: Vec<ActuatorFault>,
    /// Sensor faults.
    #[serde(default)]
    pub sensor_fault: Vec<SensorFault>,
    /// Parametric uncertainty of the simulated aircraft; absent: the nominal data.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub uncertainty: Option<Uncertainty>,
    /// Where the scenario was read from (its file, or the origin given with its text), for
    /// the errors of what is built from it later; not part of the file.
    #[serde(skip)]
    pub origin: String,
}

fn default_fcc_rate() -> u32 {
    100
}

fn default_plant_rate() -> f64 {
    default_plant_rate_hz(default_fcc_rate())
}

/// The least plant rate a file that names none gets: at 200 Hz the plant reads, every 10 ms,
/// as at 1 kHz to within a tenth of each sensor's noise, through a 15 m gust and control
/// doublets (docs/plant.md, "The plant rate"), for a fifth of the cost.
pub const LEAST_DEFAULT_PLANT_RATE_HZ: u32 = 200;

/// The plant rate of a file at `fcc_rate_hz` that names none: the smallest whole multiple of
/// the FCC rate at or above [`LEAST_DEFAULT_PLANT_RATE_HZ`] (200 Hz at 50, 100 and 200 Hz,
/// 300 Hz at 150 Hz, the FCC's own rate from there up).
pub fn default_plant_rate_hz(fcc_rate_hz: u32) -> f64 {
    let rate = fcc_rate_hz.max(1);
    f64::from(
        LEAST_DEFAULT_PLANT_RATE_HZ
            .div_ceil(rate)
            .saturating_mul(rate),
    )
}

/// Whether the TOML `text` (already parsed once) sets `key` at its top level.
pub fn names_key(text: &str, key: &str) -> bool {
    text.parse::<toml::Table>()
        .is_ok_and(|table| table.contains_key(key))
}

/// A scenario with its FDD configuration resolved.
#[derive(Clone, Debug, PartialEq)]
pub struct LoadedScenario {
    /// The scenario as written.
    pub scenario: Scenario,
    /// The FDD bank the FCC runs.
    pub fdd: FddConfig,
}

impl LoadedScenario {
    /// The FCC's configuration: the standard one at the scenario's rate, with its FDD bank and
    /// architecture.
    pub fn fcc_config(&self) -> FccConfig {
        let mut config = FccConfig::standard(self.scenario.fcc_rate_hz);
        config.fdd = self.fdd.clone();
        self.scenario.fcc.apply(&mut config);
        config
    }

    /// The FCC's refusal of [`LoadedScenario::fcc_config`], as an error in the user's input.
    pub fn fcc_refused(&self, error: FccConfigError) -> InputError {
        InputError::new(format!(
            "{}: FCC configuration: {error:?}",
            self.scenario.origin()
        ))
    }
}

impl Scenario {
    /// Parses a scenario's text; `origin` names it in errors.
    pub fn parse(text: &str, origin: &str) -> Result<Scenario, InputError> {
        let mut scenario: Scenario =
            toml::from_str(text).map_err(|e| InputError::new(format!("{origin}: {e}")))?;
        if !names_key(text, "plant_rate_hz") {
            scenario.plant_rate_hz = default_plant_rate_hz(scenario.fcc_rate_hz);
        }
        scenario.origin = origin.to_string();
        scenario.check(origin)?;
        Ok(scenario)
    }

    /// Checks values that parse but cannot run.
    pub fn check(&self, origin: &str) -> Result<(), InputError> {
        let bad = |what: String| Err(InputError::new(format!("{origin}: {what}")));
        if !(self.duration_s.is_finite() && self.duration_s > 0.0) {
            return bad(format!("duration_s = {} must be positive", self.duration_s));
        }
        let refused = |what: String| InputError::new(format!("{origin}: {what}"));
        limits::check_sizes(self).map_err(refused)?;
        limits::check_initial(&self.initial).map_err(refused)?;
        limits::check_environment(&self.environment).map_err(refused)?;
        if !(fcc::MIN_RATE_HZ..=fcc::MAX_RATE_HZ).contains(&self.fcc_rate_hz) {
            return bad(format!(
                "fcc_rate_hz = {} must be between {} and {}",
                self.fcc_rate_hz,
                fcc::MIN_RATE_HZ,
                fcc::MAX_RATE_HZ
            ));
        }
        let ratio = self.plant_rate_hz / f64::from(self.fcc_rate_hz);
        if !(ratio >= 1.0 && (ratio - ratio.round()).abs() < 1e-9) {
            return bad(format!(
                "plant_rate_hz = {} must be a whole multiple of fcc_rate_hz = {}",
                self.plant_rate_hz, self.fcc_rate_hz
            ));
        }
        for (k, step) in self.mission.iter().enumerate() {
            limits::check_mission_step(k + 1, step).map_err(refused)?;
            if !(step.t_s.is_finite() && step.t_s >= 0.0) {
                return bad(format!(
                    "mission {}: t_s = {} must be non-negative",
                    k + 1,
                    step.t_s
                ));
            }
            if k > 0 && step.t_s < self.mission[k - 1].t_s {
                return bad(format!(
                    "mission {}: t_s = {} is before the previous step",
                    k + 1,
                    step.t_s
                ));
            }
        }
        for (k, segment) in self.pilot.iter().enumerate() {
            if !(segment.t_s.is_finite() && segment.t_s >= 0.0 && segment.t_end_s > segment.t_s) {
                return bad(format!(
                    "pilot {}: needs 0 <= t_s < t_end_s (got {} .. {})",
                    k + 1,
                    segment.t_s,
                    segment.t_end_s
                ));
            }
            for (name, v) in [
                ("stick_roll", segment.stick_roll),
                ("stick_pitch", segment.stick_pitch),
                ("pedals", segment.pedals),
            ] {
                if !(-1.0..=1.0).contains(&v) {
                    return bad(format!(
                        "pilot {}: {name} = {v} must be within -1..1",
                        k + 1
                    ));
                }
            }
        }
        for (k, fault) in self.actuator_fault.iter().enumerate() {
            fault.check(k, self.plant_rate_hz).map_err(|e| {
                InputError::new(format!(
                    "{origin}: actuator_fault {} ({}): {e}",
                    k + 1,
                    fault.input.name()
                ))
            })?;
        }
        if let Some(uncertainty) = &self.uncertainty {
            uncertainty
                .check()
                .map_err(|e| InputError::new(format!("{origin}: uncertainty: {e}")))?;
        }
        for (k, fault) in self.sensor_fault.iter().enumerate() {
            fault
                .check(k)
                .map_err(|e| InputError::new(format!("{origin}: sensor_fault {}: {e}", k + 1)))?;
        }
        Ok(())
    }

    /// Where the scenario came from, for errors: its file, or its name if it was built in code.
    pub fn origin(&self) -> &str {
        if self.origin.is_empty() {
            &self.name
        } else {
            &self.origin
        }
    }

    /// The FCC period (s).
    pub fn fcc_period_s(&self) -> f64 {
        1.0 / f64::from(self.fcc_rate_hz)
    }

    /// The modes and targets in force at `t_s`, starting from `initial`.
    pub fn modes_at(&self, t_s: f64, initial: ModeSelection) -> ModeSelection {
        let mut modes = initial;
        for step in self.mission.iter().filter(|s| s.t_s <= t_s) {
            if let Some(heading) = step.heading_deg {
                modes.lateral = LateralMode::HeadingHold {
                    heading_rad: heading.to_radians().rem_euclid(std::f64::consts::TAU) as f32,
                };
            }
            if step.manual_lateral {
                modes.lateral = LateralMode::RateCommandBankHold;
            }
            if let Some(altitude) = step.altitude_m {
                modes.longitudinal = LongitudinalMode::AltitudeHold {
                    altitude_m: altitude as f32,
                };
            }
            if step.manual_longitudinal {
                modes.longitudinal = LongitudinalMode::RateCommandAttitudeHold;
            }
            if let Some(airspeed) = step.airspeed_mps {
                modes.thrust = ThrustMode::AirspeedHold {
                    airspeed_mps: airspeed as f32,
                };
            }
        }
        modes
    }

    /// The scripted pilot input at `t_s` (the throttle levers at `levers`).
    pub fn pilot_at(&self, t_s: f64, levers: [f32; 2]) -> PilotInputs {
        let mut pilot = PilotInputs {
            throttle_levers: levers,
            ..PilotInputs::default()
        };
        for segment in self
            .pilot
            .iter()
            .filter(|s| s.t_s <= t_s && t_s < s.t_end_s)
        {
            pilot.stick_roll = segment.stick_roll as f32;
            pilot.stick_pitch = segment.stick_pitch as f32;
            pilot.pedals = segment.pedals as f32;
        }
        pilot
    }
}

/// Reads a scenario file and the FDD file it names.
pub fn load(path: &Path) -> Result<LoadedScenario, InputError> {
    let origin = path.display().to_string();
    let text = std::fs::read_to_string(path)
        .map_err(|e| InputError::new(format!("{origin}: cannot read: {e}")))?;
    let scenario = Scenario::parse(&text, &origin)?;
    let fdd = match &scenario.fdd {
        Some(file) => {
            let resolved = path.parent().unwrap_or(Path::new(".")).join(file);
            crate::fdd_file::load(&resolved)?
        }
        None => FddConfig::standard(scenario.fcc_period_s() as f32),
    };
    if (f64::from(fdd.ts_s) - scenario.fcc_period_s()).abs() > 1e-7 {
        return Err(InputError::new(format!(
            "{origin}: the FDD file's ts_s = {} does not match fcc_rate_hz = {}",
            fdd.ts_s, scenario.fcc_rate_hz
        )));
    }
    Ok(LoadedScenario { scenario, fdd })
}

/// A scenario from its text, with the standard FDD bank (for built-in scenarios and tests).
pub fn from_text(text: &str, origin: &str) -> Result<LoadedScenario, InputError> {
    let scenario = Scenario::parse(text, origin)?;
    if scenario.fdd.is_some() {
        return Err(InputError::new(format!(
            "{origin}: a scenario given as text cannot name an FDD file"
        )));
    }
    let fdd = FddConfig::standard(scenario.fcc_period_s() as f32);
    Ok(LoadedScenario { scenario, fdd })
}

/// The scenario as a session runs it: at `rate_hz` if given (the plant rate becomes the
/// smallest whole multiple of it at or above the scenario's, and the standard FDD bank is
/// re-designed for the new sample time), for `duration_s` if given, with the FDD file `fdd`
/// if given.
pub fn session_scenario(
    loaded: &LoadedScenario,
    rate_hz: Option<u32>,
    duration_s: Option<f64>,
    fdd: Option<&PathBuf>,
) -> Result<LoadedScenario, InputError> {
    let mut out = loaded.clone();
    let origin = out.scenario.origin().to_string();
    if let Some(rate) = rate_hz.filter(|&r| r != out.scenario.fcc_rate_hz) {
        if out.scenario.fdd.is_some() && fdd.is_none() {
            return Err(InputError::new(format!(
                "{origin}: the scenario's FDD file is designed for {} Hz; give --fdd for {rate} Hz",
                out.scenario.fcc_rate_hz
            )));
        }
        let scenario = &mut out.scenario;
        scenario.fcc_rate_hz = rate;
        let multiple = (scenario.plant_rate_hz / f64::from(rate.max(1)))
            .ceil()
            .max(1.0);
        scenario.plant_rate_hz = multiple * f64::from(rate);
        out.fdd = FddConfig::standard(scenario.fcc_period_s() as f32);
    }
    if let Some(duration) = duration_s {
        out.scenario.duration_s = duration;
    }
    if let Some(path) = fdd {
        out.fdd = crate::fdd_file::load(path)?;
    }
    out.scenario.check(&origin)?;
    if (f64::from(out.fdd.ts_s) - out.scenario.fcc_period_s()).abs() > 1e-7 {
        return Err(InputError::new(format!(
            "{origin}: the FDD configuration's ts_s = {} does not match {} Hz",
            out.fdd.ts_s, out.scenario.fcc_rate_hz
        )));
    }
    Ok(out)
}

/// Cycles a run of `loaded` flies: its duration in whole FCC periods.
pub fn cycles_of(loaded: &LoadedScenario) -> u64 {
    (loaded.scenario.duration_s / loaded.scenario.fcc_period_s()).round() as u64
}

/// The time of cycle `k` of `scenario` as the plant counts it: whole plant steps times the
/// plant step, so that a side without the plant (`fcc-hil`) reports the times `ftc run` does
/// to the bit.
pub fn cycle_time_s(scenario: &Scenario, k: u64) -> f64 {
    let step_s = 1.0 / scenario.plant_rate_hz;
    let steps_per_cycle = libm::round(scenario.fcc_period_s() / step_s).max(0.0) as u64;
    k.saturating_mul(steps_per_cycle) as f64 * step_s
}

#[cfg(test)]
mod tests {
    use super::*;

    fn with_rates(rates: &str) -> Result<Scenario, InputError> {
        let text = format!(
            "name = \"rates\"\nseed = 1\nduration_s = 1.0\n{rates}\n\
             [initial]\naltitude_m = 3000.0\nairspeed_mps = 150.0\n"
        );
        Scenario::parse(&text, "rates.toml")
    }

    #[test]
    fn a_file_without_a_plant_rate_gets_the_least_multiple_of_its_fcc_rate_from_200_hz() {
        for (fcc, plant) in [
            (50, 200.0),
            (100, 200.0),
            (150, 300.0),
            (200, 200.0),
            (250, 250.0),
            (300, 300.0),
            (400, 400.0),
        ] {
            let scenario = with_rates(&format!("fcc_rate_hz = {fcc}")).expect("parses");
            assert_eq!(scenario.plant_rate_hz, plant, "at {fcc} Hz");
        }
        assert_eq!(with_rates("").expect("parses").plant_rate_hz, 200.0);
        // A rate the file names is kept, and a bad one is still refused.
        let named = with_rates("fcc_rate_hz = 200\nplant_rate_hz = 1000").expect("parses");
        assert_eq!(named.plant_rate_hz, 1000.0);
        let refused = with_rates("plant_rate_hz = 450").expect_err("450 Hz is not 100 Hz's");
        assert!(
            refused.to_string().contains("plant_rate_hz = 450"),
            "{refused}"
        );
    }

    #[test]
    fn a_cycle_is_a_whole_number_of_plant_steps() {
        let scenario = with_rates("fcc_rate_hz = 120\nplant_rate_hz = 1200").expect("parses");
        let step_s: f64 = 1.0 / 1200.0;
        assert_eq!(cycle_time_s(&scenario, 0), 0.0);
        assert_eq!(
            cycle_time_s(&scenario, 3).to_bits(),
            (30.0 * step_s).to_bits()
        );
        let loaded = LoadedScenario {
            fdd: FddConfig::standard(scenario.fcc_period_s() as f32),
            scenario,
        };
        assert_eq!(cycles_of(&loaded), 120);
    }

    #[test]
    fn a_session_at_another_rate_gets_a_multiple_plant_rate_and_a_bank_for_it() {
        let scenario = with_rates("fcc_rate_hz = 100\nplant_rate_hz = 1000").expect("parses");
        let loaded = LoadedScenario {
            fdd: FddConfig::standard(scenario.fcc_period_s() as f32),
            scenario,
        };
        let session = session_scenario(&loaded, Some(150), Some(2.0), None).expect("runs");
        assert_eq!(session.scenario.fcc_rate_hz, 150);
        assert_eq!(session.scenario.plant_rate_hz, 1050.0);
        assert_eq!(session.scenario.duration_s, 2.0);
        assert_eq!(session.fdd, FddConfig::standard((1.0_f64 / 150.0) as f32));
        let mut with_file = loaded.clone();
        with_file.scenario.fdd = Some(PathBuf::from("fdd.toml"));
        let refused = session_scenario(&with_file, Some(150), None, None).expect_err("no --fdd");
        assert!(
            refused.to_string().contains("give --fdd for 150 Hz"),
            "{refused}"
        );
    }
}

#[cfg(test)]
mod architecture_tests {
    use super::*;
    use fcc::control::distribution::Allocator;

    fn with(table: &str) -> Result<Scenario, InputError> {
        let text = format!(
            "name = \"arch\"\nseed = 1\nduration_s = 1.0\n{table}\n\
             [initial]\naltitude_m = 3000.0\nairspeed_mps = 150.0\n"
        );
        Scenario::parse(&text, "arch.toml")
    }

    #[test]
    fn the_fcc_table_reaches_the_fcc_configuration_and_absent_keeps_todays() {
        let loaded = |scenario: Scenario| LoadedScenario {
            fdd: FddConfig::standard(scenario.fcc_period_s() as f32),
            scenario,
        };
        let Ok(plain) = with("") else {
            panic!("a plain file was refused");
        };
        assert_eq!(loaded(plain).fcc_config(), FccConfig::standard(100));
        let Ok(wls) = with("[fcc]\nallocation = \"wls\"\ninner_loop = \"ndi\"") else {
            panic!("[fcc] was refused");
        };
        assert_eq!(loaded(wls).fcc_config().allocation, Allocator::Wls);
    }

    #[test]
    fn a_bad_fcc_table_names_the_file_the_key_and_the_names_accepted() {
        let Err(e) = with("[fcc]\nallocation = \"pseudo\"") else {
            panic!("an unknown allocation was accepted");
        };
        let e = e.to_string();
        assert!(e.starts_with("arch.toml"), "{e}");
        assert!(
            e.contains("unknown variant `pseudo`, expected `redistributed` or `wls`"),
            "{e}"
        );
        assert!(e.contains("allocation = \"pseudo\""), "{e}");
        let Err(e) = with("[fcc]\nrate = 5") else {
            panic!("an unknown key was accepted");
        };
        assert!(e.to_string().contains("unknown field `rate`"), "{e}");
    }
}
