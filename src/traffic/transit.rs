//! One vessel's transit record (README "Harbour throughput and risk studies"): when it was due, entered and
//! arrived; every wait, with where and why; every leg it sailed, with when it entered and
//! left it; and the extremes of its passage (least under-keel clearance and where, largest
//! sinkage, least bank distance, largest rudder and drift angle).
//!
//! Choices:
//! - A leg is entered and left where the vessel's midship passes the leg's part of its
//!   route's track ([`LegPart`]), measured along the track it steers by.
//! - A wait is a span of time with one place and one reason ([`WaitReason`]): waiting to
//!   enter is split where its reason changes (behind another ship of its stream, the entry
//!   not clear, the tide), and a wait before a reach with a meeting rule is the time its
//!   helmsman was told to wait (from the stop order to the go).
//! - The bank distance is from the ship's side to the nearest bank's toe, across the
//!   channel, at the waterline's breadth (half the beam from the centreline): negative when
//!   its side is over the toe.
//! - The drift angle is atan2(-v, u), the angle of the velocity off the heading.

use serde::Serialize;

/// Why a vessel waits.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum WaitReason {
    /// Behind another ship of its stream, first come first served.
    Queue,
    /// Its entry point is not clear (a ship within [`super::ENTRY_CLEARANCE_L`], or a reach
    /// it would enter held by a ship coming the other way).
    EntryNotClear,
    /// Its tidal window is shut ([`super::window`]).
    Tide,
    /// Before a reach with a meeting rule, taken by a ship coming the other way.
    MeetingRule,
    /// Before a junction, cleared for a ship whose path through it crosses or nears its own
    /// ([`crate::helm::reach::Junction`]).
    Junction,
    /// Leaving a berth or an anchorage, for a gap in the traffic at the junction it joins
    /// ([`super::departure`]).
    Gap,
}

impl WaitReason {
    pub fn name(self) -> &'static str {
        match self {
            WaitReason::Queue => "queue",
            WaitReason::EntryNotClear => "entry_not_clear",
            WaitReason::Tide => "tide",
            WaitReason::MeetingRule => "meeting_rule",
            WaitReason::Junction => "junction",
            WaitReason::Gap => "gap",
        }
    }
}

/// One wait.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Wait {
    /// The node it waits at (its entry node, or the node before the reach).
    pub node: String,
    pub reason: WaitReason,
    pub start_s: f64,
    /// None while it goes on.
    pub end_s: Option<f64>,
}

impl Wait {
    /// How long, s, up to `now_s` if it goes on.
    pub fn duration_s(&self, now_s: f64) -> f64 {
        self.end_s.unwrap_or(now_s) - self.start_s
    }
}

/// One leg of a route's track: the leg, the nodes it is sailed from and to, and where its
/// part of the track starts and ends, m along the whole track.
#[derive(Debug, Clone, PartialEq)]
pub struct LegPart {
    pub leg: usize,
    pub from: usize,
    pub to: usize,
    pub start_m: f64,
    pub end_m: f64,
}

/// One leg sailed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Passage {
    pub leg: String,
    pub from: String,
    pub to: String,
    pub start_s: f64,
    pub end_s: Option<f64>,
    /// The length of the leg's part of the track sailed, m.
    pub distance_m: f64,
}

