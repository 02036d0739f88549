//! The weighted least-squares allocator ([`Allocator::Wls`]): the cycle's boxes, columns and
//! weights of the redistributed pseudo-inverse (so the same roles, health and limits), solved
//! to the optimum by the active-set method of [`super::active_set`], warm-started from the
//! last cycle's working set.
//!
//! The axes' priorities are the row weights W_v: a shortfall in roll or pitch costs more than
//! one in yaw, which costs more than one in thrust, each in row units (moment coefficients,
//! and the thrust row of [`crate::control::effectiveness`]). γ is large, so a demand inside
//! the attainable set is met to about 10⁻⁴ of itself even on an axis that has lost its main
//! device (γ⁻¹W_v⁻² is 10⁻¹⁰ of a row unit² in roll against B W Bᵀ's ≈ 2·10⁻³, 1.1·10⁻⁹ in yaw
//! against the 8·10⁻⁶ the spoilers and engines give without the rudder), and outside it the
//! shortfall is shared by those costs. The small system is solved in f64, which such a γ
//! needs ([`super::active_set`]).
//! The preferred position u_p and the weights are the pseudo-inverse's, so within the
//! attainable set both allocators agree.

use super::active_set::{self, Bound, WlsProblem};
use super::passes::{Boxes, Candidate};
use super::{unmet, Allocation, ControlDistribution, InputRole};
use crate::control::effectiveness::{Effectiveness, AXES};
use crate::control::VirtualCommands;
use crate::inputs::{PerInput, INPUT_COUNT};

/// Which allocator distributes the moments (`redistributed` or `wls` in files).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Allocator {
    /// The redistributed weighted pseudo-inverse with its priority round (the parent module).
    #[default]
    Redistributed,
    /// Weighted least squares by the active-set method (this module).
    Wls,
}

/// γ of the default tuning.
pub const DEFAULT_GAMMA: f32 = 1e10;
/// W_v of the default tuning: roll and pitch 1, yaw 0.3, thrust 0.1.
pub const DEFAULT_AXIS_WEIGHTS: [f32; AXES] = [1.0, 1.0, 0.3, 0.1];
/// γ W_v² of the default tuning.
pub const DEFAULT_ROW_COST: [f32; AXES] = {
    let w = DEFAULT_AXIS_WEIGHTS;
    [
        DEFAULT_GAMMA * w[0] * w[0],
        DEFAULT_GAMMA * w[1] * w[1],
        DEFAULT_GAMMA * w[2] * w[2],
        DEFAULT_GAMMA * w[3] * w[3],
    ]
};

/// The WLS allocator's tuning (the input weights W_u² = 1/w are the distribution's).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WlsConfig {
    /// γ: the weight of meeting the demand against staying near the preferred position.
    pub gamma: f32,
    /// W_v per row (roll, pitch, yaw, thrust): the axes' priorities.
    pub axis_weights: [f32; AXES],
    /// Most subproblem solves a cycle may take, 1..=255; when hit, the cycle flies the last
    /// feasible iterate (see [`super::active_set`]).
    pub max_iterations: u8,
}

impl Default for WlsConfig {
    /// γ = 10¹⁰, W_v = (1, 1, 0.3, 0.1), at most 64 iterations: a cold start over the 23
    /// allocated inputs from random commands takes up to 51 in the tests; warm-started
    /// cycles take one to three.
    fn default() -> WlsConfig {
        WlsConfig {
            gamma: DEFAULT_GAMMA,
            axis_weights: DEFAULT_AXIS_WEIGHTS,
            max_iterations: 64,
        }
    }
}

impl WlsConfig {
    /// γ W_v² per row.
    pub fn row_cost(&self) -> [f32; AXES] {
        self.axis_weights.map(|w| self.gamma * w * w)
    }

    /// True if γ and every W_v are positive, every row cost finite and at least one
    /// iteration allowed.
    pub fn is_valid(&self) -> bool {
        let positive = |v: f32| v.is_finite() && v > 0.0;
        positive(self.gamma)
            && self.axis_weights.iter().all(|w| positive(*w))
            && self.row_cost().iter().all(|c| positive(*c))
            && self.max_iterations > 0
    }
}

impl ControlDistribution {
    /// One cycle of the WLS allocator; keeps the working set for the next. A demand or role
    /// that is not finite, or a failed solve, holds last cycle's commands (`solved = false`)
    /// and starts the next cycle cold.
    pub(super) fn solve_wls(
        &mut self,
        demand: &VirtualCommands,
        b: &Effectiveness,
        roles: &PerInput<InputRole>,
    ) -> Allocation {
        let held = self.held(demand);
        if !demand.is_finite() || roles.iter().any(|r| !r.is_finite()) {
            self.working_set = PerInput::splat(Bound::Free);
            return held;
        }
        let (boxes, start) = self.boxes(demand, b, roles);
        let preferred = wls_preferred(demand, roles, &start);
        // Free inputs start where they were (inside this cycle's rate box by construction);
        // pinned ones where the pseudo-inverse would put them.
        let initial = PerInput::from_fn(|input| {
            if start.free[input] {
                self.previous[input]
            } else {
                start.commands[input]
            }
        });
        let problem = wls_problem(&boxes, &preferred, self.config.wls.row_cost());
        let solution = active_set::solve(
            &problem,
            &initial.0,
            &self.working_set.0,
            self.config.wls.max_iterations,
        );
        let Some(solution) = solution.filter(|s| s.commands.iter().all(|u| u.is_finite())) else {
            self.working_set = PerInput::splat(Bound::Free);
            return held;
        };
        self.working_set = PerInput(solution.working_set);
        let commands = PerInput(solution.commands);
        Allocation {
            commands,
            unmet: unmet(demand, b, &boxes, &commands),
            saturated: self
                .working_set
                .map(|bound| matches!(bound, Bound::Lower | Bound::Upper)),
            passes: solution.iterations,
            solved: true,
        }
    }
}

/// The preferred position of each input: an allocated one's (scaled by its weight), a fixed
/// one where it is held.
pub(super) fn wls_preferred(
    demand: &VirtualCommands,
    roles: &PerInput<InputRole>,
    start: &Candidate,
) -> PerInput<f32> {
    PerInput::from_fn(|input| match roles[input] {
        InputRole::Allocated { weight_scale, .. } => {
            weight_scale.clamp(0.0, 1.0) * super::preferred(input, demand)
        }
        InputRole::Fixed { .. } => start.commands[input],
    })
}

/// The problem the allocator solves within this cycle's `boxes`.
pub(super) fn wls_problem<'a>(
    boxes: &'a Boxes<'_>,
    preferred: &'a PerInput<f32>,
    row_cost: [f32; AXES],
) -> WlsProblem<'a, INPUT_COUNT> {
    WlsProblem {
        columns: &boxes.columns.0,
        weight: &boxes.weight.0,
        preferred: &preferred.0,
        lower: &boxes.lower.0,
        upper: &boxes.upper.0,
        target: boxes.target,
        row_cost,
    }
}
