//! The two-block mesh of the nonlinear similarity domain: a polar grid round the keel for
//! the bulk, and a block aligned with the wall for the thin jet.
//!
//! The surface is carried as one polyline from the far end F over the turn (its point
//! nearest the keel T) along the jet to the cut. Past the turn, where the surface has turned
//! to 45° from the wall, at the wall station s₀, it becomes a graph d(s) over the wall
//! (thickness d at the distance s from T along the wall): there the jet block starts, with
//! nodes W(s) + f d(s) n_f (W(s) = T + s e on the wall, n_f the wall's normal into the
//! water, 0 ≤ f ≤ 1), up to the cut s = r_cut, perpendicular to the wall. The bulk is the
//! polar grid of [`super::mesh`]: its first columns end on the interface s = s₀, 0 ≤ f ≤ 1,
//! the next ones on the surface from the interface's top P₀ back over the turn (spaced along
//! the surface, densest at the turn), the rest on the outer surface and the far arc. Seen
//! from T, the bulk's surface (F to P₀) is star-shaped: the rays meet it at finite angles,
//! never along the thin jet.

use crate::core::mesh::{BoundaryKind, LogicalSide, Mesh};

use super::mesh::{eps_of, keel_grid, JetLayout, KeelDensity};

/// The mesh of one surface shape and where its boundary nodes are.
#[derive(Debug, Clone)]
pub(crate) struct Blocks {
    pub(crate) mesh: Mesh,
    /// The Dirichlet chain from F along the surface to the jet's end J, then across the cut
    /// to the wall: node ids, in order.
    pub(crate) chain: Vec<usize>,
    /// Index of J in `chain` (the surface is chain[..=j], the cut chain[j..]).
    pub(crate) j: usize,
    /// Jet thickness at the cut, and the thinnest along the jet block.
    pub(crate) delta_cut: f64,
    pub(crate) delta_min: f64,
}

/// Densities of the jet block: elements across and along.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct JetDensity {
    pub(crate) n_across: usize,
    pub(crate) n_along: usize,
}

fn rad(x: [f64; 2]) -> f64 {
    x[0].hypot(x[1] + 1.0)
}

/// Wall coordinates (s, d) of x in units of Vt (the keel T at (0, −1)): distance along the
/// wall from T and from the wall.
fn wall_coords(beta: f64, x: [f64; 2]) -> (f64, f64) {
    crate::edge::wall_coords(beta, 1.0, x)
}

fn from_wall(beta: f64, s: f64, d: f64) -> [f64; 2] {
    let (sb, cb) = beta.sin_cos();
    [s * cb + d * sb, -1.0 + s * sb - d * cb]
}

/// Thickness d(s) of the jet part `jet` (points ordered outward along the wall), linear
/// between points and continued past the last.
fn thickness_at(jet: &[(f64, f64)], s: f64) -> f64 {
    let n = jet.len();
    let k = jet.partition_point(|&(sk, _)| sk < s).clamp(1, n - 1);
    let (a, b) = (jet[k - 1], jet[k]);
    let t = if (b.0 - a.0).abs() > 1e-300 {
        (s - a.0) / (b.0 - a.0)
    } else {
        1.0
    };
    (a.1 + t * (b.1 - a.1)).max(1e-9)
}

/// Point at arc length σ along `q` with cumulative lengths `acc`.
fn along(q: &[[f64; 2]], acc: &[f64], sigma: f64) -> [f64; 2] {
    let k = acc.partition_point(|&a| a < sigma).clamp(1, q.len() - 1);
    let h = (acc[k] - acc[k - 1]).max(1e-300);
    let t = ((sigma - acc[k - 1]) / h).clamp(0.0, 1.0);
    [
        q[k - 1][0] + t * (q[k][0] - q[k - 1][0]),
        q[k - 1][1] + t * (q[k][1] - q[k - 1][1]),
    ]
}

/// A layout kept fixed once the surface has settled: the interface station and the angles
/// of the bulk's surface columns, so that surface nodes then move only across the surface
/// (re-spacing them along it at every step would keep shifting the discrete surface).
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Frozen {
    pub(crate) s0: f64,
    pub(crate) near_eps: Vec<f64>,
}

impl Frozen {
    /// The same kept layout (the first column follows the interface's top and may differ).
    pub(crate) fn same(&self, other: &Frozen) -> bool {
        self.s0 == other.s0 && self.near_eps.get(1..) == other.near_eps.get(1..)
    }
}

