//! `splashlab simulate`: one water entry.

use clap::Args;
use serde::Serialize;
use splashlab_api::SplashReport;
use splashlab_coach::dive::DiveSummary;
use splashlab_coach::palm::Recommendation;
use splashlab_coach::EntryPlan;
use std::path::PathBuf;

use super::common::{advise_from_args, fmt_len, Advised, CREST_SENTENCE, JET_APEX_NOTE};
use super::{Format, OutputArgs, ScenarioArgs, SolverArg};
use crate::error::AppResult;
use crate::output::{csv_text, emit, json_text};
use crate::App;

#[derive(Debug, Clone, Args)]
pub struct SimulateArgs {
    #[command(flatten)]
    pub scenario: ScenarioArgs,
    #[command(flatten)]
    pub solver: SolverArg,
    /// Also draw the chart to FILE (.svg or .png), written atomically.
    #[arg(long, value_name = "FILE")]
    pub plot: Option<PathBuf>,
    #[command(flatten)]
    pub output: OutputArgs,
}

/// The `simulate --format json` object: the report's fields, the resolved scenario and the advice.
#[derive(Serialize)]
pub struct SimulateOutput<'a> {
    pub scenario: &'a EntryPlan,
    #[serde(flatten)]
    pub report: &'a SplashReport,
    pub recommendation: &'a Recommendation,
    /// The nose the pattern makes of the hands (the scenario's β and L unless given explicitly).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub nose: Option<splashlab_coach::hands::Nose>,
    /// The dive of `--dive`, with its entry and whether the hand advice applies.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dive: Option<&'a DiveSummary>,
}

pub fn run(app: &App, args: &SimulateArgs) -> AppResult<()> {
    let Advised {
        plan,
        solver,
        advice,
    } = advise_from_args(app, &args.scenario, args.solver.solver.as_deref())?;
    let (report, rec, dive) = (&advice.report, &advice.recommendation, &advice.dive);
    let text = match args.output.format {
        Format::Json => json_text(&SimulateOutput {
            scenario: &plan,
            report,
            recommendation: rec,
            nose: plan.pattern_nose(),
            dive: dive.as_ref(),
        })?,
        Format::Csv => csv_text(&report.history)?,
        Format::Text => text_summary(&plan, report, rec),
    };
    if let Some(plot) = &args.plot {
        crate::plot::simulate_plot(plot, solver.name(), plan.scenario(), report)?;
    }
    emit(&text, args.output.output.as_deref())
}

pub fn text_summary(plan: &EntryPlan, r: &SplashReport, rec: &Recommendation) -> String {
    let s = plan.scenario();
    let end = r.history.last();
    let peak_force = r.history.iter().map(|h| h.force_n).fold(0.0, f64::max);
    let per_span = if s.geometry() == splashlab_api::Geometry::Planar {
        "/m"
    } else {
        ""
    };
    let mut t = String::new();
    t.push_str(&format!("splashlab — {} solver\n", r.solver));
    t.push_str(&format!("scenario:        {}\n", plan.describe()));
    if let (Some(p), Some(n)) = (plan.pattern(), plan.pattern_nose()) {
        t.push_str(&format!(
            "nose:            {p} hands make {}{}\n",
            n.describe(),
            if plan.nose_is_the_patterns() {
                String::new()
            } else {
                format!(
                    "; solved with β = {}°, L = {:.1} mm as given",
                    s.deadrise().degrees(),
                    s.wall_length_m() * 1e3
                )
            }
        ));
    }
    t.push_str(&format!(
        "splash height:   {:.2} mm  ({CREST_SENTENCE})\n",
        r.splash_height_m * 1e3
    ));
    let values = &r.diagnostics.values;
    if let Some(v) = values.get("jet_volume") {
        t.push_str(&format!(
            "jet:             {:.3e} {} cut off into the jet{}\n",
            v,
            if per_span.is_empty() { "m³" } else { "m²/m" },
            match values.get("jet_energy_j") {
                Some(e) => format!(", carrying {e:.3e} J{per_span}"),
                None => String::new(),
            }
        ));
    }
    t.push_str(&format!(
        "jet apex:        {}  ({JET_APEX_NOTE})\n",
        fmt_len(r.jet_apex_m)
    ));
    // The water crossing the hand's edge (where the solver reports it: `fem` in its nonlinear
    // range, `fem-td`).
    if let (Some(u), Some(a), Some(d), Some(h)) = (
        values.get("sheet_speed_m_s"),
        values.get("sheet_angle_deg"),
        values.get("sheet_thickness_m"),
        values.get("sheet_apex_m"),
    ) {
        t.push_str(&format!(
            "edge sheet:      {u:.1} m/s at {a:.1}° above horizontal, {:.2} mm thick (the jet \
             crossing the hand's edge before the root, flux-weighted); ballistic apex {}, an \
             upper bound\n",
            d * 1e3,
            fmt_len(*h)
        ));
    }
    t.push_str(&format!(
        "splashed volume: {:.3e} {}\n",
        r.splash_volume,
        if per_span.is_empty() { "m³" } else { "m²/m" }
    ));
    t.push_str(&format!(
        "entry duration:  {:.3} ms\n",
        r.entry_duration_s * 1e3
    ));
    if let Some(e) = end {
        t.push_str(&format!(
            "final speed:     {:.2} m/s ({:+.2} %)\n",
            e.velocity_m_s,
            (e.velocity_m_s / s.entry_speed_m_s() - 1.0) * 100.0
        ));
        t.push_str(&format!(
            "wetted width:    {} half-width at the end\n",
            fmt_len(e.wetted_half_width_m)
        ));
    }
    // A tilted or oblique entry: each side's own splash and wall.
    if let (Some(hr), Some(hl), Some(br), Some(bl)) = (
        values.get("splash_height_right_m"),
        values.get("splash_height_left_m"),
        values.get("deadrise_right_deg"),
        values.get("deadrise_left_deg"),
    ) {
        t.push_str(&format!(
            "sides:           +r (front) {:.2} mm on a {br:.1}° wall, −r (back) {:.2} mm on a \
             {bl:.1}° wall\n",
            hr * 1e3,
            hl * 1e3
        ));
    }
    t.push_str(&format!("peak force:      {:.1} N{per_span}\n", peak_force));
    if let Some(p) = values.get("peak_pressure_pa") {
        t.push_str(&format!(
            "peak pressure:   {:.2} MPa  (ideal fluid: an upper bound)\n",
            p / 1e6
        ));
    }
    t.push_str(&format!("\npalm advice: {}\n", rec.advice));
    for w in &r.diagnostics.warnings {
        t.push_str(&format!("warning: {w}\n"));
    }
    t
}
