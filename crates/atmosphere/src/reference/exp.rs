//! e^x for the hot loops, whose arguments are never positive: reduction by ln 2 / 32 (Cody-Waite, with a table of 2^(j/32)) and a degree-6 Taylor polynomial, about as accurate as the library's and inlined.

use glam::DVec3;

/// 2^(j / 32), j = 0..32, rounded to the nearest double.
const POW2: [f64; 32] = [
    1.0,
    1.0218971486541166,
    1.0442737824274138,
    1.0671404006768237,
    1.0905077326652577,
    1.1143867425958924,
    1.1387886347566916,
    1.1637248587775775,
    1.189207115002721,
    1.215247359980469,
    1.241857812073484,
    1.2690509571917332,
    1.2968395546510096,
    1.3252366431597413,
    1.3542555469368927,
    1.383909881963832,
    std::f64::consts::SQRT_2,
    1.4451808069770467,
    1.4768261459394993,
    1.5091644275934228,
    1.5422108254079407,
    1.5759808451078865,
    1.6104903319492543,
    1.645755478153965,
    1.681792830507429,
    1.718619298122478,
    1.7562521603732995,
    1.7947090750031072,
    1.8340080864093424,
    1.8741676341103,
    1.9152065613971474,
    1.9571441241754002,
];

/// e^x, for x <= 0 (larger x go to the library); 0 below -708, where e^x is under 3e-308.
#[inline(always)]
pub(super) fn exp_neg(x: f64) -> f64 {
    if x > 0.0 {
        return x.exp();
    }
    if x.is_nan() {
        return x;
    }
    if x <= -708.0 {
        return 0.0;
    }
    const SCALE: f64 = 32.0 * std::f64::consts::LOG2_E;
    // ln 2 / 32 split so that k * HI is exact for |k| < 2^20.
    const HI: f64 = 6.931_471_803_691_238e-1 / 32.0;
    const LO: f64 = 1.908_214_929_270_587_7e-10 / 32.0;
    // Adding 1.5 * 2^52 rounds x * SCALE to the nearest integer k, which then sits in the
    // low bits of the sum.
    const ROUND: f64 = 6_755_399_441_055_744.0;
    let shifted = x * SCALE + ROUND;
    let kf = shifted - ROUND;
    let k = shifted.to_bits() as i64 - ROUND.to_bits() as i64;
    let r = (x - kf * HI) - kf * LO;
    // |r| <= ln 2 / 64: the Taylor series to r^6 leaves 4e-18, summed in Estrin's order.
    let (r2, r4) = (r * r, r * r * (r * r));
    let p = (1.0 + r)
        + r2 * (0.5 + r * (1.0 / 6.0))
        + r4 * ((1.0 / 24.0 + r * (1.0 / 120.0)) + r2 * (1.0 / 720.0));
    // x > -708 keeps k >> 5 >= -1022, so 2^(k >> 5) is a normal number.
    let scale = f64::from_bits((((k >> 5) + 1023) as u64) << 52);
    p * POW2[(k & 31) as usize] * scale
}

/// e^(-v) per channel, for v >= 0.
#[inline(always)]
pub(super) fn exp_neg3(v: DVec3) -> DVec3 {
    DVec3::new(exp_neg(-v.x), exp_neg(-v.y), exp_neg(-v.z))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_the_library_to_a_few_ulps() {
        let mut worst = 0.0f64;
        for i in 0..200_000 {
            let x = -707.9 * (i as f64 / 200_000.0).powi(3) - 1e-9 * i as f64;
            let (ours, lib) = (exp_neg(x), x.exp());
            worst = worst.max(((ours - lib) / lib).abs());
        }
        assert!(worst < 1e-15, "relative error {worst:e}");
        assert_eq!(exp_neg(0.0), 1.0);
        assert_eq!(exp_neg(-800.0), 0.0);
        assert!(exp_neg(f64::NAN).is_nan());
        assert_eq!(exp_neg(1.0), 1.0f64.exp());
    }
}
