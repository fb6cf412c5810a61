//! The heading keeper's gains designed from the ship's own steering, as an autopilot is tuned:
//! Nomoto's first-order model of its yaw response, identified from the full manoeuvring model,
//! and a PD law placed on it (Fossen 2011, *Handbook of Marine Craft Hydrodynamics and Motion
//! Control*, sections 7.2 and 15.2).
//!
//! **Identification.** Nomoto's model (Nomoto et al. 1957) is T r' + r = K delta. From a steady
//! straight course the rudder is put over to +delta and, in a second run, to -delta
//! ([`STEP_RUDDER_DEG`]) and held for [`STEP_DURATION_LU`] ship lengths of sailing, or until
//! the heading has changed [`STEP_HEADING_DEG`]. Half the difference of the two runs takes out
//! the hull's asymmetry (the thesis ship's Y'0 and N'0, the propeller's). K and T are the least
//! squares fit of r = K delta - T r' over every step, with delta the rudder's actual angle (its
//! travel at the steering gear's rate is in the data, not in T). A ship that is directionally
//! unstable there (T <= 0 or K <= 0 from the fit) has no design, and keeps the fixed gains.
//!
//! **Design.** The PD law delta = Kp e - Kd r on Nomoto's model closes the heading loop as
//! omega_n^2 = K Kp / T and 2 zeta omega_n = (1 + K Kd) / T, so
//!
//!   Kp = T omega_n^2 / K,      Kd = (2 zeta omega_n T - 1) / K   (at least 0).
//!
//! The line-of-sight guidance steers the lane's offset y back with time constant Delta / U
//! (lookahead Delta, speed U), and that outer loop is only as good as the heading loop inside
//! it: omega_n = [`BANDWIDTH_OVER_GUIDANCE`] U / Delta, with zeta = [`DAMPING`]. Kp is capped
//! at [`MAX_KP`]: past it the rudder saturates for any heading error worth steering.
//!
//! Choices (narrows'), measured with lone ships of the six bundled types on every route of the
//! bundled harbour (96) and of the Kiel canal (12), counting those that arrive with no bank
//! contact and within a quarter of each leg's width (`tools/lone_ships.py`): a heading loop
//! three times as fast as the guidance, with the classic zeta = 0.7 (24 and 6 clean, against
//! 18 and 6 with zeta = 0.9, 14 and 6 with 1.1, and 15 and 3 with the fixed gains Kp = 2, Kd =
//! 60 s). An over-damped keeper has a slow pole near U / Delta, and the two loops swing the ship
//! about its lane with a growing period (the fixed gains' failure in the Kiel canal). Faster
//! loops do better still alone (four times the guidance: 30 and 10 clean; five: 29-30 and
//! 10-11), but the thesis ship overtaken at 5 kn in the bundled passing-place encounter then
//! drifts 50-60 m across the reach after it makes room (rule 9(e)(i)), to 64-73 m of the
//! overtaker against the 78 m it must keep. Why is not yet known; the first suspect is the
//! steering gear's 2.3 deg/s, which Nomoto's model leaves out (a rate-limited rudder under a
//! fast loop gives a limit cycle).
//!
//! **Near a bank.** The bank draws a ship moved y toward it further off (a drift a y) and turns
//! its bow back toward the channel's middle as a rudder of -b y would
//! ([`super::bank_stiffness`]). With the line-of-sight course -y / Delta, the heading keeper
//! above and Nomoto's model, the offset obeys
//!
//!   (s - a)(T s^2 + (1 + K Kd) s + K Kp) + U K (Kp / Delta + b) = 0,
//!
//! a cubic s^3 + A s^2 + B s + C, stable when A, B, C > 0 and A B > C (Hurwitz). The bank's
//! yaw moment adds to C, a stiffness with no damping, and its drift takes from A and B: in the
//! Kiel Canal's 90 m section at 8 kn the ratio A B / C of the feeder, the general cargo ship
//! and the thesis ship falls from the open-water design's 4.2 to 1.1-1.3 (b is 2-3 times the
//! guidance's own Kp / Delta), and they swung about the lane with a growing amplitude onto a
//! bank, while the inland vessel (3.6) and the ferry (2.7) kept their lane. On a lane where
//! the bank pulls, the heading loop is made faster ([`Gains::design_near_bank`]) until A B / C
//! is back to the open-water design's, or Kp reaches its cap: each segment of a route gets the
//! gains of its own water, worked out once when the route is planned.
//!
//! **Speed.** K scales as U / L and T as L / U (Nomoto's non-dimensional K' and T' hold with
//! speed), and omega_n as U, so Kp holds with speed and Kd goes as 1 / U: the helmsman
//! scales the designed Kd by U_design / U ([`Gains::kd_at`]), with U no lower than half the
//! design speed.

