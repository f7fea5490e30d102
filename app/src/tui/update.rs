//! Events to state transitions. No terminal, no files, no threads: what needs the outside world is
//! returned as an [`Effect`] for the run loop to carry out.

use crossterm::event::{KeyCode, KeyEvent, KeyModifiers};
use std::path::PathBuf;

pub use super::effect::Effect;
use super::playback::Step;
use super::state::{Field, Mode, PromptKind, SolverState, Tab, TuiState};
use super::worker::{JobEnd, WorkerMsg};

/// What happened.
#[derive(Debug, Clone)]
pub enum Msg {
    Key(KeyEvent),
    /// The terminal changed size (columns, rows): a redraw, and below the minimum size only quit
    /// works.
    Resize(u16, u16),
    Worker(WorkerMsg),
}

pub const DEFAULT_EXPORT: &str = "splashlab-results.csv";
pub const DEFAULT_SCENARIO: &str = "splashlab-scenario.toml";

pub fn update(state: &mut TuiState, msg: Msg) -> Vec<Effect> {
    match msg {
        Msg::Resize(w, h) => {
            state.screen = Some((w, h));
            vec![]
        }
        Msg::Worker(w) => {
            on_worker(state, w);
            vec![]
        }
        Msg::Key(key) => on_key(state, key),
    }
}

fn on_worker(state: &mut TuiState, msg: WorkerMsg) {
    let running = match &state.job {
        SolverState::Running { job, .. } => Some(*job),
        _ => None,
    };
    match msg {
        // Results are kept even from an abandoned job: they are valid for their scenario.
        WorkerMsg::Report { key, report, .. } => {
            // A new report of the scenario on screen is drawn from its end.
            if key == state.shown_full_key() {
                state.playback = None;
            }
            state.cache.insert(key, *report);
            state.refresh_full();
        }
        WorkerMsg::Advice { key, advice, .. } => {
            state.advice_cache.insert(key, *advice);
            state.refresh_full();
        }
        WorkerMsg::Progress { job, fraction } if Some(job) == running => {
            if let SolverState::Running { fraction: f, .. } = &mut state.job {
                *f = fraction;
            }
        }
        WorkerMsg::Finished { job, end } if Some(job) == running => {
            let solver = match &state.job {
                SolverState::Running { solver, .. } => solver.clone(),
                _ => String::new(),
            };
            state.job = match end {
                JobEnd::Done => SolverState::Done {
                    solver,
                    cached: false,
                },
                JobEnd::Cancelled => SolverState::Cancelled,
                JobEnd::Failed(e) => SolverState::Error(e),
            };
        }
        WorkerMsg::Progress { .. } | WorkerMsg::Finished { .. } => {}
    }
}

