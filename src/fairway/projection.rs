//! Geodetic coordinates to the local metric frame and back: the local tangent plane (east,
//! north, up) of the WGS84 ellipsoid at a declared origin, through Earth-centred coordinates.
//! The frame is x north, y east, in metres. Within 20 km of the origin a point is placed to
//! better than 0.05 m against the distance along the ellipsoid (the plane's own curvature
//! error grows as the cube of the distance).

use serde::{Deserialize, Serialize};

/// WGS84 semi-major axis, m.
pub const A: f64 = 6_378_137.0;
/// WGS84 flattening.
pub const F: f64 = 1.0 / 298.257_223_563;

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Geodetic {
    pub lat_deg: f64,
    pub lon_deg: f64,
}

fn e2() -> f64 {
    F * (2.0 - F)
}

/// Earth-centred, Earth-fixed coordinates of a point on the ellipsoid (height 0), m.
fn ecef(g: Geodetic) -> [f64; 3] {
    let (sl, cl) = g.lat_deg.to_radians().sin_cos();
    let (so, co) = g.lon_deg.to_radians().sin_cos();
    let n = A / (1.0 - e2() * sl * sl).sqrt();
    [n * cl * co, n * cl * so, n * (1.0 - e2()) * sl]
}

/// Geodetic latitude and longitude of an Earth-centred point (Bowring's method, iterated).
fn geodetic(p: [f64; 3]) -> Geodetic {
    let lon = p[1].atan2(p[0]);
    let r = (p[0] * p[0] + p[1] * p[1]).sqrt();
    let mut lat = p[2].atan2(r * (1.0 - e2()));
    for _ in 0..6 {
        let s = lat.sin();
        let n = A / (1.0 - e2() * s * s).sqrt();
        lat = (p[2] + e2() * n * s).atan2(r);
    }
    Geodetic {
        lat_deg: lat.to_degrees(),
        lon_deg: lon.to_degrees(),
    }
}

impl Geodetic {
    /// A point's local [north, east] position, m, in the tangent plane at `self`.
    pub fn to_local(&self, p: Geodetic) -> [f64; 2] {
        let (o, q) = (ecef(*self), ecef(p));
        let d = [q[0] - o[0], q[1] - o[1], q[2] - o[2]];
        let (sl, cl) = self.lat_deg.to_radians().sin_cos();
        let (so, co) = self.lon_deg.to_radians().sin_cos();
        let east = -so * d[0] + co * d[1];
        let north = -sl * co * d[0] - sl * so * d[1] + cl * d[2];
        [north, east]
    }

    /// The geodetic position of a local [north, east] point of the tangent plane at `self`
    /// (on the plane, then down to the ellipsoid along the normal of the nearest point).
    pub fn to_geodetic(&self, local: [f64; 2]) -> Geodetic {
        let [north, east] = local;
        let o = ecef(*self);
        let (sl, cl) = self.lat_deg.to_radians().sin_cos();
        let (so, co) = self.lon_deg.to_radians().sin_cos();
        // The plane point in ECEF, then the foot of its normal; iterate the local height away.
        let mut up = 0.0;
        let mut g = *self;
        for _ in 0..4 {
            let p = [
                o[0] - so * east - sl * co * north + cl * co * up,
                o[1] + co * east - sl * so * north + cl * so * up,
                o[2] + cl * north + sl * up,
            ];
            g = geodetic(p);
            // The ellipsoid point's height above the plane: raise the plane point to meet it.
            let q = ecef(g);
            let d = [q[0] - o[0], q[1] - o[1], q[2] - o[2]];
            up = cl * co * d[0] + cl * so * d[1] + sl * d[2];
        }
        g
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Published lengths of a degree (WGS84; the series 111,132.954 - 559.822 cos 2phi +
    /// 1.175 cos 4phi m of latitude and 111,412.84 cos phi - 93.5 cos 3phi + 0.118 cos 5phi m of
    /// longitude): at 45 deg, 111,131.78 m and 78,847.1 m; at the equator, 110,574.3 m and
    /// 111,319.5 m. Over 0.01 deg the tangent plane is within a centimetre of them.
    #[test]
    fn known_lengths_of_a_degree() {
        for (lat, dlat_m, dlon_m) in [(45.0, 111_131.78, 78_847.1), (0.0, 110_574.3, 111_319.5)] {
            let o = Geodetic {
                lat_deg: lat,
                lon_deg: 10.0,
            };
            let n = o.to_local(Geodetic {
                lat_deg: lat + 0.01,
                lon_deg: 10.0,
            });
            assert!(
                (n[0] - dlat_m / 100.0).abs() < 0.01 && n[1].abs() < 1e-6,
                "{lat}: {n:?}"
            );
            let e = o.to_local(Geodetic {
                lat_deg: lat,
                lon_deg: 10.01,
            });
            assert!((e[1] - dlon_m / 100.0).abs() < 0.01, "{lat}: {e:?}");
            // A parallel is not a great circle: it curves north of the tangent plane's east
            // axis by east^2 tan(lat) / (2 N).
            let n_radius = A / (1.0 - e2() * lat.to_radians().sin().powi(2)).sqrt();
            let curl = e[1] * e[1] * lat.to_radians().tan() / (2.0 * n_radius);
            assert!((e[0] - curl).abs() < 1e-3, "{e:?} {curl}");
        }
    }

    /// Two points of the Kiel Fjord 13 km apart: the
    /// tangent plane agrees with a haversine on the mean sphere to 0.5 %, and the round trip
    /// returns the same point.
    #[test]
    fn round_trip_and_distance() {
        let o = Geodetic {
            lat_deg: 54.5,
            lon_deg: 10.27,
        };
        let p = Geodetic {
            lat_deg: 54.39,
            lon_deg: 10.19,
        };
        let l = o.to_local(p);
        let back = o.to_geodetic(l);
        assert!((back.lat_deg - p.lat_deg).abs() < 1e-9 && (back.lon_deg - p.lon_deg).abs() < 1e-9);
        let r = 6_371_008.8;
        let (p1, p2) = (o.lat_deg.to_radians(), p.lat_deg.to_radians());
        let dl = (p.lon_deg - o.lon_deg).to_radians();
        let h = ((p2 - p1) / 2.0).sin().powi(2) + p1.cos() * p2.cos() * (dl / 2.0).sin().powi(2);
        let d = 2.0 * r * h.sqrt().asin();
        let planar = (l[0] * l[0] + l[1] * l[1]).sqrt();
        assert!((planar / d - 1.0).abs() < 5e-3, "{planar} {d}");
    }
}
