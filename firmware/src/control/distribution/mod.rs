//! Control distribution: the controller's six commands to the 24 inputs (section 3.1.2).
//!
//! The roll, pitch and yaw moments and the total thrust are allocated together through the
//! effectiveness matrix B ([`crate::control::effectiveness`]) by the redistributed weighted
//! pseudo-inverse
//!
//! ```text
//! u = u_p + W Bᵀ (B W Bᵀ + εI)⁻¹ (v − B u_p)
//! ```
//!
//! where u_p is the preferred position (the speed brake's symmetric spoiler deflection, the
//! two throttle commands on their engine pairs, zero elsewhere) and W the diagonal of input
//! weights. B W Bᵀ is [`AXES`]×[`AXES`] and solved by Cholesky. Inputs that leave their box
//! (position limits intersected with the rate limit around last cycle's command) are clamped
//! and frozen, and the rest of the demand is re-solved over the free inputs: at most
//! [`MAX_PASSES`] passes, each of fixed cost. What the inputs cannot produce is reported as
//! unmet demand, in the units of the six commands.
//!
//! Axes have priorities. When the four cannot all be met, roll, pitch and thrust come first:
//! they are solved again alone (yaw is left to whatever their step does to it), and then yaw
//! is added by steps that leave the other three rows unchanged, each scaled back to stay
//! inside every box. The aircraft flies out the yaw it cannot get as a steady sideslip, wings
//! level, rather than rolling because every spoiler on one side was raised for drag against a
//! rudder jammed at speed. So a cycle takes at most three rounds of passes, and its time is
//! bounded whatever the demand.
//!
//! So roll comes from the ailerons and the spoilers raised on one side above the speed brake
//! position, pitch from the elevators, yaw from the rudder and differential thrust (its weight
//! is low, so it helps mostly when the rudder is saturated or excluded), the speed brake from
//! the symmetric spoilers. The stabilizer is not allocated: it trims slowly outside, and its
//! moment enters like that of any input with a known position: subtracted from the demand.
//!
//! Reconfiguration acts only through [`InputRole`]: an input's column is dropped (it is
//! [`InputRole::Fixed`] at its neutral command, as PX4 zeroes a failed motor's column), scaled
//! (loss of efficiency), or blended back in with a weight scale between 0 and 1.
//!
//! The position limits are the actuators' ([`ACTUATORS`]) unless the FCC narrows them for the
//! cycle ([`ControlDistribution::set_travel_limits`]: the rudder's travel at speed).

//!
//! This module holds the types, the validation and the cycle's three steps (the boxes from the
//! roles, the rounds of passes, the unmet demand); `passes.rs` holds the passes themselves.
//!
//! Beside it, [`Allocator::Wls`] solves the same boxes to the weighted least-squares optimum
//! ([`wls`], by the active-set method of [`active_set`]); [`ControlDistribution::with_allocator`]
//! chooses. The default is the pseudo-inverse.

pub mod active_set;
mod passes;
#[cfg(test)]
#[allow(clippy::indexing_slicing, clippy::arithmetic_side_effects)] // tests may index
pub(crate) mod tests;
pub mod wls;

use crate::control::effectiveness::{Effectiveness, AXES, PITCH, ROLL, YAW};
use crate::control::VirtualCommands;
use crate::inputs::{mean_over, Input, InputKind, PerInput, ACTUATORS};
use active_set::Bound;
use passes::{best_of_rounds, residual, Boxes, Candidate};
pub use wls::{Allocator, WlsConfig};

/// Most redistribution passes a cycle may take.
pub const MAX_PASSES: usize = 8;

/// How the distribution treats one input this cycle (set by the reconfiguration).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum InputRole {
    /// Allocated by the distribution.
    Allocated {
        /// Share of the input's nominal weight, in [0, 1]: 1 in normal operation, ramping from
        /// 0 while a cleared input is re-admitted (its preferred position is blended likewise).
        weight_scale: f32,
        /// The input's effectiveness relative to the model, in [0, 1] (an identified loss of
        /// efficiency scales its column).
        efficiency: f32,
    },
    /// Not allocated: sent `command`; if its position is known (an identified stuck value, a
    /// measured runaway position, the stabilizer's trim), the moment it makes there is a
    /// measured disturbance the other inputs cancel.
    Fixed {
        /// The command sent (neutral for an excluded device, the trim for the stabilizer).
        command: f32,
        /// The position whose moment is compensated, or `None` if it is not known.
        position: Option<f32>,
    },
}

