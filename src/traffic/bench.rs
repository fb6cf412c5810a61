//! A generated traffic world of any size, for sizing runs (`narrows bench world`, and the
//! criterion scaling benchmark).
//!
//! The network is a field of parallel two-way channels, each [`CHANNEL_LENGTH_M`] long,
//! [`CHANNEL_WIDTH_M`] wide at the bottom and [`CHANNEL_DEPTH_M`] deep (H/T = 1.38 for the
//! thesis ship, so the shallow-water factors, squat and bank forces all act), set
//! [`CHANNEL_SPACING_M`] apart so that the channels do not see each other. Thesis ships sail
//! both lanes (a quarter width to starboard of the centreline) at 5 m/s with the route
//! helmsman, one every [`SPACING_M`] along each lane, the two lanes staggered by half of that.
//! Each ship then has on average about four others within the interaction range (the two
//! next in its lane and two or three meeting in the other), the density of a busy port
//! (target: at most five), and about six within the broad phase's reach, which stretches
//! ahead for the helmsmen's perception ([`crate::world::broad_phase::PERCEPTION_AHEAD_L`]);
//! [`Stats`] counts the latter.

use std::sync::Arc;

use crate::error::InputError;
use crate::fairway::{Bank, Fairway, Node, NodeKind, RawLeg, Traffic as LegTraffic};
use crate::helm::los::Track;
use crate::helm::route::{RouteFollower, RouteHelmSpec, RouteParams};
use crate::helm::{Helm, neutral_rudder};
use crate::interaction::Models;
use crate::record::mcap::{RecordOptions, RecordStats, Recorder};
use crate::ship::{Integrator, ModelOptions, Vessel, Water, library};
use crate::validity::ValidityPolicy;
use crate::water::{FairwayWater, Waterway};
use crate::world::World;

pub const CHANNEL_LENGTH_M: f64 = 40_000.0;
pub const CHANNEL_WIDTH_M: f64 = 400.0;
pub const CHANNEL_DEPTH_M: f64 = 12.0;
pub const CHANNEL_SPACING_M: f64 = 3_000.0;
/// Distance between ships in a lane, m.
pub const SPACING_M: f64 = 600.0;
pub const SPEED_M_S: f64 = 5.0;
/// Ships start this far from a channel's ends, m.
const END_MARGIN_M: f64 = 1_000.0;

/// Ships per lane of one channel.
fn per_lane() -> usize {
    ((CHANNEL_LENGTH_M - 2.0 * END_MARGIN_M) / SPACING_M) as usize
}

fn node(id: impl Into<String>, kind: NodeKind, position: [f64; 2]) -> Node {
    Node {
        id: id.into(),
        kind,
        position,
    }
}

/// A straight two-way leg `width_m` wide at the bottom, [`CHANNEL_DEPTH_M`] deep, its banks
/// sloped 1 in 3.
fn two_way_leg(id: impl Into<String>, from: &str, to: &str, width_m: f64) -> RawLeg {
    two_way_leg_deep(id, from, to, width_m, CHANNEL_DEPTH_M)
}

/// [`two_way_leg`] `depth_m` deep.
fn two_way_leg_deep(
    id: impl Into<String>,
    from: &str,
    to: &str,
    width_m: f64,
    depth_m: f64,
) -> RawLeg {
    RawLeg {
        id: id.into(),
        from: from.to_string(),
        to: to.to_string(),
        points: Vec::new(),
        bottom_width_m: width_m,
        depth_m,
        left: Bank::Sloped { slope: 3.0 },
        right: Bank::Sloped { slope: 3.0 },
        speed_limit_kn: None,
        traffic: LegTraffic::TwoWay,
        max_beam_sum_m: None,
        lane_offset_m: None,
    }
}

/// A generated fairway of `nodes` and `legs`, named `name`.
fn generated(
    name: &str,
    description: String,
    nodes: Vec<Node>,
    legs: Vec<RawLeg>,
) -> Result<Fairway, InputError> {
    Fairway::build(
        name.into(),
        description,
        None,
        nodes,
        legs,
        &format!("generated {name}"),
        &|node, i| format!("{}[{i}]", if node { "node" } else { "leg" }),
    )
}

