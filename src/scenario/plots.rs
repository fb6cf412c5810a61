//! The thesis's chapter 4 figures for a run: kinematics and forces against time, interaction
//! forces against stagger (or time, for a bank), trajectories with the banks, and sinkage.
//! Every variant and vessel of a scenario is a line in the same figure, so that a comparison
//! (deep against shallow, Barrass against Tuck) reads off one picture.

use crate::manoeuvre::Sample;
use crate::record::figures::{Figure, Line, Panel};
use crate::record::series::Row;
use crate::water::Waterway;

use super::run::VesselRun;

fn panel(y_label: &str, lines: Vec<Line>) -> Panel {
    Panel {
        y_label: y_label.to_string(),
        lines,
    }
}

/// One line per vessel and run of `f(row)` against `x(row)`.
fn lines(runs: &[VesselRun], x: impl Fn(&Row) -> f64, f: impl Fn(&Row) -> f64) -> Vec<Line> {
    let mut out = Vec::new();
    for run in runs {
        for (i, s) in run.series.iter().enumerate() {
            out.push(Line::new(
                run.label(i),
                s.rows.iter().map(|r| (x(r), f(r))).collect(),
            ));
        }
    }
    out
}

fn figure(stem: &str, title: String, x_label: &str, panels: Vec<Panel>) -> Figure {
    Figure {
        stem: stem.to_string(),
        title,
        x_label: x_label.to_string(),
        panels,
        equal_aspect: false,
    }
}

/// The figures of a vessel scenario.
pub fn vessel_figures(name: &str, runs: &[VesselRun]) -> Vec<Figure> {
    let t = |r: &Row| r.t_s;
    let mut figs = vec![
        figure(
            "kinematics",
            format!("{name}: kinematics"),
            "t (s)",
            vec![
                panel("u (m/s)", lines(runs, t, |r| r.u_m_s)),
                panel("v (m/s)", lines(runs, t, |r| r.v_m_s)),
                panel("r (deg/s)", lines(runs, t, |r| r.r_deg_s)),
                panel("heading (deg)", lines(runs, t, |r| r.heading_deg)),
                panel("rudder (deg)", lines(runs, t, |r| r.rudder_deg)),
            ],
        ),
        figure(
            "forces",
            format!("{name}: quasi-steady (hull, rudder, propeller) and interaction forces"),
            "t (s)",
            vec![
                panel("Y hydro (kN)", lines(runs, t, |r| r.y_hydro_n / 1e3)),
                panel("N hydro (MN m)", lines(runs, t, |r| r.n_hydro_nm / 1e6)),
                panel(
                    "Y interaction (kN)",
                    lines(runs, t, |r| (r.y_bank_n + r.y_ships_n) / 1e3),
                ),
                panel(
                    "N interaction (MN m)",
                    lines(runs, t, |r| (r.n_bank_nm + r.n_ships_nm) / 1e6),
                ),
            ],
        ),
    ];
    let pairs = runs.iter().any(|r| {
        r.series
            .iter()
            .any(|s| s.rows.iter().any(|r| r.stagger.is_finite()))
    });
    if pairs {
        let xi = |r: &Row| r.stagger;
        figs.push(figure(
            "interaction",
            format!("{name}: ship-to-ship interaction against stagger"),
            "stagger xi' = 2 (xi1 - xi2) / (L1 + L2)",
            vec![
                panel("Y ship-ship (kN)", lines(runs, xi, |r| r.y_ships_n / 1e3)),
                panel(
                    "N ship-ship (MN m)",
                    lines(runs, xi, |r| r.n_ships_nm / 1e6),
                ),
            ],
        ));
    } else {
        figs.push(figure(
            "interaction",
            format!("{name}: bank interaction"),
            "t (s)",
            vec![
                panel("Y bank (kN)", lines(runs, t, |r| r.y_bank_n / 1e3)),
                panel("N bank (MN m)", lines(runs, t, |r| r.n_bank_nm / 1e6)),
                panel("offset from centreline (m)", lines(runs, t, |r| r.offset_m)),
            ],
        ));
    }
    figs.push(trajectory(name, runs));
    // The vessel's formula (Teff) and each extra formula: mean and maximum sinkage, total trim.
    let label =
        |run: &VesselRun, i: usize, what: &str, f: &str| format!("{} {what}, {f}", run.label(i));
    let (mut sink, mut trim) = (Vec::new(), Vec::new());
    for run in runs {
        for (i, s) in run.series.iter().enumerate() {
            let own = run.world.vessels[i].options.squat.name();
            let static_trim = run.world.vessels[i].ship.trim;
            sink.push(Line::new(
                label(run, i, "max", own),
                s.rows.iter().map(|r| (r.t_s, r.squat_m)).collect(),
            ));
            sink.push(Line::new(
                label(run, i, "mean", own),
                s.rows.iter().map(|r| (r.t_s, r.sinkage_m)).collect(),
            ));
            trim.push(Line::new(
                label(run, i, "trim", own),
                s.rows.iter().map(|r| (r.t_s, r.trim_m)).collect(),
            ));
            for (k, f) in s.extra.iter().enumerate() {
                let at = |g: fn(&crate::interaction::squat::Squat) -> f64| {
                    s.rows
                        .iter()
                        .map(|r| (r.t_s, g(&r.extra_squat[k])))
                        .collect::<Vec<_>>()
                };
                sink.push(Line::new(label(run, i, "max", f.name()), at(|q| q.max_m())));
                sink.push(Line::new(
                    label(run, i, "mean", f.name()),
                    at(|q| q.sinkage_m),
                ));
                trim.push(Line::new(
                    label(run, i, "trim", f.name()),
                    s.rows
                        .iter()
                        .map(|r| (r.t_s, static_trim + r.extra_squat[k].trim_m))
                        .collect(),
                ));
            }
        }
    }
    figs.push(figure(
        "sinkage",
        format!("{name}: squat"),
        "t (s)",
        vec![
            panel("sinkage (m)", sink),
            panel("trim T_aft - T_fwd, static + dynamic (m)", trim),
            panel("under-keel clearance (m)", lines(runs, t, |r| r.ukc_m)),
        ],
    ));
    figs
}

