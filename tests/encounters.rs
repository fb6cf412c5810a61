//! The bundled encounter scenarios (fairways/encounters/): in each, no contact and no
//! grounding, the closest pass at least the passing distance the rules aim for (3 beams,
//! centre to centre: [`narrows::helm::colreg::AvoidanceSpec::passing_distance_b`]), and the
//! rule that should fire fired. The head-on meeting with avoidance off ends in contact.

use std::collections::BTreeMap;
use std::path::PathBuf;

use narrows::fairway::dist;
use narrows::helm::Behaviour;
use narrows::helm::decision::Decision;
use narrows::scenario::Scenario;
use narrows::traffic::Traffic;
use narrows::world::EventKind;

/// The thesis ship's beam, m, and the passing distance the rules aim for (3 B).
const BEAM_M: f64 = 26.0;
const PASSING_M: f64 = 3.0 * BEAM_M;

fn dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fairways/encounters")
}

/// What a run of a bundled encounter came to.
struct Outcome {
    traffic: Traffic,
    /// The closest two ships came, centre to centre, m, and when, s.
    min_separation_m: f64,
    at_s: f64,
    /// Each vessel's decisions, by name.
    decisions: BTreeMap<String, Vec<Decision>>,
    /// Each vessel's track, by name: (t, north, east, speed).
    tracks: BTreeMap<String, Vec<[f64; 4]>>,
    /// Each vessel's helm behaviours, by name, as they came.
    behaviours: BTreeMap<String, Vec<Behaviour>>,
}

impl Outcome {
    fn count(&self, kind: EventKind) -> usize {
        let e = &self.traffic.world.events.events;
        e.iter().filter(|e| e.kind == kind).count()
    }

    /// The rules `name` decided by, in order.
    fn rules(&self, name: &str) -> Vec<&'static str> {
        self.decisions
            .get(name)
            .map_or(Vec::new(), |d| d.iter().map(|d| d.rule).collect())
    }

    fn safe(&self) {
        for k in [
            EventKind::HullContact,
            EventKind::Grounding,
            EventKind::BankContact,
        ] {
            assert_eq!(
                self.count(k),
                0,
                "{k:?}: {:?}",
                self.traffic.world.events.events
            );
        }
        assert!(
            self.min_separation_m >= PASSING_M,
            "closest pass {:.1} m at {:.0} s, under {PASSING_M} m",
            self.min_separation_m,
            self.at_s
        );
    }
}

/// Run bundled scenario `file`, its text changed by `edit`.
fn run(file: &str, edit: impl Fn(String) -> String) -> Outcome {
    let text = edit(std::fs::read_to_string(dir().join(file)).unwrap());
    run_scenario(Scenario::parse(&text, file, &dir()).unwrap())
}

/// Run a traffic scenario to its end, watching it.
fn run_scenario(s: Scenario) -> Outcome {
    let mut traffic = s.prepare_traffic().unwrap();
    let mut o = Outcome {
        traffic: traffic.clone(),
        min_separation_m: f64::INFINITY,
        at_s: 0.0,
        decisions: BTreeMap::new(),
        tracks: BTreeMap::new(),
        behaviours: BTreeMap::new(),
    };
    while !traffic.done() {
        traffic.step().unwrap();
        let w = &traffic.world;
        for (i, v) in w.vessels.iter().enumerate() {
            let p = [v.state[0], v.state[1]];
            for u in &w.vessels[i + 1..] {
                let d = dist(p, [u.state[0], u.state[1]]);
                if d < o.min_separation_m {
                    o.min_separation_m = d;
                    o.at_s = w.time;
                }
            }
            let seen = o.decisions.entry(v.name.clone()).or_default();
            seen.extend_from_slice(&w.helms[i].decisions()[seen.len()..]);
            o.tracks
                .entry(v.name.clone())
                .or_default()
                .push([w.time, p[0], p[1], v.state[3]]);
            let b = o.behaviours.entry(v.name.clone()).or_default();
            if b.last() != Some(&w.helms[i].behaviour()) {
                b.push(w.helms[i].behaviour());
            }
        }
    }
    o.traffic = traffic;
    o
}

fn no_avoidance(text: String) -> String {
    text + "\n[traffic.helm.avoidance]\nenabled = false\n"
}

