//! IMO MSC.137(76), "Standards for ship manoeuvrability" (2002), criteria of section 5.3, as
//! README "Models and their sources" quotes them (checked at imorules.com):
//! - turning ability, 35 deg rudder: advance <= 4.5 L, tactical diameter <= 5 L;
//! - initial turning, 10 deg rudder: <= 2.5 L travelled by a 10 deg heading change;
//! - 10/10 zig-zag: first overshoot <= 10 deg (L/V < 10 s), <= 20 deg (L/V >= 30 s), else
//!   5 + 0.5 L/V deg; second overshoot <= 25 deg, 40 deg, else 17.5 + 0.75 L/V deg;
//! - 20/20 zig-zag: first overshoot <= 25 deg;
//! - stopping: track reach <= 15 L (an Administration may allow up to 20 L for large ships).
//!
//! The standards apply in deep, unrestricted water. A verdict outside the standard's conditions
//! (another rudder angle, shallow water) is still computed, and marked `applicable = false`.

use serde::Serialize;

#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Verdict {
    pub criterion: String,
    pub value: f64,
    pub limit: f64,
    pub unit: &'static str,
    pub pass: bool,
    /// False when the manoeuvre was not run in the standard's conditions.
    pub applicable: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
}

impl Verdict {
    pub fn at_most(
        criterion: impl Into<String>,
        value: f64,
        limit: f64,
        unit: &'static str,
    ) -> Self {
        Self {
            criterion: criterion.into(),
            value,
            limit,
            unit,
            pass: value <= limit,
            applicable: true,
            note: None,
        }
    }

    /// Mark as outside the standard's conditions when `why` is Some.
    pub fn outside(mut self, why: Option<String>) -> Self {
        if let Some(w) = why {
            self.applicable = false;
            self.note = Some(w);
        }
        self
    }

    pub fn label(&self) -> &'static str {
        match (self.pass, self.applicable) {
            (true, true) => "PASS",
            (false, true) => "FAIL",
            (true, false) => "pass (not applicable)",
            (false, false) => "fail (not applicable)",
        }
    }
}

/// The test speed must be at least this fraction of the service speed (MSC.137(76) 4.2.1,
/// 90 % of the speed at 85 % MCR; narrows takes the ship's design speed as the service speed).
pub const TEST_SPEED_FRACTION: f64 = 0.9;

/// Why a verdict does not apply: not deep water, too slow an approach, or not the standard
/// rudder angle. `speed_ratio` is the approach speed over the design speed.
pub fn conditions_note(
    deep: bool,
    speed_ratio: f64,
    rudder_deg: f64,
    standard_rudder_deg: f64,
) -> Option<String> {
    let mut why = Vec::new();
    if !deep {
        why.push("the standard applies in deep, unrestricted water".to_string());
    }
    if speed_ratio < TEST_SPEED_FRACTION - 1e-9 {
        why.push(format!(
            "the test speed must be at least {:.0} % of the design speed",
            100.0 * TEST_SPEED_FRACTION
        ));
    }
    if (rudder_deg.abs() - standard_rudder_deg).abs() > 1e-9 {
        why.push(format!(
            "the criterion is defined for {standard_rudder_deg} deg rudder"
        ));
    }
    (!why.is_empty()).then(|| why.join("; "))
}

pub const ADVANCE_L: f64 = 4.5;
pub const TACTICAL_DIAMETER_L: f64 = 5.0;
pub const INITIAL_TURNING_L: f64 = 2.5;
pub const TRACK_REACH_L: f64 = 15.0;
pub const ZIGZAG_20_FIRST_DEG: f64 = 25.0;

/// 10/10 zig-zag first-overshoot limit, deg, for L/V in s.
pub fn zigzag10_first_limit_deg(l_over_v: f64) -> f64 {
    if l_over_v < 10.0 {
        10.0
    } else if l_over_v >= 30.0 {
        20.0
    } else {
        5.0 + 0.5 * l_over_v
    }
}

/// 10/10 zig-zag second-overshoot limit, deg.
pub fn zigzag10_second_limit_deg(l_over_v: f64) -> f64 {
    if l_over_v < 10.0 {
        25.0
    } else if l_over_v >= 30.0 {
        40.0
    } else {
        17.5 + 0.75 * l_over_v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zigzag_limits_are_continuous() {
        assert_eq!(zigzag10_first_limit_deg(5.0), 10.0);
        assert!((zigzag10_first_limit_deg(10.0) - 10.0).abs() < 1e-12);
        assert!((zigzag10_first_limit_deg(29.999) - 20.0).abs() < 1e-3);
        assert_eq!(zigzag10_first_limit_deg(60.0), 20.0);
        assert!((zigzag10_second_limit_deg(10.0) - 25.0).abs() < 1e-12);
        assert!((zigzag10_second_limit_deg(29.999) - 40.0).abs() < 1e-3);
    }

    #[test]
    fn verdicts() {
        let v = Verdict::at_most("tactical diameter", 3.0, 5.0, "L");
        assert!(v.pass && v.applicable);
        let v = v.outside(conditions_note(false, 1.0, 20.0, 35.0));
        assert!(!v.applicable);
        assert!(v.note.unwrap().contains("35 deg"));
        assert!(conditions_note(true, 1.0, -35.0, 35.0).is_none());
        assert!(
            conditions_note(true, 0.5, -35.0, 35.0)
                .unwrap()
                .contains("90 %")
        );
    }
}
