//! One run of a Monte Carlo encounter study: its draws, its two-ship world, and what came of
//! it (README "Harbour throughput and risk studies").
//!
//! A run's parameters are drawn from its own stream ([`super::sampling::run_rng`]), always in
//! this order, so that a run depends on the master seed and its id alone: the ship pair, the
//! helmsman pair, speed A, speed B, offset A, offset B, gap, H/T, crossing angle. The world is
//! then built as [`super::file`] says, and stepped for the study's duration, or until both
//! ships are stopped (by a contact, with each other or a bank: nothing can change after), or
//! until a ship has come to the end of its route (on a fairway: it would leave the fairway
//! there, as a traffic's ship leaves the world; in a straight channel or open water the lanes
//! are longer than either ship can sail in the duration). `simulated_s` says when it ended.
//!
//! What a run measures is in [`super::outcome`].

use std::sync::Arc;

use super::file::{Behaviour, ChannelSpec, EncounterKind, StudySource};
use super::sampling::{pick, run_rng};
use crate::error::InputError;
use crate::fairway::route::{self, Cost};
use crate::helm::Helm;
use crate::helm::route::{RouteFollower, RouteParams};
use crate::helm::script::{Order, Scripted};
use crate::record::mcap::Recorder;
use crate::ship::{ModelOptions, Ship, Vessel};
use crate::traffic::{NotUnderway, underway};
use crate::units::{kn_to_ms, rad};
use crate::water::{FairwayWater, StraightChannel, Waterway};
use crate::world::World;

use super::outcome::Measure;
pub use super::outcome::{Outcome, Status};

/// A study, loaded and ready to run: its ships, its fairway and routes, its helmsmen's orders.
#[derive(Debug, Clone)]
pub struct Study {
    pub source: StudySource,
    /// The ship pairs, in the fleet's order.
    pub pairs: Vec<[Arc<Ship>; 2]>,
    fleet_weights: Vec<f64>,
    helm_weights: Vec<f64>,
    /// Each helmsman pair's scripted orders (empty unless scripted).
    orders: Vec<[Arc<[Order]>; 2]>,
    fairway: Option<FairwayRoutes>,
}

/// A fairway channel: its water, and A's route's lane forward and backward.
#[derive(Debug, Clone)]
struct FairwayRoutes {
    water: Arc<FairwayWater>,
    forward: crate::helm::los::Track,
    backward: crate::helm::los::Track,
}

/// A run's drawn parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Draw {
    pub run: u64,
    /// Index into the fleet's pairs and the helmsman pairs.
    pub pair: usize,
    pub helm: usize,
    pub speed_kn: [f64; 2],
    pub offset_m: [f64; 2],
    pub gap_m: f64,
    /// H/T over ship A's draught (NaN on a fairway) and the depth it makes, m (NaN there too).
    pub h_over_t: f64,
    pub depth_m: f64,
    /// NaN unless crossing.
    pub crossing_angle_deg: f64,
}

impl Study {
    /// Load the study's ships (an unknown one is named by its fleet field), fairway and routes,
    /// and its helmsmen's orders.
    pub fn new(source: StudySource) -> Result<Study, InputError> {
        let f = &source.file;
        let src = source.source.as_str();
        let mut pairs = Vec::with_capacity(f.fleet.len());
        for (i, p) in f.fleet.iter().enumerate() {
            let load = |name: &crate::ship::library::ShipRef, side: &str| {
                crate::scenario::load_ship(
                    &source.base_dir,
                    src,
                    name,
                    &format!("fleet[{i}].{side}"),
                )
            };
            pairs.push([load(&p.a, "a")?, load(&p.b, "b")?]);
        }
        let mut orders = Vec::with_capacity(f.helm.len());
        for (i, h) in f.helm.iter().enumerate() {
            let one = |specs, side: &str| {
                crate::helm::script::orders(specs, true, &format!("helm[{i}].orders_{side}"))
                    .map_err(|(field, problem, fix)| InputError::new(src, field, problem, fix))
            };
            orders.push([one(&h.orders_a, "a")?, one(&h.orders_b, "b")?]);
        }
        let fairway = match &f.channel {
            ChannelSpec::Fairway { file, from, to } => {
                let fw = crate::scenario::load_fairway(
                    &source.base_dir,
                    src,
                    file,
                    "channel.file",
                    "give the path of a fairway file, relative to the study file",
                )?;
                let node = |id: &str, field: &str| fw.node_or_error(id, src, field).map(|_| ());
                node(from, "channel.from")?;
                node(to, "channel.to")?;
                let there = route::shortest(&fw, from, to, Cost::Distance)?;
                let back = route::shortest(&fw, to, from, Cost::Distance)?;
                let forward = crate::traffic::route_track(&fw, &there);
                let backward = crate::traffic::route_track(&fw, &back);
                Some(FairwayRoutes {
                    water: Arc::new(FairwayWater::new(fw)),
                    forward,
                    backward,
                })
            }
            _ => None,
        };
        Ok(Study {
            fleet_weights: f.fleet.iter().map(|p| p.weight).collect(),
            helm_weights: f.helm.iter().map(|p| p.weight).collect(),
            pairs,
            orders,
            fairway,
            source,
        })
    }

