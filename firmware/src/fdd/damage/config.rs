//! The declaration of the surface-damage monitor, carried in the FDD image next to the
//! actuator channels and the flight sensors ([`crate::fdd::FddConfig::damage`]).

use serde::{Deserialize, Serialize};

/// The surface-damage monitor's filters, windows and thresholds (see [`super`] for what each
/// enters). A file that names some fields takes the others from [`DamageConfig::standard`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DamageConfig {
    /// False: the estimates run for the display, but no surface is declared damaged.
    pub enabled: bool,
    /// The band's high-pass corner (Hz).
    pub high_pass_hz: f32,
    /// The band's low-pass corner (Hz).
    pub low_pass_hz: f32,
    /// Time constant of the estimates' exponential forgetting (s).
    pub window_s: f32,
    /// A group is excited when its filtered deflection's RMS over the window reaches this
    /// fraction of its travel; below it the verdict is "not enough excitation".
    pub min_excitation: f32,
    /// A group is indicated when its estimated effectiveness factor is at most this ...
    pub factor_threshold: f32,
    /// ... and the estimate's loss of effect (1 − factor) is at least this many standard
    /// deviations.
    pub significance: f32,
    /// A group with a mirror on the other side is indicated only when its factor is this much
    /// below its mirror's ...
    pub asymmetry: f32,
    /// ... by this many standard deviations of the difference: a loss both sides show alike
    /// is the on-board model's own error (flaps, Mach, the parametric uncertainty), not
    /// damage.
    pub asymmetry_significance: f32,
    /// The best-fitting group is isolated when it fits better than every other group by this
    /// many variance units (a log-likelihood ratio of twice its value).
    pub isolation_margin: f32,
    /// The isolation must hold this long before the group is declared damaged (s) ...
    pub dwell_s: f32,
    /// ... and its factor be known to this standard deviation: the size is part of the
    /// verdict.
    pub identification_sigma: f32,
    /// An indication no single group explains for this long is reported unexplained (s).
    pub unexplained_s: f32,
    /// Nothing is indicated for this long after the monitor starts (its filters settle) (s).
    pub settle_s: f32,
}

impl DamageConfig {
    /// The standard monitor (the values and their reasons in docs/damage-monitoring.md).
    pub const fn standard() -> DamageConfig {
        DamageConfig {
            enabled: true,
            high_pass_hz: 0.1,
            low_pass_hz: 1.0,
            window_s: 4.0,
            min_excitation: 0.015,
            factor_threshold: 0.7,
            significance: 4.0,
            asymmetry: 0.3,
            asymmetry_significance: 2.0,
            isolation_margin: 16.0,
            dwell_s: 0.5,
            identification_sigma: 0.15,
            unexplained_s: 2.0,
            settle_s: 5.0,
        }
    }

    /// Checks every value; the monitor runs any configuration that passes.
    pub fn validate(&self, ts_s: f32) -> Result<(), DamageConfigError> {
        let nyquist = 0.5 / ts_s;
        let band = self.high_pass_hz > 0.0
            && self.low_pass_hz > 2.0 * self.high_pass_hz
            && self.low_pass_hz < 0.4 * nyquist;
        if !(band && self.high_pass_hz.is_finite() && self.low_pass_hz.is_finite()) {
            return Err(DamageConfigError::Band);
        }
        let positive = [
            self.window_s,
            self.min_excitation,
            self.significance,
            self.asymmetry_significance,
            self.identification_sigma,
        ];
        let non_negative = [
            self.isolation_margin,
            self.dwell_s,
            self.unexplained_s,
            self.settle_s,
        ];
        let ok = positive.iter().all(|v| v.is_finite() && *v > 0.0)
            && non_negative.iter().all(|v| v.is_finite() && *v >= 0.0)
            && self.window_s >= 10.0 * ts_s
            && self.window_s <= 600.0
            && self.dwell_s <= 60.0
            && self.unexplained_s <= 600.0
            && self.settle_s <= 600.0;
        if !ok {
            return Err(DamageConfigError::Timing);
        }
        if !(self.factor_threshold > 0.0
            && self.factor_threshold < 1.0
            && self.asymmetry >= 0.0
            && self.asymmetry < 1.0)
        {
            return Err(DamageConfigError::FactorThreshold);
        }
        Ok(())
    }
}

impl Default for DamageConfig {
    fn default() -> Self {
        DamageConfig::standard()
    }
}

/// Why a damage monitor declaration was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DamageConfigError {
    /// The band is not 0 < high pass < low pass / 2, low pass below 0.4 × Nyquist.
    Band,
    /// A window, excitation, significance, margin or time is out of range.
    Timing,
    /// The factor threshold is not inside (0, 1), or the asymmetry not in [0, 1).
    FactorThreshold,
}

impl core::fmt::Display for DamageConfigError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(match self {
            DamageConfigError::Band => {
                "surface_damage: need 0 < high_pass_hz < low_pass_hz / 2 and low_pass_hz \
                 below 0.4 × the Nyquist frequency"
            }
            DamageConfigError::Timing => {
                "surface_damage: window_s (10 samples to 600 s), min_excitation and \
                 significance must be positive; isolation_margin, dwell_s, unexplained_s and \
                 settle_s non-negative and finite"
            }
            DamageConfigError::FactorThreshold => {
                "surface_damage: factor_threshold must be between 0 and 1, asymmetry from 0 to \
                 below 1"
            }
        })
    }
}
