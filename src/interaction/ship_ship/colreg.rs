//! Encounter classes for traffic statistics, by the sectors of DNV's open-source ship traffic
//! generator (studies.md section 4; its default classification settings: theta13 = 67.5 deg,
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

const OVERTAKING_ASPECT_DEG: f64 = 67.5;
const HEAD_ON_DEG: f64 = 5.0;
const CROSSING_ASPECT_DEG: f64 = 5.0;
/// 22.5 deg abaft the beam.
const ABAFT_BEAM_DEG: f64 = 112.5;

/// The relative bearing of `other` from `own`, deg in (-180, 180] (positive to starboard).
pub fn relative_bearing_deg(own: &Hull, other: &Hull) -> f64 {
    let bearing = (other.y - own.y).atan2(other.x - own.x);
    crate::units::wrap_pi(bearing - own.psi).to_degrees()
}

/// The DNV class of a pair (symmetric in the two ships).
pub fn classify(a: &Hull, b: &Hull) -> Encounter {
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
    // The other on a ship's starboard bow or beam (0, 112.5) with the ship on the other's
    // port side or just to starboard of its bow: crossing; and the mirror.
    let crossing = |own: f64, seen: f64| {
        own > 0.0 && own < ABAFT_BEAM_DEG && seen > -ABAFT_BEAM_DEG && seen <= CROSSING_ASPECT_DEG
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
        let m = |h: Hull| Hull {
            y: -h.y,
            psi: -h.psi,
            ..h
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
