//! `shared_constants()` for JavaScript: the crate's shared constants (`crate::constants`) as a
//! JSON string, parsed once by web/src/sim/simulation.ts.

use wasm_bindgen::prelude::*;

/// The simulator's constants that the page reads (control rate, reflex gain, gravity, retina
/// counts, ball, shot and cannon limits, synthesis ranges), as a JSON object keyed by the Rust
/// constant's name: numbers, or (nested) arrays of numbers.
#[wasm_bindgen]
pub fn shared_constants() -> String {
    crate::constants::shared_constants().to_string()
}
