//! Tuck (1966) / Tuck & Taylor (1970) slender-body squat with Hooft's (1974) coefficients,
//! README "Models and their sources" (thesis eqs 3.5-3.6, corrected).
//!
//!   Fnh = V / sqrt(g H),  f = Fnh^2 / sqrt(1 - Fnh^2)      (the seed prints 1 - sqrt(Fnh^2))
//!   S_m   = Cz Vol / Lpp^2 f            [m]    mean sinkage, Cz = 1.46
//!   theta = Ctheta Vol / Lpp^3 f        [rad]  trim by the head, Ctheta = 1.0
//!   S_max = S_m + 0.5 Lpp theta = 1.96 Vol / Lpp^2 f
//!
//! Erratum: the seed's theta has Vol/L^2, a length; the angle needs Vol/L^3 (both readings give
//! the same S_max). The formula ignores blockage (unrestricted water); the static depth H is
//! used, as the thesis does. Validity: subcritical, Fnh < 0.7 (README "Models and their sources"); under clamp
//! Fnh is held there, under extrapolate capped at [`super::FNH_CAP`].

use super::{BoxRange, Input, Quantity, Squat, range, tuck_f};
use crate::validity::ValidityPolicy;

pub const CZ: f64 = 1.46;
pub const CTHETA: f64 = 1.0;
pub const BOX: &[BoxRange] = &[range(Quantity::Fnh, 0.0, 0.7)];

pub fn squat(i: &Input, policy: ValidityPolicy) -> Squat {
    let f = tuck_f(i, policy);
    let vl2 = i.volume_m3 / (i.lpp_m * i.lpp_m);
    let theta = CTHETA * vl2 / i.lpp_m * f;
    Squat {
        sinkage_m: CZ * vl2 * f,
        // Bow down: T_aft - T_fwd = -L theta.
        trim_m: -i.lpp_m * theta,
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::thesis_ship;
    use super::*;

    /// README "Models and their sources", the Tuck/Hooft table for the thesis ship.
    #[test]
    fn thesis_ship_14_7() {
        for (v, sm, theta_deg, smax) in [
            (2.0, 0.077, 0.0251, 0.103),
            (4.0, 0.328, 0.1071, 0.440),
            (6.0, 0.841, 0.2750, 1.129),
        ] {
            let s = squat(&thesis_ship(v), ValidityPolicy::Clamp);
            assert!((s.sinkage_m - sm).abs() < 1.5e-3, "{v}: {}", s.sinkage_m);
            let theta = (-s.trim_m / 120.0).to_degrees();
            assert!((theta - theta_deg).abs() < 3e-4, "{v}: {theta}");
            assert!((s.bow_m() - smax).abs() < 1.5e-3, "{v}: {}", s.bow_m());
        }
    }

    /// The seed's 1/(1 - sqrt(Fnh^2)) differs from the canonical 1/sqrt(1 - Fnh^2).
    #[test]
    fn seed_speed_term_is_wrong() {
        let fnh: f64 = 0.593;
        let seed = fnh * fnh / (1.0 - fnh);
        let right = tuck_f(&thesis_ship(6.0), ValidityPolicy::Clamp);
        assert!((right - 0.4365).abs() < 1e-3 && (seed - right).abs() > 0.4);
    }

    /// Above Fnh 0.7 clamp holds the squat at its 0.7 value; extrapolate goes on growing.
    #[test]
    fn supercritical_side() {
        let fast = thesis_ship(0.9 * (9.81f64 * 10.44).sqrt());
        let edge = thesis_ship(0.7 * (9.81f64 * 10.44).sqrt());
        let c = squat(&fast, ValidityPolicy::Clamp).sinkage_m;
        assert!((c - squat(&edge, ValidityPolicy::Clamp).sinkage_m).abs() < 1e-12);
        let e = squat(&fast, ValidityPolicy::Extrapolate).sinkage_m;
        assert!(e > 2.0 * c && e.is_finite());
    }
}
