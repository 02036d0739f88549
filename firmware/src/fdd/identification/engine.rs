//! The identification classes of an engine's throttle channel (issue 15 item 4, issue 16 item
//! 1): what an engine fault is, from the measured fan speed N1 against the engine model's N1
//! for the commanded lever (the channel's prediction ŷ, [`crate::fdd::residual`]).
//!
//! The channel measures N1 as a fraction n of its idle-to-maximum span (0 idle, 1 maximum), the
//! lever's units. Two classes, tested in this order on each full window:
//! 1. **stuck lever**: N1 holds (its standard deviation within the noise tolerance) while the
//!    command moves. Size: the N1 fraction it holds. A steady N1 *below* idle is no lever: the
//!    engine has run down to windmilling, an engine failure (2).
//! 2. **engine failure** (flame-out, rollback): N1 runs down below the model, smoothly, by more
//!    than 5 tolerances over the window. The run-down of a spool is first order,
//!    n(t) = n_∞ + A·e^(−t/τ), with neither n_∞ nor τ known, so a parabola
//!    c₀ + c₁t + c₂t² is fitted by least squares around the window's centre: there
//!    c₁ = −(n − n_∞)/τ and 2c₂ = (n − n_∞)/τ², so n − n_∞ = c₁²/(2c₂) without τ. Where the
//!    window shows no significant deceleration (c₂ < 3σ(c₂), from the fit's own residual)
//!    the engine is still falling freely and n_∞ is taken as the windmill N1. n_∞ is kept
//!    between windmill and the window's last fitted N1. Size: the remaining thrust fraction
//!    [`thrust_ratio`]`(n_∞, ŷ₀)`, against ŷ₀ the model's N1 at the window's start, before the
//!    exclusion moves the lever to idle.
//!
//! Thrust against N1 is the engine model's, which the plant's data file
//! (`host/data/b747.toml`, `[engines]`) states: at a given flight condition,
//! T ∝ ((N1 − N1_wm)/(N1_max − N1_wm))² with N1_wm = 8 %, idle 25 %, maximum 105 %. In the
//! channel's fraction that is T ∝ (n − n_wm)² with n_wm = [`N1_WINDMILL`] = −0.2125, so the
//! thrust fraction is not the N1 fraction: an engine at half its lever's N1 span keeps a
//! quarter of its thrust, not half. The fraction is in thrust. A loss of thrust with N1
//! intact (the plant's loss of efficiency on a throttle) is invisible here; that needs the
//! system-wide moment residuals of issue 15.

use super::mean_and_std;
use crate::health::FaultType;

/// N1 of a windmilling engine as a fraction of the idle-to-maximum span:
/// (8 % − 25 %) / (105 % − 25 %).
pub const N1_WINDMILL: f32 = -0.2125;

/// Two evaluations agree on an engine failure when their thrust fractions differ by no more
/// than this.
pub const FRACTION_AGREEMENT: f32 = 0.05;

/// The thrust at N1 fraction `n1` as a fraction of the thrust at `n1_reference`, by the engine
/// model's law T ∝ (n − n_wm)², within [0, 1]; `None` unless `n1_reference` is finite and
/// above windmill.
pub fn thrust_ratio(n1: f32, n1_reference: f32) -> Option<f32> {
    let span = n1_reference - N1_WINDMILL;
    if !(span.is_finite() && n1.is_finite() && span > 1e-3) {
        return None;
    }
    let ratio = ((n1 - N1_WINDMILL) / span).clamp(0.0, 1.0);
    Some(ratio * ratio)
}

/// A parabola fitted around the window's centre.
struct Parabola {
    c0: f32,
    c1: f32,
    c2: f32,
    /// Standard deviation of c₂ from the fit's residual.
    c2_sigma: f32,
    residual_std: f32,
    /// Half the window's span (s): the fit at +half is the window's end.
    half_s: f32,
}

impl Parabola {
    fn at(&self, t: f32) -> f32 {
        self.c0 + self.c1 * t + self.c2 * t * t
    }
}

