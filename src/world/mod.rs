//! Many vessels in one waterway: the step pipeline (design.md, "One step of the world").
//!
//! [`World::step`] runs named stages over the vessels, each a function of its own:
//! 1. [`World::sense`]: each vessel's local water (depth, banks, cross-section);
//! 2. [`World::pairs`]: every pair in range: the ship-to-ship model for both ships, and the
//!    blockage each adds to the other's cross-section (thesis section 3);
//! 3. [`World::per_vessel`]: squat, Teff and the shallow-water factors (the vessel's own
//!    `sense`), and the bank force from each bank;
//! 4. [`World::helm`]: each helmsman's orders;
//! 5. [`World::integrate`]: hull, propeller, rudder and the interaction forces of this step held
//!    constant through RK4;
//! 6. [`World::events`]: grounding, bank contact, hull contact (hull outlines, [`contact`]) and
//!    near misses (the other ship's midship in a ship's domain), each noted once when it
//!    starts, with the time spent in it.
//!
//! Vessels enter ([`World::insert`]) and leave ([`World::retain`]) between steps; each keeps
//! the id it was given, and the world keeps them in the order they entered, so the pairs'
//! order, and with it every sum, is the same on any machine.
//!
//! Choice: a vessel whose side reaches the bank (at its keel's depth) is stranded there, and
//! two vessels whose hulls touch are both stopped: they are no longer integrated, since the
//! models have no contact forces and sailing on through a bank or another hull would be
//! meaningless (the interaction regressions, far outside their boxes, can even diverge).
//! Grounding on the bottom (UKC <= 0, usually from squat) is logged and the vessel sails on; a
//! study counts it.
//!
//! The pair stage takes its candidates from the broad phase ([`broad_phase`]: hull boxes
//! inflated by the interaction range in a parry2d bounding-volume hierarchy) and visits them in
//! a fixed order (i < j), so every vessel sums its contributions in the same order on any
//! machine. With `profile`
//! set, [`StageTimes`] counts the wall time of each stage; it never changes a result. The world owns its workspace
//! (`felt`, `hulls`), reused every step, so a step allocates nothing.

pub mod broad_phase;
pub mod contact;
pub mod events;

use std::time::{Duration, Instant};

use crate::error::Divergence;
use crate::helm::Helm;
use crate::interaction::Models;
use crate::interaction::bank::{BankModel, norrbin};
use crate::interaction::ship_ship::{self, Kind, ShipShipModel};
use crate::interaction::squat::{Section, barrass};
use crate::ship::{Integrator, Vessel, Water};
use crate::validity::{Model, ValidityPolicy};
use crate::water::{Local, Waterway};

use broad_phase::{BroadPhase, INTERACTION_RANGE_L, hull_box};
use rayon::prelude::*;

/// Worlds with at least this many vessels run their per-vessel stages on rayon's threads; a
/// smaller world is faster on one (the stages' results do not depend on it).
pub const PARALLEL_MIN_VESSELS: usize = 64;
/// Vessels per rayon task.
pub const PARALLEL_CHUNK: usize = 64;
pub use events::{Event, EventKind};

/// What a vessel felt of its surroundings in the last step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Felt {
    pub local: Local,
    /// Bank sway force (N) and yaw moment (N m), summed over both banks.
    pub bank: [f64; 2],
    /// Ship-to-ship sway force and yaw moment, summed over the pairs.
    pub ships: [f64; 2],
    /// The nearest pair this step: (kind, stagger xi', CY, CN), if any.
    pub pair: Option<(Kind, f64, f64, f64)>,
    /// Section area of the other ships in this vessel's cross-section, m^2.
    pub other_ships_area_m2: f64,
    /// Under-keel clearance at the deepest point, m.
    pub ukc_m: f64,
    /// The nearest vessel ahead in this vessel's lane, among the pairs ([`ahead_of`]).
    pub ahead: Option<Ahead>,
}

/// A vessel ahead, as a helmsman keeping his distance sees it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ahead {
    /// Stern to bow, m (negative: overlapping).
    pub gap_m: f64,
    /// Its speed along this vessel's heading, m/s.
    pub speed_m_s: f64,
}

