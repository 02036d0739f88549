//! The air the aircraft flies through: steady wind, Dryden turbulence (MIL-F-8785C) and
//! discrete 1−cosine gusts.
//!
//! Owns the plant's environment configuration, the turbulence shaping filters and the gust's
//! velocity profile ([`GustProfile`]); the severities and gusts a scenario names are
//! `ftc_scenario`'s. Guarantees:
//! - Intensities and scale lengths follow MIL-F-8785C: below 1000 ft σ_w = 0.1·W20,
//!   σ_u = σ_v = σ_w/(0.177 + 0.000823·h)^0.4, L_w = h, L_u = L_v = h/(0.177 + 0.000823·h)^1.2
//!   (h in ft); above 2000 ft L_u = L_v = 2·L_w = 1750 ft and σ_u = σ_v = σ_w from the
//!   probability-of-exceedance table (light 10⁻², moderate 10⁻³, severe 10⁻⁵); linear between.
//! - The longitudinal component has the Dryden form Φ_u(Ω) = σ_u²·(2L_u/π)/(1 + (L_uΩ)²), the
//!   lateral and vertical ones Φ(Ω) = σ²·(L/π)·(1 + 3(LΩ)²)/(1 + (LΩ)²)², Ω the spatial
//!   frequency (rad/m), frozen field flown at the true airspeed V. The first is an exact
//!   Gauss–Markov recursion; the second is the sum √3·y₁ + (1 − √3)·y₂ of a first-order
//!   process y₁ and its first-order lag y₂ (the factorisation (1 + √3·T·s)/(1 + T·s)²), scaled by
//!   σ/√2 since that sum has twice y₁'s variance.
//! - Every random draw comes from [`Rng`] with the run's seed: a run is reproducible to the bit.
//!
//! Turbulence velocities are along the body axes (positive along +x, +y, +z): they are the
//! velocity of the air, so they subtract from the aircraft's air-relative velocity.

use super::rng::Rng;
use ftc_scenario::{DiscreteGust, TurbulenceSeverity};
use serde::{Deserialize, Serialize};

const FT: f64 = 0.3048;
const KNOT: f64 = 0.514_444;

/// The environment of a run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EnvironmentConfig {
    /// Seed of every random process (turbulence, sensor noise).
    pub seed: u64,
    /// ISA temperature offset (K).
    #[serde(default)]
    pub temperature_offset_k: f64,
    /// Steady wind, the velocity of the air in north, east, down axes (m/s).
    #[serde(default)]
    pub wind_ned_mps: [f64; 3],
    /// Dryden turbulence severity.
    #[serde(default)]
    pub turbulence: TurbulenceSeverity,
    /// Discrete gusts.
    #[serde(default)]
    pub gusts: Vec<DiscreteGust>,
}

impl Default for EnvironmentConfig {
    fn default() -> Self {
        Self {
            seed: 1,
            temperature_offset_k: 0.0,
            wind_ned_mps: [0.0; 3],
            turbulence: TurbulenceSeverity::None,
            gusts: Vec::new(),
        }
    }
}

// MIL-F-8785C Figure 7, σ (ft/s) at altitudes (ft), for the three severities used here.
const TABLE_ALT_FT: [f64; 12] = [
    500.0, 1750.0, 3750.0, 7500.0, 15000.0, 25000.0, 35000.0, 45000.0, 55000.0, 65000.0, 75000.0,
    80000.0,
];
const TABLE_LIGHT: [f64; 12] = [4.2, 3.6, 3.3, 1.6, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
const TABLE_MODERATE: [f64; 12] = [6.6, 6.9, 7.4, 6.7, 4.6, 2.7, 0.4, 0.0, 0.0, 0.0, 0.0, 0.0];
const TABLE_SEVERE: [f64; 12] = [
    11.8, 13.0, 16.0, 15.1, 11.6, 9.7, 8.1, 8.2, 7.9, 4.9, 3.2, 2.1,
];

/// Intensities (σ_u, σ_v, σ_w) and scale lengths (L_u, L_v, L_w) at one altitude, SI units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DrydenParameters {
    /// RMS intensities (m/s).
    pub sigma_mps: [f64; 3],
    /// Scale lengths (m).
    pub scale_m: [f64; 3],
}

