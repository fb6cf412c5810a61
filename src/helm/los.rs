//! Lookahead-based line-of-sight guidance along a polyline track (Lekkas & Fossen 2012,
//! "Line-of-sight guidance for path following of marine vehicles"; Fossen 2011, Handbook of
//! Marine Craft Hydrodynamics and Motion Control, section 10.3.2):
//!
//!   alpha_k = atan2(east_{k+1} - east_k, north_{k+1} - north_k)    the segment's direction
//!   e = -(x - x_k) sin alpha_k + (y - y_k) cos alpha_k              cross-track error, + to starboard
//!   chi_d = alpha_k + atan(-e / Delta)                              desired course
//!
//! with lookahead distance Delta. The segment switches to the next when the vessel is within
//! the switching radius of the segment's end, or has passed the end (its along-track distance
//! exceeds the segment's length), so that a missed circle does not leave it chasing a point
//! behind it. The switching radius is the larger of the acceptance radius R and the wheel-over
//! distance R_turn tan(|turn| / 2), the distance before a waypoint at which a ship turning on
//! a circle of radius R_turn leaves the old line to arrive tangent to the new one. The route
//! ends (arrival) when the last point is within R, or passed.
//!
//! Choices (the ranges of traffic studies): Delta = 2 L, R = 2 L and R_turn = 3 L (a
//! tactical diameter of 6 L, a moderate-rudder turn in shallow water) by default. The
//! desired course is ordered as the heading. A steady side force (bank suction, a hull's
//! asymmetry, a passing ship) and the crab angle it sails at would leave a standing error
//! under the proportional law alone; the integral LOS of Borhaug, Pavlov and Pettersen (2008,
//! "Integral LOS control for path following of underactuated marine surface vessels in the
//! presence of constant ocean currents", IEEE CDC) takes it out:
//!
//!   chi_d = alpha_k - atan((e + kappa y) / Delta),    dy/dt = U Delta e / (Delta^2 + (e + kappa y)^2)
//!
//! ([`Los::integrate`]; kappa 0 is the plain law).

use crate::units::wrap_pi;

/// A track to follow: points [north, east], m, and each segment's speed limit, m/s; with
/// each segment's direction and the turn at its end, worked out once ([`Track::new`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Track {
    pub points: Vec<[f64; 2]>,
    /// Speed limit of segment k (points k to k + 1), m/s (infinite: none).
    pub speed_limit_m_s: Vec<f64>,
    /// Direction of segment k, rad from north, and its length, m.
    direction: Vec<(f64, f64)>,
    /// tan(|turn| / 2) of the turn at the end of segment k (to the first point at least
    /// `turn_probe_m` beyond it), capped at 2; 0 after the last segment.
    half_turn_tan: Vec<f64>,
    /// The bend after segment k, onto the next segment at least `turn_probe_m` long.
    bends: Vec<Bend>,
    /// The room on each side of segment k's line to its leg's bottom edge, [port, starboard],
    /// m (infinite unless the track is a route's: [`Track::with_room`]).
    room_m: Vec<[f64; 2]>,
    /// Which of the ship's planned turns fits the bend after segment k ([`super::passage`]:
    /// 0 the plan, 1 the tight turn; None unless the track is a planned route's:
    /// [`Track::with_fits`]).
    fits: Vec<Option<usize>>,
    /// The heading gains of segment k where the bank's pull on its lane calls for its own
    /// ([`super::nomoto::Gains::design_near_bank`]); None: the ship's ([`Track::with_gains`]).
    gains: Vec<Option<super::nomoto::Gains>>,
    /// Where segment k starts along the track, m.
    start_m: Vec<f64>,
    /// The reaches with a meeting rule, in order along the track (none unless the track is
    /// a route's: [`Track::with_spans`]).
    pub spans: Vec<super::reach::Span>,
}

