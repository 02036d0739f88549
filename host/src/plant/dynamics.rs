//! Flight mechanics: the rigid body in six degrees of freedom with the elastic modes in mean
//! axes, its aerodynamic and propulsive loads, and the fixed-step RK4 integrator.
//!
//! Owns the state vector x = [lat, lon, h, u, v, w, q0..q3, p, q, r, η1..η4, η̇1..η̇4]:
//! - Position over a spherical, non-rotating earth of radius R_e = 6371 km: laṫ = v_N/(R_e + h),
//!   loṅ = v_E/((R_e + h)·cos lat), ḣ = −v_D; gravity is the constant g0 = 9.80665 m/s² along the
//!   local vertical (its 0.3 % fall at 10 km is neglected). The local-level (NED) frame turns at
//!   the transport rate ω_en = [loṅ·cos lat, −laṫ, −loṅ·sin lat], so the quaternion of body
//!   relative to NED follows q̇ = ½·q ⊗ (ω − C_bn·ω_en) and is renormalised after each step.
//! - Body velocity (u, v, w) relative to the earth, which here is inertial:
//!   m·(v̇ + ω × v) = F_aero + F_thrust + m·g_b.
//! - Body rates: J·ω̇ = M − ω × J·ω with J = [[Ixx, 0, −Ixz], [0, Iyy, 0], [−Ixz, 0, Izz]].
//! - Elastic modes in mean axes (Waszak & Schmidt 1988): the rigid equations above are those of
//!   the mean axes, unchanged by the modes' inertia; each mode obeys
//!   η̈ + 2ζω·η̇ + ω²·η = Q/M_gen with the generalised force Q of the data file, and feeds
//!   back on the rigid body through its aerodynamic terms (CL_η, Cm_η, Cl_η).
//!
//! Aerodynamics: lift and drag in stability axes, side force and moments in body axes, from the
//! coefficient tables interpolated at the current Mach and flap setting (see `aircraft`) plus the
//! sum over the 20 surfaces of each one's effect times its effective deflection. The α̇ term is
//! exact: the forces do not depend on α̇, so ẇ is known before the pitching moment is formed.
//!
//! Guarantees: deterministic to the bit (libm for every transcendental function, a fixed order
//! of operations); within one plant step the air data, coefficient tables and thrust are held at
//! their values at the step's start (they change by parts in 10⁶ over 1 ms) and the surface
//! deflections vary linearly from start to end of the step.

use super::aircraft::{AeroPoint, AircraftData, EngineData, ModeKind, SensorStation};
use super::atmosphere::{
    geopotential_m, Air, AirCache, Atmosphere, EARTH_RADIUS_M, G0_MPS2, RHO0_KGPM3,
};
use fcc::inputs::{Input, InputKind, INPUT_COUNT, SURFACE_COUNT};

/// Number of elastic modes the plant carries.
pub const MODE_COUNT: usize = 4;
/// Length of the state vector.
pub const STATE_COUNT: usize = 13 + 2 * MODE_COUNT;

/// Indices into the state vector.
#[allow(missing_docs)]
pub mod ix {
    pub const LAT: usize = 0;
    pub const LON: usize = 1;
    pub const ALT: usize = 2;
    pub const U: usize = 3;
    pub const V: usize = 4;
    pub const W: usize = 5;
    pub const Q0: usize = 6;
    pub const Q1: usize = 7;
    pub const Q2: usize = 8;
    pub const Q3: usize = 9;
    pub const P: usize = 10;
    pub const Q: usize = 11;
    pub const R: usize = 12;
    pub const ETA: usize = 13;
    pub const ETA_DOT: usize = 13 + super::MODE_COUNT;
}

/// The integrated state.
pub type StateVector = [f64; STATE_COUNT];

/// Number of load components a surface produces: CL, CD, CY, Cl, Cm, Cn, and one generalised
/// force coefficient per mode.
const LOAD_COUNT: usize = 6 + MODE_COUNT;

/// Sums of surface loads (coefficients) at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Loads([f64; LOAD_COUNT]);

