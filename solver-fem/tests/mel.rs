//! The time-domain entry `fem-td` against the step-1 similarity solution (`fem`).
//!
//! At constant speed without gravity the flow of a wedge is self-similar, so a correct
//! time-domain march started from the similarity solution must keep c/(Vt), C_p,max and
//! F/(ρV³t) where step 1 puts them, and the work done on the water must reappear as the
//! water's kinetic energy plus what left through the jet cut.
//!
//! Reached (coarse; fem-td against fem on the same scenario), measured on 2 shared cores:
//! - wedge 30°, the default run from ζ = 0.25 ζ_end to the hand's edge (ζ grows fourfold,
//!   439 RK4 steps, about 17 s): c/(Vt) −0.10 %, F/(ρV³t) −0.11 %, C_p,max −0.06 %, energy
//!   balance −0.07 %;
//! - wedge 45°, ζ from 0.25 ζ_end until c = 0.45 L cos β (83 steps, about 6 s): c/(Vt)
//!   −0.04 %, F/(ρV³t) −0.18 %, C_p,max −0.17 % (the keel's stagnation pressure), energy
//!   −0.05 %;
//! - wedge 20° and cone 30° to the hand's edge: −0.13 %, −0.23 %, +0.18 %, energy +0.68 %;
//!   −0.02 %, +0.35 %, +0.39 %, −0.17 %.
//!
//! The asserts use 1 % for c, F and C_p,max and 0.5 % for the energy (1 % at 20°). Before the
//! meshes were graded toward the spray root (where the jet is thin) 20° was off by +2.3 % (F),
//! +5.0 % (C_p,max), +4.0 % (energy) and the cone at 30° by +1.5 %, +2.0 %, +1.2 %, an error
//! already in the start-up state's surface data at the spray root (solver-fem/README.md §8.3).

use std::sync::OnceLock;

use solver_fem::{FemNlSolver, FemTdSolver};
use splashlab_api::SplashReport;
use splashlab_api::{NoProgress, OnOff, Progress, Scenario, ScenarioSpec, Solver, SolverError};

/// A planar coarse scenario at constant speed without gravity.
fn spec(beta: f64) -> ScenarioSpec {
    ScenarioSpec {
        geometry: Some("planar".into()),
        deadrise_deg: Some(beta),
        motion: Some("constant-velocity".into()),
        gravity: Some(OnOff(false)),
        resolution: Some("coarse".into()),
        ..Default::default()
    }
}

fn scenario(beta: f64) -> Scenario {
    spec(beta).resolve().expect("valid scenario")
}

/// The runs shared by the tests: fem-td and fem at 30° (to the hand's edge) and 45° (a
/// shorter span).
fn run(beta: f64) -> &'static (SplashReport, SplashReport) {
    static RUN_30: OnceLock<(SplashReport, SplashReport)> = OnceLock::new();
    static RUN_45: OnceLock<(SplashReport, SplashReport)> = OnceLock::new();
    let (cell, td) = if beta == 30.0 {
        (&RUN_30, FemTdSolver::new())
    } else {
        (&RUN_45, FemTdSolver::with_span(0.25, 0.45))
    };
    cell.get_or_init(|| {
        let (td, nl) = td_and_fem(td, &scenario(beta), &format!("{beta}°"));
        // Shown with --nocapture: what the tolerances are measured against.
        for key in ["c_over_penetration", "force_coefficient", "cp_max"] {
            let (a, b) = (value(&td, key), value(&nl, key));
            eprintln!(
                "{beta}°: {key}: fem-td {a:.6}, fem {b:.6}, {:+.3} %",
                100.0 * (a / b - 1.0)
            );
        }
        for key in [
            "energy_balance_rel",
            "steps",
            "step_halvings",
            "min_quality",
        ] {
            eprintln!("{beta}°: {key}: {:.6}", value(&td, key));
        }
        (td, nl)
    })
}

