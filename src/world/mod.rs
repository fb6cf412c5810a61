//! Many vessels in one waterway: the step pipeline (README "Models and their sources", World).
//!
//! [`World::step`] runs named stages ([`STAGES`]) over flat per-vessel arrays:
//! 1. [`World::sense`]: each vessel's local water (depth, banks, cross-section);
//! 2. [`World::broad_phase`]: the candidate pairs ([`broad_phase`]: hull boxes inflated by the
//!    interaction range in a parry2d bounding-volume hierarchy);
//! 3. [`World::pairs`]: every candidate pair once for both ships: the ship-to-ship model and
//!    the blockage each adds to the other's cross-section (thesis section 3) ([`pairs`]),
//!    and each helmsman's vessel ahead and most pressing threat;
//! 4. [`World::reaches`]: the reaches' meeting rules: who may enter a reach that ships may
//!    not meet in, and who waits ([`reaches`]);
//! 5. [`World::per_vessel`]: squat, Teff and the shallow-water factors (the vessel's own
//!    `sense`), and the bank force from each bank;
//! 6. [`World::helm`]: each helmsman's orders;
//! 7. [`World::integrate`]: hull, propeller, rudder and the interaction forces of this step
//!    held constant through RK4;
//! 8. [`World::events`]: grounding, bank contact, hull contact (hull outlines, [`contact`]) and
//!    near misses (the other ship's midship in a ship's domain), each noted once when it
//!    starts, with the time spent in it.
//!
//! Stages 5 to 7 read and write only their own vessel, so outside profiling they run as one
//! sweep over the vessels ([`World::vessel_stages`]: each vessel's data is visited once per
//! step instead of three times); with `profile` set they run one after the other, so that
//! [`StageTimes`] can time each. The results are the same either way, and profiling never
//! changes a result. Worlds of [`PARALLEL_MIN_VESSELS`] or more run every stage that can on
//! rayon's threads, and every vessel sums its pair contributions in the pairs' sorted order,
//! so results are byte-identical for any thread count. The world owns its workspaces (`felt`,
//! `hulls`, the pair effects, the broad phase's tree), reused every step.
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

pub mod broad_phase;
pub mod contact;
pub mod events;
mod felt;
pub mod pairs;
pub mod queue;
pub mod reaches;
mod vessel_stages;

use std::time::{Duration, Instant};

use crate::error::Divergence;
use crate::helm::Helm;
use crate::interaction::Models;
use crate::interaction::ship_ship;
use crate::ship::{Integrator, Vessel};
use crate::validity::ValidityPolicy;
use crate::water::Waterway;

use broad_phase::{BroadPhase, INTERACTION_RANGE_L, PERCEPTION_AHEAD_L, hull_box_ahead};
use rayon::prelude::*;

/// Worlds with at least this many vessels run their per-vessel stages on rayon's threads; a
/// smaller world is faster on one (the stages' results do not depend on it).
pub const PARALLEL_MIN_VESSELS: usize = 64;
/// Vessels per rayon task.
pub const PARALLEL_CHUNK: usize = 64;
pub use events::{Condition, Event, EventKind};
pub use felt::Felt;
pub use pairs::{Ahead, PairEffect, ahead_of};

