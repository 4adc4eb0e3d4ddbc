//! Medians and the one-sided Mann–Whitney U test.

/// Median (mean of the two middle values for an even count). Panics on an empty slice.
pub fn median(v: &[f64]) -> f64 {
    assert!(!v.is_empty(), "median of nothing");
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    let n = s.len();
    if n % 2 == 1 {
        s[n / 2]
    } else {
        0.5 * (s[n / 2 - 1] + s[n / 2])
    }
}

/// Quantile `q` in `[0, 1]` by linear interpolation between order statistics (the "type 7"
/// definition: `q = 0` the minimum, `q = 1` the maximum). Panics on an empty slice.
pub fn quantile(v: &[f64], q: f64) -> f64 {
    assert!(!v.is_empty(), "quantile of nothing");
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    let h = (s.len() - 1) as f64 * q.clamp(0.0, 1.0);
    let (k, frac) = (h.floor() as usize, h - h.floor());
    if k + 1 < s.len() {
        s[k] + frac * (s[k + 1] - s[k])
    } else {
        s[k]
    }
}

/// Arithmetic mean. Panics on an empty slice.
pub fn mean(v: &[f64]) -> f64 {
    assert!(!v.is_empty(), "mean of nothing");
    v.iter().sum::<f64>() / v.len() as f64
}

/// The result of a one-sided Mann–Whitney U test of "x tends to be smaller than y".
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MannWhitney {
    /// U of x: the number of pairs with x > y, ties counted ½.
    pub u: f64,
    /// P(U <= u) under the null hypothesis (same distribution).
    pub p_less: f64,
    /// Exact distribution (no ties) rather than the normal approximation.
    pub exact: bool,
}

/// Midranks (1-based) of the pooled sample and the tie-correction sum Σ(t³ − t).
fn midranks(pooled: &[f64]) -> (Vec<f64>, f64) {
    let n = pooled.len();
    let mut idx: Vec<usize> = (0..n).collect();
    idx.sort_by(|&a, &b| pooled[a].total_cmp(&pooled[b]).then(a.cmp(&b)));
    let mut ranks = vec![0.0; n];
    let mut ties = 0.0;
    let mut i = 0;
    while i < n {
        let mut j = i + 1;
        while j < n && pooled[idx[j]] == pooled[idx[i]] {
            j += 1;
        }
        let r = 0.5 * ((i + 1) + j) as f64;
        for &k in &idx[i..j] {
            ranks[k] = r;
        }
        let t = (j - i) as f64;
        ties += t * t * t - t;
        i = j;
    }
    (ranks, ties)
}

/// `P(U <= u)` for sample sizes `n1`, `n2` without ties, by counting arrangements.
fn exact_cdf(n1: usize, n2: usize, u: usize) -> f64 {
    // c[i][j][k]: arrangements of i x's and j y's with k pairs x > y; the largest element is
    // either an x (above all j y's) or a y.
    let umax = n1 * n2;
    let idx = |i: usize, j: usize| (i * (n2 + 1) + j) * (umax + 1);
    let mut c = vec![0.0f64; (n1 + 1) * (n2 + 1) * (umax + 1)];
    for i in 0..=n1 {
        for j in 0..=n2 {
            if i == 0 || j == 0 {
                c[idx(i, j)] = 1.0;
                continue;
            }
            for k in 0..=i * j {
                let from_x = if k >= j {
                    c[idx(i - 1, j) + k - j]
                } else {
                    0.0
                };
                let from_y = c[idx(i, j - 1) + k];
                c[idx(i, j) + k] = from_x + from_y;
            }
        }
    }
    let row = &c[idx(n1, n2)..idx(n1, n2) + umax + 1];
    let total: f64 = row.iter().sum();
    row[..=u.min(umax)].iter().sum::<f64>() / total
}

/// Standard normal CDF.
pub fn normal_cdf(z: f64) -> f64 {
    0.5 * libm::erfc(-z / std::f64::consts::SQRT_2)
}