fn on_key(state: &mut TuiState, key: KeyEvent) -> Vec<Effect> {
    let ctrl = key.modifiers.contains(KeyModifiers::CONTROL);
    if ctrl && matches!(key.code, KeyCode::Char('c') | KeyCode::Char('C')) {
        state.quit = true;
        return cancel_if_running(state);
    }
    // The "terminal too small" screen shows nothing else: any other key would act unseen.
    if state.too_small() {
        if matches!(key.code, KeyCode::Char('q')) {
            state.quit = true;
            return cancel_if_running(state);
        }
        return vec![];
    }
    match state.mode.clone() {
        Mode::Help => {
            match key.code {
                KeyCode::Char('q') => {
                    state.quit = true;
                    return cancel_if_running(state);
                }
                KeyCode::Esc | KeyCode::Char('?') | KeyCode::Enter => state.mode = Mode::Normal,
                _ => {}
            }
            vec![]
        }
        Mode::Prompt { kind, mut input } => {
            // The suggestion is replaced by the first character typed, kept by any other key.
            let fresh = std::mem::take(&mut state.prompt_fresh);
            match key.code {
                KeyCode::Esc => state.mode = Mode::Normal,
                KeyCode::Enter => {
                    state.mode = Mode::Normal;
                    if matches!(kind, PromptKind::Athlete | PromptKind::Dive) {
                        return super::log_tab::on_prompt(state, kind, input.trim());
                    }
                    let path = expand_home(input.trim());
                    if input.trim().is_empty() {
                        state.notify("no file name given", true);
                        return vec![];
                    }
                    if kind != PromptKind::Export {
                        state.last_path = Some(input.trim().to_string());
                    }
                    return vec![match kind {
                        PromptKind::Export => Effect::Export(path),
                        PromptKind::Save => Effect::Save(path),
                        PromptKind::Open => Effect::Open(path),
                        PromptKind::Athlete | PromptKind::Dive => return vec![],
                    }];
                }
                KeyCode::Backspace => {
                    input.pop();
                    state.mode = Mode::Prompt { kind, input };
                }
                // Ctrl-U clears the line, as in a shell.
                KeyCode::Char('u') if ctrl => {
                    state.mode = Mode::Prompt {
                        kind,
                        input: String::new(),
                    };
                }
                KeyCode::Char(c) if !ctrl => {
                    if fresh {
                        input.clear();
                    }
                    input.push(c);
                    state.mode = Mode::Prompt { kind, input };
                }
                _ => {}
            }
            vec![]
        }
        Mode::Normal if state.edit.is_some() => on_edit_key(state, key),
        Mode::Normal => on_normal_key(state, key),
    }
}

/// Typing a number into the focused field.
fn on_edit_key(state: &mut TuiState, key: KeyEvent) -> Vec<Effect> {
    let edit = state.edit.get_or_insert_with(String::new);
    match key.code {
        KeyCode::Char(c) if c.is_ascii_digit() || c == '.' || c == '-' => edit.push(c),
        KeyCode::Backspace => {
            edit.pop();
            if edit.is_empty() {
                state.edit = None;
            }
        }
        KeyCode::Esc => state.edit = None,
        KeyCode::Enter => state.commit_edit(),
        // The value is set, then the view changes (as the hint says).
        KeyCode::Tab | KeyCode::BackTab => {
            state.commit_edit();
            state.tab = state.tab.cycle(key.code == KeyCode::Tab);
        }
        KeyCode::Up | KeyCode::Down => {
            state.commit_edit();
            move_focus(state, key.code == KeyCode::Down);
        }
        _ => {}
    }
    vec![]
}

