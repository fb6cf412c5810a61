//! `narrows montecarlo`, `narrows merge` and `narrows summarise`: a Monte Carlo encounter
//! study, run whole or in shards, merged, and summarised ([`narrows::study`]).

use std::path::{Path, PathBuf};

use anyhow::Context;
use indicatif::{ProgressBar, ProgressStyle};
use serde_json::json;

use narrows::InputError;
use narrows::record::csv::write_atomic;
use narrows::record::figures::render;
use narrows::study::encounter::Study;
use narrows::study::file::StudySource;
use narrows::study::runner::{self, META_SOURCE, META_STUDY};
use narrows::study::shard::Shard;
use narrows::study::summary;
use narrows::study::table::Table;

#[derive(clap::Args)]
pub struct MonteCarloArgs {
    /// The study file (TOML; the README's "Monte Carlo studies").
    study: PathBuf,
    /// Output directory (default: out/<study name>).
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Run only this shard (0-based; default from SLURM_ARRAY_TASK_ID or JOB_COMPLETION_INDEX).
    #[arg(long, value_name = "I")]
    shard: Option<u64>,
    /// The number of shards (default from SLURM_ARRAY_TASK_COUNT).
    #[arg(long, value_name = "N")]
    shards: Option<u64>,
    /// Skip the figures of the summary.
    #[arg(long)]
    no_figures: bool,
    /// Print the summary as JSON instead of a table.
    #[arg(long)]
    json: bool,
}

#[derive(clap::Args)]
pub struct MergeArgs {
    /// The study's output directory (holding shards/).
    dir: PathBuf,
    /// Summarise the merged study too.
    #[arg(long)]
    summarise: bool,
    #[arg(long)]
    no_figures: bool,
    #[arg(long)]
    json: bool,
}

#[derive(clap::Args)]
pub struct SummariseArgs {
    /// The study's output directory (holding runs.parquet).
    dir: PathBuf,
    /// The study file, if it is not where the study ran from (its text must be the same).
    #[arg(long, value_name = "STUDY.toml")]
    study: Option<PathBuf>,
    #[arg(long)]
    no_figures: bool,
    #[arg(long)]
    json: bool,
}

