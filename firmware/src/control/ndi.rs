//! Nonlinear dynamic inversion (NDI) of the rotational dynamics: the inner loop of the
//! source document's controller (section 3.1.2).
//!
//! The rigid-body moment equation I ω̇ + ω × I ω = M_aero(x) + M_c is inverted with the on-board
//! model of [`crate::control::effectiveness`]: for a desired angular acceleration ν the
//! controller demands
//!
//! ```text
//! M_c = I ν + ω × I ω − M_aero(α, β, ω),      ν = K (ω_c − ω)
//! ```
//!
//! so that, where the model is right, each body rate follows its command as a first-order
//! system with bandwidth K (rad/s) per axis. The moment demand M_c is the controller's roll,
//! pitch and yaw command, handed to the control distribution.
//!
//! Two additions make it fly the real aircraft rather than the model:
//!
//! - **integral action on the rate error**, ν = K e + K_I ∫e dt (e = ω_c − ω), bounded and
//!   frozen on an axis while last cycle's demand on it was not met in the direction the
//!   integral would grow (conditional integration, so saturation does not wind it up). The
//!   on-board model has no Cm₀ and its derivatives are not the aircraft's: without the
//!   integral a moment mismatch ΔM leaves a standing rate error ΔM/(I·K), which the outer
//!   loops have to chase with their own integrators (0.02 rad/s in pitch in cruise, for the
//!   1.5–2·10⁶ N·m of trim moment the model does not know). With it the rate follows the
//!   command with no standing error; the zero at K_I/K = 0.25 rad/s sits well below K, so
//!   the response stays close to the first-order design;
//! - **structural mode filters** on the measured rates ([`crate::control::structural_filter`]):
//!   the pitch gyro sees the fuselage bending mode, and the NDI's gain would close an
//!   aeroservoelastic loop through the elevators.

use crate::control::effectiveness::{aero_moments_nm, FlightCondition, Inertia, INERTIA_747};
use crate::control::structural_filter::{
    NotchConfig, NotchConfigError, RateFilter, FUSELAGE_BENDING_NOTCH,
};

/// Why an NDI configuration was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NdiConfigError {
    /// A bandwidth is not in (0, 20] rad/s, the range a 50–400 Hz loop with actuators of
    /// τ ≈ 50–80 ms can carry.
    BadBandwidth,
    /// An inertia entry is not positive and finite, or Ixx·Izz ≤ Ixz².
    BadInertia,
    /// An integral gain or limit is negative or not finite, or a gain exceeds K²/2 (the
    /// PI rate loop would then be oscillatory).
    BadIntegral,
    /// A structural filter was refused.
    Filter(NotchConfigError),
}

/// The inner loop's design.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NdiConfig {
    /// First-order bandwidth K of the p, q, r responses (rad/s).
    pub bandwidth_rad_s: [f32; 3],
    /// The model inertia inverted.
    pub inertia: Inertia,
    /// Integral gain K_I of the rate error per axis (rad/s² per rad of integrated error,
    /// 1/s²); 0 for a pure first-order loop.
    pub integral_gain: [f32; 3],
    /// Bound of the integral's contribution to ν per axis (rad/s²).
    pub integral_limit_rad_s2: [f32; 3],
    /// Structural notch per measured rate (p, q, r); `None` for none.
    pub rate_notch: [Option<NotchConfig>; 3],
}

impl Default for NdiConfig {
    /// Roll 2.0, pitch 2.0, yaw 1.2 rad/s: well below the actuators' ≈ 15 rad/s so they do
    /// not limit the response, and in the range transport handling qualities ask for.
    /// Integral gains 0.5, 0.5, 0.3 1/s² (zeros at K_I/K = 0.25 rad/s), bounded at 0.1, 0.1,
    /// 0.05 rad/s² (2.6·10⁶, 4.7·10⁶, 3.6·10⁶ N·m of model error). The pitch gyro is notched
    /// at the fuselage bending mode; the roll and yaw gyros see no mode the loops excite.
    fn default() -> NdiConfig {
        NdiConfig {
            bandwidth_rad_s: [2.0, 2.0, 1.2],
            inertia: INERTIA_747,
            integral_gain: [0.5, 0.5, 0.3],
            integral_limit_rad_s2: [0.1, 0.1, 0.05],
            rate_notch: [None, Some(FUSELAGE_BENDING_NOTCH), None],
        }
    }
}

