//! The IMO standard manoeuvres (MSC.137(76), 2002): turning circle, zig-zag, initial turning and
//! stopping, each with its metrics and the IMO verdict. Deep water, or a given depth.
//!
//! Every manoeuvre starts from a steady straight approach: the vessel sails at the approach
//! speed with the rpm that self-propels it in that water ([`crate::ship::Vessel::self_propulsion_rps`]),
//! and at t = 0 the order is given (rudder, or engine astern). Positions are taken at midship, as
//! MSC.137(76) section 4.2 defines them, and crossing points (90 deg, 180 deg, ...) are
//! interpolated linearly between steps so that results converge with dt.

pub mod imo;
pub mod initial_turning;
pub mod report;
pub mod stopping;
pub mod turning;
pub mod zigzag;

use std::sync::Arc;

use serde::Serialize;

use crate::error::{Divergence, InputError};
use crate::ship::{Integrator, ModelOptions, Ship, Vessel};
use crate::units::{deg, ms_to_kn, rps_to_rpm};

/// The conditions of a manoeuvre.
#[derive(Debug, Clone)]
pub struct Setup {
    pub ship: Arc<Ship>,
    /// Water depth, m; infinite for deep water.
    pub depth_m: f64,
    /// Approach speed, m/s.
    pub speed_m_s: f64,
    pub dt_s: f64,
    pub integrator: Integrator,
    pub options: ModelOptions,
}

impl Setup {
    /// Deep water at the ship's design speed, dt = 0.1 s, RK4, clamp policy.
    pub fn design(ship: Arc<Ship>) -> Self {
        Self {
            depth_m: f64::INFINITY,
            speed_m_s: ship.design_speed,
            dt_s: 0.1,
            integrator: Integrator::Rk4,
            options: ModelOptions::default(),
            ship,
        }
    }

    /// Check the conditions; `what` names where each came from (file or flag) in errors.
    pub fn validate(
        &self,
        depth_src: &str,
        speed_src: &str,
        dt_src: &str,
    ) -> Result<(), InputError> {
        if !(self.dt_s.is_finite() && self.dt_s > 0.0 && self.dt_s <= 5.0) {
            return Err(InputError::new(
                dt_src,
                "dt",
                format!("{} s is not a usable time step", self.dt_s),
                "give a time step between 0 and 5 s (0.1 s is the default)",
            ));
        }
        if !(self.speed_m_s.is_finite() && self.speed_m_s > 0.0) {
            return Err(InputError::new(
                speed_src,
                "speed",
                format!(
                    "{} kn is not a usable approach speed",
                    ms_to_kn(self.speed_m_s)
                ),
                "give a positive speed in knots",
            ));
        }
        check_depth(self.depth_m, self.ship.draught, depth_src)
    }

    /// Time scale L/V, s.
    pub fn l_over_v(&self) -> f64 {
        self.ship.lpp / self.speed_m_s
    }
}

/// Which standard manoeuvre.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, serde::Deserialize, clap::ValueEnum)]
#[serde(rename_all = "snake_case")]
pub enum Kind {
    Turning,
    Zigzag,
    InitialTurning,
    Stopping,
}

/// The orders of a manoeuvre; what is left out takes the standard's value: 35 deg rudder for
/// turning, 10 deg for zig-zag and initial turning, a heading check equal to the rudder angle,
/// and full astern at minus the design rpm.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Orders {
    pub rudder_deg: Option<f64>,
    pub heading_check_deg: Option<f64>,
    pub astern_rpm: Option<f64>,
}

/// Run one manoeuvre. `speed_src` names where the approach speed came from, for errors.
pub fn run(
    kind: Kind,
    setup: &Setup,
    orders: &Orders,
    speed_src: &str,
) -> Result<report::Report, crate::Error> {
    use report::Report;
    Ok(match kind {
        Kind::Turning => Report::Turning(turning::run(
            setup,
            orders.rudder_deg.unwrap_or(35.0),
            speed_src,
        )?),
        Kind::Zigzag => {
            let a = orders.rudder_deg.unwrap_or(10.0);
            let check = orders.heading_check_deg.unwrap_or(a.abs());
            Report::Zigzag(zigzag::run(setup, a, check, speed_src)?)
        }
        Kind::InitialTurning => Report::InitialTurning(initial_turning::run(
            setup,
            orders.rudder_deg.unwrap_or(10.0),
            speed_src,
        )?),
        Kind::Stopping => Report::Stopping(stopping::run(setup, orders.astern_rpm, speed_src)?),
    })
}

/// Depth must be positive, finite or deep, and greater than the draught.
pub fn check_depth(depth_m: f64, draught_m: f64, source: &str) -> Result<(), InputError> {
    if depth_m.is_nan() || depth_m <= 0.0 {
        return Err(InputError::new(
            source,
            "depth",
            format!("{depth_m} m is not a water depth"),
            "give a positive depth in metres, or leave it out for deep water",
        ));
    }
    if depth_m <= draught_m {
        return Err(InputError::new(
            source,
            "depth",
            format!(
                "{depth_m} m is at or below the ship's draught of {draught_m} m: the ship is aground"
            ),
            format!("give a depth greater than {draught_m} m (H/T > 1)"),
        ));
    }
    Ok(())
}

