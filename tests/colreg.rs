//! The COLREG helmsmen in encounters set up by hand on the generated channel (400 m wide,
//! 12 m deep, thesis ships of 120 x 26 m at 5 m/s): the rules fire, the ships pass at the
//! passing distance aimed for, and without the rules the same encounter ends in contact.

use narrows::helm::route::RouteHelmSpec;
use narrows::helm::threat::Role;
use narrows::traffic::bench;
use narrows::world::{EventKind, World};

/// The thesis ship's beam, m.
const BEAM_M: f64 = 26.0;

/// Run `w` for `seconds`, returning the least centre-to-centre distance of vessels 0 and 1
/// and each one's east offset at that moment.
fn run(w: &mut World, seconds: f64) -> (f64, [f64; 2]) {
    let mut least = (f64::INFINITY, [0.0; 2]);
    let steps = (seconds / w.dt).round() as usize;
    for _ in 0..steps {
        w.step().unwrap();
        let (a, b) = (&w.vessels[0].state, &w.vessels[1].state);
        let d = (a[0] - b[0]).hypot(a[1] - b[1]);
        if d < least.0 {
            least = (d, [a[1], b[1]]);
        }
    }
    least
}

fn count(w: &World, kind: EventKind) -> usize {
    w.events.events.iter().filter(|e| e.kind == kind).count()
}

fn decisions(w: &World, k: usize) -> Vec<(Role, &'static str, usize)> {
    w.helms[k]
        .decisions()
        .iter()
        .filter_map(|d| Some((d.role()?, d.rule, d.counterpart?)))
        .collect()
}

/// Two ships on the channel's centreline, 4 km apart, heading for each other: the first
/// northbound, the second southbound, with helmsmen `helms` (one for both, or one each).
fn head_on(helms: &[RouteHelmSpec]) -> World {
    let ships = [
        ([10_000.0, 0.0], [20_000.0, 0.0]),
        ([14_000.0, 0.0], [4_000.0, 0.0]),
    ];
    bench::sailing(2, ships.into_iter(), helms).unwrap()
}

fn no_contact(w: &World) {
    for kind in [
        EventKind::Grounding,
        EventKind::BankContact,
        EventKind::HullContact,
    ] {
        assert_eq!(count(w, kind), 0, "{kind:?}");
    }
}

#[test]
fn head_on_both_alter_to_starboard_and_pass_at_the_passing_distance() {
    let helm = RouteHelmSpec::default();
    let mut w = head_on(std::slice::from_ref(&helm));
    let (least, east) = run(&mut w, 800.0);
    no_contact(&w);
    let passing = helm.avoidance.passing_distance_b * BEAM_M;
    assert!(
        least >= passing,
        "passed {least:.0} m apart, {passing:.0} m aimed for"
    );
    // Rule 14 for both, each against the other: the northbound ship went east (its
    // starboard), the southbound one west.
    assert_eq!(decisions(&w, 0)[0], (Role::HeadOn, "rule 14", 1));
    assert_eq!(decisions(&w, 1)[0], (Role::HeadOn, "rule 14", 0));
    assert!(east[0] > 0.0 && east[1] < 0.0, "{east:?}");
    // Mirror symmetry: the two moved by the same amount.
    assert!((east[0] + east[1]).abs() < 1.0, "{east:?}");
}

#[test]
fn head_on_holding_course_ends_in_contact() {
    let mut helm = RouteHelmSpec::default();
    helm.avoidance.enabled = false;
    let mut w = head_on(&[helm]);
    run(&mut w, 800.0);
    assert!(count(&w, EventKind::HullContact) > 0);
    assert!(decisions(&w, 0).is_empty() && decisions(&w, 1).is_empty());
}

#[test]
fn a_rule_breaker_holding_its_course_is_kept_clear_of_by_the_other_alone() {
    // The southbound ship ignores the rules; the northbound one moves by all the CPA lacks.
    // Alone it needs more than the default 3 B of move (its lag behind the guidance eats
    // into it): its type is given 4 B, which this 400 m reach has room for.
    let mut keeps = RouteHelmSpec::default();
    keeps.avoidance.starboard_offset_b = 4.0;
    let mut breaks = RouteHelmSpec::default();
    breaks.avoidance.enabled = false;
    let mut w = head_on(&[keeps, breaks]);
    let (least, east) = run(&mut w, 800.0);
    no_contact(&w);
    let passing = keeps.avoidance.passing_distance_b * BEAM_M;
    assert!(
        least >= passing,
        "passed {least:.0} m apart, {passing:.0} m aimed for"
    );
    assert_eq!(decisions(&w, 0)[0], (Role::HeadOn, "rule 14", 1));
    assert!(decisions(&w, 1).is_empty());
    // The rule-breaker stayed on its line (within the few metres the other ship's suction
    // moves it); the other went to starboard by the passing distance.
    assert!(east[1].abs() < 5.0 && east[0] > passing - 5.0, "{east:?}");
}

#[test]
fn the_head_on_pass_holds_at_half_the_step() {
    let helm = [RouteHelmSpec::default()];
    let mut coarse = head_on(&helm);
    let (a, east_a) = run(&mut coarse, 800.0);
    let mut fine = head_on(&helm);
    fine.dt = 0.05;
    let (b, east_b) = run(&mut fine, 800.0);
    assert!(
        (a - b).abs() < 0.02 * a,
        "{a:.1} m at 0.1 s, {b:.1} m at 0.05 s"
    );
    assert!(
        (east_a[0] - east_b[0]).abs() < 0.02 * east_a[0],
        "{east_a:?} {east_b:?}"
    );
}

