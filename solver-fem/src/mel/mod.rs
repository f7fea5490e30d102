//! The time-domain mixed Eulerian–Lagrangian entry (`fem-td`): the free surface marched in
//! time with gravity, the body's free fall coupled through the acceleration potential, the
//! jet cut where thin (solver-fem/README.md §8).
//!
//! - [`remesh`]: the fluid mesh regenerated from the surface markers at every stage (the
//!   two-block layout of the self-similar solver, kept so the pattern and the symbolic
//!   factorization are reused).
//! - [`potential`]: the φ solve, the acceleration-potential solves on the same
//!   factorization, the surface velocity, the wall pressure and force.
//! - [`march`]: the ALE markers' equations and the RK4 march with adaptive Δt.
//! - [`energy`]: kinetic and potential energy, the fluxes through the jet cut.
//! - [`startup`]: the start from the nonlinear similarity solution at a small penetration.
//! - [`report`]: the splash report.
//! - [`sheet`]: the water that crosses the hand's edge (the sheet's speed, angle, thickness,
//!   apex and volume).
//! - This module: [`FemTdSolver`] and the run from the start-up to the hand's edge.

pub(crate) mod energy;
pub(crate) mod march;
pub(crate) mod potential;
pub(crate) mod remesh;
pub(crate) mod report;
pub(crate) mod sheet;
pub(crate) mod smoothing;
pub(crate) mod startup;

use splashlab_api::{
    Capabilities, Cost, Diagnostics, Motion, Progress, Resolution, Scenario, SolverError,
    SplashReport,
};

use crate::core::FemError;
use crate::similarity::failed;
use crate::wedge;
use march::{Evaluation, Marcher, State};
use potential::FlowConstants;
use report::{Recorder, RunSummary};

pub(crate) const NAME: &str = "fem-td";
const DESCRIPTION: &str = "Q8 finite elements in time: mixed Eulerian–Lagrangian free surface \
(RK4, gravity), free fall coupled through the acceleration potential, jet cut where thin; \
started from the nonlinear similarity solution, run to the hand's edge";

