//! Traffic: vessels that arrive at the fairway's entrances (or leave its berths), sail their
//! routes with the route helmsman and leave the world at their destinations.
//!
//! [`Traffic::step`] wraps the world's step (design.md, "One step of the world") with what
//! traffic adds around it: before it, the arrivals that are due enter, each at the start of
//! its route's lane; after it, the vessels that have reached the end of their routes leave,
//! and every vessel's transit record is brought up to date.
//!
//! Choices:
//! - A vessel enters one ship length along its lane from the route's first node (so its hull
//!   is inside the fairway even at a dead-end berth), heading along the lane, at its desired
//!   speed there (service speed within the lane's limit) with the revolutions that hold it.
//! - It enters only when no vessel's midship is within [`ENTRY_CLEARANCE_L`] of its own
//!   lengths of the entry point, and, entering inside a reach with a meeting rule (at a berth
//!   at the end of an alternating leg), when no ship coming the other way holds that reach;
//!   until then it waits in its stream's queue, first come first served, and the wait is in
//!   its transit record.
//! - It has arrived when the route helmsman reaches the acceptance radius of the route's last
//!   point, and leaves the world then. A stranded vessel stays where it is, an obstacle.

pub mod arrivals;
pub mod bench;

use std::collections::{BTreeMap, VecDeque};
use std::sync::Arc;

use serde::Serialize;

use crate::error::{Error, InputError};
use crate::fairway::route::{self, Cost};
use crate::helm::los::Track;
use crate::helm::reach::Span;
use crate::helm::route::{RouteFollower, RouteHelmSpec, RouteParams};
use crate::helm::script::Scripted;
use crate::helm::{Helm, neutral_rudder};
use crate::ship::{ModelOptions, Ship, Vessel, Water};
use crate::units::kn_to_ms;
use crate::validity::ValidityTally;
use crate::water::FairwayWater;
use crate::world::World;

pub use arrivals::{Arrival, Process, Stream};

/// No vessel's midship may be within this many of an entering vessel's lengths of its entry
/// point.
pub const ENTRY_CLEARANCE_L: f64 = 4.0;

/// A ship of the fleet mix, with the speed it sails at where no limit holds it.
#[derive(Debug, Clone)]
pub struct FleetEntry {
    /// The entry's label (the ship's name unless the scenario gives one).
    pub name: String,
    pub ship: Arc<Ship>,
    pub service_speed_m_s: f64,
    /// This type's own collision avoidance, in place of the traffic's.
    pub avoidance: Option<crate::helm::colreg::AvoidanceSpec>,
}

/// One vessel's transit, from its arrival to its destination.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Transit {
    /// World id, once it has entered.
    pub id: Option<usize>,
    pub vessel: String,
    pub ship: String,
    pub from: String,
    pub to: String,
    /// When it was due, s.
    pub due_s: f64,
    pub entered_s: Option<f64>,
    pub arrived_s: Option<f64>,
    pub route_m: f64,
    /// The route's time at the service speed held to each leg's limit, s: the transit
    /// without acceleration, turns or traffic.
    pub ideal_s: f64,
    pub min_ukc_m: f64,
    pub max_squat_m: f64,
    /// Largest distance off its lane, m.
    pub max_cross_track_m: f64,
    pub max_rudder_deg: f64,
    pub stranded: bool,
}

impl Transit {
    /// How long it waited to enter, s: from when it was due to the step it entered at (which
    /// may start a hair before the due time, within the step's rounding: never below zero).
    pub fn wait_s(&self) -> Option<f64> {
        self.entered_s.map(|e| (e - self.due_s).max(0.0))
    }

    /// arrived, stranded, under_way or waiting.
    pub fn status(&self) -> &'static str {
        match (self.entered_s, self.arrived_s, self.stranded) {
            (_, Some(_), _) => "arrived",
            (_, None, true) => "stranded",
            (Some(_), None, false) => "under_way",
            (None, _, _) => "waiting",
        }
    }
}

