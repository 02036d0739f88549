//! Cycle authentication on a bus whose frames carry no MAC (CAN), for a session with a key:
//! each end closes its cycle's burst with one authenticator frame, and the receiving end hands
//! the partner's frames of a cycle to its side only once the authenticator has verified them.
//!
//! Why: the 8-bit message code repeats every 256 cycles, so a recording replayed a multiple of
//! 256 cycles late, or a frame forged with the cycle's code, reads as the cycle's own. Without
//! a key the receiver takes the first such frame and refuses the genuine one as a repeat (the
//! stated limit of [`crate::cycle::CycleWindow`]). Classic CAN has no room in a frame for a
//! tag, so the tag covers the cycle, as AUTOSAR SecOC does for PDUs too short to carry one.
//!
//! The authenticator ([`authenticator`]), identifier [`auth_id`] of the sender:
//!
//! | byte | field                                                                     |
//! |------|---------------------------------------------------------------------------|
//! | 0    | message code of the cycle (k mod 256), as every frame of the cycle        |
//! | 1    | n: the frames it covers                                                   |
//! | 2..8 | the first 48 bits of HMAC-SHA-256 under the session key of [`DOMAIN`], the sender byte, k as a big-endian `u64`, n, and each covered frame (identifier big-endian, length, data) in identifier order |
//!
//! The tag covers the whole cycle number, which both ends know, so an authenticator replayed
//! from another cycle fails even where its code matches. A forger has one try in 2^48 a cycle.
//!
//! The receiving end ([`CycleGate`]) holds the partner's table frames with the running cycle's
//! code. When an authenticator of the cycle is in, it looks for the one choice of a frame per
//! identifier (among duplicates: a replayed or forged frame beside the genuine one) whose tag
//! matches: each identifier's last frame before the authenticator (the sender's burst comes
//! whole before it), the last and the first frames, then every choice whose arrival order is
//! the identifiers' (each end sends its burst in identifier order, as a CAN controller sends
//! what is pending), at most [`MAX_COMBINATIONS`]; the chosen frames go to the side, the others
//! are refused and counted. A partner frame of the cycle after that, or of another cycle, is
//! refused too; frames that are not the partner's table messages (malformed, unknown, the
//! side's own) pass to the side, which counts them as before. The cost: a cycle whose frames
//! the bus lost one of cannot be verified and is lost whole (counted in
//! [`GateCounters::unverified_cycles`]). The first cycle of a session, which the handshake
//! takes before the loop, is not authenticated.
//!
//! Nothing here panics on any frame; memory is bounded ([`MAX_HELD`] frames).

use std::vec::Vec;

use hmac::Mac;

use super::session::Role;
use super::timing::BusLoadMeter;
use crate::wire::sealed::{LinkKey, Sender};
use crate::wire::{Body, Frame, Message, Node, NodeState, Repr};

/// The authenticator's identifier from the FCC (node service range, after the heartbeats).
pub const AUTH_ID_FCC: u16 = 2016;
/// The authenticator's identifier from the aircraft.
pub const AUTH_ID_AIRCRAFT: u16 = 2017;
/// Bytes of the tag in the authenticator.
pub const TAG_LEN: usize = 6;
/// Choices among duplicate frames tried for one cycle; a cycle that needs more is not verified.
pub const MAX_COMBINATIONS: u32 = 64;
/// Partner frames of one cycle held while its authenticator is awaited.
pub const MAX_HELD: usize = 96;
/// Tags one cycle may compute in its search (about 0.2 ms of HMAC-SHA-256 here).
pub const TAGS_PER_CYCLE: u32 = 4 * MAX_COMBINATIONS;
/// Authenticators of one cycle kept to try, the latest (a replayed one may come before the
/// genuine one).
const MAX_AUTHENTICATORS: usize = 4;
/// What the tag is computed over first, so that it can be of nothing else.
pub const DOMAIN: &[u8] = b"ftc-hil cycle authenticator v1";

/// The authenticator identifier `sender` sends.
pub const fn auth_id(sender: Sender) -> u16 {
    match sender {
        Sender::Fcc => AUTH_ID_FCC,
        Sender::Aircraft => AUTH_ID_AIRCRAFT,
    }
}

/// True for either end's authenticator.
pub fn is_authenticator(frame: &Frame) -> bool {
    frame.id() == AUTH_ID_FCC || frame.id() == AUTH_ID_AIRCRAFT
}

