//! Tidal windows (README "Harbour throughput and risk studies"): a vessel departs only if its net under-keel
//! clearance will hold the requirement on every leg of its route, at the water level when it
//! will be there.
//!
//! The vertical window, for a vessel of draught T at its desired speed u on each leg (its
//! service speed held to the leg's limit):
//!
//!   net UKC on a leg = (charted depth + lowest level while it is on the leg) - T - squat(u)
//!
//! where it is on the leg from its planned time there (the ideal time from its entry, at u
//! on every leg) to its planned time out, and the squat is the run's own squat formula
//! (`[models] squat`, Barrass 2004 by default) at u in the leg's section, at that water
//! level. The window is open when every leg's net UKC is at least the requirement. A vessel
//! that is due while it is shut waits at its entry node, and the wait is logged with the
//! reason `tide`. Choices: the plan takes no account of waits ahead (a delay on the way can
//! bring it to a shallow leg later than planned, which the transit's least UKC then shows),
//! and the horizontal window (current limits) is not modelled: narrows has no currents yet.

use crate::fairway::Fairway;
use crate::interaction::squat::{self, Formula};
use crate::ship::Ship;
use crate::validity::ValidityPolicy;
use crate::water::tide::Tide;

use super::transit::LegPart;

/// The requirement of a tidal window.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Window {
    /// The least net under-keel clearance (after squat) to be kept on every leg, m.
    pub net_ukc_m: f64,
}

/// The leg where a window is shut, and its planned net UKC there, m.
#[derive(Debug, Clone, PartialEq)]
pub struct Shut {
    pub leg: usize,
    pub net_ukc_m: f64,
}

/// A vessel's planned passage of its route: the legs' parts of its track from `entry_m`
/// along it, at `service_m_s` held to each leg's limit.
#[derive(Debug, Clone, Copy)]
pub struct Plan<'a> {
    pub fairway: &'a Fairway,
    pub parts: &'a [LegPart],
    pub entry_m: f64,
    pub ship: &'a Ship,
    pub service_m_s: f64,
    pub squat: Formula,
    pub policy: ValidityPolicy,
}

impl Plan<'_> {
    /// Each leg's planned net UKC for a departure at `now_s` with the water level `tide`.
    pub fn net_ukc(&self, tide: &Tide, now_s: f64) -> Vec<(usize, f64)> {
        let mut t = now_s;
        let mut out = Vec::with_capacity(self.parts.len());
        for p in self.parts.iter().filter(|p| p.end_m > self.entry_m) {
            let leg = &self.fairway.legs[p.leg];
            let u = self.service_m_s.min(
                leg.speed_limit_kn
                    .map_or(f64::INFINITY, crate::units::kn_to_ms),
            );
            let length = p.end_m - p.start_m.max(self.entry_m);
            let t_out = t + length / u;
            let level = tide.lowest(t, t_out);
            let depth = leg.depth_m + level;
            let s = self.ship;
            let input = squat::Input {
                speed_m_s: u,
                lpp_m: s.lpp,
                beam_m: s.beam,
                draught_m: s.draught,
                block_coefficient: s.block_coefficient,
                volume_m3: s.displacement,
                depth_m: depth,
                section: leg.section(level),
                other_ships_area_m2: 0.0,
            };
            let sinkage = if depth > s.draught {
                squat::evaluate(self.squat, &input, self.policy).0.max_m()
            } else {
                0.0
            };
            out.push((p.leg, depth - s.draught - sinkage));
            t = t_out;
        }
        out
    }

    /// Whether the window is open for a departure at `now_s`: none if it is, else the first
    /// leg that shuts it.
    pub fn shut(&self, window: Window, tide: &Tide, now_s: f64) -> Option<Shut> {
        self.net_ukc(tide, now_s)
            .into_iter()
            .find(|&(_, net)| net < window.net_ukc_m)
            .map(|(leg, net_ukc_m)| Shut { leg, net_ukc_m })
    }
}

