//! Reading a run log back (`narrows inspect`): its topics and message counts, time span,
//! vessels, events and metadata, by a linear scan of every record, so that a file cut short
//! (a run killed mid-write) yields its readable prefix and says where it ends.

use std::collections::{BTreeMap, HashMap};

use foxglove::messages::Log;
use mcap::records::Record;
use prost::Message as _;

/// What a topic holds.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Topic {
    pub schema: String,
    pub messages: u64,
}

/// A run log's contents.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Inspection {
    pub bytes: u64,
    pub topics: BTreeMap<String, Topic>,
    pub messages: u64,
    /// Log times of the first and last message, ns since the Unix epoch.
    pub span_ns: Option<(u64, u64)>,
    /// The `narrows` metadata record.
    pub metadata: BTreeMap<String, String>,
    /// The ids of the vessels with a state topic.
    pub vessels: Vec<u64>,
    /// `/events` messages by their name (`narrows.near_miss`, ...).
    pub events: BTreeMap<String, u64>,
    /// The first events: (log time ns, text).
    pub first_events: Vec<(u64, String)>,
    /// The file has its summary and footer (it was finished).
    pub finished: bool,
    /// Where and why reading stopped before the end, for a file cut short.
    pub cut: Option<String>,
}

impl Inspection {
    /// The texts of the first events that start with `prefix` (`"decision:"`, ...).
    pub fn event_texts(&self, prefix: &str) -> Vec<&str> {
        self.first_events
            .iter()
            .map(|(_, t)| t.as_str())
            .filter(|t| t.starts_with(prefix))
            .collect()
    }
}

/// How many events `first_events` keeps.
pub const FIRST_EVENTS: usize = 20;

/// Read a run log's bytes.
pub fn inspect(buf: &[u8]) -> Inspection {
    let mut out = Inspection {
        bytes: buf.len() as u64,
        finished: matches!(mcap::Summary::read(buf), Ok(Some(_))),
        ..Default::default()
    };
    let options = mcap::read::Options::IgnoreEndMagic.into();
    let records = match mcap::read::ChunkFlattener::new_with_options(buf, options) {
        Ok(r) => r,
        Err(e) => {
            out.cut = Some(format!("not an MCAP file: {e}"));
            return out;
        }
    };
    let mut schemas: HashMap<u16, String> = HashMap::new();
    // Channel id -> topic.
    let mut channels: HashMap<u16, String> = HashMap::new();
    for r in records {
        let r = match r {
            Ok(r) => r,
            Err(e) => {
                out.cut = Some(format!(
                    "readable up to here; then {e} (the file was cut short)"
                ));
                break;
            }
        };
        match r {
            Record::Schema { header, .. } => {
                schemas.insert(header.id, header.name);
            }
            Record::Channel(c) => {
                let schema = schemas.get(&c.schema_id).cloned().unwrap_or_default();
                out.topics.entry(c.topic.clone()).or_insert(Topic {
                    schema,
                    messages: 0,
                });
                channels.insert(c.id, c.topic);
            }
            Record::Message { header, data } => {
                out.messages += 1;
                let t = header.log_time;
                out.span_ns = Some(match out.span_ns {
                    Some((a, b)) => (a.min(t), b.max(t)),
                    None => (t, t),
                });
                let Some(topic) = channels.get(&header.channel_id) else {
                    continue;
                };
                if let Some(tp) = out.topics.get_mut(topic) {
                    tp.messages += 1;
                }
                if topic == "/events"
                    && let Ok(log) = Log::decode(&*data)
                {
                    *out.events.entry(log.name.clone()).or_default() += 1;
                    if out.first_events.len() < FIRST_EVENTS {
                        out.first_events.push((t, log.message));
                    }
                }
            }
            Record::Metadata(m) if m.name == "narrows" => out.metadata = m.metadata,
            _ => {}
        }
    }
    out.vessels = out
        .topics
        .keys()
        .filter_map(|t| {
            t.strip_prefix("/vessels/")?
                .strip_suffix("/state")?
                .parse()
                .ok()
        })
        .collect();
    out.vessels.sort_unstable();
    out
}
