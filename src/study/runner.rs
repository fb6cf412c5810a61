//! Running a study's shard, merging the shards, and re-running its worst runs with a run log
//! (README "Monte Carlo encounter studies").
//!
//! Layout of a study's output directory:
//! - `shards/shard-IIIII-of-NNNNN.parquet` and `.csv`: one shard's rows, in run order. Each
//!   is written through a temporary file and renamed, so a file that exists is whole; a
//!   shard whose Parquet file exists is skipped on a rerun (retries are safe).
//! - `runs.parquet` and `runs.csv`: every shard's rows, in run order ([`merge`]). The bytes
//!   are the same however the study was sharded.
//! - `summary.json`, `figures/`, `worst/run-K.mcap`: written by summarising
//!   ([`super::summary`]).
//!
//! Every Parquet file carries the study file's text in its metadata (`narrows.study`), so
//! that shards of different studies are never merged and a merged study can be summarised
//! without its file.

use std::path::{Path, PathBuf};

use rayon::prelude::*;

use super::encounter::{Draw, Outcome, Study};
use super::shard::Shard;
use super::table::Table;
use crate::error::{Error, InputError};
use crate::record::csv::write_atomic;
use crate::record::mcap::{DEFAULT_RECORD_HZ, RecordOptions, RecordStats, Recorder};

/// Metadata keys of a study's Parquet files.
pub const META_STUDY: &str = "narrows.study";
pub const META_SOURCE: &str = "narrows.study_source";
pub const META_RUNS: &str = "narrows.runs";
pub const META_SHARD: &str = "narrows.shard";

/// The value of `key` in a Parquet file's key-value metadata (empty if it is not there).
pub fn meta_value(kv: &[(String, String)], key: &str) -> String {
    kv.iter()
        .find(|(k, _)| k == key)
        .map(|(_, v)| v.clone())
        .unwrap_or_default()
}

/// The Parquet file of shard `s` under a study's output directory.
pub fn shard_path(dir: &Path, s: Shard) -> PathBuf {
    dir.join("shards")
        .join(format!("shard-{:05}-of-{:05}.parquet", s.index, s.count))
}

/// The merged rows of a study's output directory.
pub fn runs_path(dir: &Path) -> PathBuf {
    dir.join("runs.parquet")
}

/// Draw and run every run of `runs`, on rayon's threads, calling `done` as each finishes;
/// the results are in run order whatever the threads did.
pub fn run_all(
    study: &Study,
    runs: std::ops::Range<u64>,
    done: &(dyn Fn() + Sync),
) -> Vec<(Draw, Outcome)> {
    runs.into_par_iter()
        .map(|r| {
            let d = study.draw(r);
            let o = study.run(&d, None);
            done();
            (d, o)
        })
        .collect()
}

/// What running a shard did.
#[derive(Debug, Clone)]
pub struct ShardRun {
    pub shard: Shard,
    pub path: PathBuf,
    /// The shard's file was there already: nothing was run.
    pub skipped: bool,
    pub runs: u64,
    /// Runs that did not complete (diverged or could not be set up).
    pub failed: u64,
    pub wall_s: f64,
}

fn metadata<'a>(study: &'a Study, runs: &'a str, shard: &'a str) -> [(&'a str, &'a str); 4] {
    [
        (META_STUDY, study.source.text.as_str()),
        (META_SOURCE, study.source.source.as_str()),
        (META_RUNS, runs),
        (META_SHARD, shard),
    ]
}

