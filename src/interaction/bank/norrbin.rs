//! Norrbin (1985) bank force and moment, README "Models and their sources" (thesis eqs 3.7-3.11).
//!
//!   Fn   = V / sqrt(g L)                     (length Froude number)
//!   eta0 = B / (W0s - Y0)                    (B over the distance from the ship's centreline
//!                                             to the bank toe), eta0 <= eta0max
//!   Y'B0 =  [0.0926 + 0.372 (T/H)^2] Fn^2 eta0
//!   N'B0 = -[0.0025 + 0.0755 (T/H)^2] Fn^2 eta0
//!   sloped bank 1:k (only behind the `sloped_bank_factors` option):
//!   Y'B = Y'B0 (1 + 0.377 eta0 k + 19.53 Fn k + 0.0673 k^3 - 0.0988 (T/H) k^3)
//!   N'B = N'B0 (1 - 0.750 eta0 k + 81.8 Fn k + 0.0331 k^3 + 0.0195 (T/H) k^3)
//!   YB = s_b Y'B rho g Vol [N],  NB = s_b N'B rho g Vol L [N m],  s_b = +1 bank to starboard
//!
//! With s_b = +1, Y > 0 is suction toward the bank and N < 0 turns the bow away (bow-out), as
//! the thesis describes. Source: Norrbin (1985), 26th PIANC Congress, S.I-1; the original was
//! not available and the whole section is LOW confidence (README "Models and their sources"). Choices:
//! - Fn is the length Froude number: it gives Y/(0.5 rho V^2 L T) = 0.050 for the thesis case,
//!   plausible; the depth Froude number would give 0.58.
//! - The sloped-bank multipliers (3.5x to 30x) are implausible and their source is unconfirmed:
//!   by default a sloped bank acts as a vertical bank at its toe, and the multipliers apply only
//!   when asked for, with a warning ([`SLOPED_FACTORS_WARNING`]).
//! - Validity box: eta0 <= eta0max = 2 (1 + 2k/(B/T)); for a vertical bank eta0 = 2 puts the
//!   ship's side against the wall. Under clamp eta0 is held at eta0max. The regression has no
//!   other published range here.
//! - The static draught and depth enter T/H, as in the thesis (models in the tank were free to
//!   heave and pitch, so squat is in the regression already).
//! - Speed is the speed through the water; astern the force is the same (Fn^2).
//! - Infinite depth gives no force: a bank belongs to a channel, and a channel has a depth (the
//!   scenario checks it); the formula itself would stay finite as T/H tends to 0.

use super::Side;
use crate::units::{G, RHO_SEA};
use crate::validity::ValidityPolicy;

pub const SLOPED_FACTORS_WARNING: &str = "the Norrbin sloped-bank factors are unconfirmed (their source was not available, and they multiply the vertical-bank force by 3.5 to 30)";

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Input {
    pub speed_m_s: f64,
    pub lpp_m: f64,
    pub beam_m: f64,
    pub draught_m: f64,
    pub volume_m3: f64,
    pub depth_m: f64,
    /// Distance from the ship's centreline to the bank toe, m (positive).
    pub distance_to_toe_m: f64,
    /// Bank slope k, horizontal over vertical (0 vertical).
    pub slope: f64,
    pub side: Side,
}

