//! What the helmsmen cost at 10,000 vessels (target: the helm stage at most 30 % of the step):
//! a whole step of the generated traffic world with collision avoidance on and off (the
//! difference is avoidance's cost: its threat assessment runs in the pairs stage, on the
//! broad phase's pairs stretched ahead for perception), and the helm stage alone.

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use narrows::helm::route::RouteHelmSpec;
use narrows::traffic::bench;

const VESSELS: usize = 10_000;

fn helm(c: &mut Criterion) {
    let mut g = c.benchmark_group("helm");
    g.sample_size(20);
    g.throughput(Throughput::Elements(VESSELS as u64));
    for on in [true, false] {
        let mut spec = RouteHelmSpec::default();
        spec.avoidance.enabled = on;
        let mut w = bench::world_with(VESSELS, &spec).unwrap();
        for _ in 0..10 {
            w.step().unwrap();
        }
        let name = if on { "avoidance_on" } else { "avoidance_off" };
        g.bench_with_input(BenchmarkId::new("step", name), &on, |b, _| {
            b.iter(|| {
                w.step().unwrap();
                black_box(&w.felt);
            })
        });
        if on {
            g.bench_function("helm_stage", |b| {
                b.iter(|| {
                    w.helm();
                    black_box(&w.vessels);
                })
            });
        }
    }
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().without_plots();
    targets = helm
}
criterion_main!(benches);
