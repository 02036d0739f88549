//! The on-board model: mass properties, the aerodynamic moments of the bare airframe and the
//! control effectiveness matrix B that maps the 24 inputs to the moments the distribution
//! allocates.
//!
//! Everything here is the FCC's own belief about the aircraft, built from the public 747-100
//! data (NASA CR-1756 as coded in JSBSim, Heffley & Jewell NASA CR-2144), converted to SI once
//! below. The simulated plant is built independently from the same sources, so a small
//! mismatch between the two is expected: the NDI inverts this model, and the outer loops'
//! integral action takes up what it gets wrong.
//!
//! # The effectiveness matrix
//!
//! B has [`AXES`] rows: roll (Cl), pitch (Cm) and yaw (Cn) moment coefficients per unit input
//! (per radian; per unit throttle fraction for engines), and a thrust row (the sum of the
//! throttle fractions, times [`THRUST_ROW_SCALE`]). One row unit is worth
//! [`Effectiveness::row_unit`] physical units: q·S·b N·m for roll and yaw, q·S·c̄ N·m for pitch.
//! The aerodynamic columns are scheduled on Mach (linear between the 0.65 and 0.90 data points,
//! held outside), the engine columns on dynamic pressure and density.
//!
//! | input | Cl | Cm | Cn | reasoning |
//! |---|---|---|---|---|
//! | outer aileron L/R | ±0.4·Clδa/2 | 0 | 0 | Clδa (0.0638 / 0.0682 per rad) is for all four ailerons moving δ antisymmetrically, so per surface Clδa/2 split 40 % outer, 60 % inner: a design choice of the allocation, which so makes the 747's inboard ailerons, its high-speed roll surfaces, carry the roll; by area × arm the outboard ones make 60 % (the damage monitor's physical split, [`crate::fdd::damage::signature`]) |
//! | inner aileron L/R | ±0.6·Clδa/2 | 0 | 0 | as above; adverse yaw (Cnδa, [`Derivatives::cn_da`]) is left out of B, the yaw loop absorbs it; the damage monitor's signatures have it |
//! | spoiler L/R (each of 6) | ∓0.006 | 0 | ∓0.0008 | estimate: one wing's six panels at 45° give ΔCl ≈ 0.028, about what all ailerons give at 20° (0.022), as on transports whose spoilers provide half the roll at speed; a raised panel also adds drag on its side, hence the small yaw towards it; pitch from spoilers is left out |
//! | elevator L/R | 0 | Cmδe/2 | 0 | Cmδe (−1.30 / −1.20) is for both elevators |
//! | stabilizer | 0 | Cm_ih | 0 | −2.75 / −3.21 per rad; trim only, moved slowly outside the fast allocation |
//! | rudder | CYδr·z_fin/b | 0 | Cnδr | Cnδr −0.089 / −0.078; the fin's side force CYδr (0.11 / 0.06) acts [`FIN_HEIGHT_M`] above the centre of gravity, hence the roll term |
//! | throttle 1..4 | 0 | z_eng·T/(qSc̄) | −y_eng·T/(qSb) | thrust T = [`MAX_THRUST_SEA_LEVEL_N`]·σ at lateral arm y_eng (±21.3 m outboard, ±11.9 m inboard) and [`ENGINE_DROP_M`] below the centre of gravity |
//!
//! Signs follow [`crate::inputs`]: positive aileron and elevator are trailing edge down,
//! positive rudder trailing edge left, spoilers positive up; body axes x forward, y right,
//! z down, so positive roll is right wing down and positive yaw nose right.

use crate::inputs::{Input, InputKind, PerInput, Side};

/// Rows of the effectiveness matrix: roll, pitch, yaw moment and total thrust.
pub const AXES: usize = 4;
/// Row of the roll moment.
pub const ROLL: usize = 0;
/// Row of the pitch moment.
pub const PITCH: usize = 1;
/// Row of the yaw moment.
pub const YAW: usize = 2;
/// Row of the total thrust.
pub const THRUST: usize = 3;

const FT: f32 = 0.3048;
const SLUG_FT2: f32 = 1.355_818;

