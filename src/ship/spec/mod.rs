//! The ship file: a TOML description of one ship, so that users add ships without recompiling.
//! This module holds the file's shape (serde, unknown keys rejected) and its validation; the
//! model built from it is [`super::Ship`]. `narrows ships --export NAME` writes a bundled file as
//! a template; README.md ("Ship files") documents every field.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

mod validate;

use super::four_quadrant::Fit;
use super::rudder::RudderSpec;
use crate::error::InputError;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShipFile {
    /// Short name, as `--ship NAME` takes it.
    pub name: String,
    #[serde(default)]
    pub description: String,
    /// Where the numbers come from.
    #[serde(default)]
    pub source: String,
    pub particulars: Particulars,
    pub mass: MassSpec,
    pub design: DesignSpec,
    pub propeller: PropellerSpec,
    #[serde(default)]
    pub rudder: RudderSpec,
    pub hull: HullSpec,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Particulars {
    pub lpp_m: f64,
    pub beam_m: f64,
    /// Mean draught at rest, m.
    pub draught_m: f64,
    /// Static trim T_aft - T_fwd, m (positive by the stern).
    #[serde(default)]
    pub trim_m: f64,
    pub block_coefficient: f64,
    /// Displacement volume, m^3; default Cb L B T.
    #[serde(default)]
    pub displacement_m3: Option<f64>,
}

/// Mass, centre of gravity and yaw inertia.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum MassSpec {
    /// m = rho * displacement; Izz about the CG from the radius of gyration.
    Particulars {
        /// Longitudinal CG, m forward of midship.
        xg_m: f64,
        /// Yaw radius of gyration about the CG, m.
        kzz_m: f64,
    },
    /// Non-dimensional, in the hull's prime system: m', Iz' about midship, x'G = xG/L.
    Prime { m: f64, iz: f64, xg: f64 },
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DesignSpec {
    /// Design (test) speed, knots: the speed of the self-propelled design condition.
    pub speed_kn: f64,
    /// Design propeller revolutions, rpm. Give it when the resistance is calibrated; leave it
    /// out when the resistance is known and the rpm is to be solved.
    #[serde(default)]
    pub rpm: Option<f64>,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PropellerSpec {
    pub diameter_m: f64,
    pub thrust_deduction: f64,
    pub max_rpm: f64,
    /// Engine order rate limit, rpm per second.
    pub rpm_rate_rpm_per_s: f64,
    pub model: PropellerModelSpec,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum PropellerModelSpec {
    /// Thesis eqs 2.9-2.10.
    FourQuadrant {
        wake_fraction: f64,
        #[serde(default)]
        fit: Option<Fit>,
    },
    /// Yasukawa & Yoshimura (2015): KT = k0 + k1 J + k2 J^2, wake changing with drift.
    Mmg {
        wake_fraction_straight: f64,
        kt: [f64; 3],
        /// x'P, propeller position over L.
        xp_prime: f64,
        c1: f64,
        c2_plus: f64,
        c2_minus: f64,
    },
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum HullSpec {
    Polynomial(PolynomialSpec),
    Mmg(MmgSpec),
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PrimeSystem {
    /// Thesis: X' = X/(0.5 rho V^2 L T), N' = N/(0.5 rho V^2 L^2 T), m' = m/(0.5 rho L^2 T).
    Lt,
    /// Chislett & Strom-Tejsen "prime-I" (Fossen): X' = X/(0.5 rho U^2 L^2), m' = m/(0.5 rho L^3).
    L2,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum VelocityForm {
    /// u' = u/V (the thesis).
    Absolute,
    /// u' = (u - U0)/V, a perturbation about the reference speed U0 (Fossen's Mariner).
    Perturbation,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CoriolisForm {
    /// Only the rigid-body terms on the left (README "Models and their sources", eq 2.1 with `+ m u r`
    /// restored); the coefficients are hydrodynamic.
    RigidBodyOnLeft,
    /// The coefficients are total: they already contain the rigid-body Coriolis terms
    /// (Fossen's Xrv = m', Yr and Nr totals), so the equations add none.
    InCoefficients,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TrimCorrection {
    /// Inoue, Hirano & Kijima (1981): b1 = 2/3, b2 = 0.8, b3 = -0.27 Y'v0/N'v0, b4 = 0.3.
    Inoue1981,
    None,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum AddedMassSpec {
    /// Thesis eq 2.8 (multiplicative reading, README "Models and their sources"). A struct variant, so
    /// that unknown keys beside `kind` are refused.
    ThesisEq28 {},
    /// Acceleration derivatives in the hull's prime system, with their usual (negative) signs.
    Prime {
        xudot: f64,
        yvdot: f64,
        yrdot: f64,
        nvdot: f64,
        nrdot: f64,
    },
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum ResistanceSpec {
    /// Thesis: X'uu = -C_TL m' (README "Models and their sources", note a); the design rpm is solved.
    CTl { c_tl: f64 },
    /// R = k u|u| with k solved so that the design speed at the design rpm is self-propelled.
    Calibrated {},
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PolynomialSpec {
    pub prime_system: PrimeSystem,
    pub velocity: VelocityForm,
    /// U0 for `velocity = "perturbation"`, knots.
    #[serde(default)]
    pub reference_speed_kn: Option<f64>,
    pub coriolis: CoriolisForm,
    /// +1 if a positive published rudder angle turns the ship to starboard (the thesis), -1 if
    /// to port (Fossen's Mariner). narrows's rudder angle is positive to starboard; terms odd in
    /// the rudder angle are multiplied by this sign on loading.
    pub published_rudder_sign: i8,
    #[serde(default = "trim_none")]
    pub trim_correction: TrimCorrection,
    /// K_R, the rudder-area factor on every rudder term.
    #[serde(default = "one")]
    pub rudder_area_factor: f64,
    pub added_mass: AddedMassSpec,
    pub resistance: ResistanceSpec,
    /// Laboratory adjustment factors kappa by coefficient (`Yv = 1.2`, `Nvdd = 0.8`).
    #[serde(default)]
    pub kappa: BTreeMap<String, f64>,
    /// Coefficients by monomial: letters u, v, r, d (rudder angle), or "0" for a constant.
    #[serde(rename = "X", default)]
    pub x: BTreeMap<String, f64>,
    #[serde(rename = "Y")]
    pub y: BTreeMap<String, f64>,
    #[serde(rename = "N")]
    pub n: BTreeMap<String, f64>,
}

fn trim_none() -> TrimCorrection {
    TrimCorrection::None
}
fn one() -> f64 {
    1.0
}

/// MMG standard model coefficients (Yasukawa & Yoshimura 2015), prime system L d.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MmgSpec {
    pub mx: f64,
    pub my: f64,
    pub jz: f64,
    pub r0: f64,
    pub xvv: f64,
    pub xvr: f64,
    pub xrr: f64,
    pub xvvvv: f64,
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
    /// How the hull forces are formed: `whole_speed` (the default) or `standard`.
    #[serde(default)]
    pub formulation: MmgFormulation,
    /// Cross-flow drag of the whole-speed hull; when left out, fitted to the cubic terms above
    /// (see [`crate::ship::mmg::crossflow::CrossFlow::fit`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub crossflow: Option<CrossFlowSpec>,
    pub rudder: MmgRudderSpec,
}

/// How an MMG hull's forces are formed (see [`crate::ship::mmg::hull`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MmgFormulation {
    /// Finite at every speed, ahead and astern: linear terms on u (not U) and the nonlinear
    /// terms as cross-flow drag (Yoshimura, Nakao & Ishibashi 2009).
    #[default]
    WholeSpeed,
    /// Yasukawa & Yoshimura (2015) eq 8 as published: v' = v/U, r' = r L/U, for manoeuvring
    /// speeds ahead.
    Standard,
}

/// Cross-flow drag coefficients (C_D and C_r of sway and of yaw).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CrossFlowSpec {
    pub cd_y: f64,
    pub cr_y: f64,
    pub cd_n: f64,
    pub cr_n: f64,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MmgRudderSpec {
    pub area_m2: f64,
    pub height_m: f64,
    pub tr: f64,
    pub ah: f64,
    pub xh_prime: f64,
    pub xr_prime: f64,
    pub gamma_minus: f64,
    pub gamma_plus: f64,
    pub lr_prime: f64,
    pub epsilon: f64,
    pub kappa: f64,
    pub f_alpha: f64,
}

/// Exponents of a monomial key: (u, v, r, d).
pub type Exponents = (u8, u8, u8, u8);

/// Parse a coefficient key such as `vvr`, `dvv` or `0` into exponents.
pub fn parse_monomial(key: &str) -> Option<Exponents> {
    if key == "0" {
        return Some((0, 0, 0, 0));
    }
    if key.is_empty() {
        return None;
    }
    let mut e = (0u8, 0u8, 0u8, 0u8);
    for c in key.chars() {
        match c {
            'u' => e.0 += 1,
            'v' => e.1 += 1,
            'r' => e.2 += 1,
            'd' => e.3 += 1,
            _ => return None,
        }
    }
    if e.0 + e.1 + e.2 + e.3 > 4 {
        return None;
    }
    Some(e)
}

/// The linear derivatives a polynomial hull cannot do without.
pub const REQUIRED_LINEAR: [(&str, &str); 6] = [
    ("Y", "v"),
    ("Y", "r"),
    ("Y", "d"),
    ("N", "v"),
    ("N", "r"),
    ("N", "d"),
];

impl ShipFile {
    /// Parse and validate a ship file's text. `source` names it in errors.
    pub fn parse(text: &str, source: &str) -> Result<Self, InputError> {
        let file: ShipFile = toml::from_str(text).map_err(|e| {
            InputError::from_toml(
                text,
                source,
                &e,
                "correct the key or value; `narrows ships --export thesis` writes a complete template",
            )
        })?;
        file.validate(source)?;
        Ok(file)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn monomials() {
        assert_eq!(parse_monomial("vvr"), Some((0, 2, 1, 0)));
        assert_eq!(parse_monomial("dvv"), parse_monomial("vvd"));
        assert_eq!(parse_monomial("0"), Some((0, 0, 0, 0)));
        assert_eq!(parse_monomial("vx"), None);
        assert_eq!(parse_monomial("vvvvv"), None);
        assert_eq!(parse_monomial(""), None);
    }
}
