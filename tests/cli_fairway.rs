//! `narrows fairway`: listing, drawing, routes, and bad fairway files (exit code 2, the file,
//! the leg or feature, and the fix; nothing drawn).

mod common;

use std::path::PathBuf;

use common::{narrows, text};

fn bundled(p: &str) -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("fairways")
        .join(p)
        .display()
        .to_string()
}

#[test]
fn lists_draws_and_routes_the_bundled_harbour() {
    let dir = tempfile::tempdir().unwrap();
    let svg = dir.path().join("harbour.svg");
    let o = narrows(
        &[
            "fairway",
            &bundled("harbour/fairway.geojson"),
            "--svg",
            svg.to_str().unwrap(),
            "--route",
            "sea",
            "berth-2",
        ],
        dir.path(),
    );
    assert!(o.status.success(), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    assert!(out.contains("8 nodes") && out.contains("7 legs"), "{out}");
    assert!(out.contains("depth 12 to 16 m"), "{out}");
    assert!(
        out.contains("route: outer-channel, inner-channel, turning-basin, berth-2"),
        "{out}"
    );
    let s = std::fs::read_to_string(&svg).unwrap();
    assert!(s.contains("<svg") && s.contains("turning-basin"));
    let o = narrows(
        &["fairway", &bundled("kiel-canal/fairway.toml"), "--json"],
        dir.path(),
    );
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(j["legs"].as_array().unwrap().len(), 5);
    let total = j["total_length_m"].as_f64().unwrap();
    assert!((20_000.0..23_000.0).contains(&total), "{total}");
    // Nodes carry their latitude and longitude (the origin is kept).
    assert!((j["nodes"][0]["lat_deg"].as_f64().unwrap() - 53.892).abs() < 1e-9);
}

#[test]
fn bad_fairways_exit_2() {
    let dir = tempfile::tempdir().unwrap();
    let good = std::fs::read_to_string(bundled("thesis-channel/fairway.toml")).unwrap();
    let p = dir.path().join("f.toml");
    let svg = dir.path().join("f.svg");
    for (text_in, field) in [
        (good.replace("to = \"south\"", "to = \"suth\""), "leg[0].to"),
        (
            good.replace("depth_m = 10.44", "depth_m = 0.0"),
            "leg[0].depth_m",
        ),
        (good.replace("x_m = -3000.0", "x_m = 1000.5"), "node[1]"),
        (
            good.replace("kind = \"entrance\"", "kind = \"harbour\""),
            "node",
        ),
    ] {
        std::fs::write(&p, text_in).unwrap();
        let o = narrows(
            &[
                "fairway",
                p.to_str().unwrap(),
                "--svg",
                svg.to_str().unwrap(),
            ],
            dir.path(),
        );
        let err = text(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{field}: {err}");
        assert!(
            err.contains("f.toml") && err.contains(field) && err.contains("fix:"),
            "{field}: {err}"
        );
        assert!(!svg.exists());
    }
    // A destination that cannot be reached: berth-1 is one way, in from the basin.
    let o = narrows(
        &[
            "fairway",
            &bundled("harbour/fairway.geojson"),
            "--route",
            "berth-1",
            "sea",
        ],
        dir.path(),
    );
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("cannot be reached") && err.contains("route.to"),
        "{err}"
    );
    // A GeoJSON polygon.
    let g = dir.path().join("f.geojson");
    std::fs::write(
        &g,
        r#"{"type":"FeatureCollection","coordinates":"metric","features":[{"type":"Feature","geometry":{"type":"Polygon","coordinates":[[[0,0],[1,0],[1,1],[0,0]]]},"properties":{}}]}"#,
    )
    .unwrap();
    let o = narrows(&["fairway", g.to_str().unwrap()], dir.path());
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        err.contains("features[0]") && err.contains("Polygon"),
        "{err}"
    );
}
