//! The binary's interaction commands and vessel scenarios, end to end: tables, CSV and JSON
//! against published check values, the bundled thesis cases' outputs, and bad input (exit
//! code 2, the file or flag, the field and the fix, nothing written).

mod common;

use std::path::PathBuf;

use common::{narrows, text};

fn case(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("fairways/thesis-channel")
        .join(format!("{name}.toml"))
}

#[test]
fn squat_table_and_json() {
    let dir = tempfile::tempdir().unwrap();
    let o = narrows(
        &[
            "squat",
            "--ship",
            "thesis",
            "--speed-kn",
            "8",
            "--depth-m",
            "10.44",
        ],
        dir.path(),
    );
    assert!(o.status.success(), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    for f in [
        "barrass_1979",
        "barrass_derrett",
        "barrass_2004",
        "tuck_hooft",
        "icorels",
        "huuska",
        "romisch",
        "eryuzlu",
        "yoshimura",
    ] {
        assert!(out.contains(f), "{f}: {out}");
    }
    // README "Models and their sources": the thesis ship in open water at 8 kn, B3 = 0.448 m.
    let o = narrows(
        &[
            "squat",
            "--ship",
            "thesis",
            "--speed-kn",
            "8",
            "--depth-m",
            "10.44",
            "--formula",
            "barrass_2004",
            "--json",
        ],
        dir.path(),
    );
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let b3 = &j["formulas"][0];
    assert!(
        (b3["max_m"].as_f64().unwrap() - 0.448).abs() < 1.5e-3,
        "{j}"
    );
    assert!((j["blockage_barrass"].as_f64().unwrap() - 0.0877).abs() < 1e-4);
    // In a channel the blockage comes from its section; ICORELS is for unrestricted water only.
    let o = narrows(
        &[
            "squat",
            "--ship",
            "thesis",
            "--speed-kn",
            "8",
            "--depth-m",
            "10.44",
            "--width-m",
            "160",
            "--json",
        ],
        dir.path(),
    );
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let s = 26.0 * 8.7 / (160.0 * 10.44);
    assert!((j["blockage"].as_f64().unwrap() - s).abs() < 1e-9);
}

#[test]
fn varyani_csv_matches_the_thesis_case() {
    let dir = tempfile::tempdir().unwrap();
    let o = narrows(
        &[
            "interaction",
            "varyani",
            "--case",
            "encounter",
            "--h-over-t",
            "1.2",
            "--sp-over-l",
            "1.0",
            "--l1-over-l2",
            "1.0",
            "--speed-ratio",
            "1.0",
            "--xi",
            "-1:1:0.5",
            "--filter",
            "h_over_t",
            "--csv",
        ],
        dir.path(),
    );
    assert!(o.status.success(), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    let mut lines = out.lines();
    assert_eq!(lines.next(), Some("xi,cy1,cn1,cy2,cn2"));
    // README "Models and their sources", thesis case.
    let want = [
        (-1.0, 0.1348, 0.0388),
        (-0.5, -0.0612, -0.0083),
        (0.0, -0.3265, -0.0079),
        (0.5, -0.0511, 0.0059),
        (1.0, 0.0937, -0.0264),
    ];
    for (line, (xi, cy, cn)) in lines.zip(want) {
        let v: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        assert!((v[0] - xi).abs() < 1e-9);
        assert!(
            (v[1] - cy).abs() < 2e-4 && (v[2] - cn).abs() < 2e-4,
            "{line}"
        );
        // Equal ships, equal speeds: ship 2 feels the same.
        assert!((v[3] - v[1]).abs() < 1e-9 && (v[4] - v[2]).abs() < 1e-9);
    }
    let o = narrows(
        &[
            "interaction",
            "varyani",
            "--case",
            "overtaking",
            "--h-over-t",
            "1.5",
            "--sp-over-l",
            "0.5",
            "--speed-ratio",
            "2",
            "--xi",
            "0:0:1",
            "--json",
        ],
        dir.path(),
    );
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    // README "Models and their sources" overtaking at standard: CY2(0) = -0.2300, CN2(0) = 0.0347.
    let r = &j["rows"][0];
    assert!((r["cy2"].as_f64().unwrap() + 0.23).abs() < 2e-4, "{j}");
    assert!((r["cn2"].as_f64().unwrap() - 0.0347).abs() < 2e-4);
    assert_eq!(j["outside_box"].as_array().unwrap().len(), 0);
}

#[test]
fn bank_json_matches_14_11() {
    let dir = tempfile::tempdir().unwrap();
    // 2 m/s = 3.8877 kn; the starboard bank 55 m from the centreline (Table 4.3).
    let o = narrows(
        &[
            "interaction",
            "bank",
            "--ship",
            "thesis",
            "--speed-kn",
            "3.887689",
            "--h-over-t",
            "1.2",
            "--half-width-m",
            "80",
            "--offset-m",
            "25",
            "--json",
        ],
        dir.path(),
    );
    assert!(o.status.success(), "{}", text(&o.stderr));
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let s = &j["starboard_bank"];
    assert!((s["eta0"].as_f64().unwrap() - 0.4727).abs() < 1e-4);
    assert!((s["y_n"].as_f64().unwrap() - 107.7e3).abs() < 300.0, "{j}");
    assert!((s["n_nm"].as_f64().unwrap() + 2.023e6).abs() < 5e3);
    // The far bank pulls the other way.
    assert!(j["port_bank"]["y_n"].as_f64().unwrap() < 0.0);
    // On the centreline the banks cancel.
    let o = narrows(
        &[
            "interaction",
            "bank",
            "--ship",
            "thesis",
            "--speed-kn",
            "6",
            "--h-over-t",
            "1.2",
            "--half-width-m",
            "80",
            "--json",
        ],
        dir.path(),
    );
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert!(j["y_n"].as_f64().unwrap().abs() < 1e-6);
    // The sloped-bank factors warn.
    let o = narrows(
        &[
            "interaction",
            "bank",
            "--ship",
            "thesis",
            "--speed-kn",
            "4",
            "--h-over-t",
            "1.2",
            "--half-width-m",
            "80",
            "--slope",
            "2",
            "--sloped-bank-factors",
        ],
        dir.path(),
    );
    assert!(o.status.success());
    assert!(text(&o.stderr).contains("unconfirmed"));
}

/// Each bundled thesis case writes its time series, its figures (PNG and SVG) and a summary.
#[test]
fn bundled_cases_write_series_figures_and_summary() {
    let dir = tempfile::tempdir().unwrap();
    for (name, csvs) in [
        ("encounter", vec!["ship1.csv", "ship2.csv"]),
        (
            "overtaking-deep-vs-shallow",
            vec!["h-over-t-1.2-ship1.csv", "h-over-t-2.0-ship2.csv"],
        ),
        ("bank-pd", vec!["ship1.csv"]),
    ] {
        let out = dir.path().join(name);
        let o = narrows(
            &[
                "run",
                case(name).to_str().unwrap(),
                "--out",
                out.to_str().unwrap(),
            ],
            dir.path(),
        );
        assert!(o.status.success(), "{name}: {}", text(&o.stderr));
        for c in csvs {
            let t = std::fs::read_to_string(out.join(c)).unwrap();
            assert!(t.starts_with("t_s,x_m,y_m,"), "{c}");
            assert!(t.lines().count() > 100);
        }
        for f in [
            "kinematics",
            "forces",
            "interaction",
            "trajectory",
            "sinkage",
        ] {
            for ext in ["png", "svg"] {
                let p = out.join("figures").join(format!("{f}.{ext}"));
                assert!(
                    std::fs::metadata(&p).unwrap().len() > 1000,
                    "{}",
                    p.display()
                );
            }
        }
        let s: serde_json::Value =
            serde_json::from_slice(&std::fs::read(out.join("summary.json")).unwrap()).unwrap();
        assert!(s["runs"][0]["vessels"][0]["validity"].is_array());
    }
}

/// The same inputs, the same bytes: series, summary and figures.
#[test]
fn vessel_runs_are_deterministic() {
    let dir = tempfile::tempdir().unwrap();
    let mut outs = Vec::new();
    for k in 0..2 {
        let out = dir.path().join(format!("r{k}"));
        let o = narrows(
            &[
                "run",
                case("overtaking").to_str().unwrap(),
                "--out",
                out.to_str().unwrap(),
            ],
            dir.path(),
        );
        assert!(o.status.success());
        let read = |p: &str| std::fs::read(out.join(p)).unwrap();
        let summary = text(&read("summary.json")).replace(&format!("r{k}"), "rK");
        outs.push((
            read("ship1.csv"),
            read("ship2.csv"),
            summary,
            read("figures/interaction.png"),
            read("figures/interaction.svg"),
        ));
    }
    assert!(outs[0] == outs[1]);
}

const GOOD: &str = r#"[scenario]
name = "x"
dt_s = 0.5
duration_s = 10.0
[water]
h_over_t = 1.2
[water.channel]
half_width_m = 80.0
[models]
squat = "barrass_2004"
[[vessel]]
name = "a"
ship = "thesis"
u_m_s = 2.0
y_m = 10.0
"#;

/// Bad scenario input: exit 2, the file and the field named, a fix, nothing written.
#[test]
fn bad_vessel_scenarios_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("s.toml");
    std::fs::write(&p, GOOD).unwrap();
    let o = narrows(&["run", p.to_str().unwrap(), "--out", "ok"], dir.path());
    assert!(o.status.success(), "{}", text(&o.stderr));
    for (edit, field) in [
        (
            GOOD.replace("h_over_t = 1.2", "h_over_t = 0.9"),
            "water.h_over_t",
        ),
        (
            GOOD.replace("h_over_t = 1.2", "h_over_t = 1.0"),
            "water.h_over_t",
        ),
        (
            GOOD.replace("h_over_t = 1.2", "depth_m = -3.0"),
            "water.depth_m",
        ),
        (
            GOOD.replace("h_over_t = 1.2", "depth_m = 8.0"),
            "water.depth_m",
        ),
        (
            GOOD.replace("h_over_t = 1.2", "h_over_t = nan"),
            "water.h_over_t",
        ),
        (
            GOOD.replace("half_width_m = 80.0", "half_width_m = 12.0"),
            "water.channel.half_width_m",
        ),
        (GOOD.replace("y_m = 10.0", "y_m = 70.0"), "vessel[0].y_m"),
        (
            GOOD.replace("squat = \"barrass_2004\"", "squat = \"barras\""),
            "squat",
        ),
        (
            GOOD.replace("[models]", "[models]\nbank = \"lataire\""),
            "bank",
        ),
        (
            GOOD.replace("u_m_s = 2.0", "u_m_s = 2.0\nspeed_kn = 4.0"),
            "speed_kn",
        ),
        (
            GOOD.replace("ship = \"thesis\"", "ship = \"titanic\""),
            "vessel[0].ship",
        ),
        (
            GOOD.replace("u_m_s = 2.0", "u_m_s = 2.0\nn_rps = inf"),
            "vessel[0].n_rps",
        ),
        (
            GOOD.replace("duration_s = 10.0\n", ""),
            "scenario.duration_s",
        ),
        (
            GOOD.replace(
                "u_m_s = 2.0",
                "u_m_s = 2.0\n[vessel.helm]\nkind = \"autopilot\"",
            ),
            "helm",
        ),
    ] {
        std::fs::write(&p, &edit).unwrap();
        let out = dir.path().join("o");
        let o = narrows(
            &["run", p.to_str().unwrap(), "--out", out.to_str().unwrap()],
            dir.path(),
        );
        let err = text(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{field}: {err}");
        assert!(err.contains("s.toml"), "names the file: {err}");
        assert!(err.contains(field), "names {field}: {err}");
        assert!(err.contains("fix:"), "{err}");
        assert!(!err.contains("panicked"));
        assert!(!out.exists(), "nothing written for {field}");
    }
}

#[test]
fn bad_model_flags_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    for (args, flag) in [
        (
            vec![
                "squat",
                "--ship",
                "thesis",
                "--speed-kn",
                "8",
                "--depth-m",
                "8",
            ],
            "--depth-m",
        ),
        (
            vec![
                "squat",
                "--ship",
                "thesis",
                "--speed-kn",
                "8",
                "--depth-m",
                "10",
                "--formula",
                "barras",
            ],
            "--formula",
        ),
        (
            vec![
                "squat",
                "--ship",
                "thesis",
                "--speed-kn",
                "8",
                "--depth-m",
                "10",
                "--width-m",
                "20",
            ],
            "--width-m",
        ),
        (
            vec![
                "manoeuvre",
                "turning",
                "--ship",
                "thesis",
                "--squat",
                "barras",
            ],
            "--squat",
        ),
        (vec!["run", "--threads", "0"], "--threads"),
        (
            vec![
                "interaction",
                "varyani",
                "--case",
                "encounter",
                "--h-over-t",
                "0.9",
            ],
            "--h-over-t",
        ),
        (
            vec![
                "interaction",
                "varyani",
                "--case",
                "encounter",
                "--xi",
                "1:-1:0.1",
            ],
            "--xi",
        ),
        (
            vec![
                "interaction",
                "bank",
                "--ship",
                "thesis",
                "--speed-kn",
                "4",
                "--h-over-t",
                "1.2",
                "--half-width-m",
                "10",
            ],
            "--half-width-m",
        ),
        (
            vec![
                "interaction",
                "bank",
                "--ship",
                "thesis",
                "--speed-kn",
                "4",
                "--h-over-t",
                "1.2",
                "--half-width-m",
                "80",
                "--offset-m",
                "70",
            ],
            "--offset-m",
        ),
    ] {
        let o = narrows(&args, dir.path());
        let err = text(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{flag}: {err}");
        // Our checks give a fix; clap's own (an unknown value) lists the possible values.
        let fix = err.contains("fix:") || err.contains("possible values");
        assert!(err.contains(flag) && fix, "{flag}: {err}");
    }
}
