//! Ship-to-ship interaction: the pair's geometry from the two ships' states, the model's
//! forces on both, and the blockage one ship adds to the other's squat (README "Models and their sources",
//! thesis section 3).
//!
//! A pair is classified by the angle between the headings: within [`PARALLEL_TOLERANCE_DEG`] of
//! the same direction it is an overtaking, within it of opposite directions an encounter, and
//! otherwise a crossing, for which Varyani's generic equations have no form (no force; counted
//! in the run's pair statistics). Choices:
//! - The stagger is measured along each ship's own heading in an encounter, and along the mean
//!   heading in an overtaking; the separation Sp is the lateral distance of the other ship's
//!   midship from the ship's own centreline, perpendicular to its own heading, over its own
//!   length.
//! - H/T is the local depth over the ship's static draught (thesis chapter 3: the tank models
//!   were free to heave and pitch, so squat is in the regression already).
//! - The speeds are the speeds through the water, sqrt(u^2 + v^2). The faster ship of a
//!   parallel pair is the overtaking ship 1 (the one behind on a tie).
//! - Beyond |xi'| = [`XI_MAX`] or Sp/L beyond the far taper the pair has no force.
//! - A zero speed gives zero force: q = 0.5 rho V1 V2 B T (the moored-ship form of Varyani &
//!   Vantorre 2006, with the passer's speed squared, is not implemented).

pub mod colreg;
pub mod domain;
pub mod varyani;

use serde::{Deserialize, Serialize};

use self::varyani::{Choices, Ratios};
use crate::units::RHO_SEA;
use crate::validity::ValidityPolicy;

/// The ship-to-ship model a run uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "snake_case")]
pub enum ShipShipModel {
    None,
    /// Varyani's generic equations (the default).
    #[default]
    Varyani,
}

pub const PARALLEL_TOLERANCE_DEG: f64 = 30.0;
/// Pairs further apart in stagger than this have no force (the profiles are below 1e-5 there).
pub const XI_MAX: f64 = 4.0;

/// One ship of a pair, as the pair needs it: SI units, earth frame (x north, y east, psi from
/// north, clockwise).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hull {
    pub x: f64,
    pub y: f64,
    pub psi: f64,
    /// Speed through the water, m/s.
    pub speed: f64,
    pub lpp: f64,
    pub beam: f64,
    pub draught: f64,
    /// Local depth, m.
    pub depth: f64,
    /// sin and cos of `psi`, kept with it (a pair's geometry needs them many times).
    pub sin_psi: f64,
    pub cos_psi: f64,
}

impl Hull {
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        x: f64,
        y: f64,
        psi: f64,
        speed: f64,
        lpp: f64,
        beam: f64,
        draught: f64,
        depth: f64,
    ) -> Hull {
        let (sin_psi, cos_psi) = psi.sin_cos();
        Hull {
            x,
            y,
            psi,
            speed,
            lpp,
            beam,
            draught,
            depth,
            sin_psi,
            cos_psi,
        }
    }
    pub fn forward(&self) -> (f64, f64) {
        (self.cos_psi, self.sin_psi)
    }
    pub fn starboard(&self) -> (f64, f64) {
        (-self.sin_psi, self.cos_psi)
    }
    /// cos(psi_a - psi_b) from the kept sines and cosines.
    pub fn cos_between(&self, other: &Hull) -> f64 {
        self.cos_psi * other.cos_psi + self.sin_psi * other.sin_psi
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Kind {
    Encounter,
    Overtaking,
    Crossing,
}

/// The interaction on one ship of a pair.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Effect {
    /// Sway force, N, body axes (positive to starboard).
    pub y_n: f64,
    /// Yaw moment, N m (positive bow to starboard).
    pub n_nm: f64,
    /// The stagger xi' of the pair (for ship 1 of an overtaking, before the C3 mirroring).
    pub xi: f64,
    pub cy: f64,
    pub cn: f64,
    /// Which of the ratios (h/T, Sp/L, L1/L2, speed ratio) were outside the model's box.
    pub outside: [bool; 4],
}

/// Both ships' interaction: `a` and `b` in the order given.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pair {
    pub kind: Kind,
    pub a: Effect,
    pub b: Effect,
    /// In an overtaking, whether `a` is the overtaking ship.
    pub a_overtakes: bool,
}

fn dot(p: (f64, f64), q: (f64, f64)) -> f64 {
    p.0 * q.0 + p.1 * q.1
}

