//! The study's sweep: one plan solved at several deadrise angles, each splash relative to a
//! reference angle (80°, or the largest angle swept).
//!
//! What stays fixed while β varies changes the trend, and the study does not say; so a sweep
//! names it, [`Hold`]:
//!
//! - `half-width` (the default): the nose's half-width at its edge, c = L cos β, the width of
//!   water the hands strike, is the plan's for every β (L = c / cos β);
//! - `wall-length`: the wall L is the plan's (the nose enters to a depth that grows as sin β);
//! - `depth`: the penetration of the nose at the end of the entry stage (the solver's own, so
//!   L is found by iteration) is the plan's.
//!
//! The mass, the speed and everything else stay as the plan has them. The held value is the
//! plan's; when some swept angle would need a wall length outside what a scenario allows
//! (0.01–1 m, and at most a fifth of the pool), it is moved to the nearest value every angle
//! allows, and [`Held::note`] says so.

use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use splashlab_api::{
    fields, DeadriseAngle, Named, NoProgress, ScenarioError, Solver, SolverError, SplashReport,
};

use crate::plan::{EntryPlan, PlanError};

/// What a sweep holds fixed while β varies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum Hold {
    /// c = L cos β, the nose's half-width at its edge.
    #[default]
    HalfWidth,
    /// L, the wall length.
    WallLength,
    /// ζ_end, the penetration at the end of the entry stage.
    Depth,
}

impl Named for Hold {
    const ALL: &'static [Hold] = &[Hold::HalfWidth, Hold::WallLength, Hold::Depth];
    fn name(self) -> &'static str {
        match self {
            Hold::HalfWidth => "half-width",
            Hold::WallLength => "wall-length",
            Hold::Depth => "depth",
        }
    }
}

impl Hold {
    pub fn name(self) -> &'static str {
        <Self as Named>::name(self)
    }
    /// What is held, in words: "the nose's half-width c = L cos β".
    pub fn quantity(self) -> &'static str {
        match self {
            Hold::HalfWidth => "the nose's half-width c = L cos β",
            Hold::WallLength => "the wall length L",
            Hold::Depth => "the penetration at the end of the entry stage",
        }
    }
    /// How much of a nose of wall length L at β the held quantity is, as far as geometry says
    /// (for depth: L sin β / k, with the wetting factor k between 1 and π/2; these are its bounds,
    /// (sin β / (π/2), sin β)).
    fn per_wall_length(self, beta: DeadriseAngle) -> (f64, f64) {
        let b = beta.radians();
        match self {
            Hold::HalfWidth => (b.cos(), b.cos()),
            Hold::WallLength => (1.0, 1.0),
            Hold::Depth => (b.sin() / std::f64::consts::FRAC_PI_2, b.sin()),
        }
    }
}

/// The held quantity and its value in a sweep.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Held {
    pub hold: Hold,
    /// The value every row holds, m.
    pub value_m: f64,
    /// The plan's own value, m (equal to `value_m` unless it had to be moved).
    pub plan_value_m: f64,
    /// Why the value differs from the plan's, if it does.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
}

impl Held {
    /// "half-width held: the nose's half-width c = L cos β = 39.9 mm for every β".
    pub fn describe(&self) -> String {
        let mut t = format!(
            "{} held: {} = {:.1} mm for every β",
            self.hold.name(),
            self.hold.quantity(),
            self.value_m * 1e3
        );
        if let Some(n) = &self.note {
            t.push_str(&format!(" ({n})"));
        }
        t
    }
}