pub fn montecarlo_cmd(a: MonteCarloArgs) -> anyhow::Result<()> {
    let source = StudySource::load(&a.study)?;
    let name = source.file.study.name.clone();
    let study = Study::new(source)?;
    let shard = Shard::resolve(a.shard, a.shards, |k| std::env::var(k).ok()).map_err(
        |(field, problem, fix)| InputError::new("the command line", field, problem, fix),
    )?;
    let dir = a.out.unwrap_or_else(|| PathBuf::from("out").join(&name));
    let runs = shard.runs(study.file().study.runs);
    let bar = ProgressBar::new(runs.end - runs.start);
    bar.set_style(
        ProgressStyle::with_template(
            "{bar:40} {pos}/{len} runs  {per_sec}  elapsed {elapsed}  ETA {eta}",
        )
        .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let done = || bar.inc(1);
    let r = runner::run_shard(&study, shard, &dir, &done)?;
    bar.finish_and_clear();
    if r.skipped {
        eprintln!(
            "shard {} of {}: {} exists, so its {} runs are done (remove it to run them again)",
            shard.index,
            shard.count,
            r.path.display(),
            r.runs
        );
    } else {
        let f = &study.file().study;
        let steps = (f.duration_s / f.dt_s).round();
        eprintln!(
            "shard {} of {}: {} runs ({} did not complete) in {:.2} s wall: {:.0} runs/s, {:.2e} vessel-steps/s",
            shard.index,
            shard.count,
            r.runs,
            r.failed,
            r.wall_s,
            r.runs as f64 / r.wall_s,
            r.runs as f64 * 2.0 * steps / r.wall_s
        );
        eprintln!("rows: {} (and .csv)", r.path.display());
    }
    if shard.count > 1 {
        eprintln!(
            "when all {} shards are done: narrows merge {} --summarise",
            shard.count,
            dir.display()
        );
        return Ok(());
    }
    let merged = runner::merge(&dir)?;
    summarise(&study, &merged.table, &dir, !a.no_figures, a.json)
}

pub fn merge_cmd(a: MergeArgs) -> anyhow::Result<()> {
    let merged = runner::merge(&a.dir)?;
    eprintln!(
        "merged {} runs into {} and runs.csv",
        merged.table.rows(),
        runner::runs_path(&a.dir).display()
    );
    if a.summarise {
        let study = study_of(&merged.study_text, &merged.study_source, None)?;
        summarise(&study, &merged.table, &a.dir, !a.no_figures, a.json)?;
    }
    Ok(())
}

pub fn summarise_cmd(a: SummariseArgs) -> anyhow::Result<()> {
    let path = runner::runs_path(&a.dir);
    let (table, kv) = Table::read_parquet(&path).map_err(|e| {
        InputError::new(
            path.display().to_string(),
            "",
            e,
            "give a study's output directory after `narrows merge` (it holds runs.parquet)",
        )
    })?;
    let get = |k: &str| runner::meta_value(&kv, k);
    let study = study_of(&get(META_STUDY), &get(META_SOURCE), a.study.as_deref())?;
    // The rows of this version's table: a file of other columns is not summarised.
    let want = narrows::study::rows::table(&study, &[]);
    if table.schema() != want.schema() {
        return Err(InputError::new(
            path.display().to_string(),
            "",
            "does not hold the columns of a study's rows (another program's file, or another version's)",
            "merge the shards again with this version (`narrows merge DIR`)",
        )
        .into());
    }
    summarise(&study, &table, &a.dir, !a.no_figures, a.json)
}

/// The study a table was run from: its text from the rows' metadata, its relative paths
/// from where it ran (or the file given, whose text must be the same).
fn study_of(text: &str, source: &str, given: Option<&Path>) -> anyhow::Result<Study> {
    let src = match given {
        Some(p) => {
            let s = StudySource::load(p)?;
            if s.text != text {
                return Err(InputError::new(
                    p.display().to_string(),
                    "",
                    "is not the study file these runs were made with (its text differs)",
                    "give the study file the study ran from, unchanged",
                )
                .into());
            }
            s
        }
        None => {
            let base = Path::new(source).parent().unwrap_or(Path::new("."));
            StudySource::parse(text, source, base)?
        }
    };
    Study::new(src).map_err(|e| {
        // The study's relative paths start where it ran from; from elsewhere, say how to
        // point at it.
        if given.is_none() && !Path::new(source).exists() {
            InputError::new(
                source,
                e.field.clone(),
                format!(
                    "{} (the study ran as {source}, which is not there from this directory)",
                    e.problem
                ),
                "run summarise from the directory the study ran in, or give --study with the study file",
            )
            .into()
        } else {
            anyhow::Error::from(e)
        }
    })
}

/// Write the summary, its figures and the worst runs' logs into `dir`, and print it.
fn summarise(
    study: &Study,
    table: &Table,
    dir: &Path,
    figures: bool,
    json: bool,
) -> anyhow::Result<()> {
    let name = &study.file().study.name;
    let mut s = summary::summary(table, name);
    let mut worst = Vec::new();
    for run in runner::worst_runs(table, study.file().study.worst_runs) {
        let p = dir.join("worst").join(format!("run-{run}.mcap"));
        let (o, _) = runner::record_run(study, run, &p)
            .with_context(|| format!("recording run {run} again"))?;
        worst.push(json!({
            "run": run,
            "min_separation_m": o.min_separation_m,
            "contact": o.contact,
            "mcap": p.display().to_string(),
        }));
    }
    s["worst_runs"] = json!(worst);
    let mut figs = Vec::new();
    if figures {
        for f in summary::figures(table, name) {
            for p in render(&f, &dir.join("figures"))? {
                figs.push(p.display().to_string());
            }
        }
    }
    s["figures"] = json!(figs);
    s["rows"] = json!([
        runner::runs_path(dir).display().to_string(),
        dir.join("runs.csv").display().to_string()
    ]);
    let text = serde_json::to_string_pretty(&s)?;
    let path = dir.join("summary.json");
    write_atomic(&path, text.as_bytes())?;
    if json {
        println!("{text}");
        return Ok(());
    }
    print!("{}", summary::summary_text(&s));
    for w in &worst {
        println!(
            "worst: run {} (least separation {:.1} m): {}",
            w["run"],
            w["min_separation_m"].as_f64().unwrap_or(f64::NAN),
            w["mcap"].as_str().unwrap_or("")
        );
    }
    if !figs.is_empty() {
        println!("figures: {}", dir.join("figures").display());
    }
    println!("rows: {} and runs.csv", runner::runs_path(dir).display());
    println!("summary: {}", path.display());
    Ok(())
}
