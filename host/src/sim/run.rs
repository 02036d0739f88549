//! The closed loop in one process: the aircraft node and the FCC node exchanging their frames
//! over `hil-bridge`'s in-memory bus for one thread ([`LocalBus`]: the frames and their order of
//! a [`hil_bridge::transport::MemoryBus`], without its critical sections), one FCC cycle at a
//! time, deterministically. The cockpit (the scenario's script, or the pilot at the web page)
//! is on the aircraft's side: its inputs reach the FCC in the cockpit frames, as in a HIL
//! session.
//!
//! [`Simulation::step`] runs one cycle; [`Simulation::record`] is what the cycle produced (for
//! logs, plots, the visualisation); [`Assessment`] accumulates what `summary.json` reports.

use fcc::control::autopilot::{LateralMode, LongitudinalMode, ModeSelection, ThrustMode};
use fcc::fcc::{FccConfig, FccOutputs};
use fcc::inputs::{INPUT_COUNT, SURFACE_COUNT};
use hil_bridge::transport::LocalBus;
use hil_bridge::{FccNode, Frame};

use crate::error::InputError;
use crate::plant::{AircraftData, Plant, PlantConfig, PlantState, SensorConfig, Trim};
use crate::sim::nodes::{AircraftNode, CockpitInputs, AIRCRAFT_FRAMES};
use crate::sim::scenario::{LoadedScenario, Scenario};

/// Frames one direction of the bus holds: more than a cycle's worth either way.
const BUS_CAPACITY: usize = 32;

const _: () = assert!(AIRCRAFT_FRAMES <= BUS_CAPACITY && hil_bridge::FCC_FRAMES <= BUS_CAPACITY);

/// One cycle's result.
#[derive(Clone, Copy, Debug)]
pub struct CycleRecord {
    /// Time of the cycle's measurements (s).
    pub t_s: f64,
    /// The aircraft at that time.
    pub plant: PlantState,
    /// What the FCC read (as assembled from the bus) and did.
    pub fcc: FccOutputs,
    /// Measured actuator positions as the FCC received them.
    pub measured_positions: [f32; INPUT_COUNT],
    /// The pilot inputs and modes of the cycle as the FCC received them.
    pub cockpit: CockpitInputs,
}

/// A closed-loop run in progress.
pub struct Simulation {
    loaded: LoadedScenario,
    aircraft: AircraftNode,
    fcc: FccNode,
    bus: LocalBus<BUS_CAPACITY>,
    cycle: u64,
    cycles: u64,
    initial_modes: ModeSelection,
    initial_levers: [f32; 2],
    override_cockpit: Option<CockpitInputs>,
    last_cockpit: CockpitInputs,
    // Written field by field in place each cycle (it is a few kilobytes); meaningful once
    // `cycle` > 0.
    record: CycleRecord,
    frames_exchanged: u64,
}

impl std::fmt::Debug for Simulation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Simulation")
            .field("scenario", &self.loaded.scenario.name)
            .field("cycle", &self.cycle)
            .finish()
    }
}

