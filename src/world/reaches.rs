//! The meeting-rules stage: which ship may enter a reach that ships may not meet in
//! ([`crate::helm::reach`]: an alternating leg, or one with a sum-of-beams limit), decided
//! for all of them at once, on one thread, in a fixed order.
//!
//! A ship in the reach, or already granted it, holds it (a stranded ship holds nothing). A
//! ship stopped behind another that waits for the same reach (keeping its distance to it,
//! [`crate::helm::route::RouteFollower::kept_behind`]) waits for it: it cannot go through the
//! reach first, so it neither holds a grant nor keeps others out ([`order`]). Measured on the
//! bundled harbour: a general cargo ship bound for berth-3 asked for the basin's clearance
//! from further out than the inland ship ahead of it in its lane (its stopping distance is
//! longer), was granted it first, swung wide (so it goes through alone), and came up behind
//! the inland ship stopped for it; neither moved again, nor did the 15 ships behind them.
//! The others are taken in the order
//! they asked (then by id): a ship is granted the reach if no ship holding it comes the other
//! way with beams too wide to meet it, and no ship that asked before it and still waits
//! would be in its way (so that ships sailing one way do not keep the reach from a ship
//! waiting at its other end: the reach alternates). A junction's clearance is granted the
//! same way, a ship being in another's way where their paths through it near each other
//! ([`crate::helm::reach::Span::kept_out_by`]). A ship refused is told whom it waits
//! for. Only the ships with a claim are visited, so a fairway without meeting rules costs a
//! pass over the helmsmen.

use super::World;
use crate::helm::reach::path_gap_m;

/// One claim, as the stage sorts it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Entry {
    /// The reach's leg or the junction's node ([`crate::helm::reach::Span::key`]).
    key: (bool, usize),
    /// Granted at the last step, and its bow in the reach.
    granted: bool,
    inside: bool,
    /// The ship it keeps its distance to, and, where that ship waits for the same reach,
    /// the same: it waits behind it ([`order`]).
    kept_behind: Option<usize>,
    behind: Option<usize>,
    request_s: f64,
    id: usize,
    /// World index, and the span's index in its track.
    index: usize,
    span: usize,
}

impl Entry {
    /// It holds the reach (decided first): granted it, or in it, and waiting behind no one.
    fn holds(&self) -> bool {
        (self.granted || self.inside) && self.behind.is_none()
    }
}

/// The order the claims are decided in (module header): which ships wait behind another
/// (a ship stopped keeping its distance to a ship that waits for the same reach, neither
/// granted it nor in it), and a grant such a ship had is held no longer, even where its bow
/// is in the reach (the general cargo ship above had come into the basin's zone, abreast of
/// the inland ship that waited there); then grouped by reach, the holders first, by the time
/// they asked, then by id.
fn order(entries: &mut [Entry]) {
    // A ship waits for the reach where it does not hold it: so a ship behind one that waits
    // behind a third waits too (the passes repeat until none changes; each sets a ship's
    // wait for good, so at most one pass a ship).
    let mut changed = true;
    while changed {
        changed = false;
        for k in 0..entries.len() {
            let e = entries[k];
            let Some(ahead) = e.kept_behind.filter(|_| e.behind.is_none()) else {
                continue;
            };
            if entries
                .iter()
                .any(|o| o.id == ahead && o.key == e.key && !o.holds())
            {
                entries[k].behind = Some(ahead);
                changed = true;
            }
        }
    }
    entries.sort_by(|a, b| {
        (a.key, !a.holds())
            .cmp(&(b.key, !b.holds()))
            .then(a.request_s.total_cmp(&b.request_s))
            .then(a.id.cmp(&b.id))
    });
}

