//! Eryuzlu, Cao & D'Agnolo (1994) bow squat for full forms, README "Models and their sources".
//!
//!   S_b = 0.298 (H^2/T) (V / sqrt(g T))^2.289 (H/T)^-2.972 Kb              [m]
//!   Kb  = 3.1 / sqrt(W/B) if W/B < 9.61, else 1 (unrestricted)
//!
//! Choice: W is the channel's width at the waterline; open water has Kb = 1. Sinkage and trim
//! in Hooft's proportions, by the head. Validity (Briggs et al. 2013): Cb >= 0.8, B/T 2.4-3.2
//! (approximately), H/T 1.08-2.78.

use super::{BoxRange, Input, Quantity, Section, Squat, range, split_max};
use crate::units::G;

pub const BOX: &[BoxRange] = &[
    range(Quantity::BlockCoefficient, 0.8, 1.0),
    range(Quantity::BOverT, 2.4, 3.2),
    range(Quantity::HOverT, 1.08, 2.78),
];

/// The channel-width factor Kb.
pub fn kb(i: &Input) -> f64 {
    match i.section {
        Section::Channel { top_width_m, .. } if top_width_m / i.beam_m < 9.61 => {
            3.1 / (top_width_m / i.beam_m).sqrt()
        }
        _ => 1.0,
    }
}

pub fn squat(i: &Input) -> Squat {
    let (h, t) = (i.depth_m, i.draught_m);
    let fnt = i.speed_m_s.abs() / (G * t).sqrt();
    let z = 0.298 * h * h / t * fnt.powf(2.289) * (h / t).powf(-2.972) * kb(i);
    split_max(z, 1.0)
}

#[cfg(test)]
mod tests {
    use super::super::tests::thesis_ship;
    use super::*;

    /// README "Models and their sources": Eryuzlu with Kb = 1, thesis ship.
    #[test]
    fn thesis_ship_14_7() {
        for (v, want) in [(2.0, 0.065), (4.0, 0.320)] {
            let z = squat(&thesis_ship(v)).bow_m();
            assert!((z - want).abs() < 1.5e-3, "{v}: {z}");
        }
    }

    #[test]
    fn narrow_channel_factor() {
        let mut i = thesis_ship(2.0);
        i.section = Section::Channel {
            area_m2: 4.0 * 26.0 * 10.44,
            top_width_m: 4.0 * 26.0,
        };
        assert!((kb(&i) - 3.1 / 2.0).abs() < 1e-12);
        i.section = Section::Channel {
            area_m2: 10.0 * 26.0 * 10.44,
            top_width_m: 10.0 * 26.0,
        };
        assert_eq!(kb(&i), 1.0);
    }
}
