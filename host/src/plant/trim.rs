//! Trim: steady, straight, level flight at a given altitude, true airspeed, weight and flap
//! setting.
//!
//! Owns the trim problem and its answer. The unknowns are α (= θ, level flight), the
//! stabilizer angle, the common throttle (N1 fraction) of the four engines, and the static
//! deflection of each elastic mode; the elevators and all other surfaces are at neutral. The
//! equations are u̇ = ẇ = q̇ = 0 and η̈ = 0 of the full nonlinear model (`dynamics`), solved by
//! Newton's method with a forward-difference Jacobian, at most [`MAX_ITERATIONS`] iterations.
//! The body rates are those that keep the attitude fixed relative to the local level over the
//! spherical earth (the transport rate), so a trimmed aircraft holds its altitude.
//!
//! Guarantees: a condition outside the envelope is refused before iterating, with the reason
//! ([`TrimError`]); a solution outside the stabilizer's travel or the engines' range is refused
//! after. A returned [`Trim`] meets the equations to 1e-8 m/s² (1e-9 rad/s² for q̇).

use super::aircraft::AircraftData;
use super::atmosphere::{calibrated_airspeed_mps, geopotential_m, Atmosphere, EARTH_RADIUS_M};
use super::dynamics::Model;
use super::kinematics::{dcm_body_to_ned, quaternion_from_euler};
use super::state::{ix, StateVector, MODE_COUNT, STATE_COUNT};
use fcc::inputs::{Input, INPUT_COUNT, SURFACE_COUNT};
use ftc_scenario::DEFAULT_WEIGHT_KG;
use nalgebra::{SMatrix, SVector};
use serde::{Deserialize, Serialize};

/// Most Newton iterations trim takes.
pub const MAX_ITERATIONS: u32 = 50;
const UNKNOWNS: usize = 3 + MODE_COUNT;

/// The flight condition to trim at.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrimConditions {
    /// Geometric altitude (m).
    pub altitude_m: f64,
    /// True airspeed (m/s).
    pub airspeed_mps: f64,
    /// Mass (kg).
    pub weight_kg: f64,
    /// Flap angle (deg).
    pub flaps_deg: f64,
    /// ISA temperature offset (K).
    #[serde(default)]
    pub temperature_offset_k: f64,
    /// Initial latitude (rad).
    #[serde(default)]
    pub latitude_rad: f64,
    /// Initial longitude (rad).
    #[serde(default)]
    pub longitude_rad: f64,
    /// Initial true heading (rad).
    #[serde(default)]
    pub heading_rad: f64,
}

impl TrimConditions {
    /// Clean, at the default weight, heading north from (0, 0).
    pub fn new(altitude_m: f64, airspeed_mps: f64) -> Self {
        Self {
            altitude_m,
            airspeed_mps,
            weight_kg: DEFAULT_WEIGHT_KG,
            flaps_deg: 0.0,
            temperature_offset_k: 0.0,
            latitude_rad: 0.0,
            longitude_rad: 0.0,
            heading_rad: 0.0,
        }
    }
}

/// A trimmed flight condition.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Trim {
    /// The condition trimmed at.
    pub conditions: TrimConditions,
    /// Angle of attack = pitch attitude (rad).
    pub alpha_rad: f64,
    /// Stabilizer (rad, trailing edge down positive).
    pub stabilizer_rad: f64,
    /// Elevators (rad): neutral.
    pub elevator_rad: f64,
    /// Throttle of every engine (N1 fraction, 0 idle, 1 maximum).
    pub throttle: f64,
    /// All 24 inputs at trim, indexed like `fcc::inputs::Input::ALL`.
    pub inputs: [f64; INPUT_COUNT],
    /// Static elastic deflections η.
    pub eta: [f64; MODE_COUNT],
    /// Body rates holding the attitude fixed to the local level (rad/s).
    pub body_rates_rad_s: [f64; 3],
    /// Mach number.
    pub mach: f64,
    /// Calibrated airspeed (m/s).
    pub calibrated_airspeed_mps: f64,
    /// Lift coefficient.
    pub lift_coefficient: f64,
    /// Thrust per engine (N).
    pub thrust_n: [f64; 4],
    /// Newton iterations used.
    pub iterations: u32,
    /// Largest remaining equation error.
    pub residual: f64,
}

