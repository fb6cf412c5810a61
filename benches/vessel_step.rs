//! One vessel step (sense: squat and shallow-water factors; actuators; RK4 of the hull,
//! propeller and rudder) for each hull model, in deep water and at H/T = 1.2. Criterion reports
//! the throughput in elements per second, one element being one vessel-step.

use std::hint::black_box;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use narrows::ship::{Integrator, ModelOptions, Vessel, library};
use narrows::units::kn_to_ms;

fn turning_vessel(name: &str, h_over_t: Option<f64>) -> Vessel {
    let ship = library::load(name).unwrap();
    let depth = h_over_t.map_or(f64::INFINITY, |r| r * ship.draught);
    let speed = if name == "kvlcc2" && h_over_t.is_some() {
        kn_to_ms(7.0)
    } else {
        ship.design_speed
    };
    let mut v = Vessel::new(name, ship, depth, ModelOptions::default());
    let n = v.self_propulsion_rps(speed).unwrap();
    v.state[3] = speed;
    v.rps = n;
    v.rps_order = n;
    v.rudder_order = 20f64.to_radians();
    // Settle into the turn so that the benchmark measures a representative state.
    for _ in 0..2000 {
        v.step(0.1, Integrator::Rk4).unwrap();
    }
    v
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("vessel_step_rk4");
    g.throughput(Throughput::Elements(1));
    for name in ["thesis", "mariner", "kvlcc2"] {
        for (label, ht) in [("deep", None), ("shallow_h_over_t_1.2", Some(1.2))] {
            let mut v = turning_vessel(name, ht);
            g.bench_function(format!("{name}/{label}"), |b| {
                b.iter(|| {
                    v.step(black_box(0.1), Integrator::Rk4).unwrap();
                })
            });
        }
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
