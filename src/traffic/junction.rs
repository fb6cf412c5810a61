//! The junctions a route passes, as spans of its track that the world clears one movement at
//! a time ([`crate::helm::reach::Junction`], README "Harbour throughput and risk studies").
//!
//! A junction is a node where three or more legs meet. Its zone along a ship's track runs
//! from Z before the node to Z after it, Z = W + T: W half the widest bottom width of the
//! legs that meet there (the water the ship crosses), T the tangent length of the ship's turn
//! there, R tan(|turn| / 2), with R the radius its passage plan turns with (or the arc its
//! line-of-sight guidance wheels over for), and further where its lane is swung wide for the
//! turn past the middle of a leg (into the half of the ships coming the other way): from
//! where it leaves its own half to where it is back. The ship asks for the zone, stops short
//! of it and leaves it as it does a reach with a meeting rule ([`crate::helm::reach`]).
//! Measured on the bundled harbour before the swing was counted: a general cargo ship bound
//! for the anchorage, its lane swung 130 m to port over the 2 km before the fork, stopped
//! there for the junction (an anchorage departure held it) and was met head-on by that
//! departure coming down its own lane.
//!
//! Choice (narrows'): a junction zone that overlaps a reach with a meeting rule, or the zone
//! of a junction before it, is left out: the reach's own rule orders the ships there, and a
//! helmsman holds one claim at a time.

use std::sync::Arc;

use crate::fairway::{Fairway, Traffic, point_segment};
use crate::helm::los::Track;
use crate::helm::reach::{Junction, Span};
use crate::helm::route_settings::RouteParams;
use crate::units::wrap_pi;

use super::transit::LegPart;

/// A join between two legs' lanes shorter than this is not the direction of either, m.
const JOIN_M: f64 = 20.0;

/// The point `along_m` along `t`, m [north, east].
fn point_at(t: &Track, along_m: f64) -> [f64; 2] {
    let n = t.segments();
    let k = (0..n)
        .rev()
        .find(|&k| t.segment_start_m(k) <= along_m)
        .unwrap_or(0);
    let (a, b) = (t.points[k], t.points[k + 1]);
    let f = ((along_m - t.segment_start_m(k)) / t.segment_length_m(k).max(1e-9)).clamp(0.0, 1.0);
    [a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])]
}

/// The segments of `t` that lie within `[start_m, end_m]` along it.
fn segments_in(t: &Track, start_m: f64, end_m: f64) -> impl Iterator<Item = usize> + '_ {
    (0..t.segments()).filter(move |&k| {
        let s = t.segment_start_m(k);
        s < end_m && s + t.segment_length_m(k) > start_m
    })
}

/// Whether `p` lies more than [`HALF_MARGIN_M`] to port of the centre line of leg `l`, sailed
/// `forward` (from its `from` node to its `to`), where the leg has two halves: a two-way leg
/// whose lanes are off its centre line.
fn in_other_half(f: &Fairway, l: usize, forward: bool, p: [f64; 2]) -> bool {
    let leg = &f.legs[l];
    if leg.traffic != Traffic::TwoWay || leg.lane_offset_m == Some(0.0) {
        return false;
    }
    let c = &leg.centreline;
    let nearest = c
        .windows(2)
        .enumerate()
        .map(|(j, w)| (point_segment(p, w[0], w[1]), j, w))
        .min_by(|a, b| a.0.total_cmp(&b.0));
    let Some((_, j, w)) = nearest else {
        return false;
    };
    let (dn, de) = (w[1][0] - w[0][0], w[1][1] - w[0][1]);
    // Beyond the leg's ends (a corner of the lane past the node, in the next leg's water),
    // not in either half of it.
    let q = ((p[0] - w[0][0]) * dn + (p[1] - w[0][1]) * de) / (dn * dn + de * de).max(1e-9);
    if (j == 0 && q < 0.0) || (j + 2 == c.len() && q > 1.0) {
        return false;
    }
    // To starboard of the centre line as drawn (x north, y east), m.
    let starboard = (-(p[0] - w[0][0]) * de + (p[1] - w[0][1]) * dn) / dn.hypot(de).max(1e-9);
    let to_port = if forward { -starboard } else { starboard };
    to_port > HALF_MARGIN_M
}

