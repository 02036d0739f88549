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

use crate::control::effectiveness::{Effectiveness, AXES, PITCH, ROLL, YAW};
use crate::control::linalg::cholesky_solve;
use crate::control::VirtualCommands;
use crate::inputs::{Input, InputKind, ACTUATORS, INPUT_COUNT};

/// Most redistribution passes a cycle may take.
pub const MAX_PASSES: usize = 8;

/// Relative regularisation of B W Bᵀ's diagonal: keeps the solve defined when an axis has lost
/// all its devices (its row of B W is zero) without moving a well-posed solution by more than
/// about one part in 10⁵.
const RELATIVE_REGULARISATION: f32 = 1e-5;
/// Absolute floor of the regularisation, for a row that is exactly zero.
const ABSOLUTE_REGULARISATION: f32 = 1e-10;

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
}

/// The distribution's tuning, validated by [`ControlDistribution::new`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DistributionConfig {
    /// Nominal weight of each input (larger = used more); the inverse of its cost.
    pub weights: [f32; INPUT_COUNT],
    /// Redistribution passes, 1..=[`MAX_PASSES`].
    pub passes: usize,
    /// FCC sample time (s), which turns the rate limits into a per-cycle box.
    pub sample_time_s: f32,
}

impl DistributionConfig {
    /// The default weights at sample time `sample_time_s`: ailerons, elevators and rudder 1,
    /// spoilers 0.3 (they cost drag and lift), throttles 0.05 (slow, and differential thrust
    /// is the last resort for yaw).
    pub fn default_for(sample_time_s: f32) -> DistributionConfig {
        DistributionConfig {
            weights: Input::ALL.map(|input| match input.kind() {
                InputKind::Aileron | InputKind::Elevator | InputKind::Rudder => 1.0,
                InputKind::Spoiler => 0.3,
                InputKind::Stabilizer => 0.0,
                InputKind::Throttle => 0.05,
            }),
            passes: 6,
            sample_time_s,
        }
    }
}

/// The result of one cycle's distribution.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Allocation {
    /// The 24 commands, within position limits, and within rate limits for allocated inputs.
    pub commands: [f32; INPUT_COUNT],
    /// The part of the six commands the inputs do not produce (demand − achieved).
    pub unmet: VirtualCommands,
    /// Inputs the distribution clamped at a position or rate limit.
    pub saturated: [bool; INPUT_COUNT],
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
    previous: [f32; INPUT_COUNT],
    /// Position limits (min, max) in force this cycle: inside the actuators' own.
    limits: [(f32, f32); INPUT_COUNT],
}

/// The actuators' own position limits.
fn actuator_limits() -> [(f32, f32); INPUT_COUNT] {
    ACTUATORS.map(|spec| (spec.min, spec.max))
}

