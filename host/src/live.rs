//! The live side of a closed loop (`ftc run --viz`, `ftc hil --viz`): the visualisation server,
//! the cockpit a pilot at the web page may take over, and pacing to the wall clock.
//!
//! It acts on the aircraft's side only: faults from the panel go to the plant, the pilot's
//! inputs and modes to the cockpit (and from there to the FCC in the cockpit frames). What it
//! shows is the plant and the FCC as the aircraft has it from the bus, so the in-process run
//! and a HIL session show the same thing the same way.

use ftc_scenario::error::InputError;
use ftc_scenario::ActuatorFault;

use crate::aircraft::{Aircraft, CockpitInputs};

/// The live side of a run (and of a HIL session's aircraft): the visualisation server, the
/// cockpit it may take over, pacing. What it shows is the plant and the FCC as the aircraft
/// side has it from the bus, so `ftc run --viz` and `ftc hil --viz` show the same thing the
/// same way.
pub(crate) struct Live {
    server: Option<crate::viz::VizServer>,
    cockpit: Option<CockpitInputs>,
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
                let server = crate::viz::VizServer::start(config.clone()).map_err(|e| {
                    use crate::viz::VizError;
                    // A bad origin or a missing token is the command line's to fix.
                    match e {
                        VizError::TokenRequired(_) | VizError::BadOrigin(_) => {
                            anyhow::Error::from(InputError::new(format!("--viz: {e}")))
                        }
                        VizError::Io { .. } => e.into(),
                    }
                })?;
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
    pub(crate) fn handle_requests(&mut self, aircraft: &mut Aircraft) -> Vec<ActuatorFault> {
        use crate::viz::Request;
        let mut injected = Vec::new();
        let Some(server) = &self.server else {
            return injected;
        };
        for request in server.drain_requests() {
            let t_s = aircraft.plant().time_s();
            match request {
                Request::InjectFault(fault) => {
                    match aircraft.node_mut().plant_mut().inject_fault(fault) {
                        Ok(()) => injected.push(ActuatorFault {
                            t_on_s: t_s,
                            ..fault
                        }),
                        Err(e) => eprintln!("fault on {} refused: {e}", fault.input.name()),
                    }
                }
                Request::ClearFault(input) => aircraft.node_mut().plant_mut().clear_fault(input),
                // The first live input takes the cockpit over from the script where it stands.
                Request::Pilot(pilot) => {
                    let scripted = || aircraft.scripted_cockpit(t_s);
                    self.cockpit.get_or_insert_with(scripted).pilot = pilot;
                }
                Request::Modes(modes) => {
                    let scripted = || aircraft.scripted_cockpit(t_s);
                    self.cockpit.get_or_insert_with(scripted).modes = modes;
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
            aircraft.set_cockpit(self.cockpit);
        }
        injected
    }

    /// Hands the server the present frame: the plant now, the FCC as its frames brought it,
    /// the cockpit as the aircraft last sent it.
    pub(crate) fn publish(&self, aircraft: &Aircraft) {
        let Some(server) = &self.server else {
            return;
        };
        let plant = aircraft.plant();
        let cockpit = aircraft.last_cockpit();
        let fcc = crate::viz::FccView {
            commands: aircraft.node().applied(),
            monitor: aircraft.node().monitor(),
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
