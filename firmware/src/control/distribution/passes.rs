//! The passes of one cycle's distribution: the redistributed weighted pseudo-inverse over the
//! free inputs, and the rounds of passes the axes' priorities call for (see the parent
//! module's doc).
//!
//! A round is at most [`super::MAX_PASSES`] passes of fixed cost; a cycle runs at most three
//! rounds (all four axes; then, when that leaves roll, pitch or thrust short, those three
//! alone and then yaw added without moving them), so its time is bounded whatever the demand.
//! Every function here is allocation-free and reads only the [`Boxes`] it is given.

use super::InputRole;
use crate::control::effectiveness::{AXES, YAW};
use crate::control::linalg::cholesky_solve;
use crate::inputs::{Input, PerInput, INPUT_COUNT};

/// Relative regularisation of B W Bᵀ's diagonal: keeps the solve defined when an axis has lost
/// all its devices (its row of B W is zero) without moving a well-posed solution by more than
/// about one part in 10⁵.
const RELATIVE_REGULARISATION: f32 = 1e-5;
/// Absolute floor of the regularisation, for a row that is exactly zero.
const ABSOLUTE_REGULARISATION: f32 = 1e-10;

/// The best candidate of the cycle's rounds, from `start`, and the passes taken; `None` if a
/// solve failed. All four axes first; if that leaves roll, pitch or thrust short, those three
/// alone, then as much yaw as the inputs they leave free give without moving them; the
/// priority candidate is taken only if it serves the priority axes better. With
/// `skip_futile`, the priority round is not run where it cannot win.
pub(super) fn best_of_rounds(
    boxes: &Boxes,
    start: Candidate,
    skip_futile: bool,
) -> Option<(Candidate, u8)> {
    let mut passes = 0_u8;
    let mut best = start;
    let used = best.redistribute(boxes, &ALL_AXES)?;
    passes = passes.saturating_add(used);
    let tolerance = PRIORITY_TOLERANCE * (1.0 + priority_error(&boxes.target));
    let best_error = priority_error(&best.residual(boxes));
    // The priority round is tried only if it could win: no command inside the boxes leaves
    // less priority shortfall than `floor` (a throttle at its rate limit, say), so when the
    // four-axis solve is within the tolerance of it, the round could only be discarded.
    let can_win = || {
        let (floor, rounding) = start.priority_floor(boxes);
        floor - rounding + tolerance < best_error
    };
    if best_error > tolerance && (!skip_futile || can_win()) {
        let mut priority = start;
        let used = priority.redistribute(boxes, &PRIORITY_AXES)?;
        passes = passes.saturating_add(used);
        let used = priority.add_yaw(boxes)?;
        passes = passes.saturating_add(used);
        if priority_error(&priority.residual(boxes)) + tolerance < best_error {
            best = priority;
        }
    }
    Some((best, passes))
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
pub(super) struct Boxes<'a> {
    /// The demand in row units, less the moments of the inputs whose position is known.
    pub(super) target: [f32; AXES],
    /// Each allocated input's column of B, scaled by its efficiency (zero for a fixed one).
    pub(super) columns: PerInput<[f32; AXES]>,
    /// Each input's weight this cycle (zero for a fixed one).
    pub(super) weight: PerInput<f32>,
    /// Each allocated input's box: the lowest command it may take this cycle.
    pub(super) lower: PerInput<f32>,
    /// Each allocated input's box: the highest command it may take this cycle.
    pub(super) upper: PerInput<f32>,
    /// Each input's role.
    pub(super) roles: &'a PerInput<InputRole>,
    /// Passes a round may take.
    pub(super) passes: usize,
}

/// A set of commands with the inputs still free to move and those clamped at their boxes.
#[derive(Clone, Copy)]
pub(super) struct Candidate {
    /// The commands.
    pub(super) commands: PerInput<f32>,
    /// Inputs still free to move.
    pub(super) free: PerInput<bool>,
    /// Inputs clamped at their boxes.
    pub(super) saturated: PerInput<bool>,
}

impl Candidate {
    fn residual(&self, boxes: &Boxes) -> [f32; AXES] {
        residual(&boxes.target, &boxes.columns, &self.commands, boxes.roles)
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
            let y = solve_weighted(&boxes.columns, &boxes.weight, &self.free, &residual, axes)?;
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
                &boxes.columns,
                &boxes.weight,
                &self.free,
                &residual,
                &ALL_AXES,
            )?;
            let mut steps = PerInput::splat(0.0_f32);
            let mut fraction = 1.0_f32;
            let mut bound = None;
            let mut blocked = false;
            let lanes = steps
                .iter_mut()
                .zip(&self.commands)
                .zip(boxes.columns.iter().zip(boxes.weight.iter()))
                .zip(boxes.lower.iter().zip(boxes.upper.iter()))
                .zip(self.free.iter_mut().zip(self.saturated.iter_mut()))
                .zip(Input::ALL);
            for (((((step, u), (col, w)), (lo, hi)), (is_free, sat)), input) in lanes {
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
                    bound = Some(input);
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
                let Some(input) = bound else {
                    break;
                };
                (self.free[input], self.saturated[input]) = (false, true);
            }
            if !self.free.iter().any(|f| *f) {
                break;
            }
        }
        Some(passes)
    }
}

/// target − Σ over allocated inputs of column·command (fixed inputs are already in target).
pub(super) fn residual(
    target: &[f32; AXES],
    columns: &PerInput<[f32; AXES]>,
    commands: &PerInput<f32>,
    roles: &PerInput<InputRole>,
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
    columns: &PerInput<[f32; AXES]>,
    weight: &PerInput<f32>,
    free: &PerInput<bool>,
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
