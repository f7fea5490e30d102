//! The fully nonlinear self-similar water entry (wedge or cone, constant speed, no gravity),
//! splashlab's default backend `fem`: the free surface's shape is iterated until both
//! free-surface conditions hold to ε (see solver-fem/README.md §7).
//!
//! - [`flow`]: the equations, the jet cut and the free-surface iteration.
//! - [`blocks`]: the two-block mesh (polar bulk round the keel, jet block along the wall).
//! - [`mesh`]: the polar bulk grid.
//! - [`wall`]: wall pressure by Bernoulli, force, peak, energy balance.
//! - This module: the warm start from the Generalized Wagner solution, the solution in the
//!   similarity solver's terms (so the quasi-similar motion and the report are shared), and
//!   [`FemNlSolver`].

pub(crate) mod blocks;
pub(crate) mod flow;
pub(crate) mod mesh;
pub(crate) mod sheet;
pub(crate) mod wall;

use std::sync::Mutex;

use splashlab_api::{
    Capabilities, Cost, Diagnostics, Geometry, Progress, Resolution, Scenario, SolverError,
    SplashReport,
};

use crate::similarity::{body_motion, failed, similarity_problem, wetting_iteration};

use crate::edge::Wall;
use crate::similarity::gwm::{GwmSetup, GwmSolution, WallPoint};
use crate::similarity::jet::JetModel;
use crate::wedge;
use flow::{iterate, IterationError, NonlinearFlow, Problem};
use mesh::KeelDensity;
use sheet::edge_sheet;
use wall::{acceleration_added_mass, wall_loads, WallLoads};

/// How the similarity solution is computed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct NonlinearSetup {
    pub(crate) geometry: Geometry,
    pub(crate) tan_beta: f64,
    pub(crate) density: KeelDensity,
    pub(crate) jet_density: blocks::JetDensity,
    /// The jet is cut at |x − T| = cut_factor × |ST|_GWM.
    pub(crate) cut_factor: f64,
    /// Far-arc radius over |ST|_GWM.
    pub(crate) far_factor: f64,
    pub(crate) epsilon: f64,
    pub(crate) max_iterations: usize,
    pub(crate) relaxation: f64,
}

/// The converged similarity solution.
#[derive(Debug, Clone)]
pub(crate) struct NonlinearSolution {
    pub(crate) flow: NonlinearFlow,
    pub(crate) loads: WallLoads,
    /// Solved on the next finer mesh than the scenario's, where the scenario's did not
    /// converge.
    pub(crate) refined: bool,
}

/// The Generalized Wagner solution as the starting surface: its free surface beyond the
/// spray root, and a jet of its matched thickness along the wall up to the cut.
fn warm_start_surface(gwm: &GwmSolution, delta: f64, r_cut: f64, r_far: f64) -> Vec<[f64; 2]> {
    let beta = gwm.tan_beta.atan();
    let (e, n_f) = ([beta.cos(), beta.sin()], [beta.sin(), -beta.cos()]);
    let dist_wall = |x: [f64; 2]| (x[0] * n_f[0] + (x[1] + 1.0) * n_f[1]).abs();
    let mut pts: Vec<[f64; 2]> = vec![[2.0 * r_far, 0.0]];
    pts.extend(
        gwm.surface
            .iter()
            .rev()
            .filter(|x| dist_wall(**x) > 4.0 * delta)
            .copied(),
    );
    // From the last of those points a quarter circle of radius ~ its distance from the
    // wall turns the surface into the jet (a smooth start instead of a kink).
    let r_s = gwm.xi_c.hypot(gwm.eta_c + 1.0);
    if let Some(&last) = pts.last() {
        let d0 = dist_wall(last);
        let s0 = last[0] * e[0] + (last[1] + 1.0) * e[1];
        let rad = d0 - delta;
        for k in 1..=12 {
            let a = std::f64::consts::FRAC_PI_2 * k as f64 / 12.0;
            let (s, d) = (
                s0 + rad * a.sin(),
                delta + rad * (1.0 - a.sin()) * 0.0 + rad * a.cos(),
            );
            pts.push([s * e[0] + d * n_f[0], -1.0 + s * e[1] + d * n_f[1]]);
        }
    }
    let s_last = pts
        .last()
        .map_or(r_s, |x| x[0] * e[0] + (x[1] + 1.0) * e[1]);
    for r in [s_last.max(r_s) + delta, r_cut + 1.0] {
        pts.push([r * e[0] + delta * n_f[0], -1.0 + r * e[1] + delta * n_f[1]]);
    }
    pts
}

