//! The active-set solver against an independent solution: on small cases built from the
//! aircraft's own columns of B, every assignment of the inputs to lower bound, upper bound or
//! free is solved in f64 by a dense normal-equation solve, and the cheapest feasible one is the
//! optimum (the true optimum is among them: its own assignment yields it). Demands inside and
//! outside the attainable set, with 0, 1 and 2 surfaces failed (pinned where they stuck).

use super::*;
use crate::control::distribution::tests::{cruise, TS};
use crate::control::effectiveness::Effectiveness;
use crate::fdd::test_noise::Noise;
use crate::inputs::Input;

/// The row costs γ W_v² of the default tuning, so the cases are conditioned as in flight.
const ROW_COST: [f32; AXES] = crate::control::distribution::wls::DEFAULT_ROW_COST;

const SMALL: [Input; 7] = [
    Input::AileronOuterLeft,
    Input::AileronInnerRight,
    Input::ElevatorLeft,
    Input::Rudder,
    Input::SpoilerLeft2,
    Input::SpoilerRight2,
    Input::Throttle1,
];
const N: usize = SMALL.len();

struct Case {
    columns: [[f32; AXES]; N],
    weight: [f32; N],
    preferred: [f32; N],
    lower: [f32; N],
    upper: [f32; N],
    start: [f32; N],
    target: [f32; AXES],
}

impl Case {
    fn problem(&self) -> WlsProblem<'_, N> {
        WlsProblem {
            columns: &self.columns,
            weight: &self.weight,
            preferred: &self.preferred,
            lower: &self.lower,
            upper: &self.upper,
            target: self.target,
            row_cost: ROW_COST,
        }
    }
}

/// A random case: boxes of rate limits over `box_time_s` around a random previous command,
/// `failed` of the first inputs pinned at a random stuck position, the demand B·u of a random
/// u inside the boxes times `reach` (1: attainable; larger: mostly not).
fn case(noise: &mut Noise, failed: usize, box_time_s: f32, reach: f32) -> Case {
    let b = Effectiveness::at(&cruise());
    let weights = crate::control::distribution::DistributionConfig::default_for(TS).weights;
    let mut c = Case {
        columns: [[0.0; AXES]; N],
        weight: [0.0; N],
        preferred: [0.0; N],
        lower: [0.0; N],
        upper: [0.0; N],
        start: [0.0; N],
        target: [0.0; AXES],
    };
    let mut inside = [0.0_f32; N];
    for (k, input) in SMALL.iter().enumerate() {
        let spec = input.actuator();
        let span = spec.max - spec.min;
        let previous = spec.min + span * noise.unit();
        let step = spec.rate_max * box_time_s;
        c.columns[k] = b.column(*input);
        c.weight[k] = weights[*input];
        c.lower[k] = (previous - step).max(spec.min);
        c.upper[k] = (previous + step).min(spec.max);
        c.preferred[k] = spec.min.max(0.0) + 0.1 * span * noise.unit();
        c.start[k] = previous;
        inside[k] = c.lower[k] + (c.upper[k] - c.lower[k]) * noise.unit();
        if k < failed {
            // Stuck where it was: pinned (zero weight), its moment still in the rows.
            c.weight[k] = 0.0;
            inside[k] = previous;
        }
    }
    for (axis, t) in c.target.iter_mut().enumerate() {
        *t = reach * (0..N).map(|k| c.columns[k][axis] * inside[k]).sum::<f32>();
    }
    c
}

fn cost(c: &Case, u: &[f64; N]) -> f64 {
    let mut j = 0.0;
    for k in 0..N {
        if c.weight[k] > 0.0 {
            let d = u[k] - f64::from(c.preferred[k]);
            j += d * d / f64::from(c.weight[k]);
        }
    }
    for axis in 0..AXES {
        let achieved: f64 = (0..N).map(|k| f64::from(c.columns[k][axis]) * u[k]).sum();
        let r = achieved - f64::from(c.target[axis]);
        j += f64::from(ROW_COST[axis]) * r * r;
    }
    j
}

