//! Events of a run (README "Models and their sources", World): grounding (UKC <= 0), bank contact, hull contact and
//! near misses (ship-domain violations, [`super::domain`]). Each is logged once when it
//! starts, with the time it lasted; a run goes on through them, since a study wants to know
//! how often and how long, not only whether. Vessels are named by their world ids, which stay
//! the same while vessels enter and leave.

use std::collections::HashMap;

use serde::Serialize;

use crate::interaction::ship_ship::colreg::Encounter;

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum EventKind {
    Grounding,
    BankContact,
    HullContact,
    NearMiss,
}

impl EventKind {
    pub fn name(self) -> &'static str {
        match self {
            EventKind::Grounding => "grounding",
            EventKind::BankContact => "bank_contact",
            EventKind::HullContact => "hull_contact",
            EventKind::NearMiss => "near_miss",
        }
    }

    pub const ALL: [EventKind; 4] = [
        EventKind::Grounding,
        EventKind::BankContact,
        EventKind::HullContact,
        EventKind::NearMiss,
    ];
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Event {
    pub kind: EventKind,
    /// The vessel (world id), and the other one for a pair's event.
    pub vessel: usize,
    pub other: Option<usize>,
    pub start_s: f64,
    pub duration_s: f64,
    /// Where it started, m [north, east] (the vessel's midship; for a pair, the midpoint).
    pub position_m: [f64; 2],
    /// For a pair's event, its encounter class when it started.
    pub encounter: Option<Encounter>,
}

/// No ongoing event.
const NONE: u32 = u32::MAX;

/// What a vessel is in now, for display: the worst of its ongoing events.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Default)]
pub enum Condition {
    #[default]
    Normal,
    NearMiss,
    /// Hull or bank contact.
    Contact,
    Grounded,
}

impl Condition {
    pub fn name(self) -> &'static str {
        match self {
            Condition::Normal => "normal",
            Condition::NearMiss => "near miss",
            Condition::Contact => "contact",
            Condition::Grounded => "grounded",
        }
    }
}

/// The events so far, and which are going on.
#[derive(Debug, Clone, Default)]
pub struct Log {
    pub events: Vec<Event>,
    /// Index into `events` of the ongoing event per vessel (in world order) and kind
    /// ([`NONE`]: none).
    ongoing: Vec<[u32; 2]>,
    /// Index into `events` of the ongoing event per (id, id, kind) of a pair.
    ongoing_pairs: HashMap<(usize, usize, EventKind), usize>,
    /// The pairs' events seen this step (workspace).
    seen: Vec<(usize, usize, EventKind)>,
}

impl Log {
    pub fn new(vessels: usize) -> Log {
        Log {
            ongoing: vec![[NONE; 2]; vessels],
            ..Log::default()
        }
    }

    fn slot(kind: EventKind) -> usize {
        match kind {
            EventKind::Grounding => 0,
            _ => 1,
        }
    }

    /// Memory held for the ongoing events, bytes (the log itself is not counted).
    pub fn ongoing_bytes(&self) -> usize {
        self.ongoing.capacity() * std::mem::size_of::<[u32; 2]>()
            + self.ongoing_pairs.capacity()
                * std::mem::size_of::<((usize, usize, EventKind), usize)>()
            + self.seen.capacity() * std::mem::size_of::<(usize, usize, EventKind)>()
    }

    /// A vessel entered the world (at the end of the world order).
    pub fn push_vessel(&mut self) {
        self.ongoing.push([NONE; 2]);
    }

    /// Vessels left: keep the ones marked, in order.
    pub fn retain_vessels(&mut self, keep: &[bool]) {
        let mut k = keep.iter();
        self.ongoing.retain(|_| *k.next().unwrap_or(&true));
    }

    /// Whether `kind` holds for the vessel at world index `index` (id `id`, at `position`) at
    /// the end of a step of `dt` ending at `t`.
    #[allow(clippy::too_many_arguments)]
    pub fn set(
        &mut self,
        index: usize,
        id: usize,
        kind: EventKind,
        holds: bool,
        t: f64,
        dt: f64,
        position_m: [f64; 2],
    ) {
        let slot = &mut self.ongoing[index][Self::slot(kind)];
        match (holds, *slot) {
            (true, NONE) => {
                *slot = self.events.len() as u32;
                self.events.push(Event {
                    kind,
                    vessel: id,
                    other: None,
                    start_s: t,
                    duration_s: 0.0,
                    position_m,
                    encounter: None,
                });
            }
            (true, k) => self.events[k as usize].duration_s += dt,
            (false, _) => *slot = NONE,
        }
    }

