//! Draw a fairway's legs and bank toes as PNG and SVG (`narrows fairway FILE --svg` draws the
//! SVG only): `cargo run --release --example draw_fairway -- FILE OUT_DIR`.

use std::path::PathBuf;

use narrows::fairway::Fairway;
use narrows::fairway::geometry::Geometry;
use narrows::record::figures::{Figure, Line, Panel, render};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.len() != 3 {
        eprintln!("usage: draw_fairway FILE OUT_DIR");
        std::process::exit(2);
    }
    let f = match Fairway::load(&PathBuf::from(&args[1])) {
        Ok(f) => f,
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(2);
        }
    };
    let g = Geometry::new(&f);
    let mut lines: Vec<Line> = f
        .legs
        .iter()
        .map(|l| {
            Line::new(
                l.id.clone(),
                l.centreline.iter().map(|p| (p[1], p[0])).collect(),
            )
        })
        .collect();
    for b in &g.banks {
        let mut l = Line::new("", b.polyline().iter().map(|q| (q[1], q[0])).collect());
        l.black = true;
        lines.push(l);
    }
    let fig = Figure {
        stem: f.name.clone(),
        title: format!("{}: legs and bank toes", f.name),
        x_label: "east (m)".into(),
        panels: vec![Panel {
            y_label: "north (m)".into(),
            lines,
        }],
        equal_aspect: true,
    };
    match render(&fig, &PathBuf::from(&args[2])) {
        Ok(paths) => paths.iter().for_each(|p| println!("{}", p.display())),
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(1);
        }
    }
}
