//! Vessel scenarios on fairway files: the thesis bank case on the thesis-channel fairway gives
//! what the inline straight channel gives; the bundled canal and harbour scenarios run; a
//! vessel placed off the fairway is refused.

use std::path::PathBuf;

use narrows::scenario::Scenario;
use narrows::world::EventKind;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fairways")
}

#[test]
fn thesis_bank_on_the_fairway_file_matches_the_inline_channel() {
    let dir = root().join("thesis-channel");
    // The PD case: a stable run, so that rounding differences (the two depths differ in the
    // last bit) do not grow as they do in the uncontrolled case's swings.
    let inline = std::fs::read_to_string(dir.join("bank-pd.toml")).unwrap();
    let start = inline.find("[water]").unwrap();
    let end = inline.find("[models]").unwrap();
    let on_fairway = format!(
        "{}[water]\nfairway = \"fairway.toml\"\n\n{}",
        &inline[..start],
        &inline[end..]
    );
    let a = Scenario::parse(&inline, "bank.toml", &dir)
        .unwrap()
        .run_vessels()
        .unwrap();
    let b = Scenario::parse(&on_fairway, "bank-fairway.toml", &dir)
        .unwrap()
        .run_vessels()
        .unwrap();
    let (ra, rb) = (&a[0].series[0].rows, &b[0].series[0].rows);
    assert_eq!(ra.len(), rb.len());
    for (x, y) in ra.iter().zip(rb) {
        let close = |p: f64, q: f64| (p - q).abs() <= 1e-6 * p.abs().max(1.0);
        assert!(
            close(x.y_bank_n, y.y_bank_n),
            "{}: {} {}",
            x.t_s,
            x.y_bank_n,
            y.y_bank_n
        );
        assert!(close(x.n_bank_nm, y.n_bank_nm), "{}", x.t_s);
        assert!(close(x.x_m, y.x_m) && close(x.y_m, y.y_m), "{}", x.t_s);
        assert!(close(x.squat_m, y.squat_m));
        // The fairway's leg runs north to south, the inline channel's axis south to north: the
        // offsets from the centreline have opposite signs.
        assert!(close(x.offset_m, -y.offset_m), "{}", x.t_s);
    }
    assert_eq!(a[0].world.stranded, b[0].world.stranded);
}

#[test]
fn bundled_fairway_scenarios_run() {
    for case in [
        "kiel-canal/meeting-in-siding.toml",
        "harbour/meeting-in-outer-channel.toml",
    ] {
        let p = root().join(case);
        let runs = Scenario::load(&p).unwrap().run_vessels().unwrap();
        let w = &runs[0].world;
        // No contact, no grounding; one near miss each. The Kiel Canal's meeting passes 80 m
        // apart, inside the thesis ship's Fujii harbour domain (0.8 L = 96 m abeam). In the
        // outer channel the PD helmsmen hold headings, not lanes: the ships start 150 m apart
        // and drift to about 50 m by the time they meet.
        let near_misses = 1;
        let kinds: Vec<_> = w.events.events.iter().map(|e| e.kind).collect();
        assert_eq!(
            kinds,
            vec![EventKind::NearMiss; near_misses],
            "{case}: {:?}",
            w.events.events
        );
        // Both fairways have an origin: the series give latitude and longitude.
        let csv = runs[0].series[0].csv();
        assert!(
            csv.lines().next().unwrap().ends_with(",lat_deg,lon_deg"),
            "{case}"
        );
        let (lat, lon) = runs[0].series[0].rows[0].lat_lon_deg.unwrap();
        assert!(
            (53.0..55.0).contains(&lat) && (8.0..10.0).contains(&lon),
            "{lat} {lon}"
        );
        for s in &runs[0].series {
            // Both banks act, and the other ship passes.
            assert!(s.rows.iter().any(|r| r.y_bank_n.abs() > 1e3), "{case}");
            assert!(s.rows.iter().any(|r| r.pair == "encounter"), "{case}");
            let peak = s.rows.iter().map(|r| r.y_ships_n.abs()).fold(0.0, f64::max);
            assert!(peak > 1e5, "{case}: {peak}");
        }
    }
}

#[test]
fn a_vessel_off_the_fairway_is_refused() {
    let dir = root().join("kiel-canal");
    let text = std::fs::read_to_string(dir.join("meeting-in-siding.toml")).unwrap();
    let off = text.replacen("x_m = ", "x_m = 400", 1);
    let e = Scenario::parse(&off, "s.toml", &dir)
        .unwrap()
        .run_vessels()
        .err()
        .unwrap();
    let msg = e.to_string();
    assert!(
        msg.contains("vessel[0].x_m") && msg.contains("off fairway 'kiel-canal'"),
        "{msg}"
    );
    // A fairway with a depth of its own is one depth too many.
    let both = text.replace(
        "fairway = \"fairway.toml\"",
        "fairway = \"fairway.toml\"\ndepth_m = 12.0",
    );
    let e = Scenario::parse(&both, "s.toml", &dir).unwrap_err();
    assert!(
        e.field == "water.depth_m" && e.problem.contains("own depths"),
        "{e}"
    );
}
