//! The water that crosses the hand's edge during the hand entry: the sheet a judge sees first.
//!
//! The jet runs along the wall faster than the spray root, so its cut end (at r_cut ≈ 1.05–1.6
//! times the root's distance from the keel) passes the hand's edge, one wall length L from the
//! keel, before the root does. The mesh continues the wall's line past the edge (flow
//! separation is not modelled), but the jet there is thin and nearly free of pressure: the
//! wall's share of the force past the edge (S3) says how nearly. So what crosses the edge's
//! station is, to that share, what leaves the hand as a free sheet. At each recorded state, on
//! the station s = L (s the distance from the keel along the wall; the station is the line
//! perpendicular to the wall there), between the two jet markers either side of it (linear):
//!   δ_e the jet's thickness (the surface's distance d from the wall), z_e the surface's height,
//!   u_e the water's velocity at the surface (earth frame), and the volume flux relative to the
//!   body, uniform across a thin jet,
//!     Q_e = mult (u_e − U)·e ∫₀^δ_e w dd,                                              (S1)
//! U = (0, −V) the body's velocity, e the wall's direction, w = 1 (planar) or the radius
//! r = s cos β + d sin β (cone), so ∫₀^δ w dd = δ s cos β + δ² sin β / 2; mult counts both
//! sides (planar) or the turn (cone), as for every volume of the report.
//! The sheet's figures are flux-weighted means over the crossing (speed |u_e|, elevation
//! angle atan2(u_z, u_r), thickness δ_e, and the ballistic apex z_e + max(u_z, 0)²/(2g) of
//! the water crossing: no air drag, no break-up, g = 9.81 m/s² also when gravity is off for
//! the entry, so an upper bound, like the cut jet's apex; also its largest value), and its
//! volume ∫Q_e dt. They are taken while the station lies in the jet block (where the surface
//! is a graph over the wall): once the edge is at the block's first station the spray root's
//! thick turn is at the edge, and what crosses there is no longer a thin sheet. So the
//! crossing runs from the cut's passing the edge to the edge's reaching the jet block, both
//! reported (`sheet_start_time_s`, `sheet_end_time_s`): the volume depends on that window
//! (coarse → default at 30°: +3.7 %), the means much less (speed −0.01 %, thickness +0.2 %).
//!
//! The check of (S1): the volume past the edge's station, between the wall and the jet's
//! surface up to the cut,
//!   V_past = mult ∫_L^{s_J} ∫₀^δ(s) w dd ds                                            (S2)
//! (trapezoid over the markers' stations), and the volume out through the cut V_cut (the
//! march's own integral of the cut's flux) balance the flux over the crossing:
//! ∫Q_e dt = ΔV_past + ΔV_cut (`sheet_volume_balance_rel`, relative to ∫Q_e dt).
//! The wall's share past the edge:
//!   F_past / F = ∫_{s>L} p w ds / ∫ p w ds    (the wall's pressure samples, trapezoid)   (S3)

use splashlab_api::GRAVITY_M_S2;

use super::march::{Evaluation, State};
use super::potential::FlowConstants;

/// Wall coordinates (s, d) of x at penetration ζ: along the wall from the keel (0, −ζ), and
/// from the wall into the water.
fn wall_coords(c: &FlowConstants, zeta: f64, x: [f64; 2]) -> (f64, f64) {
    let (e, nf) = c.wall_axes();
    let rel = [x[0], x[1] + zeta];
    (
        rel[0] * e[0] + rel[1] * e[1],
        rel[0] * nf[0] + rel[1] * nf[1],
    )
}

/// ∫₀^d w dd′ across the station s (w = 1 planar, the radius for the cone).
fn across(c: &FlowConstants, s: f64, d: f64) -> f64 {
    if c.a == 0 {
        d
    } else {
        let (sb, cb) = c.beta.sin_cos();
        d * s * cb + 0.5 * d * d * sb
    }
}

