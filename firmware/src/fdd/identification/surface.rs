//! The identification classes of a control surface (source document section 2.3, issue 16
//! item 1): what an isolated surface's fault is, from its measured position u_ac and its
//! model's prediction ŷ over two windows — the *short* one, the configured identification
//! window at the FCC rate, and the *long* one, block means over up to ten seconds since
//! detection, which slow faults need (a 0.05°/s runaway moves less than the sensor noise in
//! one second; a 0.3 Hz oscillation needs 5 s for 1.5 periods).
//!
//! The classes, tested in this order on each evaluation:
//! 1. **at rest** (u_ac's standard deviation over the short window within the noise
//!    tolerance σ_tol) at p:
//!    - **runaway then stuck**: before it came to rest the surface moved along a straight
//!      line into p (at a stop, or jammed there). Size: the rate, and p.
//!    - **stuck**: it has been at p since detection (the long window's block means hold
//!      within 1.5 σ_tol and show no significant trend). Size: p.
//!    - otherwise it came to p some other way (a floating surface settling): not yet a class.
//! 2. **runaway**: u_ac moves along a straight line (least squares within 1.5 σ_tol) that its
//!    model does not (the residual's RMS above 3 σ_tol), over the long window since detection
//!    and at least [`RUNAWAY_MIN_SPAN_S`], and the slope is known to [`RATE_PRECISION`]: its
//!    standard error
//!    from the fit's own residual is at most 1.5 % of it, so three standard errors are within
//!    the 5 % a rate must be identified to. Size: the signed rate.
//! 3. **oscillatory** (liquid or solid): the residual r = u_ac − ŷ holds a sinusoid
//!    ([`spectral`]: Goertzel bank and least-squares refinement) of amplitude ≥ 3 σ_tol that
//!    explains ≥ 60 % of its detrended variance, searched from 1.5 periods of the short window
//!    to 0.4 × the FCC rate and over the long window's block means from 0.3 Hz to a quarter of
//!    their rate; the better fit wins. Samples clipped against a stop are left out of the
//!    fit, which is then flagged **clipped** (a half-wave). Size: amplitude and frequency.
//! 4. **loss of efficiency**: while the prediction moves (its standard deviation at least
//!    10 σ_tol), u_ac ≈ k·ŷ by least squares with k < 0.9 and a fit within 1.5 σ_tol. Size: k.
//! 5. **disconnected** (floating): after [`FLOAT_OBSERVATION_S`] of observation (long enough
//!    for any oscillation from 0.3 Hz to have been found), the surface is in none of the
//!    classes above, it sits within [`FLOAT_BAND_RAD`] of zero deflection, where a free
//!    surface's hinge moment vanishes, and the model explains under half of its motion: it
//!    ignores its command. Size: its mean position.
//!
//! Each class also gives a confidence in [0, 1]: how well its model fits (R² for lines and
//! sinusoids; the margin inside the tolerance for a surface at rest; for a floating surface
//! the fraction of its motion the command does not explain).

use super::spectral::{self, Clip, Sampling};
use super::stats::{fit_line, mean_and_std, LineFit};
use super::{Finding, Sample};
use crate::health::FaultType;

/// The largest standard error of a runaway rate, as a fraction of it.
pub const RATE_PRECISION: f32 = 0.015;

/// Observation before a surface may be declared floating (s): two periods at 0.3 Hz, so any
/// oscillation the spectral search covers is found first.
pub const FLOAT_OBSERVATION_S: f32 = 6.7;

/// The shortest span since detection a moving runaway's line must hold over (s). Over one
/// second a 0.3 Hz sine around its zero crossing bends by less than the noise and passes for
/// a line; over two it turns through 3.8 rad of phase and cannot.
pub const RUNAWAY_MIN_SPAN_S: f32 = 2.0;

