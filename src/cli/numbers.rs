//! Value parsers for numeric flags whose type alone admits values that make no sense.

/// A count of at least 1 (frames, positions).
pub fn at_least_one(text: &str) -> Result<usize, String> {
    match text.parse::<usize>() {
        Ok(0) => Err("must be at least 1".to_owned()),
        Ok(n) => Ok(n),
        Err(_) => Err("expected a whole number".to_owned()),
    }
}

/// A finite number not below 0 (error bounds); `NaN` and `inf` parse as `f64`, so they are
/// refused here.
pub fn finite_bound(text: &str) -> Result<f64, String> {
    let value: f64 = text.parse().map_err(|_| "expected a number".to_owned())?;
    if !value.is_finite() {
        return Err("must be a finite number".to_owned());
    }
    if value < 0.0 {
        return Err("must not be negative".to_owned());
    }
    Ok(value)
}

/// A screen size `WxH`: two positive whole numbers.
pub fn screen_size(text: &str) -> Result<[u32; 2], String> {
    let fail = || format!("`{text}`: expected WxH with two positive whole numbers, e.g. 256x144");
    let (w, h) = text.split_once(['x', 'X']).ok_or_else(fail)?;
    let w: u32 = w.trim().parse().map_err(|_| fail())?;
    let h: u32 = h.trim().parse().map_err(|_| fail())?;
    if w == 0 || h == 0 {
        return Err(fail());
    }
    Ok([w, h])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_start_at_one() {
        assert_eq!(at_least_one("3"), Ok(3));
        assert_eq!(at_least_one("0").unwrap_err(), "must be at least 1");
        assert_eq!(at_least_one("-1").unwrap_err(), "expected a whole number");
    }

    #[test]
    fn bounds_are_finite_and_not_negative() {
        assert_eq!(finite_bound("0.25"), Ok(0.25));
        assert_eq!(finite_bound("0"), Ok(0.0));
        for bad in ["NaN", "inf", "-inf"] {
            assert_eq!(finite_bound(bad).unwrap_err(), "must be a finite number");
        }
        assert_eq!(finite_bound("-0.5").unwrap_err(), "must not be negative");
        assert_eq!(finite_bound("x").unwrap_err(), "expected a number");
    }
}
