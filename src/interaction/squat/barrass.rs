//! Barrass squat, README "Models and their sources" (thesis eqs 3.1-3.2, corrected: speed in KNOTS inside
//! the formula, no 0.514 factor; eq 3.1 as printed mixes B1's constant with B2's exponent).
//!
//!   (B1) Barrass 1979, PIANC:  delta_max = Cb S2^(2/3) Vk^2.08 / 30,   S2 = S / (1 - S)
//!   (B2) Barrass & Derrett:    delta_max = Cb S^0.81 Vk^2.08 / 20
//!   (B3) Barrass 2004:         delta_max = K Cb Vk^2 / 100,  K = 5.74 S^0.76 clipped to [1, 2]
//!   open water: S = B T / (FB H),  FB = [7.7 + 20 (1 - Cb)^2] B  (width of influence)
//!
//! Source: Barrass (1979), Int. Shipbuilding Progress 26; Barrass & Derrett, Ship Stability for
//! Masters and Mates; Barrass (2004), Ship Design and Performance for Masters and Mates; PIANC.
//! Output: the maximum squat delta_max, m, at the bow for Cb > 0.7, the stern for Cb < 0.7, level
//! at 0.7; split into sinkage and trim in Hooft's proportions with the trim share tapered over
//! [`TRIM_TAPER_CB`] around Cb = 0.7 (a choice: Barrass gives only the end).
//! Validity box (README "Models and their sources" table): Cb 0.5-0.85; H/T 1.1-1.4 for the open-water
//! form; S 0.100-0.265 in a channel.
//! B3 deeper than the open-water box: once K is clipped to 1 the formula has no depth
//! dependence, so it would give the same squat at H/T = 100 as at 1.4. Choice, under `Clamp`:
//! deeper than H/T = 1.4, the squat is Barrass's at the box edge scaled by Tuck's (1966) depth
//! dependence at the same speed, S ~ Fnh^2 / sqrt(1 - Fnh^2) (README "Models and their sources"), which falls
//! like 1/H and reaches 0 in deep water ([`deep_side_scale`]). Under `Extrapolate` the formula
//! is used as it stands. B1 and B2 keep their own depth dependence through S.
//! Speed through the water below zero (going astern) squats like ahead: Vk = |V|.

use super::{
    BoxRange, FNH_SUBCRITICAL, Input, Quantity, Section, Squat, blockage, range, split_max,
};
use crate::units::{G, ms_to_kn};
use crate::validity::ValidityPolicy;

/// Validity box of the open-water form.
pub const BOX_OPEN: &[BoxRange] = &[
    range(Quantity::BlockCoefficient, 0.5, 0.85),
    range(Quantity::HOverT, 1.1, 1.4),
];
/// Validity box in a channel: the blockage range of Barrass's tests.
pub const BOX_CHANNEL: &[BoxRange] = &[
    range(Quantity::BlockCoefficient, 0.5, 0.85),
    range(Quantity::Blockage, 0.100, 0.265),
];
/// The upper edge of the open-water depth box, H/T.
pub const H_OVER_T_MAX: f64 = 1.4;
/// Choice: the trim share goes linearly from stern-down to bow-down over Cb 0.70 -/+ this, so
/// the squat's location does not jump at Barrass's level-sinkage Cb = 0.70.
pub const TRIM_TAPER_CB: f64 = 0.05;

/// Barrass's width of influence in open water, FB = [7.7 + 20 (1 - Cb)^2] B, m.
pub fn width_of_influence_m(block_coefficient: f64, beam_m: f64) -> f64 {
    (7.7 + 20.0 * (1.0 - block_coefficient).powi(2)) * beam_m
}

/// The largest blockage factor K.
pub const K_MAX: f64 = 2.0;

/// Barrass's blockage factor K = 5.74 S^0.76, clipped to 1 <= K <= [`K_MAX`].
pub fn k_factor(blockage: f64) -> f64 {
    (5.74 * blockage.powf(0.76)).clamp(1.0, K_MAX)
}

/// B3 with a given blockage S: (delta_max m, K).
pub fn b3(block_coefficient: f64, blockage: f64, speed_m_s: f64) -> (f64, f64) {
    let k = k_factor(blockage);
    let vk = ms_to_kn(speed_m_s.abs());
    (k * block_coefficient * vk * vk * 0.01, k)
}

/// Where Barrass puts the maximum: +1 bow, -1 stern, tapered around Cb = 0.70.
pub fn bow_share(block_coefficient: f64) -> f64 {
    ((block_coefficient - 0.70) / TRIM_TAPER_CB).clamp(-1.0, 1.0)
}

/// (B1) Barrass 1979, PIANC form.
pub fn b1(i: &Input) -> Squat {
    // S/(1 - S) is meaningless at S >= 1 (a blocked channel): held at S = 0.99.
    let s = blockage(i, true).min(0.99);
    let vk = ms_to_kn(i.speed_m_s.abs());
    let z = i.block_coefficient * (s / (1.0 - s)).powf(2.0 / 3.0) * vk.powf(2.08) / 30.0;
    split_max(z, bow_share(i.block_coefficient))
}

