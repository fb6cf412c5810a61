//! What the run log draws: hull outlines (as a 3D scene for Foxglove and as point clouds for
//! Rerun), the fairway's banks, legs and nodes, and the transforms that place each vessel.
//!
//! Choice: the replay's frames follow the viewers' convention (REP 103), not the simulation's.
//! The frame `world` is east-north-up (x east, y north, z up) about the fairway's local origin,
//! so that a viewer looking down on it sees a chart. Each vessel's frame `vessel/<id>` is
//! forward-left-up about its midship. The simulation's north-east-down earth frame and
//! forward-starboard-down body frame (README "Models and their sources") are converted here and
//! nowhere else: a point (north, east) is (east, north) in `world`, and a heading psi
//! (clockwise from north) is a yaw of pi/2 - psi about z.

use foxglove::messages::{
    Color, LinePrimitive, PackedElementField, Point3, PointCloud, Pose, Quaternion, SceneEntity,
    SceneEntityDeletion, SpherePrimitive, TextPrimitive, Timestamp, Vector3, line_primitive,
    packed_element_field, scene_entity_deletion,
};

use crate::fairway::Fairway;
use crate::fairway::geometry::Geometry;
use crate::world::Condition;

pub const WORLD_FRAME: &str = "world";

/// The frame of vessel `id`.
pub fn vessel_frame(id: usize) -> String {
    format!("vessel/{id}")
}

/// A point of the simulation's earth frame [north, east] in `world`.
pub fn world_point(p: [f64; 2]) -> Point3 {
    Point3 {
        x: p[1],
        y: p[0],
        z: 0.0,
    }
}

/// The rotation of a vessel frame with heading `psi` (rad, clockwise from north) in `world`.
pub fn heading_rotation(psi: f64) -> Quaternion {
    let yaw = std::f64::consts::FRAC_PI_2 - psi;
    let (s, c) = (0.5 * yaw).sin_cos();
    Quaternion {
        x: 0.0,
        y: 0.0,
        z: s,
        w: c,
    }
}

fn identity_pose() -> Pose {
    Pose {
        position: Some(Vector3::default()),
        orientation: Some(Quaternion {
            x: 0.0,
            y: 0.0,
            z: 0.0,
            w: 1.0,
        }),
    }
}

/// The waterline outline of a hull of length `lpp` and beam `beam` in its vessel frame
/// (forward-left-up): the pentagon of `world::contact::outline`, so that what is drawn is
/// what touches.
pub fn hull_outline(lpp: f64, beam: f64) -> Vec<Point3> {
    let (l, b) = (0.5 * lpp, 0.5 * beam);
    [(-l, -b), (0.6 * l, -b), (l, 0.0), (0.6 * l, b), (-l, b)]
        .into_iter()
        .map(|(x, y)| Point3 { x, y, z: 0.0 })
        .collect()
}

/// The colour a hull is drawn in for its condition.
pub fn condition_colour(c: Condition) -> Color {
    let (r, g, b) = match c {
        Condition::Normal => (0.15, 0.45, 0.85),
        Condition::NearMiss => (0.95, 0.65, 0.1),
        Condition::Contact => (0.9, 0.1, 0.1),
        Condition::Grounded => (0.55, 0.1, 0.6),
    };
    Color { r, g, b, a: 1.0 }
}

/// A vessel's scene entity: its outline as a closed line in its condition's colour, and its
/// name above it, locked to its frame so that `/tf` moves it.
pub fn vessel_entity(
    id: usize,
    name: &str,
    lpp: f64,
    beam: f64,
    condition: Condition,
    timestamp: Timestamp,
) -> SceneEntity {
    let frame = vessel_frame(id);
    SceneEntity {
        timestamp: Some(timestamp),
        frame_id: frame.clone(),
        id: frame,
        frame_locked: true,
        lines: vec![LinePrimitive {
            r#type: line_primitive::Type::LineLoop as i32,
            pose: Some(identity_pose()),
            thickness: 2.0,
            scale_invariant: true,
            points: hull_outline(lpp, beam),
            color: Some(condition_colour(condition)),
            ..Default::default()
        }],
        texts: vec![TextPrimitive {
            pose: Some(Pose {
                position: Some(Vector3 {
                    x: 0.0,
                    y: 0.0,
                    z: 0.5 * beam,
                }),
                ..identity_pose()
            }),
            billboard: true,
            font_size: 12.0,
            scale_invariant: true,
            color: Some(condition_colour(condition)),
            text: format!("{name} ({})", condition.name()),
        }],
        ..Default::default()
    }
}

