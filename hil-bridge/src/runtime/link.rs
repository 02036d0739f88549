//! The bus as the two HIL processes see it: a [`BusPort`] (any `embedded_can::nb::Can` over
//! [`Frame`] that can also say when frames may be waiting), and a [`Link`]: a receive thread
//! that drains the port into a fixed-capacity [`RxQueue`] under `critical-section`, the way a
//! CAN receive interrupt fills a target's queue, while the cycle pops from the queue and
//! transmits through the same port.
//!
//! Ports: [`SocketCanTransport`](crate::transport::socketcan::SocketCanTransport) (feature
//! `socketcan`, `--can vcan0`) and [`UdpTransport`] (`--udp LOCAL PEER`, the datagram layout
//! of `crate::wire::udp`).
//!
//! Guarantees: the receive thread never holds the port while it sleeps (only for one bounded
//! drain of at most [`DRAIN_BATCH`] frames), so a transmit waits at most one drain; a full
//! queue drops the frame and counts it ([`Link::overflows`]); nothing here panics on what
//! arrives.
//!
//! Once the session runs a cycle ([`Link::expect_cycle`]) the receive thread queues only
//! frames whose message code is within [`CYCLE_SLACK`] cycles of it, and an unreadable frame
//! only while the queue is less than half full; the rest it counts ([`Link::filtered`]) and
//! drops. A flood of old, replayed or garbled frames therefore cannot fill the queue and push
//! out the cycle's genuine frames; the side's assembler still checks every queued frame
//! against the exact cycle.

use std::io;
use std::os::fd::{AsFd, OwnedFd};
use std::sync::atomic::{AtomicBool, AtomicU32, AtomicU64, Ordering};
use std::sync::{Arc, Condvar, Mutex, MutexGuard};
use std::thread::JoinHandle;
use std::time::Duration;

use embedded_can::nb::Can;
use nix::poll::{poll, PollFd, PollFlags, PollTimeout};

use super::clock::now_ns;
use crate::transport::udp::{UdpCounters, UdpTransport};
use crate::transport::{poll_frames, send_cycle, RxQueue, SendReport};
use crate::wire::sealed::LinkKey;
use crate::wire::{Frame, Repr};

/// Frames the receive queue holds: 27 cycles of the whole bus (37 frames a cycle), so that a
/// session thread the host stalls for a few cycles while an attacker copies every frame (the
/// vcan guest's aligned replay overflowed 128 in 24 and 30 frames on the two sides) loses none of the genuine
/// ones. 16 KiB.
pub const QUEUE_CAPACITY: usize = 1024;

/// Frames one drain moves at most, so the port is never held long.
pub const DRAIN_BATCH: u32 = 64;

/// Attempts per frame when the transmitter is busy.
pub const TRANSMIT_ATTEMPTS: u32 = 4;

/// How many cycles before or after the running one a frame's message code may be and still be
/// queued (the side's assembler then takes only its own cycle's, or one late).
pub const CYCLE_SLACK: u8 = 4;

/// How long the receive thread sleeps in `poll(2)` before it looks at its stop flag.
const POLL_SLICE_MS: u16 = 50;

/// A bus transport the HIL processes can use.
///
/// Implementations MUST ensure that:
/// - `transmit` and `receive` never block (the `embedded_can::nb::Can` contract of
///   [`crate::transport`]);
/// - the handle from [`BusPort::wait_handle`] becomes readable (`POLLIN`) whenever
///   `receive` may have a frame.
pub trait BusPort: Can<Frame = Frame> + Send + Sized + 'static {
    /// A descriptor to wait on for received frames.
    fn wait_handle(&self) -> io::Result<OwnedFd>;

    /// Sends one cycle's frames, each with bounded retries.
    fn send_frames(&mut self, frames: &[Frame]) -> SendReport {
        send_cycle(self, frames, TRANSMIT_ATTEMPTS)
    }

    /// The datagram counters of a UDP port, for the timing report; `None` for CAN.
    fn udp_counters(&self) -> Option<UdpCounters> {
        None
    }

    /// The key the session authenticates its cycles under ([`super::gate`]): a port whose
    /// frames carry no MAC of their own (CAN) and that was given a session key; `None` else.
    fn cycle_key(&self) -> Option<&LinkKey> {
        None
    }
}

#[cfg(feature = "socketcan")]
impl BusPort for crate::transport::socketcan::SocketCanTransport {
    fn wait_handle(&self) -> io::Result<OwnedFd> {
        self.socket().as_fd().try_clone_to_owned()
    }

    fn cycle_key(&self) -> Option<&LinkKey> {
        crate::transport::socketcan::SocketCanTransport::cycle_key(self)
    }
}

impl BusPort for UdpTransport {
    fn wait_handle(&self) -> io::Result<OwnedFd> {
        self.socket().as_fd().try_clone_to_owned()
    }

    /// A whole cycle in one datagram (32 frames each), as a CAN controller's mailbox burst.
    fn send_frames(&mut self, frames: &[Frame]) -> SendReport {
        UdpTransport::send_frames(self, frames)
    }