/// Solves `h x = g` (dense, n ≤ M) by Gaussian elimination with partial pivoting.
fn gauss<const M: usize>(h: &mut [[f64; M]; M], g: &mut [f64; M], n: usize) -> Option<[f64; M]> {
    for col in 0..n {
        let pivot = (col..n).max_by(|a, b| h[*a][col].abs().total_cmp(&h[*b][col].abs()))?;
        if h[pivot][col].abs() < 1e-300 {
            return None;
        }
        h.swap(col, pivot);
        g.swap(col, pivot);
        for row in col + 1..n {
            let f = h[row][col] / h[col][col];
            for k in col..n {
                h[row][k] -= f * h[col][k];
            }
            g[row] -= f * g[col];
        }
    }
    let mut x = [0.0; M];
    for row in (0..n).rev() {
        let s: f64 = (row + 1..n).map(|k| h[row][k] * x[k]).sum();
        x[row] = (g[row] - s) / h[row][row];
    }
    Some(x)
}

/// The optimum by brute force over every assignment of the unpinned inputs.
fn brute_force(c: &Case) -> [f64; N] {
    let mut best = (f64::INFINITY, [0.0; N]);
    let combinations = 3_usize.pow(N as u32);
    for code in 0..combinations {
        let mut u = [0.0_f64; N];
        let mut free = [usize::MAX; N];
        let mut n_free = 0;
        let mut rest = code;
        for k in 0..N {
            let choice = rest % 3;
            rest /= 3;
            if c.weight[k] <= 0.0 {
                u[k] = f64::from(c.start[k]);
                continue;
            }
            match choice {
                0 => u[k] = f64::from(c.lower[k]),
                1 => u[k] = f64::from(c.upper[k]),
                _ => {
                    free[n_free] = k;
                    n_free += 1;
                }
            }
        }
        // Normal equations of the free inputs: (W_u² + Σ c_a b_a b_aᵀ) x = W_u² u_p + Σ c_a b_a r_a.
        let mut h = [[0.0_f64; N]; N];
        let mut g = [0.0_f64; N];
        for i in 0..n_free {
            let ki = free[i];
            h[i][i] += 1.0 / f64::from(c.weight[ki]);
            g[i] += f64::from(c.preferred[ki]) / f64::from(c.weight[ki]);
        }
        for axis in 0..AXES {
            let held: f64 = (0..N)
                .filter(|k| !free[..n_free].contains(k))
                .map(|k| f64::from(c.columns[k][axis]) * u[k])
                .sum();
            let r = f64::from(c.target[axis]) - held;
            let w = f64::from(ROW_COST[axis]);
            for i in 0..n_free {
                let bi = f64::from(c.columns[free[i]][axis]);
                g[i] += w * bi * r;
                for j in 0..n_free {
                    h[i][j] += w * bi * f64::from(c.columns[free[j]][axis]);
                }
            }
        }
        let Some(x) = gauss(&mut h, &mut g, n_free) else {
            continue;
        };
        let mut feasible = true;
        for i in 0..n_free {
            let k = free[i];
            u[k] = x[i];
            feasible &=
                x[i] >= f64::from(c.lower[k]) - 1e-12 && x[i] <= f64::from(c.upper[k]) + 1e-12;
        }
        if feasible {
            let j = cost(c, &u);
            if j < best.0 {
                best = (j, u);
            }
        }
    }
    best.1
}

fn check_against_brute_force(seed: u64, failed: usize, box_time_s: f32, reach: f32) -> u8 {
    let mut noise = Noise(seed);
    let mut most = 0;
    for trial in 0..40 {
        let c = case(&mut noise, failed, box_time_s, reach);
        let Some(s) = solve(&c.problem(), &c.start, &[Bound::Free; N], 50) else {
            panic!("trial {trial}: solve failed");
        };
        assert!(
            s.converged,
            "trial {trial}: not converged in {}",
            s.iterations
        );
        most = most.max(s.iterations);
        let reference = brute_force(&c);
        for k in 0..N {
            assert!(s.commands[k] >= c.lower[k] || c.weight[k] == 0.0);
            assert!(s.commands[k] <= c.upper[k] || c.weight[k] == 0.0);
            let error = (f64::from(s.commands[k]) - reference[k]).abs();
            assert!(
                error <= 1e-5,
                "trial {trial} ({failed} failed, reach {reach}): {} at {} vs {}",
                SMALL[k].name(),
                s.commands[k],
                reference[k]
            );
        }
        // Warm-started from its own working set, the optimum is certified in one iteration.
        let Some(again) = solve(&c.problem(), &s.commands, &s.working_set, 50) else {
            panic!("trial {trial}: warm solve failed");
        };
        assert_eq!(again.iterations, 1, "trial {trial}");
        for k in 0..N {
            assert!((again.commands[k] - s.commands[k]).abs() <= 1e-6);
        }
    }
    most
}

