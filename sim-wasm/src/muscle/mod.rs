//! Muscles: the set (data), their paths and moment arms, the Hill model and the reflex layer.

pub mod dual_newton;
pub mod hill;
pub mod muscles;
pub mod optimisation;
pub mod path;
pub mod reflex;
pub mod set;

pub use muscles::Muscles;
pub use set::{MuscleDef, DEFAULT_MUSCLES_JSON, GROUPS};