/// One vessel's transit, from its arrival to its destination.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Transit {
    /// World id, once it has entered.
    pub id: Option<usize>,
    pub vessel: String,
    /// Its fleet entry (the vessel class).
    pub class: String,
    pub ship: String,
    pub from: String,
    pub to: String,
    /// When it was due, s.
    pub due_s: f64,
    pub entered_s: Option<f64>,
    pub arrived_s: Option<f64>,
    pub route_m: f64,
    /// The route's time at the service speed held to each leg's limit, s: the transit
    /// without acceleration, turns or traffic.
    pub ideal_s: f64,
    pub min_ukc_m: f64,
    /// Where the least UKC was, m [north, east], and the leg.
    pub min_ukc_at_m: [f64; 2],
    pub min_ukc_leg: Option<String>,
    pub max_squat_m: f64,
    /// Least distance from its side to a bank's toe, m (infinite: no bank in range).
    pub min_bank_m: f64,
    /// Largest distance off its lane, m (to the lane's polyline: [`super::track::off_lane_m`]).
    pub max_cross_track_m: f64,
    /// Largest distance off its lane as a share of the bottom width of the leg it was on.
    pub max_off_lane_of_width: f64,
    pub max_rudder_deg: f64,
    pub max_drift_deg: f64,
    pub stranded: bool,
    /// When it stranded, s, and when it was cleared (taken out of the world,
    /// [`super::incident`]), s.
    pub stranded_s: Option<f64>,
    pub cleared_s: Option<f64>,
    /// Its hull model diverged, and it was taken out of the world ([`super::Traffic`]'s
    /// `drop_diverged`): when, and why.
    pub diverged: Option<(f64, String)>,
    pub waits: Vec<Wait>,
    pub passages: Vec<Passage>,
}

impl Transit {
    /// A transit due at `due_s`, not yet entered.
    #[allow(clippy::too_many_arguments)]
    pub fn due(
        vessel: String,
        class: String,
        ship: String,
        from: String,
        to: String,
        due_s: f64,
        route_m: f64,
        ideal_s: f64,
    ) -> Transit {
        Transit {
            id: None,
            vessel,
            class,
            ship,
            from,
            to,
            due_s,
            entered_s: None,
            arrived_s: None,
            route_m,
            ideal_s,
            min_ukc_m: f64::INFINITY,
            min_ukc_at_m: [f64::NAN; 2],
            min_ukc_leg: None,
            max_squat_m: 0.0,
            min_bank_m: f64::INFINITY,
            max_cross_track_m: 0.0,
            max_off_lane_of_width: 0.0,
            max_rudder_deg: 0.0,
            max_drift_deg: 0.0,
            stranded: false,
            stranded_s: None,
            cleared_s: None,
            diverged: None,
            waits: Vec::new(),
            passages: Vec::new(),
        }
    }

    /// How long it waited to enter, s: from when it was due to the step it entered at (which
    /// may start a hair before the due time, within the step's rounding: never below zero).
    pub fn wait_s(&self) -> Option<f64> {
        self.entered_s.map(|e| (e - self.due_s).max(0.0))
    }

    /// Every wait's time, s, up to `now_s` for one that goes on: entering and at reaches.
    pub fn total_wait_s(&self, now_s: f64) -> f64 {
        // Folded from +0 (an empty f64 sum is -0, which prints as "-0").
        self.waits
            .iter()
            .map(|w| w.duration_s(now_s))
            .fold(0.0, |a, b| a + b)
    }

    /// Where it waited longest (none if it never waited).
    pub fn longest_wait(&self, now_s: f64) -> Option<&Wait> {
        self.waits
            .iter()
            .max_by(|a, b| a.duration_s(now_s).total_cmp(&b.duration_s(now_s)))
    }

    /// arrived, diverged, stranded, under_way or waiting.
    pub fn status(&self) -> &'static str {
        if self.diverged.is_some() {
            return "diverged";
        }
        match (self.entered_s, self.arrived_s, self.stranded) {
            (_, Some(_), _) => "arrived",
            (_, None, true) => "stranded",
            (Some(_), None, false) => "under_way",
            (None, _, _) => "waiting",
        }
    }

    /// Its wait now: with `reason` at `node` from `now_s` (the one going on carries on if it
    /// is the same), or none (the one going on ends).
    pub fn waiting(&mut self, wait: Option<(WaitReason, &str)>, now_s: f64) {
        let open = self.waits.last_mut().filter(|w| w.end_s.is_none());
        match (open, wait) {
            (Some(w), Some((r, n))) if w.reason == r && w.node == n => {}
            (open, wait) => {
                if let Some(w) = open {
                    w.end_s = Some(now_s);
                }
                if let Some((reason, node)) = wait {
                    self.waits.push(Wait {
                        node: node.to_string(),
                        reason,
                        start_s: now_s,
                        end_s: None,
                    });
                }
            }
        }
    }

    /// It is on leg part `part` (of its route's `parts`, with the fairway's names `leg_id`
    /// and `node_id`) at `now_s`: a new passage starts when the part changes.
    pub fn on_leg(
        &mut self,
        part: &LegPart,
        entered_at_m: f64,
        leg_id: &str,
        node_id: impl Fn(usize) -> String,
        now_s: f64,
    ) {
        if self
            .passages
            .last()
            .is_some_and(|p| p.end_s.is_none() && p.leg == leg_id)
        {
            return;
        }
        self.end_passage(now_s);
        self.passages.push(Passage {
            leg: leg_id.to_string(),
            from: node_id(part.from),
            to: node_id(part.to),
            start_s: now_s,
            end_s: None,
            distance_m: part.end_m - part.start_m.max(entered_at_m),
        });
    }

    /// The passage going on ends at `now_s`.
    pub fn end_passage(&mut self, now_s: f64) {
        if let Some(p) = self.passages.last_mut().filter(|p| p.end_s.is_none()) {
            p.end_s = Some(now_s);
        }
    }
}

