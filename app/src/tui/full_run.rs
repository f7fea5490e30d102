//! What Enter runs with the full solver, decided by the solver's cost.
//!
//! An interactive solver (up to about a second a solve) runs the study's angles with the chart's
//! held quantity (the chart's points), the shown scenario and the palm advice's untilted palm. A
//! batch solver (`fem-td`: tens of seconds a solve at coarse resolution) would take many minutes
//! for that, and would fail the whole run at the first study angle outside its range (`fem-td`
//! starts from the nonlinear similarity solution, which small angles do not have); what the coach
//! wants from it is this entry's splash in time. So a batch solver runs the shown scenario alone,
//! at coarse resolution unless the scenario names one (`--resolution`, or a scenario file), and
//! the chart's curve and the palm advice stay the preview's. The status line and the panel say
//! which of the two a run is.

use splashlab_api::{Cost, Resolution};
use splashlab_coach::EntryPlan;

use super::chart::full_run_plans;

/// What a full run solves.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FullRun {
    /// The study's angles, the shown scenario and the palm advice ([`full_run_plans`]).
    Study,
    /// The shown scenario alone, at `resolution` (a batch solver); no palm advice.
    Shown { resolution: Resolution },
}

impl FullRun {
    /// What a solver of `cost` runs for `plan`.
    pub fn of(cost: Cost, plan: &EntryPlan) -> FullRun {
        match cost {
            Cost::Batch => FullRun::Shown {
                // A resolution the coach asked for is kept; the default one is too slow here.
                resolution: match plan.given().physical.resolution {
                    Some(_) => plan.scenario().resolution(),
                    None => Resolution::Coarse,
                },
            },
            Cost::Instant | Cost::Interactive => FullRun::Study,
        }
    }

    /// The plan solved for the scenario on screen: `plan` itself, or `plan` at the batch run's
    /// resolution (its cache key differs from `plan`'s when the resolutions do).
    pub fn shown_plan(self, plan: &EntryPlan) -> EntryPlan {
        match self {
            FullRun::Shown { resolution } if resolution != plan.scenario().resolution() => plan
                .with(|g| g.physical.resolution = Some(resolution.name().to_string()))
                // Only the resolution changes, and every resolution is valid.
                .unwrap_or_else(|_| plan.clone()),
            _ => plan.clone(),
        }
    }

    /// The plans the run solves, by angle (degrees).
    pub fn plans(self, plan: &EntryPlan) -> Vec<(f64, EntryPlan)> {
        match self {
            FullRun::Study => full_run_plans(plan),
            FullRun::Shown { .. } => {
                vec![(plan.scenario().deadrise().degrees(), self.shown_plan(plan))]
            }
        }
    }

    /// Whether the run also computes the palm advice.
    pub fn advises(self) -> bool {
        self == FullRun::Study
    }

    /// What the status line says of a batch run ("this scenario only, coarse resolution"); `None`
    /// for the study.
    pub fn scope_text(self) -> Option<String> {
        match self {
            FullRun::Study => None,
            FullRun::Shown { resolution } => Some(format!(
                "this scenario only, {} resolution",
                resolution.name()
            )),
        }
    }
}
