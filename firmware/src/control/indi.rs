//! Incremental nonlinear dynamic inversion (INDI) of the rotational dynamics
//! ([`crate::InnerLoop::Indi`]), the inner loop first flown on a CS-25 aircraft by Grondman et
//! al. (2018), beside the model-based NDI of [`crate::control::ndi`].
//!
//! Where NDI demands M_c = I ν + ω × I ω − M_aero(x) from a model of the airframe's moments,
//! INDI measures what the model would have to know: the angular acceleration the aircraft has
//! now is what the moments acting now produce, so the moment to add is the inertia times the
//! acceleration still missing,
//!
//! ```text
//! M_c = M_0,f + I (ν − ω̇_f),      ν = K (ω_c − ω_f)
//! ```
//!
//! with M_0 = B·u_0 the control moment of the actuators where they are (measured positions,
//! through the on-board effectiveness B) and ω̇_f the derivative of the filtered rates. What
//! the on-board model gets wrong about the airframe (its Cm₀, a damaged surface's moment, a
//! centre-of-gravity shift) is in ω̇ and never needs to be modelled; only B must be roughly
//! right. The loop has integral action of its own (at rest ω̇ = 0, so M_0 settles where
//! I K e = 0), so there is no integrator to wind up against a saturated surface.
//!
//! **The same filter on both signals** (the synchronisation Grondman et al. found decisive):
//! ω and M_0 pass through identical second-order low-passes (and the pitch channel through the
//! same structural notch as NDI's), so ω̇_f and M_0,f describe the same instant and their
//! difference is the moment still missing, not the filters' lag.
//!
//! The fault monitoring's verdicts enter as for NDI, through the roles the reconfiguration
//! gives the distribution: the computer forms u_0 from the measured position of an allocated
//! input and, for an excluded one, the position the reconfiguration trusts (an identified stuck
//! value, a measured runaway) or else its fixed command; the moment of a surface whose position
//! is not known then shows up in ω̇ and is taken up like any other.
//!
//! The filter is a discrete second-order low-pass (ω_n, ζ), integrated by semi-implicit Euler:
//! its derivative state is ω̇_f directly. It starts at its first sample (no transient on
//! engagement); a sample that is not finite leaves it where it was.

use crate::control::effectiveness::Inertia;
use crate::control::ndi::NdiConfig;
use crate::control::structural_filter::{NotchConfigError, RateFilter};

/// Why an INDI configuration was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum IndiConfigError {
    /// A bandwidth is not in (0, 20] rad/s.
    BadBandwidth,
    /// An inertia entry is not positive and finite, or Ixx·Izz ≤ Ixz².
    BadInertia,
    /// The filter's ω_n is not positive and finite, ω_n·T_s is above 0.5 (the discrete filter
    /// would no longer resemble the continuous one), or ζ is not in (0, 2].
    BadFilter,
    /// A structural filter was refused.
    Notch(NotchConfigError),
}

/// The INDI design.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IndiConfig {
    /// The rate loops' bandwidth K (rad/s), its inertia and its structural notches: NDI's.
    pub rate_loop: NdiConfig,
    /// Natural frequency ω_n of the synchronised low-pass (rad/s).
    pub filter_rad_s: f32,
    /// Damping ratio ζ of the low-pass.
    pub filter_damping: f32,
}

impl Default for IndiConfig {
    /// NDI's bandwidths, inertia and notch; the low-pass at 20 rad/s, ζ = 0.7: above the
    /// rate loops (2 rad/s) by a decade and near the surface actuators' 12–20 rad/s, so it
    /// takes out the gyros' noise and the turbulence's fast part without lagging the loops.
    fn default() -> IndiConfig {
        IndiConfig {
            rate_loop: NdiConfig::default(),
            filter_rad_s: 20.0,
            filter_damping: 0.7,
        }
    }
}

/// One channel of the synchronised low-pass: its value and its derivative.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct LowPass {
    value: f32,
    derivative: f32,
    started: bool,
}

impl LowPass {
    fn step(&mut self, input: f32, wn: f32, zeta: f32, ts_s: f32) {
        if !input.is_finite() {
            return;
        }
        if !self.started {
            (self.value, self.derivative, self.started) = (input, 0.0, true);
            return;
        }
        let acceleration = wn * wn * (input - self.value) - 2.0 * zeta * wn * self.derivative;
        self.derivative += ts_s * acceleration;
        self.value += ts_s * self.derivative;
    }
}

