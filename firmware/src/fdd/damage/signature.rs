//! What each surface does to the three moments, in the on-board model, and the surface groups
//! whose loss of effect the monitor tells apart.
//!
//! A surface's **signature** is its column of moment coefficients per radian (roll Cl, pitch
//! Cm, yaw Cn): the distribution's column ([`Effectiveness`]) plus the cross-axis moments of
//! the lift a surface makes where it sits, which the distribution leaves out as small but
//! which are what tell a left surface from a right one. A left aileron deflected against the
//! right one rolls the aircraft as the right one does; its lift, behind the centre of
//! gravity, pitches the aircraft the other way. Healthy, the two pitching moments cancel; one
//! surface damaged, they do not, and the pitch residual's sign says which. The same holds for
//! the elevators in roll.
//!
//! | surface | lift per rad | cross-axis moment |
//! |---|---|---|
//! | aileron | CL = \|Cl\|·b/\|y\| (the roll it makes is its lift times its station y) | Cm = −CL·x/c̄; Cn its share of Cn_δa |
//! | elevator | CL = −Cm·c̄/l_t (its pitch is its lift times the tail arm l_t) | Cl = −y·CL/b |
//!
//! The ailerons' roll is each one's physical share of Cl_δa, by area × arm: the outboard
//! panel (about 5.6 m² at 0.80·b/2) against the inboard one (about 4.3 m² at 0.42·b/2, its
//! larger chord behind the engines worth more per area) give 60 % and 40 %
//! ([`OUTER_AILERON_ROLL_SHARE`]). The distribution's B splits them 40/60 by design, to make
//! the inboard ailerons carry the roll; a monitor that judged each surface by that split would
//! find every outboard aileron half as strong again as it should be.
//!
//! The stations y and arms x are the FCC's own estimates from the 747's published geometry
//! (outboard ailerons at 76–95 % of the semi-span, inboard ailerons between the flaps at
//! about 40 %, 37.5° sweep, the centre of gravity at 25 % of the mean chord, a 22 m
//! tailplane 33 m behind it), not the plant's data. [E]

#[cfg(doc)]
use crate::control::effectiveness::Derivatives;
use crate::control::effectiveness::{
    Effectiveness, CHORD_M, OUTER_AILERON_SHARE, PITCH, ROLL, SPAN_M, WING_AREA_M2, YAW,
};

/// The outboard ailerons' physical share of Cl_δa (the module doc).
pub const OUTER_AILERON_ROLL_SHARE: f32 = 0.6;
use crate::inputs::{Input, InputKind, Side};

/// Spanwise station of the outboard ailerons' lift (m).
pub const OUTER_AILERON_STATION_M: f32 = 25.0;
/// Its distance behind the centre of gravity (m).
pub const OUTER_AILERON_ARM_M: f32 = 12.5;
/// Spanwise station of the inboard ailerons' lift (m).
pub const INNER_AILERON_STATION_M: f32 = 12.0;
/// Its distance behind the centre of gravity (m).
pub const INNER_AILERON_ARM_M: f32 = 4.0;
/// Spanwise station of each elevator's lift (m).
pub const ELEVATOR_STATION_M: f32 = 5.5;
/// The horizontal tail's arm behind the centre of gravity (m).
pub const TAIL_ARM_M: f32 = 33.0;

/// Number of surface groups.
pub const GROUP_COUNT: usize = 9;

/// A set of surfaces whose effectiveness is estimated as one: they are commanded together
/// and would be damaged together, or stand alone.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SurfaceGroup {
    /// The left outboard aileron.
    AileronOuterLeft,
    /// The right outboard aileron.
    AileronOuterRight,
    /// The left inboard aileron.
    AileronInnerLeft,
    /// The right inboard aileron.
    AileronInnerRight,
    /// The six left spoiler panels.
    SpoilersLeft,
    /// The six right spoiler panels.
    SpoilersRight,
    /// The left elevator.
    ElevatorLeft,
    /// The right elevator.
    ElevatorRight,
    /// The rudder.
    Rudder,
}

