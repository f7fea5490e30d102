//! The water that crosses the hand's edge during the hand entry: the sheet a judge sees first.
//!
//! The jet runs along the wall faster than the spray root, so its cut end (at r_cut ≈ 1.05–1.6
//! times the root's distance from the keel) passes the hand's edge, one wall length L from the
//! keel, before the root does. The mesh continues the wall's line past the edge (flow
//! separation is not modelled), but the jet there is thin and nearly free of pressure: the
//! wall's share of the force past the edge (S3) says how nearly. So what crosses the edge's
//! station is, to that share, what leaves the hand as a free sheet. At each recorded state the
//! crossing of [`crate::edge`]: the jet's thickness δ_e, the surface's height z_e and velocity
//! u_e, the flux relative to the body Q_e (S1) and the volume past the station V_past (S2).
//! The sheet's figures are means over the crossing weighted by the outward flux (speed |u_e|,
//! elevation angle atan2(u_z, u_r), thickness δ_e, and the ballistic apex z_e + max(u_z, 0)²/(2g)
//! of the water crossing: no air drag, no break-up, g = 9.81 m/s² also when gravity is off for
//! the entry, so an upper bound, like the cut jet's apex; also its largest value), and its
//! volume ∫Q_e dt. They are taken while the station lies in the jet block (where the surface
//! is a graph over the wall): once the edge is at the block's first station the spray root's
//! thick turn is at the edge, and what crosses there is no longer a thin sheet. So the
//! crossing runs from the first recorded state with the cut past the edge to the last with the
//! edge in the jet block, both reported (`sheet_start_time_s`, `sheet_end_time_s`): the volume
//! depends on that window (coarse → default at 30°: +3.7 %), the means much less (speed
//! −0.01 %, thickness +0.2 %).
//!
//! The check of (S1): V_past and the volume out through the cut V_cut (the march's own
//! integral of the cut's flux) balance the flux over the crossing: ∫Q_e dt = ΔV_past + ΔV_cut
//! (`sheet_volume_balance_rel`, relative to ∫Q_e dt). The wall's share past the edge:
//!   F_past / F = ∫_{s>L} p w ds / ∫ p w ds    (the wall's pressure samples, trapezoid)   (S3)

use crate::edge::{station, SheetFigures, SheetIntegral, Station, Wall};

use super::march::{Evaluation, State};
use super::potential::{FlowConstants, WallSample};

/// The wall of the flow constants `c`.
pub(crate) fn wall_of(c: &FlowConstants) -> Wall {
    Wall {
        beta: c.beta,
        a: c.a,
        mult: c.mult,
    }
}

/// (S3): the wall's share of the force past the edge's station `edge`, from the wall's
/// pressure `samples` (p = p₀ + V̇ ∂p/∂V̇ with the body's acceleration `v_dot`).
pub(crate) fn wall_share_past(
    c: &FlowConstants,
    zeta: f64,
    samples: &[WallSample],
    v_dot: f64,
    edge: f64,
) -> f64 {
    let mut pts: Vec<(f64, f64)> = samples
        .iter()
        .map(|w| {
            let (sw, _) = wall_of(c).coords(zeta, w.x);
            (sw, (w.p0 + w.p_per_v_dot * v_dot) * c.weight.at(w.x))
        })
        .collect();
    pts.sort_by(|a, b| a.0.total_cmp(&b.0));
    let (mut total, mut past, mut scale) = (0.0, 0.0, 0.0);
    for p in pts.windows(2) {
        let (a, b) = (p[0], p[1]);
        let piece = 0.5 * (b.0 - a.0) * (a.1 + b.1);
        total += piece;
        scale += 0.5 * (b.0 - a.0) * (a.1.abs() + b.1.abs());
        if a.0 >= edge {
            past += piece;
        } else if b.0 > edge {
            // The part of the segment past the edge, the integrand linear between samples.
            let t = (edge - a.0) / (b.0 - a.0);
            let pe = a.1 + t * (b.1 - a.1);
            past += 0.5 * (b.0 - edge) * (pe + b.1);
        }
    }
    // No force to share (or none but round-off against ∫|p w| ds): no share.
    if scale > 0.0 && total.abs() > 1e-9 * scale {
        past / total
    } else {
        0.0
    }
}

