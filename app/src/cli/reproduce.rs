//! `splashlab reproduce`: the study's Table 1 beside every solver, and the body-mass comparison.

use clap::Args;
use serde::Serialize;
use splashlab_api::Named;
use splashlab_api::{Cost, DeadriseAngle, Solver};
use splashlab_coach::study::{STUDY_ANGLES_DEG, STUDY_MASSES_KG, TABLE1};
use splashlab_coach::sweep::{Held, Hold, SweepRow};
use splashlab_coach::{EntryPlan, HandPattern};

use super::common::{parse_hold, CREST_DEFINITION, HOLD_HELP, JET_APEX_NOTE};
use super::sweep::{held_value, pattern_at, rows_with_progress};
use super::{Format, OutputArgs, ScenarioArgs};
use crate::error::{AppError, AppResult};
use crate::output::{emit, json_text};
use crate::progress::SweepBars;
use crate::App;

#[derive(Debug, Clone, Args)]
pub struct ReproduceArgs {
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    /// Only this solver (default: every available solver).
    #[arg(long, value_name = "NAME")]
    pub solver: Option<String>,
    #[arg(long, value_name = "half-width|wall-length|depth", help = HOLD_HELP)]
    pub hold: Option<String>,
    #[command(flatten)]
    pub output: OutputArgs,
}

#[derive(Debug, Serialize)]
struct SolverColumn {
    solver: String,
    /// What the rows hold while β varies.
    held: Held,
    rows: Vec<SweepRow>,
    light: Vec<SweepRow>,
    heavy: Vec<SweepRow>,
    ratio_80_over_4: f64,
    /// The same sweep under each other convention.
    other_holds: Vec<OtherHold>,
    /// Each hand pattern with its own nose from the hands.
    patterns: Vec<PatternRow>,
    /// What the solver finds about body mass, in plain words.
    mass_finding: String,
}

#[derive(Debug, Serialize)]
struct OtherHold {
    held: Held,
    splash_percent: Vec<f64>,
    splash_height_m: Vec<f64>,
    ratio_80_over_4: f64,
}

#[derive(Debug, Serialize)]
struct PatternRow {
    pattern: String,
    deadrise_deg: f64,
    wall_length_m: f64,
    splash_height_m: f64,
    /// Percent of the pointed hands' splash.
    percent_of_pointed: f64,
    jet_apex_m: f64,
}

/// The per-solver CSV columns (name suffix, value at Table 1 row i).
type ColumnValue = fn(&SolverColumn, usize) -> String;
const CSV_COLUMNS: [(&str, ColumnValue); 6] = [
    ("splash_percent", |c, i| {
        format!("{:.3}", c.rows[i].splash_percent)
    }),
    ("splash_height_m", |c, i| {
        format!("{:.6e}", c.rows[i].splash_height_m)
    }),
    ("splash_30kg_m", |c, i| {
        format!("{:.6e}", c.light[i].splash_height_m)
    }),
    ("splash_60kg_m", |c, i| {
        format!("{:.6e}", c.heavy[i].splash_height_m)
    }),
    ("jet_apex_30kg_m", |c, i| {
        format!("{:.6e}", c.light[i].jet_apex_m)
    }),
    ("jet_apex_60kg_m", |c, i| {
        format!("{:.6e}", c.heavy[i].jet_apex_m)
    }),
];

