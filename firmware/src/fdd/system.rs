//! The FDD system: the bank of channels a [`FddConfig`] declares, run once per FCC cycle.
//!
//! A cycle has two phases, because the controller needs this cycle's fault decisions before it
//! computes this cycle's commands, while the actuator models need those commands to predict the
//! next sample:
//! 1. [`FddSystem::observe`] takes the measured positions u_ac,k and runs residual generation,
//!    evaluation, decision, isolation, supervision and identification; the residual at step k
//!    depends only on commands up to k − 1, so nothing is missing;
//! 2. [`FddSystem::commit`] takes the commands u_k the FCC sends and advances every model.
//!
//! A position that is missing (NaN) holds its channel's evaluation. Missing for longer than the
//! signal timeout, it counts as a fault indication: a silent actuator node is a failed actuator.
//! More than half the positions missing in one cycle is one common cause instead (the bus, the
//! feedback path): while it lasts no channel's lost signal counts ([`FddSystem::feedback_lost`]).
//! So does a surface's oscillation counted by its [`OscillationMonitor`]. A surface identified
//! as oscillating is passivated (its actuator's damping mode, which the FCC commands): its
//! identification is kept and it stays excluded, since the damped surface no longer shows
//! whether the fault has gone.

use crate::fdd::config::{ConfigError, EvaluatorConfig, FddConfig, IsolationConfig};
use crate::fdd::decision::{decide, isolate_strong, DecisionVector, Isolation, SignatureMatrix};
use crate::fdd::evaluation::{Evaluator, NarendraEvaluator, SlidingWindowEvaluator};
use crate::fdd::identification::{IdentifiedFault, Identifier};
use crate::fdd::oscillation::OscillationMonitor;
use crate::fdd::residual::{beyond, ResidualGenerator};
use crate::fdd::supervision::{samples_in, Supervisor};
use crate::fdd::MAX_CHANNELS;
use crate::health::HealthState;
use crate::inputs::{ActuatorSpec, Input, InputKind, PerInput};
use crate::time::Instant;

/// One channel's command and measured position at one sample, for offline replay.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ChannelSample {
    /// The command u_k.
    pub command: f32,
    /// The measured position u_ac,k.
    pub measured: f32,
}

/// What one channel reports after a cycle: the signals of the source document's Fig. 2 and the
/// fault monitoring display.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ChannelStatus {
    /// The monitored input.
    pub input: Input,
    /// The supervised state.
    pub state: HealthState,
    /// The applied input ũ of the last committed command.
    pub applied: f32,
    /// The model's prediction ŷ_k.
    pub predicted: f32,
    /// The residual r_k.
    pub residual: f32,
    /// The evaluation signal θ_k.
    pub theta: f32,
    /// The threshold J_th.
    pub threshold: f32,
    /// The decision i_k of eq. (5) (true also while the signal is lost past its timeout).
    pub decision: bool,
    /// Isolation attributes the fault to this channel's device.
    pub indicated: bool,
    /// The position measurement has been missing for longer than the signal timeout.
    pub signal_lost: bool,
    /// The oscillatory-failure monitor counts an oscillation (part of the decision).
    pub oscillating: bool,
    /// The actuator is to be held in its damping mode: an oscillation identified while
    /// excluded. Latched for the rest of the flight.
    pub passivated: bool,
    /// The identified fault, once identification has a result.
    pub identified: Option<IdentifiedFault>,
    /// When the current or last fault was first indicated.
    pub t_detected: Option<Instant>,
    /// When it was confirmed and isolated.
    pub t_isolated: Option<Instant>,
    /// When it was identified with confidence.
    pub t_identified: Option<Instant>,
    /// When it was reported cleared.
    pub t_cleared: Option<Instant>,
}

#[derive(Clone, Debug)]
struct Channel {
    input: Input,
    threshold: f32,
    generator: ResidualGenerator,
    evaluator: Evaluator,
    supervisor: Supervisor,
    identifier: Identifier,
    oscillation: Option<OscillationMonitor>,
    timeout_samples: u32,
    missing_samples: u32,
    clear_samples: usize,
}

