//! Steps a fleet of independent vessels round-robin on one thread, for measuring per-core
//! throughput: `cargo run --release --example fleet_loop -- SHIP H_OVER_T VESSELS STEPS`.

use narrows::ship::{Integrator, ModelOptions, Vessel, library};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let name = args.get(1).map_or("thesis", String::as_str);
    let ht: f64 = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(1.2);
    let count: usize = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(256);
    let steps: usize = args.get(4).and_then(|s| s.parse().ok()).unwrap_or(10_000);
    let ship = library::load(name).unwrap();
    let depth = if ht > 0.0 {
        ht * ship.draught
    } else {
        f64::INFINITY
    };
    let mut fleet: Vec<Vessel> = (0..count)
        .map(|i| {
            let mut v = Vessel::new(
                format!("{name}-{i}"),
                ship.clone(),
                depth,
                ModelOptions::default(),
            );
            let speed = ship.design_speed * (0.8 + 0.4 * i as f64 / count as f64);
            let n = v.self_propulsion_rps(speed).unwrap();
            v.state[3] = speed;
            v.rps = n;
            v.rps_order = n;
            v.rudder_order = (i as f64 * 0.37).sin() * 0.35;
            v
        })
        .collect();
    let t = std::time::Instant::now();
    for _ in 0..steps {
        for v in fleet.iter_mut() {
            v.step(0.1, Integrator::Rk4).unwrap();
        }
    }
    let s = t.elapsed().as_secs_f64();
    let n = (steps * count) as f64;
    println!(
        "{name} H/T {ht}, {count} vessels: {:.0} vessel-steps/s ({:.1} ns/step)",
        n / s,
        1e9 * s / n
    );
}