/// The sender of a session side.
pub const fn sender_of(role: Role) -> Sender {
    match role {
        Role::Fcc => Sender::Fcc,
        Role::Aircraft => Sender::Aircraft,
    }
}

/// The authenticator `sender` sends after `frames`, its burst of cycle `k` (identifiers
/// distinct, at most 255 frames).
pub fn authenticator(key: &LinkKey, sender: Sender, k: u64, frames: &[Frame]) -> Frame {
    let mut sorted = frames.to_vec();
    sorted.sort_by_key(|f| f.id());
    let tag = cycle_tag(key, sender, k, &sorted);
    let mut data = [0u8; 8];
    data[0] = k as u8;
    data[1] = sorted.len().min(255) as u8;
    data[2..].copy_from_slice(&tag);
    // Eight bytes on an 11-bit identifier always make a frame.
    Frame::new(auth_id(sender), &data).unwrap_or(Frame::PLACEHOLDER)
}

fn cycle_tag(key: &LinkKey, sender: Sender, k: u64, frames: &[Frame]) -> [u8; TAG_LEN] {
    let mut mac = key.mac();
    mac.update(DOMAIN);
    mac.update(&[sender.code()]);
    mac.update(&k.to_be_bytes());
    mac.update(&[frames.len().min(255) as u8]);
    for frame in frames {
        mac.update(&frame.id().to_be_bytes());
        mac.update(&[frame.len() as u8]);
        mac.update(frame.data());
    }
    let full = mac.finalize().into_bytes();
    let mut tag = [0u8; TAG_LEN];
    for (t, f) in tag.iter_mut().zip(full.iter()) {
        *t = *f;
    }
    tag
}

/// An authenticator kept to try.
#[derive(Debug)]
struct Kept {
    frame: Frame,
    // How many frames were held when it came.
    arrived: usize,
    // Whether the full search has been run for it.
    searched: bool,
}

/// What the gate did with a frame.
#[derive(Debug, PartialEq, Eq)]
pub enum Decision {
    /// Not a partner frame the gate judges: hand it to the side as without a key.
    Pass,
    /// Held until the cycle's authenticator verifies it, or consumed (an authenticator).
    Held,
    /// The cycle verified: hand these frames to the side, in identifier order.
    Release(Vec<Frame>),
}

/// What the gate refused and verified.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct GateCounters {
    /// Cycles whose frames an authenticator verified.
    pub verified_cycles: u64,
    /// Cycles that ended with partner frames held and none verified.
    pub unverified_cycles: u64,
    /// Partner frames refused: not in a verified choice, after it, or of another cycle.
    pub refused_frames: u64,
    /// Authenticators refused: of another cycle, or matching no choice of frames.
    pub refused_authenticators: u64,
}

/// The receiving end's hold on the partner's frames until they verify.
#[derive(Debug)]
pub struct CycleGate {
    key: LinkKey,
    own: Sender,
    first_cycle: u64,
    cycle: Option<u64>,
    held: Vec<Frame>,
    authenticators: Vec<Kept>,
    // Tags the cycle may still compute: the search's cost is bounded whatever arrives.
    tags_left: u32,
    released: bool,
    counters: GateCounters,
    meter: BusLoadMeter,
}

impl CycleGate {
    /// The gate of the end that sends as `own`; cycle `first_cycle` (the handshake's) passes.
    pub fn new(key: LinkKey, own: Sender, first_cycle: u64) -> CycleGate {
        CycleGate {
            key,
            own,
            first_cycle,
            cycle: None,
            held: Vec::with_capacity(MAX_HELD),
            authenticators: Vec::with_capacity(MAX_AUTHENTICATORS),
            tags_left: TAGS_PER_CYCLE,
            released: false,
            counters: GateCounters::default(),
            meter: BusLoadMeter::default(),
        }
    }

    /// This end's authenticator after its burst `frames` of cycle `k`, counted as sent.
    pub fn seal(&mut self, k: u64, frames: &[Frame]) -> Frame {
        let frame = authenticator(&self.key, self.own, k, frames);
        self.meter.count(&frame);
        frame
    }

