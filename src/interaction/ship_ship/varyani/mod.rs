//! Varyani's generic equations for ship-to-ship interaction in shallow water, README "Models and their sources"
//! section 12 (thesis eqs 3.12-3.22, tables 3.1-3.5).
//!
//!   xi' = 2 (xi_1 - xi_2) / (L1 + L2)                               stagger (eq 3.12)
//!   Y_i = CY_i 0.5 rho V1 V2 B_i T_i,   N_i = CN_i 0.5 rho V1 V2 B_i T_i L_i   (eq 3.13)
//!   CY  = k1 cos(k2 pi xi') exp(-k3 xi'^2) (1 + k4 xi') Pi                (eq 3.14)
//!   CN  = k5 cos(k2 pi xi') exp(-k3 xi'^2) (1 + k4 xi') (xi' + Delta) A(xi') Pi  (eq 3.15)
//!   A   = 1 - a exp(-b (xi' - xi0' + Delta)^2)                            (eq 3.16)
//!   Pi  = [(H/T)/1.5]^p1 [(Sp/L)/(Sp/L)_std]^p2 [L1/L2]^p3 Fv           (each 1 at standard)
//!
//! Sources: Varyani, McGregor, Krishnankutty et al. (2002), ISP 49(4); Varyani, Thavalingam &
//! Krishnankutty (2004), J. Marine Sci. Technol. 19(1). Neither paper was available; this is
//! the thesis's version with README "Models and their sources"'s errata (LOW-MED confidence overall). Every ambiguity
//! of README "Models and their sources" is a named choice in [`Choices`]:
//! - E1 [`VelocityFactor`]: the printed overtaking velocity factors are 0 (ship 2) at their own
//!   standard and change sign at the thesis's ratio 1.6. Default `unit_at_standard`,
//!   Fv = V1/V2 - 1 for both ships (1 at the standard ratio 2); `printed` keeps the thesis's.
//! - E2 [`EncounterSeparation`]: encounter's separation factor as printed, [2 Sp/L]^-1.25
//!   (standard Sp/L = 0.5, the default), or [Sp/L]^-1.25 (standard 1.0, Table 3.1's value).
//! - E3: ship 2's overtaking exponents equal ship 1's sway exponents (-2.2, -1.3, -0.35), which
//!   looks like a copy error; kept as printed ([`overtaking::SHIP2_EXPONENTS`]).
//! - E4: Table 3.4's b = 0.01 and 0.02 make ship 1's filter a near-constant scale (about 0.7);
//!   kept as printed.
//! - E5 [`FilterChoice`]: which filter A when several parameters are off standard. Default
//!   `product`: the product of the filters of every parameter more than
//!   [`OFF_STANDARD_TOLERANCE`] off its standard, with the arm term's Delta their mean; `h_over_t`:
//!   the H/T row whenever H/T is off standard (the thesis's reading of its Tables 4.5 and 4.7);
//!   `none`: A = 1, Delta = 0.
//! - C1: CY < 0 is attraction toward the other ship and CN > 0 bow-out. In body axes
//!   Y_i = s_i CY_i q_i and N_i = s_i CN_i q_i L_i, s_i = +1 when the other ship is to port.
//! - C2: encounter uses the same formulas for both ships, each with its own B, T, L in q and
//!   the ratios from its own side (L_own/L_other, V_other/V_own); overtaking has separate
//!   formulas for the overtaking ship 1 and the overtaken ship 2.
//! - C3 [`OvertakingStagger`]: ship 1's overtaking formulas tell the thesis's story (repelled,
//!   then attracted) only with a mirrored stagger, xi'_1 = -xi'. Default `mirrored`; `as_printed`
//!   uses one xi' for both.
//!
//! Validity (Tables 3.1 and 3.3): encounter H/T 1.2-2.0, L1/L2 0.8-1.2, V2/V1 0.5-2.0, Sp/L
//! 0.2-1.0; overtaking H/T 1.2-2.0, L1/L2 0.7-1.2, speed ratio 1.5-3.0, Sp/L 0.2-0.7. Under
//! clamp each ratio is held in its box, except the separation: beyond the box the power law
//! goes on decaying (holding it would keep ships 10 L apart interacting as at 1 L), and the
//! force is tapered linearly to zero between [`FAR_TAPER_SP_OVER_L`]; nearer than the box the
//! force fades linearly from its box-edge value to zero at Sp = 0, since it is odd in the
//! lateral offset (ships in line ahead feel no sideways force). Deeper than H/T 2.0 the
//! clamp holds the H/T 2.0 force; extrapolate follows the power law, which vanishes in deep
//! water (infinite depth), so extrapolate is for sensitivity studies only.

