//! Sampled parameters of a Monte Carlo study (README "Monte Carlo encounter studies"): the
//! distributions a study file gives a parameter, checked, and drawn from one ChaCha12 stream
//! per run (the master seed, set to the run's id: [`run_rng`]), so that a run's draws do not
//! depend on which shard, thread or machine ran it, nor on the runs before it.
//!
//! Draws: uniform by the 53-bit construction of [`crate::traffic::arrivals::uniform`];
//! normal by Box and Muller (1958, Ann. Math. Stat. 29), truncated to its bounds by drawing
//! again (at most [`MAX_REDRAWS`] times, then the nearer bound: a bound many deviations out
//! is an input error, reported by [`Distribution::check`]); triangular by its inverse CDF.

use rand_chacha::ChaCha12Rng;
use serde::{Deserialize, Serialize};

use crate::traffic::arrivals::{stream_rng, uniform};

/// How often a truncated normal draws again before taking the nearer bound.
pub const MAX_REDRAWS: usize = 1000;

/// A parameter's distribution, as a study file gives it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Distribution {
    Fixed {
        value: f64,
    },
    Uniform {
        min: f64,
        max: f64,
    },
    /// Normal, optionally truncated to [min, max].
    Normal {
        mean: f64,
        sd: f64,
        #[serde(default)]
        min: Option<f64>,
        #[serde(default)]
        max: Option<f64>,
    },
    Triangular {
        min: f64,
        mode: f64,
        max: f64,
    },
}

