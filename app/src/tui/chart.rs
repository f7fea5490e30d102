//! The Splash chart's convention, shared by the state and the full run: the angles it solves,
//! the quantity it holds while β varies, and the plans a full run solves.

use splashlab_api::DeadriseAngle;
use splashlab_coach::study::STUDY_ANGLES_DEG;
use splashlab_coach::sweep::{geometric_held_value, plan_at, Held, Hold, SweepError};
use splashlab_coach::EntryPlan;

/// The study's seven deadrise angles, degrees.
pub fn study_angles() -> [f64; 7] {
    STUDY_ANGLES_DEG
}

/// What the Splash chart holds while β varies: the command line's default convention (`sweep`,
/// `reproduce`), so that the chart and the CLI show the same noses.
pub const CHART_HOLD: Hold = Hold::HalfWidth;

/// The angles the Splash chart solves besides the plan's own: a 5° grid (the curve is smooth:
/// Wagner's splash grows like tan β at a held half-width) and the study's angles, degrees. Fixed,
/// so that the held value, computed over these once per plan, is the same for the preview, the
/// worker and the cache.
pub fn chart_angles() -> Vec<f64> {
    let mut angles: Vec<f64> = (0..=16).map(|i| 5.0 * i as f64 + 2.0).collect();
    angles.extend(study_angles());
    angles.sort_by(f64::total_cmp);
    angles.dedup();
    angles
}

/// The chart's held value for `plan` ([`CHART_HOLD`] over [`chart_angles`]), or why there is none
/// (a pool too small for some angle's nose).
pub fn chart_held(plan: &EntryPlan) -> Result<Held, SweepError> {
    let angles: Vec<DeadriseAngle> = chart_angles()
        .into_iter()
        .filter_map(DeadriseAngle::from_degrees)
        .collect();
    geometric_held_value(plan, CHART_HOLD, &angles).expect("the chart's hold is a geometric one")
}

/// The plan the chart solves at `deg`: the plan itself at its own angle (so that this point is the
/// current solve, with its cache key), else the plan with `held`'s quantity kept.
pub fn chart_plan(plan: &EntryPlan, held: &Held, deg: f64) -> Option<EntryPlan> {
    if deg == plan.scenario().deadrise().degrees() {
        return Some(plan.clone());
    }
    let beta = DeadriseAngle::from_degrees(deg)?;
    plan_at(plan, held, beta)?.ok()
}

/// The plans a full run solves, by angle (degrees): the study's angles with the chart's held
/// quantity ([`chart_plan`]), then the current plan if its angle is not among them. Without a held
/// value (see [`chart_held`]), the current plan alone.
pub fn full_run_plans(plan: &EntryPlan) -> Vec<(f64, EntryPlan)> {
    let current = plan.scenario().deadrise().degrees();
    let mut plans: Vec<(f64, EntryPlan)> = match chart_held(plan) {
        Ok(held) => study_angles()
            .iter()
            .filter_map(|&d| chart_plan(plan, &held, d).map(|p| (d, p)))
            .collect(),
        Err(_) => vec![],
    };
    if !plans.iter().any(|(d, _)| *d == current) {
        plans.push((current, plan.clone()));
    }
    plans
}
