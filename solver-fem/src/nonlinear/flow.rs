//! The fully nonlinear self-similar flow of a wedge or cone at constant speed, no gravity.
//!
//! With (ξ, η) = (r, z)/(Vt) and φ = V²t Φ(ξ, η), the body's unit downward speed and the
//! keel at T = (0, −1) (the wall η = −1 + ξ tan β):
//!   ∇·(ξ^a ∇Φ) = 0 in the fluid (a = 0 wedge, 1 cone),                         (N1)
//!   ∂Φ/∂n = −n_η on the wall (n out of the fluid),                               (N2)
//!   Φ − ξ·∇Φ + ½|∇Φ|² = 0 on the free surface (p = 0, dynamic),                  (N3)
//!   (∇Φ − ξ)·n = 0 on the free surface (it is a streamline of the relative flow), (N4)
//! and the pressure is p = ρV² p̂, p̂ = −(Φ − ξ·∇Φ + ½|∇Φ|²).
//!
//! Where (N4) holds, the relative velocity ∇Φ − ξ is tangent to the surface with speed q,
//! and (N3) reads Φ + ½q² = ½|ξ|²: along the surface, traversed from the far end F (where
//! the water is at rest, Φ = 0) toward the jet in the direction of the relative flow,
//!   dΦ/ds = ξ·t + √(|ξ|² − 2Φ).                                                  (N5)
//! The iteration (the study's free-surface iteration) therefore alternates, on the
//! two-block mesh of [`super::blocks`]:
//! 1. Φ on the current surface from (N5), on the jet cut from the thin-jet profile (below),
//!    Laplace (N1, N2) solved with these Dirichlet values;
//! 2. the relative normal velocity w_n = Φ_n − ξ·n on the surface from the consistent nodal
//!    fluxes; with Φ from (N5) the dynamic residual is p̂ = −½ w_n², so (N3) and (N4) hold
//!    together exactly when w_n = 0. The reported residual is the weak (Galerkin) one, the
//!    largest over the surface's quadratic edges of |∫ w_n ds| / ∫ q ds (q = √(|ξ|² − 2Φ) the
//!    relative speed), the edge at the cut excepted: node by node the consistent flux carries
//!    an odd–even oscillation where element sizes jump (the junction of the blocks, the
//!    cut's corner) that the Galerkin form does not see;
//! 3. the surface moved to the streamline of the computed relative flow: its normal offset
//!    grows along the surface as dδn/ds = w_n/q, integrated from F (which stays fixed) with
//!    the edges' quadratic interpolants, no node moving by more than a third of the jet's
//!    thinnest thickness in one step.
//!
//! The columns follow the surface for the first 15 steps and are then kept (re-spacing the
//! nodes along the surface at every step would keep shifting the discrete surface); from
//! then on the steps are accelerated by Anderson mixing of the last five (the streamline
//! update alone contracts slowly near the junction of the blocks).
//!
//! Why streamline updates and not Newton: the Jacobian of w_n with respect to the surface
//! shape needs the shape derivative of the Dirichlet-to-Neumann map (a dense coupling of
//! every surface node to every other); the streamline correction is the first-order
//! solution of (N4) for a given flow, costs nothing beyond the solve, and needs no
//! linearisation of the jet's thin geometry; Anderson mixing recovers much of Newton's speed
//! from the iterates themselves.
//!
//! The jet is cut at the wall station s = r_cut, perpendicular to the wall. In a thin jet the
//! relative flow runs along the wall, so the velocity normal to the wall is the frame's,
//! ξ·n_f = cos β + d at distance d from the wall: on the cut
//!   Φ(d) = Φ_J − (δ − d) cos β − (δ² − d²)/2,
//! Φ_J the surface value where the cut meets the jet's free surface (thickness δ).

use crate::core::assembly::add_neumann_load;
use crate::core::element::{self, edge_shape};
use crate::core::laplace::LaplaceSystem;
use crate::core::mesh::{BoundaryKind, Mesh};
use crate::core::quadrature::GAUSS_5;
use crate::core::{FemError, Weight};

use super::blocks::{blocks, Domain, Frozen, JetDensity};
use super::mesh::KeelDensity;

