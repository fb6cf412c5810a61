//! The route helmsman's settings: as a traffic scenario gives them (`[traffic.helm]`,
//! [`RouteHelmSpec`]), and for one ship, in SI units, with the turns planned from its own
//! turning ability ([`RouteParams`]). The helmsman at work is [`super::route`].

use serde::{Deserialize, Serialize};

use super::colreg::{Avoidance, AvoidanceSpec};
use super::los::Los;
use super::nomoto::{Gains, Nomoto};
use super::speed;
use super::turn::TurnPlan;

/// The route helmsman's settings, as a traffic scenario gives them (`[traffic.helm]`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RouteHelmSpec {
    /// Lookahead distance of the guidance, ship lengths.
    #[serde(default = "two")]
    pub lookahead_l: f64,
    /// Waypoint acceptance radius, ship lengths.
    #[serde(default = "two")]
    pub acceptance_l: f64,
    /// Turning radius for the wheel-over point before a turn, ship lengths.
    #[serde(default = "three")]
    pub turn_radius_l: f64,
    /// Heading keeper's proportional gain, rad/rad. Unset (with `kd_s` unset), the gains are
    /// designed from each ship's own steering ([`super::nomoto`]); given, they are fixed, with
    /// [`FIXED_KP`] and [`FIXED_KD_S`] for the one not given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kp: Option<f64>,
    /// Heading keeper's derivative gain, s (see `kp`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kd_s: Option<f64>,
    /// Integral gain kappa of the integral line-of-sight guidance ([`super::los`]); 0, the
    /// default, for the plain lookahead law.
    #[serde(default)]
    pub los_integral: f64,
    /// Hold the check helm: the rudder and the drift angle that balance the bank's and the
    /// other ships' steady side forces, worked out from the ship's own model
    /// ([`super::check_helm`]); false, the default, the neutral angle the ship entered with
    /// (a choice, measured there: it helps lone ships and, in traffic, sends more ships
    /// giving way to starboard onto the bank).
    #[serde(default)]
    pub check_helm: bool,
    /// Speed controller's integral time, s.
    #[serde(default = "default_ti")]
    pub speed_ti_s: f64,
    /// Distance ahead at which a lower speed limit is taken up, ship lengths.
    #[serde(default = "default_slow_down")]
    pub slow_down_l: f64,
    /// Smallest gap kept to a vessel ahead in the lane, ship lengths.
    #[serde(default = "default_follow_gap")]
    pub follow_gap_l: f64,
    /// Time over which a gap is closed or opened, s.
    #[serde(default = "default_follow_time")]
    pub follow_time_s: f64,
    /// Collision avoidance ([`super::colreg`]).
    #[serde(default)]
    pub avoidance: AvoidanceSpec,
    /// What to do with a route whose bend the ship's planned turn does not fit even with the
    /// lane swung wide ([`super::passage`]).
    #[serde(default)]
    pub unfit_bends: UnfitBends,
    /// Clear ships through a junction one movement at a time where their paths through it
    /// come within the passing distance ([`super::reach::Junction`]); true by default.
    #[serde(default = "yes")]
    pub junction_clearance: bool,
}

fn yes() -> bool {
    true
}

/// What a traffic run does with a route one of its ship types cannot turn through
/// (`[traffic.helm] unfit_bends`).
///
/// A choice: refuse, by default. Such a bend (a berth-to-berth shift through a 125 deg turn
/// at the mouth of a 90 m arm, for a ship turning on 500 m) is made in port with tugs, which
/// narrows does not model; sailed by line of sight, the ship touches a bank there in nearly
/// every run, and every figure of the study after it is that ship's stranding.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum UnfitBends {
    /// The scenario is refused, naming the stream, the ship and the bend.
    #[default]
    Refuse,
    /// The bend is sailed by line of sight, with a warning.
    Sail,
}

fn default_follow_time() -> f64 {
    120.0
}

/// Choice: 2.5 L, stern to bow. A ship following at 2 L has the other's midship 3 L ahead, on
/// the edge of Fujii's harbour domain (3 L ahead: [`crate::interaction::ship_ship::domain`]),
/// and logs a near miss for the whole of the following.
fn default_follow_gap() -> f64 {
    2.5
}

