//! The rigid-body modes of the linearised plant: short period, phugoid, Dutch roll, roll and
//! spiral.
//!
//! Owns the linearisation of the full nonlinear model about a trim by central finite
//! differences and the identification of its eigenvalues. The longitudinal states
//! [u, w, q, θ] and the lateral states [v, p, r, φ] are linearised separately (a symmetric trim
//! decouples them to first order); the elastic coordinates are held at their trimmed values.
//! Guarantees: the same trim gives the same modes to the bit; a mode that is not of the
//! expected form (e.g. an overdamped short period) is reported as `None`.

use super::aircraft::AircraftData;
use super::atmosphere::Atmosphere;
use super::dynamics::Model;
use super::kinematics::{euler_from_quaternion, quaternion_from_euler};
use super::state::{ix, StateVector};
use super::trim::Trim;
use nalgebra::{Complex, Matrix4};
use serde::Serialize;

/// An oscillatory mode.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Oscillation {
    /// Undamped natural frequency ωn (rad/s).
    pub natural_frequency_rad_s: f64,
    /// Damping ratio ζ.
    pub damping_ratio: f64,
    /// Damped period 2π/(ωn·√(1 − ζ²)) (s).
    pub period_s: f64,
}

/// The five classical rigid-body modes.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct RigidBodyModes {
    /// Short period.
    pub short_period: Option<Oscillation>,
    /// Phugoid.
    pub phugoid: Option<Oscillation>,
    /// Dutch roll.
    pub dutch_roll: Option<Oscillation>,
    /// Roll subsidence time constant (s).
    pub roll_time_constant_s: Option<f64>,
    /// Spiral eigenvalue (1/s): negative stable, positive divergent.
    pub spiral_eigenvalue: Option<f64>,
    /// Longitudinal eigenvalues (real, imaginary), largest first.
    pub longitudinal: [[f64; 2]; 4],
    /// Lateral eigenvalues (real, imaginary), largest first.
    pub lateral: [[f64; 2]; 4],
}

fn oscillation(l: Complex<f64>) -> Oscillation {
    let wn = l.norm();
    let zeta = -l.re / wn;
    Oscillation {
        natural_frequency_rad_s: wn,
        damping_ratio: zeta,
        period_s: 2.0 * core::f64::consts::PI / l.im.abs(),
    }
}

/// Linearise `aircraft` about `trim` and find its rigid-body modes.
pub fn rigid_body_modes(aircraft: &AircraftData, trim: &Trim) -> RigidBodyModes {
    let model = Model::new(
        aircraft,
        trim.conditions.weight_kg,
        trim.conditions.flaps_deg,
    );
    let atmosphere = Atmosphere {
        temperature_offset_k: trim.conditions.temperature_offset_k,
    };
    let x0 = trim.state_vector();
    let euler0 = euler_from_quaternion([x0[ix::Q0], x0[ix::Q1], x0[ix::Q2], x0[ix::Q3]]);
    let ones = [1.0; fcc::inputs::INPUT_COUNT];
    // y = [u, v, w, p, q, r, φ, θ] → ẏ.
    let f = |y: &[f64; 8]| -> [f64; 8] {
        let mut x: StateVector = x0;
        x[ix::U] = y[0];
        x[ix::V] = y[1];
        x[ix::W] = y[2];
        x[ix::P] = y[3];
        x[ix::Q] = y[4];
        x[ix::R] = y[5];
        x[ix::Q0..=ix::Q3].copy_from_slice(&quaternion_from_euler(y[6], y[7], euler0[2]));
        let frozen = model.freeze(
            &atmosphere,
            &x,
            [0.0; 3],
            [0.0; 3],
            &trim.inputs,
            &ones,
            [false; 4],
        );
        let loads = model.loads(&frozen, &trim.inputs);
        let (dx, _) = model.derivative(&frozen, &loads, &x);
        let (sphi, cphi) = libm::sincos(y[6]);
        let (p, q, r) = (y[3], y[4], y[5]);
        let phi_dot = p + (q * sphi + r * cphi) * libm::tan(y[7]);
        let theta_dot = q * cphi - r * sphi;
        [
            dx[ix::U],
            dx[ix::V],
            dx[ix::W],
            dx[ix::P],
            dx[ix::Q],
            dx[ix::R],
            phi_dot,
            theta_dot,
        ]
    };
    let y0 = [
        x0[ix::U],
        x0[ix::V],
        x0[ix::W],
        x0[ix::P],
        x0[ix::Q],
        x0[ix::R],
        euler0[0],
        euler0[1],
    ];
    let steps = [0.01, 0.01, 0.01, 1e-5, 1e-5, 1e-5, 1e-5, 1e-5];
    let mut jac = [[0.0; 8]; 8];
    for j in 0..8 {
        let (mut yp, mut ym) = (y0, y0);
        yp[j] += steps[j];
        ym[j] -= steps[j];
        let (fp, fm) = (f(&yp), f(&ym));
        for i in 0..8 {
            jac[i][j] = (fp[i] - fm[i]) / (2.0 * steps[j]);
        }
    }
    let block = |idx: [usize; 4]| Matrix4::from_fn(|i, j| jac[idx[i]][idx[j]]);
    let longitudinal_m = block([0, 2, 4, 7]);
    let lateral_m = block([1, 3, 5, 6]);
    let eig = |m: Matrix4<f64>| -> [Complex<f64>; 4] {
        let v = m.complex_eigenvalues();
        let mut out = [v[0], v[1], v[2], v[3]];
        out.sort_by(|a, b| b.norm().total_cmp(&a.norm()));
        out
    };
    let longitudinal = eig(longitudinal_m);
    let lateral = eig(lateral_m);
    let complex: Vec<Complex<f64>> = longitudinal
        .iter()
        .copied()
        .filter(|l| l.im > 1e-9)
        .collect();
    let (short_period, phugoid) = match complex.as_slice() {
        [a, b] => (Some(oscillation(*a)), Some(oscillation(*b))),
        [a] if a.norm() < 0.2 => (None, Some(oscillation(*a))),
        _ => (None, None),
    };
    let dutch = lateral
        .iter()
        .copied()
        .find(|l| l.im > 1e-9)
        .map(oscillation);
    let mut real: Vec<f64> = lateral
        .iter()
        .filter(|l| l.im.abs() <= 1e-9)
        .map(|l| l.re)
        .collect();
    real.sort_by(f64::total_cmp);
    let (roll, spiral) = match real.as_slice() {
        [r, s] => (Some(-1.0 / r), Some(*s)),
        _ => (None, None),
    };
    RigidBodyModes {
        short_period,
        phugoid,
        dutch_roll: dutch,
        roll_time_constant_s: roll,
        spiral_eigenvalue: spiral,
        longitudinal: longitudinal.map(|l| [l.re, l.im]),
        lateral: lateral.map(|l| [l.re, l.im]),
    }
}

