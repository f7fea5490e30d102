//! The fully nonlinear self-similar solver `fem` (planar 10°–81°, cone 15°–80°). Constant
//! velocity, gravity off: the flow is self-similar, so one solve per β gives every
//! coefficient. A nonlinear solve takes 2–15 s in a debug test build on a shared 2-core
//! machine (30°: ~60 surface iterations; 20°: ~200).

use solver_fem::FemNlSolver;
use splashlab_api::{NoProgress, OnOff, Scenario, ScenarioSpec, Solver, SolverError, SplashReport};
use std::time::{Duration, Instant};

fn scenario(geometry: &str, beta: f64, resolution: &str, pool_m: Option<f64>) -> Scenario {
    ScenarioSpec {
        geometry: Some(geometry.into()),
        deadrise_deg: Some(beta),
        motion: Some("constant-velocity".into()),
        gravity: Some(OnOff(false)),
        resolution: Some(resolution.into()),
        pool_depth_m: pool_m,
        pool_half_width_m: pool_m,
        ..Default::default()
    }
    .resolve()
    .expect("valid scenario")
}

fn solve(beta: f64, resolution: &str, pool_m: Option<f64>) -> SplashReport {
    FemNlSolver::new()
        .solve(
            &scenario("planar", beta, resolution, pool_m),
            &mut NoProgress,
        )
        .expect("the nonlinear entry solves")
}

/// `fem` on the given geometry, β and resolution (default pool).
fn solve_at(geometry: &str, beta: f64, resolution: &str) -> SplashReport {
    FemNlSolver::new()
        .solve(&scenario(geometry, beta, resolution, None), &mut NoProgress)
        .unwrap_or_else(|e| panic!("{geometry} {beta}° {resolution}: {e}"))
}

/// (C_p,max, z_max/(Vt), F/(ρV³t)) of a report.
fn coefficients(r: &SplashReport) -> [f64; 3] {
    let v = &r.diagnostics.values;
    [
        v["cp_max"],
        v["peak_pressure_z_m"] / v["penetration_end_m"],
        v["force_coefficient"],
    ]
}

/// Against the published fully nonlinear similarity solution of the wedge (Zhao & Faltinsen
/// 1993, J. Fluid Mech. 246, Table 1; C_p,max and z_max as transcribed in Iafrati &
/// Battistin 2012, arXiv 1212.6699, Table 1 "ZF", which also matches Jain et al. 2022,
/// J. Fluid Mech. 934 A26, Table 1, at 10°–40°; the force F/(ρV³t) as recalled from Zhao &
/// Faltinsen, within 2 % of Wen et al. 2022's fit at 20° and 30°): the peak pressure
/// coefficient, its height above the undisturbed level and the force. Measured at default
/// resolution (2 cores): 10° −0.12 %, −0.10 %, −0.41 % (the default mesh's first element at
/// the keel folds, the fine mesh solves it); 20° −0.14 %, −0.05 %, −0.44 %; 30° −0.40 %,
/// +0.49 %, −0.75 %; 40° C_p,max −0.34 %, z_max +1.3 % (the two published solutions differ by
/// 2.8 % there: the peak is flat as it moves down to the keel, so its height is
/// ill-conditioned, 3 % bound). The Generalized Wagner `fem-gwm` has −0.7 %, +21 %, +2.3 % at
/// 30°, +0.3 %, +5.5 %, −0.9 % at 20° and a force −2.96 % off at 10°. Energy: the work equals
/// the kinetic energy plus what left through the cut (E1), to 0.5 % (measured +0.11 %,
/// +0.01 %, −0.03 %, −0.04 %). Every iterate converged to the weak free-surface residual
/// ε = 1e-4 and the flow is the nonlinear one (not the fallback).
#[test]
fn planar_wedge_matches_the_published_similarity_solution() {
    for (beta, published, tol, energy_tol) in [
        (
            30.0,
            [Some(6.927), Some(0.4243), Some(14.139)],
            [0.01; 3],
            5e-3,
        ),
        (
            20.0,
            [Some(17.774), Some(0.5087), Some(42.485)],
            [0.01; 3],
            5e-3,
        ),
        (
            10.0,
            [Some(77.847), Some(0.5556), Some(213.98)],
            [0.01; 3],
            5e-3,
        ),
        (
            40.0,
            [Some(3.266), Some(0.2866), None],
            [0.01, 0.03, 0.0],
            5e-3,
        ),
    ] {
        let r = solve(beta, "default", None);
        assert_eq!(r.diagnostics.values["nonlinear"], 1.0);
        assert!(r.diagnostics.residual.unwrap() < 1e-4);
        let got = coefficients(&r);
        for (k, name) in ["C_p,max", "z_max/(Vt)", "F/(ρV³t)"].iter().enumerate() {
            let Some(reference) = published[k] else {
                continue;
            };
            let d = got[k] / reference - 1.0;
            assert!(
                d.abs() < tol[k],
                "{name} at {beta}°: {:.4} vs {reference}: {d:+.4}",
                got[k],
            );
        }
        let e = r.diagnostics.values["energy_balance"];
        assert!(e.abs() < energy_tol, "energy balance at {beta}°: {e:+.4}");
    }
}

