//! The damage monitor's decision, isolation and identification from the fit sums (steps 3 and
//! 4 of [`super`]).

use super::{DamageMonitor, GroupStatus, SurfaceGroup, GROUP_COUNT};
use crate::health::HealthState;
use crate::inputs::{Input, PerInput};
use crate::time::Instant;

/// One group's fit this cycle.
#[derive(Clone, Copy, Debug, Default)]
struct Fit {
    /// θ = Σzφ/Σφφ.
    theta: f32,
    /// The fit's reduction of Σz², Λ = (Σzφ)²/Σφφ.
    gain: f32,
    /// θ's standard deviation.
    sigma: f32,
    /// The variance unit of the χ² statistics: the residual variance per axis-sample after
    /// this fit, times the band's inflation.
    unit: f32,
    /// RMS of the filtered deflection over travel.
    rms: f32,
    excited: bool,
    indicated: bool,
}

/// A factor is refined once its standard deviation is below this.
const REFINE_SIGMA: f32 = 0.05;

impl DamageMonitor {
    fn fit(&self, g: usize) -> Fit {
        let Some(sums) = self.sums.get(g) else {
            return Fit::default();
        };
        let rms = libm::sqrtf(sums.excitation.max(0.0));
        let excited = rms >= self.config.min_excitation;
        if !(sums.pp > 0.0 && sums.pp.is_finite() && self.count > 0.0) {
            return Fit {
                theta: f32::NAN,
                sigma: f32::INFINITY,
                rms,
                excited,
                ..Fit::default()
            };
        }
        let theta = sums.zp / sums.pp;
        let gain = sums.zp * theta;
        let unit = (self.zz - gain).max(0.0) / (3.0 * self.count) * self.inflation;
        let sigma = libm::sqrtf(unit / sums.pp);
        let c = &self.config;
        let indicated =
            excited && 1.0 + theta <= c.factor_threshold && -theta >= c.significance * sigma;
        Fit {
            theta,
            gain,
            sigma,
            unit,
            rms,
            excited,
            indicated,
        }
    }

    /// Steps 3 and 4: indications, isolation by the best fit, identification, latching.
    pub(super) fn decide(&mut self, now: Instant, faulty: &PerInput<bool>) {
        let settled = self
            .started
            .is_some_and(|t| now.micros_since(t) as f32 * 1e-6 >= self.config.settle_s);
        let enabled = self.config.enabled && settled;
        let mut judged = [true; GROUP_COUNT];
        for (input, bad) in Input::ALL.iter().zip(faulty.iter()) {
            if let Some(slot) = SurfaceGroup::of(*input).and_then(|g| judged.get_mut(g.index())) {
                *slot &= !*bad;
            }
        }
        // A group is judged against its mirror: with the mirror faulty (floating, stuck,
        // excluded), the two no longer move alike and the test of asymmetry means nothing.
        let own = judged;
        for (slot, group) in judged.iter_mut().zip(SurfaceGroup::ALL) {
            let mirror = group.mirror().and_then(|m| own.get(m.index()).copied());
            *slot &= mirror.unwrap_or(true);
        }
        let mut fits: [Fit; GROUP_COUNT] = core::array::from_fn(|g| self.fit(g));
        let asymmetric: [bool; GROUP_COUNT] = core::array::from_fn(|g| self.asymmetric(g));
        for (fit, asymmetric) in fits.iter_mut().zip(asymmetric) {
            fit.indicated &= asymmetric;
        }
        let mut decision = 0_u16;
        let mut best: Option<usize> = None;
        for (g, fit) in fits.iter().enumerate() {
            let counts = fit.indicated && enabled && judged.get(g).copied().unwrap_or(false);
            if counts {
                decision |= 1 << g;
                let better = best
                    .and_then(|b| fits.get(b))
                    .is_none_or(|b| fit.gain > b.gain);
                if better {
                    best = Some(g);
                }
            }
        }
        self.decision = decision;
        let sigma_limit = self.config.identification_sigma;
        let unique = best.filter(|&b| {
            self.isolates(b, &fits) && fits.get(b).is_some_and(|f| f.sigma <= sigma_limit)
        });
        self.update_candidate(now, unique);
        let isolated = match self.candidate {
            Some((group, since))
                if now.micros_since(since) as f32 * 1e-6 >= self.config.dwell_s =>
            {
                Some(group.index())
            }
            _ => None,
        };
        for (g, (status, fit)) in self.groups.iter_mut().zip(fits.iter()).enumerate() {
            judge(
                status,
                fit,
                now,
                decision & (1 << g) != 0,
                isolated == Some(g),
            );
        }
        self.indicated_since = match (decision != 0 && isolated.is_none(), self.indicated_since) {
            (false, _) => None,
            (true, None) => Some(now),
            (true, since) => since,
        };
        self.unexplained = self
            .indicated_since
            .is_some_and(|t| now.micros_since(t) as f32 * 1e-6 >= self.config.unexplained_s);
    }

