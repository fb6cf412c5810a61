//! `record::mcap`: the run log, an MCAP file that Foxglove and Rerun open as it is.
//!
//! Messages are Foxglove's built-in protobuf schemas (the foxglove crate's) and one derived
//! schema, in an MCAP file framed with the `mcap` crate's record types ([`file`]): a sample's
//! messages are encoded in parallel and laid out in the world's order, so the bytes are the
//! same for any number of threads. Topics (README "Models and their sources"):
//! - `/tf` (foxglove.FrameTransforms): world -> `vessel/<id>` for every vessel, each sample;
//! - `/scene/vessels` (foxglove.SceneUpdate): each hull outline, coloured by its condition,
//!   locked to its frame; sent when a vessel enters, changes condition or leaves;
//! - `/scene/fairway` (foxglove.SceneUpdate): banks, legs and nodes, once;
//! - `/vessels/<id>/hull` (foxglove.PointCloud): the outline in the vessel frame, when the
//!   vessel enters (empty when it leaves), for Rerun, which does not draw scene updates;
//! - `/vessels/<id>/state` ([`state::VesselState`]), each sample;
//! - `/vessels/<id>/fix` (foxglove.LocationFix, coloured, with heading) and `/map/fairway`
//!   (foxglove.GeoJSON), when the fairway has a geodetic origin;
//! - `/events` (foxglove.Log): contacts, groundings and near misses at the step they start;
//!   a change of behaviour and validity exceedances (a model first outside its fitted range)
//!   at the sample that sees them; collision-avoidance decisions (their part, rule,
//!   counterpart and reason) at the step they were taken, found at the sample after;
//! - a metadata record `narrows` with the scenario, seed, version and git revision.
//!
//! Every message's log time, publish time and timestamp are the scenario's epoch plus the
//! simulated time. Chunks are zstd-compressed on the rayon pool while the world steps on, and
//! written by a thread of their own.

mod chunk;
mod encode;
mod events;
pub mod file;
pub mod inspect;
mod io;
pub mod scene;
pub mod state;

use std::collections::BTreeMap;
use std::fs::File;
use std::path::{Path, PathBuf};

use foxglove::Encode;
use foxglove::messages::{
    FrameTransforms, GeoJson, LocationFix, Log, PointCloud, SceneUpdate, log,
};

use crate::error::Error;
use crate::fairway::Fairway;
use crate::fairway::geometry::Geometry;
use crate::fairway::projection::Geodetic;
use crate::helm::Behaviour;
use crate::water::Waterway;
use crate::world::{Condition, World};

use file::McapFile;
use state::{VesselState, timestamp};

/// The recording rate when none is given, Hz.
pub const DEFAULT_RECORD_HZ: f64 = 2.0;
/// Chunk size, bytes before compression: a Foxglove or Rerun reader seeks by chunk, and a file
/// cut short loses at most its last chunk. Choice: 1 MiB, about a third of a sample of 10,000
/// vessels, so that a sample's chunks compress on both cores.
pub const CHUNK_BYTES: usize = 1 << 20;
/// A chunk also ends after this much simulated time, s, so that a small run killed mid-write
/// loses at most this much.
pub const CHUNK_SECONDS: f64 = 60.0;
/// zstd level of the chunks. Choice: 1. On a run log (mostly floats) level 3 shrinks the file
/// by under 1 % at 20 % more time, and the fast levels (-1 to -4) save about 15 % of the time
/// for 7 % to 40 % larger files (zstd -b on a 72 MB log on this machine).
pub const ZSTD_LEVEL: i32 = 1;

/// What a recording is set up with.
#[derive(Debug, Clone)]
pub struct RecordOptions {
    /// Samples per second of simulated time.
    pub hz: f64,
    /// Nanoseconds since the Unix epoch at simulated time 0.
    pub epoch_ns: u64,
    /// The metadata record's entries.
    pub metadata: BTreeMap<String, String>,
}

impl RecordOptions {
    /// `hz` samples per second from the Unix epoch, with no metadata (benchmarks and tests).
    pub fn at_rate(hz: f64) -> RecordOptions {
        RecordOptions {
            hz,
            epoch_ns: 0,
            metadata: Default::default(),
        }
    }
}

/// What a recording wrote.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct RecordStats {
    pub samples: u64,
    pub vessel_samples: u64,
    pub messages: u64,
    /// Message bytes before compression.
    pub message_bytes: u64,
}