/// A converged neighbour's surface as the start at deadrise β (continuation in β): about the
/// keel T, radii scaled by the spray roots' distances r_s/r_s,neighbour and angles above the
/// horizontal turned by (β − β_n)(θ/β_n)⁴, so the jet along the wall turns with the wall
/// while the far surface (θ → 0) stays in place; the jet then runs on along the new wall
/// at its thickness at the cut.
fn continued_surface(
    neighbour: &Neighbour,
    beta: f64,
    r_s: f64,
    r_cut: f64,
    r_far: f64,
) -> Vec<[f64; 2]> {
    let beta_n = neighbour.tan_beta.atan();
    let scale = r_s / neighbour.r_s;
    let mut pts: Vec<[f64; 2]> = vec![[2.0 * r_far, 0.0]];
    pts.extend(neighbour.surface.iter().skip(1).map(|x| {
        let (rho, theta) = (x[0].hypot(x[1] + 1.0), (x[1] + 1.0).atan2(x[0]));
        let turned = theta + (beta - beta_n) * (theta / beta_n).clamp(0.0, 1.0).powi(4);
        let rho = rho * scale;
        [rho * turned.cos(), -1.0 + rho * turned.sin()]
    }));
    let (e, n_f) = ([beta.cos(), beta.sin()], [beta.sin(), -beta.cos()]);
    if let Some(&last) = pts.last() {
        let s = last[0] * e[0] + (last[1] + 1.0) * e[1];
        let d = (last[0] * n_f[0] + (last[1] + 1.0) * n_f[1]).abs();
        for r in [s.max(r_cut) + d, r_cut + 1.0 + d] {
            pts.push([r * e[0] + d * n_f[0], -1.0 + r * e[1] + d * n_f[1]]);
        }
    }
    pts
}

/// The largest energy defect (E1) a converged solution may have: measured across the range
/// it is at most 2.4 % (the cone at 17.5°), while a surface that is wrong at the cut (the
/// cone at 70° with the cut at 1.25 |ST| meets ε with C_F = −3.4) breaks it by orders of
/// magnitude. Such a solution is a failure of the iteration, and the next mesh or the
/// continuation in β is tried.
const ENERGY_GUARD: f64 = 0.05;

/// A converged flow whose wall loads break the energy balance (E1) by more than
/// [`ENERGY_GUARD`] (or whose force is not positive) is a failed attempt.
fn energy_guard(flow: &NonlinearFlow, loads: &WallLoads) -> Result<(), IterationError> {
    let energy_defect = loads.energy_defect();
    // A NaN defect fails too.
    if energy_defect.is_nan() || energy_defect.abs() > ENERGY_GUARD {
        return Err(IterationError::Unphysical {
            iterations: flow.iterations,
            residual: flow.residual,
            energy_defect,
        });
    }
    Ok(())
}

/// A converged solution at a neighbouring deadrise, to start from.
#[derive(Debug, Clone)]
pub(crate) struct Neighbour {
    pub(crate) tan_beta: f64,
    /// Its Generalized Wagner spray root's distance from the keel, |ST|.
    pub(crate) r_s: f64,
    /// Its converged surface, F to the jet's end J at the cut.
    pub(crate) surface: Vec<[f64; 2]>,
}

/// The nonlinear similarity solution started from the Generalized Wagner solution `gwm`
/// (its free surface, its jet thickness, its spray root), or from a converged `neighbour`.
pub(crate) fn solve_nonlinear(
    setup: &NonlinearSetup,
    gwm: &GwmSolution,
    neighbour: Option<&Neighbour>,
    progress: impl FnMut(usize) -> bool,
) -> Result<NonlinearSolution, IterationError> {
    let tan_beta = setup.tan_beta;
    let jet = JetModel::new(
        setup.geometry,
        gwm.xi_c,
        gwm.eta_c,
        tan_beta,
        gwm.root_coefficient,
    );
    let r_s = gwm.xi_c.hypot(gwm.eta_c + 1.0);
    let delta = jet.thickness_rel;
    let r_cut = setup.cut_factor * r_s;
    let r_far = setup.far_factor * r_s;
    let start = match neighbour {
        Some(n) => continued_surface(n, tan_beta.atan(), r_s, r_cut, r_far),
        None => warm_start_surface(gwm, delta, r_cut, r_far),
    };
    let weight = wedge::weight(setup.geometry);
    let problem = Problem {
        weight,
        tan_beta,
        r_cut,
        r_s,
        r_far,
        density: setup.density,
        jet_density: setup.jet_density,
        epsilon: setup.epsilon,
        max_iterations: setup.max_iterations,
        relaxation: setup.relaxation,
    };
    let r0 = 1e-4 * r_s;
    let flow = iterate(&problem, &start, progress)?;
    let (a, mult) = wedge::weight_exponent_and_multiplier(setup.geometry);
    let mut loads = wall_loads(&flow.mesh, &flow.phi, weight, mult, a, r0)?;
    energy_guard(&flow, &loads)?;
    loads.added_mass_coefficient = acceleration_added_mass(&flow.mesh, &flow.psi, weight, mult);
    Ok(NonlinearSolution {
        flow,
        loads,
        refined: false,
    })
}

