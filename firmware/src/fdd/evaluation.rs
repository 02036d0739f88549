//! Residual evaluation: the evaluation signal θ, an approximation of the residual's 2-norm
//! (source document section 2.2), in the discrete forms of both of its evaluators.
//!
//! - [`SlidingWindowEvaluator`], eq. (1–2): θ_k = α·r_k² + β·Ts·Σ_{j=k−N+1..k} r_j², with
//!   N = round(T/Ts). The window lives in a fixed-capacity ring buffer and the sum is updated
//!   in O(1) per sample. A running sum updated by adding the new sample and subtracting the
//!   oldest accumulates rounding error without bound over hours of flight; here a second sum
//!   is built from scratch (additions only) alongside it and replaces it every N samples, so
//!   the running sum is never more than 2N roundings away from the exact window sum.
//! - [`NarendraEvaluator`], eq. (3–4): ρ_k = λ·ρ_{k−1} + β·Ts·r_k² with λ = exp(−γ·Ts), and
//!   θ_k = ρ_k + α·r_k². This is the exact discretisation of eq. (4) for r² held over a sample.
//!
//! A residual that is not a number (a missing position measurement) carries no information:
//! both evaluators then hold their state and return the last θ.

/// Largest sliding window, in samples: 4 s at 100 Hz, 1 s at 400 Hz.
pub const WINDOW_CAPACITY: usize = 400;

/// Why an evaluator cannot be built from its parameters.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EvaluatorError {
    /// α or β is negative or not finite (eq. 1 and 3 require α ≥ 0, β ≥ 0).
    NegativeWeight,
    /// The window T is shorter than one sample, or the forgetting factor γ is negative.
    WindowTooShort,
    /// round(T/Ts) exceeds [`WINDOW_CAPACITY`].
    WindowTooLong,
    /// The sample time is not a positive finite number.
    BadSampleTime,
}

impl core::fmt::Display for EvaluatorError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(match self {
            EvaluatorError::NegativeWeight => "alpha and beta must be finite and non-negative",
            EvaluatorError::WindowTooShort => {
                "the window must span at least one sample (T >= Ts, gamma >= 0)"
            }
            EvaluatorError::WindowTooLong => "the sliding window exceeds the 400-sample capacity",
            EvaluatorError::BadSampleTime => "the sample time must be positive and finite",
        })
    }
}

fn check_weights(alpha: f32, beta: f32, ts_s: f32) -> Result<(), EvaluatorError> {
    if !(ts_s.is_finite() && ts_s > 0.0) {
        return Err(EvaluatorError::BadSampleTime);
    }
    if !(alpha.is_finite() && beta.is_finite() && alpha >= 0.0 && beta >= 0.0) {
        return Err(EvaluatorError::NegativeWeight);
    }
    Ok(())
}

/// The sliding-window evaluation signal of eq. (1–2).
#[derive(Clone, Debug)]
pub struct SlidingWindowEvaluator {
    alpha: f64,
    beta_ts: f64,
    residuals: heapless::Deque<f32, WINDOW_CAPACITY>,
    length: usize,
    sum: f64,
    fresh_sum: f64,
    fresh_count: usize,
    theta: f32,
}

impl SlidingWindowEvaluator {
    /// The evaluator with weights `alpha`, `beta` and window `window_s` at sample time `ts_s`.
    pub fn new(alpha: f32, beta: f32, window_s: f32, ts_s: f32) -> Result<Self, EvaluatorError> {
        check_weights(alpha, beta, ts_s)?;
        let samples = libm::roundf(window_s / ts_s);
        if samples.is_nan() || samples < 1.0 {
            return Err(EvaluatorError::WindowTooShort);
        }
        if samples > WINDOW_CAPACITY as f32 {
            return Err(EvaluatorError::WindowTooLong);
        }
        Ok(Self {
            alpha: f64::from(alpha),
            beta_ts: f64::from(beta) * f64::from(ts_s),
            residuals: heapless::Deque::new(),
            // In range by the checks above: 1 <= samples <= WINDOW_CAPACITY.
            length: samples as usize,
            sum: 0.0,
            fresh_sum: 0.0,
            fresh_count: 0,
            theta: 0.0,
        })
    }

    /// The window length N in samples.
    pub fn window_samples(&self) -> usize {
        self.length
    }

    /// The window sum Σ r_j² over the last N samples (fewer before the window has filled).
    pub fn window_sum(&self) -> f64 {
        self.sum
    }