/// (B2) Barrass & Derrett.
pub fn b2(i: &Input) -> Squat {
    let s = blockage(i, true);
    let vk = ms_to_kn(i.speed_m_s.abs());
    let z = i.block_coefficient * s.powf(0.81) * vk.powf(2.08) / 20.0;
    split_max(z, bow_share(i.block_coefficient))
}

/// (B3) Barrass 2004, with the deep-side scaling under clamp in open water (in a channel the
/// depth enters through S).
pub fn b3_squat(i: &Input, policy: ValidityPolicy) -> Squat {
    let (mut z, _) = b3(i.block_coefficient, blockage(i, true), i.speed_m_s);
    if policy == ValidityPolicy::Clamp && i.section == Section::Open {
        z *= deep_side_scale(i.speed_m_s, i.depth_m, i.draught_m);
    }
    split_max(z, bow_share(i.block_coefficient))
}

/// Tuck's depth dependence of sinkage, S(H) / S(H_box) at the same speed, for water deeper than
/// the box's H/T = 1.4; 1 inside it. With Fnh^2 = V^2/(g H), each held at most at
/// [`FNH_SUBCRITICAL`]^2 (so that the ratio stays continuous in speed where the flow at the box
/// edge nears critical), and f = Fnh^2/sqrt(1 - Fnh^2). At rest, the leading order H_box/H.
#[inline]
pub fn deep_side_scale(speed_m_s: f64, depth_m: f64, draught_m: f64) -> f64 {
    let edge = H_OVER_T_MAX * draught_m;
    if depth_m <= edge {
        return 1.0;
    }
    if !depth_m.is_finite() {
        return 0.0;
    }
    let v2 = speed_m_s * speed_m_s;
    let f = |h: f64| {
        let f2 = (v2 / (G * h)).min(FNH_SUBCRITICAL * FNH_SUBCRITICAL);
        f2 / (1.0 - f2).sqrt()
    };
    let b = f(edge);
    if b > 0.0 {
        f(depth_m) / b
    } else {
        edge / depth_m
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::thesis_ship;
    use super::super::{Formula, Section, evaluate, outside};
    use super::*;
    use crate::units::kn_to_ms;

    /// A hull with a given Cb and blockage S in a channel narrower than the width of influence
    /// (deep enough that FB H is above the channel's area).
    fn in_channel(cb: f64, s: f64, vk: f64) -> Input {
        let mut i = thesis_ship(kn_to_ms(vk));
        i.block_coefficient = cb;
        i.depth_m = 100.0;
        i.section = Section::Channel {
            area_m2: i.beam_m * i.draught_m / s,
            top_width_m: 1.0,
        };
        i
    }

    /// README "Models and their sources", the Barrass table: B1, B2 and B3 (with K).
    #[test]
    fn barrass_table_14_7() {
        for (cb, s, vk, w1, w2, w3, kw) in [
            (0.70, 0.100, 8.0, 0.408, 0.410, 0.448, 1.00),
            (0.70, 0.265, 8.0, 0.893, 0.902, 0.896, 2.00),
            (0.70, 0.200, 10.0, 1.113, 1.143, 1.182, 1.689),
            (0.85, 0.100, 10.0, 0.787, 0.791, 0.850, 1.00),
            (0.85, 0.250, 10.0, 1.638, 1.662, 1.700, 2.00),
            (0.80, 0.150, 12.0, 1.474, 1.511, 1.564, 1.358),
        ] {
            let i = in_channel(cb, s, vk);
            let got = [b1(&i).max_m(), b2(&i).max_m()];
            assert!((got[0] - w1).abs() < 1.5e-3, "B1 {cb} {s} {vk}: {}", got[0]);
            assert!((got[1] - w2).abs() < 1.5e-3, "B2 {cb} {s} {vk}: {}", got[1]);
            let (z, k) = b3(cb, s, kn_to_ms(vk));
            assert!((z - w3).abs() < 1.5e-3, "B3 {cb} {s} {vk}: {z} vs {w3}");
            assert!((k - kw).abs() < 1.5e-3, "K {k} vs {kw}");
            let z3 = b3_squat(&i, ValidityPolicy::Extrapolate).max_m();
            assert!((z3 - w3).abs() < 1.5e-3);
        }
    }

    /// README "Models and their sources": width of influence, and the thesis ship in open water.
    #[test]
    fn thesis_ship_open_water() {
        for (cb, want) in [(0.6, 10.90), (0.7, 9.50), (0.8, 8.50), (0.85, 8.15)] {
            assert!((width_of_influence_m(cb, 1.0) - want).abs() < 6e-3);
        }
        for (vk, w2, w1, w3) in [
            (4.0, 0.087, 0.088, 0.112),
            (8.0, 0.368, 0.370, 0.448),
            (10.0, 0.586, 0.589, 0.700),
            (12.0, 0.856, 0.860, 1.008),
        ] {
            let i = thesis_ship(kn_to_ms(vk));
            for (f, want) in [
                (Formula::Barrass1979, w1),
                (Formula::BarrassDerrett, w2),
                (Formula::Barrass2004, w3),
            ] {
                let z = evaluate(f, &i, ValidityPolicy::Clamp).0.max_m();
                assert!((z - want).abs() < 1.5e-3, "{} {vk} kn: {z}", f.name());
            }
        }
    }

    /// The seed's eq 3.1 (0.514 V inside) gives 0.075 m for the first row instead of 0.41 m:
    /// speed must enter in knots, with B1's or B2's own constant and exponent.
    #[test]
    fn seed_eq_3_1_units_are_wrong() {
        let seed = 0.7 / 30.0 * (0.1f64 / 0.9).powf(0.81) * (0.514f64 * 8.0).powf(2.08);
        assert!((seed - 0.075).abs() < 2e-3, "{seed}");
        let right = b1(&in_channel(0.7, 0.1, 8.0)).max_m();
        assert!((right - 0.41).abs() < 5e-3, "{right}");
        assert!(right > 5.0 * seed);
    }

    /// Barrass's location rule: bow for Cb > 0.7, stern for Cb < 0.7, level at 0.7.
    #[test]
    fn maximum_at_the_bow_for_full_forms() {
        let at = |cb: f64| b3_squat(&in_channel(cb, 0.2, 10.0), ValidityPolicy::Extrapolate);
        let full = at(0.80);
        assert!(full.trim_m < 0.0 && (full.bow_m() - full.max_m()).abs() < 1e-12);
        let fine = at(0.60);
        assert!(fine.trim_m > 0.0 && (fine.stern_m() - fine.max_m()).abs() < 1e-12);
        let level = at(0.70);
        assert!(level.trim_m.abs() < 1e-12);
        assert!((level.sinkage_m - level.max_m()).abs() < 1e-12);
    }

    /// Deeper than the box the squat falls with depth and tends to 0 (clamp), continuously at
    /// the box edge; inside the box the policy makes no difference.
    #[test]
    fn squat_falls_off_beyond_the_box() {
        let sq = |ht: f64, p: ValidityPolicy| {
            let mut i = thesis_ship(7.7);
            i.block_coefficient = 0.584;
            i.beam_m = 23.17;
            i.draught_m = 7.64;
            i.depth_m = 7.64 * ht;
            b3_squat(&i, p).max_m()
        };
        let edge = sq(1.4, ValidityPolicy::Clamp);
        assert_eq!(edge, sq(1.4, ValidityPolicy::Extrapolate));
        assert!((sq(1.4000001, ValidityPolicy::Clamp) - edge).abs() < 1e-5);
        // (At 7.7 m/s the Fnh at H/T 1.4 and 1.6 is above 0.7, where the scale is held at 1.)
        let mut last = edge;
        for ht in [1.6, 2.0, 4.0, 10.0, 100.0] {
            let z = sq(ht, ValidityPolicy::Clamp);
            assert!(z < last || (ht < 1.7 && z == last), "H/T {ht}: {z}");
            last = z;
        }
        // Far from the box it falls like 1/H: 10 times deeper, about 10 times less.
        let ratio = sq(10.0, ValidityPolicy::Clamp) / sq(100.0, ValidityPolicy::Clamp);
        assert!((ratio - 10.0).abs() < 0.5, "{ratio}");
        assert_eq!(sq(100.0, ValidityPolicy::Extrapolate), edge);
    }

    /// The deep-side scale is continuous in speed, also where the edge flow nears critical
    /// (T = 3 m, H = 6 m: the edge Fnh passes 0.7 near 5.7 m/s).
    #[test]
    fn deep_side_scale_is_continuous_in_speed() {
        let mut last = deep_side_scale(0.5, 6.0, 3.0);
        let mut v = 0.5;
        while v < 9.0 {
            v += 0.01;
            let s = deep_side_scale(v, 6.0, 3.0);
            assert!(
                s > 0.0 && s <= 1.0 && (s - last).abs() < 0.01,
                "{v}: {s} after {last}"
            );
            last = s;
        }
    }

    /// In a channel the clamp does not touch B3: the depth is in the blockage.
    #[test]
    fn channel_b3_is_not_scaled() {
        let mut i = in_channel(0.7, 0.13, 8.0);
        i.depth_m = 17.4;
        let c = b3_squat(&i, ValidityPolicy::Clamp);
        assert_eq!(c, b3_squat(&i, ValidityPolicy::Extrapolate));
    }

    #[test]
    fn box_flags() {
        let mut i = thesis_ship(3.0);
        assert!(outside(Formula::Barrass2004, &i).is_empty());
        i.depth_m = 8.7 * 2.0;
        let o = outside(Formula::Barrass2004, &i);
        assert_eq!(o.names().collect::<Vec<_>>(), ["h_over_t"]);
        let c = in_channel(0.9, 0.05, 8.0);
        let o = outside(Formula::BarrassDerrett, &c);
        assert_eq!(
            o.names().collect::<Vec<_>>(),
            ["block_coefficient", "blockage"]
        );
    }
}
