//! The concept-design depth check: the leg's depth against T + the largest squat of every
//! formula of [`crate::interaction::squat`] + a net underkeel allowance (the fleet file's
//! `net_ukc_m`), with the concept h/T guidance by wave exposure and a warning at a depth Froude
//! number Fnh = V / sqrt(g h) of 0.7 and above (README "Harbour throughput and risk studies").

use serde::Serialize;

use super::{Conditions, Tables, Waves};
use crate::fairway::Leg;
use crate::interaction::squat::{self, Formula, Section};
use crate::ship::Ship;
use crate::units::kn_to_ms;
use crate::validity::ValidityPolicy;

/// One squat formula's value.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SquatRow {
    pub formula: &'static str,
    pub source: &'static str,
    pub sinkage_m: f64,
    pub trim_m: f64,
    /// The larger of bow and stern squat, m.
    pub max_m: f64,
    /// The inputs outside the formula's fitted range.
    pub outside_fitted_range: Vec<&'static str>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DepthCheck {
    pub draught_m: f64,
    pub speed_kn: f64,
    pub depth_m: f64,
    /// Open water, or a channel section's blockage.
    pub section: String,
    pub squat: Vec<SquatRow>,
    pub max_squat_m: f64,
    pub max_squat_formula: &'static str,
    pub net_ukc_m: f64,
    pub required_m: f64,
    pub ok: bool,
    /// Depth minus the required depth, m (negative: too shallow by that much).
    pub margin_m: f64,
    pub verdict: String,
    pub h_over_t: f64,
    pub waves: Waves,
    pub guidance_h_over_t: f64,
    pub guidance_table: String,
    pub guidance_ok: bool,
    pub fnh: f64,
    pub fnh_warning_at: f64,
    pub fnh_warning: bool,
}

/// The leg's cross-section as the squat formulas see it: a trapezoid when both banks slope (or
/// are quays), open water when either side is open (as the fairway's sensing does).
pub fn leg_section(leg: &Leg) -> Section {
    let h = leg.depth_m;
    match (leg.left.slope(), leg.right.slope()) {
        (Some(kl), Some(kr)) => Section::Channel {
            area_m2: h * (leg.bottom_width_m + 0.5 * h * (kl + kr)),
            top_width_m: leg.bottom_width_m + h * (kl + kr),
        },
        _ => Section::Open,
    }
}

pub fn check(ship: &Ship, speed_kn: f64, leg: &Leg, c: &Conditions, t: &Tables) -> DepthCheck {
    let section = leg_section(leg);
    let input = squat::Input {
        speed_m_s: kn_to_ms(speed_kn),
        lpp_m: ship.lpp,
        beam_m: ship.beam,
        draught_m: ship.draught,
        block_coefficient: ship.block_coefficient,
        volume_m3: ship.displacement,
        depth_m: leg.depth_m,
        section,
        other_ships_area_m2: 0.0,
    };
    // A leg no deeper than the draught grounds the ship at rest: the squat formulas (all of
    // them for H > T) are not evaluated.
    let afloat = leg.depth_m > ship.draught;
    let rows: Vec<SquatRow> = Formula::ALL
        .iter()
        .filter(|_| afloat)
        .map(|&f| {
            let (s, o) = squat::evaluate(f, &input, ValidityPolicy::Clamp);
            SquatRow {
                formula: f.name(),
                source: f.source(),
                sinkage_m: s.sinkage_m,
                trim_m: s.trim_m,
                max_m: s.max_m(),
                outside_fitted_range: o.names().collect(),
            }
        })
        .collect();
    let top = rows.iter().fold(None::<&SquatRow>, |a, r| match a {
        Some(a) if a.max_m >= r.max_m => Some(a),
        _ => Some(r),
    });
    let max_squat_m = top.map_or(0.0, |r| r.max_m.max(0.0));
    let max_squat_formula = top.map_or("none: the depth is not more than the draught", |r| {
        r.formula
    });
    let required_m = ship.draught + max_squat_m + c.net_ukc_m;
    let margin_m = leg.depth_m - required_m;
    let ok = margin_m >= 0.0;
    let g = &t.depth_guidance;
    let guidance = match c.waves {
        Waves::Sheltered => g.sheltered,
        Waves::UpTo1m => g.up_to_1m,
        Waves::Above1m => g.above_1m,
    };
    let h_over_t = leg.depth_m / ship.draught;
    let fnh = input.fnh();
    DepthCheck {
        draught_m: ship.draught,
        speed_kn,
        depth_m: leg.depth_m,
        section: match section {
            Section::Open => "open water".into(),
            Section::Channel { area_m2, .. } => format!(
                "channel section {area_m2:.0} m^2, blockage S = {:.4}",
                squat::blockage(&input, false)
            ),
        },
        squat: rows,
        max_squat_m,
        max_squat_formula,
        net_ukc_m: c.net_ukc_m,
        required_m,
        ok,
        margin_m,
        verdict: if ok {
            format!("depth OK ({margin_m:.2} m to spare)")
        } else {
            format!("too shallow by {:.2} m", -margin_m)
        },
        h_over_t,
        waves: c.waves,
        guidance_h_over_t: guidance,
        guidance_table: g.table.clone(),
        guidance_ok: h_over_t >= guidance,
        fnh,
        fnh_warning_at: g.fnh_warning,
        fnh_warning: fnh >= g.fnh_warning,
    }
}
