//! The navigable water of a fairway and what a vessel sees of it (design.md step 1, "sense").
//!
//! Each centreline segment of a leg is a corridor: the capsule of radius W/2 (half the bottom
//! width, out to the bank toes) around the segment. The water is the union of the corridors,
//! and the banks are the union's boundary: each corridor's two toe lines and the circles around
//! its ends, cut into short pieces, keeping only the pieces that lie inside no other corridor.
//! So legs join without gaps at bends (the outer side of a bend is the arc of its vertex), and a
//! junction has no bank across it. A side whose bank is `open` has no pieces; an entrance node
//! has no bank across its end (open sea).
//!
//! The pieces carry their leg's bank on that side (slope, quay). Two bounding-volume
//! hierarchies (parry2d) index the corridors and the bank pieces; a query is a best-first
//! search for the nearest corridor within [`CORRIDOR_RANGE_M`] and one box query for the bank
//! pieces within [`BANK_RANGE_M`], whichever side of the vessel each lies on.
//!
//! Choices: the local depth, half-width, cross-section and neutral steering line are the
//! nearest corridor's (so a depth steps where two legs meet, on the bisector of their
//! centrelines). The neutral steering line is the centreline (symmetric sections). The cross
//! section for the blockage is the trapezoid H (W + H (k_left + k_right)/2); a leg with an open
//! side is open water to the squat formulas. A point is navigable inside a corridor, or beyond
//! an open side.

use parry2d_f64::bounding_volume::Aabb;
use parry2d_f64::math::Vector;
use parry2d_f64::partitioning::{Bvh, BvhBuildStrategy};
use parry2d_f64::query::PointQuery;

use super::{Bank, Fairway, Leg, NodeKind, dist};
use crate::interaction::bank::Side;
use crate::interaction::squat::Section;

/// The nearest corridor is searched this far, m; beyond it a point is off the fairway.
pub const CORRIDOR_RANGE_M: f64 = 5_000.0;
/// Banks are seen this far, m (Norrbin's force at 500 m from a 30 m beam is 1/25 of its
/// value at 20 m, and falls on).
pub const BANK_RANGE_M: f64 = 500.0;
/// Bank pieces are at most this long, m (they are cut exactly; this only keeps the index's
/// boxes small).
const PIECE_M: f64 = 50.0;
/// Segments per full circle at a corridor's end (a chord is within 0.5 % of the radius of
/// its arc).
const CIRCLE_PIECES: usize = 64;
/// A point is inside a corridor when nearer its centreline than (1 - this) of its radius: the
/// corridors' own boundaries (and those of collinear neighbours) do not count.
const INSIDE_TOLERANCE: f64 = 1e-9;

#[derive(Debug, Clone, Copy, PartialEq)]
struct Corridor {
    a: [f64; 2],
    /// Unit direction and length.
    d: [f64; 2],
    len: f64,
    r: f64,
    leg: usize,
    /// Distance along the leg at `a`, m.
    station0: f64,
}

impl Corridor {
    /// (distance to the centreline segment, along-segment parameter in [0, len], signed offset:
    /// positive to the right of the leg's direction).
    #[inline]
    fn project(&self, p: [f64; 2]) -> (f64, f64, f64) {
        let (px, py) = (p[0] - self.a[0], p[1] - self.a[1]);
        let t = (px * self.d[0] + py * self.d[1]).clamp(0.0, self.len);
        let (qx, qy) = (self.a[0] + t * self.d[0], self.a[1] + t * self.d[1]);
        let off = -px * self.d[1] + py * self.d[0];
        (((p[0] - qx).powi(2) + (p[1] - qy).powi(2)).sqrt(), t, off)
    }
    fn aabb(&self, pad: f64) -> Aabb {
        let b = [
            self.a[0] + self.len * self.d[0],
            self.a[1] + self.len * self.d[1],
        ];
        Aabb::new(
            Vector::new(self.a[0].min(b[0]) - pad, self.a[1].min(b[1]) - pad),
            Vector::new(self.a[0].max(b[0]) + pad, self.a[1].max(b[1]) + pad),
        )
    }
}

/// A piece of bank: a short segment of the water's boundary.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BankPiece {
    pub a: [f64; 2],
    pub b: [f64; 2],
    pub leg: usize,
    /// Slope k of the bank (0: a quay).
    pub slope: f64,
}

/// One bank as a vessel sees it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BankSeen {
    /// From the vessel's position to the nearest point of the bank toe, m.
    pub distance_to_toe_m: f64,
    pub slope: f64,
    /// The leg the bank belongs to.
    pub leg: usize,
}