fn table_sigma_ftps(table: &[f64; 12], h_ft: f64) -> f64 {
    let mut i = 0;
    while i + 2 < TABLE_ALT_FT.len() && TABLE_ALT_FT[i + 1] <= h_ft {
        i += 1;
    }
    let (h0, h1) = (TABLE_ALT_FT[i], TABLE_ALT_FT[i + 1]);
    let t = ((h_ft - h0) / (h1 - h0)).clamp(0.0, 1.0);
    table[i] + (table[i + 1] - table[i]) * t
}

impl DrydenParameters {
    /// MIL-F-8785C parameters for `severity` at altitude `altitude_m` above ground; `None` for
    /// calm air.
    pub fn at(severity: TurbulenceSeverity, altitude_m: f64) -> Option<Self> {
        let (w20_kt, table) = match severity {
            TurbulenceSeverity::None => return None,
            TurbulenceSeverity::Light => (15.0, &TABLE_LIGHT),
            TurbulenceSeverity::Moderate => (30.0, &TABLE_MODERATE),
            TurbulenceSeverity::Severe => (45.0, &TABLE_SEVERE),
        };
        let h_ft = (altitude_m / FT).max(10.0);
        let low = |h: f64| {
            let sigma_w = 0.1 * w20_kt * KNOT;
            let f = 0.177 + 0.000823 * h;
            let sigma_u = sigma_w / libm::pow(f, 0.4);
            let l_u = h / libm::pow(f, 1.2) * FT;
            DrydenParameters {
                sigma_mps: [sigma_u, sigma_u, sigma_w],
                scale_m: [l_u, l_u, h * FT],
            }
        };
        let high = |h: f64| {
            let sigma = table_sigma_ftps(table, h) * FT;
            DrydenParameters {
                sigma_mps: [sigma; 3],
                scale_m: [1750.0 * FT, 1750.0 * FT, 875.0 * FT],
            }
        };
        Some(if h_ft <= 1000.0 {
            low(h_ft)
        } else if h_ft >= 2000.0 {
            high(h_ft)
        } else {
            let (a, b, t) = (low(1000.0), high(2000.0), (h_ft - 1000.0) / 1000.0);
            let mut out = a;
            for k in 0..3 {
                out.sigma_mps[k] = a.sigma_mps[k] + (b.sigma_mps[k] - a.sigma_mps[k]) * t;
                out.scale_m[k] = a.scale_m[k] + (b.scale_m[k] - a.scale_m[k]) * t;
            }
            out
        })
    }
}

/// The Dryden shaping filters and their random source.
#[derive(Clone, Debug, PartialEq)]
pub struct Turbulence {
    severity: TurbulenceSeverity,
    rng: Rng,
    u: f64,
    v1: f64,
    v2: f64,
    w1: f64,
    w2: f64,
    velocity_mps: [f64; 3],
}

impl Turbulence {
    /// Calm filters for `severity`, drawing from stream 1 of `seed`.
    pub fn new(severity: TurbulenceSeverity, seed: u64) -> Self {
        Self {
            severity,
            rng: Rng::new(seed, 1),
            u: 0.0,
            v1: 0.0,
            v2: 0.0,
            w1: 0.0,
            w2: 0.0,
            velocity_mps: [0.0; 3],
        }
    }

    /// The turbulence velocity along the body axes (m/s).
    pub fn velocity_mps(&self) -> [f64; 3] {
        self.velocity_mps
    }

