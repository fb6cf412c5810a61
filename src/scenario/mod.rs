//! Scenario files (TOML): one format for every run (README "Models and their sources").
//!
//! This first version holds what a single-vessel study needs: the simulation settings and a
//! list of standard manoeuvres, each with its ship, water and orders. Later issues add
//! fairways, traffic and interaction models to the same format. Unknown keys are errors; the
//! defaults are written down here, in one place:
//! - `dt_s = 0.1`, `integrator = "rk4"`, `validity_policy = "clamp"`,
//!   `shallow_water_factors = "stable"` (the thesis's chapter 4 cases set `"full"`, its method);
//! - a manoeuvre's speed is its ship's design speed, its water deep, its rudder 35 deg
//!   (turning), 10 deg (initial turning, 10/10 zig-zag).
//!
//! ```toml
//! [scenario]
//! name = "thesis-fig-4-3"
//! dt_s = 0.05
//!
//! [[manoeuvre]]
//! name = "deep"
//! kind = "turning"
//! ship = "thesis"       # a bundled name, or a path relative to the scenario file
//! rudder_deg = 20.0
//!
//! [[manoeuvre]]
//! name = "shallow"
//! kind = "turning"
//! ship = "thesis"
//! rudder_deg = 20.0
//! h_over_t = 1.2
//! ```

pub mod epoch;
pub mod plots;
pub mod run;
pub mod traffic;
pub mod traffic_run;
pub mod vessels;

use std::path::{Path, PathBuf};
use std::sync::Arc;

use serde::{Deserialize, Serialize};

use crate::error::{Checker, Error, InputError};
use crate::fairway::Fairway;
use crate::interaction::Models;
use crate::manoeuvre::report::Report;
use crate::manoeuvre::{self, Kind, Orders, Setup, Sources};
use crate::ship::shallow::kijima::FactorSet;
use crate::ship::{Integrator, ModelOptions, Ship, library};
use crate::water::FairwayWater;

use crate::units::kn_to_ms;
use crate::validity::ValidityPolicy;
pub use vessels::{ChannelSpec, OutputSpec, VariantSpec, VesselSpec, WaterSpec};

/// The bundled default scenario: an hour of traffic in the bundled harbour. Its fairway is
/// bundled too, so that it runs from any directory.
pub const DEFAULT_NAME: &str = "fairways/harbour/hour.toml";
pub const DEFAULT_TEXT: &str = include_str!("../../fairways/harbour/hour.toml");
const DEFAULT_FAIRWAY: (&str, &str) = (
    "fairways/harbour/fairway.geojson",
    include_str!("../../fairways/harbour/fairway.geojson"),
);

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    pub scenario: Settings,
    #[serde(default)]
    pub models: Models,
    #[serde(default, rename = "manoeuvre")]
    pub manoeuvres: Vec<ManoeuvreSpec>,
    #[serde(default)]
    pub water: WaterSpec,
    #[serde(default, rename = "vessel")]
    pub vessels: Vec<VesselSpec>,
    #[serde(default, rename = "variant")]
    pub variants: Vec<VariantSpec>,
    #[serde(default)]
    pub traffic: Option<traffic::TrafficSpec>,
    /// A throughput study's settings ([`crate::throughput`]).
    #[serde(default)]
    pub throughput: Option<crate::throughput::ThroughputSpec>,
    #[serde(default)]
    pub output: OutputSpec,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Settings {
    pub name: String,
    #[serde(default)]
    pub description: String,
    #[serde(default = "default_dt")]
    pub dt_s: f64,
    #[serde(default)]
    pub integrator: Integrator,
    #[serde(default)]
    pub validity_policy: ValidityPolicy,
    #[serde(default)]
    pub shallow_water_factors: FactorSet,
    /// Simulated time of a vessel scenario, s.
    #[serde(default)]
    pub duration_s: Option<f64>,
    /// The calendar time at simulated time 0, for the run log (default
    /// [`epoch::DEFAULT_EPOCH`]).
    #[serde(default)]
    pub epoch: Option<toml::value::Datetime>,
}

fn default_dt() -> f64 {
    0.1
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ManoeuvreSpec {
    pub name: String,
    pub kind: Kind,
    pub ship: library::ShipRef,
    #[serde(default)]
    pub rudder_deg: Option<f64>,
    /// Zig-zag heading check, deg (default: the rudder angle).
    #[serde(default)]
    pub heading_check_deg: Option<f64>,
    #[serde(default)]
    pub speed_kn: Option<f64>,
    #[serde(default)]
    pub depth_m: Option<f64>,
    #[serde(default)]
    pub h_over_t: Option<f64>,
    #[serde(default)]
    pub astern_rpm: Option<f64>,
}

/// Names become file names: letters, digits, '-', '_' and '.', not starting with '.'.
pub(crate) fn check_name(source: &str, field: &str, name: &str) -> Result<(), InputError> {
    let ok = !name.is_empty()
        && !name.starts_with('.')
        && name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || "-_.".contains(c));
    if ok {
        Ok(())
    } else {
        Err(InputError::new(
            source,
            field,
            format!("'{name}' cannot be used as a file name"),
            "use letters, digits, '-', '_' and '.', not starting with '.'",
        ))
    }
}