/// The running FDD system.
#[derive(Clone, Debug)]
pub struct FddSystem {
    channels: heapless::Vec<Channel, MAX_CHANNELS>,
    status: heapless::Vec<ChannelStatus, MAX_CHANNELS>,
    signatures: Option<(SignatureMatrix, heapless::Vec<usize, 32>)>,
    decision: DecisionVector,
    isolation: Isolation,
    feedback_lost: bool,
}

impl FddSystem {
    /// Builds the bank `config` declares, after validating it.
    pub fn new(config: &FddConfig) -> Result<Self, ConfigError> {
        config.validate()?;
        let ts = config.ts_s;
        let mut channels = heapless::Vec::new();
        let mut status = heapless::Vec::new();
        for c in &config.channels {
            let spec = ActuatorSpec::from(&c.actuator);
            let evaluator = match c.evaluator {
                EvaluatorConfig::SlidingWindow {
                    alpha,
                    beta,
                    window_s,
                } => Evaluator::SlidingWindow(
                    SlidingWindowEvaluator::new(alpha, beta, window_s, ts)
                        .map_err(|e| ConfigError::Evaluator(c.input, e))?,
                ),
                EvaluatorConfig::Narendra { alpha, beta, gamma } => Evaluator::Narendra(
                    NarendraEvaluator::new(alpha, beta, gamma, ts)
                        .map_err(|e| ConfigError::Evaluator(c.input, e))?,
                ),
            };
            let window = samples_in(c.identification_window_s, ts) as usize;
            let channel = Channel {
                input: c.input,
                threshold: c.threshold,
                generator: ResidualGenerator::new(&spec, c.actuator.tau_uncertainty, ts),
                evaluator,
                supervisor: Supervisor::new(
                    samples_in(c.confirmation_s, ts),
                    samples_in(c.clear_dwell_s, ts),
                ),
                identifier: if c.input.kind() == InputKind::Throttle {
                    Identifier::engine(window, ts, c.noise_sigma)
                } else {
                    Identifier::new(window, ts, c.noise_sigma, spec.min, spec.max)
                },
                oscillation: (config.oscillation.enabled && c.input.is_surface())
                    .then(|| OscillationMonitor::new(&config.oscillation, ts)),
                timeout_samples: samples_in(config.signal_timeout_s, ts),
                missing_samples: 0,
                clear_samples: samples_in(c.clear_dwell_s, ts) as usize,
            };
            // Cannot fail: validation bounds the channel count by the capacity.
            let _ = channels.push(channel);
            let _ = status.push(ChannelStatus {
                input: c.input,
                state: HealthState::Healthy,
                applied: 0.0,
                predicted: 0.0,
                residual: 0.0,
                theta: 0.0,
                threshold: c.threshold,
                decision: false,
                indicated: false,
                signal_lost: false,
                oscillating: false,
                passivated: false,
                identified: None,
                t_detected: None,
                t_isolated: None,
                t_identified: None,
                t_cleared: None,
            });
        }
        let signatures = match (&config.isolation, config.signature_matrix()?) {
            (IsolationConfig::Weak { faults }, Some(matrix)) => {
                let mut owners = heapless::Vec::new();
                for fault in faults {
                    let owner = config
                        .channels
                        .iter()
                        .position(|c| c.input == fault.input)
                        .ok_or(ConfigError::SignatureInput(fault.input))?;
                    let _ = owners.push(owner);
                }
                Some((matrix, owners))
            }
            _ => None,
        };
        Ok(Self {
            channels,
            status,
            signatures,
            decision: DecisionVector::NONE,
            isolation: Isolation::NoFault,
            feedback_lost: false,
        })
    }

    /// Moves the stops the identifiers know to `limits` (min, max per input, indexed like
    /// [`Input::ALL`]): the actuator's travel now, where it is scheduled. The residual models
    /// keep their configured limits: the FCC's commands stay inside the narrowed travel, so
    /// the model's clamp never acts between the two.
    pub fn set_travel_limits(&mut self, limits: &PerInput<(f32, f32)>) {
        for channel in self.channels.iter_mut() {
            let (min, max) = limits[channel.input];
            channel.identifier.set_travel(min, max);
        }
    }

