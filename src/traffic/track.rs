//! A route's track: the lane a route helmsman steers by, from the fairway's legs, with each
//! segment's speed limit, the reaches with a meeting rule ([`Span`]) and each leg's part of
//! it ([`LegPart`]); the ideal time to sail it, and the track from a point on.

use crate::fairway::route;
use crate::helm::los::Track;
use crate::helm::passage::Passage;
use crate::helm::reach::Span;
use crate::helm::route::RouteFollower;
use crate::helm::turn::Turning;
use crate::units::kn_to_ms;

use super::transit::LegPart;

/// A route's lane as a track to follow, with each segment's speed limit (infinite where a
/// leg has none).
pub fn route_track(f: &crate::fairway::Fairway, r: &route::Route) -> Track {
    route_track_parts(f, r).0
}

/// [`route_track`], with the legs' parts of it in order.
pub fn route_track_parts(f: &crate::fairway::Fairway, r: &route::Route) -> (Track, Vec<LegPart>) {
    route_track_planned(f, r, &Passage::default())
}

/// [`route_track_parts`] for a ship's passage plan: its corners swung wide, and each bend
/// marked with whether the ship's planned turn fits it.
pub fn route_track_planned(
    f: &crate::fairway::Fairway,
    r: &route::Route,
    passage: &Passage,
) -> (Track, Vec<LegPart>) {
    let segs = r.lane_segments(f);
    let lane = r.lane(f, &passage.swings);
    let legs: Vec<usize> = lane.on.iter().map(|&j| segs[j].leg).collect();
    let points = lane.points;
    let speed_limit_m_s = legs
        .iter()
        .map(|&l| f.legs[l].speed_limit_kn.map_or(f64::INFINITY, kn_to_ms))
        .collect();
    // The lane's room to each bottom edge, from where its ends lie across the centre line.
    let room_m = lane
        .on
        .iter()
        .enumerate()
        .map(|(k, &j)| {
            let s = &segs[j];
            let half = 0.5 * f.legs[s.leg].bottom_width_m;
            let (o0, o1) = (s.offset_of(points[k]), s.offset_of(points[k + 1]));
            [half + o0.min(o1), half - o0.max(o1)]
        })
        .collect();
    let mut fits = vec![None; legs.len()];
    for (j, &at) in lane.joins.iter().enumerate() {
        if at > 0 {
            fits[at - 1] = passage.fits.get(j).copied().flatten();
        }
    }
    let track = Track::new(points, speed_limit_m_s, 0.0)
        .with_room(room_m)
        .with_fits(fits);
    // The legs, and those with a meeting rule, each from its first segment's start to its
    // last's end.
    let mut parts: Vec<LegPart> = Vec::new();
    let mut spans: Vec<Span> = Vec::new();
    for (k, &l) in legs.iter().enumerate() {
        let leg = &f.legs[l];
        let (start, end) = (
            track.segment_start_m(k),
            track.segment_start_m(k) + track.segment_length_m(k),
        );
        match parts.last_mut() {
            Some(p) if p.leg == l => p.end_m = end,
            _ => {
                let forward = r.legs.iter().find(|x| x.leg == l).is_none_or(|x| x.forward);
                let (from, to) = if forward {
                    (leg.from, leg.to)
                } else {
                    (leg.to, leg.from)
                };
                parts.push(LegPart {
                    leg: l,
                    from,
                    to,
                    start_m: start,
                    end_m: end,
                });
            }
        }
        let Some(meet_beam_sum_m) = leg.meeting_limit_m() else {
            continue;
        };
        match spans.last_mut() {
            Some(s) if s.leg == l && (s.end_m - start).abs() < 1e-6 => s.end_m = end,
            _ => spans.push(Span {
                leg: l,
                leg_id: leg.id.clone(),
                forward: r.legs.iter().find(|x| x.leg == l).is_none_or(|x| x.forward),
                start_m: start,
                end_m: end,
                meet_beam_sum_m,
                junction: None,
            }),
        }
    }
    (track.with_spans(spans), parts)
}

/// How far `p` = [north, east] is off the lane of track `t`, m: the distance to its nearest
/// point on the segments about segment `k` ([`near_segments`]).
pub fn off_lane_m(t: &Track, k: usize, p: [f64; 2]) -> f64 {
    near_segments(t, k)
        .map(|j| crate::fairway::point_segment(p, t.points[j], t.points[j + 1]))
        .fold(f64::INFINITY, f64::min)
}