#[test]
fn matches_brute_force_on_attainable_demands() {
    for failed in 0..=2 {
        for box_time_s in [TS, 0.2, 5.0] {
            check_against_brute_force(11 + failed as u64, failed, box_time_s, 1.0);
        }
    }
}

#[test]
fn matches_brute_force_on_demands_outside_the_attainable_set() {
    for failed in 0..=2 {
        for (box_time_s, reach) in [(TS, 3.0), (0.2, 2.0), (5.0, 4.0), (5.0, 1.3)] {
            check_against_brute_force(101 + failed as u64, failed, box_time_s, reach);
        }
    }
}

#[test]
fn the_iteration_bound_returns_a_feasible_iterate_no_costlier_than_the_start() {
    let mut noise = Noise(7);
    let mut stopped = 0;
    for _ in 0..40 {
        let c = case(&mut noise, 1, 5.0, 3.0);
        let Some(s) = solve(&c.problem(), &c.start, &[Bound::Free; N], 1) else {
            panic!("solve failed");
        };
        assert_eq!(s.iterations, 1);
        stopped += usize::from(!s.converged);
        let (start, _) = initial(&c.problem(), &c.start, &[Bound::Free; N]);
        let as_f64 = |u: &[f32; N]| u.map(f64::from);
        for k in 0..N {
            if c.weight[k] > 0.0 {
                assert!(s.commands[k] >= c.lower[k] && s.commands[k] <= c.upper[k]);
            } else {
                assert_eq!(s.commands[k], c.start[k]);
            }
        }
        let (after, before) = (cost(&c, &as_f64(&s.commands)), cost(&c, &as_f64(&start)));
        assert!(after <= before * (1.0 + 1e-6), "{after} > {before}");
    }
    // Outside the attainable set a cold start takes more than one iteration.
    assert!(stopped > 30, "{stopped}");
}

#[test]
fn a_pinned_input_keeps_its_start_and_a_bad_value_is_refused() {
    let mut noise = Noise(3);
    let mut c = case(&mut noise, 2, 0.2, 1.0);
    let Some(s) = solve(&c.problem(), &c.start, &[Bound::Upper; N], 50) else {
        panic!("solve failed");
    };
    assert_eq!(s.commands[0], c.start[0]);
    assert_eq!(s.working_set[0], Bound::Pinned);
    assert_eq!(s.working_set[1], Bound::Pinned);
    c.target[0] = f32::NAN;
    assert_eq!(solve(&c.problem(), &c.start, &[Bound::Free; N], 50), None);
}

/// A KKT certificate over all 24 inputs, in f64: with the solver's working set, the optimum
/// of the problem with the held inputs at their bounds (a dense solve, not the solver's small
/// system) lies inside the free ones' boxes and has every held input's gradient pointing out
/// of its box (for a convex problem: it is the optimum), and the solver's commands are within
/// 1e-5 of it.
fn certify<const M: usize>(p: &WlsProblem<M>, s: &WlsSolution<M>, label: &str) {
    let u: [f64; M] = s.commands.map(f64::from);
    let free: std::vec::Vec<usize> = (0..M)
        .filter(|k| s.working_set[*k] == Bound::Free)
        .collect();
    let n = free.len();
    let mut h = [[0.0_f64; M]; M];
    let mut g = [0.0_f64; M];
    for (i, k) in free.iter().enumerate() {
        h[i][i] = 1.0 / f64::from(p.weight[*k]);
        g[i] = f64::from(p.preferred[*k]) / f64::from(p.weight[*k]);
    }
    for axis in 0..AXES {
        let held: f64 = (0..M)
            .filter(|k| !free.contains(k))
            .map(|k| f64::from(p.columns[k][axis]) * u[k])
            .sum();
        let cost = f64::from(p.row_cost[axis]);
        for (i, ki) in free.iter().enumerate() {
            let bi = f64::from(p.columns[*ki][axis]);
            g[i] += cost * bi * (f64::from(p.target[axis]) - held);
            for (j, kj) in free.iter().enumerate() {
                h[i][j] += cost * bi * f64::from(p.columns[*kj][axis]);
            }
        }
    }
    let Some(x) = gauss(&mut h, &mut g, n) else {
        panic!("{label}: reference solve failed");
    };
    // The reference point: the held inputs at their bounds (exact), the free ones at the f64
    // optimum. Its multipliers are judged there, not at the f32 commands: with row costs of
    // 10¹⁰ the commands' rounding alone would move a gradient by 10².
    let mut exact = u;
    for (i, k) in free.iter().enumerate() {
        let error = (x[i] - u[*k]).abs();
        assert!(error <= 1e-5, "{label}: input {k} at {} vs {}", u[*k], x[i]);
        let (lo, hi) = (f64::from(p.lower[*k]), f64::from(p.upper[*k]));
        assert!(
            x[i] >= lo - 1e-9 && x[i] <= hi + 1e-9,
            "{label}: reference {k} outside"
        );
        exact[*k] = x[i];
    }
    let mut residual = [0.0_f64; AXES];
    for (axis, r) in residual.iter_mut().enumerate() {
        *r = (0..M)
            .map(|k| f64::from(p.columns[k][axis]) * exact[k])
            .sum::<f64>()
            - f64::from(p.target[axis]);
    }
    for k in 0..M {
        let w = f64::from(p.weight[k]);
        // w times the gradient: the move the input would make, in input units.
        let wish = -(exact[k] - f64::from(p.preferred[k]))
            - w * (0..AXES)
                .map(|a| f64::from(p.row_cost[a]) * f64::from(p.columns[k][a]) * residual[a])
                .sum::<f64>();
        match s.working_set[k] {
            Bound::Lower => assert!(wish <= 1e-5, "{label}: input {k} would rise by {wish}"),
            Bound::Upper => assert!(wish >= -1e-5, "{label}: input {k} would fall by {wish}"),
            Bound::Free | Bound::Pinned => {}
        }
        if s.working_set[k] != Bound::Pinned {
            assert!(
                s.commands[k] >= p.lower[k] && s.commands[k] <= p.upper[k],
                "{label}: {k}"
            );
        }
    }
}