/// Trajectories (east against north) with the channel's bank toes and waterlines.
fn trajectory(name: &str, runs: &[VesselRun]) -> Figure {
    let mut ls = lines(runs, |r| r.y_m, |r| r.x_m);
    if let Some(Waterway::Fairway(w)) = runs.first().map(|r| &r.world.waterway) {
        // The banks within 300 m of the tracks' box (east, north), sampled every 10 m at most
        // and cut where they leave it, so that the figure shows the water sailed.
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for p in ls.iter().flat_map(|l| l.points.iter()) {
            lo = [lo[0].min(p.0), lo[1].min(p.1)];
            hi = [hi[0].max(p.0), hi[1].max(p.1)];
        }
        let margin = 300.0;
        let inside = |e: f64, n: f64| {
            e >= lo[0] - margin && e <= hi[0] + margin && n >= lo[1] - margin && n <= hi[1] + margin
        };
        for b in &w.geometry.banks {
            let poly = b.polyline();
            let mut run: Vec<(f64, f64)> = Vec::new();
            for q in crate::fairway::along_polyline(&poly, 10.0) {
                if inside(q[1], q[0]) {
                    run.push((q[1], q[0]));
                } else if !run.is_empty() {
                    let mut l = Line::new("", std::mem::take(&mut run));
                    l.black = true;
                    ls.push(l);
                }
            }
            if run.len() > 1 {
                let mut l = Line::new("", run);
                l.black = true;
                ls.push(l);
            }
        }
    }
    if let Some(Waterway::Channel(c)) = runs.first().map(|r| r.world.waterway.clone()) {
        // Along the axis over the span sailed, each bank at its toe (and its waterline).
        let (s, co) = c.heading.sin_cos();
        let (a0, a1) = ls
            .iter()
            .flat_map(|l| l.points.iter())
            .map(|&(east, north)| (north - c.centre_north_m) * co + (east - c.centre_east_m) * s)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), a| {
                (lo.min(a), hi.max(a))
            });
        let mut edges = vec![("bank toe", c.half_width_m)];
        if c.bank_slope > 0.0 {
            edges.push(("waterline", c.half_width_m + c.bank_slope * c.depth_m));
        }
        for (label, w) in edges {
            for side in [-1.0, 1.0] {
                let p = |a: f64| {
                    let north = c.centre_north_m + a * co - side * w * s;
                    let east = c.centre_east_m + a * s + side * w * co;
                    (east, north)
                };
                let mut l = Line::new(if side < 0.0 { label } else { "" }, vec![p(a0), p(a1)]);
                l.black = true;
                ls.push(l);
            }
        }
    }
    Figure {
        stem: "trajectory".into(),
        title: format!("{name}: trajectories"),
        x_label: "east (m)".into(),
        panels: vec![panel("north (m)", ls)],
        equal_aspect: true,
    }
}