/// The segments a ship steering along segment `k` of `t` may be nearest: `k`, the next one,
/// and back to the one before the line it turned from (a ship in a bend is measured to the
/// lines it turns between, not only to the segment its helmsman has switched to; a planned
/// turn switches past the short joins at a node, [`Track::bend`]).
pub fn near_segments(t: &Track, k: usize) -> std::ops::RangeInclusive<usize> {
    let last = t.segments().saturating_sub(1);
    let mut first = k.saturating_sub(1);
    while first > 0 && t.bend(first - 1).onto >= k {
        first -= 1;
    }
    first.saturating_sub(1)..=(k + 1).min(last)
}

/// How far `p` is off the path the route helmsman `r` sails about segment k, m: the nearer
/// of its lane ([`off_lane_m`]) and the arc of each turn at the bends there (a ship cannot
/// sail a lane's corner): the planned turn's, on the ship's own radius
/// ([`crate::helm::turn`]), or for a bend sailed by line of sight the arc its guidance wheels
/// over for, `turn_radius_l` ship lengths tangent to both lanes (the arc the passage plan
/// checks such a bend against, `helm::passage`).
pub fn off_path_m(r: &RouteFollower, k: usize, p: [f64; 2]) -> f64 {
    let t = &r.track;
    near_segments(t, k)
        .filter_map(|j| match r.turns[j] {
            Some(planned) => planned.arc.off_arc_m(p),
            None => guidance_arc(r, j)?.off_arc_m(p),
        })
        .fold(off_lane_m(t, k, p), f64::min)
}

/// The arc the line-of-sight guidance of `r` wheels over for at the bend after segment `j`
/// (module `helm::los`: R tan(turn / 2) before the corner, R = `turn_radius_l` L); None
/// after the last segment or where the guidance has no turning radius.
fn guidance_arc(r: &RouteFollower, j: usize) -> Option<Turning> {
    let t = &r.track;
    let bend = t.bend(j);
    let plan = r.params.guidance_turn()?;
    if bend.onto == j || bend.turn_rad == 0.0 {
        return None;
    }
    let (from, to) = (t.direction_rad(j), t.direction_rad(bend.onto));
    Some(Turning::new(bend.corner, from, to, plan))
}

/// The time to sail a track at `speed` held to each segment's limit, s.
pub fn ideal_time_s(t: &Track, speed: f64) -> f64 {
    (0..t.segments())
        .map(|k| t.segment_length_m(k) / speed.min(t.speed_limit_m_s[k]))
        .sum()
}

/// Where [`track_from`] cuts `t` for `along_m`: the segment, the fraction of it cut off (at
/// most half: a short first segment keeps its end), and the length cut off, m. None for a
/// track without segments.
fn cut(t: &Track, along_m: f64) -> Option<(usize, f64, f64)> {
    let mut left = along_m;
    for k in 0..t.segments() {
        let len = t.segment_length_m(k);
        if left < len || k + 1 == t.segments() {
            let f = (left / len).min(0.5);
            return Some((k, f, t.segment_start_m(k) + f * len));
        }
        left -= len;
    }
    None
}

/// How far along `t` the track [`track_from`] gives for `along_m` starts, m.
pub fn cut_m(t: &Track, along_m: f64) -> f64 {
    cut(t, along_m).map_or(0.0, |(_, _, c)| c)
}