/// At 30°: mesh convergence (default → fine, 1.4× the elements each way), a pool twice as
/// large (10 m) and the jet cut 4 % farther out (1.25 instead of 1.2 |ST|) each change
/// C_p,max, z_max/(Vt) and the force by less than 0.5 % (measured +0.01 %, −0.12 %,
/// +0.01 %; −0.11 %, −0.19 %, −0.13 %; −0.04 %, −0.07 %, −0.06 %).
#[test]
fn mesh_pool_and_cut_change_little() {
    let base = coefficients(&solve(30.0, "default", None));
    let fine = coefficients(&solve(30.0, "fine", None));
    let pool = coefficients(&solve(30.0, "default", Some(10.0)));
    let cut = coefficients(
        &FemNlSolver::with_cut(1.25)
            .solve(&scenario("planar", 30.0, "default", None), &mut NoProgress)
            .expect("the nonlinear entry solves with the cut at 1.25 |ST|"),
    );
    for k in 0..3 {
        for (what, other) in [
            ("default → fine", fine),
            ("pool × 2", pool),
            ("cut 1.25", cut),
        ] {
            let d = other[k] / base[k] - 1.0;
            assert!(d.abs() < 5e-3, "quantity {k}: {what} {d:+.4}");
        }
    }
}

/// Across its range the iteration converges to ε = 1e-4 (measured at default resolution:
/// planar 10° in 37 on the fine mesh after the default one folds its first keel element,
/// 12° 35, 15° 35, 25° 22, 35° 18, 45° 27, 50° 28, 55° 23 on the fine mesh, 60° 25, 70° 25, 75° 26,
/// 78° 17, 81° 19 (the last two with the jet cut at 1.1 |ST|); cone 15° 37, 17.5° 43, 20°
/// 34, 30° 17, 45° 37, 65° 29, 70° 29, 75° 21, 80° 21), and the energy balances, work =
/// kinetic + jet, to 0.5 % everywhere (measured: planar 10° +0.11 %, 12° +0.14 %, 15°
/// +0.08 %, 25° −0.02 %, 35° −0.04 %, 45° −0.04 %, 55°–70° −0.02 to −0.04 %, 75°–81°
/// −0.01 %; cone 15° +0.17 %, 17.5° +0.10 %, 20° +0.05 %, 30° −0.04 %, 45° +0.01 %, 65°–80°
/// −0.03 to 0.00 %). Before the meshes were graded toward the spray root where the jet is
/// thin, the balance was off by +4.1 % (planar 12°), +0.75 % (15°), +4.1 % (cone 15°),
/// +2.4 % (cone 17.5°). From 45° the peak pressure is at the keel (z_max/(Vt) = −1). The
/// force also obeys the momentum theorem (M1) of `nonlinear/wall.rs`, an independent check
/// of the pressure integration: within 0.074 % over the range at every resolution.
#[test]
fn converges_across_its_range_with_energy_and_momentum_balanced() {
    for (geometry, beta) in [
        ("planar", 10.0),
        ("planar", 12.0),
        ("planar", 15.0),
        ("planar", 25.0),
        ("planar", 35.0),
        ("planar", 45.0),
        ("planar", 50.0),
        ("planar", 55.0),
        ("planar", 60.0),
        ("planar", 70.0),
        ("planar", 75.0),
        ("planar", 78.0),
        ("planar", 81.0),
        ("axisymmetric", 15.0),
        ("axisymmetric", 17.5),
        ("axisymmetric", 20.0),
        ("axisymmetric", 30.0),
        ("axisymmetric", 45.0),
        ("axisymmetric", 65.0),
        ("axisymmetric", 70.0),
        ("axisymmetric", 75.0),
        ("axisymmetric", 80.0),
    ] {
        let r = FemNlSolver::new()
            .solve(&scenario(geometry, beta, "default", None), &mut NoProgress)
            .unwrap_or_else(|e| panic!("{geometry} {beta}°: {e}"));
        let v = &r.diagnostics.values;
        assert_eq!(v["nonlinear"], 1.0, "{geometry} {beta}°");
        // The scenario's own mesh converges, except where the next finer one is documented
        // to step in (the wedge's 10°, whose first keel element folds, and 55°): a stall
        // elsewhere (the steep angles on meshes graded for thin jets) is a regression.
        let rescued = geometry == "planar" && (beta == 10.0 || beta == 55.0);
        assert_eq!(
            v["mesh_refined"],
            if rescued { 1.0 } else { 0.0 },
            "{geometry} {beta}°: mesh_refined"
        );
        assert!(r.diagnostics.residual.unwrap() < 1e-4, "{geometry} {beta}°");
        let e = v["energy_balance"];
        assert!(e.abs() < 5e-3, "{geometry} {beta}°: energy balance {e:+.4}");
        // The momentum theorem (M1): the wall's pressure force against Φ on the wall and the
        // free surface and the jet's momentum through the cut. Measured over the whole range
        // at every resolution: within 0.074 % (the wedge at 75° on the coarse mesh).
        let m = v["similarity_momentum_balance"];
        assert!(
            m.abs() < 1e-3,
            "{geometry} {beta}°: momentum balance {m:+.5}"
        );
        // The Generalized Wagner thin-jet warning is not this model's.
        assert!(
            !r.diagnostics
                .warnings
                .iter()
                .any(|w| w.contains("not thin")),
            "{geometry} {beta}°: {:?}",
            r.diagnostics.warnings
        );
        if beta >= 45.0 {
            let z = v["peak_pressure_z_m"] / v["penetration_end_m"];
            assert!(
                (z + 1.0).abs() < 1e-2,
                "{geometry} {beta}°: peak at z/(Vt) = {z:.4}"
            );
        }
    }
}

