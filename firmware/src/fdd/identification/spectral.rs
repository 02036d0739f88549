//! The spectral estimate of an oscillation's amplitude and frequency (issue 16 item 1): a
//! Goertzel bank finds the spectral peak, a least-squares sinusoid fit refines it.
//!
//! Over n samples v_k at t_k = k·dt (a window of residuals, or of block means of them):
//! 1. the samples are detrended (least-squares line) and the Goertzel power
//!    |Σ v_k e^(−jωk·dt)|² is evaluated on a grid from f_lo to f_hi spaced 1/(2·n·dt), half
//!    the DFT's bin, so a sinusoid anywhere in the band falls within a quarter bin of a grid
//!    point and loses at most 10 % of its peak (no scalloping gap); f_lo is at least
//!    [`MIN_PERIODS`] periods in the window, because a shorter stretch of a sine is told from
//!    a bent trend only by the noise;
//! 2. around the peak f*, the frequency is refined by golden-section search over
//!    [f* − Δ, f* + Δ] (inside the main lobe, where the misfit is unimodal) for the least
//!    squares fit v ≈ a·cos ωt + b·sin ωt + c + d·t, on the *usable* samples only: a caller
//!    leaves out the samples clipped against a stop, so the fit of a half-wave is that of the
//!    sine it was cut from;
//! 3. the amplitude is √(a² + b²), divided by the gain of the block mean the samples are
//!    (a mean over D samples at ts has gain |sin(πfDts) / (D sin(πfts))| at f, exactly), and
//!    R² = 1 − (misfit of the sinusoid) / (misfit of the line alone) says how much of the
//!    detrended signal the sinusoid explains.
//!
//! The cost is O(n·(bins + 30)) multiply-adds, no trigonometry inside the loops (phasors are
//! rotated), no allocation.

use super::stats::{fit_line, solve4};

/// Most grid frequencies of the Goertzel bank; a wider band is covered more coarsely.
pub const MAX_BINS: usize = 160;

/// Fewest periods a window must hold at the lowest frequency searched.
pub const MIN_PERIODS: f32 = 2.0;

/// Golden-section iterations: the bracket shrinks by 0.618 each, to 10⁻⁵ of a bin after 24.
const REFINE_ITERATIONS: u32 = 24;

/// An oscillation found in a window.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sinusoid {
    /// Its amplitude, in the samples' unit.
    pub amplitude: f32,
    /// Its frequency (Hz).
    pub frequency_hz: f32,
    /// The fraction of the detrended usable samples' variance it explains.
    pub r_squared: f32,
}

/// Whether a sample was clipped against a stop, and which: a clipped sample is left out of the
/// fit and only asks the sinusoid to pass beyond it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Clip {
    /// Not clipped: fitted.
    No,
    /// At the lower stop: the sinusoid must lie at or below the sample.
    Low,
    /// At the upper stop: the sinusoid must lie at or above it.
    High,
}

/// Where and how the samples were taken.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sampling {
    /// Interval between two samples (s).
    pub dt_s: f32,
    /// Each sample is the mean of this many FCC samples (1: raw).
    pub block: u32,
    /// The FCC's sample time (s).
    pub ts_s: f32,
}

impl Sampling {
    /// The gain of the block mean at `frequency_hz`.
    fn gain(&self, frequency_hz: f32) -> f32 {
        let d = self.block.max(1) as f32;
        let x = core::f32::consts::PI * frequency_hz * self.ts_s;
        let denominator = d * libm::sinf(x);
        if self.block <= 1 || libm::fabsf(denominator) < 1e-9 {
            1.0
        } else {
            libm::fabsf(libm::sinf(d * x) / denominator)
        }
    }
}

/// The Goertzel power of `values` at angular step `w` (rad per sample).
fn goertzel_power(values: impl Iterator<Item = f32>, w: f32) -> f32 {
    let coefficient = 2.0 * libm::cosf(w);
    let (mut s1, mut s2) = (0.0f32, 0.0f32);
    for v in values {
        let s0 = v + coefficient * s1 - s2;
        s2 = s1;
        s1 = s0;
    }
    s1 * s1 + s2 * s2 - coefficient * s1 * s2
}