/// The nonlinear solution in the similarity solver's terms, so the quasi-similar motion and
/// the report of [`crate::similarity`] run on it: coefficients, wall profile, spray root
/// (the surface's turn, projected on the wall), free surface, and the jet through the cut.
pub(crate) fn as_similarity_flow(
    gwm: &GwmSolution,
    nl: &NonlinearSolution,
) -> (GwmSolution, JetModel) {
    let tan_beta = gwm.tan_beta;
    let beta = tan_beta.atan();
    let (a, mult) = wedge::weight_exponent_and_multiplier(gwm.geometry);
    let surface = &nl.flow.surface;
    let rad = |x: [f64; 2]| x[0].hypot(x[1] + 1.0);
    let turn = (0..surface.len())
        .min_by(|&p, &q| rad(surface[p]).total_cmp(&rad(surface[q])))
        .unwrap_or(0);
    let s_root = {
        let x = surface[turn];
        x[0] * beta.cos() + (x[1] + 1.0) * beta.sin()
    };
    let (xi_c, eta_c) = (s_root * beta.cos(), -1.0 + s_root * beta.sin());
    let wall: Vec<WallPoint> = nl
        .loads
        .wall
        .iter()
        .map(|w| WallPoint {
            xi: w.x[0],
            eta: w.x[1],
            p_hat: w.p_hat,
            phi: w.phi,
        })
        .collect();
    let peak = wall
        .iter()
        .copied()
        .max_by(|p, q| p.p_hat.total_cmp(&q.p_hat))
        .unwrap_or(gwm.outer_peak);
    let mut flow = gwm.clone();
    flow.xi_c = xi_c;
    flow.eta_c = eta_c;
    flow.iterations = nl.flow.iterations;
    flow.last_correction = nl.flow.residual;
    flow.wagner_residual = 0.0;
    flow.force_coefficient = nl.loads.force_coefficient;
    flow.added_mass_coefficient = nl.loads.added_mass_coefficient;
    flow.kinetic_coefficient = nl.loads.kinetic_rate * 2.0 / (2.0 + a as f64);
    flow.p_hat_max = peak.p_hat;
    flow.outer_peak = peak;
    flow.wall = wall;
    // The unrestrained surface from the turn outward for the volumes, the whole shape (jet
    // up to the cut) for the report.
    flow.surface = surface[..=turn].iter().rev().copied().collect();
    flow.profile = Some(surface.iter().rev().copied().collect());
    flow.peak_from_wall = true;
    flow.n_nodes = nl.flow.mesh.nodes.len();
    flow.n_elements = nl.flow.mesh.elements.len();
    flow.collapsed_elements = 0;
    flow.min_quality = (0..nl.flow.mesh.elements.len())
        .filter_map(|e| {
            crate::core::element::jacobian_range(e, &nl.flow.mesh.element_coords(e)).ok()
        })
        .map(|(lo, hi)| lo / hi)
        .fold(f64::INFINITY, f64::min);
    // The jet through the cut: volume flux Q = u δ per unit rim length (× 2 sides, × 2πξ_J
    // round the cone), energy flux ½ Q |v_j|² matched to the flux through the cut of (E1).
    let cut = surface[surface.len() - 1];
    let q_half = nl.flow.cut_volume_flux.max(1e-12);
    let per_length = match gwm.geometry {
        Geometry::Planar => q_half,
        Geometry::Axisymmetric => q_half / cut[0].max(1e-12),
    };
    let v = nl.flow.jet_velocity;
    let speed2 = (2.0 * nl.loads.flux_rate / (mult * q_half)).max(0.0);
    let scale = (speed2 / (v[0] * v[0] + v[1] * v[1]).max(1e-300)).sqrt();
    let jet = JetModel {
        geometry: gwm.geometry,
        thickness_rel: per_length,
        root_speed_rel: 1.0,
        velocity_rel: [v[0] * scale, v[1] * scale],
        xi_c: cut[0],
        eta_c: cut[1],
    };
    (flow, jet)
}

const NAME: &str = "fem";
const DESCRIPTION: &str = "Q8 finite elements: fully nonlinear self-similar entry (free-surface \
shape iterated to ε = 1e-4, jet cut where thin; wedge 10°–81°, cone 15°–80°), quasi-similar \
body motion; outside that range the Generalized Wagner solution of fem-gwm";

