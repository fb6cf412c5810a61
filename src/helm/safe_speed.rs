//! `helm::safe_speed`: the route helmsman's safe speed (COLREG rule 6), for the depth (6(b)(vi):
//! the draught against the available depth, kept below what Barrass's maximum squat allows)
//! and for the density of traffic (6(a)(ii)). The settings are the avoidance's
//! ([`super::colreg::AvoidanceSpec`]: `safe_ukc_t`, `crowd_vessels`, `crowd_range_l`,
//! `crowd_speed`).

use super::colreg::Avoidance;
use crate::interaction::squat::barrass;
use crate::ship::Vessel;

/// The least speed the safe speed asks for, m/s: steerage way (2 kn).
pub const STEERAGE_M_S: f64 = 1.028_9;

/// The speed at which Barrass's maximum squat (Barrass 2004, K Cb V_kn^2 / 100, K from the
/// blockage: [`barrass`]) leaves `ukc_m` of clearance under a keel `clearance_m` above the bottom at rest
/// (depth less draught), and never below steerage way.
pub fn safe_speed_m_s(block_coefficient: f64, blockage: f64, clearance_m: f64, ukc_m: f64) -> f64 {
    let k = barrass::k_factor(blockage);
    safe_speed_at_k(block_coefficient, k, clearance_m, ukc_m)
}

fn safe_speed_at_k(block_coefficient: f64, k: f64, clearance_m: f64, ukc_m: f64) -> f64 {
    let squat_m = (clearance_m - ukc_m).max(0.0);
    crate::units::kn_to_ms((100.0 * squat_m / (k * block_coefficient)).sqrt()).max(STEERAGE_M_S)
}

/// The safe speed of `v` in water `depth_m` deep, if it is below the desired `u_m_s` (rule
/// 6(b)(vi)); none with the safe speed off. Every vessel asks every step: below the speed
/// that is safe at the largest blockage factor ([`barrass::K_MAX`]) the cap cannot bind, and
/// the blockage is not worked out.
pub fn safe_speed_cap(a: &Avoidance, v: &Vessel, depth_m: f64, u_m_s: f64) -> Option<f64> {
    if a.safe_ukc_m <= 0.0 || !depth_m.is_finite() {
        return None;
    }
    let (cb, clearance) = (v.ship.block_coefficient, depth_m - v.ship.draught);
    if u_m_s <= safe_speed_at_k(cb, barrass::K_MAX, clearance, a.safe_ukc_m) {
        return None;
    }
    let blockage = crate::interaction::squat::blockage(&v.squat_input(), false);
    let safe = safe_speed_m_s(cb, blockage, clearance, a.safe_ukc_m);
    (safe < u_m_s).then_some(safe)
}

/// The safe speed in a crowd (rule 6(a)(ii), the density of traffic): a fraction of the
/// service speed `service_m_s` when `neighbours` other ships or more are within the crowd
/// range, if that is below the desired `u_m_s`. A choice, with its defaults: 3 ships within
/// 4 L (midship to midship), 0.75 of the service speed; none of the sources gives numbers.
pub fn crowd_speed_cap(
    a: &Avoidance,
    neighbours: u32,
    service_m_s: f64,
    u_m_s: f64,
) -> Option<f64> {
    let cap = a.crowd_speed * service_m_s;
    (a.crowd_vessels > 0 && neighbours >= a.crowd_vessels && cap < u_m_s).then_some(cap)
}
