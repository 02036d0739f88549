//! The 24 aircraft inputs, named and indexed once for the whole project.
//!
//! The order is the source document's (section 3.1): 2 outer ailerons, 2 inner ailerons,
//! 12 spoilers, 2 elevators, the horizontal stabilizer, the rudder and 4 engine throttles.
//! Every other part of the project (the FDD bank, the control distribution, the bus frames, the
//! plant, the logs) refers to an input by [`Input`] or by its index into [`Input::ALL`].
//!
//! [`PerInput`] is an array of 24 values, one per input, indexed by [`Input`] itself
//! (`commands[Input::Rudder]`): no index arithmetic, no fallback, and no panic possible.
//!
//! [`ACTUATORS`] holds each input's position limits, rate limit and time constant τ, the
//! parameters of the first-order actuator of eq. (7) with the limits of eq. (8).
//!
//! Units and signs: surfaces in radians, positive trailing edge down (ailerons, elevators,
//! stabilizer), trailing edge left (rudder), panel up (spoilers); throttles as a fraction of
//! full thrust (0 = idle, 1 = maximum). Engines are numbered from the left wingtip.

/// Number of aircraft inputs (the dimension of u in the source document).
pub const INPUT_COUNT: usize = 24;

/// One value per aircraft input, indexed by [`Input`]: `commands[Input::Rudder]`.
///
/// The array inside is in [`Input::ALL`] order ([`PerInput::as_array`], [`PerInput::iter`]);
/// indexing by an [`Input`] needs no fallback and cannot fail. There is deliberately no
/// positional index and no `Deref` to the array: an index that could be out of range is what
/// this type exists to remove.
#[derive(Clone, Copy, PartialEq, Eq, Hash)]
pub struct PerInput<T>(pub [T; INPUT_COUNT]);

// The one place an input indexes an array: `Input::index()` is the enum's discriminant, 0 to
// 23 by construction (`#[repr(u8)]`, variants numbered from 0 in order; checked against
// `INPUT_COUNT` at compile time below and for every input by the tests), so it is in range.
#[allow(clippy::indexing_slicing)]
impl<T> PerInput<T> {
    /// The value of `input`.
    pub fn at(&self, input: Input) -> &T {
        &self.0[input.index()]
    }

    /// The value of `input`, to change.
    pub fn at_mut(&mut self, input: Input) -> &mut T {
        &mut self.0[input.index()]
    }
}

// Every discriminant is below INPUT_COUNT: the variants are numbered in order from 0, the last
// is INPUT_COUNT − 1, and `Input::ALL` lists each once at its index. Checked at compile time: an
// index out of range fails the build, not the flight.
#[allow(clippy::indexing_slicing, clippy::arithmetic_side_effects)]
const _: () = {
    assert!(Input::Throttle4 as usize == INPUT_COUNT - 1);
    let mut k = 0;
    while k < INPUT_COUNT {
        assert!(Input::ALL[k] as usize == k);
        k += 1;
    }
};

impl<T> PerInput<T> {
    /// The values in [`Input::ALL`] order.
    pub const fn new(values: [T; INPUT_COUNT]) -> PerInput<T> {
        PerInput(values)
    }

    /// The value `f(input)` for every input.
    pub fn from_fn(mut f: impl FnMut(Input) -> T) -> PerInput<T> {
        PerInput(Input::ALL.map(&mut f))
    }

    /// The array, in [`Input::ALL`] order.
    pub fn into_array(self) -> [T; INPUT_COUNT] {
        self.0
    }

    /// The array, in [`Input::ALL`] order.
    pub const fn as_array(&self) -> &[T; INPUT_COUNT] {
        &self.0
    }

    /// The array, in [`Input::ALL`] order, to change.
    pub fn as_mut_array(&mut self) -> &mut [T; INPUT_COUNT] {
        &mut self.0
    }

    /// The values in [`Input::ALL`] order.
    pub fn iter(&self) -> core::slice::Iter<'_, T> {
        self.0.iter()
    }

    /// The values in [`Input::ALL`] order, to change.
    pub fn iter_mut(&mut self) -> core::slice::IterMut<'_, T> {
        self.0.iter_mut()
    }

    /// `f` of every value.
    pub fn map<U>(self, f: impl FnMut(T) -> U) -> PerInput<U> {
        PerInput(self.0.map(f))
    }

    /// Every input with its value, in [`Input::ALL`] order.
    pub fn iter_inputs(&self) -> impl Iterator<Item = (Input, &T)> {
        Input::ALL.into_iter().zip(self.0.iter())
    }
}