/// The field of channels that holds `vessels` ships.
pub fn network(vessels: usize) -> Result<Fairway, InputError> {
    let channels = vessels.div_ceil(2 * per_lane()).max(1);
    let mut nodes = Vec::new();
    let mut legs = Vec::new();
    for c in 0..channels {
        let east = c as f64 * CHANNEL_SPACING_M;
        for (end, north) in [("s", 0.0), ("n", CHANNEL_LENGTH_M)] {
            nodes.push(node(
                format!("c{c}-{end}"),
                NodeKind::Entrance,
                [north, east],
            ));
        }
        let (from, to) = (format!("c{c}-s"), format!("c{c}-n"));
        legs.push(two_way_leg(format!("c{c}"), &from, &to, CHANNEL_WIDTH_M));
    }
    generated(
        "network",
        format!("{channels} parallel two-way channels"),
        nodes,
        legs,
    )
}

/// Two straight two-way channels crossing at right angles at the origin, one north-south and
/// one east-west, each [`CHANNEL_WIDTH_M`] wide at the bottom, [`CHANNEL_DEPTH_M`] deep and
/// `half_length_m` from the junction to each entrance: a crossing set up by hand.
pub fn crossing(half_length_m: f64) -> Result<Fairway, InputError> {
    let h = half_length_m;
    let w = CHANNEL_WIDTH_M;
    generated(
        "crossing",
        "two channels crossing at right angles".into(),
        vec![
            node("j", NodeKind::Junction, [0.0, 0.0]),
            node("s", NodeKind::Entrance, [-h, 0.0]),
            node("n", NodeKind::Entrance, [h, 0.0]),
            node("w", NodeKind::Entrance, [0.0, -h]),
            node("e", NodeKind::Entrance, [0.0, h]),
        ],
        vec![
            two_way_leg("sj", "s", "j", w),
            two_way_leg("jn", "j", "n", w),
            two_way_leg("wj", "w", "j", w),
            two_way_leg("je", "j", "e", w),
        ],
    )
}

/// A straight two-way channel north from the origin, `length_m` long, [`CHANNEL_WIDTH_M`]
/// wide at the bottom and `depth_m` deep (set up by hand: the water's depth against a ship).
pub fn straight(length_m: f64, depth_m: f64) -> Result<Fairway, InputError> {
    generated(
        "straight",
        format!("a straight channel {depth_m} m deep"),
        vec![
            node("s", NodeKind::Entrance, [0.0, 0.0]),
            node("n", NodeKind::Entrance, [length_m, 0.0]),
        ],
        vec![two_way_leg_deep("c", "s", "n", CHANNEL_WIDTH_M, depth_m)],
    )
}

/// A straight two-way channel north from the origin: `narrow_m` long and `narrow_width_m`
/// wide at the bottom, then `wide_m` long and [`CHANNEL_WIDTH_M`] wide, [`CHANNEL_DEPTH_M`]
/// deep: a reach too narrow to overtake in, and one wide enough (set up by hand).
pub fn narrows_then_wide(
    narrow_m: f64,
    narrow_width_m: f64,
    wide_m: f64,
) -> Result<Fairway, InputError> {
    generated(
        "reaches",
        "a narrow reach, then a wide one".into(),
        vec![
            node("s", NodeKind::Entrance, [0.0, 0.0]),
            node("m", NodeKind::Junction, [narrow_m, 0.0]),
            node("n", NodeKind::Entrance, [narrow_m + wide_m, 0.0]),
        ],
        vec![
            two_way_leg("narrow", "s", "m", narrow_width_m),
            two_way_leg("wide", "m", "n", CHANNEL_WIDTH_M),
        ],
    )
}

/// A world of `vessels` thesis ships on [`network`], all sailing.
pub fn world(vessels: usize) -> Result<World, InputError> {
    world_with(vessels, &RouteHelmSpec::default())
}