/// The ends of the range on the coarse mesh (the TUI's and the fast sweeps' resolution):
/// converged, and within 1 % of the default mesh's C_p,max and force (measured: planar 10°
/// +0.09 %, +0.07 % (the coarse mesh folds, the default one solves it); 75° +0.01 %,
/// +0.05 %; 81° +0.00 %, +0.03 %; cone 15° −0.01 %, −0.03 % (the coarse mesh stalls);
/// 65° +0.00 %, −0.01 %; the cone at 70° and 80° stalls on the coarse mesh and is the
/// default mesh's solution).
#[test]
fn the_ends_of_the_range_converge_on_the_coarse_mesh() {
    for (geometry, beta) in [
        ("planar", 10.0),
        ("planar", 75.0),
        ("planar", 81.0),
        ("axisymmetric", 15.0),
        ("axisymmetric", 65.0),
        ("axisymmetric", 70.0),
        ("axisymmetric", 80.0),
    ] {
        let (coarse, default) = (
            solve_at(geometry, beta, "coarse"),
            solve_at(geometry, beta, "default"),
        );
        assert_eq!(coarse.diagnostics.values["nonlinear"], 1.0);
        let (c, d) = (coefficients(&coarse), coefficients(&default));
        for k in [0, 2] {
            let dev = c[k] / d[k] - 1.0;
            assert!(
                dev.abs() < 1e-2,
                "{geometry} {beta}° quantity {k}: coarse vs default {dev:+.4}"
            );
        }
    }
}