pub mod encounter;
pub mod overtaking;

use serde::{Deserialize, Serialize};

use crate::validity::ValidityPolicy;

/// E1: the overtaking velocity factors.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "snake_case")]
#[value(rename_all = "snake_case")]
pub enum VelocityFactor {
    /// Fv1 = Fv2 = V1/V2 - 1: 1 at the standard ratio 2.0.
    #[default]
    UnitAtStandard,
    /// As printed: Fv1 = 0.5 V1/V2 - 0.5, Fv2 = 0.5 V1/V2 - 1.
    Printed,
}

/// E2: the encounter separation factor.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "snake_case")]
#[value(rename_all = "snake_case")]
pub enum EncounterSeparation {
    /// [2 Sp/L]^-1.25, as printed (standard Sp/L = 0.5).
    #[default]
    TwoSpOverL,
    /// [Sp/L]^-1.25 (standard Sp/L = 1.0, Table 3.1).
    SpOverL,
}

/// E5: which filter A(xi') applies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "snake_case")]
#[value(rename_all = "snake_case")]
pub enum FilterChoice {
    /// The product of the filters of every off-standard parameter.
    #[default]
    Product,
    /// The H/T row whenever H/T is off standard (the thesis).
    HOverT,
    /// No filter: A = 1, Delta = 0.
    None,
}

/// C3: the stagger argument of the overtaking ship's formulas.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "snake_case")]
#[value(rename_all = "snake_case")]
pub enum OvertakingStagger {
    /// xi'_1 = -xi': the thesis's narrative for ship 1.
    #[default]
    Mirrored,
    /// One xi' for both ships.
    AsPrinted,
}

/// The named choices of README "Models and their sources".
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Choices {
    #[serde(default)]
    pub velocity_factor: VelocityFactor,
    #[serde(default)]
    pub encounter_separation: EncounterSeparation,
    #[serde(default)]
    pub filter: FilterChoice,
    #[serde(default)]
    pub overtaking_stagger: OvertakingStagger,
}

/// A parameter counts as off standard beyond this relative distance from its standard value.
pub const OFF_STANDARD_TOLERANCE: f64 = 0.05;
/// Beyond the box on the far side, the force is tapered linearly from 1 to 0 between these
/// separations Sp/L.
pub const FAR_TAPER_SP_OVER_L: (f64, f64) = (2.0, 4.0);

/// The nearest separation Sp/L the extrapolate policy evaluates at.
pub const NEAREST_SP_OVER_L: f64 = 1e-3;

/// The ratios that set a ship's interaction, from the ships' states.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ratios {
    /// Local depth over the ship's static draught.
    pub h_over_t: f64,
    /// Lateral separation over the ship's own length.
    pub sp_over_l: f64,
    /// L1 / L2.
    pub l1_over_l2: f64,
    /// Encounter: V_other / V_own. Overtaking: V_overtaking / V_overtaken.
    pub speed_ratio: f64,
}

/// The four ratios' names, in [`Ratios`] order, for the validity report.
pub const RATIO_NAMES: [&str; 4] = ["h_over_t", "sp_over_l", "l1_over_l2", "speed_ratio"];

/// A validity box over the four ratios, lo and hi each.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RatioBox {
    pub lo: [f64; 4],
    pub hi: [f64; 4],
}

impl Ratios {
    pub fn as_array(&self) -> [f64; 4] {
        [
            self.h_over_t,
            self.sp_over_l,
            self.l1_over_l2,
            self.speed_ratio,
        ]
    }
    fn from_array(a: [f64; 4]) -> Ratios {
        Ratios {
            h_over_t: a[0],
            sp_over_l: a[1],
            l1_over_l2: a[2],
            speed_ratio: a[3],
        }
    }