/// The deadrise range, in degrees, where the nonlinear iteration converges to ε at every
/// resolution (wedge 10°–81°, cone 15°–80°; the tests sweep them; since the meshes grade
/// toward the spray root where the jet is thin ([`densities`]) the energy balances to
/// 0.17 % at default resolution everywhere; above 75° and 70° with the jet cut nearer the
/// root, [`jet_cut_factor`]). Below, the jet is too thin for the jet block at these
/// densities: the wedge at 8°–8.5° and the cone at 12.5°–14° fail on the coarse mesh (the
/// wedge at 9° converges on every mesh, with the finer mesh's rescue on the coarse and the
/// default ones), at 7.5° the first grid folds at the keel. Above, the cone at 81° fails on
/// the coarse mesh (the default one converges through the fine one). Some angles inside need
/// the next finer mesh (the wedge at 10° on the coarse and default meshes, whose first keel
/// element folds, 13° on the coarse one, 55° on the default one, the cone at 15°–16°, 70°
/// and 80° on the coarse one) or the continuation in β. Outside, the Generalized Wagner
/// solution is reported, with a warning.
pub fn nonlinear_range_deg(geometry: Geometry) -> Option<(f64, f64)> {
    match geometry {
        Geometry::Planar => Some((10.0, 81.0)),
        Geometry::Axisymmetric => Some((15.0, 80.0)),
    }
}

/// Where the jet is cut by default, over the Generalized Wagner spray root's |ST|: 1.2
/// (there the jet is thin and the iteration converges fastest), and 1.1 for the steep
/// wedges above 75° and cones above 70°. Their jets are slow: the relative speed along the
/// surface, q = √(|ξ|² − 2Φ) of (N5), falls toward the cut and vanishes before 1.2 |ST|.
/// Measured on the Generalized Wagner start of the wedge at 77.5° (default mesh): q = 0 on
/// the last 8 surface nodes before the cut at 1.2 (the first residual is 2e8 and the
/// iteration diverges), q from 0.116 down to 0.080 at J with the cut at 1.1 (converges in 17
/// steps). Where both converge the two cuts agree to 0.1 %: the wedge at 75° gives the same
/// C_p,max and a force 0.08 % higher with 1.1, the cone at 70° 0.00 % and +0.10 %.
pub(crate) fn jet_cut_factor(geometry: Geometry, beta_deg: f64) -> f64 {
    let steep_from = match geometry {
        Geometry::Planar => 75.0,
        Geometry::Axisymmetric => 70.0,
    };
    // A tolerance for β that went through tan and atan.
    if beta_deg > steep_from + 1e-6 {
        1.1
    } else {
        1.2
    }
}

/// How many nonlinear solutions the process keeps for later calls with the same problem.
const MEMO_SIZE: usize = 32;

/// How many angles, 5° apart toward 35°, the continuation in β may walk through.
const CONTINUATION_STEPS: usize = 2;

/// splashlab's fully nonlinear finite-element water-entry solver (`fem`, the default).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FemNlSolver {
    epsilon: f64,
    max_iterations: usize,
    /// Where the jet is cut, over |ST|_GWM; None: [`jet_cut_factor`].
    cut_factor: Option<f64>,
    /// Whether solutions are kept for later calls with the same problem (see
    /// `nonlinear_flow`); off for benchmarks, which must time the solve.
    memo: bool,
}

impl Default for FemNlSolver {
    fn default() -> Self {
        FemNlSolver {
            epsilon: crate::similarity::DEFAULT_EPSILON,
            max_iterations: 1000,
            cut_factor: None,
            memo: true,
        }
    }
}

impl FemNlSolver {
    pub fn new() -> Self {
        Self::default()
    }

    /// The same solver without the process-wide memo of solutions: every call solves (for
    /// benchmarks; results are identical).
    pub fn uncached(self) -> Self {
        FemNlSolver {
            memo: false,
            ..self
        }
    }

    /// A solver with another free-surface tolerance ε (the largest weak residual of the
    /// free-surface conditions) and iteration cap; a cap too small gives
    /// `SolverError::Failed` with the diagnostics of the last iterate.
    pub fn with_iteration(epsilon: f64, max_iterations: usize) -> Self {
        FemNlSolver {
            epsilon: if epsilon.is_finite() {
                epsilon.clamp(1e-10, 0.1)
            } else {
                crate::similarity::DEFAULT_EPSILON
            },
            max_iterations: max_iterations.max(1),
            ..Self::default()
        }
    }

    /// Where the jet is cut at deadrise `beta_deg`, over the Generalized Wagner spray root's
    /// |ST|.
    pub(crate) fn cut_factor(&self, geometry: Geometry, beta_deg: f64) -> f64 {
        self.cut_factor
            .unwrap_or_else(|| jet_cut_factor(geometry, beta_deg))
    }

