//! A campaign's runs as drawn: each run's point of the flight, fault and uncertainty space
//! ([`RunCase`]) from its own random stream, and the scenario it flies.
//!
//! Run `i` draws everything from its own stream `(seed, i)`, so it does not depend on which
//! other runs exist, on the order runs are flown in, on threads or on shards.

use std::path::Path;

use fcc::inputs::{Input, InputKind};
use ftc_scenario::error::InputError;
use ftc_scenario::{ActuatorFault, ActuatorFaultKind, OscillationMode, TurbulenceSeverity};
use ftc_scenario::{AeroScale, Environment, Initial, Scenario, Uncertainty};
use serde::{Deserialize, Serialize};

use super::spec::{input_by_name, CampaignFile, DrawnKind, FaultSizes, Range};
use crate::plant::rng::Rng;

/// The fault a run carries, as drawn (before it becomes a plant fault).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct DrawnFault {
    /// The failing input.
    #[serde(with = "input_by_name")]
    pub input: Input,
    /// Its kind.
    pub kind: DrawnKind,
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
            fcc: f.fcc,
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
            max_duration_s: f.max_duration_s,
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
            DrawnKind::StuckAt => {
                let config = crate::aircraft::plant_config(&scenario)?;
                let trimmed = config.initial.inputs[input.index()];
                let position =
                    (trimmed + sign * fault.size).clamp(f64::from(spec.min), f64::from(spec.max));
                fault.size = (position - trimmed).abs();
                ActuatorFaultKind::StuckAt { position }
            }
            DrawnKind::Runaway => ActuatorFaultKind::Runaway {
                rate: sign * fault.size,
            },
            DrawnKind::Oscillatory => ActuatorFaultKind::Oscillatory {
                mode: OscillationMode::Liquid,
                amplitude: fault.size,
                frequency_hz: fault.frequency_hz,
            },
            DrawnKind::LossOfEfficiency => ActuatorFaultKind::LossOfEfficiency {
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
