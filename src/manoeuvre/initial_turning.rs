//! Initial turning (MSC.137(76) sections 4.2 and 5.3.2): with 10 deg rudder from a steady
//! approach, the distance travelled (along the track, from the rudder order) by the time the
//! heading has changed 10 deg. Standard: at most 2.5 L.

use serde::Serialize;

use super::imo::{self, Verdict};
use super::{Conditions, ExceedanceRow, Run, Sample, Setup, Sources, crossing, exceedances};
use crate::error::Error;
use crate::units::{deg, rad};

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct InitialTurning {
    pub manoeuvre: &'static str,
    pub conditions: Conditions,
    pub rudder_deg: f64,
    pub heading_change_deg: f64,
    pub distance_m: f64,
    pub distance_l: f64,
    pub advance_m: f64,
    pub time_s: f64,
    pub imo: Vec<Verdict>,
    pub validity_exceedances: Vec<ExceedanceRow>,
    #[serde(skip)]
    pub track: Vec<Sample>,
}

pub fn run(setup: &Setup, rudder_deg: f64, src: &Sources) -> Result<InitialTurning, Error> {
    let change = 10.0;
    let side = if rudder_deg >= 0.0 { 1.0 } else { -1.0 };
    let mut run = Run::start(setup, src)?;
    run.vessel.rudder_order = rad(rudder_deg);
    let limit = run.limit_s(40.0);
    let result = loop {
        let d0 = run.distance_m;
        let t0 = run.vessel.time;
        let b = run.step()?;
        let a = run.vessel.state;
        let (h0, h1) = (deg(b[2]) * side, deg(a[2]) * side);
        if h1 >= change {
            let f = crossing(h0, h1, change);
            break Some((
                d0 + f * (run.distance_m - d0),
                b[0] + f * (a[0] - b[0]),
                t0 + f * (run.vessel.time - t0),
            ));
        }
        if run.vessel.time > limit {
            break None;
        }
    };
    run.finish();
    let Some((dist, adv, t)) = result else {
        return Err(Error::Input(src.rudder.error(
            format!(
                "with {rudder_deg} deg rudder the heading did not change 10 deg within {limit:.0} s"
            ),
            "use a larger rudder angle",
        )));
    };
    let l = setup.ship.lpp;
    let why = imo::conditions_note(
        !setup.depth_m.is_finite(),
        setup.speed_m_s / setup.ship.design_speed,
        rudder_deg,
        10.0,
    );
    Ok(InitialTurning {
        manoeuvre: "initial_turning",
        conditions: Conditions::of(&run),
        rudder_deg,
        heading_change_deg: change,
        distance_m: dist,
        distance_l: dist / l,
        advance_m: adv,
        time_s: t,
        imo: vec![
            Verdict::at_most(
                "distance to 10 deg heading change <= 2.5 L",
                dist / l,
                imo::INITIAL_TURNING_L,
                "L",
            )
            .outside(why),
        ],
        validity_exceedances: exceedances(&run.vessel),
        track: std::mem::take(&mut run.track),
    })
}
