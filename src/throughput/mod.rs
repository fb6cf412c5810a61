//! Harbour throughput and risk studies (README "Harbour throughput and risk studies"): a traffic scenario run
//! for some hours, in independent replications on every core, turned into the tables and
//! KPIs that port authorities use.
//!
//! - [`observe`]: the encounters, queues and stations watched step by step;
//! - [`tables`]: the event table (OpenTNSim's columns), the transit, encounter and queue rows,
//!   to Parquet and CSV;
//! - [`kpi`]: the KPIs per vessel class and per reach, and the IWRAP-style estimate;
//! - [`plots`]: time-distance diagrams, queue lengths, the near-miss heat map and the
//!   transit-time distributions.
//!
//! A scenario's `[throughput]` table sets the study (all optional):
//!
//! ```toml
//! [throughput]
//! replications = 4              # independent runs, seeds seed, seed + 1, ...
//! encounter_range_m = 1852.0    # a pair within this is an encounter (observe)
//! net_ukc_limit_m = 0.5         # a transit whose net UKC falls below this is an exceedance
//! [throughput.causation]        # IWRAP causation factors (kpi); these are the defaults
//! head_on = 0.5e-4
//! overtaking = 1.1e-4
//! crossing = 1.3e-4
//! ```
//!
//! A vessel whose hull model diverges is taken out of its replication, which goes on; its
//! transit says `diverged`, with the reason, and the KPIs count it.
//!
//! Replication r draws its arrivals with the master seed plus r (the traffic's streams are
//! independent ChaCha12 streams of that seed, [`crate::traffic::arrivals`]): replication 0 is
//! the scenario as `narrows run` runs it. The replications run on rayon's threads, each on
//! its own world; their results are gathered in replication order, so every output is the
//! same for any number of threads.

pub mod kpi;
pub mod observe;
pub mod plots;
pub mod tables;

use std::sync::atomic::AtomicBool;

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::error::{Checker, Error, InputError};
use crate::scenario::Scenario;
use crate::scenario::traffic_run::TrafficRun;
use crate::traffic::Transit;
use crate::world::Event;

pub use observe::{ENCOUNTER_RANGE_M, Observer, Settings};

/// The most replications a study may ask for.
pub const MAX_REPLICATIONS: usize = 10_000;

/// A scenario's `[throughput]` table.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ThroughputSpec {
    #[serde(default = "default_replications")]
    pub replications: usize,
    #[serde(default = "default_range")]
    pub encounter_range_m: f64,
    /// The net UKC (after squat) below which a transit counts as a UKC exceedance, m. A
    /// choice, and an input: 0.5 m, a common net-UKC floor for harbour areas.
    #[serde(default = "default_ukc_limit")]
    pub net_ukc_limit_m: f64,
    #[serde(default)]
    pub causation: Causation,
}

/// IALA IWRAP causation factors: the share of collision candidates that collide
/// (README "Harbour throughput and risk studies"). They depend on the location, so they are inputs; the defaults
/// are the commonly quoted ones.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Causation {
    #[serde(default = "default_head_on")]
    pub head_on: f64,
    #[serde(default = "default_overtaking")]
    pub overtaking: f64,
    #[serde(default = "default_crossing")]
    pub crossing: f64,
}

fn default_replications() -> usize {
    4
}
fn default_range() -> f64 {
    ENCOUNTER_RANGE_M
}
fn default_ukc_limit() -> f64 {
    0.5
}
fn default_head_on() -> f64 {
    0.5e-4
}
fn default_overtaking() -> f64 {
    1.1e-4
}
fn default_crossing() -> f64 {
    1.3e-4
}

impl Default for Causation {
    fn default() -> Self {
        Causation {
            head_on: default_head_on(),
            overtaking: default_overtaking(),
            crossing: default_crossing(),
        }
    }
}

impl Default for ThroughputSpec {
    fn default() -> Self {
        ThroughputSpec {
            replications: default_replications(),
            encounter_range_m: default_range(),
            net_ukc_limit_m: default_ukc_limit(),
            causation: Causation::default(),
        }
    }
}

