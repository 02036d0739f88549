//! The closed loop: scenarios, the two bus nodes, the run, and what a run writes.
//!
//! - [`nodes`]: the aircraft node (with the cockpit) and the FCC node, which meet only through
//!   bus frames.
//! - [`run`]: the in-process loop over the in-memory bus, one FCC cycle at a time.

pub mod nodes;
pub mod output;
pub mod run;
pub mod summary;

use std::path::PathBuf;

use fcc::inputs::Input;

use crate::sim::output::{ChannelTrace, CsvLog, Event, FlightTrace};
use crate::sim::run::Simulation;
use crate::sim::summary::{fnv1a, Assessment, Summary};
use ftc_scenario::LoadedScenario;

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
}

/// The format of the time-series log.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, clap::ValueEnum)]
pub enum LogFormat {
    /// `log.csv`.
    #[default]
    Csv,
    /// `log.parquet`: columnar, compact, for long runs.
    Parquet,
}

enum Log {
    Csv(CsvLog),
    Parquet(output::ParquetLog),
}

impl Log {
    fn create(dir: &std::path::Path, format: LogFormat) -> std::io::Result<Log> {
        Ok(match format {
            LogFormat::Csv => Log::Csv(CsvLog::create(&dir.join("log.csv"))?),
            LogFormat::Parquet => {
                Log::Parquet(output::ParquetLog::create(&dir.join("log.parquet"))?)
            }
        })
    }

    fn write(&mut self, record: &run::CycleRecord) -> std::io::Result<()> {
        match self {
            Log::Csv(log) => log.write(record),
            Log::Parquet(log) => log.write(record),
        }
    }

    fn finish(self) -> std::io::Result<()> {
        match self {
            Log::Csv(mut log) => log.flush(),
            Log::Parquet(log) => log.finish(),
        }
    }
}

/// The live side of a run (and of a HIL session's aircraft): the visualisation server, the
/// cockpit it may take over, pacing. What it shows is the plant and the FCC as the aircraft
/// side has it from the bus, so `ftc run --viz` and `ftc hil --viz` show the same thing the
/// same way.
pub(crate) struct Live {
    server: Option<crate::viz::VizServer>,
    cockpit: Option<crate::sim::nodes::CockpitInputs>,
    pub(crate) paused: bool,
    realtime: bool,
    period: std::time::Duration,
    start: std::time::Instant,
    paced_cycles: u64,
}

impl Live {
    /// Serves `viz` if given; paces to the wall clock at `period_s` if `realtime`.
    pub(crate) fn start(
        viz: Option<&crate::viz::VizConfig>,
        realtime: bool,
        period_s: f64,
    ) -> anyhow::Result<Live> {
        let server = match viz {
            Some(config) => {
                let server = crate::viz::VizServer::start(config.clone())?;
                eprintln!("visualisation on http://{}", server.local_addr());
                Some(server)
            }
            None => None,
        };
        Ok(Live {
            server,
            cockpit: None,
            paused: false,
            realtime,
            period: std::time::Duration::from_secs_f64(period_s),
            start: std::time::Instant::now(),
            paced_cycles: 0,
        })
    }

    /// Refuses `pause` and `resume` from now on (a HIL session: the FCC keeps its own time).
    pub(crate) fn refuse_pause(&self) {
        if let Some(server) = &self.server {
            server.set_pausable(false);
        }
    }

    /// Applies the requests that arrived; returns the faults injected, for the assessment.
    pub(crate) fn handle_requests(
        &mut self,
        sim: &mut Simulation,
    ) -> Vec<ftc_scenario::ActuatorFault> {
        use crate::viz::Request;
        let mut injected = Vec::new();
        let Some(server) = &self.server else {
            return injected;
        };
        for request in server.drain_requests() {
            let t_s = sim.plant().time_s();
            match request {
                Request::InjectFault(fault) => {
                    match sim.aircraft_mut().plant_mut().inject_fault(fault) {
                        Ok(()) => injected.push(ftc_scenario::ActuatorFault {
                            t_on_s: t_s,
                            ..fault
                        }),
                        Err(e) => eprintln!("fault on {} refused: {e}", fault.input.name()),
                    }
                }
                Request::ClearFault(input) => sim.aircraft_mut().plant_mut().clear_fault(input),
                Request::Pilot(pilot) => {
                    let mut cockpit = self.cockpit.unwrap_or_else(|| sim.scripted_cockpit(t_s));
                    cockpit.pilot = pilot;
                    self.cockpit = Some(cockpit);
                }
                Request::Modes(modes) => {
                    let mut cockpit = self.cockpit.unwrap_or_else(|| sim.scripted_cockpit(t_s));
                    cockpit.modes = modes;
                    self.cockpit = Some(cockpit);
                }
                Request::Pause => self.paused = true,
                Request::Resume => {
                    self.paused = false;
                    // Pacing restarts from now: the pause is not made up for by running fast.
                    self.start = std::time::Instant::now();
                    self.paced_cycles = 0;
                }
            }
        }
        if self.cockpit.is_some() {
            sim.set_cockpit(self.cockpit);
        }
        injected
    }