    /// θ_k for the residual r_k.
    pub fn update(&mut self, residual: f32) -> f32 {
        if residual.is_nan() {
            return self.theta;
        }
        let square = f64::from(residual) * f64::from(residual);
        if self.residuals.len() >= self.length {
            if let Some(oldest) = self.residuals.pop_front() {
                self.sum -= f64::from(oldest) * f64::from(oldest);
            }
        }
        // Cannot fail: after the pop above the deque holds fewer than `length` <= capacity.
        let _ = self.residuals.push_back(residual);
        self.sum += square;
        self.fresh_sum += square;
        self.fresh_count = self.fresh_count.saturating_add(1);
        if self.fresh_count >= self.length {
            // The fresh sum now covers exactly the window, built by additions alone.
            self.sum = self.fresh_sum;
            self.fresh_sum = 0.0;
            self.fresh_count = 0;
        }
        self.theta = (self.alpha * square + self.beta_ts * self.sum) as f32;
        self.theta
    }

    /// The last θ.
    pub fn theta(&self) -> f32 {
        self.theta
    }
}

/// The Narendra evaluation signal of eq. (3–4).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NarendraEvaluator {
    alpha: f32,
    beta_ts: f32,
    lambda: f32,
    rho: f32,
    theta: f32,
}

impl NarendraEvaluator {
    /// The evaluator with weights `alpha`, `beta` and forgetting factor `gamma` (1/s) at sample
    /// time `ts_s`.
    pub fn new(alpha: f32, beta: f32, gamma: f32, ts_s: f32) -> Result<Self, EvaluatorError> {
        check_weights(alpha, beta, ts_s)?;
        if !(gamma.is_finite() && gamma >= 0.0) {
            return Err(EvaluatorError::WindowTooShort);
        }
        Ok(Self {
            alpha,
            beta_ts: beta * ts_s,
            lambda: libm::expf(-gamma * ts_s),
            rho: 0.0,
            theta: 0.0,
        })
    }

    /// The discrete forgetting factor λ = exp(−γ·Ts).
    pub fn lambda(&self) -> f32 {
        self.lambda
    }

    /// θ_k for the residual r_k.
    pub fn update(&mut self, residual: f32) -> f32 {
        if residual.is_nan() {
            return self.theta;
        }
        let square = residual * residual;
        self.rho = self.lambda * self.rho + self.beta_ts * square;
        self.theta = self.rho + self.alpha * square;
        self.theta
    }

    /// The last θ.
    pub fn theta(&self) -> f32 {
        self.theta
    }
}

/// Either evaluator, as a channel's configuration chooses.
// The sliding window holds its ring buffer inline: there is no heap to box it.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug)]
pub enum Evaluator {
    /// Eq. (1–2).
    SlidingWindow(SlidingWindowEvaluator),
    /// Eq. (3–4).
    Narendra(NarendraEvaluator),
}

impl Evaluator {
    /// θ_k for the residual r_k.
    pub fn update(&mut self, residual: f32) -> f32 {
        match self {
            Evaluator::SlidingWindow(evaluator) => evaluator.update(residual),
            Evaluator::Narendra(evaluator) => evaluator.update(residual),
        }
    }