    /// One received frame, taken for cycle `k`.
    pub fn offer(&mut self, frame: &Frame, k: u64) -> Decision {
        self.enter(k);
        if frame.id() == auth_id(self.own.peer()) {
            self.meter.count(frame);
            return self.offer_authenticator(frame, k);
        }
        if frame.id() == auth_id(self.own) {
            // This end's own identifier from elsewhere: a replay or a spoof.
            self.meter.count(frame);
            self.counters.refused_authenticators += 1;
            return Decision::Held;
        }
        if !self.is_partner_frame(frame) || k == self.first_cycle {
            return Decision::Pass;
        }
        let parsed = Repr::parse(frame);
        // A node's announcement before its first cycle is its presence, no cycle's data.
        if parsed.is_ok_and(|r| r.body == Body::Heartbeat(NodeState::Initialising)) {
            return Decision::Pass;
        }
        let own_cycle = parsed.is_ok_and(|r| r.counter == k as u8);
        // A byte-identical copy of a held frame is a repeat: it can change nothing.
        let repeat = self.held.contains(frame);
        if !own_cycle || repeat || self.released || self.held.len() >= MAX_HELD {
            self.refuse(frame);
            return Decision::Held;
        }
        self.held.push(*frame);
        self.try_release(k)
    }

    /// What the gate refused and verified so far.
    pub fn counters(&self) -> GateCounters {
        self.counters
    }

    /// The frames the gate alone saw (authenticators both ways, refused frames).
    pub fn meter(&self) -> &BusLoadMeter {
        &self.meter
    }

    fn offer_authenticator(&mut self, frame: &Frame, k: u64) -> Decision {
        let data = frame.raw_data();
        if k == self.first_cycle {
            return Decision::Held;
        }
        if frame.len() != 8 || data[0] != k as u8 || self.released {
            self.counters.refused_authenticators += 1;
            return Decision::Held;
        }
        // The genuine authenticator follows its burst: keep the latest few, so that stale ones
        // sent ahead of it cannot crowd it out.
        if self.authenticators.len() >= MAX_AUTHENTICATORS {
            self.authenticators.remove(0);
            self.counters.refused_authenticators += 1;
        }
        self.authenticators.push(Kept {
            frame: *frame,
            arrived: self.held.len(),
            searched: false,
        });
        self.try_release(k)
    }

    /// A partner frame: a table message whose producer is the other end.
    fn is_partner_frame(&self, frame: &Frame) -> bool {
        Message::from_id(frame.id()).is_some_and(|m| {
            let from_fcc = m.spec().producer == Node::Fcc;
            from_fcc == (self.own == Sender::Aircraft)
        })
    }

    fn refuse(&mut self, frame: &Frame) {
        self.meter.count(frame);
        self.counters.refused_frames += 1;
    }

    /// Starts holding for cycle `k`; what the previous cycle held unverified is refused.
    fn enter(&mut self, k: u64) {
        if self.cycle == Some(k) {
            return;
        }
        if !self.released && !self.held.is_empty() {
            self.counters.unverified_cycles += 1;
        }
        for frame in core::mem::take(&mut self.held) {
            self.refuse(&frame);
        }
        if !self.released {
            self.counters.refused_authenticators += self.authenticators.len() as u64;
        }
        self.authenticators.clear();
        self.tags_left = TAGS_PER_CYCLE;
        self.cycle = Some(k);
        self.released = false;
    }

