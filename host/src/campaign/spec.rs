//! The campaign file (TOML): the flight, fault and uncertainty spaces a campaign draws from
//! (drawn in [`super::draw`]), checked.
//!
//! ```toml
//! name = "envelope"
//! seed = 1
//! runs = 1000
//! duration_s = 3.0
//! # fcc_rate_hz = 100 ; plant_rate_hz = 1000 (default: as a scenario's, 200 at 100 Hz) ; fdd = "fdd.toml" (relative to this file)
//! fault_free_fraction = 0.2      # share of runs without a fault (false alarms)
//! reference = true               # fly each faulty run's fault-free twin (deviations)
//!
//! # [fcc]                        # the FCC architecture of every run, as in a scenario file
//! # allocation = "wls"           # default: redistributed, with inner_loop = "ndi"
//! # [[compare]]                  # or: fly every draw with each of 2..8 architectures, into
//! # allocation = "redistributed" # DIR/<label>/, with DIR/comparison.md and .json
//! # [[compare]]
//! # allocation = "wls"
//! # inner_loop = "indi"
//!
//! [flight]                       # every range is [low, high], drawn uniformly
//! altitude_m = [3000.0, 11000.0]
//! airspeed_mps = [190.0, 250.0]  # true airspeed
//! weight_kg = [262000.0, 282000.0]
//! heading_deg = [0.0, 360.0]
//! flaps_deg = [0.0, 0.0]
//! temperature_offset_k = [-10.0, 10.0]
//! turbulence = ["none", "light", "moderate"]   # one drawn per run
//!
//! [fault]
//! inputs = ["aileron_inner_left", "rudder"]     # default: every surface
//! kinds = ["stuck_at", "runaway", "oscillatory", "loss_of_efficiency"]
//! onset_s = [0.5, 1.5]
//! [fault.size]                   # surfaces: rad, rad/s, rad, lost fraction
//! stuck_at = [0.002, 0.06]       # jam offset from the trimmed position
//! runaway = [0.002, 0.05]
//! oscillatory = [0.001, 0.03]    # amplitude (liquid: added to the position)
//! loss_of_efficiency = [0.1, 0.9]
//! oscillation_hz = [0.5, 3.0]
//! # [fault.throttle_size] the same keys in N1 fraction, needed when a throttle is listed
//!
//! [uncertainty]                  # each factor drawn independently
//! mass_scale = [0.99, 1.01]
//! cg_shift_m = [-0.5, 0.5]
//! inertia_scale = [0.9, 1.1]
//! aero_scale = [0.9, 1.1]
//! actuator_tau_scale = [0.8, 1.25]
//! ```
//!
//! Run `i` draws everything from its own stream `(seed, i)`, so it does not depend on which
//! other runs exist, on the order runs are flown in, on threads or on shards. Its scenario is an
//! ordinary scenario file ([`ftc_scenario::Scenario`]); the campaign flies the text it
//! writes to `runs/NNNNN.toml`, so `ftc run` on that file flies the same run.

use std::path::PathBuf;

use fcc::inputs::{Input, InputKind};
use ftc_scenario::error::InputError;
use ftc_scenario::{Environment, FccArchitecture, Initial, Scenario, TurbulenceSeverity};
use serde::{Deserialize, Serialize};

/// A closed interval `[low, high]`, drawn uniformly.
pub type Range = [f64; 2];

/// Flight conditions across the envelope.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FlightSpace {
    /// Altitude (m).
    pub altitude_m: Range,
    /// True airspeed (m/s).
    pub airspeed_mps: Range,
    /// Nominal mass (kg).
    #[serde(default = "default_weight")]
    pub weight_kg: Range,
    /// Heading (deg).
    #[serde(default)]
    pub heading_deg: Range,
    /// Flaps (deg).
    #[serde(default)]
    pub flaps_deg: Range,
    /// ISA temperature offset (K).
    #[serde(default)]
    pub temperature_offset_k: Range,
    /// Turbulence severities, one drawn per run.
    #[serde(default = "default_turbulence")]
    pub turbulence: Vec<TurbulenceSeverity>,
}

fn default_weight() -> Range {
    [ftc_scenario::DEFAULT_WEIGHT_KG; 2]
}

fn default_turbulence() -> Vec<TurbulenceSeverity> {
    vec![TurbulenceSeverity::None]
}

/// The fault kinds a campaign draws (their size units are those of [`FaultSizes`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DrawnKind {
    /// Jammed at an offset from the trimmed position.
    StuckAt,
    /// Runaway at a rate.
    Runaway,
    /// Liquid oscillatory failure of an amplitude.
    Oscillatory,
    /// Loss of a fraction of the effectiveness.
    LossOfEfficiency,
}