/// The deletion of a vessel's entity when it leaves.
pub fn vessel_deletion(id: usize, timestamp: Timestamp) -> SceneEntityDeletion {
    SceneEntityDeletion {
        timestamp: Some(timestamp),
        r#type: scene_entity_deletion::Type::MatchingId as i32,
        id: vessel_frame(id),
    }
}

/// A hull's outline as a point cloud in its vessel frame (x, y, z as f32), for Rerun, which
/// draws point clouds but not scene entities. Empty (`lpp` = 0): the vessel has left.
pub fn hull_cloud(id: usize, lpp: f64, beam: f64, timestamp: Timestamp) -> PointCloud {
    let f32_field = |name: &str, offset| PackedElementField {
        name: name.to_string(),
        offset,
        r#type: packed_element_field::NumericType::Float32 as i32,
    };
    let points = if lpp > 0.0 {
        hull_outline(lpp, beam)
    } else {
        Vec::new()
    };
    let mut data = Vec::with_capacity(12 * points.len());
    for p in &points {
        for c in [p.x, p.y, p.z] {
            data.extend_from_slice(&(c as f32).to_le_bytes());
        }
    }
    PointCloud {
        timestamp: Some(timestamp),
        frame_id: vessel_frame(id),
        pose: Some(identity_pose()),
        point_stride: 12,
        fields: vec![f32_field("x", 0), f32_field("y", 4), f32_field("z", 8)],
        data: data.into(),
    }
}

/// The fairway as scene entities in `world`: each bank toe as a line, each leg's centreline
/// as a line with its id, and each node as a sphere with its id.
pub fn fairway_entities(f: &Fairway, g: &Geometry, timestamp: Timestamp) -> Vec<SceneEntity> {
    let entity = |id: String| SceneEntity {
        timestamp: Some(timestamp),
        frame_id: WORLD_FRAME.to_string(),
        id,
        ..Default::default()
    };
    let line = |points: &[[f64; 2]], (r, g, b): (f64, f64, f64), thickness: f64| LinePrimitive {
        r#type: line_primitive::Type::LineStrip as i32,
        pose: Some(identity_pose()),
        thickness,
        scale_invariant: true,
        points: points.iter().map(|&p| world_point(p)).collect(),
        color: Some(Color { r, g, b, a: 1.0 }),
        ..Default::default()
    };
    let label = |at: [f64; 2], text: &str| TextPrimitive {
        pose: Some(Pose {
            position: Some({
                let p = world_point(at);
                Vector3 {
                    x: p.x,
                    y: p.y,
                    z: 0.0,
                }
            }),
            ..identity_pose()
        }),
        billboard: true,
        font_size: 12.0,
        scale_invariant: true,
        color: Some(Color {
            r: 0.2,
            g: 0.2,
            b: 0.2,
            a: 1.0,
        }),
        text: text.to_string(),
    };
    let mut banks = entity("fairway/banks".to_string());
    banks.lines = g
        .banks
        .iter()
        .map(|b| line(&b.polyline(), (0.1, 0.1, 0.1), 2.0))
        .collect();
    let mut out = vec![banks];
    for leg in &f.legs {
        let mut e = entity(format!("fairway/leg/{}", leg.id));
        e.lines = vec![line(&leg.centreline, (0.5, 0.7, 0.9), 1.0)];
        let mid = leg.centreline[leg.centreline.len() / 2];
        e.texts = vec![label(mid, &leg.id)];
        out.push(e);
    }
    for node in &f.nodes {
        let mut e = entity(format!("fairway/node/{}", node.id));
        let p = world_point(node.position);
        e.spheres = vec![SpherePrimitive {
            pose: Some(Pose {
                position: Some(Vector3 {
                    x: p.x,
                    y: p.y,
                    z: 0.0,
                }),
                ..identity_pose()
            }),
            size: Some(Vector3 {
                x: 20.0,
                y: 20.0,
                z: 20.0,
            }),
            color: Some(Color {
                r: 0.9,
                g: 0.5,
                b: 0.1,
                a: 1.0,
            }),
        }];
        e.texts = vec![label(node.position, &node.id)];
        out.push(e);
    }
    out
}

