//! Squat: the sinkage and trim of a hull moving in shallow water (README "Models and their sources").
//!
//! Every formula takes the same [`Input`] (SI units; the Barrass forms convert to knots inside)
//! and gives a [`Squat`]: the mean sinkage and the dynamic trim, so the squat at the bow and at
//! the stern. Each declares its validity box, the ranges of its tank tests, and reports the
//! inputs found outside it as a [`Outside`] set.
//!
//! Choices, where the sources leave them open:
//! - Blockage S is the ship's midship section B T (plus that of every other ship in the same
//!   cross-section, thesis section 3) over the water's cross-section area. In open water the
//!   Barrass forms use Barrass's width of influence FB, S = B T / (FB H); the other formulas
//!   treat open water as unrestricted, as their authors do, so a passing ship adds blockage to
//!   them only inside a channel ([`blockage`]). A channel wider than FB is open water to Barrass
//!   (his rule): S never falls below the width-of-influence value.
//! - Formulas that give a single value (the maximum or the bow squat) are split into sinkage
//!   and trim in Hooft's (1974) proportions, S_max = (1.46 + 0.5) Vol/L^2 f ([`split_max`]).
//!   Barrass puts the maximum at the bow for Cb > 0.70, at the stern for Cb < 0.70, and level at
//!   0.70; the trim share is tapered linearly over [`barrass::TRIM_TAPER_CB`] so that it does not
//!   jump at Cb = 0.70.
//! - Under the clamp policy, speed is limited where a formula turns singular or meaningless
//!   outside its box: Fnh to [`FNH_SUBCRITICAL`] in the Fnh-based forms, V to Vcr in Romisch,
//!   and Barrass B3 deeper than its open-water box follows Tuck's depth dependence
//!   ([`barrass::deep_side_scale`]). The other inputs (Cb, L/B, B/T, H/T, S) are smooth in every
//!   formula and are evaluated as they stand; their exceedances are reported either way.
//!   Under extrapolate, Fnh is still capped at [`FNH_CAP`] so that the Tuck term stays finite.
//! - Deep water (infinite depth) gives no squat, and zero speed gives none.
//! - Trim is T_aft - T_fwd (positive by the stern), as the ship files give the static trim.

pub mod barrass;
pub mod eryuzlu;
pub mod huuska;
pub mod icorels;
pub mod romisch;
pub mod tuck_hooft;
pub mod yoshimura;

use serde::{Deserialize, Serialize};

use crate::units::G;
use crate::validity::ValidityPolicy;

/// The squat formulas, by name.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize, clap::ValueEnum,
)]
#[serde(rename_all = "snake_case")]
#[value(rename_all = "snake_case")]
pub enum Formula {
    /// Barrass (1979), PIANC form B1: Cb S2^(2/3) Vk^2.08 / 30.
    #[value(name = "barrass_1979")]
    #[serde(rename = "barrass_1979")]
    Barrass1979,
    /// Barrass & Derrett, B2: Cb S^0.81 Vk^2.08 / 20.
    BarrassDerrett,
    /// Barrass (2004) simplified, B3: K Cb Vk^2 / 100 (the default).
    #[default]
    #[value(name = "barrass_2004")]
    #[serde(rename = "barrass_2004")]
    Barrass2004,
    /// Tuck (1966) with Hooft's (1974) coefficients: mean sinkage and trim.
    TuckHooft,
    /// ICORELS (1980), unrestricted water.
    Icorels,
    /// Huuska (1976) / Guliev (1971), with the blockage correction Ks.
    Huuska,
    /// Romisch (1989): bow and stern squat from the critical speed.
    Romisch,
    /// Eryuzlu et al. (1994), full forms.
    Eryuzlu,
    /// Yoshimura (1986).
    Yoshimura,
}

