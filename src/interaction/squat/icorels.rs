//! ICORELS (1980) bow squat in unrestricted water, README "Models and their sources" (PIANC 1997, 2014).
//!
//!   S_b = 2.4 Vol / Lpp^2 * Fnh^2 / sqrt(1 - Fnh^2)     [m]
//!
//! It gives the bow squat only; sinkage and trim follow in Hooft's proportions, by the head
//! ([`super::split_max`]). Validity (Briggs et al. 2013; PIANC 2014): Cb 0.6-0.8, L/B 5.5-8.5,
//! B/T 2.19-3.5, H/T 1.1-2.0, unrestricted water (a channel's blockage is not in it), and
//! subcritical Fnh < 0.7.

use super::{BoxRange, Input, Quantity, Squat, range, split_max, tuck_f};
use crate::validity::ValidityPolicy;

pub const CS: f64 = 2.4;
/// The rows ICORELS shares with Huuska (the same tank series).
pub const COMMON: [BoxRange; 5] = [
    range(Quantity::BlockCoefficient, 0.6, 0.8),
    range(Quantity::LOverB, 5.5, 8.5),
    range(Quantity::BOverT, 2.19, 3.5),
    range(Quantity::HOverT, 1.1, 2.0),
    range(Quantity::Fnh, 0.0, 0.7),
];
pub const BOX: &[BoxRange] = &COMMON;
/// In a channel: unrestricted water only, so any blockage is outside the box.
pub const BOX_CHANNEL: &[BoxRange] = &[
    COMMON[0],
    COMMON[1],
    COMMON[2],
    COMMON[3],
    COMMON[4],
    range(Quantity::Blockage, 0.0, 0.0),
];

/// The bow squat S_b, m.
pub fn bow_squat_m(i: &Input, policy: ValidityPolicy) -> f64 {
    CS * i.volume_m3 / (i.lpp_m * i.lpp_m) * tuck_f(i, policy)
}

pub fn squat(i: &Input, policy: ValidityPolicy) -> Squat {
    split_max(bow_squat_m(i, policy), 1.0)
}

#[cfg(test)]
mod tests {
    use super::super::tests::thesis_ship;
    use super::*;

    /// README "Models and their sources", ICORELS column for the thesis ship.
    #[test]
    fn thesis_ship_14_7() {
        for (v, want) in [(2.0, 0.126), (4.0, 0.539), (6.0, 1.382)] {
            let s = squat(&thesis_ship(v), ValidityPolicy::Clamp);
            assert!((s.bow_m() - want).abs() < 1.5e-3, "{v}: {}", s.bow_m());
        }
    }
}
