//! Numbers and names as they can arrive from JavaScript or Python: every class of f64 (NaN,
//! ±∞, ±0, subnormals, the extremes), vectors of the wrong length, and strings that are almost
//! a valid name.

use proptest::prelude::*;

/// Any f64, with the awkward classes drawn often: NaN, ±∞, ±0, the smallest subnormal, ±MAX,
/// MIN_POSITIVE, and finite values of every magnitude.
pub fn any_f64() -> impl Strategy<Value = f64> + Clone {
    prop_oneof![
        2 => prop::sample::select(vec![
            f64::NAN,
            -f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            0.0,
            -0.0,
            f64::MAX,
            f64::MIN,
            f64::MIN_POSITIVE,
            -f64::MIN_POSITIVE,
            5e-324,
            f64::EPSILON,
            1e300,
            -1e300,
        ]),
        2 => proptest::num::f64::ANY,
        1 => -10.0..10.0f64,
    ]
}

/// A value in `lo..=hi` three times in four, otherwise any f64: accepted calls and refused ones
/// in one stream.
pub fn mostly_in(lo: f64, hi: f64) -> impl Strategy<Value = f64> + Clone {
    prop_oneof![3 => lo..=hi, 1 => any_f64()]
}

/// A vector of `n` entries in `lo..=hi` half the time; otherwise the same with one entry any
/// f64 (a NaN among hundreds of valid values), or of another length (0 to 2n + 1) with
/// entries `mostly_in(lo, hi)`.
pub fn vector_of(n: usize, lo: f64, hi: f64) -> impl Strategy<Value = Vec<f64>> + Clone {
    let valid = prop::collection::vec(lo..=hi, n);
    prop_oneof![
        3 => valid.clone(),
        2 => (valid, any::<prop::sample::Index>(), any_f64()).prop_map(|(mut v, i, x)| {
            if !v.is_empty() {
                let i = i.index(v.len());
                v[i] = x;
            }
            v
        }),
        1 => prop::collection::vec(mostly_in(lo, hi), 0..=2 * n + 1),
    ]
}

/// One of `valid` twice in three, otherwise a near miss (case changed, padded, truncated,
/// another name's prefix) or any string.
pub fn name_from(valid: &'static [&'static str]) -> impl Strategy<Value = String> + Clone {
    let pick = prop::sample::select(valid);
    prop_oneof![
        6 => pick.clone().prop_map(str::to_string),
        1 => pick.clone().prop_map(|s| s.to_uppercase()),
        1 => pick.clone().prop_map(|s| format!(" {s}")),
        1 => pick.prop_map(|s| s[..s.len() - 1].to_string()),
        1 => any::<String>(),
    ]
}
