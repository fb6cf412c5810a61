//! Keeping distance to the vessel ahead in the lane (car following): the most speed a route
//! helmsman keeps behind a ship going its way, or stopped ([`follow_speed_m_s`];
//! [`super::route`] takes the nearest of the ship it sees ahead, the ship it holds back
//! behind and the broadcast obstacles).

use super::reach;
use crate::world::pairs::Ahead;

/// The most speed that keeps distance to the vessel `a` ahead, m/s. Closing on a ship going
/// its way or stopped, with room `d` left down to `follow_gap_m`: at most its speed plus d / T
/// (`follow_time_s`), and no more than it can take off to stop at the following gap should the
/// ship ahead stop too, both at the planned deceleration a: u <= sqrt(u_ahead^2 + 2 a d)
/// (its own stopping distance u^2 / 2a within the room and the other's, u_ahead^2 / 2a).
/// Gipps (1981), "A behavioural car-following model for computer simulation", Transp. Res. B
/// 15(2), eq 3 with no reaction time and equal decelerations: the bound that keeps a queue
/// from braking harder down its length. The ahead speed plus sqrt(2 a d) does not: behind a
/// ship that stops at a, it needs (u_ahead + sqrt(2 a d))^2 / 2a > d + u_ahead^2 / 2a, so each
/// ship down a queue stops harder than the one before it (measured in the bundled harbour: a
/// stranded ship in the basin, four ships stopping behind it, the fourth's bow on the third's
/// stern at full astern). A gap under `follow_gap_m` is opened over `follow_time_s`. An
/// oncoming ship is closed on by the following time alone (stopping does not keep clear of
/// it: collision avoidance does). Never below zero.
pub fn follow_speed_m_s(a: &Ahead, follow_gap_m: f64, follow_time_s: f64) -> f64 {
    let room_m = a.gap_m - follow_gap_m;
    let u = if room_m > 0.0 && !a.oncoming {
        let ahead = a.speed_m_s.max(0.0);
        (ahead + room_m / follow_time_s)
            .min((ahead * ahead + 2.0 * reach::STOP_DECELERATION_M_S2 * room_m).sqrt())
    } else {
        a.speed_m_s + room_m / follow_time_s
    };
    u.max(0.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::helm::reach::STOP_DECELERATION_M_S2;

    fn ahead(gap_m: f64, speed_m_s: f64, oncoming: bool) -> Ahead {
        Ahead {
            gap_m,
            speed_m_s,
            id: 0,
            oncoming,
        }
    }

    /// Behind a stopped ship, the speed it may keep at each gap is one it can take off, at
    /// the planned deceleration, before the gap is down to the following gap: sqrt(2 a d)
    /// far off (not d / T, which at 2 km would allow 15 m/s), d / T close in. Behind a moving
    /// ship, never more than its speed plus d / T, and no more than stops it at the following
    /// gap should the other stop at the same rate: its stopping distance u^2 / 2a at most the
    /// room and the other's u_ahead^2 / 2a. Too close, less; oncoming, d / T alone.
    #[test]
    fn keeping_distance_closes_no_faster_than_the_ship_can_stop() {
        let (g0, t) = (300.0, 120.0);
        let a = STOP_DECELERATION_M_S2;
        for d in [10.0, 100.0, 500.0, 2000.0, 5000.0] {
            let u = follow_speed_m_s(&ahead(g0 + d, 0.0, false), g0, t);
            assert!(u <= (2.0 * a * d).sqrt() + 1e-12, "{d}: {u}");
            assert!(u <= d / t + 1e-12, "{d}: {u}");
            for u_ahead in [1.0, 3.0, 6.0] {
                let moving = follow_speed_m_s(&ahead(g0 + d, u_ahead, false), g0, t);
                assert!(
                    moving <= u_ahead + d / t + 1e-12,
                    "{d}, {u_ahead}: {moving}"
                );
                assert!(
                    moving * moving / (2.0 * a) <= d + u_ahead * u_ahead / (2.0 * a) + 1e-9,
                    "{d}, {u_ahead}: {moving}"
                );
                // One of the two bounds is met.
                let stop = (u_ahead * u_ahead + 2.0 * a * d).sqrt();
                assert!(
                    (moving - stop).abs() < 1e-12 || (moving - u_ahead - d / t).abs() < 1e-12,
                    "{d}, {u_ahead}: {moving}"
                );
                assert!(moving >= u_ahead);
            }
        }
        let far = follow_speed_m_s(&ahead(g0 + 2000.0, 0.0, false), g0, t);
        assert!((far - (2.0 * STOP_DECELERATION_M_S2 * 2000.0).sqrt()).abs() < 1e-12);
        assert!(follow_speed_m_s(&ahead(g0 - 60.0, 3.0, false), g0, t) < 3.0);
        assert_eq!(follow_speed_m_s(&ahead(g0 - 600.0, 3.0, false), g0, t), 0.0);
        let oncoming = follow_speed_m_s(&ahead(g0 + 2000.0, 0.0, true), g0, t);
        assert!((oncoming - 2000.0 / t).abs() < 1e-12);
    }

    /// A queue does not brake harder down its length: a ship closing on one ahead at the
    /// speed the law allows, the other stopping at the planned deceleration from 3 m/s, the
    /// follower braking no harder than that, stops short of the following gap. Integrated
    /// at 0.1 s, the follower's speed taken down to the law's at that rate at most.
    #[test]
    fn a_ship_behind_one_that_stops_stops_at_the_following_gap_braking_no_harder() {
        let (g0, t, a, dt) = (300.0, 120.0, STOP_DECELERATION_M_S2, 0.1);
        for (gap0, u0) in [(400.0, 3.0), (800.0, 4.0), (2000.0, 5.0)] {
            let (mut lead_x, mut lead_u) = (gap0, 3.0);
            let mut x = 0.0;
            let mut u = follow_speed_m_s(&ahead(gap0, lead_u, false), g0, t).min(u0);
            let mut least = f64::INFINITY;
            for _ in 0..200_000 {
                lead_u = (lead_u - a * dt).max(0.0);
                lead_x += lead_u * dt;
                let law = follow_speed_m_s(&ahead(lead_x - x, lead_u, false), g0, t);
                u = law.max(u - a * dt).min(u);
                x += u * dt;
                least = least.min(lead_x - x);
            }
            assert!(least > g0 - 1.0, "from {gap0} m at {u0} m/s: {least:.1} m");
        }
    }
}