impl Simulation {
    /// Trims the aircraft and builds both nodes.
    pub fn new(loaded: &LoadedScenario) -> Result<Simulation, InputError> {
        let scenario = &loaded.scenario;
        let origin = &scenario.name;
        let mut config = plant_config(scenario)?;
        config.environment = scenario.environment_config();
        config.actuator_faults = scenario.actuator_fault.clone();
        config.sensor_faults = scenario.sensor_fault.clone();
        config.sensors = SensorConfig::default();
        config.plant_rate_hz = scenario.plant_rate_hz;
        config.command_period_s = scenario.fcc_period_s();
        let initial_commands = config.initial.inputs;
        let trimmed = config.initial;
        let plant = Plant::new(config).map_err(|e| InputError::new(format!("{origin}: {e}")))?;
        let mut fcc_config = FccConfig::standard(scenario.fcc_rate_hz);
        fcc_config.fdd = loaded.fdd.clone();
        let fcc = FccNode::new(&fcc_config)
            .map_err(|e| InputError::new(format!("{origin}: FCC configuration: {e:?}")))?;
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
                airspeed_m_s: trimmed.calibrated_airspeed_mps as f32,
            },
        };
        let cycles = (scenario.duration_s / scenario.fcc_period_s()).round() as u64;
        let record = CycleRecord {
            t_s: f64::NAN,
            plant: plant.state(),
            fcc: *fcc.outputs(),
            measured_positions: [f32::NAN; INPUT_COUNT],
            cockpit: CockpitInputs::default(),
        };
        Ok(Simulation {
            loaded: loaded.clone(),
            aircraft: AircraftNode::new(plant, scenario.fcc_period_s(), initial_commands),
            fcc,
            bus: LocalBus::new(),
            cycle: 0,
            cycles,
            initial_modes,
            initial_levers: [throttle; 2],
            override_cockpit: None,
            last_cockpit: CockpitInputs::default(),
            record,
            frames_exchanged: 0,
        })
    }

    /// The scenario being run.
    pub fn loaded(&self) -> &LoadedScenario {
        &self.loaded
    }

    /// Cycles in the whole run.
    pub fn total_cycles(&self) -> u64 {
        self.cycles
    }

    /// Cycles run so far.
    pub fn cycle(&self) -> u64 {
        self.cycle
    }

    /// True once the scenario's duration has been flown.
    pub fn finished(&self) -> bool {
        self.cycle >= self.cycles
    }

    /// The aircraft node (to inject faults at run time, or read the plant).
    pub fn aircraft_mut(&mut self) -> &mut AircraftNode {
        &mut self.aircraft
    }

    /// The aircraft node (its plant, and the FCC's monitoring as the bus brought it).
    pub fn aircraft(&self) -> &AircraftNode {
        &self.aircraft
    }

    /// The FCC's node (a HIL session's aircraft side drives only the aircraft's, and warms up
    /// on this one).
    pub fn fcc_mut(&mut self) -> &mut FccNode {
        &mut self.fcc
    }

    /// The plant.
    pub fn plant(&self) -> &Plant {
        self.aircraft.plant()
    }

    /// The last cycle's record.
    pub fn record(&self) -> Option<&CycleRecord> {
        (self.cycle > 0).then_some(&self.record)
    }

    /// Frames that crossed the bus so far.
    pub fn frames_exchanged(&self) -> u64 {
        self.frames_exchanged
    }

    /// Replaces the scripted pilot and mission by live inputs (manual flying); `None` returns to
    /// the script.
    pub fn set_cockpit(&mut self, cockpit: Option<CockpitInputs>) {
        self.override_cockpit = cockpit;
    }

    /// The pilot inputs and modes the script gives at time `t_s`.
    pub fn scripted_cockpit(&self, t_s: f64) -> CockpitInputs {
        let scenario = &self.loaded.scenario;
        CockpitInputs {
            pilot: scenario.pilot_at(t_s, self.initial_levers),
            modes: scenario.modes_at(t_s, self.initial_modes),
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
    /// included. A HIL session's aircraft side sends these on the bus; [`Simulation::step`]
    /// passes them over the in-memory bus.
    pub fn transmit_aircraft(&mut self) -> [Frame; AIRCRAFT_FRAMES] {
        let cockpit = self.cockpit_at(self.aircraft.plant().time_s());
        self.last_cockpit = cockpit;
        self.aircraft.transmit(&cockpit)
    }

    /// Runs one FCC cycle; returns its record.
    pub fn step(&mut self) -> &CycleRecord {
        use embedded_can::nb::Can;
        // The record is filled in place as the cycle goes: its plant state and FCC outputs are
        // copied once each, straight from the nodes.
        self.record.t_s = self.aircraft.plant().time_s();
        self.record.plant = self.aircraft.plant().state();
        let frames = self.transmit_aircraft();
        let (mut aircraft_port, mut fcc_port) = self.bus.split();
        let mut exchanged = 0u64;

        for frame in &frames {
            // The bus holds more than a cycle: a full queue would be a bug, not a bus fault.
            let _ = aircraft_port.transmit(frame);
        }
        while let Ok(frame) = fcc_port.receive() {
            let _ = self.fcc.receive(&frame);
            exchanged += 1;
        }
        let (outputs, frames) = self.fcc.step(self.cycle);
        self.record.fcc = *outputs;
        for frame in &frames {
            let _ = fcc_port.transmit(frame);
        }
        while let Ok(frame) = aircraft_port.receive() {
            let frame: Frame = frame;
            let _ = self.aircraft.receive(&frame);
            exchanged += 1;
        }
        self.aircraft.advance();
        self.frames_exchanged += exchanged;
        let received = self.fcc.last_measurements();
        self.record.measured_positions = received
            .map(|m| m.measurements.actuator_positions)
            .unwrap_or([f32::NAN; INPUT_COUNT]);
        self.record.cockpit = received.map_or(self.last_cockpit, |m| CockpitInputs {
            pilot: m.pilot,
            modes: m.modes,
        });
        self.cycle += 1;
        &self.record
    }
}

/// The time of cycle `k` of `scenario` as the plant counts it: whole plant steps times the
/// plant step, so that a side without the plant (`fcc-hil`) reports the times `ftc run` does
/// to the bit.
pub fn cycle_time_s(scenario: &Scenario, k: u64) -> f64 {
    let step_s = 1.0 / scenario.plant_rate_hz;
    let steps_per_cycle = libm::round(scenario.fcc_period_s() / step_s).max(0.0) as u64;
    k.saturating_mul(steps_per_cycle) as f64 * step_s
}

/// The plant's configuration before the run's environment, faults and rates: the aircraft as
/// the scenario's `[uncertainty]` makes it (nominal without one), trimmed as it truly is. The
/// FCC is not told: its models stay nominal.
pub fn plant_config(scenario: &Scenario) -> Result<PlantConfig, InputError> {
    let origin = &scenario.name;
    let bad = |e: String| InputError::new(format!("{origin}: initial condition: {e}"));
    let Some(uncertainty) = scenario.uncertainty else {
        return PlantConfig::trimmed(&scenario.trim_conditions(), scenario.seed)
            .map_err(|e| bad(e.to_string()));
    };
    let nominal = AircraftData::b747().map_err(|e| bad(e.to_string()))?;
    let aircraft = uncertainty.apply(&nominal);
    let initial =
        Trim::solve(&aircraft, &scenario.trim_conditions()).map_err(|e| bad(e.to_string()))?;
    Ok(PlantConfig {
        aircraft,
        initial,
        environment: scenario.environment_config(),
        actuator_faults: Vec::new(),
        sensor_faults: Vec::new(),
        sensors: SensorConfig::default(),
        plant_rate_hz: scenario.plant_rate_hz,
        command_period_s: scenario.fcc_period_s(),
        surface_tau_scale: [uncertainty.actuator_tau_scale; SURFACE_COUNT],
    })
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cycle_times_are_the_plants_to_the_bit() {
        let text = concat!(
            "name = \"t\"\nseed = 1\nduration_s = 0.5\nfcc_rate_hz = 120\n",
            "plant_rate_hz = 1200.0\n[initial]\naltitude_m = 3000.0\nairspeed_mps = 200.0\n"
        );
        let loaded = crate::sim::scenario::from_text(text, "t").unwrap();
        let mut sim = Simulation::new(&loaded).unwrap();
        let mut k = 0;
        while !sim.finished() {
            let t = sim.step().t_s;
            assert_eq!(
                t.to_bits(),
                cycle_time_s(&loaded.scenario, k).to_bits(),
                "{k}"
            );
            k += 1;
        }
        assert_eq!(k, 60);
    }
}
