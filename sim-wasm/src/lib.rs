//! # homunculus_sim
//!
//! The simulator of Homunculus, a biomimetic virtual human: the musculoskeletal dynamics of a
//! seated body (Featherstone algorithms, linearised implicit Euler), its Hill-type muscles and
//! reflexes, its eyes and retinas, the world it sees (ball, cannon, room), the oracle
//! controller and the training-data synthesis. One physics for every user: the browser
//! reaches it through the `wasm` bindings, training through the `python` bindings (feature
//! `python`, built with maturin). The core never imports either binding. The constants both
//! other languages need come from one place, `constants::shared_constants`.
//!
//! Units are SI throughout (m, kg, s, rad, N); the world frame is right-handed with +Y up and
//! the human facing +Z.

#![warn(missing_docs)]

pub mod body;
pub mod constants;
pub mod control;
pub mod dynamics;
pub mod error;
pub mod export;
pub mod muscle;
pub mod parallel;
pub mod retina;
pub mod sim;
pub mod spatial;
pub mod world;

#[cfg(feature = "python")]
mod python;
/// The JavaScript-facing classes (wasm32 only); public so that browser tests call them as JS does.
#[cfg(target_arch = "wasm32")]
pub mod wasm;

pub use error::{SimError, SimResult};
pub use sim::Simulation;