/// The peak pressure at the keel (from 45° up), mesh-converged: default → fine changes
/// C_p,max and the force by less than 0.5 % at the top of the range (measured: wedge 75°
/// −0.00 %, −0.03 %; 81° −0.00 %, −0.00 %; cone 70° and 80° 0.00 %, +0.00 %). The keel is a
/// corner of the flow where the relative velocity vanishes like r^{λ−1}, λ → 1 as β → 90°,
/// which the elements cannot carry: the wall interpolant's own value at the keel moved by
/// −0.83 % (wedge 75°), −1.8 % (81°) and −6.8 % (cone 80°) from default to fine, and was 11 %
/// (wedge 80°) and 36 % (cone 80°) below the stagnation value now reported there. At 45°,
/// where λ − 1 = 1/3, the two methods agree: the keel's stagnation value and the wall
/// interpolant's at the next sample, 2e-4 ζ away, within 0.5 % (measured −0.08 %).
#[test]
fn the_keel_pressure_converges_with_the_mesh() {
    for (geometry, beta) in [
        ("planar", 75.0),
        ("planar", 81.0),
        ("axisymmetric", 70.0),
        ("axisymmetric", 80.0),
    ] {
        let (default, fine) = (
            solve_at(geometry, beta, "default"),
            solve_at(geometry, beta, "fine"),
        );
        let (d, f) = (coefficients(&default), coefficients(&fine));
        assert!(
            (d[1] + 1.0).abs() < 1e-9,
            "{geometry} {beta}°: peak not at the keel"
        );
        for k in [0, 2] {
            let dev = f[k] / d[k] - 1.0;
            assert!(
                dev.abs() < 5e-3,
                "{geometry} {beta}° quantity {k}: default → fine {dev:+.4}"
            );
        }
    }
    let r = solve(45.0, "default", None);
    let (keel, next) = (&r.body_pressure[0], &r.body_pressure[1]);
    assert!(
        keel.r_m == 0.0
            && next.r_m > 0.0
            && next.r_m < 1e-3 * r.diagnostics.values["penetration_end_m"]
    );
    let dev = next.p_pa / keel.p_pa - 1.0;
    assert!(
        dev.abs() < 5e-3,
        "45°: wall interpolant next to the keel {dev:+.4}"
    );
}

/// Outside its range `fem` reports the Generalized Wagner solution, says so, and marks
/// it (`nonlinear` = 0); a cap too small for ε gives `SolverError::Failed` with the
/// diagnostics of how far it got; cancelling returns within 100 ms.
#[test]
fn fallback_failure_and_cancellation() {
    let r = FemNlSolver::new()
        .solve(&scenario("planar", 85.0, "default", None), &mut NoProgress)
        .unwrap();
    assert_eq!(r.solver, "fem");
    assert_eq!(r.diagnostics.values["nonlinear"], 0.0);
    assert!(r.diagnostics.warnings.iter().any(|w| w.contains("outside")));
    assert!(r
        .diagnostics
        .warnings
        .iter()
        .any(|w| w.contains("not thin")));

    match FemNlSolver::with_iteration(1e-10, 3)
        .solve(&scenario("planar", 30.0, "default", None), &mut NoProgress)
    {
        Err(SolverError::Failed {
            diagnostics,
            message,
            ..
        }) => {
            assert!(message.contains("did not converge"), "{message}");
            assert_eq!(diagnostics.iterations, 3);
            assert!(diagnostics.residual.unwrap() > 1e-10);
        }
        other => panic!("expected Failed, got {other:?}"),
    }

    for cancel_at in [2usize, 10] {
        let mut calls = 0;
        let mut asked: Option<Instant> = None;
        let mut progress = |_f: f64| {
            calls += 1;
            if calls >= cancel_at {
                asked.get_or_insert_with(Instant::now);
                false
            } else {
                true
            }
        };
        let result =
            FemNlSolver::new().solve(&scenario("planar", 30.0, "default", None), &mut progress);
        let elapsed = asked.expect("cancel was requested").elapsed();
        assert_eq!(
            result,
            Err(SolverError::Cancelled),
            "cancel at call {cancel_at}"
        );
        assert!(elapsed < Duration::from_millis(100), "{elapsed:?}");
    }
}

