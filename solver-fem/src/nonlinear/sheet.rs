//! The sheet crossing the hand's edge in the self-similar entry (`fem`).
//!
//! In the similarity flow the surface at penetration ζ is ζ times the converged surface and
//! the water's velocity V(ζ) times ∇Φ, so the edge's station, L from the keel along the wall,
//! sits at σ = L/ζ of the similarity frame. As ζ grows from L/s_J (the cut at the edge) to
//! L/s₀ (the edge at the jet block's first station, where the spray root's turn begins) it
//! sweeps the jet from its cut back to its root. The crossing at ζ is [`crate::edge`]'s (S1)
//! on the similarity surface at σ (ζ = 1, V = 1), scaled:
//!   Q = V ζ^{1+a} Q̂,  u = V ∇Φ,  δ = ζ δ̂,  z = ζ η,
//! with V(ζ) and t(ζ) from the quasi-similar motion, integrated in time over [`STEPS`] equal
//! steps of ζ. The window and the figures are those of `fem-td`'s sheet (`src/mel/sheet.rs`),
//! which follows the same crossing in time. The same check of (S1) as there: over the window
//! the flux's volume against the volume left past the station (S2) plus what went out through
//! the cut (the motion's jet volume, interpolated as V_cut/ζ^{2+a}, which a constant speed
//! keeps constant).

use crate::edge::{station, Crossing, SheetFigures, SheetIntegral, Station, Wall};
use crate::motion::State;

use super::flow::NonlinearFlow;

/// Equal steps of ζ over the crossing.
const STEPS: usize = 400;

/// t, V and the cut jet's volume V_cut at penetration ζ, linear between the motion's states
/// (ordered by ζ; V_cut as V_cut/ζ^{2+a}, `a` the weight's exponent).
fn motion_at(states: &[State], zeta: f64, a: i32) -> Option<(f64, f64, f64)> {
    if states.len() < 2 {
        return None;
    }
    let k = states
        .partition_point(|s| s.zeta < zeta)
        .clamp(1, states.len() - 1);
    let (lo, hi) = (states[k - 1], states[k]);
    let f = if hi.zeta > lo.zeta {
        ((zeta - lo.zeta) / (hi.zeta - lo.zeta)).clamp(0.0, 1.0)
    } else {
        1.0
    };
    let lerp = |p: f64, q: f64| p + f * (q - p);
    let scaled = |s: &State| s.jet_volume / s.zeta.powi(2 + a).max(1e-300);
    Some((
        lerp(lo.t, hi.t),
        lerp(lo.v, hi.v),
        lerp(scaled(&lo), scaled(&hi)) * zeta.powi(2 + a),
    ))
}

/// The sheet of the converged similarity flow `flow` crossing the edge, `edge` from the keel
/// along the wall, over the quasi-similar motion `states` (up to its end, ζ_end = L cos β/ξ_c
/// with the root at the edge); None if the cut has not reached the edge by then.
pub(crate) fn edge_sheet(
    flow: &NonlinearFlow,
    wall: &Wall,
    states: &[State],
    edge: f64,
) -> Option<(SheetFigures, f64)> {
    let jet = flow.surface.get(flow.jet_start..)?;
    let (s0, _) = wall.coords(1.0, *jet.first()?);
    let (s_j, _) = wall.coords(1.0, *jet.last()?);
    let zeta_last = states.last()?.zeta;
    // Just inside the window, so that the ends are in the jet block; the window ends with the
    // hand's entry if the edge has not reached the jet block's first station by then (steep
    // noses, whose jet block starts near the root).
    if !(s0 > 0.0 && s_j > s0) {
        return None;
    }
    let zeta_a = edge / s_j * (1.0 + 1e-9);
    let zeta_b = (edge / s0 * (1.0 - 1e-9)).min(zeta_last);
    if zeta_a >= zeta_b || zeta_b.is_nan() {
        return None;
    }
    let mut integral = SheetIntegral::default();
    // (V_past + V_cut) at the window's first and last instants.
    let mut stored: Option<(f64, f64)> = None;
    for k in 0..=STEPS {
        let zeta = zeta_a + (zeta_b - zeta_a) * k as f64 / STEPS as f64;
        let (t, v, cut) = motion_at(states, zeta, wall.a)?;
        let sigma = edge / zeta;
        let Station::InJet(c) = station(
            wall,
            1.0,
            1.0,
            &flow.surface,
            &flow.surface_velocity,
            flow.jet_start,
            sigma,
        ) else {
            continue;
        };
        let now = Crossing {
            flux: v * zeta.powi(1 + wall.a) * c.flux,
            velocity: [v * c.velocity[0], v * c.velocity[1]],
            thickness: zeta * c.thickness,
            height: zeta * c.height,
            volume_past: zeta.powi(2 + wall.a) * c.volume_past,
        };
        integral.add(t, now);
        let total = now.volume_past + cut;
        stored = Some((stored.map_or(total, |s| s.0), total));
    }
    let figures = integral.figures()?;
    let (first, last) = stored?;
    let balance = (figures.volume - (last - first)) / figures.volume;
    balance.is_finite().then_some((figures, balance))
}
