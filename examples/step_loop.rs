//! Steps one vessel many times, for profiling the hot path: `cargo run --release --example
//! step_loop -- SHIP H_OVER_T STEPS` (H_OVER_T 0 for deep water).

use narrows::ship::{Integrator, ModelOptions, Vessel, library};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let name = args.get(1).map_or("thesis", String::as_str);
    let ht: f64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(1.2);
    let steps: usize = args
        .get(3)
        .and_then(|s| s.parse().ok())
        .unwrap_or(10_000_000);
    let ship = library::load(name).unwrap();
    let depth = if ht > 0.0 {
        ht * ship.draught
    } else {
        f64::INFINITY
    };
    let mut v = Vessel::new(name, ship.clone(), depth, ModelOptions::default());
    let n = v.self_propulsion_rps(ship.design_speed).unwrap();
    v.state[3] = ship.design_speed;
    v.rps = n;
    v.rps_order = n;
    v.rudder_order = 20f64.to_radians();
    let t = std::time::Instant::now();
    for _ in 0..steps {
        v.step(0.1, Integrator::Rk4).unwrap();
    }
    let s = t.elapsed().as_secs_f64();
    println!(
        "{name} H/T {ht}: {:.0} vessel-steps/s ({:.1} ns/step), final heading {:.1} deg",
        steps as f64 / s,
        1e9 * s / steps as f64,
        v.state[2].to_degrees()
    );
}
