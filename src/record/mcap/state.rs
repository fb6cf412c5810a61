//! `/vessels/<id>/state`: one vessel's state at a recorded instant, as a protobuf message whose
//! schema the foxglove crate derives (`vesselstate.VesselState`).
//!
//! Units are named in the fields. Motions are in the simulation's body axes (x forward, y
//! starboard, yaw clockwise: README "Models and their sources"). Forces and moments are in N and
//! N m, by source, at the vessel's present state:
//! - `hull_*`: the hull, with the shallow-water factors in force;
//! - `propeller_x_n`: the propeller's thrust deduction form, surge only;
//! - `rudder_*`: the rudder;
//! - `bank_*`: bank suction, summed over both banks (sway and yaw only);
//! - `ships_*`: the other ships (Varyani; sway and yaw only).
//!
//! Choice: the values are f32 (protobuf `float`). A replay plots them; seven digits are more
//! than a plot shows, and they halve the bytes of a sample against f64. Positions, which need
//! more, go to `/tf` as f64.

use foxglove::messages::Timestamp;

use crate::helm::Behaviour;
use crate::ship::Vessel;
use crate::units::{ms_to_kn, rps_to_rpm};
use crate::world::Felt;

/// The helm's behaviour, as a protobuf enum (the same values as [`Behaviour`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, foxglove::Encode)]
pub enum HelmBehaviour {
    #[default]
    None,
    ConstantOrders,
    HeadingKeeping,
    FollowingRoute,
    SpeedLimit,
    KeepingDistance,
    Arrived,
    Avoiding,
    GivingWay,
    StandingOn,
    HoldingBack,
    Overtaking,
    SafeSpeed,
    Waiting,
    CourseKeeping,
    Zigzag,
}

impl From<Behaviour> for HelmBehaviour {
    fn from(b: Behaviour) -> HelmBehaviour {
        match b {
            Behaviour::None => HelmBehaviour::None,
            Behaviour::ConstantOrders => HelmBehaviour::ConstantOrders,
            Behaviour::HeadingKeeping => HelmBehaviour::HeadingKeeping,
            Behaviour::FollowingRoute => HelmBehaviour::FollowingRoute,
            Behaviour::SpeedLimit => HelmBehaviour::SpeedLimit,
            Behaviour::KeepingDistance => HelmBehaviour::KeepingDistance,
            Behaviour::Arrived => HelmBehaviour::Arrived,
            Behaviour::Avoiding => HelmBehaviour::Avoiding,
            Behaviour::GivingWay => HelmBehaviour::GivingWay,
            Behaviour::StandingOn => HelmBehaviour::StandingOn,
            Behaviour::HoldingBack => HelmBehaviour::HoldingBack,
            Behaviour::Overtaking => HelmBehaviour::Overtaking,
            Behaviour::SafeSpeed => HelmBehaviour::SafeSpeed,
            Behaviour::Waiting => HelmBehaviour::Waiting,
            Behaviour::CourseKeeping => HelmBehaviour::CourseKeeping,
            Behaviour::Zigzag => HelmBehaviour::Zigzag,
        }
    }
}

/// One vessel's state. The field order is the schema's: append, never reorder.
#[derive(Debug, Clone, Default, PartialEq, foxglove::Encode)]
pub struct VesselState {
    pub timestamp: Option<Timestamp>,
    /// The vessel's id in the world (its topic's `<id>`).
    pub id: u32,
    pub u_m_s: f32,
    pub v_m_s: f32,
    pub r_deg_s: f32,
    /// Heading, deg clockwise from north, in [0, 360).
    pub heading_deg: f32,
    pub speed_kn: f32,
    pub rudder_order_deg: f32,
    pub rudder_deg: f32,
    pub rpm: f32,
    pub hull_x_n: f32,
    pub hull_y_n: f32,
    pub hull_n_nm: f32,
    pub propeller_x_n: f32,
    pub rudder_x_n: f32,
    pub rudder_y_n: f32,
    pub rudder_n_nm: f32,
    pub bank_y_n: f32,
    pub bank_n_nm: f32,
    pub ships_y_n: f32,
    pub ships_n_nm: f32,
    /// Mean sinkage at midship, m (positive down).
    pub sinkage_m: f32,
    /// Dynamic trim T_aft - T_fwd, m (positive by the stern).
    pub trim_m: f32,
    /// Under-keel clearance at the deepest point, m (deep water: a large value, see
    /// [`DEEP_UKC_M`]).
    pub ukc_m: f32,
    /// Depth over static draught (deep water: [`DEEP_H_OVER_T`]).
    pub h_over_t: f32,
    /// Blockage (B T + the other ships' section) / channel section; 0 in open water.
    pub blockage: f32,
    pub behaviour: HelmBehaviour,
    /// Cross-track error from the route's lane, m (positive to starboard; 0 off a route).
    pub cross_track_m: f32,
}