/// Why a condition cannot be trimmed.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum TrimError {
    /// A value is not finite or not positive where it must be.
    #[error("invalid trim condition: {0}")]
    Invalid(&'static str),
    /// Above the certified ceiling of the aircraft data.
    #[error("altitude {altitude_m:.0} m is above the ceiling of {ceiling_m:.0} m")]
    AboveCeiling {
        /// Requested altitude (m).
        altitude_m: f64,
        /// Ceiling (m).
        ceiling_m: f64,
    },
    /// Faster than the maximum operating Mach number.
    #[error("Mach {mach:.3} is above the maximum operating Mach {max_mach:.2}")]
    Overspeed {
        /// Requested Mach.
        mach: f64,
        /// Limit.
        max_mach: f64,
    },
    /// Too slow: level flight needs more lift than the wing gives below its α limit.
    #[error("too slow: {airspeed_mps:.1} m/s needs α above the {alpha_max_deg:.1}° limit; the slowest trimmable true airspeed here is about {min_airspeed_mps:.1} m/s")]
    TooSlow {
        /// Requested airspeed (m/s).
        airspeed_mps: f64,
        /// Stall-limited minimum (m/s).
        min_airspeed_mps: f64,
        /// α limit (deg).
        alpha_max_deg: f64,
    },
    /// The mass is outside the tabulated weights (±10 %).
    #[error("weight {weight_kg:.0} kg is outside {min_kg:.0}–{max_kg:.0} kg")]
    WeightOutOfRange {
        /// Requested mass (kg).
        weight_kg: f64,
        /// Lowest accepted (kg).
        min_kg: f64,
        /// Highest accepted (kg).
        max_kg: f64,
    },
    /// Flap angle outside the tabulated settings.
    #[error("flaps {flaps_deg}° outside 0–{max_deg}°")]
    FlapsOutOfRange {
        /// Requested (deg).
        flaps_deg: f64,
        /// Highest (deg).
        max_deg: f64,
    },
    /// The temperature offset leaves the air at or below absolute zero.
    #[error("the temperature offset of {temperature_offset_k} K leaves the air at {temperature_k:.2} K: there is no air to fly in")]
    NoAir {
        /// Static temperature at the altitude with the offset (K).
        temperature_k: f64,
        /// The offset asked for (K).
        temperature_offset_k: f64,
    },
    /// Level flight needs more than maximum thrust (above the thrust-limited ceiling).
    #[error("level flight needs {throttle:.2} of maximum thrust: above the thrust-limited ceiling at this weight and speed")]
    InsufficientThrust {
        /// Throttle needed (N1 fraction above 1).
        throttle: f64,
    },
    /// Level flight needs less than idle thrust (the aircraft would have to descend).
    #[error("level flight needs less than idle thrust (throttle {throttle:.2}): too fast for level flight here")]
    BelowIdle {
        /// Throttle needed (below 0).
        throttle: f64,
    },
    /// The stabilizer cannot reach the trim angle.
    #[error("stabilizer would need {stabilizer_deg:.1}°, outside its travel")]
    StabilizerLimit {
        /// Needed (deg).
        stabilizer_deg: f64,
    },
    /// Newton's method did not converge.
    #[error("trim did not converge in {iterations} iterations (residual {residual:.2e})")]
    NotConverged {
        /// Iterations used.
        iterations: u32,
        /// Remaining residual.
        residual: f64,
    },
    /// The embedded aircraft data did not load.
    #[error("aircraft data invalid")]
    AircraftData,
}

struct Problem<'a> {
    model: Model,
    atmosphere: Atmosphere,
    c: &'a TrimConditions,
}