fn two() -> f64 {
    2.0
}
fn three() -> f64 {
    3.0
}
/// Route helmsman's fixed heading gains, for a ship whose steering gives no design (one
/// directionally unstable at its speed: [`super::nomoto`]) and for a `kp` or `kd_s` not given
/// beside the other: Kp = 2 and Kd = 60 s, stiffer than the thesis's heading keeper ([`super::pd`]: 1
/// and 20 s, for 2 m/s on a straight course). A choice: with the thesis ship at 4-12 kn, 1 and
/// 20 s swing +-15 m about the lane with a period of minutes, enough to touch the quay of a
/// 90 m berth; 2 and 40-80 s bring it into every berth of the bundled harbour.
pub const FIXED_KP: f64 = 2.0;
pub const FIXED_KD_S: f64 = 60.0;
fn default_ti() -> f64 {
    speed::DEFAULT_TI_S
}
fn default_slow_down() -> f64 {
    8.0
}

impl Default for RouteHelmSpec {
    fn default() -> Self {
        RouteHelmSpec {
            lookahead_l: two(),
            acceptance_l: two(),
            turn_radius_l: three(),
            kp: None,
            kd_s: None,
            los_integral: 0.0,
            check_helm: false,
            speed_ti_s: default_ti(),
            slow_down_l: default_slow_down(),
            follow_gap_l: default_follow_gap(),
            follow_time_s: default_follow_time(),
            avoidance: AvoidanceSpec::default(),
            unfit_bends: UnfitBends::default(),
            junction_clearance: true,
        }
    }
}

/// A route helmsman's settings for one ship length, in SI units: shared by every vessel of
/// a fleet entry (they are the same for all of them).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RouteParams {
    pub los: Los,
    /// The heading keeper's gains: designed for the ship ([`super::nomoto`]) or fixed.
    pub gains: Gains,
    /// The ship's steering the gains were designed on (None: fixed gains), for the gains of a
    /// lane near a bank ([`super::nomoto::Gains::design_near_bank`]).
    pub steering: Option<Nomoto>,
    /// Whether the helmsman holds the check helm ([`super::check_helm`]).
    pub check_helm: bool,
    /// Whether junctions are cleared one movement at a time ([`super::reach::Junction`]).
    pub junction_clearance: bool,
    pub speed_ti_s: f64,
    pub slow_down_m: f64,
    pub follow_gap_m: f64,
    pub follow_time_s: f64,
    /// Collision avoidance, if on.
    pub avoidance: Option<Avoidance>,
    /// Turns planned from the ship's turning ability ([`super::turn`]); without one, turns
    /// are steered by the heading keeper on the line-of-sight course.
    pub turn: Option<TurnPlan>,
    /// With a plan: the distance the ship sails in the plan's lag, m.
    pub turn_lead_m: f64,
    /// The tight turn ([`super::turn::TIGHT_RUDDER_DEG`]) for a bend the plan does not fit
    /// ([`super::passage`]), and its lag's distance, m.
    pub tight: Option<(TurnPlan, f64)>,
}

impl RouteParams {
    /// The settings of `spec` for a ship of length `lpp` m, beam `beam` m and draught
    /// `draught` m.
    pub fn new(spec: &RouteHelmSpec, lpp: f64, beam: f64, draught: f64) -> RouteParams {
        RouteParams {
            los: Los {
                lookahead_m: spec.lookahead_l * lpp,
                acceptance_m: spec.acceptance_l * lpp,
                turn_radius_m: spec.turn_radius_l * lpp,
                integral: spec.los_integral,
            },
            gains: Gains::fixed(spec.kp.unwrap_or(FIXED_KP), spec.kd_s.unwrap_or(FIXED_KD_S)),
            steering: None,
            check_helm: spec.check_helm,
            junction_clearance: spec.junction_clearance,
            speed_ti_s: spec.speed_ti_s,
            slow_down_m: spec.slow_down_l * lpp,
            follow_gap_m: spec.follow_gap_l * lpp,
            follow_time_s: spec.follow_time_s,
            avoidance: Avoidance::new(&spec.avoidance, lpp, beam, draught),
            turn: None,
            turn_lead_m: 0.0,
            tight: None,
        }
    }

