//! `narrows run`: a scenario file (manoeuvres, vessels or traffic), its tables, figures and
//! summary.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};

use narrows::manoeuvre::report::Report;
use narrows::record::csv::{write_atomic, write_track};
use narrows::record::figures::{Figure, render};
use narrows::record::mcap::DEFAULT_RECORD_HZ;
use narrows::scenario::run::{summary, summary_text};
use narrows::scenario::traffic_run::RunLog;
use narrows::scenario::{Scenario, plots, traffic_run};

#[derive(clap::Args)]
pub struct RunArgs {
    scenario: Option<PathBuf>,
    /// Directory for the time series, figures and summary (default: out/<scenario name>).
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Print the results as JSON instead of tables.
    #[arg(long)]
    json: bool,
    /// Skip the figures.
    #[arg(long)]
    no_figures: bool,
    /// Record the run log (MCAP, for Foxglove and Rerun) here (a traffic scenario records
    /// DIR/run.mcap by default).
    #[arg(long, value_name = "RUN.mcap")]
    mcap: Option<PathBuf>,
    /// Record no run log.
    #[arg(long, conflicts_with = "mcap")]
    no_mcap: bool,
    /// Run-log samples per simulated second.
    #[arg(long, value_name = "HZ", default_value_t = DEFAULT_RECORD_HZ)]
    record_hz: f64,
}

/// A run stopped by SIGINT or SIGTERM, after its outputs were written (exit code 130).
#[derive(Debug)]
pub struct Interrupted(pub String);