/// The water crossing the edge's station at one state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Crossing {
    /// Q_e of (S1).
    pub(crate) flux: f64,
    /// |u_e| and its elevation above the horizontal (outward), rad.
    pub(crate) speed: f64,
    pub(crate) angle: f64,
    /// δ_e and the ballistic apex z_e + max(u_z, 0)²/(2g).
    pub(crate) thickness: f64,
    pub(crate) apex: f64,
    /// V_past of (S2).
    pub(crate) volume_past: f64,
}

/// Where the edge's station is against the jet block at one state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Station {
    /// Past the cut: the jet has not reached the edge.
    BeyondCut,
    /// In the jet block.
    InJet(Crossing),
    /// Before the jet block's first station: the spray root's turn is at the edge.
    AtRoot,
}

/// The edge's station `edge` (distance from the keel along the wall) against state `s`, with
/// the surface velocity `u` at the markers and the jet block from marker `jet_start` on.
pub(crate) fn station(
    c: &FlowConstants,
    s: &State,
    u: &[[f64; 2]],
    jet_start: usize,
    edge: f64,
) -> Station {
    let n = s.x.len().min(u.len());
    if jet_start + 1 >= n {
        return Station::AtRoot;
    }
    let w: Vec<(f64, f64)> = (jet_start..n)
        .map(|i| wall_coords(c, s.zeta, s.x[i]))
        .collect();
    if edge >= w[w.len() - 1].0 {
        return Station::BeyondCut;
    }
    if edge < w[0].0 {
        return Station::AtRoot;
    }
    let k = w
        .partition_point(|&(si, _)| si <= edge)
        .clamp(1, w.len() - 1);
    let (a, b) = (w[k - 1], w[k]);
    let t = if b.0 > a.0 {
        (edge - a.0) / (b.0 - a.0)
    } else {
        0.0
    };
    let lerp = |p: f64, q: f64| p + t * (q - p);
    let (i0, i1) = (jet_start + k - 1, jet_start + k);
    let thickness = lerp(a.1, b.1);
    let ue = [lerp(u[i0][0], u[i1][0]), lerp(u[i0][1], u[i1][1])];
    let z_e = lerp(s.x[i0][1], s.x[i1][1]);
    let (e, _) = c.wall_axes();
    let relative_along = ue[0] * e[0] + (ue[1] + s.v) * e[1];
    let flux = c.mult * relative_along * across(c, edge, thickness);
    // (S2): from the edge to the next station, then station to station up to the cut.
    let mut volume_past = 0.0;
    let mut prev = (edge, across(c, edge, thickness));
    for &(si, di) in &w[k..] {
        let now = (si, across(c, si, di));
        volume_past += 0.5 * (now.0 - prev.0) * (now.1 + prev.1);
        prev = now;
    }
    Station::InJet(Crossing {
        flux,
        speed: ue[0].hypot(ue[1]),
        angle: ue[1].atan2(ue[0]),
        thickness,
        apex: z_e + ue[1].max(0.0).powi(2) / (2.0 * GRAVITY_M_S2),
        volume_past: c.mult * volume_past,
    })
}

/// (S3): the wall's share of the force past the edge's station `edge`, from the wall's pressure
/// samples of `e` (the body's acceleration V̇ included).
pub(crate) fn wall_share_past(c: &FlowConstants, s: &State, e: &Evaluation, edge: f64) -> f64 {
    let v_dot = e.rates.v_dot;
    let mut pts: Vec<(f64, f64)> = e
        .loads
        .samples
        .iter()
        .map(|w| {
            let (sw, _) = wall_coords(c, s.zeta, w.x);
            (sw, (w.p0 + w.p_per_v_dot * v_dot) * c.weight.at(w.x))
        })
        .collect();
    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
    let (mut total, mut past) = (0.0, 0.0);
    for p in pts.windows(2) {
        let (a, b) = (p[0], p[1]);
        let piece = 0.5 * (b.0 - a.0) * (a.1 + b.1);
        total += piece;
        if a.0 >= edge {
            past += piece;
        } else if b.0 > edge {
            // The part of the segment past the edge, the pressure linear between samples.
            let t = (edge - a.0) / (b.0 - a.0);
            let pe = a.1 + t * (b.1 - a.1);
            past += 0.5 * (b.0 - edge) * (pe + b.1);
        }
    }
    if total.abs() > 0.0 {
        past / total
    } else {
        0.0
    }
}