fn value(r: &SplashReport, key: &str) -> f64 {
    *r.diagnostics
        .values
        .get(key)
        .unwrap_or_else(|| panic!("{} reports {key}", r.solver))
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// `td`'s run of scenario `s` and `fem`'s solution of it, (fem-td, fem); `what` names the
/// case in a failure.
fn td_and_fem(td: FemTdSolver, s: &Scenario, what: &str) -> (SplashReport, SplashReport) {
    let nl = FemNlSolver::default()
        .solve(s, &mut NoProgress)
        .unwrap_or_else(|e| panic!("fem runs at {what}: {e}"));
    let td = td
        .solve(s, &mut NoProgress)
        .unwrap_or_else(|e| panic!("fem-td runs at {what}: {e}"));
    (td, nl)
}

/// c/(Vt), F/(ρV³t) (at the end and along the run) and C_p,max against step 1.
fn stays_self_similar(beta: f64) {
    let (td, nl) = run(beta);
    let (a, b) = (
        value(td, "c_over_penetration"),
        value(nl, "c_over_penetration"),
    );
    assert!(rel(a, b) < 0.01, "{beta}°: c/(Vt): fem-td {a}, fem {b}");
    // The splash height, the wall's height at the spray root's station (the convention of
    // every solver), per penetration: measured 30° −0.3 %. (fem-td's crest before
    // 2026-12-20 was the surface's own turn, 32 % lower at 30°.)
    let zeta = |r: &SplashReport| r.history.last().map_or(f64::NAN, |h| h.penetration_m);
    let (a, b) = (td.splash_height_m / zeta(td), nl.splash_height_m / zeta(nl));
    assert!(
        rel(a, b) < 0.01,
        "{beta}°: root height/ζ: fem-td {a}, fem {b}"
    );
    let (a, b) = (
        value(td, "force_coefficient"),
        value(nl, "force_coefficient"),
    );
    assert!(rel(a, b) < 0.01, "{beta}°: F/(ρV³t): fem-td {a}, fem {b}");
    let rho = 998.0;
    for h in td.history.iter().filter(|h| h.penetration_m > 0.0) {
        let cf = h.force_n / (rho * h.velocity_m_s.powi(2) * h.penetration_m);
        assert!(
            rel(cf, b) < 0.01,
            "{beta}°: F/(ρV³t) = {cf} at ζ = {}",
            h.penetration_m
        );
    }
    let (a, b) = (value(td, "cp_max"), value(nl, "cp_max"));
    assert!(rel(a, b) < 0.01, "{beta}°: C_p,max: fem-td {a}, fem {b}");
    // The reported wall pressure carries the same peak.
    let v = td.history[0].velocity_m_s;
    let p_max = td
        .body_pressure
        .iter()
        .map(|p| p.p_pa)
        .fold(f64::NEG_INFINITY, f64::max);
    assert!(rel(p_max / (0.5 * rho * v * v), a) < 1e-9);
}

/// Work = the water's kinetic energy + what left through the cut and the moving boundary, to
/// 0.5 % (measured −0.07 % at 30°, −0.05 % at 45°; +0.46 % and −0.06 % before the meshes were
/// graded toward the spray root). And the water's momentum (energy.rs (E4)–(E6)): the
/// impulse the body gives it equals the growth of its momentum plus what the cut, the
/// surface and the far arc carry off, to 0.5 % (measured +0.11 % at 30°, −0.10 % at 45°).
/// A check of the force independent of the energy: the water's momentum is Φ on its
/// boundary, not |∇φ|² over it.
fn keeps_the_energy(beta: f64) {
    let (td, _) = run(beta);
    let balance = value(td, "energy_balance_rel");
    assert!(balance.abs() < 5e-3, "{beta}°: energy balance {balance}");
    let momentum = value(td, "momentum_balance_rel");
    assert!(
        momentum.abs() < 5e-3,
        "{beta}°: momentum balance {momentum}"
    );
    // The same with the far arc's own momentum and pressure, a check of φ_t there (its
    // Neumann condition on the moving arc, potential.rs (P6)): measured −0.52 % at 30°,
    // −1.49 % at 45°; with ∂φ_t/∂n = 0 on the arc −70 % and −97 %.
    let far = value(td, "momentum_balance_far_pressure_rel");
    assert!(
        far.abs() < 3e-2,
        "{beta}°: momentum balance, far-arc pressure {far}"
    );
    // The impulse goes mostly into the water's momentum, not into what the boundaries carry.
    let (impulse, water) = (value(td, "impulse_ns"), value(td, "water_momentum_ns"));
    assert!(impulse > 0.0 && -water > 0.9 * impulse, "{impulse} {water}");
    // Both sinks are really there: a good part of the work leaves through the jets.
    let (work, kinetic, jet) = (
        value(td, "work_j"),
        value(td, "kinetic_energy_j"),
        value(td, "jet_energy_j") + value(td, "boundary_leak_energy_j"),
    );
    assert!(work > 0.0 && kinetic > 0.3 * work && jet > 0.15 * work);
    // Without gravity there is no potential energy.
    assert_eq!(value(td, "potential_energy_j"), 0.0);
}

#[test]
fn wedge_30_stays_self_similar_to_the_hands_edge() {
    stays_self_similar(30.0);
    // The default run does reach the hand's edge, c = L cos β.
    let (td, _) = run(30.0);
    let s = scenario(30.0);
    let c_edge = s.wall_length_m() * s.deadrise().radians().cos();
    let c = td.history.last().map_or(0.0, |h| h.wetted_half_width_m);
    assert!(
        c >= c_edge * (1.0 - 1e-9) && c < 1.01 * c_edge,
        "c {c}, edge {c_edge}"
    );
}

#[test]
fn wedge_45_stays_self_similar() {
    stays_self_similar(45.0);
}

/// Where the jet is thin, to the hand's edge (coarse, constant speed): the wedge at 20° and
/// the cone at 30° against `fem` on the same mesh, c/(Vt), F/(ρV³t) and C_p,max within 1 %,
/// energy within 1 % and 0.5 %. Measured: 20° −0.13 %, −0.23 %, +0.18 %, energy +0.68 %;
/// cone 30° −0.02 %, +0.35 %, +0.39 %, −0.17 %. Before the meshes were graded toward the spray
/// root both missed: 20° F +2.3 %, C_p,max +5.0 %, energy +4.0 %; cone 30° +1.5 %, +2.0 %,
/// +1.2 %.
#[test]
fn thin_jets_stay_self_similar_to_the_hands_edge() {
    for (geometry, beta, energy_tol) in [("planar", 20.0, 1e-2), ("axisymmetric", 30.0, 5e-3)] {
        let s = ScenarioSpec {
            geometry: Some(geometry.into()),
            ..spec(beta)
        }
        .resolve()
        .expect("valid scenario");
        let (td, nl) = td_and_fem(FemTdSolver::new(), &s, &format!("{geometry} {beta}°"));
        for key in ["c_over_penetration", "force_coefficient", "cp_max"] {
            let (a, b) = (value(&td, key), value(&nl, key));
            eprintln!("{geometry} {beta}°: {key} {:+.3} %", 100.0 * (a / b - 1.0));
            assert!(
                rel(a, b) < 0.01,
                "{geometry} {beta}°: {key}: fem-td {a}, fem {b}"
            );
        }
        let balance = value(&td, "energy_balance_rel");
        assert!(
            balance.abs() < energy_tol,
            "{geometry} {beta}°: energy balance {balance}"
        );
        // The sheet crossing the hand's edge against fem's (measured 20°: speed −0.25 %, angle
        // +0.1°, thickness −2.0 %, volume −2.8 %; cone 30°: +0.13 %, −0.18°, −0.2 %, −2.2 %).
        sheets_agree(
            &td,
            &nl,
            &format!("{geometry} {beta}°"),
            [0.01, 1.0, 0.03, 0.04],
        );
        // The water crossing the hand's edge (sheet.rs (S1)–(S2)), measured −3.8 % (20°) and
        // −2.9 % (cone 30°); on the default mesh the 20° is −2.35 %: the thin jet's
        // discretization, not the time step (Courant 0.5: −3.65 %) nor the smoothing.
        let sheet = value(&td, "sheet_volume_balance_rel");
        let sheet_tol = if geometry == "planar" { 0.05 } else { 0.04 };
        assert!(
            sheet.abs() < sheet_tol,
            "{geometry} {beta}°: sheet volume balance {sheet}"
        );
        // Momentum (energy.rs (E4)–(E6)), measured −0.27 % (20°) and +0.12 % (cone 30°).
        let momentum = value(&td, "momentum_balance_rel");
        assert!(
            momentum.abs() < 5e-3,
            "{geometry} {beta}°: momentum balance {momentum}"
        );
    }
}

/// The water crossing the hand's edge (src/mel/sheet.rs) on the 30° run to the hand's edge,
/// against `fem`'s sheet on the same scenario (src/nonlinear/sheet.rs: the similarity flow's
/// jet swept by the edge's station, an independent method):
/// - speed, angle, thickness and volume within 1 %, 1°, 2 % and 4 % (measured 0.00 %, 0.18°,
///   −0.4 %, −2.7 %; the volume's shortfall is about the time-domain flux's own, below);
/// - the flux through the edge's station (S1), from the surface's velocity, against the volume
///   it leaves past the station and out through the cut (S2): measured −1.25 % (−0.53 % on the
///   default mesh); taken with the water's earth-frame velocity instead of the body-relative
///   one it would miss by about 9 % more;
/// - the thin jet runs along the wall: the water's velocity relative to the body within 4° of
///   the wall (measured 1.9°, on the default mesh 2.2°);
/// - the wall past the edge, where the mesh continues the wall's line, carries a small share
///   of the force, not none (measured 1.38 %).
#[test]
fn the_sheet_crossing_the_hands_edge_keeps_its_volume() {
    let (td, nl) = run(30.0);
    sheets_agree(td, nl, "30°", [0.01, 1.0, 0.02, 0.04]);
    let balance = value(td, "sheet_volume_balance_rel");
    assert!(balance.abs() < 0.02, "sheet volume balance {balance}");
    let speed = value(td, "sheet_speed_m_s");
    let v = scenario(30.0).entry_speed_m_s();
    let angle = value(td, "sheet_angle_deg").to_radians();
    let relative = (speed * angle.sin() + v).atan2(speed * angle.cos());
    assert!(
        (relative.to_degrees() - 30.0).abs() < 4.0,
        "the sheet's velocity relative to the body at {}° to the horizontal, the wall at 30°",
        relative.to_degrees()
    );
    let share = value(td, "wall_force_past_edge_rel");
    assert!(
        share > 1e-3 && share < 0.03,
        "wall's force share past the edge {share}"
    );
    eprintln!(
        "30°: relative {:.2}°, balance {:+.3} %, wall share past the edge {:.3} %",
        relative.to_degrees(),
        100.0 * balance,
        100.0 * share
    );
}

/// fem-td's sheet against fem's: speed, thickness and volume relative, the angle in degrees,
/// within `tol` = [speed, angle, thickness, volume].
fn sheets_agree(td: &SplashReport, nl: &SplashReport, what: &str, tol: [f64; 4]) {
    for (key, t) in [
        ("sheet_speed_m_s", tol[0]),
        ("sheet_angle_deg", tol[1]),
        ("sheet_thickness_m", tol[2]),
        ("sheet_volume", tol[3]),
    ] {
        let (a, b) = (value(td, key), value(nl, key));
        let off = if key == "sheet_angle_deg" {
            a - b
        } else {
            a / b - 1.0
        };
        eprintln!("{what}: {key}: fem-td {a:.5e}, fem {b:.5e}, {off:+.4}");
        assert!(off.abs() < t, "{what}: {key}: fem-td {a}, fem {b}");
    }
}

#[test]
fn wedge_30_keeps_the_energy() {
    keeps_the_energy(30.0);
}

#[test]
fn wedge_45_keeps_the_energy() {
    keeps_the_energy(45.0);
}

#[test]
fn the_march_is_finite_and_goes_forward() {
    let (td, _) = run(30.0);
    assert_eq!(td.solver, "fem-td");
    assert!(
        value(td, "steps") >= 10.0,
        "an adaptive march, not one jump"
    );
    let finite = |v: f64| v.is_finite();
    assert!(td.diagnostics.values.values().all(|v| finite(*v)));
    assert!(td.history.iter().all(|h| [
        h.t_s,
        h.penetration_m,
        h.velocity_m_s,
        h.force_n,
        h.wetted_half_width_m
    ]
    .into_iter()
    .all(finite)));
    assert!(td
        .history
        .windows(2)
        .all(|w| w[1].t_s > w[0].t_s && w[1].penetration_m > w[0].penetration_m));
    let surfaces =
        std::iter::once(&td.free_surface).chain(td.snapshots.iter().map(|s| &s.free_surface));
    for surface in surfaces {
        assert!(surface.iter().all(|p| finite(p.r_m) && finite(p.z_m)));
    }
    assert!(td.snapshots.len() >= 10);
    assert!(td.body_pressure.iter().all(|p| finite(p.p_pa)));
    assert!(finite(td.splash_height_m) && td.splash_height_m > 0.0);
    // At constant speed the body keeps its speed.
    assert!(td
        .history
        .iter()
        .all(|h| h.velocity_m_s == td.history[0].velocity_m_s));
}

/// A light body in free fall with gravity (5 kg per metre of span, about three times the
/// water's added mass at the end; it slows from 14.35 to 12.24 m/s): the reported history
/// obeys the body's equation m dV/dt = mg − F (trapezoidal rule over the history: 0.05 %
/// measured), the speed falls at every step, without the oscillation an explicit added-mass
/// coupling gives a light body, and the energy balance holds (−0.16 % measured). And
/// momentum is conserved: the body's loss (the impulse F gives it, checked against its
/// equation) is the water's gain plus what the cut, the surface and the far arc carry off,
/// with the water's weight (energy.rs (E4)–(E6); +0.14 % measured over this span, +0.002 %
/// over the full run to the hand's edge). This checks the coupling and the
/// conservation of momentum, not the shape of the deceleration against physics.md's Wagner
/// momentum form (the nonlinear flow's force is not d(m_a V)/dt with the wetted width's
/// added mass: README §8.3).
/// A 30° planar coarse free fall from the 10 m platform with gravity, `mass` kg per metre
/// of span.
fn free_fall(mass: f64) -> Scenario {
    ScenarioSpec {
        geometry: Some("planar".into()),
        deadrise_deg: Some(30.0),
        motion: Some("free-fall".into()),
        gravity: Some(OnOff(true)),
        mass_kg: Some(mass),
        resolution: Some("coarse".into()),
        ..Default::default()
    }
    .resolve()
    .expect("valid scenario")
}

#[test]
fn a_light_body_obeys_its_equation_of_motion() {
    let mass = 5.0;
    let s = free_fall(mass);
    let r = FemTdSolver::with_span(0.25, 0.45)
        .solve(&s, &mut NoProgress)
        .expect("fem-td runs");
    let h = &r.history[1..];
    let (v0, v1) = (h[0].velocity_m_s, h[h.len() - 1].velocity_m_s);
    assert!(v1 < 0.9 * v0, "the light body slows down: {v0} → {v1}");
    let g = s.g_m_s2();
    let impulse: f64 = h
        .windows(2)
        .map(|w| {
            let dt = w[1].t_s - w[0].t_s;
            dt * (mass * g - 0.5 * (w[0].force_n + w[1].force_n))
        })
        .sum();
    let change = mass * (v1 - v0);
    assert!(
        rel(impulse, change) < 0.01,
        "impulse {impulse} against the momentum change {change}"
    );
    // The deceleration's sign never flips.
    let dv: Vec<f64> = h
        .windows(2)
        .map(|w| (w[1].velocity_m_s - w[0].velocity_m_s) / (w[1].t_s - w[0].t_s))
        .collect();
    assert!(dv.iter().all(|&a| a < 0.0));
    let balance = value(&r, "energy_balance_rel");
    assert!(balance.abs() < 0.01, "energy balance {balance}");
    let momentum = value(&r, "momentum_balance_rel");
    assert!(momentum.abs() < 5e-3, "momentum balance {momentum}");
    eprintln!(
        "light body: {v0} → {v1} m/s, impulse {impulse:.6}, Δ(mV) {change:.6}, energy {balance:+.5}, momentum {momentum:+.5}"
    );
}

/// `fem`'s quasi-similar free fall against the time-domain march: a light body (5 kg per
/// metre of span, 30° wedge, coarse, 10 m platform, gravity). `fem-td` starts at `fem`'s
/// state at its start-up depth ζ₀ = ζ_end/4 (the start-up flow holds the water momentum of a
/// body that has pushed the water that deep), and from there the speed the two lose to the
/// hand's edge agrees to 3 % (measured, release: 6.856 against 6.991 m/s, −1.9 %; 60 kg/m
/// −0.45 %). It checks `fem`'s added mass: with Φ's body impulse in place of the
/// unit-acceleration potential's, `fem` lost 7.416 m/s against 6.984 (+6.2 %; 60 kg/m
/// +1.3 %). And it checks the start: from the entry speed at ζ₀ (as until 2026-12-22) the
/// light body ended at 6.774 m/s instead of 6.25.
#[test]
fn fems_free_fall_loses_the_time_domain_march_speed() {
    let s = free_fall(5.0);
    let fem = FemNlSolver::new()
        .solve(&s, &mut NoProgress)
        .expect("fem solves");
    let td = FemTdSolver::new()
        .solve(&s, &mut NoProgress)
        .expect("fem-td runs");
    let zeta0 = value(&td, "start_penetration_m");
    let h = &fem.history;
    let k = h
        .windows(2)
        .position(|w| w[0].penetration_m <= zeta0 && zeta0 <= w[1].penetration_m)
        .expect("ζ₀ inside fem's history");
    let (a, b) = (&h[k], &h[k + 1]);
    let f = (zeta0 - a.penetration_m) / (b.penetration_m - a.penetration_m);
    let v0 = a.velocity_m_s + f * (b.velocity_m_s - a.velocity_m_s);
    assert!(
        rel(td.history[1].velocity_m_s, v0) < 1e-9,
        "fem-td starts at fem's speed"
    );
    assert!(rel(value(&td, "start_speed_m_s"), v0) < 1e-9);
    // ... and at fem's time there (not ζ₀/V: the body has slowed before ζ₀).
    let t0 = a.t_s + f * (b.t_s - a.t_s);
    assert!(
        rel(td.history[1].t_s, t0) < 1e-9,
        "fem-td starts at fem's time"
    );
    assert!(rel(value(&td, "start_time_s"), t0) < 1e-9);
    let fem_loss = v0 - h[h.len() - 1].velocity_m_s;
    let td_loss = v0 - td.history[td.history.len() - 1].velocity_m_s;
    eprintln!(
        "free fall 5 kg/m from ζ₀ = {zeta0:.6} m at {v0:.4} m/s: speed lost fem {fem_loss:.4}, \
         fem-td {td_loss:.4} m/s ({:+.2} %)",
        100.0 * (fem_loss / td_loss - 1.0)
    );
    assert!(
        td_loss > 0.4 * v0,
        "the light body must slow strongly for the test to bite"
    );
    assert!(
        rel(fem_loss, td_loss) < 0.03,
        "speed lost from ζ₀: fem {fem_loss}, fem-td {td_loss}"
    );
}

/// The study's 30 vs 60 kg question, during the hand's entry: the body's mass sets how much
/// it slows down, not the splash. Free fall from the 10 m platform with gravity, 30° wedge,
/// 30 and 60 kg per metre of span, to half the wetted width at the hand's edge:
/// - the crest heights agree to 0.5 % (V²/(gL) ≈ 220: the surface's shape is set by the
///   penetration, and gravity barely acts over the run);
/// - the speeds obey the momentum form V = m(V₀ + gΔt)/(m + M) with one effective added
///   mass M for both bodies: M measured on the 30 kg run predicts the 60 kg body's speed
///   loss to 2 % (M is the flow's, not the body's: a coupling that let the body's mass into
///   the flow, or an added mass lagged a step, would break it).
///
/// Measured to the hand's edge (release CLI, coarse): crest 16.310 and 16.314 mm (−0.02 %; the
/// surface's own crest 11.070 mm for both), V 14.353 → 11.741 and 12.919 m/s; on this half
/// run: crest −0.01 %, the 60 kg loss 0.29421 m/s against 0.29171 predicted from M = 1.2528
/// kg/m (+0.86 %).
#[test]
fn mass_sets_the_speed_loss_not_the_crest() {
    let run = |mass: f64| {
        let s = free_fall(mass);
        let r = FemTdSolver::with_span(0.25, 0.5)
            .solve(&s, &mut NoProgress)
            .expect("fem-td runs");
        let (first, last) = (&r.history[1], &r.history[r.history.len() - 1]);
        let dt = last.t_s - first.t_s;
        let v0g = first.velocity_m_s + s.g_m_s2() * dt;
        (r.splash_height_m, v0g, last.velocity_m_s)
    };
    let (crest_30, v0g_30, v_30) = run(30.0);
    let (crest_60, v0g_60, v_60) = run(60.0);
    assert!(
        rel(crest_30, crest_60) < 5e-3,
        "crest 30 kg {crest_30}, 60 kg {crest_60}"
    );
    let added = 30.0 * (v0g_30 - v_30) / v_30;
    let predicted_loss = v0g_60 - 60.0 * v0g_60 / (60.0 + added);
    let loss = v0g_60 - v_60;
    assert!(loss > 0.0 && v0g_30 - v_30 > 1.5 * loss);
    assert!(
        rel(loss, predicted_loss) < 0.02,
        "60 kg speed loss {loss} against {predicted_loss} from M = {added} kg/m"
    );
    eprintln!(
        "mass: crest {crest_30:.6} / {crest_60:.6} m, M = {added:.4} kg/m, loss {loss:.5} \
         against {predicted_loss:.5} m/s"
    );
}

/// Where "heavier splashes more" shows during the hand's entry: in the sheet that crosses the
/// hand's edge, not in the crest. Free fall from the 10 m platform with gravity, 30° wedge
/// (L = 95 mm), 30 and 60 kg per metre of span, to the hand's edge. The water crossing the edge
/// left the spray root at some instant between the start-up and the crossing, at a speed set
/// by the body's speed then, so the ratio of the two sheets' speeds lies between the ratio of
/// the bodies' speeds at the start-up and at the crossing's end (a sheet that did not feel the
/// deceleration would sit at the first; measured 1.0070 < 1.0747 < 1.0863: sheets of 64.39
/// and 69.20 m/s, ballistic apexes 33.0 and 36.4 m, +10 %), at the same thickness (1 %;
/// measured 2.166 and 2.169 mm), while the crests agree to 0.1 % (16.310 and 16.314 mm).
#[test]
fn the_heavier_body_throws_a_faster_sheet_not_a_higher_crest() {
    let run = |mass: f64| {
        FemTdSolver::new()
            .solve(&free_fall(mass), &mut NoProgress)
            .expect("fem-td runs")
    };
    let (light, heavy) = (run(30.0), run(60.0));
    let speed_at = |r: &SplashReport, t: f64| {
        let h = &r.history;
        let k = h.partition_point(|p| p.t_s < t).clamp(1, h.len() - 1);
        let (a, b) = (&h[k - 1], &h[k]);
        let f = ((t - a.t_s) / (b.t_s - a.t_s)).clamp(0.0, 1.0);
        a.velocity_m_s + f * (b.velocity_m_s - a.velocity_m_s)
    };
    let start = light.history[1].t_s.max(heavy.history[1].t_s);
    let end = value(&light, "sheet_end_time_s").min(value(&heavy, "sheet_end_time_s"));
    let ratio_at = |t: f64| speed_at(&heavy, t) / speed_at(&light, t);
    let (low, high) = (ratio_at(start), ratio_at(end));
    let sheets = value(&heavy, "sheet_speed_m_s") / value(&light, "sheet_speed_m_s");
    eprintln!("body speed ratio {low:.4} … {high:.4}, sheet speed ratio {sheets:.4}");
    assert!(
        low < sheets && sheets < high,
        "sheet speed ratio {sheets} outside the bodies' {low} … {high}"
    );
    let (d30, d60) = (
        value(&light, "sheet_thickness_m"),
        value(&heavy, "sheet_thickness_m"),
    );
    assert!(rel(d60, d30) < 0.01, "sheet thickness {d30} and {d60} m");
    assert!(
        rel(heavy.splash_height_m, light.splash_height_m) < 1e-3,
        "crest 30 kg {}, 60 kg {}",
        light.splash_height_m,
        heavy.splash_height_m
    );
}

#[test]
fn cancellation_is_reported() {
    struct StopAt(usize);
    impl Progress for StopAt {
        fn report(&mut self, _fraction: f64) -> bool {
            self.0 = self.0.saturating_sub(1);
            self.0 > 0
        }
    }
    let r = FemTdSolver::with_span(0.25, 0.3).solve(&scenario(30.0), &mut StopAt(40));
    assert!(matches!(r, Err(SolverError::Cancelled)), "{r:?}");
}

#[test]
fn angles_without_a_start_up_are_unsupported() {
    let r = FemTdSolver::new().solve(&scenario(4.0), &mut NoProgress);
    assert!(matches!(r, Err(SolverError::Unsupported { .. })), "{r:?}");
    // `fem` converges at 12°, but fem-td's march does not (an inverted element of the jet in
    // the first steps): unsupported, before any solve.
    match FemTdSolver::new().solve(&scenario(12.0), &mut NoProgress) {
        Err(SolverError::Unsupported { what, .. }) => {
            assert!(what.contains("15°–81°"), "{what}")
        }
        other => panic!("expected Unsupported, got {other:?}"),
    }
}

/// The start-up takes `fem`'s solution with its rescues: the wedge at 55°, whose Generalized
/// Wagner start folds (before, fem-td ended there in `Failed`), starts from `fem`'s
/// continuation in β. Its force is within 0.5 % of `fem`'s (measured −0.03 % on this short
/// run; it was −1.5 % before the keel's bracket took the body's tangential velocity,
/// solver-fem/README.md §8.4).
#[test]
fn the_start_up_has_fems_rescues() {
    let s = scenario(55.0);
    let (td, nl) = td_and_fem(FemTdSolver::with_span(0.25, 0.3), &s, "55°");
    assert_eq!(value(&nl, "nonlinear"), 1.0);
    let (a, b) = (
        value(&td, "force_coefficient"),
        value(&nl, "force_coefficient"),
    );
    eprintln!(
        "55°: F/(ρV³t): fem-td {a:.6}, fem {b:.6}, {:+.3} %",
        100.0 * (a / b - 1.0)
    );
    assert!(rel(a, b) < 5e-3, "55°: F/(ρV³t): fem-td {a}, fem {b}");
}

/// Where the pressure peak is at the keel and the flow there is nearly a corner flow (75°,
/// λ − 1 = 1/11), the keel is a stagnation point of the flow relative to the body: the
/// bracket of the wall's curvature load takes the body's tangential velocity there, and the
/// keel's pressure comes from the rate of φ at the keel (solver-fem/README.md §8.1). On
/// `fem`'s mesh the force at the start is then within 0.5 % of `fem`'s (measured +0.02 %;
/// with the elements' tangential velocity at the keel −7.8 %, and −0.64 % with four times
/// the rings), and the peak pressure, at the keel, within 1 % (measured −0.07 %, and −0.07 % at
/// the hand's edge; from the acceleration potential's own keel value C_p was 1.06 against 1.30).
#[test]
fn the_keel_corner_holds_force_and_pressure_at_75_degrees() {
    let s = scenario(75.0);
    let (td, nl) = td_and_fem(FemTdSolver::with_span(0.25, 0.26), &s, "75°");
    let h = &td.history[td.history.len() - 1];
    let cf = h.force_n / (998.0 * h.velocity_m_s.powi(2) * h.penetration_m);
    let b = value(&nl, "force_coefficient");
    eprintln!(
        "75°: F/(ρV³t) at the start: fem-td {cf:.6}, fem {b:.6}, {:+.3} %",
        100.0 * (cf / b - 1.0)
    );
    assert!(rel(cf, b) < 5e-3, "75°: F/(ρV³t): fem-td {cf}, fem {b}");
    let (a, b) = (value(&td, "cp_max"), value(&nl, "cp_max"));
    eprintln!(
        "75°: C_p,max: fem-td {a:.6}, fem {b:.6}, {:+.3} %",
        100.0 * (a / b - 1.0)
    );
    assert!(rel(a, b) < 0.01, "75°: C_p,max: fem-td {a}, fem {b}");
    // At the start-up, the similarity solution's own rate of φ_T (measured −0.02 %).
    let a0 = value(&td, "cp_max_start");
    assert!(
        rel(a0, b) < 5e-3,
        "75°: C_p,max at the start: fem-td {a0}, fem {b}"
    );
    assert_eq!(
        td.body_pressure[0].r_m, 0.0,
        "the keel leads the wall pressure"
    );
}

/// The top of the range, the pointed hands' 80° (wedge and cone), on a short run: the force
/// and the keel's pressure within 0.5 % of `fem`'s, the energy balanced to 0.5 % (measured
/// on this run: wedge −0.03 %, −0.02 %, cone +0.05 %, +0.01 %; release CLI to the hand's
/// edge: wedge 81° −0.15 %, −0.02 %, energy −0.01 %, cone 80° +0.04 %, +0.01 %, 0.00 %).
#[test]
fn the_pointed_hands_run_at_80_degrees() {
    for geometry in ["planar", "axisymmetric"] {
        let s = ScenarioSpec {
            geometry: Some(geometry.into()),
            ..spec(80.0)
        }
        .resolve()
        .expect("valid scenario");
        let (td, nl) = td_and_fem(
            FemTdSolver::with_span(0.25, 0.3),
            &s,
            &format!("80° ({geometry})"),
        );
        for key in ["force_coefficient", "cp_max"] {
            let (a, b) = (value(&td, key), value(&nl, key));
            eprintln!(
                "80° {geometry}: {key}: fem-td {a:.6}, fem {b:.6}, {:+.3} %",
                100.0 * (a / b - 1.0)
            );
            assert!(
                rel(a, b) < 5e-3,
                "80° {geometry}: {key}: fem-td {a}, fem {b}"
            );
        }
        let e = value(&td, "energy_balance_rel");
        assert!(e.abs() < 5e-3, "80° {geometry}: energy balance {e}");
    }
}

/// A 30° planar coarse scenario with the given entry speed (None: the default 10 m platform),
/// gravity and resolution, at constant speed.
fn scenario_with(speed: Option<f64>, gravity: bool, resolution: &str) -> Scenario {
    ScenarioSpec {
        geometry: Some("planar".into()),
        deadrise_deg: Some(30.0),
        motion: Some("constant-velocity".into()),
        gravity: Some(OnOff(gravity)),
        entry_speed_m_s: speed,
        resolution: Some(resolution.into()),
        ..Default::default()
    }
    .resolve()
    .expect("valid scenario")
}

/// The crest height (m, the splash height: the spray root's height on the wall over the run)
/// and the peak force (N per metre of span) of a report.
fn crest_and_peak_force(r: &SplashReport) -> (f64, f64) {
    let peak = r.history.iter().map(|h| h.force_n).fold(0.0, f64::max);
    (r.splash_height_m, peak)
}

/// The surface's own crest (m, the highest point of the surface up to the spray root's
/// turn, which lies off the wall by the jet root's thickness): more sensitive to the march
/// than the root's station on the wall, so the convergence tests check it too.
fn surface_crest(r: &SplashReport) -> f64 {
    value(r, "surface_crest_height_m")
}

/// The shorter span of the gravity and convergence checks: ζ from 0.25 ζ_end until
/// c = 0.45 L cos β (ζ grows 1.8-fold).
const SPAN: (f64, f64) = (0.25, 0.45);

/// The gravity-free coarse run over `SPAN` at the default speed, shared by the tests.
fn reference_run() -> &'static SplashReport {
    static RUN: OnceLock<SplashReport> = OnceLock::new();
    RUN.get_or_init(|| {
        FemTdSolver::with_span(SPAN.0, SPAN.1)
            .solve(&scenario_with(None, false, "coarse"), &mut NoProgress)
            .expect("fem-td runs")
    })
}

