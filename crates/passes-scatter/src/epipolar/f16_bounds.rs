//! Conservative f16 rounding for the min/max trees: a node's minimum is rounded down and its
//! maximum up to the next f16, so a packed node never claims more than the depths allow.

/// The exact value of an IEEE half-precision bit pattern.
pub fn f16_to_f32(bits: u16) -> f32 {
    let sign = if bits & 0x8000 != 0 { -1.0 } else { 1.0 };
    let exponent = ((bits >> 10) & 0x1F) as i32;
    let mantissa = (bits & 0x3FF) as f32;
    match exponent {
        0 => sign * mantissa * (2.0f32).powi(-24),
        31 if mantissa == 0.0 => sign * f32::INFINITY,
        31 => f32::NAN,
        e => sign * (1.0 + mantissa / 1024.0) * (2.0f32).powi(e - 15),
    }
}

/// Order-preserving key of a non-NaN half: -inf -> 0x03FF .. +inf -> 0xFC00.
fn key(bits: u16) -> u16 {
    if bits & 0x8000 != 0 {
        0x7FFF - (bits & 0x7FFF)
    } else {
        0x8000 | bits
    }
}

fn from_key(k: u16) -> u16 {
    if k & 0x8000 != 0 {
        k & 0x7FFF
    } else {
        0x8000 | (0x7FFF - k)
    }
}

/// The largest f16 not above `v` (bit pattern); -inf below the f16 range.
pub fn f16_round_down(v: f32) -> u16 {
    let (mut lo, mut hi) = (key(0xFC00), key(0x7C00));
    // Invariant: value(lo) <= v < value(hi + 1), searched over the ordered keys.
    if f16_to_f32(from_key(hi)) <= v {
        return from_key(hi);
    }
    while hi - lo > 1 {
        let mid = lo + (hi - lo) / 2;
        if f16_to_f32(from_key(mid)) <= v {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    from_key(lo)
}

/// The smallest f16 not below `v` (bit pattern); +inf above the f16 range.
pub fn f16_round_up(v: f32) -> u16 {
    let down = f16_round_down(v);
    if f16_to_f32(down) == v {
        return down;
    }
    from_key(key(down) + 1)
}

/// A min/max node as the kernels store it: `pack2x16float(min rounded down, max rounded up)`.
pub fn pack_min_max(min: f32, max: f32) -> u32 {
    f16_round_down(min) as u32 | ((f16_round_up(max) as u32) << 16)
}

/// The (min, max) a node holds.
pub fn unpack_min_max(packed: u32) -> (f32, f32) {
    (
        f16_to_f32((packed & 0xFFFF) as u16),
        f16_to_f32((packed >> 16) as u16),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decodes_known_halves() {
        assert_eq!(f16_to_f32(0x3C00), 1.0);
        assert_eq!(f16_to_f32(0x3555), 0.333_251_95);
        assert_eq!(f16_to_f32(0x0001), 5.960_464_5e-8);
        assert_eq!(f16_to_f32(0xC000), -2.0);
        assert_eq!(f16_to_f32(0x7BFF), 65504.0);
    }

    #[test]
    fn rounds_a_third_down_and_up_to_neighbouring_halves() {
        let third = 1.0f32 / 3.0;
        assert_eq!(f16_round_down(third), 0x3555);
        assert_eq!(f16_round_up(third), 0x3556);
        assert!(f16_to_f32(0x3555) < third && third < f16_to_f32(0x3556));
        // Exact halves stay.
        assert_eq!(f16_round_down(0.5), 0x3800);
        assert_eq!(f16_round_up(0.5), 0x3800);
    }

    #[test]
    fn rounding_crosses_zero_and_the_range_ends() {
        assert_eq!(f16_round_down(-1e-9), 0x8001);
        assert_eq!(f16_round_up(1e-9), 0x0001);
        assert_eq!(f16_round_up(70000.0), 0x7C00);
        assert_eq!(f16_round_down(-70000.0), 0xFC00);
        assert_eq!(f16_round_down(70000.0), 0x7BFF);
    }

    #[test]
    fn packed_nodes_bound_their_depths_for_every_depth_step() {
        for i in 0..=4096 {
            let v = i as f32 / 4096.0 + 1.0 / 7919.0;
            let (lo, hi) = unpack_min_max(pack_min_max(v, v));
            assert!(lo <= v && v <= hi, "{v}: [{lo}, {hi}]");
            // Tight: one f16 ulp at most either way (2^-11 relative below 1.0, here < 2^-10).
            assert!(hi - lo <= v * (2.0f32).powi(-10), "{v}: [{lo}, {hi}]");
        }
    }
}