use std::sync::Arc;

use super::bank_stiffness::BankStiffness;
use crate::manoeuvre::{Run, Setup, Sources};
use crate::ship::{ModelOptions, Ship};

/// Rudder of the identification's steps, deg: small enough for the linear response the
/// heading keeper works in, large enough to stand above the hull's asymmetry.
pub const STEP_RUDDER_DEG: f64 = 5.0;
/// Longest step, ship lengths sailed.
pub const STEP_DURATION_LU: f64 = 12.0;
/// Time step of the identification's runs, s (its result holds to 1 % at half of it).
pub const IDENTIFY_DT_S: f64 = 0.2;
/// Heading change that ends a step, deg (past it the response is no longer linear).
pub const STEP_HEADING_DEG: f64 = 60.0;
/// The heading loop's natural frequency, in units of the guidance's rate U / Delta.
pub const BANDWIDTH_OVER_GUIDANCE: f64 = 3.0;
/// The heading loop's relative damping.
pub const DAMPING: f64 = 0.7;
/// Largest designed Kp, rad/rad.
pub const MAX_KP: f64 = 10.0;
/// Steps of the heading loop's bandwidth near a bank ([`Gains::design_near_bank`]), in units
/// of the guidance's rate U / Delta.
pub const BANDWIDTH_STEP: f64 = 0.25;
/// Kd is scaled with speed down to this share of the design speed, no lower.
pub const MIN_SPEED_SHARE: f64 = 0.5;

/// Nomoto's first-order model of a ship's yaw response.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Nomoto {
    /// Gain, 1/s.
    pub k_per_s: f64,
    /// Time constant, s.
    pub t_s: f64,
}

impl Nomoto {
    /// Nomoto's K and T of `ship` (with the run's model `options`) at `speed_m_s` in `depth_m`
    /// of water (module header); None where the ship cannot hold the speed or is directionally
    /// unstable.
    pub fn identify(
        ship: &Arc<Ship>,
        options: ModelOptions,
        depth_m: f64,
        speed_m_s: f64,
    ) -> Option<Nomoto> {
        Self::identify_with_dt(ship, options, depth_m, speed_m_s, IDENTIFY_DT_S)
    }

    /// [`Nomoto::identify`] with steps of `dt_s`.
    fn identify_with_dt(
        ship: &Arc<Ship>,
        options: ModelOptions,
        depth_m: f64,
        speed_m_s: f64,
        dt_s: f64,
    ) -> Option<Nomoto> {
        let setup = Setup::at(ship.clone(), options, depth_m, speed_m_s, dt_s);
        let plus = step(&setup, STEP_RUDDER_DEG)?;
        let minus = step(&setup, -STEP_RUDDER_DEG)?;
        let n = plus.len().min(minus.len());
        // Half the difference: (delta, r, r') odd in the rudder.
        let odd: Vec<[f64; 3]> = (0..n)
            .map(|i| {
                let (p, m) = (plus[i], minus[i]);
                [
                    0.5 * (p[0] - m[0]),
                    0.5 * (p[1] - m[1]),
                    0.5 * (p[2] - m[2]),
                ]
            })
            .collect();
        fit(&odd)
    }
}

/// One rudder step: (rudder angle, yaw rate, yaw acceleration) at every step, the last by
/// central differences.
fn step(setup: &Setup, rudder_deg: f64) -> Option<Vec<[f64; 3]>> {
    let mut run = Run::start(setup, &Sources::named("heading keeper design")).ok()?;
    run.vessel.rudder_order = rudder_deg.to_radians();
    let limit_s = STEP_DURATION_LU * setup.l_over_v();
    let mut samples = vec![(run.vessel.rudder, run.vessel.state[5])];
    while run.vessel.time < limit_s && run.vessel.state[2].abs() < STEP_HEADING_DEG.to_radians() {
        run.step().ok()?;
        samples.push((run.vessel.rudder, run.vessel.state[5]));
    }
    let h = setup.dt_s;
    Some(
        samples
            .windows(3)
            .map(|w| [w[1].0, w[1].1, (w[2].1 - w[0].1) / (2.0 * h)])
            .collect(),
    )
}