    /// A solver cutting the jet at another distance from the keel at every β, in units of
    /// the Generalized Wagner spray root's |ST| (default: [`jet_cut_factor`]; clamped to
    /// [1.05, 1.6]).
    pub fn with_cut(cut_factor: f64) -> Self {
        FemNlSolver {
            cut_factor: cut_factor.is_finite().then(|| cut_factor.clamp(1.05, 1.6)),
            ..Self::default()
        }
    }
}

/// The mesh density factor of a resolution (cells per direction against the default).
pub(crate) fn density_factor(resolution: Resolution) -> f64 {
    match resolution {
        Resolution::Coarse => 0.7,
        Resolution::Default => 1.0,
        Resolution::Fine => 1.4,
    }
}

/// The next finer resolution's factor, if any.
fn finer(resolution: Resolution) -> Option<f64> {
    match resolution {
        Resolution::Coarse => Some(density_factor(Resolution::Default)),
        Resolution::Default => Some(density_factor(Resolution::Fine)),
        Resolution::Fine => None,
    }
}

/// Mesh densities for a density factor `f` at deadrise `beta_deg`. Where the jet is thin
/// (below 45°, fully below 35°: [`thin_jet_weight`]) the rays along the wall end in rings
/// [`ROOT_GRADING`] times stronger graded toward the spray root, and the jet block has
/// [`JET_ALONG`] times the elements along the wall (the cone from 22.5° on, ramped in from
/// 17.5°). Measured over the range at every resolution (release CLI, 2 cores, constant
/// speed, no gravity), against the uniform rings and 24 elements along the jet:
/// - the energy balance (work against kinetic energy plus the jet's flux) within 0.17 % at
///   default resolution everywhere (was +4.1 % at the wedge's 12°, +0.53 % at 20°, +4.07 %
///   at the cone's 15°, +0.76 % at 20°), 0.69 % at worst on the coarse mesh (wedge 11°);
/// - default → fine within 0.14 % on C_p,max and force everywhere (was up to 0.36 %);
/// - C_p,max and force 0.4–0.6 % higher at 12°–22.5°, toward the published values (20°:
///   −0.14 % and −0.43 % against Zhao & Faltinsen, was −0.57 % and −0.92 %);
/// - the surface iterations down from 50 to 27 on average (default mesh: 20° 75 → 31, 30°
///   37 → 21, the cone at 30° 89 → 17), the whole sweep 182 s → 104 s of wall time with
///   the wedge's 10° and 11° added;
/// - the wedge converges from 10° (was 12°), the cone still from 15°.
///
/// Above 45° the meshes are unchanged: there the jet is not thin and the peak is at the
/// keel, and both refinements made the wedge at 50° and 75° stall on the default mesh (and
/// 75° diverge on the fine one) for no gain. The jet block's refinement alone makes the cone
/// at 15°–16° fail on the coarse mesh, hence its later ramp.
pub(crate) fn densities(
    f: f64,
    geometry: Geometry,
    beta_deg: f64,
) -> (KeelDensity, blocks::JetDensity) {
    let n = |k: f64| ((k * f).round() as usize).max(2);
    let w = thin_jet_weight(beta_deg);
    let w_along = w * match geometry {
        Geometry::Planar => 1.0,
        Geometry::Axisymmetric => ((beta_deg - 17.5) / 5.0).clamp(0.0, 1.0),
    };
    (
        KeelDensity {
            n_cut: n(4.0),
            n_near: n(30.0),
            n_outer: n(16.0),
            n_far: n(10.0),
            m_in: n(16.0),
            m_out: n(40.0),
            root_grading: 1.0 + (ROOT_GRADING - 1.0) * w,
        },
        blocks::JetDensity {
            n_across: n(4.0),
            n_along: n(24.0 * (1.0 + (JET_ALONG - 1.0) * w_along)),
        },
    )
}

/// The first ring step beyond 0.6 |ST| over the uniform one where the jet is thin (the
/// rings then shrink toward the spray root: on the default mesh the last is about 6 times
/// finer than with uniform rings). 2 left the wedge's 12° at +0.53 % energy, 3 changes
/// nothing more (+0.16 %).
const ROOT_GRADING: f64 = 2.5;
/// Elements along the jet block where the jet is thin, over the default 24 (× resolution).
const JET_ALONG: f64 = 2.0;

/// 1 where the jet is thin (β ≤ 35°), 0 from 45°, linear between.
fn thin_jet_weight(beta_deg: f64) -> f64 {
    ((45.0 - beta_deg) / 10.0).clamp(0.0, 1.0)
}

impl splashlab_api::Solver for FemNlSolver {
    fn name(&self) -> &str {
        NAME
    }

    fn description(&self) -> &str {
        DESCRIPTION
    }

