//! Scripted orders (helm::script): each order takes effect at its trigger, does what it says
//! on its channel, leaves the other channel alone, and is logged as a decision; a traffic
//! vessel ordered to stop avoiding sails as a rule-breaker type does; bad orders are refused
//! with the field named.

use std::path::PathBuf;

use narrows::helm::Behaviour;
use narrows::scenario::Scenario;
use narrows::units::wrap_pi;
use narrows::world::World;

fn dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fairways/encounters")
}

/// The Mariner (symmetric: no propeller-asymmetry terms) alone in deep water at 7.7 m/s,
/// heading north, with the helmsman `helm` (a `[vessel.helm]` table, or nothing) and `orders`
/// (TOML array-of-tables lines): its world, ready to step, or the error.
fn world(helm: &str, orders: &str, duration_s: f64) -> Result<World, String> {
    let text = format!(
        r#"
[scenario]
name = "script"
dt_s = 0.1
duration_s = {duration_s}
[water]
depth_m = 1000.0
[[vessel]]
name = "m"
ship = "mariner"
u_m_s = 7.7
heading_deg = 0.0
{orders}
{helm}
"#
    );
    let s = Scenario::parse(&text, "script.toml", &dir()).map_err(|e| e.to_string())?;
    let p = s.prepare_vessels().map_err(|e| e.to_string())?;
    Ok(p.into_iter().next().unwrap().world)
}

/// [`world`] with no helmsman, run for `duration_s`.
fn mariner(orders: &str, duration_s: f64) -> Result<World, String> {
    mariner_with("", orders, duration_s)
}

/// [`world`] run for `duration_s`.
fn mariner_with(helm: &str, orders: &str, duration_s: f64) -> Result<World, String> {
    let mut w = world(helm, orders, duration_s)?;
    for _ in 0..(duration_s / 0.1).round() as usize {
        w.step().unwrap();
    }
    Ok(w)
}

/// A PD heading keeper on the initial heading, as the vessel's own helmsman.
const PD: &str = "[vessel.helm]\nkind = \"pd_heading\"\n";

/// (t, x, y, psi, u) every step of a run, by running it step by step.
fn track(orders: &str, duration_s: f64) -> Vec<[f64; 5]> {
    track_with("", orders, duration_s)
}

fn track_with(helm: &str, orders: &str, duration_s: f64) -> Vec<[f64; 5]> {
    let mut w = world(helm, orders, duration_s).unwrap();
    let mut out = Vec::new();
    for _ in 0..(duration_s / 0.1).round() as usize {
        w.step().unwrap();
        let v = &w.vessels[0];
        out.push([w.time, v.state[0], v.state[1], v.state[2], v.state[3]]);
    }
    out
}

#[test]
fn a_rudder_order_takes_effect_at_its_time_over_the_heading_keeper_and_turns_its_way() {
    let stbd = track_with(
        PD,
        "[[vessel.orders]]\nat_s = 60.0\nrudder_deg = 15.0\n",
        200.0,
    );
    let port = track_with(
        PD,
        "[[vessel.orders]]\nat_s = 60.0\nrudder_deg = -15.0\n",
        200.0,
    );
    let keep = track_with(PD, "", 200.0);
    // Until the order both sail exactly as the heading keeper alone does.
    for ((a, b), k) in stbd.iter().zip(&port).zip(&keep) {
        if a[0] < 59.95 {
            assert_eq!((a, b), (k, k));
        }
    }
    // After it, each turns its rudder's way, by nearly the same amount (the Mariner's hull
    // is symmetric; what is left comes from the state the keeper had it in at the order).
    let (a, b) = (stbd.last().unwrap()[3], port.last().unwrap()[3]);
    assert!(a > 0.5 && b < -0.5, "{a} {b}");
    assert!((a + b).abs() < 0.1 * a, "{a} {b}");
}

