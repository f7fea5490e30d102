//! The thin jets at the spray roots, from Wagner's inner (jet-root) solution matched to the
//! FEM outer flow, and their ballistic flight.
//!
//! Near the spray root the Generalized Wagner outer flow has the square-root singularity
//! φ ≈ B V √(ζ d) along the wall (d the distance from the root; Φ ≈ B √(d/ζ) in similarity
//! units), i.e. a tangential velocity A d^{−1/2} with A = ½ B V √ζ. Wagner's local solution
//! there is a steady jet in the frame of the root: fluid arrives with the root's speed U
//! relative to the undisturbed water and leaves along the wall, relative to the root, with the
//! same speed (Bernoulli in the steady frame). Its outer limit has A = 2U √(δ/π), so the jet
//! thickness is
//!   δ = π A² / (4 U²) = π B² ζ V² / (16 U²)                                   (J1)
//! (Wagner's flat plate, B² = 2ξ_c and U = ċ, gives back δ = ζ tan β / 4, physics.md §4).
//! U is Wagner's root speed ċ = ξ_c V (to leading order the fluid met by the root is at rest;
//! the O(tan β) vertical root speed ż_c is of the order of the outer regular velocity there and
//! is dropped with it), and the jet leaves with the earth-frame velocity
//!   v_j = (ċ, ż_c) + U (cos β, sin β) = V (ξ_c + u cos β, η_c + u sin β), u = U/V.   (J2)
//! The same stagnation argument gives the peak pressure ½ρU² in the jet root, C_p = ξ_c².
//! Through the cut at the root pass, per root, the volume flux U δ (per unit span; per unit
//! length of the rim 2πc for the cone), the momentum flux ρ U δ v_j and the kinetic-energy flux
//! ½ ρ U δ |v_j|². At small β this is half of the work done on the water (physics.md §3),
//! which the energy test checks against the FEM's own work and kinetic energy.
//!
//! The cut fluid then flies ballistically from the root: apex z_c + max(v_j,z, 0)²/(2 g),
//! with g = 9.81 m/s² even when gravity is switched off for the entry stage (a jet flying
//! without gravity has no apex). No air drag, no break-up: an upper bound on the spray.

use splashlab_api::Geometry;

/// The jet per unit (ζ, V), from the similarity solution.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct JetModel {
    pub(crate) geometry: Geometry,
    /// δ/ζ.
    pub(crate) thickness_rel: f64,
    /// U/V, root speed over body speed.
    pub(crate) root_speed_rel: f64,
    /// v_j / V (J2).
    pub(crate) velocity_rel: [f64; 2],
    pub(crate) xi_c: f64,
    pub(crate) eta_c: f64,
}

impl JetModel {
    pub(crate) fn new(geometry: Geometry, xi_c: f64, eta_c: f64, tan_beta: f64, b: f64) -> Self {
        let u = xi_c;
        let beta = tan_beta.atan();
        JetModel {
            geometry,
            thickness_rel: super::gwm::jet_thickness(b, u),
            root_speed_rel: u,
            velocity_rel: [xi_c + u * beta.cos(), eta_c + u * beta.sin()],
            xi_c,
            eta_c,
        }
    }

    /// Volume per unit time entering the jets (both roots of the wedge per unit span; the
    /// whole rim of the cone), at penetration ζ and speed V.
    pub(crate) fn volume_rate(&self, zeta: f64, v: f64) -> f64 {
        let per_length = self.root_speed_rel * v * self.thickness_rel * zeta;
        match self.geometry {
            Geometry::Planar => 2.0 * per_length,
            Geometry::Axisymmetric => 2.0 * std::f64::consts::PI * self.xi_c * zeta * per_length,
        }
    }

    /// Kinetic energy per unit time entering the jets.
    pub(crate) fn power(&self, rho: f64, zeta: f64, v: f64) -> f64 {
        let w2 = self.velocity_rel[0].powi(2) + self.velocity_rel[1].powi(2);
        0.5 * rho * self.volume_rate(zeta, v) * w2 * v * v
    }

    /// Ballistic apex of the fluid leaving the root at (ζ, V), flown under `g_jet`.
    pub(crate) fn apex(&self, zeta: f64, v: f64, g_jet: f64) -> f64 {
        let vz = (self.velocity_rel[1] * v).max(0.0);
        self.eta_c * zeta + vz * vz / (2.0 * g_jet)
    }

