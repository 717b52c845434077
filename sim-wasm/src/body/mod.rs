//! The seated human: anthropometric tables and the skeleton built from them.

pub mod anthropometry;
pub mod skeleton;

pub use skeleton::{seated_human, Side};
