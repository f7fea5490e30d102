//! The Entry view's snapshot playback (`[` `]` Home End) and what Enter runs with a batch solver
//! (`fem-td`): the keys as state transitions, the drawing at 80×24 (insta snapshots of the Entry
//! view's pane) and the worker's batch run. The reports are made by hand: `fem-td` itself takes
//! tens of seconds a run, minutes in a debug build.

mod tui_common;

use crossterm::event::KeyCode;
use splashlab::tui::full_run::FullRun;
use splashlab::tui::state::{cache_key, SolverState, Tab, TuiState};
use splashlab::tui::{update, Msg, Worker, WorkerMsg};
use splashlab_api::{
    Capabilities, Cost, Diagnostics, HistoryPoint, NoProgress, Progress, Resolution, Scenario,
    ScenarioSpec, Snapshot, Solver, SolverError, SplashReport, SurfacePoint,
};
use splashlab_coach::PlanSpec;
use std::collections::HashMap;
use std::sync::{Arc, Mutex};
use std::time::Duration;
use tui_common::*;

/// The batch solver's name in these tests: the built-in `fem-td`'s, so that the screen reads as
/// a coach would see it.
const BATCH: &str = "fem-td";

/// A 30° wedge of hands (in `fem-td`'s range), otherwise the default scenario.
fn spec() -> PlanSpec {
    PlanSpec {
        physical: ScenarioSpec {
            deadrise_deg: Some(30.0),
            ..Default::default()
        },
        ..Default::default()
    }
}

/// A state whose full solver is a batch one, in the Entry view.
fn batch_state(spec: PlanSpec) -> TuiState {
    let mut s = state_with(spec);
    s.solvers.push(BATCH.into());
    s.costs.insert(BATCH.into(), Cost::Batch);
    s.solver_name = BATCH.into();
    s.refresh_full();
    s.tab = Tab::Entry;
    s
}

/// A time-domain report by hand: `n` snapshots at equal steps of time, the last at the end; the
/// spray root moves out and the crest beside it rises with time, so every snapshot draws
/// differently.
fn td_report(n: usize) -> SplashReport {
    let (t_end, zeta_end, c_end) = (5e-3, 0.04, 0.082);
    let surface = |f: f64| -> Vec<SurfacePoint> {
        (0..60)
            .map(|i| {
                let r = c_end * f + 0.004 * i as f64;
                let z = 0.015 * f * (-(r - c_end * f) / 0.02).exp();
                SurfacePoint { r_m: r, z_m: z }
            })
            .collect()
    };
    let history = (0..=50)
        .map(|i| {
            let f = i as f64 / 50.0;
            HistoryPoint {
                t_s: t_end * f,
                penetration_m: zeta_end * f,
                velocity_m_s: 14.35 - 1.2 * f,
                force_n: 9000.0 * f,
                wetted_half_width_m: c_end * f,
            }
        })
        .collect();
    SplashReport {
        solver: BATCH.into(),
        splash_height_m: 0.015,
        jet_apex_m: 0.05,
        splash_volume: 1e-5,
        entry_duration_s: t_end,
        history,
        free_surface: surface(1.0),
        body_pressure: vec![],
        snapshots: (1..=n)
            .map(|i| {
                let f = i as f64 / n as f64;
                Snapshot {
                    t_s: t_end * f,
                    penetration_m: zeta_end * f,
                    free_surface: surface(f),
                }
            })
            .collect(),
        diagnostics: Diagnostics::default(),
    }
}

/// Delivers `report` as the worker does, for the scenario on screen.
fn deliver(s: &mut TuiState, report: SplashReport) {
    let key = s.shown_full_key();
    update(
        s,
        Msg::Worker(WorkerMsg::Report {
            job: 0,
            key,
            report: Box::new(report),
        }),
    );
}

