//! A throughput study's tables, each to Parquet and CSV ([`crate::study::table`]), one row
//! per item over every replication, in replication order. Times are s from the run's start;
//! lengths m; NaN marks a value an item does not have (a transit not finished by the end).
//!
//! - `events`: OpenTNSim's minimum event table, one row per activity of a vessel: vessel,
//!   activity (`sailing` a leg, or `waiting`), from and to node (the same node for a wait),
//!   start and stop time, distance, duration; then the vessel's class, the wait's reason
//!   ([`crate::traffic::WaitReason`]), the leg, and whether it finished within the run (an
//!   unfinished activity stops at the run's end).
//! - `transits`: one row per arrival (README "Harbour throughput and risk studies"'s transit record).
//! - `encounters`: one row per encounter ([`super::observe`]).
//! - `queue`: the vessels waiting at each queueing node, every sample interval.

use super::{Replication, Study};
use crate::study::table::{Column, Table};

/// The leg nearest a point of the fairway, by id ("" off every leg).
pub fn leg_at(study: &Study, p: [f64; 2]) -> String {
    if !(p[0].is_finite() && p[1].is_finite()) {
        return String::new();
    }
    study
        .fairway
        .geometry
        .sense(p, 0.0)
        .map_or(String::new(), |w| {
            study.fairway.fairway.legs[w.leg].id.clone()
        })
}

/// A column's type in a schema: F64, I64, Bool or Str.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    F,
    I,
    B,
    S,
}

/// Columns of a fixed schema, filled row by row (every row gives every column, in order).
struct Rows {
    table: Table,
}

impl Rows {
    fn new(schema: &[(&str, Kind)]) -> Rows {
        let columns = schema
            .iter()
            .map(|&(n, k)| {
                let c = match k {
                    Kind::F => Column::F64(Vec::new()),
                    Kind::I => Column::I64(Vec::new()),
                    Kind::B => Column::Bool(Vec::new()),
                    Kind::S => Column::Str(Vec::new()),
                };
                (n.to_string(), c)
            })
            .collect();
        Rows {
            table: Table { columns },
        }
    }
    fn col(&mut self, name: &str) -> &mut Column {
        let k = self
            .table
            .columns
            .iter()
            .position(|(n, _)| n == name)
            .unwrap_or_else(|| panic!("column {name} is in the table's schema"));
        &mut self.table.columns[k].1
    }
    fn f(&mut self, name: &str, v: f64) {
        if let Column::F64(c) = self.col(name) {
            c.push(v);
        }
    }
    fn i(&mut self, name: &str, v: i64) {
        if let Column::I64(c) = self.col(name) {
            c.push(v);
        }
    }
    fn b(&mut self, name: &str, v: bool) {
        if let Column::Bool(c) = self.col(name) {
            c.push(v);
        }
    }
    fn s(&mut self, name: &str, v: impl Into<String>) {
        if let Column::Str(c) = self.col(name) {
            c.push(v.into());
        }
    }
}

use Kind::{B, F, I, S};

/// The event table's columns, in order.
pub const EVENT_COLUMNS: &[(&str, Kind)] = &[
    ("vessel", S),
    ("activity", S),
    ("from_node", S),
    ("to_node", S),
    ("start_s", F),
    ("stop_s", F),
    ("distance_m", F),
    ("duration_s", F),
    ("replication", I),
    ("class", S),
    ("reason", S),
    ("leg", S),
    ("complete", B),
];

/// The transit table's columns, in order.
pub const TRANSIT_COLUMNS: &[(&str, Kind)] = &[
    ("replication", I),
    ("vessel", S),
    ("class", S),
    ("ship", S),
    ("from", S),
    ("to", S),
    ("status", S),
    ("failure", S),
    ("due_s", F),
    ("entered_s", F),
    ("arrived_s", F),
    ("transit_s", F),
    ("ideal_s", F),
    ("route_m", F),
    ("wait_s", F),
    ("wait_entry_s", F),
    ("wait_tide_s", F),
    ("wait_meeting_rule_s", F),
    ("wait_junction_s", F),
    ("wait_gap_s", F),
    ("longest_wait_node", S),
    ("longest_wait_reason", S),
    ("min_ukc_m", F),
    ("min_ukc_north_m", F),
    ("min_ukc_east_m", F),
    ("min_ukc_leg", S),
    ("ukc_exceeded", B),
    ("max_squat_m", F),
    ("min_bank_m", F),
    ("max_cross_track_m", F),
    ("max_off_lane_of_width", F),
    ("max_rudder_deg", F),
    ("max_drift_deg", F),
    ("groundings", I),
    ("bank_contacts", I),
    ("hull_contacts", I),
    ("near_misses", I),
    ("stranded_s", F),
    ("cleared_s", F),
];

