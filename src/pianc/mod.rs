//! The PIANC WG121 (2014) concept-design check of a fairway's legs for a fleet's ship classes
//! (PIANC (2014) Harbour Approach Channels Design Guidelines, Report No. 121; README "Harbour throughput and risk studies"
//! section 2). The tables are data ([`tables`]): values as given by public implementations,
//! to be confirmed against the report.
//!
//! Width ([`width`]): one-way W = W_BM + sum(Wi) + W_BR + W_BG; two-way
//! W = 2 (W_BM + sum(Wi)) + W_P + W_BR + W_BG, against the leg's bottom width. Depth
//! ([`depth`]): T + the largest squat of every formula + a net underkeel allowance, against the
//! leg's depth, with the concept h/T guidance and a warning at a depth Froude number of 0.7.
//!
//! Choices, where the sources leave them open:
//! - The width compared with W is the leg's bottom width (toe to toe): PIANC's W is measured
//!   at the design depth, at the bottom of the channel.
//! - A leg is checked as one-way if its traffic is `one_way` or `alternating` (ships never
//!   meet in it), or if its `max_beam_sum_m` is less than twice the class's beam (two ships of
//!   the class may not meet there); `two_way` and `no_overtaking` legs as two-way.
//! - Banks: a quay, or a sloped bank 1:0 (vertical), is a steep and hard embankment; a sloped
//!   bank 1:k with k at least the table's `gentle_slope_from` (10) a gentle underwater slope;
//!   any other sloped bank a sloping channel edge; open water has no bank clearance.
//! - The speed is the class's, held to the leg's speed limit. Speed classes: fast above 12 kn,
//!   moderate from 8 kn to 12 kn inclusive, slow below 8 kn (below 5 kn: slow, and said so).
//! - A band of a quantity covers from its lower bound (inclusive) to the next band's; the last
//!   band ends at the table's end (48 kn of cross wind, 2 kn of cross current), above which the
//!   input is refused.
//! - Squat is that of the ship alone in the leg's cross-section (no passing ship's blockage),
//!   evaluated under the clamp validity policy as `narrows squat` does.

pub mod depth;
pub mod fleet;
pub mod tables;
pub mod width;

use serde::{Deserialize, Serialize};

use crate::error::InputError;
use crate::fairway::{Fairway, Leg, Traffic};
pub use fleet::{Conditions, Fleet, ShipClass};
pub use tables::Tables;

/// The speed columns of the width tables (the order of a [`tables::BySpeed`] array).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SpeedClass {
    Fast = 0,
    Moderate = 1,
    Slow = 2,
}

impl SpeedClass {
    pub fn name(self) -> &'static str {
        match self {
            SpeedClass::Fast => "fast",
            SpeedClass::Moderate => "moderate",
            SpeedClass::Slow => "slow",
        }
    }

    /// The class of a speed, and a note when it is below the slow class's range.
    pub fn of(speed_kn: f64, t: &tables::SpeedClasses) -> (SpeedClass, Option<String>) {
        if speed_kn > t.fast_above_kn {
            (SpeedClass::Fast, None)
        } else if speed_kn >= t.moderate_from_kn {
            (SpeedClass::Moderate, None)
        } else if speed_kn >= t.slow_from_kn {
            (SpeedClass::Slow, None)
        } else {
            (
                SpeedClass::Slow,
                Some(format!(
                    "{speed_kn} kn is below the slow class ({} kn and up): taken as slow",
                    t.slow_from_kn
                )),
            )
        }
    }
}

/// Outer channel (exposed to open water) or inner channel (protected water).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Exposure {
    #[default]
    Outer,
    Inner,
}

