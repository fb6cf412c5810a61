//! The narratives of thesis sections 4.1-4.4 in the bundled scenarios
//! (fairways/thesis-channel/*.toml), asserted on the runs' time series.

use std::path::PathBuf;

use narrows::record::series::{Row, Series};
use narrows::scenario::Scenario;
use narrows::scenario::run::VesselRun;

fn case(name: &str) -> Scenario {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("fairways/thesis-channel")
        .join(format!("{name}.toml"));
    Scenario::load(&p).unwrap()
}

fn run(name: &str) -> Vec<VesselRun> {
    case(name).run_vessels().unwrap()
}

fn with_text(name: &str, edit: impl Fn(String) -> String) -> Vec<VesselRun> {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("fairways/thesis-channel")
        .join(format!("{name}.toml"));
    let text = edit(std::fs::read_to_string(&p).unwrap());
    Scenario::parse(&text, name, p.parent().unwrap())
        .unwrap()
        .run_vessels()
        .unwrap()
}

/// The interaction sway force as attraction toward the other ship (positive: toward it): the
/// body-axis force times the side the other ship is on (+1 starboard).
fn attraction(own: &Row, other: &Row) -> f64 {
    // Lateral position of the other ship in own body axes (y starboard).
    let psi = own.heading_deg.to_radians();
    let (dx, dy) = (other.x_m - own.x_m, other.y_m - own.y_m);
    let lateral = -dx * psi.sin() + dy * psi.cos();
    own.y_ships_n * lateral.signum()
}

/// Bow-out moment (positive: bow turning away from the other ship).
fn bow_out(own: &Row, other: &Row) -> f64 {
    let psi = own.heading_deg.to_radians();
    let (dx, dy) = (other.x_m - own.x_m, other.y_m - own.y_m);
    let lateral = -dx * psi.sin() + dy * psi.cos();
    -own.n_ships_nm * lateral.signum()
}

/// The row whose stagger is nearest to `xi`.
fn at_stagger(s: &Series, xi: f64) -> usize {
    (0..s.rows.len())
        .filter(|&k| s.rows[k].stagger.is_finite())
        .min_by(|&a, &b| {
            let d = |k: usize| (s.rows[k].stagger - xi).abs();
            d(a).total_cmp(&d(b))
        })
        .expect("a pair in range")
}

/// Thesis 4.2.1: suction toward the near (starboard) bank and a bow-out moment; without course
/// keeping the ship leaves its line, with the PD helmsman (4.2.2) it keeps in the channel.
#[test]
fn bank_suction_and_bow_out() {
    let free = run("bank");
    let s = &free[0].series[0];
    let first = &s.rows[1];
    assert!(
        first.y_bank_n > 0.0,
        "suction to starboard: {}",
        first.y_bank_n
    );
    assert!(
        first.n_bank_nm < 0.0,
        "bow out (to port): {}",
        first.n_bank_nm
    );
    // The ship starts 25 m off the centreline toward its starboard bank and is pulled further
    // that way at first (sway velocity to starboard).
    assert!(s.rows[20].v_m_s > 0.0);
    let max_off = s.rows.iter().map(|r| r.offset_m.abs()).fold(0.0, f64::max);
    assert!(
        max_off > 40.0,
        "without control the ship wanders: {max_off}"
    );

    let pd = run("bank-pd");
    let p = &pd[0].series[0];
    assert!(!pd[0].world.stranded[0]);
    let max_off = p.rows.iter().map(|r| r.offset_m.abs()).fold(0.0, f64::max);
    assert!(
        max_off < 40.0,
        "with control it stays near its line: {max_off}"
    );
    // It swings about its line with decaying amplitude, "trying to maintain the reference
    // heading": the bow-out moment turns it away from the near bank, the far bank pushes back.
    let crossings = p
        .rows
        .windows(2)
        .filter(|w| w[0].offset_m.signum() != w[1].offset_m.signum())
        .count();
    assert!(crossings >= 3, "{crossings}");
    let late = p.rows[p.rows.len() / 2..]
        .iter()
        .map(|r| r.offset_m.abs())
        .fold(0.0, f64::max);
    assert!(late < 25.0, "{late}");
}

