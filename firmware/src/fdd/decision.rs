//! Decision making and fault isolation (source document section 2.2, eq. 5–6).
//!
//! Each channel's evaluation signal θ_k is compared with its threshold J_th,k: i_k = 1 where
//! θ_k ≥ J_th,k, else 0. The decision vector i is then read in one of two ways:
//! - **strong isolation**: each residual is decoupled from all faults but its own, so the set
//!   components of i name the faulty devices directly, and simultaneous faults are isolated;
//! - **weak isolation**: i is matched against the columns of a q × m_f fault signature matrix
//!   S; a matching column names the fault (or fault combination) it codes. A nonzero i that
//!   matches no column is its own outcome, [`Isolation::Unmatched`], never a guess.

use crate::fdd::MAX_CHANNELS;

/// Most faults (columns) a signature matrix codes.
pub const MAX_SIGNATURES: usize = 32;

/// The decision of eq. (5): a fault is indicated when θ ≥ J_th. A θ that is not a number is
/// no evidence of a fault.
pub fn decide(theta: f32, threshold: f32) -> bool {
    theta >= threshold
}

/// The decision vector i of eq. (6): bit k is i_k, for up to [`MAX_CHANNELS`] channels.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct DecisionVector(u32);

impl DecisionVector {
    /// No channel indicates a fault.
    pub const NONE: DecisionVector = DecisionVector(0);

    /// The vector with bits `bits` (bits at and past [`MAX_CHANNELS`] are dropped).
    pub const fn from_bits(bits: u32) -> Self {
        Self(bits & ((1u32 << MAX_CHANNELS) - 1))
    }

    /// The raw bits: bit k is i_k.
    pub const fn bits(self) -> u32 {
        self.0
    }

    /// Sets i_k; a `k` past [`MAX_CHANNELS`] is ignored.
    pub fn set(&mut self, k: usize, indicated: bool) {
        if k < MAX_CHANNELS {
            let mask = 1u32 << k;
            if indicated {
                self.0 |= mask;
            } else {
                self.0 &= !mask;
            }
        }
    }

    /// i_k (false past [`MAX_CHANNELS`]).
    pub const fn get(self, k: usize) -> bool {
        k < MAX_CHANNELS && (self.0 >> k) & 1 == 1
    }

    /// True if no component is set.
    pub const fn is_empty(self) -> bool {
        self.0 == 0
    }
}

/// The outcome of isolation for one decision vector.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Isolation {
    /// i = 0: no fault indicated.
    NoFault,
    /// Strong isolation: the set components of this vector are the faulty channels.
    Channels(DecisionVector),
    /// Weak isolation: i equals column `column` of the signature matrix.
    Signature {
        /// The matching column's index.
        column: usize,
    },
    /// Weak isolation: i is nonzero but equals no column; the fault is detected, not isolated.
    Unmatched(DecisionVector),
}

/// Why a signature matrix was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SignatureError {
    /// More than [`MAX_SIGNATURES`] columns.
    TooManyColumns,
    /// A column is all zeros: it would match the fault-free decision vector.
    ZeroColumn,
    /// Two columns are equal, so a match could not tell their faults apart.
    DuplicateColumn,
    /// A column has a bit at or past the matrix's row count q.
    BitOutsideRows,
}

impl core::fmt::Display for SignatureError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(match self {
            SignatureError::TooManyColumns => "the signature matrix has more than 32 columns",
            SignatureError::ZeroColumn => "a signature column is all zeros",
            SignatureError::DuplicateColumn => "two signature columns are equal",
            SignatureError::BitOutsideRows => {
                "a signature column sets a row past the last residual"
            }
        })
    }
}

/// A q × m_f fault signature matrix S, stored as one bit-column per fault.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SignatureMatrix {
    rows: usize,
    columns: heapless::Vec<DecisionVector, MAX_SIGNATURES>,
}

impl SignatureMatrix {
    /// The matrix with `rows` residuals (q) and the given columns (each a q-bit signature).
    pub fn new(rows: usize, columns: &[DecisionVector]) -> Result<Self, SignatureError> {
        let mut stored = heapless::Vec::new();
        let row_mask = if rows >= 32 {
            u32::MAX
        } else {
            (1u32 << rows).wrapping_sub(1)
        };
        for column in columns {
            if column.is_empty() {
                return Err(SignatureError::ZeroColumn);
            }
            if column.bits() & !row_mask != 0 {
                return Err(SignatureError::BitOutsideRows);
            }
            if stored.contains(column) {
                return Err(SignatureError::DuplicateColumn);
            }
            stored
                .push(*column)
                .map_err(|_| SignatureError::TooManyColumns)?;
        }
        Ok(Self {
            rows,
            columns: stored,
        })
    }

