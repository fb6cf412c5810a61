//! What a throughput study watches of a traffic run, step by step, beyond the transits the
//! traffic keeps itself: the encounters (README "Harbour throughput and risk studies"), the queues, and each
//! vessel's station along its leg for the time-distance diagrams.
//!
//! An encounter is a pair of vessels whose midships come within the encounter range
//! ([`Settings::encounter_range_m`], a nautical mile by default). At detection its class is
//! taken by the DNV sectors ([`colreg::classify`]) and its CPA projected from the two
//! velocities over ground ([`threat::cpa`]): the TCPA and DCPA "at detection", what the
//! encounter would be if neither acted. Then, every step until they part (beyond the range
//! by a tenth, so that a pair at the edge is not counted again and again) or one leaves, it
//! keeps the least midship distance (with its time: the time of CPA, and where), the least
//! hull-to-hull distance (the outlines' GJK distance, [`contact::distance`], computed only
//! when the bounding circles could beat the least so far) and the near-miss events of the
//! pair: its ship-domain violations ([`crate::world::events`]).
//!
//! Pairs are found by a sweep along north over the vessels sorted by it, so a step costs
//! n log n plus the pairs within range, not n^2.

use std::collections::BTreeMap;

use crate::helm::threat::{self, Motion};
use crate::interaction::ship_ship::Hull;
use crate::interaction::ship_ship::colreg::{self, Encounter};
use crate::traffic::Traffic;
use crate::world::{EventKind, contact};

/// The default encounter range, m: a nautical mile.
pub const ENCOUNTER_RANGE_M: f64 = 1852.0;

/// A pair parts when its midships are this much beyond the encounter range.
pub const PART_FACTOR: f64 = 1.1;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// Midship distance within which a pair is an encounter, m.
    pub encounter_range_m: f64,
    /// How often the queues and stations are sampled, s.
    pub sample_interval_s: f64,
}

/// One encounter.
#[derive(Debug, Clone, PartialEq)]
pub struct EncounterRecord {
    /// World ids, a < b.
    pub a: usize,
    pub b: usize,
    pub kind: Encounter,
    pub detected_s: f64,
    /// At detection: TCPA, s, DCPA, m, and the range, m.
    pub tcpa_s: f64,
    pub dcpa_m: f64,
    pub range_m: f64,
    /// Half the sum of the two beams, m: a DCPA below it is a collision course (the IWRAP
    /// candidate, [`super::kpi`]).
    pub half_beams_m: f64,
    /// The least midship distance, m, when, and the pair's midpoint then, m [north, east].
    pub min_distance_m: f64,
    pub cpa_s: f64,
    pub cpa_at_m: [f64; 2],
    /// The least distance between the hull outlines, m (0: contact).
    pub min_hull_m: f64,
    /// The pair's near-miss events (indices into the world's event log).
    pub near_misses: Vec<usize>,
    /// When they parted; none if they had not by the end of the run.
    pub ended_s: Option<f64>,
}

/// How many vessels wait at a node at a sample time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QueueSample {
    pub t_s: f64,
    pub node: usize,
    pub waiting: u32,
}

/// A vessel's station on a leg at a sample time: the distance from the leg's `from` node
/// along the leg's direction, m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Station {
    pub t_s: f64,
    pub id: usize,
    pub leg: usize,
    pub station_m: f64,
}

/// The observations of one traffic run.
#[derive(Debug, Clone, Default)]
pub struct Observer {
    pub settings: Option<Settings>,
    pub encounters: Vec<EncounterRecord>,
    pub queue: Vec<QueueSample>,
    pub stations: Vec<Station>,
    /// The nodes whose queues are sampled: the streams' entries and the reaches' ends.
    pub queue_nodes: Vec<usize>,
    /// The encounters going on, by pair.
    active: BTreeMap<(usize, usize), usize>,
    /// Events of the world's log looked at so far.
    events_seen: usize,
    next_sample_s: f64,
    /// Workspace: the vessels by north, and this step's hulls when the world's are not placed.
    order: Vec<usize>,
    hulls: Vec<Hull>,
    seen: Vec<(usize, usize)>,
}

impl Observer {
    /// An observer of `traffic` (before its first step).
    pub fn new(traffic: &Traffic, settings: Settings) -> Observer {
        let f = &traffic.setup.fairway.fairway;
        let mut nodes = traffic.stream_nodes();
        for l in f.legs.iter().filter(|l| l.meeting_limit_m().is_some()) {
            nodes.extend([l.from, l.to]);
        }
        nodes.sort_unstable();
        nodes.dedup();
        Observer {
            settings: Some(settings),
            queue_nodes: nodes,
            ..Observer::default()
        }
    }

    /// Look at the traffic after a step.
    pub fn observe(&mut self, traffic: &Traffic) {
        let Some(s) = self.settings else { return };
        self.encounters(traffic, s.encounter_range_m);
        let now = traffic.world.time;
        if now + 1e-9 >= self.next_sample_s {
            self.sample(traffic);
            self.next_sample_s = now + s.sample_interval_s;
        }
    }

