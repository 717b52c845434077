//! How many cases each property runs: a small default for `npm test`, `PROPTEST_CASES` for the
//! long runs (`npm run fuzz`), `PROPTEST_RNG_SEED` for a reproducible seed.

use proptest::test_runner::Config;

/// The proptest configuration of a property that runs `default_cases` cases unless
/// `PROPTEST_CASES` says otherwise. Failures are kept in `proptest-regressions/` beside the test.
pub fn config(default_cases: u32) -> Config {
    let mut config = Config::default();
    if std::env::var_os("PROPTEST_CASES").is_none() {
        config.cases = default_cases;
    }
    config
}
