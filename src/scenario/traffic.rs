//! Traffic scenarios: a fairway, a fleet mix and streams of arrivals, for a duration.
//!
//! ```toml
//! [scenario]
//! name = "harbour-hour"
//! dt_s = 0.2
//! duration_s = 3600.0
//!
//! [water]
//! fairway = "fairway.geojson"      # required
//!
//! [traffic]
//! seed = 2026                      # master seed of the arrival draws (default 0)
//! route_by = "time"                # or "distance" (the default)
//! [traffic.helm]                   # route helmsman; these are the defaults
//! lookahead_l = 2.0                # LOS lookahead, ship lengths
//! acceptance_l = 2.0               # waypoint acceptance radius, ship lengths
//! turn_radius_l = 3.0              # wheel over R tan(turn / 2) before a turn, ship lengths
//!                                  # (a ship turning wider plans its own: helm::turn)
//! # kp = 2.0, kd_s = 60.0           # PD heading gains: unset, designed for each ship from its
//!                                  # own steering (helm::nomoto); given, fixed
//! los_integral = 0.0               # integral LOS gain kappa (0: the plain law; 0.1 takes out a standing error)
//! speed_ti_s = 60.0                # PI speed integral time
//! slow_down_l = 8.0                # a lower limit ahead is taken up this far before it
//! follow_gap_l = 2.5               # smallest gap to a vessel ahead in the lane, ship lengths
//! follow_time_s = 120.0            # time to close or open a gap (closing: no faster than it can stop)
//! unfit_bends = "refuse"           # a bend a ship's turn does not fit: refuse | sail (helm::route_settings)
//! [traffic.incident]               # what happens to a stranded vessel (traffic::incident)
//! after = "stays"                  # stays | cleared | ends_run
//! clear_after_s = 7200.0           # with cleared: taken out of the world this long after
//! [traffic.helm.avoidance]         # COLREG collision avoidance (helm::colreg); the defaults
//! enabled = true                   # false: hold the route whatever comes
//! passing_distance_b = 3.0         # CPA aimed for, centre to centre, own beams
//! horizon_s = 300.0                # a CPA further ahead is not acted on yet
//! starboard_offset_b = 3.0         # the most it moves to starboard of its lane, own beams
//! bank_clearance_b = 0.5           # water kept to the starboard bank's toe, own beams
//! offset_rate_m_s = 1.5            # the most the offset is taken up or given back, m/s
//! move_angle_deg = 7.0             # ... sailed at this angle off the lane (rate V sin angle)
//! give_way_speed = 0.5             # a give-way vessel's speed, share of its service speed
//! clear_s = 30.0                   # the move is held this long after the CPA
//! safe_ukc_t = 0.1                 # safe speed: net UKC kept below Barrass's squat, draughts (0: off)
//! crowd_vessels = 3                # safe speed in a crowd: this many ships or more near (0: off)
//! crowd_range_l = 4.0              # ... within this, own lengths, midship to midship (at most 5)
//! crowd_speed = 0.75               # ... hold this share of the service speed
//!
//! [[traffic.fleet]]
//! ship = "thesis"                  # bundled name, ship file, or inline particulars (required)
//! name = "coaster"                 # label (default: the ship's name)
//! weight = 3.0                     # share of the mix (default 1)
//! speed_kn = 10.0                  # service speed (default: the ship's design speed)
//! avoidance = { enabled = false }  # this type's own [traffic.helm.avoidance] (a rule-breaker)
//!
//! [[traffic.arrivals]]
//! at = "sea"                       # the node they enter at: an entrance, or a berth
//! per_hour = 6.0                   # Poisson; or times_s = [0.0, 600.0] (a schedule)
//! to = [{ node = "berth-2", weight = 2.0 }, { node = "berth-3" }]
//! fleet = ["coaster"]              # which fleet entries (default: all, by weight)
//! orders = [{ after_s = 60.0, avoidance = false }]   # scripted orders for each (helm::script)
//! ```

use std::sync::Arc;

use serde::{Deserialize, Serialize};