/// Where the polyline `pts` (from index `from` on) crosses the wall station s = s₀.
fn station_crossing(
    beta: f64,
    pts: &[[f64; 2]],
    from: usize,
    s0: f64,
) -> Option<(usize, [f64; 2])> {
    for k in from..pts.len() - 1 {
        let (sa, _) = wall_coords(beta, pts[k]);
        let (sb, _) = wall_coords(beta, pts[k + 1]);
        if (sa - s0) * (sb - s0) <= 0.0 && sa != sb {
            let t = (s0 - sa) / (sb - sa);
            let (a, b) = (pts[k], pts[k + 1]);
            return Some((k, [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]));
        }
    }
    None
}

/// The fixed data of the two blocks: deadrise, the Generalized Wagner spray root's distance
/// |ST| from the keel, the cut and far radii (units of Vt) and the densities.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Domain {
    pub(crate) beta: f64,
    pub(crate) r_s: f64,
    pub(crate) r_cut: f64,
    pub(crate) r_far: f64,
    pub(crate) density: KeelDensity,
    pub(crate) jet: JetDensity,
}

/// Builds the two blocks for the surface polyline `pts` (F toward the jet's end), with the
/// kept layout `frozen` when it still fits the surface, else with a fresh one.
pub(crate) fn blocks(
    pts: &[[f64; 2]],
    domain: &Domain,
    frozen: Option<&Frozen>,
) -> Option<(Blocks, Frozen)> {
    frozen
        .and_then(|f| layout_blocks(pts, domain, Some(f)))
        .or_else(|| layout_blocks(pts, domain, None))
}

