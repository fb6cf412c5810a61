//! Validity boxes of empirical models, the run's policy outside them, and the tally of
//! evaluations outside the box (README "Models and their sources").
//!
//! Every regression declares the input ranges it was fitted on as a [`ValidityBox`]. When an
//! input leaves its box the model follows the [`ValidityPolicy`]: `Clamp` (the default) evaluates
//! the model at the nearest point of the box, `Extrapolate` evaluates it where it is. Either way
//! the exceedance is counted in a [`ValidityTally`], per model, with the simulated time spent
//! outside, and reported in every run summary.

use serde::{Deserialize, Serialize};

use crate::interaction::squat::Formula;

/// What a model does with inputs outside its fitted box.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "snake_case")]
pub enum ValidityPolicy {
    /// Evaluate at the nearest point of the box (the default).
    #[default]
    Clamp,
    /// Evaluate the regression where the input is.
    Extrapolate,
}

/// One fitted input range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    pub input: &'static str,
    pub lo: f64,
    pub hi: f64,
}

impl Range {
    pub const fn new(input: &'static str, lo: f64, hi: f64) -> Self {
        Self { input, lo, hi }
    }
    pub fn contains(&self, v: f64) -> bool {
        v >= self.lo && v <= self.hi
    }
    /// Apply the policy to a value: clamp it into the range, or leave it.
    pub fn apply(&self, v: f64, policy: ValidityPolicy) -> f64 {
        match policy {
            ValidityPolicy::Clamp => v.clamp(self.lo, self.hi),
            ValidityPolicy::Extrapolate => v,
        }
    }
}

/// The models that declare a validity box. Each has one slot in the tally, so that counting
/// inside a step never allocates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Model {
    /// Kijima et al. (1990) shallow-water factors on hull derivatives (README "Models and their sources").
    KijimaShallowWater,
    /// Rotteveel (2013) shallow-water surge resistance factor (README "Models and their sources").
    ShallowSurgeResistance,
    /// A squat formula (README "Models and their sources").
    Squat(Formula),
    /// MMG propeller outside its first-quadrant open-water curve.
    MmgPropellerQuadrant,
    /// A perturbation-form polynomial hull (Fossen's Mariner) far from its reference speed.
    PerturbationSpeed,
    /// Norrbin (1985) bank force (README "Models and their sources").
    NorrbinBank,
    /// Varyani et al. (2002) encounter (README "Models and their sources").
    VaryaniEncounter,
    /// Varyani et al. (2004) overtaking (README "Models and their sources").
    VaryaniOvertaking,
    /// A ship estimated from its particulars outside a regression's fitted range
    /// (`ship::estimate`): counted for every step the vessel sails.
    ShipEstimate,
}

impl Model {
    pub const ALL: [Model; 17] = [
        Model::KijimaShallowWater,
        Model::ShallowSurgeResistance,
        Model::Squat(Formula::Barrass1979),
        Model::Squat(Formula::BarrassDerrett),
        Model::Squat(Formula::Barrass2004),
        Model::Squat(Formula::TuckHooft),
        Model::Squat(Formula::Icorels),
        Model::Squat(Formula::Huuska),
        Model::Squat(Formula::Romisch),
        Model::Squat(Formula::Eryuzlu),
        Model::Squat(Formula::Yoshimura),
        Model::MmgPropellerQuadrant,
        Model::PerturbationSpeed,
        Model::NorrbinBank,
        Model::VaryaniEncounter,
        Model::VaryaniOvertaking,
        Model::ShipEstimate,
    ];
    pub fn name(self) -> &'static str {
        match self {
            Model::KijimaShallowWater => "kijima_shallow_water",
            Model::ShallowSurgeResistance => "rotteveel_surge_resistance",
            Model::Squat(f) => match f {
                Formula::Barrass1979 => "squat_barrass_1979",
                Formula::BarrassDerrett => "squat_barrass_derrett",
                Formula::Barrass2004 => "squat_barrass_2004",
                Formula::TuckHooft => "squat_tuck_hooft",
                Formula::Icorels => "squat_icorels",
                Formula::Huuska => "squat_huuska",
                Formula::Romisch => "squat_romisch",
                Formula::Eryuzlu => "squat_eryuzlu",
                Formula::Yoshimura => "squat_yoshimura",
            },
            Model::MmgPropellerQuadrant => "mmg_propeller_first_quadrant",
            Model::PerturbationSpeed => "polynomial_perturbation_speed",
            Model::NorrbinBank => "norrbin_bank",
            Model::VaryaniEncounter => "varyani_encounter",
            Model::VaryaniOvertaking => "varyani_overtaking",
            Model::ShipEstimate => "ship_estimate",
        }
    }
    /// The model's slot in a [`ValidityTally`]: every squat formula shares one (a vessel's
    /// Teff comes from one formula).
    pub fn slot(self) -> usize {
        match self {
            Model::KijimaShallowWater => 0,
            Model::ShallowSurgeResistance => 1,
            Model::Squat(_) => 2,
            Model::MmgPropellerQuadrant => 3,
            Model::PerturbationSpeed => 4,
            Model::NorrbinBank => 5,
            Model::VaryaniEncounter => 6,
            Model::VaryaniOvertaking => 7,
            Model::ShipEstimate => 8,
        }
    }
}