impl Track {
    /// A track through `points` with a speed limit per segment. `turn_probe_m` is how far
    /// beyond a waypoint the direction on is taken (the acceptance radius: a short join
    /// between two legs' lane lines is not a turn of its own).
    pub fn new(points: Vec<[f64; 2]>, speed_limit_m_s: Vec<f64>, turn_probe_m: f64) -> Track {
        let n = points.len().saturating_sub(1);
        let direction: Vec<(f64, f64)> = (0..n)
            .map(|k| {
                let (a, b) = (points[k], points[k + 1]);
                ((b[1] - a[1]).atan2(b[0] - a[0]), crate::fairway::dist(a, b))
            })
            .collect();
        let half_turn_tan = (0..n)
            .map(|k| {
                if k + 1 == n {
                    return 0.0;
                }
                let end = points[k + 1];
                let after = points[k + 2..]
                    .iter()
                    .find(|q| crate::fairway::dist(**q, end) >= turn_probe_m)
                    .unwrap_or(&points[n]);
                let next = (after[1] - end[1]).atan2(after[0] - end[0]);
                (0.5 * wrap_pi(next - direction[k].0).abs()).tan().min(2.0)
            })
            .collect();
        let bends = (0..n)
            .map(|k| Bend::after(&points, &direction, k, turn_probe_m))
            .collect();
        let start_m = direction
            .iter()
            .scan(0.0, |at, d| {
                let s = *at;
                *at += d.1;
                Some(s)
            })
            .collect();
        Track {
            points,
            speed_limit_m_s,
            direction,
            half_turn_tan,
            bends,
            start_m,
            spans: Vec::new(),
            room_m: vec![[f64::INFINITY; 2]; n],
            fits: vec![None; n],
            gains: vec![None; n],
        }
    }

    /// The track with, for each segment, its own heading gains where it has them.
    pub fn with_gains(mut self, gains: Vec<Option<super::nomoto::Gains>>) -> Track {
        debug_assert_eq!(gains.len(), self.segments());
        self.gains = gains;
        self
    }

    /// Segment k's own heading gains, if it has them.
    pub fn gains(&self, k: usize) -> Option<super::nomoto::Gains> {
        self.gains[k]
    }

    /// The track with, for each segment, which of the ship's planned turns fits the bend
    /// after it.
    pub fn with_fits(mut self, fits: Vec<Option<usize>>) -> Track {
        debug_assert_eq!(fits.len(), self.segments());
        self.fits = fits;
        self
    }

    /// Which of the ship's planned turns fits the bend after segment k.
    pub fn fits(&self, k: usize) -> Option<usize> {
        self.fits[k]
    }

    /// The track with the room on each side of each segment, [port, starboard], m.
    pub fn with_room(mut self, room_m: Vec<[f64; 2]>) -> Track {
        debug_assert_eq!(room_m.len(), self.segments());
        self.room_m = room_m;
        self
    }

    /// The room on each side of segment k, [port, starboard], m.
    pub fn room_m(&self, k: usize) -> [f64; 2] {
        self.room_m[k]
    }

    /// The track with its reaches that have a meeting rule.
    pub fn with_spans(mut self, spans: Vec<super::reach::Span>) -> Track {
        self.spans = spans;
        self
    }

    /// How far along the track a point `to_go_m` before the end of segment `k` is, m.
    pub fn along_m(&self, k: usize, to_go_m: f64) -> f64 {
        self.start_m[k] + self.direction[k].1 - to_go_m
    }

    /// The bend after segment k.
    pub fn bend(&self, k: usize) -> Bend {
        self.bends[k]
    }

    /// Direction of segment k, rad from north.
    pub fn direction_rad(&self, k: usize) -> f64 {
        self.direction[k].0
    }

    /// Where segment k starts along the track, m.
    pub fn segment_start_m(&self, k: usize) -> f64 {
        self.start_m[k]
    }

    pub fn segments(&self) -> usize {
        self.points.len().saturating_sub(1)
    }

    /// Length of segment k, m.
    pub fn segment_length_m(&self, k: usize) -> f64 {
        self.direction[k].1
    }

    pub fn length_m(&self) -> f64 {
        (0..self.segments()).map(|k| self.segment_length_m(k)).sum()
    }

    /// Where `point` lies on the track from segment `from` on, no further along than
    /// `until_m`: its distance along the track, m, and across it, m (positive: to starboard),
    /// on the segment nearest to it (its foot clamped to the segment, so that a point off the
    /// outside of a bend is taken at the bend, at its distance from it). None if no segment
    /// starts before `until_m`. With the segment it is on.
    pub fn locate(&self, from: usize, point: [f64; 2], until_m: f64) -> Option<Located> {
        let mut best: Option<(f64, Located)> = None;
        for k in from..self.segments() {
            if self.start_m[k] > until_m {
                break;
            }
            let (s, e, len, _) = project(self, k, point);
            let foot = s.clamp(0.0, len);
            let off = (s - foot).hypot(e);
            if best.is_none_or(|b| off < b.0) {
                let at = Located {
                    along_m: self.start_m[k] + foot,
                    across_m: off.copysign(e),
                    segment: k,
                };
                best = Some((off, at));
            }
        }
        best.map(|b| b.1)
    }
}

