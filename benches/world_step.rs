//! A world step with interaction: the thesis's bank case (one vessel, two banks, squat in a
//! channel) and its encounter (two vessels, Varyani for both, passing-ship blockage), each at a
//! point of its run where every model is active. One element is one vessel-step, so the
//! throughput is vessel-steps per second; the pair stage is included in the encounter's. Also
//! the squat formulas alone, per evaluation.

use std::hint::black_box;
use std::path::PathBuf;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use narrows::interaction::squat::{self, Formula, Section};
use narrows::scenario::Scenario;
use narrows::validity::ValidityPolicy;
use narrows::world::World;

fn world(case: &str, warm_steps: u64) -> World {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("fairways/thesis-channel")
        .join(format!("{case}.toml"));
    let mut w = Scenario::load(&p)
        .unwrap()
        .prepare_vessels()
        .unwrap()
        .remove(0)
        .world;
    for _ in 0..warm_steps {
        w.step().unwrap();
    }
    w
}

fn world_step(c: &mut Criterion) {
    let mut g = c.benchmark_group("world_step");
    // The bank case 100 s in (swinging off its line); the encounter at the meeting (t = 160 s).
    for (case, warm) in [("bank", 2_000), ("bank-pd", 2_000), ("encounter", 320)] {
        let mut w = world(case, warm);
        g.throughput(Throughput::Elements(w.vessels.len() as u64));
        // Step a copy from the same state, so that the measured steps stay at that point.
        let start = w.clone();
        let mut k = 0u32;
        g.bench_function(case, |b| {
            b.iter(|| {
                k += 1;
                if k.is_multiple_of(200) {
                    w = start.clone();
                }
                w.step().unwrap();
                black_box(&w.felt);
            })
        });
    }
    g.finish();
}

fn squat_formulas(c: &mut Criterion) {
    let mut g = c.benchmark_group("squat");
    g.throughput(Throughput::Elements(1));
    let input = squat::Input {
        speed_m_s: 4.0,
        lpp_m: 120.0,
        beam_m: 26.0,
        draught_m: 8.7,
        block_coefficient: 0.7,
        volume_m3: 19_000.8,
        depth_m: 10.44,
        section: Section::Channel {
            area_m2: 160.0 * 10.44,
            top_width_m: 160.0,
        },
        other_ships_area_m2: 0.0,
    };
    for f in Formula::ALL {
        g.bench_function(f.name(), |b| {
            b.iter(|| squat::evaluate(black_box(f), black_box(&input), ValidityPolicy::Clamp))
        });
    }
    g.finish();
}

// Criterion's own HTML plots are off: its plotters backend would look for a system font, and
// this crate's plotters is built with the bundled-font (ab_glyph) feature only.
criterion_group! {
    name = benches;
    config = Criterion::default().without_plots();
    targets = world_step, squat_formulas
}
criterion_main!(benches);
