//! MMG propeller (Yasukawa & Yoshimura 2015, eqs 9-11, 15-16):
//!   beta = atan2(-v, u),  beta_P = beta - x'P r'
//!   1 - wP = (1 - wP0) [1 + (1 - exp(-C1 |beta_P|)) (C2 - 1)],  C2 = C2+ (beta_P > 0) or C2-
//!   JP = u (1 - wP) / (n Dp),  KT = k0 + k1 JP + k2 JP^2,  XP = (1 - tP) rho n^2 Dp^4 KT
//! The open-water curve is measured in the first quadrant only (n > 0, u >= 0). Choice: in the
//! other quadrants the model falls back to the thesis's four-quadrant fit (eqs 2.9-2.10), scaled
//! by KT_mmg(0)/KT_fit(0) so that the two agree at bollard pull, and counts the evaluation as a
//! validity exceedance (`mmg_propeller_first_quadrant`). It is a generic fit, not KVLCC2 data.
//! There, as for the thesis's propeller, (1 - tP) applies to positive thrust only.
//! Choice: beta is measured from the direction of motion along the hull, atan2(-v, |u|), so that
//! it is the paper's ahead and stays within +-90 deg astern.

use super::motion::Motion;
use crate::ship::four_quadrant::{Fit, effective_thrust};

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Propeller {
    pub diameter: f64,
    pub thrust_deduction: f64,
    pub wake_fraction_straight: f64,
    pub kt: [f64; 3],
    pub xp_prime: f64,
    pub c1: f64,
    pub c2_plus: f64,
    pub c2_minus: f64,
}

/// What the rudder needs to know of the propeller.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Working {
    /// Surge force, N.
    pub x: f64,
    /// KT at the working point (0 outside the first quadrant).
    pub kt: f64,
    /// Advance speed u (1 - wP), m/s.
    pub ua: f64,
    /// True outside the measured first quadrant.
    pub outside: bool,
    /// Speed U, drift angle beta = atan2(-v, |u|) and r L at this state, for the rudder.
    pub big_u: f64,
    pub beta: f64,
    pub rl: f64,
}

impl Propeller {
    /// The working point at a state whose speed terms `m` are worked out (shared with the hull
    /// and the rudder).
    #[inline]
    pub fn working(&self, rho: f64, m: &Motion, n: f64) -> Working {
        let (u, big_u) = (m.u, m.big_u);
        // The drift angle from the direction of motion along the hull, ahead or astern, so that
        // it stays within +-90 deg (atan2(-v, u) is near +-180 deg going astern) and is
        // continuous through u = 0; ahead it is the paper's beta.
        let (beta, rp) = if m.moving() {
            ((-m.v).atan2(u.abs()), m.rl * m.inv_u)
        } else {
            (0.0, 0.0)
        };
        let beta_p = beta - self.xp_prime * rp;
        let c2 = if beta_p > 0.0 {
            self.c2_plus
        } else {
            self.c2_minus
        };
        let one_minus_w = (1.0 - self.wake_fraction_straight)
            * (1.0 + (1.0 - (-self.c1 * beta_p.abs()).exp()) * (c2 - 1.0));
        let ua = u * one_minus_w;
        let d = self.diameter;
        if n > 0.0 && u >= 0.0 {
            let j = ua / (n * d);
            let kt = self.kt[0] + j * (self.kt[1] + j * self.kt[2]);
            // The paper applies (1 - tP) to the open-water thrust whatever its sign.
            let thrust = rho * n * n * d.powi(4) * kt;
            Working {
                x: (1.0 - self.thrust_deduction) * thrust,
                kt,
                ua,
                outside: false,
                big_u,
                beta,
                rl: m.rl,
            }
        } else {
            // Scaled so that the fit's bollard KT equals the MMG curve's.
            let scale = self.kt[0] / Fit::THESIS.kt_bollard();
            let thrust = scale * Fit::THESIS.thrust(rho, ua, n, d);
            Working {
                x: effective_thrust(thrust, self.thrust_deduction),
                kt: 0.0,
                ua,
                outside: n != 0.0,
                big_u,
                beta,
                rl: m.rl,
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn kvlcc2() -> Propeller {
        Propeller {
            diameter: 9.86,
            thrust_deduction: 0.220,
            wake_fraction_straight: 0.40,
            kt: [0.2931, -0.2753, -0.1359],
            xp_prime: -0.48,
            c1: 2.0,
            c2_plus: 1.6,
            c2_minus: 1.1,
        }
    }

    #[test]
    fn straight_ahead_uses_wp0_and_kt_polynomial() {
        let p = kvlcc2();
        let w = p.working(1025.0, &Motion::new(7.97, 0.0, 0.0, 320.0), 1.5);
        let j = 7.97 * 0.6 / (1.5 * 9.86);
        let kt = 0.2931 - 0.2753 * j - 0.1359 * j * j;
        assert!((w.kt - kt).abs() < 1e-12);
        let want = 0.78 * 1025.0 * 1.5f64.powi(2) * 9.86f64.powi(4) * kt;
        assert!((w.x - want).abs() < 1e-6 * want);
        assert!(!w.outside);
    }

    #[test]
    fn fallback_matches_at_bollard_and_reverses_astern() {
        let p = kvlcc2();
        let ahead = p.working(1025.0, &Motion::new(0.0, 0.0, 0.0, 320.0), 1.0);
        let want = 0.78 * 1025.0 * 9.86f64.powi(4) * 0.2931;
        assert!((ahead.x - want).abs() < 1e-6 * want);
        let astern = p.working(1025.0, &Motion::new(0.0, 0.0, 0.0, 320.0), -1.0);
        assert!(astern.outside && astern.x < 0.0);
        // Bollard astern over ahead equals the fit's ratio -0.099/0.187 (README "Models and their sources"),
        // without thrust deduction astern.
        let ratio = astern.x / (ahead.x / 0.78);
        assert!((ratio - -0.0990 / 0.1870).abs() < 2e-3, "{ratio}");
    }

    #[test]
    fn wake_changes_with_drift_side() {
        let p = kvlcc2();
        let port = p.working(1025.0, &Motion::new(7.0, 1.0, 0.0, 320.0), 1.5);
        let stbd = p.working(1025.0, &Motion::new(7.0, -1.0, 0.0, 320.0), 1.5);
        // beta_P > 0 (v < 0) takes C2+ = 1.6: a larger 1 - wP than C2- = 1.1.
        assert!(stbd.ua > port.ua);
    }
}
