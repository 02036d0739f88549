//! System-wide monitoring of the control surfaces' effectiveness: a damaged surface keeps its
//! position, so the component-level channels cannot see it; its loss of effect shows only in
//! how the aircraft answers the surfaces.
//!
//! Each FCC step, [`DamageMonitor::update`]:
//! 1. **generates the moment residual** of each axis, in angular acceleration (rad/s²):
//!    z = H[I·ω̇ + ω×Iω − M_bare(α, β, ω)] − Σ_j s_j·H[δ_j], the moment the aircraft shows
//!    less the moment the on-board model gives for the measured surface positions δ_j, with
//!    each input's signature s_j ([`signature`]) and every signal through the same band pass
//!    H ([`filter`]): ω̇ is s·H of the rates, never a raw difference. The band's high pass
//!    takes out what the model cannot know and the outer loops trim away (Cm₀, an engine's
//!    asymmetry, a slow model error); its low pass the sensor noise and the elastic modes.
//!    The bare airframe's stability and damping terms are the NDI's model, from the measured
//!    vanes, so a gust's moment is mostly modelled;
//! 2. **estimates each group's effectiveness** ([`SurfaceGroup`]): under the hypothesis that
//!    group g alone lost a fraction of its effect, z = θ_g·φ_g + noise with φ_g = Σ_{j∈g}
//!    s_j·H[δ_j], so θ_g is a least-squares fit over the three axes with exponential
//!    forgetting (window [`DamageConfig::window_s`]), the factor is k_g = 1 + θ_g, its
//!    variance the fit's residual variance over the fit's energy, inflated by the number of
//!    samples per independent sample of the band (f_s/(2·f_lp));
//! 3. **decides**: a group is indicated when its deflection is excited (RMS in the band ≥
//!    [`DamageConfig::min_excitation`] of its travel: otherwise its verdict is "not enough
//!    excitation"), its factor is at most [`DamageConfig::factor_threshold`] and its loss at
//!    least [`DamageConfig::significance`] standard deviations;
//! 4. **isolates** by the hypotheses' likelihoods: the best-fitting indicated group is the
//!    damaged one when its fit beats every other group's by [`DamageConfig::isolation_margin`]
//!    (the difference of two χ² statistics) for [`DamageConfig::dwell_s`], its factor known
//!    to [`DamageConfig::identification_sigma`]. Then it is
//!    **identified** as a loss of efficiency with its factor; the verdict is latched (damage
//!    does not heal) and its factor refined while the group stays excited. An indication
//!    that no single group explains for [`DamageConfig::unexplained_s`] (two groups that the
//!    flight moved alike) is the defined action: the candidates are reported detected and
//!    [`DamageMonitor::unexplained`] set, nothing is reconfigured on a guess.
//!
//! The residual is the signature matrix made quantitative: each group's signature is the
//! column of axes it moves, and the decision vector has a row per group, beyond the one row
//! per actuator of the component channels. A group whose input a component channel finds
//! faulty is not judged (its measured position is not what the surface does), nor its mirror
//! (which is judged against it).
//!
//! Guarantees: allocation free, bounded work, no panic whatever the inputs; a cycle without
//! measured rates or a flight condition holds the estimates and restarts the settling.

pub mod config;
mod decide;
pub mod filter;
pub mod signature;
#[cfg(test)]
mod tests;

use crate::control::effectiveness::{
    aero_moments_nm, Derivatives, Effectiveness, FlightCondition, INERTIA_747,
};
use crate::fdd::identification::IdentifiedFault;
use crate::fdd::system::ChannelStatus;
use crate::health::{FaultType, HealthState};
use crate::inputs::{Input, PerInput};
use crate::time::Instant;
pub use config::{DamageConfig, DamageConfigError};
use filter::{Band, BandDesign};
pub use signature::{SurfaceGroup, GROUP_COUNT};