impl InputRole {
    /// Allocated with full weight and nominal efficiency.
    pub const NOMINAL: InputRole = InputRole::Allocated {
        weight_scale: 1.0,
        efficiency: 1.0,
    };

    fn is_finite(&self) -> bool {
        match *self {
            InputRole::Allocated {
                weight_scale,
                efficiency,
            } => weight_scale.is_finite() && efficiency.is_finite(),
            InputRole::Fixed { command, position } => {
                command.is_finite() && position.is_none_or(f32::is_finite)
            }
        }
    }
}

/// Why a distribution configuration was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DistributionConfigError {
    /// A weight is negative or not finite.
    BadWeight,
    /// The number of passes is 0 or more than [`MAX_PASSES`].
    BadPassCount,
    /// The sample time is not positive and finite.
    BadSampleTime,
    /// The WLS tuning is not valid ([`WlsConfig::is_valid`]).
    BadWls,
}

/// The distribution's tuning, validated by [`ControlDistribution::new`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DistributionConfig {
    /// Nominal weight of each input (larger = used more); the inverse of its cost.
    pub weights: PerInput<f32>,
    /// Redistribution passes, 1..=[`MAX_PASSES`].
    pub passes: usize,
    /// FCC sample time (s), which turns the rate limits into a per-cycle box.
    pub sample_time_s: f32,
    /// The WLS allocator's tuning (read only when it is chosen).
    pub wls: WlsConfig,
}

impl DistributionConfig {
    /// The default weights at sample time `sample_time_s`: ailerons, elevators and rudder 1,
    /// spoilers 0.3 (they cost drag and lift), throttles 0.05 (slow, and differential thrust
    /// is the last resort for yaw).
    pub fn default_for(sample_time_s: f32) -> DistributionConfig {
        DistributionConfig {
            weights: PerInput::from_fn(|input| match input.kind() {
                InputKind::Aileron | InputKind::Elevator | InputKind::Rudder => 1.0,
                InputKind::Spoiler => 0.3,
                InputKind::Stabilizer => 0.0,
                InputKind::Throttle => 0.05,
            }),
            passes: 6,
            sample_time_s,
            wls: WlsConfig::default(),
        }
    }
}

/// The result of one cycle's distribution.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Allocation {
    /// The 24 commands, within position limits, and within rate limits for allocated inputs.
    pub commands: PerInput<f32>,
    /// The part of the six commands the inputs do not produce (demand − achieved).
    pub unmet: VirtualCommands,
    /// Inputs the distribution clamped at a position or rate limit.
    pub saturated: PerInput<bool>,
    /// Passes used.
    pub passes: u8,
    /// False if the demand was not finite or the solve failed; the commands are then last
    /// cycle's, held.
    pub solved: bool,
}

/// The control distribution with its memory of last cycle's commands (for the rate limits).
#[derive(Clone, Debug)]
pub struct ControlDistribution {
    config: DistributionConfig,
    previous: PerInput<f32>,
    /// Position limits (min, max) in force this cycle: inside the actuators' own.
    limits: PerInput<(f32, f32)>,
    allocator: Allocator,
    /// The WLS allocator's last working set, its next warm start.
    working_set: PerInput<Bound>,
}

/// The actuators' own position limits.
fn actuator_limits() -> PerInput<(f32, f32)> {
    ACTUATORS.map(|spec| (spec.min, spec.max))
}

impl ControlDistribution {
    /// A distribution whose last commands were `initial` (clamped to the position limits).
    pub fn new(
        config: DistributionConfig,
        initial: &PerInput<f32>,
    ) -> Result<ControlDistribution, DistributionConfigError> {
        if config.weights.iter().any(|w| !(w.is_finite() && *w >= 0.0)) {
            return Err(DistributionConfigError::BadWeight);
        }
        if config.passes == 0 || config.passes > MAX_PASSES {
            return Err(DistributionConfigError::BadPassCount);
        }
        if !(config.sample_time_s.is_finite() && config.sample_time_s > 0.0) {
            return Err(DistributionConfigError::BadSampleTime);
        }
        if !config.wls.is_valid() {
            return Err(DistributionConfigError::BadWls);
        }
        let mut previous = PerInput::splat(0.0);
        for ((slot, value), spec) in previous.iter_mut().zip(initial).zip(ACTUATORS.iter()) {
            *slot = if value.is_finite() {
                value.clamp(spec.min, spec.max)
            } else {
                0.0_f32.clamp(spec.min, spec.max)
            };
        }
        Ok(ControlDistribution {
            config,
            previous,
            limits: actuator_limits(),
            allocator: Allocator::default(),
            working_set: PerInput::splat(Bound::Free),
        })
    }