impl Problem<'_> {
    fn inputs(&self, z: &[f64; UNKNOWNS]) -> [f64; INPUT_COUNT] {
        let mut u = [0.0; INPUT_COUNT];
        u[Input::Stabilizer.index()] = z[1];
        u[SURFACE_COUNT..].fill(z[2]);
        u
    }

    fn state(&self, z: &[f64; UNKNOWNS]) -> StateVector {
        let c = self.c;
        let mut x = [0.0; STATE_COUNT];
        let alpha = z[0];
        x[ix::LAT] = c.latitude_rad;
        x[ix::LON] = c.longitude_rad;
        x[ix::ALT] = c.altitude_m;
        x[ix::U] = c.airspeed_mps * libm::cos(alpha);
        x[ix::W] = c.airspeed_mps * libm::sin(alpha);
        let q = quaternion_from_euler(0.0, alpha, c.heading_rad);
        x[ix::Q0..=ix::Q3].copy_from_slice(&q);
        let radius = EARTH_RADIUS_M + c.altitude_m;
        let (sh, ch) = libm::sincos(c.heading_rad);
        let (slat, clat) = libm::sincos(c.latitude_rad);
        let lat_dot = c.airspeed_mps * ch / radius;
        let lon_dot = c.airspeed_mps * sh / (radius * clat.max(1e-9));
        let omega_en = [lon_dot * clat, -lat_dot, -lon_dot * slat];
        let m = dcm_body_to_ned(q);
        for k in 0..3 {
            x[ix::P + k] = m[0][k] * omega_en[0] + m[1][k] * omega_en[1] + m[2][k] * omega_en[2];
        }
        x[ix::ETA..ix::ETA + MODE_COUNT].copy_from_slice(&z[3..3 + MODE_COUNT]);
        x
    }

    fn residual(&self, z: &[f64; UNKNOWNS]) -> ([f64; UNKNOWNS], super::dynamics::Frozen) {
        let x = self.state(z);
        let u = self.inputs(z);
        let frozen = self.model.freeze(
            &self.atmosphere,
            &x,
            [0.0; 3],
            [0.0; 3],
            &u,
            &[1.0; INPUT_COUNT],
            [false; 4],
        );
        let loads = self.model.loads(&frozen, &u);
        let (dx, _) = self.model.derivative(&frozen, &loads, &x);
        let mut r = [0.0; UNKNOWNS];
        r[0] = dx[ix::U];
        r[1] = dx[ix::W];
        r[2] = dx[ix::Q] * 100.0;
        r[3..3 + MODE_COUNT].copy_from_slice(&dx[ix::ETA_DOT..ix::ETA_DOT + MODE_COUNT]);
        (r, frozen)
    }
}

fn max_abs(r: &[f64]) -> f64 {
    r.iter().fold(0.0, |m, v| m.max(v.abs()))
}

