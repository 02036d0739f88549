//! Kinematics: the attitude (quaternion, direction cosines, Euler angles) and the motion of
//! position and attitude over a spherical, non-rotating earth.
//!
//! Owns the equations that turn velocities into rates of position and attitude (the forces
//! and moments are in [`super::dynamics`]):
//! - laṫ = v_N/(R_e + h), loṅ = v_E/((R_e + h)·cos lat), ḣ = −v_D over the earth of radius
//!   R_e = 6371 km;
//! - the local-level (NED) frame turns at the transport rate
//!   ω_en = [loṅ·cos lat, −laṫ, −loṅ·sin lat], so the quaternion of body relative to NED follows
//!   q̇ = ½·q ⊗ (ω − C_bn·ω_en) (the integrator renormalises it after each step).
//!
//! Guarantees: deterministic to the bit (libm for every transcendental function, a fixed order
//! of operations); [`LatitudeCache`] gives sin and cos of the latitude to rounding.

use super::atmosphere::EARTH_RADIUS_M;

/// Body-to-NED rotation matrix of the quaternion `q` (scalar first).
#[inline]
pub fn dcm_body_to_ned(q: [f64; 4]) -> [[f64; 3]; 3] {
    let [q0, q1, q2, q3] = q;
    [
        [
            1.0 - 2.0 * (q2 * q2 + q3 * q3),
            2.0 * (q1 * q2 - q0 * q3),
            2.0 * (q1 * q3 + q0 * q2),
        ],
        [
            2.0 * (q1 * q2 + q0 * q3),
            1.0 - 2.0 * (q1 * q1 + q3 * q3),
            2.0 * (q2 * q3 - q0 * q1),
        ],
        [
            2.0 * (q1 * q3 - q0 * q2),
            2.0 * (q2 * q3 + q0 * q1),
            1.0 - 2.0 * (q1 * q1 + q2 * q2),
        ],
    ]
}

/// The quaternion (scalar first) of Euler angles roll φ, pitch θ, yaw ψ (3-2-1).
pub fn quaternion_from_euler(roll_rad: f64, pitch_rad: f64, yaw_rad: f64) -> [f64; 4] {
    let (sr, cr) = libm::sincos(0.5 * roll_rad);
    let (sp, cp) = libm::sincos(0.5 * pitch_rad);
    let (sy, cy) = libm::sincos(0.5 * yaw_rad);
    [
        cr * cp * cy + sr * sp * sy,
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
    ]
}

/// Euler angles (roll, pitch, yaw in (−π, π]) of a quaternion.
pub fn euler_from_quaternion(q: [f64; 4]) -> [f64; 3] {
    let [q0, q1, q2, q3] = q;
    let roll = libm::atan2(2.0 * (q0 * q1 + q2 * q3), 1.0 - 2.0 * (q1 * q1 + q2 * q2));
    let pitch = libm::asin((2.0 * (q0 * q2 - q3 * q1)).clamp(-1.0, 1.0));
    let yaw = libm::atan2(2.0 * (q0 * q3 + q1 * q2), 1.0 - 2.0 * (q2 * q2 + q3 * q3));
    [roll, pitch, yaw]
}

/// m·v.
#[inline]
pub(super) fn mat_vec(m: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    [
        m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2],
        m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
        m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2],
    ]
}

/// mᵀ·v: with m = C_nb, a NED vector in body axes.
#[inline]
pub(super) fn mat_t_vec(m: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    [
        m[0][0] * v[0] + m[1][0] * v[1] + m[2][0] * v[2],
        m[0][1] * v[0] + m[1][1] * v[1] + m[2][1] * v[2],
        m[0][2] * v[0] + m[1][2] * v[1] + m[2][2] * v[2],
    ]
}