/// One group's verdict and estimate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GroupStatus {
    /// The group.
    pub group: SurfaceGroup,
    /// Healthy, detected (indicated, not isolated) or identified (damaged, latched).
    pub state: HealthState,
    /// The group's own estimated effectiveness factor k = 1 + θ (1 healthy, 0 no effect
    /// left), from the fit of this group alone: a damaged surface's mirror shows a share of
    /// its loss here (the two roll alike), which the pair's fit of the decision does not; NaN
    /// before the group has moved at all.
    pub factor: f32,
    /// The factor's standard deviation.
    pub sigma: f32,
    /// RMS of the group's filtered deflection over the window, as a fraction of its travel.
    pub excitation: f32,
    /// The damaged group's factor, once identified (refined while the group is excited).
    pub identified: Option<f32>,
    /// When it was first indicated (this episode, or the damage's).
    pub t_detected: Option<Instant>,
    /// When it was isolated and identified.
    pub t_isolated: Option<Instant>,
}

impl GroupStatus {
    const fn new(group: SurfaceGroup) -> GroupStatus {
        GroupStatus {
            group,
            state: HealthState::Healthy,
            factor: f32::NAN,
            sigma: f32::INFINITY,
            excitation: 0.0,
            identified: None,
            t_detected: None,
            t_isolated: None,
        }
    }
}

/// What the monitor reads each cycle: the flight condition, the on-board effectiveness there,
/// the measured rates and vanes, the measured positions.
#[derive(Clone, Copy, Debug)]
pub struct DamageInputs<'a> {
    /// The flight condition (dynamic pressure, Mach, airspeed).
    pub condition: &'a FlightCondition,
    /// The on-board effectiveness at it.
    pub effectiveness: &'a Effectiveness,
    /// α and β (rad).
    pub alpha_rad: f32,
    /// β (rad).
    pub beta_rad: f32,
    /// Body rates p, q, r (rad/s), measured (not an estimate).
    pub rates_rad_s: [f32; 3],
    /// The measured positions.
    pub positions: &'a PerInput<f32>,
    /// Inputs a component channel finds faulty: their groups are not judged.
    pub faulty: &'a PerInput<bool>,
    /// Each input's travel now (min, max): the excitation is a fraction of it (the rudder's
    /// narrows with airspeed).
    pub travel: &'a PerInput<(f32, f32)>,
}

/// The fit sums of one group, with forgetting.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Sums {
    /// Σ φ·φ.
    pp: f32,
    /// Σ z·φ.
    zp: f32,
    /// Σ φ·φ_mirror, with the mirror group's φ (zero for a group without one).
    pm: f32,

    /// Mean square filtered deflection over travel².
    excitation: f32,
}

/// The surface-damage monitor.
#[derive(Clone, Debug)]
pub struct DamageMonitor {
    config: DamageConfig,
    /// The forgetting factor λ = exp(−Ts/window).
    forget: f32,
    /// Samples per independent sample of the band.
    inflation: f32,
    rate_bands: [Band; 3],
    moment_bands: [Band; 3],
    input_bands: PerInput<Band>,
    /// This cycle's filtered positions H[δ_j].
    filtered: PerInput<f32>,
    sums: [Sums; GROUP_COUNT],
    /// Σ z·z over the three axes, and the forgetting-weighted sample count.
    zz: f32,
    count: f32,

    groups: [GroupStatus; GROUP_COUNT],
    residual: [f32; 3],
    started: Option<Instant>,
    candidate: Option<(SurfaceGroup, Instant)>,
    indicated_since: Option<Instant>,
    decision: u16,
    unexplained: bool,
}

/// Rates over which a group's deflection, and the residual, are judged: a unit of the
/// moment's axis in angular acceleration.
fn axis_scale(condition: &FlightCondition) -> [f32; 3] {
    let unit = signature::coefficient_unit_nm(condition.dynamic_pressure_pa);
    let i = INERTIA_747;
    [unit[0] / i.ixx, unit[1] / i.iyy, unit[2] / i.izz]
}

impl DamageMonitor {
    /// A monitor of `config` at sample time `ts_s`.
    pub fn new(config: &DamageConfig, ts_s: f32) -> Result<DamageMonitor, DamageConfigError> {
        config.validate(ts_s)?;
        let design = BandDesign::new(config.high_pass_hz, config.low_pass_hz, ts_s);
        Ok(DamageMonitor {
            config: *config,
            forget: libm::expf(-ts_s / config.window_s),
            inflation: (0.5 / (ts_s * config.low_pass_hz)).max(1.0),
            rate_bands: [design.band_derivative(); 3],
            moment_bands: [design.band(); 3],
            input_bands: PerInput::splat(design.band()),
            filtered: PerInput::splat(0.0),
            sums: [Sums::default(); GROUP_COUNT],
            zz: 0.0,
            count: 0.0,

            groups: SurfaceGroup::ALL.map(GroupStatus::new),
            residual: [0.0; 3],
            started: None,
            candidate: None,
            indicated_since: None,
            decision: 0,
            unexplained: false,
        })
    }

