//! Aerodynamics: the air-relative velocity and its angles, the coefficient tables at the run's
//! flap setting, the loads of the 20 surfaces, and the aerodynamic forces and moments with the
//! elastic modes' terms.
//!
//! Owns:
//! - the air-relative velocity at each RK4 stage and α, β from it ([`Airflow`]): from `atan2`
//!   and `asin` at a step's first stage, as small turns from those at the later ones;
//! - the coefficient tables interpolated at the current Mach and flap setting (see `aircraft`),
//!   tabulated in Mach once a run ([`MachTable`]), and each surface's effect times its
//!   effective deflection ([`SurfaceLoads`]);
//! - lift and drag in stability axes, side force and moments in body axes, and the modes'
//!   generalised aerodynamic forces (Waszak & Schmidt 1988: CL_η, Cm_η, Cl_η and the data
//!   file's Q terms). The α̇ term is exact: the forces do not depend on α̇, so the integrator
//!   knows ẇ before it asks for the pitching moment ([`Aerodynamics::moments`]).
//!
//! Guarantees: deterministic to the bit (libm for every transcendental function, a fixed order
//! of operations); the tabulated coefficients and effects equal the direct interpolation of
//! the data to rounding.

use super::aircraft::{AeroPoint, AircraftData, ModeKind};
use super::state::MODE_COUNT;
use fcc::inputs::{Input, InputKind, INPUT_COUNT, SURFACE_COUNT};

/// Number of load components a surface produces: CL, CD, CY, Cl, Cm, Cn, and one generalised
/// force coefficient per mode.
const LOAD_COUNT: usize = 6 + MODE_COUNT;

/// Sums of surface loads (coefficients) at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Loads([f64; LOAD_COUNT]);

impl Loads {
    /// The mean of `a` and `b`: the loads at a step's midpoint.
    #[inline]
    pub(super) fn mid(a: &Loads, b: &Loads) -> Loads {
        let mut out = [0.0; LOAD_COUNT];
        for (o, (x, y)) in out.iter_mut().zip(a.0.iter().zip(b.0.iter())) {
            *o = 0.5 * (x + y);
        }
        Loads(out)
    }
}

/// The aerodynamic terms of one elastic mode.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct ModeAero {
    q_eta_dot: f64,
    q_alpha: f64,
    q_q: f64,
    q_p: f64,
    cl_eta: f64,
    cm_eta: f64,
    cll_eta: f64,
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
    fn new(aerodynamics: &Aerodynamics, aircraft: &AircraftData, flaps_deg: f64) -> Self {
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
                let effects = aerodynamics.surface_effects(&aero);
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
    #[inline]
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
    #[inline]
    pub fn at(&self, t: f64) -> Loads {
        Loads(core::array::from_fn(|k| {
            self.at_point[k] + t * self.to_next[k]
        }))
    }

    /// True when these are the loads of `effective` in `bracket`.
    #[inline]
    pub(super) fn holds(&self, bracket: usize, effective: &[f64; INPUT_COUNT]) -> bool {
        self.bracket == bracket && self.deflections_rad[..] == effective[..SURFACE_COUNT]
    }
}

/// The air-relative direction at a step's first RK4 stage, from which the later stages find
/// α and β as small turns instead of by `atan2` and `asin`.
#[derive(Clone, Copy, Debug)]
pub(super) struct AngleReference {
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

/// The air-relative velocity (body axes) at one instant and the angles it makes with the body.
#[derive(Clone, Copy, Debug)]
pub(super) struct Airflow {
    /// Air-relative velocity along body x (m/s).
    pub ua: f64,
    /// Air-relative velocity along body y (m/s).
    pub va: f64,
    /// Air-relative velocity along body z (m/s).
    pub wa: f64,
    /// u² + w² (m²/s²).
    pub v_xz2: f64,
    /// V² = u² + v² + w² (m²/s²).
    pub v2: f64,
    /// True airspeed V (m/s).
    pub v: f64,
    /// 1/max(V, 1 m/s) (s/m).
    pub inv_v: f64,
    /// √(u² + w²) (m/s).
    pub v_xz: f64,
    /// Angle of attack (rad).
    pub alpha: f64,
    /// Sideslip (rad).
    pub beta: f64,
}

impl Airflow {
    /// The flow of a body moving at `vel` through air moving at `air` (both body axes, m/s).
    /// Without `reference`, α and β come from `atan2` and `asin`; with one (an earlier stage of
    /// the same step), as a small turn from its angles (the same angles to rounding).
    #[inline(always)]
    pub(super) fn new(vel: [f64; 3], air: [f64; 3], reference: Option<&AngleReference>) -> Self {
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
        Self {
            ua,
            va,
            wa,
            v_xz2,
            v2,
            v,
            inv_v,
            v_xz,
            alpha,
            beta,
        }
    }