/// Run shard `shard` of the study into `dir` (skipped if its file exists), calling `done`
/// after each run.
pub fn run_shard(
    study: &Study,
    shard: Shard,
    dir: &Path,
    done: &(dyn Fn() + Sync),
) -> Result<ShardRun, Error> {
    let path = shard_path(dir, shard);
    let n = study.file().study.runs;
    let range = shard.runs(n);
    if path.exists() {
        // Done already, if by this study: another study's shard is not taken for this one's.
        let kv = Table::read_parquet_metadata(&path).map_err(|e| {
            InputError::new(
                path.display().to_string(),
                "",
                e,
                "remove the file, and run the shard again",
            )
        })?;
        if meta_value(&kv, META_STUDY) != study.source.text {
            return Err(InputError::new(
                path.display().to_string(),
                META_STUDY,
                "is a shard of another study (or of this study file before it was changed)",
                "give this study its own --out directory, or remove the old shards",
            )
            .into());
        }
        return Ok(ShardRun {
            shard,
            path,
            skipped: true,
            runs: range.end - range.start,
            failed: 0,
            wall_s: 0.0,
        });
    }
    let t0 = std::time::Instant::now();
    let results = run_all(study, range.clone(), done);
    let wall_s = t0.elapsed().as_secs_f64();
    let failed = results
        .iter()
        .filter(|(_, o)| o.status != super::encounter::Status::Completed)
        .count() as u64;
    let table = super::rows::table(study, &results);
    let (runs, which) = (n.to_string(), format!("{}/{}", shard.index, shard.count));
    // The CSV first: the Parquet file is the mark of a finished shard.
    write_atomic(&path.with_extension("csv"), table.to_csv().as_bytes())?;
    table.write_parquet(&path, &metadata(study, &runs, &which))?;
    Ok(ShardRun {
        shard,
        path,
        skipped: false,
        runs: range.end - range.start,
        failed,
        wall_s,
    })
}

/// A merged study: its rows and the study file's text and source.
#[derive(Debug, Clone)]
pub struct Merged {
    pub table: Table,
    pub study_text: String,
    pub study_source: String,
}

/// Merge the shards under `dir` into `runs.parquet` and `runs.csv`: every shard of one
/// sharding of one study must be there, and the run ids must cover the study once.
pub fn merge(dir: &Path) -> Result<Merged, InputError> {
    let shard_dir = dir.join("shards");
    let src = shard_dir.display().to_string();
    let err = |field: &str, problem: String, fix: &str| InputError::new(&src, field, problem, fix);
    let entries = std::fs::read_dir(&shard_dir).map_err(|e| {
        err(
            "",
            format!("cannot be read: {e}"),
            "give the output directory of `narrows montecarlo` (it holds shards/)",
        )
    })?;
    let mut found: Vec<(Shard, PathBuf)> = Vec::new();
    for e in entries.flatten() {
        let name = e.file_name().to_string_lossy().to_string();
        let Some(s) = parse_shard_name(&name) else {
            continue;
        };
        found.push((s, e.path()));
    }
    found.sort_by_key(|(s, _)| (s.count, s.index));
    let Some(count) = found.first().map(|(s, _)| s.count) else {
        return Err(err(
            "",
            "holds no shard files".into(),
            "run `narrows montecarlo STUDY --out DIR` (with --shard/--shards for each shard) first",
        ));
    };
    if found.iter().any(|(s, _)| s.count != count) {
        return Err(err(
            "",
            "holds shards of different shardings (other --shards counts)".into(),
            "keep the shard files of one sharding, and remove the others",
        ));
    }
    let missing: Vec<String> = (0..count)
        .filter(|i| !found.iter().any(|(s, _)| s.index == *i))
        .map(|i| i.to_string())
        .collect();
    if !missing.is_empty() {
        let more = match missing.len() {
            n if n > 10 => format!(" and {} more", n - 10),
            _ => String::new(),
        };
        return Err(err(
            "",
            format!(
                "is missing shard {}{more} of {count}",
                missing[..missing.len().min(10)].join(", ")
            ),
            "run the missing shards (`--shard I --shards N`), then merge again",
        ));
    }
    let mut tables = Vec::with_capacity(found.len());
    let mut study: Option<(String, String, String)> = None;
    for (_, p) in &found {
        let (t, kv) = Table::read_parquet(p).map_err(|e| {
            InputError::new(
                p.display().to_string(),
                "",
                e,
                "run that shard again (remove the file)",
            )
        })?;
        let this = (
            meta_value(&kv, META_STUDY),
            meta_value(&kv, META_SOURCE),
            meta_value(&kv, META_RUNS),
        );
        match &study {
            None => study = Some(this),
            Some(s) if s.0 != this.0 || s.2 != this.2 => {
                return Err(InputError::new(
                    p.display().to_string(),
                    META_STUDY,
                    "is a shard of another study (its study file differs)",
                    "merge only the shards of one study; run each study into its own directory",
                ));
            }
            _ => {}
        }
        tables.push(t);
    }
    let (study_text, study_source, runs) = study.unwrap_or_default();
    let table = Table::concat(&tables)
        .map_err(|e| err("", e, "run the shards with one version of narrows"))?;
    let ids = table.i64s("run").unwrap_or(&[]);
    let want: u64 = runs.parse().unwrap_or(0);
    if ids.len() as u64 != want || ids.iter().enumerate().any(|(k, r)| *r != k as i64) {
        return Err(err(
            "run",
            format!(
                "the shards hold {} runs, not the study's runs 0 to {}",
                ids.len(),
                want.saturating_sub(1)
            ),
            "remove the shard files and run the shards again",
        ));
    }
    let io = |e: Error| err("", e.to_string(), "check that the directory can be written");
    write_atomic(&dir.join("runs.csv"), table.to_csv().as_bytes()).map_err(io)?;
    table
        .write_parquet(
            &runs_path(dir),
            &[
                (META_STUDY, &study_text),
                (META_SOURCE, &study_source),
                (META_RUNS, &runs),
            ],
        )
        .map_err(io)?;
    Ok(Merged {
        table,
        study_text,
        study_source,
    })
}