    /// Each group's verdict, in [`SurfaceGroup::ALL`] order.
    pub fn groups(&self) -> &[GroupStatus; GROUP_COUNT] {
        &self.groups
    }

    /// The groups indicated this cycle (bit [`SurfaceGroup::index`]).
    pub fn decision(&self) -> u16 {
        self.decision
    }

    /// An indication no single group explains has lasted past its limit.
    pub fn unexplained(&self) -> bool {
        self.unexplained
    }

    /// This cycle's moment residual per axis (rad/s²).
    pub fn residual(&self) -> [f32; 3] {
        self.residual
    }

    /// Holds everything: no measured rates or no flight condition this cycle. The filters
    /// start again from the next valid cycle's values.
    pub fn hold(&mut self) {
        self.started = None;
        self.candidate = None;
    }

    /// Runs one cycle at `now`.
    pub fn update(&mut self, now: Instant, inputs: &DamageInputs<'_>) {
        let finite = inputs.rates_rad_s.iter().all(|v| v.is_finite())
            && inputs.alpha_rad.is_finite()
            && inputs.beta_rad.is_finite()
            && inputs.positions.iter().all(|v| v.is_finite());
        if !finite {
            self.hold();
            return;
        }
        let scale = axis_scale(inputs.condition);
        let cn_da = Derivatives::at_mach(inputs.condition.mach).cn_da;
        let signatures = PerInput::from_fn(|input| {
            let s = signature::signature(inputs.effectiveness, cn_da, input);
            [s[0] * scale[0], s[1] * scale[1], s[2] * scale[2]]
        });
        let other = self.other_moments(inputs);
        let start = self.started.is_none();
        if start {
            self.settle(inputs, other);
            self.started = Some(now);
        }
        let z = self.residual_of(inputs, &signatures, other);
        self.residual = z;
        if start {
            return;
        }
        self.accumulate(&signatures, inputs.travel, z);
        self.decide(now, inputs.faulty);
    }

    /// ω × I·ω − M_bare (N·m): the moments besides the surfaces' that the model knows.
    fn other_moments(&self, inputs: &DamageInputs<'_>) -> [f32; 3] {
        let w = inputs.rates_rad_s;
        let iw = INERTIA_747.apply(w);
        let gyro = [
            w[1] * iw[2] - w[2] * iw[1],
            w[2] * iw[0] - w[0] * iw[2],
            w[0] * iw[1] - w[1] * iw[0],
        ];
        let bare = aero_moments_nm(inputs.condition, inputs.alpha_rad, inputs.beta_rad, w);
        [gyro[0] - bare[0], gyro[1] - bare[1], gyro[2] - bare[2]]
    }

    fn settle(&mut self, inputs: &DamageInputs<'_>, other: [f32; 3]) {
        for ((band, moment), (w, m)) in self
            .rate_bands
            .iter_mut()
            .zip(self.moment_bands.iter_mut())
            .zip(inputs.rates_rad_s.iter().zip(other.iter()))
        {
            band.settle(*w);
            moment.settle(*m);
        }
        for (band, position) in self.input_bands.iter_mut().zip(inputs.positions.iter()) {
            band.settle(*position);
        }
    }

    /// z = H[I·ω̇ + ω×Iω − M_bare] − Σ s_j·H[δ_j], per axis in rad/s² (the filters advance).
    fn residual_of(
        &mut self,
        inputs: &DamageInputs<'_>,
        signatures: &PerInput<[f32; 3]>,
        other: [f32; 3],
    ) -> [f32; 3] {
        let mut w_dot = [0.0; 3];
        let mut m = [0.0; 3];
        for (k, (band, moment)) in self
            .rate_bands
            .iter_mut()
            .zip(self.moment_bands.iter_mut())
            .enumerate()
        {
            if let (Some(w), Some(o), Some(d), Some(mk)) = (
                inputs.rates_rad_s.get(k),
                other.get(k),
                w_dot.get_mut(k),
                m.get_mut(k),
            ) {
                *d = band.step(*w);
                *mk = moment.step(*o);
            }
        }
        let i = INERTIA_747;
        let measured = i.apply(w_dot);
        // The moments in rad/s² of each axis' own inertia, as the signatures are.
        let mut z = [
            measured[0] / i.ixx + m[0] / i.ixx,
            measured[1] / i.iyy + m[1] / i.iyy,
            measured[2] / i.izz + m[2] / i.izz,
        ];
        let lanes = self
            .input_bands
            .iter_mut()
            .zip(self.filtered.iter_mut())
            .zip(inputs.positions.iter().zip(signatures.iter()));
        for ((band, filtered), (position, s)) in lanes {
            let x = band.step(*position);
            *filtered = x;
            for (za, sa) in z.iter_mut().zip(s) {
                *za -= sa * x;
            }
        }
        z
    }

