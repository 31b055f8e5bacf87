//! Gauss-Legendre rules on [0, 1], with the matrix that integrates their interpolant from 0 to each node.

use std::f64::consts::PI;
use std::sync::OnceLock;

/// The most nodes a rule may have.
pub(super) const MAX_NODES: usize = 16;

/// An n-point Gauss-Legendre rule on [0, 1].
#[derive(Debug, Clone)]
pub(super) struct GaussLegendre {
    /// The nodes, ascending, inside (0, 1).
    pub nodes: Vec<f64>,
    /// Their weights, summing to 1.
    pub weights: Vec<f64>,
    /// Row-major n x n: entry (i, j) is the integral from 0 to `nodes[i]` of the Lagrange basis
    /// polynomial of node j, so that sum_j cumulative(i, j) f(x_j) integrates f from 0 to x_i
    /// with the accuracy of its degree n - 1 interpolant.
    pub cumulative: Vec<f64>,
}

/// P_n(z) and P_n'(z) by the three-term recurrence.
fn legendre(n: usize, z: f64) -> (f64, f64) {
    let (mut p0, mut p1) = (1.0, z);
    for k in 2..=n {
        let k = k as f64;
        let p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
    }
    if n == 0 {
        return (1.0, 0.0);
    }
    let n = n as f64;
    (p1, n * (z * p1 - p0) / (z * z - 1.0))
}

impl GaussLegendre {
    /// The rule with `n` nodes (1 to [`MAX_NODES`]): Newton's method on P_n from the
    /// asymptotic guesses cos(pi (i + 3/4) / (n + 1/2)).
    pub fn new(n: usize) -> GaussLegendre {
        assert!(
            (1..=MAX_NODES).contains(&n),
            "1 to {MAX_NODES} nodes, not {n}"
        );
        let mut nodes = vec![0.0; n];
        let mut weights = vec![0.0; n];
        for i in 0..n {
            let mut z = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            for _ in 0..64 {
                let (p, dp) = legendre(n, z);
                let dz = p / dp;
                z -= dz;
                if dz.abs() <= 1e-16 {
                    break;
                }
            }
            let (_, dp) = legendre(n, z);
            // The guesses run from the largest root down; store ascending on [0, 1].
            nodes[n - 1 - i] = 0.5 * (1.0 + z);
            weights[n - 1 - i] = 1.0 / ((1.0 - z) * (1.0 + z) * dp * dp);
        }
        let basis = |j: usize, s: f64| -> f64 {
            let mut l = 1.0;
            for (m, &xm) in nodes.iter().enumerate() {
                if m != j {
                    l *= (s - xm) / (nodes[j] - xm);
                }
            }
            l
        };
        // Each basis polynomial has degree n - 1, which the rule itself, scaled onto
        // [0, x_i], integrates exactly.
        let mut cumulative = vec![0.0; n * n];
        for i in 0..n {
            for j in 0..n {
                cumulative[i * n + j] = (0..n)
                    .map(|k| nodes[i] * weights[k] * basis(j, nodes[i] * nodes[k]))
                    .sum();
            }
        }
        GaussLegendre {
            nodes,
            weights,
            cumulative,
        }
    }

    /// The number of nodes.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }
}

/// The shared rule with `n` nodes, built on first use.
pub(super) fn rule(n: usize) -> &'static GaussLegendre {
    static RULES: [OnceLock<GaussLegendre>; MAX_NODES + 1] =
        [const { OnceLock::new() }; MAX_NODES + 1];
    assert!(
        (1..=MAX_NODES).contains(&n),
        "1 to {MAX_NODES} nodes, not {n}"
    );
    RULES[n].get_or_init(|| GaussLegendre::new(n))
}

/// Composite quadrature: calls `f(x, weight)` at `gl`'s nodes on each interval between
/// consecutive `cuts`.
pub(super) fn for_each_node(cuts: &[f64], gl: &GaussLegendre, mut f: impl FnMut(f64, f64)) {
    for pair in cuts.windows(2) {
        let (a, len) = (pair[0], pair[1] - pair[0]);
        for (x, w) in gl.nodes.iter().zip(&gl.weights) {
            f(a + len * x, len * w);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rules_integrate_polynomials_of_degree_2n_minus_1_exactly() {
        for n in 1..=MAX_NODES {
            let gl = rule(n);
            for degree in 0..2 * n {
                let sum: f64 = gl
                    .nodes
                    .iter()
                    .zip(&gl.weights)
                    .map(|(x, w)| w * x.powi(degree as i32))
                    .sum();
                let exact = 1.0 / (degree as f64 + 1.0);
                assert!(
                    (sum - exact).abs() < 1e-14,
                    "n {n} degree {degree}: {sum} vs {exact}"
                );
            }
        }
    }

    #[test]
    fn cumulative_matrix_integrates_polynomials_of_degree_n_minus_1_to_each_node() {
        for n in 1..=MAX_NODES {
            let gl = rule(n);
            for degree in 0..n {
                for i in 0..n {
                    let sum: f64 = (0..n)
                        .map(|j| gl.cumulative[i * n + j] * gl.nodes[j].powi(degree as i32))
                        .sum();
                    let exact = gl.nodes[i].powi(degree as i32 + 1) / (degree as f64 + 1.0);
                    assert!(
                        (sum - exact).abs() < 1e-12,
                        "n {n} degree {degree} node {i}"
                    );
                }
            }
        }
    }
}