impl DrawnKind {
    /// Every kind.
    pub const ALL: [DrawnKind; 4] = [
        DrawnKind::StuckAt,
        DrawnKind::Runaway,
        DrawnKind::Oscillatory,
        DrawnKind::LossOfEfficiency,
    ];

    /// The name in files.
    pub fn name(self) -> &'static str {
        match self {
            DrawnKind::StuckAt => "stuck_at",
            DrawnKind::Runaway => "runaway",
            DrawnKind::Oscillatory => "oscillatory",
            DrawnKind::LossOfEfficiency => "loss_of_efficiency",
        }
    }

    /// The kind of `name`.
    pub fn from_name(name: &str) -> Option<DrawnKind> {
        Self::ALL.into_iter().find(|k| k.name() == name)
    }

    /// What the size measures.
    pub fn size_unit(self) -> &'static str {
        match self {
            DrawnKind::StuckAt => "offset (rad)",
            DrawnKind::Runaway => "rate (rad/s)",
            DrawnKind::Oscillatory => "amplitude (rad)",
            DrawnKind::LossOfEfficiency => "lost fraction",
        }
    }
}

/// Fault size ranges per kind.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FaultSizes {
    /// Jam offset from the trimmed position.
    #[serde(default)]
    pub stuck_at: Option<Range>,
    /// Runaway rate magnitude.
    #[serde(default)]
    pub runaway: Option<Range>,
    /// Oscillation amplitude.
    #[serde(default)]
    pub oscillatory: Option<Range>,
    /// Lost fraction of effectiveness (1 − factor).
    #[serde(default)]
    pub loss_of_efficiency: Option<Range>,
    /// Oscillation frequency (Hz).
    #[serde(default = "default_oscillation_hz")]
    pub oscillation_hz: Range,
}

fn default_oscillation_hz() -> Range {
    [1.0, 1.0]
}

impl FaultSizes {
    /// The size range of `kind`.
    pub fn of(&self, kind: DrawnKind) -> Option<Range> {
        match kind {
            DrawnKind::StuckAt => self.stuck_at,
            DrawnKind::Runaway => self.runaway,
            DrawnKind::Oscillatory => self.oscillatory,
            DrawnKind::LossOfEfficiency => self.loss_of_efficiency,
        }
    }
}

/// The faults a campaign draws.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FaultSpace {
    /// Inputs that may fail; default: every surface.
    #[serde(default = "default_inputs", with = "inputs_by_name")]
    pub inputs: Vec<Input>,
    /// Fault kinds.
    pub kinds: Vec<DrawnKind>,
    /// Onset time (s).
    pub onset_s: Range,
    /// Surface fault sizes.
    pub size: FaultSizes,
    /// Throttle fault sizes (N1 fraction).
    #[serde(default)]
    pub throttle_size: Option<FaultSizes>,
}

fn default_inputs() -> Vec<Input> {
    Input::ALL
        .into_iter()
        .filter(|i| i.kind() != InputKind::Throttle)
        .collect()
}

mod inputs_by_name {
    use fcc::inputs::Input;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    pub fn serialize<S: Serializer>(inputs: &[Input], s: S) -> Result<S::Ok, S::Error> {
        inputs
            .iter()
            .map(|i| i.name())
            .collect::<Vec<_>>()
            .serialize(s)
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<Input>, D::Error> {
        let names = Vec::<String>::deserialize(d)?;
        names
            .iter()
            .map(|n| {
                Input::from_name(n)
                    .ok_or_else(|| serde::de::Error::custom(format!("unknown input name `{n}`")))
            })
            .collect()
    }
}

/// The uncertainty box; an absent range is the nominal value.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct UncertaintySpace {
    /// True mass over nominal.
    #[serde(default)]
    pub mass_scale: Option<Range>,
    /// Centre of gravity shift, forward positive (m).
    #[serde(default)]
    pub cg_shift_m: Option<Range>,
    /// Each of Ixx, Iyy, Izz, independently.
    #[serde(default)]
    pub inertia_scale: Option<Range>,
    /// Each named derivative of [`AeroScale`], independently.
    #[serde(default)]
    pub aero_scale: Option<Range>,
    /// Every surface actuator's τ.
    #[serde(default)]
    pub actuator_tau_scale: Option<Range>,
}

/// One clearance case: a fault of fixed size whose worst case over the box is searched.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ClearanceCase {
    /// The failing input.
    #[serde(with = "crate::campaign::spec::input_by_name")]
    pub input: Input,
    /// The fault kind.
    pub kind: DrawnKind,
    /// Its size (units of [`FaultSizes`]).
    pub size: f64,
    /// Onset (s).
    pub onset_s: f64,
}

