//! Helmsmen: what orders the rudder and the engine (README "Models and their sources", World).
//!
//! Helmsmen of a vessel scenario: none (the initial orders hold), constant orders, and the
//! proportional-derivative heading keeper of thesis section 4.2.2 ([`pd`]); the traffic's
//! route helmsman ([`route`]: line-of-sight guidance [`los`], the PD keeper on its course, PI
//! speed control [`speed`]), with collision avoidance under the COLREG rules ([`threat`]:
//! CPA, TCPA, each ship's part, domain violation; [`colreg`]: what it does about them) and
//! the reaches' meeting rules ([`reach`]); and any of them under a timeline of scripted
//! orders ([`script`]). Every decision is kept with its rule, reason and counterpart
//! ([`decision`]).

pub mod avoidance_settings;
pub mod bank_stiffness;
pub mod check_helm;
pub mod colreg;
pub mod decision;
pub mod follow;
pub mod los;
pub mod nomoto;
pub mod passage;
pub mod pd;
pub mod planned_turn;
pub mod reach;
pub mod route;
pub mod route_settings;
pub mod safe_speed;
pub mod script;
pub mod speed;
pub mod threat;
pub mod turn;

use serde::{Deserialize, Serialize};

use crate::ship::Vessel;
use crate::ship::calibration::straight_course;
use crate::units::{rad, rpm_to_rps};
use crate::world::Felt;

/// A helmsman, as a scenario file gives it (`[vessel.helm]`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum HelmSpec {
    /// Nobody at the helm: the initial rudder and rpm orders hold.
    #[default]
    None,
    /// No course keeping, but the rudder held at the angle that keeps the ship straight in its
    /// initial water (it cancels the hull's own asymmetry, such as the thesis ship's Y'0 and
    /// N'0). A perturbed ship is not brought back: the thesis's "no control".
    NeutralRudder,
    /// Constant orders from the start.
    Constant {
        rudder_deg: f64,
        /// Propeller rpm (default: the initial rpm).
        #[serde(default)]
        rpm: Option<f64>,
    },
    /// PD heading keeping (thesis 4.2.2).
    PdHeading {
        /// The heading to keep, deg from north (default: the initial heading).
        #[serde(default)]
        heading_deg: Option<f64>,
        #[serde(default = "pd::default_kp")]
        kp: f64,
        #[serde(default = "pd::default_kd_s")]
        kd_s: f64,
    },
}

/// The rudder angle that keeps a vessel straight at its current speed and rpm in its water.
pub fn neutral_rudder(vessel: &Vessel) -> Result<f64, String> {
    straight_course(
        &vessel.ship,
        &vessel.coefficients,
        vessel.state[3],
        vessel.rps,
    )
    .map(|(delta, _)| delta)
    .ok_or_else(|| {
        format!(
            "no rudder angle within {:.1} deg keeps {} straight at {:.2} m/s",
            vessel.ship.rudder.max.to_degrees(),
            vessel.name,
            vessel.state[3]
        )
    })
}

/// A helmsman at work.
/// What a helmsman is doing: logged with each vessel's state, and a change of it is a helm
/// decision in the run log.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Behaviour {
    /// Nobody at the helm.
    #[default]
    None,
    /// Rudder and revolutions held at constant orders.
    ConstantOrders,
    /// PD heading keeping on a fixed heading.
    HeadingKeeping,
    /// Following the route at the service speed.
    FollowingRoute,
    /// Following the route, slowed by a leg's speed limit (here or within the slow-down
    /// distance ahead).
    SpeedLimit,
    /// Following the route, speed held down to keep distance to the vessel ahead in the lane.
    KeepingDistance,
    /// At the end of the route.
    Arrived,
    /// Moved to starboard of the lane for a ship met end on, or passing too close (COLREG
    /// rules 14 and 8, [`colreg`]).
    Avoiding,
    /// Giving way in a crossing: to starboard, slowed (rule 15).
    GivingWay,
    /// Standing on: course and speed held (rule 17, or being overtaken).
    StandingOn,
    /// Not overtaking the ship ahead: in a narrow channel only by agreement (rules 9(e), 13).
    HoldingBack,
    /// Passing the ship ahead on its port side, the reach having room (rules 13, 34(c)).
    Overtaking,
    /// Slowed for the depth: the speed whose squat leaves the net under-keel clearance
    /// (rule 6(b)(vi), [`safe_speed::safe_speed_m_s`]).
    SafeSpeed,
    /// Stopped, or stopping, before a reach that the ship in it may not be met in
    /// ([`reach`]).
    Waiting,
    /// Keeping a course over ground (a scripted order, [`script`]).
    CourseKeeping,
    /// A zigzag (a scripted order, [`script`]).
    Zigzag,
}

