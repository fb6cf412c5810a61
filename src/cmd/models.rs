//! The empirical models on their own: `narrows squat` and `narrows interaction varyani|bank`.

use anyhow::Result;
use serde_json::json;

use narrows::InputError;
use narrows::interaction::bank::{Side, norrbin};
use narrows::interaction::ship_ship::varyani::{
    self, Choices, EncounterSeparation, FilterChoice, OvertakingStagger, Ratios, VelocityFactor,
};
use narrows::interaction::squat::{self, Formula, Section};
use narrows::ship::library;
use narrows::units::{RHO_SEA, kn_to_ms};
use narrows::validity::ValidityPolicy;

fn flag(name: &str, v: f64, lo: f64, hi: f64, fix: &str) -> Result<f64, InputError> {
    if v.is_finite() && v >= lo && v <= hi {
        Ok(v)
    } else {
        Err(InputError::new(
            name,
            name.trim_start_matches("--").replace('-', "_"),
            format!("{v} is outside {lo} to {hi}"),
            fix,
        ))
    }
}

#[derive(clap::Args)]
pub struct SquatArgs {
    /// A bundled ship name or a ship TOML file.
    #[arg(long)]
    ship: String,
    /// Speed through the water, knots.
    #[arg(long, allow_negative_numbers = true)]
    speed_kn: f64,
    /// Water depth, m.
    #[arg(long, allow_negative_numbers = true)]
    depth_m: f64,
    /// Channel width, m (a rectangular section W x H); absent: open water.
    #[arg(long, allow_negative_numbers = true)]
    width_m: Option<f64>,
    /// One formula, or all (the default).
    #[arg(long, default_value = "all")]
    formula: String,
    #[arg(long, value_enum, default_value_t = ValidityPolicy::Clamp)]
    validity: ValidityPolicy,
    #[arg(long)]
    json: bool,
}

pub fn squat_cmd(a: SquatArgs) -> Result<()> {
    let ship = library::load(&a.ship)?;
    flag(
        "--speed-kn",
        a.speed_kn,
        0.0,
        60.0,
        "give the speed through the water in knots",
    )?;
    if !(a.depth_m.is_finite() && a.depth_m > ship.draught) {
        return Err(InputError::new(
            "--depth-m",
            "depth_m",
            format!(
                "a depth of {} m is not more than {}'s draught of {} m",
                a.depth_m, ship.name, ship.draught
            ),
            "give a depth above the draught",
        )
        .into());
    }
    let section = match a.width_m {
        None => Section::Open,
        Some(w) => {
            flag(
                "--width-m",
                w,
                ship.beam * 1.0001,
                1e6,
                "give a channel wider than the ship's beam",
            )?;
            Section::Channel {
                area_m2: w * a.depth_m,
                top_width_m: w,
            }
        }
    };
    let formulas: Vec<Formula> = if a.formula == "all" {
        Formula::ALL.to_vec()
    } else {
        vec![
            <Formula as clap::ValueEnum>::from_str(&a.formula, true).map_err(|_| {
                InputError::new(
                    "--formula",
                    "formula",
                    format!("'{}' is not a squat formula", a.formula),
                    format!(
                        "use all or one of: {}",
                        Formula::ALL.map(|f| f.name()).join(", ")
                    ),
                )
            })?,
        ]
    };
    let input = squat::Input {
        speed_m_s: kn_to_ms(a.speed_kn),
        lpp_m: ship.lpp,
        beam_m: ship.beam,
        draught_m: ship.draught,
        block_coefficient: ship.block_coefficient,
        volume_m3: ship.displacement,
        depth_m: a.depth_m,
        section,
        other_ships_area_m2: 0.0,
    };
    let rows: Vec<_> = formulas
        .iter()
        .map(|&f| (f, squat::evaluate(f, &input, a.validity)))
        .collect();
    if a.json {
        let j: Vec<_> = rows
            .iter()
            .map(|(f, (s, o))| {
                json!({
                    "formula": f.name(), "source": f.source(),
                    "sinkage_m": s.sinkage_m, "trim_m": s.trim_m, "bow_m": s.bow_m(),
                    "stern_m": s.stern_m(), "max_m": s.max_m(),
                    "outside_box": o.names().collect::<Vec<_>>(),
                })
            })
            .collect();
        let all = json!({
            "ship": ship.name, "speed_kn": a.speed_kn, "depth_m": a.depth_m,
            "h_over_t": a.depth_m / ship.draught, "fnh": input.fnh(),
            "blockage": squat::blockage(&input, false),
            "blockage_barrass": squat::blockage(&input, true),
            "validity_policy": a.validity, "formulas": j,
        });
        println!("{}", serde_json::to_string_pretty(&all)?);
        return Ok(());
    }
    println!(
        "{} at {} kn, H = {} m (H/T = {:.3}, Fnh = {:.3}), {}; trim T_aft - T_fwd",
        ship.name,
        a.speed_kn,
        a.depth_m,
        a.depth_m / ship.draught,
        input.fnh(),
        match a.width_m {
            Some(w) => format!(
                "channel {w} m wide (S = {:.4})",
                squat::blockage(&input, false)
            ),
            None => format!(
                "open water (Barrass S = {:.4})",
                squat::blockage(&input, true)
            ),
        }
    );
    println!(
        "{:<16} {:>10} {:>9} {:>8} {:>8} {:>8}  outside its box",
        "formula", "sinkage_m", "trim_m", "bow_m", "stern_m", "max_m"
    );
    for (f, (s, o)) in &rows {
        let out: Vec<_> = o.names().collect();
        println!(
            "{:<16} {:>10.3} {:>9.3} {:>8.3} {:>8.3} {:>8.3}  {}",
            f.name(),
            s.sinkage_m,
            s.trim_m,
            s.bow_m(),
            s.stern_m(),
            s.max_m(),
            if out.is_empty() {
                "-".to_string()
            } else {
                out.join(", ")
            }
        );
    }
    Ok(())
}

