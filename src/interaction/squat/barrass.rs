//! Barrass squat, the 2004 simplified form (B3), formulas.md section 10.1 (thesis eqs 3.1-3.2,
//! corrected: speed in KNOTS inside the formula, no 0.514 factor).
//!
//!   delta_max = K Cb Vk^2 / 100,   K = 5.74 S^0.76 clipped to 1 <= K <= 2     [m]
//!   open water: S = B T / (FB H),  FB = [7.7 + 20 (1 - Cb)^2] B  (width of influence)
//!
//! Source: Barrass (2004), Ship Design and Performance for Masters and Mates; PIANC (2014).
//! Output: the maximum squat delta_max, m (at the bow for Cb > 0.7, the stern for Cb < 0.7).
//! Validity box (formulas.md section 10.3 table): Cb 0.5-0.85 and, for the open-water form,
//! H/T 1.1-1.4. Once K is clipped to 1 the formula has no depth dependence, so it would give the
//! same squat at H/T = 100 as at 1.4, and none at all in deep water. Choice, under `Clamp`:
//! deeper than the box, the squat is Barrass's at the box edge (H/T = 1.4) scaled by Tuck's
//! (1966) depth dependence at the same speed, S ~ Fnh^2 / sqrt(1 - Fnh^2) (formulas.md 10.2),
//! which falls like 1/H and reaches 0 in deep water ([`deep_side_scale`]). Under `Extrapolate`
//! the formula is used as it stands. The use outside the box is counted either way.
//! Speed through the water below zero (going astern) squats like ahead: Vk = |V|.
//!
//! The full squat family (B1, B2, Tuck/Hooft, ICORELS, ...) comes with `interaction::squat` in a
//! later issue; this is the open-water term the vessel model needs for Teff = T + sinkage.

use crate::units::{G, ms_to_kn};
use crate::validity::{Range, ValidityPolicy};

pub const CB_BOX: Range = Range::new("block_coefficient", 0.5, 0.85);
pub const H_OVER_T_BOX: Range = Range::new("h_over_t", 1.1, 1.4);

