//! A throughput study's KPIs (README "Harbour throughput and risk studies"), per vessel class and per reach,
//! over every replication.
//!
//! Definitions (choices where the sources leave it open):
//! - A transit is an arrival that entered the fairway; it is finished when it arrived. The
//!   transit time is over the finished transits; the waiting time over every transit (up to
//!   the run's end for one still under way), and it is all its waits: to enter (behind its
//!   stream, the entry not clear, the tide) and before reaches. Arrivals still waiting to
//!   enter at the end are counted (arrivals less transits), their waits not.
//! - Ships per hour are finished transits (per class), or finished passages of a leg (per
//!   reach and direction), over the simulated hours of all replications.
//! - "Near misses per 1,000 transits" counts the transits (or passages of a reach) with at
//!   least one near miss (ship-domain violation), per 1,000, with the Wilson 95 % interval
//!   of that share ([`crate::study::stats`]); the events themselves are counted beside it.
//!   A near miss belongs to the reach where it started, and to each of its two ships.
//! - A UKC exceedance is a transit whose least net UKC (after squat) fell below
//!   `net_ukc_limit_m`; it belongs to the reach where its least UKC was.
//! - Bank contacts are counted as events, and as transits with one at least.
//! - A queue's length is the vessels waiting at its node (to enter there, or before a reach
//!   that starts there), sampled every record interval; its mean is over the samples.
//! - The IWRAP-style estimate: an encounter is a geometric candidate when its DCPA at
//!   detection (neither ship acting) is below half the sum of the beams; the expected
//!   collisions are the candidates times the causation factor of their type, beside the
//!   hull contacts the simulation's helmsmen actually had.

use std::collections::BTreeMap;
use std::fmt::Write as _;

use serde::Serialize;

use super::Study;
use super::tables::{event_counts, leg_at};
use crate::interaction::ship_ship::colreg::Encounter;
use crate::study::stats::{Z_95, proportion, quantile, sorted};
use crate::traffic::Transit;
use crate::world::EventKind;

/// Mean, 95th percentile and largest of some values.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Stat {
    pub n: usize,
    pub mean: Option<f64>,
    pub p95: Option<f64>,
    pub max: Option<f64>,
}

impl Stat {
    pub fn of(values: impl IntoIterator<Item = f64>) -> Stat {
        let v = sorted(values);
        Stat {
            n: v.len(),
            mean: (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64),
            p95: quantile(&v, 0.95),
            max: v.last().copied(),
        }
    }
}

/// Items with an event, per 1,000 items, with the Wilson 95 % interval.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Per1000 {
    pub with_event: u64,
    pub of: u64,
    pub per_1000: Option<f64>,
    pub low: Option<f64>,
    pub high: Option<f64>,
}

