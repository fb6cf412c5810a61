//! Running a vessel scenario: step each world for its duration, record every vessel, and
//! summarise what happened (extremes, events, validity exceedances).

use std::time::Instant;

use serde_json::{Value, json};

use super::Scenario;
use super::vessels::Prepared;
use crate::error::Error;
use crate::interaction::bank::norrbin;
use crate::record::series::Series;
use crate::world::World;

/// One world's run.
pub struct VesselRun {
    pub variant: Option<String>,
    pub world: World,
    pub series: Vec<Series>,
    /// Wall time of the stepping, s.
    pub wall_s: f64,
    pub steps: u64,
}

impl VesselRun {
    /// The file-name prefix of this run's outputs: `variant-` or nothing.
    pub fn prefix(&self) -> String {
        self.variant
            .as_ref()
            .map_or(String::new(), |v| format!("{v}-"))
    }
    /// A label for this run's vessel `i` in a figure legend.
    pub fn label(&self, i: usize) -> String {
        match &self.variant {
            Some(v) => format!("{} ({v})", self.series[i].vessel),
            None => self.series[i].vessel.clone(),
        }
    }
}

impl Scenario {
    /// Warnings the run's options call for (printed and put in the summary).
    pub fn warnings(&self) -> Vec<String> {
        let mut w = Vec::new();
        if self.file.models.sloped_bank_factors {
            w.push(format!(
                "{}: {}",
                self.source,
                norrbin::SLOPED_FACTORS_WARNING
            ));
        }
        w
    }

    /// Run every world of a vessel scenario.
    pub fn run_vessels(&self) -> Result<Vec<VesselRun>, Error> {
        let extra = &self.file.output.squat_formulas;
        let mut runs = Vec::new();
        for Prepared {
            variant,
            mut world,
            steps,
            record_every,
        } in self.prepare_vessels()?
        {
            let mut series: Vec<Series> = world
                .vessels
                .iter()
                .map(|v| Series::new(&v.name, &v.ship.name, extra))
                .collect();
            for (i, s) in series.iter_mut().enumerate() {
                s.record(&world, i);
            }
            let t0 = Instant::now();
            for k in 1..=steps {
                world.step()?;
                if k % record_every == 0 || k == steps {
                    for (i, s) in series.iter_mut().enumerate() {
                        s.record(&world, i);
                    }
                }
            }
            runs.push(VesselRun {
                variant,
                world,
                series,
                wall_s: t0.elapsed().as_secs_f64(),
                steps,
            });
        }
        Ok(runs)
    }
}

fn max_abs(s: &Series, f: impl Fn(&crate::record::series::Row) -> f64) -> f64 {
    s.rows.iter().map(|r| f(r).abs()).fold(0.0, f64::max)
}

/// Vessel-steps per second of wall time.
pub fn vessel_steps_per_s(run: &VesselRun) -> f64 {
    let n = run.steps as f64 * run.world.vessels.len() as f64;
    if run.wall_s > 0.0 {
        n / run.wall_s
    } else {
        0.0
    }
}