/// One converged (or last) state of the iteration.
#[derive(Debug, Clone)]
pub(crate) struct NonlinearFlow {
    pub(crate) mesh: Mesh,
    pub(crate) phi: Vec<f64>,
    /// Largest |w_n|/q over the surface nodes.
    pub(crate) residual: f64,
    pub(crate) iterations: usize,
    /// The converged surface from the far end F to the jet's end J at the cut.
    pub(crate) surface: Vec<[f64; 2]>,
    /// Relative volume flux out through the cut, ∫ (∇Φ − ξ)·n ξ^a ds (half domain).
    pub(crate) cut_volume_flux: f64,
    /// The fluid's velocity ∇Φ at J (the jet leaving through the cut).
    pub(crate) jet_velocity: [f64; 2],
    /// ∇Φ at every surface node (F to J): along the surface Φ_s = ξ·t + q (N5), across it
    /// ξ·n (N4), on the converged surface (to the accuracy of its nodal normals, the chords'
    /// through each node's neighbours).
    pub(crate) surface_velocity: Vec<[f64; 2]>,
    /// Index in `surface` of the jet block's first surface node P₀ (from it on the nodes lie
    /// on the block's stations).
    pub(crate) jet_start: usize,
    /// The unit-acceleration potential Ψ on the converged domain: Ψ = 0 on the free surface
    /// and the cut (an acceleration of the body leaves their pressure at zero), ∂Ψ/∂n = −n_η
    /// on the wall (Φ's wall condition (N2)). It gives the added mass of the body's
    /// acceleration, −mult ∫ Ψ n_η ξ^a ds (see [`super::wall::acceleration_added_mass`]).
    pub(crate) psi: Vec<f64>,
}

