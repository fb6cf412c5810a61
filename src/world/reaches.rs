//! The meeting-rules stage: which ship may enter a reach that ships may not meet in
//! ([`crate::helm::reach`]: an alternating leg, or one with a sum-of-beams limit), decided
//! for all of them at once, on one thread, in a fixed order.
//!
//! A ship in the reach, or already granted it, holds it. The others are taken in the order
//! they asked (then by id): a ship is granted the reach if no ship holding it comes the other
//! way with beams too wide to meet it, and no ship that asked before it and still waits
//! would be in its way (so that ships sailing one way do not keep the reach from a ship
//! waiting at its other end: the reach alternates). A ship refused is told whom it waits
//! for. Only the ships with a claim are visited, so a fairway without meeting rules costs a
//! pass over the helmsmen.

use super::World;
use crate::helm::reach::beams_meet;

/// One claim, as the stage sorts it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Entry {
    leg: usize,
    /// Holders first.
    holds: bool,
    request_s: f64,
    id: usize,
    /// World index.
    index: usize,
    forward: bool,
    beam: f64,
    meet_beam_sum_m: f64,
}

impl World {
    /// The meeting rules: each claim on a reach granted or refused.
    pub fn reaches(&mut self) {
        let entries = &mut self.reach_claims;
        entries.clear();
        for (k, h) in self.helms.iter().enumerate() {
            let Some(r) = h.route() else { continue };
            let Some(c) = r.reach.claim else { continue };
            let span = &r.track.spans[c.span];
            entries.push(Entry {
                leg: span.leg,
                holds: c.granted || c.inside,
                request_s: c.request_s,
                id: self.ids[k],
                index: k,
                forward: span.forward,
                beam: self.vessels[k].ship.beam,
                meet_beam_sum_m: span.meet_beam_sum_m,
            });
        }
        if entries.is_empty() {
            return;
        }
        entries.sort_by(|a, b| {
            (a.leg, !a.holds)
                .cmp(&(b.leg, !b.holds))
                .then(a.request_s.total_cmp(&b.request_s))
                .then(a.id.cmp(&b.id))
        });
        let mut start = 0;
        while start < entries.len() {
            let leg = entries[start].leg;
            let end = start + entries[start..].iter().take_while(|e| e.leg == leg).count();
            for k in start..end {
                let e = entries[k];
                // In its way: a ship before it in the order (a holder, or one that asked
                // earlier) coming the other way, too wide to meet.
                let blocker = if e.holds {
                    None
                } else {
                    entries[start..k]
                        .iter()
                        .find(|o| {
                            o.forward != e.forward && !beams_meet(o.beam, e.beam, e.meet_beam_sum_m)
                        })
                        .map(|o| o.id)
                };
                let r = self.helms[e.index]
                    .route_mut()
                    .expect("a claim is a route helmsman's");
                let c = r.reach.claim.as_mut().expect("a claim");
                c.granted = blocker.is_none();
                c.holder = blocker;
            }
            start = end;
        }
    }
}
