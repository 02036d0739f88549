//! The integrated state of the flight mechanics and its layout, which the kinematics, the
//! aerodynamics, the engines, the integrator, trim and the mode analysis all read:
//! x = [lat, lon, h, u, v, w, q0..q3, p, q, r, η1..η4, η̇1..η̇4].
//!
//! Owns only the layout: the equations that move the state are in [`super::dynamics`].

/// Number of elastic modes the plant carries.
pub const MODE_COUNT: usize = 4;
/// Length of the state vector.
pub const STATE_COUNT: usize = 13 + 2 * MODE_COUNT;

/// Indices into the state vector.
#[allow(missing_docs)]
pub mod ix {
    pub const LAT: usize = 0;
    pub const LON: usize = 1;
    pub const ALT: usize = 2;
    pub const U: usize = 3;
    pub const V: usize = 4;
    pub const W: usize = 5;
    pub const Q0: usize = 6;
    pub const Q1: usize = 7;
    pub const Q2: usize = 8;
    pub const Q3: usize = 9;
    pub const P: usize = 10;
    pub const Q: usize = 11;
    pub const R: usize = 12;
    pub const ETA: usize = 13;
    pub const ETA_DOT: usize = 13 + super::MODE_COUNT;
}

/// The integrated state.
pub type StateVector = [f64; STATE_COUNT];