/// The vessel `other` as ahead of `own`: in front of its midship and in its lane (its
/// midship within half the two beams plus a quarter of `own`'s beam of `own`'s centreline, so
/// that a ship meeting in the other lane of even a narrow two-way leg is not in it). Its speed
/// is its speed along `own`'s heading, never below zero: a ship stopped across the lane, or
/// coming the other way in it, is an obstacle to stop for.
pub fn ahead_of(own: &ship_ship::Hull, other: &ship_ship::Hull) -> Option<Ahead> {
    let (s, c) = (own.sin_psi, own.cos_psi);
    let (dx, dy) = (other.x - own.x, other.y - own.y);
    let along = dx * c + dy * s;
    let lateral = (-dx * s + dy * c).abs();
    let lane = 0.5 * (own.beam + other.beam) + 0.25 * own.beam;
    (along > 0.0 && lateral < lane).then_some(Ahead {
        gap_m: along - 0.5 * (own.lpp + other.lpp),
        speed_m_s: (other.speed * own.cos_between(other)).max(0.0),
    })
}

impl Felt {
    fn empty(local: Local) -> Felt {
        Felt {
            local,
            bank: [0.0; 2],
            ships: [0.0; 2],
            pair: None,
            other_ships_area_m2: 0.0,
            ukc_m: f64::INFINITY,
            ahead: None,
        }
    }
}

/// The stages of a step, in order (design.md, "One step of the world").
pub const STAGES: [&str; 7] = [
    "sense",
    "broad_phase",
    "pairs",
    "per_vessel",
    "helm",
    "integrate",
    "events",
];

/// A stage of the step.
type Stage = fn(&mut World);

/// Wall time per stage ([`STAGES`] order), summed over the steps.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct StageTimes {
    pub by_stage: [Duration; STAGES.len()],
    pub steps: u64,
}

/// How the candidate pairs of the steps so far came out, in pair-steps.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, serde::Serialize)]
pub struct PairCounts {
    /// Near-parallel, opposite headings: Varyani's encounter forces.
    pub encounter: u64,
    /// Near-parallel, same heading: Varyani's overtaking forces.
    pub overtaking: u64,
    /// Crossing headings: outside Varyani's equations, no force.
    pub crossing: u64,
    /// Parallel but beyond the models' reach (stagger or separation), no force.
    pub out_of_range: u64,
}

/// A world of vessels in one waterway.
#[derive(Debug, Clone)]
pub struct World {
    /// Each vessel's id (stable while vessels enter and leave), in world order.
    pub ids: Vec<usize>,
    /// The id the next vessel to enter gets.
    pub next_id: usize,
    pub vessels: Vec<Vessel>,
    pub helms: Vec<Helm>,
    pub waterway: Waterway,
    pub models: Models,
    pub policy: ValidityPolicy,
    pub dt: f64,
    pub integrator: Integrator,
    pub time: f64,
    pub felt: Vec<Felt>,
    pub events: events::Log,
    /// Vessels stopped by a contact, on a bank or with another hull (not integrated).
    pub stranded: Vec<bool>,
    /// Each vessel as the pair models see it, refreshed by the events stage (and before the
    /// first broad phase, or after vessels enter or leave) (workspace).
    pub hulls: Vec<ship_ship::Hull>,
    /// Whether `hulls` are where the vessels are (set by the events stage, cleared when
    /// vessels enter or leave).
    hulls_placed: bool,
    /// The candidate pairs of this step.
    pub broad: BroadPhase,
    /// Each candidate pair's effect this step (workspace, in the pairs' order).
    pub pair_out: Vec<PairEffect>,
    /// Per vessel or per pair flags of the events stage (workspace).
    flags: Vec<u8>,
    /// Each vessel's pairs (indices into the pairs), vessel by vessel from
    /// `incidence_start[k]`, and the fill cursor (workspace).
    incidence: Vec<u32>,
    incidence_start: Vec<u32>,
    cursor: Vec<u32>,
    pub pair_counts: PairCounts,
    /// Time every stage into `stage_times` (off by default: reading the clock six times a step
    /// costs about as much as a small stage).
    pub profile: bool,
    pub stage_times: StageTimes,
    /// A divergence found by the integrate stage, until the step returns it.
    diverged: Option<Divergence>,
}