    /// Phase 1 of a cycle at `now`: the measured positions u_ac,k of all inputs (indexed like
    /// [`Input::ALL`]; unmonitored entries are ignored).
    pub fn observe(&mut self, now: Instant, positions: &PerInput<f32>) -> &[ChannelStatus] {
        let mut decision = DecisionVector::NONE;
        let missing_now = self
            .channels
            .iter()
            .filter(|channel| !positions[channel.input].is_finite())
            .count();
        self.feedback_lost = missing_now > self.channels.len() / 2;
        for (k, (channel, status)) in self.channels.iter_mut().zip(&mut self.status).enumerate() {
            let measured = positions[channel.input];
            if measured.is_finite() {
                channel.missing_samples = 0;
            } else {
                channel.missing_samples = channel.missing_samples.saturating_add(1);
            }
            // An infinite reading is as unusable as a missing one.
            let usable = if measured.is_finite() {
                measured
            } else {
                f32::NAN
            };
            let (predicted, residual, bound) = channel.generator.observe(usable);
            // The band the model's uncertainty explains guards the declaration of a fault;
            // once one is isolated, the judgement that it has gone reads the whole residual,
            // as strict as before the band existed.
            let evaluated = if status.state.excluded() {
                residual
            } else {
                beyond(residual, bound)
            };
            let theta = channel.evaluator.update(evaluated);
            // More than half the positions gone in one cycle is the bus or the feedback path,
            // one common cause: no actuator is blamed for it (each channel holds, as a
            // position missing for less than the timeout does).
            status.signal_lost =
                !self.feedback_lost && channel.missing_samples > channel.timeout_samples;
            status.oscillating = channel
                .oscillation
                .as_mut()
                .is_some_and(|monitor| monitor.update(evaluated));
            status.decision =
                decide(theta, channel.threshold) || status.signal_lost || status.oscillating;
            status.predicted = predicted;
            status.residual = residual;
            status.theta = theta;
            decision.set(k, status.decision);
        }
        self.decision = decision;
        self.isolation = match &self.signatures {
            None => isolate_strong(decision),
            Some((matrix, _)) => matrix.isolate(decision),
        };
        for (k, status) in self.status.iter_mut().enumerate() {
            status.indicated = match self.isolation {
                Isolation::NoFault | Isolation::Unmatched(_) => false,
                Isolation::Channels(set) => set.get(k),
                Isolation::Signature { column } => self
                    .signatures
                    .as_ref()
                    .and_then(|(_, owners)| owners.get(column))
                    .is_some_and(|&owner| owner == k),
            };
        }
        for (channel, status) in self.channels.iter_mut().zip(&mut self.status) {
            supervise(channel, status, now, positions);
        }
        &self.status
    }

    /// True if the last [`FddSystem::observe`] lacked more than half the positions: a common
    /// cause (the bus, the feedback path), for which no channel's lost signal counts.
    pub fn feedback_lost(&self) -> bool {
        self.feedback_lost
    }

    /// Phase 2 of a cycle: the commands u_k sent this cycle (indexed like [`Input::ALL`]).
    pub fn commit(&mut self, commands: &PerInput<f32>) {
        for (channel, status) in self.channels.iter_mut().zip(&mut self.status) {
            status.applied = channel.generator.commit(commands[channel.input]);
        }
    }

    /// Both phases for offline replay: `samples` holds each configured channel's command and
    /// measured position, in configuration order.
    pub fn step(&mut self, now: Instant, samples: &[ChannelSample]) -> &[ChannelStatus] {
        let mut positions = PerInput::splat(f32::NAN);
        let mut commands = PerInput::splat(f32::NAN);
        for (channel, sample) in self.channels.iter().zip(samples) {
            positions[channel.input] = sample.measured;
            commands[channel.input] = sample.command;
        }
        self.observe(now, &positions);
        self.commit(&commands);
        &self.status
    }

    /// Every channel's status after the last cycle, in configuration order.
    pub fn status(&self) -> &[ChannelStatus] {
        &self.status
    }