/// What the iteration needs.
#[derive(Debug, Clone)]
pub(crate) struct Problem {
    pub(crate) weight: Weight,
    pub(crate) tan_beta: f64,
    pub(crate) r_cut: f64,
    /// What the grid is built from (it follows the jet).
    pub(crate) r_s: f64,
    pub(crate) r_far: f64,
    pub(crate) density: KeelDensity,
    pub(crate) jet_density: JetDensity,
    pub(crate) epsilon: f64,
    pub(crate) max_iterations: usize,
    pub(crate) relaxation: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub(crate) enum IterationError {
    Fem(FemError),
    NotConverged {
        iterations: usize,
        residual: f64,
    },
    /// The iteration met ε, but the flow breaks the energy balance (E1) of the wall loads
    /// (a surface that satisfies the conditions where they are checked and is wrong
    /// elsewhere, e.g. at the cut).
    Unphysical {
        iterations: usize,
        residual: f64,
        energy_defect: f64,
    },
    Cancelled,
}

impl From<FemError> for IterationError {
    fn from(e: FemError) -> Self {
        IterationError::Fem(e)
    }
}

/// Φ along the chain: by (N5) on the surface from F (chain[0]) to J (chain[j]), then across
/// the cut by the thin-jet profile; and q = √(|ξ|² − 2Φ). `x` are the chain's positions.
fn chain_potential(beta: f64, x: &[[f64; 2]], j: usize, delta: f64) -> (Vec<f64>, Vec<f64>) {
    let n = x.len();
    let mut phi = vec![0.0; n];
    let mut q = vec![0.0; n];
    let rhs = |x: [f64; 2], t: [f64; 2], f: f64| {
        let xi2 = x[0] * x[0] + x[1] * x[1];
        x[0] * t[0] + x[1] * t[1] + (xi2 - 2.0 * f).max(0.0).sqrt()
    };
    q[0] = x[0][0].hypot(x[0][1]);
    for i in 1..=j {
        let (a, b) = (x[i - 1], x[i]);
        let d = [b[0] - a[0], b[1] - a[1]];
        let h = d[0].hypot(d[1]);
        if h == 0.0 {
            phi[i] = phi[i - 1];
            q[i] = q[i - 1];
            continue;
        }
        let t = [d[0] / h, d[1] / h];
        // Midpoint rule (second order) along the straight piece.
        let k1 = rhs(a, t, phi[i - 1]);
        let mid = [a[0] + 0.5 * d[0], a[1] + 0.5 * d[1]];
        let k2 = rhs(mid, t, phi[i - 1] + 0.5 * h * k1);
        phi[i] = phi[i - 1] + h * k2;
        q[i] = (b[0] * b[0] + b[1] * b[1] - 2.0 * phi[i]).max(0.0).sqrt();
    }
    // Cut: distance from the wall d = δ − |x − J|, Φ(d) = Φ_J − (δ − d) cos β − (δ² − d²)/2.
    let cb = beta.cos();
    for i in j + 1..n {
        let dist = (x[i][0] - x[j][0]).hypot(x[i][1] - x[j][1]);
        let d = (delta - dist).max(0.0);
        phi[i] = phi[j] - (delta - d) * cb - 0.5 * (delta * delta - d * d);
        q[i] = q[j];
    }
    (phi, q)
}

/// Consistent flux ∫ Φ_n N_i w ds at the Dirichlet nodes, as the residual K Φ − F summed
/// element by element, then the nodal Φ_n along the chain by the boundary mass matrix of
/// its quadratic edges.
fn chain_normal_velocity(
    weight: Weight,
    mesh: &Mesh,
    chain: &[usize],
    phi: &[f64],
    load: &[f64],
) -> Result<Vec<f64>, FemError> {
    // K Φ − F is needed at the chain's nodes only: the elements touching the chain.
    let mut on_chain = vec![false; mesh.nodes.len()];
    for &i in chain {
        on_chain[i] = true;
    }
    let mut residual: Vec<f64> = load.iter().map(|f| -f).collect();
    for (e, conn) in mesh.elements.iter().enumerate() {
        if !conn.iter().any(|&i| on_chain[i]) {
            continue;
        }
        let k = element::stiffness(e, &mesh.element_coords(e), weight)?;
        for a in 0..8 {
            let mut s = 0.0;
            for b in 0..8 {
                s += k[a][b] * phi[conn[b]];
            }
            residual[conn[a]] += s;
        }
    }
    let n = chain.len();
    use faer::prelude::*;
    use faer::Side;
    let mut m = Mat::<f64>::zeros(n, n);
    for e in 0..(n - 1) / 2 {
        let xs = [
            mesh.nodes[chain[2 * e]],
            mesh.nodes[chain[2 * e + 1]],
            mesh.nodes[chain[2 * e + 2]],
        ];
        for &(s, wq) in GAUSS_5 {
            let (nn, dn) = edge_shape(s);
            let mut x = [0.0; 2];
            let mut t = [0.0; 2];
            for k in 0..3 {
                for c in 0..2 {
                    x[c] += nn[k] * xs[k][c];
                    t[c] += dn[k] * xs[k][c];
                }
            }
            let w = wq * t[0].hypot(t[1]) * weight.at(x);
            for a in 0..3 {
                for b in 0..3 {
                    m[(2 * e + a, 2 * e + b)] += nn[a] * nn[b] * w;
                }
            }
        }
    }
    let mut rhs = Mat::<f64>::from_fn(n, 1, |i, _| residual[chain[i]]);
    let llt = m
        .llt(Side::Lower)
        .map_err(|_| FemError::Factorization("surface mass matrix".into()))?;
    llt.solve_in_place(rhs.as_mut());
    Ok((0..n).map(|i| rhs[(i, 0)]).collect())
}

/// Outward unit normals of the surface polyline at its nodes (fluid below-left of the
/// traversal from F toward the wall).
fn normals(x: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let n = x.len();
    (0..n)
        .map(|i| {
            // Traversal direction t from F (index 0) toward J.
            let (a, b) = (x[i.saturating_sub(1)], x[(i + 1).min(n - 1)]);
            let d = [b[0] - a[0], b[1] - a[1]];
            let h = d[0].hypot(d[1]).max(1e-300);
            let t = [d[0] / h, d[1] / h];
            [t[1], -t[0]]
        })
        .collect()
}

/// Positions of the surface nodes (F to J) of `b`, flattened.
fn surface_state(b: &super::blocks::Blocks) -> Vec<f64> {
    b.chain[..=b.j]
        .iter()
        .flat_map(|&i| b.mesh.nodes[i])
        .collect()
}

/// Steps over which a converging residual halves at least (else: a stall). Every run of the
/// range converges within 86 steps at every resolution (the cone at 17.5° on the fine mesh;
/// 27 on average), so a stall is given up after 120 (was 300, before the meshes graded
/// toward the spray root: a rescue on the next finer mesh then cost 300 wasted steps).
const STALL_WINDOW: usize = 120;
/// Once the layout is kept, an iteration whose residual grows past this multiple of the
/// best it has had is diverging and is given up (the caller tries the next mesh or the
/// continuation in β). Measured on 2026-12-22 over the wedge at 10°–80° and the cone at
/// 15°–80° at every resolution (106 attempts): every attempt that converged stayed within
/// 8.4 times its best (the wedge at 10° on the fine mesh; 6.6 at 15°), while the wedge at
/// 10° on the default mesh, which reached 4.0e-4 and then wandered up to 2.1e-2 until its
/// keel element folded at step 114, crosses 20 times its best at step 62, and the coarse
/// mesh's 13° (folded at step 80) at step 62 too.
const DIVERGED: f64 = 20.0;
/// Depth of the Anderson acceleration (past steps kept).
const ANDERSON_DEPTH: usize = 5;
/// The Anderson history is dropped when the residual grows past this multiple of its best
/// since the last restart: an old history that no longer describes the map near the
/// iterate makes the steps wander. Measured at default resolution, the wedge at 17.5°–25°:
/// without the restart the iteration wandered between 2e-4 and 5e-4 for 300 steps at 17.5°
/// and 20° (after a change of the factor's ordering that moved only round-off) and needed the
/// fine mesh; with it 168, 75, 77, 71 steps on the default mesh (1.5: 161, 158, 105, 58; 3: 83,
/// 136, 87, 61); elsewhere in the range the counts stay (45°–75° 23–27, cone 29–89).
const ANDERSON_RESTART: f64 = 2.0;

/// The residual leaves out the surface within this many jet thicknesses δ of the cut's
/// corner J. Measured: the defect where the imposed thin-jet profile meets the surface
/// stays at 2e-4 to 5e-4 on the edge next to J at 60°–70°, and at 9.8e-4 (default mesh) and
/// 8.9e-4 (fine) about 3.5 δ from J at 75°, while the rest of the surface converges; with
/// 4 δ the wedge at 72.5°–75° and the cone at 67.5°–70° converge in 24–29 steps. The
/// cut-independence tests check that this does not hide an error of the surface.
const CUT_CORNER_THICKNESSES: f64 = 4.0;

/// Anderson acceleration (type II) of a fixed-point iteration x ↦ G(x): from the last m
/// residuals f = G(x) − x, the combination minimising |f − ΔF γ| (least squares, normal
/// equations with a small Tikhonov term), x⁺ = x + f − (ΔX + ΔF) γ.
struct Anderson {
    depth: usize,
    xs: Vec<Vec<f64>>,
    fs: Vec<Vec<f64>>,
}

impl Anderson {
    fn new(depth: usize) -> Self {
        Anderson {
            depth,
            xs: Vec::new(),
            fs: Vec::new(),
        }
    }