fn on_normal_key(state: &mut TuiState, key: KeyEvent) -> Vec<Effect> {
    let shift = key.modifiers.contains(KeyModifiers::SHIFT);
    let field = state.focused();
    if state.tab == Tab::Log {
        if let Some(effects) = super::log_tab::on_key(state, key) {
            return effects;
        }
    }
    if state.tab == Tab::Entry {
        if let Some(step) = playback_step(key.code) {
            state.step_playback(step);
            return vec![];
        }
    }
    match key.code {
        KeyCode::Char('q') => {
            state.quit = true;
            return cancel_if_running(state);
        }
        KeyCode::Char('?') => state.mode = Mode::Help,
        KeyCode::Up | KeyCode::Char('k') => move_focus(state, false),
        KeyCode::Down | KeyCode::Char('j') => move_focus(state, true),
        KeyCode::Left | KeyCode::Char('h') => state.step(field, false, shift),
        KeyCode::Right | KeyCode::Char('l') => state.step(field, true, shift),
        // Shift with a letter arrives as the capital letter.
        KeyCode::Char('H') => state.step(field, false, true),
        KeyCode::Char('L') => state.step(field, true, true),
        KeyCode::Char(c) if (c.is_ascii_digit() || c == '.') && field.range().is_some() => {
            state.field_error = None;
            state.edit = Some(c.to_string());
        }
        // `=` starts typing a value with nothing typed yet (in the Log tab, where digits record).
        KeyCode::Char('=') if field.range().is_some() => {
            state.field_error = None;
            state.edit = Some(String::new());
        }
        KeyCode::Char('=') => state.notify(
            format!("{} is chosen with ←→, not typed", field.label()),
            true,
        ),
        KeyCode::PageDown => state.palm_scroll = state.palm_scroll.saturating_add(3).min(200),
        KeyCode::PageUp => state.palm_scroll = state.palm_scroll.saturating_sub(3),
        KeyCode::Tab => state.tab = state.tab.cycle(true),
        KeyCode::BackTab => state.tab = state.tab.cycle(false),
        KeyCode::Char('t') => state.show_table1 = !state.show_table1,
        KeyCode::Enter => return run_full(state),
        KeyCode::Esc => {
            if state.is_running() {
                return vec![Effect::CancelJob];
            }
            state.field_error = None;
            state.notice = None;
        }
        KeyCode::Char('e') => prompt(state, PromptKind::Export, DEFAULT_EXPORT),
        KeyCode::Char('s') => {
            let p = state
                .last_path
                .clone()
                .unwrap_or_else(|| DEFAULT_SCENARIO.into());
            prompt(state, PromptKind::Save, &p)
        }
        KeyCode::Char('o') => {
            let p = state
                .last_path
                .clone()
                .unwrap_or_else(|| DEFAULT_SCENARIO.into());
            prompt(state, PromptKind::Open, &p)
        }
        _ => {}
    }
    vec![]
}

/// The Entry view's playback keys: `[` `]` one snapshot back / forward, Home End (or `{` `}`,
/// for terminals that send no Home or End) the first / the end of the entry. Plain characters
/// that every terminal sends, and none of them types a number.
fn playback_step(code: KeyCode) -> Option<Step> {
    match code {
        KeyCode::Char('[') => Some(Step::Back),
        KeyCode::Char(']') => Some(Step::Forward),
        KeyCode::Home | KeyCode::Char('{') => Some(Step::First),
        KeyCode::End | KeyCode::Char('}') => Some(Step::Last),
        _ => None,
    }
}

/// A leading `~` or `~/` is the home directory, as in a shell.
pub fn expand_home(path: &str) -> PathBuf {
    let home = std::env::var_os("HOME").filter(|h| !h.is_empty());
    match (path.strip_prefix('~'), home) {
        (Some(""), Some(h)) => PathBuf::from(h),
        (Some(rest), Some(h)) if rest.starts_with('/') => {
            PathBuf::from(h).join(rest.trim_start_matches('/'))
        }
        _ => PathBuf::from(path),
    }
}

fn prompt(state: &mut TuiState, kind: PromptKind, default: &str) {
    state.prompt_fresh = true;
    state.mode = Mode::Prompt {
        kind,
        input: default.to_string(),
    };
}

fn move_focus(state: &mut TuiState, down: bool) {
    let n = Field::ALL.len();
    state.focus = if down {
        (state.focus + 1) % n
    } else {
        (state.focus + n - 1) % n
    };
}

fn cancel_if_running(state: &TuiState) -> Vec<Effect> {
    if state.is_running() {
        vec![Effect::CancelJob]
    } else {
        vec![]
    }
}

/// Enter: the full solver for the current scenario, unless the cache already has it all.
fn run_full(state: &mut TuiState) -> Vec<Effect> {
    state.job_key = Some(state.shown_key());
    if state.full_complete() {
        state.job = SolverState::Done {
            solver: state.solver_name.clone(),
            cached: true,
        };
        return vec![];
    }
    let mut effects = cancel_if_running(state);
    let job = state.next_job;
    state.next_job += 1;
    state.job = SolverState::Running {
        job,
        solver: state.solver_name.clone(),
        fraction: 0.0,
    };
    effects.push(Effect::StartJob {
        job,
        solver: state.solver_name.clone(),
    });
    effects
}