/// Mirror the bank case (bank to port): the bank's sway force and yaw moment flip, and so does
/// the whole history. The thesis ship without its constant terms Y'0 and N'0 (the propeller's
/// asymmetry) sails it, so that the mirror is exact.
#[test]
fn bank_mirrored() {
    let dir = tempfile::tempdir().unwrap();
    let ship = dir.path().join("symmetric.toml");
    let text = narrows::ship::library::bundled_text("thesis").unwrap();
    let sym: String = text
        .lines()
        .filter(|l| !l.starts_with("\"0\" ="))
        .map(|l| format!("{l}\n"))
        .collect();
    assert_eq!(text.lines().count(), sym.lines().count() + 2);
    std::fs::write(&ship, sym).unwrap();
    let path = ship.display().to_string();
    let symmetric = |t: String| t.replace("ship = \"thesis\"", &format!("ship = {path:?}"));
    let plain = with_text("bank", symmetric);
    // The same track, the channel mirrored across it: the near bank to port.
    let mirrored = with_text("bank", |t| {
        symmetric(t).replace("centre_east_m = -75.0", "centre_east_m = -125.0")
    });
    let (p, m) = (&plain[0].series[0].rows, &mirrored[0].series[0].rows);
    assert!(p[1].y_bank_n > 1e3);
    for (a, b) in p.iter().zip(m) {
        let tol = |x: f64| 1e-6 * x.abs() + 1e-6;
        assert!(
            (a.y_bank_n + b.y_bank_n).abs() < tol(a.y_bank_n),
            "{}",
            a.t_s
        );
        assert!(
            (a.n_bank_nm + b.n_bank_nm).abs() < tol(a.n_bank_nm),
            "{}",
            a.t_s
        );
        assert!((a.offset_m + b.offset_m).abs() < 1e-6, "{}", a.t_s);
        assert!(
            (a.heading_deg + b.heading_deg - 360.0).abs() < 1e-6,
            "{}",
            a.t_s
        );
    }
}

/// Thesis 4.3: repulsion at bow-bow, suction at midship-midship, repulsion at stern-stern; a
/// bow-out moment first; both ships' histories the same.
#[test]
fn encounter_narrative_and_symmetry() {
    let r = run("encounter");
    let (s1, s2) = (&r[0].series[0], &r[0].series[1]);
    let at = |xi: f64| {
        let k = at_stagger(s1, xi);
        (
            attraction(&s1.rows[k], &s2.rows[k]),
            bow_out(&s1.rows[k], &s2.rows[k]),
            k,
        )
    };
    let (bow_bow, moment_bow_bow, _) = at(-1.0);
    let (midships, _, _) = at(0.0);
    let (stern_stern, _, _) = at(1.0);
    assert!(bow_bow < 0.0, "repulsion at bow-bow: {bow_bow}");
    assert!(midships > 0.0, "suction at midships: {midships}");
    assert!(stern_stern < 0.0, "repulsion at stern-stern: {stern_stern}");
    assert!(midships > 2.0 * (-bow_bow), "the suction is the large peak");
    assert!(moment_bow_bow > 0.0, "bow-out at bow-bow: {moment_bow_bow}");
    // Both ships feel the same (the problem is symmetric), row by row.
    for (a, b) in s1.rows.iter().zip(&s2.rows) {
        assert!((a.y_ships_n - b.y_ships_n).abs() <= 1e-6 * a.y_ships_n.abs() + 1e-3);
        assert!((a.n_ships_nm - b.n_ships_nm).abs() <= 1e-6 * a.n_ships_nm.abs() + 1e-3);
        assert!((a.squat_m - b.squat_m).abs() < 1e-9);
        assert!((a.heading_deg - 180.0 - b.heading_deg).abs() < 1e-6);
    }
    // The passing ship's blockage adds to the squat, most at midships.
    let (_, _, k0) = at(0.0);
    assert!(s1.rows[k0].squat_m > 1.2 * s1.rows[0].squat_m);
}

