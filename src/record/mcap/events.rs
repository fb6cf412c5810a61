//! `/events`: the world's events as foxglove.Log messages, at the step they start.

use foxglove::messages::{Log, log};

use super::Recorder;
use super::state::timestamp;
use crate::error::Error;
use crate::world::{EventKind, World};

impl Recorder {
    pub(super) fn name(&self, id: usize) -> &str {
        self.tracked
            .get(id)
            .and_then(|t| t.as_ref())
            .map_or("?", |t| t.name.as_str())
    }

    pub(super) fn log_event(
        &mut self,
        time_s: f64,
        level: log::Level,
        kind: &str,
        message: String,
    ) -> Result<(), Error> {
        let t = self.time_ns(time_s);
        let m = Log {
            timestamp: Some(timestamp(t)),
            level: level as i32,
            message,
            name: format!("narrows.{kind}"),
            file: String::new(),
            line: 0,
        };
        self.write_message(self.events, t, &m)
    }

    /// The world's events that started since the last step.
    pub(super) fn write_events(&mut self, world: &World) -> Result<(), Error> {
        let all = &world.events.events;
        for e in &all[self.events_seen..] {
            let (level, kind) = match e.kind {
                EventKind::NearMiss => (log::Level::Warning, "near_miss"),
                EventKind::HullContact => (log::Level::Error, "hull_contact"),
                EventKind::BankContact => (log::Level::Error, "bank_contact"),
                EventKind::Grounding => (log::Level::Error, "grounding"),
            };
            let who = match e.other {
                Some(o) => format!("{} and {}", self.name(e.vessel), self.name(o)),
                None => self.name(e.vessel).to_string(),
            };
            let class = e
                .encounter
                .map_or(String::new(), |c| format!(" ({})", c.name()));
            let text = format!(
                "{}: {who}{class} at north {:.0} m, east {:.0} m",
                e.kind.name(),
                e.position_m[0],
                e.position_m[1]
            );
            self.log_event(e.start_s, level, kind, text)?;
        }
        self.events_seen = all.len();
        Ok(())
    }
}