impl World {
    pub fn new(
        vessels: Vec<Vessel>,
        helms: Vec<Helm>,
        waterway: Waterway,
        models: Models,
        policy: ValidityPolicy,
        dt: f64,
        integrator: Integrator,
    ) -> World {
        let local = waterway.sense(0.0, 0.0, 0.0);
        let n = vessels.len();
        let mut w = World {
            ids: (0..n).collect(),
            next_id: n,
            vessels,
            helms,
            waterway,
            models,
            policy,
            dt,
            integrator,
            time: 0.0,
            felt: vec![Felt::empty(local); n],
            events: events::Log::new(n),
            stranded: vec![false; n],
            hulls: Vec::with_capacity(n),
            hulls_placed: false,
            broad: BroadPhase::default(),
            pair_out: Vec::new(),
            flags: Vec::new(),
            incidence: Vec::new(),
            incidence_start: Vec::new(),
            cursor: Vec::new(),
            pair_counts: PairCounts::default(),
            profile: false,
            stage_times: StageTimes::default(),
            diverged: None,
        };
        // The initial state's water, forces and squat, for the first record; no time passes.
        w.sense();
        w.broad_phase();
        w.pairs();
        w.per_vessel(0.0);
        w
    }

    /// A vessel enters the world (at the end of its order) with its helmsman; its water and
    /// forces are sensed for its first record. Returns its id.
    pub fn insert(&mut self, vessel: Vessel, helm: Helm) -> usize {
        let id = self.next_id;
        self.next_id += 1;
        let local = self
            .waterway
            .sense(vessel.state[0], vessel.state[1], vessel.state[2]);
        self.ids.push(id);
        self.vessels.push(vessel);
        self.helms.push(helm);
        self.felt.push(Felt::empty(local));
        self.stranded.push(false);
        self.events.push_vessel();
        self.hulls_placed = false;
        id
    }

    /// Vessels leave the world: those with `keep[i]` false go, the others keep their order.
    pub fn retain(&mut self, keep: &[bool]) {
        fn retain<T>(v: &mut Vec<T>, keep: &[bool]) {
            let mut k = keep.iter();
            v.retain(|_| *k.next().unwrap_or(&true));
        }
        retain(&mut self.ids, keep);
        retain(&mut self.vessels, keep);
        retain(&mut self.helms, keep);
        retain(&mut self.felt, keep);
        retain(&mut self.stranded, keep);
        self.events.retain_vessels(keep);
        self.hulls_placed = false;
    }

    /// The world's memory, bytes: its per-vessel arrays, each vessel's name, the broad phase,
    /// the pair and event workspaces and the ongoing events (not the event log, which grows
    /// with the run). Ship models and the waterway are shared (`Arc`), counted once
    /// elsewhere; the helmsmen's tracks likewise.
    pub fn memory_bytes(&self) -> usize {
        use std::mem::size_of;
        let n = self.vessels.capacity();
        n * size_of::<Vessel>()
            + self
                .vessels
                .iter()
                .map(|v| v.name.capacity())
                .sum::<usize>()
            + self.helms.capacity() * size_of::<Helm>()
            + self.felt.capacity() * size_of::<Felt>()
            + self.stranded.capacity()
            + self.ids.capacity() * size_of::<usize>()
            + self.broad.heap_bytes()
            + self.pair_out.capacity() * size_of::<PairEffect>()
            + self.hulls.capacity() * size_of::<ship_ship::Hull>()
            + self.flags.capacity()
            + (self.incidence.capacity() + self.incidence_start.capacity() + self.cursor.capacity())
                * size_of::<u32>()
            + self.events.ongoing_bytes()
    }

    /// The world index of the vessel with id `id`, if it is in the world.
    pub fn index_of(&self, id: usize) -> Option<usize> {
        self.ids.binary_search(&id).ok()
    }

