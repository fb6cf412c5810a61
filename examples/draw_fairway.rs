//! Draw a fairway's legs and bank toes as PNG and SVG (`narrows fairway FILE --svg` draws the
//! SVG only): `cargo run --release --example draw_fairway -- FILE OUT_DIR`.

use std::path::PathBuf;

use narrows::fairway::Fairway;
use narrows::fairway::geometry::Geometry;
use narrows::record::figures::render;
use narrows::scenario::plots;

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
    let fig = plots::fairway_figure(&f, &g, None);
    match render(&fig, &PathBuf::from(&args[2])) {
        Ok(paths) => paths.iter().for_each(|p| println!("{}", p.display())),
        Err(e) => {
            eprintln!("error: {e}");
            std::process::exit(1);
        }
    }
}