/// Table 1 as CSV: angle, the paper's percent, then per solver its percent and the mass
/// comparison, then the convention (`hold`) and each solver's held value.
fn csv_table(columns: &[SolverColumn], hold: Hold) -> AppResult<String> {
    let csv_err = |e: csv::Error| AppError::Other(format!("csv: {e}"));
    let mut w = csv::Writer::from_writer(Vec::new());
    let mut header = vec!["deadrise_deg".to_string(), "paper_percent".to_string()];
    for c in columns {
        header.extend(CSV_COLUMNS.iter().map(|(k, _)| format!("{}_{k}", c.solver)));
    }
    header.push("hold".to_string());
    header.extend(columns.iter().map(|c| format!("{}_held_m", c.solver)));
    w.write_record(&header).map_err(csv_err)?;
    for (i, (deg, pct)) in TABLE1.iter().enumerate() {
        let mut record = vec![deg.to_string(), pct.to_string()];
        for c in columns {
            record.extend(CSV_COLUMNS.iter().map(|(_, value)| value(c, i)));
        }
        record.push(hold.name().to_string());
        record.extend(columns.iter().map(|c| format!("{:.6e}", c.held.value_m)));
        w.write_record(&record).map_err(csv_err)?;
    }
    let bytes = w
        .into_inner()
        .map_err(|e| AppError::Other(format!("csv: {e}")))?;
    String::from_utf8(bytes).map_err(|e| AppError::Other(e.to_string()))
}

pub fn run(app: &App, args: &ReproduceArgs) -> AppResult<()> {
    let scenario = args.scenario.resolve()?;
    let hold = parse_hold(args.hold.as_deref())?;
    let angles: Vec<DeadriseAngle> = STUDY_ANGLES_DEG
        .iter()
        .filter_map(|d| DeadriseAngle::from_degrees(*d))
        .collect();
    // The default solver and every other but the batch ones (seconds per angle: tens of
    // seconds for the tables), which run when named.
    let (solvers, batch): (Vec<_>, Vec<_>) = match &args.solver {
        Some(name) => (vec![app.registry.get(Some(name))?], vec![]),
        None => {
            let (shown, left): (Vec<_>, Vec<_>) = app
                .registry
                .entries()
                .iter()
                .enumerate()
                .partition(|(i, e)| *i == 0 || e.solver.capabilities().cost != Cost::Batch);
            let solvers = |v: Vec<(usize, &splashlab_coach::registry::Registered)>| {
                v.into_iter().map(|(_, e)| e.solver.clone()).collect()
            };
            (solvers(shown), solvers(left))
        }
    };
    let mass = |kg: f64| scenario.with(|s| s.physical.mass_kg = Some(kg));
    let [light_kg, heavy_kg] = STUDY_MASSES_KG;
    let (light, heavy) = (mass(light_kg)?, mass(heavy_kg)?);
    let mut columns = Vec::new();
    let mut skipped: Vec<String> = batch
        .iter()
        .map(|s| {
            format!(
                "{}: a batch solver (seconds to tens of seconds per angle), shown with --solver {}",
                s.name(),
                s.name()
            )
        })
        .collect();
    let bars = SweepBars::default();
    let plans = Plans {
        base: &scenario,
        light: &light,
        heavy: &heavy,
    };
    for solver in &solvers {
        match column(&bars, &**solver, &plans, hold, &angles) {
            Ok(c) => columns.push(c),
            Err(e) if args.solver.is_none() => skipped.push(format!("{}: {e}", solver.name())),
            Err(e) => return Err(e),
        }
    }
    if columns.is_empty() {
        return Err(AppError::Other(format!(
            "no solver could run: {}",
            skipped.join("; ")
        )));
    }
    // The text table lists what it left out; CSV and JSON readers are told on stderr too, so a
    // missing column is never silent.
    if args.output.format != Format::Text {
        for s in &skipped {
            eprintln!("splashlab: warning: reproduce: not shown: {s}");
        }
    }
    let text = match args.output.format {
        Format::Csv => csv_table(&columns, hold)?,
        Format::Json => json_text(&serde_json::json!({
            "scenario": scenario,
            "hold": hold.name(),
            "reference_deg": 80.0,
            "paper": TABLE1.iter().map(|(d, p)| serde_json::json!({"deadrise_deg": d, "splash_percent": p})).collect::<Vec<_>>(),
            "paper_ratio_80_over_4": 100.0 / 5.0,
            "solvers": columns,
            "skipped": skipped,
        }))?,
        Format::Text => text_table(&scenario, hold, &columns, &skipped),
    };
    emit(&text, args.output.output.as_deref())
}