/// One sample of a manoeuvre's track.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Sample {
    pub t_s: f64,
    pub x_m: f64,
    pub y_m: f64,
    pub heading_deg: f64,
    pub u_m_s: f64,
    pub v_m_s: f64,
    pub r_deg_s: f64,
    pub speed_kn: f64,
    pub rudder_deg: f64,
    pub rudder_order_deg: f64,
    pub rpm: f64,
    pub squat_m: f64,
}

impl Sample {
    pub fn of(v: &Vessel) -> Self {
        let [x, y, psi, u, vv, r] = v.state;
        Self {
            t_s: v.time,
            x_m: x,
            y_m: y,
            heading_deg: deg(psi),
            u_m_s: u,
            v_m_s: vv,
            r_deg_s: deg(r),
            speed_kn: ms_to_kn(v.speed()),
            rudder_deg: deg(v.rudder),
            rudder_order_deg: deg(v.rudder_order),
            rpm: rps_to_rpm(v.rps),
            squat_m: v.sensed.squat,
        }
    }
}

/// A running manoeuvre: the vessel, its track and the approach it started from.
pub struct Run {
    pub vessel: Vessel,
    pub setup: Setup,
    pub track: Vec<Sample>,
    /// Record a track sample every this many steps (about one per second).
    every: usize,
    steps: usize,
    pub approach_rps: f64,
    /// Path length sailed since t = 0, m.
    pub distance_m: f64,
}

impl Run {
    /// Start steady on a straight course, heading north at the origin.
    pub fn start(setup: &Setup, speed_src: &str) -> Result<Self, InputError> {
        let mut vessel = Vessel::new(
            setup.ship.name.clone(),
            setup.ship.clone(),
            setup.depth_m,
            setup.options,
        );
        let n = vessel.self_propulsion_rps(setup.speed_m_s).ok_or_else(|| {
            InputError::new(
                speed_src,
                "speed",
                format!(
                    "{} cannot hold {:.2} kn in this water within its max rpm",
                    setup.ship.name,
                    ms_to_kn(setup.speed_m_s)
                ),
                "give a lower approach speed, or raise propeller.max_rpm in the ship file",
            )
        })?;
        vessel.state = [0.0, 0.0, 0.0, setup.speed_m_s, 0.0, 0.0];
        vessel.rps = n;
        vessel.rps_order = n;
        vessel.sense(0.0);
        let every = ((1.0 / setup.dt_s).round() as usize).max(1);
        let mut run = Self {
            track: vec![Sample::of(&vessel)],
            vessel,
            setup: setup.clone(),
            every,
            steps: 0,
            approach_rps: n,
            distance_m: 0.0,
        };
        run.track.reserve(4096);
        Ok(run)
    }

    /// One step; returns the state before it, for interpolating crossings.
    pub fn step(&mut self) -> Result<[f64; 6], Divergence> {
        let before = self.vessel.state;
        self.vessel.step(self.setup.dt_s, self.setup.integrator)?;
        let after = self.vessel.state;
        self.distance_m += ((after[0] - before[0]).powi(2) + (after[1] - before[1]).powi(2)).sqrt();
        self.steps += 1;
        if self.steps.is_multiple_of(self.every) {
            self.track.push(Sample::of(&self.vessel));
        }
        Ok(before)
    }

    /// Close the track with the final state.
    pub fn finish(&mut self) {
        if self.track.last().map(|s| s.t_s) != Some(self.vessel.time) {
            self.track.push(Sample::of(&self.vessel));
        }
    }

    /// Time limit for a manoeuvre that takes `l_over_v_units` of L/V.
    pub fn limit_s(&self, l_over_v_units: f64) -> f64 {
        l_over_v_units * self.setup.l_over_v()
    }
}

/// Linear interpolation of `a` to `b` at the fraction where `fa` to `fb` crosses `level`.
pub fn crossing(fa: f64, fb: f64, level: f64) -> f64 {
    if fb == fa {
        1.0
    } else {
        ((level - fa) / (fb - fa)).clamp(0.0, 1.0)
    }
}

/// Validity exceedances of a run, for reports.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct ExceedanceRow {
    pub model: &'static str,
    pub input: &'static str,
    pub steps: u64,
    pub time_s: f64,
}

pub fn exceedances(v: &Vessel) -> Vec<ExceedanceRow> {
    v.validity
        .exceeded()
        .map(|(m, e)| ExceedanceRow {
            model: m.name(),
            input: e.first_input.unwrap_or(""),
            steps: e.steps,
            time_s: e.time_s,
        })
        .collect()
}

/// Conditions of a manoeuvre, as every report states them.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Conditions {
    pub ship: String,
    pub lpp_m: f64,
    /// None in deep water.
    pub depth_m: Option<f64>,
    pub h_over_t: Option<f64>,
    pub approach_speed_kn: f64,
    pub approach_rpm: f64,
    pub l_over_v_s: f64,
    pub dt_s: f64,
    pub integrator: Integrator,
    pub options: ModelOptions,
}

impl Conditions {
    pub fn of(run: &Run) -> Self {
        let s = &run.setup;
        let deep = !s.depth_m.is_finite();
        Self {
            ship: s.ship.name.clone(),
            lpp_m: s.ship.lpp,
            depth_m: (!deep).then_some(s.depth_m),
            h_over_t: (!deep).then_some(s.depth_m / s.ship.draught),
            approach_speed_kn: ms_to_kn(s.speed_m_s),
            approach_rpm: rps_to_rpm(run.approach_rps),
            l_over_v_s: s.l_over_v(),
            dt_s: s.dt_s,
            integrator: s.integrator,
            options: s.options,
        }
    }
}