/// Least squares of c₀ + c₁t + c₂t² with t measured from the window's centre, so that the odd
/// sums vanish and c₁ decouples from (c₀, c₂).
fn fit_parabola(values: impl Iterator<Item = f32> + Clone, ts_s: f32) -> Option<Parabola> {
    let n = values.clone().count() as f32;
    if n < 5.0 {
        return None;
    }
    let centre = 0.5 * (n - 1.0);
    let time = |k: usize| (k as f32 - centre) * ts_s;
    let (mut s2, mut s4, mut y0, mut y1, mut y2) = (0.0f32, 0.0f32, 0.0f32, 0.0f32, 0.0f32);
    for (k, v) in values.clone().enumerate() {
        let t = time(k);
        let tt = t * t;
        s2 += tt;
        s4 += tt * tt;
        y0 += v;
        y1 += t * v;
        y2 += tt * v;
    }
    let determinant = n * s4 - s2 * s2;
    if !(s2 > 0.0 && determinant > 0.0) {
        return None;
    }
    let c1 = y1 / s2;
    let c2 = (n * y2 - s2 * y0) / determinant;
    let c0 = (y0 - c2 * s2) / n;
    let mut squares = 0.0f32;
    for (k, v) in values.enumerate() {
        let t = time(k);
        let e = v - (c0 + c1 * t + c2 * t * t);
        squares += e * e;
    }
    let residual_std = libm::sqrtf(squares / n);
    Some(Parabola {
        c0,
        c1,
        c2,
        c2_sigma: residual_std * libm::sqrtf(n / determinant),
        residual_std,
        half_s: centre * ts_s,
    })
}

