//! Structural mode filters on the body-rate feedback.
//!
//! The inertial unit sits on a flexible fuselage: besides the rigid-body rates it measures the
//! local slope rate of the elastic modes. On the 747 the first fuselage vertical bending mode
//! (published near 2–3 Hz, lightly damped) tilts the forward fuselage in pitch, so the pitch
//! gyro sees it; the elevators, at the tail, excite it. Fed straight into the NDI, whose pitch
//! gain is I_yy·K ≈ 9·10⁷ N·m per rad/s, that is an aeroservoelastic loop: in closed loop with
//! the simulated aircraft it rang at 2.3 Hz with ±3°/s of measured pitch rate against 0.3°/s
//! rigid-body, the elevators at their 37°/s rate limit and ±10⁶ N·m of unmet pitch demand
//! alternating every few cycles.
//!
//! The classical cure, and the one here: a notch at the mode's frequency in the rate feedback,
//!
//! ```text
//! H(s) = (s² + 2 ζ_z ω₀ s + ω₀²) / (s² + 2 ζ_p ω₀ s + ω₀²)
//! ```
//!
//! discretised by the bilinear transform with the centre frequency prewarped, so the notch sits
//! at ω₀ exactly at any FCC rate; unity gain at zero frequency. ζ_p sets its width: wide enough
//! to cover the mode's uncertainty (2–3 Hz), narrow enough to cost little phase at the
//! rigid-body loop's 1–2 rad/s.

/// Why a filter design was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NotchConfigError {
    /// The centre frequency is not positive, finite and below 0.45 × the sample rate.
    BadFrequency,
    /// A damping ratio is not in [0, 2], or the zeros are damped more than the poles.
    BadDamping,
}

/// One notch's design.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NotchConfig {
    /// Centre frequency (Hz).
    pub frequency_hz: f32,
    /// Damping of the zeros ζ_z: depth (0 = infinitely deep).
    pub zero_damping: f32,
    /// Damping of the poles ζ_p: width.
    pub pole_damping: f32,
}

/// The 747's first fuselage vertical bending mode as the FCC's structural filter knows it
/// (2.4 Hz, the middle of the published 2–3 Hz), 20 dB deep, about an octave wide.
pub const FUSELAGE_BENDING_NOTCH: NotchConfig = NotchConfig {
    frequency_hz: 2.4,
    zero_damping: 0.07,
    pole_damping: 0.7,
};

/// A second-order notch in direct form I, f32, allocation-free.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Notch {
    b: [f32; 3],
    a: [f32; 2],
    x: [f32; 2],
    y: [f32; 2],
    primed: bool,
}

impl Notch {
    /// The notch of `config` at sample time `ts_s`.
    pub fn new(config: &NotchConfig, ts_s: f32) -> Result<Notch, NotchConfigError> {
        let nyquist_fraction = config.frequency_hz * ts_s;
        if !(config.frequency_hz.is_finite()
            && config.frequency_hz > 0.0
            && ts_s.is_finite()
            && ts_s > 0.0
            && nyquist_fraction < 0.45)
        {
            return Err(NotchConfigError::BadFrequency);
        }
        let (zz, zp) = (config.zero_damping, config.pole_damping);
        if !((0.0..=2.0).contains(&zz) && (0.0..=2.0).contains(&zp) && zz <= zp) {
            return Err(NotchConfigError::BadDamping);
        }
        let w0 = 2.0 * core::f32::consts::PI * config.frequency_hz;
        // Prewarped bilinear transform: s = k (z − 1)/(z + 1), k = ω₀ / tan(ω₀ T / 2).
        let k = w0 / libm::tanf(0.5 * w0 * ts_s);
        let (k2, w2) = (k * k, w0 * w0);
        let a0 = k2 + 2.0 * zp * w0 * k + w2;
        let b = [
            (k2 + 2.0 * zz * w0 * k + w2) / a0,
            (2.0 * w2 - 2.0 * k2) / a0,
            (k2 - 2.0 * zz * w0 * k + w2) / a0,
        ];
        let a = [
            (2.0 * w2 - 2.0 * k2) / a0,
            (k2 - 2.0 * zp * w0 * k + w2) / a0,
        ];
        Ok(Notch {
            b,
            a,
            x: [0.0; 2],
            y: [0.0; 2],
            primed: false,
        })
    }

