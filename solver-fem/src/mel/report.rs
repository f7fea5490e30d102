//! The splash report of a time-domain run: history, profiles, snapshots, the metrics of
//! physics.md §4 and the diagnostics (energy balance, steps, mesh).

use splashlab_api::{
    BodyPressurePoint, Diagnostics, HistoryPoint, Scenario, Snapshot, SplashReport, SurfacePoint,
    GRAVITY_M_S2,
};

use crate::core::element::{self, map_point};
use crate::core::mesh::Mesh;
use crate::core::quadrature::{self, GAUSS_3};

use super::march::{Evaluation, State};
use super::potential::FlowConstants;
use super::sheet::EdgeSheet;
use super::startup::StartUp;

/// Snapshots kept over the run (at equal steps of penetration), besides the first.
const SNAPSHOTS: usize = 12;

/// Index of the turn (the marker nearest the keel: the spray root).
fn turn(state: &State) -> usize {
    let rad = |x: [f64; 2]| x[0].hypot(x[1] + state.zeta);
    (0..state.x.len())
        .min_by(|&a, &b| rad(state.x[a]).total_cmp(&rad(state.x[b])))
        .unwrap_or(0)
}

/// The spray root's station on the wall: its distance from the keel along the wall, and the
/// wall's direction e.
fn root_station(c: &FlowConstants, state: &State) -> (f64, [f64; 2]) {
    let x = spray_root(state);
    let (e, _) = c.wall_axes();
    (x[0] * e[0] + (x[1] + state.zeta) * e[1], e)
}

/// The wetted half-width c: the spray root projected on the wall, r of that point.
pub(crate) fn half_width(c: &FlowConstants, state: &State) -> f64 {
    let (s, e) = root_station(c, state);
    s * e[0]
}

/// The splash height's convention (the same in `fem`, `fem-gwm` and the Wagner preview): the
/// height above the undisturbed level of the wall at the spray root's station, the root
/// projected on the wall along its normal (the point that also sets the wetted half-width).
/// The surface's own turn lies lower by the jet root's thickness ([`crest`], reported as
/// `surface_crest_height_m`).
fn root_wall_height(c: &FlowConstants, state: &State) -> f64 {
    let (s, e) = root_station(c, state);
    s * e[1] - state.zeta
}

/// The spray root: the surface's point nearest the keel, between markers (the distance's
/// parabola through the nearest marker and its neighbours, the position interpolated on the
/// quadratic through the three).
fn spray_root(state: &State) -> [f64; 2] {
    let k = turn(state);
    if k == 0 || k + 1 >= state.x.len() {
        return state.x[k];
    }
    let rad = |x: [f64; 2]| x[0].hypot(x[1] + state.zeta);
    let (r0, r1, r2) = (rad(state.x[k - 1]), rad(state.x[k]), rad(state.x[k + 1]));
    let curvature = r0 - 2.0 * r1 + r2;
    let s = if curvature > 0.0 {
        (0.5 * (r0 - r2) / curvature).clamp(-1.0, 1.0)
    } else {
        0.0
    };
    // Quadratic (Lagrange) through the three markers at s = −1, 0, 1.
    let w = [0.5 * s * (s - 1.0), 1.0 - s * s, 0.5 * s * (s + 1.0)];
    let p = |c: usize| w[0] * state.x[k - 1][c] + w[1] * state.x[k][c] + w[2] * state.x[k + 1][c];
    [p(0), p(1)]
}

/// The surface's crest: the highest point of the surface itself from the far end to the
/// spray root's turn (the jet along the wall excluded).
fn crest(state: &State) -> f64 {
    state.x[..turn(state)]
        .iter()
        .map(|x| x[1])
        .fold(spray_root(state)[1], f64::max)
}

/// The surface from the spray root outward.
fn profile(state: &State) -> Vec<SurfacePoint> {
    state.x[..=turn(state)]
        .iter()
        .rev()
        .map(|x| SurfacePoint {
            r_m: x[0],
            z_m: x[1],
        })
        .collect()
}