/// The sheet over the run: accumulated at every recorded state.
#[derive(Debug, Clone, Default, PartialEq)]
pub(crate) struct EdgeSheet {
    /// The previous record in the crossing: time and crossing (for the trapezoid in time).
    last: Option<(f64, Crossing)>,
    /// (t, V_past, V_cut) at the first and the latest record of the crossing.
    first: Option<(f64, f64, f64)>,
    latest: Option<(f64, f64, f64)>,
    /// ∫Q dt and the flux-weighted integrals ∫Q|u| dt, ∫Q angle dt, ∫Q δ dt, ∫Q apex dt.
    volume: f64,
    speed_flux: f64,
    angle_flux: f64,
    thickness_flux: f64,
    apex_flux: f64,
    speed_max: f64,
    apex_max: f64,
    wall_share_max: f64,
    /// When the edge's station left the jet block (the root's turn at the edge).
    ended: Option<f64>,
}

/// The sheet's figures for the report.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct SheetFigures {
    pub(crate) volume: f64,
    pub(crate) speed_m_s: f64,
    pub(crate) speed_max_m_s: f64,
    pub(crate) angle_deg: f64,
    pub(crate) thickness_m: f64,
    /// The parcels' ballistic apex, flux-weighted, and the highest.
    pub(crate) apex_m: f64,
    pub(crate) apex_max_m: f64,
    pub(crate) start_time_s: f64,
    pub(crate) end_time_s: f64,
    /// (∫Q dt − ΔV_past − ΔV_cut)/∫Q dt.
    pub(crate) volume_balance_rel: f64,
    pub(crate) wall_share_past_max: f64,
}

impl EdgeSheet {
    /// Adds state `s` with its evaluation `e`; `edge` is the hand's edge's distance from the
    /// keel along the wall (the wall length L).
    pub(crate) fn record(&mut self, c: &FlowConstants, s: &State, e: &Evaluation, edge: f64) {
        if self.ended.is_some() {
            return;
        }
        match station(c, s, &e.surface_velocity, e.stage.jet_start, edge) {
            Station::BeyondCut => {}
            Station::AtRoot => {
                if self.first.is_some() {
                    self.ended = Some(s.t);
                }
            }
            Station::InJet(now) => {
                if let Some((t0, before)) = self.last {
                    let h = s.t - t0;
                    let mean = |f: &dyn Fn(&Crossing) -> f64| 0.5 * h * (f(&before) + f(&now));
                    self.volume += mean(&|x| x.flux);
                    self.speed_flux += mean(&|x| x.flux * x.speed);
                    self.angle_flux += mean(&|x| x.flux * x.angle);
                    self.thickness_flux += mean(&|x| x.flux * x.thickness);
                    self.apex_flux += mean(&|x| x.flux * x.apex);
                }
                let mark = (s.t, now.volume_past, s.cut_volume);
                self.first.get_or_insert(mark);
                self.latest = Some(mark);
                self.last = Some((s.t, now));
                self.speed_max = self.speed_max.max(now.speed);
                self.apex_max = self.apex_max.max(now.apex);
                self.wall_share_max = self.wall_share_max.max(wall_share_past(c, s, e, edge));
            }
        }
    }

    /// The figures, or None when no water crossed the edge's station during the run.
    pub(crate) fn figures(&self) -> Option<SheetFigures> {
        let (first, latest) = (self.first?, self.latest?);
        if self.volume <= 0.0 {
            return None;
        }
        let stored = (latest.1 - first.1) + (latest.2 - first.2);
        Some(SheetFigures {
            volume: self.volume,
            speed_m_s: self.speed_flux / self.volume,
            speed_max_m_s: self.speed_max,
            angle_deg: (self.angle_flux / self.volume).to_degrees(),
            thickness_m: self.thickness_flux / self.volume,
            apex_m: self.apex_flux / self.volume,
            apex_max_m: self.apex_max,
            start_time_s: first.0,
            end_time_s: self.ended.unwrap_or(latest.0),
            volume_balance_rel: (self.volume - stored) / self.volume,
            wall_share_past_max: self.wall_share_max,
        })
    }
}