/// The fairway as GeoJSON in longitude and latitude (RFC 7946), for a map: each leg's
/// centreline and each bank toe as a LineString, each node as a Point, with their ids.
/// Empty without a geodetic origin.
pub fn fairway_geojson(f: &Fairway, g: &Geometry) -> String {
    use geojson::{Feature, FeatureCollection, Geometry as GeoGeometry, GeometryValue, JsonObject};
    let Some(o) = f.origin else {
        return String::new();
    };
    let lonlat = |p: [f64; 2]| {
        let q = o.to_geodetic(p);
        [q.lon_deg, q.lat_deg]
    };
    let feature = |value: GeometryValue, props: &[(&str, serde_json::Value)]| {
        let mut properties = JsonObject::new();
        for (k, v) in props {
            properties.insert((*k).to_string(), v.clone());
        }
        Feature {
            geometry: Some(GeoGeometry::new(value)),
            properties: Some(properties),
            ..Default::default()
        }
    };
    let mut features = Vec::new();
    for leg in &f.legs {
        let line = leg.centreline.iter().map(|&p| lonlat(p));
        features.push(feature(
            GeometryValue::new_line_string(line),
            &[
                ("id", leg.id.clone().into()),
                ("depth_m", leg.depth_m.into()),
                ("bottom_width_m", leg.bottom_width_m.into()),
            ],
        ));
    }
    for b in &g.banks {
        let line = b.polyline().into_iter().map(lonlat);
        features.push(feature(
            GeometryValue::new_line_string(line),
            &[("bank", "toe".into())],
        ));
    }
    for n in &f.nodes {
        features.push(feature(
            GeometryValue::new_point(lonlat(n.position)),
            &[("id", n.id.clone().into())],
        ));
    }
    FeatureCollection {
        bbox: None,
        features,
        foreign_members: None,
    }
    .to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Rotate a vessel-frame point into `world` by the quaternion (about z only).
    fn rotate(q: &Quaternion, x: f64, y: f64) -> (f64, f64) {
        let yaw = 2.0 * q.z.atan2(q.w);
        let (s, c) = yaw.sin_cos();
        (c * x - s * y, s * x + c * y)
    }

    #[test]
    fn headings_point_the_bow_the_right_way() {
        // Heading north: forward is +y (north) in world; heading east: forward is +x (east).
        for (psi_deg, fwd) in [(0.0, (0.0, 1.0)), (90.0, (1.0, 0.0)), (180.0, (0.0, -1.0))] {
            let q = heading_rotation(f64::to_radians(psi_deg));
            let (x, y) = rotate(&q, 1.0, 0.0);
            assert!(
                (x - fwd.0).abs() < 1e-12 && (y - fwd.1).abs() < 1e-12,
                "{psi_deg}"
            );
            // Port (left, +y in the vessel frame) is west of a ship heading north.
            if psi_deg == 0.0 {
                let (x, y) = rotate(&q, 0.0, 1.0);
                assert!((x + 1.0).abs() < 1e-12 && y.abs() < 1e-12);
            }
            let n = (q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w).sqrt();
            assert!((n - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn the_drawn_outline_is_the_contact_outline() {
        let drawn = hull_outline(120.0, 20.0);
        let contact = crate::world::contact::outline(120.0, 20.0);
        let pts = contact.points();
        assert_eq!(drawn.len(), pts.len());
        // The same vertices (the pentagon is symmetric, so port and starboard swap nothing).
        for p in &drawn {
            assert!(
                pts.iter()
                    .any(|q| (q.x - p.x).abs() < 1e-12 && (q.y - p.y).abs() < 1e-12)
            );
        }
    }

    #[test]
    fn the_hull_cloud_holds_its_points_as_f32() {
        let c = hull_cloud(3, 100.0, 16.0, Timestamp::new(1, 0));
        assert_eq!(c.data.len(), 5 * 12);
        let x0 = f32::from_le_bytes(c.data[0..4].try_into().unwrap());
        assert_eq!(x0, -50.0);
        assert_eq!(c.frame_id, "vessel/3");
        assert!(
            hull_cloud(3, 0.0, 0.0, Timestamp::new(1, 0))
                .data
                .is_empty()
        );
    }
}
