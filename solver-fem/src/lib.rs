//! splashlab's finite-element water-entry solver.
//!
//! - `core` — the FEM core: Q8 serendipity elements, Gauss rules, meshes with
//!   tagged boundaries, assembly with a reusable sparsity pattern, sparse Cholesky with a
//!   reusable symbolic analysis, for the planar and axisymmetric Laplace problems of
//!   physics.md §2–3. It has its own Galerkin weight (`core::Weight`) and knows nothing of
//!   splashlab's scenario types.
//! - `wedge` — the boundary between the two: splashlab's `Geometry` as the core's weight,
//!   and Wagner's closed forms for a wedge or cone.
//! - `similarity` — the self-similar Generalized Wagner water entry on the core, public as
//!   [`FemSolver`] (solver name `fem-gwm`).
//! - `nonlinear` — the fully nonlinear self-similar entry (the free surface's shape
//!   iterated), public as [`FemNlSolver`] (solver name `fem`, splashlab's default; planar
//!   10°–81° and cone 15°–80°, the Generalized Wagner solution elsewhere).
//! - `motion` — the quasi-similar body motion shared by the self-similar models.
//! - [`bench`] — the unit-square Laplace benchmark (`splashlab bench`).
//!
//! - `mel` — the time-domain entry (mixed Eulerian–Lagrangian free surface marched in time,
//!   started from the nonlinear similarity solution), public as [`FemTdSolver`] (solver
//!   name `fem-td`; symmetric entries up to the hand's edge, no flow separation yet).

// Element-level numerics index several arrays by the local node numbers a, b (K_ab, N_a,
// ∂N_a/∂x): index loops read like the formulas they implement.
#![allow(clippy::needless_range_loop)]

pub mod bench;
pub(crate) mod core;
pub(crate) mod edge;
pub(crate) mod mel;
pub(crate) mod motion;
mod nonlinear;
mod similarity;
pub(crate) mod wedge;

pub use crate::core::FemError;
pub use mel::FemTdSolver;
pub use nonlinear::{nonlinear_range_deg, FemNlSolver};
pub use similarity::FemSolver;