impl Formula {
    pub const ALL: [Formula; 9] = [
        Formula::Barrass1979,
        Formula::BarrassDerrett,
        Formula::Barrass2004,
        Formula::TuckHooft,
        Formula::Icorels,
        Formula::Huuska,
        Formula::Romisch,
        Formula::Eryuzlu,
        Formula::Yoshimura,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Formula::Barrass1979 => "barrass_1979",
            Formula::BarrassDerrett => "barrass_derrett",
            Formula::Barrass2004 => "barrass_2004",
            Formula::TuckHooft => "tuck_hooft",
            Formula::Icorels => "icorels",
            Formula::Huuska => "huuska",
            Formula::Romisch => "romisch",
            Formula::Eryuzlu => "eryuzlu",
            Formula::Yoshimura => "yoshimura",
        }
    }

    pub fn source(self) -> &'static str {
        match self {
            Formula::Barrass1979 => "Barrass (1979), PIANC form",
            Formula::BarrassDerrett => "Barrass & Derrett",
            Formula::Barrass2004 => "Barrass (2004)",
            Formula::TuckHooft => "Tuck (1966), Hooft (1974)",
            Formula::Icorels => "ICORELS (1980)",
            Formula::Huuska => "Huuska (1976) / Guliev (1971)",
            Formula::Romisch => "Romisch (1989)",
            Formula::Eryuzlu => "Eryuzlu et al. (1994)",
            Formula::Yoshimura => "Yoshimura (1986)",
        }
    }

    /// The formula's validity box for a section (some rows apply only in a channel).
    pub fn validity_box(self, section: &Section) -> &'static [BoxRange] {
        let channel = matches!(section, Section::Channel { .. });
        match self {
            Formula::Barrass1979 | Formula::BarrassDerrett | Formula::Barrass2004 => {
                if channel {
                    barrass::BOX_CHANNEL
                } else {
                    barrass::BOX_OPEN
                }
            }
            Formula::TuckHooft => tuck_hooft::BOX,
            Formula::Icorels => {
                if channel {
                    icorels::BOX_CHANNEL
                } else {
                    icorels::BOX
                }
            }
            Formula::Huuska => {
                if channel {
                    huuska::BOX_CHANNEL
                } else {
                    huuska::BOX_OPEN
                }
            }
            Formula::Romisch => romisch::BOX,
            Formula::Eryuzlu => eryuzlu::BOX,
            Formula::Yoshimura => yoshimura::BOX,
        }
    }
}

/// The water's cross-section around the ship.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Section {
    /// Unrestricted water of the local depth.
    Open,
    /// A channel: its wetted cross-section area, m^2, and its width at the waterline, m.
    Channel { area_m2: f64, top_width_m: f64 },
}

/// What every squat formula reads, SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Input {
    /// Speed through the water, m/s (its magnitude is used).
    pub speed_m_s: f64,
    pub lpp_m: f64,
    pub beam_m: f64,
    /// Static mean draught, m.
    pub draught_m: f64,
    pub block_coefficient: f64,
    /// Displaced volume, m^3.
    pub volume_m3: f64,
    /// Local depth, m (infinite: deep water).
    pub depth_m: f64,
    pub section: Section,
    /// Midship section area of the other ships in the same cross-section, m^2.
    pub other_ships_area_m2: f64,
}

impl Input {
    /// Depth Froude number V / sqrt(g H).
    pub fn fnh(&self) -> f64 {
        self.speed_m_s.abs() / (G * self.depth_m).sqrt()
    }
}

/// Sinkage and dynamic trim. Bow and stern squat follow from them.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct Squat {
    /// Mean sinkage at midship, m (positive down).
    pub sinkage_m: f64,
    /// Dynamic trim T_aft - T_fwd, m (positive by the stern).
    pub trim_m: f64,
}

impl Squat {
    pub const ZERO: Squat = Squat {
        sinkage_m: 0.0,
        trim_m: 0.0,
    };
    pub fn bow_m(&self) -> f64 {
        self.sinkage_m - 0.5 * self.trim_m
    }
    pub fn stern_m(&self) -> f64 {
        self.sinkage_m + 0.5 * self.trim_m
    }
    /// The larger of bow and stern squat, m.
    pub fn max_m(&self) -> f64 {
        self.bow_m().max(self.stern_m())
    }
    /// From bow and stern squat.
    pub fn from_ends(bow_m: f64, stern_m: f64) -> Squat {
        Squat {
            sinkage_m: 0.5 * (bow_m + stern_m),
            trim_m: stern_m - bow_m,
        }
    }
}

/// Hooft's (1974) split of the maximum squat: S_m = 1.46 k and 0.5 L theta = 0.5 k.
pub const HOOFT_SINKAGE_SHARE: f64 = 1.46 / 1.96;
pub const HOOFT_TRIM_SHARE: f64 = 0.5 / 1.96;

/// Split a maximum squat into sinkage and trim in Hooft's proportions. `bow_share` is +1 for
/// the maximum at the bow (trim by the head), -1 at the stern, and in between for a taper.
pub fn split_max(max_m: f64, bow_share: f64) -> Squat {
    let half_trim = HOOFT_TRIM_SHARE * bow_share * max_m;
    Squat {
        sinkage_m: max_m - half_trim.abs(),
        // By the head (T_fwd deeper) for a positive share: T_aft - T_fwd < 0.
        trim_m: -2.0 * half_trim + 0.0,
    }
}

