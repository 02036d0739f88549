//! Parametric uncertainty of the simulated aircraft, as a scenario's `[uncertainty]` table
//! describes it: scale factors of the mass, the inertia, named aerodynamic derivatives and the
//! actuators' time constants, and a shift of the centre of gravity.
//!
//! Owns the description and its check; the host applies it to the aircraft data
//! (`AircraftData::with_uncertainty`). The FCC's on-board models stay nominal.

use serde::{Deserialize, Serialize};

/// Scale factors of named aerodynamic derivatives (every Mach point and flap setting).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AeroScale {
    /// Cmα (static stability).
    #[serde(default = "one")]
    pub cm_alpha: f64,
    /// Cmq (pitch damping).
    #[serde(default = "one")]
    pub cm_q: f64,
    /// Clβ (dihedral effect).
    #[serde(default = "one")]
    pub cl_beta: f64,
    /// Clp (roll damping).
    #[serde(default = "one")]
    pub cl_p: f64,
    /// Cnβ (directional stability).
    #[serde(default = "one")]
    pub cn_beta: f64,
    /// Cnr (yaw damping).
    #[serde(default = "one")]
    pub cn_r: f64,
    /// Every control derivative: ailerons, spoilers, elevators, stabilizer, rudder.
    #[serde(default = "one")]
    pub control_effectiveness: f64,
}

impl Default for AeroScale {
    fn default() -> Self {
        Self {
            cm_alpha: 1.0,
            cm_q: 1.0,
            cl_beta: 1.0,
            cl_p: 1.0,
            cn_beta: 1.0,
            cn_r: 1.0,
            control_effectiveness: 1.0,
        }
    }
}

fn one() -> f64 {
    1.0
}

fn ones3() -> [f64; 3] {
    [1.0; 3]
}

/// Parametric uncertainty of the simulated aircraft against its data file. It changes the plant
/// only (the aircraft is trimmed as it truly is); the FCC's on-board model stays nominal, which
/// is what a robustness assessment needs.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Uncertainty {
    /// True mass over `initial.weight_kg` (the inertia follows the mass table at the true mass).
    #[serde(default = "one")]
    pub mass_scale: f64,
    /// Centre of gravity shift from the data's reference, forward positive (m). The moments of
    /// the aerodynamic forces are transferred to the shifted point (Cm −= Δx/c̄·CL terms,
    /// Cn −= Δx/b·CY terms), the surfaces', engines' and sensor's arms move by Δx; the inertia's
    /// parallel-axis change (m·Δx², under 0.1 % for a metre) is neglected.
    #[serde(default)]
    pub cg_shift_m: f64,
    /// Ixx, Iyy, Izz scale factors.
    #[serde(default = "ones3")]
    pub inertia_scale: [f64; 3],
    /// Aerodynamic derivative scale factors.
    #[serde(default)]
    pub aero_scale: AeroScale,
    /// Scale of every surface actuator's time constant τ.
    #[serde(default = "one")]
    pub actuator_tau_scale: f64,
}

impl Default for Uncertainty {
    fn default() -> Self {
        Self {
            mass_scale: 1.0,
            cg_shift_m: 0.0,
            inertia_scale: [1.0; 3],
            aero_scale: AeroScale::default(),
            actuator_tau_scale: 1.0,
        }
    }
}

impl Uncertainty {
    /// Checks that every factor is positive and finite and the shift finite.
    pub fn check(&self) -> Result<(), String> {
        let a = &self.aero_scale;
        let factors = [
            ("mass_scale", self.mass_scale),
            ("inertia_scale[0]", self.inertia_scale[0]),
            ("inertia_scale[1]", self.inertia_scale[1]),
            ("inertia_scale[2]", self.inertia_scale[2]),
            ("actuator_tau_scale", self.actuator_tau_scale),
            ("aero_scale.cm_alpha", a.cm_alpha),
            ("aero_scale.cm_q", a.cm_q),
            ("aero_scale.cl_beta", a.cl_beta),
            ("aero_scale.cl_p", a.cl_p),
            ("aero_scale.cn_beta", a.cn_beta),
            ("aero_scale.cn_r", a.cn_r),
            ("aero_scale.control_effectiveness", a.control_effectiveness),
        ];
        for (name, value) in factors {
            if !(value.is_finite() && value > 0.0) {
                return Err(format!("{name} = {value} must be positive and finite"));
            }
        }
        if !(self.cg_shift_m.is_finite() && self.cg_shift_m.abs() <= 5.0) {
            return Err(format!(
                "cg_shift_m = {} must be within ±5 m",
                self.cg_shift_m
            ));
        }
        Ok(())
    }
}
