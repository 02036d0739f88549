//! Fault detection and diagnosis (FDD): the fault monitoring chain of the source document's
//! section 2 and Fig. 2, at component level (one channel per monitored actuator).
//!
//! Per channel, each FCC step runs:
//! 1. [`residual`]: the input nonlinearity F of eq. (8), the first-order actuator model of
//!    eq. (7) discretised by zero-order hold, and the residual r = u_ac − G_u ũ of eq. (9);
//! 2. [`evaluation`]: the evaluation signal θ, as the sliding window of eq. (1–2) or the
//!    Narendra signal of eq. (3–4); beside it, for surfaces, [`oscillation`]: the
//!    oscillatory-failure monitor, which counts the residual's oscillations;
//! 3. [`decision`]: i = 1 where θ ≥ J_th (eq. 5–6), and isolation, strong (the vector i itself)
//!    or weak (matching i against the columns of a fault signature matrix);
//! 4. [`supervision`]: confirmation, latch and fault-cleared logic around the decision, which
//!    gives the event times of the source document's Fig. 7;
//! 5. [`identification`]: the fault's type and size from window statistics (section 2.3);
//!    a surface identified as oscillating while excluded is *passivated*: the FDD reports the
//!    actuator's damping mode for the FCC to command, and the channel stays excluded.
//!
//! The verdicts are [`crate::health`]'s words, which the controller's reconfiguration reads.
//!
//! [`config`] declares the whole bank from one value, and [`system`] builds and runs it.

pub mod config;
pub mod damage;
pub mod decision;
pub mod evaluation;
pub mod identification;
pub mod oscillation;
pub mod residual;
pub mod sensors;
pub mod supervision;
pub mod system;

pub use config::{ChannelConfig, ConfigError, EvaluatorConfig, FddConfig, ImageError};
pub use identification::IdentifiedFault;
pub use system::{ChannelSample, ChannelStatus, FddSystem};

/// Most channels one FDD system monitors (one per aircraft input).
pub const MAX_CHANNELS: usize = crate::inputs::INPUT_COUNT;

/// Deterministic measurement noise for the tests (the FDD's, the distribution's random cases).
#[cfg(test)]
pub(crate) mod test_noise {
    /// Roughly Gaussian noise (a sum of 12 xorshift uniforms), seeded.
    pub(crate) struct Noise(pub(crate) u64);

    impl Noise {
        /// The next uniform sample in [0, 1) (xorshift64).
        pub(crate) fn unit(&mut self) -> f32 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            (self.0 >> 40) as f32 / (1u64 << 24) as f32
        }

        /// The next sample, with standard deviation `sigma`.
        pub(crate) fn next(&mut self, sigma: f32) -> f32 {
            let sum: f32 = (0..12).map(|_| self.unit()).sum();
            (sum - 6.0) * sigma
        }
    }
}