    /// Releases the held frames if a kept authenticator verifies a choice of them.
    fn try_release(&mut self, k: u64) -> Decision {
        if self.authenticators.is_empty() {
            return Decision::Held;
        }
        let sender = self.own.peer();
        let mut ids: Vec<u16> = self.held.iter().map(Frame::id).collect();
        ids.sort_unstable();
        ids.dedup();
        let tags_left = core::cell::Cell::new(self.tags_left);
        let mut kept = core::mem::take(&mut self.authenticators);
        // The newest first: the genuine authenticator follows its burst.
        let verified = kept.iter_mut().rev().find_map(|auth| {
            let data = auth.frame.raw_data();
            let (n, tag) = (usize::from(data[1]), &data[2..]);
            // Tried once, when the frames held first name as many identifiers as it covers: a
            // burst comes whole before its authenticator, so later frames are not its own.
            if n != ids.len() || auth.searched {
                return None;
            }
            auth.searched = true;
            let matches = |choice: &[Frame]| {
                if choice.len() != n || tags_left.get() == 0 {
                    return false;
                }
                tags_left.set(tags_left.get() - 1);
                same_tag(&cycle_tag(&self.key, sender, k, choice), tag)
            };
            // A burst is sent whole before its authenticator, so the likeliest choice is each
            // identifier's last frame before it; then the first frames (a copy that came after
            // the genuine one); then every choice whose arrival order is the identifiers'
            // (the order a burst is sent in), while they are few.
            let before = self.held.get(..auth.arrived).unwrap_or(&[]);
            [
                latest_per_id(before),
                latest_per_id(&self.held),
                earliest_per_id(&self.held),
            ]
            .into_iter()
            .find(|choice| matches(choice))
            .or_else(|| in_sending_order(&self.held, &matches))
        });
        self.tags_left = tags_left.get();
        self.authenticators = kept;
        let Some(chosen) = verified else {
            return Decision::Held;
        };
        self.released = true;
        self.counters.verified_cycles += 1;
        self.counters.refused_authenticators += self.authenticators.len() as u64 - 1;
        self.authenticators.clear();
        for frame in core::mem::take(&mut self.held) {
            if !chosen.contains(&frame) {
                self.refuse(&frame);
            }
        }
        Decision::Release(chosen)
    }
}

fn same_tag(expected: &[u8; TAG_LEN], tag: &[u8]) -> bool {
    // Constant time is not needed against a replay, but costs nothing.
    expected.len() == tag.len()
        && expected
            .iter()
            .zip(tag)
            .fold(0u8, |acc, (a, b)| acc | (a ^ b))
            == 0
}

/// Each identifier's last frame in `frames`, in identifier order.
fn latest_per_id(frames: &[Frame]) -> Vec<Frame> {
    let mut choice: Vec<Frame> = Vec::new();
    for frame in frames {
        match choice.iter_mut().find(|f| f.id() == frame.id()) {
            Some(slot) => *slot = *frame,
            None => choice.push(*frame),
        }
    }
    choice.sort_by_key(|f| f.id());
    choice
}

/// Each identifier's first frame in `frames`, in identifier order.
fn earliest_per_id(frames: &[Frame]) -> Vec<Frame> {
    let mut choice: Vec<Frame> = Vec::new();
    for frame in frames {
        if !choice.iter().any(|f| f.id() == frame.id()) {
            choice.push(*frame);
        }
    }
    choice.sort_by_key(|f| f.id());
    choice
}

/// The first choice of one frame per identifier in `frames` (in arrival order) for which
/// `matches` holds, among those whose frames arrived in identifier order, the order every end
/// sends its burst in; at most [`MAX_COMBINATIONS`] choices and eight times as many steps
/// tried.
fn in_sending_order(frames: &[Frame], matches: &dyn Fn(&[Frame]) -> bool) -> Option<Vec<Frame>> {
    let mut ids: Vec<u16> = frames.iter().map(Frame::id).collect();
    ids.sort_unstable();
    ids.dedup();
    let mut search = ChainSearch {
        frames,
        ids: &ids,
        matches,
        tries: MAX_COMBINATIONS,
        steps: 8 * MAX_COMBINATIONS,
        chain: Vec::with_capacity(ids.len()),
    };
    search.extend(0).then_some(search.chain)
}

/// A depth-first search over the choices in sending order.
struct ChainSearch<'a> {
    frames: &'a [Frame],
    ids: &'a [u16],
    matches: &'a dyn Fn(&[Frame]) -> bool,
    tries: u32,
    steps: u32,
    chain: Vec<Frame>,
}

