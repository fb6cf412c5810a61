//! Study files (TOML): a Monte Carlo encounter study (README "Monte Carlo encounter studies").
//!
//! ```toml
//! [study]
//! name = "thesis-overtaking"
//! encounter = "overtaking"      # head_on, overtaking or crossing
//! runs = 2000
//! seed = 2014                   # the master seed: run k draws from stream k of it
//! duration_s = 600.0            # default 600
//! dt_s = 0.5                    # default 0.5 (the thesis's step)
//! worst_runs = 3                # run logs (MCAP) of the k worst runs; default 3
//!
//! [channel]                     # where the two ships meet
//! kind = "straight"             # straight (width_m, bank_slope), open, or fairway
//! width_m = 300.0               # at the bank toe
//!
//! [models]                      # as in scenario files
//! ship_ship = "varyani"
//!
//! [[fleet]]                     # the ship pairs, drawn by weight
//! a = "thesis"
//! b = "thesis"
//!
//! [[helm]]                      # the helmsman pairs, drawn by weight
//! a = "rules_on"                # rules_on, rules_off or scripted (with orders_a)
//! b = "rules_on"
//!
//! [sample]                      # every sampled parameter, with its distribution
//! speed_a_kn = { kind = "uniform", min = 8.0, max = 10.0 }
//! speed_b_kn = { kind = "uniform", min = 4.0, max = 6.0 }
//! offset_a_m = { kind = "normal", mean = 30.0, sd = 10.0, min = 0.0, max = 60.0 }
//! offset_b_m = { kind = "fixed", value = 30.0 }
//! gap_m = { kind = "uniform", min = 600.0, max = 1200.0 }
//! h_over_t = { kind = "uniform", min = 1.2, max = 2.0 }
//! ```
//!
//! Geometry (choice, one frame for every encounter): ship A starts at the origin heading
//! north along the channel's axis, `offset_a_m` to its starboard (east) of it. Ship B starts
//! `gap_m` ahead of A along the axis: heading south for a head-on encounter, `offset_b_m` to
//! its own starboard (west); heading north for an overtaking, `offset_b_m` to the east; for a
//! crossing (open water only), B comes from A's starboard, its heading `crossing_angle_deg`
//! (default 90) to port of A's, placed so that both would reach the crossing point `gap_m`
//! ahead of A at the same time, and `offset_b_m` moves B's crossing point further along A's
//! track. Each helmsman keeps a straight lane through its start. On a fairway, A sails its
//! route (`from`, `to`) from a ship length past `from`, and B sails it the other way
//! (head-on) or the same way (overtaking) from `gap_m` further along; the offsets there move
//! each ship off its lane at the start, and its helmsman brings it back.
//!
//! Defaults and every check are here; unknown keys are errors.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::sampling::Distribution;
use crate::error::{Checker, InputError};
use crate::helm::route::RouteHelmSpec;
use crate::helm::script::OrderSpec;
use crate::interaction::Models;
use crate::ship::Integrator;
use crate::validity::ValidityPolicy;

/// The most runs a study may ask for (2^40: more than any cluster will run).
pub const MAX_RUNS: u64 = 1 << 40;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StudyFile {
    pub study: StudySettings,
    pub channel: ChannelSpec,
    #[serde(default)]
    pub models: Models,
    /// The ship pairs, drawn by weight.
    pub fleet: Vec<ShipPair>,
    /// The helmsman pairs, drawn by weight (default: both follow the rules).
    #[serde(default = "default_helms")]
    pub helm: Vec<HelmPair>,
    /// The route helmsman's settings, as `[traffic.helm]` of a scenario.
    #[serde(default)]
    pub helmsman: RouteHelmSpec,
    pub sample: Sampled,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StudySettings {
    pub name: String,
    #[serde(default)]
    pub description: String,
    pub encounter: EncounterKind,
    pub runs: u64,
    pub seed: u64,
    #[serde(default = "default_duration")]
    pub duration_s: f64,
    #[serde(default = "default_dt")]
    pub dt_s: f64,
    /// Run logs (MCAP) are recorded for this many of the worst runs.
    #[serde(default = "default_worst")]
    pub worst_runs: usize,
    #[serde(default)]
    pub integrator: Integrator,
    #[serde(default)]
    pub validity_policy: ValidityPolicy,
}

fn default_duration() -> f64 {
    600.0
}
/// Choice: 0.5 s, the thesis's step (and its encounter cases'); the helmsmen and the models
/// converge at it (halving it moves the thesis cases' peak forces by under 1 %).
fn default_dt() -> f64 {
    0.5
}
fn default_worst() -> usize {
    3
}

/// The encounter type (DNV's sectors: README "Monte Carlo encounter studies").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum EncounterKind {
    HeadOn,
    Overtaking,
    Crossing,
}