    fn reset(&mut self) {
        self.xs.clear();
        self.fs.clear();
    }

    /// The accelerated next state from state x and its image g = G(x), or None while the
    /// history is too short.
    fn step(&mut self, x: &[f64], g: &[f64]) -> Option<Vec<f64>> {
        if x.len() != g.len() || self.xs.last().is_some_and(|l| l.len() != x.len()) {
            self.reset();
            return None;
        }
        let f: Vec<f64> = g.iter().zip(x).map(|(a, b)| a - b).collect();
        self.xs.push(x.to_vec());
        self.fs.push(f.clone());
        if self.xs.len() > self.depth + 1 {
            self.xs.remove(0);
            self.fs.remove(0);
        }
        let m = self.xs.len() - 1;
        if m == 0 {
            return None;
        }
        let d = |v: &Vec<Vec<f64>>, k: usize| -> Vec<f64> {
            v[k + 1].iter().zip(&v[k]).map(|(a, b)| a - b).collect()
        };
        let df: Vec<Vec<f64>> = (0..m).map(|k| d(&self.fs, k)).collect();
        let dx: Vec<Vec<f64>> = (0..m).map(|k| d(&self.xs, k)).collect();
        let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(p, q)| p * q).sum::<f64>();
        let mut a = vec![vec![0.0; m]; m];
        let mut rhs = vec![0.0; m];
        for i in 0..m {
            for k in 0..m {
                a[i][k] = dot(&df[i], &df[k]);
            }
            rhs[i] = dot(&df[i], &f);
        }
        let scale = (0..m).map(|i| a[i][i]).fold(0.0, f64::max).max(1e-300);
        for (i, row) in a.iter_mut().enumerate() {
            row[i] += 1e-10 * scale;
        }
        let gamma = solve_small(a, rhs)?;
        let mut next: Vec<f64> = x.iter().zip(&f).map(|(p, q)| p + q).collect();
        for k in 0..m {
            for (i, v) in next.iter_mut().enumerate() {
                *v -= gamma[k] * (dx[k][i] + df[k][i]);
            }
        }
        next.iter().all(|v| v.is_finite()).then_some(next)
    }
}