/// What a traffic run is made of (from a traffic scenario).
#[derive(Debug, Clone)]
pub struct Setup {
    pub fairway: Arc<FairwayWater>,
    pub fleet: Vec<FleetEntry>,
    /// Each stream with its first node.
    pub streams: Vec<(usize, Stream)>,
    pub helm: RouteHelmSpec,
    pub options: ModelOptions,
    pub route_cost: Cost,
    pub seed: u64,
    pub duration_s: f64,
    /// The scenario file and the field of each stream, for errors.
    pub source: String,
    pub stream_fields: Vec<String>,
    /// Each stream's scripted orders, given to every vessel of it (none: its route helmsman
    /// alone).
    pub stream_orders: Vec<Arc<[crate::helm::script::Order]>>,
}

/// A traffic run in progress.
#[derive(Debug, Clone)]
pub struct Traffic {
    pub world: World,
    pub setup: Setup,
    pub arrivals: Vec<Arrival>,
    next_arrival: usize,
    /// Arrivals (indices) waiting to enter, per stream.
    waiting: Vec<VecDeque<usize>>,
    /// Each route's track, by (from node, to node).
    tracks: BTreeMap<(usize, usize), Arc<Track>>,
    /// One per arrival, in arrival order.
    pub transits: Vec<Transit>,
    /// Arrival index of each world id.
    arrival_of: Vec<usize>,
    /// The validity tallies of the vessels that have left.
    pub left_validity: ValidityTally,
    /// Vessel-steps so far.
    pub vessel_steps: u64,
    /// The route helmsman's settings of each fleet entry.
    params: Vec<Arc<RouteParams>>,
}

/// A route's lane as a track to follow, with each segment's speed limit (infinite where a
/// leg has none).
pub fn route_track(f: &crate::fairway::Fairway, r: &route::Route) -> Track {
    let (points, legs) = r.track_legs(f);
    let speed_limit_m_s = legs
        .iter()
        .map(|&l| f.legs[l].speed_limit_kn.map_or(f64::INFINITY, kn_to_ms))
        .collect();
    let track = Track::new(points, speed_limit_m_s, 0.0);
    // The legs with a meeting rule, each from its first segment's start to its last's end.
    let mut spans: Vec<Span> = Vec::new();
    for (k, &l) in legs.iter().enumerate() {
        let leg = &f.legs[l];
        let Some(meet_beam_sum_m) = leg.meeting_limit_m() else {
            continue;
        };
        let (start, end) = (
            track.segment_start_m(k),
            track.segment_start_m(k) + track.segment_length_m(k),
        );
        match spans.last_mut() {
            Some(s) if s.leg == l && (s.end_m - start).abs() < 1e-6 => s.end_m = end,
            _ => spans.push(Span {
                leg: l,
                leg_id: leg.id.clone(),
                forward: r.legs.iter().find(|x| x.leg == l).is_none_or(|x| x.forward),
                start_m: start,
                end_m: end,
                meet_beam_sum_m,
            }),
        }
    }
    track.with_spans(spans)
}

/// The time to sail a track at `speed` held to each segment's limit, s.
pub fn ideal_time_s(t: &Track, speed: f64) -> f64 {
    (0..t.segments())
        .map(|k| t.segment_length_m(k) / speed.min(t.speed_limit_m_s[k]))
        .sum()
}

/// The track from `along_m` on: the point there, then the rest; turns are taken over
/// `turn_probe_m` (see [`Track::new`]).
pub fn track_from(t: &Track, along_m: f64, turn_probe_m: f64) -> Track {
    let mut left = along_m;
    for k in 0..t.segments() {
        let len = t.segment_length_m(k);
        if left < len || k + 1 == t.segments() {
            let f = (left / len).min(0.5);
            let (a, b) = (t.points[k], t.points[k + 1]);
            let mut points = vec![[a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])]];
            points.extend_from_slice(&t.points[k + 1..]);
            // The reaches move back by what is cut off.
            let cut = t.segment_start_m(k) + f * len;
            let spans = t
                .spans
                .iter()
                .map(|s| Span {
                    start_m: s.start_m - cut,
                    end_m: s.end_m - cut,
                    ..s.clone()
                })
                .collect();
            return Track::new(points, t.speed_limit_m_s[k..].to_vec(), turn_probe_m)
                .with_spans(spans);
        }
        left -= len;
    }
    Track::new(t.points.clone(), t.speed_limit_m_s.clone(), turn_probe_m)
        .with_spans(t.spans.clone())
}

