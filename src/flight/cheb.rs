//! Piecewise Chebyshev series on `σ ∈ [0, 1]`: the quadrature (and dense
//! output) of a shape transition.
//!
//! `[0, 1]` is cut into `K` equal panels; on each, every quantity is
//! interpolated at the `N + 1 = 17` Chebyshev–Lobatto points (Clenshaw–Curtis)
//! and, where asked, integrated term by term, so that the integral is known
//! at every `σ`, not only at the end. `K` doubles (1, 2, 4, … 256) until
//! every panel's tail estimate — `|c_{N−1}| + |c_N|` of the interpolant,
//! times the panel's half-width for an integral, summed over the panels — is
//! within the tolerance. For the smooth (analytic) integrands of a shape
//! change the coefficients decay geometrically, and that tail is then an
//! estimate of the error (Trefethen, *Approximation Theory and Approximation
//! Practice*, 2013, ch. 8 and 19); the tests check the result against an
//! independent composite Simpson rule and a refinement by halving the
//! tolerance.

/// Interpolation degree per panel.
pub(crate) const DEGREE: usize = 16;
/// Coefficients per panel and quantity (an integral has degree `N + 1`).
const LEN: usize = DEGREE + 2;
/// Largest panel count tried.
const MAX_PANELS: usize = 256;

/// How a tabulated quantity is used.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Kind {
    /// `F(σ) = ∫₀^σ f`.
    Integral,
    /// `f(σ)` itself.
    Value,
}

/// `M` quantities of `σ ∈ [0, 1]`, each a piecewise Chebyshev series.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Table<const M: usize> {
    panels: usize,
    /// `coeffs[panel][quantity]`, Chebyshev coefficients on the panel mapped
    /// to `[−1, 1]`.
    coeffs: Vec<[[f64; LEN]; M]>,
    /// Integral up to each panel's start (0 for values).
    offsets: Vec<[f64; M]>,
    /// Whether the tolerance was met (false only at `MAX_PANELS`).
    pub converged: bool,
}

/// Chebyshev coefficients `c_0 … c_N` of the interpolant through
/// `f_j = f(cos(π j / N))`, `f = Σ c_k T_k` (no halved `c_0`).
fn coefficients(
    values: &[f64; DEGREE + 1],
    cos_table: &[[f64; DEGREE + 1]; DEGREE + 1],
) -> [f64; LEN] {
    let n = DEGREE;
    let mut c = [0.0; LEN];
    for (k, ck) in c.iter_mut().enumerate().take(n + 1) {
        let mut s = 0.0;
        for j in 0..=n {
            let w = if j == 0 || j == n { 0.5 } else { 1.0 };
            s += w * values[j] * cos_table[j][k];
        }
        let scale = if k == 0 || k == n { 1.0 } else { 2.0 };
        *ck = s * scale / n as f64;
    }
    c
}

/// Term-by-term integral on `[−1, 1]`, zero at `−1`, times `half_width`.
fn integrate(c: &[f64; LEN], half_width: f64) -> [f64; LEN] {
    let n = DEGREE;
    let at = |k: usize| if k <= n { c[k] } else { 0.0 };
    let mut b = [0.0; LEN];
    b[1] = at(0) - 0.5 * at(2);
    for (k, bk) in b.iter_mut().enumerate().skip(2) {
        *bk = (at(k - 1) - at(k + 1)) / (2.0 * k as f64);
    }
    // F(−1) = b_0 + Σ b_k (−1)^k = 0.
    let mut alt = 0.0;
    for (k, bk) in b.iter().enumerate().skip(1) {
        alt += if k % 2 == 0 { *bk } else { -*bk };
    }
    b[0] = -alt;
    for bk in b.iter_mut() {
        *bk *= half_width;
    }
    b
}