    /// Hands the server the present frame: the plant now, the FCC as its frames brought it,
    /// the cockpit as the aircraft last sent it.
    pub(crate) fn publish(&self, sim: &Simulation) {
        let Some(server) = &self.server else {
            return;
        };
        let plant = sim.plant();
        let cockpit = sim.last_cockpit();
        let fcc = crate::viz::FccView {
            commands: sim.aircraft().applied(),
            monitor: sim.aircraft().monitor(),
        };
        let snapshot = crate::viz::Snapshot::new(
            plant.time_s(),
            &plant.state(),
            &fcc,
            &cockpit.pilot,
            &cockpit.modes,
            self.paused,
        )
        .with_faults(&plant.active_faults());
        server.publish(&snapshot);
    }

    /// Sleeps to the next absolute deadline when paced (never accumulating drift).
    pub(crate) fn pace(&mut self) {
        if self.realtime || self.paused {
            let pause_poll = std::time::Duration::from_millis(20);
            if self.paused {
                std::thread::sleep(pause_poll);
                return;
            }
            self.paced_cycles += 1;
            let due = self.start + self.period.mul_f64(self.paced_cycles as f64);
            if let Some(wait) = due.checked_duration_since(std::time::Instant::now()) {
                std::thread::sleep(wait);
            }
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
        .unwrap_or([0.0; fcc::inputs::INPUT_COUNT]);
    fnv1a(
        sim.plant()
            .state_bits()
            .into_iter()
            .chain(commands.iter().map(|c| u64::from(c.to_bits()))),
    )
}

/// Flies `loaded` in closed loop (and its fault-free reference, when it has faults), writing
/// the log, the summary and the plots to `options.out`.
pub fn run_scenario(loaded: &LoadedScenario, options: &RunOptions) -> anyhow::Result<RunOutcome> {
    let scenario = &loaded.scenario;
    let mut sim = Simulation::new(loaded)?;
    let has_faults = !scenario.actuator_fault.is_empty() || !scenario.sensor_fault.is_empty();
    let mut reference = if has_faults && !options.skip_reference {
        Some(Simulation::new(&fault_free(loaded))?)
    } else {
        None
    };
    let mut assessment = Assessment::new(scenario);
    let mut log = match &options.out {
        Some(dir) => {
            std::fs::create_dir_all(dir)
                .map_err(|e| anyhow::anyhow!("{}: cannot create: {e}", dir.display()))?;
            Some(Log::create(dir, options.log_format)?)
        }
        None => None,
    };
    // The plotted inputs: the faulty ones, or the inner left aileron of the paper's Fig. 7.
    let mut plotted: Vec<Input> = scenario.actuator_fault.iter().map(|f| f.input).collect();
    plotted.dedup();
    if plotted.is_empty() {
        plotted.push(Input::AileronInnerLeft);
    }
    let mut traces = vec![ChannelTrace::default(); plotted.len()];
    let mut flight = FlightTrace::default();
    let bar = if options.progress {
        let bar = indicatif::ProgressBar::new(sim.total_cycles());
        bar.set_style(
            indicatif::ProgressStyle::with_template(
                "{spinner} {msg} [{bar:40}] {percent:>3}% simulated, eta {eta}",
            )
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        bar.set_message(scenario.name.clone());
        Some(bar)
    } else {
        None
    };
    let mut live = Live::start(
        options.viz.as_ref(),
        options.realtime,
        scenario.fcc_period_s(),
    )?;
    while !sim.finished() {
        for fault in live.handle_requests(&mut sim) {
            assessment.add_fault(&fault);
        }
        if live.paused {
            live.publish(&sim);
            live.pace();
            continue;
        }
        let record = *sim.step();
        let reference_record = reference.as_mut().map(|r| *r.step());
        assessment.observe(&record, reference_record.as_ref());
        if let Some(log) = log.as_mut() {
            log.write(&record)?;
        }
        if options.out.is_some() {
            for (trace, input) in traces.iter_mut().zip(&plotted) {
                trace.push(&record, *input);
            }
            flight.push(&record);
        }
        if let Some(bar) = &bar {
            if sim.cycle() % 256 == 0 {
                bar.set_position(sim.cycle());
            }
        }
        live.publish(&sim);
        live.pace();
    }
    if let Some(bar) = bar {
        bar.finish_and_clear();
    }
    let summary = assessment.finish(state_hash(&sim));
    if let Some(dir) = &options.out {
        if let Some(log) = log.take() {
            log.finish()?;
        }
        output::write_summary(&dir.join("summary.json"), &summary)?;
        for (trace, input) in traces.iter().zip(&plotted) {
            let events = events_of(&summary, *input);
            output::plot_channel(
                dir,
                &format!("fdd_{}", input.name()),
                &format!("{}: {}", scenario.name, input.name()),
                trace,
                &events,
            )?;
        }
        output::plot_flight(dir, &scenario.name, &flight)?;
    }
    Ok(RunOutcome {
        summary,
        cycles: sim.cycle(),
        frames: sim.frames_exchanged(),
    })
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
