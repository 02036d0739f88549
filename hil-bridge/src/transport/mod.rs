//! Moving frames: the receive queue, the in-memory bus, and bounded-time sending and polling
//! over any `embedded_can::nb::Can` (a target's CAN controller, SocketCAN, UDP, memory).
//!
//! Contract of every transport of this crate (all implement `embedded_can::nb::Can` with
//! [`Frame`]):
//!
//! - `transmit` never blocks: a full queue or socket answers `nb::Error::WouldBlock`, and the
//!   caller decides how long to retry ([`transmit_bounded`]); nothing spins in a deadline loop.
//! - `receive` never blocks: no frame answers `nb::Error::WouldBlock`.
//! - Frames arrive unchanged and, per sender, in the order sent.
//!
//! The FCC side depends only on `embedded_can::nb::Can`, so the same cycle code drives a
//! target's CAN peripheral. [`RxQueue`] is the fixed-capacity queue between a receive
//! interrupt (or thread) and the cycle, shared under `critical-section`; [`MemoryBus`] is two
//! of them, for ends on two threads; [`LocalBus`] is the same bus for two ends on one thread
//! (`ftc run`), without the critical sections.

use core::cell::RefCell;

use critical_section::Mutex;
use embedded_can::nb::Can;
use heapless::Deque;

use crate::wire::Frame;

#[cfg(feature = "socketcan")]
pub mod socketcan;
#[cfg(feature = "std")]
pub mod udp;

#[derive(Debug)]
struct QueueState<const N: usize> {
    frames: Deque<Frame, N>,
    overflows: u32,
}

/// A fixed-capacity frame queue that an interrupt handler (or a receive thread) fills and the
/// cycle empties. Every operation takes one short critical section and runs in constant time.
#[derive(Debug)]
pub struct RxQueue<const N: usize> {
    state: Mutex<RefCell<QueueState<N>>>,
}

impl<const N: usize> Default for RxQueue<N> {
    fn default() -> Self {
        Self::new()
    }
}

impl<const N: usize> RxQueue<N> {
    /// An empty queue (usable in a `static`).
    pub const fn new() -> Self {
        RxQueue {
            state: Mutex::new(RefCell::new(QueueState {
                frames: Deque::new(),
                overflows: 0,
            })),
        }
    }

    /// Appends `frame`; a full queue hands it back and counts an overflow.
    pub fn push(&self, frame: Frame) -> Result<(), Frame> {
        critical_section::with(|cs| {
            let mut state = self.state.borrow_ref_mut(cs);
            let result = state.frames.push_back(frame);
            if result.is_err() {
                state.overflows = state.overflows.saturating_add(1);
            }
            result
        })
    }

    /// Takes the oldest frame.
    pub fn pop(&self) -> Option<Frame> {
        critical_section::with(|cs| self.state.borrow_ref_mut(cs).frames.pop_front())
    }

    /// Frames waiting.
    pub fn len(&self) -> usize {
        critical_section::with(|cs| self.state.borrow_ref(cs).frames.len())
    }

    /// True if no frame is waiting.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Frames refused because the queue was full.
    pub fn overflows(&self) -> u32 {
        critical_section::with(|cs| self.state.borrow_ref(cs).overflows)
    }
}

/// A point-to-point bus in memory: two ends, one fixed-capacity queue each way. The frames are
/// the same as on CAN; only the medium differs. Share it between threads by reference (for
/// example with `std::thread::scope`) or put it in a `static`.
#[derive(Debug, Default)]
pub struct MemoryBus<const N: usize> {
    a_to_b: RxQueue<N>,
    b_to_a: RxQueue<N>,
}

impl<const N: usize> MemoryBus<N> {
    /// An empty bus.
    pub const fn new() -> Self {
        MemoryBus {
            a_to_b: RxQueue::new(),
            b_to_a: RxQueue::new(),
        }
    }