impl Loads {
    fn mid(a: &Loads, b: &Loads) -> Loads {
        let mut out = [0.0; LOAD_COUNT];
        for (o, (x, y)) in out.iter_mut().zip(a.0.iter().zip(b.0.iter())) {
            *o = 0.5 * (x + y);
        }
        Loads(out)
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
struct ModeConstants {
    /// 2ζω (1/s).
    damping_rad_s: f64,
    /// ω² (1/s²).
    stiffness_rad2_s2: f64,
    inv_mass: f64,
    q_eta_dot: f64,
    q_alpha: f64,
    q_q: f64,
    q_p: f64,
    thrust_shape: [f64; 4],
    cl_eta: f64,
    cm_eta: f64,
    cll_eta: f64,
}

/// Run constants of the flight mechanics: geometry, mass, modes, engines.
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    s_m2: f64,
    b_m: f64,
    c_m: f64,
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
    modes: [ModeConstants; MODE_COUNT],
    /// The coefficients and surface effects at this flap setting, tabulated in Mach.
    mach_table: MachTable,
    /// Per surface: (group kind, station y, x arm, share, spoiler lift, spoiler drag) and the
    /// mode shapes φ_i at its station.
    surfaces: [SurfaceConstants; SURFACE_COUNT],
    engines: EngineData,
    /// Sensor station (body axes, m).
    pub sensor_station: SensorStation,
    /// Modal displacement and slopes at the sensor station: (displacement, pitch, roll).
    pub sensor_shapes: [[f64; 3]; MODE_COUNT],
    aircraft: AircraftData,
}

#[derive(Clone, Copy, Debug, PartialEq)]
struct SurfaceConstants {
    kind: InputKind,
    y_m: f64,
    x_arm_m: f64,
    share: f64,
    lift_per_rad: f64,
    drag_per_rad: f64,
    shape: [f64; MODE_COUNT],
}

/// Per-radian loads of each surface: one row of [`LOAD_COUNT`] coefficients per surface.
type Effects = [[f64; LOAD_COUNT]; SURFACE_COUNT];

/// One Mach breakpoint of the model's tables at its flap setting: the coefficients, the surface
/// effects they give, and the change of those effects to the next breakpoint.
#[derive(Clone, Debug, PartialEq)]
struct MachPoint {
    aero: AeroPoint,
    effects: Effects,
    effects_to_next: Effects,
}

/// The coefficient tables and surface effects at one flap setting, piecewise linear in Mach.
///
/// The data are linear in Mach between the breakpoints of each flap setting and linear in flap
/// angle between settings, so at a fixed flap angle they are piecewise linear in Mach with
/// breakpoints at the union of the two settings' Mach points: tabulating them there and
/// interpolating reproduces [`AircraftData::aero_at`] exactly (to rounding). The surface
/// effects are linear in the coefficients, so they interpolate the same way, and a step needs
/// no per-surface arithmetic.
#[derive(Clone, Debug, PartialEq)]
struct MachTable {
    points: Vec<MachPoint>,
}

impl MachTable {
    fn new(model: &Model, aircraft: &AircraftData, flaps_deg: f64) -> Self {
        let mut machs: Vec<f64> = aircraft
            .aero
            .iter()
            .flat_map(|c| c.point.iter().map(|p| p.mach))
            .collect();
        machs.sort_by(f64::total_cmp);
        machs.dedup();
        let mut points: Vec<MachPoint> = machs
            .iter()
            .map(|&mach| {
                let mut aero = aircraft.aero_at(mach, flaps_deg);
                aero.mach = mach;
                let effects = model.surface_effects(&aero);
                MachPoint {
                    aero,
                    effects,
                    effects_to_next: [[0.0; LOAD_COUNT]; SURFACE_COUNT],
                }
            })
            .collect();
        for k in 1..points.len() {
            let next = points[k].effects;
            let here = &mut points[k - 1];
            for (d, (a, b)) in here
                .effects_to_next
                .iter_mut()
                .zip(here.effects.iter().zip(next.iter()))
            {
                for (d, (a, b)) in d.iter_mut().zip(a.iter().zip(b.iter())) {
                    *d = b - a;
                }
            }
        }
        Self { points }
    }

