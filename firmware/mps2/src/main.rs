//! The FCC core on a flight-computer-class processor: a Cortex-M4F under QEMU's `mps2-an386`.
//!
//! SysTick releases the FCC cycle: its interrupt counts ticks into a counter shared with the
//! main loop through a `critical_section::Mutex<RefCell<..>>`; the main loop runs one
//! [`FlightControlComputer::step`] per tick, on the recorded inputs (`recording.bin`, made by
//! the host test `firmware/tests/replay.rs`), and digests every output. At the end it prints
//! the digest over semihosting, where `run-qemu.sh` compares it with the host's.
//!
//! The timer only paces the loop: the FCC's time is the cycle index × period, as in every
//! other runner, so the outputs do not depend on how fast QEMU emulates.
#![no_std]
#![no_main]

use core::cell::RefCell;
use cortex_m::peripheral::syst::SystClkSource;
use cortex_m_rt::{entry, exception};
use cortex_m_semihosting::{debug, hprintln};
use critical_section::Mutex;
use fcc::replay::{OutputDigest, Record, RECORD_BYTES};
use fcc::{FccConfig, FlightControlComputer};
use fcc::time::Instant;

static RECORDING: &[u8] = include_bytes!("../recording.bin");
const RATE_HZ: u32 = 100;
const PERIOD_US: u64 = 10_000;
/// SysTick reload: the mps2-an386 core clock is 25 MHz (its external SysTick reference is
/// only 1 MHz in QEMU).
const TICK_RELOAD: u32 = 25_000_000 / RATE_HZ;

/// Cycles released by SysTick and not yet run.
static PENDING: Mutex<RefCell<u32>> = Mutex::new(RefCell::new(0));

#[exception]
fn SysTick() {
    critical_section::with(|cs| {
        let mut pending = PENDING.borrow_ref_mut(cs);
        *pending = pending.saturating_add(1);
    });
}

fn take_release() -> bool {
    critical_section::with(|cs| {
        let mut pending = PENDING.borrow_ref_mut(cs);
        if *pending > 0 {
            *pending -= 1;
            true
        } else {
            false
        }
    })
}

#[entry]
fn main() -> ! {
    let Some(mut core) = cortex_m::Peripherals::take() else {
        hprintln!("fcc-mps2: core peripherals already taken");
        debug::exit(debug::EXIT_FAILURE);
        loop {}
    };
    core.SYST.set_clock_source(SystClkSource::Core);
    core.SYST.set_reload(TICK_RELOAD - 1);
    core.SYST.clear_current();
    core.SYST.enable_interrupt();
    core.SYST.enable_counter();

    let mut fcc = match FlightControlComputer::new(&FccConfig::standard(RATE_HZ)) {
        Ok(fcc) => fcc,
        Err(e) => {
            hprintln!("fcc-mps2: configuration refused: {:?}", e);
            debug::exit(debug::EXIT_FAILURE);
            loop {}
        }
    };
    let mut digest = OutputDigest::default();
    let mut cycles: u64 = 0;
    for chunk in RECORDING.chunks_exact(RECORD_BYTES) {
        while !take_release() {
            cortex_m::asm::wfi();
        }
        let Some(record) = Record::decode(chunk) else {
            break;
        };
        digest.add(fcc.step(Instant::of_step(cycles, PERIOD_US), &record.inputs));
        cycles += 1;
    }
    core.SYST.disable_counter();
    hprintln!("cycles: {}", cycles);
    hprintln!("fcc replay digest: {:#018x}", digest.value());
    debug::exit(debug::EXIT_SUCCESS);
    loop {}
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    debug::exit(debug::EXIT_FAILURE);
    loop {}
}