/// Three channels of it (roll, pitch, yaw), after the structural notches.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Synchronised {
    notch: RateFilter,
    channels: [LowPass; 3],
}

impl Synchronised {
    fn step(&mut self, input: [f32; 3], config: &IndiConfig, ts_s: f32) {
        let notched = self.notch.filter(input);
        for (channel, x) in self.channels.iter_mut().zip(notched) {
            channel.step(x, config.filter_rad_s, config.filter_damping, ts_s);
        }
    }

    fn values(&self) -> [f32; 3] {
        self.channels.map(|c| c.value)
    }

    fn derivatives(&self) -> [f32; 3] {
        self.channels.map(|c| c.derivative)
    }
}

/// The INDI rate controller with its filters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IncrementalController {
    config: IndiConfig,
    ts_s: f32,
    rates: Synchronised,
    moments: Synchronised,
}

fn inertia_is_valid(i: &Inertia) -> bool {
    let positive = [i.ixx, i.iyy, i.izz]
        .iter()
        .all(|v| v.is_finite() && *v > 0.0);
    positive && i.ixz.is_finite() && i.ixx * i.izz > i.ixz * i.ixz
}

impl IncrementalController {
    /// A controller with a validated configuration, run every `ts_s`.
    pub fn new(config: IndiConfig, ts_s: f32) -> Result<IncrementalController, IndiConfigError> {
        let loops = &config.rate_loop;
        if loops
            .bandwidth_rad_s
            .iter()
            .any(|k| !(k.is_finite() && *k > 0.0 && *k <= 20.0))
        {
            return Err(IndiConfigError::BadBandwidth);
        }
        if !inertia_is_valid(&loops.inertia) {
            return Err(IndiConfigError::BadInertia);
        }
        let (wn, zeta) = (config.filter_rad_s, config.filter_damping);
        let filter_ok = wn.is_finite()
            && wn > 0.0
            && wn * ts_s <= 0.5
            && zeta.is_finite()
            && zeta > 0.0
            && zeta <= 2.0;
        if !filter_ok {
            return Err(IndiConfigError::BadFilter);
        }
        let notch = RateFilter::new(&loops.rate_notch, ts_s).map_err(IndiConfigError::Notch)?;
        let synchronised = Synchronised {
            notch,
            channels: [LowPass::default(); 3],
        };
        Ok(IncrementalController {
            config,
            ts_s,
            rates: synchronised,
            moments: synchronised,
        })
    }

    /// The configuration.
    pub fn config(&self) -> &IndiConfig {
        &self.config
    }

    /// One cycle: the moments M_c (N·m) that make the body `rates` (measured) follow
    /// `rate_command` (rad/s), given `control_moment_nm`, the roll, pitch and yaw moment B·u_0
    /// of the actuators where they are.
    pub fn moments(
        &mut self,
        rates: [f32; 3],
        rate_command: [f32; 3],
        control_moment_nm: [f32; 3],
    ) -> [f32; 3] {
        self.rates.step(rates, &self.config, self.ts_s);
        self.moments
            .step(control_moment_nm, &self.config, self.ts_s);
        let rates_f = self.rates.values();
        let mut missing = [0.0_f32; 3];
        let lanes = missing
            .iter_mut()
            .zip(self.config.rate_loop.bandwidth_rad_s)
            .zip(rate_command.iter().zip(rates_f))
            .zip(self.rates.derivatives());
        for (((m, k), (command, rate)), acceleration) in lanes {
            let nu = k * (command - rate);
            *m = if nu.is_finite() {
                nu - acceleration
            } else {
                -acceleration
            };
        }
        // I·Δω̇ alone: the gyroscopic term ω × Iω is in the measured acceleration already.
        let increment = self.config.rate_loop.inertia.apply(missing);
        let [m0, m1, m2] = self.moments.values();
        let [d0, d1, d2] = increment;
        [m0 + d0, m1 + d1, m2 + d2]
    }
}

#[cfg(test)]
#[allow(clippy::indexing_slicing, clippy::arithmetic_side_effects)] // tests may index
#[path = "indi_tests.rs"]
mod tests;