impl SurfaceGroup {
    /// Every group, in the order of the monitor's tables.
    pub const ALL: [SurfaceGroup; GROUP_COUNT] = [
        SurfaceGroup::AileronOuterLeft,
        SurfaceGroup::AileronOuterRight,
        SurfaceGroup::AileronInnerLeft,
        SurfaceGroup::AileronInnerRight,
        SurfaceGroup::SpoilersLeft,
        SurfaceGroup::SpoilersRight,
        SurfaceGroup::ElevatorLeft,
        SurfaceGroup::ElevatorRight,
        SurfaceGroup::Rudder,
    ];

    /// The group's name in logs and files.
    pub const fn name(self) -> &'static str {
        match self {
            SurfaceGroup::AileronOuterLeft => "aileron_outer_left",
            SurfaceGroup::AileronOuterRight => "aileron_outer_right",
            SurfaceGroup::AileronInnerLeft => "aileron_inner_left",
            SurfaceGroup::AileronInnerRight => "aileron_inner_right",
            SurfaceGroup::SpoilersLeft => "spoilers_left",
            SurfaceGroup::SpoilersRight => "spoilers_right",
            SurfaceGroup::ElevatorLeft => "elevator_left",
            SurfaceGroup::ElevatorRight => "elevator_right",
            SurfaceGroup::Rudder => "rudder",
        }
    }

    /// The same surfaces on the other side, if the group has a mirror.
    pub const fn mirror(self) -> Option<SurfaceGroup> {
        Some(match self {
            SurfaceGroup::AileronOuterLeft => SurfaceGroup::AileronOuterRight,
            SurfaceGroup::AileronOuterRight => SurfaceGroup::AileronOuterLeft,
            SurfaceGroup::AileronInnerLeft => SurfaceGroup::AileronInnerRight,
            SurfaceGroup::AileronInnerRight => SurfaceGroup::AileronInnerLeft,
            SurfaceGroup::SpoilersLeft => SurfaceGroup::SpoilersRight,
            SurfaceGroup::SpoilersRight => SurfaceGroup::SpoilersLeft,
            SurfaceGroup::ElevatorLeft => SurfaceGroup::ElevatorRight,
            SurfaceGroup::ElevatorRight => SurfaceGroup::ElevatorLeft,
            SurfaceGroup::Rudder => return None,
        })
    }

    /// The group's index in [`SurfaceGroup::ALL`].
    pub const fn index(self) -> usize {
        self as usize
    }

    /// The group `input` belongs to, if any (the stabilizer and the throttles belong to none:
    /// the stabilizer moves too slowly to be seen in the band, and an engine's loss is no
    /// effectiveness of a deflection).
    pub const fn of(input: Input) -> Option<SurfaceGroup> {
        Some(match input {
            Input::AileronOuterLeft => SurfaceGroup::AileronOuterLeft,
            Input::AileronOuterRight => SurfaceGroup::AileronOuterRight,
            Input::AileronInnerLeft => SurfaceGroup::AileronInnerLeft,
            Input::AileronInnerRight => SurfaceGroup::AileronInnerRight,
            Input::ElevatorLeft => SurfaceGroup::ElevatorLeft,
            Input::ElevatorRight => SurfaceGroup::ElevatorRight,
            Input::Rudder => SurfaceGroup::Rudder,
            _ => match (input.kind(), input.side()) {
                (InputKind::Spoiler, Side::Left) => SurfaceGroup::SpoilersLeft,
                (InputKind::Spoiler, _) => SurfaceGroup::SpoilersRight,
                _ => return None,
            },
        })
    }
}