/// `shard-IIIII-of-NNNNN.parquet` as a shard.
fn parse_shard_name(name: &str) -> Option<Shard> {
    let rest = name.strip_prefix("shard-")?.strip_suffix(".parquet")?;
    let (i, n) = rest.split_once("-of-")?;
    Shard::new(i.parse().ok()?, n.parse().ok()?).ok()
}

/// The `k` worst completed runs: nearest first by the hulls' least separation, then by the
/// midships' least distance, then by run id.
pub fn worst_runs(table: &Table, k: usize) -> Vec<u64> {
    let (Some(ids), Some(sep), Some(dist), Some(status)) = (
        table.i64s("run"),
        table.f64s("min_separation_m"),
        table.f64s("min_distance_m"),
        table.strs("status"),
    ) else {
        return Vec::new();
    };
    let mut rows: Vec<usize> = (0..ids.len())
        .filter(|&i| status[i] == super::encounter::Status::Completed.name())
        .collect();
    rows.sort_by(|&a, &b| {
        sep[a]
            .total_cmp(&sep[b])
            .then(dist[a].total_cmp(&dist[b]))
            .then(ids[a].cmp(&ids[b]))
    });
    rows.truncate(k);
    rows.into_iter().map(|i| ids[i] as u64).collect()
}

/// Run `run` again with its run log recorded at `path` (a run is fully determined by the
/// study and its id, so this is the run of the table).
pub fn record_run(study: &Study, run: u64, path: &Path) -> Result<(Outcome, RecordStats), Error> {
    let d = study.draw(run);
    let world = study
        .world(&d)
        .map_err(|why| Error::io(format!("setting up run {run}"), std::io::Error::other(why)))?;
    let mut options = RecordOptions::at_rate(DEFAULT_RECORD_HZ);
    options.epoch_ns =
        crate::scenario::epoch::unix_ns(&crate::scenario::epoch::default_epoch()).unwrap_or(0);
    let f = study.file();
    options
        .metadata
        .insert("study".into(), f.study.name.clone());
    options.metadata.insert("run".into(), run.to_string());
    options
        .metadata
        .insert("seed".into(), f.study.seed.to_string());
    options
        .metadata
        .insert(META_STUDY.into(), study.source.text.clone());
    let mut rec = Recorder::create(path, &options, &world.waterway)?;
    drop(world);
    let o = study.run(&d, Some(&mut rec));
    let stats = rec.finish()?;
    Ok((o, stats))
}
