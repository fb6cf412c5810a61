//! Shallow-water factors on the hull derivatives: Kijima, Nakiri, Tsutsui & Matsunaga (1990),
//! "Prediction method of ship manoeuvrability in deep and shallow waters", MARSIM & ICSM 90.
//! The thesis calls them "Matsunaga (1993)", eqs 2.14-2.16; the canonical forms, with the
//! errata to the seed, are README "Models and their sources".
//!
//! Inputs: h = Teff/H (effective draught over depth, Teff = T + sinkage, eq 2.16), Cb, B, L.
//! Output: one multiplicative factor per corrected derivative; every factor is 1 at h = 0.
//!
//! Choices where the sources leave them open (each named here and tested below):
//! - `FYRRR_C1 = -0.156e5`: the thesis's first coefficient of fYrrr (the Maimun transcription has
//!   -0.15e5; README "Models and their sources", open item 3).
//! - fYvrr uses the thesis form f(-0.213 dbt + 1.8) (the Maimun "-2.13 Cb/B" is dimensionally
//!   wrong).
//! - fYr uses the corrected a3 = -38 bdt^2 + 197 bdt - 250; the seed's printed sign gives
//!   fYr = -283.5 at H/T = 1.2 for the thesis ship (`seed_fyr_is_wrong` below).
//! - Y'vvv IS corrected with fYvvv, although the thesis's eq 2.14 leaves it out (an oversight).
//! - The singular limit h -> 1: h is clamped to `H_OVER_T_BOX.lo`.. by the validity policy, and in
//!   every case to at most `H_MAX` = 0.95 so that the power-type factors stay finite.
//!
//! Validity box (a project choice, README "Models and their sources" gives no table): H/T >= 1.2, the
//! shallowest condition of the thesis and of SIMMAN 2020; and Cb 0.70-0.85 for the polynomial
//! (nonlinear) factors, whose roots cluster around the tanker hulls of the regression base. The
//! Cb box is reported, not clamped: a hull's Cb is what it is.

use crate::validity::{Range, ValidityPolicy};

/// Depth box of the regression: H/T from 1.2 (the shallowest tested) to infinity.
pub const H_OVER_T_BOX: Range = Range::new("h_over_t", 1.2, f64::INFINITY);
/// Block-coefficient box of the nonlinear polynomial factors.
pub const CB_BOX: Range = Range::new("block_coefficient", 0.70, 0.85);
/// Which factors are applied (README "Models and their sources" warns that the nonlinear polynomial factors
/// take extreme values outside the tanker hulls of the regression base; `Linear` is its
/// alternative).
#[derive(
    Debug,
    Clone,
    Copy,
    PartialEq,
    Eq,
    Default,
    serde::Serialize,
    serde::Deserialize,
    clap::ValueEnum,
)]
#[serde(rename_all = "snake_case")]
pub enum FactorSet {
    /// Kijima's factors on the linear derivatives, and the power-type factor of the cubic drift
    /// term, fYvvv = 1/(1 - h)^n - h with n = 1.74 - 0.26 Cb B/T, on every cubic derivative (and
    /// on the cross-flow drag of whole-speed MMG hulls): the default. The cubic terms are the
    /// hull's cross-flow drag, and one factor that grows with the blockage under the keel keeps
    /// their balance as the water shoals; fYvvv grows monotonically from 1 wherever n >= 1,
    /// that is Cb B/T up to 2.85, which spans merchant hulls. Kijima's own polynomial-type
    /// nonlinear factors (fYvvr, fYrrr, fNvvv, fNvvr, fNvrr, fNrrr) are not used: outside the
    /// tanker hulls of their regression base they take extreme values (fYvvr 26 at H/T 2 and
    /// 152 at H/T 1.2 for the thesis ship), which make Y'vvr v'^2 r' outgrow every sway damping
    /// once r' passes 0.02-0.04 and drive the hull to diverge in finite time. With the linear
    /// factors alone, the thesis ship turns tighter at H/T 1.5-1.8 than in deep water; with
    /// this set its turning circle widens monotonically as the water shoals, as with the full
    /// set and as shallow-water trials show.
    #[default]
    Stable,
    /// Every factor, as the thesis applies them (Fig 4.3) plus fYvvv: the thesis's method, for
    /// its chapter 4 cases.
    Full,
    /// Only the factors on the linear derivatives Y'v, Y'r, N'v, N'r; the rest are 1.
    Linear,
}

