//! Romisch (1989) bow and stern squat from the critical speed, README "Models and their sources".
//!
//!   S_b = C_V C_F K_dT T,   S_s = C_V K_dT T                               [m]
//!   C_V  = 8 (V/Vcr)^2 [ (V/Vcr - 0.5)^4 + 0.0625 ],  C_F = (10 Cb B/Lpp)^2
//!   K_dT = 0.155 sqrt(H/T)
//!   Vcr (unrestricted) = 0.58 [ (H/T)(Lpp/B) ]^0.125 sqrt(g H)
//!   Vcr (canal)        = [ 2 sin( asin(1 - S)/3 ) ]^1.5 sqrt(g hm),  hm = Ac / W_top
//!
//! The only formula here with both ends, so its trim needs no split. Validity (Briggs et al.
//! 2013): Cb 0.6-0.8, L/B 6.0-8.0, B/T 2.6-3.5, H/T 1.19-2.25, subcritical V <= Vcr. Under
//! clamp V/Vcr is held at 1, beyond which C_V is a fit with no meaning.

use super::{BoxRange, Input, Quantity, Section, Squat, blockage, range};
use crate::units::G;
use crate::validity::ValidityPolicy;

pub const BOX: &[BoxRange] = &[
    range(Quantity::BlockCoefficient, 0.6, 0.8),
    range(Quantity::LOverB, 6.0, 8.0),
    range(Quantity::BOverT, 2.6, 3.5),
    range(Quantity::HOverT, 1.19, 2.25),
    range(Quantity::SpeedOverCritical, 0.0, 1.0),
];

/// Romisch's critical speed Vcr, m/s.
pub fn critical_speed(i: &Input) -> f64 {
    match i.section {
        Section::Open => {
            let ht = i.depth_m / i.draught_m;
            0.58 * (ht * i.lpp_m / i.beam_m).powf(0.125) * (G * i.depth_m).sqrt()
        }
        Section::Channel {
            area_m2,
            top_width_m,
        } => {
            let s = blockage(i, false).min(1.0);
            let hm = area_m2 / top_width_m;
            (2.0 * ((1.0 - s).asin() / 3.0).sin()).powf(1.5) * (G * hm).sqrt()
        }
    }
}

pub fn squat(i: &Input, policy: ValidityPolicy) -> Squat {
    let mut x = i.speed_m_s.abs() / critical_speed(i);
    if policy == ValidityPolicy::Clamp {
        x = x.min(1.0);
    }
    let cv = 8.0 * x * x * ((x - 0.5).powi(4) + 0.0625);
    let cf = (10.0 * i.block_coefficient * i.beam_m / i.lpp_m).powi(2);
    let kdt = 0.155 * (i.depth_m / i.draught_m).sqrt();
    let stern = cv * kdt * i.draught_m;
    Squat::from_ends(cf * stern, stern)
}

#[cfg(test)]
mod tests {
    use super::super::tests::thesis_ship;
    use super::*;

    /// README "Models and their sources": Romisch unrestricted, thesis ship.
    #[test]
    fn thesis_ship_14_7() {
        assert!((critical_speed(&thesis_ship(1.0)) - 7.27).abs() < 5e-3);
        for (v, bow, stern) in [(2.0, 0.134, 0.058), (4.0, 0.514, 0.224)] {
            let s = squat(&thesis_ship(v), ValidityPolicy::Clamp);
            assert!((s.bow_m() - bow).abs() < 1.5e-3, "{v}: {}", s.bow_m());
            assert!((s.stern_m() - stern).abs() < 1.5e-3, "{v}: {}", s.stern_m());
        }
    }

    /// In a canal the critical speed falls with blockage, and it tends to the unrestricted
    /// shallow-water wave speed sqrt(g h) as S tends to 0.
    #[test]
    fn canal_critical_speed() {
        let mut i = thesis_ship(1.0);
        let vcr = |i: &Input| critical_speed(i);
        i.section = Section::Channel {
            area_m2: 1e9,
            top_width_m: 1e9 / 10.44,
        };
        let wide = vcr(&i);
        assert!(
            (wide / (9.81f64 * 10.44).sqrt() - 1.0).abs() < 1e-3,
            "{wide}"
        );
        i.section = Section::Channel {
            area_m2: 160.0 * 10.44,
            top_width_m: 160.0,
        };
        assert!(vcr(&i) < 0.8 * wide);
    }
}