/// The rate controller, with its integrators and filter states.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RateController {
    config: NdiConfig,
    ts_s: f32,
    filter: RateFilter,
    integral: [f32; 3],
}

impl RateController {
    /// A controller with a validated configuration, run every `ts_s`.
    pub fn new(config: NdiConfig, ts_s: f32) -> Result<RateController, NdiConfigError> {
        if config
            .bandwidth_rad_s
            .iter()
            .any(|k| !(k.is_finite() && *k > 0.0 && *k <= 20.0))
        {
            return Err(NdiConfigError::BadBandwidth);
        }
        let i = config.inertia;
        let positive = [i.ixx, i.iyy, i.izz]
            .iter()
            .all(|v| v.is_finite() && *v > 0.0);
        if !positive || !i.ixz.is_finite() || i.ixx * i.izz <= i.ixz * i.ixz {
            return Err(NdiConfigError::BadInertia);
        }
        let integral_ok = config
            .integral_gain
            .iter()
            .zip(config.bandwidth_rad_s)
            .zip(config.integral_limit_rad_s2)
            .all(|((ki, k), limit)| {
                ki.is_finite()
                    && *ki >= 0.0
                    && *ki <= 0.5 * k * k
                    && limit.is_finite()
                    && limit >= 0.0
            });
        if !integral_ok {
            return Err(NdiConfigError::BadIntegral);
        }
        let filter = RateFilter::new(&config.rate_notch, ts_s).map_err(NdiConfigError::Filter)?;
        Ok(RateController {
            config,
            ts_s,
            filter,
            integral: [0.0; 3],
        })
    }

    /// The configuration.
    pub fn config(&self) -> &NdiConfig {
        &self.config
    }

    /// The integrators' contribution to ν per axis (rad/s²), for logs and tests.
    pub fn integral_rad_s2(&self) -> [f32; 3] {
        self.integral
    }

    /// Hands over to the feed-forward path what the integral absorbed of a fault's moment
    /// (issue 16): once the distribution compensates the moment `fed_forward_nm` (N·m) of an
    /// excluded surface where it is, the integral would count the same moment a second time.
    /// On each axis the integral's change since `fault_free` (its value at the last cycle
    /// without a fault) that opposes the fed-forward acceleration I⁻¹·M is removed, at most
    /// that acceleration: what it absorbed of the fault, never the model mismatch it held
    /// before, nor more than the feed-forward now supplies.
    pub fn hand_over(&mut self, fault_free: [f32; 3], fed_forward_nm: [f32; 3]) {
        let fed = self.config.inertia.acceleration([0.0; 3], fed_forward_nm);
        for ((integral, before), fed) in self.integral.iter_mut().zip(fault_free).zip(fed) {
            let absorbed = *integral - before;
            if absorbed * fed < 0.0 && absorbed.is_finite() && fed.is_finite() {
                *integral -= absorbed.signum() * absorbed.abs().min(fed.abs());
            }
        }
    }

    /// One cycle: the moments M_c (N·m) that make the body rates `rates` (measured, before
    /// the structural filters) follow `rate_command` (rad/s). `unmet_nm` is the part of last
    /// cycle's roll, pitch and yaw demand the distribution could not produce: an axis whose
    /// integral would grow in that direction holds it.
    pub fn moments(
        &mut self,
        condition: &FlightCondition,
        alpha_rad: f32,
        beta_rad: f32,
        rates: [f32; 3],
        rate_command: [f32; 3],
        unmet_nm: [f32; 3],
    ) -> [f32; 3] {
        let rates = self.filter.filter(rates);
        let mut nu = [0.0_f32; 3];
        let lanes = nu
            .iter_mut()
            .zip(self.integral.iter_mut())
            .zip(
                self.config
                    .bandwidth_rad_s
                    .iter()
                    .zip(self.config.integral_gain)
                    .zip(self.config.integral_limit_rad_s2),
            )
            .zip(rate_command.iter().zip(rates.iter()).zip(unmet_nm));
        for (((n, integral), ((k, ki), limit)), ((command, rate), unmet)) in lanes {
            let error = command - rate;
            let growth = ki * error * self.ts_s;
            // Conditional integration: not further into a demand that is not being met.
            let blocked = growth * unmet > 0.0;
            if growth.is_finite() && !blocked {
                *integral = (*integral + growth).clamp(-limit, limit);
            }
            *n = k * error + *integral;
        }
        let needed = self.config.inertia.moment_for(rates, nu);
        let aero = aero_moments_nm(condition, alpha_rad, beta_rad, rates);
        let [a0, a1, a2] = aero;
        let [n0, n1, n2] = needed;
        [n0 - a0, n1 - a1, n2 - a2]
    }
}

