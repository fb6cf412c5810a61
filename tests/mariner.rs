//! The Mariner port against its published Nomoto constants: K = 0.185 1/s and T = 107.3 s at
//! U0 = 7.7175 m/s from the linear coefficients (MSS SIMmariner.m; README "Models and their sources").
//! This checks the L^2 prime system, the mass matrix of the port and the rudder sign together.

use narrows::ship::library;
use narrows::ship::model::HullModel;

#[test]
fn mariner_nomoto_k_and_t() {
    let ship = library::load("mariner").unwrap();
    let HullModel::Polynomial { hull, .. } = &ship.model else {
        panic!()
    };
    let c = |f: char, e| hull.coefficient(f, e).unwrap();
    let (u0, l, q) = (hull.reference_speed, ship.lpp, ship.q);
    assert!((u0 - 7.7175).abs() < 1e-3);
    // Linearised sway-yaw dynamics M nu' = D nu + b delta, dimensional.
    let d = [
        [
            q * u0 * c('Y', (0, 1, 0, 0)),
            q * u0 * l * c('Y', (0, 0, 1, 0)),
        ],
        [
            q * u0 * l * c('N', (0, 1, 0, 0)),
            q * u0 * l * l * c('N', (0, 0, 1, 0)),
        ],
    ];
    let b = [
        q * u0 * u0 * c('Y', (0, 0, 0, 1)),
        q * u0 * u0 * l * c('N', (0, 0, 0, 1)),
    ];
    let m = ship.mass_matrix;
    let (m11, m12, m21, m22) = (m[(1, 1)], m[(1, 2)], m[(2, 1)], m[(2, 2)]);
    let det_m = m11 * m22 - m12 * m21;
    let inv = [[m22 / det_m, -m12 / det_m], [-m21 / det_m, m11 / det_m]];
    let mul = |a: [[f64; 2]; 2], b: [[f64; 2]; 2]| {
        [
            [
                a[0][0] * b[0][0] + a[0][1] * b[1][0],
                a[0][0] * b[0][1] + a[0][1] * b[1][1],
            ],
            [
                a[1][0] * b[0][0] + a[1][1] * b[1][0],
                a[1][0] * b[0][1] + a[1][1] * b[1][1],
            ],
        ]
    };
    let a = mul(inv, d);
    let bb = [
        inv[0][0] * b[0] + inv[0][1] * b[1],
        inv[1][0] * b[0] + inv[1][1] * b[1],
    ];
    // r/delta = (B2 s + A21 B1 - A11 B2) / (s^2 - tr A s + det A)
    let det_a = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    let tr_a = a[0][0] + a[1][1];
    let num0 = a[1][0] * bb[0] - a[0][0] * bb[1];
    let k = num0 / det_a;
    let t1_plus_t2 = -tr_a / det_a;
    let t3 = bb[1] / num0;
    let t = t1_plus_t2 - t3;
    assert!((k - 0.185).abs() < 0.002, "K = {k}");
    assert!((t - 107.3).abs() < 1.0, "T = {t}");
    // Positive narrows rudder turns the Mariner to starboard.
    assert!(k > 0.0);
}

/// The 35 deg turning circle against Fossen's own model: MSS `mariner.m` integrated
/// independently (RK4, dt = 0.1 s, its 40 deg / 5 deg/s rudder) gives, from U0 = 7.7175 m/s,
/// advance 570.2 m and tactical diameter 1029.2 m to starboard, 596.7 m and 1070.3 m to port;
/// and from U0 = 10 kn (mariner.m's U0 argument) 562.7 m and 1029.5 m to starboard.
/// narrows's port differs in surge only (explicit propeller and calibrated resistance instead of
/// the net Xu, Xuu, Xuuu curve), so the geometry agrees to a few per cent.
#[test]
fn mariner_turning_matches_fossen_model() {
    use narrows::manoeuvre::{Setup, Sources, turning};
    let ship = library::load("mariner").unwrap();
    for (speed_kn, rudder, advance, td) in [
        (None, 35.0, 570.2, 1029.2),
        (None, -35.0, 596.7, 1070.3),
        (Some(10.0), 35.0, 562.7, 1029.5),
    ] {
        let mut setup = Setup::design(ship.clone());
        if let Some(v) = speed_kn {
            setup.speed_m_s = narrows::units::kn_to_ms(v);
        }
        let t = turning::run(&setup, rudder, &Sources::named("test")).unwrap();
        println!(
            "rudder {rudder}: advance {:.1} m (Fossen {advance}), TD {:.1} m (Fossen {td})",
            t.advance_m, t.tactical_diameter_m
        );
        assert!(
            (t.advance_m - advance).abs() / advance < 0.01,
            "advance {}",
            t.advance_m
        );
        assert!(
            (t.tactical_diameter_m - td).abs() / td < 0.03,
            "TD {}",
            t.tactical_diameter_m
        );
    }
}

/// Fossen's Yr = -499e-5 is a total: a hydrodynamic +299e-5 and the rigid-body -m' = -798e-5
/// (README "Models and their sources", erratum 1). In shallow water the Kijima factor must scale only the
/// hydrodynamic part; the centripetal term m u r does not change with depth.
#[test]
fn depth_scales_only_the_hydrodynamic_part_of_totals() {
    use narrows::ship::{ModelOptions, Vessel};
    let ship = library::load("mariner").unwrap();
    let HullModel::Polynomial { hull, .. } = &ship.model else {
        panic!()
    };
    let m_prime = 798e-5;
    let mut v = Vessel::new(
        "m",
        ship.clone(),
        1.5 * ship.draught,
        ModelOptions::default(),
    );
    v.state[3] = ship.design_speed;
    v.sense(0.1);
    let f = v.sensed.factors;
    for (force, key, fac, rigid) in [
        ('Y', "r", f.yr, -m_prime),
        ('Y', "ru", f.yr, -m_prime),
        ('N', "r", f.nr, -m_prime * -0.023),
        ('Y', "v", f.yv, 0.0),
    ] {
        let (terms, coefs) = if force == 'Y' {
            (&hull.y, &v.coefficients.y)
        } else {
            (&hull.n, &v.coefficients.n)
        };
        let i = terms.iter().position(|t| t.key == key).unwrap();
        let want = rigid + (terms[i].coef - rigid) * fac;
        assert!(
            (coefs[i] - want).abs() < 1e-12,
            "{force}{key}: {} vs {want}",
            coefs[i]
        );
        assert!((terms[i].rigid - rigid).abs() < 1e-15);
    }
}

/// Fossen's perturbation model loses its sway damping as the ship slows (Yv v'(1 + u') with
/// u' -> -U0/V). Under the default clamp policy u' is held in its box, so a crash stop in
/// shallow water completes, and the use outside the box is reported.
#[test]
fn mariner_stops_in_shallow_water_with_the_excursion_reported() {
    use narrows::manoeuvre::{Setup, Sources, stopping};
    let ship = library::load("mariner").unwrap();
    let mut setup = Setup::design(ship.clone());
    setup.depth_m = 1.3 * ship.draught;
    let s = stopping::run(&setup, None, &Sources::named("test")).unwrap();
    assert!(
        s.track_reach_l > 2.0 && s.track_reach_l < 15.0,
        "{}",
        s.track_reach_l
    );
    let row = s
        .validity_exceedances
        .iter()
        .find(|e| e.model == "polynomial_perturbation_speed")
        .expect("reported");
    assert!(row.time_s > 0.0 && row.time_s < s.time_to_stop_s);
}
