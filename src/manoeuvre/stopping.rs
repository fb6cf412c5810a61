//! Stopping, full astern (MSC.137(76) sections 4.2 and 5.3.4): from a steady approach the
//! engine is ordered full astern with the rudder amidships, until the ship is dead in the water
//! (surge speed u <= 0).
//! - track reach: the distance along the track, m and L (standard: at most 15 L);
//! - head reach: along the original course; lateral deviation: across it; time to stop.
//!
//! Choice: "full astern" is an rpm order equal to minus the design rpm, reached at the ship's
//! engine rate limit (`propeller.rpm_rate_rpm_per_s`); override with `astern_rpm`.

use serde::Serialize;

use super::imo::{self, Verdict};
use super::{Conditions, ExceedanceRow, Run, Sample, Setup, Sources, crossing, exceedances};
use crate::error::Error;
use crate::units::{rpm_to_rps, rps_to_rpm};

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Stopping {
    pub manoeuvre: &'static str,
    pub conditions: Conditions,
    pub astern_rpm: f64,
    pub track_reach_m: f64,
    pub track_reach_l: f64,
    pub head_reach_m: f64,
    pub head_reach_l: f64,
    pub lateral_deviation_m: f64,
    pub time_to_stop_s: f64,
    pub imo: Vec<Verdict>,
    pub validity_exceedances: Vec<ExceedanceRow>,
    #[serde(skip)]
    pub track: Vec<Sample>,
}

/// `astern_rpm`: the (negative) rpm order; None for minus the design rpm.
pub fn run(setup: &Setup, astern_rpm: Option<f64>, src: &Sources) -> Result<Stopping, Error> {
    let mut run = Run::start(setup, src)?;
    let order = astern_rpm.map_or(-setup.ship.design_rps, rpm_to_rps);
    run.vessel.rps_order = order;
    run.vessel.rudder_order = 0.0;
    let limit = run.limit_s(200.0);
    let result = loop {
        let d0 = run.distance_m;
        let t0 = run.vessel.time;
        let b = run.step()?;
        let a = run.vessel.state;
        if a[3] <= 0.0 {
            let f = crossing(b[3], a[3], 0.0);
            break Some((
                d0 + f * (run.distance_m - d0),
                b[0] + f * (a[0] - b[0]),
                b[1] + f * (a[1] - b[1]),
                t0 + f * (run.vessel.time - t0),
            ));
        }
        if run.vessel.time > limit {
            break None;
        }
    };
    run.finish();
    let Some((reach, head, lateral, t)) = result else {
        return Err(Error::Input(src.astern_rpm.error(
            format!("the ship did not stop within {limit:.0} s"),
            "order more astern rpm",
        )));
    };
    let l = setup.ship.lpp;
    // Outside the standard: shallow water, or an astern order other than full astern.
    let mut why = imo::conditions_note(
        !setup.depth_m.is_finite(),
        setup.speed_m_s / setup.ship.design_speed,
        0.0,
        0.0,
    );
    if astern_rpm.is_some_and(|n| (rpm_to_rps(n) + setup.ship.design_rps).abs() > 1e-9) {
        let w = "the standard orders full astern".to_string();
        why = Some(why.map_or(w.clone(), |x| format!("{x}; {w}")));
    }
    Ok(Stopping {
        manoeuvre: "stopping",
        conditions: Conditions::of(&run),
        astern_rpm: rps_to_rpm(order),
        track_reach_m: reach,
        track_reach_l: reach / l,
        head_reach_m: head,
        head_reach_l: head / l,
        lateral_deviation_m: lateral,
        time_to_stop_s: t,
        imo: vec![
            Verdict::at_most("track reach <= 15 L", reach / l, imo::TRACK_REACH_L, "L")
                .outside(why),
        ],
        validity_exceedances: exceedances(&run.vessel),
        track: std::mem::take(&mut run.track),
    })
}
