//! Flight mechanics: the rigid body in six degrees of freedom with the elastic modes in mean
//! axes, and the fixed-step RK4 integrator that moves the state of [`super::state`].
//!
//! Owns the state derivative ẋ = f(x) and its integration:
//! - Body velocity (u, v, w) relative to the earth, which here is inertial:
//!   m·(v̇ + ω × v) = F_aero + F_thrust + m·g_b, gravity the constant g0 = 9.80665 m/s² along
//!   the local vertical (its 0.3 % fall at 10 km is neglected).
//! - Body rates: J·ω̇ = M − ω × J·ω with J = [[Ixx, 0, −Ixz], [0, Iyy, 0], [−Ixz, 0, Izz]].
//! - Elastic modes in mean axes (Waszak & Schmidt 1988): the rigid equations above are those of
//!   the mean axes, unchanged by the modes' inertia; each mode obeys
//!   η̈ + 2ζω·η̇ + ω²·η = Q/M_gen with the generalised force Q of the data file, and feeds
//!   back on the rigid body through its aerodynamic terms (CL_η, Cm_η, Cl_η).
//! - Position and attitude follow [`super::kinematics`]; the loads come from
//!   [`super::aero`] and [`super::engines`].
//!
//! Guarantees: deterministic to the bit (libm for every transcendental function, a fixed order
//! of operations); within one plant step the air data, coefficient tables and thrust are held at
//! their values at the step's start ([`Frozen`]: they change by parts in 10⁶ over 1 ms) and the
//! surface deflections vary linearly from start to end of the step.

use super::aero::{Aerodynamics, Airflow, AngleReference, Loads, SurfaceLoads};
use super::aircraft::{AeroPoint, AircraftData, SensorStation};
use super::atmosphere::{geopotential_m, Air, AirCache, Atmosphere, G0_MPS2};
use super::engines::{Engines, Thrust};
use super::kinematics::{cross, dcm_body_to_ned, mat_t_vec, navigation_rates, LatitudeCache};
use super::state::{ix, StateVector, MODE_COUNT, STATE_COUNT};
use fcc::inputs::INPUT_COUNT;

/// The structural constants of one elastic mode.
#[derive(Clone, Copy, Debug, PartialEq)]
struct ModeStructure {
    /// 2ζω (1/s).
    damping_rad_s: f64,
    /// ω² (1/s²).
    stiffness_rad2_s2: f64,
    /// 1/M_gen (1/kg).
    inv_mass: f64,
}

impl ModeStructure {
    /// η̈ under the generalised force `generalized_n` at `eta`, `eta_dot`.
    #[inline(always)]
    fn acceleration(&self, generalized_n: f64, eta: f64, eta_dot: f64) -> f64 {
        generalized_n * self.inv_mass - self.damping_rad_s * eta_dot - self.stiffness_rad2_s2 * eta
    }
}

/// Run constants of the flight mechanics: mass, inertia, modes, aerodynamics, engines.
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    /// Mass (kg).
    pub mass_kg: f64,
    ixx: f64,
    iyy: f64,
    izz: f64,
    ixz: f64,
    /// Reciprocals and products of the inertias, for the angular accelerations:
    /// 1/m, 1/Iyy, Izz/Γ, Ixz/Γ, Ixx/Γ with Γ = Ixx·Izz − Ixz².
    inv_mass: f64,
    inv_iyy: f64,
    izz_over_gamma: f64,
    ixz_over_gamma: f64,
    ixx_over_gamma: f64,
    flaps_deg: f64,
    modes: [ModeStructure; MODE_COUNT],
    aero: Aerodynamics,
    engines: Engines,
    /// Sensor station (body axes, m).
    pub sensor_station: SensorStation,
    /// Modal displacement and slopes at the sensor station: (displacement, pitch, roll).
    pub sensor_shapes: [[f64; 3]; MODE_COUNT],
    aircraft: AircraftData,
}

