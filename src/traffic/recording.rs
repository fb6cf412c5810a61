//! Each step, the transit record of every vessel in a traffic run's world brought up to date
//! from what it felt and how its helmsman stands (README "Harbour throughput and risk
//! studies": the transit table).

use super::{Traffic, WaitReason, track};

impl Traffic {
    /// Bring each vessel's transit up to date with this step: its least keel clearance and
    /// bank distance, its largest squat, rudder, drift and distance off its path, its waits
    /// for a reach or a junction, the leg it is on, and its stranding.
    pub(super) fn update_transits(&mut self) {
        let w = &self.world;
        let fw = &self.setup.fairway.fairway;
        for (i, (v, h)) in w.vessels.iter().zip(&w.helms).enumerate() {
            let id = w.ids[i];
            let entered_at_m = self.route_of[id].1;
            let part = self.route_position(i).map(|(p, _)| p.clone());
            let t = &mut self.transits[self.arrival_of[id]];
            let f = &w.felt[i];
            if f.ukc_m < t.min_ukc_m {
                t.min_ukc_m = f.ukc_m;
                t.min_ukc_at_m = [v.state[0], v.state[1]];
                // Named anew only when the leg changes (it can fall every step).
                let leg = part.as_ref().map(|p| fw.legs[p.leg].id.as_str());
                if t.min_ukc_leg.as_deref() != leg {
                    t.min_ukc_leg = leg.map(str::to_string);
                }
            }
            t.max_squat_m = t.max_squat_m.max(v.sensed.squat.max_m());
            t.max_rudder_deg = t.max_rudder_deg.max(v.rudder.abs().to_degrees());
            let drift = (-v.state[4]).atan2(v.state[3]).abs().to_degrees();
            t.max_drift_deg = t.max_drift_deg.max(drift);
            for b in f.local.banks.iter().flatten() {
                t.min_bank_m = t.min_bank_m.min(b.distance_to_toe_m - 0.5 * v.ship.beam);
            }
            if let Some(r) = h.route() {
                let off = track::off_path_m(r, r.segment, [v.state[0], v.state[1]]);
                t.max_cross_track_m = t.max_cross_track_m.max(off);
                if let Some(p) = &part {
                    let share = off / fw.legs[p.leg].bottom_width_m;
                    t.max_off_lane_of_width = t.max_off_lane_of_width.max(share);
                }
                let reach = r.reach.claim.filter(|c| c.waited).map(|c| {
                    let span = &r.track.spans[c.span];
                    let reason = if span.junction.is_some() {
                        WaitReason::Junction
                    } else {
                        WaitReason::MeetingRule
                    };
                    (reason, fw.nodes[span.wait_node(fw)].id.as_str())
                });
                t.waiting(reach, w.time);
            }
            if let Some(p) = &part {
                let node = |n: usize| fw.nodes[n].id.clone();
                t.on_leg(p, entered_at_m, &fw.legs[p.leg].id, node, w.time);
            }
            t.stranded |= w.stranded[i];
            if t.stranded && t.stranded_s.is_none() {
                t.stranded_s = Some(w.time);
            }
        }
    }
}