    /// One step of the world: the stages of [`STAGES`], each timed when `profile` is set.
    pub fn step(&mut self) -> Result<(), Divergence> {
        let stages: [Stage; STAGES.len()] = [
            |w| w.sense(),
            World::broad_phase,
            World::pairs,
            |w| w.per_vessel(w.dt),
            World::helm,
            |w| {
                w.diverged = w.integrate().err();
            },
            World::events,
        ];
        for (k, stage) in stages.iter().enumerate() {
            if self.profile {
                let t = Instant::now();
                stage(self);
                self.stage_times.by_stage[k] += t.elapsed();
            } else {
                stage(self);
            }
            if let Some(e) = self.diverged.take() {
                return Err(e);
            }
        }
        self.stage_times.steps += 1;
        Ok(())
    }

    /// Stage 1: the local water of every vessel; clears last step's interaction.
    pub fn sense(&mut self) {
        let water = &self.waterway;
        let work = |(v, f): (&Vessel, &mut Felt)| {
            let hint = f.local.corridor;
            *f = Felt::empty(water.sense_near(v.state[0], v.state[1], v.state[2], hint));
        };
        if self.vessels.len() >= PARALLEL_MIN_VESSELS {
            self.vessels
                .par_iter()
                .zip(self.felt.par_iter_mut())
                .with_min_len(PARALLEL_CHUNK)
                .for_each(work);
        } else {
            self.vessels.iter().zip(self.felt.iter_mut()).for_each(work);
        }
    }

    /// Every vessel's hull as the pair models see it, from its state and water now.
    fn refresh_hulls(&mut self) {
        let (vessels, felt) = (&self.vessels, &self.felt);
        map_indexed(vessels.len(), &mut self.hulls, |i| {
            hull(&vessels[i], &felt[i])
        });
    }

    /// Stage 2: the broad phase's candidate pairs.
    pub fn broad_phase(&mut self) {
        if self.hulls_placed && self.hulls.len() == self.vessels.len() {
            // The events stage left every hull where its vessel is; only the water has been
            // sensed anew since (a vessel moved from outside the world gets a new hull).
            for ((h, v), f) in self.hulls.iter_mut().zip(&self.vessels).zip(&self.felt) {
                if h.x == v.state[0] && h.y == v.state[1] && h.psi == v.state[2] {
                    h.depth = f.local.depth_m;
                } else {
                    *h = hull(v, f);
                }
            }
        } else {
            self.refresh_hulls();
        }
        self.broad.update(self.hulls.iter().map(|h| {
            hull_box(
                [h.x, h.y],
                (h.sin_psi, h.cos_psi),
                h.lpp,
                h.beam,
                INTERACTION_RANGE_L * h.lpp,
            )
        }));
    }