    /// The study's settings.
    pub fn file(&self) -> &super::file::StudyFile {
        &self.source.file
    }

    /// The draws of run `run`.
    pub fn draw(&self, run: u64) -> Draw {
        let f = self.file();
        let p = &f.sample;
        let mut rng = run_rng(f.study.seed, run);
        let pair = pick(&self.fleet_weights, &mut rng);
        let helm = pick(&self.helm_weights, &mut rng);
        let speed_kn = [p.speed_a_kn.sample(&mut rng), p.speed_b_kn.sample(&mut rng)];
        let offset_m = [p.offset_a_m.sample(&mut rng), p.offset_b_m.sample(&mut rng)];
        let gap_m = p.gap_m.sample(&mut rng);
        let h_over_t = p.h_over_t.map_or(f64::NAN, |d| d.sample(&mut rng));
        let crossing_angle_deg = match f.study.encounter {
            EncounterKind::Crossing => p
                .crossing_angle_deg
                .map_or(DEFAULT_CROSSING_DEG, |d| d.sample(&mut rng)),
            _ => f64::NAN,
        };
        Draw {
            run,
            pair,
            helm,
            speed_kn,
            offset_m,
            gap_m,
            h_over_t,
            depth_m: h_over_t * self.pairs[pair][0].draught,
            crossing_angle_deg,
        }
    }

    /// The run's world: both ships placed, sailing at their speeds, with their helmsmen.
    /// A draw that cannot be set up gives the reason.
    pub fn world(&self, d: &Draw) -> Result<World, String> {
        let f = self.file();
        let ships = &self.pairs[d.pair];
        let waterway = match (&f.channel, &self.fairway) {
            (_, Some(r)) => Waterway::Fairway(r.water.clone()),
            (
                ChannelSpec::Straight {
                    width_m,
                    bank_slope,
                },
                None,
            ) => Waterway::Channel(StraightChannel {
                centre_north_m: 0.0,
                centre_east_m: 0.0,
                heading: 0.0,
                half_width_m: 0.5 * width_m,
                depth_m: d.depth_m,
                bank_slope: *bank_slope,
            }),
            _ => Waterway::Open { depth_m: d.depth_m },
        };
        let [track_a, track_b] = self.tracks(d, ships)?;
        let options = ModelOptions {
            validity: f.study.validity_policy,
            shallow_factors: Default::default(),
            squat: f.models.squat,
        };
        let helm_pair = &f.helm[d.helm];
        let behaviours = [helm_pair.a, helm_pair.b];
        let mut vessels = Vec::with_capacity(2);
        let mut helms = Vec::with_capacity(2);
        for (k, (track, start)) in [track_a, track_b].into_iter().enumerate() {
            let name = ["A", "B"][k];
            let (v, neutral) = place(
                name,
                &ships[k],
                &waterway,
                start,
                kn_to_ms(d.speed_kn[k]),
                options,
            )?;
            let params = Arc::new(RouteParams::new(
                &f.helmsman,
                ships[k].lpp,
                ships[k].beam,
                ships[k].draught,
            ));
            let mut follower = RouteFollower::new(
                Arc::new(track),
                params,
                &v,
                kn_to_ms(d.speed_kn[k]),
                neutral,
            );
            follower.avoiding = behaviours[k] != Behaviour::RulesOff;
            let helm = Helm::Route(follower);
            helms.push(match behaviours[k] {
                Behaviour::Scripted => Helm::Scripted(Box::new(Scripted::new(
                    helm,
                    self.orders[d.helm][k].clone(),
                    0.0,
                ))),
                _ => helm,
            });
            vessels.push(v);
        }
        Ok(World::new(
            vessels,
            helms,
            waterway,
            f.models,
            f.study.validity_policy,
            f.study.dt_s,
            f.study.integrator,
        ))
    }

