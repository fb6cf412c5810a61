//! `narrows check-fairway`: the PIANC WG121 (2014) concept-design width and depth check,
//! against examples worked by hand from the published rules (as the tables file gives them:
//! README "Harbour throughput and risk studies" and the commonly reproduced Tables 3.5-3.8), and its bad inputs (exit
//! code 2, the file and the field, nothing printed).

mod common;

use std::path::{Path, PathBuf};

use common::{narrows, stderr, stdout};
use serde_json::Value;

/// A fairway of one leg, `a` to `b` 2 km apart, with the leg's other keys as given.
fn fairway(dir: &Path, leg: &str) -> PathBuf {
    let p = dir.join("fairway.toml");
    let text = format!(
        "[fairway]\nname = \"test\"\n\n\
         [[node]]\nid = \"a\"\nkind = \"entrance\"\nx_m = 0.0\ny_m = 0.0\n\n\
         [[node]]\nid = \"b\"\nkind = \"berth\"\nx_m = 2000.0\ny_m = 0.0\n\n\
         [[leg]]\nid = \"leg\"\nfrom = \"a\"\nto = \"b\"\n{leg}\n"
    );
    std::fs::write(&p, text).unwrap();
    p
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// `check-fairway --json` of a one-leg fairway and a fleet; the first class on the leg.
fn check(leg: &str, fleet: &str) -> Value {
    let dir = tempfile::tempdir().unwrap();
    let f = fairway(dir.path(), leg);
    let fl = write(dir.path(), "fleet.toml", fleet);
    let o = narrows(
        &[
            "check-fairway",
            f.to_str().unwrap(),
            "--fleet",
            fl.to_str().unwrap(),
            "--json",
        ],
        dir.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let j: Value = serde_json::from_str(&stdout(&o)).unwrap();
    j["legs"][0]["classes"][0].clone()
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * b.abs().max(1e-12)
}

/// Each component's (multiple of B, metres) in order: W_BM, the nine Wi.
fn lane(c: &Value) -> Vec<(String, f64, f64)> {
    c["width"]["lane"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| {
            (
                x["name"].as_str().unwrap().to_string(),
                x["multiple_of_beam"].as_f64().unwrap(),
                x["width_m"].as_f64().unwrap(),
            )
        })
        .collect()
}

fn assert_component(c: &Value, key: &str, b: f64, m: f64) {
    let x = &c["width"][key];
    let (gb, gm) = (
        x["multiple_of_beam"].as_f64().unwrap(),
        x["width_m"].as_f64().unwrap(),
    );
    assert!(
        close(gb, b) && close(gm, m),
        "{key}: {gb} B {gm} m, want {b} B {m} m"
    );
}

const ONE_WAY_LEG: &str = "bottom_width_m = 150.0\ndepth_m = 10.44\n\
    bank_left = { kind = \"quay\" }\nbank_right = { kind = \"sloped\", slope = 3.0 }\n\
    traffic = \"one_way\"";

const ONE_WAY_FLEET: &str = "[[class]]\nname = \"feeder\"\nship = \"thesis\"\nspeed_kn = 10.0\n\
    manoeuvrability = \"moderate\"\ncargo_hazard = \"low\"\n\n\
    [conditions]\ncross_wind_kn = 20.0\ncross_current_kn = 0.3\nlongitudinal_current_kn = 1.0\n\
    aids = \"good\"\nbottom = \"smooth_soft\"\nexposure = \"outer\"\ntraffic_density = \"light\"\n\
    waves = \"sheltered\"\nnet_ukc_m = 0.5\n";

/// Hand-worked one-way example. Ship: bundled `thesis`, B = 26 m, T = 8.7 m, moderate
/// manoeuvrability, low cargo hazard, 10 kn (moderate speed: 8 <= V <= 12). Leg: one_way,
/// bottom width 150 m, depth 10.44 m (h/T = 1.2), a quay to the left and a 1:3 slope to the
/// right. Conditions: outer channel, cross wind 20 kn, cross current 0.3 kn, longitudinal
/// current 1.0 kn, good aids, smooth and soft bottom.
///
/// - W_BM, moderate manoeuvrability, 1.5 B = 39.0 m
/// - vessel speed, moderate: 0
/// - cross wind 20 kn is moderate (15-33 kn), moderate speed: 0.4 B = 10.4 m
/// - cross current 0.3 kn is low (0.2-0.5 kn), moderate speed, outer: 0.25 B = 6.5 m
/// - longitudinal current 1.0 kn is low (< 1.5 kn): 0
/// - aids good: 0.2 B = 5.2 m
/// - bottom smooth and soft, h = 1.2 T < 1.5 T: 0.1 B = 2.6 m
/// - depth of waterway, outer, h = 1.2 T < 1.25 T: 0.2 B = 5.2 m
/// - cargo hazard low: 0
/// - lane W_BM + sum(Wi) = 1.5 + 0.4 + 0.25 + 0.2 + 0.1 + 0.2 = 2.65 B = 68.9 m
/// - W_BR, quay = steep and hard, moderate speed: 1.0 B = 26.0 m
/// - W_BG, slope 1:3 = sloping channel edge, moderate speed: 0.5 B = 13.0 m
/// - W = 2.65 + 1.0 + 0.5 = 4.15 B = 107.9 m; bottom 150 m: width OK, 42.1 m to spare.
#[test]
fn reproduces_a_hand_worked_one_way_channel() {
    let c = check(ONE_WAY_LEG, ONE_WAY_FLEET);
    let want = [
        ("basic manoeuvring lane", 1.5, 39.0),
        ("vessel speed", 0.0, 0.0),
        ("prevailing cross wind", 0.4, 10.4),
        ("prevailing cross current", 0.25, 6.5),
        ("prevailing longitudinal current", 0.0, 0.0),
        ("aids to navigation", 0.2, 5.2),
        ("bottom surface", 0.1, 2.6),
        ("depth of waterway", 0.2, 5.2),
        ("cargo hazard", 0.0, 0.0),
    ];
    let got = lane(&c);
    assert_eq!(got.len(), want.len());
    for ((name, b, m), (wn, wb, wm)) in got.iter().zip(want) {
        assert_eq!(name, wn);
        assert!(
            close(*b, wb) && close(*m, wm),
            "{name}: {b} B {m} m, want {wb} B {wm} m"
        );
    }
    let w = &c["width"];
    assert_eq!(w["two_way"], false);
    assert_eq!(w["speed_class"], "moderate");
    assert!(close(w["lane_multiple_of_beam"].as_f64().unwrap(), 2.65));
    assert!(close(w["lane_m"].as_f64().unwrap(), 68.9));
    assert!(w["passing"].is_null());
    assert_component(&c, "bank_left", 1.0, 26.0);
    assert_component(&c, "bank_right", 0.5, 13.0);
    assert!(
        w["bank_left"]["condition"]
            .as_str()
            .unwrap()
            .contains("steep and hard")
    );
    assert!(
        w["bank_right"]["condition"]
            .as_str()
            .unwrap()
            .contains("sloping channel edge")
    );
    assert!(close(
        w["required_multiple_of_beam"].as_f64().unwrap(),
        4.15
    ));
    assert!(close(w["required_m"].as_f64().unwrap(), 107.9));
    assert!(close(w["margin_m"].as_f64().unwrap(), 42.1));
    assert_eq!(w["ok"], true);
    assert_eq!(w["verdict"], "width OK (42.10 m to spare)");
    // Depth: T + the largest of the formulas + 0.5 m; Fnh = 10 kn / sqrt(g 10.44 m) = 0.508.
    let d = &c["depth"];
    let squats: Vec<f64> = d["squat"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["max_m"].as_f64().unwrap())
        .collect();
    assert_eq!(squats.len(), 9);
    let top = squats.iter().cloned().fold(f64::MIN, f64::max);
    assert!(close(d["max_squat_m"].as_f64().unwrap(), top));
    assert!(close(d["required_m"].as_f64().unwrap(), 8.7 + top + 0.5));
    assert_eq!(d["ok"], Value::Bool(10.44 >= 8.7 + top + 0.5));
    let fnh = 10.0 * 1852.0 / 3600.0 / (9.81_f64 * 10.44).sqrt();
    assert!(
        (d["fnh"].as_f64().unwrap() - fnh).abs() < 2e-3,
        "{}",
        d["fnh"]
    );
    assert_eq!(d["fnh_warning"], false);
    assert!(close(d["h_over_t"].as_f64().unwrap(), 1.2));
    assert_eq!(d["guidance_ok"], true); // sheltered: h/T >= 1.10
}

const TWO_WAY_LEG: &str = "bottom_width_m = 250.0\ndepth_m = 14.0\n\
    bank_left = { kind = \"sloped\", slope = 12.0 }\nbank_right = { kind = \"sloped\", slope = 12.0 }\n\
    speed_limit_kn = 14.0\ntraffic = \"two_way\"";

const TWO_WAY_FLEET: &str = "[[class]]\nname = \"tanker\"\nship = \"thesis\"\nspeed_kn = 14.0\n\
    manoeuvrability = \"poor\"\ncargo_hazard = \"high\"\n\n\
    [conditions]\ncross_wind_kn = 10.0\ncross_current_kn = 1.0\nlongitudinal_current_kn = 2.0\n\
    aids = \"moderate_infrequent\"\nbottom = \"rough_hard\"\nexposure = \"outer\"\n\
    traffic_density = \"heavy\"\nwaves = \"up_to_1m\"\n";

/// Hand-worked two-way example. Ship: bundled `thesis`, B = 26 m, T = 8.7 m, poor
/// manoeuvrability, high cargo hazard, 14 kn (fast: above 12 kn; the leg's limit is 14 kn).
/// Leg: two_way, bottom width 250 m, depth 14 m (h/T = 1.609), gentle 1:12 slopes both sides.
/// Conditions: outer channel, cross wind 10 kn, cross current 1.0 kn, longitudinal current
/// 2.0 kn, moderate aids with infrequent poor visibility, rough and hard bottom, heavy traffic.
///
/// - W_BM, poor manoeuvrability, 1.8 B = 46.8 m
/// - vessel speed, fast: 0.1 B = 2.6 m
/// - cross wind 10 kn is mild (< 15 kn), fast: 0.1 B = 2.6 m
/// - cross current 1.0 kn is moderate (0.5-1.5 kn), fast, outer: 0.5 B = 13.0 m
/// - longitudinal current 2.0 kn is moderate (1.5-3 kn), fast: 0
/// - aids moderate, infrequent poor visibility: 0.4 B = 10.4 m
/// - bottom rough and hard, but h = 1.609 T >= 1.5 T: 0
/// - depth of waterway, h >= 1.5 T: 0
/// - cargo hazard high: 1.0 B = 26.0 m
/// - lane = 1.8 + 0.1 + 0.1 + 0.5 + 0.4 + 1.0 = 3.9 B = 101.4 m
/// - W_P, fast 2.0 B + heavy traffic 0.5 B = 2.5 B = 65.0 m
/// - W_BR = W_BG, gentle slope (1:10 or gentler), fast: 0.2 B = 5.2 m each
/// - W = 2 x 3.9 + 2.5 + 0.2 + 0.2 = 10.7 B = 278.2 m; bottom 250 m: too narrow by 28.2 m.
#[test]
fn reproduces_a_hand_worked_two_way_channel() {
    let c = check(TWO_WAY_LEG, TWO_WAY_FLEET);
    let want = [
        ("basic manoeuvring lane", 1.8, 46.8),
        ("vessel speed", 0.1, 2.6),
        ("prevailing cross wind", 0.1, 2.6),
        ("prevailing cross current", 0.5, 13.0),
        ("prevailing longitudinal current", 0.0, 0.0),
        ("aids to navigation", 0.4, 10.4),
        ("bottom surface", 0.0, 0.0),
        ("depth of waterway", 0.0, 0.0),
        ("cargo hazard", 1.0, 26.0),
    ];
    let got = lane(&c);
    for ((name, b, m), (wn, wb, wm)) in got.iter().zip(want) {
        assert_eq!(name, wn);
        assert!(
            close(*b, wb) && close(*m, wm),
            "{name}: {b} B {m} m, want {wb} B {wm} m"
        );
    }
    let w = &c["width"];
    assert_eq!(w["two_way"], true);
    assert_eq!(w["speed_class"], "fast");
    assert!(close(w["lane_multiple_of_beam"].as_f64().unwrap(), 3.9));
    assert!(close(w["lane_m"].as_f64().unwrap(), 101.4));
    assert_component(&c, "passing", 2.5, 65.0);
    assert_component(&c, "bank_left", 0.2, 5.2);
    assert_component(&c, "bank_right", 0.2, 5.2);
    assert!(
        w["bank_left"]["condition"]
            .as_str()
            .unwrap()
            .contains("gentle")
    );
    assert!(close(
        w["required_multiple_of_beam"].as_f64().unwrap(),
        10.7
    ));
    assert!(close(w["required_m"].as_f64().unwrap(), 278.2));
    assert!(close(w["margin_m"].as_f64().unwrap(), -28.2));
    assert_eq!(w["ok"], false);
    assert_eq!(w["verdict"], "too narrow by 28.20 m");
    // Deep enough for no depth additions; h/T 1.609 >= 1.3 (waves up to 1 m); Fnh =
    // 14 kn / sqrt(g 14 m) = 0.615 < 0.7.
    let d = &c["depth"];
    assert_eq!(d["guidance_h_over_t"].as_f64().unwrap(), 1.3);
    assert_eq!(d["guidance_ok"], true);
    assert!((d["fnh"].as_f64().unwrap() - 0.6146).abs() < 1e-3);
    assert_eq!(d["fnh_warning"], false);
}

/// The two-way width is 2 x the one-way lane + W_P + the same bank clearances: the one-way
/// example's ship and conditions on the same leg made two-way.
#[test]
fn two_way_is_twice_the_one_way_lane_plus_the_passing_distance() {
    let one = check(ONE_WAY_LEG, ONE_WAY_FLEET);
    let two = check(&ONE_WAY_LEG.replace("one_way", "two_way"), ONE_WAY_FLEET);
    let f = |c: &Value, k: &str| c["width"][k].as_f64().unwrap();
    let banks = |c: &Value| {
        c["width"]["bank_left"]["width_m"].as_f64().unwrap()
            + c["width"]["bank_right"]["width_m"].as_f64().unwrap()
    };
    let p = two["width"]["passing"]["width_m"].as_f64().unwrap();
    // Moderate speed, outer channel, light traffic: W_P = 1.6 B = 41.6 m.
    assert!(close(p, 41.6));
    assert!(close(f(&two, "lane_m"), f(&one, "lane_m")));
    assert!(close(
        f(&two, "required_m"),
        2.0 * f(&one, "lane_m") + p + banks(&one)
    ));
    // 2 x 68.9 + 41.6 + 26 + 13 = 218.4 m: too narrow for 150 m.
    assert!(close(f(&two, "required_m"), 218.4));
    assert_eq!(two["width"]["ok"], false);
    // Alternating legs and legs too narrow by their beam-sum rule for two of the class are
    // checked as one-way.
    let alt = check(
        &ONE_WAY_LEG.replace("one_way", "alternating"),
        ONE_WAY_FLEET,
    );
    assert_eq!(alt["width"]["two_way"], false);
    let beams = ONE_WAY_LEG.replace("\"one_way\"", "\"two_way\"\nmax_beam_sum_m = 50.0");
    let rule = check(&beams, ONE_WAY_FLEET);
    assert_eq!(rule["width"]["two_way"], false);
    assert!(close(rule["width"]["required_m"].as_f64().unwrap(), 107.9));
}

/// Fast is above 12 kn: 12 kn is moderate; 8 kn is moderate, below it slow; below 5 kn slow
/// with a note. The class's speed is held to the leg's limit.
#[test]
fn speed_classes_at_their_boundaries() {
    let at = |kn: f64, limit: &str| {
        let leg = format!("{ONE_WAY_LEG}\n{limit}");
        let fleet = ONE_WAY_FLEET.replace("speed_kn = 10.0", &format!("speed_kn = {kn:?}"));
        check(&leg, &fleet)
    };
    assert_eq!(at(12.0, "")["width"]["speed_class"], "moderate");
    assert_eq!(at(12.01, "")["width"]["speed_class"], "fast");
    assert_eq!(at(8.0, "")["width"]["speed_class"], "moderate");
    assert_eq!(at(7.99, "")["width"]["speed_class"], "slow");
    let slow = at(4.0, "");
    assert_eq!(slow["width"]["speed_class"], "slow");
    assert!(
        slow["width"]["notes"][0]
            .as_str()
            .unwrap()
            .contains("taken as slow")
    );
    let held = at(15.0, "speed_limit_kn = 12.0");
    assert_eq!(held["speed_kn"].as_f64().unwrap(), 12.0);
    assert_eq!(held["width"]["speed_class"], "moderate");
}

/// Deep water adds nothing for the bottom or the depth; open banks have no clearance; a leg
/// shallower than draught + squat + allowance is too shallow; fast in shallow water warns.
#[test]
fn depth_additions_open_banks_and_the_depth_verdict() {
    let deep = ONE_WAY_LEG
        .replace("depth_m = 10.44", "depth_m = 30.0")
        .replace("{ kind = \"quay\" }", "{ kind = \"open\" }");
    let c = check(&deep, ONE_WAY_FLEET);
    let l = lane(&c);
    assert_eq!((l[6].1, l[7].1), (0.0, 0.0), "{l:?}");
    assert_component(&c, "bank_left", 0.0, 0.0);
    assert!(
        c["width"]["notes"][0]
            .as_str()
            .unwrap()
            .contains("no bank clearance")
    );
    assert_eq!(c["depth"]["ok"], true);
    let shallow = ONE_WAY_LEG.replace("depth_m = 10.44", "depth_m = 9.2");
    let fleet = ONE_WAY_FLEET.replace("speed_kn = 10.0", "speed_kn = 14.0");
    let c = check(&shallow, &fleet);
    let d = &c["depth"];
    assert_eq!(d["ok"], false);
    assert!(d["verdict"].as_str().unwrap().starts_with("too shallow by"));
    // 14 kn = 7.20 m/s over sqrt(9.81 x 9.2) = 9.50 m/s: Fnh 0.758.
    assert_eq!(d["fnh_warning"], true);
    // The inner channel's depth-of-waterway row: h/T = 9.2 / 8.7 = 1.057 < 1.15: 0.4 B.
    let inner = check(&shallow, &fleet.replace("\"outer\"", "\"inner\""));
    assert!(close(lane(&inner)[7].1, 0.4));
}

#[test]
fn prints_the_components_and_verdicts() {
    let dir = tempfile::tempdir().unwrap();
    let f = fairway(dir.path(), TWO_WAY_LEG);
    let fl = write(dir.path(), "fleet.toml", TWO_WAY_FLEET);
    let o = narrows(
        &[
            "check-fairway",
            f.to_str().unwrap(),
            "--fleet",
            fl.to_str().unwrap(),
        ],
        dir.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    for s in [
        "W_BM  basic manoeuvring lane",
        "1.80 B    46.80 m",
        "W_P   passing distance",
        "W_BR  bank clearance, left",
        "278.20 m",
        "too narrow by 28.20 m",
        "confirm",
        "largest squat",
        "Fnh 0.61",
    ] {
        assert!(out.contains(s), "{s}: {out}");
    }
    // The bundled harbour and Kiel Canal fleets run.
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fairways");
    for (fw, fleet) in [
        ("harbour/fairway.geojson", "harbour/fleet.toml"),
        ("kiel-canal/fairway.toml", "kiel-canal/fleet.toml"),
    ] {
        let o = narrows(
            &[
                "check-fairway",
                root.join(fw).to_str().unwrap(),
                "--fleet",
                root.join(fleet).to_str().unwrap(),
            ],
            dir.path(),
        );
        assert!(o.status.success(), "{}", stderr(&o));
    }
}

/// An edited tables file replaces the bundled one.
#[test]
fn tables_can_be_edited() {
    let dir = tempfile::tempdir().unwrap();
    let bundled = std::fs::read_to_string(
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/pianc/wg121-2014.toml"),
    )
    .unwrap();
    let t = write(
        dir.path(),
        "tables.toml",
        &bundled.replace("moderate = 1.5", "moderate = 2.0"),
    );
    let f = fairway(dir.path(), ONE_WAY_LEG);
    let fl = write(dir.path(), "fleet.toml", ONE_WAY_FLEET);
    let args = [
        "check-fairway",
        f.to_str().unwrap(),
        "--fleet",
        fl.to_str().unwrap(),
        "--json",
        "--tables",
        t.to_str().unwrap(),
    ];
    let o = narrows(&args, dir.path());
    assert!(o.status.success(), "{}", stderr(&o));
    let j: Value = serde_json::from_str(&stdout(&o)).unwrap();
    let c = &j["legs"][0]["classes"][0];
    assert!(close(lane(c)[0].2, 52.0));
    assert!(j["tables"].as_str().unwrap().ends_with("tables.toml"));
    // A broken tables file is bad input too.
    write(
        dir.path(),
        "tables.toml",
        &bundled.replace("[bank_clearance]", "[bank_clearances]"),
    );
    let o = narrows(&args, dir.path());
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("tables.toml"), "{}", stderr(&o));
}

/// Bad fleet files: exit code 2, the file and the field named, nothing on standard output.
#[test]
fn bad_fleets_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    let f = fairway(dir.path(), ONE_WAY_LEG);
    let cases: [(&str, String, &[&str]); 9] = [
        (
            "no ship",
            ONE_WAY_FLEET.replace("ship = \"thesis\"\n", ""),
            &[
                "class[0].ship",
                "class 'feeder' has no ship",
                "give ship = ",
            ],
        ),
        (
            "malformed",
            ONE_WAY_FLEET.replace("speed_kn = 10.0", "speed_kn = "),
            &["fleet.toml"],
        ),
        (
            "unknown key",
            ONE_WAY_FLEET.replace("aids = ", "visibility = 3\naids = "),
            &["conditions.visibility"],
        ),
        (
            "unknown ship",
            ONE_WAY_FLEET.replace("\"thesis\"", "\"titanic\""),
            &["class[0].ship", "titanic"],
        ),
        (
            "negative speed",
            ONE_WAY_FLEET.replace("speed_kn = 10.0", "speed_kn = -3.0"),
            &["class[0].speed_kn"],
        ),
        (
            "NaN speed",
            ONE_WAY_FLEET.replace("speed_kn = 10.0", "speed_kn = nan"),
            &["class[0].speed_kn"],
        ),
        (
            "unknown leg",
            format!("{ONE_WAY_FLEET}\n[conditions.legs.nowhere]\nexposure = \"inner\"\n"),
            &["conditions.legs.nowhere", "use one of its legs: leg"],
        ),
        (
            "wind beyond the table",
            ONE_WAY_FLEET.replace("cross_wind_kn = 20.0", "cross_wind_kn = 50.0"),
            &["conditions.cross_wind_kn", "48"],
        ),
        (
            "unknown class name",
            ONE_WAY_FLEET.replace("\"good\"", "\"perfect\""),
            &["conditions.aids"],
        ),
    ];
    for (what, text, wants) in cases {
        let fl = write(dir.path(), "fleet.toml", &text);
        let o = narrows(
            &[
                "check-fairway",
                f.to_str().unwrap(),
                "--fleet",
                fl.to_str().unwrap(),
            ],
            dir.path(),
        );
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{what}: {err}");
        assert!(stdout(&o).is_empty(), "{what}");
        assert!(err.contains("fleet.toml"), "{what}: {err}");
        for w in wants {
            assert!(err.contains(w), "{what}: {w}: {err}");
        }
    }
}

/// The README's fleet file example parses.
#[test]
fn readme_fleet_example_parses() {
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    let section = &readme[readme.find("### `narrows check-fairway").unwrap()..];
    let start = section.find("```toml\n").unwrap() + "```toml\n".len();
    let end = start + section[start..].find("```").unwrap();
    let tables = narrows::pianc::Tables::bundled();
    let fleet =
        narrows::pianc::Fleet::parse(&section[start..end], "README", Path::new("."), &tables)
            .unwrap();
    assert_eq!(fleet.classes[0].name, "feeder");
    assert!(fleet.legs.contains_key("outer-channel"));
}

/// A class's ship can be a ship file, relative to the fleet file.
#[test]
fn a_ship_file_relative_to_the_fleet() {
    let dir = tempfile::tempdir().unwrap();
    let sub = dir.path().join("fleet");
    std::fs::create_dir(&sub).unwrap();
    let ship = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/src/ship/library/thesis.toml"
    ))
    .unwrap();
    write(&sub, "my-ship.toml", &ship);
    let f = fairway(dir.path(), ONE_WAY_LEG);
    let fl = write(
        &sub,
        "fleet.toml",
        &ONE_WAY_FLEET.replace("\"thesis\"", "\"my-ship.toml\""),
    );
    let o = narrows(
        &[
            "check-fairway",
            f.to_str().unwrap(),
            "--fleet",
            fl.to_str().unwrap(),
            "--json",
        ],
        dir.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let j: Value = serde_json::from_str(&stdout(&o)).unwrap();
    let c = &j["legs"][0]["classes"][0];
    assert!(close(c["width"]["required_m"].as_f64().unwrap(), 107.9));
}
