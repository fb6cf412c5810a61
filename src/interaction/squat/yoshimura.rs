//! Yoshimura (1986) maximum squat, README "Models and their sources" (as quoted by PIANC 2014).
//!
//!   S_max = [ (0.7 + 1.5 T/H)(Cb B/Lpp) + 15 (T/H)(Cb B/Lpp)^3 ] Ve^2 / g     [m]
//!   Ve = V (unrestricted);  Ve = V / (1 - S) (restricted, canal)  [LOW on the Ve definition]
//!
//! Sinkage and trim in Hooft's proportions, by the head. Validity (Briggs et al. 2013, approx.):
//! Cb 0.55-0.8, L/B 3.7-6.0, H/T 1.2-1.5.

use super::{BoxRange, Input, Quantity, Squat, blockage, range, split_max};
use crate::units::G;

pub const BOX: &[BoxRange] = &[
    range(Quantity::BlockCoefficient, 0.55, 0.8),
    range(Quantity::LOverB, 3.7, 6.0),
    range(Quantity::HOverT, 1.2, 1.5),
];

pub fn squat(i: &Input) -> Squat {
    let th = i.draught_m / i.depth_m;
    let c = i.block_coefficient * i.beam_m / i.lpp_m;
    let s = blockage(i, false).min(0.99);
    let ve = i.speed_m_s.abs() / (1.0 - s);
    let z = ((0.7 + 1.5 * th) * c + 15.0 * th * c.powi(3)) * ve * ve / G;
    split_max(z, 1.0)
}

#[cfg(test)]
mod tests {
    use super::super::tests::thesis_ship;
    use super::*;

    /// README "Models and their sources": Yoshimura unrestricted, thesis ship.
    #[test]
    fn thesis_ship_14_7() {
        for (v, want) in [(2.0, 0.138), (4.0, 0.553)] {
            let z = squat(&thesis_ship(v)).max_m();
            assert!((z - want).abs() < 1.5e-3, "{v}: {z}");
        }
    }
}
