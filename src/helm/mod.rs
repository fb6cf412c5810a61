//! Helmsmen: what orders the rudder and the engine (design.md step 5).
//!
//! This helmsmen are scripted: none (the initial orders hold), constant orders, and the
//! proportional-derivative heading keeper of thesis section 4.2.2 ([`pd`]). Guidance along a
//! route and collision avoidance come with the traffic issues, behind the same [`Helm::orders`].

pub mod pd;

use serde::{Deserialize, Serialize};

use crate::ship::Vessel;
use crate::units::{rad, rpm_to_rps};

/// A helmsman, as a scenario file gives it (`[vessel.helm]`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum HelmSpec {
    /// Nobody at the helm: the initial rudder and rpm orders hold.
    #[default]
    None,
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

/// A helmsman at work.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Helm {
    None,
    Constant { rudder: f64, rps: Option<f64> },
    PdHeading(pd::HeadingKeeper),
}

impl Helm {
    /// The helmsman of a spec, for a vessel in its initial state.
    pub fn new(spec: &HelmSpec, vessel: &Vessel) -> Helm {
        match *spec {
            HelmSpec::None => Helm::None,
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
            }),
        }
    }

    /// Give this step's orders to the vessel.
    pub fn orders(&self, v: &mut Vessel) {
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
        }
    }
}