/// Classify a pair by its headings.
pub fn classify(a: &Hull, b: &Hull) -> Kind {
    let c = a.cos_between(b);
    let tol = PARALLEL_TOLERANCE_DEG.to_radians().cos();
    if c >= tol {
        Kind::Overtaking
    } else if c <= -tol {
        Kind::Encounter
    } else {
        Kind::Crossing
    }
}

/// The fraction of `a`'s length alongside `b` (1 with midships level, 0 once bow meets
/// stern), used to weigh the other ship's section in the blockage.
pub fn alongside_fraction(a: &Hull, b: &Hull) -> f64 {
    let along = dot((b.x - a.x, b.y - a.y), a.forward()).abs();
    (1.0 - along / (0.5 * (a.lpp + b.lpp))).clamp(0.0, 1.0)
}

/// Lateral distance from `a`'s centreline to `b`, m (positive: `b` to starboard of `a`).
pub fn lateral(a: &Hull, b: &Hull) -> f64 {
    dot((b.x - a.x, b.y - a.y), a.starboard())
}

/// Varyani's forces on both ships of a pair, or None when out of range or crossing.
pub fn varyani(a: &Hull, b: &Hull, c: &Choices, policy: ValidityPolicy) -> Option<Pair> {
    let kind = classify(a, b);
    let half = 0.5 * (a.lpp + b.lpp);
    let (lat_a, lat_b) = (lateral(a, b), lateral(b, a));
    let ratios = |own: &Hull, other: &Hull, lat: f64, speed_ratio: f64| Ratios {
        h_over_t: own.depth / own.draught,
        sp_over_l: lat.abs() / own.lpp,
        l1_over_l2: own.lpp / other.lpp,
        speed_ratio,
    };
    let far = varyani::FAR_TAPER_SP_OVER_L.1;
    if lat_a.abs() / a.lpp >= far && lat_b.abs() / b.lpp >= far {
        return None;
    }
    // q = 0.5 rho V1 V2 B T (eq 3.13): a ship at rest feels nothing and causes nothing; the
    // ratios (0/0) are never formed.
    if a.speed * b.speed == 0.0 {
        return (kind != Kind::Crossing).then_some(Pair {
            kind,
            a: Effect::default(),
            b: Effect::default(),
            a_overtakes: kind == Kind::Overtaking && a.speed > b.speed,
        });
    }
    let q = |own: &Hull| 0.5 * RHO_SEA * a.speed * b.speed * own.beam * own.draught;
    // C1: s = +1 when the other ship is to port (0 dead ahead or astern, where the force,
    // odd in the offset, vanishes).
    let side = |lat: f64| {
        if lat < 0.0 {
            1.0
        } else if lat > 0.0 {
            -1.0
        } else {
            0.0
        }
    };
    let effect = |own: &Hull, lat: f64, xi: f64, cy: f64, cn: f64, taper: f64, out| Effect {
        y_n: side(lat) * cy * q(own) * taper,
        n_nm: side(lat) * cn * q(own) * own.lpp * taper,
        xi,
        cy,
        cn,
        outside: out,
    };
    match kind {
        Kind::Crossing => None,
        Kind::Encounter => {
            let xi_a = -dot((b.x - a.x, b.y - a.y), a.forward()) / half;
            let xi_b = -dot((a.x - b.x, a.y - b.y), b.forward()) / half;
            if xi_a.abs() > XI_MAX && xi_b.abs() > XI_MAX {
                return None;
            }
            let ra = ratios(a, b, lat_a, b.speed / a.speed);
            let rb = ratios(b, a, lat_b, a.speed / b.speed);
            let (out_a, va, ta) = ra.apply(&varyani::encounter::BOX, policy);
            let (out_b, vb, tb) = rb.apply(&varyani::encounter::BOX, policy);
            let (cya, cna) = varyani::encounter::coefficients(xi_a, &va, c);
            let (cyb, cnb) = varyani::encounter::coefficients(xi_b, &vb, c);
            Some(Pair {
                kind,
                a: effect(a, lat_a, xi_a, cya, cna, ta, out_a),
                b: effect(b, lat_b, xi_b, cyb, cnb, tb, out_b),
                a_overtakes: false,
            })
        }
        Kind::Overtaking => {
            let (fa, fb) = (a.forward(), b.forward());
            let m = (fa.0 + fb.0, fa.1 + fb.1);
            let norm = (m.0 * m.0 + m.1 * m.1).sqrt();
            let m = (m.0 / norm, m.1 / norm);
            let ahead_of_b = dot((a.x - b.x, a.y - b.y), m);
            let a_overtakes = a.speed > b.speed || (a.speed == b.speed && ahead_of_b <= 0.0);
            let (s1, s2, lat1, lat2) = if a_overtakes {
                (a, b, lat_a, lat_b)
            } else {
                (b, a, lat_b, lat_a)
            };
            let xi = dot((s1.x - s2.x, s1.y - s2.y), m) / half;
            if xi.abs() > XI_MAX {
                return None;
            }
            let ratio = s1.speed / s2.speed;
            let r1 = Ratios {
                l1_over_l2: s1.lpp / s2.lpp,
                ..ratios(s1, s2, lat1, ratio)
            };
            let r2 = Ratios {
                l1_over_l2: s1.lpp / s2.lpp,
                ..ratios(s2, s1, lat2, ratio)
            };
            let (out1, v1, t1) = r1.apply(&varyani::overtaking::BOX, policy);
            let (out2, v2, t2) = r2.apply(&varyani::overtaking::BOX, policy);
            let k = varyani::overtaking::coefficients(xi, &v1, &v2, c);
            let e1 = effect(s1, lat1, xi, k.cy1, k.cn1, t1, out1);
            let e2 = effect(s2, lat2, xi, k.cy2, k.cn2, t2, out2);
            let (ea, eb) = if a_overtakes { (e1, e2) } else { (e2, e1) };
            Some(Pair {
                kind,
                a: ea,
                b: eb,
                a_overtakes,
            })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn hull(x: f64, y: f64, psi: f64, speed: f64) -> Hull {
        Hull::new(x, y, psi, speed, 120.0, 26.0, 8.7, 10.44)
    }

    /// Table 4.4 geometry: the encounter is symmetric, both ships feel the same.
    #[test]
    fn encounter_is_symmetric() {
        let pi = std::f64::consts::PI;
        for x in [-200.0, -120.0, -50.0, 0.0, 60.0, 150.0] {
            let a = hull(x, 120.0, pi, 5.0);
            let b = hull(-x, 0.0, 0.0, 5.0);
            let p = varyani(&a, &b, &Choices::default(), ValidityPolicy::Clamp).unwrap();
            assert_eq!(p.kind, Kind::Encounter);
            assert!((p.a.xi - p.b.xi).abs() < 1e-9, "{x}");
            assert!((p.a.y_n - p.b.y_n).abs() < 1e-6 * p.a.y_n.abs().max(1.0));
            assert!((p.a.n_nm - p.b.n_nm).abs() < 1e-6 * p.a.n_nm.abs().max(1.0));
        }
        // Midships level: suction toward the other ship. Ship b (heading north, a to its
        // east) is pulled to starboard.
        let p = varyani(
            &hull(0.0, 120.0, pi, 5.0),
            &hull(0.0, 0.0, 0.0, 5.0),
            &Choices::default(),
            ValidityPolicy::Clamp,
        )
        .unwrap();
        assert!(p.b.y_n > 0.0 && p.a.y_n > 0.0);
    }

    /// Mirror the pair across the track: sway force and yaw moment flip sign.
    #[test]
    fn mirror_flips_sway_and_yaw() {
        for (kind_psi, speeds) in [(std::f64::consts::PI, (5.0, 5.0)), (0.0, (8.0, 5.0))] {
            for x in [-200.0, -80.0, 0.0, 90.0] {
                let a = hull(x, 120.0, kind_psi, speeds.0);
                let b = hull(0.0, 0.0, 0.0, speeds.1);
                let am = hull(x, -120.0, -kind_psi, speeds.0);
                let bm = hull(0.0, 0.0, 0.0, speeds.1);
                let c = Choices::default();
                let p = varyani(&a, &b, &c, ValidityPolicy::Clamp).unwrap();
                let m = varyani(&am, &bm, &c, ValidityPolicy::Clamp).unwrap();
                for (e, f) in [(p.a, m.a), (p.b, m.b)] {
                    assert!((e.y_n + f.y_n).abs() < 1e-6 * e.y_n.abs().max(1.0), "{x}");
                    assert!(
                        (e.n_nm + f.n_nm).abs() < 1e-6 * e.n_nm.abs().max(1.0),
                        "{x}"
                    );
                }
            }
        }
    }

    #[test]
    fn limits() {
        let c = Choices::default();
        // A ship at rest feels nothing (q = 0.5 rho V1 V2 B T).
        let p = varyani(
            &hull(0.0, 120.0, 0.0, 0.0),
            &hull(0.0, 0.0, 0.0, 5.0),
            &c,
            ValidityPolicy::Clamp,
        )
        .unwrap();
        assert_eq!((p.a.y_n, p.b.y_n, p.a.n_nm, p.b.n_nm), (0.0, 0.0, 0.0, 0.0));
        // Both at rest, or one stopped under extrapolate: zero, never NaN.
        for (va, vb, pol) in [
            (0.0, 0.0, ValidityPolicy::Clamp),
            (0.0, 5.0, ValidityPolicy::Extrapolate),
        ] {
            let p = varyani(
                &hull(0.0, 120.0, 0.0, va),
                &hull(10.0, 0.0, 0.0, vb),
                &c,
                pol,
            )
            .unwrap();
            assert_eq!((p.a.y_n, p.b.y_n, p.a.n_nm, p.b.n_nm), (0.0, 0.0, 0.0, 0.0));
        }
        // In line ahead (no lateral offset) there is no sideways force, and it grows smoothly
        // with the offset.
        for pol in [ValidityPolicy::Clamp, ValidityPolicy::Extrapolate] {
            let inline = varyani(
                &hull(-150.0, 0.0, 0.0, 8.0),
                &hull(0.0, 0.0, 0.0, 5.0),
                &c,
                pol,
            )
            .unwrap();
            assert_eq!((inline.a.y_n, inline.b.y_n), (0.0, 0.0));
        }
        let off = |y: f64| {
            varyani(
                &hull(-150.0, y, 0.0, 8.0),
                &hull(0.0, 0.0, 0.0, 5.0),
                &c,
                ValidityPolicy::Clamp,
            )
            .unwrap()
            .b
            .y_n
        };
        assert!((off(0.1) / off(0.2) - 0.5).abs() < 1e-3);
        // A distant ship gives vanishing force, abeam or far ahead.
        let near = varyani(
            &hull(0.0, 120.0, 0.0, 8.0),
            &hull(0.0, 0.0, 0.0, 5.0),
            &c,
            ValidityPolicy::Clamp,
        )
        .unwrap();
        let far_abeam = varyani(
            &hull(0.0, 470.0, 0.0, 8.0),
            &hull(0.0, 0.0, 0.0, 5.0),
            &c,
            ValidityPolicy::Clamp,
        )
        .unwrap();
        assert!(far_abeam.b.y_n.abs() < 0.01 * near.b.y_n.abs());
        assert!(
            varyani(
                &hull(0.0, 500.0, 0.0, 8.0),
                &hull(0.0, 0.0, 0.0, 5.0),
                &c,
                ValidityPolicy::Clamp
            )
            .is_none()
        );
        assert!(
            varyani(
                &hull(-2000.0, 120.0, 0.0, 8.0),
                &hull(0.0, 0.0, 0.0, 5.0),
                &c,
                ValidityPolicy::Clamp
            )
            .is_none()
        );
        // Crossing: no model.
        assert_eq!(
            classify(&hull(0.0, 0.0, 1.57, 5.0), &hull(0.0, 0.0, 0.0, 5.0)),
            Kind::Crossing
        );
    }

    #[test]
    fn the_faster_ship_overtakes_whichever_order() {
        let a = hull(-100.0, 120.0, 0.0, 8.0);
        let b = hull(0.0, 0.0, 0.0, 5.0);
        let c = Choices::default();
        let p = varyani(&a, &b, &c, ValidityPolicy::Clamp).unwrap();
        let q = varyani(&b, &a, &c, ValidityPolicy::Clamp).unwrap();
        assert!(p.a_overtakes && !q.a_overtakes);
        assert_eq!((p.a, p.b), (q.b, q.a));
    }

    #[test]
    fn alongside() {
        let a = hull(0.0, 0.0, 0.0, 5.0);
        assert_eq!(alongside_fraction(&a, &hull(0.0, 100.0, 0.0, 5.0)), 1.0);
        assert_eq!(alongside_fraction(&a, &hull(120.0, 100.0, 0.0, 5.0)), 0.0);
        assert!((alongside_fraction(&a, &hull(-60.0, 100.0, 0.0, 5.0)) - 0.5).abs() < 1e-12);
    }
}