    /// The same distribution with `allocator` choosing the commands.
    #[must_use]
    pub fn with_allocator(mut self, allocator: Allocator) -> ControlDistribution {
        self.allocator = allocator;
        self
    }

    /// The allocator in use.
    pub fn allocator(&self) -> Allocator {
        self.allocator
    }

    /// Narrows the position limits from this cycle on to `limits` (min, max per input). A pair
    /// that is not finite, inverted, or not inside the actuator's own limits leaves that input
    /// at the actuator's limits.
    pub fn set_travel_limits(&mut self, limits: &PerInput<(f32, f32)>) {
        let lanes = self.limits.iter_mut().zip(limits).zip(ACTUATORS.iter());
        for ((slot, &(min, max)), spec) in lanes {
            let valid = min.is_finite()
                && max.is_finite()
                && min <= max
                && min >= spec.min
                && max <= spec.max;
            *slot = if valid {
                (min, max)
            } else {
                (spec.min, spec.max)
            };
        }
    }

    /// The position limits (min, max) in force.
    pub fn travel_limits(&self) -> &PerInput<(f32, f32)> {
        &self.limits
    }

    /// Takes `positions` (clamped to the limits; a non-finite one keeps its last command) as
    /// last cycle's commands: when the computer engages on an aircraft already flying, the
    /// rate limits start from where the inputs are, not from neutral (which, for the
    /// throttles, is idle).
    pub fn start_from(&mut self, positions: &PerInput<f32>) {
        let lanes = self
            .previous
            .iter_mut()
            .zip(positions)
            .zip(ACTUATORS.iter());
        for ((slot, value), spec) in lanes {
            if value.is_finite() {
                *slot = value.clamp(spec.min, spec.max);
            }
        }
    }

    /// Last cycle's commands.
    pub fn previous(&self) -> &PerInput<f32> {
        &self.previous
    }

    /// Distributes `demand` over the inputs as `roles` allow, with effectiveness `b`.
    pub fn allocate(
        &mut self,
        demand: &VirtualCommands,
        b: &Effectiveness,
        roles: &PerInput<InputRole>,
    ) -> Allocation {
        let allocation = match self.allocator {
            Allocator::Redistributed => self.solve(demand, b, roles),
            Allocator::Wls => self.solve_wls(demand, b, roles),
        };
        self.previous = allocation.commands;
        allocation
    }

    fn solve(
        &self,
        demand: &VirtualCommands,
        b: &Effectiveness,
        roles: &PerInput<InputRole>,
    ) -> Allocation {
        self.solve_skipping(demand, b, roles, true)
    }

    /// [`Self::solve`], with the priority round skipped where it cannot win if `skip_futile`
    /// (the tests compare both ways bit for bit).
    fn solve_skipping(
        &self,
        demand: &VirtualCommands,
        b: &Effectiveness,
        roles: &PerInput<InputRole>,
        skip_futile: bool,
    ) -> Allocation {
        let held = self.held(demand);
        if !demand.is_finite() || roles.iter().any(|r| !r.is_finite()) {
            return held;
        }
        let (boxes, start) = self.boxes(demand, b, roles);
        let Some((best, passes)) = best_of_rounds(&boxes, start, skip_futile) else {
            return held;
        };
        let Candidate {
            commands,
            saturated,
            ..
        } = best;
        if commands.iter().any(|u| !u.is_finite()) {
            return held;
        }
        Allocation {
            commands,
            unmet: unmet(demand, b, &boxes, &commands),
            saturated,
            passes,
            solved: true,
        }
    }

    /// Last cycle's commands held, none of `demand` met: the answer to a failed solve.
    fn held(&self, demand: &VirtualCommands) -> Allocation {
        Allocation {
            commands: self.previous,
            unmet: *demand,
            saturated: PerInput::splat(false),
            passes: 0,
            solved: false,
        }
    }