/// Deepest water of the polynomial (nonlinear) factors' box, H/T. Their cubic regressions
/// return to 1 only at h = 0 exactly: for the thesis ship fYvvr is 25.9 at H/T = 2, 2.5 at 3 and
/// -2.7 at 10. Under `Clamp`, beyond H/T = 3 they taper linearly in h from their value at 3 to
/// 1 in deep water (holding them at the H/T = 3 value would contradict the deep-water limit);
/// under `Extrapolate` the cubics are evaluated where they are. Either way the use is counted.
/// The table of README "Models and their sources" spans H/T 1.2-3.0.
pub const NONLINEAR_H_OVER_T_MAX: f64 = 3.0;

/// Largest 2 T / L of the fN'r regression, a narrows choice: its exponent 1.5 - 7.14 (2T/L) falls
/// below 0.57 beyond, and the factor below 1 at moderate depths (a deep-draught, stubby hull
/// would lose yaw damping as the water shoals, against every shallow-water test); merchant
/// hulls, the regression's base, have 2T/L of 0.09-0.13 (KVLCC2 0.13, a container ship 0.09).
/// Beyond it, the `stable` set under `Clamp` evaluates fN'r at the edge; under `Extrapolate`,
/// and with the `full` and `linear` sets (the thesis's method keeps the thesis ship's own
/// 2T/L = 0.145), it is evaluated where it is. The use is reported either way.
pub const AR_MAX: f64 = 0.13;

/// Hard limit on T/H, whatever the policy: the power-type factors are singular at 1.
pub const H_MAX: f64 = 0.95;
/// First coefficient of fYrrr, as the thesis prints it.
pub const FYRRR_C1: f64 = -0.156e5;

/// Inputs, SI.
#[derive(Debug, Clone, Copy)]
pub struct Input {
    /// Effective draught Teff = T + sinkage, m.
    pub draught_m: f64,
    /// Water depth, m (may be infinite: deep water).
    pub depth_m: f64,
    pub beam_m: f64,
    pub lpp_m: f64,
    pub block_coefficient: f64,
}

/// One factor per corrected derivative (README "Models and their sources" table).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Factors {
    pub yv: f64,
    pub yr: f64,
    pub yvvv: f64,
    pub yvvr: f64,
    pub yvrr: f64,
    pub yrrr: f64,
    pub nv: f64,
    pub nr: f64,
    pub nvvv: f64,
    pub nvvr: f64,
    pub nvrr: f64,
    pub nrrr: f64,
}

impl Factors {
    pub const DEEP: Factors = Factors {
        yv: 1.0,
        yr: 1.0,
        yvvv: 1.0,
        yvvr: 1.0,
        yvrr: 1.0,
        yrrr: 1.0,
        nv: 1.0,
        nr: 1.0,
        nvvv: 1.0,
        nvvr: 1.0,
        nvrr: 1.0,
        nrrr: 1.0,
    };

    /// The slot, in [`Self::slots`], of the factor for the sway (`force = 'Y'`) or yaw (`'N'`)
    /// derivative with `nv` powers of v and `nr` powers of r; derivatives that Kijima does not
    /// correct get [`Self::NONE`], whose factor is always 1.
    pub fn slot(force: char, nv: u8, nr: u8) -> usize {
        const PATTERNS: [(u8, u8); 6] = [(1, 0), (0, 1), (3, 0), (2, 1), (1, 2), (0, 3)];
        let base = match force {
            'Y' => 0,
            'N' => 6,
            _ => return Self::NONE,
        };
        PATTERNS
            .iter()
            .position(|p| *p == (nv, nr))
            .map_or(Self::NONE, |i| base + i)
    }

    /// The slot whose factor is always 1.
    pub const NONE: usize = 12;

    /// The factors in slot order: Y v, r, vvv, vvr, vrr, rrr; N the same; then 1.
    pub fn slots(&self) -> [f64; 13] {
        [
            self.yv, self.yr, self.yvvv, self.yvvr, self.yvrr, self.yrrr, self.nv, self.nr,
            self.nvvv, self.nvvr, self.nvrr, self.nrrr, 1.0,
        ]
    }
}

