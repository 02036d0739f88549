//! The closed loop in one process: the aircraft node and the FCC node exchanging their frames
//! over `hil-bridge`'s in-memory bus for one thread ([`LocalBus`]: the frames and their order of
//! a [`hil_bridge::transport::MemoryBus`], without its critical sections), one FCC cycle at a
//! time, deterministically. The cockpit (the scenario's script, or the pilot at the web page)
//! is on the aircraft's side: its inputs reach the FCC in the cockpit frames, as in a HIL
//! session.
//!
//! [`Simulation::step`] runs one cycle; [`Simulation::record`] is what the cycle produced (for
//! logs, plots, the visualisation); [`crate::assessment::Assessment`] accumulates what
//! `summary.json` reports.
//!
//! With a frame log ([`Simulation::log_frames`]) every frame of both directions is written in
//! candump `-l` format as it crosses the bus, stamped with the cycle's simulated time; without
//! one the loop does nothing more than before.

use fcc::inputs::INPUT_COUNT;
use fcc::FccOutputs;
use ftc_scenario::error::InputError;
use ftc_scenario::{cycles_of, LoadedScenario};
use hil_bridge::candump::CandumpWriter;
use hil_bridge::transport::LocalBus;
use hil_bridge::{FccNode, Frame, FCC_FRAMES};

use crate::aircraft::{Aircraft, CockpitInputs, AIRCRAFT_FRAMES};
use crate::plant::{Plant, PlantState};

/// Frames one direction of the bus holds: more than a cycle's worth either way.
const BUS_CAPACITY: usize = 32;

const _: () = assert!(AIRCRAFT_FRAMES <= BUS_CAPACITY && FCC_FRAMES <= BUS_CAPACITY);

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
    aircraft: Aircraft,
    fcc: FccNode,
    bus: LocalBus<BUS_CAPACITY>,
    cycle: u64,
    cycles: u64,
    // Written field by field in place each cycle (it is a few kilobytes); meaningful once
    // `cycle` > 0.
    record: CycleRecord,
    frames_exchanged: u64,
    frame_log: Option<FrameLog>,
    /// The last cycle's frames, kept only once [`Simulation::keep_cycle_frames`] asks.
    cycle_frames: Option<Vec<BusFrame>>,
}

/// Which way a frame crossed the in-process bus.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Direction {
    /// Sent by the aircraft's nodes (positions, sensors, cockpit, heartbeats), taken by the FCC.
    ToFcc,
    /// Sent by the FCC (commands, status, monitoring, its heartbeat), taken by the aircraft.
    FromFcc,
}

impl Direction {
    /// Its name in logs.
    pub const fn name(self) -> &'static str {
        match self {
            Direction::ToFcc => "to_fcc",
            Direction::FromFcc => "from_fcc",
        }
    }
}

/// A frame of the last cycle, as it crossed the bus.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BusFrame {
    /// Its way.
    pub direction: Direction,
    /// The frame, as received.
    pub frame: Frame,
}

/// The interface name of an in-process run's candump log: no CAN interface is involved.
pub const IN_PROCESS_INTERFACE: &str = "ftc0";

/// A candump log of the run's frames, and the first error writing it (kept to the end of the
/// run, so that a cycle's record never waits on the disk's verdict).
struct FrameLog {
    writer: CandumpWriter<std::io::BufWriter<std::fs::File>>,
    error: Option<std::io::Error>,
}