/// What a vessel sees of the water at its position and heading.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WaterAt {
    pub depth_m: f64,
    /// The nearest leg, the distance along it, m, and the offset from its centreline (the
    /// neutral steering line), m, positive to the right of the leg's direction.
    pub leg: usize,
    pub station_m: f64,
    pub offset_m: f64,
    /// Half the bottom width (centreline to toe), m.
    pub half_width_m: f64,
    /// The leg's direction here, rad from north.
    pub leg_heading: f64,
    /// The nearest bank to port and to starboard of the vessel, within [`BANK_RANGE_M`].
    pub port: Option<BankSeen>,
    pub starboard: Option<BankSeen>,
    pub section: Section,
    pub navigable: bool,
}

impl WaterAt {
    /// The bank on a side of the vessel.
    pub fn bank(&self, side: Side) -> Option<BankSeen> {
        match side {
            Side::Port => self.port,
            Side::Starboard => self.starboard,
        }
    }
}

/// The fairway's water, indexed for queries.
pub struct Geometry {
    corridors: Vec<Corridor>,
    pub banks: Vec<BankPiece>,
    corridor_bvh: Bvh,
    bank_bvh: Bvh,
    legs: Vec<LegSection>,
}

#[derive(Debug, Clone, Copy)]
struct LegSection {
    depth: f64,
    half_width: f64,
    left: Bank,
    right: Bank,
    section: Section,
}

fn unit(a: [f64; 2], b: [f64; 2]) -> ([f64; 2], f64) {
    let l = dist(a, b);
    ([(b[0] - a[0]) / l, (b[1] - a[1]) / l], l)
}

/// Why a leg's banks would cross themselves, if they would: its centreline crosses itself, or
/// a bend is so tight for the leg's width that the inner toe line folds back over itself.
pub fn self_intersection(leg: &Leg) -> Option<String> {
    let p = &leg.centreline;
    let n = p.len() - 1;
    for i in 0..n {
        for j in i + 2..n {
            if segments_cross(p[i], p[i + 1], p[j], p[j + 1]) {
                return Some(format!(
                    "its centreline crosses itself (segments {i} and {j})"
                ));
            }
        }
    }
    let r = 0.5 * leg.bottom_width_m;
    // The inner toe line at a vertex turning by theta is cut back r tan(theta/2) along each
    // adjacent segment; where the cuts of a segment's two ends overlap, the bank folds.
    let cut = |k: usize| -> f64 {
        if k == 0 || k == n {
            return 0.0;
        }
        let (d1, _) = unit(p[k - 1], p[k]);
        let (d2, _) = unit(p[k], p[k + 1]);
        let c = (d1[0] * d2[0] + d1[1] * d2[1]).clamp(-1.0, 1.0);
        let theta = c.acos();
        if theta > 0.999 * std::f64::consts::PI {
            f64::INFINITY
        } else {
            r * (0.5 * theta).tan()
        }
    };
    for k in 0..n {
        let len = dist(p[k], p[k + 1]);
        if cut(k) + cut(k + 1) > len {
            return Some(format!(
                "its inner bank crosses itself at centreline segment {k} ({len:.1} m long, too short for bends this tight at a bottom width of {} m)",
                leg.bottom_width_m
            ));
        }
    }
    None
}

fn segments_cross(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> bool {
    let orient = |p: [f64; 2], q: [f64; 2], r: [f64; 2]| {
        (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])
    };
    let (o1, o2) = (orient(a, b, c), orient(a, b, d));
    let (o3, o4) = (orient(c, d, a), orient(c, d, b));
    o1 * o2 < 0.0 && o3 * o4 < 0.0
}

fn leg_section(l: &Leg) -> LegSection {
    let h = l.depth_m;
    let section = match (l.left.slope(), l.right.slope()) {
        (Some(kl), Some(kr)) => Section::Channel {
            area_m2: h * (l.bottom_width_m + 0.5 * h * (kl + kr)),
            top_width_m: l.bottom_width_m + h * (kl + kr),
        },
        _ => Section::Open,
    };
    LegSection {
        depth: h,
        half_width: 0.5 * l.bottom_width_m,
        left: l.left,
        right: l.right,
        section,
    }
}

