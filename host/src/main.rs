//! The `ftc` command.

use std::process::ExitCode;

use clap::Parser;
use ftc_host::cli::{run, Cli};
use ftc_scenario::error::{InputError, EXIT_BAD_INPUT};

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            eprintln!("error: {error:#}");
            if error.downcast_ref::<InputError>().is_some() {
                ExitCode::from(EXIT_BAD_INPUT)
            } else {
                ExitCode::FAILURE
            }
        }
    }
}