/// a × b.
#[inline]
pub(super) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// The rates of position and attitude at one instant.
#[derive(Clone, Copy, Debug)]
pub(super) struct NavigationRates {
    /// laṫ (rad/s).
    pub latitude_rad_s: f64,
    /// loṅ (rad/s).
    pub longitude_rad_s: f64,
    /// ḣ (m/s).
    pub altitude_mps: f64,
    /// q̇ (1/s), scalar first.
    pub quaternion_rate: [f64; 4],
    /// Velocity over the earth, north, east, down (m/s).
    pub velocity_ned_mps: [f64; 3],
}

/// The rates of position and attitude of a body at attitude `q` (its direction cosines
/// `c_nb`), body velocity `vel` and body rates `omega`, at altitude `altitude_m` and latitude
/// of sine and cosine `sin_cos_lat`.
#[inline(always)]
pub(super) fn navigation_rates(
    c_nb: &[[f64; 3]; 3],
    q: [f64; 4],
    vel: [f64; 3],
    omega: [f64; 3],
    altitude_m: f64,
    sin_cos_lat: (f64, f64),
) -> NavigationRates {
    let v_ned = mat_vec(c_nb, vel);
    let inv_radius = 1.0 / (EARTH_RADIUS_M + altitude_m);
    let (slat, clat) = sin_cos_lat;
    let lat_dot = v_ned[0] * inv_radius;
    let lon_dot = v_ned[1] * inv_radius / clat.max(1e-9);
    let omega_en = [lon_dot * clat, -lat_dot, -lon_dot * slat];
    let en_b = mat_t_vec(c_nb, omega_en);
    let (pr, qr, rr) = (omega[0] - en_b[0], omega[1] - en_b[1], omega[2] - en_b[2]);
    NavigationRates {
        latitude_rad_s: lat_dot,
        longitude_rad_s: lon_dot,
        altitude_mps: -v_ned[2],
        quaternion_rate: [
            0.5 * (-q[1] * pr - q[2] * qr - q[3] * rr),
            0.5 * (q[0] * pr + q[2] * rr - q[3] * qr),
            0.5 * (q[0] * qr + q[3] * pr - q[1] * rr),
            0.5 * (q[0] * rr + q[1] * qr - q[2] * pr),
        ],
        velocity_ned_mps: v_ned,
    }
}

/// Width of the latitude bands of [`LatitudeCache`]: 2⁻¹⁶ rad, about 97 m.
const LATITUDE_BAND_RAD: f64 = 1.0 / 65_536.0;

/// sin and cos of the latitude to rounding without a `sincos` per step: the pair at the lower
/// edge of the 2⁻¹⁶ rad band that holds the latitude, turned by the remainder d < 1.6·10⁻⁵ rad
/// with sin d = d − d³/6 and cos d = 1 − d²/2 (the terms left out are below 3·10⁻²¹).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(super) struct LatitudeCache {
    band_rad: Option<f64>,
    sin_cos: (f64, f64),
}

impl LatitudeCache {
    /// (sin, cos) of `latitude_rad`.
    #[inline]
    pub(super) fn sin_cos(&mut self, latitude_rad: f64) -> (f64, f64) {
        let band = match self.band_rad {
            Some(band) if band <= latitude_rad && latitude_rad < band + LATITUDE_BAND_RAD => band,
            _ => {
                let band = libm::floor(latitude_rad / LATITUDE_BAND_RAD) * LATITUDE_BAND_RAD;
                self.band_rad = Some(band);
                self.sin_cos = libm::sincos(band);
                band
            }
        };
        let d = latitude_rad - band;
        let d2 = d * d;
        let (sin_d, cos_d) = (d - d * d2 / 6.0, 1.0 - 0.5 * d2);
        let (s, c) = self.sin_cos;
        (s * cos_d + c * sin_d, c * cos_d - s * sin_d)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn euler_angles_round_trip_through_the_quaternion() {
        let e = [0.3, -0.4, 2.5];
        let back = euler_from_quaternion(quaternion_from_euler(e[0], e[1], e[2]));
        for k in 0..3 {
            assert!((back[k] - e[k]).abs() < 1e-14);
        }
    }
}