impl EncounterKind {
    pub fn name(self) -> &'static str {
        match self {
            EncounterKind::HeadOn => "head_on",
            EncounterKind::Overtaking => "overtaking",
            EncounterKind::Crossing => "crossing",
        }
    }
}

/// Where the ships meet.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum ChannelSpec {
    /// Open water of the sampled depth.
    Open,
    /// A straight channel along the north axis (thesis chapter 4), of the sampled depth.
    Straight {
        /// Width at the bank toe, m.
        width_m: f64,
        /// 1:k, horizontal over vertical; 0 vertical.
        #[serde(default)]
        bank_slope: f64,
    },
    /// A fairway file (its depths and banks), relative to the study file; ship A sails the
    /// shortest route from node `from` to node `to`.
    Fairway {
        file: String,
        from: String,
        to: String,
    },
}

/// A ship pair: bundled names or ship files relative to the study file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShipPair {
    pub a: crate::ship::library::ShipRef,
    pub b: crate::ship::library::ShipRef,
    #[serde(default = "one")]
    pub weight: f64,
}

fn one() -> f64 {
    1.0
}

/// A helmsman's behaviour.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Behaviour {
    /// The route helmsman with collision avoidance under the COLREG rules.
    RulesOn,
    /// The route helmsman keeping its lane and speed: no avoidance (a ship holding course).
    RulesOff,
    /// The route helmsman with avoidance, under a timeline of scripted orders.
    Scripted,
}

impl Behaviour {
    pub fn name(self) -> &'static str {
        match self {
            Behaviour::RulesOn => "rules_on",
            Behaviour::RulesOff => "rules_off",
            Behaviour::Scripted => "scripted",
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HelmPair {
    pub a: Behaviour,
    pub b: Behaviour,
    #[serde(default = "one")]
    pub weight: f64,
    #[serde(default)]
    pub orders_a: Vec<OrderSpec>,
    #[serde(default)]
    pub orders_b: Vec<OrderSpec>,
}

fn default_helms() -> Vec<HelmPair> {
    vec![HelmPair {
        a: Behaviour::RulesOn,
        b: Behaviour::RulesOn,
        weight: 1.0,
        orders_a: Vec::new(),
        orders_b: Vec::new(),
    }]
}

/// The sampled parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sampled {
    pub speed_a_kn: Distribution,
    pub speed_b_kn: Distribution,
    #[serde(default = "zero")]
    pub offset_a_m: Distribution,
    #[serde(default = "zero")]
    pub offset_b_m: Distribution,
    pub gap_m: Distribution,
    /// Depth over ship A's draught (not on a fairway, which has its own depths).
    #[serde(default)]
    pub h_over_t: Option<Distribution>,
    /// The angle from A's heading to B's, to port, deg (crossing only; default 90).
    #[serde(default)]
    pub crossing_angle_deg: Option<Distribution>,
}

fn zero() -> Distribution {
    Distribution::Fixed { value: 0.0 }
}

/// A loaded study: the file, its text and where its relative paths start.
#[derive(Debug, Clone)]
pub struct StudySource {
    pub file: StudyFile,
    pub text: String,
    pub source: String,
    pub base_dir: PathBuf,
}

impl StudySource {
    pub fn load(path: &Path) -> Result<StudySource, InputError> {
        let text = InputError::read(path, "give the path of a study TOML file")?;
        let base = path.parent().unwrap_or(Path::new("."));
        StudySource::parse(&text, &path.display().to_string(), base)
    }