/// What a plant step holds constant: the air, the coefficients, the surface effects' Mach
/// bracket, thrust.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Frozen {
    /// Air at the aircraft.
    pub air: Air,
    /// Air velocity (steady wind + turbulence + gusts) along the body axes at the step's
    /// start (m/s).
    pub wind_body_mps: [f64; 3],
    /// The steady wind (north, east, down), turned into body axes at each RK4 stage, and the
    /// gust (turbulence and discrete gusts, body axes) over the step: at fraction f of it
    /// g₀ + f·(Δg + (1 − f)·b), linear as the surface deflections are, plus the parabola b
    /// that puts the discrete gusts' exact value at the midpoint (the turbulence's samples
    /// have none between them: b is zero without a discrete gust).
    wind_ned_mps: [f64; 3],
    gust_start_mps: [f64; 3],
    gust_change_mps: [f64; 3],
    gust_bend_mps: [f64; 3],
    /// Coefficients at this step's Mach.
    pub aero: AeroPoint,
    /// The Mach table's bracket and fraction at this step's Mach (for the surface effects).
    mach_bracket: usize,
    mach_fraction: f64,
    /// ½·ρ·S (kg/m): the dynamic pressure times the wing area is this times V².
    half_rho_s_kgpm: f64,
    /// 1/a (s/m).
    inv_speed_of_sound_spm: f64,
    /// The engines' thrust and its loads.
    pub thrust: Thrust,
    /// Sine and cosine of the latitude at the step's start.
    sin_cos_lat: (f64, f64),
    /// The air near the last altitude and the trigonometry near the last latitude, kept from
    /// step to step (each gives its function's value to rounding, whatever came before).
    air_cache: AirCache,
    latitude_cache: LatitudeCache,
}

impl Frozen {
    /// The air of `atmosphere` at geometric altitude `altitude_m`, by this step's cache (the
    /// same as `atmosphere.air(geopotential_m(altitude_m))` to rounding).
    pub fn air_at(&self, atmosphere: &Atmosphere, altitude_m: f64) -> Air {
        self.air_cache.peek(atmosphere, geopotential_m(altitude_m))
    }

    /// The fraction of this step's Mach within its bracket of the Mach table.
    pub fn mach_fraction(&self) -> f64 {
        self.mach_fraction
    }

    /// The gust (body axes, m/s) at the step's end; without it the step's start gust holds.
    pub fn set_gust_at_end(&mut self, gust_body_mps: [f64; 3]) {
        self.gust_change_mps = core::array::from_fn(|k| gust_body_mps[k] - self.gust_start_mps[k]);
    }

    /// The discrete gusts' departure at the step's midpoint from the mean of their values at
    /// its start and end (body axes, m/s): the step's gust then takes their exact value there,
    /// where RK4's middle stages read it.
    pub fn set_gust_midpoint_departure(&mut self, departure_mps: [f64; 3]) {
        self.gust_bend_mps = departure_mps.map(|d| 4.0 * d);
    }

    /// The air's velocity along the body axes of attitude `c_nb` at fraction `fraction` of the
    /// step (m/s).
    #[inline(always)]
    fn air_body_mps(&self, c_nb: &[[f64; 3]; 3], fraction: f64) -> [f64; 3] {
        let steady = mat_t_vec(c_nb, self.wind_ned_mps);
        core::array::from_fn(|k| {
            steady[k]
                + self.gust_start_mps[k]
                + fraction * (self.gust_change_mps[k] + (1.0 - fraction) * self.gust_bend_mps[k])
        })
    }
}