/// Each input's signature (Cl, Cm, Cn per unit input) at the condition `b` was built for,
/// with the ailerons' yaw `cn_da` (Cn_δa of all four together, [`Derivatives::cn_da`]).
pub fn signature(b: &Effectiveness, cn_da: f32, input: Input) -> [f32; 3] {
    let column = b.column(input);
    let (mut cl, cm, cn) = (column[ROLL], column[PITCH], column[YAW]);
    // B's aileron roll at the physical split.
    let outer = OUTER_AILERON_ROLL_SHARE / OUTER_AILERON_SHARE;
    let inner = (1.0 - OUTER_AILERON_ROLL_SHARE) / (1.0 - OUTER_AILERON_SHARE);
    match input {
        Input::AileronOuterLeft | Input::AileronOuterRight => cl *= outer,
        Input::AileronInnerLeft | Input::AileronInnerRight => cl *= inner,
        _ => {}
    }
    let side = match input.side() {
        Side::Left => -1.0,
        Side::Right => 1.0,
        Side::Centre => 0.0,
    };
    match input {
        Input::AileronOuterLeft | Input::AileronOuterRight => {
            let lift = cl.abs() * SPAN_M / OUTER_AILERON_STATION_M;
            let yaw = -side * 0.5 * OUTER_AILERON_ROLL_SHARE * cn_da;
            [cl, -lift * OUTER_AILERON_ARM_M / CHORD_M, yaw]
        }
        Input::AileronInnerLeft | Input::AileronInnerRight => {
            let lift = cl.abs() * SPAN_M / INNER_AILERON_STATION_M;
            let yaw = -side * 0.5 * (1.0 - OUTER_AILERON_ROLL_SHARE) * cn_da;
            [cl, -lift * INNER_AILERON_ARM_M / CHORD_M, yaw]
        }
        Input::ElevatorLeft | Input::ElevatorRight => {
            let lift = -cm * CHORD_M / TAIL_ARM_M;
            [-side * ELEVATOR_STATION_M * lift / SPAN_M, cm, cn]
        }
        _ => [cl, cm, cn],
    }
}

/// The moment (N·m) per unit coefficient of each axis at dynamic pressure `q_pa`: q·S·b for
/// roll and yaw, q·S·c̄ for pitch.
pub fn coefficient_unit_nm(q_pa: f32) -> [f32; 3] {
    let qs = q_pa * WING_AREA_M2;
    [qs * SPAN_M, qs * CHORD_M, qs * SPAN_M]
}

#[cfg(test)]
#[allow(clippy::indexing_slicing, clippy::arithmetic_side_effects)] // tests may index
mod tests {
    use super::*;
    use crate::control::effectiveness::FlightCondition;

    #[test]
    fn left_and_right_surfaces_roll_alike_and_pitch_apart() {
        let Ok(condition) = FlightCondition::from_air_data(0.65, 6_096.0, 205.0) else {
            panic!("cruise is in the envelope");
        };
        let b = Effectiveness::at(&condition);
        // Outboard ailerons at Mach 0.65: Cl = ±0.6·0.0638/2 = ±0.01914 per rad; lift
        // 0.01914·59.65/25 = 0.04567; pitch −0.04567·12.5/8.321 = −0.06861; yaw
        // ±0.6·0.006/2 = ±0.0018.
        let left = signature(&b, 0.006, Input::AileronOuterLeft);
        let right = signature(&b, 0.006, Input::AileronOuterRight);
        assert!((left[0] - 0.01914).abs() < 1e-5 && (right[0] + 0.01914).abs() < 1e-5);
        assert!((left[1] + 0.06861).abs() < 1e-4 && (right[1] - left[1]).abs() < 1e-7);
        assert!((left[2] - 0.0018).abs() < 1e-7 && (right[2] + 0.0018).abs() < 1e-7);
        // Deflected against each other (left +δ, right −δ): the rolls add, the pitches cancel.
        let roll = left[0] - right[0];
        let pitch = left[1] - right[1];
        assert!((roll - 0.03828).abs() < 1e-5 && pitch.abs() < 1e-7);
        // Elevators: Cm = −1.30/2 = −0.65 each; lift 0.65·8.321/33 = 0.1639; the left one's
        // roll +5.5·0.1639/59.65 = +0.01511 (its lift raises the left side: roll right).
        let el = signature(&b, 0.006, Input::ElevatorLeft);
        let er = signature(&b, 0.006, Input::ElevatorRight);
        assert!((el[1] + 0.65).abs() < 1e-5 && (el[0] - 0.01511).abs() < 1e-4);
        assert!((er[0] + el[0]).abs() < 1e-7);
        // Every input but the stabilizer and the throttles has a group, and it is its own.
        for input in Input::ALL {
            let grouped = SurfaceGroup::of(input).is_some();
            let expected = !matches!(input.kind(), InputKind::Stabilizer | InputKind::Throttle);
            assert_eq!(grouped, expected, "{}", input.name());
        }
        for (k, group) in SurfaceGroup::ALL.iter().enumerate() {
            assert_eq!(group.index(), k);
        }
    }
}