    /// Stage 3: every candidate pair's blockage and ship-to-ship forces, evaluated in
    /// parallel into the pair workspace, and summed into both vessels in the pairs' fixed
    /// order.
    pub fn pairs(&mut self) {
        let (vessels, felt, hulls) = (&self.vessels, &self.felt, &self.hulls);
        let (models, policy) = (self.models, self.policy);
        let pairs = &self.broad.pairs;
        map_indexed(pairs.len(), &mut self.pair_out, |k| {
            let (i, j) = pairs[k];
            pair_effect(vessels, felt, hulls, i, j, &models, policy)
        });
        // Each vessel's pairs, in the pairs' order (a counting sort into `incidence`), so that
        // every vessel sums its contributions in that fixed order, in parallel.
        let n = self.vessels.len();
        let start = &mut self.incidence_start;
        start.clear();
        start.resize(n + 1, 0);
        for &(i, j) in pairs {
            start[i + 1] += 1;
            start[j + 1] += 1;
        }
        for k in 0..n {
            start[k + 1] += start[k];
        }
        self.incidence.resize(2 * pairs.len(), 0);
        self.cursor.clear();
        self.cursor.extend_from_slice(&start[..n]);
        for (k, &(i, j)) in pairs.iter().enumerate() {
            for v in [i, j] {
                self.incidence[self.cursor[v] as usize] = k as u32;
                self.cursor[v] += 1;
            }
        }
        let (start, incidence, out) = (&self.incidence_start, &self.incidence, &self.pair_out);
        let (dt, hulls) = (self.dt, &self.hulls);
        let work = |(k, (f, v)): (usize, (&mut Felt, &mut Vessel))| {
            for &pk in &incidence[start[k] as usize..start[k + 1] as usize] {
                let (i, j) = pairs[pk as usize];
                let o = &out[pk as usize];
                let side = usize::from(i != k);
                f.other_ships_area_m2 += o.area[side];
                let other = if side == 0 { j } else { i };
                if let Some(a) = ahead_of(&hulls[k], &hulls[other])
                    && f.ahead.is_none_or(|b| a.gap_m < b.gap_m)
                {
                    f.ahead = Some(a);
                }
                let Some(p) = o.pair else { continue };
                let e = if side == 0 { p.a } else { p.b };
                f.ships[0] += e.y_n;
                f.ships[1] += e.n_nm;
                if f.pair.is_none_or(|(_, xi, _, _)| e.xi.abs() < xi.abs()) {
                    f.pair = Some((p.kind, e.xi, e.cy, e.cn));
                }
                let mut names = [""; 4];
                let mut m = 0;
                for (out, name) in e.outside.iter().zip(ship_ship::varyani::RATIO_NAMES) {
                    if *out {
                        names[m] = name;
                        m += 1;
                    }
                }
                if m > 0 && dt > 0.0 {
                    let model = match p.kind {
                        Kind::Overtaking => Model::VaryaniOvertaking,
                        _ => Model::VaryaniEncounter,
                    };
                    v.validity.note(model, &names[..m], dt);
                }
            }
        };
        if n >= PARALLEL_MIN_VESSELS {
            self.felt
                .par_iter_mut()
                .zip(self.vessels.par_iter_mut())
                .enumerate()
                .with_min_len(PARALLEL_CHUNK)
                .for_each(work);
        } else {
            self.felt
                .iter_mut()
                .zip(self.vessels.iter_mut())
                .enumerate()
                .for_each(work);
        }
        let c = &mut self.pair_counts;
        for o in &self.pair_out {
            match (o.pair, o.kind) {
                (Some(p), _) if p.kind == Kind::Overtaking => c.overtaking += 1,
                (Some(_), _) => c.encounter += 1,
                (None, Kind::Crossing) => c.crossing += 1,
                (None, _) => c.out_of_range += 1,
            }
        }
    }

    /// Stage 3: each vessel's squat and hull factors, then the bank force. `dt` is the time
    /// counted outside validity boxes (0 while setting up).
    pub fn per_vessel(&mut self, dt: f64) {
        let (models, policy) = (self.models, self.policy);
        let work = |((v, f), stranded): ((&mut Vessel, &mut Felt), &bool)| {
            v.set_water(Water {
                depth: f.local.depth_m,
                section: f.local.section,
                other_ships_area_m2: f.other_ships_area_m2,
            });
            v.sense(dt);
            f.ukc_m = under_keel_clearance(v);
            if models.bank == BankModel::Norrbin && !*stranded {
                let banks = f.local.banks;
                let s = &v.ship;
                let speed = v.speed();
                let mut outside = false;
                for b in banks.into_iter().flatten() {
                    let o = norrbin::force(
                        &norrbin::Input {
                            speed_m_s: speed,
                            lpp_m: s.lpp,
                            beam_m: s.beam,
                            draught_m: s.draught,
                            volume_m3: s.displacement,
                            depth_m: f.local.depth_m,
                            distance_to_toe_m: b.distance_to_toe_m,
                            slope: b.slope,
                            side: b.side,
                        },
                        models.sloped_bank_factors,
                        policy,
                    );
                    f.bank[0] += o.y_n;
                    f.bank[1] += o.n_nm;
                    outside |= o.outside;
                }
                if outside && dt > 0.0 {
                    v.validity.note(Model::NorrbinBank, &["eta0"], dt);
                }
            }
            v.external = [0.0, f.bank[0] + f.ships[0], f.bank[1] + f.ships[1]];
        };
        if self.vessels.len() >= PARALLEL_MIN_VESSELS {
            self.vessels
                .par_iter_mut()
                .zip(self.felt.par_iter_mut())
                .zip(self.stranded.par_iter())
                .with_min_len(PARALLEL_CHUNK)
                .for_each(work);
        } else {
            self.vessels
                .iter_mut()
                .zip(self.felt.iter_mut())
                .zip(&self.stranded)
                .for_each(work);
        }
    }

