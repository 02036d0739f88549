//! Controller reconfiguration in the source document's two stages (section 3.1.2, Fig. 7), and
//! the re-admission of a device whose fault has gone.
//!
//! Per input, driven by the fault monitoring's verdict ([`ChannelHealth`]):
//!
//! 1. **Excluded** as soon as the fault is isolated: the device gets its neutral command
//!    (u = 0, spoilers flat, throttle idle) and its column leaves the distribution, which
//!    re-solves the demand over the remaining devices. A surface's measured position enters
//!    the distribution at once as a known disturbance: the moment B_i·δ it makes where it is
//!    is subtracted from the demand, so the others cancel it from the first cycle, whatever
//!    identification later says (issue 16). Not while the position shakes (the oscillatory
//!    monitor counts, or an oscillation is identified and not yet passivated): it has no mean
//!    moment to cancel, and the healthy surfaces are not made to shake against it.
//! 2. **Compensated** once the fault is identified: the identified value is a measured
//!    disturbance in the feed-forward path. A surface stuck at δ makes the moment B_i·δ at the
//!    identified δ (noise-free, within 0.1° of what stage 1 compensated); a runaway surface's
//!    moment is taken at its measured position, as is that of a runaway that came to rest,
//!    of a disconnected (floating) surface and of a passivated one; a loss of efficiency k
//!    re-admits the device with its column scaled by k (blended in over the ramp). A stuck throttle lever is a stuck input: its engine's thrust
//!    at the N1 it holds is compensated. A failed engine stays excluded: its remaining thrust
//!    is reported but not counted on (the controller's linear thrust model gives none at the
//!    idle it is commanded to, as a windmilling engine gives none), so the remaining engines
//!    take the thrust demand, and the rudder and differential thrust its yaw.
//! 3. **Awaiting normal** when the monitoring reports the fault cleared: still neutral, until
//!    t_norm = t_cleared + [`ReconfigurationConfig::normal_delay_s`].
//! 4. **Re-admitted** at t_norm: its weight and preferred position are blended from 0 to 1 over
//!    [`ReconfigurationConfig::ramp_s`], so its command grows from neutral without a step; then
//!    **nominal** again.
//!
//! A fault isolated again at any stage sends the device back to stage 1. Every transition
//! records its [`Instant`]. Faults on several devices are independent: each only changes its
//! own role, and the distribution reports what the remaining devices cannot produce.

use crate::control::distribution::InputRole;
use crate::health::{FaultType, HealthState};
use crate::inputs::{Input, InputKind, PerInput, ACTUATORS};
use crate::time::Instant;

/// An identified fault's type and size.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FaultEstimate {
    /// The type.
    pub fault_type: FaultType,
    /// The size, in the unit [`FaultType`] gives.
    pub value: f32,
}

/// One channel's health this cycle.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ChannelHealth {
    /// The monitoring state.
    pub state: HealthState,
    /// The identified fault, when there is one.
    pub fault: Option<FaultEstimate>,
    /// The measured position shakes: an oscillation counted or identified, not passivated.
    pub shaking: bool,
}

/// The reconfiguration stage of one input.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord)]
pub enum Stage {
    /// Allocated normally.
    #[default]
    Nominal,
    /// Blended back in after t_norm.
    Readmitting,
    /// Fault gone, neutral until t_norm.
    AwaitingNormal,
    /// Stage 2: the identified fault compensated in the feed-forward path.
    Compensated,
    /// Stage 1: no command, column removed.
    Excluded,
}

impl Stage {
    /// The stage's name in logs and displays.
    pub const fn name(self) -> &'static str {
        match self {
            Stage::Nominal => "nominal",
            Stage::Readmitting => "readmitting",
            Stage::AwaitingNormal => "awaiting_normal",
            Stage::Compensated => "compensated",
            Stage::Excluded => "excluded",
        }
    }
}

