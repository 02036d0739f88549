//! The distribution's tests: the equations on hand-made demands, the limits, reconfiguration
//! through the roles, and the priority rounds compared bit for bit with and without skipping.

use super::*;
use crate::control::effectiveness::FlightCondition;
use crate::fdd::test_noise::Noise;

pub(crate) const TS: f32 = 0.01;

pub(crate) fn cruise() -> FlightCondition {
    FlightCondition::from_air_data(0.65, 6_096.0, 205.0).unwrap_or(FlightCondition {
        dynamic_pressure_pa: 13_771.0,
        mach: 0.65,
        true_airspeed_mps: 205.0,
        density_ratio: 0.533,
    })
}

pub(crate) fn trimmed_start() -> PerInput<f32> {
    let mut u = PerInput::splat(0.0);
    for input in [
        Input::Throttle1,
        Input::Throttle2,
        Input::Throttle3,
        Input::Throttle4,
    ] {
        u[input] = 0.6;
    }
    u
}

pub(crate) fn nominal_roles() -> PerInput<InputRole> {
    let mut roles = PerInput::splat(InputRole::NOMINAL);
    roles[Input::Stabilizer] = InputRole::Fixed {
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
        previous: PerInput::splat(f32::NAN),
        limits: actuator_limits(),
        allocator: Allocator::Redistributed,
        working_set: PerInput::splat(Bound::Free),
    })
}