struct Plans<'a> {
    base: &'a EntryPlan,
    light: &'a EntryPlan,
    heavy: &'a EntryPlan,
}

fn ratio_80_over_4(rows: &[SweepRow]) -> f64 {
    rows[6].splash_height_m / rows[0].splash_height_m
}

fn column(
    bars: &SweepBars,
    solver: &dyn Solver,
    plans: &Plans,
    hold: Hold,
    angles: &[DeadriseAngle],
) -> AppResult<SolverColumn> {
    let scenario = plans.base;
    solver.check_supported(scenario.scenario())?;
    let name = solver.name();
    let held = held_value(solver, scenario, hold, angles)?;
    let rows = rows_with_progress(bars, name, solver, scenario, angles, &held)?;
    // The two bodies hold the same nose as the main sweep.
    let light = rows_with_progress(
        bars,
        &format!("{name} light"),
        solver,
        plans.light,
        angles,
        &held,
    )?;
    let heavy = rows_with_progress(
        bars,
        &format!("{name} heavy"),
        solver,
        plans.heavy,
        angles,
        &held,
    )?;
    let mut other_holds = Vec::new();
    for &other in Hold::ALL.iter().filter(|h| **h != hold) {
        let held = held_value(solver, scenario, other, angles)?;
        let rows = rows_with_progress(
            bars,
            &format!("{name} {}", other.name()),
            solver,
            scenario,
            angles,
            &held,
        )?;
        other_holds.push(OtherHold {
            splash_percent: rows.iter().map(|r| r.splash_percent).collect(),
            splash_height_m: rows.iter().map(|r| r.splash_height_m).collect(),
            ratio_80_over_4: ratio_80_over_4(&rows),
            held,
        });
    }
    let patterns = pattern_rows(solver, scenario)?;
    let mass_finding = mass_finding(name, scenario, &light, &heavy);
    Ok(SolverColumn {
        solver: name.to_string(),
        ratio_80_over_4: ratio_80_over_4(&rows),
        held,
        rows,
        light,
        heavy,
        other_holds,
        patterns,
        mass_finding,
    })
}

/// Each pattern with the nose it makes of the scenario's hands (an explicit angle or wall length
/// of the scenario is dropped: this is the patterns' own geometry).
fn pattern_rows(solver: &dyn Solver, scenario: &EntryPlan) -> AppResult<Vec<PatternRow>> {
    let mut out = Vec::new();
    for p in HandPattern::ALL {
        let plan = scenario.with(|s| {
            s.pattern = Some(p.name().to_string());
            s.physical.deadrise_deg = None;
            s.physical.wall_length_m = None;
        })?;
        let r = solver.solve(plan.scenario(), &mut splashlab_api::NoProgress)?;
        out.push(PatternRow {
            pattern: p.name().to_string(),
            deadrise_deg: plan.scenario().deadrise().degrees(),
            wall_length_m: plan.scenario().wall_length_m(),
            splash_height_m: r.splash_height_m,
            percent_of_pointed: 0.0,
            jet_apex_m: r.jet_apex_m,
        });
    }
    let pointed = out.last().map(|r| r.splash_height_m).unwrap_or(f64::NAN);
    for r in &mut out {
        r.percent_of_pointed = if pointed > 0.0 {
            r.splash_height_m / pointed * 100.0
        } else {
            0.0
        };
    }
    Ok(out)
}