fn write_error(path: &Path, e: impl std::fmt::Display) -> Error {
    Error::io(
        format!("writing the run log {}", path.display()),
        std::io::Error::other(e.to_string()),
    )
}

/// A vessel seen by the recorder.
#[derive(Debug, Clone)]
struct Tracked {
    name: String,
    frame: String,
    lpp: f64,
    beam: f64,
    state_channel: u16,
    hull_channel: u16,
    fix_channel: Option<u16>,
    condition: Condition,
    behaviour: Behaviour,
    /// The validity slots ([`Model::slot`]) already reported outside their box.
    validity_reported: u8,
    /// The helmsman's collision-avoidance decisions already logged.
    decisions_logged: usize,
    present: bool,
}

/// What a sample finds has changed of one vessel (by world index).
#[derive(Debug, Clone, Copy, Default)]
struct Change {
    condition: Condition,
    behaviour: Behaviour,
    /// The validity slots with an exceedance ([`crate::validity::ValidityTally::exceeded_slots`]).
    exceeded: u8,
    /// The helmsman's decisions so far ([`crate::helm::Helm::decisions`]).
    decisions: usize,
    /// The condition, behaviour or validity has changed since the last sample.
    changed: bool,
}

#[derive(Debug, Clone, Copy)]
struct Schemas {
    frame_transforms: u16,
    scene_update: u16,
    point_cloud: u16,
    location_fix: u16,
    log: u16,
    state: u16,
}

/// The recorder of one run.
pub struct Recorder {
    file: McapFile,
    path: PathBuf,
    /// Directories created for the file.
    made_dirs: Vec<PathBuf>,
    epoch_ns: u64,
    interval_s: f64,
    next_sample_s: f64,
    next_flush_s: f64,
    schemas: Schemas,
    next_schema: u16,
    next_channel: u32,
    tf: u16,
    scene_vessels: u16,
    events: u16,
    origin: Option<Geodetic>,
    /// By world id.
    tracked: Vec<Option<Tracked>>,
    /// Ids present at the last sample.
    present: Vec<usize>,
    events_seen: usize,
    conditions: Vec<Condition>,
    changes: Vec<Change>,
    /// The groups' encoded messages (reused).
    groups: Vec<encode::Group>,
    message: Vec<u8>,
    pub stats: RecordStats,
}

/// The most channels an MCAP file can name (their ids are 16-bit).
pub const MAX_CHANNELS: u32 = 1 << 16;

impl Recorder {
    /// Start a recording at `path` of a world on `waterway`: a fairway is drawn once, and its
    /// geodetic origin (if any) places the fixes.
    pub fn create(
        path: &Path,
        options: &RecordOptions,
        waterway: &Waterway,
    ) -> Result<Recorder, Error> {
        let fairway = match waterway {
            Waterway::Fairway(f) => Some((&f.fairway, &f.geometry)),
            _ => None,
        };
        if !(options.hz.is_finite() && options.hz > 0.0) {
            return Err(crate::InputError::new(
                "--record-hz",
                "HZ",
                format!("{} is not a recording rate", options.hz),
                "give a rate above 0, Hz (2 samples per simulated second by default)",
            )
            .into());
        }
        // The directories made for the file, outermost first (removed again by `discard`).
        let mut made = Vec::new();
        let mut dir = path.parent().filter(|d| !d.as_os_str().is_empty());
        while let Some(d) = dir.filter(|d| !d.exists()) {
            made.insert(0, d.to_path_buf());
            dir = d.parent().filter(|d| !d.as_os_str().is_empty());
        }
        if let Some(d) = made.last() {
            std::fs::create_dir_all(d).map_err(|e| write_error(d, e))?;
        }
        let file = File::create(path).map_err(|e| write_error(path, e))?;
        let library = format!("narrows {}", env!("CARGO_PKG_VERSION"));
        let file = McapFile::create(file, &library, CHUNK_BYTES, ZSTD_LEVEL)
            .map_err(|e| write_error(path, e))?;
        let origin = fairway.and_then(|(f, _)| f.origin);
        let placeholder = Schemas {
            frame_transforms: 0,
            scene_update: 0,
            point_cloud: 0,
            location_fix: 0,
            log: 0,
            state: 0,
        };
        let mut r = Recorder {
            file,
            path: path.to_path_buf(),
            made_dirs: made,
            epoch_ns: options.epoch_ns,
            interval_s: 1.0 / options.hz,
            next_sample_s: 0.0,
            next_flush_s: CHUNK_SECONDS,
            schemas: placeholder,
            next_schema: 1,
            next_channel: 0,
            tf: 0,
            scene_vessels: 0,
            events: 0,
            origin,
            tracked: Vec::new(),
            present: Vec::new(),
            events_seen: 0,
            conditions: Vec::new(),
            changes: Vec::new(),
            groups: Vec::new(),
            message: Vec::new(),
            stats: RecordStats::default(),
        };
        r.schemas = Schemas {
            frame_transforms: r.add_schema::<FrameTransforms>()?,
            scene_update: r.add_schema::<SceneUpdate>()?,
            point_cloud: r.add_schema::<PointCloud>()?,
            location_fix: r.add_schema::<LocationFix>()?,
            log: r.add_schema::<Log>()?,
            state: r.add_schema::<VesselState>()?,
        };
        r.tf = r.add_channel(r.schemas.frame_transforms, "/tf")?;
        r.scene_vessels = r.add_channel(r.schemas.scene_update, "/scene/vessels")?;
        r.events = r.add_channel(r.schemas.log, "/events")?;
        r.file
            .write_metadata(&mcap::records::Metadata {
                name: "narrows".to_string(),
                metadata: options.metadata.clone(),
            })
            .map_err(|e| write_error(path, e))?;
        if let Some((f, g)) = fairway {
            r.write_fairway(f, g)?;
        }
        Ok(r)
    }

