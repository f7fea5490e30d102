//! The hand's edge's station: the thin jet crossing it, shared by the time-domain march
//! (`fem-td`, which follows it in time) and the self-similar solution (`fem`, which sweeps the
//! edge's station over its jet as the penetration grows).
//!
//! The edge is one wall length L from the keel along the wall; its station is the line
//! perpendicular to the wall there. With the jet's surface markers on stations (the jet
//! block of both solvers), between the two markers either side of it (linear):
//!   δ_e the jet's thickness (the surface's distance d from the wall), z_e the surface's height,
//!   u_e the water's velocity at the surface (earth frame), and the volume flux relative to the
//!   body, uniform across a thin jet,
//!     Q_e = mult (u_e − U)·e ∫₀^δ_e w dd,                                              (S1)
//! U = (0, −V) the body's velocity, e the wall's direction; w = 1 (planar) or the radius
//! r = s cos β + d sin β (cone), so ∫₀^δ w dd = δ s cos β + δ² sin β / 2; mult counts both
//! sides (planar) or the turn (cone), as for every volume of the reports. And the volume past
//! the station, between the wall and the jet's surface up to the cut,
//!   V_past = mult ∫_L^{s_J} ∫₀^δ(s) w dd ds                                            (S2)
//! (trapezoid over the markers' stations).

use splashlab_api::GRAVITY_M_S2;

/// The wall: deadrise β, the weight's exponent a (0 planar, 1 cone) and the multiplier.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Wall {
    pub(crate) beta: f64,
    pub(crate) a: i32,
    pub(crate) mult: f64,
}

/// Wall coordinates (s, d) of x for a wall of deadrise β from the keel (0, −ζ): the distance
/// along the wall, and from the wall into the water (n_f = (sin β, −cos β)).
pub(crate) fn wall_coords(beta: f64, zeta: f64, x: [f64; 2]) -> (f64, f64) {
    let (sb, cb) = beta.sin_cos();
    let rel = [x[0], x[1] + zeta];
    (rel[0] * cb + rel[1] * sb, rel[0] * sb - rel[1] * cb)
}

impl Wall {
    /// [`wall_coords`] of x at penetration ζ.
    pub(crate) fn coords(&self, zeta: f64, x: [f64; 2]) -> (f64, f64) {
        wall_coords(self.beta, zeta, x)
    }

    /// ∫₀^d w dd′ across the station s (w = 1 planar, the radius for the cone).
    pub(crate) fn across(&self, s: f64, d: f64) -> f64 {
        if self.a == 0 {
            d
        } else {
            let (sb, cb) = self.beta.sin_cos();
            d * s * cb + 0.5 * d * d * sb
        }
    }
}

/// The water crossing the edge's station at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Crossing {
    /// Q_e of (S1).
    pub(crate) flux: f64,
    /// u_e, the water's velocity at the surface on the station (earth frame).
    pub(crate) velocity: [f64; 2],
    /// δ_e and z_e.
    pub(crate) thickness: f64,
    pub(crate) height: f64,
    /// V_past of (S2).
    pub(crate) volume_past: f64,
}

impl Crossing {
    pub(crate) fn speed(&self) -> f64 {
        self.velocity[0].hypot(self.velocity[1])
    }

    /// The velocity's elevation above the horizontal (outward), rad.
    pub(crate) fn angle(&self) -> f64 {
        self.velocity[1].atan2(self.velocity[0])
    }

    /// The ballistic apex of the water crossing, z_e + max(u_z, 0)²/(2g): no air drag, no
    /// break-up, g = 9.81 m/s² also when gravity is off for the entry (an upper bound).
    pub(crate) fn apex(&self) -> f64 {
        self.height + self.velocity[1].max(0.0).powi(2) / (2.0 * GRAVITY_M_S2)
    }
}

/// Where the edge's station is against the jet at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Station {
    /// Past the cut: the jet has not reached the edge.
    BeyondCut,
    /// In the jet block.
    InJet(Crossing),
    /// Before the jet block's first station: the spray root's turn is at the edge.
    AtRoot,
}

/// The edge's station `edge` (distance from the keel along the wall) against the surface
/// markers `x` (F to J, physical) at penetration ζ and body speed `v`, with the surface
/// velocity `u` at the markers and the jet block from marker `jet_start` on.
pub(crate) fn station(
    wall: &Wall,
    zeta: f64,
    v: f64,
    x: &[[f64; 2]],
    u: &[[f64; 2]],
    jet_start: usize,
    edge: f64,
) -> Station {
    let n = x.len().min(u.len());
    if jet_start + 1 >= n {
        return Station::AtRoot;
    }
    let w: Vec<(f64, f64)> = (jet_start..n).map(|i| wall.coords(zeta, x[i])).collect();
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
    let velocity = [lerp(u[i0][0], u[i1][0]), lerp(u[i0][1], u[i1][1])];
    let (sb, cb) = wall.beta.sin_cos();
    let relative_along = velocity[0] * cb + (velocity[1] + v) * sb;
    let flux = wall.mult * relative_along * wall.across(edge, thickness);
    Station::InJet(Crossing {
        flux,
        velocity,
        thickness,
        height: lerp(x[i0][1], x[i1][1]),
        volume_past: volume_past(wall, edge, thickness, &w[k..]),
    })
}