    fn encounters(&mut self, traffic: &Traffic, range_m: f64) {
        let w = &traffic.world;
        let now = w.time;
        // The world's own hulls, placed by its events stage at the end of the step (observed
        // from [`Traffic::step_observed`]); built here only if they are not.
        let hulls: &[Hull] = if w.hulls.len() == w.vessels.len() {
            &w.hulls
        } else {
            self.hulls.clear();
            self.hulls.extend(
                w.vessels
                    .iter()
                    .zip(&w.felt)
                    .map(|(v, f)| crate::world::hull(v, f)),
            );
            &self.hulls
        };
        self.order.clear();
        self.order.extend(0..w.vessels.len());
        self.order
            .sort_by(|&i, &j| hulls[i].x.total_cmp(&hulls[j].x).then(i.cmp(&j)));
        let part_m = PART_FACTOR * range_m;
        self.seen.clear();
        for (k, &i) in self.order.iter().enumerate() {
            for &j in &self.order[k + 1..] {
                let (a, b) = (&hulls[i], &hulls[j]);
                if b.x - a.x > part_m {
                    break;
                }
                let d = (b.x - a.x).hypot(b.y - a.y);
                let (ia, ib) = if w.ids[i] < w.ids[j] { (i, j) } else { (j, i) };
                let key = (w.ids[ia], w.ids[ib]);
                let going_on = self.active.get(&key).copied();
                let e = match going_on {
                    Some(e) if d <= part_m => e,
                    None if d <= range_m => {
                        let (ha, hb) = (&hulls[ia], &hulls[ib]);
                        let cpa = threat::cpa(&Motion::of_hull(ha), &Motion::of_hull(hb));
                        self.encounters.push(EncounterRecord {
                            a: key.0,
                            b: key.1,
                            kind: colreg::classify(ha, hb),
                            detected_s: now,
                            tcpa_s: cpa.tcpa_s,
                            dcpa_m: cpa.dcpa_m,
                            range_m: cpa.range_m,
                            half_beams_m: 0.5 * (ha.beam + hb.beam),
                            min_distance_m: f64::INFINITY,
                            cpa_s: now,
                            cpa_at_m: [f64::NAN; 2],
                            min_hull_m: f64::INFINITY,
                            near_misses: Vec::new(),
                            ended_s: None,
                        });
                        self.active.insert(key, self.encounters.len() - 1);
                        self.encounters.len() - 1
                    }
                    _ => continue,
                };
                self.seen.push(key);
                let r = &mut self.encounters[e];
                if d < r.min_distance_m {
                    r.min_distance_m = d;
                    r.cpa_s = now;
                    r.cpa_at_m = [0.5 * (a.x + b.x), 0.5 * (a.y + b.y)];
                }
                if d - contact::half_diagonal(a) - contact::half_diagonal(b) < r.min_hull_m {
                    r.min_hull_m = r.min_hull_m.min(contact::distance(a, b));
                }
            }
        }
        // The pairs not seen within the parting range have parted (or one has left).
        self.seen.sort_unstable();
        let seen = &self.seen;
        let encounters = &mut self.encounters;
        self.active.retain(|key, &mut e| {
            let on = seen.binary_search(key).is_ok();
            if !on {
                encounters[e].ended_s = Some(now);
            }
            on
        });
        // The new near misses, to their encounters.
        let log = &w.events.events;
        for (k, ev) in log.iter().enumerate().skip(self.events_seen) {
            if ev.kind != EventKind::NearMiss {
                continue;
            }
            let Some(other) = ev.other else { continue };
            let key = (ev.vessel.min(other), ev.vessel.max(other));
            if let Some(&e) = self.active.get(&key) {
                self.encounters[e].near_misses.push(k);
            }
        }
        self.events_seen = log.len();
    }

    fn sample(&mut self, traffic: &Traffic) {
        let w = &traffic.world;
        let now = w.time;
        let f = &traffic.setup.fairway.fairway;
        let mut waiting: BTreeMap<usize, u32> = self.queue_nodes.iter().map(|&n| (n, 0)).collect();
        for (s, n) in traffic.queue_lengths().into_iter().enumerate() {
            *waiting.entry(traffic.setup.streams[s].0).or_default() += n as u32;
        }
        for h in &w.helms {
            let Some(r) = h.route() else { continue };
            if let Some(c) = r.reach.claim.filter(|c| c.waited) {
                let node = r.track.spans[c.span].wait_node(f);
                *waiting.entry(node).or_default() += 1;
            }
        }
        self.queue
            .extend(waiting.into_iter().map(|(node, waiting)| QueueSample {
                t_s: now,
                node,
                waiting,
            }));
        for i in 0..w.vessels.len() {
            let Some((p, along)) = traffic.route_position(i) else {
                continue;
            };
            let d = (along - p.start_m).clamp(0.0, p.end_m - p.start_m);
            let forward = f.legs[p.leg].from == p.from;
            self.stations.push(Station {
                t_s: now,
                id: w.ids[i],
                leg: p.leg,
                station_m: if forward { d } else { p.end_m - p.start_m - d },
            });
        }
    }
}