/// The keel's pressure from the rate `rate` = dφ_T/dt of φ at the keel following the body.
/// The keel is a stagnation point of the flow relative to the body (φ minus the body's motion
/// goes like r^λ there, λ = 2π/(π + 2β) > 1), so ∇φ = U = (0, −V) at T, dφ_T/dt = φ_t + U·∇φ
/// = φ_t + V², and Bernoulli gives
///   p_T = −ρ(dφ_T/dt − ½V² + g z_T).                                                   (R1)
/// (`fem`'s (N6) in physical terms.) φ_t's own value at the keel converges slowly (it
/// carries the corner's r^{λ−1}: C_p there came out 1.94 at 60° and 1.06 at 75° on the coarse
/// mesh against `fem`'s 1.81 and 1.30), φ_T does not.
fn keel_pressure(c: &FlowConstants, s: &State, rate: f64) -> f64 {
    -c.rho * (rate - 0.5 * s.v * s.v - c.g * s.zeta)
}

/// The shortest interval, as a share of the time, over which dφ_T/dt is taken for (R1), and
/// how many records are kept to find it (a step is at most 2 % of ζ/V).
const KEEL_RATE_SPAN: f64 = 5e-3;
const KEEL_RECORDS: usize = 8;

/// The largest pressure coefficient on the wall, p/(½ρV²), the keel's `p_keel` included.
fn cp_max(c: &FlowConstants, state: &State, e: &Evaluation, p_keel: f64) -> f64 {
    let v_dot = e.rates.v_dot;
    e.loads
        .samples
        .iter()
        .map(|s| s.p0 + s.p_per_v_dot * v_dot)
        .fold(p_keel, f64::max)
        / (0.5 * c.rho * state.v * state.v)
}

/// Min over elements of min det J / max det J.
fn min_quality(e: &Evaluation) -> f64 {
    let mesh = &e.stage.mesh;
    (0..mesh.elements.len())
        .filter_map(|k| element::jacobian_range(k, &mesh.element_coords(k)).ok())
        .map(|(lo, hi)| lo / hi)
        .fold(f64::INFINITY, f64::min)
}

/// The water above the undisturbed level z = 0 (Gauss points above it): its volume (half domain
/// × mult) and momentum ρ∫∇φ dV, upward (the whole body of water, half domain × mult) and
/// outward (one side's, planar, per metre of span; the cone's radial momentum ρ∫u_r dV over
/// the turn).
#[derive(Debug, Clone, Copy, PartialEq)]
struct WaterAbove {
    volume: f64,
    momentum_up: f64,
    momentum_outward: f64,
}

fn water_above(c: &FlowConstants, mesh: &Mesh, phi: &[f64]) -> WaterAbove {
    let (mut v, mut pr, mut pz) = (0.0, 0.0, 0.0);
    for k in 0..mesh.elements.len() {
        let coords = mesh.element_coords(k);
        if coords.iter().all(|x| x[1] <= 0.0) {
            continue;
        }
        let conn = mesh.elements[k];
        for ([xi, eta], w) in quadrature::square(GAUSS_3) {
            if let Ok(m) = map_point(&coords, xi, eta) {
                if m.x[1] > 0.0 {
                    let dv = w * m.det_j * c.weight.at(m.x);
                    let grad = |d: usize| (0..8).map(|a| m.grad[d][a] * phi[conn[a]]).sum::<f64>();
                    v += dv;
                    pr += grad(0) * dv;
                    pz += grad(1) * dv;
                }
            }
        }
    }
    // The planar half domain is one side: its outward momentum is that side's; the cone's
    // turn is the whole of it (mult = 2π).
    let side = if c.a == 0 { 1.0 } else { c.mult };
    WaterAbove {
        volume: c.mult * v,
        momentum_up: c.rho * c.mult * pz,
        momentum_outward: c.rho * side * pr,
    }
}