    /// What this cycle's passes work within, and where they start: the demand in row units
    /// less the moment of every input whose position is known; each allocated input's column
    /// (scaled by its efficiency), weight and box (its position limits intersected with its
    /// rate limit around last cycle's command), starting at its preferred position; each fixed
    /// input at its command.
    fn boxes<'a>(
        &self,
        demand: &VirtualCommands,
        b: &Effectiveness,
        roles: &'a PerInput<InputRole>,
    ) -> (Boxes<'a>, Candidate) {
        let ts = self.config.sample_time_s;
        let mut boxes = Boxes {
            target: b.to_rows([
                demand.roll_nm,
                demand.pitch_nm,
                demand.yaw_nm,
                2.0 * (demand.throttle_left + demand.throttle_right),
            ]),
            columns: PerInput::splat([0.0_f32; AXES]),
            weight: PerInput::splat(0.0_f32),
            lower: PerInput::splat(0.0_f32),
            upper: PerInput::splat(0.0_f32),
            roles,
            passes: self.config.passes,
        };
        let mut start = Candidate {
            commands: PerInput::splat(0.0_f32),
            free: PerInput::splat(false),
            saturated: PerInput::splat(false),
        };
        for input in Input::ALL {
            let (min, max) = self.limits[input];
            let column = b.column(input);
            match roles[input] {
                InputRole::Fixed { command, position } => {
                    start.commands[input] = command.clamp(min, max);
                    if let Some(position) = position {
                        for (t, c) in boxes.target.iter_mut().zip(column) {
                            *t -= c * position;
                        }
                    }
                }
                InputRole::Allocated {
                    weight_scale,
                    efficiency,
                } => {
                    let scale = weight_scale.clamp(0.0, 1.0);
                    let previous = self.previous[input];
                    let step = input.actuator().rate_max * ts;
                    let mut lo = (previous - step).max(min);
                    let mut hi = (previous + step).min(max);
                    if lo > hi {
                        // Last command outside the limits (a limit moved): pin to the nearer.
                        let pinned = previous.clamp(min, max);
                        (lo, hi) = (pinned, pinned);
                    }
                    let weight = self.config.weights[input] * scale;
                    start.commands[input] = (scale * preferred(input, demand)).clamp(lo, hi);
                    start.free[input] = weight > 0.0;
                    boxes.weight[input] = weight;
                    boxes.columns[input] = column.map(|c| c * efficiency.clamp(0.0, 1.0));
                    (boxes.lower[input], boxes.upper[input]) = (lo, hi);
                }
            }
        }
        (boxes, start)
    }
}

/// The position an allocated input goes to when no moment is demanded: the speed brake's
/// symmetric deflection for a spoiler, its engine pair's command for a throttle, else zero.
fn preferred(input: Input, demand: &VirtualCommands) -> f32 {
    match input.kind() {
        InputKind::Spoiler => demand.speed_brake_rad,
        InputKind::Throttle => match input {
            Input::Throttle1 | Input::Throttle2 => demand.throttle_left,
            _ => demand.throttle_right,
        },
        _ => 0.0,
    }
}

/// The twelve spoilers, whose mean position is the speed brake's: the inputs from
/// `SpoilerLeft1` on, in index order (a range of the list out of bounds would fail the build).
const SPOILERS: &[Input] = Input::ALL
    .split_at(Input::SpoilerLeft1.index())
    .1
    .split_at(12)
    .0;

/// The part of `demand` that `commands` do not produce, in the units of the six commands.
fn unmet(
    demand: &VirtualCommands,
    b: &Effectiveness,
    boxes: &Boxes,
    commands: &PerInput<f32>,
) -> VirtualCommands {
    let remaining = residual(&boxes.target, &boxes.columns, commands, boxes.roles);
    let moments = b.to_physical(remaining);
    let mean = |inputs: &[Input]| mean_over(commands, inputs);
    VirtualCommands {
        roll_nm: moments[ROLL],
        pitch_nm: moments[PITCH],
        yaw_nm: moments[YAW],
        throttle_left: demand.throttle_left - mean(&[Input::Throttle1, Input::Throttle2]),
        throttle_right: demand.throttle_right - mean(&[Input::Throttle3, Input::Throttle4]),
        speed_brake_rad: demand.speed_brake_rad - mean(SPOILERS),
    }
}