/// Quantities computed with the state derivative, for sensors and the state report.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Aux {
    /// True airspeed (m/s).
    pub airspeed_mps: f64,
    /// Angle of attack (rad).
    pub alpha_rad: f64,
    /// Sideslip (rad).
    pub beta_rad: f64,
    /// Mach number.
    pub mach: f64,
    /// Dynamic pressure (Pa).
    pub qbar_pa: f64,
    /// Specific force at the centre of gravity (non-gravitational acceleration, m/s²).
    pub specific_force_mps2: [f64; 3],
    /// Angular acceleration (rad/s²).
    pub omega_dot_rad_s2: [f64; 3],
    /// Modal accelerations.
    pub eta_ddot: [f64; MODE_COUNT],
    /// Velocity over the earth, north, east, down (m/s).
    pub velocity_ned_mps: [f64; 3],
}

impl Model {
    /// The flight mechanics of `aircraft` at `mass_kg` with flaps at `flaps_deg`.
    ///
    /// The aircraft data must have been checked ([`AircraftData::check`]); modes beyond the
    /// first [`MODE_COUNT`] are ignored and missing ones are absent (zero).
    pub fn new(aircraft: &AircraftData, mass_kg: f64, flaps_deg: f64) -> Self {
        let m = aircraft.mass_at(mass_kg);
        let mut modes = [ModeStructure {
            damping_rad_s: 0.0,
            stiffness_rad2_s2: 1.0,
            inv_mass: 0.0,
        }; MODE_COUNT];
        let mut sensor_shapes = [[0.0; 3]; MODE_COUNT];
        for (k, mode) in aircraft.mode.iter().take(MODE_COUNT).enumerate() {
            let omega = 2.0 * core::f64::consts::PI * mode.frequency_hz;
            modes[k] = ModeStructure {
                damping_rad_s: 2.0 * mode.damping_ratio * omega,
                stiffness_rad2_s2: omega * omega,
                inv_mass: 1.0 / mode.generalized_mass_kg,
            };
            sensor_shapes[k] = [
                mode.sensor_displacement,
                mode.sensor_pitch_slope,
                mode.sensor_roll_slope,
            ];
        }
        let gamma = m.ixx_kgm2 * m.izz_kgm2 - m.ixz_kgm2 * m.ixz_kgm2;
        Self {
            mass_kg,
            ixx: m.ixx_kgm2,
            iyy: m.iyy_kgm2,
            izz: m.izz_kgm2,
            ixz: m.ixz_kgm2,
            inv_mass: 1.0 / mass_kg,
            inv_iyy: 1.0 / m.iyy_kgm2,
            izz_over_gamma: m.izz_kgm2 / gamma,
            ixz_over_gamma: m.ixz_kgm2 / gamma,
            ixx_over_gamma: m.ixx_kgm2 / gamma,
            flaps_deg,
            modes,
            aero: Aerodynamics::new(aircraft, flaps_deg),
            engines: Engines::new(aircraft),
            sensor_station: aircraft.sensor_station,
            sensor_shapes,
            aircraft: aircraft.clone(),
        }
    }

    /// Flap angle (deg).
    pub fn flaps_deg(&self) -> f64 {
        self.flaps_deg
    }

    /// The aircraft data the model was built from.
    pub fn aircraft(&self) -> &AircraftData {
        &self.aircraft
    }

    /// Inertia (Ixx, Iyy, Izz, Ixz) in kg·m².
    pub fn inertia_kgm2(&self) -> [f64; 4] {
        [self.ixx, self.iyy, self.izz, self.ixz]
    }

    /// The engines.
    pub fn engines(&self) -> &Engines {
        &self.engines
    }

    /// Hold the air, coefficients, surface effects and thrust for a step starting at `x`.
    #[allow(clippy::too_many_arguments)]
    pub fn freeze(
        &self,
        atmosphere: &Atmosphere,
        x: &StateVector,
        wind_ned_mps: [f64; 3],
        gust_body_mps: [f64; 3],
        positions: &[f64; INPUT_COUNT],
        efficiency: &[f64; INPUT_COUNT],
        flamed_out: [bool; 4],
    ) -> Frozen {
        let mut frozen = Frozen::default();
        self.freeze_mut(
            &mut frozen,
            atmosphere,
            x,
            wind_ned_mps,
            gust_body_mps,
            positions,
            efficiency,
            flamed_out,
        );
        frozen
    }