/// A free-fall entry with gravity through `fem` gives a complete, consistent report: the
/// nonlinear coefficients drive the quasi-similar march, the profile is the nonlinear free
/// surface with the jet up to the cut, the wall pressure peaks where the profile does.
#[test]
fn free_fall_report_is_complete() {
    let s = ScenarioSpec {
        geometry: Some("planar".into()),
        deadrise_deg: Some(30.0),
        ..Default::default()
    }
    .resolve()
    .unwrap();
    let r = FemNlSolver::new().solve(&s, &mut NoProgress).unwrap();
    r.check_consistency().unwrap();
    let v = &r.diagnostics.values;
    assert_eq!(r.solver, "fem");
    assert_eq!(v["nonlinear"], 1.0);
    assert!(r.history.len() >= 20 && r.history[0].t_s == 0.0);
    assert!(r.history.last().unwrap().velocity_m_s < r.history[0].velocity_m_s);
    assert!(r.splash_height_m > 0.0 && r.free_surface.len() > 20 && r.body_pressure.len() > 10);
    let profile_max = r.body_pressure.iter().map(|p| p.p_pa).fold(0.0, f64::max);
    assert!((v["peak_pressure_pa"] / profile_max - 1.0).abs() < 1e-12);
    assert_eq!(v["free_surface_tolerance_eps"], 1e-4);
}

/// Where the jet is cut does not matter: moving the cut from 1.2 |ST| (the Generalized
/// Wagner spray root's distance from the keel) to 1.15 |ST| at 20° (a thin jet) and to
/// 1.3 |ST| at 45° (a thick one, peak at the keel) changes C_p,max, z_max/(Vt) and the force
/// by less than 0.5 % (measured +0.14 %, +0.34 %, +0.15 %; −0.00 %, 0.00 %, −0.08 %), to
/// 1.15 |ST| at 75° (where the residual leaves out 4 δ round the cut's corner: 0.00 %,
/// 0.00 %, +0.02 %), and from 1.1 (the default above 75°) to 1.05 |ST| at 80° (0.00 %,
/// 0.00 %, +0.07 %). Limits found: at 20° a cut at 1.25 |ST| stalls at a residual of 1.05e-4
/// and at 1.35 at 7e-4 (the jet there is too thin for the jet block); at 45° a cut at
/// 1.4 |ST| moves the force by −0.55 %; at 75° the start with the cut at 1.25 |ST| or beyond
/// folds; at 77.5° and 80° the cut at 1.2 diverges (the jet's relative speed vanishes before
/// it, `jet_cut_factor`). That the cut really moved is checked too: the reported profile's
/// jet ends where the cut was asked, to 1 % (a solver that ignored the cut would pass the
/// rest).
#[test]
fn the_cut_changes_little_from_thin_to_thick_jets() {
    // The reported profile runs up the jet to the cut, whose corner J is its highest point:
    // J's distance from the keel.
    let jet_end = |r: &SplashReport| {
        let zeta = r.diagnostics.values["penetration_end_m"];
        r.free_surface
            .iter()
            .max_by(|a, b| a.z_m.total_cmp(&b.z_m))
            .map_or(0.0, |p| p.r_m.hypot(p.z_m + zeta))
    };
    for (beta, cut) in [(20.0, 1.15), (45.0, 1.3), (75.0, 1.15), (80.0, 1.05)] {
        let s = scenario("planar", beta, "default", None);
        let near_r = FemNlSolver::new().solve(&s, &mut NoProgress).unwrap();
        let far_r = FemNlSolver::with_cut(cut)
            .solve(&s, &mut NoProgress)
            .unwrap_or_else(|e| panic!("{beta}° with the cut at {cut} |ST|: {e}"));
        // The cut did move, to where it was asked (the default is 1.1 |ST| above 75°).
        let default_cut = if beta > 75.0 { 1.1 } else { 1.2 };
        let moved = jet_end(&far_r) / jet_end(&near_r) / (cut / default_cut) - 1.0;
        assert!(
            moved.abs() < 0.01,
            "{beta}°: the jet's end against the cut {moved:+.4}"
        );
        let (near, far) = (coefficients(&near_r), coefficients(&far_r));
        for k in 0..3 {
            let d = far[k] / near[k] - 1.0;
            assert!(
                d.abs() < 5e-3,
                "{beta}° quantity {k}: default cut → {cut} {d:+.4}"
            );
        }
    }
}

