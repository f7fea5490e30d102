//! Mesh regeneration from the free-surface polyline.
//!
//! The fluid mesh of every stage is the two-block mesh of the self-similar solver
//! ([`crate::nonlinear::blocks`]) built in the body-scaled frame ξ = x/ζ (keel at (0, −1))
//! with the layout kept from the start: the bulk's surface columns stay on fixed rays from the
//! keel, the jet block's stations at fixed s/ζ along the wall. The free-surface markers move
//! on those lines (see [`super::march`]), so the builder finds them where they are; its
//! surface nodes are then set exactly to the markers and only the interior nodes come from
//! the builder. Same layout, same topology: the sparsity pattern and the symbolic Cholesky
//! are reused from stage to stage.

use crate::core::mesh::Mesh;
use crate::nonlinear::blocks::{blocks, Domain, Frozen};

use super::MelError;

/// One stage's mesh, in physical coordinates.
#[derive(Debug, Clone)]
pub(crate) struct StageMesh {
    pub(crate) mesh: Mesh,
    /// Dirichlet chain: far end F along the surface to the jet's end J (index `j`), then
    /// across the cut to the wall.
    pub(crate) chain: Vec<usize>,
    pub(crate) j: usize,
    /// Index in `chain` of the jet block's first surface node P₀ (on the station s₀); from
    /// it on the markers move on stations, before it on rays from the keel.
    pub(crate) jet_start: usize,
}

/// The kept layout and the fixed data of the blocks.
#[derive(Debug, Clone)]
pub(crate) struct Remesher {
    pub(crate) domain: Domain,
    layout: Frozen,
    n_jet_surface: usize,
    chain_len: usize,
}

/// The polyline the builder reads: the markers (scaled) continued past J along the jet so
/// that the cut station is inside it.
fn builder_polyline(markers: &[[f64; 2]], zeta: f64) -> Vec<[f64; 2]> {
    let mut pts: Vec<[f64; 2]> = markers.iter().map(|x| [x[0] / zeta, x[1] / zeta]).collect();
    let n = pts.len();
    if n >= 2 {
        let (a, c) = (pts[n - 2], pts[n - 1]);
        pts.push([2.0 * c[0] - a[0], 2.0 * c[1] - a[1]]);
    }
    pts
}

/// The same kept layout up to round-off (the interface station is recomputed from the
/// surface; the first column follows the interface's top).
fn same_layout(a: &Frozen, b: &Frozen) -> bool {
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-9 * y.abs().max(1.0);
    close(a.s0, b.s0)
        && a.near_eps.len() == b.near_eps.len()
        && a.near_eps[1..]
            .iter()
            .zip(&b.near_eps[1..])
            .all(|(x, y)| close(*x, *y))
}

impl Remesher {
    /// A fresh layout for the scaled surface polyline `pts` (F toward the jet's end, past the
    /// cut); the stage mesh comes back in scaled coordinates (ζ = 1).
    pub(crate) fn fresh(pts: &[[f64; 2]], domain: Domain) -> Result<(Self, StageMesh), MelError> {
        let (b, layout) = blocks(pts, &domain, None).ok_or(MelError::Layout(
            "the start-up surface is not star-shaped from the keel",
        ))?;
        let n_jet_surface = 2 * domain.jet.n_along;
        let remesher = Remesher {
            domain,
            layout,
            n_jet_surface,
            chain_len: b.chain.len(),
        };
        let stage = StageMesh {
            jet_start: b.j - n_jet_surface,
            mesh: b.mesh,
            chain: b.chain,
            j: b.j,
        };
        Ok((remesher, stage))
    }

    /// Index of the jet block's first surface marker P₀ among `n_markers` markers (F to J),
    /// the `jet_start` of every stage mesh of this layout.
    pub(crate) fn jet_start(&self, n_markers: usize) -> usize {
        n_markers.saturating_sub(1 + self.n_jet_surface)
    }

    /// The mesh for the physical markers `markers` (F to J) at penetration ζ, with the kept
    /// layout, the surface nodes set to the markers, scaled to physical coordinates.
    pub(crate) fn build(&self, markers: &[[f64; 2]], zeta: f64) -> Result<StageMesh, MelError> {
        if !(zeta.is_finite() && zeta > 0.0) || markers.iter().flatten().any(|v| !v.is_finite()) {
            return Err(MelError::NonFinite("free-surface markers"));
        }
        let pts = builder_polyline(markers, zeta);
        let (b, layout) = blocks(&pts, &self.domain, Some(&self.layout)).ok_or(
            MelError::Layout("the free surface is no longer star-shaped from the keel"),
        )?;
        if !same_layout(&layout, &self.layout)
            || b.chain.len() != self.chain_len
            || b.j + 1 != markers.len()
        {
            return Err(MelError::Layout(
                "the kept mesh layout no longer fits the free surface",
            ));
        }
        let mut mesh = b.mesh;
        for node in mesh.nodes.iter_mut() {
            node[0] *= zeta;
            node[1] *= zeta;
        }
        let jet_start = b.j - self.n_jet_surface;
        for (i, &node) in b.chain[..=b.j].iter().enumerate() {
            mesh.nodes[node] = markers[i];
        }
        Ok(StageMesh {
            jet_start,
            mesh,
            chain: b.chain,
            j: b.j,
        })
    }
}