impl Geometry {
    pub fn new(f: &Fairway) -> Geometry {
        let mut corridors = Vec::new();
        for (li, leg) in f.legs.iter().enumerate() {
            let mut station = 0.0;
            for w in leg.centreline.windows(2) {
                let (d, len) = unit(w[0], w[1]);
                corridors.push(Corridor {
                    a: w[0],
                    d,
                    len,
                    r: 0.5 * leg.bottom_width_m,
                    leg: li,
                    station0: station,
                });
                station += len;
            }
        }
        let corridor_bvh = Bvh::from_iter(
            BvhBuildStrategy::default(),
            corridors.iter().map(|c| c.aabb(c.r)).enumerate(),
        );
        // The toe lines, cut exactly where they enter another corridor, and the circles about
        // every corridor's ends, kept where their arc lies inside no corridor.
        let mut banks: Vec<BankPiece> = Vec::new();
        let others = |p: [f64; 2], q: [f64; 2], pad: f64| {
            let probe = Aabb::new(
                Vector::new(p[0].min(q[0]) - pad, p[1].min(q[1]) - pad),
                Vector::new(p[0].max(q[0]) + pad, p[1].max(q[1]) + pad),
            );
            corridor_bvh.intersect_aabb(&probe).collect::<Vec<u32>>()
        };
        for (ci, c) in corridors.iter().enumerate() {
            let leg = &f.legs[c.leg];
            let b = [c.a[0] + c.len * c.d[0], c.a[1] + c.len * c.d[1]];
            let right = [-c.d[1], c.d[0]];
            for (bank, sgn) in [(leg.left, -1.0), (leg.right, 1.0)] {
                let Some(slope) = bank.slope() else { continue };
                let off = [sgn * c.r * right[0], sgn * c.r * right[1]];
                let pa = [c.a[0] + off[0], c.a[1] + off[1]];
                let pb = [b[0] + off[0], b[1] + off[1]];
                // Subtract every other corridor's interval from [0, 1].
                let mut keep = vec![(0.0, 1.0)];
                for o in others(pa, pb, 0.0) {
                    if o as usize == ci {
                        continue;
                    }
                    if let Some((t0, t1)) = inside_interval(pa, pb, &corridors[o as usize]) {
                        keep = subtract(&keep, t0, t1);
                    }
                }
                for (t0, t1) in keep {
                    let at = |t: f64| [pa[0] + t * (pb[0] - pa[0]), pa[1] + t * (pb[1] - pa[1])];
                    let len = (t1 - t0) * c.len;
                    let n = (len / PIECE_M).ceil().max(1.0) as usize;
                    for k in 0..n {
                        let (u0, u1) = (
                            t0 + (t1 - t0) * k as f64 / n as f64,
                            t0 + (t1 - t0) * (k + 1) as f64 / n as f64,
                        );
                        banks.push(BankPiece {
                            a: at(u0),
                            b: at(u1),
                            leg: c.leg,
                            slope,
                        });
                    }
                }
            }
            // Circles about both ends; an entrance's end is open sea.
            for centre in [c.a, b] {
                let node = node_at(f, c.leg, centre);
                if node.is_some_and(|n| f.nodes[n].kind == NodeKind::Entrance) {
                    continue;
                }
                let near = others(centre, centre, c.r);
                for k in 0..CIRCLE_PIECES {
                    let ang = |j: f64| std::f64::consts::TAU * j / CIRCLE_PIECES as f64;
                    let at = |a: f64| [centre[0] + c.r * a.cos(), centre[1] + c.r * a.sin()];
                    let (pa, pb, mid) = (
                        at(ang(k as f64)),
                        at(ang(k as f64 + 1.0)),
                        at(ang(k as f64 + 0.5)),
                    );
                    let covered = near.iter().any(|&o| {
                        let oc = &corridors[o as usize];
                        oc.project(mid).0 < oc.r * (1.0 - INSIDE_TOLERANCE)
                    });
                    if covered {
                        continue;
                    }
                    // The side of the leg the arc is on decides which bank it continues.
                    let side_off = -(mid[0] - centre[0]) * c.d[1] + (mid[1] - centre[1]) * c.d[0];
                    let bank = if side_off >= 0.0 { leg.right } else { leg.left };
                    let Some(slope) = bank.slope() else { continue };
                    banks.push(BankPiece {
                        a: pa,
                        b: pb,
                        leg: c.leg,
                        slope,
                    });
                }
            }
        }
        let bank_bvh = Bvh::from_iter(
            BvhBuildStrategy::default(),
            banks.iter().enumerate().map(|(i, p)| {
                (
                    i,
                    Aabb::new(
                        Vector::new(p.a[0].min(p.b[0]), p.a[1].min(p.b[1])),
                        Vector::new(p.a[0].max(p.b[0]), p.a[1].max(p.b[1])),
                    ),
                )
            }),
        );
        Geometry {
            corridors,
            banks,
            corridor_bvh,
            bank_bvh,
            legs: f.legs.iter().map(leg_section).collect(),
        }
    }

