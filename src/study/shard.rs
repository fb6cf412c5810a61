//! Sharding a study's runs over a cluster (README "Monte Carlo encounter studies"): shard i of n runs
//! a contiguous block of the run ids, the blocks in shard order cover every run once, and
//! their sizes differ by at most one, so that n shards merged by run id are the one-shard
//! study row for row.
//!
//! The shard comes from `--shard i --shards n`, or else from the environment of an array
//! job: Slurm's `SLURM_ARRAY_TASK_ID` with `SLURM_ARRAY_TASK_COUNT`, or a Kubernetes Indexed
//! Job's `JOB_COMPLETION_INDEX` with the count given by `--shards` (Kubernetes does not put
//! the completions in the environment). With neither, the study is one shard.

use std::ops::Range;

/// One shard of a study.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    pub index: u64,
    pub count: u64,
}

impl Shard {
    /// The whole study.
    pub const ALL: Shard = Shard { index: 0, count: 1 };

    /// Shard `index` of `count`, checked: an error names the flag and the fix.
    pub fn new(index: u64, count: u64) -> Result<Shard, (String, String, &'static str)> {
        if count == 0 {
            return Err((
                "--shards".into(),
                "0 shards run nothing".into(),
                "give 1 or more shards",
            ));
        }
        if index >= count {
            return Err((
                "--shard".into(),
                format!("shard {index} is not below the shard count {count} (shards count from 0)"),
                "give a shard index from 0 to the shard count less one",
            ));
        }
        Ok(Shard { index, count })
    }

    /// The shard from the flags, else from an array job's environment (`env` looks a
    /// variable up), else the whole study.
    pub fn resolve(
        index: Option<u64>,
        count: Option<u64>,
        env: impl Fn(&str) -> Option<String>,
    ) -> Result<Shard, (String, String, &'static str)> {
        let parse = |name: &str| -> Result<Option<u64>, (String, String, &'static str)> {
            env(name)
                .map(|v| {
                    v.trim().parse::<u64>().map_err(|_| {
                        (
                            name.to_string(),
                            format!("'{v}' is not a whole number"),
                            "unset it, or give --shard and --shards",
                        )
                    })
                })
                .transpose()
        };
        let index = match index {
            Some(i) => Some(i),
            None => match parse("SLURM_ARRAY_TASK_ID")? {
                Some(i) => Some(i),
                None => parse("JOB_COMPLETION_INDEX")?,
            },
        };
        let count = match count {
            Some(n) => Some(n),
            None => parse("SLURM_ARRAY_TASK_COUNT")?,
        };
        match (index, count) {
            (None, None) => Ok(Shard::ALL),
            (Some(i), Some(n)) => Shard::new(i, n),
            (Some(_), None) => Err((
                "--shards".into(),
                "a shard index without a shard count".into(),
                "give --shards (the array's size)",
            )),
            (None, Some(_)) => Err((
                "--shard".into(),
                "a shard count without a shard index".into(),
                "give --shard, or run it as an array job",
            )),
        }
    }

    /// The run ids of this shard among `runs`: a contiguous block, the first `runs % count`
    /// shards one run longer.
    pub fn runs(&self, runs: u64) -> Range<u64> {
        let (base, extra) = (runs / self.count, runs % self.count);
        let start = self.index * base + self.index.min(extra);
        let len = base + u64::from(self.index < extra);
        start..start + len
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shards_cover_every_run_once_in_order_and_evenly() {
        for (runs, count) in [(200, 4), (200, 1), (10, 3), (2, 5), (0, 3), (1_000_001, 7)] {
            let blocks: Vec<_> = (0..count)
                .map(|i| Shard::new(i, count).unwrap().runs(runs))
                .collect();
            assert_eq!(blocks[0].start, 0);
            assert_eq!(blocks.last().unwrap().end, runs);
            for w in blocks.windows(2) {
                assert_eq!(w[0].end, w[1].start);
            }
            let (lo, hi) = blocks.iter().fold((u64::MAX, 0), |(l, h), b| {
                (l.min(b.end - b.start), h.max(b.end - b.start))
            });
            assert!(hi - lo <= 1, "{runs} {count}");
        }
        assert_eq!(Shard::new(1, 4).unwrap().runs(200), 50..100);
    }

    #[test]
    fn the_shard_comes_from_the_flags_then_the_array_job_then_is_the_whole() {
        let env = |pairs: &'static [(&'static str, &'static str)]| {
            move |k: &str| {
                pairs
                    .iter()
                    .find(|(n, _)| *n == k)
                    .map(|(_, v)| v.to_string())
            }
        };
        let none = env(&[]);
        assert_eq!(Shard::resolve(None, None, none), Ok(Shard::ALL));
        assert_eq!(
            Shard::resolve(Some(2), Some(4), none),
            Ok(Shard { index: 2, count: 4 })
        );
        let slurm = env(&[
            ("SLURM_ARRAY_TASK_ID", "3"),
            ("SLURM_ARRAY_TASK_COUNT", "8"),
        ]);
        assert_eq!(
            Shard::resolve(None, None, slurm),
            Ok(Shard { index: 3, count: 8 })
        );
        // Flags win over the environment.
        assert_eq!(
            Shard::resolve(Some(0), Some(2), slurm),
            Ok(Shard { index: 0, count: 2 })
        );
        let k8s = env(&[("JOB_COMPLETION_INDEX", "5")]);
        assert_eq!(
            Shard::resolve(None, Some(6), k8s),
            Ok(Shard { index: 5, count: 6 })
        );
        assert_eq!(Shard::resolve(None, None, k8s).unwrap_err().0, "--shards");
    }

    #[test]
    fn a_shard_at_or_above_the_count_is_refused() {
        let e = Shard::new(4, 4).unwrap_err();
        assert!(e.0 == "--shard" && e.1.contains("not below"), "{e:?}");
        assert_eq!(Shard::new(0, 0).unwrap_err().0, "--shards");
        let bad = |k: &str| (k == "SLURM_ARRAY_TASK_ID").then(|| "x1".to_string());
        assert_eq!(
            Shard::resolve(None, Some(2), bad).unwrap_err().0,
            "SLURM_ARRAY_TASK_ID"
        );
    }
}
