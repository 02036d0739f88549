//! The one filter every signal of the surface-damage monitor passes: a band pass H(s), the
//! product of a first-order high pass (which removes the trim moments, slow model errors and
//! sensor biases) and a second-order Butterworth low pass (which removes the sensor noise and
//! the elastic modes above the rigid body's band):
//!
//! H(s) = s/(s + ω_h) · ω_l²/(s² + √2·ω_l·s + ω_l²),
//!
//! and its derivative s·H(s) for the body rates, so that the angular acceleration is never
//! differentiated from raw samples. Both are discretised by the bilinear transform, under
//! which the discrete s·H is the bilinear derivative of the discrete H exactly: the measured
//! path (s·H on the rates) and the model path (H on the moments) see the same filter.

/// Second-order section in transposed direct form II, f32.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Biquad {
    b: [f32; 3],
    a: [f32; 2],
    s: [f32; 2],
}

impl Biquad {
    /// The bilinear transform of (n2·s² + n1·s + n0)/(d2·s² + d1·s + d0) at sample time `ts`.
    fn bilinear(n: [f32; 3], d: [f32; 3], ts: f32) -> Biquad {
        let k = 2.0 / ts;
        let k2 = k * k;
        let [n2, n1, n0] = n;
        let [d2, d1, d0] = d;
        let a0 = d2 * k2 + d1 * k + d0;
        Biquad {
            b: [
                (n2 * k2 + n1 * k + n0) / a0,
                (2.0 * n0 - 2.0 * n2 * k2) / a0,
                (n2 * k2 - n1 * k + n0) / a0,
            ],
            a: [
                (2.0 * d0 - 2.0 * d2 * k2) / a0,
                (d2 * k2 - d1 * k + d0) / a0,
            ],
            s: [0.0; 2],
        }
    }

    fn step(&mut self, x: f32) -> f32 {
        let y = self.b[0] * x + self.s[0];
        self.s[0] = self.b[1] * x - self.a[0] * y + self.s[1];
        self.s[1] = self.b[2] * x - self.a[1] * y;
        y
    }

    /// Sets the state to the steady state of a constant input `x` (a high pass's: zero out).
    fn settle(&mut self, x: f32) {
        // In steady state y = g·x with g the DC gain; the states follow from the recursions.
        let g = (self.b[0] + self.b[1] + self.b[2]) / (1.0 + self.a[0] + self.a[1]);
        let y = g * x;
        self.s[1] = self.b[2] * x - self.a[1] * y;
        self.s[0] = y - self.b[0] * x;
    }
}

/// The monitor's filter design.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BandDesign {
    high: Biquad,
    low: Biquad,
    derivative: Biquad,
}

impl BandDesign {
    /// The band from `high_pass_hz` to `low_pass_hz` at sample time `ts_s`.
    pub fn new(high_pass_hz: f32, low_pass_hz: f32, ts_s: f32) -> BandDesign {
        let tau = 2.0 * core::f32::consts::PI;
        let (wh, wl) = (tau * high_pass_hz, tau * low_pass_hz);
        let lp_den = [1.0, core::f32::consts::SQRT_2 * wl, wl * wl];
        BandDesign {
            high: Biquad::bilinear([0.0, 1.0, 0.0], [0.0, 1.0, wh], ts_s),
            low: Biquad::bilinear([0.0, 0.0, wl * wl], lp_den, ts_s),
            derivative: Biquad::bilinear([0.0, wl * wl, 0.0], lp_den, ts_s),
        }
    }

    /// A fresh H.
    pub fn band(&self) -> Band {
        Band {
            high: self.high,
            low: self.low,
        }
    }

    /// A fresh s·H.
    pub fn band_derivative(&self) -> Band {
        Band {
            high: self.high,
            low: self.derivative,
        }
    }
}

/// One signal's filter, H or s·H.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Band {
    high: Biquad,
    low: Biquad,
}

impl Band {
    /// The filtered value of the next sample.
    pub fn step(&mut self, x: f32) -> f32 {
        let h = self.high.step(x);
        self.low.step(h)
    }

    /// Starts from a signal that has held `x` for ever: the output is zero.
    pub fn settle(&mut self, x: f32) {
        self.high.settle(x);
        self.low.settle(0.0);
    }
}

#[cfg(test)]
#[allow(clippy::indexing_slicing, clippy::arithmetic_side_effects)] // tests may index
mod tests {
    use super::*;

    const TS: f32 = 0.01;

    /// The steady-state gain of `band` to a sine of `hz`, from the last 6 s of 40 s (two
    /// periods at the lowest frequency tested).
    fn gain(band: &mut Band, hz: f32) -> f32 {
        let mut peak = 0.0_f32;
        for k in 0..4_000 {
            let t = k as f32 * TS;
            let y = band.step(libm::sinf(2.0 * core::f32::consts::PI * hz * t));
            if k >= 3_400 {
                peak = peak.max(y.abs());
            }
        }
        peak
    }

    #[test]
    fn the_band_passes_the_rigid_body_and_rejects_trim_and_noise() {
        let design = BandDesign::new(0.05, 1.0, TS);
        // |H(jω)| by hand: the high pass ω/√(ω² + ω_h²), the Butterworth 1/√(1 + (ω/ω_l)⁴).
        for (hz, expected) in [(0.3_f32, 0.98243_f32), (1.0, 0.70623), (4.0, 0.06237)] {
            let high = hz / libm::sqrtf(hz * hz + 0.05 * 0.05);
            let low = 1.0 / libm::sqrtf(1.0 + libm::powf(hz / 1.0, 4.0));
            assert!((high * low - expected).abs() < 1e-3, "{hz}: {}", high * low);
            let measured = gain(&mut design.band(), hz);
            // The bilinear transform warps frequency by tan(ωT/2)/(ωT/2): 0.3 % at 1 Hz.
            assert!(
                (measured - expected).abs() < 0.01 * expected + 2e-3,
                "{hz}: {measured}"
            );
        }
        // A constant, after settling, leaves nothing; a step decays with the high pass.
        let mut band = design.band();
        band.settle(3.0);
        assert!(band.step(3.0).abs() < 1e-6);
    }

    #[test]
    fn the_derivative_band_is_the_derivative_of_the_band() {
        // sin(ωt) through s·H has the amplitude ω·|H(jω)|.
        let design = BandDesign::new(0.05, 1.0, TS);
        for hz in [0.3_f32, 0.8] {
            let w = 2.0 * core::f32::consts::PI * hz;
            let band = gain(&mut design.band(), hz);
            let derivative = gain(&mut design.band_derivative(), hz);
            assert!((derivative - w * band).abs() < 0.01 * w * band, "{hz}");
        }
        // And sample by sample, the bilinear derivative of the band's output.
        let (mut h, mut d) = (design.band(), design.band_derivative());
        let (mut last, mut last_d) = (0.0_f32, 0.0_f32);
        for k in 0..2_000 {
            let t = k as f32 * TS;
            let x = libm::sinf(1.3 * t) + 0.2 * libm::sinf(5.0 * t);
            let (y, yd) = (h.step(x), d.step(x));
            // Bilinear: (y_k − y_{k−1})·2/T = ẏ_k + ẏ_{k−1}.
            if k > 0 {
                let lhs = (y - last) * 2.0 / TS;
                assert!(
                    (lhs - (yd + last_d)).abs() < 2e-3,
                    "{k}: {lhs} {}",
                    yd + last_d
                );
            }
            (last, last_d) = (y, yd);
        }
    }
}
