//! A departure waits for a gap (COLREG rules 9(b) and 9(d): a vessel leaving a berth or an
//! anchorage, entering the fairway, shall not impede a vessel navigating in it): a vessel whose
//! stream starts at a berth or an anchorage enters only when no vessel under way will be at the
//! junction where its route joins the rest of the fairway while it gets there and clears it,
//! and none is coming down its own leg toward it.
//!
//! - The join: the first node along its route where three or more legs meet.
//! - Its time to the join: the distance along its track from its entry point, at its entry
//!   speed; the gap it needs at the join is [`DEPARTURE_GAP_S`] either side of that time.
//! - A vessel under way (faster than [`UNDER_WAY_M_S`] over ground) is in the way if its
//!   midship is within [`super::ENTRY_CLEARANCE_L`] of the departure's lengths of the join, or
//!   it closes the join and its time to it (distance over closing speed) falls in the gap. A
//!   ship bound for the berth or anchorage the departure leaves, already past the join, is met
//!   in that leg under the meeting rules, as any other.
//! - A stopped or stranded vessel does not hold a departure back here (it would for ever): it
//!   is the entry clearance's and the helmsman's to deal with.
//!
//! Choice (narrows'): 180 s either side, time for a ship of 100-200 m at 5-10 kn to turn into
//! the channel and gather its speed there, and for the one in the channel to pass. Measured on
//! the bundled harbour hour (8 replications of 1 h), where half the hull contacts between two
//! ships under way were an anchorage departure and a ship in the channel: hull contacts 20 -> 14,
//! stranded transits 23 -> 15, bank contacts 8 -> 5; 15 of the 32 anchorage departures waited
//! for a gap, 12-1,800 s (median 320 s). Counting every ship that will reach the join before
//! the departure clears it (not only those in the window) held departures for most of the hour;
//! a window of 60 s before the departure's time to the join and 180 s after it left 18 hull
//! contacts and 19 stranded transits. In the bundled hour of thesis ships (at 5-10 kn, one
//! about every 3 min) an anchorage departure waits up to 27 min, and one due at 45 min is still
//! waiting at the hour's end.

use crate::fairway::{Fairway, NodeKind, dist};
use crate::world::World;

use super::transit::LegPart;

/// The time a departure needs at the join beyond its time to it, s.
pub const DEPARTURE_GAP_S: f64 = 180.0;
/// Over ground, m/s: slower, a vessel is stopped (waiting, or stranded).
pub const UNDER_WAY_M_S: f64 = crate::helm::threat::STOPPED_M_S;

/// Whether a departure from node `at` along `parts` (its route's legs), entering at
/// `entry_m` along its track at `speed_m_s`, with clearance `clear_m`, must wait for a gap
/// (module header). False for a stream that does not start at a berth or an anchorage, or
/// whose route joins nothing.
pub fn must_wait(
    fairway: &Fairway,
    world: &World,
    at: usize,
    parts: &[LegPart],
    entry_m: f64,
    speed_m_s: f64,
    clear_m: f64,
) -> bool {
    if !matches!(
        fairway.nodes[at].kind,
        NodeKind::Berth | NodeKind::Anchorage
    ) {
        return false;
    }
    let Some(part) = parts.iter().find(|p| fairway.is_junction(p.to)) else {
        return false;
    };
    let join = fairway.nodes[part.to].position;
    let to_join_m = (part.end_m - entry_m).max(0.0);
    let t_join_s = to_join_m / speed_m_s.max(UNDER_WAY_M_S);
    world.vessels.iter().any(|v| {
        let [x, y, psi, u, w, _] = v.state;
        let vel = [u * psi.cos() - w * psi.sin(), u * psi.sin() + w * psi.cos()];
        if vel[0].hypot(vel[1]) < UNDER_WAY_M_S {
            return false;
        }
        let closing = |p: [f64; 2]| {
            let d = dist([x, y], p);
            (d, (vel[0] * (p[0] - x) + vel[1] * (p[1] - y)) / d.max(1e-9))
        };
        let (d, c) = closing(join);
        d < clear_m || (c > 0.0 && (d / c - t_join_s).abs() < DEPARTURE_GAP_S)
    })
}