/// How far from zero deflection a floating surface sits (rad, about 8.6°): the float angle is
/// a fraction of the angle of attack (or sideslip), which stays inside ±0.15 rad in flight.
pub const FLOAT_BAND_RAD: f32 = 0.15;

/// Fewest samples a runaway's line is fitted over.
const MIN_RUN_SAMPLES: usize = 8;

/// The smallest share of the detrended variance an oscillation must explain.
const MIN_OSCILLATION_R2: f32 = 0.85;

/// Fraction of a window clipped against a stop from which an oscillation is a half-wave.
const CLIPPED_FRACTION: f32 = 0.02;

/// One window of samples: the deque's two slices in time order, and how they were taken.
#[derive(Clone, Copy, Debug)]
pub(super) struct Window<'a> {
    /// Oldest samples first.
    pub front: &'a [Sample],
    /// Then these.
    pub back: &'a [Sample],
    /// How the samples were taken.
    pub sampling: Sampling,
}

impl<'a> Window<'a> {
    fn iter(&self) -> impl Iterator<Item = &'a Sample> + Clone + 'a {
        self.front.iter().chain(self.back.iter())
    }

    fn len(&self) -> usize {
        self.front.len().saturating_add(self.back.len())
    }

    fn span_s(&self) -> f32 {
        self.len() as f32 * self.sampling.dt_s
    }

    fn measured(&self) -> impl Iterator<Item = f32> + Clone + 'a {
        self.iter().map(|s| s.measured)
    }
}

/// What the surface classes need to know of the channel.
#[derive(Clone, Copy, Debug)]
pub(super) struct Surface<'a> {
    /// The configured identification window at the FCC rate.
    pub short: Window<'a>,
    /// Block means since detection.
    pub long: Window<'a>,
    /// Noise tolerance σ_tol (rad).
    pub tolerance: f32,
    /// The stops (rad).
    pub min: f32,
    /// The stops (rad).
    pub max: f32,
}

fn finding(fault_type: FaultType, value: f32, confidence: f32) -> Finding {
    Finding {
        fault_type,
        value,
        frequency_hz: 0.0,
        stop_position: 0.0,
        clipped: false,
        confidence: confidence.clamp(0.0, 1.0),
    }
}

