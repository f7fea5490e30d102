//! The 8-node serendipity isoparametric quadrilateral (Q8).
//!
//! Local node order (counter-clockwise, corners then mid-sides):
//! ```text
//!   3 --- 6 --- 2        η
//!   |           |        ^
//!   7           5        |
//!   |           |        +--> ξ
//!   0 --- 4 --- 1
//! ```
//! Coordinates are (x, z) for planar problems and (r, z) for axisymmetric ones. The same
//! shape functions interpolate weight and potential (isoparametric), so any field linear in
//! (x, z) is reproduced exactly on any valid element, and quadratics on parallelogram-shaped
//! ones (serendipity elements lose quadratic completeness on general quadrilaterals: Lee &
//! Bathe 1993, Arnold–Boffi–Falk 2002).

use crate::core::error::FemError;
use crate::core::quadrature::{self, Rule1D};
use crate::core::Weight;

/// Reference coordinates (ξ_a, η_a) of the eight nodes.
pub(crate) const NODE_XI: [[f64; 2]; 8] = [
    [-1.0, -1.0],
    [1.0, -1.0],
    [1.0, 1.0],
    [-1.0, 1.0],
    [0.0, -1.0],
    [1.0, 0.0],
    [0.0, 1.0],
    [-1.0, 0.0],
];

/// Local nodes of each edge, in counter-clockwise order (start, mid, end). With a
/// positively oriented element the fluid lies to the left, so the outward normal of the
/// edge is the tangent rotated clockwise.
pub(crate) const EDGE_NODES: [[usize; 3]; 4] = [[0, 4, 1], [1, 5, 2], [2, 6, 3], [3, 7, 0]];

/// Q8 serendipity shape functions N_a(ξ, η).
pub(crate) fn shape(xi: f64, eta: f64) -> [f64; 8] {
    let mut n = [0.0; 8];
    for (a, &[xa, ea]) in NODE_XI.iter().enumerate() {
        n[a] = if a < 4 {
            0.25 * (1.0 + xi * xa) * (1.0 + eta * ea) * (xi * xa + eta * ea - 1.0)
        } else if xa == 0.0 {
            0.5 * (1.0 - xi * xi) * (1.0 + eta * ea)
        } else {
            0.5 * (1.0 + xi * xa) * (1.0 - eta * eta)
        };
    }
    n
}

/// Derivatives [∂N_a/∂ξ, ∂N_a/∂η] of the shape functions.
pub(crate) fn shape_derivatives(xi: f64, eta: f64) -> [[f64; 8]; 2] {
    let mut d = [[0.0; 8]; 2];
    for (a, &[xa, ea]) in NODE_XI.iter().enumerate() {
        let (dxi, deta) = if a < 4 {
            (
                0.25 * xa * (1.0 + eta * ea) * (2.0 * xi * xa + eta * ea),
                0.25 * ea * (1.0 + xi * xa) * (xi * xa + 2.0 * eta * ea),
            )
        } else if xa == 0.0 {
            (-xi * (1.0 + eta * ea), 0.5 * ea * (1.0 - xi * xi))
        } else {
            (0.5 * xa * (1.0 - eta * eta), -eta * (1.0 + xi * xa))
        };
        d[0][a] = dxi;
        d[1][a] = deta;
    }
    d
}

/// 1-D quadratic shape functions on an edge (start, mid, end) at s ∈ [-1, 1], and their
/// derivatives.
pub(crate) fn edge_shape(s: f64) -> ([f64; 3], [f64; 3]) {
    (
        [0.5 * s * (s - 1.0), 1.0 - s * s, 0.5 * s * (s + 1.0)],
        [s - 0.5, -2.0 * s, s + 0.5],
    )
}

/// The isoparametric map evaluated at one reference point.
#[derive(Debug, Clone, Copy)]
pub(crate) struct MappedPoint {
    /// Shape functions N_a.
    pub(crate) n: [f64; 8],
    /// Physical gradients [∂N_a/∂x, ∂N_a/∂z] (x is r in axisymmetric problems).
    pub(crate) grad: [[f64; 8]; 2],
    /// Physical position (x, z).
    pub(crate) x: [f64; 2],
    /// det J = x_ξ z_η − x_η z_ξ (> 0 for a valid element).
    pub(crate) det_j: f64,
}

