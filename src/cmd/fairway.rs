//! `narrows fairway FILE`: validate a fairway, list it, draw it, find a route.

use std::path::PathBuf;

use anyhow::Result;
use serde_json::json;

use narrows::fairway::geometry::Geometry;
use narrows::fairway::route::{Cost, shortest};
use narrows::fairway::{Bank, Fairway};
use narrows::record::figures::render_svg;
use narrows::scenario::plots;

#[derive(clap::Args)]
pub struct FairwayArgs {
    /// A fairway file: .toml, or .geojson.
    file: PathBuf,
    /// Draw the fairway (centrelines and banks) to this SVG file.
    #[arg(long, value_name = "OUT.svg")]
    svg: Option<PathBuf>,
    /// The shortest route between two nodes.
    #[arg(long, num_args = 2, value_names = ["FROM", "TO"])]
    route: Option<Vec<String>>,
    /// What the route minimises.
    #[arg(long, value_enum, default_value = "distance")]
    by: By,
    #[arg(long)]
    json: bool,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum By {
    Distance,
    Time,
}

fn bank(b: &Bank) -> String {
    match b {
        Bank::Sloped { slope } => format!("sloped 1:{slope}"),
        Bank::Quay => "quay".into(),
        Bank::Open => "open".into(),
    }
}

pub fn fairway_cmd(a: FairwayArgs) -> Result<()> {
    let f = Fairway::load(&a.file)?;
    let route = match &a.route {
        Some(r) => {
            let cost = match a.by {
                By::Distance => Cost::Distance,
                By::Time => Cost::Time,
            };
            Some(shortest(&f, &r[0], &r[1], cost)?)
        }
        None => None,
    };
    let g = Geometry::new(&f);
    if let Some(p) = &a.svg {
        let fig = plots::fairway_figure(&f, &g, route.as_ref());
        render_svg(&fig, p)?;
    }
    let (lo, hi) = f.depth_range_m();
    if a.json {
        let nodes: Vec<_> = f
            .nodes
            .iter()
            .map(|n| {
                let geo = f.origin.map(|o| o.to_geodetic(n.position));
                json!({"id": n.id, "kind": n.kind, "x_m": n.position[0], "y_m": n.position[1],
                       "lat_deg": geo.map(|g| g.lat_deg), "lon_deg": geo.map(|g| g.lon_deg)})
            })
            .collect();
        let legs: Vec<_> = f
            .legs
            .iter()
            .map(|l| {
                json!({"id": l.id, "from": f.nodes[l.from].id, "to": f.nodes[l.to].id,
                       "length_m": l.length_m(), "bottom_width_m": l.bottom_width_m,
                       "depth_m": l.depth_m, "bank_left": l.left, "bank_right": l.right,
                       "speed_limit_kn": l.speed_limit_kn, "traffic": l.traffic,
                       "max_beam_sum_m": l.max_beam_sum_m, "lane_offset_m": l.lane_offset_m})
            })
            .collect();
        let r = route.as_ref().map(|r| {
            json!({"legs": r.legs.iter().map(|x| json!({"leg": f.legs[x.leg].id, "forward": x.forward, "lane_offset_m": x.lane_offset_m})).collect::<Vec<_>>(),
                   "length_m": r.length_m})
        });
        println!(
            "{}",
            serde_json::to_string_pretty(&json!({
                "name": f.name, "description": f.description, "origin": f.origin,
                "nodes": nodes, "legs": legs, "total_length_m": f.total_length_m(),
                "depth_range_m": [lo, hi], "bank_pieces": g.banks.len(), "route": r,
            }))?
        );
        return Ok(());
    }
    println!(
        "fairway {} ({}): {}",
        f.name,
        a.file.display(),
        f.description
    );
    if let Some(o) = f.origin {
        println!(
            "origin {:.6} N, {:.6} E (x north, y east, m)",
            o.lat_deg, o.lon_deg
        );
    }
    println!("\n{} nodes:", f.nodes.len());
    for n in &f.nodes {
        println!(
            "  {:<18} {:<13} x {:>9.1} m  y {:>9.1} m",
            n.id,
            serde_json::to_value(n.kind)?.as_str().unwrap_or(""),
            n.position[0],
            n.position[1]
        );
    }
    println!("\n{} legs:", f.legs.len());
    for l in &f.legs {
        println!(
            "  {:<18} {} -> {}  {:.0} m, bottom {} m, depth {} m, banks {} / {}, {}, {}",
            l.id,
            f.nodes[l.from].id,
            f.nodes[l.to].id,
            l.length_m(),
            l.bottom_width_m,
            l.depth_m,
            bank(&l.left),
            bank(&l.right),
            l.speed_limit_kn
                .map_or("no speed limit".to_string(), |v| format!("{v} kn")),
            serde_json::to_value(l.traffic)?.as_str().unwrap_or("")
        );
    }
    println!(
        "\ntotal length {:.1} km, depth {lo} to {hi} m, {} bank pieces",
        f.total_length_m() / 1e3,
        g.banks.len()
    );
    if let Some(r) = &route {
        let legs: Vec<String> = r
            .legs
            .iter()
            .map(|x| {
                format!(
                    "{}{}",
                    f.legs[x.leg].id,
                    if x.forward { "" } else { " (reversed)" }
                )
            })
            .collect();
        println!("route: {} ({:.1} km)", legs.join(", "), r.length_m / 1e3);
    }
    if let Some(p) = &a.svg {
        println!("drawn: {}", p.display());
    }
    Ok(())
}
