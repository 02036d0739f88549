//! The statistics identification is built on, over samples taken at a fixed interval and read
//! once or twice as iterators (never stored again, never indexed): mean and standard
//! deviation, a least-squares line with the standard error of its slope, and the small linear
//! solve of the sinusoid fit ([`crate::fdd::identification::spectral`]).
//!
//! All are O(n) in the samples, allocation-free, and return `None` rather than divide by a
//! degenerate sum.

/// Mean and (population) standard deviation; (0, 0) for no samples.
pub fn mean_and_std(values: impl Iterator<Item = f32> + Clone) -> (f32, f32) {
    let mut count = 0.0f32;
    let mut sum = 0.0f32;
    for v in values.clone() {
        sum += v;
        count += 1.0;
    }
    if count < 1.0 {
        return (0.0, 0.0);
    }
    let mean = sum / count;
    let var = values.map(|v| (v - mean) * (v - mean)).sum::<f32>() / count;
    (mean, libm::sqrtf(var))
}

/// A least-squares line v ≈ a + b·t through samples at t_k = k·dt.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LineFit {
    /// The slope b (per second).
    pub slope: f32,
    /// The fitted value at the last sample.
    pub last: f32,
    /// The standard deviation of the samples about the line.
    pub residual_std: f32,
    /// The standard error of the slope, σ_e / √Σ(t − t̄)², from the fit's own residual.
    pub slope_std: f32,
    /// The fraction of the samples' variance the line explains (R², 0 for a flat signal).
    pub r_squared: f32,
    /// The samples fitted.
    pub count: usize,
}

/// The least-squares line through (k·dt_s, v_k), from at least three samples. The time origin
/// is the window's centre, so the sums stay well conditioned in f32 over long windows.
pub fn fit_line(values: impl Iterator<Item = f32> + Clone, dt_s: f32) -> Option<LineFit> {
    let count = values.clone().count();
    let n = count as f32;
    if count < 3 || dt_s.is_nan() || dt_s <= 0.0 {
        return None;
    }
    let centre = 0.5 * (n - 1.0);
    let (mut sv, mut stt, mut stv) = (0.0f32, 0.0f32, 0.0f32);
    for (k, v) in values.clone().enumerate() {
        let t = (k as f32 - centre) * dt_s;
        sv += v;
        stt += t * t;
        stv += t * v;
    }
    if stt <= 0.0 {
        return None;
    }
    let slope = stv / stt;
    let intercept = sv / n;
    let (mut squares, mut total) = (0.0f32, 0.0f32);
    for (k, v) in values.enumerate() {
        let t = (k as f32 - centre) * dt_s;
        let e = v - (intercept + slope * t);
        squares += e * e;
        total += (v - intercept) * (v - intercept);
    }
    let residual_std = libm::sqrtf(squares / n);
    Some(LineFit {
        slope,
        last: intercept + slope * centre * dt_s,
        residual_std,
        // n − 2 degrees of freedom: the line took two.
        slope_std: libm::sqrtf(squares / (n - 2.0) / stt),
        r_squared: if total > 0.0 {
            (1.0 - squares / total).clamp(0.0, 1.0)
        } else {
            0.0
        },
        count,
    })
}

/// Solves the symmetric positive definite 4×4 system a·x = b by Gaussian elimination with
/// partial pivoting; `None` when a pivot vanishes (the basis is degenerate over the samples).
pub fn solve4(mut a: [[f32; 4]; 4], mut b: [f32; 4]) -> Option<[f32; 4]> {
    for col in 0..4 {
        // Partial pivoting over the rows at and below `col`.
        let mut pivot = col;
        for row in col..4 {
            if libm::fabsf(*a.get(row)?.get(col)?) > libm::fabsf(*a.get(pivot)?.get(col)?) {
                pivot = row;
            }
        }
        a.swap(col, pivot);
        b.swap(col, pivot);
        let p = *a.get(col)?.get(col)?;
        if p.is_nan() || libm::fabsf(p) <= 1e-12 {
            return None;
        }
        let pivot_row = *a.get(col)?;
        let pivot_b = *b.get(col)?;
        for row in col.saturating_add(1)..4 {
            let r = a.get_mut(row)?;
            let factor = *r.get(col)? / p;
            for (x, y) in r.iter_mut().zip(pivot_row.iter()) {
                *x -= factor * y;
            }
            *b.get_mut(row)? -= factor * pivot_b;
        }
    }
    let mut x = [0.0f32; 4];
    for row in (0..4).rev() {
        let r = a.get(row)?;
        let mut sum = *b.get(row)?;
        for k in row.saturating_add(1)..4 {
            sum -= r.get(k)? * x.get(k)?;
        }
        *x.get_mut(row)? = sum / r.get(row)?;
    }
    Some(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_through_a_ramp_has_its_slope_and_no_error() {
        // v = 1 + 0.5 t at 0.1 s: slope 0.5, last value 1 + 0.5 · 0.9 = 1.45.
        let values = (0..10).map(|k| 1.0 + 0.5 * k as f32 * 0.1);
        let fit = fit_line(values, 0.1).unwrap();
        assert!((fit.slope - 0.5).abs() < 1e-5);
        assert!((fit.last - 1.45).abs() < 1e-5);
        assert!(fit.residual_std < 1e-5 && fit.slope_std < 1e-4);
        assert!((fit.r_squared - 1.0).abs() < 1e-5);
        assert!(fit_line([1.0, 2.0].into_iter(), 0.1).is_none());
    }

    #[test]
    fn slope_error_of_alternating_noise_is_the_closed_form() {
        // v = (e, −e, e, −e) at t = (−1.5, −0.5, 0.5, 1.5)·dt: Σt² = 5 dt² and
        // Σt·v = e·dt·(−1.5 + 0.5 + 0.5 − 1.5) = −2 e·dt, so the slope is −0.4 e/dt.
        let (e, dt) = (1.0f32, 1.0f32);
        let fit = fit_line([e, -e, e, -e].into_iter(), dt).unwrap();
        assert!((fit.slope - (-2.0 / 5.0)).abs() < 1e-6);
        // Residuals v − b·t = (1 − 0.6, −1 − 0.2, 1 + 0.2, −1 + 0.6) = (0.4, −1.2, 1.2, −0.4),
        // squares 0.16 + 1.44 + 1.44 + 0.16 = 3.2; se = √(3.2 / (4 − 2) / 5) = √0.32.
        assert!(
            (fit.slope_std - 0.32f32.sqrt()).abs() < 1e-5,
            "{}",
            fit.slope_std
        );
    }

    #[test]
    fn four_by_four_solve_and_a_singular_system() {
        let a = [
            [4.0, 1.0, 0.0, 0.0],
            [1.0, 3.0, 1.0, 0.0],
            [0.0, 1.0, 2.0, 0.5],
            [0.0, 0.0, 0.5, 1.0],
        ];
        let x = [1.0, -2.0, 3.0, 0.5];
        let b = [
            4.0 * x[0] + x[1],
            x[0] + 3.0 * x[1] + x[2],
            x[1] + 2.0 * x[2] + 0.5 * x[3],
            0.5 * x[2] + x[3],
        ];
        let got = solve4(a, b).unwrap();
        for (g, w) in got.iter().zip(x) {
            assert!((g - w).abs() < 1e-5, "{got:?}");
        }
        assert!(solve4([[1.0; 4]; 4], [1.0; 4]).is_none());
        let (mean, std) = mean_and_std([1.0f32, 3.0].into_iter());
        assert_eq!((mean, std), (2.0, 1.0));
    }
}