    /// The groups' fit sums and excitation, with forgetting.
    fn accumulate(
        &mut self,
        signatures: &PerInput<[f32; 3]>,
        travel: &PerInput<(f32, f32)>,
        z: [f32; 3],
    ) {
        let lambda = self.forget;
        let mut phi = [[0.0_f32; 3]; GROUP_COUNT];
        let mut deflection = [(0.0_f32, 0_u8); GROUP_COUNT];
        for (((input, x), s), (min, max)) in Input::ALL
            .iter()
            .zip(self.filtered.iter())
            .zip(signatures.iter())
            .zip(travel.iter())
        {
            let Some(g) = SurfaceGroup::of(*input).map(SurfaceGroup::index) else {
                continue;
            };
            let x = *x;
            if let (Some(p), Some(d)) = (phi.get_mut(g), deflection.get_mut(g)) {
                for (pa, sa) in p.iter_mut().zip(s) {
                    *pa += sa * x;
                }
                let travel = (max - min).max(1e-6);
                d.0 += (x / travel) * (x / travel);
                d.1 = d.1.saturating_add(1);
            }
        }
        self.zz = lambda * self.zz + z.iter().map(|v| v * v).sum::<f32>();
        self.count = lambda * self.count + 1.0;
        for (((sums, p), (square, n)), group) in self
            .sums
            .iter_mut()
            .zip(phi)
            .zip(deflection)
            .zip(SurfaceGroup::ALL)
        {
            let pp: f32 = p.iter().map(|v| v * v).sum();
            let zp: f32 = p.iter().zip(z).map(|(a, b)| a * b).sum();
            let mirror = group.mirror().and_then(|m| phi.get(m.index()));
            let pm: f32 = mirror.map_or(0.0, |q| p.iter().zip(q).map(|(a, b)| a * b).sum());
            sums.pp = lambda * sums.pp + pp;
            sums.zp = lambda * sums.zp + zp;
            sums.pm = lambda * sums.pm + pm;
            let mean = square / f32::from(n.max(1));
            sums.excitation = lambda * sums.excitation + (1.0 - lambda) * mean;
        }
    }
}

/// A factor's standard deviation at which its identification's confidence reaches zero.
pub const CONFIDENCE_SIGMA: f32 = 0.2;

/// Writes a group's verdict into the status of one of its inputs' channels, whose own
/// (component-level) verdict is healthy: detected while indicated, identified as a loss of
/// efficiency once damaged, with the group's event times. The confidence is
/// 1 − σ/[`CONFIDENCE_SIGMA`].
pub fn speak_through(status: &mut ChannelStatus, group: &GroupStatus) {
    match (group.state, group.identified, group.t_isolated) {
        (HealthState::Identified, Some(factor), Some(at)) => {
            status.state = HealthState::Identified;
            status.decision = true;
            status.indicated = true;
            status.identified = Some(IdentifiedFault {
                fault_type: FaultType::LossOfEfficiency,
                value: factor,
                frequency_hz: 0.0,
                stop_position: 0.0,
                clipped: false,
                confidence: (1.0 - group.sigma / CONFIDENCE_SIGMA).clamp(0.0, 1.0),
                confident: true,
                at,
            });
            status.t_detected = group.t_detected;
            status.t_isolated = Some(at);
            status.t_identified = Some(at);
            status.t_cleared = None;
        }
        (HealthState::Detected, _, _) => {
            status.state = HealthState::Detected;
            status.decision = true;
            status.t_detected = group.t_detected;
        }
        _ => {}
    }
}