fn layout_blocks(
    pts: &[[f64; 2]],
    domain: &Domain,
    frozen: Option<&Frozen>,
) -> Option<(Blocks, Frozen)> {
    let Domain {
        beta,
        r_s,
        r_cut,
        r_far,
        density: d,
        jet: jd,
    } = *domain;
    let n = pts.len();
    let turn = (0..n).min_by(|&a, &b| rad(pts[a]).total_cmp(&rad(pts[b])))?;
    // P₀: the first point past the turn where the surface's direction is within 45° of the
    // wall's (interpolated on the segment where the angle crosses 45°).
    let (sb, cb) = beta.sin_cos();
    let e = [cb, sb];
    let mut p0 = None;
    for k in turn..n - 1 {
        let (a, b) = (pts[k], pts[k + 1]);
        let t = [b[0] - a[0], b[1] - a[1]];
        let l = t[0].hypot(t[1]);
        if l == 0.0 {
            continue;
        }
        let cos_a = (t[0] * e[0] + t[1] * e[1]) / l;
        if cos_a >= std::f64::consts::FRAC_1_SQRT_2 {
            p0 = Some((k, b));
            break;
        }
    }
    let (k0, p0) = match frozen {
        Some(f) => station_crossing(beta, pts, turn, f.s0)?,
        None => p0?,
    };
    let (s0, d0) = wall_coords(beta, p0);
    // A kept layout keeps its station exactly (the crossing's round trip through wall
    // coordinates would move it by an ulp and make the layout look new).
    let s0 = frozen.map_or(s0, |f| f.s0);
    if !(s0 < 0.98 * r_cut && d0 > 0.0) {
        return None;
    }
    // Jet part in wall coordinates, from P₀ outward.
    let mut jet: Vec<(f64, f64)> = vec![(s0, d0)];
    for &x in &pts[k0 + 1..] {
        let (s, dd) = wall_coords(beta, x);
        if s > jet[jet.len() - 1].0 {
            jet.push((s, dd));
        }
    }
    if jet.len() < 2 {
        jet.push((r_cut * 1.1, d0));
    }
    let m = 2 * jd.n_along;
    let stations: Vec<f64> = (0..=m)
        .map(|k| s0 + (r_cut - s0) * k as f64 / m as f64)
        .collect();
    let thick: Vec<f64> = stations
        .iter()
        .enumerate()
        .map(|(k, &s)| if k == 0 { d0 } else { thickness_at(&jet, s) })
        .collect();
    let na = 2 * jd.n_across;

    // Bulk layout: interface columns (f = k/na at s₀), then the surface from P₀ back toward F
    // spaced along it up to the angle ε_a, densest at the turn.
    let mut eps: Vec<f64> = (0..=na)
        .map(|k| eps_of(beta, from_wall(beta, s0, d0 * k as f64 / na as f64)))
        .collect();
    let mut radii: Vec<Option<f64>> = Vec::new();
    let eps_a = 0.5 * beta.min(0.6);
    let mut q = vec![p0];
    let mut k = k0;
    loop {
        let x = pts[k];
        if eps_of(beta, x) >= eps_a {
            let prev = q[q.len() - 1];
            let (e0, e1) = (eps_of(beta, prev), eps_of(beta, x));
            let t = ((eps_a - e0) / (e1 - e0)).clamp(0.0, 1.0);
            q.push([
                prev[0] + t * (x[0] - prev[0]),
                prev[1] + t * (x[1] - prev[1]),
            ]);
            break;
        }
        q.push(x);
        if k == 0 {
            break;
        }
        k -= 1;
    }
    let mut acc = vec![0.0];
    for w in q.windows(2) {
        acc.push(acc[acc.len() - 1] + (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]));
    }
    let total = acc[acc.len() - 1];
    let kt = (0..q.len()).min_by(|&a, &b| rad(q[a]).total_cmp(&rad(q[b])))?;
    let (sigma_turn, width) = (acc[kt], 3.0 * d0.max(1e-6));
    let weight = |s: f64| 1.0 + 4.0 * (-((s - sigma_turn) / width).powi(2)).exp();
    let n_fine = 2000;
    let mut cum = vec![0.0; n_fine + 1];
    for i in 1..=n_fine {
        let (a, b) = (
            total * (i - 1) as f64 / n_fine as f64,
            total * i as f64 / n_fine as f64,
        );
        cum[i] = cum[i - 1] + 0.5 * (weight(a) + weight(b)) * (b - a);
    }
    let nn = 2 * d.n_near;
    let mut last = eps[na];
    if let Some(f) = frozen {
        // The interface's top has moved past the kept columns: lay them out afresh.
        if f.near_eps.get(1).is_none_or(|&e1| e1 <= 1.02 * last) {
            return None;
        }
        let main: Vec<[f64; 2]> = pts[..=k0].iter().copied().chain([p0]).collect();
        // The first (mid-side) column stays half-way between the interface's top and the
        // first kept corner column, which moves with the surface.
        let mut kept = f.near_eps.clone();
        kept[0] = 0.5 * (last + kept[1]);
        for &ek in &kept {
            let dir = [(beta - ek).cos(), (beta - ek).sin()];
            let hit = ray_hit(dir, &main, 0.3 * r_s);
            if ek <= last || hit.is_none() {
                // The kept columns no longer fit the surface.
                return None;
            }
            last = ek;
            eps.push(ek);
            radii.push(hit);
        }
    }
    for kk in 1..=nn {
        if frozen.is_some() {
            break;
        }
        let target = cum[n_fine] * kk as f64 / nn as f64;
        let i = cum.partition_point(|&c| c < target).clamp(1, n_fine);
        let t = ((target - cum[i - 1]) / (cum[i] - cum[i - 1]).max(1e-300)).clamp(0.0, 1.0);
        let x = along(&q, &acc, total * ((i - 1) as f64 + t) / n_fine as f64);
        let ek = eps_of(beta, x);
        if ek <= last {
            // The surface seen from the keel folds back: not star-shaped.
            return None;
        }
        last = ek;
        eps.push(ek);
        radii.push(Some(rad(x)));
    }
    if frozen.is_none() {
        // Mid-side columns half-way in angle between their corners (a Q8 edge's mid-node
        // off its middle folds the thin elements near the keel); they end where their rays
        // cross the surface.
        let main: Vec<[f64; 2]> = pts[..=k0].iter().copied().chain([p0]).collect();
        for kk in (1..=nn).step_by(2) {
            let i = na + kk;
            let ek = 0.5 * (eps[i - 1] + eps[i + 1]);
            eps[i] = ek;
            let dir = [(beta - ek).cos(), (beta - ek).sin()];
            radii[kk - 1] = Some(ray_hit(dir, &main, 0.3 * r_s)?);
        }
    }
    let layout = JetLayout {
        eps: eps.clone(),
        radii: radii.clone(),
    };
    let grid = keel_grid(beta, r_s, &layout, r_far, r_cut, d);
    let r_min = 0.5 * grid.inner[grid.inner.len() - 1];
    let main: Vec<[f64; 2]> = pts[..=k0].iter().copied().chain([p0]).collect();
    let mut ends: Vec<f64> = (0..grid.theta.len())
        .map(|i| {
            if i <= na {
                rad(from_wall(beta, s0, d0 * i as f64 / na as f64))
            } else if let Some(r) = radii.get(i - na - 1).copied().flatten() {
                r
            } else if i < grid.surface_end {
                ray_hit(grid.direction(i), &main, r_min).unwrap_or(r_far)
            } else {
                r_far
            }
        })
        .collect();
    ends[grid.surface_end] = r_far;
    let bulk = grid.mesh(&ends);
    // Jet block: logical i across (f), j along (s), counter-clockwise (n_f × e = +1).
    let jet_mesh = Mesh::structured(
        jd.n_across,
        jd.n_along,
        |i, j| {
            let dj = if j % 2 == 0 {
                thick[j]
            } else {
                0.5 * (thick[j - 1] + thick[j + 1])
            };
            from_wall(beta, stations[j], dj * i as f64 / na as f64)
        },
        |side, _| match side {
            LogicalSide::Left => BoundaryKind::Body,
            LogicalSide::Right | LogicalSide::Top => BoundaryKind::FreeSurface,
            // The interface with the bulk: dropped when the blocks are joined.
            LogicalSide::Bottom => BoundaryKind::PoolSide,
        },
    );
    let top = grid.top_nodes();
    let interface: Vec<usize> = top[..=na].to_vec();
    let (mesh, map) = join(bulk, jet_mesh, &interface);
    // The chain: bulk surface F → P₀, jet surface to J, cut to the wall.
    let ni = na + 1;
    let jet_id = |i: usize, j: usize| -> usize {
        let before = j.div_ceil(2) * ni + (j / 2) * (jd.n_across + 1);
        let within = if j.is_multiple_of(2) { i } else { i / 2 };
        map[before + within]
    };
    let mut chain: Vec<usize> = (na..=grid.surface_end).rev().map(|i| top[i]).collect();
    for jj in 1..=m {
        chain.push(jet_id(na, jj));
    }
    let j = chain.len() - 1;
    for ii in (0..na).rev() {
        chain.push(jet_id(ii, m));
    }
    let layout = Frozen {
        s0,
        near_eps: eps[na + 1..].to_vec(),
    };
    Some((
        Blocks {
            mesh,
            chain,
            j,
            delta_cut: thick[m],
            delta_min: thick.iter().copied().fold(f64::INFINITY, f64::min),
        },
        layout,
    ))
}