    /// Each ship's track and its start: (north, east, heading).
    fn tracks(
        &self,
        d: &Draw,
        ships: &[Arc<Ship>; 2],
    ) -> Result<[(crate::helm::los::Track, [f64; 3]); 2], String> {
        let f = self.file();
        let speed = [kn_to_ms(d.speed_kn[0]), kn_to_ms(d.speed_kn[1])];
        if let Some(r) = &self.fairway {
            // A starts a ship length along its route, as a traffic's ship enters; B `gap_m`
            // further along the route, on its own lane (the two ways' lanes differ in length
            // at the bends, so B's place is taken along its own).
            let a_along = ships[0].lpp;
            let b_track = match f.study.encounter {
                EncounterKind::HeadOn => &r.backward,
                _ => &r.forward,
            };
            let total = b_track.length_m();
            let b_along = match f.study.encounter {
                EncounterKind::HeadOn => total - a_along - d.gap_m,
                _ => a_along + d.gap_m,
            };
            if b_along.is_nan() || b_along < 0.0 || b_along > total - ships[1].lpp {
                return Err(format!(
                    "a gap of {:.0} m puts B beyond the route's end ({total:.0} m long)",
                    d.gap_m
                ));
            }
            // Turns are taken over the acceptance radius, as in a traffic's tracks.
            let start = |t: &crate::helm::los::Track, along: f64, offset: f64, k: usize| {
                let probe = f.helmsman.acceptance_l * ships[k].lpp;
                let t = crate::traffic::track_from(t, along, probe);
                let (a, b) = (t.points[0], t.points[1]);
                let psi = (b[1] - a[1]).atan2(b[0] - a[0]);
                let p = starboard(a, psi, offset);
                (t, [p[0], p[1], psi])
            };
            return Ok([
                start(&r.forward, a_along, d.offset_m[0], 0),
                start(b_track, b_along, d.offset_m[1], 1),
            ]);
        }
        // Long enough for either ship to sail on at twice its speed for the whole run.
        let reach = |k: usize| 2.0 * speed[k] * f.study.duration_s + 10.0 * ships[k].lpp;
        let straight = |p: [f64; 2], psi: f64, len: f64| {
            let end = [p[0] + len * psi.cos(), p[1] + len * psi.sin()];
            (
                crate::helm::los::Track::new(vec![p, end], vec![f64::INFINITY], 0.0),
                [p[0], p[1], psi],
            )
        };
        let a = straight([0.0, d.offset_m[0]], 0.0, reach(0));
        let b = match f.study.encounter {
            EncounterKind::HeadOn => {
                straight([d.gap_m, -d.offset_m[1]], std::f64::consts::PI, reach(1))
            }
            EncounterKind::Overtaking => straight([d.gap_m, d.offset_m[1]], 0.0, reach(1)),
            EncounterKind::Crossing => {
                // Both at B's crossing point (offset_b beyond gap_m along A's lane) when A is
                // gap_m along: B starts that time's run back along its heading.
                let psi = -rad(d.crossing_angle_deg);
                let t = d.gap_m / speed[0];
                let meet = [d.gap_m + d.offset_m[1], d.offset_m[0]];
                let back = speed[1] * t;
                let p = [meet[0] - back * psi.cos(), meet[1] - back * psi.sin()];
                straight(p, psi, reach(1))
            }
        };
        Ok([a, b])
    }

    /// Run a draw, recording its run log on `recorder` if given.
    pub fn run(&self, d: &Draw, mut recorder: Option<&mut Recorder>) -> Outcome {
        let mut world = match self.world(d) {
            Ok(w) => w,
            Err(why) => return Outcome::unmeasured(Status::Unplaceable, why),
        };
        let f = self.file();
        let steps = (f.study.duration_s / f.study.dt_s).round() as u64;
        let mut m = Measure::new(&world);
        let mut record = |w: &World| match recorder.as_deref_mut().map(|r| r.observe(w)) {
            Some(Err(e)) => (Status::Diverged, format!("recording: {e}")),
            _ => (Status::Completed, String::new()),
        };
        let mut status = record(&world);
        for _ in 0..steps {
            let over = world.stranded.iter().all(|s| *s) || world.helms.iter().any(|h| h.arrived());
            if status.0 != Status::Completed || over {
                break;
            }
            if let Err(e) = world.step() {
                status = (Status::Diverged, e.to_string());
                break;
            }
            m.observe(&world);
            status = record(&world);
        }
        m.finish(&world, status)
    }
}

/// Choice: a crossing at right angles unless the study samples the angle.
pub const DEFAULT_CROSSING_DEG: f64 = 90.0;

/// `p` moved `offset` m to starboard of heading `psi`.
fn starboard(p: [f64; 2], psi: f64, offset: f64) -> [f64; 2] {
    [p[0] - offset * psi.sin(), p[1] + offset * psi.cos()]
}

/// A ship at `start` (north, east, heading) sailing straight at `speed` m/s
/// ([`crate::traffic::underway`]), checked against its water; and its neutral rudder angle.
fn place(
    name: &str,
    ship: &Arc<Ship>,
    waterway: &Waterway,
    start: [f64; 3],
    speed: f64,
    options: ModelOptions,
) -> Result<(Vessel, f64), String> {
    let local = waterway.sense(start[0], start[1], start[2]);
    let deepest = ship.draught + 0.5 * ship.trim.abs();
    if local.depth_m.is_nan() || local.depth_m <= deepest {
        return Err(format!(
            "{name} ({}) at ({:.0}, {:.0}) m would start in {:.2} m of water, not more than its draught of {deepest:.2} m",
            ship.name, start[0], start[1], local.depth_m
        ));
    }
    if local.side_on_bank(ship.beam, ship.draught) {
        return Err(format!(
            "{name} ({}) at ({:.0}, {:.0}) m would start with its side on the bank",
            ship.name, start[0], start[1]
        ));
    }
    underway(name.to_string(), ship, &local, start, speed, options).map_err(|e| match e {
        NotUnderway::Speed => format!(
            "{name} ({}) cannot hold {:.2} kn in {:.2} m of water within its max rpm",
            ship.name,
            crate::units::ms_to_kn(speed),
            local.depth_m
        ),
        NotUnderway::Straight(why) => why,
    })
}