/// Least squares of r = K delta - T r' over `data` = [(delta, r, r')].
fn fit(data: &[[f64; 3]]) -> Option<Nomoto> {
    let (mut a11, mut a12, mut a22, mut b1, mut b2) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for &[d, r, rd] in data {
        // Columns: delta and -r'.
        a11 += d * d;
        a12 -= d * rd;
        a22 += rd * rd;
        b1 += d * r;
        b2 -= rd * r;
    }
    let det = a11 * a22 - a12 * a12;
    if !(det.is_finite() && det > 0.0) {
        return None;
    }
    let k = (a22 * b1 - a12 * b2) / det;
    let t = (a11 * b2 - a12 * b1) / det;
    (k > 0.0 && t > 0.0 && k.is_finite() && t.is_finite()).then_some(Nomoto { k_per_s: k, t_s: t })
}

/// Heading keeper gains and the speed they were designed for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gains {
    /// Proportional gain, rad/rad.
    pub kp: f64,
    /// Derivative gain at the design speed, s.
    pub kd_s: f64,
    /// The speed the gains were designed at, m/s; None for fixed gains (not scaled).
    pub design_speed_m_s: Option<f64>,
}

impl Gains {
    /// Fixed gains, the same at every speed.
    pub fn fixed(kp: f64, kd_s: f64) -> Gains {
        Gains {
            kp,
            kd_s,
            design_speed_m_s: None,
        }
    }

    /// The gains placed on `model` at `speed_m_s` for a guidance lookahead of
    /// `lookahead_m` (module header).
    pub fn design(model: Nomoto, speed_m_s: f64, lookahead_m: f64) -> Gains {
        Self::design_at(model, speed_m_s, lookahead_m, BANDWIDTH_OVER_GUIDANCE)
    }

    /// [`Gains::design`] with the heading loop `bandwidth` times as fast as the guidance.
    fn design_at(model: Nomoto, speed_m_s: f64, lookahead_m: f64, bandwidth: f64) -> Gains {
        let w = bandwidth * speed_m_s / lookahead_m;
        let (k, t) = (model.k_per_s, model.t_s);
        let kp = (t * w * w / k).min(MAX_KP);
        // With Kp capped, omega_n is what the cap leaves: sqrt(K Kp / T).
        let w = (k * kp / t).sqrt();
        Gains {
            kp,
            kd_s: ((2.0 * DAMPING * w * t - 1.0) / k).max(0.0),
            design_speed_m_s: Some(speed_m_s),
        }
    }

    /// The gains placed on `model` at `speed_m_s` for a lookahead of `lookahead_m`, on a lane
    /// where the bank's pull is `bank` (module header, near a bank): the heading loop made
    /// faster, in steps of [`BANDWIDTH_STEP`], until the track loop's Hurwitz ratio with the
    /// bank ([`track_loop_ratio`]) is back to the open-water design's, or Kp reaches its cap.
    pub fn design_near_bank(
        model: Nomoto,
        speed_m_s: f64,
        lookahead_m: f64,
        bank: BankStiffness,
    ) -> Gains {
        let open = Self::design(model, speed_m_s, lookahead_m);
        let target = track_loop_ratio(
            model,
            open,
            speed_m_s,
            lookahead_m,
            BankStiffness::default(),
        );
        let mut bandwidth = BANDWIDTH_OVER_GUIDANCE;
        let mut g = open;
        while track_loop_ratio(model, g, speed_m_s, lookahead_m, bank) < target && g.kp < MAX_KP {
            bandwidth += BANDWIDTH_STEP;
            g = Self::design_at(model, speed_m_s, lookahead_m, bandwidth);
        }
        g
    }

    /// The derivative gain at `speed_m_s`, s (module header: as 1 / U for designed gains).
    pub fn kd_at(&self, speed_m_s: f64) -> f64 {
        match self.design_speed_m_s {
            Some(u0) => self.kd_s * u0 / speed_m_s.max(MIN_SPEED_SHARE * u0),
            None => self.kd_s,
        }
    }
}

