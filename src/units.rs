//! Unit conversions at the edges. Everything inside narrows is SI (m, s, kg, N, rad);
//! knots, degrees and rpm appear only in file fields and flags that name them.

/// One international knot in m/s (1852 m per hour).
pub const KNOT: f64 = 1852.0 / 3600.0;
/// Standard gravity, m/s^2 (README "Models and their sources").
pub const G: f64 = 9.81;
/// Sea water density, kg/m^3 (README "Models and their sources").
pub const RHO_SEA: f64 = 1025.0;

pub fn kn_to_ms(kn: f64) -> f64 {
    kn * KNOT
}
pub fn ms_to_kn(ms: f64) -> f64 {
    ms * (3600.0 / 1852.0)
}
pub fn deg(rad: f64) -> f64 {
    rad.to_degrees()
}
pub fn rad(deg: f64) -> f64 {
    deg.to_radians()
}
/// Revolutions per minute to revolutions per second.
pub fn rpm_to_rps(rpm: f64) -> f64 {
    rpm / 60.0
}
pub fn rps_to_rpm(rps: f64) -> f64 {
    rps * 60.0
}

/// Wrap an angle to (-pi, pi].
pub fn wrap_pi(a: f64) -> f64 {
    let mut x = a % std::f64::consts::TAU;
    if x > std::f64::consts::PI {
        x -= std::f64::consts::TAU;
    } else if x <= -std::f64::consts::PI {
        x += std::f64::consts::TAU;
    }
    x
}