/// Wing reference area S (5500 ft²).
pub const WING_AREA_M2: f32 = 5500.0 * FT * FT;
/// Wing span b (195.7 ft).
pub const SPAN_M: f32 = 195.7 * FT;
/// Mean aerodynamic chord c̄ (27.3 ft).
pub const CHORD_M: f32 = 27.3 * FT;
/// Height of the fin's centre of pressure above the centre of gravity (estimate from the
/// 747's fin geometry, about a third of the fin's 11 m span above the fuselage centre line).
pub const FIN_HEIGHT_M: f32 = 6.0;
/// Engine thrust line below the centre of gravity (estimate for under-wing pods).
pub const ENGINE_DROP_M: f32 = 2.5;
/// Sea-level static thrust of one engine (JT9D-7 class, 46,000 lbf).
pub const MAX_THRUST_SEA_LEVEL_N: f32 = 205_000.0;
/// Lateral arm of each engine (m, positive right), engines numbered from the left wingtip.
pub const ENGINE_ARM_M: [f32; 4] = [-21.3, -11.9, 11.9, 21.3];
/// Thrust row entry per unit throttle. The thrust row is an equality like the moment rows;
/// this scale only brings its entries near the moment rows' so B W Bᵀ stays well conditioned.
pub const THRUST_ROW_SCALE: f32 = 0.05;
/// Lowest dynamic pressure the schedules use (Pa); below it the effectiveness is held, so a
/// moment demand at very low speed saturates instead of dividing by zero.
pub const MIN_DYNAMIC_PRESSURE_PA: f32 = 1_000.0;

/// Rigid-body inertia about the body axes (kg·m²), with the xz product of inertia.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inertia {
    /// Ixx.
    pub ixx: f32,
    /// Iyy.
    pub iyy: f32,
    /// Izz.
    pub izz: f32,
    /// Ixz (the tensor's off-diagonal entries are −Ixz).
    pub ixz: f32,
}

/// The 747-100's inertia at about maximum weight (19.5e6, 34.6e6, 53.0e6, 1.08e6 slug·ft²).
pub const INERTIA_747: Inertia = Inertia {
    ixx: 19.5e6 * SLUG_FT2,
    iyy: 34.6e6 * SLUG_FT2,
    izz: 53.0e6 * SLUG_FT2,
    ixz: 1.08e6 * SLUG_FT2,
};

impl Inertia {
    /// I·ω.
    pub fn apply(&self, w: [f32; 3]) -> [f32; 3] {
        let [p, q, r] = w;
        [
            self.ixx * p - self.ixz * r,
            self.iyy * q,
            self.izz * r - self.ixz * p,
        ]
    }

    /// The moment I·ω̇ + ω × I·ω that gives the angular acceleration `w_dot` at rates `w`.
    pub fn moment_for(&self, w: [f32; 3], w_dot: [f32; 3]) -> [f32; 3] {
        add(self.apply(w_dot), cross(w, self.apply(w)))
    }

    /// The angular acceleration ω̇ = I⁻¹ (M − ω × I·ω) that moment `m` gives at rates `w`.
    pub fn acceleration(&self, w: [f32; 3], m: [f32; 3]) -> [f32; 3] {
        let [l, mm, n] = sub(m, cross(w, self.apply(w)));
        let gamma = self.ixx * self.izz - self.ixz * self.ixz;
        [
            (self.izz * l + self.ixz * n) / gamma,
            mm / self.iyy,
            (self.ixz * l + self.ixx * n) / gamma,
        ]
    }
}

fn cross(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    let [a0, a1, a2] = a;
    let [b0, b1, b2] = b;
    [a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0]
}

fn add(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    let [a0, a1, a2] = a;
    let [b0, b1, b2] = b;
    [a0 + b0, a1 + b1, a2 + b2]
}

fn sub(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    let [a0, a1, a2] = a;
    let [b0, b1, b2] = b;
    [a0 - b0, a1 - b1, a2 - b2]
}

/// Aerodynamic derivatives per radian at one Mach number (the on-board model's table).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Derivatives {
    /// Cl_β.
    pub cl_beta: f32,
    /// Cl_p (per unit p·b/2V).
    pub cl_p: f32,
    /// Cl_r (per unit r·b/2V).
    pub cl_r: f32,
    /// Cm_α.
    pub cm_alpha: f32,
    /// Cm_q (per unit q·c̄/2V).
    pub cm_q: f32,
    /// Cn_β.
    pub cn_beta: f32,
    /// Cn_r (per unit r·b/2V).
    pub cn_r: f32,
    /// Cl_δa, all four ailerons together.
    pub cl_da: f32,
    /// Cn_δa, all four ailerons together: a small proverse yaw (not in B).
    pub cn_da: f32,
    /// Cm_δe, both elevators together.
    pub cm_de: f32,
    /// Cm of the stabilizer.
    pub cm_ih: f32,
    /// Cn_δr.
    pub cn_dr: f32,
    /// CY_δr.
    pub cy_dr: f32,
}

