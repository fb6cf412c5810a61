//! A manoeuvre's result as JSON (every metric, its unit in the key) or as a readable table.

use serde::Serialize;

use super::imo::Verdict;
use super::initial_turning::InitialTurning;
use super::stopping::Stopping;
use super::turning::Turning;
use super::zigzag::Zigzag;
use super::{Conditions, ExceedanceRow, Sample};

#[derive(Debug, Clone, Serialize, PartialEq)]
#[serde(untagged)]
pub enum Report {
    Turning(Turning),
    Zigzag(Zigzag),
    InitialTurning(InitialTurning),
    Stopping(Stopping),
}

impl Report {
    pub fn track(&self) -> &[Sample] {
        match self {
            Report::Turning(r) => &r.track,
            Report::Zigzag(r) => &r.track,
            Report::InitialTurning(r) => &r.track,
            Report::Stopping(r) => &r.track,
        }
    }

    fn parts(&self) -> (&Conditions, &[Verdict], &[ExceedanceRow]) {
        match self {
            Report::Turning(r) => (&r.conditions, &r.imo, &r.validity_exceedances),
            Report::Zigzag(r) => (&r.conditions, &r.imo, &r.validity_exceedances),
            Report::InitialTurning(r) => (&r.conditions, &r.imo, &r.validity_exceedances),
            Report::Stopping(r) => (&r.conditions, &r.imo, &r.validity_exceedances),
        }
    }

    pub fn to_json(&self) -> serde_json::Value {
        serde_json::to_value(self).expect("reports serialise")
    }

    /// The metrics as (name, value, unit) rows, from the JSON keys' unit suffixes.
    fn rows(&self) -> Vec<(String, String, String)> {
        let serde_json::Value::Object(map) = self.to_json() else {
            return Vec::new();
        };
        let mut rows = Vec::new();
        for (k, v) in &map {
            if matches!(
                k.as_str(),
                "conditions" | "imo" | "validity_exceedances" | "manoeuvre"
            ) {
                continue;
            }
            let Some(x) = v.as_f64() else { continue };
            let (name, unit) = split_unit(k);
            rows.push((name.replace('_', " "), format!("{x:.3}"), unit.to_string()));
        }
        rows
    }

    /// A readable table.
    pub fn table(&self) -> String {
        let (c, verdicts, exc) = self.parts();
        let kind = match self {
            Report::Turning(_) => "turning circle",
            Report::Zigzag(_) => "zig-zag",
            Report::InitialTurning(_) => "initial turning",
            Report::Stopping(_) => "stopping (full astern)",
        };
        let water = match (c.depth_m, c.h_over_t) {
            (Some(h), Some(ht)) => format!("depth {h:.2} m (H/T = {ht:.3})"),
            _ => "deep water".to_string(),
        };
        let mut s = format!(
            "{kind}: {} (L = {:.2} m), {water}\napproach {:.2} kn at {:.1} rpm; dt {} s, {:?}, validity policy {:?}, shallow-water factors {:?}\n\n",
            c.ship,
            c.lpp_m,
            c.approach_speed_kn,
            c.approach_rpm,
            c.dt_s,
            c.integrator,
            c.options.validity,
            c.options.shallow_factors
        );
        let rows = self.rows();
        let w = rows.iter().map(|r| r.0.len()).max().unwrap_or(10);
        for (name, val, unit) in rows {
            s.push_str(&format!("  {name:<w$}  {val:>12}  {unit}\n"));
        }
        if !verdicts.is_empty() {
            s.push_str("\nIMO MSC.137(76):\n");
            for v in verdicts {
                s.push_str(&format!(
                    "  {:<44} {:>8.3} {:<3} (limit {:.2})  {}\n",
                    v.criterion,
                    v.value,
                    v.unit,
                    v.limit,
                    v.label()
                ));
                if let Some(n) = &v.note {
                    s.push_str(&format!("    note: {n}\n"));
                }
            }
        }
        s.push_str(&exceedance_text(exc));
        s
    }
}

/// The validity section of every summary.
pub fn exceedance_text(exc: &[ExceedanceRow]) -> String {
    if exc.is_empty() {
        return "\nvalidity: every empirical model stayed inside its fitted range\n".to_string();
    }
    let mut s = "\nvalidity: empirical models used outside their fitted range:\n".to_string();
    for e in exc {
        s.push_str(&format!(
            "  {:<30} {:>8} steps  {:>9.1} s  outside on {}\n",
            e.model, e.steps, e.time_s, e.inputs
        ));
    }
    s
}

/// Split `tactical_diameter_m` into ("tactical_diameter", "m").
fn split_unit(key: &str) -> (&str, &str) {
    for suffix in [
        "_m_s", "_deg_s", "_kn", "_deg", "_pct", "_rpm", "_m", "_l", "_s",
    ] {
        if let Some(name) = key.strip_suffix(suffix) {
            let unit = match suffix {
                "_m_s" => "m/s",
                "_deg_s" => "deg/s",
                "_pct" => "%",
                "_l" => "L",
                s => &s[1..],
            };
            return (name, unit);
        }
    }
    (key, "")
}