impl Exposure {
    pub fn name(self) -> &'static str {
        match self {
            Exposure::Outer => "outer",
            Exposure::Inner => "inner",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Manoeuvrability {
    Good,
    #[default]
    Moderate,
    Poor,
}

impl Manoeuvrability {
    pub fn name(self) -> &'static str {
        match self {
            Manoeuvrability::Good => "good",
            Manoeuvrability::Moderate => "moderate",
            Manoeuvrability::Poor => "poor",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CargoHazard {
    #[default]
    Low,
    Medium,
    High,
}

impl CargoHazard {
    pub fn name(self) -> &'static str {
        match self {
            CargoHazard::Low => "low",
            CargoHazard::Medium => "medium",
            CargoHazard::High => "high",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Aids {
    /// Excellent, with shore traffic control.
    Excellent,
    #[default]
    Good,
    /// Moderate, with infrequent poor visibility.
    ModerateInfrequent,
    /// Moderate, with frequent poor visibility.
    ModerateFrequent,
}

impl Aids {
    pub fn name(self) -> &'static str {
        match self {
            Aids::Excellent => "excellent",
            Aids::Good => "good",
            Aids::ModerateInfrequent => "moderate_infrequent",
            Aids::ModerateFrequent => "moderate_frequent",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Bottom {
    #[default]
    SmoothSoft,
    RoughHard,
}

impl Bottom {
    pub fn name(self) -> &'static str {
        match self {
            Bottom::SmoothSoft => "smooth_soft",
            Bottom::RoughHard => "rough_hard",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TrafficDensity {
    #[default]
    Light,
    Moderate,
    Heavy,
}

impl TrafficDensity {
    pub fn name(self) -> &'static str {
        match self {
            TrafficDensity::Light => "light",
            TrafficDensity::Moderate => "moderate",
            TrafficDensity::Heavy => "heavy",
        }
    }
}

/// The wave exposure that sets the concept h/T guidance.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Waves {
    #[default]
    Sheltered,
    #[serde(rename = "up_to_1m")]
    UpTo1m,
    #[serde(rename = "above_1m")]
    Above1m,
}

impl Waves {
    pub fn name(self) -> &'static str {
        match self {
            Waves::Sheltered => "sheltered",
            Waves::UpTo1m => "up_to_1m",
            Waves::Above1m => "above_1m",
        }
    }

    /// What the guidance row is, in words.
    pub fn label(self) -> &'static str {
        match self {
            Waves::Sheltered => "sheltered water",
            Waves::UpTo1m => "waves up to 1 m",
            Waves::Above1m => "waves above 1 m",
        }
    }
}

/// One class on one leg: its width and depth checks.
#[derive(Debug, Clone, Serialize)]
pub struct ClassCheck {
    pub class: String,
    pub ship: String,
    pub beam_m: f64,
    pub draught_m: f64,
    pub class_speed_kn: f64,
    /// The speed checked: the class's, held to the leg's limit.
    pub speed_kn: f64,
    pub conditions: Conditions,
    pub width: width::WidthCheck,
    pub depth: depth::DepthCheck,
}

#[derive(Debug, Clone, Serialize)]
pub struct LegCheck {
    pub leg: String,
    pub bottom_width_m: f64,
    pub depth_m: f64,
    pub bank_left: crate::fairway::Bank,
    pub bank_right: crate::fairway::Bank,
    pub traffic: Traffic,
    pub speed_limit_kn: Option<f64>,
    pub max_beam_sum_m: Option<f64>,
    pub classes: Vec<ClassCheck>,
}

/// The whole check: every leg, every class.
#[derive(Debug, Clone, Serialize)]
pub struct Report {
    pub fairway: String,
    pub fleet: String,
    pub tables: String,
    pub edition: tables::Edition,
    pub legs: Vec<LegCheck>,
}

/// Whether a leg is two-way for a class, and why.
pub fn two_way_for(leg: &Leg, beam_m: f64) -> (bool, String) {
    match leg.traffic {
        Traffic::OneWay => (false, "one_way leg".into()),
        Traffic::Alternating => (false, "alternating leg: ships never meet in it".into()),
        Traffic::TwoWay | Traffic::NoOvertaking => match leg.max_beam_sum_m {
            Some(limit) if limit < 2.0 * beam_m => (
                false,
                format!(
                    "max_beam_sum_m {limit} m < 2 B = {:.2} m: two of this class never meet here",
                    2.0 * beam_m
                ),
            ),
            _ => (
                true,
                format!(
                    "{} leg",
                    if leg.traffic == Traffic::TwoWay {
                        "two_way"
                    } else {
                        "no_overtaking"
                    }
                ),
            ),
        },
    }
}

/// Check every leg of `fairway` for every class of `fleet`.
pub fn check(fairway: &Fairway, fleet: &Fleet, tables: &Tables) -> Result<Report, InputError> {
    fleet.check_leg_ids(fairway)?;
    let mut legs = Vec::new();
    for leg in &fairway.legs {
        let conditions = fleet.conditions_for(&leg.id);
        let mut classes = Vec::new();
        for c in &fleet.classes {
            let speed_kn = leg
                .speed_limit_kn
                .map_or(c.speed_kn, |limit| c.speed_kn.min(limit));
            let (two_way, traffic_reason) = two_way_for(leg, c.ship.beam);
            let w = width::check(
                &width::Input {
                    beam_m: c.ship.beam,
                    draught_m: c.ship.draught,
                    speed_kn,
                    manoeuvrability: c.manoeuvrability,
                    cargo_hazard: c.cargo_hazard,
                    depth_m: leg.depth_m,
                    bottom_width_m: leg.bottom_width_m,
                    left: leg.left,
                    right: leg.right,
                    two_way,
                    traffic_reason,
                },
                conditions,
                tables,
            )
            .map_err(|problem| {
                InputError::new(
                    &fleet.source,
                    format!("conditions.legs.{}", leg.id),
                    problem,
                    "give conditions inside the tables' ranges",
                )
            })?;
            let d = depth::check(&c.ship, speed_kn, leg, conditions, tables);
            classes.push(ClassCheck {
                class: c.name.clone(),
                ship: c.ship.name.clone(),
                beam_m: c.ship.beam,
                draught_m: c.ship.draught,
                class_speed_kn: c.speed_kn,
                speed_kn,
                conditions: conditions.clone(),
                width: w,
                depth: d,
            });
        }
        legs.push(LegCheck {
            leg: leg.id.clone(),
            bottom_width_m: leg.bottom_width_m,
            depth_m: leg.depth_m,
            bank_left: leg.left,
            bank_right: leg.right,
            traffic: leg.traffic,
            speed_limit_kn: leg.speed_limit_kn,
            max_beam_sum_m: leg.max_beam_sum_m,
            classes,
        });
    }
    Ok(Report {
        fairway: fairway.name.clone(),
        fleet: fleet.source.clone(),
        tables: tables.source.clone(),
        edition: tables.edition.clone(),
        legs,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// PIANC: fast > 12 kn, moderate 8-12 kn, slow 5-8 kn; 12 and 8 kn are moderate.
    #[test]
    fn speed_classes_at_their_boundaries() {
        let t = Tables::bundled();
        let of = |kn| SpeedClass::of(kn, &t.speed_classes);
        assert_eq!(of(12.5).0, SpeedClass::Fast);
        assert_eq!(of(12.0).0, SpeedClass::Moderate);
        assert_eq!(of(8.0).0, SpeedClass::Moderate);
        assert_eq!(of(7.9).0, SpeedClass::Slow);
        assert_eq!(of(5.0), (SpeedClass::Slow, None));
        assert!(of(4.9).1.is_some());
    }
}
