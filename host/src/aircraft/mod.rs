//! The aircraft a scenario flies, on its side of the bus: the plant the scenario describes,
//! trimmed, inside its [`AircraftNode`], and the cockpit, whose pilot inputs and modes follow
//! the scenario's script unless a pilot at the web page takes over.
//!
//! Both closed loops build their aircraft here, so the in-process run (`sim`) and the HIL
//! session's aircraft side (`hil::host_side`) fly the same aircraft from the same scenario:
//! - [`plant_config`]: the aircraft data under the scenario's `[uncertainty]` (nominal without
//!   one), trimmed as it truly is at the initial condition; the FCC is not told, its models
//!   stay nominal;
//! - [`Aircraft::new`]: that configuration with the scenario's environment, faults and rates,
//!   and the autopilot holding the trimmed condition until the mission says otherwise.

mod node;

pub use node::{AircraftNode, CockpitInputs, AIRCRAFT_FRAMES};

use fcc::control::autopilot::{LateralMode, LongitudinalMode, ModeSelection, ThrustMode};
use fcc::inputs::SURFACE_COUNT;
use ftc_scenario::error::InputError;
use ftc_scenario::Scenario;
use hil_bridge::Frame;

use crate::plant::{
    AircraftData, EnvironmentConfig, Plant, PlantConfig, SensorConfig, Trim, TrimConditions,
};

/// The aircraft of a scenario with its cockpit.
#[derive(Debug)]
pub struct Aircraft {
    scenario: Scenario,
    node: AircraftNode,
    initial_modes: ModeSelection,
    initial_levers: [f32; 2],
    override_cockpit: Option<CockpitInputs>,
    last_cockpit: CockpitInputs,
}

impl Aircraft {
    /// Trims the aircraft of `scenario` and builds its node.
    pub fn new(scenario: &Scenario) -> Result<Aircraft, InputError> {
        let origin = scenario.origin();
        let mut config = plant_config(scenario)?;
        config.environment = environment_config(scenario);
        config.actuator_faults = scenario.actuator_fault.clone();
        config.sensor_faults = scenario.sensor_fault.clone();
        config.sensors = SensorConfig::default();
        config.plant_rate_hz = scenario.plant_rate_hz;
        config.command_period_s = scenario.fcc_period_s();
        let initial_commands = config.initial.inputs;
        let trimmed = config.initial;
        let plant = Plant::new(config).map_err(|e| InputError::new(format!("{origin}: {e}")))?;
        let throttle = initial_commands[fcc::inputs::Input::Throttle1.index()] as f32;
        // Until the mission says otherwise the autopilot holds the trimmed condition.
        let initial_modes = ModeSelection {
            lateral: LateralMode::HeadingHold {
                heading_rad: scenario
                    .initial
                    .heading_deg
                    .to_radians()
                    .rem_euclid(std::f64::consts::TAU) as f32,
            },
            longitudinal: LongitudinalMode::AltitudeHold {
                altitude_m: pressure_altitude_m(scenario.initial.altitude_m) as f32,
            },
            thrust: ThrustMode::AirspeedHold {
                airspeed_mps: trimmed.calibrated_airspeed_mps as f32,
            },
        };
        Ok(Aircraft {
            scenario: scenario.clone(),
            node: AircraftNode::new(plant, scenario.fcc_period_s(), initial_commands),
            initial_modes,
            initial_levers: [throttle; 2],
            override_cockpit: None,
            last_cockpit: CockpitInputs::default(),
        })
    }

    /// The aircraft's node on the bus (its plant, the applied commands, the FCC's monitoring as
    /// the bus brought it).
    pub fn node(&self) -> &AircraftNode {
        &self.node
    }

    /// The node, to hand it the FCC's frames, advance it, or inject faults at run time.
    pub fn node_mut(&mut self) -> &mut AircraftNode {
        &mut self.node
    }

    /// The plant.
    pub fn plant(&self) -> &Plant {
        self.node.plant()
    }

    /// Replaces the scripted pilot and mission by live inputs (manual flying); `None` returns to
    /// the script.
    pub fn set_cockpit(&mut self, cockpit: Option<CockpitInputs>) {
        self.override_cockpit = cockpit;
    }