#[test]
fn head_on_both_alter_to_starboard_and_pass_clear() {
    let o = run("head-on.toml", |t| t);
    o.safe();
    for name in ["thesis-0", "thesis-1"] {
        assert_eq!(o.rules(name).first(), Some(&"rule 14"), "{name}");
    }
    // Both to starboard: the northbound ship east of the centreline, the southbound west,
    // at the closest pass.
    let at = |name: &str| {
        let t = &o.tracks[name];
        *t.iter().find(|r| r[0] >= o.at_s - 1e-9).unwrap()
    };
    assert!(at("thesis-0")[2] > 0.5 * BEAM_M, "{:?}", at("thesis-0"));
    assert!(at("thesis-1")[2] < -0.5 * BEAM_M, "{:?}", at("thesis-1"));
    assert_eq!(
        o.traffic
            .transits
            .iter()
            .filter(|t| t.arrived_s.is_some())
            .count(),
        2
    );
}

/// `[traffic.incident]`: the two ships that collide head-on with avoidance off are taken out
/// of the world `clear_after_s` after they strand (`cleared`), or the run ends at the step
/// they strand (`ends_run`); by default they stay to the end.
#[test]
fn a_stranded_ship_stays_is_cleared_or_ends_the_run_by_the_incident_policy() {
    fn policy(after: &'static str) -> impl Fn(String) -> String {
        move |t: String| {
            no_avoidance(t)
                + &format!("\n[traffic.incident]\nafter = \"{after}\"\nclear_after_s = 120.0\n")
        }
    }
    let stays = run("head-on.toml", no_avoidance);
    let t = &stays.traffic;
    assert_eq!(t.world.vessels.len(), 2);
    let struck = t
        .transits
        .iter()
        .map(|r| r.stranded_s.unwrap())
        .fold(0.0, f64::max);
    assert!(t.transits.iter().all(|r| r.cleared_s.is_none()));
    assert!(t.world.time >= t.setup.duration_s - 1e-6);

    let cleared = run("head-on.toml", policy("cleared"));
    let t = &cleared.traffic;
    assert!(t.world.vessels.is_empty());
    for r in &t.transits {
        assert_eq!(r.status(), "stranded");
        let (s, c) = (r.stranded_s.unwrap(), r.cleared_s.unwrap());
        assert!((c - s - 120.0).abs() < 0.1 + 1e-9, "{s} {c}");
    }

    let ends = run("head-on.toml", policy("ends_run"));
    let t = &ends.traffic;
    let first = t
        .transits
        .iter()
        .filter_map(|r| r.stranded_s)
        .fold(f64::INFINITY, f64::min);
    assert_eq!(t.ended_by_incident_s(), Some(first));
    assert!((t.world.time - first).abs() < 1e-9);
    assert!(first <= struck && first < t.setup.duration_s);
}

#[test]
fn head_on_with_avoidance_off_ends_in_contact() {
    let o = run("head-on.toml", no_avoidance);
    assert!(o.count(EventKind::HullContact) >= 1);
    assert!(o.decisions.values().all(Vec::is_empty));
}

#[test]
fn the_rule_breaker_holds_on_and_the_other_makes_up_for_it() {
    let o = run("rule-breaker.toml", |t| t);
    o.safe();
    assert_eq!(o.rules("keeps-the-rules-0").first(), Some(&"rule 14"));
    assert!(o.rules("rule-breaker-1").is_empty());
    // The rule-breaker keeps the centreline (its lane) within a few metres throughout.
    let off = o.tracks["rule-breaker-1"]
        .iter()
        .map(|r| r[2].abs())
        .fold(0.0, f64::max);
    assert!(off < 0.25 * BEAM_M, "{off}");
}

#[test]
fn crossing_at_the_junction_the_give_way_ship_gives_way_and_the_other_stands_on() {
    let o = run("crossing.toml", |t| t);
    o.safe();
    // thesis-0 is eastbound (from the west), thesis-1 northbound, on its starboard side.
    assert_eq!(o.rules("thesis-0").first(), Some(&"rule 15"));
    assert_eq!(o.rules("thesis-1").first(), Some(&"rule 17"));
    // The give-way ship slowed; the stand-on ship held its speed (8 kn = 4.12 m/s).
    let slowest = |n: &str| {
        o.tracks[n]
            .iter()
            .map(|r| r[3])
            .fold(f64::INFINITY, f64::min)
    };
    assert!(slowest("thesis-0") < 0.8 * 4.12, "{}", slowest("thesis-0"));
    assert!(slowest("thesis-1") > 0.95 * 4.12, "{}", slowest("thesis-1"));
}