    /// Stage 4: the helmsmen's orders.
    pub fn helm(&mut self) {
        let dt = self.dt;
        let work = |((h, v), f): ((&mut Helm, &mut Vessel), &Felt)| h.orders(v, f, dt);
        if self.vessels.len() >= PARALLEL_MIN_VESSELS {
            self.helms
                .par_iter_mut()
                .zip(self.vessels.par_iter_mut())
                .zip(self.felt.par_iter())
                .with_min_len(PARALLEL_CHUNK)
                .for_each(work);
        } else {
            self.helms
                .iter_mut()
                .zip(self.vessels.iter_mut())
                .zip(&self.felt)
                .for_each(work);
        }
    }

    /// Stage 5: actuators and RK4 for every vessel, interaction forces held.
    pub fn integrate(&mut self) -> Result<(), Divergence> {
        let (dt, integrator) = (self.dt, self.integrator);
        let work = |(v, stranded): (&mut Vessel, &bool)| {
            if *stranded {
                v.state[3..].fill(0.0);
                v.time += dt;
                Ok(())
            } else {
                v.advance(dt, integrator)
            }
        };
        // Every vessel steps; the first divergence by vessel order is reported, whatever the
        // threads did first.
        let first = if self.vessels.len() >= PARALLEL_MIN_VESSELS {
            self.vessels
                .par_iter_mut()
                .zip(self.stranded.par_iter())
                .with_min_len(PARALLEL_CHUNK)
                .map(work)
                .enumerate()
                .filter_map(|(i, r)| r.err().map(|e| (i, e)))
                .min_by_key(|(i, _)| *i)
        } else {
            self.vessels
                .iter_mut()
                .zip(&self.stranded)
                .map(work)
                .enumerate()
                .filter_map(|(i, r)| r.err().map(|e| (i, e)))
                .min_by_key(|(i, _)| *i)
        };
        self.time += dt;
        match first {
            Some((_, e)) => Err(e),
            None => Ok(()),
        }
    }

    /// Stage 7: grounding, bank contact, hull contact, near misses. What holds is found in
    /// parallel (per vessel, then per pair); the log is then written in the world's order.
    pub fn events(&mut self) {
        let (t, dt) = (self.time, self.dt);
        let (vessels, felt) = (&self.vessels, &self.felt);
        map_indexed(vessels.len(), &mut self.flags, |i| {
            let (v, f) = (&vessels[i], &felt[i]);
            // The side reaches a bank at the keel's depth: the toe, plus the slope's run from
            // the bottom up to the keel. Off the fairway counts as on the bank.
            u8::from(f.ukc_m <= 0.0)
                | (u8::from(f.local.side_on_bank(v.ship.beam, v.sensed.teff)) << 1)
        });
        for i in 0..self.vessels.len() {
            let v = &self.vessels[i];
            let (id, p, fl) = (self.ids[i], [v.state[0], v.state[1]], self.flags[i]);
            self.events
                .set(i, id, EventKind::Grounding, fl & 1 != 0, t, dt, p);
            let bank = fl & 2 != 0;
            self.events
                .set(i, id, EventKind::BankContact, bank, t, dt, p);
            self.stranded[i] |= bank;
        }
        // Hull contact and domains, on the broad phase's pairs (both are well within range),
        // from the hulls where they are now (the next step's broad phase starts from them).
        self.refresh_hulls();
        self.hulls_placed = true;
        let (hulls, pairs, domain) = (&self.hulls, &self.broad.pairs, self.models.domain);
        map_indexed(pairs.len(), &mut self.flags, |k| {
            let (i, j) = pairs[k];
            let (a, b) = (&hulls[i], &hulls[j]);
            u8::from(contact::touching(a, b))
                | (u8::from(domain.violated(a, b) || domain.violated(b, a)) << 1)
        });
        self.events.begin_pairs();
        for (k, &fl) in self.flags.iter().enumerate() {
            if fl == 0 {
                continue;
            }
            let (i, j) = self.broad.pairs[k];
            let (a, b) = (&self.hulls[i], &self.hulls[j]);
            let ids = (self.ids[i], self.ids[j]);
            let mid = [0.5 * (a.x + b.x), 0.5 * (a.y + b.y)];
            let class = || ship_ship::colreg::classify(a, b);
            if fl & 1 != 0 {
                self.events
                    .pair_holds(ids, EventKind::HullContact, t, dt, mid, class);
                self.stranded[i] = true;
                self.stranded[j] = true;
            }
            if fl & 2 != 0 {
                self.events
                    .pair_holds(ids, EventKind::NearMiss, t, dt, mid, class);
            }
        }
        self.events.end_pairs();
    }
}

