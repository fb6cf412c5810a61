//! Rudder actuator, thesis eq 2.11 corrected (README "Models and their sources"): a steering gear with a
//! dead band, an angle limit, a rate limit, a gear time lag and anti-windup.
//!
//!   d**  = d*                   if |d*| <= dm,   (dm + d0) sign(d*) otherwise   (anti-windup)
//!   e    = d** - dR
//!   STOP = |e| < d0  OR  (|dR| >= dm AND sign(e) == sign(dR))     <- "|dR| >= dm AND" restored
//!   dR'  = 0 if STOP, else min((|e| - d0)/TR, em) sign(e)
//!   after each step dR = clip(dR, -dm, dm)
//!
//! It is integrated with explicit Euler once per world step, and the angle is held through the
//! RK4 stages of the hull (a zero-order hold). The check values of README "Models and their sources" are
//! Euler at dt = 0.05 s.
//! Defaults: dm = 35 deg and em = 2.32 deg/s (SOLAS II-1/29.3.2: 35 deg one side to 30 deg the
//! other in 28 s). The thesis gives no d0 or TR; our defaults are d0 = 0 deg and TR = 1 s
//! (a gear that follows its order to within a second once off the rate limit).

use serde::{Deserialize, Serialize};

/// Actuator parameters, as a ship file gives them (degrees and seconds at the edge).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RudderSpec {
    #[serde(default = "default_max_deg")]
    pub max_deg: f64,
    #[serde(default = "default_rate_deg_s")]
    pub rate_deg_s: f64,
    #[serde(default)]
    pub dead_band_deg: f64,
    #[serde(default = "default_time_lag_s")]
    pub time_lag_s: f64,
}

fn default_max_deg() -> f64 {
    35.0
}
fn default_rate_deg_s() -> f64 {
    2.32
}
fn default_time_lag_s() -> f64 {
    1.0
}

impl Default for RudderSpec {
    fn default() -> Self {
        Self {
            max_deg: default_max_deg(),
            rate_deg_s: default_rate_deg_s(),
            dead_band_deg: 0.0,
            time_lag_s: default_time_lag_s(),
        }
    }
}

/// Actuator parameters in SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Actuator {
    /// Angle limit dm, rad.
    pub max: f64,
    /// Rate limit em, rad/s.
    pub rate: f64,
    /// Dead band d0, rad.
    pub dead_band: f64,
    /// Gear time lag TR, s.
    pub time_lag: f64,
}

impl From<&RudderSpec> for Actuator {
    fn from(s: &RudderSpec) -> Self {
        Self {
            max: s.max_deg.to_radians(),
            rate: s.rate_deg_s.to_radians(),
            dead_band: s.dead_band_deg.to_radians(),
            time_lag: s.time_lag_s,
        }
    }
}

impl Actuator {
    /// Rudder rate dR/dt for the order `order` (d*) at the actual angle `angle` (dR), rad/s.
    #[inline]
    pub fn rate_for(&self, order: f64, angle: f64) -> f64 {
        let target = if order.abs() <= self.max {
            order
        } else {
            (self.max + self.dead_band) * order.signum()
        };
        let e = target - angle;
        let stop =
            e.abs() < self.dead_band || (angle.abs() >= self.max && e.signum() == angle.signum());
        if stop || e == 0.0 {
            0.0
        } else {
            ((e.abs() - self.dead_band) / self.time_lag).min(self.rate) * e.signum()
        }
    }

    /// One explicit-Euler step of the actuator; returns the new angle.
    #[inline]
    pub fn step(&self, order: f64, angle: f64, dt: f64) -> f64 {
        (angle + self.rate_for(order, angle) * dt).clamp(-self.max, self.max)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The parameters of README "Models and their sources".
    fn gear() -> Actuator {
        Actuator::from(&RudderSpec {
            max_deg: 35.0,
            rate_deg_s: 2.5,
            dead_band_deg: 0.5,
            time_lag_s: 2.0,
        })
    }

    fn run(order_deg: f64, from_deg: f64, seconds: f64) -> f64 {
        let g = gear();
        let mut a = from_deg.to_radians();
        let steps = (seconds / 0.05).round() as usize;
        for _ in 0..steps {
            a = g.step(order_deg.to_radians(), a, 0.05);
        }
        a.to_degrees()
    }

    /// README "Models and their sources", every row.
    #[test]
    fn table_14_9() {
        assert!((run(10.0, 0.0, 2.0) - 4.982).abs() < 2e-3);
        assert!((run(10.0, 0.0, 4.0) - 7.859).abs() < 2e-3);
        assert!((run(10.0, 0.0, 10.0) - 9.421).abs() < 2e-3);
        assert!((run(10.0, 0.0, 200.0) - 9.500).abs() < 2e-3);
        assert!((run(35.0, 0.0, 5.0) - 12.5).abs() < 2e-3);
        assert!((run(35.0, 0.0, 10.0) - 25.0).abs() < 2e-3);
        assert!((run(35.0, 0.0, 20.0) - 34.421).abs() < 2e-3);
        assert!((run(35.0, 0.0, 300.0) - 34.5).abs() < 2e-3);
        assert!((run(40.0, 0.0, 10.0) - 25.0).abs() < 2e-3);
        assert!((run(40.0, 0.0, 20.0) - 34.913).abs() < 2e-3);
        assert!((run(40.0, 0.0, 30.0) - 34.999).abs() < 2e-3);
        assert!((run(40.0, 0.0, 300.0) - 35.0).abs() < 1e-9);
    }

    /// 35 deg to -35 deg reaches -30 deg after 26.05 s (within SOLAS's 28 s).
    #[test]
    fn hard_over_to_hard_over() {
        let g = gear();
        let mut a = 35f64.to_radians();
        let mut t = 0.0;
        while a.to_degrees() > -30.0 {
            a = g.step(-35f64.to_radians(), a, 0.05);
            t += 0.05;
        }
        assert!((t - 26.05f64).abs() < 0.051, "{t}");
    }

    /// The printed (uncorrected) STOP logic freezes the rudder at 0.125 deg.
    #[test]
    fn printed_logic_freezes() {
        let g = gear();
        // Matlab's sign, with sign(0) = 0, as the thesis used it.
        let sign = |x: f64| if x == 0.0 { 0.0 } else { x.signum() };
        let mut a: f64 = 0.0;
        let order = 10f64.to_radians();
        for _ in 0..400 {
            let e = order - a;
            let stop_printed = e.abs() < g.dead_band || sign(e) == sign(a);
            let rate = if stop_printed {
                0.0
            } else {
                ((e.abs() - g.dead_band) / g.time_lag).min(g.rate) * e.signum()
            };
            a += rate * 0.05;
        }
        assert!((a.to_degrees() - 0.125).abs() < 1e-9);
        assert!(run(10.0, 0.0, 20.0) > 9.0);
    }

    #[test]
    fn mirror_symmetry() {
        assert!((run(20.0, 0.0, 7.0) + run(-20.0, 0.0, 7.0)).abs() < 1e-12);
    }
}
