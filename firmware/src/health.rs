//! The words the fault monitoring ([`crate::fdd`]) and the controller ([`crate::control`]) share
//! about one input's channel: its [`HealthState`] and the [`FaultType`] identified on it.
//!
//! The fault monitoring decides them (supervision, section 2 and Fig. 7 of the source document;
//! identification, section 2.3); the reconfiguration acts on them (section 3.1.2). One type
//! each, so the verdict reaches the controller as it was decided, with no translation between
//! two copies that could drift. Their names ([`HealthState::name`], [`FaultType::name`]) are
//! the ones logs, summaries and displays write.

/// A channel's supervised state, as the fault monitoring display shows it and the
/// reconfiguration acts on it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum HealthState {
    /// No fault indicated.
    #[default]
    Healthy,
    /// The fault is indicated but not yet confirmed: no action yet.
    Detected,
    /// The fault is confirmed and latched: the device must be excluded.
    Isolated,
    /// Isolated, and the fault's type and size are known: it may be compensated.
    Identified,
    /// A fault that was isolated has gone for the dwell time: the device may be re-admitted
    /// (after t_norm).
    Cleared,
}

impl HealthState {
    /// True while the device must get no command (isolated or identified).
    pub const fn excluded(self) -> bool {
        matches!(self, HealthState::Isolated | HealthState::Identified)
    }

    /// The state's name in logs and displays.
    pub const fn name(self) -> &'static str {
        match self {
            HealthState::Healthy => "healthy",
            HealthState::Detected => "detected",
            HealthState::Isolated => "isolated",
            HealthState::Identified => "identified",
            HealthState::Cleared => "cleared",
        }
    }
}

/// The type of an identified actuator fault; the unit of its size is given per type.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum FaultType {
    /// The surface holds a position whatever it is commanded (size: the position, rad, or
    /// throttle fraction).
    Stuck,
    /// The surface moves away at a constant rate (size: the rate; the moment is taken at the
    /// measured position).
    Runaway,
    /// The surface ran away at a constant rate and came to rest, at a stop or jammed (size:
    /// the rate; where it rests is the identification's `stop_position`).
    RunawayThenStuck,
    /// The surface is disconnected from its actuator and floats where its hinge moment
    /// vanishes, near zero deflection, whatever its command (size: its mean position, rad).
    Disconnected,
    /// The actuator reaches only a fraction of its commanded travel (size: the fraction).
    LossOfEfficiency,
    /// The surface oscillates, the oscillatory failure case, OFC (size: the amplitude).
    Oscillatory,
    /// The engine runs down (flame-out, rollback) whatever its lever says (size: the thrust it
    /// keeps, as a fraction of the thrust the engine model gives for the lever; 0 for a
    /// windmilling engine). Only throttle channels have it; a lever that holds while its
    /// command moves is [`FaultType::Stuck`] at the N1 fraction it holds.
    EngineFailure,
}

impl FaultType {
    /// The type's name in logs and displays.
    pub const fn name(self) -> &'static str {
        match self {
            FaultType::Stuck => "stuck",
            FaultType::Runaway => "runaway",
            FaultType::RunawayThenStuck => "runaway_then_stuck",
            FaultType::Disconnected => "disconnected",
            FaultType::LossOfEfficiency => "loss_of_efficiency",
            FaultType::Oscillatory => "oscillatory",
            FaultType::EngineFailure => "engine_failure",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_the_logged_ones_and_only_isolated_or_identified_exclude() {
        let states = [
            (HealthState::Healthy, "healthy", false),
            (HealthState::Detected, "detected", false),
            (HealthState::Isolated, "isolated", true),
            (HealthState::Identified, "identified", true),
            (HealthState::Cleared, "cleared", false),
        ];
        for (state, name, excluded) in states {
            assert_eq!((state.name(), state.excluded()), (name, excluded));
        }
        let types = [
            (FaultType::Stuck, "stuck"),
            (FaultType::Runaway, "runaway"),
            (FaultType::RunawayThenStuck, "runaway_then_stuck"),
            (FaultType::Disconnected, "disconnected"),
            (FaultType::LossOfEfficiency, "loss_of_efficiency"),
            (FaultType::Oscillatory, "oscillatory"),
            (FaultType::EngineFailure, "engine_failure"),
        ];
        for (fault_type, name) in types {
            assert_eq!(fault_type.name(), name);
        }
    }
}