    /// These settings with turns planned by `plan` for a ship sailing at `speed_m_s`: the
    /// wheel-over of a bend the plan can sail is the helmsman's (`RouteFollower::orders`); the
    /// guidance's own wheel-over stays for the others.
    pub fn with_turn_plan(mut self, plan: TurnPlan, speed_m_s: f64) -> RouteParams {
        self.turn_lead_m = speed_m_s * plan.lag_s;
        self.turn = Some(plan);
        self
    }

    /// These settings with a tight turn `plan` as well, for a ship sailing at `speed_m_s`.
    pub fn with_tight_turn(mut self, plan: TurnPlan, speed_m_s: f64) -> RouteParams {
        self.tight = Some((plan, speed_m_s * plan.lag_s));
        self
    }

    /// The turns this helmsman plans with, in the order the passage plan tries them (a
    /// bend's fit in the track is an index into them: [`Self::plan_for`]): the plan, then the
    /// tight turn; each with its lag's distance, m.
    pub fn plans(&self) -> Vec<(TurnPlan, f64)> {
        self.turn
            .map(|t| (t, self.turn_lead_m))
            .into_iter()
            .chain(self.tight.filter(|_| self.turn.is_some()))
            .collect()
    }

    /// The turns a route's passage plan checks its bends against ([`super::passage`]), in
    /// the order of [`Self::plans`]: those plans, or for a helmsman without one the arc its
    /// line-of-sight guidance wheels over for (`turn_radius_l` L, no lag): a bend that arc
    /// does not fit is swung wide for the guidance too, or reported. Without the check, a
    /// ship that turns tighter than `turn_radius_l` L wheeled over in a 90 m berth approach
    /// for a 125 deg bend onto the next one and ran onto the approach's bank.
    pub fn passage_plans(&self) -> Vec<(TurnPlan, f64)> {
        if self.turn.is_some() {
            return self.plans();
        }
        self.guidance_turn().map(|g| (g, 0.0)).into_iter().collect()
    }

    /// The turn the line-of-sight guidance wheels over for: `turn_radius_l` L, no lag (None
    /// with no turning radius).
    pub fn guidance_turn(&self) -> Option<TurnPlan> {
        (self.los.turn_radius_m > 0.0).then_some(TurnPlan {
            radius_m: self.los.turn_radius_m,
            rudder: 0.0,
            lag_s: 0.0,
        })
    }

    /// The turn a bend is sailed with: the one its fit names ([`Self::plans`]), or the plan
    /// where none fits.
    pub fn plan_for(&self, fit: Option<usize>) -> Option<(TurnPlan, f64)> {
        let plan = self.turn.map(|t| (t, self.turn_lead_m));
        match fit {
            Some(1) => self.tight.or(plan),
            _ => plan,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Without a planned turn the passage plan checks the guidance's own arc, `turn_radius_l`
    /// ship lengths with no lag; with one, the plan and the tight turn, in that order.
    #[test]
    fn the_passage_plan_checks_the_turns_the_helmsman_sails() {
        let spec = RouteHelmSpec::default();
        let p = RouteParams::new(&spec, 110.0, 11.4, 3.5);
        let guidance = p.passage_plans();
        assert_eq!(guidance.len(), 1);
        assert!((guidance[0].0.radius_m - spec.turn_radius_l * 110.0).abs() < 1e-9);
        assert_eq!(guidance[0].1, 0.0);
        assert!(p.plans().is_empty());
        let plan = TurnPlan {
            radius_m: 500.0,
            rudder: 0.44,
            lag_s: 20.0,
        };
        let tight = TurnPlan {
            radius_m: 420.0,
            rudder: 0.52,
            lag_s: 18.0,
        };
        let planned = p.with_turn_plan(plan, 5.0).with_tight_turn(tight, 5.0);
        assert_eq!(planned.passage_plans(), vec![(plan, 100.0), (tight, 90.0)]);
    }
}