    /// [`freeze`](Self::freeze) into `frozen`, in place: the plant's step reuses one.
    #[allow(clippy::too_many_arguments)]
    pub fn freeze_mut(
        &self,
        frozen: &mut Frozen,
        atmosphere: &Atmosphere,
        x: &StateVector,
        wind_ned_mps: [f64; 3],
        gust_body_mps: [f64; 3],
        positions: &[f64; INPUT_COUNT],
        efficiency: &[f64; INPUT_COUNT],
        flamed_out: [bool; 4],
    ) {
        let air = frozen.air_cache.air(atmosphere, geopotential_m(x[ix::ALT]));
        let c_nb = dcm_body_to_ned([x[ix::Q0], x[ix::Q1], x[ix::Q2], x[ix::Q3]]);
        let wind_b = mat_t_vec(&c_nb, wind_ned_mps);
        let wind_body_mps = [
            wind_b[0] + gust_body_mps[0],
            wind_b[1] + gust_body_mps[1],
            wind_b[2] + gust_body_mps[2],
        ];
        let (ua, va, wa) = (
            x[ix::U] - wind_body_mps[0],
            x[ix::V] - wind_body_mps[1],
            x[ix::W] - wind_body_mps[2],
        );
        let v = libm::sqrt(ua * ua + va * va + wa * wa);
        let inv_speed_of_sound = 1.0 / air.speed_of_sound_mps;
        let mach = v * inv_speed_of_sound;
        let qbar = 0.5 * air.density_kgpm3 * v * v;
        (frozen.mach_bracket, frozen.mach_fraction) =
            self.aero.coefficients_at(mach, &mut frozen.aero);
        frozen.thrust = self.engines.thrust(
            positions,
            efficiency,
            flamed_out,
            mach,
            air.density_kgpm3,
            qbar,
        );
        frozen.air = air;
        frozen.wind_body_mps = wind_body_mps;
        frozen.wind_ned_mps = wind_ned_mps;
        frozen.gust_start_mps = gust_body_mps;
        frozen.gust_change_mps = [0.0; 3];
        frozen.gust_bend_mps = [0.0; 3];
        frozen.half_rho_s_kgpm = self.aero.half_rho_s_kgpm(air.density_kgpm3);
        frozen.inv_speed_of_sound_spm = inv_speed_of_sound;
        frozen.sin_cos_lat = frozen.latitude_cache.sin_cos(x[ix::LAT]);
    }

    /// Surface loads of the effective deflections `effective` (rad).
    pub fn loads(&self, frozen: &Frozen, effective: &[f64; INPUT_COUNT]) -> Loads {
        self.surface_loads(frozen, effective)
            .at(frozen.mach_fraction)
    }

    /// The surface loads of `effective` in this step's Mach bracket, reusable at another
    /// fraction of it (see [`SurfaceLoads`]).
    pub fn surface_loads(&self, frozen: &Frozen, effective: &[f64; INPUT_COUNT]) -> SurfaceLoads {
        let mut out = SurfaceLoads::default();
        self.surface_loads_into(frozen, effective, &mut out);
        out
    }

    /// The loads of `effective` now: from `previous` when it holds the same deflections in this
    /// step's bracket, else computed.
    pub fn loads_reusing(
        &self,
        frozen: &Frozen,
        effective: &[f64; INPUT_COUNT],
        previous: &SurfaceLoads,
    ) -> Loads {
        if previous.holds(frozen.mach_bracket, effective) {
            previous.at(frozen.mach_fraction)
        } else {
            self.loads(frozen, effective)
        }
    }

    /// [`surface_loads`](Self::surface_loads) into `out`, in place.
    pub fn surface_loads_into(
        &self,
        frozen: &Frozen,
        effective: &[f64; INPUT_COUNT],
        out: &mut SurfaceLoads,
    ) {
        self.aero
            .surface_loads_in(frozen.mach_bracket, effective, out);
    }