    fn udp_counters(&self) -> Option<UdpCounters> {
        Some(self.counters())
    }
}

#[derive(Debug, Default)]
struct Arrivals {
    generation: u64,
}

struct Shared<P> {
    port: Mutex<P>,
    queue: RxQueue<QUEUE_CAPACITY>,
    // Per rolling-counter value: when a frame carrying it was first queued (ns, 0 = none).
    first_arrival_ns: [AtomicU64; 256],
    arrivals: Mutex<Arrivals>,
    arrived: Condvar,
    stop: AtomicBool,
    receive_errors: AtomicU32,
    // 0: no cycle yet (queue everything); else 0x100 | the running cycle's message code.
    cycle: AtomicU32,
    filtered: AtomicU32,
}

impl<P> Shared<P> {
    /// True if the receive thread should queue `frame`.
    fn admits(&self, frame: &Frame) -> bool {
        let cycle = self.cycle.load(Ordering::Relaxed);
        if cycle == 0 {
            return true;
        }
        let near = |counter: u8| {
            let code = cycle as u8;
            code.wrapping_sub(counter) <= CYCLE_SLACK || counter.wrapping_sub(code) <= CYCLE_SLACK
        };
        // An authenticator is no table message, but carries its cycle's code in byte 0.
        if super::gate::is_authenticator(frame) {
            return near(frame.raw_data()[0]);
        }
        match Repr::parse(frame) {
            Ok(repr) => near(repr.counter),
            Err(_) => self.queue.len() < QUEUE_CAPACITY / 2,
        }
    }
}

fn lock<T>(mutex: &Mutex<T>) -> MutexGuard<'_, T> {
    // A panicked holder cannot leave a port or a counter half-updated in a way that matters
    // here; keep going with the data as it is.
    mutex
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// A port with its receive thread and receive queue.
pub struct Link<P: BusPort> {
    shared: Arc<Shared<P>>,
    thread: Option<JoinHandle<()>>,
    seen_generation: u64,
}

impl<P: BusPort> core::fmt::Debug for Link<P> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Link")
            .field("queued", &self.shared.queue.len())
            .finish()
    }
}

impl<P: BusPort> Link<P> {
    /// Starts the receive thread on `port`.
    pub fn start(port: P) -> io::Result<Link<P>> {
        let handle = port.wait_handle()?;
        let shared = Arc::new(Shared {
            port: Mutex::new(port),
            queue: RxQueue::new(),
            first_arrival_ns: std::array::from_fn(|_| AtomicU64::new(0)),
            arrivals: Mutex::new(Arrivals::default()),
            arrived: Condvar::new(),
            stop: AtomicBool::new(false),
            receive_errors: AtomicU32::new(0),
            cycle: AtomicU32::new(0),
            filtered: AtomicU32::new(0),
        });
        let thread_shared = Arc::clone(&shared);
        let thread = std::thread::Builder::new()
            .name(std::string::String::from("bus-rx"))
            .spawn(move || receive_loop(&thread_shared, &handle))?;
        Ok(Link {
            shared,
            thread: Some(thread),
            seen_generation: 0,
        })
    }

    /// Sends `frames` through the port.
    pub fn send(&self, frames: &[Frame]) -> SendReport {
        lock(&self.shared.port).send_frames(frames)
    }

    /// The oldest received frame.
    pub fn pop(&self) -> Option<Frame> {
        self.shared.queue.pop()
    }

    /// Waits until the receive thread has queued frames since the last call, or until
    /// `CLOCK_MONOTONIC` reads `until_ns`; returns true if frames arrived.
    pub fn wait_until(&mut self, until_ns: u64) -> bool {
        let mut arrivals = lock(&self.shared.arrivals);
        loop {
            if arrivals.generation != self.seen_generation {
                self.seen_generation = arrivals.generation;
                return true;
            }
            let now = now_ns();
            if now >= until_ns {
                return false;
            }
            let timeout = Duration::from_nanos(until_ns - now);
            arrivals = match self.shared.arrived.wait_timeout(arrivals, timeout) {
                Ok((guard, _)) => guard,
                Err(poisoned) => poisoned.into_inner().0,
            };
        }
    }

    /// When the receive thread first queued a valid message carrying rolling counter
    /// `counter` since the last call for it (ns); clears it for the counter's next use.
    pub fn take_first_arrival(&self, counter: u8) -> Option<u64> {
        let slot = self.shared.first_arrival_ns.get(usize::from(counter))?;
        Some(slot.swap(0, Ordering::Relaxed)).filter(|&t| t != 0)
    }

    /// From now on, queue only frames near cycle `k` (see the module's doc).
    pub fn expect_cycle(&self, k: u64) {
        self.shared
            .cycle
            .store(0x100 | u32::from(k as u8), Ordering::Relaxed);
    }

    /// Frames the receive thread dropped before the queue: far from the running cycle, or
    /// unreadable while the queue was half full.
    pub fn filtered(&self) -> u32 {
        self.shared.filtered.load(Ordering::Relaxed)
    }