    fn capabilities(&self) -> Capabilities {
        // 0.25–0.7 s per angle on the release build (the free-surface iteration; 10°, rescued
        // by the fine mesh, 1.9 s), and the memo makes repeats free: an interactive solver, so the
        // TUI's full run solves the study's angles with it (a batch one gets the shown
        // scenario alone).
        Capabilities::all().with_cost(Cost::Interactive)
    }

    fn solve(
        &self,
        scenario: &Scenario,
        progress: &mut dyn Progress,
    ) -> Result<SplashReport, SolverError> {
        self.check_supported(scenario)?;
        let (setup, steps) = similarity_problem(scenario, self.epsilon, 40);
        if !progress.report(0.0) {
            return Err(SolverError::Cancelled);
        }
        let gwm = wetting_iteration(NAME, &setup, progress)?;
        let range = nonlinear_range_deg(scenario.geometry());
        let beta_deg = scenario.deadrise().degrees();
        let in_range = range.is_some_and(|(lo, hi)| (lo..=hi).contains(&beta_deg));
        let mut refined = false;
        let mut momentum_defect = None;
        let mut converged = None;
        let (flow, jet, warning) = if in_range {
            let nl = self.nonlinear_flow(scenario, &setup, &gwm, progress)?;
            refined = nl.refined;
            momentum_defect = Some(nl.loads.momentum_defect());
            let (flow, jet) = as_similarity_flow(&gwm, &nl);
            converged = Some(nl);
            (flow, jet, None)
        } else {
            let jet = JetModel::new(
                scenario.geometry(),
                gwm.xi_c,
                gwm.eta_c,
                gwm.tan_beta,
                gwm.root_coefficient,
            );
            let w = match range {
                Some((lo, hi)) => format!(
                    "β = {beta_deg}° is outside the nonlinear solution's range ({lo}°–{hi}°): \
                     the Generalized Wagner solution (fem-gwm) is reported"
                ),
                None => "no nonlinear solution for this geometry yet: Generalized Wagner \
                         solution reported"
                    .to_string(),
            };
            (gwm, jet, Some(w))
        };
        let entry = body_motion(NAME, scenario, &flow, &jet, steps, progress)?;
        let mut report = crate::similarity::report::splash_report(
            NAME,
            scenario,
            self.epsilon,
            &flow,
            &jet,
            &entry,
        );
        let nonlinear = warning.is_none();
        report.diagnostics.warnings.extend(warning);
        if refined {
            report.diagnostics.warnings.push(format!(
                "the free-surface iteration did not converge on the {} mesh at β = {beta_deg}°: \
                 solved on the next finer one",
                scenario.resolution().name()
            ));
        }
        report
            .diagnostics
            .values
            .insert("mesh_refined".into(), if refined { 1.0 } else { 0.0 });
        report
            .diagnostics
            .values
            .insert("nonlinear".into(), if nonlinear { 1.0 } else { 0.0 });
        // The sheet crossing the hand's edge (the nonlinear flow's jet; the Generalized Wagner
        // model has none along the wall).
        if let Some(nl) = &converged {
            let (a, mult) = wedge::weight_exponent_and_multiplier(scenario.geometry());
            let wall = Wall {
                beta: scenario.deadrise().radians(),
                a,
                mult,
            };
            if let Some((f, balance)) =
                edge_sheet(&nl.flow, &wall, &entry.states, scenario.wall_length_m())
            {
                let check = ("sheet_volume_balance_rel", balance);
                for (k, v) in f.values().into_iter().chain([check]) {
                    report.diagnostics.values.insert(k.into(), v);
                }
            }
        }
        if let Some(m) = momentum_defect {
            report
                .diagnostics
                .values
                .insert("similarity_momentum_balance".into(), m);
        }
        if !progress.report(1.0) {
            return Err(SolverError::Cancelled);
        }
        Ok(report)
    }
}