/// A point as located on a track ([`Track::locate`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Located {
    /// Its distance along the track, m.
    pub along_m: f64,
    /// Its distance across the track, m (positive: to starboard).
    pub across_m: f64,
    /// The segment it is on.
    pub segment: usize,
}

/// The bend after a segment, onto the next segment at least the track's turn probe long (the
/// next leg's lane: a short join between two lanes at a node is sailed through in the same
/// turn).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bend {
    /// The segment the bend turns onto.
    pub onto: usize,
    /// Where the two segments' lines cross, [north, east], m: the corner a turn is planned
    /// about.
    pub corner: [f64; 2],
    /// The turn, rad, positive to starboard (0 after the last segment).
    pub turn_rad: f64,
}

impl Bend {
    fn after(points: &[[f64; 2]], direction: &[(f64, f64)], k: usize, probe_m: f64) -> Bend {
        let n = direction.len();
        let end = points[k + 1];
        if k + 1 >= n {
            return Bend {
                onto: k,
                corner: end,
                turn_rad: 0.0,
            };
        }
        let onto = (k + 1..n)
            .find(|&j| direction[j].1 >= probe_m)
            .unwrap_or(n - 1);
        let (a, b) = (direction[k].0, direction[onto].0);
        let turn_rad = wrap_pi(b - a);
        // Line k: end + s (cos a, sin a); line onto: start + t (cos b, sin b).
        let start = points[onto];
        let (da, db) = ((a.cos(), a.sin()), (b.cos(), b.sin()));
        let cross = da.0 * db.1 - da.1 * db.0;
        let corner = if cross.abs() < 1e-3 {
            end
        } else {
            let (wx, wy) = (start[0] - end[0], start[1] - end[1]);
            let s = (wx * db.1 - wy * db.0) / cross;
            [end[0] + s * da.0, end[1] + s * da.1]
        };
        Bend {
            onto,
            corner,
            turn_rad,
        }
    }
}

/// Guidance parameters, m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Los {
    pub lookahead_m: f64,
    pub acceptance_m: f64,
    /// Turning radius for the wheel-over distance, m.
    pub turn_radius_m: f64,
    /// The integral gain kappa (0: plain lookahead LOS).
    pub integral: f64,
}

/// Where a vessel is relative to its track, and where to steer.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Guidance {
    /// Desired course, rad from north.
    pub course: f64,
    /// Cross-track error, m (positive: the vessel is to starboard of the track).
    pub cross_track_m: f64,
    /// Distance from the vessel's projection to the segment's end, m.
    pub to_go_m: f64,
    /// The segment steered along.
    pub segment: usize,
    /// The last point has been reached.
    pub arrived: bool,
}

/// Along-track and cross-track position of `p` on segment k: (s, e, length, alpha).
fn project(track: &Track, k: usize, p: [f64; 2]) -> (f64, f64, f64, f64) {
    let (a, b) = (track.points[k], track.points[k + 1]);
    let (alpha, len) = track.direction[k];
    let (s, c) = ((b[1] - a[1]) / len, (b[0] - a[0]) / len);
    let (x, y) = (p[0] - a[0], p[1] - a[1]);
    (x * c + y * s, -x * s + y * c, len, alpha)
}

impl Los {
    /// How the integral state `y` grows over `ds_m` metres sailed with `lane_error_m` off the
    /// lane steered along (Borhaug et al. 2008): dy/ds = Delta e / (Delta^2 + (e + kappa y)^2),
    /// which grows slowly where the error is large (far off the lane, or in a turn) and so
    /// does not wind up.
    pub fn integrate(&self, y_m: f64, lane_error_m: f64, ds_m: f64) -> f64 {
        if self.integral <= 0.0 {
            return 0.0;
        }
        let d = self.lookahead_m;
        let q = lane_error_m + self.integral * y_m;
        y_m + ds_m * d * lane_error_m / (d * d + q * q)
    }