/// What a state's evaluation gives the sheet: the surface velocity at the markers, where the
/// jet block starts among them, the wall's pressure samples and the body's acceleration.
struct Surface<'a> {
    velocity: &'a [[f64; 2]],
    jet_start: usize,
    samples: &'a [WallSample],
    v_dot: f64,
}

/// The sheet over the run: accumulated at every recorded state.
#[derive(Debug, Clone, Default, PartialEq)]
pub(crate) struct EdgeSheet {
    crossings: SheetIntegral,
    /// (V_past, V_cut) at the first and the latest record of the crossing.
    first: Option<(f64, f64)>,
    latest: Option<(f64, f64)>,
    wall_share_max: f64,
    /// When the edge's station left the jet block (the root's turn at the edge): the crossing is
    /// over.
    ended: Option<f64>,
}

/// The time-domain sheet: the figures and the run's checks of them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct TimeDomainSheet {
    pub(crate) figures: SheetFigures,
    /// (∫Q dt − ΔV_past − ΔV_cut)/∫Q dt.
    pub(crate) volume_balance_rel: f64,
    /// The largest (S3) over the crossing.
    pub(crate) wall_share_past_max: f64,
}

impl EdgeSheet {
    /// Adds state `s` with its evaluation `e`; `edge` is the hand's edge's distance from the
    /// keel along the wall (the wall length L).
    pub(crate) fn record(&mut self, c: &FlowConstants, s: &State, e: &Evaluation, edge: f64) {
        let surface = Surface {
            velocity: &e.surface_velocity,
            jet_start: e.stage.jet_start,
            samples: &e.loads.samples,
            v_dot: e.rates.v_dot,
        };
        self.add(c, s, &surface, edge);
    }

    /// [`Self::record`] on the evaluation's parts.
    fn add(&mut self, c: &FlowConstants, s: &State, e: &Surface, edge: f64) {
        if self.ended.is_some() {
            return;
        }
        let wall = wall_of(c);
        match station(&wall, s.zeta, s.v, &s.x, e.velocity, e.jet_start, edge) {
            Station::BeyondCut => {}
            Station::AtRoot => {
                if self.first.is_some() {
                    self.ended = Some(s.t);
                }
            }
            Station::InJet(now) => {
                self.crossings.add(s.t, now);
                let mark = (now.volume_past, s.cut_volume);
                self.first.get_or_insert(mark);
                self.latest = Some(mark);
                let share = wall_share_past(c, s.zeta, e.samples, e.v_dot, edge);
                self.wall_share_max = self.wall_share_max.max(share);
            }
        }
    }