    /// The reference later stages of the step turn from.
    #[inline(always)]
    pub(super) fn reference(&self) -> AngleReference {
        AngleReference {
            ua: self.ua,
            wa: self.wa,
            va: self.va,
            v_xz: self.v_xz,
            alpha: self.alpha,
            beta: self.beta,
        }
    }

    /// α̇ (rad/s) with the body's acceleration `vel_dot` (m/s², the wind held over the step).
    #[inline(always)]
    pub(super) fn alpha_rate(&self, vel_dot: [f64; 3]) -> f64 {
        (self.ua * vel_dot[2] - self.wa * vel_dot[0]) / self.v_xz2.max(1.0)
    }
}

/// The aerodynamic forces at one instant, and what the moments that follow them share.
#[derive(Clone, Copy, Debug)]
pub(super) struct AeroForces {
    /// q̄·S (N).
    pub qs: f64,
    /// c/(2V) (s), for α̇'s non-dimensional rate.
    pub half_c_over_v: f64,
    /// p̂ = p·b/(2V).
    pub p_hat: f64,
    /// q̂ = q·c/(2V).
    pub q_hat: f64,
    /// r̂ = r·b/(2V).
    pub r_hat: f64,
    /// The modes' pitching moment coefficient Σ Cm_η·η.
    pub cm_eta: f64,
    /// The modes' rolling moment coefficient Σ Cl_η·η.
    pub cll_eta: f64,
    /// Aerodynamic force along body x, y, z (N).
    pub force_n: [f64; 3],
    /// Generalised aerodynamic force of each mode (N).
    pub modal_n: [f64; MODE_COUNT],
}

/// Run constants of the aerodynamics: geometry, the modes' aerodynamic terms, the surfaces and
/// the coefficient tables at one flap setting.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Aerodynamics {
    s_m2: f64,
    b_m: f64,
    c_m: f64,
    modes: [ModeAero; MODE_COUNT],
    /// The coefficients and surface effects at this flap setting, tabulated in Mach.
    mach_table: MachTable,
    /// Per surface: (group kind, station y, x arm, share, spoiler lift, spoiler drag) and the
    /// mode shapes φ_i at its station.
    surfaces: [SurfaceConstants; SURFACE_COUNT],
}