/// The mass comparison in plain words: the reading at the end of the hand entry (a fixed depth)
/// and an estimate of the reading at a fixed time (the instant the heavy body's entry ends).
fn mass_finding(solver: &str, plan: &EntryPlan, light: &[SweepRow], heavy: &[SweepRow]) -> String {
    let v0 = plan.scenario().entry_speed_m_s();
    let diff = light
        .iter()
        .zip(heavy)
        .filter(|(l, _)| l.splash_height_m > 0.0)
        .map(|(l, h)| (h.splash_height_m / l.splash_height_m - 1.0) * 100.0)
        .fold(0.0f64, |m, d| if d.abs() > m.abs() { d } else { m });
    let change = |r: &SweepRow| (r.final_velocity_m_s / v0 - 1.0) * 100.0;
    // The angle where the two bodies' speed changes differ most (the bluntest nose, usually).
    let i = (0..light.len())
        .max_by(|&a, &b| {
            let d = |i: usize| (change(&light[i]) - change(&heavy[i])).abs();
            d(a).total_cmp(&d(b))
        })
        .unwrap_or(0);
    let (l, h) = (&light[i], &heavy[i]);
    // At the heavy body's end time the light body is short of its end depth by about
    // V_end × Δt; the crest of a self-similar entry is proportional to the penetration.
    let dt = l.entry_duration_s - h.entry_duration_s;
    let short = if l.final_penetration_m > 0.0 {
        l.final_velocity_m_s * dt / l.final_penetration_m * 100.0
    } else {
        0.0
    };
    // The sheet the hands throw off their edge, where the solver reports one: the angle where
    // the two bodies' sheets differ most.
    let sheet = light
        .iter()
        .zip(heavy)
        .filter_map(|(l, h)| {
            Some((
                l.deadrise_deg,
                (l.sheet_speed_m_s?, h.sheet_speed_m_s?),
                (l.sheet_apex_m?, h.sheet_apex_m?),
            ))
        })
        .filter(|(_, (l, _), _)| *l > 0.0)
        .max_by(|a, b| {
            let off = |s: &(f64, f64)| (s.1 / s.0 - 1.0).abs();
            off(&a.1).total_cmp(&off(&b.1))
        });
    let sheet_text = match sheet {
        Some((deg, (l, h), (al, ah))) => format!(
            " The sheet of water the hands throw off their edge (the jet crossing it before the \
             spray root gets there) feels the mass through the body's speed: at {deg}°, where \
             the two differ most, the 60 kg body's leaves at \
             {h:.2} m/s against the 30 kg body's {l:.2} m/s ({:+.2} %), its ballistic apex (no \
             drag, no break-up: an upper bound) {ah:.1} against {al:.1} m.",
            (h / l - 1.0) * 100.0
        ),
        None => String::new(),
    };
    format!(
        "{solver}: read at a fixed depth (the end of the hand entry, the table above) the 60 kg \
         body's crest differs from the 30 kg body's by at most {diff:+.3} %: the crest is set by \
         how deep the nose has gone, both bodies go equally deep, and the hands' added mass is \
         small against the body (during the hand entry at {deg}° the 30 kg body's speed changes \
         by {ll:+.3} %, the 60 kg body's by {hl:+.3} %). Read at a fixed time instead (the \
         instant the 60 kg entry ends), the 30 kg body is {short:+.3} % short of that depth, so \
         the heavier body's crest is about {short:+.3} % higher: that is the size of \"heavier \
         splashes more\" that deceleration during the hand entry gives. The study's finding can only come from \
         such a fixed-time reading, or a longer, time-resolved entry than the hand contact.\
         {sheet_text}",
        deg = l.deadrise_deg,
        ll = change(l),
        hl = change(h),
    )
}

