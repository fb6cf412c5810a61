//! A helmsman's decisions: each one is kept with its time, the part it took, the rule that
//! drove it, why, and against whom, and goes to the run log as an event (target: "every
//! decision is an event, with its rule, its reason and its counterpart").

use super::threat::Role;

/// What a decision was about.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Part {
    /// A part in an encounter under the COLREG rules ([`super::colreg`]).
    Colreg(Role),
    /// Waiting before a reach whose meeting rule forbids meeting the ship in it
    /// ([`crate::world::reaches`]).
    Waiting,
    /// Entering such a reach, now clear.
    Proceeding,
    /// A scripted order taking effect ([`super::script`]).
    Order,
}

impl Part {
    pub fn name(self) -> &'static str {
        match self {
            Part::Colreg(r) => r.name(),
            Part::Waiting => "waiting",
            Part::Proceeding => "proceeding",
            Part::Order => "order",
        }
    }
}

/// A decision of the helmsman.
#[derive(Debug, Clone, PartialEq)]
pub struct Decision {
    pub time_s: f64,
    pub part: Part,
    /// The rule (a COLREG rule, the reach's meeting rule, or the script).
    pub rule: &'static str,
    /// The world id of the other ship, if another ship is concerned.
    pub counterpart: Option<usize>,
    pub reason: String,
}

impl Decision {
    /// The COLREG part taken, if the decision was one.
    pub fn role(&self) -> Option<Role> {
        match self.part {
            Part::Colreg(r) => Some(r),
            _ => None,
        }
    }
}
