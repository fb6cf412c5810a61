//! Fixed-step integration of one vessel's rigid-body state.
//! RK4 is the default; explicit Euler reproduces the thesis (which used Euler at dt = 0.05 s
//! near banks and 0.5 s for ship-ship runs, README "Models and their sources").

use serde::{Deserialize, Serialize};

/// State vector [x, y, psi, u, v, r]: north, east (m), heading (rad), surge, sway (m/s), yaw
/// rate (rad/s).
pub type StateVec = [f64; 6];

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "snake_case")]
pub enum Integrator {
    #[default]
    Rk4,
    Euler,
}

#[inline]
fn axpy(x: &StateVec, k: &StateVec, h: f64) -> StateVec {
    let mut o = *x;
    for i in 0..6 {
        o[i] += h * k[i];
    }
    o
}

impl Integrator {
    /// One step of size `dt` of dx/dt = f(x).
    #[inline]
    pub fn step<F: FnMut(&StateVec) -> StateVec>(
        self,
        x: &StateVec,
        dt: f64,
        mut f: F,
    ) -> StateVec {
        match self {
            Integrator::Euler => axpy(x, &f(x), dt),
            Integrator::Rk4 => {
                let k1 = f(x);
                let k2 = f(&axpy(x, &k1, 0.5 * dt));
                let k3 = f(&axpy(x, &k2, 0.5 * dt));
                let k4 = f(&axpy(x, &k3, dt));
                let mut o = *x;
                for i in 0..6 {
                    o[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
                }
                o
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// dx/dt = -x: RK4 is fourth order, Euler first order.
    #[test]
    fn orders_of_accuracy() {
        let f = |x: &StateVec| {
            let mut d = [0.0; 6];
            d[0] = -x[0];
            d
        };
        let err = |m: Integrator, dt: f64| {
            let mut x = [1.0, 0.0, 0.0, 0.0, 0.0, 0.0];
            let n = (1.0 / dt).round() as usize;
            for _ in 0..n {
                x = m.step(&x, dt, f);
            }
            (x[0] - (-1.0f64).exp()).abs()
        };
        let r4 = err(Integrator::Rk4, 0.1) / err(Integrator::Rk4, 0.05);
        let r1 = err(Integrator::Euler, 0.1) / err(Integrator::Euler, 0.05);
        assert!((r4 - 16.0).abs() < 1.0, "{r4}");
        assert!((r1 - 2.0).abs() < 0.1, "{r1}");
    }
}