    /// The pilot inputs and modes the script gives at time `t_s`.
    pub fn scripted_cockpit(&self, t_s: f64) -> CockpitInputs {
        CockpitInputs {
            pilot: self.scenario.pilot_at(t_s, self.initial_levers),
            modes: self.scenario.modes_at(t_s, self.initial_modes),
        }
    }

    /// The cockpit at `t_s`: the live inputs when there are some, else the script.
    pub fn cockpit_at(&self, t_s: f64) -> CockpitInputs {
        self.override_cockpit
            .unwrap_or_else(|| self.scripted_cockpit(t_s))
    }

    /// The cockpit the aircraft sent in its last frames.
    pub fn last_cockpit(&self) -> &CockpitInputs {
        &self.last_cockpit
    }

    /// Step 1 of a cycle, the aircraft's: its frames at the plant's present time, the cockpit
    /// included.
    pub fn transmit(&mut self) -> [Frame; AIRCRAFT_FRAMES] {
        let cockpit = self.cockpit_at(self.node.plant().time_s());
        self.last_cockpit = cockpit;
        self.node.transmit(&cockpit)
    }
}

/// The plant's configuration before the run's environment, faults and rates: the aircraft as
/// the scenario's `[uncertainty]` makes it (nominal without one), trimmed as it truly is. The
/// FCC is not told: its models stay nominal.
pub fn plant_config(scenario: &Scenario) -> Result<PlantConfig, InputError> {
    let origin = scenario.origin();
    let bad = |e: String| InputError::new(format!("{origin}: initial condition: {e}"));
    let Some(uncertainty) = scenario.uncertainty else {
        return PlantConfig::trimmed(&trim_conditions(scenario), scenario.seed)
            .map_err(|e| bad(e.to_string()));
    };
    let nominal = AircraftData::b747().map_err(|e| bad(e.to_string()))?;
    let aircraft = nominal.with_uncertainty(&uncertainty);
    let initial =
        Trim::solve(&aircraft, &trim_conditions(scenario)).map_err(|e| bad(e.to_string()))?;
    Ok(PlantConfig {
        aircraft,
        initial,
        environment: environment_config(scenario),
        actuator_faults: Vec::new(),
        sensor_faults: Vec::new(),
        sensors: SensorConfig::default(),
        plant_rate_hz: scenario.plant_rate_hz,
        command_period_s: scenario.fcc_period_s(),
        surface_tau_scale: [uncertainty.actuator_tau_scale; SURFACE_COUNT],
    })
}

/// The trim conditions of the initial state (at the true mass, under uncertainty).
pub fn trim_conditions(scenario: &Scenario) -> TrimConditions {
    let mass_scale = scenario.uncertainty.map_or(1.0, |u| u.mass_scale);
    TrimConditions {
        altitude_m: scenario.initial.altitude_m,
        airspeed_mps: scenario.initial.airspeed_mps,
        weight_kg: scenario.initial.weight_kg * mass_scale,
        flaps_deg: scenario.initial.flaps_deg,
        temperature_offset_k: scenario.environment.temperature_offset_k,
        latitude_rad: 0.0,
        longitude_rad: 0.0,
        heading_rad: scenario.initial.heading_deg.to_radians(),
    }
}

/// The plant's environment: the scenario's air, with its seed.
pub fn environment_config(scenario: &Scenario) -> EnvironmentConfig {
    EnvironmentConfig {
        seed: scenario.seed,
        temperature_offset_k: scenario.environment.temperature_offset_k,
        wind_ned_mps: scenario.environment.wind_ned_mps,
        turbulence: scenario.environment.turbulence,
        gusts: scenario.environment.gusts.clone(),
    }
}

/// The pressure altitude the air-data sensor reports at geometric altitude `altitude_m` (the
/// ISA pressure profile does not depend on the temperature offset).
fn pressure_altitude_m(altitude_m: f64) -> f64 {
    use crate::plant::atmosphere::{geopotential_m, Atmosphere};
    Atmosphere::pressure_altitude_m(
        Atmosphere::STANDARD
            .air(geopotential_m(altitude_m))
            .pressure_pa,
    )
}