/// What is wrong with a distribution: the field (under it), the problem and the fix.
pub type Problem = (String, String, &'static str);

/// The generator of run `run` of a study with master seed `seed`.
pub fn run_rng(seed: u64, run: u64) -> ChaCha12Rng {
    stream_rng(seed, run as usize)
}

impl Distribution {
    /// Usable: finite values, min below max, a positive sd, a mode within the range, and a
    /// truncated normal with some weight inside its bounds.
    pub fn check(&self) -> Result<(), Problem> {
        let finite = |field: &str, v: f64| {
            if v.is_finite() {
                Ok(())
            } else {
                Err((
                    field.to_string(),
                    format!("{v} is not a number"),
                    "give a finite value",
                ))
            }
        };
        let ordered = |lo: f64, hi: f64| {
            if lo <= hi {
                Ok(())
            } else {
                Err((
                    "min".to_string(),
                    format!("min {lo} is above max {hi}"),
                    "give min at or below max",
                ))
            }
        };
        match *self {
            Distribution::Fixed { value } => finite("value", value),
            Distribution::Uniform { min, max } => {
                finite("min", min)?;
                finite("max", max)?;
                ordered(min, max)
            }
            Distribution::Normal { mean, sd, min, max } => {
                finite("mean", mean)?;
                if !(sd.is_finite() && sd > 0.0) {
                    return Err((
                        "sd".into(),
                        format!("{sd} is not above zero"),
                        "give a positive standard deviation",
                    ));
                }
                let (lo, hi) = (
                    min.unwrap_or(f64::NEG_INFINITY),
                    max.unwrap_or(f64::INFINITY),
                );
                if let Some(v) = min {
                    finite("min", v)?;
                }
                if let Some(v) = max {
                    finite("max", v)?;
                }
                ordered(lo, hi)?;
                // Less than about 1e-6 of the weight inside the bounds: no draw would land.
                if (lo - mean) / sd > 4.75 || (mean - hi) / sd > 4.75 {
                    return Err((
                        "mean".into(),
                        format!("the bounds {lo}..{hi} lie more than 4.75 sd from the mean {mean}"),
                        "centre the normal within its bounds, or widen them",
                    ));
                }
                Ok(())
            }
            Distribution::Triangular { min, mode, max } => {
                finite("min", min)?;
                finite("mode", mode)?;
                finite("max", max)?;
                ordered(min, max)?;
                if !(min..=max).contains(&mode) {
                    return Err((
                        "mode".into(),
                        format!("mode {mode} is outside {min}..{max}"),
                        "give a mode between min and max",
                    ));
                }
                Ok(())
            }
        }
    }

    /// The least and greatest value a draw can take (infinite for an untruncated normal).
    pub fn bounds(&self) -> (f64, f64) {
        match *self {
            Distribution::Fixed { value } => (value, value),
            Distribution::Uniform { min, max } | Distribution::Triangular { min, max, .. } => {
                (min, max)
            }
            Distribution::Normal { min, max, .. } => (
                min.unwrap_or(f64::NEG_INFINITY),
                max.unwrap_or(f64::INFINITY),
            ),
        }
    }

    /// One draw.
    pub fn sample(&self, rng: &mut ChaCha12Rng) -> f64 {
        match *self {
            Distribution::Fixed { value } => value,
            Distribution::Uniform { min, max } => min + (max - min) * uniform(rng),
            Distribution::Normal { mean, sd, min, max } => {
                let (lo, hi) = (
                    min.unwrap_or(f64::NEG_INFINITY),
                    max.unwrap_or(f64::INFINITY),
                );
                for _ in 0..MAX_REDRAWS {
                    let x = mean + sd * standard_normal(rng);
                    if (lo..=hi).contains(&x) {
                        return x;
                    }
                }
                mean.clamp(lo, hi)
            }
            Distribution::Triangular { min, mode, max } => {
                let u = uniform(rng);
                let (w, left) = (max - min, mode - min);
                if w == 0.0 {
                    min
                } else if u < left / w {
                    min + (u * w * left).sqrt()
                } else {
                    max - ((1.0 - u) * w * (max - mode)).sqrt()
                }
            }
        }
    }
}

/// An index drawn in proportion to `weights` (not all zero), from one uniform.
pub fn pick(weights: &[f64], rng: &mut ChaCha12Rng) -> usize {
    let total: f64 = weights.iter().sum();
    let mut u = uniform(rng) * total;
    for (i, w) in weights.iter().enumerate() {
        if u < *w {
            return i;
        }
        u -= w;
    }
    // Rounding left u at the top: the last entry with weight.
    weights.iter().rposition(|w| *w > 0.0).unwrap_or(0)
}

/// A standard normal deviate (Box-Muller, the cosine branch; two uniforms a draw, so that
/// every draw takes the same number from the stream).
fn standard_normal(rng: &mut ChaCha12Rng) -> f64 {
    let u1 = 1.0 - uniform(rng); // in (0, 1]: ln is finite
    let u2 = uniform(rng);
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Mean and variance of 100,000 draws of `d` from run 7 of seed 2026.
    fn moments(d: Distribution) -> (f64, f64) {
        let mut rng = run_rng(2026, 7);
        let n = 100_000;
        let xs: Vec<f64> = (0..n).map(|_| d.sample(&mut rng)).collect();
        let mean = xs.iter().sum::<f64>() / n as f64;
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
        (mean, var)
    }

    #[test]
    fn draws_have_their_distributions_moments() {
        // Within five standard errors of the analytic mean (sd / sqrt(n)) and variance.
        let n = 100_000f64;
        let within = |got: f64, want: f64, se: f64| (got - want).abs() < 5.0 * se;
        let (m, v) = moments(Distribution::Uniform { min: 2.0, max: 6.0 });
        assert!(within(m, 4.0, (16.0f64 / 12.0 / n).sqrt()), "{m}");
        assert!((v - 16.0 / 12.0).abs() < 0.02, "{v}");
        let (m, v) = moments(Distribution::Normal {
            mean: 1.0,
            sd: 2.0,
            min: None,
            max: None,
        });
        assert!(within(m, 1.0, 2.0 / n.sqrt()), "{m}");
        assert!((v - 4.0).abs() < 0.05, "{v}");
        // Triangular(0, 1, 4): mean 5/3, variance (0 + 1 + 16 - 0 - 0 - 4) / 18 = 13/18.
        let (m, v) = moments(Distribution::Triangular {
            min: 0.0,
            mode: 1.0,
            max: 4.0,
        });
        assert!(within(m, 5.0 / 3.0, (13.0f64 / 18.0 / n).sqrt()), "{m}");
        assert!((v - 13.0 / 18.0).abs() < 0.02, "{v}");
        assert_eq!(moments(Distribution::Fixed { value: 3.5 }), (3.5, 0.0));
    }

    #[test]
    fn a_truncated_normal_stays_in_its_bounds_with_the_truncated_mean() {
        // N(0, 1) truncated to [0, inf): the half-normal, mean sqrt(2 / pi).
        let d = Distribution::Normal {
            mean: 0.0,
            sd: 1.0,
            min: Some(0.0),
            max: None,
        };
        let mut rng = run_rng(1, 0);
        let xs: Vec<f64> = (0..100_000).map(|_| d.sample(&mut rng)).collect();
        assert!(xs.iter().all(|x| *x >= 0.0));
        let mean = xs.iter().sum::<f64>() / xs.len() as f64;
        let want = (2.0 / std::f64::consts::PI).sqrt();
        assert!((mean - want).abs() < 0.01, "{mean} {want}");
    }

    #[test]
    fn a_run_draws_the_same_whatever_ran_before_it_and_runs_differ() {
        let d = Distribution::Uniform { min: 0.0, max: 1.0 };
        let draws = |seed: u64, run: u64| {
            let mut r = run_rng(seed, run);
            (0..5).map(|_| d.sample(&mut r)).collect::<Vec<_>>()
        };
        assert_eq!(draws(9, 41), draws(9, 41));
        assert_ne!(draws(9, 41), draws(9, 42));
        assert_ne!(draws(9, 41), draws(10, 41));
    }

    #[test]
    fn bad_distributions_are_refused_with_the_field() {
        let bad = |d: Distribution, field: &str| {
            let e = d.check().unwrap_err();
            assert_eq!(e.0, field, "{e:?}");
            assert!(!e.2.is_empty());
        };
        bad(Distribution::Uniform { min: 3.0, max: 1.0 }, "min");
        bad(
            Distribution::Uniform {
                min: f64::NAN,
                max: 1.0,
            },
            "min",
        );
        bad(
            Distribution::Normal {
                mean: 0.0,
                sd: 0.0,
                min: None,
                max: None,
            },
            "sd",
        );
        bad(
            Distribution::Normal {
                mean: 0.0,
                sd: 1.0,
                min: Some(10.0),
                max: None,
            },
            "mean",
        );
        bad(
            Distribution::Triangular {
                min: 0.0,
                mode: 5.0,
                max: 4.0,
            },
            "mode",
        );
        bad(
            Distribution::Fixed {
                value: f64::INFINITY,
            },
            "value",
        );
        assert!(
            Distribution::Normal {
                mean: 0.0,
                sd: 1.0,
                min: Some(-1.0),
                max: Some(1.0)
            }
            .check()
            .is_ok()
        );
    }
}