use super::Scenario;
use crate::error::{Checker, Error, InputError};
use crate::fairway::route::{self, Cost};
use crate::helm::colreg::AvoidanceSpec;
use crate::helm::route::RouteHelmSpec;
use crate::ship::ModelOptions;
use crate::traffic::{FleetEntry, Process, Setup, Stream, Traffic, Window};
use crate::units::kn_to_ms;
use crate::water::Waterway;
use crate::water::tide::Tide;
use crate::world::World;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrafficSpec {
    #[serde(default)]
    pub seed: u64,
    #[serde(default)]
    pub route_by: Cost,
    #[serde(default)]
    pub helm: RouteHelmSpec,
    #[serde(default)]
    pub fleet: Vec<FleetSpec>,
    #[serde(default)]
    pub arrivals: Vec<ArrivalSpec>,
    /// The tidal window every departure waits for ([`crate::traffic::window`]).
    #[serde(default)]
    pub window: Option<WindowSpec>,
    /// What happens to a stranded vessel ([`crate::traffic::incident`]).
    #[serde(default)]
    pub incident: crate::traffic::incident::IncidentSpec,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WindowSpec {
    /// The least net under-keel clearance, after squat, on every leg of the route, m.
    pub net_ukc_m: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FleetSpec {
    /// A bundled ship or a ship file; required (optional here so that a class without one
    /// gets its own message).
    #[serde(default)]
    pub ship: Option<crate::ship::library::ShipRef>,
    #[serde(default)]
    pub name: Option<String>,
    #[serde(default = "one")]
    pub weight: f64,
    #[serde(default)]
    pub speed_kn: Option<f64>,
    /// This type's own collision avoidance, in place of `[traffic.helm.avoidance]` (the
    /// fields it leaves out take the defaults). `{ enabled = false }` makes a rule-breaker.
    #[serde(default)]
    pub avoidance: Option<AvoidanceSpec>,
}

/// The avoidance settings at `field` are usable: positive, non-negative, a share.
fn check_avoidance(c: &Checker, field: &str, a: &AvoidanceSpec) -> Result<(), InputError> {
    for (k, v) in [
        ("passing_distance_b", a.passing_distance_b),
        ("horizon_s", a.horizon_s),
        ("offset_rate_m_s", a.offset_rate_m_s),
        ("move_angle_deg", a.move_angle_deg),
    ] {
        c.positive(&format!("{field}.{k}"), v)?;
    }
    c.within(
        &format!("{field}.move_angle_deg"),
        a.move_angle_deg,
        0.0,
        45.0,
    )?;
    for (k, v) in [
        ("starboard_offset_b", a.starboard_offset_b),
        ("bank_clearance_b", a.bank_clearance_b),
        ("clear_s", a.clear_s),
        ("safe_ukc_t", a.safe_ukc_t),
    ] {
        c.non_negative(&format!("{field}.{k}"), v)?;
    }
    for (k, v) in [
        ("give_way_speed", a.give_way_speed),
        ("crowd_speed", a.crowd_speed),
    ] {
        c.within(&format!("{field}.{k}"), v, 0.0, 1.0)?;
    }
    // The pairs stage counts the crowd among the broad phase's candidates, whose boxes reach
    // INTERACTION_RANGE_L (2 L) round each hull: every ship within 5 L of the same length is
    // one.
    c.within(&format!("{field}.crowd_range_l"), a.crowd_range_l, 0.0, 5.0)?;
    Ok(())
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ArrivalSpec {
    pub at: String,
    #[serde(default)]
    pub per_hour: Option<f64>,
    #[serde(default)]
    pub times_s: Option<Vec<f64>>,
    pub to: Vec<DestinationSpec>,
    #[serde(default)]
    pub fleet: Option<Vec<String>>,
    /// Scripted orders for every vessel of the stream ([`crate::helm::script`]).
    #[serde(default)]
    pub orders: Vec<crate::helm::script::OrderSpec>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DestinationSpec {
    pub node: String,
    #[serde(default = "one")]
    pub weight: f64,
}

fn one() -> f64 {
    1.0
}

/// The most arrivals a Poisson stream may expect over a run (they are all drawn before it).
pub const MAX_ARRIVALS: f64 = 1e6;

impl Scenario {
    /// The water level of `[water.tide]`, if there is one, checked to cover a run of
    /// `duration_s`.
    pub fn load_tide(&self, duration_s: f64) -> Result<Option<Arc<Tide>>, InputError> {
        let src = self.source.as_str();
        let Some(spec) = &self.file.water.tide else {
            return Ok(None);
        };
        let tide = match (&spec.file, &spec.times_s, &spec.level_m) {
            (Some(file), None, None) => {
                let path = self.base_dir.join(file);
                let text = std::fs::read_to_string(&path).map_err(|e| {
                    InputError::new(
                        src,
                        "water.tide.file",
                        format!("'{file}' cannot be read: {e}"),
                        "give the path of a CSV file (t_s,level_m), relative to the scenario",
                    )
                })?;
                Tide::parse_csv(&text, &path.display().to_string())?
            }
            (None, Some(t), Some(h)) => Tide::new(t.clone(), h.clone(), src, "water.tide")?,
            _ => {
                return Err(InputError::new(
                    src,
                    "water.tide",
                    "give the series either as a file or as times_s and level_m",
                    "file = \"tide.csv\", or times_s = [0.0, 3600.0] and level_m = [1.2, 1.8]",
                ));
            }
        };
        tide.check_covers(duration_s, src, "water.tide")?;
        Ok(Some(Arc::new(tide)))
    }

    /// The traffic run of a traffic scenario, checked: every ship loads, every node exists,
    /// every route is joined and deep enough for every ship that may sail it.
    pub fn prepare_traffic(&self) -> Result<Traffic, Error> {
        let f = &self.file;
        let src = self.source.as_str();
        let spec = f.traffic.as_ref().expect("a traffic scenario");
        let c = Checker { source: src };
        let fairway = self.load_fairway()?.ok_or_else(|| {
            InputError::new(
                src,
                "water.fairway",
                "a traffic scenario needs a fairway",
                "give [water] fairway = \"FILE\" (a fairway TOML or GeoJSON, relative to the scenario)",
            )
        })?;
        let duration = f.scenario.duration_s.ok_or_else(|| {
            InputError::new(
                src,
                "scenario.duration_s",
                "a traffic scenario needs a duration",
                "give duration_s, s (3600.0 for an hour)",
            )
        })?;
        c.positive("scenario.duration_s", duration)?;
        c.positive(
            "traffic.incident.clear_after_s",
            spec.incident.clear_after_s,
        )?;
        if let Some(t) = &f.throughput {
            t.check(src)?;
        }
        let h = &spec.helm;
        for (k, v) in [
            ("lookahead_l", h.lookahead_l),
            ("acceptance_l", h.acceptance_l),
            ("turn_radius_l", h.turn_radius_l),
            ("speed_ti_s", h.speed_ti_s),
            ("slow_down_l", h.slow_down_l),
            ("follow_gap_l", h.follow_gap_l),
            ("follow_time_s", h.follow_time_s),
        ] {
            c.positive(&format!("traffic.helm.{k}"), v)?;
        }
        for (k, v) in [("kp", h.kp), ("kd_s", h.kd_s)] {
            if let Some(v) = v {
                c.positive(&format!("traffic.helm.{k}"), v)?;
            }
        }
        c.non_negative("traffic.helm.los_integral", h.los_integral)?;
        check_avoidance(&c, "traffic.helm.avoidance", &h.avoidance)?;
        if spec.fleet.is_empty() {
            return Err(InputError::new(
                src,
                "traffic.fleet",
                "the traffic has no fleet",
                "add [[traffic.fleet]] tables, each with a ship",
            )
            .into());
        }
        let mut fleet = Vec::with_capacity(spec.fleet.len());
        for (i, e) in spec.fleet.iter().enumerate() {
            let k = |s: &str| format!("traffic.fleet[{i}].{s}");
            let Some(ship_name) = &e.ship else {
                return Err(InputError::new(
                    src,
                    k("ship"),
                    format!(
                        "fleet class {} has no ship",
                        e.name.as_deref().map_or(format!("{i}"), |n| format!("'{n}'"))
                    ),
                    "give ship = \"thesis\" (a bundled ship: `narrows ships`) or the path of a ship file",
                )
                .into());
            };
            let ship = self.load_ship(ship_name, &k("ship"))?;
            c.positive(&k("weight"), e.weight)?;
            if let Some(v) = e.speed_kn {
                c.positive(&k("speed_kn"), v)?;
            }
            let name = e.name.clone().unwrap_or_else(|| ship.name.clone());
            super::check_name(src, &k("name"), &name)?;
            if fleet.iter().any(|o: &FleetEntry| o.name == name) {
                return Err(InputError::new(
                    src,
                    k("name"),
                    format!("'{name}' names an earlier fleet entry too"),
                    "give each fleet entry its own name",
                )
                .into());
            }
            if let Some(a) = &e.avoidance {
                check_avoidance(&c, &k("avoidance"), a)?;
            }
            fleet.push(FleetEntry {
                name,
                service_speed_m_s: e.speed_kn.map_or(ship.design_speed, kn_to_ms),
                ship,
                avoidance: e.avoidance,
            });
        }
        if spec.arrivals.is_empty() {
            return Err(InputError::new(
                src,
                "traffic.arrivals",
                "the traffic has no arrivals",
                "add [[traffic.arrivals]] tables, each with at, per_hour or times_s, and to",
            )
            .into());
        }
        let fw = &fairway.fairway;
        let node = |id: &str, field: String| fw.node_or_error(id, src, &field);
        let mut streams = Vec::new();
        let mut fields = Vec::new();
        let mut stream_orders = Vec::new();
        for (i, a) in spec.arrivals.iter().enumerate() {
            let k = |s: &str| format!("traffic.arrivals[{i}].{s}");
            let at = node(&a.at, k("at"))?;
            let process = match (a.per_hour, &a.times_s) {
                (Some(r), None) => {
                    c.positive(&k("per_hour"), r)?;
                    // Every arrival is drawn before the run: keep their number sane.
                    let expected = r * duration / 3600.0;
                    if expected > MAX_ARRIVALS {
                        return Err(InputError::new(
                            src,
                            k("per_hour"),
                            format!(
                                "{r} an hour for {duration} s is {expected:.3e} arrivals, more than {MAX_ARRIVALS:.0e}"
                            ),
                            "give a rate and duration that make at most a million arrivals",
                        )
                        .into());
                    }
                    Process::Poisson { per_hour: r }
                }
                (None, Some(t)) => {
                    for (j, &x) in t.iter().enumerate() {
                        c.within(&k(&format!("times_s[{j}]")), x, 0.0, f64::MAX)?;
                    }
                    Process::Schedule { times_s: t.clone() }
                }
                _ => {
                    return Err(InputError::new(
                        src,
                        k("per_hour"),
                        "give one of per_hour (Poisson arrivals) and times_s (a schedule)",
                        "per_hour = 6.0, or times_s = [0.0, 600.0]",
                    )
                    .into());
                }
            };
            if a.to.is_empty() {
                return Err(InputError::new(
                    src,
                    k("to"),
                    "the arrivals have no destination",
                    "give to = [{ node = \"...\" }]",
                )
                .into());
            }
            let mut destinations = Vec::new();
            for (j, d) in a.to.iter().enumerate() {
                let field = k(&format!("to[{j}]"));
                let n = node(&d.node, format!("{field}.node"))?;
                if n == at {
                    return Err(InputError::new(
                        src,
                        format!("{field}.node"),
                        format!("'{}' is where the arrivals enter", d.node),
                        "give a destination other than the stream's own node",
                    )
                    .into());
                }
                c.positive(&format!("{field}.weight"), d.weight)?;
                destinations.push((n, d.weight));
            }
            let members: Vec<(usize, f64)> = match &a.fleet {
                None => (0..fleet.len())
                    .map(|j| (j, spec.fleet[j].weight))
                    .collect(),
                Some(names) if names.is_empty() => {
                    return Err(InputError::new(
                        src,
                        k("fleet"),
                        "the list of fleet entries is empty",
                        "name at least one [[traffic.fleet]] entry, or leave fleet out for all of them",
                    )
                    .into());
                }
                Some(names) => {
                    let mut m = Vec::new();
                    for (j, name) in names.iter().enumerate() {
                        let e = fleet.iter().position(|e| &e.name == name).ok_or_else(|| {
                            InputError::new(
                                src,
                                k(&format!("fleet[{j}]")),
                                format!("'{name}' is not a fleet entry"),
                                format!(
                                    "use one of: {}",
                                    fleet
                                        .iter()
                                        .map(|e| e.name.as_str())
                                        .collect::<Vec<_>>()
                                        .join(", ")
                                ),
                            )
                        })?;
                        m.push((e, spec.fleet[e].weight));
                    }
                    m
                }
            };
            // Every ship that may sail a route must float on every leg of it.
            for &(to, _) in &destinations {
                let r = route::shortest(fw, &fw.nodes[at].id, &fw.nodes[to].id, spec.route_by)
                    .map_err(|e| {
                        InputError::new(
                            src,
                            k("to"),
                            e.problem,
                            "give destinations that the fairway joins to the stream's node",
                        )
                    })?;
                for &(m, _) in &members {
                    let ship = &fleet[m].ship;
                    if let Some(l) = r
                        .legs
                        .iter()
                        .map(|l| &fw.legs[l.leg])
                        .find(|l| l.depth_m <= ship.draught)
                    {
                        return Err(InputError::new(
                            src,
                            format!("traffic.fleet[{m}].ship"),
                            format!(
                                "{} draws {} m, not less than the {} m depth of leg '{}' on the route from {} to {}",
                                ship.name, ship.draught, l.depth_m, l.id, fw.nodes[at].id, fw.nodes[to].id
                            ),
                            "choose ships that float in the fairway, or destinations they can reach",
                        )
                        .into());
                    }
                }
            }
            let orders = crate::helm::script::orders(&a.orders, true, &k("orders"))
                .map_err(|(field, problem, fix)| InputError::new(src, field, problem, fix))?;
            stream_orders.push(orders);
            streams.push((
                at,
                Stream {
                    process,
                    fleet: members,
                    destinations,
                },
            ));
            fields.push(format!("traffic.arrivals[{i}]"));
        }
        let tide = self.load_tide(duration)?;
        let window = match spec.window {
            Some(w) => {
                c.non_negative("traffic.window.net_ukc_m", w.net_ukc_m)?;
                if tide.is_none() {
                    return Err(InputError::new(
                        src,
                        "traffic.window",
                        "a tidal window needs a water level to open and shut with",
                        "give [water.tide] (times_s and level_m, or a file), or leave out [traffic.window]",
                    )
                    .into());
                }
                Some(Window {
                    net_ukc_m: w.net_ukc_m,
                })
            }
            None => None,
        };
        let waterway = Waterway::Fairway(fairway.clone());
        let world = World::new(
            Vec::new(),
            Vec::new(),
            waterway,
            f.models,
            f.scenario.validity_policy,
            f.scenario.dt_s,
            f.scenario.integrator,
        );
        let setup = Setup {
            fairway,
            fleet,
            streams,
            helm: spec.helm,
            options: ModelOptions {
                validity: f.scenario.validity_policy,
                shallow_factors: f.scenario.shallow_water_factors,
                squat: f.models.squat,
            },
            route_cost: spec.route_by,
            seed: spec.seed,
            duration_s: duration,
            source: src.to_string(),
            stream_fields: fields,
            stream_orders,
            tide,
            window,
            drop_diverged: false,
            incident: spec.incident,
        };
        Ok(Traffic::new(world, setup)?)
    }
}
