//! A sample's per-vessel work, in parallel: each vessel's state (and fix) framed as MCAP
//! message records and its FrameTransform encoded, in groups of [`GROUP`] vessels that each
//! write one contiguous buffer, with its condition, behaviour and validity for the change log.
//! Contiguous buffers, and no per-vessel strings, keep this a sequential pass over memory.

use foxglove::messages::LocationFix;
use prost::Message as _;
use prost::encoding::{WireType, encode_key, encode_varint};
use rayon::prelude::*;

use super::file::{Segment, frame_message};
use super::state::{VesselState, encode_state, timestamp};
use super::{Change, Recorder, scene};
use crate::world::World;

/// Vessels per group.
pub const GROUP: usize = 256;

/// One group's encoded messages.
#[derive(Debug, Default)]
pub struct Group {
    /// Framed state (and fix) records, in world order.
    pub records: Segment,
    /// FrameTransforms fields (`repeated FrameTransform transforms = 1`), in world order.
    pub tf: Vec<u8>,
}

/// "vessel/<id>" without allocating.
fn frame_name(id: usize, buf: &mut [u8; 32]) -> &[u8] {
    const PREFIX: &[u8] = b"vessel/";
    buf[..PREFIX.len()].copy_from_slice(PREFIX);
    let mut digits = [0u8; 20];
    let (mut n, mut k) = (id, digits.len());
    loop {
        k -= 1;
        digits[k] = b'0' + (n % 10) as u8;
        n /= 10;
        if n == 0 {
            break;
        }
    }
    let d = &digits[k..];
    buf[PREFIX.len()..PREFIX.len() + d.len()].copy_from_slice(d);
    &buf[..PREFIX.len() + d.len()]
}

/// Bytes of a varint.
fn varint_len(v: u64) -> usize {
    prost::encoding::encoded_len_varint(v)
}

/// Append vessel `id`'s foxglove.FrameTransform (world -> vessel/<id> at [north, east],
/// heading `psi`), as field 1 of a FrameTransforms message: the bytes prost writes for the same
/// message (test), without building its strings or nested messages.
pub fn transform_field(out: &mut Vec<u8>, id: usize, at: [f64; 2], psi: f64, time_ns: u64) {
    let mut name = [0u8; 32];
    let child = frame_name(id, &mut name);
    let p = scene::world_point(at);
    let q = scene::heading_rotation(psi);
    let (sec, nsec) = (time_ns / 1_000_000_000, time_ns % 1_000_000_000);
    // proto3 leaves zero scalars out, as prost does.
    let ts_len = if sec != 0 { 1 + varint_len(sec) } else { 0 }
        + if nsec != 0 { 1 + varint_len(nsec) } else { 0 };
    let translation = [(1u32, p.x), (2, p.y)];
    let rotation = [(3u32, q.z), (4, q.w)];
    let len_of = |d: &[(u32, f64)]| d.iter().filter(|(_, v)| *v != 0.0).count() * 9;
    let (tr_len, rot_len) = (len_of(&translation), len_of(&rotation));
    let parent = scene::WORLD_FRAME.as_bytes();
    let field = |len: usize| 1 + varint_len(len as u64) + len;
    let body =
        field(ts_len) + field(parent.len()) + field(child.len()) + field(tr_len) + field(rot_len);
    encode_key(1, WireType::LengthDelimited, out);
    encode_varint(body as u64, out);
    let head = |out: &mut Vec<u8>, tag: u32, len: usize| {
        encode_key(tag, WireType::LengthDelimited, out);
        encode_varint(len as u64, out);
    };
    head(out, 1, ts_len);
    if sec != 0 {
        encode_key(1, WireType::Varint, out);
        encode_varint(sec, out);
    }
    if nsec != 0 {
        encode_key(2, WireType::Varint, out);
        encode_varint(nsec, out);
    }
    head(out, 2, parent.len());
    out.extend_from_slice(parent);
    head(out, 3, child.len());
    out.extend_from_slice(child);
    for (tag, d, len) in [(4, &translation, tr_len), (5, &rotation, rot_len)] {
        head(out, tag, len);
        for &(k, v) in d.iter().filter(|(_, v)| *v != 0.0) {
            encode_key(k, WireType::SixtyFourBit, out);
            out.extend_from_slice(&v.to_le_bytes());
        }
    }
}