    /// The two ends (for example FCC and aircraft).
    pub fn split(&self) -> (MemoryPort<'_, N>, MemoryPort<'_, N>) {
        (
            MemoryPort {
                tx: &self.a_to_b,
                rx: &self.b_to_a,
            },
            MemoryPort {
                tx: &self.b_to_a,
                rx: &self.a_to_b,
            },
        )
    }
}

/// One end of a [`MemoryBus`].
#[derive(Debug, Clone, Copy)]
pub struct MemoryPort<'a, const N: usize> {
    tx: &'a RxQueue<N>,
    rx: &'a RxQueue<N>,
}

impl<const N: usize> MemoryPort<'_, N> {
    /// Frames waiting to be received at this end.
    pub fn pending(&self) -> usize {
        self.rx.len()
    }
}

impl<const N: usize> Can for MemoryPort<'_, N> {
    type Frame = Frame;
    type Error = core::convert::Infallible;

    fn transmit(&mut self, frame: &Frame) -> nb::Result<Option<Frame>, Self::Error> {
        self.tx
            .push(*frame)
            .map(|()| None)
            .map_err(|_| nb::Error::WouldBlock)
    }

    fn receive(&mut self) -> nb::Result<Frame, Self::Error> {
        self.rx.pop().ok_or(nb::Error::WouldBlock)
    }
}

/// A point-to-point bus in memory for two ends on one thread: one fixed-capacity queue each
/// way, as [`MemoryBus`], but neither `Sync` nor under `critical-section`, so a frame costs a
/// copy in and a copy out. The same frames, in the same order, as over [`MemoryBus`] or CAN.
#[derive(Debug, Default)]
pub struct LocalBus<const N: usize> {
    a_to_b: RefCell<Deque<Frame, N>>,
    b_to_a: RefCell<Deque<Frame, N>>,
}

impl<const N: usize> LocalBus<N> {
    /// An empty bus.
    pub const fn new() -> Self {
        LocalBus {
            a_to_b: RefCell::new(Deque::new()),
            b_to_a: RefCell::new(Deque::new()),
        }
    }

    /// The two ends (for example aircraft and FCC).
    pub fn split(&self) -> (LocalPort<'_, N>, LocalPort<'_, N>) {
        (
            LocalPort {
                tx: &self.a_to_b,
                rx: &self.b_to_a,
            },
            LocalPort {
                tx: &self.b_to_a,
                rx: &self.a_to_b,
            },
        )
    }
}

/// One end of a [`LocalBus`].
#[derive(Debug, Clone, Copy)]
pub struct LocalPort<'a, const N: usize> {
    tx: &'a RefCell<Deque<Frame, N>>,
    rx: &'a RefCell<Deque<Frame, N>>,
}

impl<const N: usize> LocalPort<'_, N> {
    /// Frames waiting to be received at this end.
    pub fn pending(&self) -> usize {
        self.rx.try_borrow().map_or(0, |frames| frames.len())
    }
}

impl<const N: usize> Can for LocalPort<'_, N> {
    type Frame = Frame;
    type Error = core::convert::Infallible;

    // Every borrow ends within its call and the bus is not `Sync`, so no borrow is ever refused;
    // a refused one would read as a busy bus, not a panic.
    fn transmit(&mut self, frame: &Frame) -> nb::Result<Option<Frame>, Self::Error> {
        let mut frames = self
            .tx
            .try_borrow_mut()
            .map_err(|_| nb::Error::WouldBlock)?;
        frames
            .push_back(*frame)
            .map(|()| None)
            .map_err(|_| nb::Error::WouldBlock)
    }

    fn receive(&mut self) -> nb::Result<Frame, Self::Error> {
        self.rx
            .try_borrow_mut()
            .ok()
            .and_then(|mut frames| frames.pop_front())
            .ok_or(nb::Error::WouldBlock)
    }
}

/// Why a bounded transmit gave up.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TransmitError<E> {
    /// Every attempt found the transmitter busy.
    Busy,
    /// The frame does not convert to the transport's frame type.
    Unsupported,
    /// The transport failed.
    Transport(E),
}

