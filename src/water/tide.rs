//! The water level over time: a tide (or any level series: surge, a river's stage), one per
//! fairway, added to every leg's charted depth (README "Harbour throughput and risk studies", "water-level time
//! series"; tidal windows in [`crate::traffic::window`]).
//!
//! The series is given as times, s from the run's start, and levels, m above the fairway's
//! datum (the datum of its depths: negative below it), either inline in the scenario or as a
//! CSV file with a header and the columns `t_s,level_m`. Between the points the level is
//! linear in time. It must cover the whole run: a run that would outlast it, or start before
//! it, is refused rather than extrapolated ([`Tide::check_covers`]).
//!
//! In the world the level raises the depth every vessel senses, and the channel's section
//! with it ([`raise`]); the banks' toes stay where they are (they are on the bottom).

use serde::{Deserialize, Serialize};

use crate::error::InputError;
use crate::interaction::squat::Section;

/// A level series as the scenario gives it: a CSV file, or the points inline.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TideSpec {
    /// A CSV file (`t_s,level_m`, a header line first), relative to the scenario.
    #[serde(default)]
    pub file: Option<String>,
    #[serde(default)]
    pub times_s: Option<Vec<f64>>,
    #[serde(default)]
    pub level_m: Option<Vec<f64>>,
}

/// The water level above datum, m, at times, s: at least two points, times increasing.
#[derive(Debug, Clone, PartialEq)]
pub struct Tide {
    pub times_s: Vec<f64>,
    pub level_m: Vec<f64>,
}

impl Tide {
    /// A series from its points, checked: `source` and `field` name where it came from.
    pub fn new(
        times_s: Vec<f64>,
        level_m: Vec<f64>,
        source: &str,
        field: &str,
    ) -> Result<Tide, InputError> {
        let bad = |problem: String, fix: &str| InputError::new(source, field, problem, fix);
        if times_s.len() != level_m.len() {
            return Err(bad(
                format!("{} times but {} levels", times_s.len(), level_m.len()),
                "give one level per time",
            ));
        }
        if times_s.len() < 2 {
            return Err(bad(
                format!("{} point(s): a series needs two at least", times_s.len()),
                "give the level at two times or more, covering the run",
            ));
        }
        for (k, (&t, &h)) in times_s.iter().zip(&level_m).enumerate() {
            if !t.is_finite() || !h.is_finite() {
                return Err(bad(
                    format!("point {k} is not a number (t {t}, level {h})"),
                    "give finite times, s, and levels, m",
                ));
            }
            if k > 0 && t <= times_s[k - 1] {
                return Err(bad(
                    format!("time {t} s at point {k} is not after {} s", times_s[k - 1]),
                    "give the times in increasing order, each once",
                ));
            }
        }
        Ok(Tide { times_s, level_m })
    }

    /// Read a CSV series, `t_s,level_m` with a header line.
    pub fn parse_csv(text: &str, source: &str) -> Result<Tide, InputError> {
        let mut lines = text
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty());
        let header = lines.next().map(|(_, l)| l.trim().replace(' ', ""));
        if header.as_deref() != Some("t_s,level_m") {
            return Err(InputError::new(
                source,
                "",
                format!(
                    "the header is '{}', not 't_s,level_m'",
                    header.unwrap_or_default()
                ),
                "start the file with the line t_s,level_m",
            ));
        }
        let (mut times, mut levels) = (Vec::new(), Vec::new());
        for (n, l) in lines {
            let mut parts = l.split(',').map(str::trim);
            let parsed = (parts.next(), parts.next(), parts.next());
            let (Some(t), Some(h), None) = parsed else {
                return Err(InputError::new(
                    source,
                    format!("line {}", n + 1),
                    format!("'{l}' is not two fields"),
                    "give each line as t_s,level_m",
                ));
            };
            let num = |s: &str, what: &str| {
                s.parse::<f64>().map_err(|_| {
                    InputError::new(
                        source,
                        format!("line {}", n + 1),
                        format!("{what} '{s}' is not a number"),
                        "give numbers: seconds from the run's start, metres above datum",
                    )
                })
            };
            times.push(num(t, "time")?);
            levels.push(num(h, "level")?);
        }
        Tide::new(times, levels, source, "")
    }

    /// The level at time `t_s`, m (held at the ends outside the series; runs are checked to
    /// lie within it).
    pub fn level_at(&self, t_s: f64) -> f64 {
        let t = &self.times_s;
        let k = t.partition_point(|&x| x <= t_s);
        if k == 0 {
            return self.level_m[0];
        }
        if k == t.len() {
            return self.level_m[k - 1];
        }
        let f = (t_s - t[k - 1]) / (t[k] - t[k - 1]);
        self.level_m[k - 1] + f * (self.level_m[k] - self.level_m[k - 1])
    }

    /// The lowest level over [`from_s`, `to_s`], m: the level is linear between points, so
    /// its least is at an end or at a point within.
    pub fn lowest(&self, from_s: f64, to_s: f64) -> f64 {
        let inner = self
            .times_s
            .iter()
            .zip(&self.level_m)
            .filter(|(t, _)| **t > from_s && **t < to_s)
            .map(|(_, h)| *h);
        inner
            .chain([self.level_at(from_s), self.level_at(to_s)])
            .fold(f64::INFINITY, f64::min)
    }

    /// Refuse a run of `duration_s` from time 0 that the series does not cover.
    pub fn check_covers(
        &self,
        duration_s: f64,
        source: &str,
        field: &str,
    ) -> Result<(), InputError> {
        let (first, last) = (self.times_s[0], self.times_s[self.times_s.len() - 1]);
        if first > 0.0 || last < duration_s {
            return Err(InputError::new(
                source,
                field,
                format!(
                    "the water-level series covers {first} s to {last} s, not the run's 0 s to {duration_s} s"
                ),
                "extend the series to cover the whole run (levels are not extrapolated), or shorten the run",
            ));
        }
        Ok(())
    }
}

