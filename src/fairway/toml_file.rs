//! The TOML fairway format, for hand-written fairways. Unknown keys are errors.
//!
//! ```toml
//! [fairway]
//! name = "example"
//! description = "..."
//! origin = { lat_deg = 54.0, lon_deg = 9.0 }   # optional: the geodetic point at x = y = 0
//!
//! [[node]]
//! id = "sea"
//! kind = "entrance"        # entrance | junction | berth | anchorage | passing_place
//! x_m = 0.0                # north of the origin
//! y_m = 0.0                # east of the origin
//!
//! [[leg]]
//! id = "outer"
//! from = "sea"
//! to = "basin"
//! points = [[1000.0, 0.0]] # optional intermediate centreline points [x_m, y_m]
//! bottom_width_m = 200.0
//! depth_m = 15.0
//! bank_left = { kind = "sloped", slope = 3.0 }   # sloped | quay | open; port of from -> to
//! bank_right = { kind = "quay" }                 # default for both: sloped 1:3
//! speed_limit_kn = 10.0    # optional
//! traffic = "two_way"      # two_way (default) | one_way | no_overtaking | alternating
//! max_beam_sum_m = 50.0    # optional: ships whose beams sum to more do not meet here
//! lane_offset_m = 0.0      # optional: the lane to starboard of the centreline (default:
//!                          # a quarter of the bottom width; 0 on one-way and alternating legs)
//! ```

use serde::Deserialize;

use super::projection::Geodetic;
use super::{Bank, Fairway, Node, NodeKind, RawLeg, Traffic};
use crate::error::InputError;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    fairway: Header,
    #[serde(default, rename = "node")]
    nodes: Vec<NodeSpec>,
    #[serde(default, rename = "leg")]
    legs: Vec<LegSpec>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Header {
    name: String,
    #[serde(default)]
    description: String,
    #[serde(default)]
    origin: Option<Geodetic>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct NodeSpec {
    id: String,
    kind: NodeKind,
    x_m: f64,
    y_m: f64,
}

/// The default bank: sloped 1:3, a common dredged-channel slope.
pub fn default_bank() -> Bank {
    Bank::Sloped { slope: 3.0 }
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct LegSpec {
    id: String,
    from: String,
    to: String,
    #[serde(default)]
    points: Vec<[f64; 2]>,
    bottom_width_m: f64,
    depth_m: f64,
    #[serde(default = "default_bank")]
    bank_left: Bank,
    #[serde(default = "default_bank")]
    bank_right: Bank,
    #[serde(default)]
    speed_limit_kn: Option<f64>,
    #[serde(default)]
    traffic: Traffic,
    #[serde(default)]
    max_beam_sum_m: Option<f64>,
    #[serde(default)]
    lane_offset_m: Option<f64>,
}

pub fn parse(text: &str, source: &str) -> Result<Fairway, InputError> {
    let f: File = toml::from_str(text).map_err(|e| {
        InputError::from_toml(
            text,
            source,
            &e,
            "correct the key or value; the README's \"Fairway files\" lists every key",
        )
    })?;
    if let Some(o) = f.fairway.origin
        && !(o.lat_deg.abs() <= 90.0 && o.lon_deg.abs() <= 180.0)
    {
        return Err(InputError::new(
            source,
            "fairway.origin",
            format!(
                "({}, {}) is not a latitude and longitude",
                o.lat_deg, o.lon_deg
            ),
            "give lat_deg in -90..90 and lon_deg in -180..180",
        ));
    }
    let nodes = f
        .nodes
        .into_iter()
        .map(|n| Node {
            id: n.id,
            kind: n.kind,
            position: [n.x_m, n.y_m],
        })
        .collect::<Vec<_>>();
    let legs: Vec<RawLeg> = f
        .legs
        .into_iter()
        .map(|l| RawLeg {
            id: l.id,
            from: l.from,
            to: l.to,
            points: l.points,
            bottom_width_m: l.bottom_width_m,
            depth_m: l.depth_m,
            left: l.bank_left,
            right: l.bank_right,
            speed_limit_kn: l.speed_limit_kn,
            traffic: l.traffic,
            max_beam_sum_m: l.max_beam_sum_m,
            lane_offset_m: l.lane_offset_m,
        })
        .collect();
    let what = |node: bool, i: usize| {
        if node {
            format!("node[{i}]")
        } else {
            format!("leg[{i}]")
        }
    };
    Fairway::build(
        f.fairway.name,
        f.fairway.description,
        f.fairway.origin,
        nodes,
        legs,
        source,
        &what,
    )
}