    /// Which ratios are outside the box, and the ratios to evaluate with under the policy,
    /// with the far-separation taper (README "Models and their sources" validity; see the header).
    pub fn apply(&self, b: &RatioBox, policy: ValidityPolicy) -> ([bool; 4], Ratios, f64) {
        let a = self.as_array();
        let mut out = [false; 4];
        let mut v = a;
        for k in 0..4 {
            out[k] = !(a[k] >= b.lo[k] && a[k] <= b.hi[k]);
            if policy == ValidityPolicy::Clamp {
                // The far side of the separation keeps its decaying power law.
                let hi = if k == 1 { f64::INFINITY } else { b.hi[k] };
                v[k] = a[k].clamp(b.lo[k], hi);
            }
        }
        let (t0, t1) = FAR_TAPER_SP_OVER_L;
        let mut taper = ((t1 - a[1]) / (t1 - t0)).clamp(0.0, 1.0);
        match policy {
            // Nearer than the box: the force, odd in the lateral offset, fades linearly to 0
            // at Sp = 0 (ships in line ahead), from its value at the box edge.
            ValidityPolicy::Clamp => taper *= (a[1] / b.lo[1]).min(1.0),
            // The power law (Sp/L)^-p is infinite at 0: held at 1e-3.
            ValidityPolicy::Extrapolate => v[1] = v[1].max(NEAREST_SP_OVER_L),
        }
        (out, Ratios::from_array(v), taper)
    }
}

/// One row of a filter table: (a, b, xi0', Delta).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FilterRow {
    pub a: f64,
    pub b: f64,
    pub xi0: f64,
    pub delta: f64,
}

pub const fn row(a: f64, b: f64, xi0: f64, delta: f64) -> FilterRow {
    FilterRow { a, b, xi0, delta }
}

impl FilterRow {
    /// A(xi') = 1 - a exp(-b (xi' - xi0' + Delta)^2), eq 3.16.
    pub fn a_at(&self, xi: f64) -> f64 {
        let d = xi - self.xi0 + self.delta;
        1.0 - self.a * (-self.b * d * d).exp()
    }
}

/// The filters that apply, by the E5 choice: `rows[k]` for ratio k, `standard[k]` its standard.
/// Returns (A(xi'), Delta for the arm term).
pub fn filter(
    choice: FilterChoice,
    rows: &[FilterRow; 4],
    standard: [f64; 4],
    r: &Ratios,
    xi: f64,
) -> (f64, f64) {
    let a = r.as_array();
    let off = |k: usize| (a[k] / standard[k] - 1.0).abs() > OFF_STANDARD_TOLERANCE;
    match choice {
        FilterChoice::None => (1.0, 0.0),
        FilterChoice::HOverT => {
            if off(0) {
                (rows[0].a_at(xi), rows[0].delta)
            } else {
                (1.0, 0.0)
            }
        }
        FilterChoice::Product => {
            let (mut prod, mut delta, mut n) = (1.0, 0.0, 0);
            for (k, row) in rows.iter().enumerate() {
                if off(k) {
                    prod *= row.a_at(xi);
                    delta += row.delta;
                    n += 1;
                }
            }
            (prod, if n > 0 { delta / n as f64 } else { 0.0 })
        }
    }
}

/// The generic profile without its amplitude: cos(k2 pi xi') exp(-k3 xi'^2) (1 + k4 xi').
pub fn cos_profile(k2: f64, k3: f64, k4: f64, xi: f64) -> f64 {
    (k2 * std::f64::consts::PI * xi).cos() * (-k3 * xi * xi).exp() * (1.0 + k4 * xi)
}

/// Overtaking's shifted sine profile: sin(k2 pi (xi' + s)) exp(-k3 xi'^2) (1 + k4 xi').
pub fn sin_profile(k2: f64, shift: f64, k3: f64, k4: f64, xi: f64) -> f64 {
    (k2 * std::f64::consts::PI * (xi + shift)).sin() * (-k3 * xi * xi).exp() * (1.0 + k4 * xi)
}

/// The multiplier [(H/T)/1.5]^p1 [(Sp/L)/std]^p2 [L1/L2]^p3, as exp of the sum of the
/// exponents times the logarithms (one exp for three powers; a ratio at its standard adds
/// nothing, exactly).
pub fn multiplier(r: &Ratios, sp_standard: f64, p: [f64; 3]) -> f64 {
    let term = |x: f64, e: f64| if x == 1.0 { 0.0 } else { e * x.ln() };
    (term(r.h_over_t / 1.5, p[0])
        + term(r.sp_over_l / sp_standard, p[1])
        + term(r.l1_over_l2, p[2]))
    .exp()
}