impl<T: Copy> PerInput<T> {
    /// The same value for every input.
    pub const fn splat(value: T) -> PerInput<T> {
        PerInput([value; INPUT_COUNT])
    }
}

impl<T: Default> Default for PerInput<T> {
    fn default() -> PerInput<T> {
        PerInput(core::array::from_fn(|_| T::default()))
    }
}

// As the array: a log or a test prints the values, not the wrapper.
impl<T: core::fmt::Debug> core::fmt::Debug for PerInput<T> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        self.0.fmt(f)
    }
}

impl<T> core::ops::Index<Input> for PerInput<T> {
    type Output = T;

    fn index(&self, input: Input) -> &T {
        self.at(input)
    }
}

impl<T> core::ops::IndexMut<Input> for PerInput<T> {
    fn index_mut(&mut self, input: Input) -> &mut T {
        self.at_mut(input)
    }
}

impl<T> From<[T; INPUT_COUNT]> for PerInput<T> {
    fn from(values: [T; INPUT_COUNT]) -> PerInput<T> {
        PerInput(values)
    }
}

impl<T> From<PerInput<T>> for [T; INPUT_COUNT] {
    fn from(values: PerInput<T>) -> [T; INPUT_COUNT] {
        values.0
    }
}

impl<T: PartialEq> PartialEq<[T; INPUT_COUNT]> for PerInput<T> {
    fn eq(&self, other: &[T; INPUT_COUNT]) -> bool {
        self.0 == *other
    }
}

impl<T> IntoIterator for PerInput<T> {
    type Item = T;
    type IntoIter = core::array::IntoIter<T, INPUT_COUNT>;

    fn into_iter(self) -> Self::IntoIter {
        self.0.into_iter()
    }
}

impl<'a, T> IntoIterator for &'a PerInput<T> {
    type Item = &'a T;
    type IntoIter = core::slice::Iter<'a, T>;

    fn into_iter(self) -> Self::IntoIter {
        self.0.iter()
    }
}

impl<'a, T> IntoIterator for &'a mut PerInput<T> {
    type Item = &'a mut T;
    type IntoIter = core::slice::IterMut<'a, T>;

    fn into_iter(self) -> Self::IntoIter {
        self.0.iter_mut()
    }
}

/// The mean of `values` over `inputs` (0 for none).
pub fn mean_over(values: &PerInput<f32>, inputs: &[Input]) -> f32 {
    let sum: f32 = inputs.iter().map(|&input| values[input]).sum();
    sum / inputs.len().max(1) as f32
}

/// Number of control surfaces (every input but the four throttles).
pub const SURFACE_COUNT: usize = 20;

/// One of the 24 aircraft inputs, in the source document's order.
#[allow(missing_docs)] // the names are the documentation
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
#[repr(u8)]
pub enum Input {
    AileronOuterLeft = 0,
    AileronOuterRight,
    AileronInnerLeft,
    AileronInnerRight,
    SpoilerLeft1,
    SpoilerLeft2,
    SpoilerLeft3,
    SpoilerLeft4,
    SpoilerLeft5,
    SpoilerLeft6,
    SpoilerRight1,
    SpoilerRight2,
    SpoilerRight3,
    SpoilerRight4,
    SpoilerRight5,
    SpoilerRight6,
    ElevatorLeft,
    ElevatorRight,
    Stabilizer,
    Rudder,
    Throttle1,
    Throttle2,
    Throttle3,
    Throttle4,
}

/// What kind of device an input drives.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum InputKind {
    /// Outer or inner aileron.
    Aileron,
    /// Spoiler panel (deflects upwards only).
    Spoiler,
    /// Elevator.
    Elevator,
    /// Trimmable horizontal stabilizer.
    Stabilizer,
    /// Rudder.
    Rudder,
    /// Engine throttle.
    Throttle,
}

/// Which side of the aircraft a device sits on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    /// Left of the plane of symmetry.
    Left,
    /// Right of the plane of symmetry.
    Right,
    /// On the plane of symmetry.
    Centre,
}