impl World {
    /// The meeting rules and the junctions' clearances: each claim granted or refused.
    pub fn reaches(&mut self) {
        let entries = &mut self.reach_claims;
        entries.clear();
        for (k, h) in self.helms.iter().enumerate() {
            let Some(r) = h.route() else { continue };
            let Some(c) = r.reach.claim else { continue };
            // A stranded ship holds nothing: it is an obstacle the others see (broadcast as
            // stopped) and keep their distance from, or pass where there is room. Measured on
            // the bundled harbour: a feeder stranded in the berth-3 arm, still in the basin's
            // junction zone, held the basin's clearance for the rest of the run; a ship bound
            // for berth-1 waited for it, and the 17 behind that ship for them.
            if self.stranded[k] {
                continue;
            }
            entries.push(Entry {
                key: r.track.spans[c.span].key(),
                granted: c.granted,
                inside: c.inside,
                kept_behind: r.kept_behind.filter(|_| r.holding),
                behind: None,
                request_s: c.request_s,
                id: self.ids[k],
                index: k,
                span: c.span,
            });
        }
        if entries.is_empty() {
            return;
        }
        order(entries);
        let (helms, vessels, gaps) = (&self.helms, &self.vessels, &mut self.junction_gaps);
        let span_of = |e: &Entry| {
            let r = helms[e.index]
                .route()
                .expect("a claim is a route helmsman's");
            (&r.track.spans[e.span], vessels[e.index].ship.beam)
        };
        let mut start = 0;
        while start < entries.len() {
            let key = entries[start].key;
            let end = start + entries[start..].iter().take_while(|e| e.key == key).count();
            for k in start..end {
                let e = entries[k];
                // In its way: the ship it waits behind; or a ship before it in the order (a
                // holder, or one that asked earlier and waits behind none) coming the other
                // way too wide to meet, or whose path through the junction nears its own.
                let blocker = if e.holds() {
                    None
                } else if e.behind.is_some() {
                    e.behind
                } else {
                    let (span, beam) = span_of(&e);
                    entries[start..k]
                        .iter()
                        .filter(|o| o.behind.is_none())
                        .find(|o| {
                            let (other, other_beam) = span_of(o);
                            // Each pair of paths measured once in a run, by the paths'
                            // addresses (they are shared, never moved, for the run).
                            span.kept_out_by_gap(beam, other, other_beam, |a, b| {
                                let key = (a.path.as_ptr() as usize, b.path.as_ptr() as usize);
                                *gaps
                                    .entry(key)
                                    .or_insert_with(|| path_gap_m(&a.path, &b.path))
                            })
                        })
                        .map(|o| o.id)
                };
                self.reach_verdicts.push((e.index, blocker));
            }
            start = end;
        }
        for (index, blocker) in self.reach_verdicts.drain(..) {
            let r = self.helms[index]
                .route_mut()
                .expect("a claim is a route helmsman's");
            let c = r.reach.claim.as_mut().expect("a claim");
            c.granted = blocker.is_none();
            c.holder = blocker;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn entry(id: usize, request_s: f64, granted: bool, kept_behind: Option<usize>) -> Entry {
        Entry {
            key: (true, 7),
            granted,
            inside: false,
            kept_behind,
            behind: None,
            request_s,
            id,
            index: id,
            span: 0,
        }
    }

    /// A ship stopped keeping its distance to one that waits for the same reach waits behind
    /// it, and a grant it had is held no longer (1 asked first and was granted, then came up
    /// behind 2, which waits), even with its bow in the reach; behind a ship granted the
    /// reach, in it, or waiting for another reach, it waits behind none.
    #[test]
    fn a_ship_held_behind_one_waiting_for_the_reach_waits_behind_it() {
        let mut e = vec![entry(1, 5.0, true, Some(2)), entry(2, 10.0, false, None)];
        order(&mut e);
        let ids: Vec<usize> = e.iter().map(|x| x.id).collect();
        assert_eq!(ids, vec![1, 2]);
        assert_eq!(e[0].behind, Some(2));
        assert!(!e[0].holds());
        assert_eq!(e[1].behind, None);
        for ahead in [
            entry(2, 10.0, true, None),
            Entry {
                inside: true,
                ..entry(2, 10.0, false, None)
            },
            Entry {
                key: (true, 8),
                ..entry(2, 10.0, false, None)
            },
        ] {
            let mut e = vec![entry(1, 5.0, true, Some(2)), ahead];
            order(&mut e);
            let one = e.iter().find(|x| x.id == 1).unwrap();
            assert!(one.behind.is_none() && one.holds(), "{e:?}");
        }
        let mut e = vec![
            Entry {
                inside: true,
                ..entry(1, 5.0, true, Some(2))
            },
            entry(2, 10.0, false, None),
        ];
        order(&mut e);
        assert!(!e[0].holds() && e[0].behind == Some(2));
        // A ship granted the reach behind one in it that waits behind a third waits too.
        let mut e = vec![
            entry(3, 1.0, true, Some(1)),
            Entry {
                inside: true,
                ..entry(1, 5.0, false, Some(2))
            },
            entry(2, 10.0, false, None),
        ];
        order(&mut e);
        let three = e.iter().find(|x| x.id == 3).unwrap();
        assert!(!three.holds() && three.behind == Some(1), "{e:?}");
    }
}
