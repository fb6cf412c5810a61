//! Shallow-water factor on the surge resistance, thesis eqs 3.3-3.4 ("Roteveel [2013]",
//! probably Rotteveel, E. (2013), MSc thesis, TU Delft). Canonical form: README "Models and their sources".
//!
//!   C_WD  = (heff - T) / T                 under-keel clearance over draught
//!   K_WD0 = 1 + 0.97 exp(-2.74 C_WD)
//!   K_WD1 = 0.75 exp(-4.875 C_WD)
//!   factor = 0.125 + 0.875 (K_WD0 + 0.4 (B/T) K_WD1)       -> 1 in deep water
//!
//! Choice: heff = H - sinkage and T is the static draught (README "Models and their sources", "heff = H - zmax").
//! Validity: the source of the regression was not found (LOW). We declare the box C_WD >= 0.1
//! (H/T >= 1.1, the shallowest of the squat formulas' boxes); under `Clamp` the factor is held
//! at its value there. A grounded hull (C_WD <= 0) is the events stage's business, not this one.

use crate::validity::{Range, ValidityPolicy};

pub const CWD_BOX: Range = Range::new("ukc_over_draught", 0.1, f64::INFINITY);

/// Returns the factor and whether the input was outside the box.
pub fn resistance_factor(
    depth_m: f64,
    sinkage_m: f64,
    draught_m: f64,
    beam_m: f64,
    policy: ValidityPolicy,
) -> (f64, bool) {
    if !depth_m.is_finite() {
        return (1.0, false);
    }
    let cwd = (depth_m - sinkage_m - draught_m) / draught_m;
    let outside = !CWD_BOX.contains(cwd);
    // Even under Extrapolate, the exponential has no meaning below zero clearance.
    let c = CWD_BOX.apply(cwd, policy).max(0.0);
    let k0 = 1.0 + 0.97 * (-2.74 * c).exp();
    let k1 = 0.75 * (-4.875 * c).exp();
    (
        0.125 + 0.875 * (k0 + 0.4 * (beam_m / draught_m) * k1),
        outside,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// README "Models and their sources" (B/T = 2.989).
    #[test]
    fn table_14_6() {
        let t = 8.7;
        let b = 2.989 * t;
        for (ht, want) in [
            (1.1, 2.127),
            (1.2, 1.787),
            (1.5, 1.284),
            (2.0, 1.061),
            (3.0, 1.004),
            (10.0, 1.000),
        ] {
            let (f, _) = resistance_factor(ht * t, 0.0, t, b, ValidityPolicy::Extrapolate);
            assert!((f - want).abs() < 1.5e-3, "H/T {ht}: {f} vs {want}");
        }
    }

    #[test]
    fn deep_water_gives_one() {
        assert_eq!(
            resistance_factor(f64::INFINITY, 0.0, 8.7, 26.0, ValidityPolicy::Clamp),
            (1.0, false)
        );
    }

    #[test]
    fn clamp_holds_the_box_edge() {
        let (f, out) = resistance_factor(8.7 * 1.05, 0.0, 8.7, 26.0, ValidityPolicy::Clamp);
        let (edge, _) = resistance_factor(8.7 * 1.1, 0.0, 8.7, 26.0, ValidityPolicy::Clamp);
        assert!(out);
        assert!((f - edge).abs() < 1e-12);
    }
}
