//! Component-level residual generation for one actuator (eq. 7–9).
//!
//! The actuator of eq. (7), ẋ = τ⁻¹(−x + ũ), is discretised at the FCC sample time Ts by a
//! zero-order hold on ũ: ŷ_{k+1} = a·ŷ_k + (1 − a)·ũ_k with a = exp(−Ts/τ). This is exact for an
//! input held over each sample, which is what the FCC's commands are. The input ũ is the
//! commanded u after the position and rate limits of eq. (8), so a healthy actuator driven into
//! saturation or rate limit still gives a zero residual. The residual of eq. (9) is
//! r_k = u_ac,k − ŷ_k: the measured position minus the model's prediction for the same instant.
//!
//! # The residual the model's uncertainty makes
//!
//! The real actuator's time constant is τ' = τ(1 + ε), known only to within |ε| ≤ ε_max
//! (temperature, hydraulic pressure, load). Then the error e = y − ŷ of a healthy actuator
//! obeys τ'·ė = −e − ε·τ·dŷ/dt: e = −ε·L_τ'[τ·dŷ/dt], the model's own rate through the
//! actuator's lag L_τ' = 1/(τ's + 1), times a constant ε. Its bound r̄ is ε_max·|L[τ·dŷ/dt]|
//! through the fastest and through the slowest lag of the range, the larger of the two (the
//! fast one bounds the error's peak, the slow one its tail). The rate is filtered with its
//! sign, as the error is: a command that jitters about a slow motion widens the band by its
//! net motion only, not by every cycle's jitter. [`ResidualGenerator::observe`] returns r̄ beside r; the channel
//! evaluates only the part of r beyond it (a dead zone, [`beyond`]), so a healthy actuator that
//! is faster or slower than its model raises no alarm however hard it is driven, and a fault
//! is seen as soon as its residual leaves the band the uncertainty explains.

use crate::inputs::ActuatorSpec;

/// The input nonlinearity F of eq. (8): position limits, then rate limit, at sample time Ts.
///
/// ũ_k = clamp(clamp(u_k, u_min, u_max), ũ_{k−1} − u̇_max·Ts, ũ_{k−1} + u̇_max·Ts), and
/// ũ_0 = clamp(u_0, u_min, u_max).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InputNonlinearity {
    min: f32,
    max: f32,
    step_max: f32,
    previous: Option<f32>,
}

impl InputNonlinearity {
    /// The nonlinearity of an actuator with `spec`'s limits, sampled every `ts_s` seconds.
    pub fn new(spec: &ActuatorSpec, ts_s: f32) -> Self {
        Self {
            min: spec.min,
            max: spec.max,
            step_max: spec.rate_max * ts_s,
            previous: None,
        }
    }

    /// ũ_k for the command `u`. A command that is not a number holds the previous ũ (or the
    /// middle of the range on the first sample), so a corrupt command cannot poison the model.
    pub fn apply(&mut self, u: f32) -> f32 {
        let limited = if u.is_nan() {
            self.previous.unwrap_or(0.5 * (self.min + self.max))
        } else {
            u.clamp(self.min, self.max)
        };
        let applied = match self.previous {
            None => limited,
            Some(previous) => limited.clamp(previous - self.step_max, previous + self.step_max),
        };
        self.previous = Some(applied);
        applied
    }

    /// The last ũ, if any sample has been applied.
    pub fn last(&self) -> Option<f32> {
        self.previous
    }
}

/// The first-order actuator model of eq. (7) discretised by zero-order hold.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ActuatorModel {
    pole: f32,
    state: Option<f32>,
}

impl ActuatorModel {
    /// The model of an actuator with time constant `tau_s`, sampled every `ts_s` seconds.
    pub fn new(tau_s: f32, ts_s: f32) -> Self {
        Self {
            pole: libm::expf(-ts_s / tau_s),
            state: None,
        }
    }

    /// The discrete pole a = exp(−Ts/τ).
    pub fn pole(&self) -> f32 {
        self.pole
    }

    /// The prediction ŷ_k for the current sample. On the first sample the model starts at the
    /// measured position (ŷ_0 = u_ac,0), so an actuator that starts away from zero is no fault.
    pub fn predict(&mut self, measured: f32) -> f32 {
        *self.state.get_or_insert(measured)
    }

