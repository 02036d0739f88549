//! The error that ends a command because of what the user gave it.
//!
//! A bad file, a bad value or a bad command line is the user's to fix, and `ftc` and `fcc-hil`
//! exit with code 2 for it; anything else (an I/O failure while writing, a bug) exits with 1.

/// A problem with the user's input, with a message that names where it is and what is wrong.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct InputError(String);

impl InputError {
    /// The error with `message`.
    pub fn new(message: impl Into<String>) -> Self {
        Self(message.into())
    }
}

/// The exit code for bad input.
pub const EXIT_BAD_INPUT: u8 = 2;