    fn add_schema<T: Encode>(&mut self) -> Result<u16, Error> {
        let s = T::get_schema().expect("foxglove's schemas and the derived one are known");
        let id = self.next_schema;
        self.next_schema += 1;
        self.file
            .add_schema(id, &s.name, &s.encoding, &s.data)
            .map_err(|e| write_error(&self.path, e))?;
        Ok(id)
    }

    fn time_ns(&self, t_s: f64) -> u64 {
        self.epoch_ns + (t_s * 1e9).round() as u64
    }

    fn write(&mut self, channel: u16, time_ns: u64, data: &[u8]) {
        self.stats.messages += 1;
        self.stats.message_bytes += data.len() as u64;
        self.file.push(channel, time_ns, data);
    }

    fn write_message(&mut self, channel: u16, time_ns: u64, m: &impl Encode) -> Result<(), Error> {
        let mut buf = std::mem::take(&mut self.message);
        buf.clear();
        m.encode(&mut buf).map_err(|e| write_error(&self.path, e))?;
        self.write(channel, time_ns, &buf);
        self.message = buf;
        Ok(())
    }

    fn add_channel(&mut self, schema: u16, topic: &str) -> Result<u16, Error> {
        if self.next_channel >= MAX_CHANNELS {
            return Err(write_error(
                &self.path,
                format!(
                    "an MCAP file holds at most {MAX_CHANNELS} channels, and {topic} would be one more (each vessel has two or three): record a shorter run or fewer vessels"
                ),
            ));
        }
        let id = self.next_channel as u16;
        self.next_channel += 1;
        self.file
            .add_channel(id, schema, topic)
            .map_err(|e| write_error(&self.path, e))?;
        Ok(id)
    }

    fn write_fairway(&mut self, f: &Fairway, g: &Geometry) -> Result<(), Error> {
        let t = self.time_ns(0.0);
        let ts = timestamp(t);
        let ch = self.add_channel(self.schemas.scene_update, "/scene/fairway")?;
        let update = SceneUpdate {
            deletions: Vec::new(),
            entities: scene::fairway_entities(f, g, ts),
        };
        self.write_message(ch, t, &update)?;
        if f.origin.is_some() {
            let schema = self.add_schema::<GeoJson>()?;
            let ch = self.add_channel(schema, "/map/fairway")?;
            let geojson = scene::fairway_geojson(f, g);
            self.write_message(ch, t, &GeoJson { geojson })?;
        }
        Ok(())
    }

