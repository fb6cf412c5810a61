//! What came of an encounter run ([`Outcome`]), and what the run measures as it goes.
//!
//! Each step, a run measures:
//! - the least distance between the hull outlines ([`crate::world::contact::distance`], 0 in
//!   contact), the least distance between the midships and when it was;
//! - per ship: the peak ship-to-ship sway force and yaw moment, the peak bank sway force and
//!   yaw moment, the largest midship sinkage and the least under-keel clearance;
//!
//! and once, from the initial states: DCPA and TCPA of the straight-line prediction (the
//! encounter as drawn, before anyone acts). The events of the run give contact, grounding,
//! bank contact and the near miss (the other's midship inside a ship domain), and each
//! vessel's validity tally the empirical models used outside their fitted range.

use crate::helm::threat::{Motion, cpa};
use crate::world::{EventKind, World, contact};

/// How a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    /// The full duration, or until both ships were stopped or one came to its route's end.
    Completed,
    /// A vessel's state went non-finite or out of bounds ([`crate::error::Divergence`]).
    Diverged,
    /// The draw could not be set up (a ship off the channel, a speed it cannot make).
    Unplaceable,
}

impl Status {
    pub fn name(self) -> &'static str {
        match self {
            Status::Completed => "completed",
            Status::Diverged => "diverged",
            Status::Unplaceable => "unplaceable",
        }
    }
}

/// What came of a run. Per-ship values are [A, B].
#[derive(Debug, Clone, PartialEq)]
pub struct Outcome {
    pub status: Status,
    /// Why a run did not complete (empty if it did).
    pub failure: String,
    pub simulated_s: f64,
    pub contact: bool,
    /// When the hulls first touched, s (NaN: never).
    pub contact_s: f64,
    pub grounding: [bool; 2],
    pub bank_contact: [bool; 2],
    pub near_miss: bool,
    pub min_separation_m: f64,
    pub min_distance_m: f64,
    pub time_of_min_s: f64,
    pub dcpa_m: f64,
    pub tcpa_s: f64,
    pub peak_sway_n: [f64; 2],
    pub peak_yaw_nm: [f64; 2],
    pub peak_bank_sway_n: [f64; 2],
    pub peak_bank_yaw_nm: [f64; 2],
    pub max_sinkage_m: [f64; 2],
    pub min_ukc_m: [f64; 2],
    /// Steps with some model outside its box, and the models (`;`-separated).
    pub validity_steps: [u64; 2],
    pub validity: [String; 2],
}

impl Outcome {
    /// An outcome with nothing measured (NaN, no event): a run that could not be set up, or
    /// the start of a measured one.
    pub(super) fn unmeasured(status: Status, failure: String) -> Outcome {
        Outcome {
            status,
            failure,
            simulated_s: 0.0,
            contact: false,
            contact_s: f64::NAN,
            grounding: [false; 2],
            bank_contact: [false; 2],
            near_miss: false,
            min_separation_m: f64::NAN,
            min_distance_m: f64::NAN,
            time_of_min_s: f64::NAN,
            dcpa_m: f64::NAN,
            tcpa_s: f64::NAN,
            peak_sway_n: [f64::NAN; 2],
            peak_yaw_nm: [f64::NAN; 2],
            peak_bank_sway_n: [f64::NAN; 2],
            peak_bank_yaw_nm: [f64::NAN; 2],
            max_sinkage_m: [f64::NAN; 2],
            min_ukc_m: [f64::NAN; 2],
            validity_steps: [0; 2],
            validity: [String::new(), String::new()],
        }
    }
}

/// What a run measures as it goes.
pub(super) struct Measure {
    min_separation_m: f64,
    min_distance_m: f64,
    time_of_min_s: f64,
    dcpa_m: f64,
    tcpa_s: f64,
    peak_sway_n: [f64; 2],
    peak_yaw_nm: [f64; 2],
    peak_bank_sway_n: [f64; 2],
    peak_bank_yaw_nm: [f64; 2],
    max_sinkage_m: [f64; 2],
    min_ukc_m: [f64; 2],
}