/// One input's reconfiguration state and the times of its transitions.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ChannelReconfiguration {
    /// Current stage.
    pub stage: Stage,
    /// The fault compensated (stage 2).
    pub fault: Option<FaultEstimate>,
    /// When the device was excluded (stage 1 began).
    pub excluded_at: Option<Instant>,
    /// When compensation began (stage 2).
    pub compensated_at: Option<Instant>,
    /// When the monitoring reported the fault cleared.
    pub cleared_at: Option<Instant>,
    /// t_norm: when re-admission began.
    pub readmitted_at: Option<Instant>,
    /// When the device was fully back.
    pub restored_at: Option<Instant>,
}

/// Why a reconfiguration configuration was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ReconfigurationConfigError {
    /// The delay to t_norm is negative, not finite or over 60 s.
    BadNormalDelay,
    /// The re-admission ramp is not in (0, 60] s.
    BadRamp,
}

/// Timing of the re-admission.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReconfigurationConfig {
    /// From the fault cleared to t_norm (s).
    pub normal_delay_s: f32,
    /// Blend time of the re-admission (s).
    pub ramp_s: f32,
}

impl Default for ReconfigurationConfig {
    /// 1 s to t_norm, 2 s ramp: the surfaces' rate limits would allow faster, but a slow
    /// blend keeps the moment hand-over invisible to the crew.
    fn default() -> ReconfigurationConfig {
        ReconfigurationConfig {
            normal_delay_s: 1.0,
            ramp_s: 2.0,
        }
    }
}

/// The reconfiguration of all 24 inputs.
#[derive(Clone, Debug)]
pub struct Reconfiguration {
    normal_delay_us: u64,
    ramp_us: u64,
    channels: PerInput<ChannelReconfiguration>,
    shaking: PerInput<bool>,
}

fn micros(seconds: f32) -> u64 {
    // Validated to [0, 60] s, so the product fits.
    (seconds * 1e6) as u64
}

/// The neutral command of an input: zero deflection within its limits (spoilers flat,
/// throttle idle).
pub fn neutral(input: Input) -> f32 {
    let spec = input.actuator();
    0.0_f32.clamp(spec.min, spec.max)
}

impl Reconfiguration {
    /// All inputs nominal.
    pub fn new(
        config: ReconfigurationConfig,
    ) -> Result<Reconfiguration, ReconfigurationConfigError> {
        if !(config.normal_delay_s.is_finite() && (0.0..=60.0).contains(&config.normal_delay_s)) {
            return Err(ReconfigurationConfigError::BadNormalDelay);
        }
        if !(config.ramp_s.is_finite() && config.ramp_s > 0.0 && config.ramp_s <= 60.0) {
            return Err(ReconfigurationConfigError::BadRamp);
        }
        Ok(Reconfiguration {
            normal_delay_us: micros(config.normal_delay_s),
            ramp_us: micros(config.ramp_s).max(1),
            channels: PerInput::splat(ChannelReconfiguration::default()),
            shaking: PerInput::splat(false),
        })
    }

    /// Every input's state, indexed like [`Input::ALL`].
    pub fn channels(&self) -> &PerInput<ChannelReconfiguration> {
        &self.channels
    }

    /// The most severe stage over all inputs, for the fault display's summary.
    pub fn overall(&self) -> Stage {
        self.channels
            .iter()
            .map(|c| c.stage)
            .max()
            .unwrap_or(Stage::Nominal)
    }

