//! `helm::bank_stiffness`: how a bank's pull on a ship changes as the ship moves across its
//! lane, linearised for the design of the heading keeper's gains near a bank
//! ([`super::nomoto::Gains::design_near_bank`]; README "Route helmsman", gains near a bank).
//!
//! A ship moved y toward the nearer bank is drawn further toward it and its bow is pushed
//! away: the bank's side force Y_b and yaw moment N_b (Norrbin's model, as the world applies
//! it, [`crate::interaction::bank::norrbin`]) change by dY_b/dy and dN_b/dy per metre. On a
//! straight course the hull balances them with a drift v and a rudder angle delta; about the
//! ship's straight course with no bank (its hull Jacobian J = d[Y, N / L] / d[v, delta],
//! [`crate::ship::calibration::straight_course_from`]),
//!
//!   [dv/dy, d delta/dy] = -J^-1 [dY_b/dy, dN_b/dy / L].
//!
//! dv/dy (1/s) is how fast the drift toward the bank grows with the offset: a divergence of
//! the offset at that rate. d delta/dy (rad/m) is the rudder the bank's yaw moment is worth
//! per metre: to the heading keeper it acts as a rudder turning the bow toward the channel's
//! middle, a cross-track stiffness on top of the line-of-sight guidance's own, with no
//! damping of its own. Both are the derivatives at the lane, taken by central differences 1 m
//! either side of it across the heading, in the water the world senses there.

use std::sync::Arc;

use crate::interaction::bank::norrbin;
use crate::ship::calibration::straight_course_from;
use crate::ship::{ModelOptions, Ship, Vessel};
use crate::validity::ValidityPolicy;
use crate::water::Waterway;

/// The half-step of the central differences across the lane, m.
pub const STEP_M: f64 = 1.0;

/// The bank's pull, linearised about a lane (module header).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BankStiffness {
    /// dv/dy: the drift toward the bank per metre of offset toward it, 1/s (positive: the
    /// offset diverges).
    pub drift_per_s: f64,
    /// d delta/dy: the rudder that balances the bank's yaw moment per metre of offset toward
    /// the bank, rad/m (positive: the moment turns the bow away from the bank).
    pub rudder_per_m: f64,
}

/// The bank's side force and yaw moment on `ship` at `speed_m_s`, sailing `psi` at [north,
/// east] on `water`, N and N m (the world's Norrbin model, vertical-bank factors).
fn bank_force(ship: &Ship, water: &Waterway, p: [f64; 2], psi: f64, speed_m_s: f64) -> [f64; 2] {
    let local = water.sense(p[0], p[1], psi);
    let mut t = [0.0; 2];
    for b in local.banks.into_iter().flatten() {
        let o = norrbin::force(
            &norrbin::Input::for_ship(
                ship,
                speed_m_s,
                local.depth_m,
                b.distance_to_toe_m,
                b.slope,
                b.side,
            ),
            false,
            ValidityPolicy::default(),
        );
        t[0] += o.y_n;
        t[1] += o.n_nm;
    }
    t
}

/// The bank stiffness felt by `ship` (with the run's model `options`) on a lane through `p`
/// = [north, east] heading `psi` rad, at `speed_m_s`, on `water`. None where the ship cannot
/// hold a straight course there (no self-propulsion at that speed, or no rudder that keeps
/// it straight), or the lane is off the navigable water.
pub fn on_lane(
    ship: &Arc<Ship>,
    options: ModelOptions,
    water: &Waterway,
    p: [f64; 2],
    psi: f64,
    speed_m_s: f64,
) -> Option<BankStiffness> {
    on_lane_by(ship, options, water, p, psi, speed_m_s, STEP_M)
}