fn froude(s: &Scenario) -> f64 {
    s.entry_speed_m_s().powi(2) / (s.g_m_s2() * s.wall_length_m())
}

/// At the 10 m platform's speed (V²/(gL) ≈ 221 with L = 0.1 m) gravity in the surface
/// condition and the pressure changes the crest by ≤ 1 %. Measured (30°, coarse, ζ ×1.8):
/// crest −0.000 % (the surface's own +0.003 %), peak force +0.007 %.
#[test]
fn gravity_barely_changes_the_crest_at_the_platforms_froude_number() {
    let s = scenario_with(None, true, "coarse");
    let fr = froude(&s);
    assert!((150.0..250.0).contains(&fr), "V²/(gL) = {fr}");
    let with = FemTdSolver::with_span(SPAN.0, SPAN.1)
        .solve(&s, &mut NoProgress)
        .expect("fem-td runs");
    let (h_g, f_g) = crest_and_peak_force(&with);
    let (h_0, f_0) = crest_and_peak_force(reference_run());
    eprintln!(
        "V²/(gL) = {fr:.1}: crest {h_g:.6e} m with gravity, {h_0:.6e} without ({:+.3} %), \
         peak force {:+.3} %",
        100.0 * (h_g / h_0 - 1.0),
        100.0 * (f_g / f_0 - 1.0)
    );
    assert!(
        rel(h_g, h_0) <= 0.01,
        "crest {h_g} with gravity, {h_0} without"
    );
}