/// The figures of a manoeuvre scenario: every case's track, kinematics and squat.
pub fn manoeuvre_figures(name: &str, cases: &[(String, &[Sample])]) -> Vec<Figure> {
    let ls = |f: &dyn Fn(&Sample) -> (f64, f64)| -> Vec<Line> {
        cases
            .iter()
            .map(|(c, track)| Line::new(c.clone(), track.iter().map(f).collect()))
            .collect()
    };
    vec![
        Figure {
            stem: "trajectory".into(),
            title: format!("{name}: trajectories"),
            x_label: "transfer, east (m)".into(),
            panels: vec![panel("advance, north (m)", ls(&|s| (s.y_m, s.x_m)))],
            equal_aspect: true,
        },
        figure(
            "kinematics",
            format!("{name}: kinematics"),
            "t (s)",
            vec![
                panel("speed (kn)", ls(&|s| (s.t_s, s.speed_kn))),
                panel("r (deg/s)", ls(&|s| (s.t_s, s.r_deg_s))),
                panel("heading (deg)", ls(&|s| (s.t_s, s.heading_deg))),
                panel("rudder (deg)", ls(&|s| (s.t_s, s.rudder_deg))),
            ],
        ),
        figure(
            "sinkage",
            format!("{name}: squat"),
            "t (s)",
            vec![panel("max squat (m)", ls(&|s| (s.t_s, s.squat_m)))],
        ),
    ]
}

/// A fairway's legs (coloured, labelled), bank toes (black) and, optionally, a route's track.
/// The fairway's bank toes, in black, east against north.
/// The bank toes of a fairway, in black, as (east, north) lines.
pub fn bank_lines(g: &crate::fairway::geometry::Geometry) -> impl Iterator<Item = Line> + '_ {
    g.banks.iter().map(|b| {
        let mut l = Line::new("", b.polyline().iter().map(|q| (q[1], q[0])).collect());
        l.black = true;
        l
    })
}

/// A traffic run's tracks over its fairway's bank toes: one line per vessel, [north, east]
/// points.
pub fn traffic_figure(
    name: &str,
    g: &crate::fairway::geometry::Geometry,
    tracks: &[(String, Vec<[f64; 2]>)],
) -> Figure {
    let mut lines: Vec<Line> = bank_lines(g).collect();
    lines.extend(
        tracks
            .iter()
            .map(|(v, p)| Line::new(v.clone(), p.iter().map(|q| (q[1], q[0])).collect())),
    );
    Figure {
        stem: "tracks".into(),
        title: format!("{name}: vessel tracks and bank toes"),
        x_label: "east (m)".into(),
        panels: vec![panel("north (m)", lines)],
        equal_aspect: true,
    }
}

pub fn fairway_figure(
    f: &crate::fairway::Fairway,
    g: &crate::fairway::geometry::Geometry,
    route: Option<&crate::fairway::route::Route>,
) -> Figure {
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
    lines.extend(bank_lines(g));
    if let Some(r) = route {
        lines.push(Line::new(
            "route",
            r.track(f).iter().map(|p| (p[1], p[0])).collect(),
        ));
    }
    Figure {
        stem: f.name.clone(),
        title: format!("{}: legs and bank toes", f.name),
        x_label: "east (m)".into(),
        panels: vec![panel("north (m)", lines)],
        equal_aspect: true,
    }
}
