//! Time series of a vessel run: one row per record of each vessel, in SI units with the unit
//! in each column name (degrees and knots only where the name says so).

use crate::interaction::ship_ship::Kind;
use crate::interaction::squat::{self, Formula, Squat};
use crate::manoeuvre::Sample;
use crate::water::Waterway;
use crate::world::World;

/// One record of one vessel: its track sample (state, actuators, maximum squat) and what it
/// felt. A row reads as its sample too (`row.t_s`), through `Deref`.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    pub kin: Sample,
    /// Quasi-steady hydrodynamic forces: hull, rudder and propeller (thesis "Xq, Yq, Nq").
    pub x_hydro_n: f64,
    pub y_hydro_n: f64,
    pub n_hydro_nm: f64,
    pub y_bank_n: f64,
    pub n_bank_nm: f64,
    pub y_ships_n: f64,
    pub n_ships_nm: f64,
    /// Stagger xi' of the nearest pair (NaN when none).
    pub stagger: f64,
    pub cy: f64,
    pub cn: f64,
    pub pair: &'static str,
    pub sinkage_m: f64,
    /// Static plus dynamic trim, T_aft - T_fwd, m.
    pub trim_m: f64,
    pub bow_squat_m: f64,
    pub stern_squat_m: f64,
    pub ukc_m: f64,
    pub teff_m: f64,
    /// Offset from the channel centreline, m (0 in open water).
    pub offset_m: f64,
    /// The squat by each of the extra formulas (sinkage and dynamic trim).
    pub extra_squat: Vec<Squat>,
    /// Latitude and longitude, deg, when the waterway has a geodetic origin.
    pub lat_lon_deg: Option<(f64, f64)>,
}

impl std::ops::Deref for Row {
    type Target = Sample;
    fn deref(&self) -> &Sample {
        &self.kin
    }
}

/// A vessel's rows.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    pub vessel: String,
    pub ship: String,
    pub extra: Vec<Formula>,
    pub rows: Vec<Row>,
}

impl Series {
    pub fn new(vessel: &str, ship: &str, extra: &[Formula]) -> Series {
        Series {
            vessel: vessel.to_string(),
            ship: ship.to_string(),
            extra: extra.to_vec(),
            rows: Vec::with_capacity(1024),
        }
    }

    /// Append vessel `i`'s state in `world`.
    pub fn record(&mut self, world: &World, i: usize) {
        let v = &world.vessels[i];
        let f = &world.felt[i];
        let forces = v.forces();
        let hydro = |k: usize| forces.hull[k] + forces.rudder[k] + forces.propeller[k];
        let q = v.sensed.squat;
        let (kind, xi, cy, cn) = match f.pair {
            Some((k, xi, cy, cn)) => (
                match k {
                    Kind::Encounter => "encounter",
                    Kind::Overtaking => "overtaking",
                    Kind::Crossing => "crossing",
                },
                xi,
                cy,
                cn,
            ),
            None => ("", f64::NAN, f64::NAN, f64::NAN),
        };
        let s = &v.ship;
        let extra = self
            .extra
            .iter()
            .map(|&formula| {
                let input = squat::Input {
                    speed_m_s: v.speed(),
                    lpp_m: s.lpp,
                    beam_m: s.beam,
                    draught_m: s.draught,
                    block_coefficient: s.block_coefficient,
                    volume_m3: s.displacement,
                    depth_m: v.sensed.depth,
                    section: v.sensed.water.section,
                    other_ships_area_m2: v.sensed.water.other_ships_area_m2,
                };
                squat::evaluate(formula, &input, v.options.validity).0
            })
            .collect();
        self.rows.push(Row {
            kin: Sample::of(v),
            x_hydro_n: hydro(0),
            y_hydro_n: hydro(1),
            n_hydro_nm: hydro(2),
            y_bank_n: f.bank[0],
            n_bank_nm: f.bank[1],
            y_ships_n: f.ships[0],
            n_ships_nm: f.ships[1],
            stagger: xi,
            cy,
            cn,
            pair: kind,
            sinkage_m: q.sinkage_m,
            trim_m: s.trim + q.trim_m,
            bow_squat_m: q.bow_m(),
            stern_squat_m: q.stern_m(),
            ukc_m: f.ukc_m,
            teff_m: v.sensed.teff,
            offset_m: f.local.offset_m,
            extra_squat: extra,
            lat_lon_deg: match &world.waterway {
                Waterway::Fairway(w) => w.fairway.origin.map(|o| {
                    let g = o.to_geodetic([v.state[0], v.state[1]]);
                    (g.lat_deg, g.lon_deg)
                }),
                _ => None,
            },
        });
    }

    /// The series as CSV text: a header of unit-named columns, then one line per row. Empty
    /// fields where a value does not apply (no pair in range).
    pub fn csv(&self) -> String {
        let mut s = String::with_capacity(300 * (self.rows.len() + 1));
        s.push_str("t_s,x_m,y_m,heading_deg,u_m_s,v_m_s,r_deg_s,speed_kn,rudder_deg,rudder_order_deg,rpm,x_hydro_n,y_hydro_n,n_hydro_nm,y_bank_n,n_bank_nm,y_ships_n,n_ships_nm,pair,stagger,cy,cn,sinkage_m,trim_m,bow_squat_m,stern_squat_m,max_squat_m,ukc_m,teff_m,offset_m");
        for f in &self.extra {
            let n = f.name();
            s.push_str(&format!(",{n}_sinkage_m,{n}_trim_m,{n}_max_m"));
        }
        let geo = self.rows.first().is_some_and(|r| r.lat_lon_deg.is_some());
        if geo {
            s.push_str(",lat_deg,lon_deg");
        }
        s.push('\n');
        let opt = |x: f64, p: usize| {
            if x.is_finite() {
                format!("{x:.p$}")
            } else {
                String::new()
            }
        };
        for r in &self.rows {
            s.push_str(&format!(
                "{:.3},{:.3},{:.3},{:.4},{:.5},{:.5},{:.5},{:.4},{:.3},{:.3},{:.3},{:.1},{:.1},{:.1},{:.1},{:.1},{:.1},{:.1},{},{},{},{},{:.5},{:.5},{:.5},{:.5},{:.5},{:.4},{:.4},{:.3}",
                r.t_s,
                r.x_m,
                r.y_m,
                r.heading_deg,
                r.u_m_s,
                r.v_m_s,
                r.r_deg_s,
                r.speed_kn,
                r.rudder_deg,
                r.rudder_order_deg,
                r.rpm,
                r.x_hydro_n,
                r.y_hydro_n,
                r.n_hydro_nm,
                r.y_bank_n,
                r.n_bank_nm,
                r.y_ships_n,
                r.n_ships_nm,
                r.pair,
                opt(r.stagger, 4),
                opt(r.cy, 5),
                opt(r.cn, 5),
                r.sinkage_m,
                r.trim_m,
                r.bow_squat_m,
                r.stern_squat_m,
                r.squat_m,
                r.ukc_m,
                r.teff_m,
                r.offset_m,
            ));
            for z in &r.extra_squat {
                s.push_str(&format!(
                    ",{:.5},{:.5},{:.5}",
                    z.sinkage_m,
                    z.trim_m,
                    z.max_m()
                ));
            }
            if let (true, Some((lat, lon))) = (geo, r.lat_lon_deg) {
                s.push_str(&format!(",{lat:.8},{lon:.8}"));
            }
            s.push('\n');
        }
        s
    }
}
