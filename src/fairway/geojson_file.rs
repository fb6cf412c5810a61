//! The GeoJSON fairway format, for fairways drawn in a GIS (QGIS: a point layer for the nodes
//! and a line layer for the legs, saved together as one FeatureCollection).
//!
//! - Point features are nodes, with properties `id` and `kind`.
//! - LineString features (or MultiLineStrings of one line) are legs, drawn from the `from` node
//!   to the `to` node (a line drawn the other way is turned round), with properties
//!   `id`, `from`, `to`, `bottom_width_m`, `depth_m` and optionally `bank_left`, `bank_right`
//!   (objects as in the TOML format: `{"kind": "sloped", "slope": 3}`, `{"kind": "quay"}`,
//!   `{"kind": "open"}`), `speed_limit_kn`, `traffic`,
//!   `max_beam_sum_m` and `lane_offset_m`.
//! - The collection's foreign members: `name`, `description`, `origin`
//!   (`{"lat_deg": .., "lon_deg": ..}`) and `coordinates`: `"lonlat"` (the default, RFC 7946:
//!   [longitude, latitude], projected to the tangent plane at the origin; the origin is then
//!   required) or `"metric"` ([east, north] metres from the origin, which is then optional).
//! - Properties a GIS adds on its own (`fid`, `name`) are ignored; any other unknown property is
//!   an error, as in every file of narrows.

use serde::Deserialize;
use serde_json::Value;