impl super::Traffic {
    /// Whether arrival `k`'s tidal window is shut now (this module).
    pub(super) fn tide_shut(&self, k: usize) -> bool {
        let (Some(tide), Some(window)) = (&self.setup.tide, self.setup.window) else {
            return false;
        };
        let a = self.arrivals[k];
        let (at, _) = self.setup.streams[a.stream];
        let entry = &self.setup.fleet[a.fleet];
        let plan = Plan {
            fairway: &self.setup.fairway.fairway,
            parts: &self.parts[&(at, a.destination, a.fleet)],
            // It enters a ship length along its track (`track_from`).
            entry_m: super::cut_m(&self.tracks[&(at, a.destination, a.fleet)], entry.ship.lpp),
            ship: &entry.ship,
            service_m_s: entry.service_speed_m_s,
            squat: self.setup.options.squat,
            policy: self.setup.options.validity,
        };
        plan.shut(window, tide, self.world.time).is_some()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fairway::{Bank, Leg, Node, NodeKind, Traffic};

    fn fairway() -> Fairway {
        let node = |id: &str, x: f64| Node {
            id: id.into(),
            kind: NodeKind::Entrance,
            position: [x, 0.0],
        };
        let leg = |id: &str, from, to, x0: f64, x1: f64, depth_m| Leg {
            id: id.into(),
            from,
            to,
            centreline: vec![[x0, 0.0], [x1, 0.0]],
            bottom_width_m: 300.0,
            depth_m,
            left: Bank::Open,
            right: Bank::Open,
            speed_limit_kn: None,
            traffic: Traffic::TwoWay,
            max_beam_sum_m: None,
            lane_offset_m: None,
        };
        Fairway {
            name: "bar".into(),
            description: String::new(),
            origin: None,
            nodes: vec![node("sea", 0.0), node("bar", 2000.0), node("port", 4000.0)],
            legs: vec![
                leg("outer", 0, 1, 0.0, 2000.0, 20.0),
                leg("bar", 1, 2, 2000.0, 4000.0, 10.0),
            ],
            source: "test".into(),
        }
    }

    #[test]
    fn the_window_opens_when_the_tide_gives_the_shallow_leg_its_clearance() {
        let f = fairway();
        let ship = crate::ship::library::load("thesis").unwrap();
        let parts = [
            LegPart {
                leg: 0,
                from: 0,
                to: 1,
                start_m: 0.0,
                end_m: 2000.0,
            },
            LegPart {
                leg: 1,
                from: 1,
                to: 2,
                start_m: 2000.0,
                end_m: 4000.0,
            },
        ];
        let plan = Plan {
            fairway: &f,
            parts: &parts,
            entry_m: 0.0,
            ship: &ship,
            service_m_s: 4.0,
            squat: Formula::Barrass2004,
            policy: ValidityPolicy::Clamp,
        };
        // Still water at datum: 10 m over the bar for a draught of 8.7 m.
        let flat = Tide::new(vec![0.0, 1e5], vec![0.0, 0.0], "t", "f").unwrap();
        let net = plan.net_ukc(&flat, 0.0);
        // Barrass in open water over the bar (H/T 1.15, inside its box; blockage below 0.1,
        // so K = 1): Cb V^2 / 100 with V in knots.
        let v_kn = 4.0 / crate::units::kn_to_ms(1.0);
        let barrass = ship.block_coefficient * v_kn.powi(2) / 100.0;
        assert!((net[1].1 - (10.0 - 8.7 - barrass)).abs() < 1e-9, "{net:?}");
        // The outer leg, 10 m deeper, squats less (Barrass scaled to deeper water).
        assert!(
            net[0].1 > net[1].1 + 10.0 && net[0].1 < 20.0 - 8.7,
            "{net:?}"
        );
        let window = Window { net_ukc_m: 1.5 };
        assert_eq!(plan.shut(window, &flat, 0.0).map(|s| s.leg), Some(1));
        // A rising tide: 0 at t 0 to 2 m at t 2000 s. The ship is over the bar from 500 s
        // to 1000 s, where the lowest level is 0.5 m: 1.8 m less the squat (0.42 m), short
        // of 1.5 m.
        let rising = Tide::new(vec![0.0, 2000.0], vec![0.0, 2.0], "t", "f").unwrap();
        let net = plan.net_ukc(&rising, 0.0);
        assert!((net[1].1 - (10.5 - 8.7 - barrass)).abs() < 1e-9, "{net:?}");
        // Leaving 400 s later it is over the bar from 0.9 m up: 2.2 m less the squat, open.
        assert_eq!(plan.shut(window, &rising, 0.0).map(|s| s.leg), Some(1));
        assert_eq!(plan.shut(window, &rising, 400.0), None);
    }
}
