//! Bank effect: the sway force and yaw moment of a near bank (README "Models and their sources").
//!
//! Choice: a vessel feels both banks of its channel, each with its own distance and side, and
//! the forces add: on the centreline of a symmetric channel they cancel, as they must. The
//! thesis evaluates only the near bank; with its Table 4.3 geometry the far bank takes 48 % of
//! the near bank's force back.

pub mod norrbin;

use serde::{Deserialize, Serialize};

/// Which side of the ship a bank (or another ship) is on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Side {
    Port,
    Starboard,
}

impl Side {
    /// +1 for starboard, -1 for port: the sign of a force toward that side in body axes.
    pub fn sign(self) -> f64 {
        match self {
            Side::Port => -1.0,
            Side::Starboard => 1.0,
        }
    }
    pub fn mirrored(self) -> Side {
        match self {
            Side::Port => Side::Starboard,
            Side::Starboard => Side::Port,
        }
    }
}

/// The bank model a run uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "snake_case")]
pub enum BankModel {
    /// No bank force.
    None,
    /// Norrbin (1985), vertical-bank form (the default).
    #[default]
    Norrbin,
}