#[cfg(test)]
#[allow(clippy::indexing_slicing, clippy::arithmetic_side_effects)] // tests may index
mod tests {
    extern crate std;
    use super::*;
    use crate::control::distribution::tests::cruise;
    use std::boxed::Box;

    /// Integrates the on-board rotational model under the controller, the moment held over
    /// each 10 ms FCC cycle and the dynamics integrated by RK4 at 1 ms. Returns the rates at
    /// every millisecond.
    fn simulate(
        config: NdiConfig,
        command: [f32; 3],
        mismatch_nm: [f32; 3],
        seconds: f32,
    ) -> Box<[[f32; 3]; 4001]> {
        let controller = RateController::new(config, 0.01);
        let Ok(mut controller) = controller else {
            return Box::new([[f32::NAN; 3]; 4001]);
        };
        let c = cruise();
        let (alpha, beta) = (0.04, 0.01);
        let inertia = INERTIA_747;
        let rhs = move |w: [f32; 3], m: [f32; 3]| {
            let [a0, a1, a2] = aero_moments_nm(&c, alpha, beta, w);
            let [m0, m1, m2] = m;
            let [d0, d1, d2] = mismatch_nm;
            inertia.acceleration(w, [a0 + m0 + d0, a1 + m1 + d1, a2 + m2 + d2])
        };
        let h = 0.001_f32;
        let steps = (seconds / h).round() as usize;
        let mut w = [0.0_f32; 3];
        let mut trace = [[0.0_f32; 3]; 4001];
        let mut m = [0.0_f32; 3];
        for k in 0..steps.min(4000) {
            if k % 10 == 0 {
                m = controller.moments(&c, alpha, beta, w, command, [0.0; 3]);
            }
            let axpy = |a: [f32; 3], s: f32, b: [f32; 3]| {
                [a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]]
            };
            let k1 = rhs(w, m);
            let k2 = rhs(axpy(w, h / 2.0, k1), m);
            let k3 = rhs(axpy(w, h / 2.0, k2), m);
            let k4 = rhs(axpy(w, h, k3), m);
            for axis in 0..3 {
                w[axis] += h / 6.0 * (k1[axis] + 2.0 * k2[axis] + 2.0 * k3[axis] + k4[axis]);
            }
            trace[k + 1] = w;
        }
        Box::new(trace)
    }

    #[test]
    fn rate_steps_follow_the_designed_first_order_response() {
        let command = [0.1, 0.05, 0.02];
        // The first-order design, without integral action or filters.
        let config = NdiConfig {
            integral_gain: [0.0; 3],
            rate_notch: [None; 3],
            ..NdiConfig::default()
        };
        let trace = simulate(config, command, [0.0; 3], 4.0);
        let at = |t: f32| trace[((t / 0.001).round() as usize).min(4000)];
        let end = trace[4000];
        let bandwidth = NdiConfig::default().bandwidth_rad_s;
        for axis in 0..3 {
            // 1 − e⁻¹ = 63.2 % at t = 1/K; a few percent for the 10 ms hold.
            let fraction = at(1.0 / bandwidth[axis])[axis] / command[axis];
            assert!((fraction - 0.632).abs() < 0.02, "axis {axis}: {fraction}");
            // And 1 − e⁻² at t = 2/K.
            let fraction = at(2.0 / bandwidth[axis])[axis] / command[axis];
            assert!((fraction - 0.865).abs() < 0.02, "axis {axis}: {fraction}");
            assert!(
                (end[axis] - command[axis]).abs() < 0.02 * command[axis],
                "axis {axis}: {end:?}"
            );
        }
    }

    #[test]
    fn integral_action_removes_the_standing_error_of_a_model_mismatch() {
        // A moment the model does not know (as the missing Cm0 in cruise): 2e6 N·m in pitch,
        // 5e5 N·m in roll and yaw. The first-order loop leaves ΔM/(I K) of rate error.
        let mismatch = [5e5, 2e6, 5e5];
        let command = [0.0, 0.0, 0.0];
        let proportional = NdiConfig {
            integral_gain: [0.0; 3],
            ..NdiConfig::default()
        };
        let trace = simulate(proportional, command, mismatch, 4.0);
        let pitch_error = trace[4000][1];
        let expected = 2e6 / (INERTIA_747.iyy * 2.0);
        assert!(
            (pitch_error - expected).abs() < 0.1 * expected,
            "{pitch_error}"
        );
        // With the integrator the error to a step of disturbance d is, in closed form,
        // (d/I)·(e^(−p₁t) − e^(−p₂t))/(p₂ − p₁), p₁,₂ the roots of s² + K s + K_I
        // (0.293 and 1.707 for K = 2, K_I = 0.5): it peaks and then decays to zero.
        let trace = simulate(NdiConfig::default(), command, mismatch, 4.0);
        let (p1, p2) = (1.0 - libm::sqrtf(0.5), 1.0 + libm::sqrtf(0.5));
        let closed_form = |t: f32| {
            2e6 / INERTIA_747.iyy * (libm::expf(-p1 * t) - libm::expf(-p2 * t)) / (p2 - p1)
        };
        for t in [2.0_f32, 4.0] {
            let e = trace[(t * 1000.0) as usize][1];
            assert!(
                (e - closed_form(t)).abs() < 0.1 * closed_form(t),
                "{t}: {e}"
            );
        }
        assert!(trace[4000][1].abs() < 0.5 * expected);
    }

    #[test]
    fn the_hand_over_removes_what_the_integral_absorbed_of_a_fed_forward_moment() {
        let Ok(mut controller) = RateController::new(NdiConfig::default(), 0.01) else {
            panic!("the default design is valid");
        };
        let iyy = INERTIA_747.iyy;
        // Before the fault the pitch integral held 0.02 rad/s² of model mismatch; the fault's
        // +3·10⁵ N·m pushed it to 0.02 − 0.05 (it opposes the moment).
        controller.integral = [0.01, 0.02 - 0.05, 0.0];
        // Fed forward: 1·10⁵ N·m of pitch (less than absorbed) and a roll moment the roll
        // integral did not absorb (its change has the moment's sign).
        let roll = 2.0e5;
        controller.hand_over([0.0, 0.02, 0.0], [roll, 1.0e5, 0.0]);
        let [p, q, r] = controller.integral;
        assert!((q - (0.02 - 0.05 + 1.0e5 / iyy)).abs() < 1e-6, "{q}");
        assert_eq!(p, 0.01);
        assert_eq!(r, 0.0);
        // A feed-forward larger than what was absorbed gives back the fault-free value, no
        // more.
        controller.hand_over([0.0, 0.02, 0.0], [0.0, 1.0e8, 0.0]);
        assert!((controller.integral[1] - 0.02).abs() < 1e-7);
    }

    #[test]
    fn the_integral_holds_while_its_axis_is_saturated() {
        let Ok(mut controller) = RateController::new(NdiConfig::default(), 0.01) else {
            panic!("design refused");
        };
        let c = cruise();
        for _ in 0..100 {
            // Roll demand unmet in the direction the error asks for: the roll integral holds.
            controller.moments(&c, 0.04, 0.0, [0.0; 3], [0.05, 0.05, 0.0], [1e6, -1e6, 0.0]);
        }
        let [roll, pitch, _] = controller.integral_rad_s2();
        assert_eq!(roll, 0.0);
        // Pitch was unmet the other way, so it integrates: 0.5 · 0.05 · 1 s.
        assert!((pitch - 0.025).abs() < 1e-4, "{pitch}");
    }

    #[test]
    fn bad_designs_are_refused() {
        let mut config = NdiConfig::default();
        config.bandwidth_rad_s[1] = f32::NAN;
        assert_eq!(
            RateController::new(config, 0.01),
            Err(NdiConfigError::BadBandwidth)
        );
        let mut config = NdiConfig::default();
        config.inertia.ixz = 1e9;
        assert_eq!(
            RateController::new(config, 0.01),
            Err(NdiConfigError::BadInertia)
        );
        let mut config = NdiConfig::default();
        config.integral_gain[0] = 5.0;
        assert_eq!(
            RateController::new(config, 0.01),
            Err(NdiConfigError::BadIntegral)
        );
    }
}