#[derive(clap::Subcommand)]
pub enum InteractionCmd {
    /// Varyani's generic ship-to-ship coefficients against stagger.
    Varyani(VaryaniArgs),
    /// Norrbin's bank force on a ship in a straight channel.
    Bank(BankArgs),
}

#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum Case {
    Encounter,
    Overtaking,
}

#[derive(clap::Args)]
pub struct VaryaniArgs {
    #[arg(long, value_enum)]
    case: Case,
    #[arg(long, default_value_t = 1.5, allow_negative_numbers = true)]
    h_over_t: f64,
    #[arg(long, default_value_t = 0.5, allow_negative_numbers = true)]
    sp_over_l: f64,
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
    l1_over_l2: f64,
    /// Encounter: V2/V1. Overtaking: V1/V2, overtaking over overtaken (default 1 or 2).
    #[arg(long, allow_negative_numbers = true)]
    speed_ratio: Option<f64>,
    /// Stagger range FROM:TO:STEP.
    #[arg(long, default_value = "-2:2:0.1", allow_hyphen_values = true)]
    xi: String,
    #[arg(long, value_enum, default_value_t = ValidityPolicy::Clamp)]
    validity: ValidityPolicy,
    #[arg(long, value_enum, default_value_t = VelocityFactor::UnitAtStandard)]
    velocity_factor: VelocityFactor,
    #[arg(long, value_enum, default_value_t = EncounterSeparation::TwoSpOverL)]
    encounter_separation: EncounterSeparation,
    #[arg(long, value_enum, default_value_t = FilterChoice::Product)]
    filter: FilterChoice,
    #[arg(long, value_enum, default_value_t = OvertakingStagger::Mirrored)]
    overtaking_stagger: OvertakingStagger,
    #[arg(long, conflicts_with = "json")]
    csv: bool,
    #[arg(long)]
    json: bool,
}

fn parse_range(s: &str) -> Result<Vec<f64>, InputError> {
    let bad = || {
        InputError::new(
            "--xi",
            "xi",
            format!("'{s}' is not FROM:TO:STEP"),
            "give three numbers, FROM < TO and STEP > 0, e.g. -2:2:0.1",
        )
    };
    let p: Vec<f64> = s
        .split(':')
        .map(|x| x.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| bad())?;
    let [from, to, step] = p[..] else {
        return Err(bad());
    };
    if !(from.is_finite() && to.is_finite() && step > 0.0 && to >= from) || (to - from) / step > 1e6
    {
        return Err(bad());
    }
    let n = ((to - from) / step + 1e-9).floor() as usize;
    Ok((0..=n).map(|k| from + k as f64 * step).collect())
}

