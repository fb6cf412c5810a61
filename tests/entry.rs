//! A vessel waits to enter while a ship stopped or stranded lies on its track within the
//! distance it needs to stop from its entry speed (`traffic::stopped_ahead`): v^2 / 2a at
//! the stop law's deceleration, the following gap and four of its lengths.

use narrows::helm::los::Track;
use narrows::helm::reach::STOP_DECELERATION_M_S2;
use narrows::helm::route::{RouteHelmSpec, RouteParams};
use narrows::traffic::{ENTRY_CLEARANCE_L, bench, stopped_ahead};

/// A thesis ship stopped `north_m` up the straight channel, `east_m` across it (its lane at
/// 100 m east), and whether a thesis ship entering at the channel's start in that lane at
/// 5 m/s must wait for it; with the distance it needs and its length, m.
fn held(north_m: f64, east_m: f64, stopped: bool) -> (bool, f64, f64) {
    let fairway = bench::straight(20_000.0, 12.0).unwrap();
    let ship = [([north_m, east_m], [19_500.0, east_m])];
    let mut w =
        bench::sailing_on(fairway, 1, ship.into_iter(), &[RouteHelmSpec::default()]).unwrap();
    if stopped {
        w.vessels[0].state[3] = 0.0;
    }
    let entrant = w.vessels[0].ship.clone();
    let params = RouteParams::new(
        &RouteHelmSpec::default(),
        entrant.lpp,
        entrant.beam,
        entrant.draught,
    );
    let track = Track::new(vec![[0.0, 100.0], [19_500.0, 100.0]], vec![5.0], 100.0);
    // The distance it needs, worked out from the law as documented.
    let need = 25.0 / (2.0 * STOP_DECELERATION_M_S2)
        + params.follow_gap_m
        + ENTRY_CLEARANCE_L * entrant.lpp;
    let wait = stopped_ahead(&w, &track, &entrant, &params, 5.0);
    (wait, need, entrant.lpp)
}

#[test]
fn an_entrant_waits_for_a_stopped_ship_within_its_stopping_distance_and_not_beyond() {
    let (_, need, lpp) = held(1_000.0, 100.0, true);
    // The stopped ship's stern (half its length short of its midship) inside the distance:
    // held; a length beyond it: not.
    assert!(
        held(need, 100.0, true).0,
        "stern {:.0} m in, {need:.0} m needed",
        need - 0.5 * lpp
    );
    assert!(!held(need + 1.5 * lpp, 100.0, true).0);
    // Under way there, it is the keeping of distance's, not the entry's.
    assert!(!held(need - lpp, 100.0, false).0);
    // Stopped in the other lane (200 m across), not in the way.
    assert!(!held(need - lpp, -100.0, true).0);
}