    /// Log what happened in the step just taken: its new events, and, when a sample is due,
    /// every vessel.
    pub fn observe(&mut self, world: &World) -> Result<(), Error> {
        self.track_new_vessels(world)?;
        self.write_events(world)?;
        if world.time + 1e-9 >= self.next_sample_s {
            // On a worker of the pool, the caller waiting: the recorder's serial parts then
            // never compete with the pool's threads for the cores (on two cores, a third
            // running thread stalls whichever worker it displaces).
            rayon::scope(|_| self.sample(world))?;
            while self.next_sample_s <= world.time + 1e-9 {
                self.next_sample_s += self.interval_s;
            }
        }
        if world.time + 1e-9 >= self.next_flush_s {
            self.file
                .cut(true)
                .map_err(|e| write_error(&self.path, e))?;
            self.next_flush_s += CHUNK_SECONDS;
        }
        Ok(())
    }

    /// Channels for the vessels that have entered since the last step.
    fn track_new_vessels(&mut self, world: &World) -> Result<(), Error> {
        // Ids grow and the world keeps its vessels in the order they entered, so the new ones
        // are at the end: only those are looked at (a scan of every vessel each step would cost
        // more than the samples).
        let first_new = world.ids.partition_point(|&id| id < self.tracked.len());
        for (i, &id) in world.ids.iter().enumerate().skip(first_new) {
            let v = &world.vessels[i];
            let state_channel =
                self.add_channel(self.schemas.state, &format!("/vessels/{id}/state"))?;
            let hull_channel =
                self.add_channel(self.schemas.point_cloud, &format!("/vessels/{id}/hull"))?;
            let fix_channel = match self.origin {
                Some(_) => Some(
                    self.add_channel(self.schemas.location_fix, &format!("/vessels/{id}/fix"))?,
                ),
                None => None,
            };
            if self.tracked.len() <= id {
                self.tracked.resize(id + 1, None);
            }
            let t = self.time_ns(world.time);
            let (lpp, beam) = (v.ship.lpp, v.ship.beam);
            self.write_message(
                hull_channel,
                t,
                &scene::hull_cloud(id, lpp, beam, timestamp(t)),
            )?;
            let entity =
                scene::vessel_entity(id, &v.name, lpp, beam, Condition::Normal, timestamp(t));
            self.write_message(
                self.scene_vessels,
                t,
                &SceneUpdate {
                    deletions: Vec::new(),
                    entities: vec![entity],
                },
            )?;
            self.tracked[id] = Some(Tracked {
                name: v.name.clone(),
                frame: scene::vessel_frame(id),
                lpp,
                beam,
                state_channel,
                hull_channel,
                fix_channel,
                condition: Condition::Normal,
                behaviour: world.helms[i].behaviour(),
                validity_reported: 0,
                decisions_logged: 0,
                present: true,
            });
        }
        Ok(())
    }