impl<E: core::fmt::Debug> core::fmt::Display for TransmitError<E> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            TransmitError::Busy => f.write_str("transmitter busy on every attempt"),
            TransmitError::Unsupported => f.write_str("frame not supported by the transport"),
            TransmitError::Transport(error) => write!(f, "transport error: {error:?}"),
        }
    }
}

#[cfg(feature = "std")]
impl<E: core::fmt::Debug> std::error::Error for TransmitError<E> {}

/// Offers `frame` to `can` at most `attempts` times (at least once), so the time it can take
/// is bounded by the caller. A lower-priority frame the controller hands back for it is
/// dropped, as the cycle will send a newer one.
pub fn transmit_bounded<C: Can>(
    can: &mut C,
    frame: &Frame,
    attempts: u32,
) -> Result<(), TransmitError<C::Error>> {
    let frame: C::Frame = frame.to_frame().ok_or(TransmitError::Unsupported)?;
    for _ in 0..attempts.max(1) {
        match can.transmit(&frame) {
            Ok(_) => return Ok(()),
            Err(nb::Error::WouldBlock) => {}
            Err(nb::Error::Other(error)) => return Err(TransmitError::Transport(error)),
        }
    }
    Err(TransmitError::Busy)
}

/// What [`send_cycle`] managed.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SendReport {
    /// Frames handed to the transport.
    pub sent: u32,
    /// Frames given up on (busy, unsupported or failed).
    pub failed: u32,
}

/// Sends a cycle's frames, each with at most `attempts` tries; a frame that cannot go is
/// counted and the rest still go.
pub fn send_cycle<C: Can>(can: &mut C, frames: &[Frame], attempts: u32) -> SendReport {
    let mut report = SendReport::default();
    for frame in frames {
        match transmit_bounded(can, frame, attempts) {
            Ok(()) => report.sent = report.sent.saturating_add(1),
            Err(_) => report.failed = report.failed.saturating_add(1),
        }
    }
    report
}

/// What [`poll_frames`] took.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PollReport {
    /// Frames handed on.
    pub received: u32,
    /// Frames of a kind the bus does not use (remote, 29-bit), dropped.
    pub unsupported: u32,
    /// Transport errors seen (polling stops at the first).
    pub errors: u32,
}

/// Receives from `can` until it has nothing (or `max` frames), handing each frame to `sink`.
/// Bounded by `max`, so a babbling node cannot hold the cycle.
pub fn poll_frames<C: Can>(can: &mut C, max: u32, mut sink: impl FnMut(Frame)) -> PollReport {
    let mut report = PollReport::default();
    for _ in 0..max {
        match can.receive() {
            Ok(frame) => match Frame::from_frame(&frame) {
                Ok(frame) => {
                    report.received = report.received.saturating_add(1);
                    sink(frame);
                }
                Err(_) => report.unsupported = report.unsupported.saturating_add(1),
            },
            Err(nb::Error::WouldBlock) => break,
            Err(nb::Error::Other(_)) => {
                report.errors = report.errors.saturating_add(1);
                break;
            }
        }
    }
    report
}

