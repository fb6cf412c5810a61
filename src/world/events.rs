//! Events of a run (design.md step 7): grounding (UKC <= 0), bank contact and hull contact.
//! Each is logged once when it starts, with the time it lasted; a run goes on through them,
//! since a study wants to know how often and how long, not only whether.

use serde::Serialize;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum EventKind {
    Grounding,
    BankContact,
    HullContact,
}

impl EventKind {
    pub fn name(self) -> &'static str {
        match self {
            EventKind::Grounding => "grounding",
            EventKind::BankContact => "bank_contact",
            EventKind::HullContact => "hull_contact",
        }
    }
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Event {
    pub kind: EventKind,
    /// The vessel (index), and the other one for a hull contact.
    pub vessel: usize,
    pub other: Option<usize>,
    pub start_s: f64,
    pub duration_s: f64,
}

/// The events so far, and which are going on.
#[derive(Debug, Clone, Default)]
pub struct Log {
    pub events: Vec<Event>,
    /// Index into `events` of the ongoing event per (vessel, kind), or per pair.
    ongoing: Vec<[Option<usize>; 2]>,
    ongoing_pairs: Vec<((usize, usize), usize)>,
}

impl Log {
    pub fn new(vessels: usize) -> Log {
        Log {
            events: Vec::new(),
            ongoing: vec![[None; 2]; vessels],
            ongoing_pairs: Vec::new(),
        }
    }

    fn slot(kind: EventKind) -> usize {
        match kind {
            EventKind::Grounding => 0,
            _ => 1,
        }
    }

    /// Whether `kind` holds for a vessel at the end of a step of `dt` ending at `t`.
    pub fn set(&mut self, vessel: usize, kind: EventKind, holds: bool, t: f64, dt: f64) {
        let slot = &mut self.ongoing[vessel][Self::slot(kind)];
        match (holds, *slot) {
            (true, Some(k)) => self.events[k].duration_s += dt,
            (true, None) => {
                *slot = Some(self.events.len());
                self.events.push(Event {
                    kind,
                    vessel,
                    other: None,
                    start_s: t,
                    duration_s: 0.0,
                });
            }
            (false, _) => *slot = None,
        }
    }

    /// Whether two hulls touch at the end of a step.
    pub fn set_pair(&mut self, i: usize, j: usize, holds: bool, t: f64, dt: f64) {
        let pos = self.ongoing_pairs.iter().position(|(p, _)| *p == (i, j));
        match (holds, pos) {
            (true, Some(p)) => self.events[self.ongoing_pairs[p].1].duration_s += dt,
            (true, None) => {
                self.ongoing_pairs.push(((i, j), self.events.len()));
                self.events.push(Event {
                    kind: EventKind::HullContact,
                    vessel: i,
                    other: Some(j),
                    start_s: t,
                    duration_s: 0.0,
                });
            }
            (false, Some(p)) => {
                self.ongoing_pairs.swap_remove(p);
            }
            (false, None) => {}
        }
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
            l.set(0, EventKind::Grounding, holds, k as f64, 1.0);
        }
        assert_eq!(l.events.len(), 2);
        assert_eq!((l.events[0].start_s, l.events[0].duration_s), (1.0, 2.0));
        assert_eq!(l.events[1].start_s, 5.0);
        l.set_pair(0, 1, true, 0.0, 1.0);
        l.set_pair(0, 1, true, 1.0, 1.0);
        assert_eq!(l.events.len(), 3);
        assert_eq!(l.events[2].duration_s, 1.0);
    }
}