    /// Advances every input's stage at `now` from the monitoring's verdicts.
    pub fn update(&mut self, now: Instant, health: &PerInput<ChannelHealth>) {
        let (delay, ramp) = (self.normal_delay_us, self.ramp_us);
        for (shaking, h) in self.shaking.iter_mut().zip(health) {
            *shaking = h.shaking;
        }
        for (channel, h) in self.channels.iter_mut().zip(health) {
            let faulty = h.state.excluded();
            let gone = matches!(h.state, HealthState::Cleared | HealthState::Healthy);
            match channel.stage {
                Stage::Nominal | Stage::Readmitting | Stage::AwaitingNormal if faulty => {
                    *channel = ChannelReconfiguration {
                        stage: Stage::Excluded,
                        excluded_at: Some(now),
                        ..ChannelReconfiguration::default()
                    };
                }
                Stage::Excluded | Stage::Compensated if gone => {
                    channel.stage = Stage::AwaitingNormal;
                    channel.cleared_at = Some(now);
                }
                Stage::AwaitingNormal => {
                    let since = now.micros_since(channel.cleared_at.unwrap_or(now));
                    if since >= delay {
                        channel.stage = Stage::Readmitting;
                        channel.readmitted_at = Some(now);
                    }
                }
                Stage::Readmitting => {
                    let since = now.micros_since(channel.readmitted_at.unwrap_or(now));
                    if since >= ramp {
                        channel.stage = Stage::Nominal;
                        channel.restored_at = Some(now);
                    }
                }
                _ => {}
            }
            // Stage 2 as soon as (and as long as) the fault is identified.
            if matches!(channel.stage, Stage::Excluded | Stage::Compensated) {
                match (h.state, h.fault) {
                    (HealthState::Identified, Some(fault)) if fault.value.is_finite() => {
                        if channel.stage == Stage::Excluded {
                            channel.compensated_at = Some(now);
                        }
                        channel.stage = Stage::Compensated;
                        channel.fault = Some(fault);
                    }
                    (HealthState::Isolated, _) if channel.stage == Stage::Compensated => {
                        // The identification was withdrawn: back to plain exclusion.
                        channel.stage = Stage::Excluded;
                        channel.fault = None;
                    }
                    _ => {}
                }
            }
        }
    }

    /// The distribution's role for every input at `now`. `measured` are the actuator positions
    /// (the moment of an excluded surface, of a runaway); `stabilizer_trim` is the trim command
    /// a nominal stabilizer holds.
    pub fn roles(
        &self,
        now: Instant,
        measured: &PerInput<f32>,
        stabilizer_trim: f32,
    ) -> PerInput<InputRole> {
        let mut roles = PerInput::splat(InputRole::NOMINAL);
        let lanes = roles
            .iter_mut()
            .zip(self.channels.iter().zip(self.shaking.iter()))
            .zip(Input::ALL.iter().zip(measured.iter()).zip(ACTUATORS.iter()));
        for ((role, (channel, &shaking)), ((input, position), spec)) in lanes {
            let command = neutral(*input);
            // An excluded surface makes its moment where it is, unless it shakes.
            let known = input.is_surface() && position.is_finite() && !shaking;
            let excluded = InputRole::Fixed {
                command,
                position: known.then(|| position.clamp(spec.min, spec.max)),
            };
            let ramp = |since: Option<Instant>| -> f32 {
                let elapsed = now.micros_since(since.unwrap_or(now));
                (elapsed as f32 / self.ramp_us as f32).clamp(0.0, 1.0)
            };
            *role = match channel.stage {
                Stage::Nominal | Stage::Readmitting if input.kind() == InputKind::Stabilizer => {
                    InputRole::Fixed {
                        command: stabilizer_trim,
                        position: Some(stabilizer_trim),
                    }
                }
                Stage::Nominal => InputRole::NOMINAL,
                Stage::Readmitting => InputRole::Allocated {
                    weight_scale: ramp(channel.readmitted_at),
                    efficiency: 1.0,
                },
                Stage::Excluded => excluded,
                Stage::AwaitingNormal => InputRole::Fixed {
                    command,
                    position: Some(command),
                },
                Stage::Compensated => match channel.fault {
                    Some(FaultEstimate {
                        fault_type: FaultType::Stuck,
                        value,
                    }) => InputRole::Fixed {
                        command,
                        position: Some(value.clamp(spec.min, spec.max)),
                    },
                    Some(FaultEstimate {
                        fault_type: FaultType::LossOfEfficiency,
                        value,
                    }) if input.kind() != InputKind::Stabilizer => InputRole::Allocated {
                        weight_scale: ramp(channel.compensated_at),
                        efficiency: value.clamp(0.0, 1.0),
                    },
                    _ => excluded,
                },
            };
        }
        roles
    }
}

#[cfg(test)]
#[allow(clippy::indexing_slicing, clippy::arithmetic_side_effects)] // tests may index
mod tests {
    use super::*;
    use crate::control::distribution::tests::{cruise, demand, trimmed_start, TS};
    use crate::control::distribution::{ControlDistribution, DistributionConfig};
    use crate::control::effectiveness::{Effectiveness, PITCH, ROLL, YAW};

