//! The sense query on the bundled harbour (`fairways/harbour/fairway.geojson`): what a vessel
//! sees of the water (nearest corridor, both banks, section) at 1,000 positions spread over the
//! fairway, within a leg's width of its centrelines. One element is one vessel's query.

use std::hint::black_box;
use std::path::PathBuf;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use narrows::fairway::Fairway;
use narrows::fairway::geometry::Geometry;

fn positions(f: &Fairway) -> Vec<([f64; 2], f64)> {
    // A fixed low-discrepancy spread: along each leg, across it, and in heading.
    let mut out = Vec::new();
    let mut k = 0u32;
    while out.len() < 1000 {
        let l = &f.legs[k as usize % f.legs.len()];
        let u = (k as f64 * 0.618_033_988_75).fract();
        let v = (k as f64 * 0.754_877_666_2).fract() - 0.5;
        let seg = ((u * (l.centreline.len() - 1) as f64) as usize).min(l.centreline.len() - 2);
        let (a, b) = (l.centreline[seg], l.centreline[seg + 1]);
        let t = (u * 7.0).fract();
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let n = (dx * dx + dy * dy).sqrt();
        let off = v * l.bottom_width_m;
        out.push((
            [a[0] + t * dx - dy / n * off, a[1] + t * dy + dx / n * off],
            (k as f64 * 2.399_963).rem_euclid(std::f64::consts::TAU),
        ));
        k += 1;
    }
    out
}

fn sense(c: &mut Criterion) {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fairways/harbour/fairway.geojson");
    let f = Fairway::load(&p).unwrap();
    let g = Geometry::new(&f);
    let pts = positions(&f);
    let mut grp = c.benchmark_group("fairway_sense");
    grp.throughput(Throughput::Elements(pts.len() as u64));
    grp.bench_function("harbour_1000_vessels", |b| {
        b.iter(|| {
            for (p, psi) in &pts {
                black_box(g.sense(black_box(*p), *psi));
            }
        })
    });
    grp.finish();
}

// Criterion's own HTML plots are off: its plotters backend would look for a system font, and
// this crate's plotters is built with the bundled-font (ab_glyph) feature only.
criterion_group! {
    name = benches;
    config = Criterion::default().without_plots();
    targets = sense
}
criterion_main!(benches);