    /// The state derivative ẋ at `x` with surface loads `loads`.
    pub fn derivative(
        &self,
        frozen: &Frozen,
        loads: &Loads,
        x: &StateVector,
    ) -> (StateVector, Aux) {
        self.derivative_in_step(frozen, loads, x, 0.0)
    }

    /// [`derivative`](Self::derivative) at fraction `fraction` of the step (0 its start, 1 its
    /// end) for the gust, with `loads` the surface loads there.
    pub fn derivative_in_step(
        &self,
        frozen: &Frozen,
        loads: &Loads,
        x: &StateVector,
        fraction: f64,
    ) -> (StateVector, Aux) {
        let mut dx = [0.0; STATE_COUNT];
        let (aux, _) = self.derivative_mut(frozen, loads, x, &mut dx, None, fraction);
        (dx, aux)
    }

    /// [`derivative_in_step`](Self::derivative_in_step) into `dx`. Inlined into each RK4
    /// stage, so the stages whose [`Aux`] is unused do not compute it. Without `reference`, α
    /// and β come from `atan2` and `asin`, and the returned reference lets a later stage of the
    /// same step find them as a small turn from these (the same angles to rounding).
    #[inline(always)]
    fn derivative_mut(
        &self,
        frozen: &Frozen,
        loads: &Loads,
        x: &StateVector,
        dx: &mut StateVector,
        reference: Option<&AngleReference>,
        fraction: f64,
    ) -> (Aux, AngleReference) {
        let q = [x[ix::Q0], x[ix::Q1], x[ix::Q2], x[ix::Q3]];
        let c_nb = dcm_body_to_ned(q);
        let vel = [x[ix::U], x[ix::V], x[ix::W]];
        let omega = [x[ix::P], x[ix::Q], x[ix::R]];
        let eta: [f64; MODE_COUNT] = core::array::from_fn(|k| x[ix::ETA + k]);
        let eta_dot: [f64; MODE_COUNT] = core::array::from_fn(|k| x[ix::ETA_DOT + k]);

        let flow = Airflow::new(vel, frozen.air_body_mps(&c_nb, fraction), reference);
        let (a, thrust) = (&frozen.aero, &frozen.thrust);
        let forces = self.aero.forces(
            a,
            loads,
            &flow,
            frozen.half_rho_s_kgpm,
            omega,
            &eta,
            &eta_dot,
        );
        let inv_m = self.inv_mass;
        let specific_force = [
            (forces.force_n[0] + thrust.force_n) * inv_m,
            forces.force_n[1] * inv_m,
            forces.force_n[2] * inv_m,
        ];
        let vel_dot = translational_acceleration(&c_nb, specific_force, omega, vel);
        let aero_moment = self
            .aero
            .moments(a, loads, &flow, &forces, flow.alpha_rate(vel_dot));
        let moment: [f64; 3] = core::array::from_fn(|k| aero_moment[k] + thrust.moment_nm[k]);
        let omega_dot = self.angular_acceleration(moment, omega);
        let nav = navigation_rates(&c_nb, q, vel, omega, x[ix::ALT], frozen.sin_cos_lat);
        let eta_ddot: [f64; MODE_COUNT] = core::array::from_fn(|k| {
            let generalized = forces.modal_n[k] + thrust.modal_n[k];
            self.modes[k].acceleration(generalized, eta[k], eta_dot[k])
        });

        dx[ix::LAT] = nav.latitude_rad_s;
        dx[ix::LON] = nav.longitude_rad_s;
        dx[ix::ALT] = nav.altitude_mps;
        dx[ix::U..=ix::W].copy_from_slice(&vel_dot);
        dx[ix::Q0..=ix::Q3].copy_from_slice(&nav.quaternion_rate);
        dx[ix::P..=ix::R].copy_from_slice(&omega_dot);
        dx[ix::ETA..ix::ETA + MODE_COUNT].copy_from_slice(&eta_dot);
        dx[ix::ETA_DOT..ix::ETA_DOT + MODE_COUNT].copy_from_slice(&eta_ddot);
        let aux = Aux {
            airspeed_mps: flow.v,
            alpha_rad: flow.alpha,
            beta_rad: flow.beta,
            mach: flow.v * frozen.inv_speed_of_sound_spm,
            qbar_pa: 0.5 * frozen.air.density_kgpm3 * flow.v2,
            specific_force_mps2: specific_force,
            omega_dot_rad_s2: omega_dot,
            eta_ddot,
            velocity_ned_mps: nav.velocity_ned_mps,
        };
        (aux, flow.reference())
    }

