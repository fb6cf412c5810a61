//! Routes: shortest paths on the fairway graph (petgraph's Dijkstra), by distance or by time at
//! each leg's speed limit. A one-way leg can be sailed from its `from` node to its `to` node
//! only. A route is a sequence of legs, each with its direction, and a lane offset: ships keep
//! to starboard of the centreline.
//!
//! Choice: the lane offset on a two-way leg is a quarter of its bottom width to starboard (the
//! middle of the starboard half); on a one-way or alternating leg it is 0 (the centreline).
//! A leg's own `lane_offset_m` replaces either.

use petgraph::algo::dijkstra;
use petgraph::graph::{DiGraph, NodeIndex};
use petgraph::visit::EdgeRef;

use super::{Fairway, Traffic};
use crate::error::InputError;
use crate::units::kn_to_ms;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Cost {
    #[default]
    Distance,
    /// Time at each leg's speed limit (legs without one at [`DEFAULT_SPEED_KN`]).
    Time,
}

/// The speed assumed on a leg without a limit, for time-shortest routes, kn.
pub const DEFAULT_SPEED_KN: f64 = 12.0;

/// One leg of a route, sailed forward (from -> to) or backward.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RouteLeg {
    pub leg: usize,
    pub forward: bool,
    /// Offset to starboard of the centreline, m.
    pub lane_offset_m: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Route {
    pub legs: Vec<RouteLeg>,
    pub length_m: f64,
}

fn leg_cost(f: &Fairway, i: usize, cost: Cost) -> f64 {
    let l = &f.legs[i];
    match cost {
        Cost::Distance => l.length_m(),
        Cost::Time => l.length_m() / kn_to_ms(l.speed_limit_kn.unwrap_or(DEFAULT_SPEED_KN)),
    }
}

/// The water a ship's lane keeps between its hull and the bottom edge on its starboard side,
/// own beams ([`Route::for_beam`]). A choice, from PIANC WG121 (2014)'s bank clearance of
/// 0.5-1.5 B: one beam.
pub const LANE_BANK_CLEARANCE_B: f64 = 1.0;

/// The lane offset of a leg (see the module's choice).
pub fn lane_offset_m(f: &Fairway, leg: usize) -> f64 {
    let l = &f.legs[leg];
    l.lane_offset_m.unwrap_or(match l.traffic {
        Traffic::OneWay | Traffic::Alternating => 0.0,
        _ => 0.25 * l.bottom_width_m,
    })
}

/// The shortest route from node `from` to node `to`; an error names both when there is none.
pub fn shortest(f: &Fairway, from: &str, to: &str, cost: Cost) -> Result<Route, InputError> {
    let (a, b) = (
        f.node_or_error(from, &f.source, "route.from")?,
        f.node_or_error(to, &f.source, "route.to")?,
    );
    let mut g = DiGraph::<usize, (usize, bool, f64)>::new();
    let ix: Vec<NodeIndex> = (0..f.nodes.len()).map(|i| g.add_node(i)).collect();
    for (i, l) in f.legs.iter().enumerate() {
        let c = leg_cost(f, i, cost);
        g.add_edge(ix[l.from], ix[l.to], (i, true, c));
        if l.traffic != Traffic::OneWay {
            g.add_edge(ix[l.to], ix[l.from], (i, false, c));
        }
    }
    let dist = dijkstra(&g, ix[a], Some(ix[b]), |e| e.weight().2);
    if !dist.contains_key(&ix[b]) {
        return Err(InputError::new(
            &f.source,
            "route.to",
            format!(
                "'{to}' cannot be reached from '{from}' (no chain of legs joins them{})",
                if f.legs.iter().any(|l| l.traffic == Traffic::OneWay) {
                    ", one-way legs counted one way"
                } else {
                    ""
                }
            ),
            "add the missing leg, or choose nodes that are joined",
        ));
    }
    // Walk back from the destination along edges that keep the Dijkstra distances.
    let mut legs = Vec::new();
    let mut at = ix[b];
    while at != ix[a] {
        let here = dist[&at];
        let e = g
            .edges_directed(at, petgraph::Direction::Incoming)
            .filter(|e| dist.contains_key(&e.source()))
            .min_by(|x, y| {
                let ex = (dist[&x.source()] + x.weight().2 - here).abs();
                let ey = (dist[&y.source()] + y.weight().2 - here).abs();
                ex.total_cmp(&ey).then(x.weight().0.cmp(&y.weight().0))
            })
            .expect("a reached node has a predecessor");
        let (leg, forward, _) = *e.weight();
        legs.push(RouteLeg {
            leg,
            forward,
            lane_offset_m: lane_offset_m(f, leg),
        });
        at = e.source();
    }
    legs.reverse();
    let length_m = legs.iter().map(|r| f.legs[r.leg].length_m()).sum();
    Ok(Route { legs, length_m })
}

impl Route {
    /// The route as a ship of `beam_m` sails it: on a two-way leg with the default lane, the
    /// lane comes in from a quarter of the width to what leaves [`LANE_BANK_CLEARANCE_B`]
    /// beams between its hull and the starboard edge, never past the centre line (a 26 m
    /// ship in a 90 m berth approach steers 6 m to starboard of the middle, not 22.5 m).
    pub fn for_beam(mut self, f: &Fairway, beam_m: f64) -> Route {
        for r in &mut self.legs {
            if f.legs[r.leg].lane_offset_m.is_none() {
                let most =
                    0.5 * f.legs[r.leg].bottom_width_m - (0.5 + LANE_BANK_CLEARANCE_B) * beam_m;
                r.lane_offset_m = r.lane_offset_m.min(most.max(0.0));
            }
        }
        self
    }

    /// The route's track as points [north, east]: each leg's centreline in the direction
    /// sailed, offset to starboard by its lane offset (see [`Route::track_legs`]).
    pub fn track(&self, f: &Fairway) -> Vec<[f64; 2]> {
        self.track_legs(f).0
    }

    /// The track's points, and for each of its segments (points k to k + 1) the fairway leg it
    /// lies on: the lane ([`Route::lane`], joined as `super::lane` describes) with no corner
    /// swung.
    pub fn track_legs(&self, f: &Fairway) -> (Vec<[f64; 2]>, Vec<usize>) {
        let segs = self.lane_segments(f);
        let lane = self.lane(f, &[]);
        let legs = lane.on.iter().map(|&j| segs[j].leg).collect();
        (lane.points, legs)
    }
}
