//! The heading keeper's gains near a bank (README "Route helmsman", gains near a bank): the
//! track loop's Hurwitz ratio against the eigenvalues of its state matrix, the design's
//! limits, and a lone feeder through the bundled Kiel Canal with and without them.

use std::path::PathBuf;

use nalgebra::Matrix3;
use narrows::helm::bank_stiffness::BankStiffness;
use narrows::helm::nomoto::{Gains, MAX_KP, Nomoto, track_loop_ratio};
use narrows::scenario::Scenario;
use narrows::ship::{ModelOptions, library};
use narrows::world::EventKind;

/// The largest real part of the eigenvalues of the track loop's state matrix, written from
/// its equations rather than from the cubic: the offset y, the heading error psi and the yaw
/// rate r, with dy/dt = U psi + a y (the bank's drift), dpsi/dt = r, and Nomoto's
/// T dr/dt + r = K (delta - b y) (the bank's yaw moment as a rudder), under the line-of-sight
/// course -y / Delta and the PD keeper delta = Kp (-y / Delta - psi) - Kd r.
fn largest_real_part(model: Nomoto, g: Gains, u: f64, delta_m: f64, bank: BankStiffness) -> f64 {
    let (k, t) = (model.k_per_s, model.t_s);
    let (a, b) = (bank.drift_per_s, bank.rudder_per_m);
    let m = Matrix3::new(
        a,
        u,
        0.0,
        0.0,
        0.0,
        1.0,
        k * (-g.kp / delta_m - b) / t,
        -k * g.kp / t,
        (-1.0 - k * g.kd_s) / t,
    );
    m.complex_eigenvalues()
        .iter()
        .map(|z| z.re)
        .fold(f64::NEG_INFINITY, f64::max)
}

/// The ratio says what the eigenvalues say: above 1 every one is in the left half-plane,
/// below it one is not; checked over a grid of gains and bank stiffnesses, both signs of the
/// drift.
#[test]
fn the_hurwitz_ratio_agrees_with_the_eigenvalues_of_the_track_loop() {
    let model = Nomoto {
        k_per_s: 0.02,
        t_s: 30.0,
    };
    let (u, delta) = (4.0, 300.0);
    let mut checked = 0;
    for kp in [0.5, 2.0, 6.0] {
        for kd_s in [0.0, 20.0, 80.0] {
            for drift_per_s in [-0.002, 0.0, 0.004] {
                for rudder_per_m in [0.0, 0.005, 0.02, 0.05] {
                    let g = Gains::fixed(kp, kd_s);
                    let bank = BankStiffness {
                        drift_per_s,
                        rudder_per_m,
                    };
                    let ratio = track_loop_ratio(model, g, u, delta, bank);
                    let re = largest_real_part(model, g, u, delta, bank);
                    if (ratio - 1.0).abs() > 1e-3 {
                        assert_eq!(
                            ratio > 1.0,
                            re < 0.0,
                            "kp {kp} kd {kd_s} {bank:?}: {ratio} {re}"
                        );
                        checked += 1;
                    }
                }
            }
        }
    }
    assert!(checked > 90, "{checked}");
}

/// With no bank the design is the open-water one; with the Kiel Canal's pull on the feeder's
/// lane the open-water gains fall short of the open-water ratio and the design's gains meet
/// it (or Kp is at its cap); a stronger pull asks for gains at least as high.
#[test]
fn near_a_bank_the_heading_loop_is_made_faster_until_the_track_loop_is_as_stable_as_in_open_water()
{
    let ship = library::load("feeder").unwrap();
    let u = 8.0 * 1852.0 / 3600.0;
    let model = Nomoto::identify(&ship, ModelOptions::default(), 11.0, u).unwrap();
    let delta = 2.0 * ship.lpp;
    let open = Gains::design(model, u, delta);
    assert_eq!(
        Gains::design_near_bank(model, u, delta, BankStiffness::default()),
        open
    );
    let target = track_loop_ratio(model, open, u, delta, BankStiffness::default());
    let mut last_kp = open.kp;
    for scale in [0.5, 1.0, 2.0] {
        let bank = BankStiffness {
            drift_per_s: 0.004 * scale,
            rudder_per_m: 0.014 * scale,
        };
        assert!(track_loop_ratio(model, open, u, delta, bank) < target);
        let g = Gains::design_near_bank(model, u, delta, bank);
        assert!(
            track_loop_ratio(model, g, u, delta, bank) >= target || g.kp >= MAX_KP,
            "{g:?}"
        );
        assert!(g.kp >= last_kp && g.kd_s > open.kd_s, "{g:?} {open:?}");
        last_kp = g.kp;
    }
}

/// A lone feeder at 8 kn through the bundled Kiel Canal (90 m reaches): with the gains of
/// each reach's water it arrives with no bank contact, within a quarter of the reaches' width
/// of its lane; held to its open-water gains (given as fixed gains) it swings about its lane
/// with a growing amplitude and touches a bank.
#[test]
fn a_lone_feeder_keeps_its_lane_through_the_canal_with_the_gains_of_its_water() {
    let ship = library::load("feeder").unwrap();
    let u = 8.0 * 1852.0 / 3600.0;
    let model = Nomoto::identify(&ship, ModelOptions::default(), 11.0, u).unwrap();
    let open = Gains::design(model, u, 2.0 * ship.lpp);
    let text = |helm: String| {
        format!(
            r#"
[scenario]
name = "lone"
dt_s = 0.2
duration_s = 7000.0
[water]
fairway = "fairway.toml"
[traffic]
route_by = "time"
[traffic.helm]
{helm}
[[traffic.fleet]]
ship = "feeder"
speed_kn = 8.0
[[traffic.arrivals]]
at = "brunsbuettel"
times_s = [0.0]
to = [{{ node = "burg" }}]
"#
        )
    };
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fairways/kiel-canal");
    let run = |helm: String| {
        Scenario::parse(&text(helm), "lone.toml", &dir)
            .unwrap()
            .run_traffic()
            .unwrap()
    };
    let banks = |r: &narrows::scenario::traffic_run::TrafficRun| {
        let e = &r.traffic.world.events.events;
        e.iter()
            .filter(|e| e.kind == EventKind::BankContact)
            .count()
    };
    let near = run(String::new());
    let t = &near.traffic.transits[0];
    assert_eq!(t.status(), "arrived", "{t:?}");
    assert_eq!(banks(&near), 0);
    assert!(t.max_off_lane_of_width < 0.25, "{t:?}");
    let held = run(format!("kp = {}\nkd_s = {}", open.kp, open.kd_s));
    assert!(banks(&held) >= 1, "{:?}", held.traffic.transits[0]);
}