impl ThroughputSpec {
    /// The spec checked, with `source` the scenario file.
    pub fn check(&self, source: &str) -> Result<(), InputError> {
        let c = Checker { source };
        if self.replications == 0 || self.replications > MAX_REPLICATIONS {
            return Err(InputError::new(
                source,
                "throughput.replications",
                format!(
                    "{} replications; give 1 to {MAX_REPLICATIONS}",
                    self.replications
                ),
                "replications = 4",
            ));
        }
        c.positive("throughput.encounter_range_m", self.encounter_range_m)?;
        c.finite("throughput.net_ukc_limit_m", self.net_ukc_limit_m)?;
        for (k, v) in [
            ("head_on", self.causation.head_on),
            ("overtaking", self.causation.overtaking),
            ("crossing", self.causation.crossing),
        ] {
            c.within(&format!("throughput.causation.{k}"), v, 0.0, 1.0)?;
        }
        Ok(())
    }
}

/// One replication's results.
#[derive(Debug, Clone)]
pub struct Replication {
    pub index: usize,
    pub seed: u64,
    /// Simulated time, s.
    pub simulated_s: f64,
    pub transits: Vec<Transit>,
    /// The world's events (vessels by world id).
    pub events: Vec<Event>,
    /// The arrival (index into `transits`) of each world id.
    pub arrival_of: Vec<usize>,
    pub observer: Observer,
    pub vessel_steps: u64,
    pub wall_s: f64,
}

impl Replication {
    /// The results of traffic run `run`, replication `index` of seed `seed`.
    pub fn of(index: usize, seed: u64, run: &TrafficRun) -> Replication {
        let t = &run.traffic;
        Replication {
            index,
            seed,
            simulated_s: t.world.time,
            transits: t.transits.clone(),
            events: t.world.events.events.clone(),
            arrival_of: t.arrival_of.clone(),
            observer: run.observer.clone(),
            vessel_steps: t.vessel_steps,
            wall_s: run.wall_s,
        }
    }

    /// The transit of world id `id`.
    pub fn transit_of(&self, id: usize) -> &Transit {
        &self.transits[self.arrival_of[id]]
    }
}

/// A throughput study: the scenario, its settings and its replications.
#[derive(Debug, Clone)]
pub struct Study {
    pub spec: ThroughputSpec,
    pub hours: f64,
    pub replications: Vec<Replication>,
    pub fairway: std::sync::Arc<crate::water::FairwayWater>,
    pub wall_s: f64,
}

impl Study {
    /// The study of one traffic run of `scenario` (replication 0): the KPIs `narrows run`
    /// prints.
    pub fn of_run(scenario: &Scenario, run: &TrafficRun) -> Result<Study, InputError> {
        let spec = scenario.file.throughput.unwrap_or_default();
        spec.check(&scenario.source)?;
        let fairway = match &run.traffic.world.waterway {
            crate::water::Waterway::Fairway(f) => f.clone(),
            _ => unreachable!("a traffic scenario runs on a fairway"),
        };
        let seed = scenario.file.traffic.as_ref().map_or(0, |t| t.seed);
        Ok(Study {
            spec,
            hours: run.traffic.world.time / 3600.0,
            replications: vec![Replication::of(0, seed, run)],
            fairway,
            wall_s: run.wall_s,
        })
    }
}

/// The scenario for replication `r`: its seed moved on by `r`, its duration `hours`.
pub fn replication_scenario(scenario: &Scenario, hours: f64, r: usize) -> Scenario {
    let mut s = scenario.clone();
    s.file.scenario.duration_s = Some(hours * 3600.0);
    if let Some(t) = s.file.traffic.as_mut() {
        t.seed = t.seed.wrapping_add(r as u64);
    }
    s
}

/// Run a throughput study: `replications` runs of `hours` each (the scenario's own when
/// none), on rayon's threads.
pub fn run(
    scenario: &Scenario,
    hours: Option<f64>,
    replications: Option<usize>,
    stop: &AtomicBool,
) -> Result<Study, Error> {
    run_with(scenario, hours, replications, stop, &|| {})
}