/// What the run adds to the recorded states.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct RunSummary {
    pub(crate) steps: usize,
    pub(crate) halvings: usize,
    pub(crate) remeshes: usize,
    pub(crate) evaluations: usize,
    pub(crate) courant: f64,
    pub(crate) edge_reached: bool,
    /// Largest move of a marker by the jet's smoothing, over ζ.
    pub(crate) smoothing_shift: f64,
    pub(crate) smoothing_passes: usize,
}

/// Collects the history while the run goes.
pub(crate) struct Recorder {
    c: FlowConstants,
    scenario: Scenario,
    history: Vec<HistoryPoint>,
    snapshots: Vec<Snapshot>,
    zeta0: f64,
    zeta_end: f64,
    next_snapshot: usize,
    crest_max: f64,
    /// The largest [`root_wall_height`] so far: the splash height.
    root_max: f64,
    jet_apex: f64,
    energy0: Option<(f64, f64)>,
    /// The water's momentum P at the first record (energy.rs (E4)), and the far arc's.
    momentum0: f64,
    far_momentum0: f64,
    min_quality: f64,
    reference: (f64, f64, f64),
    energy_reference: (f64, f64),
    volume_reference: f64,
    start_volume_coefficient: f64,
    start_coefficients: Option<[f64; 4]>,
    start_energy_coefficients: Option<(f64, f64)>,
    /// The last few recorded (t, φ_T), and dφ_T/dt at the last, for (R1).
    keel_last: Vec<(f64, f64)>,
    keel_rate: f64,
    /// The water crossing the hand's edge.
    sheet: EdgeSheet,
}

impl Recorder {
    pub(crate) fn new(
        scenario: &Scenario,
        c: &FlowConstants,
        start: &StartUp,
        zeta0: f64,
        zeta_end: f64,
    ) -> Self {
        Recorder {
            c: *c,
            scenario: scenario.clone(),
            history: vec![HistoryPoint {
                t_s: 0.0,
                penetration_m: 0.0,
                velocity_m_s: scenario.entry_speed_m_s(),
                force_n: 0.0,
                wetted_half_width_m: 0.0,
            }],
            snapshots: Vec::new(),
            zeta0,
            zeta_end,
            next_snapshot: 0,
            crest_max: 0.0,
            root_max: 0.0,
            jet_apex: 0.0,
            energy0: None,
            momentum0: 0.0,
            far_momentum0: 0.0,
            min_quality: f64::INFINITY,
            reference: (start.xi_c, start.force_coefficient, start.cp_max),
            energy_reference: (start.kinetic_coefficient, start.cut_power_coefficient),
            volume_reference: start.cut_volume_coefficient,
            start_volume_coefficient: 0.0,
            start_coefficients: None,
            start_energy_coefficients: None,
            keel_last: Vec::new(),
            keel_rate: 0.0,
            sheet: EdgeSheet::default(),
        }
    }

    /// c/ζ, F/(ρV²ζ^{1+a}), C_p,max, crest/ζ at a state.
    fn coefficients(&self, s: &State, e: &Evaluation) -> [f64; 4] {
        [
            half_width(&self.c, s) / s.zeta,
            e.force / (self.c.rho * s.v * s.v * s.zeta.powi(1 + self.c.a)),
            cp_max(&self.c, s, e, keel_pressure(&self.c, s, self.keel_rate)),
            crest(s) / s.zeta,
        ]
    }