impl Measure {
    pub(super) fn new(w: &World) -> Measure {
        let c = cpa(&Motion::of_hull(&w.hulls[0]), &Motion::of_hull(&w.hulls[1]));
        let mut m = Measure {
            min_separation_m: f64::INFINITY,
            min_distance_m: f64::INFINITY,
            time_of_min_s: 0.0,
            dcpa_m: c.dcpa_m,
            tcpa_s: c.tcpa_s,
            peak_sway_n: [0.0; 2],
            peak_yaw_nm: [0.0; 2],
            peak_bank_sway_n: [0.0; 2],
            peak_bank_yaw_nm: [0.0; 2],
            max_sinkage_m: [f64::NEG_INFINITY; 2],
            min_ukc_m: [f64::INFINITY; 2],
        };
        m.observe(w);
        m
    }

    pub(super) fn observe(&mut self, w: &World) {
        for k in 0..2 {
            let f = &w.felt[k];
            self.peak_sway_n[k] = self.peak_sway_n[k].max(f.ships[0].abs());
            self.peak_yaw_nm[k] = self.peak_yaw_nm[k].max(f.ships[1].abs());
            self.peak_bank_sway_n[k] = self.peak_bank_sway_n[k].max(f.bank[0].abs());
            self.peak_bank_yaw_nm[k] = self.peak_bank_yaw_nm[k].max(f.bank[1].abs());
            self.max_sinkage_m[k] = self.max_sinkage_m[k].max(w.vessels[k].sensed.squat.sinkage_m);
            self.min_ukc_m[k] = self.min_ukc_m[k].min(f.ukc_m);
        }
        // The world's hulls, placed where the vessels are by the step's events stage (and by
        // World::new before the first step): what its contact test saw.
        let (a, b) = (&w.hulls[0], &w.hulls[1]);
        let d = ((b.x - a.x).powi(2) + (b.y - a.y).powi(2)).sqrt();
        if d < self.min_distance_m {
            self.min_distance_m = d;
            self.time_of_min_s = w.time;
        }
        // The outlines are at least this far apart: only nearer than the least so far is
        // the exact distance worth its GJK.
        if d - contact::half_diagonal(a) - contact::half_diagonal(b) < self.min_separation_m {
            self.min_separation_m = self.min_separation_m.min(contact::distance(a, b));
        }
    }

    pub(super) fn finish(self, w: &World, (status, failure): (Status, String)) -> Outcome {
        let mut o = Outcome {
            simulated_s: w.time,
            min_separation_m: self.min_separation_m,
            min_distance_m: self.min_distance_m,
            time_of_min_s: self.time_of_min_s,
            dcpa_m: self.dcpa_m,
            tcpa_s: self.tcpa_s,
            peak_sway_n: self.peak_sway_n,
            peak_yaw_nm: self.peak_yaw_nm,
            peak_bank_sway_n: self.peak_bank_sway_n,
            peak_bank_yaw_nm: self.peak_bank_yaw_nm,
            max_sinkage_m: self.max_sinkage_m,
            min_ukc_m: self.min_ukc_m,
            ..Outcome::unmeasured(status, failure)
        };
        for e in &w.events.events {
            let k = e.vessel.min(1);
            match e.kind {
                EventKind::HullContact => {
                    if !o.contact {
                        o.contact_s = e.start_s;
                    }
                    o.contact = true;
                }
                EventKind::Grounding => o.grounding[k] = true,
                EventKind::BankContact => o.bank_contact[k] = true,
                EventKind::NearMiss => o.near_miss = true,
            }
        }
        for k in 0..2 {
            let ex: Vec<_> = w.vessels[k].validity.exceeded().collect();
            o.validity_steps[k] = ex.iter().map(|(_, e)| u64::from(e.steps)).sum();
            o.validity[k] = ex
                .iter()
                .map(|(m, _)| m.name())
                .collect::<Vec<_>>()
                .join(";");
        }
        o
    }
}