/// The engine class of a full window of (measured N1, model N1) samples at sample time `ts_s`,
/// noise tolerance `tol`, lever idle `idle`: the type and its size, or `None`.
pub(super) fn classify(
    samples: impl Iterator<Item = (f32, f32)> + Clone,
    ts_s: f32,
    tol: f32,
    idle: f32,
) -> Option<(FaultType, f32)> {
    let reference = samples.clone().next().map(|(_, predicted)| predicted)?;
    let measured = samples.clone().map(|(m, _)| m);
    let (mean, std) = mean_and_std(measured.clone());
    if std <= tol {
        if mean < idle - tol {
            // Steady below idle: wound down to windmill, no lever can hold it there.
            return thrust_ratio(mean, reference).map(|f| (FaultType::EngineFailure, f));
        }
        return Some((FaultType::Stuck, mean));
    }
    let fit = fit_parabola(measured, ts_s)?;
    let predicted_end = samples.last().map(|(_, predicted)| predicted)?;
    let end = fit.at(fit.half_s);
    let smooth = fit.residual_std <= 1.5 * tol;
    let falling = fit.c1 * 2.0 * fit.half_s <= -5.0 * tol;
    let below_model = end < predicted_end - 5.0 * tol;
    if !(smooth && falling && below_model) {
        return None;
    }
    let settling = if fit.c2 > 3.0 * fit.c2_sigma && fit.c2 > 0.0 {
        fit.c0 - fit.c1 * fit.c1 / (2.0 * fit.c2)
    } else {
        N1_WINDMILL
    };
    let settling = settling.clamp(N1_WINDMILL, end.max(N1_WINDMILL));
    thrust_ratio(settling, reference).map(|f| (FaultType::EngineFailure, f))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fdd::identification::{IdentifiedFault, Identifier};
    use crate::fdd::test_noise::Noise;
    use crate::time::Instant;

    const TS: f32 = 0.01;
    const SIGMA: f32 = 0.002;

    /// Feeds (measured, predicted) at 100 Hz with N1 sensor noise until a confident result.
    fn identify(mut signal: impl FnMut(f32) -> (f32, f32)) -> Option<IdentifiedFault> {
        let mut id = Identifier::engine(100, TS, SIGMA);
        let mut noise = Noise(0x2545_f491_4f6c_dd1d);
        let mut result = None;
        for k in 0..400u64 {
            let (measured, predicted) = signal(k as f32 * TS);
            let now = Instant::of_step(k, 10_000);
            if let Some(r) = id.push(now, measured + noise.next(SIGMA), predicted) {
                result = Some(r);
                if r.confident {
                    break;
                }
            }
        }
        result
    }

    #[test]
    fn thrust_goes_with_the_square_of_n1_above_windmill() {
        // Lever at 0.7875: n − n_wm = 1.0. Half of that span above windmill: n = 0.2875,
        // a quarter of the thrust.
        assert!((thrust_ratio(0.2875, 0.7875).unwrap() - 0.25).abs() < 1e-6);
        // Idle against full power: (0.2125 / 1.2125)² = 0.030716.
        assert!((thrust_ratio(0.0, 1.0).unwrap() - 0.030716).abs() < 1e-5);
        assert_eq!(thrust_ratio(N1_WINDMILL, 0.8), Some(0.0));
        assert_eq!(thrust_ratio(0.9, 0.8), Some(1.0));
        assert_eq!(thrust_ratio(0.5, N1_WINDMILL), None);
        assert_eq!(thrust_ratio(f32::NAN, 0.5), None);
    }

    #[test]
    fn parabola_through_a_known_exponential_gives_its_asymptote() {
        // n(t) = −0.2125 + 0.98·e^(−(t + 0.35)/3) over 1 s: c₁²/(2c₂) is n − n_∞ at the centre
        // to within the cubic term, 0.98·e^(−0.85/3)·(0.5/3)²/6 ≈ 3.5e-3 of N1.
        let values = (0..100).map(|k| {
            let t = k as f32 * TS;
            N1_WINDMILL + 0.98 * libm::expf(-(t + 0.35) / 3.0)
        });
        let fit = fit_parabola(values, TS).unwrap();
        let settling = fit.c0 - fit.c1 * fit.c1 / (2.0 * fit.c2);
        assert!((settling - N1_WINDMILL).abs() < 0.01, "{settling}");
        assert!(fit.residual_std < 1e-4);
    }

    #[test]
    fn flame_out_is_an_engine_failure_with_no_thrust_left() {
        // The plant's flame-out at cruise: N1 0.77 runs down to windmill with τ 3 s, detected
        // 0.35 s in; the model holds the lever's 0.77. Windmill keeps (0/0.98)² = 0 thrust.
        let r = identify(|t| {
            let n1 = N1_WINDMILL + (0.77 - N1_WINDMILL) * libm::expf(-(t + 0.35) / 3.0);
            (n1, 0.77)
        })
        .unwrap();
        assert_eq!(r.fault_type, FaultType::EngineFailure);
        assert!(r.confident);
        assert!(r.value < 0.02, "{}", r.value);
        // First result at the full window, confirmed 8 samples later.
        assert_eq!(r.at, Instant::of_step(99 + 8, 10_000));
    }

    #[test]
    fn rollback_to_idle_keeps_idle_thrust() {
        // N1 0.6 rolls back to idle (τ 1 s) with the lever at 0.6: it keeps
        // ((0 + 0.2125)/(0.6 + 0.2125))² = 0.0684 of the lever's thrust.
        let r = identify(|t| (0.6 * libm::expf(-(t + 0.2)), 0.6)).unwrap();
        assert_eq!(r.fault_type, FaultType::EngineFailure);
        assert!((r.value - 0.0684).abs() < 0.03, "{}", r.value);
    }

    #[test]
    fn an_engine_already_windmilling_is_a_failure_not_a_stuck_lever() {
        let r = identify(|_| (N1_WINDMILL, 0.0)).unwrap();
        assert_eq!(r.fault_type, FaultType::EngineFailure);
        assert!(r.value < 1e-3, "{}", r.value);
    }

    #[test]
    fn a_lever_that_holds_while_the_command_moves_is_stuck_at_its_n1() {
        // Stuck at 0.65 while the autothrottle's model goes to 0.8: stuck at the N1 fraction.
        let r = identify(|t| (0.65, (0.65 + 0.1 * t).min(0.8))).unwrap();
        assert_eq!(r.fault_type, FaultType::Stuck);
        assert!((r.value - 0.65).abs() < 0.003, "{}", r.value);
    }

    #[test]
    fn an_engine_is_never_a_runaway_and_a_healthy_one_is_nothing() {
        // N1 rising away from the model at a constant rate: not a class of an engine.
        assert_eq!(identify(|t| (0.3 + 0.1 * t, 0.3)), None);
        // N1 following the model through a lever step, up to noise.
        assert_eq!(
            identify(|t| {
                let n1 = 0.8 - 0.3 * libm::expf(-t / 1.5);
                (n1, n1)
            }),
            None
        );
    }
}