    /// ω̇ = J⁻¹·(M − ω × J·ω) under the moment `moment` (N·m) at body rates `omega`.
    #[inline(always)]
    fn angular_acceleration(&self, moment: [f64; 3], omega: [f64; 3]) -> [f64; 3] {
        let j_omega = [
            self.ixx * omega[0] - self.ixz * omega[2],
            self.iyy * omega[1],
            -self.ixz * omega[0] + self.izz * omega[2],
        ];
        let gyro = cross(omega, j_omega);
        let lm = moment[0] - gyro[0];
        let mm = moment[1] - gyro[1];
        let nm = moment[2] - gyro[2];
        [
            self.izz_over_gamma * lm + self.ixz_over_gamma * nm,
            mm * self.inv_iyy,
            self.ixz_over_gamma * lm + self.ixx_over_gamma * nm,
        ]
    }

    /// One classical RK4 step of `h_s` from `x`, with surface loads `start` at the step's start
    /// and `end` at its end (linear between). Returns the new state (quaternion renormalised)
    /// and the quantities of the derivative at the start.
    pub fn rk4(
        &self,
        frozen: &Frozen,
        start: &Loads,
        end: &Loads,
        x: &StateVector,
        h_s: f64,
    ) -> (StateVector, Aux) {
        let mut out = *x;
        let aux = self.rk4_mut(frozen, start, end, &mut out, h_s);
        (out, aux)
    }