    /// Moves what the port holds now into the queue, on the caller's thread, so that a decision
    /// about "what has arrived by now" does not wait on the receive thread being scheduled.
    pub fn drain_now(&self) {
        drain_port(&self.shared, now_ns());
    }

    /// Frames dropped because the queue was full.
    pub fn overflows(&self) -> u32 {
        self.shared.queue.overflows()
    }

    /// Receive errors the transport reported.
    pub fn receive_errors(&self) -> u32 {
        self.shared.receive_errors.load(Ordering::Relaxed)
    }

    /// Runs `f` on the port (for its counters).
    pub fn with_port<R>(&self, f: impl FnOnce(&P) -> R) -> R {
        f(&lock(&self.shared.port))
    }
}

impl<P: BusPort> Drop for Link<P> {
    fn drop(&mut self) {
        self.shared.stop.store(true, Ordering::Relaxed);
        if let Some(thread) = self.thread.take() {
            let _ = thread.join();
        }
    }
}

fn receive_loop<P: BusPort>(shared: &Shared<P>, handle: &OwnedFd) {
    while !shared.stop.load(Ordering::Relaxed) {
        let mut fds = [PollFd::new(handle.as_fd(), PollFlags::POLLIN)];
        match poll(&mut fds, PollTimeout::from(POLL_SLICE_MS)) {
            Ok(0) => continue,
            Ok(_) => {}
            Err(nix::errno::Errno::EINTR) => continue,
            Err(_) => {
                shared.receive_errors.fetch_add(1, Ordering::Relaxed);
                std::thread::sleep(Duration::from_millis(u64::from(POLL_SLICE_MS)));
                continue;
            }
        }
        drain_port(shared, now_ns());
    }
}

/// One bounded drain of the port into the queue, the frames stamped `now`.
fn drain_port<P: BusPort>(shared: &Shared<P>, now: u64) {
    let report = poll_frames(&mut *lock(&shared.port), DRAIN_BATCH, |frame| {
        if !shared.admits(&frame) {
            shared.filtered.fetch_add(1, Ordering::Relaxed);
            return;
        }
        if let Some(slot) = Repr::parse(&frame)
            .ok()
            .and_then(|repr| shared.first_arrival_ns.get(usize::from(repr.counter)))
        {
            let _ = slot.compare_exchange(0, now, Ordering::Relaxed, Ordering::Relaxed);
        }
        // A full queue counts the overflow itself.
        let _ = shared.queue.push(frame);
    });
    if report.errors > 0 {
        shared
            .receive_errors
            .fetch_add(report.errors, Ordering::Relaxed);
    }
    if report.received > 0 {
        lock(&shared.arrivals).generation += 1;
        shared.arrived.notify_all();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cycle::encode_commands;
    use crate::transport::udp::tests::pair;
    use std::vec::Vec;

    /// The frames `link` queues within two seconds that `keep` keeps, until there are `n`.
    fn receive<P: BusPort>(
        link: &mut Link<P>,
        n: usize,
        keep: impl Fn(&Frame) -> bool,
    ) -> Vec<Frame> {
        let mut got = Vec::new();
        let until = now_ns() + 2_000_000_000;
        while got.len() < n && now_ns() < until {
            link.wait_until(until);
            while let Some(frame) = link.pop() {
                if keep(&frame) {
                    got.push(frame);
                }
            }
        }
        got
    }

    #[test]
    fn a_cycle_crosses_a_link_in_order() {
        let (a, b) = pair();
        let a = Link::start(a).unwrap();
        let mut b = Link::start(b).unwrap();
        let frames = encode_commands(&[0.02; 24], 5);
        assert_eq!(a.send(&frames).sent, 8);
        let got = receive(&mut b, 8, |_| true);
        assert_eq!(got.as_slice(), &frames);
        assert_eq!(b.overflows(), 0);
    }

    #[test]
    fn a_flood_of_old_frames_is_dropped_before_the_queue_and_the_cycle_still_crosses() {
        let (a, b) = pair();
        let a = Link::start(a).unwrap();
        let mut b = Link::start(b).unwrap();
        b.expect_cycle(300);
        // Ten cycles of old commands (codes 200..210), 80 frames, ahead of cycle 300's 8
        // (code 44); the filtered count shows they went no further than the receive thread.
        for code in 200..210u8 {
            assert_eq!(a.send(&encode_commands(&[0.0; 24], code)).sent, 8);
        }
        let garbage = Frame::new(0x7FF, &[0; 8]).unwrap();
        for _ in 0..80 {
            a.send(&[garbage]);
        }
        let frames = encode_commands(&[0.02; 24], 300u64 as u8);
        assert_eq!(a.send(&frames).sent, 8);
        let got = receive(&mut b, 8, |frame| *frame != garbage);
        assert_eq!(got.as_slice(), &frames);
        assert_eq!(b.overflows(), 0);
        assert!(b.filtered() >= 80, "{}", b.filtered());
    }
}
