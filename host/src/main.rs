//! The `ftc` command.

use std::process::ExitCode;

use clap::Parser;
use ftc_host::cli::{run, Cli};
use ftc_scenario::error::{InputError, EXIT_BAD_INPUT};
use hil_bridge::runtime::interrupt::Interruption;

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            // A run a signal stopped has written what it flew: its exit code is the signal's.
            if let Some(interruption) = error.downcast_ref::<Interruption>() {
                eprintln!("ftc: {interruption}");
                return ExitCode::from(interruption.signal.exit_code());
            }
            eprintln!("error: {error:#}");
            if error.downcast_ref::<InputError>().is_some() {
                ExitCode::from(EXIT_BAD_INPUT)
            } else {
                ExitCode::FAILURE
            }
        }
    }
}