    /// Whether group `g`'s loss stands out from its mirror's (a group without a mirror always
    /// does). The two are fitted together, z = θ_g·φ_g + θ_m·φ_m: a surface and its mirror
    /// roll the aircraft alike and differ only in their cross-axis moments, so each one's
    /// lone fit takes a share of the other's loss, the pair's fit does not. The loss stands
    /// out when θ_m − θ_g ≥ asymmetry, by `asymmetry_significance` standard deviations of the
    /// difference.
    fn asymmetric(&self, g: usize) -> bool {
        let mirror = SurfaceGroup::ALL.get(g).and_then(|group| group.mirror());
        let (Some(a), Some(b)) = (
            self.sums.get(g),
            mirror.and_then(|m| self.sums.get(m.index())),
        ) else {
            return true;
        };
        let det = a.pp * b.pp - a.pm * a.pm;
        let separable = det > 1e-6 * a.pp * b.pp;
        if !separable {
            // The two move so alike that the pair cannot be told apart.
            return false;
        }
        let theta_g = (b.pp * a.zp - a.pm * b.zp) / det;
        let theta_m = (a.pp * b.zp - a.pm * a.zp) / det;
        let gain = theta_g * a.zp + theta_m * b.zp;
        let unit = (self.zz - gain).max(0.0) / (3.0 * self.count) * self.inflation;
        // var(θ_m − θ_g) from the pair's covariance unit·[[b.pp, −pm], [−pm, a.pp]]/det.
        let variance = unit * (a.pp + b.pp + 2.0 * a.pm) / det;
        let difference = theta_m - theta_g;
        difference >= self.config.asymmetry
            && difference >= self.config.asymmetry_significance * libm::sqrtf(variance)
    }

    /// Whether group `b`'s fit beats every other loss hypothesis by the isolation margin. A
    /// group that would explain the residual only by gaining effect is no rival: damage does
    /// not make a surface stronger, and the mirror of a damaged surface (whose cross-axis
    /// moments have the other sign) explains it just so.
    fn isolates(&self, b: usize, fits: &[Fit; GROUP_COUNT]) -> bool {
        let Some(best) = fits.get(b) else {
            return false;
        };
        let unit = best.unit.max(f32::MIN_POSITIVE);
        fits.iter()
            .enumerate()
            .filter(|(h, fit)| *h != b && fit.theta < 0.0)
            .all(|(_, h)| (best.gain - h.gain) / unit >= self.config.isolation_margin)
    }

    fn update_candidate(&mut self, now: Instant, unique: Option<usize>) {
        let group = unique.and_then(|g| SurfaceGroup::ALL.get(g).copied());
        self.candidate = match (group, self.candidate) {
            (None, _) => None,
            (Some(g), Some((c, since))) if c == g => Some((c, since)),
            (Some(g), _) => Some((g, now)),
        };
    }
}

/// One group's state this cycle from its fit, whether it is indicated, and whether it is the
/// group isolated now.
fn judge(status: &mut GroupStatus, fit: &Fit, now: Instant, indicated: bool, isolated: bool) {
    status.factor = 1.0 + fit.theta;
    status.sigma = fit.sigma;
    status.excitation = fit.rms;
    if status.identified.is_some() {
        // Latched; refined while the group shows its effect clearly.
        if fit.excited && fit.sigma <= REFINE_SIGMA && fit.theta.is_finite() {
            status.identified = Some((1.0 + fit.theta).clamp(0.0, 1.0));
        }
        return;
    }
    if isolated && fit.theta.is_finite() {
        status.state = HealthState::Identified;
        status.identified = Some((1.0 + fit.theta).clamp(0.0, 1.0));
        status.t_isolated = Some(now);
        status.t_detected = status.t_detected.or(Some(now));
    } else if indicated {
        if status.state != HealthState::Detected {
            status.t_detected = Some(now);
        }
        status.state = HealthState::Detected;
    } else {
        status.state = HealthState::Healthy;
    }
}