/// At V = 1 m/s (V²/(gL) ≈ 1.07) gravity adds force but, over the hand's entry, not a
/// resolvable change of the crest. Measured (30°, coarse, ζ ×1.8 from a gravity-free start):
/// peak force +1.33 % (the hydrostatic pressure on the wetted wall, ρ g (−z), which a
/// displaced-area estimate with the wall wetted up to the spray root puts at +1.9 %, the
/// dynamic flow adjusting the rest); crest −0.04 % (the surface's own crest +0.02 %, an
/// earlier build −0.11 %, inside its step-size sensitivity on this mesh, Courant 1 → 0.5:
/// +0.33 %). To the hand's edge (ζ ×4) the surface's crest/ζ was 0.363 with gravity against
/// 0.360 without. The crest sits at
/// the spray root, whose height the wetting sets, and the fluid there is accelerated at
/// about V²/ζ, some seven times g: the lowering the issue expects at V²/(gL) ≈ 1 is not in
/// the hand's entry (solver-fem/README.md §8.3). The test checks the force's sign and size
/// and that the crest moves by less than 0.5 %: a sign error of g in the surface condition or
/// the pressure, or g scaled wrong, fails it; and that the keel's pressure gains the
/// hydrostatic ρ g ζ to 10 % (measured 1.06 ρgζ).
#[test]
fn gravity_at_froude_one_adds_force_not_crest_over_the_hands_entry() {
    let s = scenario_with(Some(1.0), true, "coarse");
    let fr = froude(&s);
    assert!((0.8..1.2).contains(&fr), "V²/(gL) = {fr}");
    let with = FemTdSolver::with_span(SPAN.0, SPAN.1)
        .solve(&s, &mut NoProgress)
        .expect("fem-td runs");
    let without = FemTdSolver::with_span(SPAN.0, SPAN.1)
        .solve(&scenario_with(Some(1.0), false, "coarse"), &mut NoProgress)
        .expect("fem-td runs");
    let (h_g, f_g) = crest_and_peak_force(&with);
    let (h_0, f_0) = crest_and_peak_force(&without);
    eprintln!(
        "V²/(gL) = {fr:.2}: crest {h_g:.6e} m with gravity, {h_0:.6e} without ({:+.3} %), \
         peak force {:+.3} %",
        100.0 * (h_g / h_0 - 1.0),
        100.0 * (f_g / f_0 - 1.0)
    );
    let force = f_g / f_0 - 1.0;
    assert!(
        (0.005..0.03).contains(&force),
        "gravity adds {force:+.4} to the peak force"
    );
    assert!(
        rel(h_g, h_0) < 5e-3,
        "crest {h_g} with gravity, {h_0} without"
    );
    // The keel's pressure (the stagnation value, solver-fem/README.md §8.1) gains the
    // hydrostatic ρ g ζ there, the dynamic part barely moving.
    let zeta = with.history.last().map_or(0.0, |h| h.penetration_m);
    let hydrostatic = 998.0 * 9.81 * zeta;
    let gained = (with.body_pressure[0].p_pa - without.body_pressure[0].p_pa) / hydrostatic;
    eprintln!("keel pressure gained {gained:.4} ρgζ");
    assert!(
        (gained - 1.0).abs() < 0.1,
        "keel pressure gained {gained} ρgζ"
    );
}

