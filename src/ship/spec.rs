//! The ship file: a TOML description of one ship, so that users add ships without recompiling.
//! This module holds the file's shape (serde, unknown keys rejected) and its validation; the
//! model built from it is [`super::Ship`]. `narrows ships --export NAME` writes a bundled file as
//! a template; README.md ("Ship files") documents every field.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use super::four_quadrant::Fit;
use super::rudder::RudderSpec;
use crate::error::{Checker, InputError};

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
    /// Only the rigid-body terms on the left (formulas.md section 1, eq 2.1 with `+ m u r`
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
    /// Thesis eq 2.8 (multiplicative reading, formulas.md section 5).
    ThesisEq28,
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
    /// Thesis: X'uu = -C_TL m' (formulas.md section 3, note a); the design rpm is solved.
    CTl { c_tl: f64 },
    /// R = k u|u| with k solved so that the design speed at the design rpm is self-propelled.
    Calibrated,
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
    pub rudder: MmgRudderSpec,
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

    pub fn validate(&self, source: &str) -> Result<(), InputError> {
        let c = Checker { source };
        if self.name.trim().is_empty() {
            return Err(InputError::new(
                source,
                "name",
                "is empty",
                "give the ship a name",
            ));
        }
        let p = &self.particulars;
        c.positive("particulars.lpp_m", p.lpp_m)?;
        c.positive("particulars.beam_m", p.beam_m)?;
        c.positive("particulars.draught_m", p.draught_m)?;
        c.finite("particulars.trim_m", p.trim_m)?;
        c.within(
            "particulars.block_coefficient",
            p.block_coefficient,
            0.3,
            1.0,
        )?;
        if let Some(v) = p.displacement_m3 {
            c.positive("particulars.displacement_m3", v)?;
        }
        if p.beam_m >= p.lpp_m {
            return Err(InputError::new(
                source,
                "particulars.beam_m",
                format!(
                    "beam {} m is not less than the length {} m",
                    p.beam_m, p.lpp_m
                ),
                "check the length and beam (they are in metres)",
            ));
        }
        match self.mass {
            MassSpec::Particulars { xg_m, kzz_m } => {
                c.within("mass.xg_m", xg_m, -0.5 * p.lpp_m, 0.5 * p.lpp_m)?;
                c.positive("mass.kzz_m", kzz_m)?;
            }
            MassSpec::Prime { m, iz, xg } => {
                c.positive("mass.m", m)?;
                c.positive("mass.iz", iz)?;
                c.within("mass.xg", xg, -0.5, 0.5)?;
            }
        }
        c.positive("design.speed_kn", self.design.speed_kn)?;
        if let Some(rpm) = self.design.rpm {
            c.positive("design.rpm", rpm)?;
        }
        let pr = &self.propeller;
        c.positive("propeller.diameter_m", pr.diameter_m)?;
        c.within("propeller.thrust_deduction", pr.thrust_deduction, 0.0, 0.9)?;
        c.positive("propeller.max_rpm", pr.max_rpm)?;
        c.positive("propeller.rpm_rate_rpm_per_s", pr.rpm_rate_rpm_per_s)?;
        if let Some(rpm) = self.design.rpm
            && rpm > pr.max_rpm
        {
            return Err(InputError::new(
                source,
                "design.rpm",
                format!("{rpm} rpm is above propeller.max_rpm = {}", pr.max_rpm),
                "raise propeller.max_rpm or lower design.rpm",
            ));
        }
        match pr.model {
            PropellerModelSpec::FourQuadrant { wake_fraction, fit } => {
                c.within("propeller.model.wake_fraction", wake_fraction, 0.0, 0.9)?;
                if let Some(f) = fit {
                    for (k, v) in [
                        ("ct0", f.ct0),
                        ("cct", f.cct),
                        ("cst", f.cst),
                        ("ccct", f.ccct),
                        ("csst", f.csst),
                    ] {
                        c.finite(&format!("propeller.model.fit.{k}"), v)?;
                    }
                    c.within("propeller.model.fit.cb_switch", f.cb_switch, 0.0, 1.0)?;
                }
            }
            PropellerModelSpec::Mmg {
                wake_fraction_straight,
                kt,
                xp_prime,
                c1,
                c2_plus,
                c2_minus,
            } => {
                c.within(
                    "propeller.model.wake_fraction_straight",
                    wake_fraction_straight,
                    0.0,
                    0.9,
                )?;
                for (i, k) in kt.iter().enumerate() {
                    c.finite(&format!("propeller.model.kt[{i}]"), *k)?;
                }
                c.positive("propeller.model.kt[0]", kt[0])?;
                c.within("propeller.model.xp_prime", xp_prime, -0.5, 0.5)?;
                c.non_negative("propeller.model.c1", c1)?;
                c.positive("propeller.model.c2_plus", c2_plus)?;
                c.positive("propeller.model.c2_minus", c2_minus)?;
            }
        }
        let r = &self.rudder;
        c.within("rudder.max_deg", r.max_deg, 1.0, 90.0)?;
        c.positive("rudder.rate_deg_s", r.rate_deg_s)?;
        c.within("rudder.dead_band_deg", r.dead_band_deg, 0.0, r.max_deg)?;
        c.positive("rudder.time_lag_s", r.time_lag_s)?;
        match &self.hull {
            HullSpec::Polynomial(h) => h.validate(&c, self.design.rpm.is_some()),
            HullSpec::Mmg(h) => {
                if !matches!(pr.model, PropellerModelSpec::Mmg { .. }) {
                    return Err(InputError::new(
                        source,
                        "propeller.model.kind",
                        "an MMG hull needs the MMG propeller (its rudder inflow uses KT and J)",
                        "set propeller.model.kind = \"mmg\" with its coefficients",
                    ));
                }
                h.validate(&c)
            }
        }
    }
}