    /// The coefficients at `mach` into `aero` (linear between breakpoints, ends held), and
    /// the bracket and fraction that give the surface effects there: effects_i + t·Δeffects_i.
    fn at(&self, mach: f64, aero: &mut AeroPoint) -> (usize, f64) {
        let n = self.points.len();
        let mut i = 0;
        while i + 2 < n && self.points[i + 1].aero.mach <= mach {
            i += 1;
        }
        let (Some(a), Some(b)) = (self.points.get(i), self.points.get(i + 1)) else {
            if let Some(a) = self.points.first() {
                *aero = a.aero;
            }
            return (0, 0.0);
        };
        let t = ((mach - a.aero.mach) / (b.aero.mach - a.aero.mach)).clamp(0.0, 1.0);
        *aero = AeroPoint::lerp(&a.aero, &b.aero, t);
        (i, t)
    }
}

/// The surface loads of one set of deflections δ within one Mach bracket i of the table, as
/// its two parts: L(t) = E_i·δ + t·ΔE_i·δ. A step's start loads are the last step's end loads
/// at the new Mach fraction t whenever the deflections and the bracket are unchanged, and
/// surfaces at zero (spoilers retracted) cost nothing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SurfaceLoads {
    /// The bracket; `usize::MAX` for none (the default holds no deflections).
    bracket: usize,
    deflections_rad: [f64; SURFACE_COUNT],
    at_point: [f64; LOAD_COUNT],
    to_next: [f64; LOAD_COUNT],
}

impl Default for SurfaceLoads {
    fn default() -> Self {
        Self {
            bracket: usize::MAX,
            deflections_rad: [0.0; SURFACE_COUNT],
            at_point: [0.0; LOAD_COUNT],
            to_next: [0.0; LOAD_COUNT],
        }
    }
}

impl SurfaceLoads {
    /// The loads at Mach fraction `t` of the bracket.
    pub fn at(&self, t: f64) -> Loads {
        Loads(core::array::from_fn(|k| {
            self.at_point[k] + t * self.to_next[k]
        }))
    }

    /// True when these are the loads of `effective` in `bracket`.
    fn holds(&self, bracket: usize, effective: &[f64; INPUT_COUNT]) -> bool {
        self.bracket == bracket && self.deflections_rad[..] == effective[..SURFACE_COUNT]
    }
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
    thrust_force_n: f64,
    thrust_moment_nm: [f64; 3],
    thrust_modal_n: [f64; MODE_COUNT],
    /// Thrust of each engine (N).
    pub thrust_n: [f64; 4],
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
}

/// Width of the latitude bands of [`LatitudeCache`]: 2⁻¹⁶ rad, about 97 m.
const LATITUDE_BAND_RAD: f64 = 1.0 / 65_536.0;

/// sin and cos of the latitude to rounding without a `sincos` per step: the pair at the lower
/// edge of the 2⁻¹⁶ rad band that holds the latitude, turned by the remainder d < 1.6·10⁻⁵ rad
/// with sin d = d − d³/6 and cos d = 1 − d²/2 (the terms left out are below 3·10⁻²¹).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct LatitudeCache {
    band_rad: Option<f64>,
    sin_cos: (f64, f64),
}

