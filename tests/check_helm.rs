//! The check helm (`[traffic.helm] check_helm`): a ship in its lane 100 m off a bank's toe
//! holds the lane with no standing error, where the heading keeper about its entry neutral
//! angle holds it metres off; and in deep water far from any bank the check helm changes
//! nothing that matters.

use narrows::helm::route::RouteHelmSpec;
use narrows::traffic::bench;

/// The thesis ship alone northbound in its lane (100 m east of the centreline of the 400 m
/// channel, 100 m from the east bank's toe) in `depth_m` of water: its mean and largest
/// cross-track error over the last `tail_s` of `steps` steps, m.
fn lane_error(check_helm: bool, depth_m: f64, steps: usize, tail_s: f64) -> (f64, f64) {
    let fairway = bench::straight(8_000.0, depth_m).unwrap();
    let ship = [([500.0, 100.0], [7_500.0, 100.0])];
    let helm = RouteHelmSpec {
        check_helm,
        ..RouteHelmSpec::default()
    };
    let mut w = bench::sailing_on(fairway, 1, ship.into_iter(), &[helm]).unwrap();
    let (mut sum, mut n, mut most) = (0.0, 0, 0.0_f64);
    for k in 0..steps {
        w.step().unwrap();
        if (steps - k) as f64 * w.dt <= tail_s {
            let e = w.vessels[0].state[1] - 100.0;
            sum += e;
            n += 1;
            most = most.max(e.abs());
        }
    }
    (sum / n as f64, most)
}

#[test]
fn with_the_check_helm_a_ship_near_a_bank_holds_its_lane_without_a_standing_error() {
    let (off, off_most) = lane_error(false, 12.0, 8_000, 200.0);
    let (on, on_most) = lane_error(true, 12.0, 8_000, 200.0);
    // Without it, the bank's pull and the bow's push away from it leave the ship off its
    // lane by a steady error; with it, a tenth of that at most.
    assert!(off.abs() > 1.0, "{off:.2} m without the check helm");
    assert!(
        on.abs() < 0.1 * off.abs() && on_most < off_most,
        "{on:.2} m (most {on_most:.2}) with, {off:.2} m (most {off_most:.2}) without"
    );
}

#[test]
fn in_deep_open_water_the_check_helm_changes_little() {
    // 100 m deep: the bank's forces are a small fraction of those in 12 m.
    let (off, _) = lane_error(false, 100.0, 8_000, 200.0);
    let (on, _) = lane_error(true, 100.0, 8_000, 200.0);
    assert!(
        on.abs() < 0.5 && off.abs() < 1.0,
        "{on:.2} with, {off:.2} without"
    );
}
