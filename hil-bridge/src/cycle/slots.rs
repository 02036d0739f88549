//! The bookkeeping every assembler shares: which rows of the message table it collects (a
//! [`MessageMask`] names sets of them), one [`SequenceTracker`] and the latest payload per
//! row, the cycles a frame may belong to ([`CycleWindow`]), and the count of every frame it
//! rejected and why.
//!
//! No frame makes an assembler fail: a rejected one is counted by reason and leaves the
//! trackers and payloads as they were.
//!
//! Why a cycle window on top of the sequence check: the 8-bit message code wraps every 256
//! cycles, so a recording replayed 255 cycles later (2.55 s at 100 Hz) carries the code of the
//! next cycle and reads as in order to a [`SequenceTracker`], which then refuses the genuine
//! frame as a repeat. A receiver that knows which cycle it runs takes only the codes of that
//! cycle (and, where late frames are normal, of the few before it): the replayed frame is
//! refused as of another cycle and the genuine one still counts. CAN frames carry no MAC, so a
//! frame forged or replayed with exactly the cycle's code (a multiple of 256 cycles later) and
//! sent before the genuine one is not told apart; the genuine one then counts as a repeat.

use core::fmt;

use crate::sequence::{SequenceCounters, SequenceError, SequenceTracker};
use crate::wire::{scaling::RAW_MISSING, Body, Frame, Message, ParseError, Repr};

/// A set of messages, one bit per row of [`crate::wire::MESSAGES`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct MessageMask(u64);

// Every row has its bit.
const _: () = assert!(crate::wire::MESSAGE_COUNT <= 64);

impl MessageMask {
    /// No message.
    pub const EMPTY: MessageMask = MessageMask(0);

    /// The rows `first..first + count` of the table.
    pub const fn rows(first: usize, count: usize) -> MessageMask {
        let ones = if count >= 64 {
            u64::MAX
        } else {
            (1u64 << count) - 1
        };
        MessageMask(if first >= 64 { 0 } else { ones << first })
    }

    /// The mask with `message` added.
    pub const fn with(self, message: Message) -> MessageMask {
        MessageMask(self.0 | (1 << message.index()))
    }

    /// True if `message` is in the set.
    pub const fn contains(self, message: Message) -> bool {
        self.0 & (1 << message.index()) != 0
    }

    /// The messages in both sets.
    pub const fn and(self, other: MessageMask) -> MessageMask {
        MessageMask(self.0 & other.0)
    }

    /// The messages of this set not in `other`.
    pub const fn without(self, other: MessageMask) -> MessageMask {
        MessageMask(self.0 & !other.0)
    }

    /// True if every message of `other` is in this set.
    pub const fn covers(self, other: MessageMask) -> bool {
        self.0 & other.0 == other.0
    }

    /// True for the empty set.
    pub const fn is_empty(self) -> bool {
        self.0 == 0
    }

    /// Messages in the set.
    pub const fn count(self) -> u32 {
        self.0.count_ones()
    }

    /// The raw bits (bit i = row i).
    pub const fn bits(self) -> u64 {
        self.0
    }
}

/// The message codes a cycle takes: its own, and those of up to `behind` cycles before it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CycleWindow {
    /// The cycle's code (cycle number mod 256).
    pub code: u8,
    /// How many cycles late a frame may still come.
    pub behind: u8,
}

impl CycleWindow {
    /// Cycle `k`, taking frames up to `behind` cycles late.
    pub const fn of(k: u64, behind: u8) -> CycleWindow {
        CycleWindow {
            code: k as u8,
            behind,
        }
    }

    /// True if a frame with message code `code` belongs to the window.
    pub const fn admits(self, code: u8) -> bool {
        self.code.wrapping_sub(code) <= self.behind
    }
}