#[derive(Debug, Clone, Copy)]
pub struct Input {
    pub speed_m_s: f64,
    pub block_coefficient: f64,
    pub beam_m: f64,
    pub draught_m: f64,
    pub depth_m: f64,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Output {
    /// Maximum squat, m.
    pub max_squat_m: f64,
    /// The blockage factor K after clipping.
    pub k: f64,
    pub outside_cb: bool,
    pub outside_depth: bool,
}

/// Barrass's width of influence in open water, FB = [7.7 + 20 (1 - Cb)^2] B, m.
pub fn width_of_influence_m(block_coefficient: f64, beam_m: f64) -> f64 {
    (7.7 + 20.0 * (1.0 - block_coefficient).powi(2)) * beam_m
}

/// Barrass's blockage factor K = 5.74 S^0.76, clipped to 1 <= K <= 2.
pub fn k_factor(blockage: f64) -> f64 {
    (5.74 * blockage.powf(0.76)).clamp(1.0, 2.0)
}

/// B3 with a given blockage S.
pub fn b3(block_coefficient: f64, blockage: f64, speed_m_s: f64) -> (f64, f64) {
    let k = k_factor(blockage);
    (squat_m(k, block_coefficient, speed_m_s, 0.0), k)
}

/// Open-water squat: the blockage comes from the width of influence. Deep water: no squat.
pub fn open_water(i: &Input, policy: ValidityPolicy) -> Output {
    let mut o = open_water_box(i.block_coefficient, i.beam_m, i.draught_m, i.depth_m);
    o.max_squat_m = squat_at(&o, i, policy);
    o
}

/// The squat for a speed, given the depth-only part `b` from [`open_water_box`].
#[inline]
pub fn squat_at(b: &Output, i: &Input, policy: ValidityPolicy) -> f64 {
    let z = squat_m(b.k, i.block_coefficient, i.speed_m_s, i.depth_m);
    match policy {
        ValidityPolicy::Clamp => z * deep_side_scale(i.speed_m_s, i.depth_m, i.draught_m),
        ValidityPolicy::Extrapolate => z,
    }
}

/// Tuck's depth dependence of sinkage, S(H) / S(H_box) at the same speed, for water deeper than
/// the box's H/T = 1.4; 1 inside it. With Fnh^2 = V^2/(g H) and f = Fnh^2/sqrt(1 - Fnh^2); where
/// the flow at the box edge would be supercritical, the leading order H_box/H.
#[inline]
pub fn deep_side_scale(speed_m_s: f64, depth_m: f64, draught_m: f64) -> f64 {
    let edge = H_OVER_T_BOX.hi * draught_m;
    if depth_m <= edge {
        return 1.0;
    }
    if !depth_m.is_finite() {
        return 0.0;
    }
    let v2 = speed_m_s * speed_m_s;
    let f = |h: f64| {
        let f2 = v2 / (G * h);
        (f2 < 1.0).then(|| f2 / (1.0 - f2).sqrt())
    };
    match (f(depth_m), f(edge)) {
        (Some(a), Some(b)) if b > 0.0 => a / b,
        _ => edge / depth_m,
    }
}

/// The speed-independent part of [`open_water`]: K and the box flags, which depend on the
/// depth only (a vessel evaluates them when its depth changes). `max_squat_m` is left 0.
pub fn open_water_box(block_coefficient: f64, beam_m: f64, draught_m: f64, depth_m: f64) -> Output {
    if !depth_m.is_finite() {
        return Output {
            max_squat_m: 0.0,
            k: 1.0,
            outside_cb: false,
            outside_depth: false,
        };
    }
    let s = open_water_blockage(block_coefficient, beam_m, draught_m, depth_m);
    Output {
        max_squat_m: 0.0,
        k: k_factor(s),
        outside_cb: !CB_BOX.contains(block_coefficient),
        outside_depth: !H_OVER_T_BOX.contains(depth_m / draught_m),
    }
}

/// delta_max = K Cb Vk^2 / 100 for a known K; zero in deep water.
#[inline]
pub fn squat_m(k: f64, block_coefficient: f64, speed_m_s: f64, depth_m: f64) -> f64 {
    if !depth_m.is_finite() {
        return 0.0;
    }
    let vk = ms_to_kn(speed_m_s.abs());
    k * block_coefficient * vk * vk * 0.01
}

/// S = B T / (FB H).
pub fn open_water_blockage(
    block_coefficient: f64,
    beam_m: f64,
    draught_m: f64,
    depth_m: f64,
) -> f64 {
    beam_m * draught_m / (width_of_influence_m(block_coefficient, beam_m) * depth_m)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::units::kn_to_ms;

    /// formulas.md section 14.7, B3 column of the Barrass table.
    #[test]
    fn b3_table_14_7() {
        for (cb, s, vk, want, kw) in [
            (0.70, 0.100, 8.0, 0.448, 1.00),
            (0.70, 0.265, 8.0, 0.896, 2.00),
            (0.70, 0.200, 10.0, 1.182, 1.689),
            (0.85, 0.100, 10.0, 0.850, 1.00),
            (0.85, 0.250, 10.0, 1.700, 2.00),
            (0.80, 0.150, 12.0, 1.564, 1.358),
        ] {
            let (z, k) = b3(cb, s, kn_to_ms(vk));
            assert!((z - want).abs() < 1.5e-3, "{cb} {s} {vk}: {z} vs {want}");
            assert!((k - kw).abs() < 1.5e-3, "K {k} vs {kw}");
        }
    }

    /// formulas.md section 14.7: width of influence, and the thesis ship in open water.
    #[test]
    fn thesis_ship_open_water() {
        for (cb, want) in [(0.6, 10.90), (0.7, 9.50), (0.8, 8.50), (0.85, 8.15)] {
            assert!((width_of_influence_m(cb, 1.0) - want).abs() < 6e-3);
        }
        let s = open_water_blockage(0.7, 26.0, 8.7, 10.44);
        assert!((s - 0.0877).abs() < 1e-4, "{s}");
        for (vk, want) in [(4.0, 0.112), (8.0, 0.448), (10.0, 0.700), (12.0, 1.008)] {
            let o = open_water(
                &Input {
                    speed_m_s: kn_to_ms(vk),
                    block_coefficient: 0.7,
                    beam_m: 26.0,
                    draught_m: 8.7,
                    depth_m: 10.44,
                },
                ValidityPolicy::Clamp,
            );
            assert!((o.max_squat_m - want).abs() < 1.5e-3, "{vk} kn");
            assert_eq!(o.k, 1.0);
        }
    }

    /// The seed's eq 3.1 (0.514 V inside) gives 0.075 m for the first row instead of 0.41 m:
    /// speed must enter in knots.
    #[test]
    fn seed_eq_3_1_units_are_wrong() {
        let seed = 0.7 / 30.0 * (0.1f64 / 0.9).powf(0.81) * (0.514f64 * 8.0).powf(2.08);
        assert!((seed - 0.075).abs() < 2e-3, "{seed}");
        let (z, _) = b3(0.7, 0.1, kn_to_ms(8.0));
        assert!(z > 5.0 * seed);
    }

    /// Deeper than the box the squat falls with depth and tends to 0 (clamp), continuously at
    /// the box edge; inside the box the policy makes no difference.
    #[test]
    fn squat_falls_off_beyond_the_box() {
        let sq = |ht: f64, p: ValidityPolicy| {
            open_water(
                &Input {
                    speed_m_s: 7.7,
                    block_coefficient: 0.584,
                    beam_m: 23.17,
                    draught_m: 7.64,
                    depth_m: 7.64 * ht,
                },
                p,
            )
            .max_squat_m
        };
        let edge = sq(1.4, ValidityPolicy::Clamp);
        assert_eq!(edge, sq(1.4, ValidityPolicy::Extrapolate));
        assert!((sq(1.4000001, ValidityPolicy::Clamp) - edge).abs() < 1e-5);
        let mut last = edge;
        for ht in [1.6, 2.0, 4.0, 10.0, 100.0] {
            let z = sq(ht, ValidityPolicy::Clamp);
            assert!(z < last, "H/T {ht}: {z}");
            last = z;
        }
        // Far from the box it falls like 1/H: 10 times deeper, about 10 times less.
        let ratio = sq(10.0, ValidityPolicy::Clamp) / sq(100.0, ValidityPolicy::Clamp);
        assert!((ratio - 10.0).abs() < 0.5, "{ratio}");
        assert_eq!(sq(100.0, ValidityPolicy::Extrapolate), edge);
    }

    #[test]
    fn zero_speed_and_deep_water_give_no_squat() {
        let mut i = Input {
            speed_m_s: 0.0,
            block_coefficient: 0.7,
            beam_m: 26.0,
            draught_m: 8.7,
            depth_m: 10.44,
        };
        assert_eq!(open_water(&i, ValidityPolicy::Clamp).max_squat_m, 0.0);
        i.speed_m_s = 5.0;
        i.depth_m = f64::INFINITY;
        assert_eq!(open_water(&i, ValidityPolicy::Clamp).max_squat_m, 0.0);
    }
}
