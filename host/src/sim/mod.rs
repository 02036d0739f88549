//! The closed loop in one process, and what a run writes: `ftc run`, `ftc demo`, and each run
//! of a campaign.
//!
//! - [`Simulation`]: the in-process loop over the in-memory bus, one FCC cycle at a time: the
//!   aircraft ([`crate::aircraft`]) and the FCC's node (`hil_bridge::FccNode`), which meet only
//!   through bus frames.
//! - [`run_scenario`]: a whole run with its fault-free reference, its assessment
//!   ([`crate::assessment`]), its log, summary and plots, and the live page ([`crate::live`]);
//!   stopped at a cycle's end by a signal ([`RunOptions::interrupt`]), it writes all of them
//!   for the cycles it flew, its summary marked interrupted.
//! - [`trace`]: the plotted series, decimated as they are recorded, so a run's memory does not
//!   grow with its length.
//! - [`mcap_log`]: `--log mcap`, the run on typed MCAP channels for Foxglove, every bus frame
//!   with them (the frames as [`Simulation::cycle_frames`] keeps them).

pub mod mcap_log;
mod output;
mod parquet_log;
mod run;
pub mod trace;

pub use parquet_log::{parquet_part_path, GROUPS_PER_FILE};
pub use run::{BusFrame, CycleRecord, Direction, Simulation, IN_PROCESS_INTERFACE};

use std::path::PathBuf;

use fcc::inputs::Input;
use ftc_scenario::LoadedScenario;
use hil_bridge::runtime::interrupt::{Interrupt, Interruption};

use crate::assessment::{fnv1a, Assessment, Summary};
use crate::live::Live;
use crate::sim::output::{CsvLog, Event};
use crate::sim::trace::{ChannelTrace, FlightTrace};

/// How a run reports.
#[derive(Clone, Debug, Default)]
pub struct RunOptions {
    /// Where to write the log, the summary and the plots; nothing is written without it.
    pub out: Option<PathBuf>,
    /// Show a progress bar (only drawn when standard error is a terminal).
    pub progress: bool,
    /// Do not fly the fault-free reference: the deviations are then reported as zero (for
    /// campaigns and tests that only assess detection).
    pub skip_reference: bool,
    /// Serve the visualisation, cockpit and fault control panel (and FlightGear output) while
    /// the run goes; its requests (faults, pilot inputs, modes, pause) act on the run.
    pub viz: Option<crate::viz::VizConfig>,
    /// Pace the run to the wall clock, one FCC period per period.
    pub realtime: bool,
    /// The time-series log's format.
    pub log_format: LogFormat,
    /// Where to write every frame of the run in candump `-l` format (interface
    /// [`IN_PROCESS_INTERFACE`], simulated time); checked before the run starts.
    pub candump: Option<PathBuf>,
    /// Polled before each cycle: once it is raised the run stops there and writes what it
    /// flew (log closed, summary marked interrupted, plots, frame log).
    pub interrupt: Option<Interrupt>,
}

/// The format of the time-series log.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum LogFormat {
    /// `log.csv`.
    #[default]
    Csv,
    /// `log.parquet`: columnar, compact, for long runs (past 600,000 rows it goes on in
    /// `log-2.parquet`, `log-3.parquet`, ...).
    Parquet,
    /// `log.mcap`: for Foxglove; the aircraft, the 24 inputs' monitoring, the sensors, the
    /// cockpit, timing, fault events and every bus frame on typed channels ([`mcap_log`]).
    Mcap,
}

enum Log {
    Csv(CsvLog),
    Parquet(output::ParquetLog),
    // Boxed: the MCAP writer's state is a kilobyte and a half, the others' a few hundred bytes.
    Mcap(Box<mcap_log::McapLog>),
}

impl Log {
    fn create(
        dir: &std::path::Path,
        format: LogFormat,
        scenario: &ftc_scenario::Scenario,
    ) -> std::io::Result<Log> {
        Ok(match format {
            LogFormat::Csv => Log::Csv(CsvLog::create(&dir.join("log.csv"))?),
            LogFormat::Parquet => {
                Log::Parquet(output::ParquetLog::create(&dir.join("log.parquet"))?)
            }
            LogFormat::Mcap => Log::Mcap(Box::new(mcap_log::McapLog::create(
                &dir.join("log.mcap"),
                scenario,
            )?)),
        })
    }

    fn write(
        &mut self,
        record: &run::CycleRecord,
        extras: &mcap_log::CycleExtras<'_>,
    ) -> std::io::Result<()> {
        match self {
            Log::Csv(log) => log.write(record),
            Log::Parquet(log) => log.write(record),
            Log::Mcap(log) => log.write(record, extras),
        }
    }

    /// A fault injected at run time: only the MCAP log has a channel for it (the others'
    /// rows show its effects).
    fn fault_injected(
        &mut self,
        t_s: f64,
        fault: &ftc_scenario::ActuatorFault,
    ) -> std::io::Result<()> {
        match self {
            Log::Mcap(log) => log.fault_injected(t_s, fault),
            Log::Csv(_) | Log::Parquet(_) => Ok(()),
        }
    }