/// Non-dimensional coefficients for the two ships of a pair.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Coefficients {
    pub cy1: f64,
    pub cn1: f64,
    pub cy2: f64,
    pub cn2: f64,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn multiplier_is_the_product_of_the_powers() {
        for (h, sp, l) in [
            (1.2, 1.0, 1.0),
            (1.5, 0.5, 1.0),
            (2.3, 0.31, 0.62),
            (1.1, 3.9, 1.7),
        ] {
            let r = Ratios {
                h_over_t: h,
                sp_over_l: sp,
                l1_over_l2: l,
                speed_ratio: 1.0,
            };
            let p = [-2.25, -1.25, -2.5];
            let want = (h / 1.5f64).powf(p[0]) * (sp / 0.5f64).powf(p[1]) * l.powf(p[2]);
            let got = multiplier(&r, 0.5, p);
            assert!((got - want).abs() <= 1e-13 * want, "{got} {want}");
        }
        // At the standard ratios, exactly 1.
        let std = Ratios {
            h_over_t: 1.5,
            sp_over_l: 0.5,
            l1_over_l2: 1.0,
            speed_ratio: 1.0,
        };
        assert_eq!(multiplier(&std, 0.5, [-2.25, -1.25, -2.5]), 1.0);
    }

    /// README "Models and their sources", filter values A at xi' = -1, -0.5, 0, 0.5, 1.
    #[test]
    fn filter_values_14_10() {
        let cases = [
            (encounter::FILTERS[0], [0.819, 0.704, 0.760, 0.903, 0.981]),
            (overtaking::SHIP1_FILTERS[1], [0.70; 5]),
            (
                overtaking::SHIP2_FILTERS[0],
                [0.394, 0.350, 0.391, 0.501, 0.643],
            ),
        ];
        for (row, want) in cases {
            for (xi, w) in [-1.0, -0.5, 0.0, 0.5, 1.0].into_iter().zip(want) {
                assert!(
                    (row.a_at(xi) - w).abs() < 6e-3,
                    "{row:?} {xi}: {}",
                    row.a_at(xi)
                );
            }
        }
    }

    #[test]
    fn filter_choices() {
        let rows = encounter::FILTERS;
        let std = [1.5, 0.5, 1.0, 1.0];
        let at_std = Ratios {
            h_over_t: 1.5,
            sp_over_l: 0.5,
            l1_over_l2: 1.0,
            speed_ratio: 1.0,
        };
        for c in [
            FilterChoice::Product,
            FilterChoice::HOverT,
            FilterChoice::None,
        ] {
            assert_eq!(filter(c, &rows, std, &at_std, 0.3), (1.0, 0.0));
        }
        let two_off = Ratios {
            h_over_t: 1.2,
            sp_over_l: 1.0,
            ..at_std
        };
        let (a_h, d_h) = filter(FilterChoice::HOverT, &rows, std, &two_off, 0.3);
        assert_eq!((a_h, d_h), (rows[0].a_at(0.3), rows[0].delta));
        let (a_p, d_p) = filter(FilterChoice::Product, &rows, std, &two_off, 0.3);
        assert!((a_p - rows[0].a_at(0.3) * rows[1].a_at(0.3)).abs() < 1e-15);
        assert!((d_p - 0.5 * (rows[0].delta + rows[1].delta)).abs() < 1e-15);
    }

    #[test]
    fn clamp_and_far_taper() {
        let b = RatioBox {
            lo: [1.2, 0.2, 0.8, 0.5],
            hi: [2.0, 1.0, 1.2, 2.0],
        };
        let r = Ratios {
            h_over_t: 5.0,
            sp_over_l: 3.0,
            l1_over_l2: 0.5,
            speed_ratio: 1.0,
        };
        let (out, v, taper) = r.apply(&b, ValidityPolicy::Clamp);
        assert_eq!(out, [true, true, true, false]);
        assert_eq!(v.as_array(), [2.0, 3.0, 0.8, 1.0]);
        assert!((taper - 0.5).abs() < 1e-12);
        let (_, e, _) = r.apply(&b, ValidityPolicy::Extrapolate);
        assert_eq!(e, r);
        // Nearer than the box: the force fades to 0 at Sp = 0.
        let near = Ratios {
            sp_over_l: 0.05,
            ..r
        };
        let (_, v, taper) = near.apply(&b, ValidityPolicy::Clamp);
        assert_eq!(v.sp_over_l, 0.2);
        assert!((taper - 0.25).abs() < 1e-12);
    }
}
