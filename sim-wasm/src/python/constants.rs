//! `homunculus_sim.shared_constants()`: the crate's shared constants (`crate::constants`) as a
//! Python dict, arrays as lists.

use pyo3::prelude::*;

/// shared_constants() -> dict: the simulator's constants that training reads (synthesis
/// ranges, control rate, reflex gains, gravity, retina counts, ball, shot and cannon), keyed by
/// the Rust constant's name; numbers are int or float, ranges and boxes are (nested) lists.
#[pyfunction]
pub fn shared_constants(py: Python<'_>) -> PyResult<Bound<'_, PyAny>> {
    let text = crate::constants::shared_constants().to_string();
    py.import("json")?.call_method1("loads", (text,))
}