/// Gaussian elimination with partial pivoting for the small Anderson system.
fn solve_small(mut a: Vec<Vec<f64>>, mut b: Vec<f64>) -> Option<Vec<f64>> {
    let n = b.len();
    for c in 0..n {
        let p = (c..n).max_by(|&i, &k| a[i][c].abs().total_cmp(&a[k][c].abs()))?;
        if a[p][c].abs() < 1e-300 {
            return None;
        }
        a.swap(c, p);
        b.swap(c, p);
        for r in c + 1..n {
            let f = a[r][c] / a[c][c];
            for k in c..n {
                a[r][k] -= f * a[c][k];
            }
            b[r] -= f * b[c];
        }
    }
    let mut x = vec![0.0; n];
    for r in (0..n).rev() {
        let s: f64 = (r + 1..n).map(|k| a[r][k] * x[k]).sum();
        x[r] = (b[r] - s) / a[r][r];
    }
    Some(x)
}

/// Steps after which the surface columns stay where they are.
const FREEZE_AFTER: usize = 15;

/// Runs the free-surface iteration from the surface polyline `start` (F toward the jet's
/// end; a warm start). `progress(k)` is called after each solve and returns false to cancel.
pub(crate) fn iterate(
    p: &Problem,
    start: &[[f64; 2]],
    mut progress: impl FnMut(usize) -> bool,
) -> Result<NonlinearFlow, IterationError> {
    let beta = p.tan_beta.atan();
    let domain = Domain {
        beta,
        r_s: p.r_s,
        r_cut: p.r_cut,
        r_far: p.r_far,
        density: p.density,
        jet: p.jet_density,
    };
    let build = |pts: &[[f64; 2]], frozen: Option<&Frozen>| {
        blocks(pts, &domain, frozen).ok_or(FemError::Mesh(
            "the free surface is not star-shaped from the keel".into(),
        ))
    };
    let (mut b, mut layout) = build(start, None)?;
    let mut anderson = Anderson::new(ANDERSON_DEPTH);
    let mut best_since_restart = f64::INFINITY;
    let mut system: Option<LaplaceSystem> = None;
    let mut residual = f64::INFINITY;
    let mut history: Vec<f64> = Vec::new();
    for k in 1..=p.max_iterations {
        let mesh = &b.mesh;
        match &mut system {
            Some(s) => s.update(mesh)?,
            None => system = Some(LaplaceSystem::new(mesh, p.weight, &b.chain)?),
        }
        let s = system.as_mut().ok_or(FemError::NonFinite("system"))?;
        let x: Vec<[f64; 2]> = b.chain.iter().map(|&i| mesh.nodes[i]).collect();
        let (phi_s, q) = chain_potential(beta, &x, b.j, b.delta_cut);
        let n_nodes = mesh.nodes.len();
        let mut load = vec![0.0; n_nodes];
        add_neumann_load(
            mesh,
            p.weight,
            BoundaryKind::Body,
            |_, nrm| -nrm[1],
            &mut load,
        );
        let mut dirichlet = vec![0.0; n_nodes];
        for (i, &node) in b.chain.iter().enumerate() {
            dirichlet[node] = phi_s[i];
        }
        let phi = s.solve(&load, &dirichlet)?;
        if phi.iter().any(|v| !v.is_finite()) {
            return Err(FemError::NonFinite("potential").into());
        }
        let phi_n = chain_normal_velocity(p.weight, mesh, &b.chain, &phi, &load)?;
        let j = b.j;
        let nrm = normals(&x[..=j]);
        // w_n on the surface; at J and its mid-side neighbour the consistent flux mixes the
        // surface's and the cut's: they take the value of the next node.
        let mut w: Vec<f64> = (0..=j)
            .map(|i| phi_n[i] - (x[i][0] * nrm[i][0] + x[i][1] * nrm[i][1]))
            .collect();
        w[j] = w[j - 2];
        w[j - 1] = w[j - 2];
        // The residual per quadratic surface edge, |∫ w_n ds| / ∫ q ds (Simpson on the edge's
        // three nodes): the Galerkin (weak) form of (N3)–(N4). Node by node the consistent
        // flux carries an odd–even oscillation where element sizes change (the junction of
        // the blocks, the cut's corner) that the weak form does not see.
        let edge_residual: Vec<f64> = (0..j / 2)
            .map(|e| {
                let (a, m, c) = (2 * e, 2 * e + 1, 2 * e + 2);
                let h = (x[a][0] - x[m][0]).hypot(x[a][1] - x[m][1])
                    + (x[m][0] - x[c][0]).hypot(x[m][1] - x[c][1]);
                let simpson = |f: &dyn Fn(usize) -> f64| h / 6.0 * (f(a) + 4.0 * f(m) + f(c));
                let wn = simpson(&|i| w[i]);
                let qq = simpson(&|i| q[i]);
                (wn / qq.max(1e-12)).abs()
            })
            .collect();
        // The edges within CUT_CORNER_THICKNESSES jet thicknesses of the cut's corner J (at
        // least the last one) are left out: there the thin-jet profile imposed on the cut
        // meets the surface, a local defect of the cut model, not of the surface.
        let near_cut = |e: usize| {
            let a = x[2 * e];
            e + 1 == j / 2
                || (a[0] - x[j][0]).hypot(a[1] - x[j][1]) < CUT_CORNER_THICKNESSES * b.delta_cut
        };
        residual = edge_residual
            .iter()
            .enumerate()
            .filter(|&(e, _)| !near_cut(e))
            .fold(0.0, |m: f64, (_, &r)| m.max(r));
        if !residual.is_finite() {
            return Err(FemError::NonFinite("free-surface residual").into());
        }
        if !progress(k) {
            return Err(IterationError::Cancelled);
        }
        // A stall: the residual has not halved over the last STALL_WINDOW steps (the
        // converging runs halve it within a few tens; the stalled ones sit at 1e-3–1e-2 for
        // hundreds of steps), so the caller can try another mesh or start sooner.
        history.push(residual);
        // A divergence (see DIVERGED): given up at once, not after the stall window.
        let best = history.iter().copied().fold(f64::INFINITY, f64::min);
        if k > FREEZE_AFTER && residual > DIVERGED * best {
            return Err(IterationError::NotConverged {
                iterations: k,
                residual,
            });
        }
        if residual > ANDERSON_RESTART * best_since_restart {
            anderson.reset();
            best_since_restart = residual;
        }
        best_since_restart = best_since_restart.min(residual);
        if k > STALL_WINDOW && residual >= p.epsilon {
            let before = history[..k - STALL_WINDOW]
                .iter()
                .fold(f64::INFINITY, |m, &r| m.min(r));
            if residual > 0.5 * before {
                return Err(IterationError::NotConverged {
                    iterations: k,
                    residual,
                });
            }
        }
        if residual < p.epsilon {
            // Through the cut (outward normal: the wall's direction e), Simpson per edge.
            let e = [beta.cos(), beta.sin()];
            let n = x.len();
            let g = |i: usize| (phi_n[i] - (x[i][0] * e[0] + x[i][1] * e[1])) * p.weight.at(x[i]);
            let mut cut_volume_flux = 0.0;
            for k in (j..n - 1).step_by(2) {
                let h = (x[k + 2][0] - x[k][0]).hypot(x[k + 2][1] - x[k][1]);
                cut_volume_flux += h / 6.0 * (g(k) + 4.0 * g(k + 1) + g(k + 2));
            }
            // ∇Φ at J: along the surface Φ_s = ξ·t + q (N5), across it ξ·n (N4).
            let (a, c) = (x[j - 1], x[j]);
            let l = (c[0] - a[0]).hypot(c[1] - a[1]).max(1e-300);
            let t = [(c[0] - a[0]) / l, (c[1] - a[1]) / l];
            let nn = [t[1], -t[0]];
            let phi_s = c[0] * t[0] + c[1] * t[1] + q[j];
            let phi_nj = c[0] * nn[0] + c[1] * nn[1];
            let jet_velocity = [phi_s * t[0] + phi_nj * nn[0], phi_s * t[1] + phi_nj * nn[1]];
            let surface_velocity: Vec<[f64; 2]> = (0..=j)
                .map(|i| {
                    let (nn, xi) = (nrm[i], x[i]);
                    let t = [-nn[1], nn[0]];
                    let along = xi[0] * t[0] + xi[1] * t[1] + q[i];
                    let across = xi[0] * nn[0] + xi[1] * nn[1];
                    [along * t[0] + across * nn[0], along * t[1] + across * nn[1]]
                })
                .collect();
            if surface_velocity.iter().flatten().any(|v| !v.is_finite()) {
                return Err(FemError::NonFinite("surface velocity").into());
            }
            let psi = s.solve(&load, &vec![0.0; n_nodes])?;
            if psi.iter().any(|v| !v.is_finite()) {
                return Err(FemError::NonFinite("unit-acceleration potential").into());
            }
            return Ok(NonlinearFlow {
                psi,
                surface: x[..=j].to_vec(),
                cut_volume_flux,
                jet_velocity,
                surface_velocity,
                jet_start: j - 2 * p.jet_density.n_along,
                mesh: b.mesh,
                phi,
                residual,
                iterations: k,
            });
        }
        // Streamline update: δn(s) = ω ∫_F^s w_n/q ds, no point moving by more than a third
        // of the jet's thinnest thickness in one step.
        // The integral of w_n/q along the surface edge by edge with the edges' own quadratic
        // interpolant (the weight the weak residual gives them): at the mid-side node
        // ∫₀^{h/2} = h(5f_a + 8f_m − f_c)/24, at the far corner Simpson h(f_a + 4f_m + f_c)/6.
        let mut dn = vec![0.0; j + 1];
        let f = |m: usize| w[m] / q[m].max(1e-12);
        for e in 0..j / 2 {
            let (a, m, c) = (2 * e, 2 * e + 1, 2 * e + 2);
            let h = (x[a][0] - x[m][0]).hypot(x[a][1] - x[m][1])
                + (x[m][0] - x[c][0]).hypot(x[m][1] - x[c][1]);
            dn[m] = dn[a] + h * (5.0 * f(a) + 8.0 * f(m) - f(c)) / 24.0;
            dn[c] = dn[a] + h * (f(a) + 4.0 * f(m) + f(c)) / 6.0;
        }
        let largest = dn.iter().fold(0.0_f64, |m, d| m.max(d.abs())) * p.relaxation;
        let limit = b.delta_min / 3.0;
        let scale = if largest > limit {
            limit / largest
        } else {
            1.0
        };
        let mut moved: Vec<[f64; 2]> = (0..=j)
            .map(|i| {
                let sc = scale * p.relaxation * dn[i];
                [x[i][0] + sc * nrm[i][0], x[i][1] + sc * nrm[i][1]]
            })
            .collect();
        // Continue past J along the jet so the cut station is inside the polyline.
        let (a, c) = (moved[j - 1], moved[j]);
        moved.push([2.0 * c[0] - a[0], 2.0 * c[1] - a[1]]);
        // The layout follows the surface for the first steps, then stays.
        let frozen = (k >= FREEZE_AFTER).then_some(&layout);
        let (nb, nl) = build(&moved, frozen)?;
        let same_layout = frozen.is_some() && nl.same(&layout) && nb.j == j;
        let plain: Vec<f64> = surface_state(&nb);
        let mut next = (nb, nl);
        if same_layout {
            // Anderson acceleration of the fixed point x = G(x) on the surface nodes' positions.
            let state: Vec<f64> = x[..=j].iter().flat_map(|p| [p[0], p[1]]).collect();
            if let Some(accelerated) = anderson.step(&state, &plain) {
                let mut pts: Vec<[f64; 2]> = accelerated.chunks(2).map(|c| [c[0], c[1]]).collect();
                let n = pts.len();
                let (a, c) = (pts[n - 2], pts[n - 1]);
                pts.push([2.0 * c[0] - a[0], 2.0 * c[1] - a[1]]);
                match build(&pts, Some(&next.1)) {
                    Ok(candidate) if candidate.1.same(&next.1) => next = candidate,
                    _ => anderson.reset(),
                }
            }
        } else {
            anderson.reset();
        }
        b = next.0;
        layout = next.1;
    }
    Err(IterationError::NotConverged {
        iterations: p.max_iterations,
        residual,
    })
}
