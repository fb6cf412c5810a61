//! The thesis polynomial against README "Models and their sources": steady turns of the hull
//! and rudder alone, Y'q - m' r' = 0 and N'q = 0, xg = 0, tau' = 0, deep water, u' = 1; and the
//! linear stability index C' = Y'v N'r - N'v (Y'r - m').

use narrows::ship::ShipFile;
use narrows::ship::library::bundled_text;
use narrows::ship::model::{HullModel, Ship};
use narrows::ship::polynomial::Term;

fn thesis_variant(edit: impl Fn(&mut ShipFile)) -> Ship {
    let mut f = ShipFile::parse(bundled_text("thesis").unwrap(), "thesis").unwrap();
    edit(&mut f);
    Ship::from_file(f, "thesis variant").unwrap()
}

fn terms(ship: &Ship) -> (Vec<Term>, Vec<Term>) {
    match &ship.model {
        HullModel::Polynomial { hull, .. } => (hull.y.clone(), hull.n.clone()),
        _ => unreachable!(),
    }
}

fn eval(terms: &[Term], v: f64, r: f64, d: f64) -> f64 {
    terms
        .iter()
        .map(|t| t.coef * v.powi(t.e.1 as i32) * r.powi(t.e.2 as i32) * d.powi(t.e.3 as i32))
        .sum()
}

/// Newton on (v', r') for rudder `d` rad, with every term of the polynomial (the constant
/// terms Y'0 and N'0 included: the table's values need them).
fn steady_turn(y: &[Term], n: &[Term], m: f64, d: f64) -> (f64, f64) {
    let f = |v: f64, r: f64| [eval(y, v, r, d) - m * r, eval(n, v, r, d)];
    let (mut v, mut r) = (-0.1, 0.2);
    for _ in 0..100 {
        let f0 = f(v, r);
        let h = 1e-7;
        let fv = f(v + h, r);
        let fr = f(v, r + h);
        let j = [
            [(fv[0] - f0[0]) / h, (fr[0] - f0[0]) / h],
            [(fv[1] - f0[1]) / h, (fr[1] - f0[1]) / h],
        ];
        let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
        let dv = (f0[0] * j[1][1] - f0[1] * j[0][1]) / det;
        let dr = (j[0][0] * f0[1] - j[1][0] * f0[0]) / det;
        v -= dv;
        r -= dr;
        if dv.abs() + dr.abs() < 1e-13 {
            break;
        }
    }
    (v, r)
}

fn check_row(ship: &Ship, m: f64, want: [f64; 3]) {
    let (y, n) = terms(ship);
    for (deg, w) in [10.0f64, 20.0, 35.0].iter().zip(want) {
        let (_, r) = steady_turn(&y, &n, m, deg.to_radians());
        assert!((r - w).abs() < 1.5e-3, "{deg} deg: r' = {r:.4}, table {w}");
    }
}

/// Row 2: the bundled ship (kappas applied, N'dvv corrected to +0.1032).
#[test]
fn table_14_4_corrected_with_kappas() {
    let ship = thesis_variant(|_| {});
    assert!((ship.m_prime_lt() - 0.3033).abs() < 1e-4);
    check_row(&ship, ship.m_prime_lt(), [0.158, 0.214, 0.270]);
}

/// Row 1: kappas applied, N'dvv as printed (-0.1032); also v' at 35 deg and D = 8.9 L.
#[test]
fn table_14_4_printed_ndvv() {
    let ship = thesis_variant(|f| {
        if let narrows::ship::spec::HullSpec::Polynomial(h) = &mut f.hull {
            h.n.insert("vvd".into(), -0.1032);
        }
    });
    check_row(&ship, ship.m_prime_lt(), [0.150, 0.193, 0.225]);
    let (y, n) = terms(&ship);
    let (v, r) = steady_turn(&y, &n, ship.m_prime_lt(), 35f64.to_radians());
    assert!((v - -0.192).abs() < 1.5e-3, "v' = {v}");
    assert!((2.0 / r - 8.9).abs() < 0.05, "D = {} L", 2.0 / r);
}

fn no_kappa_printed(f: &mut ShipFile) {
    if let narrows::ship::spec::HullSpec::Polynomial(h) = &mut f.hull {
        h.kappa.clear();
        h.n.insert("vvd".into(), -0.1032);
    }
}

/// Rows 3 and 4: no kappas, printed N'dvv; with the thesis m' and with the real Mariner's.
#[test]
fn table_14_4_without_kappas() {
    let ship = thesis_variant(no_kappa_printed);
    check_row(&ship, ship.m_prime_lt(), [0.200, 0.236, 0.263]);
    check_row(&ship, 0.1681, [0.228, 0.298, 0.354]);
    let (y, n) = terms(&ship);
    let (_, r) = steady_turn(&y, &n, 0.1681, 35f64.to_radians());
    assert!((2.0 / r - 5.65).abs() < 0.03);
}

fn linear(terms: &[Term], e: (u8, u8, u8, u8)) -> f64 {
    terms.iter().find(|t| t.e == e).unwrap().coef
}

/// C' = Y'v N'r - N'v (Y'r - m'): -0.00448 without kappas, +0.0042 with, +0.00295 Mariner m'.
#[test]
fn stability_index() {
    let c = |ship: &Ship, m: f64| {
        let (y, n) = terms(ship);
        let (yv, yr) = (linear(&y, (0, 1, 0, 0)), linear(&y, (0, 0, 1, 0)));
        let (nv, nr) = (linear(&n, (0, 1, 0, 0)), linear(&n, (0, 0, 1, 0)));
        yv * nr - nv * (yr - m)
    };
    let with = thesis_variant(|_| {});
    let without = thesis_variant(no_kappa_printed);
    assert!((c(&without, without.m_prime_lt()) - -0.00448).abs() < 5e-5);
    assert!((c(&with, with.m_prime_lt()) - 0.0042).abs() < 5e-5);
    assert!((c(&without, 0.1681) - 0.00295).abs() < 5e-5);
}
