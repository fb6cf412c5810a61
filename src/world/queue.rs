//! Which ships lie in a queue: stopped (slower than [`STOPPED_M_S`], or stranded), told to
//! wait for a reach or a junction, or kept behind a ship that lies in one
//! ([`crate::helm::route::RouteFollower::kept_behind`], while it keeps its distance or holds
//! back). The chain is followed to its head, so every ship of a queue behind a ship waiting
//! at a fork is in it, whatever its speed as it closes up.
//!
//! A ship in a queue is not overtaken ([`crate::helm::colreg`]): the pass would end in the
//! gap the queue keeps, or alongside the ship as it stops. Measured on the bundled harbour
//! (6 h): a feeder waited for the fork's clearance, a general cargo ship and an inland ship
//! closed up behind it at 1-2 kn, a smaller inland ship pulled out to pass the inland ship
//! and stopped in the other lane when it stopped; a ferry passing that one stopped behind it
//! there, and when the queue moved on the two touched.

use crate::helm::threat::STOPPED_M_S;
use crate::helm::{Behaviour, Helm};
use crate::interaction::ship_ship::Hull;

/// Each vessel's place in a queue into `out` (world order), from the helmsmen's orders of the
/// last step and the hulls of this one.
pub fn queued_into(
    helms: &[Helm],
    hulls: &[Hull],
    stranded: &[bool],
    ids: &[usize],
    out: &mut Vec<bool>,
) {
    out.clear();
    out.extend((0..helms.len()).map(|k| {
        stranded[k]
            || hulls[k].speed.abs() < STOPPED_M_S
            || helms[k].behaviour() == Behaviour::Waiting
    }));
    // Behind whom each ship keeps its distance, by world index.
    let behind = |k: usize| {
        let r = helms[k].route()?;
        if !matches!(
            r.behaviour,
            Behaviour::KeepingDistance | Behaviour::HoldingBack
        ) {
            return None;
        }
        ids.binary_search(&r.kept_behind?).ok()
    };
    // Only ever set, so the passes end; vessels enter in order and mostly queue behind
    // earlier ones, so one pass usually settles it.
    loop {
        let mut changed = false;
        for k in 0..helms.len() {
            if !out[k] && behind(k).is_some_and(|j| out[j]) {
                out[k] = true;
                changed = true;
            }
        }
        if !changed {
            break;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::helm::route::RouteHelmSpec;
    use crate::traffic::bench;

    /// Six ships in a lane, each given what it keeps its distance to (by id) and how.
    fn queued(orders: &[(Behaviour, Option<usize>)], stranded: &[usize]) -> Vec<bool> {
        let ships = (0..orders.len()).map(|k| {
            let north = 20_000.0 - 1_000.0 * k as f64;
            ([north, 50.0], [30_000.0, 50.0])
        });
        let mut w = bench::sailing(orders.len(), ships, &[RouteHelmSpec::default()]).unwrap();
        for (k, &(b, id)) in orders.iter().enumerate() {
            let r = w.helms[k].route_mut().unwrap();
            r.behaviour = b;
            r.kept_behind = id;
        }
        for &k in stranded {
            w.stranded[k] = true;
        }
        let mut out = vec![true; 2];
        queued_into(&w.helms, &w.hulls, &w.stranded, &w.ids, &mut out);
        out
    }

    #[test]
    fn a_queue_runs_back_from_a_stopped_ship_through_the_ships_kept_behind_it() {
        use Behaviour::{FollowingRoute, HoldingBack, KeepingDistance, Waiting};
        // 0 stranded; 1 keeps its distance to it, 2 holds back behind 1, 3 keeps its
        // distance to 2: all in the queue. 4 follows its route (kept behind 3 at its last
        // orders, but not held by it now), and 5 keeps its distance to 4: neither is.
        let orders = [
            (FollowingRoute, None),
            (KeepingDistance, Some(0)),
            (HoldingBack, Some(1)),
            (KeepingDistance, Some(2)),
            (FollowingRoute, Some(3)),
            (KeepingDistance, Some(4)),
        ];
        assert_eq!(
            queued(&orders, &[0]),
            [true, true, true, true, false, false]
        );
        // Nobody stopped: no queue, however the ships keep their distances.
        assert_eq!(queued(&orders, &[]), [false; 6]);
        // A ship told to wait heads a queue; the chain is followed whatever the world order
        // (here each ship keeps its distance to the one after it).
        let reversed = [
            (KeepingDistance, Some(1)),
            (KeepingDistance, Some(2)),
            (Waiting, None),
            (FollowingRoute, None),
        ];
        assert_eq!(queued(&reversed, &[]), [true, true, true, false]);
    }
}
