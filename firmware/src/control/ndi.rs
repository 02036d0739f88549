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

use crate::control::effectiveness::{aero_moments_nm, FlightCondition, Inertia, INERTIA_747};

/// Why an NDI configuration was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NdiConfigError {
    /// A bandwidth is not in (0, 20] rad/s, the range a 50–400 Hz loop with actuators of
    /// τ ≈ 50–80 ms can carry.
    BadBandwidth,
    /// An inertia entry is not positive and finite, or Ixx·Izz ≤ Ixz².
    BadInertia,
}

/// The inner loop's design.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NdiConfig {
    /// First-order bandwidth K of the p, q, r responses (rad/s).
    pub bandwidth_rad_s: [f32; 3],
    /// The model inertia inverted.
    pub inertia: Inertia,
}

impl Default for NdiConfig {
    /// Roll 2.0, pitch 2.0, yaw 1.2 rad/s: well below the actuators' ≈ 15 rad/s so they do
    /// not limit the response, and in the range transport handling qualities ask for.
    fn default() -> NdiConfig {
        NdiConfig {
            bandwidth_rad_s: [2.0, 2.0, 1.2],
            inertia: INERTIA_747,
        }
    }
}

/// The rate controller.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RateController {
    config: NdiConfig,
}

impl RateController {
    /// A controller with a validated configuration.
    pub fn new(config: NdiConfig) -> Result<RateController, NdiConfigError> {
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
        Ok(RateController { config })
    }

    /// The configuration.
    pub fn config(&self) -> &NdiConfig {
        &self.config
    }

    /// The moments M_c (N·m) that make the body rates `rates` follow `rate_command` (rad/s).
    pub fn moments(
        &self,
        condition: &FlightCondition,
        alpha_rad: f32,
        beta_rad: f32,
        rates: [f32; 3],
        rate_command: [f32; 3],
    ) -> [f32; 3] {
        let mut nu = [0.0_f32; 3];
        let lanes = nu
            .iter_mut()
            .zip(self.config.bandwidth_rad_s)
            .zip(rate_command.iter().zip(rates.iter()));
        for ((n, k), (command, rate)) in lanes {
            *n = k * (command - rate);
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
    fn simulate(command: [f32; 3], seconds: f32) -> Box<[[f32; 3]; 4001]> {
        let controller = RateController::new(NdiConfig::default());
        let Ok(controller) = controller else {
            return Box::new([[f32::NAN; 3]; 4001]);
        };
        let c = cruise();
        let (alpha, beta) = (0.04, 0.01);
        let inertia = INERTIA_747;
        let rhs = move |w: [f32; 3], m: [f32; 3]| {
            let [a0, a1, a2] = aero_moments_nm(&c, alpha, beta, w);
            let [m0, m1, m2] = m;
            inertia.acceleration(w, [a0 + m0, a1 + m1, a2 + m2])
        };
        let h = 0.001_f32;
        let steps = (seconds / h).round() as usize;
        let mut w = [0.0_f32; 3];
        let mut trace = [[0.0_f32; 3]; 4001];
        let mut m = [0.0_f32; 3];
        for k in 0..steps.min(4000) {
            if k % 10 == 0 {
                m = controller.moments(&c, alpha, beta, w, command);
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
        let trace = simulate(command, 4.0);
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
    fn bad_designs_are_refused() {
        let mut config = NdiConfig::default();
        config.bandwidth_rad_s[1] = f32::NAN;
        assert_eq!(
            RateController::new(config),
            Err(NdiConfigError::BadBandwidth)
        );
        let mut config = NdiConfig::default();
        config.inertia.ixz = 1e9;
        assert_eq!(RateController::new(config), Err(NdiConfigError::BadInertia));
    }
}