pub(crate) mod input_by_name {
    use fcc::inputs::Input;
    use serde::{Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(input: &Input, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(input.name())
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Input, D::Error> {
        let name = String::deserialize(d)?;
        Input::from_name(&name)
            .ok_or_else(|| serde::de::Error::custom(format!("unknown input name `{name}`")))
    }
}

/// Clearance settings.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ClearanceSpec {
    /// The cases; default: each (input, kind) of `[fault]` at the top of its size range.
    #[serde(default)]
    pub case: Vec<ClearanceCase>,
}

/// A campaign file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CampaignFile {
    /// A name (runs are named after it).
    pub name: String,
    /// Seed of every draw.
    pub seed: u64,
    /// Number of runs.
    pub runs: usize,
    /// Simulated time of each run (s), at most [`ftc_scenario::limits::MAX_DURATION_S`] unless
    /// `max_duration_s` raises it.
    pub duration_s: f64,
    /// The limit on `duration_s`, raised deliberately (s); it goes into every drawn scenario.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_duration_s: Option<f64>,
    /// FCC rate (Hz).
    #[serde(default = "default_fcc_rate")]
    pub fcc_rate_hz: u32,
    /// Plant rate (Hz).
    #[serde(default = "default_plant_rate")]
    pub plant_rate_hz: f64,
    /// FDD file, relative to the campaign file.
    #[serde(default)]
    pub fdd: Option<PathBuf>,
    /// The FCC architecture every run flies (`[fcc]`, as in a scenario file).
    #[serde(default, skip_serializing_if = "FccArchitecture::is_default")]
    pub fcc: FccArchitecture,
    /// Architectures to compare (`[[compare]]`, each an `[fcc]` table): every draw is flown
    /// with each ([`super::compare`]); empty: the one of `fcc`.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub compare: Vec<FccArchitecture>,
    /// Share of runs without a fault.
    #[serde(default)]
    pub fault_free_fraction: f64,
    /// Fly each faulty run's fault-free twin to measure the deviations.
    #[serde(default = "default_reference")]
    pub reference: bool,
    /// Flight conditions.
    pub flight: FlightSpace,
    /// Faults.
    pub fault: FaultSpace,
    /// Parametric uncertainty.
    #[serde(default)]
    pub uncertainty: UncertaintySpace,
    /// Clearance cases.
    #[serde(default)]
    pub clearance: ClearanceSpec,
}

fn default_fcc_rate() -> u32 {
    100
}

fn default_plant_rate() -> f64 {
    ftc_scenario::default_plant_rate_hz(default_fcc_rate())
}

fn default_reference() -> bool {
    true
}