impl Per1000 {
    pub fn of(with_event: u64, of: u64) -> Per1000 {
        let p = proportion(with_event, of, Z_95);
        Per1000 {
            with_event,
            of,
            per_1000: p.map(|p| 1000.0 * p.estimate),
            low: p.map(|p| 1000.0 * p.low),
            high: p.map(|p| 1000.0 * p.high),
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ClassKpi {
    pub class: String,
    pub arrivals: usize,
    pub transits: usize,
    pub finished: usize,
    /// Transits whose hull model diverged (taken out of the run).
    pub diverged: usize,
    pub per_hour: f64,
    pub transit_s: Stat,
    pub wait_s: Stat,
    pub near_misses: u64,
    pub near_miss: Per1000,
    pub ukc_exceedance: Per1000,
    pub bank_contacts: u64,
    pub bank_contact: Per1000,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Direction {
    pub from: String,
    pub to: String,
    pub passages: usize,
    pub per_hour: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReachKpi {
    pub leg: String,
    pub passages: usize,
    pub directions: Vec<Direction>,
    pub passage_s: Stat,
    /// Waits before the reach under its meeting rule, and their lengths, s.
    pub meeting_waits: Stat,
    pub near_misses: u64,
    pub near_miss: Per1000,
    pub ukc_exceedances: u64,
    pub ukc_exceedance: Per1000,
    pub bank_contacts: u64,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct QueueKpi {
    pub node: String,
    pub mean: f64,
    pub max: u32,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct IwrapRow {
    pub encounter: &'static str,
    pub encounters: usize,
    pub candidates: usize,
    pub causation_factor: f64,
    pub expected_collisions: f64,
    pub simulated_hull_contacts: usize,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Kpis {
    pub hours: f64,
    pub replications: usize,
    pub simulated_hours: f64,
    /// Every class together (class "all"; its near misses are events, each counted once).
    #[serde(flatten)]
    pub all: ClassKpi,
    pub encounters: usize,
    pub classes: Vec<ClassKpi>,
    pub reaches: Vec<ReachKpi>,
    pub queues: Vec<QueueKpi>,
    pub iwrap: Vec<IwrapRow>,
    pub vessel_steps: u64,
}

/// One transit with what the KPIs need of it.
struct Row<'a> {
    t: &'a Transit,
    end_s: f64,
    counts: [u32; 4],
    /// It had a near miss.
    near_miss: bool,
}

fn class_kpi(class: &str, rows: &[&Row], hours: f64, limit: f64) -> ClassKpi {
    let entered: Vec<&&Row> = rows.iter().filter(|r| r.t.entered_s.is_some()).collect();
    let finished: Vec<&&Row> = entered
        .iter()
        .copied()
        .filter(|r| r.t.arrived_s.is_some())
        .collect();
    let n = entered.len() as u64;
    let count = |f: &dyn Fn(&Row) -> bool| entered.iter().filter(|r| f(r)).count() as u64;
    ClassKpi {
        class: class.to_string(),
        arrivals: rows.len(),
        transits: entered.len(),
        finished: finished.len(),
        diverged: entered.iter().filter(|r| r.t.diverged.is_some()).count(),
        per_hour: finished.len() as f64 / hours,
        transit_s: Stat::of(
            finished
                .iter()
                .filter_map(|r| r.t.entered_s.zip(r.t.arrived_s).map(|(e, a)| a - e)),
        ),
        wait_s: Stat::of(entered.iter().map(|r| r.t.total_wait_s(r.end_s))),
        near_misses: entered.iter().map(|r| r.counts[3] as u64).sum(),
        near_miss: Per1000::of(count(&|r| r.near_miss), n),
        ukc_exceedance: Per1000::of(
            count(&|r| r.t.min_ukc_m.is_finite() && r.t.min_ukc_m < limit),
            n,
        ),
        bank_contacts: entered.iter().map(|r| r.counts[1] as u64).sum(),
        bank_contact: Per1000::of(count(&|r| r.counts[1] > 0), n),
    }
}

/// The KPIs of a study.
pub fn kpis(study: &Study) -> Kpis {
    let limit = study.spec.net_ukc_limit_m;
    let f = &study.fairway.fairway;
    let hours = study.hours * study.replications.len() as f64;
    let mut rows = Vec::new();
    // Per reach: passages (with their replication's vessel), near misses, bank contacts,
    // UKC exceedances, meeting-rule waits.
    let mut passages: BTreeMap<String, Vec<(String, String, Option<f64>)>> = BTreeMap::new();
    let mut reach_events: BTreeMap<(String, EventKind), u64> = BTreeMap::new();
    let mut reach_near: BTreeMap<String, u64> = BTreeMap::new();
    let mut reach_ukc: BTreeMap<String, u64> = BTreeMap::new();
    let mut meeting_waits: BTreeMap<String, Vec<f64>> = BTreeMap::new();
    let mut iwrap: BTreeMap<&'static str, (usize, usize, usize)> = BTreeMap::new();
    let mut queues: BTreeMap<usize, (f64, usize, u32)> = BTreeMap::new();
    let mut vessel_steps = 0;
    for rep in &study.replications {
        vessel_steps += rep.vessel_steps;
        let counts = event_counts(rep);
        // The transits with a near miss, and each reach's passages with one.
        let mut near = vec![false; rep.transits.len()];
        let mut near_passage: std::collections::BTreeSet<(usize, usize)> = Default::default();
        for e in &rep.events {
            let leg = leg_at(study, e.position_m);
            *reach_events.entry((leg.clone(), e.kind)).or_default() += 1;
            if e.kind != EventKind::NearMiss {
                continue;
            }
            for id in std::iter::once(e.vessel).chain(e.other) {
                let k = rep.arrival_of[id];
                near[k] = true;
                let t = &rep.transits[k];
                if let Some(p) = t.passages.iter().position(|p| {
                    p.leg == leg
                        && p.start_s <= e.start_s + 1e-9
                        && p.end_s.is_none_or(|end| e.start_s <= end + 1e-9)
                }) {
                    near_passage.insert((k, p));
                }
            }
        }
        for (k, t) in rep.transits.iter().enumerate() {
            for (j, p) in t.passages.iter().enumerate() {
                passages.entry(p.leg.clone()).or_default().push((
                    p.from.clone(),
                    p.to.clone(),
                    p.end_s.map(|e| e - p.start_s),
                ));
                if near_passage.contains(&(k, j)) {
                    *reach_near.entry(p.leg.clone()).or_default() += 1;
                }
            }
            if t.min_ukc_m.is_finite() && t.min_ukc_m < limit {
                let leg = t.min_ukc_leg.clone().unwrap_or_default();
                *reach_ukc.entry(leg).or_default() += 1;
            }
            for w in t
                .waits
                .iter()
                .filter(|w| w.reason == crate::traffic::WaitReason::MeetingRule)
            {
                // The reach is the next leg the vessel sails after the wait starts.
                let leg = t
                    .passages
                    .iter()
                    .find(|p| p.start_s >= w.start_s && p.from == w.node)
                    .map_or(String::new(), |p| p.leg.clone());
                meeting_waits
                    .entry(leg)
                    .or_default()
                    .push(w.duration_s(rep.simulated_s));
            }
        }
        for e in &rep.observer.encounters {
            let name = e.kind.name();
            let c = iwrap.entry(name).or_default();
            c.0 += 1;
            if e.dcpa_m < e.half_beams_m {
                c.1 += 1;
            }
        }
        for ev in rep
            .events
            .iter()
            .filter(|e| e.kind == EventKind::HullContact)
        {
            if let Some(k) = ev.encounter {
                iwrap.entry(k.name()).or_default().2 += 1;
            }
        }
        for q in &rep.observer.queue {
            let e = queues.entry(q.node).or_default();
            e.0 += q.waiting as f64;
            e.1 += 1;
            e.2 = e.2.max(q.waiting);
        }
        for ((t, c), n) in rep.transits.iter().zip(counts).zip(near) {
            rows.push(Row {
                t,
                end_s: rep.simulated_s,
                counts: c,
                near_miss: n,
            });
        }
    }
    let all: Vec<&Row> = rows.iter().collect();
    let total = class_kpi("all", &all, hours, limit);
    let mut classes: Vec<String> = rows.iter().map(|r| r.t.class.clone()).collect();
    classes.sort();
    classes.dedup();
    let classes = classes
        .iter()
        .map(|c| {
            let of: Vec<&Row> = rows.iter().filter(|r| &r.t.class == c).collect();
            class_kpi(c, &of, hours, limit)
        })
        .collect();
    let reaches = f
        .legs
        .iter()
        .filter_map(|l| {
            let p = passages.get(&l.id)?;
            let finished: Vec<f64> = p.iter().filter_map(|x| x.2).collect();
            let mut dirs: BTreeMap<(String, String), usize> = BTreeMap::new();
            for (from, to, d) in p {
                if d.is_some() {
                    *dirs.entry((from.clone(), to.clone())).or_default() += 1;
                }
            }
            let event = |k| reach_events.get(&(l.id.clone(), k)).copied().unwrap_or(0);
            let ukc = reach_ukc.get(&l.id).copied().unwrap_or(0);
            Some(ReachKpi {
                leg: l.id.clone(),
                passages: p.len(),
                directions: dirs
                    .into_iter()
                    .map(|((from, to), n)| Direction {
                        from,
                        to,
                        passages: n,
                        per_hour: n as f64 / hours,
                    })
                    .collect(),
                passage_s: Stat::of(finished),
                meeting_waits: Stat::of(meeting_waits.get(&l.id).cloned().unwrap_or_default()),
                near_misses: event(EventKind::NearMiss),
                near_miss: Per1000::of(reach_near.get(&l.id).copied().unwrap_or(0), p.len() as u64),
                ukc_exceedances: ukc,
                ukc_exceedance: Per1000::of(ukc.min(p.len() as u64), p.len() as u64),
                bank_contacts: event(EventKind::BankContact),
            })
        })
        .collect();
    let c = study.spec.causation;
    let iwrap = [
        (Encounter::HeadOn, c.head_on),
        (Encounter::Overtaking, c.overtaking),
        (Encounter::Crossing, c.crossing),
    ]
    .into_iter()
    .map(|(k, factor)| {
        let (n, cand, contacts) = iwrap.get(k.name()).copied().unwrap_or_default();
        IwrapRow {
            encounter: k.name(),
            encounters: n,
            candidates: cand,
            causation_factor: factor,
            expected_collisions: cand as f64 * factor,
            simulated_hull_contacts: contacts,
        }
    })
    .collect();
    Kpis {
        hours: study.hours,
        replications: study.replications.len(),
        simulated_hours: hours,
        all: ClassKpi {
            // A pair's event is each ship's: counted once here.
            near_misses: total.near_misses / 2,
            ..total
        },
        encounters: study
            .replications
            .iter()
            .map(|r| r.observer.encounters.len())
            .sum(),
        classes,
        reaches,
        queues: queues
            .into_iter()
            .map(|(node, (sum, n, max))| QueueKpi {
                node: f.nodes[node].id.clone(),
                mean: sum / n.max(1) as f64,
                max,
            })
            .collect(),
        iwrap,
        vessel_steps,
    }
}

fn num(x: Option<f64>, digits: usize) -> String {
    x.map_or("-".to_string(), |v| format!("{v:.digits$}"))
}

fn rate(p: &Per1000) -> String {
    match (p.per_1000, p.low, p.high) {
        (Some(v), Some(lo), Some(hi)) => format!("{v:.0} ({lo:.0}-{hi:.0})"),
        _ => "-".to_string(),
    }
}

/// The KPIs as text tables.
pub fn text(k: &Kpis) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "throughput: {} replication(s) of {:.2} h: {} arrivals, {} transits, {} finished ({:.2} an hour), {} encounters",
        k.replications,
        k.hours,
        k.all.arrivals,
        k.all.transits,
        k.all.finished,
        k.all.per_hour,
        k.encounters
    );
    let _ = writeln!(
        s,
        "  transit time mean {} s, p95 {} s; waiting mean {} s, p95 {} s; near misses per 1,000 transits {}; UKC exceedances per 1,000 {}; bank contacts {}",
        num(k.all.transit_s.mean, 0),
        num(k.all.transit_s.p95, 0),
        num(k.all.wait_s.mean, 0),
        num(k.all.wait_s.p95, 0),
        rate(&k.all.near_miss),
        rate(&k.all.ukc_exceedance),
        k.all.bank_contacts
    );
    let _ = writeln!(
        s,
        "\n{:<16} {:>8} {:>8} {:>7} {:>9} {:>9} {:>8} {:>8} {:>16} {:>14} {:>6}",
        "class",
        "transits",
        "finished",
        "per h",
        "transit s",
        "p95 s",
        "wait s",
        "p95 s",
        "near miss /1000",
        "UKC exc /1000",
        "bank"
    );
    for c in &k.classes {
        let _ = writeln!(
            s,
            "{:<16} {:>8} {:>8} {:>7.2} {:>9} {:>9} {:>8} {:>8} {:>16} {:>14} {:>6}",
            c.class,
            c.transits,
            c.finished,
            c.per_hour,
            num(c.transit_s.mean, 0),
            num(c.transit_s.p95, 0),
            num(c.wait_s.mean, 0),
            num(c.wait_s.p95, 0),
            rate(&c.near_miss),
            rate(&c.ukc_exceedance),
            c.bank_contacts
        );
    }
    let _ = writeln!(
        s,
        "\n{:<16} {:>8} {:<34} {:>9} {:>9} {:>12} {:>16} {:>8} {:>6}",
        "reach",
        "passages",
        "ships per hour (direction)",
        "time s",
        "p95 s",
        "meeting wait",
        "near miss /1000",
        "UKC exc",
        "bank"
    );
    for r in &k.reaches {
        let dirs: Vec<String> = r
            .directions
            .iter()
            .map(|d| format!("{:.2} to {}", d.per_hour, d.to))
            .collect();
        let waits = match r.meeting_waits.mean {
            Some(m) => format!("{} x {m:.0} s", r.meeting_waits.n),
            None => "-".to_string(),
        };
        let _ = writeln!(
            s,
            "{:<16} {:>8} {:<34} {:>9} {:>9} {:>12} {:>16} {:>8} {:>6}",
            r.leg,
            r.passages,
            dirs.join(", "),
            num(r.passage_s.mean, 0),
            num(r.passage_s.p95, 0),
            waits,
            rate(&r.near_miss),
            r.ukc_exceedances,
            r.bank_contacts
        );
    }
    let queued: Vec<String> = k
        .queues
        .iter()
        .filter(|q| q.max > 0)
        .map(|q| format!("{} mean {:.2}, max {}", q.node, q.mean, q.max))
        .collect();
    if k.all.diverged > 0 {
        let _ = writeln!(
            s,
            "\n{} transit(s) diverged (hull model), taken out of their runs: see the failure column of transits",
            k.all.diverged
        );
    }
    if !queued.is_empty() {
        let _ = writeln!(s, "\nqueues: {}", queued.join("; "));
    }
    let _ = writeln!(
        s,
        "\nIWRAP-style estimate (candidates x causation factor) beside the simulated hull contacts:"
    );
    for r in &k.iwrap {
        let _ = writeln!(
            s,
            "  {:<11} {:>6} encounters, {:>5} candidates x {:.1e} = {:.2e} collisions; simulated {}",
            r.encounter,
            r.encounters,
            r.candidates,
            r.causation_factor,
            r.expected_collisions,
            r.simulated_hull_contacts
        );
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stats_and_rates_are_the_textbook_ones() {
        let s = Stat::of([4.0, 1.0, 3.0, 2.0, f64::NAN]);
        assert_eq!((s.n, s.mean, s.max), (4, Some(2.5), Some(4.0)));
        // numpy.quantile([1, 2, 3, 4], 0.95) = 3.85.
        assert!((s.p95.unwrap() - 3.85).abs() < 1e-12);
        assert_eq!(Stat::of([]).mean, None);
        // Newcombe (1998): 10 in 100 is 0.0552 to 0.1744 (Wilson), so 100 per 1,000 (55-174).
        let r = Per1000::of(10, 100);
        assert!((r.per_1000.unwrap() - 100.0).abs() < 1e-9);
        assert!((r.low.unwrap() - 55.2).abs() < 0.05 && (r.high.unwrap() - 174.4).abs() < 0.05);
        assert_eq!(Per1000::of(0, 0).per_1000, None);
    }
}
