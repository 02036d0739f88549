//! The air a scenario flies through, as its `[environment]` table describes it: steady wind,
//! the severity of the Dryden turbulence, the temperature offset and discrete 1−cosine gusts.
//!
//! Owns the description only; the host's plant (`plant::turbulence`) owns the turbulence
//! filters and the gust's velocity profile, and draws every random value from the scenario's
//! seed.

use serde::{Deserialize, Serialize};

/// Turbulence severity (MIL-F-8785C).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TurbulenceSeverity {
    /// Calm air.
    #[default]
    None,
    /// Light: W20 = 15 kt, probability of exceedance 10⁻².
    Light,
    /// Moderate: W20 = 30 kt, 10⁻³.
    Moderate,
    /// Severe: W20 = 45 kt, 10⁻⁵.
    Severe,
}

/// A discrete 1−cosine gust: v(x) = (V_m/2)·(1 − cos(π·x/d)) for 0 ≤ x ≤ 2d, x the distance
/// flown since `t_start_s` (MIL-F-8785C discrete gust).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DiscreteGust {
    /// Time the aircraft enters the gust (s).
    pub t_start_s: f64,
    /// Half-length d (m): the gust peaks d after its start.
    pub half_length_m: f64,
    /// Peak air velocity V_m along each body axis (m/s); vertical positive down.
    pub amplitude_mps: [f64; 3],
}

/// Environment of the run.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Environment {
    /// Dryden turbulence severity.
    #[serde(default)]
    pub turbulence: TurbulenceSeverity,
    /// Steady wind (m/s, north, east, down: the air's velocity).
    #[serde(default)]
    pub wind_ned_mps: [f64; 3],
    /// ISA temperature offset (K).
    #[serde(default)]
    pub temperature_offset_k: f64,
    /// Discrete 1−cosine gusts.
    #[serde(default)]
    pub gusts: Vec<DiscreteGust>,
}
