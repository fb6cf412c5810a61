//! `[traffic.incident]`: what happens once a vessel is stranded (a hull contact, or its side on
//! a bank: [`crate::world::World::stranded`]). A stranded vessel is stopped for good and is an
//! obstacle; then, by [`After`]:
//! - `stays` (the default): it stays where it is to the end of the run;
//! - `cleared`: it is taken out of the world [`IncidentSpec::clear_after_s`] after it stranded
//!   (towed away, or refloated and moved clear), and the traffic behind it goes on;
//! - `ends_run`: the run ends at the step it strands (a study of the time to the first
//!   incident).
//!
//! Its transit keeps the status `stranded`, with the time it stranded and, cleared, the time
//! it was taken out (`stranded_s`, `cleared_s` in the transit table).

use serde::{Deserialize, Serialize};

/// What happens to a stranded vessel.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum After {
    #[default]
    Stays,
    Cleared,
    EndsRun,
}

/// The incident settings of a traffic scenario (`[traffic.incident]`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct IncidentSpec {
    pub after: After,
    /// With `cleared`: how long after it strands a vessel is taken out, s. Choice: 2 h by
    /// default, about the time to get tugs to a vessel aground in a port and refloat it.
    pub clear_after_s: f64,
}

impl Default for IncidentSpec {
    fn default() -> Self {
        IncidentSpec {
            after: After::Stays,
            clear_after_s: 7200.0,
        }
    }
}

impl IncidentSpec {
    /// Whether a vessel that stranded at `stranded_s` is cleared at `now_s`.
    pub fn cleared(&self, stranded_s: f64, now_s: f64) -> bool {
        self.after == After::Cleared && now_s >= stranded_s + self.clear_after_s - 1e-9
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_the_cleared_policy_clears_and_only_after_its_time() {
        let c = IncidentSpec {
            after: After::Cleared,
            clear_after_s: 600.0,
        };
        assert!(!c.cleared(100.0, 699.0));
        assert!(c.cleared(100.0, 700.0));
        for after in [After::Stays, After::EndsRun] {
            assert!(!IncidentSpec { after, ..c }.cleared(100.0, 1e9));
        }
        let d: IncidentSpec = toml::from_str("after = \"ends_run\"").unwrap();
        assert_eq!(d.after, After::EndsRun);
        assert!(toml::from_str::<IncidentSpec>("after = \"towed\"").is_err());
    }
}