/// The part of `parts` (ascending along the track) that `along_m` is on: the last one
/// starting at or before it.
pub fn part_at(parts: &[LegPart], along_m: f64) -> Option<&LegPart> {
    let k = parts.partition_point(|p| p.start_m <= along_m);
    parts.get(k.checked_sub(1)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn transit() -> Transit {
        Transit::due(
            "a-0".into(),
            "a".into(),
            "thesis".into(),
            "sea".into(),
            "berth".into(),
            10.0,
            1000.0,
            200.0,
        )
    }

    #[test]
    fn a_wait_is_split_where_its_reason_changes_and_ends_when_it_goes() {
        let mut t = transit();
        for (now, w) in [
            (10.0, Some((WaitReason::Queue, "sea"))),
            (20.0, Some((WaitReason::Queue, "sea"))),
            (30.0, Some((WaitReason::Tide, "sea"))),
            (50.0, None),
            (60.0, None),
            (70.0, Some((WaitReason::MeetingRule, "fork"))),
        ] {
            t.waiting(w, now);
        }
        let spans: Vec<_> = t
            .waits
            .iter()
            .map(|w| (w.reason, w.start_s, w.end_s))
            .collect();
        assert_eq!(
            spans,
            [
                (WaitReason::Queue, 10.0, Some(30.0)),
                (WaitReason::Tide, 30.0, Some(50.0)),
                (WaitReason::MeetingRule, 70.0, None)
            ]
        );
        assert_eq!(t.total_wait_s(100.0), 20.0 + 20.0 + 30.0);
        assert_eq!(t.longest_wait(100.0).unwrap().node, "fork");
    }

    #[test]
    fn a_passage_starts_when_the_leg_changes() {
        let parts = [
            LegPart {
                leg: 0,
                from: 0,
                to: 1,
                start_m: 0.0,
                end_m: 500.0,
            },
            LegPart {
                leg: 3,
                from: 1,
                to: 2,
                start_m: 500.0,
                end_m: 900.0,
            },
        ];
        assert_eq!(part_at(&parts, -1.0), None);
        assert_eq!(part_at(&parts, 499.0).unwrap().leg, 0);
        assert_eq!(part_at(&parts, 500.0).unwrap().leg, 3);
        let mut t = transit();
        let name = |n: usize| format!("n{n}");
        for (now, along) in [(0.0, 120.0), (10.0, 300.0), (20.0, 600.0), (30.0, 800.0)] {
            let p = part_at(&parts, along).unwrap();
            t.on_leg(p, 120.0, &format!("l{}", p.leg), name, now);
        }
        t.end_passage(40.0);
        let got: Vec<_> = t
            .passages
            .iter()
            .map(|p| (p.leg.as_str(), p.start_s, p.end_s, p.distance_m))
            .collect();
        assert_eq!(
            got,
            [
                ("l0", 0.0, Some(20.0), 380.0),
                ("l3", 20.0, Some(40.0), 400.0)
            ]
        );
        assert_eq!(
            (t.passages[1].from.as_str(), t.passages[1].to.as_str()),
            ("n1", "n2")
        );
    }
}