/// Every input name a model reports outside its box, so that a tally keeps one byte per input
/// (its place here, plus one) instead of a string: the squat boxes' quantities, Varyani's
/// ratios, and the other models' inputs.
pub const INPUT_NAMES: [&str; 20] = [
    "block_coefficient",
    "l_over_b",
    "b_over_t",
    "h_over_t",
    "blockage",
    "fnh",
    "speed_over_critical",
    "sp_over_l",
    "l1_over_l2",
    "speed_ratio",
    "eta0",
    "u_prime",
    "quadrant",
    "ukc_over_draught",
    "t_over_l",
    "l_over_d",
    "froude_number",
    "cb_b_over_l",
    "prismatic_coefficient",
    "unlisted_input",
];

/// The tally's byte for an input name (the last name of [`INPUT_NAMES`] for one not listed).
pub fn input_id(name: &str) -> u8 {
    let k = INPUT_NAMES
        .iter()
        .position(|n| n.as_ptr() == name.as_ptr() || *n == name)
        .unwrap_or(INPUT_NAMES.len() - 1);
    k as u8 + 1
}

/// Evaluations outside the box, per model.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Exceedance {
    /// Steps in which the model was evaluated outside its box (saturating: 2^32 steps of
    /// 0.1 s are 13 years).
    pub steps: u32,
    /// Simulated time spent outside, s.
    pub time_s: f64,
    /// The inputs found outside, in the order first seen (up to four), as places in
    /// [`INPUT_NAMES`] plus one (0: none).
    inputs: [u8; 4],
}

impl Exceedance {
    /// The inputs found outside, in the order first seen.
    pub fn inputs(&self) -> impl Iterator<Item = &'static str> + '_ {
        self.inputs
            .iter()
            .filter(|k| **k > 0)
            .map(|k| INPUT_NAMES[*k as usize - 1])
    }
    /// The inputs found outside, joined for a report: `h_over_t, block_coefficient`.
    pub fn inputs_text(&self) -> String {
        self.inputs().collect::<Vec<_>>().join(", ")
    }
    /// Note an input found outside, if it is new and there is room.
    fn add_input(&mut self, id: u8) {
        if !self.inputs.contains(&id)
            && let Some(free) = self.inputs.iter_mut().find(|x| **x == 0)
        {
            *free = id;
        }
    }
    pub fn first_input(&self) -> Option<&'static str> {
        self.inputs().next()
    }
}

/// Per-vessel tally of exceedances, with a fixed slot per model.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ValidityTally {
    slots: [Exceedance; TALLY_SLOTS],
    /// The squat formula of the squat slot: the first one noted (a vessel's Teff comes from
    /// one formula, and a run gives all its vessels the same; a tally merged from vessels
    /// with different formulas would keep the first one's name).
    squat: Option<Formula>,
}

/// Slots of a tally: one per model, the squat formulas sharing one.
const TALLY_SLOTS: usize = 9;