/// [`world`] with the route helmsman `helm` (for instance with avoidance off, to measure it).
pub fn world_with(vessels: usize, helm: &RouteHelmSpec) -> Result<World, InputError> {
    let lane = 0.25 * CHANNEL_WIDTH_M;
    let per_lane = per_lane();
    let ships = (0..vessels).map(|k| {
        let (channel, rest) = (k / (2 * per_lane), k % (2 * per_lane));
        let (north_bound, slot) = (rest % 2 == 0, rest / 2);
        let east = channel as f64 * CHANNEL_SPACING_M;
        let along = END_MARGIN_M + slot as f64 * SPACING_M;
        if north_bound {
            ([along, east + lane], [CHANNEL_LENGTH_M, east + lane])
        } else {
            let north = CHANNEL_LENGTH_M - along - 0.5 * SPACING_M;
            ([north, east - lane], [0.0, east - lane])
        }
    });
    sailing(vessels, ships, std::slice::from_ref(helm))
}

/// A world of thesis ships on the channels of [`network`] (as many as `vessels` needs), each
/// sailing at 5 m/s with a route helmsman from its start to its end on a straight track, given
/// as ([north, east] start, end): an encounter set up by hand (tests, studies). Ship k has the
/// helmsman `helms[k]`, the last one for the ships beyond them (one for all: `&[spec]`).
pub fn sailing(
    vessels: usize,
    ships: impl Iterator<Item = ([f64; 2], [f64; 2])>,
    helms: &[RouteHelmSpec],
) -> Result<World, InputError> {
    sailing_on(network(vessels)?, vessels, ships, helms)
}

/// [`sailing`] on `fairway`, whose legs are all as deep as the water at the first ship's start.
pub fn sailing_on(
    fairway: Fairway,
    vessels: usize,
    ships: impl Iterator<Item = ([f64; 2], [f64; 2])>,
    helms: &[RouteHelmSpec],
) -> Result<World, InputError> {
    let ships: Vec<_> = ships.collect();
    let fairway = Arc::new(FairwayWater::new(fairway));
    let waterway = Waterway::Fairway(fairway);
    let ship = library::load("thesis")?;
    // One template vessel in the channels' water: its revolutions and neutral rudder hold
    // for every ship (all sail the same water at the same speed).
    let mut template = Vessel::new(
        "template",
        ship.clone(),
        CHANNEL_DEPTH_M,
        ModelOptions::default(),
    );
    // The water at the first ship's start (all sail the same depth).
    let at = ships
        .first()
        .map_or([END_MARGIN_M, 0.25 * CHANNEL_WIDTH_M], |s| s.0);
    let local = waterway.sense(at[0], at[1], 0.0);
    template.set_water(Water {
        depth: local.depth_m,
        section: local.section,
        other_ships_area_m2: 0.0,
    });
    template.set_reference_speed(SPEED_M_S);
    template.state[3] = SPEED_M_S;
    let n = template.self_propulsion_rps(SPEED_M_S).ok_or_else(|| {
        InputError::new(
            "generated network",
            "speed",
            "the thesis ship cannot hold 5 m/s",
            "",
        )
    })?;
    template.rps = n;
    template.rps_order = n;
    let neutral = neutral_rudder(&template)
        .map_err(|e| InputError::new("generated network", "rudder", e, ""))?;
    template.rudder = neutral;
    template.rudder_order = neutral;
    if helms.is_empty() {
        return Err(InputError::new(
            "generated network",
            "helms",
            "no route helmsman was given",
            "give one for all the ships, or one for each",
        ));
    }
    let params: Vec<_> = helms
        .iter()
        .map(|h| Arc::new(RouteParams::new(h, ship.lpp, ship.beam, ship.draught)))
        .collect();
    let mut vs = Vec::with_capacity(vessels);
    let mut helms = Vec::with_capacity(vessels);
    for (k, &(p, end)) in ships.iter().enumerate() {
        let params = &params[k.min(params.len() - 1)];
        let mut v = template.clone();
        v.name = format!("v{k}");
        let psi = (end[1] - p[1]).atan2(end[0] - p[0]);
        v.state = [p[0], p[1], psi, SPEED_M_S, 0.0, 0.0];
        let track = Arc::new(Track::new(
            vec![p, end],
            vec![f64::INFINITY],
            params.los.acceptance_m,
        ));
        helms.push(Helm::Route(RouteFollower::new(
            track,
            params.clone(),
            &v,
            SPEED_M_S,
            neutral,
        )));
        vs.push(v);
    }
    Ok(World::new(
        vs,
        helms,
        waterway,
        Models::default(),
        ValidityPolicy::default(),
        0.1,
        Integrator::Rk4,
    ))
}

