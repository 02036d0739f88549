//! Propulsion: the four engines' thrust and the force, moments and modal forces it puts on the
//! airframe.
//!
//! Owns the thrust model of the data file: T = η·T_static·f(N1)·σⁿ·(1 − k_M·M), with f the
//! N1 span above windmill to the power of the thrust exponent, σ the density ratio, η the
//! engine's efficiency (loss of efficiency faults); a flamed-out engine gives only its windmill
//! drag, in proportion to the dynamic pressure. The N1 spool dynamics are the actuators' (see
//! `actuators`): here N1 is a given.
//!
//! Guarantees: deterministic to the bit (libm, a fixed order of operations); the data file's
//! exponents (σ^0.75, span²) cost square roots and a product, not a `pow` on every step.

use super::aircraft::{AircraftData, EngineData, EnginePosition};
use super::atmosphere::{Air, RHO0_KGPM3};
use super::state::MODE_COUNT;
use fcc::inputs::{INPUT_COUNT, SURFACE_COUNT};

/// Number of engines.
pub const ENGINE_COUNT: usize = 4;

/// The engines' thrust at one instant and its loads on the airframe.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Thrust {
    /// Thrust of each engine (N).
    pub per_engine_n: [f64; ENGINE_COUNT],
    /// Their sum, along body x (N).
    pub force_n: f64,
    /// Their moment about the centre of gravity (body axes, N·m).
    pub moment_nm: [f64; 3],
    /// Their generalised force on each elastic mode (N).
    pub modal_n: [f64; MODE_COUNT],
}

/// Run constants of the engines.
#[derive(Clone, Debug, PartialEq)]
pub struct Engines {
    data: EngineData,
    /// Each engine's position (the data's, zero where it names none).
    positions: [EnginePosition; ENGINE_COUNT],
    /// Each mode's shape at each engine: its generalised force per newton of thrust.
    modal_shapes: [[f64; ENGINE_COUNT]; MODE_COUNT],
}

impl Engines {
    /// The engines of `aircraft` (checked data); modes beyond the first [`MODE_COUNT`] are
    /// ignored and missing ones are absent (zero).
    pub fn new(aircraft: &AircraftData) -> Self {
        let data = aircraft.engines.clone();
        let positions = core::array::from_fn(|k| {
            data.position.get(k).copied().unwrap_or(EnginePosition {
                x_m: 0.0,
                y_m: 0.0,
                z_m: 0.0,
            })
        });
        let mut modal_shapes = [[0.0; ENGINE_COUNT]; MODE_COUNT];
        for (shape, mode) in modal_shapes.iter_mut().zip(&aircraft.mode) {
            *shape = mode.thrust_shape;
        }
        Self {
            data,
            positions,
            modal_shapes,
        }
    }

    /// Thrust of one engine (N) at N1 fraction `n1` (0 idle, 1 maximum), thrust efficiency
    /// `efficiency`, Mach, density and dynamic pressure. A flamed-out engine gives only its
    /// windmill drag.
    pub fn thrust_n(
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

    /// Every engine's thrust and its loads, with the throttles' N1 fractions and efficiencies
    /// at their inputs' places in `positions` and `efficiency`, at Mach `mach`, density
    /// `density_kgpm3` and dynamic pressure `qbar_pa`.
    #[inline]
    pub fn thrust(
        &self,
        positions: &[f64; INPUT_COUNT],
        efficiency: &[f64; INPUT_COUNT],
        flamed_out: [bool; ENGINE_COUNT],
        mach: f64,
        density_kgpm3: f64,
        qbar_pa: f64,
    ) -> Thrust {
        let mut out = Thrust::default();
        let density_lapse = self.density_lapse(density_kgpm3 / RHO0_KGPM3);
        for (k, (thrust, flamed)) in out
            .per_engine_n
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
                qbar_pa,
                *flamed,
            );
            *thrust = t;
            let p = self.positions[k];
            out.force_n += t;
            // r × (T, 0, 0) = (0, z·T, −y·T).
            out.moment_nm[1] += p.z_m * t;
            out.moment_nm[2] -= p.y_m * t;
            for (m, shape) in out.modal_n.iter_mut().zip(&self.modal_shapes) {
                *m += shape[k] * t;
            }
        }
        out
    }

    /// σ^n, the thrust lapse with the density ratio σ. The data file's n = 0.75 is
    /// √σ·√√σ: two square roots instead of a `pow` on every step.
    #[inline]
    fn density_lapse(&self, sigma: f64) -> f64 {
        if self.data.density_exponent == 0.75 {
            let root = libm::sqrt(sigma);
            root * libm::sqrt(root)
        } else {
            libm::pow(sigma, self.data.density_exponent)
        }
    }

    #[inline]
    fn thrust_with_lapse(
        &self,
        n1: f64,
        efficiency: f64,
        mach: f64,
        density_lapse: f64,
        qbar_pa: f64,
        flamed_out: bool,
    ) -> f64 {
        let e = &self.data;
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
}