/// The process-wide memo of solutions changes no result: a repeated solve (a hit) and an
/// uncached one equal the first, and a problem that differs only in the pool (a miss, were
/// the memo's key to leave the pool out) equals its own uncached solve.
#[test]
fn the_memo_changes_no_result() {
    let solve_with = |solver: FemNlSolver, pool_m: Option<f64>| {
        solver
            .solve(&scenario("planar", 35.0, "coarse", pool_m), &mut NoProgress)
            .unwrap()
    };
    let first = solve_with(FemNlSolver::new(), None);
    assert_eq!(solve_with(FemNlSolver::new(), None), first);
    assert_eq!(solve_with(FemNlSolver::new().uncached(), None), first);
    let larger = solve_with(FemNlSolver::new(), Some(8.0));
    assert_ne!(coefficients(&larger), coefficients(&first));
    assert_eq!(larger, solve_with(FemNlSolver::new().uncached(), Some(8.0)));
}

/// Where the scenario's mesh does not converge (the wedge at 13° on the coarse mesh), the
/// solution comes from the next finer mesh, says so and marks it (`mesh_refined` = 1); it is
/// that mesh's solution (measured: C_p,max and force −0.008 % and −0.011 % from the
/// default-resolution run, which starts from the default Generalized Wagner solution instead
/// of the coarse one).
#[test]
fn a_stalled_mesh_is_refined_and_says_so() {
    let coarse = solve(13.0, "coarse", None);
    let v = &coarse.diagnostics.values;
    assert_eq!(v["nonlinear"], 1.0);
    assert_eq!(v["mesh_refined"], 1.0);
    assert!(
        coarse
            .diagnostics
            .warnings
            .iter()
            .any(|w| w.contains("coarse mesh") && w.contains("finer")),
        "{:?}",
        coarse.diagnostics.warnings
    );
    let default = solve(13.0, "default", None);
    assert_eq!(default.diagnostics.values["mesh_refined"], 0.0);
    let (d, f) = (coefficients(&coarse), coefficients(&default));
    for k in 0..3 {
        let dev = d[k] / f[k] - 1.0;
        assert!(dev.abs() < 2e-3, "quantity {k}: refined vs fine {dev:+.5}");
    }
    let thirty = solve(30.0, "default", None);
    assert_eq!(thirty.diagnostics.values["mesh_refined"], 0.0);
}