/// The stages of a step, in order (README "Models and their sources", World).
pub const STAGES: [&str; 8] = [
    "sense",
    "broad_phase",
    "pairs",
    "reaches",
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
    /// The water level above the datum of the waterway's depths, m, raising every depth the
    /// vessels sense ([`crate::water::tide`]); a traffic with a tide sets it every step.
    pub water_level_m: f64,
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
    /// Per pair and per vessel flags of the events stage (workspace).
    flags: Vec<u8>,
    vessel_flags: Vec<u8>,
    /// Each vessel's pairs (indices into the pairs), vessel by vessel from
    /// `incidence_start[k]`, and the fill cursor (workspace).
    incidence: Vec<u32>,
    incidence_start: Vec<u32>,
    cursor: Vec<u32>,
    /// Which vessels lie in a queue this step ([`queue`]; workspace of [`World::pairs`]).
    queued: Vec<bool>,
    /// The claims on reaches with a meeting rule (workspace of [`World::reaches`]).
    reach_claims: Vec<reaches::Entry>,
    /// The reach stage's verdicts (world index, the ship waited for), before they are told.
    reach_verdicts: Vec<(usize, Option<usize>)>,
    /// The gaps between junction paths worked out so far, m, by the two paths' addresses
    /// ([`reaches`]); only looked up, never iterated.
    junction_gaps: std::collections::HashMap<(usize, usize), f64>,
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
            water_level_m: 0.0,
            felt: vec![Felt::empty(local); n],
            events: events::Log::new(n),
            stranded: vec![false; n],
            hulls: Vec::with_capacity(n),
            hulls_placed: false,
            broad: BroadPhase::default(),
            pair_out: Vec::new(),
            flags: Vec::new(),
            vessel_flags: Vec::new(),
            incidence: Vec::new(),
            incidence_start: Vec::new(),
            cursor: Vec::new(),
            queued: Vec::new(),
            reach_claims: Vec::new(),
            reach_verdicts: Vec::new(),
            junction_gaps: std::collections::HashMap::new(),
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
    pub fn insert(&mut self, mut vessel: Vessel, helm: Helm) -> usize {
        // Its clock is the world's: its helmsman's decisions are timed by it.
        vessel.time = self.time;
        let id = self.next_id;
        self.next_id += 1;
        let local = self.waterway.sense_at_level(
            vessel.state[0],
            vessel.state[1],
            vessel.state[2],
            None,
            self.water_level_m,
        );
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
            + self.vessel_flags.capacity()
            + (self.incidence.capacity() + self.incidence_start.capacity() + self.cursor.capacity())
                * size_of::<u32>()
            + self.events.ongoing_bytes()
    }

    /// The world index of the vessel with id `id`, if it is in the world.
    pub fn index_of(&self, id: usize) -> Option<usize> {
        self.ids.binary_search(&id).ok()
    }

    /// Each vessel's condition now, in world order.
    pub fn conditions_into(&self, out: &mut Vec<Condition>) {
        self.events.conditions_into(|id| self.index_of(id), out);
    }

    /// One step of the world: the stages of [`STAGES`], each timed when `profile` is set.
    pub fn step(&mut self) -> Result<(), Divergence> {
        if !self.profile {
            self.sense_and_broad_phase();
            self.pairs();
            self.reaches();
            self.vessel_stages()?;
            self.events();
            self.stage_times.steps += 1;
            return Ok(());
        }
        let stages: [Stage; STAGES.len()] = [
            |w| w.sense(),
            World::broad_phase,
            World::pairs,
            World::reaches,
            |w| w.per_vessel(w.dt),
            World::helm,
            |w| {
                w.diverged = w.integrate().err();
            },
            World::events,
        ];
        for (k, stage) in stages.iter().enumerate() {
            let t = Instant::now();
            stage(self);
            self.stage_times.by_stage[k] += t.elapsed();
            if let Some(e) = self.diverged.take() {
                return Err(e);
            }
        }
        self.stage_times.steps += 1;
        Ok(())
    }

    /// Stage 1: the local water of every vessel; clears last step's interaction.
    pub fn sense(&mut self) {
        sense_all(
            &self.waterway,
            self.water_level_m,
            &self.vessels,
            &mut self.felt,
        );
    }

    /// Every vessel's hull as the pair models see it, from its state and water now, and its
    /// box for the broad phase (inflated by the interaction range).
    fn refresh_hulls(&mut self) {
        let (boxes, _) = self.broad.boxes_and_pairs();
        hulls_into(&self.vessels, &self.felt, &mut self.hulls, boxes);
    }

    /// Stage 2: the broad phase's candidate pairs.
    pub fn broad_phase(&mut self) {
        self.place_hulls();
        self.hull_depths();
        self.broad.find_pairs();
    }

    /// Make sure every hull and its box are where its vessel is: the events stage left them
    /// so, unless vessels entered or left, or a vessel was moved from outside the world.
    fn place_hulls(&mut self) {
        let placed = self.hulls_placed
            && self.hulls.len() == self.vessels.len()
            && self
                .hulls
                .iter()
                .zip(&self.vessels)
                .all(|(h, v)| h.x == v.state[0] && h.y == v.state[1] && h.psi == v.state[2]);
        if !placed {
            self.refresh_hulls();
        }
    }

    /// The hulls' depths from this step's water.
    fn hull_depths(&mut self) {
        let work = |(h, f): (&mut ship_ship::Hull, &Felt)| h.depth = f.local.depth_m;
        if self.hulls.len() >= PARALLEL_MIN_VESSELS {
            self.hulls
                .par_iter_mut()
                .zip(self.felt.par_iter())
                .with_min_len(PARALLEL_CHUNK)
                .for_each(work);
        } else {
            self.hulls.iter_mut().zip(&self.felt).for_each(work);
        }
    }

    /// Stages 1 and 2 at once, for a step that is not profiled: the broad phase's tree
    /// (which needs only the hulls' boxes, placed by the last step) is updated on one thread
    /// while the vessels sense their water on the others. The same results as one stage
    /// after the other.
    fn sense_and_broad_phase(&mut self) {
        self.place_hulls();
        let (water, level, vessels, felt, broad) = (
            &self.waterway,
            self.water_level_m,
            &self.vessels,
            &mut self.felt,
            &mut self.broad,
        );
        if vessels.len() >= PARALLEL_MIN_VESSELS {
            rayon::join(
                || sense_all(water, level, vessels, felt),
                || broad.find_pairs(),
            );
        } else {
            sense_all(water, level, vessels, felt);
            broad.find_pairs();
        }
        self.hull_depths();
    }

    /// Stage 8: grounding, bank contact, hull contact, near misses. What holds is found in
    /// parallel (per vessel, then per pair); the log is then written in the world's order.
    pub fn events(&mut self) {
        let (t, dt, n) = (self.time, self.dt, self.vessels.len());
        let (vessels, felt) = (&self.vessels, &self.felt);
        map_indexed(n, &mut self.vessel_flags, |i| {
            let (v, f) = (&vessels[i], &felt[i]);
            // The side reaches a bank at the keel's depth: the toe, plus the slope's run from
            // the bottom up to the keel. Off the fairway counts as on the bank.
            u8::from(f.ukc_m <= 0.0)
                | (u8::from(f.local.side_on_bank(v.ship.beam, v.sensed.teff)) << 1)
        });
        // At once: the vessels' events written into the log, in order, on one thread; and on
        // the others, the hulls placed where the vessels are now (the next step's broad phase
        // starts from them) and each pair's hull contact and domains tested (both are well
        // within the broad phase's range).
        let (log, stranded, ids, vflags) = (
            &mut self.events,
            &mut self.stranded,
            &self.ids,
            &self.vessel_flags,
        );
        let mut log_vessels = || {
            for i in 0..n {
                let v = &vessels[i];
                let (id, p, fl) = (ids[i], [v.state[0], v.state[1]], vflags[i]);
                log.set(i, id, EventKind::Grounding, fl & 1 != 0, t, dt, p);
                let bank = fl & 2 != 0;
                log.set(i, id, EventKind::BankContact, bank, t, dt, p);
                stranded[i] |= bank;
            }
        };
        let (hulls, pair_flags, domain) = (&mut self.hulls, &mut self.flags, self.models.domain);
        let (boxes, pairs) = self.broad.boxes_and_pairs();
        let mut test_pairs = || {
            hulls_into(vessels, felt, hulls, boxes);
            let hulls = &*hulls;
            map_indexed(pairs.len(), pair_flags, |k| {
                let (i, j) = pairs[k];
                let (a, b) = (&hulls[i], &hulls[j]);
                u8::from(contact::touching(a, b))
                    | (u8::from(domain.violated(a, b) || domain.violated(b, a)) << 1)
            });
        };
        if n >= PARALLEL_MIN_VESSELS {
            rayon::join(log_vessels, test_pairs);
        } else {
            log_vessels();
            test_pairs();
        }
        self.hulls_placed = true;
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

/// Every vessel's hull from its state and water, and its broad-phase box (inflated by the
/// interaction range, and reaching the perception range ahead).
fn hulls_into(
    vessels: &[Vessel],
    felt: &[Felt],
    hulls: &mut Vec<ship_ship::Hull>,
    boxes: &mut Vec<parry2d_f64::bounding_volume::Aabb>,
) {
    map_indexed(vessels.len(), hulls, |i| hull(&vessels[i], &felt[i]));
    let hulls = &*hulls;
    map_indexed(hulls.len(), boxes, |i| {
        let h = &hulls[i];
        hull_box_ahead(
            [h.x, h.y],
            (h.sin_psi, h.cos_psi),
            h.lpp,
            h.beam,
            INTERACTION_RANGE_L * h.lpp,
            PERCEPTION_AHEAD_L * h.lpp,
        )
    });
}

/// Every vessel's local water into `felt` (emptied of last step's interaction), each
/// vessel's last corridor its hint.
fn sense_all(water: &Waterway, level_m: f64, vessels: &[Vessel], felt: &mut [Felt]) {
    let work = |(v, f): (&Vessel, &mut Felt)| {
        let hint = f.local.corridor;
        *f = Felt::empty(water.sense_at_level(v.state[0], v.state[1], v.state[2], hint, level_m));
    };
    if vessels.len() >= PARALLEL_MIN_VESSELS {
        vessels
            .par_iter()
            .zip(felt.par_iter_mut())
            .with_min_len(PARALLEL_CHUNK)
            .for_each(work);
    } else {
        vessels.iter().zip(felt.iter_mut()).for_each(work);
    }
}

/// out[k] = f(k) for k in 0..n, on rayon's threads for n of [`PARALLEL_MIN_VESSELS`] or more
/// (the same values either way), reusing `out`'s storage.
fn map_indexed<O: Send>(n: usize, out: &mut Vec<O>, f: impl Fn(usize) -> O + Sync + Send) {
    // Grow by an eighth over the need, not by doubling: the number of pairs drifts up and
    // down by a few from step to step, and a doubled buffer would be half empty.
    if out.capacity() < n {
        out.clear();
        out.reserve_exact(n + n / 8);
    }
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

/// A vessel's hull as the pair models see it, from its state and the water it felt.
pub fn hull(v: &Vessel, f: &Felt) -> ship_ship::Hull {
    let (sin_psi, cos_psi) = v.heading_sin_cos();
    ship_ship::Hull {
        x: v.state[0],
        y: v.state[1],
        psi: v.state[2],
        speed: v.speed(),
        lpp: v.ship.lpp,
        beam: v.ship.beam,
        draught: v.ship.draught,
        depth: f.local.depth_m,
        sin_psi,
        cos_psi,
    }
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