/// Why a vessel cannot be put under way ([`underway`]).
#[derive(Debug, Clone, PartialEq)]
pub enum NotUnderway {
    /// No rpm within the engine's limit holds the speed in this water.
    Speed,
    /// No rudder angle within its limit keeps it straight (the reason).
    Straight(String),
}

/// A vessel of `ship` at `pose` (north, east, heading) in water `local`, sailing straight at
/// `speed` m/s: the engine at the rpm that holds that speed there, the rudder at the angle
/// that keeps it straight; with that neutral angle, rad. How a traffic's ship enters, and
/// how a study's ships start.
pub fn underway(
    name: String,
    ship: &Arc<Ship>,
    local: &crate::water::Local,
    pose: [f64; 3],
    speed: f64,
    options: ModelOptions,
) -> Result<(Vessel, f64), NotUnderway> {
    let mut v = Vessel::new(name, ship.clone(), local.depth_m, options);
    v.set_water(Water {
        depth: local.depth_m,
        section: local.section,
        other_ships_area_m2: 0.0,
    });
    v.set_reference_speed(speed.max(0.5));
    v.state = [pose[0], pose[1], pose[2], speed, 0.0, 0.0];
    let n = v.self_propulsion_rps(speed).ok_or(NotUnderway::Speed)?;
    v.rps = n;
    v.rps_order = n;
    let neutral = neutral_rudder(&v).map_err(NotUnderway::Straight)?;
    v.rudder = neutral;
    v.rudder_order = neutral;
    Ok((v, neutral))
}

impl Traffic {
    /// A traffic run: the routes of every stream to every destination are found (an error
    /// names the stream when one cannot be reached), and the arrivals drawn.
    pub fn new(world: World, setup: Setup) -> Result<Traffic, InputError> {
        if world.next_id != 0 {
            return Err(InputError::new(
                &setup.source,
                "",
                "a traffic run starts from an empty world (its vessels are its arrivals)",
                "build the world with no vessels",
            ));
        }
        let f = &setup.fairway.fairway;
        let mut tracks = BTreeMap::new();
        for ((at, s), field) in setup.streams.iter().zip(&setup.stream_fields) {
            for &(to, _) in &s.destinations {
                let r = route::shortest(f, &f.nodes[*at].id, &f.nodes[to].id, setup.route_cost)
                    .map_err(|e| {
                        InputError::new(
                            &setup.source,
                            format!("{field}.to"),
                            e.problem,
                            "give destinations that the fairway joins to the stream's node",
                        )
                    })?;
                tracks.insert((*at, to), Arc::new(route_track(f, &r)));
            }
        }
        let streams: Vec<Stream> = setup.streams.iter().map(|(_, s)| s.clone()).collect();
        let arrivals = arrivals::generate(&streams, setup.seed, setup.duration_s);
        let transits = arrivals
            .iter()
            .enumerate()
            .map(|(k, a)| {
                let at = setup.streams[a.stream].0;
                let e = &setup.fleet[a.fleet];
                Transit {
                    id: None,
                    vessel: format!("{}-{k}", e.name),
                    ship: e.ship.name.clone(),
                    from: f.nodes[at].id.clone(),
                    to: f.nodes[a.destination].id.clone(),
                    due_s: a.time_s,
                    entered_s: None,
                    arrived_s: None,
                    route_m: tracks[&(at, a.destination)].length_m(),
                    ideal_s: ideal_time_s(&tracks[&(at, a.destination)], e.service_speed_m_s),
                    min_ukc_m: f64::INFINITY,
                    max_squat_m: 0.0,
                    max_cross_track_m: 0.0,
                    max_rudder_deg: 0.0,
                    stranded: false,
                }
            })
            .collect();
        let params = setup
            .fleet
            .iter()
            .map(|e| {
                let mut helm = setup.helm;
                if let Some(a) = e.avoidance {
                    helm.avoidance = a;
                }
                Arc::new(RouteParams::new(
                    &helm,
                    e.ship.lpp,
                    e.ship.beam,
                    e.ship.draught,
                ))
            })
            .collect();
        Ok(Traffic {
            world,
            waiting: vec![VecDeque::new(); setup.streams.len()],
            setup,
            arrivals,
            next_arrival: 0,
            tracks,
            transits,
            arrival_of: Vec::new(),
            left_validity: ValidityTally::default(),
            vessel_steps: 0,
            params,
        })
    }

