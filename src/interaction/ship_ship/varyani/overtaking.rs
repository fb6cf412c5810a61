//! Varyani et al. (2004) overtaking, README "Models and their sources" (thesis eqs 3.19-3.22, Tables
//! 3.3-3.5). Ship 1 overtakes (the faster), ship 2 is overtaken.
//!
//!   CY1 = -0.11 sin(-0.49 pi (xi' + 0.37)) exp(-0.95 xi'^2) (1 - 0.98 xi') P(-2.2, -1.3, -0.35) Fv1
//!   CN1 = -0.10 sin(-0.49 pi (xi' + 0.07)) exp(-0.90 xi'^2) (1 - 0.30 xi') A1 P(-1.8, -1.0, -1.5) Fv1
//!   CY2 = -0.23 cos(0.49 pi xi') exp(-0.80 xi'^2) (1 - 0.18 xi') P(-2.2, -1.3, -0.35) Fv2
//!   CN2 = +0.34 sin(-0.65 pi (xi' - 0.05)) exp(-1.5 xi'^2) (1 - 0.18 xi') A2 P(-2.2, -1.3, -0.35) Fv2
//!   P(p1, p2, p3) = [(H/T)/1.5]^p1 [2 Sp/L]^p2 [L1/L2]^p3
//!
//! xi' = 2 (xi_1 - xi_2)/(L1 + L2) along the common heading: -1 bow of 1 at the stern of 2, 0
//! midships level, +1 stern of 1 at the bow of 2. Ship 1's formulas take -xi' under the default
//! C3 choice. Standard: H/T = 1.5, Sp/L = 0.5, L1/L2 = 1, V1/V2 = 2.0 (Table 3.3 labels it
//! "V2/V1"; read as overtaking over overtaken, README "Models and their sources"). The printed sin(-x) are kept.

use super::{
    Choices, Coefficients, FilterRow, OvertakingStagger, RatioBox, Ratios, VelocityFactor,
    cos_profile, filter, multiplier, row, sin_profile,
};

/// Table 3.3's ranges: H/T, Sp/L, L1/L2, V1/V2.
pub const BOX: RatioBox = RatioBox {
    lo: [1.2, 0.2, 0.7, 1.5],
    hi: [2.0, 0.7, 1.2, 3.0],
};
pub const STANDARD: [f64; 4] = [1.5, 0.5, 1.0, 2.0];
/// Table 3.4, ship 1 (E4: the b-values 0.01 and 0.02 as printed).
pub const SHIP1_FILTERS: [FilterRow; 4] = [
    row(0.0, 0.0, 0.0, 0.0),
    row(0.30, 0.01, -0.75, -0.50),
    row(0.01, 0.10, -0.10, -0.01),
    row(0.40, 0.02, -0.75, -0.50),
];
/// Table 3.5, ship 2.
pub const SHIP2_FILTERS: [FilterRow; 4] = [
    row(0.65, 0.27, -0.50, -0.01),
    row(0.65, 0.20, -0.50, -0.01),
    row(0.67, 0.22, -0.50, -0.01),
    row(0.70, 0.15, -0.50, -0.01),
];
pub const SHIP1_SWAY_EXPONENTS: [f64; 3] = [-2.2, -1.3, -0.35];
pub const SHIP1_YAW_EXPONENTS: [f64; 3] = [-1.8, -1.0, -1.5];
/// E3: ship 2's exponents are printed identical to ship 1's sway exponents; kept.
pub const SHIP2_EXPONENTS: [f64; 3] = SHIP1_SWAY_EXPONENTS;

/// (Fv1, Fv2) for a speed ratio V1/V2 under the E1 choice.
pub fn velocity_factors(ratio: f64, c: VelocityFactor) -> (f64, f64) {
    match c {
        VelocityFactor::UnitAtStandard => (ratio - 1.0, ratio - 1.0),
        VelocityFactor::Printed => (0.5 * ratio - 0.5, 0.5 * ratio - 1.0),
    }
}

