//! PyO3 glue: the `homunculus_sim` Python module (docs/api.md), the `Human` class (one file per subsystem) and `shared_constants()`.

mod constants;
mod control;
mod human;
mod module;
mod muscles;
mod perception;
mod vision;
mod world;