/// Subcritical limit of the Fnh-based formulas (README "Models and their sources": valid for Fnh < ~0.7). The
/// clamp policy evaluates them at most here.
pub const FNH_SUBCRITICAL: f64 = 0.7;
/// Cap on Fnh under the extrapolate policy: Fnh^2/sqrt(1 - Fnh^2) is infinite at 1.
pub const FNH_CAP: f64 = 0.95;

/// Tuck's speed term f = Fnh^2 / sqrt(1 - Fnh^2) for the policy (README "Models and their sources").
pub fn tuck_f(input: &Input, policy: ValidityPolicy) -> f64 {
    let limit = match policy {
        ValidityPolicy::Clamp => FNH_SUBCRITICAL,
        ValidityPolicy::Extrapolate => FNH_CAP,
    };
    let fnh = input.fnh().min(limit);
    let f2 = fnh * fnh;
    f2 / (1.0 - f2).sqrt()
}

/// The inputs a validity box constrains.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    BlockCoefficient,
    LOverB,
    BOverT,
    HOverT,
    Blockage,
    Fnh,
    SpeedOverCritical,
}

impl Quantity {
    pub const ALL: [Quantity; 7] = [
        Quantity::BlockCoefficient,
        Quantity::LOverB,
        Quantity::BOverT,
        Quantity::HOverT,
        Quantity::Blockage,
        Quantity::Fnh,
        Quantity::SpeedOverCritical,
    ];
    pub fn name(self) -> &'static str {
        match self {
            Quantity::BlockCoefficient => "block_coefficient",
            Quantity::LOverB => "l_over_b",
            Quantity::BOverT => "b_over_t",
            Quantity::HOverT => "h_over_t",
            Quantity::Blockage => "blockage",
            Quantity::Fnh => "fnh",
            Quantity::SpeedOverCritical => "speed_over_critical",
        }
    }
}

/// One row of a validity box.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoxRange {
    pub quantity: Quantity,
    pub lo: f64,
    pub hi: f64,
}

pub const fn range(quantity: Quantity, lo: f64, hi: f64) -> BoxRange {
    BoxRange { quantity, lo, hi }
}

/// A set of quantities found outside a box (a bit per [`Quantity`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Outside(pub u8);

impl Outside {
    pub fn is_empty(self) -> bool {
        self.0 == 0
    }
    pub fn contains(self, q: Quantity) -> bool {
        self.0 & (1 << q as u8) != 0
    }
    pub fn insert(&mut self, q: Quantity) {
        self.0 |= 1 << q as u8;
    }
    /// The names of the quantities outside, in a fixed order.
    pub fn names(self) -> impl Iterator<Item = &'static str> {
        Quantity::ALL
            .into_iter()
            .filter(move |q| self.contains(*q))
            .map(Quantity::name)
    }
}

/// Blockage S for a formula family: `barrass` uses the width of influence in open water, the
/// others see open water as unrestricted (S = 0).
pub fn blockage(input: &Input, barrass_width_of_influence: bool) -> f64 {
    let a = input.beam_m * input.draught_m + input.other_ships_area_m2;
    let fb_area =
        barrass::width_of_influence_m(input.block_coefficient, input.beam_m) * input.depth_m;
    match input.section {
        Section::Open if barrass_width_of_influence => a / fb_area,
        Section::Open => 0.0,
        Section::Channel { area_m2, .. } if barrass_width_of_influence => a / area_m2.min(fb_area),
        Section::Channel { area_m2, .. } => a / area_m2,
    }
}

/// The value of each box quantity for an input.
fn quantity(input: &Input, q: Quantity, formula: Formula) -> f64 {
    match q {
        Quantity::BlockCoefficient => input.block_coefficient,
        Quantity::LOverB => input.lpp_m / input.beam_m,
        Quantity::BOverT => input.beam_m / input.draught_m,
        Quantity::HOverT => input.depth_m / input.draught_m,
        Quantity::Blockage => blockage(
            input,
            matches!(
                formula,
                Formula::Barrass1979 | Formula::BarrassDerrett | Formula::Barrass2004
            ),
        ),
        Quantity::Fnh => input.fnh(),
        Quantity::SpeedOverCritical => input.speed_m_s.abs() / romisch::critical_speed(input),
    }
}

/// The quantities of `input` outside `formula`'s box.
pub fn outside(formula: Formula, input: &Input) -> Outside {
    let mut o = Outside::default();
    if !input.depth_m.is_finite() {
        return o;
    }
    for r in formula.validity_box(&input.section) {
        let v = quantity(input, r.quantity, formula);
        if !(v >= r.lo && v <= r.hi) {
            o.insert(r.quantity);
        }
    }
    o
}