/// One row of a sweep. `splash_percent` is relative to the row at `reference_deg`.
#[derive(Debug, Clone, Serialize)]
pub struct SweepRow {
    pub deadrise_deg: f64,
    /// The crest height: the highest point of the free surface above the undisturbed level
    /// during the hand entry, the cut thin jet excluded (the spray root, taken on the hand).
    pub splash_height_m: f64,
    pub splash_percent: f64,
    /// The cut jet flown ballistically (no air drag, no break-up): an upper bound.
    pub jet_apex_m: f64,
    pub splash_volume: f64,
    pub entry_duration_s: f64,
    pub peak_force_n: f64,
    pub final_velocity_m_s: f64,
    pub reference_deg: f64,
    /// What the sweep holds while β varies.
    pub hold: Hold,
    /// The nose solved at this angle.
    pub wall_length_m: f64,
    /// The wetted half-width and the penetration at the end of the entry stage (the report's).
    pub final_half_width_m: f64,
    pub final_penetration_m: f64,
    /// The sheet of water crossing the hand's edge, flux-weighted: its speed and ballistic apex
    /// (an upper bound), where the solver reports one (a jet along the wall: `fem` in its
    /// nonlinear range, `fem-td`).
    pub sheet_speed_m_s: Option<f64>,
    pub sheet_apex_m: Option<f64>,
}

/// A failure in a sweep.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SweepError {
    /// The solver failed at one angle.
    #[error("at deadrise {deg}°: {error}")]
    Solver { deg: f64, error: Box<SolverError> },
    /// The held value cannot be held (a nose outside the scenario's ranges).
    #[error(transparent)]
    Invalid(#[from] PlanError),
}

impl From<ScenarioError> for SweepError {
    fn from(e: ScenarioError) -> Self {
        SweepError::Invalid(e.into())
    }
}

/// The reference angle of a sweep: 80° when swept, else the largest angle.
pub fn reference_angle(angles: &[DeadriseAngle]) -> Option<DeadriseAngle> {
    angles
        .iter()
        .copied()
        .find(|a| a.degrees() == 80.0)
        .or_else(|| {
            angles
                .iter()
                .copied()
                .reduce(|m, a| if a > m { a } else { m })
        })
}

/// The wall lengths a scenario of this plan allows, m.
fn wall_length_range(plan: &EntryPlan) -> (f64, f64) {
    let pool = plan.scenario().pool();
    // The scenario needs a pool at least 5 L deep and wide.
    let max = fields::WALL_LENGTH
        .max
        .min(pool.depth_m / 5.0)
        .min(pool.half_width_m / 5.0);
    (fields::WALL_LENGTH.min, max)
}

fn solve_at(
    solver: &dyn Solver,
    plan: &EntryPlan,
    beta: DeadriseAngle,
    wall_length_m: f64,
) -> Result<SplashReport, SweepError> {
    let p = plan.with_nose(beta, wall_length_m)?;
    solver
        .solve(p.scenario(), &mut NoProgress)
        .map_err(|error| SweepError::Solver {
            deg: beta.degrees(),
            error: Box::new(error),
        })
}

fn final_penetration(r: &SplashReport) -> f64 {
    r.final_state().map(|h| h.penetration_m).unwrap_or(0.0)
}

/// The value `hold` keeps for `plan` over `angles`: the plan's own (for depth, its penetration at
/// the end of the entry stage by `solver`: one solve), moved into the range every angle allows.
pub fn held_value(
    solver: &dyn Solver,
    plan: &EntryPlan,
    hold: Hold,
    angles: &[DeadriseAngle],
) -> Result<Held, SweepError> {
    if let Some(held) = geometric_held_value(plan, hold, angles) {
        return held;
    }
    let s = plan.scenario();
    let depth = final_penetration(&solve_at(solver, plan, s.deadrise(), s.wall_length_m())?);
    fit_held(plan, hold, depth, angles)
}

/// [`held_value`] for the holds geometry alone decides (the half-width, the wall length), with
/// no solver: what a front end that draws its chart point by point (the terminal UI) holds.
/// `None` for a depth hold, whose penetration is the solver's.
pub fn geometric_held_value(
    plan: &EntryPlan,
    hold: Hold,
    angles: &[DeadriseAngle],
) -> Option<Result<Held, SweepError>> {
    let s = plan.scenario();
    let (l, beta) = (s.wall_length_m(), s.deadrise());
    let plan_value_m = match hold {
        Hold::HalfWidth => l * beta.radians().cos(),
        Hold::WallLength => l,
        Hold::Depth => return None,
    };
    Some(fit_held(plan, hold, plan_value_m, angles))
}