pub fn varyani_cmd(a: VaryaniArgs) -> Result<()> {
    let xs = parse_range(&a.xi)?;
    let fix = "give a positive ratio";
    flag(
        "--h-over-t",
        a.h_over_t,
        1.0 + 1e-9,
        1e3,
        "give H/T above 1",
    )?;
    flag("--sp-over-l", a.sp_over_l, 1e-3, 1e3, fix)?;
    flag("--l1-over-l2", a.l1_over_l2, 1e-3, 1e3, fix)?;
    let ratio = a.speed_ratio.unwrap_or(match a.case {
        Case::Encounter => 1.0,
        Case::Overtaking => 2.0,
    });
    flag("--speed-ratio", ratio, 1e-3, 1e3, fix)?;
    let c = Choices {
        velocity_factor: a.velocity_factor,
        encounter_separation: a.encounter_separation,
        filter: a.filter,
        overtaking_stagger: a.overtaking_stagger,
    };
    let r1 = Ratios {
        h_over_t: a.h_over_t,
        sp_over_l: a.sp_over_l,
        l1_over_l2: a.l1_over_l2,
        speed_ratio: ratio,
    };
    let (boxed, out, rows): (_, [bool; 4], Vec<[f64; 5]>) = match a.case {
        Case::Encounter => {
            // Ship 2 sees the ratios from its side (choice C2).
            let r2 = Ratios {
                l1_over_l2: 1.0 / a.l1_over_l2,
                speed_ratio: 1.0 / ratio,
                ..r1
            };
            let (o1, v1, t1) = r1.apply(&varyani::encounter::BOX, a.validity);
            let (_, v2, t2) = r2.apply(&varyani::encounter::BOX, a.validity);
            let rows = xs
                .iter()
                .map(|&xi| {
                    let (cy1, cn1) = varyani::encounter::coefficients(xi, &v1, &c);
                    let (cy2, cn2) = varyani::encounter::coefficients(xi, &v2, &c);
                    [xi, cy1 * t1, cn1 * t1, cy2 * t2, cn2 * t2]
                })
                .collect();
            (varyani::encounter::BOX, o1, rows)
        }
        Case::Overtaking => {
            let (o1, v1, t1) = r1.apply(&varyani::overtaking::BOX, a.validity);
            let rows = xs
                .iter()
                .map(|&xi| {
                    let k = varyani::overtaking::coefficients(xi, &v1, &v1, &c);
                    [xi, k.cy1 * t1, k.cn1 * t1, k.cy2 * t1, k.cn2 * t1]
                })
                .collect();
            (varyani::overtaking::BOX, o1, rows)
        }
    };
    let outside: Vec<&str> = varyani::RATIO_NAMES
        .iter()
        .zip(out)
        .filter(|(_, o)| *o)
        .map(|(n, _)| *n)
        .collect();
    if a.csv {
        println!("xi,cy1,cn1,cy2,cn2");
        for r in &rows {
            println!(
                "{:.4},{:.6},{:.6},{:.6},{:.6}",
                r[0], r[1], r[2], r[3], r[4]
            );
        }
        if !outside.is_empty() {
            eprintln!(
                "warning: outside the fitted box ({}); evaluated under {:?}",
                outside.join(", "),
                a.validity
            );
        }
        return Ok(());
    }
    if a.json {
        let j = json!({
            "case": if a.case == Case::Encounter { "encounter" } else { "overtaking" },
            "ratios": { "h_over_t": a.h_over_t, "sp_over_l": a.sp_over_l, "l1_over_l2": a.l1_over_l2, "speed_ratio": ratio },
            "box": { "lo": boxed.lo, "hi": boxed.hi, "order": varyani::RATIO_NAMES },
            "outside_box": outside,
            "validity_policy": a.validity,
            "choices": c,
            "rows": rows.iter().map(|r| json!({"xi": r[0], "cy1": r[1], "cn1": r[2], "cy2": r[3], "cn2": r[4]})).collect::<Vec<_>>(),
        });
        println!("{}", serde_json::to_string_pretty(&j)?);
        return Ok(());
    }
    println!(
        "{:>8} {:>10} {:>10} {:>10} {:>10}",
        "xi", "cy1", "cn1", "cy2", "cn2"
    );
    for r in &rows {
        println!(
            "{:>8.3} {:>10.5} {:>10.5} {:>10.5} {:>10.5}",
            r[0], r[1], r[2], r[3], r[4]
        );
    }
    if !outside.is_empty() {
        println!(
            "outside the fitted box: {} (evaluated under {:?})",
            outside.join(", "),
            a.validity
        );
    }
    Ok(())
}