/// Infinite depth as a number a plot can take: a UKC of 10 km.
pub const DEEP_UKC_M: f32 = 1.0e4;
/// Infinite depth's H/T for a plot.
pub const DEEP_H_OVER_T: f32 = 1.0e3;

/// Append the message's protobuf bytes: what the derived `Encode` writes (test), by hand, as
/// it is written 10,000 times a sample (tags are one byte: fields 1 to 15 are; fields 16 on
/// take two).
pub fn encode_state(s: &VesselState, out: &mut Vec<u8>) {
    use prost::encoding::{WireType, encode_key, encode_varint};
    // A stack buffer, one copy out: the message is at most about 150 bytes.
    let mut b = [0u8; 192];
    let mut k = 0;
    let mut put = |bytes: &[u8], k: &mut usize| {
        b[*k..*k + bytes.len()].copy_from_slice(bytes);
        *k += bytes.len();
    };
    if let Some(ts) = &s.timestamp {
        let mut t = [0u8; 24];
        let mut tv = &mut t[..];
        encode_key(1, WireType::LengthDelimited, &mut tv);
        encode_varint(prost::Message::encoded_len(ts) as u64, &mut tv);
        prost::Message::encode_raw(ts, &mut tv);
        let used = 24 - tv.len();
        put(&t[..used], &mut k);
    }
    let mut id = [0u8; 12];
    let mut iv = &mut id[..];
    encode_key(2, WireType::Varint, &mut iv);
    encode_varint(u64::from(s.id), &mut iv);
    let used = 12 - iv.len();
    put(&id[..used], &mut k);
    let floats = [
        s.u_m_s,
        s.v_m_s,
        s.r_deg_s,
        s.heading_deg,
        s.speed_kn,
        s.rudder_order_deg,
        s.rudder_deg,
        s.rpm,
        s.hull_x_n,
        s.hull_y_n,
        s.hull_n_nm,
        s.propeller_x_n,
        s.rudder_x_n,
        s.rudder_y_n,
        s.rudder_n_nm,
        s.bank_y_n,
        s.bank_n_nm,
        s.ships_y_n,
        s.ships_n_nm,
        s.sinkage_m,
        s.trim_m,
        s.ukc_m,
        s.h_over_t,
        s.blockage,
    ];
    // Keys of fields 3 to 26 (fixed32): one byte up to field 15, two from 16.
    for (i, v) in floats.iter().enumerate() {
        let key = ((3 + i as u32) << 3) | WireType::ThirtyTwoBit as u32;
        if key < 0x80 {
            put(&[key as u8], &mut k);
        } else {
            put(&[(key as u8) | 0x80, (key >> 7) as u8], &mut k);
        }
        put(&v.to_le_bytes(), &mut k);
    }
    let key27 = (27u32 << 3) | WireType::Varint as u32;
    put(
        &[(key27 as u8) | 0x80, (key27 >> 7) as u8, s.behaviour as u8],
        &mut k,
    );
    let key28 = (28u32 << 3) | WireType::ThirtyTwoBit as u32;
    put(&[(key28 as u8) | 0x80, (key28 >> 7) as u8], &mut k);
    put(&s.cross_track_m.to_le_bytes(), &mut k);
    out.extend_from_slice(&b[..k]);
}