    /// One step: arrivals enter, the world steps, arrived vessels leave.
    pub fn step(&mut self) -> Result<(), Error> {
        self.enter()?;
        self.vessel_steps += self.world.vessels.len() as u64;
        self.world.step()?;
        self.update_transits();
        self.leave();
        Ok(())
    }

    /// Queue the arrivals that are due, then let in the first of each queue that has room.
    fn enter(&mut self) -> Result<(), InputError> {
        let now = self.world.time + 1e-9;
        while let Some(a) = self.arrivals.get(self.next_arrival)
            && a.time_s <= now
        {
            self.waiting[a.stream].push_back(self.next_arrival);
            self.next_arrival += 1;
        }
        for s in 0..self.waiting.len() {
            while let Some(&k) = self.waiting[s].front() {
                let Some((vessel, helm)) = self.vessel_for(k)? else {
                    break;
                };
                self.waiting[s].pop_front();
                let id = self.world.insert(vessel, helm);
                self.arrival_of.push(k);
                let t = &mut self.transits[k];
                t.id = Some(id);
                t.entered_s = Some(self.world.time);
            }
        }
        Ok(())
    }

    /// The vessel of arrival `k` at its entry point, or None while the entry is not clear.
    fn vessel_for(&self, k: usize) -> Result<Option<(Vessel, Helm)>, InputError> {
        let a = self.arrivals[k];
        let (at, _) = self.setup.streams[a.stream];
        let entry = &self.setup.fleet[a.fleet];
        let ship = &entry.ship;
        let full = &self.tracks[&(at, a.destination)];
        let params = &self.params[a.fleet];
        let track = Arc::new(track_from(full, ship.lpp, params.los.acceptance_m));
        let p = track.points[0];
        let clear = ENTRY_CLEARANCE_L * ship.lpp;
        if self
            .world
            .vessels
            .iter()
            .any(|v| crate::fairway::dist([v.state[0], v.state[1]], p) < clear)
        {
            return Ok(None);
        }
        if self.reach_taken(&track, ship) {
            return Ok(None);
        }
        let next = track.points[1];
        let psi = (next[1] - p[1]).atan2(next[0] - p[0]);
        let field = || format!("{}.at", self.setup.stream_fields[a.stream]);
        let name = &self.transits[k].vessel;
        let local = self.world.waterway.sense(p[0], p[1], psi);
        if !local.navigable || local.side_on_bank(ship.beam, ship.draught) {
            return Err(InputError::new(
                &self.setup.source,
                field(),
                format!(
                    "{name} ({}) would enter at ({:.1}, {:.1}) m with its side on a bank or outside the water",
                    ship.name, p[0], p[1]
                ),
                "start streams at nodes whose legs are wider than the fleet's beams plus the lane offset",
            ));
        }
        if local.depth_m <= ship.draught {
            return Err(InputError::new(
                &self.setup.source,
                field(),
                format!(
                    "{name} ({}, draught {} m) would enter water {} m deep",
                    ship.name, ship.draught, local.depth_m
                ),
                "start the stream at a deeper node, or use a shallower-draught fleet",
            ));
        }
        let u0 = entry.service_speed_m_s.min(track.speed_limit_m_s[0]);
        let (v, neutral) = underway(
            name.clone(),
            ship,
            &local,
            [p[0], p[1], psi],
            u0,
            self.setup.options,
        )
        .map_err(|e| match e {
            NotUnderway::Speed => InputError::new(
                &self.setup.source,
                field(),
                format!(
                    "{name} ({}) cannot hold {u0:.2} m/s at its entry within its max rpm",
                    ship.name
                ),
                "give the fleet entry a lower speed_kn",
            ),
            NotUnderway::Straight(e) => InputError::new(
                &self.setup.source,
                field(),
                e,
                "give the fleet entry a speed its rudder can hold straight",
            ),
        })?;
        let helm = Helm::Route(RouteFollower::new(
            track,
            params.clone(),
            &v,
            entry.service_speed_m_s,
            neutral,
        ));
        let orders = &self.setup.stream_orders[a.stream];
        let helm = if orders.is_empty() {
            helm
        } else {
            Helm::Scripted(Box::new(Scripted::new(
                helm,
                orders.clone(),
                self.world.time,
            )))
        };
        Ok(Some((v, helm)))
    }