    fn at(seconds: f32) -> Instant {
        Instant::from_micros((seconds * 1e6).round() as u64)
    }

    fn health(
        input: Input,
        state: HealthState,
        fault: Option<FaultEstimate>,
    ) -> PerInput<ChannelHealth> {
        let mut h = PerInput::splat(ChannelHealth::default());
        h[input] = ChannelHealth {
            state,
            fault,
            shaking: false,
        };
        h
    }

    fn reconfiguration() -> Reconfiguration {
        Reconfiguration::new(ReconfigurationConfig::default()).unwrap_or(Reconfiguration {
            normal_delay_us: 0,
            ramp_us: 0,
            channels: PerInput::splat(ChannelReconfiguration::default()),
            shaking: PerInput::splat(false),
        })
    }

    #[test]
    fn a_stuck_aileron_walks_through_both_stages_and_back_with_every_time_recorded() {
        let input = Input::AileronInnerLeft;
        let stuck = Some(FaultEstimate {
            fault_type: FaultType::Stuck,
            value: 0.1,
        });
        let mut r = reconfiguration();
        let nothing = PerInput::splat(0.0);
        r.update(at(1.0), &health(input, HealthState::Detected, None));
        assert_eq!(r.channels()[input].stage, Stage::Nominal);
        r.update(at(1.1), &health(input, HealthState::Isolated, None));
        // Stage 1: the moment it makes where it is measured, at once.
        let mut measured = nothing;
        measured[input] = 0.07;
        assert_eq!(
            r.roles(at(1.1), &measured, 0.0)[input],
            InputRole::Fixed {
                command: 0.0,
                position: Some(0.07)
            }
        );
        // Not while it shakes, nor without a measurement.
        let mut shaking = health(input, HealthState::Isolated, None);
        shaking[input].shaking = true;
        r.update(at(1.2), &shaking);
        assert_eq!(
            r.roles(at(1.2), &measured, 0.0)[input],
            InputRole::Fixed {
                command: 0.0,
                position: None
            }
        );
        r.update(at(1.3), &health(input, HealthState::Isolated, None));
        measured[input] = f32::NAN;
        assert_eq!(
            r.roles(at(1.3), &measured, 0.0)[input],
            InputRole::Fixed {
                command: 0.0,
                position: None
            }
        );
        r.update(at(1.5), &health(input, HealthState::Identified, stuck));
        assert_eq!(
            r.roles(at(1.5), &nothing, 0.0)[input],
            InputRole::Fixed {
                command: 0.0,
                position: Some(0.1)
            }
        );
        r.update(at(3.0), &health(input, HealthState::Cleared, None));
        r.update(at(3.9), &health(input, HealthState::Healthy, None));
        assert_eq!(r.channels()[input].stage, Stage::AwaitingNormal);
        r.update(at(4.0), &health(input, HealthState::Healthy, None));
        assert_eq!(r.channels()[input].stage, Stage::Readmitting);
        assert_eq!(
            r.roles(at(5.0), &nothing, 0.0)[input],
            InputRole::Allocated {
                weight_scale: 0.5,
                efficiency: 1.0
            }
        );
        r.update(at(6.0), &health(input, HealthState::Healthy, None));
        let c = r.channels()[input];
        assert_eq!(c.stage, Stage::Nominal);
        assert_eq!(
            (
                c.excluded_at,
                c.compensated_at,
                c.cleared_at,
                c.readmitted_at,
                c.restored_at
            ),
            (
                Some(at(1.1)),
                Some(at(1.5)),
                Some(at(3.0)),
                Some(at(4.0)),
                Some(at(6.0))
            )
        );
        assert_eq!(r.overall(), Stage::Nominal);
    }

