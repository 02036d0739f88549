//! Weighted least-squares control allocation by an active-set method (Härkegård, "Efficient
//! active set algorithms for solving constrained least squares problems in aircraft control
//! allocation", CDC 2002), over any number `N` of inputs and the [`AXES`] rows of B.
//!
//! The problem is
//!
//! ```text
//! min  ‖W_u (u − u_p)‖² + γ ‖W_v (B u − v)‖²      subject to  lower ≤ u ≤ upper
//! ```
//!
//! with W_u² = 1/w (w the input's weight, larger = used more, as in the pseudo-inverse) and
//! the row costs c = γ W_v² given directly. It is strictly convex, so its minimum is unique.
//!
//! The method keeps a working set of inputs held at a bound; the others are free. Each
//! iteration solves the problem with the held inputs fixed and no bounds on the free ones.
//! With W_u diagonal that solve is small: the free optimum is u_f = u_p,f + W_f B_fᵀ μ with
//!
//! ```text
//! (B_f W_f B_fᵀ + C⁻¹) μ = v − B_h u_h − B_f u_p,f          (C = diag(c), W_f = diag(w_f))
//! ```
//!
//! an [`AXES`]×[`AXES`] Cholesky solve whatever N is (the matrix identity of the weighted
//! pseudo-inverse, with γ⁻¹W_v⁻² in place of its regularisation), and μ = C (v − B u) is the
//! rows' weighted residual, so the multipliers come from it without the cancellation of
//! forming B u − v and scaling it by γ. Then:
//!
//! - if the free optimum is inside every box, the iterate moves there, and each held input's
//!   multiplier λ_i = ±(u_i − u_p,i − w_i b_iᵀ μ)/w_i (+ at a lower, − at an upper bound) says
//!   whether it would rather move into its box; if none would (all λ ≥ −tolerance), the
//!   iterate is the optimum; else the input with the most negative λ is freed;
//! - else the iterate moves towards it as far as every box allows and the input that stopped
//!   it is held at that bound.
//!
//! Every iterate is feasible and each step lowers the cost, so the working set never repeats
//! in exact arithmetic and the method ends in finitely many iterations. The caller bounds them
//! ([`solve`]'s `max_iterations`): **when the bound is hit, the result is the last iterate**:
//! inside every box, no costlier than the start, `converged = false`. Warm-started from the
//! last cycle's working set, a cycle whose saturations have not changed takes one iteration.
//!
//! An input with zero weight, or whose box is a point, is pinned: it keeps its start value and
//! is never freed. Allocation-free, bounded loops, no index that can panic.

use crate::control::effectiveness::AXES;
use crate::control::linalg::cholesky_solve;

/// Where an input stands in the working set.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Bound {
    /// Free to move inside its box.
    #[default]
    Free,
    /// Held at its lower bound.
    Lower,
    /// Held at its upper bound.
    Upper,
    /// Not allocated: zero weight or a point box; keeps its start value.
    Pinned,
}

/// A multiplier at least this negative (in input units, as the move the input would make if
/// freed: rad or throttle fraction) frees the input: well above the rounding of a solve in
/// f32, well below any command a surface can resolve.
pub const RELEASE_TOLERANCE: f32 = 1e-6;

/// One allocation problem over `N` inputs.
#[derive(Clone, Copy, Debug)]
pub struct WlsProblem<'a, const N: usize> {
    /// Column of B per input, in row units.
    pub columns: &'a [[f32; AXES]; N],
    /// Weight w per input (W_u² = 1/w); zero pins the input.
    pub weight: &'a [f32; N],
    /// Preferred position u_p per input.
    pub preferred: &'a [f32; N],
    /// Lowest value per input (position ∩ rate box).
    pub lower: &'a [f32; N],
    /// Highest value per input.
    pub upper: &'a [f32; N],
    /// The demand v in row units (less the moments of inputs not in the problem).
    pub target: [f32; AXES],
    /// Cost c = γ W_v² of each row's residual, positive and finite.
    pub row_cost: [f32; AXES],
}

/// The result of [`solve`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WlsSolution<const N: usize> {
    /// The commands: inside every box; a pinned input at its start value.
    pub commands: [f32; N],
    /// The final working set (the warm start of the next cycle).
    pub working_set: [Bound; N],
    /// Subproblem solves taken.
    pub iterations: u8,
    /// False if `max_iterations` ended the search before the optimum was certified.
    pub converged: bool,
}

