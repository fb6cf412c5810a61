//! Self-propulsion at the design point, and the rpm that holds a given speed.
//!
//! How the design condition is made self-propelled and steady (straight ahead, v = r = 0,
//! rudder amidships, deep water), X_hull + X_resistance + X_propeller = 0 at the design speed:
//! - the resistance is known (thesis C_TL, MMG R'0): the design rpm is solved by bisection;
//! - the design rpm is known (`hull.resistance.kind = "calibrated"`, the Mariner): the
//!   resistance coefficient k of X_R = -k u|u| is solved in closed form,
//!   k = (X_hull + X_propeller)/V^2 at the design point.
//!
//! At another speed or depth, [`self_propulsion_rps`] solves the rpm the same way with the
//! vessel's depth-corrected coefficients; the manoeuvres approach at that rpm.

use super::model::{HullModel, Ship};
use super::polynomial::StepCoefficients;
use crate::error::InputError;
use crate::units::rps_to_rpm;

/// Net surge force straight ahead at speed `u` and `n` rev/s.
pub fn surge_balance(ship: &Ship, c: &StepCoefficients, u: f64, n: f64) -> f64 {
    ship.forces(c, u, 0.0, 0.0, 0.0, n).0.total()[0]
}

/// The rev/s in [0, max] at which the straight-ahead surge force vanishes, or None if even the
/// maximum cannot hold `u`.
pub fn self_propulsion_rps(ship: &Ship, c: &StepCoefficients, u: f64) -> Option<f64> {
    let hi = ship.max_rps;
    if surge_balance(ship, c, u, hi) < 0.0 {
        return None;
    }
    if surge_balance(ship, c, u, 0.0) >= 0.0 {
        return Some(0.0);
    }
    let (mut lo, mut hi) = (0.0, hi);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if surge_balance(ship, c, u, mid) < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo < 1e-12 {
            break;
        }
    }
    Some(0.5 * (lo + hi))
}

/// The rudder angle (rad) and drift v (m/s) that hold a straight course (r = 0) at surge `u`
/// and `n` rev/s: Y = N = 0, by Newton's method on (v, delta) with a finite-difference
/// Jacobian. A hull with constant terms (the thesis ship's Y'0 and N'0, the propeller's
/// asymmetry) needs a small angle to go straight. None if no angle within the rudder's limit
/// does it.
pub fn straight_course(ship: &Ship, c: &StepCoefficients, u: f64, n: f64) -> Option<(f64, f64)> {
    straight_course_from(ship, c, u, n, (0.0, 0.0)).map(|s| (s.delta, s.v))
}

/// A straight course's rudder and drift, with how the hull's side force and yaw moment
/// change about it: what a helmsman's check helm works from ([`crate::helm::check_helm`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Straight {
    /// Rudder angle, rad.
    pub delta: f64,
    /// Drift (sway velocity), m/s.
    pub v: f64,
    /// d[Y, N / Lpp] / d[v, delta]: rows Y and N / Lpp, columns v (per m/s) and delta (per rad).
    pub jacobian: [[f64; 2]; 2],
}

/// [`straight_course`] from a first guess `start` = (delta, v), with the Jacobian at the
/// solution.
pub fn straight_course_from(
    ship: &Ship,
    c: &StepCoefficients,
    u: f64,
    n: f64,
    start: (f64, f64),
) -> Option<Straight> {
    let f = |v: f64, d: f64| {
        let t = ship.forces(c, u, v, 0.0, d, n).0.total();
        [t[1], t[2] / ship.lpp]
    };
    let jacobian = |v: f64, d: f64, r: [f64; 2]| {
        let (hv, hd) = (1e-6 * u.abs().max(0.1), 1e-6);
        let fv = f(v + hv, d);
        let fd = f(v, d + hd);
        [
            [(fv[0] - r[0]) / hv, (fd[0] - r[0]) / hd],
            [(fv[1] - r[1]) / hv, (fd[1] - r[1]) / hd],
        ]
    };
    let scale = ship.q.max(1.0) * u.abs().max(0.1).powi(2);
    let (mut d, mut v) = start;
    for _ in 0..50 {
        let r = f(v, d);
        let j = jacobian(v, d, r);
        if r[0].abs().max(r[1].abs()) < 1e-12 * scale {
            return (d.abs() <= ship.rudder.max).then_some(Straight {
                delta: d,
                v,
                jacobian: j,
            });
        }
        let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
        if det == 0.0 || !det.is_finite() {
            return None;
        }
        v -= (j[1][1] * r[0] - j[0][1] * r[1]) / det;
        d -= (j[0][0] * r[1] - j[1][0] * r[0]) / det;
        if !(v.is_finite() && d.is_finite()) || d.abs() > 2.0 * ship.rudder.max {
            return None;
        }
    }
    None
}

pub(crate) fn calibrate_design_point(ship: &mut Ship, source: &str) -> Result<(), InputError> {
    let v = ship.design_speed;
    let calibrate_resistance =
        matches!(&ship.model, HullModel::Polynomial { hull, .. } if hull.resistance_k == 0.0);
    let c = ship.new_step_coefficients();
    if calibrate_resistance {
        let net = surge_balance(ship, &c, v, ship.design_rps);
        if net <= 0.0 {
            return Err(InputError::new(
                source,
                "design.rpm",
                format!(
                    "at {} rpm the propeller gives no net thrust at the design speed, so no \
                     resistance can balance it",
                    rps_to_rpm(ship.design_rps)
                ),
                "raise design.rpm or the propeller diameter, or lower design.speed_kn",
            ));
        }
        if let HullModel::Polynomial { hull, .. } = &mut ship.model {
            hull.resistance_k = net / (v * v);
        }
    } else {
        match self_propulsion_rps(ship, &c, v) {
            Some(n) if n > 0.0 => ship.design_rps = n,
            _ => {
                return Err(InputError::new(
                    source,
                    "propeller.max_rpm",
                    "the propeller cannot hold the design speed within max_rpm",
                    "raise propeller.max_rpm or the diameter, or lower design.speed_kn",
                ));
            }
        }
    }
    Ok(())
}
