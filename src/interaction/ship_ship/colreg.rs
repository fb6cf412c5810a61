//! Encounter classes for traffic statistics, by the sectors of DNV's open-source ship traffic
//! generator (README "Monte Carlo encounter studies"; its default classification settings: theta13 = 67.5 deg,
//! theta14 = 5 deg, theta15 = 22.5 deg abaft the beam, crossing aspect limit 5 deg).
//!
//! With beta the relative bearing of the other ship seen from a ship (0 ahead, clockwise) and
//! alpha that of the ship seen from the other:
//! - overtaking: one ship lies more than 22.5 deg abaft the other's beam (beta in
//!   (112.5, 247.5) deg) while it sees the other within 67.5 deg of its bow (COLREG rule 13);
//! - head-on: each sees the other within 5 deg of its bow (rule 14);
//! - crossing: the other is forward of 22.5 deg abaft the beam on one side and its aspect is
//!   within the crossing limit (rule 15);
//! - none otherwise (for instance two ships passing clear on parallel lanes).
//!
//! These classes count encounters; the force models have their own reach (Varyani's equations
//! hold for near-parallel courses, [`super::classify`]).

use serde::Serialize;

use super::Hull;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Encounter {
    HeadOn,
    Overtaking,
    Crossing,
    None,
}

impl Encounter {
    pub fn name(self) -> &'static str {
        match self {
            Encounter::HeadOn => "head_on",
            Encounter::Overtaking => "overtaking",
            Encounter::Crossing => "crossing",
            Encounter::None => "none",
        }
    }
}

pub const OVERTAKING_ASPECT_DEG: f64 = 67.5;
pub const HEAD_ON_DEG: f64 = 5.0;
pub const CROSSING_ASPECT_DEG: f64 = 5.0;
/// 22.5 deg abaft the beam.
pub const ABAFT_BEAM_DEG: f64 = 112.5;

/// The sectors' cosines (written out: `cos` is not a const fn; a test checks them).
const COS_ABAFT: f64 = -0.382_683_432_365_089_8; // cos 112.5 deg
const COS_ASPECT: f64 = 0.382_683_432_365_089_8; // cos 67.5 deg
const COS_HEAD_ON: f64 = 0.996_194_698_091_745_5; // cos 5 deg
const COS_CROSSING: f64 = 0.996_194_698_091_745_5; // cos 5 deg

/// The relative bearing of `other` from `own`, deg in (-180, 180] (positive to starboard).
pub fn relative_bearing_deg(own: &Hull, other: &Hull) -> f64 {
    let bearing = (other.y - own.y).atan2(other.x - own.x);
    crate::units::wrap_pi(bearing - own.psi).to_degrees()
}

/// The DNV class of a pair (symmetric in the two ships). The sectors are tested on the
/// cosines and sines of the two relative bearings (dot products with each ship's heading and
/// beam, one square root), not on the angles: the same sectors, without an arctangent.
pub fn classify(a: &Hull, b: &Hull) -> Encounter {
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    let d = (dx * dx + dy * dy).sqrt();
    if d == 0.0 {
        return Encounter::None;
    }
    let dot = |p: (f64, f64), q: (f64, f64)| p.0 * q.0 + p.1 * q.1;
    // beta: b seen from a; alpha: a seen from b. (cos, sin), sin positive to starboard.
    let beta = (
        dot((dx, dy), a.forward()) / d,
        dot((dx, dy), a.starboard()) / d,
    );
    let alpha = (
        dot((-dx, -dy), b.forward()) / d,
        dot((-dx, -dy), b.starboard()) / d,
    );
    let (c_abaft, c_aspect, c_head, c_cross) = (COS_ABAFT, COS_ASPECT, COS_HEAD_ON, COS_CROSSING);
    // More than 22.5 deg abaft the beam: |x| > 112.5 deg.
    let astern = |x: (f64, f64)| x.0 < c_abaft;
    if (astern(beta) && alpha.0 >= c_aspect) || (astern(alpha) && beta.0 >= c_aspect) {
        return Encounter::Overtaking;
    }
    if beta.0 >= c_head && alpha.0 >= c_head {
        return Encounter::HeadOn;
    }
    // The other on a ship's starboard bow or beam, (0, 112.5) deg, with the ship seen from
    // the other in (-112.5, 5] deg (its port side, or just to starboard of its bow): crossing;
    // and the mirror.
    let crossing = |own: (f64, f64), seen: (f64, f64)| {
        own.1 > 0.0 && own.0 > c_abaft && seen.0 > c_abaft && (seen.1 <= 0.0 || seen.0 >= c_cross)
    };
    if crossing(beta, alpha) || crossing(alpha, beta) {
        return Encounter::Crossing;
    }
    Encounter::None
}