    /// The figures, or None when no water crossed the edge's station during the run.
    pub(crate) fn figures(&self) -> Option<TimeDomainSheet> {
        let figures = self.crossings.figures()?;
        let (first, latest) = (self.first?, self.latest?);
        let stored = (latest.0 - first.0) + (latest.1 - first.1);
        let sheet = TimeDomainSheet {
            figures,
            volume_balance_rel: (figures.volume - stored) / figures.volume,
            wall_share_past_max: self.wall_share_max,
        };
        (sheet.volume_balance_rel.is_finite() && sheet.wall_share_past_max.is_finite())
            .then_some(sheet)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::core::Weight;
    use crate::edge::Crossing;
    use splashlab_api::GRAVITY_M_S2;

    /// The edge's station against the test jet (its block from marker 2 on).
    fn station_of(c: &FlowConstants, s: &State, u: &[[f64; 2]], edge: f64) -> Station {
        station(&wall_of(c), s.zeta, s.v, &s.x, u, 2, edge)
    }

    const BETA_DEG: f64 = 30.0;
    const ZETA: f64 = 0.02;
    const V: f64 = 10.0;
    /// The relative flow along the wall and across it (m/s).
    const Q_ALONG: f64 = 60.0;
    const Q_ACROSS: f64 = 3.0;

    fn constants(weight: Weight) -> FlowConstants {
        let (a, mult) = match weight {
            Weight::Planar => (0, 2.0),
            Weight::Axisymmetric => (1, 2.0 * std::f64::consts::PI),
        };
        FlowConstants {
            weight,
            a,
            mult,
            beta: BETA_DEG.to_radians(),
            rho: 998.0,
            g: 9.81,
        }
    }

    /// The physical point at wall coordinates (s, d).
    fn at(c: &FlowConstants, s: f64, d: f64) -> [f64; 2] {
        let (e, nf) = c.wall_axes();
        [s * e[0] + d * nf[0], -ZETA + s * e[1] + d * nf[1]]
    }

    /// Thickness of the test jet, δ(s) = 1 mm + 0.02 s.
    fn delta(s: f64) -> f64 {
        1e-3 + 0.02 * s
    }

    /// A state whose markers are two bulk points (index 0 and 1) and then the jet block from
    /// marker 2 on, on the stations s₀ + i h (i = 0..=12, h = 5 mm) at thickness δ(s); the
    /// water's velocity at every marker U + Q_ALONG e + Q_ACROSS n_f (the body moving down at
    /// V). Returns the state and the surface velocities.
    fn jet_state(c: &FlowConstants, s0: f64, t: f64, cut_volume: f64) -> (State, Vec<[f64; 2]>) {
        let mut x = vec![at(c, 0.01, 0.05), at(c, 0.02, 0.03)];
        x.extend((0..=12).map(|i| {
            let s = s0 + 5e-3 * i as f64;
            at(c, s, delta(s))
        }));
        let (e, nf) = c.wall_axes();
        let u = [
            Q_ALONG * e[0] + Q_ACROSS * nf[0],
            -V + Q_ALONG * e[1] + Q_ACROSS * nf[1],
        ];
        let n = x.len();
        let state = State {
            t,
            zeta: ZETA,
            v: V,
            x,
            phi: vec![0.0; n],
            work: 0.0,
            cut_energy: 0.0,
            cut_volume,
            leak_energy: 0.0,
            impulse: 0.0,
            momentum_out: 0.0,
            momentum_out_far_pressure: 0.0,
        };
        (state, vec![u; n])
    }

    fn crossing_of(st: Station) -> Crossing {
        match st {
            Station::InJet(x) => x,
            other => panic!("expected a crossing, got {other:?}"),
        }
    }

    /// (S1) and (S2) on a planar jet of linear thickness crossing the edge between two
    /// stations: the flux is mult Q_ALONG δ(L) (the flow across the wall carries nothing
    /// through the station), the volume past it mult ∫_L^{s_J} δ ds, and the speed, angle and
    /// apex those of the given velocity at the surface point.
    #[test]
    fn a_planar_jet_crosses_the_edge_with_its_thickness_and_speed() {
        let c = constants(Weight::Planar);
        let (s0, edge) = (0.05, 0.0725);
        let (state, u) = jet_state(&c, s0, 0.0, 0.0);
        let x = crossing_of(station_of(&c, &state, &u, edge));
        let close = |a: f64, b: f64, what: &str| {
            assert!(
                (a - b).abs() <= 1e-12 * b.abs().max(1e-300),
                "{what}: {a} vs {b}"
            )
        };
        close(x.thickness, delta(edge), "thickness");
        close(x.flux, 2.0 * Q_ALONG * delta(edge), "flux");
        let s_j = s0 + 0.06;
        let past = 2.0 * (1e-3 * (s_j - edge) + 0.01 * (s_j * s_j - edge * edge));
        close(x.volume_past, past, "volume past");
        let u0 = u[0];
        close(x.speed(), u0[0].hypot(u0[1]), "speed");
        close(x.angle(), u0[1].atan2(u0[0]), "angle");
        let z_e = at(&c, edge, delta(edge))[1];
        close(
            x.apex(),
            z_e + u0[1].max(0.0).powi(2) / (2.0 * GRAVITY_M_S2),
            "apex",
        );
    }

    /// The cone: across the station ∫₀^δ r dd = δ L cos β + δ² sin β/2, and the volume past
    /// it 2π ∫_L^{s_J} f ds, f = δ s cos β + δ² sin β/2, a quadratic in s, so the stations'
    /// trapezoid exceeds the integral by exactly Σ hᵢ³ f″/12 (f″ = 2k cos β + k² sin β).
    #[test]
    fn a_conical_jet_carries_the_radius_across_and_along() {
        let c = constants(Weight::Axisymmetric);
        let (s0, edge) = (0.05, 0.0725);
        let (state, u) = jet_state(&c, s0, 0.0, 0.0);
        let x = crossing_of(station_of(&c, &state, &u, edge));
        let (sb, cb) = c.beta.sin_cos();
        let d = delta(edge);
        let flux = c.mult * Q_ALONG * (d * edge * cb + 0.5 * d * d * sb);
        assert!((x.flux - flux).abs() < 1e-12 * flux, "{} vs {flux}", x.flux);
        // The antiderivative of f with δ = a + k s (a = 1 mm, k = 0.02).
        let (a, k) = (1e-3, 0.02);
        let big_f = |s: f64| {
            cb * (a * s * s / 2.0 + k * s.powi(3) / 3.0) + sb * (a + k * s).powi(3) / (6.0 * k)
        };
        let s_j = s0 + 0.06;
        let stations: Vec<f64> = std::iter::once(edge)
            .chain((0..=12).map(|i| s0 + 5e-3 * i as f64).filter(|&s| s > edge))
            .collect();
        let h3: f64 = stations.windows(2).map(|w| (w[1] - w[0]).powi(3)).sum();
        let f2 = 2.0 * k * cb + k * k * sb;
        let trapezoid = c.mult * (big_f(s_j) - big_f(edge) + h3 * f2 / 12.0);
        assert!(
            (x.volume_past - trapezoid).abs() < 1e-11 * trapezoid,
            "{} vs {trapezoid}",
            x.volume_past
        );
    }

    /// Before the cut reaches the edge there is no crossing; once the edge is short of the jet
    /// block's first station the root is at the edge.
    #[test]
    fn the_edge_is_placed_against_the_cut_and_the_root() {
        let c = constants(Weight::Planar);
        let (state, u) = jet_state(&c, 0.05, 0.0, 0.0);
        assert_eq!(station_of(&c, &state, &u, 0.111), Station::BeyondCut);
        assert_eq!(station_of(&c, &state, &u, 0.049), Station::AtRoot);
        assert!(matches!(
            station_of(&c, &state, &u, 0.05),
            Station::InJet(_)
        ));
        // A jet block of one marker, or none, has no station to interpolate on.
        let wall = wall_of(&c);
        let n = state.x.len();
        for jet_start in [n - 1, n, n + 3] {
            for edge in [0.07, 0.2] {
                assert_eq!(
                    station(&wall, ZETA, V, &state.x, &u, jet_start, edge),
                    Station::AtRoot,
                    "jet block from marker {jet_start} of {n}, edge at {edge} m"
                );
            }
        }
    }

    fn samples(
        c: &FlowConstants,
        p0: impl Fn(f64) -> f64,
        p1: impl Fn(f64) -> f64,
    ) -> Vec<WallSample> {
        // Unordered on purpose: the share sorts them along the wall.
        (0..=20)
            .rev()
            .map(|k| {
                let s = 0.01 * k as f64;
                WallSample {
                    x: at(c, s, 0.0),
                    p0: p0(s),
                    p_per_v_dot: p1(s),
                }
            })
            .collect()
    }

    /// (S3) against closed forms: planar, p = 1 + V̇ s/S (V̇ = 1, S = 0.2 m the wall's sampled
    /// length), the share past L is [(S − L) + (S² − L²)/(2S)]/(3S/2); the cone, p uniform,
    /// weights the wall by r = s cos β: (S² − L²)/S².
    #[test]
    fn the_walls_share_past_the_edge_is_its_pressure_integral() {
        let (big_s, edge) = (0.2, 0.1047);
        let c = constants(Weight::Planar);
        let w = samples(&c, |_| 1.0, |s| s / big_s);
        let share = wall_share_past(&c, ZETA, &w, 1.0, edge);
        let expect =
            ((big_s - edge) + (big_s * big_s - edge * edge) / (2.0 * big_s)) / (1.5 * big_s);
        assert!((share - expect).abs() < 1e-12, "{share} vs {expect}");
        let c = constants(Weight::Axisymmetric);
        let w = samples(&c, |_| 1.0, |_| 0.0);
        let share = wall_share_past(&c, ZETA, &w, 0.0, edge);
        let expect = (big_s * big_s - edge * edge) / (big_s * big_s);
        assert!((share - expect).abs() < 1e-12, "{share} vs {expect}");
    }

    /// No sheet where no water leaves: a crossing whose flux is nil, or runs back toward the
    /// root (the net volume not positive), gives no figures.
    #[test]
    fn water_that_does_not_leave_makes_no_sheet() {
        let c = constants(Weight::Planar);
        let (state, u) = jet_state(&c, 0.05, 0.0, 0.0);
        let crossing = crossing_of(station_of(&c, &state, &u, 0.0725));
        for flux in [0.0, -crossing.flux] {
            let mut integral = SheetIntegral::default();
            for t in [0.0, 1e-4, 2e-4] {
                integral.add(t, Crossing { flux, ..crossing });
            }
            assert_eq!(integral.figures(), None, "flux {flux}");
        }
        // Out and back again, the net volume nil: none either.
        let mut integral = SheetIntegral::default();
        for (t, flux) in [(0.0, crossing.flux), (1e-4, 0.0), (2e-4, -crossing.flux)] {
            integral.add(t, Crossing { flux, ..crossing });
        }
        assert_eq!(integral.figures(), None);
    }

    /// The sheet over a run: a jet that crosses the edge at a steady flux Q for 0.2 ms while the
    /// cut takes Q away (the volume past the edge unchanged): volume 0.2 ms × Q, the balance
    /// zero, the means the crossing's own; the state where the edge is short of the jet block
    /// ends it (later ones are not counted), and the states before the cut reaches the edge do
    /// not start it.
    #[test]
    fn the_sheet_integrates_the_crossing_over_its_window() {
        let c = constants(Weight::Planar);
        let edge = 0.0725;
        let mut sheet = EdgeSheet::default();
        assert_eq!(sheet.figures(), None);
        let q = 2.0 * Q_ALONG * delta(edge);
        let add = |sheet: &mut EdgeSheet, s0: f64, t: f64| {
            let (state, u) = jet_state(&c, s0, t, q * t);
            let surface = Surface {
                velocity: &u,
                jet_start: 2,
                samples: &[],
                v_dot: 0.0,
            };
            sheet.add(&c, &state, &surface, edge);
            u[0]
        };
        // The cut short of the edge (stations 5 mm … 65 mm): no crossing yet.
        add(&mut sheet, 0.005, 0.5e-4);
        for k in 1..=3 {
            add(&mut sheet, 0.05, k as f64 * 1e-4);
        }
        // The edge short of the jet block: the crossing ends; a later crossing is ignored.
        add(&mut sheet, 0.08, 3.5e-4);
        let u0 = add(&mut sheet, 0.05, 4e-4);
        let f = sheet.figures().expect("a crossing");
        let close = |a: f64, b: f64, what: &str| {
            assert!((a - b).abs() <= 1e-9 * b.abs(), "{what}: {a} vs {b}")
        };
        close(f.figures.volume, q * 2e-4, "volume");
        assert!(
            f.volume_balance_rel.abs() < 1e-9,
            "{}",
            f.volume_balance_rel
        );
        close(f.figures.speed_m_s, u0[0].hypot(u0[1]), "speed");
        close(f.figures.speed_max_m_s, u0[0].hypot(u0[1]), "largest speed");
        close(
            f.figures.angle_deg,
            u0[1].atan2(u0[0]).to_degrees(),
            "angle",
        );
        close(f.figures.thickness_m, delta(edge), "thickness");
        let apex = at(&c, edge, delta(edge))[1] + u0[1].max(0.0).powi(2) / (2.0 * GRAVITY_M_S2);
        close(f.figures.apex_m, apex, "apex");
        close(f.figures.apex_max_m, apex, "largest apex");
        close(f.figures.start_time_s, 1e-4, "start");
        close(
            f.figures.end_time_s,
            3e-4,
            "end (the last state in the jet block)",
        );
    }
}