    /// Advances the model by one sample with the applied input ũ_k: ŷ_{k+1} = a·ŷ_k + (1 − a)·ũ_k.
    pub fn advance(&mut self, applied: f32) {
        if let Some(state) = self.state.as_mut() {
            *state = self.pole * *state + (1.0 - self.pole) * applied;
        }
    }
}

/// One sample of a residual generator: what went in and what came out.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ResidualSample {
    /// The applied input ũ_k.
    pub applied: f32,
    /// The model's prediction ŷ_k.
    pub predicted: f32,
    /// The residual r_k = u_ac,k − ŷ_k.
    pub residual: f32,
}

/// The part of residual `r` beyond the band ±`bound` the model's uncertainty explains:
/// sign(r)·max(|r| − bound, 0); a residual that is not a number stays so.
pub fn beyond(r: f32, bound: f32) -> f32 {
    if r.is_nan() {
        return r;
    }
    let excess = (r.abs() - bound).max(0.0);
    if r < 0.0 {
        -excess
    } else {
        excess
    }
}

/// The bound r̄ of a healthy actuator's residual under its time constant's uncertainty (the
/// module doc): ε_max·|L[τ·dŷ/dt]| through the fastest and the slowest lag, discretised like
/// the model, the larger of the two.
#[derive(Clone, Copy, Debug, PartialEq)]
struct UncertaintyBound {
    /// ε_max·τ/Ts: the gain from the model's step to the bound's input.
    gain: f32,
    /// exp(−Ts/(τ(1 − ε_max))) and exp(−Ts/(τ(1 + ε_max))).
    poles: [f32; 2],
    lags: [f32; 2],
}

impl UncertaintyBound {
    fn new(tau_s: f32, uncertainty: f32, ts_s: f32) -> Self {
        // The fastest lag at least one sample: a model τ uncertain by 100 % is held there.
        let fastest = (tau_s * (1.0 - uncertainty)).max(ts_s);
        Self {
            gain: uncertainty * tau_s / ts_s,
            poles: [
                libm::expf(-ts_s / fastest),
                libm::expf(-ts_s / (tau_s * (1.0 + uncertainty))),
            ],
            lags: [0.0; 2],
        }
    }

    /// Advances with the model's step ŷ_{k+1} − ŷ_k.
    fn advance(&mut self, model_step: f32) {
        let input = self.gain * model_step;
        if input.is_finite() {
            for (lag, pole) in self.lags.iter_mut().zip(self.poles) {
                *lag = pole * *lag + (1.0 - pole) * input;
            }
        }
    }

    fn value(&self) -> f32 {
        let [fast, slow] = self.lags;
        fast.abs().max(slow.abs())
    }
}

/// The residual generator of eq. (9) for one actuator.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ResidualGenerator {
    nonlinearity: InputNonlinearity,
    model: ActuatorModel,
    bound: UncertaintyBound,
}

impl ResidualGenerator {
    /// The generator of an actuator with `spec`, whose time constant is known to within the
    /// relative `tau_uncertainty`, sampled every `ts_s` seconds.
    pub fn new(spec: &ActuatorSpec, tau_uncertainty: f32, ts_s: f32) -> Self {
        Self {
            nonlinearity: InputNonlinearity::new(spec, ts_s),
            model: ActuatorModel::new(spec.tau_s, ts_s),
            bound: UncertaintyBound::new(spec.tau_s, tau_uncertainty, ts_s),
        }
    }

    /// Phase 1 of a sample: the residual of the position `measured` read at step k against the
    /// model's prediction ŷ_k, which depends only on commands up to step k − 1, and the bound
    /// r̄_k of a healthy actuator's residual (the module doc): (ŷ_k, r_k, r̄_k).
    ///
    /// A measured position that is not a number gives a residual that is not a number; the
    /// evaluators treat it as a sample that carries no information (see [`crate::fdd::system`]).
    pub fn observe(&mut self, measured: f32) -> (f32, f32, f32) {
        let predicted = if measured.is_nan() {
            self.model.state.unwrap_or(f32::NAN)
        } else {
            self.model.predict(measured)
        };
        (predicted, measured - predicted, self.bound.value())
    }

    /// Phase 2 of a sample: the command `u` sent at step k, applied through eq. (8); advances
    /// the model to ŷ_{k+1} and returns ũ_k.
    pub fn commit(&mut self, u: f32) -> f32 {
        let applied = self.nonlinearity.apply(u);
        let before = self.model.state;
        self.model.advance(applied);
        if let (Some(before), Some(after)) = (before, self.model.state) {
            self.bound.advance(after - before);
        }
        applied
    }

