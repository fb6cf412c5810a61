//! `helm::check_helm`: the rudder a helmsman holds to keep a ship straight against the
//! steady side forces it feels (README "Route helmsman", check helm).
//!
//! A ship near a bank is drawn toward it and its bow is pushed away (bank suction and the bow
//! cushion); a ship passing close is pushed and turned; a hull that is not symmetric, or a
//! single screw, needs a few degrees of rudder to go straight at all. A helmsman holds the
//! rudder that balances all of these ("check helm"), and the ship crabs along its lane at the
//! drift angle the side force leaves. A heading keeper about a fixed neutral angle, fed by a
//! line-of-sight law, leaves a standing error instead: the heading error that makes up the
//! rudder, and the cross-track error that makes up the course.
//!
//! The check helm here is worked out from the ship's own manoeuvring model, as a pilot knows
//! the ship's response: the rudder angle delta and drift v that make the hull's side force and
//! yaw moment, with the felt side force Y and yaw moment N added, vanish on a straight course,
//! Y_hull(v, delta) + Y = 0 and N_hull(v, delta) + N = 0. About the straight course with no
//! felt force (delta_0, v_0, [`crate::ship::calibration::straight_course_from`]) the hull is
//! linear in (v, delta) for the few degrees and tenths of a metre a second this takes:
//!
//!   [v, delta] = [v_0, delta_0] - J^-1 [Y, N / L],   J = d[Y_hull, N_hull / L] / d[v, delta].
//!
//! The felt force is the bank's and the other ships' ([`crate::world::Felt`]), smoothed over
//! [`LAG_S`] (a helmsman finds the rudder a steady force needs over seconds, and does not
//! chase every surge of a passing ship); the course steered is the lane's less the drift
//! angle atan(v / u). The straight course and J are worked out again when the speed or the
//! revolutions have moved by [`REFRESH_SHARE`] of what they were, or after [`REFRESH_S`].
//!
//! Choices (narrows'): the lag, 5 s, a few seconds of a helmsman's reaction and a fraction of
//! a ship's yaw period near a bank (tens of seconds), so that the check helm also takes out
//! most of the bank's negative sway stiffness, the cause of a loaded ship's swinging near a
//! bank; the angle is held within [`MAX_CHECK_SHARE`] of the rudder's travel (30 %), leaving
//! the rest to the heading keeper. Measured, lone ships on every route of the bundled
//! harbour, Kiel Canal and river (87, 12 and 31 type-routes; clean transits): no check helm
//! 39, 6, 22; held within 50 % of the rudder 43, 10, 19, but the thesis ship giving way to
//! starboard in the bundled crossing, moving toward a bank 100 m off, held 17 deg of check
//! helm 40 m from the toe and ran onto it; within 30 % 42, 8, 21 and clear of that bank;
//! within 20 % 36, 6, 20. The lag (2, 5 or 15 s) moved the counts by one or two.

use crate::ship::Vessel;
use crate::ship::calibration::{Straight, straight_course_from};

/// Time constant the felt force is smoothed over, s.
pub const LAG_S: f64 = 5.0;
/// The straight course is worked out again after this long, s.
pub const REFRESH_S: f64 = 10.0;
/// ... or when the speed or the revolutions have moved by this share of what they were.
pub const REFRESH_SHARE: f64 = 0.05;
/// The most of the rudder's travel the check helm holds.
pub const MAX_CHECK_SHARE: f64 = 0.3;

/// What the check helm gives the heading keeper.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Check {
    /// The rudder angle that holds the ship straight, rad.
    pub rudder: f64,
    /// The drift angle it goes straight at, rad (positive: the hull moves to starboard of
    /// its heading), to take off the course steered.
    pub drift: f64,
}

/// A helmsman's check helm, from step to step.
#[derive(Debug, Clone, PartialEq)]
pub struct CheckHelm {
    /// The straight course with no felt force, and the (u, n, time) it was worked out at.
    base: Option<(Straight, [f64; 3])>,
    /// The felt [Y, N], smoothed.
    felt: [f64; 2],
    /// The last check, held where the straight course cannot be worked out.
    last: Check,
}

impl CheckHelm {
    /// A check helm that starts on the neutral angle `neutral` (the one the ship entered
    /// with) and no felt force.
    pub fn new(neutral: f64) -> CheckHelm {
        CheckHelm {
            base: None,
            felt: [0.0; 2],
            last: Check {
                rudder: neutral,
                drift: 0.0,
            },
        }
    }