/// The plan's value of `hold`, moved into the range every angle of `angles` allows.
fn fit_held(
    plan: &EntryPlan,
    hold: Hold,
    plan_value_m: f64,
    angles: &[DeadriseAngle],
) -> Result<Held, SweepError> {
    let (l_min, l_max) = wall_length_range(plan);
    // value / per_wall_length must lie in [l_min, l_max] at every angle.
    let lo = angles
        .iter()
        .map(|&b| l_min * hold.per_wall_length(b).1)
        .fold(0.0, f64::max);
    let hi = angles
        .iter()
        .map(|&b| l_max * hold.per_wall_length(b).0)
        .fold(f64::INFINITY, f64::min);
    if lo.is_nan() || hi.is_nan() || lo > hi {
        return Err(ScenarioError::new(
            "hold",
            hold.name(),
            format!(
                "no {} fits every swept angle with a wall length of {l_min}–{l_max} m; sweep fewer \
                 angles or a larger pool",
                hold.quantity()
            ),
        )
        .into());
    }
    let value_m = plan_value_m.clamp(lo, hi);
    let note = (value_m != plan_value_m).then(|| {
        format!(
            "the plan's {:.2} mm would need a wall length outside {l_min}–{l_max} m at some swept \
             angle",
            plan_value_m * 1e3
        )
    });
    Ok(Held {
        hold,
        value_m,
        plan_value_m,
        note,
    })
}

/// The plan at `beta` with `held`'s geometric quantity kept, for a live chart that solves point
/// by point (the terminal UI): the half-width or the wall length. A depth hold needs the solver
/// (the penetration is the solver's): `None`; use [`sweep_held`].
pub fn plan_at(
    plan: &EntryPlan,
    held: &Held,
    beta: DeadriseAngle,
) -> Option<Result<EntryPlan, PlanError>> {
    let wall = match held.hold {
        Hold::HalfWidth => held.value_m / beta.radians().cos(),
        Hold::WallLength => held.value_m,
        Hold::Depth => return None,
    };
    Some(plan.with_nose(beta, wall))
}

/// Relative tolerance on the held penetration of a depth sweep.
pub const DEPTH_TOLERANCE: f64 = 1e-4;
const DEPTH_ITERATIONS: usize = 8;

/// The report at `beta` with the held quantity at `held`'s value.
fn solve_held(
    solver: &dyn Solver,
    plan: &EntryPlan,
    beta: DeadriseAngle,
    held: &Held,
) -> Result<SplashReport, SweepError> {
    let (l_min, l_max) = wall_length_range(plan);
    match held.hold {
        Hold::HalfWidth => solve_at(solver, plan, beta, held.value_m / beta.radians().cos()),
        Hold::WallLength => solve_at(solver, plan, beta, held.value_m),
        Hold::Depth => {
            // ζ_end is proportional to L for a self-similar entry at constant speed, nearly so in
            // free fall: rescale L until the solver's penetration is the held one.
            let d = held.value_m;
            let mut l = (d * 1.2 / beta.radians().sin()).clamp(l_min, l_max);
            for _ in 0..DEPTH_ITERATIONS {
                let r = solve_at(solver, plan, beta, l)?;
                let zeta = final_penetration(&r);
                if (zeta / d - 1.0).abs() <= DEPTH_TOLERANCE {
                    return Ok(r);
                }
                if zeta <= 0.0 {
                    break;
                }
                l = (l * d / zeta).clamp(l_min, l_max);
            }
            Err(ScenarioError::new(
                "hold",
                format!("depth {:.2} mm at β = {}°", d * 1e3, beta.degrees()),
                format!(
                    "the {} solver's penetration did not reach it with a wall length of \
                     {l_min}–{l_max} m",
                    solver.name()
                ),
            )
            .into())
        }
    }
}

/// Solves `plan` at every angle with `hold` (the plan's value; see [`held_value`]), in parallel;
/// `tick` is called after each angle.
pub fn sweep_rows(
    solver: &dyn Solver,
    plan: &EntryPlan,
    angles: &[DeadriseAngle],
    hold: Hold,
    tick: &(dyn Fn() + Sync),
) -> Result<(Held, Vec<SweepRow>), SweepError> {
    let held = held_value(solver, plan, hold, angles)?;
    let rows = sweep_held(solver, plan, angles, &held, tick)?;
    Ok((held, rows))
}

