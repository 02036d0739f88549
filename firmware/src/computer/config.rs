//! The FCC's configuration: its rate and every part's tuning in one value, validated once by
//! [`super::FlightControlComputer::new`] (the rate, and the FDD's sample time against it).

use crate::control::direct::DirectGains;
use crate::control::distribution::{Allocator, DistributionConfig, DistributionConfigError};
use crate::control::indi::{IndiConfig, IndiConfigError};
use crate::control::ndi::{NdiConfig, NdiConfigError};
use crate::control::reconfiguration::{ReconfigurationConfig, ReconfigurationConfigError};
use crate::fdd::{self, FddConfig};

/// Lowest FCC rate (Hz).
pub const MIN_RATE_HZ: u32 = 50;
/// Highest FCC rate (Hz).
pub const MAX_RATE_HZ: u32 = 400;

/// Why an FCC configuration was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FccConfigError {
    /// The rate is outside [`MIN_RATE_HZ`]..=[`MAX_RATE_HZ`].
    Rate(u32),
    /// The FDD configuration's sample time is not 1 / rate.
    FddSampleTime,
    /// The FDD configuration was refused.
    Fdd(fdd::ConfigError),
    /// The NDI design was refused.
    Ndi(NdiConfigError),
    /// The INDI design was refused.
    Indi(IndiConfigError),
    /// The distribution tuning was refused.
    Distribution(DistributionConfigError),
    /// The re-admission timing was refused.
    Reconfiguration(ReconfigurationConfigError),
    /// A direct-law gain is not in (0, 1] rad.
    DirectGains,
}

/// The inner loop: what turns the outer loops' rate commands into the moments the
/// distribution allocates.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum InnerLoop {
    /// Nonlinear dynamic inversion of the on-board model ([`crate::control::ndi`]).
    #[default]
    Ndi,
    /// Incremental NDI: the moment increment from the measured angular acceleration and
    /// actuator positions ([`crate::control::indi`]).
    Indi,
    /// No inner loop: the direct law ([`crate::control::direct`]), stick and pedals to the
    /// surfaces, no autopilot, no autothrottle, no distribution.
    Direct,
}

/// The whole FCC configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct FccConfig {
    /// Cycle rate (Hz), 50..=400.
    pub rate_hz: u32,
    /// Cycles a measurement group may be bad before the computer degrades.
    pub max_stale_cycles: u32,
    /// The fault monitoring bank (its `ts_s` must be 1 / `rate_hz`).
    pub fdd: FddConfig,
    /// The NDI inner loop's design.
    pub ndi: NdiConfig,
    /// The INDI inner loop's design (read only when it flies).
    pub indi: IndiConfig,
    /// The distribution's weights and passes (its sample time is set from `rate_hz`).
    pub distribution: DistributionConfig,
    /// The allocator the distribution solves with.
    pub allocation: Allocator,
    /// The inner loop.
    pub inner_loop: InnerLoop,
    /// The direct law's gains (read only when it flies).
    pub direct: DirectGains,
    /// The autothrottle may hold an airspeed when the modes ask for it; false: the throttles
    /// follow the levers in every law.
    pub autothrottle: bool,
    /// Re-admission timing.
    pub reconfiguration: ReconfigurationConfig,
}

impl FccConfig {
    /// The standard configuration at `rate_hz` (the FDD's standard bank, default tuning,
    /// 0.2 s of tolerated stale data, the redistributed pseudo-inverse and NDI).
    pub fn standard(rate_hz: u32) -> FccConfig {
        let ts_s = 1.0 / rate_hz.max(1) as f32;
        FccConfig {
            rate_hz,
            max_stale_cycles: (rate_hz / 5).max(1),
            fdd: FddConfig::standard(ts_s),
            ndi: NdiConfig::default(),
            indi: IndiConfig::default(),
            distribution: DistributionConfig::default_for(ts_s),
            allocation: Allocator::default(),
            inner_loop: InnerLoop::default(),
            direct: DirectGains::default(),
            autothrottle: true,
            reconfiguration: ReconfigurationConfig::default(),
        }
    }
}

impl Default for FccConfig {
    /// 100 Hz.
    fn default() -> FccConfig {
        FccConfig::standard(100)
    }
}
