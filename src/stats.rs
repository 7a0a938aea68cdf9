//! Random numbers and the normal distribution, kept in the crate so that a
//! seed gives the same numbers on every build.

/// xoshiro256** (Blackman & Vigna, 2018), seeded through SplitMix64 as its
/// authors recommend.
#[derive(Debug, Clone)]
pub struct Rng {
    s: [u64; 4],
}

impl Rng {
    /// The generator for `seed` (the four state words from SplitMix64).
    pub fn new(seed: u64) -> Self {
        let mut x = seed;
        let mut next = || {
            x = x.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = x;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^ (z >> 31)
        };
        Rng {
            s: [next(), next(), next(), next()],
        }
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        let result = self.s[1].wrapping_mul(5).rotate_left(7).wrapping_mul(9);
        let t = self.s[1] << 17;
        self.s[2] ^= self.s[0];
        self.s[3] ^= self.s[1];
        self.s[1] ^= self.s[2];
        self.s[0] ^= self.s[3];
        self.s[2] ^= t;
        self.s[3] = self.s[3].rotate_left(45);
        result
    }

    /// Uniform in (0, 1): 53 random bits, never exactly 0.
    pub fn uniform(&mut self) -> f64 {
        ((self.next_u64() >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }

    /// A pair of independent standard normal deviates (Box–Muller).
    pub fn normal_pair(&mut self) -> (f64, f64) {
        let r = (-2.0 * self.uniform().ln()).sqrt();
        let (s, c) = (std::f64::consts::TAU * self.uniform()).sin_cos();
        (r * c, r * s)
    }
}

/// Standard normal CDF `Φ(x) = erfc(−x/√2)/2`.
pub fn normal_cdf(x: f64) -> f64 {
    0.5 * libm::erfc(-x / std::f64::consts::SQRT_2)
}

/// Standard normal density.
pub fn normal_pdf(x: f64) -> f64 {
    (-0.5 * x * x).exp() / (std::f64::consts::TAU).sqrt()
}

/// `P(X ≥ 0, Y ≥ 0)` for jointly normal `X = a + u·z`, `Y = b + v·z`,
/// `z ~ N(0, I)`: the probability that both of two linearised constraints
/// hold. Computed as `∫ φ(t) P(Y ≥ 0 | X = a + |u| t) dt` over `X ≥ 0` by
/// composite Simpson's rule over ±8.5 standard deviations,
/// exact in the limits `|ρ| = 1` and `u = 0` or `v = 0`.
pub fn both_nonnegative(a: f64, u: &[f64], b: f64, v: &[f64]) -> f64 {
    let su = u.iter().map(|x| x * x).sum::<f64>().sqrt();
    let sv = v.iter().map(|x| x * x).sum::<f64>().sqrt();
    let step = |x: f64| if x >= 0.0 { 1.0 } else { 0.0 };
    match (su > 0.0, sv > 0.0) {
        (false, false) => return step(a) * step(b),
        (false, true) => return step(a) * normal_cdf(b / sv),
        (true, false) => return step(b) * normal_cdf(a / su),
        _ => {}
    }
    let rho = (u.iter().zip(v).map(|(x, y)| x * y).sum::<f64>() / (su * sv)).clamp(-1.0, 1.0);
    let (ha, hb) = (a / su, b / sv);
    let rest = (1.0 - rho * rho).sqrt();
    if rest < 1e-9 {
        // Y is a multiple of X: both ≥ 0 is an interval of the one deviate.
        return if rho > 0.0 {
            normal_cdf(ha.min(hb))
        } else {
            (normal_cdf(ha) + normal_cdf(hb) - 1.0).max(0.0)
        };
    }
    // X ≥ 0 ⇔ t ≥ −ha, with t the standardised X; given t, Y's standardised
    // value is ρ t + √(1−ρ²) w, w ~ N(0, 1).
    let lo = (-ha).max(-8.5);
    let hi = 8.5;
    if lo >= hi {
        return 0.0;
    }
    let f = |t: f64| normal_pdf(t) * normal_cdf((hb + rho * t) / rest);
    // The conditional factor steps from 0 to 1 over a width ~ √(1−ρ²)/|ρ|
    // around t* = −hb/ρ: give that stretch panels of its own.
    let mut cuts = vec![lo, hi];
    if rho.abs() > 1e-12 {
        let centre = -hb / rho;
        let w = 8.0 * rest / rho.abs();
        cuts.extend(
            [centre - w, centre + w]
                .into_iter()
                .filter(|c| *c > lo && *c < hi),
        );
    }
    cuts.sort_by(f64::total_cmp);
    let total: f64 = cuts.windows(2).map(|p| gauss(&f, p[0], p[1])).sum();
    total.clamp(0.0, 1.0)
}

/// Gauss–Legendre points per piece of [`both_nonnegative`]'s integral. Each
/// piece is at most 17 standard deviations wide and the conditional factor's
/// step has a piece of its own, so the integrand is smooth on the scale of
/// the piece; 32 points (exact for degree 63) agree with a 20000-panel
/// Simpson rule to within that rule's own rounding (5e-14) on the test
/// cases (`gauss_matches_fine_simpson`); the 200-panel Simpson rule used
/// before erred by up to about 1e-8.
const GAUSS_POINTS: usize = 32;

/// The `n`-point Gauss–Legendre nodes and weights on `[−1, 1]`: each node by
/// Newton's method on the Legendre polynomial `P_n` (three-term recurrence)
/// from the Chebyshev-like guess `cos(π (k − ¼) / (n + ½))`, weight
/// `2 / ((1 − x²) P_n'(x)²)` (Numerical Recipes, `gauleg`).
fn gauss_legendre(n: usize) -> (Vec<f64>, Vec<f64>) {
    let mut x = vec![0.0; n];
    let mut w = vec![0.0; n];
    let m = n.div_ceil(2);
    for k in 0..m {
        let mut z = (std::f64::consts::PI * (k as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 1.0;
        for _ in 0..100 {
            let (mut p1, mut p2) = (1.0, 0.0);
            for j in 0..n {
                let p3 = p2;
                p2 = p1;
                p1 = ((2 * j + 1) as f64 * z * p2 - j as f64 * p3) / (j + 1) as f64;
            }
            // P_n(z) = p1, P_{n−1}(z) = p2.
            dp = n as f64 * (z * p1 - p2) / (z * z - 1.0);
            let dz = p1 / dp;
            z -= dz;
            if dz.abs() < 1e-16 {
                break;
            }
        }
        x[k] = -z;
        x[n - 1 - k] = z;
        w[k] = 2.0 / ((1.0 - z * z) * dp * dp);
        w[n - 1 - k] = w[k];
    }
    (x, w)
}

/// `∫ f` over `[lo, hi]` by the [`GAUSS_POINTS`]-point Gauss–Legendre rule.
fn gauss(f: &impl Fn(f64) -> f64, lo: f64, hi: f64) -> f64 {
    static RULE: std::sync::OnceLock<(Vec<f64>, Vec<f64>)> = std::sync::OnceLock::new();
    let (x, w) = RULE.get_or_init(|| gauss_legendre(GAUSS_POINTS));
    let (c, h) = (0.5 * (hi + lo), 0.5 * (hi - lo));
    h * x
        .iter()
        .zip(w)
        .map(|(xi, wi)| wi * f(c + h * xi))
        .sum::<f64>()
}

/// Composite Simpson's rule with `n` (even) panels.
#[cfg(test)]
fn simpson(f: &impl Fn(f64) -> f64, lo: f64, hi: f64, n: usize) -> f64 {
    let h = (hi - lo) / n as f64;
    let mut sum = f(lo) + f(hi);
    for k in 1..n {
        sum += if k % 2 == 1 { 4.0 } else { 2.0 } * f(lo + h * k as f64);
    }
    sum * h / 3.0
}

/// Wilson score interval at 95 % for `k` successes in `n` trials
/// (`k ≤ n`; a larger `k` is read as `n`).
pub fn wilson_95(k: u64, n: u64) -> [f64; 2] {
    let k = k.min(n);
    if n == 0 {
        return [0.0, 1.0];
    }
    let z = 1.959_963_984_540_054;
    let all = k == n;
    let n = n as f64;
    let p = k as f64 / n;
    let denom = 1.0 + z * z / n;
    let centre = (p + z * z / (2.0 * n)) / denom;
    let half = z * (p * (1.0 - p) / n + z * z / (4.0 * n * n)).sqrt() / denom;
    // At k = 0 the lower end is exactly 0 (centre = half), at k = n the
    // upper exactly 1; rounding left 3.5e-18 for 0 of 100.
    let lo = if k == 0 {
        0.0
    } else {
        (centre - half).max(0.0)
    };
    let hi = if all { 1.0 } else { (centre + half).min(1.0) };
    [lo, hi]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wilson_ends_are_exact_at_none_and_all() {
        // 0 of 100 stuck: the interval starts at 0 exactly (it printed
        // 3.469446951953614e-18); all 100: it ends at 1 exactly.
        for n in [1u64, 7, 100, 100_000] {
            assert_eq!(wilson_95(0, n)[0], 0.0);
            assert_eq!(wilson_95(n, n)[1], 1.0);
        }
        // Interior counts against an independent implementation:
        // statsmodels 0.15.0, proportion_confint(50, 100, alpha=0.05,
        // method="wilson") = (0.4038315303659956, 0.5961684696340044)
        // (run 2026-12-22); 1e-12 allows for a different order of rounding.
        // (Its 0 of 100 gives a lower end of exactly 0.0 too.)
        let [lo, hi] = wilson_95(50, 100);
        approx::assert_abs_diff_eq!(lo, 0.403_831_530_365_995_6, epsilon = 1e-12);
        approx::assert_abs_diff_eq!(hi, 0.596_168_469_634_004_4, epsilon = 1e-12);
    }

    #[test]
    fn normal_cdf_reference_values() {
        // Φ(1.959963984540054) = 0.975 (definition of the 95 % quantile);
        // Φ(−1) = 0.15865525393145707 (Abramowitz & Stegun, table 26.1).
        approx::assert_abs_diff_eq!(normal_cdf(1.959_963_984_540_054), 0.975, epsilon = 1e-15);
        approx::assert_abs_diff_eq!(normal_cdf(-1.0), 0.158_655_253_931_457_07, epsilon = 1e-15);
    }

    /// The Gauss–Legendre rule: exact on polynomials up to degree 63
    /// (checked on t^62 over [0, 1], whose integral is 1/63, to 1e-15), and
    /// [`both_nonnegative`]'s pieces integrated by it agree with a
    /// 20000-panel Simpson rule over correlations from −1 + 1e-8 to 1 − 1e-8
    /// and limits ±6 σ, to 5e-14: the reference's truncation error is below
    /// 1e-15 at that step, but its 20000-term sums carry rounding of order
    /// 1e-14 (seen: 1.8e-14 at the largest probabilities).
    #[test]
    fn gauss_matches_fine_simpson() {
        let (x, w) = gauss_legendre(GAUSS_POINTS);
        approx::assert_abs_diff_eq!(w.iter().sum::<f64>(), 2.0, epsilon = 1e-14);
        let poly = gauss(&|t: f64| t.powi(62), 0.0, 1.0);
        approx::assert_relative_eq!(poly, 1.0 / 63.0, max_relative = 1e-13);
        assert!(x.windows(2).all(|p| p[0] < p[1]), "nodes in order");
        let mut cases = 0;
        for rho in [
            -1.0 + 1e-8,
            -0.999,
            -0.9,
            -0.5,
            0.0,
            0.3,
            0.8,
            0.99,
            1.0 - 1e-8f64,
        ] {
            for (ha, hb) in [
                (0.0, 0.0),
                (1.5, -0.7),
                (-2.0, 3.0),
                (6.0, 6.0),
                (-6.0, 0.5),
            ] {
                let rest: f64 = (1.0 - rho * rho).sqrt();
                let u = [1.0, 0.0];
                let v = [rho, rest];
                let p = both_nonnegative(ha, &u, hb, &v);
                // The same integral, same pieces, by Simpson on 20000 panels.
                let f = |t: f64| normal_pdf(t) * normal_cdf((hb + rho * t) / rest);
                let (lo, hi) = ((-ha).max(-8.5), 8.5);
                let mut cuts = vec![lo, hi];
                let centre = -hb / rho;
                let wdt = 8.0 * rest / rho.abs();
                if rho != 0.0 {
                    cuts.extend(
                        [centre - wdt, centre + wdt]
                            .into_iter()
                            .filter(|c| *c > lo && *c < hi),
                    );
                }
                cuts.sort_by(f64::total_cmp);
                let fine: f64 = cuts
                    .windows(2)
                    .map(|q| simpson(&f, q[0], q[1], 20_000))
                    .sum();
                approx::assert_abs_diff_eq!(p, fine.clamp(0.0, 1.0), epsilon = 5e-14);
                cases += 1;
            }
        }
        assert_eq!(cases, 45);
    }

    #[test]
    fn both_nonnegative_matches_independent_and_opposite_cases() {
        // Independent: the product of the two marginals (Gauss–Legendre
        // pieces: to rounding).
        let p = both_nonnegative(0.5, &[1.0, 0.0], -0.3, &[0.0, 2.0]);
        approx::assert_abs_diff_eq!(p, normal_cdf(0.5) * normal_cdf(-0.15), epsilon = 1e-14);
        // Opposite: X = 1 + z, Y = 1 − z: P(−1 ≤ z ≤ 1) = 2Φ(1) − 1.
        let p = both_nonnegative(1.0, &[1.0], 1.0, &[-1.0]);
        approx::assert_abs_diff_eq!(p, 2.0 * normal_cdf(1.0) - 1.0, epsilon = 1e-12);
        // Nearly opposite (ρ = −1 + 5e-9): continuous with the limit; the
        // difference is O(1e-4) in Y's spread, so 1e-5 bounds it.
        let p = both_nonnegative(1.0, &[1.0, 0.0], 1.0, &[-1.0, 1e-4]);
        approx::assert_abs_diff_eq!(p, 2.0 * normal_cdf(1.0) - 1.0, epsilon = 1e-5);
    }

    #[test]
    fn same_seed_same_numbers() {
        let mut a = Rng::new(1);
        let mut b = Rng::new(1);
        for _ in 0..100 {
            assert_eq!(a.next_u64(), b.next_u64());
        }
        // Sample mean of 1e5 normals: within 5 standard errors (5/√1e5 ≈ 0.016) of 0.
        let mut r = Rng::new(7);
        let m: f64 = (0..50_000)
            .map(|_| {
                let (x, y) = r.normal_pair();
                x + y
            })
            .sum::<f64>()
            / 1e5;
        assert!(m.abs() < 0.016, "{m}");
    }
}