impl PolynomialSpec {
    fn validate(&self, c: &Checker, has_design_rpm: bool) -> Result<(), InputError> {
        let src = c.source;
        if self.velocity == VelocityForm::Perturbation {
            match self.reference_speed_kn {
                Some(v) => {
                    c.positive("hull.reference_speed_kn", v)?;
                }
                None => {
                    return Err(InputError::new(
                        src,
                        "hull.reference_speed_kn",
                        "is required with velocity = \"perturbation\"",
                        "give the speed U0 the coefficients were linearised about, in knots",
                    ));
                }
            }
        }
        if self.published_rudder_sign != 1 && self.published_rudder_sign != -1 {
            return Err(InputError::new(
                src,
                "hull.published_rudder_sign",
                format!("{} is neither 1 nor -1", self.published_rudder_sign),
                "use 1 if a positive published rudder angle turns to starboard, -1 if to port",
            ));
        }
        c.positive("hull.rudder_area_factor", self.rudder_area_factor)?;
        if let AddedMassSpec::Prime {
            xudot,
            yvdot,
            yrdot,
            nvdot,
            nrdot,
        } = self.added_mass
        {
            for (k, v) in [
                ("xudot", xudot),
                ("yvdot", yvdot),
                ("yrdot", yrdot),
                ("nvdot", nvdot),
                ("nrdot", nrdot),
            ] {
                c.finite(&format!("hull.added_mass.{k}"), v)?;
            }
        }
        match self.resistance {
            ResistanceSpec::CTl { c_tl } => {
                c.positive("hull.resistance.c_tl", c_tl)?;
                if has_design_rpm {
                    return Err(InputError::new(
                        src,
                        "design.rpm",
                        "is given together with a known resistance (hull.resistance.kind = \"c_tl\"); \
                         one of them must be left to the self-propulsion calibration",
                        "remove design.rpm (it is solved), or set hull.resistance.kind = \"calibrated\"",
                    ));
                }
            }
            ResistanceSpec::Calibrated => {
                if !has_design_rpm {
                    return Err(InputError::new(
                        src,
                        "design.rpm",
                        "is required when hull.resistance.kind = \"calibrated\"",
                        "give the design rpm, or a known resistance (kind = \"c_tl\")",
                    ));
                }
            }
        }
        for (force, mono) in REQUIRED_LINEAR {
            let table = if force == "Y" { &self.y } else { &self.n };
            let want = parse_monomial(mono);
            if !table.keys().any(|k| parse_monomial(k) == want) {
                return Err(InputError::new(
                    src,
                    format!("hull.{force}.{mono}"),
                    "is missing; a polynomial hull needs the linear derivatives Yv, Yr, Yd, Nv, Nr and Nd",
                    format!("add `{mono} = <value>` under [hull.{force}]"),
                ));
            }
        }
        for (key, v) in &self.kappa {
            let field = format!("hull.kappa.{key}");
            c.positive(&field, *v)?;
            let (force, mono) = key.split_at(key.chars().next().map_or(0, |ch| ch.len_utf8()));
            let table = match force {
                "X" => &self.x,
                "Y" => &self.y,
                "N" => &self.n,
                _ => {
                    return Err(InputError::new(
                        src,
                        field,
                        "does not start with X, Y or N",
                        "name the coefficient it multiplies, such as Yv or Nvdd",
                    ));
                }
            };
            let want = parse_monomial(mono);
            if want.is_none() || !table.keys().any(|k| parse_monomial(k) == want) {
                return Err(InputError::new(
                    src,
                    field,
                    format!("there is no coefficient hull.{force}.{mono} for it to multiply"),
                    "name an existing coefficient, such as Yv or Nvdd",
                ));
            }
        }
        for (force, table) in [("X", &self.x), ("Y", &self.y), ("N", &self.n)] {
            let mut seen: Vec<(Exponents, &str)> = Vec::new();
            for (key, v) in table {
                let field = format!("hull.{force}.{key}");
                c.finite(&field, *v)?;
                let Some(e) = parse_monomial(key) else {
                    return Err(InputError::new(
                        src,
                        field,
                        "is not a monomial of u, v, r and d (rudder angle) of order at most 4",
                        "name terms by their variables, such as vvr or d, or \"0\" for a constant",
                    ));
                };
                if force == "X" && e.0 > 0 && e.1 == 0 && e.2 == 0 && e.3 == 0 {
                    return Err(InputError::new(
                        src,
                        field,
                        "is a pure surge-speed term; narrows models resistance and thrust \
                         explicitly (hull.resistance and [propeller])",
                        "remove it and describe the resistance in hull.resistance",
                    ));
                }
                if let Some((_, other)) = seen.iter().find(|(x, _)| *x == e) {
                    return Err(InputError::new(
                        src,
                        field,
                        format!("names the same term as hull.{force}.{other}"),
                        "keep one of the two",
                    ));
                }
                seen.push((e, key));
            }
        }
        Ok(())
    }
}