    /// Whether a vessel of `ship` entering at the start of `track` would enter a reach with a
    /// meeting rule that a ship coming the other way, too wide to meet it, holds: it waits to
    /// enter until that ship is out ([`crate::world::reaches`]).
    fn reach_taken(&self, track: &Track, ship: &Ship) -> bool {
        let Some(s) = track.spans.first().filter(|s| s.start_m <= 0.5 * ship.lpp) else {
            return false;
        };
        let w = &self.world;
        w.helms.iter().zip(&w.vessels).any(|(h, v)| {
            h.route()
                .and_then(|r| r.reach.claim.map(|c| (&r.track.spans[c.span], c)))
                .is_some_and(|(o, c)| {
                    o.leg == s.leg
                        && o.forward != s.forward
                        && (c.granted || c.inside)
                        && !s.may_meet(v.ship.beam, ship.beam)
                })
        })
    }

    fn update_transits(&mut self) {
        let w = &self.world;
        for (i, (v, h)) in w.vessels.iter().zip(&w.helms).enumerate() {
            let t = &mut self.transits[self.arrival_of[w.ids[i]]];
            let f = &w.felt[i];
            t.min_ukc_m = t.min_ukc_m.min(f.ukc_m);
            t.max_squat_m = t.max_squat_m.max(v.sensed.squat.max_m());
            t.max_rudder_deg = t.max_rudder_deg.max(v.rudder.abs().to_degrees());
            if let Some(r) = h.route() {
                t.max_cross_track_m = t.max_cross_track_m.max(r.cross_track_m.abs());
            }
            t.stranded |= w.stranded[i];
        }
    }

    /// The vessels at their destinations leave the world.
    fn leave(&mut self) {
        let w = &self.world;
        if !w.helms.iter().any(Helm::arrived) {
            return;
        }
        let keep: Vec<bool> = w.helms.iter().map(|h| !h.arrived()).collect();
        for (i, v) in w.vessels.iter().enumerate() {
            if !keep[i] {
                self.left_validity.merge(&v.validity);
                self.transits[self.arrival_of[w.ids[i]]].arrived_s = Some(w.time);
            }
        }
        self.world.retain(&keep);
    }

    /// Whether the run's time is up.
    pub fn done(&self) -> bool {
        self.world.time >= self.setup.duration_s - 1e-9
    }

    /// Every vessel's validity exceedances, those still in the world and those gone.
    pub fn validity(&self) -> ValidityTally {
        let mut t = self.left_validity.clone();
        for v in &self.world.vessels {
            t.merge(&v.validity);
        }
        t
    }

    /// The transit of the vessel with world id `id`.
    pub fn transit_of(&self, id: usize) -> &Transit {
        &self.transits[self.arrival_of[id]]
    }
}
