//! The campaign file (TOML) and the scenario of each of its runs.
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

use std::path::{Path, PathBuf};

use fcc::inputs::{Input, InputKind};
use ftc_scenario::error::InputError;
use ftc_scenario::{ActuatorFault, ActuatorFaultKind, OscillationMode, TurbulenceSeverity};
use ftc_scenario::{AeroScale, Environment, Initial, Scenario, Uncertainty};
use serde::{Deserialize, Serialize};

use crate::plant::rng::Rng;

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
pub enum FaultKind {
    /// Jammed at an offset from the trimmed position.
    StuckAt,
    /// Runaway at a rate.
    Runaway,
    /// Liquid oscillatory failure of an amplitude.
    Oscillatory,
    /// Loss of a fraction of the effectiveness.
    LossOfEfficiency,
}

impl FaultKind {
    /// Every kind.
    pub const ALL: [FaultKind; 4] = [
        FaultKind::StuckAt,
        FaultKind::Runaway,
        FaultKind::Oscillatory,
        FaultKind::LossOfEfficiency,
    ];

    /// The name in files.
    pub fn name(self) -> &'static str {
        match self {
            FaultKind::StuckAt => "stuck_at",
            FaultKind::Runaway => "runaway",
            FaultKind::Oscillatory => "oscillatory",
            FaultKind::LossOfEfficiency => "loss_of_efficiency",
        }
    }

    /// The kind of `name`.
    pub fn from_name(name: &str) -> Option<FaultKind> {
        Self::ALL.into_iter().find(|k| k.name() == name)
    }

    /// What the size measures.
    pub fn size_unit(self) -> &'static str {
        match self {
            FaultKind::StuckAt => "offset (rad)",
            FaultKind::Runaway => "rate (rad/s)",
            FaultKind::Oscillatory => "amplitude (rad)",
            FaultKind::LossOfEfficiency => "lost fraction",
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
    pub fn of(&self, kind: FaultKind) -> Option<Range> {
        match kind {
            FaultKind::StuckAt => self.stuck_at,
            FaultKind::Runaway => self.runaway,
            FaultKind::Oscillatory => self.oscillatory,
            FaultKind::LossOfEfficiency => self.loss_of_efficiency,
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
    pub kinds: Vec<FaultKind>,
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
    pub kind: FaultKind,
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
    /// Simulated time of each run (s).
    pub duration_s: f64,
    /// FCC rate (Hz).
    #[serde(default = "default_fcc_rate")]
    pub fcc_rate_hz: u32,
    /// Plant rate (Hz).
    #[serde(default = "default_plant_rate")]
    pub plant_rate_hz: f64,
    /// FDD file, relative to the campaign file.
    #[serde(default)]
    pub fdd: Option<PathBuf>,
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

/// The fault a run carries, as drawn (before it becomes a plant fault).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct DrawnFault {
    /// The failing input.
    #[serde(with = "input_by_name")]
    pub input: Input,
    /// Its kind.
    pub kind: FaultKind,
    /// Its size (units of [`FaultSizes`]); for a jam, the offset actually applied after the
    /// position limits.
    pub size: f64,
    /// Onset (s).
    pub onset_s: f64,
    /// Sign of the jam or runaway (±1).
    pub sign: f64,
    /// Oscillation frequency (Hz).
    pub frequency_hz: f64,
}

/// A point of the sampled space: what a run is made of, besides its seed.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunCase {
    /// The run's index.
    pub index: usize,
    /// The run's seed (turbulence and noise).
    pub seed: u64,
    /// Initial condition.
    pub initial: Initial,
    /// Temperature offset (K).
    pub temperature_offset_k: f64,
    /// Turbulence.
    pub turbulence: TurbulenceSeverity,
    /// Uncertainty.
    pub uncertainty: Uncertainty,
    /// The fault, if any.
    pub fault: Option<DrawnFault>,
}

/// The dimensions of the uncertainty and flight box a clearance searches, in the unit cube.
pub const BOX_DIMENSIONS: usize = 16;

/// A campaign, checked.
#[derive(Clone, Debug, PartialEq)]
pub struct Campaign {
    /// The file as written.
    pub file: CampaignFile,
    /// The FDD file's text (to copy beside the runs), if the campaign names one.
    pub fdd_text: Option<String>,
}

fn draw(rng: &mut Rng, range: Range) -> f64 {
    let u = rng.uniform_open();
    range[0] + (range[1] - range[0]) * u
}

fn at(range: Range, u: f64) -> f64 {
    range[0] + (range[1] - range[0]) * u.clamp(0.0, 1.0)
}

impl Campaign {
    /// Parses and checks a campaign's text; `origin` names it in errors, `base` is the folder
    /// its relative paths start from.
    pub fn parse(text: &str, origin: &str, base: &Path) -> Result<Campaign, InputError> {
        let mut file: CampaignFile =
            toml::from_str(text).map_err(|e| InputError::new(format!("{origin}: {e}")))?;
        if !ftc_scenario::names_key(text, "plant_rate_hz") {
            file.plant_rate_hz = ftc_scenario::default_plant_rate_hz(file.fcc_rate_hz);
        }
        file.check(origin)?;
        let fdd_text = match &file.fdd {
            Some(path) => {
                let resolved = base.join(path);
                ftc_scenario::fdd_file::load(&resolved)?;
                Some(std::fs::read_to_string(&resolved).map_err(|e| {
                    InputError::new(format!("{}: cannot read: {e}", resolved.display()))
                })?)
            }
            None => None,
        };
        Ok(Campaign { file, fdd_text })
    }

    /// Reads a campaign file.
    pub fn load(path: &Path) -> Result<Campaign, InputError> {
        let origin = path.display().to_string();
        let text = std::fs::read_to_string(path)
            .map_err(|e| InputError::new(format!("{origin}: cannot read: {e}")))?;
        Self::parse(&text, &origin, path.parent().unwrap_or(Path::new(".")))
    }

    /// The case of run `index`: drawn from its own stream.
    pub fn case(&self, index: usize) -> RunCase {
        let f = &self.file;
        let mut rng = Rng::new(f.seed, 0x4341_4d50_0000_0000 ^ index as u64);
        // TOML integers are signed 64-bit: the seed keeps 63 bits.
        let seed = rng.next_u64() >> 1;
        let mut u = [0.0; BOX_DIMENSIONS];
        for v in &mut u {
            *v = rng.uniform_open();
        }
        let turbulence =
            f.flight.turbulence[(rng.next_u64() % f.flight.turbulence.len() as u64) as usize];
        let fault_free = rng.uniform_open() < f.fault_free_fraction;
        let fault = if fault_free {
            None
        } else {
            let input = f.fault.inputs[(rng.next_u64() % f.fault.inputs.len() as u64) as usize];
            let kind = f.fault.kinds[(rng.next_u64() % f.fault.kinds.len() as u64) as usize];
            let sizes = self.sizes_for(input);
            let size = draw(&mut rng, sizes.of(kind).unwrap_or([0.0; 2]));
            let onset_s = draw(&mut rng, f.fault.onset_s);
            let sign = if rng.next_u64() & 1 == 0 { 1.0 } else { -1.0 };
            let frequency_hz = draw(&mut rng, sizes.oscillation_hz);
            Some(DrawnFault {
                input,
                kind,
                size,
                onset_s,
                sign,
                frequency_hz,
            })
        };
        self.case_at(index, seed, &u, turbulence, fault)
    }

    /// The case at the point `u` of the unit box (flight condition and uncertainty).
    pub fn case_at(
        &self,
        index: usize,
        seed: u64,
        u: &[f64; BOX_DIMENSIONS],
        turbulence: TurbulenceSeverity,
        fault: Option<DrawnFault>,
    ) -> RunCase {
        let fl = &self.file.flight;
        let un = &self.file.uncertainty;
        let nominal = |r: Option<Range>, v: f64| r.map_or(1.0, |r| at(r, v));
        let initial = Initial {
            altitude_m: at(fl.altitude_m, u[0]),
            airspeed_mps: at(fl.airspeed_mps, u[1]),
            weight_kg: at(fl.weight_kg, u[2]),
            heading_deg: at(fl.heading_deg, u[3]),
            flaps_deg: at(fl.flaps_deg, u[4]),
        };
        let uncertainty = Uncertainty {
            mass_scale: nominal(un.mass_scale, u[6]),
            cg_shift_m: un.cg_shift_m.map_or(0.0, |r| at(r, u[7])),
            inertia_scale: [
                nominal(un.inertia_scale, u[8]),
                nominal(un.inertia_scale, u[9]),
                nominal(un.inertia_scale, u[10]),
            ],
            aero_scale: AeroScale {
                cm_alpha: nominal(un.aero_scale, u[11]),
                cm_q: nominal(un.aero_scale, u[12]),
                cl_beta: nominal(un.aero_scale, u[13]),
                cl_p: nominal(un.aero_scale, u[14]),
                cn_beta: nominal(un.aero_scale, u[15]),
                cn_r: nominal(un.aero_scale, u[12]),
                control_effectiveness: nominal(un.aero_scale, u[14]),
            },
            actuator_tau_scale: nominal(un.actuator_tau_scale, u[5]),
        };
        RunCase {
            index,
            seed,
            initial,
            temperature_offset_k: at(fl.temperature_offset_k, u[5]),
            turbulence,
            uncertainty,
            fault,
        }
    }

    /// The size ranges that apply to `input`.
    pub fn sizes_for(&self, input: Input) -> &FaultSizes {
        match (&self.file.fault.throttle_size, input.kind()) {
            (Some(t), InputKind::Throttle) => t,
            _ => &self.file.fault.size,
        }
    }

    /// Run `index`'s name.
    pub fn run_name(&self, index: usize) -> String {
        format!("{}-{index:05}", self.file.name)
    }

    /// The scenario of `case`, without its fault position resolved: the trim it needs for a
    /// jam's offset is solved by [`Campaign::scenario`].
    fn scenario_without_fault(&self, case: &RunCase, fdd: Option<&Path>) -> Scenario {
        let f = &self.file;
        Scenario {
            name: self.run_name(case.index),
            seed: case.seed,
            duration_s: f.duration_s,
            fcc_rate_hz: f.fcc_rate_hz,
            plant_rate_hz: f.plant_rate_hz,
            fdd: fdd.map(Path::to_path_buf),
            initial: case.initial,
            environment: Environment {
                turbulence: case.turbulence,
                temperature_offset_k: case.temperature_offset_k,
                ..Environment::default()
            },
            mission: Vec::new(),
            pilot: Vec::new(),
            actuator_fault: Vec::new(),
            sensor_fault: Vec::new(),
            uncertainty: Some(case.uncertainty),
            max_duration_s: None,
            origin: String::new(),
        }
    }

    /// The scenario of `case`; `fdd` is the FDD file as the scenario file will name it. A jam's
    /// position is the trimmed position plus the drawn offset, within the position limits (the
    /// applied offset is written back to the case's size).
    pub fn scenario(&self, case: &mut RunCase, fdd: Option<&Path>) -> Result<Scenario, InputError> {
        let mut scenario = self.scenario_without_fault(case, fdd);
        let Some(fault) = case.fault.as_mut() else {
            return Ok(scenario);
        };
        let input = fault.input;
        let spec = input.actuator();
        // Spoilers rest retracted at their lower stop: their faults act upwards.
        let sign = if input.kind() == InputKind::Spoiler {
            1.0
        } else {
            fault.sign
        };
        let kind = match fault.kind {
            FaultKind::StuckAt => {
                let config = crate::aircraft::plant_config(&scenario)?;
                let trimmed = config.initial.inputs[input.index()];
                let position =
                    (trimmed + sign * fault.size).clamp(f64::from(spec.min), f64::from(spec.max));
                fault.size = (position - trimmed).abs();
                ActuatorFaultKind::StuckAt { position }
            }
            FaultKind::Runaway => ActuatorFaultKind::Runaway {
                rate: sign * fault.size,
            },
            FaultKind::Oscillatory => ActuatorFaultKind::Oscillatory {
                mode: OscillationMode::Liquid,
                amplitude: fault.size,
                frequency_hz: fault.frequency_hz,
            },
            FaultKind::LossOfEfficiency => ActuatorFaultKind::LossOfEfficiency {
                factor: 1.0 - fault.size,
            },
        };
        scenario.actuator_fault.push(ActuatorFault {
            input,
            kind,
            t_on_s: fault.onset_s,
            t_off_s: None,
        });
        Ok(scenario)
    }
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
                if *kind == FaultKind::LossOfEfficiency && r[1] > 1.0 {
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
        let longest = ftc_scenario::limits::MAX_DURATION_S;
        if self.duration_s > longest {
            return bad(format!(
                "duration_s = {} is above the limit of {longest} s for a campaign's runs",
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
                max_duration_s: None,
                origin: origin.to_string(),
            };
            probe.check(&format!("{origin}: [flight] at its {at} end"))?;
        }
        Ok(())
    }
}