impl Recorder {
    /// Each vessel's records and transform, by group in parallel, with its changes.
    pub(super) fn encode_vessels(&mut self, world: &World, t: u64) {
        let n = world.vessels.len();
        self.changes.resize(n, Change::default());
        let groups = n.div_ceil(GROUP);
        if self.groups.len() < groups {
            self.groups.resize_with(groups, Group::default);
        }
        let (tracked, conditions, origin) = (&self.tracked, &self.conditions, self.origin);
        let ts = timestamp(t);
        self.groups[..groups]
            .par_iter_mut()
            .zip(self.changes.par_chunks_mut(GROUP))
            .enumerate()
            .for_each(|(g, (group, changes))| {
                group.records.bytes.clear();
                group.records.messages.clear();
                group.tf.clear();
                for (k, c) in changes.iter_mut().enumerate() {
                    let i = g * GROUP + k;
                    let (v, f, helm, id) = (
                        &world.vessels[i],
                        &world.felt[i],
                        &world.helms[i],
                        world.ids[i],
                    );
                    let tr = tracked[id].as_ref().expect("tracked on entry");
                    let behaviour = helm.behaviour();
                    let exceeded = v.validity.exceeded_slots();
                    let decisions = helm.decisions().len();
                    *c = Change {
                        condition: conditions[i],
                        behaviour,
                        exceeded,
                        decisions,
                        changed: conditions[i] != tr.condition
                            || behaviour != tr.behaviour
                            || exceeded & !tr.validity_reported != 0
                            || decisions != tr.decisions_logged,
                    };
                    let xt = helm.route().map_or(0.0, |r| r.cross_track_m);
                    let state = VesselState::of(id, v, f, behaviour, xt, t);
                    let seg = &mut group.records;
                    let at = seg.bytes.len() as u32;
                    frame_message(&mut seg.bytes, tr.state_channel, t, |out| {
                        encode_state(&state, out);
                    });
                    seg.messages.push((tr.state_channel, t, at));
                    let at = [v.state[0], v.state[1]];
                    transform_field(&mut group.tf, id, at, v.state[2], t);
                    if let (Some(o), Some(fc)) = (origin, tr.fix_channel) {
                        let g = o.to_geodetic(at);
                        let fix = LocationFix {
                            timestamp: Some(ts),
                            frame_id: tr.frame.clone(),
                            latitude: g.lat_deg,
                            longitude: g.lon_deg,
                            heading: Some(v.state[2]),
                            color: Some(scene::condition_colour(conditions[i])),
                            ..Default::default()
                        };
                        let seg = &mut group.records;
                        let at = seg.bytes.len() as u32;
                        frame_message(&mut seg.bytes, fc, t, |out| fix.encode_raw(out));
                        seg.messages.push((fc, t, at));
                    }
                }
            });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use foxglove::messages::{FrameTransform, Timestamp, Vector3};

    /// The transform world -> vessel, built as a prost message (the reference for
    /// [`transform_field`]) at [north, east] with heading `psi`.
    fn vessel_transform(
        frame: String,
        at: [f64; 2],
        psi: f64,
        timestamp: Timestamp,
    ) -> FrameTransform {
        let p = scene::world_point(at);
        FrameTransform {
            timestamp: Some(timestamp),
            parent_frame_id: scene::WORLD_FRAME.to_string(),
            child_frame_id: frame,
            translation: Some(Vector3 {
                x: p.x,
                y: p.y,
                z: 0.0,
            }),
            rotation: Some(scene::heading_rotation(psi)),
        }
    }

    #[test]
    fn the_hand_encoded_transform_is_prosts() {
        for (id, at, psi, t) in [
            (0, [0.0, 0.0], 0.0, 0),
            (7, [1234.5, -77.25], 1.3, 946_684_800_123_456_789),
            (123_456, [-5.0, 9e3], -2.9, 1_000_000_000),
        ] {
            let mut mine = Vec::new();
            transform_field(&mut mine, id, at, psi, t);
            let ft = vessel_transform(scene::vessel_frame(id), at, psi, timestamp(t));
            let mut theirs = Vec::new();
            prost::encoding::message::encode(1, &ft, &mut theirs);
            assert_eq!(mine, theirs, "vessel {id}");
        }
    }

    #[test]
    fn frame_names() {
        let mut b = [0u8; 32];
        assert_eq!(frame_name(0, &mut b), b"vessel/0");
        assert_eq!(frame_name(1_234_567, &mut b), b"vessel/1234567");
    }
}
