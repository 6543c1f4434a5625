//! Counts of positions. They are `f64` because a game over `n` bits has up to `2^n` of them,
//! past any integer type; in JSON reports a count is written as an integer whenever it is
//! one exactly (below `2^53`, every integral `f64` is), and as a number in exponent form only
//! beyond that.

/// Largest count written as a JSON integer: `2^53`, below which `f64` holds every integer.
const EXACT: f64 = 9_007_199_254_740_992.0;

/// `serialize_with` for a count: an integer while exact, otherwise the `f64` itself (`null`
/// for a count that is not a number).
///
/// # Errors
/// The serializer's.
pub fn serialize<S: serde::Serializer>(count: &f64, s: S) -> Result<S::Ok, S::Error> {
    if count.fract() == 0.0 && (0.0..=EXACT).contains(count) {
        s.serialize_u64(*count as u64)
    } else {
        s.serialize_f64(*count)
    }
}

/// The valuations of `set` with `unconstrained` of its BDD variables left out (`set` must not
/// depend on them): `|set| / 2^unconstrained`. Past 1023 variables `Bdd::cardinality` is
/// infinite, and the quotient of two infinities was `NaN` (200 slugs integers printed
/// "initial positions: NaN"); then the exact count is divided instead, and only a count
/// beyond `f64` itself is infinite.
pub fn of(set: &biodivine_lib_bdd::Bdd, unconstrained: usize) -> f64 {
    let fast = set.cardinality();
    if fast.is_finite() {
        return fast / 2f64.powi(i32::try_from(unconstrained).unwrap_or(i32::MAX));
    }
    let exact = set.exact_cardinality() >> unconstrained;
    let bits = exact.bits();
    if bits > 1024 {
        return f64::INFINITY;
    }
    // The top 64 bits, scaled back: exact to the 53 bits an `f64` has.
    let shift = bits.saturating_sub(64);
    let top = (&exact >> shift)
        .to_u64_digits()
        .first()
        .copied()
        .unwrap_or(0);
    top as f64 * 2f64.powi(i32::try_from(shift).unwrap_or(i32::MAX))
}

/// A count as people read it: `32`, or `1.209e24` past what digits can show.
pub fn display(count: f64) -> String {
    if count < 1e15 {
        format!("{count:.0}")
    } else {
        format!("{count:.3e}")
    }
}

#[cfg(test)]
mod tests {
    #[derive(serde::Serialize)]
    struct Counts {
        #[serde(serialize_with = "super::serialize")]
        n: f64,
    }

    fn json(n: f64) -> String {
        serde_json::to_string(&Counts { n }).unwrap()
    }

    #[test]
    fn integral_counts_are_integers() {
        assert_eq!(json(32.0), r#"{"n":32}"#);
        assert_eq!(json(0.0), r#"{"n":0}"#);
        assert_eq!(json(9_007_199_254_740_992.0), r#"{"n":9007199254740992}"#);
        assert_eq!(json(2f64.powi(80)), r#"{"n":1.2089258196146292e+24}"#);
        assert_eq!(json(f64::NAN), r#"{"n":null}"#);
    }
}