/// Thesis 4.4.1: the overtaken ship is repelled, then attracted, then repelled; the overtaking
/// ship is first repelled, then attracted; both first bow-out, then bow-in.
#[test]
fn overtaking_narrative() {
    let r = run("overtaking");
    let (s1, s2) = (&r[0].series[0], &r[0].series[1]);
    // Overtaken ship 2, in time order.
    let sway2: Vec<f64> = s1
        .rows
        .iter()
        .zip(&s2.rows)
        .filter(|(a, _)| a.stagger.is_finite())
        .map(|(a, b)| attraction(b, a))
        .collect();
    let phases = sign_phases(&sway2, 0.05);
    assert_eq!(
        phases,
        vec![-1, 1, -1],
        "ship 2: repelled, attracted, repelled"
    );
    let sway1: Vec<f64> = s1
        .rows
        .iter()
        .zip(&s2.rows)
        .filter(|(a, _)| a.stagger.is_finite())
        .map(|(a, b)| attraction(a, b))
        .collect();
    // (A small first lobe, below 10 % of the peak, is left out.)
    let p1 = sign_phases(&sway1, 0.1);
    assert_eq!(
        &p1[..2],
        &[-1, 1],
        "ship 1: repelled, then attracted: {p1:?}"
    );
    for (own, other) in [(s1, s2), (s2, s1)] {
        let yaw: Vec<f64> = own
            .rows
            .iter()
            .zip(&other.rows)
            .filter(|(a, _)| a.stagger.is_finite())
            .map(|(a, b)| bow_out(a, b))
            .collect();
        let p = sign_phases(&yaw, 0.05);
        assert_eq!(
            &p[..2],
            &[1, -1],
            "{}: bow-out, then bow-in: {p:?}",
            own.vessel
        );
    }
}

/// The signs of a history's significant lobes (above `frac` of its peak), in order.
fn sign_phases(x: &[f64], frac: f64) -> Vec<i32> {
    let peak = x.iter().map(|v| v.abs()).fold(0.0, f64::max);
    let mut out = Vec::new();
    for v in x {
        if v.abs() > frac * peak {
            let s = if *v > 0.0 { 1 } else { -1 };
            if out.last() != Some(&s) {
                out.push(s);
            }
        }
    }
    out
}

/// Thesis 4.4.2: the interaction at H/T = 1.2 is larger than at H/T = 2.0, for both ships.
#[test]
fn shallow_forces_exceed_deeper() {
    let r = run("overtaking-deep-vs-shallow");
    assert_eq!(r.len(), 2);
    assert_eq!(r[0].variant.as_deref(), Some("h-over-t-1.2"));
    for i in 0..2 {
        let peak = |run: &VesselRun, f: fn(&Row) -> f64| {
            run.series[i]
                .rows
                .iter()
                .map(|x| f(x).abs())
                .fold(0.0, f64::max)
        };
        let (ys, yd) = (peak(&r[0], |x| x.y_ships_n), peak(&r[1], |x| x.y_ships_n));
        let (ns, nd) = (peak(&r[0], |x| x.n_ships_nm), peak(&r[1], |x| x.n_ships_nm));
        assert!(ys > 1.5 * yd, "ship {i}: sway {ys} vs {yd}");
        assert!(ns > 1.3 * nd, "ship {i}: yaw {ns} vs {nd}");
    }
}