/// Coefficients of both ships at stagger `xi`, each with its ratios (through the policy).
pub fn coefficients(xi: f64, r1: &Ratios, r2: &Ratios, c: &Choices) -> Coefficients {
    let xi1 = match c.overtaking_stagger {
        OvertakingStagger::Mirrored => -xi,
        OvertakingStagger::AsPrinted => xi,
    };
    let (fv1, _) = velocity_factors(r1.speed_ratio, c.velocity_factor);
    let (_, fv2) = velocity_factors(r2.speed_ratio, c.velocity_factor);
    let (a1, _) = filter(c.filter, &SHIP1_FILTERS, STANDARD, r1, xi1);
    let (a2, _) = filter(c.filter, &SHIP2_FILTERS, STANDARD, r2, xi);
    let p2 = multiplier(r2, 0.5, SHIP2_EXPONENTS) * fv2;
    Coefficients {
        cy1: -0.11
            * sin_profile(-0.49, 0.37, 0.95, -0.98, xi1)
            * multiplier(r1, 0.5, SHIP1_SWAY_EXPONENTS)
            * fv1,
        cn1: -0.10
            * sin_profile(-0.49, 0.07, 0.90, -0.30, xi1)
            * a1
            * multiplier(r1, 0.5, SHIP1_YAW_EXPONENTS)
            * fv1,
        cy2: -0.23 * cos_profile(0.49, 0.80, -0.18, xi) * p2,
        cn2: 0.34 * sin_profile(-0.65, -0.05, 1.5, -0.18, xi) * a2 * p2,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const AT_STANDARD: Ratios = Ratios {
        h_over_t: 1.5,
        sp_over_l: 0.5,
        l1_over_l2: 1.0,
        speed_ratio: 2.0,
    };

    /// README "Models and their sources", overtaking at standard conditions, velocity factor 1, one xi'.
    #[test]
    fn standard_profile_14_10() {
        let c = Choices {
            overtaking_stagger: OvertakingStagger::AsPrinted,
            ..Choices::default()
        };
        let xs = [-1.5, -1.0, -0.5, 0.0, 0.5, 1.0, 1.5];
        let want = [
            [-0.0316, -0.0695, -0.0257, 0.0593, 0.0431, 0.0007, -0.0016],
            [-0.0155, -0.0523, -0.0564, 0.0108, 0.0522, 0.0284, 0.0048],
            [0.0325, -0.0038, -0.1474, -0.2300, -0.1231, -0.0027, 0.0187],
            [-0.0003, 0.0752, 0.2296, 0.0347, -0.1690, -0.0580, -0.0015],
        ];
        for (i, xi) in xs.into_iter().enumerate() {
            let k = coefficients(xi, &AT_STANDARD, &AT_STANDARD, &c);
            for (got, w) in [k.cy1, k.cn1, k.cy2, k.cn2].into_iter().zip(want) {
                assert!((got - w[i]).abs() < 2e-4, "xi {xi}: {got} vs {}", w[i]);
            }
        }
    }

    /// README "Models and their sources" and E1: the printed velocity factors, and the default's.
    #[test]
    fn velocity_factors_e1() {
        for (r, f1, f2) in [(1.6, 0.30, -0.20), (2.0, 0.50, 0.00), (3.0, 1.00, 0.50)] {
            let (a, b) = velocity_factors(r, VelocityFactor::Printed);
            assert!((a - f1).abs() < 1e-12 && (b - f2).abs() < 1e-12);
        }
        assert_eq!(
            velocity_factors(2.0, VelocityFactor::UnitAtStandard),
            (1.0, 1.0)
        );
    }

    /// C3: mirrored, ship 1 is first repelled, then attracted (thesis section 4.4.1).
    #[test]
    fn mirrored_stagger_tells_the_thesis_story() {
        let c = Choices::default();
        let at = |xi: f64| coefficients(xi, &AT_STANDARD, &AT_STANDARD, &c).cy1;
        assert!(at(-0.3) > 0.0 && at(0.6) < 0.0);
        let printed = Choices {
            overtaking_stagger: OvertakingStagger::AsPrinted,
            ..c
        };
        let p = |xi: f64| coefficients(xi, &AT_STANDARD, &AT_STANDARD, &printed).cy1;
        assert!(p(-0.6) < 0.0 && p(0.3) > 0.0);
    }
}
