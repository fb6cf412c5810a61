//! MMG hull forces (Yasukawa & Yoshimura 2015, eq 8):
//!   X'H = -R'0 + X'vv v'^2 + X'vr v' r' + X'rr r'^2 + X'vvvv v'^4
//!   Y'H = Y'v v' + Y'r r' + Y'vvv v'^3 + Y'vvr v'^2 r' + Y'vrr v' r'^2 + Y'rrr r'^3
//!   N'H = N'v v' + N'r r' + N'vvv v'^3 + N'vvr v'^2 r' + N'vrr v' r'^2 + N'rrr r'^3
//!   XH, YH = (rho/2) L d U^2 X'H, Y'H;  NH = (rho/2) L^2 d U^2 N'H;  v' = v/U, r' = r L/U.
//! Choice: going astern (u < 0) the resistance term reverses, -R'0 sign(u); the paper covers
//! ahead motion only. Shallow water: the Kijima factors multiply the sway and yaw derivatives
//! and the surge factor multiplies R'0, once per step.

use crate::ship::polynomial::StepCoefficients;
use crate::ship::shallow::kijima::Factors;
use crate::ship::spec::MmgSpec;

/// Order of the per-step sway and yaw coefficient slots (the (v, r) exponents of each).
pub const SWAY_YAW_TERMS: [(u8, u8); 6] = [(1, 0), (0, 1), (3, 0), (2, 1), (1, 2), (0, 3)];

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hull {
    pub spec: MmgSpec,
}

impl Hull {
    pub fn new_step_coefficients(&self) -> StepCoefficients {
        let mut c = StepCoefficients {
            x: vec![0.0; 4],
            y: vec![0.0; 6],
            n: vec![0.0; 6],
            resistance: 0.0,
            folded: Default::default(),
            rudder_sin_cos: (0.0, 1.0),
            generation: 0,
            folded_for: None,
            u_prime_range: (f64::NEG_INFINITY, f64::INFINITY),
            reference_speed: 0.0,
        };
        self.update(&Factors::DEEP, 1.0, &mut c);
        c
    }

    fn deep_sway_yaw(&self) -> ([f64; 6], [f64; 6]) {
        let s = &self.spec;
        (
            [s.yv, s.yr, s.yvvv, s.yvvr, s.yvrr, s.yrrr],
            [s.nv, s.nr, s.nvvv, s.nvvr, s.nvrr, s.nrrr],
        )
    }

    /// Once per step. No allocation.
    pub fn update(&self, f: &Factors, surge_factor: f64, out: &mut StepCoefficients) {
        let s = &self.spec;
        let (y, n) = self.deep_sway_yaw();
        // The slots of Factors::slots are in SWAY_YAW_TERMS order: Y in 0..6, N in 6..12.
        let slots = f.slots();
        for i in 0..SWAY_YAW_TERMS.len() {
            out.y[i] = y[i] * slots[i];
            out.n[i] = n[i] * slots[6 + i];
        }
        out.x.copy_from_slice(&[s.xvv, s.xvr, s.xrr, s.xvvvv]);
        out.resistance = s.r0 * surge_factor;
    }

    /// Hull forces, N and N m. `q` = (rho/2) L d.
    #[inline]
    pub fn forces(&self, c: &StepCoefficients, q: f64, l: f64, u: f64, v: f64, r: f64) -> [f64; 3] {
        let uu = u * u + v * v;
        if uu <= 1e-12 {
            return [0.0; 3];
        }
        let big_u = uu.sqrt();
        let vp = v / big_u;
        let rp = r * l / big_u;
        let (v2, r2) = (vp * vp, rp * rp);
        let sign_u = if u > 0.0 {
            1.0
        } else if u < 0.0 {
            -1.0
        } else {
            0.0
        };
        let x = -c.resistance * sign_u
            + c.x[0] * v2
            + c.x[1] * vp * rp
            + c.x[2] * r2
            + c.x[3] * v2 * v2;
        let mono = [vp, rp, v2 * vp, v2 * rp, vp * r2, r2 * rp];
        let mut y = 0.0;
        let mut n = 0.0;
        for ((cy, cn), m) in c.y.iter().zip(&c.n).zip(mono) {
            y += cy * m;
            n += cn * m;
        }
        let qf = q * uu;
        [x * qf, y * qf, n * qf * l]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `update` reads the Kijima factors by position: SWAY_YAW_TERMS must follow the slot order.
    #[test]
    fn sway_yaw_terms_follow_the_kijima_slots() {
        for (i, (nv, nr)) in SWAY_YAW_TERMS.iter().enumerate() {
            assert_eq!(Factors::slot('Y', *nv, *nr), i);
            assert_eq!(Factors::slot('N', *nv, *nr), 6 + i);
        }
    }
}