impl std::fmt::Display for Interrupted {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for Interrupted {}

/// Set by SIGINT or SIGTERM: the run stops at the end of its step and finishes its files.
static STOP: AtomicBool = AtomicBool::new(false);

/// Stop at the first SIGINT or SIGTERM; exit at once at the second.
fn handle_signals() {
    let _ = ctrlc::set_handler(|| {
        if STOP.swap(true, Ordering::SeqCst) {
            std::process::exit(130);
        }
    });
}

pub fn run_scenario(a: RunArgs) -> anyhow::Result<()> {
    let RunArgs {
        scenario: path,
        out,
        json,
        no_figures,
        mcap,
        no_mcap,
        record_hz,
    } = a;
    let figures = !no_figures;
    let scenario = match &path {
        Some(p) => Scenario::load(p)?,
        None => Scenario::default_bundled(),
    };
    let name = scenario.file.scenario.name.clone();
    let dir = out.unwrap_or_else(|| PathBuf::from("out").join(&name));
    for w in scenario.warnings() {
        eprintln!("warning: {w}");
    }
    if scenario.file.traffic.is_none() && mcap.is_some() {
        return Err(narrows::InputError::new(
            path.as_ref().map_or("the default scenario".to_string(), |p| p.display().to_string()),
            "--mcap",
            "only traffic scenarios ([traffic]) record a run log so far",
            "leave out --mcap for a manoeuvre or vessel scenario (their time series are in the CSV files)",
        )
        .into());
    }
    if scenario.file.traffic.is_some() {
        let log = (!no_mcap).then(|| RunLog {
            path: mcap.unwrap_or_else(|| dir.join("run.mcap")),
            hz: record_hz,
        });
        traffic(
            &scenario,
            &dir,
            json,
            figures && scenario.file.output.figures,
            log.as_ref(),
        )
    } else if scenario.file.vessels.is_empty() {
        manoeuvres(&scenario, &dir, json, figures)
    } else {
        vessels(
            &scenario,
            &dir,
            json,
            figures && scenario.file.output.figures,
        )
    }
}

/// Write `DIR/summary.json`; with `json`, print it too and return None, else print the
/// scenario's heading and return the summary's path.
fn write_summary(
    scenario: &Scenario,
    dir: &Path,
    all: &serde_json::Value,
    json: bool,
) -> anyhow::Result<Option<PathBuf>> {
    let summary_path = dir.join("summary.json");
    let text = serde_json::to_string_pretty(all)?;
    write_atomic(&summary_path, text.as_bytes())?;
    if json {
        println!("{text}");
        return Ok(None);
    }
    let s = &scenario.file.scenario;
    println!("scenario {}: {}\n", s.name, s.description);
    Ok(Some(summary_path))
}

fn draw_all(figs: &[Figure], dir: &Path) -> anyhow::Result<Vec<String>> {
    let fig_dir = dir.join("figures");
    let mut paths = Vec::new();
    for f in figs {
        for p in render(f, &fig_dir)? {
            paths.push(p.display().to_string());
        }
    }
    Ok(paths)
}

fn vessels(scenario: &Scenario, dir: &Path, json: bool, figures: bool) -> anyhow::Result<()> {
    let name = &scenario.file.scenario.name;
    let runs = scenario.run_vessels()?;
    let mut csvs = Vec::new();
    for run in &runs {
        for s in &run.series {
            let p = dir.join(format!("{}{}.csv", run.prefix(), s.vessel));
            write_atomic(&p, s.csv().as_bytes())?;
            csvs.push(p.display().to_string());
        }
    }
    let figs = if figures {
        draw_all(&plots::vessel_figures(name, &runs), dir)?
    } else {
        Vec::new()
    };
    let all = serde_json::json!({
        "scenario": name,
        "description": scenario.file.scenario.description,
        "warnings": scenario.warnings(),
        "runs": runs.iter().map(summary).collect::<Vec<_>>(),
        "csv": csvs,
        "figures": figs,
    });
    let Some(summary_path) = write_summary(scenario, dir, &all, json)? else {
        return Ok(());
    };
    for run in &runs {
        print!("{}", summary_text(run));
    }
    println!("\ntime series: {}", csvs.join(", "));
    if !figs.is_empty() {
        println!("figures: {}", dir.join("figures").display());
    }
    println!("summary: {}", summary_path.display());
    Ok(())
}

fn traffic(
    scenario: &Scenario,
    dir: &Path,
    json: bool,
    figures: bool,
    log: Option<&RunLog>,
) -> anyhow::Result<()> {
    let name = &scenario.file.scenario.name;
    handle_signals();
    let run = scenario.run_traffic_logged(log, &STOP)?;
    let t = &run.traffic;
    for n in &t.passage_notes {
        eprintln!("warning: {n}");
    }
    let files = [
        ("tracks.csv", run.tracks_csv.clone()),
        ("transits.csv", traffic_run::transits_csv(t)),
        ("events.csv", traffic_run::events_csv(t)),
    ];
    let mut paths = Vec::new();
    for (f, text) in &files {
        let p = dir.join(f);
        write_atomic(&p, text.as_bytes())?;
        paths.push(p.display().to_string());
    }
    let figs = match (&t.world.waterway, figures) {
        (narrows::water::Waterway::Fairway(fw), true) => {
            let tracks: Vec<_> = run.paths.values().cloned().collect();
            draw_all(&[plots::traffic_figure(name, &fw.geometry, &tracks)], dir)?
        }
        _ => Vec::new(),
    };
    let kpis = narrows::throughput::kpi::kpis(&narrows::throughput::Study::of_run(scenario, &run)?);
    let all = serde_json::json!({
        "scenario": name,
        "description": scenario.file.scenario.description,
        "warnings": scenario.warnings().into_iter().chain(t.passage_notes.iter().cloned()).collect::<Vec<_>>(),
        "traffic": traffic_run::summary(&run),
        "throughput": kpis,
        "csv": paths,
        "figures": figs,
    });
    let interrupted = || -> anyhow::Result<()> {
        if run.interrupted {
            return Err(Interrupted(format!(
                "interrupted at {:.1} s simulated: the tables, summary and run log hold the run up to then",
                t.world.time
            ))
            .into());
        }
        Ok(())
    };
    let Some(summary_path) = write_summary(scenario, dir, &all, json)? else {
        return interrupted();
    };
    print!("{}", traffic_run::summary_text(&run));
    println!();
    print!("{}", narrows::throughput::kpi::text(&kpis));
    println!("\ntables: {}", paths.join(", "));
    if !figs.is_empty() {
        println!("figures: {}", dir.join("figures").display());
    }
    if let Some((p, st)) = &run.run_log {
        println!(
            "run log: {} ({} samples, {} messages; `narrows inspect` summarises it)",
            p.display(),
            st.samples,
            st.messages
        );
    }
    println!("summary: {}", summary_path.display());
    interrupted()
}

fn manoeuvres(scenario: &Scenario, dir: &Path, json: bool, figures: bool) -> anyhow::Result<()> {
    let name = &scenario.file.scenario.name;
    let results = scenario.run()?;
    let mut summary = Vec::with_capacity(results.len());
    for (case, report) in &results {
        let p = dir.join(format!("{case}.csv"));
        write_track(&p, report.track())?;
        summary.push(serde_json::json!({ "case": case, "track_csv": p.display().to_string(), "result": report.to_json() }));
    }
    let figs = if figures {
        let cases: Vec<_> = results
            .iter()
            .map(|(c, r)| (c.clone(), r.track()))
            .collect();
        draw_all(&plots::manoeuvre_figures(name, &cases), dir)?
    } else {
        Vec::new()
    };
    if json {
        println!(
            "{}",
            serde_json::to_string_pretty(
                &serde_json::json!({ "scenario": name, "cases": summary, "figures": figs })
            )?
        );
        return Ok(());
    }
    println!("scenario {name}: {}\n", scenario.file.scenario.description);
    for (case, report) in &results {
        println!("== {case}");
        print!("{}", report.table());
        println!("track: {}\n", dir.join(format!("{case}.csv")).display());
    }
    // Side-by-side tactical diameters when the scenario compares turning circles.
    let turns: Vec<_> = results
        .iter()
        .filter_map(|(c, r)| match r {
            Report::Turning(t) => Some((c, t)),
            _ => None,
        })
        .collect();
    if turns.len() >= 2 {
        let base = turns[0].1.tactical_diameter_m;
        println!("tactical diameter relative to '{}':", turns[0].0);
        for (c, t) in &turns {
            println!(
                "  {:<24} {:>9.1} m  {:>6.2} L  ratio {:.3}",
                c,
                t.tactical_diameter_m,
                t.tactical_diameter_l,
                t.tactical_diameter_m / base
            );
        }
    }
    if !figs.is_empty() {
        println!("figures: {}", dir.join("figures").display());
    }
    Ok(())
}