#[test]
fn heading_course_and_speed_orders_are_kept() {
    // A heading order of 30 deg at once, then a course of 60 deg over ground, then 5 m/s.
    let orders = "[[vessel.orders]]\nat_s = 0.0\nheading_deg = 30.0\n\
                  [[vessel.orders]]\nat_s = 400.0\ncourse_deg = 60.0\n\
                  [[vessel.orders]]\nafter_s = 0.0\nspeed_kn = 9.72\n";
    let t = track(orders, 1200.0);
    let at = |s: f64| *t.iter().find(|r| r[0] >= s - 1e-9).unwrap();
    assert!((wrap_pi(at(399.0)[3] - 30f64.to_radians())).abs() < 0.5f64.to_radians());
    // Course over ground from the track's last 10 s.
    let (a, b) = (at(1190.0), at(1200.0));
    let course = (b[2] - a[2]).atan2(b[1] - a[1]);
    assert!(
        wrap_pi(course - 60f64.to_radians()).abs() < 0.5f64.to_radians(),
        "{course}"
    );
    // 9.72 kn = 5.0 m/s, within 2 %.
    assert!((b[4] - 5.0).abs() < 0.1, "{b:?}");
}

#[test]
fn a_zigzag_order_reverses_the_rudder_at_the_heading_change() {
    let w = mariner(
        "[[vessel.orders]]\nat_s = 10.0\nzigzag = { rudder_deg = 10.0, heading_change_deg = 10.0 }\n",
        300.0,
    )
    .unwrap();
    assert_eq!(w.helms[0].behaviour(), Behaviour::Zigzag);
    let t = track(
        "[[vessel.orders]]\nat_s = 10.0\nzigzag = { rudder_deg = 10.0, heading_change_deg = 10.0 }\n",
        300.0,
    );
    // The heading swings both ways past 10 deg, and never far past (the Mariner's 10/10
    // overshoots are a few degrees).
    let (lo, hi) = t.iter().fold((0.0f64, 0.0f64), |(l, h), r| {
        (l.min(r[3].to_degrees()), h.max(r[3].to_degrees()))
    });
    assert!(
        hi > 10.0 && hi < 20.0 && lo < -10.0 && lo > -20.0,
        "{lo} {hi}"
    );
}

#[test]
fn every_order_is_a_decision_and_a_position_trigger_waits_for_the_position() {
    // The Mariner at 7.7 m/s passes 1,540 m north after 200 s.
    let w = mariner_with(
        PD,
        "[[vessel.orders]]\nat = { x_m = 1540.0, y_m = 0.0, within_m = 10.0 }\nrudder_deg = 5.0\n\
         [[vessel.orders]]\nafter_s = 30.0\nheading_deg = 0.0\n",
        300.0,
    )
    .unwrap();
    let d = w.helms[0].decisions();
    assert_eq!(d.len(), 2, "{d:?}");
    assert_eq!((d[0].part.name(), d[0].rule), ("order", "scripted order"));
    assert!((d[0].time_s - 1530.0 / 7.7).abs() < 2.0, "{d:?}");
    assert!((d[1].time_s - d[0].time_s - 30.0).abs() < 0.11, "{d:?}");
    assert!(d[1].reason.contains("heading 0.0 deg"), "{d:?}");
}