#[cfg(test)]
mod tests {
    use super::super::atmosphere::geopotential_m;
    use super::super::trim::TrimConditions;
    use super::*;

    #[test]
    fn cruise_modes_fall_in_the_published_747_ranges() {
        // 747 cruise, 40,000 ft, M 0.8, 564,000 lbf. Ranges from Heffley & Jewell CR-2144's 747
        // cruise data (short period ωn ≈ 1.0–1.3 rad/s, ζ ≈ 0.3–0.5; phugoid period ≈ 90–120 s;
        // Dutch roll ωn ≈ 0.8–1.0 rad/s, ζ ≈ 0.05–0.1; roll τ ≈ 1–2 s), widened where this model's
        // tabulated derivatives (Hanke's Clp ≈ −0.27 at this Mach) give a slower roll mode by
        // the closed form τ ≈ −1/Lp ≈ 3 s: roll τ is checked against 1–3.5 s.
        let data = AircraftData::b747().expect("data");
        let air = Atmosphere::STANDARD.air(geopotential_m(12_192.0));
        let mut c = TrimConditions::new(12_192.0, 0.8 * air.speed_of_sound_mps);
        c.weight_kg = 255_826.0;
        let trim = Trim::solve(&data, &c).expect("trims");
        let m = rigid_body_modes(&data, &trim);
        let sp = m.short_period.expect("oscillatory short period");
        let ph = m.phugoid.expect("oscillatory phugoid");
        let dr = m.dutch_roll.expect("oscillatory Dutch roll");
        let roll = m.roll_time_constant_s.expect("roll mode");
        let spiral = m.spiral_eigenvalue.expect("spiral mode");
        let report = format!("{m:?}");
        assert!(
            (0.9..1.4).contains(&sp.natural_frequency_rad_s),
            "short period ωn {}: {report}",
            sp.natural_frequency_rad_s
        );
        assert!(
            (0.25..0.6).contains(&sp.damping_ratio),
            "short period ζ {}",
            sp.damping_ratio
        );
        assert!(
            (80.0..130.0).contains(&ph.period_s),
            "phugoid period {}",
            ph.period_s
        );
        assert!(
            (0.0..0.15).contains(&ph.damping_ratio),
            "phugoid ζ {}",
            ph.damping_ratio
        );
        assert!(
            (0.7..1.1).contains(&dr.natural_frequency_rad_s),
            "Dutch roll ωn {}",
            dr.natural_frequency_rad_s
        );
        assert!(
            (0.03..0.15).contains(&dr.damping_ratio),
            "Dutch roll ζ {}",
            dr.damping_ratio
        );
        assert!((1.0..3.5).contains(&roll), "roll τ {roll}");
        // Spiral: slow either way (|λ| < 0.05 1/s, time to half or double above 14 s).
        assert!(spiral.abs() < 0.05, "spiral λ {spiral}");
    }
}
