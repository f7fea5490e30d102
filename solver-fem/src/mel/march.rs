//! The surface march: classical RK4 on the free-surface markers, the body and the energy
//! integrals, with Δt adapted to the fastest node and the smallest element.
//!
//! The markers are arbitrary Lagrangian–Eulerian nodes: each moves with the fluid's normal
//! velocity and slides along a fixed line of the body-scaled frame (a ray from the keel in
//! the bulk, a station s/ζ = const perpendicular to the wall in the jet), so the kept mesh
//! layout of [`super::remesh`] stays valid. The frame moves at
//!   w_f = U + (V/ζ)(x − x_T),  U = (0, −V), x_T = (0, −ζ) the keel,
//! and a marker with line direction m at
//!   w = w_f + λ m,  λ = (u − w_f)·n / (m·n)   (w·n = u·n: the kinematic condition),  (M1)
//! while φ at the marker changes by the free-surface condition Dφ/Dt = ½|u|² − g z
//! seen from a node moving at w instead of u:
//!   dφ/dt = w·u − ½|u|² − g z.                                                        (M2)
//! The far end F stays on the far arc (w = w_f). Far out, where the rays from the keel graze
//! the nearly flat surface (|m·n| < ½), bulk markers move vertically instead, m = (0, 1); the
//! builder's node then sits where the ray crosses the surface, and is set to the marker.
//! The body: dζ/dt = V, and
//!   (m + m_a) V̇ = m g − F₀  (free fall),  V̇ = 0 (prescribed constant speed),         (M3)
//! F₀ the force for V̇ = 0 and m_a the added mass from the acceleration potential.
//! The step: Δt = C min_i h_i / |u_i − w_i| (h_i the distance to the nearest marker; the
//! relative speed is what advects φ along the surface), at most 2 % of ζ/V.

use crate::core::laplace::LaplaceSystem;

use super::energy::{
    boundary_leak, cut_flux_fields, far_arc_momentum, momentum, potential_energy, water_weight,
    CutFlux,
};
use super::potential::{
    solve_acceleration, solve_potential, surface_normals, wall_loads, BodyState, FlowConstants,
    WallLoads,
};
use super::remesh::{Remesher, StageMesh};
use super::MelError;

/// |cos| of the angle between a bulk marker's ray and the surface normal below which the
/// marker moves vertically instead (the flat outer surface seen from the keel).
const GRAZING: f64 = 0.5;

/// Whether bulk marker i, at `rel` from the keel with surface normal `nrm`, moves vertically:
/// its ray from the keel grazes the surface. Decided once, on the start-up state, and kept
/// for the run: a live test switched a marker at the turn of the wedge at 12° from its ray to
/// the vertical when |cos| crossed 0.5 mid-run (0.501 → −0.750 against the new line within one
/// step), and the jet block's first element folded.
fn grazes(rel: [f64; 2], nrm: [f64; 2]) -> bool {
    let l = rel[0].hypot(rel[1]).max(1e-300);
    ((rel[0] * nrm[0] + rel[1] * nrm[1]) / l).abs() < GRAZING
}

/// The line direction m of (M1) for marker i at `rel` (its position relative to the keel):
/// the wall's normal `nf` in the jet block (i ≥ `jet_start`), else the ray from the keel, or
/// the vertical where that ray grazes the surface (`vertical`, see [`grazes`]). The far end
/// F (i = 0) slides with the frame; its entry is unused.
fn marker_line(
    i: usize,
    jet_start: usize,
    rel: [f64; 2],
    vertical: bool,
    nf: [f64; 2],
) -> [f64; 2] {
    if i == 0 {
        return [0.0, 1.0];
    }
    if i >= jet_start {
        return nf;
    }
    if vertical {
        return [0.0, 1.0];
    }
    let l = rel[0].hypot(rel[1]).max(1e-300);
    [rel[0] / l, rel[1] / l]
}

/// Everything the march integrates.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct State {
    pub(crate) t: f64,
    pub(crate) zeta: f64,
    pub(crate) v: f64,
    /// Markers F … J (physical) and φ there.
    pub(crate) x: Vec<[f64; 2]>,
    pub(crate) phi: Vec<f64>,
    /// ∫ F V dt, ∫ Ė_cut dt, ∫ Q dt since the start-up.
    pub(crate) work: f64,
    pub(crate) cut_energy: f64,
    pub(crate) cut_volume: f64,
    /// ∫ Ė_b dt through the rest of the moving boundary (energy.rs (E3)).
    pub(crate) leak_energy: f64,
    /// ∫ F dt and ∫ Π dt (energy.rs (E5)).
    pub(crate) impulse: f64,
    pub(crate) momentum_out: f64,
    /// ∫ (Π − Q + Π_far) dt: the same with the far arc's own pressure (a check of φ_t there).
    pub(crate) momentum_out_far_pressure: f64,
}

