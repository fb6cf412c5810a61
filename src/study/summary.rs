//! A study's summary from its rows (README "Monte Carlo encounter studies"): probabilities
//! with Wilson intervals (and 3/N at zero events), quantiles of the continuous outcomes, a
//! running estimate against N, and the figures (histograms, CDFs, the running estimate).
//!
//! Choice: probabilities and quantiles are over the completed runs. A run that diverged or
//! could not be set up has no outcome; the summary counts them apart, and a study with many
//! of them says so rather than hiding them in a denominator.

use serde_json::{Value, json};

use super::encounter::Status;
use super::stats::{Z_95, proportion, quantile, sorted};
use super::table::Table;
use crate::record::figures::{Figure, Line, Panel, cdf, histogram};

/// The events a study counts, each a boolean column of the rows.
pub const EVENTS: [(&str, &str); 5] = [
    ("contact", "hull contact between the two ships"),
    (
        "grounding",
        "either ship's keel on the bottom (UKC <= 0, with squat)",
    ),
    ("bank_contact", "either ship's side on a bank"),
    ("near_miss", "the other's midship inside a ship's domain"),
    ("incident", "contact, grounding or bank contact"),
];

/// The continuous outcomes the summary gives quantiles of.
pub const CONTINUOUS: [&str; 14] = [
    "min_separation_m",
    "min_distance_m",
    "dcpa_m",
    "tcpa_s",
    "a_peak_sway_n",
    "b_peak_sway_n",
    "a_peak_yaw_nm",
    "b_peak_yaw_nm",
    "a_max_sinkage_m",
    "b_max_sinkage_m",
    "a_min_ukc_m",
    "b_min_ukc_m",
    "a_peak_bank_sway_n",
    "b_peak_bank_sway_n",
];

/// The quantiles reported.
pub const QUANTILES: [(&str, f64); 7] = [
    ("p01", 0.01),
    ("p05", 0.05),
    ("p25", 0.25),
    ("p50", 0.5),
    ("p75", 0.75),
    ("p95", 0.95),
    ("p99", 0.99),
];

/// The rows of the completed runs.
fn completed(t: &Table) -> Vec<usize> {
    let status = t.strs("status").unwrap_or(&[]);
    (0..t.rows())
        .filter(|&i| status[i] == Status::Completed.name())
        .collect()
}

/// Each completed run's value of an event (`incident` from its three columns).
fn event(t: &Table, name: &str, rows: &[usize]) -> Vec<bool> {
    let col = |n: &str| t.bools(n).unwrap_or(&[]);
    if name == "incident" {
        let (c, g, b) = (col("contact"), col("grounding"), col("bank_contact"));
        return rows.iter().map(|&i| c[i] || g[i] || b[i]).collect();
    }
    let c = col(name);
    rows.iter().map(|&i| c[i]).collect()
}

/// The running estimate of an event against N: (n, estimate, low, high) at 1, 2, 5, 10, 20,
/// ... runs and at the last.
pub fn running(hits: &[bool]) -> Vec<[f64; 4]> {
    let mut out = Vec::new();
    let mut k = 0u64;
    let mut next = 1u64;
    let mut step = 0;
    for (i, &h) in hits.iter().enumerate() {
        k += u64::from(h);
        let n = i as u64 + 1;
        if n == next || n == hits.len() as u64 {
            if let Some(p) = proportion(k, n, Z_95) {
                out.push([n as f64, p.estimate, p.low, p.high]);
            }
            while next <= n {
                // 1, 2, 5, 10, 20, 50, ...
                next = [1, 2, 5][step % 3] * 10u64.pow((step / 3) as u32);
                step += 1;
            }
        }
    }
    out
}