/// What the evaluation found about the box.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Outside {
    /// Shallower than the box (H/Teff < 1.2).
    pub depth: bool,
    pub block_coefficient: bool,
    /// Deeper than the polynomial factors' box (H/Teff > 3), with the full set.
    pub nonlinear_deep: bool,
    /// A draught over length beyond [`AR_MAX`]: fN'r is evaluated at the box edge.
    pub draught_over_length: bool,
}

/// Power type, README "Models and their sources": f(n) = 1/(1-h)^n - h, written with ln(1-h) computed once.
#[inline]
fn power(ln1mh: f64, h: f64, n: f64) -> f64 {
    (-n * ln1mh).exp() - h
}

/// Polynomial type: f = 1 + a1 h + a2 h^2 + a3 h^3.
#[inline]
fn poly(h: f64, a1: f64, a2: f64, a3: f64) -> f64 {
    1.0 + h * (a1 + h * (a2 + h * a3))
}

/// Evaluate every factor. Pure; no allocation.
pub fn factors(input: &Input, policy: ValidityPolicy, set: FactorSet) -> (Factors, Outside) {
    let mut outside = Outside::default();
    if !input.depth_m.is_finite() {
        return (Factors::DEEP, outside);
    }
    let h_over_t = input.depth_m / input.draught_m;
    outside.depth = !H_OVER_T_BOX.contains(h_over_t);
    outside.block_coefficient = !CB_BOX.contains(input.block_coefficient);
    outside.draught_over_length =
        input.depth_m.is_finite() && 2.0 * input.draught_m / input.lpp_m > AR_MAX;
    let h = (1.0 / H_OVER_T_BOX.apply(h_over_t, policy)).min(H_MAX);
    let (t, b, l, cb) = (
        input.draught_m,
        input.beam_m,
        input.lpp_m,
        input.block_coefficient,
    );
    let ar_max = if policy == ValidityPolicy::Clamp && set == FactorSet::Stable {
        AR_MAX
    } else {
        f64::INFINITY
    };
    let at = evaluate(h, t, b, l, cb, ar_max);
    let f = match set {
        FactorSet::Linear => Factors {
            yv: at.yv,
            yr: at.yr,
            nv: at.nv,
            nr: at.nr,
            ..Factors::DEEP
        },
        FactorSet::Stable => Factors {
            yv: at.yv,
            yr: at.yr,
            nv: at.nv,
            nr: at.nr,
            yvvv: at.yvvv,
            yvvr: at.yvvv,
            yvrr: at.yvvv,
            yrrr: at.yvvv,
            nvvv: at.yvvv,
            nvvr: at.yvvv,
            nvrr: at.yvvv,
            nrrr: at.yvvv,
        },
        FactorSet::Full => {
            outside.nonlinear_deep = h_over_t > NONLINEAR_H_OVER_T_MAX;
            if outside.nonlinear_deep && policy == ValidityPolicy::Clamp {
                // Taper the nonlinear factors from their value at the box edge to 1 at h = 0.
                let h3 = 1.0 / NONLINEAR_H_OVER_T_MAX;
                let edge = evaluate(h3, t, b, l, cb, ar_max);
                let w = h / h3;
                let taper = |x: f64| 1.0 + (x - 1.0) * w;
                Factors {
                    yv: at.yv,
                    yr: at.yr,
                    nv: at.nv,
                    nr: at.nr,
                    yvvv: at.yvvv,
                    yvrr: at.yvrr,
                    yvvr: taper(edge.yvvr),
                    yrrr: taper(edge.yrrr),
                    nvvv: taper(edge.nvvv),
                    nvvr: taper(edge.nvvr),
                    nvrr: taper(edge.nvrr),
                    nrrr: taper(edge.nrrr),
                }
            } else {
                at
            }
        }
    };
    (f, outside)
}