/// Solves `plan` at every angle with the held quantity at `held`'s value (a value chosen for
/// another plan: the mass comparison holds the same nose).
pub fn sweep_held(
    solver: &dyn Solver,
    plan: &EntryPlan,
    angles: &[DeadriseAngle],
    held: &Held,
    tick: &(dyn Fn() + Sync),
) -> Result<Vec<SweepRow>, SweepError> {
    let reports: Vec<(DeadriseAngle, SplashReport)> = angles
        .par_iter()
        .map(|&b| {
            let r = solve_held(solver, plan, b, held);
            tick();
            r.map(|r| (b, r))
        })
        .collect::<Result<_, _>>()?;
    let Some(reference) = reference_angle(angles) else {
        return Ok(Vec::new());
    };
    let ref_height = reports
        .iter()
        .find(|(b, _)| *b == reference)
        .map(|(_, r)| r.splash_height_m)
        .unwrap_or(f64::NAN);
    let wall = |b: DeadriseAngle, r: &SplashReport| match held.hold {
        Hold::HalfWidth => held.value_m / b.radians().cos(),
        Hold::WallLength => held.value_m,
        // The depth sweep's wall is found by iteration; the report's end state gives it back.
        Hold::Depth => r
            .final_state()
            .map(|h| h.wetted_half_width_m / b.radians().cos())
            .unwrap_or(f64::NAN),
    };
    Ok(reports
        .into_iter()
        .map(|(b, r)| SweepRow {
            deadrise_deg: b.degrees(),
            splash_height_m: r.splash_height_m,
            splash_percent: if ref_height > 0.0 {
                r.splash_height_m / ref_height * 100.0
            } else {
                0.0
            },
            jet_apex_m: r.jet_apex_m,
            splash_volume: r.splash_volume,
            entry_duration_s: r.entry_duration_s,
            peak_force_n: r.history.iter().map(|h| h.force_n).fold(0.0, f64::max),
            final_velocity_m_s: r.history.last().map(|h| h.velocity_m_s).unwrap_or(f64::NAN),
            reference_deg: reference.degrees(),
            hold: held.hold,
            wall_length_m: wall(b, &r),
            final_half_width_m: r
                .final_state()
                .map(|h| h.wetted_half_width_m)
                .unwrap_or(0.0),
            final_penetration_m: final_penetration(&r),
            sheet_speed_m_s: r.diagnostics.values.get("sheet_speed_m_s").copied(),
            sheet_apex_m: r.diagnostics.values.get("sheet_apex_m").copied(),
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plan::{PlanInput, PlanSpec};
    use crate::study::STUDY_ANGLES_DEG;
    use solver_analytic::AnalyticSolver;

    fn angles(d: &[f64]) -> Vec<DeadriseAngle> {
        d.iter()
            .map(|&x| DeadriseAngle::from_degrees(x).unwrap())
            .collect()
    }

    fn plan(pattern: &str, motion: Option<&str>) -> EntryPlan {
        let mut explicit = PlanSpec {
            pattern: Some(pattern.into()),
            ..Default::default()
        };
        explicit.physical.motion = motion.map(str::to_string);
        PlanInput {
            explicit,
            ..Default::default()
        }
        .resolve()
        .unwrap()
    }

    #[test]
    fn percentages_are_relative_to_80_or_the_largest_angle() {
        let solver = AnalyticSolver::wagner();
        let plan = EntryPlan::default();
        let (_, rows) = sweep_rows(
            &solver,
            &plan,
            &angles(&[4.0, 80.0, 30.0]),
            Hold::HalfWidth,
            &|| {},
        )
        .unwrap();
        let at = |d: f64| rows.iter().find(|r| r.deadrise_deg == d).unwrap();
        assert_eq!(at(80.0).splash_percent, 100.0);
        assert!(
            (at(30.0).splash_percent - at(30.0).splash_height_m / at(80.0).splash_height_m * 100.0)
                .abs()
                < 1e-12
        );
        let (_, rows) = sweep_rows(
            &solver,
            &plan,
            &angles(&[4.0, 45.0, 20.0]),
            Hold::WallLength,
            &|| {},
        )
        .unwrap();
        assert!(rows.iter().all(|r| r.reference_deg == 45.0));
        // Each row is the solver's own result at that angle and wall length.
        let b = angles(&[20.0])[0];
        let direct = solver
            .solve(
                &plan
                    .scenario()
                    .with(|s| s.deadrise_deg = Some(20.0))
                    .unwrap(),
                &mut NoProgress,
            )
            .unwrap();
        let row = rows.iter().find(|r| r.deadrise_deg == b.degrees()).unwrap();
        assert_eq!(row.splash_height_m, direct.splash_height_m);
    }

    #[test]
    fn under_half_width_hold_every_entry_ends_at_the_held_half_width() {
        let solver = AnalyticSolver::wagner();
        for p in ["flat", "pointed"] {
            let plan = plan(p, None);
            let (held, rows) = sweep_rows(
                &solver,
                &plan,
                &angles(&STUDY_ANGLES_DEG),
                Hold::HalfWidth,
                &|| {},
            )
            .unwrap();
            let s = plan.scenario();
            assert_eq!(
                held.value_m,
                s.wall_length_m() * s.deadrise().radians().cos()
            );
            for r in &rows {
                assert!(
                    (r.final_half_width_m / held.value_m - 1.0).abs() < 1e-9,
                    "{p} at {}°: c_end {} vs {}",
                    r.deadrise_deg,
                    r.final_half_width_m,
                    held.value_m
                );
            }
            // Monotone in β (c tan β (1 − 1/k) for Wagner's cone).
            assert!(rows
                .windows(2)
                .all(|w| w[1].splash_height_m > w[0].splash_height_m));
        }
        // At constant speed the crest is Wagner's closed form (1 − 1/k) c tan β, k = 4/π (cone):
        // the held c and nothing else sets it.
        let plan = plan("cupped", Some("constant-velocity"));
        let (held, rows) = sweep_rows(
            &solver,
            &plan,
            &angles(&STUDY_ANGLES_DEG),
            Hold::HalfWidth,
            &|| {},
        )
        .unwrap();
        let k = 4.0 / std::f64::consts::PI;
        for r in &rows {
            let wagner = (1.0 - 1.0 / k) * held.value_m * r.deadrise_deg.to_radians().tan();
            assert!(
                (r.splash_height_m / wagner - 1.0).abs() < 1e-6,
                "{}°: {} vs {wagner}",
                r.deadrise_deg,
                r.splash_height_m
            );
        }
    }

    #[test]
    fn under_wall_length_hold_every_nose_has_the_plans_wall() {
        let solver = AnalyticSolver::wagner();
        let plan = plan("pointed", None);
        let (held, rows) = sweep_rows(
            &solver,
            &plan,
            &angles(&STUDY_ANGLES_DEG),
            Hold::WallLength,
            &|| {},
        )
        .unwrap();
        assert_eq!(held.value_m, plan.scenario().wall_length_m());
        for r in &rows {
            assert_eq!(r.wall_length_m, held.value_m);
            let c = held.value_m * r.deadrise_deg.to_radians().cos();
            assert!((r.final_half_width_m / c - 1.0).abs() < 1e-9);
        }
    }

    #[test]
    fn under_depth_hold_every_entry_ends_at_the_held_penetration() {
        let solver = AnalyticSolver::wagner();
        for motion in [Some("constant-velocity"), None] {
            // Cupped hands' penetration (about 16 mm) fits every angle's wall range: 9.9–44 mm.
            let plan = plan("cupped", motion);
            let (held, rows) = sweep_rows(
                &solver,
                &plan,
                &angles(&STUDY_ANGLES_DEG),
                Hold::Depth,
                &|| {},
            )
            .unwrap();
            assert!(held.note.is_none(), "{held:?}");
            for r in &rows {
                assert!(
                    (r.final_penetration_m / held.value_m - 1.0).abs() <= DEPTH_TOLERANCE,
                    "{motion:?} at {}°: ζ_end {} vs {}",
                    r.deadrise_deg,
                    r.final_penetration_m,
                    held.value_m
                );
            }
            // Wagner: h = (k − 1) ζ_end, the same at every β when ζ_end is held.
            let h0 = rows[0].splash_height_m;
            assert!(rows
                .iter()
                .all(|r| (r.splash_height_m / h0 - 1.0).abs() < 1e-3));
        }
    }

    #[test]
    fn a_held_value_no_angle_allows_is_moved_and_said() {
        // Flat hands' penetration (about 2 mm) is too shallow for an 80° nose of at least 1 cm.
        let solver = AnalyticSolver::wagner();
        let plan = plan("flat", None);
        let held = held_value(&solver, &plan, Hold::Depth, &angles(&STUDY_ANGLES_DEG)).unwrap();
        assert!(held.plan_value_m < 0.003, "{held:?}");
        assert!(held.value_m > held.plan_value_m);
        assert!(held.describe().contains("outside"), "{}", held.describe());
        // Every angle is then solvable, and holds the moved value.
        let rows = sweep_held(&solver, &plan, &angles(&STUDY_ANGLES_DEG), &held, &|| {}).unwrap();
        assert!(rows
            .iter()
            .all(|r| (r.final_penetration_m / held.value_m - 1.0).abs() <= DEPTH_TOLERANCE));
    }

    /// The held value must fit a wall length every swept angle allows, and a scenario needs a
    /// pool at least 5 L deep and wide: in a 0.6 m pool no nose is longer than 0.12 m, so the
    /// flat hands' half-width c, held, would need L = c/cos 80° ≈ 0.23 m at 80° and is moved to
    /// 0.12 m × cos 80°; in the default 5 m pool it is kept.
    #[test]
    fn the_pool_bounds_the_held_half_width() {
        let angles = angles(&STUDY_ANGLES_DEG);
        let in_pool = |size: Option<f64>| {
            let mut explicit = PlanSpec {
                pattern: Some("flat".into()),
                ..Default::default()
            };
            explicit.physical.pool_depth_m = size;
            explicit.physical.pool_half_width_m = size;
            PlanInput {
                explicit,
                ..Default::default()
            }
            .resolve()
            .unwrap()
        };
        let small = in_pool(Some(0.6));
        let held = geometric_held_value(&small, Hold::HalfWidth, &angles)
            .unwrap()
            .unwrap();
        let s = small.scenario();
        let c = s.wall_length_m() * s.deadrise().radians().cos();
        assert!((held.plan_value_m - c).abs() < 1e-15, "{held:?}");
        let expected = 0.6 / 5.0 * 80f64.to_radians().cos();
        assert!((held.value_m - expected).abs() < 1e-12, "{held:?}");
        assert!(held.note.is_some());
        let roomy = in_pool(None);
        let held = geometric_held_value(&roomy, Hold::HalfWidth, &angles)
            .unwrap()
            .unwrap();
        assert_eq!(
            (held.value_m, held.note.is_some()),
            (held.plan_value_m, false)
        );
    }

    /// The depth a nose of wall length L reaches at β lies between L sin β/(π/2) and L sin β
    /// (the wetting factor k between 1 and Wagner's π/2): the pointed hands' deep penetration,
    /// held over a sweep down to 4°, is moved to the most a 4° nose of the longest wall (1 m)
    /// can reach for sure, 1 m × sin 4°/(π/2).
    #[test]
    fn a_deep_held_penetration_is_moved_to_what_the_flattest_nose_reaches() {
        let solver = AnalyticSolver::wagner();
        let plan = plan("pointed", None);
        let held = held_value(&solver, &plan, Hold::Depth, &angles(&STUDY_ANGLES_DEG)).unwrap();
        let expected = 1.0 * 4f64.to_radians().sin() / std::f64::consts::FRAC_PI_2;
        assert!(held.plan_value_m > expected, "{held:?}");
        assert!((held.value_m - expected).abs() < 1e-12, "{held:?}");
    }

    /// When no value fits every angle the sweep says so instead of holding one: in a 0.1 m pool
    /// (walls of 1–2 cm) a 4° nose reaches at most 2 cm × sin 4° ≈ 1.4 mm while an 80° one
    /// reaches at least 1 cm × sin 80°/(π/2) ≈ 6.3 mm.
    #[test]
    fn a_hold_no_wall_length_can_meet_is_an_error_naming_the_remedy() {
        let mut explicit = PlanSpec::default();
        explicit.physical.deadrise_deg = Some(30.0);
        explicit.physical.wall_length_m = Some(0.015);
        explicit.physical.pool_depth_m = Some(0.1);
        explicit.physical.pool_half_width_m = Some(0.1);
        let plan = PlanInput {
            explicit,
            ..Default::default()
        }
        .resolve()
        .unwrap();
        let solver = AnalyticSolver::wagner();
        let e = held_value(&solver, &plan, Hold::Depth, &angles(&STUDY_ANGLES_DEG)).unwrap_err();
        let m = e.to_string();
        assert!(
            m.contains("fits every swept angle")
                && m.contains("larger pool")
                && m.contains("the penetration at the end of the entry stage"),
            "{m}"
        );
        // The plan's own wall length fits every angle in the same pool.
        let held = held_value(&solver, &plan, Hold::WallLength, &angles(&STUDY_ANGLES_DEG));
        assert_eq!(held.unwrap().value_m, 0.015);
    }

    #[test]
    fn plan_at_gives_the_sweeps_nose() {
        let solver = AnalyticSolver::wagner();
        let plan = plan("flat", None);
        let a = angles(&[4.0, 45.0, 80.0]);
        for hold in [Hold::HalfWidth, Hold::WallLength] {
            let (held, rows) = sweep_rows(&solver, &plan, &a, hold, &|| {}).unwrap();
            for (b, r) in a.iter().zip(&rows) {
                let p = plan_at(&plan, &held, *b).unwrap().unwrap();
                assert!((p.scenario().wall_length_m() / r.wall_length_m - 1.0).abs() < 1e-12);
                assert_eq!(p.pattern(), plan.pattern());
            }
        }
        let held = held_value(&solver, &plan, Hold::Depth, &a).unwrap();
        assert!(plan_at(&plan, &held, a[0]).is_none());
    }

    #[test]
    fn the_geometric_held_value_needs_no_solver_and_is_the_sweeps() {
        let solver = AnalyticSolver::wagner();
        let a = angles(&STUDY_ANGLES_DEG);
        for p in ["flat", "wedge"] {
            let plan = plan(p, None);
            for hold in [Hold::HalfWidth, Hold::WallLength] {
                let geometric = geometric_held_value(&plan, hold, &a).unwrap().unwrap();
                assert_eq!(geometric, held_value(&solver, &plan, hold, &a).unwrap());
            }
            assert!(geometric_held_value(&plan, Hold::Depth, &a).is_none());
        }
        // Flat hands' 39.9 mm half-width, and a value no angle allows is moved as by held_value.
        let flat = plan("flat", None);
        let held = geometric_held_value(&flat, Hold::HalfWidth, &a)
            .unwrap()
            .unwrap();
        assert!((held.value_m - 0.04 * 4f64.to_radians().cos()).abs() < 1e-15);
        let wide = flat
            .with_nose(DeadriseAngle::from_degrees(4.0).unwrap(), 0.9)
            .unwrap();
        let moved = geometric_held_value(&wide, Hold::HalfWidth, &a)
            .unwrap()
            .unwrap();
        assert!(moved.value_m < moved.plan_value_m, "{moved:?}");
        assert!(moved.note.is_some());
    }

    #[test]
    fn hold_names_parse_and_a_bad_one_lists_the_allowed() {
        for h in Hold::ALL {
            assert_eq!(
                splashlab_api::parse_named::<Hold>("hold", h.name()).unwrap(),
                *h
            );
        }
        let e = splashlab_api::parse_named::<Hold>("hold", "mass").unwrap_err();
        assert_eq!(e.field, "hold");
        assert!(e.allowed.contains("half-width, wall-length, depth"), "{e}");
    }
}