/// A lane point this far past the centre line is in the other half, m (a choice: clear of
/// rounding, well inside any lane's offset).
const HALF_MARGIN_M: f64 = 1.0;

/// The junction spans of track `t`, whose legs' parts are `parts`, for a ship with route
/// settings `params` (module header).
pub fn junction_spans(
    f: &Fairway,
    t: &Track,
    parts: &[LegPart],
    params: &RouteParams,
) -> Vec<Span> {
    let mut spans = Vec::new();
    for w in parts.windows(2) {
        let (inp, out) = (&w[0], &w[1]);
        let node = inp.to;
        if !f.is_junction(node) || out.from != node {
            continue;
        }
        let half_width = f
            .legs_at(node)
            .map(|l| 0.5 * l.bottom_width_m)
            .fold(0.0, f64::max);
        // The turn there, from the in-part's last segment to the out-part's first, over the
        // short joins between the lanes.
        let last_in = segments_in(t, inp.start_m, inp.end_m)
            .filter(|&k| t.segment_length_m(k) >= JOIN_M)
            .last();
        let first_out =
            segments_in(t, out.start_m, out.end_m).find(|&k| t.segment_length_m(k) >= JOIN_M);
        let tangent_m = match (last_in, first_out) {
            (Some(a), Some(b)) => {
                let turn = wrap_pi(t.direction_rad(b) - t.direction_rad(a)).abs();
                let radius_m = params
                    .plan_for(t.fits(a))
                    .map(|(p, _)| p.radius_m)
                    .or(params.guidance_turn().map(|g| g.radius_m))
                    .unwrap_or(0.0);
                radius_m * (0.5 * turn).tan()
            }
            _ => 0.0,
        };
        let zone_m = half_width + tangent_m;
        // A lane swung wide for the turn past the middle of the leg, into the water of the
        // ships coming the other way, is in the zone from where it leaves its own half.
        let swung_from = segments_in(t, inp.start_m, inp.end_m)
            .filter(|&k| in_other_half(f, inp.leg, inp.to == f.legs[inp.leg].to, t.points[k + 1]))
            .map(|k| t.segment_start_m(k))
            .reduce(f64::min)
            .unwrap_or(f64::INFINITY);
        let swung_to = segments_in(t, out.start_m, out.end_m)
            .filter(|&k| in_other_half(f, out.leg, out.to == f.legs[out.leg].to, t.points[k]))
            .map(|k| t.segment_start_m(k) + t.segment_length_m(k))
            .reduce(f64::max)
            .unwrap_or(0.0);
        let swung = swung_from.is_finite() || swung_to > 0.0;
        let start_m = (inp.end_m - zone_m).min(swung_from).max(0.0);
        let end_m = (inp.end_m + zone_m).max(swung_to).min(t.length_m());
        let mut path = vec![point_at(t, start_m)];
        path.extend(segments_in(t, start_m, end_m).skip(1).map(|k| t.points[k]));
        path.push(point_at(t, end_m));
        let leg = &f.legs[inp.leg];
        spans.push(Span {
            leg: inp.leg,
            leg_id: f.nodes[node].id.clone(),
            forward: leg.to == node,
            start_m,
            end_m,
            meet_beam_sum_m: 0.0,
            junction: Some(Junction {
                node,
                movement: [inp.leg, out.leg],
                path: Arc::from(path),
                swung,
            }),
        });
    }
    spans
}

/// `reaches` (the track's spans with a meeting rule) with `junctions` put in along the track,
/// less each junction that overlaps a reach or the junction before it (module header).
pub fn merged(reaches: &[Span], junctions: Vec<Span>) -> Vec<Span> {
    let overlaps = |a: &Span, b: &Span| a.start_m < b.end_m && b.start_m < a.end_m;
    let mut out: Vec<Span> = reaches.to_vec();
    for j in junctions {
        if !out.iter().any(|s| overlaps(s, &j)) {
            out.push(j);
        }
    }
    out.sort_by(|a, b| a.start_m.total_cmp(&b.start_m));
    out
}