/// d/dt of every component of [`State`].
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Rates {
    pub(crate) v: f64,
    pub(crate) v_dot: f64,
    pub(crate) x: Vec<[f64; 2]>,
    pub(crate) phi: Vec<f64>,
    pub(crate) power: f64,
    /// The force on the body (the impulse's rate).
    pub(crate) force: f64,
    pub(crate) cut: CutFlux,
}

impl State {
    fn advanced(&self, r: &Rates, h: f64) -> State {
        State {
            t: self.t + h,
            zeta: self.zeta + h * r.v,
            v: self.v + h * r.v_dot,
            x: self
                .x
                .iter()
                .zip(&r.x)
                .map(|(x, d)| [x[0] + h * d[0], x[1] + h * d[1]])
                .collect(),
            phi: self
                .phi
                .iter()
                .zip(&r.phi)
                .map(|(p, d)| p + h * d)
                .collect(),
            work: self.work + h * r.power,
            cut_energy: self.cut_energy + h * r.cut.energy,
            cut_volume: self.cut_volume + h * r.cut.volume,
            leak_energy: self.leak_energy + h * r.cut.leak,
            impulse: self.impulse + h * r.force,
            momentum_out: self.momentum_out + h * r.cut.momentum,
            momentum_out_far_pressure: self.momentum_out_far_pressure + h * r.cut.far_arc_pressure,
        }
    }
}

/// The weighted sum Σ c_k r_k of RK4's stages.
fn combine(rates: [&Rates; 4], w: [f64; 4]) -> Rates {
    let n = rates[0].x.len();
    let sum = |f: &dyn Fn(&Rates) -> f64| (0..4).map(|k| w[k] * f(rates[k])).sum::<f64>();
    Rates {
        v: sum(&|r| r.v),
        v_dot: sum(&|r| r.v_dot),
        x: (0..n)
            .map(|i| [sum(&|r| r.x[i][0]), sum(&|r| r.x[i][1])])
            .collect(),
        phi: (0..n).map(|i| sum(&|r| r.phi[i])).collect(),
        power: sum(&|r| r.power),
        force: sum(&|r| r.force),
        cut: CutFlux {
            volume: sum(&|r| r.cut.volume),
            energy: sum(&|r| r.cut.energy),
            leak: sum(&|r| r.cut.leak),
            momentum: sum(&|r| r.cut.momentum),
            far_arc_pressure: sum(&|r| r.cut.far_arc_pressure),
        },
    }
}

/// One evaluation of the flow at a state.
#[derive(Debug, Clone)]
pub(crate) struct Evaluation {
    pub(crate) rates: Rates,
    pub(crate) force: f64,
    pub(crate) added_mass: f64,
    pub(crate) kinetic: f64,
    pub(crate) potential: f64,
    /// The water's vertical momentum P (energy.rs (E4)).
    pub(crate) momentum: f64,
    /// The far arc's share of the water's momentum.
    pub(crate) far_momentum: f64,
    /// The largest Δt allowed by (the Courant number times) the fastest node and the
    /// smallest element.
    pub(crate) dt_limit: f64,
    pub(crate) stage: StageMesh,
    pub(crate) loads: WallLoads,
    /// The fluid's velocity at the jet's end J (what leaves through the cut).
    pub(crate) u_jet: [f64; 2],
    /// ∇φ at the surface markers F … J.
    pub(crate) surface_velocity: Vec<[f64; 2]>,
    /// φ at the stage mesh's nodes.
    pub(crate) phi: Vec<f64>,
    /// φ at the keel (the bottom node of its rounding arc, on the axis), for the keel's
    /// stagnation pressure.
    pub(crate) phi_keel: f64,
}

/// The marching machinery: constants, the remesher, the reused Laplace system.
pub(crate) struct Marcher {
    pub(crate) c: FlowConstants,
    pub(crate) remesher: Remesher,
    /// None: prescribed constant speed; Some(m): free fall of mass m (per span planar).
    pub(crate) mass: Option<f64>,
    pub(crate) courant: f64,
    system: Option<(LaplaceSystem, Vec<[usize; 8]>)>,
    /// Laplace systems built from scratch (new pattern and symbolic analysis).
    pub(crate) remeshes: usize,
    /// Stage evaluations (each two factorization reuses: φ, φ_t⁰, ψ).
    pub(crate) evaluations: usize,
    /// Which bulk markers move vertically ([`grazes`]), fixed on the first state evaluated
    /// (the start-up); empty before.
    vertical: Vec<bool>,
}