/// The data at Mach 0.65.
pub const DERIVATIVES_M065: Derivatives = Derivatives {
    cl_beta: -0.17,
    cl_p: -0.28,
    cl_r: 0.16,
    cm_alpha: -1.01,
    cm_q: -20.3,
    cn_beta: 0.15,
    cn_r: -0.25,
    cl_da: 0.0638,
    cn_da: 0.006,
    cm_de: -1.30,
    cm_ih: -2.75,
    cn_dr: -0.089,
    cy_dr: 0.11,
};

/// The data at Mach 0.90.
pub const DERIVATIVES_M090: Derivatives = Derivatives {
    cl_beta: -0.14,
    cl_p: -0.26,
    cl_r: 0.23,
    cm_alpha: -0.98,
    cm_q: -25.2,
    cn_beta: 0.20,
    cn_r: -0.31,
    cl_da: 0.0682,
    cn_da: 0.004,
    cm_de: -1.20,
    cm_ih: -3.21,
    cn_dr: -0.078,
    cy_dr: 0.06,
};

const SPOILER_CL: f32 = 0.006;
const SPOILER_CN: f32 = 0.0008;
/// The outboard ailerons' share of Clδa in B (the module table).
pub const OUTER_AILERON_SHARE: f32 = 0.4;

fn lerp(a: f32, b: f32, t: f32) -> f32 {
    a + (b - a) * t
}

impl Derivatives {
    /// The derivatives at `mach`, linear between the two data points and held outside them.
    pub fn at_mach(mach: f32) -> Derivatives {
        let t = ((mach - 0.65) / 0.25).clamp(0.0, 1.0);
        let t = if t.is_nan() { 0.0 } else { t };
        let (a, b) = (DERIVATIVES_M065, DERIVATIVES_M090);
        Derivatives {
            cl_beta: lerp(a.cl_beta, b.cl_beta, t),
            cl_p: lerp(a.cl_p, b.cl_p, t),
            cl_r: lerp(a.cl_r, b.cl_r, t),
            cm_alpha: lerp(a.cm_alpha, b.cm_alpha, t),
            cm_q: lerp(a.cm_q, b.cm_q, t),
            cn_beta: lerp(a.cn_beta, b.cn_beta, t),
            cn_r: lerp(a.cn_r, b.cn_r, t),
            cl_da: lerp(a.cl_da, b.cl_da, t),
            cn_da: lerp(a.cn_da, b.cn_da, t),
            cm_de: lerp(a.cm_de, b.cm_de, t),
            cm_ih: lerp(a.cm_ih, b.cm_ih, t),
            cn_dr: lerp(a.cn_dr, b.cn_dr, t),
            cy_dr: lerp(a.cy_dr, b.cy_dr, t),
        }
    }
}

/// The air-data state the schedules use, validated once.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlightCondition {
    /// Dynamic pressure q (Pa), at least [`MIN_DYNAMIC_PRESSURE_PA`].
    pub dynamic_pressure_pa: f32,
    /// Mach number.
    pub mach: f32,
    /// True airspeed (m/s).
    pub true_airspeed_mps: f32,
    /// Air density over sea-level density σ.
    pub density_ratio: f32,
}

/// Why air data could not give a flight condition.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AirDataError {
    /// A value was NaN or infinite.
    NotFinite,
    /// Mach, altitude or airspeed outside the envelope the model covers.
    OutOfEnvelope,
}

impl FlightCondition {
    /// The condition at `mach`, pressure altitude `altitude_m` and true airspeed, from the
    /// ISA atmosphere: q = (γ/2)·p·M², exact at any Mach.
    pub fn from_air_data(
        mach: f32,
        altitude_m: f32,
        true_airspeed_mps: f32,
    ) -> Result<FlightCondition, AirDataError> {
        if !(mach.is_finite() && altitude_m.is_finite() && true_airspeed_mps.is_finite()) {
            return Err(AirDataError::NotFinite);
        }
        if !(0.05..=1.0).contains(&mach)
            || !(-600.0..=16_000.0).contains(&altitude_m)
            || !(15.0..=350.0).contains(&true_airspeed_mps)
        {
            return Err(AirDataError::OutOfEnvelope);
        }
        let (pressure_pa, temperature_k) = isa(altitude_m);
        let density = pressure_pa / (287.053 * temperature_k);
        Ok(FlightCondition {
            dynamic_pressure_pa: (0.7 * pressure_pa * mach * mach).max(MIN_DYNAMIC_PRESSURE_PA),
            mach,
            true_airspeed_mps,
            density_ratio: density / 1.225,
        })
    }
}

