//! Interruption of a run by SIGINT or SIGTERM: the first one asks the run to stop at the end
//! of its current cycle ([`Interrupt::received`], polled once a cycle), so that what it has
//! recorded is closed whole (logs, reports, summaries); a second one ends the process at once,
//! with the same exit code, in case closing hangs.
//!
//! The handlers are `signal-hook`'s flag actions: async-signal-safe stores into atomics, no
//! allocation or lock in the handler. [`Interrupt::install`] installs them once per process;
//! an [`Interrupt`] made with [`Interrupt::new`] is reached by no signal, only by
//! [`Interrupt::raise`] (tests, or a caller's own reason to stop).
//!
//! Exit codes follow the shell's convention for a process ended by a signal, 128 + its
//! number: 130 for SIGINT, 143 for SIGTERM ([`Signal::exit_code`]).

use core::fmt;
use std::io;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Arc, OnceLock};

use serde::{Deserialize, Serialize};
use signal_hook::consts::signal::{SIGINT, SIGTERM};

/// A signal that stops a run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Signal {
    /// SIGINT (Ctrl-C at the terminal).
    #[serde(rename = "SIGINT")]
    Interrupt,
    /// SIGTERM (`kill`, a service manager, a CI runner's timeout).
    #[serde(rename = "SIGTERM")]
    Terminate,
}

impl Signal {
    /// Both, in the order their handlers are installed.
    pub const ALL: [Signal; 2] = [Signal::Interrupt, Signal::Terminate];

    /// The signal's number on Linux.
    pub const fn number(self) -> i32 {
        match self {
            Signal::Interrupt => SIGINT,
            Signal::Terminate => SIGTERM,
        }
    }

    /// Its name (`SIGINT`, `SIGTERM`).
    pub const fn name(self) -> &'static str {
        match self {
            Signal::Interrupt => "SIGINT",
            Signal::Terminate => "SIGTERM",
        }
    }

    /// The exit code of a process it stopped: 128 + its number (130, 143).
    pub const fn exit_code(self) -> u8 {
        match self {
            Signal::Interrupt => 130,
            Signal::Terminate => 143,
        }
    }

    fn from_number(number: usize) -> Option<Signal> {
        Signal::ALL
            .into_iter()
            .find(|s| usize::try_from(s.number()).is_ok_and(|n| n == number))
    }
}

impl fmt::Display for Signal {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Whether a stop was asked for, and by which signal: a shared flag, cheap to clone and to
/// poll.
#[derive(Clone, Debug, Default)]
pub struct Interrupt {
    /// The number of the last signal received, 0 for none.
    received: Arc<AtomicUsize>,
}

/// The process's interrupt, once installed.
static PROCESS: OnceLock<Interrupt> = OnceLock::new();

impl Interrupt {
    /// An interrupt no signal reaches; [`Interrupt::raise`] sets it.
    pub fn new() -> Interrupt {
        Interrupt::default()
    }

    /// The process's interrupt: SIGINT and SIGTERM set it, and once it is set, a second one
    /// of either ends the process at once with that signal's exit code. Installed on the
    /// first call; later calls return the same interrupt.
    pub fn install() -> io::Result<Interrupt> {
        if let Some(interrupt) = PROCESS.get() {
            return Ok(interrupt.clone());
        }
        let interrupt = Interrupt::new();
        let armed = Arc::new(AtomicBool::new(false));
        for signal in Signal::ALL {
            let number = signal.number();
            // The shutdown is registered first, so it runs before the flag below arms it:
            // the first signal only arms it, the second finds it armed and exits.
            signal_hook::flag::register_conditional_shutdown(
                number,
                i32::from(signal.exit_code()),
                Arc::clone(&armed),
            )?;
            signal_hook::flag::register(number, Arc::clone(&armed))?;
            signal_hook::flag::register_usize(
                number,
                Arc::clone(&interrupt.received),
                usize::try_from(number).unwrap_or(0),
            )?;
        }
        Ok(PROCESS.get_or_init(|| interrupt).clone())
    }

    /// Asks for a stop as `signal` would.
    pub fn raise(&self, signal: Signal) {
        let number = usize::try_from(signal.number()).unwrap_or(0);
        self.received.store(number, Ordering::SeqCst);
    }

    /// The signal that asked for a stop, if one did.
    pub fn received(&self) -> Option<Signal> {
        Signal::from_number(self.received.load(Ordering::SeqCst))
    }
}

/// A run that a signal stopped before its end: what reports and summaries record, and the
/// error a command returns once it has written them (its exit code is the signal's).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Interruption {
    /// The signal.
    pub signal: Signal,
    /// Cycles run before it stopped.
    pub cycles: u64,
    /// Simulated time flown: those cycles' end (s).
    pub t_s: f64,
}

impl fmt::Display for Interruption {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "interrupted by {} after {} cycles ({:.3} s simulated)",
            self.signal, self.cycles, self.t_s
        )
    }
}

impl std::error::Error for Interruption {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exit_codes_are_128_plus_the_signal_number() {
        assert_eq!(Signal::Interrupt.exit_code(), 128 + 2);
        assert_eq!(Signal::Terminate.exit_code(), 128 + 15);
        for signal in Signal::ALL {
            assert_eq!(i32::from(signal.exit_code()), 128 + signal.number());
        }
    }

    #[test]
    fn a_raised_interrupt_names_its_signal_in_every_clone() {
        let interrupt = Interrupt::new();
        let polled = interrupt.clone();
        assert_eq!(polled.received(), None);
        interrupt.raise(Signal::Terminate);
        assert_eq!(polled.received(), Some(Signal::Terminate));
    }
}