/// Why a time-domain run stopped short.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub(crate) enum MelError {
    #[error(transparent)]
    Fem(#[from] FemError),
    #[error("mesh layout: {0}")]
    Layout(&'static str),
    #[error("non-finite value in {0}")]
    NonFinite(&'static str),
    #[error("cancelled")]
    Cancelled,
}

/// splashlab's time-domain finite-element water-entry solver (`fem-td`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FemTdSolver {
    /// The start-up penetration over the end one, ζ₀/ζ_end.
    start_fraction: f64,
    /// The run ends when the wetted half-width reaches this fraction of L cos β.
    end_fraction: f64,
    /// Courant number of the adaptive step; None: the resolution's.
    courant: Option<f64>,
    /// Whether the markers are smoothed after every step (module `smoothing`).
    smoothing: bool,
}

impl Default for FemTdSolver {
    fn default() -> Self {
        FemTdSolver {
            start_fraction: 0.25,
            end_fraction: 1.0,
            courant: None,
            smoothing: true,
        }
    }
}

/// Courant number per resolution.
fn courant_of(resolution: Resolution) -> f64 {
    match resolution {
        Resolution::Coarse => 1.0,
        Resolution::Default => 0.7,
        Resolution::Fine => 0.5,
    }
}

/// The largest number of RK4 steps before the run gives up.
const MAX_STEPS: usize = 20_000;
/// Halvings of a step tried when a stage's mesh does not fit.
const MAX_HALVINGS: usize = 4;

impl FemTdSolver {
    pub fn new() -> Self {
        Self::default()
    }

    /// A run from ζ₀ = `start` × ζ_end to the wetted width `end` × L cos β (both clamped to
    /// [0.05, 1], start < end), e.g. a short run for the self-similarity checks.
    pub fn with_span(start: f64, end: f64) -> Self {
        let clamp = |v: f64, d: f64| if v.is_finite() { v.clamp(0.05, 1.0) } else { d };
        let start = clamp(start, 0.25);
        let end = clamp(end, 1.0).max(start * 1.01);
        FemTdSolver {
            start_fraction: start,
            end_fraction: end,
            ..Self::default()
        }
    }

    /// The same run with another Courant number C of the adaptive step (clamped to
    /// [0.05, 2]).
    pub fn with_courant(self, courant: f64) -> Self {
        FemTdSolver {
            courant: courant.is_finite().then(|| courant.clamp(0.05, 2.0)),
            ..self
        }
    }
}

impl FemTdSolver {
    /// The same run without the markers' smoothing (to measure its effect).
    pub fn without_smoothing(self) -> Self {
        FemTdSolver {
            smoothing: false,
            ..self
        }
    }
}

fn to_solver_error(e: MelError, diagnostics: Diagnostics) -> SolverError {
    match e {
        MelError::Cancelled => SolverError::Cancelled,
        other => failed(NAME, format!("time-domain march: {other}"), diagnostics),
    }
}

impl splashlab_api::Solver for FemTdSolver {
    fn name(&self) -> &str {
        NAME
    }

    fn description(&self) -> &str {
        DESCRIPTION
    }

    fn capabilities(&self) -> Capabilities {
        Capabilities::all().with_cost(Cost::Batch)
    }

    fn solve(
        &self,
        scenario: &Scenario,
        progress: &mut dyn Progress,
    ) -> Result<SplashReport, SolverError> {
        self.check_supported(scenario)?;
        if !progress.report(0.0) {
            return Err(SolverError::Cancelled);
        }
        let start = startup::start_up(scenario, progress)?;
        self.march(scenario, progress, &start)
    }
}

impl FemTdSolver {
    /// The march from the start-up `start` to the end of the run.
    fn march(
        &self,
        scenario: &Scenario,
        progress: &mut dyn Progress,
        start: &startup::StartUp,
    ) -> Result<SplashReport, SolverError> {
        let geometry = scenario.geometry();
        let (a, mult) = wedge::weight_exponent_and_multiplier(geometry);
        let beta = scenario.deadrise().radians();
        let c = FlowConstants {
            weight: wedge::weight(geometry),
            a,
            mult,
            beta,
            rho: scenario.water_density_kg_m3(),
            g: scenario.g_m_s2(),
        };
        let c_edge = scenario.wall_length_m() * beta.cos();
        let c_end = self.end_fraction * c_edge;
        let zeta_end = c_edge / start.xi_c;
        let zeta0 = self.start_fraction * zeta_end;
        let mass = match scenario.motion() {
            Motion::FreeFall => Some(scenario.mass_kg()),
            Motion::ConstantVelocity => None,
        };
        // A free fall starts where `fem`'s quasi-similar free fall is at ζ₀ (the start-up
        // flow holds the water momentum of a body that has pushed it that deep).
        let (t0, v0) = match mass {
            Some(_) => startup::quasi_similar_state(scenario, zeta0, progress)?,
            None => (
                zeta0 / scenario.entry_speed_m_s(),
                scenario.entry_speed_m_s(),
            ),
        };
        let courant = self
            .courant
            .unwrap_or_else(|| courant_of(scenario.resolution()));
        let mut marcher = Marcher::new(c, start.remesher.clone(), mass, courant);
        let mut state = State {
            t: t0,
            zeta: zeta0,
            v: v0,
            x: start
                .markers
                .iter()
                .map(|x| [zeta0 * x[0], zeta0 * x[1]])
                .collect(),
            phi: start.phi_hat.iter().map(|p| v0 * zeta0 * p).collect(),
            work: 0.0,
            cut_energy: 0.0,
            cut_volume: 0.0,
            leak_energy: 0.0,
            impulse: 0.0,
            momentum_out: 0.0,
            momentum_out_far_pressure: 0.0,
        };
        let fraction = |zeta: f64| {
            (0.3 + 0.7 * (zeta - zeta0) / (zeta_end * self.end_fraction - zeta0)).clamp(0.3, 1.0)
        };
        let diag = |m: &Marcher, steps: usize, s: &State| {
            let mut d = Diagnostics {
                iterations: steps as u64,
                ..Diagnostics::default()
            };
            d.values.insert("steps".into(), steps as f64);
            d.values.insert("remeshes".into(), m.remeshes as f64);
            d.values
                .insert("stage_evaluations".into(), m.evaluations as f64);
            d.values.insert("t_s".into(), s.t);
            d.values.insert("penetration_m".into(), s.zeta);
            d.values.insert("start_penetration_m".into(), zeta0);
            d
        };
        let mut eval: Evaluation = marcher
            .evaluate(&state)
            .map_err(|e| to_solver_error(e, diag(&marcher, 0, &state)))?;
        let zeta_last = zeta_end * self.end_fraction;
        let mut recorder = Recorder::new(scenario, &c, start, zeta0, zeta_last);
        recorder.record(&state, &eval);
        let mut steps = 0;
        let mut halvings_used = 0;
        let mut smoothing_shift = 0.0_f64;
        let mut smoothing_passes = 0;
        while report::half_width(&c, &state) < c_end {
            if steps >= MAX_STEPS {
                return Err(failed(
                    NAME,
                    format!("the march did not reach the hand's edge in {MAX_STEPS} steps"),
                    diag(&marcher, steps, &state),
                ));
            }
            let c_now = report::half_width(&c, &state);
            // The wetted width grows at about (c/ζ) V: land on the end.
            let to_end = (c_end - c_now) / (start.xi_c * state.v.max(1e-12));
            let mut h = eval.dt_limit.min(to_end.max(1e-3 * eval.dt_limit));
            let mut result = None;
            let mut last_error = None;
            for _ in 0..=MAX_HALVINGS {
                let mut stage_done = || progress.report(fraction(state.zeta));
                // The step's end is evaluated once, after the smoothing: the smoothing needs
                // only the markers' geometry (lines and normals), not a solve.
                let attempt =
                    marcher
                        .step(&state, &eval, h, &mut stage_done)
                        .and_then(|mut next| {
                            let shift = if self.smoothing {
                                let (lines, normal) = marcher.marker_geometry(&next);
                                smoothing::smooth_markers(&mut next, &lines, &normal)
                            } else {
                                0.0
                            };
                            let e = marcher.evaluate(&next)?;
                            if !stage_done() {
                                return Err(MelError::Cancelled);
                            }
                            Ok(((next, e), shift))
                        });
                match attempt {
                    Ok(r) => {
                        result = Some(r);
                        break;
                    }
                    Err(MelError::Cancelled) => return Err(SolverError::Cancelled),
                    Err(e @ MelError::Layout(_))
                    | Err(e @ MelError::Fem(FemError::InvertedElement { .. })) => {
                        last_error = Some(e);
                        halvings_used += 1;
                        h *= 0.5;
                    }
                    Err(e) => return Err(to_solver_error(e, diag(&marcher, steps, &state))),
                }
            }
            let Some(((next, next_eval), shift)) = result else {
                let why = last_error.map_or_else(String::new, |e| format!(": {e}"));
                return Err(failed(
                    NAME,
                    format!(
                        "the mesh no longer fits the free surface, the step halved \
                         {MAX_HALVINGS} times{why}"
                    ),
                    diag(&marcher, steps, &state),
                ));
            };
            state = next;
            if self.smoothing {
                smoothing_shift = smoothing_shift.max(shift);
                smoothing_passes += 1;
            }
            eval = next_eval;
            steps += 1;
            recorder.record(&state, &eval);
        }
        if !progress.report(1.0) {
            return Err(SolverError::Cancelled);
        }
        let summary = RunSummary {
            steps,
            halvings: halvings_used,
            remeshes: marcher.remeshes,
            evaluations: marcher.evaluations,
            courant,
            edge_reached: self.end_fraction >= 1.0,
            smoothing_shift,
            smoothing_passes,
        };
        let mut report = recorder.finish(&state, &eval, &summary);
        for (k, v) in [("start_speed_m_s", v0), ("start_time_s", t0)] {
            report.diagnostics.values.insert(k.into(), v);
        }
        if start.refined {
            report.diagnostics.warnings.push(format!(
                "the start-up similarity solution did not converge on the {} mesh: it comes \
                 from the next finer one",
                scenario.resolution().name()
            ));
        }
        Ok(report)
    }
}

#[cfg(test)]
mod tests {
    use splashlab_api::{NoProgress, OnOff, ScenarioSpec};

    use super::*;

    fn scenario() -> Scenario {
        ScenarioSpec {
            geometry: Some("planar".into()),
            deadrise_deg: Some(30.0),
            motion: Some("constant-velocity".into()),
            gravity: Some(OnOff(false)),
            resolution: Some("coarse".into()),
            ..Default::default()
        }
        .resolve()
        .expect("valid scenario")
    }

    /// A surface folded back on itself (two markers of the bulk swapped) makes elements
    /// that turn inside out: the run ends with a Failed error that says where it was, not
    /// with a panic or NaN.
    #[test]
    fn a_folded_surface_fails_with_diagnostics() {
        let s = scenario();
        let mut start = startup::start_up(&s, &mut NoProgress).expect("start-up");
        let k = start.markers.len() / 3;
        start.markers.swap(k, k + 2);
        let r = FemTdSolver::with_span(0.25, 0.3).march(&s, &mut NoProgress, &start);
        match r {
            Err(SolverError::Failed {
                solver,
                message,
                diagnostics,
            }) => {
                assert_eq!(solver, NAME);
                assert!(message.contains("time-domain march"), "{message}");
                assert!(message.contains("inverted"), "{message}");
                for key in ["steps", "penetration_m", "t_s", "remeshes"] {
                    let v = diagnostics.values.get(key).copied();
                    assert!(v.is_some_and(f64::is_finite), "{key}: {v:?}");
                }
            }
            other => panic!("expected Failed, got {other:?}"),
        }
    }
}