/// Moves what `can` has received into `queue` (the job of a receive interrupt or thread).
pub fn drain_into<C: Can, const N: usize>(can: &mut C, queue: &RxQueue<N>, max: u32) -> PollReport {
    poll_frames(can, max, |frame| {
        // A full queue counts the overflow itself.
        let _ = queue.push(frame);
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cycle::{encode_commands, CommandAssembler};

    #[test]
    fn memory_bus_carries_a_cycle_both_ways() {
        let bus: MemoryBus<16> = MemoryBus::new();
        let (mut fcc, mut aircraft) = bus.split();
        let commands = [0.1f32; 24];
        let report = send_cycle(&mut fcc, &encode_commands(&commands, 0), 1);
        assert_eq!(report, SendReport { sent: 8, failed: 0 });
        let mut assembler = CommandAssembler::new(3);
        let polled = poll_frames(&mut aircraft, 100, |frame| {
            assembler.accept(&frame).unwrap();
        });
        assert_eq!(polled.received, 8);
        let cycle = assembler.finish_cycle();
        assert!(cycle.missing.is_empty());
        assert!(cycle.commands.iter().all(|c| (c - 0.1).abs() < 1.5e-5));
        assert_eq!(aircraft.receive(), Err(nb::Error::WouldBlock));
        // The other direction is its own queue.
        transmit_bounded(&mut aircraft, &Frame::new(1, &[]).unwrap(), 1).unwrap();
        assert_eq!(fcc.pending(), 1);
    }

    #[test]
    fn local_bus_carries_the_memory_bus_frames_in_the_same_order() {
        let memory: MemoryBus<16> = MemoryBus::new();
        let local: LocalBus<16> = LocalBus::new();
        let (mut memory_a, mut memory_b) = memory.split();
        let (mut local_a, mut local_b) = local.split();
        // Every value distinct, one of them "no value".
        let mut commands = [0.0f32; 24];
        for (index, command) in commands.iter_mut().enumerate() {
            *command = 0.05 * index as f32 - 0.6;
        }
        commands[5] = f32::NAN;
        let frames = encode_commands(&commands, 7);
        assert_eq!(send_cycle(&mut memory_a, &frames, 1).sent, 8);
        assert_eq!(send_cycle(&mut local_a, &frames, 1).sent, 8);
        assert_eq!(local_b.pending(), 8);
        let mut through_memory: heapless::Vec<Frame, 16> = heapless::Vec::new();
        let mut through_local: heapless::Vec<Frame, 16> = heapless::Vec::new();
        poll_frames(&mut memory_b, 100, |f| through_memory.push(f).unwrap());
        poll_frames(&mut local_b, 100, |f| through_local.push(f).unwrap());
        assert_eq!(through_local.as_slice(), &frames);
        assert_eq!(through_local, through_memory);
        assert_eq!(local_b.receive(), Err(nb::Error::WouldBlock));
        // The other direction is its own queue, and a full queue answers busy.
        let small: LocalBus<2> = LocalBus::new();
        let (mut a, mut b) = small.split();
        let frame = Frame::new(5, &[1]).unwrap();
        assert_eq!(
            send_cycle(&mut b, &[frame; 3], 10),
            SendReport { sent: 2, failed: 1 }
        );
        assert_eq!(a.pending(), 2);
        assert_eq!(b.pending(), 0);
        assert_eq!(a.receive(), Ok(frame));
    }

    #[test]
    fn a_full_queue_refuses_within_the_attempts_given() {
        let bus: MemoryBus<2> = MemoryBus::new();
        let (mut a, _b) = bus.split();
        let frame = Frame::new(5, &[1]).unwrap();
        assert_eq!(
            send_cycle(&mut a, &[frame; 3], 10),
            SendReport { sent: 2, failed: 1 }
        );
        assert_eq!(
            transmit_bounded(&mut a, &frame, 0),
            Err(TransmitError::Busy)
        );
    }

    #[test]
    fn rx_queue_is_shared_between_a_receive_thread_and_the_cycle() {
        static QUEUE: RxQueue<8> = RxQueue::new();
        let bus: MemoryBus<64> = MemoryBus::new();
        let (mut tx, mut rx) = bus.split();
        for id in 0..20u16 {
            transmit_bounded(&mut tx, &Frame::new(id, &[]).unwrap(), 1).unwrap();
        }
        std::thread::scope(|scope| {
            scope.spawn(|| drain_into(&mut rx, &QUEUE, 100));
        });
        // Eight fit, twelve overflowed and were counted.
        assert_eq!(QUEUE.len(), 8);
        assert_eq!(QUEUE.overflows(), 12);
        let first: heapless::Vec<u16, 8> = core::iter::from_fn(|| QUEUE.pop())
            .map(|f| f.id())
            .collect();
        assert_eq!(first.as_slice(), &[0, 1, 2, 3, 4, 5, 6, 7]);
        assert!(QUEUE.is_empty());
    }
}