/// What a world holds, per vessel.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Stats {
    /// Candidate pairs from the broad phase, per vessel (each pair counted once).
    pub pairs_per_vessel: f64,
    /// Vessels within the broad phase's range of a vessel, on average (2 x pairs).
    pub neighbours_per_vessel: f64,
    /// The world's memory, bytes per vessel (vessels, helmsmen, what they felt, the broad
    /// phase's boxes and pairs, the pair workspace).
    pub bytes_per_vessel: f64,
}

pub fn stats(w: &World) -> Stats {
    let n = w.vessels.len().max(1) as f64;
    let pairs = w.broad.pairs.len() as f64;
    Stats {
        pairs_per_vessel: pairs / n,
        neighbours_per_vessel: 2.0 * pairs / n,
        bytes_per_vessel: w.memory_bytes() as f64 / n,
    }
}

/// What recording the run log costs a world: the same number of steps timed without and
/// with a [`Recorder`] observing every step, in alternating rounds (the machine's speed
/// drifts; each round's ratio is taken, and the median reported).
#[derive(Debug, Clone, PartialEq)]
pub struct RecordingCost {
    pub steps: u64,
    pub vessels: usize,
    /// Wall time of all the plain rounds, s.
    pub plain_s: f64,
    /// Wall time of all the recorded rounds, s (the recorder's first sample, which opens every
    /// vessel's channels, is taken before the timing starts).
    pub recorded_s: f64,
    /// Each round's recorded / plain - 1.
    pub rounds: Vec<f64>,
    pub stats: RecordStats,
    pub file_bytes: u64,
}

impl RecordingCost {
    /// Recording's share of the step time: the median round's (recorded - plain) / plain.
    pub fn fraction(&self) -> f64 {
        let mut r = self.rounds.clone();
        r.sort_by(f64::total_cmp);
        r[r.len() / 2]
    }
    /// Recording's share over all rounds: recorded / plain - 1 of the summed times.
    pub fn overall(&self) -> f64 {
        self.recorded_s / self.plain_s - 1.0
    }
    /// File bytes per vessel-sample.
    pub fn bytes_per_vessel_sample(&self) -> f64 {
        self.file_bytes as f64 / self.stats.vessel_samples.max(1) as f64
    }
}

/// Rounds of [`recording_cost`].
pub const ROUNDS: u64 = 5;

/// Step `w` for `steps` steps in [`ROUNDS`] rounds, each a block without recording and a block
/// with a run log at `hz` written to `path`.
pub fn recording_cost(
    w: &mut World,
    steps: u64,
    hz: f64,
    path: &std::path::Path,
) -> Result<RecordingCost, crate::Error> {
    let options = RecordOptions::at_rate(hz);
    let mut rec = Recorder::create(path, &options, &w.waterway)?;
    rec.observe(w)?;
    let block = steps.div_ceil(ROUNDS).max(1);
    let (mut plain_s, mut recorded_s, mut rounds) = (0.0, 0.0, Vec::new());
    for _ in 0..ROUNDS {
        let t = std::time::Instant::now();
        for _ in 0..block {
            w.step()?;
        }
        let plain = t.elapsed().as_secs_f64();
        let t = std::time::Instant::now();
        for _ in 0..block {
            w.step()?;
            rec.observe(w)?;
        }
        rec.settle()?;
        let recorded = t.elapsed().as_secs_f64();
        plain_s += plain;
        recorded_s += recorded;
        rounds.push(recorded / plain - 1.0);
    }
    let stats = rec.finish()?;
    let file_bytes = std::fs::metadata(path)
        .map_err(|e| crate::Error::io(format!("reading {}", path.display()), e))?
        .len();
    Ok(RecordingCost {
        steps: block * ROUNDS,
        vessels: w.vessels.len(),
        plain_s,
        recorded_s,
        rounds,
        stats,
        file_bytes,
    })
}
