//! wasm-bindgen glue for the browser: the `Simulation` class (one file per subsystem) and `shared_constants()`.

mod constants;
mod control;
mod cycle;
#[cfg(feature = "gpu")]
mod gpu;
mod muscles;
mod simulation;
mod teacher;
mod vision;
mod world;

pub use constants::shared_constants;
pub use simulation::Simulation;
pub use teacher::{choose_limb, intercept_plane_z, intercept_point};
