//! Zig-zag A/A (MSC.137(76) sections 4.2 and 5.3.3): from a steady approach the rudder is put
//! A deg to starboard; when the heading has changed A deg to starboard it is reversed to A deg
//! port; when the heading has changed A deg to port, reversed again, and so on.
//! - overshoot k: how far the heading swings beyond A after the k-th reversal, deg;
//! - initial turning time: from the first order to the first reversal, s;
//! - time to the k-th overshoot peak, s; period: between the first and third reversals, s.

use serde::Serialize;

use super::imo::{self, Verdict};
use super::{Conditions, ExceedanceRow, Run, Sample, Setup, Sources, exceedances};
use crate::error::Error;
use crate::units::{deg, rad};

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Zigzag {
    pub manoeuvre: &'static str,
    pub conditions: Conditions,
    pub rudder_deg: f64,
    pub heading_check_deg: f64,
    pub first_overshoot_deg: f64,
    pub second_overshoot_deg: f64,
    pub third_overshoot_deg: f64,
    pub initial_turning_time_s: f64,
    pub time_to_first_overshoot_s: f64,
    pub period_s: Option<f64>,
    pub imo: Vec<Verdict>,
    pub validity_exceedances: Vec<ExceedanceRow>,
    #[serde(skip)]
    pub track: Vec<Sample>,
}

/// The side the rudder is put to next in a zig-zag: reversed once the heading has changed
/// `check_deg` to the side it is put to (`side` +1 starboard, -1 port; `change_deg` from the
/// initial heading, positive to starboard).
pub fn reversed_side(side: f64, change_deg: f64, check_deg: f64) -> f64 {
    if side * change_deg >= check_deg {
        -side
    } else {
        side
    }
}

/// Zig-zag with rudder `rudder_deg` and heading check `check_deg` (10/10, 20/20, ...),
/// starboard first for a positive rudder angle, port first for a negative one.
pub fn run(setup: &Setup, rudder_deg: f64, check_deg: f64, src: &Sources) -> Result<Zigzag, Error> {
    let a = rudder_deg.abs();
    let mut run = Run::start(setup, src)?;
    // The direction the rudder is currently ordered.
    let mut side = if rudder_deg < 0.0 { -1.0 } else { 1.0 };
    run.vessel.rudder_order = rad(side * a);
    let limit = run.limit_s(100.0);
    let mut reversals: Vec<f64> = Vec::with_capacity(4);
    let mut overshoots: Vec<(f64, f64)> = Vec::with_capacity(3); // (deg, time of peak)
    let mut extreme = 0.0f64;
    let mut extreme_t = 0.0;
    loop {
        run.step()?;
        let h = deg(run.vessel.state[2]);
        let t = run.vessel.time;
        if reversed_side(side, h, check_deg) != side {
            reversals.push(t);
            side = -side;
            run.vessel.rudder_order = rad(side * a);
            extreme = h;
            extreme_t = t;
        } else if !reversals.is_empty() {
            // After a reversal to `side`, the heading still swings the other way: track its peak.
            if -side * h > -side * extreme {
                extreme = h;
                extreme_t = t;
            } else if overshoots.len() < reversals.len() && -side * (extreme - h) > 1e-9 {
                // The yaw rate has changed sign: the peak is passed.
                overshoots.push((extreme.abs() - check_deg, extreme_t));
            }
        }
        if overshoots.len() >= 3 || t > limit {
            break;
        }
    }
    run.finish();
    if overshoots.len() < 2 {
        return Err(Error::Input(src.rudder.error(
            format!(
                "the {a}/{check_deg} zig-zag did not complete two overshoots within {limit:.0} s"
            ),
            "use a larger rudder angle or a smaller heading check",
        )));
    }
    let third = overshoots.get(2).map_or(f64::NAN, |o| o.0);
    let lv = setup.l_over_v();
    let deep = !setup.depth_m.is_finite();
    let mut verdicts = Vec::new();
    if (a - 10.0).abs() < 1e-9 && (check_deg - 10.0).abs() < 1e-9 {
        let why = imo::conditions_note(deep, setup.speed_m_s / setup.ship.design_speed, a, 10.0);
        verdicts.push(
            Verdict::at_most(
                "10/10 first overshoot",
                overshoots[0].0,
                imo::zigzag10_first_limit_deg(lv),
                "deg",
            )
            .outside(why.clone()),
        );
        verdicts.push(
            Verdict::at_most(
                "10/10 second overshoot",
                overshoots[1].0,
                imo::zigzag10_second_limit_deg(lv),
                "deg",
            )
            .outside(why),
        );
    } else if (a - 20.0).abs() < 1e-9 && (check_deg - 20.0).abs() < 1e-9 {
        let why = imo::conditions_note(deep, setup.speed_m_s / setup.ship.design_speed, a, 20.0);
        verdicts.push(
            Verdict::at_most(
                "20/20 first overshoot",
                overshoots[0].0,
                imo::ZIGZAG_20_FIRST_DEG,
                "deg",
            )
            .outside(why),
        );
    }
    Ok(Zigzag {
        manoeuvre: "zigzag",
        conditions: Conditions::of(&run),
        rudder_deg: a,
        heading_check_deg: check_deg,
        first_overshoot_deg: overshoots[0].0,
        second_overshoot_deg: overshoots[1].0,
        third_overshoot_deg: third,
        initial_turning_time_s: reversals[0],
        time_to_first_overshoot_s: overshoots[0].1,
        period_s: (reversals.len() >= 3).then(|| reversals[2] - reversals[0]),
        imo: verdicts,
        validity_exceedances: exceedances(&run.vessel),
        track: std::mem::take(&mut run.track),
    })
}