/// The summary of a study's rows as JSON (units in the keys).
pub fn summary(t: &Table, name: &str) -> Value {
    let rows = completed(t);
    let status = t.strs("status").unwrap_or(&[]);
    let count = |s: Status| status.iter().filter(|x| *x == s.name()).count();
    let mut probabilities = serde_json::Map::new();
    for (e, what) in EVENTS {
        let hits = event(t, e, &rows);
        let k = hits.iter().filter(|h| **h).count() as u64;
        let p = proportion(k, rows.len() as u64, Z_95);
        probabilities.insert(
            e.to_string(),
            json!({
                "what": what,
                "events": k,
                "runs": rows.len(),
                "estimate": p.map(|p| p.estimate),
                "low_95": p.map(|p| p.low),
                "high_95": p.map(|p| p.high),
                "rule_of_three_95": p.and_then(|p| p.rule_of_three),
            }),
        );
    }
    let mut quantiles = serde_json::Map::new();
    for c in CONTINUOUS {
        let Some(v) = t.f64s(c) else { continue };
        let xs = sorted(rows.iter().map(|&i| v[i]).filter(|x| x.is_finite()));
        let mut q = serde_json::Map::new();
        q.insert("n".into(), json!(xs.len()));
        q.insert(
            "mean".into(),
            json!((!xs.is_empty()).then(|| xs.iter().sum::<f64>() / xs.len() as f64)),
        );
        q.insert("min".into(), json!(xs.first()));
        for (k, p) in QUANTILES {
            q.insert(k.into(), json!(quantile(&xs, p)));
        }
        q.insert("max".into(), json!(xs.last()));
        quantiles.insert(c.to_string(), Value::Object(q));
    }
    let mut running_est = serde_json::Map::new();
    for e in ["contact", "near_miss", "incident"] {
        running_est.insert(e.into(), json!(running(&event(t, e, &rows))));
    }
    let validity = |side: &str| {
        let steps = t.i64s(&format!("{side}_validity_steps")).unwrap_or(&[]);
        let models = t.strs(&format!("{side}_validity")).unwrap_or(&[]);
        let mut by_model = std::collections::BTreeMap::<String, u64>::new();
        for &i in &rows {
            for m in models[i].split(';').filter(|m| !m.is_empty()) {
                *by_model.entry(m.to_string()).or_default() += 1;
            }
        }
        json!({
            "runs_outside": rows.iter().filter(|&&i| steps[i] > 0).count(),
            "runs_by_model": by_model,
        })
    };
    let failures: Vec<Value> = (0..t.rows())
        .filter(|&i| status[i] != Status::Completed.name())
        .take(20)
        .map(|i| {
            json!({
                "run": t.i64s("run").map(|r| r[i]),
                "status": status[i],
                "failure": t.strs("failure").map(|f| f[i].clone()),
            })
        })
        .collect();
    json!({
        "study": name,
        "runs": t.rows(),
        "completed": rows.len(),
        "diverged": count(Status::Diverged),
        "unplaceable": count(Status::Unplaceable),
        "confidence": 0.95,
        "probabilities": probabilities,
        "quantiles": quantiles,
        "running_estimate": running_est,
        "validity": { "a": validity("a"), "b": validity("b") },
        "failures_first_20": failures,
    })
}

/// The summary as a printed table.
pub fn summary_text(s: &Value) -> String {
    let mut out = format!(
        "study {}: {} runs, {} completed, {} diverged, {} could not be set up\n\n",
        s["study"].as_str().unwrap_or(""),
        s["runs"],
        s["completed"],
        s["diverged"],
        s["unplaceable"]
    );
    out.push_str(&format!(
        "{:<14} {:>8} {:>8} {:>11} {:>11} {:>11} {:>11}\n",
        "event", "events", "runs", "P", "low 95%", "high 95%", "3/N"
    ));
    let num = |v: &Value| v.as_f64().map_or("-".to_string(), |x| format!("{x:.3e}"));
    for (e, _) in EVENTS {
        let p = &s["probabilities"][e];
        out.push_str(&format!(
            "{:<14} {:>8} {:>8} {:>11} {:>11} {:>11} {:>11}\n",
            e,
            p["events"].to_string(),
            p["runs"].to_string(),
            num(&p["estimate"]),
            num(&p["low_95"]),
            num(&p["high_95"]),
            num(&p["rule_of_three_95"]),
        ));
    }
    out.push_str(&format!(
        "\n{:<20} {:>11} {:>11} {:>11} {:>11} {:>11}\n",
        "outcome", "min", "p05", "p50", "p95", "max"
    ));
    for c in CONTINUOUS {
        let q = &s["quantiles"][c];
        out.push_str(&format!(
            "{:<20} {:>11} {:>11} {:>11} {:>11} {:>11}\n",
            c,
            num(&q["min"]),
            num(&q["p05"]),
            num(&q["p50"]),
            num(&q["p95"]),
            num(&q["max"]),
        ));
    }
    // The empirical models used outside their fitted ranges: reported, never silent.
    out.push('\n');
    for side in ["a", "b"] {
        let v = &s["validity"][side];
        let models: Vec<String> = v["runs_by_model"]
            .as_object()
            .map(|m| m.iter().map(|(k, n)| format!("{k} in {n}")).collect())
            .unwrap_or_default();
        out.push_str(&format!(
            "ship {}: outside a model's fitted range in {} runs{}\n",
            side.to_uppercase(),
            v["runs_outside"],
            if models.is_empty() {
                String::new()
            } else {
                format!(" ({})", models.join(", "))
            }
        ));
    }
    out
}

