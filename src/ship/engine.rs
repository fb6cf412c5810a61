//! Engine order: the propeller revolutions follow the telegraph's rpm order at a limited rate,
//! integrated with explicit Euler once per world step and held through the RK4 stages.
//! A rate limit, rather than a time constant, is how engine-room automation ramps a diesel's
//! load; the rate is a field of each ship file (`propulsion.rpm_rate_rpm_per_s`).

/// Revolutions per second, rate-limited toward the order.
#[inline]
pub fn step_rps(actual: f64, order: f64, max_rate_rps_per_s: f64, dt: f64) -> f64 {
    let max = max_rate_rps_per_s * dt;
    actual + (order - actual).clamp(-max, max)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ramps_at_the_rate_then_holds() {
        let mut n = 0.0;
        for _ in 0..10 {
            n = step_rps(n, 1.0, 0.1, 0.5);
        }
        assert!((n - 0.5).abs() < 1e-12);
        for _ in 0..100 {
            n = step_rps(n, 1.0, 0.1, 0.5);
        }
        assert_eq!(n, 1.0);
        assert!((step_rps(1.0, -1.0, 0.1, 1.0) - 0.9).abs() < 1e-12);
    }
}