impl Input {
    /// All inputs, in index order.
    pub const ALL: [Input; INPUT_COUNT] = [
        Input::AileronOuterLeft,
        Input::AileronOuterRight,
        Input::AileronInnerLeft,
        Input::AileronInnerRight,
        Input::SpoilerLeft1,
        Input::SpoilerLeft2,
        Input::SpoilerLeft3,
        Input::SpoilerLeft4,
        Input::SpoilerLeft5,
        Input::SpoilerLeft6,
        Input::SpoilerRight1,
        Input::SpoilerRight2,
        Input::SpoilerRight3,
        Input::SpoilerRight4,
        Input::SpoilerRight5,
        Input::SpoilerRight6,
        Input::ElevatorLeft,
        Input::ElevatorRight,
        Input::Stabilizer,
        Input::Rudder,
        Input::Throttle1,
        Input::Throttle2,
        Input::Throttle3,
        Input::Throttle4,
    ];

    /// The input's index into [`Input::ALL`] and every 24-element array of the project.
    pub const fn index(self) -> usize {
        self as usize
    }

    /// The input at `index`, or `None` past the last one.
    pub fn from_index(index: usize) -> Option<Input> {
        Input::ALL.get(index).copied()
    }

    /// The project-wide name of the input (`aileron_inner_left`, `throttle_3`, ...).
    pub const fn name(self) -> &'static str {
        match self {
            Input::AileronOuterLeft => "aileron_outer_left",
            Input::AileronOuterRight => "aileron_outer_right",
            Input::AileronInnerLeft => "aileron_inner_left",
            Input::AileronInnerRight => "aileron_inner_right",
            Input::SpoilerLeft1 => "spoiler_left_1",
            Input::SpoilerLeft2 => "spoiler_left_2",
            Input::SpoilerLeft3 => "spoiler_left_3",
            Input::SpoilerLeft4 => "spoiler_left_4",
            Input::SpoilerLeft5 => "spoiler_left_5",
            Input::SpoilerLeft6 => "spoiler_left_6",
            Input::SpoilerRight1 => "spoiler_right_1",
            Input::SpoilerRight2 => "spoiler_right_2",
            Input::SpoilerRight3 => "spoiler_right_3",
            Input::SpoilerRight4 => "spoiler_right_4",
            Input::SpoilerRight5 => "spoiler_right_5",
            Input::SpoilerRight6 => "spoiler_right_6",
            Input::ElevatorLeft => "elevator_left",
            Input::ElevatorRight => "elevator_right",
            Input::Stabilizer => "stabilizer",
            Input::Rudder => "rudder",
            Input::Throttle1 => "throttle_1",
            Input::Throttle2 => "throttle_2",
            Input::Throttle3 => "throttle_3",
            Input::Throttle4 => "throttle_4",
        }
    }

    /// The input named `name`, or `None` if no input has that name.
    pub fn from_name(name: &str) -> Option<Input> {
        Input::ALL
            .iter()
            .copied()
            .find(|input| input.name() == name)
    }

    /// The kind of device the input drives.
    pub const fn kind(self) -> InputKind {
        match self {
            Input::AileronOuterLeft
            | Input::AileronOuterRight
            | Input::AileronInnerLeft
            | Input::AileronInnerRight => InputKind::Aileron,
            Input::SpoilerLeft1
            | Input::SpoilerLeft2
            | Input::SpoilerLeft3
            | Input::SpoilerLeft4
            | Input::SpoilerLeft5
            | Input::SpoilerLeft6
            | Input::SpoilerRight1
            | Input::SpoilerRight2
            | Input::SpoilerRight3
            | Input::SpoilerRight4
            | Input::SpoilerRight5
            | Input::SpoilerRight6 => InputKind::Spoiler,
            Input::ElevatorLeft | Input::ElevatorRight => InputKind::Elevator,
            Input::Stabilizer => InputKind::Stabilizer,
            Input::Rudder => InputKind::Rudder,
            Input::Throttle1 | Input::Throttle2 | Input::Throttle3 | Input::Throttle4 => {
                InputKind::Throttle
            }
        }
    }

    /// The side of the aircraft the device sits on.
    pub const fn side(self) -> Side {
        match self {
            Input::AileronOuterLeft
            | Input::AileronInnerLeft
            | Input::SpoilerLeft1
            | Input::SpoilerLeft2
            | Input::SpoilerLeft3
            | Input::SpoilerLeft4
            | Input::SpoilerLeft5
            | Input::SpoilerLeft6
            | Input::ElevatorLeft
            | Input::Throttle1
            | Input::Throttle2 => Side::Left,
            Input::AileronOuterRight
            | Input::AileronInnerRight
            | Input::SpoilerRight1
            | Input::SpoilerRight2
            | Input::SpoilerRight3
            | Input::SpoilerRight4
            | Input::SpoilerRight5
            | Input::SpoilerRight6
            | Input::ElevatorRight
            | Input::Throttle3
            | Input::Throttle4 => Side::Right,
            Input::Stabilizer | Input::Rudder => Side::Centre,
        }
    }

    /// True for the 20 control surfaces, false for the throttles.
    pub const fn is_surface(self) -> bool {
        !matches!(self.kind(), InputKind::Throttle)
    }

    /// The actuator parameters of this input (an entry of [`ACTUATORS`]).
    pub fn actuator(self) -> &'static ActuatorSpec {
        &ACTUATORS[self]
    }
}