/// A surface that meets ε where the residual is checked can still be wrong: the cone at 70°
/// with the jet cut at 1.25 |ST| converged on the default mesh (residual 3e-5) to a flow
/// whose force was −3.4 ρV⁴t² and whose energy balance was off by +1900 % (with nested
/// dissection ordering the factor; with AMD and the Anderson restart the same attempt no
/// longer converges at all). The energy guard makes such a flow a failed attempt (its
/// decision is unit-tested in `nonlinear::tests`), so what comes back is either a flow that
/// balances and agrees with the default cut's force to 1 %, or a `Failed` error; never the
/// broken flow.
#[test]
fn a_converged_but_unbalanced_flow_is_not_reported() {
    let s = scenario("axisymmetric", 70.0, "default", None);
    let reference = coefficients(&FemNlSolver::new().solve(&s, &mut NoProgress).unwrap());
    match FemNlSolver::with_cut(1.25).solve(&s, &mut NoProgress) {
        Ok(r) => {
            let v = &r.diagnostics.values;
            assert!(
                v["energy_balance"].abs() < 1e-2,
                "{:+.4}",
                v["energy_balance"]
            );
            let d = coefficients(&r)[2] / reference[2] - 1.0;
            assert!(d.abs() < 1e-2, "force against the default cut {d:+.4}");
        }
        Err(SolverError::Failed { diagnostics, .. }) => {
            assert!(diagnostics.residual.is_some_and(f64::is_finite))
        }
        Err(e) => panic!("unexpected {e:?}"),
    }
}

/// The added mass of the body's acceleration (what the free fall's V̇ term uses) tends to
/// the Generalized Wagner model's as β → 0, where the nonlinear surface flattens onto
/// Wagner's line, and stays below it: the added mass is the maximum of 2∫Ψ g − ∫|∇Ψ|² over
/// potentials vanishing on the free surface, so a domain whose Ψ = 0 boundary lies closer to
/// the body has less, and outside the thin jet the nonlinear surface lies below the
/// Generalized Wagner model's line through the spray roots. From the unit-acceleration
/// potential of the converged domain it is 0–5 % below `fem-gwm`'s (measured −3.7 % at the
/// wedge's 12°, −3.0 % at the cone's 15°; −4.4 % at the wedge's 15°, −7.4 % at 30°). Φ's own
/// body impulse, which `fem` took until 2026-12-22, is far off even there (the cone at 20°:
/// 0.54 against 45.6), and an integrand divided by n_η instead of multiplied (1/cos²β:
/// +0.6 % and +4 % against `fem-gwm`) lands above it.
#[test]
fn the_added_mass_tends_to_the_generalized_wagner_one_at_small_deadrise() {
    for (geometry, beta) in [("planar", 12.0), ("axisymmetric", 15.0)] {
        let s = scenario(geometry, beta, "default", None);
        let nonlinear = FemNlSolver::new()
            .solve(&s, &mut NoProgress)
            .expect("fem solves");
        assert_eq!(nonlinear.diagnostics.values["nonlinear"], 1.0);
        let gwm = solver_fem::FemSolver::new()
            .solve(&s, &mut NoProgress)
            .expect("fem-gwm solves");
        let (a, b) = (
            nonlinear.diagnostics.values["added_mass_coefficient"],
            gwm.diagnostics.values["added_mass_coefficient"],
        );
        eprintln!("{geometry} {beta}°: C_m {a:.4} against fem-gwm's {b:.4}");
        assert!(
            (-0.05..0.0).contains(&(a / b - 1.0)),
            "{geometry} {beta}°: added mass {a} against fem-gwm's {b}"
        );
    }
}

