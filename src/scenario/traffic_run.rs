//! Running a traffic scenario, and its outputs: the tracks (CSV, one row per vessel per record
//! interval), the transits (one row per arrival), the events, and the summary (JSON without
//! wall times, so that it is byte-identical for the same inputs; the text summary adds them).

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use serde_json::{Value, json};

use super::Scenario;
use crate::error::Error;
use crate::record::mcap::{RecordOptions, RecordStats, Recorder};
use crate::throughput::{Observer, Settings};
use crate::traffic::{Traffic, Transit};
use crate::units::{ms_to_kn, rps_to_rpm};
use crate::water::Waterway;
use crate::world::EventKind;

/// A finished traffic run.
#[derive(Debug, Clone)]
pub struct TrafficRun {
    pub traffic: Traffic,
    pub steps: u64,
    pub wall_s: f64,
    /// The tracks, CSV.
    pub tracks_csv: String,
    /// Each vessel's recorded positions [north, east], by world id, with its name.
    pub paths: std::collections::BTreeMap<usize, (String, Vec<[f64; 2]>)>,
    /// The run was stopped (SIGINT or SIGTERM) before its end.
    pub interrupted: bool,
    /// The run log, if one was recorded: its path and what it holds.
    pub run_log: Option<(PathBuf, RecordStats)>,
    /// The encounters, queues and stations watched through the run.
    pub observer: Observer,
}

/// Where to record a run log, and how often.
#[derive(Debug, Clone)]
pub struct RunLog {
    pub path: PathBuf,
    /// Samples per simulated second.
    pub hz: f64,
}

pub const TRACKS_HEADER: &str = "t_s,id,vessel,x_m,y_m,heading_deg,speed_kn,rudder_deg,rpm,ukc_m,squat_m,cross_track_m,lat_deg,lon_deg";

/// Append the tracks' rows of the world's present state.
fn record(
    t: &Traffic,
    out: &mut String,
    paths: &mut std::collections::BTreeMap<usize, (String, Vec<[f64; 2]>)>,
) {
    let w = &t.world;
    let origin = match &w.waterway {
        Waterway::Fairway(f) => f.fairway.origin,
        _ => None,
    };
    for (i, v) in w.vessels.iter().enumerate() {
        paths
            .entry(w.ids[i])
            .or_insert_with(|| (v.name.clone(), Vec::new()))
            .1
            .push([v.state[0], v.state[1]]);
        let xt = w.helms[i].route().map_or(0.0, |r| r.cross_track_m);
        let _ = write!(
            out,
            "{:.1},{},{},{:.2},{:.2},{:.3},{:.3},{:.2},{:.2},{:.3},{:.4},{:.2}",
            w.time,
            w.ids[i],
            v.name,
            v.state[0],
            v.state[1],
            v.state[2].to_degrees().rem_euclid(360.0),
            ms_to_kn(v.speed()),
            v.rudder.to_degrees(),
            rps_to_rpm(v.rps),
            w.felt[i].ukc_m,
            v.sensed.squat.max_m(),
            xt
        );
        match origin {
            Some(o) => {
                let g = o.to_geodetic([v.state[0], v.state[1]]);
                let _ = writeln!(out, ",{:.7},{:.7}", g.lat_deg, g.lon_deg);
            }
            None => out.push_str(",,\n"),
        }
    }
}

impl Scenario {
    /// The run log's settings for this scenario: its epoch, and the metadata record (the
    /// scenario file, its seed, the narrows version and git revision, the rate and step).
    pub fn record_options(&self, hz: f64) -> RecordOptions {
        let s = &self.file.scenario;
        let epoch = s.epoch.unwrap_or_else(super::epoch::default_epoch);
        let mut m = BTreeMap::new();
        m.insert("scenario".to_string(), self.text.clone());
        m.insert("scenario_name".to_string(), s.name.clone());
        m.insert("scenario_source".to_string(), self.source.clone());
        if let Some(t) = &self.file.traffic {
            m.insert("seed".to_string(), t.seed.to_string());
        }
        m.insert("epoch".to_string(), epoch.to_string());
        m.insert("dt_s".to_string(), s.dt_s.to_string());
        m.insert("record_hz".to_string(), hz.to_string());
        m.insert(
            "narrows_version".to_string(),
            env!("CARGO_PKG_VERSION").to_string(),
        );
        m.insert(
            "git_revision".to_string(),
            env!("NARROWS_GIT_REVISION").to_string(),
        );
        RecordOptions {
            hz,
            // Checked when the scenario was read.
            epoch_ns: super::epoch::unix_ns(&epoch).unwrap_or(0),
            metadata: m,
        }
    }