/// Why an assembler did not use a frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AcceptError {
    /// The frame is not a valid message of the bus.
    Parse(ParseError),
    /// A valid message this assembler does not collect (another node's business).
    NotCollected(u16),
    /// The frame's message code is not of the cycle being collected (replayed, early or late).
    WrongCycle {
        /// Identifier of the frame.
        id: u16,
        /// Its message code.
        code: u8,
        /// The cycle's.
        expected: u8,
    },
    /// The message's sequence check rejected it.
    Sequence {
        /// Identifier of the frame.
        id: u16,
        /// Repeat or out of order.
        error: SequenceError,
    },
}

impl fmt::Display for AcceptError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AcceptError::Parse(error) => write!(f, "{error}"),
            AcceptError::NotCollected(id) => write!(f, "frame {id} is not collected here"),
            AcceptError::WrongCycle { id, code, expected } => write!(
                f,
                "frame {id}: message code {code} is not of this cycle ({expected})"
            ),
            AcceptError::Sequence { id, error } => write!(f, "frame {id}: {error}"),
        }
    }
}

#[cfg(feature = "std")]
impl std::error::Error for AcceptError {}

/// Frames an assembler rejected, by reason.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RejectCounters {
    /// Unknown identifiers.
    pub unknown_id: u32,
    /// Wrong data length.
    pub length: u32,
    /// Wrong data type byte.
    pub data_type: u32,
    /// Wrong node ID byte.
    pub node: u32,
    /// Undefined enumerated values.
    pub value: u32,
    /// Valid messages this assembler does not collect.
    pub not_collected: u32,
    /// Repeats (also in the message's [`SequenceCounters`]).
    pub repeated: u32,
    /// Out-of-order frames (also in the message's [`SequenceCounters`]).
    pub out_of_order: u32,
    /// Frames whose message code is not of the cycle collected.
    pub wrong_cycle: u32,
    /// Frames that claimed the next cycle before the partner could have sent it (they
    /// arrived before this side's own frames of the cycle went out): replayed or injected.
    pub early: u32,
}

impl RejectCounters {
    fn count(&mut self, error: &AcceptError) {
        let slot = match error {
            AcceptError::Parse(ParseError::UnknownId(_)) => &mut self.unknown_id,
            AcceptError::Parse(ParseError::Length { .. }) => &mut self.length,
            AcceptError::Parse(ParseError::DataType { .. }) => &mut self.data_type,
            AcceptError::Parse(ParseError::Node { .. }) => &mut self.node,
            AcceptError::Parse(ParseError::Value { .. }) => &mut self.value,
            AcceptError::NotCollected(_) => &mut self.not_collected,
            AcceptError::WrongCycle { .. } => &mut self.wrong_cycle,
            AcceptError::Sequence {
                error: SequenceError::Repeated,
                ..
            } => &mut self.repeated,
            AcceptError::Sequence {
                error: SequenceError::OutOfOrder,
                ..
            } => &mut self.out_of_order,
        };
        *slot = slot.saturating_add(1);
    }

    /// The sum of two assemblers' counts.
    #[must_use]
    pub const fn merged(&self, other: &RejectCounters) -> RejectCounters {
        RejectCounters {
            unknown_id: self.unknown_id.saturating_add(other.unknown_id),
            length: self.length.saturating_add(other.length),
            data_type: self.data_type.saturating_add(other.data_type),
            node: self.node.saturating_add(other.node),
            value: self.value.saturating_add(other.value),
            not_collected: self.not_collected.saturating_add(other.not_collected),
            repeated: self.repeated.saturating_add(other.repeated),
            out_of_order: self.out_of_order.saturating_add(other.out_of_order),
            wrong_cycle: self.wrong_cycle.saturating_add(other.wrong_cycle),
            early: self.early.saturating_add(other.early),
        }
    }

    /// Every rejected frame but those for another node: what a burst of traffic that is not
    /// the cycle's own shows as.
    pub const fn refused(&self) -> u32 {
        self.malformed()
            .saturating_add(self.repeated)
            .saturating_add(self.out_of_order)
            .saturating_add(self.wrong_cycle)
            .saturating_add(self.early)
    }