/// Courant number 1 → 0.5 (30°, coarse, ζ ×1.8). Measured: crest −0.02 % (the surface's own
/// crest +0.33 %), peak force −0.07 %.
#[test]
fn halving_the_step_changes_crest_and_peak_force_by_under_1_percent() {
    let half = FemTdSolver::with_span(SPAN.0, SPAN.1)
        .with_courant(0.5)
        .solve(&scenario_with(None, false, "coarse"), &mut NoProgress)
        .expect("fem-td runs");
    let (h_1, f_1) = crest_and_peak_force(&half);
    let (h_0, f_0) = crest_and_peak_force(reference_run());
    eprintln!(
        "Courant 1 → 0.5: crest {:+.3} %, peak force {:+.3} %",
        100.0 * (h_1 / h_0 - 1.0),
        100.0 * (f_1 / f_0 - 1.0)
    );
    assert!(rel(h_1, h_0) <= 0.01, "crest {h_1} against {h_0}");
    assert!(rel(f_1, f_0) <= 0.01, "peak force {f_1} against {f_0}");
    let (s_1, s_0) = (surface_crest(&half), surface_crest(reference_run()));
    assert!(rel(s_1, s_0) <= 0.01, "surface crest {s_1} against {s_0}");
}

/// Coarse → default mesh (30°, ζ ×1.2, the shortest span that still marches; about 20 s):
/// crest and peak force within 1 %. Measured: peak force −0.02 %, crest −0.05 % (the
/// surface's own crest +0.44 %, its start-up crest/ζ alone −0.04 %). Before the meshes were
/// graded toward the spray root the surface's crest, the height of the turn, moved by
/// −1.66 % (peak force −0.35 %).
#[test]
fn refining_the_mesh_changes_crest_and_peak_force_by_under_1_percent() {
    let span = (0.25, 0.3);
    let run = |res: &str| {
        FemTdSolver::with_span(span.0, span.1)
            .solve(&scenario_with(None, false, res), &mut NoProgress)
            .expect("fem-td runs")
    };
    let (coarse, default) = (run("coarse"), run("default"));
    let (h_0, f_0) = crest_and_peak_force(&coarse);
    let (h_1, f_1) = crest_and_peak_force(&default);
    let start = |r: &SplashReport| value(r, "crest_over_penetration_start");
    eprintln!(
        "coarse → default mesh: crest {:+.3} %, peak force {:+.3} %, start-up crest {:+.3} %",
        100.0 * (h_1 / h_0 - 1.0),
        100.0 * (f_1 / f_0 - 1.0),
        100.0 * (start(&default) / start(&coarse) - 1.0)
    );
    assert!(rel(f_1, f_0) <= 0.01, "peak force {f_1} against {f_0}");
    assert!(rel(h_1, h_0) <= 0.01, "crest {h_1} against {h_0}");
    let (s_0, s_1) = (surface_crest(&coarse), surface_crest(&default));
    assert!(rel(s_1, s_0) <= 0.01, "surface crest {s_1} against {s_0}");
}