/// out[k] = f(k) for k in 0..n, on rayon's threads for n of [`PARALLEL_MIN_VESSELS`] or more
/// (the same values either way), reusing `out`'s storage.
fn map_indexed<O: Send>(n: usize, out: &mut Vec<O>, f: impl Fn(usize) -> O + Sync + Send) {
    if n >= PARALLEL_MIN_VESSELS {
        (0..n)
            .into_par_iter()
            .with_min_len(PARALLEL_CHUNK)
            .map(f)
            .collect_into_vec(out);
    } else {
        out.clear();
        out.extend((0..n).map(f));
    }
}

/// What one pair does to its two vessels: the section each adds to the other's blockage, and
/// the ship-to-ship forces.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PairEffect {
    /// Section area added to [vessel i, vessel j]'s cross-section, m^2.
    pub area: [f64; 2],
    /// The pair's class by its headings.
    pub kind: Kind,
    pub pair: Option<ship_ship::Pair>,
}

/// Evaluate pair (i, j) from the vessels' states and this step's water (read only).
#[allow(clippy::too_many_arguments)]
fn pair_effect(
    vessels: &[Vessel],
    felt: &[Felt],
    hulls: &[ship_ship::Hull],
    i: usize,
    j: usize,
    models: &Models,
    policy: ValidityPolicy,
) -> PairEffect {
    let (a, b) = (&hulls[i], &hulls[j]);
    // Blockage: the other ship's section, weighed by how much of it is alongside and, in open
    // water, by how much of its beam lies within Barrass's width of influence (so that it fades
    // in smoothly); in a channel it blocks the same cross-section.
    let area = |own: &ship_ship::Hull, other: &ship_ship::Hull, k: usize| {
        let lateral_share = match felt[k].local.section {
            Section::Channel { .. } => 1.0,
            Section::Open => {
                let fb = barrass::width_of_influence_m(vessels[k].ship.block_coefficient, own.beam);
                let sp = ship_ship::lateral(own, other).abs();
                ((0.5 * fb + 0.5 * other.beam - sp) / other.beam).clamp(0.0, 1.0)
            }
        };
        lateral_share * ship_ship::alongside_fraction(own, other) * other.beam * other.draught
    };
    PairEffect {
        area: [area(a, b, i), area(b, a, j)],
        kind: ship_ship::classify(a, b),
        pair: match models.ship_ship {
            ShipShipModel::None => None,
            ShipShipModel::Varyani => ship_ship::varyani(a, b, &models.varyani, policy),
        },
    }
}

/// A vessel as the pair models see it.
fn hull(v: &Vessel, f: &Felt) -> ship_ship::Hull {
    ship_ship::Hull::new(
        v.state[0],
        v.state[1],
        v.state[2],
        v.speed(),
        v.ship.lpp,
        v.ship.beam,
        v.ship.draught,
        f.local.depth_m,
    )
}

/// Under-keel clearance at the deepest end, m: depth minus the static draught at bow and
/// stern (trim T_aft - T_fwd) plus the squat there.
pub fn under_keel_clearance(v: &Vessel) -> f64 {
    let s = &v.ship;
    let q = v.sensed.squat;
    let fwd = s.draught - 0.5 * s.trim + q.bow_m();
    let aft = s.draught + 0.5 * s.trim + q.stern_m();
    v.sensed.depth - fwd.max(aft)
}