// On the wire (postcard, the flashed FDD image) an input is its index byte; in human-readable
// formats (TOML, JSON) it is its name, so that files say `aileron_inner_left`, not `2`.
impl serde::Serialize for Input {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        if serializer.is_human_readable() {
            serializer.serialize_str(self.name())
        } else {
            serializer.serialize_u8(*self as u8)
        }
    }
}

impl<'de> serde::Deserialize<'de> for Input {
    fn deserialize<D: serde::Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct Visitor;
        impl serde::de::Visitor<'_> for Visitor {
            type Value = Input;
            fn expecting(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
                f.write_str("one of the 24 input names (aileron_outer_left .. throttle_4)")
            }
            fn visit_str<E: serde::de::Error>(self, name: &str) -> Result<Input, E> {
                Input::from_name(name).ok_or_else(|| E::unknown_variant(name, &INPUT_NAMES))
            }
            fn visit_u64<E: serde::de::Error>(self, index: u64) -> Result<Input, E> {
                usize::try_from(index)
                    .ok()
                    .and_then(Input::from_index)
                    .ok_or_else(|| E::invalid_value(serde::de::Unexpected::Unsigned(index), &self))
            }
        }
        if deserializer.is_human_readable() {
            deserializer.deserialize_str(Visitor)
        } else {
            deserializer.deserialize_u8(Visitor)
        }
    }
}

/// The names of all inputs, in index order.
// Built at compile time: an index out of range would fail the build, not the flight.
#[allow(clippy::indexing_slicing, clippy::arithmetic_side_effects)]
pub const INPUT_NAMES: [&str; INPUT_COUNT] = {
    let mut names = [""; INPUT_COUNT];
    let mut k = 0;
    while k < INPUT_COUNT {
        names[k] = Input::ALL[k].name();
        k += 1;
    }
    names
};

/// Position limits, rate limit and time constant of one actuator (eq. 7–8).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ActuatorSpec {
    /// Lower position limit u_min (rad, or throttle fraction).
    pub min: f32,
    /// Upper position limit u_max (rad, or throttle fraction).
    pub max: f32,
    /// Rate limit u̇_max (rad/s, or throttle fraction per second).
    pub rate_max: f32,
    /// First-order time constant τ (s).
    pub tau_s: f32,
}

const fn deg(value: f32) -> f32 {
    value * (core::f32::consts::PI / 180.0)
}

const fn surface(min_deg: f32, max_deg: f32, rate_deg_s: f32, tau_s: f32) -> ActuatorSpec {
    ActuatorSpec {
        min: deg(min_deg),
        max: deg(max_deg),
        rate_max: deg(rate_deg_s),
        tau_s,
    }
}

