//! The world's scaling: one step of the generated traffic world (`narrows::traffic::bench`:
//! thesis ships in parallel two-way channels, about four neighbours in range each) with
//! N = 100, 1,000, 10,000 and 50,000 vessels, everything included (sense, broad phase, pairs,
//! squat, bank, helm, RK4, events). One element is one vessel-step, so criterion's throughput
//! is vessel-steps per second; `narrows bench world` gives the time per stage.

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use narrows::traffic::bench;

fn scaling(c: &mut Criterion) {
    let mut g = c.benchmark_group("world_scaling");
    g.sample_size(10);
    for n in [100usize, 1_000, 10_000, 50_000] {
        let mut w = bench::world(n).unwrap();
        for _ in 0..10 {
            w.step().unwrap();
        }
        // Step a copy from the same state now and then, so that the ships stay in their lanes
        // (a 40 km channel takes 8,000 s to sail; the measured steps are a few hundred).
        let start = w.clone();
        let mut k = 0u32;
        g.throughput(Throughput::Elements(n as u64));
        g.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| {
            b.iter(|| {
                k += 1;
                if k.is_multiple_of(500) {
                    w = start.clone();
                }
                w.step().unwrap();
                black_box(&w.felt);
            })
        });
    }
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().without_plots();
    targets = scaling
}
criterion_main!(benches);