impl MmgSpec {
    fn validate(&self, c: &Checker) -> Result<(), InputError> {
        c.non_negative("hull.mx", self.mx)?;
        c.non_negative("hull.my", self.my)?;
        c.non_negative("hull.jz", self.jz)?;
        c.non_negative("hull.r0", self.r0)?;
        for (k, v) in [
            ("xvv", self.xvv),
            ("xvr", self.xvr),
            ("xrr", self.xrr),
            ("xvvvv", self.xvvvv),
            ("yv", self.yv),
            ("yr", self.yr),
            ("yvvv", self.yvvv),
            ("yvvr", self.yvvr),
            ("yvrr", self.yvrr),
            ("yrrr", self.yrrr),
            ("nv", self.nv),
            ("nr", self.nr),
            ("nvvv", self.nvvv),
            ("nvvr", self.nvvr),
            ("nvrr", self.nvrr),
            ("nrrr", self.nrrr),
        ] {
            c.finite(&format!("hull.{k}"), v)?;
        }
        let r = &self.rudder;
        c.positive("hull.rudder.area_m2", r.area_m2)?;
        c.positive("hull.rudder.height_m", r.height_m)?;
        for (k, v) in [
            ("tr", r.tr),
            ("ah", r.ah),
            ("xh_prime", r.xh_prime),
            ("xr_prime", r.xr_prime),
            ("gamma_minus", r.gamma_minus),
            ("gamma_plus", r.gamma_plus),
            ("lr_prime", r.lr_prime),
            ("epsilon", r.epsilon),
            ("kappa", r.kappa),
            ("f_alpha", r.f_alpha),
        ] {
            c.finite(&format!("hull.rudder.{k}"), v)?;
        }
        c.positive("hull.rudder.f_alpha", r.f_alpha)?;
        c.positive("hull.rudder.epsilon", r.epsilon)?;
        Ok(())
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