/// A loaded scenario: the file and the directory its relative paths start from.
#[derive(Debug, Clone)]
pub struct Scenario {
    pub file: ScenarioFile,
    /// The scenario file's text (kept for the run log's metadata).
    pub text: String,
    pub source: String,
    pub base_dir: PathBuf,
    /// A bundled fairway (its source name and text) that `[water] fairway` names, instead of
    /// a file (the default scenario's).
    pub bundled_fairway: Option<(&'static str, &'static str)>,
}

impl Scenario {
    pub fn parse(text: &str, source: &str, base_dir: &Path) -> Result<Self, InputError> {
        let file: ScenarioFile = toml::from_str(text).map_err(|e| {
            InputError::from_toml(
                text,
                source,
                &e,
                "correct the key or value; the README's \"Scenario files\" lists every key",
            )
        })?;
        let c = Checker { source };
        c.within("scenario.dt_s", file.scenario.dt_s, 1e-4, 5.0)?;
        let kinds = [
            !file.manoeuvres.is_empty(),
            !file.vessels.is_empty(),
            file.traffic.is_some(),
        ];
        match kinds.iter().filter(|k| **k).count() {
            0 => {
                return Err(InputError::new(
                    source,
                    "manoeuvre",
                    "the scenario has nothing to run",
                    "add [[manoeuvre]] tables (standard manoeuvres), [[vessel]] tables (a run of vessels) or a [traffic] table",
                ));
            }
            1 => {}
            _ => {
                return Err(InputError::new(
                    source,
                    if kinds[2] { "traffic" } else { "vessel" },
                    "the scenario has more than one of [[manoeuvre]], [[vessel]] and [traffic]",
                    "put standard manoeuvres, vessel runs and traffic in separate scenario files",
                ));
            }
        }
        check_name(source, "scenario.name", &file.scenario.name)?;
        for (i, m) in file.manoeuvres.iter().enumerate() {
            let f = |k: &str| format!("manoeuvre[{i}].{k}");
            check_name(source, &f("name"), &m.name)?;
            if file.manoeuvres[..i].iter().any(|o| o.name == m.name) {
                return Err(InputError::new(
                    source,
                    f("name"),
                    format!(
                        "'{}' names an earlier case too; its track would be overwritten",
                        m.name
                    ),
                    "give every case its own name",
                ));
            }
            if let Some(v) = m.rudder_deg {
                c.within(&f("rudder_deg"), v, -90.0, 90.0)?;
            }
            if let Some(v) = m.heading_check_deg {
                c.within(&f("heading_check_deg"), v, 0.1, 90.0)?;
            }
            if let Some(v) = m.speed_kn {
                c.positive(&f("speed_kn"), v)?;
            }
            if let Some(v) = m.depth_m {
                c.positive(&f("depth_m"), v)?;
            }
            if let Some(v) = m.h_over_t {
                c.positive(&f("h_over_t"), v)?;
            }
            if let Some(v) = m.astern_rpm {
                c.finite(&f("astern_rpm"), v)?;
            }
            if m.depth_m.is_some() && m.h_over_t.is_some() {
                return Err(InputError::new(
                    source,
                    f("depth_m"),
                    "both depth_m and h_over_t are given",
                    "give one of them (or neither, for deep water)",
                ));
            }
        }
        if let Some(e) = &file.scenario.epoch {
            epoch::unix_ns(e).map_err(|why| {
                InputError::new(
                    source,
                    "scenario.epoch",
                    why,
                    "give a date-time from 1970 on, such as 2026-06-01T08:00:00Z",
                )
            })?;
        }
        let scenario = Self {
            file,
            text: text.to_string(),
            source: source.to_string(),
            base_dir: base_dir.to_path_buf(),
            bundled_fairway: None,
        };
        if !scenario.file.vessels.is_empty() {
            scenario.check_vessels()?;
        }
        Ok(scenario)
    }

    /// Load a ship by bundled name or by a path relative to the scenario file; an unknown
    /// name is reported against the scenario's `field`.
    pub fn load_ship(&self, name: &library::ShipRef, field: &str) -> Result<Arc<Ship>, InputError> {
        load_ship(&self.base_dir, &self.source, name, field)
    }