    /// The status of the channel monitoring `input`, if it is monitored.
    pub fn channel_status(&self, input: Input) -> Option<&ChannelStatus> {
        self.status.iter().find(|s| s.input == input)
    }

    /// The decision vector i of the last cycle (bit k for channel k in configuration order).
    pub fn decision(&self) -> DecisionVector {
        self.decision
    }

    /// The isolation outcome of the last cycle.
    pub fn isolation(&self) -> Isolation {
        self.isolation
    }
}

fn supervise(
    channel: &mut Channel,
    status: &mut ChannelStatus,
    now: Instant,
    positions: &PerInput<f32>,
) {
    let at_rest = channel.identifier.at_rest(channel.clear_samples);
    // A passivated surface is held excluded with what it was identified as.
    let indicated = status.indicated || status.passivated;
    let transitions = channel.supervisor.update(now, indicated, at_rest);
    if transitions.detected {
        channel.identifier.reset();
        status.identified = None;
        status.t_identified = None;
    }
    let state = channel.supervisor.state();
    // Identified too: the window then keeps the latest samples for the test of rest.
    if !status.passivated
        && matches!(
            state,
            HealthState::Detected | HealthState::Isolated | HealthState::Identified
        )
    {
        let measured = positions[channel.input];
        if let Some(result) = channel.identifier.push(now, measured, status.predicted) {
            status.identified = Some(result);
        }
    }
    if state == HealthState::Isolated && status.identified.is_some_and(|fault| fault.confident) {
        channel.supervisor.identified();
        status.t_identified = Some(now);
    }
    status.passivated |= channel.oscillation.is_some()
        && state == HealthState::Identified
        && status.identified.is_some_and(|fault| {
            fault.confident && fault.fault_type == crate::health::FaultType::Oscillatory
        });
    status.state = channel.supervisor.state();
    status.t_detected = channel.supervisor.t_detected();
    status.t_isolated = channel.supervisor.t_isolated();
    status.t_cleared = channel.supervisor.t_cleared();
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::health::FaultType;

    extern crate std;
    use std::vec::Vec;

    const TS: f32 = 0.01;
    const PERIOD_US: u64 = 10_000;

    use crate::fdd::test_noise::Noise;

    /// A healthy first-order actuator with limits, or a faulty one, driven at the FCC rate.
    struct Actuator {
        input: Input,
        position: f64,
        applied: crate::fdd::residual::InputNonlinearity,
    }

    enum Fault {
        None,
        StuckAt(f64),
        Runaway(f64),
        Oscillation { amplitude: f64, hz: f64 },
    }

    impl Actuator {
        fn new(input: Input) -> Self {
            Self {
                input,
                position: 0.0,
                applied: crate::fdd::residual::InputNonlinearity::new(input.actuator(), TS),
            }
        }
        /// The measured position at this step.
        fn measure(&self, t: f64, fault: &Fault) -> f32 {
            let healthy = self.position;
            let measured = match *fault {
                Fault::None => healthy,
                Fault::StuckAt(p) => p,
                Fault::Runaway(rate) => {
                    let spec = self.input.actuator();
                    (rate * t).clamp(f64::from(spec.min), f64::from(spec.max))
                }
                Fault::Oscillation { amplitude, hz } => {
                    healthy + amplitude * (2.0 * core::f64::consts::PI * hz * t).sin()
                }
            };
            measured as f32
        }

        /// Advances over one FCC period with the command sent at this step.
        fn advance(&mut self, command: f32) {
            let u = f64::from(self.applied.apply(command));
            let a = (-f64::from(TS) / f64::from(self.input.actuator().tau_s)).exp();
            self.position = a * self.position + (1.0 - a) * u;
        }
    }

    struct Run {
        statuses: Vec<Vec<ChannelStatus>>,
    }

    /// Drives every surface with a manoeuvre-like command; `faulty` gets `fault` from t_on.
    fn run(faulty: Input, fault: Fault, t_on: f64, seconds: f64, seed: u64) -> Run {
        let mut fdd = FddSystem::new(&FddConfig::standard(TS)).unwrap();
        let mut actuators: Vec<Actuator> = Input::ALL.iter().map(|&i| Actuator::new(i)).collect();
        let mut noise = Noise(seed);
        let mut statuses = Vec::new();
        let steps = (seconds / f64::from(TS)) as u64;
        for k in 0..steps {
            let t = k as f64 * f64::from(TS);
            let mut commands = PerInput::splat(0f32);
            let mut positions = PerInput::splat(0f32);
            for (n, actuator) in actuators.iter_mut().enumerate() {
                let spec = actuator.input.actuator();
                let centre = 0.5 * (spec.min + spec.max);
                let span = 0.3 * (spec.max - spec.min);
                // Each input follows its own slow manoeuvre, like a rolling, pitching aircraft.
                commands[actuator.input] = centre + span * libm::sinf(0.7 * t as f32 + n as f32);
                let active = actuator.input == faulty && t >= t_on;
                let f = if active { &fault } else { &Fault::None };
                let sigma = if actuator.input.is_surface() {
                    1.7e-4
                } else {
                    1e-3
                };
                positions[actuator.input] = actuator.measure(t, f) + noise.next(sigma);
            }
            let now = Instant::of_step(k, PERIOD_US);
            let status = fdd.observe(now, &positions).to_vec();
            // The FCC sends no command to an excluded device (the source document's u = 0).
            for s in &status {
                if s.state.excluded() {
                    commands[s.input] = 0.0;
                }
            }
            fdd.commit(&commands);
            for (actuator, &command) in actuators.iter_mut().zip(&commands) {
                actuator.advance(command);
            }
            statuses.push(status);
        }
        Run { statuses }
    }

    fn secs(t: Option<Instant>) -> f64 {
        t.map(Instant::as_secs_f64).unwrap_or(f64::NAN)
    }

    fn check_only(run: &Run, faulty: Input) -> ChannelStatus {
        for step in &run.statuses {
            for s in step {
                if s.input != faulty {
                    assert_eq!(
                        s.state,
                        HealthState::Healthy,
                        "false alarm on {}",
                        s.input.name()
                    );
                }
            }
        }
        *run.statuses
            .last()
            .unwrap()
            .iter()
            .find(|s| s.input == faulty)
            .unwrap()
    }

    #[test]
    fn healthy_bank_with_noise_gives_no_alarm() {
        let run = run(Input::Rudder, Fault::None, 0.0, 60.0, 11);
        let last = check_only(&run, Input::Rudder);
        assert_eq!(last.state, HealthState::Healthy);
        // And the evaluation stays far below its threshold.
        let worst = run
            .statuses
            .iter()
            .flat_map(|s| {
                s.iter()
                    .filter(|c| c.input.is_surface())
                    .map(|c| c.theta / c.threshold)
            })
            .fold(0.0f32, f32::max);
        assert!(worst < 0.1, "theta reached {worst} of the threshold");
    }

    #[test]
    fn stuck_aileron_detected_isolated_identified_within_a_tenth_of_a_degree() {
        let stuck = 4.0f64.to_radians();
        let run = run(
            Input::AileronInnerLeft,
            Fault::StuckAt(stuck),
            10.0,
            14.0,
            3,
        );
        let s = check_only(&run, Input::AileronInnerLeft);
        assert_eq!(s.state, HealthState::Identified);
        let detected = secs(s.t_detected);
        assert!((10.0..10.3).contains(&detected), "detected at {detected}");
        assert!(secs(s.t_isolated) - detected <= 0.06);
        let fault = s.identified.unwrap();
        assert_eq!(fault.fault_type, FaultType::Stuck);
        assert!(fault.confident);
        assert!(
            (f64::from(fault.value) - stuck).abs() < 0.1f64.to_radians(),
            "identified {} deg",
            f64::from(fault.value).to_degrees()
        );
        // One full 1 s window after detection, and one re-evaluation 8 samples later.
        assert!(secs(s.t_identified) <= detected + 1.0 + 0.08 + 1e-9);
    }

    #[test]
    fn runaway_elevator_identified_with_its_rate() {
        let rate = 2.0f64.to_radians();
        let run = run(Input::ElevatorRight, Fault::Runaway(rate), 5.0, 9.0, 5);
        let s = check_only(&run, Input::ElevatorRight);
        assert!(s.state.excluded());
        let fault = s.identified.unwrap();
        assert_eq!(fault.fault_type, FaultType::Runaway);
        assert!(
            (f64::from(fault.value) - rate).abs() < 0.1 * rate,
            "{}",
            fault.value
        );
    }

    #[test]
    fn oscillating_spoiler_identified_with_amplitude_and_frequency() {
        let fault = Fault::Oscillation {
            amplitude: 1.0f64.to_radians(),
            hz: 2.0,
        };
        let run = run(Input::SpoilerRight4, fault, 3.0, 7.0, 9);
        let s = check_only(&run, Input::SpoilerRight4);
        let fault = s.identified.unwrap();
        assert_eq!(fault.fault_type, FaultType::Oscillatory);
        // Identified while excluded: passivated, and held identified.
        assert!(s.passivated && s.state == HealthState::Identified);
        assert!(
            (fault.frequency_hz - 2.0).abs() < 0.3,
            "{}",
            fault.frequency_hz
        );
        assert!(
            (fault.value.to_degrees() - 1.0).abs() < 0.15,
            "{}",
            fault.value
        );
    }

    #[test]
    fn fault_that_goes_away_is_cleared_after_the_dwell() {
        // Stuck at 3 degrees from 2 s to 4 s. Once excluded the device is commanded to 0, so
        // when it is freed it returns to 0 with the model and the residual vanishes.
        let mut fdd = FddSystem::new(&FddConfig::standard(TS)).unwrap();
        let mut actuator = Actuator::new(Input::Rudder);
        let mut cleared = None;
        for k in 0..800u64 {
            let t = k as f64 * f64::from(TS);
            let excluded = fdd
                .channel_status(Input::Rudder)
                .is_some_and(|s| s.state.excluded());
            let command = if excluded { 0.0 } else { 0.1 };
            let fault = if (2.0..4.0).contains(&t) {
                Fault::StuckAt(3f64.to_radians())
            } else {
                Fault::None
            };
            let mut positions = PerInput::splat(0f32);
            positions[Input::Rudder] = actuator.measure(t, &fault);
            actuator.advance(command);
            let mut commands = PerInput::splat(0f32);
            commands[Input::Rudder] = command;
            let now = Instant::of_step(k, PERIOD_US);
            fdd.observe(now, &positions);
            fdd.commit(&commands);
            let s = fdd.channel_status(Input::Rudder).unwrap();
            if s.state == HealthState::Cleared && cleared.is_none() {
                cleared = Some(now);
            }
        }
        let s = *fdd.channel_status(Input::Rudder).unwrap();
        assert!(secs(s.t_detected) < 2.1);
        // Freed at 4 s: the residual vanishes at once, θ once the 0.5 s window has emptied,
        // then 1 s of dwell. Never cleared before.
        let t_norm = secs(cleared);
        assert!((5.45..5.55).contains(&t_norm), "cleared at {t_norm}");
        assert_eq!(s.state, HealthState::Cleared);
    }

    #[test]
    fn silent_actuator_node_is_a_failed_actuator_and_garbage_never_panics() {
        let mut fdd = FddSystem::new(&FddConfig::standard(TS)).unwrap();
        let mut positions = PerInput::splat(0f32);
        let commands = PerInput::splat(0f32);
        for k in 0..50u64 {
            positions[Input::Stabilizer] = f32::NAN;
            positions[Input::Rudder] = if k % 2 == 0 { f32::INFINITY } else { 0.0 };
            fdd.observe(Instant::of_step(k, PERIOD_US), &positions);
            fdd.commit(&commands);
        }
        let s = fdd.channel_status(Input::Stabilizer).unwrap();
        assert!(s.signal_lost && s.state.excluded());
        // 0.1 s of timeout, then a 0.05 s confirmation.
        assert!(
            (0.10..0.17).contains(&secs(s.t_isolated)),
            "{}",
            secs(s.t_isolated)
        );
        // Intermittent garbage on the rudder is neither a crash nor a lost signal.
        assert!(!fdd.channel_status(Input::Rudder).unwrap().signal_lost);
        let garbage = [
            f32::NAN,
            f32::INFINITY,
            -f32::INFINITY,
            f32::MAX,
            -0.0,
            1e-45,
        ];
        for (k, g) in garbage.iter().cycle().take(600).enumerate() {
            fdd.observe(Instant::of_step(k as u64, PERIOD_US), &PerInput::splat(*g));
            fdd.commit(&PerInput::splat(*g));
        }
    }

    #[test]
    fn positions_lost_all_at_once_are_one_common_cause_and_blame_no_actuator() {
        let mut fdd = FddSystem::new(&FddConfig::standard(TS)).unwrap();
        let commands = PerInput::splat(0f32);
        let mut positions = PerInput::splat(0f32);
        for k in 0..20u64 {
            fdd.observe(Instant::of_step(k, PERIOD_US), &positions);
            fdd.commit(&commands);
        }
        // One second without any position: ten times the signal timeout.
        for k in 20..120u64 {
            fdd.observe(Instant::of_step(k, PERIOD_US), &PerInput::splat(f32::NAN));
            fdd.commit(&commands);
            assert!(fdd.feedback_lost());
        }
        assert!(fdd
            .status()
            .iter()
            .all(|s| !s.signal_lost && !s.state.excluded()));
        // Back, all but the stabilizer's: that one alone is missing, and is isolated.
        positions[Input::Stabilizer] = f32::NAN;
        for k in 120..150u64 {
            fdd.observe(Instant::of_step(k, PERIOD_US), &positions);
            fdd.commit(&commands);
        }
        assert!(!fdd.feedback_lost());
        let excluded: heapless::Vec<Input, 24> = fdd
            .status()
            .iter()
            .filter(|s| s.state.excluded())
            .map(|s| s.input)
            .collect();
        assert_eq!(excluded.as_slice(), &[Input::Stabilizer]);
    }

    #[test]
    fn weak_isolation_excludes_the_matched_device_only() {
        use crate::fdd::config::{IsolationConfig, SignatureFault};
        let mut config = FddConfig::standard(TS);
        config.channels.truncate(3);
        // Channel 0's residual alone responds to fault "aileron_outer_left", channels 1 and 2
        // together to "aileron_inner_left".
        config.isolation = IsolationConfig::Weak {
            faults: heapless::Vec::from_slice(&[
                SignatureFault {
                    input: Input::AileronOuterLeft,
                    signature: 0b001,
                },
                SignatureFault {
                    input: Input::AileronInnerLeft,
                    signature: 0b110,
                },
            ])
            .unwrap(),
        };
        let mut fdd = FddSystem::new(&config).unwrap();
        let commands = PerInput::splat(0f32);
        let mut positions = PerInput::splat(0f32);
        // Channels 1 and 2 off by 2 degrees: matches the second column.
        positions[Input::AileronOuterRight] = 0.035;
        positions[Input::AileronInnerLeft] = 0.035;
        for k in 0..20u64 {
            fdd.observe(Instant::of_step(k, PERIOD_US), &positions);
            fdd.commit(&commands);
        }
        assert_eq!(fdd.isolation(), Isolation::Signature { column: 1 });
        let states: Vec<_> = fdd.status().iter().map(|s| s.state).collect();
        assert_eq!(states[0], HealthState::Healthy);
        assert_eq!(states[1], HealthState::Healthy);
        assert!(states[2].excluded());
        // Channel 1 alone matches no column: detected, not isolated.
        let mut fdd = FddSystem::new(&config).unwrap();
        positions[Input::AileronInnerLeft] = 0.0;
        for k in 0..20u64 {
            fdd.observe(Instant::of_step(k, PERIOD_US), &positions);
            fdd.commit(&commands);
        }
        assert!(matches!(fdd.isolation(), Isolation::Unmatched(v) if v.bits() == 0b010));
        assert!(fdd.status().iter().all(|s| s.state == HealthState::Healthy));
    }
}