/// The summary of a run, as JSON with units in the keys.
pub fn summary(run: &VesselRun) -> Value {
    let w = &run.world;
    let vessels: Vec<Value> = w
        .vessels
        .iter()
        .zip(&run.series)
        .enumerate()
        .map(|(i, (v, s))| {
            let last = s.rows.last();
            let validity: Vec<Value> = v
                .validity
                .exceeded()
                .map(|(m, e)| {
                    json!({ "model": m.name(), "steps": e.steps, "time_s": e.time_s, "inputs": e.inputs_text() })
                })
                .collect();
            let events: Vec<Value> = w
                .events
                .events
                .iter()
                .filter(|e| e.vessel == i || e.other == Some(i))
                .map(|e| {
                    json!({
                        "kind": e.kind.name(),
                        "start_s": e.start_s,
                        "duration_s": e.duration_s,
                        "with": e.other.map(|o| if o == i { w.vessels[e.vessel].name.clone() } else { w.vessels[o].name.clone() }),
                    })
                })
                .collect();
            json!({
                "vessel": v.name,
                "ship": v.ship.name,
                "final": last.map(|r| json!({
                    "x_m": r.x_m, "y_m": r.y_m, "heading_deg": r.heading_deg,
                    "speed_kn": r.speed_kn, "offset_m": r.offset_m,
                })),
                "max_squat_m": max_abs(s, |r| r.squat_m),
                "max_sinkage_m": max_abs(s, |r| r.sinkage_m),
                "min_ukc_m": s.rows.iter().map(|r| r.ukc_m).fold(f64::INFINITY, f64::min),
                "max_bank_sway_n": max_abs(s, |r| r.y_bank_n),
                "max_bank_yaw_nm": max_abs(s, |r| r.n_bank_nm),
                "max_ship_sway_n": max_abs(s, |r| r.y_ships_n),
                "max_ship_yaw_nm": max_abs(s, |r| r.n_ships_nm),
                "max_offset_m": max_abs(s, |r| r.offset_m),
                "stranded": w.stranded[i],
                "events": events,
                "validity": validity,
            })
        })
        .collect();
    // No wall times here: the summary is an output, and outputs are byte-identical for the
    // same inputs. The text summary prints the speed.
    json!({
        "variant": run.variant,
        "simulated_s": w.time,
        "steps": run.steps,
        "vessels": vessels,
    })
}

/// The summary as a text table.
pub fn summary_text(run: &VesselRun) -> String {
    let j = summary(run);
    let mut s = String::new();
    if let Some(v) = &run.variant {
        s.push_str(&format!("== variant {v}\n"));
    }
    s.push_str(&format!(
        "{:.1} s simulated in {} steps, {:.3} s wall ({:.2e} vessel-steps/s)\n",
        run.world.time,
        run.steps,
        run.wall_s,
        vessel_steps_per_s(run)
    ));
    for v in j["vessels"].as_array().into_iter().flatten() {
        let f = |k: &str| v[k].as_f64().unwrap_or(f64::NAN);
        let mut line = format!(
            "  {} ({}): max squat {:.3} m, min UKC {:.3} m",
            v["vessel"].as_str().unwrap_or(""),
            v["ship"].as_str().unwrap_or(""),
            f("max_squat_m"),
            f("min_ukc_m"),
        );
        if !matches!(run.world.waterway, crate::water::Waterway::Open { .. }) {
            line.push_str(&format!(
                ", max bank Y {:.1} kN N {:.2} MN m, max offset {:.1} m",
                f("max_bank_sway_n") / 1e3,
                f("max_bank_yaw_nm") / 1e6,
                f("max_offset_m"),
            ));
        }
        if run.world.vessels.len() > 1 {
            line.push_str(&format!(
                ", max ship-ship Y {:.1} kN N {:.2} MN m",
                f("max_ship_sway_n") / 1e3,
                f("max_ship_yaw_nm") / 1e6,
            ));
        }
        s.push_str(&line);
        s.push('\n');
        if v["stranded"].as_bool() == Some(true) {
            s.push_str("    stranded on the bank (stopped at the first bank contact)\n");
        }
        for e in v["events"].as_array().into_iter().flatten() {
            s.push_str(&format!(
                "    event {} at {:.1} s for {:.1} s{}\n",
                e["kind"].as_str().unwrap_or(""),
                e["start_s"].as_f64().unwrap_or(0.0),
                e["duration_s"].as_f64().unwrap_or(0.0),
                e["with"]
                    .as_str()
                    .map_or(String::new(), |o| format!(" with {o}"))
            ));
        }
        let val = v["validity"].as_array().cloned().unwrap_or_default();
        if val.is_empty() {
            s.push_str("    every model inside its validity box\n");
        }
        for e in val {
            s.push_str(&format!(
                "    outside the box: {} ({}) in {} steps, {:.1} s\n",
                e["model"].as_str().unwrap_or(""),
                e["inputs"].as_str().unwrap_or(""),
                e["steps"],
                e["time_s"].as_f64().unwrap_or(0.0)
            ));
        }
    }
    s
}