/// The track from `along_m` on: the point there, then the rest; turns are taken over
/// `turn_probe_m` (see [`Track::new`]).
pub fn track_from(t: &Track, along_m: f64, turn_probe_m: f64) -> Track {
    let Some((k, f, cut)) = cut(t, along_m) else {
        return Track::new(t.points.clone(), t.speed_limit_m_s.clone(), turn_probe_m)
            .with_room((0..t.segments()).map(|k| t.room_m(k)).collect())
            .with_fits((0..t.segments()).map(|k| t.fits(k)).collect())
            .with_gains((0..t.segments()).map(|k| t.gains(k)).collect())
            .with_spans(t.spans.clone());
    };
    let (a, b) = (t.points[k], t.points[k + 1]);
    let mut points = vec![[a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])]];
    points.extend_from_slice(&t.points[k + 1..]);
    // The reaches move back by what is cut off.
    let spans = t
        .spans
        .iter()
        .map(|s| Span {
            start_m: s.start_m - cut,
            end_m: s.end_m - cut,
            ..s.clone()
        })
        .collect();
    Track::new(points, t.speed_limit_m_s[k..].to_vec(), turn_probe_m)
        .with_room((k..t.segments()).map(|j| t.room_m(j)).collect())
        .with_fits((k..t.segments()).map(|j| t.fits(j)).collect())
        .with_gains((k..t.segments()).map(|j| t.gains(j)).collect())
        .with_spans(spans)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// North 1 km, a 20 m join, then east: a point on the lane is 0 off it; a ship still on
    /// the first line after its helmsman switched past the join (segment 2) is measured to
    /// that line; a point 30 m off the last line, on either side, is 30 m off.
    #[test]
    fn off_the_lane_is_measured_to_the_lines_a_bend_turns_between() {
        let t = Track::new(
            vec![[0.0, 0.0], [1000.0, 0.0], [1000.0, 20.0], [1000.0, 1000.0]],
            vec![f64::INFINITY; 3],
            0.0,
        );
        assert!(off_lane_m(&t, 0, [500.0, 0.0]).abs() < 1e-9);
        assert!((off_lane_m(&t, 2, [900.0, 5.0]) - 5.0).abs() < 1e-9);
        for side in [-1.0, 1.0] {
            let d = off_lane_m(&t, 2, [1000.0 + side * 30.0, 500.0]);
            assert!((d - 30.0).abs() < 1e-9, "{d}");
        }
    }

    /// A bend sailed by line of sight (a 110 m ship turning within 3 L has no planned turn)
    /// is measured to the arc its guidance wheels over for: north 2 km, then 90 deg to
    /// starboard (or, mirrored, to port), R = 3 L = 330 m. The arc's middle is 97 m off both
    /// lines and on the path; 20 m outside it, 20 m off; on the lines before and after the
    /// arc, as off as off the lane.
    #[test]
    fn a_bend_sailed_by_line_of_sight_is_measured_to_the_guidance_arc() {
        use crate::helm::route::RouteParams;
        use crate::ship::{ModelOptions, Vessel, library};
        use std::sync::Arc;
        let ship = library::load("inland").unwrap();
        let params = Arc::new(RouteParams::new(
            &crate::helm::route::RouteHelmSpec::default(),
            ship.lpp,
            ship.beam,
            ship.draught,
        ));
        let v = Vessel::new("v", ship.clone(), 10.0, ModelOptions::default());
        for side in [1.0, -1.0] {
            let track = Arc::new(Track::new(
                vec![[0.0, 0.0], [2000.0, 0.0], [2000.0, side * 2000.0]],
                vec![f64::INFINITY; 2],
                0.0,
            ));
            let r = RouteFollower::new(track.clone(), params.clone(), &v, 4.0, 0.0);
            assert!(r.turns.iter().all(|t| t.is_none()));
            let radius = 3.0 * ship.lpp;
            let h = std::f64::consts::FRAC_PI_4;
            let centre = [2000.0 - radius, side * radius];
            let at = |out: f64| {
                let q = radius + out;
                [centre[0] + q * h.sin(), centre[1] - side * q * h.cos()]
            };
            let mid = at(0.0);
            assert!((off_lane_m(&track, 1, mid) - radius * (1.0 - h.cos())).abs() < 1e-6);
            assert!(off_path_m(&r, 1, mid) < 1e-6, "{side}");
            assert!((off_path_m(&r, 1, at(20.0)) - 20.0).abs() < 1e-6, "{side}");
            let before = [1000.0, side * 15.0];
            assert!((off_path_m(&r, 0, before) - 15.0).abs() < 1e-9);
        }
    }

    /// Two short joins at a node (3 m and 9 m, as where two lanes offset to starboard meet):
    /// a planned turn switches from the first line straight to the last, and a ship still on
    /// the first line is measured to it, not to the joins.
    #[test]
    fn off_the_lane_looks_back_past_every_join_a_turn_switched_over() {
        let t = Track::new(
            vec![
                [0.0, 0.0],
                [1000.0, 0.0],
                [1003.0, 0.0],
                [1003.0, 9.0],
                [1003.0, 1000.0],
            ],
            vec![f64::INFINITY; 4],
            50.0,
        );
        assert_eq!(t.bend(0).onto, 3);
        assert_eq!(near_segments(&t, 3), 0..=3);
        assert!((off_lane_m(&t, 3, [700.0, 12.0]) - 12.0).abs() < 1e-9);
        assert_eq!(near_segments(&t, 1), 0..=2);
    }
}