impl Behaviour {
    pub const ALL: [Behaviour; 16] = [
        Behaviour::None,
        Behaviour::ConstantOrders,
        Behaviour::HeadingKeeping,
        Behaviour::FollowingRoute,
        Behaviour::SpeedLimit,
        Behaviour::KeepingDistance,
        Behaviour::Arrived,
        Behaviour::Avoiding,
        Behaviour::GivingWay,
        Behaviour::StandingOn,
        Behaviour::HoldingBack,
        Behaviour::Overtaking,
        Behaviour::SafeSpeed,
        Behaviour::Waiting,
        Behaviour::CourseKeeping,
        Behaviour::Zigzag,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Behaviour::None => "none",
            Behaviour::ConstantOrders => "constant orders",
            Behaviour::HeadingKeeping => "heading keeping",
            Behaviour::FollowingRoute => "following route",
            Behaviour::SpeedLimit => "speed limit",
            Behaviour::KeepingDistance => "keeping distance",
            Behaviour::Arrived => "arrived",
            Behaviour::Avoiding => "avoiding",
            Behaviour::GivingWay => "giving way",
            Behaviour::StandingOn => "standing on",
            Behaviour::HoldingBack => "holding back",
            Behaviour::Overtaking => "overtaking",
            Behaviour::SafeSpeed => "safe speed",
            Behaviour::Waiting => "waiting",
            Behaviour::CourseKeeping => "course keeping",
            Behaviour::Zigzag => "zigzag",
        }
    }
}

// Every traffic vessel's helmsman is a `Route`: the large variant is the common one, and
// boxing it would add an indirection to every vessel's orders.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, PartialEq)]
pub enum Helm {
    None,
    Constant {
        rudder: f64,
        rps: Option<f64>,
    },
    PdHeading(pd::HeadingKeeper),
    Route(route::RouteFollower),
    /// A helmsman under scripted orders ([`script`]).
    Scripted(Box<script::Scripted>),
}

impl Helm {
    /// The helmsman of a spec, for a vessel in its initial state and water. Fails (with the
    /// reason) when a neutral rudder angle does not exist within the rudder's limit.
    pub fn new(spec: &HelmSpec, vessel: &Vessel) -> Result<Helm, String> {
        Ok(match *spec {
            HelmSpec::None => Helm::None,
            HelmSpec::NeutralRudder => Helm::Constant {
                rudder: neutral_rudder(vessel)?,
                rps: None,
            },
            HelmSpec::Constant { rudder_deg, rpm } => Helm::Constant {
                rudder: rad(rudder_deg),
                rps: rpm.map(rpm_to_rps),
            },
            HelmSpec::PdHeading {
                heading_deg,
                kp,
                kd_s,
            } => Helm::PdHeading(pd::HeadingKeeper {
                heading: heading_deg.map_or(vessel.state[2], rad),
                kp,
                kd_s,
                neutral: neutral_rudder(vessel)?,
            }),
        })
    }

    /// Give this step's orders (for a step of `dt` s) to the vessel, from what it felt of its
    /// surroundings.
    pub fn orders(&mut self, v: &mut Vessel, felt: &Felt, dt: f64) {
        match self {
            Helm::None => {}
            Helm::Constant { rudder, rps } => {
                v.rudder_order = *rudder;
                if let Some(n) = rps {
                    v.rps_order = *n;
                }
            }
            Helm::PdHeading(k) => {
                v.rudder_order = k.rudder_order(v.state[2], v.state[5], v.ship.rudder.max);
            }
            Helm::Route(r) => r.orders(v, felt, dt),
            Helm::Scripted(s) => s.orders(v, felt, dt),
        }
    }

    /// The collision-avoidance decisions made so far, in order.
    pub fn decisions(&self) -> &[decision::Decision] {
        match self {
            Helm::Route(r) => &r.decisions,
            Helm::Scripted(s) => s.decisions(),
            _ => &[],
        }
    }

    /// The route helmsman, if this is one.
    pub fn route(&self) -> Option<&route::RouteFollower> {
        match self {
            Helm::Route(r) => Some(r),
            Helm::Scripted(s) => s.base.route(),
            _ => None,
        }
    }

    /// The route helmsman, if this is one, to change.
    pub fn route_mut(&mut self) -> Option<&mut route::RouteFollower> {
        match self {
            Helm::Route(r) => Some(r),
            Helm::Scripted(s) => s.base.route_mut(),
            _ => None,
        }
    }

    /// What the helmsman counts as a threat, if it avoids collisions.
    pub fn threat_params(&self) -> Option<&threat::ThreatParams> {
        self.route()
            .filter(|r| r.avoiding)
            .and_then(|r| r.params.avoidance.as_ref().map(|a| &a.threat))
    }

    /// What the helmsman is doing now (after this step's orders).
    pub fn behaviour(&self) -> Behaviour {
        match self {
            Helm::None => Behaviour::None,
            Helm::Constant { .. } => Behaviour::ConstantOrders,
            Helm::PdHeading(_) => Behaviour::HeadingKeeping,
            Helm::Route(r) => r.behaviour,
            Helm::Scripted(s) => s.behaviour(),
        }
    }

    /// Whether the helmsman holds its ship's station this step ([`route::HOLD_M_S`]).
    pub fn holding(&self) -> bool {
        matches!(self, Helm::Route(r) if r.holding)
    }

    /// Whether the helmsman has brought the vessel to the end of its route.
    pub fn arrived(&self) -> bool {
        self.route().is_some_and(|r| r.arrived)
    }
}