/// One-sided Mann–Whitney U test, alternative "x is stochastically smaller than y": exact
/// without ties (and `n1·n2 <= 10 000`), otherwise the normal approximation with tie and
/// continuity corrections.
pub fn mann_whitney_less(x: &[f64], y: &[f64]) -> MannWhitney {
    let (n1, n2) = (x.len(), y.len());
    assert!(n1 > 0 && n2 > 0, "both samples need values");
    let pooled: Vec<f64> = x.iter().chain(y).copied().collect();
    let (ranks, ties) = midranks(&pooled);
    let r1: f64 = ranks[..n1].iter().sum();
    let u = r1 - (n1 * (n1 + 1)) as f64 / 2.0;
    if ties == 0.0 && n1 * n2 <= 10_000 {
        // Without ties U is an integer.
        let p = exact_cdf(n1, n2, u.round() as usize);
        return MannWhitney {
            u,
            p_less: p.min(1.0),
            exact: true,
        };
    }
    let (a, b) = (n1 as f64, n2 as f64);
    let nn = a + b;
    let mu = a * b / 2.0;
    let var = a * b / 12.0 * ((nn + 1.0) - ties / (nn * (nn - 1.0)));
    if var <= 0.0 {
        // Every value equal: no evidence either way.
        return MannWhitney {
            u,
            p_less: 1.0,
            exact: false,
        };
    }
    let z = (u - mu + 0.5) / var.sqrt();
    MannWhitney {
        u,
        p_less: normal_cdf(z).min(1.0),
        exact: false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantiles() {
        let v = [4.0, 1.0, 3.0, 2.0, 5.0];
        assert_eq!(quantile(&v, 0.0), 1.0);
        assert_eq!(quantile(&v, 1.0), 5.0);
        assert_eq!(quantile(&v, 0.5), 3.0);
        assert!((quantile(&v, 0.1) - 1.4).abs() < 1e-15);
        assert!((quantile(&v, 0.9) - 4.6).abs() < 1e-15);
        assert_eq!(mean(&v), 3.0);
    }

    #[test]
    fn medians() {
        assert_eq!(median(&[3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(&[4.0, 1.0, 2.0, 3.0]), 2.5);
        assert_eq!(median(&[5.0]), 5.0);
    }

    /// Exact p-values by counting: complete separation of n1 = n2 = k has p = 1/C(2k, k)
    /// (scipy.stats.mannwhitneyu(..., alternative="less", method="exact") gives the same).
    #[test]
    fn exact_separated_samples() {
        let t = mann_whitney_less(&[1.0, 2.0, 3.0], &[4.0, 5.0, 6.0]);
        assert!(t.exact && t.u == 0.0);
        assert!((t.p_less - 1.0 / 20.0).abs() < 1e-15);
        let t = mann_whitney_less(&[1.0, 2.0, 3.0, 4.0, 5.0], &[6.0, 7.0, 8.0, 9.0, 10.0]);
        assert!((t.p_less - 1.0 / 252.0).abs() < 1e-15);
        // The other direction: certain.
        let t = mann_whitney_less(&[6.0, 7.0, 8.0], &[1.0, 2.0, 3.0]);
        assert_eq!(t.u, 9.0);
        assert!((t.p_less - 1.0).abs() < 1e-15);
        // One swap: U = 1, p = 2/20.
        let t = mann_whitney_less(&[1.0, 2.0, 4.0], &[3.0, 5.0, 6.0]);
        assert_eq!(t.u, 1.0);
        assert!((t.p_less - 0.1).abs() < 1e-15);
        // 30 against 30, separated: 1/C(60, 30).
        let x: Vec<f64> = (0..30).map(f64::from).collect();
        let y: Vec<f64> = (30..60).map(f64::from).collect();
        let t = mann_whitney_less(&x, &y);
        assert!((t.p_less * 1.182_645_815_648_614_2e17 - 1.0).abs() < 1e-12);
    }

    /// The exact distribution is symmetric and the normal approximation is close to it for
    /// moderate samples.
    #[test]
    fn exact_and_normal_agree() {
        let x = [
            1.1, 2.5, 3.2, 4.8, 5.0, 6.3, 7.7, 8.1, 9.9, 10.4, 11.2, 12.0,
        ];
        let y = [
            2.0, 3.9, 5.5, 6.0, 7.1, 8.8, 9.0, 10.9, 12.5, 13.3, 14.1, 15.0,
        ];
        let t = mann_whitney_less(&x, &y);
        assert!(t.exact);
        // Normal approximation by hand for the same U.
        let (a, b) = (12.0f64, 12.0f64);
        let z = (t.u - a * b / 2.0 + 0.5) / (a * b * (a + b + 1.0) / 12.0).sqrt();
        assert!(
            (t.p_less - normal_cdf(z)).abs() < 0.01,
            "{} {}",
            t.p_less,
            normal_cdf(z)
        );
        let r = mann_whitney_less(&y, &x);
        assert!((r.u - (144.0 - t.u)).abs() < 1e-12);
        for u in 0..35 {
            let lower = exact_cdf(5, 7, u);
            let upper = 1.0 - exact_cdf(5, 7, 35 - u - 1);
            assert!((lower - upper).abs() < 1e-12, "u = {u}");
        }
    }

    /// Ties: midranks and the tie-corrected normal approximation; all equal gives p = 1.
    #[test]
    fn ties() {
        let t = mann_whitney_less(&[1.0, 2.0, 2.0, 3.0], &[2.0, 3.0, 4.0, 5.0]);
        assert!(!t.exact);
        // Pairs x > y: (3 > 2) = 1, ties (2,2) ×2 and (3,3) ×1 = 1.5: U = 2.5.
        assert_eq!(t.u, 2.5);
        // Ties: {2,2,2} and {3,3}: Σ(t³ − t) = 24 + 6 = 30; N = 8.
        let var: f64 = 16.0 / 12.0 * (9.0 - 30.0 / 56.0);
        let z = (2.5 - 8.0 + 0.5) / var.sqrt();
        assert!((t.p_less - normal_cdf(z)).abs() < 1e-15);
        let same = mann_whitney_less(&[1.0, 1.0], &[1.0, 1.0, 1.0]);
        assert_eq!(same.p_less, 1.0);
    }

    #[test]
    fn normal_cdf_values() {
        assert!((normal_cdf(0.0) - 0.5).abs() < 1e-16);
        assert!((normal_cdf(-1.959_963_984_540_054) - 0.025).abs() < 1e-12);
        assert!((normal_cdf(1.0) - 0.841_344_746_068_542_9).abs() < 1e-14);
    }
}