/// Runs `cycles` cycles at a constant demand, checking every command against its position
/// limits and every change against its rate limit.
fn run(
    dist: &mut ControlDistribution,
    demand: &VirtualCommands,
    b: &Effectiveness,
    roles: &PerInput<InputRole>,
    cycles: usize,
) -> Allocation {
    let mut last = dist.allocate(demand, b, roles);
    for _ in 1..cycles {
        let before = *dist.previous();
        last = dist.allocate(demand, b, roles);
        assert!(last.solved);
        for input in Input::ALL {
            let spec = input.actuator();
            let u = last.commands[input];
            assert!(u >= spec.min && u <= spec.max, "{} at {u}", input.name());
            if matches!(roles[input], InputRole::Allocated { .. }) {
                let change = (u - before[input]).abs();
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
fn achieved(b: &Effectiveness, u: &PerInput<f32>, positions: &[(Input, f32)]) -> [f32; AXES] {
    let mut actual = *u;
    for (input, position) in positions {
        actual[*input] = *position;
    }
    b.apply(&actual)
}

fn assert_moments_met(
    b: &Effectiveness,
    u: &PerInput<f32>,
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
    let sum_thrust: f32 = out.commands.0[20..].iter().sum();
    assert!((sum_thrust - 2.4).abs() < 1e-3, "{sum_thrust}");
    // Right roll: right spoilers above the speed brake position, left ones below it.
    assert!(out.commands[Input::SpoilerRight3] > 0.05);
    assert!(out.commands[Input::SpoilerLeft3] < 0.05);
    assert!(out.commands[Input::AileronInnerLeft] > 0.0);
}

#[test]
fn excluding_any_single_device_the_rest_still_meet_a_feasible_demand() {
    let b = Effectiveness::at(&cruise());
    let d = demand(&b, 0.006, 0.04, 0.0015);
    for input in Input::ALL.into_iter().filter(|i| *i != Input::Stabilizer) {
        let mut roles = nominal_roles();
        roles[input] = excluded();
        let mut dist = distribution();
        let out = run(&mut dist, &d, &b, &roles, 600);
        assert_eq!(
            out.commands[input],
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
    roles[stuck.0] = InputRole::Fixed {
        command: 0.0,
        position: Some(stuck.1),
    };
    let out = run(&mut distribution(), &d, &b, &roles, 300);
    // The moment at the stuck position, B_i·δ = 0.6·0.0638/2·0.15, is cancelled.
    assert_moments_met(&b, &out.commands, &d, &[stuck], 1e-5);
    // Without the feed-forward the same stuck surface leaves its whole moment.
    roles[stuck.0] = excluded();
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
    roles[input] = excluded();
    let mut dist = distribution();
    run(&mut dist, &d, &b, &roles, 300);
    // Its command with full weight, for the continuity bound.
    let full = run(&mut distribution(), &d, &b, &nominal_roles(), 300).commands[input];
    let ramp_cycles = 100;
    let mut previous = dist.previous()[input];
    let mut largest_step = 0.0_f32;
    for k in 1..=ramp_cycles {
        roles[input] = InputRole::Allocated {
            weight_scale: k as f32 / ramp_cycles as f32,
            efficiency: 1.0,
        };
        let out = dist.allocate(&d, &b, &roles);
        assert_moments_met(&b, &out.commands, &d, &[], 1e-5);
        largest_step = largest_step.max((out.commands[input] - previous).abs());
        previous = out.commands[input];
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
            roles[input] = excluded();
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
        out.commands[Input::AileronInnerLeft],
        Input::AileronInnerLeft.actuator().max
    );
    assert_eq!(
        out.commands[Input::AileronInnerRight],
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
    assert!(!full.saturated[Input::Rudder]);
    let mut narrowed = distribution();
    let mut limits = *narrowed.travel_limits();
    let travel = crate::inputs::rudder_travel_limit(139.4);
    limits[Input::Rudder] = (-travel, travel);
    narrowed.set_travel_limits(&limits);
    let out = run(&mut narrowed, &d, &b, &nominal_roles(), 300);
    let rudder = out.commands[Input::Rudder];
    assert!(out.saturated[Input::Rudder]);
    assert_eq!(rudder.abs(), travel, "{rudder}");
    let rudder_yaw = b.column(Input::Rudder)[YAW] * rudder;
    assert!(rudder_yaw * cn > 0.0);
    // The other devices (differential thrust above all) make up part of the rest.
    let total_yaw = b.apply(&out.commands)[YAW];
    assert!(
        (total_yaw - rudder_yaw) * cn > 0.0,
        "{total_yaw} {rudder_yaw}"
    );
    let left = out.commands[Input::Throttle1] + out.commands[Input::Throttle2];
    let right = out.commands[Input::Throttle3] + out.commands[Input::Throttle4];
    assert!((left - right).abs() > 1e-3, "{left} {right}");
    // A pair outside the actuator's own limits, inverted or not finite, is not taken.
    for bad in [(-1.0, 1.0), (0.1, -0.1), (f32::NAN, 0.1)] {
        limits[Input::Rudder] = bad;
        narrowed.set_travel_limits(&limits);
        let spec = Input::Rudder.actuator();
        assert_eq!(
            narrowed.travel_limits()[Input::Rudder],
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
            roles.0[k] = match (cases.unit() * 3.0) as u32 {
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
            limits[Input::Rudder] = (-travel, travel);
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

#[test]
fn the_speed_brake_is_the_mean_of_every_spoiler_in_index_order() {
    let spoilers = Input::ALL
        .into_iter()
        .filter(|i| i.kind() == InputKind::Spoiler);
    assert!(SPOILERS.iter().copied().eq(spoilers));
}

#[test]
fn wls_meets_a_feasible_demand_within_limits_and_warm_starts_in_one_iteration() {
    let b = Effectiveness::at(&cruise());
    let d = demand(&b, 0.01, 0.05, 0.005);
    let mut dist = distribution().with_allocator(Allocator::Wls);
    let out = run(&mut dist, &d, &b, &nominal_roles(), 300);
    assert_moments_met(&b, &out.commands, &d, &[], 1e-5);
    // The total thrust is met; the optimum of these weights takes a little differential
    // thrust for yaw (w·b of a throttle is 0.3 % of the rudder's), which the pseudo-inverse's
    // priority round does not.
    let sum_thrust: f32 = out.commands.0[20..].iter().sum();
    assert!((sum_thrust - 2.4).abs() < 1e-3, "{sum_thrust}");
    assert!(out.unmet.throttle_left.abs() < 1e-3 && out.unmet.throttle_right.abs() < 1e-3);
    // Settled: the last cycle's working set is the optimum's, certified by one solve.
    assert_eq!(out.passes, 1);
    // With a surface stuck, its moment is compensated as by the pseudo-inverse.
    let mut roles = nominal_roles();
    roles[Input::AileronInnerLeft] = InputRole::Fixed {
        command: 0.0,
        position: Some(0.15),
    };
    let out = run(&mut dist, &d, &b, &roles, 300);
    assert_moments_met(
        &b,
        &out.commands,
        &d,
        &[(Input::AileronInnerLeft, 0.15)],
        1e-5,
    );
}

/// Share of `demands` random demands inside the attainable moment set that each allocator
/// meets to 1e-5 in every moment row (coefficients), from a cold start with boxes of one
/// second of rate limit (the whole travel of every surface), with `failed` inputs stuck at 0.
fn coverage(failed: &[Input], demands: usize) -> (f32, f32) {
    let b = Effectiveness::at(&cruise());
    let mut roles = nominal_roles();
    for input in failed {
        roles[*input] = InputRole::Fixed {
            command: 0.0,
            position: Some(0.0),
        };
    }
    let config = DistributionConfig {
        sample_time_s: 1.0,
        ..DistributionConfig::default_for(TS)
    };
    let mut noise = Noise(41);
    let mut met = [0_usize; 2];
    for _ in 0..demands {
        // A command inside every box (throttles at their demand), and the moments it makes.
        let mut u = trimmed_start();
        for input in Input::ALL {
            let spec = input.actuator();
            if matches!(roles[input], InputRole::Allocated { .. })
                && !matches!(input.kind(), InputKind::Throttle)
            {
                u[input] = spec.min + (spec.max - spec.min) * noise.unit();
            }
            if !matches!(roles[input], InputRole::Allocated { .. }) {
                u[input] = 0.0;
            }
        }
        let [cl, cm, cn, _] = b.apply(&u);
        let d = demand(&b, cl, cm, cn);
        for (k, allocator) in [Allocator::Redistributed, Allocator::Wls]
            .iter()
            .enumerate()
        {
            let Ok(dist) = ControlDistribution::new(config, &trimmed_start()) else {
                return (f32::NAN, f32::NAN);
            };
            let mut dist = dist.with_allocator(*allocator);
            let out = dist.allocate(&d, &b, &roles);
            let rows = b.to_rows([out.unmet.roll_nm, out.unmet.pitch_nm, out.unmet.yaw_nm, 0.0]);
            if out.solved && rows.iter().take(3).all(|r| r.abs() <= 1e-5) {
                met[k] += 1;
            }
        }
    }
    let share = |n: usize| n as f32 / demands as f32;
    (share(met[0]), share(met[1]))
}

/// With γ = 10⁸ WLS met only 64.5 % of these with the rudder failed: its yaw row's γ⁻¹W_v⁻²
/// was 1.4 % of what the spoilers and engines give (B W Bᵀ ≈ 8·10⁻⁶), and that share of the
/// demand went unmet. γ = 10¹⁰ makes it 10⁻⁴.
#[test]
fn both_allocators_meet_every_attainable_demand_nominal_and_with_a_surface_failed() {
    let cases: [(&str, &[Input]); 4] = [
        ("nominal", &[]),
        ("inner left aileron", &[Input::AileronInnerLeft]),
        ("rudder", &[Input::Rudder]),
        ("left elevator", &[Input::ElevatorLeft]),
    ];
    for (name, failed) in cases {
        let (pseudo, wls) = coverage(failed, 200);
        std::println!("attainable demands met, {name}: pseudo-inverse {pseudo:.3}, WLS {wls:.3}");
        assert!(wls >= 0.99 && pseudo >= 0.99, "{name}: {pseudo} {wls}");
    }
}
