//! The two ends of the actuator bus: the aircraft (plant, sensor node and actuator nodes) and
//! the FCC. They exchange nothing but `hil-bridge` frames, so the same two types close the loop
//! in one process over the in-memory bus (`ftc run`) and in two processes over SocketCAN or UDP
//! (`ftc hil` and `fcc-hil`), with the same results in lockstep.
//!
//! One FCC cycle k, at t_k = k·Ts:
//! 1. [`AircraftNode::transmit`]: the sensors and actuator positions at t_k, as frames;
//! 2. [`FccNode::receive`] each frame, then [`FccNode::step`]: the FCC's cycle on what arrived,
//!    and its command frames;
//! 3. [`AircraftNode::receive`] each command frame, then [`AircraftNode::advance`]: the actuator
//!    nodes apply the commands and the plant integrates over [t_k, t_{k+1}].

use fcc::control::autopilot::{ModeSelection, PilotInputs};
use fcc::fcc::{FccConfig, FccConfigError, FccInputs, FccOutputs, FlightControlComputer};
use fcc::inputs::INPUT_COUNT;
use fcc::time::Instant;
use hil_bridge::cycle::MEASUREMENT_FRAMES;
use hil_bridge::wire::COMMAND_FRAMES;
use hil_bridge::{
    encode_commands, encode_measurements, AcceptError, CommandAssembler, CommandCycle, Frame,
    MeasurementAssembler, MeasurementCycle, RejectCounters,
};

use crate::plant::{Plant, SensorOutputs};

/// Cycles without a fresh frame before its values count as stale (20 ms at 100 Hz).
pub const STALE_AFTER_CYCLES: u8 = 2;

/// The aircraft's side of the bus.
#[derive(Debug)]
pub struct AircraftNode {
    plant: Plant,
    assembler: CommandAssembler,
    period_s: f64,
    counter: u8,
    applied: [f64; INPUT_COUNT],
    last_sensors: Option<SensorOutputs>,
}

impl AircraftNode {
    /// The aircraft side around `plant`, exchanging a cycle every `period_s` seconds; until the
    /// first commands arrive, the actuators hold the trim inputs `initial_commands`.
    pub fn new(plant: Plant, period_s: f64, initial_commands: [f64; INPUT_COUNT]) -> Self {
        Self {
            plant,
            assembler: CommandAssembler::new(STALE_AFTER_CYCLES),
            period_s,
            counter: 0,
            applied: initial_commands,
            last_sensors: None,
        }
    }

    /// The plant.
    pub fn plant(&self) -> &Plant {
        &self.plant
    }

    /// The plant, to inject faults at run time.
    pub fn plant_mut(&mut self) -> &mut Plant {
        &mut self.plant
    }

    /// The sensor reading sent in the last [`AircraftNode::transmit`].
    pub fn last_sensors(&self) -> Option<&SensorOutputs> {
        self.last_sensors.as_ref()
    }

    /// The commands the actuators applied over the last period.
    pub fn applied(&self) -> &[f64; INPUT_COUNT] {
        &self.applied
    }

    /// Step 1 of a cycle: the measurement frames at the current time.
    pub fn transmit(&mut self) -> [Frame; MEASUREMENT_FRAMES] {
        let sensors = self.plant.sensors();
        let frames = encode_measurements(&sensors.to_measurements(), self.counter);
        self.last_sensors = Some(sensors);
        frames
    }

    /// Step 3 of a cycle: one frame from the FCC.
    pub fn receive(&mut self, frame: &Frame) -> Result<(), AcceptError> {
        self.assembler.accept(frame).map(|_| ())
    }

    /// Step 3 of a cycle, last: the actuator nodes apply the assembled commands (a command
    /// that is missing or stale holds the last one, as an actuator's own electronics would)
    /// and the plant advances one period.
    pub fn advance(&mut self) -> CommandCycle {
        let cycle = self.assembler.finish_cycle();
        for (applied, &command) in self.applied.iter_mut().zip(&cycle.commands) {
            if command.is_finite() {
                *applied = f64::from(command);
            }
        }
        self.plant.advance(self.period_s, &self.applied);
        self.counter = self.counter.wrapping_add(1);
        cycle
    }

    /// Frames rejected so far (malformed, unknown identifier, repeated counter, ...).
    pub fn rejected(&self) -> RejectCounters {
        self.assembler.rejected()
    }
}

/// What the pilot and the flight control panel give the FCC this cycle.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CockpitInputs {
    /// Sidestick, pedals, levers.
    pub pilot: PilotInputs,
    /// Selected modes.
    pub modes: ModeSelection,
}

/// The FCC's side of the bus.
#[derive(Debug)]
pub struct FccNode {
    fcc: FlightControlComputer,
    assembler: MeasurementAssembler,
    period_us: u64,
    cycle: u64,
    counter: u8,
    last_measurements: Option<MeasurementCycle>,
}

impl FccNode {
    /// The FCC configured by `config`.
    pub fn new(config: &FccConfig) -> Result<Self, FccConfigError> {
        let fcc = FlightControlComputer::new(config)?;
        Ok(Self {
            fcc,
            assembler: MeasurementAssembler::new(STALE_AFTER_CYCLES),
            period_us: 1_000_000 / u64::from(config.rate_hz.max(1)),
            cycle: 0,
            counter: 0,
            last_measurements: None,
        })
    }

    /// Step 2 of a cycle: one frame from the aircraft.
    pub fn receive(&mut self, frame: &Frame) -> Result<(), AcceptError> {
        self.assembler.accept(frame).map(|_| ())
    }

    /// Step 2 of a cycle, last: the FCC runs on what arrived; returns its outputs and the
    /// command frames to send.
    pub fn step(&mut self, cockpit: &CockpitInputs) -> (&FccOutputs, [Frame; COMMAND_FRAMES]) {
        let measured = self.assembler.finish_cycle();
        let now = Instant::of_step(self.cycle, self.period_us);
        let inputs = FccInputs {
            measurements: measured.measurements,
            pilot: cockpit.pilot,
            modes: cockpit.modes,
        };
        self.last_measurements = Some(measured);
        let outputs = self.fcc.step(now, &inputs);
        let frames = encode_commands(&outputs.commands, self.counter);
        self.cycle += 1;
        self.counter = self.counter.wrapping_add(1);
        (outputs, frames)
    }

    /// The measurements the last step ran on, as assembled from the bus.
    pub fn last_measurements(&self) -> Option<&MeasurementCycle> {
        self.last_measurements.as_ref()
    }

    /// The last outputs.
    pub fn outputs(&self) -> &FccOutputs {
        self.fcc.outputs()
    }

    /// Cycles run.
    pub fn cycles(&self) -> u64 {
        self.cycle
    }

    /// Frames rejected so far.
    pub fn rejected(&self) -> RejectCounters {
        self.assembler.rejected()
    }
}