impl FemNlSolver {
    /// The nonlinear similarity solution of the scenario, warm-started from `gwm`; progress
    /// runs from 0.6 to 0.8 over the expected ~200 surface iterations. Where that start does
    /// not converge, continuation in β: the solution 5° toward 35° (the middle of the range,
    /// where the iteration is fastest) is solved from its own Generalized Wagner start and
    /// its surface is the start at β. The first failure is reported if that fails too.
    ///
    /// The solution depends on the scenario only through the similarity problem (geometry,
    /// β, resolution, pool over wetted width), not on mass, speed or gravity: it is kept for
    /// the process's later calls with the same problem (a sweep's light and heavy bodies,
    /// the TUI's re-runs), at most [`MEMO_SIZE`] of them. The memo changes no result.
    pub(crate) fn nonlinear_flow(
        &self,
        scenario: &Scenario,
        gwm_setup: &GwmSetup,
        gwm: &GwmSolution,
        progress: &mut dyn Progress,
    ) -> Result<NonlinearSolution, SolverError> {
        static MEMO: Mutex<Vec<(String, NonlinearSolution)>> = Mutex::new(Vec::new());
        if !self.memo {
            return self.solve_flow(scenario, gwm_setup, gwm, progress);
        }
        let key = format!(
            "{self:?}|{gwm_setup:?}|{:?}|{:?}|{:?}|{:?}",
            scenario.geometry(),
            scenario.resolution(),
            scenario.pool(),
            (scenario.wall_length_m(), scenario.deadrise().degrees()),
        );
        // A poisoned memo (a panic elsewhere while it was held) is only a cache: go on.
        let lock = || MEMO.lock().unwrap_or_else(|e| e.into_inner());
        let hit = lock()
            .iter()
            .find(|(k, _)| *k == key)
            .map(|(_, s)| s.clone());
        if let Some(solution) = hit {
            return Ok(solution);
        }
        let solution = self.solve_flow(scenario, gwm_setup, gwm, progress)?;
        let mut m = lock();
        if m.len() >= MEMO_SIZE {
            m.remove(0);
        }
        m.push((key, solution.clone()));
        Ok(solution)
    }

    /// [`Self::nonlinear_flow`] without the memo.
    fn solve_flow(
        &self,
        scenario: &Scenario,
        gwm_setup: &GwmSetup,
        gwm: &GwmSolution,
        progress: &mut dyn Progress,
    ) -> Result<NonlinearSolution, SolverError> {
        let pool = scenario.pool();
        let c_end = scenario.wall_length_m() * scenario.deadrise().radians().cos();
        let setup_for = |gwm: &GwmSolution, f: f64| {
            let b_deg = gwm.tan_beta.atan().to_degrees();
            let (density, jet_density) = densities(f, scenario.geometry(), b_deg);
            let r_s = gwm.xi_c.hypot(gwm.eta_c + 1.0);
            let r_far = pool.half_width_m.min(pool.depth_m) / c_end * gwm.xi_c;
            NonlinearSetup {
                geometry: scenario.geometry(),
                tan_beta: gwm.tan_beta,
                density,
                jet_density,
                cut_factor: self.cut_factor(scenario.geometry(), b_deg),
                far_factor: r_far / r_s,
                epsilon: self.epsilon,
                max_iterations: self.max_iterations,
                relaxation: 1.0,
            }
        };
        let f0 = density_factor(scenario.resolution());
        let attempt_at = |f: f64,
                          gwm: &GwmSolution,
                          neighbour: Option<&Neighbour>,
                          progress: &mut dyn Progress| {
            solve_nonlinear(&setup_for(gwm, f), gwm, neighbour, |k| {
                progress.report((0.6 + 0.2 * k as f64 / 200.0).min(0.8))
            })
        };
        let attempt = |gwm: &GwmSolution, neighbour: Option<&Neighbour>, p: &mut dyn Progress| {
            attempt_at(f0, gwm, neighbour, p)
        };
        // The chain of angles 5° apart toward 35°, at most CONTINUATION_STEPS long, solved
        // from the far end (each angle from its Generalized Wagner start first, from its
        // neighbour's converged surface where that fails).
        let first = match attempt(gwm, None, progress) {
            Ok(nl) => return Ok(nl),
            Err(IterationError::Cancelled) => return Err(SolverError::Cancelled),
            Err(e) => e,
        };
        // A stall of this mesh (the wedge at 12° on the default mesh converges on the coarse
        // and the fine ones): the next finer mesh, said in a warning.
        if let Some(f) = finer(scenario.resolution()) {
            match attempt_at(f, gwm, None, progress) {
                Ok(nl) => {
                    return Ok(NonlinearSolution {
                        refined: true,
                        ..nl
                    })
                }
                Err(IterationError::Cancelled) => return Err(SolverError::Cancelled),
                Err(_) => {}
            }
        }
        let mut chain = vec![];
        let mut b = scenario.deadrise().degrees();
        for _ in 0..CONTINUATION_STEPS {
            if (b - 35.0).abs() < 2.5 {
                break;
            }
            b += 5.0f64.copysign(35.0 - b);
            chain.push(b);
        }
        let mut neighbour: Option<Neighbour> = None;
        for &b in chain.iter().rev() {
            let setup_b = GwmSetup {
                tan_beta: b.to_radians().tan(),
                ..*gwm_setup
            };
            let gwm_b = wetting_iteration(NAME, &setup_b, progress)?;
            let solved = match attempt(&gwm_b, None, progress) {
                Ok(nl) => Some(nl),
                Err(IterationError::Cancelled) => return Err(SolverError::Cancelled),
                Err(_) => match &neighbour {
                    Some(n) => match attempt(&gwm_b, Some(n), progress) {
                        Err(IterationError::Cancelled) => return Err(SolverError::Cancelled),
                        r => r.ok(),
                    },
                    None => None,
                },
            };
            neighbour = solved.map(|nl| Neighbour {
                tan_beta: gwm_b.tan_beta,
                r_s: gwm_b.xi_c.hypot(gwm_b.eta_c + 1.0),
                surface: nl.flow.surface,
            });
        }
        if let Some(n) = &neighbour {
            match attempt(gwm, Some(n), progress) {
                Ok(nl) => return Ok(nl),
                Err(IterationError::Cancelled) => return Err(SolverError::Cancelled),
                Err(_) => {}
            }
        }
        Err(self.iteration_error(first))
    }