/// The encounter table's columns, in order.
pub const ENCOUNTER_COLUMNS: &[(&str, Kind)] = &[
    ("replication", I),
    ("vessel_a", S),
    ("vessel_b", S),
    ("class_a", S),
    ("class_b", S),
    ("type", S),
    ("detected_s", F),
    ("tcpa_at_detection_s", F),
    ("dcpa_at_detection_m", F),
    ("range_at_detection_m", F),
    ("cpa_s", F),
    ("min_distance_m", F),
    ("min_hull_distance_m", F),
    ("cpa_north_m", F),
    ("cpa_east_m", F),
    ("leg", S),
    ("domain_violations", I),
    ("violation_s", F),
    ("ended_s", F),
];

/// The queue table's columns, in order.
pub const QUEUE_COLUMNS: &[(&str, Kind)] =
    &[("replication", I), ("t_s", F), ("node", S), ("waiting", I)];

fn opt(x: Option<f64>) -> f64 {
    x.unwrap_or(f64::NAN)
}

/// One row of the event table.
struct Activity<'a> {
    start_s: f64,
    activity: &'static str,
    from: &'a str,
    to: &'a str,
    stop_s: Option<f64>,
    distance_m: f64,
    reason: &'static str,
    leg: &'a str,
}

/// The event table (OpenTNSim's columns first).
pub fn events(study: &Study) -> Table {
    let mut r = Rows::new(EVENT_COLUMNS);
    for rep in &study.replications {
        let end = rep.simulated_s;
        for t in &rep.transits {
            let mut acts: Vec<Activity> = t
                .waits
                .iter()
                .map(|w| Activity {
                    start_s: w.start_s,
                    activity: "waiting",
                    from: &w.node,
                    to: &w.node,
                    stop_s: w.end_s,
                    distance_m: 0.0,
                    reason: w.reason.name(),
                    leg: "",
                })
                .collect();
            acts.extend(t.passages.iter().map(|p| Activity {
                start_s: p.start_s,
                activity: "sailing",
                from: &p.from,
                to: &p.to,
                stop_s: p.end_s,
                distance_m: p.distance_m,
                reason: "",
                leg: &p.leg,
            }));
            // In time order; a wait before the sailing that starts when it ends.
            acts.sort_by(|a, b| {
                a.start_s
                    .total_cmp(&b.start_s)
                    .then(b.activity.cmp(a.activity))
            });
            for a in acts {
                let stop_s = a.stop_s.unwrap_or(end);
                r.s("vessel", t.vessel.as_str());
                r.s("activity", a.activity);
                r.s("from_node", a.from);
                r.s("to_node", a.to);
                r.f("start_s", a.start_s);
                r.f("stop_s", stop_s);
                r.f("distance_m", a.distance_m);
                r.f("duration_s", stop_s - a.start_s);
                r.i("replication", rep.index as i64);
                r.s("class", t.class.as_str());
                r.s("reason", a.reason);
                r.s("leg", a.leg);
                r.b("complete", a.stop_s.is_some());
            }
        }
    }
    r.table
}

/// Each vessel's events of each kind, by arrival: [grounding, bank contact, hull contact,
/// near miss].
pub fn event_counts(rep: &Replication) -> Vec<[u32; 4]> {
    let mut n = vec![[0u32; 4]; rep.transits.len()];
    for e in &rep.events {
        let k = crate::world::EventKind::ALL
            .iter()
            .position(|x| *x == e.kind)
            .unwrap_or(0);
        for id in std::iter::once(e.vessel).chain(e.other) {
            n[rep.arrival_of[id]][k] += 1;
        }
    }
    n
}