// Where the values come from (747-100/-200 class):
// - Deflection limits follow the published 747 flight-control travel: outboard ailerons 25° up /
//   15° down, inboard ailerons ±20°, flight spoilers 0–45°, elevators 23° up / 17° down,
//   stabilizer 12° (trailing edge up) to 3° (trailing edge down), rudder ±30° at low speed
//   (less at speed: [`rudder_travel_limit`]).
// - Surface rate limits and time constants are engineering estimates for hydraulic surface
//   actuators of this class: 37–60°/s and τ of 50–80 ms (about 2–3 Hz bandwidth). The stabilizer
//   is a screw-jack trim at 0.5°/s.
// - Throttles: the throttle channel is monitored at the engine (fan speed N1 as a fraction of
//   its span), so τ is a first-order approximation of a high-bypass turbofan's spool response
//   at mid power (about 1.5 s); the rate limit is the autothrottle's lever rate (0.2/s, idle to
//   full in 5 s).
const AILERON_OUTER: ActuatorSpec = surface(-25.0, 15.0, 40.0, 0.06);
const AILERON_INNER: ActuatorSpec = surface(-20.0, 20.0, 40.0, 0.06);
const SPOILER: ActuatorSpec = surface(0.0, 45.0, 60.0, 0.08);
const ELEVATOR: ActuatorSpec = surface(-23.0, 17.0, 37.0, 0.05);
const STABILIZER: ActuatorSpec = surface(-12.0, 3.0, 0.5, 0.2);
const RUDDER: ActuatorSpec = surface(-30.0, 30.0, 50.0, 0.07);
const THROTTLE: ActuatorSpec = ActuatorSpec {
    min: 0.0,
    max: 1.0,
    rate_max: 0.2,
    tau_s: 1.5,
};

/// Actuator parameters of every input, indexed like [`Input::ALL`].
pub const ACTUATORS: PerInput<ActuatorSpec> = PerInput::new([
    AILERON_OUTER,
    AILERON_OUTER,
    AILERON_INNER,
    AILERON_INNER,
    SPOILER,
    SPOILER,
    SPOILER,
    SPOILER,
    SPOILER,
    SPOILER,
    SPOILER,
    SPOILER,
    SPOILER,
    SPOILER,
    SPOILER,
    SPOILER,
    ELEVATOR,
    ELEVATOR,
    STABILIZER,
    RUDDER,
    THROTTLE,
    THROTTLE,
    THROTTLE,
    THROTTLE,
]);

/// Calibrated airspeed up to which the rudder has its full travel (m/s; 150 kt).
pub const RUDDER_FULL_TRAVEL_CAS_MPS: f32 = 77.17;
/// The least rudder travel, reached at 411 kt and held above (rad; 4°).
pub const RUDDER_MIN_TRAVEL: f32 = deg(4.0);

/// The rudder's travel (± this, rad) at calibrated airspeed `cas_mps`: the 747's rudder ratio
/// changer.
///
/// The 747 gears the rudder to its pedals through a ratio changer that the air data computers
/// schedule with airspeed, so that a full input gives about 30° of rudder at low speed and
/// about 4° at the top of the envelope (747-400 figures). The schedule here keeps the largest
/// rudder side force constant above 150 kt (the travel falls as 1/CAS², since dynamic
/// pressure grows as CAS²), from 30° at 150 kt to the 4° floor at 411 kt: 9.2° at 271 kt
/// (Mach 0.8 at 10 km). The intermediate points are an estimate on those published ends.
/// The limit acts at the actuator, as a variable stop: the plant bounds both commands and a
/// runaway by it, and the FCC keeps its commands inside it. A calibrated airspeed that is not
/// a number gives the full travel.
pub fn rudder_travel_limit(cas_mps: f32) -> f32 {
    let full = RUDDER.max;
    if cas_mps.is_nan() || cas_mps <= RUDDER_FULL_TRAVEL_CAS_MPS {
        return full;
    }
    let ratio = RUDDER_FULL_TRAVEL_CAS_MPS / cas_mps;
    (full * ratio * ratio).clamp(RUDDER_MIN_TRAVEL, full)
}