/// The start-up state, before the march has done anything, carries `fem`'s similarity flow
/// on the march's own mesh: at 20° (coarse and default) and the cone at 30° (coarse) its
/// F/(ρV³t) and C_p,max agree with fem's similarity values to 0.5 % and 1 %. This failed
/// before the meshes were graded toward the spray root (20°: +2.06 % and +3.23 % coarse,
/// +1.27 % and +2.22 % default): the surface's Dirichlet data of φ_t, −½|∇φ|² with the
/// discrete surface velocity at the root's tight turn, was under-resolved, and the march
/// kept the error (F +2.3 %, C_p,max +5.0 % at the hand's edge, coarse). The runs end shortly
/// after the start-up (ζ ×1.04).
#[test]
fn the_start_up_carries_the_similarity_flow() {
    let start_error = |geometry: &str, beta: f64, res: &str| {
        let s = ScenarioSpec {
            geometry: Some(geometry.into()),
            deadrise_deg: Some(beta),
            motion: Some("constant-velocity".into()),
            gravity: Some(OnOff(false)),
            resolution: Some(res.into()),
            ..Default::default()
        }
        .resolve()
        .expect("valid scenario");
        let r = FemTdSolver::with_span(0.25, 0.26)
            .solve(&s, &mut NoProgress)
            .expect("fem-td runs");
        let f = value(&r, "force_coefficient_start") / value(&r, "force_coefficient_similarity");
        let cp = value(&r, "cp_max_start") / value(&r, "cp_max_similarity");
        eprintln!(
            "{geometry} {beta}°, {res}: start-up F/(ρV³t) {:+.3} %, C_p,max {:+.3} %",
            100.0 * (f - 1.0),
            100.0 * (cp - 1.0)
        );
        (f - 1.0, cp - 1.0)
    };
    for (geometry, beta, res) in [
        ("planar", 20.0, "coarse"),
        ("planar", 20.0, "default"),
        ("axisymmetric", 30.0, "coarse"),
    ] {
        let (f, cp) = start_error(geometry, beta, res);
        assert!(f.abs() < 5e-3, "{geometry} {beta}° {res}: force {f:+.4}");
        assert!(
            cp.abs() < 1e-2,
            "{geometry} {beta}° {res}: C_p,max {cp:+.4}"
        );
    }
}
