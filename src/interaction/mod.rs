//! Empirical forces and sinkage from the surroundings. Each model is one file with its source,
//! equations, validity box and tests (README "Models and their sources").

pub mod bank;
pub mod ship_ship;
pub mod squat;

use serde::{Deserialize, Serialize};

/// The models a run uses for each effect (a scenario's `[models]` table). The defaults are
/// written here: Barrass 2004 squat, the Norrbin vertical-bank force, Varyani's ship-to-ship
/// equations with the default choices of README "Models and their sources", Fujii's harbour domain.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Models {
    #[serde(default)]
    pub squat: squat::Formula,
    #[serde(default)]
    pub bank: bank::BankModel,
    /// Apply Norrbin's sloped-bank multipliers (unconfirmed source; warns).
    #[serde(default)]
    pub sloped_bank_factors: bool,
    #[serde(default)]
    pub ship_ship: ship_ship::ShipShipModel,
    #[serde(default)]
    pub varyani: ship_ship::varyani::Choices,
    /// The ship domain whose violation is a near miss.
    #[serde(default)]
    pub domain: ship_ship::domain::Domain,
}