impl FrameLog {
    fn write(&mut self, timestamp_us: u64, frame: &Frame) {
        if self.error.is_none() {
            self.error = self.writer.write(timestamp_us, frame).err();
        }
    }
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
        let aircraft = Aircraft::new(&loaded.scenario)?;
        let fcc = FccNode::new(&loaded.fcc_config()).map_err(|e| loaded.fcc_refused(e))?;
        let record = CycleRecord {
            t_s: f64::NAN,
            plant: aircraft.plant().state(),
            fcc: *fcc.outputs(),
            measured_positions: [f32::NAN; INPUT_COUNT],
            cockpit: CockpitInputs::default(),
        };
        Ok(Simulation {
            loaded: loaded.clone(),
            aircraft,
            fcc,
            bus: LocalBus::new(),
            cycle: 0,
            cycles: cycles_of(loaded),
            record,
            frames_exchanged: 0,
            frame_log: None,
            cycle_frames: None,
        })
    }

    /// Logs every frame from now on to `file` in candump `-l` format, as interface
    /// [`IN_PROCESS_INTERFACE`], at the simulated time of its cycle.
    pub fn log_frames(&mut self, file: std::fs::File) {
        self.frame_log = Some(FrameLog {
            writer: CandumpWriter::new(std::io::BufWriter::new(file), IN_PROCESS_INTERFACE),
            error: None,
        });
    }

    /// Keeps each cycle's frames, as received, for [`Simulation::cycle_frames`] (a cycle's
    /// worth at a time: the memory does not grow with the run).
    pub fn keep_cycle_frames(&mut self) {
        self.cycle_frames = Some(Vec::with_capacity(AIRCRAFT_FRAMES + FCC_FRAMES));
    }

    /// The last cycle's frames in the order they were received, both directions; empty unless
    /// [`Simulation::keep_cycle_frames`] was called.
    pub fn cycle_frames(&self) -> &[BusFrame] {
        self.cycle_frames.as_deref().unwrap_or(&[])
    }

    /// Flushes and closes the frame log, if there is one: the first error writing it, if any.
    pub fn finish_frame_log(&mut self) -> std::io::Result<()> {
        match self.frame_log.take() {
            Some(FrameLog { error: Some(e), .. }) => Err(e),
            Some(log) => log.writer.finish().map(drop),
            None => Ok(()),
        }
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

    /// The aircraft (to inject faults at run time, fly it by hand, or read the plant).
    pub fn aircraft_mut(&mut self) -> &mut Aircraft {
        &mut self.aircraft
    }

    /// The aircraft (its plant, its cockpit, and the FCC's monitoring as the bus brought it).
    pub fn aircraft(&self) -> &Aircraft {
        &self.aircraft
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

    /// Runs one FCC cycle; returns its record.
    pub fn step(&mut self) -> &CycleRecord {
        use embedded_can::nb::Can;
        // The record is filled in place as the cycle goes: its plant state and FCC outputs are
        // copied once each, straight from the nodes.
        self.record.t_s = self.aircraft.plant().time_s();
        self.record.plant = self.aircraft.plant().state();
        let frames = self.aircraft.transmit();
        let (mut aircraft_port, mut fcc_port) = self.bus.split();
        let mut exchanged = 0u64;
        // Simulated microseconds: the cycle times are whole microseconds at the usual rates.
        let timestamp_us = (self.record.t_s * 1e6).round() as u64;

        for frame in &frames {
            // The bus holds more than a cycle: a full queue would be a bug, not a bus fault.
            let _ = aircraft_port.transmit(frame);
        }
        if let Some(kept) = self.cycle_frames.as_mut() {
            kept.clear();
        }
        while let Ok(frame) = fcc_port.receive() {
            let frame: Frame = frame;
            if let Some(log) = self.frame_log.as_mut() {
                log.write(timestamp_us, &frame);
            }
            if let Some(kept) = self.cycle_frames.as_mut() {
                kept.push(BusFrame {
                    direction: Direction::ToFcc,
                    frame,
                });
            }
            let _ = self.fcc.receive(&frame, self.cycle);
            exchanged += 1;
        }
        let (outputs, frames) = self.fcc.step(self.cycle);
        self.record.fcc = *outputs;
        for frame in &frames {
            let _ = fcc_port.transmit(frame);
        }
        while let Ok(frame) = aircraft_port.receive() {
            let frame: Frame = frame;
            if let Some(log) = self.frame_log.as_mut() {
                log.write(timestamp_us, &frame);
            }
            if let Some(kept) = self.cycle_frames.as_mut() {
                kept.push(BusFrame {
                    direction: Direction::FromFcc,
                    frame,
                });
            }
            let _ = self.aircraft.node_mut().receive(&frame);
            exchanged += 1;
        }
        self.aircraft.node_mut().advance();
        self.frames_exchanged += exchanged;
        let received = self.fcc.last_measurements();
        self.record.measured_positions = received
            .map(|m| m.measurements.actuator_positions.into_array())
            .unwrap_or([f32::NAN; INPUT_COUNT]);
        self.record.cockpit = received.map_or(*self.aircraft.last_cockpit(), |m| CockpitInputs {
            pilot: m.pilot,
            modes: m.modes,
        });
        self.cycle += 1;
        &self.record
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ftc_scenario::cycle_time_s;

    #[test]
    fn cycle_times_are_the_plants_to_the_bit() {
        let text = concat!(
            "name = \"t\"\nseed = 1\nduration_s = 0.5\nfcc_rate_hz = 120\n",
            "plant_rate_hz = 1200.0\n[initial]\naltitude_m = 3000.0\nairspeed_mps = 200.0\n"
        );
        let loaded = ftc_scenario::from_text(text, "t").unwrap();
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
