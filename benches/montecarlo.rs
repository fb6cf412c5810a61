//! What a Monte Carlo encounter run costs (target: 300 or more two-ship, 600 s runs a second
//! on 2 cores): one run of the bundled thesis-meeting study on one thread, and a batch of 64
//! runs on rayon's threads (what `narrows montecarlo` does), each from its draw to its
//! outcome. Throughput is in runs.

use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use narrows::study::encounter::Study;
use narrows::study::file::StudySource;
use narrows::study::runner::run_all;

fn montecarlo(c: &mut Criterion) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("studies/thesis-meeting.toml");
    let study = Study::new(StudySource::load(&path).unwrap()).unwrap();
    let mut g = c.benchmark_group("montecarlo");
    g.sample_size(20);
    g.throughput(Throughput::Elements(1));
    let mut run = 0u64;
    g.bench_function("one_run_600s", |b| {
        b.iter(|| {
            run = (run + 1) % study.file().study.runs;
            black_box(study.run(&study.draw(run), None))
        })
    });
    const BATCH: u64 = 64;
    g.throughput(Throughput::Elements(BATCH));
    let mut start = 0u64;
    g.bench_function("batch_of_64_runs", |b| {
        b.iter(|| {
            start = (start + BATCH) % (study.file().study.runs - BATCH);
            black_box(run_all(&study, start..start + BATCH, &|| {}))
        })
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().without_plots();
    targets = montecarlo
}
criterion_main!(benches);