    /// Both phases of one sample: the command `u` sent at step k and the position `measured`
    /// read at it.
    pub fn step(&mut self, u: f32, measured: f32) -> ResidualSample {
        let (predicted, residual, _) = self.observe(measured);
        let applied = self.commit(u);
        ResidualSample {
            applied,
            predicted,
            residual,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TS: f32 = 0.01;
    const SPEC: ActuatorSpec = ActuatorSpec {
        min: -0.3,
        max: 0.3,
        rate_max: 1.0,
        tau_s: 0.05,
    };

    /// The plant a healthy actuator is: the same ZOH recursion in f64, fed the same ũ.
    fn healthy_actuator(applied: &[f32], start: f64) -> std::vec::Vec<f64> {
        let a = (-(TS as f64) / SPEC.tau_s as f64).exp();
        let mut x = start;
        let mut out = std::vec::Vec::new();
        for &u in applied {
            out.push(x);
            x = a * x + (1.0 - a) * u as f64;
        }
        out
    }

    extern crate std;

    #[test]
    fn nonlinearity_clamps_then_rate_limits_by_hand() {
        let mut f = InputNonlinearity::new(&SPEC, TS);
        // ũ_0 = clamp(0.5) = 0.3, then each step moves at most 1.0 * 0.01 = 0.01.
        assert_eq!(f.apply(0.5), 0.3);
        assert!((f.apply(-1.0) - 0.29).abs() < 1e-7);
        assert!((f.apply(-1.0) - 0.28).abs() < 1e-7);
        assert!((f.apply(0.285) - 0.285).abs() < 1e-7);
        // NaN holds the last applied value.
        assert!((f.apply(f32::NAN) - 0.285).abs() < 1e-7);
    }

    #[test]
    fn pole_is_exp_of_minus_ts_over_tau() {
        let model = ActuatorModel::new(0.05, 0.01);
        // exp(-0.2) = 0.818730753...
        assert!((model.pole() - 0.818_730_8).abs() < 1e-6);
    }

    #[test]
    fn healthy_actuator_gives_zero_residual_also_in_saturation_and_rate_limit() {
        let mut generator = ResidualGenerator::new(&SPEC, 0.0, TS);
        let mut nonlinearity = InputNonlinearity::new(&SPEC, TS);
        // A square wave of ±1 rad: beyond the position limits and far beyond the rate limit.
        let commands: std::vec::Vec<f32> = (0..400)
            .map(|k| if (k / 50) % 2 == 0 { 1.0 } else { -1.0 })
            .collect();
        let applied: std::vec::Vec<f32> = commands.iter().map(|&u| nonlinearity.apply(u)).collect();
        let truth = healthy_actuator(&applied, 0.1);
        let mut worst = 0.0f32;
        for (&u, &y) in commands.iter().zip(&truth) {
            let sample = generator.step(u, y as f32);
            worst = worst.max(sample.residual.abs());
        }
        // Only f32 rounding of the model against the f64 truth remains.
        assert!(worst < 1e-6, "largest residual {worst}");
    }

    #[test]
    fn stuck_actuator_residual_follows_the_closed_form() {
        // The actuator sticks at 0.1 rad while the command steps to 0.2 (inside the rate limit
        // after the first samples would not matter: choose a step the rate limit lets through).
        let spec = ActuatorSpec {
            rate_max: 100.0,
            ..SPEC
        };
        let mut generator = ResidualGenerator::new(&spec, 0.0, TS);
        let stuck = 0.1f32;
        let command = 0.2f32;
        // ŷ_0 = 0.1, then ŷ_k = 0.2 − 0.1·a^k, so r_k = 0.1 − ŷ_k = −0.1·(1 − a^k).
        let a = (-(TS as f64) / spec.tau_s as f64).exp();
        for k in 0..200 {
            let sample = generator.step(command, stuck);
            let expected = -0.1 * (1.0 - a.powi(k));
            assert!(
                (sample.residual as f64 - expected).abs() < 1e-6,
                "k={k}: {} vs {expected}",
                sample.residual
            );
        }
    }
}

#[cfg(test)]
mod uncertainty_tests {
    use super::*;

    extern crate std;
    use std::vec::Vec;

    const TS: f32 = 0.01;
    const SPEC: ActuatorSpec = ActuatorSpec {
        min: -0.3,
        max: 0.3,
        rate_max: 1.0,
        tau_s: 0.05,
    };

    /// A healthy actuator whose time constant is `scale` times the model's, exact for inputs
    /// held over each sample: its positions at each sample for the applied inputs.
    fn actuator(applied: &[f32], scale: f64) -> Vec<f64> {
        let a = (-(TS as f64) / (SPEC.tau_s as f64 * scale)).exp();
        let mut x = 0.0;
        applied
            .iter()
            .map(|&u| {
                let out = x;
                x = a * x + (1.0 - a) * f64::from(u);
                out
            })
            .collect()
    }

    /// Steps, a rate-limited square wave and a chirp from 0.2 to 5 Hz: everything a surface is
    /// asked to do, in 8 s.
    fn commands() -> Vec<f32> {
        (0..800)
            .map(|k| {
                let t = k as f32 * TS;
                match k {
                    0..=199 => 0.1 * ((k / 40) % 2) as f32,
                    200..=399 => {
                        if (k / 25) % 2 == 0 {
                            0.3
                        } else {
                            -0.3
                        }
                    }
                    _ => {
                        let f = 0.2 + 4.8 * (t - 4.0) / 4.0;
                        0.2 * libm::sinf(2.0 * core::f32::consts::PI * f * (t - 4.0))
                    }
                }
            })
            .collect()
    }

    #[test]
    fn a_healthy_actuator_off_its_time_constant_stays_inside_the_bound() {
        for scale in [0.75, 0.9, 1.1, 1.25] {
            let mut generator = ResidualGenerator::new(&SPEC, 0.25, TS);
            let mut nonlinearity = InputNonlinearity::new(&SPEC, TS);
            let commands = commands();
            let applied: Vec<f32> = commands.iter().map(|&u| nonlinearity.apply(u)).collect();
            let truth = actuator(&applied, scale);
            let (mut worst_raw, mut worst_beyond) = (0.0_f32, 0.0_f32);
            for (&u, &y) in commands.iter().zip(&truth) {
                let (_, residual, bound) = generator.observe(y as f32);
                generator.commit(u);
                worst_raw = worst_raw.max(residual.abs());
                worst_beyond = worst_beyond.max(beyond(residual, bound).abs());
            }
            // The raw residual is large (the square wave runs at the rate limit) ...
            assert!(worst_raw > 2e-3, "{scale}: {worst_raw}");
            // ... and within the bound to the rounding of f32 and the bound's first-order
            // approximation in ε (the residual at ε = 0.25 is 25 % of τ·ẏ to first order).
            assert!(
                worst_beyond < 0.05 * worst_raw,
                "{scale}: {worst_beyond} of {worst_raw}"
            );
        }
    }

    #[test]
    fn a_stuck_actuator_leaves_the_bound_at_once() {
        let mut generator = ResidualGenerator::new(&SPEC, 0.25, TS);
        let mut nonlinearity = InputNonlinearity::new(&SPEC, TS);
        let commands = commands();
        let applied: Vec<f32> = commands.iter().map(|&u| nonlinearity.apply(u)).collect();
        let truth = actuator(&applied, 1.0);
        let mut beyond_sum = 0.0_f32;
        for (k, (&u, &y)) in commands.iter().zip(&truth).enumerate() {
            // Stuck at 0.05 from 2.5 s on, while the square wave drives it to ±0.3.
            let measured = if k >= 250 { 0.05 } else { y as f32 };
            let (_, residual, bound) = generator.observe(measured);
            generator.commit(u);
            if (250..300).contains(&k) {
                beyond_sum += beyond(residual, bound).abs();
            }
        }
        // Half a second stuck at 0.05 while the model swings between about ±0.12 rad: the
        // residual beyond the band averages over 0.03 rad, ten times the RMS residual at
        // which the standard channel detects.
        assert!(beyond_sum / 50.0 > 0.03, "{beyond_sum}");
    }

    #[test]
    fn beyond_is_a_dead_zone() {
        assert_eq!(beyond(0.3, 0.1), 0.3 - 0.1);
        assert_eq!(beyond(-0.3, 0.1), -(0.3 - 0.1));
        assert_eq!(beyond(0.05, 0.1), 0.0);
        assert_eq!(beyond(-0.05, 0.1), 0.0);
        assert!(beyond(f32::NAN, 0.1).is_nan());
    }
}