impl Marcher {
    pub(crate) fn new(
        c: FlowConstants,
        remesher: Remesher,
        mass: Option<f64>,
        courant: f64,
    ) -> Self {
        Marcher {
            c,
            remesher,
            mass,
            courant,
            system: None,
            remeshes: 0,
            evaluations: 0,
            vertical: Vec::new(),
        }
    }

    /// The markers' vertical flags for state `s`: the kept ones, or decided on `s` (with its
    /// surface normals `normal`) if none are kept yet.
    fn vertical_flags(&self, s: &State, normal: &[[f64; 2]]) -> Vec<bool> {
        if self.vertical.len() == s.x.len() {
            return self.vertical.clone();
        }
        (0..s.x.len())
            .map(|i| grazes([s.x[i][0], s.x[i][1] + s.zeta], normal[i]))
            .collect()
    }

    fn system_for(&mut self, stage: &StageMesh) -> Result<&mut LaplaceSystem, MelError> {
        let same = matches!(&self.system, Some((_, els)) if *els == stage.mesh.elements);
        if same {
            if let Some((s, _)) = self.system.as_mut() {
                s.update(&stage.mesh)?;
            }
        } else {
            let s = LaplaceSystem::new(&stage.mesh, self.c.weight, &stage.chain)?;
            self.system = Some((s, stage.mesh.elements.clone()));
            self.remeshes += 1;
        }
        match self.system.as_mut() {
            Some((s, _)) => Ok(s),
            None => Err(MelError::NonFinite("Laplace system")),
        }
    }

    /// The flow at state `s` and the rates (M1)–(M3).
    pub(crate) fn evaluate(&mut self, s: &State) -> Result<Evaluation, MelError> {
        self.evaluations += 1;
        let stage = self.remesher.build(&s.x, s.zeta)?;
        let c = self.c;
        let body = BodyState {
            zeta: s.zeta,
            v: s.v,
        };
        let system = self.system_for(&stage)?;
        let pot = solve_potential(&c, system, &stage, body, &s.phi)?;
        let (phi_t0, psi) = solve_acceleration(&c, system, &stage, body, &pot)?;
        let loads = wall_loads(&c, &stage, body, &pot.phi, &phi_t0, &psi);
        let v_dot = match self.mass {
            Some(m) => (m * c.g - loads.force0) / (m + loads.added_mass),
            None => 0.0,
        };
        let force = loads.force0 + loads.added_mass * v_dot;
        let (_, nf) = c.wall_axes();
        let n = s.x.len();
        if self.vertical.len() != n {
            self.vertical = self.vertical_flags(s, &pot.normal);
        }
        let vertical = &self.vertical;
        let mut dx = vec![[0.0; 2]; n];
        let mut dphi = vec![0.0; n];
        let mut dt_limit = f64::INFINITY;
        for i in 0..n {
            let x = s.x[i];
            let rel = [x[0], x[1] + s.zeta];
            let w_f = [s.v / s.zeta * rel[0], -s.v + s.v / s.zeta * rel[1]];
            let u = pot.u[i];
            let w = if i == 0 {
                w_f
            } else {
                let nrm = pot.normal[i];
                let m = marker_line(i, stage.jet_start, rel, vertical[i], nf);
                let mn = m[0] * nrm[0] + m[1] * nrm[1];
                if mn.abs() < 0.05 {
                    return Err(MelError::Layout(
                        "a marker's line runs along the free surface",
                    ));
                }
                let lambda = ((u[0] - w_f[0]) * nrm[0] + (u[1] - w_f[1]) * nrm[1]) / mn;
                [w_f[0] + lambda * m[0], w_f[1] + lambda * m[1]]
            };
            dx[i] = w;
            dphi[i] = w[0] * u[0] + w[1] * u[1] - 0.5 * (u[0] * u[0] + u[1] * u[1]) - c.g * x[1];
            let h = [i.saturating_sub(1), (i + 1).min(n - 1)]
                .iter()
                .filter(|&&k| k != i)
                .map(|&k| (s.x[k][0] - x[0]).hypot(s.x[k][1] - x[1]))
                .fold(f64::INFINITY, f64::min);
            let speed = (u[0] - w[0]).hypot(u[1] - w[1]);
            if speed > 0.0 {
                dt_limit = dt_limit.min(self.courant * h / speed);
            }
        }
        dt_limit = dt_limit.min(0.02 * s.zeta / s.v.max(1e-12));
        let phi_t: Vec<f64> = phi_t0
            .iter()
            .zip(&psi)
            .map(|(a, b)| a + v_dot * b)
            .collect();
        let mut cut = cut_flux_fields(&c, &stage, body, &pot.phi, &phi_t)?;
        let rest = boundary_leak(&c, &stage, body, &pot.phi, &phi_t, &dx)?;
        cut.leak = rest.leak;
        // Π of the cut, the surface and the weight, with the far arc's Q or, as a check of
        // φ_t there, its own pressure.
        let common = cut.momentum + rest.surface_momentum + water_weight(&c, &stage.mesh);
        cut.momentum = common + rest.far_q;
        cut.far_arc_pressure = common + rest.far_pressure;
        let kinetic = 0.5 * c.rho * c.mult * pot.energy_norm;
        let potential = potential_energy(&c, &stage.mesh);
        let fluid_momentum = momentum(&c, &stage.mesh, &pot.phi);
        let far_momentum = far_arc_momentum(&c, &stage.mesh, &pot.phi);
        let rates = Rates {
            v: s.v,
            v_dot,
            x: dx,
            phi: dphi,
            power: force * s.v,
            force,
            cut,
        };
        let ok = [force, kinetic, potential, v_dot, dt_limit]
            .iter()
            .all(|v| v.is_finite() || *v == f64::INFINITY);
        if !ok || rates.phi.iter().any(|p| !p.is_finite()) {
            return Err(MelError::NonFinite("stage rates"));
        }
        // The keel's node: the highest node on the axis, the bottom of the keel's rounding
        // arc (the nodes of the arc are all r₀ from T; this one is the same node at every
        // stage).
        let phi_keel = (0..stage.mesh.nodes.len())
            .filter(|&k| stage.mesh.nodes[k][0].abs() <= 1e-12 * s.zeta)
            .max_by(|&a, &b| stage.mesh.nodes[a][1].total_cmp(&stage.mesh.nodes[b][1]))
            .map_or(0.0, |k| pot.phi[k]);
        Ok(Evaluation {
            phi_keel,
            rates,
            force,
            added_mass: loads.added_mass,
            kinetic,
            potential,
            momentum: fluid_momentum,
            far_momentum,
            dt_limit,
            u_jet: pot.u[stage.j],
            surface_velocity: pot.u,
            phi: pot.phi,
            stage,
            loads,
        })
    }