use super::projection::Geodetic;
use super::toml_file::default_bank;
use super::{Bank, Fairway, Node, NodeKind, RawLeg, Traffic};
use crate::error::InputError;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct NodeProps {
    id: String,
    kind: NodeKind,
    #[serde(default)]
    fid: Option<Value>,
    #[serde(default)]
    name: Option<Value>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct LegProps {
    id: String,
    from: String,
    to: String,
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
    #[serde(default)]
    fid: Option<Value>,
    #[serde(default)]
    name: Option<Value>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
enum Coordinates {
    #[default]
    Lonlat,
    Metric,
}

pub fn parse(text: &str, source: &str) -> Result<Fairway, InputError> {
    let fc: geojson::FeatureCollection = serde_json::from_str(text).map_err(|e| {
        InputError::new(
            source,
            format!("line {}", e.line()),
            format!("is not a GeoJSON FeatureCollection: {e}"),
            "save the layers as one GeoJSON FeatureCollection",
        )
    })?;
    let members = fc.foreign_members.clone().unwrap_or_default();
    let member = |k: &str| members.get(k).cloned();
    for k in members.keys() {
        if !["name", "description", "origin", "coordinates", "crs"].contains(&k.as_str()) {
            return Err(InputError::new(
                source,
                k.as_str(),
                format!("'{k}' is not a fairway member"),
                "use name, description, origin and coordinates",
            ));
        }
    }
    let bad = |field: &str, e: serde_json::Error, fix: &str| {
        InputError::new(source, field, e.to_string(), fix)
    };
    let name = match member("name") {
        Some(v) => serde_json::from_value::<String>(v)
            .map_err(|e| bad("name", e, "give the name as a string"))?,
        None => source.to_string(),
    };
    let description = match member("description") {
        Some(v) => serde_json::from_value::<String>(v)
            .map_err(|e| bad("description", e, "give a string"))?,
        None => String::new(),
    };
    let origin = match member("origin") {
        Some(v) => Some(
            serde_json::from_value::<Geodetic>(v)
                .map_err(|e| bad("origin", e, "give {\"lat_deg\": .., \"lon_deg\": ..}"))?,
        ),
        None => None,
    };
    if let Some(o) = origin
        && !(o.lat_deg.abs() <= 90.0 && o.lon_deg.abs() <= 180.0)
    {
        return Err(InputError::new(
            source,
            "origin",
            format!(
                "({}, {}) is not a latitude and longitude",
                o.lat_deg, o.lon_deg
            ),
            "give lat_deg in -90..90 and lon_deg in -180..180",
        ));
    }
    let coords = match member("coordinates") {
        Some(v) => serde_json::from_value::<Coordinates>(v)
            .map_err(|e| bad("coordinates", e, "give \"lonlat\" or \"metric\""))?,
        None => Coordinates::Lonlat,
    };
    // The projection: None for metric coordinates.
    let projection = match (coords, origin) {
        (Coordinates::Metric, _) => None,
        (Coordinates::Lonlat, Some(o)) => Some(o),
        (Coordinates::Lonlat, None) => {
            return Err(InputError::new(
                source,
                "origin",
                "lon/lat coordinates need an origin for the local metric frame",
                "add \"origin\": {\"lat_deg\": .., \"lon_deg\": ..} to the FeatureCollection (a point near the fairway's middle)",
            ));
        }
    };
    // [x, y] of a GeoJSON position to local [north, east].
    let local = |p: &geojson::Position, field: &str| -> Result<[f64; 2], InputError> {
        let s = p.as_slice();
        if s.len() < 2 || !(s[0].is_finite() && s[1].is_finite()) {
            return Err(InputError::new(
                source,
                field,
                "a position is not two finite numbers",
                "give [x, y]",
            ));
        }
        Ok(match projection {
            None => [s[1], s[0]],
            Some(o) => {
                if !(s[0].abs() <= 180.0 && s[1].abs() <= 90.0) {
                    return Err(InputError::new(
                        source,
                        field,
                        format!("[{}, {}] is not a longitude and latitude", s[0], s[1]),
                        "give [longitude, latitude] in degrees, or declare \"coordinates\": \"metric\"",
                    ));
                }
                o.to_local(Geodetic {
                    lat_deg: s[1],
                    lon_deg: s[0],
                })
            }
        })
    };
    let mut nodes = Vec::new();
    let mut legs = Vec::new();
    // Element index -> feature index, for error messages.
    let (mut node_feature, mut leg_feature) = (Vec::new(), Vec::new());
    for (i, f) in fc.features.iter().enumerate() {
        let at = format!("features[{i}]");
        let props = Value::Object(f.properties.clone().unwrap_or_default());
        let Some(g) = &f.geometry else {
            return Err(InputError::new(
                source,
                at,
                "a feature has no geometry",
                "draw nodes as points and legs as lines",
            ));
        };
        // A leg's line: a LineString, or a MultiLineString of one part (as QGIS saves lines).
        let line = match &g.value {
            geojson::GeometryValue::LineString { coordinates } => Some(coordinates),
            geojson::GeometryValue::MultiLineString { coordinates } if coordinates.len() == 1 => {
                Some(&coordinates[0])
            }
            _ => None,
        };
        match (&g.value, line) {
            (geojson::GeometryValue::Point { coordinates }, _) => {
                let p: NodeProps = serde_json::from_value(props).map_err(|e| {
                    bad(&format!("{at}.properties"), e, "a node has id and kind (entrance, junction, berth, anchorage, passing_place)")
                })?;
                let _ = (p.fid, p.name);
                nodes.push(Node {
                    id: p.id,
                    kind: p.kind,
                    position: local(coordinates, &at)?,
                });
                node_feature.push(i);
            }
            (_, Some(coordinates)) => {
                let p: LegProps = serde_json::from_value(props).map_err(|e| {
                    bad(&format!("{at}.properties"), e, "a leg has id, from, to, bottom_width_m and depth_m (README, \"Fairway files\")")
                })?;
                let _ = (p.fid, p.name);
                let points = coordinates
                    .iter()
                    .map(|c| local(c, &at))
                    .collect::<Result<Vec<_>, _>>()?;
                legs.push(RawLeg {
                    id: p.id,
                    from: p.from,
                    to: p.to,
                    points,
                    bottom_width_m: p.bottom_width_m,
                    depth_m: p.depth_m,
                    left: p.bank_left,
                    right: p.bank_right,
                    speed_limit_kn: p.speed_limit_kn,
                    traffic: p.traffic,
                    max_beam_sum_m: p.max_beam_sum_m,
                    lane_offset_m: p.lane_offset_m,
                });
                leg_feature.push(i);
            }
            (other, None) => {
                let kind = serde_json::to_value(other)
                    .ok()
                    .and_then(|v| v.get("type").and_then(|t| t.as_str().map(str::to_string)))
                    .unwrap_or_else(|| "this".into());
                let id = props
                    .get("id")
                    .and_then(|v| v.as_str())
                    .map_or(String::new(), |id| format!(" ('{id}')"));
                return Err(InputError::new(
                    source,
                    at,
                    format!(
                        "feature{id}: a {kind} geometry is neither a node (Point) nor a leg (LineString, or a MultiLineString of one line)"
                    ),
                    "draw nodes as points and legs as lines; remove other features",
                ));
            }
        }
    }
    let what = |node: bool, i: usize| {
        if node {
            format!("features[{}]", node_feature[i])
        } else {
            format!("features[{}]", leg_feature[i])
        }
    };
    Fairway::build(name, description, origin, nodes, legs, source, &what)
}