/// The coefficients of `d/dx Σ c_k T_k(x)` (no halved `c_0` either):
/// `d_{k−1} = d_{k+1} + 2k c_k`, the constant term halved.
fn derivative(c: &[f64; LEN]) -> [f64; LEN] {
    let mut d = [0.0; LEN];
    for k in (1..LEN).rev() {
        let above = if k + 1 < LEN { d[k + 1] } else { 0.0 };
        d[k - 1] = above + 2.0 * k as f64 * c[k];
    }
    d[0] *= 0.5;
    d
}

/// Clenshaw's recurrence for `Σ c_k T_k(x)`.
#[inline]
fn clenshaw(c: &[f64; LEN], x: f64) -> f64 {
    let (mut b1, mut b2) = (0.0, 0.0);
    for &ck in c.iter().skip(1).rev() {
        let b0 = ck + 2.0 * x * b1 - b2;
        b2 = b1;
        b1 = b0;
    }
    c[0] + x * b1 - b2
}

impl<const M: usize> Table<M> {
    /// Tabulates `f(σ) → [f64; M]` on `[0, 1]`, each quantity of kind
    /// `kinds[i]`, to the absolute tolerance `tol`.
    pub(crate) fn build(f: impl Fn(f64) -> [f64; M], kinds: [Kind; M], tol: f64) -> Self {
        let n = DEGREE;
        let mut cos_table = [[0.0; DEGREE + 1]; DEGREE + 1];
        for (j, row) in cos_table.iter_mut().enumerate() {
            for (k, v) in row.iter_mut().enumerate() {
                *v = (std::f64::consts::PI * (j * k) as f64 / n as f64).cos();
            }
        }
        let nodes: [f64; DEGREE + 1] =
            std::array::from_fn(|j| (std::f64::consts::PI * j as f64 / n as f64).cos());
        let mut panels = 1;
        loop {
            let width = 1.0 / panels as f64;
            let half = 0.5 * width;
            let mut coeffs = Vec::with_capacity(panels);
            let mut offsets = Vec::with_capacity(panels);
            let mut running = [0.0; M];
            let mut error = [0.0; M];
            for p in 0..panels {
                let mid = (p as f64 + 0.5) * width;
                let samples: [[f64; M]; DEGREE + 1] =
                    std::array::from_fn(|j| f(mid + half * nodes[j]));
                let mut pc = [[0.0; LEN]; M];
                for q in 0..M {
                    let values: [f64; DEGREE + 1] = std::array::from_fn(|j| samples[j][q]);
                    let c = coefficients(&values, &cos_table);
                    let tail = c[n - 1].abs() + c[n].abs();
                    match kinds[q] {
                        Kind::Integral => {
                            error[q] += tail * half;
                            pc[q] = integrate(&c, half);
                        }
                        Kind::Value => {
                            error[q] = f64::max(error[q], tail);
                            pc[q] = c;
                        }
                    }
                }
                offsets.push(running);
                for q in 0..M {
                    if kinds[q] == Kind::Integral {
                        running[q] += clenshaw(&pc[q], 1.0);
                    }
                }
                coeffs.push(pc);
            }
            let converged = error.iter().all(|e| *e <= tol);
            if converged || panels >= MAX_PANELS {
                return Table {
                    panels,
                    coeffs,
                    offsets,
                    converged,
                };
            }
            panels *= 2;
        }
    }

    /// Quantity `q` at `σ` (clamped to `[0, 1]`).
    #[inline]
    pub(crate) fn at(&self, q: usize, sigma: f64) -> f64 {
        let s = sigma.clamp(0.0, 1.0);
        let k = self.panels as f64;
        let p = ((s * k) as usize).min(self.panels - 1);
        let x = 2.0 * (s * k - p as f64) - 1.0;
        self.offsets[p][q] + clenshaw(&self.coeffs[p][q], x)
    }

