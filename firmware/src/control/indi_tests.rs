//! INDI against the rigid body it inverts: the filter's closed forms, and the rate loop on a
//! plant whose airframe moment the controller does not know and whose surfaces give less
//! moment than its B says.

extern crate std;
use super::*;
use crate::control::effectiveness::INERTIA_747;
use std::vec::Vec;

const TS: f32 = 0.01;

#[test]
fn the_low_pass_passes_a_constant_and_differentiates_a_ramp() {
    let config = IndiConfig::default();
    let mut f = LowPass::default();
    for _ in 0..500 {
        f.step(3.0, config.filter_rad_s, config.filter_damping, TS);
    }
    assert_eq!((f.value, f.derivative), (3.0, 0.0));
    // A ramp of slope s = 2: the derivative state settles at s, the value behind it by
    // (2ζ/ω_n − T_s)·s (the continuous filter's lag, less the step semi-implicit Euler reads
    // the input ahead: from x2 += T_s(ω_n²(u_k − x1_(k−1)) − 2ζω_n x2) at rest).
    let mut g = LowPass::default();
    for k in 0..1000 {
        g.step(
            2.0 * k as f32 * TS,
            config.filter_rad_s,
            config.filter_damping,
            TS,
        );
    }
    let lag = (2.0 * config.filter_damping / config.filter_rad_s - TS) * 2.0;
    assert!((g.derivative - 2.0).abs() < 1e-3, "{}", g.derivative);
    let expected = 2.0 * 999.0 * TS - lag;
    assert!(
        (g.value - expected).abs() < 1e-3,
        "{} vs {expected}",
        g.value
    );
    g.step(f32::NAN, 20.0, 0.7, TS);
    assert!(g.value.is_finite());
}

/// The rotational dynamics under INDI, 10 ms cycles, 1 ms Euler steps: the commanded moment
/// reaches the surfaces through a first-order lag of 60 ms; they give `efficiency` times the
/// moment the controller's B counts; the airframe adds `airframe_nm`, unknown to it.
fn fly(command: [f32; 3], airframe_nm: [f32; 3], efficiency: f32, seconds: f32) -> Vec<[f32; 3]> {
    let Ok(mut indi) = IncrementalController::new(IndiConfig::default(), TS) else {
        panic!("refused");
    };
    let inertia = INERTIA_747;
    let (mut w, mut surfaces) = ([0.0_f32; 3], [0.0_f32; 3]);
    // Trimmed at the start: the surfaces hold the airframe's moment.
    for (s, m) in surfaces.iter_mut().zip(airframe_nm) {
        *s = -m / efficiency;
    }
    let mut trace = Vec::new();
    for _ in 0..(seconds / TS) as usize {
        let demand = indi.moments(w, command, surfaces);
        for _ in 0..10 {
            for (s, d) in surfaces.iter_mut().zip(demand) {
                *s += (d - *s) * 0.001 / 0.06;
            }
            let mut m = [0.0_f32; 3];
            for ((m, s), a) in m.iter_mut().zip(surfaces).zip(airframe_nm) {
                *m = efficiency * s + a;
            }
            let w_dot = inertia.acceleration(w, m);
            for (w, a) in w.iter_mut().zip(w_dot) {
                *w += a * 0.001;
            }
        }
        trace.push(w);
    }
    trace
}

#[test]
fn the_rates_follow_their_command_with_no_standing_error_whatever_the_model_misses() {
    let command = [0.05, 0.02, 0.01];
    // 2·10⁶ N·m of pitching moment NDI's model does not have, and surfaces at 70 %.
    let trace = fly(command, [3e5, 2e6, -4e5], 0.7, 12.0);
    let last = trace[trace.len() - 1];
    for (got, want) in last.iter().zip(command) {
        assert!((got - want).abs() < 1e-4, "{last:?}");
    }
    // Close to the first-order design K = (2, 2, 1.2) rad/s: past 80 % of the command at
    // 1.5/K (the filter and the actuator lag add ≈ 0.1 s), never above 115 %.
    let at = |t: f32| trace[(t / TS) as usize - 1];
    assert!(
        at(0.8)[0] > 0.8 * command[0] && at(0.8)[1] > 0.8 * command[1],
        "{:?}",
        at(0.8)
    );
    assert!(at(1.4)[2] > 0.8 * command[2], "{:?}", at(1.4));
    for w in &trace {
        for (got, want) in w.iter().zip(command) {
            assert!(*got <= 1.15 * want, "{w:?}");
        }
    }
}

#[test]
fn a_bad_design_is_refused() {
    let c = IndiConfig {
        filter_rad_s: 80.0, // ω_n·T_s = 0.8
        ..IndiConfig::default()
    };
    assert_eq!(
        IncrementalController::new(c, TS).map(|_| ()),
        Err(IndiConfigError::BadFilter)
    );
    let c = IndiConfig {
        filter_damping: 0.0,
        ..IndiConfig::default()
    };
    assert_eq!(
        IncrementalController::new(c, TS).map(|_| ()),
        Err(IndiConfigError::BadFilter)
    );
    let mut c = IndiConfig::default();
    c.rate_loop.bandwidth_rad_s[1] = f32::NAN;
    assert_eq!(
        IncrementalController::new(c, TS).map(|_| ()),
        Err(IndiConfigError::BadBandwidth)
    );
    let mut c = IndiConfig::default();
    c.rate_loop.inertia.ixx = -1.0;
    assert_eq!(
        IncrementalController::new(c, TS).map(|_| ()),
        Err(IndiConfigError::BadInertia)
    );
}