/// Joins the jet block to the bulk: the jet's first row (its nodes 0..interface.len(), in
/// Mesh::structured's numbering) is the bulk's `interface`; boundary edges lying on the
/// interface are dropped. Returns the joined mesh and the jet's node map.
fn join(bulk: Mesh, jet: Mesh, interface: &[usize]) -> (Mesh, Vec<usize>) {
    let offset = bulk.nodes.len() - interface.len();
    let map: Vec<usize> = (0..jet.nodes.len())
        .map(|k| {
            if k < interface.len() {
                interface[k]
            } else {
                k + offset
            }
        })
        .collect();
    let mut mesh = bulk;
    mesh.nodes.extend_from_slice(&jet.nodes[interface.len()..]);
    let base = mesh.elements.len();
    mesh.elements
        .extend(jet.elements.iter().map(|c| c.map(|n| map[n])));
    let on_interface = |nodes: &[usize; 3]| nodes.iter().all(|n| interface.contains(n));
    for (kind, edges) in jet.boundary.iter().enumerate() {
        for e in edges {
            let nodes = e.nodes.map(|n| map[n]);
            if !on_interface(&nodes) {
                mesh.boundary[kind].push(crate::core::mesh::BoundaryEdge {
                    nodes,
                    element: e.element + base,
                });
            }
        }
    }
    for edges in mesh.boundary.iter_mut() {
        edges.retain(|e| !on_interface(&e.nodes));
    }
    (mesh, map)
}

/// The first intersection (largest fraction of safety: the smallest radius beyond r_min) of
/// the ray from T in direction e with the polyline `pts`, extended past its ends.
fn ray_hit(e: [f64; 2], pts: &[[f64; 2]], r_min: f64) -> Option<f64> {
    let mut best: Option<f64> = None;
    let n = pts.len();
    for k in 0..n - 1 {
        let (a, b) = (pts[k], pts[k + 1]);
        // T + r e = a + s (b − a), T = (0, −1).
        let (ax, ay) = (a[0], a[1] + 1.0);
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let det = e[0] * (-dy) - e[1] * (-dx);
        if det.abs() < 1e-300 {
            continue;
        }
        let r = (ax * (-dy) - ay * (-dx)) / det;
        let s = (e[0] * ay - e[1] * ax) / det;
        // Inclusive to round-off, so a ray through a vertex is not missed.
        let lo = if k == 0 { -1e3 } else { -1e-9 };
        let hi = if k == n - 2 { 1e3 } else { 1.0 + 1e-9 };
        if s >= lo && s <= hi && r > r_min && best.is_none_or(|b| r < b) {
            best = Some(r);
        }
    }
    best
}