fn text_table(
    scenario: &EntryPlan,
    hold: Hold,
    columns: &[SolverColumn],
    skipped: &[String],
) -> String {
    let mut t = String::from(
        "The study's Table 1 — percent splash height against deadrise angle (80° = 100 %)\n",
    );
    t.push_str(&format!("scenario: {}\n", scenario.describe()));
    t.push_str(&format!(
        "convention: --hold {} (what stays fixed while β varies; the study does not say)\n",
        hold.name()
    ));
    for c in columns {
        t.push_str(&format!("  {}: {}\n", c.solver, c.held.describe()));
    }
    t.push_str(&format!("{CREST_DEFINITION}\n\n"));
    t.push_str(&format!(
        "{:>6}  {:>8}  {:>8}",
        "β deg", "pattern", "paper %"
    ));
    for c in columns {
        t.push_str(&format!("  {:>22}", format!("{} % (mm)", c.solver)));
    }
    t.push('\n');
    for (i, (deg, pct)) in TABLE1.iter().enumerate() {
        t.push_str(&format!("{deg:>6}  {:>8}  {pct:>8.1}", pattern_at(*deg)));
        for c in columns {
            let r = &c.rows[i];
            t.push_str(&format!(
                "  {:>22}",
                format!(
                    "{:.1} ({:.2} mm)",
                    r.splash_percent,
                    r.splash_height_m * 1e3
                )
            ));
        }
        t.push('\n');
    }
    t.push_str(&format!("{:>6}  {:>8}  {:>8.1}", "80/4", "", 20.0));
    for c in columns {
        if c.ratio_80_over_4.is_finite() {
            t.push_str(&format!("  {:>22.1}", c.ratio_80_over_4));
        } else {
            // A solver without pile-up (von Kármán) has no wave at 4°: 0/0.
            t.push_str(&format!("  {:>22}", "n/a"));
        }
    }
    t.push_str("   (ratio of splash heights)\n");
    t.push_str("\nThe other conventions (splash % of 80° at 4, 10, 20, 30, 45, 60, 80°; 80/4):\n");
    for c in columns {
        for o in &c.other_holds {
            let pct: Vec<String> = o.splash_percent.iter().map(|p| format!("{p:.1}")).collect();
            t.push_str(&format!(
                "  {:<22} {:<44} 80/4 = {:<6} [{} = {:.1} mm]\n",
                format!("{} {}", c.solver, o.held.hold.name()),
                pct.join(", "),
                if o.ratio_80_over_4.is_finite() {
                    format!("{:.1}", o.ratio_80_over_4)
                } else {
                    "n/a".into()
                },
                o.held.hold.quantity(),
                o.held.value_m * 1e3
            ));
        }
    }
    let hands = scenario.hands();
    t.push_str(&format!(
        "\nThe hand patterns, each with its own nose from the hands ({:.0} × {:.0} mm; \
         % of pointed):\n{:>8}  {:>5}  {:>7}",
        hands.length_m * 1e3,
        hands.breadth_m * 1e3,
        "pattern",
        "β deg",
        "L mm"
    ));
    for c in columns {
        t.push_str(&format!("  {:>22}", format!("{} mm (%)", c.solver)));
    }
    t.push('\n');
    for (i, p) in HandPattern::ALL.iter().enumerate() {
        let first = &columns[0].patterns[i];
        t.push_str(&format!(
            "{:>8}  {:>5}  {:>7.1}",
            p.name(),
            first.deadrise_deg,
            first.wall_length_m * 1e3
        ));
        for c in columns {
            let r = &c.patterns[i];
            t.push_str(&format!(
                "  {:>22}",
                format!(
                    "{:.2} ({:.1})",
                    r.splash_height_m * 1e3,
                    r.percent_of_pointed
                )
            ));
        }
        t.push('\n');
    }
    t.push_str(
        "\nBody mass, 30 kg vs 60 kg (the study: heavier gives more splash), same noses as above\n",
    );
    for c in columns {
        t.push_str(&format!(
            "{}:\n{:>6}  {:>14}  {:>14}  {:>14}  {:>14}\n",
            c.solver, "β deg", "splash 30 kg", "splash 60 kg", "jet apex 30 kg", "jet apex 60 kg"
        ));
        for (i, (deg, _)) in TABLE1.iter().enumerate() {
            t.push_str(&format!(
                "{:>6}  {:>11.3} mm  {:>11.3} mm  {:>12.3} m  {:>12.3} m\n",
                deg,
                c.light[i].splash_height_m * 1e3,
                c.heavy[i].splash_height_m * 1e3,
                c.light[i].jet_apex_m,
                c.heavy[i].jet_apex_m
            ));
        }
        t.push_str(&format!("{}\n", c.mass_finding));
    }
    t.push_str(&format!("({JET_APEX_NOTE})\n"));
    if !skipped.is_empty() {
        t.push_str("\nnot shown:\n");
        for s in skipped {
            t.push_str(&format!("  {s}\n"));
        }
    }
    t
}