impl Input {
    /// The input for a ship at `speed_m_s` in water `depth_m` deep, `distance_to_toe_m` from
    /// a bank of `slope` on its `side`.
    pub fn for_ship(
        ship: &crate::ship::Ship,
        speed_m_s: f64,
        depth_m: f64,
        distance_to_toe_m: f64,
        slope: f64,
        side: Side,
    ) -> Input {
        Input {
            speed_m_s,
            lpp_m: ship.lpp,
            beam_m: ship.beam,
            draught_m: ship.draught,
            volume_m3: ship.displacement,
            depth_m,
            distance_to_toe_m,
            slope,
            side,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Output {
    /// Sway force, N, body axes (positive to starboard).
    pub y_n: f64,
    /// Yaw moment, N m (positive bow to starboard).
    pub n_nm: f64,
    pub eta0: f64,
    /// eta0 above eta0max.
    pub outside: bool,
}

/// eta0max = 2 (1 + 2k / (B/T)).
pub fn eta0_max(slope: f64, beam_m: f64, draught_m: f64) -> f64 {
    2.0 * (1.0 + 2.0 * slope / (beam_m / draught_m))
}

pub fn force(i: &Input, sloped_factors: bool, policy: ValidityPolicy) -> Output {
    let k = if sloped_factors { i.slope } else { 0.0 };
    let eta_max = eta0_max(k, i.beam_m, i.draught_m);
    let raw = if i.distance_to_toe_m > 0.0 {
        i.beam_m / i.distance_to_toe_m
    } else {
        f64::INFINITY
    };
    let outside = raw > eta_max;
    let eta0 = match policy {
        ValidityPolicy::Clamp => raw.min(eta_max),
        // Even extrapolating, a ship at or beyond the toe is at the wall.
        ValidityPolicy::Extrapolate => raw.min(1e3 * eta_max),
    };
    if !i.depth_m.is_finite() {
        return Output {
            eta0,
            outside,
            ..Output::default()
        };
    }
    let fn2 = i.speed_m_s * i.speed_m_s / (G * i.lpp_m);
    let fnl = fn2.sqrt();
    let th = i.draught_m / i.depth_m;
    let mut y = (0.0926 + 0.372 * th * th) * fn2 * eta0;
    let mut n = -(0.0025 + 0.0755 * th * th) * fn2 * eta0;
    if k != 0.0 {
        let k3 = k * k * k;
        y *= 1.0 + 0.377 * eta0 * k + 19.53 * fnl * k + 0.0673 * k3 - 0.0988 * th * k3;
        n *= 1.0 - 0.750 * eta0 * k + 81.8 * fnl * k + 0.0331 * k3 + 0.0195 * th * k3;
    }
    let scale = RHO_SEA * G * i.volume_m3;
    let s = i.side.sign();
    Output {
        y_n: s * y * scale,
        n_nm: s * n * scale * i.lpp_m,
        eta0,
        outside,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Thesis Table 4.3: H/T = 1.2, W0s = 80 m, Y0 = 25 m, bank to starboard.
    fn table_4_3(speed_m_s: f64, slope: f64) -> Input {
        Input {
            speed_m_s,
            lpp_m: 120.0,
            beam_m: 26.0,
            draught_m: 8.7,
            volume_m3: 19_000.8,
            depth_m: 10.44,
            distance_to_toe_m: 80.0 - 25.0,
            slope,
            side: Side::Starboard,
        }
    }

    /// README "Models and their sources", vertical bank rows.
    #[test]
    fn vertical_bank_14_11() {
        for (v, y, n) in [(2.0, 107.7e3, -2.023e6), (4.0, 430.8e3, -8.092e6)] {
            let o = force(&table_4_3(v, 0.0), false, ValidityPolicy::Clamp);
            assert!((o.eta0 - 0.4727).abs() < 1e-4);
            assert!((o.y_n - y).abs() < 0.002 * y, "{v}: {}", o.y_n);
            assert!((o.n_nm - n).abs() < 0.002 * n.abs(), "{v}: {}", o.n_nm);
            let cy = o.y_n / (0.5 * RHO_SEA * v * v * 120.0 * 8.7);
            assert!((cy - 0.0503).abs() < 2e-4, "{cy}");
            // Suction toward the bank, bow out.
            assert!(o.y_n > 0.0 && o.n_nm < 0.0 && !o.outside);
        }
    }

    /// README "Models and their sources", sloped rows (only with the factors asked for), and eta0max.
    #[test]
    fn sloped_bank_14_11() {
        for (k, y, n) in [(2.0, 378e3, -20.7e6), (3.0, 489e3, -31.5e6)] {
            let o = force(&table_4_3(2.0, k), true, ValidityPolicy::Clamp);
            assert!((o.y_n - y).abs() < 0.005 * y, "{k}: {}", o.y_n);
            assert!((o.n_nm - n).abs() < 0.005 * n.abs(), "{k}: {}", o.n_nm);
            // Without the option the slope does not change the force.
            let v = force(&table_4_3(2.0, k), false, ValidityPolicy::Clamp);
            assert_eq!(v, force(&table_4_3(2.0, 0.0), false, ValidityPolicy::Clamp));
        }
        for (k, want) in [(0.0, 2.000), (1.0, 3.338), (2.0, 4.677), (3.0, 6.015)] {
            assert!((eta0_max(k, 26.0, 8.7) - want).abs() < 1e-3);
        }
    }

    #[test]
    fn limits_and_mirror() {
        let at_rest = force(&table_4_3(0.0, 0.0), false, ValidityPolicy::Clamp);
        assert_eq!((at_rest.y_n, at_rest.n_nm), (0.0, 0.0));
        let mut far = table_4_3(4.0, 0.0);
        far.distance_to_toe_m = 1e6;
        let f = force(&far, false, ValidityPolicy::Clamp);
        let near = force(&table_4_3(4.0, 0.0), false, ValidityPolicy::Clamp);
        assert!(f.y_n.abs() < 1e-4 * near.y_n.abs());
        let mut port = table_4_3(4.0, 0.0);
        port.side = Side::Port;
        let p = force(&port, false, ValidityPolicy::Clamp);
        assert_eq!((p.y_n, p.n_nm), (-near.y_n, -near.n_nm));
        // Against the wall: clamp holds eta0 at eta0max, the exceedance is flagged.
        let mut wall = table_4_3(4.0, 0.0);
        wall.distance_to_toe_m = 5.0;
        let c = force(&wall, false, ValidityPolicy::Clamp);
        assert!(c.outside && c.eta0 == 2.0);
        let e = force(&wall, false, ValidityPolicy::Extrapolate);
        assert!(e.y_n > c.y_n);
    }
}