#[test]
fn crossing_with_avoidance_off_ends_in_contact() {
    let o = run("crossing.toml", no_avoidance);
    assert!(o.count(EventKind::HullContact) >= 1);
}

/// With the junction cleared one movement at a time (the default), the same crossing with
/// collision avoidance off is kept apart by the clearance alone: the eastbound ship asked
/// first (it entered 48.5 s before the other), so the northbound ship, whose path through
/// the junction crosses its own, waits before the junction and goes on once it is clear.
#[test]
fn at_a_cleared_junction_the_ship_that_asked_second_waits_for_the_other() {
    let cleared = |t: String| {
        no_avoidance(t.replace("junction_clearance = false", "junction_clearance = true"))
    };
    let o = run("crossing.toml", cleared);
    assert_eq!(o.count(EventKind::HullContact), 0);
    assert!(o.min_separation_m > 200.0, "{}", o.min_separation_m);
    // Told to wait, then to go on; the other ship decided nothing.
    assert_eq!(
        o.rules("thesis-1"),
        vec!["junction clearance", "junction clearance"]
    );
    assert!(o.rules("thesis-0").is_empty(), "{:?}", o.rules("thesis-0"));
}
#[test]
fn the_overtaker_holds_back_in_the_narrow_reach_and_passes_where_it_widens() {
    let o = run("overtaking.toml", |t| t);
    o.safe();
    let rules = o.rules("fast-1");
    let hold = rules.iter().position(|r| *r == "rule 9(e)");
    let pass = rules.iter().position(|r| *r == "rule 13, 34(c)(i)");
    assert!(
        matches!((hold, pass), (Some(h), Some(p)) if h < p),
        "{rules:?}"
    );
    // It agrees only where the reach has room: the decision is taken with the fast ship north
    // of the narrow reach's first 2.5 km (its bow reaching the widening at 3 km), and it ends
    // ahead of the slow ship.
    let agreed = o.decisions["fast-1"]
        .iter()
        .find(|d| d.rule == "rule 13, 34(c)(i)")
        .unwrap()
        .time_s;
    let at = o.tracks["fast-1"]
        .iter()
        .find(|r| r[0] >= agreed - 1e-9)
        .unwrap();
    assert!(at[1] > 2820.0, "agreed at {at:?}");
    // The slow ship answers (rule 34(c)(ii)) and holds its lane (rule 9(e)(i)) once the fast one
    // has agreed and is passing, not before.
    let answered = o.decisions["slow-0"]
        .iter()
        .find(|d| d.rule == "rule 9(e)(i), 34(c)(ii)")
        .map(|d| d.time_s);
    assert!(
        answered.is_some_and(|t| t > agreed),
        "{answered:?} {agreed}"
    );
    let (fast, slow) = (
        o.tracks["fast-1"].last().unwrap(),
        o.tracks["slow-0"].last().unwrap(),
    );
    assert!(
        o.traffic.transits[1].arrived_s.is_some() || fast[1] > slow[1],
        "{fast:?} {slow:?}"
    );
    // Until it agreed it stayed behind the slow ship: its midship never level with the other's.
    let behind = o.tracks["fast-1"]
        .iter()
        .filter(|r| r[0] < agreed)
        .all(|r| {
            let s = o.tracks["slow-0"]
                .iter()
                .find(|q| q[0] >= r[0] - 1e-9)
                .unwrap();
            s[1] - r[1] > 120.0
        });
    assert!(behind);
}

