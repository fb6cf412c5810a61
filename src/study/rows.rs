//! The per-run rows of a study: one row a run, its draws and its outcome.
//! The columns, in order, are the table the README documents; units are in the names, and
//! per-ship columns start `a_` or `b_`. NaN marks a value a run does not have (the
//! crossing angle outside a crossing, the outcomes of a run that could not be set up).

use super::encounter::{Draw, Outcome, Study};
use super::table::{Column, Table};

/// The rows of `runs`, in the order given.
pub fn table(study: &Study, runs: &[(Draw, Outcome)]) -> Table {
    let f = study.file();
    let mut t = Table::default();
    let mut push = |name: &str, c: Column| t.columns.push((name.to_string(), c));
    let f64s = |g: &dyn Fn(&Draw, &Outcome) -> f64| {
        Column::F64(runs.iter().map(|(d, o)| g(d, o)).collect())
    };
    let bools = |g: &dyn Fn(&Draw, &Outcome) -> bool| {
        Column::Bool(runs.iter().map(|(d, o)| g(d, o)).collect())
    };
    let strs = |g: &dyn Fn(&Draw, &Outcome) -> String| {
        Column::Str(runs.iter().map(|(d, o)| g(d, o)).collect())
    };
    push(
        "run",
        Column::I64(runs.iter().map(|(d, _)| d.run as i64).collect()),
    );
    // The run's stream is (seed, run): rand_chacha's ChaCha12 seeded with `seed`, stream `run`.
    push("seed", Column::I64(vec![f.study.seed as i64; runs.len()]));
    push("status", strs(&|_, o| o.status.name().to_string()));
    push("failure", strs(&|_, o| o.failure.clone()));
    push(
        "encounter",
        strs(&|_, _| f.study.encounter.name().to_string()),
    );
    push("ship_a", strs(&|d, _| study.pairs[d.pair][0].name.clone()));
    push("ship_b", strs(&|d, _| study.pairs[d.pair][1].name.clone()));
    push("helm_a", strs(&|d, _| f.helm[d.helm].a.name().to_string()));
    push("helm_b", strs(&|d, _| f.helm[d.helm].b.name().to_string()));
    push("speed_a_kn", f64s(&|d, _| d.speed_kn[0]));
    push("speed_b_kn", f64s(&|d, _| d.speed_kn[1]));
    push("offset_a_m", f64s(&|d, _| d.offset_m[0]));
    push("offset_b_m", f64s(&|d, _| d.offset_m[1]));
    push("gap_m", f64s(&|d, _| d.gap_m));
    push("h_over_t", f64s(&|d, _| d.h_over_t));
    push("depth_m", f64s(&|d, _| d.depth_m));
    push("crossing_angle_deg", f64s(&|d, _| d.crossing_angle_deg));
    push("simulated_s", f64s(&|_, o| o.simulated_s));
    push("contact", bools(&|_, o| o.contact));
    push("contact_s", f64s(&|_, o| o.contact_s));
    push("grounding", bools(&|_, o| o.grounding[0] || o.grounding[1]));
    push(
        "bank_contact",
        bools(&|_, o| o.bank_contact[0] || o.bank_contact[1]),
    );
    push("near_miss", bools(&|_, o| o.near_miss));
    push("min_separation_m", f64s(&|_, o| o.min_separation_m));
    push("min_distance_m", f64s(&|_, o| o.min_distance_m));
    push("time_of_min_s", f64s(&|_, o| o.time_of_min_s));
    push("dcpa_m", f64s(&|_, o| o.dcpa_m));
    push("tcpa_s", f64s(&|_, o| o.tcpa_s));
    for (k, side) in ["a", "b"].into_iter().enumerate() {
        let name = |s: &str| format!("{side}_{s}");
        push(&name("grounding"), bools(&|_, o| o.grounding[k]));
        push(&name("bank_contact"), bools(&|_, o| o.bank_contact[k]));
        push(&name("peak_sway_n"), f64s(&|_, o| o.peak_sway_n[k]));
        push(&name("peak_yaw_nm"), f64s(&|_, o| o.peak_yaw_nm[k]));
        push(
            &name("peak_bank_sway_n"),
            f64s(&|_, o| o.peak_bank_sway_n[k]),
        );
        push(
            &name("peak_bank_yaw_nm"),
            f64s(&|_, o| o.peak_bank_yaw_nm[k]),
        );
        push(&name("max_sinkage_m"), f64s(&|_, o| o.max_sinkage_m[k]));
        push(&name("min_ukc_m"), f64s(&|_, o| o.min_ukc_m[k]));
        push(
            &name("validity_steps"),
            Column::I64(
                runs.iter()
                    .map(|(_, o)| o.validity_steps[k] as i64)
                    .collect(),
            ),
        );
        push(&name("validity"), strs(&|_, o| o.validity[k].clone()));
    }
    t
}