impl ChainSearch<'_> {
    /// Extends the chain by the next identifier's frames arriving at or after `from`; true
    /// once a complete chain matches (it is then `self.chain`).
    fn extend(&mut self, from: usize) -> bool {
        let Some(&id) = self.ids.get(self.chain.len()) else {
            if self.tries == 0 {
                return false;
            }
            self.tries -= 1;
            return (self.matches)(&self.chain);
        };
        for (at, frame) in self.frames.iter().enumerate().skip(from) {
            if frame.id() != id {
                continue;
            }
            if self.steps == 0 || self.tries == 0 {
                return false;
            }
            self.steps -= 1;
            self.chain.push(*frame);
            if self.extend(at + 1) {
                return true;
            }
            self.chain.pop();
        }
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cycle::{encode_measurements, encode_orders};
    use fcc::io::Measurements;

    fn key() -> LinkKey {
        LinkKey::new(&[0x2a; 32]).unwrap()
    }

    fn aircraft_burst(k: u64) -> Vec<Frame> {
        encode_measurements(&Measurements::MISSING, k as u8).to_vec()
    }

    fn offer_all(gate: &mut CycleGate, frames: &[Frame], k: u64) -> Option<Vec<Frame>> {
        let mut released = None;
        for frame in frames {
            if let Decision::Release(chosen) = gate.offer(frame, k) {
                released = Some(chosen);
            }
        }
        released
    }

    #[test]
    fn a_cycle_is_released_whole_once_its_authenticator_is_in() {
        let burst = aircraft_burst(5);
        let auth = authenticator(&key(), Sender::Aircraft, 5, &burst);
        let mut gate = CycleGate::new(key(), Sender::Fcc, 0);
        assert_eq!(offer_all(&mut gate, &burst, 5), None);
        let Decision::Release(chosen) = gate.offer(&auth, 5) else {
            panic!("not released");
        };
        let mut expected = burst.clone();
        expected.sort_by_key(|f| f.id());
        assert_eq!(chosen, expected);
        assert_eq!(gate.counters().verified_cycles, 1);
        assert_eq!(gate.counters().refused_frames, 0);
    }

    #[test]
    fn a_replayed_frame_with_the_cycles_code_is_refused_and_the_genuine_one_taken() {
        // Cycle 261 shares cycle 5's code: its frames, replayed into cycle 261, before the
        // genuine ones, are the attack the code alone cannot refuse.
        let old = aircraft_burst(5);
        let mut genuine = encode_measurements(
            &Measurements {
                body_rates_rad_s: [0.01, 0.02, 0.03],
                ..Measurements::MISSING
            },
            261u64 as u8,
        )
        .to_vec();
        let auth = authenticator(&key(), Sender::Aircraft, 261, &genuine);
        let mut gate = CycleGate::new(key(), Sender::Fcc, 0);
        let mut arrivals = old.clone();
        arrivals.append(&mut genuine.clone());
        arrivals.push(auth);
        let chosen = offer_all(&mut gate, &arrivals, 261).expect("released");
        genuine.sort_by_key(|f| f.id());
        assert_eq!(chosen, genuine);
        // Every replayed frame is refused: those differing from the genuine ones as not chosen,
        // the byte-identical ones (the MISSING values) when the genuine copy repeated them.
        assert!(old.iter().any(|f| !genuine.contains(f)));
        assert_eq!(gate.counters().refused_frames, old.len() as u64);
    }

    #[test]
    fn an_authenticator_of_another_cycle_verifies_nothing() {
        let burst = aircraft_burst(4);
        let replayed = authenticator(&key(), Sender::Aircraft, 4 + 256, &burst);
        let mut gate = CycleGate::new(key(), Sender::Fcc, 0);
        offer_all(&mut gate, &burst, 4);
        assert_eq!(gate.offer(&replayed, 4), Decision::Held);
        gate.offer(&aircraft_burst(5)[0], 5);
        assert_eq!(gate.counters().verified_cycles, 0);
        assert_eq!(gate.counters().unverified_cycles, 1);
        assert_eq!(gate.counters().refused_frames, burst.len() as u64);
        assert_eq!(gate.counters().refused_authenticators, 1);
    }

    #[test]
    fn another_key_or_a_lost_frame_verifies_nothing() {
        let burst = aircraft_burst(9);
        let forged = authenticator(
            &LinkKey::new(&[0x2b; 32]).unwrap(),
            Sender::Aircraft,
            9,
            &burst,
        );
        let mut gate = CycleGate::new(key(), Sender::Fcc, 0);
        assert_eq!(offer_all(&mut gate, &burst, 9), None);
        assert_eq!(gate.offer(&forged, 9), Decision::Held);
        let auth = authenticator(&key(), Sender::Aircraft, 10, &aircraft_burst(10));
        let mut lossy = CycleGate::new(key(), Sender::Fcc, 0);
        assert_eq!(offer_all(&mut lossy, &aircraft_burst(10)[1..], 10), None);
        assert_eq!(lossy.offer(&auth, 10), Decision::Held);
    }

    #[test]
    fn frames_of_the_first_cycle_and_of_others_pass_and_the_fccs_own_commands_are_the_aircrafts() {
        let mut fcc = CycleGate::new(key(), Sender::Fcc, 3);
        let burst = aircraft_burst(3);
        assert_eq!(fcc.offer(&burst[0], 3), Decision::Pass);
        let garbage = Frame::new(0x7F0, &[1, 2, 3]).unwrap();
        assert_eq!(fcc.offer(&garbage, 4), Decision::Pass);
        let orders = encode_orders(&[0.0; 24], &[false; 24], 4);
        assert_eq!(fcc.offer(&orders[0], 4), Decision::Pass);
        let mut aircraft = CycleGate::new(key(), Sender::Aircraft, 0);
        assert_eq!(aircraft.offer(&orders[0], 4), Decision::Held);
        let auth = authenticator(&key(), Sender::Fcc, 4, &orders);
        for frame in &orders[1..] {
            aircraft.offer(frame, 4);
        }
        assert!(
            matches!(aircraft.offer(&auth, 4), Decision::Release(f) if f.len() == orders.len())
        );
        // After the release, a copy of the cycle's frame is refused, not handed on.
        assert_eq!(aircraft.offer(&orders[0], 4), Decision::Held);
        assert_eq!(aircraft.counters().refused_frames, 1);
    }

    #[test]
    fn duplicates_no_rule_resolves_within_the_bound_leave_the_cycle_unverified() {
        let burst = aircraft_burst(7);
        let auth = authenticator(&key(), Sender::Aircraft, 7, &burst);
        let forged: Vec<Frame> = burst
            .iter()
            .map(|frame| {
                let mut data = *frame.raw_data();
                data[7] ^= 1;
                Frame::new(frame.id(), &data).unwrap()
            })
            .collect();
        // Identifiers 0..4: forged, then genuine (the first frames are wrong); 4..d: genuine,
        // then forged (the last frames are wrong), each pair before the next identifier's: 2^d
        // choices in sending order, the genuine one the (2^4 − 1)·2^(d−4)-th tried.
        let arrivals = |d: usize| -> Vec<Frame> {
            let mut out = Vec::new();
            for i in 0..d {
                let (first, second) = if i < 4 {
                    (forged[i], burst[i])
                } else {
                    (burst[i], forged[i])
                };
                out.extend([first, second]);
            }
            out.extend_from_slice(&burst[d..]);
            out
        };
        // d = 7: the 121st of 128 choices, beyond the 64 tried.
        let mut gate = CycleGate::new(key(), Sender::Fcc, 0);
        assert_eq!(offer_all(&mut gate, &arrivals(7), 7), None);
        assert_eq!(gate.offer(&auth, 7), Decision::Held);
        // d = 5: the 31st of 32, found.
        let mut gate = CycleGate::new(key(), Sender::Fcc, 0);
        assert_eq!(offer_all(&mut gate, &arrivals(5), 7), None);
        assert!(matches!(gate.offer(&auth, 7), Decision::Release(f) if f.len() == burst.len()));
        assert_eq!(gate.counters().refused_frames, 5);
    }

    #[test]
    fn a_copy_interleaved_with_the_genuine_burst_is_told_apart_by_the_sending_order() {
        // Two senders at once: the genuine burst's first eight frames, then a whole replayed
        // burst of the cycle's code, then the genuine rest. Neither each identifier's last nor
        // its first frame is the genuine choice; the one in sending order is.
        let genuine = aircraft_burst(300);
        let replayed = encode_measurements(
            &Measurements {
                body_rates_rad_s: [0.1, 0.2, 0.3],
                ..Measurements::MISSING
            },
            44,
        );
        assert_eq!(300u64 as u8, 44);
        let auth = authenticator(&key(), Sender::Aircraft, 300, &genuine);
        let arrivals: Vec<Frame> = genuine[..8]
            .iter()
            .chain(&replayed)
            .chain(&genuine[8..])
            .copied()
            .collect();
        let mut gate = CycleGate::new(key(), Sender::Fcc, 0);
        assert_eq!(offer_all(&mut gate, &arrivals, 300), None);
        let Decision::Release(mut chosen) = gate.offer(&auth, 300) else {
            panic!("not released");
        };
        let mut expected = genuine.clone();
        expected.sort_by_key(|f| f.id());
        chosen.sort_by_key(|f| f.id());
        assert_eq!(chosen, expected);
    }
}