    pub(crate) fn record(&mut self, s: &State, e: &Evaluation) {
        // dφ_T/dt over the last recorded interval of at least KEEL_RATE_SPAN of the time
        // (exact where φ_T ∝ t, the constant-speed entry): the step landed on the end can be
        // 1e-5 of it, and over such a step the smoothing's jitter of φ_T would dominate (C_p
        // at 75° came out 1.155 instead of 1.301). At the start-up, the similarity solution's
        // φ_T = VζΦ_T gives V φ_T/ζ.
        let anchor = self
            .keel_last
            .iter()
            .rev()
            .find(|(t0, _)| *t0 <= s.t * (1.0 - KEEL_RATE_SPAN))
            .copied();
        self.keel_rate = match anchor {
            Some((t0, phi0)) => (e.phi_keel - phi0) / (s.t - t0),
            None => s.v * e.phi_keel / s.zeta,
        };
        if self.keel_last.len() >= KEEL_RECORDS {
            self.keel_last.remove(0);
        }
        self.keel_last.push((s.t, e.phi_keel));
        if self.energy0.is_none() {
            self.energy0 = Some((e.kinetic, e.potential));
            self.momentum0 = e.momentum;
            self.far_momentum0 = e.far_momentum;
            self.min_quality = min_quality(e);
            self.start_coefficients = Some(self.coefficients(s, e));
            let a = self.c.a;
            self.start_volume_coefficient = e.rates.cut.volume / (s.v * s.zeta.powi(1 + self.c.a));
            self.start_energy_coefficients = Some((
                e.kinetic / (self.c.rho * s.v * s.v * s.zeta.powi(2 + a)),
                (e.rates.cut.energy + e.rates.cut.leak)
                    / (self.c.rho * s.v.powi(3) * s.zeta.powi(1 + a)),
            ));
        }
        self.history.push(HistoryPoint {
            t_s: s.t,
            penetration_m: s.zeta,
            velocity_m_s: s.v,
            force_n: e.force,
            wetted_half_width_m: half_width(&self.c, s),
        });
        self.sheet
            .record(&self.c, s, e, self.scenario.wall_length_m());
        self.crest_max = self.crest_max.max(crest(s));
        self.root_max = self.root_max.max(root_wall_height(&self.c, s));
        // The jet leaving the cut, flown ballistically under g (also when gravity is off for
        // the entry stage): an upper bound on the spray's height.
        let j = s.x[s.x.len() - 1];
        let uz = e.u_jet[1].max(0.0);
        self.jet_apex = self.jet_apex.max(j[1] + uz * uz / (2.0 * GRAVITY_M_S2));
        let due = self.zeta0
            + (self.zeta_end - self.zeta0) * self.next_snapshot as f64 / SNAPSHOTS as f64;
        if s.zeta >= due * (1.0 - 1e-9) {
            self.snapshots.push(Snapshot {
                t_s: s.t,
                penetration_m: s.zeta,
                free_surface: profile(s),
            });
            self.next_snapshot += 1;
        }
    }

