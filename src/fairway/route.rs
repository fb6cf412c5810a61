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
    /// lies on.
    ///
    /// Each centreline segment is offset by the segment normal. Consecutive offset segments
    /// are joined where their lines cross, if they cross within both segments (the inside of
    /// a bend, or a lane that meets the next one inside both legs). Otherwise (the outside of a
    /// bend, or a wide leg's lane running into a narrower leg's) the corner is cut: the track
    /// leaves the first lane a distance D before its end and joins the second D after its
    /// start, D being the gap between the two ends (at most half of either segment). So the
    /// track never doubles back across a junction and stays within both legs' water.
    pub fn track_legs(&self, f: &Fairway) -> (Vec<[f64; 2]>, Vec<usize>) {
        // Every offset segment, with its leg.
        let mut segs: Vec<([f64; 2], [f64; 2], usize)> = Vec::new();
        for r in &self.legs {
            let mut line = f.legs[r.leg].centreline.clone();
            if !r.forward {
                line.reverse();
            }
            for w in line.windows(2) {
                let (dx, dy) = (w[1][0] - w[0][0], w[1][1] - w[0][1]);
                let l = (dx * dx + dy * dy).sqrt();
                let right = [-dy / l * r.lane_offset_m, dx / l * r.lane_offset_m];
                let q = |p: [f64; 2]| [p[0] + right[0], p[1] + right[1]];
                segs.push((q(w[0]), q(w[1]), r.leg));
            }
        }
        let mut out: Vec<[f64; 2]> = Vec::new();
        let mut legs = Vec::new();
        let push = |out: &mut Vec<[f64; 2]>, legs: &mut Vec<usize>, p: [f64; 2], leg: usize| {
            if out.last().is_none_or(|o| super::dist(*o, p) > 1e-6) {
                if !out.is_empty() {
                    legs.push(leg);
                }
                out.push(p);
            }
        };
        let Some(first) = segs.first() else {
            return (out, legs);
        };
        push(&mut out, &mut legs, first.0, first.2);
        for k in 0..segs.len() {
            let (a0, a1, leg) = segs[k];
            match segs.get(k + 1) {
                None => push(&mut out, &mut legs, a1, leg),
                Some(&(b0, b1, next_leg)) => match miter(a0, a1, b0, b1) {
                    Some(m) => push(&mut out, &mut legs, m, leg),
                    None => {
                        let (pa, pb) = cut_corner(a0, a1, b0, b1);
                        push(&mut out, &mut legs, pa, leg);
                        push(&mut out, &mut legs, pb, next_leg);
                    }
                },
            }
        }
        (out, legs)
    }
}

/// Where segment a0-a1 crosses segment b0-b1, if it does (lines within about 0.5 deg of
/// parallel do not cross).
fn miter(a0: [f64; 2], a1: [f64; 2], b0: [f64; 2], b1: [f64; 2]) -> Option<[f64; 2]> {
    if super::dist(a1, b0) <= 1e-9 {
        return Some(a1);
    }
    let (da, db) = (
        [a1[0] - a0[0], a1[1] - a0[1]],
        [b1[0] - b0[0], b1[1] - b0[1]],
    );
    let cross = da[0] * db[1] - da[1] * db[0];
    let scale = (da[0].hypot(da[1])) * (db[0].hypot(db[1]));
    // Lines within about 0.5 deg of parallel do not meet usefully.
    if cross.abs() < 1e-2 * scale {
        return None;
    }
    let w = [b0[0] - a0[0], b0[1] - a0[1]];
    let ta = (w[0] * db[1] - w[1] * db[0]) / cross;
    let tb = (w[0] * da[1] - w[1] * da[0]) / cross;
    ((0.0..=1.0).contains(&ta) && (0.0..=1.0).contains(&tb))
        .then(|| [a0[0] + ta * da[0], a0[1] + ta * da[1]])
}

/// The corner cut between segments a and b: D before a's end and D after b's start, with D
/// the gap between the ends, at most half of either segment.
fn cut_corner(a0: [f64; 2], a1: [f64; 2], b0: [f64; 2], b1: [f64; 2]) -> ([f64; 2], [f64; 2]) {
    let (la, lb) = (super::dist(a0, a1), super::dist(b0, b1));
    let d = super::dist(a1, b0).min(0.5 * la).min(0.5 * lb);
    let fa = d / la;
    let fb = d / lb;
    (
        [a1[0] - fa * (a1[0] - a0[0]), a1[1] - fa * (a1[1] - a0[1])],
        [b0[0] + fb * (b1[0] - b0[0]), b0[1] + fb * (b1[1] - b0[1])],
    )
}