#[test]
fn at_the_passing_place_the_ship_waits_for_the_reach_to_clear() {
    let o = run("passing-place.toml", |t| t);
    o.safe();
    // The eastbound ship is told to wait for the westbound one (world id 0), and goes on
    // only after it.
    let d = &o.decisions["eastbound-1"];
    let wait = d
        .iter()
        .find(|d| d.rule == "meeting rule: alternating reach")
        .unwrap();
    assert_eq!((wait.part.name(), wait.counterpart), ("waiting", Some(0)));
    let go = d.iter().find(|d| d.part.name() == "proceeding").unwrap();
    // The westbound ship is out of the reach (its midship west of the siding's east end, at
    // 2,500 m east) when the eastbound one goes on, and the eastbound one stopped in the
    // siding, short of the reach, until then.
    let west = o.tracks["westbound-0"]
        .iter()
        .find(|r| r[0] >= go.time_s - 1e-9)
        .unwrap();
    assert!(west[2] < 2500.0, "{west:?}");
    let before: Vec<_> = o.tracks["eastbound-1"]
        .iter()
        .filter(|r| r[0] <= go.time_s)
        .collect();
    assert!(
        before.iter().all(|r| r[2] < 2500.0 - 120.0),
        "{:?}",
        before.last()
    );
    // Stopped: under half a knot (0.25 m/s) for a minute or more.
    let stopped = before.iter().filter(|r| r[3].abs() < 0.25).count();
    assert!(stopped as f64 * 0.1 >= 60.0, "{stopped}");
    // Stopped and waiting, it holds its station: it does not creep (the world keeps a ship
    // its helmsman holds where it is; integrated at a standstill, its rudder useless, it
    // crept sideways).
    let held: Vec<_> = before.iter().filter(|r| r[3] == 0.0).collect();
    assert!(held.len() as f64 * 0.1 >= 60.0, "{}", held.len());
    for r in &held {
        let d = (r[1] - held[0][1]).hypot(r[2] - held[0][2]);
        assert!(d < 1e-9, "{r:?} against {:?}", held[0]);
    }
    // Both reach their ends.
    assert!(o.traffic.transits.iter().all(|t| t.arrived_s.is_some()));
}

/// The passing-place scenario with its reach two-way under a sum-of-beams limit of `limit_m`
/// instead of alternating (its lanes 15 m either side of the centreline, not the default
/// 25 m, for 26 m beams in 100 m), from a copy in a directory of its own.
fn beam_limited(limit_m: f64) -> Outcome {
    let tmp = std::env::temp_dir().join(format!("narrows-beams-{}-{limit_m}", std::process::id()));
    std::fs::create_dir_all(&tmp).unwrap();
    let fairway = std::fs::read_to_string(dir().join("siding.toml"))
        .unwrap()
        .replace(
            "traffic = \"alternating\"",
            &format!("max_beam_sum_m = {limit_m:.1}\nlane_offset_m = 15.0"),
        );
    std::fs::write(tmp.join("siding.toml"), fairway).unwrap();
    let text = std::fs::read_to_string(dir().join("passing-place.toml")).unwrap();
    let s = Scenario::parse(&text, "passing-place.toml", &tmp).unwrap();
    let o = run_scenario(s);
    std::fs::remove_dir_all(&tmp).unwrap();
    o
}

#[test]
fn the_sum_of_beams_limit_makes_two_ships_too_wide_to_meet_wait_and_lets_narrower_ones_meet() {
    // Two thesis ships, 26 m each: 52 m of beams.
    let wide = beam_limited(50.0);
    wide.safe();
    let d = &wide.decisions["eastbound-1"];
    let wait = d.iter().find(|d| d.part.name() == "waiting").unwrap();
    assert_eq!(
        (wait.rule, wait.counterpart),
        ("meeting rule: sum of beams", Some(0))
    );
    let room = beam_limited(60.0);
    assert!(
        room.decisions
            .values()
            .flatten()
            .all(|d| d.part.name() != "waiting"),
        "{:?}",
        room.decisions
    );
}