/// The least-squares sinusoid with offset and trend at `frequency_hz` over the usable samples:
/// its coefficients (cos, sin, offset, trend) and misfit sum of squares.
fn fit_at(
    samples: impl Iterator<Item = (f32, Clip)> + Clone,
    sampling: &Sampling,
    frequency_hz: f32,
    count: usize,
) -> Option<([f32; 4], f32)> {
    let w = 2.0 * core::f32::consts::PI * frequency_hz * sampling.dt_s;
    let (step_c, step_s) = (libm::cosf(w), libm::sinf(w));
    let centre = 0.5 * (count as f32 - 1.0);
    // The phasor starts at the window's first sample, t = −centre·dt.
    let (mut c, mut s) = (libm::cosf(-w * centre), libm::sinf(-w * centre));
    let mut a = [[0.0f32; 4]; 4];
    let mut b = [0.0f32; 4];
    let mut vv = 0.0f32;
    for (k, (v, clip)) in samples.enumerate() {
        if clip == Clip::No {
            let basis = [c, s, 1.0, (k as f32 - centre) * sampling.dt_s];
            for (row, x) in a.iter_mut().zip(basis) {
                for (cell, y) in row.iter_mut().zip(basis) {
                    *cell += x * y;
                }
            }
            for (cell, x) in b.iter_mut().zip(basis) {
                *cell += x * v;
            }
            vv += v * v;
        }
        (c, s) = (c * step_c - s * step_s, s * step_c + c * step_s);
    }
    let x = solve4(a, b)?;
    let explained: f32 = x.iter().zip(b.iter()).map(|(x, b)| x * b).sum();
    Some((x, (vv - explained).max(0.0)))
}

/// The misfit of the sinusoid `x` at `frequency_hz` on the clipped samples left out of the fit:
/// the sinusoid must lie beyond the stop they were clipped at, and each shortfall counts as a
/// residual. A sinusoid at twice the frequency fits the humps of a half-wave as well as the
/// true one, but puts humps where the signal was clipped.
fn censored_misfit(
    samples: impl Iterator<Item = (f32, Clip)>,
    sampling: &Sampling,
    frequency_hz: f32,
    count: usize,
    x: [f32; 4],
) -> f32 {
    let [xc, xs, offset, trend] = x;
    let w = 2.0 * core::f32::consts::PI * frequency_hz * sampling.dt_s;
    let (step_c, step_s) = (libm::cosf(w), libm::sinf(w));
    let centre = 0.5 * (count as f32 - 1.0);
    let (mut c, mut s) = (libm::cosf(-w * centre), libm::sinf(-w * centre));
    let mut squares = 0.0f32;
    for (k, (v, clip)) in samples.enumerate() {
        let fit = xc * c + xs * s + offset + trend * (k as f32 - centre) * sampling.dt_s;
        let shortfall = match clip {
            Clip::No => 0.0,
            Clip::Low => (fit - v).max(0.0),
            Clip::High => (v - fit).max(0.0),
        };
        squares += shortfall * shortfall;
        (c, s) = (c * step_c - s * step_s, s * step_c + c * step_s);
    }
    squares
}

/// The misfit of the line alone over the usable samples (the denominator of R²).
fn line_misfit(samples: impl Iterator<Item = (f32, Clip)> + Clone, dt_s: f32, count: usize) -> f32 {
    let centre = 0.5 * (count as f32 - 1.0);
    let (mut n, mut st, mut stt, mut sv, mut stv, mut vv) = (0.0f32, 0.0, 0.0, 0.0, 0.0, 0.0);
    for (k, (v, clip)) in samples.enumerate() {
        if clip == Clip::No {
            let t = (k as f32 - centre) * dt_s;
            n += 1.0;
            st += t;
            stt += t * t;
            sv += v;
            stv += t * v;
            vv += v * v;
        }
    }
    let determinant = n * stt - st * st;
    if determinant <= 0.0 {
        return vv;
    }
    let slope = (n * stv - st * sv) / determinant;
    let intercept = (sv - slope * st) / n;
    (vv - intercept * sv - slope * stv).max(0.0)
}