impl ValidityTally {
    /// Note that `model` was evaluated outside its box, on `inputs`, for one step of `dt` s.
    pub fn note(&mut self, model: Model, inputs: &[&'static str], dt: f64) {
        self.name_squat(model);
        let e = &mut self.slots[model.slot()];
        e.steps = e.steps.saturating_add(1);
        e.time_s += dt;
        for input in inputs {
            e.add_input(input_id(input));
        }
    }

    /// As [`Self::note`], with the inputs as [`input_id`]s.
    pub fn note_ids(&mut self, model: Model, inputs: &[u8], dt: f64) {
        self.name_squat(model);
        let e = &mut self.slots[model.slot()];
        e.steps = e.steps.saturating_add(1);
        e.time_s += dt;
        for &id in inputs {
            e.add_input(id);
        }
    }
    fn name_squat(&mut self, model: Model) {
        if let Model::Squat(f) = model
            && self.squat.is_none()
        {
            self.squat = Some(f);
        }
    }

    pub fn get(&self, model: Model) -> Exceedance {
        match model {
            Model::Squat(f) if self.squat != Some(f) => Exceedance::default(),
            _ => self.slots[model.slot()],
        }
    }
    /// The models with at least one exceedance, in a fixed order.
    pub fn exceeded(&self) -> impl Iterator<Item = (Model, Exceedance)> + '_ {
        Model::ALL
            .iter()
            .map(|&m| (m, self.get(m)))
            .filter(|(_, e)| e.steps > 0)
    }
    /// Add another tally's exceedances to this one.
    pub fn merge(&mut self, other: &ValidityTally) {
        if self.squat.is_none() {
            self.squat = other.squat;
        }
        for (e, o) in self.slots.iter_mut().zip(&other.slots) {
            e.steps = e.steps.saturating_add(o.steps);
            e.time_s += o.time_s;
            for &id in o.inputs.iter().filter(|k| **k > 0) {
                e.add_input(id);
            }
        }
    }
    /// The slots ([`Model::slot`]) with an exceedance, as bits: a cheap test of whether a
    /// model has been noted outside its box since the last look.
    pub fn exceeded_slots(&self) -> u8 {
        self.slots
            .iter()
            .enumerate()
            .fold(0, |m, (i, e)| if e.steps > 0 { m | 1 << i } else { m })
    }

    pub fn is_clean(&self) -> bool {
        self.exceeded().next().is_none()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_model_has_its_own_slot() {
        // One slot per model, the squat formulas sharing one; each slot reports its model.
        let mut t = ValidityTally::default();
        for m in Model::ALL {
            if !matches!(m, Model::Squat(f) if f != Formula::Huuska) {
                t.note(m, &["h_over_t"], 1.0);
            }
        }
        let seen: Vec<Model> = t.exceeded().map(|(m, _)| m).collect();
        assert_eq!(seen.len(), TALLY_SLOTS);
        assert!(seen.contains(&Model::Squat(Formula::Huuska)));
        assert!(seen.iter().all(|m| t.get(*m).steps == 1));
        assert_eq!(t.get(Model::Squat(Formula::Barrass2004)).steps, 0);
    }

    #[test]
    fn clamp_and_extrapolate() {
        let r = Range::new("h_over_t", 1.2, 2.0);
        assert_eq!(r.apply(1.1, ValidityPolicy::Clamp), 1.2);
        assert_eq!(r.apply(1.1, ValidityPolicy::Extrapolate), 1.1);
        assert!(!r.contains(1.1) && r.contains(1.5));
    }

    #[test]
    fn every_input_a_model_reports_is_listed() {
        use crate::interaction::ship_ship::varyani::RATIO_NAMES;
        use crate::interaction::squat::Quantity;
        let used = Quantity::ALL
            .iter()
            .map(|q| q.name())
            .chain(RATIO_NAMES)
            .chain(["eta0", "u_prime", "quadrant", "ukc_over_draught"]);
        for name in used {
            let id = input_id(name);
            assert_eq!(INPUT_NAMES[id as usize - 1], name);
            assert_ne!(name, "unlisted_input");
        }
        assert_eq!(
            INPUT_NAMES[input_id("no_such") as usize - 1],
            "unlisted_input"
        );
    }

    #[test]
    fn tally_counts_steps_and_time() {
        let mut t = ValidityTally::default();
        assert!(t.is_clean());
        t.note(Model::Squat(Formula::Barrass2004), &["h_over_t"], 0.1);
        t.note(
            Model::Squat(Formula::Barrass2004),
            &["fnh", "h_over_t"],
            0.1,
        );
        let e = t.get(Model::Squat(Formula::Barrass2004));
        assert_eq!(e.steps, 2);
        assert!((e.time_s - 0.2).abs() < 1e-12);
        assert_eq!(e.first_input(), Some("h_over_t"));
        assert_eq!(e.inputs_text(), "h_over_t, fnh");
        assert_eq!(t.exceeded().count(), 1);
        // Merged into another tally: steps and time add, inputs keep their first order.
        let mut u = ValidityTally::default();
        u.note(Model::Squat(Formula::Barrass2004), &["blockage"], 0.1);
        u.merge(&t);
        let m = u.get(Model::Squat(Formula::Barrass2004));
        assert_eq!(
            (m.steps, m.inputs_text().as_str()),
            (3, "blockage, h_over_t, fnh")
        );
    }
}