/// Thesis 4.1: Tuck/Hooft gives a bow-down trim for this ship, Barrass level sinkage at
/// Cb = 0.70; the static trim adds to the total; the squat settles to a steady value at 2 m/s.
#[test]
fn squat_with_static_trim() {
    let runs: Vec<_> = [
        "squat-trim-0",
        "squat-trim-plus-0.05",
        "squat-trim-minus-0.05",
    ]
    .iter()
    .map(|c| run(c))
    .collect();
    let last = |r: &Vec<VesselRun>| r[0].series[0].rows.last().unwrap().clone();
    let (zero, plus, minus) = (last(&runs[0]), last(&runs[1]), last(&runs[2]));
    // Barrass at Cb = 0.70: level, the maximum squat is the sinkage.
    assert!((zero.squat_m - zero.sinkage_m).abs() < 1e-9);
    assert!(zero.trim_m.abs() < 1e-9);
    // Static trim carries into the total trim.
    assert!((plus.trim_m - 0.435).abs() < 1e-6 && (minus.trim_m + 0.435).abs() < 1e-6);
    // The speed holds at 2 m/s and the squat is steady.
    for r in [&zero, &plus, &minus] {
        assert!((r.u_m_s - 2.0).abs() < 0.01, "{}", r.u_m_s);
    }
    let rows = &runs[0][0].series[0].rows;
    let late = &rows[rows.len() - 100..];
    let spread = late
        .iter()
        .map(|r| r.squat_m)
        .fold(f64::NEG_INFINITY, f64::max)
        - late.iter().map(|r| r.squat_m).fold(f64::INFINITY, f64::min);
    assert!(spread < 1e-3, "{spread}");
    // Barrass (B3) and Tuck/Hooft both near 0.1 m at 2 m/s (README "Models and their sources": 0.112 m at 4 kn
    // for B3, 0.103 m for Hooft's maximum at 2 m/s).
    assert!((zero.squat_m - 0.106).abs() < 0.01, "{}", zero.squat_m);
    let tuck = zero.extra_squat[0];
    assert!((tuck.max_m() - 0.103).abs() < 0.005, "{tuck:?}");
    // Tuck/Hooft trims by the head (T_aft - T_fwd < 0), as the thesis reports for this Cb,
    // by 0.025 deg at 2 m/s (README "Models and their sources"), and the static trim adds to it.
    assert!(
        (-tuck.trim_m / 120.0 - 0.0251f64.to_radians()).abs() < 1e-5,
        "{tuck:?}"
    );
    let tuck_plus = plus.extra_squat[0];
    assert!((tuck_plus.trim_m - tuck.trim_m).abs() < 1e-6);
    // Static trim moves the deepest point, so the under-keel clearance falls by half of it.
    assert!((zero.ukc_m - plus.ukc_m - 0.2175).abs() < 0.01);
}

/// Halve dt in the encounter: the interaction forces hold.
#[test]
fn encounter_converges_in_dt() {
    let coarse = run("encounter");
    let fine = with_text("encounter", |t| t.replace("dt_s = 0.5", "dt_s = 0.25"));
    let peak = |r: &Vec<VesselRun>| {
        r[0].series[0]
            .rows
            .iter()
            .map(|x| x.y_ships_n.abs())
            .fold(0.0, f64::max)
    };
    let (a, b) = (peak(&coarse), peak(&fine));
    assert!((a - b).abs() < 0.01 * b, "{a} {b}");
    // The lateral displacement the encounter causes agrees to 3 % (the interaction forces are
    // held through each step, a first-order coupling).
    let moved = |r: &Vec<VesselRun>| r[0].series[0].rows.last().unwrap().y_m - 120.0;
    let (a, b) = (moved(&coarse), moved(&fine));
    assert!(a.abs() > 10.0 && (a - b).abs() < 0.03 * b.abs(), "{a} {b}");
}

/// The same inputs give the same outputs, byte for byte.
#[test]
fn runs_are_deterministic() {
    let a = run("overtaking");
    let b = run("overtaking");
    for (x, y) in a[0].series.iter().zip(&b[0].series) {
        assert_eq!(x.csv(), y.csv());
    }
}