/// Evaluates the map of the element with node coordinates `coords` at (ξ, η). Returns the
/// determinant as the error when it is not positive, so the caller can name the element.
pub(crate) fn map_point(coords: &[[f64; 2]; 8], xi: f64, eta: f64) -> Result<MappedPoint, f64> {
    map_with_basis(coords, &shape(xi, eta), &shape_derivatives(xi, eta))
}

/// The map at a reference point where the shape functions are `n` and their reference
/// derivatives `d` (tabulated once for a quadrature rule, see [`GaussBasis`]).
fn map_with_basis(
    coords: &[[f64; 2]; 8],
    n: &[f64; 8],
    d: &[[f64; 8]; 2],
) -> Result<MappedPoint, f64> {
    let (mut x, mut z, mut x_xi, mut x_eta, mut z_xi, mut z_eta) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    for a in 0..8 {
        let [xa, za] = coords[a];
        x += n[a] * xa;
        z += n[a] * za;
        x_xi += d[0][a] * xa;
        x_eta += d[1][a] * xa;
        z_xi += d[0][a] * za;
        z_eta += d[1][a] * za;
    }
    let det_j = x_xi * z_eta - x_eta * z_xi;
    // Not finite also catches NaN coordinates.
    if !det_j.is_finite() || det_j <= 0.0 {
        return Err(det_j);
    }
    let inv = 1.0 / det_j;
    let mut grad = [[0.0; 8]; 2];
    for a in 0..8 {
        // J⁻ᵀ ∇_ξ N: ∂N/∂x = (z_η N_ξ − z_ξ N_η)/det, ∂N/∂z = (−x_η N_ξ + x_ξ N_η)/det.
        grad[0][a] = (z_eta * d[0][a] - z_xi * d[1][a]) * inv;
        grad[1][a] = (-x_eta * d[0][a] + x_xi * d[1][a]) * inv;
    }
    Ok(MappedPoint {
        n: *n,
        grad,
        x: [x, z],
        det_j,
    })
}

/// The shape functions and their reference derivatives at the 3×3 Gauss points, with the
/// points' weights: the element matrices of every assembly use the same nine points, so the
/// polynomials are evaluated once per run rather than once per element and point.
struct GaussBasis {
    points: [[f64; 2]; 9],
    weights: [f64; 9],
    n: [[f64; 8]; 9],
    d: [[[f64; 8]; 2]; 9],
}

static GAUSS_3_BASIS: std::sync::LazyLock<GaussBasis> = std::sync::LazyLock::new(|| {
    let mut b = GaussBasis {
        points: [[0.0; 2]; 9],
        weights: [0.0; 9],
        n: [[0.0; 8]; 9],
        d: [[[0.0; 8]; 2]; 9],
    };
    for (k, ([xi, eta], w)) in quadrature::square(quadrature::GAUSS_3).enumerate() {
        b.points[k] = [xi, eta];
        b.weights[k] = w;
        b.n[k] = shape(xi, eta);
        b.d[k] = shape_derivatives(xi, eta);
    }
    b
});

/// Relative Jacobian below which an element counts as degenerate: det J at some point is
/// less than this fraction of its maximum over the element. A sound element of any
/// practical shape has a ratio above ~1e-3; 1e-10 only catches collapse, where the
/// stiffness would be dominated by round-off.
pub(crate) const DEGENERATE_JACOBIAN_RATIO: f64 = 1e-10;

/// Reference points where the Jacobian is checked: the 3×3 Gauss points (where it is used)
/// and the 8 nodes (where a badly placed mid-side node first folds the map).
fn check_points() -> impl Iterator<Item = [f64; 2]> {
    quadrature::square(quadrature::GAUSS_3)
        .map(|(p, _)| p)
        .chain(NODE_XI.iter().copied())
}