    pub(crate) fn speed(&self, v: f64) -> f64 {
        v * self.velocity_rel[0].hypot(self.velocity_rel[1])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Wagner's flat-plate outer flow (B² = 2ξ_c, η_c → 0, β → 0) gives δ = ζ tan β/4 and a jet
    /// energy flux equal to half of the work rate ρπcċV² (physics.md §3), to O(tan β).
    #[test]
    fn wagner_outer_flow_gives_wagner_jet() {
        let tb = 1e-3_f64;
        let xi_c = std::f64::consts::FRAC_PI_2 / tb;
        let jet = JetModel::new(Geometry::Planar, xi_c, 0.0, tb, -(2.0 * xi_c).sqrt());
        // δ/ζ to relative 1e-6 (u = ξ_c exactly with η_c = 0).
        assert!((jet.thickness_rel / (tb / 4.0) - 1.0).abs() < 1e-6);
        let (rho, v, zeta) = (998.0, 10.0, 0.01);
        let c = xi_c * zeta;
        let work_rate = rho * std::f64::consts::PI * c * (xi_c * v) * v * v;
        // Relative O(tan β) = 1e-3 from |v_j| = 2ċ(1 + O(β)).
        assert!((jet.power(rho, zeta, v) / (0.5 * work_rate) - 1.0).abs() < 2e-3);
        // Wagner's jet leaves at twice the root's speed, 2ċ = 2ξ_c V (physics.md §3).
        assert!((jet.speed(v) / (2.0 * xi_c * v) - 1.0).abs() < 2e-3);
    }

    /// The jet's velocity (J2) is the root's plus U along the wall: at 30° with the root at
    /// (ξ_c, η_c) = (1.9, 0.4) the speed is V |(ξ_c + ξ_c cos β, η_c + ξ_c sin β)|, written out
    /// here, and it scales with V.
    #[test]
    fn jet_velocity_is_the_roots_plus_the_wall_speed() {
        let (xi_c, eta_c, beta) = (1.9_f64, 0.4_f64, 30f64.to_radians());
        let jet = JetModel::new(Geometry::Planar, xi_c, eta_c, beta.tan(), -1.5);
        let (vx, vz) = (xi_c * (1.0 + beta.cos()), eta_c + xi_c * beta.sin());
        let v = 7.0;
        assert!((jet.speed(v) / (v * (vx * vx + vz * vz).sqrt()) - 1.0).abs() < 1e-12);
        assert!((jet.speed(2.0 * v) / jet.speed(v) - 2.0).abs() < 1e-12);
    }

    /// The fluxes at 30°: each root of the wedge and each unit length of the cone's rim
    /// (length 2πc) carry the same volume flux U δ, and the energy flux is ½ρQ|v_j|² with the
    /// jet's speed.
    #[test]
    fn fluxes_per_root_and_per_rim_length() {
        let (xi_c, eta_c, beta) = (1.9_f64, 0.4_f64, 30f64.to_radians());
        let wedge = JetModel::new(Geometry::Planar, xi_c, eta_c, beta.tan(), -1.5);
        let cone = JetModel {
            geometry: Geometry::Axisymmetric,
            ..wedge
        };
        let (rho, zeta, v) = (998.0, 0.02, 12.0);
        let per_length = wedge.root_speed_rel * v * wedge.thickness_rel * zeta;
        assert!((wedge.volume_rate(zeta, v) / (2.0 * per_length) - 1.0).abs() < 1e-12);
        let rim = 2.0 * std::f64::consts::PI * xi_c * zeta;
        assert!((cone.volume_rate(zeta, v) / (rim * per_length) - 1.0).abs() < 1e-12);
        for jet in [wedge, cone] {
            let expected = 0.5 * rho * jet.volume_rate(zeta, v) * jet.speed(v).powi(2);
            assert!((jet.power(rho, zeta, v) / expected - 1.0).abs() < 1e-12);
        }
    }

    /// The ballistic apex against an independent flight: the root's height plus the height a
    /// particle launched with the jet's vertical velocity climbs under g, integrated in small
    /// steps (semi-implicit Euler, to 1e-4 relative); a jet launched downward has its apex at
    /// the root.
    #[test]
    fn apex_is_the_ballistic_flight_of_the_jet() {
        let (xi_c, eta_c, beta) = (1.9_f64, 0.4_f64, 30f64.to_radians());
        let jet = JetModel::new(Geometry::Planar, xi_c, eta_c, beta.tan(), -1.5);
        let (zeta, v, g) = (0.02, 12.0, 9.81);
        let mut w = v * jet.velocity_rel[1];
        let mut z = eta_c * zeta;
        let dt = 1e-6;
        while w > 0.0 {
            w -= g * dt;
            z += w * dt;
        }
        let apex = jet.apex(zeta, v, g);
        assert!(
            (apex / z - 1.0).abs() < 1e-4,
            "apex {apex} against the flight's {z}"
        );
        // Stronger gravity, lower apex; the root's own height stays.
        assert!(jet.apex(zeta, v, 2.0 * g) < apex);
        let down = JetModel {
            velocity_rel: [1.0, -0.5],
            ..jet
        };
        assert_eq!(down.apex(zeta, v, g), eta_c * zeta);
    }
}