    /// The fairway of `[water] fairway`, if one is given, with its geometry.
    pub fn load_fairway(&self) -> Result<Option<Arc<FairwayWater>>, InputError> {
        let Some(path) = &self.file.water.fairway else {
            return Ok(None);
        };
        if let Some((source, text)) = self.bundled_fairway {
            return Ok(Some(Arc::new(FairwayWater::new(Fairway::parse(
                text, source,
            )?))));
        }
        let fw = load_fairway(
            &self.base_dir,
            &self.source,
            path,
            "water.fairway",
            "give the path of a fairway file, relative to the scenario",
        )?;
        Ok(Some(Arc::new(FairwayWater::new(fw))))
    }

    /// The bundled default scenario.
    pub fn default_bundled() -> Self {
        let mut s = Self::parse(DEFAULT_TEXT, DEFAULT_NAME, Path::new("fairways/harbour"))
            .expect("the bundled default scenario is valid");
        s.bundled_fairway = Some(DEFAULT_FAIRWAY);
        s
    }

    pub fn load(path: &Path) -> Result<Self, InputError> {
        let text = InputError::read(path, "give the path of a scenario TOML file")?;
        let base = path.parent().unwrap_or(Path::new("."));
        Self::parse(&text, &path.display().to_string(), base)
    }

    /// Run every manoeuvre in order.
    pub fn run(&self) -> Result<Vec<(String, Report)>, Error> {
        let s = &self.file.scenario;
        let mut out = Vec::with_capacity(self.file.manoeuvres.len());
        for (i, m) in self.file.manoeuvres.iter().enumerate() {
            let ship = self.load_ship(&m.ship, &format!("manoeuvre[{i}].ship"))?;
            let depth = match (m.depth_m, m.h_over_t) {
                (Some(h), _) => h,
                (None, Some(r)) => r * ship.draught,
                (None, None) => f64::INFINITY,
            };
            let setup = Setup {
                depth_m: depth,
                speed_m_s: m.speed_kn.map_or(ship.design_speed, kn_to_ms),
                dt_s: s.dt_s,
                integrator: s.integrator,
                options: ModelOptions {
                    validity: s.validity_policy,
                    shallow_factors: s.shallow_water_factors,
                    squat: self.file.models.squat,
                },
                label: Some(format!("{} (case '{}')", ship.name, m.name)),
                ship,
            };
            let depth_field = if m.h_over_t.is_some() {
                "h_over_t"
            } else {
                "depth_m"
            };
            let src = Sources::scenario(&self.source, i, depth_field);
            let orders = Orders {
                rudder_deg: m.rudder_deg,
                heading_check_deg: m.heading_check_deg,
                astern_rpm: m.astern_rpm,
            };
            let report = manoeuvre::run(m.kind, &setup, &orders, &src)?;
            out.push((m.name.clone(), report));
        }
        Ok(out)
    }
}

/// Load a ship by bundled name, by a path relative to `base_dir` (the directory of the file
/// `source` that names it), or from inline particulars; an unknown name is reported against
/// that file's `field`.
pub fn load_ship(
    base_dir: &Path,
    source: &str,
    ship: &library::ShipRef,
    field: &str,
) -> Result<Arc<Ship>, InputError> {
    let name = match ship {
        library::ShipRef::Named(n) => n.as_str(),
        library::ShipRef::Particulars(t) => {
            return library::from_particulars_table(t, source, field).map(Arc::new);
        }
    };
    let ship_ref = if library::bundled_text(name).is_some() {
        name.to_string()
    } else {
        base_dir.join(name).display().to_string()
    };
    library::load(&ship_ref).map_err(|e| {
        // A name that is neither bundled nor a file is the naming file's error; a bad ship
        // file keeps its own file and field.
        if e.source == ship_ref && e.field.is_empty() {
            InputError::new(
                source,
                field,
                format!("'{name}' {}", e.problem.trim_start_matches("is ")),
                "give a bundled name (`narrows ships` lists them), a ship file path relative to the file, or particulars { type = ..., length_m = ..., beam_m = ..., draught_m = ..., cb = ... }",
            )
        } else {
            e
        }
    })
}

/// Load the fairway file `path`, relative to `base_dir` (the directory of the file `source`
/// that names it in `field`): a file that cannot be read is that file's error, with `fix`; a
/// bad fairway file keeps its own file and field.
pub fn load_fairway(
    base_dir: &Path,
    source: &str,
    path: &str,
    field: &str,
    fix: &str,
) -> Result<Fairway, InputError> {
    Fairway::load(&base_dir.join(path)).map_err(|e| {
        if e.field.is_empty() && e.problem.starts_with("cannot be read") {
            InputError::new(source, field, format!("'{path}' {}", e.problem), fix)
        } else {
            e
        }
    })
}