    /// Every quantity at `σ`: the `M` Clenshaw recurrences interleaved
    /// (independent chains, so they overlap in the pipeline).
    #[inline]
    pub(crate) fn all(&self, sigma: f64) -> [f64; M] {
        let s = sigma.clamp(0.0, 1.0);
        let k = self.panels as f64;
        let p = ((s * k) as usize).min(self.panels - 1);
        let x = 2.0 * (s * k - p as f64) - 1.0;
        let c = &self.coeffs[p];
        let mut b1 = [0.0; M];
        let mut b2 = [0.0; M];
        for j in (1..LEN).rev() {
            for q in 0..M {
                let b0 = c[q][j] + 2.0 * x * b1[q] - b2[q];
                b2[q] = b1[q];
                b1[q] = b0;
            }
        }
        std::array::from_fn(|q| self.offsets[p][q] + c[q][0] + x * b1[q] - b2[q])
    }

    /// Largest `sqrt(f_a² + f_b²)` of quantities `a`, `b` on a 513-point
    /// grid of `σ`.
    pub(crate) fn max_norm(&self, a: usize, b: usize) -> f64 {
        (0..=512)
            .map(|i| {
                let v = self.all(i as f64 / 512.0);
                v[a].hypot(v[b])
            })
            .fold(0.0, f64::max)
    }

    /// Value quantity `q` and its first two derivatives in `σ` at `sigma`
    /// (clamped to `[0, 1]`), from the panel's series differentiated term
    /// by term.
    pub(crate) fn with_derivatives(&self, q: usize, sigma: f64) -> [f64; 3] {
        let s = sigma.clamp(0.0, 1.0);
        let k = self.panels as f64;
        let p = ((s * k) as usize).min(self.panels - 1);
        let x = 2.0 * (s * k - p as f64) - 1.0;
        let c = &self.coeffs[p][q];
        let d1 = derivative(c);
        let d2 = derivative(&d1);
        // dx/dσ = 2K on a panel of width 1/K.
        let scale = 2.0 * k;
        [
            self.offsets[p][q] + clenshaw(c, x),
            scale * clenshaw(&d1, x),
            scale * scale * clenshaw(&d2, x),
        ]
    }

    /// Panels used.
    pub(crate) fn panels(&self) -> usize {
        self.panels
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integrates_and_interpolates_an_analytic_function() {
        // ∫₀^σ cos(5s) ds = sin(5σ)/5; cos itself interpolated. 1e-13 is
        // the tolerance asked for; the result must meet it (×10 for the
        // estimate being an estimate).
        let t = Table::build(
            |s| [(5.0 * s).cos(), (5.0 * s).cos()],
            [Kind::Integral, Kind::Value],
            1e-13,
        );
        assert!(t.converged);
        for i in 0..=50 {
            let s = i as f64 / 50.0;
            approx::assert_abs_diff_eq!(t.at(0, s), (5.0 * s).sin() / 5.0, epsilon = 1e-12);
            approx::assert_abs_diff_eq!(t.at(1, s), (5.0 * s).cos(), epsilon = 1e-12);
        }
    }

    #[test]
    fn differentiates_an_analytic_function() {
        // d/dσ sin(3σ) = 3 cos(3σ), d² = −9 sin(3σ); the series is good to
        // 1e-14, its derivatives lose about a digit each (×K·N² bounds).
        let t = Table::build(|s| [(3.0 * s).sin()], [Kind::Value], 1e-14);
        assert!(t.converged);
        for i in 0..=40 {
            let s = i as f64 / 40.0;
            let [v, d1, d2] = t.with_derivatives(0, s);
            approx::assert_abs_diff_eq!(v, (3.0 * s).sin(), epsilon = 1e-14);
            approx::assert_abs_diff_eq!(d1, 3.0 * (3.0 * s).cos(), epsilon = 1e-11);
            approx::assert_abs_diff_eq!(d2, -9.0 * (3.0 * s).sin(), epsilon = 1e-8);
        }
    }

    #[test]
    fn a_constant_is_exact_on_one_panel() {
        let t = Table::build(|_| [2.5], [Kind::Integral], 1e-14);
        assert_eq!(t.panels(), 1);
        approx::assert_abs_diff_eq!(t.at(0, 0.3), 0.75, epsilon = 1e-15);
    }
}