    /// Parse and check a study file's text (the fields that need no ship or fairway).
    pub fn parse(text: &str, source: &str, base_dir: &Path) -> Result<StudySource, InputError> {
        let file: StudyFile = toml::from_str(text).map_err(|e| {
            InputError::from_toml(
                text,
                source,
                &e,
                "correct the key or value; the README's \"Monte Carlo studies\" lists every key",
            )
        })?;
        check(&file, source)?;
        Ok(StudySource {
            file,
            text: text.to_string(),
            source: source.to_string(),
            base_dir: base_dir.to_path_buf(),
        })
    }
}

fn check(f: &StudyFile, src: &str) -> Result<(), InputError> {
    let c = Checker { source: src };
    let s = &f.study;
    crate::scenario::check_name(src, "study.name", &s.name)?;
    if s.seed > i64::MAX as u64 {
        return Err(InputError::new(
            src,
            "study.seed",
            format!(
                "{} does not fit the rows' 64-bit signed seed column",
                s.seed
            ),
            "give a seed below 2^63",
        ));
    }
    if s.runs == 0 || s.runs > MAX_RUNS {
        return Err(InputError::new(
            src,
            "study.runs",
            format!("{} runs is not a study", s.runs),
            format!("give 1 to {MAX_RUNS} runs"),
        ));
    }
    c.within("study.dt_s", s.dt_s, 1e-3, 5.0)?;
    c.within("study.duration_s", s.duration_s, s.dt_s, 1e6)?;
    if s.worst_runs > 1000 {
        return Err(InputError::new(
            src,
            "study.worst_runs",
            format!("{} run logs is more than a study keeps", s.worst_runs),
            "give at most 1000 (each is a full run log)",
        ));
    }
    match &f.channel {
        ChannelSpec::Open => {}
        ChannelSpec::Straight {
            width_m,
            bank_slope,
        } => {
            c.positive("channel.width_m", *width_m)?;
            c.within("channel.bank_slope", *bank_slope, 0.0, 20.0)?;
        }
        ChannelSpec::Fairway { from, to, .. } => {
            if from == to {
                return Err(InputError::new(
                    src,
                    "channel.to",
                    format!("the route from '{from}' ends where it starts"),
                    "give a different node for `to`",
                ));
            }
        }
    }
    let fairway = matches!(f.channel, ChannelSpec::Fairway { .. });
    if s.encounter == EncounterKind::Crossing && !matches!(f.channel, ChannelSpec::Open) {
        return Err(InputError::new(
            src,
            "study.encounter",
            "a crossing is sampled in open water only (a crossing ship would run onto a straight channel's bank)",
            "give [channel] kind = \"open\", or a head_on or overtaking encounter",
        ));
    }
    if f.fleet.is_empty() {
        return Err(InputError::new(
            src,
            "fleet",
            "the study has no ship pair",
            "add a [[fleet]] table with a = and b = ship names",
        ));
    }
    weights(src, "fleet", f.fleet.iter().map(|p| p.weight))?;
    if f.helm.is_empty() {
        return Err(InputError::new(
            src,
            "helm",
            "the study has no helmsman pair",
            "add a [[helm]] table (a = \"rules_on\", b = \"rules_on\"), or leave [[helm]] out",
        ));
    }
    weights(src, "helm", f.helm.iter().map(|p| p.weight))?;
    for (i, h) in f.helm.iter().enumerate() {
        for (side, b, orders) in [("a", h.a, &h.orders_a), ("b", h.b, &h.orders_b)] {
            let field = format!("helm[{i}].orders_{side}");
            match (b, orders.is_empty()) {
                (Behaviour::Scripted, true) => {
                    return Err(InputError::new(
                        src,
                        field,
                        "a scripted helmsman has no orders",
                        format!("give orders_{side} = [{{ at_s = 60.0, rudder_deg = 10.0 }}, ...]"),
                    ));
                }
                (Behaviour::RulesOn | Behaviour::RulesOff, false) => {
                    return Err(InputError::new(
                        src,
                        field,
                        format!("orders are given to a {} helmsman", b.name()),
                        format!("make helm[{i}].{side} = \"scripted\", or leave the orders out"),
                    ));
                }
                _ => {}
            }
            crate::helm::script::orders(orders, true, &field)
                .map_err(|(field, problem, fix)| InputError::new(src, field, problem, fix))?;
        }
    }
    let p = &f.sample;
    let dist = |name: &str, d: &Distribution| -> Result<(f64, f64), InputError> {
        d.check().map_err(|(field, problem, fix)| {
            InputError::new(src, format!("sample.{name}{field}"), problem, fix)
        })?;
        Ok(d.bounds())
    };
    for (name, d) in [("speed_a_kn", &p.speed_a_kn), ("speed_b_kn", &p.speed_b_kn)] {
        let (lo, hi) = dist(name, d)?;
        if lo < 0.5 || hi > 40.0 {
            return Err(InputError::new(
                src,
                format!("sample.{name}"),
                format!("speeds from {lo} to {hi} kn can be drawn"),
                "give a distribution within 0.5 to 40 kn (truncate a normal with min and max)",
            ));
        }
    }
    for (name, d) in [("offset_a_m", &p.offset_a_m), ("offset_b_m", &p.offset_b_m)] {
        dist(name, d)?;
    }
    let (gap_lo, _) = dist("gap_m", &p.gap_m)?;
    if gap_lo <= 0.0 {
        return Err(InputError::new(
            src,
            "sample.gap_m",
            format!("a gap of {gap_lo} m can be drawn"),
            "give a distribution of positive gaps (B starts ahead of A)",
        ));
    }
    match (&p.h_over_t, fairway) {
        (Some(_), true) => {
            return Err(InputError::new(
                src,
                "sample.h_over_t",
                "a fairway brings its own depths",
                "leave h_over_t out for a fairway channel, or sample it in a straight channel",
            ));
        }
        (None, false) => {
            return Err(InputError::new(
                src,
                "sample.h_over_t",
                "the water depth is not given",
                "give h_over_t = { kind = \"uniform\", min = 1.2, max = 2.0 } (or a fixed value)",
            ));
        }
        (Some(d), false) => {
            let (lo, _) = dist("h_over_t", d)?;
            if lo <= 1.0 {
                return Err(InputError::new(
                    src,
                    "sample.h_over_t",
                    format!("H/T = {lo} can be drawn, which puts the keel at or below the bottom"),
                    "give a distribution above 1 (the thesis cases use 1.2)",
                ));
            }
        }
        (None, true) => {}
    }
    match (&p.crossing_angle_deg, s.encounter) {
        (Some(d), EncounterKind::Crossing) => {
            let (lo, hi) = dist("crossing_angle_deg", d)?;
            if lo < 15.0 || hi > 165.0 {
                return Err(InputError::new(
                    src,
                    "sample.crossing_angle_deg",
                    format!("crossing angles from {lo} to {hi} deg can be drawn"),
                    "give angles within 15 to 165 deg (below, the ships are overtaking or meeting)",
                ));
            }
        }
        (Some(_), _) => {
            return Err(InputError::new(
                src,
                "sample.crossing_angle_deg",
                format!("a {} encounter has no crossing angle", s.encounter.name()),
                "leave crossing_angle_deg out, or make study.encounter = \"crossing\"",
            ));
        }
        (None, _) => {}
    }
    Ok(())
}

/// Draw weights: finite, not negative, not all zero.
fn weights(src: &str, table: &str, w: impl Iterator<Item = f64>) -> Result<(), InputError> {
    let mut total = 0.0;
    for (i, x) in w.enumerate() {
        if !(x.is_finite() && x >= 0.0) {
            return Err(InputError::new(
                src,
                format!("{table}[{i}].weight"),
                format!("{x} is not a weight"),
                "give a weight of 0 or more (the draws are in proportion)",
            ));
        }
        total += x;
    }
    if total <= 0.0 {
        return Err(InputError::new(
            src,
            format!("{table}[0].weight"),
            "every weight is 0, so nothing can be drawn",
            "give at least one entry a positive weight",
        ));
    }
    Ok(())
}
