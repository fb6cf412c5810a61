//! Vessels leaving a traffic run's world: at their destinations, diverged (under
//! `drop_diverged`), or stranded and cleared (the `cleared` incident policy); and the first
//! stranding ending the run (`ends_run`). Each leaves the same way ([`Traffic::retire`]): its
//! validity tally kept, its transit's wait and passage closed.

use super::{Traffic, Transit, incident};
use crate::helm::Helm;

impl Traffic {
    /// Take the vessels not in `keep` (by world index) out of the world; `mark` records why
    /// on each one's transit, at the world's time.
    fn retire(&mut self, keep: &[bool], mark: impl Fn(&mut Transit, f64)) {
        let w = &self.world;
        for (i, v) in w.vessels.iter().enumerate() {
            if !keep[i] {
                self.left_validity.merge(&v.validity);
                let t = &mut self.transits[self.arrival_of[w.ids[i]]];
                mark(t, w.time);
                t.waiting(None, w.time);
                t.end_passage(w.time);
            }
        }
        self.world.retain(keep);
    }

    /// Take the vessel that diverged out of the world. Its step has been taken by every
    /// vessel (the clock has moved on); the events stage of that step is skipped, so the
    /// others' ongoing events lose one step of their length.
    pub(super) fn drop(&mut self, e: &crate::error::Divergence) {
        let keep: Vec<bool> = self
            .world
            .vessels
            .iter()
            .map(|v| v.name != e.vessel)
            .collect();
        let why = format!("{}: {}", e.reason, e.state);
        self.retire(&keep, |t, _| t.diverged = Some((e.time_s, why.clone())));
    }

    /// The stranded vessels whose time is up are taken out of the world (the `cleared`
    /// policy), and the first stranding ends the run (`ends_run`).
    pub(super) fn clear_incidents(&mut self) {
        let (w, policy) = (&self.world, self.setup.incident);
        if policy.after == incident::After::EndsRun
            && self.ended_s.is_none()
            && w.stranded.iter().any(|&s| s)
        {
            self.ended_s = Some(w.time);
        }
        if policy.after != incident::After::Cleared {
            return;
        }
        let keep: Vec<bool> = (0..w.vessels.len())
            .map(|i| {
                let t = &self.transits[self.arrival_of[w.ids[i]]];
                !t.stranded_s.is_some_and(|s| policy.cleared(s, w.time))
            })
            .collect();
        if keep.iter().all(|&k| k) {
            return;
        }
        self.retire(&keep, |t, now| t.cleared_s = Some(now));
    }

    /// The vessels at their destinations leave the world.
    pub(super) fn leave(&mut self) {
        if !self.world.helms.iter().any(Helm::arrived) {
            return;
        }
        let keep: Vec<bool> = self.world.helms.iter().map(|h| !h.arrived()).collect();
        self.retire(&keep, |t, now| t.arrived_s = Some(now));
    }
}