    /// Every rejected frame that was malformed (not a valid message at all).
    pub const fn malformed(&self) -> u32 {
        self.unknown_id
            .saturating_add(self.length)
            .saturating_add(self.data_type)
            .saturating_add(self.node)
            .saturating_add(self.value)
    }
}

/// The messages `FIRST..FIRST + N` of the table with their trackers and latest payloads.
#[derive(Clone, Copy, Debug)]
pub(super) struct Slots<const FIRST: usize, const N: usize> {
    trackers: [SequenceTracker; N],
    /// The payload of each row's last accepted frame (a "no value" SHORT3 before the first).
    pub(super) latest: [Body; N],
    /// Frames rejected so far.
    pub(super) rejected: RejectCounters,
}

impl<const FIRST: usize, const N: usize> Slots<FIRST, N> {
    pub(super) const fn new(stale_after: u8) -> Self {
        Slots {
            trackers: [SequenceTracker::new(stale_after); N],
            latest: [Body::Short3([RAW_MISSING; 3]); N],
            rejected: RejectCounters {
                unknown_id: 0,
                length: 0,
                data_type: 0,
                node: 0,
                value: 0,
                not_collected: 0,
                repeated: 0,
                out_of_order: 0,
                wrong_cycle: 0,
                early: 0,
            },
        }
    }

    /// Counts `frame`, refused unseen because it came too early for the cycle it claims.
    pub(super) fn refuse_early(&mut self, frame: &Frame) {
        let collected = Repr::parse(frame).is_ok_and(|repr| {
            self.trackers
                .get(repr.message.index().wrapping_sub(FIRST))
                .is_some()
        });
        let slot = if collected {
            &mut self.rejected.early
        } else {
            &mut self.rejected.not_collected
        };
        *slot = slot.saturating_add(1);
    }

    /// Takes `frame` if it belongs to `window` (any cycle for `None`).
    pub(super) fn accept(
        &mut self,
        frame: &Frame,
        window: Option<CycleWindow>,
    ) -> Result<Message, AcceptError> {
        let result = self.try_accept(frame, window);
        if let Err(error) = &result {
            self.rejected.count(error);
        }
        result
    }

    fn try_accept(
        &mut self,
        frame: &Frame,
        window: Option<CycleWindow>,
    ) -> Result<Message, AcceptError> {
        let repr = Repr::parse(frame).map_err(AcceptError::Parse)?;
        let slot = repr.message.index().wrapping_sub(FIRST);
        let (Some(tracker), Some(latest)) =
            (self.trackers.get_mut(slot), self.latest.get_mut(slot))
        else {
            return Err(AcceptError::NotCollected(frame.id()));
        };
        if let Some(window) = window.filter(|w| !w.admits(repr.counter)) {
            return Err(AcceptError::WrongCycle {
                id: frame.id(),
                code: repr.counter,
                expected: window.code,
            });
        }
        tracker
            .observe(repr.counter)
            .map_err(|error| AcceptError::Sequence {
                id: frame.id(),
                error,
            })?;
        *latest = repr.body;
        Ok(repr.message)
    }

    /// Ends the cycle of every tracker; returns (missing this cycle, stale) and, per slot,
    /// whether it was fresh.
    pub(super) fn finish(&mut self) -> (MessageMask, MessageMask, [bool; N]) {
        let mut missing = MessageMask::EMPTY;
        let mut stale = MessageMask::EMPTY;
        let mut fresh = [false; N];
        for (index, (tracker, fresh)) in self.trackers.iter_mut().zip(fresh.iter_mut()).enumerate()
        {
            *fresh = tracker.is_fresh();
            let message = Message::from_index(FIRST.saturating_add(index));
            if let Some(message) = message {
                if !*fresh {
                    missing = missing.with(message);
                }
                if tracker.end_cycle() {
                    stale = stale.with(message);
                }
            }
        }
        (missing, stale, fresh)
    }

    pub(super) fn counters(&self, message: Message) -> Option<SequenceCounters> {
        self.trackers
            .get(message.index().wrapping_sub(FIRST))
            .map(SequenceTracker::counters)
    }
}