    /// The last θ.
    pub fn theta(&self) -> f32 {
        match self {
            Evaluator::SlidingWindow(evaluator) => evaluator.theta(),
            Evaluator::Narendra(evaluator) => evaluator.theta(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sliding_window_by_hand() {
        // Ts = 0.1, T = 0.3 -> N = 3; alpha = 2, beta = 10 -> beta*Ts = 1.
        let mut evaluator = SlidingWindowEvaluator::new(2.0, 10.0, 0.3, 0.1).unwrap();
        assert_eq!(evaluator.window_samples(), 3);
        // r = 1: theta = 2*1 + 1*(1) = 3
        assert!((evaluator.update(1.0) - 3.0).abs() < 1e-6);
        // r = 2: theta = 2*4 + (1 + 4) = 13
        assert!((evaluator.update(2.0) - 13.0).abs() < 1e-6);
        // r = 3: theta = 2*9 + (1 + 4 + 9) = 32
        assert!((evaluator.update(3.0) - 32.0).abs() < 1e-6);
        // r = 0: the 1 leaves the window: theta = 0 + (4 + 9 + 0) = 13
        assert!((evaluator.update(0.0) - 13.0).abs() < 1e-6);
        // NaN holds.
        assert!((evaluator.update(f32::NAN) - 13.0).abs() < 1e-6);
        // r = 0 twice: only the 3 is left, then nothing.
        assert!((evaluator.update(0.0) - 9.0).abs() < 1e-6);
        assert!(evaluator.update(0.0).abs() < 1e-6);
    }

    #[test]
    fn constant_residual_approaches_the_integral_of_eq_1() {
        // For r = c: theta = alpha c^2 + beta * T * c^2 once the window is full.
        let (alpha, beta, window, ts, c) = (0.5f32, 4.0f32, 0.5f32, 0.01f32, 0.02f32);
        let mut evaluator = SlidingWindowEvaluator::new(alpha, beta, window, ts).unwrap();
        let mut theta = 0.0;
        for _ in 0..100 {
            theta = evaluator.update(c);
        }
        let expected = alpha * c * c + beta * window * c * c;
        assert!(
            (theta - expected).abs() < 1e-6 * expected.max(1e-3),
            "{theta} vs {expected}"
        );
    }

    #[test]
    fn window_sum_does_not_drift_over_ten_million_samples() {
        // A residual that is large for a long stretch, then small: the running sum's error from
        // the large values would dominate the small window sum if it could accumulate.
        const N: usize = 97;
        let mut evaluator = SlidingWindowEvaluator::new(0.0, 1.0, 0.97, 0.01).unwrap();
        assert_eq!(evaluator.window_samples(), N);
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut recent = [0f32; N];
        let steps = 10_000_000usize;
        for k in 0..steps {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let unit = (state >> 40) as f32 / (1u64 << 24) as f32 - 0.5;
            let scale = if k < steps - 1000 { 1e3 } else { 1e-3 };
            let r = unit * scale;
            recent[k % N] = r;
            evaluator.update(r);
        }
        let brute: f64 = recent.iter().map(|&r| f64::from(r) * f64::from(r)).sum();
        let relative = (evaluator.window_sum() - brute).abs() / brute;
        assert!(relative < 1e-9, "relative error {relative:e}");
    }

    #[test]
    fn narendra_by_hand_and_closed_form() {
        // gamma = ln 2 / Ts gives lambda = 1/2 exactly in closed form.
        let ts = 0.01f32;
        let gamma = core::f32::consts::LN_2 / ts;
        let mut evaluator = NarendraEvaluator::new(1.0, 100.0, gamma, ts).unwrap();
        assert!((evaluator.lambda() - 0.5).abs() < 1e-6);
        // beta*Ts = 1. r = 1: rho = 1, theta = 1 + 1 = 2.
        assert!((evaluator.update(1.0) - 2.0).abs() < 1e-5);
        // r = 0: rho = 0.5, theta = 0.5.
        assert!((evaluator.update(0.0) - 0.5).abs() < 1e-5);
        // r = 2: rho = 0.25 + 4 = 4.25, theta = 4.25 + 4 = 8.25.
        assert!((evaluator.update(2.0) - 8.25).abs() < 1e-5);
    }

    #[test]
    fn narendra_steady_state_matches_eq_3() {
        // For r = c: rho -> beta Ts c^2 / (1 - lambda) ~ beta c^2 / gamma for small Ts.
        let (alpha, beta, gamma, ts, c) = (0.0f32, 2.0f32, 5.0f32, 0.001f32, 0.1f32);
        let mut evaluator = NarendraEvaluator::new(alpha, beta, gamma, ts).unwrap();
        let mut theta = 0.0;
        for _ in 0..20_000 {
            theta = evaluator.update(c);
        }
        let discrete = beta * ts * c * c / (1.0 - libm::expf(-gamma * ts));
        let continuous = beta * c * c / gamma;
        assert!((theta - discrete).abs() < 1e-4 * discrete);
        assert!((theta - continuous).abs() < 1e-2 * continuous);
    }

    #[test]
    fn bad_parameters_are_errors_not_panics() {
        assert_eq!(
            SlidingWindowEvaluator::new(-1.0, 1.0, 1.0, 0.01).err(),
            Some(EvaluatorError::NegativeWeight)
        );
        assert_eq!(
            SlidingWindowEvaluator::new(0.0, 1.0, 0.001, 0.01).err(),
            Some(EvaluatorError::WindowTooShort)
        );
        assert_eq!(
            SlidingWindowEvaluator::new(0.0, 1.0, 10.0, 0.01).err(),
            Some(EvaluatorError::WindowTooLong)
        );
        assert_eq!(
            SlidingWindowEvaluator::new(0.0, 1.0, f32::NAN, 0.01).err(),
            Some(EvaluatorError::WindowTooShort)
        );
        assert_eq!(
            NarendraEvaluator::new(0.0, 1.0, -1.0, 0.01).err(),
            Some(EvaluatorError::WindowTooShort)
        );
        assert_eq!(
            NarendraEvaluator::new(0.0, 1.0, 1.0, 0.0).err(),
            Some(EvaluatorError::BadSampleTime)
        );
    }
}