/// The track loop's Hurwitz ratio A B / C (module header, near a bank): above 1 the loop is
/// stable, and the larger it is the better damped; 0 where a coefficient is not positive
/// (the offset diverges), for the heading keeper's `gains` on `model` at `speed_m_s`, a
/// lookahead of `lookahead_m` and the bank's pull `bank`.
pub fn track_loop_ratio(
    model: Nomoto,
    gains: Gains,
    speed_m_s: f64,
    lookahead_m: f64,
    bank: BankStiffness,
) -> f64 {
    let (k, t, u) = (model.k_per_s, model.t_s, speed_m_s);
    let (a, b) = (bank.drift_per_s, bank.rudder_per_m);
    let c = 1.0 + k * gains.kd_s;
    let a2 = (c - a * t) / t;
    let a1 = (k * gains.kp - a * c) / t;
    let a0 = (u * k * (gains.kp / lookahead_m + b) - a * k * gains.kp) / t;
    if a2 > 0.0 && a1 > 0.0 && a0 > 0.0 {
        a2 * a1 / a0
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::manoeuvre::turning;

    /// The identified K gives the ship's own steady rate of turn at the steps' rudder (its
    /// turning circle at 5 deg, within 10 %: the circle's speed loss and drift are not in
    /// the linear model), T is of the size Nomoto's data give for cargo ships (T' of 0.5-5),
    /// and both hold with a halved time step; in shallow water the ship answers less (K
    /// falls: shallow water steadies a hull).
    #[test]
    fn the_model_is_the_ships_own_steering() {
        let o = ModelOptions::default();
        for name in ["mariner", "general-cargo", "feeder"] {
            let ship = crate::ship::library::load(name).unwrap();
            let u = ship.design_speed.min(6.0);
            let m = Nomoto::identify(&ship, o, f64::INFINITY, u).unwrap();
            let mut setup = Setup::design(ship.clone());
            setup.speed_m_s = u;
            let circle = turning::run(&setup, STEP_RUDDER_DEG, &Sources::named("t")).unwrap();
            let r_ss = circle.steady_yaw_rate_deg_s.to_radians();
            let r_k = m.k_per_s * STEP_RUDDER_DEG.to_radians();
            assert!((r_k - r_ss).abs() < 0.1 * r_ss, "{name}: {r_k} {r_ss}");
            let t_nd = m.t_s * u / ship.lpp;
            assert!((0.5..5.0).contains(&t_nd), "{name}: T' {t_nd}");
            let fine =
                Nomoto::identify_with_dt(&ship, o, f64::INFINITY, u, 0.5 * IDENTIFY_DT_S).unwrap();
            assert!(
                (fine.k_per_s - m.k_per_s).abs() < 0.01 * m.k_per_s,
                "{name}"
            );
            assert!((fine.t_s - m.t_s).abs() < 0.01 * m.t_s, "{name}");
            let shallow = Nomoto::identify(&ship, o, 1.5 * ship.draught, u).unwrap();
            assert!(shallow.k_per_s < m.k_per_s, "{name}: {shallow:?} {m:?}");
        }
    }

    /// The fit recovers K and T from an exact first-order response to a ramped rudder.
    #[test]
    fn the_fit_recovers_a_first_order_response() {
        let (k, t, h) = (0.08, 35.0, 0.05);
        let (mut r, mut data) = (0.0, Vec::new());
        for i in 0..4000 {
            let d = (0.002 * i as f64).min(0.1);
            let rd = (k * d - r) / t;
            data.push([d, r, rd]);
            r += h * rd;
        }
        let n = fit(&data).unwrap();
        assert!((n.k_per_s - k).abs() < 1e-9 * k, "{n:?}");
        assert!((n.t_s - t).abs() < 1e-9 * t, "{n:?}");
        // An unstable response (T < 0) has no model.
        let unstable: Vec<[f64; 3]> = data.iter().map(|&[d, r, rd]| [d, r, -rd]).collect();
        assert!(fit(&unstable).is_none());
    }

    /// The design's closed loop on Nomoto's model has the chosen natural frequency and
    /// damping: the characteristic polynomial T s^2 + (1 + K Kd) s + K Kp.
    #[test]
    fn the_design_places_the_heading_loop() {
        let m = Nomoto {
            k_per_s: 0.1,
            t_s: 40.0,
        };
        let (u, look) = (5.0, 200.0);
        let g = Gains::design(m, u, look);
        let w = BANDWIDTH_OVER_GUIDANCE * u / look;
        assert!(g.kp < MAX_KP);
        assert!(((m.k_per_s * g.kp / m.t_s).sqrt() - w).abs() < 1e-12);
        let zeta = (1.0 + m.k_per_s * g.kd_s) / (2.0 * w * m.t_s);
        assert!((zeta - DAMPING).abs() < 1e-12);
        // Kp holds with speed and Kd goes as 1 / U, for K ~ U and T ~ 1 / U.
        let fast = Gains::design(
            Nomoto {
                k_per_s: 0.2,
                t_s: 20.0,
            },
            2.0 * u,
            look,
        );
        assert!((fast.kp - g.kp).abs() < 1e-12);
        assert!((fast.kd_s - 0.5 * g.kd_s).abs() < 1e-9);
        assert!((g.kd_at(0.5 * u) - 2.0 * g.kd_s).abs() < 1e-9);
        assert_eq!(g.kd_at(0.1 * u), g.kd_at(MIN_SPEED_SHARE * u));
        assert_eq!(Gains::fixed(2.0, 60.0).kd_at(1.0), 60.0);
    }
}