/// ISA pressure (Pa) and temperature (K) at pressure altitude `h` (m), up to 20 km.
pub(crate) fn isa(h: f32) -> (f32, f32) {
    if h <= 11_000.0 {
        let t = 288.15 - 0.0065 * h;
        (101_325.0 * libm::powf(t / 288.15, 5.255_88), t)
    } else {
        (22_632.1 * libm::expf(-(h - 11_000.0) / 6_341.62), 216.65)
    }
}

/// The bare airframe's aerodynamic moments (N·m) that the NDI cancels: the stability and
/// damping terms of the on-board model, without any control surface.
///
/// `rates` are p, q, r (rad/s); the pitching moment at zero α (Cm₀) is not modelled, so
/// the trim moment is left to the stabilizer and the outer loops' integrators.
pub fn aero_moments_nm(
    condition: &FlightCondition,
    alpha_rad: f32,
    beta_rad: f32,
    rates: [f32; 3],
) -> [f32; 3] {
    let d = Derivatives::at_mach(condition.mach);
    let [p, q, r] = rates;
    let qs = condition.dynamic_pressure_pa * WING_AREA_M2;
    let v2 = 2.0 * condition.true_airspeed_mps;
    let lat = SPAN_M / v2;
    let lon = CHORD_M / v2;
    [
        qs * SPAN_M * (d.cl_beta * beta_rad + lat * (d.cl_p * p + d.cl_r * r)),
        qs * CHORD_M * (d.cm_alpha * alpha_rad + lon * d.cm_q * q),
        qs * SPAN_M * (d.cn_beta * beta_rad + lat * d.cn_r * r),
    ]
}

/// The control effectiveness matrix B at one flight condition (see the module table).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Effectiveness {
    /// B, one row per axis ([`ROLL`], [`PITCH`], [`YAW`], [`THRUST`]), one column per input.
    pub matrix: [PerInput<f32>; AXES],
    /// Physical value of one row unit: N·m for the moment rows, throttle fraction (sum over
    /// engines) for the thrust row.
    pub row_unit: [f32; AXES],
}

impl Effectiveness {
    /// B at `condition`.
    pub fn at(condition: &FlightCondition) -> Effectiveness {
        let d = Derivatives::at_mach(condition.mach);
        let q = condition.dynamic_pressure_pa.max(MIN_DYNAMIC_PRESSURE_PA);
        let qsb = q * WING_AREA_M2 * SPAN_M;
        let qsc = q * WING_AREA_M2 * CHORD_M;
        let thrust_n = MAX_THRUST_SEA_LEVEL_N * condition.density_ratio.clamp(0.05, 1.3);
        let mut matrix = [PerInput::splat(0.0_f32); AXES];
        let mut engine_arms = ENGINE_ARM_M.iter();
        for input in Input::ALL {
            let sign = match input.side() {
                Side::Left => 1.0,
                Side::Right => -1.0,
                Side::Centre => 0.0,
            };
            let column: [f32; AXES] = match input.kind() {
                InputKind::Aileron => {
                    let share = match input {
                        Input::AileronOuterLeft | Input::AileronOuterRight => OUTER_AILERON_SHARE,
                        _ => 1.0 - OUTER_AILERON_SHARE,
                    };
                    [sign * share * d.cl_da * 0.5, 0.0, 0.0, 0.0]
                }
                // A raised left panel drops the left wing (negative roll) and drags it back.
                InputKind::Spoiler => [-sign * SPOILER_CL, 0.0, -sign * SPOILER_CN, 0.0],
                InputKind::Elevator => [0.0, 0.5 * d.cm_de, 0.0, 0.0],
                InputKind::Stabilizer => [0.0, d.cm_ih, 0.0, 0.0],
                InputKind::Rudder => [d.cy_dr * FIN_HEIGHT_M / SPAN_M, 0.0, d.cn_dr, 0.0],
                InputKind::Throttle => {
                    let arm = engine_arms.next().copied().unwrap_or(0.0);
                    [
                        0.0,
                        ENGINE_DROP_M * thrust_n / qsc,
                        -arm * thrust_n / qsb,
                        THRUST_ROW_SCALE,
                    ]
                }
            };
            for (row, value) in matrix.iter_mut().zip(column) {
                row[input] = value;
            }
        }
        Effectiveness {
            matrix,
            row_unit: [qsb, qsc, qsb, 1.0 / THRUST_ROW_SCALE],
        }
    }

    /// B·u, in row units.
    pub fn apply(&self, u: &PerInput<f32>) -> [f32; AXES] {
        self.matrix
            .map(|row| row.iter().zip(u.iter()).map(|(b, x)| b * x).sum())
    }

