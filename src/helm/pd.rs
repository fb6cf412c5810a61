//! PD heading keeping, thesis section 4.2.2 ("a proportional derivative controller in order to
//! simulate actions taken by an experienced helmsman"):
//!
//!   delta* = delta_0 + Kp (psi_ref - psi) - Kd r,     limited to the rudder's maximum
//!
//! with the heading error wrapped to (-pi, pi]. delta_0 is the neutral rudder angle, the one that
//! keeps the ship straight in its initial water ([`crate::ship::calibration::straight_course`]):
//! a helmsman knows his ship's "midships". Without it a hull with constant terms (the thesis
//! ship's Y'0, N'0) would be held with a steady heading error of delta_0 / Kp and drift sideways. Sign: a positive rudder turns to starboard
//! (README "Models and their sources"), so a heading to port of the reference (error > 0) orders starboard
//! rudder. The thesis gives no gains; the defaults Kp = 1 rad/rad and Kd = 20 s are a choice: at
//! the thesis ship's 2 m/s they keep the heading with a lightly damped swing, as the thesis's
//! Fig 4.12 shows ("it oscillates the trajectory trying to maintain the reference heading").

use crate::units::wrap_pi;

pub fn default_kp() -> f64 {
    1.0
}
pub fn default_kd_s() -> f64 {
    20.0
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HeadingKeeper {
    /// Reference heading, rad.
    pub heading: f64,
    pub kp: f64,
    /// Derivative gain, s.
    pub kd_s: f64,
    /// The neutral rudder angle the law acts about, rad.
    pub neutral: f64,
}

impl HeadingKeeper {
    /// The rudder order, rad, for heading `psi` and yaw rate `r`.
    pub fn rudder_order(&self, psi: f64, r: f64, max: f64) -> f64 {
        (self.neutral + self.kp * wrap_pi(self.heading - psi) - self.kd_s * r).clamp(-max, max)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn law_and_signs() {
        let k = HeadingKeeper {
            heading: 0.0,
            kp: 1.0,
            kd_s: 20.0,
            neutral: 0.0,
        };
        // Heading to port of the reference: starboard rudder; turning to starboard: less.
        assert!(k.rudder_order(-0.1, 0.0, 0.6) > 0.0);
        assert!((k.rudder_order(-0.1, 0.0, 0.6) - 0.1).abs() < 1e-15);
        assert!((k.rudder_order(0.0, 0.001, 0.6) + 0.02).abs() < 1e-15);
        assert_eq!(k.rudder_order(-2.0, 0.0, 0.6), 0.6);
        // Across north the error is the short way round.
        let n = HeadingKeeper { heading: 6.2, ..k };
        assert!(n.rudder_order(0.05, 0.0, 0.6) < 0.0);
        // On course, the neutral angle.
        let b = HeadingKeeper {
            neutral: -0.02,
            ..k
        };
        assert_eq!(b.rudder_order(0.0, 0.0, 0.6), -0.02);
    }
}