/// Evaluate a formula: the squat, and the inputs outside its box.
pub fn evaluate(formula: Formula, input: &Input, policy: ValidityPolicy) -> (Squat, Outside) {
    if !input.depth_m.is_finite() || input.speed_m_s == 0.0 {
        return (Squat::ZERO, outside(formula, input));
    }
    let squat = match formula {
        Formula::Barrass1979 => barrass::b1(input),
        Formula::BarrassDerrett => barrass::b2(input),
        Formula::Barrass2004 => barrass::b3_squat(input, policy),
        Formula::TuckHooft => tuck_hooft::squat(input, policy),
        Formula::Icorels => icorels::squat(input, policy),
        Formula::Huuska => huuska::squat(input, policy),
        Formula::Romisch => romisch::squat(input, policy),
        Formula::Eryuzlu => eryuzlu::squat(input),
        Formula::Yoshimura => yoshimura::squat(input),
    };
    (squat, outside(formula, input))
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// The thesis ship (Table 2.1) at H/T = 1.2 in open water: README "Models and their sources"'s test hull.
    pub fn thesis_ship(speed_m_s: f64) -> Input {
        Input {
            speed_m_s,
            lpp_m: 120.0,
            beam_m: 26.0,
            draught_m: 8.7,
            block_coefficient: 0.70,
            volume_m3: 19_000.8,
            depth_m: 10.44,
            section: Section::Open,
            other_ships_area_m2: 0.0,
        }
    }

    #[test]
    fn every_formula_gives_no_squat_at_rest_or_in_deep_water() {
        for f in Formula::ALL {
            let (s, _) = evaluate(f, &thesis_ship(0.0), ValidityPolicy::Clamp);
            assert_eq!(s, Squat::ZERO, "{}", f.name());
            let mut deep = thesis_ship(4.0);
            deep.depth_m = f64::INFINITY;
            let (s, o) = evaluate(f, &deep, ValidityPolicy::Extrapolate);
            assert_eq!(s, Squat::ZERO, "{}", f.name());
            assert!(o.is_empty());
        }
    }

    /// Squat grows with speed and with blockage, for every formula.
    #[test]
    fn every_formula_grows_with_speed_and_blockage() {
        for f in Formula::ALL {
            let z = |v: f64, section: Section, extra: f64| {
                let mut i = thesis_ship(v);
                i.section = section;
                i.other_ships_area_m2 = extra;
                evaluate(f, &i, ValidityPolicy::Extrapolate).0.max_m()
            };
            assert!(z(3.0, Section::Open, 0.0) > z(2.0, Section::Open, 0.0));
            let channel = Section::Channel {
                area_m2: 160.0 * 10.44,
                top_width_m: 160.0,
            };
            let (a, b) = (z(3.0, channel, 0.0), z(3.0, channel, 226.2));
            assert!(a > 0.0 && b >= a, "{}: {a} {b}", f.name());
        }
    }

    #[test]
    fn hooft_split_keeps_the_maximum() {
        for share in [-1.0, -0.3, 0.0, 0.5, 1.0] {
            let s = split_max(1.0, share);
            assert!((s.max_m() - 1.0).abs() < 1e-12, "{share}");
        }
        let bow = split_max(1.0, 1.0);
        assert!((bow.bow_m() - 1.0).abs() < 1e-12 && bow.trim_m < 0.0);
        assert!((bow.sinkage_m - HOOFT_SINKAGE_SHARE).abs() < 1e-12);
        let stern = split_max(1.0, -1.0);
        assert!((stern.stern_m() - 1.0).abs() < 1e-12 && stern.trim_m > 0.0);
    }

    /// A channel adds its blockage; the passing ship adds its own; a channel wider than the
    /// width of influence is open water to Barrass.
    #[test]
    fn blockage_from_the_cross_section() {
        let mut i = thesis_ship(4.0);
        assert!((blockage(&i, true) - 0.0877).abs() < 1e-4);
        assert_eq!(blockage(&i, false), 0.0);
        i.section = Section::Channel {
            area_m2: 160.0 * 10.44,
            top_width_m: 160.0,
        };
        let s = blockage(&i, false);
        assert!((s - 26.0 * 8.7 / (160.0 * 10.44)).abs() < 1e-12);
        i.other_ships_area_m2 = 26.0 * 8.7;
        assert!((blockage(&i, false) - 2.0 * s).abs() < 1e-12);
        i.other_ships_area_m2 = 0.0;
        i.section = Section::Channel {
            area_m2: 1000.0 * 10.44,
            top_width_m: 1000.0,
        };
        assert!((blockage(&i, true) - 0.0877).abs() < 1e-4);
    }
}