/// (S2): the volume between the wall and the jet's surface from the edge's station `edge`
/// (thickness δ_e) to the cut, over the `stations` (s, d) past it, trapezoid from station to
/// station.
fn volume_past(wall: &Wall, edge: f64, delta_e: f64, stations: &[(f64, f64)]) -> f64 {
    let mut v = 0.0;
    let mut prev = (edge, wall.across(edge, delta_e));
    for &(si, di) in stations {
        let now = (si, wall.across(si, di));
        v += 0.5 * (now.0 - prev.0) * (now.1 + prev.1);
        prev = now;
    }
    wall.mult * v
}

/// The sheet's figures: flux-weighted means over the crossing, its volume, the largest speed
/// and apex, and the crossing's window.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct SheetFigures {
    pub(crate) volume: f64,
    pub(crate) speed_m_s: f64,
    pub(crate) speed_max_m_s: f64,
    pub(crate) angle_deg: f64,
    pub(crate) thickness_m: f64,
    /// The crossing water's ballistic apex, flux-weighted, and the highest.
    pub(crate) apex_m: f64,
    pub(crate) apex_max_m: f64,
    pub(crate) start_time_s: f64,
    pub(crate) end_time_s: f64,
}

impl SheetFigures {
    /// The report's diagnostics values.
    pub(crate) fn values(&self) -> [(&'static str, f64); 9] {
        [
            ("sheet_volume", self.volume),
            ("sheet_speed_m_s", self.speed_m_s),
            ("sheet_speed_max_m_s", self.speed_max_m_s),
            ("sheet_angle_deg", self.angle_deg),
            ("sheet_thickness_m", self.thickness_m),
            ("sheet_apex_m", self.apex_m),
            ("sheet_apex_max_m", self.apex_max_m),
            ("sheet_start_time_s", self.start_time_s),
            ("sheet_end_time_s", self.end_time_s),
        ]
    }
}

/// The crossings over time (trapezoid between the instants added): the net volume ∫Q dt, and
/// the means weighted by the outward flux Q⁺ = max(Q, 0), ∫Q⁺|u| dt, ∫Q⁺ angle dt, ∫Q⁺ δ dt,
/// ∫Q⁺ apex dt over ∫Q⁺ dt, so that they average what leaves the hand (at the window's end, as
/// the flow turns into the root, Q may change sign); the largest speed and apex where Q > 0.
#[derive(Debug, Clone, Default, PartialEq)]
pub(crate) struct SheetIntegral {
    last: Option<(f64, Crossing)>,
    start: Option<f64>,
    volume: f64,
    outward: f64,
    speed_flux: f64,
    angle_flux: f64,
    thickness_flux: f64,
    apex_flux: f64,
    speed_max: f64,
    apex_max: f64,
}

impl SheetIntegral {
    /// Adds the crossing `now` at time t (later than the last added).
    pub(crate) fn add(&mut self, t: f64, now: Crossing) {
        if let Some((t0, before)) = self.last {
            let h = t - t0;
            let mean = |f: &dyn Fn(&Crossing) -> f64| 0.5 * h * (f(&before) + f(&now));
            let out = |x: &Crossing| x.flux.max(0.0);
            self.volume += mean(&|x| x.flux);
            self.outward += mean(&out);
            self.speed_flux += mean(&|x| out(x) * x.speed());
            self.angle_flux += mean(&|x| out(x) * x.angle());
            self.thickness_flux += mean(&|x| out(x) * x.thickness);
            self.apex_flux += mean(&|x| out(x) * x.apex());
        }
        self.start.get_or_insert(t);
        self.last = Some((t, now));
        if now.flux > 0.0 {
            self.speed_max = self.speed_max.max(now.speed());
            self.apex_max = self.apex_max.max(now.apex());
        }
    }

    /// The figures over the instants added, from the first to the last, or None when no water
    /// left (a net volume not above 1e-9 of the outward one) or a figure is not finite.
    pub(crate) fn figures(&self) -> Option<SheetFigures> {
        let (start, (end, _)) = (self.start?, self.last?);
        if !(self.outward > 0.0 && self.volume > 1e-9 * self.outward) {
            return None;
        }
        let figures = SheetFigures {
            volume: self.volume,
            speed_m_s: self.speed_flux / self.outward,
            speed_max_m_s: self.speed_max,
            angle_deg: (self.angle_flux / self.outward).to_degrees(),
            thickness_m: self.thickness_flux / self.outward,
            apex_m: self.apex_flux / self.outward,
            apex_max_m: self.apex_max,
            start_time_s: start,
            end_time_s: end,
        };
        figures
            .values()
            .iter()
            .all(|(_, v)| v.is_finite())
            .then_some(figures)
    }
}