    /// The diagnostics of the last iterate: iterations, residual and ε.
    fn iterate_diagnostics(&self, iterations: usize, residual: f64) -> Diagnostics {
        let mut d = Diagnostics {
            iterations: iterations as u64,
            residual: Some(residual),
            ..Diagnostics::default()
        };
        d.values
            .insert("free_surface_tolerance_eps".into(), self.epsilon);
        d
    }

    /// A failed iteration as the solver's error, with its diagnostics.
    fn iteration_error(&self, e: IterationError) -> SolverError {
        match e {
            IterationError::Cancelled => SolverError::Cancelled,
            IterationError::Fem(e) => {
                let mut d = Diagnostics::default();
                d.values
                    .insert("free_surface_tolerance_eps".into(), self.epsilon);
                failed(NAME, format!("nonlinear free-surface solve: {e}"), d)
            }
            IterationError::Unphysical {
                iterations,
                residual,
                energy_defect,
            } => {
                let mut d = self.iterate_diagnostics(iterations, residual);
                d.values.insert("energy_defect".into(), energy_defect);
                failed(
                    NAME,
                    format!(
                        "nonlinear free-surface iteration met ε = {:.1e} in {iterations} \
                         iterations, but its flow breaks the energy balance by {:.1} % \
                         (more than {:.0} %)",
                        self.epsilon,
                        100.0 * energy_defect,
                        100.0 * ENERGY_GUARD
                    ),
                    d,
                )
            }
            IterationError::NotConverged {
                iterations,
                residual,
            } => {
                let mut d = self.iterate_diagnostics(iterations, residual);
                d.values
                    .insert("free_surface_iterations".into(), iterations as f64);
                failed(
                    NAME,
                    format!(
                        "nonlinear free-surface iteration did not converge in {iterations} \
                         iterations (largest residual {residual:.2e} > ε = {:.1e})",
                        self.epsilon
                    ),
                    d,
                )
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::mesh::Mesh;

    fn loads(force: f64, kinetic: f64, flux: f64) -> WallLoads {
        WallLoads {
            force_coefficient: force,
            added_mass_coefficient: 0.0,
            p_hat_max: 0.0,
            peak_at: [0.0, 0.0],
            p_hat_keel: 0.0,
            wall: Vec::new(),
            kinetic_rate: kinetic,
            flux_rate: flux,
            momentum_rate: force,
            momentum_flux_rate: 0.0,
        }
    }

    /// The guard passes a flow whose work rate C_F matches kinetic + flux to the bound and
    /// fails one that misses it, has a non-positive force or a NaN, saying by how much.
    #[test]
    fn the_energy_guard_rejects_unbalanced_flows() {
        let flow = NonlinearFlow {
            mesh: Mesh::unit_square(1),
            phi: Vec::new(),
            residual: 5e-5,
            iterations: 40,
            surface: Vec::new(),
            cut_volume_flux: 0.0,
            jet_velocity: [0.0, 0.0],
            surface_velocity: Vec::new(),
            jet_start: 0,
            psi: Vec::new(),
        };
        // 1 % and 4.9 % off: a converged flow.
        assert_eq!(energy_guard(&flow, &loads(10.0, 7.0, 2.9)), Ok(()));
        assert_eq!(energy_guard(&flow, &loads(10.0, 7.0, 2.51)), Ok(()));
        // 5.1 % off either way, a negative force, a NaN: failed attempts.
        for (l, defect) in [
            (loads(10.0, 7.0, 2.49), 0.051),
            (loads(10.0, 7.0, 3.51), -0.051),
            (loads(-3.4, 7.0, 2.9), 1.0),
        ] {
            match energy_guard(&flow, &l) {
                Err(IterationError::Unphysical {
                    iterations: 40,
                    energy_defect,
                    ..
                }) => assert!((energy_defect - defect).abs() < 1e-9, "{energy_defect}"),
                other => panic!("expected Unphysical, got {other:?}"),
            }
        }
        assert!(energy_guard(&flow, &loads(10.0, f64::NAN, 2.9)).is_err());
    }
}