    /// One sample of every vessel.
    fn sample(&mut self, world: &World) -> Result<(), Error> {
        let t = self.time_ns(world.time);
        let ts = timestamp(t);
        world.conditions_into(&mut self.conditions);
        self.encode_vessels(world, t);
        let mut scene = SceneUpdate::default();
        // Those that left since the last sample: their cloud emptied, their entity deleted.
        let present = std::mem::take(&mut self.present);
        // Both id lists are sorted: a merge finds those gone.
        let mut now = world.ids.iter().peekable();
        for &id in &present {
            while now.next_if(|&&x| x < id).is_some() {}
            if now.peek() == Some(&&id) {
                continue;
            }
            let Some(tr) = self.tracked[id].as_mut() else {
                continue;
            };
            tr.present = false;
            let ch = tr.hull_channel;
            self.write_message(ch, t, &scene::hull_cloud(id, 0.0, 0.0, ts))?;
            scene.deletions.push(scene::vessel_deletion(id, ts));
        }
        self.present.clone_from(&world.ids);
        // Conditions, behaviours and validity that changed (found in parallel, logged here).
        for (i, &id) in world.ids.iter().enumerate() {
            let e = self.changes[i];
            if !e.changed {
                continue;
            }
            let (condition, behaviour, exceeded) = (e.condition, e.behaviour, e.exceeded);
            let tr = self.tracked[id].as_mut().expect("tracked on entry");
            let (was_condition, was_behaviour, reported) =
                (tr.condition, tr.behaviour, tr.validity_reported);
            tr.condition = condition;
            tr.behaviour = behaviour;
            tr.validity_reported |= exceeded;
            let logged = std::mem::replace(&mut tr.decisions_logged, e.decisions);
            let v = &world.vessels[i];
            if condition != was_condition {
                let (name, lpp, beam) = (tr.name.clone(), tr.lpp, tr.beam);
                scene
                    .entities
                    .push(scene::vessel_entity(id, &name, lpp, beam, condition, ts));
            }
            if behaviour != was_behaviour {
                let text = format!(
                    "helm: {} {} (was {})",
                    v.name,
                    behaviour.name(),
                    was_behaviour.name()
                );
                self.log_event(world.time, log::Level::Info, "helm", text)?;
            }
            // Each new decision at the step it was taken, with its rule, reason and counterpart.
            for d in &world.helms[i].decisions()[logged..] {
                let text = format!(
                    "decision: {} {} ({}) with {}: {}",
                    v.name,
                    d.part.name(),
                    d.rule,
                    d.counterpart.map_or("none", |c| self.name(c)),
                    d.reason
                );
                self.log_event(d.time_s, log::Level::Info, "decision", text)?;
            }
            let new = exceeded & !reported;
            for (m, e) in v.validity.exceeded() {
                if new & (1 << m.slot()) != 0 {
                    let text = format!(
                        "validity: {} evaluated outside its fitted range for {} ({})",
                        m.name(),
                        v.name,
                        e.inputs_text()
                    );
                    self.log_event(world.time, log::Level::Warning, "validity", text)?;
                }
            }
        }
        // The transforms, in one message: FrameTransforms is `repeated FrameTransform = 1`,
        // so the vessels' tagged fields laid end to end are the message. None when no vessel
        // is in the world: Rerun 0.41's importer fails on a FrameTransforms without transforms.
        let n = world.vessels.len();
        if n > 0 {
            // One message whose body is the groups' transform fields, moved as they are.
            let groups = &mut self.groups[..n.div_ceil(encode::GROUP)];
            let body: usize = groups.iter().map(|g| g.tf.len()).sum();
            let mut seg = file::Segment::default();
            file::frame_message(&mut seg.bytes, self.tf, t, |_| {});
            let len = (seg.bytes.len() - 9 + body) as u64;
            seg.bytes[1..9].copy_from_slice(&len.to_le_bytes());
            for g in groups.iter_mut() {
                let cap = g.tf.len();
                seg.more
                    .push(std::mem::replace(&mut g.tf, Vec::with_capacity(cap)));
            }
            seg.messages.push((self.tf, t, 0));
            self.file.push_segment(seg);
            self.stats.messages += 1;
            self.stats.message_bytes += body as u64;
        }
        // Each group's records go to the file whole; the group starts again with buffers of
        // the same size.
        for g in &mut self.groups[..n.div_ceil(encode::GROUP)] {
            let fresh = file::Segment {
                bytes: Vec::with_capacity(g.records.bytes.len()),
                more: Vec::new(),
                messages: Vec::with_capacity(g.records.messages.len()),
            };
            let seg = std::mem::replace(&mut g.records, fresh);
            self.stats.messages += seg.messages.len() as u64;
            self.stats.message_bytes += seg.bytes.len() as u64;
            self.file.push_segment(seg);
        }
        if !scene.entities.is_empty() || !scene.deletions.is_empty() {
            let ch = self.scene_vessels;
            self.write_message(ch, t, &scene)?;
        }
        self.file
            .cut(false)
            .map_err(|e| write_error(&self.path, e))?;
        self.stats.samples += 1;
        self.stats.vessel_samples += n as u64;
        Ok(())
    }

    /// End the recording: the last chunk, the summary and the footer, on disk. Returns what
    /// was written.
    pub fn finish(self) -> Result<RecordStats, Error> {
        let (path, stats) = (self.path.clone(), self.stats);
        self.file.finish().map_err(|e| write_error(&path, e))?;
        Ok(stats)
    }

    /// Wait for the chunks still being compressed, and write them (so that a measurement of
    /// the recorder's cost includes them).
    pub fn settle(&mut self) -> Result<(), Error> {
        self.file.settle().map_err(|e| write_error(&self.path, e))
    }

    /// Remove the file, and the directories made for it: the run was refused (bad input
    /// found once it had started), and bad input leaves nothing behind.
    pub fn discard(self) {
        let (path, dirs) = (self.path.clone(), self.made_dirs.clone());
        drop(self);
        let _ = std::fs::remove_file(&path);
        for d in dirs.iter().rev() {
            let _ = std::fs::remove_dir(d);
        }
    }

    pub fn path(&self) -> &Path {
        &self.path
    }
}