impl Aerodynamics {
    /// The aerodynamics of `aircraft` (checked data) with flaps at `flaps_deg`; modes beyond the
    /// first [`MODE_COUNT`] are ignored and missing ones are absent (zero).
    pub(super) fn new(aircraft: &AircraftData, flaps_deg: f64) -> Self {
        let half_span = 0.5 * aircraft.geometry.wing_span_m;
        let mut modes = [ModeAero::default(); MODE_COUNT];
        let mut kinds = [None; MODE_COUNT];
        for (k, mode) in aircraft.mode.iter().take(MODE_COUNT).enumerate() {
            modes[k] = ModeAero {
                q_eta_dot: mode.q_eta_dot,
                q_alpha: mode.q_alpha,
                q_q: mode.q_q,
                q_p: mode.q_p,
                cl_eta: mode.cl_eta,
                cm_eta: mode.cm_eta,
                cll_eta: mode.cll_eta,
            };
            kinds[k] = Some(mode.kind);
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
        let mut aerodynamics = Self {
            s_m2: aircraft.geometry.wing_area_m2,
            b_m: aircraft.geometry.wing_span_m,
            c_m: aircraft.geometry.mean_chord_m,
            modes,
            mach_table: MachTable { points: Vec::new() },
            surfaces,
        };
        aerodynamics.mach_table = MachTable::new(&aerodynamics, aircraft, flaps_deg);
        aerodynamics
    }

    /// ½·ρ·S (kg/m) at density `density_kgpm3`: the dynamic pressure times the wing area is
    /// this times V².
    #[inline]
    pub(super) fn half_rho_s_kgpm(&self, density_kgpm3: f64) -> f64 {
        0.5 * density_kgpm3 * self.s_m2
    }

    /// The coefficients at `mach` into `aero`, and the Mach table's bracket and fraction there
    /// (for the surface effects).
    #[inline]
    pub(super) fn coefficients_at(&self, mach: f64, aero: &mut AeroPoint) -> (usize, f64) {
        self.mach_table.at(mach, aero)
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

    /// The surface loads of the effective deflections `effective` (rad) in Mach bracket
    /// `bracket` into `out`.
    pub(super) fn surface_loads_in(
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

    /// The aerodynamic forces of the flow `flow` at the coefficients `a` and surface loads
    /// `loads`, with ½·ρ·S `half_rho_s_kgpm`, body rates `omega` and the modes at `eta`,
    /// `eta_dot`.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    pub(super) fn forces(
        &self,
        a: &AeroPoint,
        loads: &Loads,
        flow: &Airflow,
        half_rho_s_kgpm: f64,
        omega: [f64; 3],
        eta: &[f64; MODE_COUNT],
        eta_dot: &[f64; MODE_COUNT],
    ) -> AeroForces {
        let l = &loads.0;
        let (alpha, beta, inv_v) = (flow.alpha, flow.beta, flow.inv_v);
        let qs = half_rho_s_kgpm * flow.v2;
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
        let inv_v_xz = 1.0 / flow.v_xz.max(1e-9);
        let (sa, ca) = (flow.wa * inv_v_xz, flow.ua * inv_v_xz);
        let modal_n = core::array::from_fn(|k| {
            let m = &self.modes[k];
            qs * (m.q_alpha * alpha
                + m.q_eta_dot * eta_dot[k] * inv_v
                + m.q_q * q_hat
                + m.q_p * p_hat
                + l[6 + k])
        });
        AeroForces {
            qs,
            half_c_over_v,
            p_hat,
            q_hat,
            r_hat,
            cm_eta,
            cll_eta,
            force_n: [
                qs * (-cd * ca + cl * sa),
                qs * cy,
                qs * (-cd * sa - cl * ca),
            ],
            modal_n,
        }
    }

    /// The aerodynamic moments about body x, y, z (N·m) of the flow `flow` with its forces
    /// `forces`, at the coefficients `a` and surface loads `loads`, with α̇ `alpha_dot`.
    #[inline(always)]
    pub(super) fn moments(
        &self,
        a: &AeroPoint,
        loads: &Loads,
        flow: &Airflow,
        forces: &AeroForces,
        alpha_dot: f64,
    ) -> [f64; 3] {
        let l = &loads.0;
        let f = forces;
        let (alpha, beta) = (flow.alpha, flow.beta);
        let alpha_dot_hat = alpha_dot * f.half_c_over_v;
        let cm = a.cm0
            + a.cm_alpha * alpha
            + a.cm_q * f.q_hat
            + a.cm_alpha_dot * alpha_dot_hat
            + l[4]
            + f.cm_eta;
        let cll = a.cl_beta * beta + a.cl_p * f.p_hat + a.cl_r * f.r_hat + l[3] + f.cll_eta;
        let cn = a.cn_beta * beta + a.cn_p * f.p_hat + a.cn_r * f.r_hat + l[5];
        let (b, c) = (self.b_m, self.c_m);
        [f.qs * b * cll, f.qs * c * cm, f.qs * b * cn]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mach_table_reproduces_the_data_interpolation_and_the_surface_effects() {
        // The tables are piecewise linear in Mach at any flap angle (see `MachTable`), so the
        // tabulated coefficients and effects equal the direct interpolation to rounding, at
        // breakpoints, between them, between flap settings and beyond the ends.
        let data = AircraftData::b747().expect("data");
        for flaps in [0.0, 12.5, 30.0] {
            let model = Aerodynamics::new(&data, flaps);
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
