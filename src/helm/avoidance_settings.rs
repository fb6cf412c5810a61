//! Collision avoidance's settings: as a traffic scenario gives them
//! (`[traffic.helm.avoidance]`, [`AvoidanceSpec`], in the ship's own lengths and beams), and
//! for one ship, in SI units ([`Avoidance`]). The helmsman acting on them is
//! [`super::colreg`].

use serde::{Deserialize, Serialize};

use super::threat::ThreatParams;
use crate::world::broad_phase::{INTERACTION_RANGE_L, PERCEPTION_AHEAD_L};

/// The avoidance settings of a vessel type, as a traffic scenario gives them
/// (`[traffic.helm.avoidance]`), in the ship's own lengths and beams.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct AvoidanceSpec {
    /// Avoid collisions at all (false: hold the route whatever comes, as a rule-breaker or the
    /// control case of a study does).
    pub enabled: bool,
    /// The passing distance aimed for, centre to centre, own beams: a CPA closer than this is a
    /// threat. Choice: 3 B, two beams of water between two equal hulls.
    pub passing_distance_b: f64,
    /// A CPA further ahead than this is not acted on yet, s.
    pub horizon_s: f64,
    /// The most the helmsman moves to starboard of its lane, own beams.
    pub starboard_offset_b: f64,
    /// The least water kept between the hull and the starboard bank's toe, own beams.
    pub bank_clearance_b: f64,
    /// How fast the offset is taken up and given back, m/s across the lane, at most.
    pub offset_rate_m_s: f64,
    /// The course alteration a move is sailed at, deg: the offset is taken up at no more than
    /// the speed times its sine, a rate the ship follows ([`super::colreg::Avoider::orders`]).
    pub move_angle_deg: f64,
    /// The speed of a give-way vessel, a fraction of its service speed.
    pub give_way_speed: f64,
    /// The move is held this long after the CPA, s.
    pub clear_s: f64,
    /// Safe speed (rule 6(b)(vi), the draught against the depth): the speed is held to what
    /// leaves this much net under-keel clearance, in own draughts, below Barrass's maximum
    /// squat ([`super::safe_speed::safe_speed_m_s`]). 0 turns it off.
    pub safe_ukc_t: f64,
    /// Safe speed for the traffic's density (rule 6(a)(ii)): with this many other ships or
    /// more within [`AvoidanceSpec::crowd_range_l`], the speed is held to
    /// [`AvoidanceSpec::crowd_speed`] of the service speed. 0 turns it off.
    pub crowd_vessels: u32,
    /// The range the crowd is counted in, own lengths, midship to midship: at most 5 (the
    /// broad phase's candidates, whose boxes reach 2 L round each hull, hold every ship of
    /// the same length that near).
    pub crowd_range_l: f64,
    /// The speed in a crowd, a fraction of the service speed.
    pub crowd_speed: f64,
}

impl Default for AvoidanceSpec {
    fn default() -> Self {
        AvoidanceSpec {
            enabled: true,
            passing_distance_b: 3.0,
            horizon_s: 300.0,
            starboard_offset_b: 3.0,
            bank_clearance_b: 0.5,
            offset_rate_m_s: 1.5,
            move_angle_deg: MOVE_ANGLE_DEG,
            give_way_speed: 0.5,
            clear_s: 30.0,
            safe_ukc_t: 0.1,
            crowd_vessels: 3,
            crowd_range_l: 4.0,
            crowd_speed: 0.75,
        }
    }
}

/// Choice: a lateral move is sailed at 7 deg off the lane's course. The offset's rate is then
/// 0.12 V (0.5 m/s at 8 kn), which a ship on the heading keeper follows within a few metres;
/// at the 1.5 m/s of the rate's cap alone a ship at 8 kn was asked for 20 deg, lagged its
/// offset by tens of metres, and the move it had not yet made was asked for again.
pub const MOVE_ANGLE_DEG: f64 = 7.0;

/// [`AvoidanceSpec`] for a ship of given length and beam, in SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Avoidance {
    pub threat: ThreatParams,
    pub max_offset_m: f64,
    pub bank_clearance_m: f64,
    pub offset_rate_m_s: f64,
    /// sin of [`AvoidanceSpec::move_angle_deg`].
    pub move_sin: f64,
    pub give_way_speed: f64,
    pub clear_s: f64,
    /// Net under-keel clearance kept by the safe speed, m (0: off).
    pub safe_ukc_m: f64,
    /// The ship's length, m.
    pub length_m: f64,
    /// Ships within the crowd range that make a crowd (0: off), and the speed there, a
    /// fraction of the service speed.
    pub crowd_vessels: u32,
    pub crowd_speed: f64,
}

impl Avoidance {
    /// The settings of `spec` for a ship of `lpp` x `beam` m drawing `draught` m, or none if
    /// avoidance is off.
    /// The perception range is the world's: the farthest two ships of this length see each
    /// other end on (their broad-phase boxes, each reaching [`PERCEPTION_AHEAD_L`] ahead and
    /// [`INTERACTION_RANGE_L`] around: 11 L).
    pub fn new(spec: &AvoidanceSpec, lpp: f64, beam: f64, draught: f64) -> Option<Avoidance> {
        spec.enabled.then_some(Avoidance {
            threat: ThreatParams {
                perception_range_m: 2.0 * (INTERACTION_RANGE_L + PERCEPTION_AHEAD_L + 0.5) * lpp,
                passing_distance_m: spec.passing_distance_b * beam,
                horizon_s: spec.horizon_s,
                crowd_range_m: if spec.crowd_vessels > 0 {
                    spec.crowd_range_l * lpp
                } else {
                    0.0
                },
            },
            max_offset_m: spec.starboard_offset_b * beam,
            bank_clearance_m: spec.bank_clearance_b * beam,
            offset_rate_m_s: spec.offset_rate_m_s,
            move_sin: spec.move_angle_deg.to_radians().sin(),
            give_way_speed: spec.give_way_speed,
            clear_s: spec.clear_s,
            safe_ukc_m: spec.safe_ukc_t * draught,
            length_m: lpp,
            crowd_vessels: spec.crowd_vessels,
            crowd_speed: spec.crowd_speed,
        })
    }
}