impl LatitudeCache {
    fn sin_cos(&mut self, latitude_rad: f64) -> (f64, f64) {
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

/// The air-relative direction at a step's first RK4 stage, from which the later stages find
/// α and β as small turns instead of by `atan2` and `asin`.
#[derive(Clone, Copy, Debug)]
struct AngleReference {
    ua: f64,
    wa: f64,
    va: f64,
    v_xz: f64,
    alpha: f64,
    beta: f64,
}

/// atan2(y, x) − atan2(y₀, x₀) for a direction (x, y) within 2⁻⁸ rad of (x₀, y₀): the atan of
/// t = (x₀·y − y₀·x)/(x₀·x + y₀·y) by its series to t⁷ (the terms left out are below 2⁻⁶⁴ of
/// t, under its rounding); `None` for a larger turn. Within a plant step α and β turn by
/// 10⁻⁴ rad or less.
#[inline(always)]
fn small_turn(x0: f64, y0: f64, x: f64, y: f64) -> Option<f64> {
    let num = x0 * y - y0 * x;
    let den = x0 * x + y0 * y;
    if den > 0.0 && num.abs() < den * (1.0 / 256.0) {
        let t = num / den;
        let t2 = t * t;
        Some(t * (1.0 + t2 * (-1.0 / 3.0 + t2 * (1.0 / 5.0 - t2 * (1.0 / 7.0)))))
    } else {
        None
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

/// Body-to-NED rotation matrix of the quaternion `q` (scalar first).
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

fn mat_vec(m: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    [
        m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2],
        m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
        m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2],
    ]
}

fn mat_t_vec(m: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    [
        m[0][0] * v[0] + m[1][0] * v[1] + m[2][0] * v[2],
        m[0][1] * v[0] + m[1][1] * v[1] + m[2][1] * v[2],
        m[0][2] * v[0] + m[1][2] * v[1] + m[2][2] * v[2],
    ]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

impl Model {
    /// The flight mechanics of `aircraft` at `mass_kg` with flaps at `flaps_deg`.
    ///
    /// The aircraft data must have been checked ([`AircraftData::check`]); modes beyond the
    /// first [`MODE_COUNT`] are ignored and missing ones are absent (zero).
    pub fn new(aircraft: &AircraftData, mass_kg: f64, flaps_deg: f64) -> Self {
        let m = aircraft.mass_at(mass_kg);
        let half_span = 0.5 * aircraft.geometry.wing_span_m;
        let mut modes = [ModeConstants {
            damping_rad_s: 0.0,
            stiffness_rad2_s2: 1.0,
            inv_mass: 0.0,
            q_eta_dot: 0.0,
            q_alpha: 0.0,
            q_q: 0.0,
            q_p: 0.0,
            thrust_shape: [0.0; 4],
            cl_eta: 0.0,
            cm_eta: 0.0,
            cll_eta: 0.0,
        }; MODE_COUNT];
        let mut kinds = [None; MODE_COUNT];
        let mut sensor_shapes = [[0.0; 3]; MODE_COUNT];
        for (k, mode) in aircraft.mode.iter().take(MODE_COUNT).enumerate() {
            let omega = 2.0 * core::f64::consts::PI * mode.frequency_hz;
            modes[k] = ModeConstants {
                damping_rad_s: 2.0 * mode.damping_ratio * omega,
                stiffness_rad2_s2: omega * omega,
                inv_mass: 1.0 / mode.generalized_mass_kg,
                q_eta_dot: mode.q_eta_dot,
                q_alpha: mode.q_alpha,
                q_q: mode.q_q,
                q_p: mode.q_p,
                thrust_shape: mode.thrust_shape,
                cl_eta: mode.cl_eta,
                cm_eta: mode.cm_eta,
                cll_eta: mode.cll_eta,
            };
            kinds[k] = Some(mode.kind);
            sensor_shapes[k] = [
                mode.sensor_displacement,
                mode.sensor_pitch_slope,
                mode.sensor_roll_slope,
            ];
        }
        let surfaces = core::array::from_fn(|j| {
            let input = Input::ALL[j];
            let data = &aircraft.surface[j];
            let kind = input.kind();
            let wing = matches!(kind, InputKind::Aileron | InputKind::Spoiler);
            let tail = matches!(kind, InputKind::Elevator | InputKind::Stabilizer);
            let eta_y = data.station_y_m.abs() / half_span;
            let side = if data.station_y_m < 0.0 { -1.0 } else { 1.0 };
            let shape = core::array::from_fn(|k| match kinds[k] {
                Some(ModeKind::SymmetricWingBending) if wing => eta_y * eta_y,
                Some(ModeKind::AntisymmetricWingBending) if wing => side * eta_y * eta_y,
                // Trailing-edge lift twists the section nose down, 1 m behind the elastic axis
                // at the tip, growing linearly outboard. [E]
                Some(ModeKind::WingTorsion) if wing => -eta_y,
                Some(ModeKind::FuselageVerticalBending) if tail => 1.0,
                _ => 0.0,
            });
            SurfaceConstants {
                kind,
                y_m: data.station_y_m,
                x_arm_m: data.x_arm_m,
                share: data.share,
                lift_per_rad: data.lift_per_rad,
                drag_per_rad: data.drag_per_rad,
                shape,
            }
        });
        let gamma = m.ixx_kgm2 * m.izz_kgm2 - m.ixz_kgm2 * m.ixz_kgm2;
        let mut model = Self {
            s_m2: aircraft.geometry.wing_area_m2,
            b_m: aircraft.geometry.wing_span_m,
            c_m: aircraft.geometry.mean_chord_m,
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
            mach_table: MachTable { points: Vec::new() },
            surfaces,
            engines: aircraft.engines.clone(),
            sensor_station: aircraft.sensor_station,
            sensor_shapes,
            aircraft: aircraft.clone(),
        };
        model.mach_table = MachTable::new(&model, aircraft, flaps_deg);
        model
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

    /// Per-radian loads of each surface at the coefficients `a`.
    fn surface_effects(&self, a: &AeroPoint) -> [[f64; LOAD_COUNT]; SURFACE_COUNT] {
        let (b, c) = (self.b_m, self.c_m);
        core::array::from_fn(|j| {
            let s = &self.surfaces[j];
            let (cl, cd, cy, cll, cm, cn) = match s.kind {
                InputKind::Aileron => {
                    let roll = -s.y_m.signum() * a.cl_delta_a * s.share;
                    let lift = a.cl_delta_a * s.share * b / s.y_m.abs().max(1.0);
                    let yaw = -s.y_m.signum() * a.cn_delta_a * s.share;
                    (lift, 0.0, 0.0, roll, -lift * s.x_arm_m / c, yaw)
                }
                InputKind::Spoiler => {
                    let lift = s.lift_per_rad * a.spoiler_scale;
                    let drag = s.drag_per_rad * a.spoiler_scale;
                    (
                        lift,
                        drag,
                        0.0,
                        -s.y_m * lift / b,
                        -lift * s.x_arm_m / c,
                        s.y_m * drag / b,
                    )
                }
                InputKind::Elevator => {
                    let lift = a.cl_delta_e * s.share;
                    (
                        lift,
                        0.0,
                        0.0,
                        -s.y_m * lift / b,
                        a.cm_delta_e * s.share,
                        0.0,
                    )
                }
                InputKind::Stabilizer => (a.cl_ih, 0.0, 0.0, 0.0, a.cm_ih, 0.0),
                InputKind::Rudder => (0.0, 0.0, a.cy_delta_r, a.cll_delta_r, 0.0, a.cn_delta_r),
                InputKind::Throttle => (0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
            };
            let mut e = [0.0; LOAD_COUNT];
            e[..6].copy_from_slice(&[cl, cd, cy, cll, cm, cn]);
            for k in 0..MODE_COUNT {
                e[6 + k] = cl * s.shape[k];
            }
            e
        })
    }

    /// Thrust of one engine (N) at N1 fraction `n1` (0 idle, 1 maximum), thrust efficiency
    /// `efficiency`, Mach, density and dynamic pressure. A flamed-out engine gives only its
    /// windmill drag.
    pub fn engine_thrust_n(
        &self,
        n1: f64,
        efficiency: f64,
        mach: f64,
        air: &Air,
        qbar_pa: f64,
        flamed_out: bool,
    ) -> f64 {
        let density_lapse = self.density_lapse(air.density_kgpm3 / RHO0_KGPM3);
        self.thrust_with_lapse(n1, efficiency, mach, density_lapse, qbar_pa, flamed_out)
    }

    /// σ^n, the thrust lapse with the density ratio σ. The data file's n = 0.75 is
    /// √σ·√√σ: two square roots instead of a `pow` on every step.
    fn density_lapse(&self, sigma: f64) -> f64 {
        if self.engines.density_exponent == 0.75 {
            let root = libm::sqrt(sigma);
            root * libm::sqrt(root)
        } else {
            libm::pow(sigma, self.engines.density_exponent)
        }
    }

    fn thrust_with_lapse(
        &self,
        n1: f64,
        efficiency: f64,
        mach: f64,
        density_lapse: f64,
        qbar_pa: f64,
        flamed_out: bool,
    ) -> f64 {
        let e = &self.engines;
        if flamed_out {
            return -e.windmill_drag_n * qbar_pa / 20_000.0;
        }
        let n1_pct = e.n1_idle_pct + n1 * (e.n1_max_pct - e.n1_idle_pct);
        let span = (n1_pct - e.n1_windmill_pct) / (e.n1_max_pct - e.n1_windmill_pct);
        let fraction = if e.thrust_exponent == 2.0 {
            span.max(0.0) * span.max(0.0)
        } else {
            libm::pow(span.max(0.0), e.thrust_exponent)
        };
        let lapse = density_lapse * (1.0 - e.mach_lapse * mach);
        efficiency * e.static_thrust_n * fraction * lapse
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
        (frozen.mach_bracket, frozen.mach_fraction) = self.mach_table.at(mach, &mut frozen.aero);
        let mut force = 0.0;
        let mut moment = [0.0; 3];
        let mut modal = [0.0; MODE_COUNT];
        let density_lapse = self.density_lapse(air.density_kgpm3 / RHO0_KGPM3);
        for (k, (thrust, flamed)) in frozen
            .thrust_n
            .iter_mut()
            .zip(flamed_out.iter())
            .enumerate()
        {
            let input = SURFACE_COUNT + k;
            let t = self.thrust_with_lapse(
                positions[input],
                efficiency[input],
                mach,
                density_lapse,
                qbar,
                *flamed,
            );
            *thrust = t;
            let p =
                self.engines
                    .position
                    .get(k)
                    .copied()
                    .unwrap_or(super::aircraft::EnginePosition {
                        x_m: 0.0,
                        y_m: 0.0,
                        z_m: 0.0,
                    });
            force += t;
            // r × (T, 0, 0) = (0, z·T, −y·T).
            moment[1] += p.z_m * t;
            moment[2] -= p.y_m * t;
            for (i, m) in modal.iter_mut().enumerate() {
                *m += self.modes[i].thrust_shape[k] * t;
            }
        }
        frozen.air = air;
        frozen.wind_body_mps = wind_body_mps;
        frozen.wind_ned_mps = wind_ned_mps;
        frozen.gust_start_mps = gust_body_mps;
        frozen.gust_change_mps = [0.0; 3];
        frozen.gust_bend_mps = [0.0; 3];
        frozen.half_rho_s_kgpm = 0.5 * air.density_kgpm3 * self.s_m2;
        frozen.inv_speed_of_sound_spm = inv_speed_of_sound;
        frozen.thrust_force_n = force;
        frozen.thrust_moment_nm = moment;
        frozen.thrust_modal_n = modal;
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
        self.surface_loads_in(frozen.mach_bracket, effective, out);
    }

    fn surface_loads_in(
        &self,
        bracket: usize,
        effective: &[f64; INPUT_COUNT],
        out: &mut SurfaceLoads,
    ) {
        out.bracket = bracket;
        out.deflections_rad
            .copy_from_slice(&effective[..SURFACE_COUNT]);
        let at_point = &mut out.at_point;
        let to_next = &mut out.to_next;
        *at_point = [0.0; LOAD_COUNT];
        *to_next = [0.0; LOAD_COUNT];
        if let Some(point) = self.mach_table.points.get(bracket) {
            for ((e, d), &deflection) in point
                .effects
                .iter()
                .zip(point.effects_to_next.iter())
                .zip(effective.iter())
            {
                // A surface at zero adds nothing: skipping it is exact.
                if deflection == 0.0 {
                    continue;
                }
                for k in 0..LOAD_COUNT {
                    at_point[k] += e[k] * deflection;
                    to_next[k] += d[k] * deflection;
                }
            }
        }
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
        let a = &frozen.aero;
        let l = &loads.0;
        let q = [x[ix::Q0], x[ix::Q1], x[ix::Q2], x[ix::Q3]];
        let c_nb = dcm_body_to_ned(q);
        let vel = [x[ix::U], x[ix::V], x[ix::W]];
        let omega = [x[ix::P], x[ix::Q], x[ix::R]];
        let eta: [f64; MODE_COUNT] = core::array::from_fn(|k| x[ix::ETA + k]);
        let eta_dot: [f64; MODE_COUNT] = core::array::from_fn(|k| x[ix::ETA_DOT + k]);

        let steady = mat_t_vec(&c_nb, frozen.wind_ned_mps);
        let air: [f64; 3] = core::array::from_fn(|k| {
            steady[k]
                + frozen.gust_start_mps[k]
                + fraction
                    * (frozen.gust_change_mps[k] + (1.0 - fraction) * frozen.gust_bend_mps[k])
        });
        let ua = vel[0] - air[0];
        let va = vel[1] - air[1];
        let wa = vel[2] - air[2];
        let v_xz2 = ua * ua + wa * wa;
        let v2 = v_xz2 + va * va;
        let v = libm::sqrt(v2);
        let inv_v = 1.0 / v.max(1.0);
        let v_xz = libm::sqrt(v_xz2);
        let turned = |r: &AngleReference| {
            Some((
                r.alpha + small_turn(r.ua, r.wa, ua, wa)?,
                r.beta + small_turn(r.v_xz, r.va, v_xz, va)?,
            ))
        };
        let (alpha, beta) = match reference.and_then(turned) {
            Some(angles) => angles,
            None => (
                libm::atan2(wa, ua),
                libm::asin((va * inv_v).clamp(-1.0, 1.0)),
            ),
        };
        let qs = frozen.half_rho_s_kgpm * v2;
        let (b, c) = (self.b_m, self.c_m);
        let half_b_over_v = 0.5 * b * inv_v;
        let half_c_over_v = 0.5 * c * inv_v;
        let p_hat = omega[0] * half_b_over_v;
        let q_hat = omega[1] * half_c_over_v;
        let r_hat = omega[2] * half_b_over_v;

        let mut cl_eta = 0.0;
        let mut cm_eta = 0.0;
        let mut cll_eta = 0.0;
        for (m, e) in self.modes.iter().zip(eta.iter()) {
            cl_eta += m.cl_eta * e;
            cm_eta += m.cm_eta * e;
            cll_eta += m.cll_eta * e;
        }
        let cl = a.cl0 + a.cl_alpha * alpha + a.cl_q * q_hat + l[0] + cl_eta;
        let cd = a.cd0 + a.k_induced * cl * cl + a.cd_beta2 * beta * beta + l[1];
        let cy = a.cy_beta * beta + a.cy_p * p_hat + a.cy_r * r_hat + l[2];
        // sin α and cos α from the velocity itself: no trigonometry on the hot path.
        let inv_v_xz = 1.0 / v_xz.max(1e-9);
        let (sa, ca) = (wa * inv_v_xz, ua * inv_v_xz);
        let inv_m = self.inv_mass;
        let specific_force = [
            (qs * (-cd * ca + cl * sa) + frozen.thrust_force_n) * inv_m,
            qs * cy * inv_m,
            qs * (-cd * sa - cl * ca) * inv_m,
        ];
        let g_b = [
            c_nb[2][0] * G0_MPS2,
            c_nb[2][1] * G0_MPS2,
            c_nb[2][2] * G0_MPS2,
        ];
        let wxv = cross(omega, vel);
        let vel_dot = [
            specific_force[0] + g_b[0] - wxv[0],
            specific_force[1] + g_b[1] - wxv[1],
            specific_force[2] + g_b[2] - wxv[2],
        ];
        // α̇ from the air-relative velocity (wind held over the step).
        let alpha_dot = (ua * vel_dot[2] - wa * vel_dot[0]) / v_xz2.max(1.0);
        let alpha_dot_hat = alpha_dot * half_c_over_v;

        let cm = a.cm0
            + a.cm_alpha * alpha
            + a.cm_q * q_hat
            + a.cm_alpha_dot * alpha_dot_hat
            + l[4]
            + cm_eta;
        let cll = a.cl_beta * beta + a.cl_p * p_hat + a.cl_r * r_hat + l[3] + cll_eta;
        let cn = a.cn_beta * beta + a.cn_p * p_hat + a.cn_r * r_hat + l[5];
        let moment = [
            qs * b * cll + frozen.thrust_moment_nm[0],
            qs * c * cm + frozen.thrust_moment_nm[1],
            qs * b * cn + frozen.thrust_moment_nm[2],
        ];
        let j_omega = [
            self.ixx * omega[0] - self.ixz * omega[2],
            self.iyy * omega[1],
            -self.ixz * omega[0] + self.izz * omega[2],
        ];
        let gyro = cross(omega, j_omega);
        let lm = moment[0] - gyro[0];
        let mm = moment[1] - gyro[1];
        let nm = moment[2] - gyro[2];
        let omega_dot = [
            self.izz_over_gamma * lm + self.ixz_over_gamma * nm,
            mm * self.inv_iyy,
            self.ixz_over_gamma * lm + self.ixx_over_gamma * nm,
        ];

        let v_ned = mat_vec(&c_nb, vel);
        let inv_radius = 1.0 / (EARTH_RADIUS_M + x[ix::ALT]);
        let (slat, clat) = frozen.sin_cos_lat;
        let lat_dot = v_ned[0] * inv_radius;
        let lon_dot = v_ned[1] * inv_radius / clat.max(1e-9);
        let omega_en = [lon_dot * clat, -lat_dot, -lon_dot * slat];
        let en_b = mat_t_vec(&c_nb, omega_en);
        let (pr, qr, rr) = (omega[0] - en_b[0], omega[1] - en_b[1], omega[2] - en_b[2]);

        dx[ix::LAT] = lat_dot;
        dx[ix::LON] = lon_dot;
        dx[ix::ALT] = -v_ned[2];
        dx[ix::U] = vel_dot[0];
        dx[ix::V] = vel_dot[1];
        dx[ix::W] = vel_dot[2];
        dx[ix::Q0] = 0.5 * (-q[1] * pr - q[2] * qr - q[3] * rr);
        dx[ix::Q1] = 0.5 * (q[0] * pr + q[2] * rr - q[3] * qr);
        dx[ix::Q2] = 0.5 * (q[0] * qr + q[3] * pr - q[1] * rr);
        dx[ix::Q3] = 0.5 * (q[0] * rr + q[1] * qr - q[2] * pr);
        dx[ix::P] = omega_dot[0];
        dx[ix::Q] = omega_dot[1];
        dx[ix::R] = omega_dot[2];
        let mut eta_ddot = [0.0; MODE_COUNT];
        for k in 0..MODE_COUNT {
            let m = &self.modes[k];
            let generalized = qs
                * (m.q_alpha * alpha
                    + m.q_eta_dot * eta_dot[k] * inv_v
                    + m.q_q * q_hat
                    + m.q_p * p_hat
                    + l[6 + k])
                + frozen.thrust_modal_n[k];
            eta_ddot[k] = generalized * m.inv_mass
                - m.damping_rad_s * eta_dot[k]
                - m.stiffness_rad2_s2 * eta[k];
            dx[ix::ETA + k] = eta_dot[k];
            dx[ix::ETA_DOT + k] = eta_ddot[k];
        }
        let aux = Aux {
            airspeed_mps: v,
            alpha_rad: alpha,
            beta_rad: beta,
            mach: v * frozen.inv_speed_of_sound_spm,
            qbar_pa: 0.5 * frozen.air.density_kgpm3 * v2,
            specific_force_mps2: specific_force,
            omega_dot_rad_s2: omega_dot,
            eta_ddot,
            velocity_ned_mps: v_ned,
        };
        let angles = AngleReference {
            ua,
            wa,
            va,
            v_xz,
            alpha,
            beta,
        };
        (aux, angles)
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

#[cfg(test)]
mod tests {
    use super::*;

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
    fn euler_angles_round_trip_through_the_quaternion() {
        let e = [0.3, -0.4, 2.5];
        let back = euler_from_quaternion(quaternion_from_euler(e[0], e[1], e[2]));
        for k in 0..3 {
            assert!((back[k] - e[k]).abs() < 1e-14);
        }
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

    #[test]
    fn mach_table_reproduces_the_data_interpolation_and_the_surface_effects() {
        // The tables are piecewise linear in Mach at any flap angle (see `MachTable`), so the
        // tabulated coefficients and effects equal the direct interpolation to rounding, at
        // breakpoints, between them, between flap settings and beyond the ends.
        let data = AircraftData::b747().expect("data");
        for flaps in [0.0, 12.5, 30.0] {
            let model = Model::new(&data, 270_000.0, flaps);
            for mach in [0.1, 0.2, 0.3, 0.65, 0.7, 0.8, 0.9, 0.95] {
                let direct = data.aero_at(mach, flaps);
                let effects = model.surface_effects(&direct);
                let mut aero = AeroPoint::default();
                let (bracket, t) = model.mach_table.at(mach, &mut aero);
                // Each surface's effect is its load at a unit deflection.
                let table: Vec<[f64; LOAD_COUNT]> = (0..SURFACE_COUNT)
                    .map(|j| {
                        let mut unit = [0.0; INPUT_COUNT];
                        unit[j] = 1.0;
                        let mut loads = SurfaceLoads::default();
                        model.surface_loads_in(bracket, &unit, &mut loads);
                        loads.at(t).0
                    })
                    .collect();
                let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * (1.0 + b.abs());
                assert!(
                    close(aero.cm_alpha, direct.cm_alpha)
                        && close(aero.cl_delta_a, direct.cl_delta_a)
                        && close(aero.spoiler_scale, direct.spoiler_scale)
                        && close(aero.cd0, direct.cd0),
                    "flaps {flaps}, M {mach}"
                );
                for (row, want) in table.iter().zip(effects.iter()) {
                    for (a, b) in row.iter().zip(want.iter()) {
                        assert!(close(*a, *b), "flaps {flaps}, M {mach}: {a} vs {b}");
                    }
                }
            }
        }
    }
}