impl Surface<'_> {
    /// The class of the windows, if one fits.
    pub fn classify(&self) -> Option<Finding> {
        let tol = self.tolerance;
        let (position, std) = mean_and_std(self.short.measured());
        // At rest but neither stuck there since detection nor run into it, it may still be
        // a slow runaway (moving less than the noise in the short window) or floating.
        if let Some(f) = (std <= tol).then(|| self.at_rest(position, std)).flatten() {
            return Some(f);
        }
        if let Some(f) = self.runaway() {
            return Some(f);
        }
        if let Some(f) = self.oscillation() {
            return Some(f);
        }
        if let Some(f) = self.efficiency() {
            return Some(f);
        }
        self.floating()
    }

    /// Class 1, for a surface at rest at `position` with short-window deviation `std`.
    fn at_rest(&self, position: f32, std: f32) -> Option<Finding> {
        let tol = self.tolerance;
        for window in [&self.short, &self.long] {
            if let Some((fit, _)) = self.run_into(window, position) {
                return Some(Finding {
                    stop_position: position,
                    ..finding(FaultType::RunawayThenStuck, fit.slope, fit.r_squared)
                });
            }
        }
        let (_, long_std) = mean_and_std(self.long.measured());
        let trend = fit_line(self.long.measured(), self.long.sampling.dt_s);
        let drifting = trend.is_some_and(|t| libm::fabsf(t.slope) > 3.0 * t.slope_std);
        if long_std <= 1.5 * tol && !drifting {
            Some(finding(FaultType::Stuck, position, 1.0 - std / tol))
        } else {
            None
        }
    }

    /// The line the surface moved along into rest at `position`, fitted over the samples of
    /// `window` before it arrived there, with the fraction of the window they are. At a stop
    /// the arrival is the first sample there and it must stay there: a stop scheduled with
    /// airspeed (the rudder's) creeps, and the surface with it.
    fn run_into(&self, window: &Window, position: f32) -> Option<(LineFit, f32)> {
        let tol = self.tolerance;
        let low = position <= self.min + tol;
        let high = position >= self.max - tol;
        let at_stop = move |v: f32| (low && v <= self.min + tol) || (high && v >= self.max - tol);
        let resting = move |v: f32| {
            if low || high {
                at_stop(v)
            } else {
                libm::fabsf(v - position) <= tol
            }
        };
        let arrival = window.measured().position(resting)?;
        // What comes after the arrival must stay there.
        let stays = window.measured().skip(arrival).all(|v| {
            if low || high {
                at_stop(v)
            } else {
                libm::fabsf(v - position) <= 2.0 * tol
            }
        });
        if !stays || arrival < MIN_RUN_SAMPLES {
            return None;
        }
        // And no longer move, away from a stop: a slow runaway is within a tolerance of where
        // it is now for a while too, but still on its line.
        let after = fit_line(window.measured().skip(arrival), window.sampling.dt_s);
        if !(low || high) && after.is_some_and(|a| libm::fabsf(a.slope) > 3.0 * a.slope_std) {
            return None;
        }
        let fit = self.line(window, arrival)?;
        Some((fit, arrival as f32 / window.len() as f32))
    }

    /// A runaway's line over the first `count` samples of `window`: a straight line within
    /// 1.5 σ_tol, moving visibly (2 σ_tol over the fit), known to [`RATE_PRECISION`], and not
    /// the model's own motion.
    fn line(&self, window: &Window, count: usize) -> Option<LineFit> {
        let tol = self.tolerance;
        let dt = window.sampling.dt_s;
        let fit = fit_line(window.measured().take(count), dt)?;
        let moved = libm::fabsf(fit.slope) * count as f32 * dt;
        // A healthy device commanded along a ramp moves along a line too, but its model
        // follows it: the residual stays within the noise. (The model's own slope would not
        // do: over a window that begins before the exclusion it holds the step to neutral.)
        let squares: f32 = window
            .iter()
            .take(count)
            .map(|s| (s.measured - s.predicted) * (s.measured - s.predicted))
            .sum();
        let followed = libm::sqrtf(squares / count.max(1) as f32) <= 3.0 * tol;
        let precise = fit.slope_std <= RATE_PRECISION * libm::fabsf(fit.slope);
        (fit.residual_std <= 1.5 * tol && moved >= 2.0 * tol && precise && !followed).then_some(fit)
    }

    /// Class 2: moving now along one line since detection (a runaway that has stopped is
    /// class 1's).
    fn runaway(&self) -> Option<Finding> {
        let window = &self.long;
        if window.span_s() < RUNAWAY_MIN_SPAN_S || window.len() < MIN_RUN_SAMPLES {
            return None;
        }
        let fit = self.line(window, window.len())?;
        Some(finding(FaultType::Runaway, fit.slope, fit.r_squared))
    }

    /// Class 3: the better sinusoid of the two windows.
    fn oscillation(&self) -> Option<Finding> {
        let fs = 1.0 / self.short.sampling.ts_s;
        let short = self.sinusoid(&self.short, (0.3, 0.4 * fs));
        let long_rate = 1.0 / self.long.sampling.dt_s;
        let long = self.sinusoid(&self.long, (0.3, (0.25 * long_rate).min(0.4 * fs)));
        let (best, clipped) = match (short, long) {
            (Some(a), Some(b)) if b.0.r_squared > a.0.r_squared => b,
            (Some(a), _) => a,
            (None, Some(b)) => b,
            (None, None) => return None,
        };
        if best.amplitude < 3.0 * self.tolerance || best.r_squared < MIN_OSCILLATION_R2 {
            return None;
        }
        Some(Finding {
            frequency_hz: best.frequency_hz,
            clipped,
            ..finding(FaultType::Oscillatory, best.amplitude, best.r_squared)
        })
    }

    /// The sinusoid in `window`'s residual between `band` Hz, and whether it is clipped.
    fn sinusoid(&self, window: &Window, band: (f32, f32)) -> Option<(spectral::Sinusoid, bool)> {
        // Two tolerances from a stop: a clipped sample's noise must not pass for the signal.
        let margin = 2.0 * self.tolerance;
        let (min, max) = (self.min + margin, self.max - margin);
        let clip = move |v: f32| {
            if v <= min {
                Clip::Low
            } else if v >= max {
                Clip::High
            } else {
                Clip::No
            }
        };
        let samples = window
            .iter()
            .map(move |s| (s.measured - s.predicted, clip(s.measured)));
        let clipped_count = samples.clone().filter(|(_, c)| *c != Clip::No).count();
        let clipped = clipped_count as f32 >= CLIPPED_FRACTION * window.len() as f32;
        let mut usable_at = samples
            .clone()
            .enumerate()
            .filter(|(_, (_, clip))| *clip == Clip::No)
            .map(|(k, _)| k);
        let first = usable_at.next()?;
        let last = usable_at.last().unwrap_or(first);
        let s = spectral::estimate(samples, window.sampling, band)?;
        // The usable samples themselves must span the periods: a ramp into a stop leaves a
        // short usable stretch that some sine fits.
        let extent_s = last.saturating_sub(first) as f32 * window.sampling.dt_s;
        (extent_s * s.frequency_hz >= spectral::MIN_PERIODS).then_some((s, clipped))
    }

    /// Class 4 over the short window.
    fn efficiency(&self) -> Option<Finding> {
        let tol = self.tolerance;
        let (mut sxy, mut syy, mut n) = (0.0f32, 0.0f32, 0.0f32);
        for s in self.short.iter() {
            sxy += s.measured * s.predicted;
            syy += s.predicted * s.predicted;
            n += 1.0;
        }
        // The command must move: a ratio to a steady prediction (a trim the surface drifts
        // from) is no proportion.
        let (_, predicted_std) = mean_and_std(self.short.iter().map(|s| s.predicted));
        if n < 1.0 || predicted_std < 10.0 * tol {
            return None;
        }
        let factor = sxy / syy;
        let misfit = self
            .short
            .iter()
            .map(|s| {
                let e = s.measured - factor * s.predicted;
                e * e
            })
            .sum::<f32>()
            / n;
        let misfit = libm::sqrtf(misfit);
        ((0.0..0.9).contains(&factor) && misfit <= 1.5 * tol).then(|| {
            finding(
                FaultType::LossOfEfficiency,
                factor,
                1.0 - misfit / (1.5 * tol),
            )
        })
    }

    /// Class 5 over the long window.
    fn floating(&self) -> Option<Finding> {
        if self.long.span_s() < FLOAT_OBSERVATION_S {
            return None;
        }
        let (_, std) = mean_and_std(self.long.measured());
        let (_, residual_std) = mean_and_std(self.long.iter().map(|s| s.measured - s.predicted));
        // Where it floats now, not the mean since detection, which holds its settling.
        let (mean, _) = mean_and_std(self.short.measured());
        if std.is_nan() || std <= 0.0 || libm::fabsf(mean) > FLOAT_BAND_RAD {
            return None;
        }
        // A significant line that explains most of the motion is a slow runaway whose rate
        // is not yet known to its precision: wait for it.
        let trend = fit_line(self.long.measured(), self.long.sampling.dt_s);
        if trend.is_some_and(|t| libm::fabsf(t.slope) > 3.0 * t.slope_std && t.r_squared > 0.5) {
            return None;
        }
        // The share of the motion the model does not explain.
        let unexplained = (residual_std / std).min(1.0);
        (unexplained >= 0.5).then(|| finding(FaultType::Disconnected, mean, unexplained))
    }
}
