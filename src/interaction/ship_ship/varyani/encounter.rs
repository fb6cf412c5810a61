//! Varyani et al. (2002) encounter (head-on passing), README "Models and their sources" (thesis eqs
//! 3.17-3.18, Tables 3.1-3.2). One formula for both ships (choice C2), each from its own side.
//!
//!   CY = -0.47 cos(0.86 pi xi') exp(-0.95 xi'^2) (1 - 0.18 xi') Pi
//!   CN = +0.15 cos(0.86 pi xi') exp(-0.95 xi'^2) (1 - 0.18 xi') (xi' + Delta) A(xi') Pi
//!   Pi = [(H/T)/1.5]^-2.25 [2 Sp/L]^-1.25 [L1/L2]^-2.5 [0.5 V2/V1 + 0.5]
//!
//! "cos -0.86 pi xi'" in the seed is cos(-0.86 pi xi') = cos(0.86 pi xi'). xi' runs from -1
//! (bow to bow) through 0 (midship to midship) to +1 (stern to stern) for each ship, measured
//! along its own heading. Standard: H/T = 1.5, L1/L2 = 1, V2/V1 = 1, Sp/L = 0.5 (or 1.0, E2).

use super::{
    Choices, EncounterSeparation, FilterRow, RatioBox, Ratios, cos_profile, filter, multiplier, row,
};

/// Table 3.1's ranges: H/T, Sp/L, L1/L2, V2/V1.
pub const BOX: RatioBox = RatioBox {
    lo: [1.2, 0.2, 0.8, 0.5],
    hi: [2.0, 1.0, 1.2, 2.0],
};
/// Table 3.2: one filter per off-standard parameter, in [`super::Ratios`] order.
pub const FILTERS: [FilterRow; 4] = [
    row(0.30, 1.40, -0.50, -0.10),
    row(0.10, 5.00, -1.00, -0.10),
    row(0.30, 1.40, -0.50, -0.10),
    row(0.50, 6.00, -1.00, -0.20),
];
pub const EXPONENTS: [f64; 3] = [-2.25, -1.25, -2.5];

/// The standard separation Sp/L under the E2 choice.
pub fn sp_standard(c: &Choices) -> f64 {
    match c.encounter_separation {
        EncounterSeparation::TwoSpOverL => 0.5,
        EncounterSeparation::SpOverL => 1.0,
    }
}

/// (CY, CN) of one ship at its stagger `xi`, with its ratios (already through the policy):
/// L1/L2 = L_own/L_other, speed ratio V_other/V_own.
pub fn coefficients(xi: f64, r: &Ratios, c: &Choices) -> (f64, f64) {
    let sp_std = sp_standard(c);
    let pi = multiplier(r, sp_std, EXPONENTS) * (0.5 * r.speed_ratio + 0.5);
    let p = cos_profile(0.86, 0.95, -0.18, xi);
    let (a, delta) = filter(c.filter, &FILTERS, [1.5, sp_std, 1.0, 1.0], r, xi);
    (-0.47 * p * pi, 0.15 * p * (xi + delta) * a * pi)
}

#[cfg(test)]
mod tests {
    use super::super::FilterChoice;
    use super::*;

    const STANDARD: Ratios = Ratios {
        h_over_t: 1.5,
        sp_over_l: 0.5,
        l1_over_l2: 1.0,
        speed_ratio: 1.0,
    };

    /// README "Models and their sources", encounter at standard conditions.
    #[test]
    fn standard_profile_14_10() {
        let xs = [-1.5, -1.0, -0.5, -0.25, 0.0, 0.25, 0.5, 1.0, 1.5];
        let cy = [
            0.0432, 0.1941, -0.0881, -0.3612, -0.4700, -0.3301, -0.0736, 0.1349, 0.0248,
        ];
        let cn = [
            0.0207, 0.0619, -0.0141, -0.0288, 0.0, 0.0263, 0.0117, -0.0430, -0.0119,
        ];
        for (i, xi) in xs.into_iter().enumerate() {
            let (y, n) = coefficients(xi, &STANDARD, &Choices::default());
            assert!((y - cy[i]).abs() < 2e-4, "CY({xi}) = {y}");
            assert!((n - cn[i]).abs() < 2e-4, "CN({xi}) = {n}");
        }
    }

    /// README "Models and their sources", the thesis case: H/T = 1.2, Sp/L = 1.0 read as 2 Sp/L = 2, H/T filter.
    #[test]
    fn thesis_case_14_10() {
        let c = Choices {
            filter: FilterChoice::HOverT,
            ..Choices::default()
        };
        let r = Ratios {
            h_over_t: 1.2,
            sp_over_l: 1.0,
            ..STANDARD
        };
        let xs = [-1.0, -0.5, 0.0, 0.5, 1.0];
        let cy = [0.1348, -0.0612, -0.3265, -0.0511, 0.0937];
        let cn = [0.0388, -0.0083, -0.0079, 0.0059, -0.0264];
        for (i, xi) in xs.into_iter().enumerate() {
            let (y, n) = coefficients(xi, &r, &c);
            assert!((y - cy[i]).abs() < 2e-4, "CY({xi}) = {y}");
            assert!((n - cn[i]).abs() < 2e-4, "CN({xi}) = {n}");
        }
        // q = 0.5 rho V1 V2 B T at 5 m/s, thesis ship: Y(0) = -0.946 MN.
        let q: f64 = 0.5 * 1025.0 * 25.0 * 26.0 * 8.7;
        assert!((q - 2.898e6).abs() < 1e3);
        assert!((coefficients(0.0, &r, &c).0 * q + 0.946e6).abs() < 2e3);
        // E2's other reading: CY(0) = -0.777.
        let alt = Choices {
            encounter_separation: EncounterSeparation::SpOverL,
            ..c
        };
        assert!((coefficients(0.0, &r, &alt).0 + 0.777).abs() < 1e-3);
    }

    /// Shallower water, larger forces: H/T 1.2 against 2.0.
    #[test]
    fn shallower_is_stronger() {
        let at = |ht: f64| {
            let r = Ratios {
                h_over_t: ht,
                ..STANDARD
            };
            coefficients(0.0, &r, &Choices::default()).0.abs()
        };
        assert!(at(1.2) > 1.5 * at(2.0));
    }
}
