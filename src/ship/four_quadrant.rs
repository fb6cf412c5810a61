//! Four-quadrant propeller thrust, thesis eqs 2.9-2.10 (a Sutulo-type fit in the hydrodynamic
//! pitch angle beta); canonical form and check values in README "Models and their sources".
//!
//!   uA = u (1 - wp),  vcp = 0.7 pi Dp n  (n signed, rev/s),  VB^2 = uA^2 + vcp^2
//!   cB = vcp / VB,  sB = uA / VB
//!   CT = CT0 + CcT cB + CsT sB          if cB >= 0.9336 (first quadrant, |beta| <= 21 deg)
//!      = CccT |cB| cB + CssT |sB| sB    otherwise
//!   T  = (rho/2) Ad CT VB^2,  Ad = pi Dp^2 / 4;   Xp = (1 - tp) T for T > 0, Xp = T for T <= 0
//!
//! Choice (README "Models and their sources", MED): the thrust deduction (1 - tp) applies to positive
//! thrust only; astern thrust acts on a hull without the suction a working propeller causes.
//! Not in the thesis: Dp, wp, tp and the design rpm; each ship file gives them.

use serde::{Deserialize, Serialize};

/// Coefficients of the fit; the defaults are the thesis's (eq 2.10).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Fit {
    pub ct0: f64,
    pub cct: f64,
    pub cst: f64,
    pub ccct: f64,
    pub csst: f64,
    /// cos(beta) at which the fit switches from the first-quadrant to the general branch.
    pub cb_switch: f64,
}

impl Fit {
    /// The thesis's coefficients (eq 2.10).
    pub const THESIS: Fit = Fit {
        ct0: -0.833,
        cct: 1.02,
        cst: -0.332,
        ccct: 0.099,
        csst: -0.671,
        cb_switch: 0.9336,
    };

    /// KT at J = 0 (bollard, first branch with cB = 1): CT0 + CcT times (pi/8) (0.7 pi)^2.
    pub const fn kt_bollard(&self) -> f64 {
        let c = 0.7 * std::f64::consts::PI;
        (self.ct0 + self.cct) * std::f64::consts::PI / 8.0 * c * c
    }
}

impl Default for Fit {
    fn default() -> Self {
        Self::THESIS
    }
}

impl Fit {
    /// Thrust coefficient CT and VB^2 for advance speed `ua` (m/s), rev/s `n` and diameter `dp`.
    #[inline(always)]
    pub fn ct(&self, ua: f64, n: f64, dp: f64) -> (f64, f64) {
        let vcp = 0.7 * std::f64::consts::PI * dp * n;
        let vb2 = ua * ua + vcp * vcp;
        if vb2 <= 0.0 {
            return (0.0, 0.0);
        }
        let inv_vb = vb2.sqrt() * (1.0 / vb2);
        let (cb, sb) = (vcp * inv_vb, ua * inv_vb);
        let ct = if cb >= self.cb_switch {
            self.ct0 + self.cct * cb + self.cst * sb
        } else {
            self.ccct * cb.abs() * cb + self.csst * sb.abs() * sb
        };
        (ct, vb2)
    }

    /// Open-water thrust, N (before thrust deduction).
    #[inline(always)]
    pub fn thrust(&self, rho: f64, ua: f64, n: f64, dp: f64) -> f64 {
        let (ct, vb2) = self.ct(ua, n, dp);
        0.5 * rho * (std::f64::consts::PI * dp * dp / 4.0) * ct * vb2
    }
}

/// Thrust deduction applied to positive thrust only.
#[inline]
pub fn effective_thrust(thrust: f64, thrust_deduction: f64) -> f64 {
    if thrust > 0.0 {
        (1.0 - thrust_deduction) * thrust
    } else {
        thrust
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// README "Models and their sources", first-quadrant table (Dp = 1 m, n = 1 rps).
    #[test]
    fn table_14_8_first_quadrant() {
        let f = Fit::default();
        for (j, beta_deg, ct_w, kt_w) in [
            (0.0, 0.0, 0.1870, 0.3551),
            (0.2, 5.20, 0.1527, 0.2925),
            (0.4, 10.31, 0.1111, 0.2180),
            (0.6, 15.26, 0.0636, 0.1299),
            (0.8, 19.99, 0.0120, 0.0259),
            (0.844, 21.00, 0.0003, 0.0007),
            (1.0, 24.45, -0.0329, -0.0755),
        ] {
            let (ct, _) = f.ct(j, 1.0, 1.0);
            let beta = j.atan2(0.7 * std::f64::consts::PI).to_degrees();
            let kt =
                ct * std::f64::consts::PI / 8.0 * (j * j + (0.7 * std::f64::consts::PI).powi(2));
            assert!((beta - beta_deg).abs() < 0.01, "beta {beta}");
            assert!((ct - ct_w).abs() < 1.5e-4, "J {j}: CT {ct} vs {ct_w}");
            assert!((kt - kt_w).abs() < 1.5e-4, "J {j}: KT {kt} vs {kt_w}");
        }
    }

    /// README "Models and their sources", other quadrants.
    #[test]
    fn table_14_8_other_quadrants() {
        let f = Fit::default();
        for (ua, n, want) in [
            (0.0, -1.0, -0.0990),
            (1.0, -1.0, -0.1970),
            (-1.0, 1.0, 0.1970),
            (-1.0, -1.0, 0.0329),
            (2.0, 1.0, -0.2496),
            (-0.3, 1.0, 0.2225),
        ] {
            let (ct, _) = f.ct(ua, n, 1.0);
            assert!((ct - want).abs() < 1.5e-4, "uA {ua} n {n}: {ct} vs {want}");
        }
    }

    /// The two branches meet at the switch (0.00031 and 0.00014).
    #[test]
    fn branches_meet_at_the_switch() {
        let f = Fit::default();
        let cb: f64 = 0.9336;
        let sb = (1.0 - cb * cb).sqrt();
        let lin = f.ct0 + f.cct * cb + f.cst * sb;
        let quad = f.ccct * cb * cb + f.csst * sb * sb;
        assert!((lin - 0.00031).abs() < 2e-5, "{lin}");
        assert!((quad - 0.00014).abs() < 2e-5, "{quad}");
    }

    /// The closed-form bollard KT equals the fit evaluated at J = 0 (14.8: 0.3551).
    #[test]
    fn bollard_kt() {
        let (ct, _) = Fit::THESIS.ct(0.0, 1.0, 1.0);
        let kt = ct * std::f64::consts::PI / 8.0 * (0.7 * std::f64::consts::PI).powi(2);
        assert!((Fit::THESIS.kt_bollard() - kt).abs() < 1e-15);
        assert!((kt - 0.3551).abs() < 1e-4);
    }

    #[test]
    fn no_flow_no_rotation_no_thrust() {
        assert_eq!(Fit::default().thrust(1025.0, 0.0, 0.0, 5.0), 0.0);
        assert_eq!(effective_thrust(-100.0, 0.2), -100.0);
        assert!((effective_thrust(100.0, 0.2) - 80.0).abs() < 1e-12);
    }
}
