//! Adaptive Gauss-Kronrod (7/15) quadrature in f64 for RGB integrands: the accuracy reference
//! every table and closed form is checked against.

use glam::DVec3;

/// Kronrod nodes on [0, 1] (symmetric about 0), largest first; index 1, 3, 5 are Gauss nodes.
const XK: [f64; 8] = [
    0.991_455_371_120_812_6,
    0.949_107_912_342_758_5,
    0.864_864_423_359_769_1,
    0.741_531_185_599_394_4,
    0.586_087_235_467_691_1,
    0.405_845_151_377_397_2,
    0.207_784_955_007_898_5,
    0.0,
];
/// Kronrod weights for `XK`.
const WK: [f64; 8] = [
    0.022_935_322_010_529_22,
    0.063_092_092_629_978_55,
    0.104_790_010_322_250_2,
    0.140_653_259_715_525_9,
    0.169_004_726_639_267_9,
    0.190_350_578_064_785_4,
    0.204_432_940_075_298_9,
    0.209_482_141_084_727_8,
];
/// Gauss weights for the nodes XK[1], XK[3], XK[5] and the centre.
const WG: [f64; 4] = [
    0.129_484_966_168_869_7,
    0.279_705_391_489_276_7,
    0.381_830_050_505_118_9,
    0.417_959_183_673_469_4,
];

/// One 15-point Kronrod estimate and its difference from the embedded 7-point Gauss rule.
fn kronrod(f: &mut impl FnMut(f64) -> DVec3, a: f64, b: f64) -> (DVec3, f64) {
    let c = 0.5 * (a + b);
    let h = 0.5 * (b - a);
    let fc = f(c);
    let mut k = fc * WK[7];
    let mut g = fc * WG[3];
    for i in 0..7 {
        let pair = f(c - h * XK[i]) + f(c + h * XK[i]);
        k += pair * WK[i];
        if i % 2 == 1 {
            g += pair * WG[i / 2];
        }
    }
    ((k * h), ((k - g) * h).abs().max_element())
}

/// Integral of `f` over [a, b] to an absolute error of about `tol` per channel: globally
/// adaptive (QUADPACK's QAG strategy), always bisecting the piece whose Gauss and Kronrod
/// estimates disagree most, until the summed disagreement is below `tol`, below rounding
/// (1e-15 of the value) or `MAX_PIECES` pieces are in use.
pub fn integrate(mut f: impl FnMut(f64) -> DVec3, a: f64, b: f64, tol: f64) -> DVec3 {
    if a == b {
        return DVec3::ZERO;
    }
    let (v, e) = kronrod(&mut f, a, b);
    let mut pieces = vec![(a, b, v, e)];
    loop {
        let total: DVec3 = pieces.iter().map(|p| p.2).sum();
        let error: f64 = pieces.iter().map(|p| p.3).sum();
        if error <= tol || error <= 1e-15 * total.abs().max_element() || pieces.len() >= MAX_PIECES
        {
            return total;
        }
        let worst = (0..pieces.len())
            .max_by(|&i, &j| pieces[i].3.total_cmp(&pieces[j].3))
            .unwrap_or(0);
        let (lo, hi, _, _) = pieces.swap_remove(worst);
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            // The piece cannot be split further in f64: accept it as it is.
            let (v, _) = kronrod(&mut f, lo, hi);
            pieces.push((lo, hi, v, 0.0));
            continue;
        }
        let (v0, e0) = kronrod(&mut f, lo, mid);
        let (v1, e1) = kronrod(&mut f, mid, hi);
        pieces.push((lo, mid, v0, e0));
        pieces.push((mid, hi, v1, e1));
    }
}

/// Integral of `f` over consecutive pieces between sorted `breaks` (e.g. visibility jumps).
pub fn integrate_pieces(mut f: impl FnMut(f64) -> DVec3, breaks: &[f64], tol: f64) -> DVec3 {
    let pieces = breaks.len().saturating_sub(1).max(1) as f64;
    breaks
        .windows(2)
        .map(|w| integrate(&mut f, w[0], w[1], tol / pieces))
        .sum()
}

/// Most pieces one integral is split into (QUADPACK's default limit is 50; the sharp
/// forward peaks of Henyey-Greenstein phases need more).
const MAX_PIECES: usize = 2000;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn polynomials_up_to_degree_22_are_exact_in_one_panel() {
        let v = integrate(|x| DVec3::splat(x.powi(22)), 0.0, 1.0, 1.0);
        assert!((v.x - 1.0 / 23.0).abs() < 1e-15, "{}", v.x);
    }

    #[test]
    fn a_sharp_peak_converges() {
        // Lorentzian of width 1e-4: integral over [-1, 1] is 2 atan(1e4).
        let w = 1e-4;
        let v = integrate(|x| DVec3::splat(w / (x * x + w * w)), -1.0, 1.0, 1e-10);
        assert!((v.x - 2.0 * (1.0 / w).atan()).abs() < 1e-9, "{}", v.x);
    }

    #[test]
    fn pieces_integrate_a_step_exactly() {
        let step = |x: f64| DVec3::splat(if x < 0.3 { 1.0 } else { 0.0 });
        let v = integrate_pieces(step, &[0.0, 0.3, 1.0], 1e-12);
        assert!((v.x - 0.3).abs() < 1e-14, "{}", v.x);
    }
}