/// Solves `problem` from `start` (each input's start value; a pinned input keeps it, the
/// others are clamped into their boxes) and the working set `warm` (an input held there
/// starts at that bound; [`Bound::Pinned`] there counts as free). Takes at most
/// `max_iterations` subproblem solves. `None` if a solve failed (a value not finite).
#[must_use]
pub fn solve<const N: usize>(
    problem: &WlsProblem<N>,
    start: &[f32; N],
    warm: &[Bound; N],
    max_iterations: u8,
) -> Option<WlsSolution<N>> {
    let (mut u, mut set) = initial(problem, start, warm);
    let mut iterations = 0_u8;
    while iterations < max_iterations {
        iterations = iterations.saturating_add(1);
        let mu = free_optimum(problem, &u, &set)?;
        let optimum = free_commands(problem, &u, &set, &mu);
        match blocking_step(problem, &u, &set, &optimum) {
            Some((fraction, blocker, side)) => {
                step_towards(problem, &mut u, &set, &optimum, fraction);
                hold(problem, &mut u, &mut set, blocker, side);
            }
            None => {
                u = optimum;
                match most_negative_multiplier(problem, &u, &set, &mu) {
                    Some(k) => {
                        if let Some(b) = set.get_mut(k) {
                            *b = Bound::Free;
                        }
                    }
                    None => {
                        return Some(WlsSolution {
                            commands: u,
                            working_set: set,
                            iterations,
                            converged: true,
                        })
                    }
                }
            }
        }
    }
    Some(WlsSolution {
        commands: u,
        working_set: set,
        iterations,
        converged: false,
    })
}

/// The feasible start: pinned inputs at their start value, held ones at their bound, free ones
/// at their start clamped into their box.
fn initial<const N: usize>(
    p: &WlsProblem<N>,
    start: &[f32; N],
    warm: &[Bound; N],
) -> ([f32; N], [Bound; N]) {
    let mut u = *start;
    let mut set = *warm;
    let lanes = u
        .iter_mut()
        .zip(set.iter_mut())
        .zip(p.weight.iter())
        .zip(p.lower.iter().zip(p.upper.iter()));
    for (((ui, bound), w), (lo, hi)) in lanes {
        if !(*w > 0.0 && lo < hi) {
            *bound = Bound::Pinned;
            continue;
        }
        (*ui, *bound) = match *bound {
            Bound::Lower => (*lo, Bound::Lower),
            Bound::Upper => (*hi, Bound::Upper),
            Bound::Free | Bound::Pinned => (ui.clamp(*lo, *hi), Bound::Free),
        };
    }
    (u, set)
}

/// μ of the subproblem with the held and pinned inputs where they are and the free ones
/// unbounded (the module doc's equation).
///
/// In f64: outside the attainable set μ = C (v − B u) is large (C is 10¹⁰ in roll), and a free
/// input's u_p + w b_iᵀ μ is the small difference of large terms, which in f32 would move the
/// commands by 10⁻⁴ rad. The data and the commands stay f32.
fn free_optimum<const N: usize>(
    p: &WlsProblem<N>,
    u: &[f32; N],
    set: &[Bound; N],
) -> Option<[f64; AXES]> {
    let mut a = [[0.0_f64; AXES]; AXES];
    for (k, (row, cost)) in a.iter_mut().zip(p.row_cost).enumerate() {
        if let Some(d) = row.get_mut(k) {
            *d = 1.0 / f64::from(cost);
        }
    }
    let mut r = p.target.map(f64::from);
    let lanes = p
        .columns
        .iter()
        .zip(p.weight.iter())
        .zip(u.iter().zip(p.preferred.iter()))
        .zip(set.iter());
    for (((col, w), (ui, up)), bound) in lanes {
        let at = f64::from(if *bound == Bound::Free { *up } else { *ui });
        for (rk, c) in r.iter_mut().zip(col) {
            *rk -= f64::from(*c) * at;
        }
        if *bound != Bound::Free {
            continue;
        }
        // Only the lower triangle: the only part the Cholesky solve reads.
        for (i, (row, ci)) in a.iter_mut().zip(col).enumerate() {
            let wci = f64::from(*w) * f64::from(*ci);
            for (entry, cj) in row.iter_mut().zip(col).take(i.saturating_add(1)) {
                *entry += wci * f64::from(*cj);
            }
        }
    }
    cholesky_solve(&a, &r)
}

/// Where input i would go if free: u_p,i + w_i b_iᵀ μ.
fn unbounded(col: &[f32; AXES], w: f32, up: f32, mu: &[f64; AXES]) -> f64 {
    let dot: f64 = col.iter().zip(mu).map(|(c, m)| f64::from(*c) * m).sum();
    f64::from(up) + f64::from(w) * dot
}