    fn finish(self) -> std::io::Result<()> {
        match self {
            Log::Csv(mut log) => log.flush(),
            Log::Parquet(log) => log.finish(),
            Log::Mcap(log) => log.finish(),
        }
    }
}

/// A finished run.
#[derive(Clone, Debug)]
pub struct RunOutcome {
    /// What `summary.json` holds.
    pub summary: Summary,
    /// Simulated cycles.
    pub cycles: u64,
    /// Frames that crossed the bus.
    pub frames: u64,
    /// The run was stopped by a signal before its end (its summary says so too).
    pub interrupted: Option<Interruption>,
}

/// The same scenario without its faults: the reference the deviations are measured against.
pub fn fault_free(loaded: &LoadedScenario) -> LoadedScenario {
    let mut reference = loaded.clone();
    reference.scenario.actuator_fault.clear();
    reference.scenario.sensor_fault.clear();
    reference
}

/// The hash of a simulation's final state: every plant state's bits and the last commands.
pub fn state_hash(sim: &Simulation) -> u64 {
    let commands = sim
        .record()
        .map(|r| r.fcc.commands)
        .unwrap_or(fcc::inputs::PerInput::splat(0.0));
    fnv1a(
        sim.plant()
            .state_bits()
            .into_iter()
            .chain(commands.iter().map(|c| u64::from(c.to_bits()))),
    )
}

/// Flies `loaded` in closed loop (and its fault-free reference, when it has faults), writing
/// the log, the summary and the plots to `options.out` and the frames to `options.candump`.
pub fn run_scenario(loaded: &LoadedScenario, options: &RunOptions) -> anyhow::Result<RunOutcome> {
    let mut sim = Simulation::new(loaded)?;
    let flown = fly(&mut sim, loaded, options);
    // The frame log is closed whole whether the run ended or failed.
    let closed = sim.finish_frame_log();
    let outcome = flown?;
    if let Some(path) = &options.candump {
        closed.map_err(|source| ftc_scenario::output::WriteError {
            path: path.clone(),
            source,
        })?;
    }
    Ok(outcome)
}

fn fly(
    sim: &mut Simulation,
    loaded: &LoadedScenario,
    options: &RunOptions,
) -> anyhow::Result<RunOutcome> {
    let scenario = &loaded.scenario;
    let has_faults = !scenario.actuator_fault.is_empty() || !scenario.sensor_fault.is_empty();
    let mut reference = if has_faults && !options.skip_reference {
        Some(Simulation::new(&fault_free(loaded))?)
    } else {
        None
    };
    let mut assessment = Assessment::new(scenario);
    let mut log = match &options.out {
        Some(dir) => {
            ftc_scenario::output::prepare_dir(dir, "--out")?;
            Some(Log::create(dir, options.log_format, scenario)?)
        }
        None => None,
    };
    if let Some(path) = &options.candump {
        ftc_scenario::output::prepare_file(path, "--candump")?;
        sim.log_frames(ftc_scenario::output::create(path)?);
    }
    if matches!(log, Some(Log::Mcap(_))) {
        sim.keep_cycle_frames();
    }
    // The plotted inputs: the faulty ones, or the inner left aileron of the paper's Fig. 7.
    let plotted = plotted_inputs(&scenario.actuator_fault);
    let mut traces = vec![ChannelTrace::default(); plotted.len()];
    let mut flight = FlightTrace::default();
    let mut reference_flight = FlightTrace::default();
    let bar = options
        .progress
        .then(|| progress_bar(sim.total_cycles(), &scenario.name));
    let mut live = Live::start(
        options.viz.as_ref(),
        options.realtime,
        scenario.fcc_period_s(),
    )?;
    let mut interrupted = None;
    while !sim.finished() {
        if let Some(signal) = options.interrupt.as_ref().and_then(Interrupt::received) {
            interrupted = Some(Interruption {
                signal,
                cycles: sim.cycle(),
                t_s: sim.plant().time_s(),
            });
            break;
        }
        for fault in live.handle_requests(sim.aircraft_mut()) {
            assessment.add_fault(&fault);
            if let Some(log) = log.as_mut() {
                log.fault_injected(sim.plant().time_s(), &fault)?;
            }
        }
        if live.paused {
            live.publish(sim.aircraft());
            live.pace();
            continue;
        }
        let started = std::time::Instant::now();
        let record = *sim.step();
        let step_wall_us = started.elapsed().as_secs_f64() * 1e6;
        let reference_record = reference.as_mut().map(|r| *r.step());
        assessment.observe(
            record.t_s,
            &record.fcc,
            &record.plant,
            reference_record.as_ref().map(|r| &r.plant),
        );
        if let Some(log) = log.as_mut() {
            let extras = mcap_log::CycleExtras {
                cycle: sim.cycle() - 1,
                frames: sim.cycle_frames(),
                step_wall_us,
            };
            log.write(&record, &extras)?;
        }
        if options.out.is_some() {
            for (trace, input) in traces.iter_mut().zip(&plotted) {
                trace.push(&record, *input);
            }
            flight.push(&record);
            if let Some(reference) = &reference_record {
                reference_flight.push(reference);
            }
        }
        if let Some(bar) = &bar {
            if sim.cycle() % 256 == 0 {
                bar.set_position(sim.cycle());
            }
        }
        live.publish(sim.aircraft());
        live.pace();
    }
    if let Some(bar) = bar {
        bar.finish_and_clear();
    }
    let mut summary = assessment.finish(state_hash(sim));
    summary.interrupted = interrupted;
    if let Some(dir) = &options.out {
        if let Some(log) = log.take() {
            log.finish()?;
        }
        let twin = reference.is_some().then_some(&reference_flight);
        write_outputs(dir, &summary, &plotted, &traces, &flight, twin)?;
    }
    Ok(RunOutcome {
        summary,
        cycles: sim.cycle(),
        frames: sim.frames_exchanged(),
        interrupted,
    })
}

