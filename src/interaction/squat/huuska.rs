//! Huuska (1976) / Guliev (1971) bow squat with a blockage correction, README "Models and their sources".
//!
//!   S_b = 2.4 Vol / Lpp^2 * Fnh^2 / sqrt(1 - Fnh^2) * Ks
//!   Ks = 7.45 s1 + 0.76  if s1 > 0.03;   Ks = 1  if s1 <= 0.03 (unrestricted)
//!   s1 = S in a canal (the cross-section's blockage, passing ships included)
//!
//! Choice: open water is unrestricted (s1 = 0, Ks = 1), and the dredged-trench form s1 = S/K1
//! is not offered (K1 comes from Huuska's chart, not available here). Ks jumps from 1 to 0.98 at
//! s1 = 0.03 as the source has it. Sinkage and trim in Hooft's proportions, by the head.
//! Validity (Briggs et al. 2013): Cb 0.6-0.8, L/B 5.5-8.5, B/T 2.19-3.5, H/T 1.1-2.0,
//! S 0.06-0.3 (in a channel), Fnh <= 0.7.

use super::{BoxRange, Input, Quantity, Squat, blockage, icorels, range, split_max};
use crate::validity::ValidityPolicy;

const COMMON: [BoxRange; 5] = icorels::COMMON;
pub const BOX_OPEN: &[BoxRange] = &COMMON;
pub const BOX_CHANNEL: &[BoxRange] = &[
    COMMON[0],
    COMMON[1],
    COMMON[2],
    COMMON[3],
    COMMON[4],
    range(Quantity::Blockage, 0.06, 0.3),
];

/// Huuska's correction Ks for a blockage s1.
pub fn ks(s1: f64) -> f64 {
    if s1 > 0.03 { 7.45 * s1 + 0.76 } else { 1.0 }
}

pub fn squat(i: &Input, policy: ValidityPolicy) -> Squat {
    let k = ks(blockage(i, false));
    split_max(icorels::bow_squat_m(i, policy) * k, 1.0)
}

#[cfg(test)]
mod tests {
    use super::super::Section;
    use super::super::tests::thesis_ship;
    use super::*;

    /// README "Models and their sources": Huuska at 4 m/s for s1 = 0.02, 0.10 and 0.20.
    #[test]
    fn thesis_ship_14_7() {
        for (s1, kw, want) in [
            (0.02, 1.0, 0.539),
            (0.10, 1.505, 0.811),
            (0.20, 2.250, 1.212),
        ] {
            assert!((ks(s1) - kw).abs() < 1e-3);
            let mut i = thesis_ship(4.0);
            i.section = Section::Channel {
                area_m2: 26.0 * 8.7 / s1,
                top_width_m: 1.0,
            };
            let z = squat(&i, ValidityPolicy::Clamp).bow_m();
            assert!((z - want).abs() < 1.5e-3, "{s1}: {z}");
        }
        // Open water is unrestricted: Ks = 1, the ICORELS value.
        let z = squat(&thesis_ship(4.0), ValidityPolicy::Clamp).bow_m();
        assert!((z - 0.539).abs() < 1.5e-3);
    }
}