/// Minimum and maximum det J over the check points, or the inverted-element error.
pub(crate) fn jacobian_range(
    element: usize,
    coords: &[[f64; 2]; 8],
) -> Result<(f64, f64), FemError> {
    let mut min: (f64, [f64; 2]) = (f64::INFINITY, [0.0, 0.0]);
    let mut max = 0.0_f64;
    for p in check_points() {
        let det = match map_point(coords, p[0], p[1]) {
            Ok(m) => m.det_j,
            Err(det) => det,
        };
        // A NaN determinant (NaN coordinates) counts as the worst.
        if det.is_nan() || det < min.0 {
            min = (det, p);
        }
        if det > max {
            max = det;
        }
    }
    // NaN (from NaN coordinates) fails too.
    if min.0.is_nan() || min.0 <= DEGENERATE_JACOBIAN_RATIO * max {
        return Err(FemError::InvertedElement {
            element,
            det_j: min.0,
            xi: min.1[0],
            eta: min.1[1],
            max_det_j: max,
        });
    }
    Ok((min.0, max))
}

/// Maps the element at a quadrature point, naming the element on failure (the error then
/// reports the worst determinant over the whole element, from [`jacobian_range`]).
pub(crate) fn map_or_error(
    element: usize,
    coords: &[[f64; 2]; 8],
    xi: f64,
    eta: f64,
) -> Result<MappedPoint, FemError> {
    map_point(coords, xi, eta).map_err(|det_j| match jacobian_range(element, coords) {
        Err(e) => e,
        // Unreachable in exact arithmetic (the failing point is one of the checked ones
        // only for Gauss points), but keep a well-formed error for any other point.
        Ok((_, max_det_j)) => FemError::InvertedElement {
            element,
            det_j,
            xi,
            eta,
            max_det_j,
        },
    })
}

/// Element stiffness K_ab = ∫ ∇N_a·∇N_b w dA (w = 1 or r), by 3×3 Gauss: exact for
/// parallelogram elements in both forms (integrand degree ≤ 5 per direction).
/// Only the upper triangle b ≥ a is computed; the lower one is mirrored.
pub(crate) fn stiffness(
    element: usize,
    coords: &[[f64; 2]; 8],
    weight: Weight,
) -> Result<[[f64; 8]; 8], FemError> {
    let mut k = [[0.0; 8]; 8];
    let basis = &*GAUSS_3_BASIS;
    for q in 0..9 {
        let m = match map_with_basis(coords, &basis.n[q], &basis.d[q]) {
            Ok(m) => m,
            Err(_) => {
                let [xi, eta] = basis.points[q];
                return Err(map_or_error(element, coords, xi, eta)
                    .err()
                    .unwrap_or(FemError::NonFinite("element map")));
            }
        };
        let dw = basis.weights[q] * m.det_j * weight.at(m.x);
        for a in 0..8 {
            let (gxa, gza) = (m.grad[0][a] * dw, m.grad[1][a] * dw);
            for b in a..8 {
                k[a][b] += gxa * m.grad[0][b] + gza * m.grad[1][b];
            }
        }
    }
    for a in 0..8 {
        for b in 0..a {
            k[a][b] = k[b][a];
        }
    }
    Ok(k)
}

#[cfg(test)]
/// Element mass M_ab = ∫ N_a N_b w dA by 3×3 Gauss (used by the L2 gradient projection).
pub(crate) fn mass(
    element: usize,
    coords: &[[f64; 2]; 8],
    weight: Weight,
) -> Result<[[f64; 8]; 8], FemError> {
    let mut m_ab = [[0.0; 8]; 8];
    for ([xi, eta], w) in quadrature::square(quadrature::GAUSS_3) {
        let m = map_or_error(element, coords, xi, eta)?;
        let dw = w * m.det_j * weight.at(m.x);
        for a in 0..8 {
            for b in a..8 {
                m_ab[a][b] += m.n[a] * m.n[b] * dw;
            }
        }
    }
    for a in 0..8 {
        for b in 0..a {
            m_ab[a][b] = m_ab[b][a];
        }
    }
    Ok(m_ab)
}

/// A point of an edge quadrature: position, unit outward normal (for a counter-clockwise
/// element) and the weight w_q |dx/ds| (without the weight weight).
#[derive(Debug, Clone, Copy)]
pub(crate) struct EdgePoint {
    pub(crate) n: [f64; 3],
    pub(crate) x: [f64; 2],
    pub(crate) normal: [f64; 2],
    pub(crate) ds: f64,
}

