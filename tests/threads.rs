//! Determinism across thread counts: a world of 80 vessels (above the parallel threshold) gives
//! byte-identical time series on 1, 2 and 4 threads.

mod common;

use std::path::Path;

use narrows::scenario::Scenario;
use narrows::world::PARALLEL_MIN_VESSELS;

fn fleet_scenario() -> String {
    let mut s = String::from(
        "[scenario]\nname = \"fleet\"\ndt_s = 0.5\nduration_s = 120.0\n[water]\nh_over_t = 1.5\n[output]\nfigures = false\nrecord_interval_s = 5.0\n",
    );
    for k in 0..80 {
        let (row, col) = (k / 10, k % 10);
        // Rows alternate north and south, 300 m apart; neighbours meet and pass.
        let heading = if row % 2 == 0 { 0.0 } else { 180.0 };
        s.push_str(&format!(
            "[[vessel]]\nname = \"v{k}\"\nship = \"thesis\"\nu_m_s = {}\nx_m = {}\ny_m = {}\nheading_deg = {heading}\n[vessel.helm]\nkind = \"pd_heading\"\n",
            2.0 + 0.05 * (k % 7) as f64,
            600.0 * col as f64 + if row % 2 == 0 { 0.0 } else { 300.0 },
            300.0 * row as f64,
        ));
    }
    s
}

#[test]
fn same_bytes_on_1_2_and_4_threads() {
    let text = fleet_scenario();
    let scenario = Scenario::parse(&text, "fleet.toml", Path::new(".")).unwrap();
    assert!(scenario.file.vessels.len() >= PARALLEL_MIN_VESSELS);
    let run = |threads: usize| {
        common::on_threads(threads, || {
            let runs = scenario.run_vessels().unwrap();
            let series: Vec<String> = runs[0].series.iter().map(|s| s.csv()).collect();
            let pairs = runs[0].world.broad.pairs.len();
            (series, pairs)
        })
    };
    let one = run(1);
    assert!(one.1 > 0, "some vessels are within range of each other");
    assert!(one.0.iter().any(|c| c.contains("encounter")));
    assert_eq!(one, run(2));
    assert_eq!(one, run(4));
}