    /// What a vessel at `p` = [north, east], heading `psi`, sees; None off the fairway (no
    /// corridor within [`CORRIDOR_RANGE_M`]).
    pub fn sense(&self, p: [f64; 2], psi: f64) -> Option<WaterAt> {
        let pv = Vector::new(p[0], p[1]);
        let (ci, (d, (t, off))) = self.corridor_bvh.find_best(
            CORRIDOR_RANGE_M,
            |node, _| node.aabb().distance_to_local_point(pv, true),
            |i, _| {
                let (d, t, off) = self.corridors[i as usize].project(p);
                Some((d, (t, off)))
            },
        )?;
        let c = &self.corridors[ci as usize];
        let leg = &self.legs[c.leg];
        let (s, co) = psi.sin_cos();
        let probe = Aabb::new(
            Vector::new(p[0] - BANK_RANGE_M, p[1] - BANK_RANGE_M),
            Vector::new(p[0] + BANK_RANGE_M, p[1] + BANK_RANGE_M),
        );
        let (mut port, mut stbd): (Option<BankSeen>, Option<BankSeen>) = (None, None);
        for i in self.bank_bvh.intersect_aabb(&probe) {
            let b = &self.banks[i as usize];
            let q = closest_on_segment(p, b.a, b.b);
            let d = dist(p, q);
            if d > BANK_RANGE_M {
                continue;
            }
            // Starboard of the heading: cross(heading, q - p) > 0 in (north, east).
            let cross = co * (q[1] - p[1]) - s * (q[0] - p[0]);
            let slot = if cross >= 0.0 { &mut stbd } else { &mut port };
            if slot.is_none_or(|o| d < o.distance_to_toe_m) {
                *slot = Some(BankSeen {
                    distance_to_toe_m: d,
                    slope: b.slope,
                    leg: b.leg,
                });
            }
        }
        let beyond_open = (off > leg.half_width && leg.right == Bank::Open)
            || (off < -leg.half_width && leg.left == Bank::Open);
        Some(WaterAt {
            depth_m: leg.depth,
            leg: c.leg,
            station_m: c.station0 + t,
            offset_m: off,
            half_width_m: leg.half_width,
            leg_heading: c.d[1].atan2(c.d[0]),
            port,
            starboard: stbd,
            section: leg.section,
            navigable: d <= c.r || beyond_open,
        })
    }
}

/// The interval of t in [0, 1] over which a + t (b - a) lies strictly inside corridor `c`, if
/// any. The distance to a convex set is convex along a line, so its minimum is found by a
/// golden-section search and the two crossings of the radius by bisection.
fn inside_interval(a: [f64; 2], b: [f64; 2], c: &Corridor) -> Option<(f64, f64)> {
    let r = c.r * (1.0 - INSIDE_TOLERANCE);
    let f = |t: f64| {
        c.project([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])])
            .0
            - r
    };
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    let g = 0.5 * (5f64.sqrt() - 1.0);
    for _ in 0..80 {
        let (m1, m2) = (hi - g * (hi - lo), lo + g * (hi - lo));
        if f(m1) < f(m2) {
            hi = m2;
        } else {
            lo = m1;
        }
    }
    let tm = 0.5 * (lo + hi);
    if f(tm) >= 0.0 {
        return None;
    }
    let root = |mut inside: f64, mut outside: f64| {
        for _ in 0..60 {
            let m = 0.5 * (inside + outside);
            if f(m) < 0.0 {
                inside = m;
            } else {
                outside = m;
            }
        }
        0.5 * (inside + outside)
    };
    let t0 = if f(0.0) < 0.0 { 0.0 } else { root(tm, 0.0) };
    let t1 = if f(1.0) < 0.0 { 1.0 } else { root(tm, 1.0) };
    Some((t0, t1))
}

/// Intervals minus (t0, t1).
fn subtract(keep: &[(f64, f64)], t0: f64, t1: f64) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(keep.len() + 1);
    for &(a, b) in keep {
        if t1 <= a || t0 >= b {
            out.push((a, b));
            continue;
        }
        if t0 > a + 1e-12 {
            out.push((a, t0));
        }
        if t1 < b - 1e-12 {
            out.push((t1, b));
        }
    }
    out
}

/// The node at a point of a leg's centreline (its end), if the point is one of its nodes.
fn node_at(f: &Fairway, leg: usize, p: [f64; 2]) -> Option<usize> {
    let l = &f.legs[leg];
    [l.from, l.to]
        .into_iter()
        .find(|&n| dist(f.nodes[n].position, p) < 1e-9)
}

#[inline]
fn closest_on_segment(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let l2 = dx * dx + dy * dy;
    let t = if l2 > 0.0 {
        (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    [a[0] + t * dx, a[1] + t * dy]
}