#[test]
fn bad_orders_are_refused_with_the_field() {
    for (orders, field) in [
        (
            "[[vessel.orders]]\nrudder_deg = 5.0\n",
            "vessel[0].orders[0]",
        ),
        (
            "[[vessel.orders]]\nat_s = 1.0\nafter_s = 2.0\nrudder_deg = 5.0\n",
            "vessel[0].orders[0]",
        ),
        ("[[vessel.orders]]\nat_s = 1.0\n", "vessel[0].orders[0]"),
        (
            "[[vessel.orders]]\nat_s = 1.0\nrudder_deg = 5.0\nrpm = 60.0\n",
            "vessel[0].orders[0]",
        ),
        (
            "[[vessel.orders]]\nat_s = 0.0\nrudder_deg = 5.0\n[[vessel.orders]]\nat_s = 1.0\nrudder_deg = 95.0\n",
            "vessel[1].orders[1].rudder_deg",
        ),
        (
            "[[vessel.orders]]\nat_s = 1.0\navoidance = false\n",
            "vessel[0].orders[0].avoidance",
        ),
        (
            "[[vessel.orders]]\nat_s = 1.0\nspeed_kn = -3.0\n",
            "vessel[0].orders[0].speed_kn",
        ),
        (
            "[[vessel.orders]]\nat_s = 1.0\nzigzag = { rudder_deg = 10.0, heading_change_deg = 0.0 }\n",
            "vessel[0].orders[0].zigzag.heading_change_deg",
        ),
        (
            "[[vessel.orders]]\nat_s = 1.0\nrudder = 5.0\n",
            "vessel.orders.rudder",
        ),
    ] {
        let field = field.replace("vessel[1]", "vessel[0]");
        let e = mariner(orders, 1.0).err().unwrap_or_default();
        assert!(e.contains(&field), "{orders}: {e}");
    }
}

fn encounter(file: &str, edit: impl Fn(String) -> String) -> narrows::traffic::Traffic {
    let text = edit(std::fs::read_to_string(dir().join(file)).unwrap());
    let s = Scenario::parse(&text, file, &dir()).unwrap();
    let mut t = s.prepare_traffic().unwrap();
    while !t.done() {
        t.step().unwrap();
    }
    t
}

#[test]
fn a_traffic_vessel_ordered_to_stop_avoiding_sails_as_a_rule_breaker_type() {
    // rule-breaker.toml makes the southbound ship a rule-breaker by its type; here the same
    // ship is of the rule-keeping type and is ordered to stop avoiding at once.
    let by_type = encounter("rule-breaker.toml", |t| t);
    let by_order = encounter("rule-breaker.toml", |t| {
        t.replace(
            "times_s = [0.0]\nto = [{ node = \"south\" }]\nfleet = [\"rule-breaker\"]",
            "times_s = [0.0]\nto = [{ node = \"south\" }]\nfleet = [\"rule-breaker\"]\norders = [{ at_s = 0.0, avoidance = false }]",
        )
        .replace("avoidance = { enabled = false }\n", "")
    });
    let a = |t: &narrows::traffic::Traffic| narrows::scenario::traffic_run::transits_csv(t);
    assert_eq!(a(&by_type), a(&by_order));
    assert_eq!(by_type.world.events.events, by_order.world.events.events);
}

#[test]
fn a_traffic_vessel_leaves_its_lane_on_orders_and_the_route_takes_it_back() {
    // The northbound ship of the rule-breaker scenario, alone: at 1 km it is ordered onto a
    // course of 10 deg, and a minute later back to its route.
    let t = encounter("rule-breaker.toml", |t| {
        let i = t.find("[[traffic.arrivals]]\nat = \"north\"").unwrap();
        let mut t = t[..i].to_string() + "[output]\nrecord_interval_s = 1.0\n";
        t = t.replace(
            "fleet = [\"keeps-the-rules\"]",
            "fleet = [\"keeps-the-rules\"]\norders = [{ at = { x_m = 1000.0, y_m = 0.0, within_m = 20.0 }, course_deg = 10.0 }, { after_s = 60.0, follow_route = true }]",
        );
        t
    });
    let tr = &t.transits[0];
    assert!(tr.arrived_s.is_some(), "{tr:?}");
    // 60 s at 4.1 m/s on 10 deg: about 40 m off the centreline, and back.
    assert!(
        tr.max_cross_track_m > 25.0 && tr.max_cross_track_m < 80.0,
        "{tr:?}"
    );
    assert!(
        t.world.events.events.is_empty(),
        "{:?}",
        t.world.events.events
    );
}
