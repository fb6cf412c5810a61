//! The meeting-rules stage: which ship may enter a reach that ships may not meet in
//! ([`crate::helm::reach`]: an alternating leg, or one with a sum-of-beams limit), decided
//! for all of them at once, on one thread, in a fixed order.
//!
//! A ship in the reach, or already granted it, holds it (a stranded ship holds nothing). The others are taken in the order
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
    /// Holders first.
    holds: bool,
    request_s: f64,
    id: usize,
    /// World index, and the span's index in its track.
    index: usize,
    span: usize,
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
                holds: c.granted || c.inside,
                request_s: c.request_s,
                id: self.ids[k],
                index: k,
                span: c.span,
            });
        }
        if entries.is_empty() {
            return;
        }
        entries.sort_by(|a, b| {
            (a.key, !a.holds)
                .cmp(&(b.key, !b.holds))
                .then(a.request_s.total_cmp(&b.request_s))
                .then(a.id.cmp(&b.id))
        });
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
                // In its way: a ship before it in the order (a holder, or one that asked
                // earlier) coming the other way too wide to meet, or whose path through the
                // junction nears its own.
                let blocker = if e.holds {
                    None
                } else {
                    let (span, beam) = span_of(&e);
                    entries[start..k]
                        .iter()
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
