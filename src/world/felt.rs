//! What a vessel felt of its surroundings in a step: the water it senses, the forces of the
//! banks and the other ships, and what its helmsman sees of them (the ship ahead, the most
//! pressing threat, the crowd, the ships alongside). Filled by the sense and pairs stages, read
//! by the per-vessel and helm stages.

use super::pairs::Ahead;
use crate::interaction::ship_ship::Kind;
use crate::water::Local;

/// What a vessel felt of its surroundings in the last step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Felt {
    pub local: Local,
    /// Bank sway force (N) and yaw moment (N m), summed over both banks.
    pub bank: [f64; 2],
    /// Ship-to-ship sway force and yaw moment, summed over the pairs.
    pub ships: [f64; 2],
    /// The nearest pair this step: (kind, stagger xi', CY, CN), if any.
    pub pair: Option<(Kind, f64, f64, f64)>,
    /// Section area of the other ships in this vessel's cross-section, m^2.
    pub other_ships_area_m2: f64,
    /// Under-keel clearance at the deepest point, m.
    pub ukc_m: f64,
    /// The nearest vessel ahead in this vessel's lane, among the pairs ([`super::pairs::ahead_of`]).
    pub ahead: Option<Ahead>,
    /// The most pressing threat among the pairs, for a helmsman that avoids collisions
    /// ([`crate::helm::threat`]).
    pub threat: Option<crate::helm::threat::Seen>,
    /// Other ships within the helmsman's crowd range ([`crate::helm::safe_speed::crowd_speed_cap`]).
    pub crowd: u32,
    /// The least lateral distance, midship to midship, to a ship alongside on each side
    /// [port, starboard], m (infinite: none; [`super::pairs::alongside_of`]): a move is not given
    /// back toward a ship still there ([`crate::helm::colreg`]).
    pub alongside_m: [f64; 2],
}

impl Felt {
    pub(super) fn empty(local: Local) -> Felt {
        Felt {
            local,
            bank: [0.0; 2],
            ships: [0.0; 2],
            pair: None,
            other_ships_area_m2: 0.0,
            ukc_m: f64::INFINITY,
            ahead: None,
            threat: None,
            crowd: 0,
            alongside_m: [f64::INFINITY; 2],
        }
    }
}