/// Two ships in their lanes heading for the junction of two crossing channels, due at the
/// conflict point together: the first northbound, the second eastbound (so the first is on
/// the second's starboard side).
fn crossing(helms: &[RouteHelmSpec]) -> World {
    let ships = [
        ([-2_600.0, 100.0], [2_400.0, 100.0]),
        ([-100.0, -2_400.0], [-100.0, 2_600.0]),
    ];
    let fairway = bench::crossing(3_000.0).unwrap();
    bench::sailing_on(fairway, 2, ships.into_iter(), helms).unwrap()
}

#[test]
fn crossing_the_ship_with_the_other_to_starboard_gives_way_and_the_other_stands_on() {
    let helm = RouteHelmSpec::default();
    let mut w = crossing(std::slice::from_ref(&helm));
    let mut slowest = f64::INFINITY;
    let mut least = f64::INFINITY;
    for _ in 0..9_000 {
        w.step().unwrap();
        let (a, b) = (&w.vessels[0].state, &w.vessels[1].state);
        least = least.min((a[0] - b[0]).hypot(a[1] - b[1]));
        slowest = slowest.min(w.vessels[1].state[3]);
    }
    no_contact(&w);
    let passing = helm.avoidance.passing_distance_b * BEAM_M;
    assert!(
        least >= passing,
        "passed {least:.0} m apart, {passing:.0} m aimed for"
    );
    assert_eq!(decisions(&w, 1)[0], (Role::GiveWay, "rule 15", 0));
    assert_eq!(decisions(&w, 0)[0], (Role::StandOn, "rule 17", 1));
    // The give-way ship slowed towards half its 5 m/s; the stand-on ship kept its speed.
    assert!(
        slowest < 4.0,
        "the give-way ship's least speed {slowest:.2} m/s"
    );
}

#[test]
fn crossing_with_nobody_giving_way_ends_in_contact() {
    let mut helm = RouteHelmSpec::default();
    helm.avoidance.enabled = false;
    let mut w = crossing(&[helm]);
    run(&mut w, 900.0);
    assert!(count(&w, EventKind::HullContact) > 0);
}

#[test]
fn each_decision_is_an_event_of_the_run_log_with_its_rule_reason_and_counterpart() {
    use narrows::record::mcap::inspect::inspect;
    use narrows::record::mcap::{RecordOptions, Recorder};
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("head-on.mcap");
    let mut w = head_on(&[RouteHelmSpec::default()]);
    let mut rec = Recorder::create(&path, &RecordOptions::at_rate(2.0), &w.waterway).unwrap();
    for _ in 0..8_000 {
        w.step().unwrap();
        rec.observe(&w).unwrap();
    }
    rec.finish().unwrap();
    let i = inspect(&std::fs::read(&path).unwrap());
    // Every decision the helmsmen took is one event of the log, and each took at least one.
    let taken: u64 = (0..2).map(|k| w.helms[k].decisions().len() as u64).sum();
    assert!(taken >= 2);
    assert_eq!(
        i.events.get("narrows.decision"),
        Some(&taken),
        "{:?}",
        i.events
    );
    let texts = i.event_texts("decision:");
    for (own, other) in [("v0", "v1"), ("v1", "v0")] {
        let head = format!("decision: {own} head_on (rule 14) with {other}: head_on: CPA");
        assert!(
            texts.iter().any(|t| t.starts_with(&head)),
            "{head} in {texts:?}"
        );
    }
}

#[test]
fn in_shallow_water_the_speed_is_held_to_what_leaves_the_net_under_keel_clearance() {
    use narrows::helm::safe_speed::safe_speed_m_s;
    // A ship of T = 8.7 m alone in a 10 m channel (H/T 1.15), bidden to sail at 5 m/s.
    let run_at = |depth_m: f64, helm: RouteHelmSpec| {
        let fairway = bench::straight(8_000.0, depth_m).unwrap();
        let ship = [([500.0, 100.0], [7_500.0, 100.0])];
        let mut w = bench::sailing_on(fairway, 1, ship.into_iter(), &[helm]).unwrap();
        for _ in 0..6_000 {
            w.step().unwrap();
        }
        (w.vessels[0].state[3], w.helms[0].behaviour().name())
    };
    let helm = RouteHelmSpec::default();
    let (u, behaviour) = run_at(10.0, helm);
    // Barrass's safe speed at the ship's blockage there, worked out independently: Cb 0.7
    // (the thesis ship), S = B T / (W H) with the 400 m channel's section, K = 1 at so small
    // a blockage; 1.3 m under the keel at rest less 0.87 m (0.1 T) leaves 0.43 m of squat:
    // V = sqrt(100 x 0.43 / 0.7) = 7.84 kn.
    let expected = narrows::units::kn_to_ms((100.0 * (1.3 - 0.87) / 0.7_f64).sqrt());
    let safe = safe_speed_m_s(0.7, 0.05, 1.3, 0.87);
    assert!((safe - expected).abs() < 1e-9, "{safe} against {expected}");
    assert!(
        (u - expected).abs() < 0.05 * expected,
        "{u:.2} m/s, safe {expected:.2}"
    );
    assert_eq!(behaviour, "safe speed");
    // In 12 m (H/T 1.38) the safe speed is above 5 m/s: it sails on at 5 m/s.
    let (u, behaviour) = run_at(12.0, helm);
    assert!((u - 5.0).abs() < 0.1, "{u:.2} m/s");
    assert_eq!(behaviour, "following route");
    // A rule-breaker keeps its 5 m/s in the 10 m channel.
    let mut breaks = helm;
    breaks.avoidance.enabled = false;
    let (u, _) = run_at(10.0, breaks);
    assert!(u > 4.8, "{u:.2} m/s");
}