    /// [`rk4`](Self::rk4) in place on `x`.
    pub fn rk4_mut(
        &self,
        frozen: &Frozen,
        start: &Loads,
        end: &Loads,
        x: &mut StateVector,
        h_s: f64,
    ) -> Aux {
        let mid = Loads::mid(start, end);
        let half = 0.5 * h_s;
        let mut k1 = [0.0; STATE_COUNT];
        let mut k2 = [0.0; STATE_COUNT];
        let mut k3 = [0.0; STATE_COUNT];
        let mut k4 = [0.0; STATE_COUNT];
        let (aux, angles) = self.derivative_mut(frozen, start, x, &mut k1, None, 0.0);
        let stage: StateVector = core::array::from_fn(|i| x[i] + half * k1[i]);
        self.derivative_mut(frozen, &mid, &stage, &mut k2, Some(&angles), 0.5);
        let stage: StateVector = core::array::from_fn(|i| x[i] + half * k2[i]);
        self.derivative_mut(frozen, &mid, &stage, &mut k3, Some(&angles), 0.5);
        let stage: StateVector = core::array::from_fn(|i| x[i] + h_s * k3[i]);
        self.derivative_mut(frozen, end, &stage, &mut k4, Some(&angles), 1.0);
        let sixth = h_s / 6.0;
        for i in 0..STATE_COUNT {
            x[i] += sixth * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        let norm = libm::sqrt(
            x[ix::Q0] * x[ix::Q0]
                + x[ix::Q1] * x[ix::Q1]
                + x[ix::Q2] * x[ix::Q2]
                + x[ix::Q3] * x[ix::Q3],
        );
        let inv_norm = 1.0 / norm;
        for component in &mut x[ix::Q0..=ix::Q3] {
            *component *= inv_norm;
        }
        aux
    }
}

/// v̇ = f + g_b − ω × v: the body's acceleration under the specific force
/// `specific_force` (m/s²) with gravity along the NED vertical of `c_nb`, at body rates
/// `omega` and velocity `vel`.
#[inline(always)]
fn translational_acceleration(
    c_nb: &[[f64; 3]; 3],
    specific_force: [f64; 3],
    omega: [f64; 3],
    vel: [f64; 3],
) -> [f64; 3] {
    let g_b = [
        c_nb[2][0] * G0_MPS2,
        c_nb[2][1] * G0_MPS2,
        c_nb[2][2] * G0_MPS2,
    ];
    let wxv = cross(omega, vel);
    [
        specific_force[0] + g_b[0] - wxv[0],
        specific_force[1] + g_b[1] - wxv[1],
        specific_force[2] + g_b[2] - wxv[2],
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plant::kinematics::{euler_from_quaternion, mat_vec, quaternion_from_euler};

    /// A model without aerodynamics or thrust: every coefficient and the dynamic pressure zero
    /// (density zero), so only gravity and inertia act.
    fn vacuum() -> (Model, Frozen) {
        let data = AircraftData::b747().expect("data");
        let model = Model::new(&data, 288_773.0, 0.0);
        let air = Air {
            temperature_k: 216.65,
            pressure_pa: 0.0,
            density_kgpm3: 0.0,
            speed_of_sound_mps: 295.0,
        };
        let frozen = Frozen {
            air,
            inv_speed_of_sound_spm: 1.0 / air.speed_of_sound_mps,
            sin_cos_lat: (0.0, 1.0),
            ..Frozen::default()
        };
        (model, frozen)
    }

    fn initial(euler: [f64; 3], omega: [f64; 3], vel: [f64; 3]) -> StateVector {
        let mut x = [0.0; STATE_COUNT];
        x[ix::ALT] = 10_000.0;
        x[ix::U..=ix::W].copy_from_slice(&vel);
        x[ix::Q0..=ix::Q3].copy_from_slice(&quaternion_from_euler(euler[0], euler[1], euler[2]));
        x[ix::P..=ix::R].copy_from_slice(&omega);
        x
    }

    #[test]
    fn torque_free_body_with_ixz_conserves_momentum_and_energy() {
        // Euler's equations without torque (any rigid body, e.g. Goldstein ch. 5): |J·ω| and
        // ½·ωᵀJω are constant. Ixz couples roll and yaw, so p, q, r all vary.
        let (model, frozen) = vacuum();
        let loads = Loads::default();
        let mut x = initial([0.1, 0.2, 0.3], [0.3, -0.2, 0.4], [0.0; 3]);
        let [ixx, iyy, izz, ixz] = model.inertia_kgm2();
        let invariants = |x: &StateVector| {
            let (p, q, r) = (x[ix::P], x[ix::Q], x[ix::R]);
            let h = [ixx * p - ixz * r, iyy * q, -ixz * p + izz * r];
            let h2 = h[0] * h[0] + h[1] * h[1] + h[2] * h[2];
            let energy = 0.5 * (p * h[0] + q * h[1] + r * h[2]);
            // The momentum vector in NED (inertial here: v = 0, no transport rate).
            let c = dcm_body_to_ned([x[ix::Q0], x[ix::Q1], x[ix::Q2], x[ix::Q3]]);
            (libm::sqrt(h2), energy, mat_vec(&c, h))
        };
        let (h0, e0, hn0) = invariants(&x);
        let p0 = x[ix::P];
        for _ in 0..20_000 {
            x = model.rk4(&frozen, &loads, &loads, &x, 0.001).0;
        }
        let (h1, e1, hn1) = invariants(&x);
        assert!(((h1 - h0) / h0).abs() < 1e-10, "momentum {h0} → {h1}");
        assert!(((e1 - e0) / e0).abs() < 1e-10, "energy {e0} → {e1}");
        for k in 0..3 {
            assert!(
                (hn1[k] - hn0[k]).abs() / h0 < 1e-8,
                "inertial momentum axis {k}"
            );
        }
        assert!((x[ix::P] - p0).abs() > 0.01, "the motion is not trivial");
    }

    #[test]
    fn free_fall_drops_half_g_t_squared() {
        // Gravity only, from rest: z = ½·g0·t² (Galileo), 10 s → 490.3325 m.
        let (model, frozen) = vacuum();
        let loads = Loads::default();
        let mut x = initial([0.0, 0.3, 1.0], [0.0; 3], [0.0; 3]);
        let h0 = x[ix::ALT];
        for _ in 0..10_000 {
            x = model.rk4(&frozen, &loads, &loads, &x, 0.001).0;
        }
        let drop = h0 - x[ix::ALT];
        assert!(
            (drop - 0.5 * G0_MPS2 * 100.0).abs() < 1e-6,
            "dropped {drop} m"
        );
        // Attitude is untouched by gravity.
        let e = euler_from_quaternion([x[ix::Q0], x[ix::Q1], x[ix::Q2], x[ix::Q3]]);
        assert!((e[1] - 0.3).abs() < 1e-12 && (e[2] - 1.0).abs() < 1e-12);
    }

    #[test]
    fn elastic_modes_ring_at_their_frequency_and_damping() {
        // Free response of η̈ + 2ζω·η̇ + ω²·η = 0 (no air): damped period 2π/(ω·√(1 − ζ²)),
        // logarithmic decrement per cycle 2πζ/√(1 − ζ²).
        let (model, frozen) = vacuum();
        let data = AircraftData::b747().expect("data");
        let loads = Loads::default();
        for (k, mode) in data.mode.iter().enumerate() {
            let mut x = initial([0.0; 3], [0.0; 3], [0.0; 3]);
            x[ix::ETA + k] = 0.1;
            let h = 0.0005;
            let mut peaks: Vec<(f64, f64)> = Vec::new();
            let (mut prev2, mut prev1) = (f64::NAN, x[ix::ETA + k]);
            for n in 1..40_000 {
                x = model.rk4(&frozen, &loads, &loads, &x, h).0;
                let now = x[ix::ETA + k];
                if prev1 > prev2 && prev1 >= now {
                    // Parabolic peak through the three samples.
                    let denom = prev2 - 2.0 * prev1 + now;
                    let shift = if denom != 0.0 {
                        0.5 * (prev2 - now) / denom
                    } else {
                        0.0
                    };
                    let t = (n as f64 - 1.0 + shift) * h;
                    let value = prev1 - 0.25 * (prev2 - now) * shift;
                    peaks.push((t, value));
                }
                prev2 = prev1;
                prev1 = now;
            }
            assert!(peaks.len() > 6, "{}: {} peaks", mode.name, peaks.len());
            let cycles = (peaks.len() - 1) as f64;
            let (t0, a0) = peaks[0];
            let (tn, an) = peaks[peaks.len() - 1];
            let period = (tn - t0) / cycles;
            let zeta = mode.damping_ratio;
            let omega = 2.0 * core::f64::consts::PI * mode.frequency_hz;
            let expected_period =
                2.0 * core::f64::consts::PI / (omega * libm::sqrt(1.0 - zeta * zeta));
            assert!(
                (period / expected_period - 1.0).abs() < 1e-4,
                "{}: period {period}",
                mode.name
            );
            let decrement = libm::log(a0 / an) / cycles;
            let zeta_measured =
                decrement / libm::sqrt(4.0 * core::f64::consts::PI.powi(2) + decrement * decrement);
            assert!(
                (zeta_measured / zeta - 1.0).abs() < 1e-3,
                "{}: ζ {zeta_measured}",
                mode.name
            );
        }
    }
}