impl CampaignFile {
    /// Checks values that parse but cannot run, naming the key.
    pub fn check(&self, origin: &str) -> Result<(), InputError> {
        let bad = |what: String| Err(InputError::new(format!("{origin}: {what}")));
        if self.name.is_empty()
            || !self
                .name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || "-_".contains(c))
        {
            return bad(format!(
                "name = {:?} must be non-empty letters, digits, '-' or '_'",
                self.name
            ));
        }
        if self.runs == 0 || self.runs > 99_999 {
            return bad(format!("runs = {} must be between 1 and 99999", self.runs));
        }
        if !(self.duration_s.is_finite() && self.duration_s > 0.0) {
            return bad(format!("duration_s = {} must be positive", self.duration_s));
        }
        if !(0.0..=1.0).contains(&self.fault_free_fraction) {
            return bad(format!(
                "fault_free_fraction = {} must be within 0..1",
                self.fault_free_fraction
            ));
        }
        let range = |name: &str, r: Range| -> Result<(), InputError> {
            if r[0].is_finite() && r[1].is_finite() && r[0] <= r[1] {
                Ok(())
            } else {
                Err(InputError::new(format!(
                    "{origin}: {name} = [{}, {}] must be finite with low <= high",
                    r[0], r[1]
                )))
            }
        };
        let fl = &self.flight;
        range("flight.altitude_m", fl.altitude_m)?;
        range("flight.airspeed_mps", fl.airspeed_mps)?;
        range("flight.weight_kg", fl.weight_kg)?;
        range("flight.heading_deg", fl.heading_deg)?;
        range("flight.flaps_deg", fl.flaps_deg)?;
        range("flight.temperature_offset_k", fl.temperature_offset_k)?;
        if fl.turbulence.is_empty() {
            return bad("flight.turbulence must name at least one severity".into());
        }
        let un = &self.uncertainty;
        for (name, r) in [
            ("uncertainty.mass_scale", un.mass_scale),
            ("uncertainty.inertia_scale", un.inertia_scale),
            ("uncertainty.aero_scale", un.aero_scale),
            ("uncertainty.actuator_tau_scale", un.actuator_tau_scale),
        ] {
            if let Some(r) = r {
                range(name, r)?;
                if r[0] <= 0.0 {
                    return bad(format!("{name} = [{}, {}] must be positive", r[0], r[1]));
                }
            }
        }
        if let Some(r) = un.cg_shift_m {
            range("uncertainty.cg_shift_m", r)?;
        }
        let (lightest, heaviest) = crate::plant::AircraftData::b747()
            .map(|a| a.mass_range_kg())
            .unwrap_or((0.0, f64::INFINITY));
        let mass = un.mass_scale.unwrap_or([1.0; 2]);
        let (low, high) = (fl.weight_kg[0] * mass[0], fl.weight_kg[1] * mass[1]);
        if low < lightest - 1e-6 || high > heaviest + 1e-6 {
            return bad(format!(
                "flight.weight_kg × uncertainty.mass_scale spans {low:.0}..{high:.0} kg, outside \
                 the aircraft data's {lightest:.0}..{heaviest:.0} kg"
            ));
        }
        let fa = &self.fault;
        if self.fault_free_fraction < 1.0 {
            if fa.inputs.is_empty() {
                return bad("fault.inputs must name at least one input".into());
            }
            if fa.kinds.is_empty() {
                return bad("fault.kinds must name at least one kind".into());
            }
        }
        range("fault.onset_s", fa.onset_s)?;
        if fa.onset_s[0] < 0.0 || fa.onset_s[1] >= self.duration_s {
            return bad(format!(
                "fault.onset_s = [{}, {}] must be within 0..duration_s = {}",
                fa.onset_s[0], fa.onset_s[1], self.duration_s
            ));
        }
        let throttles = fa.inputs.iter().any(|i| i.kind() == InputKind::Throttle);
        if throttles && fa.throttle_size.is_none() {
            return bad("fault.inputs names a throttle: [fault.throttle_size] is needed".into());
        }
        for (table, sizes) in [
            ("fault.size", Some(&fa.size)),
            ("fault.throttle_size", fa.throttle_size.as_ref()),
        ] {
            let Some(sizes) = sizes else { continue };
            range(&format!("{table}.oscillation_hz"), sizes.oscillation_hz)?;
            if sizes.oscillation_hz[0] <= 0.0 {
                return bad(format!("{table}.oscillation_hz must be positive"));
            }
            for kind in &fa.kinds {
                let name = format!("{table}.{}", kind.name());
                let Some(r) = sizes.of(*kind) else {
                    return bad(format!("fault.kinds has {}: {name} is needed", kind.name()));
                };
                range(&name, r)?;
                if r[0] < 0.0 {
                    return bad(format!("{name} must be non-negative"));
                }
                if *kind == DrawnKind::LossOfEfficiency && r[1] > 1.0 {
                    return bad(format!("{name} is a lost fraction: at most 1"));
                }
            }
        }
        for (k, case) in self.clearance.case.iter().enumerate() {
            if !(case.size.is_finite() && case.size >= 0.0) {
                return bad(format!(
                    "clearance.case {}: size must be non-negative",
                    k + 1
                ));
            }
            if !(case.onset_s >= 0.0 && case.onset_s < self.duration_s) {
                return bad(format!(
                    "clearance.case {}: onset_s must be within 0..duration_s",
                    k + 1
                ));
            }
        }
        let longest = match self.max_duration_s {
            Some(limit) if !(limit.is_finite() && limit > 0.0) => {
                return bad(format!("max_duration_s = {limit} must be positive"));
            }
            Some(limit) => limit,
            None => ftc_scenario::limits::MAX_DURATION_S,
        };
        if self.duration_s > longest {
            return bad(format!(
                "duration_s = {} is above the limit of {longest} s for a campaign's runs (set max_duration_s to fly longer)",
                self.duration_s
            ));
        }
        // Every drawn scenario must itself be a valid scenario file: the flight space's both
        // corners are checked as scenarios are.
        for (end, at) in [(0, "low"), (1, "high")] {
            let probe = Scenario {
                name: self.name.clone(),
                seed: 0,
                duration_s: self.duration_s,
                fcc_rate_hz: self.fcc_rate_hz,
                plant_rate_hz: self.plant_rate_hz,
                fdd: None,
                fcc: self.fcc,
                initial: Initial {
                    altitude_m: fl.altitude_m[end],
                    airspeed_mps: fl.airspeed_mps[end],
                    weight_kg: fl.weight_kg[end],
                    heading_deg: fl.heading_deg[end],
                    flaps_deg: fl.flaps_deg[end],
                },
                environment: Environment {
                    temperature_offset_k: fl.temperature_offset_k[end],
                    ..Environment::default()
                },
                mission: Vec::new(),
                pilot: Vec::new(),
                actuator_fault: Vec::new(),
                sensor_fault: Vec::new(),
                uncertainty: None,
                max_duration_s: self.max_duration_s,
                origin: origin.to_string(),
            };
            probe.check(&format!("{origin}: [flight] at its {at} end"))?;
        }
        super::compare::check(&self.compare, origin)
    }
}