/// The Entry view's pane of an 80×24 screen: right of the scenario panel, above the message and
/// status rows.
fn entry_pane(s: &TuiState) -> String {
    let panel = usize::from(splashlab::tui::view::panel::WIDTH);
    screen(s, 80, 24)[1..22]
        .iter()
        .map(|row| row.chars().skip(panel).collect::<String>())
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn the_batch_solver_is_selectable_and_its_run_is_the_shown_scenario_at_coarse_resolution() {
    let mut s = state_with(spec());
    s.solvers.push(BATCH.into());
    s.costs.insert(BATCH.into(), Cost::Batch);
    focus_on(&mut s, "solver");
    press(&mut s, [key(KeyCode::Right)]);
    assert_eq!(s.solver_name, BATCH);
    let run = s.full_run();
    assert_eq!(
        run,
        FullRun::Shown {
            resolution: Resolution::Coarse
        }
    );
    let plans = run.plans(&s.scenario);
    assert_eq!(plans.len(), 1, "one solve, not the study's angles");
    assert_eq!(plans[0].0, 30.0);
    assert_eq!(plans[0].1.scenario().resolution(), Resolution::Coarse);
    assert_eq!(
        plans[0].1.scenario().deadrise(),
        s.scenario.scenario().deadrise()
    );
    // The status line and the panel say so before Enter.
    assert_eq!(
        status_row(&s, 80, 24),
        "○ fem-td: not run for this scenario — Enter (this one only, coarse)"
    );
    let text = screen_text(&s, 80, 24);
    assert!(
        text.contains("batch solver: Enter") && text.contains("solves this scenario only, coarse"),
        "{text}"
    );
    // An interactive solver still runs the study.
    press(&mut s, [key(KeyCode::Left)]);
    assert_eq!(s.full_run(), FullRun::Study);
}

#[test]
fn a_resolution_the_scenario_names_is_kept_for_the_batch_run() {
    let mut given = spec();
    given.physical.resolution = Some("fine".into());
    let s = batch_state(given);
    assert_eq!(
        s.full_run(),
        FullRun::Shown {
            resolution: Resolution::Fine
        }
    );
    assert!(status_row(&s, 80, 24).ends_with("(this one only, fine)"));
}

/// A batch solver that records the scenarios it is asked to solve and answers with `td_report`.
struct FakeBatch(Mutex<Vec<Scenario>>);

impl Solver for FakeBatch {
    fn name(&self) -> &str {
        BATCH
    }
    fn description(&self) -> &str {
        "test solver: batch, answers by hand"
    }
    fn capabilities(&self) -> Capabilities {
        Capabilities::all().with_cost(Cost::Batch)
    }
    fn solve(
        &self,
        scenario: &Scenario,
        progress: &mut dyn Progress,
    ) -> Result<SplashReport, SolverError> {
        self.0.lock().unwrap().push(scenario.clone());
        progress.report(1.0);
        Ok(td_report(11))
    }
}

#[test]
fn the_worker_solves_a_batch_solver_once_and_the_status_says_what_was_run() {
    let mut s = batch_state(spec());
    let effects = press(&mut s, [key(KeyCode::Enter)]);
    let Some(splashlab::tui::Effect::StartJob { job, solver }) = effects.last().cloned() else {
        panic!("{effects:?}")
    };
    assert_eq!(solver, BATCH);
    assert!(status_row(&s, 80, 24).contains("this scenario, coarse · Esc cancels"));
    let fake = Arc::new(FakeBatch(Mutex::new(vec![])));
    let mut worker = Worker::new();
    worker.start(
        job,
        fake.clone(),
        None,
        s.full_run(),
        s.scenario.clone(),
        HashMap::new(),
    );
    let mut advice = false;
    while s.is_running() {
        let m = worker.rx.recv_timeout(Duration::from_secs(30)).unwrap();
        advice |= matches!(m, WorkerMsg::Advice { .. });
        update(&mut s, Msg::Worker(m));
    }
    assert_eq!(
        s.job,
        SolverState::Done {
            solver: BATCH.into(),
            cached: false
        }
    );
    let solved = fake.0.lock().unwrap().clone();
    assert_eq!(solved.len(), 1, "the shown scenario alone");
    assert_eq!(solved[0].resolution(), Resolution::Coarse);
    assert_eq!(solved[0].deadrise().degrees(), 30.0);
    assert!(!advice, "no palm advice from a batch run");
    assert!(s.full_complete());
    assert_eq!(
        status_row(&s, 80, 24),
        "✓ fem-td: done for this scenario only, at coarse resolution"
    );
    // The Entry view draws the batch report; the palm advice stays the preview's.
    let (shown, _) = s.shown_report().unwrap();
    assert_eq!(shown, BATCH);
    assert_eq!(s.shown_advice().unwrap().0, "analytic");
    assert!(screen_text(&s, 80, 24).contains("Entry (fem-td)"));
    // The export says which of the full solver's columns are empty.
    let dir = tempfile::tempdir().unwrap();
    splashlab::tui::apply_effects(
        &mut s,
        &app(),
        &mut worker,
        vec![splashlab::tui::Effect::Export(dir.path().join("r.csv"))],
    );
    let notice = s.notice.take().expect("a message");
    assert!(
        notice
            .text
            .contains("fem-td: this scenario only, coarse resolution"),
        "{}",
        notice.text
    );
    // Enter again is the cache.
    assert!(press(&mut s, [key(KeyCode::Enter)]).is_empty());
    assert!(status_row(&s, 80, 24).ends_with("(cached)"));
}

#[test]
fn the_keys_step_through_the_snapshots_and_clamp_at_both_ends() {
    let mut s = batch_state(spec());
    deliver(&mut s, td_report(11));
    assert_eq!(s.shown_report().unwrap().0, BATCH);
    // The end of the entry (the last snapshot) by default, as without playback.
    assert_eq!(s.playback_index(), 10);
    assert_eq!(s.playback, None);
    press(&mut s, [ch('[')]);
    assert_eq!(s.playback_index(), 9);
    press(&mut s, [ch('['), ch('[')]);
    assert_eq!(s.playback_index(), 7);
    press(&mut s, [ch(']')]);
    assert_eq!(s.playback_index(), 8);
    press(&mut s, [key(KeyCode::Home)]);
    assert_eq!(s.playback_index(), 0);
    press(&mut s, [ch('[')]);
    assert_eq!(s.playback_index(), 0, "clamped at the first");
    press(&mut s, [key(KeyCode::End)]);
    assert_eq!(s.playback_index(), 10);
    assert_eq!(s.playback, None, "the end is the default again");
    press(&mut s, [ch(']')]);
    assert_eq!(s.playback_index(), 10, "clamped at the end");
    // { } for terminals without Home and End.
    press(&mut s, [ch('{')]);
    assert_eq!(s.playback_index(), 0);
    press(&mut s, [ch('}')]);
    assert_eq!(s.playback_index(), 10);
    // Nothing else moved.
    assert_eq!(s.tab, Tab::Entry);
    assert!(s.edit.is_none());
}

/// The sheet the hands throw off their edge, where the report has one, is under the speed's
/// history (which sets it): its speed at 80×24, with its angle where the box is wide enough; a
/// report without one shows none.
#[test]
fn the_entry_view_shows_the_edge_sheet_under_the_speed() {
    let mut s = batch_state(spec());
    deliver(&mut s, td_report(3));
    assert!(!entry_pane(&s).contains("sheet"), "{}", entry_pane(&s));
    let mut r = td_report(3);
    r.diagnostics.values.insert("sheet_speed_m_s".into(), 74.35);
    r.diagnostics.values.insert("sheet_angle_deg".into(), 22.5);
    deliver(&mut s, r);
    let pane = entry_pane(&s);
    assert!(
        pane.contains("sheet 74 m/s") && !pane.contains("° up"),
        "{pane}"
    );
    let wide = screen(&s, 140, 40).join("\n");
    assert!(wide.contains("edge sheet 74 m/s at 22° up"), "{wide}");
}

#[test]
fn the_keys_work_in_the_entry_view_only_and_not_while_typing() {
    let mut s = batch_state(spec());
    deliver(&mut s, td_report(11));
    s.tab = Tab::Splash;
    press(&mut s, [ch('['), key(KeyCode::Home)]);
    assert_eq!(s.playback, None);
    s.tab = Tab::Entry;
    focus_on(&mut s, "mass");
    press(&mut s, [ch('7'), ch('[')]);
    assert_eq!(s.edit.as_deref(), Some("7"));
    assert_eq!(s.playback, None);
}

#[test]
fn a_new_report_a_scenario_change_or_another_solver_draws_the_end_again() {
    let mut s = batch_state(spec());
    deliver(&mut s, td_report(11));
    press(&mut s, [key(KeyCode::Home)]);
    assert_eq!(s.playback_index(), 0);
    // A new report of the scenario on screen.
    deliver(&mut s, td_report(12));
    assert_eq!(s.playback_index(), 11);
    // The preview's report (it has snapshots too) is stepped; the full run's arriving replaces
    // it, and that one is drawn from its end.
    let mut s = batch_state(spec());
    assert_eq!(s.shown_report().unwrap().0, "analytic");
    let preview_last = s.playback_index();
    assert!(preview_last >= 1, "the analytic preview has snapshots");
    press(&mut s, [key(KeyCode::Home)]);
    assert_eq!(s.playback_index(), 0);
    deliver(&mut s, td_report(11));
    assert_eq!(s.playback_index(), 10);
    // Another scenario: its own end (and back again: the end, not the old snapshot).
    press(&mut s, [key(KeyCode::Home)]);
    focus_on(&mut s, "mass");
    press(&mut s, [key(KeyCode::Right)]);
    assert_eq!(s.playback, None);
    press(&mut s, [key(KeyCode::Left), key(KeyCode::Home)]);
    assert_eq!(s.playback_index(), 0);
    // Another solver.
    focus_on(&mut s, "solver");
    press(&mut s, [key(KeyCode::Left)]);
    assert_eq!(s.playback, None);
}

#[test]
fn without_snapshots_the_keys_say_so_and_change_nothing() {
    let mut s = batch_state(spec());
    deliver(&mut s, td_report(0));
    let before = entry_pane(&s);
    press(&mut s, [ch('['), key(KeyCode::Home)]);
    assert_eq!(s.playback, None);
    assert_eq!(s.playback_index(), 0);
    let notice = s.notice.take().expect("a message");
    assert!(!notice.error);
    assert!(notice.text.contains("no snapshots"), "{}", notice.text);
    // Today's drawing: no playback label, nothing dotted.
    assert_eq!(entry_pane(&s), before);
    assert!(!before.contains("snapshot"), "{before}");
    assert!(!before.contains("other times"), "{before}");
}

#[test]
fn at_80x24_the_label_names_the_instant_and_stepping_changes_the_drawing() {
    let mut s = batch_state(spec());
    deliver(&mut s, td_report(11));
    let end = entry_pane(&s);
    assert!(
        end.contains("t = 5.00 ms · ζ = 40.0 mm · snapshot 11/11"),
        "{end}"
    );
    assert!(end.contains("··· other times"), "{end}");
    insta::assert_snapshot!("entry_80x24_end", end);
    press(&mut s, [ch('[')]);
    let earlier = entry_pane(&s);
    assert!(
        earlier.contains("t = 4.55 ms · ζ = 36.4 mm · snapshot 10/11"),
        "{earlier}"
    );
    assert_ne!(earlier, end, "the drawing moves with the snapshot");
    press(&mut s, [key(KeyCode::Home)]);
    let first = entry_pane(&s);
    assert!(
        first.contains("t = 0.45 ms · ζ = 3.6 mm · snapshot 1/11"),
        "{first}"
    );
    insta::assert_snapshot!("entry_80x24_first", first);
    // The axes hold every instant: the scale labels do not change.
    let scale = |pane: &str| -> Vec<String> {
        pane.split(['↑', '↓', '↔'])
            .skip(1)
            .map(|p| p.split(" mm").next().unwrap_or("").to_string())
            .collect()
    };
    assert_eq!(scale(&first), scale(&end));
    // The key hints name the playback keys in this view.
    let rows = screen(&s, 80, 24);
    assert!(rows[23].contains("[ ] time Home End"), "{}", rows[23]);
}

#[test]
fn the_chosen_snapshot_survives_a_resize_and_a_too_small_terminal_takes_no_step() {
    let mut s = batch_state(spec());
    deliver(&mut s, td_report(11));
    press(&mut s, [ch('['), ch('[')]);
    for (w, h) in [(120, 40), (100, 30), (80, 24)] {
        update(&mut s, Msg::Resize(w, h));
        let text = screen_text(&s, w, h);
        assert!(text.contains("snapshot 9/11"), "{w}×{h}\n{text}");
    }
    update(&mut s, Msg::Resize(60, 20));
    press(&mut s, [ch('['), key(KeyCode::Home)]);
    assert_eq!(s.playback_index(), 8);
    update(&mut s, Msg::Resize(80, 24));
    assert!(screen_text(&s, 80, 24).contains("snapshot 9/11"));
}

#[test]
fn the_help_lists_the_playback_keys() {
    let mut s = batch_state(spec());
    press(&mut s, [ch('?')]);
    let text = screen_text(&s, 80, 24);
    assert!(text.contains("[ ]  Home End"), "{text}");
    assert!(text.contains("snapshot back / forward"), "{text}");
    // The help still fits at 80×24: its last line is there.
    assert!(text.contains("Esc or ? closes this help"), "{text}");
}

/// `cache_key` of the plan a batch run solves differs from the plan's own (the resolution), so a
/// default-resolution report of another front end is not taken for it.
#[test]
fn the_batch_report_is_cached_under_its_resolution() {
    let s = batch_state(spec());
    assert_ne!(s.shown_full_key(), cache_key(BATCH, &s.scenario));
    let analytic = splashlab::builtin_registry().get(Some("analytic")).unwrap();
    // Any report will do for the key; an analytic one is quick.
    let r = analytic
        .solve(s.scenario.scenario(), &mut NoProgress)
        .unwrap();
    let mut s = s;
    let key = cache_key(BATCH, &s.scenario);
    update(
        &mut s,
        Msg::Worker(WorkerMsg::Report {
            job: 0,
            key,
            report: Box::new(r),
        }),
    );
    assert!(!s.full_complete());
}