#[cfg(test)]
mod tests {
    use super::*;

    fn hull(x: f64, y: f64, psi_deg: f64) -> Hull {
        Hull::new(x, y, psi_deg.to_radians(), 1.0, 100.0, 20.0, 8.0, 10.0)
    }

    /// The sector tests on cosines agree with the same sectors on the angles.
    #[test]
    fn cosine_sectors_are_the_angle_sectors() {
        for (c, deg) in [
            (COS_ABAFT, ABAFT_BEAM_DEG),
            (COS_ASPECT, OVERTAKING_ASPECT_DEG),
            (COS_HEAD_ON, HEAD_ON_DEG),
            (COS_CROSSING, CROSSING_ASPECT_DEG),
        ] {
            assert!((c - deg.to_radians().cos()).abs() < 1e-15, "{deg}");
        }
        let by_angle = |a: &Hull, b: &Hull| {
            let beta = relative_bearing_deg(a, b);
            let alpha = relative_bearing_deg(b, a);
            let astern = |x: f64| x.abs() > ABAFT_BEAM_DEG;
            if (astern(beta) && alpha.abs() <= OVERTAKING_ASPECT_DEG)
                || (astern(alpha) && beta.abs() <= OVERTAKING_ASPECT_DEG)
            {
                return Encounter::Overtaking;
            }
            if beta.abs() <= HEAD_ON_DEG && alpha.abs() <= HEAD_ON_DEG {
                return Encounter::HeadOn;
            }
            let crossing = |own: f64, seen: f64| {
                own > 0.0
                    && own < ABAFT_BEAM_DEG
                    && seen > -ABAFT_BEAM_DEG
                    && seen <= CROSSING_ASPECT_DEG
            };
            if crossing(beta, alpha) || crossing(alpha, beta) {
                return Encounter::Crossing;
            }
            Encounter::None
        };
        let own = hull(0.0, 0.0, 17.0);
        let mut n = [0; 4];
        // Angles off the sector edges by at least 0.1 deg (on an edge, rounding decides).
        for bearing in (0..360).map(|k| k as f64 + 0.37) {
            for heading in (0..36).map(|k| 10.0 * k as f64 + 0.53) {
                let r = bearing.to_radians();
                let other = hull(800.0 * r.cos(), 800.0 * r.sin(), heading);
                let c = classify(&own, &other);
                assert_eq!(c, by_angle(&own, &other), "{bearing} {heading}");
                n[c as usize] += 1;
            }
        }
        assert!(n.iter().all(|k| *k > 0), "{n:?}");
    }

    #[test]
    fn the_colreg_sectors() {
        let own = hull(0.0, 0.0, 0.0);
        // Dead ahead on the reciprocal course: head-on; 10 deg off the bow: not.
        assert_eq!(classify(&own, &hull(1000.0, 0.0, 180.0)), Encounter::HeadOn);
        assert_eq!(
            classify(&own, &hull(1000.0, 50.0, 180.0)),
            Encounter::HeadOn
        );
        assert_ne!(
            classify(&own, &hull(1000.0, 180.0, 180.0)),
            Encounter::HeadOn
        );
        // Coming up from astern on the same course: overtaking, either way round.
        let behind = hull(-500.0, 50.0, 0.0);
        assert_eq!(classify(&own, &behind), Encounter::Overtaking);
        assert_eq!(classify(&behind, &own), Encounter::Overtaking);
        // From 22.5 deg abaft the beam the other ship is overtaking only if it is heading
        // our way: here it is abeam-ish heading across.
        assert_eq!(
            classify(&own, &hull(0.0, 500.0, 270.0)),
            Encounter::Crossing
        );
        assert_eq!(
            classify(&hull(0.0, 500.0, 270.0), &own),
            Encounter::Crossing
        );
        // Passed clear, port to port, heading away: nothing.
        assert_eq!(
            classify(&own, &hull(-300.0, -150.0, 180.0)),
            Encounter::None
        );
        // A mirror image keeps the class.
        let m = |h: Hull| {
            Hull::new(
                h.x, -h.y, -h.psi, h.speed, h.lpp, h.beam, h.draught, h.depth,
            )
        };
        for other in [
            hull(200.0, 500.0, 270.0),
            hull(-500.0, 50.0, 0.0),
            hull(1000.0, 50.0, 180.0),
        ] {
            assert_ne!(classify(&own, &other), Encounter::None);
            assert_eq!(classify(&own, &other), classify(&m(own), &m(other)));
        }
    }
}
