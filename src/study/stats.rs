//! The statistics a study reports of its runs (README "Harbour throughput and risk studies"): a probability
//! with its Wilson score interval (and the rule of three at zero events), and quantiles of
//! a continuous outcome.
//!
//! - Wilson (1927), "Probable inference, the law of succession, and statistical inference",
//!   J. Am. Stat. Assoc. 22: for k events in n runs, p = k / n and z the normal quantile,
//!   centre (p + z^2 / 2n) / (1 + z^2 / n), half-width z / (1 + z^2 / n) sqrt(p (1 - p) / n +
//!   z^2 / 4n^2). Unlike the normal (Wald) interval it stays within 0..1 and is not empty at
//!   k = 0 or k = n.
//! - The rule of three (Hanley and Lippman-Hand 1983, JAMA 249): with no event in n runs, the
//!   one-sided 95 % upper bound on the probability is about 3 / n.
//! - Quantiles by linear interpolation between order statistics (Hyndman and Fan 1996, type
//!   7: numpy's and R's default), so that a study's numbers match what its users compute from
//!   the same rows.

use serde::Serialize;

/// The normal quantile of a two-sided 95 % interval.
pub const Z_95: f64 = 1.959_963_984_540_054;

/// A probability estimated from runs, with its interval.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Proportion {
    pub events: u64,
    pub runs: u64,
    /// k / n.
    pub estimate: f64,
    /// The Wilson score interval at `z`.
    pub low: f64,
    pub high: f64,
    /// With no event, the rule of three's 95 % upper bound, 3 / n.
    pub rule_of_three: Option<f64>,
}

/// k events in n runs, with the Wilson interval at `z` (none for no runs).
pub fn proportion(events: u64, runs: u64, z: f64) -> Option<Proportion> {
    if runs == 0 || events > runs {
        return None;
    }
    let n = runs as f64;
    let p = events as f64 / n;
    let z2 = z * z;
    let denominator = 1.0 + z2 / n;
    let centre = (p + z2 / (2.0 * n)) / denominator;
    let half = z / denominator * (p * (1.0 - p) / n + z2 / (4.0 * n * n)).sqrt();
    Some(Proportion {
        events,
        runs,
        estimate: p,
        // At k = 0 and k = n the bounds are 0 and 1 exactly (the formula's rounding aside).
        low: if events == 0 {
            0.0
        } else {
            (centre - half).max(0.0)
        },
        high: if events == runs {
            1.0
        } else {
            (centre + half).min(1.0)
        },
        rule_of_three: (events == 0).then(|| (3.0 / n).min(1.0)),
    })
}

/// The `q` quantile (0..1) of `sorted` (ascending, no NaN), by linear interpolation between
/// order statistics (type 7); none for no values.
pub fn quantile(sorted: &[f64], q: f64) -> Option<f64> {
    let last = sorted.len().checked_sub(1)?;
    let h = q.clamp(0.0, 1.0) * last as f64;
    let (i, f) = (h.floor() as usize, h - h.floor());
    let lo = sorted[i];
    Some(match sorted.get(i + 1) {
        Some(hi) if f > 0.0 => lo + f * (hi - lo),
        _ => lo,
    })
}

/// `values` sorted ascending for [`quantile`], NaN left out (a diverged run's outcome).
pub fn sorted(values: impl IntoIterator<Item = f64>) -> Vec<f64> {
    let mut v: Vec<f64> = values.into_iter().filter(|x| !x.is_nan()).collect();
    v.sort_by(f64::total_cmp);
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wilson_interval_of_ten_in_a_hundred_is_the_textbook_one() {
        // Newcombe (1998), Stat. Med. 17, Table I: 10/100 gives 0.0552 to 0.1744 (Wilson).
        let p = proportion(10, 100, Z_95).unwrap();
        assert_eq!(p.estimate, 0.1);
        assert!((p.low - 0.0552).abs() < 5e-5, "{p:?}");
        assert!((p.high - 0.1744).abs() < 5e-5, "{p:?}");
        assert_eq!(p.rule_of_three, None);
    }

    #[test]
    fn at_zero_and_all_events_the_interval_stays_in_bounds_and_is_not_empty() {
        // 0/20 (Newcombe's: 0 to 0.1611): the Wilson upper bound is z^2 / (n + z^2).
        let z = proportion(0, 20, Z_95).unwrap();
        assert_eq!(z.low, 0.0);
        assert!((z.high - Z_95 * Z_95 / (20.0 + Z_95 * Z_95)).abs() < 1e-12);
        assert!((z.high - 0.1611).abs() < 5e-5, "{z:?}");
        assert_eq!(z.rule_of_three, Some(0.15));
        // All events mirror none.
        let a = proportion(20, 20, Z_95).unwrap();
        assert!((a.low - (1.0 - z.high)).abs() < 1e-12 && a.high == 1.0);
        // The interval narrows as 1 / sqrt(n).
        let (w1, w4) = (
            proportion(100, 1000, Z_95).unwrap(),
            proportion(400, 4000, Z_95).unwrap(),
        );
        let ratio = (w1.high - w1.low) / (w4.high - w4.low);
        assert!((ratio - 2.0).abs() < 0.01, "{ratio}");
        assert_eq!(proportion(0, 0, Z_95), None);
        assert_eq!(proportion(3, 2, Z_95), None);
    }

    #[test]
    fn quantiles_interpolate_between_order_statistics() {
        // numpy.quantile([1, 2, 3, 4], [0, 0.5, 0.9, 1]) = [1, 2.5, 3.7, 4].
        let v = sorted([4.0, 1.0, f64::NAN, 3.0, 2.0]);
        assert_eq!(v, vec![1.0, 2.0, 3.0, 4.0]);
        for (q, want) in [(0.0, 1.0), (0.5, 2.5), (0.9, 3.7), (1.0, 4.0)] {
            assert!((quantile(&v, q).unwrap() - want).abs() < 1e-12, "{q}");
        }
        assert_eq!(quantile(&[7.0], 0.3), Some(7.0));
        assert_eq!(quantile(&[], 0.5), None);
    }
}
