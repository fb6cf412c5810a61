//! Turning circle (MSC.137(76) sections 4.2 and 5.3.1): from a steady approach the rudder is
//! put over (35 deg for the standard) and held. Measured at midship, from the rudder order:
//! - advance: distance along the original course when the heading has changed 90 deg;
//! - transfer: distance across it at 90 deg; tactical diameter: across it at 180 deg;
//! - steady turning diameter D = 2 U / |r|, averaged over heading changes 360-540 deg;
//! - speed loss: 1 - U_steady / U_approach; times to 90 and 180 deg.
//!
//! Distances are also given in ship lengths (`_l`).

use serde::Serialize;

use super::imo::{self, Verdict};
use super::{Conditions, ExceedanceRow, Run, Sample, Setup, Sources, crossing, exceedances};
use crate::error::Error;
use crate::units::{deg, ms_to_kn, rad};

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Turning {
    pub manoeuvre: &'static str,
    pub conditions: Conditions,
    pub rudder_deg: f64,
    pub advance_m: f64,
    pub advance_l: f64,
    pub transfer_m: f64,
    pub transfer_l: f64,
    pub tactical_diameter_m: f64,
    pub tactical_diameter_l: f64,
    pub steady_turning_diameter_m: f64,
    pub steady_turning_diameter_l: f64,
    pub steady_speed_kn: f64,
    pub speed_loss_pct: f64,
    pub steady_yaw_rate_deg_s: f64,
    pub steady_drift_angle_deg: f64,
    pub time_to_90_deg_change_s: f64,
    pub time_to_180_deg_change_s: f64,
    pub max_squat_m: f64,
    pub imo: Vec<Verdict>,
    pub validity_exceedances: Vec<ExceedanceRow>,
    #[serde(skip)]
    pub track: Vec<Sample>,
}

/// Turn with `rudder_deg` (positive: starboard). Heading is followed to 540 deg.
pub fn run(setup: &Setup, rudder_deg: f64, src: &Sources) -> Result<Turning, Error> {
    let mut run = Run::start(setup, src)?;
    let side = if rudder_deg >= 0.0 { 1.0 } else { -1.0 };
    run.vessel.rudder_order = rad(rudder_deg);
    let limit = run.limit_s(120.0);
    // (advance, transfer, time) at 90 deg; (transfer, time) at 180 deg.
    let mut at90: Option<[f64; 3]> = None;
    let mut at180: Option<[f64; 2]> = None;
    let (mut sum_u, mut sum_r, mut sum_beta, mut count) = (0.0, 0.0, 0.0, 0usize);
    let mut max_squat: f64 = 0.0;
    loop {
        let t0 = run.vessel.time;
        let b = run.step()?;
        let a = run.vessel.state;
        max_squat = max_squat.max(run.vessel.sensed.squat.max_m());
        let (h0, h1) = (deg(b[2]) * side, deg(a[2]) * side);
        let dt = run.vessel.time - t0;
        if at90.is_none() && h1 >= 90.0 {
            let f = crossing(h0, h1, 90.0);
            let lerp = |i: usize| b[i] + f * (a[i] - b[i]);
            at90 = Some([lerp(0), lerp(1) * side, t0 + f * dt]);
        }
        if at180.is_none() && h1 >= 180.0 {
            let f = crossing(h0, h1, 180.0);
            at180 = Some([b[1] + f * (a[1] - b[1]), t0 + f * dt]);
        }
        if (360.0..540.0).contains(&h1) {
            let u = (a[3] * a[3] + a[4] * a[4]).sqrt();
            sum_u += u;
            sum_r += a[5].abs();
            sum_beta += (-a[4]).atan2(a[3]);
            count += 1;
        }
        if h1 >= 540.0 || run.vessel.time > limit {
            break;
        }
    }
    run.finish();
    let l = setup.ship.lpp;
    let (Some([adv, tr, t90]), Some([td, t180])) = (at90, at180) else {
        return Err(Error::Input(src.rudder.error(
            format!(
                "with {rudder_deg} deg rudder the heading did not change 180 deg within {:.0} s",
                limit
            ),
            "use a larger rudder angle",
        )));
    };
    let td = td * side;
    let (u_ss, r_ss, beta_ss) = if count > 0 {
        let c = count as f64;
        (sum_u / c, sum_r / c, sum_beta / c)
    } else {
        let s = run.vessel.state;
        (
            (s[3] * s[3] + s[4] * s[4]).sqrt(),
            s[5].abs(),
            (-s[4]).atan2(s[3]),
        )
    };
    let std_d = 2.0 * u_ss / r_ss;
    let deep = !setup.depth_m.is_finite();
    let why = imo::conditions_note(
        deep,
        setup.speed_m_s / setup.ship.design_speed,
        rudder_deg,
        35.0,
    );
    let imo = vec![
        Verdict::at_most("advance <= 4.5 L", adv / l, imo::ADVANCE_L, "L").outside(why.clone()),
        Verdict::at_most(
            "tactical diameter <= 5 L",
            td / l,
            imo::TACTICAL_DIAMETER_L,
            "L",
        )
        .outside(why),
    ];
    Ok(Turning {
        manoeuvre: "turning",
        conditions: Conditions::of(&run),
        rudder_deg,
        advance_m: adv,
        advance_l: adv / l,
        transfer_m: tr,
        transfer_l: tr / l,
        tactical_diameter_m: td,
        tactical_diameter_l: td / l,
        steady_turning_diameter_m: std_d,
        steady_turning_diameter_l: std_d / l,
        steady_speed_kn: ms_to_kn(u_ss),
        speed_loss_pct: 100.0 * (1.0 - u_ss / setup.speed_m_s),
        steady_yaw_rate_deg_s: deg(r_ss) * side,
        steady_drift_angle_deg: deg(beta_ss),
        time_to_90_deg_change_s: t90,
        time_to_180_deg_change_s: t180,
        max_squat_m: max_squat,
        imo,
        validity_exceedances: exceedances(&run.vessel),
        track: std::mem::take(&mut run.track),
    })
}