impl Input {
    /// The input's position limits (min, max) at calibrated airspeed `cas_mps`: the actuator's
    /// limits, with the rudder's narrowed by [`rudder_travel_limit`].
    pub fn travel_limits(self, cas_mps: f32) -> (f32, f32) {
        let spec = self.actuator();
        if self == Input::Rudder {
            let limit = rudder_travel_limit(cas_mps);
            (-limit, limit)
        } else {
            (spec.min, spec.max)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rudder_travel_follows_the_ratio_changer_schedule() {
        let deg = |d: f32| d * core::f32::consts::PI / 180.0;
        let kt = |v: f32| v * 0.514_444;
        // Full travel to 150 kt, and for an unknown airspeed.
        assert_eq!(rudder_travel_limit(kt(100.0)), deg(30.0));
        assert_eq!(rudder_travel_limit(RUDDER_FULL_TRAVEL_CAS_MPS), deg(30.0));
        assert_eq!(rudder_travel_limit(f32::NAN), deg(30.0));
        // 30° × (150/271)² = 9.19° at Mach 0.8, 10 km (CAS 271 kt); 30° × (150/300)² = 7.5°.
        assert!((rudder_travel_limit(kt(271.0)) - deg(9.19)).abs() < deg(0.01));
        assert!((rudder_travel_limit(kt(300.0)) - deg(7.5)).abs() < deg(0.01));
        // The 4° floor from 411 kt on.
        assert!((rudder_travel_limit(kt(411.0)) - deg(4.0)).abs() < deg(0.01));
        assert_eq!(rudder_travel_limit(kt(500.0)), deg(4.0));
        assert_eq!(rudder_travel_limit(f32::INFINITY), deg(4.0));
        // Never wider at a higher speed.
        let mut last = deg(30.0);
        for k in 0..600 {
            let limit = rudder_travel_limit(k as f32);
            assert!(limit <= last);
            last = limit;
        }
        // Only the rudder is scheduled.
        assert_eq!(
            Input::Rudder.travel_limits(kt(271.0)).0,
            -rudder_travel_limit(kt(271.0))
        );
        let spoiler = Input::SpoilerLeft1;
        let spec = spoiler.actuator();
        assert_eq!(spoiler.travel_limits(kt(271.0)), (spec.min, spec.max));
    }

    #[test]
    fn names_round_trip_and_follow_the_documented_order() {
        for (index, input) in Input::ALL.iter().enumerate() {
            assert_eq!(input.index(), index);
            assert_eq!(Input::from_name(input.name()), Some(*input));
            assert_eq!(Input::from_index(index), Some(*input));
        }
        assert_eq!(Input::ALL[2].name(), "aileron_inner_left");
        assert_eq!(Input::ALL[9].name(), "spoiler_left_6");
        assert_eq!(Input::ALL[16].name(), "elevator_left");
        assert_eq!(Input::ALL[23].name(), "throttle_4");
        assert_eq!(Input::from_name("aileron_middle"), None);
        assert_eq!(Input::from_index(INPUT_COUNT), None);
    }

    #[test]
    fn every_input_indexes_its_own_slot_of_a_per_input_array() {
        // Each value is its input's position in ALL: indexing by an input finds its own slot,
        // and every input's index is inside the array (no index could panic).
        let slots = PerInput::new(core::array::from_fn(|k| k));
        let mut seen = [false; INPUT_COUNT];
        for (position, input) in Input::ALL.iter().enumerate() {
            assert!(input.index() < INPUT_COUNT);
            assert_eq!(slots[*input], position);
            seen[input.index()] = true;
        }
        assert!(seen.iter().all(|s| *s));
        let mut values = PerInput::splat(0.0_f32);
        values[Input::Throttle3] = 0.5;
        values[Input::Throttle4] = 0.7;
        assert_eq!(values.0[Input::Throttle3.index()], 0.5);
        assert_eq!(PerInput::from_fn(Input::index), slots);
        assert!((mean_over(&values, &[Input::Throttle3, Input::Throttle4]) - 0.6).abs() < 1e-7);
        assert_eq!(mean_over(&values, &[]), 0.0);
    }

    #[test]
    fn twenty_surfaces_and_four_throttles_with_mirrored_sides() {
        let surfaces = Input::ALL.iter().filter(|i| i.is_surface()).count();
        assert_eq!(surfaces, SURFACE_COUNT);
        let left = Input::ALL.iter().filter(|i| i.side() == Side::Left).count();
        let right = Input::ALL
            .iter()
            .filter(|i| i.side() == Side::Right)
            .count();
        assert_eq!((left, right), (11, 11));
        // Engines are numbered from the left wingtip.
        assert_eq!(Input::Throttle1.side(), Side::Left);
        assert_eq!(Input::Throttle4.side(), Side::Right);
    }

    #[test]
    fn limits_are_ordered_and_dynamics_positive() {
        for input in Input::ALL {
            let spec = input.actuator();
            assert!(spec.min < spec.max, "{}", input.name());
            assert!(spec.rate_max > 0.0 && spec.tau_s > 0.0, "{}", input.name());
        }
        // 20 degrees in radians, by hand: 20 * pi / 180 = 0.349066.
        assert!((Input::AileronInnerLeft.actuator().max - 0.349_066).abs() < 1e-6);
        assert_eq!(Input::SpoilerRight3.actuator().min, 0.0);
    }
}