/// The subproblem's optimum: u_p,i + w_i b_iᵀ μ for free inputs, the rest where they are.
fn free_commands<const N: usize>(
    p: &WlsProblem<N>,
    u: &[f32; N],
    set: &[Bound; N],
    mu: &[f64; AXES],
) -> [f32; N] {
    let mut out = *u;
    let lanes = out
        .iter_mut()
        .zip(set.iter())
        .zip(p.columns.iter().zip(p.weight.iter()))
        .zip(p.preferred.iter());
    for (((o, bound), (col, w)), up) in lanes {
        if *bound == Bound::Free {
            *o = unbounded(col, *w, *up, mu) as f32;
        }
    }
    out
}

/// The largest fraction of the step from `u` to `optimum` that keeps every free input in its
/// box, the input that bounds it and the bound it meets; `None` if the whole step fits.
fn blocking_step<const N: usize>(
    p: &WlsProblem<N>,
    u: &[f32; N],
    set: &[Bound; N],
    optimum: &[f32; N],
) -> Option<(f32, usize, Bound)> {
    let mut best: Option<(f32, usize, Bound)> = None;
    let lanes = u
        .iter()
        .zip(optimum.iter())
        .zip(set.iter())
        .zip(p.lower.iter().zip(p.upper.iter()))
        .enumerate();
    for (k, (((ui, target), bound), (lo, hi))) in lanes {
        if *bound != Bound::Free {
            continue;
        }
        let (edge, side) = if target > hi {
            (*hi, Bound::Upper)
        } else if target < lo {
            (*lo, Bound::Lower)
        } else {
            continue;
        };
        let step = target - ui;
        // The iterate is inside the box, so edge − u has the step's sign (or is zero).
        let fraction = ((edge - ui) / step).clamp(0.0, 1.0);
        if best.is_none_or(|(f, _, _)| fraction < f) {
            best = Some((fraction, k, side));
        }
    }
    best
}

/// Moves every free input `fraction` of the way to `optimum` (clamped: rounding only).
fn step_towards<const N: usize>(
    p: &WlsProblem<N>,
    u: &mut [f32; N],
    set: &[Bound; N],
    optimum: &[f32; N],
    fraction: f32,
) {
    let lanes = u
        .iter_mut()
        .zip(optimum.iter())
        .zip(set.iter())
        .zip(p.lower.iter().zip(p.upper.iter()));
    for (((ui, target), bound), (lo, hi)) in lanes {
        if *bound == Bound::Free {
            *ui = (*ui + fraction * (target - *ui)).clamp(*lo, *hi);
        }
    }
}

/// Holds input `k` at its bound `side`.
fn hold<const N: usize>(
    p: &WlsProblem<N>,
    u: &mut [f32; N],
    set: &mut [Bound; N],
    k: usize,
    side: Bound,
) {
    let edge = match side {
        Bound::Upper => p.upper.get(k),
        _ => p.lower.get(k),
    };
    if let (Some(ui), Some(bound), Some(edge)) = (u.get_mut(k), set.get_mut(k), edge) {
        (*ui, *bound) = (*edge, side);
    }
}

/// The held input whose multiplier is most negative beyond [`RELEASE_TOLERANCE`], if any:
/// `u` is the subproblem's optimum and `mu` its μ.
fn most_negative_multiplier<const N: usize>(
    p: &WlsProblem<N>,
    u: &[f32; N],
    set: &[Bound; N],
    mu: &[f64; AXES],
) -> Option<usize> {
    let mut worst: Option<(f64, usize)> = None;
    let lanes = u
        .iter()
        .zip(set.iter())
        .zip(p.columns.iter().zip(p.weight.iter()))
        .zip(p.preferred.iter())
        .enumerate();
    for (k, (((ui, bound), (col, w)), up)) in lanes {
        // The move the input would make if freed alone, against the side it is held on.
        let wish = unbounded(col, *w, *up, mu) - f64::from(*ui);
        let inward = match bound {
            Bound::Lower => wish,
            Bound::Upper => -wish,
            Bound::Free | Bound::Pinned => continue,
        };
        if inward > f64::from(RELEASE_TOLERANCE) {
            let lambda = -inward / f64::from(*w);
            if worst.is_none_or(|(l, _)| lambda < l) {
                worst = Some((lambda, k));
            }
        }
    }
    worst.map(|(_, k)| k)
}

#[cfg(test)]
#[allow(
    clippy::indexing_slicing,
    clippy::arithmetic_side_effects,
    clippy::needless_range_loop,
    clippy::panic
)] // tests may index, and loop over the reference's indices as the equations do
#[path = "active_set_tests.rs"]
mod tests;