    pub(crate) fn finish(mut self, s: &State, e: &Evaluation, run: &RunSummary) -> SplashReport {
        if self
            .snapshots
            .last()
            .is_none_or(|snap| snap.penetration_m < s.zeta)
        {
            self.snapshots.push(Snapshot {
                t_s: s.t,
                penetration_m: s.zeta,
                free_surface: profile(s),
            });
        }
        self.min_quality = self.min_quality.min(min_quality(e));
        let (k0, p0) = self.energy0.unwrap_or((e.kinetic, e.potential));
        let stored = (e.kinetic - k0) + (e.potential - p0) + s.cut_energy + s.leak_energy;
        let balance = if s.work.abs() > 0.0 {
            (s.work - stored) / s.work
        } else {
            0.0
        };
        // (E5): the impulse the body gives the water, −∫F dt, against its momentum's growth
        // and what the boundaries carry off.
        let relative = |x: f64| {
            if s.impulse.abs() > 0.0 {
                x / s.impulse
            } else {
                0.0
            }
        };
        let water = e.momentum - self.momentum0;
        let momentum_balance = relative(s.impulse + water + s.momentum_out);
        // The same with the far arc's momentum and its own pressure (a check of φ_t there).
        let far = e.far_momentum - self.far_momentum0;
        let far_pressure_balance = relative(s.impulse + water + far + s.momentum_out_far_pressure);
        let v_dot = e.rates.v_dot;
        let keel = BodyPressurePoint {
            r_m: 0.0,
            z_m: -s.zeta,
            p_pa: keel_pressure(&self.c, s, self.keel_rate),
        };
        let body_pressure = std::iter::once(keel)
            .chain(e.loads.samples.iter().map(|w| BodyPressurePoint {
                r_m: w.x[0],
                z_m: w.x[1],
                p_pa: w.p0 + w.p_per_v_dot * v_dot,
            }))
            .collect();
        let coefficients = self.coefficients(s, e);
        let start = self.start_coefficients.unwrap_or(coefficients);
        let sheet = self.sheet.figures();
        let mut warnings = vec![match &sheet {
            Some(f) => format!(
                "flow separation at the hand's edge is not modelled: the run stops when the spray \
                 root reaches the edge (c = L cos β); the jet past the edge runs on along the \
                 wall's line, where the wall carries at most {:.2} % of the force, and the sheet \
                 figures (sheet_*) are of the water crossing the edge",
                100.0 * f.wall_share_past_max
            ),
            None => "flow separation at the hand's edge is not modelled: the run stops when the \
                     spray root reaches the edge (c = L cos β)"
                .to_string(),
        }];
        if !run.edge_reached {
            warnings.push("the run was stopped before the hand's edge (a shortened span)".into());
        }
        if balance.abs() > 5e-3 {
            warnings.push(format!(
                "energy balance off by {:.2} % (work vs kinetic + potential + cut jet)",
                100.0 * balance
            ));
        }
        if !self.scenario.gravity() {
            warnings.push(
                "gravity is off for the entry stage; the cut jet is still flown under \
                 g = 9.81 m/s² for its apex"
                    .into(),
            );
        }
        let mut diagnostics = Diagnostics {
            iterations: run.steps as u64,
            residual: None,
            warnings,
            ..Diagnostics::default()
        };
        let above = water_above(&self.c, &e.stage.mesh, &e.phi);
        let splash_volume = above.volume + s.cut_volume.max(0.0);
        for (k, v) in [
            ("energy_balance_rel", balance),
            ("momentum_balance_rel", momentum_balance),
            ("momentum_balance_far_pressure_rel", far_pressure_balance),
            ("impulse_ns", s.impulse),
            ("water_momentum_ns", water),
            ("boundary_momentum_ns", s.momentum_out),
            ("separation_time_s", s.t),
            ("steps", run.steps as f64),
            ("step_halvings", run.halvings as f64),
            ("stage_evaluations", run.evaluations as f64),
            ("remeshes", run.remeshes as f64),
            ("min_quality", self.min_quality),
            ("smoothing_passes", run.smoothing_passes as f64),
            ("smoothing_max_shift_over_penetration", run.smoothing_shift),
            ("courant_number", run.courant),
            ("work_j", s.work),
            ("kinetic_energy_j", e.kinetic - k0),
            ("potential_energy_j", e.potential - p0),
            ("jet_energy_j", s.cut_energy),
            ("water_above_volume", above.volume),
            ("water_above_momentum_up_ns", above.momentum_up),
            ("water_above_momentum_outward_ns", above.momentum_outward),
            ("jet_volume", s.cut_volume),
            ("boundary_leak_energy_j", s.leak_energy),
            ("start_penetration_m", self.zeta0),
            ("penetration_end_m", s.zeta),
            ("final_velocity_m_s", s.v),
            ("added_mass_kg", e.added_mass),
            ("c_over_penetration", coefficients[0]),
            ("force_coefficient", coefficients[1]),
            ("cp_max", coefficients[2]),
            ("crest_over_penetration", coefficients[3]),
            ("surface_crest_height_m", self.crest_max),
            ("c_over_penetration_start", start[0]),
            ("force_coefficient_start", start[1]),
            ("cp_max_start", start[2]),
            ("crest_over_penetration_start", start[3]),
            ("c_over_penetration_similarity", self.reference.0),
            ("force_coefficient_similarity", self.reference.1),
            ("cp_max_similarity", self.reference.2),
            (
                "kinetic_coefficient_start",
                self.start_energy_coefficients.map_or(0.0, |v| v.0),
            ),
            (
                "cut_power_coefficient_start",
                self.start_energy_coefficients.map_or(0.0, |v| v.1),
            ),
            ("kinetic_coefficient_similarity", self.energy_reference.0),
            (
                "cut_volume_coefficient_start",
                self.start_volume_coefficient,
            ),
            ("cut_volume_coefficient_similarity", self.volume_reference),
            ("cut_power_coefficient_similarity", self.energy_reference.1),
            ("nodes", e.stage.mesh.nodes.len() as f64),
            ("elements", e.stage.mesh.elements.len() as f64),
            (
                "froude_number",
                self.scenario.entry_speed_m_s().powi(2)
                    / (GRAVITY_M_S2 * self.scenario.wall_length_m()),
            ),
        ] {
            diagnostics.values.insert(k.to_string(), v);
        }
        if let Some(f) = sheet {
            let checks = [
                ("sheet_volume_balance_rel", f.volume_balance_rel),
                ("wall_force_past_edge_rel", f.wall_share_past_max),
            ];
            for (k, v) in f.figures.values().into_iter().chain(checks) {
                diagnostics.values.insert(k.to_string(), v);
            }
        }
        SplashReport {
            solver: super::NAME.to_string(),
            splash_height_m: self.root_max,
            jet_apex_m: self.jet_apex,
            splash_volume,
            entry_duration_s: s.t,
            history: self.history,
            free_surface: profile(s),
            body_pressure,
            snapshots: self.snapshots,
            diagnostics,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::mesh::{uniform_nodes, BoundaryKind};
    use crate::core::Weight;

    /// The square 0 ≤ r ≤ 1, −½ ≤ z ≤ ½ (element edges on z = 0) and φ = a r + b z (a uniform
    /// velocity (a, b)): the water above is the upper half, its volume 2 · ½ (planar, both
    /// sides) or 2π ∫₀¹ r dr · ½ = π/2 (cone), its momentum ρ (a, b) times the volume, upward for
    /// the whole and outward for one side (planar) or the turn (cone).
    #[test]
    fn the_water_above_the_level_carries_its_velocity_times_its_volume() {
        let (a, b, rho) = (3.0, -2.0, 998.0);
        let xs = uniform_nodes(0.0, 1.0, 4);
        let mesh = Mesh::structured(
            4,
            4,
            |i, j| [xs[i], xs[j] - 0.5],
            |_, _| BoundaryKind::FreeSurface,
        );
        let phi: Vec<f64> = mesh.nodes.iter().map(|x| a * x[0] + b * x[1]).collect();
        for (weight, ai, mult, volume, side) in [
            (Weight::Planar, 0, 2.0, 1.0, 0.5),
            (
                Weight::Axisymmetric,
                1,
                2.0 * std::f64::consts::PI,
                std::f64::consts::FRAC_PI_2,
                std::f64::consts::FRAC_PI_2,
            ),
        ] {
            let c = FlowConstants {
                weight,
                a: ai,
                mult,
                beta: 0.5,
                rho,
                g: 9.81,
            };
            let w = water_above(&c, &mesh, &phi);
            let close = |x: f64, y: f64, what: &str| {
                assert!(
                    (x - y).abs() < 1e-12 * y.abs(),
                    "{weight:?} {what}: {x} vs {y}"
                )
            };
            close(w.volume, volume, "volume");
            close(w.momentum_up, rho * b * volume, "upward momentum");
            close(w.momentum_outward, rho * a * side, "outward momentum");
        }
    }
}