impl Trim {
    /// Trim `aircraft` at `conditions`.
    pub fn solve(aircraft: &AircraftData, conditions: &TrimConditions) -> Result<Trim, TrimError> {
        let c = conditions;
        let finite = [
            c.altitude_m,
            c.airspeed_mps,
            c.weight_kg,
            c.flaps_deg,
            c.temperature_offset_k,
            c.latitude_rad,
            c.longitude_rad,
            c.heading_rad,
        ];
        if finite.iter().any(|v| !v.is_finite()) {
            return Err(TrimError::Invalid("every value must be a finite number"));
        }
        if c.airspeed_mps <= 0.0 {
            return Err(TrimError::Invalid("airspeed must be positive"));
        }
        if c.altitude_m < -500.0 {
            return Err(TrimError::Invalid("altitude below −500 m"));
        }
        if c.latitude_rad.abs() > 1.4 {
            return Err(TrimError::Invalid(
                "latitude beyond ±80° (the navigation is singular at the poles)",
            ));
        }
        let limits = aircraft.limits;
        if c.altitude_m > limits.max_altitude_m {
            return Err(TrimError::AboveCeiling {
                altitude_m: c.altitude_m,
                ceiling_m: limits.max_altitude_m,
            });
        }
        let (lo, hi) = aircraft.mass_range_kg();
        let (min_kg, max_kg) = (0.9 * lo, 1.1 * hi);
        if !(min_kg..=max_kg).contains(&c.weight_kg) {
            return Err(TrimError::WeightOutOfRange {
                weight_kg: c.weight_kg,
                min_kg,
                max_kg,
            });
        }
        let max_flaps = aircraft.max_flaps_deg();
        if !(0.0..=max_flaps).contains(&c.flaps_deg) {
            return Err(TrimError::FlapsOutOfRange {
                flaps_deg: c.flaps_deg,
                max_deg: max_flaps,
            });
        }
        let atmosphere = Atmosphere {
            temperature_offset_k: c.temperature_offset_k,
        };
        let air = atmosphere.air(geopotential_m(c.altitude_m));
        // An offset that cools the air to 0 K or below leaves no air to fly in (and a NaN
        // speed of sound that the solver would take 0 iterations to fail on).
        if !(air.temperature_k > 0.0 && air.density_kgpm3.is_finite() && air.density_kgpm3 > 0.0) {
            return Err(TrimError::NoAir {
                temperature_k: air.temperature_k,
                temperature_offset_k: c.temperature_offset_k,
            });
        }
        let mach = c.airspeed_mps / air.speed_of_sound_mps;
        if mach > limits.max_operating_mach {
            return Err(TrimError::Overspeed {
                mach,
                max_mach: limits.max_operating_mach,
            });
        }
        let aero = aircraft.aero_at(mach, c.flaps_deg);
        let flap_fraction = if max_flaps > 0.0 {
            c.flaps_deg / max_flaps
        } else {
            0.0
        };
        let alpha_max = limits.alpha_max_clean_rad
            + (limits.alpha_max_flaps_rad - limits.alpha_max_clean_rad) * flap_fraction;
        let weight_n = c.weight_kg * super::atmosphere::G0_MPS2;
        let qs = 0.5
            * air.density_kgpm3
            * c.airspeed_mps
            * c.airspeed_mps
            * aircraft.geometry.wing_area_m2;
        let cl_needed = weight_n / qs;
        let cl_max = aero.cl0 + aero.cl_alpha * alpha_max;
        let too_slow = || TrimError::TooSlow {
            airspeed_mps: c.airspeed_mps,
            min_airspeed_mps: libm::sqrt(
                2.0 * weight_n
                    / (air.density_kgpm3 * aircraft.geometry.wing_area_m2 * cl_max.max(1e-3)),
            ),
            alpha_max_deg: alpha_max.to_degrees(),
        };
        if cl_needed > cl_max {
            return Err(too_slow());
        }
        let problem = Problem {
            model: Model::new(aircraft, c.weight_kg, c.flaps_deg),
            atmosphere,
            c,
        };
        let mut z = [0.0; UNKNOWNS];
        z[0] = (cl_needed - aero.cl0) / aero.cl_alpha;
        z[2] = 0.5;
        let steps = [1e-6, 1e-6, 1e-6, 1e-6, 1e-6, 1e-6, 1e-6];
        let mut iterations = 0;
        let (mut r, _) = problem.residual(&z);
        while iterations < MAX_ITERATIONS {
            if max_abs(&r) < 1e-9 {
                break;
            }
            iterations += 1;
            let mut jac = SMatrix::<f64, UNKNOWNS, UNKNOWNS>::zeros();
            for j in 0..UNKNOWNS {
                let mut zp = z;
                zp[j] += steps[j];
                let (rp, _) = problem.residual(&zp);
                for i in 0..UNKNOWNS {
                    jac[(i, j)] = (rp[i] - r[i]) / steps[j];
                }
            }
            let rhs = SVector::<f64, UNKNOWNS>::from_column_slice(&r);
            let Some(delta) = jac.lu().solve(&rhs) else {
                return Err(TrimError::NotConverged {
                    iterations,
                    residual: max_abs(&r),
                });
            };
            // Bound each step so a poor first guess cannot throw the solution out of the
            // model's range.
            let bounds = [0.05, 0.05, 0.3, 1.0, 1.0, 0.1, 1.0];
            let scale = delta.iter().zip(bounds.iter()).fold(1.0_f64, |s, (d, b)| {
                if d.abs() > *b {
                    s.min(b / d.abs())
                } else {
                    s
                }
            });
            for j in 0..UNKNOWNS {
                z[j] -= scale * delta[j];
            }
            r = problem.residual(&z).0;
        }
        let residual = max_abs(&r);
        if residual >= 1e-9 || z.iter().any(|v| !v.is_finite()) {
            return Err(TrimError::NotConverged {
                iterations,
                residual,
            });
        }
        if z[0] > alpha_max {
            return Err(too_slow());
        }
        if z[2] > 1.0 {
            return Err(TrimError::InsufficientThrust { throttle: z[2] });
        }
        if z[2] < 0.0 {
            return Err(TrimError::BelowIdle { throttle: z[2] });
        }
        let spec = Input::Stabilizer.actuator();
        if z[1] < f64::from(spec.min) || z[1] > f64::from(spec.max) {
            return Err(TrimError::StabilizerLimit {
                stabilizer_deg: z[1].to_degrees(),
            });
        }
        let (_, frozen) = problem.residual(&z);
        let x = problem.state(&z);
        let inputs = problem.inputs(&z);
        Ok(Trim {
            conditions: *c,
            alpha_rad: z[0],
            stabilizer_rad: z[1],
            elevator_rad: 0.0,
            throttle: z[2],
            inputs,
            eta: core::array::from_fn(|k| z[3 + k]),
            body_rates_rad_s: [x[ix::P], x[ix::Q], x[ix::R]],
            mach,
            calibrated_airspeed_mps: calibrated_airspeed_mps(mach, air.pressure_pa),
            lift_coefficient: cl_needed,
            thrust_n: frozen.thrust.per_engine_n,
            iterations,
            residual,
        })
    }