    /// Run a traffic scenario to its end.
    pub fn run_traffic(&self) -> Result<TrafficRun, Error> {
        self.run_traffic_logged(None, &AtomicBool::new(false))
    }

    /// Run a traffic scenario to its end, or until `stop` is set, recording the run log `log`
    /// if one is asked for. The log is finished whatever ends the run: its end, `stop`, or a
    /// failure (which is then returned).
    pub fn run_traffic_logged(
        &self,
        log: Option<&RunLog>,
        stop: &AtomicBool,
    ) -> Result<TrafficRun, Error> {
        self.run_traffic_with(log, stop, false)
    }

    /// As [`Self::run_traffic_logged`]; with `drop_diverged`, a vessel whose model diverges
    /// is taken out of the world and the run goes on ([`crate::traffic::Setup`]).
    pub fn run_traffic_with(
        &self,
        log: Option<&RunLog>,
        stop: &AtomicBool,
        drop_diverged: bool,
    ) -> Result<TrafficRun, Error> {
        let mut traffic = self.prepare_traffic()?;
        traffic.setup.drop_diverged = drop_diverged;
        let spec = self.file.throughput.unwrap_or_default();
        let mut observer = Observer::new(
            &traffic,
            Settings {
                encounter_range_m: spec.encounter_range_m,
                sample_interval_s: self.file.output.record_interval_s,
            },
        );
        let mut recorder = match log {
            Some(l) => Some(Recorder::create(
                &l.path,
                &self.record_options(l.hz),
                &traffic.world.waterway,
            )?),
            None => None,
        };
        let dt = self.file.scenario.dt_s;
        let every = ((self.file.output.record_interval_s / dt).round() as u64).max(1);
        let mut tracks = String::from(TRACKS_HEADER);
        tracks.push('\n');
        let mut paths = std::collections::BTreeMap::new();
        let start = Instant::now();
        let mut steps = 0u64;
        let mut interrupted = false;
        let mut failure = None;
        if let Some(r) = recorder.as_mut() {
            failure = r.observe(&traffic.world).err();
        }
        while failure.is_none() && !traffic.done() {
            if stop.load(Ordering::Relaxed) {
                interrupted = true;
                break;
            }
            if let Err(e) = traffic.step_observed(|t| observer.observe(t)) {
                failure = Some(e);
                break;
            }
            steps += 1;
            if steps.is_multiple_of(every) {
                record(&traffic, &mut tracks, &mut paths);
            }
            if let Some(r) = recorder.as_mut()
                && let Err(e) = r.observe(&traffic.world)
            {
                failure = Some(e);
            }
        }
        let run_log = match recorder {
            Some(r) if matches!(failure, Some(Error::Input(_))) => {
                r.discard();
                None
            }
            Some(r) => {
                let path = r.path().to_path_buf();
                Some((path, r.finish()?))
            }
            None => None,
        };
        if let Some(e) = failure {
            return Err(e);
        }
        Ok(TrafficRun {
            traffic,
            steps,
            wall_s: start.elapsed().as_secs_f64(),
            tracks_csv: tracks,
            paths,
            interrupted,
            run_log,
            observer,
        })
    }
}

fn opt(x: Option<f64>) -> String {
    x.map_or(String::new(), |v| format!("{v:.1}"))
}

/// One row per arrival.
pub fn transits_csv(t: &Traffic) -> String {
    let mut s = String::from(
        "vessel,id,ship,from,to,status,due_s,entered_s,arrived_s,wait_s,transit_s,ideal_s,route_m,min_ukc_m,max_squat_m,max_cross_track_m,max_off_lane_of_width,max_rudder_deg\n",
    );
    for r in &t.transits {
        let wait = r.wait_s();
        let transit = r.entered_s.zip(r.arrived_s).map(|(e, a)| a - e);
        let _ = writeln!(
            s,
            "{},{},{},{},{},{},{:.1},{},{},{},{},{:.1},{:.1},{},{:.4},{:.2},{:.3},{:.2}",
            r.vessel,
            r.id.map_or(String::new(), |i| i.to_string()),
            r.ship,
            r.from,
            r.to,
            r.status(),
            r.due_s,
            opt(r.entered_s),
            opt(r.arrived_s),
            opt(wait),
            opt(transit),
            r.ideal_s,
            r.route_m,
            if r.min_ukc_m.is_finite() {
                format!("{:.3}", r.min_ukc_m)
            } else {
                String::new()
            },
            r.max_squat_m,
            r.max_cross_track_m,
            r.max_off_lane_of_width,
            r.max_rudder_deg
        );
    }
    s
}