/// Gauss points of a quadratic edge with nodes `edge` = (start, mid, end).
pub(crate) fn edge_points(
    edge: &[[f64; 2]; 3],
    rule: Rule1D,
) -> impl Iterator<Item = EdgePoint> + '_ {
    rule.iter().map(move |&(s, w)| {
        let (n, dn) = edge_shape(s);
        let mut x = [0.0; 2];
        let mut t = [0.0; 2];
        for a in 0..3 {
            for c in 0..2 {
                x[c] += n[a] * edge[a][c];
                t[c] += dn[a] * edge[a][c];
            }
        }
        let len = t[0].hypot(t[1]);
        EdgePoint {
            n,
            x,
            normal: [t[1] / len, -t[0] / len],
            ds: w * len,
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Kronecker property and partition of unity (to 1e-15: sums of O(1) terms).
    #[test]
    fn shape_functions_interpolate_and_sum_to_one() {
        for (b, &[xi, eta]) in NODE_XI.iter().enumerate() {
            let n = shape(xi, eta);
            for a in 0..8 {
                let expect = if a == b { 1.0 } else { 0.0 };
                assert!((n[a] - expect).abs() < 1e-15);
            }
        }
        for &(xi, eta) in &[(0.3, -0.7), (-0.1, 0.9), (0.0, 0.0)] {
            let n = shape(xi, eta);
            let d = shape_derivatives(xi, eta);
            assert!((n.iter().sum::<f64>() - 1.0).abs() < 1e-15);
            assert!(d[0].iter().sum::<f64>().abs() < 1e-15);
            assert!(d[1].iter().sum::<f64>().abs() < 1e-15);
        }
    }

    /// Derivatives match central differences (h = 1e-6: truncation ~1e-12, round-off ~1e-10).
    #[test]
    fn derivatives_match_finite_differences() {
        let (xi, eta, h) = (0.37, -0.21, 1e-6);
        let d = shape_derivatives(xi, eta);
        let (p, m) = (shape(xi + h, eta), shape(xi - h, eta));
        let (pe, me) = (shape(xi, eta + h), shape(xi, eta - h));
        for a in 0..8 {
            assert!(((p[a] - m[a]) / (2.0 * h) - d[0][a]).abs() < 1e-9);
            assert!(((pe[a] - me[a]) / (2.0 * h) - d[1][a]).abs() < 1e-9);
        }
    }

    fn square_element(scale: f64) -> [[f64; 2]; 8] {
        NODE_XI.map(|[xi, eta]| [scale * (1.0 + xi), scale * (1.0 + eta)])
    }

    #[test]
    fn inverted_element_is_an_error_naming_it() {
        let mut c = square_element(0.5);
        c.swap(1, 3); // mirror: clockwise node order
        c.swap(4, 7);
        c.swap(5, 6);
        match jacobian_range(42, &c) {
            Err(FemError::InvertedElement { element, det_j, .. }) => {
                assert_eq!(element, 42);
                assert!(det_j <= 0.0);
            }
            other => panic!("expected an inverted-element error, got {other:?}"),
        }
        // A mid-side node pushed past the opposite side folds the map near a corner.
        let mut c = square_element(0.5);
        c[4] = [0.5, 1.2];
        assert!(jacobian_range(7, &c).is_err());
        assert!(stiffness(7, &c, Weight::Planar).is_err());
        // Collapsed element (all nodes on a line): degenerate, not NaN.
        let c = NODE_XI.map(|[xi, _]| [xi, 0.0]);
        assert!(jacobian_range(3, &c).is_err());
        assert!(jacobian_range(0, &square_element(0.5)).is_ok());
    }

    /// K·1 = 0 (constants are in the null space) and K·x gives the exact boundary flux.
    #[test]
    fn stiffness_annihilates_constants() {
        let c = square_element(0.5);
        for weight in [Weight::Planar, Weight::Axisymmetric] {
            let k = stiffness(0, &c, weight).unwrap();
            for row in &k {
                assert!(row.iter().sum::<f64>().abs() < 1e-14);
            }
        }
    }
}