/// The edge sheet (src/nonlinear/sheet.rs): the flux of the similarity flow's jet through the
/// hand's edge's station, from the surface velocity of (N4)–(N5), against the volume it leaves
/// past the station (the surface's geometry) plus what went out through the cut (the cut's FEM
/// flux, through the motion): within 3 % on the coarse mesh (measured −2.30 % at 20°, −0.14 %
/// at 30°, +0.36 %, +0.59 %, +0.22 % at 45°, 60°, 80°, the cone at 30° −1.87 %; the thin jet's
/// uniform profile in (S1) is what misses at the thinner jets). The water relative to the body
/// runs along the wall (within 4°), the edge reaches the jet block before the root reaches the
/// edge, and the Generalized Wagner solution below the range, which has no jet along the wall,
/// reports no sheet.
#[test]
fn the_edge_sheet_keeps_its_volume() {
    for (geometry, beta) in [
        ("planar", 20.0),
        ("planar", 30.0),
        ("planar", 45.0),
        ("planar", 60.0),
        ("planar", 80.0),
        ("axisymmetric", 30.0),
    ] {
        let r = solve_at(geometry, beta, "coarse");
        let v = &r.diagnostics.values;
        let what = format!("{geometry} {beta}°");
        let balance = v["sheet_volume_balance_rel"];
        eprintln!("{what}: sheet volume balance {:+.3} %", 100.0 * balance);
        assert!(
            balance.abs() < 0.03,
            "{what}: sheet volume balance {balance}"
        );
        let (speed, angle) = (v["sheet_speed_m_s"], v["sheet_angle_deg"].to_radians());
        let speed_v = scenario(geometry, beta, "coarse", None).entry_speed_m_s();
        let relative = (speed * angle.sin() + speed_v).atan2(speed * angle.cos());
        assert!(
            (relative.to_degrees() - beta).abs() < 4.0,
            "{what}: the sheet's relative velocity at {}°",
            relative.to_degrees()
        );
        // The edge reaches the jet block's first station (past the root's turn) before the
        // root reaches the edge, which ends the entry.
        let end = v["sheet_end_time_s"];
        assert!(
            end < r.entry_duration_s,
            "{what}: window ends at {end} s, entry at {} s",
            r.entry_duration_s
        );
        assert!(v["sheet_thickness_m"] > 0.0, "{what}");
    }
    let gw = solve_at("planar", 5.0, "coarse");
    assert!(
        !gw.diagnostics.values.contains_key("sheet_speed_m_s"),
        "the Generalized Wagner solution has no jet along the wall"
    );
}

/// Wagner's limit of the sheet: in the thin jet the water runs along the wall at twice the
/// spray root's speed relative to the body, 2ċ with ċ = k V/tan β (k = π/2 wedge, 4/π cone),
/// exactly as β → 0. The edge sheet's velocity relative to the body against it (coarse,
/// constant speed): wedge +0.35 %, +1.29 %, +3.68 % at 12°, 20°, 30° (on the default mesh
/// +0.13 % at 10°, +0.29 %, +1.21 %, +3.64 %), cone +0.95 % and +5.08 % at 15° and 30°: the
/// excess shrinks as β falls, as the nonlinear flow's departure from Wagner does, and the
/// relative flow's direction meets the wall's (12.16° at 12°).
#[test]
fn the_edge_sheet_tends_to_wagners_jet_at_small_deadrise() {
    let relative = |geometry: &str, beta: f64| {
        let r = solve_at(geometry, beta, "coarse");
        let v = &r.diagnostics.values;
        let speed_v = scenario(geometry, beta, "coarse", None).entry_speed_m_s();
        let (u, a) = (v["sheet_speed_m_s"], v["sheet_angle_deg"].to_radians());
        let rel = [u * a.cos(), u * a.sin() + speed_v];
        let k = if geometry == "planar" {
            std::f64::consts::FRAC_PI_2
        } else {
            4.0 / std::f64::consts::PI
        };
        let c_dot = k * speed_v / beta.to_radians().tan();
        let excess = rel[0].hypot(rel[1]) / (2.0 * c_dot) - 1.0;
        eprintln!("{geometry} {beta}°: relative speed / 2ċ − 1 = {excess:+.5}");
        (excess, rel[1].atan2(rel[0]).to_degrees())
    };
    let (e12, angle12) = relative("planar", 12.0);
    let (e20, _) = relative("planar", 20.0);
    let (e30, _) = relative("planar", 30.0);
    assert!(0.0 < e12 && e12 < 5e-3, "wedge 12°: {e12}");
    assert!(
        e12 < e20 && e20 < e30 && e30 < 0.05,
        "wedge: {e12}, {e20}, {e30}"
    );
    assert!(
        (angle12 - 12.0).abs() < 0.5,
        "wedge 12°: relative flow at {angle12}°"
    );
    let (c15, _) = relative("axisymmetric", 15.0);
    let (c30, _) = relative("axisymmetric", 30.0);
    assert!(0.0 < c15 && c15 < 0.015 && c15 < c30, "cone: {c15}, {c30}");
}