    /// The markers' line directions m of (M1) and the surface normals at state `s`, from the
    /// geometry alone (the same lines and normals an evaluation of `s` uses, without its
    /// solves): what the smoothing needs.
    pub(crate) fn marker_geometry(&self, s: &State) -> (Vec<[f64; 2]>, Vec<[f64; 2]>) {
        let normal = surface_normals(&s.x);
        let jet_start = self.remesher.jet_start(s.x.len());
        let (_, nf) = self.c.wall_axes();
        let vertical = self.vertical_flags(s, &normal);
        let lines = (0..s.x.len())
            .map(|i| {
                let rel = [s.x[i][0], s.x[i][1] + s.zeta];
                marker_line(i, jet_start, rel, vertical[i], nf)
            })
            .collect();
        (lines, normal)
    }

    /// One classical RK4 step of length h from `s`, whose evaluation is `k1`: the new state
    /// (without its evaluation, which the caller makes after the smoothing). `stage_done` is
    /// called after each evaluation and returns false to cancel.
    pub(crate) fn step(
        &mut self,
        s: &State,
        k1: &Evaluation,
        h: f64,
        stage_done: &mut dyn FnMut() -> bool,
    ) -> Result<State, MelError> {
        let e2 = self.evaluate(&s.advanced(&k1.rates, 0.5 * h))?;
        if !stage_done() {
            return Err(MelError::Cancelled);
        }
        let e3 = self.evaluate(&s.advanced(&e2.rates, 0.5 * h))?;
        if !stage_done() {
            return Err(MelError::Cancelled);
        }
        let e4 = self.evaluate(&s.advanced(&e3.rates, h))?;
        if !stage_done() {
            return Err(MelError::Cancelled);
        }
        let r = combine(
            [&k1.rates, &e2.rates, &e3.rates, &e4.rates],
            [1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0],
        );
        Ok(s.advanced(&r, h))
    }
}