/// The water `depth_m` and `section` raised by `level_m` (negative: lowered). The depth moves
/// by the level; a channel's area by the level times its waterline width, which is left as it
/// is (the slopes' widening, level^2 times the slope, is second order: 0.3 % of the area for
/// a metre on 1:3 banks in a 100 m wide, 10 m deep channel).
pub fn raise(depth_m: f64, section: Section, level_m: f64) -> (f64, Section) {
    let section = match section {
        Section::Open => Section::Open,
        Section::Channel {
            area_m2,
            top_width_m,
        } => Section::Channel {
            area_m2: area_m2 + level_m * top_width_m,
            top_width_m,
        },
    };
    (depth_m + level_m, section)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tide() -> Tide {
        Tide::new(
            vec![0.0, 3600.0, 7200.0],
            vec![1.0, -1.0, 2.0],
            "t",
            "water.tide",
        )
        .unwrap()
    }

    #[test]
    fn the_level_is_linear_between_points_and_its_least_is_found() {
        let t = tide();
        assert_eq!(t.level_at(0.0), 1.0);
        assert!((t.level_at(1800.0) - 0.0).abs() < 1e-12);
        assert!((t.level_at(5400.0) - 0.5).abs() < 1e-12);
        // Over an interval holding the low water, the least is the low water itself.
        assert_eq!(t.lowest(1000.0, 5000.0), -1.0);
        // Over one between points, the lower end.
        assert!((t.lowest(100.0, 900.0) - (1.0 - 2.0 * 900.0 / 3600.0)).abs() < 1e-12);
    }

    #[test]
    fn a_series_must_cover_the_run_and_be_well_formed() {
        let t = tide();
        assert!(t.check_covers(7200.0, "t", "water.tide").is_ok());
        let e = t.check_covers(7201.0, "t", "water.tide").unwrap_err();
        assert!(e.problem.contains("not the run's 0 s to 7201 s"), "{e}");
        assert!(Tide::new(vec![0.0, 0.0], vec![1.0, 1.0], "t", "f").is_err());
        assert!(Tide::new(vec![0.0], vec![1.0], "t", "f").is_err());
        assert!(Tide::new(vec![0.0, 1.0], vec![1.0], "t", "f").is_err());
        assert!(Tide::new(vec![0.0, f64::NAN], vec![1.0, 1.0], "t", "f").is_err());
        let csv = Tide::parse_csv("t_s,level_m\n0,0.5\n60, 1.5\n", "tide.csv").unwrap();
        assert_eq!(csv.level_at(30.0), 1.0);
        assert!(Tide::parse_csv("t,h\n0,1\n", "tide.csv").is_err());
        assert!(Tide::parse_csv("t_s,level_m\n0,x\n", "tide.csv").is_err());
    }

    #[test]
    fn raising_the_water_adds_the_level_times_the_waterline_width() {
        let s = Section::Channel {
            area_m2: 1000.0,
            top_width_m: 120.0,
        };
        let (h, r) = raise(10.0, s, 1.5);
        assert_eq!(h, 11.5);
        assert_eq!(
            r,
            Section::Channel {
                area_m2: 1180.0,
                top_width_m: 120.0
            }
        );
        // Zero level: unchanged.
        assert_eq!(raise(10.0, s, 0.0), (10.0, s));
    }
}