/// The transit rows.
pub fn transits(study: &Study) -> Table {
    let mut r = Rows::new(TRANSIT_COLUMNS);
    let limit = study.spec.net_ukc_limit_m;
    for rep in &study.replications {
        let end = rep.simulated_s;
        let counts = event_counts(rep);
        for (t, n) in rep.transits.iter().zip(counts) {
            let wait_of = |reasons: &[crate::traffic::WaitReason]| -> f64 {
                t.waits
                    .iter()
                    .filter(|w| reasons.contains(&w.reason))
                    .map(|w| w.duration_s(end))
                    .fold(0.0, |a, b| a + b)
            };
            use crate::traffic::WaitReason as W;
            let longest = t.longest_wait(end);
            r.i("replication", rep.index as i64);
            r.s("vessel", t.vessel.as_str());
            r.s("class", t.class.as_str());
            r.s("ship", t.ship.as_str());
            r.s("from", t.from.as_str());
            r.s("to", t.to.as_str());
            r.s("status", t.status());
            r.s(
                "failure",
                t.diverged.as_ref().map_or(String::new(), |(at, why)| {
                    format!("diverged at {at:.1} s: {why}")
                }),
            );
            r.f("due_s", t.due_s);
            r.f("entered_s", opt(t.entered_s));
            r.f("arrived_s", opt(t.arrived_s));
            r.f(
                "transit_s",
                opt(t.entered_s.zip(t.arrived_s).map(|(e, a)| a - e)),
            );
            r.f("ideal_s", t.ideal_s);
            r.f("route_m", t.route_m);
            r.f("wait_s", t.total_wait_s(end));
            r.f("wait_entry_s", wait_of(&[W::Queue, W::EntryNotClear]));
            r.f("wait_tide_s", wait_of(&[W::Tide]));
            r.f("wait_meeting_rule_s", wait_of(&[W::MeetingRule]));
            r.f("wait_junction_s", wait_of(&[W::Junction]));
            r.f("wait_gap_s", wait_of(&[W::Gap]));
            r.s("longest_wait_node", longest.map_or("", |w| w.node.as_str()));
            r.s(
                "longest_wait_reason",
                longest.map_or("", |w| w.reason.name()),
            );
            let ukc = t.min_ukc_m.is_finite();
            r.f("min_ukc_m", if ukc { t.min_ukc_m } else { f64::NAN });
            r.f("min_ukc_north_m", t.min_ukc_at_m[0]);
            r.f("min_ukc_east_m", t.min_ukc_at_m[1]);
            r.s("min_ukc_leg", t.min_ukc_leg.clone().unwrap_or_default());
            r.b("ukc_exceeded", ukc && t.min_ukc_m < limit);
            r.f("max_squat_m", t.max_squat_m);
            let bank = t.min_bank_m.is_finite();
            r.f("min_bank_m", if bank { t.min_bank_m } else { f64::NAN });
            r.f("max_cross_track_m", t.max_cross_track_m);
            r.f("max_off_lane_of_width", t.max_off_lane_of_width);
            r.f("max_rudder_deg", t.max_rudder_deg);
            r.f("max_drift_deg", t.max_drift_deg);
            r.i("groundings", n[0] as i64);
            r.i("bank_contacts", n[1] as i64);
            r.i("hull_contacts", n[2] as i64);
            r.i("near_misses", n[3] as i64);
            r.f("stranded_s", opt(t.stranded_s));
            r.f("cleared_s", opt(t.cleared_s));
        }
    }
    r.table
}

/// The encounter rows.
pub fn encounters(study: &Study) -> Table {
    let mut r = Rows::new(ENCOUNTER_COLUMNS);
    for rep in &study.replications {
        for e in &rep.observer.encounters {
            let (a, b) = (rep.transit_of(e.a), rep.transit_of(e.b));
            let violation_s: f64 = e
                .near_misses
                .iter()
                .map(|&k| rep.events[k].duration_s)
                .fold(0.0, |a, b| a + b);
            r.i("replication", rep.index as i64);
            r.s("vessel_a", a.vessel.as_str());
            r.s("vessel_b", b.vessel.as_str());
            r.s("class_a", a.class.as_str());
            r.s("class_b", b.class.as_str());
            r.s("type", e.kind.name());
            r.f("detected_s", e.detected_s);
            r.f("tcpa_at_detection_s", e.tcpa_s);
            r.f("dcpa_at_detection_m", e.dcpa_m);
            r.f("range_at_detection_m", e.range_m);
            r.f("cpa_s", e.cpa_s);
            r.f("min_distance_m", e.min_distance_m);
            r.f("min_hull_distance_m", e.min_hull_m);
            r.f("cpa_north_m", e.cpa_at_m[0]);
            r.f("cpa_east_m", e.cpa_at_m[1]);
            r.s("leg", leg_at(study, e.cpa_at_m));
            r.i("domain_violations", e.near_misses.len() as i64);
            r.f("violation_s", violation_s);
            r.f("ended_s", opt(e.ended_s));
        }
    }
    r.table
}

/// The queue rows.
pub fn queue(study: &Study) -> Table {
    let mut r = Rows::new(QUEUE_COLUMNS);
    let nodes = &study.fairway.fairway.nodes;
    for rep in &study.replications {
        for q in &rep.observer.queue {
            r.i("replication", rep.index as i64);
            r.f("t_s", q.t_s);
            r.s("node", nodes[q.node].id.as_str());
            r.i("waiting", q.waiting as i64);
        }
    }
    r.table
}
