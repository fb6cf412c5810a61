//! Hull-to-hull contact from hull outlines (parry2d convex polygons), tested only on the
//! broad phase's close pairs.
//!
//! Choice: the waterline outline is a pentagon, the parallel body from the stern to 0.3 L
//! forward of midships and a bow tapering to a point at the forward perpendicular:
//! (-L/2, -B/2), (0.3 L, -B/2), (L/2, 0), (0.3 L, B/2), (-L/2, B/2) in body axes (x forward, y
//! starboard). It is convex, so parry2d's GJK answers exactly; a rectangle would call a bow
//! passing close by a shoulder a contact.

use parry2d_f64::math::{Pose, Rot2, Vector};
use parry2d_f64::query;
use parry2d_f64::shape::ConvexPolygon;

use crate::interaction::ship_ship::Hull;

/// The outline of a hull of length `lpp` and beam `beam`, in body axes.
pub fn outline(lpp: f64, beam: f64) -> ConvexPolygon {
    let (l, b) = (0.5 * lpp, 0.5 * beam);
    // Counter-clockwise in parry2d's (x, y) = (forward, starboard) plane.
    let points = vec![
        Vector::new(-l, -b),
        Vector::new(0.6 * l, -b),
        Vector::new(l, 0.0),
        Vector::new(0.6 * l, b),
        Vector::new(-l, b),
    ];
    ConvexPolygon::from_convex_polyline(points).expect("a pentagon of positive size is convex")
}

/// Whether the outlines of two hulls overlap. The earth frame (x north, y east, heading
/// clockwise from north) is a right-handed (x, y) plane with the heading as its angle, so a
/// pose is (x, y, psi).
pub fn touching(a: &Hull, b: &Hull) -> bool {
    // The bounding circles first: most candidate pairs are far apart.
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    let reach = half_diagonal(a) + half_diagonal(b);
    if dx * dx + dy * dy > reach * reach {
        return false;
    }
    let (pa, pb) = (pose(a), pose(b));
    with_outline(a, |oa| {
        with_outline(b, |ob| {
            query::intersection_test(&pa, oa, &pb, ob).is_ok_and(|r| r.intersecting)
        })
    })
}

/// The least distance between the outlines of two hulls, m: 0 where they touch.
pub fn distance(a: &Hull, b: &Hull) -> f64 {
    let (pa, pb) = (pose(a), pose(b));
    with_outline(a, |oa| {
        with_outline(b, |ob| {
            // GJK on two convex polygons does not fail; were it to, the midships' distance
            // less both half diagonals is a lower bound that keeps the minimum honest.
            query::distance(&pa, oa, &pb, ob).map_or_else(
                |_| {
                    let d = ((b.x - a.x).powi(2) + (b.y - a.y).powi(2)).sqrt();
                    (d - half_diagonal(a) - half_diagonal(b)).max(0.0)
                },
                |s| s.distance,
            )
        })
    })
}

/// Half a hull's diagonal, m: the radius of its bounding circle about midships.
pub fn half_diagonal(h: &Hull) -> f64 {
    0.5 * (h.lpp * h.lpp + h.beam * h.beam).sqrt()
}

/// A hull's pose in parry2d's plane.
fn pose(h: &Hull) -> Pose {
    Pose::from_parts(
        Vector::new(h.x, h.y),
        Rot2::from_cos_sin_unchecked(h.cos_psi, h.sin_psi),
    )
}

/// Outlines by (length, beam) bits.
type OutlineCache = Vec<((u64, u64), std::rc::Rc<ConvexPolygon>)>;

thread_local! {
    /// The outlines built so far on this thread: a run has a few ship types, so a close
    /// pair's test allocates nothing once each type has been seen.
    static OUTLINES: std::cell::RefCell<OutlineCache> = const { std::cell::RefCell::new(Vec::new()) };
}

/// `f` with the outline of hull `h` (built once per ship type and thread).
fn with_outline<R>(h: &Hull, f: impl FnOnce(&ConvexPolygon) -> R) -> R {
    let key = (h.lpp.to_bits(), h.beam.to_bits());
    let shape = OUTLINES.with(|cache| {
        let mut cache = cache.borrow_mut();
        match cache.iter().find(|(k, _)| *k == key) {
            Some((_, o)) => o.clone(),
            None => {
                let o = std::rc::Rc::new(outline(h.lpp, h.beam));
                cache.push((key, o.clone()));
                o
            }
        }
    });
    f(&shape)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn hull(x: f64, y: f64, psi_deg: f64) -> Hull {
        Hull::new(x, y, psi_deg.to_radians(), 1.0, 120.0, 20.0, 8.0, 10.0)
    }

    #[test]
    fn side_by_side_touch_at_the_sum_of_half_beams() {
        let a = hull(0.0, 0.0, 0.0);
        assert!(touching(&a, &hull(0.0, 19.9, 0.0)));
        assert!(!touching(&a, &hull(0.0, 20.1, 0.0)));
        // Heading does not matter for a symmetric pair turned together.
        assert!(touching(&hull(0.0, 0.0, 90.0), &hull(-19.9, 0.0, 90.0)));
        assert!(!touching(&hull(0.0, 0.0, 90.0), &hull(-20.1, 0.0, 90.0)));
    }

    #[test]
    fn the_bow_is_pointed() {
        // Bow to bow on one line: the points meet at a separation of L.
        let a = hull(0.0, 0.0, 0.0);
        assert!(touching(&a, &hull(119.9, 0.0, 180.0)));
        assert!(!touching(&a, &hull(120.1, 0.0, 180.0)));
        // Bow meeting the other's bow shoulder, offset half a beam: the taper keeps them
        // apart where rectangles would touch (bow tip at 60 m, the other's shoulder reaching 36 m
        // back from its bow, the taper at y = 10 - 10 * (x - 36) / 24 ...).
        let b = hull(115.0, 15.0, 180.0);
        assert!(!touching(&a, &b));
        // A rectangle test would have said yes: |dx| < L and |dy| < B.
        assert!((b.x - a.x).abs() < 120.0 && (b.y - a.y).abs() < 20.0);
    }
}