/// The strongest sinusoid between `band.0` and `band.1` Hz in `samples` (value, clipping), or
/// `None` when the window is too short for the band or the fit degenerates.
pub fn estimate(
    samples: impl Iterator<Item = (f32, Clip)> + Clone,
    sampling: Sampling,
    band: (f32, f32),
) -> Option<Sinusoid> {
    let count = samples.clone().count();
    let span_s = count as f32 * sampling.dt_s;
    if count < 8 || span_s.is_nan() || span_s <= 0.0 {
        return None;
    }
    let f_lo = band.0.max(MIN_PERIODS / span_s);
    let f_hi = band.1.min(0.5 / sampling.dt_s);
    if f_lo.is_nan() || f_hi.is_nan() || f_lo >= f_hi {
        return None;
    }
    let trend = fit_line(samples.clone().map(|(v, _)| v), sampling.dt_s)?;
    let last = count as f32 - 1.0;
    let detrended = samples
        .clone()
        .enumerate()
        .map(move |(k, (v, _))| v - trend.last - trend.slope * (k as f32 - last) * sampling.dt_s);
    let mut step = 0.5 / span_s;
    let bins = (libm::ceilf((f_hi - f_lo) / step) as usize).saturating_add(1);
    if bins > MAX_BINS {
        step = (f_hi - f_lo) / (MAX_BINS - 1) as f32;
    }
    let (mut peak, mut peak_power) = (f_lo, -1.0f32);
    let mut f = f_lo;
    while f <= f_hi + 0.5 * step {
        let w = 2.0 * core::f32::consts::PI * f.min(f_hi) * sampling.dt_s;
        let power = goertzel_power(detrended.clone(), w);
        if power > peak_power {
            (peak, peak_power) = (f.min(f_hi), power);
        }
        f += step;
    }
    let misfit = |f: f32| fit_at(samples.clone(), &sampling, f, count).map_or(f32::MAX, |(_, m)| m);
    // Golden-section search for the least misfit in the bracket around the peak.
    let ratio = 0.618_034f32;
    let (mut lo, mut hi) = ((peak - step).max(f_lo), (peak + step).min(f_hi));
    let (mut x1, mut x2) = (hi - ratio * (hi - lo), lo + ratio * (hi - lo));
    let (mut m1, mut m2) = (misfit(x1), misfit(x2));
    for _ in 0..REFINE_ITERATIONS {
        if m1 <= m2 {
            (hi, x2, m2) = (x2, x1, m1);
            x1 = hi - ratio * (hi - lo);
            m1 = misfit(x1);
        } else {
            (lo, x1, m1) = (x1, x2, m2);
            x2 = lo + ratio * (hi - lo);
            m2 = misfit(x2);
        }
    }
    let frequency_hz = 0.5 * (lo + hi);
    let (x, misfit) = fit_at(samples.clone(), &sampling, frequency_hz, count)?;
    let [xc, xs, ..] = x;
    let amplitude = libm::sqrtf(xc * xc + xs * xs);
    let sinusoid_misfit =
        misfit + censored_misfit(samples.clone(), &sampling, frequency_hz, count, x);
    let total = line_misfit(samples, sampling.dt_s, count);
    let r_squared = if total > 0.0 {
        (1.0 - sinusoid_misfit / total).clamp(0.0, 1.0)
    } else {
        0.0
    };
    Some(Sinusoid {
        amplitude: amplitude / sampling.gain(frequency_hz),
        frequency_hz,
        r_squared,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fdd::test_noise::Noise;

    extern crate std;
    use std::vec::Vec;

    fn raw(ts_s: f32) -> Sampling {
        Sampling {
            dt_s: ts_s,
            block: 1,
            ts_s,
        }
    }

    /// A sine of amplitude `a` at `hz` with phase 0.3 rad and a drift, with noise σ.
    fn sine(n: usize, ts: f32, a: f32, hz: f32, sigma: f32) -> Vec<(f32, Clip)> {
        let mut noise = Noise(11);
        (0..n)
            .map(|k| {
                let t = k as f32 * ts;
                let v = a * libm::sinf(2.0 * core::f32::consts::PI * hz * t + 0.3) + 0.01 * t;
                (v + noise.next(sigma), Clip::No)
            })
            .collect()
    }

    #[test]
    fn a_sine_between_grid_points_has_its_amplitude_and_frequency() {
        // 100 samples at 100 Hz: 1 s, bins 0.5 Hz apart; 7.3 Hz falls between them.
        for &(hz, a) in &[(7.3f32, 0.02f32), (2.0, 0.035), (2.3, 0.01), (39.0, 0.005)] {
            let v = sine(100, 0.01, a, hz, 0.0);
            let s = estimate(v.iter().copied(), raw(0.01), (0.3, 40.0)).unwrap();
            assert!((s.frequency_hz - hz).abs() < 1e-3 * hz, "{hz}: {s:?}");
            assert!((s.amplitude - a).abs() < 1e-3 * a, "{hz}: {s:?}");
            assert!(s.r_squared > 0.999, "{s:?}");
        }
    }

    #[test]
    fn slow_oscillation_in_noise_over_block_means() {
        // 0.3 Hz, 0.01 rad, in 0.5 mrad noise, as means of 4 samples at 100 Hz over 8 s.
        let block: Vec<(f32, Clip)> = sine(800, 0.01, 0.01, 0.3, 5e-4)
            .chunks(4)
            .map(|c| (c.iter().map(|(v, _)| v).sum::<f32>() / 4.0, Clip::No))
            .collect();
        let sampling = Sampling {
            dt_s: 0.04,
            block: 4,
            ts_s: 0.01,
        };
        let s = estimate(block.iter().copied(), sampling, (0.3, 10.0)).unwrap();
        assert!((s.frequency_hz - 0.3).abs() < 0.01 * 0.3, "{s:?}");
        assert!((s.amplitude - 0.01).abs() < 0.02 * 0.01, "{s:?}");
    }

    #[test]
    fn block_mean_gain_is_undone() {
        // At 10 Hz the mean of 4 samples at 100 Hz has gain sin(0.4π)/(4 sin(0.1π)) = 0.7694.
        let sampling = Sampling {
            dt_s: 0.04,
            block: 4,
            ts_s: 0.01,
        };
        assert!((sampling.gain(10.0) - 0.7694).abs() < 1e-4);
        let block: Vec<(f32, Clip)> = sine(400, 0.01, 0.02, 5.0, 0.0)
            .chunks(4)
            .map(|c| (c.iter().map(|(v, _)| v).sum::<f32>() / 4.0, Clip::No))
            .collect();
        let s = estimate(block.iter().copied(), sampling, (0.3, 10.0)).unwrap();
        assert!((s.amplitude - 0.02).abs() < 1e-3 * 0.02, "{s:?}");
    }

    #[test]
    fn half_wave_against_a_stop_fits_the_sine_it_was_cut_from() {
        // 0.03 sin(2π·0.7 t) clipped at 0 (a spoiler against its lower stop), 4 s at 100 Hz;
        // the clipped samples are not usable.
        let (a, hz) = (0.03f32, 0.7f32);
        let v: Vec<(f32, Clip)> = (0..400)
            .map(|k| {
                let x = a * libm::sinf(2.0 * core::f32::consts::PI * hz * k as f32 * 0.01);
                (x.max(0.0), if x > 0.0 { Clip::No } else { Clip::Low })
            })
            .collect();
        let s = estimate(v.iter().copied(), raw(0.01), (0.3, 40.0)).unwrap();
        assert!((s.frequency_hz - hz).abs() < 0.01 * hz, "{s:?}");
        assert!((s.amplitude - a).abs() < 0.01 * a, "{s:?}");
        assert!(s.r_squared > 0.99, "{s:?}");
        // Twice the frequency fits the humps alone as well, but not the clipped troughs.
        let humps: Vec<(f32, Clip)> = v.iter().map(|&(x, _)| (x, Clip::No)).collect();
        let unclipped = estimate(humps.iter().copied(), raw(0.01), (0.3, 40.0)).unwrap();
        assert!(unclipped.amplitude < 0.6 * a, "{unclipped:?}");
    }

    #[test]
    fn too_short_a_window_or_an_empty_band_finds_nothing() {
        // 0.5 s holds fewer than 2 periods of anything below 4 Hz.
        let v = sine(50, 0.01, 0.02, 1.0, 0.0);
        assert!(estimate(v.iter().copied(), raw(0.01), (0.3, 3.5)).is_none());
        assert!(estimate(v.iter().copied(), raw(0.01), (5.0, 4.0)).is_none());
        assert!(estimate(v[..5].iter().copied(), raw(0.01), (0.3, 40.0)).is_none());
    }
}