#[derive(clap::Args)]
pub struct BankArgs {
    #[arg(long)]
    ship: String,
    #[arg(long, allow_negative_numbers = true)]
    speed_kn: f64,
    #[arg(long, allow_negative_numbers = true)]
    h_over_t: f64,
    /// Channel half-width at the bank toe, m.
    #[arg(long, allow_negative_numbers = true)]
    half_width_m: f64,
    /// The ship's offset from the centreline toward its starboard bank, m.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    offset_m: f64,
    /// Bank slope k (horizontal over vertical); 0 vertical.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    slope: f64,
    /// Apply Norrbin's sloped-bank multipliers (unconfirmed source).
    #[arg(long)]
    sloped_bank_factors: bool,
    #[arg(long, value_enum, default_value_t = ValidityPolicy::Clamp)]
    validity: ValidityPolicy,
    #[arg(long)]
    json: bool,
}

pub fn bank_cmd(a: BankArgs) -> Result<()> {
    let ship = library::load(&a.ship)?;
    flag(
        "--speed-kn",
        a.speed_kn,
        0.0,
        60.0,
        "give the speed through the water in knots",
    )?;
    flag(
        "--h-over-t",
        a.h_over_t,
        1.0 + 1e-9,
        1e3,
        "give H/T above 1",
    )?;
    flag(
        "--slope",
        a.slope,
        0.0,
        20.0,
        "give the bank slope k >= 0 (0 vertical)",
    )?;
    let room = a.half_width_m - 0.5 * ship.beam;
    if !(a.half_width_m.is_finite() && room > 0.0) {
        return Err(InputError::new(
            "--half-width-m",
            "half_width_m",
            format!(
                "a half-width of {} m leaves no room for {}'s beam of {} m",
                a.half_width_m, ship.name, ship.beam
            ),
            "give a half-width above half the beam",
        )
        .into());
    }
    flag(
        "--offset-m",
        a.offset_m,
        -room,
        room,
        "keep the ship's side inside the channel: |offset| + B/2 below the half-width",
    )?;
    if a.sloped_bank_factors {
        eprintln!("warning: {}", norrbin::SLOPED_FACTORS_WARNING);
    }
    let speed = kn_to_ms(a.speed_kn);
    let depth = a.h_over_t * ship.draught;
    let bank = |side: Side, d: f64| {
        norrbin::force(
            &norrbin::Input::for_ship(&ship, speed, depth, d, a.slope, side),
            a.sloped_bank_factors,
            a.validity,
        )
    };
    let stbd = bank(Side::Starboard, a.half_width_m - a.offset_m);
    let port = bank(Side::Port, a.half_width_m + a.offset_m);
    let (y, n) = (stbd.y_n + port.y_n, stbd.n_nm + port.n_nm);
    let q = 0.5 * RHO_SEA * speed * speed * ship.lpp * ship.draught;
    let cy = if q > 0.0 { y / q } else { 0.0 };
    if a.json {
        let b = |o: &norrbin::Output| json!({"eta0": o.eta0, "y_n": o.y_n, "n_nm": o.n_nm, "outside_box": o.outside});
        println!(
            "{}",
            serde_json::to_string_pretty(&json!({
                "ship": ship.name, "speed_kn": a.speed_kn, "h_over_t": a.h_over_t,
                "half_width_m": a.half_width_m, "offset_m": a.offset_m, "slope": a.slope,
                "sloped_bank_factors": a.sloped_bank_factors,
                "starboard_bank": b(&stbd), "port_bank": b(&port),
                "y_n": y, "n_nm": n, "y_over_half_rho_v2_l_t": cy,
            }))?
        );
        return Ok(());
    }
    println!(
        "{} at {} kn, H/T = {}, channel half-width {} m at the toe, offset {} m to starboard, slope {}",
        ship.name, a.speed_kn, a.h_over_t, a.half_width_m, a.offset_m, a.slope
    );
    for (name, o) in [("starboard bank", &stbd), ("port bank", &port)] {
        println!(
            "  {name:<15} eta0 {:.4}  Y {:>10.1} kN  N {:>9.3} MN m{}",
            o.eta0,
            o.y_n / 1e3,
            o.n_nm / 1e6,
            if o.outside {
                "  (eta0 outside its box)"
            } else {
                ""
            }
        );
    }
    println!(
        "  total           Y {:.1} kN (Y/(0.5 rho V^2 L T) = {cy:.4}), N {:.3} MN m (positive: to starboard, bow to starboard)",
        y / 1e3,
        n / 1e6
    );
    Ok(())
}
