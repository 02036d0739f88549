//! The small fixed-size linear algebra the control distribution needs: a Cholesky solve of the
//! symmetric positive definite system `A y = b` of dimension [`crate::control::AXES`], in f32
//! or f64.
//!
//! Hand-written rather than taken from a matrix crate because it is a dozen lines of bounded
//! loops over stack arrays, with no index that can panic: every access goes through `get`, and
//! a non-positive or non-finite pivot is an answer (`None`), not a crash.

/// The arithmetic [`cholesky_solve`] needs: f32 for the pseudo-inverse, f64 for the WLS
/// solver's small system (see [`crate::control::distribution::active_set`]).
pub trait Real:
    Copy
    + PartialOrd
    + core::ops::Add<Output = Self>
    + core::ops::Sub<Output = Self>
    + core::ops::Mul<Output = Self>
    + core::ops::Div<Output = Self>
    + core::iter::Sum<Self>
{
    /// Zero.
    const ZERO: Self;
    /// The square root (libm's, so every target rounds alike).
    fn sqrt(self) -> Self;
    /// Neither NaN nor infinite.
    fn finite(self) -> bool;
}

impl Real for f32 {
    const ZERO: f32 = 0.0;
    fn sqrt(self) -> f32 {
        libm::sqrtf(self)
    }
    fn finite(self) -> bool {
        self.is_finite()
    }
}

impl Real for f64 {
    const ZERO: f64 = 0.0;
    fn sqrt(self) -> f64 {
        libm::sqrt(self)
    }
    fn finite(self) -> bool {
        self.is_finite()
    }
}

/// Solves `A y = b` for a symmetric positive definite `A` by Cholesky factorisation
/// `A = L Lᵀ`, forward and back substitution.
///
/// Only the lower triangle of `a` is read. Returns `None` if a pivot is not positive and
/// finite (the matrix is not positive definite to working precision) or the result is not
/// finite. The work is fixed: N³/6 multiply-adds for the factor, N² for the two solves.
#[must_use]
// `T` is f32 or f64 (the only implementations of the crate-private `Real`): their arithmetic
// cannot panic, it rounds, overflows to infinity or gives NaN, which the pivot and result
// checks turn into `None`.
#[allow(clippy::arithmetic_side_effects)]
pub fn cholesky_solve<T: Real, const N: usize>(a: &[[T; N]; N], b: &[T; N]) -> Option<[T; N]> {
    let mut l = [[T::ZERO; N]; N];
    for i in 0..N {
        let row_a = a.get(i)?;
        for j in 0..=i {
            let row_i = *l.get(i)?;
            let row_j = *l.get(j)?;
            let dot: T = row_i
                .iter()
                .zip(row_j.iter())
                .take(j)
                .map(|(x, y)| *x * *y)
                .sum();
            let sum = *row_a.get(j)? - dot;
            let value = if i == j {
                if !(sum > T::ZERO && sum.finite()) {
                    return None;
                }
                sum.sqrt()
            } else {
                sum / *row_j.get(j)?
            };
            *l.get_mut(i)?.get_mut(j)? = value;
        }
    }
    // L z = b.
    let mut z = [T::ZERO; N];
    for i in 0..N {
        let row = l.get(i)?;
        let dot: T = row.iter().zip(z.iter()).take(i).map(|(x, y)| *x * *y).sum();
        *z.get_mut(i)? = (*b.get(i)? - dot) / *row.get(i)?;
    }
    // Lᵀ y = z, from the last row up.
    let mut y = [T::ZERO; N];
    for i in (0..N).rev() {
        let dot: T = l
            .iter()
            .zip(y.iter())
            .skip(i.saturating_add(1))
            .map(|(row, yk)| row.get(i).copied().unwrap_or(T::ZERO) * *yk)
            .sum();
        *y.get_mut(i)? = (*z.get(i)? - dot) / *l.get(i)?.get(i)?;
    }
    y.iter().all(|v| v.finite()).then_some(y)
}

#[cfg(test)]
#[allow(clippy::indexing_slicing, clippy::arithmetic_side_effects)] // tests may index
mod tests {
    use super::*;

    #[test]
    fn solves_a_hand_factored_system() {
        // A = L Lᵀ with L = [[2,0,0],[1,3,0],[-1,2,1]]; y = [1, -2, 0.5].
        let a = [[4.0, 2.0, -2.0], [2.0, 10.0, 5.0], [-2.0, 5.0, 6.0]];
        let y_true = [1.0_f32, -2.0, 0.5];
        let b = [
            4.0 * 1.0 + 2.0 * -2.0 + -2.0 * 0.5,
            2.0 * 1.0 + 10.0 * -2.0 + 5.0 * 0.5,
            -2.0 * 1.0 + 5.0 * -2.0 + 6.0 * 0.5,
        ];
        let y = cholesky_solve(&a, &b).unwrap_or([f32::NAN; 3]);
        for (got, want) in y.iter().zip(y_true.iter()) {
            assert!((got - want).abs() < 1e-5, "{got} vs {want}");
        }
    }

    #[test]
    fn rejects_singular_indefinite_and_nan() {
        let singular = [[1.0, 1.0], [1.0, 1.0]];
        assert_eq!(cholesky_solve(&singular, &[1.0, 1.0]), None);
        let indefinite = [[1.0, 0.0], [0.0, -1.0]];
        assert_eq!(cholesky_solve(&indefinite, &[1.0, 1.0]), None);
        let nan = [[f32::NAN, 0.0], [0.0, 1.0]];
        assert_eq!(cholesky_solve(&nan, &[1.0, 1.0]), None);
    }
}