/// [`on_lane`] with central differences `step_m` either side.
fn on_lane_by(
    ship: &Arc<Ship>,
    options: ModelOptions,
    water: &Waterway,
    p: [f64; 2],
    psi: f64,
    speed_m_s: f64,
    step_m: f64,
) -> Option<BankStiffness> {
    let local = water.sense(p[0], p[1], psi);
    if !local.navigable || !local.depth_m.is_finite() || local.depth_m <= ship.draught {
        return None;
    }
    let mut v = Vessel::new("design", ship.clone(), local.depth_m, options);
    v.set_reference_speed(speed_m_s);
    v.state[3] = speed_m_s;
    v.rps = v.self_propulsion_rps(speed_m_s)?;
    let s = straight_course_from(&v.ship, &v.coefficients, speed_m_s, v.rps, (0.0, 0.0))?;
    // Starboard of the heading, step_m either side.
    let across = |d: f64| [p[0] - d * psi.sin(), p[1] + d * psi.cos()];
    let (plus, minus) = (
        bank_force(ship, water, across(step_m), psi, speed_m_s),
        bank_force(ship, water, across(-step_m), psi, speed_m_s),
    );
    let dy = (plus[0] - minus[0]) / (2.0 * step_m);
    let dn = (plus[1] - minus[1]) / (2.0 * step_m) / ship.lpp;
    let j = s.jacobian;
    let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
    if det == 0.0 || !det.is_finite() {
        return None;
    }
    Some(BankStiffness {
        drift_per_s: -(j[1][1] * dy - j[0][1] * dn) / det,
        rudder_per_m: -(j[0][0] * dn - j[1][0] * dy) / det,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ship::library;

    /// A straight canal 90 m wide at the bottom, 11 m deep, banks sloped 1:3.27 (the Kiel
    /// Canal's section), one-way along its centreline.
    fn canal(width_m: f64) -> Waterway {
        let text = format!(
            r#"
[fairway]
name = "canal"
[[node]]
id = "a"
kind = "entrance"
x_m = 0.0
y_m = 0.0
[[node]]
id = "b"
kind = "entrance"
x_m = 5000.0
y_m = 0.0
[[leg]]
id = "reach"
from = "a"
to = "b"
bottom_width_m = {width_m}
depth_m = 11.0
bank_left = {{ kind = "sloped", slope = 3.27 }}
bank_right = {{ kind = "sloped", slope = 3.27 }}
traffic = "one_way"
"#
        );
        let f = crate::fairway::Fairway::parse(&text, "test").unwrap();
        Waterway::Fairway(Arc::new(crate::water::FairwayWater::new(f)))
    }

    /// On the centreline of a narrow canal the bank draws a ship off it (dv/dy > 0) and
    /// turns its bow back (d delta/dy > 0); both fall as the canal widens, vanish in open
    /// water, are the same sailing either way along the canal (the mirror image), and
    /// converge with the differences' step.
    #[test]
    fn a_bank_near_draws_the_ship_and_turns_its_bow_away() {
        let ship = library::load("feeder").unwrap();
        let (o, u) = (ModelOptions::default(), 4.0);
        let near = on_lane(&ship, o, &canal(90.0), [2500.0, 0.0], 0.0, u).unwrap();
        assert!(
            near.drift_per_s > 0.0 && near.rudder_per_m > 0.0,
            "{near:?}"
        );
        let wide = on_lane(&ship, o, &canal(250.0), [2500.0, 0.0], 0.0, u).unwrap();
        assert!(
            wide.drift_per_s < 0.5 * near.drift_per_s,
            "{wide:?} {near:?}"
        );
        assert!(
            wide.rudder_per_m < 0.5 * near.rudder_per_m,
            "{wide:?} {near:?}"
        );
        let open = on_lane(
            &ship,
            o,
            &Waterway::Open { depth_m: 11.0 },
            [0.0; 2],
            0.0,
            u,
        );
        assert_eq!(open.unwrap(), BankStiffness::default());
        let back = on_lane(
            &ship,
            o,
            &canal(90.0),
            [2500.0, 0.0],
            std::f64::consts::PI,
            u,
        );
        let back = back.unwrap();
        assert!((back.drift_per_s - near.drift_per_s).abs() < 1e-3 * near.drift_per_s);
        assert!((back.rudder_per_m - near.rudder_per_m).abs() < 1e-3 * near.rudder_per_m);
        // The derivatives hold with half the step (within 1 %), and off the centreline
        // (15 m to starboard, nearer that bank) the pull is stronger.
        let half = on_lane_by(&ship, o, &canal(90.0), [2500.0, 0.0], 0.0, u, 0.5 * STEP_M);
        let half = half.unwrap();
        assert!((half.drift_per_s - near.drift_per_s).abs() < 0.01 * near.drift_per_s);
        assert!((half.rudder_per_m - near.rudder_per_m).abs() < 0.01 * near.rudder_per_m);
        let off = on_lane(&ship, o, &canal(90.0), [2500.0, 15.0], 0.0, u).unwrap();
        assert!(off.drift_per_s > near.drift_per_s, "{off:?} {near:?}");
        // Off the water: none.
        assert!(on_lane(&ship, o, &canal(90.0), [2500.0, 400.0], 0.0, u).is_none());
    }
}