/// The bar of a run's cycles, named after its scenario.
fn progress_bar(cycles: u64, name: &str) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::new(cycles);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "{spinner} {msg} [{bar:40}] {percent:>3}% simulated, eta {eta}",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    bar.set_message(name.to_string());
    bar
}

/// `summary.json` and the plots, in `dir`.
fn write_outputs(
    dir: &std::path::Path,
    summary: &Summary,
    plotted: &[Input],
    traces: &[ChannelTrace],
    flight: &FlightTrace,
    reference: Option<&FlightTrace>,
) -> anyhow::Result<()> {
    output::write_summary(&dir.join("summary.json"), summary)?;
    for (trace, input) in traces.iter().zip(plotted) {
        let events = events_of(summary, *input);
        output::plot_channel(
            dir,
            &format!("fdd_{}", input.name()),
            &format!("{}: {}", summary.scenario, input.name()),
            trace,
            &events,
        )?;
    }
    let events = flight_events(summary);
    let plot = output::FlightPlot {
        flight,
        reference,
        events: &events,
    };
    output::plot_flight(dir, &summary.scenario, &plot)
}

/// Every fault's event times for the flight plot, each labelled with its input.
fn flight_events(summary: &Summary) -> Vec<Event> {
    let mut events = Vec::new();
    for input in Input::ALL {
        for event in events_of(summary, input) {
            events.push(Event {
                label: format!("{} {}", input.name(), event.label),
                t: event.t,
            });
        }
    }
    events.sort_by(|a, b| a.t.total_cmp(&b.t));
    events
}

/// The Fig. 7 event times of the faults on `input`.
pub fn events_of(summary: &Summary, input: Input) -> Vec<Event> {
    let mut events = Vec::new();
    for fault in summary.faults.iter().filter(|f| f.actuator == input.name()) {
        let mut add = |label: &str, t: Option<f64>| {
            if let Some(t) = t {
                events.push(Event {
                    label: label.to_string(),
                    t,
                });
            }
        };
        add("t_f,act", Some(fault.t_on));
        add("t_f,det", fault.t_detect);
        add("t_f,id", fault.t_identify);
        add("t_f,dea", fault.t_off);
        add("t_norm", fault.t_reintegrated);
    }
    events
}

/// The inputs a run plots: each faulty one once, in the order of their first fault (a
/// schedule of 1,000 faults alternating over two inputs plots two, not 1,000), or the inner
/// left aileron of the paper's Fig. 7 when there is none.
fn plotted_inputs(faults: &[ftc_scenario::ActuatorFault]) -> Vec<Input> {
    let mut plotted: Vec<Input> = Vec::new();
    for input in faults.iter().map(|f| f.input) {
        if !plotted.contains(&input) {
            plotted.push(input);
        }
    }
    if plotted.is_empty() {
        plotted.push(Input::AileronInnerLeft);
    }
    plotted
}

#[cfg(test)]
mod tests {
    use super::*;
    use ftc_scenario::{ActuatorFault, ActuatorFaultKind};

    #[test]
    fn a_thousand_interleaved_faults_plot_each_input_once() {
        let faults: Vec<ActuatorFault> = (0..1000)
            .map(|k| ActuatorFault {
                input: if k % 2 == 0 {
                    Input::Rudder
                } else {
                    Input::AileronInnerLeft
                },
                kind: ActuatorFaultKind::StuckCurrent,
                t_on_s: k as f64,
                t_off_s: Some(k as f64 + 0.5),
            })
            .collect();
        assert_eq!(
            plotted_inputs(&faults),
            vec![Input::Rudder, Input::AileronInnerLeft]
        );
        assert_eq!(plotted_inputs(&[]), vec![Input::AileronInnerLeft]);
    }
}