/// As [`run`], calling `done` as each replication finishes (a progress bar's tick).
pub fn run_with(
    scenario: &Scenario,
    hours: Option<f64>,
    replications: Option<usize>,
    stop: &AtomicBool,
    done: &(dyn Fn() + Sync),
) -> Result<Study, Error> {
    let src = scenario.source.as_str();
    if scenario.file.traffic.is_none() {
        return Err(InputError::new(
            src,
            "traffic",
            "a throughput study runs a traffic scenario, and this one has no [traffic]",
            "give a scenario with [traffic] and [water] fairway (fairways/harbour/hour.toml)",
        )
        .into());
    }
    let mut spec = scenario.file.throughput.unwrap_or_default();
    if let Some(r) = replications {
        spec.replications = r;
    }
    spec.check(src)?;
    let hours = match hours {
        Some(h) => {
            Checker { source: "--hours" }.within("", h, 1e-3, 1e4)?;
            h
        }
        None => scenario.file.scenario.duration_s.unwrap_or(3600.0) / 3600.0,
    };
    // Bad input shows before any thread starts: replication 0 is prepared once here.
    let first = replication_scenario(scenario, hours, 0);
    let fairway = match first.prepare_traffic()?.world.waterway {
        crate::water::Waterway::Fairway(f) => f,
        _ => unreachable!("a traffic scenario runs on a fairway"),
    };
    let start = std::time::Instant::now();
    let replications = (0..spec.replications)
        .into_par_iter()
        .map(|r| {
            let s = replication_scenario(scenario, hours, r);
            let seed = s.file.traffic.as_ref().map_or(0, |t| t.seed);
            let run = s.run_traffic_with(None, stop, true)?;
            done();
            Ok(Replication::of(r, seed, &run))
        })
        .collect::<Result<Vec<_>, Error>>()?;
    Ok(Study {
        spec,
        hours,
        replications,
        fairway,
        wall_s: start.elapsed().as_secs_f64(),
    })
}

/// The files a study writes into its directory, each through a temporary file renamed into
/// place: the four tables (Parquet and CSV), `kpis.json`, and the figures (unless
/// `figures` is false). Returns their paths.
pub fn write(
    study: &Study,
    scenario: &Scenario,
    dir: &std::path::Path,
    figures: bool,
) -> Result<Vec<std::path::PathBuf>, Error> {
    let seed = scenario
        .file
        .traffic
        .as_ref()
        .map_or(0, |t| t.seed)
        .to_string();
    let (hours, reps) = (
        study.hours.to_string(),
        study.replications.len().to_string(),
    );
    let meta = [
        ("narrows_version", env!("CARGO_PKG_VERSION")),
        ("scenario", scenario.text.as_str()),
        ("scenario_source", scenario.source.as_str()),
        ("seed", seed.as_str()),
        ("hours", hours.as_str()),
        ("replications", reps.as_str()),
    ];
    let mut paths = Vec::new();
    for (stem, table) in [
        ("events", tables::events(study)),
        ("transits", tables::transits(study)),
        ("encounters", tables::encounters(study)),
        ("queue", tables::queue(study)),
    ] {
        let csv = dir.join(format!("{stem}.csv"));
        crate::record::csv::write_atomic(&csv, table.to_csv().as_bytes())?;
        let parquet = dir.join(format!("{stem}.parquet"));
        table.write_parquet(&parquet, &meta)?;
        paths.extend([parquet, csv]);
    }
    let k = kpi::kpis(study);
    let json = serde_json::to_string_pretty(&k).map_err(|e| {
        Error::io(
            "encoding kpis.json".to_string(),
            std::io::Error::other(e.to_string()),
        )
    })?;
    let kp = dir.join("kpis.json");
    crate::record::csv::write_atomic(&kp, json.as_bytes())?;
    paths.push(kp);
    if figures {
        let name = &scenario.file.scenario.name;
        for f in plots::figures(study, name) {
            paths.extend(crate::record::figures::render(&f, &dir.join("figures"))?);
        }
    }
    Ok(paths)
}