    /// The integrator state of this trim (η̇ = 0).
    pub fn state_vector(&self) -> StateVector {
        let c = &self.conditions;
        let mut x = [0.0; STATE_COUNT];
        x[ix::LAT] = c.latitude_rad;
        x[ix::LON] = c.longitude_rad;
        x[ix::ALT] = c.altitude_m;
        x[ix::U] = c.airspeed_mps * libm::cos(self.alpha_rad);
        x[ix::W] = c.airspeed_mps * libm::sin(self.alpha_rad);
        x[ix::Q0..=ix::Q3].copy_from_slice(&quaternion_from_euler(
            0.0,
            self.alpha_rad,
            c.heading_rad,
        ));
        x[ix::P..=ix::R].copy_from_slice(&self.body_rates_rad_s);
        x[ix::ETA..ix::ETA + MODE_COUNT].copy_from_slice(&self.eta);
        x
    }
}

#[cfg(test)]
mod tests {
    use super::super::{Plant, PlantConfig};
    use super::*;

    #[test]
    fn the_scenario_default_weight_is_the_heaviest_tabulated_one() {
        let data = AircraftData::b747().expect("aircraft data");
        assert_eq!(data.mass_range_kg().1, DEFAULT_WEIGHT_KG);
    }

    #[test]
    fn cruise_and_approach_trim_to_plausible_747_values() {
        let data = AircraftData::b747().expect("data");
        // [HJ] condition 10: 40,000 ft, M 0.9, 636,636 lbf: α ≈ 2.4°, CL 0.52.
        let air = Atmosphere::STANDARD.air(geopotential_m(12_192.0));
        let cruise = Trim::solve(
            &data,
            &TrimConditions::new(12_192.0, 0.9 * air.speed_of_sound_mps),
        )
        .expect("trims");
        assert!(
            (cruise.lift_coefficient - 0.52).abs() < 0.02,
            "CL {}",
            cruise.lift_coefficient
        );
        assert!(
            (1.0..4.0).contains(&cruise.alpha_rad.to_degrees()),
            "α {}",
            cruise.alpha_rad.to_degrees()
        );
        assert!(
            (0.3..1.0).contains(&cruise.throttle),
            "throttle {}",
            cruise.throttle
        );
        assert!(cruise.residual < 1e-9);
        // [HJ] power approach data: sea level, 564,000 lbf, flaps 30, CL 1.11, which puts the
        // speed at √(2W/(ρ·S·CL)) = 85 m/s; α near 3° there.
        let mut approach = TrimConditions::new(0.0, 85.0);
        approach.weight_kg = 255_826.0;
        approach.flaps_deg = 30.0;
        let trim = Trim::solve(&data, &approach).expect("approach trims");
        assert!(
            (trim.lift_coefficient - 1.11).abs() < 0.05,
            "CL {}",
            trim.lift_coefficient
        );
        assert!(
            (1.0..6.0).contains(&trim.alpha_rad.to_degrees()),
            "α {}",
            trim.alpha_rad.to_degrees()
        );
    }