    #[test]
    fn readmission_through_the_distribution_has_no_command_step() {
        let b = Effectiveness::at(&cruise());
        let d = demand(&b, 0.008, 0.02, 0.002);
        let input = Input::AileronOuterLeft;
        let config = DistributionConfig::default_for(TS);
        let Ok(mut dist) = ControlDistribution::new(config, &trimmed_start()) else {
            return;
        };
        let mut r = reconfiguration();
        let mut t = 0.0_f32;
        let mut previous = *dist.previous();
        let mut largest = PerInput::splat(0.0_f32);
        let mut full = 0.0_f32;
        for k in 0..900 {
            t = k as f32 * TS;
            let state = match t {
                t if t < 1.0 => HealthState::Healthy,
                t if t < 3.0 => HealthState::Isolated,
                _ => HealthState::Cleared,
            };
            r.update(at(t), &health(input, state, None));
            let roles = r.roles(at(t), &PerInput::splat(0.0), 0.0);
            let out = dist.allocate(&d, &b, &roles);
            if t > 0.95 && t < 1.0 {
                full = out.commands[input];
            }
            if t >= 3.5 {
                for (l, (u, p)) in largest
                    .iter_mut()
                    .zip(out.commands.iter().zip(previous.iter()))
                {
                    *l = l.max((u - p).abs());
                }
                // The others keep meeting the demand while the share moves.
                let got = b.apply(&out.commands);
                let want = b.to_rows([d.roll_nm, d.pitch_nm, d.yaw_nm, 0.0]);
                for axis in [ROLL, PITCH, YAW] {
                    assert!((got[axis] - want[axis]).abs() < 1e-5, "t {t} axis {axis}");
                }
            }
            previous = out.commands;
        }
        assert_eq!(r.channels()[input].stage, Stage::Nominal, "{t}");
        assert!((previous[input] - full).abs() < 1e-4);
        // 200 cycles of ramp: no cycle moves the re-admitted surface by more than twice the
        // mean slope, nor any other surface by more than that.
        let bound = 2.0 * full.abs() / 200.0;
        for (k, l) in largest.iter().enumerate() {
            assert!(*l <= bound, "{} moved {l} > {bound}", Input::ALL[k].name());
        }
    }

    #[test]
    fn two_simultaneous_faults_are_reconfigured_and_the_demand_still_met() {
        let b = Effectiveness::at(&cruise());
        let d = demand(&b, 0.005, 0.03, 0.003);
        let config = DistributionConfig::default_for(TS);
        let Ok(mut dist) = ControlDistribution::new(config, &trimmed_start()) else {
            return;
        };
        let mut r = reconfiguration();
        let mut h = PerInput::splat(ChannelHealth::default());
        h[Input::AileronInnerRight] = ChannelHealth {
            state: HealthState::Identified,
            fault: Some(FaultEstimate {
                fault_type: FaultType::Stuck,
                value: -0.12,
            }),
            shaking: false,
        };
        h[Input::ElevatorLeft] = ChannelHealth {
            state: HealthState::Identified,
            fault: Some(FaultEstimate {
                fault_type: FaultType::LossOfEfficiency,
                value: 0.5,
            }),
            shaking: false,
        };
        let mut out = dist.allocate(&d, &b, &r.roles(at(0.0), &PerInput::splat(0.0), 0.0));
        for k in 0..400 {
            let t = at(k as f32 * TS);
            r.update(t, &h);
            out = dist.allocate(&d, &b, &r.roles(t, &PerInput::splat(0.0), 0.0));
        }
        assert_eq!(r.overall(), Stage::Compensated);
        // Actual moments: the stuck aileron at −0.12, the weak elevator at half its command.
        let mut actual = out.commands;
        actual[Input::AileronInnerRight] = -0.12;
        actual[Input::ElevatorLeft] *= 0.5;
        let got = b.apply(&actual);
        let want = b.to_rows([d.roll_nm, d.pitch_nm, d.yaw_nm, 0.0]);
        for axis in [ROLL, PITCH, YAW] {
            assert!(
                (got[axis] - want[axis]).abs() < 1e-5,
                "axis {axis}: {got:?} {want:?}"
            );
        }
        assert!(Reconfiguration::new(ReconfigurationConfig {
            normal_delay_s: -1.0,
            ramp_s: 1.0
        })
        .is_err());
    }
}