    /// Filters one sample. The first sample primes the state as if the input had always been
    /// there, so engaging the filter makes no transient; a non-finite input is passed on
    /// unfiltered and leaves the state untouched.
    pub fn filter(&mut self, input: f32) -> f32 {
        if !input.is_finite() {
            return input;
        }
        if !self.primed {
            self.x = [input; 2];
            self.y = [input; 2];
            self.primed = true;
        }
        let [b0, b1, b2] = self.b;
        let [a1, a2] = self.a;
        let [x1, x2] = self.x;
        let [y1, y2] = self.y;
        let output = b0 * input + b1 * x1 + b2 * x2 - a1 * y1 - a2 * y2;
        self.x = [input, x1];
        self.y = [output, y1];
        output
    }
}

/// The body-rate feedback filters: p, q, r each through its notch, or unfiltered.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RateFilter {
    notches: [Option<Notch>; 3],
}

impl RateFilter {
    /// Filters per axis (p, q, r); `None` passes the axis through.
    pub fn new(
        configs: &[Option<NotchConfig>; 3],
        ts_s: f32,
    ) -> Result<RateFilter, NotchConfigError> {
        let mut notches = [None; 3];
        for (slot, config) in notches.iter_mut().zip(configs) {
            if let Some(config) = config {
                *slot = Some(Notch::new(config, ts_s)?);
            }
        }
        Ok(RateFilter { notches })
    }

    /// The filtered rates.
    pub fn filter(&mut self, rates: [f32; 3]) -> [f32; 3] {
        let mut out = rates;
        for (value, notch) in out.iter_mut().zip(self.notches.iter_mut()) {
            if let Some(notch) = notch {
                *value = notch.filter(*value);
            }
        }
        out
    }
}

#[cfg(test)]
#[allow(clippy::indexing_slicing, clippy::arithmetic_side_effects)] // tests may index
mod tests {
    use super::*;

    /// The steady amplitude of the filter's response to a sine of `hz` at 100 Hz.
    fn gain(config: &NotchConfig, hz: f32) -> f32 {
        let ts = 0.01_f32;
        let Ok(mut notch) = Notch::new(config, ts) else {
            return f32::NAN;
        };
        let mut peak = 0.0_f32;
        for k in 0..4000 {
            let t = k as f32 * ts;
            let y = notch.filter(libm::sinf(2.0 * core::f32::consts::PI * hz * t));
            if k > 2000 {
                peak = peak.max(y.abs());
            }
        }
        peak
    }

    #[test]
    fn the_notch_removes_its_mode_and_passes_the_rigid_body_band() {
        let c = FUSELAGE_BENDING_NOTCH;
        // At the centre the gain is ζ_z/ζ_p = 0.1 (−20 dB), by the bilinear prewarping.
        assert!((gain(&c, 2.4) - 0.1).abs() < 0.01, "{}", gain(&c, 2.4));
        // Either side of the published 2–3 Hz the mode is still cut by more than 8 dB.
        assert!(gain(&c, 2.0) < 0.4 && gain(&c, 3.0) < 0.4);
        // The rigid-body band (0.05–0.3 Hz) passes within 2 %.
        assert!((gain(&c, 0.1) - 1.0).abs() < 0.02 && (gain(&c, 0.3) - 1.0).abs() < 0.03);
    }

    #[test]
    fn a_constant_passes_unchanged_from_the_first_sample() {
        let Ok(mut filter) = RateFilter::new(&[None, Some(FUSELAGE_BENDING_NOTCH), None], 0.01)
        else {
            panic!("design refused");
        };
        for _ in 0..50 {
            let out = filter.filter([0.1, 0.02, -0.03]);
            assert_eq!(out[0], 0.1);
            assert!((out[1] - 0.02).abs() < 1e-7, "{}", out[1]);
        }
        assert!(filter.filter([f32::NAN; 3])[1].is_nan());
        assert!((filter.filter([0.0, 0.02, 0.0])[1] - 0.02).abs() < 1e-7);
    }

    #[test]
    fn bad_designs_are_refused() {
        let mut c = FUSELAGE_BENDING_NOTCH;
        c.frequency_hz = 50.0;
        assert_eq!(Notch::new(&c, 0.01), Err(NotchConfigError::BadFrequency));
        let mut c = FUSELAGE_BENDING_NOTCH;
        c.zero_damping = 0.9;
        assert_eq!(Notch::new(&c, 0.01), Err(NotchConfigError::BadDamping));
    }
}