#[test]
fn is_optimal_over_all_inputs_with_zero_one_and_two_surfaces_failed() {
    use crate::control::distribution::tests::{demand, excluded, nominal_roles, trimmed_start};
    use crate::control::distribution::{
        Allocator, ControlDistribution, DistributionConfig, WlsConfig,
    };
    use crate::inputs::PerInput;
    let b = Effectiveness::at(&cruise());
    let mut noise = Noise(23);
    let failures: [&[(Input, f32)]; 3] = [
        &[],
        &[(Input::AileronInnerLeft, 0.2)],
        &[(Input::AileronInnerLeft, 0.2), (Input::Rudder, -0.05)],
    ];
    let mut most = 0;
    for failed in failures {
        let mut roles = nominal_roles();
        for (input, position) in failed {
            roles[*input] = crate::control::distribution::InputRole::Fixed {
                command: 0.0,
                position: Some(*position),
            };
        }
        roles[Input::SpoilerRight6] = if failed.len() == 2 {
            excluded()
        } else {
            roles[Input::SpoilerRight6]
        };
        for trial in 0..60 {
            let scale = if trial % 2 == 0 { 0.5 } else { 4.0 };
            let d = demand(
                &b,
                scale * 0.01 * (2.0 * noise.unit() - 1.0),
                scale * 0.08 * (2.0 * noise.unit() - 1.0),
                scale * 0.01 * (2.0 * noise.unit() - 1.0),
            );
            let config = DistributionConfig::default_for(TS);
            let Ok(dist) = ControlDistribution::new(config, &trimmed_start()) else {
                panic!("config");
            };
            // Each trial from a random previous command, so the rate boxes bind at random.
            let mut dist = dist.with_allocator(Allocator::Wls);
            let start = PerInput::from_fn(|input| {
                let spec = input.actuator();
                spec.min + (spec.max - spec.min) * noise.unit()
            });
            dist.start_from(&start);
            let (boxes, first) = dist.boxes(&d, &b, &roles);
            let out = dist.allocate(&d, &b, &roles);
            assert!(out.solved);
            most = most.max(out.passes);
            let preferred = crate::control::distribution::wls::wls_preferred(&d, &roles, &first);
            let problem =
                crate::control::distribution::wls::wls_problem(&boxes, &preferred, ROW_COST);
            let solution = WlsSolution {
                commands: out.commands.0,
                working_set: dist.working_set.0,
                iterations: out.passes,
                converged: true,
            };
            certify(
                &problem,
                &solution,
                &std::format!(
                    "{} failed, trial {trial}, {} iterations",
                    failed.len(),
                    out.passes
                ),
            );
        }
    }
    // A cold start over 23 inputs, inside the default bound (so every trial was certified
    // at a converged solution, not at the bound's last iterate).
    assert!(most < WlsConfig::default().max_iterations, "{most}");
    std::println!("most iterations from a cold start: {most}");
}