    /// This step's check helm for vessel `v` feeling the side force and yaw moment `felt`
    /// [N, N m], `dt` s after the last.
    pub fn update(&mut self, v: &Vessel, felt: [f64; 2], dt: f64) -> Check {
        let k = (dt / LAG_S).min(1.0);
        for (s, f) in self.felt.iter_mut().zip(felt) {
            *s += k * (f - *s);
        }
        let (u, n, now) = (v.state[3], v.rps, v.time);
        let stale = |at: &[f64; 3]| {
            let moved = |a: f64, b: f64| (a - b).abs() > REFRESH_SHARE * b.abs().max(0.1);
            now - at[2] >= REFRESH_S || moved(u, at[0]) || moved(n, at[1])
        };
        if self.base.as_ref().is_none_or(|(_, at)| stale(at)) {
            let start = self
                .base
                .map_or((self.last.rudder, 0.0), |(b, _)| (b.delta, b.v));
            self.base = straight_course_from(&v.ship, &v.coefficients, u, n, start)
                .map(|b| (b, [u, n, now]));
        }
        let Some((b, _)) = self.base else {
            return self.last;
        };
        let j = b.jacobian;
        let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
        if det.abs() < f64::MIN_POSITIVE || !det.is_finite() {
            return self.last;
        }
        let (y, nl) = (self.felt[0], self.felt[1] / v.ship.lpp);
        let dv = -(j[1][1] * y - j[0][1] * nl) / det;
        let dd = -(j[0][0] * nl - j[1][0] * y) / det;
        let max = MAX_CHECK_SHARE * v.ship.rudder.max;
        let rudder = (b.delta + dd).clamp(-max, max);
        let drift_v = b.v + dv;
        self.last = Check {
            rudder,
            drift: drift_v.atan2(u.abs().max(0.1)),
        };
        self.last
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ship::calibration::straight_course;
    use crate::ship::{ModelOptions, library};

    /// The thesis ship at 5 m/s in 12 m of water, on its own revolutions.
    fn vessel() -> Vessel {
        let ship = library::load("thesis").unwrap();
        let mut v = Vessel::new("v", ship, 12.0, ModelOptions::default());
        v.set_reference_speed(5.0);
        v.state[3] = 5.0;
        v.rps = v.self_propulsion_rps(5.0).unwrap();
        v
    }

    /// The hull's side force and yaw moment / L on a straight course at (v, delta).
    fn hull(v: &Vessel, sway: f64, delta: f64) -> [f64; 2] {
        let t = v
            .ship
            .forces(&v.coefficients, v.state[3], sway, 0.0, delta, v.rps)
            .0
            .total();
        [t[1], t[2] / v.ship.lpp]
    }

    /// With nothing felt, the check helm is the straight course's own rudder and drift (the
    /// hull's asymmetry alone); with a side force and yaw moment felt, its rudder and drift
    /// balance them on the hull (to the linearisation's error, a few per cent of the force
    /// felt), and the opposite force moves them the opposite way by as much; the force is
    /// taken up over the lag.
    #[test]
    fn the_check_helm_balances_the_force_felt_and_nothing_else() {
        let v = vessel();
        let (d0, v0) = straight_course(&v.ship, &v.coefficients, 5.0, v.rps).unwrap();
        let mut c = CheckHelm::new(0.0);
        let none = c.update(&v, [0.0; 2], 1e9);
        assert!((none.rudder - d0).abs() < 1e-9, "{none:?} against {d0}");
        assert!((none.drift - v0.atan2(5.0)).abs() < 1e-9);
        // The force a 2 deg rudder and 0.05 m/s of drift make, felt from outside.
        let [y0, n0] = hull(&v, v0, d0);
        let [y1, n1] = hull(&v, v0 + 0.05, d0 + 2f64.to_radians());
        let felt = [y1 - y0, (n1 - n0) * v.ship.lpp];
        let mut c = CheckHelm::new(0.0);
        let check = c.update(&v, felt, 1e9);
        let sway = 5.0 * check.drift.tan();
        let left = hull(&v, sway, check.rudder);
        // Both in newtons (N / L): the scale is the larger.
        let scale = felt[0].abs().max((felt[1] / v.ship.lpp).abs());
        assert!(
            (left[0] + felt[0]).abs() < 0.05 * scale,
            "{left:?} {felt:?}"
        );
        assert!(
            (left[1] + felt[1] / v.ship.lpp).abs() < 0.05 * scale,
            "{left:?} {felt:?}"
        );
        let mut m = CheckHelm::new(0.0);
        let mirrored = m.update(&v, [-felt[0], -felt[1]], 1e9);
        assert!(((mirrored.rudder - d0) + (check.rudder - d0)).abs() < 1e-9);
        // Smoothed: one step of 0.2 s takes up dt / LAG_S of the force.
        let mut s = CheckHelm::new(0.0);
        let first = s.update(&v, felt, 0.2);
        let share = (first.rudder - d0) / (check.rudder - d0);
        assert!((share - 0.2 / LAG_S).abs() < 1e-9, "{share}");
    }
}