    /// A pair's event (ids `a` < `b`) holds at the end of a step; `encounter` is asked only
    /// when it starts. Pairs not reported between [`Log::begin_pairs`] and
    /// [`Log::end_pairs`] have ended.
    pub fn pair_holds(
        &mut self,
        (a, b): (usize, usize),
        kind: EventKind,
        t: f64,
        dt: f64,
        position_m: [f64; 2],
        encounter: impl FnOnce() -> Encounter,
    ) {
        let key = (a, b, kind);
        self.seen.push(key);
        match self.ongoing_pairs.get(&key) {
            Some(&k) => self.events[k].duration_s += dt,
            None => {
                self.ongoing_pairs.insert(key, self.events.len());
                self.events.push(Event {
                    kind,
                    vessel: a,
                    other: Some(b),
                    start_s: t,
                    duration_s: 0.0,
                    position_m,
                    encounter: Some(encounter()),
                });
            }
        }
    }

    pub fn begin_pairs(&mut self) {
        self.seen.clear();
    }

    /// End the pairs' events that did not hold this step.
    pub fn end_pairs(&mut self) {
        if self.ongoing_pairs.len() != self.seen.len() {
            let seen = &mut self.seen;
            seen.sort_unstable_by_key(|&(a, b, k)| (a, b, k as u8));
            self.ongoing_pairs.retain(|key, _| {
                seen.binary_search_by_key(&(key.0, key.1, key.2 as u8), |&(a, b, k)| {
                    (a, b, k as u8)
                })
                .is_ok()
            });
        }
    }

    /// Each vessel's condition (world order) from the events going on; `index_of` maps an id
    /// to its world index.
    pub fn conditions_into(
        &self,
        index_of: impl Fn(usize) -> Option<usize>,
        out: &mut Vec<Condition>,
    ) {
        out.clear();
        out.extend(self.ongoing.iter().map(|&[ground, bank]| {
            if ground != NONE {
                Condition::Grounded
            } else if bank != NONE {
                Condition::Contact
            } else {
                Condition::Normal
            }
        }));
        for &(a, b, kind) in self.ongoing_pairs.keys() {
            let c = match kind {
                EventKind::HullContact => Condition::Contact,
                _ => Condition::NearMiss,
            };
            for i in [a, b].into_iter().filter_map(&index_of) {
                out[i] = out[i].max(c);
            }
        }
    }

    /// How many events of each kind ([`EventKind::ALL`] order).
    pub fn counts(&self) -> [usize; 4] {
        let mut c = [0; 4];
        for e in &self.events {
            c[EventKind::ALL
                .iter()
                .position(|k| *k == e.kind)
                .unwrap_or(0)] += 1;
        }
        c
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_event_is_logged_once_with_its_duration() {
        let mut l = Log::new(1);
        for (k, holds) in [false, true, true, true, false, true]
            .into_iter()
            .enumerate()
        {
            l.set(0, 7, EventKind::Grounding, holds, k as f64, 1.0, [0.0; 2]);
        }
        assert_eq!(l.events.len(), 2);
        assert_eq!((l.events[0].start_s, l.events[0].duration_s), (1.0, 2.0));
        assert_eq!((l.events[1].start_s, l.events[1].vessel), (5.0, 7));
        for (t, holds) in [(0.0, true), (1.0, true), (2.0, false), (3.0, true)] {
            l.begin_pairs();
            if holds {
                l.pair_holds((0, 1), EventKind::NearMiss, t, 1.0, [0.0; 2], || {
                    Encounter::HeadOn
                });
            }
            l.end_pairs();
        }
        assert_eq!(l.counts(), [2, 0, 0, 2]);
        assert_eq!(l.events[2].duration_s, 1.0);
        assert_eq!(l.events[3].start_s, 3.0);
        assert_eq!(l.events[3].encounter, Some(Encounter::HeadOn));
    }
}