/// A Timestamp of nanoseconds since the Unix epoch.
pub fn timestamp(ns: u64) -> Timestamp {
    Timestamp::new((ns / 1_000_000_000) as u32, (ns % 1_000_000_000) as u32)
}

impl VesselState {
    /// The state of vessel `v` (id `id`), which felt `f` in the step just taken, under a helm
    /// doing `behaviour` with cross-track error `cross_track_m`.
    pub fn of(
        id: usize,
        v: &Vessel,
        f: &Felt,
        behaviour: Behaviour,
        cross_track_m: f64,
        time_ns: u64,
    ) -> VesselState {
        let [_, _, psi, u, vv, r] = v.state;
        let forces = v.forces();
        let depth = v.sensed.depth;
        let finite = |x: f64, deep: f32| if x.is_finite() { x as f32 } else { deep };
        let s = &v.ship;
        let blockage = crate::interaction::squat::blockage(&v.squat_input(), false);
        VesselState {
            timestamp: Some(timestamp(time_ns)),
            id: id as u32,
            u_m_s: u as f32,
            v_m_s: vv as f32,
            r_deg_s: r.to_degrees() as f32,
            heading_deg: psi.to_degrees().rem_euclid(360.0) as f32,
            speed_kn: ms_to_kn(v.speed()) as f32,
            rudder_order_deg: v.rudder_order.to_degrees() as f32,
            rudder_deg: v.rudder.to_degrees() as f32,
            rpm: rps_to_rpm(v.rps) as f32,
            hull_x_n: forces.hull[0] as f32,
            hull_y_n: forces.hull[1] as f32,
            hull_n_nm: forces.hull[2] as f32,
            propeller_x_n: forces.propeller[0] as f32,
            rudder_x_n: forces.rudder[0] as f32,
            rudder_y_n: forces.rudder[1] as f32,
            rudder_n_nm: forces.rudder[2] as f32,
            bank_y_n: f.bank[0] as f32,
            bank_n_nm: f.bank[1] as f32,
            ships_y_n: f.ships[0] as f32,
            ships_n_nm: f.ships[1] as f32,
            sinkage_m: v.sensed.squat.sinkage_m as f32,
            trim_m: v.sensed.squat.trim_m as f32,
            ukc_m: finite(f.ukc_m, DEEP_UKC_M),
            h_over_t: finite(depth / s.draught, DEEP_H_OVER_T),
            blockage: blockage as f32,
            behaviour: behaviour.into(),
            cross_track_m: cross_track_m as f32,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use foxglove::Encode;

    #[test]
    fn the_hand_encoding_is_the_derived_one() {
        let mut s = VesselState {
            timestamp: Some(timestamp(946_684_800_500_000_000)),
            id: 12_345,
            u_m_s: 5.25,
            v_m_s: -0.01,
            r_deg_s: 0.3,
            heading_deg: 359.5,
            speed_kn: 10.2,
            rudder_order_deg: -3.0,
            rudder_deg: -2.5,
            rpm: 88.0,
            hull_x_n: -1.5e5,
            hull_y_n: 2.0e4,
            hull_n_nm: -3.0e6,
            propeller_x_n: 1.6e5,
            rudder_x_n: -2.0e3,
            rudder_y_n: 1.0e4,
            rudder_n_nm: -5.0e5,
            bank_y_n: 3.0e3,
            bank_n_nm: 1.0e5,
            ships_y_n: -1.0,
            ships_n_nm: 2.0,
            sinkage_m: 0.2,
            trim_m: -0.05,
            ukc_m: 1.4,
            h_over_t: 1.2,
            blockage: 0.1,
            behaviour: HelmBehaviour::KeepingDistance,
            cross_track_m: -4.5,
        };
        for variant in 0..3 {
            match variant {
                1 => s = VesselState::default(),
                2 => {
                    s.timestamp = Some(timestamp(3_000_000_000));
                    s.behaviour = HelmBehaviour::Arrived;
                }
                _ => {}
            }
            let mut derived = Vec::new();
            s.encode(&mut derived).unwrap();
            let mut mine = Vec::new();
            encode_state(&s, &mut mine);
            assert_eq!(mine, derived, "variant {variant}");
        }
    }
}