impl ControlDistribution {
    /// A distribution whose last commands were `initial` (clamped to the position limits).
    pub fn new(
        config: DistributionConfig,
        initial: &[f32; INPUT_COUNT],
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
        let mut previous = [0.0; INPUT_COUNT];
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
        })
    }

    /// Narrows the position limits from this cycle on to `limits` (min, max per input). A pair
    /// that is not finite, inverted, or not inside the actuator's own limits leaves that input
    /// at the actuator's limits.
    pub fn set_travel_limits(&mut self, limits: &[(f32, f32); INPUT_COUNT]) {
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
    pub fn travel_limits(&self) -> &[(f32, f32); INPUT_COUNT] {
        &self.limits
    }

    /// Takes `positions` (clamped to the limits; a non-finite one keeps its last command) as
    /// last cycle's commands: when the computer engages on an aircraft already flying, the
    /// rate limits start from where the inputs are, not from neutral (which, for the
    /// throttles, is idle).
    pub fn start_from(&mut self, positions: &[f32; INPUT_COUNT]) {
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
    pub fn previous(&self) -> &[f32; INPUT_COUNT] {
        &self.previous
    }

    /// Distributes `demand` over the inputs as `roles` allow, with effectiveness `b`.
    pub fn allocate(
        &mut self,
        demand: &VirtualCommands,
        b: &Effectiveness,
        roles: &[InputRole; INPUT_COUNT],
    ) -> Allocation {
        let allocation = self.solve(demand, b, roles);
        self.previous = allocation.commands;
        allocation
    }

    fn solve(
        &self,
        demand: &VirtualCommands,
        b: &Effectiveness,
        roles: &[InputRole; INPUT_COUNT],
    ) -> Allocation {
        self.solve_skipping(demand, b, roles, true)
    }

    /// [`Self::solve`], with the priority round skipped where it cannot win if `skip_futile`
    /// (the tests compare both ways bit for bit).
    fn solve_skipping(
        &self,
        demand: &VirtualCommands,
        b: &Effectiveness,
        roles: &[InputRole; INPUT_COUNT],
        skip_futile: bool,
    ) -> Allocation {
        let held = Allocation {
            commands: self.previous,
            unmet: *demand,
            saturated: [false; INPUT_COUNT],
            passes: 0,
            solved: false,
        };
        if !demand.is_finite() || roles.iter().any(|r| !r.is_finite()) {
            return held;
        }
        let ts = self.config.sample_time_s;
        // The demand in row units, less the moment of every input whose position is known.
        let mut target = b.to_rows([
            demand.roll_nm,
            demand.pitch_nm,
            demand.yaw_nm,
            2.0 * (demand.throttle_left + demand.throttle_right),
        ]);
        let mut commands = [0.0_f32; INPUT_COUNT];
        let mut weight = [0.0_f32; INPUT_COUNT];
        let mut lower = [0.0_f32; INPUT_COUNT];
        let mut upper = [0.0_f32; INPUT_COUNT];
        let mut columns = [[0.0_f32; AXES]; INPUT_COUNT];
        let mut free = [false; INPUT_COUNT];
        for input in Input::ALL {
            let i = input.index();
            let (Some(role), Some(spec), Some(&(min, max)), Some(previous), Some(nominal_weight)) = (
                roles.get(i),
                ACTUATORS.get(i),
                self.limits.get(i),
                self.previous.get(i),
                self.config.weights.get(i),
            ) else {
                continue;
            };
            let column = b.column(input);
            let slot = (
                commands.get_mut(i),
                weight.get_mut(i),
                lower.get_mut(i),
                upper.get_mut(i),
                columns.get_mut(i),
                free.get_mut(i),
            );
            let (Some(u), Some(w), Some(lo), Some(hi), Some(col), Some(is_free)) = slot else {
                continue;
            };
            match *role {
                InputRole::Fixed { command, position } => {
                    *u = command.clamp(min, max);
                    if let Some(position) = position {
                        for (t, c) in target.iter_mut().zip(column) {
                            *t -= c * position;
                        }
                    }
                }
                InputRole::Allocated {
                    weight_scale,
                    efficiency,
                } => {
                    let scale = weight_scale.clamp(0.0, 1.0);
                    let step = spec.rate_max * ts;
                    *lo = (previous - step).max(min);
                    *hi = (previous + step).min(max);
                    if *lo > *hi {
                        // Last command outside the limits (a limit moved): pin to the nearer.
                        let pinned = previous.clamp(min, max);
                        (*lo, *hi) = (pinned, pinned);
                    }
                    let preferred = match input.kind() {
                        InputKind::Spoiler => demand.speed_brake_rad,
                        InputKind::Throttle => match input {
                            Input::Throttle1 | Input::Throttle2 => demand.throttle_left,
                            _ => demand.throttle_right,
                        },
                        _ => 0.0,
                    };
                    *u = (scale * preferred).clamp(*lo, *hi);
                    *w = nominal_weight * scale;
                    *col = column.map(|c| c * efficiency.clamp(0.0, 1.0));
                    *is_free = *w > 0.0;
                }
            }
        }

        // All four axes first; if that leaves roll, pitch or thrust short, those three alone,
        // then as much yaw as the inputs they leave free give without moving them.
        let boxes = Boxes {
            target: &target,
            columns: &columns,
            weight: &weight,
            lower: &lower,
            upper: &upper,
            roles,
            passes: self.config.passes,
        };
        let start = Candidate {
            commands,
            free,
            saturated: [false; INPUT_COUNT],
        };
        let mut passes = 0_u8;
        let mut best = start;
        let Some(used) = best.redistribute(&boxes, &ALL_AXES) else {
            return held;
        };
        passes = passes.saturating_add(used);
        let tolerance = PRIORITY_TOLERANCE * (1.0 + priority_error(&target));
        let best_error = priority_error(&best.residual(&boxes));
        // The priority round is tried only if it could win: no command inside the boxes
        // leaves less priority shortfall than `floor` (a throttle at its rate limit, say), so
        // when the four-axis solve is within the tolerance of it, the round could only be
        // discarded.
        let can_win = || {
            let (floor, rounding) = start.priority_floor(&boxes);
            floor - rounding + tolerance < best_error
        };
        if best_error > tolerance && (!skip_futile || can_win()) {
            let mut priority = start;
            let Some(used) = priority.redistribute(&boxes, &PRIORITY_AXES) else {
                return held;
            };
            passes = passes.saturating_add(used);
            let Some(used) = priority.add_yaw(&boxes) else {
                return held;
            };
            passes = passes.saturating_add(used);
            if priority_error(&priority.residual(&boxes)) + tolerance < best_error {
                best = priority;
            }
        }
        let Candidate {
            commands,
            saturated,
            ..
        } = best;
        if commands.iter().any(|u| !u.is_finite()) {
            return held;
        }

        let remaining = residual(&target, &columns, &commands, roles);
        let moments = b.to_physical(remaining);
        let mean = |inputs: &[Input]| -> f32 {
            let sum: f32 = inputs.iter().filter_map(|i| commands.get(i.index())).sum();
            sum / inputs.len().max(1) as f32
        };
        let spoilers: [Input; 12] = core::array::from_fn(|k| {
            Input::from_index(Input::SpoilerLeft1.index().saturating_add(k))
                .unwrap_or(Input::SpoilerLeft1)
        });
        let unmet = VirtualCommands {
            roll_nm: moments[ROLL],
            pitch_nm: moments[PITCH],
            yaw_nm: moments[YAW],
            throttle_left: demand.throttle_left - mean(&[Input::Throttle1, Input::Throttle2]),
            throttle_right: demand.throttle_right - mean(&[Input::Throttle3, Input::Throttle4]),
            speed_brake_rad: demand.speed_brake_rad - mean(&spoilers),
        };
        Allocation {
            commands,
            unmet,
            saturated,
            passes,
            solved: true,
        }
    }
}

impl InputRole {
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

/// The axes every solve serves.
const ALL_AXES: [bool; AXES] = [true; AXES];
/// The axes served first when not all can be: roll, pitch and thrust before yaw, whose
/// shortfall a transport aircraft flies out as a steady sideslip. (A rudder hard-over at speed
/// would otherwise take every spoiler on one side for drag against it, and roll the aircraft.)
const PRIORITY_AXES: [bool; AXES] = {
    let mut axes = [true; AXES];
    axes[YAW] = false;
    axes
};
/// Relative shortfall of the priority axes that counts as meeting them (in row units, relative
/// to 1 + the demand's size): well above the solve's rounding, far below a control effect.
const PRIORITY_TOLERANCE: f32 = 1e-4;

/// A step fraction at or below which an input counts as already at its box.
const BLOCKED_FRACTION: f32 = 1e-6;

/// Sum of the magnitudes of the priority axes' entries of `rows`.
fn priority_error(rows: &[f32; AXES]) -> f32 {
    rows.iter()
        .zip(PRIORITY_AXES)
        .filter(|(_, served)| *served)
        .map(|(r, _)| libm::fabsf(*r))
        .sum()
}

/// What one cycle's redistribution works within: the demand less the fixed inputs' moments,
/// the free inputs' columns, weights and boxes.
struct Boxes<'a> {
    target: &'a [f32; AXES],
    columns: &'a [[f32; AXES]; INPUT_COUNT],
    weight: &'a [f32; INPUT_COUNT],
    lower: &'a [f32; INPUT_COUNT],
    upper: &'a [f32; INPUT_COUNT],
    roles: &'a [InputRole; INPUT_COUNT],
    passes: usize,
}

/// A set of commands with the inputs still free to move and those clamped at their boxes.
#[derive(Clone, Copy)]
struct Candidate {
    commands: [f32; INPUT_COUNT],
    free: [bool; INPUT_COUNT],
    saturated: [bool; INPUT_COUNT],
}

impl Candidate {
    fn residual(&self, boxes: &Boxes) -> [f32; AXES] {
        residual(boxes.target, boxes.columns, &self.commands, boxes.roles)
    }

    /// The least priority shortfall of any candidate that starts here (its free inputs move
    /// within their boxes, the rest stay), with a bound on the rounding of it and of any
    /// candidate's computed shortfall: each priority row's distance from the target to the
    /// interval the inputs can reach.
    fn priority_floor(&self, boxes: &Boxes) -> (f32, f32) {
        let mut reach = [(0.0_f32, 0.0_f32); AXES];
        let mut scale = 1.0_f32;
        let lanes = self
            .commands
            .iter()
            .zip(&self.free)
            .zip(boxes.columns.iter().zip(boxes.roles))
            .zip(boxes.lower.iter().zip(boxes.upper.iter()));
        for (((u, is_free), (col, role)), (lo, hi)) in lanes {
            if !matches!(role, InputRole::Allocated { .. }) {
                continue;
            }
            let (lo, hi) = if *is_free { (*lo, *hi) } else { (*u, *u) };
            let size = libm::fabsf(lo).max(libm::fabsf(hi));
            let rows = reach.iter_mut().zip(col).zip(PRIORITY_AXES);
            for (((low, high), c), served) in rows {
                if served {
                    let (a, b) = if *c >= 0.0 { (lo, hi) } else { (hi, lo) };
                    *low += c * a;
                    *high += c * b;
                    scale += libm::fabsf(*c) * size;
                }
            }
        }
        let mut floor = 0.0_f32;
        for ((t, (low, high)), served) in boxes.target.iter().zip(reach).zip(PRIORITY_AXES) {
            if served {
                floor += (low - t).max(t - high).max(0.0);
                scale += libm::fabsf(*t);
            }
        }
        // Each row is a sum of at most INPUT_COUNT + 1 rounded products, computed twice
        // (here and in the candidate's residual): 4·(INPUT_COUNT + 1)·ε of the magnitudes
        // summed bounds both errors.
        const ROUNDING_TERMS: f32 = 4.0 * (INPUT_COUNT as f32 + 1.0);
        (floor, ROUNDING_TERMS * f32::EPSILON * scale)
    }

    /// Redistribution passes serving `axes`: each solves for the free inputs' step, clamps
    /// those that leave their box and freezes them. Returns the passes taken, or `None` if a
    /// solve failed.
    fn redistribute(&mut self, boxes: &Boxes, axes: &[bool; AXES]) -> Option<u8> {
        let mut passes = 0_u8;
        for _ in 0..boxes.passes {
            passes = passes.saturating_add(1);
            let residual = self.residual(boxes);
            let y = solve_weighted(boxes.columns, boxes.weight, &self.free, &residual, axes)?;
            let mut clamped_any = false;
            let lanes = self
                .commands
                .iter_mut()
                .zip(boxes.columns.iter())
                .zip(boxes.weight.iter())
                .zip(self.free.iter_mut())
                .zip(boxes.lower.iter().zip(boxes.upper.iter()))
                .zip(self.saturated.iter_mut());
            for (((((u, col), w), is_free), (lo, hi)), sat) in lanes {
                if !*is_free {
                    continue;
                }
                let step: f32 = col.iter().zip(y.iter()).map(|(c, yk)| c * yk).sum();
                let value = *u + w * step;
                if value < *lo || value > *hi {
                    *u = value.clamp(*lo, *hi);
                    *is_free = false;
                    *sat = true;
                    clamped_any = true;
                } else {
                    *u = value;
                }
            }
            if !clamped_any || !self.free.iter().any(|f| *f) {
                break;
            }
        }
        Some(passes)
    }

    /// Passes that add yaw and hold the other axes: each solves for the step that meets the
    /// yaw residual with zero change on the other rows, then takes as much of it as keeps
    /// every free input in its box (so the other rows stay exactly where they were) and
    /// freezes the input that bounded it. Returns the passes taken, or `None` if a solve failed.
    fn add_yaw(&mut self, boxes: &Boxes) -> Option<u8> {
        let mut passes = 0_u8;
        for _ in 0..boxes.passes {
            passes = passes.saturating_add(1);
            let mut residual = [0.0; AXES];
            if let (Some(r), Some(&yaw)) = (residual.get_mut(YAW), self.residual(boxes).get(YAW)) {
                *r = yaw;
            }
            let y = solve_weighted(
                boxes.columns,
                boxes.weight,
                &self.free,
                &residual,
                &ALL_AXES,
            )?;
            let mut steps = [0.0_f32; INPUT_COUNT];
            let mut fraction = 1.0_f32;
            let mut bound = None;
            let mut blocked = false;
            let lanes = steps
                .iter_mut()
                .zip(&self.commands)
                .zip(boxes.columns.iter().zip(boxes.weight.iter()))
                .zip(boxes.lower.iter().zip(boxes.upper.iter()))
                .zip(self.free.iter_mut().zip(self.saturated.iter_mut()))
                .enumerate();
            for (i, ((((step, u), (col, w)), (lo, hi)), (is_free, sat))) in lanes {
                if !*is_free {
                    continue;
                }
                *step = w * col.iter().zip(y.iter()).map(|(c, yk)| c * yk).sum::<f32>();
                let room = if *step > 0.0 {
                    hi - u
                } else if *step < 0.0 {
                    lo - u
                } else {
                    continue;
                };
                let allowed = room / *step;
                if allowed <= BLOCKED_FRACTION {
                    // Already at its box in the step's direction: it cannot take part, and the
                    // step is solved again without it (all such inputs leave in one pass).
                    (*is_free, *sat, blocked) = (false, true, true);
                } else if allowed < fraction {
                    fraction = allowed;
                    bound = Some(i);
                }
            }
            if !blocked {
                let lanes = self
                    .commands
                    .iter_mut()
                    .zip(&steps)
                    .zip(&self.free)
                    .zip(boxes.lower.iter().zip(boxes.upper.iter()));
                for (((u, step), is_free), (lo, hi)) in lanes {
                    if *is_free {
                        // The clamp only absorbs rounding at the bounding input's box edge.
                        *u = (*u + fraction * step).clamp(*lo, *hi);
                    }
                }
                let Some(i) = bound else {
                    break;
                };
                if let (Some(f), Some(s)) = (self.free.get_mut(i), self.saturated.get_mut(i)) {
                    (*f, *s) = (false, true);
                }
            }
            if !self.free.iter().any(|f| *f) {
                break;
            }
        }
        Some(passes)
    }
}

/// target − Σ over allocated inputs of column·command (fixed inputs are already in target).
fn residual(
    target: &[f32; AXES],
    columns: &[[f32; AXES]; INPUT_COUNT],
    commands: &[f32; INPUT_COUNT],
    roles: &[InputRole; INPUT_COUNT],
) -> [f32; AXES] {
    let mut out = *target;
    for ((col, u), role) in columns.iter().zip(commands).zip(roles) {
        if matches!(role, InputRole::Allocated { .. }) {
            for (o, c) in out.iter_mut().zip(col) {
                *o -= c * u;
            }
        }
    }
    out
}

/// y = (B_f W B_fᵀ + εI)⁻¹ r over the free inputs and the served `axes` (an axis not served
/// has y = 0: the step is the least one that meets the others, whatever it does to that one).
fn solve_weighted(
    columns: &[[f32; AXES]; INPUT_COUNT],
    weight: &[f32; INPUT_COUNT],
    free: &[bool; INPUT_COUNT],
    r: &[f32; AXES],
    axes: &[bool; AXES],
) -> Option<[f32; AXES]> {
    // Only the lower triangle: the only part the Cholesky solve reads.
    let mut a = [[0.0_f32; AXES]; AXES];
    for ((col, w), is_free) in columns.iter().zip(weight).zip(free) {
        if !*is_free {
            continue;
        }
        for (i, (row, ci)) in a.iter_mut().zip(col).enumerate() {
            let wci = w * ci;
            for (entry, cj) in row.iter_mut().zip(col).take(i.saturating_add(1)) {
                *entry += wci * cj;
            }
        }
    }
    for (k, row) in a.iter_mut().enumerate() {
        if let Some(d) = row.get_mut(k) {
            *d += RELATIVE_REGULARISATION * *d + ABSOLUTE_REGULARISATION;
        }
    }
    let mut r = *r;
    for (k, served) in axes.iter().enumerate() {
        if *served {
            continue;
        }
        for (i, row) in a.iter_mut().enumerate() {
            for (j, entry) in row.iter_mut().enumerate() {
                if i == k || j == k {
                    *entry = if i == j { 1.0 } else { 0.0 };
                }
            }
        }
        if let Some(rk) = r.get_mut(k) {
            *rk = 0.0;
        }
    }
    cholesky_solve(&a, &r)
}

#[cfg(test)]
#[allow(clippy::indexing_slicing, clippy::arithmetic_side_effects)] // tests may index
pub(crate) mod tests {
    use super::*;
    use crate::control::effectiveness::FlightCondition;
    use crate::fdd::test_noise::Noise;

    pub(crate) const TS: f32 = 0.01;

    pub(crate) fn cruise() -> FlightCondition {
        FlightCondition::from_air_data(0.65, 6_096.0, 205.0).unwrap_or(FlightCondition {
            dynamic_pressure_pa: 13_771.0,
            mach: 0.65,
            true_airspeed_m_s: 205.0,
            density_ratio: 0.533,
        })
    }

    pub(crate) fn trimmed_start() -> [f32; INPUT_COUNT] {
        let mut u = [0.0; INPUT_COUNT];
        for input in [
            Input::Throttle1,
            Input::Throttle2,
            Input::Throttle3,
            Input::Throttle4,
        ] {
            u[input.index()] = 0.6;
        }
        u
    }

    pub(crate) fn nominal_roles() -> [InputRole; INPUT_COUNT] {
        let mut roles = [InputRole::NOMINAL; INPUT_COUNT];
        roles[Input::Stabilizer.index()] = InputRole::Fixed {
            command: 0.0,
            position: Some(0.0),
        };
        roles
    }

    pub(crate) fn excluded() -> InputRole {
        InputRole::Fixed {
            command: 0.0,
            position: None,
        }
    }

    /// A demand given in coefficients (Cl, Cm, Cn) at `b`'s condition.
    pub(crate) fn demand(b: &Effectiveness, cl: f32, cm: f32, cn: f32) -> VirtualCommands {
        VirtualCommands {
            roll_nm: cl * b.row_unit[ROLL],
            pitch_nm: cm * b.row_unit[PITCH],
            yaw_nm: cn * b.row_unit[YAW],
            throttle_left: 0.6,
            throttle_right: 0.6,
            speed_brake_rad: 0.05,
        }
    }

    fn distribution() -> ControlDistribution {
        let config = DistributionConfig::default_for(TS);
        ControlDistribution::new(config, &trimmed_start()).unwrap_or(ControlDistribution {
            config,
            previous: [f32::NAN; INPUT_COUNT],
            limits: actuator_limits(),
        })
    }

    /// Runs `cycles` cycles at a constant demand, checking every command against its position
    /// limits and every change against its rate limit.
    fn run(
        dist: &mut ControlDistribution,
        demand: &VirtualCommands,
        b: &Effectiveness,
        roles: &[InputRole; INPUT_COUNT],
        cycles: usize,
    ) -> Allocation {
        let mut last = dist.allocate(demand, b, roles);
        for _ in 1..cycles {
            let before = *dist.previous();
            last = dist.allocate(demand, b, roles);
            assert!(last.solved);
            for (k, input) in Input::ALL.iter().enumerate() {
                let spec = input.actuator();
                let u = last.commands[k];
                assert!(u >= spec.min && u <= spec.max, "{} at {u}", input.name());
                if matches!(roles[k], InputRole::Allocated { .. }) {
                    let change = (u - before[k]).abs();
                    assert!(
                        change <= spec.rate_max * TS * 1.0001,
                        "{} moved {change}",
                        input.name()
                    );
                }
            }
        }
        last
    }

    /// B·u plus the moments of fixed inputs at their positions, in coefficients.
    fn achieved(
        b: &Effectiveness,
        u: &[f32; INPUT_COUNT],
        positions: &[(Input, f32)],
    ) -> [f32; AXES] {
        let mut actual = *u;
        for (input, position) in positions {
            actual[input.index()] = *position;
        }
        b.apply(&actual)
    }

    fn assert_moments_met(
        b: &Effectiveness,
        u: &[f32; INPUT_COUNT],
        d: &VirtualCommands,
        positions: &[(Input, f32)],
        tol: f32,
    ) {
        let got = achieved(b, u, positions);
        let want = b.to_rows([d.roll_nm, d.pitch_nm, d.yaw_nm, 0.0]);
        for axis in [ROLL, PITCH, YAW] {
            assert!(
                (got[axis] - want[axis]).abs() <= tol,
                "axis {axis}: {} vs {}",
                got[axis],
                want[axis]
            );
        }
    }

    #[test]
    fn distribution_meets_a_feasible_demand_within_position_and_rate_limits() {
        let b = Effectiveness::at(&cruise());
        let d = demand(&b, 0.01, 0.05, 0.005);
        let mut dist = distribution();
        let out = run(&mut dist, &d, &b, &nominal_roles(), 300);
        assert_moments_met(&b, &out.commands, &d, &[], 1e-5);
        // Thrust and speed brake at their commands; spoilers never below their rest.
        assert!(out.unmet.throttle_left.abs() < 1e-4 && out.unmet.throttle_right.abs() < 1e-4);
        assert!(out.unmet.roll_nm.abs() < 1e-4 * b.row_unit[ROLL]);
        let sum_thrust: f32 = out.commands[20..].iter().sum();
        assert!((sum_thrust - 2.4).abs() < 1e-3, "{sum_thrust}");
        // Right roll: right spoilers above the speed brake position, left ones below it.
        assert!(out.commands[Input::SpoilerRight3.index()] > 0.05);
        assert!(out.commands[Input::SpoilerLeft3.index()] < 0.05);
        assert!(out.commands[Input::AileronInnerLeft.index()] > 0.0);
    }

    #[test]
    fn excluding_any_single_device_the_rest_still_meet_a_feasible_demand() {
        let b = Effectiveness::at(&cruise());
        let d = demand(&b, 0.006, 0.04, 0.0015);
        for input in Input::ALL.iter().filter(|i| **i != Input::Stabilizer) {
            let mut roles = nominal_roles();
            roles[input.index()] = excluded();
            let mut dist = distribution();
            let out = run(&mut dist, &d, &b, &roles, 600);
            assert_eq!(
                out.commands[input.index()],
                0.0_f32.clamp(input.actuator().min, input.actuator().max)
            );
            assert_moments_met(&b, &out.commands, &d, &[], 2e-5);
            let unmet = out.unmet.to_array();
            assert!(
                unmet[..3]
                    .iter()
                    .zip(b.row_unit)
                    .all(|(u, unit)| (u / unit).abs() < 2e-5),
                "{} {unmet:?}",
                input.name()
            );
        }
    }

    #[test]
    fn feed_forward_cancels_a_stuck_aileron_in_the_linear_model() {
        let b = Effectiveness::at(&cruise());
        let d = demand(&b, 0.0, 0.02, 0.0);
        let stuck = (Input::AileronInnerLeft, 0.15);
        let mut roles = nominal_roles();
        roles[stuck.0.index()] = InputRole::Fixed {
            command: 0.0,
            position: Some(stuck.1),
        };
        let out = run(&mut distribution(), &d, &b, &roles, 300);
        // The moment at the stuck position, B_i·δ = 0.6·0.0638/2·0.15, is cancelled.
        assert_moments_met(&b, &out.commands, &d, &[stuck], 1e-5);
        // Without the feed-forward the same stuck surface leaves its whole moment.
        roles[stuck.0.index()] = excluded();
        let blind = run(&mut distribution(), &d, &b, &roles, 300);
        let roll = achieved(&b, &blind.commands, &[stuck])[ROLL];
        assert!((roll - 0.6 * 0.0638 / 2.0 * 0.15).abs() < 1e-5, "{roll}");
    }

    #[test]
    fn readmission_over_a_weight_ramp_moves_the_command_without_a_step() {
        let b = Effectiveness::at(&cruise());
        let d = demand(&b, 0.008, 0.02, 0.0);
        let input = Input::AileronOuterRight;
        let mut roles = nominal_roles();
        roles[input.index()] = excluded();
        let mut dist = distribution();
        run(&mut dist, &d, &b, &roles, 300);
        // Its command with full weight, for the continuity bound.
        let full = run(&mut distribution(), &d, &b, &nominal_roles(), 300).commands[input.index()];
        let ramp_cycles = 100;
        let mut previous = dist.previous()[input.index()];
        let mut largest_step = 0.0_f32;
        for k in 1..=ramp_cycles {
            roles[input.index()] = InputRole::Allocated {
                weight_scale: k as f32 / ramp_cycles as f32,
                efficiency: 1.0,
            };
            let out = dist.allocate(&d, &b, &roles);
            assert_moments_met(&b, &out.commands, &d, &[], 1e-5);
            largest_step = largest_step.max((out.commands[input.index()] - previous).abs());
            previous = out.commands[input.index()];
        }
        assert!((previous - full).abs() < 1e-4, "{previous} vs {full}");
        // No step: no cycle moves it more than twice the mean slope of the ramp.
        assert!(
            largest_step <= 2.0 * full.abs() / ramp_cycles as f32,
            "{largest_step} {full}"
        );
    }

    #[test]
    fn no_roll_device_left_is_handled_and_the_roll_demand_reported_unmet() {
        let b = Effectiveness::at(&cruise());
        let d = demand(&b, 0.01, 0.03, 0.0);
        let mut roles = nominal_roles();
        for input in Input::ALL {
            if matches!(
                input.kind(),
                InputKind::Aileron | InputKind::Spoiler | InputKind::Rudder
            ) {
                roles[input.index()] = excluded();
            }
        }
        let out = run(&mut distribution(), &d, &b, &roles, 300);
        assert!(out.solved);
        assert!((out.unmet.roll_nm - d.roll_nm).abs() < 1e-3 * d.roll_nm);
        // Pitch is still met by the elevators.
        assert!(out.unmet.pitch_nm.abs() < 1e-4 * b.row_unit[PITCH]);
    }

    #[test]
    fn an_infeasible_demand_saturates_and_reports_what_is_missing() {
        let b = Effectiveness::at(&cruise());
        let d = demand(&b, 0.5, 0.0, 0.0);
        let out = run(&mut distribution(), &d, &b, &nominal_roles(), 300);
        assert!(out.saturated.iter().any(|s| *s));
        // Every roll surface at its limit in the right direction.
        assert_eq!(
            out.commands[Input::AileronInnerLeft.index()],
            Input::AileronInnerLeft.actuator().max
        );
        assert_eq!(
            out.commands[Input::AileronInnerRight.index()],
            Input::AileronInnerRight.actuator().min
        );
        let achieved_cl = b.apply(&out.commands)[ROLL];
        let unmet_cl = out.unmet.roll_nm / b.row_unit[ROLL];
        assert!(
            unmet_cl > 0.4 && (achieved_cl + unmet_cl - 0.5).abs() < 1e-5,
            "{achieved_cl} {unmet_cl}"
        );
    }

    #[test]
    fn a_narrowed_rudder_travel_bounds_the_rudder_and_differential_thrust_takes_the_rest() {
        let b = Effectiveness::at(&cruise());
        // A yaw demand the full 30° rudder meets on its own, not a 9.2° one.
        let cn = 0.6 * b.column(Input::Rudder)[YAW] * Input::Rudder.actuator().max;
        let d = demand(&b, 0.0, 0.0, cn);
        let full = run(&mut distribution(), &d, &b, &nominal_roles(), 300);
        assert!(!full.saturated[Input::Rudder.index()]);
        let mut narrowed = distribution();
        let mut limits = *narrowed.travel_limits();
        let travel = crate::inputs::rudder_travel_limit(139.4);
        limits[Input::Rudder.index()] = (-travel, travel);
        narrowed.set_travel_limits(&limits);
        let out = run(&mut narrowed, &d, &b, &nominal_roles(), 300);
        let rudder = out.commands[Input::Rudder.index()];
        assert!(out.saturated[Input::Rudder.index()]);
        assert_eq!(rudder.abs(), travel, "{rudder}");
        let rudder_yaw = b.column(Input::Rudder)[YAW] * rudder;
        assert!(rudder_yaw * cn > 0.0);
        // The other devices (differential thrust above all) make up part of the rest.
        let total_yaw = b.apply(&out.commands)[YAW];
        assert!(
            (total_yaw - rudder_yaw) * cn > 0.0,
            "{total_yaw} {rudder_yaw}"
        );
        let left = out.commands[Input::Throttle1.index()] + out.commands[Input::Throttle2.index()];
        let right = out.commands[Input::Throttle3.index()] + out.commands[Input::Throttle4.index()];
        assert!((left - right).abs() > 1e-3, "{left} {right}");
        // A pair outside the actuator's own limits, inverted or not finite, is not taken.
        for bad in [(-1.0, 1.0), (0.1, -0.1), (f32::NAN, 0.1)] {
            limits[Input::Rudder.index()] = bad;
            narrowed.set_travel_limits(&limits);
            let spec = Input::Rudder.actuator();
            assert_eq!(
                narrowed.travel_limits()[Input::Rudder.index()],
                (spec.min, spec.max)
            );
        }
    }

    /// The random cases' source: a value between `lo` and `hi`.
    fn between(cases: &mut Noise, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * cases.unit()
    }

    #[test]
    fn skipping_a_priority_round_that_cannot_win_changes_no_bit() {
        // Demands from easy to infeasible on every axis, throttle demands that outrun their
        // rate limit, excluded, stuck, weakened and re-admitted inputs and a narrowed rudder:
        // the skipped round would always have been discarded, so the allocations are the same
        // to the bit, while many cycles save the round.
        let mut cases = Noise(0x9e37_79b9_7f4a_7c15);
        let mut saved = 0;
        for _ in 0..400 {
            let b = Effectiveness::at(&cruise());
            let mut roles = nominal_roles();
            for _ in 0..(cases.unit() * 3.0) as usize {
                let k = ((cases.unit() * 20.0) as usize).min(19);
                roles[k] = match (cases.unit() * 3.0) as u32 {
                    0 => excluded(),
                    1 => InputRole::Fixed {
                        command: 0.0,
                        position: Some(between(&mut cases, -0.2, 0.2)),
                    },
                    _ => InputRole::Allocated {
                        weight_scale: cases.unit(),
                        efficiency: cases.unit(),
                    },
                };
            }
            let mut fast = distribution();
            if cases.unit() < 0.3 {
                let mut limits = *fast.travel_limits();
                let travel = crate::inputs::rudder_travel_limit(between(&mut cases, 100.0, 250.0));
                limits[Input::Rudder.index()] = (-travel, travel);
                fast.set_travel_limits(&limits);
            }
            let mut full = fast.clone();
            for _ in 0..10 {
                let scale = [0.002, 0.02, 0.2][(cases.unit() * 3.0) as usize % 3];
                let mut d = demand(
                    &b,
                    between(&mut cases, -scale, scale),
                    between(&mut cases, -scale, scale),
                    between(&mut cases, -scale, scale),
                );
                d.throttle_left = between(&mut cases, 0.0, 1.0);
                d.throttle_right = between(&mut cases, 0.0, 1.0);
                d.speed_brake_rad = between(&mut cases, 0.0, 0.1);
                let a = fast.solve_skipping(&d, &b, &roles, true);
                let c = full.solve_skipping(&d, &b, &roles, false);
                for (x, y) in a.commands.iter().zip(&c.commands) {
                    assert_eq!(x.to_bits(), y.to_bits(), "{a:?} vs {c:?}");
                }
                for (x, y) in a.unmet.to_array().iter().zip(&c.unmet.to_array()) {
                    assert_eq!(x.to_bits(), y.to_bits(), "{a:?} vs {c:?}");
                }
                assert_eq!(a.saturated, c.saturated);
                assert_eq!(a.solved, c.solved);
                saved += usize::from(c.passes > a.passes);
                fast.previous = a.commands;
                full.previous = c.commands;
            }
        }
        assert!(saved > 400, "{saved} of 4,000 cycles saved a round");
    }

    #[test]
    fn a_throttle_at_its_rate_limit_takes_no_priority_round() {
        // The autothrottle asks for more thrust than one cycle's rate limit allows: thrust is
        // short whatever the surfaces do, so the four-axis solve stands without a second round.
        let b = Effectiveness::at(&cruise());
        let mut d = demand(&b, 0.002, 0.01, 0.001);
        let mut dist = distribution();
        run(&mut dist, &d, &b, &nominal_roles(), 300);
        d.throttle_left = 0.9;
        d.throttle_right = 0.9;
        let out = dist.solve_skipping(&d, &b, &nominal_roles(), true);
        let tried = dist.solve_skipping(&d, &b, &nominal_roles(), false);
        assert!(out.unmet.throttle_left > 0.1, "{:?}", out.unmet);
        assert!(
            tried.passes > out.passes,
            "{} vs {}",
            tried.passes,
            out.passes
        );
        assert_eq!(out.commands, tried.commands);
        assert_moments_met(&b, &out.commands, &d, &[], 1e-5);
    }

    #[test]
    fn a_demand_that_is_not_a_number_holds_the_last_commands() {
        let b = Effectiveness::at(&cruise());
        let mut dist = distribution();
        let good = dist.allocate(&demand(&b, 0.01, 0.0, 0.0), &b, &nominal_roles());
        let mut bad = demand(&b, 0.01, 0.0, 0.0);
        bad.yaw_nm = f32::NAN;
        let out = dist.allocate(&bad, &b, &nominal_roles());
        assert!(!out.solved);
        assert_eq!(out.commands, good.commands);
        let config = DistributionConfig {
            passes: 0,
            ..DistributionConfig::default_for(TS)
        };
        assert!(ControlDistribution::new(config, &trimmed_start()).is_err());
    }
}