    /// Guidance from segment `segment` on (switching on as the segments are reached), along
    /// the track moved `offset_m` to starboard (a helmsman making room: [`super::colreg`]),
    /// with the integral state `y_m` ([`Los::integrate`]).
    pub fn guide(
        &self,
        track: &Track,
        mut segment: usize,
        p: [f64; 2],
        offset_m: f64,
        y_m: f64,
    ) -> Guidance {
        let last = track.segments() - 1;
        loop {
            let (s, e, len, alpha) = project(track, segment, p);
            let end = track.points[segment + 1];
            // The wheel-over distance, capped at 2 R_turn (a turn of about 127 deg): sharper
            // turns are not sailed on one circle ([`Track::new`] takes the turn).
            let radius = self
                .acceptance_m
                .max(self.turn_radius_m * track.half_turn_tan[segment]);
            let reached = crate::fairway::dist(p, end) <= radius || s >= len;
            if reached && segment < last {
                segment += 1;
                continue;
            }
            let q = e - offset_m + self.integral * y_m;
            return Guidance {
                course: wrap_pi(alpha + (-q / self.lookahead_m).atan()),
                cross_track_m: e,
                to_go_m: (len - s).max(0.0),
                segment,
                arrived: reached,
            };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    fn track() -> Track {
        Track::new(
            vec![[0.0, 0.0], [1000.0, 0.0], [1000.0, 1000.0]],
            vec![5.0, 3.0],
            100.0,
        )
    }

    #[test]
    fn on_the_track_steers_along_it_and_off_it_steers_back() {
        let l = Los {
            lookahead_m: 200.0,
            acceptance_m: 100.0,
            turn_radius_m: 0.0,
            integral: 0.0,
        };
        let t = track();
        let g = l.guide(&t, 0, [100.0, 0.0], 0.0, 0.0);
        assert_eq!((g.segment, g.course, g.cross_track_m), (0, 0.0, 0.0));
        assert!((g.to_go_m - 900.0).abs() < 1e-12);
        // 200 m to starboard (east) of a northbound track, lookahead 200 m: 45 deg to port.
        let g = l.guide(&t, 0, [100.0, 200.0], 0.0, 0.0);
        assert!((g.cross_track_m - 200.0).abs() < 1e-12);
        assert!((g.course + std::f64::consts::FRAC_PI_4).abs() < 1e-12);
        // Mirror: to port, steer to starboard by the same angle.
        let m = l.guide(&t, 0, [100.0, -200.0], 0.0, 0.0);
        assert!((m.course + g.course).abs() < 1e-12);
        // Far off, the course tends to straight at the track (90 deg).
        let far = l.guide(&t, 0, [100.0, -1e7], 0.0, 0.0);
        assert!((far.course - FRAC_PI_2).abs() < 1e-4);
    }

    #[test]
    fn segments_switch_within_the_acceptance_radius_or_past_the_end() {
        let l = Los {
            lookahead_m: 200.0,
            acceptance_m: 100.0,
            turn_radius_m: 0.0,
            integral: 0.0,
        };
        let t = track();
        assert_eq!(l.guide(&t, 0, [890.0, 0.0], 0.0, 0.0).segment, 0);
        let g = l.guide(&t, 0, [910.0, 0.0], 0.0, 0.0);
        assert_eq!(g.segment, 1);
        // On the eastbound leg, 90 m south of its line (to starboard of it): steer north of
        // east.
        assert!((g.cross_track_m - 90.0).abs() < 1e-9);
        assert!(g.course < FRAC_PI_2);
        // Past the end of segment 0 but outside the circle: switched all the same.
        assert_eq!(l.guide(&t, 0, [1200.0, -300.0], 0.0, 0.0).segment, 1);
        // The last point: arrived within R, not before.
        assert!(!l.guide(&t, 1, [1000.0, 880.0], 0.0, 0.0).arrived);
        assert!(l.guide(&t, 1, [1000.0, 920.0], 0.0, 0.0).arrived);
        assert!((t.length_m() - 2000.0).abs() < 1e-12);
        // A 90 deg turn with a turning radius of 300 m: wheel over 300 tan(45 deg) = 300 m
        // before the waypoint.
        let w = Los {
            turn_radius_m: 300.0,
            ..l
        };
        assert_eq!(w.guide(&t, 0, [690.0, 0.0], 0.0, 0.0).segment, 0);
        assert_eq!(w.guide(&t, 0, [710.0, 0.0], 0.0, 0.0).segment, 1);
    }

    /// A bend is taken past a short join to the next lane, about the corner where the two
    /// lanes' lines cross, with the turn between their directions; mirrored, it mirrors.
    #[test]
    fn a_bend_skips_a_short_join_and_turns_about_the_lines_corner() {
        // North 1000 m, a 50 m join to the north-east, then east.
        let t = Track::new(
            vec![[0.0, 0.0], [1000.0, 0.0], [1035.0, 35.0], [1035.0, 1035.0]],
            vec![5.0; 3],
            100.0,
        );
        let b = t.bend(0);
        assert_eq!(b.onto, 2);
        assert!((b.turn_rad - FRAC_PI_2).abs() < 1e-12, "{}", b.turn_rad);
        assert!((b.corner[0] - 1035.0).abs() < 1e-9 && b.corner[1].abs() < 1e-9);
        let m = Track::new(
            t.points.iter().map(|p| [p[0], -p[1]]).collect(),
            vec![5.0; 3],
            100.0,
        );
        let mb = m.bend(0);
        assert_eq!(mb.onto, 2);
        assert!((mb.turn_rad + b.turn_rad).abs() < 1e-12);
        assert!((mb.corner[1] + b.corner[1]).abs() < 1e-9);
        // After the last segment: no turn.
        assert_eq!(t.bend(2).turn_rad, 0.0);
    }

    /// A ship that crabs at a steady drift angle beta (a steady side force) and holds the
    /// course ordered: the plain law leaves it Delta tan(beta) off the lane (its course
    /// error then cancels the drift), the integral law takes the error out, and the
    /// integral state ends where kappa y / Delta = tan(beta).
    #[test]
    fn the_integral_law_takes_out_the_standing_error_of_a_steady_drift() {
        let t = Track::new(vec![[0.0, 0.0], [1e6, 0.0]], vec![5.0], 100.0);
        let (u, dt, beta) = (5.0, 0.5, 2f64.to_radians());
        let sail = |kappa: f64| {
            let l = Los {
                lookahead_m: 240.0,
                acceptance_m: 240.0,
                turn_radius_m: 0.0,
                integral: kappa,
            };
            let (mut p, mut y) = ([0.0, 0.0], 0.0);
            for _ in 0..20_000 {
                let g = l.guide(&t, 0, p, 0.0, y);
                y = l.integrate(y, g.cross_track_m, u * dt);
                let cog = g.course + beta;
                p = [p[0] + u * dt * cog.cos(), p[1] + u * dt * cog.sin()];
            }
            (l.guide(&t, 0, p, 0.0, y).cross_track_m, y)
        };
        let (plain, y0) = sail(0.0);
        assert!((plain - 240.0 * beta.tan()).abs() < 1e-3, "{plain}");
        assert_eq!(y0, 0.0);
        let (integral, y) = sail(0.1);
        assert!(integral.abs() < 1e-3, "{integral}");
        assert!((0.1 * y / 240.0 - beta.tan()).abs() < 1e-4, "{y}");
        // Mirrored drift, mirrored state.
        let l = Los {
            lookahead_m: 240.0,
            acceptance_m: 240.0,
            turn_radius_m: 0.0,
            integral: 0.1,
        };
        assert_eq!(l.integrate(3.0, -5.0, 10.0), -l.integrate(-3.0, 5.0, 10.0));
    }
    /// A point is located on the segment nearest to it, counted along the track: on the
    /// first leg, on the second, and off the outside of the bend at its distance from the
    /// bend's point; mirrored across the track, the same along and the opposite across; no
    /// further than asked.
    #[test]
    fn a_point_is_located_along_and_across_the_track() {
        let t = track();
        let at = |p: [f64; 2]| t.locate(0, p, f64::INFINITY).unwrap();
        let a = at([400.0, 30.0]);
        assert_eq!((a.along_m, a.across_m, a.segment), (400.0, 30.0, 0));
        let b = at([970.0, 600.0]);
        assert!((b.along_m - 1600.0).abs() < 1e-9 && (b.across_m - 30.0).abs() < 1e-9);
        assert_eq!(b.segment, 1);
        // Off the outside of the bend: 30 m north and 40 m west of it, 50 m to port.
        let c = at([1030.0, -40.0]);
        assert!((c.along_m - 1000.0).abs() < 1e-9 && (c.across_m + 50.0).abs() < 1e-9);
        let m = t.locate(0, [400.0, -30.0], f64::INFINITY).unwrap();
        assert_eq!((m.along_m, m.across_m), (400.0, -30.0));
        // From the second segment on, a point beside the first is located against the second.
        let d = t.locate(1, [400.0, 30.0], f64::INFINITY).unwrap();
        assert_eq!((d.along_m, d.across_m, d.segment), (1030.0, 600.0, 1));
        // Not past 500 m along: the second leg is not looked at.
        assert_eq!(t.locate(0, [970.0, 600.0], 500.0).unwrap().segment, 0);
        assert!(t.locate(1, [970.0, 600.0], 500.0).is_none());
    }
}