    /// The number of residuals q.
    pub fn rows(&self) -> usize {
        self.rows
    }

    /// The columns, one per coded fault.
    pub fn columns(&self) -> &[DecisionVector] {
        &self.columns
    }

    /// Weak isolation of `decision` against the columns.
    pub fn isolate(&self, decision: DecisionVector) -> Isolation {
        if decision.is_empty() {
            return Isolation::NoFault;
        }
        match self.columns.iter().position(|column| *column == decision) {
            Some(column) => Isolation::Signature { column },
            None => Isolation::Unmatched(decision),
        }
    }
}

/// Strong isolation: the decision vector itself names the faulty channels.
pub fn isolate_strong(decision: DecisionVector) -> Isolation {
    if decision.is_empty() {
        Isolation::NoFault
    } else {
        Isolation::Channels(decision)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn vector(bits: &[usize]) -> DecisionVector {
        let mut v = DecisionVector::NONE;
        for &b in bits {
            v.set(b, true);
        }
        v
    }

    #[test]
    fn decision_is_theta_at_or_above_threshold() {
        assert!(!decide(0.99, 1.0));
        assert!(decide(1.0, 1.0));
        assert!(decide(1.01, 1.0));
        assert!(!decide(f32::NAN, 1.0));
    }

    #[test]
    fn decision_vector_bits() {
        let mut v = DecisionVector::NONE;
        v.set(0, true);
        v.set(23, true);
        v.set(24, true); // ignored: past the last channel
        assert_eq!(v.bits(), 0x0080_0001);
        assert!(v.get(23) && !v.get(24) && !v.get(100));
        v.set(0, false);
        assert_eq!(v.bits(), 0x0080_0000);
        assert_eq!(DecisionVector::from_bits(u32::MAX).bits(), 0x00ff_ffff);
    }

    #[test]
    fn strong_isolation_keeps_simultaneous_faults() {
        assert_eq!(isolate_strong(DecisionVector::NONE), Isolation::NoFault);
        let both = vector(&[2, 19]);
        assert_eq!(isolate_strong(both), Isolation::Channels(both));
    }

    #[test]
    fn weak_isolation_matches_columns_and_reports_no_match() {
        // q = 3 residuals, m_f = 3 faults, each fault exciting two residuals:
        //       f1 f2 f3
        // r1 [  1  1  0 ]
        // r2 [  1  0  1 ]
        // r3 [  0  1  1 ]
        let s =
            SignatureMatrix::new(3, &[vector(&[0, 1]), vector(&[0, 2]), vector(&[1, 2])]).unwrap();
        assert_eq!(s.isolate(DecisionVector::NONE), Isolation::NoFault);
        assert_eq!(
            s.isolate(vector(&[0, 2])),
            Isolation::Signature { column: 1 }
        );
        assert_eq!(
            s.isolate(vector(&[1, 2])),
            Isolation::Signature { column: 2 }
        );
        // One residual alone, or all three (a double fault), match no column.
        assert_eq!(s.isolate(vector(&[0])), Isolation::Unmatched(vector(&[0])));
        assert_eq!(
            s.isolate(vector(&[0, 1, 2])),
            Isolation::Unmatched(vector(&[0, 1, 2]))
        );
    }

    #[test]
    fn malformed_signature_matrices_are_refused() {
        assert_eq!(
            SignatureMatrix::new(3, &[DecisionVector::NONE]),
            Err(SignatureError::ZeroColumn)
        );
        assert_eq!(
            SignatureMatrix::new(3, &[vector(&[0]), vector(&[0])]),
            Err(SignatureError::DuplicateColumn)
        );
        assert_eq!(
            SignatureMatrix::new(2, &[vector(&[2])]),
            Err(SignatureError::BitOutsideRows)
        );
        let many: std::vec::Vec<_> = (1..=33u32).map(DecisionVector::from_bits).collect();
        assert_eq!(
            SignatureMatrix::new(24, &many),
            Err(SignatureError::TooManyColumns)
        );
    }

    extern crate std;
}
