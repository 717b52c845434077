//! Errors for input from outside the crate (wasm calls, Python calls, data files).
//! Every message names the offending argument and its value.

use std::fmt;

/// An input that the simulator rejected; the simulation state is unchanged.
#[derive(Clone, Debug, PartialEq)]
pub struct SimError {
    /// Human-readable message naming the bad argument and value.
    pub message: String,
}

impl SimError {
    /// A rejected argument: `what` (e.g. "step: n"), its value as given, and what was expected.
    pub fn invalid(what: &str, value: impl fmt::Display, expected: &str) -> Self {
        Self { message: format!("{what} must be {expected}, got {value}") }
    }
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for SimError {}

/// Result type of the public API.
pub type SimResult<T> = Result<T, SimError>;