    /// Column `input` of B.
    pub fn column(&self, input: Input) -> [f32; AXES] {
        self.matrix.map(|row| row[input])
    }

    /// Physical values (N·m, throttle fraction sum) in row units.
    pub fn to_rows(&self, physical: [f32; AXES]) -> [f32; AXES] {
        let mut out = physical;
        for (value, unit) in out.iter_mut().zip(self.row_unit) {
            *value /= unit;
        }
        out
    }

    /// Row units in physical values.
    pub fn to_physical(&self, rows: [f32; AXES]) -> [f32; AXES] {
        let mut out = rows;
        for (value, unit) in out.iter_mut().zip(self.row_unit) {
            *value *= unit;
        }
        out
    }
}

#[cfg(test)]
#[allow(clippy::indexing_slicing, clippy::arithmetic_side_effects)] // tests may index
mod tests {
    use super::*;

    fn cruise() -> FlightCondition {
        // Roskam cruise point: 20,000 ft, M 0.65.
        FlightCondition::from_air_data(0.65, 6_096.0, 205.0).unwrap_or(FlightCondition {
            dynamic_pressure_pa: f32::NAN,
            mach: f32::NAN,
            true_airspeed_mps: f32::NAN,
            density_ratio: f32::NAN,
        })
    }

    #[test]
    fn si_conversion_and_isa_match_hand_values() {
        assert!((WING_AREA_M2 - 510.97).abs() < 0.05);
        assert!((SPAN_M - 59.649).abs() < 0.01);
        assert!((INERTIA_747.ixx - 26.438e6).abs() < 0.01e6);
        // ISA at 6,096 m: p = 46,563 Pa; q = 0.7 p M² = 13,771 Pa.
        let c = cruise();
        assert!((c.dynamic_pressure_pa - 13_771.0).abs() < 20.0, "{c:?}");
        assert!((c.density_ratio - 0.533).abs() < 0.003, "{c:?}");
        assert_eq!(
            FlightCondition::from_air_data(f32::NAN, 0.0, 100.0),
            Err(AirDataError::NotFinite)
        );
        assert_eq!(
            FlightCondition::from_air_data(3.0, 0.0, 100.0),
            Err(AirDataError::OutOfEnvelope)
        );
    }

    #[test]
    fn columns_add_up_to_the_published_derivatives() {
        let b = Effectiveness::at(&cruise());
        let mut aileron = PerInput::splat(0.0);
        // δa = 1 rad antisymmetric: left surfaces down, right up.
        for input in [Input::AileronOuterLeft, Input::AileronInnerLeft] {
            aileron[input] = 1.0;
        }
        for input in [Input::AileronOuterRight, Input::AileronInnerRight] {
            aileron[input] = -1.0;
        }
        assert!((b.apply(&aileron)[ROLL] - 0.0638).abs() < 1e-6);
        let mut elevators = PerInput::splat(0.0);
        elevators[Input::ElevatorLeft] = 1.0;
        elevators[Input::ElevatorRight] = 1.0;
        assert!((b.apply(&elevators)[PITCH] + 1.30).abs() < 1e-6);
        assert!((b.column(Input::Rudder)[YAW] + 0.089).abs() < 1e-6);
        // Raised right spoilers roll right; raised left ones roll left.
        assert!(b.column(Input::SpoilerRight4)[ROLL] > 0.0);
        assert!(b.column(Input::SpoilerLeft4)[ROLL] < 0.0);
        // Symmetric thrust gives no yaw; the right outboard engine yaws the nose left.
        let symmetric = b.apply(&[[0.0; 20].as_slice(), &[1.0; 4]].concat_array());
        assert!(symmetric[YAW].abs() < 1e-9);
        assert!(b.column(Input::Throttle4)[YAW] < 0.0);
    }

    trait ConcatArray {
        fn concat_array(&self) -> PerInput<f32>;
    }

    impl ConcatArray for [&[f32]; 2] {
        fn concat_array(&self) -> PerInput<f32> {
            let mut out = PerInput::splat(0.0);
            for (slot, value) in out.iter_mut().zip(self.iter().flat_map(|s| s.iter())) {
                *slot = *value;
            }
            out
        }
    }

    #[test]
    fn inertia_inverse_round_trips() {
        let w = [0.1, -0.05, 0.02];
        let w_dot = [0.3, 0.2, -0.1];
        let m = INERTIA_747.moment_for(w, w_dot);
        let back = INERTIA_747.acceleration(w, m);
        for (a, b) in back.iter().zip(w_dot.iter()) {
            assert!((a - b).abs() < 1e-5, "{back:?}");
        }
    }
}