    /// Advance the filters by `step_s` at true airspeed `airspeed_mps` and altitude
    /// `altitude_m`.
    pub fn advance(&mut self, step_s: f64, airspeed_mps: f64, altitude_m: f64) {
        let Some(par) = DrydenParameters::at(self.severity, altitude_m) else {
            return;
        };
        let speed = airspeed_mps.max(1.0);
        // Each pole a with its input gain √(1 − a²). L_u = L_v at every altitude, so the u and v
        // filters share theirs.
        let pole = |scale: f64| {
            let a = libm::exp(-speed * step_s / scale);
            (a, libm::sqrt(1.0 - a * a))
        };
        let (au, gu) = pole(par.scale_m[0]);
        let (av, gv) = if par.scale_m[1] == par.scale_m[0] {
            (au, gu)
        } else {
            pole(par.scale_m[1])
        };
        let (aw, gw) = pole(par.scale_m[2]);
        // Unit-variance Gauss–Markov processes; y₂ is y₁ through the same first-order lag.
        self.u = au * self.u + gu * self.rng.normal();
        self.v2 = av * self.v2 + (1.0 - av) * self.v1;
        self.v1 = av * self.v1 + gv * self.rng.normal();
        self.w2 = aw * self.w2 + (1.0 - aw) * self.w1;
        self.w1 = aw * self.w1 + gw * self.rng.normal();
        // √3, correctly rounded (as `libm::sqrt(3.0)` gives it).
        let sqrt3 = 1.732_050_807_568_877_2;
        let k = core::f64::consts::FRAC_1_SQRT_2;
        self.velocity_mps = [
            par.sigma_mps[0] * self.u,
            par.sigma_mps[1] * k * (sqrt3 * self.v1 + (1.0 - sqrt3) * self.v2),
            par.sigma_mps[2] * k * (sqrt3 * self.w1 + (1.0 - sqrt3) * self.w2),
        ];
    }

    /// Raw filter states for hashing.
    pub fn push_bits(&self, out: &mut Vec<u64>) {
        for x in [self.u, self.v1, self.v2, self.w1, self.w2] {
            out.push(x.to_bits());
        }
    }
}

/// The air velocity of a discrete gust along the flight path.
pub trait GustProfile {
    /// The gust's air velocity along the body axes after flying `distance_m` into it.
    fn velocity_mps(&self, distance_m: f64) -> [f64; 3];
}