    #[test]
    fn untrimmable_conditions_say_why() {
        let data = AircraftData::b747().expect("data");
        assert!(matches!(
            Trim::solve(&data, &TrimConditions::new(3_000.0, 60.0)),
            Err(TrimError::TooSlow { .. })
        ));
        assert!(matches!(
            Trim::solve(&data, &TrimConditions::new(16_000.0, 250.0)),
            Err(TrimError::AboveCeiling { .. })
        ));
        assert!(matches!(
            Trim::solve(&data, &TrimConditions::new(10_000.0, 320.0)),
            Err(TrimError::Overspeed { .. })
        ));
        assert!(matches!(
            Trim::solve(&data, &TrimConditions::new(3_000.0, f64::NAN)),
            Err(TrimError::Invalid(_))
        ));
        // Heavy at the ceiling and a low Mach: more than the engines give.
        assert!(matches!(
            Trim::solve(&data, &TrimConditions::new(13_700.0, 195.0)),
            Err(TrimError::InsufficientThrust { .. } | TrimError::TooSlow { .. })
        ));
        let message = Trim::solve(&data, &TrimConditions::new(3_000.0, 60.0))
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default();
        assert!(message.contains("too slow"), "{message}");
    }

    #[test]
    fn a_trim_at_absolute_zero_says_there_is_no_air_not_that_it_did_not_converge() {
        let data = AircraftData::b747().expect("data");
        let mut conditions = TrimConditions::new(10_000.0, 240.0);
        conditions.temperature_offset_k = -273.15;
        let error = Trim::solve(&data, &conditions).expect_err("no air");
        assert!(matches!(error, TrimError::NoAir { .. }), "{error}");
        let message = error.to_string();
        assert!(message.contains("no air to fly in"), "{message}");
        assert!(!message.contains("converge"), "{message}");
    }

    #[test]
    fn a_trimmed_aircraft_stays_level_for_a_minute_with_controls_fixed() {
        let conditions = TrimConditions::new(10_000.0, 240.0);
        let config = PlantConfig::trimmed(&conditions, 5).expect("trims");
        let trim = config.initial;
        let mut plant = Plant::new(config).expect("plant");
        let commands = trim.inputs;
        plant.advance(60.0, &commands);
        let s = plant.state();
        assert!(
            (s.altitude_m - 10_000.0).abs() < 5.0,
            "altitude {}",
            s.altitude_m
        );
        assert!(
            (s.true_airspeed_mps - 240.0).abs() < 0.5,
            "speed {}",
            s.true_airspeed_mps
        );
        assert!(
            (s.euler_rad[1] - trim.alpha_rad).abs() < 2e-3,
            "pitch {}",
            s.euler_rad[1]
        );
        assert!(s.euler_rad[0].abs() < 1e-6 && s.beta_rad.abs() < 1e-6);
    }
}
