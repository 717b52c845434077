//! The `homunculus_sim` module object: the classes and functions Python sees.

use pyo3::prelude::*;

use super::constants;
use super::human::Human;

/// Homunculus simulator: the seated human's musculoskeletal dynamics, muscles, eyes and retinas.
#[pymodule]
fn homunculus_sim(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Human>()?;
    m.add_function(wrap_pyfunction!(constants::shared_constants, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