/// One row per event.
pub fn events_csv(t: &Traffic) -> String {
    let mut s = String::from("kind,vessel,other,start_s,duration_s,x_m,y_m,encounter\n");
    let name = |id: usize| t.transit_of(id).vessel.clone();
    for e in &t.world.events.events {
        let _ = writeln!(
            s,
            "{},{},{},{:.1},{:.1},{:.1},{:.1},{}",
            e.kind.name(),
            name(e.vessel),
            e.other.map_or(String::new(), name),
            e.start_s,
            e.duration_s,
            e.position_m[0],
            e.position_m[1],
            e.encounter.map_or("", |c| c.name())
        );
    }
    s
}

/// The run's summary, as JSON.
pub fn summary(run: &TrafficRun) -> Value {
    let t = &run.traffic;
    let count = |status: &str| t.transits.iter().filter(|r| r.status() == status).count();
    let events = t.world.events.counts();
    let by_kind: serde_json::Map<String, Value> = EventKind::ALL
        .iter()
        .zip(events)
        .map(|(k, n)| (k.name().to_string(), json!(n)))
        .collect();
    let validity: Vec<Value> = t
        .validity()
        .exceeded()
        .map(|(m, e)| json!({ "model": m.name(), "steps": e.steps, "time_s": e.time_s, "inputs": e.inputs_text() }))
        .collect();
    let transit_times: Vec<f64> = t
        .transits
        .iter()
        .filter_map(|r| r.entered_s.zip(r.arrived_s).map(|(e, a)| a - e))
        .collect();
    let mean = |x: &[f64]| {
        if x.is_empty() {
            Value::Null
        } else {
            json!(x.iter().sum::<f64>() / x.len() as f64)
        }
    };
    let waits: Vec<f64> = t.transits.iter().filter_map(Transit::wait_s).collect();
    json!({
        "simulated_s": t.world.time,
        "steps": run.steps,
        "vessel_steps": t.vessel_steps,
        "arrivals": t.transits.len(),
        "entered": t.transits.iter().filter(|r| r.entered_s.is_some()).count(),
        "arrived": count("arrived"),
        "under_way": count("under_way"),
        "stranded": count("stranded"),
        "waiting": count("waiting"),
        "mean_transit_s": mean(&transit_times),
        "mean_wait_s": mean(&waits),
        "max_wait_s": waits.iter().copied().fold(0.0, f64::max),
        "events": by_kind,
        "pair_steps": t.world.pair_counts,
        "validity": validity,
        "interrupted": run.interrupted,
        "run_log": run.run_log.as_ref().map(|(p, st)| json!({
            "path": p.display().to_string(),
            "samples": st.samples,
            "messages": st.messages,
        })),
    })
}

/// The summary as text, with wall time and speed-up.
pub fn summary_text(run: &TrafficRun) -> String {
    let t = &run.traffic;
    let v = summary(run);
    let sim = t.world.time;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{} arrivals in {:.0} s simulated: {} entered, {} arrived, {} under way, {} stranded, {} waiting to enter",
        v["arrivals"], sim, v["entered"], v["arrived"], v["under_way"], v["stranded"], v["waiting"]
    );
    if let Some(m) = v["mean_transit_s"].as_f64() {
        let _ = writeln!(
            s,
            "mean transit {:.0} s, mean wait to enter {:.0} s (longest {:.0} s)",
            m,
            v["mean_wait_s"].as_f64().unwrap_or(0.0),
            v["max_wait_s"].as_f64().unwrap_or(0.0)
        );
    }
    let ev: Vec<String> = EventKind::ALL
        .iter()
        .map(|k| format!("{} {}", v["events"][k.name()], k.name()))
        .collect();
    let _ = writeln!(s, "events: {}", ev.join(", "));
    let p = t.world.pair_counts;
    let _ = writeln!(
        s,
        "pair-steps: {} encounter, {} overtaking (Varyani forces); {} crossing, {} out of range (no force)",
        p.encounter, p.overtaking, p.crossing, p.out_of_range
    );
    for (m, e) in t.validity().exceeded() {
        let _ = writeln!(
            s,
            "outside the box: {} ({}) in {} vessel-steps, {:.1} s",
            m.name(),
            e.inputs_text(),
            e.steps,
            e.time_s
        );
    }
    let rate = if run.wall_s > 0.0 {
        t.vessel_steps as f64 / run.wall_s
    } else {
        0.0
    };
    let _ = writeln!(
        s,
        "wall time {:.2} s: {:.0}x real time, {:.0} vessel-steps/s",
        run.wall_s,
        sim / run.wall_s.max(1e-9),
        rate
    );
    s
}