/// Every factor of README "Models and their sources" at h = T/H, with the shape groups of eq 2.16.
fn evaluate(h: f64, t: f64, b: f64, l: f64, cb: f64, ar_max: f64) -> Factors {
    let bdt = cb * b / t;
    let dbt = cb * t / b;
    let cbt = (1.0 - cb) * t / b;
    let cb1 = 1.0 - cb;
    let ar = (2.0 * t / l).min(ar_max);
    let cb15 = cb1.powi(5);
    let ln1mh = (1.0 - h).ln();
    Factors {
        yv: power(ln1mh, h, 0.40 * bdt),
        yr: poly(
            h,
            -5.5 * bdt * bdt + 26.0 * bdt - 31.5,
            37.0 * bdt * bdt - 185.0 * bdt + 230.0,
            -38.0 * bdt * bdt + 197.0 * bdt - 250.0,
        ),
        yvvv: power(ln1mh, h, -0.26 * bdt + 1.74),
        yvvr: poly(
            h,
            2.15e4 * cbt * cbt - 0.48e4 * cbt + 220.0,
            -4.08e4 * cbt * cbt + 0.75e4 * cbt - 274.0,
            -9.08e4 * cbt * cbt + 2.55e4 * cbt - 1400.0,
        ),
        yvrr: power(ln1mh, h, -0.213 * dbt + 1.8),
        yrrr: poly(h, FYRRR_C1 * cb15, 1.16e5 * cb15, -1.28e5 * cb15),
        nv: power(ln1mh, h, 0.425 * bdt),
        nr: power(ln1mh, h, -7.14 * ar + 1.5),
        nvvv: poly(
            h,
            -0.24e3 * cb1 + 57.0,
            1.77e3 * cb1 - 413.0,
            -1.98e3 * cb1 + 467.0,
        ),
        nvvr: poly(
            h,
            91.0 * dbt - 25.0,
            -515.0 * dbt + 144.0,
            508.0 * dbt - 143.0,
        ),
        nvrr: poly(
            h,
            40.0 * bdt - 88.0,
            -295.0 * bdt + 645.0,
            312.0 * bdt - 678.0,
        ),
        nrrr: poly(
            h,
            -0.196e4 * cbt * cbt + 448.0 * cbt - 25.0,
            1.222e4 * cbt * cbt - 2720.0 * cbt + 146.0,
            -1.216e4 * cbt * cbt + 2650.0 * cbt - 137.0,
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn thesis(h_over_t: f64) -> Factors {
        let i = Input {
            draught_m: 8.7,
            depth_m: 8.7 * h_over_t,
            beam_m: 26.0,
            lpp_m: 120.0,
            block_coefficient: 0.70,
        };
        factors(&i, ValidityPolicy::Extrapolate, FactorSet::Full).0
    }

    fn close(a: f64, b: f64, rel: f64) -> bool {
        (a - b).abs() <= rel * b.abs().max(1e-9)
    }

    /// README "Models and their sources", thesis ship table (DERIVED check values, 3-4 digits).
    #[test]
    fn thesis_ship_table_14_5() {
        #[rustfmt::skip]
        let rows: [(f64, [f64; 10]); 4] = [
            (3.0, [1.071, 0.998, 1.291, 2.531, 1.101, 0.874, 4.407, 1.479, 1.719, 0.880]),
            (2.0, [1.286, 1.115, 1.791, 25.94, 1.352, 0.880, 7.125, 1.999, 2.644, 0.945]),
            (1.5, [1.841, 1.157, 3.055, 73.52, 1.989, 0.999, 5.815, 1.816, 3.008, 1.333]),
            (1.2, [3.645, 1.007, 7.693, 152.1, 4.085, 1.466, -3.051, 0.264, 2.108, 2.224]),
        ];
        for (ht, want) in rows {
            let f = thesis(ht);
            let got = [
                f.yv, f.yr, f.yvvv, f.yvvr, f.nv, f.nr, f.nvvv, f.nvvr, f.nvrr, f.nrrr,
            ];
            for (k, (g, w)) in got.iter().zip(want).enumerate() {
                assert!(
                    close(*g, w, 2e-3) || (g - w).abs() < 2e-3,
                    "H/T {ht} col {k}: {g} vs {w}"
                );
            }
        }
    }

    /// README "Models and their sources", KVLCC2 table.
    #[test]
    fn kvlcc2_table_14_5() {
        let f = |ht: f64| {
            let i = Input {
                draught_m: 20.8,
                depth_m: 20.8 * ht,
                beam_m: 58.0,
                lpp_m: 320.0,
                block_coefficient: 0.81,
            };
            factors(&i, ValidityPolicy::Extrapolate, FactorSet::Full).0
        };
        for (ht, want) in [
            (2.0, [1.371, 0.947, 1.445, 0.986]),
            (1.5, [2.031, 1.172, 2.204, 1.208]),
            (1.2, [4.214, 1.569, 4.751, 1.952]),
        ] {
            let g = f(ht);
            for (a, b) in [g.yv, g.yr, g.nv, g.nr].iter().zip(want) {
                assert!(close(*a, b, 2e-3), "H/T {ht}: {a} vs {b}");
            }
        }
        let g = f(1.2);
        assert!(close(g.yvvv, 7.056, 2e-3));
        assert!(close(g.nvvr, 0.949, 2e-3));
        assert!(close(g.nvrr, 3.613, 2e-3));
    }

    /// README "Models and their sources": the real Mariner is outside the regression; fYr changes sign.
    #[test]
    fn mariner_fyr_changes_sign() {
        let i = Input {
            draught_m: 7.64,
            depth_m: 7.64 * 1.2,
            beam_m: 23.17,
            lpp_m: 160.93,
            block_coefficient: 0.584,
        };
        let (f, out) = factors(&i, ValidityPolicy::Extrapolate, FactorSet::Full);
        assert!(close(f.yv, 2.725, 2e-3) && close(f.nv, 3.019, 2e-3));
        assert!(close(f.nr, 3.529, 2e-3));
        assert!((f.yr - -0.213).abs() < 2e-3, "{}", f.yr);
        assert!(out.block_coefficient && !out.depth);
    }

    /// The seed's printed a3 (+38 bdt^2 - 197 bdt - 250) gives fYr = -283.5 at H/T = 1.2
    /// (README "Models and their sources"): our corrected form must not.
    #[test]
    fn seed_fyr_is_wrong() {
        let h: f64 = 1.0 / 1.2;
        let bdt: f64 = 0.70 * 26.0 / 8.7;
        let seed = poly(
            h,
            -5.5 * bdt * bdt + 26.0 * bdt - 31.5,
            37.0 * bdt * bdt - 185.0 * bdt + 230.0,
            38.0 * bdt * bdt - 197.0 * bdt - 250.0,
        );
        assert!((seed - -283.5).abs() < 0.5, "seed version {seed}");
        assert!((thesis(1.2).yr - 1.007).abs() < 2e-3);
    }

    #[test]
    fn deep_water_gives_one() {
        let i = Input {
            draught_m: 8.7,
            depth_m: f64::INFINITY,
            beam_m: 26.0,
            lpp_m: 120.0,
            block_coefficient: 0.7,
        };
        assert_eq!(
            factors(&i, ValidityPolicy::Clamp, FactorSet::Full).0,
            Factors::DEEP
        );
        // Very deep but finite water tends to 1 continuously.
        let f = thesis(1e6);
        for v in [
            f.yv, f.yr, f.yvvv, f.yvvr, f.nv, f.nr, f.nvvv, f.nvvr, f.nvrr, f.nrrr,
        ] {
            assert!((v - 1.0).abs() < 1e-3, "{v}");
        }
    }

    #[test]
    fn clamp_policy_holds_factors_at_box_edge() {
        let i = Input {
            draught_m: 8.7,
            depth_m: 8.7 * 1.1,
            beam_m: 26.0,
            lpp_m: 120.0,
            block_coefficient: 0.7,
        };
        let (clamped, out) = factors(&i, ValidityPolicy::Clamp, FactorSet::Full);
        assert!(out.depth);
        assert_eq!(clamped, thesis(1.2));
        let (extra, _) = factors(&i, ValidityPolicy::Extrapolate, FactorSet::Full);
        assert!(extra.yv > clamped.yv);
    }

    /// Beyond H/T = 3 the nonlinear factors taper to 1 (clamp) instead of swinging negative.
    #[test]
    fn nonlinear_factors_taper_to_one_in_deeper_water() {
        let at = |ht: f64, p: ValidityPolicy| {
            let i = Input {
                draught_m: 8.7,
                depth_m: 8.7 * ht,
                beam_m: 26.0,
                lpp_m: 120.0,
                block_coefficient: 0.7,
            };
            factors(&i, p, FactorSet::Full)
        };
        let (f3, o3) = at(3.0, ValidityPolicy::Clamp);
        assert!(!o3.nonlinear_deep);
        let (raw10, o10) = at(10.0, ValidityPolicy::Extrapolate);
        assert!(o10.nonlinear_deep);
        assert!(
            raw10.yvvr < 0.0,
            "the cubic swings negative: {}",
            raw10.yvvr
        );
        let mut last = f3.yvvr;
        for ht in [4.0, 6.0, 10.0, 30.0, 1e4] {
            let (f, o) = at(ht, ValidityPolicy::Clamp);
            assert!(o.nonlinear_deep);
            assert!(f.yvvr < last && f.yvvr > 1.0, "H/T {ht}: {}", f.yvvr);
            // the taper at h: 1 + (f(1/3) - 1) h / (1/3)
            let want = 1.0 + (f3.yvvr - 1.0) * 3.0 / ht;
            assert!((f.yvvr - want).abs() < 1e-9);
            last = f.yvvr;
        }
        assert!((at(1e9, ValidityPolicy::Clamp).0.nvvv - 1.0).abs() < 1e-6);
    }

    #[test]
    fn linear_set_keeps_only_linear_factors() {
        let i = Input {
            draught_m: 8.7,
            depth_m: 8.7 * 1.2,
            beam_m: 26.0,
            lpp_m: 120.0,
            block_coefficient: 0.7,
        };
        let (full, _) = factors(&i, ValidityPolicy::Clamp, FactorSet::Full);
        let (lin, _) = factors(&i, ValidityPolicy::Clamp, FactorSet::Linear);
        assert_eq!(
            (lin.yv, lin.yr, lin.nv, lin.nr),
            (full.yv, full.yr, full.nv, full.nr)
        );
        assert_eq!((lin.yvvr, lin.nvvv, lin.nvvr), (1.0, 1.0, 1.0));
        let (stable, _) = factors(&i, ValidityPolicy::Clamp, FactorSet::Stable);
        assert_eq!(
            (stable.yv, stable.yr, stable.nv, stable.yvvv),
            (full.yv, full.yr, full.nv, full.yvvv)
        );
        // The thesis ship's 2T/L = 0.145 is beyond AR_MAX: the stable set holds fN'r there,
        // the full set (the thesis's method) does not.
        assert!(stable.nr > full.nr && stable.nr > 1.0);
        for x in [
            stable.yvvr,
            stable.yrrr,
            stable.yvrr,
            stable.nvvv,
            stable.nvvr,
            stable.nvrr,
            stable.nrrr,
        ] {
            assert_eq!(x, full.yvvv);
        }
    }

    /// The stable set's nonlinear factor fYvvv is 1 in deep water and grows as the water
    /// shoals, for hulls from a container ship to an inland vessel (Cb B/T 1.6-2.8).
    #[test]
    fn stable_set_grows_monotonically_for_any_hull() {
        for (cb, b, t) in [
            (0.55, 32.0, 10.8),
            (0.7, 26.0, 8.7),
            (0.81, 58.0, 20.8),
            (0.85, 11.4, 3.5),
        ] {
            let at = |ht: f64| {
                factors(
                    &Input {
                        draught_m: t,
                        depth_m: t * ht,
                        beam_m: b,
                        lpp_m: 7.0 * b,
                        block_coefficient: cb,
                    },
                    ValidityPolicy::Clamp,
                    FactorSet::Stable,
                )
                .0
            };
            let deep = at(f64::INFINITY);
            assert_eq!(deep, Factors::DEEP);
            let mut last = deep;
            for ht in [10.0, 5.0, 3.0, 2.0, 1.5, 1.2] {
                let f = at(ht);
                assert!(
                    f.yvvv >= last.yvvv && f.yvvv >= 1.0,
                    "Cb {cb} H/T {ht}: {} after {}",
                    f.yvvv,
                    last.yvvv
                );
                last = f;
            }
        }
    }
}
