//! Strategies for the property tests in `tests/`: awkward numbers, malformed muscle files and
//! whole API calls, with the observable state a refused input must leave as it was.

pub mod api_call;
pub mod cases;
pub mod fixtures;
pub mod muscle_file;
pub mod numbers;
pub mod observed;