#[test]
fn in_a_crowd_the_speed_is_held_down_and_not_otherwise() {
    // A convoy of three thesis ships from the south of the two-way channel, each two
    // minutes after the one before (about 500 m apart), and one from the north: where the
    // southbound ship meets the convoy, the convoy's middle ship has three ships within 5 L
    // and slows for the crowd, toward 0.75 of its 8 kn, for as long as it lasts. With
    // crowd_vessels = 0 it keeps 8 kn.
    let convoy = |t: String| {
        t.replace(
            "at = \"south\"\ntimes_s = [0.0]",
            "at = \"south\"\ntimes_s = [0.0, 120.0, 240.0]",
        )
        .replace("duration_s = 1600.0", "duration_s = 900.0")
    };
    let slowest = |o: &Outcome, n: &str| {
        o.tracks[n]
            .iter()
            .map(|r| r[3])
            .fold(f64::INFINITY, f64::min)
    };
    let crowd = run("head-on.toml", |t| {
        convoy(t) + "\n[traffic.helm.avoidance]\ncrowd_range_l = 5.0\n"
    });
    crowd.safe();
    let middle = crowd
        .tracks
        .keys()
        .find(|n| {
            let t = crowd
                .traffic
                .transits
                .iter()
                .find(|t| &t.vessel == *n)
                .unwrap();
            t.from == "south" && t.due_s == 120.0
        })
        .unwrap()
        .clone();
    assert!(
        crowd.behaviours[&middle].contains(&Behaviour::SafeSpeed),
        "{:?}",
        crowd.behaviours
    );
    assert!(
        slowest(&crowd, &middle) < 0.96 * 4.116,
        "{}",
        slowest(&crowd, &middle)
    );
    let free = run("head-on.toml", |t| {
        convoy(t) + "\n[traffic.helm.avoidance]\ncrowd_range_l = 5.0\ncrowd_vessels = 0\n"
    });
    assert!(!free.behaviours[&middle].contains(&Behaviour::SafeSpeed));
    assert!(
        slowest(&free, &middle) > 0.98 * 4.116,
        "{}",
        slowest(&free, &middle)
    );
}

#[test]
fn a_ship_due_inside_a_taken_alternating_reach_waits_to_enter() {
    // The westbound ship is due at the reach's east end at 600 s, when the eastbound one is
    // in the reach (it enters it at about 610 s and needs 12 minutes to the end): it enters
    // only once the eastbound ship has left, and they never meet in the reach.
    let o = run("passing-place.toml", |t| {
        t.replacen(
            "times_s = [0.0]\nto = [{ node = \"west\" }]",
            "times_s = [600.0]\nto = [{ node = \"west\" }]",
            1,
        )
    });
    o.safe();
    let (west, east) = (
        o.traffic
            .transits
            .iter()
            .find(|t| t.from == "east")
            .unwrap(),
        o.traffic
            .transits
            .iter()
            .find(|t| t.from == "west")
            .unwrap(),
    );
    let entered = west.entered_s.unwrap();
    assert!(entered > 700.0, "{west:?}");
    let name = &east.vessel;
    // The eastbound ship's midship is out of the reach (past the east end at 5.5 km, less
    // half a length) when the westbound one enters.
    let at = o.tracks[name].iter().find(|r| r[0] >= entered - 1e-9);
    assert!(at.is_none_or(|r| r[2] > 5500.0 - 120.0), "{at:?}");
    assert!(
        o.decisions[&west.vessel]
            .iter()
            .all(|d| d.part.name() != "waiting")
    );
}

#[test]
fn waiting_going_on_and_scripted_orders_are_events_of_the_run_log() {
    use narrows::record::mcap::inspect::inspect;
    use narrows::scenario::traffic_run::RunLog;
    let dir_out = tempfile::tempdir().unwrap();
    let path = dir_out.path().join("passing-place.mcap");
    let text = std::fs::read_to_string(dir().join("passing-place.toml"))
        .unwrap()
        .replacen(
            "fleet = [\"westbound\"]",
            "fleet = [\"westbound\"]\norders = [{ at_s = 1.0, speed_kn = 6.0 }]",
            1,
        );
    let s = Scenario::parse(&text, "passing-place.toml", &dir()).unwrap();
    let log = RunLog {
        path: path.clone(),
        hz: 2.0,
    };
    s.run_traffic_logged(Some(&log), &std::sync::atomic::AtomicBool::new(false))
        .unwrap();
    let i = inspect(&std::fs::read(&path).unwrap());
    let texts = i.event_texts("decision:");
    for head in [
        "decision: westbound-0 order (scripted order) with none: order 1: speed 6.0 kn",
        "decision: eastbound-1 waiting (meeting rule: alternating reach) with westbound-0: leg reach taken",
        "decision: eastbound-1 proceeding (meeting rule: alternating reach) with none: leg reach clear",
    ] {
        assert!(
            texts.iter().any(|t| t.starts_with(head)),
            "{head} in {texts:?}"
        );
    }
}