/// The summary's figures: histograms and CDFs of the separations, CDFs of the peak forces
/// and sinkages, and the running estimates.
pub fn figures(t: &Table, name: &str) -> Vec<Figure> {
    let rows = completed(t);
    let values = |c: &str, scale: f64| {
        sorted(
            rows.iter()
                .filter_map(|&i| t.f64s(c).map(|v| v[i] * scale))
                .filter(|x| x.is_finite()),
        )
    };
    let (sep, dcpa) = (values("min_separation_m", 1.0), values("dcpa_m", 1.0));
    let fig = |stem: &str, title: &str, x: &str, panels: Vec<Panel>| Figure {
        stem: stem.into(),
        title: format!("{name}: {title}"),
        x_label: x.into(),
        panels,
        equal_aspect: false,
    };
    let per_ship = |c: &str, scale: f64, y: &str| Panel {
        y_label: y.into(),
        lines: ["a", "b"]
            .iter()
            .map(|s| {
                Line::new(
                    format!("ship {}", s.to_uppercase()),
                    cdf(&values(&format!("{s}_{c}"), scale)),
                )
            })
            .collect(),
    };
    let running_panel = |e: &str, label: &str| {
        let r = running(&event(t, e, &rows));
        let line = |k: usize, l: &str| Line::new(l, r.iter().map(|p| (p[0], p[k])).collect());
        Panel {
            y_label: label.into(),
            lines: vec![
                line(1, "estimate"),
                line(2, "Wilson 95% low"),
                line(3, "Wilson 95% high"),
            ],
        }
    };
    vec![
        fig(
            "separation-histogram",
            "least hull-to-hull separation",
            "separation (m)",
            vec![
                Panel {
                    y_label: "runs, separation".into(),
                    lines: vec![Line::new("least separation", histogram(&sep, 30))],
                },
                Panel {
                    y_label: "runs, initial DCPA".into(),
                    lines: vec![Line::new("DCPA as drawn", histogram(&dcpa, 30))],
                },
            ],
        ),
        fig(
            "separation-cdf",
            "CDF of the least separation and the drawn DCPA",
            "distance (m)",
            vec![Panel {
                y_label: "fraction of runs".into(),
                lines: vec![
                    Line::new("least hull-to-hull separation", cdf(&sep)),
                    Line::new("DCPA as drawn", cdf(&dcpa)),
                ],
            }],
        ),
        fig(
            "peaks-cdf",
            "CDFs of the peak interaction and the largest sinkage",
            "value",
            vec![
                per_ship("peak_sway_n", 1e-3, "peak ship-ship sway (kN)"),
                per_ship("peak_yaw_nm", 1e-6, "peak ship-ship yaw (MN m)"),
                per_ship("max_sinkage_m", 1.0, "largest sinkage (m)"),
            ],
        ),
        fig(
            "running-estimate",
            "running estimates against the number of runs",
            "runs",
            vec![
                running_panel("contact", "P(contact)"),
                running_panel("near_miss", "P(near miss)"),
            ],
        ),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn running_estimate_is_taken_at_1_2_5_and_the_last() {
        let hits: Vec<bool> = (0..23).map(|i| i % 4 == 0).collect();
        let r = running(&hits);
        let ns: Vec<f64> = r.iter().map(|p| p[0]).collect();
        assert_eq!(ns, vec![1.0, 2.0, 5.0, 10.0, 20.0, 23.0]);
        // 6 hits in 23 (runs 0, 4, ..., 20).
        assert!((r[5][1] - 6.0 / 23.0).abs() < 1e-12);
        assert!(r[5][2] < r[5][1] && r[5][1] < r[5][3]);
    }

    #[test]
    fn histogram_counts_every_value_once() {
        let xs = sorted((0..100).map(|i| i as f64));
        let h = histogram(&xs, 10);
        let total: f64 = h.iter().skip(1).step_by(2).map(|p| p.1).sum();
        assert_eq!(total, 100.0);
    }
}