impl GustProfile for DiscreteGust {
    /// v(x) = (V_m/2)·(1 − cos(π·x/d)) for 0 ≤ x ≤ 2d, zero outside (and for d ≤ 0).
    fn velocity_mps(&self, distance_m: f64) -> [f64; 3] {
        if !(0.0..=2.0 * self.half_length_m).contains(&distance_m) || self.half_length_m <= 0.0 {
            return [0.0; 3];
        }
        let shape =
            0.5 * (1.0 - libm::cos(core::f64::consts::PI * distance_m / self.half_length_m));
        self.amplitude_mps.map(|a| a * shape)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// In-place radix-2 FFT of (re, im), length a power of two.
    fn fft(re: &mut [f64], im: &mut [f64]) {
        let n = re.len();
        let mut j = 0;
        for i in 1..n {
            let mut bit = n >> 1;
            while j & bit != 0 {
                j ^= bit;
                bit >>= 1;
            }
            j |= bit;
            if i < j {
                re.swap(i, j);
                im.swap(i, j);
            }
        }
        let mut len = 2;
        while len <= n {
            let angle = -2.0 * core::f64::consts::PI / len as f64;
            for start in (0..n).step_by(len) {
                for k in 0..len / 2 {
                    let (s, c) = libm::sincos(angle * k as f64);
                    let (a, b) = (start + k, start + k + len / 2);
                    let tr = re[b] * c - im[b] * s;
                    let ti = re[b] * s + im[b] * c;
                    re[b] = re[a] - tr;
                    im[b] = im[a] - ti;
                    re[a] += tr;
                    im[a] += ti;
                }
            }
            len <<= 1;
        }
    }

    /// One-sided Welch PSD (units²/Hz) with Hann windows, 50 % overlap.
    fn welch(x: &[f64], n: usize, fs: f64) -> Vec<f64> {
        let window: Vec<f64> = (0..n)
            .map(|i| 0.5 - 0.5 * libm::cos(2.0 * core::f64::consts::PI * i as f64 / n as f64))
            .collect();
        let norm: f64 = window.iter().map(|w| w * w).sum::<f64>() * fs;
        let mut psd = vec![0.0; n / 2];
        let mut segments = 0;
        let mut start = 0;
        while start + n <= x.len() {
            let mut re: Vec<f64> = (0..n).map(|i| x[start + i] * window[i]).collect();
            let mut im = vec![0.0; n];
            fft(&mut re, &mut im);
            for k in 1..n / 2 {
                psd[k] += 2.0 * (re[k] * re[k] + im[k] * im[k]) / norm;
            }
            segments += 1;
            start += n / 2;
        }
        psd.iter().map(|p| p / segments as f64).collect()
    }

    #[test]
    fn dryden_spectra_and_variances_match_mil_f_8785c_forms() {
        // Severe turbulence at 5000 ft (above 2000 ft: L_u = L_v = 1750 ft, L_w = 875 ft,
        // σ from the table), flown at 150 m/s, sampled at 20 Hz for 20,000 s.
        let (h, v, dt) = (5000.0 * FT, 150.0, 0.05);
        let par = DrydenParameters::at(TurbulenceSeverity::Severe, h).expect("severe");
        let mut turb = Turbulence::new(TurbulenceSeverity::Severe, 11);
        let n = 400_000;
        let mut series = [vec![0.0; n], vec![0.0; n], vec![0.0; n]];
        for i in 0..n {
            turb.advance(dt, v, h);
            for (axis, s) in series.iter_mut().enumerate() {
                s[i] = turb.velocity_mps()[axis];
            }
        }
        let seg = 4096;
        let fs = 1.0 / dt;
        for (axis, samples) in series.iter().enumerate() {
            let (sigma, scale) = (par.sigma_mps[axis], par.scale_m[axis]);
            let var = samples.iter().map(|x| x * x).sum::<f64>() / n as f64;
            assert!(
                (var / (sigma * sigma) - 1.0).abs() < 0.05,
                "axis {axis}: variance {var} vs σ² {}",
                sigma * sigma
            );
            let psd = welch(samples, seg, fs);
            // Mid band: from 0.2·V/L to 3·V/L (rad/s), well inside the 10 Hz Nyquist band.
            let mut worst: f64 = 0.0;
            for (k, p) in psd.iter().enumerate().skip(1) {
                let f_hz = k as f64 * fs / seg as f64;
                let omega = 2.0 * core::f64::consts::PI * f_hz;
                let lo = 0.2 * v / scale;
                let hi = 3.0 * v / scale;
                if omega < lo || omega > hi {
                    continue;
                }
                let big_omega = omega / v;
                let lw = scale * big_omega;
                let phi = if axis == 0 {
                    sigma * sigma * 2.0 * scale / core::f64::consts::PI / (1.0 + lw * lw)
                } else {
                    sigma * sigma * scale / core::f64::consts::PI * (1.0 + 3.0 * lw * lw)
                        / ((1.0 + lw * lw) * (1.0 + lw * lw))
                };
                // The 8785C forms integrate to σ² over Ω ≥ 0 (one-sided); per Hz of time
                // frequency f = V·Ω/2π that is Φ(Ω)·2π/V.
                let analytic = phi * 2.0 * core::f64::consts::PI / v;
                worst = worst.max((p / analytic - 1.0).abs());
            }
            assert!(
                worst < 0.25,
                "axis {axis}: worst mid-band PSD error {worst}"
            );
        }
    }

    #[test]
    fn intensities_follow_the_table_and_low_altitude_forms() {
        // Moderate at 15,000 ft: 4.6 ft/s (table).
        let p = DrydenParameters::at(TurbulenceSeverity::Moderate, 15000.0 * FT).expect("mod");
        assert!((p.sigma_mps[2] - 4.6 * FT).abs() < 1e-12);
        // Light at 500 ft: σ_w = 0.1·15 kt; L_w = 500 ft; σ_u = σ_w/(0.177+0.4115)^0.4.
        let p = DrydenParameters::at(TurbulenceSeverity::Light, 500.0 * FT).expect("light");
        assert!((p.sigma_mps[2] - 1.5 * KNOT).abs() < 1e-12);
        assert!((p.scale_m[2] - 500.0 * FT).abs() < 1e-9);
        assert!((p.sigma_mps[0] - 1.5 * KNOT / libm::pow(0.5885, 0.4)).abs() < 1e-9);
        assert_eq!(DrydenParameters::at(TurbulenceSeverity::None, 100.0), None);
    }

    #[test]
    fn one_minus_cosine_gust_peaks_at_its_half_length() {
        let gust = DiscreteGust {
            t_start_s: 0.0,
            half_length_m: 100.0,
            amplitude_mps: [0.0, 0.0, -10.0],
        };
        assert_eq!(gust.velocity_mps(-1.0), [0.0; 3]);
        assert!((gust.velocity_mps(100.0)[2] + 10.0).abs() < 1e-12);
        assert!((gust.velocity_mps(50.0)[2] + 5.0).abs() < 1e-12);
        assert_eq!(gust.velocity_mps(201.0), [0.0; 3]);
    }
}
